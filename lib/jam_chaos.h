/* jam_chaos.h -- chaos against round-off: how fast nearby continuous-model runs separate. */
/* SPDX-License-Identifier: MIT */
#ifndef JAM_CHAOS_H
#define JAM_CHAOS_H

#include <signal.h>
#include <stdint.h>

#include "jam_cont.h"
#include "jam_status.h"

#ifdef __cplusplus
extern "C" {
#endif

/* The experiment (paper, section 6: "float and double runs diverge at the
   same rate"): the platoon of jam_cont_alloc (N cars at 1..N at rest behind
   the held leader) run three times: in double on a ring of length L, in
   float on L, in double on L + dL. */
typedef struct jam_chaos_spec {
  int32_t N;    /* cars, >= 2 */
  double L, dL; /* ring lengths L and L + dL (cells), both > N */
  jam_cont_params p;
  int64_t steps; /* steps, >= 0 */
  int64_t every; /* steps between rows, >= 1 */
} jam_chaos_spec;

/* The distances against time, and what they show. */
typedef struct jam_chaos_result {
  int64_t rows; /* steps / every + 1 */
  int64_t every;
  double *d_precision; /* rows values: double on L against float on L after
                          step r * every (jam_chaos_distance); owned */
  double *d_length;    /* rows values: double on L against double on L + dL; owned */
  double growth_precision, growth_length; /* jam_chaos_growth of each, per step */
  int64_t onset_precision, onset_length;  /* first row step with d > 0, or -1 */
  int64_t macro_precision, macro_length;  /* first row step with d > 0.1, or -1 */
} jam_chaos_result;

/* jam_chaos_distance: the RMS difference, over the cars, of the distances
   behind the leader (car N-1) of two platoons a and b of the same N (each
   distance taken on its own ring, so rings of different L compare), in
   *d (cells). work: 2 N doubles of the caller's. Returns JAM_OK, or
   JAM_EINVAL if a and b differ in N. */
jam_status jam_chaos_distance(const jam_cont *a, const jam_cont *b, double *work, double *d);

/* jam_chaos_growth: the growth rate of the distances d[0..rows-1] (row r
   after step r * every): the least-squares slope (jam_stats_linfit) of
   ln d against the step over the rows with 1e-9 < d < 0.1 (between the
   round-off floor and saturation), in *rate (per step), NaN with fewer
   than 3 such rows. Returns JAM_OK or JAM_ENOMEM. */
jam_status jam_chaos_growth(const double *d, int64_t rows, int64_t every, double *rate);

/* jam_chaos_run: the three runs of spec, their distances every `every`
   steps with growth rates, onsets and macroscopic times. stop (may be
   NULL) is checked every 1024 steps. Fills *out (release with
   jam_chaos_result_free, also after a failure). Returns JAM_OK, JAM_EINVAL
   (a bad spec, or a platoon wrapped onto itself: L too small), JAM_ENOMEM
   or JAM_ECANCELED. */
jam_status jam_chaos_run(const jam_chaos_spec *spec, const volatile sig_atomic_t *stop,
                  jam_chaos_result *out);

/* jam_chaos_result_free: release the arrays of r and zero it. */
void jam_chaos_result_free(jam_chaos_result *r);

#ifdef __cplusplus
}
#endif

#endif
