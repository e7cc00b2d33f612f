/* fuzz_parse.c -- libFuzzer target: option-value parsers and the .dat table reader. */
/* SPDX-License-Identifier: MIT */
#define _POSIX_C_SOURCE 200809L
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "jam_cli.h"
#include "jam_open.h"
#include "jam_status.h"
#include "jam_table.h"

/* The parsers print their refusals on stderr: keep the fuzzer's output clean. */
int LLVMFuzzerInitialize(int *argc, char ***argv) {
  (void)argc;
  (void)argv;
  if (!freopen("/dev/null", "w", stderr))
    return 0;
  return 0;
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
  /* the bytes as a .dat file */
  if (size > 0) {
    FILE *f = fmemopen((void *)data, size, "r");
    if (f) {
      jam_table *t = NULL;
      long line;
      if (jam_table_read(f, &t, &line) == JAM_OK) {
        for (int c = 0; c < t->ncols; c++)
          (void)jam_table_column(t, t->names[c]);
        for (long r = 0; r < t->nrows; r++)
          (void)jam_table_get(t, r, 0);
      }
      jam_table_free(t);
      fclose(f);
    }
  }
  /* the bytes as one option value, for every kind of value */
  char *s = malloc(size + 1);
  if (!s)
    return 0;
  memcpy(s, data, size);
  s[size] = '\0';
  int64_t i;
  uint64_t u;
  double x, *list = NULL;
  int32_t v;
  int n;
  const jam_rule *sch;
  enum jam_open_inject inj;
  enum jam_open_forced frc;
  (void)jam_cli_int("fuzz", "--int", s, -1000, 1000, &i);
  (void)jam_cli_u64("fuzz", "--seed", s, &u);
  (void)jam_cli_real("fuzz", "--real", s, 0, 1, 1, &x);
  (void)jam_cli_vmax("fuzz", "--vmax", s, &v);
  (void)jam_cli_rule("fuzz", "--update", s, &sch);
  if (jam_cli_list("fuzz", "--list", s, 0, 1, 1e6, 0, &list, &n) == 0)
    free(list);
  (void)jam_open_parse_inject(s, &inj);
  (void)jam_open_parse_forced(s, &frc);
  char *cmd = jam_cli_cmdline(1, &s);
  free(cmd);
  free(s);
  return 0;
}
