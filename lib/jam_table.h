/* jam_table.h -- read a jamlab .dat table (named columns of numbers) into memory. */
/* SPDX-License-Identifier: MIT */
#ifndef JAM_TABLE_H
#define JAM_TABLE_H

#include <stdio.h>
#include "jam_status.h"

#ifdef __cplusplus
extern "C" {
#endif

/* A table: ncols named columns, nrows rows of doubles ("nan" reads as NaN). */
typedef struct jam_table {
  int ncols;
  char **names;  /* ncols column names, owned */
  long nrows;
  double *cells; /* nrows * ncols values, row-major, owned */
} jam_table;

/* jam_table_read: parse f: '#' lines are comments except "# columns: ...",
   which names the columns (it must come before the first row); every other
   non-blank line is a row of exactly ncols numbers; lines are at most
   JAM_TABLE_LINE_MAX bytes and hold no NUL byte. Stores the table in
   *out (free with jam_table_free). Returns JAM_OK, JAM_EINVAL (no columns
   line, a malformed row; *line gets its line number), JAM_EIO or
   JAM_ENOMEM. */
jam_status jam_table_read(FILE *f, jam_table **out, long *line);

/* The longest line jam_table_read accepts, in bytes (a longer one is an
   error, so a stream without newlines cannot fill the memory). */
#define JAM_TABLE_LINE_MAX (1L << 20)
#define JAM_TABLE_LINE_MAX_TEXT "1 MiB"

/* jam_table_read_why: jam_table_read that also says, in *why (a static
   string, "" on success), what is wrong at line *line: a short row, an
   extra field, a field that is not a number, a NUL byte, a line longer
   than JAM_TABLE_LINE_MAX, a row before the '# columns:' line, no columns
   line, a read error or out of memory. */
jam_status jam_table_read_why(FILE *f, jam_table **out, long *line, const char **why);

/* jam_table_column: the index of the column called name, or -1. */
int jam_table_column(const jam_table *t, const char *name);

/* jam_table_get: the value in row r, column c. */
double jam_table_get(const jam_table *t, long r, int c);

/* jam_table_free: release t; NULL is a no-op. */
void jam_table_free(jam_table *t);

#ifdef __cplusplus
}
#endif

#endif
