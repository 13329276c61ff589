#!/usr/bin/env bash
# The screenshot of docs/report.md: a simulated walk (paper-4: two floors and a rectangle lap,
# back the same way) through `footnav report`, photographed by headless Chromium.
# Usage: scripts/report-screenshot.sh [FOOTNAV_BINARY] [OUTPUT_PNG]
set -euo pipefail
cd "$(dirname "$0")/.."
bin="$(realpath "${1:-build/apps/footnav/footnav}")"
mkdir -p "$(dirname "${2:-docs/images/report.png}")"
out="$(realpath "${2:-docs/images/report.png}")"
chromium="$(command -v chromium || command -v chromium-browser || true)"
if [ -z "$chromium" ]; then
  echo "report-screenshot: chromium not found (scripts/install-deps.sh --browser)" >&2
  exit 1
fi
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
# Relative names, so that the page names no folder of this machine.
cd "$tmp"
"$bin" simulate --scenario paper-4 --seed 1 --rate 100 -q -o walk.csv --truth truth.csv
# As the paper does before walking: calibrate the magnetometer on a turning motion of the same sensor.
"$bin" simulate --scenario mag-calibration --seed 1 --rate 100 -q -o turn.csv
"$bin" calibrate-mag turn.csv -o mag.json > /dev/null
"$bin" report walk.csv --truth truth.csv --mag-cal mag.json --method paper \
  --title "Simulated walk: paper-4 (two floors), paper method" -q -o report.html
mkdir -p profile
"$chromium" --headless --no-sandbox --disable-gpu --disable-background-networking \
  --disable-component-update --disable-sync --no-first-run --user-data-dir="$tmp/profile" \
  --hide-scrollbars --window-size=1000,1750 --screenshot="$out" "file://$tmp/report.html" \
  > /dev/null 2>&1
echo "report-screenshot: $out ($(stat -c %s "$out") bytes)"
