/* Physics verification of the homogeneous model against closed forms and
 * limits computed here, independently of the library's own formulas. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "closed_form.h"
#include "viscodea/viscodea.h"
#include "vtest.h"

/* First local maximum of the closed-form V(lambda) above lam0 (the fold of
 * the branch), by a fine scan. */
static double first_max(const vsc_config *c, double lam0, double xi, double *lam_at) {
  double prev = 0.0;
  for (double lam = lam0; lam < 10.0; lam += 1e-5) {
    const double v = volts(c, lam, xi);
    if (!isfinite(v)) {
      if (prev > 0.0) {
        break; /* past the Gent limit */
      }
      continue; /* below the stretch of the V = 0 state: no real voltage */
    }
    if (v < prev) {
      *lam_at = lam - 1e-5;
      return prev;
    }
    prev = v;
  }
  *lam_at = NAN;
  return NAN;
}

static vsc_result *run(const vsc_config *c, int history, int *rc) {
  vsc_run_options o;
  vsc_run_options_default(&o);
  o.record_history = history;
  vsc_result *r = NULL;
  vsc_error err;
  *rc = vsc_run(c, &o, &r, &err);
  if (*rc < 0) {
    fprintf(stderr, "vsc_run failed: %s\n", err.message);
  }
  return r;
}

static void test_gent_values(void) {
  /* hand values: a = 2, mu = 1: N = 4 - 1/16 = 3.9375; I1 - 3 = 8 + 1/16 - 3 = 5.0625 */
  const vsc_spring nh = {.model = VSC_SPRING_NEO_HOOKEAN, .mu_Pa = 1.0, .jlim = 0.0};
  const vsc_spring g = {.model = VSC_SPRING_GENT, .mu_Pa = 1.0, .jlim = 110.0};
  CHECK_CLOSE(vsc_spring_stress(&nh, 2.0), 3.9375, 1e-15, 0.0);
  CHECK_CLOSE(vsc_spring_stress(&g, 2.0), 3.9375 / (1.0 - 5.0625 / 110.0), 1e-15, 0.0);
  CHECK_CLOSE(vsc_spring_stress(&g, 1.0), 0.0, 0.0, 1e-15);
  /* the seed's prestress at lambda_p = 3: 24.5 kPa (9 - 1/81) / (1 - (18 + 1/81 - 3)/110) */
  vsc_config c;
  vsc_config_init_seed(&c, VSC_SEED_HYDROGEL);
  CHECK_CLOSE(vsc_config_prestress_Pa(&c), 24.5e3 * (9.0 - 1.0 / 81.0) / (1.0 - (18.0 + 1.0 / 81.0 - 3.0) / 110.0),
              1e-14, 0.0);
  /* at the Gent limit the stress does not exist */
  const double amax = sqrt(((110.0 + 3.0) + sqrt(113.0 * 113.0 - 8.0)) / 4.0); /* root of 2a^2 + a^-4 = 113, a > 1 */
  CHECK(isnan(vsc_spring_stress(&g, amax * 1.0001)));
  CHECK(isfinite(vsc_spring_stress(&g, amax * 0.999)));
  CHECK(isnan(vsc_spring_stress(&g, -1.0)));
}

static void test_rest_state(void) {
  /* V = 0 keeps the relaxed prestretch for any electrode thickness. */
  const double thick[] = {0.0, 1e-4, 0.5e-3, 5e-3};
  for (int i = 0; i < 4; i++) {
    vsc_config c;
    vsc_config_init_seed(&c, VSC_SEED_HYDROGEL);
    c.electrode_thickness_m = thick[i];
    c.voltage.peak_V = 0.0;
    c.voltage.cycles = 3;
    int rc = 0;
    vsc_result *r = run(&c, 1, &rc);
    CHECK(rc == VSC_OK);
    if (r == NULL) {
      continue;
    }
    for (int k = 0; k < vsc_result_n_cycles(r); k++) {
      CHECK_CLOSE(vsc_result_cycle(r, k)->max_strain, 0.0, 0.0, 1e-14);
      CHECK_CLOSE(vsc_result_cycle(r, k)->residual_strain, 0.0, 0.0, 1e-14);
    }
    const size_t cols = vsc_result_history_cols(r);
    const double *h = vsc_result_history_data(r);
    for (size_t row = 0; row < vsc_result_history_rows(r); row++) {
      CHECK_CLOSE(h[row * cols + 2], 3.0, 0.0, 1e-13); /* stretch */
      CHECK_CLOSE(h[row * cols + 3], 3.0, 0.0, 1e-13); /* xi_beta */
    }
    vsc_result_free(r);
  }
}

static void test_elastic_closed_form(void) {
  /* No branch: the response is elastic; at every cycle's maximum the
   * closed-form voltage of that stretch is the peak voltage. */
  for (int w = 0; w < 2; w++) {
    vsc_config c;
    vsc_config_init_seed(&c, w ? VSC_SEED_CARBON_GREASE : VSC_SEED_HYDROGEL);
    c.n_branches = 0;
    c.voltage.cycles = 2;
    int rc = 0;
    vsc_result *r = run(&c, 1, &rc);
    CHECK(rc == VSC_OK);
    if (r == NULL) {
      continue;
    }
    for (int k = 0; k < vsc_result_n_cycles(r); k++) {
      const vsc_cycle *cy = vsc_result_cycle(r, k);
      CHECK_CLOSE(volts(&c, cy->max_stretch, 0.0), 4000.0, 1e-10, 0.0);
      CHECK_CLOSE(cy->time_of_max_s, 16.0 + 32.0 * k, 1e-12, 0.0);
      CHECK_CLOSE(cy->residual_strain, 0.0, 0.0, 1e-12);
    }
    /* and along the whole history */
    const size_t cols = vsc_result_history_cols(r);
    const double *h = vsc_result_history_data(r);
    int checked = 0;
    for (size_t row = 0; row < vsc_result_history_rows(r); row++) {
      if (h[row * cols + 1] > 100.0) {
        CHECK_CLOSE(volts(&c, h[row * cols + 2], 0.0), h[row * cols + 1], 1e-10, 0.0);
        checked++;
      }
    }
    CHECK(checked > 100);
    vsc_result_free(r);
  }
}

static void test_tau_limits(void) {
  vsc_config c;
  vsc_config_init_seed(&c, VSC_SEED_CARBON_GREASE);
  c.voltage.cycles = 1;
  int rc = 0;
  /* tau -> infinity: the dashpot never moves, xi = lambda_p */
  c.branch[0].tau_s = 1e12;
  vsc_result *r = run(&c, 0, &rc);
  CHECK(rc == VSC_OK);
  if (r) {
    CHECK_CLOSE(volts(&c, vsc_result_cycle(r, 0)->max_stretch, 3.0), 4000.0, 1e-8, 0.0);
    CHECK_CLOSE(vsc_result_cycle(r, 0)->residual_strain, 0.0, 0.0, 1e-8);
    vsc_result_free(r);
  }
  /* tau -> 0: the branch relaxes at once and carries no stress */
  c.branch[0].tau_s = 1e-4;
  r = run(&c, 0, &rc);
  CHECK(rc == VSC_OK);
  if (r) {
    /* lag of the relaxed state ~ tau * dlambda/dt: 1e-4 s * 0.03 /s */
    CHECK_CLOSE(volts(&c, vsc_result_cycle(r, 0)->max_stretch, 0.0), 4000.0, 1e-4, 0.0);
    CHECK_CLOSE(vsc_result_cycle(r, 0)->residual_strain, 0.0, 0.0, 1e-5);
    vsc_result_free(r);
  }
}

static void test_identical_branches(void) {
  /* n identical branches of modulus mu/n equal one branch of modulus mu
   * (same tau, so the same viscosity per unit modulus). */
  vsc_config one;
  vsc_config_init_seed(&one, VSC_SEED_HYDROGEL);
  one.voltage.cycles = 5;
  vsc_config three = one;
  three.n_branches = 3;
  for (int b = 0; b < 3; b++) {
    three.branch[b] = one.branch[0];
    three.branch[b].spring.mu_Pa = one.branch[0].spring.mu_Pa / 3.0;
    snprintf(three.branch[b].name, sizeof three.branch[b].name, "b%d", b);
  }
  int rc1 = 0;
  int rc3 = 0;
  vsc_result *r1 = run(&one, 0, &rc1);
  vsc_result *r3 = run(&three, 0, &rc3);
  CHECK(rc1 == VSC_OK && rc3 == VSC_OK);
  if (r1 && r3) {
    for (int k = 0; k < 5; k++) {
      CHECK_CLOSE(vsc_result_cycle(r3, k)->max_strain, vsc_result_cycle(r1, k)->max_strain, 0.0, 1e-9);
      CHECK_CLOSE(vsc_result_cycle(r3, k)->residual_strain, vsc_result_cycle(r1, k)->residual_strain, 0.0, 1e-9);
    }
    CHECK_CLOSE(vsc_result_steady(r3)->max_strain, vsc_result_steady(r1)->max_strain, 0.0, 1e-9);
  }
  vsc_result_free(r1);
  vsc_result_free(r3);
}

static void test_instability(void) {
  /* prestretch 2, slow ramp to 7 kV: past the fold during the first ramp. */
  vsc_config c;
  vsc_config_init_seed(&c, VSC_SEED_CARBON_GREASE);
  c.prestretch = 2.0;
  c.voltage.peak_V = 7000.0;
  c.voltage.ramp_V_per_s = 10.0;
  c.voltage.cycles = 1;
  int rc = 0;
  vsc_result *r = run(&c, 1, &rc);
  CHECK(rc == VSC_INSTABILITY);
  if (r == NULL) {
    return;
  }
  const vsc_instability *in = vsc_result_instability(r);
  CHECK(in->occurred == 1);
  CHECK(in->cycle == 1);
  CHECK(vsc_result_n_cycles(r) == 0);
  CHECK_CLOSE(in->voltage_V, 10.0 * in->time_s, 1e-12, 0.0); /* on the first ramp */
  /* Independent check: with xi frozen at its value at the fold (last history
   * row), the closed-form V(lambda) has its maximum at the reported stretch
   * and that maximum is the reported voltage. */
  const size_t cols = vsc_result_history_cols(r);
  const double *last = vsc_result_history_data(r) + (vsc_result_history_rows(r) - 1) * cols;
  CHECK_CLOSE(last[0], in->time_s, 1e-14, 0.0);
  const double xi = last[3];
  double lmax = 0.0;
  const double vmax = first_max(&c, 2.0001, xi, &lmax);
  CHECK_CLOSE(in->voltage_V, vmax, 1e-7, 0.0);
  CHECK_CLOSE(in->stretch, lmax, 0.0, 2e-4);
  vsc_result_free(r);
}

static void test_quasistatic(void) {
  vsc_config c;
  vsc_config_init_seed(&c, VSC_SEED_CARBON_GREASE);
  c.prestretch = 2.0;
  vsc_error err;
  for (int mode = 0; mode < 2; mode++) {
    int exists = 0;
    double vc = 0.0;
    double lc = 0.0;
    CHECK(vsc_critical_voltage(&c, (vsc_quasistatic)mode, &exists, &vc, &lc, &err) == VSC_OK);
    CHECK(exists == 1);
    double lmax = 0.0;
    const double vmax = first_max(&c, 2.0001, mode == VSC_QS_INSTANTANEOUS ? 2.0 : 0.0, &lmax);
    CHECK_CLOSE(vc, vmax, 1e-9, 0.0);
    CHECK_CLOSE(lc, lmax, 0.0, 2e-4);
    /* the stretch at 90 % of the critical voltage is on the rising branch */
    double lam = 0.0;
    CHECK(vsc_equilibrium_stretch(&c, (vsc_quasistatic)mode, 0.9 * vc, &lam, &err) == VSC_OK);
    CHECK(lam < lc);
    CHECK_CLOSE(volts(&c, lam, mode == VSC_QS_INSTANTANEOUS ? 2.0 : 0.0), 0.9 * vc, 1e-10, 0.0);
    double v = 0.0;
    CHECK(vsc_equilibrium_voltage(&c, (vsc_quasistatic)mode, lam, &v, &err) == VSC_OK);
    CHECK_CLOSE(v, 0.9 * vc, 1e-10, 0.0);
    /* past the fold there is no equilibrium on the branch */
    CHECK(vsc_equilibrium_stretch(&c, (vsc_quasistatic)mode, 1.01 * vc, &lam, &err) == VSC_ENOEQUIL);
  }
}

static void test_steady_state(void) {
  /* The limit cycle is what many simulated cycles approach. */
  vsc_config c;
  vsc_config_init_seed(&c, VSC_SEED_HYDROGEL);
  c.voltage.cycles = 400;
  int rc = 0;
  vsc_result *r = run(&c, 0, &rc);
  CHECK(rc == VSC_OK);
  if (r) {
    const vsc_steady *s = vsc_result_steady(r);
    CHECK(s->found);
    const vsc_cycle *last = vsc_result_cycle(r, 399);
    CHECK_CLOSE(last->max_strain, s->max_strain, 0.0, 2e-6);
    CHECK_CLOSE(last->residual_strain, s->residual_strain, 0.0, 2e-6);
    CHECK_CLOSE(vsc_result_shift(r), s->max_strain - vsc_result_cycle(r, 0)->max_strain, 1e-15, 0.0);
    /* the approach is monotone and slow: cycle 30 is not yet there */
    CHECK(vsc_result_cycle(r, 29)->max_strain < s->max_strain);
    vsc_result_free(r);
  }
}

int main(void) {
  test_gent_values();
  test_rest_state();
  test_elastic_closed_form();
  test_tau_limits();
  test_identical_branches();
  test_instability();
  test_quasistatic();
  test_steady_state();
  VTEST_DONE();
}
