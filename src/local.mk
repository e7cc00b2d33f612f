## src/local.mk -- the model library and the jamlab program (included by Makefile.am).

src_libjam_a_SOURCES = \
	src/jam_status.c src/jam_status.h \
	src/jam_rng.c src/jam_rng.h \
	src/jam_ring.c src/jam_ring.h \
	src/jam_update.c src/jam_update.h \
	src/jam_steady.c src/jam_steady.h \
	src/jam_diagram.c src/jam_diagram.h \
	src/jam_dat.c src/jam_dat.h \
	src/jam_stats.c src/jam_stats.h \
	src/jam_ensemble.c src/jam_ensemble.h \
	src/jam_measure.c src/jam_measure.h \
	src/jam_table.c src/jam_table.h \
	src/jam_open.c src/jam_open.h \
	src/jam_cont.c src/jam_cont.h src/jam_cont_impl.h \
	src/jam_platoon.c src/jam_platoon.h \
	src/jam_openrun.c src/jam_openrun.h \
	src/jam_kernel.h

jamlab_SOURCES = \
	src/jamlab.c src/jam_cmd.h \
	src/jam_cli.c src/jam_cli.h \
	src/jam_gridcli.c src/jam_gridcli.h \
	src/jam_gpscript.c src/jam_gpscript.h \
	src/jam_figure.c src/jam_figure.h \
	src/jam_report.c src/jam_report.h \
	src/cmd_spacetime.c src/cmd_transient.c src/cmd_flow.c \
	src/cmd_open.c src/cmd_platoon.c src/cmd_fit.c src/cmd_bench.c src/cmd_figure.c \
	src/cmd_report.c
nodist_jamlab_SOURCES = src/plots_gp.h
jamlab_LDADD = src/libjam.a $(LIBS)
# where `make install` puts the gnuplot scripts (shown by jamlab figure --help)
jamlab_CPPFLAGS = $(AM_CPPFLAGS) -DPKGDATADIR='"$(pkgdatadir)"'

# Every gnuplot script of plots/, embedded in the program for `jamlab
# figure` and `--gnuplot` (a generated file, so it lives in the build tree;
# PLOT_GP_FILES is in plots/local.mk).
BUILT_SOURCES += src/plots_gp.h
CLEANFILES += src/plots_gp.h
src/plots_gp.h: $(PLOT_GP_FILES:%=$(top_srcdir)/%)
	$(AM_V_GEN)$(MKDIR_P) src && { \
	  echo '/* plots_gp.h -- generated from the plots/ scripts; do not edit. */'; \
	  echo 'static const struct { const char *name, *text; } plot_scripts[] = {'; \
	  for f in $(PLOT_GP_FILES); do \
	    echo "  {\"$${f#plots/}\","; \
	    sed -e 's/\\/\\\\/g' -e 's/"/\\"/g' -e 's/^/   "/' -e 's/$$/\\n"/' $(top_srcdir)/$$f; \
	    echo '  },'; \
	  done; \
	  echo '};'; } > $@-t && mv -f $@-t $@
# 'make jamlab' alone does not build BUILT_SOURCES: say who needs the header.
src/jamlab-jam_gpscript.$(OBJEXT): src/plots_gp.h
