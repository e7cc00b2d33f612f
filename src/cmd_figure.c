/* cmd_figure.c -- `jamlab figure`: a figure's .dat files and its standalone gnuplot script. */
/* SPDX-License-Identifier: MIT */
#define _POSIX_C_SOURCE 200809L
#include <config.h>

#include <errno.h>
#include <getopt.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "jam_cli.h"
#include "jam_cmd.h"
#include "jam_figure.h"
#include "jam_gpscript.h"
#include "jam_status.h"

#define CMD "figure"

struct opts {
  enum jam_scale scale;
  const char *outdir, *scripts;
  int list, print, no_script, script_only;
  const struct jam_figure *figs[64]; /* distinct table entries: more than the table has */
  int nfigs;
};

static void usage(void) {
  printf("Usage: jamlab figure [OPTION]... NAME...\n"
         "Make the figures NAME (fig01..fig12 or 1..12 for the paper's, fss, left5, flow,\n"
         "chaos, robust; 'all' for every one): run the jamlab commands behind each, writing\n"
         "its .dat files into the output directory, then write NAME.gp there, a standalone\n"
         "gnuplot script: 'cd DIR && gnuplot NAME.gp' draws NAME.png and NAME.pdf. The\n"
         "scripts are built into the program, so an installed copy needs nothing else.\n\n"
         "      --scale=S          smoke (seconds), default, or paper (the paper's\n"
         "                         statistics where it states them: Fig. 12)\n"
         "  -d, --outdir=DIR       where the files go (default: the current directory;\n"
         "                         created if missing)\n"
         "      --no-script        the .dat files only\n"
         "      --script-only      the script only (for data made before, with the same\n"
         "                         scale and directory)\n"
         "      --scripts=DIR      take the gnuplot scripts from DIR (e.g. edited copies\n"
         "                         of the installed ones, in " PKGDATADIR ")\n"
         "                         instead of the program's own\n"
         "      --print            print the commands instead of running them\n"
         "      --list             list the figures (name, paper figure, caption; tab-\n"
         "                         separated) and exit\n"
         "  -h, --help             show this help and exit\n"
         "  -V, --version          show the version and exit\n"
         "Each .dat records the command that made it; a failed or stopped run removes\n"
         "the figure's files.\n");
}

/* Add f to the figures to make, once, in the order asked (so nfigs never
   exceeds the table's size). */
static void add_figure(struct opts *o, const struct jam_figure *f) {
  for (int i = 0; i < o->nfigs; i++)
    if (o->figs[i] == f)
      return;
  if (o->nfigs < (int)(sizeof o->figs / sizeof o->figs[0]))
    o->figs[o->nfigs++] = f;
}

static int parse(int argc, char **argv, struct opts *o) {
  enum { O_SCALE = 256, O_NOSCRIPT, O_PRINT, O_LIST, O_SCRIPTS, O_SCRIPTONLY };
  static const struct option longopts[] = {
      {"scale", required_argument, NULL, O_SCALE}, {"outdir", required_argument, NULL, 'd'},
      {"no-script", no_argument, NULL, O_NOSCRIPT}, {"print", no_argument, NULL, O_PRINT},
      {"list", no_argument, NULL, O_LIST},          {"help", no_argument, NULL, 'h'},
      {"scripts", required_argument, NULL, O_SCRIPTS},
      {"script-only", no_argument, NULL, O_SCRIPTONLY},
      {"version", no_argument, NULL, 'V'},          {NULL, 0, NULL, 0}};
  *o = (struct opts){.scale = JAM_SCALE_DEFAULT, .outdir = "."};
  int c;
  jam_cli_getopt_reset();
  while ((c = getopt_long(argc, argv, ":d:hV", longopts, NULL)) != -1) {
    switch (c) {
    case O_SCALE:
      if (jam_figure_scale_parse(optarg, &o->scale)) {
        jam_cli_error(CMD, "--scale: '%s' is not smoke, default or paper", optarg);
        return JAM_EXIT_USAGE;
      }
      break;
    case 'd':
      if (!*optarg) {
        jam_cli_error(CMD, "--outdir: empty directory name");
        return JAM_EXIT_USAGE;
      }
      o->outdir = optarg;
      break;
    case O_NOSCRIPT: o->no_script = 1; break;
    case O_SCRIPTONLY: o->script_only = 1; break;
    case O_SCRIPTS:
      if (!*optarg) {
        jam_cli_error(CMD, "--scripts: empty directory name");
        return JAM_EXIT_USAGE;
      }
      o->scripts = optarg;
      break;
    case O_PRINT: o->print = 1; break;
    case O_LIST: o->list = 1; break;
    default: return jam_cli_other_option(CMD, c, argv, usage);
    }
  }
  if (o->print + o->no_script + o->script_only > 1) {
    jam_cli_error(CMD, "give at most one of --print, --no-script and --script-only");
    return JAM_EXIT_USAGE;
  }
  if (o->list)
    return jam_cli_no_operands(CMD, argc, argv) ? JAM_EXIT_USAGE : -1;
  if (optind == argc) {
    jam_cli_error(CMD, "name a figure (try 'jamlab figure --list')");
    return JAM_EXIT_USAGE;
  }
  for (int i = optind; i < argc; i++) {
    if (strcmp(argv[i], "all") == 0) {
      for (size_t k = 0; k < jam_figure_count(); k++)
        add_figure(o, jam_figure_at(k));
      continue;
    }
    const struct jam_figure *f = jam_figure_find(argv[i]);
    if (!f) {
      jam_cli_error(CMD, "no figure '%s' (try 'jamlab figure --list')", argv[i]);
      return JAM_EXIT_USAGE;
    }
    add_figure(o, f);
  }
  return -1;
}

/* Remove the files figure f writes into dir (after a failed run). */
static void remove_outputs(const struct jam_figure *f, const struct opts *o) {
  for (int k = 0; jam_figure_run(f, k, o->scale); k++) {
    char **v;
    int n;
    if (jam_figure_argv(jam_figure_run(f, k, o->scale), o->outdir, &v, &n) != JAM_OK)
      continue;
    const char *run = jam_figure_run(f, k, o->scale);
    int w = 0;
    for (const char *p = run; *p; p++) { /* the words of run that are outputs */
      if ((p == run || p[-1] == ' ') && *p == '@' && w < n)
        unlink(v[w]);
      w += *p == ' ';
    }
    jam_figure_argv_free(v);
  }
}

/* Run every command of figure f, then write its script; an exit status. */
static int make_figure(const struct jam_figure *f, const struct opts *o,
                       const volatile sig_atomic_t *stop) {
  char *header = NULL;
  size_t hsize = 0;
  FILE *h = open_memstream(&header, &hsize);
  if (!h) {
    jam_cli_error(CMD, "out of memory");
    return JAM_EXIT_FAILURE;
  }
  fprintf(h, "%s: %s\nremake: jamlab figure %s --scale %s\nscale: %s\n"
             "the runs that wrote its data:\n",
          f->paper, f->caption, f->name, jam_figure_scale_name(o->scale),
          jam_figure_scale_name(o->scale));
  int code = JAM_EXIT_OK;
  for (int k = 0; code == JAM_EXIT_OK && jam_figure_run(f, k, o->scale); k++) {
    char **v;
    int n;
    if (jam_figure_argv(jam_figure_run(f, k, o->scale), o->outdir, &v, &n) != JAM_OK) {
      jam_cli_error(CMD, "out of memory");
      code = JAM_EXIT_FAILURE;
      break;
    }
    char *line = jam_cli_cmdline(n, v);
    if (!line) {
      jam_cli_error(CMD, "out of memory");
      code = JAM_EXIT_FAILURE;
    } else if (o->print) {
      printf("%s\n", line);
    } else {
      fprintf(h, "  %s\n", line);
      if (!o->script_only) {
        const struct jam_cmd *c = jam_cmd_find(v[0]);
        code = c ? c->exec(n, v) : JAM_EXIT_FAILURE;
        if (code == JAM_EXIT_OK && *stop)
          code = jam_cli_stopped(CMD);
      }
    }
    free(line);
    jam_figure_argv_free(v);
  }
  if (fclose(h) != 0 && code == JAM_EXIT_OK) {
    jam_cli_error(CMD, "out of memory");
    code = JAM_EXIT_FAILURE;
  }
  if (code == JAM_EXIT_OK && !o->print && !o->no_script) {
    size_t plen = strlen(o->outdir) + strlen(f->name) + 8;
    char *path = malloc(plen);
    if (!path) {
      jam_cli_error(CMD, "out of memory");
      code = JAM_EXIT_FAILURE;
    } else {
      snprintf(path, plen, "%s/%s.gp", o->outdir, f->name);
      if (jam_gpscript_figure(path, f->name, jam_figure_scale_name(o->scale), header,
                              o->scripts) != JAM_OK) {
        jam_cli_error(CMD, "cannot write '%s': %s", path, strerror(errno));
        code = JAM_EXIT_FAILURE;
      }
      free(path);
    }
  }
  if (code != JAM_EXIT_OK && !o->print && !o->script_only) {
    remove_outputs(f, o);
    jam_cli_error(CMD, "%s not made", f->name);
  }
  free(header);
  return code;
}

/* Every figure asked for, in order (each run records its own command line,
   and each script how to remake its figure); an exit status. */
static int run_figures(const struct opts *o) {
  for (int i = 0; i < o->nfigs && !o->print && !o->no_script; i++) /* before any run */
    if (jam_gpscript_readable(o->scripts, o->figs[i]->name) != JAM_OK) {
      if (o->scripts)
        jam_cli_error(CMD, "cannot read the script '%s/%s.gp': %s", o->scripts, o->figs[i]->name,
                      strerror(errno));
      else
        jam_cli_error(CMD, "no script for %s is built in", o->figs[i]->name);
      return JAM_EXIT_FAILURE;
    }
  if (!o->print && mkdir(o->outdir, 0777) != 0 && errno != EEXIST) {
    jam_cli_error(CMD, "cannot create directory '%s': %s", o->outdir, strerror(errno));
    return JAM_EXIT_FAILURE;
  }
  const volatile sig_atomic_t *stop = jam_cli_catch_stop();
  for (int i = 0; i < o->nfigs; i++) {
    int code = make_figure(o->figs[i], o, stop);
    if (code != JAM_EXIT_OK)
      return code;
  }
  return o->print && jam_cli_close_stdout(CMD) ? JAM_EXIT_FAILURE : JAM_EXIT_OK;
}

static int list_figures(void) {
  for (size_t i = 0; i < jam_figure_count(); i++) {
    const struct jam_figure *f = jam_figure_at(i);
    printf("%s\t%s\t%s\n", f->name, f->paper, f->caption);
  }
  return jam_cli_close_stdout(CMD) ? JAM_EXIT_FAILURE : JAM_EXIT_OK;
}

static int exec_figure(int argc, char **argv) {
  struct opts o;
  int code = parse(argc, argv, &o);
  if (code >= 0)
    return code;
  return o.list ? list_figures() : run_figures(&o);
}

const struct jam_cmd jam_cmd_figure = {
    "figure", "a figure's .dat files and a standalone gnuplot script (every figure)",
    exec_figure};
