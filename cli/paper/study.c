/* The study of `viscodea paper` (paper.h): the seed's cases, each run as
 * `viscodea run` runs it, and the "what it would take" studies: bisections
 * on one parameter, and grids run by the library's sweep (vsc_sweep_*). */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "cli.h"
#include "paper/paper.h"

static void circular_ring30(vsc_config *cfg) {
  cfg->geometry.shape = VSC_SHAPE_CIRCULAR;
  cfg->geometry.electrode_radius_m = CIRC_ELECTRODE_M;
  cfg->geometry.ring_radius_m = CIRC_RING_M;
}
static void circular_ring100(vsc_config *cfg) {
  circular_ring30(cfg);
  cfg->geometry.ring_radius_m = CIRC_WIDE_RING_M;
}

/* The seed's seven cases (Fig. 2 is the first, Fig. 3 all of them), then
 * the circular boundary-value problem on the same parameters. */
const paper_case paper_cases[PAPER_N_CASES] = {
    {"hydrogel-4kV-250", "hydrogel", VSC_SEED_HYDROGEL, 4000.0, 250.0, NULL},
    {"hydrogel-4kV-500", "hydrogel", VSC_SEED_HYDROGEL, 4000.0, 500.0, NULL},
    {"hydrogel-4kV-1000", "hydrogel", VSC_SEED_HYDROGEL, 4000.0, 1000.0, NULL},
    {"carbon-grease-4kV-250", "carbon grease", VSC_SEED_CARBON_GREASE, 4000.0, 250.0, NULL},
    {"carbon-grease-4kV-500", "carbon grease", VSC_SEED_CARBON_GREASE, 4000.0, 500.0, NULL},
    {"carbon-grease-4kV-1000", "carbon grease", VSC_SEED_CARBON_GREASE, 4000.0, 1000.0, NULL},
    {"carbon-grease-3.5kV-250", "carbon grease", VSC_SEED_CARBON_GREASE, 3500.0, 250.0, NULL},
    {"circular-carbon-grease-3.5kV-250", "carbon grease", VSC_SEED_CARBON_GREASE, 3500.0, 250.0, circular_ring30},
    {"circular-carbon-grease-4kV-250", "carbon grease", VSC_SEED_CARBON_GREASE, 4000.0, 250.0, circular_ring30},
    {"circular-hydrogel-4kV-250", "hydrogel", VSC_SEED_HYDROGEL, 4000.0, 250.0, circular_ring30},
    {"circular-ring100-carbon-grease-4kV-250", "carbon grease", VSC_SEED_CARBON_GREASE, 4000.0, 250.0,
     circular_ring100},
};

const double paper_ramps_V_per_s[3] = {250.0, 500.0, 1000.0};
const double paper_seed_cg_shift[3] = {0.26, 0.17, 0.15};
const double paper_seed_hg_shift_band[2] = {0.06, 0.07};
const double paper_sweep_tau_s[PAPER_N_TAU] = {25.0, 50.0, 100.0, 200.0, 400.0, 800.0, 1600.0};
const double paper_sweep_prestretch[PAPER_N_LP] = {2.5, 3.0, 3.5, 4.0, 5.0};

void paper_progress(paper *p, const char *what) {
  p->progress_k++;
  if (p->progress) {
    fprintf(stderr, "\rviscodea paper: case %d of %d: %-48.48s", p->progress_k, p->progress_n, what);
    fflush(stderr);
  }
}

void paper_progress_done(const paper *p) {
  if (p->progress) {
    fprintf(stderr, "\r%-100s\r", "");
    fflush(stderr);
  }
}

const paper_case *paper_find_case(const char *id, int *index) {
  for (int i = 0; i < PAPER_N_CASES; i++) {
    if (strcmp(paper_cases[i].id, id) == 0) {
      if (index) {
        *index = i;
      }
      return &paper_cases[i];
    }
  }
  return NULL;
}

const vsc_result *paper_result_of(const paper *p, const char *id) {
  int i = -1;
  return paper_find_case(id, &i) ? p->run[i].res : NULL;
}

const vsc_result *paper_history_of(const paper *p, const char *id) {
  int i = -1;
  return paper_find_case(id, &i) ? p->run[i].hist : NULL;
}

static void case_config(const paper_case *c, vsc_config *cfg) {
  vsc_config_init_seed(cfg, c->seed);
  cfg->voltage.peak_V = c->peak_V;
  cfg->voltage.ramp_V_per_s = c->ramp_V_per_s;
  if (c->adjust != NULL) {
    c->adjust(cfg);
  }
}

double paper_steady_max(const vsc_result *r) {
  const vsc_steady *st = vsc_result_steady(r);
  return (r && st->found) ? st->max_strain : NAN;
}

double paper_steady_residual(const vsc_result *r) {
  const vsc_steady *st = vsc_result_steady(r);
  return (r && st->found) ? st->residual_strain : NAN;
}

/* ---- running --------------------------------------------------------------- */

int paper_run_cases(paper *p, char *msg, size_t n) {
  /* the options of `viscodea run` (cmd_run.c): energy accounted */
  vsc_run_options opt;
  vsc_run_options_default(&opt);
  opt.compute_energy = 1;
  for (int i = 0; i < PAPER_N_CASES; i++) {
    paper_progress(p, paper_cases[i].id);
    case_config(&paper_cases[i], &p->run[i].cfg);
    vsc_error err;
    memset(&err, 0, sizeof err);
    opt.record_history = 0;
    p->run[i].status = vsc_run(&p->run[i].cfg, &opt, &p->run[i].res, &err);
    p->n_runs++;
    if (p->run[i].status >= 0) {
      opt.record_history = 1;
      p->run[i].status = vsc_run(&p->run[i].cfg, &opt, &p->run[i].hist, &err);
      p->n_runs++;
    }
    if (p->run[i].status < 0) {
      cli_msgf(msg, n, "paper: case %s failed: %s: %s", paper_cases[i].id, vsc_status_string(p->run[i].status),
               err.message);
      return CLI_EXIT_NUMERIC;
    }
  }
  return CLI_EXIT_OK;
}

/* The steady max strain of one study run, NaN when it failed or found no
 * steady state: only the first cycle and the steady state are needed, so
 * one cycle is simulated (the steady state is the limit cycle found by a
 * root find on the cycle map, not the end of a long run). */
static double study_steady(paper *p, const vsc_config *base) {
  vsc_config cfg = *base;
  cfg.voltage.cycles = 1;
  vsc_run_options opt;
  vsc_run_options_default(&opt);
  opt.record_history = 0;
  vsc_result *res = NULL;
  vsc_error err;
  memset(&err, 0, sizeof err);
  const int status = vsc_run(&cfg, &opt, &res, &err);
  p->n_runs++;
  const double steady = status >= 0 ? paper_steady_max(res) : NAN;
  vsc_result_free(res);
  return steady;
}

/* A grid of the study: key over n values against the three ramp rates,
 * on the carbon-grease preset cut to one cycle (as study_steady), as one
 * sweep of the library: out[i][r] is value i at ramp r. A grid that cannot
 * be set up has every row failed with the reason. */
static void grid(paper *p, const char *key, const double *values, int n, vsc_sweep_row (*out)[3]) {
  vsc_config base;
  vsc_config_init_seed(&base, VSC_SEED_CARBON_GREASE);
  base.voltage.cycles = 1;
  char text[16][32], ramps[3][32];
  const char *v[16], *rv[3];
  for (int i = 0; i < n && i < 16; i++) {
    cli_format_double(text[i], sizeof text[i], values[i]);
    v[i] = text[i];
  }
  for (int r = 0; r < 3; r++) {
    cli_format_double(ramps[r], sizeof ramps[r], paper_ramps_V_per_s[r]);
    rv[r] = ramps[r];
  }
  vsc_sweep *sw = NULL;
  vsc_error err;
  memset(&err, 0, sizeof err);
  int rc = vsc_sweep_new(&base, &sw, &err);
  rc = rc == VSC_OK ? vsc_sweep_add_values(sw, key, v, n, &err) : rc;
  rc = rc == VSC_OK ? vsc_sweep_add_values(sw, "voltage.ramp", rv, 3, &err) : rc;
  rc = rc == VSC_OK ? vsc_sweep_run(sw, NULL, 0, 1, 3L * n, &out[0][0], &err) : rc;
  if (rc != VSC_OK) {
    memset(out, 0, (size_t)n * sizeof *out);
    for (int i = 0; i < n; i++) {
      for (int r = 0; r < 3; r++) {
        out[i][r].status = rc;
        snprintf(out[i][r].error, sizeof out[i][r].error, "%.*s", (int)sizeof out[i][r].error - 1, err.message);
      }
    }
  }
  p->n_runs += 3 * n;
  vsc_sweep_free(sw);
}

typedef enum bisect_param { BISECT_ELECTRODE_MU, BISECT_ELECTRODE_THICKNESS } bisect_param;

static void set_param(vsc_config *cfg, bisect_param which, double v) {
  if (which == BISECT_ELECTRODE_MU) {
    cfg->electrode.mu_Pa = v;
  } else {
    cfg->electrode_thickness_m = v;
  }
}

/* The value of the parameter (which increases the stiffness, so lowers the
 * steady max strain) at which the hydrogel case's steady max strain equals
 * target: a geometric bracket from the seed's value upward, then bisection
 * in log space to a relative width of 1e-3. */
static void bisect(paper *p, bisect_param which, double target, bisection *b) {
  vsc_config cfg;
  vsc_config_init_seed(&cfg, VSC_SEED_HYDROGEL);
  double lo = which == BISECT_ELECTRODE_MU ? cfg.electrode.mu_Pa : cfg.electrode_thickness_m;
  const double limit = lo * 1e6;
  double hi = lo;
  b->value = NAN;
  b->achieved = NAN;
  b->runs = 0;
  b->note[0] = '\0';
  double at_hi = NAN;
  for (;;) {
    set_param(&cfg, which, hi);
    at_hi = study_steady(p, &cfg);
    b->runs++;
    if (!isfinite(at_hi)) {
      snprintf(b->note, sizeof b->note, "no steady state at %g", hi);
      return;
    }
    if (at_hi <= target) {
      break;
    }
    lo = hi;
    hi *= 4.0;
    if (hi > limit) {
      snprintf(b->note, sizeof b->note, "not reached below %g", limit);
      return;
    }
  }
  double achieved = at_hi;
  while (hi / lo > 1.0 + 1e-3) {
    const double mid = sqrt(lo * hi);
    set_param(&cfg, which, mid);
    const double steady = study_steady(p, &cfg);
    b->runs++;
    if (!isfinite(steady)) {
      snprintf(b->note, sizeof b->note, "no steady state at %g", mid);
      return;
    }
    if (steady > target) {
      lo = mid;
    } else {
      hi = mid;
      achieved = steady;
    }
  }
  b->value = hi;
  b->achieved = achieved;
}

void paper_run_studies(paper *p) {
  p->target_half = 0.5 * paper_steady_max(paper_result_of(p, "carbon-grease-4kV-250"));
  p->target_35 = paper_steady_max(paper_result_of(p, "carbon-grease-3.5kV-250"));
  paper_progress(p, "what it would take: hydrogel modulus");
  bisect(p, BISECT_ELECTRODE_MU, p->target_half, &p->mu_half);
  bisect(p, BISECT_ELECTRODE_MU, p->target_35, &p->mu_35);
  paper_progress(p, "what it would take: hydrogel thickness");
  bisect(p, BISECT_ELECTRODE_THICKNESS, p->target_half, &p->h2_half);
  bisect(p, BISECT_ELECTRODE_THICKNESS, p->target_35, &p->h2_35);
  paper_progress(p, "what it would take: relaxation time");
  grid(p, "branch.beta.tau", paper_sweep_tau_s, PAPER_N_TAU, p->tau);
  paper_progress(p, "what it would take: prestretch");
  grid(p, "elastomer.prestretch", paper_sweep_prestretch, PAPER_N_LP, p->lp);
}
