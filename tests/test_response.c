/* The frequency response (vsc_response_run) and the inertial model
 * against what can be computed independently:
 *  - small amplitude: the first harmonic and the heat per cycle against the
 *    closed-form transfer function of the model linearised about the
 *    relaxed equilibrium at the offset (inertia + springs + the Maxwell
 *    branch), written here from the Gent law; the error falls as the
 *    amplitude squared (two amplitudes);
 *  - the limit cycle against a long brute-force run (vsc_run) where the
 *    transient dies fast; heat per cycle = electrical work per cycle;
 *    floquet_max < 1;
 *  - the same points for any number of threads, bit for bit;
 *  - the inertial model's low-frequency limit is the quasi-static model;
 *  - with inertia a fold is a snap-through (recorded, the run goes on), a
 *    neo-Hookean membrane past its fold runs away (the run stops);
 *  - the energy balance per cycle with the kinetic energy, with and without
 *    a series resistance. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "viscodea/viscodea.h"
#include "vtest.h"

#define PI 3.14159265358979323846
#define LP 3.0
#define H0 1e-3
#define EPS 4.11e-11
#define MU_A 24.5e3
#define J_A 110.0
#define MU_B 40e3
#define J_B 55.0
#define RHO 960.0
#define R_E 0.01 /* electrode radius after prestretch, m */

/* ---- an independent statement of the linearised model -------------------- */

/* Gent: equibiaxial Cauchy stress and its derivative */
static double gent(double mu, double jm, double a, double *d1) {
  const double n = a * a - pow(a, -4.0);
  const double n1 = 2.0 * a + 4.0 * pow(a, -5.0);
  const double d = 1.0 - (2.0 * a * a + pow(a, -4.0) - 3.0) / jm;
  const double dd = -(4.0 * a - 4.0 * pow(a, -5.0)) / jm;
  *d1 = mu * (n1 * d - n * dd) / (d * d);
  return mu * n / d;
}

typedef struct linear {
  double lam0;  /* the relaxed equilibrium at the offset */
  double k;     /* d(force)/d lambda with the branch relaxed, Pa */
  double kb;    /* the branch's stiffness sigma_b'(1) / lambda0 */
  double taub;  /* its relaxation time eta / sigma_b'(1) */
  double drive; /* d(force)/dV = 2 c V0 lambda0^4, Pa/V */
  double mass;  /* m lambda0, Pa s^2 */
  double eta;
  double sb1; /* sigma_b'(1) */
} linear;

/* The model (1') with inertia, one Maxwell branch, compliant electrodes,
 * linearised about the relaxed equilibrium at V0: with d = delta lambda,
 *   m l0 d'' = -(K + kb) d + kb z + drive v,   z' = (d - z) / taub,
 * z the branch's delta xi. */
static linear linearise(double v0, double tau, double rho) {
  linear L;
  double d1 = 0.0;
  const double sp = gent(MU_A, J_A, LP, &d1);
  const double c = EPS / (H0 * H0);
  /* relaxed: sigma_a(l) - (sp/lp) l - c V0^2 l^4 = 0 on the branch from lp (bisection) */
  double lo = LP;
  double hi = LP;
  while (gent(MU_A, J_A, hi, &d1) - sp / LP * hi - c * v0 * v0 * pow(hi, 4.0) < 0.0) {
    lo = hi;
    hi *= 1.01;
  }
  for (int i = 0; i < 200; i++) {
    const double m = 0.5 * (lo + hi);
    if (gent(MU_A, J_A, m, &d1) - sp / LP * m - c * v0 * v0 * pow(m, 4.0) < 0.0) {
      lo = m;
    } else {
      hi = m;
    }
  }
  L.lam0 = 0.5 * (lo + hi);
  double sa1 = 0.0;
  (void)gent(MU_A, J_A, L.lam0, &sa1);
  gent(MU_B, J_B, 1.0, &L.sb1);
  L.eta = tau * MU_B;
  L.k = sa1 - sp / LP - 4.0 * c * v0 * v0 * pow(L.lam0, 3.0);
  L.kb = L.sb1 / L.lam0;
  L.taub = L.eta / L.sb1;
  L.drive = 2.0 * c * v0 * pow(L.lam0, 4.0);
  const double r0 = R_E / LP;
  L.mass = 0.25 * r0 * r0 * rho * L.lam0;
  return L;
}

/* First harmonic of the strain (amplitude, phase in degrees) and the heat
 * per cycle (J/m^3) for V = V0 + A sin(w t). */
static void linear_response(const linear *L, double f, double amp, double *h1, double *ph, double *heat) {
  const double w = 2.0 * PI * f;
  /* z = d / (1 + i w taub): the stiffness K + kb - kb / (1 + i w taub) - m l0 w^2 */
  const double den = 1.0 + w * w * L->taub * L->taub;
  const double re = L->k + L->kb - L->kb / den - L->mass * w * w;
  const double im = L->kb * w * L->taub / den;
  /* d = drive A / (re + i im) */
  const double mod = hypot(re, im);
  const double dmag = L->drive * amp / mod;
  *h1 = 2.0 * L->lam0 / (LP * LP) * dmag;
  *ph = -atan2(im, re) * 180.0 / PI;
  /* branch stress sigma_b'(1) (d - z) / lambda0, d - z = d i w taub / (1 + i w taub):
   * heat per cycle = T 2 <sigma_b^2> / eta = (2 pi / w) |sigma|^2 / eta */
  const double smag = L->sb1 / L->lam0 * dmag * w * L->taub / sqrt(den);
  *heat = (2.0 * PI / w) * smag * smag / L->eta;
}

/* ---- configurations --------------------------------------------------------- */

static void config(vsc_config *cfg, double v0, double amp, double tau, int inertia) {
  vsc_config_init_seed(cfg, VSC_SEED_CARBON_GREASE);
  cfg->branch[0].tau_s = tau;
  cfg->voltage.waveform = VSC_WAVE_SINE;
  cfg->voltage.peak_V = NAN;
  cfg->voltage.offset_V = v0;
  cfg->voltage.amplitude_V = amp;
  cfg->voltage.frequency_Hz = 1.0;
  cfg->voltage.cycles = 1;
  cfg->geometry.electrode_radius_m = R_E;
  if (inertia) {
    cfg->inertia.density_kg_per_m3 = RHO;
  }
}

static int points(const vsc_config *cfg, const double *f, size_t n, int jobs, vsc_response_point *pts) {
  vsc_response_options o;
  vsc_response_options_default(&o);
  o.jobs = jobs;
  vsc_error err;
  const int rc = vsc_response_run(cfg, f, n, &o, pts, &err);
  if (rc != VSC_OK) {
    fprintf(stderr, "vsc_response_run: %s\n", err.message);
  }
  return rc;
}

/* ---- tests ---------------------------------------------------------------- */

static void test_small_amplitude(int inertia) {
  const double v0 = 2000.0;
  const double tau = 400.0;
  const double f[] = {1e-3, 3e-3, 0.03, 50.0, 300.0, 2000.0};
  const size_t n = inertia ? 6 : 3;
  const double amps[2] = {20.0, 40.0};
  double err_h1[2][6];
  double err_ph[2][6];
  double err_heat[2][6];
  for (int a = 0; a < 2; a++) {
    vsc_config cfg;
    config(&cfg, v0, amps[a], tau, inertia);
    /* the energy quadratures follow the explicit method's estimate: tight */
    cfg.solver.rtol = 1e-11;
    vsc_response_point pts[6];
    CHECK(points(&cfg, f, n, 1, pts) == VSC_OK);
    const linear L = linearise(v0, tau, inertia ? RHO : 0.0);
    for (size_t i = 0; i < n; i++) {
      double h1 = 0.0;
      double ph = 0.0;
      double heat = 0.0;
      linear_response(&L, f[i], amps[a], &h1, &ph, &heat);
      CHECK(pts[i].status == VSC_RESPONSE_OK);
      CHECK(pts[i].floquet_max < 1.0);
      err_h1[a][i] = fabs(pts[i].h1_amplitude - h1) / h1;
      err_ph[a][i] = fabs(pts[i].h1_phase_deg - ph);
      err_heat[a][i] = fabs(pts[i].heat_per_cycle_J_per_m3 - heat) / heat;
      printf("%s A = %2g V, f = %6g Hz: h1 %.9e (linear %.9e, rel %.2e) phase %9.5f (%9.5f) heat %.6e (%.6e, rel "
             "%.2e)\n",
             inertia ? "inertia" : "quasi-static", amps[a], f[i], pts[i].h1_amplitude, h1, err_h1[a][i],
             pts[i].h1_phase_deg, ph, pts[i].heat_per_cycle_J_per_m3, heat, err_heat[a][i]);
    }
  }
  for (size_t i = 0; i < n; i++) {
    /* O(A^2): twice the amplitude, four times the error */
    const double r_h1 = err_h1[1][i] / err_h1[0][i];
    printf("  f = %g Hz: h1 error ratio %.3f, phase error %.2e -> %.2e deg, heat error ratio %.3f\n", f[i], r_h1,
           err_ph[0][i], err_ph[1][i], err_heat[1][i] / err_heat[0][i]);
    CHECK(err_h1[0][i] < 1e-3);
    CHECK(r_h1 > 3.5 && r_h1 < 4.5);
    CHECK(err_heat[0][i] < 1e-3);
    CHECK(err_heat[1][i] / err_heat[0][i] > 3.5 && err_heat[1][i] / err_heat[0][i] < 4.5);
    CHECK(err_ph[0][i] < 0.05);
  }
}

/* A membrane damped strongly by its branch (tau near 1/f0): the limit
 * cycle against 300 cycles of brute force. */
static void test_brute_force(void) {
  vsc_config cfg;
  config(&cfg, 2000.0, 400.0, 2e-3, 1);
  const double f = 200.0;
  vsc_response_point pt;
  CHECK(points(&cfg, &f, 1, 1, &pt) == VSC_OK);
  CHECK(pt.status == VSC_RESPONSE_OK);
  CHECK(pt.inertial == 1);
  cfg.voltage.frequency_Hz = f;
  cfg.voltage.cycles = 300;
  vsc_run_options o;
  vsc_run_options_default(&o);
  o.record_history = 0;
  o.compute_steady = 0;
  o.compute_energy = 1;
  vsc_result *r = NULL;
  vsc_error err;
  CHECK(vsc_run(&cfg, &o, &r, &err) == VSC_OK);
  if (r == NULL) {
    return;
  }
  const vsc_cycle *c = vsc_result_cycle(r, vsc_result_n_cycles(r) - 1);
  const vsc_cycle *c0 = vsc_result_cycle(r, 0);
  printf("brute force, cycle 300 (cycle 1): max %.12f (%.6f), heat %.9e, work %.9e; shooting: max %.12f, min %.12f, "
         "heat %.9e, work %.9e, floquet %.6f, %d periods\n",
         c->max_strain, c0->max_strain, c->dissipation_J_per_m3, c->electrical_work_J_per_m3, pt.strain_max,
         pt.strain_min, pt.heat_per_cycle_J_per_m3, pt.electrical_work_per_cycle_J_per_m3, pt.floquet_max, pt.periods);
  CHECK(fabs(c0->max_strain - c->max_strain) > 1e-4); /* the transient is not trivial */
  CHECK_CLOSE(pt.strain_max, c->max_strain, 0.0, 1e-8);
  CHECK_CLOSE(pt.heat_per_cycle_J_per_m3, c->dissipation_J_per_m3, 1e-6, 0.0);
  CHECK_CLOSE(pt.electrical_work_per_cycle_J_per_m3, pt.heat_per_cycle_J_per_m3, 1e-7, 0.0);
  CHECK(pt.floquet_max < 1.0 && pt.floquet_max > 0.0);
  CHECK(pt.strain_min < pt.strain_mean && pt.strain_mean < pt.strain_max);
  CHECK_CLOSE(pt.strain_amplitude, 0.5 * (pt.strain_max - pt.strain_min), 1e-14, 0.0);
  vsc_result_free(r);
}

/* jobs 1 and 3: the same bytes */
static void test_threads(void) {
  vsc_config cfg;
  config(&cfg, 2000.0, 300.0, 400.0, 1);
  const double f[] = {0.01, 10.0, 900.0};
  vsc_response_point a[3];
  vsc_response_point b[3];
  memset(a, 0, sizeof a);
  memset(b, 0, sizeof b);
  CHECK(points(&cfg, f, 3, 1, a) == VSC_OK);
  CHECK(points(&cfg, f, 3, 3, b) == VSC_OK);
  int same = 1;
  for (int i = 0; i < 3; i++) {
    same &= memcmp(&a[i].strain_mean, &b[i].strain_mean, sizeof(double) * 12) == 0;
    same &= a[i].floquet_max == b[i].floquet_max;
  }
  CHECK(same);
}

/* The inertial model at 1 Hz (f0 ~ 750 Hz) against the quasi-static one:
 * the inertial force is (f/f0)^2 ~ 2e-6 of the elastic one. */
static void test_low_frequency_limit(void) {
  vsc_config cfg;
  config(&cfg, 2000.0, 300.0, 400.0, 1);
  const double f = 1.0;
  vsc_response_point pi;
  vsc_response_point pq;
  CHECK(points(&cfg, &f, 1, 1, &pi) == VSC_OK);
  cfg.inertia.density_kg_per_m3 = NAN;
  CHECK(points(&cfg, &f, 1, 1, &pq) == VSC_OK);
  double f0 = 0.0;
  cfg.inertia.density_kg_per_m3 = RHO;
  CHECK(vsc_response_natural_frequency(&cfg, &f0, NULL) == VSC_OK);
  const double ratio = (f / f0) * (f / f0);
  const double d = fabs(pi.h1_amplitude - pq.h1_amplitude) / pq.h1_amplitude;
  printf("1 Hz: inertial h1 %.12e, quasi-static %.12e: rel %.3e, (f/f0)^2 = %.3e\n", pi.h1_amplitude, pq.h1_amplitude,
         d, ratio);
  CHECK(pi.inertial == 1 && pq.inertial == 0);
  CHECK(d < 10.0 * ratio);
  CHECK_CLOSE(pi.strain_mean, pq.strain_mean, 0.0, 1e-7);
}

/* A Gent membrane without a branch, driven across its fold: snap-throughs
 * out and back, recorded, and the run goes on; neo-Hookean runs away. */
static void test_snap_through(void) {
  vsc_config cfg;
  vsc_config_init_seed(&cfg, VSC_SEED_CARBON_GREASE);
  /* a weak, fast branch damps the ringing after each snap within a few
   * of its periods */
  cfg.branch[0].spring.mu_Pa = 2e3;
  cfg.branch[0].spring.jlim = 300.0;
  cfg.branch[0].tau_s = 2e-4;
  cfg.equilibrium.jlim = 300.0;
  double vc = 0.0;
  double lc = 0.0;
  int exists = 0;
  /* the fast branch is relaxed on the drive's time scale */
  CHECK(vsc_critical_voltage(&cfg, VSC_QS_RELAXED, &exists, &vc, &lc, NULL) == VSC_OK && exists);
  cfg.voltage.waveform = VSC_WAVE_SINE;
  cfg.voltage.peak_V = NAN;
  cfg.voltage.offset_V = 0.9 * vc;
  cfg.voltage.amplitude_V = 0.2 * vc;
  cfg.voltage.frequency_Hz = 5.0;
  cfg.voltage.cycles = 2;
  cfg.geometry.electrode_radius_m = R_E;
  cfg.inertia.density_kg_per_m3 = RHO;
  vsc_run_options o;
  vsc_run_options_default(&o);
  o.compute_steady = 0;
  o.compute_energy = 1;
  vsc_result *r = NULL;
  vsc_error err;
  const int rc = vsc_run(&cfg, &o, &r, &err);
  CHECK(rc == VSC_OK);
  if (r == NULL) {
    fprintf(stderr, "snap-through run: %s\n", err.message);
    return;
  }
  const size_t ns = vsc_result_n_snap_throughs(r);
  printf("snap-through: fold %.2f V at stretch %.4f; %zu events:", vc, lc, ns);
  for (size_t i = 0; i < ns; i++) {
    const vsc_snap_through *s = vsc_result_snap_through(r, i);
    printf(" [t %.5f s, %.1f V, %s, stretch %.4f]", s->time_s, s->voltage_V, s->direction ? "back" : "out", s->stretch);
  }
  printf("\n");
  /* out of the lower basin and back, alternately (the ringing after a
   * snap-back can carry the membrane over the saddle once more), both in
   * every cycle; the first near the fold, after the quasi-static pull-in */
  CHECK(ns >= 4);
  int out_in[2][2] = {{0, 0}, {0, 0}};
  for (size_t i = 0; i < ns; i++) {
    const vsc_snap_through *s = vsc_result_snap_through(r, i);
    CHECK(s->direction == (i % 2 == 0 ? 0 : 1));
    if (s->cycle >= 1 && s->cycle <= 2) {
      out_in[s->cycle - 1][s->direction] = 1;
    }
  }
  CHECK(out_in[0][0] && out_in[0][1] && out_in[1][0] && out_in[1][1]);
  if (ns > 0) {
    const vsc_snap_through *s0 = vsc_result_snap_through(r, 0);
    CHECK(s0->voltage_V > vc);
    CHECK(fabs(s0->stretch - lc) < 0.02 * lc);
  }
  CHECK(vsc_result_n_cycles(r) == 2);
  CHECK(vsc_result_cycle(r, 0)->max_strain > (lc / LP) * (lc / LP) - 1.0);
  /* the balance with the kinetic energy, every cycle */
  for (int i = 0; i < vsc_result_n_cycles(r); i++) {
    const vsc_cycle *c = vsc_result_cycle(r, i);
    const double big = fmax(fabs(c->electrical_work_J_per_m3), fabs(c->stored_energy_change_J_per_m3));
    const double bal = c->electrical_work_J_per_m3 + c->mechanical_work_J_per_m3 - c->stored_energy_change_J_per_m3 -
                       c->dissipation_J_per_m3;
    printf("  cycle %d: balance %.3e of %.3e\n", c->cycle, bal, big);
    CHECK(fabs(bal) < 1e-6 * big);
  }
  vsc_result_free(r);
  /* neo-Hookean past its fold: unbounded */
  cfg.equilibrium.model = VSC_SPRING_NEO_HOOKEAN;
  cfg.branch[0].spring.model = VSC_SPRING_NEO_HOOKEAN;
  CHECK(vsc_critical_voltage(&cfg, VSC_QS_RELAXED, &exists, &vc, &lc, NULL) == VSC_OK && exists);
  cfg.voltage.offset_V = 0.9 * vc;
  cfg.voltage.amplitude_V = 0.2 * vc;
  r = NULL;
  CHECK(vsc_run(&cfg, &o, &r, &err) == VSC_INSTABILITY);
  if (r) {
    const vsc_instability *in = vsc_result_instability(r);
    printf("neo-Hookean: %s at t %.6f s, V %.1f V, stretch %.3f\n",
           in->kind == VSC_INSTAB_RUNAWAY ? "runaway" : "other", in->time_s, in->voltage_V, in->stretch);
    CHECK(in->kind == VSC_INSTAB_RUNAWAY);
    CHECK_CLOSE(in->stretch, VSC_RUNAWAY_RATIO * LP, 1e-6, 0.0);
    CHECK(vsc_result_n_snap_throughs(r) == 1);
    vsc_result_free(r);
  }
}

/* The energy balance per cycle with inertia behind a series resistance,
 * tight tolerances. */
static void test_energy_resistance(void) {
  vsc_config cfg;
  config(&cfg, 2000.0, 500.0, 0.01, 1);
  cfg.voltage.frequency_Hz = 300.0;
  cfg.voltage.cycles = 10;
  cfg.circuit.resistance_ohm = 1e6;
  cfg.solver.rtol = 1e-11;
  cfg.solver.atol = 1e-14;
  vsc_run_options o;
  vsc_run_options_default(&o);
  o.compute_energy = 1;
  vsc_result *r = NULL;
  vsc_error err;
  CHECK(vsc_run(&cfg, &o, &r, &err) == VSC_OK);
  if (r == NULL) {
    fprintf(stderr, "%s\n", err.message);
    return;
  }
  double worst = 0.0;
  for (int i = 0; i < vsc_result_n_cycles(r); i++) {
    const vsc_cycle *c = vsc_result_cycle(r, i);
    const double big = fmax(fabs(c->electrical_work_J_per_m3), fabs(c->stored_energy_change_J_per_m3));
    const double bal = c->electrical_work_J_per_m3 + c->mechanical_work_J_per_m3 - c->stored_energy_change_J_per_m3 -
                       c->dissipation_J_per_m3;
    worst = fmax(worst, fabs(bal) / big);
  }
  const vsc_steady *st = vsc_result_steady(r);
  printf("resistance 1 MOhm, 300 Hz: worst imbalance %.3e; steady %d, heat %.9e, work %.9e, resistor %.6e, film "
         "peak %.3f V\n",
         worst, st->found, st->dissipation_J_per_m3, st->electrical_work_J_per_m3, st->resistor_heat_J_per_m3,
         st->film_peak_V);
  CHECK(worst < 1e-8);
  CHECK(st->found);
  CHECK_CLOSE(st->electrical_work_J_per_m3, st->dissipation_J_per_m3, 1e-6, 0.0);
  CHECK(st->film_peak_V < 2500.0 && st->resistor_heat_J_per_m3 > 0.0);
  vsc_result_free(r);
}

static void test_errors(void) {
  vsc_config cfg;
  config(&cfg, 2000.0, 100.0, 400.0, 1);
  vsc_response_point pt;
  vsc_error err;
  double f = -1.0;
  CHECK(vsc_response_run(&cfg, &f, 1, NULL, &pt, &err) == VSC_EINVAL);
  f = 10.0;
  cfg.voltage.waveform = VSC_WAVE_TRIANGLE;
  cfg.voltage.peak_V = 1000.0;
  cfg.voltage.ramp_V_per_s = 100.0;
  CHECK(vsc_response_run(&cfg, &f, 1, NULL, &pt, &err) == VSC_EINVAL);
  CHECK(strstr(err.message, "sine") != NULL);
  /* a sine in both forms is refused */
  config(&cfg, 2000.0, 100.0, 400.0, 1);
  cfg.voltage.peak_V = 1000.0;
  CHECK(vsc_config_validate(&cfg, &err) == VSC_EINVAL);
  CHECK(strstr(err.message, "not both") != NULL);
  /* inertia needs the electrode radius */
  config(&cfg, 2000.0, 100.0, 400.0, 1);
  cfg.geometry.electrode_radius_m = NAN;
  CHECK(vsc_config_validate(&cfg, &err) == VSC_EMISSING);
  /* and a solid electrode its density */
  config(&cfg, 2000.0, 100.0, 400.0, 1);
  cfg.electrode_thickness_m = 0.5e-3;
  CHECK(vsc_config_validate(&cfg, &err) == VSC_EMISSING && strcmp(err.key, "electrode.density") == 0);
  /* no inertia: no natural frequency */
  config(&cfg, 2000.0, 100.0, 400.0, 0);
  double f0 = 0.0;
  CHECK(vsc_response_natural_frequency(&cfg, &f0, NULL) == VSC_OK && isnan(f0));
}

int main(void) {
  test_errors();
  test_small_amplitude(0);
  test_small_amplitude(1);
  test_brute_force();
  test_threads();
  test_low_frequency_limit();
  test_snap_through();
  test_energy_resistance();
  VTEST_DONE();
}
