/* cmd_transient.c -- `jamlab transient`: transient and damage times over (L, N) grids (Figs 3, 4, 6). */
/* SPDX-License-Identifier: MIT */
#include <config.h>

#include <stdio.h>
#include <stdlib.h>

#include "jam_cli.h"
#include "jam_cmd.h"
#include "jam_gridcli.h"

#define CMD "transient"

static void usage(void) {
  printf("Usage: jamlab transient [OPTION]...\n"
         "Measure the transient time tau_t (random start to the steady state) and,\n"
         "from that steady state, the damage time tau_d after the paper's\n"
         "disturbance, over a grid of ring sizes and densities (paper, Figs 3, 4, 6).\n"
         "One row per grid point: means over the samples that settled, with\n"
         "standard errors; censored runs and cycles are counted, not averaged.\n\n");
}

static void rows(jam_dat *d, const struct jam_gridcli_opts *o, const jam_measure_summary *sum,
                 int n) {
  (void)o;
  jam_dat_printf(d, "# tau_t: steps to the steady state (first t with C(t+1) a translation of"
                    " C(t)), mean over settled samples; tau_d: the same after the"
                    " disturbance; *_err: standard error; *_sd: standard deviation\n");
  jam_dat_columns(d, "L cars density samples settled tau_t tau_t_err tau_t_sd tau_d tau_d_err"
                     " tau_d_sd censored cycles cycle_onset cycle_period damage_censored"
                     " damage_cycles undisturbed");
  for (int k = 0; k < n; k++) {
    const jam_measure_summary *s = &sum[k];
    jam_dat_printf(d, "%d %d %.10g %lld %lld", s->L, s->N, (double)s->N / s->L,
                   (long long)s->samples, (long long)s->settled);
    jam_gridcli_num(d, jam_stats_moments_mean(&s->tau_t));
    jam_gridcli_num(d, jam_stats_moments_sem(&s->tau_t));
    jam_gridcli_num(d, jam_stats_moments_sd(&s->tau_t));
    jam_gridcli_num(d, jam_stats_moments_mean(&s->tau_d));
    jam_gridcli_num(d, jam_stats_moments_sem(&s->tau_d));
    jam_gridcli_num(d, jam_stats_moments_sd(&s->tau_d));
    jam_dat_printf(d, " %lld %lld", (long long)s->censored, (long long)s->cycles);
    jam_gridcli_num(d, jam_stats_moments_mean(&s->cycle_onset));
    jam_gridcli_num(d, jam_stats_moments_mean(&s->cycle_period));
    jam_dat_printf(d, " %lld %lld %lld\n", (long long)s->damage_censored,
                   (long long)s->damage_cycles, (long long)s->undisturbed);
  }
}

static int exec_transient(int argc, char **argv) {
  return jam_gridcli_exec(CMD, argc, argv, "100,200,400", "0.05:0.95:0.05", 100, usage, 1, rows);
}

const struct jam_cmd jam_cmd_transient = {
    "transient", "transient and damage times over sizes and densities (Figs 3, 4, 6)",
    exec_transient};
