#!/bin/sh
# cli-options.sh -- GNU option conventions, the same for every command (one parser, src/jam_opt.c).
# SPDX-License-Identifier: MIT
. "${srcdir:-.}/tests/cli-lib.sh"

# --name=value and --name value, and an unambiguous abbreviation, give the
# same diagram as the full spelling
"$JAMLAB" spacetime --length 40 --density 0.25 --steps 5 | sed 1d > "$tmp/a"
"$JAMLAB" spacetime --length=40 --dens=0.25 --st 5 | sed 1d > "$tmp/b"
checks=$((checks + 1))
cmp -s "$tmp/a" "$tmp/b" || fail "--opt=value or an abbreviation changed the diagram"

# an ambiguous abbreviation: exit 2, one line naming the candidates
expect_status 2 "ambiguous abbreviation" -- spacetime --d 3
grep -q "option '--d' is ambiguous; possibilities: --density --disturb --dat" "$tmp/err" ||
  fail "ambiguous: $(cat "$tmp/err")"
test "$(wc -l < "$tmp/err")" -eq 1 || fail "ambiguous: more than one line"
# a flag given a value, a missing value, an unknown option
expect_status 2 "flag with a value" -- transient --help=yes
grep -q "option '--help' takes no value" "$tmp/err" || fail "flag value: $(cat "$tmp/err")"
expect_status 2 "missing value" -- flow --length
grep -q "option '--length' needs a value" "$tmp/err" || fail "missing value: $(cat "$tmp/err")"
expect_status 2 "unknown option" -- bench --frobnicate
grep -q "unknown option '--frobnicate'" "$tmp/err" || fail "unknown: $(cat "$tmp/err")"
# '--' ends the options: what follows is an operand, which spacetime refuses
expect_status 2 "operand after --" -- spacetime -- --length
grep -q "unexpected argument '--length'" "$tmp/err" || fail "--: $(cat "$tmp/err")"
# out-of-range numbers name the limit
expect_status 2 "integer above its limit" -- spacetime --length 1000000000
grep -q -- "--length: 1000000000 is above the limit 100000000" "$tmp/err" ||
  fail "limit: $(cat "$tmp/err")"
expect_status 2 "not an integer" -- transient --samples 1.5
grep -q -- "--samples: '1.5' is not an integer" "$tmp/err" || fail "integer: $(cat "$tmp/err")"
expect_status 2 "real below its limit" -- spacetime --density 0
grep -q -- "--density: 0 is at the limit 0 (allowed: (0, 1])" "$tmp/err" ||
  fail "real: $(cat "$tmp/err")"
# a choice lists its values; --threads has one cap everywhere
expect_status 2 "bad choice" -- flow --init-speed fast
grep -q -- "--init-speed: 'fast' is not one of 'ring', 'vmax'" "$tmp/err" ||
  fail "choice: $(cat "$tmp/err")"
for cmd in transient flow bench; do
  expect_status 2 "$cmd --threads cap" -- $cmd --threads 100000
  grep -q -- "--threads: 100000 is above the limit 1024" "$tmp/err" ||
    fail "$cmd threads: $(cat "$tmp/err")"
done

# --version and --help in the GNU standards' form, on every level
for cmd in "" spacetime transient flow figure bench; do
  expect_status 0 "$cmd --version" -- $cmd --version
  head -n 1 "$tmp/out" | grep -q '^jamlab [0-9][0-9.]*$' || fail "$cmd --version: first line"
  sed -n 2p "$tmp/out" | grep -q '^Copyright (C) ' || fail "$cmd --version: no copyright line"
  grep -q '^License MIT' "$tmp/out" || fail "$cmd --version: no licence line"
done
for cmd in "" spacetime transient flow figure bench; do
  expect_status 0 "$cmd --help" -- $cmd --help
  grep -q '^Report bugs to: <.*@.*>$' "$tmp/out" || fail "$cmd --help: no bug-report line"
  grep -q '^jamlab home page: <' "$tmp/out" || fail "$cmd --help: no home page line"
done

[ "$failures" -eq 0 ] || exit 1
echo "cli-options: $checks checks passed"
