## tests/local.mk -- Check suites and command-line tests (included by Makefile.am).

# Each suite tests/check_<module> is built from tests/check_<module>.c (the
# default source) and linked with the global LDADD.
CHECK_SUITES = tests/check_rng tests/check_ring tests/check_update \
	tests/check_steady tests/check_output tests/check_stats tests/check_ensemble \
	tests/check_table tests/check_open tests/check_cont
check_PROGRAMS += $(CHECK_SUITES)
LDADD = src/libjam.a $(CHECK_LIBS) $(LIBS)
EXTRA_DIST += tests/check_main.h

CLI_TESTS = tests/cli-basic.sh tests/cli-badinput.sh tests/cli-spacetime.sh \
	tests/cli-ensemble.sh tests/cli-open.sh tests/cli-platoon.sh \
	tests/cli-signals.sh tests/cli-valgrind.sh
TESTS += $(CHECK_SUITES) $(CLI_TESTS)
EXTRA_DIST += $(CLI_TESTS) tests/cli-lib.sh
AM_TESTS_ENVIRONMENT = \
	JAMLAB='$(abs_top_builddir)/jamlab$(EXEEXT)'; export JAMLAB; \
	srcdir='$(srcdir)'; export srcdir; \
	JAM_SANITIZERS='$(enable_sanitizers)'; export JAM_SANITIZERS;
