#!/bin/sh
# SPDX-License-Identifier: MIT
# cli-readme.sh -- the README's example outputs are what the program prints ("$ jamlab ..." blocks).
. "${srcdir:-.}/tests/cli-lib.sh"
readme=${srcdir:-.}/README
[ -f "$readme" ] || { echo "no README"; exit 99; }
# Each indented "$ jamlab ARGS" line is followed by the output, indented the same, up to a blank line.
awk -v dir="$tmp" '
  /^    \$ jamlab / { n++; sub(/^    \$ jamlab /, ""); print > (dir "/cmd" n); out = dir "/want" n; printf "" > out; next }
  out && /^$/ { close(out); out = "" }
  out { sub(/^    /, ""); print >> out }' "$readme"
for c in "$tmp"/cmd*; do
  [ -f "$c" ] || { fail "README has no '\$ jamlab' example"; break; }
  n=${c##*/cmd}
  checks=$((checks + 1))
  # shellcheck disable=SC2046
  (cd "$tmp" && eval "\"\$JAMLAB\" $(cat "$c")") > "$tmp/got$n" 2>/dev/null || fail "README example $n: jamlab $(cat "$c") failed"
  cmp -s "$tmp/got$n" "$tmp/want$n" || fail "README example $n: jamlab $(cat "$c") prints something else"
done
finish
