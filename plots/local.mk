## plots/local.mk -- 'make figures': data/*.dat, figures/*.{png,pdf} and figures/REPORT.md in the build tree.

JAMLAB_RUN = ./jamlab$(EXEEXT)

# The runs behind each figure, with the paper's parameters (see the captions).
FIG01_ARGS = spacetime --update parallel --length 70 --density 0.27 --vmax inf --disturb --seed 1
FIG02_ARGS = spacetime --update left --length 70 --density 0.3 --vmax inf --until-steady --after 5 --seed 1
FIG05_ARGS = spacetime --update parallel --length 70 --density 0.1 --vmax 5 --until-steady --after 10 --seed 1
FIG07_ARGS = open --inject none --forced none --init jam --length 100 --jam 50 --steps 60 --point 75 --measure-from 10
FIG08_ARGS = open --inject outside --forced none --init jam --length 100 --steps 200 --point 50 --measure-from 120
FIG09_ARGS = open --inject outside --forced leftmost --init jam --length 100 --steps 260 --point 60 --measure-from 130 --disturb 180
OPENVAR_ARGS = open --variants --length 400 --steps 2000 --samples 20 --seed 10
# The continuous model. SCALE=paper runs Fig. 12 for N = 1900 at the paper's
# statistics (256 replicas, 3e5 transient + 1.1e6 measured steps; about 150 s on 2 cores).
FIG10_ARGS = platoon --cars 61 --length 1024 --steps 5600 --trace-every 4
FIG11_ARGS = platoon --cars 61 --length 1024 --steps 4200 --trace-every 3
FIG12_190_ARGS = platoon --cars 190 --replicas 32 --transient 100000 --steps 1000000 --seed 12
FIG12_1900_ARGS = platoon --cars 1900 $(if $(filter paper,$(SCALE)),--replicas 256 --transient 300000 --steps 1100000,--replicas 16 --transient 100000 --steps 400000) --seed 12
CHAOS_ARGS = platoon --cars 61 --length 1024 --steps 2000
CLOSED_ARGS = platoon --cars 61 --steps 100000 --trace-every 100 --perturb 0.5 --seed 14
ROBUST_ARGS = --cars 190 --replicas 16 --transient 50000 --steps 500000 --boot 50 --seed 13
FIG_SIZES = 100,200,400,800,1600
FIG03_ARGS = transient --update parallel --vmax inf --length $(FIG_SIZES) --density 0.02:0.9:0.02 --samples 2000 --seed 3
FIG03L_ARGS = transient --update parallel --vmax inf --length 1600,6400,25600 --density 0.01,0.02,0.04,0.08,0.16,0.32 --samples 1000 --seed 3
FIG04_ARGS = transient --update left --vmax inf --length $(FIG_SIZES) --density 0.02:0.9:0.02 --samples 500 --seed 4
FIG06_ARGS = transient --update parallel --vmax 5 --length $(FIG_SIZES) --density 0.02:0.16:0.02,0.16666666666666666,0.18:0.5:0.02 --samples 2000 --seed 6
FSS_ARGS = transient --update parallel --vmax 5 --length 240,480,960,1920,3840,7680,15360 --density 0.16666666666666666 --samples 1000 --seed 7
LEFT5_ARGS = transient --update left --vmax 5 --length 100,200,400,800,1600,3200,6400 --density 0.1,0.3,0.5 --samples 2000 --seed 8
FLOW_P5_ARGS = flow --update parallel --vmax 5 --length 1000 --density 0.02:0.16:0.02,0.16666666666666666,0.18:0.98:0.02 --samples 50 --seed 9
FLOW_R5_ARGS = flow --update right --vmax 5 --length 1000 --density 0.02:0.16:0.02,0.16666666666666666,0.18:0.98:0.02 --samples 50 --seed 9
FLOW_L5_ARGS = flow --update left --vmax 5 --length 1000 --density 0.02:0.16:0.02,0.16666666666666666,0.18:0.98:0.02 --samples 50 --seed 9
FLOW_PI_ARGS = flow --update parallel --vmax inf --length 1000 --density 0.02:0.16:0.02,0.16666666666666666,0.18:0.98:0.02 --samples 50 --seed 9
FLOW_LI_ARGS = flow --update left --vmax inf --length 1000 --density 0.02:0.16:0.02,0.16666666666666666,0.18:0.98:0.02 --samples 50 --seed 9

SPACETIME_FIGS = fig01 fig02 fig05 fig07 fig08 fig09
PLOT_FIGS = fig03 fig04 fig06 fss left5 flow fig10 fig11 fig12 chaos robust
ALL_FIGS = $(SPACETIME_FIGS) $(PLOT_FIGS)
FIG_TABLES = data/fig03.dat data/fig03L.dat data/fig04.dat data/fig06.dat data/fss.dat \
	data/left5.dat data/flow_p5.dat data/flow_r5.dat data/flow_l5.dat data/flow_pi.dat \
	data/flow_li.dat data/open_variants.dat data/fig07_m.dat data/fig08_m.dat data/fig09_m.dat \
	data/fig10.dat data/fig11.dat data/fig12_190.dat data/fig12_1900.dat data/chaos.dat \
	data/robust.dat data/closed_1024.dat data/closed_400.dat
FIG_FITS = data/fig03_fit_t.dat data/fig03_fit_d.dat data/fig03_fit_th.dat data/fig03_fit_dh.dat data/fss_fit_t.dat data/fss_fit_d.dat \
	data/left5_fit.dat
FIG_DATA_FILES = $(SPACETIME_FIGS:%=data/%.dat) $(SPACETIME_FIGS:%=data/%.txt) $(FIG_TABLES) $(FIG_FITS)
FIG_IMAGE_FILES = $(ALL_FIGS:%=figures/%.png) $(ALL_FIGS:%=figures/%.pdf)
dist_pkgdata_DATA = plots/spacetime.gp plots/render.gp plots/common.gp $(ALL_FIGS:%=plots/%.gp)
EXTRA_DIST += plots/report.sh plots/robust.sh plots/gallery.sh

.PHONY: figures figures-data
figures-data: $(FIG_DATA_FILES)
figures: figures-data $(FIG_IMAGE_FILES) figures/REPORT.md figures/index.html
	@echo "figures: data in data/, images, REPORT.md and the gallery index.html in figures/"

# Space-time diagrams: one run writes the text diagram and the .dat (the .txt rides along).
data/%.txt: data/%.dat
	@test -f $@ || { rm -f $<; $(MAKE) $(AM_MAKEFLAGS) $<; }
data/fig01.dat: jamlab$(EXEEXT)
	$(AM_V_GEN)$(MKDIR_P) data && $(JAMLAB_RUN) $(FIG01_ARGS) --dat $@ --text data/fig01.txt
data/fig02.dat: jamlab$(EXEEXT)
	$(AM_V_GEN)$(MKDIR_P) data && $(JAMLAB_RUN) $(FIG02_ARGS) --dat $@ --text data/fig02.txt
data/fig05.dat: jamlab$(EXEEXT)
	$(AM_V_GEN)$(MKDIR_P) data && $(JAMLAB_RUN) $(FIG05_ARGS) --dat $@ --text data/fig05.txt

data/fig07.dat: jamlab$(EXEEXT)
	$(AM_V_GEN)$(MKDIR_P) data && $(JAMLAB_RUN) $(FIG07_ARGS) --dat $@ --text data/fig07.txt -o data/fig07_m.dat
data/fig08.dat: jamlab$(EXEEXT)
	$(AM_V_GEN)$(MKDIR_P) data && $(JAMLAB_RUN) $(FIG08_ARGS) --dat $@ --text data/fig08.txt -o data/fig08_m.dat
data/fig09.dat: jamlab$(EXEEXT)
	$(AM_V_GEN)$(MKDIR_P) data && $(JAMLAB_RUN) $(FIG09_ARGS) --dat $@ --text data/fig09.txt -o data/fig09_m.dat
data/fig07_m.dat data/fig08_m.dat data/fig09_m.dat: data/%_m.dat: data/%.dat
	@test -f $@ || { rm -f $<; $(MAKE) $(AM_MAKEFLAGS) $<; }
data/open_variants.dat: jamlab$(EXEEXT)
	$(AM_V_GEN)$(MKDIR_P) data && $(JAMLAB_RUN) $(OPENVAR_ARGS) -o $@

# The continuous model.
data/fig10.dat: jamlab$(EXEEXT)
	$(AM_V_GEN)$(MKDIR_P) data && $(JAMLAB_RUN) $(FIG10_ARGS) --trace $@
data/fig11.dat: jamlab$(EXEEXT)
	$(AM_V_GEN)$(MKDIR_P) data && $(JAMLAB_RUN) $(FIG11_ARGS) --trace $@
data/fig12_190.dat: jamlab$(EXEEXT)
	$(AM_V_GEN)$(MKDIR_P) data && $(JAMLAB_RUN) $(FIG12_190_ARGS) -o $@
data/fig12_1900.dat: jamlab$(EXEEXT)
	$(AM_V_GEN)$(MKDIR_P) data && $(JAMLAB_RUN) $(FIG12_1900_ARGS) -o $@
data/chaos.dat: jamlab$(EXEEXT)
	$(AM_V_GEN)$(MKDIR_P) data && $(JAMLAB_RUN) $(CHAOS_ARGS) --chaos $@
data/closed_1024.dat data/closed_400.dat: data/closed_%.dat: jamlab$(EXEEXT)
	$(AM_V_GEN)$(MKDIR_P) data && $(JAMLAB_RUN) $(CLOSED_ARGS) --length $* --closed $@
data/robust.dat: jamlab$(EXEEXT) $(srcdir)/plots/robust.sh
	$(AM_V_GEN)$(MKDIR_P) data && $(SHELL) $(srcdir)/plots/robust.sh $(JAMLAB_RUN) $@ $(ROBUST_ARGS)

# Ensemble tables.
data/fig03.dat: jamlab$(EXEEXT)
	$(AM_V_GEN)$(MKDIR_P) data && $(JAMLAB_RUN) $(FIG03_ARGS) -o $@
data/fig03L.dat: jamlab$(EXEEXT)
	$(AM_V_GEN)$(MKDIR_P) data && $(JAMLAB_RUN) $(FIG03L_ARGS) -o $@
data/fig04.dat: jamlab$(EXEEXT)
	$(AM_V_GEN)$(MKDIR_P) data && $(JAMLAB_RUN) $(FIG04_ARGS) -o $@
data/fig06.dat: jamlab$(EXEEXT)
	$(AM_V_GEN)$(MKDIR_P) data && $(JAMLAB_RUN) $(FIG06_ARGS) -o $@
data/fss.dat: jamlab$(EXEEXT)
	$(AM_V_GEN)$(MKDIR_P) data && $(JAMLAB_RUN) $(FSS_ARGS) -o $@
data/left5.dat: jamlab$(EXEEXT)
	$(AM_V_GEN)$(MKDIR_P) data && $(JAMLAB_RUN) $(LEFT5_ARGS) -o $@
data/flow_p5.dat: jamlab$(EXEEXT)
	$(AM_V_GEN)$(MKDIR_P) data && $(JAMLAB_RUN) $(FLOW_P5_ARGS) -o $@
data/flow_r5.dat: jamlab$(EXEEXT)
	$(AM_V_GEN)$(MKDIR_P) data && $(JAMLAB_RUN) $(FLOW_R5_ARGS) -o $@
data/flow_l5.dat: jamlab$(EXEEXT)
	$(AM_V_GEN)$(MKDIR_P) data && $(JAMLAB_RUN) $(FLOW_L5_ARGS) -o $@
data/flow_pi.dat: jamlab$(EXEEXT)
	$(AM_V_GEN)$(MKDIR_P) data && $(JAMLAB_RUN) $(FLOW_PI_ARGS) -o $@
data/flow_li.dat: jamlab$(EXEEXT)
	$(AM_V_GEN)$(MKDIR_P) data && $(JAMLAB_RUN) $(FLOW_LI_ARGS) -o $@

# Fitted exponents (jamlab fit), read by the plots and the report.
data/fig03_fit_t.dat: data/fig03L.dat
	$(AM_V_GEN)$(JAMLAB_RUN) fit --x density --y tau_t --yerr tau_t_err --group L --xmax 0.2 -o $@ $<
data/fig03_fit_d.dat: data/fig03L.dat
	$(AM_V_GEN)$(JAMLAB_RUN) fit --x density --y tau_d --yerr tau_d_err --group L --xmax 0.2 -o $@ $<
data/fig03_fit_th.dat: data/fig03.dat
	$(AM_V_GEN)$(JAMLAB_RUN) fit --x density --y tau_t --yerr tau_t_err --group L --xmin 0.2 -o $@ $<
data/fig03_fit_dh.dat: data/fig03.dat
	$(AM_V_GEN)$(JAMLAB_RUN) fit --x density --y tau_d --yerr tau_d_err --group L --xmin 0.2 -o $@ $<
data/fss_fit_t.dat: data/fss.dat
	$(AM_V_GEN)$(JAMLAB_RUN) fit --x L --y tau_t --yerr tau_t_err --xmin 1900 -o $@ $<
data/fss_fit_d.dat: data/fss.dat
	$(AM_V_GEN)$(JAMLAB_RUN) fit --x L --y tau_d --yerr tau_d_err --xmin 1900 -o $@ $<
data/left5_fit.dat: data/left5.dat
	$(AM_V_GEN)$(JAMLAB_RUN) fit --x L --y tau_t --yerr tau_t_err --group density -o $@ $<

# Images: gnuplot writes the .png and the .pdf in one go; the .pdf rides along.
GNUPLOT_CHECK = if test -z "$(GNUPLOT)"; then \
	  echo "make figures: gnuplot is missing; install it (apt-get install gnuplot-nox) and re-run ./configure" >&2; \
	  exit 1; fi
GNUPLOT_RUN = $(MKDIR_P) figures && $(GNUPLOT) -e "datadir='data/'; outbase='figures/$*'; scriptdir='$(srcdir)/plots/'"
figures/%.pdf: figures/%.png
	@test -f $@ || { rm -f $<; $(MAKE) $(AM_MAKEFLAGS) $<; }
$(SPACETIME_FIGS:%=figures/%.png): figures/%.png: data/%.dat $(srcdir)/plots/%.gp $(srcdir)/plots/spacetime.gp
	@$(GNUPLOT_CHECK)
	$(AM_V_GEN)$(GNUPLOT_RUN) -e "datafile='$<'" $(srcdir)/plots/$*.gp
figures/fig03.png: data/fig03.dat data/fig03L.dat data/fig03_fit_t.dat data/fig03_fit_d.dat
figures/fig04.png: data/fig04.dat
figures/fig06.png: data/fig06.dat
figures/fss.png: data/fss.dat data/fss_fit_t.dat data/fss_fit_d.dat
figures/left5.png: data/left5.dat data/left5_fit.dat
figures/fig10.png: data/fig10.dat
figures/fig11.png: data/fig11.dat
figures/fig12.png: data/fig12_190.dat data/fig12_1900.dat
figures/chaos.png: data/chaos.dat
figures/robust.png: data/robust.dat
figures/flow.png: data/flow_p5.dat data/flow_r5.dat data/flow_l5.dat data/flow_pi.dat data/flow_li.dat
$(PLOT_FIGS:%=figures/%.png): figures/%.png: $(srcdir)/plots/%.gp
	@$(GNUPLOT_CHECK)
	$(AM_V_GEN)$(GNUPLOT_RUN) $(srcdir)/plots/$*.gp

# The reproduction report, generated from the tables and fits.
figures/REPORT.md: $(srcdir)/plots/report.sh $(FIG_TABLES) $(FIG_FITS) data/fig01.txt
	$(AM_V_GEN)$(MKDIR_P) figures && \
	  $(SHELL) $(srcdir)/plots/report.sh data > $@-t && mv -f $@-t $@

# The gallery: every image with its caption and command.
figures/index.html: $(srcdir)/plots/gallery.sh $(FIG_IMAGE_FILES)
	$(AM_V_GEN)cd figures && $(SHELL) $(abs_srcdir)/plots/gallery.sh ../data > index.html-t && \
	  mv -f index.html-t index.html

clean-local: clean-figures
clean-figures:
	-rm -rf figures
	-rm -f $(FIG_DATA_FILES)
	-test -d data && rmdir data 2>/dev/null || true
