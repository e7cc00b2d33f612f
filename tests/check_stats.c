/* check_stats.c -- moments, the least-squares line, power-law fits (least squares and likelihood), log bins. */
/* SPDX-License-Identifier: MIT */
#include <check.h>
#include <math.h>
#include <stdlib.h>

#include "jam_rng.h"
#include "jam_stats.h"
#include "jam_status.h"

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
  ck_assert_int_eq(jam_stats_powerfit(bad, bad, NULL, 2, &f), JAM_EINVAL);
  ck_assert(isnan(f.exponent));
  double same[3] = {2, 2, 2};
  ck_assert_int_eq(jam_stats_powerfit(same, y, NULL, 3, &f), JAM_EINVAL);
}
END_TEST

static int cmp_i64(const void *a, const void *b) {
  int64_t x = *(const int64_t *)a, y = *(const int64_t *)b;
  return (x > y) - (x < y);
}

START_TEST(power_law_fits_recover_the_exponent) {
  /* zeta(2, 1) = pi^2/6; zeta(3, 2) = zeta(3) - 1 */
  ck_assert_double_eq_tol(jam_stats_hurwitz_zeta(2, 1), 1.6449340668482264, 1e-10);
  ck_assert_double_eq_tol(jam_stats_hurwitz_zeta(3, 2), 0.2020569031595943, 1e-10);
  /* 20000 draws of a discrete power law with alpha = 2.2, xmin = 5 (the
     continuous approximation of Clauset et al., rounded), below that a
     uniform body in 1..4: the likelihood fit finds xmin near 5 and alpha
     within 3 of its bootstrap errors; the least-squares slope of the
     log-binned n(tau) over 10..1000 within 0.15 */
  jam_rng rng;
  jam_rng_init(&rng, 77, 0);
  const int64_t n = 20000;
  int64_t *x = malloc((size_t)n * sizeof *x);
  for (int64_t i = 0; i < n; i++) {
    if (jam_rng_uniform(&rng) < 0.3)
      x[i] = 1 + (int64_t)jam_rng_below(&rng, 4);
    else
      x[i] = (int64_t)floor(4.5 * pow(1 - jam_rng_uniform(&rng), -1 / 1.2) + 0.5);
  }
  qsort(x, (size_t)n, sizeof *x, cmp_i64);
  jam_stats_plfit_result f;
  ck_assert_int_eq(jam_stats_plfit(x, n, 50, 100, 50, &rng, &f), JAM_OK);
  ck_assert_int_ge(f.xmin, 4);
  ck_assert_int_le(f.xmin, 12);
  ck_assert_double_lt(fabs(f.alpha - 2.2), 3 * f.alpha_err + 0.01);
  ck_assert_double_lt(f.alpha_err, 0.05);
  ck_assert_double_gt(f.p_value, 0.01);
  jam_stats_loghist h;
  ck_assert_int_eq(jam_stats_loghist_make(&h, x, n, x[n - 1], 10), JAM_OK);
  ck_assert_int_eq(h.total, n);
  double bx[200], by[200];
  int m = 0;
  int64_t seen = 0;
  for (int k = 0; k < h.nbins; k++) {
    seen += h.count[k];
    if (k > 0)
      ck_assert_int_eq(h.lo[k], h.hi[k - 1] + 1);
    double mid = sqrt((double)h.lo[k] * (double)h.hi[k]);
    if (mid >= 10 && mid <= 1000 && h.count[k] > 0) {
      bx[m] = mid;
      by[m++] = (double)h.count[k] / (double)(h.hi[k] - h.lo[k] + 1);
    }
  }
  ck_assert_int_eq(seen, n);
  jam_stats_powerfit_result ls;
  ck_assert_int_eq(jam_stats_powerfit(bx, by, NULL, m, &ls), JAM_OK);
  ck_assert_double_lt(fabs(-ls.exponent - 2.2), 0.15);
  jam_stats_loghist_free(&h);
  /* a tail shorter than min_tail everywhere: no fit (xmin 0, NaN) */
  ck_assert_int_eq(jam_stats_plfit(x, 40, 50, 100, 10, &rng, &f), JAM_EINVAL);
  ck_assert_int_eq(f.ntail, 0);
  ck_assert(isnan(f.alpha));
  free(x);
}
END_TEST

START_TEST(linfit_hand_worked) {
  /* (0, 1), (1, 3), (2, 2): means x 1, y 2; Sxx = 1 + 0 + 1 = 2, Sxy =
     (-1)(-1) + 0 + (1)(0) = 1: slope 1/2, intercept 2 - 1/2 = 3/2;
     residuals -1/2, 1, -1/2: chi2 = 3/2; slope error sqrt(chi2 / (n - 2)) /
     sqrt(Sxx) = sqrt(3/4) */
  jam_stats_linfit_result f;
  ck_assert_int_eq(jam_stats_linfit((double[]){0, 1, 2}, (double[]){1, 3, 2}, NULL, 3, &f),
                   JAM_OK);
  ck_assert_int_eq(f.n, 3);
  ck_assert_double_eq_tol(f.slope, 0.5, 1e-15);
  ck_assert_double_eq_tol(f.intercept, 1.5, 1e-15);
  ck_assert_double_eq_tol(f.chi2, 1.5, 1e-15);
  ck_assert_double_eq_tol(f.slope_err, sqrt(0.75), 1e-15);
  /* weights 1, 1, 2 on (0, 0), (1, 1), (2, 4): sum w 4, means x 5/4, y 9/4;
     Sxx = 25/16 + 1/16 + 2 (9/16) = 11/4, Sxy = (5/4)(9/4) + (1/4)(5/4) +
     2 (3/4)(7/4) = 23/4: slope 23/11, intercept 9/4 - (23/11)(5/4) = -4/11;
     with weights the slope error is 1/sqrt(Sxx) = 2/sqrt(11) */
  ck_assert_int_eq(jam_stats_linfit((double[]){0, 1, 2}, (double[]){0, 1, 4},
                                    (double[]){1, 1, 2}, 3, &f),
                   JAM_OK);
  ck_assert_double_eq_tol(f.slope, 23.0 / 11, 1e-14);
  ck_assert_double_eq_tol(f.intercept, -4.0 / 11, 1e-14);
  ck_assert_double_eq_tol(f.slope_err, 2 / sqrt(11), 1e-14);
}
END_TEST

START_TEST(linfit_exact_line) {
  /* y = a + b x exactly, on small and on large x (steps near 10^9, where
     the one-pass sums n Sum(t^2) - (Sum t)^2 lose their digits): a and b
     come back, the residuals vanish */
  double x[1000], y[1000];
  const double a = 2.5, b = -0.75;
  for (int i = 0; i < 10; i++) {
    x[i] = i;
    y[i] = a + b * x[i];
  }
  jam_stats_linfit_result f;
  ck_assert_int_eq(jam_stats_linfit(x, y, NULL, 10, &f), JAM_OK);
  ck_assert_int_eq(f.n, 10);
  ck_assert_double_eq_tol(f.intercept, a, 1e-14);
  ck_assert_double_eq_tol(f.slope, b, 1e-14);
  ck_assert_double_lt(f.chi2, 1e-25);
  ck_assert_double_lt(f.slope_err, 1e-14);
  for (int i = 0; i < 1000; i++) {
    x[i] = 1e9 + i;
    y[i] = 7 + 0.5 * i; /* slope 0.5, intercept 7 - 0.5e9 */
  }
  ck_assert_int_eq(jam_stats_linfit(x, y, NULL, 1000, &f), JAM_OK);
  ck_assert_double_eq_tol(f.slope, 0.5, 1e-12);
  ck_assert_double_eq_tol(f.intercept, 7 - 0.5e9, 1e-3);
  /* unusable: one point, or x values all equal */
  ck_assert_int_eq(jam_stats_linfit(x, y, NULL, 1, &f), JAM_EINVAL);
  ck_assert(isnan(f.slope));
  ck_assert_int_eq(f.n, 0);
  ck_assert_int_eq(jam_stats_linfit((double[]){3, 3, 3}, y, NULL, 3, &f), JAM_EINVAL);
  ck_assert(isnan(f.intercept));
}
END_TEST

START_TEST(powerfit_is_linfit_of_the_logs) {
  /* the power fit is the straight line through (ln x, ln y), weights
     (y/yerr)^2: the same numbers, bit for bit; points with x <= 0, y <= 0
     or a NaN are left out first */
  double x[8] = {1, 2, 3, 4, 5, 6, -1, 7}, y[8] = {3, 1.4, 1.1, 0.7, 0.6, 0.5, 2, NAN};
  double e[8] = {0.1, 0.1, 0.05, 0.07, 0.03, 0.05, 1, 1};
  double lx[6], ly[6], w[6];
  for (int i = 0; i < 6; i++) {
    lx[i] = log(x[i]);
    ly[i] = log(y[i]);
    w[i] = 1 / ((e[i] / y[i]) * (e[i] / y[i]));
  }
  for (int weighted = 0; weighted < 2; weighted++) {
    jam_stats_powerfit_result p;
    jam_stats_linfit_result l;
    ck_assert_int_eq(jam_stats_powerfit(x, y, weighted ? e : NULL, 8, &p), JAM_OK);
    ck_assert_int_eq(jam_stats_linfit(lx, ly, weighted ? w : NULL, 6, &l), JAM_OK);
    ck_assert_int_eq(p.n, 6);
    ck_assert_double_eq(p.exponent, l.slope);
    ck_assert_double_eq(p.exponent_err, l.slope_err);
    ck_assert_double_eq(p.prefactor, exp(l.intercept));
    ck_assert_double_eq(p.chi2_dof, l.chi2 / 4);
  }
}
END_TEST

START_TEST(loghist_hand_worked) {
  /* one bin per decade up to 100: [1, 9], [10, 99], [100, 999] (bin k ends
     at ceil(10^(k+1)) - 1); the values 1 5 9 | 10 50 | 100, and 0 (below
     1) and 1000 (past the last bin) ignored: counts 3 2 1, total 6 */
  const int64_t v[] = {1, 5, 9, 10, 50, 100, 0, 1000};
  jam_stats_loghist h;
  ck_assert_int_eq(jam_stats_loghist_make(&h, v, 8, 100, 1), JAM_OK);
  ck_assert_int_eq(h.nbins, 3);
  const int64_t lo[] = {1, 10, 100}, hi[] = {9, 99, 999}, count[] = {3, 2, 1};
  for (int k = 0; k < 3; k++) {
    ck_assert_int_eq(h.lo[k], lo[k]);
    ck_assert_int_eq(h.hi[k], hi[k]);
    ck_assert_int_eq(h.count[k], count[k]);
  }
  ck_assert_int_eq(h.total, 6);
  jam_stats_loghist_free(&h);
  jam_stats_loghist_free(&h); /* freeing twice is allowed */
  /* 10 per decade: bin k ends at ceil(10^((k+1)/10)) - 1: 10^0.1 = 1.26
     ends [1, 1]; 10^0.2 = 1.58 and 10^0.3 = 1.995 would end at 1 again
     (bins of no integer, skipped); 10^0.4 = 2.51 ends [2, 2], 10^0.5 =
     3.16 ends [3, 3] */
  ck_assert_int_eq(jam_stats_loghist_make(&h, v, 8, 100, 10), JAM_OK);
  ck_assert_int_eq(h.lo[0], 1);
  ck_assert_int_eq(h.hi[0], 1);
  ck_assert_int_eq(h.lo[1], 2);
  ck_assert_int_eq(h.hi[1], 2);
  ck_assert_int_eq(h.lo[2], 3);
  ck_assert_int_eq(h.hi[2], 3);
  jam_stats_loghist_free(&h);
  ck_assert_int_eq(jam_stats_loghist_make(&h, v, 8, 100, 0), JAM_EINVAL);
  jam_stats_loghist_free(&h);
}
END_TEST

static Suite *make_stats_suite(void) {
  Suite *s = suite_create("stats");
  TCase *tc = tcase_create("core");
  tcase_set_timeout(tc, 60);
  tcase_add_test(tc, moments_hand_worked);
  tcase_add_test(tc, merge_equals_one_pass);
  tcase_add_test(tc, powerfit_exact_and_noisy);
  tcase_add_test(tc, power_law_fits_recover_the_exponent);
  tcase_add_test(tc, linfit_hand_worked);
  tcase_add_test(tc, linfit_exact_line);
  tcase_add_test(tc, powerfit_is_linfit_of_the_logs);
  tcase_add_test(tc, loghist_hand_worked);
  suite_add_tcase(s, tc);
  return s;
}

#define JAM_SUITE make_stats_suite
#include "check_main.h"
