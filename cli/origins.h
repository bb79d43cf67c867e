/* Where each configuration value came from (a file line or a --set
 * argument), so that an error found later, by vsc_config_validate(), can
 * still point at the line or argument that set the offending value. */
#ifndef VISCODEA_CLI_ORIGINS_H
#define VISCODEA_CLI_ORIGINS_H

#include <stddef.h>

#include "viscodea/viscodea.h"

typedef struct cli_key_origin {
  char section[96]; /* "elastomer", "branch.beta" */
  char key[96];
  int line;        /* line in the file; 0 when set by --set */
  const char *arg; /* the --set argument (owned by argv), or NULL */
} cli_key_origin;

typedef struct cli_section_origin {
  char name[96];
  int line; /* line of its first [name] header */
} cli_section_origin;

typedef struct cli_origins {
  const char *path; /* the configuration file, as named on the command line */
  cli_key_origin *keys;
  size_t n_keys, cap_keys;
  cli_section_origin *sections;
  size_t n_sections, cap_sections;
} cli_origins;

void cli_origins_init(cli_origins *o, const char *path);
void cli_origins_free(cli_origins *o);

/* Records that section.key was set at line (arg == NULL) or by a --set
 * argument, replacing an earlier record of the same key. 0, or -1 when out
 * of memory. */
int cli_origins_set_key(cli_origins *o, const char *section, const char *key, int line, const char *arg);

/* Records a [section] header; only the first header of a name is kept. */
int cli_origins_add_section(cli_origins *o, const char *name, int line);

/* NULL when the key or the section was never seen. */
const cli_key_origin *cli_origins_find_key(const cli_origins *o, const char *section, const char *key);
const cli_section_origin *cli_origins_find_section(const cli_origins *o, const char *name);

/* Formats an error from vsc_config_validate() (or vsc_run()'s own check)
 * as "FILE:LINE: [section] key: message", "--set ARG: message", or, for a
 * missing key, with the file and the line of its section. */
void cli_origins_explain(const cli_origins *o, const vsc_error *err, char *msg, size_t n);

#endif /* VISCODEA_CLI_ORIGINS_H */
