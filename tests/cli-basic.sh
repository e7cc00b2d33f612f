#!/bin/sh
# SPDX-License-Identifier: MIT
# cli-basic.sh -- --help and --version on every level, unknown commands.
. "${srcdir:-.}/tests/cli-lib.sh"

expect_status 0 "top-level help" -- --help
grep -q '^Usage: jamlab COMMAND' "$tmp/out" || fail "help lacks the usage line"
grep -q 'spacetime' "$tmp/out" || fail "help does not list spacetime"
expect_status 0 "top-level version" -- --version
grep -q '^jamlab [0-9]' "$tmp/out" || fail "version line missing"
expect_status 0 "help command" -- help spacetime
grep -q -- '--until-steady' "$tmp/out" || fail "help spacetime lacks options"
for cmd in spacetime transient flow open platoon fit bench figure report; do
  expect_status 0 "$cmd --help" -- "$cmd" --help
  grep -q "^Usage: jamlab $cmd" "$tmp/out" || fail "$cmd --help: no usage"
  expect_status 0 "$cmd --version" -- "$cmd" --version
  grep -q '^jamlab [0-9]' "$tmp/out" || fail "$cmd --version: no version"
done
expect_status 2 "no command" --
expect_status 2 "unknown command" -- frobnicate
[ "$(wc -l <"$tmp/err")" -eq 1 ] || fail "unknown command: not one line on stderr"
grep -q "frobnicate" "$tmp/err" || fail "unknown command not named"
# a write error on standard output is a run-time failure
if [ -w /dev/full ]; then
  checks=$((checks + 1))
  "$JAMLAB" --help >/dev/full 2>"$tmp/err"
  [ $? -eq 1 ] || fail "--help >/dev/full does not exit 1"
  grep -q 'write error' "$tmp/err" || fail "--help >/dev/full: no message"
fi
finish
