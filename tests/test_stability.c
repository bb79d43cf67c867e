/* The stability curves against the closed form of the elastic force
 * balance (1') written out here independently, the stiffening limit
 * against its defining equation, the critical voltages against a fine scan
 * of that closed form, and the two limits the curves stand for against
 * time integrations: a ramp fast against tau folds at the instantaneous
 * critical voltage; a ramp slow against tau follows the relaxed curve.
 * (vsc_stability_compute: the data behind `viscodea stability`.) */
#include <math.h>
#include <string.h>

#include "closed_form.h"
#include "viscodea/viscodea.h"
#include "vtest.h"

/* Stretch a > 1 at which a Gent spring of limit J reaches it:
 * 2 a^2 + a^-4 - 3 = J, by bisection. */
static double gent_limit(double jlim) {
  double lo = 1.0;
  double hi = 100.0;
  for (int i = 0; i < 200; i++) {
    const double mid = 0.5 * (lo + hi);
    if (2.0 * mid * mid + pow(mid, -4.0) - 3.0 < jlim) {
      lo = mid;
    } else {
      hi = mid;
    }
  }
  return lo;
}

/* First local maximum of volts() above lam0 by a scan of step h. */
static double scan_max(const vsc_config *c, double xi, double lim, double h, double *lam_at) {
  double prev = 0.0;
  for (double lam = c->prestretch + h; lam < lim; lam += h) {
    const double v = volts(c, lam, xi);
    if (v < prev) {
      *lam_at = lam - h;
      return prev;
    }
    prev = v;
  }
  *lam_at = NAN;
  return NAN;
}

/* Curve m's voltage at point i, its stretch and strain. */
static double v_at(const vsc_stability *d, int m, size_t i) {
  const vsc_stability_point *p = &vsc_stability_points(d, NULL)[i];
  return m == VSC_QS_INSTANTANEOUS ? p->voltage_instantaneous_V : p->voltage_relaxed_V;
}
static double lam_at_point(const vsc_stability *d, size_t i) { return vsc_stability_points(d, NULL)[i].stretch; }
static double strain_at(const vsc_stability *d, size_t i) { return vsc_stability_points(d, NULL)[i].areal_strain; }
static const vsc_stability_curve *cv(const vsc_stability *d, int m) { return vsc_stability_curve_of(d, m); }
static size_t n_points(const vsc_stability *d) {
  size_t n = 0;
  vsc_stability_points(d, &n);
  return n;
}

static void test_fold_case(void) {
  vsc_config c;
  vsc_config_init_seed(&c, VSC_SEED_CARBON_GREASE);
  c.prestretch = 2.0;
  vsc_stability *d = NULL;
  vsc_error err;
  CHECK(vsc_stability_compute(&c, 300, &d, &err) == VSC_OK);
  const double lim = gent_limit(c.equilibrium.jlim); /* spring alpha sees lambda */
  /* beta sees lambda/lambda_p when frozen: its limit lies beyond alpha's */
  CHECK(c.prestretch * gent_limit(c.branch[0].spring.jlim) > lim);
  CHECK_CLOSE(cv(d, VSC_QS_INSTANTANEOUS)->stretch_limit, lim, 1e-10, 0.0);
  CHECK_CLOSE(cv(d, VSC_QS_RELAXED)->stretch_limit, lim, 1e-10, 0.0);
  CHECK(n_points(d) == 300);
  CHECK(lam_at_point(d, 0) == 2.0 && lam_at_point(d, 299) < lim);
  for (size_t i = 0; i < n_points(d); i++) {
    CHECK_CLOSE(strain_at(d, i), pow(lam_at_point(d, i) / 2.0, 2.0) - 1.0, 1e-14, 1e-15);
    if (i == 0) {
      CHECK_CLOSE(v_at(d, 0, i), 0.0, 0.0, 1e-6);
      CHECK_CLOSE(v_at(d, 1, i), 0.0, 0.0, 1e-6);
      continue;
    }
    CHECK_CLOSE(v_at(d, VSC_QS_INSTANTANEOUS, i), volts(&c, lam_at_point(d, i), c.prestretch), 1e-11, 0.0);
    CHECK_CLOSE(v_at(d, VSC_QS_RELAXED, i), volts(&c, lam_at_point(d, i), 0.0), 1e-11, 0.0);
  }
  /* critical points: the first maxima of the closed form */
  for (int m = 0; m < 2; m++) {
    double lam_at = 0.0;
    const double vmax = scan_max(&c, m == VSC_QS_INSTANTANEOUS ? c.prestretch : 0.0, lim, 1e-5, &lam_at);
    CHECK(cv(d, m)->exists == 1);
    CHECK_CLOSE(cv(d, m)->critical_voltage_V, vmax, 1e-8, 0.0);
    CHECK_CLOSE(cv(d, m)->critical_stretch, lam_at, 0.0, 2e-5);
    CHECK_CLOSE(cv(d, m)->critical_strain, pow(cv(d, m)->critical_stretch / 2.0, 2.0) - 1.0, 1e-14, 0.0);
  }
  /* dashpots relaxed: the viscous branch no longer stiffens the membrane */
  CHECK(cv(d, VSC_QS_RELAXED)->critical_voltage_V < cv(d, VSC_QS_INSTANTANEOUS)->critical_voltage_V);

  /* What the curves stand for, checked by time integration (one cycle up
   * to 8 kV, above both critical voltages). A ramp of 1 MV/s lasts 8 ms
   * against tau = 400 s: the dashpots cannot move, and the run folds at the
   * instantaneous critical voltage. */
  vsc_run_options o;
  vsc_run_options_default(&o);
  o.record_history = 0;
  o.compute_steady = 0;
  vsc_config fast = c;
  fast.voltage.peak_V = 8000.0;
  fast.voltage.cycles = 1;
  fast.voltage.ramp_V_per_s = 1e6;
  vsc_result *r = NULL;
  CHECK(vsc_run(&fast, &o, &r, &err) == VSC_INSTABILITY);
  if (r) {
    CHECK_CLOSE(vsc_result_instability(r)->voltage_V, cv(d, VSC_QS_INSTANTANEOUS)->critical_voltage_V, 1e-4, 0.0);
    vsc_result_free(r);
  }
  /* At 0.01 V/s (a ramp of 8e5 s against tau = 400 s) the membrane stays
   * close to the relaxed curve and creeps across its fold without a loss of
   * equilibrium (no fold at the current dashpot stretch): no instability,
   * and the peak strain lies on the relaxed curve's stiffened part at 8 kV,
   * beyond the relaxed fold. So the relaxed critical voltage is not a
   * pull-in voltage of the viscoelastic model. */
  vsc_config slow = fast;
  slow.voltage.ramp_V_per_s = 0.01;
  r = NULL;
  CHECK(vsc_run(&slow, &o, &r, &err) == VSC_OK);
  if (r) {
    const double lam_max = vsc_result_cycle(r, 0)->max_stretch;
    CHECK(lam_max > cv(d, VSC_QS_RELAXED)->critical_stretch);
    CHECK_CLOSE(volts(&c, lam_max, 0.0), 8000.0, 1e-3, 0.0);
    vsc_result_free(r);
  }
  vsc_stability_free(d);
  d = NULL;
}

static void test_no_fold_case(void) {
  /* the seed at lambda_p = 3: V rises monotonically to the stiffening limit */
  vsc_config c;
  vsc_config_init_seed(&c, VSC_SEED_HYDROGEL);
  vsc_stability *d = NULL;
  vsc_error err;
  CHECK(vsc_stability_compute(&c, 100, &d, &err) == VSC_OK);
  const double lim = gent_limit(c.equilibrium.jlim);
  for (int m = 0; m < 2; m++) {
    double lam_at = 0.0;
    CHECK(isnan(scan_max(&c, m == VSC_QS_INSTANTANEOUS ? c.prestretch : 0.0, lim, 1e-4, &lam_at)));
    CHECK(cv(d, m)->exists == 0);
    CHECK(isnan(cv(d, m)->critical_voltage_V));
    CHECK_CLOSE(cv(d, m)->stretch_limit, lim, 1e-10, 0.0);
  }
  for (size_t i = 1; i < n_points(d); i++) {
    CHECK_CLOSE(v_at(d, VSC_QS_INSTANTANEOUS, i), volts(&c, lam_at_point(d, i), c.prestretch), 1e-11, 0.0);
    CHECK_CLOSE(v_at(d, VSC_QS_RELAXED, i), volts(&c, lam_at_point(d, i), 0.0), 1e-11, 0.0);
  }
  vsc_stability_free(d);
  d = NULL;

  /* neo-Hookean springs have no stiffening limit: the grid still ends */
  vsc_config nh;
  vsc_config_init_seed(&nh, VSC_SEED_CARBON_GREASE);
  nh.equilibrium.model = VSC_SPRING_NEO_HOOKEAN;
  nh.branch[0].spring.model = VSC_SPRING_NEO_HOOKEAN;
  CHECK(vsc_stability_compute(&nh, 50, &d, &err) == VSC_OK);
  CHECK(isinf(cv(d, 0)->stretch_limit) && isinf(cv(d, 1)->stretch_limit));
  CHECK(cv(d, 0)->exists == 1 && cv(d, 1)->exists == 1); /* neo-Hookean membranes always fold */
  CHECK(isfinite(vsc_stability_stretch_end(d)) && vsc_stability_stretch_end(d) > cv(d, 0)->critical_stretch);
  vsc_stability_free(d);
  d = NULL;

  /* an invalid configuration is refused with the key */
  c.prestretch = 0.9;
  CHECK(vsc_stability_compute(&c, 10, &d, &err) == VSC_EINVAL);
  CHECK(strstr(err.key, "prestretch") != NULL);
}

int main(void) {
  test_fold_case();
  test_no_fold_case();
  VTEST_DONE();
}
