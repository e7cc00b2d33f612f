/* jam_measure.c -- transient and damage times (paper, section 3) and steady flow of one sample. */
/* SPDX-License-Identifier: MIT */
#include <math.h>
#include <stddef.h>

#include "jam_measure.h"
#include "jam_status.h"

uint64_t jam_measure_stream(int32_t L, int32_t N, int64_t i) {
  return jam_rng_mix(((uint64_t)(uint32_t)L << 32) | (uint32_t)N) + (uint64_t)i;
}

jam_status jam_measure_sample(const jam_measure_spec *spec, int64_t i, jam_measure_result *res) {
  jam_ring *r = NULL;
  jam_transient *det = NULL;
  *res = (jam_measure_result){JAM_STEADY_CENSORED, JAM_MEASURE_DAMAGE_SKIPPED, -1, 0, -1, NAN, 0};
  if (!spec->rule || spec->max_steps < 1 ||
      (spec->vinit != JAM_RING_VINIT_RING && spec->vinit != JAM_RING_VINIT_VMAX))
    return JAM_EINVAL;
  int status = jam_ring_alloc(&r, spec->L, spec->N, spec->vmax);
  if (status == JAM_OK)
    status = jam_transient_alloc(&det, spec->N, spec->rule);
  if (status != JAM_OK)
    goto done;
  jam_transient_set_stop(det, spec->stop);
  jam_rng rng;
  jam_rng_init(&rng, spec->seed, jam_measure_stream(spec->L, spec->N, i));
  jam_ring_random(r, &rng, spec->vinit);
  jam_steady_result run;
  if ((status = jam_transient_run(det, r, spec->max_steps, &run)) != JAM_OK)
    goto done;
  res->outcome = (int8_t)run.outcome;
  res->tau_t = run.tau;
  res->period = run.period;
  res->steps = run.steps;
  if (run.outcome == JAM_STEADY_CENSORED)
    goto done;
  /* flow over one period; a steady state repeats its speed sum every step */
  int64_t sum = jam_ring_speed_sum(r);
  if (run.outcome == JAM_STEADY_CYCLE) {
    sum = 0;
    for (int64_t k = 0; k < run.period; k++) {
      jam_rule_step(spec->rule, r, &rng);
      sum += jam_ring_speed_sum(r);
    }
  }
  res->flow = (double)sum / ((double)run.period * (double)spec->L);
  if (!spec->damage || run.outcome != JAM_STEADY_SETTLED)
    goto done;
  int32_t car;
  status = jam_rule_step_disturbed(spec->rule, r, &rng, &car);
  if (status == JAM_ENONE) {
    status = JAM_OK;
    res->damage = JAM_MEASURE_DAMAGE_NONE;
    goto done;
  }
  if (status != JAM_OK)
    goto done;
  jam_steady_result dmg;
  if ((status = jam_transient_run(det, r, spec->max_steps, &dmg)) != JAM_OK)
    goto done;
  res->steps += 1 + dmg.steps;
  res->damage = dmg.outcome == JAM_STEADY_SETTLED  ? JAM_MEASURE_DAMAGE_SETTLED
                : dmg.outcome == JAM_STEADY_CYCLE ? JAM_MEASURE_DAMAGE_CYCLE
                                           : JAM_MEASURE_DAMAGE_CENSORED;
  if (dmg.outcome == JAM_STEADY_SETTLED)
    res->tau_d = dmg.tau;
done:
  jam_transient_free(det);
  jam_ring_free(r);
  return status;
}

void jam_measure_summarize(const jam_measure_spec *spec, const jam_measure_result *results,
                           int64_t n, jam_measure_summary *out) {
  *out = (jam_measure_summary){.L = spec->L, .N = spec->N, .samples = n,
                               .tau_t = JAM_STATS_MOMENTS_ZERO, .tau_d = JAM_STATS_MOMENTS_ZERO,
                               .cycle_onset = JAM_STATS_MOMENTS_ZERO,
                               .cycle_period = JAM_STATS_MOMENTS_ZERO, .flow = JAM_STATS_MOMENTS_ZERO};
  for (int64_t i = 0; i < n; i++) {
    const jam_measure_result *r = &results[i];
    out->steps += r->steps;
    if (r->outcome == JAM_STEADY_SETTLED) {
      out->settled++;
      jam_stats_moments_add(&out->tau_t, (double)r->tau_t);
    } else if (r->outcome == JAM_STEADY_CYCLE) {
      out->cycles++;
      jam_stats_moments_add(&out->cycle_onset, (double)r->tau_t);
      jam_stats_moments_add(&out->cycle_period, (double)r->period);
    } else {
      out->censored++;
    }
    if (r->outcome != JAM_STEADY_CENSORED)
      jam_stats_moments_add(&out->flow, r->flow);
    switch (r->damage) {
    case JAM_MEASURE_DAMAGE_SETTLED: jam_stats_moments_add(&out->tau_d, (double)r->tau_d); break;
    case JAM_MEASURE_DAMAGE_CENSORED: out->damage_censored++; break;
    case JAM_MEASURE_DAMAGE_CYCLE: out->damage_cycles++; break;
    case JAM_MEASURE_DAMAGE_NONE: out->undisturbed++; break;
    default: break;
    }
  }
}
