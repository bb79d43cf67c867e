/* JSON output: see json_out.h. */
#include "json_out.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

int cli_json_add_number(cJSON *obj, const char *name, double v) {
  if (!isfinite(v)) {
    return cJSON_AddNullToObject(obj, name) ? 0 : -1;
  }
  char text[40];
  for (int digits = 15; digits <= 17; digits++) {
    snprintf(text, sizeof text, "%.*g", digits, v);
    if (strtod(text, NULL) == v) {
      break;
    }
  }
  return cJSON_AddRawToObject(obj, name, text) ? 0 : -1;
}

/* The helpers below only lower *ok, so that a whole object can be built
 * and checked once: cJSON's adders accept a NULL parent and return NULL. */
static void num(cJSON *obj, const char *name, double v, int *ok) {
  if (cli_json_add_number(obj, name, v) != 0) {
    *ok = 0;
  }
}

/* Counts and other integers: exact in a double below 2^53. */
static void integer(cJSON *obj, const char *name, double v, int *ok) {
  if (cJSON_AddNumberToObject(obj, name, v) == NULL) {
    *ok = 0;
  }
}

static void str(cJSON *obj, const char *name, const char *v, int *ok) {
  if (cJSON_AddStringToObject(obj, name, v) == NULL) {
    *ok = 0;
  }
}

static cJSON *child(cJSON *obj, const char *name, int *ok) {
  cJSON *c = cJSON_AddObjectToObject(obj, name);
  if (c == NULL) {
    *ok = 0;
  }
  return c;
}

/* The spring's model and the keys of its law (vsc_spring_key). */
static void spring(cJSON *o, const vsc_spring *s, int *ok) {
  str(o, "model", vsc_spring_model_name(s->model), ok);
  const char *key = NULL;
  double v = 0.0;
  for (int i = 0; vsc_spring_key(s, i, &key, &v, NULL) == VSC_OK; i++) {
    num(o, key, v, ok);
  }
}

/* The keys the waveform uses (the others are ignored by the library). */
static void voltage_keys(cJSON *o, const vsc_voltage_params *v, int *ok) {
  switch (v->waveform) {
  case VSC_WAVE_TRIANGLE:
    num(o, "peak", v->peak_V, ok);
    num(o, "ramp", v->ramp_V_per_s, ok);
    integer(o, "cycles", v->cycles, ok);
    break;
  case VSC_WAVE_SINE:
    if (!isnan(v->amplitude_V) || !isnan(v->offset_V)) {
      /* the bias-plus-signal form */
      num(o, "offset", isnan(v->offset_V) ? 0.0 : v->offset_V, ok);
      num(o, "amplitude", v->amplitude_V, ok);
      num(o, "frequency", v->frequency_Hz, ok);
      integer(o, "cycles", v->cycles, ok);
      break;
    }
    num(o, "peak", v->peak_V, ok);
    num(o, "frequency", v->frequency_Hz, ok);
    if (cJSON_AddBoolToObject(o, "bipolar", v->bipolar != 0) == NULL) {
      *ok = 0;
    }
    integer(o, "cycles", v->cycles, ok);
    break;
  case VSC_WAVE_TRAPEZOID:
    num(o, "peak", v->peak_V, ok);
    num(o, "ramp", v->ramp_V_per_s, ok);
    num(o, "hold_high", v->hold_high_s, ok);
    num(o, "hold_low", v->hold_low_s, ok);
    integer(o, "cycles", v->cycles, ok);
    break;
  case VSC_WAVE_STEP:
    num(o, "peak", v->peak_V, ok);
    num(o, "rise", v->rise_s, ok);
    num(o, "hold", v->hold_s, ok);
    break;
  case VSC_WAVE_CSV:
    str(o, "file", v->file, ok);
    num(o, "period", v->period_s, ok);
    break;
  }
}

cJSON *cli_json_parameters(const vsc_config *cfg) {
  int ok = 1;
  cJSON *p = cJSON_CreateObject();
  cJSON *o = child(p, "elastomer", &ok);
  num(o, "thickness", cfg->thickness_m, &ok);
  num(o, "prestretch", cfg->prestretch, &ok);
  if (isnan(cfg->relative_permittivity)) {
    num(o, "permittivity", cfg->permittivity_F_per_m, &ok);
  } else {
    num(o, "relative_permittivity", cfg->relative_permittivity, &ok);
  }
  spring(child(p, "equilibrium", &ok), &cfg->equilibrium, &ok);
  for (int b = 0; b < cfg->n_branches; b++) {
    char name[VSC_NAME_MAX + 8];
    snprintf(name, sizeof name, "branch.%s", cfg->branch[b].name);
    o = child(p, name, &ok);
    spring(o, &cfg->branch[b].spring, &ok);
    if (isnan(cfg->branch[b].viscosity_Pa_s) || cfg->branch[b].viscosity_Pa_s == 0.0) {
      num(o, "tau", cfg->branch[b].tau_s, &ok);
    } else {
      num(o, "viscosity", cfg->branch[b].viscosity_Pa_s, &ok);
    }
  }
  o = child(p, "electrode", &ok);
  num(o, "thickness", cfg->electrode_thickness_m, &ok);
  spring(o, &cfg->electrode, &ok);
  if (!isnan(cfg->electrode_density_kg_per_m3)) {
    num(o, "density", cfg->electrode_density_kg_per_m3, &ok);
  }
  o = child(p, "voltage", &ok);
  str(o, "waveform", vsc_waveform_name(cfg->voltage.waveform), &ok);
  voltage_keys(o, &cfg->voltage, &ok);
  o = child(p, "solver", &ok);
  str(o, "method", vsc_method_name(cfg->solver.method), &ok);
  num(o, "rtol", cfg->solver.rtol, &ok);
  num(o, "atol", cfg->solver.atol, &ok);
  integer(o, "max_steps", (double)cfg->solver.max_steps, &ok);
  integer(o, "samples_per_segment", cfg->solver.samples_per_segment, &ok);
  o = child(p, "geometry", &ok);
  str(o, "shape", vsc_shape_name(cfg->geometry.shape), &ok);
  num(o, "electrode_radius", cfg->geometry.electrode_radius_m, &ok);
  num(o, "ring_radius", cfg->geometry.ring_radius_m, &ok);
  integer(o, "elements", cfg->geometry.elements, &ok);
  o = child(p, "circuit", &ok);
  num(o, "resistance", cfg->circuit.resistance_ohm, &ok);
  if (!isnan(cfg->inertia.density_kg_per_m3)) {
    /* only with inertia: without it the object is as it always was */
    o = child(p, "inertia", &ok);
    num(o, "density", cfg->inertia.density_kg_per_m3, &ok);
  }
  if (!ok) {
    cJSON_Delete(p);
    return NULL;
  }
  return p;
}

static void cycles(cJSON *root, const vsc_result *res, int *ok) {
  cJSON *arr = cJSON_AddArrayToObject(root, "cycles");
  if (arr == NULL) {
    *ok = 0;
    return;
  }
  for (int i = 0; i < vsc_result_n_cycles(res) && *ok; i++) {
    const vsc_cycle *c = vsc_result_cycle(res, i);
    cJSON *o = cJSON_CreateObject();
    if (o == NULL || !cJSON_AddItemToArray(arr, o)) {
      cJSON_Delete(o);
      *ok = 0;
      return;
    }
    integer(o, "cycle", c->cycle, ok);
    num(o, "max_strain", c->max_strain, ok);
    num(o, "time_of_max", c->time_of_max_s, ok);
    num(o, "residual_strain", c->residual_strain, ok);
    /* energies per cycle, J per m^3 of reference elastomer */
    num(o, "electrical_work", c->electrical_work_J_per_m3, ok);
    num(o, "dissipation", c->dissipation_J_per_m3, ok);
    num(o, "mechanical_work", c->mechanical_work_J_per_m3, ok);
    num(o, "stored_energy_change", c->stored_energy_change_J_per_m3, ok);
    num(o, "resistor_heat", c->resistor_heat_J_per_m3, ok);
    num(o, "film_peak_voltage", c->film_peak_V, ok);
  }
}

static void instability(cJSON *root, const vsc_result *res, int *ok) {
  const vsc_instability *in = vsc_result_instability(res);
  if (in == NULL || !in->occurred) {
    if (cJSON_AddNullToObject(root, "instability") == NULL) {
      *ok = 0;
    }
    return;
  }
  cJSON *o = child(root, "instability", ok);
  num(o, "time", in->time_s, ok);
  num(o, "voltage", in->voltage_V, ok);
  num(o, "stretch", in->stretch, ok);
  integer(o, "cycle", in->cycle, ok);
  num(o, "strain", in->strain, ok);
  str(o, "kind",
      in->kind == VSC_INSTAB_WRINKLING ? "wrinkling" : in->kind == VSC_INSTAB_RUNAWAY ? "runaway" : "pull-in", ok);
  /* shape = circular: where (prestretched-frame and current radius, m) */
  num(o, "radius_m", in->radius_m, ok);
  num(o, "deformed_radius_m", in->deformed_radius_m, ok);
  if (in->kind == VSC_INSTAB_WRINKLING) {
    str(o, "direction", in->direction == 1 ? "radial" : "hoop", ok);
  }
}

/* The snap-throughs of a run with inertia (absent without it). */
static void snap_throughs(cJSON *root, const vsc_config *cfg, const vsc_result *res, int *ok) {
  if (isnan(cfg->inertia.density_kg_per_m3)) {
    return;
  }
  cJSON *arr = cJSON_AddArrayToObject(root, "snap_throughs");
  if (arr == NULL) {
    *ok = 0;
    return;
  }
  for (size_t i = 0; i < vsc_result_n_snap_throughs(res) && *ok; i++) {
    const vsc_snap_through *s = vsc_result_snap_through(res, i);
    cJSON *o = cJSON_CreateObject();
    if (o == NULL || !cJSON_AddItemToArray(arr, o)) {
      cJSON_Delete(o);
      *ok = 0;
      return;
    }
    num(o, "time", s->time_s, ok);
    num(o, "voltage", s->voltage_V, ok);
    integer(o, "cycle", s->cycle, ok);
    num(o, "stretch", s->stretch, ok);
    num(o, "strain", s->strain, ok);
    str(o, "direction", s->direction > 0 ? "out" : "back", ok);
  }
}

cJSON *cli_json_run(const vsc_config *cfg, const vsc_result *res, int status) {
  int ok = 1;
  cJSON *root = cJSON_CreateObject();
  cJSON *params = cli_json_parameters(cfg);
  if (root == NULL || params == NULL || !cJSON_AddItemToObject(root, "parameters", params)) {
    cJSON_Delete(params);
    cJSON_Delete(root);
    return NULL;
  }
  cycles(root, res, &ok);
  const vsc_steady *st = vsc_result_steady(res);
  const int n = vsc_result_n_cycles(res);
  num(root, "first_max_strain", vsc_result_first_max_strain(res), &ok);
  num(root, "last_max_strain", vsc_result_last_max_strain(res), &ok);
  num(root, "steady_max_strain", st->found ? st->max_strain : NAN, &ok);
  num(root, "steady_residual_strain", st->found ? st->residual_strain : NAN, &ok);
  num(root, "shift", vsc_result_shift(res), &ok);
  instability(root, res, &ok);
  snap_throughs(root, cfg, res, &ok);
  num(root, "last_residual_strain", n > 0 ? vsc_result_cycle(res, n - 1)->residual_strain : NAN, &ok);
  cJSON *o = child(root, "steady", &ok);
  if (cJSON_AddBoolToObject(o, "found", st->found != 0) == NULL) {
    ok = 0;
  }
  integer(o, "iterations", st->iterations, &ok);
  /* Without an iteration there is no residual, only the field's zero. */
  num(o, "map_residual", (st->found || st->iterations > 0) ? st->map_residual : NAN, &ok);
  num(o, "time_of_max", st->found ? st->time_of_max_s : NAN, &ok);
  str(o, "note", st->note, &ok);
  /* heat per limit cycle, J per m^3 of reference elastomer */
  num(o, "dissipation", st->found ? st->dissipation_J_per_m3 : NAN, &ok);
  num(o, "electrical_work", st->found ? st->electrical_work_J_per_m3 : NAN, &ok);
  num(o, "resistor_heat", st->found ? st->resistor_heat_J_per_m3 : NAN, &ok);
  num(o, "film_peak_voltage", st->found ? st->film_peak_V : NAN, &ok);
  const vsc_stats *s = vsc_result_stats(res);
  o = child(root, "stats", &ok);
  integer(o, "steps", (double)s->steps, &ok);
  integer(o, "rhs_evals", (double)s->rhs_evals, &ok);
  integer(o, "jac_evals", (double)s->jac_evals, &ok);
  integer(o, "root_evals", (double)s->root_evals, &ok);
  integer(o, "newton_iters", (double)s->newton_iters, &ok);
  str(root, "version", vsc_version(), &ok);
  str(root, "status", status == VSC_INSTABILITY ? "instability" : "ok", &ok);
  num(root, "period_s", vsc_config_period_s(cfg), &ok);
  /* multiply the J/m^3 energies by it for joules (null without
   * geometry.electrode_radius) */
  num(root, "active_volume_m3", vsc_config_active_volume_m3(cfg), &ok);
  if (!ok) {
    cJSON_Delete(root);
    return NULL;
  }
  return root;
}

int cli_json_print(FILE *out, const cJSON *obj) {
  char *text = cJSON_Print(obj);
  if (text == NULL) {
    return -1;
  }
  fputs(text, out);
  fputc('\n', out);
  cJSON_free(text);
  return 0;
}
