/* jam_mpi.h -- the optional MPI engine of the command layer: ranks, and one gather of raw bytes. */
/* SPDX-License-Identifier: MIT */
#ifndef JAM_MPI_H
#define JAM_MPI_H

#include <stddef.h>

/* Without ./configure --with-mpi every function is the one-process case:
   rank 0 of 1. With it, MPI is initialised only when the program was
   started by a launcher (mpiexec, srun), so a plain run costs nothing. */

/* jam_mpi_start: the first call of main. Returns 0, or an exit status after
   a one-line message (a binary started by another MPI's launcher: exit 1).
   MPI is initialised (MPI_THREAD_FUNNELED: only the main thread calls
   MPI) only when the environment shows a launcher (OMPI_COMM_WORLD_*,
   PMIX_*, PMI_*). On ranks other than 0 standard output and error are
   silenced, so that rank 0 alone prints. The finalisation runs at exit:
   MPI_Finalize after exit status 0; after a failure the process leaves
   without it (a rank may wait in a collective) and the launcher ends the
   job with the status. */
int jam_mpi_start(int *argc, char ***argv);

/* jam_mpi_rank: this process's rank (0 without MPI). */
int jam_mpi_rank(void);

/* jam_mpi_size: the number of ranks (1 without MPI). */
int jam_mpi_size(void);

/* jam_mpi_gather: collective over every rank: rank 0 gets in *all (malloc'ed,
   *alln bytes) the concatenation of every rank's buf (n bytes each) in rank
   order; the other ranks get NULL and 0. Without MPI, a copy of buf.
   Returns 0, or -1 after a message. The ranks wait polling (a waiting
   rank leaves its core to the others); after SIGINT/SIGTERM
   (jam_cli_catch_stop's flag) a rank waits 0.25 s more for the others
   to join, then gives up with jam_cli_stopped's message. Above 2 GiB in
   all the bytes travel in rounds (MPI counts are ints). */
int jam_mpi_gather(const char *cmd, const void *buf, size_t n, void **all, size_t *alln);

/* jam_mpi_warn_binding: collective (every rank calls it, once): rank 0
   prints a one-line warning when a rank may use fewer cores than its
   `threads` (0: OpenMP's default), as its affinity mask says, naming the
   launcher options that fix it; or else when the ranks of one node run
   more threads than the cores of their masks. Nothing without MPI. */
void jam_mpi_warn_binding(const char *cmd, int threads);

#endif
