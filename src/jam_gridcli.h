/* jam_gridcli.h -- the (L, N) grid options and the ensemble run shared by transient and flow. */
/* SPDX-License-Identifier: MIT */
#ifndef JAM_GRIDCLI_H
#define JAM_GRIDCLI_H

#include <stdint.h>

#include "jam_dat.h"
#include "jam_measure.h"
#include "jam_noise.h"
#include "jam_shard.h"
#include "jam_stationary.h"

/* Options of a grid command. */
struct jam_gridcli_opts {
  jam_measure_spec base; /* scheme, vmax, vinit, max_steps, seed */
  double *lengths, *densities, *cars;
  int nlengths, ndensities, ncars;
  int64_t samples;
  int threads; /* 0: OpenMP's default */
  const char *output;
  const char *arg_lengths, *arg_densities, *arg_cars; /* the lists as given, or NULL */
  int skip_empty; /* --skip-empty: leave out the grid points with no car */
  int nskipped;   /* the grid points left out */
  /* the disturbance options of a damage command (transient): copied into
     base (damage_dv, damage_when, damage_stats) */
  int64_t damage_dv;
  int damage_when; /* enum jam_rule_damage; 0: the rule's own */
  int damage_stats;
  int have_damage_opt; /* one of them was given */
  /* the noise (--p, --p0, --cruise; zero: the paper's deterministic rule,
     run as before) and the stationary run of a noisy one (flow) */
  jam_noise noise;
  int start;      /* enum jam_stationary_start (--start) */
  int64_t warmup; /* --warmup; -1: jam_stationary_default_warmup(L) */
  int64_t steps;  /* --steps measured */
  int have_stationary_opt; /* --start, --warmup or --steps was given */
  int have_max_steps;      /* --max-steps was given */
  struct jam_shard_opts shard; /* --shard, --part, --resume */
  const struct jam_merge *merge; /* `jamlab merge`: the tasks' results; NULL: run them */
  const jam_shard_env *env;      /* where the tasks run (jam_gridcli_exec) */
};

/* jam_gridcli_usage: print the option lines common to the grid commands,
   with their defaults. */
void jam_gridcli_usage(int default_samples, const char *default_lengths,
                       const char *default_densities);

/* jam_gridcli_parse: parse argv of command cmd into *o (defaults first;
   default_lengths and default_densities are option strings). Prints
   cmd_usage() and the common lines for --help. Returns -1 to go on, or an
   exit status to return (0 after --help/--version). */
int jam_gridcli_parse(const char *cmd, int argc, char **argv, struct jam_gridcli_opts *o,
                      const char *default_lengths, const char *default_densities,
                      int64_t default_samples, void (*cmd_usage)(void));

/* jam_gridcli_free: release the lists of o. */
void jam_gridcli_free(struct jam_gridcli_opts *o);


/* What a grid command writes after the common header: its own comment
   lines, the columns line and one row per grid point. */
typedef void (*jam_gridcli_rows)(jam_dat *d, const struct jam_gridcli_opts *o,
                                 const jam_measure_summary *sum, int n);

/* What a grid command that measures noisy rings (flow) writes after the
   common header: its columns line and one row per grid point. */
typedef void (*jam_gridcli_noisy_rows)(jam_dat *d, const struct jam_gridcli_opts *o,
                                       const jam_stationary_summary *sum, int n);

/* jam_gridcli_exec: the whole of a grid command (transient, flow): parse
   with these defaults, open the output (jam_out: before the work), run the
   grid (damage as jam_measure_spec), write the header and rows(), commit
   the output. With noise (jam_noise_is_zero false) the grid runs
   stationary samples instead (jam_stationary_sample) and noisy_rows writes
   the rows; a command without noisy_rows (NULL: transient) refuses noise
   with exit 2 before any work. Without noise every byte and the code path
   are those of the deterministic command. The samples run through
   jam_shard_run: with --shard/--part they go to a part file and no table
   is written; with merge (non-NULL: `jamlab merge`) they are read from the
   parts and the table goes to merge->output. Returns the exit status. */
int jam_gridcli_exec(const char *cmd, int argc, char **argv, const char *default_lengths,
                     const char *default_densities, int64_t default_samples,
                     void (*cmd_usage)(void), int damage, jam_gridcli_rows rows,
                     jam_gridcli_noisy_rows noisy_rows, const struct jam_merge *merge);

/* jam_gridcli_noise_usage: the help lines of the noise options. */
void jam_gridcli_noise_usage(void);

/* jam_gridcli_num: print " x" to d, x as %.10g or "nan". */
void jam_gridcli_num(jam_dat *d, double x);

/* jam_gridcli_first: the same without the leading space (a row's first value). */
void jam_gridcli_first(jam_dat *d, double x);

#endif
