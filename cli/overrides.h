/* --set SECTION.KEY=VALUE: one configuration value from the command line. */
#ifndef VISCODEA_CLI_OVERRIDES_H
#define VISCODEA_CLI_OVERRIDES_H

#include <stddef.h>

#include "origins.h"
#include "viscodea/viscodea.h"

/* Applies arg ("branch.beta.tau=150": the first '=' ends the key, the last
 * dot of the key separates the section) through vsc_config_set(), after
 * the file; a later --set of the same key wins. Records the origin (arg
 * must outlive org: argv does). Returns CLI_EXIT_OK, or CLI_EXIT_USAGE with
 * msg = "--set ARG: reason" (CLI_EXIT_NUMERIC when out of memory). */
int cli_override_apply(vsc_config *cfg, cli_origins *org, const char *arg, char *msg, size_t n);

#endif /* VISCODEA_CLI_OVERRIDES_H */
