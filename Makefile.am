## Makefile.am -- the one non-recursive Automake file of jamlab.
ACLOCAL_AMFLAGS = -I m4
AM_CPPFLAGS = -I$(top_srcdir)/src -I$(top_builddir)/src
AM_CFLAGS = -std=c11 $(WARN_CFLAGS) $(OPENMP_CFLAGS) $(CHECK_CFLAGS) $(SAN_CFLAGS)
AM_LDFLAGS = $(OPENMP_CFLAGS) $(SAN_CFLAGS)

DISTCHECK_CONFIGURE_FLAGS = --enable-werror

noinst_LIBRARIES = src/libjam.a
bin_PROGRAMS = jamlab
check_PROGRAMS =
TESTS =
EXTRA_DIST = .clang-format data/README m4/README doc/mkman.sh
dist_doc_DATA = README NEWS


CLEANFILES =
BUILT_SOURCES =

# The man page, made from the program's own --help texts (build tree).
man_MANS = jamlab.1
CLEANFILES += jamlab.1
jamlab.1: jamlab$(EXEEXT) $(srcdir)/doc/mkman.sh
	$(AM_V_GEN)$(SHELL) $(srcdir)/doc/mkman.sh ./jamlab$(EXEEXT) > $@-t && mv -f $@-t $@

# After 'make install': the installed program runs, with its page and scripts.
installcheck-local:
	$(DESTDIR)$(bindir)/jamlab$(EXEEXT) --version | grep -q '^jamlab $(PACKAGE_VERSION)$$'
	$(DESTDIR)$(bindir)/jamlab$(EXEEXT) spacetime --steps 3 > /dev/null
	test -s $(DESTDIR)$(man1dir)/jamlab.1
	test -s $(DESTDIR)$(pkgdatadir)/spacetime.gp

include src/local.mk
include tests/local.mk
include plots/local.mk
