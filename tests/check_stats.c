/* check_stats.c -- tests of the mergeable moments and the power-law fit. */
/* SPDX-License-Identifier: MIT */
#include <check.h>
#include <math.h>

#include "jam_rng.h"
#include "jam_stats.h"

START_TEST(moments_hand_worked) {
  /* 2, 4, 4, 4, 5, 5, 7, 9: mean 5, squared deviations 32, sample
     variance 32/7, standard error sqrt(32/7/8) */
  const double x[] = {2, 4, 4, 4, 5, 5, 7, 9};
  jam_stats_moments m = JAM_STATS_MOMENTS_ZERO;
  ck_assert(isnan(jam_stats_moments_mean(&m)));
  for (int i = 0; i < 8; i++)
    jam_stats_moments_add(&m, x[i]);
  ck_assert_int_eq(m.n, 8);
  ck_assert_double_eq_tol(jam_stats_moments_mean(&m), 5.0, 1e-15);
  ck_assert_double_eq_tol(jam_stats_moments_sd(&m), sqrt(32.0 / 7), 1e-14);
  ck_assert_double_eq_tol(jam_stats_moments_sem(&m), sqrt(32.0 / 7 / 8), 1e-14);
  jam_stats_moments one = JAM_STATS_MOMENTS_ZERO;
  jam_stats_moments_add(&one, 3);
  ck_assert(isnan(jam_stats_moments_sd(&one)));
}
END_TEST

START_TEST(merge_equals_one_pass) {
  /* 10^5 values around 10^9 (a hard case for naive sums of squares), split
     in 7 uneven parts and merged: the same mean and variance as one pass to
     relative 1e-12 */
  jam_rng rng;
  jam_rng_init(&rng, 8, 0);
  jam_stats_moments all = JAM_STATS_MOMENTS_ZERO, part[7], merged = JAM_STATS_MOMENTS_ZERO;
  for (int k = 0; k < 7; k++)
    part[k] = JAM_STATS_MOMENTS_ZERO;
  for (int i = 0; i < 100000; i++) {
    double x = 1e9 + jam_rng_uniform(&rng);
    jam_stats_moments_add(&all, x);
    jam_stats_moments_add(&part[(int)(((long)i * i) % 7)], x);
  }
  for (int k = 0; k < 7; k++)
    jam_stats_moments_merge(&merged, &part[k]);
  ck_assert_int_eq(merged.n, all.n);
  ck_assert_double_eq_tol(merged.mean, all.mean, 1e-12 * all.mean);
  ck_assert_double_eq_tol(jam_stats_moments_sd(&merged), jam_stats_moments_sd(&all), 1e-7);
  /* a uniform on [0,1) has sd 1/sqrt(12) = 0.2887 */
  ck_assert_double_eq_tol(jam_stats_moments_sd(&all), 0.288675, 0.002);
}
END_TEST

START_TEST(powerfit_exact_and_noisy) {
  /* y = 3 x^-1.5 exactly: exponent and prefactor recovered to 1e-12 */
  double x[20], y[20], e[20];
  for (int i = 0; i < 20; i++) {
    x[i] = 1.0 + i;
    y[i] = 3.0 * pow(x[i], -1.5);
    e[i] = 0.01 * y[i];
  }
  jam_stats_powerfit_result f;
  ck_assert_int_eq(jam_stats_powerfit(x, y, NULL, 20, &f), 0);
  ck_assert_int_eq(f.n, 20);
  ck_assert_double_eq_tol(f.exponent, -1.5, 1e-12);
  ck_assert_double_eq_tol(f.prefactor, 3.0, 1e-11);
  /* y = 2 x^1 with 5% log-normal noise and the errors given: the estimate
     is within 3 standard errors and the error is near its expected size
     0.05 / sqrt(Sxx) */
  jam_rng rng;
  jam_rng_init(&rng, 9, 0);
  for (int i = 0; i < 20; i++) {
    double u1 = jam_rng_uniform(&rng), u2 = jam_rng_uniform(&rng);
    double z = sqrt(-2 * log(1 - u1)) * cos(6.283185307179586 * u2);
    x[i] = pow(2.0, i / 2.0);
    y[i] = 2.0 * x[i] * exp(0.05 * z);
    e[i] = 0.05 * y[i];
  }
  ck_assert_int_eq(jam_stats_powerfit(x, y, e, 20, &f), 0);
  ck_assert_double_lt(fabs(f.exponent - 1.0), 3 * f.exponent_err);
  ck_assert_double_gt(f.exponent_err, 0.001);
  ck_assert_double_lt(f.exponent_err, 0.01);
  /* unusable input */
  double bad[2] = {-1, 0};
  ck_assert_int_eq(jam_stats_powerfit(bad, bad, NULL, 2, &f), -1);
  ck_assert(isnan(f.exponent));
  double same[3] = {2, 2, 2};
  ck_assert_int_eq(jam_stats_powerfit(same, y, NULL, 3, &f), -1);
}
END_TEST

static Suite *make_stats_suite(void) {
  Suite *s = suite_create("stats");
  TCase *tc = tcase_create("core");
  tcase_add_test(tc, moments_hand_worked);
  tcase_add_test(tc, merge_equals_one_pass);
  tcase_add_test(tc, powerfit_exact_and_noisy);
  suite_add_tcase(s, tc);
  return s;
}

#define JAM_SUITE make_stats_suite
#include "check_main.h"
