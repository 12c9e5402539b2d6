#!/usr/bin/env bash
# Builds simspace (installing what it needs) and flies the default mission, the SLV-3-class
# four-stage ascent of examples/slv3/, in 6-DOF. Outputs go to out/default/ (or the folder given
# as the first argument): trajectory.csv and summary.json, plus environment.txt from
# `simspace env`.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
out="${1:-$root/out/default}"
"$root/scripts/setup.sh" release simspace  # the program only: no tests, no benchmarks
mkdir -p "$out"
sim="$root/build/release/apps/simspace/simspace"
"$sim" run "$root/examples/slv3/mission.yaml" -o "$out"
"$sim" env --atmosphere us76 --gravity j2 --latitude "13.72 deg" \
  --altitude 0,11000,20000,32000,47000,51000,71000,86000,100000,200000,500000,1000000 \
  > "$out/environment.txt"
echo "outputs written to $out/ (trajectory.csv, summary.json, impacts.csv, ground_track.geojson, ground_track.kml, environment.txt)" >&2
