/* `viscodea fit --plot`: measured points against the fitted model, one
 * panel per dataset, with PLplot's cairo drivers. */
#ifndef VISCODEA_CLI_FIT_PLOT_H
#define VISCODEA_CLI_FIT_PLOT_H

#include <stddef.h>
#include <stdio.h>

typedef struct cli_fit_panel {
  const char *title;  /* dataset name and file */
  const char *xlabel; /* "time [s]" or "cycle" */
  const double *x, *data, *model;
  size_t n;
} cli_fit_panel;

typedef struct cli_fit_plot {
  const cli_fit_panel *panels;
  size_t n_panels;
  const char *device; /* from cli_fit_plot_device() */
} cli_fit_plot;

/* The PLplot device for a file name: pngcairo (.png), svgcairo (.svg),
 * pdfcairo (.pdf); NULL for any other extension. */
const char *cli_fit_plot_device(const char *path);

/* A cli_write_fn for atomic_file.h: ctx is a const cli_fit_plot *.
 * Returns 0, or -1 if the stream could not be written. */
int cli_fit_plot_write(FILE *fp, const void *ctx);

#endif /* VISCODEA_CLI_FIT_PLOT_H */
