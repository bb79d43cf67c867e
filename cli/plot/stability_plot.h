/* The plot of `viscodea stability`, built with the shared plot helper
 * (plot.h): both quasi-static curves against the areal strain, their
 * critical points, and the configured peak voltage. When a curve folds
 * and the stiffening limit is far beyond (the folds would take the first
 * few per cent of the axis), the first panel shows the pull-in region (up
 * to twice the largest critical strain, on its own fine grid) and a
 * second the whole range with that region's edge dotted. Titled with the
 * INI's name, the prestretch and the --set overrides. */
#ifndef VISCODEA_CLI_STABILITY_PLOT_H
#define VISCODEA_CLI_STABILITY_PLOT_H

#include "plot/plot.h"
#include "viscodea/viscodea.h"

/* The figure (the caller frees it with cli_figure_free()), or NULL when
 * out of memory. */
cli_figure *stab_plot_figure(const vsc_stability *d, const vsc_config *cfg, const char *config, const char *const *sets,
                             int n_sets);

#endif
