#!/usr/bin/env bash
# Runs the bad-input corpus (tests/corpus/README.md): each case copies base/ into a fresh
# folder, edits or adds files as the case says, runs simspace with the case's arguments and
# checks the exit status, the texts the error must name and the files that must not exist.
#   tests/corpus/run_corpus.sh SIMSPACE [PATTERN]   PATTERN: a glob on case names (default *)
set -uo pipefail
simspace="$(realpath "$1")"
pattern="${2:-*}"
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT

passed=0
failed=0
failures=()

# run_case FILE: prints nothing when the case passes, the reasons when it fails.
run_case() {
  local case_file="$1" name dir args="" have_args="" expect_exit="" timeout_s=60 line key value
  local -a says=() absent=()
  name="$(basename "$case_file" .case)"
  dir="$work/$name"
  mkdir -p "$dir"
  cp -r "$here/base/." "$dir/"
  while IFS= read -r line || [[ -n "$line" ]]; do
    [[ -z "$line" || "$line" == \#* ]] && continue
    key="${line%%:*}"
    value="${line#*: }"
    case "$key" in
      args) args="${value#args:}"; have_args=1 ;;
      exit) expect_exit="$value" ;;
      says) says+=("$value") ;;
      absent) absent+=("$value") ;;
      timeout) timeout_s="$value" ;;
      edit) # edit: FILE SED-SCRIPT
        (cd "$dir" && sed -E -i "${value#* }" "${value%% *}") ||
          { echo "bad edit line: $line"; return; } ;;
      write) # write: FILE TEXT (printf %b escapes: \n, \t, \x00)
        (cd "$dir" && printf '%b' "${value#* }" >"${value%% *}") ;;
      shell) # shell: COMMAND, run in the case folder before simspace
        (cd "$dir" && bash -c "$value") || { echo "shell line failed: $line"; return; } ;;
      *) echo "unknown line '$key' in $case_file"; return ;;
    esac
  done <"$case_file"
  [[ -n "$have_args" && -n "$expect_exit" ]] || { echo "a case needs 'args' and 'exit'"; return; }
  local status
  (cd "$dir" && eval "timeout -s KILL $timeout_s \"$simspace\" $args" >stdout.txt 2>stderr.txt)
  status=$?
  if [[ "$status" != "$expect_exit" ]]; then
    echo "exit status $status, expected $expect_exit"
  fi
  local text
  for text in "${says[@]}"; do
    grep -qF -- "$text" "$dir/stderr.txt" || echo "stderr does not name '$text'"
  done
  for text in "${absent[@]}"; do
    [[ ! -e "$dir/$text" ]] || echo "'$text' exists"
  done
  if [[ "$expect_exit" != 0 && ! -s "$dir/stderr.txt" ]]; then
    echo "a failing case printed nothing on stderr"
  fi
}

shopt -s nullglob
for case_file in "$here"/cases/$pattern.case; do
  report="$(run_case "$case_file")"
  name="$(basename "$case_file" .case)"
  if [[ -z "$report" ]]; then
    passed=$((passed + 1))
  else
    failed=$((failed + 1))
    failures+=("$name")
    echo "FAIL $name"
    sed 's/^/    /' <<<"$report"
    if [[ -f "$work/$name/stderr.txt" ]]; then
      echo "    stderr:"
      head -c 600 "$work/$name/stderr.txt" | sed 's/^/      /'
    fi
  fi
done
echo "corpus: $passed passed, $failed failed"
((passed + failed > 0)) || { echo "no case matches '$pattern'"; exit 1; }
((failed == 0))
