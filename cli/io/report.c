/* Run report: see report.h. Strains are printed with 6 decimals (1e-6 is
 * far below what the experiments resolve, far above the solver's
 * tolerance), times with 3. */
#include "io/report.h"

#include <math.h>
#include <string.h>

static void voltage(FILE *out, const vsc_voltage_params *v, double period_s) {
  const char *plural = v->cycles == 1 ? "" : "s";
  switch (v->waveform) {
  case VSC_WAVE_TRIANGLE:
    fprintf(out, "  voltage     triangle, peak %g V, ramp %g V/s, period %g s, %d cycle%s\n", v->peak_V,
            v->ramp_V_per_s, period_s, v->cycles, plural);
    break;
  case VSC_WAVE_SINE:
    if (!isnan(v->amplitude_V) || !isnan(v->offset_V)) {
      fprintf(out, "  voltage     sine, offset %g V + amplitude %g V, frequency %g Hz, period %g s, %d cycle%s\n",
              isnan(v->offset_V) ? 0.0 : v->offset_V, v->amplitude_V, v->frequency_Hz, period_s, v->cycles, plural);
      break;
    }
    fprintf(out, "  voltage     sine (%s), peak %g V, frequency %g Hz, period %g s, %d cycle%s\n",
            v->bipolar ? "bipolar" : "raised cosine", v->peak_V, v->frequency_Hz, period_s, v->cycles, plural);
    break;
  case VSC_WAVE_TRAPEZOID:
    fprintf(out,
            "  voltage     trapezoid, peak %g V, ramp %g V/s, hold high %g s, hold low %g s, period %g s, "
            "%d cycle%s\n",
            v->peak_V, v->ramp_V_per_s, v->hold_high_s, v->hold_low_s, period_s, v->cycles, plural);
    break;
  case VSC_WAVE_STEP:
    fprintf(out, "  voltage     step (creep test), peak %g V, rise %g s, hold %g s\n", v->peak_V, v->rise_s, v->hold_s);
    break;
  case VSC_WAVE_CSV:
    if (isnan(v->period_s)) {
      fprintf(out, "  voltage     csv trace %s (one cycle)\n", v->file);
    } else {
      fprintf(out, "  voltage     csv trace %s, cut into cycles of %g s\n", v->file, v->period_s);
    }
    break;
  }
}

/* "gent, mu = 24500 Pa, jlim = 110": the law and its keys. */
static void spring(FILE *out, const vsc_spring *s) {
  fputs(vsc_spring_model_name(s->model), out);
  const char *key = NULL;
  const char *unit = NULL;
  double v = 0.0;
  for (int i = 0; vsc_spring_key(s, i, &key, &v, &unit) == VSC_OK; i++) {
    fprintf(out, ", %s = %g%s%s", key, v, *unit ? " " : "", unit);
  }
}

static void inputs(FILE *out, const char *config_path, const vsc_config *cfg) {
  fprintf(out, "viscodea run %s\n", config_path);
  if (isnan(cfg->relative_permittivity)) {
    fprintf(out, "  elastomer   H0 = %g m, prestretch = %g, permittivity = %g F/m\n", cfg->thickness_m, cfg->prestretch,
            cfg->permittivity_F_per_m);
  } else {
    fprintf(out, "  elastomer   H0 = %g m, prestretch = %g, relative permittivity = %g (%g F/m)\n", cfg->thickness_m,
            cfg->prestretch, cfg->relative_permittivity, vsc_config_permittivity_F_per_m(cfg));
  }
  fputs("  equilibrium ", out);
  spring(out, &cfg->equilibrium);
  fputc('\n', out);
  for (int b = 0; b < cfg->n_branches; b++) {
    const vsc_branch *br = &cfg->branch[b];
    fprintf(out, "  branch %-4s ", br->name);
    if (br->kind == VSC_BRANCH_FINITE_LINEAR) {
      fprintf(out, "finite-linear, mu = %g Pa, tau = %g s\n", br->spring.mu_Pa, br->tau_s);
      continue;
    }
    spring(out, &br->spring);
    if (isnan(br->viscosity_Pa_s) || br->viscosity_Pa_s == 0.0) {
      fprintf(out, ", tau = %g s\n", br->tau_s);
    } else {
      fprintf(out, ", viscosity = %g Pa s (tau = %g s)\n", br->viscosity_Pa_s, vsc_branch_tau_s(br));
    }
  }
  if (cfg->electrode_thickness_m > 0.0) {
    fprintf(out, "  electrode   H2 = %g m, ", cfg->electrode_thickness_m);
    spring(out, &cfg->electrode);
    fputc('\n', out);
  } else {
    fputs("  electrode   compliant (thickness 0)\n", out);
  }
  voltage(out, &cfg->voltage, vsc_config_period_s(cfg));
  if (cfg->geometry.shape != VSC_SHAPE_HOMOGENEOUS) {
    fprintf(out, "  geometry    %s, electrode radius %g m, ring radius %g m\n", vsc_shape_name(cfg->geometry.shape),
            cfg->geometry.electrode_radius_m, cfg->geometry.ring_radius_m);
  }
  if (cfg->circuit.resistance_ohm > 0.0) {
    fprintf(out, "  circuit     series resistance %g ohm\n", cfg->circuit.resistance_ohm);
  }
  if (!isnan(cfg->inertia.density_kg_per_m3)) {
    double f0 = NAN;
    fprintf(out, "  inertia     density %g kg/m^3", cfg->inertia.density_kg_per_m3);
    if (cfg->electrode_thickness_m > 0.0) {
      fprintf(out, ", electrode %g kg/m^3", cfg->electrode_density_kg_per_m3);
    }
    /* the natural frequency at the start's voltage: what the run resolves */
    if (vsc_response_natural_frequency(cfg, &f0, NULL) == VSC_OK && isfinite(f0)) {
      fprintf(out, "; natural frequency %.4g Hz", f0);
    }
    fputc('\n', out);
  }
}

/* The table of cycles: the schema's VSC_FIELD_TABLE fields, each column as
 * wide as its heading (label [unit]); times with 3 decimals, strains
 * (dimensionless) with 6. */
static void table(FILE *out, const vsc_result *res) {
  const int g = VSC_GROUP_CYCLE;
  int width[16];
  int nc = 0;
  fputc('\n', out);
  for (int i = 0; i < vsc_schema_n_fields(g) && nc < 16; i++) {
    const vsc_field_desc *f = vsc_schema_field(g, i);
    if (f->flags & VSC_FIELD_TABLE) {
      char head[64];
      width[nc] = snprintf(head, sizeof head, "%s%s%s%s", f->label, *f->unit ? " [" : "", f->unit, *f->unit ? "]" : "");
      fprintf(out, "%s%s", nc++ ? "   " : "  ", head);
    }
  }
  fputc('\n', out);
  for (int r = 0; r < vsc_result_n_cycles(res); r++) {
    const vsc_cycle *c = vsc_result_cycle(res, r);
    for (int i = 0, k = 0; i < vsc_schema_n_fields(g); i++) {
      const vsc_field_desc *f = vsc_schema_field(g, i);
      if (f->flags & VSC_FIELD_TABLE) {
        const double v = vsc_schema_number(f, c);
        const int decimals = f->type == VSC_TYPE_COUNT ? 0 : (strcmp(f->unit, "s") == 0 ? 3 : 6);
        fprintf(out, "%s%*.*f", k ? "   " : "  ", width[k], decimals, v);
        k++;
      }
    }
    fputc('\n', out);
  }
  if (vsc_result_n_cycles(res) == 0) {
    fputs("      (no cycle completed)\n", out);
  }
}

/* The label of a summary field, by its name. */
static const char *summary_label(const char *name) {
  const vsc_field_desc *f = vsc_schema_field(VSC_GROUP_SUMMARY, vsc_schema_find(VSC_GROUP_SUMMARY, name));
  return f ? f->label : name;
}

/* "%.6f", or "n/a" when the value does not exist. */
static void strain_line(FILE *out, const char *label, double v, const char *note) {
  if (isfinite(v)) {
    fprintf(out, "  %-26s %10.6f%s%s\n", label, v, note ? "  " : "", note ? note : "");
  } else {
    fprintf(out, "  %-26s %10s%s%s\n", label, "n/a", note ? "  " : "", note ? note : "");
  }
}

/* An electric field in MV/m, "n/a" when it does not exist. */
static void field_line(FILE *out, const char *name, double v_per_m, const char *note) {
  if (isfinite(v_per_m)) {
    fprintf(out, "  %-26s %10.4g MV/m  %s\n", summary_label(name), 1e-6 * v_per_m, note);
  } else {
    fprintf(out, "  %-26s %10s\n", summary_label(name), "n/a");
  }
}

/* "123.456 J/m^3 (1.23e-03 J)" with the joules when the volume is known.
 * The energies are per unit reference volume of the electroded elastomer;
 * for shape = circular they are integrals over the whole membrane (disc
 * and passive annulus) divided by that volume, so the product is the
 * whole membrane's joules. */
static void energy_line(FILE *out, const char *label, double v, double volume_m3, int circular) {
  if (!isfinite(v)) {
    fprintf(out, "  %-26s %10s\n", label, "n/a");
  } else if (isfinite(volume_m3)) {
    fprintf(out, "  %-26s %10.4f J/m^3 (%.4e J for the %s)\n", label, v, v * volume_m3,
            circular ? "whole membrane" : "electroded elastomer");
  } else {
    fprintf(out, "  %-26s %10.4f J/m^3\n", label, v);
  }
}

/* Heat per cycle: the limit cycle's when there is one, else the last cycle's. */
static void energy(FILE *out, const vsc_config *cfg, const vsc_result *res) {
  const vsc_steady *st = vsc_result_steady(res);
  const int n = vsc_result_n_cycles(res);
  const double vol = vsc_config_active_volume_m3(cfg);
  const int circ = cfg->geometry.shape == VSC_SHAPE_CIRCULAR;
  if (st->found) {
    energy_line(out, "heat per cycle (steady)", st->dissipation_J_per_m3, vol, circ);
    if (cfg->circuit.resistance_ohm > 0.0) {
      energy_line(out, "resistor heat (steady)", st->resistor_heat_J_per_m3, vol, circ);
      fprintf(out, "  %-26s %10.3f V\n", "film peak voltage (steady)", st->film_peak_V);
    }
  } else if (n > 0) {
    const vsc_cycle *c = vsc_result_cycle(res, n - 1);
    energy_line(out, "heat in the last cycle", c->dissipation_J_per_m3, vol, circ);
    if (cfg->circuit.resistance_ohm > 0.0) {
      energy_line(out, "resistor heat, last cycle", c->resistor_heat_J_per_m3, vol, circ);
      fprintf(out, "  %-26s %10.3f V\n", "film peak, last cycle", c->film_peak_V);
    }
  }
}

static void summary(FILE *out, const vsc_config *cfg, const vsc_result *res) {
  const vsc_steady *st = vsc_result_steady(res);
  vsc_summary sum;
  vsc_result_summary(res, &sum);
  const int n = sum.n_cycles;
  char note[224];
  fputs("\nsummary\n", out);
  strain_line(out, summary_label("first_max_strain"), sum.first_max_strain, NULL);
  snprintf(note, sizeof note, "(cycle %d of %d)", n, sum.planned_cycles);
  strain_line(out, summary_label("last_max_strain"), sum.last_max_strain, n > 0 ? note : NULL);
  strain_line(out, summary_label("last_residual_strain"), sum.last_residual_strain, NULL);
  if (st->found) {
    snprintf(note, sizeof note, "(periodic steady state: %d iterations, map residual %.2e)", st->iterations,
             st->map_residual);
  } else {
    snprintf(note, sizeof note, "(no steady state: %s)", st->note[0] ? st->note : "not found");
  }
  strain_line(out, summary_label("steady_max_strain"), sum.steady_max_strain, note);
  strain_line(out, summary_label("steady_residual_strain"), sum.steady_residual_strain, NULL);
  strain_line(out, summary_label("shift"), sum.shift, NULL);
  energy(out, cfg, res);
  field_line(out, "nominal_field", sum.nominal_field_V_per_m, "(peak supply voltage / H0)");
  field_line(out, "true_field", sum.true_field_V_per_m, "(in the deformed elastomer: V lambda1 lambda2 / H0)");
  const vsc_instability *in = vsc_result_instability(res);
  if (in->occurred && in->kind == VSC_INSTAB_WRINKLING) {
    fprintf(out,
            "  %-26s at t = %.3f s, V = %.1f V, stretch = %.6f, strain = %.6f, in cycle %d\n"
            "  %-26s (wrinkling: the %s stress reached zero at r = %.3f mm of the prestretched\n"
            "  %-26s  membrane; the membrane slackens there, the run stopped)\n",
            "instability", in->time_s, in->voltage_V, in->stretch, in->strain, in->cycle, "",
            in->direction == 1 ? "radial" : "hoop", 1e3 * in->radius_m, "");
  } else if (in->occurred && in->kind == VSC_INSTAB_RUNAWAY) {
    fprintf(out,
            "  %-26s at t = %.3f s, V = %.1f V, stretch = %.6f, strain = %.6f, in cycle %d\n"
            "  %-26s (runaway: with inertia the motion is unbounded, the stretch passed %g lambda_p;\n"
            "  %-26s  the run stopped there)\n",
            "instability", in->time_s, in->voltage_V, in->stretch, in->strain, in->cycle, "", VSC_RUNAWAY_RATIO, "");
  } else if (in->occurred) {
    fprintf(out,
            "  %-26s at t = %.3f s, V = %.1f V, stretch = %.6f, strain = %.6f, in cycle %d\n"
            "  %-26s (fold of the equilibrium branch: pull-in; the run stopped there)\n",
            "instability", in->time_s, in->voltage_V, in->stretch, in->strain, in->cycle, "");
    if (isfinite(in->radius_m)) {
      fprintf(out, "  %-26s (critical mode largest at r = %.3f mm of the prestretched membrane)\n", "",
              1e3 * in->radius_m);
    }
  } else {
    fprintf(out, "  %-26s none\n", "instability");
  }
  const size_t ns = vsc_result_n_snap_throughs(res);
  if (!isnan(cfg->inertia.density_kg_per_m3)) {
    fprintf(out, "  %-26s %zu%s\n", "snap-throughs", ns, ns ? ":" : "");
    for (size_t i = 0; i < ns && i < 20; i++) {
      const vsc_snap_through *sn = vsc_result_snap_through(res, i);
      fprintf(out, "  %-26s %s at t = %.6f s, V = %.1f V, stretch = %.6f, in cycle %d\n", "",
              sn->direction == 0 ? "out of the lower branch's basin" : "back into it", sn->time_s, sn->voltage_V,
              sn->stretch, sn->cycle);
    }
    if (ns > 20) {
      fprintf(out, "  %-26s ... %zu more (run --json lists them all)\n", "", ns - 20);
    }
  }
  const vsc_stats *s = vsc_result_stats(res);
  fprintf(out, "  %-26s %ld steps, %ld rhs evals, %ld Jacobians, %ld root evals, %ld Newton iterations (%s)\n",
          "solver", s->steps, s->rhs_evals, s->jac_evals, s->root_evals, s->newton_iters,
          vsc_method_name(cfg->solver.method));
}

void cli_report_run(FILE *out, const char *config_path, const vsc_config *cfg, const vsc_result *res) {
  inputs(out, config_path, cfg);
  table(out, res);
  summary(out, cfg, res);
}
