/* The circular membrane with inertia (system_circular_dyn.c):
 *  - its lowest radial natural frequency at V = 0 (a uniform prestretch,
 *    isotropic: K11 (u'' + u'/R - u/R^2) = rho u'', u(0) = u(B) = 0) against
 *    the closed form j_1,1 / (2 pi B) sqrt(K11 / rho), j_1,1 the first zero
 *    of J1; second-order mesh convergence;
 *  - at 2 kV (a non-uniform equilibrium) the library's lumped-mass
 *    frequency against the generalised symmetric eigenproblem K phi =
 *    omega^2 M phi with the consistent mass matrix (gsl_eigen_gensymm):
 *    both converge to one value, their gap falling as h^2;
 *  - the quasi-static circular model is its low-frequency limit: the
 *    response's first harmonic approaches the quasi-static one as (f/f0)^2;
 *  - the energy balance per cycle, with the kinetic energy;
 *  - `run`'s limit cycle (Newton with the variational monodromy, steady.c)
 *    against the frequency response's orbit at the drive's frequency (its
 *    own shooting, response.c) with the seed's 400 s branch, and against
 *    brute-force cycling with a 10 ms branch. */
#include <gsl/gsl_eigen.h>
#include <gsl/gsl_sf_bessel.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "circular.h"
#include "system_circular_dyn.h"
#include "viscodea/viscodea.h"
#include "vtest.h"

#define PI 3.14159265358979323846
#define RHO 960.0

static void config(vsc_config *cfg, int elements) {
  vsc_config_init_seed(cfg, VSC_SEED_CARBON_GREASE);
  cfg->geometry.shape = VSC_SHAPE_CIRCULAR;
  cfg->geometry.electrode_radius_m = 0.01;
  cfg->geometry.ring_radius_m = 0.03;
  cfg->geometry.elements = elements;
  cfg->inertia.density_kg_per_m3 = RHO;
  cfg->voltage.waveform = VSC_WAVE_SINE;
  cfg->voltage.peak_V = NAN;
  cfg->voltage.offset_V = 2000.0;
  cfg->voltage.amplitude_V = 200.0;
  cfg->voltage.frequency_Hz = 10.0;
  cfg->voltage.cycles = 1;
}

/* K11 = d s1 / d l1 of every spring at the prestretch, the branch at rest
 * (b = 1), independently of the library: for Gent,
 * W(b1, b2) = -(mu J/2) ln(1 - (b1^2 + b2^2 + b1^-2 b2^-2 - 3)/J), so
 * W_11 = F' I_11 + F'' I_1^2 with F = -(mu J/2) ln(1 - x/J), x = I - 3. */
static double gent_w11(double mu, double jm, double b) {
  const double i1 = 2.0 * b * b + pow(b, -4.0) - 3.0;
  const double f1 = 0.5 * mu / (1.0 - i1 / jm);
  const double f2 = 0.5 * mu / (jm * (1.0 - i1 / jm) * (1.0 - i1 / jm));
  const double d1 = 2.0 * b - 2.0 * pow(b, -5.0); /* dI/db1 at b1 = b2 = b */
  const double d11 = 2.0 + 6.0 * pow(b, -6.0);    /* d2I/db1^2 */
  return f1 * d11 + f2 * d1 * d1;
}

static void test_bessel(void) {
  const double lp = 3.0;
  const double k11 = gent_w11(24.5e3, 110.0, lp) + gent_w11(40e3, 55.0, 1.0) / (lp * lp);
  const double b_ref = 0.03 / lp;
  const double j11 = gsl_sf_bessel_zero_J1(1);
  const double exact = j11 / (2.0 * PI * b_ref) * sqrt(k11 / RHO);
  double prev_err = NAN;
  for (int ne = 16; ne <= 256; ne *= 2) {
    vsc_config cfg;
    config(&cfg, ne);
    double f0 = 0.0;
    CHECK(vsc_circ_natural_frequency(&cfg, 0.0, &f0, NULL) == VSC_OK);
    const double err = fabs(f0 - exact) / exact;
    printf("V = 0, %3d elements: f1 %.9f Hz, closed form %.9f Hz, rel %.3e, ratio %.3f\n", ne, f0, exact, err,
           prev_err / err);
    if (ne > 16) {
      CHECK(prev_err / err > 3.5 && prev_err / err < 4.5); /* second order */
    }
    if (ne == 256) {
      CHECK(err < 3e-5);
    }
    prev_err = err;
  }
  /* the response reports it too: at the offset, not at 0 V */
  vsc_config cfg;
  config(&cfg, 0);
  cfg.voltage.offset_V = 0.0;
  double f0 = 0.0;
  CHECK(vsc_response_natural_frequency(&cfg, &f0, NULL) == VSC_OK);
  CHECK_CLOSE(f0, exact, 2e-3, 0.0);
}

/* The lowest eigenvalue of K phi = w^2 M phi with the consistent mass of
 * the linear elements (rho_e 2 pi H0 integral of R N_a N_b dR), K the
 * library's Hessian at the equilibrium at V. */
static double consistent_frequency(int ne, double v) {
  vsc_config cfg;
  config(&cfg, ne);
  vsc_circ *m = NULL;
  if (vsc_circ_alloc(&cfg, &m, NULL) != VSC_OK) {
    return NAN;
  }
  const int nx = vsc_circ_n_state(m);
  const int ni = m->ne - 1;
  double *xi = malloc((size_t)nx * sizeof *xi);
  double *r = malloc((size_t)(m->ne + 1) * sizeof *r);
  for (int i = 0; i < nx; i++) {
    xi[i] = m->lp;
  }
  vsc_circ_uniform(m, r);
  vsc_circ_eq eq;
  double margin = 0.0;
  double w = NAN;
  if (vsc_circ_equilibrium(m, xi, v, r, &eq) == 0 && vsc_circ_tangent(m, xi, v, r, &margin, NULL) == 0) {
    gsl_matrix *k = gsl_matrix_calloc((size_t)ni, (size_t)ni);
    gsl_matrix *mm = gsl_matrix_calloc((size_t)ni, (size_t)ni);
    for (int j = 0; j < ni; j++) {
      gsl_matrix_set(k, (size_t)j, (size_t)j, m->kd[j]);
      if (j + 1 < ni) {
        gsl_matrix_set(k, (size_t)j, (size_t)j + 1, m->ko[j]);
        gsl_matrix_set(k, (size_t)j + 1, (size_t)j, m->ko[j]);
      }
    }
    for (int e = 0; e < m->ne; e++) {
      const double ra = m->rn[e];
      const double rb = m->rn[e + 1];
      const double h = m->h[e];
      const double re = RHO;
      /* integral of R N_a N_b over the element, N linear */
      const double maa = re * h * (3.0 * ra + rb) / 12.0;
      const double mab = re * h * (ra + rb) / 12.0;
      const double mbb = re * h * (ra + 3.0 * rb) / 12.0;
      const int a = e - 1;
      const int b = e;
      if (a >= 0) {
        *gsl_matrix_ptr(mm, (size_t)a, (size_t)a) += maa;
      }
      if (b < ni) {
        *gsl_matrix_ptr(mm, (size_t)b, (size_t)b) += mbb;
      }
      if (a >= 0 && b < ni) {
        *gsl_matrix_ptr(mm, (size_t)a, (size_t)b) += mab;
        *gsl_matrix_ptr(mm, (size_t)b, (size_t)a) += mab;
      }
    }
    gsl_vector *ev = gsl_vector_alloc((size_t)ni);
    gsl_eigen_gensymm_workspace *ws = gsl_eigen_gensymm_alloc((size_t)ni);
    if (gsl_eigen_gensymm(k, mm, ev, ws) == 0) {
      w = gsl_vector_min(ev);
    }
    gsl_eigen_gensymm_free(ws);
    gsl_vector_free(ev);
    gsl_matrix_free(k);
    gsl_matrix_free(mm);
  }
  free(xi);
  free(r);
  vsc_circ_free(m);
  return w > 0.0 ? sqrt(w) / (2.0 * PI) : NAN;
}

static void test_eigenproblem(void) {
  const double v = 2000.0;
  double prev_gap = NAN;
  double f_lumped = NAN;
  double f_cons = NAN;
  for (int ne = 32; ne <= 256; ne *= 2) {
    vsc_config cfg;
    config(&cfg, ne);
    CHECK(vsc_circ_natural_frequency(&cfg, v, &f_lumped, NULL) == VSC_OK);
    f_cons = consistent_frequency(ne, v);
    const double gap = fabs(f_lumped - f_cons) / f_cons;
    printf("V = %g V, %3d elements: lumped %.9f Hz, consistent (gensymm) %.9f Hz, gap %.3e, ratio %.3f\n", v, ne,
           f_lumped, f_cons, gap, prev_gap / gap);
    if (ne > 32) {
      CHECK(prev_gap / gap > 3.5 && prev_gap / gap < 4.5);
    }
    prev_gap = gap;
  }
  /* the lumped mass lowers the frequency, the consistent one raises it */
  CHECK(f_lumped < f_cons);
  CHECK(prev_gap < 1e-4);
}

/* The response with inertia at every frequency (qs_ratio huge) against
 * the quasi-static model's: the gap falls as (f/f0)^2. */
static void test_low_frequency_limit(void) {
  vsc_config cfg;
  config(&cfg, 16);
  double f0 = 0.0;
  CHECK(vsc_response_natural_frequency(&cfg, &f0, NULL) == VSC_OK);
  const double f[2] = {f0 / 40.0, f0 / 20.0};
  vsc_response_point pi[2];
  vsc_response_point pq[2];
  vsc_response_options o;
  vsc_response_options_default(&o);
  o.qs_ratio = 1e9;
  vsc_error err;
  CHECK(vsc_response_run(&cfg, f, 2, &o, pi, &err) == VSC_OK);
  cfg.inertia.density_kg_per_m3 = NAN;
  CHECK(vsc_response_run(&cfg, f, 2, NULL, pq, &err) == VSC_OK);
  double gap[2];
  for (int i = 0; i < 2; i++) {
    CHECK(pi[i].status == VSC_RESPONSE_OK && pq[i].status == VSC_RESPONSE_OK);
    CHECK(pi[i].inertial == 1 && pq[i].inertial == 0);
    gap[i] = fabs(pi[i].h1_amplitude - pq[i].h1_amplitude) / pq[i].h1_amplitude;
    printf("f = %.4g Hz (f0/%g): inertial h1 %.10e, quasi-static %.10e, gap %.3e, (f/f0)^2 %.3e; floquet %.8f\n", f[i],
           f0 / f[i], pi[i].h1_amplitude, pq[i].h1_amplitude, gap[i], (f[i] / f0) * (f[i] / f0), pi[i].floquet_max);
    CHECK(pi[i].floquet_max < 1.0);
  }
  CHECK(gap[1] / gap[0] > 3.5 && gap[1] / gap[0] < 4.5);
  CHECK(gap[0] < 2.0 * (f[0] / f0) * (f[0] / f0));
}

static void test_energy(void) {
  vsc_config cfg;
  config(&cfg, 16);
  cfg.branch[0].tau_s = 0.01;
  cfg.voltage.frequency_Hz = 100.0;
  cfg.voltage.cycles = 5;
  cfg.solver.rtol = 1e-12;
  cfg.solver.atol = 1e-14;
  vsc_run_options o;
  vsc_run_options_default(&o);
  o.compute_energy = 1;
  o.compute_steady = 0;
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
    const double bal = c->electrical_work_J_per_m3 - c->stored_energy_change_J_per_m3 - c->dissipation_J_per_m3;
    worst = fmax(worst, fabs(bal) / big);
    CHECK(c->dissipation_J_per_m3 > 0.0);
  }
  printf("circular with inertia, 5 cycles at 100 Hz: worst imbalance %.3e of the largest term\n", worst);
  CHECK(worst < 1e-8);
  vsc_result_free(r);
}

static vsc_result *run_steady(const vsc_config *cfg, int steady) {
  vsc_run_options o;
  vsc_run_options_default(&o);
  o.record_history = 0;
  o.compute_steady = steady;
  o.compute_energy = 1;
  vsc_result *r = NULL;
  vsc_error err;
  if (vsc_run(cfg, &o, &r, &err) != VSC_OK) {
    fprintf(stderr, "run: %s\n", err.message);
    CHECK(0);
  }
  return r;
}

static void test_steady(void) {
  /* the seed's slow branch: the limit cycle against the response's orbit */
  vsc_config cfg;
  config(&cfg, 16);
  cfg.voltage.frequency_Hz = 100.0;
  cfg.voltage.cycles = 2;
  vsc_result *r = run_steady(&cfg, 1);
  vsc_response_point pt;
  vsc_error err;
  const double f = cfg.voltage.frequency_Hz;
  CHECK(vsc_response_run(&cfg, &f, 1, NULL, &pt, &err) == VSC_OK);
  CHECK(pt.status == VSC_RESPONSE_OK && pt.inertial == 1);
  if (r != NULL) {
    const vsc_steady *s = vsc_result_steady(r);
    printf("limit cycle at 100 Hz, tau 400 s: found %d (%d iterations, %s), max strain %.12f; response %.12f, "
           "min %.12f; dissipation %.10e, electrical work %.10e J/m^3\n",
           s->found, s->iterations, s->note, s->max_strain, pt.strain_max, pt.strain_min, s->dissipation_J_per_m3,
           s->electrical_work_J_per_m3);
    CHECK(s->found);
    CHECK_CLOSE(s->max_strain, pt.strain_max, 1e-8, 0.0);
    /* (the electrical work, a small difference of the charging and
     * discharging works, is not compared at the default tolerance) */
    CHECK_CLOSE(s->dissipation_J_per_m3, pt.heat_per_cycle_J_per_m3, 1e-5, 0.0);
  }
  vsc_result_free(r);
  /* a 10 ms branch: 150 cycles of 10 ms relax it (and the radial modes it
   * damps) to rounding; the limit cycle is the last cycle's */
  cfg.branch[0].tau_s = 0.01;
  r = run_steady(&cfg, 1);
  cfg.voltage.cycles = 150;
  vsc_result *brute = run_steady(&cfg, 0);
  if (r != NULL && brute != NULL) {
    const vsc_steady *s = vsc_result_steady(r);
    const vsc_cycle *last = vsc_result_cycle(brute, vsc_result_n_cycles(brute) - 1);
    const vsc_cycle *before = vsc_result_cycle(brute, vsc_result_n_cycles(brute) - 2);
    printf("limit cycle at 100 Hz, tau 10 ms: found %d (%d iterations), max %.12f residual %.12f; "
           "cycle 150: %.12f %.12f (cycle 149: %.12f)\n",
           s->found, s->iterations, s->max_strain, s->residual_strain, last->max_strain, last->residual_strain,
           before->max_strain);
    CHECK(s->found);
    CHECK(fabs(last->max_strain - before->max_strain) < 1e-10); /* cycling has settled */
    CHECK_CLOSE(s->max_strain, last->max_strain, 0.0, 1e-8);
    CHECK_CLOSE(s->residual_strain, last->residual_strain, 0.0, 1e-8);
  }
  vsc_result_free(r);
  vsc_result_free(brute);
}

int main(void) {
  test_bessel();
  test_eigenproblem();
  test_low_frequency_limit();
  test_energy();
  test_steady();
  VTEST_DONE();
}
