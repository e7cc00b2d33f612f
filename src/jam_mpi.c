/* jam_mpi.c -- the MPI engine: ranks and the gather to rank 0 (one process without --with-mpi). */
/* SPDX-License-Identifier: MIT */
#include <config.h>

#include <stdlib.h>
#include <string.h>

#include "jam_cli.h"
#include "jam_mpi.h"

int jam_mpi_start(int *argc, char ***argv) {
  (void)argc;
  (void)argv;
  return 0;
}

int jam_mpi_rank(void) { return 0; }

int jam_mpi_size(void) { return 1; }

int jam_mpi_gather(const char *cmd, const void *buf, size_t n, void **all, size_t *alln) {
  *all = malloc(n ? n : 1);
  if (!*all) {
    jam_cli_error(cmd, "out of memory");
    return -1;
  }
  if (n)
    memcpy(*all, buf, n);
  *alln = n;
  return 0;
}

void jam_mpi_warn_binding(const char *cmd, int threads) {
  (void)cmd;
  (void)threads;
}
