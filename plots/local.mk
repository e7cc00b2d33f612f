## plots/local.mk -- 'make figures': data/figNN.{txt,dat} and figures/figNN.{png,pdf} in the build tree.

# The runs behind each figure, with the paper's parameters (see the captions).
FIG01_ARGS = spacetime --update parallel --length 70 --density 0.27 --vmax inf --disturb --seed 1
FIG02_ARGS = spacetime --update left --length 70 --density 0.3 --vmax inf --until-steady --after 5 --seed 1
FIG05_ARGS = spacetime --update parallel --length 70 --density 0.1 --vmax 5 --until-steady --after 10 --seed 1

SPACETIME_FIGS = fig01 fig02 fig05
FIG_DATA_FILES = $(SPACETIME_FIGS:%=data/%.dat) $(SPACETIME_FIGS:%=data/%.txt)
FIG_IMAGE_FILES = $(SPACETIME_FIGS:%=figures/%.png) $(SPACETIME_FIGS:%=figures/%.pdf)
dist_pkgdata_DATA = plots/spacetime.gp $(SPACETIME_FIGS:%=plots/%.gp)

.PHONY: figures figures-data
figures-data: $(FIG_DATA_FILES)
figures: figures-data $(FIG_IMAGE_FILES)
	@echo "figures: data in data/, images in figures/"

# One run writes the text diagram and the .dat (the .txt rides along).
data/%.txt: data/%.dat
	@test -f $@ || { rm -f $<; $(MAKE) $(AM_MAKEFLAGS) $<; }
data/fig01.dat: jamlab$(EXEEXT)
	$(AM_V_GEN)$(MKDIR_P) data && ./jamlab$(EXEEXT) $(FIG01_ARGS) --dat $@ --text data/fig01.txt
data/fig02.dat: jamlab$(EXEEXT)
	$(AM_V_GEN)$(MKDIR_P) data && ./jamlab$(EXEEXT) $(FIG02_ARGS) --dat $@ --text data/fig02.txt
data/fig05.dat: jamlab$(EXEEXT)
	$(AM_V_GEN)$(MKDIR_P) data && ./jamlab$(EXEEXT) $(FIG05_ARGS) --dat $@ --text data/fig05.txt

# gnuplot writes the .png and the .pdf in one go; the .pdf rides along.
figures/%.pdf: figures/%.png
	@test -f $@ || { rm -f $<; $(MAKE) $(AM_MAKEFLAGS) $<; }
figures/%.png: data/%.dat $(srcdir)/plots/%.gp $(srcdir)/plots/spacetime.gp
	@if test -z "$(GNUPLOT)"; then \
	  echo "make figures: gnuplot is missing; install it (apt-get install gnuplot-nox) and re-run ./configure" >&2; \
	  exit 1; fi
	$(AM_V_GEN)$(MKDIR_P) figures && $(GNUPLOT) \
	  -e "datafile='$<'; outbase='figures/$*'; scriptdir='$(srcdir)/plots/'" \
	  $(srcdir)/plots/$*.gp

clean-local: clean-figures
clean-figures:
	-rm -rf figures
	-rm -f $(FIG_DATA_FILES)
	-test -d data && rmdir data 2>/dev/null || true
