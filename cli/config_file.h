/* INI configuration files -> vsc_config, with line numbers for errors. */
#ifndef VISCODEA_CLI_CONFIG_FILE_H
#define VISCODEA_CLI_CONFIG_FILE_H

#include <stddef.h>

#include "origins.h"
#include "viscodea/viscodea.h"

/* Largest configuration file read: far above any real one, small enough
 * that a wrong path (a log, a binary) fails fast instead of being slurped. */
#define CLI_CONFIG_MAX_BYTES (1024 * 1024)

/* Reads path into *cfg, starting from vsc_config_init(), every key through
 * vsc_config_set(). Does not validate: --set overrides come first.
 * Initialises *org (the caller frees it with cli_origins_free()) and
 * records in it where each key and section was found.
 * Returns CLI_EXIT_OK; CLI_EXIT_USAGE for bad content, CLI_EXIT_IO when the
 * file cannot be read (CLI_EXIT_NUMERIC when out of memory); msg then holds one line "FILE:LINE: ..." without
 * a trailing newline. */
int cli_config_load(const char *path, vsc_config *cfg, cli_origins *org, char *msg, size_t n);

#endif /* VISCODEA_CLI_CONFIG_FILE_H */
