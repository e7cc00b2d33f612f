/* jamlab.c -- the jamlab program: dispatch to the subcommand of the command table. */
#include <config.h>

#include <stdio.h>
#include <string.h>

#include "jam_cli.h"
#include "jam_cmd.h"

static const struct jam_cmd *const commands[] = {
    &jam_cmd_spacetime,
    &jam_cmd_transient,
    &jam_cmd_flow,
    &jam_cmd_open,
    &jam_cmd_platoon,
    &jam_cmd_fit,
    &jam_cmd_figure,
    &jam_cmd_report,
    &jam_cmd_bench,
};
#define NCOMMANDS (sizeof commands / sizeof commands[0])

const struct jam_cmd *jam_cmd_find(const char *name) {
  for (size_t i = 0; i < NCOMMANDS; i++)
    if (strcmp(name, commands[i]->name) == 0)
      return commands[i];
  return NULL;
}

static void usage(void) {
  printf("Usage: jamlab COMMAND [OPTION]...\n"
         "       jamlab --help | --version\n"
         "Deterministic traffic-jam models (Nagel and Herrmann, 1993).\n\n"
         "Commands:\n");
  for (size_t i = 0; i < NCOMMANDS; i++)
    printf("  %-12s %s\n", commands[i]->name, commands[i]->summary);
  printf("\n'jamlab COMMAND --help' describes the options of COMMAND.\n"
         "Exit status: 0 success, 1 run-time failure, 2 bad usage.\n");
}

int main(int argc, char **argv) {
  if (argc < 2) {
    jam_cli_error(NULL, "no command given (try 'jamlab --help')");
    return JAM_EXIT_USAGE;
  }
  const char *name = argv[1];
  if (strcmp(name, "--help") == 0 || strcmp(name, "-h") == 0 ||
      strcmp(name, "help") == 0) {
    if (strcmp(name, "help") == 0 && argc > 2) {
      char *sub[] = {argv[2], "--help", NULL};
      const struct jam_cmd *c = jam_cmd_find(argv[2]);
      if (c)
        return c->exec(2, sub);
      jam_cli_error(NULL, "unknown command '%s' (try 'jamlab --help')", argv[2]);
      return JAM_EXIT_USAGE;
    }
    usage();
    return jam_cli_close_stdout(NULL) ? JAM_EXIT_FAILURE : JAM_EXIT_OK;
  }
  if (strcmp(name, "--version") == 0 || strcmp(name, "-V") == 0) {
    jam_cli_version();
    return jam_cli_close_stdout(NULL) ? JAM_EXIT_FAILURE : JAM_EXIT_OK;
  }
  const struct jam_cmd *c = jam_cmd_find(name);
  if (c)
    return c->exec(argc - 1, argv + 1);
  jam_cli_error(NULL, "unknown command '%s' (try 'jamlab --help')", name);
  return JAM_EXIT_USAGE;
}
