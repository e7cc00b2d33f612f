## src/local.mk -- the jamlab program and its command layer (included by Makefile.am).
# SPDX-License-Identifier: MIT

jamlab_SOURCES = \
	src/jamlab.c src/jam_cmd.c src/jam_cmd.h \
	src/jam_cli.c src/jam_cli.h src/jam_opt.c src/jam_opt.h src/jam_out.c src/jam_out.h \
	src/jam_gridcli.c src/jam_gridcli.h \
	src/jam_progress.c src/jam_progress.h \
	src/jam_gpscript.c src/jam_gpscript.h \
	src/jam_figure.c src/jam_figure.h \
	src/jam_report.c src/jam_report.h \
	src/cmd_spacetime.c src/cmd_transient.c src/cmd_flow.c \
	src/cmd_open.c src/cmd_platoon.c src/cmd_fit.c src/cmd_bench.c src/cmd_figure.c \
	src/cmd_report.c
nodist_jamlab_SOURCES = src/plots_gp.h
jamlab_LDADD = lib/libjamlab.la $(LIBS)
# -static: the program carries the library's objects, so the test suite (and
# valgrind) runs the real binary, not a libtool wrapper script.
jamlab_LDFLAGS = $(AM_LDFLAGS) -static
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
