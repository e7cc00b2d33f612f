/* jam_platoon.h -- the slow-leader platoon experiment: braking intervals of the last car. */
/* SPDX-License-Identifier: MIT */
#ifndef JAM_PLATOON_H
#define JAM_PLATOON_H

#include <signal.h>
#include <stdint.h>

#include "jam_cont.h"

#ifdef __cplusplus
extern "C" {
#endif

/* One experiment (paper, section 6): N cars at 1..N at rest behind a leader
   held at v_lead, on a ring of length L + r dL for replica r (the paper's
   replicas differ only in L), optionally with initial positions perturbed
   by eps (stream r of the seed), `transient` steps discarded, `steps`
   measured. */
typedef struct jam_platoon_spec {
  int32_t N;
  double L, dL;
  jam_cont_params p;
  enum jam_cont_precision prec;
  int64_t transient, steps;
  double eps;
  uint64_t seed;
  const volatile sig_atomic_t *stop; /* checked every 1024 steps; may be NULL */
} jam_platoon_spec;

/* The braking record of one replica. tau = the number of steps from the end
   of one braking episode of the last car to the start of the next (the
   steps in between, in which it did not brake: tau >= 1); an episode is a
   run of consecutive steps in which rule 1 lowered its speed. Only
   intervals lying wholly in the measured steps count. */
typedef struct jam_platoon_result {
  int status;       /* JAM_OK, JAM_EINVAL (the platoon wrapped onto itself), JAM_ENOMEM,
                       JAM_ECANCELED (*stop was set) */
  int64_t brakings; /* braking steps of the last car, measured steps */
  int64_t episodes; /* braking episodes that started in the measured steps */
  int64_t n;        /* intervals */
  int64_t *tau;     /* n intervals, malloc'ed, owned by the caller */
} jam_platoon_result;

/* The interval bookkeeping, step by step (start from JAM_PLATOON_BRAKES_ZERO). */
typedef struct jam_platoon_brakes {
  int in_episode;   /* the last car braked in the previous step */
  int64_t last_end; /* the last braking step seen, -1 before the first */
} jam_platoon_brakes;

#define JAM_PLATOON_BRAKES_ZERO ((jam_platoon_brakes){0, -1})

/* jam_platoon_brakes_observe: step t (increasing) had braking flag b. Returns the
   interval that ends with it (a braking step after at least one step
   without braking, with an earlier braking seen): tau >= 1; else 0. */
int64_t jam_platoon_brakes_observe(jam_platoon_brakes *k, int64_t t, int b);

/* jam_platoon_replica: run replica r of spec into *res (res->tau to be freed
   by the caller, also on failure). Returns res->status. */
int jam_platoon_replica(const jam_platoon_spec *spec, int64_t r, jam_platoon_result *res);

/* jam_platoon_min_length: a ring shorter than this cannot hold the platoon
   at cruising speed (every car at v_lead, at least v_lead + alpha behind
   the next) with the leader clear of the tail; runs on longer rings are
   still watched step by step and fail with JAM_EINVAL if the leader comes
   within reach of the tail. */
double jam_platoon_min_length(const jam_platoon_spec *spec);

#ifdef __cplusplus
}
#endif

#endif
