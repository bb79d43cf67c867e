/* The plot of `viscodea stability`, built with the shared plot helper
 * (plot.h): both quasi-static curves against the areal strain, their
 * critical points, and the configured peak voltage. */
#ifndef VISCODEA_CLI_STABILITY_PLOT_H
#define VISCODEA_CLI_STABILITY_PLOT_H

#include "plot.h"
#include "stability.h"

/* The figure (the caller frees it with cli_figure_free()), or NULL when
 * out of memory. */
cli_figure *stab_plot_figure(const stab_data *d, const vsc_config *cfg);

#endif
