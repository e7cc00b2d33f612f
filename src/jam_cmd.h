/* jam_cmd.h -- the command table entry type and the jamlab subcommands. */
/* SPDX-License-Identifier: MIT */
#ifndef JAM_CMD_H
#define JAM_CMD_H

/* One subcommand: `jamlab <name> [options]`. exec gets argv with argv[0]
   the command name and returns the process exit status (0 success, 1
   run-time failure, 2 bad usage). */
struct jam_merge;
struct jam_cmd {
  const char *name;
  const char *summary; /* one line for `jamlab --help` */
  int (*exec)(int argc, char **argv);
  /* an ensemble command (--shard, --part): the same run as exec with the
     tasks' results taken from m (`jamlab merge`) instead of computed, the
     table going to m->output; NULL for the other commands */
  int (*merge)(int argc, char **argv, const struct jam_merge *m);
};

extern const struct jam_cmd jam_cmd_spacetime;
extern const struct jam_cmd jam_cmd_transient;
extern const struct jam_cmd jam_cmd_flow;
extern const struct jam_cmd jam_cmd_open;
extern const struct jam_cmd jam_cmd_platoon;
extern const struct jam_cmd jam_cmd_bench;
extern const struct jam_cmd jam_cmd_jams;
extern const struct jam_cmd jam_cmd_fit;
extern const struct jam_cmd jam_cmd_spectrum;
extern const struct jam_cmd jam_cmd_merge;
extern const struct jam_cmd jam_cmd_figure;
extern const struct jam_cmd jam_cmd_report;

/* jam_cmd_table: every command of the program, in --help order, ending
   with NULL (jam_cmd.c). */
extern const struct jam_cmd *const jam_cmd_table[];

/* jam_cmd_find: the command called name in jam_cmd_table, or NULL. */
const struct jam_cmd *jam_cmd_find(const char *name);

#endif
