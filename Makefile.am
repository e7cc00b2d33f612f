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
EXTRA_DIST = README NEWS .clang-format data/README m4/README
CLEANFILES =
BUILT_SOURCES =

include src/local.mk
include tests/local.mk
include plots/local.mk
