/* check_output.c -- tests of the text diagram lines and the atomic .dat writer. */
/* SPDX-License-Identifier: MIT */
#define _POSIX_C_SOURCE 200809L
#include <check.h>
#include <dirent.h>
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "jam_dat.h"
#include "jam_diagram.h"
#include "jam_status.h"

START_TEST(diagram_line_hand_worked) {
  /* L=10: cars at 0, 2, 7 with speeds 0, 5, 12 -> "0.5....*.." */
  char buf[11];
  jam_diagram_line(buf, 10, 3, (int32_t[]){0, 2, 7}, (int32_t[]){0, 5, 12});
  ck_assert_str_eq(buf, "0.5....*..");
  ck_assert_int_eq(jam_diagram_glyph(9), '9');
  ck_assert_int_eq(jam_diagram_glyph(10), '*');
}
END_TEST

static char dir[64];

static void make_dir(void) {
  strcpy(dir, "/tmp/jamlab-check-XXXXXX");
  ck_assert_ptr_nonnull(mkdtemp(dir));
}

/* Number of entries in dir besides . and .. */
static int entries(void) {
  DIR *d = opendir(dir);
  int n = 0;
  for (struct dirent *e; (e = readdir(d));)
    n += strcmp(e->d_name, ".") && strcmp(e->d_name, "..");
  closedir(d);
  return n;
}

START_TEST(dat_written_atomically) {
  make_dir();
  char path[128], text[512];
  snprintf(path, sizeof path, "%s/out.dat", dir);
  jam_dat *d;
  ck_assert_int_eq(jam_dat_open(&d, path), JAM_OK);
  jam_dat_provenance(d, "jamlab 9.9", "jamlab test --x 1", 42);
  jam_dat_param(d, "length", "%d", 70);
  jam_dat_columns(d, "a b");
  jam_dat_printf(d, "1 2\n");
  ck_assert_int_eq(access(path, F_OK), -1); /* not visible before close */
  ck_assert_int_eq(entries(), 1);           /* the temporary file */
  ck_assert_int_eq(jam_dat_close(d), JAM_OK);
  FILE *f = fopen(path, "r");
  size_t n = fread(text, 1, sizeof text - 1, f);
  text[n] = '\0';
  fclose(f);
  ck_assert_str_eq(text, "# jamlab 9.9\n# command: jamlab test --x 1\n# seed: 42\n"
                         "# param length = 70\n# columns: a b\n1 2\n");
  ck_assert_int_eq(entries(), 1);
  /* a discarded file leaves the old one untouched and no temporary file */
  ck_assert_int_eq(jam_dat_open(&d, path), JAM_OK);
  jam_dat_printf(d, "partial\n");
  jam_dat_discard(d);
  ck_assert_int_eq(entries(), 1);
  f = fopen(path, "r");
  ck_assert_int_eq(fgetc(f), '#');
  fclose(f);
  unlink(path);
  rmdir(dir);
}
END_TEST

START_TEST(dat_errors) {
  jam_dat *d;
  ck_assert_int_eq(jam_dat_open(&d, "/nonexistent-dir/x.dat"), JAM_EIO);
  ck_assert_int_eq(errno, ENOENT);
  ck_assert_ptr_null(d);
  if (access("/dev/full", W_OK) == 0) {
    ck_assert_int_eq(jam_dat_open(&d, "/dev/full"), JAM_OK);
    for (int i = 0; i < 10000; i++)
      jam_dat_printf(d, "%d 0123456789\n", i);
    ck_assert_int_eq(jam_dat_close(d), JAM_EIO);
    ck_assert_int_eq(errno, ENOSPC);
  }
}
END_TEST

static Suite *make_output_suite(void) {
  Suite *s = suite_create("output");
  TCase *tc = tcase_create("core");
  tcase_add_test(tc, diagram_line_hand_worked);
  tcase_add_test(tc, dat_written_atomically);
  tcase_add_test(tc, dat_errors);
  suite_add_tcase(s, tc);
  return s;
}

#define JAM_SUITE make_output_suite
#include "check_main.h"
