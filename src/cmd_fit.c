/* cmd_fit.c -- `jamlab fit`: power-law fits y = A x^b to the columns of a .dat file. */
/* SPDX-License-Identifier: MIT */
#include <config.h>

#include <errno.h>
#include <getopt.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "jam_cli.h"
#include "jam_cmd.h"
#include "jam_dat.h"
#include "jam_gridcli.h"
#include "jam_stats.h"
#include "jam_status.h"
#include "jam_table.h"

#define CMD "fit"
#define MAX_WHERE 8

struct opts {
  const char *x, *y, *yerr, *group, *input, *output;
  const char *where_col[MAX_WHERE];
  double where_val[MAX_WHERE];
  int nwhere;
  double xmin, xmax;
};

static void usage(void) {
  printf("Usage: jamlab fit --x COL --y COL [OPTION]... FILE\n"
         "Fit y = prefactor * x^exponent to two columns of a jamlab .dat table by\n"
         "least squares on log y against log x (weighted by the error column when\n"
         "given), one fit per value of the --group column. Writes a .dat with the\n"
         "columns: group n exponent exponent_err prefactor chi2_dof xmin xmax.\n\n"
         "  -x, --x=COL            the column of x\n"
         "  -y, --y=COL            the column of y\n"
         "  -e, --yerr=COL         the column of the error of y (weights 1/(yerr/y)^2)\n"
         "  -g, --group=COL        one fit per distinct value of COL\n"
         "  -w, --where=COL=VALUE  keep rows with COL equal to VALUE (to 1e-9); repeatable\n"
         "      --xmin=A           keep rows with x >= A\n"
         "      --xmax=B           keep rows with x <= B\n"
         "  -o, --output=FILE      write the fits to FILE (default: standard output)\n"
         "  -h, --help             show this help and exit\n"
         "  -V, --version          show the version and exit\n");
}

static int parse(int argc, char **argv, struct opts *o) {
  enum { O_XMIN = 256, O_XMAX };
  static const struct option longopts[] = {
      {"x", required_argument, NULL, 'x'},       {"y", required_argument, NULL, 'y'},
      {"yerr", required_argument, NULL, 'e'},    {"group", required_argument, NULL, 'g'},
      {"where", required_argument, NULL, 'w'},   {"xmin", required_argument, NULL, O_XMIN},
      {"xmax", required_argument, NULL, O_XMAX}, {"output", required_argument, NULL, 'o'},
      {"help", no_argument, NULL, 'h'},          {"version", no_argument, NULL, 'V'},
      {NULL, 0, NULL, 0}};
  *o = (struct opts){.xmin = -HUGE_VAL, .xmax = HUGE_VAL};
  int c;
  jam_cli_getopt_reset();
  while ((c = getopt_long(argc, argv, ":x:y:e:g:w:o:hV", longopts, NULL)) != -1) {
    int bad = 0;
    switch (c) {
    case 'x': o->x = optarg; break;
    case 'y': o->y = optarg; break;
    case 'e': o->yerr = optarg; break;
    case 'g': o->group = optarg; break;
    case 'w': {
      char *eq = strchr(optarg, '=');
      if (!eq || eq == optarg || o->nwhere == MAX_WHERE) {
        jam_cli_error(CMD, "--where: '%s' is not COL=VALUE (at most %d)", optarg, MAX_WHERE);
        return JAM_EXIT_USAGE;
      }
      *eq = '\0';
      o->where_col[o->nwhere] = optarg;
      bad = jam_cli_real(CMD, "--where", eq + 1, -HUGE_VAL, 0, HUGE_VAL, &o->where_val[o->nwhere]);
      o->nwhere++;
      break;
    }
    case O_XMIN: bad = jam_cli_real(CMD, "--xmin", optarg, -HUGE_VAL, 0, HUGE_VAL, &o->xmin); break;
    case O_XMAX: bad = jam_cli_real(CMD, "--xmax", optarg, -HUGE_VAL, 0, HUGE_VAL, &o->xmax); break;
    case 'o': o->output = optarg; break;
    default: return jam_cli_other_option(CMD, c, argv, usage);
    }
    if (bad)
      return JAM_EXIT_USAGE;
  }
  if (!o->x || !o->y) {
    jam_cli_error(CMD, "--x and --y are required");
    return JAM_EXIT_USAGE;
  }
  if (argc - optind != 1) {
    jam_cli_error(CMD, "give exactly one input FILE (got %d)", argc - optind);
    return JAM_EXIT_USAGE;
  }
  o->input = argv[optind];
  return -1;
}

/* Column indices: x, y, yerr, group, then the where columns. */
static int resolve(const jam_table *t, const struct opts *o, int *col) {
  const char *names[4 + MAX_WHERE] = {o->x, o->y, o->yerr, o->group};
  for (int k = 0; k < o->nwhere; k++)
    names[4 + k] = o->where_col[k];
  for (int k = 0; k < 4 + o->nwhere; k++) {
    col[k] = names[k] ? jam_table_column(t, names[k]) : -1;
    if (names[k] && col[k] < 0) {
      jam_cli_error(CMD, "'%s' has no column '%s'", o->input, names[k]);
      return -1;
    }
  }
  return 0;
}

static int keep(const jam_table *t, const struct opts *o, const int *col, long r) {
  double x = jam_table_get(t, r, col[0]);
  if (!(x >= o->xmin && x <= o->xmax))
    return 0;
  for (int k = 0; k < o->nwhere; k++) {
    double v = jam_table_get(t, r, col[4 + k]), w = o->where_val[k];
    if (!(fabs(v - w) <= 1e-9 * fmax(1, fabs(w))))
      return 0;
  }
  return 1;
}

static int exec_fit(int argc, char **argv) {
  struct opts o;
  int code = parse(argc, argv, &o);
  if (code >= 0)
    return code;
  FILE *f = fopen(o.input, "r");
  if (!f) {
    jam_cli_error(CMD, "cannot read '%s': %s", o.input, strerror(errno));
    return JAM_EXIT_FAILURE;
  }
  jam_table *t = NULL;
  long line;
  int st = jam_table_read(f, &t, &line);
  fclose(f);
  if (st != JAM_OK) {
    jam_cli_error(CMD, "'%s' line %ld: %s", o.input, line,
                  st == JAM_EINVAL ? "not a jamlab table (a '# columns:' line, then rows)"
                                   : jam_status_string(st));
    return JAM_EXIT_FAILURE;
  }
  int col[4 + MAX_WHERE];
  double *x = malloc((size_t)(t->nrows + 1) * sizeof *x);
  double *y = malloc((size_t)(t->nrows + 1) * sizeof *y);
  double *e = malloc((size_t)(t->nrows + 1) * sizeof *e);
  char *done = calloc((size_t)t->nrows + 1, 1), *cmdline = jam_cli_cmdline(argc, argv);
  jam_dat *d = NULL;
  code = JAM_EXIT_FAILURE;
  if (!x || !y || !e || !done || !cmdline) {
    jam_cli_error(CMD, "out of memory");
    goto out;
  }
  if (resolve(t, &o, col)) {
    code = JAM_EXIT_USAGE;
    goto out;
  }
  st = o.output ? jam_dat_open(&d, o.output) : jam_dat_use_stream(&d, stdout);
  if (st != JAM_OK) {
    jam_cli_error(CMD, "cannot write '%s': %s", o.output, strerror(errno));
    goto out;
  }
  jam_dat_provenance(d, PACKAGE_STRING, cmdline, 0);
  jam_dat_param(d, "input", "%s", o.input);
  jam_dat_param(d, "x", "%s", o.x);
  jam_dat_param(d, "y", "%s", o.y);
  jam_dat_param(d, "yerr", "%s", o.yerr ? o.yerr : "none");
  jam_dat_printf(d, "# fit: least squares of ln y on ln x%s; exponent_err: its standard error\n",
                 o.yerr ? ", weights (y/yerr)^2" : ", unweighted (error from the scatter)");
  jam_dat_columns(d, "group n exponent exponent_err prefactor chi2_dof xmin xmax");
  /* one fit per group value, in the order the groups first appear */
  for (long r0 = 0; r0 < t->nrows; r0++) {
    if (done[r0] || !keep(t, &o, col, r0))
      continue;
    double g = col[3] >= 0 ? jam_table_get(t, r0, col[3]) : NAN;
    int n = 0;
    double lo = HUGE_VAL, hi = -HUGE_VAL;
    for (long r = r0; r < t->nrows; r++) {
      if (done[r] || !keep(t, &o, col, r))
        continue;
      if (col[3] >= 0 && jam_table_get(t, r, col[3]) != g)
        continue;
      done[r] = 1;
      x[n] = jam_table_get(t, r, col[0]);
      y[n] = jam_table_get(t, r, col[1]);
      e[n] = col[2] >= 0 ? jam_table_get(t, r, col[2]) : 1;
      lo = fmin(lo, x[n]);
      hi = fmax(hi, x[n]);
      n++;
    }
    jam_stats_powerfit_result fit;
    jam_stats_powerfit(x, y, col[2] >= 0 ? e : NULL, n, &fit);
    jam_gridcli_num(d, g);
    jam_dat_printf(d, " %d", fit.n);
    jam_gridcli_num(d, fit.exponent);
    jam_gridcli_num(d, fit.exponent_err);
    jam_gridcli_num(d, fit.prefactor);
    jam_gridcli_num(d, fit.chi2_dof);
    jam_gridcli_num(d, lo);
    jam_gridcli_num(d, hi);
    jam_dat_printf(d, "\n");
  }
  if (jam_dat_close(d) != JAM_OK) {
    d = NULL;
    jam_cli_error(CMD, "cannot write '%s': %s", o.output ? o.output : "standard output",
                  strerror(errno));
    goto out;
  }
  d = NULL;
  code = JAM_EXIT_OK;
  if (!o.output && jam_cli_close_stdout(CMD))
    code = JAM_EXIT_FAILURE;
out:
  jam_dat_discard(d);
  jam_table_free(t);
  free(x);
  free(y);
  free(e);
  free(done);
  free(cmdline);
  return code;
}

const struct jam_cmd jam_cmd_fit = {"fit", "power-law fits to the columns of a .dat file",
                                    exec_fit};
