/* cmd_fit.c -- `jamlab fit`: power-law fits y = A x^b to the columns of a .dat file. */
/* SPDX-License-Identifier: MIT */
#include <config.h>

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "jam_cli.h"
#include "jam_cmd.h"
#include "jam_dat.h"
#include "jam_gridcli.h"
#include "jam_opt.h"
#include "jam_out.h"
#include "jam_stats.h"
#include "jam_status.h"
#include "jam_table.h"

#define CMD "fit"
#define MAX_WHERE 8

#define MAX_COLUMN_NAME 255

struct opts {
  const char *x, *y, *yerr, *group, *input, *output;
  char where_col[MAX_WHERE][MAX_COLUMN_NAME + 1];
  double where_val[MAX_WHERE];
  int nwhere;
  double xmin, xmax;
};

static void usage(void) {
  printf("Usage: jamlab fit --x COL --y COL [OPTION]... FILE\n"
         "Fit y = prefactor * x^exponent to two columns of a jamlab .dat table by\n"
         "least squares on log y against log x (weighted by the error column when\n"
         "given), one fit per value of the --group column. Writes a .dat with the\n"
         "columns: group n exponent exponent_err prefactor chi2_dof xmin xmax.\n"
         "FILE '-' is standard input.\n\n"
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

/* --where COL=VALUE, appended to opts' conditions (a JAM_OPT_CUSTOM
   callback); 0, or -1 after the message. */
static int parse_where(const char *cmd, const char *opt, const char *arg, void *opts) {
  struct opts *o = opts;
  const char *eq = strchr(arg, '=');
  if (!eq || eq == arg || o->nwhere == MAX_WHERE) {
    jam_cli_error(cmd, "%s: '%s' is not COL=VALUE (at most %d)", opt, arg, MAX_WHERE);
    return -1;
  }
  if (eq - arg > MAX_COLUMN_NAME) {
    jam_cli_error(cmd, "%s: a column name of more than %d characters", opt, MAX_COLUMN_NAME);
    return -1;
  }
  if (jam_cli_real(cmd, opt, eq + 1, -HUGE_VAL, 0, HUGE_VAL, &o->where_val[o->nwhere]))
    return -1;
  snprintf(o->where_col[o->nwhere], sizeof o->where_col[0], "%.*s", (int)(eq - arg), arg);
  o->nwhere++;
  return 0;
}

static const struct jam_opt options[] = {
    {.name = "x", .short_name = 'x', .type = JAM_OPT_STRING, .field = offsetof(struct opts, x)},
    {.name = "y", .short_name = 'y', .type = JAM_OPT_STRING, .field = offsetof(struct opts, y)},
    {.name = "yerr", .short_name = 'e', .type = JAM_OPT_STRING,
     .field = offsetof(struct opts, yerr)},
    {.name = "group", .short_name = 'g', .type = JAM_OPT_STRING,
     .field = offsetof(struct opts, group)},
    {.name = "where", .short_name = 'w', .type = JAM_OPT_CUSTOM, .parse = parse_where},
    {.name = "xmin", .type = JAM_OPT_REAL, .field = offsetof(struct opts, xmin), .lo = -HUGE_VAL,
     .hi = HUGE_VAL},
    {.name = "xmax", .type = JAM_OPT_REAL, .field = offsetof(struct opts, xmax), .lo = -HUGE_VAL,
     .hi = HUGE_VAL},
    JAM_OPT_OUTPUT(struct opts, output),
    JAM_OPT_END};

static int parse(int argc, char **argv, struct opts *o) {
  *o = (struct opts){.xmin = -HUGE_VAL, .xmax = HUGE_VAL};
  int first;
  int code = jam_opt_parse(CMD, argc, argv, options, o, usage, &first);
  if (code >= 0)
    return code;
  if (!o->x || !o->y) {
    jam_cli_error(CMD, "--x and --y are required");
    return JAM_EXIT_USAGE;
  }
  if (argc - first != 1) {
    jam_cli_error(CMD, "give exactly one input FILE (got %d)", argc - first);
    return JAM_EXIT_USAGE;
  }
  o->input = argv[first];
  return -1;
}

/* The input as messages name it: 'FILE', or standard input for "-";
   into buf of n bytes, which is returned. */
static const char *input_name(const struct opts *o, char *buf, size_t n) {
  snprintf(buf, n, strcmp(o->input, "-") == 0 ? "standard input" : "'%s'", o->input);
  return buf;
}

/* Column indices: x, y, yerr, group, then the where columns. */
static int resolve(const jam_table *t, const struct opts *o, const char *shown, int *col) {
  const char *names[4 + MAX_WHERE] = {o->x, o->y, o->yerr, o->group};
  for (int k = 0; k < o->nwhere; k++)
    names[4 + k] = o->where_col[k];
  for (int k = 0; k < 4 + o->nwhere; k++) {
    col[k] = names[k] ? jam_table_column(t, names[k]) : -1;
    if (names[k] && col[k] < 0) {
      jam_cli_error(CMD, "%s has no column '%s'", shown, names[k]);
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

/* The fits: the output (-o or standard output) is opened (jam_out) before
   the input is read, committed after the fits, or removed after a failure
   or a stop (a signal while reading a slow standard input). */
static int exec_fit(int argc, char **argv) {
  struct opts o;
  int code = parse(argc, argv, &o);
  if (code >= 0)
    return code;
  char shown[512];
  input_name(&o, shown, sizeof shown);
  char *cmdline = jam_cli_cmdline(argc, argv);
  jam_out *out = cmdline ? jam_out_new(CMD) : NULL;
  jam_dat *d = NULL;
  jam_table *t = NULL;
  double *x = NULL, *y = NULL, *e = NULL;
  char *done = NULL;
  if (!cmdline)
    jam_cli_error(CMD, "out of memory");
  code = out ? jam_out_open(out, o.output, &d) : JAM_EXIT_FAILURE;
  if (code >= 0)
    goto out;
  code = JAM_EXIT_FAILURE;
  const volatile sig_atomic_t *stop = jam_cli_catch_stop();
  int from_stdin = strcmp(o.input, "-") == 0;
  FILE *f = from_stdin ? stdin : fopen(o.input, "r");
  if (!f) {
    jam_cli_error(CMD, "cannot read %s: %s", shown, strerror(errno));
    goto out;
  }
  long line;
  int st = jam_table_read(f, &t, &line);
  if (!from_stdin)
    fclose(f);
  if (*stop) {
    code = jam_cli_stopped(CMD);
    goto out;
  }
  if (st != JAM_OK) {
    jam_cli_error(CMD, "%s line %ld: %s", shown, line,
                  st == JAM_EINVAL ? "not a jamlab table (a '# columns:' line, then rows)"
                                   : jam_status_string(st));
    goto out;
  }
  int col[4 + MAX_WHERE];
  x = malloc((size_t)(t->nrows + 1) * sizeof *x);
  y = malloc((size_t)(t->nrows + 1) * sizeof *y);
  e = malloc((size_t)(t->nrows + 1) * sizeof *e);
  done = calloc((size_t)t->nrows + 1, 1);
  if (!x || !y || !e || !done) {
    jam_cli_error(CMD, "out of memory");
    goto out;
  }
  if (resolve(t, &o, shown, col)) {
    code = JAM_EXIT_USAGE;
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
  for (long r0 = 0; r0 < t->nrows && !*stop; r0++) {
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
  if (*stop) {
    code = jam_cli_stopped(CMD);
    goto out;
  }
  code = jam_out_commit(out);
  out = NULL;
out:
  jam_out_abort(out);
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
