/* `viscodea paper`: the seed paper's study, in three parts that share
 * this state: the study (study.c: the cases and the "what it would take"
 * runs, the grids on the library's sweep), the figures (figures.c: the
 * figures and the CSVs of their data) and the report (report.c:
 * report.md). cmd_paper.c is the command: its options, the output
 * directory and the files. Private to cli/paper/.
 *
 * Cases and figures are tables: a case is a row of paper_cases (a seed
 * preset, peak and ramp, and an optional function that changes anything
 * else of its configuration, e.g. the shape), a figure a row of
 * paper_figures. Adding a comparison (e.g. homogeneous against circular)
 * is adding rows and, for a new kind of figure, one case in
 * paper_build_figure() and paper_write_figure_csv(); the per-case table of
 * the report lists every case by itself. Each claim of the seed is a few
 * lines of report_claims() (report.c), each study a function called from
 * paper_run_studies() and reported by report_studies(). */
#ifndef VISCODEA_CLI_PAPER_H
#define VISCODEA_CLI_PAPER_H

#include <stddef.h>
#include <stdio.h>

#include "plot/plot.h"
#include "viscodea/viscodea.h"

/* ---- the study's tables (study.c, figures.c) --------------------------- */

typedef struct paper_case {
  const char *id;        /* names it in the tables and the CSVs */
  const char *electrode; /* "hydrogel" or "carbon grease" */
  vsc_seed_case seed;
  double peak_V;
  double ramp_V_per_s;
  void (*adjust)(vsc_config *cfg); /* anything else that differs from the seed preset; NULL: nothing */
} paper_case;

/* The circular actuator (geometry.shape = circular, docs/circular.md). The
 * seed gives no geometry: the electrode disc of 10 mm radius on a ring of
 * 30 mm (prestretched state) is the project's assumption, and a ring of
 * 100 mm shows how much the answer depends on it. */
#define CIRC_ELECTRODE_M 0.010
#define CIRC_RING_M 0.030
#define CIRC_WIDE_RING_M 0.100

#define PAPER_N_CASES 11 /* rows of paper_cases */
extern const paper_case paper_cases[PAPER_N_CASES];

typedef enum fig_kind {
  FIG_STRAIN_VOLTAGE, /* strain against voltage over the listed cycles of one case */
  FIG_STRAIN_TIME,    /* strain against time over the whole run of one case */
  FIG_MAXIMA          /* per-cycle maximum strain against cycle number, one series per case */
} fig_kind;

#define FIG_MAX_CASES 4
typedef struct paper_figure {
  const char *name;  /* file stem: NAME.png, NAME.svg, NAME.csv */
  const char *title; /* drawn above the axes */
  const char *what;  /* one sentence for the report */
  fig_kind kind;
  const char *case_ids[FIG_MAX_CASES]; /* NULL-terminated */
  int cycles[4];                       /* FIG_STRAIN_VOLTAGE: the cycles, 0-terminated */
} paper_figure;

#define PAPER_N_FIGURES 6 /* rows of paper_figures */
extern const paper_figure paper_figures[PAPER_N_FIGURES];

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

/* ---- state ---------------------------------------------------------------- */

/* Each case runs twice, as `viscodea run` would: res exactly as
 * `viscodea run PRESET --json` (no history), for the report's numbers;
 * hist exactly as `viscodea run PRESET --json -o FILE`, for the figures
 * and their CSVs. Recording a history stops the integrator at every sample
 * time, which moves the results within the solver's tolerance (~1e-9), so
 * one run cannot match both bit for bit. */
typedef struct case_run {
  vsc_config cfg;
  vsc_result *res;
  vsc_result *hist;
  int status;
} case_run;

/* A parameter found by bisection; NaN when no bracket was found. */
typedef struct bisection {
  double value;
  double achieved; /* steady max strain at value */
  int runs;
  char note[160];
} bisection;

typedef struct paper {
  const char *dir;
  case_run run[PAPER_N_CASES];
  double target_half; /* half the carbon-grease 4 kV steady max */
  double target_35;   /* carbon-grease 3.5 kV steady max */
  bisection mu_half, mu_35, h2_half, h2_35;
  /* the grids, one case of the library's sweep each (one cycle, its
   * summary: first-cycle and steady maximum, shift, instability) */
  vsc_sweep_row tau[PAPER_N_TAU][3];
  vsc_sweep_row lp[PAPER_N_LP][3];
  int n_runs;         /* every vsc_run of the command */
  double cases_s;     /* wall time of the seed's cases */
  double compute_s;   /* wall time of every run (cases and studies) */
  double plot_s;      /* wall time of building and writing the outputs */
  double cases_cpu_s, compute_cpu_s, plot_cpu_s; /* the same in processor time */
  int progress;       /* stderr is a terminal */
  int progress_k, progress_n;
} paper;

/* ---- study.c ------------------------------------------------------------ */

/* A progress line on stderr when it is a terminal; and its end. */
void paper_progress(paper *p, const char *what);
void paper_progress_done(const paper *p);

/* The case named id (and its index), or NULL. */
const paper_case *paper_find_case(const char *id, int *index);
/* Its result as `run --json` has it, or with its history. */
const vsc_result *paper_result_of(const paper *p, const char *id);
const vsc_result *paper_history_of(const paper *p, const char *id);
/* The steady maximum and residual strain; NaN without a steady state. */
double paper_steady_max(const vsc_result *r);
double paper_steady_residual(const vsc_result *r);

/* Runs every case (twice: without and with a history). CLI_EXIT_OK, or
 * the exit status with msg saying which case failed. */
int paper_run_cases(paper *p, char *msg, size_t n);
/* The "what it would take" studies: bisections and grids. */
void paper_run_studies(paper *p);

/* ---- figures.c ------------------------------------------------------------ */

/* Figure f of the study; NULL when out of memory. */
cli_figure *paper_build_figure(const paper *p, const paper_figure *f);

/* The CSV of a figure's plotted data: a cli_write_fn with ctx a fig_csv. */
typedef struct fig_csv {
  const paper *p;
  const paper_figure *f;
} fig_csv;
int paper_write_figure_csv(FILE *fp, const void *ctx);

/* ---- report.c --------------------------------------------------------------- */

/* report.md: a cli_write_fn with ctx the paper. */
int paper_write_report(FILE *fp, const void *ctx);

#endif /* VISCODEA_CLI_PAPER_H */
