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
  int threads; /* for a reduction that uses them (the platoon's fits); 0: the default */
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
         "                         missing, and the bad parts (exit 0 when complete, 1\n"
         "                         when not)\n"
         "  -j, --threads=N        threads of a reduction that uses them (the platoon's\n"
         "                         fits; the table does not depend on it)\n"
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

/* The shards s of n with flag[s] set, as Slurm's --array list "0-3,7,9-12"
   into f. */
static void print_ranges(FILE *f, const char *flag, int64_t n) {
  int first = 1;
  for (int64_t s = 0; s < n; s++) {
    if (!flag[s])
      continue;
    int64_t e = s;
    while (e + 1 < n && flag[e + 1])
      e++;
    fprintf(f, "%s%" PRId64, first ? "" : ",", s);
    if (e > s)
      fprintf(f, "-%" PRId64, e);
    first = 0;
    s = e;
  }
}

/* The parts read back, with what is wrong with each (NULL: good). */
struct parts {
  int n;
  char **path;
  jam_part *p;
  const char **bad;
  int ref; /* the first good part, -1: none */
  int32_t *owner;            /* owner[k]: 1 + the part holding task k, 0: none */
  const unsigned char **rec; /* its record */
  size_t *len;
};

/* Shard s of n: its tasks, those present, the part that has it (-1). */
static void shard_count(const struct parts *ps, int64_t s, int64_t n, int64_t *want,
                        int64_t *have, int *part) {
  int64_t nt = ps->p[ps->ref].h.ntasks;
  *want = nt > s ? (nt - s + n - 1) / n : 0;
  *have = 0;
  for (int64_t k = s; k < nt; k += n)
    *have += ps->owner[k] != 0;
  *part = -1;
  for (int i = 0; i < ps->n && *part < 0; i++)
    if (!ps->bad[i] && ps->p[i].h.shard_index == s && ps->p[i].h.shard_count == n)
      *part = i;
}

/* The shard count of every good part when they agree, else 0. */
static int64_t common_count(const struct parts *ps) {
  int64_t n = 0;
  for (int i = 0; i < ps->n; i++) {
    if (ps->bad[i])
      continue;
    if (n && ps->p[i].h.shard_count != n)
      return 0;
    n = ps->p[i].h.shard_count;
  }
  return n;
}

static int status_report(const struct parts *ps) {
  for (int i = 0; i < ps->n; i++)
    if (ps->bad[i])
      printf("bad part: %s: %s (delete it and run its shard again)\n", ps->path[i], ps->bad[i]);
  if (ps->ref < 0) {
    printf("no good part\n");
    return JAM_EXIT_FAILURE;
  }
  const struct jam_part_header *h = &ps->p[ps->ref].h;
  int64_t missing = 0;
  for (int64_t k = 0; k < h->ntasks; k++)
    missing += !ps->owner[k];
  int nbad = 0;
  for (int i = 0; i < ps->n; i++)
    nbad += ps->bad[i] != NULL;
  printf("run: %s\n", h->cmdline);
  printf("version: %s; %" PRId64 " tasks; %d part(s)\n", h->version, h->ntasks, ps->n - nbad);
  int64_t n = common_count(ps);
  if (n) { /* every shard of N: there, partial or without a part */
    char *resubmit = calloc((size_t)n, 1);
    if (!resubmit) {
      jam_cli_error(CMD, "out of memory");
      return JAM_EXIT_FAILURE;
    }
    for (int64_t s = 0; s < n; s++) {
      int64_t want, have;
      int part;
      shard_count(ps, s, n, &want, &have, &part);
      if (part < 0)
        printf("shard %" PRId64 "/%" PRId64 ": no part (%" PRId64 " tasks)\n", s, n, want);
      else
        printf("shard %" PRId64 "/%" PRId64 ": %" PRId64 " of %" PRId64 " tasks%s in %s%s%s\n", s,
               n, have, want, have == want ? "" : ", incomplete,", ps->path[part],
               ps->p[part].torn ? " (a torn last record: --resume redoes it)" : "",
               jam_part_busy(ps->path[part]) ? " (being written: the shard is still running)"
                                             : "");
      resubmit[s] = have < want;
    }
    if (missing) {
      printf("resubmit shards: ");
      print_ranges(stdout, resubmit, n);
      printf(" (of %" PRId64 "; with --resume where a part exists; not while they run)\n", n);
    }
    free(resubmit);
  } else {
    printf("the parts have different shard counts: no shard list\n");
  }
  if (missing) {
    printf("missing: %" PRId64 " of %" PRId64 " tasks:", missing, h->ntasks);
    print_missing(ps->owner, h->ntasks, 20);
  } else {
    printf("complete: every task once\n");
  }
  return missing || nbad ? JAM_EXIT_FAILURE : JAM_EXIT_OK;
}

/* Read and check every part. Without `status` the first problem is an
   error (its exit status returned, the message printed); with it every
   bad part is marked and the others go on. Returns 0 or an exit status. */
static int read_parts(struct parts *ps, int status) {
  static const char *const read_failed = "cannot be read, or not a good part (see above)";
  ps->ref = -1;
  for (int i = 0; i < ps->n; i++) {
    int code = jam_part_read(CMD, ps->path[i], &ps->p[i]);
    if (code && !status)
      return code;
    if (code) {
      ps->bad[i] = read_failed;
      continue;
    }
    const struct jam_part_header *h = &ps->p[i].h;
    if (strcmp(h->version, PACKAGE_STRING) != 0 || strcmp(h->abi, jam_part_abi()) != 0) {
      if (!status) {
        jam_cli_error(CMD, "'%s' was written by %s (%s), this is %s (%s): merge it with that "
                           "version",
                      ps->path[i], h->version, h->abi, PACKAGE_STRING, jam_part_abi());
        return JAM_EXIT_USAGE;
      }
      ps->bad[i] = "written by another version or ABI";
      continue;
    }
    if (ps->ref < 0) {
      ps->ref = i;
      continue;
    }
    const char *what;
    if (!jam_part_same_run(&ps->p[ps->ref].h, h, &what)) {
      if (!status) {
        if (strcmp(what, "command") == 0)
          jam_cli_error(CMD, "'%s' is a part of another run than '%s': its command '%s', "
                             "that one's '%s'",
                        ps->path[i], ps->path[ps->ref], h->cmdline, ps->p[ps->ref].h.cmdline);
        else
          jam_cli_error(CMD, "'%s' is a part of another run than '%s' (its %s differs)",
                        ps->path[i], ps->path[ps->ref], what);
        return JAM_EXIT_USAGE;
      }
      ps->bad[i] = "a part of another run (command or tasks differ)";
      continue;
    }
    for (int j = 0; j < i; j++)
      if (!ps->bad[j] && ps->p[j].h.shard_count == h->shard_count &&
          ps->p[j].h.shard_index == h->shard_index) {
        if (!status) {
          jam_cli_error(CMD, "shard %" PRId64 "/%" PRId64 " twice: '%s' and '%s'",
                        h->shard_index, h->shard_count, ps->path[j], ps->path[i]);
          return JAM_EXIT_USAGE;
        }
        ps->bad[i] = "the same shard as an earlier part";
        break;
      }
  }
  if (ps->ref < 0)
    return status ? 0 : JAM_EXIT_USAGE; /* (a message was printed) */
  int64_t nt = ps->p[ps->ref].h.ntasks;
  ps->owner = calloc((size_t)nt + 1, sizeof *ps->owner);
  ps->rec = calloc((size_t)nt + 1, sizeof *ps->rec);
  ps->len = calloc((size_t)nt + 1, sizeof *ps->len);
  if (!ps->owner || !ps->rec || !ps->len) {
    jam_cli_error(CMD, "out of memory");
    return JAM_EXIT_FAILURE;
  }
  for (int i = 0; i < ps->n; i++) {
    if (ps->bad[i])
      continue;
    for (int64_t j = 0; j < ps->p[i].nrec; j++)
      if (ps->owner[ps->p[i].task[j]]) { /* parts of different shard counts that overlap */
        int64_t k = ps->p[i].task[j];
        if (!status) {
          jam_cli_error(CMD, "task %" PRId64 " is in both '%s' and '%s'", k,
                        ps->path[ps->owner[k] - 1], ps->path[i]);
          return JAM_EXIT_USAGE;
        }
        ps->bad[i] = "overlaps an earlier part (a task in both)";
        for (int64_t q = 0; q < j; q++) /* take its tasks back */
          ps->owner[ps->p[i].task[q]] = 0;
        break;
      } else {
        ps->owner[ps->p[i].task[j]] = i + 1;
      }
    for (int64_t j = 0; !ps->bad[i] && j < ps->p[i].nrec; j++) {
      ps->rec[ps->p[i].task[j]] = ps->p[i].rec[j];
      ps->len[ps->p[i].task[j]] = ps->p[i].len[j];
    }
  }
  return 0;
}

static int merge_parts(const struct opts *o, int np, char **paths) {
  struct parts ps = {.n = np, .path = paths, .p = calloc((size_t)np, sizeof *ps.p),
                     .bad = calloc((size_t)np, sizeof *ps.bad)};
  int code = ps.p && ps.bad ? 0 : JAM_EXIT_FAILURE;
  if (code)
    jam_cli_error(CMD, "out of memory");
  if (code == 0)
    code = read_parts(&ps, o->status);
  if (code == 0 && o->status) {
    code = status_report(&ps);
  } else if (code == 0) {
    const jam_part *r = &ps.p[ps.ref];
    int64_t nt = r->h.ntasks, missing = 0;
    for (int64_t k = 0; k < nt; k++)
      missing += !ps.owner[k];
    const struct jam_cmd *c = jam_cmd_find(r->h.argv[0]);
    int64_t n = common_count(&ps);
    if (missing && n) { /* name the shards */
      char *incomplete = calloc((size_t)n, 1);
      for (int64_t s = 0; incomplete && s < n; s++) {
        int64_t want, have;
        int part;
        shard_count(&ps, s, n, &want, &have, &part);
        incomplete[s] = have < want;
      }
      char list[256] = "";
      FILE *f = incomplete ? fmemopen(list, sizeof list - 1, "w") : NULL;
      if (f) {
        setvbuf(f, NULL, _IONBF, 0);
        print_ranges(f, incomplete, n);
        fclose(f);
      }
      jam_cli_error(CMD, "%" PRId64 " of %" PRId64 " tasks are missing: shard(s) %s of %" PRId64
                         " incomplete or without a part ('jamlab merge --status' lists them)",
                    missing, nt, list, n);
      free(incomplete);
      code = JAM_EXIT_USAGE;
    } else if (missing) {
      jam_cli_error(CMD, "%" PRId64 " of %" PRId64 " tasks are missing ('jamlab merge --status' "
                         "lists them)",
                    missing, nt);
      code = JAM_EXIT_USAGE;
    } else if (!c || !c->merge) {
      jam_cli_error(CMD, "'%s': the command '%s' has no shards", paths[ps.ref], r->h.argv[0]);
      code = JAM_EXIT_USAGE;
    } else {
      struct jam_merge m = {.ntasks = nt, .record_bytes = r->h.record_bytes, .rec = ps.rec,
                            .len = ps.len, .output = o->output, .threads = o->threads};
      code = c->merge(r->h.argc, r->h.argv, &m);
    }
  }
  for (int i = 0; ps.p && i < np; i++)
    jam_part_free(&ps.p[i]);
  free(ps.p);
  free(ps.bad);
  free(ps.owner);
  free(ps.rec);
  free(ps.len);
  return code;
}

static int exec_merge(int argc, char **argv) {
  typedef struct opts O;
  static const struct jam_opt options[] = {
      JAM_OPT_OUTPUT(O, output),
      {.name = "status", .type = JAM_OPT_FLAG, .field = offsetof(O, status)},
      JAM_OPT_THREADS_OPT(O, threads),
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
