# fig08.gp -- Fig. 8 of Nagel and Herrmann (1993), jamlab open: open road from a dense start, cars enter at vmax from outside (inject outside, no forced acceleration).
# Called by 'make figures' with datafile, outbase and scriptdir set.
if (!exists("datafile")) datafile = "data/fig08.dat"
if (!exists("outbase")) outbase = "fig08"
if (!exists("scriptdir")) scriptdir = ""
L = 100
plottitle = "Fig. 8: open road from a dense start, cars enter at vmax from outside (inject outside, no forced acceleration)"
load scriptdir . "spacetime.gp"
