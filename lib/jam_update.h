/* jam_update.h -- one time step of the integer model under the three schemes. */
/* SPDX-License-Identifier: MIT */
#ifndef JAM_UPDATE_H
#define JAM_UPDATE_H

#include "jam_ring.h"
#include "jam_rng.h"

#ifdef __cplusplus
extern "C" {
#endif

/* The update schemes of the paper (section 2). Every sweep starts at car 0:
   the "update demon" travels with car 0. */
enum jam_update_scheme {
  JAM_UPDATE_PARALLEL = 0, /* all speeds from one configuration, then all move */
  JAM_UPDATE_RIGHT = 1,    /* cars 0, 1, ..., N-1, each moving after its update */
  JAM_UPDATE_LEFT = 2      /* cars 0, N-1, ..., 1: each sees the moved car ahead */
};

/* jam_update_parse: the scheme called `name` ("parallel", "right", "left")
   into *out. Returns JAM_OK or JAM_EINVAL. */
int jam_update_parse(const char *name, enum jam_update_scheme *out);

/* jam_update_name: the name of scheme s ("parallel", "right", "left"). */
const char *jam_update_name(enum jam_update_scheme s);

/* jam_update_pinned: 1 if the scheme marks car 0 (the demon), so that a
   steady state must map car 0 onto itself; 0 for the parallel scheme. */
int jam_update_pinned(enum jam_update_scheme s);

/* jam_update_step: one time step t -> t+1 in place: every car takes
   v <- min(v+1, gap, vmax) and moves v cells, in the order of scheme s.
   Cells stay in 0..L-1. */
void jam_update_step(jam_ring *r, enum jam_update_scheme s);

/* jam_update_step_disturbed: one step carrying the paper's damage
   perturbation (section 3), on a car drawn from rng:
   parallel and right circular: the speed of a car with v >= 1 is lowered by
   1 after the speed update, just before the motion; left circular: a car
   with v >= 2 loses 2 right after the motion. The car's label goes to *car.
   Returns JAM_OK, or JAM_ENONE when no car was fast enough (the step is then
   a plain step). */
int jam_update_step_disturbed(jam_ring *r, enum jam_update_scheme s,
                              jam_rng *rng, int32_t *car);

#ifdef __cplusplus
}
#endif

#endif
