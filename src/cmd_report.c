/* cmd_report.c -- `jamlab report`: the reproduction report (Markdown) from a directory of tables.
 */
/* SPDX-License-Identifier: MIT */
#define _POSIX_C_SOURCE 200809L
#include <config.h>

#include <errno.h>
#include <getopt.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "jam_cli.h"
#include "jam_cmd.h"
#include "jam_dat.h"
#include "jam_report.h"
#include "jam_status.h"

#define CMD "report"

struct opts {
  const char *output, *datadir;
};

static void usage(void) {
  printf("Usage: jamlab report [OPTION]... DATADIR\n"
         "Write the reproduction report (Markdown) from the tables that 'jamlab figure\n"
         "all' wrote into DATADIR: one row per claim of the paper with what jamlab\n"
         "measured and a verdict, the rule of every verdict and the columns it reads\n"
         "(always by name), the open-road variant table, the command behind each table\n"
         "and Fig. 1 as text. A missing table, column or parameter is an error (exit\n"
         "status 1, nothing written), never a verdict.\n\n"
         "  -o, --output=FILE      write the report to FILE (default: standard output)\n"
         "  -h, --help             show this help and exit\n"
         "  -V, --version          show the version and exit\n");
}

static int parse(int argc, char **argv, struct opts *o) {
  static const struct option longopts[] = {{"output", required_argument, NULL, 'o'},
                                           {"help", no_argument, NULL, 'h'},
                                           {"version", no_argument, NULL, 'V'},
                                           {NULL, 0, NULL, 0}};
  *o = (struct opts){0};
  int c;
  jam_cli_getopt_reset();
  while ((c = getopt_long(argc, argv, ":o:hV", longopts, NULL)) != -1) {
    switch (c) {
    case 'o':
      if (!*optarg) {
        jam_cli_error(CMD, "--output: empty file name");
        return JAM_EXIT_USAGE;
      }
      o->output = optarg;
      break;
    default: return jam_cli_other_option(CMD, c, argv, usage);
    }
  }
  if (argc - optind != 1) {
    jam_cli_error(CMD, "give exactly one data directory (got %d)", argc - optind);
    return JAM_EXIT_USAGE;
  }
  o->datadir = argv[optind];
  return -1;
}

/* Make the whole report in memory first, so that a failure writes nothing,
   not even to standard output; then write it in one go. */
static int exec_report(int argc, char **argv) {
  struct opts o;
  int code = parse(argc, argv, &o);
  if (code >= 0)
    return code;
  char *text = NULL, err[1024];
  size_t len = 0;
  FILE *m = open_memstream(&text, &len);
  if (!m) {
    jam_cli_error(CMD, "out of memory");
    return JAM_EXIT_FAILURE;
  }
  int st = jam_report_write(m, o.datadir, err, sizeof err);
  if (fclose(m) != 0 && st == JAM_OK) {
    st = JAM_ENOMEM;
    snprintf(err, sizeof err, "out of memory");
  }
  if (st != JAM_OK) {
    jam_cli_error(CMD, "%s", err);
    free(text);
    return JAM_EXIT_FAILURE;
  }
  jam_dat *d;
  st = o.output ? jam_dat_open(&d, o.output) : jam_dat_use_stream(&d, stdout);
  if (st != JAM_OK) {
    jam_cli_error(CMD, "cannot write '%s': %s", o.output ? o.output : "standard output",
                  st == JAM_ENOMEM ? "out of memory" : strerror(errno));
    free(text);
    return JAM_EXIT_FAILURE;
  }
  fwrite(text, 1, len, jam_dat_stream(d));
  free(text);
  if (jam_dat_close(d) != JAM_OK) {
    jam_cli_error(CMD, "cannot write '%s': %s", o.output ? o.output : "standard output",
                  strerror(errno));
    return JAM_EXIT_FAILURE;
  }
  if (!o.output && jam_cli_close_stdout(CMD))
    return JAM_EXIT_FAILURE;
  return JAM_EXIT_OK;
}

const struct jam_cmd jam_cmd_report = {
    "report", "the reproduction report (Markdown) from the tables of `jamlab figure all`",
    exec_report};
