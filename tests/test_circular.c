/* The circular actuator (shape = circular): stresses against an
 * independently written energy, the equibiaxial limit against spring.c,
 * the rest state, the centre's dashpot law against the seed's eq. (2),
 * mesh convergence order, the limit cycle, profiles and error paths.
 * The comparison with an independent shooting solution of the radial ODE
 * is tests/reference/circular_shooting.py. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "circular.h"
#include "homog.h"
#include "system_circular.h"
#include "viscodea/viscodea.h"
#include "vtest.h"

static void seed_circular(vsc_config *c, vsc_seed_case which, int elements) {
  vsc_config_init_seed(c, which);
  c->geometry.shape = VSC_SHAPE_CIRCULAR;
  c->geometry.electrode_radius_m = 0.010;
  c->geometry.ring_radius_m = 0.030;
  c->geometry.elements = elements;
}

/* Gent energy in principal stretches, written here from its definition. */
static double w_gent(const vsc_spring *s, double b1, double b2) {
  const double i1 = b1 * b1 + b2 * b2 + 1.0 / (b1 * b1 * b2 * b2);
  if (s->model == VSC_SPRING_NEO_HOOKEAN) {
    return 0.5 * s->mu_Pa * (i1 - 3.0);
  }
  return -0.5 * s->mu_Pa * s->jlim * log(1.0 - (i1 - 3.0) / s->jlim);
}

/* Energy per unit reference volume of element e, from the model statement. */
static double w_elem(const vsc_config *c, int disc, double l1, double l2, const double *xi, double v) {
  double w = w_gent(&c->equilibrium, l1, l2);
  for (int b = 0; b < c->n_branches; b++) {
    w += w_gent(&c->branch[b].spring, l1 / xi[2 * b], l2 / xi[2 * b + 1]);
  }
  if (disc) {
    const double lp = c->prestretch;
    if (c->electrode_thickness_m > 0.0) {
      w += c->electrode_thickness_m * lp * lp / c->thickness_m * w_gent(&c->electrode, l1 / lp, l2 / lp);
    }
    const double e = v / c->thickness_m;
    w -= 0.5 * c->permittivity_F_per_m * e * e * l1 * l1 * l2 * l2;
  }
  return w;
}

static void test_stresses(void) {
  vsc_config c;
  seed_circular(&c, VSC_SEED_HYDROGEL, 16);
  vsc_circ *m = NULL;
  CHECK(vsc_circ_alloc(&c, &m, NULL) == VSC_OK);
  const double xi[2] = {2.7, 3.3};
  const double v = 3000.0;
  const double pts[3][2] = {{3.1, 3.4}, {2.6, 3.9}, {3.6, 3.0}};
  for (int d = 0; d < 2; d++) {
    const int e = d ? 0 : m->ne - 1; /* an electroded and a passive element */
    for (int p = 0; p < 3; p++) {
      const double l1 = pts[p][0];
      const double l2 = pts[p][1];
      double s[2];
      double k[3];
      CHECK(vsc_circ_element(m, e, l1, l2, xi, v, s, k) == 0);
      const double h = 1e-5;
      const double fd1 = (w_elem(&c, d, l1 + h, l2, xi, v) - w_elem(&c, d, l1 - h, l2, xi, v)) / (2 * h);
      const double fd2 = (w_elem(&c, d, l1, l2 + h, xi, v) - w_elem(&c, d, l1, l2 - h, xi, v)) / (2 * h);
      CHECK_CLOSE(s[0], fd1, 1e-7, 1e-4);
      CHECK_CLOSE(s[1], fd2, 1e-7, 1e-4);
      /* tangent against differences of the stresses */
      double sp[2];
      double sm[2];
      CHECK(vsc_circ_element(m, e, l1 + h, l2, xi, v, sp, NULL) == 0);
      CHECK(vsc_circ_element(m, e, l1 - h, l2, xi, v, sm, NULL) == 0);
      CHECK_CLOSE(k[0], (sp[0] - sm[0]) / (2 * h), 1e-7, 1e-3);
      CHECK_CLOSE(k[1], (sp[1] - sm[1]) / (2 * h), 1e-7, 1e-3);
      CHECK(vsc_circ_element(m, e, l1, l2 + h, xi, v, sp, NULL) == 0);
      CHECK(vsc_circ_element(m, e, l1, l2 - h, xi, v, sm, NULL) == 0);
      CHECK_CLOSE(k[2], (sp[1] - sm[1]) / (2 * h), 1e-7, 1e-3);
    }
  }
  /* Equibiaxial limit: nominal = Cauchy / lambda, with spring.c's stresses
   * and the homogeneous model's Maxwell stress. */
  const double lam = 3.4;
  const double x = 3.1;
  const double xe[2] = {x, x};
  double s[2];
  CHECK(vsc_circ_element(m, 0, lam, lam, xe, v, s, NULL) == 0);
  const double lp = c.prestretch;
  const double w = c.electrode_thickness_m * lp * lp / c.thickness_m;
  const double cauchy = vsc_spring_stress(&c.equilibrium, lam) + vsc_spring_stress(&c.branch[0].spring, lam / x) +
                        w * vsc_spring_stress(&c.electrode, lam / lp) -
                        c.permittivity_F_per_m * v * v * pow(lam, 4) / (c.thickness_m * c.thickness_m);
  CHECK_CLOSE(s[0], cauchy / lam, 1e-13, 1e-9);
  CHECK_CLOSE(s[1], cauchy / lam, 1e-13, 1e-9);
  /* Outside the Gent limit the element refuses. */
  CHECK(vsc_circ_element(m, 0, 12.0, 12.0, xe, v, s, NULL) == -1);
  CHECK(vsc_circ_element(m, 0, -1.0, 3.0, xe, v, s, NULL) == -1);
  vsc_circ_free(m);
}

/* V = 0: the prestretched state is an equilibrium and stays exactly so. */
static void test_rest(void) {
  vsc_config c;
  seed_circular(&c, VSC_SEED_CARBON_GREASE, 24);
  c.voltage.peak_V = 0.0;
  c.voltage.cycles = 3;
  vsc_result *r = NULL;
  vsc_error e;
  CHECK(vsc_run(&c, NULL, &r, &e) == VSC_OK);
  if (r == NULL) {
    return;
  }
  CHECK(vsc_result_n_cycles(r) == 3);
  for (int i = 0; i < vsc_result_n_cycles(r); i++) {
    CHECK(fabs(vsc_result_cycle(r, i)->max_strain) <= 1e-13);
    CHECK(fabs(vsc_result_cycle(r, i)->residual_strain) <= 1e-13);
  }
  CHECK(vsc_result_n_profiles(r) == 6);
  CHECK(vsc_result_profile_rows(r) == 24);
  CHECK(vsc_result_profile_cols(r) == 8);
  double worst = 0.0;
  for (size_t p = 0; p < vsc_result_n_profiles(r); p++) {
    const vsc_profile *pr = vsc_result_profile(r, p);
    for (size_t i = 0; i < vsc_result_profile_rows(r); i++) {
      const double *row = pr->data + i * vsc_result_profile_cols(r);
      for (int j = 2; j <= 5; j++) { /* lambda1, lambda2, xi1, xi2 */
        worst = fmax(worst, fabs(row[j] - c.prestretch));
      }
      worst = fmax(worst, fabs(row[6] - row[7]) / fabs(row[6])); /* relative */
      worst = fmax(worst, fabs(row[1] - c.prestretch * row[0]) / row[0]);
    }
  }
  printf("rest state: largest deviation %.3g\n", worst);
  CHECK(worst <= 1e-13);
  vsc_result_free(r);
}

/* At the centre the deformation is equibiaxial: the 2-D dashpot law must
 * give exactly the seed's eq. (2), dxi/dt = (xi/eta) sigma_beta(lambda/xi). */
static void test_centre_rates(void) {
  vsc_config c;
  seed_circular(&c, VSC_SEED_HYDROGEL, 20);
  vsc_circ_sys cs;
  vsc_system sys;
  CHECK(vsc_circ_system(&cs, &c, 0, &sys, NULL) == VSC_OK);
  double *y = malloc((size_t)sys.n * sizeof *y);
  double *yd = malloc((size_t)sys.n * sizeof *yd);
  sys.ops->initial(sys.ctx, y);
  for (int e = 0; e < cs.m->ne; e++) {
    const double f = 1.0 + 0.03 * sin(0.7 * e);
    y[2 * e] = c.prestretch * f;
    y[2 * e + 1] = c.prestretch * f * (e == 0 ? 1.0 : 1.01);
  }
  const double v = 3500.0;
  CHECK(sys.ops->rhs(sys.ctx, 0.0, v, 250.0, y, yd) == 0);
  vsc_circ_eq eq;
  double *r = malloc((size_t)(cs.m->ne + 1) * sizeof *r);
  CHECK(vsc_circ_sys_solve(&cs, y, v, r, &eq) == 0);
  double l1;
  double l2;
  vsc_circ_stretches(cs.m, r, 0, &l1, &l2);
  CHECK(l1 == l2);
  CHECK(l1 > c.prestretch); /* the electroded centre expands */
  vsc_homog hm;
  vsc_homog_init(&hm, &c);
  double rate = 0.0;
  CHECK(vsc_homog_dashpots(&hm, l1, y, &rate, NULL, NULL, NULL) == 0);
  CHECK_CLOSE(yd[0], rate, 1e-12, 0.0);
  CHECK_CLOSE(yd[1], rate, 1e-12, 0.0);
  CHECK(fabs(rate) > 0.0);
  free(r);
  free(y);
  free(yd);
  vsc_circ_system_free(&cs);
}

static double qs_strain(int elements, double v) {
  vsc_config c;
  seed_circular(&c, VSC_SEED_CARBON_GREASE, elements);
  double st = NAN;
  CHECK(vsc_equilibrium_stretch(&c, VSC_QS_INSTANTANEOUS, v, &st, NULL) == VSC_OK);
  return pow(st / c.prestretch, 2) - 1.0;
}

static double run_strain(int elements, int cycles) {
  vsc_config c;
  seed_circular(&c, VSC_SEED_CARBON_GREASE, elements);
  c.voltage.cycles = cycles;
  vsc_run_options o;
  vsc_run_options_default(&o);
  o.compute_steady = 0;
  o.record_history = 0;
  o.record_profiles = 0;
  vsc_result *r = NULL;
  CHECK(vsc_run(&c, &o, &r, NULL) == VSC_OK);
  const double s = vsc_result_last_max_strain(r);
  vsc_result_free(r);
  return s;
}

/* Linear elements with midpoint quadrature: second order in h. */
static void test_mesh_order(void) {
  double s[5];
  const int n0 = 12; /* keeps the disc / annulus split at 1 : 2, nested meshes */
  for (int k = 0; k < 5; k++) {
    s[k] = qs_strain(n0 << k, 4000.0);
  }
  for (int k = 0; k + 2 < 5; k++) {
    const double p = log2((s[k] - s[k + 1]) / (s[k + 1] - s[k + 2]));
    printf("quasi-static strain: N = %d..%d observed order %.3f\n", n0 << k, n0 << (k + 2), p);
    CHECK(p > 1.9 && p < 2.1);
  }
  /* The viscous run converges at the same order (5 cycles). */
  const double a = run_strain(12, 5);
  const double b = run_strain(24, 5);
  const double d = run_strain(48, 5);
  const double p = log2((a - b) / (b - d));
  printf("viscous run, cycle 5: observed order %.3f (diffs %.3g %.3g)\n", p, a - b, b - d);
  CHECK(p > 1.8 && p < 2.2);
  /* The default mesh is within 1e-6 of the Richardson limit. */
  const double rich = d + (d - b) / 3.0;
  vsc_config c;
  seed_circular(&c, VSC_SEED_CARBON_GREASE, 0);
  const double def = run_strain(0, 5);
  printf("default mesh (%d elements): strain error %.3g\n", VSC_CIRC_DEFAULT_ELEMENTS, def - rich);
  CHECK(fabs(def - rich) <= 1e-6);
}

/* The limit cycle (Anderson acceleration) against a long run. */
static void test_steady(void) {
  vsc_config c;
  seed_circular(&c, VSC_SEED_CARBON_GREASE, 12);
  c.voltage.cycles = 5;
  vsc_run_options o;
  vsc_run_options_default(&o);
  o.record_history = 0;
  vsc_result *r = NULL;
  CHECK(vsc_run(&c, &o, &r, NULL) == VSC_OK);
  const vsc_steady *st = vsc_result_steady(r);
  CHECK(st->found == 1);
  /* the long run as tight as the limit-cycle map (1e-2 x rtol) */
  c.voltage.cycles = 300;
  c.solver.rtol *= 1e-2;
  c.solver.atol *= 1e-2;
  o.compute_steady = 0;
  vsc_result *lr = NULL;
  CHECK(vsc_run(&c, &o, &lr, NULL) == VSC_OK);
  printf("steady max strain %.12f, cycle 300 %.12f\n", st->max_strain, vsc_result_last_max_strain(lr));
  CHECK_CLOSE(st->max_strain, vsc_result_last_max_strain(lr), 0.0, 1e-8);
  CHECK_CLOSE(st->residual_strain, vsc_result_cycle(lr, 299)->residual_strain, 0.0, 1e-8);
  vsc_result_free(r);
  vsc_result_free(lr);
}

static void test_errors(void) {
  vsc_config c;
  vsc_error e;
  seed_circular(&c, VSC_SEED_CARBON_GREASE, 16);
  int exists = 0;
  double v = 0.0;
  double st = 0.0;
  CHECK(vsc_critical_voltage(&c, VSC_QS_INSTANTANEOUS, &exists, &v, &st, &e) == VSC_EINVAL);
  CHECK(strcmp(e.key, "geometry.shape") == 0);
  CHECK(vsc_equilibrium_voltage(&c, VSC_QS_INSTANTANEOUS, 3.2, &v, &e) == VSC_EINVAL);
  c.geometry.ring_radius_m = 0.005;
  vsc_result *r = NULL;
  CHECK(vsc_run(&c, NULL, &r, &e) == VSC_EINVAL && r == NULL);
  CHECK(strcmp(e.key, "geometry.ring_radius") == 0);
  /* Homogeneous runs have no profiles. */
  vsc_config_init_seed(&c, VSC_SEED_CARBON_GREASE);
  c.voltage.cycles = 1;
  CHECK(vsc_run(&c, NULL, &r, &e) == VSC_OK);
  CHECK(vsc_result_n_profiles(r) == 0 && vsc_result_profile(r, 0) == NULL);
  CHECK(vsc_result_profile_name(r, 0) == NULL);
  vsc_result_free(r);
}

/* A run that ends at an instability in cycle 1 still has the profile a
 * user wants: the one at the instability (before: none, and a profiles
 * file of a header without rows). */
static void check_instability_profile(const vsc_result *r) {
  const vsc_instability *in = vsc_result_instability(r);
  CHECK(vsc_result_n_cycles(r) == 0);
  CHECK(vsc_result_n_profiles(r) == 1);
  const vsc_profile *pr = vsc_result_profile(r, 0);
  if (pr == NULL) {
    return;
  }
  CHECK(pr->at_end == VSC_PROFILE_AT_INSTABILITY && pr->cycle == 1);
  CHECK(pr->time_s == in->time_s && pr->voltage_V == in->voltage_V);
  const size_t rows = vsc_result_profile_rows(r);
  const size_t cols = vsc_result_profile_cols(r);
  const size_t cR = vsc_result_profile_column(r, "R_m");
  const size_t c2 = vsc_result_profile_column(r, "lambda2");
  const size_t cs1 = vsc_result_profile_column(r, "s1_Pa");
  const size_t cs2 = vsc_result_profile_column(r, "s2_Pa");
  CHECK(rows > 0 && cR < cols && c2 < cols && cs1 < cols && cs2 < cols);
  /* the hoop stretch of the last element inside the electrode against the
   * reported stretch r(A)/A at its edge; the smallest principal stress */
  double hoop_edge = NAN;
  double smin = INFINITY;
  double smax = 0.0;
  for (size_t i = 0; i < rows; i++) {
    const double *row = pr->data + i * cols;
    if (row[cR] < 0.010 / 3.0) { /* R in the prestretched frame / lambda_p: the reference radius */
      hoop_edge = row[c2];
    }
    smin = fmin(smin, fmin(row[cs1], row[cs2]));
    smax = fmax(smax, fmax(fabs(row[cs1]), fabs(row[cs2])));
  }
  CHECK_CLOSE(hoop_edge, in->stretch, 0.03, 0.0);
  if (in->kind == VSC_INSTAB_WRINKLING) {
    CHECK(fabs(smin) < 1e-6 * smax); /* a principal stress reached zero */
  }
}

/* Wrinkling of the disc (the seed's membrane at 9 kV) and pull-in of a
 * neo-Hookean membrane on a wide ring: both stop the run and say where.
 * Their voltages are checked against the shooting solution in
 * circular_shooting.py; here the report itself. */
static void test_events(void) {
  vsc_config c;
  seed_circular(&c, VSC_SEED_CARBON_GREASE, 24);
  c.voltage.peak_V = 9000.0;
  vsc_result *r = NULL;
  CHECK(vsc_run(&c, NULL, &r, NULL) == VSC_INSTABILITY);
  const vsc_instability *in = vsc_result_instability(r);
  CHECK(in->occurred && in->kind == VSC_INSTAB_WRINKLING && in->cycle == 1);
  /* The disc deforms homogeneously: it slackens as a whole, inside it. */
  CHECK(in->radius_m > 0.0 && in->radius_m < 0.010);
  CHECK(in->direction == 1 || in->direction == 2);
  CHECK(!vsc_result_steady(r)->found);
  check_instability_profile(r); /* the default options record profiles */
  vsc_result_free(r);

  seed_circular(&c, VSC_SEED_CARBON_GREASE, 48);
  c.equilibrium.model = VSC_SPRING_NEO_HOOKEAN;
  c.branch[0].spring.model = VSC_SPRING_NEO_HOOKEAN;
  c.geometry.ring_radius_m = 0.1;
  c.voltage.peak_V = 7000.0;
  CHECK(vsc_run(&c, NULL, &r, NULL) == VSC_INSTABILITY);
  in = vsc_result_instability(r);
  CHECK(in->occurred && in->kind == VSC_INSTAB_PULL_IN);
  /* The critical mode is largest at the electrode edge. */
  CHECK_CLOSE(in->radius_m, 0.010, 0.0, 1e-9);
  CHECK(in->voltage_V > 4000.0 && in->voltage_V < 7000.0);
  check_instability_profile(r);
  vsc_result_free(r);
}

int main(void) {
  test_stresses();
  test_rest();
  test_centre_rates();
  test_mesh_order();
  test_steady();
  test_errors();
  test_events();
  VTEST_DONE();
}
