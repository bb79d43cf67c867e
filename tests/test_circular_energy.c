/* Energy accounting of the circular actuator (geometry.shape = circular),
 * per unit reference volume of the electroded disc (pi A^2 H0):
 *  - the balance electrical work = stored-energy change + dissipation (the
 *    ring is fixed: no mechanical work) for every cycle, to 1e-8 of the
 *    largest term at rtol 1e-13, at several voltages, both seed electrodes,
 *    two branches, a sine and a branch near its Gent limit; the terms are computed independently
 *    (quadratures of q dV and of the 2-D dashpot dissipation, the stored
 *    energy from the equilibria at the cycle's ends), and the imbalance
 *    falls with the tolerance. (At rtol 1e-11 it is 1e-8 at 4 kV but 1e-7
 *    at 2 kV: the electrical work, a difference of charging and discharging
 *    works ~1e3 times larger at 2 kV, is accurate to ~6 rtol of those.);
 *  - the element dissipation against the homogeneous 2 sigma^2 / eta at
 *    an equibiaxial element, and against -dW/dxi . dxi/dt with dW/dxi by
 *    central differences of the Gent energy written here, off it;
 *  - a closed elastic cycle returns all the work; in the limit cycle the
 *    dissipation equals the electrical work; accounting off gives NaN. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "circular.h"
#include "spring.h"
#include "viscodea/viscodea.h"
#include "vtest.h"

static void seed_circular(vsc_config *c, vsc_seed_case which) {
  vsc_config_init_seed(c, which);
  c->geometry.shape = VSC_SHAPE_CIRCULAR;
  c->geometry.electrode_radius_m = 0.010;
  c->geometry.ring_radius_m = 0.030;
  c->geometry.elements = 16;
}

static void tight(vsc_config *cfg) {
  cfg->solver.rtol = 1e-13;
  cfg->solver.atol = 1e-16;
}

/* Worst |We + Wm - dF - D| / largest term over the cycles of a run. */
static double worst_balance(const vsc_config *cfg, const char *what, int *n_cycles) {
  vsc_run_options o;
  vsc_run_options_default(&o);
  o.record_history = 0;
  o.compute_steady = 0;
  o.record_profiles = 0;
  o.compute_energy = 1;
  vsc_result *r = NULL;
  vsc_error err;
  if (vsc_run(cfg, &o, &r, &err) != VSC_OK) {
    fprintf(stderr, "%s: %s\n", what, err.message);
    CHECK(0);
    return INFINITY;
  }
  double worst = 0.0;
  *n_cycles = vsc_result_n_cycles(r);
  for (int i = 0; i < *n_cycles; i++) {
    const vsc_cycle *c = vsc_result_cycle(r, i);
    const double we = c->electrical_work_J_per_m3;
    const double df = c->stored_energy_change_J_per_m3;
    const double d = c->dissipation_J_per_m3;
    CHECK(c->mechanical_work_J_per_m3 == 0.0);
    CHECK(d > 0.0);
    const double scale = fmax(fabs(we), fmax(fabs(df), fabs(d)));
    worst = fmax(worst, fabs(we - df - d) / scale);
  }
  const vsc_cycle *c1 = vsc_result_cycle(r, 0);
  const vsc_cycle *cn = vsc_result_cycle(r, *n_cycles - 1);
  const double vol = vsc_config_active_volume_m3(cfg);
  printf("%-26s cycle 1: We %.6f dF %.6f D %.6f J/m^3 (We %.4e J); last: D %.6f J/m^3; "
         "worst |imbalance|/max term %.2e over %d cycles\n",
         what, c1->electrical_work_J_per_m3, c1->stored_energy_change_J_per_m3, c1->dissipation_J_per_m3,
         c1->electrical_work_J_per_m3 * vol, cn->dissipation_J_per_m3, worst, *n_cycles);
  vsc_result_free(r);
  return worst;
}

static void test_balance(void) {
  int n = 0;
  vsc_config cfg;
  const double volts[3] = {2000.0, 3000.0, 4000.0};
  for (int w = 0; w < 2; w++) {
    for (int k = 0; k < 3; k++) {
      seed_circular(&cfg, w ? VSC_SEED_CARBON_GREASE : VSC_SEED_HYDROGEL);
      tight(&cfg);
      cfg.voltage.cycles = 4;
      cfg.voltage.peak_V = volts[k];
      char what[64];
      snprintf(what, sizeof what, "%s %.0f V", w ? "grease" : "hydrogel", volts[k]);
      CHECK(worst_balance(&cfg, what, &n) < 1e-8);
      CHECK(n == 4);
    }
  }
  /* several branches, one fast */
  seed_circular(&cfg, VSC_SEED_HYDROGEL);
  tight(&cfg);
  cfg.voltage.cycles = 3;
  cfg.n_branches = 2;
  snprintf(cfg.branch[1].name, sizeof cfg.branch[1].name, "fast");
  cfg.branch[1].spring = (vsc_spring){.model = VSC_SPRING_NEO_HOOKEAN, .mu_Pa = 10e3, .jlim = NAN};
  cfg.branch[1].tau_s = 3.0;
  CHECK(worst_balance(&cfg, "two branches", &n) < 1e-8);
  /* a sine: the charge and discharge follow a smooth V(t) */
  seed_circular(&cfg, VSC_SEED_CARBON_GREASE);
  tight(&cfg);
  cfg.voltage.waveform = VSC_WAVE_SINE;
  cfg.voltage.frequency_Hz = 0.05;
  cfg.voltage.cycles = 3;
  CHECK(worst_balance(&cfg, "sine", &n) < 1e-8);
  /* a branch close to its Gent limit (jlim 0.05) at 7 kV: the stored
   * energy at the cycle's end is solved from a warm start close to its
   * root (a Newton iteration from the cycle's start left the admissible
   * range and the run failed with "no mechanical equilibrium"), at the
   * default tolerances and at tight ones */
  for (int k = 0; k < 2; k++) {
    seed_circular(&cfg, VSC_SEED_CARBON_GREASE);
    cfg.geometry.elements = 0; /* the default mesh */
    if (k) {
      tight(&cfg);
    }
    cfg.voltage.cycles = 1;
    cfg.voltage.peak_V = 7000.0;
    cfg.branch[0].spring.jlim = 0.05;
    const double e = worst_balance(&cfg, k ? "stiff branch, tight" : "stiff branch, defaults", &n);
    CHECK(n == 1);
    CHECK(e < (k ? 1e-8 : 1e-5));
  }
}

/* The imbalance is the integration error: it falls with the tolerance. */
static void test_convergence(void) {
  vsc_config cfg;
  seed_circular(&cfg, VSC_SEED_HYDROGEL);
  cfg.voltage.peak_V = 2000.0;
  cfg.voltage.cycles = 2;
  int n = 0;
  double e[3];
  for (int k = 0; k < 3; k++) {
    cfg.solver.rtol = 1e-9 * pow(1e-2, k);
    cfg.solver.atol = 1e-12 * pow(1e-2, k);
    char what[64];
    snprintf(what, sizeof what, "2000 V, rtol %.0e", cfg.solver.rtol);
    e[k] = worst_balance(&cfg, what, &n);
  }
  CHECK(e[1] < 0.1 * e[0]);
  CHECK(e[2] < 0.1 * e[1]);
}

/* Gent energy in principal stretches, written here from its definition. */
static double w_gent(const vsc_spring *s, double b1, double b2) {
  const double i1 = b1 * b1 + b2 * b2 + 1.0 / (b1 * b1 * b2 * b2);
  if (s->model == VSC_SPRING_NEO_HOOKEAN) {
    return 0.5 * s->mu_Pa * (i1 - 3.0);
  }
  return -0.5 * s->mu_Pa * s->jlim * log(1.0 - (i1 - 3.0) / s->jlim);
}

static void test_element_dissipation(void) {
  vsc_config c;
  seed_circular(&c, VSC_SEED_HYDROGEL);
  c.n_branches = 2;
  snprintf(c.branch[1].name, sizeof c.branch[1].name, "fast");
  c.branch[1].spring = (vsc_spring){.model = VSC_SPRING_NEO_HOOKEAN, .mu_Pa = 10e3, .jlim = NAN};
  c.branch[1].tau_s = 3.0;
  vsc_circ *m = NULL;
  CHECK(vsc_circ_alloc(&c, &m, NULL) == VSC_OK);
  if (m == NULL) {
    return;
  }
  /* equibiaxial (the centre element): sum_b 2 sigma_b^2 / eta_b with the
   * homogeneous model's equibiaxial stress sigma_b(lambda / xi_b) */
  const double lam = 3.4;
  double xi[4] = {3.1, 3.1, 2.7, 2.7};
  double rate[4];
  double d = 0.0;
  CHECK(vsc_circ_rates(m, 0, lam, lam, xi, 4000.0, 0.0, rate, NULL, &d) == 0);
  double dh = 0.0;
  for (int b = 0; b < 2; b++) {
    const double sigma = vsc_spring_stress(&c.branch[b].spring, lam / xi[2 * b]);
    const double eta = c.branch[b].tau_s * c.branch[b].spring.mu_Pa;
    dh += 2.0 * sigma * sigma / eta;
  }
  printf("equibiaxial element: dissipation %.12e W/m^3, homogeneous 2 sigma^2/eta %.12e\n", d, dh);
  CHECK(dh > 0.0);
  CHECK_CLOSE(d, dh, 1e-13, 0.0);
  /* off equibiaxial: -dW/dxi . dxi/dt, dW/dxi by central differences */
  const double l1 = 2.6;
  const double l2 = 3.9;
  double x2[4] = {2.9, 3.3, 2.4, 3.5};
  CHECK(vsc_circ_rates(m, 3, l1, l2, x2, 4000.0, 0.0, rate, NULL, &d) == 0);
  double fd = 0.0;
  for (int b = 0; b < 2; b++) {
    for (int i = 0; i < 2; i++) {
      const double h = 1e-6;
      double xp[2] = {x2[2 * b], x2[2 * b + 1]};
      double xm[2] = {x2[2 * b], x2[2 * b + 1]};
      xp[i] += h;
      xm[i] -= h;
      const vsc_spring *sp = &c.branch[b].spring;
      const double dw = (w_gent(sp, l1 / xp[0], l2 / xp[1]) - w_gent(sp, l1 / xm[0], l2 / xm[1])) / (2.0 * h);
      fd -= dw * rate[2 * b + i];
    }
  }
  printf("general element: dissipation %.12e W/m^3, -dW/dxi . dxi/dt by differences %.12e\n", d, fd);
  CHECK(d > 0.0);
  CHECK_CLOSE(d, fd, 1e-7, 0.0);
  /* the disc's weights sum to 1 (its reference volume is pi A^2 H0) */
  double ws = 0.0;
  for (int e = 0; e < m->ne_disc; e++) {
    ws += vsc_circ_weight(m, e);
  }
  CHECK_CLOSE(ws, 1.0, 1e-14, 0.0);
  vsc_circ_free(m);
}

static void test_elastic_and_limit_cycle(void) {
  vsc_run_options on;
  vsc_run_options_default(&on);
  on.compute_energy = 1;
  on.record_history = 0;
  on.record_profiles = 0;
  vsc_config cfg;
  seed_circular(&cfg, VSC_SEED_HYDROGEL);
  tight(&cfg);
  cfg.n_branches = 0;
  cfg.voltage.cycles = 2;
  vsc_result *r = NULL;
  vsc_error err;
  CHECK(vsc_run(&cfg, &on, &r, &err) == VSC_OK);
  if (r) {
    const vsc_cycle *c = vsc_result_cycle(r, 1);
    printf("elastic closed cycle: We %.3e dF %.3e D %.3e J/m^3\n", c->electrical_work_J_per_m3,
           c->stored_energy_change_J_per_m3, c->dissipation_J_per_m3);
    /* the charging work is ~ 1e4 J/m^3; a closed elastic cycle returns it */
    CHECK_CLOSE(c->electrical_work_J_per_m3, 0.0, 0.0, 1e-5);
    CHECK(c->dissipation_J_per_m3 == 0.0);
    CHECK(c->mechanical_work_J_per_m3 == 0.0);
    CHECK_CLOSE(c->stored_energy_change_J_per_m3, 0.0, 0.0, 1e-9);
    vsc_result_free(r);
  }

  seed_circular(&cfg, VSC_SEED_CARBON_GREASE);
  cfg.voltage.cycles = 10;
  r = NULL;
  CHECK(vsc_run(&cfg, &on, &r, &err) == VSC_OK);
  if (r) {
    const vsc_steady *s = vsc_result_steady(r);
    CHECK(s->found == 1);
    const double vol = vsc_config_active_volume_m3(&cfg);
    printf("circular limit cycle (grease, 4 kV): heat %.6f J/m^3 (%.4e J), electrical work %.6f J/m^3\n",
           s->dissipation_J_per_m3, s->dissipation_J_per_m3 * vol, s->electrical_work_J_per_m3);
    CHECK(s->dissipation_J_per_m3 > 0.0);
    CHECK_CLOSE(s->electrical_work_J_per_m3, s->dissipation_J_per_m3, 1e-5, 0.0);
    CHECK(s->film_peak_V == 4000.0);
  }
  vsc_run_options o;
  vsc_run_options_default(&o);
  o.record_history = 0;
  o.record_profiles = 0;
  vsc_result *r0 = NULL; /* the default: no energy accounting */
  CHECK(vsc_run(&cfg, &o, &r0, &err) == VSC_OK);
  if (r && r0) {
    CHECK(isnan(vsc_result_cycle(r0, 0)->dissipation_J_per_m3));
    CHECK(isnan(vsc_result_cycle(r0, 0)->electrical_work_J_per_m3));
    for (int i = 0; i < 10; i++) {
      CHECK_CLOSE(vsc_result_cycle(r0, i)->max_strain, vsc_result_cycle(r, i)->max_strain, 1e-5, 0.0);
    }
    CHECK_CLOSE(vsc_result_steady(r0)->max_strain, vsc_result_steady(r)->max_strain, 1e-6, 0.0);
  }
  vsc_result_free(r);
  vsc_result_free(r0);
}

int main(void) {
  test_element_dissipation();
  test_balance();
  test_convergence();
  test_elastic_and_limit_cycle();
  VTEST_DONE();
}
