/* The seed paper's study (vsc_paper_*, viscodea.h), in three parts that
 * share this state: the study (paper.c: the cases and the "what it would
 * take" runs, the grids on the library's sweep), the figures' data
 * (paper_figures.c: the figure table, the CSVs of their data, fig5's
 * series) and the report (paper_report.c: report.md). Text is built in a
 * growing buffer (paper_text.c): the library writes no file.
 *
 * Cases and figures are tables: a case is a row of paper_cases (a seed
 * preset, peak and ramp, and an optional function that changes anything
 * else of its configuration, e.g. the shape), a figure a row of
 * paper_figures. Adding a comparison is adding rows and, for a new kind of
 * figure, one case in paper_figure_csv() (and in the callers' drawing);
 * the per-case table of the report lists every case by itself. Each claim
 * of the seed is a few lines of report_claims() (paper_report.c), each
 * study a function called from paper_run_studies() and reported by
 * report_studies(). Private to src/paper*.c. */
#ifndef VISCODEA_SRC_PAPER_H
#define VISCODEA_SRC_PAPER_H

#include <stddef.h>

#include "viscodea/viscodea.h"

/* ---- text ------------------------------------------------------------------ */

/* A growing NUL-terminated text; oom set once an allocation failed (then
 * every later write is dropped). */
typedef struct paper_text {
  char *p;
  size_t len, cap;
  int oom;
} paper_text;

void paper_puts(paper_text *t, const char *s);
void paper_putc(paper_text *t, char c);
void paper_printf(paper_text *t, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
/* Hands the text to the caller (*out) or frees it: VSC_OK or VSC_ENOMEM. */
int paper_text_finish(paper_text *t, char **out, vsc_error *err);

/* ---- the study's tables ------------------------------------------------------ */

/* The circular actuator (geometry.shape = circular, docs/circular.md). The
 * seed gives no geometry: the electrode disc of 10 mm radius on a ring of
 * 30 mm (prestretched state) is the project's assumption, and a ring of
 * 100 mm shows how much the answer depends on it. */
#define CIRC_ELECTRODE_M 0.010
#define CIRC_RING_M 0.030
#define CIRC_WIDE_RING_M 0.100

#define PAPER_N_CASES 11 /* rows of paper_cases */
typedef struct paper_case {
  vsc_paper_case pub;              /* what vsc_paper_case_info() gives */
  void (*adjust)(vsc_config *cfg); /* anything else that differs from the seed preset; NULL: nothing */
} paper_case;
extern const paper_case paper_cases[PAPER_N_CASES];

#define PAPER_N_FIGURES 7 /* rows of paper_figures */
extern const vsc_paper_figure paper_figures[PAPER_N_FIGURES];

/* The seed's measured shifts (its Fig. 3(b), 3(c)), by ramp rate. */
extern const double paper_ramps_V_per_s[3];
extern const double paper_seed_cg_shift[3];
extern const double paper_seed_hg_shift_band[2];

/* "What it would take" grids (carbon grease, 4 kV, shift at each ramp):
 * the relaxation times and prestretches swept. */
#define PAPER_N_TAU 7
#define PAPER_N_LP 5
extern const double paper_sweep_tau_s[PAPER_N_TAU];
extern const double paper_sweep_prestretch[PAPER_N_LP];

/* A published multi-branch VHB model (paper_report.c, fig5): Wang et al.'s
 * VHB 4910 (2016) as Stewart & Anand's FEniCS example DV06 uses it, an
 * Arruda-Boyce spring and three finite-linear branches
 * (examples/vhb4910-wang2016.ini), on the seed's 4 kV triangle and 1 mm
 * film, 30 cycles: at its own prestretch and at the seed's assumed one,
 * carbon grease and the seed's hydrogel, at the three ramp rates; and the
 * seed's model with one slow finite-linear branch of PAPER_SLOW_MU_PA at
 * two times (what a shift that falls with the ramp rate would take). */
#define PAPER_N_PUB_LP 2
extern const double paper_pub_prestretch[PAPER_N_PUB_LP];
#define PAPER_N_SLOW 2
extern const double paper_slow_tau_s[PAPER_N_SLOW];
#define PAPER_SLOW_MU_PA 10e3

/* Wang et al.'s set on the seed's drive: examples/vhb4910-wang2016.ini,
 * and the seed's hydrogel spring for its electrode (a thickness of 0
 * leaves it out). VSC_OK or the key's error. */
int paper_config_wang2016(vsc_config *cfg, vsc_error *err);

/* The 30-cycle shifts (cycle-30 max - first max) and the shifts (steady
 * - first) of three sweep rows (the three ramp rates); NaN where a run
 * failed or ended at an instability. */
void paper_row_shifts(const vsc_sweep_row row[3], double s30[3], double shift[3]);

/* ---- state ---------------------------------------------------------------- */

/* Each case runs twice, as `viscodea run` would (vsc_paper_case_history()). */
typedef struct case_run {
  vsc_config cfg;
  vsc_result *res;
  vsc_result *hist;
  int status;
} case_run;

/* The bisections, in vsc_paper_bisection_of() order. */
enum { BIS_MU_HALF, BIS_MU_35, BIS_H2_HALF, BIS_H2_35, PAPER_N_BISECTIONS };
/* The grids, in vsc_paper_grid_info() order. */
enum { GRID_TAU, GRID_LP, GRID_PUB, GRID_SLOW, PAPER_N_GRIDS };

struct vsc_paper {
  case_run run[PAPER_N_CASES];
  double target_half; /* half the carbon-grease 4 kV steady max */
  double target_35;   /* carbon-grease 3.5 kV steady max */
  vsc_paper_bisection bis[PAPER_N_BISECTIONS];
  /* the grids, one case of the library's sweep each (one cycle, its
   * summary: first-cycle and steady maximum, shift, instability) */
  vsc_sweep_row tau[PAPER_N_TAU][3];
  vsc_sweep_row lp[PAPER_N_LP][3];
  /* the published model, 30 cycles: prestretch x electrode (carbon
   * grease, hydrogel) x ramp; the seed's with a slow branch: its tau x ramp */
  vsc_sweep_row pub[PAPER_N_PUB_LP][2][3];
  vsc_sweep_row slow[PAPER_N_SLOW][3];
  int n_runs; /* every vsc_run of the study */
  /* progress */
  vsc_paper_options opt;
  int step, n_steps, stopped;
};

/* The case named id (and its index), or NULL. */
const paper_case *paper_find_case(const char *id, int *index);
/* Its result as `run --json` has it, or with its history. */
const vsc_result *paper_result_of(const vsc_paper *p, const char *id);
const vsc_result *paper_history_of(const vsc_paper *p, const char *id);
/* The steady maximum and residual strain; NaN without a steady state. */
double paper_steady_max(const vsc_result *r);
double paper_steady_residual(const vsc_result *r);

/* report.md into t. */
void paper_write_report(paper_text *t, const vsc_paper *p);

#endif /* VISCODEA_SRC_PAPER_H */
