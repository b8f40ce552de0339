#!/usr/bin/env bash
# The picture of the default report's first page shown in README.md:
# catana report, then headless Chromium's screenshot of one A4 page
# (794 x 1123 CSS pixels at 96 dpi), at 1.5 device pixels per CSS pixel.
# Usage: scripts/report-picture.sh [PATH-TO-CATANA] [OUTPUT.png]
set -euo pipefail
catana=${1:-build/catana}
out=${2:-docs/report-first-page.png}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$catana" report -o "$tmp/report.html"
chromium --headless --no-sandbox --disable-gpu --no-first-run \
  --disable-background-networking --disable-component-update --disable-sync \
  --user-data-dir="$tmp/profile" --hide-scrollbars --force-device-scale-factor=1.5 \
  --window-size=794,1123 --screenshot="$tmp/page.png" "file://$tmp/report.html" 2>/dev/null
mv "$tmp/page.png" "$out"
echo "wrote $out"
