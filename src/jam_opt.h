/* jam_opt.h -- declared options: one parser for every command, GNU conventions, one type per common option. */
/* SPDX-License-Identifier: MIT */
#ifndef JAM_OPT_H
#define JAM_OPT_H

#include <stddef.h>
#include <stdint.h>

/* A command declares its options as a const table of struct jam_opt, each
   naming a field of the command's own options struct; jam_opt_parse reads
   argv into it. So every command gets the same conventions (GNU's: long
   names, --name=value and --name value, unambiguous abbreviations, '--'
   ending the options, --help and --version) and every common option (the
   JAM_OPT_* macros below) has one name, one type and one meaning
   everywhere. Values are checked as they are read; a bad one prints one
   line "jamlab CMD: ..." naming the option and the allowed values. */

enum jam_opt_type {
  JAM_OPT_FLAG,      /* no value: int field set to 1 */
  JAM_OPT_INT,       /* int64_t in [lo, hi] */
  JAM_OPT_U64,       /* uint64_t, any (a seed) */
  JAM_OPT_REAL,      /* finite double in [lo, hi] ((lo, hi] with lo_open) */
  JAM_OPT_VMAX,      /* int32_t: an integer in 1..hi or "inf" (JAM_RING_VMAX_INF) */
  JAM_OPT_VMAX_REAL, /* double: a number in (lo, hi] or "inf" (+INFINITY: no limit) */
  JAM_OPT_RULE,      /* const jam_rule *: a built-in rule by name */
  JAM_OPT_CHOICE,    /* int: the index of the value in choices (NULL-terminated) */
  JAM_OPT_STRING,    /* const char *: the value as given (a path, a name) */
  JAM_OPT_LIST,      /* double * (malloc'ed) and int count (field2): numbers and a:b:step
                        ranges in [lo, hi] ((lo, hi] with lo_open), whole numbers if integer */
  JAM_OPT_THREADS,   /* int: a thread count in 1..JAM_OPT_THREADS_MAX */
  JAM_OPT_CUSTOM     /* parse(cmd, "--name", value, opts): 0, or -1 after its message */
};

/* The largest --threads (and OMP_NUM_THREADS the program accepts). */
#define JAM_OPT_THREADS_MAX 1024

struct jam_opt {
  const char *name; /* long name, without "--" */
  int short_name;   /* a letter, or 0 */
  enum jam_opt_type type;
  size_t field;     /* offsetof the value in the options struct */
  size_t seen;      /* JAM_OPT_SEEN(type, member): an int set to 1 when given; 0: none */
  double lo, hi;
  int lo_open, integer;
  int nonempty;     /* STRING: an empty value is refused */
  const char *const *choices;
  size_t field2;    /* LIST: offsetof its int count */
  int (*parse)(const char *cmd, const char *opt, const char *arg, void *opts);
};

/* The `seen` marker of a struct jam_opt (offset + 1, so that 0 means none). */
#define JAM_OPT_SEEN(T, m) (offsetof(T, m) + 1)

/* The common options: one definition each. */
#define JAM_OPT_SEED(T, m) \
  {.name = "seed", .short_name = 's', .type = JAM_OPT_U64, .field = offsetof(T, m)}
#define JAM_OPT_THREADS_OPT(T, m)                                          \
  {.name = "threads", .short_name = 'j', .type = JAM_OPT_THREADS,                 \
   .field = offsetof(T, m)}
#define JAM_OPT_OUTPUT(T, m) \
  {.name = "output", .short_name = 'o', .type = JAM_OPT_STRING, .field = offsetof(T, m)}
#define JAM_OPT_UPDATE(T, m) \
  {.name = "update", .short_name = 'u', .type = JAM_OPT_RULE, .field = offsetof(T, m)}
/* the integer model's speed limit: cells/step, or inf */
#define JAM_OPT_VMAX_INT(T, m)                                               \
  {.name = "vmax", .type = JAM_OPT_VMAX, .field = offsetof(T, m), .lo = 1,   \
   .hi = 2147483646.0}
/* the continuous model's speed limit: a positive number, or inf (the same
   syntax as JAM_OPT_VMAX_INT; the command decides whether it can run
   without a limit) */
#define JAM_OPT_VMAX_REAL(T, m)                                                   \
  {.name = "vmax", .type = JAM_OPT_VMAX_REAL, .field = offsetof(T, m), .lo = 0,   \
   .lo_open = 1, .hi = 1e6}
/* the integer model's initial speeds: 'ring' (0..L-1, the paper's) or
   'vmax' (0..vmax); an int field holding enum jam_ring_vinit */
extern const char *const jam_opt_vinit_names[];
#define JAM_OPT_INIT_SPEED(T, m)                                            \
  {.name = "init-speed", .type = JAM_OPT_CHOICE, .field = offsetof(T, m),  \
   .choices = jam_opt_vinit_names}
/* the noise of a jam_noise member m (jam_noise.h): --p, --p0 (probabilities
   in [0, 1]) and --cruise; the command starts m as {.p = 0, .p0 = -1} and
   calls jam_cli_noise_check after parsing */
#define JAM_OPT_NOISE(T, m)                                                                      \
  {.name = "p", .type = JAM_OPT_REAL, .field = offsetof(T, m.p), .lo = 0, .hi = 1},             \
      {.name = "p0", .type = JAM_OPT_REAL, .field = offsetof(T, m.p0), .lo = 0, .hi = 1},       \
      {.name = "cruise", .type = JAM_OPT_FLAG, .field = offsetof(T, m.cruise)}
#define JAM_OPT_END {.name = NULL}

/* jam_opt_parse: read argv[1..argc-1] (argv[0] is the command name) into
   opts by table, then print the usage or the version for --help/--version.
   --help prints usage() and the bug-report lines. Operands (arguments
   that are not options, and everything after "--") are allowed only when
   first_operand is not NULL: it gets the index of the first one in argv
   (argc when there is none; getopt moves them behind the options).
   Returns -1 to go on, or the exit status the command must return: 0 after
   --help or --version, 2 after a usage message; JAM_OPT_HELP instead for
   --help when usage is NULL (the caller prints its help, then
   jam_opt_help_footer). A LIST field is freed
   and replaced when the option repeats; the caller frees the last one. */
#define JAM_OPT_HELP (-2)
int jam_opt_parse(const char *cmd, int argc, char **argv, const struct jam_opt *table,
                  void *opts, void (*usage)(void), int *first_operand);

/* jam_opt_strip: argv (argc words, argv[0] the command name, as
   jam_opt_parse accepted it with `table`) without the options named in
   `drop` (long names, NULL-terminated; their short letters go too) and
   their values, read as getopt_long reads them: --name=value, --name
   value, an unambiguous abbreviation, -xVALUE, -x VALUE, a cluster of
   short options, and nothing after "--". What remains is the same run
   minus those options (a shard's command line without --shard, --part,
   --threads). Returns a malloc'ed NULL-terminated array of pointers into
   argv (free it alone) with its count in *out_argc, or NULL when out of
   memory. */
char **jam_opt_strip(int argc, char **argv, const struct jam_opt *table, const char *const *drop,
                     int *out_argc);

/* jam_opt_choice_error: the one message of a refused choice, "jamlab CMD:
   OPT: 'ARG' is not one of 'a', 'b', ...", for the NULL-terminated names
   (as JAM_OPT_CHOICE prints it; for a JAM_OPT_CUSTOM choice that a library
   function parses, or a name inside a value). Returns -1, what a
   JAM_OPT_CUSTOM callback returns after its message. */
int jam_opt_choice_error(const char *cmd, const char *opt, const char *arg,
                         const char *const *names);

/* jam_opt_help_footer: the last lines of every --help: the exit statuses,
   the bug-report address and the home page (GNU standards). */
void jam_opt_help_footer(void);

#endif
