/* jam_out.c -- the outputs of a command as one transaction (temporary files, then all renamed or
 * none). */
/* SPDX-License-Identifier: MIT */
#define _XOPEN_SOURCE 700
#include <config.h>

#include <errno.h>
#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "jam_cli.h"
#include "jam_mpi.h"
#include "jam_out.h"
#include "jam_status.h"

#define MAX_OUTPUTS 16

struct jam_out {
  const char *cmd;
  int n;
  struct {
    const char *path; /* NULL: standard output */
    char *key;        /* the canonical directory and name, for the same-file check */
    dev_t dev;        /* and the file's identity when it exists */
    ino_t ino;
    int exists;
    jam_dat *d;
    /* under several MPI ranks: written to memory, the file made at commit
       (a rank killed by the launcher leaves no temporary file) */
    FILE *mem;
    char *buf;
    size_t len;
  } out[MAX_OUTPUTS];
};

jam_out *jam_out_new(const char *cmd) {
  jam_out *o = calloc(1, sizeof *o);
  if (!o)
    jam_cli_error(cmd, "out of memory");
  else
    o->cmd = cmd;
  return o;
}

/* "realpath(dirname)/basename" of path, malloc'ed; NULL if the directory
   cannot be resolved (the open then fails with the real reason). */
static char *canonical(const char *path) {
  const char *slash = strrchr(path, '/');
  char dir[PATH_MAX], *res;
  const char *base = slash ? slash + 1 : path;
  if (!slash)
    strcpy(dir, ".");
  else if (slash == path)
    strcpy(dir, "/");
  else {
    size_t n = (size_t)(slash - path);
    if (n >= sizeof dir)
      return NULL;
    memcpy(dir, path, n);
    dir[n] = '\0';
  }
  char *real = realpath(dir, NULL);
  if (!real)
    return NULL;
  res = malloc(strlen(real) + strlen(base) + 2);
  if (res)
    sprintf(res, "%s/%s", real, base);
  free(real);
  return res;
}

int jam_out_open(jam_out *o, const char *path, jam_dat **d) {
  if (path && strcmp(path, "-") == 0)
    path = NULL;
  if (path && !*path) {
    jam_cli_error(o->cmd, "an empty file name (use '-' for standard output)");
    return JAM_EXIT_USAGE;
  }
  if (path && jam_mpi_rank() != 0)
    path = NULL; /* rank 0 alone writes files; the others' standard output is silenced */
  if (o->n == MAX_OUTPUTS) {
    jam_cli_error(o->cmd, "too many outputs");
    return JAM_EXIT_USAGE;
  }
  int k = o->n;
  struct stat st;
  o->out[k].path = path;
  /* the identity of an existing regular file (standard output's too, when
     it is redirected to one): two outputs writing one file lose one */
  o->out[k].exists = (path ? stat(path, &st) : fstat(STDOUT_FILENO, &st)) == 0 && S_ISREG(st.st_mode);
  if (o->out[k].exists) {
    o->out[k].dev = st.st_dev;
    o->out[k].ino = st.st_ino;
  }
  if (path)
    o->out[k].key = canonical(path);
  for (int j = 0; j < k; j++) {
    int same = (!path && !o->out[j].path) ||
               (o->out[k].exists && o->out[j].exists && o->out[j].dev == o->out[k].dev &&
                o->out[j].ino == o->out[k].ino) ||
               (o->out[k].key && o->out[j].key && strcmp(o->out[k].key, o->out[j].key) == 0);
    if (same) {
      jam_cli_error(o->cmd, "'%s' and '%s' are the same file: give each output its own",
                    o->out[j].path ? o->out[j].path : "-", path ? path : "-");
      free(o->out[k].key);
      return JAM_EXIT_USAGE;
    }
  }
  int s = path ? jam_dat_open(&o->out[k].d, path) : jam_dat_use_stream(&o->out[k].d, stdout);
  if (s == JAM_OK && path && jam_mpi_size() > 1) {
    /* the file could be made (checked before the work); the table waits
       in memory until the commit */
    jam_dat_discard(o->out[k].d);
    o->out[k].d = NULL;
    o->out[k].mem = open_memstream(&o->out[k].buf, &o->out[k].len);
    s = o->out[k].mem ? jam_dat_use_stream(&o->out[k].d, o->out[k].mem) : JAM_EIO;
    if (s != JAM_OK && o->out[k].mem) {
      fclose(o->out[k].mem);
      free(o->out[k].buf);
      o->out[k].mem = NULL;
    }
  }
  if (s != JAM_OK) {
    jam_cli_error(o->cmd, "cannot write '%s': %s", path ? path : "standard output",
                  s == JAM_ENOMEM ? "out of memory" : strerror(errno));
    free(o->out[k].key);
    return JAM_EXIT_FAILURE;
  }
  o->n++;
  *d = o->out[k].d;
  return -1;
}

static void release(jam_out *o) {
  for (int k = 0; k < o->n; k++) {
    if (o->out[k].mem)
      fclose(o->out[k].mem);
    free(o->out[k].buf);
    free(o->out[k].key);
  }
  free(o);
}

/* A table kept in memory (several MPI ranks) into its file, finished but
   not yet renamed: the writer in o->out[k].d is replaced by the file's.
   JAM_OK, or JAM_EIO with errno set. */
static jam_status materialize(jam_out *o, int k) {
  int s = jam_dat_close(o->out[k].d); /* flushes the memory stream */
  o->out[k].d = NULL;
  int e = errno;
  if (fclose(o->out[k].mem) != 0 && s == JAM_OK) {
    s = JAM_EIO;
    e = errno;
  }
  o->out[k].mem = NULL;
  if (s == JAM_OK && (s = jam_dat_open(&o->out[k].d, o->out[k].path)) == JAM_OK) {
    FILE *f = jam_dat_stream(o->out[k].d);
    if (o->out[k].len && fwrite(o->out[k].buf, 1, o->out[k].len, f) != o->out[k].len)
      s = JAM_EIO;
    if (s == JAM_OK)
      s = jam_dat_finish(o->out[k].d);
    e = errno;
  }
  errno = e;
  return s == JAM_OK ? JAM_OK : JAM_EIO;
}

int jam_out_commit(jam_out *o) {
  int failed = -1, e = 0, to_stdout = 0;
  for (int k = 0; k < o->n; k++) {
    to_stdout |= !o->out[k].path;
    if ((o->out[k].mem ? materialize(o, k) : jam_dat_finish(o->out[k].d)) != JAM_OK &&
        failed < 0) {
      failed = k;
      e = errno;
    }
  }
  for (int k = 0; k < o->n; k++) {
    if (failed >= 0) {
      jam_dat_discard(o->out[k].d);
    } else if (jam_dat_close(o->out[k].d) != JAM_OK) {
      failed = k;
      e = errno;
    }
  }
  int code = JAM_EXIT_OK;
  if (failed >= 0) {
    jam_cli_error(o->cmd, "cannot write '%s': %s",
                  o->out[failed].path ? o->out[failed].path : "standard output", strerror(e));
    code = JAM_EXIT_FAILURE;
  }
  if (to_stdout && code == JAM_EXIT_OK && jam_cli_close_stdout(o->cmd))
    code = JAM_EXIT_FAILURE; /* (after a failure: one message is enough) */
  release(o);
  return code;
}

void jam_out_abort(jam_out *o) {
  if (!o)
    return;
  for (int k = 0; k < o->n; k++)
    jam_dat_discard(o->out[k].d);
  release(o);
}
