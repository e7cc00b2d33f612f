/* check_table.c -- tests of the .dat table reader. */
/* SPDX-License-Identifier: MIT */
#define _POSIX_C_SOURCE 200809L
#include <check.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "jam_status.h"
#include "jam_table.h"

static jam_table *read_text(const char *text, int *status, long *line) {
  FILE *f = fmemopen((void *)text, strlen(text), "r");
  jam_table *t = NULL;
  *status = jam_table_read(f, &t, line);
  fclose(f);
  return t;
}

START_TEST(reads_header_contract) {
  int st;
  long line;
  jam_table *t = read_text("# jamlab 0.1.0\n# command: jamlab x\n# seed: 1\n"
                           "# columns: L tau_t err\n100 2.5 nan\n\n# event\n200 -3e2 0.5\n",
                           &st, &line);
  ck_assert_int_eq(st, JAM_OK);
  ck_assert_int_eq(t->ncols, 3);
  ck_assert_int_eq(t->nrows, 2);
  ck_assert_int_eq(jam_table_column(t, "tau_t"), 1);
  ck_assert_int_eq(jam_table_column(t, "nope"), -1);
  ck_assert_double_eq(jam_table_get(t, 1, 1), -300.0);
  ck_assert(isnan(jam_table_get(t, 0, 2)));
  jam_table_free(t);
}
END_TEST

START_TEST(rejects_malformed) {
  int st;
  long line;
  ck_assert_ptr_null(read_text("1 2\n", &st, &line));
  ck_assert_int_eq(st, JAM_EINVAL); /* a row before the columns line */
  ck_assert_ptr_null(read_text("# columns: a b\n1 2\n3\n", &st, &line));
  ck_assert_int_eq(st, JAM_EINVAL);
  ck_assert_int_eq(line, 3);
  ck_assert_ptr_null(read_text("# columns: a b\n1 2x\n", &st, &line));
  ck_assert_int_eq(st, JAM_EINVAL);
  ck_assert_ptr_null(read_text("# columns: a\n1 2\n", &st, &line));
  ck_assert_ptr_null(read_text("", &st, &line));
  ck_assert_int_eq(st, JAM_EINVAL);
}
END_TEST

static Suite *make_table_suite(void) {
  Suite *s = suite_create("table");
  TCase *tc = tcase_create("core");
  tcase_add_test(tc, reads_header_contract);
  tcase_add_test(tc, rejects_malformed);
  suite_add_tcase(s, tc);
  return s;
}

#define JAM_SUITE make_table_suite
#include "check_main.h"
