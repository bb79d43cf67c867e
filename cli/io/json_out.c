/* JSON output: see json_out.h. */
#include "io/json_out.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"

int cli_json_add_number(cJSON *obj, const char *name, double v) {
  if (!isfinite(v)) {
    return cJSON_AddNullToObject(obj, name) ? 0 : -1;
  }
  char text[40];
  cli_format_double(text, sizeof text, v);
  return cJSON_AddRawToObject(obj, name, text) ? 0 : -1;
}

cJSON *cli_json_create_number(double v) {
  if (!isfinite(v)) {
    return cJSON_CreateNull();
  }
  char text[40];
  cli_format_double(text, sizeof text, v);
  return cJSON_CreateRaw(text);
}

/* A char array of size bytes, terminated within it, as a string. */
static int cli_json_add_chars(cJSON *obj, const char *name, const char *chars, size_t size) {
  char *text = malloc(size + 1);
  if (text == NULL) {
    return -1;
  }
  memcpy(text, chars, size);
  text[size] = '\0';
  const int ok = cJSON_AddStringToObject(obj, name, text) != NULL;
  free(text);
  return ok ? 0 : -1;
}

/* Field f of record under name (its name, or the part after the dot of a
 * nested one). */
static int add_named(cJSON *obj, const char *name, const vsc_field_desc *f, const void *record,
                     const char *const *terms, int n_terms) {
  const char *at = (const char *)record + f->offset;
  if (!vsc_schema_present(f, record)) {
    return cJSON_AddNullToObject(obj, name) ? 0 : -1;
  }
  int i = 0;
  if (f->kind == VSC_FIELD_INT) {
    memcpy(&i, at, sizeof i);
  }
  char buf[64];
  const char *vname = NULL;
  switch (f->type) {
  case VSC_TYPE_REAL:
    return cli_json_add_number(obj, name, vsc_schema_number(f, record));
  case VSC_TYPE_COUNT:
    /* exact in a double below 2^53 */
    return cJSON_AddNumberToObject(obj, name, vsc_schema_number(f, record)) ? 0 : -1;
  case VSC_TYPE_BOOL:
    return cJSON_AddBoolToObject(obj, name, i != 0) ? 0 : -1;
  case VSC_TYPE_ENUM:
  case VSC_TYPE_STATUS:
    vname = vsc_schema_value_name(f, i, buf, sizeof buf);
    return (vname ? cJSON_AddStringToObject(obj, name, vname) : cJSON_AddNullToObject(obj, name)) ? 0 : -1;
  case VSC_TYPE_TEXT:
    return cli_json_add_chars(obj, name, at, f->size);
  case VSC_TYPE_TERMS: {
    cJSON *o = cJSON_AddObjectToObject(obj, name);
    int ok = o != NULL;
    for (int j = 0; ok && j < n_terms && (size_t)(j + 1) * sizeof(double) <= f->size; j++) {
      double c = 0.0;
      memcpy(&c, at + (size_t)j * sizeof c, sizeof c);
      if (c != 0.0) {
        ok = cli_json_add_number(o, terms[j], c) == 0;
      }
    }
    return ok ? 0 : -1;
  }
  }
  return -1;
}

int cli_json_add_field(cJSON *obj, const vsc_field_desc *f, const void *record) {
  return add_named(obj, f->name, f, record, NULL, 0);
}

/* 1 when a field of group is named "NAME.KEY" after f's name. */
static int governs_nested(int group, const vsc_field_desc *f) {
  const size_t n = strlen(f->name);
  for (int i = 0; i < vsc_schema_n_fields(group); i++) {
    const char *name = vsc_schema_field(group, i)->name;
    if (strncmp(name, f->name, n) == 0 && name[n] == '.') {
      return 1;
    }
  }
  return 0;
}

int cli_json_add_fields_terms(cJSON *obj, int group, const void *record, const char *const *terms, int n_terms) {
  for (int i = 0; i < vsc_schema_n_fields(group); i++) {
    const vsc_field_desc *f = vsc_schema_field(group, i);
    if (f->flags & VSC_FIELD_PRESENCE) {
      /* a presence of its own nested fields: the object is null without it */
      if (governs_nested(group, f) && !vsc_schema_present(f, record) && !cJSON_AddNullToObject(obj, f->name)) {
        return -1;
      }
      continue;
    }
    cJSON *where = obj;
    const char *name = f->name;
    const char *dot = strchr(name, '.');
    if (dot != NULL) {
      char prefix[96];
      snprintf(prefix, sizeof prefix, "%.*s", (int)(dot - name), name);
      where = cJSON_GetObjectItemCaseSensitive(obj, prefix);
      if (where == NULL) {
        where = cJSON_AddObjectToObject(obj, prefix);
      } else if (cJSON_IsNull(where)) {
        continue; /* its presence is off: null */
      }
      if (where == NULL) {
        return -1;
      }
      name = dot + 1;
    }
    if (add_named(where, name, f, record, terms, n_terms) != 0) {
      return -1;
    }
  }
  return 0;
}

int cli_json_add_fields(cJSON *obj, int group, const void *record) {
  return cli_json_add_fields_terms(obj, group, record, NULL, 0);
}

int cli_json_add_record(cJSON *obj, const char *key, int group, const void *record) {
  if (record == NULL || !vsc_schema_present(vsc_schema_field(group, 0), record)) {
    return cJSON_AddNullToObject(obj, key) ? 0 : -1;
  }
  cJSON *o = cJSON_AddObjectToObject(obj, key);
  return o ? cli_json_add_fields(o, group, record) : -1;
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
    if (cfg->branch[b].kind == VSC_BRANCH_FINITE_LINEAR) {
      /* its keys: kind, mu (G), tau; no spring law */
      str(o, "kind", vsc_branch_kind_name(cfg->branch[b].kind), &ok);
      num(o, "mu", cfg->branch[b].spring.mu_Pa, &ok);
      num(o, "tau", cfg->branch[b].tau_s, &ok);
      continue;
    }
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

cJSON *cli_json_run(const vsc_config *cfg, const vsc_result *res) {
  cJSON *root = cJSON_CreateObject();
  cJSON *params = cli_json_parameters(cfg);
  if (root == NULL || params == NULL || !cJSON_AddItemToObject(root, "parameters", params)) {
    cJSON_Delete(params);
    cJSON_Delete(root);
    return NULL;
  }
  cJSON *arr = cJSON_AddArrayToObject(root, vsc_schema_group(VSC_GROUP_CYCLE)->key);
  int ok = arr != NULL;
  for (int i = 0; ok && i < vsc_result_n_cycles(res); i++) {
    cJSON *o = cJSON_CreateObject();
    if (o == NULL || !cJSON_AddItemToArray(arr, o)) {
      cJSON_Delete(o);
      ok = 0;
    } else {
      ok = cli_json_add_fields(o, VSC_GROUP_CYCLE, vsc_result_cycle(res, i)) == 0;
    }
  }
  vsc_summary sum;
  vsc_result_summary(res, &sum);
  ok = ok && cli_json_add_fields(root, VSC_GROUP_SUMMARY, &sum) == 0;
  ok = ok && cli_json_add_record(root, vsc_schema_group(VSC_GROUP_INSTABILITY)->key, VSC_GROUP_INSTABILITY,
                                 vsc_result_instability(res)) == 0;
  ok = ok && cli_json_add_record(root, vsc_schema_group(VSC_GROUP_STEADY)->key, VSC_GROUP_STEADY,
                                 vsc_result_steady(res)) == 0;
  ok = ok &&
       cli_json_add_record(root, vsc_schema_group(VSC_GROUP_STATS)->key, VSC_GROUP_STATS, vsc_result_stats(res)) == 0;
  if (ok && !isnan(cfg->inertia.density_kg_per_m3)) {
    /* the snap-throughs of a run with inertia (absent without it) */
    cJSON *snaps = cJSON_AddArrayToObject(root, vsc_schema_group(VSC_GROUP_SNAP_THROUGH)->key);
    ok = snaps != NULL;
    for (size_t i = 0; ok && i < vsc_result_n_snap_throughs(res); i++) {
      cJSON *o = cJSON_CreateObject();
      if (o == NULL || !cJSON_AddItemToArray(snaps, o)) {
        cJSON_Delete(o);
        ok = 0;
      } else {
        ok = cli_json_add_fields(o, VSC_GROUP_SNAP_THROUGH, vsc_result_snap_through(res, i)) == 0;
      }
    }
  }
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
