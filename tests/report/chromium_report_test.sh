#!/usr/bin/env bash
# Renders the report of a small synthetic family run in headless Chromium and checks that the
# screenshot is not blank (and that the report is one offline file).
#   chromium_report_test.sh COSK WORK_DIR
# Skips (ctest SKIP_RETURN_CODE 77) with a message when chromium or python3 is absent.
set -euo pipefail
cosk=$1
work=$2
here=$(cd "$(dirname "$0")" && pwd)
browser=$(command -v chromium || command -v chromium-browser || true)
if [[ -z $browser ]]; then
  echo "skipped: chromium not installed (.ci/setup installs Debian's chromium)"
  exit 77
fi
if ! command -v python3 >/dev/null; then
  echo "skipped: python3 not installed (needed to decode the screenshot)"
  exit 77
fi
rm -rf "$work"
mkdir -p "$work"
"$cosk" synth --family quadruped --count 3 --seed 2 --out "$work/synth" --threads 2 >/dev/null
"$cosk" run "$work/synth" --parts 4 --out "$work/run" --threads 2
report="$work/run/report.html"
[[ -s $report ]] || { echo "no report.html"; exit 1; }
if grep -qE 'https?://|<script src|<link ' "$report"; then
  echo "report.html references the network"
  exit 1
fi
for name in $(cd "$work/synth" && ls *.off | sed 's/\.off$//'); do
  grep -q "$name" "$report" || { echo "report.html lacks shape $name"; exit 1; }
done
grep -q 'id="embedding"' "$report" || { echo "no embedding plot"; exit 1; }
grep -q 'id="alpha-weights"' "$report" || { echo "no alpha weights"; exit 1; }
profile=$(mktemp -d)
trap 'rm -rf "$profile"' EXIT
# timeout: a browser that hangs must not hang the test suite.
timeout 120 "$browser" --headless --no-sandbox --disable-gpu --disable-quic --no-first-run \
  --disable-background-networking --disable-component-update --disable-sync \
  --user-data-dir="$profile" --screenshot="$work/shot.png" --window-size=1200,2000 \
  "file://$report" >"$work/chromium.log" 2>&1 || { cat "$work/chromium.log"; exit 1; }
[[ -s $work/shot.png ]] || { echo "chromium wrote no screenshot"; cat "$work/chromium.log"; exit 1; }
python3 "$here/png_not_blank.py" "$work/shot.png" 0.02 16
