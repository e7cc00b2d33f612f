/* cmd_open.c -- `jamlab open`: jam outflow and open-road boundaries (Figs 7, 8, 9). */
/* SPDX-License-Identifier: MIT */
#include <config.h>

#include <errno.h>
#include <getopt.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "jam_cli.h"
#include "jam_cmd.h"
#include "jam_dat.h"
#include "jam_diagram.h"
#include "jam_gpscript.h"
#include "jam_gridcli.h"
#include "jam_openrun.h"
#include "jam_progress.h"
#include "jam_stats.h"
#include "jam_status.h"

#define CMD "open"
#define NINJECT 6
#define NFORCED JAM_OPENRUN_NFORCED

struct opts {
  jam_openrun_spec spec;
  uint64_t seed;
  int variants, have_measure, have_density, have_jam;
  int64_t samples;
  int threads;
  const char *text, *dat, *gnuplot, *output, *headways;
};

static void usage(void) {
  printf(
      "Usage: jamlab open [OPTION]...\n"
      "The integer model (parallel update) on an open road of L cells: cars leave\n"
      "past the right end and enter at the left by one of several rules (the paper\n"
      "does not define them; section 5, Figs 7-9). Draws the space-time diagram\n"
      "(as 'jamlab spacetime') and measures the exit flow, the flow and headways\n"
      "at a cell, the density in the middle half of the road and, after a\n"
      "disturbance, the speeds of the slow-down wave and of the gap it leaves.\n\n"
      "  -L, --length=L         cells (default 100)\n"
      "      --vmax=K           speed limit (default 5)\n"
      "      --inject=RULE      none: nothing enters (Fig. 7); after: after the motion\n"
      "                         a car with v = vmax into cell 0 if empty; before: the\n"
      "                         same before the speed update; gap: after the motion,\n"
      "                         into cell 0 with v = min(vmax, gap); outside (default):\n"
      "                         a car always waits at cell -1 with v = vmax and enters\n"
      "                         by the ordinary rule; reservoir: the same at rest\n"
      "      --forced=WHICH     the car that accelerates at once, v = min(vmax, gap):\n"
      "                         none, cell0 (the car in cell 0), leftmost (default: the\n"
      "                         leftmost car on the road), entry (the waiting car)\n"
      "      --init=WHAT        jam (default: cars at rest in cells 0..J-1), empty, or\n"
      "                         random (each cell taken with probability --density)\n"
      "      --jam=J            cars of the initial jam (default L)\n"
      "  -r, --density=R        density of the random start (default 0.5)\n"
      "  -t, --steps=T          steps (default 100)\n"
      "      --measure-from=T0  first measured step (default T/2)\n"
      "      --point=P          the cell of the flow and headway measurement (default L/2)\n"
      "      --disturb=T        at step T the first car at or right of cell P loses 1\n"
      "  -s, --seed=S           seed of the random start (default 1)\n"
      "      --text=FILE        the diagram to FILE instead of standard output\n"
      "      --dat=FILE         one row per car and step: t car x v\n"
      "      --gnuplot=FILE     a gnuplot script that draws the --dat file\n"
      "  -o, --output=FILE      the measurements as a .dat table\n"
      "      --headways=FILE    the distribution of the headways at cell P (columns\n"
      "                         headway count fraction)\n"
      "      --variants         instead: every inject and forced rule over --samples\n"
      "                         random starts (density 0.3-1), the table to -o/stdout\n"
      "  -n, --samples=S        random starts per rule pair with --variants (default 20)\n"
      "  -j, --threads=N        threads for --variants (the output does not depend on it)\n"
      "  -h, --help             show this help and exit\n"
      "  -V, --version          show the version and exit\n");
}

static int parse(int argc, char **argv, struct opts *o) {
  enum { O_VMAX = 256, O_INJ, O_FORCED, O_INIT, O_JAM, O_MEAS, O_POINT, O_DIST, O_TEXT, O_DAT,
         O_GP, O_VAR, O_HEAD };
  static const struct option longopts[] = {
      {"length", required_argument, NULL, 'L'},    {"vmax", required_argument, NULL, O_VMAX},
      {"inject", required_argument, NULL, O_INJ},  {"forced", required_argument, NULL, O_FORCED},
      {"init", required_argument, NULL, O_INIT},   {"jam", required_argument, NULL, O_JAM},
      {"density", required_argument, NULL, 'r'},   {"steps", required_argument, NULL, 't'},
      {"measure-from", required_argument, NULL, O_MEAS},
      {"point", required_argument, NULL, O_POINT}, {"disturb", required_argument, NULL, O_DIST},
      {"seed", required_argument, NULL, 's'},      {"text", required_argument, NULL, O_TEXT},
      {"dat", required_argument, NULL, O_DAT},     {"gnuplot", required_argument, NULL, O_GP},
      {"output", required_argument, NULL, 'o'},    {"variants", no_argument, NULL, O_VAR},
      {"samples", required_argument, NULL, 'n'},   {"threads", required_argument, NULL, 'j'},
      {"headways", required_argument, NULL, O_HEAD},
      {"help", no_argument, NULL, 'h'},            {"version", no_argument, NULL, 'V'},
      {NULL, 0, NULL, 0}};
  int64_t L = 100, vmax = 5, jam = 0, T = 100, T0 = 0, P = 0, D = -1, n;
  *o = (struct opts){.seed = 1, .samples = 20};
  o->spec = (jam_openrun_spec){.inject = JAM_OPEN_INJECT_OUTSIDE, .forced = JAM_OPEN_FORCED_LEFTMOST,
                               .init = JAM_OPENRUN_JAM, .density = 0.5};
  int c, have_point = 0;
  jam_cli_getopt_reset();
  while ((c = getopt_long(argc, argv, ":L:r:t:s:o:n:j:hV", longopts, NULL)) != -1) {
    int bad = 0;
    switch (c) {
    case 'L': bad = jam_cli_int(CMD, "--length", optarg, 2, 10000000, &L); break;
    case O_VMAX: bad = jam_cli_int(CMD, "--vmax", optarg, 1, 1000000, &vmax); break;
    case O_INJ:
      if ((bad = jam_open_parse_inject(optarg, &o->spec.inject) != JAM_OK))
        jam_cli_error(CMD, "--inject: unknown rule '%s' (none, after, before, gap, outside, "
                           "reservoir)", optarg);
      break;
    case O_FORCED:
      if ((bad = jam_open_parse_forced(optarg, &o->spec.forced) != JAM_OK))
        jam_cli_error(CMD, "--forced: unknown choice '%s' (none, cell0, leftmost, entry)", optarg);
      break;
    case O_INIT:
      if (strcmp(optarg, "jam") == 0)
        o->spec.init = JAM_OPENRUN_JAM;
      else if (strcmp(optarg, "empty") == 0)
        o->spec.init = JAM_OPENRUN_EMPTY;
      else if (strcmp(optarg, "random") == 0)
        o->spec.init = JAM_OPENRUN_RANDOM;
      else {
        jam_cli_error(CMD, "--init: '%s' is not jam, empty or random", optarg);
        bad = 1;
      }
      break;
    case O_JAM:
      bad = jam_cli_int(CMD, "--jam", optarg, 0, 10000000, &jam);
      o->have_jam = 1;
      break;
    case 'r':
      bad = jam_cli_real(CMD, "--density", optarg, 0, 0, 1, &o->spec.density);
      o->have_density = 1;
      break;
    case 't': bad = jam_cli_int(CMD, "--steps", optarg, 1, INT64_C(1) << 40, &T); break;
    case O_MEAS:
      bad = jam_cli_int(CMD, "--measure-from", optarg, 0, INT64_C(1) << 40, &T0);
      o->have_measure = 1;
      break;
    case O_POINT:
      bad = jam_cli_int(CMD, "--point", optarg, 1, 10000000, &P);
      have_point = 1;
      break;
    case O_DIST: bad = jam_cli_int(CMD, "--disturb", optarg, 0, INT64_C(1) << 40, &D); break;
    case 's': bad = jam_cli_u64(CMD, "--seed", optarg, &o->seed); break;
    case O_TEXT: o->text = optarg; break;
    case O_DAT: o->dat = optarg; break;
    case O_GP: o->gnuplot = optarg; break;
    case 'o': o->output = optarg; break;
    case O_VAR: o->variants = 1; break;
    case O_HEAD: o->headways = optarg; break;
    case 'n': bad = jam_cli_int(CMD, "--samples", optarg, 1, 1000000, &o->samples); break;
    case 'j':
      bad = jam_cli_int(CMD, "--threads", optarg, 1, 4096, &n);
      o->threads = (int)n;
      break;
    default: return jam_cli_other_option(CMD, c, argv, usage);
    }
    if (bad)
      return JAM_EXIT_USAGE;
  }
  if (jam_cli_no_operands(CMD, argc, argv))
    return JAM_EXIT_USAGE;
  if (o->have_jam && jam > L) {
    jam_cli_error(CMD, "--jam: %lld cars do not fit on --length %lld", (long long)jam, (long long)L);
    return JAM_EXIT_USAGE;
  }
  if (have_point && P >= L) {
    jam_cli_error(CMD, "--point: cell %lld is not on the road of %lld cells", (long long)P,
                  (long long)L);
    return JAM_EXIT_USAGE;
  }
  if (o->have_measure && T0 >= T) {
    jam_cli_error(CMD, "--measure-from: %lld is not below --steps %lld", (long long)T0,
                  (long long)T);
    return JAM_EXIT_USAGE;
  }
  if (D >= T) {
    jam_cli_error(CMD, "--disturb: step %lld is not below --steps %lld", (long long)D, (long long)T);
    return JAM_EXIT_USAGE;
  }
  if (o->gnuplot && !o->dat) {
    jam_cli_error(CMD, "--gnuplot needs --dat (the script draws that file)");
    return JAM_EXIT_USAGE;
  }
  if (o->variants && (o->text || o->dat || o->gnuplot || o->headways)) {
    jam_cli_error(CMD, "--variants writes a table only: no --text, --dat, --gnuplot or --headways");
    return JAM_EXIT_USAGE;
  }
  o->spec.L = (int32_t)L;
  o->spec.vmax = (int32_t)vmax;
  o->spec.jam = (int32_t)(o->have_jam ? jam : L);
  o->spec.steps = T;
  o->spec.measure_from = o->have_measure ? T0 : T / 2;
  o->spec.point = (int32_t)(have_point ? P : L / 2);
  o->spec.disturb_at = D;
  return -1;
}

/* The diagram and the space-time rows, step by step. */
struct drawing {
  FILE *out;
  jam_dat *dat;
  char *line;
  int32_t *x, *v;
};

static int draw(void *arg, const jam_open *o) {
  struct drawing *d = arg;
  int32_t k = 0;
  for (int32_t i = 0; i < o->n_old; i++)
    if (o->x_old[i] >= 0) { /* a waiting car that stayed outside is not drawn */
      d->x[k] = o->x_old[i];
      d->v[k++] = o->v_old[i];
    }
  jam_diagram_line(d->line, o->L, k, d->x, d->v);
  fprintf(d->out, "%s\n", d->line);
  if (d->dat) {
    FILE *f = jam_dat_stream(d->dat);
    for (int32_t i = 0; i < k; i++)
      fprintf(f, "%lld %d %d %d\n", (long long)o->t, i, d->x[i], d->v[i]);
  }
  return 0;
}

static void header(jam_dat *d, const struct opts *o, const char *cmdline) {
  const jam_openrun_spec *s = &o->spec;
  static const char *const init[] = {"jam", "empty", "random"};
  jam_dat_provenance(d, PACKAGE_STRING, cmdline, o->seed);
  jam_dat_param(d, "length", "%d", s->L);
  jam_dat_param(d, "vmax", "%d", s->vmax);
  if (!o->variants) {
    jam_dat_param(d, "inject", "%s", jam_open_inject_name(s->inject));
    jam_dat_param(d, "forced", "%s", jam_open_forced_name(s->forced));
    jam_dat_param(d, "init", "%s", init[s->init]);
    jam_dat_param(d, "jam", "%d", s->jam);
    jam_dat_param(d, "density", "%g", s->density);
    jam_dat_param(d, "disturb", "%lld", (long long)s->disturb_at);
  }
  jam_dat_param(d, "steps", "%lld", (long long)s->steps);
  jam_dat_param(d, "measure_from", "%lld", (long long)s->measure_from);
  jam_dat_param(d, "point", "%d", s->point);
}

static void result_row(jam_dat *d, const jam_openrun_result *r) {
  jam_gridcli_num(d, r->exit_flow);
  jam_gridcli_num(d, r->point_flow);
  jam_gridcli_num(d, r->bulk_density);
  jam_gridcli_num(d, r->headway_mean);
  jam_dat_printf(d, " %d %d %d", r->headway_mode, r->headway_min, r->headway_max);
  jam_gridcli_num(d, r->wave_speed);
  jam_gridcli_num(d, r->gap_speed);
  jam_dat_printf(d, " %lld %lld %lld %lld\n", (long long)r->initial, (long long)r->entered,
                 (long long)r->exited, (long long)r->on_road);
}

#define RESULT_COLUMNS "exit_flow point_flow bulk_density headway_mean headway_mode headway_min " \
                       "headway_max wave_speed gap_speed initial entered exited on_road"

static int fail_write(const char *path, jam_dat *a, jam_dat *b) {
  jam_cli_error(CMD, "cannot write '%s': %s", path, strerror(errno));
  jam_dat_discard(a);
  jam_dat_discard(b);
  return JAM_EXIT_FAILURE;
}

/* The body of a table file: the measurements, or the headway distribution. */
static void result_table(jam_dat *t, const struct opts *o, const jam_openrun_result *r) {
  (void)o;
  jam_dat_columns(t, RESULT_COLUMNS);
  result_row(t, r);
}

static void headway_table(jam_dat *h, const struct opts *o, const jam_openrun_result *r) {
  jam_dat_printf(h, "# headway: cells from a car passing cell %d to the car ahead, over the "
                    "measured steps; %lld cars\n", o->spec.point, (long long)r->headways);
  jam_dat_columns(h, "headway count fraction");
  for (int32_t k = 0; k <= o->spec.L; k++)
    if (r->headway_counts[k])
      jam_dat_printf(h, "%d %lld %.6g\n", k, (long long)r->headway_counts[k],
                     (double)r->headway_counts[k] / (double)r->headways);
}

/* Write one table file (header, then body()); on failure say why and
   leave no file. Returns 0 or -1. */
static int write_table(const struct opts *o, const char *cmdline, const char *path,
                       void (*body)(jam_dat *, const struct opts *, const jam_openrun_result *),
                       const jam_openrun_result *r) {
  jam_dat *t;
  if (jam_dat_open(&t, path) != JAM_OK) {
    fail_write(path, NULL, NULL);
    return -1;
  }
  header(t, o, cmdline);
  body(t, o, r);
  if (jam_dat_close(t) != JAM_OK) {
    fail_write(path, NULL, NULL);
    return -1;
  }
  return 0;
}

static int run_single(const struct opts *o, const char *cmdline) {
  struct drawing d = {.out = stdout};
  jam_openrun_result r = {0}; /* before any goto out: out frees its histogram */
  jam_dat *text = NULL;
  d.line = malloc((size_t)o->spec.L + 1);
  d.x = malloc(((size_t)o->spec.L + 2) * sizeof *d.x);
  d.v = malloc(((size_t)o->spec.L + 2) * sizeof *d.v);
  int code = JAM_EXIT_FAILURE;
  if (!d.line || !d.x || !d.v) {
    jam_cli_error(CMD, "out of memory");
    goto out;
  }
  if (o->text && jam_dat_open(&text, o->text) != JAM_OK) {
    code = fail_write(o->text, NULL, NULL);
    goto out;
  }
  if (text)
    d.out = jam_dat_stream(text);
  if (o->dat && jam_dat_open(&d.dat, o->dat) != JAM_OK) {
    code = fail_write(o->dat, text, NULL);
    text = NULL;
    goto out;
  }
  fprintf(d.out, "# %s: inject=%s forced=%s L=%d vmax=%d\n", cmdline,
          jam_open_inject_name(o->spec.inject), jam_open_forced_name(o->spec.forced), o->spec.L,
          o->spec.vmax);
  if (d.dat) {
    header(d.dat, o, cmdline);
    jam_dat_printf(d.dat, "# t: step (1 = first); car: label from the left in that step; x: cell"
                          " at the start of step t; v: speed taken in step t\n");
    jam_dat_columns(d.dat, "t car x v");
  }
  jam_rng rng;
  jam_rng_init(&rng, o->seed, 0);
  int st = jam_openrun_run(&o->spec, &rng, draw, &d, o->headways != NULL, &r);
  if (st != JAM_OK) {
    jam_cli_error(CMD, "%s", jam_status_string(st));
    jam_dat_discard(d.dat);
    jam_dat_discard(text);
    goto out;
  }
  fprintf(d.out, "# exit flow %.6g, flow at cell %d %.6g, density in cells %d..%d %.6g, "
                 "headway at cell %d: mean %.6g, mode %d\n",
          r.exit_flow, o->spec.point, r.point_flow, o->spec.L / 4, 3 * o->spec.L / 4 - 1,
          r.bulk_density, o->spec.point, r.headway_mean, r.headway_mode);
  if (o->spec.disturb_at >= 0)
    fprintf(d.out, "# disturbance at step %lld: slow-down wave %.6g cells/step, gap %.6g "
                   "cells/step\n",
            (long long)o->spec.disturb_at, r.wave_speed, r.gap_speed);
  if (d.dat && jam_dat_close(d.dat) != JAM_OK) {
    d.dat = NULL;
    code = fail_write(o->dat, text, NULL);
    text = NULL;
    goto out;
  }
  d.dat = NULL;
  if (o->gnuplot) {
    char title[200];
    snprintf(title, sizeof title, "jamlab open: inject %s, forced %s, L = %d, vmax = %d",
             jam_open_inject_name(o->spec.inject), jam_open_forced_name(o->spec.forced),
             o->spec.L, o->spec.vmax);
    if (jam_gpscript_spacetime(o->gnuplot, o->dat, cmdline, o->spec.L, title) != JAM_OK) {
      code = fail_write(o->gnuplot, text, NULL);
      text = NULL;
      goto out;
    }
  }
  if ((o->output && write_table(o, cmdline, o->output, result_table, &r)) ||
      (o->headways && write_table(o, cmdline, o->headways, headway_table, &r))) {
    code = JAM_EXIT_FAILURE; /* write_table said why */
    goto out;
  }
  if (text && jam_dat_close(text) != JAM_OK) {
    text = NULL;
    code = fail_write(o->text, NULL, NULL);
    goto out;
  }
  text = NULL;
  code = JAM_EXIT_OK;
out:
  free(r.headway_counts);
  jam_dat_discard(text);
  free(d.line);
  free(d.x);
  free(d.v);
  if (!o->text && jam_cli_close_stdout(CMD))
    code = JAM_EXIT_FAILURE;
  return code;
}

/* --variants: the table of every rule pair (jam_openrun_variants_run). */
static int run_variants(const struct opts *o, const char *cmdline) {
  jam_openrun_variant rows[JAM_OPENRUN_NVARIANTS];
  jam_progress prog;
  jam_ensemble_progress show = jam_progress_start(&prog, CMD, "samples", 0);
  int st = jam_openrun_variants_run(&o->spec, o->seed, o->samples, o->threads,
                                    jam_cli_catch_stop(), show, &prog, rows);
  jam_progress_finish(&prog);
  if (st == JAM_ECANCELED)
    return jam_cli_stopped(CMD);
  if (st != JAM_OK) {
    jam_cli_error(CMD, "%s", jam_status_string(st));
    return JAM_EXIT_FAILURE;
  }
  jam_dat *d;
  st = o->output ? jam_dat_open(&d, o->output) : jam_dat_use_stream(&d, stdout);
  if (st != JAM_OK)
    return fail_write(o->output ? o->output : "standard output", NULL, NULL);
  header(d, o, cmdline);
  jam_dat_param(d, "samples", "%lld", (long long)o->samples);
  jam_dat_printf(d, "# every rule pair from random starts: each cell taken with a probability "
                    "drawn uniformly in 0.3..1, at rest; sample k of the table uses stream k\n");
  for (int k = 1; k < NINJECT; k++)
    jam_dat_printf(d, "# inject %d = %s\n", k, jam_open_inject_name((enum jam_open_inject)k));
  for (int k = 0; k < NFORCED; k++)
    jam_dat_printf(d, "# forced %d = %s\n", k, jam_open_forced_name((enum jam_open_forced)k));
  jam_dat_printf(d, "# critical = 1 when every sample has exit flow 5/6 and bulk density 1/6 "
                    "(to 1e-3), headway mode 6\n");
  jam_dat_columns(d, "inject forced samples exit_flow exit_flow_sd bulk_density bulk_density_sd "
                     "point_flow headway_mode critical");
  for (int p = 0; p < JAM_OPENRUN_NVARIANTS; p++) {
    const jam_openrun_variant *v = &rows[p];
    jam_dat_printf(d, "%d %d %lld", (int)v->inject, (int)v->forced, (long long)v->samples);
    jam_gridcli_num(d, jam_stats_moments_mean(&v->exit_flow));
    jam_gridcli_num(d, jam_stats_moments_sd(&v->exit_flow));
    jam_gridcli_num(d, jam_stats_moments_mean(&v->bulk_density));
    jam_gridcli_num(d, jam_stats_moments_sd(&v->bulk_density));
    jam_gridcli_num(d, jam_stats_moments_mean(&v->point_flow));
    jam_dat_printf(d, " %d %d\n", v->headway_mode, v->critical);
  }
  if (jam_dat_close(d) != JAM_OK)
    return fail_write(o->output ? o->output : "standard output", NULL, NULL);
  if (!o->output && jam_cli_close_stdout(CMD))
    return JAM_EXIT_FAILURE;
  return JAM_EXIT_OK;
}

static int run_any(const void *opts, const char *cmdline) {
  const struct opts *o = opts;
  return o->variants ? run_variants(o, cmdline) : run_single(o, cmdline);
}

static int exec_open(int argc, char **argv) {
  struct opts o;
  int code = parse(argc, argv, &o);
  return code >= 0 ? code : jam_cli_run(CMD, argc, argv, run_any, &o);
}

const struct jam_cmd jam_cmd_open = {
    "open", "open roads: jam outflow, injection, forced acceleration (Figs 7, 8, 9)", exec_open};
