/* Run report: see report.h. Strains are printed with 6 decimals (1e-6 is
 * far below what the experiments resolve, far above the solver's
 * tolerance), times with 3. */
#include "report.h"

#include <math.h>

static void inputs(FILE *out, const char *config_path, const vsc_config *cfg) {
  fprintf(out, "viscodea run %s\n", config_path);
  fprintf(out, "  elastomer   H0 = %g m, prestretch = %g, permittivity = %g F/m\n", cfg->thickness_m,
          cfg->prestretch, cfg->permittivity_F_per_m);
  fprintf(out, "  equilibrium %s, mu = %g Pa, jlim = %g\n", vsc_spring_model_name(cfg->equilibrium.model),
          cfg->equilibrium.mu_Pa, cfg->equilibrium.jlim);
  for (int b = 0; b < cfg->n_branches; b++) {
    const vsc_branch *br = &cfg->branch[b];
    fprintf(out, "  branch %-4s %s, mu = %g Pa, jlim = %g, tau = %g s\n", br->name,
            vsc_spring_model_name(br->spring.model), br->spring.mu_Pa, br->spring.jlim, br->tau_s);
  }
  if (cfg->electrode_thickness_m > 0.0) {
    fprintf(out, "  electrode   H2 = %g m, %s, mu = %g Pa, jlim = %g\n", cfg->electrode_thickness_m,
            vsc_spring_model_name(cfg->electrode.model), cfg->electrode.mu_Pa, cfg->electrode.jlim);
  } else {
    fputs("  electrode   compliant (thickness 0)\n", out);
  }
  fprintf(out, "  voltage     %s, peak %g V, ramp %g V/s, period %g s, %d cycle%s\n",
          vsc_waveform_name(cfg->voltage.waveform), cfg->voltage.peak_V, cfg->voltage.ramp_V_per_s,
          vsc_config_period_s(cfg), cfg->voltage.cycles, cfg->voltage.cycles == 1 ? "" : "s");
  if (cfg->geometry.shape != VSC_SHAPE_HOMOGENEOUS) {
    fprintf(out, "  geometry    %s, electrode radius %g m, ring radius %g m\n",
            vsc_shape_name(cfg->geometry.shape), cfg->geometry.electrode_radius_m,
            cfg->geometry.ring_radius_m);
  }
  if (cfg->circuit.resistance_ohm > 0.0) {
    fprintf(out, "  circuit     series resistance %g ohm\n", cfg->circuit.resistance_ohm);
  }
}

static void table(FILE *out, const vsc_result *res) {
  fputs("\n  cycle   max strain   time of max [s]   residual strain\n", out);
  for (int i = 0; i < vsc_result_n_cycles(res); i++) {
    const vsc_cycle *c = vsc_result_cycle(res, i);
    fprintf(out, "  %5d   %10.6f   %15.3f   %15.6f\n", c->cycle, c->max_strain, c->time_of_max_s,
            c->residual_strain);
  }
  if (vsc_result_n_cycles(res) == 0) {
    fputs("      (no cycle completed)\n", out);
  }
}

/* "%.6f", or "n/a" when the value does not exist. */
static void strain_line(FILE *out, const char *label, double v, const char *note) {
  if (isfinite(v)) {
    fprintf(out, "  %-26s %10.6f%s%s\n", label, v, note ? "  " : "", note ? note : "");
  } else {
    fprintf(out, "  %-26s %10s%s%s\n", label, "n/a", note ? "  " : "", note ? note : "");
  }
}

static void summary(FILE *out, const vsc_config *cfg, const vsc_result *res) {
  const vsc_steady *st = vsc_result_steady(res);
  const int n = vsc_result_n_cycles(res);
  char note[224];
  fputs("\nsummary\n", out);
  strain_line(out, "first-cycle max strain", vsc_result_first_max_strain(res), NULL);
  snprintf(note, sizeof note, "(cycle %d of %d)", n, cfg->voltage.cycles);
  strain_line(out, "last-cycle max strain", vsc_result_last_max_strain(res), n > 0 ? note : NULL);
  strain_line(out, "last-cycle residual strain", n > 0 ? vsc_result_cycle(res, n - 1)->residual_strain : NAN,
              NULL);
  if (st->found) {
    snprintf(note, sizeof note, "(periodic steady state: %d iterations, map residual %.2e)", st->iterations,
             st->map_residual);
  } else {
    snprintf(note, sizeof note, "(no steady state: %s)", st->note[0] ? st->note : "not found");
  }
  strain_line(out, "steady max strain", st->found ? st->max_strain : NAN, note);
  strain_line(out, "steady residual strain", st->found ? st->residual_strain : NAN, NULL);
  strain_line(out, "shift (steady - first)", vsc_result_shift(res), NULL);
  const vsc_instability *in = vsc_result_instability(res);
  if (in->occurred) {
    fprintf(out,
            "  %-26s at t = %.3f s, V = %.1f V, stretch = %.6f, strain = %.6f, in cycle %d\n"
            "  %-26s (fold of the equilibrium branch: pull-in; the run stopped there)\n",
            "instability", in->time_s, in->voltage_V, in->stretch, in->strain, in->cycle, "");
  } else {
    fprintf(out, "  %-26s none\n", "instability");
  }
  const vsc_stats *s = vsc_result_stats(res);
  fprintf(out,
          "  %-26s %ld steps, %ld rhs evals, %ld Jacobians, %ld root evals, %ld Newton iterations (%s)\n",
          "solver", s->steps, s->rhs_evals, s->jac_evals, s->root_evals, s->newton_iters,
          vsc_method_name(cfg->solver.method));
}

void cli_report_run(FILE *out, const char *config_path, const vsc_config *cfg, const vsc_result *res) {
  inputs(out, config_path, cfg);
  table(out, res);
  summary(out, cfg, res);
}
