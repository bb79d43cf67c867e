/* Numerical robustness at the edges of the parameter space (issue #6,
 * docs/robustness.md). Each case either gives a result that agrees with an
 * independent closed form or limit computed here, or a clear error status;
 * never a NaN reported as a result. The closed forms are written again
 * here from docs/model.md, independently of src/.
 *
 *   tau = 1e-3 s (stiff)    the fully relaxed closed form, to O(tau)
 *   tau = 1e9 s             the instantaneous (frozen dashpot) closed form;
 *                           limit cycle = the tau -> infinity averaged limit
 *   jlim just above I1 - 3 at the prestretch: linearised closed form
 *   peak = 0 V              exactly zero strain
 *   1e4 cycles              the linear viscoelastic (averaged) closed form
 *   ramp 1e-2 V/s           relaxed, error O(tau * rate)
 *   ramp 1e6 V/s            instantaneous, error O(period / tau)
 *   10 branches             10 identical branches of mu/10 = one branch
 *   step limit              solver.max_steps exceeded: VSC_ESOLVER, no result
 *   stiffening limit        a state with less than 1e-3 of a spring's
 *                           extensibility left: VSC_ELIMIT, no result; just
 *                           above it, the elastic closed form
 */
#define _XOPEN_SOURCE 700 /* mkstemp, fdopen, unlink */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "viscodea/viscodea.h"
#include "vtest.h"

/* ---- independent closed forms (docs/model.md) --------------------------------- */

/* Gent equibiaxial Cauchy stress, Pa, at stretch a; NaN outside the Gent
 * limit (in tension or in compression). */
static double gent(double mu, double jlim, double a) {
  const double i1m3 = 2.0 * a * a + pow(a, -4.0) - 3.0;
  const double d = isinf(jlim) ? 1.0 : 1.0 - i1m3 / jlim;
  return d > 0.0 ? mu * (a * a - pow(a, -4.0)) / d : NAN;
}

static double spring(const vsc_spring *s, double a) {
  return gent(s->mu_Pa, s->model == VSC_SPRING_NEO_HOOKEAN ? INFINITY : s->jlim, a);
}

/* Left side minus the load of (1') divided by phi1, without the Maxwell
 * stress, Pa: A(lambda, xi) with every branch at xi (xi <= 0: relaxed
 * branches, which carry no stress). Equilibrium: A = eps V^2 lambda^4 / H0^2. */
static double net_stress(const vsc_config *c, double lam, double xi) {
  const double lp = c->prestretch;
  double a = spring(&c->equilibrium, lam) - spring(&c->equilibrium, lp) * lam / lp;
  for (int b = 0; b < c->n_branches && xi > 0.0; b++) {
    a += spring(&c->branch[b].spring, lam / xi);
  }
  if (c->electrode_thickness_m > 0.0) {
    a += c->electrode_thickness_m * lp * lp / c->thickness_m * spring(&c->electrode, lam / lp);
  }
  return a;
}

/* The voltage (V) that holds stretch lam with the branches at xi. */
static double volts(const vsc_config *c, double lam, double xi) {
  const double h0 = c->thickness_m;
  return sqrt(net_stress(c, lam, xi) * h0 * h0 / (c->permittivity_F_per_m * pow(lam, 4.0)));
}

/* The stretch on the branch continuous with the rest state that voltage V
 * holds with the branches at xi: a scan for the first sign change of
 * volts - V above lam_lo (skipping stretches where a spring is beyond its
 * Gent limit in compression), then bisection. NaN past the fold. */
static double stretch_at(const vsc_config *c, double v, double xi, double lam_lo) {
  double lo = lam_lo;
  double prev = -INFINITY;
  int seen = 0;
  for (double lam = lam_lo; lam < 10.0 * c->prestretch; lam += 1e-3) {
    const double g = net_stress(c, lam, xi) * c->thickness_m * c->thickness_m /
                         (c->permittivity_F_per_m * pow(lam, 4.0)) -
                     v * v;
    if (!isfinite(g)) {
      if (seen) {
        return NAN; /* past the Gent limit in tension */
      }
      lo = lam;
      continue;
    }
    seen = 1;
    if (g >= 0.0) {
      double hi = lam;
      for (int i = 0; i < 200 && hi - lo > 1e-15 * hi; i++) {
        const double mid = 0.5 * (lo + hi);
        const double gm = net_stress(c, mid, xi) * c->thickness_m * c->thickness_m /
                              (c->permittivity_F_per_m * pow(mid, 4.0)) -
                          v * v;
        if (gm >= 0.0) {
          hi = mid;
        } else {
          lo = mid;
        }
      }
      return 0.5 * (lo + hi);
    }
    if (g < prev && prev > -INFINITY) {
      return NAN; /* V(lambda) turned down before reaching v: the fold */
    }
    prev = g;
    lo = lam;
  }
  return NAN;
}

static double areal(const vsc_config *c, double lam) {
  const double r = lam / c->prestretch;
  return r * r - 1.0;
}

/* ---- helpers ----------------------------------------------------------- */

static vsc_result *run(const vsc_config *c, int *rc, vsc_error *err) {
  vsc_run_options o;
  vsc_run_options_default(&o);
  o.record_history = 0;
  vsc_result *r = NULL;
  memset(err, 0, sizeof *err);
  *rc = vsc_run(c, &o, &r, err);
  if (*rc < 0) {
    fprintf(stderr, "vsc_run: %s\n", err->message);
  }
  return r;
}

/* Every number the result reports is finite: the property behind "never
 * print NaN as a result". */
static int all_finite(const vsc_result *r) {
  int ok = 1;
  for (int k = 0; k < vsc_result_n_cycles(r); k++) {
    const vsc_cycle *c = vsc_result_cycle(r, k);
    ok = ok && isfinite(c->max_strain) && isfinite(c->residual_strain) && isfinite(c->max_stretch) &&
         isfinite(c->residual_stretch) && isfinite(c->time_of_max_s) && isfinite(c->end_time_s);
  }
  const vsc_steady *s = vsc_result_steady(r);
  if (s->found) {
    ok = ok && isfinite(s->max_strain) && isfinite(s->residual_strain) && isfinite(s->time_of_max_s);
  }
  return ok;
}

static void report(const char *label, const vsc_result *r) {
  const vsc_steady *s = vsc_result_steady(r);
  printf("%-34s cycles %5d  first max %.10f  last max %.10f  steady %s %.10f  steps %ld\n", label,
         vsc_result_n_cycles(r), vsc_result_first_max_strain(r), vsc_result_last_max_strain(r),
         s->found ? "found" : "not found", s->max_strain, vsc_result_stats(r)->steps);
}

/* Relative deviation of the first cycle's maximum from the relaxed closed
 * form: volts(lambda_max, relaxed) / peak - 1. */
static double relaxed_deviation(const vsc_config *c, const vsc_result *r) {
  return volts(c, vsc_result_cycle(r, 0)->max_stretch, 0.0) / c->voltage.peak_V - 1.0;
}

/* ---- the cases ----------------------------------------------------------- */

static void test_tau_tiny_stiff(void) {
  /* tau = 1e-3 s against a 32 s period: the branch relaxes at once. The
   * auto method must pick BDF (Adams would need ~1e5 steps, see below). The
   * deviation from the relaxed closed form is the relaxation lag, first
   * order in tau: tau 1e-3 and 1e-2 must differ by a factor of 10. */
  double dev[2] = {NAN, NAN};
  const double taus[2] = {1e-3, 1e-2};
  for (int i = 0; i < 2; i++) {
    vsc_config c;
    vsc_config_init_seed(&c, VSC_SEED_HYDROGEL);
    c.branch[0].tau_s = taus[i];
    int rc = 0;
    vsc_error err;
    vsc_result *r = run(&c, &rc, &err);
    CHECK(rc == VSC_OK);
    if (r == NULL) {
      continue;
    }
    report(i == 0 ? "tau 1e-3 s (stiff, auto -> BDF)" : "tau 1e-2 s", r);
    CHECK(all_finite(r));
    CHECK(vsc_result_n_cycles(r) == 30);
    dev[i] = relaxed_deviation(&c, r);
    /* lag ~ tau dlambda/dt / lambda ~ 1e-3 s * 0.03 /s: well under 1e-3 */
    CHECK(fabs(dev[i]) < 1e-3 * taus[i] / 1e-3);
    /* every cycle is the same, and the residual strain is the lag only */
    for (int k = 0; k < 30; k++) {
      CHECK_CLOSE(vsc_result_cycle(r, k)->max_strain, vsc_result_cycle(r, 0)->max_strain, 0.0, 1e-8);
      CHECK(fabs(vsc_result_cycle(r, k)->residual_strain) < 1e-6 * taus[i] / 1e-3);
    }
    const vsc_steady *s = vsc_result_steady(r);
    CHECK(s->found);
    CHECK_CLOSE(s->max_strain, vsc_result_cycle(r, 0)->max_strain, 0.0, 1e-8);
    vsc_result_free(r);
  }
  printf("  relaxed-form deviation: tau 1e-3: %.3g, tau 1e-2: %.3g (ratio %.3f, first order: 10)\n", dev[0], dev[1],
         dev[1] / dev[0]);
  /* the branch still carries a little tension at the maximum, so the
   * stretch stays below the relaxed one at the peak voltage */
  CHECK(dev[0] < 0.0 && dev[1] < 0.0);
  CHECK_CLOSE(dev[1] / dev[0], 10.0, 0.1, 0.0);
}

static void test_stiff_adams_hits_step_limit(void) {
  /* Adams forced on the stiff problem: its stability region forces ~5000
   * steps per cycle; with solver.max_steps = 2000 the run must stop with
   * VSC_ESOLVER naming the limit, and return no result. */
  vsc_config c;
  vsc_config_init_seed(&c, VSC_SEED_HYDROGEL);
  c.branch[0].tau_s = 1e-3;
  c.solver.method = VSC_METHOD_ADAMS;
  c.solver.max_steps = 2000;
  int rc = 0;
  vsc_error err;
  vsc_result *r = run(&c, &rc, &err);
  CHECK(rc == VSC_ESOLVER);
  CHECK(r == NULL);
  CHECK(strstr(err.message, "solver.max_steps") != NULL);
  vsc_result_free(r);
}

static void test_step_limit_whole_run(void) {
  /* The limit is on the whole run, not one piece: 1e4 short cycles take
   * one step per piece (two per cycle, far under the limit per piece) but
   * 2e4 in all. */
  vsc_config c;
  vsc_config_init_seed(&c, VSC_SEED_HYDROGEL);
  c.voltage.peak_V = 100.0;
  c.voltage.ramp_V_per_s = 1e4;
  c.voltage.cycles = 10000;
  c.solver.max_steps = 15000;
  int rc = 0;
  vsc_error err;
  vsc_result *r = run(&c, &rc, &err);
  CHECK(rc == VSC_ESOLVER);
  CHECK(r == NULL);
  CHECK(strstr(err.message, "step limit") != NULL);
  vsc_result_free(r);
  /* and the documented default */
  vsc_config d;
  vsc_config_init(&d);
  CHECK(d.solver.max_steps == 5000000L);
}

static void test_step_limit_with_many_events(void) {
  /* Found by fuzz_run (tests/fuzz/regressions/run/timeout-step-limit-
   * between-events.ini): tau = 3e-31 s makes the strain-maximum event fire
   * again and again within a piece, and each event restarted CVODE's own
   * per-call step limit, while the run's total was checked only between
   * pieces: 1.3e6 steps (5 s) with max_steps = 20000. Now the total is
   * checked after every CVODE return: it may exceed the limit by at most
   * one CVODE call's worth. */
  vsc_config c;
  vsc_config_init_seed(&c, VSC_SEED_CARBON_GREASE);
  c.prestretch = 5.0;
  c.permittivity_F_per_m = 6.11e-11;
  c.equilibrium.mu_Pa = 23.5e3;
  c.branch[0].spring.mu_Pa = 6e3;
  c.branch[0].spring.jlim = 54.0;
  c.branch[0].tau_s = 3e-31;
  c.voltage.peak_V = 1.0;
  c.voltage.cycles = 1;
  c.solver.max_steps = 20000;
  c.solver.samples_per_segment = 16;
  vsc_error err;
  vsc_result *r = NULL;
  const int rc = vsc_run(&c, NULL, &r, &err); /* with the history, as the harness ran it */
  if (rc < 0) {
    CHECK(err.message[0] != '\0');
  } else if (r) {
    CHECK(all_finite(r));
    printf("  tau 3e-31 s, max_steps 20000: %ld steps; steady state: %s\n", vsc_result_stats(r)->steps,
           vsc_result_steady(r)->found ? "found" : vsc_result_steady(r)->note);
    CHECK(vsc_result_stats(r)->steps <= 2 * c.solver.max_steps);
  }
  vsc_result_free(r);
}

static void test_trace_cut_into_too_many_cycles(void) {
  /* Found by fuzz_trace (tests/fuzz/regressions/trace/): a two-row trace
   * cut by voltage.period into millions of cycles stored a piece per cycle
   * before the first step (a 44-byte file took 2 GB; up to 1e8 cycles, 5 GB,
   * were accepted). Now more than 1e6 cycles is refused, naming the key. */
  char path[] = "/tmp/viscodea-robustness-XXXXXX";
  const int fd = mkstemp(path);
  CHECK(fd >= 0);
  if (fd < 0) {
    return;
  }
  FILE *fp = fdopen(fd, "w");
  fputs("time,voltage\n0,0\n2e6,100\n", fp);
  fclose(fp);
  vsc_config c;
  vsc_config_init_seed(&c, VSC_SEED_HYDROGEL);
  c.voltage.waveform = VSC_WAVE_CSV;
  snprintf(c.voltage.file, sizeof c.voltage.file, "%s", path);
  c.voltage.period_s = 1.0; /* 2e6 cycles */
  c.solver.max_steps = 1000;
  int rc = 0;
  vsc_error err;
  vsc_result *r = run(&c, &rc, &err);
  CHECK(rc == VSC_EINVAL);
  CHECK(strcmp(err.key, "voltage.period") == 0);
  vsc_result_free(r);
  c.voltage.period_s = 4.0; /* 5e5 cycles: accepted, and the step limit ends the run */
  r = run(&c, &rc, &err);
  CHECK(rc == VSC_ESOLVER);
  vsc_result_free(r);
  unlink(path);
}

/* The tau -> infinity limit cycle, computed here: with the dashpot frozen
 * over a cycle, the periodic state is the xi at which the branch stress
 * averages to zero over the cycle (d xi/dt = xi sigma_beta / eta). By the
 * triangle's symmetry the time average is the average over V in [0, peak]:
 * Simpson on 200 intervals, bisection on xi. Returns the steady maximum
 * strain (at the peak) and residual strain (at V = 0). */
/* Time average over a cycle of sigma_beta with the dashpot frozen at xi,
 * Pa (by symmetry, the average over V in [0, peak]; Simpson, 200 intervals). */
static double mean_branch_stress(const vsc_config *c, double xi) {
  const int n = 200;
  double sum = 0.0;
  double lam = 1.0 + 1e-6;
  for (int i = 0; i <= n; i++) {
    lam = stretch_at(c, c->voltage.peak_V * i / n, xi, i == 0 ? 1.0 + 1e-6 : lam - 2e-3);
    const double w = (i == 0 || i == n) ? 1.0 : (i % 2 ? 4.0 : 2.0);
    sum += w * spring(&c->branch[0].spring, lam / xi);
  }
  return sum / (3.0 * n);
}

static int frozen_limit_cycle(const vsc_config *c, double *max_strain, double *residual_strain) {
  double lo = c->prestretch;
  double hi = 1.5 * stretch_at(c, c->voltage.peak_V, c->prestretch, c->prestretch);
  if (!(mean_branch_stress(c, lo) > 0.0 && mean_branch_stress(c, hi) < 0.0)) {
    return -1; /* no bracket: the check below then fails */
  }
  for (int it = 0; it < 55; it++) {
    const double xi = 0.5 * (lo + hi);
    if (mean_branch_stress(c, xi) > 0.0) {
      lo = xi; /* the branch is still stretched on average: xi creeps up */
    } else {
      hi = xi;
    }
  }
  const double xi = 0.5 * (lo + hi);
  const double lam0 = stretch_at(c, 0.0, xi, 1.0 + 1e-6);
  *residual_strain = areal(c, lam0);
  *max_strain = areal(c, stretch_at(c, c->voltage.peak_V, xi, lam0 - 1e-3));
  return 0;
}

static void test_tau_huge(void) {
  /* tau = 1e9 s against a 32 s period: the dashpot is frozen over the 30
   * cycles (creep 30 T / tau ~ 1e-6), so every cycle is the instantaneous
   * elastic response with xi = lambda_p. */
  vsc_config c;
  vsc_config_init_seed(&c, VSC_SEED_HYDROGEL);
  c.branch[0].tau_s = 1e9;
  int rc = 0;
  vsc_error err;
  vsc_result *r = run(&c, &rc, &err);
  CHECK(rc == VSC_OK);
  if (r == NULL) {
    return;
  }
  report("tau 1e9 s", r);
  CHECK(all_finite(r));
  for (int k = 0; k < vsc_result_n_cycles(r); k++) {
    const vsc_cycle *cy = vsc_result_cycle(r, k);
    /* xi moves by ~ (k+1) T / tau * 6 (lambda - xi) / lambda ~ 1e-7 per cycle */
    CHECK_CLOSE(volts(&c, cy->max_stretch, c.prestretch), 4000.0, 1e-6, 0.0);
    CHECK(fabs(cy->residual_strain) < 1e-5);
  }
  /* The limit cycle: the map is the identity to 3e-8 and the integration
   * error of one cycle, amplified by tau / T, would swamp the fixed point.
   * Either it matches the averaged tau -> infinity limit or it is refused
   * with the reason; before the accuracy check in src/steady.c it was
   * reported found, 1.9e-4 off. */
  double smax = NAN;
  double sres = NAN;
  CHECK(frozen_limit_cycle(&c, &smax, &sres) == 0);
  const vsc_steady *s = vsc_result_steady(r);
  printf("  limit cycle: %s %.9f; averaged tau -> infinity closed form %.9f (%s)\n", s->found ? "library" : "not found",
         s->max_strain, smax, s->found ? "" : s->note);
  CHECK(s->found ? fabs(s->max_strain - smax) < 2e-6 : strstr(s->note, "accuracy") != NULL);
  vsc_result_free(r);

  /* tau = 1e6 s (T / tau = 3e-5): within reach of the refined map, the
   * limit cycle is found and is the averaged limit, up to the ripple of xi
   * over a cycle, O(T / tau) of the branch strain (~0.1): ~3e-6. */
  c.branch[0].tau_s = 1e6;
  r = run(&c, &rc, &err);
  CHECK(rc == VSC_OK);
  if (r == NULL) {
    return;
  }
  s = vsc_result_steady(r);
  printf("  tau 1e6 s: limit cycle %s max %.9f residual %.9f; closed form %.9f %.9f\n",
         s->found ? "found" : "not found", s->max_strain, s->residual_strain, smax, sres);
  CHECK(s->found);
  CHECK_CLOSE(s->max_strain, smax, 0.0, 3e-6);
  CHECK_CLOSE(s->residual_strain, sres, 0.0, 3e-6);
  vsc_result_free(r);
}

static void test_jlim_near_prestretch_invariant(void) {
  /* jlim of spring alpha just above I1 - 3 = 2 lp^2 + lp^-4 - 3, the
   * invariant it has at rest: the spring is near its extension limit and
   * almost rigid. Below, the maximum strain against the linearised closed
   * form 2 dlambda / lp, dlambda = eps V^2 lp^4 / (H0^2 dA/dlambda) with
   * dA/dlambda by a central difference of the closed form. */
  const double lp = 3.0;
  const double inv = 2.0 * lp * lp + pow(lp, -4.0) - 3.0;
  const double margins[] = {1e-3, 1e-6};
  for (int i = 0; i < 2; i++) {
    vsc_config c;
    vsc_config_init_seed(&c, VSC_SEED_HYDROGEL);
    c.equilibrium.jlim = inv * (1.0 + margins[i]);
    c.voltage.cycles = 3;
    int rc = 0;
    vsc_error err;
    vsc_result *r = run(&c, &rc, &err);
    CHECK(rc == VSC_OK);
    if (r == NULL) {
      continue;
    }
    report(i == 0 ? "jlim = (I1-3)(1 + 1e-3)" : "jlim = (I1-3)(1 + 1e-6)", r);
    CHECK(all_finite(r));
    /* the distance to the Gent limit in lambda is ~ margin * inv / (4 lp);
     * the step stays well inside it */
    const double h = 1e-3 * margins[i] * inv / (4.0 * lp);
    const double k = (net_stress(&c, lp + h, lp) - net_stress(&c, lp - h, lp)) / (2.0 * h);
    const double v = c.voltage.peak_V;
    const double dlam = c.permittivity_F_per_m * v * v * pow(lp, 4.0) / (c.thickness_m * c.thickness_m * k);
    const double lin = 2.0 * dlam / lp;
    printf("  linearised closed form %.6g, library %.6g\n", lin, vsc_result_first_max_strain(r));
    /* linearisation error ~ dlambda / h_limit; for the tiny margin the
     * strain (2e-13) is resolved only to a few ulps of lambda (4e-16) */
    CHECK_CLOSE(vsc_result_first_max_strain(r), lin, 1e-2, 0.0);
    vsc_result_free(r);
  }
  /* At the invariant itself, the validator refuses, naming the key. */
  vsc_config c;
  vsc_config_init_seed(&c, VSC_SEED_HYDROGEL);
  c.equilibrium.jlim = inv;
  vsc_error err;
  CHECK(vsc_config_validate(&c, &err) == VSC_EINVAL);
  CHECK(strcmp(err.key, "equilibrium.jlim") == 0);
  /* One ulp above it, the spring is rigid to rounding: the response is
   * zero to the strain's absolute floor (docs/robustness.md), finite,
   * never NaN. */
  c.equilibrium.jlim = nextafter(inv, INFINITY);
  int rc = 0;
  vsc_result *r = run(&c, &rc, &err);
  CHECK(rc == VSC_OK);
  if (r) {
    CHECK(all_finite(r));
    for (int k = 0; k < vsc_result_n_cycles(r); k++) {
      CHECK(fabs(vsc_result_cycle(r, k)->max_strain) < 1e-12);
      CHECK(fabs(vsc_result_cycle(r, k)->residual_strain) < 1e-12);
    }
    vsc_result_free(r);
  }
}

static void test_peak_zero(void) {
  /* No voltage: the rest state, exactly, for both presets and a stiff
   * branch. */
  for (int w = 0; w < 3; w++) {
    vsc_config c;
    vsc_config_init_seed(&c, w == 1 ? VSC_SEED_CARBON_GREASE : VSC_SEED_HYDROGEL);
    c.voltage.peak_V = 0.0;
    c.voltage.cycles = 5;
    if (w == 2) {
      c.branch[0].tau_s = 1e-3;
    }
    int rc = 0;
    vsc_error err;
    vsc_result *r = run(&c, &rc, &err);
    CHECK(rc == VSC_OK);
    if (r == NULL) {
      continue;
    }
    CHECK(vsc_result_n_cycles(r) == 5);
    for (int k = 0; k < vsc_result_n_cycles(r); k++) {
      CHECK(vsc_result_cycle(r, k)->max_strain == 0.0);
      CHECK(vsc_result_cycle(r, k)->residual_strain == 0.0);
      CHECK(vsc_result_cycle(r, k)->max_stretch == 3.0);
    }
    /* The limit cycle is the rest state too (found without iterating), but
     * its last cycle's Newton solves start from the stretch the finite-
     * difference Jacobian left behind, so there lambda = lp to rounding. */
    CHECK(vsc_result_steady(r)->found);
    CHECK(vsc_result_steady(r)->iterations == 0);
    CHECK(fabs(vsc_result_steady(r)->max_strain) <= 4.0 * 2.2e-16);
    CHECK(fabs(vsc_result_shift(r)) <= 4.0 * 2.2e-16);
    vsc_result_free(r);
  }
}

static void test_ten_thousand_cycles(void) {
  /* 1e4 short, small cycles (100 V, 0.02 s) against tau = 400 s: strains
   * ~1e-4, the linear viscoelastic regime, and tau >> T, so xi follows the
   * cycle-averaged load. Linearised about (lp, lp): K = dA/dlambda,
   * Kb = -dA/dxi, F(t) = eps V^2 lp^4 / H0^2, d xi/dt = (6 / tau)(lambda - xi)
   * (sigma_beta'(1) = 6 mu). Then
   *   dxi(t) = (Fbar / (K - Kb)) (1 - exp(-t / te)), te = tau K / (6 (K - Kb)),
   *   dlambda = (F + Kb dxi) / K,  Fbar = F(peak) / 3 (mean of V^2).
   * The creep per cycle is ~5e-9 of xi ~ 3, which the default relative
   * tolerance (1e-9 of xi) resolves only roughly: the comparison runs at
   * rtol = 1e-12, and the default run is checked for finiteness and creep
   * (docs/robustness.md gives its measured error). */
  for (int tight = 0; tight < 2; tight++) {
    vsc_config c;
    vsc_config_init_seed(&c, VSC_SEED_HYDROGEL);
    c.voltage.peak_V = 100.0;
    c.voltage.ramp_V_per_s = 1e4;
    c.voltage.cycles = 10000;
    if (tight) {
      c.solver.rtol = 1e-12;
      c.solver.atol = 1e-14;
    }
    int rc = 0;
    vsc_error err;
    vsc_result *r = run(&c, &rc, &err);
    CHECK(rc == VSC_OK);
    if (r == NULL) {
      continue;
    }
    report(tight ? "1e4 cycles, 100 V, rtol 1e-12" : "1e4 cycles, 100 V, 0.02 s (default)", r);
    CHECK(all_finite(r));
    CHECK(vsc_result_n_cycles(r) == 10000);
    /* creep: the maximum grows cycle after cycle */
    CHECK(vsc_result_cycle(r, 9999)->max_strain > 1.1 * vsc_result_cycle(r, 0)->max_strain);
    const double lp = c.prestretch;
    const double h = 1e-6;
    const double k = (net_stress(&c, lp + h, lp) - net_stress(&c, lp - h, lp)) / (2.0 * h);
    const double kb = -(net_stress(&c, lp, lp + h) - net_stress(&c, lp, lp - h)) / (2.0 * h);
    const double fpk = c.permittivity_F_per_m * 1e4 * pow(lp, 4.0) / (c.thickness_m * c.thickness_m);
    const double te = c.branch[0].tau_s * k / (6.0 * (k - kb));
    const double period = 0.02;
    for (int n = 1; n <= 10000; n *= 10) {
      const double t = (n - 0.5) * period; /* the peak of cycle n */
      const double dxi = fpk / 3.0 / (k - kb) * (1.0 - exp(-t / te));
      const double lin = 2.0 * (fpk + kb * dxi) / k / lp;
      const double got = vsc_result_cycle(r, n - 1)->max_strain;
      printf("  cycle %5d: max strain %.6e, linear closed form %.6e (%+.2e)\n", n, got, lin, got / lin - 1.0);
      if (tight) {
        /* nonlinearity ~ strain (1e-4), ripple of xi ~ T / te (2e-4) */
        CHECK_CLOSE(got, lin, 2e-3, 0.0);
      }
    }
    vsc_result_free(r);
  }
}

static void test_ramp_extremes(void) {
  /* ramp 1e-2 V/s: each 4 kV ramp lasts 4e5 s >> tau = 400 s: relaxed, with
   * a lag first order in the rate (ramps 1e-2 and 2e-2 differ by 2). */
  double dev[2] = {NAN, NAN};
  for (int i = 0; i < 2; i++) {
    vsc_config c;
    vsc_config_init_seed(&c, VSC_SEED_HYDROGEL);
    c.voltage.ramp_V_per_s = 1e-2 * (i + 1);
    c.voltage.cycles = 2;
    int rc = 0;
    vsc_error err;
    vsc_result *r = run(&c, &rc, &err);
    CHECK(rc == VSC_OK);
    if (r == NULL) {
      continue;
    }
    report(i == 0 ? "ramp 1e-2 V/s" : "ramp 2e-2 V/s", r);
    CHECK(all_finite(r));
    dev[i] = relaxed_deviation(&c, r);
    /* lag ~ tau / (ramp duration) = 400 / 4e5 = 1e-3 */
    CHECK(fabs(dev[i]) < 1e-2 * (i + 1));
    vsc_result_free(r);
  }
  printf("  relaxed-form deviation: ramp 1e-2: %.3g, 2e-2: %.3g (ratio %.3f, first order: 2)\n", dev[0], dev[1],
         dev[1] / dev[0]);
  CHECK(dev[0] < 0.0 && dev[1] < 0.0);
  CHECK_CLOSE(dev[1] / dev[0], 2.0, 0.05, 0.0);

  /* ramp 1e6 V/s: an 8 ms cycle against tau = 400 s: instantaneous. */
  vsc_config c;
  vsc_config_init_seed(&c, VSC_SEED_HYDROGEL);
  c.voltage.ramp_V_per_s = 1e6;
  int rc = 0;
  vsc_error err;
  vsc_result *r = run(&c, &rc, &err);
  CHECK(rc == VSC_OK);
  if (r == NULL) {
    return;
  }
  report("ramp 1e6 V/s", r);
  CHECK(all_finite(r));
  /* xi creeps by ~ 6 t / tau (lambda - xi) / lambda: 1e-5 in cycle 1 */
  CHECK_CLOSE(volts(&c, vsc_result_cycle(r, 0)->max_stretch, c.prestretch), 4000.0, 5e-5, 0.0);
  CHECK(fabs(vsc_result_cycle(r, 0)->residual_strain) < 1e-4);
  CHECK(vsc_result_steady(r)->found);
  vsc_result_free(r);
}

static void test_ten_branches(void) {
  /* 10 identical branches of mu/10 are one branch of mu (same tau). */
  vsc_config one;
  vsc_config_init_seed(&one, VSC_SEED_HYDROGEL);
  one.voltage.cycles = 5;
  vsc_config ten = one;
  ten.n_branches = 10;
  for (int b = 0; b < 10; b++) {
    ten.branch[b] = one.branch[0];
    ten.branch[b].spring.mu_Pa = one.branch[0].spring.mu_Pa / 10.0;
    snprintf(ten.branch[b].name, sizeof ten.branch[b].name, "b%d", b);
  }
  int rc1 = 0;
  int rc10 = 0;
  vsc_error err;
  vsc_result *r1 = run(&one, &rc1, &err);
  vsc_result *r10 = run(&ten, &rc10, &err);
  CHECK(rc1 == VSC_OK && rc10 == VSC_OK);
  if (r1 && r10) {
    report("10 identical branches", r10);
    CHECK(all_finite(r10));
    for (int k = 0; k < 5; k++) {
      CHECK_CLOSE(vsc_result_cycle(r10, k)->max_strain, vsc_result_cycle(r1, k)->max_strain, 0.0, 1e-9);
      CHECK_CLOSE(vsc_result_cycle(r10, k)->residual_strain, vsc_result_cycle(r1, k)->residual_strain, 0.0, 1e-9);
    }
    CHECK(vsc_result_steady(r10)->found);
    CHECK_CLOSE(vsc_result_steady(r10)->max_strain, vsc_result_steady(r1)->max_strain, 0.0, 1e-9);
  }
  vsc_result_free(r1);
  vsc_result_free(r10);

  /* 10 branches spread over nine decades of tau (1e-3 .. 1e6 s): stiff and
   * near-singular limit-cycle map at once. Finite cycles, and the steady
   * state either found or explained. */
  vsc_config wide = ten;
  for (int b = 0; b < 10; b++) {
    wide.branch[b].tau_s = pow(10.0, b - 3);
  }
  wide.voltage.cycles = 30;
  int rc = 0;
  vsc_result *r = run(&wide, &rc, &err);
  CHECK(rc == VSC_OK);
  if (r) {
    report("10 branches, tau 1e-3 .. 1e6 s", r);
    CHECK(all_finite(r));
    /* Before the refinement in src/steady.c the iteration stalled at the
     * noise floor of the map ("not making progress"). Now found, and
     * converged: the same limit cycle at a 100 times tighter tolerance. */
    const vsc_steady *s = vsc_result_steady(r);
    CHECK(s->found);
    if (!s->found) {
      printf("  steady state: %s\n", s->note);
    }
    vsc_config tight = wide;
    tight.solver.rtol = 1e-11;
    tight.solver.atol = 1e-13;
    vsc_result *rt = run(&tight, &rc, &err);
    CHECK(rc == VSC_OK);
    if (rt) {
      printf("  steady max strain %.9f, at rtol 1e-11: %.9f\n", s->max_strain, vsc_result_steady(rt)->max_strain);
      CHECK(vsc_result_steady(rt)->found);
      CHECK_CLOSE(s->max_strain, vsc_result_steady(rt)->max_strain, 0.0, 1e-6);
      vsc_result_free(rt);
    }
    vsc_result_free(r);
  }

  /* The most branches a configuration holds, and one more is refused. */
  vsc_config full;
  vsc_config_init_seed(&full, VSC_SEED_HYDROGEL);
  char section[32];
  for (int b = 1; b <= VSC_MAX_BRANCHES; b++) {
    snprintf(section, sizeof section, "branch.k%d", b);
    const int want = b < VSC_MAX_BRANCHES ? VSC_OK : VSC_EINVAL;
    CHECK(vsc_config_set(&full, section, "mu", "1e3", &err) == want);
  }
}

/* The stretch a > 1 with 2 a^2 + a^-4 = i1 (bisection). */
static double equibiaxial_stretch(double i1) {
  double lo = 1.0;
  double hi = sqrt(i1);
  for (int i = 0; i < 200; i++) {
    const double mid = 0.5 * (lo + hi);
    if (2.0 * mid * mid + pow(mid, -4.0) < i1) {
      lo = mid;
    } else {
      hi = mid;
    }
  }
  return 0.5 * (lo + hi);
}

static void test_stiffening_limit(void) {
  /* docs/model.md, "The strain-stiffening limit". A purely elastic
   * membrane (no branch, no electrode layer): at the peak the stretch is
   * the closed-form equilibrium, so the voltage that leaves a given part
   * `left` of the equilibrium spring's extensibility is known here. At
   * left = 2e-3 the run is a result (its peak stretch that of the closed
   * form); at 5e-4 it is VSC_ELIMIT with no result. */
  vsc_config c;
  vsc_config_init_seed(&c, VSC_SEED_CARBON_GREASE);
  c.n_branches = 0;
  c.voltage.cycles = 1;
  const double lp = c.prestretch;
  const double jl = c.equilibrium.jlim;
  const double rest = 2.0 * lp * lp + pow(lp, -4.0) - 3.0;
  const double lefts[] = {2e-3, 5e-4};
  for (int i = 0; i < 2; i++) {
    const double lam = equibiaxial_stretch(3.0 + jl - lefts[i] * (jl - rest));
    const double v = volts(&c, lam, 0.0);
    /* the voltage-stretch curve rises all the way (no fold before lam),
     * so the peak reaches lam on the branch continuous with the rest */
    int monotone = 1;
    double prev = 0.0;
    for (double a = lp + 1e-3; a < lam; a += 1e-3) {
      const double va = volts(&c, a, 0.0);
      monotone = monotone && va > prev;
      prev = va;
    }
    CHECK(monotone);
    c.voltage.peak_V = v;
    int rc = 0;
    vsc_error err;
    vsc_result *r = run(&c, &rc, &err);
    printf("left %.0e of the extensibility at V = %.6g V: status %d\n", lefts[i], v, rc);
    if (i == 0) {
      CHECK(rc == VSC_OK);
      CHECK(r != NULL);
      if (r != NULL) {
        CHECK_CLOSE(vsc_result_cycle(r, 0)->max_stretch, lam, 1e-9, 0.0);
      }
    } else {
      CHECK(rc == VSC_ELIMIT);
      CHECK(r == NULL);
      CHECK(strstr(err.message, "equilibrium spring") != NULL);
      CHECK(strstr(err.message, "jlim = 110") != NULL);
    }
    vsc_result_free(r);
  }
  /* The seed preset at 1e9 V (a unit slip far past breakdown): the branch
   * and the equilibrium spring pinned at the lock, a failure in cycle 1. */
  vsc_config_init_seed(&c, VSC_SEED_HYDROGEL);
  c.voltage.peak_V = 1e9;
  int rc = 0;
  vsc_error err;
  vsc_result *r = run(&c, &rc, &err);
  CHECK(rc == VSC_ELIMIT);
  CHECK(r == NULL);
  CHECK(strstr(err.message, "cycle 1)") != NULL);
  CHECK(strcmp(vsc_status_name(VSC_ELIMIT), "VSC_ELIMIT") == 0);
  vsc_result_free(r);
  /* With inertia (no equilibrium solved: the state itself is checked) a
   * 30 kV sine drives the membrane to the lock within its first quarter
   * period: VSC_ELIMIT, no result; at 3 kV a result. At 1 MV and 10 MV the
   * step size collapses at the lock before a step ends there: the failed
   * step's start is checked, VSC_ELIMIT too (not an integrator failure). */
  vsc_config_init_seed(&c, VSC_SEED_CARBON_GREASE);
  c.inertia.density_kg_per_m3 = 960.0;
  c.geometry.electrode_radius_m = 0.01;
  c.voltage.waveform = VSC_WAVE_SINE;
  c.voltage.peak_V = NAN;
  c.voltage.offset_V = 0.0;
  c.voltage.frequency_Hz = 50.0;
  c.voltage.cycles = 1;
  const double amps[] = {3e3, 3e4, 1e6, 1e7};
  for (int i = 0; i < 4; i++) {
    c.voltage.amplitude_V = amps[i];
    r = run(&c, &rc, &err);
    printf("with inertia, a %.0f V sine: status %d%s%s\n", amps[i], rc, rc ? ": " : "", rc ? err.message : "");
    CHECK(rc == (i ? VSC_ELIMIT : VSC_OK) && (r == NULL) == (i >= 1));
    CHECK(i == 0 || strstr(err.message, "spring") != NULL);
    vsc_result_free(r);
  }
}

/* The run's progress callback: monotone times up to the run's end, the
 * cycle of each, one call for the steady state; a non-zero return stops
 * the run with VSC_ESTOPPED and no result. */
typedef struct progress_log {
  long calls, steady_calls, backwards;
  double last_s, end_s;
  int last_cycle, n_cycles;
  long stop_after; /* stop at this call (0: never) */
} progress_log;

static int log_progress(const vsc_run_progress *p, void *user) {
  progress_log *l = user;
  if (p->phase == VSC_PROGRESS_STEADY) {
    l->steady_calls++;
    return 0;
  }
  l->calls++;
  l->backwards += p->time_s < l->last_s;
  l->last_s = p->time_s;
  l->end_s = p->end_s;
  l->last_cycle = p->cycle;
  l->n_cycles = p->n_cycles;
  return l->stop_after > 0 && l->calls >= l->stop_after;
}

/* r (run with the callback of o) has the same cycles as a run without it,
 * bit for bit; then a callback that stops at its 10th call stops the run. */
static void check_unchanged_and_stop(const vsc_config *c, vsc_run_options *o, progress_log *l, vsc_result *r,
                                     int n_cycles) {
  vsc_result *plain = NULL;
  vsc_error err;
  CHECK(vsc_run(c, NULL, &plain, NULL) == VSC_OK);
  for (int k = 0; r && plain && k < n_cycles; k++) {
    CHECK(vsc_result_cycle(r, k)->max_strain == vsc_result_cycle(plain, k)->max_strain);
  }
  vsc_result_free(plain);
  memset(l, 0, sizeof *l);
  l->stop_after = 10;
  vsc_result *stopped = NULL;
  CHECK(vsc_run(c, o, &stopped, &err) == VSC_ESTOPPED);
  CHECK(stopped == NULL && l->calls == 10 && strstr(err.message, "progress callback") != NULL);
}

/* vsc_run of c with the progress logged into l (o: the options used, for
 * check_unchanged_and_stop). */
static vsc_result *run_logged(const vsc_config *c, vsc_run_options *o, progress_log *l) {
  vsc_run_options_default(o);
  CHECK(o->progress == NULL && o->user == NULL);
  memset(l, 0, sizeof *l);
  o->progress = log_progress;
  o->user = l;
  vsc_result *r = NULL;
  vsc_error err;
  CHECK(vsc_run(c, o, &r, &err) == VSC_OK);
  return r;
}

static void test_progress_callback(void) {
  vsc_config c;
  vsc_config_init_seed(&c, VSC_SEED_HYDROGEL);
  c.voltage.cycles = 4;
  vsc_run_options o;
  progress_log l;
  vsc_result *r = run_logged(&c, &o, &l);
  const double end = 4.0 * 2.0 * c.voltage.peak_V / c.voltage.ramp_V_per_s;
  CHECK(r != NULL && l.calls > 4 && l.calls < vsc_result_stats(r)->steps); /* the steady state steps too */
  CHECK(l.backwards == 0 && l.last_s == end && l.end_s == end);
  CHECK(l.last_cycle == 4 && l.n_cycles == 4 && l.steady_calls == 1);
  check_unchanged_and_stop(&c, &o, &l, r, 4);
  vsc_result_free(r);
}

/* The same with inertia, homogeneous and circular (the shared driver):
 * every step reported, monotone up to the end, the cycles unchanged by the
 * callback, and stopping. */
static void test_progress_callback_inertia(void) {
  for (int shape = 0; shape < 2; shape++) {
    vsc_config c;
    vsc_config_init_seed(&c, VSC_SEED_CARBON_GREASE);
    c.inertia.density_kg_per_m3 = 960.0;
    c.geometry.electrode_radius_m = 0.01;
    if (shape) {
      c.geometry.shape = VSC_SHAPE_CIRCULAR;
      c.geometry.ring_radius_m = 0.03;
      c.geometry.elements = 8;
    }
    c.voltage.waveform = VSC_WAVE_SINE;
    c.voltage.peak_V = NAN;
    c.voltage.offset_V = 2000.0;
    c.voltage.amplitude_V = 200.0;
    c.voltage.frequency_Hz = 50.0;
    c.voltage.cycles = 2;
    vsc_run_options o;
    progress_log l;
    vsc_result *r = run_logged(&c, &o, &l);
    const double end = 2.0 / 50.0;
    CHECK(r != NULL && l.calls > 2 && l.calls <= vsc_result_stats(r)->steps);
    CHECK(l.backwards == 0 && fabs(l.last_s - end) <= 1e-12 * end && l.end_s == l.last_s);
    CHECK(l.last_cycle == 2 && l.n_cycles == 2);
    printf("progress with inertia (%s): %ld calls, %ld steps\n", shape ? "circular" : "homogeneous", l.calls,
           r ? vsc_result_stats(r)->steps : 0L);
    check_unchanged_and_stop(&c, &o, &l, r, 2);
    vsc_result_free(r);
  }
}

int main(void) {
  test_tau_tiny_stiff();
  test_stiff_adams_hits_step_limit();
  test_step_limit_whole_run();
  test_step_limit_with_many_events();
  test_trace_cut_into_too_many_cycles();
  test_tau_huge();
  test_jlim_near_prestretch_invariant();
  test_peak_zero();
  test_ten_thousand_cycles();
  test_ramp_extremes();
  test_ten_branches();
  test_stiffening_limit();
  test_progress_callback();
  test_progress_callback_inertia();
  VTEST_DONE();
}
