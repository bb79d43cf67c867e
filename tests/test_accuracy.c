#define _POSIX_C_SOURCE 200809L
/* The accuracy of the default tolerances over the parameter space the
 * tests and examples cover, not tuned on the seed's two cases: every
 * per-cycle maximum and residual strain and the limit cycle's within 1e-6
 * (absolute areal strain) of a run at rtol 1e-12 (docs/numerics.md, "The
 * accuracy sweep"). The method is auto in both runs, so each case
 * measures the integrator the criterion picks for it (the explicit one,
 * or BDF below the stiffness limit); the independent cross-checks against
 * scipy are tests/test_scipy_reference.py and tests/test_events_scipy.py.
 *
 *   tau 0.3 .. 4e4 s x ramp 50 .. 4000 V/s x both seed electrodes;
 *   three and ten branches (tau 4 .. 4e4 s); a series resistance; sine,
 *   trapezoid and step waveforms; the circular model (default mesh);
 *   1e4 short cycles of small creep (the accumulated creep at cycle 1e4,
 *   the case docs/robustness.md had left open: 1.9e-6 off at rtol 1e-9
 *   before the error weights were taken relative to the rest state). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "viscodea/viscodea.h"
#include "vtest.h"

#define DEFAULT_ACCURACY 1e-6

static vsc_result *run(const vsc_config *c, int steady) {
  vsc_run_options o;
  vsc_run_options_default(&o);
  o.record_history = 0;
  o.record_profiles = 0;
  o.compute_steady = steady;
  vsc_result *r = NULL;
  vsc_error err;
  if (vsc_run(c, &o, &r, &err) < 0) {
    fprintf(stderr, "vsc_run failed: %s\n", err.message);
    return NULL;
  }
  return r;
}

/* Largest difference of any per-cycle metric and of the limit cycle. */
static double max_diff(const vsc_result *a, const vsc_result *b) {
  if (vsc_result_n_cycles(a) != vsc_result_n_cycles(b)) {
    return INFINITY;
  }
  double e = 0.0;
  for (int k = 0; k < vsc_result_n_cycles(a); k++) {
    e = fmax(e, fabs(vsc_result_cycle(a, k)->max_strain - vsc_result_cycle(b, k)->max_strain));
    e = fmax(e, fabs(vsc_result_cycle(a, k)->residual_strain - vsc_result_cycle(b, k)->residual_strain));
  }
  const vsc_steady *sa = vsc_result_steady(a);
  const vsc_steady *sb = vsc_result_steady(b);
  if (sa->found != sb->found) {
    return INFINITY;
  }
  if (sa->found) {
    e = fmax(e, fabs(sa->max_strain - sb->max_strain));
    e = fmax(e, fabs(sa->residual_strain - sb->residual_strain));
  }
  return e;
}

static double worst = 0.0;

/* The case's error at the defaults against rtol 1e-12 (asserted below
 * DEFAULT_ACCURACY); -1 when a run failed. */
static double check_case(const char *what, const vsc_config *c, int steady) {
  vsc_config tight = *c;
  tight.solver.rtol = 1e-12;
  tight.solver.atol = 1e-14;
  vsc_result *a = run(c, steady);
  vsc_result *b = run(&tight, steady);
  CHECK(a != NULL && b != NULL);
  double e = -1.0;
  if (a && b) {
    e = max_diff(a, b);
    printf("%-44s error %.2e  (%ld steps; at rtol 1e-12: %ld)\n", what, e, vsc_result_stats(a)->steps,
           vsc_result_stats(b)->steps);
    CHECK(e < DEFAULT_ACCURACY);
    worst = fmax(worst, e);
  }
  vsc_result_free(a);
  vsc_result_free(b);
  return e;
}

/* A csv trace of many short pieces and two long ones: a ramp to 3 kV
 * sampled every 10 ms, a 200 s hold, the ramp down, a 200 s hold at 0.
 * The calibration's widening takes the piece an instant lies in on
 * average (src/run.c): 200 s here, tau / piece = 2. With the plain mean
 * piece (2 s over the 202 pieces) it ran at the widening's cap of 20 and
 * its error was 4.3e-8, against 2.4e-9 now. */
static void csv_trace(void) {
  char path[] = "/tmp/viscodea-accuracy-XXXXXX";
  const int fd = mkstemp(path);
  CHECK(fd >= 0);
  if (fd < 0) {
    return;
  }
  FILE *fp = fdopen(fd, "w");
  fputs("time,voltage\n", fp);
  for (int i = 0; i <= 100; i++) {
    fprintf(fp, "%g,%g\n", 0.01 * i, 30.0 * i);
  }
  fputs("200,3000\n", fp);
  for (int i = 1; i <= 100; i++) {
    fprintf(fp, "%g,%g\n", 200.0 + 0.01 * i, 3000.0 - 30.0 * i);
  }
  fputs("400,0\n", fp);
  fclose(fp);
  vsc_config c;
  vsc_config_init_seed(&c, VSC_SEED_HYDROGEL);
  c.voltage.waveform = VSC_WAVE_CSV;
  snprintf(c.voltage.file, sizeof c.voltage.file, "%s", path);
  const double e = check_case("csv trace: 10 ms ramps, 200 s holds", &c, 0);
  CHECK(e >= 0.0 && e < 1e-8);
  remove(path);
}

static void sweep_tau_ramp(void) {
  const double taus[] = {0.3, 4.0, 40.0, 400.0, 4e3, 4e4};
  const double ramps[] = {50.0, 250.0, 1000.0, 4000.0};
  for (int w = 0; w < 2; w++) {
    for (size_t i = 0; i < sizeof taus / sizeof taus[0]; i++) {
      for (size_t j = 0; j < sizeof ramps / sizeof ramps[0]; j++) {
        vsc_config c;
        vsc_config_init_seed(&c, w ? VSC_SEED_CARBON_GREASE : VSC_SEED_HYDROGEL);
        c.branch[0].tau_s = taus[i];
        c.voltage.ramp_V_per_s = ramps[j];
        char what[96];
        snprintf(what, sizeof what, "%s, tau %g s, ramp %g V/s", w ? "grease" : "hydrogel", taus[i], ramps[j]);
        check_case(what, &c, 1);
      }
    }
  }
}

static void branches(int nb) {
  vsc_config c;
  vsc_config_init_seed(&c, VSC_SEED_HYDROGEL);
  const vsc_branch one = c.branch[0];
  c.n_branches = nb;
  for (int b = 0; b < nb; b++) {
    c.branch[b] = one;
    c.branch[b].spring.mu_Pa = one.spring.mu_Pa / nb;
    c.branch[b].tau_s = 4.0 * pow(1e4, nb > 1 ? (double)b / (nb - 1) : 0.0);
    snprintf(c.branch[b].name, sizeof c.branch[b].name, "b%d", b);
  }
  char what[96];
  snprintf(what, sizeof what, "%d branches, tau 4 .. 4e4 s", nb);
  check_case(what, &c, 1);
}

static void others(void) {
  vsc_config c;
  vsc_config_init_seed(&c, VSC_SEED_HYDROGEL);
  c.geometry.electrode_radius_m = 0.02;
  c.circuit.resistance_ohm = 1e9;
  check_case("series resistance 1 Gohm (R C ~ 0.5 s)", &c, 1);

  vsc_config_init_seed(&c, VSC_SEED_HYDROGEL);
  c.voltage.waveform = VSC_WAVE_SINE;
  c.voltage.frequency_Hz = 0.05;
  c.voltage.cycles = 10;
  check_case("sine 0.05 Hz", &c, 1);
  c.voltage.bipolar = 1;
  check_case("bipolar sine 0.05 Hz", &c, 1);

  vsc_config_init_seed(&c, VSC_SEED_CARBON_GREASE);
  c.voltage.waveform = VSC_WAVE_TRAPEZOID;
  c.voltage.hold_high_s = 20.0;
  c.voltage.hold_low_s = 20.0;
  c.voltage.cycles = 10;
  check_case("trapezoid, 20 s holds", &c, 1);

  vsc_config_init_seed(&c, VSC_SEED_CARBON_GREASE);
  c.voltage.waveform = VSC_WAVE_STEP;
  c.voltage.rise_s = 10.0;
  c.voltage.hold_s = 2000.0;
  check_case("step creep, 2000 s hold", &c, 1);

  vsc_config_init_seed(&c, VSC_SEED_CARBON_GREASE);
  c.geometry.shape = VSC_SHAPE_CIRCULAR;
  c.geometry.electrode_radius_m = 0.010;
  c.geometry.ring_radius_m = 0.030;
  c.voltage.cycles = 10;
  check_case("circular, default mesh, 10 cycles", &c, 1);
}

/* 1e4 cycles of 100 V, 0.02 s (tests/test_robustness.c): strains ~1e-4,
 * creep ~5e-9 of xi per cycle, accumulated over 1e4 cycles. */
static void long_creep(void) {
  vsc_config c;
  vsc_config_init_seed(&c, VSC_SEED_HYDROGEL);
  c.voltage.peak_V = 100.0;
  c.voltage.ramp_V_per_s = 1e4;
  c.voltage.cycles = 10000;
  check_case("1e4 cycles, 100 V, 0.02 s (accumulated creep)", &c, 0);
}

int main(void) {
  sweep_tau_ramp();
  branches(3);
  branches(10);
  others();
  csv_trace();
  long_creep();
  printf("worst error of the defaults: %.2e (asserted < %g)\n", worst, DEFAULT_ACCURACY);
  VTEST_DONE();
}
