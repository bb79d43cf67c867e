/* Heap configurations and struct layouts for language bindings.
 *
 * A binding (python/viscodea uses ctypes) cannot embed a vsc_config or read
 * a vsc_cycle without knowing their C layout, and both structs grow as the
 * library gains keys and metrics. These functions let it allocate the
 * configuration opaquely and find result fields by name, so that a field
 * appended in a later version breaks nothing and a field removed or
 * retyped is reported instead of read as garbage. */
#include <stddef.h>
#include <stdlib.h>
#include <string.h>

#include "viscodea/viscodea.h"

vsc_config *vsc_config_new(void) {
  vsc_config *cfg = malloc(sizeof *cfg);
  if (cfg != NULL) {
    vsc_config_init(cfg);
  }
  return cfg;
}

void vsc_config_free(vsc_config *cfg) { free(cfg); }

size_t vsc_config_sizeof(void) { return sizeof(vsc_config); }

typedef struct field_def {
  const char *type;
  const char *field;
  size_t offset;
  int kind;
  size_t size;
} field_def;

#define F(T, NAME, KIND) \
  { #T, #NAME, offsetof(T, NAME), KIND, sizeof(((T *)0)->NAME) }

/* The fields a binding reads or writes of the structs that are no schema
 * group (the groups' fields are the schema's, vsc_schema_field()). Add a
 * row with a new field. */
static const field_def field_table[] = {
    F(vsc_error, status, VSC_FIELD_INT), F(vsc_error, key, VSC_FIELD_CHARS), F(vsc_error, message, VSC_FIELD_CHARS),
    F(vsc_error, file, VSC_FIELD_CHARS), F(vsc_error, line, VSC_FIELD_INT),
    F(vsc_run_options, record_history, VSC_FIELD_INT), F(vsc_run_options, compute_steady, VSC_FIELD_INT),
    F(vsc_run_options, compute_energy, VSC_FIELD_INT), F(vsc_run_options, record_profiles, VSC_FIELD_INT),
    F(vsc_run_options, sample_times_s, VSC_FIELD_POINTER), F(vsc_run_options, n_sample_times, VSC_FIELD_SIZE),
    F(vsc_run_options, progress, VSC_FIELD_POINTER), F(vsc_run_options, user, VSC_FIELD_POINTER),
    F(vsc_sweep_options, jobs, VSC_FIELD_INT), F(vsc_sweep_options, compute_energy, VSC_FIELD_INT),
    F(vsc_response_options, jobs, VSC_FIELD_INT), F(vsc_response_options, qs_ratio, VSC_FIELD_DOUBLE),
    /* vsc_response_point is a schema group; these members are not its fields */
    F(vsc_response_point, n_multipliers, VSC_FIELD_INT), F(vsc_response_point, multiplier_re, VSC_FIELD_DOUBLE),
    F(vsc_response_point, multiplier_im, VSC_FIELD_DOUBLE), F(vsc_sweep_options, compute_stability, VSC_FIELD_INT),
    F(vsc_sweep_options, progress, VSC_FIELD_POINTER), F(vsc_sweep_options, user, VSC_FIELD_POINTER),
    F(vsc_profile, data, VSC_FIELD_POINTER), F(vsc_fit_params, max_iterations, VSC_FIELD_INT),
    F(vsc_fit_params, xtol, VSC_FIELD_DOUBLE), F(vsc_fit_params, gtol, VSC_FIELD_DOUBLE),
    F(vsc_fit_params, fd_step, VSC_FIELD_DOUBLE), F(vsc_fit_params, starts, VSC_FIELD_INT),
    F(vsc_fit_params, start_spread, VSC_FIELD_DOUBLE),
    F(vsc_fit_params, seed, VSC_FIELD_LONG), /* unsigned long: the size and alignment of long */
    F(vsc_fit_params, jobs, VSC_FIELD_INT), F(vsc_fit_progress, start, VSC_FIELD_INT),
    F(vsc_fit_progress, iteration, VSC_FIELD_INT), F(vsc_fit_progress, rms, VSC_FIELD_DOUBLE),
    F(vsc_fit_progress, n_params, VSC_FIELD_INT), F(vsc_fit_progress, values, VSC_FIELD_POINTER),
    F(vsc_fit_progress, keys, VSC_FIELD_POINTER), F(vsc_fit_report, n_params, VSC_FIELD_INT),
    F(vsc_fit_report, correlation, VSC_FIELD_DOUBLE), /* n_params x n_params of VSC_FIT_MAX_PARAMS^2 */
    F(vsc_fit_report, n_singular, VSC_FIELD_INT),
    F(vsc_fit_report, singular_value, VSC_FIELD_DOUBLE), /* n_singular of VSC_FIT_MAX_PARAMS */
    F(vsc_field_desc, name, VSC_FIELD_STRING), F(vsc_field_desc, column, VSC_FIELD_STRING),
    F(vsc_field_desc, member, VSC_FIELD_STRING), F(vsc_field_desc, offset, VSC_FIELD_SIZE),
    F(vsc_field_desc, kind, VSC_FIELD_INT), F(vsc_field_desc, size, VSC_FIELD_SIZE),
    F(vsc_field_desc, type, VSC_FIELD_INT), F(vsc_field_desc, unit, VSC_FIELD_STRING),
    F(vsc_field_desc, values, VSC_FIELD_STRING), F(vsc_field_desc, flags, VSC_FIELD_INT),
    F(vsc_field_desc, label, VSC_FIELD_STRING), F(vsc_field_desc, meaning, VSC_FIELD_STRING),
    F(vsc_field_desc, presence, VSC_FIELD_SIZE), F(vsc_group_desc, name, VSC_FIELD_STRING),
    F(vsc_group_desc, key, VSC_FIELD_STRING), F(vsc_group_desc, type, VSC_FIELD_STRING),
    F(vsc_group_desc, size, VSC_FIELD_SIZE), F(vsc_group_desc, n_fields, VSC_FIELD_INT),
    F(vsc_group_desc, meaning, VSC_FIELD_STRING), F(vsc_group_desc, command, VSC_FIELD_STRING),
    F(vsc_paper_options, progress, VSC_FIELD_POINTER), F(vsc_paper_options, user, VSC_FIELD_POINTER),
    F(vsc_paper_case, id, VSC_FIELD_STRING), F(vsc_paper_case, electrode, VSC_FIELD_STRING),
    F(vsc_paper_case, seed, VSC_FIELD_INT), F(vsc_paper_case, peak_V, VSC_FIELD_DOUBLE),
    F(vsc_paper_case, ramp_V_per_s, VSC_FIELD_DOUBLE), F(vsc_paper_case, circular, VSC_FIELD_INT),
    F(vsc_paper_figure, name, VSC_FIELD_STRING), F(vsc_paper_figure, title, VSC_FIELD_STRING),
    F(vsc_paper_figure, what, VSC_FIELD_STRING), F(vsc_paper_figure, kind, VSC_FIELD_INT),
    F(vsc_paper_figure, case_ids, VSC_FIELD_STRING), /* VSC_PAPER_FIG_MAX_CASES of them */
    F(vsc_paper_figure, cycles, VSC_FIELD_INT),      /* 4 of them */
    F(vsc_paper_grid, name, VSC_FIELD_STRING), F(vsc_paper_grid, what, VSC_FIELD_STRING),
    F(vsc_paper_grid, n_axes, VSC_FIELD_INT), F(vsc_paper_grid, keys, VSC_FIELD_STRING), /* 3 of them */
    F(vsc_paper_grid, counts, VSC_FIELD_INT),                                            /* 3 of them */
    F(vsc_paper_grid, values, VSC_FIELD_POINTER),                                        /* 3 of them: const double * */
};
#undef F
#define N_FIELDS (sizeof field_table / sizeof field_table[0])

typedef struct type_def {
  const char *type;
  size_t size;
} type_def;

static const type_def type_table[] = {
    {"vsc_config", sizeof(vsc_config)},
    {"vsc_error", sizeof(vsc_error)},
    {"vsc_run_options", sizeof(vsc_run_options)},
    {"vsc_sweep_options", sizeof(vsc_sweep_options)},
    {"vsc_field_desc", sizeof(vsc_field_desc)},
    {"vsc_group_desc", sizeof(vsc_group_desc)},
    {"vsc_response_options", sizeof(vsc_response_options)},
    {"vsc_fit_params", sizeof(vsc_fit_params)},
    {"vsc_fit_progress", sizeof(vsc_fit_progress)},
    {"vsc_fit_report", sizeof(vsc_fit_report)},
    {"vsc_ini_value", sizeof(vsc_ini_value)},
    {"vsc_paper_options", sizeof(vsc_paper_options)},
    {"vsc_paper_case", sizeof(vsc_paper_case)},
    {"vsc_paper_figure", sizeof(vsc_paper_figure)},
    {"vsc_paper_grid", sizeof(vsc_paper_grid)},
};
#define N_TYPES (sizeof type_table / sizeof type_table[0])

/* The schema group whose struct is type, or -1. */
static int schema_group(const char *type) {
  for (int g = 0; g < VSC_N_GROUPS; g++) {
    const vsc_group_desc *d = vsc_schema_group(g);
    if (d->type != NULL && strcmp(d->type, type) == 0) {
      return g;
    }
  }
  return -1;
}

size_t vsc_struct_size(const char *type) {
  if (type == NULL) {
    return 0;
  }
  for (size_t i = 0; i < N_TYPES; i++) {
    if (strcmp(type_table[i].type, type) == 0) {
      return type_table[i].size;
    }
  }
  const int g = schema_group(type);
  return g >= 0 ? vsc_schema_group(g)->size : 0;
}

static int layout(size_t off, int knd, size_t sz, size_t *offset, int *kind, size_t *size) {
  if (offset != NULL) {
    *offset = off;
  }
  if (kind != NULL) {
    *kind = knd;
  }
  if (size != NULL) {
    *size = sz;
  }
  return VSC_OK;
}

int vsc_struct_field(const char *type, const char *field, size_t *offset, int *kind, size_t *size) {
  if (type == NULL || field == NULL) {
    return VSC_EINVAL;
  }
  for (size_t i = 0; i < N_FIELDS; i++) {
    const field_def *f = &field_table[i];
    if (strcmp(f->type, type) == 0 && strcmp(f->field, field) == 0) {
      return layout(f->offset, f->kind, f->size, offset, kind, size);
    }
  }
  const int g = schema_group(type);
  for (int i = 0; g >= 0 && i < vsc_schema_n_fields(g); i++) {
    const vsc_field_desc *d = vsc_schema_field(g, i);
    if (d->member != NULL && strcmp(d->member, field) == 0) {
      return layout(d->offset, d->kind, d->size, offset, kind, size);
    }
  }
  return VSC_EINVAL;
}
