/* jam_platoon.c -- replicas of the platoon behind a slow leader, braking intervals (paper, sec. 6). */
/* SPDX-License-Identifier: MIT */
#include <stdlib.h>

#include "jam_platoon.h"
#include "jam_rng.h"
#include "jam_status.h"

double jam_platoon_min_length(const jam_platoon_spec *s) {
  return s->N * (s->p.v_lead + s->p.alpha) + s->p.vmax + s->p.beta + 2;
}

int64_t jam_platoon_brakes_observe(jam_platoon_brakes *k, int64_t t, int b) {
  int64_t tau = 0;
  if (b) {
    if (!k->in_episode && k->last_end >= 0)
      tau = t - k->last_end - 1;
    k->last_end = t;
  }
  k->in_episode = b;
  return tau;
}

int jam_platoon_replica(const jam_platoon_spec *s, int64_t r, jam_platoon_result *res) {
  *res = (jam_platoon_result){.status = JAM_OK};
  jam_cont *c;
  int st = jam_cont_alloc(&c, s->N, s->L + (double)r * s->dL, s->prec, &s->p);
  if (st != JAM_OK)
    return res->status = st;
  if (s->eps > 0) {
    jam_rng rng;
    jam_rng_init(&rng, s->seed, (uint64_t)r);
    jam_cont_perturb(c, &rng, s->eps);
  }
  int64_t cap = 1024;
  int ok = 1;
  jam_platoon_brakes k = JAM_PLATOON_BRAKES_ZERO;
  res->tau = malloc((size_t)cap * sizeof *res->tau);
  if (!res->tau) {
    jam_cont_free(c);
    return res->status = JAM_ENOMEM;
  }
  for (int64_t t = 0; t < s->transient + s->steps && ok; t++) {
    if ((t & 1023) == 0 && s->stop && *s->stop) {
      st = JAM_ECANCELED;
      break;
    }
    int b = jam_cont_step(c, &ok);
    if (t < s->transient) { /* an episode may run on into the measured steps */
      k.in_episode = b;
      continue;
    }
    res->brakings += b;
    res->episodes += b && !k.in_episode;
    int64_t tau = jam_platoon_brakes_observe(&k, t, b);
    if (tau > 0) {
      if (res->n == cap) {
        cap *= 2;
        int64_t *w = realloc(res->tau, (size_t)cap * sizeof *w);
        if (!w) {
          st = JAM_ENOMEM;
          break;
        }
        res->tau = w;
      }
      res->tau[res->n++] = tau;
    }
  }
  jam_cont_free(c);
  if (st == JAM_OK && !ok)
    st = JAM_EINVAL;
  return res->status = st;
}
