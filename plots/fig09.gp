# fig09.gp -- Fig. 9 of Nagel and Herrmann (1993), jamlab open: as Fig. 8 with forced acceleration of the leftmost car, and a disturbance.
# Called by 'make figures' with datafile, outbase and scriptdir set.
if (!exists("datafile")) datafile = "data/fig09.dat"
if (!exists("outbase")) outbase = "fig09"
if (!exists("scriptdir")) scriptdir = ""
L = 100
plottitle = "Fig. 9: as Fig. 8 with forced acceleration of the leftmost car, and a disturbance"
load scriptdir . "spacetime.gp"
