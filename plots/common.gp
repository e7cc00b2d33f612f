# common.gp -- defaults shared by the figure scripts (data directory, output, a value from a .dat).
# SPDX-License-Identifier: MIT
if (!exists("datadir")) datadir = "data/"
if (!exists("scriptdir")) scriptdir = ""
# fitval(file, col): column col of the last data row of a jamlab .dat (e.g. a fit)
fitval(file, col) = real(system(sprintf("awk '!/^#/ && NF {v = $%d} END {print v}' '%s'", col, file)))
# param(file, name): the value of "# param name = value" in a jamlab .dat header
param(file, name) = system(sprintf("sed -n 's/^# param %s = //p' '%s' | head -n 1", name, file))
# sizesof(file): the distinct values of the first column (L) of a table, in order
sizesof(file) = system(sprintf("awk '!/^#/ && NF && !seen[$1]++ {printf \"%%s \", $1}' '%s'", file))
set key top right box opaque
set grid
set tics out nomirror
