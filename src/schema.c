/* The result schema (include/viscodea/schema.h): the tables expanded into
 * field descriptions once, the sweep's row composed from the summary, the
 * instability and the last cycle, and the result accessors that read
 * results by the schema's names. */
#include <math.h>
#include <pthread.h>
#include <stddef.h>
#include <stdio.h>
#include <string.h>

#include "internal.h"
#include "result.h"
#include "viscodea/viscodea.h"

/* ---- the tables --------------------------------------------------------- */

/* A row's TYPE: its storage (vsc_field_kind) and how it is written. */
#define KIND_REAL VSC_FIELD_DOUBLE
#define KIND_INT VSC_FIELD_INT
#define KIND_LONG VSC_FIELD_LONG
#define KIND_BOOL VSC_FIELD_INT
#define KIND_ENUM VSC_FIELD_INT
#define KIND_STATUS VSC_FIELD_INT
#define KIND_TEXT VSC_FIELD_CHARS
#define KIND_TERMS VSC_FIELD_DOUBLE
#define TYPE_REAL VSC_TYPE_REAL
#define TYPE_INT VSC_TYPE_COUNT
#define TYPE_LONG VSC_TYPE_COUNT
#define TYPE_BOOL VSC_TYPE_BOOL
#define TYPE_ENUM VSC_TYPE_ENUM
#define TYPE_STATUS VSC_TYPE_STATUS
#define TYPE_TEXT VSC_TYPE_TEXT
#define TYPE_TERMS VSC_TYPE_TERMS
#define NO_PRESENCE ((size_t)-1)

/* A row of a table, one field. */
// clang-format off
#define ROW_(T, name, member, type, unit, values, flags, label, meaning)                                     \
  {name,  name VSC_UNIT_TOKEN_##unit, #member, offsetof(T, member), KIND_##type, sizeof(((T *)0)->member), \
   TYPE_##type, VSC_UNIT_TEXT_##unit, values, flags, label, meaning, NO_PRESENCE},
#define COL_(name, unit, flags, label, meaning)                                                              \
  {name, name VSC_UNIT_TOKEN_##unit, NULL, 0, VSC_FIELD_DOUBLE, sizeof(double), VSC_TYPE_REAL,              \
   VSC_UNIT_TEXT_##unit, NULL, flags, label, meaning, NO_PRESENCE},

static vsc_field_desc summary_fields[] = {VSC_SUMMARY_FIELDS(ROW_, vsc_summary)};
static vsc_field_desc cycle_fields[] = {VSC_CYCLE_FIELDS(ROW_, vsc_cycle)};
static vsc_field_desc instability_fields[] = {VSC_INSTABILITY_FIELDS(ROW_, vsc_instability)};
static vsc_field_desc steady_fields[] = {VSC_STEADY_FIELDS(ROW_, vsc_steady)};
static vsc_field_desc stats_fields[] = {VSC_STATS_FIELDS(ROW_, vsc_stats)};
static vsc_field_desc profile_fields[] = {VSC_PROFILE_FIELDS(ROW_, vsc_profile)};
static const vsc_field_desc sweep_own_fields[] = {VSC_SWEEP_FIELDS(ROW_, vsc_sweep_row)};
static vsc_field_desc curve_fields[] = {VSC_STABILITY_CURVE_FIELDS(ROW_, vsc_stability_curve)};
static vsc_field_desc point_fields[] = {VSC_STABILITY_POINT_FIELDS(ROW_, vsc_stability_point)};
static vsc_field_desc history_fields[] = {VSC_HISTORY_COLUMNS(COL_)};
static vsc_field_desc profile_column_fields[] = {VSC_PROFILE_COLUMNS(COL_)};
static vsc_field_desc snap_fields[] = {VSC_SNAP_THROUGH_FIELDS(ROW_, vsc_snap_through)};
static vsc_field_desc response_fields[] = {VSC_RESPONSE_FIELDS(ROW_, vsc_response_point)};
static vsc_field_desc paper_bisection_fields[] = {VSC_PAPER_BISECTION_FIELDS(ROW_, vsc_paper_bisection)};
static vsc_field_desc fit_fields[] = {VSC_FIT_FIELDS(ROW_, vsc_fit_summary)};
static vsc_field_desc fit_parameter_fields[] = {VSC_FIT_PARAMETER_FIELDS(ROW_, vsc_fit_parameter)};
static vsc_field_desc fit_direction_fields[] = {VSC_FIT_DIRECTION_FIELDS(ROW_, vsc_fit_direction)};
static vsc_field_desc fit_combination_fields[] = {VSC_FIT_COMBINATION_FIELDS(ROW_, vsc_fit_combination)};
static vsc_field_desc fit_dataset_fields[] = {VSC_FIT_DATASET_FIELDS(ROW_, vsc_fit_dataset_result)};
// clang-format on
#undef ROW_
#undef COL_

/* The sweep's row: status, the parts' VSC_FIELD_SWEEP fields, error. */
#define SWEEP_MAX_FIELDS 64
#define SWEEP_TEXT_MAX 256
static vsc_field_desc sweep_fields[SWEEP_MAX_FIELDS];
static char sweep_text[SWEEP_MAX_FIELDS][5][SWEEP_TEXT_MAX]; /* name, column, label, meaning, member */

typedef struct sweep_part {
  int group;
  const char *record; /* its member of vsc_sweep_row */
  size_t offset;      /* offsetof(vsc_sweep_row, record) */
  const char *prefix, *label, *meaning;
} sweep_part;

#define PART_(group, record, prefix, label, meaning) \
  { group, #record, offsetof(vsc_sweep_row, record), prefix, label, meaning }
static const sweep_part sweep_parts[] = {
    PART_(VSC_GROUP_SUMMARY, summary, "", "", ""),
    PART_(VSC_GROUP_INSTABILITY, instability, "instability_", "instability ", "of the instability: "),
    PART_(VSC_GROUP_CYCLE, last_cycle, "last_", "last-cycle ", "of the last completed cycle: "),
    PART_(VSC_GROUP_STABILITY_CURVE, stability_instantaneous, "instantaneous_", "instantaneous ",
          "quasi-static, dashpots frozen: "),
    PART_(VSC_GROUP_STABILITY_CURVE, stability_relaxed, "relaxed_", "relaxed ", "quasi-static, dashpots relaxed: "),
};
#undef PART_

#define N_(a) ((int)(sizeof a / sizeof a[0]))

typedef struct group_entry {
  vsc_group_desc desc;
  vsc_field_desc *fields;
} group_entry;

/* In vsc_group order. */
static group_entry groups[VSC_N_GROUPS] = {
    {{"summary", "", "vsc_summary", sizeof(vsc_summary), N_(summary_fields), "the run as a whole", "run"},
     summary_fields},
    {{"cycle", "cycles", "vsc_cycle", sizeof(vsc_cycle), N_(cycle_fields),
      "one completed voltage cycle; energies per unit reference (unstretched) volume of the electroded "
      "elastomer, balanced as electrical_work + mechanical_work = stored_energy_change + dissipation "
      "(docs/energy.md)",
      "run"},
     cycle_fields},
    {{"instability", "instability", "vsc_instability", sizeof(vsc_instability), N_(instability_fields),
      "where the run stopped at an instability; null when it ended without one", "run"},
     instability_fields},
    {{"steady", "steady", "vsc_steady", sizeof(vsc_steady), N_(steady_fields),
      "the periodic steady state (limit cycle) of the cycle map, computed directly; its values are null "
      "when it was not found",
      "run"},
     steady_fields},
    {{"stats", "stats", "vsc_stats", sizeof(vsc_stats), N_(stats_fields),
      "solver statistics summed over the run, the steady state included", "run"},
     stats_fields},
    {{"profile", NULL, "vsc_profile", sizeof(vsc_profile), N_(profile_fields),
      "one radial snapshot of the circular actuator: the leading columns of each row of `run --profiles`", NULL},
     profile_fields},
    {{"sweep", NULL, "vsc_sweep_row", sizeof(vsc_sweep_row), 0,
      "one case of `viscodea sweep`: its CSV row after the case number and the varied keys; the fields of "
      "the summary, the instability (prefix instability_), the last cycle (prefix last_) and, with "
      "--stability, the two quasi-static limits (prefixes instantaneous_, relaxed_) that the schema marks as "
      "sweep columns, between status and error",
      NULL},
     sweep_fields},
    {{"stability_curve", NULL, "vsc_stability_curve", sizeof(vsc_stability_curve), N_(curve_fields),
      "one quasi-static limit of `viscodea stability` and its fold", NULL},
     curve_fields},
    {{"stability_point", NULL, "vsc_stability_point", sizeof(vsc_stability_point), N_(point_fields),
      "one stretch of the stability curves: a row of `viscodea stability -o`", NULL},
     point_fields},
    {{"history", NULL, NULL, 0, N_(history_fields),
      "the columns of the time history (`run -o`), in this order; the resistance's only with "
      "circuit.resistance > 0",
      NULL},
     history_fields},
    {{"profile_column", NULL, NULL, 0, N_(profile_column_fields),
      "the columns of a radial profile (`run --profiles`), per element from the centre to the ring", NULL},
     profile_column_fields},
    {{"fit", "", "vsc_fit_summary", sizeof(vsc_fit_summary), N_(fit_fields),
      "a fit as a whole, for its best start (docs/fit.md)", "fit"},
     fit_fields},
    {{"fit_parameter", "parameters", "vsc_fit_parameter", sizeof(vsc_fit_parameter), N_(fit_parameter_fields),
      "one free parameter of a fit: its value, uncertainty and how well the data determine it", "fit"},
     fit_parameter_fields},
    {{"fit_direction", "identifiability.undetermined_directions", "vsc_fit_direction", sizeof(vsc_fit_direction),
      N_(fit_direction_fields),
      "a direction in the fitted parameters that the data do not determine (a singular vector of the scaled "
      "Jacobian)",
      "fit"},
     fit_direction_fields},
    {{"fit_combination", "identifiability.determined_combinations", "vsc_fit_combination", sizeof(vsc_fit_combination),
      N_(fit_combination_fields),
      "a combination of parameters that the data determine although its terms are not determined alone", "fit"},
     fit_combination_fields},
    {{"fit_dataset", "datasets", "vsc_fit_dataset_result", sizeof(vsc_fit_dataset_result), N_(fit_dataset_fields),
      "one dataset of a fit; its JSON object also names its file and overrides", "fit"},
     fit_dataset_fields},
    {{"snap_through", "snap_throughs", "vsc_snap_through", sizeof(vsc_snap_through), N_(snap_fields),
      "one snap-through of a run with [inertia]: the state crossing the boundary between the basins of the "
      "lower and the stiffened branch (docs/dynamics.md); run --json has the array only with inertia",
      "run"},
     snap_fields},
    {{"response", "frequencies", "vsc_response_point", sizeof(vsc_response_point), N_(response_fields),
      "one frequency of `viscodea response`: the periodic steady state of the drive's period (an object of "
      "its JSON's \"frequencies\", a row of its CSV; the EXTRA fields are diagnostics, the note in the JSON "
      "when the status is not ok, with the Floquet multipliers when not periodic)",
      "response"},
     response_fields},
    {{"paper_bisection", "bisections", "vsc_paper_bisection", sizeof(vsc_paper_bisection), N_(paper_bisection_fields),
      "one bisection of `viscodea paper`'s \"what it would take\" study: the hydrogel electrode's modulus or "
      "thickness at which the hydrogel case's steady max strain reaches a target (docs/paper.md)",
      "paper"},
     paper_bisection_fields},
};

static pthread_once_t schema_once = PTHREAD_ONCE_INIT;

/* A field of the sweep's row from field f of a part: prefixed names and
 * texts, its offset within the row, its presence there. */
static void sweep_field(int k, const sweep_part *p, const vsc_field_desc *f, size_t presence) {
  vsc_field_desc *d = &sweep_fields[k];
  *d = *f;
  snprintf(sweep_text[k][0], SWEEP_TEXT_MAX, "%s%s", p->prefix, f->name);
  snprintf(sweep_text[k][1], SWEEP_TEXT_MAX, "%s%s", p->prefix, f->column);
  snprintf(sweep_text[k][2], SWEEP_TEXT_MAX, "%s%s", p->label, f->label);
  snprintf(sweep_text[k][3], SWEEP_TEXT_MAX, "%s%s", p->meaning, f->meaning);
  snprintf(sweep_text[k][4], SWEEP_TEXT_MAX, "%s.%s", p->record, f->member);
  d->member = sweep_text[k][4];
  d->name = sweep_text[k][0];
  d->column = sweep_text[k][1];
  d->label = sweep_text[k][2];
  d->meaning = sweep_text[k][3];
  d->offset += p->offset;
  d->presence = presence == NO_PRESENCE ? NO_PRESENCE : presence + p->offset;
}

/* 1 when name is "prefix.SOMETHING". */
static int nested_in(const char *name, const char *prefix) {
  const size_t n = strlen(prefix);
  return strncmp(name, prefix, n) == 0 && name[n] == '.';
}

/* The fields a presence field p of e governs: those named "P.KEY" after its
 * name, or, when there are none, every field of the record. */
static void set_presence(group_entry *e, const vsc_field_desc *p) {
  int nested = 0;
  for (int j = 0; j < e->desc.n_fields; j++) {
    nested |= nested_in(e->fields[j].name, p->name);
  }
  for (int j = 0; j < e->desc.n_fields; j++) {
    if (!nested || nested_in(e->fields[j].name, p->name) || &e->fields[j] == p) {
      e->fields[j].presence = p->offset;
    }
  }
}

/* The names of the vsc_fit_determination values, '|'-separated. */
static char determination_names[256];

static void build(void) {
  /* a group with a presence field: the fields it governs depend on it */
  for (int g = 0; g < VSC_N_GROUPS; g++) {
    group_entry *e = &groups[g];
    for (int i = 0; e->fields != sweep_fields && i < e->desc.n_fields; i++) {
      if (e->fields[i].flags & VSC_FIELD_PRESENCE) {
        set_presence(e, &e->fields[i]);
      }
    }
  }
  size_t used = 0;
  for (int d = VSC_FIT_DETERMINED; d <= VSC_FIT_NO_ERRORS && used < sizeof determination_names; d++) {
    used += (size_t)snprintf(determination_names + used, sizeof determination_names - used, "%s%s", d ? "|" : "",
                             vsc_fit_determination_name((vsc_fit_determination)d));
  }
  for (int i = 0; i < N_(fit_parameter_fields); i++) {
    if (strcmp(fit_parameter_fields[i].name, "determination") == 0) {
      fit_parameter_fields[i].values = determination_names;
    }
  }
  int k = 0;
  sweep_fields[k++] = sweep_own_fields[0]; /* status */
  for (int p = 0; p < N_(sweep_parts); p++) {
    const group_entry *e = &groups[sweep_parts[p].group];
    for (int i = 0; i < e->desc.n_fields; i++) {
      const vsc_field_desc *f = &e->fields[i];
      if ((f->flags & VSC_FIELD_SWEEP) && k < SWEEP_MAX_FIELDS - 1) {
        sweep_field(k++, &sweep_parts[p], f, f->presence);
      }
    }
  }
  sweep_fields[k++] = sweep_own_fields[1]; /* error */
  groups[VSC_GROUP_SWEEP].desc.n_fields = k;
}

static const group_entry *entry(int group) {
  pthread_once(&schema_once, build);
  return (group >= 0 && group < VSC_N_GROUPS) ? &groups[group] : NULL;
}

static const struct {
  const char *name;
  int value;
} flag_names[] = {
    {"presence", VSC_FIELD_PRESENCE}, {"sweep", VSC_FIELD_SWEEP},           {"energy", VSC_FIELD_ENERGY},
    {"table", VSC_FIELD_TABLE},       {"per_branch", VSC_FIELD_PER_BRANCH}, {"stability", VSC_FIELD_STABILITY},
    {"extra", VSC_FIELD_EXTRA},
};

const char *vsc_schema_flag(int i, int *value) {
  if (i < 0 || (size_t)i >= sizeof flag_names / sizeof flag_names[0]) {
    return NULL;
  }
  if (value != NULL) {
    *value = flag_names[i].value;
  }
  return flag_names[i].name;
}

static const struct {
  const char *name;
  int value;
} type_names[] = {
    {"real", VSC_TYPE_REAL},     {"count", VSC_TYPE_COUNT}, {"bool", VSC_TYPE_BOOL},   {"enum", VSC_TYPE_ENUM},
    {"status", VSC_TYPE_STATUS}, {"text", VSC_TYPE_TEXT},   {"terms", VSC_TYPE_TERMS},
};

const char *vsc_schema_value_type(int i, int *value) {
  if (i < 0 || (size_t)i >= sizeof type_names / sizeof type_names[0]) {
    return NULL;
  }
  if (value != NULL) {
    *value = type_names[i].value;
  }
  return type_names[i].name;
}

const vsc_group_desc *vsc_schema_group(int group) {
  const group_entry *e = entry(group);
  return e ? &e->desc : NULL;
}

int vsc_schema_n_fields(int group) {
  const group_entry *e = entry(group);
  return e ? e->desc.n_fields : 0;
}

const vsc_field_desc *vsc_schema_field(int group, int i) {
  const group_entry *e = entry(group);
  return (e && i >= 0 && i < e->desc.n_fields) ? &e->fields[i] : NULL;
}

int vsc_schema_find(int group, const char *name) {
  const group_entry *e = entry(group);
  for (int pass = 0; e && name && pass < 2; pass++) {
    for (int i = 0; i < e->desc.n_fields; i++) {
      if (strcmp(pass == 0 ? e->fields[i].name : e->fields[i].column, name) == 0) {
        return i;
      }
    }
  }
  return -1;
}

int vsc_schema_match(int group, const char *column, char *key, size_t n) {
  const group_entry *e = entry(group);
  for (int i = 0; e && column && i < e->desc.n_fields; i++) {
    const vsc_field_desc *f = &e->fields[i];
    if (!(f->flags & VSC_FIELD_PER_BRANCH)) {
      if (strcmp(column, f->column) == 0) {
        if (key && n) {
          snprintf(key, n, "%s", f->name);
        }
        return i;
      }
      continue;
    }
    /* NAME_BRANCH + the unit's token */
    const size_t ln = strlen(f->name);
    const size_t lt = strlen(f->column) - ln;
    const size_t lc = strlen(column);
    if (lc > ln + 1 + lt && strncmp(column, f->name, ln) == 0 && column[ln] == '_' &&
        strcmp(column + lc - lt, f->column + ln) == 0) {
      if (key && n) {
        snprintf(key, n, "%.*s", (int)(lc - lt), column);
      }
      return i;
    }
  }
  return -1;
}

int vsc_schema_present(const vsc_field_desc *f, const void *record) {
  if (f == NULL || record == NULL) {
    return 0;
  }
  int v = 1;
  if (f->presence != NO_PRESENCE) {
    memcpy(&v, (const char *)record + f->presence, sizeof v);
  }
  return v != 0;
}

const char *vsc_schema_value_name(const vsc_field_desc *f, int v, char *buf, size_t n) {
  if (f != NULL && f->type == VSC_TYPE_STATUS) {
    return v == VSC_OK ? "ok" : (v == VSC_INSTABILITY ? "instability" : (v < 0 ? "error" : NULL));
  }
  if (f == NULL || f->type != VSC_TYPE_ENUM || f->values == NULL || v < 0 || buf == NULL || n == 0) {
    return NULL;
  }
  /* the v-th '|'-separated name */
  const char *p = f->values;
  for (int i = 0; i < v; i++) {
    p = strchr(p, '|');
    if (p == NULL) {
      return NULL;
    }
    p++;
  }
  const char *end = strchr(p, '|');
  const size_t len = end ? (size_t)(end - p) : strlen(p);
  if (len == 0) {
    return NULL;
  }
  snprintf(buf, n, "%.*s", (int)len, p);
  return buf;
}

double vsc_schema_number(const vsc_field_desc *f, const void *record) {
  if (!vsc_schema_present(f, record)) {
    return NAN;
  }
  const char *at = (const char *)record + f->offset;
  double d;
  int i;
  long l;
  switch (f->kind) {
  case VSC_FIELD_DOUBLE:
    memcpy(&d, at, sizeof d);
    return d;
  case VSC_FIELD_INT:
    memcpy(&i, at, sizeof i);
    return (double)i;
  case VSC_FIELD_LONG:
    memcpy(&l, at, sizeof l);
    return (double)l;
  default:
    return NAN;
  }
}

void vsc_schema_copy(int group, void *dst, const void *src) {
  for (int i = 0; i < vsc_schema_n_fields(group); i++) {
    const vsc_field_desc *f = vsc_schema_field(group, i);
    memcpy((char *)dst + f->offset, (const char *)src + f->offset, f->size);
  }
}

/* ---- results read by the schema -------------------------------------------- */

int vsc_result_summary(const vsc_result *res, vsc_summary *out) {
  if (out == NULL) {
    return VSC_EINVAL;
  }
  memset(out, 0, sizeof *out);
  const int n = vsc_result_n_cycles(res);
  const vsc_steady *st = vsc_result_steady(res);
  const int found = st != NULL && st->found;
  out->first_max_strain = vsc_result_first_max_strain(res);
  out->last_max_strain = vsc_result_last_max_strain(res);
  out->steady_max_strain = found ? st->max_strain : NAN;
  out->steady_residual_strain = found ? st->residual_strain : NAN;
  out->shift = vsc_result_shift(res);
  out->last_residual_strain = n > 0 ? vsc_result_cycle(res, n - 1)->residual_strain : NAN;
  out->n_cycles = n;
  out->status = (res && res->inst.occurred) ? VSC_INSTABILITY : VSC_OK;
  snprintf(out->version, sizeof out->version, "%s", vsc_version());
  out->period_s = res ? vsc_config_period_s(&res->cfg) : NAN;
  out->active_volume_m3 = res ? vsc_config_active_volume_m3(&res->cfg) : NAN;
  out->planned_cycles = res ? res->planned_cycles : 0;
  out->nominal_field_V_per_m = res ? res->max_supply_V / res->cfg.thickness_m : NAN;
  out->true_field_V_per_m = res ? res->max_true_field_V_per_m : NAN;
  return VSC_OK;
}

static size_t named_column(const char *(*name_of)(const vsc_result *, size_t), size_t cols, const vsc_result *res,
                           const char *column) {
  for (size_t c = 0; column != NULL && c < cols; c++) {
    const char *h = name_of(res, c);
    if (h != NULL && strcmp(h, column) == 0) {
      return c;
    }
  }
  return (size_t)-1;
}

size_t vsc_result_history_column(const vsc_result *res, const char *column) {
  return named_column(vsc_result_history_name, vsc_result_history_cols(res), res, column);
}

size_t vsc_result_profile_column(const vsc_result *res, const char *column) {
  return named_column(vsc_result_profile_name, vsc_result_profile_cols(res), res, column);
}
