# spacetime.gp -- draw a jamlab space-time .dat (columns t car x v) as PNG and PDF, time downward.
# SPDX-License-Identifier: MIT
# Set before loading: datafile, outbase; optional: L (cells), plottitle, scale.
# Each car is a square at its cell at the start of step t, coloured by the
# speed it takes in that step (speeds above 9, the text diagram's "*", share
# the top colour); time runs downward as in the paper.
if (!exists("datafile")) datafile = "spacetime.dat"
if (!exists("outbase")) outbase = "spacetime"
if (!exists("plottitle")) plottitle = "jamlab space-time diagram"
stats datafile using 3:1 nooutput
if (!exists("L")) L = int(STATS_max_x) + 1
tmin = int(STATS_min_y)
tmax = int(STATS_max_y)
nt = tmax - tmin + 1
px = 1200.0 / L
if (px > 12) px = 12
if (px * nt > 2400) px = 2400.0 / nt
if (px < 1) px = 1
width = int(L * px) + 220
height = int(nt * px) + 160
set xrange [-0.5:L - 0.5]
set yrange [tmax + 0.5:tmin - 0.5]
set xlabel "cell (cars move to the right)"
set ylabel "time step t"
set cblabel "speed v (cells/step)"
set title plottitle noenhanced
# positions are speeds (cbrange 0..10): every speed up to vmax = 5 dark enough to
# stand out against the white road, 5 a saturated dark red, faster ones to black
set palette defined (0 "#08306b", 1 "#2171b5", 2 "#238b45", 3 "#b8860b", 4 "#e6550d", 5 "#a50f15", 10 "#000000")
set cbrange [0:10]
set cbtics 0, 1, 9
set cbtics add ("*" 10)
set style fill solid 1.0 noborder
unset key
set tics out nomirror
plotcmd = "plot datafile using 3:1:(0.5):(0.5):4 with boxxyerror lc palette"
if (exists("scale")) set label 1001 "jamlab ".scale." scale" at screen 0.995, 0.012 right font ",8" noenhanced tc "#555555"
set terminal pngcairo size width, height font ",10"
set output outbase . ".png"
eval plotcmd
set terminal pdfcairo size (width / 100.0), (height / 100.0) font ",8"
set output outbase . ".pdf"
eval plotcmd
unset output
