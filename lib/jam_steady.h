/* jam_steady.h -- steady states and cycles: C(t+p) a translation of C(t). */
/* SPDX-License-Identifier: MIT */
#ifndef JAM_STEADY_H
#define JAM_STEADY_H

#include <signal.h>
#include <stdint.h>

#include "jam_ring.h"
#include "jam_update.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Two configurations are equivalent (~) when one is a translation of the
   other: their cyclic sequences of (gap, v) pairs agree up to a rotation
   (label-free, parallel scheme) or exactly from car 0 on (pinned: the
   circular schemes, whose demon marks car 0). See DESIGN.md. */

/* What observing one more configuration found. */
enum jam_steady_event {
  JAM_STEADY_EVENT_NONE = 0,  /* nothing yet */
  JAM_STEADY_EVENT_FIXED = 1, /* C(t) ~ C(t-1): a steady state */
  JAM_STEADY_EVENT_CYCLE = 2  /* C(t) ~ C(t-p) for the period p > 1 */
};

/* How a run from an initial condition ended. */
enum jam_steady_outcome {
  JAM_STEADY_SETTLED = 0, /* tau = first t with C(t+1) ~ C(t) */
  JAM_STEADY_CYCLE = 1,   /* tau = first t with C(t+p) ~ C(t), period p > 1 */
  JAM_STEADY_CENSORED = 2 /* neither within the step cap; tau is undefined */
};

typedef struct jam_steady_result {
  enum jam_steady_outcome outcome;
  int64_t tau;    /* steps (see outcome); -1 when censored */
  int64_t period; /* 1 when settled, p for a cycle, 0 when censored */
  int64_t steps;  /* steps simulated by the run, replays not counted */
} jam_steady_result;

/* The detector: fingerprints and copies of the last configuration and of a
   Brent snapshot, O(N) memory and O(N) work per observed step. */
typedef struct jam_steady jam_steady;

/* jam_steady_alloc: a detector for rings of N cars; pinned as
   jam_update_pinned. Stores it in *out (free with jam_steady_free).
   Returns JAM_OK, JAM_EINVAL (N < 1) or JAM_ENOMEM. */
int jam_steady_alloc(jam_steady **out, int32_t N, int pinned);

/* jam_steady_set_stop: jam_steady_run on s returns JAM_ECANCELED at its
   next check (within 64 steps) once *stop is non-zero; NULL: never. */
void jam_steady_set_stop(jam_steady *s, const volatile sig_atomic_t *stop);

/* jam_steady_free: release s; NULL is a no-op. */
void jam_steady_free(jam_steady *s);

/* jam_steady_start: forget the past and record r as C(0). */
void jam_steady_start(jam_steady *s, const jam_ring *r);

/* jam_steady_observe: record r as the next configuration C(t) and compare
   it with C(t-1) and with the Brent snapshot (Brent's cycle detection finds
   the least period of a cycle of any length, within about two periods of
   entering it). Returns the event; for JAM_STEADY_EVENT_CYCLE the period is
   jam_steady_period(s). */
enum jam_steady_event jam_steady_observe(jam_steady *s, const jam_ring *r);

/* jam_steady_period: the period found by the last JAM_STEADY_EVENT_CYCLE event. */
int64_t jam_steady_period(const jam_steady *s);

/* jam_steady_equivalent: 1 if rings a and b (same L and N) are translations
   of each other in the sense above, else 0. Exact; O(N) time (a KMP search
   for the rotation when not pinned). Allocates O(N) scratch; returns -1 if
   that fails. */
int jam_steady_equivalent(const jam_ring *a, const jam_ring *b, int pinned);

/* jam_steady_onset: after jam_steady_observe reported a cycle of period p,
   the onset: the first t with C(t+p) ~ C(t), found by replaying scheme sch
   from the C(0) that jam_steady_start recorded (shape: any ring of the same
   L, N and vmax). Stores it in *onset. The detector must be restarted
   before further observations. Returns JAM_OK or JAM_ENOMEM. */
int jam_steady_onset(jam_steady *s, const jam_ring *shape,
                     enum jam_update_scheme sch, int64_t p, int64_t *onset);

/* jam_steady_run: step r under scheme sch from its current configuration,
   taken as C(0), until a steady state or a cycle is found or max_steps
   steps have been made. s must be a detector for r's N and the scheme's
   pinning. On return r holds the last configuration simulated (C(tau+1)
   when settled) and *res the outcome. For a cycle the onset tau is found by
   replaying from C(0), which s keeps. Configurations are compared every 8
   to 64 steps (the stride grows with t) with a cheap fingerprint that tests
   the translations by 0 and by 1 car; the exact step is found by replaying
   from a checkpoint and confirmed exactly, and any other repetition is left
   to Brent's method (then resolved exactly). A steady state is found whenever
   tau <= max_steps - 1, a cycle only once Brent's method has caught it within
   the cap (otherwise the run is censored). Returns JAM_OK, JAM_EINVAL (s made
   for another N), JAM_ENOMEM, or JAM_ECANCELED (see jam_steady_set_stop). */
int jam_steady_run(jam_ring *r, enum jam_update_scheme sch, int64_t max_steps,
                   jam_steady *s, jam_steady_result *res);

#ifdef __cplusplus
}
#endif

#endif
