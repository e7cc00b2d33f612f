/* ensemble.c -- an ensemble driven from C: the paper's left-circular damage law <tau_d> = 3 - 1/N,
 * on all threads. */
/* SPDX-License-Identifier: MIT */
/* Build against the installed library:
     cc ensemble.c $(pkg-config --cflags --libs jamlab) -o ensemble
   For each N, 400 random rings of L = 4N cells (left circular update, no
   speed limit) run to their steady state, take the paper's disturbance and
   run to the next one. Prints <tau_t>, <tau_d> with its standard error,
   and 3 - 1/N; then reruns one grid point on 1 thread and checks that every
   per-sample result is the same bytes (sample i draws from its own stream,
   results go to slot i, and each sample's fields must agree). Exits 1 if that or the law fails. */
#include <jamlab.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static int sample(void *ctx, int64_t i, void *result) {
  return jam_measure_sample(ctx, i, result);
}

/* 1 if the two results are the same, field by field */
static int same(const jam_measure_result *a, const jam_measure_result *b) {
  return a->outcome == b->outcome && a->damage == b->damage && a->tau_t == b->tau_t &&
         a->period == b->period && a->tau_d == b->tau_d && a->steps == b->steps &&
         memcmp(&a->flow, &b->flow, sizeof a->flow) == 0;
}

int main(void) {
  const int64_t n = 400;
  jam_measure_result *res = calloc((size_t)n, sizeof *res), *one = calloc((size_t)n, sizeof *one);
  if (!res || !one)
    return 1;
  int threads = jam_ensemble_threads(0), bad = 0;
  printf("# left circular, vmax = inf, L = 4N, %lld samples per N, %d threads\n", (long long)n,
         threads);
  printf("# N tau_t tau_d tau_d_sem 3-1/N settled damaged\n");
  for (int32_t N = 5; N <= 80; N *= 2) {
    jam_measure_spec spec = {.rule = &jam_rule_left,
                             .L = 4 * N,
                             .N = N,
                             .vmax = JAM_RING_VMAX_INF,
                             .vinit = JAM_RING_VINIT_RING,
                             .max_steps = 1000000,
                             .seed = 1993,
                             .damage = 1};
    int st = jam_ensemble_run(n, threads, sample, &spec, res, sizeof *res, NULL, NULL);
    if (st != JAM_OK) {
      fprintf(stderr, "ensemble: %s\n", jam_status_string(st));
      return 1;
    }
    jam_measure_summary s;
    jam_measure_summarize(&spec, res, n, &s);
    double mean = jam_stats_moments_mean(&s.tau_d), sem = jam_stats_moments_sem(&s.tau_d);
    double law = 3.0 - 1.0 / N;
    /* the law is exact per run (tau_d is 2 when car 0 is hit, else 3):
       within 4 standard errors, or exact where every run agrees */
    if (fabs(mean - law) > 4 * sem + 1e-12 && !(sem == 0 && fabs(mean - law) < 1.0 / N))
      bad = 1;
    printf("%d %.3f %.4f %.4f %.4f %lld %lld\n", N, jam_stats_moments_mean(&s.tau_t), mean, sem,
           law, (long long)s.settled, (long long)s.tau_d.n);
    if (N == 20) { /* the same grid point on one thread: the same bytes */
      int differ = jam_ensemble_run(n, 1, sample, &spec, one, sizeof *one, NULL, NULL) != JAM_OK;
      for (int64_t i = 0; i < n && !differ; i++)
        differ = !same(&one[i], &res[i]);
      if (differ) {
        printf("# 1 thread and %d threads DIFFER\n", threads);
        bad = 1;
      } else {
        printf("# N = 20 on 1 thread: every sample's result the same bytes as on %d\n", threads);
      }
    }
  }
  printf("# %s\n", bad ? "FAILED" : "<tau_d> = 3 - 1/N within the errors at every N");
  free(res);
  free(one);
  return bad;
}
