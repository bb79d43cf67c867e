/* Fuzz harness: a configuration file that passes validation, simulated,
 * and its quasi-static curves (critical voltage, equilibrium stretch and
 * voltage, both limits).
 * Reads the input with the library's INI reader (vsc_ini_parse,
 * vsc_ini_config), as `viscodea run` does, then runs vsc_run() on it with
 * the cost capped (at most 2 cycles, solver.max_steps <= 20000, 16 history
 * samples per piece, 8 elements for the circular model) so that one input
 * takes milliseconds, not minutes.
 *
 * Properties, for every input: no crash, leak or undefined behaviour; the
 * status is one of the documented codes; a failure carries a message and
 * no result; a success or an instability reports only finite numbers
 * (cycle metrics, history, steady state, the instability itself): a
 * numerical problem must be an error, never a NaN printed as a result.
 * A sine is also given to the frequency response (vsc_response_run) at its
 * own frequency, the cost capped the same way (solver.max_steps per
 * frequency, 5000; 500 for the circular membrane with inertia): every point has a documented status, an ok one finite
 * values and a floquet_max below 1 + 1e-5, a point that is not ok a note. */
#include <math.h>
#include <string.h>

#include "fuzz.h"
#include "viscodea/viscodea.h"

static void check_result(const vsc_config *cfg, const vsc_result *r, int rc) {
  const int n = vsc_result_n_cycles(r);
  const int periodic = cfg->voltage.waveform == VSC_WAVE_TRIANGLE || cfg->voltage.waveform == VSC_WAVE_SINE ||
                       cfg->voltage.waveform == VSC_WAVE_TRAPEZOID;
  FUZZ_ASSERT(n >= 0);
  FUZZ_ASSERT(!periodic || n <= cfg->voltage.cycles);
  FUZZ_ASSERT(!periodic || rc == VSC_INSTABILITY || n == cfg->voltage.cycles);
  for (int k = 0; k < n; k++) {
    const vsc_cycle *c = vsc_result_cycle(r, k);
    FUZZ_ASSERT(c != NULL && c->cycle == k + 1);
    FUZZ_ASSERT(isfinite(c->max_strain) && isfinite(c->residual_strain));
    FUZZ_ASSERT(isfinite(c->max_stretch) && c->max_stretch > 0.0);
    FUZZ_ASSERT(isfinite(c->residual_stretch) && c->residual_stretch > 0.0);
    FUZZ_ASSERT(isfinite(c->time_of_max_s) && isfinite(c->end_time_s));
    FUZZ_ASSERT(c->max_strain >= c->residual_strain);
  }
  const vsc_instability *in = vsc_result_instability(r);
  FUZZ_ASSERT((rc == VSC_INSTABILITY) == (in->occurred != 0));
  if (in->occurred) {
    FUZZ_ASSERT(isfinite(in->time_s) && isfinite(in->voltage_V) && isfinite(in->stretch) && isfinite(in->strain));
  }
  const vsc_steady *s = vsc_result_steady(r);
  if (s->found) {
    FUZZ_ASSERT(isfinite(s->max_strain) && isfinite(s->residual_strain) && isfinite(s->time_of_max_s));
  } else {
    FUZZ_ASSERT(s->note[0] != '\0');
  }
  const size_t rows = vsc_result_history_rows(r);
  const size_t cols = vsc_result_history_cols(r);
  const double *h = vsc_result_history_data(r);
  FUZZ_ASSERT(rows == 0 || cols >= 4);
  for (size_t i = 0; i < rows * cols; i++) {
    FUZZ_ASSERT(isfinite(h[i]));
  }
  for (size_t j = 0; j < cols; j++) {
    FUZZ_ASSERT(vsc_result_history_name(r, j) != NULL);
  }
}

/* The quasi-static functions on a valid configuration: documented status,
 * finite outputs, and stretch(V), voltage(stretch), stretch(voltage)
 * returns to the same stretch on the rising branch (at half the critical
 * voltage, or at 1 V without a fold). */
static void check_quasistatic(const vsc_config *cfg) {
  for (int mode = 0; mode < 2; mode++) {
    vsc_error err;
    int exists = 0;
    double vc = NAN;
    double lc = NAN;
    int rc = vsc_critical_voltage(cfg, (vsc_quasistatic)mode, &exists, &vc, &lc, &err);
    FUZZ_ASSERT(rc == VSC_OK || rc == VSC_ENOCONV || rc == VSC_ENOEQUIL || rc == VSC_EINVAL);
    if (rc != VSC_OK) {
      FUZZ_ASSERT(err.message[0] != '\0');
      continue;
    }
    if (exists) {
      FUZZ_ASSERT(isfinite(vc) && vc > 0.0 && isfinite(lc) && lc > 0.0);
    }
    const double v = exists ? 0.5 * vc : 1.0;
    double lam = NAN;
    rc = vsc_equilibrium_stretch(cfg, (vsc_quasistatic)mode, v, &lam, &err);
    FUZZ_ASSERT(rc == VSC_OK || rc == VSC_ENOCONV || rc == VSC_ENOEQUIL || rc == VSC_EINVAL);
    if (rc != VSC_OK) {
      FUZZ_ASSERT(err.message[0] != '\0');
      continue;
    }
    FUZZ_ASSERT(isfinite(lam) && lam > 0.0);
    FUZZ_ASSERT(!exists || lam <= lc);
    double back = NAN;
    rc = vsc_equilibrium_voltage(cfg, (vsc_quasistatic)mode, lam, &back, &err);
    FUZZ_ASSERT(rc == VSC_OK || rc == VSC_EINVAL);
    if (rc == VSC_OK) {
      /* Back to the stretch: V(lambda) may be below the resolution of
       * lambda (a tiny permittivity), so compare stretches, which the
       * solve gets to ~1e-14 relative. */
      FUZZ_ASSERT(isfinite(back) && back >= 0.0);
      double lam2 = NAN;
      rc = vsc_equilibrium_stretch(cfg, (vsc_quasistatic)mode, back, &lam2, &err);
      FUZZ_ASSERT(rc == VSC_OK);
      FUZZ_ASSERT(fabs(lam2 - lam) <= 1e-9 * lam);
    }
  }
}

static void check_response(const vsc_config *cfg) {
  vsc_config c = *cfg;
  /* the circular membrane with inertia: a step of its variational
   * equations (the monodromy) costs tens of right-hand sides of the state
   * (measured on an 8-element input: 5000 steps 1.4 s in the release
   * build, past libFuzzer's 10 s per input under the sanitizers) */
  const long cap = c.geometry.shape == VSC_SHAPE_CIRCULAR && !isnan(c.inertia.density_kg_per_m3) ? 500 : 5000;
  if (c.solver.max_steps > cap) {
    c.solver.max_steps = cap;
  }
  vsc_response_point pt;
  vsc_error err;
  memset(&err, 0, sizeof err);
  const double f = c.voltage.frequency_Hz;
  const int rc = vsc_response_run(&c, &f, 1, NULL, &pt, &err);
  FUZZ_ASSERT(rc == VSC_OK || rc == VSC_EINVAL || rc == VSC_ENOMEM);
  if (rc != VSC_OK) {
    FUZZ_ASSERT(err.message[0] != '\0');
    return;
  }
  FUZZ_ASSERT(pt.status >= VSC_RESPONSE_OK && pt.status <= VSC_RESPONSE_FAILED);
  if (pt.status == VSC_RESPONSE_OK) {
    FUZZ_ASSERT(isfinite(pt.strain_mean) && isfinite(pt.h1_amplitude) && isfinite(pt.h1_phase_deg));
    FUZZ_ASSERT(pt.strain_min <= pt.strain_max && pt.h1_phase_deg > -180.0 && pt.h1_phase_deg <= 180.0);
    FUZZ_ASSERT(pt.floquet_max <= 1.0 + 1e-5);
  } else {
    FUZZ_ASSERT(pt.note[0] != '\0');
  }
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
  vsc_config cfg;
  vsc_error err;
  if (vsc_config_parse_ini(&cfg, (const char *)data, size, "fuzz.ini", NULL, &err) != VSC_OK) {
    return 0; /* fuzz_config covers refused inputs */
  }
  if (cfg.voltage.waveform == VSC_WAVE_CSV) {
    return 0; /* a trace names a file: fuzz_trace feeds it */
  }
  check_quasistatic(&cfg);
  if (cfg.voltage.cycles > 2) {
    cfg.voltage.cycles = 2;
  }
  if (cfg.solver.max_steps > 20000) {
    cfg.solver.max_steps = 20000;
  }
  if (cfg.solver.samples_per_segment > 16) {
    cfg.solver.samples_per_segment = 16;
  }
  if (cfg.geometry.elements > 8 || (cfg.geometry.shape == VSC_SHAPE_CIRCULAR && cfg.geometry.elements == 0)) {
    cfg.geometry.elements = 8; /* the circular model's cost grows with its mesh */
  }
  vsc_run_options opt;
  vsc_run_options_default(&opt);
  vsc_result *r = NULL;
  memset(&err, 0, sizeof err);
  const int run_rc = vsc_run(&cfg, &opt, &r, &err);
  FUZZ_ASSERT(run_rc == VSC_OK || run_rc == VSC_INSTABILITY || run_rc == VSC_EINVAL || run_rc == VSC_ENOMEM ||
              run_rc == VSC_ESOLVER || run_rc == VSC_ENOEQUIL || run_rc == VSC_ENOCONV || run_rc == VSC_ELIMIT);
  if (run_rc < 0) {
    FUZZ_ASSERT(r == NULL);
    FUZZ_ASSERT(err.status == run_rc && err.message[0] != '\0');
    return 0;
  }
  FUZZ_ASSERT(r != NULL);
  check_result(&cfg, r, run_rc);
  vsc_result_free(r);
  if (cfg.voltage.waveform == VSC_WAVE_SINE) {
    check_response(&cfg);
  }
  return 0;
}
