# cli-lib.sh -- helpers sourced by the command-line tests.
# SPDX-License-Identifier: MIT
# JAMLAB is set by the test harness (tests/local.mk); standalone use:
#   JAMLAB=./jamlab sh tests/cli-basic.sh
: "${JAMLAB:?set JAMLAB to the jamlab program}"
tmp=$(mktemp -d "${TMPDIR:-/tmp}/jamlab-cli.XXXXXX") || exit 99
trap 'rm -rf "$tmp"' EXIT
failures=0
checks=0

fail() { echo "FAIL: $*" >&2; failures=$((failures + 1)); }

# expect_status WANT DESCRIPTION -- ARGS...: run jamlab ARGS, compare the exit status.
expect_status() {
  want=$1; what=$2; shift 3
  checks=$((checks + 1))
  "$JAMLAB" "$@" >"$tmp/out" 2>"$tmp/err"
  got=$?
  [ "$got" -eq "$want" ] || fail "$what: exit $got, want $want (jamlab $*)"
}

# expect_stop WHAT PREFIX MAXMS -- ARGS...: start jamlab ARGS in the
# background (in the current directory), send SIGINT after half a second;
# it must exit 130 (killed after 5 s otherwise), leave no file whose name
# starts with PREFIX, print the one-line stop message and, if MAXMS > 0,
# stop within MAXMS milliseconds.
expect_stop() {
  what=$1 prefix=$2 maxms=$3; shift 4
  checks=$((checks + 1))
  "$JAMLAB" "$@" 2> err &
  pid=$!
  sleep 0.5
  t0=$(date +%s%N)
  kill -INT "$pid"
  n=0
  while kill -0 "$pid" 2>/dev/null && [ "$n" -lt 50 ]; do sleep 0.1; n=$((n + 1)); done
  kill -KILL "$pid" 2>/dev/null
  wait "$pid"
  got=$?
  ms=$(( ($(date +%s%N) - t0) / 1000000 ))
  [ "$got" -eq 130 ] || fail "SIGINT to $what: exit $got, want 130"
  [ "$maxms" -eq 0 ] || [ "$ms" -le "$maxms" ] || fail "SIGINT to $what: took $ms ms to stop"
  ls | grep -q "^$prefix" && fail "SIGINT to $what: left $(ls | grep "^$prefix")"
  grep -q "stopped by SIGINT; no output written" err || fail "SIGINT to $what: $(cat err)"
}

# expect_bad_inputs: read "description|arguments" lines on stdin; each run
# `jamlab ARGS -o bad.dat` must exit 2 with one line on stderr and no file.
expect_bad_inputs() {
  while IFS='|' read -r what args; do
    [ -n "$what" ] || continue
    checks=$((checks + 1))
    # shellcheck disable=SC2086
    "$JAMLAB" $args -o "$tmp/bad.dat" > "$tmp/out" 2> "$tmp/err"
    got=$?
    [ "$got" -eq 2 ] || fail "$what: exit $got, want 2 (jamlab $args)"
    [ "$(wc -l < "$tmp/err")" -eq 1 ] || fail "$what: stderr is not one line"
    [ -e "$tmp/bad.dat" ] && fail "$what: wrote bad.dat"
    rm -f "$tmp/bad.dat"
  done
}

# rerun_from_header FILE: run the command recorded in FILE's "# command:"
# line (a table written to standard output) and compare the bytes.
rerun_from_header() {
  checks=$((checks + 1))
  line=$(sed -n 's/^# command: jamlab //p' "$1" | head -n 1)
  [ -n "$line" ] || { fail "$1: no '# command: jamlab' line"; return; }
  eval "\"\$JAMLAB\" $line" > "$1.rerun" 2>/dev/null || fail "$1: re-running '$line' failed"
  cmp -s "$1" "$1.rerun" || fail "$1: re-running its recorded command gives other bytes"
}

finish() {
  echo "$checks checks, $failures failures"
  [ "$failures" -eq 0 ]
  exit $?
}
