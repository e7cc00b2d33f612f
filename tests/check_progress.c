/* check_progress.c -- tests of the progress line (src/jam_progress.c): blanks, newline, a rate that follows. */
/* SPDX-License-Identifier: MIT */
#define _POSIX_C_SOURCE 200809L
#include <check.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "jam_progress.h"

/* What a terminal shows of text: each \r returns to the start of the line
   and later characters overwrite earlier ones; lines end at \n. */
static void screen(const char *text, char *out, size_t size) {
  char line[512] = "";
  size_t col = 0, len = 0, o = 0;
  for (const char *c = text; *c; c++) {
    if (*c == '\r') {
      col = 0;
    } else if (*c == '\n') {
      while (len > 0 && line[len - 1] == ' ') /* trailing blanks are not seen */
        len--;
      o += (size_t)snprintf(out + o, size - o, "%.*s\n", (int)len, line);
      col = len = 0;
    } else if (col < sizeof line - 1) {
      line[col++] = *c;
      if (col > len)
        len = col;
    }
  }
  if (len)
    o += (size_t)snprintf(out + o, size - o, "%.*s", (int)len, line);
  while (o > 0 && out[o - 1] == ' ') /* trailing blanks are not seen */
    out[--o] = '\0';
  out[o] = '\0';
}

static char *drawn(FILE *f) {
  static char buf[8192];
  fflush(f);
  rewind(f);
  size_t n = fread(buf, 1, sizeof buf - 1, f);
  buf[n] = '\0';
  return buf;
}

/* A shorter line over a longer one leaves nothing of the longer on screen. */
START_TEST(blanks_what_it_overwrites) {
  FILE *f = tmpfile();
  ck_assert_ptr_nonnull(f);
  jam_progress p;
  jam_progress_start(&p, "test", "samples", 0);
  double t0 = p.start;
  /* 1 of 1000000 after 1000 s: a long time-left text; then nearly done */
  jam_progress_draw(&p, f, t0 + 1000, 1, 1000000);
  jam_progress_draw(&p, f, t0 + 1000.5, 999990, 1000000);
  char s[8192];
  screen(drawn(f), s, sizeof s);
  ck_assert_ptr_null(strchr(s, '\n'));
  ck_assert_str_eq(s, "jamlab test: 999990/1000000 samples, 999/s, 0 s left");
  /* the end: the whole line and a newline */
  jam_progress_draw(&p, f, t0 + 1000.6, 1000000, 1000000);
  const char *raw = drawn(f);
  ck_assert_int_eq(raw[strlen(raw) - 1], '\n');
  screen(raw, s, sizeof s);
  ck_assert_str_eq(s, "jamlab test: 1000000/1000000 samples, 999/s, 0 s left\n");
  fclose(f);
}
END_TEST

/* The rate follows a change within the window (not the run's average), so the
   time left converges: 10 s at 1000 items/s, then 20 s at 10 items/s. */
START_TEST(rate_follows_a_change) {
  jam_progress p;
  jam_progress_start(&p, "test", "items", 0);
  double t = p.start, rate = 0;
  int64_t done = 0;
  for (int k = 0; k < 50; k++) { /* redraws every 0.2 s */
    t += 0.2;
    done += 200;
    rate = jam_progress_rate(&p, t, done);
  }
  ck_assert(fabs(rate - 1000) < 1e-6);
  for (int k = 0; k < 100; k++) {
    t += 0.2;
    done += 2;
    rate = jam_progress_rate(&p, t, done);
  }
  /* the average over the run is (10000 + 200) / 30 = 340/s; the window sees 10/s */
  ck_assert(fabs(rate - 10) < 1e-6);
}
END_TEST

static Suite *make_progress_suite(void) {
  Suite *s = suite_create("progress");
  TCase *tc = tcase_create("core");
  tcase_add_test(tc, blanks_what_it_overwrites);
  tcase_add_test(tc, rate_follows_a_change);
  suite_add_tcase(s, tc);
  return s;
}

#define JAM_SUITE make_progress_suite
#include "check_main.h"
