/* jam_cmd.c -- the command table of jamlab: every subcommand, in --help order. */
/* SPDX-License-Identifier: MIT */
#include <config.h>

#include <string.h>

#include "jam_cmd.h"

const struct jam_cmd *const jam_cmd_table[] = {
    &jam_cmd_spacetime, &jam_cmd_transient, &jam_cmd_flow,   &jam_cmd_open,  &jam_cmd_platoon,
    &jam_cmd_fit,       &jam_cmd_figure,    &jam_cmd_report, &jam_cmd_bench, &jam_cmd_jams,
    &jam_cmd_spectrum,  &jam_cmd_merge, NULL,
};

const struct jam_cmd *jam_cmd_find(const char *name) {
  for (size_t i = 0; jam_cmd_table[i]; i++)
    if (strcmp(name, jam_cmd_table[i]->name) == 0)
      return jam_cmd_table[i];
  return NULL;
}
