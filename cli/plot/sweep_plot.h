/* The figure of `viscodea sweep --plot` (plot.h draws it): one result
 * column against one varied key, a line per value of a second varied key,
 * or a heat map over both when each has more values than lines can keep
 * apart (CLI_SWEEP_MAX_LINES). Cases that ended at an instability (✕) or
 * failed (⊘) are marked where they are, not dropped: at their value when
 * they have one, else on the bottom edge of the axes (on a heat map: in
 * their cell, left white).
 *
 * The values are collected while the sweep runs (on MPI rank 0), one
 * double and one status per case: 9 bytes a case, so --plot is limited to
 * CLI_SWEEP_PLOT_MAX_CASES cases. */
#ifndef VISCODEA_CLI_SWEEP_PLOT_H
#define VISCODEA_CLI_SWEEP_PLOT_H

#include <stddef.h>

#include "plot/plot.h"
#include "viscodea/viscodea.h"

#define CLI_SWEEP_MAX_LINES 8
#define CLI_SWEEP_PLOT_MAX_CASES 1000000L
#define CLI_SWEEP_PLOT_DEFAULT_Y "steady_max_strain"

typedef struct sweep_plot {
  const vsc_sweep *sweep;
  const vsc_field_desc *y; /* the plotted column: a field of VSC_GROUP_SWEEP */
  int x_axis;              /* the spec's axis on x */
  int s_axis;              /* the axis of the lines or of the heat map's y; -1: none */
  int heat;                /* 1: a heat map */
  double *value;           /* per case: the column's value (NaN: none) */
  signed char *status;     /* per case: 0 ok, 1 instability, -1 failed, -2 not run */
} sweep_plot;

/* Chooses what to draw: the column y_name (NULL: the default; a numeric
 * column of the sweep's CSV, the optional ones only in extras, as
 * sweep_csv_header()), against the
 * varied key x_key (NULL: the first varied key with two or more values, a
 * numeric one before names). Returns 0, or -1 with msg saying what is
 * wrong (an unknown column or key, more than two keys with several
 * values, too many cases, out of memory). */
int sweep_plot_init(sweep_plot *pl, const vsc_sweep *sw, int extras, const char *y_name, const char *x_key, char *msg,
                    size_t n);
void sweep_plot_free(sweep_plot *pl);

/* Records the outcome of case case_index. */
void sweep_plot_record(sweep_plot *pl, long case_index, const vsc_sweep_row *row);

/* The figure, titled with the INI's name, the column and the --set
 * overrides; NULL when out of memory. */
cli_figure *sweep_plot_figure(const sweep_plot *pl, const char *config, const char *const *sets, int n_sets);

#endif
