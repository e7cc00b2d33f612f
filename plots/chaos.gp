# chaos.gp -- chaos versus round-off: distance between float and double runs, and between rings of L and L+1.
# SPDX-License-Identifier: MIT
load (exists("scriptdir") ? scriptdir : "") . "common.gp"
if (!exists("outbase")) outbase = "chaos"
f = datadir . "chaos.dat"
g(k) = real(system(sprintf("awk '/^# fit %s / {print $4}' '%s'", k, f)))
set logscale y
set format y "10^{%L}"
set xlabel "time step t"
set ylabel "RMS distance of the positions behind the leader"
set key bottom right
set title sprintf("N = 61, L = 1024: float vs double first differ at t = %d, exceed 0.1 at t = %d; L vs L+1 at t = %d and %d", g("onset_precision"), g("macro_precision"), g("onset_length"), g("macro_length"))
plotcmd = "plot f using 1:($2 > 0 ? $2 : NaN) with lines lw 2 title sprintf('float vs double (growth %.3f per step)', g('growth_precision')), " . \
  "f using 1:($3 > 0 ? $3 : NaN) with lines lw 2 title sprintf('L = 1024 vs 1025 (growth %.3f per step)', g('growth_length'))"
load scriptdir . "render.gp"
