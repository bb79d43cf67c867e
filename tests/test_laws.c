/* The spring laws everywhere a spring is used (tests/laws.h: gent,
 * neo-hookean, mooney-rivlin, yeoh, ogden, arruda-boyce with VHB-like
 * moduli):
 *  - runs: neo-Hookean written as Ogden alpha = 2, Mooney-Rivlin c01 = 0
 *    or Yeoh c20 = c30 = 0 gives the neo-Hookean run to rounding, in both
 *    geometries; a branch given viscosity = tau G0 is the run given tau;
 *    relative_permittivity is permittivity / eps0;
 *  - the energy balance of every cycle closes for every law, homogeneous
 *    and circular;
 *  - the 2-D dashpot law: at an equibiaxial element it is the seed's
 *    eq. (2) (the homogeneous model's rates), off it its dissipation is
 *    -dW/dxi . dxi/dt with dW/dxi by differences of the energy, >= 0;
 *  - circular mesh convergence: second order for every law;
 *  - stability: vsc_critical_voltage against the maximum of V(lambda)
 *    found by a fine scan of vsc_equilibrium_voltage, both limits, every
 *    law; a stiffening law without a lock and without a fold is reported
 *    as having no pull-in; a run that meets the Arruda-Boyce lock region
 *    stays below the lock. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "checks.h"
#include "circular.h"
#include "homog.h"
#include "laws.h"
#include "spring.h"
#include "viscodea/viscodea.h"
#include "vtest.h"

/* The seed's case with every spring of law l (moduli of the seed's). */
static void seed_law(vsc_config *c, vsc_seed_case which, int l) {
  vsc_config_init_seed(c, which);
  c->equilibrium = test_law(l, 24.5e3);
  c->branch[0].spring = test_law(l, 40e3);
  c->electrode = test_law(l, 0.6e3);
}

static void circular(vsc_config *c, int elements) {
  c->geometry.shape = VSC_SHAPE_CIRCULAR;
  c->geometry.electrode_radius_m = 0.010;
  c->geometry.ring_radius_m = 0.030;
  c->geometry.elements = elements;
}

static vsc_result *run(const vsc_config *c, int energy, int steady) { return checks_run(c, energy, steady, 0); }

/* Largest difference of the cycle metrics and the steady state. */
static double run_distance(const vsc_result *a, const vsc_result *b) { return results_distance(a, b, 0); }

static void test_equivalent_runs(void) {
  for (int geo = 0; geo < 2; geo++) {
    vsc_config nh;
    seed_law(&nh, VSC_SEED_HYDROGEL, 1);
    nh.voltage.cycles = geo ? 3 : 10;
    nh.voltage.peak_V = 3000.0; /* below the neo-Hookean pull-in */
    if (geo) {
      circular(&nh, 16);
    }
    vsc_result *ref = run(&nh, 0, 1);
    for (int l = 2; l <= 4; l++) {
      vsc_config c = nh;
      vsc_spring *sp[3] = {&c.equilibrium, &c.branch[0].spring, &c.electrode};
      for (int k = 0; k < 3; k++) {
        const double mu = sp[k]->mu_Pa;
        *sp[k] = test_law(l, mu);
        if (l == 2) {
          sp[k]->c10_Pa = 0.5 * mu;
          sp[k]->c01_Pa = 0.0;
        } else if (l == 3) {
          sp[k]->c10_Pa = 0.5 * mu;
          sp[k]->c20_Pa = sp[k]->c30_Pa = 0.0;
        } else {
          sp[k]->ogden_mu_Pa[0] = mu;
          sp[k]->ogden_alpha[0] = 2.0;
          sp[k]->ogden_mu_Pa[1] = sp[k]->ogden_alpha[1] = NAN;
          sp[k]->ogden_mu_Pa[2] = sp[k]->ogden_alpha[2] = NAN;
        }
      }
      vsc_result *r = run(&c, 0, 1);
      const double d = run_distance(r, ref);
      printf("%s: %-13s as neo-hookean, largest strain difference %.2e\n", geo ? "circular" : "homogeneous",
             vsc_spring_model_name(c.equilibrium.model), d);
      CHECK(d < 1e-12);
      vsc_result_free(r);
    }
    /* tau -> viscosity = tau G0, permittivity -> relative permittivity */
    vsc_config c = nh;
    c.branch[0].viscosity_Pa_s = c.branch[0].tau_s * vsc_spring_shear_modulus_Pa(&c.branch[0].spring);
    c.branch[0].tau_s = NAN;
    vsc_result *r = run(&c, 0, 1);
    const double dv = run_distance(r, ref);
    vsc_result_free(r);
    c = nh;
    c.relative_permittivity = c.permittivity_F_per_m / 8.8541878128e-12;
    c.permittivity_F_per_m = NAN;
    r = run(&c, 0, 1);
    const double de = run_distance(r, ref);
    vsc_result_free(r);
    printf("%s: viscosity for tau %.2e, relative permittivity %.2e\n", geo ? "circular" : "homogeneous", dv, de);
    CHECK(dv == 0.0);
    CHECK(de < 1e-12);
    vsc_result_free(ref);
  }
}

static void test_energy_balance(void) {
  for (int l = 0; l < N_TEST_LAWS; l++) {
    double w[4];
    for (int k = 0; k < 4; k++) {
      vsc_config c;
      seed_law(&c, k % 2 ? VSC_SEED_CARBON_GREASE : VSC_SEED_HYDROGEL, l);
      c.voltage.cycles = 3;
      c.voltage.peak_V = 3000.0; /* below the neo-Hookean pull-in (3.87 kV) */
      /* a second, fast branch of another law */
      c.n_branches = 2;
      snprintf(c.branch[1].name, sizeof c.branch[1].name, "fast");
      c.branch[1].spring = test_law((l + 3) % N_TEST_LAWS, 10e3);
      c.branch[1].tau_s = 3.0;
      if (k >= 2) {
        circular(&c, 16);
        c.solver.rtol = 1e-13;
        c.solver.atol = 1e-16;
      } else {
        c.solver.rtol = 1e-11;
        c.solver.atol = 1e-14;
      }
      w[k] = run_worst_imbalance(&c);
      CHECK(w[k] < 1e-8);
    }
    printf("%-13s energy balance, worst |imbalance|/max term: homogeneous %.1e %.1e, circular %.1e %.1e\n",
           vsc_spring_model_name((vsc_spring_model)l), w[0], w[1], w[2], w[3]);
  }
}

static void test_dashpots(void) {
  for (int l = 0; l < N_TEST_LAWS; l++) {
    vsc_config c;
    seed_law(&c, VSC_SEED_HYDROGEL, l);
    circular(&c, 16);
    vsc_circ *m = NULL;
    CHECK(vsc_circ_alloc(&c, &m, NULL) == VSC_OK);
    if (m == NULL) {
      return;
    }
    vsc_homog hm;
    vsc_homog_init(&hm, &c);
    /* equibiaxial element: the seed's eq. (2) */
    const double lam = 3.4;
    const double x = 3.1;
    const double xe[2] = {x, x};
    double rate[2];
    double d = 0.0;
    CHECK(vsc_circ_rates(m, 0, lam, lam, xe, 3000.0, 0.0, rate, NULL, &d) == 0);
    double hr = 0.0;
    CHECK(vsc_homog_dashpots(&hm, lam, &x, &hr, NULL, NULL, NULL) == 0);
    CHECK_CLOSE(rate[0], hr, 1e-13, 0.0);
    CHECK_CLOSE(rate[1], hr, 1e-13, 0.0);
    const double sigma = vsc_spring_stress(&c.branch[0].spring, lam / x);
    CHECK_CLOSE(d, 2.0 * sigma * sigma / vsc_branch_viscosity_Pa_s(&c.branch[0]), 1e-13, 0.0);
    /* general elements: -dW/dxi . dxi/dt, dW/dxi by differences */
    double worst = 0.0;
    const double pts[3][4] = {{2.6, 3.9, 2.9, 3.3}, {3.5, 2.7, 3.2, 2.5}, {3.0, 3.6, 3.6, 2.8}};
    for (int p = 0; p < 3; p++) {
      const double l1 = pts[p][0];
      const double l2 = pts[p][1];
      const double x2[2] = {pts[p][2], pts[p][3]};
      CHECK(vsc_circ_rates(m, 5, l1, l2, x2, 3000.0, 0.0, rate, NULL, &d) == 0);
      double fd = 0.0;
      for (int i = 0; i < 2; i++) {
        const double h = 1e-5;
        double xp[2] = {x2[0], x2[1]};
        double xm[2] = {x2[0], x2[1]};
        xp[i] += h;
        xm[i] -= h;
        double wp = 0.0;
        double wm = 0.0;
        CHECK(vsc_spring_energy2(&c.branch[0].spring, l1 / xp[0], l2 / xp[1], &wp) == 0);
        CHECK(vsc_spring_energy2(&c.branch[0].spring, l1 / xm[0], l2 / xm[1], &wm) == 0);
        fd -= (wp - wm) / (2.0 * h) * rate[i];
      }
      CHECK(d > 0.0);
      CHECK_CLOSE(d, fd, 1e-8, 0.0);
      worst = fmax(worst, fabs(d - fd) / d);
    }
    printf("%-13s 2-D dashpot: equibiaxial = eq. (2); dissipation against -dW/dxi . dxi/dt %.1e\n",
           vsc_spring_model_name((vsc_spring_model)l), worst);
    vsc_circ_free(m);
  }
}

static double qs_strain(int l, int elements, double v) {
  vsc_config c;
  seed_law(&c, VSC_SEED_CARBON_GREASE, l);
  circular(&c, elements);
  double st = NAN;
  vsc_error e;
  const int rc = vsc_equilibrium_stretch(&c, VSC_QS_INSTANTANEOUS, v, &st, &e);
  CHECK(rc == VSC_OK);
  if (rc != VSC_OK) {
    fprintf(stderr, "  %s: %s\n", vsc_spring_model_name(c.equilibrium.model), e.message);
  }
  return pow(st / c.prestretch, 2) - 1.0;
}

static void test_mesh_order(void) {
  for (int l = 2; l < N_TEST_LAWS; l++) {
    double s[4];
    for (int k = 0; k < 4; k++) {
      s[k] = qs_strain(l, 12 << k, 3500.0);
    }
    const double p1 = log2((s[0] - s[1]) / (s[1] - s[2]));
    const double p2 = log2((s[1] - s[2]) / (s[2] - s[3]));
    printf("%-13s circular mesh 12..96 elements: strain %.8f, observed order %.3f %.3f\n",
           vsc_spring_model_name((vsc_spring_model)l), s[3], p1, p2);
    CHECK(p1 > 1.9 && p1 < 2.1 && p2 > 1.9 && p2 < 2.1);
  }
}

/* The first local maximum of V(lambda) above lambda_p by a scan of 4000
 * points and golden-section refinement, with vsc_equilibrium_voltage. */
static int scan_fold(const vsc_config *c, vsc_quasistatic mode, double lam_hi, double *v_max, double *lam_max) {
  const int n = 4000;
  const double lp = c->prestretch;
  double prev = 0.0;
  double x0 = lp;
  for (int i = 1; i <= n; i++) {
    const double x = lp + (lam_hi - lp) * i / n;
    double v = 0.0;
    if (vsc_equilibrium_voltage(c, mode, x, &v, NULL) != VSC_OK) {
      return 0; /* the lock: no fold before it */
    }
    if (v < prev) {
      /* maximum in [x - 2 dx, x] */
      double a = x0 - (x - x0);
      double b = x;
      const double g = 0.5 * (sqrt(5.0) - 1.0);
      for (int it = 0; it < 100; it++) {
        const double u = b - g * (b - a);
        const double w = a + g * (b - a);
        double vu = 0.0;
        double vw = 0.0;
        vsc_equilibrium_voltage(c, mode, u, &vu, NULL);
        vsc_equilibrium_voltage(c, mode, w, &vw, NULL);
        if (vu > vw) {
          b = w;
        } else {
          a = u;
        }
      }
      *lam_max = 0.5 * (a + b);
      vsc_equilibrium_voltage(c, mode, *lam_max, v_max, NULL);
      return 1;
    }
    prev = v;
    x0 = x;
  }
  return 0;
}

/* The law set, and softer versions of the stiffening laws that have a
 * pull-in (soft = 1): Gent J = 1000, Yeoh c30 = 1e-7 G0, Ogden of its
 * alpha = 1.3 term alone, Arruda-Boyce lambda_L = 20. (The set's Ogden
 * spring, with an alpha = -2 term stiffening as lambda^4, has its fold far
 * out, at stretch 67.) */
static void soften(vsc_spring *s) {
  switch (s->model) {
  case VSC_SPRING_GENT:
    s->jlim = 1000.0;
    break;
  case VSC_SPRING_YEOH:
    s->c20_Pa = 0.0;
    s->c30_Pa = 2e-7 * s->c10_Pa;
    break;
  case VSC_SPRING_OGDEN:
    s->ogden_mu_Pa[0] += s->ogden_mu_Pa[1] + s->ogden_mu_Pa[2];
    s->ogden_mu_Pa[1] = s->ogden_alpha[1] = NAN;
    s->ogden_mu_Pa[2] = s->ogden_alpha[2] = NAN;
    break;
  case VSC_SPRING_ARRUDA_BOYCE:
    s->lambda_lock = 20.0;
    break;
  default:
    break;
  }
}

static void test_stability(void) {
  int folds = 0;
  for (int t = 0; t < 2 * N_TEST_LAWS; t++) {
    const int l = t % N_TEST_LAWS;
    const int soft = t >= N_TEST_LAWS;
    if (soft && (l == 1 || l == 2)) {
      continue; /* neo-Hookean and Mooney-Rivlin have a pull-in already */
    }
    vsc_config c;
    seed_law(&c, VSC_SEED_CARBON_GREASE, l);
    if (soft) {
      soften(&c.equilibrium);
      soften(&c.branch[0].spring);
    }
    for (int mode = 0; mode < 2; mode++) {
      int exists = 0;
      double vc = NAN;
      double lc = NAN;
      vsc_error e;
      CHECK(vsc_critical_voltage(&c, (vsc_quasistatic)mode, &exists, &vc, &lc, &e) == VSC_OK);
      const double hi = fmin(8.0 * c.prestretch, 0.999999 * vsc_spring_max_stretch(&c.equilibrium));
      double vs = NAN;
      double ls = NAN;
      const int found = scan_fold(&c, (vsc_quasistatic)mode, hi, &vs, &ls);
      printf("%-13s%s %-13s: critical voltage %s %.6f V at %.6f, scan %.6f V at %.6f\n",
             vsc_spring_model_name((vsc_spring_model)l), soft ? ", soft" : "      ", mode ? "relaxed" : "instantaneous",
             exists ? "" : "(none)", vc, lc, vs, ls);
      CHECK(exists == found);
      folds += exists;
      if (exists && found) {
        CHECK_CLOSE(vc, vs, 1e-10, 0.0);
        CHECK_CLOSE(lc, ls, 1e-5, 0.0);
        /* just below the fold an equilibrium exists, just above none */
        double st = 0.0;
        CHECK(vsc_equilibrium_stretch(&c, (vsc_quasistatic)mode, vc * (1.0 - 1e-6), &st, NULL) == VSC_OK);
        CHECK(vsc_equilibrium_stretch(&c, (vsc_quasistatic)mode, vc * (1.0 + 1e-6), &st, NULL) == VSC_ENOEQUIL);
      }
    }
  }
  CHECK(folds == 2 * 6); /* every law has a pull-in in a version */
  /* no lock and no fold: an Ogden spring stiffening as lambda^6 */
  vsc_config c;
  seed_law(&c, VSC_SEED_CARBON_GREASE, 4);
  c.n_branches = 0;
  c.equilibrium.ogden_mu_Pa[1] = 5e3;
  c.equilibrium.ogden_alpha[1] = 6.0;
  int exists = 1;
  double vc = -1.0;
  double lc = -1.0;
  CHECK(vsc_critical_voltage(&c, VSC_QS_RELAXED, &exists, &vc, &lc, NULL) == VSC_OK);
  CHECK(exists == 0 && vc == -1.0 && lc == -1.0);
  double v1 = 0.0;
  double v2 = 0.0;
  CHECK(vsc_equilibrium_voltage(&c, VSC_QS_RELAXED, 10.0, &v1, NULL) == VSC_OK);
  CHECK(vsc_equilibrium_voltage(&c, VSC_QS_RELAXED, 20.0, &v2, NULL) == VSC_OK && v2 > v1);
  printf("ogden with alpha = 6: no pull-in; V(10) = %.0f V, V(20) = %.0f V\n", v1, v2);
}

/* Arruda-Boyce with a short chain: the membrane stiffens against its
 * lock; runs and the equilibrium stay below it. */
static void test_lock_in_runs(void) {
  vsc_config c;
  seed_law(&c, VSC_SEED_CARBON_GREASE, 5);
  c.equilibrium.lambda_lock = 2.8; /* locks at lambda = 3.43: a strain of 0.31 */
  c.branch[0].spring.lambda_lock = 1.5;
  c.voltage.peak_V = 30000.0;
  c.voltage.cycles = 3;
  const double lock = vsc_spring_max_stretch(&c.equilibrium);
  for (int geo = 0; geo < 2; geo++) {
    if (geo) {
      circular(&c, 16);
    }
    vsc_result *r = run(&c, 1, 1);
    if (r == NULL) {
      continue;
    }
    const double smax = vsc_result_last_max_strain(r);
    const double lam = c.prestretch * sqrt(1.0 + smax);
    printf("arruda-boyce lambda_L 2.8, %s, 30 kV: max strain %.6f (stretch %.6f, lock %.6f)\n",
           geo ? "circular" : "homogeneous", smax, lam, lock);
    CHECK(isfinite(smax) && lam < lock && lam > 0.9 * lock);
    vsc_result_free(r);
  }
}

int main(void) {
  test_equivalent_runs();
  test_energy_balance();
  test_dashpots();
  test_mesh_order();
  test_stability();
  test_lock_in_runs();
  VTEST_DONE();
}
