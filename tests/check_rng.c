/* check_rng.c -- tests of the seeded random streams. */
/* SPDX-License-Identifier: MIT */
#include <check.h>
#include <math.h>

#include "jam_rng.h"

START_TEST(same_seed_same_stream) {
  jam_rng a, b;
  jam_rng_init(&a, 42, 7);
  jam_rng_init(&b, 42, 7);
  for (int i = 0; i < 1000; i++)
    ck_assert_uint_eq(jam_rng_next(&a), jam_rng_next(&b));
}
END_TEST

START_TEST(streams_and_seeds_differ) {
  /* neighbouring streams and seeds must not share their first outputs */
  jam_rng r[4];
  jam_rng_init(&r[0], 1, 0);
  jam_rng_init(&r[1], 1, 1);
  jam_rng_init(&r[2], 2, 0);
  jam_rng_init(&r[3], 0, 1);
  uint64_t first[4];
  for (int k = 0; k < 4; k++)
    first[k] = jam_rng_next(&r[k]);
  for (int i = 0; i < 4; i++)
    for (int j = i + 1; j < 4; j++)
      ck_assert_uint_ne(first[i], first[j]);
}
END_TEST

START_TEST(below_is_in_range_and_uniform) {
  /* chi-square of 10^6 draws in 7 bins; 7 bins (6 dof): P(chi2 > 22.5) ~ 0.001 */
  jam_rng r;
  jam_rng_init(&r, 3, 0);
  long count[8] = {0}; /* count[7]: out of range (a Check assertion per draw is too slow) */
  const long n = 1000000;
  for (long i = 0; i < n; i++) {
    uint64_t k = jam_rng_below(&r, 7);
    count[k < 7 ? k : 7]++;
  }
  ck_assert_int_eq(count[7], 0);
  double chi2 = 0, e = n / 7.0;
  for (int k = 0; k < 7; k++)
    chi2 += (count[k] - e) * (count[k] - e) / e;
  ck_assert_double_lt(chi2, 22.5);
  ck_assert_uint_eq(jam_rng_below(&r, 1), 0);
  ck_assert_uint_eq(jam_rng_below(&r, 0), 0);
}
END_TEST

START_TEST(uniform_in_unit_interval) {
  jam_rng r;
  jam_rng_init(&r, 4, 9);
  double sum = 0;
  long outside = 0;
  const int n = 1000000;
  for (int i = 0; i < n; i++) {
    double u = jam_rng_uniform(&r);
    outside += !(u >= 0.0 && u < 1.0);
    sum += u;
  }
  ck_assert_int_eq(outside, 0);
  /* mean 1/2, standard error sqrt(1/12/n) = 2.9e-4: allow 5 sigma */
  ck_assert_double_eq_tol(sum / n, 0.5, 1.5e-3);
}
END_TEST

static Suite *make_rng_suite(void) {
  Suite *s = suite_create("rng");
  TCase *tc = tcase_create("core");
  tcase_add_test(tc, same_seed_same_stream);
  tcase_add_test(tc, streams_and_seeds_differ);
  tcase_add_test(tc, below_is_in_range_and_uniform);
  tcase_add_test(tc, uniform_in_unit_interval);
  suite_add_tcase(s, tc);
  return s;
}

#define JAM_SUITE make_rng_suite
#include "check_main.h"
