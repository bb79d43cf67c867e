/* The figure of `viscodea run --plot` (plot.h draws it).
 *
 * Panels, top to bottom:
 *   - the areal strain against time (with a measured history from --data);
 *   - the voltage against time: the supply, and the film's behind a series
 *     resistance (kV from 1 kV up);
 *   - the maximum strain of each cycle with the periodic steady state, on
 *     whole-number cycle ticks (with measured per-cycle maxima from --data);
 *     with fewer than two completed cycles (a run that ended at an
 *     instability early) and no measured maxima, the strain against the
 *     voltage instead, which shows the approach to the fold;
 *   - shape = circular with profiles: the radial and hoop stretches and
 *     nominal stresses of the last recorded cycle against the radius.
 * A run that ended at an instability has it marked (✕ at the event, a
 * dotted line at its time, and a legend entry with the kind, time and
 * voltage); the cycle it did not complete is marked on the cycle axis.
 * The title is the INI's name, and on a second line the --set overrides. */
#ifndef VISCODEA_CLI_RUN_PLOT_H
#define VISCODEA_CLI_RUN_PLOT_H

#include "plot/figures.h"
#include "plot/plot.h"
#include "viscodea/viscodea.h"

typedef struct cli_run_plot {
  const char *config;      /* the INI file's path */
  const char *const *sets; /* the --set arguments as given */
  int n_sets;
  const char *data;             /* the --data file's path, or NULL */
  const cli_measured *measured; /* its points, or NULL */
  const vsc_config *cfg;
  const vsc_result *res; /* with its history (and profiles) */
} cli_run_plot;

/* The figure, or NULL when out of memory. The caller frees it. */
cli_figure *cli_run_figure(const cli_run_plot *rp);

/* "pull-in at t = 654 s, V = 6.54 kV" (or wrinkling, with its direction
 * and radius): the legend text of an instability. */
void cli_instability_text(const vsc_instability *in, char *out, size_t n);

/* Voltages in kV from 1 kV up, else in V: the factor from volts and the
 * unit's name for a largest magnitude of v_max. */
double cli_voltage_unit(double v_max, const char **unit);

#endif
