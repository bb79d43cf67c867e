/* Helpers shared by the commands: options, diagnostics, loading a
 * configuration with its --set overrides. */
#ifndef VISCODEA_CLI_ARGS_H
#define VISCODEA_CLI_ARGS_H

#include "config_file.h"
#include "origins.h"
#include "viscodea/viscodea.h"

/* The value of an option given as "--opt VALUE" or "--opt=VALUE" (short
 * options only as "-o VALUE"); NULL when argv[*i] is not that option, or
 * when its value is missing (then *missing = 1). Advances *i past a
 * separate value. */
const char *cli_option_value(int argc, char **argv, int *i, const char *name, int *missing);

/* A message that begins with the file's name is located (FILE:LINE: ...)
 * and printed as is, as compilers do; any other gets the program's name. */
void cli_print_diagnostic(const char *path, const char *msg);

/* Reads the configuration file at path (with the extra sections of extra,
 * which may be NULL), applies the n_sets --set arguments in order, resolves
 * file paths relative to the configuration's folder, and, when validate is
 * set, validates. On failure prints the diagnostic and returns the exit
 * status; CLI_EXIT_OK otherwise. */
int cli_load_config(const char *path, const cli_config_extra *extra, const char *const *sets, int n_sets,
                    int validate, vsc_config *cfg, cli_origins *org);

#endif
