/* The fitted configuration: the user's INI file with the fitted values
 * written in place, for `viscodea fit -o`. A pure function on text. */
#ifndef VISCODEA_CLI_FIT_INI_H
#define VISCODEA_CLI_FIT_INI_H

#include <stddef.h>

#include "viscodea/viscodea.h"

typedef struct cli_ini_value {
  const char *section; /* "branch.beta" */
  const char *key;     /* "tau" */
  const char *value;   /* the new text of the value */
  const char *comment; /* written after it as "; comment", or NULL */
} cli_ini_value;

/* From the text of ini (a configuration the library read, vsc_ini_read();
 * its lines classified by the library's INI reader, so that this rewriter
 * and the reader agree on what each line is), builds a new one in which
 *   - sections whose name starts with drop_prefix (if not NULL) are left
 *     out, header and keys (they would not load with `viscodea run`);
 *   - each of the n_vals values replaces the line of its key, keeping the
 *     indentation, or, if the key is absent, is added after the last key of
 *     its section, or in a new section at the end;
 *   - every other line is kept byte for byte;
 *   - preamble (if not NULL) comes first, each of its lines as a "; " comment.
 * Returns 0 and *out (NUL-terminated, the caller frees), or -1 when out of
 * memory. */
int cli_ini_rewrite(const vsc_ini *ini, const char *drop_prefix, const cli_ini_value *vals, size_t n_vals,
                    const char *preamble, char **out);

#endif /* VISCODEA_CLI_FIT_INI_H */
