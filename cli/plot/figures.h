/* Figures built from run results (plot.h draws them), and measured data
 * to overlay on them. Shared by `viscodea run --plot` and `viscodea paper`. */
#ifndef VISCODEA_CLI_FIGURES_H
#define VISCODEA_CLI_FIGURES_H

#include <stddef.h>

#include "plot/plot.h"
#include "viscodea/viscodea.h"

/* The history column of the schema's field name (VSC_GROUP_HISTORY:
 * "time", "voltage", "areal_strain", "film_voltage"): the result's column
 * of that field's name with its unit (vsc_result_history_column), or
 * (size_t)-1 when the history has none. */
size_t cli_history_col(const vsc_result *res, const char *name);

/* The same for a profile column (VSC_GROUP_PROFILE_COLUMN: "R", "lambda1",
 * "s1"). */
size_t cli_profile_col(const vsc_result *res, const char *name);

/* A figure title saying what was run: first_line (e.g. the INI's name),
 * then on a second line the effective --set overrides ("--set
 * geometry.shape=circular, voltage.peak=7000"; a key set twice shows its
 * last value), as many as fit about CLI_FIG_TITLE_LINE characters, then
 * "and N more". */
#define CLI_FIG_TITLE_LINE 150
void cli_fig_title(char *out, size_t n, const char *first_line, const char *const *sets, int n_sets);

/* The last component of a path, for titles and legends. */
const char *cli_base_name(const char *path);

/* Rows [*first, *last] of the history that belong to cycle c (1-based)
 * (the library's vsc_result_history_cycle_rows()):
 * time within [(c-1) T, c T]. 0, or -1 when the history does not reach
 * that cycle. */
int cli_history_cycle_rows(const vsc_result *res, double period_s, int c, size_t *first, size_t *last);

/* Adds to a panel the areal strain against time (flags: CLI_PLOT_LINE...).
 * Returns the series index, or -1 when out of memory. */
int cli_fig_strain_history(cli_figure *fig, int panel, const vsc_result *res, const char *label, int flags);

/* Adds the strain against voltage over cycle c. -1 when out of memory or
 * the cycle is not in the history. */
int cli_fig_strain_voltage(cli_figure *fig, int panel, const vsc_result *res, double period_s, int c, const char *label,
                           int flags);

/* Adds the per-cycle maximum strain against the cycle number (line and
 * markers). With mark_steady and a steady state, adds a dashed line at the
 * steady maximum in the same colour, labelled steady_label (NULL: no
 * legend entry). Returns the series index, or -1. */
int cli_fig_maxima(cli_figure *fig, int panel, const vsc_result *res, const char *label, int mark_steady,
                   const char *steady_label);

/* Measured areal strain, by the library's one rule for it
 * (vsc_table_strain_columns): a time history (x the time, s) or per-cycle
 * maxima (x the cycle number); y the areal strain, a fraction. */
typedef struct cli_measured {
  vsc_fit_data_kind kind;
  double *x;
  double *y;
  size_t n;
} cli_measured;

/* Reads a CSV file of measured data with the library's table reader
 * (vsc_table_read: the grammar, the column names and their units of
 * viscodea.h). Returns CLI_EXIT_OK, or prints the diagnostic ("FILE:LINE:
 * ...") and returns the exit status (2: cannot read, 1: malformed). The
 * caller frees with cli_measured_free(). */
int cli_measured_load(const char *path, cli_measured *m);
void cli_measured_free(cli_measured *m);

#endif /* VISCODEA_CLI_FIGURES_H */
