/* The spring laws against their energies (src/spring.h):
 *  - equibiaxial: sigma = (a/2) w'(a), and sigma', sigma'' against
 *    Richardson-extrapolated central differences of the energy and of the
 *    stress, at random stretches, for every law;
 *  - 2-D: W_1, W_2 against differences of W(b1, b2); W_11, W_12, W_22
 *    against differences of W_1, W_2 (both ways for W_12); the dashpot
 *    flow phi P_i against 2 b_i W_i - b_j W_j of the differenced energy;
 *  - the 2-D forms at b1 = b2 = a are the equibiaxial ones;
 *  - small strain: sigma'(1) = 6 G0, W_11(1,1) = 4 G0, W_12(1,1) = 2 G0
 *    with G0 = vsc_spring_shear_modulus_Pa(), for every law;
 *  - equivalences: Ogden alpha = 2, Mooney-Rivlin c01 = 0 and Yeoh
 *    c20 = c30 = 0 are neo-Hookean; Ogden alpha = -2 is Mooney-Rivlin
 *    c10 = 0; Arruda-Boyce is Cohen's Pade stress as the issue writes it,
 *    and neo-Hookean as lambda_L -> infinity;
 *  - locks: Arruda-Boyce is refused (-1, NaN stress, never garbage) at and
 *    beyond its lock, like Gent at its limit; the laws without a lock stay
 *    finite at large stretch, and an overflowing Ogden power is refused. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "laws.h"
#include "spring.h"
#include "viscodea/viscodea.h"
#include "vtest.h"

static unsigned long rng_state = 12345;
static double uniform(double lo, double hi) {
  rng_state = rng_state * 6364136223846793005UL + 1442695040888963407UL;
  return lo + (hi - lo) * (double)(rng_state >> 11) / 9007199254740992.0;
}

/* Richardson-extrapolated central difference of f at x, step h:
 * error O(h^4). */
typedef double (*fn1)(const vsc_spring *s, double x, int which);
static double diff1(fn1 f, const vsc_spring *s, double x, double h, int which) {
  const double d1 = (f(s, x + h, which) - f(s, x - h, which)) / (2.0 * h);
  const double d2 = (f(s, x + 0.5 * h, which) - f(s, x - 0.5 * h, which)) / h;
  return (4.0 * d2 - d1) / 3.0;
}

/* which: 0 energy, 1 sigma, 2 sigma' */
static double equi(const vsc_spring *s, double a, int which) {
  double v[3] = {NAN, NAN, NAN};
  if (which == 0) {
    return vsc_spring_energy(s, a);
  }
  if (vsc_spring_eval(s, a, &v[0], &v[1], &v[2]) != 0) {
    return NAN;
  }
  return v[which - 1];
}

static const char *law_name(const vsc_spring *s) { return vsc_spring_model_name(s->model); }

static void test_equibiaxial(void) {
  for (int l = 0; l < N_TEST_LAWS; l++) {
    const vsc_spring s = test_law(l, 30e3);
    const double g0 = vsc_spring_shear_modulus_Pa(&s);
    const double amax = fmin(4.5, 0.95 * vsc_spring_max_stretch(&s));
    double worst[3] = {0.0, 0.0, 0.0};
    for (int k = 0; k < 40; k++) {
      const double a = uniform(0.4, amax);
      double sig = 0.0;
      double d1 = 0.0;
      double d2 = 0.0;
      CHECK(vsc_spring_eval(&s, a, &sig, &d1, &d2) == 0);
      const double h = 1e-3 * a;
      const double fd[3] = {0.5 * a * diff1(equi, &s, a, h, 0), diff1(equi, &s, a, h, 1), diff1(equi, &s, a, h, 2)};
      const double an[3] = {sig, d1, d2};
      for (int j = 0; j < 3; j++) {
        /* relative to the value, with a floor of G0 (values through 0) */
        const double e = fabs(an[j] - fd[j]) / (fabs(fd[j]) + g0);
        worst[j] = fmax(worst[j], e);
        CHECK(e < 1e-9);
      }
      CHECK(vsc_spring_stress(&s, a) == sig);
    }
    printf("%-14s equibiaxial vs differences: sigma %.1e, sigma' %.1e, sigma'' %.1e\n", law_name(&s), worst[0],
           worst[1], worst[2]);
  }
}

/* 2-D: which 0 energy, 1 W_1, 2 W_2; dir 1 differences in b1, 2 in b2 */
static const vsc_spring *g_s;
static double g_other;
static int g_dir;
static double plane(const vsc_spring *s, double x, int which) {
  const double b1 = g_dir == 1 ? x : g_other;
  const double b2 = g_dir == 1 ? g_other : x;
  if (which == 0) {
    double w = NAN;
    return vsc_spring_energy2(s, b1, b2, &w) == 0 ? w : NAN;
  }
  double w1[2];
  if (vsc_spring_eval2(s, b1, b2, w1, NULL, NULL) != 0) {
    return NAN;
  }
  return w1[which - 1];
}

static double d_plane(const vsc_spring *s, double b1, double b2, int dir, int which) {
  g_s = s;
  g_dir = dir;
  g_other = dir == 1 ? b2 : b1;
  const double x = dir == 1 ? b1 : b2;
  return diff1(plane, s, x, 1e-3 * x, which);
}

static void test_plane(void) {
  for (int l = 0; l < N_TEST_LAWS; l++) {
    const vsc_spring s = test_law(l, 30e3);
    const double g0 = vsc_spring_shear_modulus_Pa(&s);
    double worst[3] = {0.0, 0.0, 0.0};
    int tried = 0;
    for (int k = 0; tried < 40 && k < 400; k++) {
      const double b1 = uniform(0.4, 4.0);
      const double b2 = uniform(0.4, 4.0);
      double w1[2];
      double w2[3];
      double flow[3];
      /* stay clear of a lock: the differences must not cross it */
      if (vsc_spring_eval2(&s, 1.01 * b1, 1.01 * b2, w1, NULL, NULL) != 0 ||
          vsc_spring_eval2(&s, 1.01 * b1, 0.99 * b2, w1, NULL, NULL) != 0 ||
          vsc_spring_eval2(&s, 0.99 * b1, 1.01 * b2, w1, NULL, NULL) != 0) {
        continue;
      }
      tried++;
      CHECK(vsc_spring_eval2(&s, b1, b2, w1, w2, flow) == 0);
      const double f1 = d_plane(&s, b1, b2, 1, 0);
      const double f2 = d_plane(&s, b1, b2, 2, 0);
      const double e1 = fmax(fabs(w1[0] - f1), fabs(w1[1] - f2)) / (fmax(fabs(f1), fabs(f2)) + g0);
      const double h11 = d_plane(&s, b1, b2, 1, 1);
      const double h12 = d_plane(&s, b1, b2, 2, 1);
      const double h21 = d_plane(&s, b1, b2, 1, 2);
      const double h22 = d_plane(&s, b1, b2, 2, 2);
      const double hs = fmax(fmax(fabs(h11), fabs(h22)), fabs(h12)) + g0;
      const double e2 = fmax(fmax(fabs(w2[0] - h11), fabs(w2[2] - h22)), fmax(fabs(w2[1] - h12), fabs(w2[1] - h21))) /
                        hs;
      /* deviatoric Cauchy stresses: 2 t_i - t_j - t_3 = 2 b_i W_i - b_j W_j */
      const double t1 = 2.0 * b1 * f1 - b2 * f2;
      const double t2 = 2.0 * b2 * f2 - b1 * f1;
      const double e3 = fmax(fabs(flow[0] * flow[1] - t1), fabs(flow[0] * flow[2] - t2)) /
                        (fmax(fabs(t1), fabs(t2)) + g0);
      CHECK(e1 < 1e-9);
      CHECK(e2 < 1e-9);
      CHECK(e3 < 1e-9);
      worst[0] = fmax(worst[0], e1);
      worst[1] = fmax(worst[1], e2);
      worst[2] = fmax(worst[2], e3);
    }
    CHECK(tried == 40);
    printf("%-14s 2-D vs differences: W_i %.1e, W_ij %.1e, flow %.1e (%d points)\n", law_name(&s), worst[0], worst[1],
           worst[2], tried);
  }
}

static void test_equibiaxial_is_plane_and_small_strain(void) {
  for (int l = 0; l < N_TEST_LAWS; l++) {
    const vsc_spring s = test_law(l, 30e3);
    const double g0 = vsc_spring_shear_modulus_Pa(&s);
    for (int k = 0; k < 10; k++) {
      const double a = uniform(0.5, fmin(4.0, 0.9 * vsc_spring_max_stretch(&s)));
      double w1[2];
      double w = 0.0;
      CHECK(vsc_spring_eval2(&s, a, a, w1, NULL, NULL) == 0);
      CHECK(vsc_spring_energy2(&s, a, a, &w) == 0);
      /* the equibiaxial Cauchy stress is a W_1 (nominal stress times stretch) */
      CHECK_CLOSE(a * w1[0], vsc_spring_stress(&s, a), 1e-13, 1e-13 * g0);
      CHECK_CLOSE(w1[1], w1[0], 1e-13, 1e-13 * g0);
      CHECK_CLOSE(w, vsc_spring_energy(&s, a), 1e-12, 1e-13 * g0);
    }
    /* sigma'(1) = 6 G0, from differences of the stress */
    CHECK_CLOSE(diff1(equi, &s, 1.0, 1e-3, 1), 6.0 * g0, 1e-10, 0.0);
    double w1[2];
    double w2[3];
    CHECK(vsc_spring_eval2(&s, 1.0, 1.0, w1, w2, NULL) == 0);
    CHECK_CLOSE(w2[0], 4.0 * g0, 1e-13, 0.0);
    CHECK_CLOSE(w2[1], 2.0 * g0, 1e-13, 0.0);
    CHECK_CLOSE(w2[2], 4.0 * g0, 1e-13, 0.0);
    CHECK(fabs(w1[0]) < 1e-12 * g0 && fabs(vsc_spring_stress(&s, 1.0)) < 1e-12 * g0);
    CHECK(fabs(vsc_spring_energy(&s, 1.0)) < 1e-12 * g0);
    printf("%-14s initial shear modulus %.6g Pa\n", law_name(&s), g0);
  }
}

/* |x - y| relative to max(|y|, scale) over random stretches, equibiaxial
 * (stress, derivatives, energy) and 2-D (W_i, W_ij, energy). */
static double law_distance(const vsc_spring *x, const vsc_spring *y, double scale) {
  double worst = 0.0;
  const unsigned long saved = rng_state;
  rng_state = 777; /* the same points at every call */
  for (int k = 0; k < 30; k++) {
    const double a = uniform(0.5, 4.0);
    double u[3];
    double v[3];
    CHECK(vsc_spring_eval(x, a, &u[0], &u[1], &u[2]) == 0 && vsc_spring_eval(y, a, &v[0], &v[1], &v[2]) == 0);
    for (int j = 0; j < 3; j++) {
      worst = fmax(worst, fabs(u[j] - v[j]) / fmax(fabs(v[j]), scale));
    }
    worst = fmax(worst, fabs(vsc_spring_energy(x, a) - vsc_spring_energy(y, a)) / fmax(vsc_spring_energy(y, a), scale));
    const double b1 = uniform(0.5, 3.0);
    const double b2 = uniform(0.5, 3.0);
    double p1[2];
    double p2[3];
    double pf[3];
    double q1[2];
    double q2[3];
    double qf[3];
    double wp = 0.0;
    double wq = 0.0;
    CHECK(vsc_spring_eval2(x, b1, b2, p1, p2, pf) == 0 && vsc_spring_eval2(y, b1, b2, q1, q2, qf) == 0);
    CHECK(vsc_spring_energy2(x, b1, b2, &wp) == 0 && vsc_spring_energy2(y, b1, b2, &wq) == 0);
    for (int j = 0; j < 2; j++) {
      worst = fmax(worst, fabs(p1[j] - q1[j]) / fmax(fabs(q1[j]), scale));
      worst = fmax(worst, fabs(pf[0] * pf[1 + j] - qf[0] * qf[1 + j]) / fmax(fabs(qf[0] * qf[1 + j]), scale));
    }
    for (int j = 0; j < 3; j++) {
      worst = fmax(worst, fabs(p2[j] - q2[j]) / fmax(fabs(q2[j]), scale));
    }
    worst = fmax(worst, fabs(wp - wq) / fmax(wq, scale));
  }
  rng_state = saved;
  return worst;
}

static void test_equivalences(void) {
  const double mu = 24.5e3;
  vsc_spring nh = test_law(1, mu);
  vsc_spring og = test_law(4, mu);
  og.ogden_mu_Pa[0] = mu;
  og.ogden_alpha[0] = 2.0;
  og.ogden_mu_Pa[1] = og.ogden_alpha[1] = NAN;
  og.ogden_mu_Pa[2] = og.ogden_alpha[2] = NAN;
  CHECK(vsc_spring_ogden_terms(&og) == 1);
  vsc_spring mr = test_law(2, mu);
  mr.c10_Pa = 0.5 * mu;
  mr.c01_Pa = 0.0;
  vsc_spring ye = test_law(3, mu);
  ye.c10_Pa = 0.5 * mu;
  ye.c20_Pa = 0.0;
  ye.c30_Pa = 0.0;
  const double d_og = law_distance(&og, &nh, 1e-3 * mu);
  const double d_mr = law_distance(&mr, &nh, 1e-3 * mu);
  const double d_ye = law_distance(&ye, &nh, 1e-3 * mu);
  printf("neo-Hookean equivalences (relative): ogden alpha=2 %.1e, mooney-rivlin c01=0 %.1e, yeoh c20=c30=0 %.1e\n",
         d_og, d_mr, d_ye);
  CHECK(d_og < 1e-13 && d_mr < 1e-13 && d_ye < 1e-13);
  /* Gent with a huge J is neo-Hookean (mu J alone overflows: the stress
   * is evaluated as mu (J / E)) */
  vsc_spring ge = test_law(0, mu);
  ge.jlim = 1e306;
  double d_ge = 0.0;
  for (int k = 0; k < 30; k++) {
    const double a = 0.5 + 0.12 * k;
    double u[3];
    double v[3];
    double w[3];
    CHECK(vsc_spring_eval(&ge, a, &u[0], &u[1], &u[2]) == 0 && vsc_spring_eval(&nh, a, &v[0], &v[1], &v[2]) == 0);
    /* the inline form with 1/a given is the same law */
    CHECK(vsc_spring_eval_inv(&ge, a, 1.0 / a, &w[0], &w[1], &w[2]) == 0);
    for (int j = 0; j < 3; j++) {
      d_ge = fmax(d_ge, fabs(u[j] - v[j]) / fmax(fabs(v[j]), 1e-3 * mu));
      CHECK(w[j] == u[j]);
    }
  }
  printf("gent jlim = 1e306 against neo-hookean (equibiaxial stress and derivatives): %.1e\n", d_ge);
  CHECK(d_ge < 1e-13);
  CHECK(vsc_spring_shear_modulus_Pa(&og) == mu && vsc_spring_shear_modulus_Pa(&mr) == mu &&
        vsc_spring_shear_modulus_Pa(&ye) == mu);
  /* Ogden alpha = -2: W = (mu/2)(I2 - 3), Mooney-Rivlin c10 -> 0, c01 = mu/2
   * (c10 tiny rather than 0: the flow factor is 2 dW/dI1 > 0) */
  og.ogden_alpha[0] = -2.0;
  mr.c10_Pa = 1e-14 * mu;
  mr.c01_Pa = 0.5 * mu;
  const double d_i2 = law_distance(&og, &mr, 1e-3 * mu);
  printf("ogden alpha=-2 against mooney-rivlin c10 = 1e-14 mu, c01 = mu/2: %.1e\n", d_i2);
  CHECK(d_i2 < 1e-11);
  /* two terms alpha = 2, -2: Mooney-Rivlin */
  og.ogden_mu_Pa[0] = 0.8 * mu;
  og.ogden_alpha[0] = 2.0;
  og.ogden_mu_Pa[1] = 0.2 * mu;
  og.ogden_alpha[1] = -2.0;
  mr.c10_Pa = 0.4 * mu;
  mr.c01_Pa = 0.1 * mu;
  const double d_2 = law_distance(&og, &mr, 1e-3 * mu);
  printf("ogden (2, -2) against mooney-rivlin: %.1e\n", d_2);
  CHECK(d_2 < 1e-13);
}

/* Cohen's Pade form, as the issue writes it: sigma = mu zeta dev B, with
 * zeta = (lambda_L / (3 lambda_bar)) z (3 - z^2)/(1 - z^2). */
static double cohen_zeta(double mu, double lock, double i1) {
  const double lbar = sqrt(i1 / 3.0);
  const double z = lbar / lock;
  return mu * lock / (3.0 * lbar) * z * (3.0 - z * z) / (1.0 - z * z);
}

static void test_arruda_boyce(void) {
  const vsc_spring ab = test_law(5, 30e3);
  const double mu = ab.mu_Pa;
  const double lock = ab.lambda_lock;
  double worst = 0.0;
  for (int k = 0; k < 50; k++) {
    const double a = uniform(0.5, 0.999 * vsc_spring_max_stretch(&ab));
    const double i1 = 2.0 * a * a + pow(a, -4.0);
    const double want = cohen_zeta(mu, lock, i1) * (a * a - pow(a, -4.0));
    worst = fmax(worst, fabs(vsc_spring_stress(&ab, a) - want) / fabs(want));
    const double b1 = uniform(0.5, 4.0);
    const double b2 = uniform(0.5, 4.0);
    const double b3s = 1.0 / (b1 * b1 * b2 * b2);
    const double j1 = b1 * b1 + b2 * b2 + b3s;
    double w1[2];
    if (!(j1 < 3.0 * lock * lock * 0.999)) {
      CHECK(vsc_spring_eval2(&ab, b1, b2, w1, NULL, NULL) != 0);
      continue;
    }
    CHECK(vsc_spring_eval2(&ab, b1, b2, w1, NULL, NULL) == 0);
    /* t_1 - t_3 = b1 W_1 */
    const double want2 = cohen_zeta(mu, lock, j1) * (b1 * b1 - b3s);
    worst = fmax(worst, fabs(b1 * w1[0] - want2) / fabs(want2));
  }
  printf("arruda-boyce against Cohen's Pade stress: %.1e\n", worst);
  CHECK(worst < 1e-12);
  /* initial shear modulus: the limit of mu zeta at I1 = 3 */
  CHECK_CLOSE(vsc_spring_shear_modulus_Pa(&ab), cohen_zeta(mu, lock, 3.0), 1e-14, 0.0);
  /* lambda_L -> infinity: neo-Hookean with the same mu, the distance
   * falling as lambda_L^-2 (zeta = 1 + (2/3) z^2 + O(z^4), z^2 = I1/(3 lambda_L^2)) */
  vsc_spring big = ab;
  vsc_spring nh = test_law(1, mu);
  big.lambda_lock = 1e3;
  const double d3 = law_distance(&big, &nh, 1e-3 * mu);
  big.lambda_lock = 1e4;
  const double d4 = law_distance(&big, &nh, 1e-3 * mu);
  printf("arruda-boyce against neo-hookean: lambda_L = 1e3 %.2e, 1e4 %.2e (ratio %.1f)\n", d3, d4, d3 / d4);
  CHECK(d4 < 1e-5 && d3 / d4 > 80.0 && d3 / d4 < 120.0);
  /* small strain: against Gent and neo-Hookean of the same initial modulus,
   * the stresses agree to first order in the strain, the ratio differing
   * from 1 at second order only */
  vsc_spring g = test_law(0, vsc_spring_shear_modulus_Pa(&ab));
  nh.mu_Pa = vsc_spring_shear_modulus_Pa(&ab);
  for (int k = 1; k <= 3; k++) {
    const double e = pow(10.0, -k - 1);
    const double s_ab = vsc_spring_stress(&ab, 1.0 + e);
    const double r_nh = fabs(s_ab / vsc_spring_stress(&nh, 1.0 + e) - 1.0);
    const double r_g = fabs(s_ab / vsc_spring_stress(&g, 1.0 + e) - 1.0);
    printf("  strain %.0e: arruda-boyce / neo-hookean - 1 = %.2e, / gent - 1 = %.2e\n", e, r_nh, r_g);
    CHECK(r_nh < 0.1 * e * e && r_g < 0.1 * e * e);
  }
}

static void test_locks(void) {
  const vsc_spring ab = test_law(5, 30e3);
  const double amax = vsc_spring_max_stretch(&ab);
  /* 2 a^2 + a^-4 = 3 lambda_L^2 at the lock */
  CHECK_CLOSE(2.0 * amax * amax + pow(amax, -4.0), 3.0 * ab.lambda_lock * ab.lambda_lock, 1e-13, 0.0);
  double s = 0.0;
  CHECK(vsc_spring_eval(&ab, amax * (1.0 - 1e-9), &s, NULL, NULL) == 0 && isfinite(s) && s > 1e6 * ab.mu_Pa);
  CHECK(vsc_spring_eval(&ab, amax * (1.0 + 1e-9), &s, NULL, NULL) == -1);
  CHECK(isnan(vsc_spring_stress(&ab, amax * 1.01)));
  CHECK(isnan(vsc_spring_stress(&ab, 100.0)));
  CHECK(isnan(vsc_spring_energy(&ab, amax * 1.01)));
  double w1[2];
  double w = 0.0;
  /* I1 = 144 + 1 + 1/144 > 3 lambda_L^2 = 107.6 */
  CHECK(vsc_spring_eval2(&ab, 12.0, 1.0, w1, NULL, NULL) == -1);
  CHECK(vsc_spring_energy2(&ab, 12.0, 1.0, &w) == -1);
  CHECK(vsc_spring_eval2(&ab, 10.0, 1.0, w1, NULL, NULL) == 0);
  CHECK(vsc_spring_eval2(&ab, 0.0, 1.0, w1, NULL, NULL) == -1);
  /* every law refuses a <= 0; the laws without a lock are finite far out */
  for (int l = 0; l < N_TEST_LAWS; l++) {
    const vsc_spring x = test_law(l, 30e3);
    CHECK(vsc_spring_eval(&x, 0.0, &s, NULL, NULL) == -1 && vsc_spring_eval(&x, -1.0, &s, NULL, NULL) == -1);
    if (x.model == VSC_SPRING_GENT || x.model == VSC_SPRING_ARRUDA_BOYCE) {
      CHECK(isfinite(vsc_spring_max_stretch(&x)));
    } else {
      CHECK(isinf(vsc_spring_max_stretch(&x)));
      CHECK(isfinite(vsc_spring_stress(&x, 50.0)) && vsc_spring_stress(&x, 50.0) > 0.0);
    }
  }
  /* an Ogden power that overflows is refused, not returned as inf */
  vsc_spring og = test_law(4, 30e3);
  og.ogden_alpha[1] = 50.0;
  CHECK(vsc_spring_eval(&og, 1e7, &s, NULL, NULL) == -1);
  CHECK(isnan(vsc_spring_stress(&og, 1e7)));
  CHECK(vsc_spring_eval2(&og, 1e7, 1.0, w1, NULL, NULL) == -1);
}

static void test_keys_and_moduli(void) {
  const char *key = NULL;
  const char *unit = NULL;
  double v = 0.0;
  const vsc_spring og = test_law(4, 30e3);
  const char *want[] = {"mu1", "alpha1", "mu2", "alpha2", "mu3", "alpha3"};
  int n = 0;
  while (vsc_spring_key(&og, n, &key, &v, &unit) == VSC_OK) {
    CHECK(n < 6 && strcmp(key, want[n]) == 0);
    CHECK(strcmp(unit, n % 2 ? "" : "Pa") == 0);
    CHECK(v == (n % 2 ? og.ogden_alpha[n / 2] : og.ogden_mu_Pa[n / 2]));
    n++;
  }
  CHECK(n == 6);
  const vsc_spring nh = test_law(1, 30e3);
  CHECK(vsc_spring_key(&nh, 0, &key, &v, NULL) == VSC_OK && strcmp(key, "mu") == 0 && v == 30e3);
  CHECK(vsc_spring_key(&nh, 1, &key, &v, NULL) == VSC_ERANGE);
  const vsc_spring ye = test_law(3, 30e3);
  n = 0;
  while (vsc_spring_key(&ye, n, &key, NULL, NULL) == VSC_OK) {
    CHECK(strcmp(key, (const char *[]){"c10", "c20", "c30"}[n]) == 0);
    n++;
  }
  CHECK(n == 3);
  CHECK(vsc_spring_key(&ye, -1, &key, NULL, NULL) == VSC_ERANGE);
  /* moduli by their formulas */
  const vsc_spring mr = test_law(2, 30e3);
  CHECK(vsc_spring_shear_modulus_Pa(&mr) == 2.0 * (mr.c10_Pa + mr.c01_Pa));
  CHECK(vsc_spring_shear_modulus_Pa(&ye) == 2.0 * ye.c10_Pa);
  CHECK_CLOSE(vsc_spring_shear_modulus_Pa(&og), 30e3, 1e-15, 0.0);
  /* branch viscosity: tau x G0, or the viscosity given */
  vsc_branch br;
  memset(&br, 0, sizeof br);
  br.spring = og;
  br.tau_s = 10.0;
  CHECK_CLOSE(vsc_branch_viscosity_Pa_s(&br), 10.0 * vsc_spring_shear_modulus_Pa(&og), 1e-15, 0.0);
  CHECK(vsc_branch_tau_s(&br) == 10.0);
  br.tau_s = NAN;
  br.viscosity_Pa_s = 6e5;
  CHECK(vsc_branch_viscosity_Pa_s(&br) == 6e5);
  CHECK_CLOSE(vsc_branch_tau_s(&br), 20.0, 1e-14, 0.0);
}

int main(void) {
  test_equibiaxial();
  test_plane();
  test_equibiaxial_is_plane_and_small_strain();
  test_equivalences();
  test_arruda_boyce();
  test_locks();
  test_keys_and_moduli();
  VTEST_DONE();
}
