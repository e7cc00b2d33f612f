/* jam_cmd.h -- the command table entry type and the jamlab subcommands. */
#ifndef JAM_CMD_H
#define JAM_CMD_H

/* One subcommand: `jamlab <name> [options]`. exec gets argv with argv[0]
   the command name and returns the process exit status (0 success, 1
   run-time failure, 2 bad usage). */
struct jam_cmd {
  const char *name;
  const char *summary; /* one line for `jamlab --help` */
  int (*exec)(int argc, char **argv);
};

extern const struct jam_cmd jam_cmd_spacetime;
extern const struct jam_cmd jam_cmd_transient;
extern const struct jam_cmd jam_cmd_flow;
extern const struct jam_cmd jam_cmd_open;
extern const struct jam_cmd jam_cmd_platoon;
extern const struct jam_cmd jam_cmd_bench;
extern const struct jam_cmd jam_cmd_fit;
extern const struct jam_cmd jam_cmd_figure;
extern const struct jam_cmd jam_cmd_report;

/* jam_cmd_find: the command called name in the program's table, or NULL
   (defined in jamlab.c, where the table is). */
const struct jam_cmd *jam_cmd_find(const char *name);

#endif
