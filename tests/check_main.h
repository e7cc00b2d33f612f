/* check_main.h -- the main() of every Check binary: run the suite JAM_SUITE(). */
/* SPDX-License-Identifier: MIT */
#ifndef CHECK_MAIN_H
#define CHECK_MAIN_H

#include <check.h>
#include <stdlib.h>

/* No OpenMP region may run before srunner_run_all: Check forks each test and
   libgomp does not survive a fork. */
int main(void) {
  SRunner *sr = srunner_create(JAM_SUITE());
  srunner_run_all(sr, CK_NORMAL);
  int failed = srunner_ntests_failed(sr);
  srunner_free(sr);
  return failed == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}

#endif
