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

/* Sections a command reads itself instead of the library, e.g.
 * [dataset.NAME] for `viscodea fit`: every section whose name starts with
 * prefix (and is longer) goes to on_entry, once for its header (key and
 * value NULL) and once per "key = value" line, with the line number; the
 * library never sees them. on_entry returns 0, or -1 with a message for
 * msg (the "FILE:LINE: " prefix is added). The sections are recorded in
 * org like any other. */
typedef struct cli_config_extra {
  const char *prefix; /* "dataset." */
  int (*on_entry)(void *user, const char *section, const char *key, const char *value, int line, char *msg,
                  size_t n);
  void *user;
} cli_config_extra;

/* cli_config_load() with extra sections (extra may be NULL). */
int cli_config_load_ex(const char *path, vsc_config *cfg, cli_origins *org, const cli_config_extra *extra,
                       char *msg, size_t n);

/* The same two on a buffer already in memory: text[0..len) need not be
 * NUL-terminated and is only read; name stands for the file in messages
 * and must outlive org. The _load functions are these after reading the
 * file; the fuzz harnesses (tests/fuzz/) call them directly. Same returns,
 * except that they never return CLI_EXIT_IO for a read error. */
int cli_config_parse(const char *name, const char *text, size_t len, vsc_config *cfg, cli_origins *org,
                     char *msg, size_t n);
int cli_config_parse_ex(const char *name, const char *text, size_t len, vsc_config *cfg, cli_origins *org,
                        const cli_config_extra *extra, char *msg, size_t n);

/* After the file and the --set overrides: a relative [voltage] file written
 * in the configuration file (config_path) is made to name the file beside
 * it; one given by --set stays relative to the working directory. Every
 * command that runs a configuration calls it. Returns CLI_EXIT_OK, or
 * CLI_EXIT_USAGE with msg ("FILE:LINE: ...") when the joined path is too
 * long. */
int cli_config_resolve_paths(const char *config_path, vsc_config *cfg, const cli_origins *org, char *msg,
                             size_t n);

#endif /* VISCODEA_CLI_CONFIG_FILE_H */
