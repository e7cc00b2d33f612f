# render.gp -- run the gnuplot commands in the string `plotcmd` to outbase.png and outbase.pdf.
# Set before loading: plotcmd, outbase; optional: width, height (pixels).
if (!exists("width")) width = 1000
if (!exists("height")) height = 700
set terminal pngcairo size width, height font ",10"
set output outbase . ".png"
eval plotcmd
set terminal pdfcairo size (width / 100.0), (height / 100.0) font ",7"
set output outbase . ".pdf"
eval plotcmd
unset output
