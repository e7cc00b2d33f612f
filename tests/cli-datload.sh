#!/bin/sh
# SPDX-License-Identifier: MIT
# cli-datload.sh -- every .dat of every figure reads as the README says: numpy.loadtxt and pandas.read_csv when installed, else awk.
. "${srcdir:-.}/tests/cli-lib.sh"
cd "$tmp" || exit 99
"$JAMLAB" figure all --scale smoke --outdir figs > /dev/null 2>&1 || fail "figure all --scale smoke failed"
"$JAMLAB" spacetime --steps 5 --dat figs/s.dat > /dev/null
"$JAMLAB" fit --mle --x tau --count count --boot 5 --gof 5 figs/fig12_190.dat -o figs/mle.dat 2> /dev/null
"$JAMLAB" bench --reps 1 --seconds 0.005 -o figs/bench.dat 2> /dev/null
py=
for p in python3 /usr/bin/python3; do
  if command -v "$p" > /dev/null 2>&1 && "$p" -c 'import numpy, pandas' 2> /dev/null; then py=$p; break; fi
done
[ -n "$py" ] || echo "numpy/pandas not installed: the rows are checked with awk only"
n=0
for f in figs/*.dat; do
  checks=$((checks + 1))
  n=$((n + 1))
  ncol=$(sed -n 's/^# columns: //p' "$f" | head -n 1 | wc -w)
  nrow=$(grep -vc '^#' "$f")
  [ "$ncol" -gt 0 ] || { fail "$f: no '# columns:' line"; continue; }
  # every row: as many numeric fields (nan included) as the columns line names, no leading space
  got=$(awk -v n="$ncol" '!/^#/ { rows++; if (NF != n || /^[ \t]/) bad = 1
      for (i = 1; i <= NF; i++) if ($i !~ /^-?([0-9.]+([eE][-+]?[0-9]+)?|nan|inf)$/) bad = 1 }
    END { if (bad) print "bad"; else print rows + 0, n }' "$f")
  [ "$got" = "$nrow $ncol" ] || fail "$f: awk reads '$got', want '$nrow $ncol' rows and columns"
  if [ -n "$py" ]; then
    # the README's two recipes: numpy.loadtxt, and pandas with the names of '# columns:'
    got=$("$py" - "$f" <<'EOF_PY'
import sys, numpy, pandas
f = sys.argv[1]
a = numpy.loadtxt(f, ndmin=2)
names = next(l for l in open(f) if l.startswith('# columns:')).split()[2:]
d = pandas.read_csv(f, sep=r'\s+', comment='#', header=None, names=names)
ok = a.shape == d.shape and list(d.columns) == names
print(a.shape[0], a.shape[1], 'ok' if ok else 'pandas differs %s' % (d.shape,))
EOF_PY
)
    [ "$got" = "$nrow $ncol ok" ] || fail "$f: numpy/pandas read '$got', want '$nrow $ncol ok'"
  fi
done
[ "$n" -ge 30 ] || fail "only $n .dat files to read"
finish
