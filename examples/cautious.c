/* cautious.c -- a user's own rule: a cautious driver who keeps one more empty cell, run like the
 * built-in ones. */
/* SPDX-License-Identifier: MIT */
/* Build against the installed library:
     cc cautious.c $(pkg-config --cflags --libs jamlab) -o cautious
   The rule is a const jam_rule in this program; the library's ensemble,
   transient runs and steady-state detector take it exactly as they take
   jam_rule_parallel. Prints the steady flow of both rules over density with
   the throughput laws min(vmax rho, 1 - rho) (paper) and
   min(vmax rho, 1 - 2 rho) (cautious), and exits 1 if a law fails. */
#include <jamlab.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

/* The speed update: v <- min(v + 1, gap - 1, vmax), never below 0, every car
   from the configuration at the start of the step (parallel update). A
   plain counted loop over the structure of arrays, so it vectorizes. */
static void cautious_speeds(const jam_rule *rule, jam_ring *r, jam_rng *rng) {
  (void)rule;
  (void)rng;
  const int32_t N = r->N, L = r->L, cap = jam_ring_vcap(r);
  int32_t *restrict x = r->x, *restrict v = r->v;
  for (int32_t i = 0; i + 1 < N; i++) {
    int32_t g = x[i + 1] - x[i] - 1;
    g += g < 0 ? L : 0;
    int32_t room = g > 0 ? g - 1 : 0, w = v[i] + 1;
    w = w < room ? w : room;
    v[i] = w < cap ? w : cap;
  }
  int32_t g = N == 1 ? L - 1 : x[0] - x[N - 1] - 1; /* the last car sees car 0 */
  g += g < 0 ? L : 0;
  int32_t room = g > 0 ? g - 1 : 0, w = v[N - 1] + 1;
  w = w < room ? w : room;
  v[N - 1] = w < cap ? w : cap;
}

static void cautious_step(const jam_rule *rule, jam_ring *r, jam_rng *rng) {
  cautious_speeds(rule, r, rng);
  jam_update_move(r);
}

/* The descriptor: deterministic, label-free (not pinned), and the paper's
   parallel-update damage (one car with v >= 1 loses 1 before moving). */
static const jam_rule cautious = {
    .name = "cautious",
    .description = "parallel update, v <- min(v+1, gap-1, vmax): one spare cell of headway",
    .flags = 0,
    .step = cautious_step,
    .speeds = cautious_speeds,
    .damage = JAM_RULE_DAMAGE_BEFORE_MOVE,
    .damage_dv = 1,
    .damage_vmin = 1,
};

/* One ensemble sample of a grid point: jam_measure_sample draws its start
   from its own stream (seed, L, N, i), so threads do not change results. */
static int sample(void *ctx, int64_t i, void *result) {
  return jam_measure_sample(ctx, i, result);
}

/* Mean steady flow and mean tau_t of `n` samples of rule at N cars on L
   cells, vmax 5, on all threads. */
static int measure(const jam_rule *rule, int32_t L, int32_t N, int64_t n,
                   jam_measure_summary *sum) {
  jam_measure_spec spec = {.rule = rule,
                           .L = L,
                           .N = N,
                           .vmax = 5,
                           .vinit = JAM_RING_VINIT_VMAX,
                           .max_steps = 1000000,
                           .seed = 2026,
                           .damage = 1};
  jam_measure_result *res = malloc((size_t)n * sizeof *res);
  if (!res)
    return JAM_ENOMEM;
  int st =
      jam_ensemble_run(n, jam_ensemble_threads(0), sample, &spec, res, sizeof *res, NULL, NULL);
  if (st == JAM_OK)
    jam_measure_summarize(&spec, res, n, sum);
  free(res);
  return st;
}

int main(void) {
  if (jam_rule_check(&cautious) != JAM_OK) {
    fprintf(stderr, "cautious: the rule descriptor is not valid\n");
    return 1;
  }
  const int32_t L = 700;
  int bad = 0;
  printf("# rule rho flow law tau_t tau_d settled/samples\n");
  for (int32_t N = 35; N <= 350; N += 35) { /* rho = 0.05 .. 0.5 */
    const jam_rule *rules[2] = {&jam_rule_parallel, &cautious};
    for (int k = 0; k < 2; k++) {
      jam_measure_summary s;
      int st = measure(rules[k], L, N, 16, &s);
      if (st != JAM_OK) {
        fprintf(stderr, "cautious: %s\n", jam_status_string(st));
        return 1;
      }
      double rho = (double)N / L, flow = jam_stats_moments_mean(&s.flow);
      double room = k == 0 ? 1 - rho : 1 - 2 * rho, law = 5 * rho < room ? 5 * rho : room;
      law = law > 0 ? law : 0; /* jammed for good: flow 0 */
      /* every start settles (vmax 5, these densities) and the law is exact */
      if (s.settled != s.samples || fabs(flow - law) > 1e-9)
        bad = 1;
      printf("%s %.3f %.6f %.6f %.1f %.1f %lld/%lld\n", rules[k]->name, rho, flow, law,
             jam_stats_moments_mean(&s.tau_t), jam_stats_moments_mean(&s.tau_d),
             (long long)s.settled, (long long)s.samples);
    }
  }
  printf("# %s\n", bad ? "a throughput law FAILED" : "both throughput laws hold at every density");
  return bad;
}
