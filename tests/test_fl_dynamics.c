/* Finite-linear branches with inertia and in the frequency response
 * (issue 13 on issue 12's models; docs/dynamics.md):
 *  - small amplitude: a finite-linear branch (G, tau) and a maxwell branch
 *    with a neo-Hookean spring (mu = G, time 6 tau) have the same
 *    linearisation about any relaxed state (docs/model.md, "Finite-linear
 *    branches"), so the responses of Wang et al.'s model and of that
 *    maxwell twin, with inertia, differ by O(amplitude^2): the gap in h1
 *    and in the heat per cycle quarters when the amplitude halves, through
 *    the viscoelastic transition, the flat part and the resonance (the
 *    branches made 100 times faster, so that the transition is at Hz, not
 *    mHz, where an inertial period costs millions of steps); the natural
 *    frequencies (branches frozen at rest, where the two stresses are
 *    G (r^2 - r^-4) both) agree to rounding;
 *  - the low-frequency limit: the inertial run of a smooth drive (the
 *    raised cosine) equals the quasi-static run to O((f/f0)^2) (the gap
 *    quadruples when f doubles), and the inertial response's h1 the
 *    quasi-static one's; the same for the circular membrane with inertia;
 *  - the energy balance per cycle with inertia and finite-linear branches,
 *    the kinetic energy and the branches' dissipation in it, with and
 *    without a series resistance, both geometries; the limit cycle's heat
 *    per cycle equals its electrical work; floquet_max < 1. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "checks.h"
#include "viscodea/viscodea.h"
#include "vtest.h"

#define RHO 1000.0 /* kg/m^3, Wang et al. */
#define R_E 0.01   /* electrode radius after prestretch, m */

/* Wang et al.'s VHB 4910 (examples/vhb4910-wang2016.ini) with inertia,
 * a bias-plus-signal sine; twin: each finite-linear branch (G, tau) as a
 * neo-Hookean maxwell branch (G, 6 tau). */
static void wang(vsc_config *c, double amp_V, int twin) {
  vsc_config_init_seed(c, VSC_SEED_CARBON_GREASE);
  c->prestretch = 4.0;
  c->permittivity_F_per_m = NAN;
  c->relative_permittivity = 4.8;
  c->equilibrium.model = VSC_SPRING_ARRUDA_BOYCE;
  c->equilibrium.mu_Pa = 15.36e3;
  c->equilibrium.jlim = NAN;
  c->equilibrium.lambda_lock = 5.99;
  c->n_branches = 3;
  c->branch[0] = checks_fl_branch("b1", 26.06e3, 0.6074);
  c->branch[1] = checks_fl_branch("b2", 26.53e3, 6.56);
  c->branch[2] = checks_fl_branch("b3", 10.83e3, 61.25);
  if (twin) {
    for (int b = 0; b < 3; b++) {
      c->branch[b].kind = VSC_BRANCH_MAXWELL;
      c->branch[b].tau_s *= 6.0;
    }
  }
  c->voltage.waveform = VSC_WAVE_SINE;
  c->voltage.peak_V = NAN;
  c->voltage.offset_V = 2000.0;
  c->voltage.amplitude_V = amp_V;
  c->voltage.frequency_Hz = 1.0;
  c->voltage.cycles = 1;
  c->geometry.electrode_radius_m = R_E;
  c->inertia.density_kg_per_m3 = RHO;
}

static int points(const vsc_config *cfg, const double *f, size_t n, double qs_ratio, vsc_response_point *pts) {
  vsc_response_options o;
  vsc_response_options_default(&o);
  o.qs_ratio = qs_ratio;
  vsc_error err;
  const int rc = vsc_response_run(cfg, f, n, &o, pts, &err);
  if (rc != VSC_OK) {
    fprintf(stderr, "vsc_response_run: %s\n", err.message);
  }
  return rc;
}

/* ---- small amplitude: the maxwell twin --------------------------------- */

#define N_TWIN 3

/* Wang et al.'s model (twin: its maxwell twin) with the branches' times
 * divided by 100: b1's transition near 1 / (2 pi 6 tau) = 4.4 Hz. */
static void wang_fast(vsc_config *c, double amp_V, int twin) {
  wang(c, amp_V, twin);
  for (int b = 0; b < c->n_branches; b++) {
    c->branch[b].tau_s *= 0.01;
  }
}

static void test_twin(void) {
  vsc_config c;
  wang(&c, 20.0, 0);
  double f0 = 0.0;
  double f0_twin = 0.0;
  CHECK(vsc_response_natural_frequency(&c, &f0, NULL) == VSC_OK);
  vsc_config t;
  wang(&t, 20.0, 1);
  CHECK(vsc_response_natural_frequency(&t, &f0_twin, NULL) == VSC_OK);
  printf("natural frequency: finite-linear %.12g Hz, maxwell twin %.12g Hz\n", f0, f0_twin);
  CHECK_CLOSE(f0, f0_twin, 1e-12, 0.0);
  CHECK(f0 > 100.0 && f0 < 1e4);
  /* the transition of the fastest branch, the flat part, the resonance */
  const double f[N_TWIN] = {4.0, 60.0, 0.97 * f0};
  const double amps[2] = {20.0, 40.0};
  double gap_h1[2][N_TWIN];
  double gap_heat[2][N_TWIN];
  for (int a = 0; a < 2; a++) {
    vsc_response_point pf[N_TWIN];
    vsc_response_point pm[N_TWIN];
    wang_fast(&c, amps[a], 0);
    wang_fast(&t, amps[a], 1);
    CHECK(points(&c, f, N_TWIN, 1e9, pf) == VSC_OK);
    CHECK(points(&t, f, N_TWIN, 1e9, pm) == VSC_OK);
    for (int i = 0; i < N_TWIN; i++) {
      CHECK(pf[i].status == VSC_RESPONSE_OK && pm[i].status == VSC_RESPONSE_OK);
      CHECK(pf[i].inertial == 1 && pf[i].floquet_max < 1.0);
      if (f[i] < f0) {
        /* above f0 the loss is tiny and the work a difference of far
         * larger charging integrals (docs/dynamics.md, "Verification") */
        CHECK_CLOSE(pf[i].heat_per_cycle_J_per_m3, pf[i].electrical_work_per_cycle_J_per_m3, 1e-5, 0.0);
      }
      gap_h1[a][i] = fabs(pf[i].h1_amplitude - pm[i].h1_amplitude) / pm[i].h1_amplitude;
      gap_heat[a][i] = fabs(pf[i].heat_per_cycle_J_per_m3 - pm[i].heat_per_cycle_J_per_m3) /
                       pm[i].heat_per_cycle_J_per_m3;
      printf("%4.0f V, %9.4g Hz: h1 %.9e / twin %.9e (gap %.2e), phase %.4f / %.4f deg, heat %.6e / %.6e "
             "(gap %.2e)\n",
             amps[a], f[i], pf[i].h1_amplitude, pm[i].h1_amplitude, gap_h1[a][i], pf[i].h1_phase_deg,
             pm[i].h1_phase_deg, pf[i].heat_per_cycle_J_per_m3, pm[i].heat_per_cycle_J_per_m3, gap_heat[a][i]);
      CHECK_CLOSE(pf[i].h1_phase_deg, pm[i].h1_phase_deg, 0.0, 0.5);
    }
  }
  for (int i = 0; i < N_TWIN; i++) {
    const double r1 = gap_h1[1][i] / gap_h1[0][i];
    const double r2 = gap_heat[1][i] / gap_heat[0][i];
    printf("%9.4g Hz: twice the amplitude, the gaps x %.3f (h1), x %.3f (heat)\n", f[i], r1, r2);
    CHECK(gap_h1[0][i] < 1e-2 && gap_heat[0][i] < 1e-2);
    CHECK(r1 > 3.0 && r1 < 5.0);
    CHECK(r2 > 3.0 && r2 < 5.0);
  }
}

/* ---- the low-frequency limit -------------------------------------------- */

/* Largest |max strain| and |residual strain| gap of two runs' cycles, as
 * a fraction of the largest max strain. */
static double run_gap(const vsc_config *a, const vsc_config *b) {
  vsc_result *ra = checks_run(a, 0, 0, 0);
  vsc_result *rb = checks_run(b, 0, 0, 0);
  double gap = results_distance(ra, rb, 0);
  if (ra != NULL) {
    gap /= vsc_result_cycle(ra, 0)->max_strain;
  }
  vsc_result_free(ra);
  vsc_result_free(rb);
  return gap;
}

static void test_run_limit(void) {
  vsc_config c;
  wang(&c, 0.0, 0);
  double f0 = 0.0;
  CHECK(vsc_response_natural_frequency(&c, &f0, NULL) == VSC_OK);
  /* the raised cosine 0 -> 4 kV -> 0 (the preset's peak): smooth from rest */
  c.voltage.offset_V = NAN;
  c.voltage.amplitude_V = NAN;
  c.voltage.peak_V = 4000.0;
  c.voltage.cycles = 2;
  c.solver.rtol = 1e-11;
  c.solver.atol = 1e-13;
  const double f[2] = {f0 / 200.0, f0 / 100.0};
  double gap[2];
  for (int i = 0; i < 2; i++) {
    vsc_config q = c;
    c.voltage.frequency_Hz = f[i];
    q = c;
    q.inertia.density_kg_per_m3 = NAN;
    gap[i] = run_gap(&c, &q);
    printf("raised cosine at f0/%.0f: inertial against quasi-static runs, gap %.3e of the max strain, (f/f0)^2 "
           "%.3e\n",
           f0 / f[i], gap[i], (f[i] / f0) * (f[i] / f0));
  }
  CHECK(gap[0] < 10.0 * (f[0] / f0) * (f[0] / f0));
  CHECK(gap[1] / gap[0] > 3.0 && gap[1] / gap[0] < 5.0);
}

/* The inertial response of c (with [inertia]) at f0/k[0] and f0/k[1]
 * against the quasi-static one's: the gap in h1 at most bound (f/f0)^2 at
 * the lower, and falling as (f/f0)^2. */
static void limit_gaps(vsc_config *c, const char *what, const double k[2], double bound) {
  double f0 = 0.0;
  CHECK(vsc_response_natural_frequency(c, &f0, NULL) == VSC_OK);
  const double f[2] = {f0 / k[0], f0 / k[1]};
  vsc_response_point pi[2];
  vsc_response_point pq[2];
  CHECK(points(c, f, 2, 1e9, pi) == VSC_OK);
  const double rho = c->inertia.density_kg_per_m3;
  c->inertia.density_kg_per_m3 = NAN;
  CHECK(points(c, f, 2, 0.0, pq) == VSC_OK);
  c->inertia.density_kg_per_m3 = rho;
  double gap[2];
  for (int i = 0; i < 2; i++) {
    CHECK(pi[i].status == VSC_RESPONSE_OK && pq[i].status == VSC_RESPONSE_OK);
    CHECK(pi[i].inertial == 1 && pq[i].inertial == 0 && pi[i].floquet_max < 1.0);
    gap[i] = fabs(pi[i].h1_amplitude - pq[i].h1_amplitude) / pq[i].h1_amplitude;
    printf("%s, f0 %.6g Hz, at f0/%.0f: inertial h1 %.12e, quasi-static %.12e, gap %.3e, (f/f0)^2 %.3e\n", what, f0,
           k[i], pi[i].h1_amplitude, pq[i].h1_amplitude, gap[i], 1.0 / (k[i] * k[i]));
  }
  CHECK(gap[0] < bound / (k[0] * k[0]));
  CHECK(gap[1] / gap[0] > 3.0 && gap[1] / gap[0] < 5.0);
}

static void test_response_limit(void) {
  vsc_config c;
  wang(&c, 300.0, 0);
  /* (lower, f0/400: the inertial period needs more than the default
   * solver.max_steps with this material, maxwell twin alike: the point
   * says so, status failed) */
  const double k[2] = {200.0, 100.0};
  limit_gaps(&c, "homogeneous response", k, 10.0);
}

/* The circular membrane with inertia: the seed's Gent springs with a
 * finite-linear branch beside its maxwell one. */
static void circular(vsc_config *c) {
  vsc_config_init_seed(c, VSC_SEED_CARBON_GREASE);
  c->n_branches = 2;
  c->branch[1] = checks_fl_branch("fl", 20e3, 0.05);
  c->geometry.shape = VSC_SHAPE_CIRCULAR;
  c->geometry.electrode_radius_m = R_E;
  c->geometry.ring_radius_m = 0.03;
  c->geometry.elements = 16;
  c->inertia.density_kg_per_m3 = 960.0;
  c->voltage.waveform = VSC_WAVE_SINE;
  c->voltage.peak_V = NAN;
  c->voltage.offset_V = 2000.0;
  c->voltage.amplitude_V = 200.0;
  c->voltage.frequency_Hz = 10.0;
  c->voltage.cycles = 1;
}

static void test_circular_limit(void) {
  vsc_config c;
  circular(&c);
  c.geometry.elements = 8; /* the limit holds for any mesh; the cost grows with its stiffest mode */
  const double k[2] = {40.0, 20.0};
  limit_gaps(&c, "circular response", k, 2.0);
}

/* ---- the history's columns ------------------------------------------------ */

/* Every history column of an inertial run is a column of the schema
 * (VSC_GROUP_HISTORY), the branches' xi/xi3 and the rate last. */
static void test_history_columns(void) {
  vsc_config c;
  for (int shape = 0; shape < 2; shape++) {
    if (shape) {
      circular(&c);
    } else {
      wang(&c, 300.0, 0);
    }
    c.voltage.frequency_Hz = 200.0;
    c.voltage.cycles = 1;
    vsc_result *r = checks_run(&c, 0, 0, 1);
    if (r == NULL) {
      continue;
    }
    const size_t n = vsc_result_history_cols(r);
    for (size_t j = 0; j < n; j++) {
      CHECK(vsc_schema_match(VSC_GROUP_HISTORY, vsc_result_history_name(r, j), NULL, 0) >= 0);
    }
    CHECK(strcmp(vsc_result_history_name(r, n - 1), shape ? "edge_velocity_m_per_s" : "stretch_rate_per_s") == 0);
    CHECK(strcmp(vsc_result_history_name(r, 4), shape ? "xi_fl" : "xi3_b1") == 0);
    vsc_result_free(r);
  }
}

/* ---- energy -------------------------------------------------------------- */

static void test_energy(void) {
  vsc_config c;
  wang(&c, 500.0, 0);
  c.branch[0].tau_s = 0.002; /* a branch that damps on the membrane's time scale */
  c.voltage.frequency_Hz = 300.0;
  c.voltage.cycles = 10;
  c.solver.rtol = 1e-11;
  c.solver.atol = 1e-14;
  for (int rc = 0; rc < 2; rc++) {
    c.circuit.resistance_ohm = rc ? 1e6 : 0.0;
    const double worst = run_worst_imbalance(&c);
    printf("homogeneous with inertia, finite-linear, %s: worst imbalance %.3e\n", rc ? "1 MOhm" : "no resistance",
           worst);
    CHECK(worst < 1e-8);
  }
  circular(&c);
  c.branch[1].tau_s = 0.002;
  c.voltage.frequency_Hz = 100.0;
  c.voltage.cycles = 3;
  c.solver.rtol = 1e-12;
  c.solver.atol = 1e-14;
  const double worst = run_worst_imbalance(&c);
  printf("circular with inertia, finite-linear: worst imbalance %.3e\n", worst);
  CHECK(worst < 1e-8);
}

int main(void) {
  test_twin();
  test_run_limit();
  test_response_limit();
  test_circular_limit();
  test_history_columns();
  test_energy();
  VTEST_DONE();
}
