#!/usr/bin/env bash
# The browser test of the report: writes a report with --report into WORK_DIR/KIND, checks the
# page's size, then opens it in headless chromium (browser_test.cjs), which saves the screenshot
# WORK_DIR/report_NAME.png. KIND run flies the mission INPUT (NAME slv3); KIND montecarlo flies
# the campaign INPUT with a few samples (NAME montecarlo).
#   browser_test.sh SIMSPACE INPUT WORK_DIR PLAYWRIGHT_CORE_DIR [run|montecarlo]
set -euo pipefail
sim="$1" input="$2" work="$3" playwright="$4" kind="${5:-run}"
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
[[ -x /usr/bin/chromium ]] || { echo "browser_test: /usr/bin/chromium is not installed (scripts/setup.sh)" >&2; exit 1; }
scratch="$work/$kind"
rm -rf "$scratch"
mkdir -p "$scratch"
case "$kind" in
  run) name=slv3; "$sim" run "$input" -q -o "$scratch/out" --report ;;
  montecarlo) name=montecarlo
    "$sim" montecarlo "$input" -q -o "$scratch/out" --samples 100 -j 2 --report ;;
  *) echo "browser_test: unknown kind '$kind' (run or montecarlo)" >&2; exit 2 ;;
esac
size=$(stat -c %s "$scratch/out/report.html")
max_bytes=$((2 * 1024 * 1024))
(( size < max_bytes )) || { echo "browser_test: report.html is $size bytes (limit $max_bytes)" >&2; exit 1; }
export PLAYWRIGHT_SKIP_BROWSER_DOWNLOAD=1
node "$here/browser_test.cjs" "$playwright" "$scratch/out/report.html" "$work/report_$name.png" \
  "$scratch/profile" "$kind"
