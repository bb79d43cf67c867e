/* The figure of `viscodea response`: the first harmonic's amplitude and
 * phase and the heat per cycle against the frequency on a logarithmic
 * axis, the natural frequency dotted. */
#ifndef VISCODEA_CLI_RESPONSE_PLOT_H
#define VISCODEA_CLI_RESPONSE_PLOT_H

#include <stddef.h>

#include "plot/plot.h"
#include "viscodea/viscodea.h"

/* NULL when out of memory. f0_Hz NaN: no natural frequency (no inertia). */
cli_figure *resp_plot_figure(const vsc_response_point *pts, size_t n, double f0_Hz, const char *config,
                             const char *const *sets, int n_sets);

#endif
