#!/usr/bin/env bash
# docs/catana.1 lists every command and every option that the program's own
# help lists, every exit status, and renders without warnings.
# usage: bash cli_manpage.sh PATH-TO-CATANA SOURCE-DIR
. "$(dirname "$0")/common.sh"
page=$src/docs/catana.1
[ -f "$page" ] || { fail "docs/catana.1 is missing"; finish cli_manpage; }
# the page as text: roff escapes for '-' undone
sed 's/\\-/-/g' "$page" >"$tmp/page"

"$catana" --help >"$tmp/help" || fail "catana --help: exit status $?"
commands=$(sed -n '/^commands:/,/^$/p' "$tmp/help" | awk 'NR > 1 && /^  [a-z]/ { print $1 }')
[ -n "$commands" ] || fail "no commands found in catana --help"
for c in $commands; do
  grep -q "^\.BR $c " "$tmp/page" || fail "docs/catana.1 does not describe the command $c"
  [ "$c" = help ] && continue
  "$catana" "$c" --help >"$tmp/$c.help" || fail "catana $c --help: exit status $?"
  for opt in $(grep -o -- '--[a-z][a-zA-Z-]*' "$tmp/$c.help" | sort -u); do
    grep -qF -- "$opt" "$tmp/page" || fail "docs/catana.1 lacks option $opt of $c"
  done
done
for opt in --help -h --version -V; do
  grep -qF -- "$opt" "$tmp/page" || fail "docs/catana.1 lacks the global option $opt"
done
for status in 0 1 2; do
  grep -q "^\.B $status$" "$tmp/page" || fail "docs/catana.1 lacks exit status $status"
done
if command -v groff >/dev/null; then
  LC_ALL=C.UTF-8 groff -man -Tutf8 -ww -z "$page" 2>"$tmp/groff.err"
  [ -s "$tmp/groff.err" ] && fail "groff warns on docs/catana.1: $(cat "$tmp/groff.err")"
fi
finish cli_manpage
