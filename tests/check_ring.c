/* check_ring.c -- tests of the ring state, random initial conditions and invariants. */
/* SPDX-License-Identifier: MIT */
#include <check.h>

#include "jam_ring.h"
#include "jam_status.h"

START_TEST(alloc_rejects_bad_sizes) {
  jam_ring *r = (jam_ring *)1;
  ck_assert_int_eq(jam_ring_alloc(&r, 0, 1, 5), JAM_EINVAL);
  ck_assert_ptr_null(r);
  ck_assert_int_eq(jam_ring_alloc(&r, 10, 0, 5), JAM_EINVAL);
  ck_assert_int_eq(jam_ring_alloc(&r, 10, 11, 5), JAM_EINVAL);
  ck_assert_int_eq(jam_ring_alloc(&r, 10, 3, 0), JAM_EINVAL);
  ck_assert_int_eq(jam_ring_alloc(&r, 10, 10, JAM_RING_VMAX_INF), JAM_OK);
  ck_assert_int_eq(jam_ring_check(r), JAM_OK);
  ck_assert_int_eq(jam_ring_vcap(r), 9);
  jam_ring_free(r);
}
END_TEST

START_TEST(gaps_and_clusters_hand_worked) {
  /* L=10, cars at 0, 2, 7: gaps 1 (0->2), 4 (2->7), 2 (7->0 across the
     wrap); they add up to L-N = 7; three clusters of one car each. */
  jam_ring *r;
  ck_assert_int_eq(jam_ring_alloc(&r, 10, 3, JAM_RING_VMAX_INF), JAM_OK);
  int32_t x[] = {0, 2, 7}, v[] = {0, 5, 3}, g[3];
  ck_assert_int_eq(jam_ring_set(r, x, v), JAM_OK);
  jam_ring_gaps(r, g);
  ck_assert_int_eq(g[0], 1);
  ck_assert_int_eq(g[1], 4);
  ck_assert_int_eq(g[2], 2);
  ck_assert_int_eq(jam_ring_clusters(r), 3);
  ck_assert_int_eq(jam_ring_speed_sum(r), 8);
  /* cars at 3, 4, 5 form one cluster (gaps 0, 0, 7) */
  int32_t y[] = {3, 4, 5};
  ck_assert_int_eq(jam_ring_set(r, y, v), JAM_OK);
  ck_assert_int_eq(jam_ring_clusters(r), 1);
  jam_ring_free(r);
}
END_TEST

START_TEST(set_rejects_disorder) {
  jam_ring *r;
  ck_assert_int_eq(jam_ring_alloc(&r, 10, 3, 5), JAM_OK);
  int32_t v[] = {0, 0, 0};
  int32_t twice[] = {1, 1, 5}, wrap2[] = {0, 5, 3}, outside[] = {0, 2, 10};
  int32_t wrapped_ok[] = {7, 9, 2}, neg[] = {0, -1, 2};
  ck_assert_int_eq(jam_ring_set(r, twice, v), JAM_EINVAL);
  ck_assert_int_eq(jam_ring_set(r, wrap2, v), JAM_EINVAL); /* two laps */
  ck_assert_int_eq(jam_ring_set(r, outside, v), JAM_EINVAL);
  ck_assert_int_eq(jam_ring_set(r, wrapped_ok, v), JAM_OK);
  ck_assert_int_eq(jam_ring_set(r, wrapped_ok, neg), JAM_EINVAL);
  jam_ring_free(r);
}
END_TEST

START_TEST(random_start_is_valid_and_uniform) {
  /* 20000 random starts of 5 cars on 20 cells: every start has distinct
     sorted cells (car 0 lowest) and speeds in 0..L-1; every cell is taken
     with frequency N/L = 1/4 (standard error 0.003: tolerance 0.02); the
     mean speed is (L-1)/2 = 9.5 (standard error 0.03: tolerance 0.2). */
  jam_ring *r;
  ck_assert_int_eq(jam_ring_alloc(&r, 20, 5, JAM_RING_VMAX_INF), JAM_OK);
  jam_rng rng;
  jam_rng_init(&rng, 11, 0);
  long occupied[20] = {0}, bad = 0;
  double vsum = 0;
  const int samples = 20000;
  for (int s = 0; s < samples; s++) {
    jam_ring_random(r, &rng, JAM_RING_VINIT_RING);
    for (int i = 0; i < 5; i++) {
      bad += (i > 0 && r->x[i - 1] >= r->x[i]) || r->v[i] < 0 || r->v[i] > 19;
      occupied[r->x[i]]++;
      vsum += r->v[i];
    }
    bad += jam_ring_check(r) != JAM_OK;
  }
  ck_assert_int_eq(bad, 0);
  for (int c = 0; c < 20; c++)
    ck_assert_double_eq_tol(occupied[c] / (double)samples, 0.25, 0.02);
  ck_assert_double_eq_tol(vsum / (5.0 * samples), 9.5, 0.2);
  jam_ring_free(r);
}
END_TEST

START_TEST(random_start_vmax_speeds) {
  jam_ring *r;
  ck_assert_int_eq(jam_ring_alloc(&r, 50, 10, 3), JAM_OK);
  jam_rng rng;
  jam_rng_init(&rng, 12, 0);
  int seen[5] = {0}; /* seen[4]: out of range */
  for (int s = 0; s < 1000; s++) {
    jam_ring_random(r, &rng, JAM_RING_VINIT_VMAX);
    for (int i = 0; i < 10; i++)
      seen[r->v[i] >= 0 && r->v[i] <= 3 ? r->v[i] : 4] = 1;
  }
  ck_assert_int_eq(seen[4], 0);
  for (int k = 0; k < 4; k++)
    ck_assert_int_eq(seen[k], 1);
  jam_ring_free(r);
}
END_TEST

START_TEST(disturb_picks_eligible_car) {
  jam_ring *r;
  ck_assert_int_eq(jam_ring_alloc(&r, 10, 3, JAM_RING_VMAX_INF), JAM_OK);
  int32_t x[] = {0, 2, 7}, v[] = {0, 1, 3};
  ck_assert_int_eq(jam_ring_set(r, x, v), JAM_OK);
  jam_rng rng;
  jam_rng_init(&rng, 5, 0);
  int32_t car = -1;
  /* only car 2 has v >= 2 */
  ck_assert_int_eq(jam_ring_disturb(r, &rng, 2, 2, &car), JAM_OK);
  ck_assert_int_eq(car, 2);
  ck_assert_int_eq(r->v[2], 1);
  /* now no car has v >= 2 */
  ck_assert_int_eq(jam_ring_disturb(r, &rng, 2, 2, &car), JAM_ENONE);
  ck_assert_int_eq(r->v[1], 1);
  ck_assert_int_eq(jam_ring_disturb(r, &rng, 3, 2, &car), JAM_EINVAL);
  jam_ring_free(r);
}
END_TEST

static Suite *make_ring_suite(void) {
  Suite *s = suite_create("ring");
  TCase *tc = tcase_create("core");
  tcase_add_test(tc, alloc_rejects_bad_sizes);
  tcase_add_test(tc, gaps_and_clusters_hand_worked);
  tcase_add_test(tc, set_rejects_disorder);
  tcase_add_test(tc, random_start_is_valid_and_uniform);
  tcase_add_test(tc, random_start_vmax_speeds);
  tcase_add_test(tc, disturb_picks_eligible_car);
  suite_add_tcase(s, tc);
  return s;
}

#define JAM_SUITE make_ring_suite
#include "check_main.h"
