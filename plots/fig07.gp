# fig07.gp -- Fig. 7 of Nagel and Herrmann (1993), jamlab open: outflow from a jam (open road, nothing enters): v = 5 at spacing 6.
# Called by 'make figures' with datafile, outbase and scriptdir set.
if (!exists("datafile")) datafile = "data/fig07.dat"
if (!exists("outbase")) outbase = "fig07"
if (!exists("scriptdir")) scriptdir = ""
L = 100
plottitle = "Fig. 7: outflow from a jam (open road, nothing enters): v = 5 at spacing 6"
load scriptdir . "spacetime.gp"
