/* jam_gridcli.c -- grid options, the ensemble run and output framing for the grid commands. */
/* SPDX-License-Identifier: MIT */
#define _POSIX_C_SOURCE 200809L
#include <config.h>

#include <errno.h>
#include <getopt.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "jam_cli.h"
#include "jam_ensemble.h"
#include "jam_gridcli.h"
#include "jam_progress.h"
#include "jam_status.h"

void jam_gridcli_usage(int default_samples) {
  printf(
      "  -u, --update=SCHEME    parallel (default), right or left (circular)\n"
      "      --vmax=K|inf       speed limit in cells/step (default inf)\n"
      "  -L, --length=LIST      ring sizes in cells, e.g. 100,200,400 or 100:400:100\n"
      "  -r, --density=LIST     densities R (N = round(R*L)), a list or a range a:b:step\n"
      "  -N, --cars=LIST        or car numbers, instead of --density\n"
      "  -n, --samples=S        random initial conditions per grid point (default %d)\n"
      "  -s, --seed=S           seed; sample i of point (L, N) draws from its own stream\n"
      "      --max-steps=T      step cap of each run (default 1000000); runs that do\n"
      "                         not settle are counted as censored\n"
      "      --init-speed=WHICH initial speeds in 0..L-1 ('ring', default) or 0..vmax\n"
      "  -j, --threads=N        threads (default: OMP_NUM_THREADS or all cores); the\n"
      "                         output does not depend on it\n"
      "  -o, --output=FILE      write the table to FILE (default: standard output)\n"
      "  -h, --help             show this help and exit\n"
      "  -V, --version          show the version and exit\n",
      default_samples);
}

int jam_gridcli_parse(const char *cmd, int argc, char **argv, struct jam_gridcli_opts *o,
                      const char *default_lengths, const char *default_densities,
                      int64_t default_samples, void (*cmd_usage)(void)) {
  enum { O_VMAX = 256, O_MAX, O_INIT };
  static const struct option longopts[] = {
      {"update", required_argument, NULL, 'u'},
      {"vmax", required_argument, NULL, O_VMAX},
      {"length", required_argument, NULL, 'L'},
      {"density", required_argument, NULL, 'r'},
      {"cars", required_argument, NULL, 'N'},
      {"samples", required_argument, NULL, 'n'},
      {"seed", required_argument, NULL, 's'},
      {"max-steps", required_argument, NULL, O_MAX},
      {"init-speed", required_argument, NULL, O_INIT},
      {"threads", required_argument, NULL, 'j'},
      {"output", required_argument, NULL, 'o'},
      {"help", no_argument, NULL, 'h'},
      {"version", no_argument, NULL, 'V'},
      {NULL, 0, NULL, 0}};
  *o = (struct jam_gridcli_opts){.samples = default_samples};
  o->base = (jam_measure_spec){.scheme = JAM_UPDATE_PARALLEL, .vmax = JAM_RING_VMAX_INF,
                               .vinit = JAM_RING_VINIT_RING, .max_steps = 1000000, .seed = 1};
  const char *lengths = default_lengths, *densities = default_densities, *cars = NULL;
  int64_t n;
  int c;
  jam_cli_getopt_reset();
  while ((c = getopt_long(argc, argv, ":u:L:r:N:n:s:j:o:hV", longopts, NULL)) != -1) {
    int bad = 0;
    switch (c) {
    case 'u': bad = jam_cli_scheme(cmd, "--update", optarg, &o->base.scheme); break;
    case O_VMAX: bad = jam_cli_vmax(cmd, "--vmax", optarg, &o->base.vmax); break;
    case 'L': lengths = optarg; break;
    case 'r': densities = optarg; break;
    case 'N': cars = optarg; break;
    case 'n': bad = jam_cli_int(cmd, "--samples", optarg, 1, 100000000, &o->samples); break;
    case 's': bad = jam_cli_u64(cmd, "--seed", optarg, &o->base.seed); break;
    case O_MAX:
      bad = jam_cli_int(cmd, "--max-steps", optarg, 1, INT64_C(1) << 40, &o->base.max_steps);
      break;
    case O_INIT: bad = jam_cli_vinit(cmd, "--init-speed", optarg, &o->base.vinit); break;
    case 'j':
      bad = jam_cli_int(cmd, "--threads", optarg, 1, 4096, &n);
      o->threads = (int)n;
      break;
    case 'o': o->output = optarg; break;
    case 'h':
      cmd_usage();
      jam_gridcli_usage((int)default_samples);
      return jam_cli_close_stdout(cmd) ? JAM_EXIT_FAILURE : JAM_EXIT_OK;
    default: return jam_cli_other_option(cmd, c, argv, NULL);
    }
    if (bad)
      return JAM_EXIT_USAGE;
  }
  if (jam_cli_no_operands(cmd, argc, argv))
    return JAM_EXIT_USAGE;
  if (cars && densities != default_densities) {
    jam_cli_error(cmd, "give --cars or --density, not both");
    return JAM_EXIT_USAGE;
  }
  if (jam_cli_list(cmd, "--length", lengths, 1, 0, 100000000, 1, &o->lengths, &o->nlengths))
    return JAM_EXIT_USAGE;
  if (cars ? jam_cli_list(cmd, "--cars", cars, 1, 0, 100000000, 1, &o->cars, &o->ncars)
           : jam_cli_list(cmd, "--density", densities, 0, 1, 1, 0, &o->densities,
                          &o->ndensities))
    return JAM_EXIT_USAGE;
  /* every grid point must hold between 1 and L cars */
  for (int a = 0; a < o->nlengths; a++)
    for (int b = 0; b < (cars ? o->ncars : o->ndensities); b++) {
      double L = o->lengths[a];
      double N = cars ? o->cars[b] : (double)llround(o->densities[b] * L);
      if (N < 1 || N > L) {
        jam_cli_error(cmd, "%s %g on --length %g gives %g cars (need 1..L)",
                      cars ? "--cars" : "--density", cars ? o->cars[b] : o->densities[b], L, N);
        return JAM_EXIT_USAGE;
      }
    }
  if ((double)o->samples * (o->nlengths * (double)(cars ? o->ncars : o->ndensities)) > 1e9) {
    jam_cli_error(cmd, "--samples: %lld samples on %d grid points is more than 10^9 runs",
                  (long long)o->samples, o->nlengths * (cars ? o->ncars : o->ndensities));
    return JAM_EXIT_USAGE;
  }
  return -1;
}

void jam_gridcli_free(struct jam_gridcli_opts *o) {
  free(o->lengths);
  free(o->densities);
  free(o->cars);
}

/* The ensemble: task k is sample k % samples of grid point k / samples. */
struct grid_ctx {
  const jam_measure_spec *specs;
  int64_t samples;
};

static int grid_task(void *ctx, int64_t k, void *result) {
  const struct grid_ctx *g = ctx;
  return jam_measure_sample(&g->specs[k / g->samples], k % g->samples, result);
}

int jam_gridcli_run(const char *cmd, const struct jam_gridcli_opts *o, int damage,
                    jam_measure_summary **out, int *n) {
  int np = o->nlengths * (o->cars ? o->ncars : o->ndensities);
  jam_measure_spec *specs = malloc((size_t)np * sizeof *specs);
  jam_measure_result *res = malloc((size_t)np * (size_t)o->samples * sizeof *res);
  jam_measure_summary *sum = malloc((size_t)np * sizeof *sum);
  if (!specs || !res || !sum) {
    free(specs);
    free(res);
    free(sum);
    jam_cli_error(cmd, "out of memory for %d x %lld samples", np, (long long)o->samples);
    return JAM_EXIT_FAILURE;
  }
  int k = 0;
  for (int a = 0; a < o->nlengths; a++)
    for (int b = 0; b < (o->cars ? o->ncars : o->ndensities); b++, k++) {
      specs[k] = o->base;
      specs[k].damage = damage;
      specs[k].L = (int32_t)o->lengths[a];
      specs[k].N = (int32_t)(o->cars ? o->cars[b] : llround(o->densities[b] * o->lengths[a]));
    }
  const volatile sig_atomic_t *stop = jam_cli_catch_stop();
  for (k = 0; k < np; k++)
    specs[k].stop = stop;
  struct grid_ctx ctx = {specs, o->samples};
  jam_progress prog;
  jam_ensemble_progress show = jam_progress_start(&prog, cmd, "samples", 0);
  int status = jam_ensemble_run_stoppable((int64_t)np * o->samples, o->threads, grid_task, &ctx,
                                          res, sizeof *res, show, &prog, stop);
  jam_progress_finish(&prog);
  if (status == JAM_OK)
    for (k = 0; k < np; k++)
      jam_measure_summarize(&specs[k], res + (size_t)k * (size_t)o->samples, o->samples, &sum[k]);
  free(specs);
  free(res);
  if (status == JAM_ECANCELED) {
    free(sum);
    return jam_cli_stopped(cmd);
  }
  if (status != JAM_OK) {
    free(sum);
    jam_cli_error(cmd, "%s", jam_status_string(status));
    return JAM_EXIT_FAILURE;
  }
  *out = sum;
  *n = np;
  return JAM_EXIT_OK;
}

int jam_gridcli_open(const char *cmd, const struct jam_gridcli_opts *o, const char *cmdline,
                     jam_dat **d) {
  int st = o->output ? jam_dat_open(d, o->output) : jam_dat_use_stream(d, stdout);
  if (st != JAM_OK) {
    jam_cli_error(cmd, "cannot write '%s': %s", o->output ? o->output : "standard output",
                  st == JAM_EIO ? strerror(errno) : jam_status_string(st));
    return JAM_EXIT_FAILURE;
  }
  const jam_measure_spec *b = &o->base;
  jam_dat_provenance(*d, PACKAGE_STRING, cmdline, b->seed);
  jam_dat_param(*d, "update", "%s", jam_update_name(b->scheme));
  if (b->vmax == JAM_RING_VMAX_INF)
    jam_dat_param(*d, "vmax", "inf");
  else
    jam_dat_param(*d, "vmax", "%d", b->vmax);
  jam_dat_param(*d, "init_speed", "%s", b->vinit == JAM_RING_VINIT_RING ? "ring" : "vmax");
  jam_dat_param(*d, "samples", "%lld", (long long)o->samples);
  jam_dat_param(*d, "max_steps", "%lld", (long long)b->max_steps);
  jam_dat_printf(*d, "# streams: sample i of grid point (L, N) draws from stream "
                     "mix(L << 32 | N) + i of the seed\n");
  return JAM_EXIT_OK;
}

int jam_gridcli_close(const char *cmd, const struct jam_gridcli_opts *o, jam_dat *d) {
  if (jam_dat_close(d) != JAM_OK) {
    jam_cli_error(cmd, "cannot write '%s': %s", o->output ? o->output : "standard output",
                  strerror(errno));
    return JAM_EXIT_FAILURE;
  }
  if (!o->output && jam_cli_close_stdout(cmd))
    return JAM_EXIT_FAILURE;
  return JAM_EXIT_OK;
}

int jam_gridcli_exec(const char *cmd, int argc, char **argv, const char *default_lengths,
                     const char *default_densities, int64_t default_samples,
                     void (*cmd_usage)(void), int damage, jam_gridcli_rows rows) {
  struct jam_gridcli_opts o;
  int code = jam_gridcli_parse(cmd, argc, argv, &o, default_lengths, default_densities,
                               default_samples, cmd_usage);
  if (code >= 0) {
    jam_gridcli_free(&o);
    return code;
  }
  char *cmdline = jam_cli_cmdline(argc, argv);
  jam_measure_summary *sum = NULL;
  int n = 0;
  jam_dat *d = NULL;
  code = cmdline ? jam_gridcli_run(cmd, &o, damage, &sum, &n) : JAM_EXIT_FAILURE;
  if (code == JAM_EXIT_OK)
    code = jam_gridcli_open(cmd, &o, cmdline, &d);
  if (code == JAM_EXIT_OK) {
    rows(d, &o, sum, n);
    code = jam_gridcli_close(cmd, &o, d);
  }
  free(sum);
  free(cmdline);
  jam_gridcli_free(&o);
  return code;
}

void jam_gridcli_num(jam_dat *d, double x) {
  if (isnan(x))
    jam_dat_printf(d, " nan");
  else
    jam_dat_printf(d, " %.10g", x);
}
