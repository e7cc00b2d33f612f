/* check_chaos.c -- distances between platoons, growth rates, the float/double and L/L+dL runs. */
/* SPDX-License-Identifier: MIT */
#include <check.h>
#include <math.h>

#include "jam_chaos.h"
#include "jam_cont.h"
#include "jam_status.h"

START_TEST(distance_hand_worked) {
  /* a: 3 cars at 10, 20, 30 on 100 cells: 20, 10, 0 behind the leader.
     b: at 95, 2, 5 on 101 cells: 5 - 95 + 101 = 11, 5 - 2 = 3, 0 behind
     the leader (each wraps on its own ring). Differences 9, 7, 0: the RMS
     distance sqrt((81 + 49) / 3) = sqrt(130 / 3) = 6.5828. */
  jam_cont_params p = JAM_CONT_PARAMS_PAPER;
  jam_cont *a, *b, *c;
  ck_assert_int_eq(jam_cont_alloc(&a, 3, 100, JAM_CONT_DOUBLE, &p), JAM_OK);
  ck_assert_int_eq(jam_cont_alloc(&b, 3, 101, JAM_CONT_FLOAT, &p), JAM_OK);
  ck_assert_int_eq(jam_cont_alloc(&c, 4, 101, JAM_CONT_DOUBLE, &p), JAM_OK);
  const double v[3] = {0, 0, 0};
  jam_cont_set(a, (double[]){10, 20, 30}, v);
  jam_cont_set(b, (double[]){95, 2, 5}, v);
  double work[8], d = -1;
  ck_assert_int_eq(jam_chaos_distance(a, b, work, &d), JAM_OK);
  ck_assert_double_eq_tol(d, sqrt(130.0 / 3), 1e-12);
  ck_assert_int_eq(jam_chaos_distance(b, a, work, &d), JAM_OK);
  ck_assert_double_eq_tol(d, sqrt(130.0 / 3), 1e-12);
  ck_assert_int_eq(jam_chaos_distance(a, a, work, &d), JAM_OK);
  ck_assert_double_eq(d, 0);
  /* b shifted round its ring by 50: the same distances behind the leader */
  jam_cont_set(b, (double[]){95 + 50, 2 + 50, 5 + 50}, v);
  ck_assert_int_eq(jam_chaos_distance(a, b, work, &d), JAM_OK);
  ck_assert_double_eq_tol(d, sqrt(130.0 / 3), 1e-5);
  ck_assert_int_eq(jam_chaos_distance(a, c, work, &d), JAM_EINVAL); /* 3 cars against 4 */
  jam_cont_free(a);
  jam_cont_free(b);
  jam_cont_free(c);
}
END_TEST

START_TEST(growth_hand_worked) {
  /* rows every 10 steps, d = 1e-8 exp(0.05 t): ln d is a line of slope
     0.05 per step while 1e-9 < d < 0.1, i.e. rows 0..32 (t <= 320, d up to
     1e-8 e^16 = 0.089); the rows before it (d = 0, no difference yet) and
     after it (saturated, d = 1) and a row exactly at 1e-9 are left out */
  double d[60];
  for (int r = 0; r < 60; r++)
    d[r] = r < 33 ? 1e-8 * exp(0.05 * 10 * r) : 1.0;
  d[0] = d[1] = 0;
  d[2] = 1e-9;
  double rate = 0;
  ck_assert_int_eq(jam_chaos_growth(d, 60, 10, &rate), JAM_OK);
  ck_assert_double_eq_tol(rate, 0.05, 1e-12);
  /* two rows in the window: no rate */
  ck_assert_int_eq(jam_chaos_growth((double[]){0, 0.01, 0.02, 5}, 4, 1, &rate), JAM_OK);
  ck_assert(isnan(rate));
}
END_TEST

START_TEST(runs_of_the_figure) {
  /* `jamlab figure chaos`: 61 cars on 1024 cells, 2000 steps, every step.
     Both pairs start equal (cars at 1..61: exact in float and double; the
     same distances on L and L + 1): d = 0 at step 0. Their values (the
     figure's chaos.dat): float and double first differ at step 3 and are
     0.1 apart at step 125; L and L + 1 at 200 and 358; growth rates 0.0628035
     and 0.170525 per step. */
  jam_chaos_spec s = {
      .N = 61, .L = 1024, .dL = 1, .p = JAM_CONT_PARAMS_PAPER, .steps = 2000, .every = 1};
  jam_chaos_result r;
  ck_assert_int_eq(jam_chaos_run(&s, NULL, &r), JAM_OK);
  ck_assert_int_eq(r.rows, 2001);
  ck_assert_double_eq(r.d_precision[0], 0);
  ck_assert_double_eq(r.d_length[0], 0);
  ck_assert_int_eq(r.onset_precision, 3);
  ck_assert_int_eq(r.onset_length, 200);
  ck_assert_int_eq(r.macro_precision, 125);
  ck_assert_int_eq(r.macro_length, 358);
  ck_assert_double_eq_tol(r.growth_precision, 0.0628035, 5e-7);
  ck_assert_double_eq_tol(r.growth_length, 0.170525, 5e-7);
  for (int64_t k = 0; k < r.rows; k++)
    ck_assert(r.d_precision[k] >= 0 && r.d_length[k] >= 0);
  /* rows every 7 steps are every 7th row of the above */
  jam_chaos_result q;
  s.every = 7;
  ck_assert_int_eq(jam_chaos_run(&s, NULL, &q), JAM_OK);
  ck_assert_int_eq(q.rows, 2000 / 7 + 1);
  for (int64_t k = 0; k < q.rows; k++) {
    ck_assert_double_eq(q.d_precision[k], r.d_precision[7 * k]);
    ck_assert_double_eq(q.d_length[k], r.d_length[7 * k]);
  }
  jam_chaos_result_free(&q);
  jam_chaos_result_free(&r);
  ck_assert_ptr_null(r.d_precision);
}
END_TEST

START_TEST(same_ring_never_diverges) {
  /* dL = 0: the two double runs are the same run: distance 0 throughout,
     no onset, no growth rate */
  jam_chaos_spec s = {
      .N = 40, .L = 1600, .dL = 0, .p = JAM_CONT_PARAMS_PAPER, .steps = 3000, .every = 10};
  jam_chaos_result r;
  ck_assert_int_eq(jam_chaos_run(&s, NULL, &r), JAM_OK);
  for (int64_t k = 0; k < r.rows; k++)
    ck_assert_double_eq(r.d_length[k], 0);
  ck_assert_int_eq(r.onset_length, -1);
  ck_assert_int_eq(r.macro_length, -1);
  ck_assert(isnan(r.growth_length));
  ck_assert_int_gt(r.onset_precision, 0);
  jam_chaos_result_free(&r);
}
END_TEST

START_TEST(errors_and_stop) {
  /* 61 cars on 200 cells: the leader reaches the tail (JAM_EINVAL); a stop
     flag already set: JAM_ECANCELED; every = 0: JAM_EINVAL */
  jam_chaos_spec s = {
      .N = 61, .L = 200, .dL = 1, .p = JAM_CONT_PARAMS_PAPER, .steps = 100000, .every = 1};
  jam_chaos_result r;
  ck_assert_int_eq(jam_chaos_run(&s, NULL, &r), JAM_EINVAL);
  jam_chaos_result_free(&r);
  s.L = 1024;
  volatile sig_atomic_t stop = 1;
  ck_assert_int_eq(jam_chaos_run(&s, &stop, &r), JAM_ECANCELED);
  jam_chaos_result_free(&r);
  s.every = 0;
  ck_assert_int_eq(jam_chaos_run(&s, NULL, &r), JAM_EINVAL);
  jam_chaos_result_free(&r);
}
END_TEST

static Suite *make_chaos_suite(void) {
  Suite *s = suite_create("chaos");
  TCase *tc = tcase_create("core");
  tcase_set_timeout(tc, 60);
  tcase_add_test(tc, distance_hand_worked);
  tcase_add_test(tc, growth_hand_worked);
  tcase_add_test(tc, runs_of_the_figure);
  tcase_add_test(tc, same_ring_never_diverges);
  tcase_add_test(tc, errors_and_stop);
  suite_add_tcase(s, tc);
  return s;
}

#define JAM_SUITE make_chaos_suite
#include "check_main.h"
