#!/usr/bin/env bash
# Builds the libFuzzer targets (preset fuzz: clang, ASan + UBSan) and fuzzes each for a while,
# from a seed corpus of the example missions and the bad-input corpus (docs/fuzzing.md).
#   scripts/fuzz.sh [SECONDS_MISSION [SECONDS_RUN]]   defaults 60 and 30
# Exits non-zero on any crash, timeout or out-of-memory; the input that caused it is left in
# build/fuzz/findings/ (replay: build/fuzz/fuzz/fuzz_mission FILE).
set -euo pipefail
seconds_mission="${1:-60}"
seconds_run="${2:-30}"
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"

packages=(clang libclang-rt-14-dev)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "fuzz: installing ${missing[*]}" >&2
  sudo_cmd=()
  [[ $(id -u) -eq 0 ]] || sudo_cmd=(sudo)
  "${sudo_cmd[@]}" apt-get update -qq
  DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends \
    "${missing[@]}" >/dev/null
fi
"$root/scripts/setup.sh" fuzz fuzz_mission fuzz_run fuzz_requirements

build="$root/build/fuzz"
seeds="$build/seeds"
rm -rf "$seeds" "$build/seeds_requirements" "$build/corpus_mission" "$build/corpus_run" \
  "$build/corpus_requirements"
mkdir -p "$seeds" "$build/seeds_requirements" "$build/corpus_mission" "$build/corpus_run" \
  "$build/corpus_requirements" "$build/findings"
# Seeds: every example mission (read from its own folder) and the base of the input corpus.
while IFS= read -r file; do
  grep -q '^phases:' "$file" || continue
  dir="$(dirname "${file#"$root"/}")"
  { echo "#dir=$dir"; cat "$file"; } >"$seeds/$(echo "${file#"$root"/}" | tr '/' '_')"
done < <(find "$root/examples" -name '*.yaml' | sort)
cp "$root/tests/corpus/base/mission.yaml" "$seeds/corpus_base.yaml"
# Requirements seeds: the design examples and the corpus's (read from their own folders).
for file in "$root"/examples/design/slv3_class.yaml "$root"/examples/design/two_stage_liquid.yaml \
            "$root"/tests/corpus/base/design.yaml; do
  dir="$(dirname "${file#"$root"/}")"
  { echo "#dir=$dir"; cat "$file"; } >"$build/seeds_requirements/$(basename "$file")"
done

cd "$build"
export ASAN_OPTIONS="detect_leaks=1:allocator_may_return_null=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
common=(-timeout=20 -rss_limit_mb=2048 -malloc_limit_mb=1024 -max_len=65536
        -artifact_prefix="$build/findings/" -print_final_stats=1)
echo "fuzz: fuzz_mission for ${seconds_mission} s" >&2
./fuzz/fuzz_mission "${common[@]}" -max_total_time="$seconds_mission" corpus_mission "$seeds"
echo "fuzz: fuzz_run for ${seconds_run} s" >&2
./fuzz/fuzz_run "${common[@]}" -max_total_time="$seconds_run" corpus_run "$seeds" corpus_mission
echo "fuzz: fuzz_requirements for ${seconds_run} s" >&2
./fuzz/fuzz_requirements "${common[@]}" -max_total_time="$seconds_run" corpus_requirements \
  "$build/seeds_requirements"
echo "fuzz: no crash, timeout or out-of-memory" >&2
