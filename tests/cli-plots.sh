#!/bin/sh
# SPDX-License-Identifier: MIT
# cli-plots.sh -- what the figures draw, read back from gnuplot's table mode: no value at a search bound drawn as a measurement (robust), every point on the plot (flow), the fit the title quotes drawn (fig03), cars as squares (fig10), a dark v = 5 (space-time palette).
. "${srcdir:-.}/tests/cli-lib.sh"
command -v gnuplot > /dev/null || { echo "no gnuplot: skipped"; exit 77; }
cd "$tmp" || exit 99
"$JAMLAB" figure robust flow fig03 fig10 fig09 --scale smoke --outdir figs > /dev/null 2>&1 ||
  { fail "figure --scale smoke failed"; finish; }
cd figs || exit 99
# table NAME: the points of every curve of NAME.gp, as gnuplot would draw them
table() { gnuplot -e "set table '$1.tab'" "$1.gp" > /dev/null 2>&1 || fail "gnuplot $1.gp in table mode"; }

# robust: rows with alpha at its bound are not drawn as measurements, but as
# the bound marker; rows with xmin at its bound carry the xmin marker
# (a smoke run may have no fit at a bound: row 2 is set to one, alpha 8)
checks=$((checks + 1))
awk '!/^#/ && NF { r++; if (r == 2) { $3 = 8; $9 = 1 } } { print }' robust.dat > r.tmp && mv r.tmp robust.dat
table robust
awk '!/^#/ && NF { r++; print r, $9, $8 }' robust.dat > bounds
awk -v want="$(awk '$2 != 0 { printf "%d,", $1 }' bounds)" '
  /^# Curve title:/ { t = $0; k = 0; next }
  /^#/ || !NF { next }
  { k++ }
  t ~ /maximum likelihood/ && $NF == "i" { drawn[k] = 1 }
  t ~ /alpha at the search bound/ && $NF == "i" { marked[k] = 1 }
  END { n = split(want, w, ",")
        for (i = 1; i < n; i++) { if (drawn[w[i]]) print "row " w[i] " at the bound drawn as a measurement"
                                  if (!marked[w[i]]) print "row " w[i] " at the bound not marked" }
        for (k in marked) if (index("," want, "," k ",") == 0) print "row " k " marked but not at the bound" }' \
  robust.tab > bad
[ -s bad ] && fail "robust.png: $(cat bad)"
# flow: no point of any curve outside the plot (gnuplot's type 'o')
checks=$((checks + 1))
table flow
grep -q ' o$' flow.tab && fail "flow.png: points outside the plot: $(grep -c ' o$' flow.tab)"
# fig03: both panels draw the fit their titles quote
checks=$((checks + 1))
table fig03
[ "$(grep -c '^# Curve title: "the fit (L = ' fig03.tab)" -ge 2 ] || fail "fig03.png: the fit its titles quote is not drawn"
# fig10: cars are squares (points), not 1-pixel dots
checks=$((checks + 1))
grep -q "using 3:1 with points pt 5" fig10.gp || fail "fig10.png: cars are not drawn as squares"
grep -q "with dots" fig10.gp && fail "fig10.png: drawn with dots"
# the space-time palette: v = 5 (0.5 of the colour range 0..10) is dark
checks=$((checks + 1))
pal=$(grep '^set palette defined' fig09.gp)
[ -n "$pal" ] || fail "fig09.gp: no palette"
gnuplot -e "$pal; set table 'pal.tab'; test palette" > /dev/null 2>&1
lum=$(awk '/Curve title: "NTSC"/ { f = 1; next } f && !/^#/ && NF && $1 >= 0.49 && $1 <= 0.51 { s += $2; n++ }
  END { if (n) printf "%.3f", s / n }' pal.tab)
awk -v l="$lum" 'BEGIN { exit !(l != "" && l < 0.4) }' ||
  fail "space-time palette: v = 5 has luminance '$lum' (want below 0.4 against white)"
finish
