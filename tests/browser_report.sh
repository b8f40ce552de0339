#!/usr/bin/env bash
# catana report in a real browser (issue 4): headless Chromium opens the
# default report from a file:// URL and takes a screenshot of the first A4
# page (794 x 1123 CSS pixels at 96 dpi); the page must have rendered (the
# PNG has that size, ink in both halves, not one flat colour) and the
# console must be silent.  Two controls show that the checks can fail: a
# blank page is found blank, and a page that logs an error is caught.
# usage: bash browser_report.sh PATH-TO-CATANA SOURCE-DIR PATH-TO-tool_png_stats
. "$(dirname "$0")/common.sh"
stats=$3
browser=$(command -v chromium || command -v chromium-browser || true)
if [ -z "$browser" ]; then
  echo "FAIL: chromium is not installed; 'make test' installs it (scripts/install-deps.sh chromium)" >&2
  exit 1
fi
width=794
height=1123

# shoot NAME FILE: screenshot of file://FILE into $tmp/NAME.png, the
# browser's log (console messages included) into $tmp/NAME.log.
shoot() {
  local profile
  profile=$(mktemp -d "$tmp/profile.XXXXXX")
  timeout 120 "$browser" --headless --no-sandbox --disable-gpu --no-first-run \
    --disable-background-networking --disable-component-update --disable-sync \
    --user-data-dir="$profile" --hide-scrollbars --enable-logging=stderr --v=0 \
    --window-size=$width,$height --screenshot="$tmp/$1.png" "file://$2" \
    >"$tmp/$1.out" 2>"$tmp/$1.log"
  [ -s "$tmp/$1.png" ] || fail "$1: no screenshot; browser log: $(tail -5 "$tmp/$1.log")"
}
console_lines() { grep -F ':CONSOLE' "$tmp/$1.log" || true; }

"$catana" report -o "$tmp/report.html" 2>"$tmp/report.err" ||
  fail "catana report: exit status $?: $(cat "$tmp/report.err")"
shoot report "$tmp/report.html"
if [ -s "$tmp/report.png" ]; then
  read -r w h ink top bottom levels < <("$stats" "$tmp/report.png") ||
    fail "report.png is not a readable PNG"
  [ "$w" = "$width" ] && [ "$h" = "$height" ] ||
    fail "screenshot is ${w}x${h}, expected ${width}x${height}"
  # text, tables and the first figure: a few % to well under half inked
  awk -v f="$ink" 'BEGIN { exit !(f > 0.02 && f < 0.5) }' ||
    fail "screenshot ink fraction $ink: blank or flooded page"
  [ "$top" -gt 500 ] || fail "screenshot: only $top dark pixels in the top half (no heading, no table)"
  [ "$bottom" -gt 500 ] || fail "screenshot: only $bottom dark pixels in the bottom half (no figure)"
  [ "$levels" -gt 20 ] || fail "screenshot: only $levels grey levels (no anti-aliased text or lines)"
fi
[ -z "$(console_lines report)" ] || fail "console messages: $(console_lines report)"

# ---- the controls ----------------------------------------------------------
printf '<!DOCTYPE html><html><head><meta charset="utf-8"><title>blank</title></head><body></body></html>\n' >"$tmp/blank.html"
shoot blank "$tmp/blank.html"
if [ -s "$tmp/blank.png" ]; then
  read -r _ _ ink _ _ _ < <("$stats" "$tmp/blank.png")
  awk -v f="$ink" 'BEGIN { exit !(f < 0.001) }' || fail "control: a blank page has ink fraction $ink"
fi
printf '<!DOCTYPE html><html><body><p>x</p><script>console.error("catana-probe")</script></body></html>\n' >"$tmp/noisy.html"
shoot noisy "$tmp/noisy.html"
console_lines noisy | grep -qF catana-probe || fail "control: a console.error was not seen in the browser log"

finish browser_report
