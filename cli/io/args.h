/* The command line of every command, from one table per command: its
 * options with their argument kind and help text (cli_spec), from which
 * cli_parse() reads argv and cli_help() writes `viscodea help COMMAND`;
 * and loading a configuration with its --set overrides. */
#ifndef VISCODEA_CLI_ARGS_H
#define VISCODEA_CLI_ARGS_H

#include <stddef.h>
#include <stdio.h>

#include "viscodea/viscodea.h"

/* What an option takes. */
typedef enum cli_opt_kind {
  CLI_OPT_FLAG, /* no value: an int set to 1 */
  CLI_OPT_HELP, /* -h, --help: an int set to 1; the other checks are skipped */
  CLI_OPT_TEXT, /* a value: a const char * into argv (a later one wins) */
  CLI_OPT_LIST, /* a value, repeatable: appended to a cli_list in order */
  CLI_OPT_LONG, /* a whole number in [lo, hi]: a long */
  CLI_OPT_REAL  /* a finite number: a double */
} cli_opt_kind;

/* The values of a repeatable option (or the positional arguments), in the
 * order given: pointers into argv. */
typedef struct cli_list {
  const char **items;
  int n;
} cli_list;

/* One option. Its value goes to the member at offset of the command's
 * argument struct (offsetof). */
typedef struct cli_opt {
  const char *name;  /* "--set" (or a short-only "-q") */
  const char *alias; /* "-o" for --output; NULL: none */
  cli_opt_kind kind;
  const char *metavar; /* "SECTION.KEY=VALUE"; NULL for a flag */
  size_t offset;
  long lo, hi;      /* CLI_OPT_LONG: the accepted range */
  const char *help; /* lines separated by '\n' */
} cli_opt;

/* One command's command line. */
typedef struct cli_spec {
  const char *command; /* "run" */
  const char *usage;   /* after "usage: viscodea COMMAND ": its lines, separated by '\n' */
  const char *about;   /* what the command does: paragraphs before "Options:" */
  const cli_opt *opts;
  size_t n_opts;
  size_t positional;            /* offset of the cli_list of the positional arguments */
  int min_positional;           /* fewer: the no_positional message */
  int max_positional;           /* more: refused; -1: any number */
  const char *no_positional;    /* "no configuration file; usage: ..." */
  const char *epilogue;         /* after the options (output files, exit status) */
  size_t size;                  /* sizeof the argument struct */
  void (*defaults)(void *args); /* the values before any option; NULL: all zero */
} cli_spec;

/* Reads argv[1 ..] (argv[0] is the command) into args by spec, after
 * zeroing args and applying spec->defaults: options as
 * "--opt VALUE" or "--opt=VALUE" (a short one as "-o VALUE"), "--" ends
 * the options, every other word is positional. Prints a message naming
 * the command and the option and returns CLI_EXIT_USAGE for an unknown
 * option, a missing or bad value, or too many or too few positional
 * arguments (not checked after --help); CLI_EXIT_NUMERIC when out of
 * memory; CLI_EXIT_OK. Free the lists with cli_args_free() whatever it
 * returns. */
int cli_parse(const cli_spec *spec, int argc, char **argv, void *args);

/* Frees the lists of args (of spec). */
void cli_args_free(const cli_spec *spec, void *args);

/* The common start of a command after its parse: 1 when the command is
 * done, with *rc its exit status: the parse's error, or --help (help set)
 * answered on stdout (unless quiet, e.g. an MPI rank but the first); 0 to
 * go on. The caller frees its arguments either way. */
int cli_parse_done(const cli_spec *spec, int *rc, int help, int quiet);

/* `viscodea help COMMAND`: usage, about, the options (each option's line,
 * "  -o, --output FILE", its help aligned in a second column), epilogue. */
void cli_help(FILE *out, const cli_spec *spec);

/* Reads the configuration file at path with the library's INI reader
 * (vsc_ini_read; flags for vsc_ini_config(): VSC_INI_DATASETS for `fit`),
 * drops the --unset sections or keys (vsc_ini_unset; unsets may be NULL),
 * applies the --set arguments in order (vsc_ini_override), and, with
 * CLI_LOAD_VALIDATE in load, validates, every error pointing at its line
 * or argument (vsc_ini_locate); then warns of implausible values
 * (cli_warn_config; of a long run only with CLI_LOAD_RUN_COST: a command
 * that integrates the configured cycles). On success *ini holds the document (the
 * caller frees it with vsc_ini_free(): it locates later errors); on
 * failure prints the diagnostic, leaves *ini NULL and returns the exit
 * status (cli_exit_for_status). */
enum { CLI_LOAD_VALIDATE = 1, CLI_LOAD_RUN_COST = 2 };
int cli_load_config(const char *path, int flags, const cli_list *sets, const cli_list *unsets, int load,
                    vsc_config *cfg, vsc_ini **ini);

/* A library failure after the configuration was read: an error about a
 * key is pointed at the line (or --set) that set it (vsc_ini_locate), then
 * printed (cli_print_error, prefix when it names no file). Returns the
 * exit status (cli_exit_for_status). */
int cli_config_failure(const vsc_ini *ini, const char *prefix, vsc_error *err, int status);

#endif
