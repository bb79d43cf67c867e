/* The study of the seed paper (vsc_paper_*, viscodea.h; paper.h): the
 * seed's cases, each run as `viscodea run` runs it, and the "what it would
 * take" studies: bisections on one parameter, and grids run by the
 * library's sweep (vsc_sweep_*). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "paper.h"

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
    {{"hydrogel-4kV-250", "hydrogel", VSC_SEED_HYDROGEL, 4000.0, 250.0, 0}, NULL},
    {{"hydrogel-4kV-500", "hydrogel", VSC_SEED_HYDROGEL, 4000.0, 500.0, 0}, NULL},
    {{"hydrogel-4kV-1000", "hydrogel", VSC_SEED_HYDROGEL, 4000.0, 1000.0, 0}, NULL},
    {{"carbon-grease-4kV-250", "carbon grease", VSC_SEED_CARBON_GREASE, 4000.0, 250.0, 0}, NULL},
    {{"carbon-grease-4kV-500", "carbon grease", VSC_SEED_CARBON_GREASE, 4000.0, 500.0, 0}, NULL},
    {{"carbon-grease-4kV-1000", "carbon grease", VSC_SEED_CARBON_GREASE, 4000.0, 1000.0, 0}, NULL},
    {{"carbon-grease-3.5kV-250", "carbon grease", VSC_SEED_CARBON_GREASE, 3500.0, 250.0, 0}, NULL},
    {{"circular-carbon-grease-3.5kV-250", "carbon grease", VSC_SEED_CARBON_GREASE, 3500.0, 250.0, 1}, circular_ring30},
    {{"circular-carbon-grease-4kV-250", "carbon grease", VSC_SEED_CARBON_GREASE, 4000.0, 250.0, 1}, circular_ring30},
    {{"circular-hydrogel-4kV-250", "hydrogel", VSC_SEED_HYDROGEL, 4000.0, 250.0, 1}, circular_ring30},
    {{"circular-ring100-carbon-grease-4kV-250", "carbon grease", VSC_SEED_CARBON_GREASE, 4000.0, 250.0, 1},
     circular_ring100},
};

const double paper_ramps_V_per_s[3] = {250.0, 500.0, 1000.0};
const double paper_seed_cg_shift[3] = {0.26, 0.17, 0.15};
const double paper_seed_hg_shift_band[2] = {0.06, 0.07};
const double paper_sweep_tau_s[PAPER_N_TAU] = {25.0, 50.0, 100.0, 200.0, 400.0, 800.0, 1600.0};
const double paper_sweep_prestretch[PAPER_N_LP] = {2.5, 3.0, 3.5, 4.0, 5.0};
const double paper_pub_prestretch[PAPER_N_PUB_LP] = {4.0, 3.0};
const double paper_slow_tau_s[PAPER_N_SLOW] = {500.0, 2000.0};
static const double pub_electrode_m[2] = {0.0, 0.5e-3}; /* carbon grease, the seed's hydrogel */

static const vsc_paper_grid grids[PAPER_N_GRIDS] = {
    {"relaxation_time",
     "carbon grease, 4 kV, one cycle: the Maxwell branch's relaxation time against the ramp rate",
     2,
     {"branch.beta.tau", "voltage.ramp", NULL},
     {PAPER_N_TAU, 3, 0},
     {paper_sweep_tau_s, paper_ramps_V_per_s, NULL}},
    {"prestretch",
     "carbon grease, 4 kV, one cycle: the prestretch against the ramp rate",
     2,
     {"elastomer.prestretch", "voltage.ramp", NULL},
     {PAPER_N_LP, 3, 0},
     {paper_sweep_prestretch, paper_ramps_V_per_s, NULL}},
    {"wang2016",
     "Wang et al.'s three-branch VHB model (examples/vhb4910-wang2016.ini), 4 kV, 30 cycles: prestretch, "
     "electrode thickness (0: carbon grease; the seed's hydrogel) and ramp rate",
     3,
     {"elastomer.prestretch", "electrode.thickness", "voltage.ramp"},
     {PAPER_N_PUB_LP, 2, 3},
     {paper_pub_prestretch, pub_electrode_m, paper_ramps_V_per_s}},
    {"slow_branch",
     "the seed's carbon grease, 4 kV, 30 cycles, with a slow finite-linear branch of 10 kPa: its relaxation "
     "time against the ramp rate",
     2,
     {"branch.slow.tau", "voltage.ramp", NULL},
     {PAPER_N_SLOW, 3, 0},
     {paper_slow_tau_s, paper_ramps_V_per_s, NULL}},
};

/* examples/vhb4910-wang2016.ini, its text embedded at build time
 * (CMakeLists.txt): the file is the one source of these keys */
#include "paper_wang2016_ini.h"

int paper_config_wang2016(vsc_config *cfg, vsc_error *err) {
  vsc_ini *ini = NULL;
  int rc = vsc_ini_parse(paper_wang2016_ini, sizeof paper_wang2016_ini - 1, "examples/vhb4910-wang2016.ini", NULL, &ini,
                         err);
  rc = rc == VSC_OK ? vsc_ini_config(ini, cfg, 0, err) : rc;
  vsc_ini_free(ini);
  if (rc != VSC_OK) {
    return rc;
  }
  vsc_config hg;
  vsc_config_init_seed(&hg, VSC_SEED_HYDROGEL);
  cfg->electrode = hg.electrode; /* the seed's hydrogel, for the rows that have its thickness */
  return vsc_config_validate(cfg, err);
}

void paper_row_shifts(const vsc_sweep_row row[3], double s30[3], double shift[3]) {
  for (int r = 0; r < 3; r++) {
    const int ok = row[r].status >= 0 && !row[r].instability.occurred;
    s30[r] = ok ? row[r].summary.last_max_strain - row[r].summary.first_max_strain : NAN;
    shift[r] = ok ? row[r].summary.shift : NAN;
  }
}

/* The next step starts: the callback, which may stop the study. */
static void progress(vsc_paper *p, const char *what) {
  if (p->opt.progress != NULL && !p->stopped && p->opt.progress(p->step, p->n_steps, what, p->opt.user) != 0) {
    p->stopped = 1;
  }
  p->step++;
}

const paper_case *paper_find_case(const char *id, int *index) {
  for (int i = 0; i < PAPER_N_CASES; i++) {
    if (strcmp(paper_cases[i].pub.id, id) == 0) {
      if (index) {
        *index = i;
      }
      return &paper_cases[i];
    }
  }
  return NULL;
}

const vsc_result *paper_result_of(const vsc_paper *p, const char *id) {
  int i = -1;
  return paper_find_case(id, &i) ? p->run[i].res : NULL;
}

const vsc_result *paper_history_of(const vsc_paper *p, const char *id) {
  int i = -1;
  return paper_find_case(id, &i) ? p->run[i].hist : NULL;
}

static void case_config(const paper_case *c, vsc_config *cfg) {
  vsc_config_init_seed(cfg, (vsc_seed_case)c->pub.seed);
  cfg->voltage.peak_V = c->pub.peak_V;
  cfg->voltage.ramp_V_per_s = c->pub.ramp_V_per_s;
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

/* Every case, twice: without and with a history. VSC_OK, or the failing
 * case's status (err says which). */
static int run_cases(vsc_paper *p, vsc_error *err) {
  /* the options of `viscodea run` (cmd_run.c): energy accounted */
  vsc_run_options opt;
  vsc_run_options_default(&opt);
  opt.compute_energy = 1;
  for (int i = 0; i < PAPER_N_CASES; i++) {
    progress(p, paper_cases[i].pub.id);
    if (p->stopped) {
      return vsc_error_set(err, VSC_ESTOPPED, "", "paper: stopped by the progress callback");
    }
    case_config(&paper_cases[i], &p->run[i].cfg);
    vsc_error e;
    memset(&e, 0, sizeof e);
    opt.record_history = 0;
    p->run[i].status = vsc_run(&p->run[i].cfg, &opt, &p->run[i].res, &e);
    p->n_runs++;
    if (p->run[i].status >= 0) {
      opt.record_history = 1;
      p->run[i].status = vsc_run(&p->run[i].cfg, &opt, &p->run[i].hist, &e);
      p->n_runs++;
    }
    if (p->run[i].status < 0) {
      return vsc_error_set(err, p->run[i].status, e.key, "paper: case %s failed: %s: %s", paper_cases[i].pub.id,
                           vsc_status_string(p->run[i].status), e.message);
    }
  }
  return VSC_OK;
}

/* The steady max strain of one study run, NaN when it failed or found no
 * steady state: only the first cycle and the steady state are needed, so
 * one cycle is simulated (the steady state is the limit cycle found by a
 * root find on the cycle map, not the end of a long run). */
static double study_steady(vsc_paper *p, const vsc_config *base) {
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

/* Every one of n rows failed with status and why. */
static void fail_rows(vsc_sweep_row *out, long n, int status, const char *why) {
  memset(out, 0, (size_t)n * sizeof *out);
  for (long i = 0; i < n; i++) {
    out[i].status = status;
    snprintf(out[i].error, sizeof out[i].error, "%.*s", (int)sizeof out[i].error - 1, why);
  }
}

/* Grid g of the library's sweep over base, into out (the product of its
 * counts rows). A sweep that cannot be set up has every row failed with
 * the reason. */
static void sweep_grid(vsc_paper *p, const vsc_config *base, int g, vsc_sweep_row *out) {
  const vsc_paper_grid *gr = &grids[g];
  char text[16][32];
  const char *v[16];
  long rows = 1;
  vsc_sweep *sw = NULL;
  vsc_error err;
  memset(&err, 0, sizeof err);
  int rc = vsc_sweep_new(base, &sw, &err);
  for (int a = 0; a < gr->n_axes; a++) {
    for (int i = 0; i < gr->counts[a] && i < 16; i++) {
      snprintf(text[i], sizeof text[i], "%.17g", gr->values[a][i]); /* reads back exactly */
      v[i] = text[i];
    }
    rc = rc == VSC_OK ? vsc_sweep_add_values(sw, gr->keys[a], v, gr->counts[a], &err) : rc;
    rows *= gr->counts[a];
  }
  rc = rc == VSC_OK ? vsc_sweep_run(sw, NULL, 0, 1, rows, out, &err) : rc;
  if (rc != VSC_OK) {
    fail_rows(out, rows, rc, err.message);
  }
  p->n_runs += (int)rows;
  vsc_sweep_free(sw);
}

/* A grid of the study against the three ramp rates, on the carbon-grease
 * preset cut to one cycle (as study_steady), as one sweep of the library. */
static void grid(vsc_paper *p, int g, vsc_sweep_row (*out)[3]) {
  vsc_config base;
  vsc_config_init_seed(&base, VSC_SEED_CARBON_GREASE);
  base.voltage.cycles = 1;
  sweep_grid(p, &base, g, &out[0][0]);
}

/* The published model and the seed's with a slow branch, 30 cycles each
 * (the 30-cycle shift is what the seed measured). */
static void run_published(vsc_paper *p) {
  vsc_config base;
  vsc_error err;
  memset(&err, 0, sizeof err);
  if (paper_config_wang2016(&base, &err) != VSC_OK) {
    fail_rows(&p->pub[0][0][0], PAPER_N_PUB_LP * 2 * 3, VSC_EINVAL, err.message);
  } else {
    sweep_grid(p, &base, GRID_PUB, &p->pub[0][0][0]);
  }
  /* the seed's carbon grease with [branch.slow], as `--set branch.slow.kind=finite-linear ...` */
  vsc_config_init_seed(&base, VSC_SEED_CARBON_GREASE);
  char set[3][64];
  snprintf(set[0], sizeof set[0], "branch.slow.kind=finite-linear");
  snprintf(set[1], sizeof set[1], "branch.slow.mu=%.17g", PAPER_SLOW_MU_PA);
  snprintf(set[2], sizeof set[2], "branch.slow.tau=%.17g", paper_slow_tau_s[0]);
  int rc = VSC_OK;
  for (int i = 0; i < 3 && rc == VSC_OK; i++) {
    rc = vsc_config_override(&base, set[i], NULL, &err);
  }
  if (rc != VSC_OK) {
    fail_rows(&p->slow[0][0], PAPER_N_SLOW * 3, rc, err.message);
    return;
  }
  sweep_grid(p, &base, GRID_SLOW, &p->slow[0][0]);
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
static void bisect(vsc_paper *p, bisect_param which, double target, const char *name, vsc_paper_bisection *b) {
  vsc_config cfg;
  vsc_config_init_seed(&cfg, VSC_SEED_HYDROGEL);
  double lo = which == BISECT_ELECTRODE_MU ? cfg.electrode.mu_Pa : cfg.electrode_thickness_m;
  const double limit = lo * 1e6;
  double hi = lo;
  memset(b, 0, sizeof *b);
  snprintf(b->name, sizeof b->name, "%s", name);
  snprintf(b->parameter, sizeof b->parameter, "%s",
           which == BISECT_ELECTRODE_MU ? "electrode.mu" : "electrode.thickness");
  b->target_max_strain = target;
  b->value = NAN;
  b->achieved_max_strain = NAN;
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
  b->achieved_max_strain = achieved;
}

/* The "what it would take" studies: bisections and grids; VSC_OK or
 * VSC_ESTOPPED. */
static int run_studies(vsc_paper *p, vsc_error *err) {
  p->target_half = 0.5 * paper_steady_max(paper_result_of(p, "carbon-grease-4kV-250"));
  p->target_35 = paper_steady_max(paper_result_of(p, "carbon-grease-3.5kV-250"));
  progress(p, "what it would take: hydrogel modulus");
  if (!p->stopped) {
    bisect(p, BISECT_ELECTRODE_MU, p->target_half, "electrode_mu_half", &p->bis[BIS_MU_HALF]);
    bisect(p, BISECT_ELECTRODE_MU, p->target_35, "electrode_mu_35", &p->bis[BIS_MU_35]);
    progress(p, "what it would take: hydrogel thickness");
  }
  if (!p->stopped) {
    bisect(p, BISECT_ELECTRODE_THICKNESS, p->target_half, "electrode_thickness_half", &p->bis[BIS_H2_HALF]);
    bisect(p, BISECT_ELECTRODE_THICKNESS, p->target_35, "electrode_thickness_35", &p->bis[BIS_H2_35]);
    progress(p, "what it would take: relaxation time");
  }
  if (!p->stopped) {
    grid(p, GRID_TAU, p->tau);
    progress(p, "what it would take: prestretch");
  }
  if (!p->stopped) {
    grid(p, GRID_LP, p->lp);
    progress(p, "a published multi-branch VHB model");
  }
  if (!p->stopped) {
    run_published(p);
  }
  return p->stopped ? vsc_error_set(err, VSC_ESTOPPED, "", "paper: stopped by the progress callback") : VSC_OK;
}

/* ---- the API ------------------------------------------------------------------- */

void vsc_paper_options_default(vsc_paper_options *o) { memset(o, 0, sizeof *o); }

int vsc_paper_run(const vsc_paper_options *opt, vsc_paper **out, vsc_error *err) {
  if (out == NULL) {
    return vsc_error_set(err, VSC_EINVAL, "", "vsc_paper_run: out is NULL");
  }
  *out = NULL;
  vsc_paper *p = calloc(1, sizeof *p);
  if (p == NULL) {
    return vsc_error_set(err, VSC_ENOMEM, "", "paper: out of memory");
  }
  if (opt != NULL) {
    p->opt = *opt;
  }
  p->n_steps = PAPER_N_CASES + 5;
  int rc = run_cases(p, err);
  if (rc == VSC_OK) {
    rc = run_studies(p, err);
  }
  if (rc != VSC_OK) {
    vsc_paper_free(p);
    return rc;
  }
  *out = p;
  return VSC_OK;
}

void vsc_paper_free(vsc_paper *p) {
  if (p == NULL) {
    return;
  }
  for (int i = 0; i < PAPER_N_CASES; i++) {
    vsc_result_free(p->run[i].res);
    vsc_result_free(p->run[i].hist);
  }
  free(p);
}

int vsc_paper_n_cases(void) { return PAPER_N_CASES; }

const vsc_paper_case *vsc_paper_case_info(int i) { return (i >= 0 && i < PAPER_N_CASES) ? &paper_cases[i].pub : NULL; }

int vsc_paper_case_find(const char *id) {
  int i = -1;
  return (id != NULL && paper_find_case(id, &i)) ? i : -1;
}

const vsc_config *vsc_paper_case_config(const vsc_paper *p, int i) {
  return (p && i >= 0 && i < PAPER_N_CASES) ? &p->run[i].cfg : NULL;
}

const vsc_result *vsc_paper_case_result(const vsc_paper *p, int i) {
  return (p && i >= 0 && i < PAPER_N_CASES) ? p->run[i].res : NULL;
}

const vsc_result *vsc_paper_case_history(const vsc_paper *p, int i) {
  return (p && i >= 0 && i < PAPER_N_CASES) ? p->run[i].hist : NULL;
}

int vsc_paper_n_runs(const vsc_paper *p) { return p ? p->n_runs : 0; }

int vsc_paper_n_bisections(void) { return PAPER_N_BISECTIONS; }

const vsc_paper_bisection *vsc_paper_bisection_of(const vsc_paper *p, int i) {
  return (p && i >= 0 && i < PAPER_N_BISECTIONS) ? &p->bis[i] : NULL;
}

int vsc_paper_n_grids(void) { return PAPER_N_GRIDS; }

const vsc_paper_grid *vsc_paper_grid_info(int g) { return (g >= 0 && g < PAPER_N_GRIDS) ? &grids[g] : NULL; }

const vsc_sweep_row *vsc_paper_grid_rows(const vsc_paper *p, int g, long *n_rows) {
  static const long counts[PAPER_N_GRIDS] = {PAPER_N_TAU * 3, PAPER_N_LP * 3, PAPER_N_PUB_LP * 2 * 3, PAPER_N_SLOW * 3};
  if (p == NULL || g < 0 || g >= PAPER_N_GRIDS) {
    return NULL;
  }
  if (n_rows != NULL) {
    *n_rows = counts[g];
  }
  const vsc_sweep_row *rows[PAPER_N_GRIDS] = {&p->tau[0][0], &p->lp[0][0], &p->pub[0][0][0], &p->slow[0][0]};
  return rows[g];
}

const double *vsc_paper_ramps(void) { return paper_ramps_V_per_s; }
