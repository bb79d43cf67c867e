/* Shared by every viscodea command: exit statuses, the command table,
 * small helpers. Only the CLI talks to the user; the library never prints. */
#ifndef VISCODEA_CLI_H
#define VISCODEA_CLI_H

#include <stddef.h>
#include <stdio.h>

#include "viscodea/viscodea.h"

/* Exit statuses, documented in --help, docs/cli.md and docs/viscodea.1.
 * Scripts branch on them, so their meaning never changes. */
enum cli_exit {
  CLI_EXIT_OK = 0,            /* success */
  CLI_EXIT_USAGE = 1,         /* bad command line or configuration */
  CLI_EXIT_IO = 2,            /* cannot read an input or write an output */
  CLI_EXIT_INSTABILITY = 3,   /* the run ended at an instability; outputs were written */
  CLI_EXIT_NUMERIC = 4,       /* the simulation failed numerically (or memory ran out) */
  CLI_EXIT_NOT_IDENTIFIED = 5 /* (fit) converged, but the data do not determine every free parameter */
};

/* Room for one diagnostic line: a path, a line number and a library
 * message (vsc_error.message is 384 bytes). */
#define CLI_MSG_MAX 1024

/* A command is a file cmd_NAME.c (cli/commands/, or its own folder),
 * which starts with CLI_COMMAND(NAME); and defines what it declares: the
 * function (argv[0] is "NAME") and its command line, the table
 * cli_spec_NAME (io/args.h) from which `viscodea help NAME` is written;
 * plus one line in the command table in main.c and its file in
 * cli/CMakeLists.txt. */
struct cli_spec;
#define CLI_COMMAND(name)                    \
  int cli_cmd_##name(int argc, char **argv); \
  extern const struct cli_spec cli_spec_##name

/* The one map from a library status to an exit status, for every command:
 * VSC_OK 0; VSC_INSTABILITY 3; VSC_EIO 2 (an input cannot be read);
 * VSC_ENOMEM, VSC_ESOLVER, VSC_ENOEQUIL, VSC_ENOCONV, VSC_ELIMIT, VSC_ESTOPPED and
 * any status this map does not know 4 (the computation failed); every other failure
 * (VSC_EINVAL, VSC_ERANGE, VSC_EUNKNOWN_KEY, VSC_EMISSING,
 * VSC_EUNKNOWN_SECTION, VSC_EFORMAT: the input is wrong) 1. Documented in
 * docs/cli.md and docs/viscodea.1 ("Exit status"). */
int cli_exit_for_status(int status);

/* Prints a library error on stderr: as it is when it names its place in
 * a file (err->file set: "FILE:LINE: ..."), as compilers do; else with the
 * program's name, "viscodea: PREFIX<message>" (prefix may be NULL). */
void cli_print_error(const char *prefix, const vsc_error *err);

/* Writes "viscodea: <message>\n" to stderr. */
void cli_errorf(const char *fmt, ...) __attribute__((format(printf, 1, 2)));

/* snprintf into a diagnostic buffer; truncation is harmless for a message. */
void cli_msgf(char *msg, size_t n, const char *fmt, ...) __attribute__((format(printf, 3, 4)));

/* The fewest of 15, 16, 17 significant digits that read back as exactly
 * v ("0.1", "4000"), into buf; "" for NaN or an infinity. The one number
 * format of the JSON and of the CSVs that say "shortest". */
void cli_format_double(char *buf, size_t n, double v);

/* Flushes stdout and reports a failed write (a full disk, a closed pipe):
 * returns CLI_EXIT_OK or CLI_EXIT_IO. */
int cli_finish_stdout(void);

/* The most threads of -j (the library's limit for a sweep and a fit). */
#define CLI_MAX_THREADS 4096

/* The threads of `sweep -j` and `fit -j` by default: OMP_NUM_THREADS when
 * it is a positive whole number (the variable a user of parallel programs
 * sets), else the number of cores online; at most CLI_MAX_THREADS. */
int cli_default_threads(void);

#endif /* VISCODEA_CLI_H */
