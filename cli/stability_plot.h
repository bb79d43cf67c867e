/* The plot of `viscodea stability` (PLplot, cairo drivers). */
#ifndef VISCODEA_CLI_STABILITY_PLOT_H
#define VISCODEA_CLI_STABILITY_PLOT_H

#include <stdio.h>

#include "stability.h"

typedef struct stab_plot_ctx {
  const stab_data *d;
  const vsc_config *cfg; /* for the peak voltage line */
  const char *device;    /* from stab_plot_device() */
} stab_plot_ctx;

/* PLplot device for a file name: "pngcairo" (.png), "svgcairo" (.svg),
 * "pdfcairo" (.pdf), or NULL for any other extension. */
const char *stab_plot_device(const char *path);

/* Draws the plot into fp: a cli_write_fn (atomic_file.h) with ctx a
 * stab_plot_ctx. Returns 0, or -1 on a write error. */
int stab_plot_draw(FILE *fp, const void *ctx);

#endif
