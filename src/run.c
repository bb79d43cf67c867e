/* vsc_run: validate, build the system, integrate every cycle, find the
 * limit cycle; and the result accessors. */
#include <gsl/gsl_errno.h>
#include <math.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "driver.h"
#include "internal.h"
#include "model.h"
#include "result.h"
#include "steady.h"
#include "tracker.h"
#include "viscodea/viscodea.h"
#include "waveform.h"

/* The limit cycle's map is integrated at the run's own tolerance with the
 * explicit method, whose error is far below its tolerance (rk8pd's
 * estimate is that of its 7th-order embedded solution; docs/numerics.md),
 * and 100 times tighter with CVODE, whose error is close to its tolerance
 * and is amplified by 1/(1 - P') in the fixed point. The accuracy check in
 * steady.c tightens either where needed. */
#define STEADY_TOL_SCALE_EXPLICIT 1.0
#define STEADY_TOL_SCALE_CVODE 1e-2

static pthread_once_t gsl_once = PTHREAD_ONCE_INIT;
static void gsl_quiet(void) { gsl_set_error_handler_off(); }

void vsc_gsl_quiet_once(void) { pthread_once(&gsl_once, gsl_quiet); }

static int fail(vsc_error *err, int status, const char *msg) { return vsc_error_set(err, status, NULL, "%s", msg); }

void vsc_run_options_default(vsc_run_options *opt) {
  opt->record_history = 1;
  opt->compute_steady = 1;
  opt->compute_energy = 0;
  opt->record_profiles = 1;
  opt->sample_times_s = NULL;
  opt->n_sample_times = 0;
  opt->progress = NULL;
  opt->user = NULL;
}

int vsc_config_run_span(const vsc_config *cfg, double *end_s, int *cycles, vsc_error *err) {
  vsc_waveform wf;
  if (cfg == NULL) {
    return fail(err, VSC_EINVAL, "vsc_config_run_span: NULL configuration");
  }
  const int wrc = vsc_waveform_init(&wf, &cfg->voltage, err);
  if (wrc != VSC_OK) {
    return wrc;
  }
  const int n = vsc_waveform_n_pieces(&wf);
  if (end_s) {
    *end_s = n > 0 ? vsc_waveform_piece(&wf, n - 1).t1_s : 0.0;
  }
  if (cycles) {
    *cycles = vsc_waveform_n_cycles(&wf);
  }
  vsc_waveform_free(&wf);
  return VSC_OK;
}

/* The requested output times: finite, strictly increasing, inside the run. */
static int check_samples(const vsc_run_options *o, double t_end_s, vsc_error *err) {
  if (o->n_sample_times > 0 && o->sample_times_s == NULL) {
    return fail(err, VSC_EINVAL, "vsc_run: n_sample_times > 0 but sample_times_s is NULL");
  }
  for (size_t i = 0; i < o->n_sample_times; i++) {
    const double t = o->sample_times_s[i];
    if (!isfinite(t) || t < 0.0 || t > t_end_s) {
      return vsc_error_set(err, VSC_EINVAL, NULL, "sample time %zu = %.17g s is outside the run [0, %.17g] s", i, t,
                           t_end_s);
    }
    if (i > 0 && !(t > o->sample_times_s[i - 1])) {
      return vsc_error_set(err, VSC_EINVAL, NULL,
                           "sample times must increase strictly: time %zu = %.17g s after %.17g s", i, t,
                           o->sample_times_s[i - 1]);
    }
  }
  return VSC_OK;
}

/* The stiffness criterion of method = auto (docs/numerics.md): BDF when a
 * relaxation time is below a fraction of the mean waveform piece. The
 * explicit method's steps are then bounded by its stability region
 * (|h mu| <~ 5, mu ~ 1/tau the fastest mode's rate) rather than by the
 * few steps per piece its accuracy asks. The fractions are the measured
 * crossovers (bench/bench_stiffness.c, thread CPU time): a Maxwell
 * branch 0.004 (explicit 1.07x faster at 0.004, BDF 1.5x at 0.002); the
 * charging time R C lambda_p^4 of a series resistance 0.0002 (explicit
 * still 1.8x faster at 0.0005: extrapolated); the circular model's
 * branches 0.001 (explicit 1.2x faster at 0.001, 1.8x at 0.004). */
#define STIFF_TAU_FRACTION 0.004
#define STIFF_RC_FRACTION 0.0002
#define STIFF_TAU_FRACTION_CIRCULAR 0.001
/* the small-strain correspondence of a finite-linear branch's tau and a
 * maxwell branch's (docs/model.md, "Finite-linear branches") */
#define FL_MAXWELL_TAU_RATIO 6.0

/* The mean waveform piece, s (0 without pieces). */
static double mean_piece_s(const vsc_waveform *wf) {
  const int n = vsc_waveform_n_pieces(wf);
  return n < 1 ? 0.0 : (vsc_waveform_piece(wf, n - 1).t1_s - vsc_waveform_piece(wf, 0).t0_s) / n;
}

/* The piece an instant of the waveform lies in, on average over its time,
 * s: sum L^2 / sum L over the pieces' lengths L (0 without pieces). The
 * mean piece for pieces of one length; for a trace of many short pieces
 * and a few long ones (a csv ramp sampled every 10 ms, then a hold) the
 * long ones, in which most of the steps are taken. */
static double time_weighted_piece_s(const vsc_waveform *wf) {
  const int n = vsc_waveform_n_pieces(wf);
  double sum = 0.0;
  double sum2 = 0.0;
  for (int k = 0; k < n; k++) {
    const vsc_piece pc = vsc_waveform_piece(wf, k);
    const double len = pc.t1_s - pc.t0_s;
    sum += len;
    sum2 += len * len;
  }
  return sum > 0.0 ? sum2 / sum : 0.0;
}

/* A branch's relaxation time as a maxwell branch's, s: a finite-linear
 * branch of time tau relaxes as a maxwell branch of time 6 tau. */
static double branch_relaxation_s(const vsc_branch *b) {
  return vsc_branch_tau_s(b) * (b->kind == VSC_BRANCH_FINITE_LINEAR ? FL_MAXWELL_TAU_RATIO : 1.0);
}

/* The charging time R C0 lambda_p^4 of a series resistance, s (0 without
 * one), C0 the capacitance in the reference state. */
static double charging_time_s(const vsc_config *cfg) {
  if (!(cfg->circuit.resistance_ohm > 0.0)) {
    return 0.0;
  }
  const double lp = cfg->prestretch;
  const double r_ref = cfg->geometry.electrode_radius_m / lp;
  const double c0_F = vsc_config_permittivity_F_per_m(cfg) * 3.14159265358979323846 * r_ref * r_ref / cfg->thickness_m;
  return cfg->circuit.resistance_ohm * c0_F * lp * lp * lp * lp;
}

vsc_integ_kind vsc_model_integrator(const vsc_config *cfg, const vsc_waveform *wf) {
  switch (cfg->solver.method) {
  case VSC_METHOD_EXPLICIT:
    return VSC_INTEG_RK8PD;
  case VSC_METHOD_BDF:
    return VSC_INTEG_BDF;
  case VSC_METHOD_ADAMS:
    return VSC_INTEG_ADAMS;
  case VSC_METHOD_AUTO:
    break;
  }
  const int n = vsc_waveform_n_pieces(wf);
  if (n < 1 || vsc_config_inertial(cfg)) {
    /* With inertia the explicit method: the membrane's oscillation is
     * resolved either way, and CVODE's BDF needs many more steps for it
     * (measured: 3.7e6 against 2.6e5 for a snap-through with a 30 us
     * branch; docs/numerics.md) */
    return VSC_INTEG_RK8PD;
  }
  const double piece = mean_piece_s(wf);
  const double frac = cfg->geometry.shape == VSC_SHAPE_CIRCULAR ? STIFF_TAU_FRACTION_CIRCULAR : STIFF_TAU_FRACTION;
  for (int b = 0; b < cfg->n_branches; b++) {
    /* a finite-linear branch as a maxwell branch of 6 tau (docs/model.md);
     * measured: one such branch on the seed's triangle, the explicit
     * method 1.33x faster (instructions) at 6 tau = 0.004 of the mean
     * piece, BDF 1.4x at 0.0019 */
    if (branch_relaxation_s(&cfg->branch[b]) < frac * piece) {
      return VSC_INTEG_BDF;
    }
  }
  if (cfg->circuit.resistance_ohm > 0.0 && charging_time_s(cfg) < STIFF_RC_FRACTION * piece) {
    return VSC_INTEG_BDF;
  }
  return VSC_INTEG_RK8PD;
}

/* The homogeneous model's explicit calibration (system.h, vsc_explicit_tol;
 * docs/numerics.md, "The explicit method's calibration") is widened by
 *   s = min(SMOOTH_WIDEN_MAX, max(1, tau_min / piece)),
 * tau_min the fastest relaxation (every branch as a maxwell one, and the
 * charging time) and piece the time-weighted mean piece (above; the
 * pieces of a triangle, a sine or a csv trace of equal samples are all of
 * one length): F_max times s, and
 * the tolerance ramp's knee moved by max(1, s / 5), so that
 *   F = min(s F_max, max(1, s / 5) rtol / rtol_exact)
 * is s F_max at the default rtol 1e-9 (up to 20000), what it was for
 * s <= 5 at every rtol, and at most 4 times that below the default.
 * Where every relaxation is slow against the pieces, the solution is
 * smooth on the scale of the steps and rk8pd's estimate exceeds the
 * strains' error by more: measured over tau 0.08 .. 3 s x ramp 40 .. 8000
 * V/s (both seed electrodes; tau over piece from 1e-3 to 6), the worst
 * strain error at the defaults with F_max = 1000 falls from 7e-8 (tau /
 * piece < 0.02) to 3e-9 (1 .. 3) and 7e-10 (>= 3), and grows in
 * proportion to F. So s is 1 wherever the error is largest (the worst
 * case of the accuracy sweep is unchanged) and the seed (tau / piece = 25)
 * runs at 20 F_max: its strains within 5e-10 of the tight reference
 * (test_accuracy), its energy balance within 2.5e-5 of the cycle's
 * dissipation (docs/energy.md). */
#define SMOOTH_WIDEN_MAX 20.0
/* s beyond which the ramp's knee moves with it */
#define SMOOTH_WIDEN_KNEE 5.0

static void widen_explicit_tol(vsc_system *sys, const vsc_config *cfg, const vsc_waveform *wf) {
  double tau = INFINITY;
  for (int b = 0; b < cfg->n_branches; b++) {
    tau = fmin(tau, branch_relaxation_s(&cfg->branch[b]));
  }
  if (cfg->circuit.resistance_ohm > 0.0) {
    tau = fmin(tau, charging_time_s(cfg));
  }
  const double piece = time_weighted_piece_s(wf);
  const double s = piece > 0.0 ? fmin(SMOOTH_WIDEN_MAX, fmax(1.0, tau / piece)) : 1.0;
  sys->explicit_tol.factor *= s;
  sys->explicit_tol.exact_rtol /= fmax(1.0, s / SMOOTH_WIDEN_KNEE);
}

static int run_system(const vsc_config *cfg, const vsc_run_options *opt, const vsc_waveform *wf, const vsc_system *sys,
                      vsc_integ_kind kind, vsc_result **out, vsc_error *err);

int vsc_model_build(vsc_model *m, const vsc_config *cfg, const vsc_waveform *wf, int energy, vsc_error *err) {
  /* zeroed: what vsc_model_free and response.c read; each builder below
   * zeroes its own formulation (not the whole 17 kB of all of them: 1.5 %
   * of a seed run) */
  memset(&m->sys, 0, sizeof m->sys);
  memset(&m->cs, 0, sizeof m->cs);
  memset(&m->cd, 0, sizeof m->cd);
  m->kind = vsc_model_integrator(cfg, wf);
  int rc = VSC_OK;
  double dv = 0.0;
  const double v0 = vsc_waveform_n_pieces(wf) > 0 ? vsc_waveform_eval(wf, 0, 0.0, &dv) : 0.0;
  if (vsc_config_inertial(cfg) && cfg->geometry.shape == VSC_SHAPE_HOMOGENEOUS) {
    /* one formulation for both integrators: lambda and its rate are states */
    vsc_inertial_system(&m->is, cfg, energy, v0, &m->sys);
  } else if (vsc_config_inertial(cfg)) {
    /* the radii and their rates are states */
    rc = vsc_circ_dyn_system(&m->cd, cfg, energy, v0, &m->sys, err);
  } else if (cfg->geometry.shape == VSC_SHAPE_CIRCULAR) {
    /* the explicit method integrates the index-reduced formulation */
    rc = m->kind == VSC_INTEG_RK8PD ? vsc_circ_system_reduced(&m->cs, cfg, energy, &m->sys, err)
                                    : vsc_circ_system(&m->cs, cfg, energy, &m->sys, err);
  } else if (m->kind == VSC_INTEG_RK8PD) {
    /* the explicit method integrates the index-reduced formulation */
    vsc_homog_system_reduced(&m->hs, cfg, energy, &m->sys);
    widen_explicit_tol(&m->sys, cfg, wf);
  } else {
    vsc_homog_system(&m->hs, cfg, energy, &m->sys);
  }
  return rc;
}

void vsc_model_free(vsc_model *m) {
  vsc_circ_system_free(&m->cs);
  vsc_circ_dyn_free(&m->cd);
}

int vsc_run(const vsc_config *cfg, const vsc_run_options *opt, vsc_result **out, vsc_error *err) {
  vsc_error local;
  if (err == NULL) {
    err = &local;
  }
  memset(err, 0, sizeof *err);
  if (out == NULL) {
    return fail(err, VSC_EINVAL, "vsc_run: NULL result pointer");
  }
  *out = NULL;
  vsc_gsl_quiet_once();
  vsc_run_options o;
  vsc_run_options_default(&o);
  if (opt) {
    o = *opt;
  }
  int rc = vsc_config_validate(cfg, err);
  if (rc != VSC_OK) {
    return rc;
  }
  if (cfg->geometry.shape == VSC_SHAPE_CIRCULAR && cfg->circuit.resistance_ohm > 0.0) {
    return vsc_error_set(err, VSC_EINVAL, "circuit.resistance",
                         "circuit.resistance > 0 is available for geometry.shape = homogeneous only");
  }
  vsc_waveform wf;
  if ((rc = vsc_waveform_init(&wf, &cfg->voltage, err)) != VSC_OK) {
    return rc;
  }
  const int n_pieces = vsc_waveform_n_pieces(&wf);
  if ((rc = check_samples(&o, n_pieces > 0 ? vsc_waveform_piece(&wf, n_pieces - 1).t1_s : 0.0, err)) != VSC_OK) {
    vsc_waveform_free(&wf);
    return rc;
  }
  vsc_model model;
  rc = vsc_model_build(&model, cfg, &wf, o.compute_energy != 0, err);
  if (rc == VSC_OK) {
    rc = run_system(cfg, &o, &wf, &model.sys, model.kind, out, err);
  }
  vsc_model_free(&model);
  vsc_waveform_free(&wf);
  return rc;
}

/* Column names of the history and the profiles into the result. */
static int result_names(vsc_result *res, const vsc_system *sys, vsc_error *err) {
  res->prof_rows = res->n_prof ? sys->prof_rows : 0;
  res->prof_cols = res->n_prof ? sys->prof_cols : 0;
  for (size_t i = 0; i < res->n_prof; i++) {
    res->prof[i].data = res->prof_data + i * res->prof_rows * res->prof_cols;
  }
  res->names = calloc(res->cols ? res->cols : 1, sizeof *res->names);
  res->prof_names = calloc(res->prof_cols ? res->prof_cols : 1, sizeof *res->prof_names);
  if (res->names == NULL || res->prof_names == NULL) {
    return fail(err, VSC_ENOMEM, "out of memory");
  }
  for (size_t j = 0; j < res->prof_cols; j++) {
    snprintf(res->prof_names[j], sizeof res->prof_names[j], "%s", sys->prof_names[j]);
  }
  snprintf(res->names[0], sizeof res->names[0], "time_s");
  snprintf(res->names[1], sizeof res->names[1], "voltage_V");
  for (int j = 0; j < sys->n_hist; j++) {
    snprintf(res->names[2 + j], sizeof res->names[2 + j], "%s", sys->hist_names[j]);
  }
  return VSC_OK;
}

/* Integrate, find the limit cycle, collect the result: the tracker writes
 * the cycles, history, samples and profiles straight into it. */
static int run_system(const vsc_config *cfg, const vsc_run_options *o, const vsc_waveform *wf, const vsc_system *sys,
                      vsc_integ_kind kind, vsc_result **out, vsc_error *err) {
  vsc_result *res = calloc(1, sizeof *res);
  double *y = calloc((size_t)(2 * sys->n + 1), sizeof *y);
  if (res == NULL || y == NULL) {
    free(res);
    free(y);
    return fail(err, VSC_ENOMEM, "out of memory");
  }
  double *y_prev = y + sys->n;
  res->cfg = *cfg;
  res->planned_cycles = vsc_waveform_n_cycles(wf);
  vsc_driver *d = NULL;
  vsc_tracker tr;
  int rc = vsc_driver_new(sys, wf, &cfg->solver, kind, &d, err);
  if (rc == VSC_OK) {
    rc = vsc_tracker_init(&tr, sys, wf, res, o, cfg->solver.samples_per_segment, err);
    if (rc != VSC_OK) {
      vsc_driver_free(d);
    }
  }
  if (rc != VSC_OK) {
    vsc_result_free(res);
    free(y);
    return rc;
  }
  sys->ops->initial(sys->ctx, y);
  int run_rc = vsc_driver_pieces(d, 0, vsc_waveform_n_pieces(wf), y, 1.0, &tr, err);
  /* the state at the start of the last cycle, whose map the run computed */
  memcpy(y_prev, tr.y0, (size_t)sys->n * sizeof *y_prev);
  vsc_tracker_free(&tr);
  if (run_rc >= 0) {
    if (run_rc == VSC_INSTABILITY) {
      snprintf(res->steady.note, sizeof res->steady.note, "not computed: the run ended in an instability");
    } else if (!wf->periodic) {
      snprintf(res->steady.note, sizeof res->steady.note, "not applicable: waveform %s is not periodic",
               vsc_waveform_name(cfg->voltage.waveform));
    } else if (o->compute_steady) {
      const double scale = kind == VSC_INTEG_RK8PD ? STEADY_TOL_SCALE_EXPLICIT : STEADY_TOL_SCALE_CVODE;
      const double end_s = vsc_waveform_piece(wf, vsc_waveform_n_pieces(wf) - 1).t1_s;
      const vsc_run_progress p = {VSC_PROGRESS_STEADY, end_s, end_s, res->planned_cycles, res->planned_cycles};
      if (o->progress != NULL && o->progress(&p, o->user) != 0) {
        rc = fail(err, VSC_ESTOPPED, "stopped by the progress callback");
      } else {
        rc = vsc_steady_solve(d, sys, wf, y, res->n_cycles > 0 ? y_prev : NULL, scale, &res->steady, err);
      }
    } else {
      snprintf(res->steady.note, sizeof res->steady.note, "not requested");
    }
  }
  vsc_driver_stats(d, &res->stats);
  vsc_driver_free(d);
  free(y);
  if (run_rc < 0 || rc < 0 || (rc = result_names(res, sys, err)) != VSC_OK) {
    vsc_result_free(res);
    return run_rc < 0 ? run_rc : rc;
  }
  vsc_result_finish(res);
  *out = res;
  return run_rc;
}

void vsc_result_free(vsc_result *res) {
  if (res == NULL) {
    return;
  }
  free(res->cycles);
  free(res->hist);
  free(res->samp);
  free(res->names);
  free(res->prof);
  free(res->prof_data);
  free(res->prof_names);
  free(res->snaps);
  free(res);
}

size_t vsc_result_n_snap_throughs(const vsc_result *res) { return res ? res->n_snaps : 0; }

const vsc_snap_through *vsc_result_snap_through(const vsc_result *res, size_t i) {
  return (res && i < res->n_snaps) ? &res->snaps[i] : NULL;
}

int vsc_result_n_cycles(const vsc_result *res) { return res ? res->n_cycles : 0; }

const vsc_cycle *vsc_result_cycle(const vsc_result *res, int i) {
  if (res == NULL || i < 0 || i >= res->n_cycles) {
    return NULL;
  }
  return &res->cycles[i];
}

const vsc_instability *vsc_result_instability(const vsc_result *res) { return res ? &res->inst : NULL; }
const vsc_steady *vsc_result_steady(const vsc_result *res) { return res ? &res->steady : NULL; }
const vsc_stats *vsc_result_stats(const vsc_result *res) { return res ? &res->stats : NULL; }

double vsc_result_first_max_strain(const vsc_result *res) {
  return (res && res->n_cycles > 0) ? res->cycles[0].max_strain : NAN;
}

double vsc_result_last_max_strain(const vsc_result *res) {
  return (res && res->n_cycles > 0) ? res->cycles[res->n_cycles - 1].max_strain : NAN;
}

double vsc_result_shift(const vsc_result *res) {
  if (res == NULL || res->n_cycles == 0 || !res->steady.found) {
    return NAN;
  }
  return res->steady.max_strain - res->cycles[0].max_strain;
}

size_t vsc_result_history_rows(const vsc_result *res) { return res ? res->rows : 0; }
size_t vsc_result_history_cols(const vsc_result *res) { return res ? res->cols : 0; }
const double *vsc_result_history_data(const vsc_result *res) { return res ? res->hist : NULL; }

size_t vsc_result_sample_rows(const vsc_result *res) { return res ? res->samp_rows : 0; }
const double *vsc_result_sample_data(const vsc_result *res) { return res ? res->samp : NULL; }

const char *vsc_result_history_name(const vsc_result *res, size_t col) {
  if (res == NULL || col >= res->cols) {
    return NULL;
  }
  return res->names[col];
}

size_t vsc_result_n_profiles(const vsc_result *res) { return res ? res->n_prof : 0; }

const vsc_profile *vsc_result_profile(const vsc_result *res, size_t i) {
  if (res == NULL || i >= res->n_prof) {
    return NULL;
  }
  return &res->prof[i];
}

size_t vsc_result_profile_rows(const vsc_result *res) { return res ? res->prof_rows : 0; }
size_t vsc_result_profile_cols(const vsc_result *res) { return res ? res->prof_cols : 0; }

const char *vsc_result_profile_name(const vsc_result *res, size_t col) {
  if (res == NULL || col >= res->prof_cols) {
    return NULL;
  }
  return res->prof_names[col];
}
