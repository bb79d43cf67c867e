/* Publication-grade line plots with PLplot (cairo drivers), for every
 * command that draws: a figure is one to six panels stacked vertically,
 * each with axis labels, any number of series and a legend, or a heat map
 * with its colour bar.
 *
 * Usage:
 *   cli_figure *fig = cli_figure_new(1);
 *   cli_panel_labels(fig, 0, "Title", "Voltage [V]", "Areal strain [-]");
 *   int s = cli_panel_series(fig, 0, "cycle 1", x, y, n, CLI_PLOT_LINE);
 *   cli_panel_hline(fig, 0, 0.36, "steady state", s);   // dashed, colour of s
 *   char msg[CLI_MSG_MAX];
 *   int rc = cli_figure_save(fig, "out.png", msg, sizeof msg);  // or .svg, .pdf
 *   cli_figure_free(fig);
 *
 * Style, fixed so that every figure of the project looks the same: white
 * background, black axes with a light grey grid, DejaVu Sans (cairo's
 * default sans font), a colour-blind-safe palette (Okabe-Ito) of
 * distinct luminance, and for series k a marker shape and a line style of
 * its own, so that the series stay distinct when printed in grey. A line
 * drawn with markers carries one at every point up to 40 points, else
 * about a dozen along it, offset from series to series.
 *
 * Output format by the file's extension (case-insensitive): .png
 * (pngcairo, CLI_PLOT_PNG_WIDTH x CLI_PLOT_PNG_HEIGHT pixels), .svg
 * (svgcairo) and .pdf (pdfcairo), both CLI_PLOT_VECTOR_WIDTH x
 * CLI_PLOT_VECTOR_HEIGHT points. Text has the same size relative to the
 * width in every format. Files are written atomically (atomic_file.h):
 * cli_figure_save() for one file, or cli_plot_write() as one of several
 * cli_output of a command.
 *
 * Text: PLplot treats '#' as an escape character; labels given here are
 * drawn literally ('#' is escaped for you). UTF-8 is fine (e.g. "λ"). A
 * title may have a second line after a '\n' (smaller: what was run).
 *
 * Layout: tick labels are written by the helper (no "(x10^-1)" floating
 * in a corner: a power of ten goes into the axis label), the margin left
 * of the axes grows with the longest y tick label so that none is cut,
 * and an automatically placed legend goes where it hides no data (the y
 * range grows to make room when there is no such place).
 *
 * Ownership: the figure copies every label and data array it is given; the
 * caller frees the figure with cli_figure_free(). PLplot itself is not
 * thread-safe: draw from one thread. */
#ifndef VISCODEA_CLI_PLOT_H
#define VISCODEA_CLI_PLOT_H

#include <stddef.h>
#include <stdio.h>

#define CLI_PLOT_MAX_PANELS 6
#define CLI_PLOT_PNG_WIDTH 1200
#define CLI_PLOT_PNG_HEIGHT 900
#define CLI_PLOT_VECTOR_WIDTH 640  /* points, 1/72 in */
#define CLI_PLOT_VECTOR_HEIGHT 480 /* points */
/* Each panel beyond the first adds half the one-panel height (PNG and
 * vector alike): a two-panel PNG is 1200 x 1350. A panel of height weight
 * w (cli_panel_height) counts as w panels, and each title line after a
 * panel's first adds 4 % of the one-panel height: one panel with a
 * two-line title is 1200 x 936. */

/* Series flags (or them). */
enum cli_plot_flags {
  CLI_PLOT_LINE = 1,   /* a line through the points (a non-finite y breaks it) */
  CLI_PLOT_MARKERS = 2 /* markers: at every point without CLI_PLOT_LINE (measured data: smaller
                        * when there are many), else every few points along the line */
};

/* Where the legend goes. */
typedef enum cli_legend_pos {
  CLI_LEGEND_AUTO = 0, /* the corner or side where the legend hides the fewest data points */
  CLI_LEGEND_TOP_LEFT,
  CLI_LEGEND_TOP_RIGHT,
  CLI_LEGEND_BOTTOM_LEFT,
  CLI_LEGEND_BOTTOM_RIGHT,
  CLI_LEGEND_NONE,
  CLI_LEGEND_OUTSIDE /* right of the axes (narrower axes); AUTO goes there when every place inside hides data */
} cli_legend_pos;

typedef struct cli_figure cli_figure;

/* A figure of n_panels (1 .. CLI_PLOT_MAX_PANELS) stacked vertically;
 * NULL when out of memory or n_panels is out of range. */
cli_figure *cli_figure_new(int n_panels);
void cli_figure_free(cli_figure *fig);

/* Title (may be NULL or "") and axis labels of a panel: a label names the
 * quantity and its unit, "Time [s]". 0, or -1 when out of memory. */
int cli_panel_labels(cli_figure *fig, int panel, const char *title, const char *xlabel, const char *ylabel);

/* Adds a series of n points (x[i], y[i]); label NULL keeps it out of the
 * legend. Returns the series' index in the panel (its style), or -1 when
 * out of memory. */
int cli_panel_series(cli_figure *fig, int panel, const char *label, const double *x, const double *y, size_t n,
                     int flags);

/* A dashed horizontal line across the panel at y, in the colour of
 * series like_series (-1: black); label NULL keeps it out of the legend.
 * y NaN draws nothing but adds the legend entry (one "dashed: steady
 * state" entry for several lines). 0, or -1 when out of memory. */
int cli_panel_hline(cli_figure *fig, int panel, double y, const char *label, int like_series);

/* A vertical bracket at x from y0 to y1 (e.g. a shift between two levels),
 * in the colour of series like_series (-1: black); no legend entry.
 * 0, or -1 when out of memory. */
int cli_panel_bracket(cli_figure *fig, int panel, double x, double y0, double y1, int like_series);

/* Special markers, drawn in black (or the colour of a series) above the
 * data and shown in the legend by their glyph. */
typedef enum cli_mark_shape {
  CLI_MARK_CROSS = 0, /* ✕: where a run ended at an instability */
  CLI_MARK_FAILED,    /* ⊘: a case that failed (no value) */
  CLI_MARK_EMPTY      /* ▽ (open): a case that ran but has no value of the quantity */
} cli_mark_shape;

/* Adds n special markers at (x[i], y[i]); a non-finite y puts the marker
 * on the bottom edge of the axes (a case that has no value there). label
 * NULL: no legend entry. like_series: the colour (-1: black).
 * 0, or -1 when out of memory. */
int cli_panel_marks(cli_figure *fig, int panel, const char *label, const double *x, const double *y, size_t n,
                    cli_mark_shape shape, int like_series);

/* A dotted vertical line across the panel at x (e.g. the time of an
 * event), black; no legend entry. 0, or -1 when out of memory. */
int cli_panel_vline(cli_figure *fig, int panel, double x);

/* A heat map: nx x ny cells, cell (i, j) centred at (x[i], y[j]) (each
 * array strictly increasing) and coloured by z[j * nx + i] on a
 * colour-blind-safe sequential scale (viridis), with a colour bar at the
 * right labelled zlabel. A non-finite z leaves its cell white (mark it
 * with cli_panel_marks). One heat map per panel; series added to the
 * panel are drawn over it. 0, or -1 when out of memory or the grid is
 * empty. */
int cli_panel_heatmap(cli_figure *fig, int panel, const double *x, size_t nx, const double *y, size_t ny,
                      const double *z, const char *zlabel);

/* Fixes an axis range (default: the data's range plus a margin). */
void cli_panel_xrange(cli_figure *fig, int panel, double lo, double hi);
void cli_panel_yrange(cli_figure *fig, int panel, double lo, double hi);
/* The y range spans at least span (centred on the data): variations far
 * below a quantity's size, e.g. at the solver's accuracy, stay flat
 * instead of filling the panel. */
void cli_panel_yspan_min(cli_figure *fig, int panel, double span);
void cli_panel_legend(cli_figure *fig, int panel, cli_legend_pos pos);

/* Ticks on the x axis at whole numbers only (a cycle number, a count). */
void cli_panel_xinteger(cli_figure *fig, int panel);

/* Categories instead of numbers on an axis ('x' or 'y'): ticks at
 * 0, 1, ..., n - 1 labelled names[i]. 0, or -1 when out of memory. */
int cli_panel_axis_names(cli_figure *fig, int panel, char axis, const char *const *names, size_t n);

/* Relative height of a panel (default 1; e.g. 0.6 for a narrow strip). */
void cli_panel_height(cli_figure *fig, int panel, double weight);

/* CLI_EXIT_OK when path ends in .png, .svg or .pdf and the PLplot driver
 * for it is installed; CLI_EXIT_USAGE (unknown extension) or CLI_EXIT_IO
 * (driver missing) with msg saying why. Call it before the work. */
int cli_plot_check_format(const char *path, char *msg, size_t n);

/* A figure and the file it goes to, as the ctx of cli_plot_write. */
typedef struct cli_plot_file {
  const cli_figure *figure;
  const char *path; /* its extension picks the format */
} cli_plot_file;

/* A cli_write_fn (atomic_file.h): renders the figure of a cli_plot_file
 * into fp. Returns 0, or -1 (the reason on stderr). */
int cli_plot_write(FILE *fp, const void *plot_file);

/* Checks the format and writes one figure atomically. CLI_EXIT_OK, or the
 * exit status with msg naming the file and the reason. */
int cli_figure_save(const cli_figure *fig, const char *path, char *msg, size_t n);

#endif /* VISCODEA_CLI_PLOT_H */
