#!/usr/bin/env bash
# Installs the Debian 12 packages simspace needs (only those missing), then configures and
# builds one CMake preset. Idempotent: a second run installs nothing and rebuilds only changes.
#   scripts/setup.sh [preset [target...]]   preset: release (default), debug, asan; targets:
#                                           only these (default: everything of the preset)
set -euo pipefail
preset="${1:-release}"
targets=("${@:2}")
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"

packages=(
  cmake ninja-build g++ pkg-config
  libeigen3-dev libfmt-dev libcli11-dev libyaml-cpp-dev nlohmann-json3-dev libnlopt-cxx-dev
  libgtest-dev libgmock-dev libbenchmark-dev libpugixml-dev
  libopenmpi-dev openmpi-bin  # Monte Carlo campaigns across processes and machines
  pybind11-dev python3-dev python3-numpy python3-pytest  # the Python module and its tests
  chromium  # the report's browser test (driven by playwright-core from npm, never downloaded)
)
# The report's front-end libraries come from npm (report/package-lock.json): Debian's nodejs
# and npm unless a node and npm are already on the PATH.
command -v node >/dev/null 2>&1 || packages+=(nodejs)
command -v npm >/dev/null 2>&1 || packages+=(npm)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "setup: installing ${missing[*]}" >&2
  sudo_cmd=()
  [[ $(id -u) -eq 0 ]] || sudo_cmd=(sudo)
  "${sudo_cmd[@]}" apt-get update -qq
  DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends \
    "${missing[@]}" >/dev/null
fi

cd "$root"
cmake --preset "$preset" >/dev/null
if ((${#targets[@]})); then
  cmake --build --preset "$preset" --target "${targets[@]}"
else
  cmake --build --preset "$preset"
fi
