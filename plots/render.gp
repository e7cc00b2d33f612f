# render.gp -- run the gnuplot commands in the string `plotcmd` to outbase.png and outbase.pdf.
# SPDX-License-Identifier: MIT
# Set before loading: plotcmd, outbase; optional: width, height (pixels), scale (the
# jamlab figure scale that made the data, shown in the corner).
if (!exists("width")) width = 1000
if (!exists("height")) height = 700
if (exists("scale")) set label 1001 "jamlab ".scale." scale" at screen 0.995, 0.012 right font ",8" noenhanced tc "#555555"
set terminal pngcairo size width, height font ",10"
set output outbase . ".png"
eval plotcmd
set terminal pdfcairo size (width / 100.0), (height / 100.0) font ",7"
set output outbase . ".pdf"
eval plotcmd
unset output
