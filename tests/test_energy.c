/* Energy accounting per cycle (J per m^3 of reference elastomer):
 *  - the balance electrical + mechanical work = stored-energy change +
 *    dissipation, for every cycle, to 1e-8 of the largest term, for every
 *    waveform, both seed electrodes and with a series resistance; the
 *    terms are computed independently (quadratures of V dq and of
 *    sum 2 sigma_b^2/eta_b, the stored energy from the end states);
 *  - convergence: the imbalance falls as the tolerance tightens;
 *  - an elastic membrane stores and returns everything: zero electrical
 *    work and zero dissipation over a closed cycle;
 *  - in the limit cycle the dissipation equals the electrical work (the
 *    heat per cycle); energy accounting off (the default) leaves NaN and
 *    the same strains. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "viscodea/viscodea.h"
#include "vtest.h"

static double imbalance(const vsc_cycle *c, double *scale) {
  const double we = c->electrical_work_J_per_m3;
  const double wm = c->mechanical_work_J_per_m3;
  const double df = c->stored_energy_change_J_per_m3;
  const double d = c->dissipation_J_per_m3;
  *scale = fmax(fmax(fabs(we), fabs(wm)), fmax(fabs(df), fabs(d)));
  return we + wm - df - d;
}

/* Worst relative imbalance over the cycles of a run. */
static double worst_balance(const vsc_config *cfg, const char *what, int *n_cycles) {
  vsc_run_options o;
  vsc_run_options_default(&o);
  o.record_history = 0;
  o.compute_steady = 0;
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
    double scale = 0.0;
    const double bal = imbalance(c, &scale);
    CHECK(c->dissipation_J_per_m3 >= 0.0);
    worst = fmax(worst, fabs(bal) / scale);
  }
  const vsc_cycle *c1 = vsc_result_cycle(r, 0);
  printf("%-22s cycle 1: We %.6f Wm %.6f dF %.6f D %.6f J/m^3; worst |imbalance|/max term %.2e over %d cycles\n", what,
         c1->electrical_work_J_per_m3, c1->mechanical_work_J_per_m3, c1->stored_energy_change_J_per_m3,
         c1->dissipation_J_per_m3, worst, *n_cycles);
  vsc_result_free(r);
  return worst;
}

static void tight(vsc_config *cfg) {
  cfg->solver.rtol = 1e-11;
  cfg->solver.atol = 1e-14;
}

static void test_balance(void) {
  int n = 0;
  vsc_config cfg;
  for (int w = 0; w < 2; w++) {
    vsc_config_init_seed(&cfg, w ? VSC_SEED_CARBON_GREASE : VSC_SEED_HYDROGEL);
    tight(&cfg);
    CHECK(worst_balance(&cfg, w ? "triangle, grease" : "triangle, hydrogel", &n) < 1e-8);
    CHECK(n == 30);
  }
  vsc_config_init_seed(&cfg, VSC_SEED_HYDROGEL);
  tight(&cfg);
  cfg.voltage.waveform = VSC_WAVE_SINE;
  cfg.voltage.frequency_Hz = 0.05;
  cfg.voltage.cycles = 10;
  CHECK(worst_balance(&cfg, "sine", &n) < 1e-8);
  cfg.voltage.bipolar = 1;
  CHECK(worst_balance(&cfg, "bipolar sine", &n) < 1e-8);
  vsc_config_init_seed(&cfg, VSC_SEED_HYDROGEL);
  tight(&cfg);
  cfg.voltage.waveform = VSC_WAVE_TRAPEZOID;
  cfg.voltage.hold_high_s = 20.0;
  cfg.voltage.hold_low_s = 20.0;
  cfg.voltage.cycles = 5;
  CHECK(worst_balance(&cfg, "trapezoid", &n) < 1e-8);
  vsc_config_init_seed(&cfg, VSC_SEED_CARBON_GREASE);
  tight(&cfg);
  cfg.voltage.waveform = VSC_WAVE_STEP;
  cfg.voltage.rise_s = 10.0;
  cfg.voltage.hold_s = 1000.0;
  CHECK(worst_balance(&cfg, "step (ends at peak)", &n) < 1e-8);
  /* through a series resistance: R C ~ 0.5 s against a 32 s cycle */
  vsc_config_init_seed(&cfg, VSC_SEED_HYDROGEL);
  tight(&cfg);
  cfg.voltage.cycles = 5;
  cfg.geometry.electrode_radius_m = 0.02;
  cfg.circuit.resistance_ohm = 1e9;
  CHECK(worst_balance(&cfg, "triangle, 1 Gohm", &n) < 1e-8);
  /* several branches */
  vsc_config_init_seed(&cfg, VSC_SEED_HYDROGEL);
  tight(&cfg);
  cfg.voltage.cycles = 5;
  cfg.n_branches = 2;
  snprintf(cfg.branch[1].name, sizeof cfg.branch[1].name, "fast");
  cfg.branch[1].spring = (vsc_spring){.model = VSC_SPRING_NEO_HOOKEAN, .mu_Pa = 10e3, .jlim = NAN};
  cfg.branch[1].tau_s = 3.0;
  CHECK(worst_balance(&cfg, "two branches", &n) < 1e-8);
}

/* The imbalance is the integration error: it falls with the tolerance. */
static void test_convergence(void) {
  vsc_config cfg;
  vsc_config_init_seed(&cfg, VSC_SEED_HYDROGEL);
  cfg.voltage.cycles = 3;
  int n = 0;
  cfg.solver.rtol = 1e-7;
  cfg.solver.atol = 1e-10;
  const double e1 = worst_balance(&cfg, "rtol 1e-7", &n);
  cfg.solver.rtol = 1e-9;
  cfg.solver.atol = 1e-12;
  const double e2 = worst_balance(&cfg, "rtol 1e-9", &n);
  cfg.solver.rtol = 1e-11;
  cfg.solver.atol = 1e-14;
  const double e3 = worst_balance(&cfg, "rtol 1e-11", &n);
  CHECK(e2 < 0.1 * e1);
  CHECK(e3 < 0.1 * e2);
}

static void test_elastic_and_limit_cycle(void) {
  vsc_run_options on;
  vsc_run_options_default(&on);
  on.compute_energy = 1;
  vsc_config cfg;
  vsc_config_init_seed(&cfg, VSC_SEED_HYDROGEL);
  tight(&cfg);
  cfg.n_branches = 0;
  cfg.voltage.cycles = 2;
  vsc_result *r = NULL;
  vsc_error err;
  CHECK(vsc_run(&cfg, &on, &r, &err) == VSC_OK);
  if (r) {
    const vsc_cycle *c = vsc_result_cycle(r, 1);
    /* the charging work is ~ c V^2 lambda^4 ~ 1e4 J/m^3; a closed elastic
     * cycle returns all of it */
    CHECK_CLOSE(c->electrical_work_J_per_m3, 0.0, 0.0, 1e-5);
    CHECK(c->dissipation_J_per_m3 == 0.0);
    CHECK_CLOSE(c->mechanical_work_J_per_m3, 0.0, 0.0, 1e-9);
    CHECK_CLOSE(c->stored_energy_change_J_per_m3, 0.0, 0.0, 1e-9);
    vsc_result_free(r);
  }

  vsc_config_init_seed(&cfg, VSC_SEED_CARBON_GREASE);
  CHECK(vsc_run(&cfg, &on, &r, &err) == VSC_OK);
  if (r) {
    const vsc_steady *s = vsc_result_steady(r);
    CHECK(s->found == 1);
    printf("limit cycle (grease, 4 kV, 250 V/s): heat %.6f J/m^3 per cycle, electrical work %.6f J/m^3\n",
           s->dissipation_J_per_m3, s->electrical_work_J_per_m3);
    CHECK(s->dissipation_J_per_m3 > 0.0);
    CHECK_CLOSE(s->electrical_work_J_per_m3, s->dissipation_J_per_m3, 1e-5, 0.0);
    /* and the 30th cycle is close to it */
    CHECK_CLOSE(vsc_result_cycle(r, 29)->dissipation_J_per_m3, s->dissipation_J_per_m3, 1e-3, 0.0);
    CHECK(s->film_peak_V == 4000.0);
    CHECK(vsc_result_cycle(r, 0)->resistor_heat_J_per_m3 == 0.0);
  }
  vsc_run_options o;
  vsc_run_options_default(&o);
  vsc_result *r0 = NULL; /* the default: no energy accounting */
  CHECK(vsc_run(&cfg, &o, &r0, &err) == VSC_OK);
  if (r && r0) {
    CHECK(isnan(vsc_result_cycle(r0, 0)->dissipation_J_per_m3));
    CHECK(isnan(vsc_result_cycle(r0, 0)->electrical_work_J_per_m3));
    /* the strains do not depend on the accounting, beyond the tolerance */
    for (int i = 0; i < 30; i++) {
      CHECK_CLOSE(vsc_result_cycle(r0, i)->max_strain, vsc_result_cycle(r, i)->max_strain, 1e-5, 0.0);
    }
    CHECK_CLOSE(vsc_result_steady(r0)->max_strain, vsc_result_steady(r)->max_strain, 1e-7, 0.0);
  }
  vsc_result_free(r);
  vsc_result_free(r0);
  /* joules of the whole actuator */
  CHECK(isnan(vsc_config_active_volume_m3(&cfg)));
  cfg.geometry.electrode_radius_m = 0.03;
  CHECK_CLOSE(vsc_config_active_volume_m3(&cfg), 3.14159265358979 * 0.01 * 0.01 * 1e-3, 1e-14, 0.0);
}

int main(void) {
  test_balance();
  test_convergence();
  test_elastic_and_limit_cycle();
  VTEST_DONE();
}
