#!/bin/sh
# SPDX-License-Identifier: MIT
# cli-datload.sh -- a .dat reads as the README says: numpy.loadtxt when numpy is installed, else awk.
. "${srcdir:-.}/tests/cli-lib.sh"
cd "$tmp" || exit 99
"$JAMLAB" transient --length 50,100 --density 0.2,0.4 --samples 5 -o t.dat
"$JAMLAB" spacetime --steps 5 --dat s.dat > /dev/null
for f in t.dat s.dat; do
  checks=$((checks + 1))
  ncol=$(sed -n 's/^# columns: //p' "$f" | wc -w)
  nrow=$(grep -vc '^#' "$f")
  if command -v python3 >/dev/null 2>&1 && python3 -c 'import numpy' 2>/dev/null; then
    got=$(python3 -c "import numpy; a = numpy.loadtxt('$f', ndmin=2); print(a.shape[0], a.shape[1])")
  else
    # every row: as many numeric fields (nan included) as the columns line names
    got=$(awk -v n="$ncol" '!/^#/ { rows++; if (NF != n) bad = 1; for (i = 1; i <= NF; i++) if ($i !~ /^-?([0-9.]+([eE][-+]?[0-9]+)?|nan)$/) bad = 1 }
      END { if (bad) print "bad"; else print rows, n }' "$f")
  fi
  [ "$got" = "$nrow $ncol" ] || fail "$f: read as '$got', want '$nrow $ncol' rows and columns"
done
finish
