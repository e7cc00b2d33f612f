#!/bin/sh
# cli-examples.sh -- the example programs, built on the public headers alone, run and pass their own checks.
# SPDX-License-Identifier: MIT
. "${srcdir:-.}/tests/cli-lib.sh"
top=$(dirname "$JAMLAB")

# cautious: a rule descriptor in the user's program, through the ensemble and
# the detector; its flows must follow min(5 rho, 1 - 2 rho) exactly
checks=$((checks + 1))
if "$top/examples/cautious" > "$tmp/cautious" 2> "$tmp/err"; then
  tail -n 1 "$tmp/cautious" | grep -q 'both throughput laws hold' || fail "cautious: no verdict line"
  test "$(grep -c '^cautious ' "$tmp/cautious")" -eq 10 || fail "cautious: not 10 densities"
else
  fail "cautious exited $?: $(tail -n 3 "$tmp/cautious" "$tmp/err")"
fi

# ensemble: <tau_d> = 3 - 1/N, and the same bytes on 1 thread
checks=$((checks + 1))
if OMP_NUM_THREADS=2 "$top/examples/ensemble" > "$tmp/ensemble" 2> "$tmp/err"; then
  grep -q '^# N = 20 on 1 thread: every sample' "$tmp/ensemble" || fail "ensemble: no thread check"
  tail -n 1 "$tmp/ensemble" | grep -q 'within the errors at every N' || fail "ensemble: no verdict"
else
  fail "ensemble exited $?: $(tail -n 3 "$tmp/ensemble" "$tmp/err")"
fi

# the umbrella header is valid C++ too (extern "C" guards, no C-only syntax)
cxx=${CXX:-c++}
if command -v "$cxx" > /dev/null 2>&1; then
  checks=$((checks + 1))
  printf '#include <jamlab.h>\nint main() { return jam_rule_find("left") == &jam_rule_left ? 0 : 1; }\n' \
    > "$tmp/api.cc"
  "$cxx" -Wall -Wextra -Werror -fsyntax-only -I"$top/api/jamlab" "$tmp/api.cc" 2> "$tmp/err" ||
    fail "jamlab.h does not compile as C++: $(head -n 3 "$tmp/err")"
fi

[ "$failures" -eq 0 ] || exit 1
echo "cli-examples: $checks checks passed"
