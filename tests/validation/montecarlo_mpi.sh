#!/usr/bin/env bash
# The same campaign on 1 process (2 threads) and on 2 and 4 MPI ranks: samples.csv sorted by
# sample index and statistics.json must be byte for byte the same.
#   montecarlo_mpi.sh SIMSPACE MPIEXEC CAMPAIGN
set -euo pipefail
simspace="$1"; mpiexec="$2"; campaign="$3"
dir="$(mktemp -d)"
trap 'rm -rf "$dir"' EXIT
sorted() { { head -n 1 "$1"; tail -n +2 "$1" | sort -t, -k1,1n; }; }
"$simspace" montecarlo "$campaign" -o "$dir/ref" -j 2 -q
for ranks in 2 4; do
  "$mpiexec" --allow-run-as-root --oversubscribe -np "$ranks" \
    "$simspace" montecarlo "$campaign" -o "$dir/np$ranks" -j 1 -q
  cmp <(sorted "$dir/ref/samples.csv") <(sorted "$dir/np$ranks/samples.csv")
  cmp "$dir/ref/statistics.json" "$dir/np$ranks/statistics.json"
  grep -q "\"ranks\": $ranks" "$dir/np$ranks/summary.json"
  echo "ranks $ranks: samples.csv and statistics.json identical"
done
