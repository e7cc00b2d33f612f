# cli-lib.sh -- helpers sourced by the command-line tests.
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

finish() {
  echo "$checks checks, $failures failures"
  [ "$failures" -eq 0 ]
  exit $?
}
