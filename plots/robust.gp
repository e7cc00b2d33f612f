# robust.gp -- the braking-interval exponent (maximum likelihood) over the paper's parameter ranges.
# SPDX-License-Identifier: MIT
load (exists("scriptdir") ? scriptdir : "") . "common.gp"
if (!exists("outbase")) outbase = "robust"
f = datadir . "robust.dat"
set xlabel "run (one parameter changed from the paper's values)"
set ylabel "exponent alpha of n(tau) ~ tau^{-alpha}"
set key top left
set xtics rotate by -45
set yrange [0:*]
set title "Robustness, N = 190: maximum-likelihood and least-squares exponents (paper: 2.2 +- 0.1, no qualitative change)"
plotcmd = "plot f using 0:3:4:xtic(stringcolumn(1).' = '.stringcolumn(2)) with yerrorbars pt 7 title 'maximum likelihood (bootstrap of the replicas)', " . \
  "f using 0:15:16 with yerrorbars pt 5 title 'least squares of n(tau)', 2.2 with lines dt 2 lc 'black' title 'paper'"
load scriptdir . "render.gp"
