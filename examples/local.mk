# examples/local.mk -- programs that use only the installed headers (included by Makefile.am).
# SPDX-License-Identifier: MIT

# cautious: a user's own rule (a const jam_rule) through the ensemble and
# the steady-state detector; ensemble: an ensemble driven from C. They are
# built here against the public headers alone (the staged copy below) and
# run by tests/cli-examples.sh; `make installcheck` builds and runs them
# again against the installed library with pkg-config.
JAM_EXAMPLES = examples/cautious examples/ensemble
check_PROGRAMS += $(JAM_EXAMPLES)
examples_cautious_SOURCES = examples/cautious.c
examples_ensemble_SOURCES = examples/ensemble.c
examples_cautious_CPPFLAGS = -I$(top_builddir)/api/jamlab
examples_ensemble_CPPFLAGS = -I$(top_builddir)/api/jamlab
examples_cautious_LDADD = lib/libjamlab.la $(LIBS)
examples_ensemble_LDADD = lib/libjamlab.la $(LIBS)

# A Check suite that sees the staged public headers only (not lib/).
check_PROGRAMS += tests/check_api
TESTS += tests/check_api
tests_check_api_SOURCES = tests/check_api.c tests/check_main.h
tests_check_api_CPPFLAGS = -I$(top_builddir)/api/jamlab -I$(top_srcdir)/tests \
	-DJAM_TEST_VERSION='"$(PACKAGE_VERSION)"'
tests_check_api_CFLAGS = $(AM_CFLAGS)
tests_check_api_LDADD = lib/libjamlab.la $(CHECK_LIBS) $(LIBS)

# The public headers as `make install` lays them out (build tree only), so
# that what includes them alone proves it needs nothing else.
api/jamlab/jamlab.h: $(JAM_PUBLIC_H:%=$(top_srcdir)/%)
	$(AM_V_GEN)rm -rf api && $(MKDIR_P) api/jamlab && \
	  for h in $(JAM_PUBLIC_H); do cp $(top_srcdir)/$$h api/jamlab/; done
BUILT_SOURCES += api/jamlab/jamlab.h
clean-local: clean-api
clean-api:
	-rm -rf api
.PHONY: clean-api
