/* cmd_transient.c -- `jamlab transient`: transient and damage times over (L, N) grids (Figs 3, 4, 6). */
/* SPDX-License-Identifier: MIT */
#include <config.h>

#include <math.h>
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
         "standard errors; censored runs and cycles are counted, not averaged.\n\n"
         "The disturbance (default: the rule's own; parallel and right: a car with\n"
         "v >= 1 loses 1 before the motion, left: a car with v >= 2 loses 2 right\n"
         "after it):\n"
         "      --damage-dv=K      a car with v >= K loses K\n"
         "      --damage-when=W    rule (default), before or after the motion ('before'\n"
         "                         needs a speed phase: parallel, or right's own step)\n"
         "      --damage-stats     more columns on the disturbance's consequences:\n"
         "                         disturbed (samples disturbed), recovered (fraction of\n"
         "                         them whose configuration one step after the disturbed\n"
         "                         step equals the undisturbed one, every cell and speed:\n"
         "                         'no consequences at all'), same_state (fraction whose\n"
         "                         new steady state is a translation of the old one: 'no\n"
         "                         lasting effect'), tau_d_median, tau_d_p90, tau_d_max\n"
         "                         (per-sample tau_d), chain (mean number of 'tight' cars,\n"
         "                         gap = speed, right behind the disturbed car: the ones\n"
         "                         that must brake in turn), chain_match (fraction of the\n"
         "                         settled damage runs with tau_d = chain + 1),\n"
         "                         chain_longest (mean longest run of tight cars) and\n"
         "                         tight (mean fraction of tight cars) in the steady state\n\n"
         "--p, --p0 and --cruise take only 0 here (no noise): a noisy ring has no\n"
         "steady state to detect; 'jamlab flow --p P' measures its stationary flow.\n\n");
}

static void rows(jam_dat *d, const struct jam_gridcli_opts *o, const jam_measure_summary *sum,
                 int n) {
  jam_dat_printf(d, "# tau_t: steps to the steady state (first t with C(t+1) a translation of"
                    " C(t)), mean over settled samples; tau_d: the same after the"
                    " disturbance; *_err: standard error; *_sd: standard deviation\n");
  const int more = o->base.damage_stats;
  if (more)
    jam_dat_printf(d, "# disturbed: samples whose steady state S was disturbed; recovered: "
                      "fraction of them whose configuration one step after the disturbed step "
                      "equals the undisturbed one (cells, speeds, labels); same_state: fraction "
                      "whose damage run settled in a translation of S; tau_d_median, "
                      "tau_d_p90, tau_d_max: over the settled damage runs; a car is tight when "
                      "its gap equals its speed; chain: mean number of tight cars right behind "
                      "the disturbed car in S; chain_match: fraction of the settled damage runs "
                      "with tau_d = chain + 1; chain_longest: mean longest run of tight cars in "
                      "S; tight: mean fraction of tight cars in S\n");
  jam_dat_columns(d, more ? "L cars density samples settled tau_t tau_t_err tau_t_sd tau_d"
                            " tau_d_err tau_d_sd censored cycles cycle_onset cycle_period"
                            " damage_censored damage_cycles undisturbed disturbed recovered"
                            " same_state tau_d_median tau_d_p90 tau_d_max chain chain_err"
                            " chain_match chain_longest tight"
                          : "L cars density samples settled tau_t tau_t_err tau_t_sd tau_d"
                            " tau_d_err tau_d_sd censored cycles cycle_onset cycle_period"
                            " damage_censored damage_cycles undisturbed");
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
    jam_dat_printf(d, " %lld %lld %lld", (long long)s->damage_censored,
                   (long long)s->damage_cycles, (long long)s->undisturbed);
    if (more) {
      double nd = (double)s->disturbed, ns = (double)s->tau_d.n;
      jam_dat_printf(d, " %lld", (long long)s->disturbed);
      jam_gridcli_num(d, nd > 0 ? (double)s->recovered / nd : NAN);
      jam_gridcli_num(d, nd > 0 ? (double)s->same_state / nd : NAN);
      jam_gridcli_num(d, s->tau_d_median);
      jam_gridcli_num(d, s->tau_d_p90);
      jam_gridcli_num(d, s->tau_d_max);
      jam_gridcli_num(d, jam_stats_moments_mean(&s->chain));
      jam_gridcli_num(d, jam_stats_moments_sem(&s->chain));
      jam_gridcli_num(d, ns > 0 ? (double)s->chain_match / ns : NAN);
      jam_gridcli_num(d, jam_stats_moments_mean(&s->chain_longest));
      jam_gridcli_num(d, jam_stats_moments_mean(&s->tight_fraction));
    }
    jam_dat_printf(d, "\n");
  }
}

static int merge_transient(int argc, char **argv, const struct jam_merge *m) {
  return jam_gridcli_exec(CMD, argc, argv, "100,200,400", "0.05:0.95:0.05", 100, usage, 1, rows,
                          NULL, m);
}

static int exec_transient(int argc, char **argv) { return merge_transient(argc, argv, NULL); }

const struct jam_cmd jam_cmd_transient = {
    "transient", "transient and damage times over sizes and densities (Figs 3, 4, 6)",
    exec_transient, merge_transient};
