#!/usr/bin/env bash
# The browser test of the report: flies the SLV-3 mission with --report into WORK_DIR, checks
# the page's size, then opens it in headless chromium (browser_test.cjs).
#   browser_test.sh SIMSPACE MISSION WORK_DIR PLAYWRIGHT_CORE_DIR
set -euo pipefail
sim="$1" mission="$2" work="$3" playwright="$4"
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
[[ -x /usr/bin/chromium ]] || { echo "browser_test: /usr/bin/chromium is not installed (scripts/setup.sh)" >&2; exit 1; }
rm -rf "$work"
mkdir -p "$work"
"$sim" run "$mission" -q -o "$work/out" --report
size=$(stat -c %s "$work/out/report.html")
max_bytes=$((2 * 1024 * 1024))
(( size < max_bytes )) || { echo "browser_test: report.html is $size bytes (limit $max_bytes)" >&2; exit 1; }
export PLAYWRIGHT_SKIP_BROWSER_DOWNLOAD=1
node "$here/browser_test.cjs" "$playwright" "$work/out/report.html" "$work/report_slv3.png" "$work/profile"
