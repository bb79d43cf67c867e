/* Series resistance: the film voltage lags the supply.
 *  - at fixed stretch (a very stiff elastomer, C constant) the film voltage
 *    and the resistor's heat follow the closed-form RC response to a ramp
 *    and hold; a sine's film amplitude is peak / sqrt(1 + (omega R C)^2),
 *    found by event location;
 *  - R -> 0 approaches the voltage-controlled model, the gap falling in
 *    proportion to R;
 *  - the Jacobian of the charge-controlled system agrees with finite
 *    differences of its right-hand side;
 *  - configuration: resistance > 0 needs the electrode radius. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "checks.h"
#include "equilibrium.h"
#include "system_homog.h"
#include "viscodea/viscodea.h"
#include "vtest.h"

#define PI 3.14159265358979323846
#define LP 2.0
#define H0 1e-3
#define EPS 4e-11
#define RADIUS 0.01

/* An elastomer so stiff that lambda stays at lambda_p to ~1e-9. */
static void stiff(vsc_config *cfg, double resistance) {
  vsc_config_init(cfg);
  cfg->thickness_m = H0;
  cfg->prestretch = LP;
  cfg->permittivity_F_per_m = EPS;
  cfg->equilibrium = (vsc_spring){.model = VSC_SPRING_NEO_HOOKEAN, .mu_Pa = 1e10, .jlim = NAN};
  cfg->geometry.electrode_radius_m = RADIUS;
  cfg->circuit.resistance_ohm = resistance;
  cfg->solver.rtol = 1e-11;
  cfg->solver.atol = 1e-14;
}

/* C at lambda = lambda_p: eps (pi (r/lp)^2) lp^4 / H0 = eps pi r^2 lp^2 / H0 */
static double cap_F(void) { return EPS * PI * RADIUS * RADIUS * LP * LP / H0; }

static size_t column(const vsc_result *r, const char *name) {
  for (size_t j = 0; j < vsc_result_history_cols(r); j++) {
    if (strcmp(vsc_result_history_name(r, j), name) == 0) {
      return j;
    }
  }
  return (size_t)-1;
}

static void test_ramp_response(void) {
  const double peak = 1000.0;
  const double rise = 0.5;
  const double hold = 2.0;
  const double tau = 0.2;
  vsc_config cfg;
  stiff(&cfg, tau / cap_F());
  cfg.voltage.waveform = VSC_WAVE_STEP;
  cfg.voltage.peak_V = peak;
  cfg.voltage.rise_s = rise;
  cfg.voltage.hold_s = hold;
  vsc_result *r = NULL;
  vsc_error err;
  vsc_run_options on;
  vsc_run_options_default(&on);
  on.compute_energy = 1;
  const int rc = vsc_run(&cfg, &on, &r, &err);
  CHECK(rc == VSC_OK);
  if (rc != VSC_OK) {
    fprintf(stderr, "%s\n", err.message);
    return;
  }
  const size_t jf = column(r, "film_voltage_V");
  const size_t jq = column(r, "charge_C");
  const size_t js = column(r, "stretch");
  CHECK(jf != (size_t)-1 && jq != (size_t)-1);
  const size_t rows = vsc_result_history_rows(r);
  const size_t cols = vsc_result_history_cols(r);
  const double *h = vsc_result_history_data(r);
  const double a = peak / rise;
  double worst = 0.0;
  double worst_q = 0.0;
  double lag_mid = 0.0;
  for (size_t i = 0; i < rows; i++) {
    const double t = h[i * cols];
    double vf;
    if (t <= rise) {
      vf = a * (t - tau * (1.0 - exp(-t / tau)));
    } else {
      const double v_r = a * (rise - tau * (1.0 - exp(-rise / tau)));
      vf = peak + (v_r - peak) * exp(-(t - rise) / tau);
    }
    worst = fmax(worst, fabs(h[i * cols + jf] - vf));
    /* Q = C(lambda) V_f with the actual stretch */
    const double l = h[i * cols + js];
    const double c = EPS * PI * (RADIUS / LP) * (RADIUS / LP) * l * l * l * l / H0;
    worst_q = fmax(worst_q, fabs(h[i * cols + jq] - c * h[i * cols + jf]) / (cap_F() * peak));
    if (fabs(t - rise) < 1e-12) {
      lag_mid = h[i * cols + 1] - h[i * cols + jf];
    }
  }
  printf("RC ramp: max |V_film - closed form| = %.3e V (peak %g V), lag at the end of the rise %.6f V "
         "(closed form %.6f V)\n",
         worst, peak, lag_mid, a * tau * (1.0 - exp(-rise / tau)));
  CHECK(worst < 1e-6 * peak);
  CHECK(worst_q < 1e-12);
  CHECK_CLOSE(lag_mid, a * tau * (1.0 - exp(-rise / tau)), 1e-6, 0.0);
  /* resistor heat: integral of (V - V_f)^2 / R, per unit reference volume */
  const double e0 = a * tau * (1.0 - exp(-rise / tau));
  const double during = a * a * tau * tau *
                        (rise - 2.0 * tau * (1.0 - exp(-rise / tau)) + 0.5 * tau * (1.0 - exp(-2.0 * rise / tau)));
  const double after = e0 * e0 * 0.5 * tau * (1.0 - exp(-2.0 * hold / tau));
  const double heat = (during + after) / cfg.circuit.resistance_ohm / vsc_config_active_volume_m3(&cfg);
  const vsc_cycle *c = vsc_result_cycle(r, 0);
  printf("RC ramp: resistor heat %.9e J/m^3, closed form %.9e J/m^3\n", c->resistor_heat_J_per_m3, heat);
  CHECK_CLOSE(c->resistor_heat_J_per_m3, heat, 1e-6, 0.0);
  /* the film rises monotonically: its peak is at the end, V_f = peak - e0 exp(-hold/tau) */
  CHECK_CLOSE(c->film_peak_V, peak - e0 * exp(-hold / tau), 1e-7, 0.0);
  vsc_result_free(r);
}

static void test_sine_amplitude(void) {
  const double f = 2.0;
  const double omega = 2.0 * PI * f;
  const double tau = 1.0 / omega; /* omega tau = 1: amplitude / sqrt 2, 45 degree lag */
  vsc_config cfg;
  stiff(&cfg, tau / cap_F());
  cfg.voltage.waveform = VSC_WAVE_SINE;
  cfg.voltage.bipolar = 1;
  cfg.voltage.frequency_Hz = f;
  cfg.voltage.peak_V = 500.0;
  cfg.voltage.cycles = 12;
  vsc_result *r = NULL;
  vsc_error err;
  vsc_run_options on;
  vsc_run_options_default(&on);
  on.compute_energy = 1;
  CHECK(vsc_run(&cfg, &on, &r, &err) == VSC_OK);
  if (r == NULL) {
    return;
  }
  const vsc_cycle *c = vsc_result_cycle(r, 11);
  printf("RC sine, omega RC = 1: film peak %.9f V, closed form %.9f V\n", c->film_peak_V, 500.0 / sqrt(2.0));
  CHECK_CLOSE(c->film_peak_V, 500.0 / sqrt(2.0), 1e-7, 0.0);
  /* the limit cycle of the circuit is the same sinusoid */
  CHECK(vsc_result_steady(r)->found == 1);
  CHECK_CLOSE(vsc_result_steady(r)->film_peak_V, 500.0 / sqrt(2.0), 1e-7, 0.0);
  /* heat per cycle of the steady sinusoid: (V0^2/2R) (wt)^2/(1+(wt)^2) T = V0^2 T / (4R) */
  const double heat = 500.0 * 500.0 / (4.0 * cfg.circuit.resistance_ohm) / f / vsc_config_active_volume_m3(&cfg);
  CHECK_CLOSE(vsc_result_steady(r)->resistor_heat_J_per_m3, heat, 1e-6, 0.0);
  vsc_result_free(r);
}

static void test_small_resistance(void) {
  vsc_config cfg;
  vsc_config_init_seed(&cfg, VSC_SEED_HYDROGEL);
  cfg.voltage.cycles = 3;
  cfg.solver.rtol = 1e-11;
  cfg.solver.atol = 1e-14;
  cfg.solver.method = VSC_METHOD_BDF;
  cfg.geometry.electrode_radius_m = 0.02;
  vsc_run_options o;
  vsc_run_options_default(&o);
  o.record_history = 0;
  o.compute_steady = 0;
  vsc_result *r0 = NULL;
  vsc_error err;
  CHECK(vsc_run(&cfg, &o, &r0, &err) == VSC_OK);
  double prev = INFINITY;
  const double rs[] = {1e8, 1e7, 1e6};
  for (int i = 0; i < 3 && r0; i++) {
    cfg.circuit.resistance_ohm = rs[i];
    vsc_result *r = NULL;
    CHECK(vsc_run(&cfg, &o, &r, &err) == VSC_OK);
    if (r == NULL) {
      fprintf(stderr, "%s\n", err.message);
      return;
    }
    const double gap = fabs(vsc_result_cycle(r, 2)->max_strain - vsc_result_cycle(r0, 2)->max_strain);
    printf("R = %g ohm: cycle-3 max strain %.12f, R = 0: %.12f, gap %.3e\n", rs[i], vsc_result_cycle(r, 2)->max_strain,
           vsc_result_cycle(r0, 2)->max_strain, gap);
    /* the lag behind the supply makes the strain smaller */
    CHECK(vsc_result_cycle(r, 2)->max_strain < vsc_result_cycle(r0, 2)->max_strain);
    CHECK(i == 0 || (gap < 0.2 * prev && gap > 0.05 * prev)); /* ~ R */
    prev = gap;
    vsc_result_free(r);
  }
  vsc_result_free(r0);
}

/* Analytic Jacobian of the rc system against central differences. */
static void test_jacobian(void) {
  vsc_config cfg;
  vsc_config_init_seed(&cfg, VSC_SEED_HYDROGEL);
  cfg.n_branches = 2;
  snprintf(cfg.branch[1].name, sizeof cfg.branch[1].name, "fast");
  cfg.branch[1].spring = (vsc_spring){.model = VSC_SPRING_NEO_HOOKEAN, .mu_Pa = 10e3, .jlim = NAN};
  cfg.branch[1].tau_s = 3.0;
  cfg.geometry.electrode_radius_m = 0.02;
  cfg.circuit.resistance_ohm = 1e8;
  for (int energy = 0; energy < 2; energy++) {
    for (int rcmode = 0; rcmode < 2; rcmode++) {
      vsc_config c = cfg;
      if (!rcmode) {
        c.circuit.resistance_ohm = 0.0;
      }
      vsc_homog_sys hs;
      vsc_system sys;
      vsc_homog_system(&hs, &c, energy, &sys);
      const int n = sys.n;
      double y[VSC_MAX_STATES] = {0};
      sys.ops->initial(sys.ctx, y);
      y[0] = 2.9;
      y[1] = 3.1;
      if (rcmode) {
        y[2] = 3000.0 * 100.0; /* u = V_f lambda^4 */
      }
      const double v = 3500.0;
      const double dv = 250.0;
      const double worst = jacobian_worst(&sys, y, v, dv);
      printf("Jacobian (energy %d, resistance %d, n = %d): worst relative difference to FD %.2e\n", energy, rcmode, n,
             worst);
      CHECK(worst < 1e-5);
    }
  }
}

/* Charge control and voltage control are the same equilibrium: at u =
 * V lambda^4 both give lambda. Past the voltage-controlled fold (pull-in)
 * the charge-controlled branch goes on, continuous and rising in u. */
static void test_charge_control(void) {
  vsc_config cfg;
  vsc_config_init_seed(&cfg, VSC_SEED_CARBON_GREASE);
  cfg.prestretch = 2.0; /* the preset's instability case: a pull-in exists */
  vsc_homog m;
  vsc_homog_init(&m, &cfg);
  double xi[1] = {cfg.prestretch};
  int found = 0;
  double lam_c = 0.0;
  double f_c = 0.0;
  CHECK(vsc_eq_fold(&m, xi, VSC_EQ_VOLTAGE, m.lp, &found, &lam_c, &f_c) == 0 && found == 1);
  const double v_c = sqrt(f_c / m.c_F_per_m3);
  const double u_c = v_c * pow(lam_c, 4.0);
  printf("voltage-controlled pull-in at %.3f V, stretch %.6f (u = %.6g V)\n", v_c, lam_c, u_c);
  vsc_eq ev;
  vsc_eq eq;
  CHECK(vsc_eq_solve(&m, xi, 0.9 * v_c, VSC_EQ_VOLTAGE, m.lp, &ev) == 0 && ev.beyond == 0);
  CHECK(vsc_eq_solve(&m, xi, 0.9 * v_c * pow(ev.lam, 4.0), VSC_EQ_CHARGE, m.lp, &eq) == 0 && eq.beyond == 0);
  CHECK_CLOSE(eq.lam, ev.lam, 1e-12, 0.0);
  CHECK(vsc_eq_solve(&m, xi, 1.05 * v_c, VSC_EQ_VOLTAGE, lam_c, &ev) == 0 && ev.beyond == 1);
  /* follow u from 0 to 3 u_c: no fold, lambda rising through lam_c */
  double lam = m.lp;
  int rising = 1;
  for (int k = 1; k <= 300; k++) {
    const double u = 3.0 * u_c * k / 300.0;
    if (vsc_eq_solve(&m, xi, u, VSC_EQ_CHARGE, lam, &eq) != 0 || eq.beyond || !(eq.margin > 0.0)) {
      rising = 0;
      break;
    }
    rising = rising && eq.lam > lam;
    lam = eq.lam;
  }
  CHECK(rising);
  CHECK(lam > lam_c);
  CHECK(vsc_eq_fold(&m, xi, VSC_EQ_CHARGE, m.lp, &found, &lam_c, &f_c) == 0 && found == 0);
}

static void test_config(void) {
  vsc_config cfg;
  vsc_error err;
  vsc_config_init_seed(&cfg, VSC_SEED_HYDROGEL);
  cfg.circuit.resistance_ohm = 1e6;
  CHECK(vsc_config_validate(&cfg, &err) == VSC_EMISSING);
  CHECK(strcmp(err.key, "geometry.electrode_radius") == 0);
  cfg.geometry.electrode_radius_m = -1.0;
  CHECK(vsc_config_validate(&cfg, &err) == VSC_EINVAL);
  cfg.geometry.electrode_radius_m = 0.01;
  CHECK(vsc_config_validate(&cfg, &err) == VSC_OK);
  cfg.circuit.resistance_ohm = -5.0;
  CHECK(vsc_config_validate(&cfg, &err) == VSC_EINVAL && strcmp(err.key, "circuit.resistance") == 0);
}

int main(void) {
  test_ramp_response();
  test_sine_amplitude();
  test_small_resistance();
  test_jacobian();
  test_charge_control();
  test_config();
  VTEST_DONE();
}
