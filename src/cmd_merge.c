/* cmd_merge.c -- `jamlab merge`: the table of a sharded run from its part files, or their status. */
/* SPDX-License-Identifier: MIT */
#define _POSIX_C_SOURCE 200809L
#include <config.h>

#include <inttypes.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "jam_cli.h"
#include "jam_cmd.h"
#include "jam_opt.h"
#include "jam_part.h"
#include "jam_shard.h"

#define CMD "merge"

struct opts {
  const char *output;
  int status;
};

static void usage(void) {
  printf("Usage: jamlab merge [-o FILE] PART...\n"
         "       jamlab merge --status PART...\n"
         "The table of a run split into shards (COMMAND ... --shard I/N --part PART):\n"
         "checks that the parts come from one command, seed and version and hold every\n"
         "task exactly once, then reduces the tasks in order, so the table has the bytes\n"
         "of the unsharded run 'jamlab COMMAND ...' (without --shard, --part, --resume\n"
         "and --threads) written to standard output.\n\n"
         "  -o, --output=FILE      write the table to FILE (default: standard output)\n"
         "      --status           instead: which shards and tasks are there and which are\n"
         "                         missing (exit 0 when complete, 1 when not)\n"
         "  -h, --help             show this help and exit\n"
         "  -V, --version          show the version and exit\n");
}

/* The task numbers of missing tasks as ranges "a-b,c,...", at most `max` ranges. */
static void print_missing(const int32_t *owner, int64_t ntasks, int max) {
  int shown = 0;
  for (int64_t k = 0; k < ntasks && shown < max; k++) {
    if (owner[k])
      continue;
    int64_t e = k;
    while (e + 1 < ntasks && !owner[e + 1])
      e++;
    printf("%s%" PRId64, shown ? "," : " ", k);
    if (e > k)
      printf("-%" PRId64, e);
    shown++;
    k = e;
  }
  printf(shown == max ? ",...\n" : "\n");
}

static int status_report(jam_part *p, int np, char **paths, const int32_t *owner) {
  const struct jam_part_header *h = &p[0].h;
  int64_t missing = 0;
  for (int64_t k = 0; k < h->ntasks; k++)
    missing += !owner[k];
  printf("run: %s\n", h->cmdline);
  printf("version: %s; %" PRId64 " tasks; %d part(s)\n", h->version, h->ntasks, np);
  int same_n = 1;
  for (int i = 1; i < np; i++)
    same_n &= p[i].h.shard_count == h->shard_count;
  if (same_n) { /* every shard of N: there, partial or without a part */
    int64_t n = h->shard_count;
    char *resubmit = calloc((size_t)n, 1);
    if (!resubmit) {
      jam_cli_error(CMD, "out of memory");
      return JAM_EXIT_FAILURE;
    }
    for (int64_t s = 0; s < n; s++) {
      int64_t want = h->ntasks > s ? (h->ntasks - s + n - 1) / n : 0, have = 0;
      for (int64_t k = s; k < h->ntasks; k += n)
        have += owner[k] != 0;
      int part = -1;
      for (int i = 0; i < np && part < 0; i++)
        if (p[i].h.shard_index == s)
          part = i;
      if (part < 0)
        printf("shard %" PRId64 "/%" PRId64 ": no part (%" PRId64 " tasks)\n", s, n, want);
      else
        printf("shard %" PRId64 "/%" PRId64 ": %" PRId64 " of %" PRId64 " tasks%s in %s%s\n", s,
               n, have, want, have == want ? "" : ", incomplete,", paths[part],
               p[part].torn ? " (a torn last record: --resume redoes it)" : "");
      resubmit[s] = have < want;
    }
    if (missing) {
      printf("resubmit shards:");
      for (int64_t s = 0, first = 1; s < n; s++)
        if (resubmit[s]) {
          printf("%s%" PRId64, first ? " " : ",", s);
          first = 0;
        }
      printf(" (of %" PRId64 "; with --resume where a part exists)\n", n);
    }
    free(resubmit);
  }
  if (missing) {
    printf("missing: %" PRId64 " of %" PRId64 " tasks:", missing, h->ntasks);
    print_missing(owner, h->ntasks, 20);
  } else {
    printf("complete: every task once\n");
  }
  return missing ? JAM_EXIT_FAILURE : JAM_EXIT_OK;
}

static int merge_parts(const struct opts *o, int np, char **paths) {
  jam_part *p = calloc((size_t)np, sizeof *p);
  int32_t *owner = NULL;
  const unsigned char **rec = NULL;
  size_t *len = NULL;
  int code = p ? 0 : JAM_EXIT_FAILURE;
  if (!p)
    jam_cli_error(CMD, "out of memory");
  for (int i = 0; code == 0 && i < np; i++)
    code = jam_part_read(CMD, paths[i], &p[i]);
  for (int i = 1; code == 0 && i < np; i++) {
    const char *what;
    if (!jam_part_same_run(&p[0].h, &p[i].h, &what)) {
      jam_cli_error(CMD, "'%s' is a part of another run than '%s' (its %s differs)", paths[i],
                    paths[0], what);
      code = JAM_EXIT_USAGE;
    }
    for (int j = 0; code == 0 && j < i; j++)
      if (p[j].h.shard_count == p[i].h.shard_count && p[j].h.shard_index == p[i].h.shard_index) {
        jam_cli_error(CMD, "shard %" PRId64 "/%" PRId64 " twice: '%s' and '%s'",
                      p[i].h.shard_index, p[i].h.shard_count, paths[j], paths[i]);
        code = JAM_EXIT_USAGE;
      }
  }
  int64_t nt = code == 0 ? p[0].h.ntasks : 0;
  if (code == 0) {
    owner = calloc((size_t)nt + 1, sizeof *owner);
    rec = calloc((size_t)nt + 1, sizeof *rec);
    len = calloc((size_t)nt + 1, sizeof *len);
    if (!owner || !rec || !len) {
      jam_cli_error(CMD, "out of memory");
      code = JAM_EXIT_FAILURE;
    }
  }
  for (int i = 0; code == 0 && i < np; i++)
    for (int64_t j = 0; code == 0 && j < p[i].nrec; j++) {
      int64_t k = p[i].task[j];
      if (owner[k]) {
        jam_cli_error(CMD, "task %" PRId64 " is in both '%s' and '%s'", k, paths[owner[k] - 1],
                      paths[i]);
        code = JAM_EXIT_USAGE;
      }
      owner[k] = i + 1;
      rec[k] = p[i].rec[j];
      len[k] = p[i].len[j];
    }
  if (code == 0 && o->status) {
    code = status_report(p, np, paths, owner);
  } else if (code == 0) {
    int64_t missing = 0, first = -1;
    for (int64_t k = 0; k < nt; k++)
      if (!owner[k]) {
        missing++;
        if (first < 0)
          first = k;
      }
    const struct jam_cmd *c = jam_cmd_find(p[0].h.argv[0]);
    if (missing) {
      jam_cli_error(CMD, "%" PRId64 " of %" PRId64 " tasks are missing (the first: task %" PRId64
                         "); 'jamlab merge --status' lists them",
                    missing, nt, first);
      code = JAM_EXIT_USAGE;
    } else if (!c || !c->merge) {
      jam_cli_error(CMD, "'%s': the command '%s' has no shards", paths[0], p[0].h.argv[0]);
      code = JAM_EXIT_USAGE;
    } else {
      struct jam_merge m = {.ntasks = nt, .record_bytes = p[0].h.record_bytes, .rec = rec,
                            .len = len, .output = o->output};
      code = c->merge(p[0].h.argc, p[0].h.argv, &m);
    }
  }
  for (int i = 0; p && i < np; i++)
    jam_part_free(&p[i]);
  free(p);
  free(owner);
  free(rec);
  free(len);
  return code;
}

static int exec_merge(int argc, char **argv) {
  typedef struct opts O;
  static const struct jam_opt options[] = {
      JAM_OPT_OUTPUT(O, output),
      {.name = "status", .type = JAM_OPT_FLAG, .field = offsetof(O, status)},
      JAM_OPT_END};
  struct opts o = {0};
  int first = argc;
  int code = jam_opt_parse(CMD, argc, argv, options, &o, usage, &first);
  if (code >= 0)
    return code;
  if (first >= argc) {
    jam_cli_error(CMD, "no part file given (try 'jamlab merge --help')");
    return JAM_EXIT_USAGE;
  }
  if (o.status && o.output) {
    jam_cli_error(CMD, "--status prints a report, not a table: drop --output");
    return JAM_EXIT_USAGE;
  }
  struct stat out_st;
  if (o.output && strcmp(o.output, "-") != 0 && stat(o.output, &out_st) == 0)
    for (int i = first; i < argc; i++) {
      struct stat st;
      if (stat(argv[i], &st) == 0 && st.st_dev == out_st.st_dev && st.st_ino == out_st.st_ino) {
        jam_cli_error(CMD, "--output '%s' is the part '%s': it would be overwritten", o.output,
                      argv[i]);
        return JAM_EXIT_USAGE;
      }
    }
  return merge_parts(&o, argc - first, argv + first);
}

const struct jam_cmd jam_cmd_merge = {
    "merge", "the table of a sharded run from its part files (--shard, --part), or their status",
    exec_merge, NULL};
