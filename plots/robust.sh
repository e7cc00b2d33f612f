#!/bin/sh
# robust.sh -- the braking-interval exponent over the paper's parameter ranges, one parameter at a time.
# Usage: sh robust.sh JAMLAB OUT.dat [PLATOON_ARGS...]; every number comes from jamlab platoon.
set -eu
jamlab=$1 out=$2
shift 2
tmp=$(mktemp "${out}.tmpXXXXXX")
trap 'rm -f "$tmp" "$tmp.one"' EXIT
{
  echo "# $("$jamlab" --version | head -n 1)"
  echo "# command: sh robust.sh $* (one jamlab platoon run per row, the others at the paper's values)"
  echo "# param base = $*"
  echo "# columns: parameter value mle_alpha mle_err xmin ls_a ls_err intervals"
} > "$tmp"
for pv in alpha=0.1 alpha=0.3 alpha=0.5 alpha=0.6 beta=2 beta=3 beta=5 gamma=0.08 gamma=0.1 \
          gamma=0.12 v-lead=4.5 v-lead=4.9 v-lead=4.99999; do
  p=${pv%%=*} v=${pv#*=}
  "$jamlab" platoon "$@" "--$p=$v" -o "$tmp.one"
  awk -v p="$p" -v v="$v" '
    /^# fit mle / { m = $4; e = $5; x = $10; sub(/,/, "", x) } /^# fit ls_n_tau / { a = $4; ae = $5 }
    /intervals: / { match($0, /intervals: [0-9]+/); n = substr($0, RSTART + 11, RLENGTH - 11) }
    END { printf "%s %s %s %s %s %s %s %s\n", p, v, m, e, x, a, ae, n }' "$tmp.one" >> "$tmp"
done
mv -f "$tmp" "$out"
