/* `viscodea fit`: data files -> points, with every bad-data class reported
 * as FILE:LINE (see docs/fit.md, "Data files"): the library's
 * vsc_fit_table_points(). */
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "fit/fit_cli.h"

const char *cli_fit_kind_name(vsc_fit_data_kind k) { return k == VSC_FIT_HISTORY ? "time history" : "cycle maxima"; }

int cli_fit_read_data(dataset *d, const char *config) {
  vsc_error err;
  memset(&err, 0, sizeof err);
  int rc = vsc_table_read(d->path, &d->table, &err);
  if (rc != VSC_OK) {
    if (err.file[0] == '\0' && d->file_line > 0) {
      /* cannot be read: the line of the configuration that names it */
      fprintf(stderr, "%s:%d: [dataset.%s] file: %s\n", config, d->file_line, d->name, err.message);
    } else {
      cli_print_error(NULL, &err);
    }
    return cli_exit_for_status(rc);
  }
  d->n = vsc_table_rows(d->table);
  d->x = malloc((d->n ? d->n : 1) * sizeof *d->x);
  d->y = malloc((d->n ? d->n : 1) * sizeof *d->y);
  if (d->x == NULL || d->y == NULL) {
    cli_errorf("fit: out of memory");
    return CLI_EXIT_NUMERIC;
  }
  /* the columns, every point and a voltage column, checked by the library */
  rc = vsc_fit_table_points(d->table, d->name, &d->cfg, &d->kind, d->x, d->y, &err);
  if (rc != VSC_OK) {
    cli_print_error(NULL, &err);
    return cli_exit_for_status(rc);
  }
  return CLI_EXIT_OK;
}
