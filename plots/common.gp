# common.gp -- defaults shared by the figure scripts (data directory, output, a value from a .dat).
if (!exists("datadir")) datadir = "data/"
if (!exists("scriptdir")) scriptdir = ""
# fitval(file, col): column col of the last data row of a jamlab .dat (e.g. a fit)
fitval(file, col) = real(system(sprintf("awk '!/^#/ && NF {v = $%d} END {print v}' '%s'", col, file)))
set key top right box opaque
set grid
set tics out nomirror
