#!/bin/sh
# gallery.sh -- write figures/index.html: every figure with its caption, the paper's figure and the command behind it.
# Usage: sh gallery.sh DATADIR > index.html (run in the build tree after make figures).
set -eu
d=${1:-data}
cmd() { sed -n 's/^# command: //p' "$1" 2>/dev/null | head -n 1 | sed 's/&/\&amp;/g; s/</\&lt;/g'; }
version=$(sed -n 's/^# \(jamlab [0-9.]*\)$/\1/p' "$d/fig03.dat" | head -n 1)
cat <<HEAD
<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8"><title>jamlab figures</title>
<style>body{font-family:sans-serif;max-width:1100px;margin:2em auto;padding:0 1em}
figure{margin:2em 0;border-top:1px solid #ccc;padding-top:1em}img{max-width:100%}
code{font-size:85%;background:#f4f4f4;padding:0 .2em}</style></head><body>
<h1>jamlab figures</h1>
<p>Made by <code>make figures</code> ($version). The numbers behind them, claim by claim:
<a href="REPORT.md">the reproduction report</a>. Each figure's data is in <code>data/</code>.</p>
HEAD
# name|paper figure|caption|data file whose command made it
while IFS='|' read -r name paper caption data; do
  [ -n "$name" ] || continue
  [ -f "$name.png" ] || [ -f "figures/$name.png" ] || continue
  printf '<figure id="%s"><img src="%s.png" alt="%s"><figcaption><b>%s.</b> %s<br>Command: <code>%s</code> (<a href="%s.pdf">PDF</a>)</figcaption></figure>\n' \
    "$name" "$name" "$paper" "$paper" "$caption" "$(cmd "$d/$data")" "$name"
done <<'EOF_FIGS'
fig01|Fig. 1|Parallel update, rho = 0.27, vmax = L = 70: from a random start to the steady state, five more steps, a disturbance and its relaxation.|fig01.dat
fig02|Fig. 2|Left circular update, rho = 0.3, vmax = L = 70: all cars end in one cluster moving at L - N.|fig02.dat
fig03|Fig. 3|Transient and damage times, parallel update, vmax = inf, against density, one line per ring size, with the fitted exponents.|fig03.dat
fig04|Fig. 4|The same for the left circular update, with the paper's formulas (L-N) - L/(N+1) and 3 - 1/N.|fig04.dat
fig05|Fig. 5|Parallel update, vmax = 5, rho = 0.1 below rho_c: gaps, every car at vmax.|fig05.dat
fig06|Fig. 6|Transient and damage times, parallel update, vmax = 5: the peak at rho_c = 1/6.|fig06.dat
fss|Finite-size scaling|tau_t and tau_d at rho_c = 1/6 against L, with fitted exponents.|fss.dat
left5|Left circular, vmax = 5|tau_t against L at fixed density: independent of L.|left5.dat
flow|Throughput diagram|Steady flow against density for the three updates, beside min(5 rho, 1 - rho).|flow_p5.dat
fig07|Fig. 7|Outflow from a jam on an open road: every car at v = 5, six cells behind the next.|fig07.dat
fig08|Fig. 8|Open road from a dense start, cars entering at vmax from outside, no forced acceleration: lower flow.|fig08.dat
fig09|Fig. 9|As Fig. 8 with forced acceleration of the leftmost car: the critical state, and a disturbance travelling left while its gap travels right.|fig09.dat
fig10|Fig. 10|The continuous model: 61 cars behind a slow leader on a ring of 1024.|fig10.dat
fig11|Fig. 11|The first 4200 steps in the frame of the leading car.|fig11.dat
fig12|Fig. 12|The distribution n(tau) of times between braking events of the last car, N = 190 and 1900, with both fits.|fig12_1900.dat
chaos|Chaos against round-off|Distance between float and double runs, and between rings of L and L + 1.|chaos.dat
robust|Robustness|The braking-interval exponent over the paper's parameter ranges.|robust.dat
EOF_FIGS
echo '</body></html>'
