/* The state of `viscodea fit` shared by its files (fit_cli.h): looked up
 * by the command (cmd_fit.c) and by its outputs (fit_report.c), which
 * therefore depend on this file, not on each other. */
#include <string.h>

#include "fit/fit_cli.h"

free_param *cli_fit_find_free(const fit_state *s, const char *key) {
  for (int j = 0; j < s->n_fp; j++) {
    if (strcmp(s->fp[j].key, key) == 0) {
      return (free_param *)&s->fp[j];
    }
  }
  return NULL;
}
