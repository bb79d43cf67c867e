/* The result schema (include/viscodea/schema.h) against the structs and the
 * results it describes: every member of every group's struct is a field
 * (a member added to a struct without a row shows as an uncovered gap),
 * offsets and sizes are the compiler's (offsetof written out here), the
 * columns a result names are the schema's, names and columns are unique,
 * the rule "column = name + unit token" holds, values that do not exist
 * are NaN, and the version macros agree with the library. */
#include <math.h>
#include <stddef.h>
#include <stdlib.h>
#include <string.h>

#include "viscodea/viscodea.h"
#include "vtest.h"

/* Members a group's struct holds that are not outputs, by design. */
static int exempt(const char *type, size_t offset) {
  return (strcmp(type, "vsc_profile") == 0 && offset == offsetof(vsc_profile, data)) || /* the rows' pointer */
         /* the Floquet multipliers: arrays, written by `response --json` as [re, im] pairs when not periodic */
         (strcmp(type, "vsc_response_point") == 0 && offset == offsetof(vsc_response_point, n_multipliers));
}

/* Names that carry their unit, as an issue fixed them (issue 12: the phases
 * of `viscodea response` are h1_phase_deg, h2_phase_deg), their column the
 * name itself. */
static int named_unit(const vsc_field_desc *f) {
  return strcmp(f->name, "h1_phase_deg") == 0 || strcmp(f->name, "h2_phase_deg") == 0;
}

static int by_offset(const void *a, const void *b) {
  const vsc_field_desc *x = *(const vsc_field_desc *const *)a, *y = *(const vsc_field_desc *const *)b;
  return x->offset < y->offset ? -1 : x->offset > y->offset;
}

/* The fields tile the struct: no overlap, and no gap an 8-byte member
 * could sit in, up to its end. */
static void test_coverage(void) {
  for (int g = 0; g < VSC_N_GROUPS; g++) {
    const vsc_group_desc *d = vsc_schema_group(g);
    CHECK(d != NULL && vsc_schema_n_fields(g) == d->n_fields && d->n_fields > 0);
    if (d->type == NULL || g == VSC_GROUP_SWEEP) {
      continue; /* columns; the sweep's row is composed of other groups (below) */
    }
    CHECK(vsc_struct_size(d->type) == d->size);
    const vsc_field_desc *f[64];
    const int n = d->n_fields;
    for (int i = 0; i < n; i++) {
      f[i] = vsc_schema_field(g, i);
    }
    qsort(f, (size_t)n, sizeof f[0], by_offset);
    size_t end = 0;
    for (int i = 0; i < n; i++) {
      if (f[i]->offset >= end + 8 && !exempt(d->type, end + (8 - end % 8) % 8)) {
        fprintf(stderr, "%s: bytes %zu..%zu hold no field of the schema\n", d->type, end, f[i]->offset);
        CHECK(0);
      }
      CHECK(f[i]->offset >= end); /* no overlap */
      end = f[i]->offset + f[i]->size;
    }
    CHECK(d->size - end < 8 || exempt(d->type, end + (8 - end % 8) % 8));
  }
}

/* Offsets and storage against the compiler, and vsc_struct_field by member. */
static void test_layout(void) {
  const struct {
    int group;
    const char *name;
    size_t offset, size;
    int kind, type;
  } want[] = {
      {VSC_GROUP_CYCLE, "film_peak_voltage", offsetof(vsc_cycle, film_peak_V), sizeof(double), VSC_FIELD_DOUBLE,
       VSC_TYPE_REAL},
      {VSC_GROUP_CYCLE, "cycle", offsetof(vsc_cycle, cycle), sizeof(int), VSC_FIELD_INT, VSC_TYPE_COUNT},
      {VSC_GROUP_STEADY, "note", offsetof(vsc_steady, note), sizeof(((vsc_steady *)0)->note), VSC_FIELD_CHARS,
       VSC_TYPE_TEXT},
      {VSC_GROUP_STEADY, "found", offsetof(vsc_steady, found), sizeof(int), VSC_FIELD_INT, VSC_TYPE_BOOL},
      {VSC_GROUP_STATS, "steps", offsetof(vsc_stats, steps), sizeof(long), VSC_FIELD_LONG, VSC_TYPE_COUNT},
      {VSC_GROUP_INSTABILITY, "radius", offsetof(vsc_instability, radius_m), sizeof(double), VSC_FIELD_DOUBLE,
       VSC_TYPE_REAL},
      {VSC_GROUP_INSTABILITY, "kind", offsetof(vsc_instability, kind), sizeof(int), VSC_FIELD_INT, VSC_TYPE_ENUM},
      {VSC_GROUP_SUMMARY, "period", offsetof(vsc_summary, period_s), sizeof(double), VSC_FIELD_DOUBLE, VSC_TYPE_REAL},
      {VSC_GROUP_SUMMARY, "status", offsetof(vsc_summary, status), sizeof(int), VSC_FIELD_INT, VSC_TYPE_STATUS},
      {VSC_GROUP_SWEEP, "instability_voltage", offsetof(vsc_sweep_row, instability.voltage_V), sizeof(double),
       VSC_FIELD_DOUBLE, VSC_TYPE_REAL},
      {VSC_GROUP_SWEEP, "last_dissipation", offsetof(vsc_sweep_row, last_cycle.dissipation_J_per_m3), sizeof(double),
       VSC_FIELD_DOUBLE, VSC_TYPE_REAL},
      {VSC_GROUP_SWEEP, "error", offsetof(vsc_sweep_row, error), VSC_SWEEP_ERROR_MAX, VSC_FIELD_CHARS, VSC_TYPE_TEXT},
      {VSC_GROUP_STABILITY_POINT, "voltage_relaxed", offsetof(vsc_stability_point, voltage_relaxed_V), sizeof(double),
       VSC_FIELD_DOUBLE, VSC_TYPE_REAL},
  };
  for (size_t k = 0; k < sizeof want / sizeof want[0]; k++) {
    const int i = vsc_schema_find(want[k].group, want[k].name);
    CHECK(i >= 0);
    const vsc_field_desc *f = vsc_schema_field(want[k].group, i);
    if (f == NULL) {
      continue;
    }
    CHECK(f->offset == want[k].offset && f->size == want[k].size);
    CHECK(f->kind == want[k].kind && f->type == want[k].type);
    size_t off = 0, size = 0;
    int kind = -1;
    CHECK(vsc_struct_field(vsc_schema_group(want[k].group)->type, f->member, &off, &kind, &size) == VSC_OK);
    CHECK(off == f->offset && kind == f->kind && size == f->size);
  }
  /* the layout of the description itself, for a binding */
  size_t off = 0;
  int kind = -1;
  CHECK(vsc_struct_field("vsc_field_desc", "offset", &off, &kind, NULL) == VSC_OK);
  CHECK(off == offsetof(vsc_field_desc, offset) && kind == VSC_FIELD_SIZE);
  CHECK(vsc_struct_field("vsc_field_desc", "name", &off, &kind, NULL) == VSC_OK);
  CHECK(off == offsetof(vsc_field_desc, name) && kind == VSC_FIELD_STRING);
  CHECK(vsc_struct_size("vsc_field_desc") == sizeof(vsc_field_desc));
  CHECK(vsc_struct_field("vsc_cycle", "no_such_member", NULL, NULL, NULL) == VSC_EINVAL);
  CHECK(vsc_schema_group(VSC_N_GROUPS) == NULL && vsc_schema_field(VSC_GROUP_CYCLE, 99) == NULL);
  CHECK(vsc_schema_find(VSC_GROUP_CYCLE, "time_of_max_s") == vsc_schema_find(VSC_GROUP_CYCLE, "time_of_max"));
}

/* Names and columns unique per group; column = name + the unit's token. */
static void test_names(void) {
  static const struct {
    const char *unit, *token;
  } tokens[] = {{"", ""},           {"s", "_s"},     {"V", "_V"},         {"m", "_m"},
                {"m^3", "_m3"},     {"Pa", "_Pa"},   {"C", "_C"},         {"J/m^3", "_J_per_m3"},
                {"Hz", "_Hz"},      {"deg", "_deg"}, {"V/m", "_V_per_m"}, {"1/s", "_per_s"},
                {"m/s", "_m_per_s"}};
  for (int g = 0; g < VSC_N_GROUPS; g++) {
    const int n = vsc_schema_n_fields(g);
    for (int i = 0; i < n; i++) {
      const vsc_field_desc *f = vsc_schema_field(g, i);
      const char *token = NULL;
      for (size_t k = 0; k < sizeof tokens / sizeof tokens[0]; k++) {
        token = strcmp(f->unit, tokens[k].unit) == 0 ? tokens[k].token : token;
      }
      CHECK(token != NULL);
      char col[256];
      snprintf(col, sizeof col, "%s%s", f->name, token && !named_unit(f) ? token : named_unit(f) ? "" : "?");
      CHECK(strcmp(col, f->column) == 0);
      /* no unit in a name: the rule's other half */
      for (size_t k = 1; k < sizeof tokens / sizeof tokens[0] && !named_unit(f); k++) {
        const size_t ln = strlen(f->name), lt = strlen(tokens[k].token);
        CHECK(!(ln > lt && strcmp(f->name + ln - lt, tokens[k].token) == 0));
      }
      CHECK(f->label != NULL && f->label[0] && f->meaning != NULL && f->meaning[0]);
      for (int j = 0; j < i; j++) {
        CHECK(strcmp(f->name, vsc_schema_field(g, j)->name) != 0);
        CHECK(strcmp(f->column, vsc_schema_field(g, j)->column) != 0);
      }
    }
  }
  const int k = vsc_schema_find(VSC_GROUP_INSTABILITY, "kind");
  const vsc_field_desc *kind = vsc_schema_field(VSC_GROUP_INSTABILITY, k);
  char buf[32];
  CHECK(vsc_schema_value_name(kind, VSC_INSTAB_NONE, buf, sizeof buf) == NULL);
  CHECK(strcmp(vsc_schema_value_name(kind, VSC_INSTAB_PULL_IN, buf, sizeof buf), "pull-in") == 0);
  CHECK(strcmp(vsc_schema_value_name(kind, VSC_INSTAB_WRINKLING, buf, sizeof buf), "wrinkling") == 0);
  CHECK(strcmp(vsc_schema_value_name(kind, VSC_INSTAB_RUNAWAY, buf, sizeof buf), "runaway") == 0);
  CHECK(vsc_schema_value_name(kind, 4, buf, sizeof buf) == NULL);
  const vsc_field_desc *st = vsc_schema_field(VSC_GROUP_SUMMARY, vsc_schema_find(VSC_GROUP_SUMMARY, "status"));
  CHECK(strcmp(vsc_schema_value_name(st, VSC_OK, NULL, 0), "ok") == 0);
  CHECK(strcmp(vsc_schema_value_name(st, VSC_INSTABILITY, NULL, 0), "instability") == 0);
  CHECK(strcmp(vsc_schema_value_name(st, VSC_EINVAL, NULL, 0), "error") == 0);
}

/* The sweep's row: status, the sweep fields of summary, instability (the
 * occurred int its presence), last cycle and the two quasi-static limits,
 * error. */
static void test_sweep_group(void) {
  static const char *const columns[] = {"status",
                                        "first_max_strain",
                                        "last_max_strain",
                                        "steady_max_strain",
                                        "steady_residual_strain",
                                        "shift",
                                        "instability_time_s",
                                        "instability_voltage_V",
                                        "instability_cycle",
                                        "last_electrical_work_J_per_m3",
                                        "last_dissipation_J_per_m3",
                                        "last_mechanical_work_J_per_m3",
                                        "last_stored_energy_change_J_per_m3",
                                        "last_resistor_heat_J_per_m3",
                                        "instantaneous_critical_voltage_V",
                                        "instantaneous_critical_strain",
                                        "relaxed_critical_voltage_V",
                                        "relaxed_critical_strain",
                                        "error"};
  const int n = (int)(sizeof columns / sizeof columns[0]);
  CHECK(vsc_schema_n_fields(VSC_GROUP_SWEEP) == n);
  for (int i = 0; i < n && i < vsc_schema_n_fields(VSC_GROUP_SWEEP); i++) {
    CHECK(strcmp(vsc_schema_field(VSC_GROUP_SWEEP, i)->column, columns[i]) == 0);
  }
  vsc_sweep_row row;
  memset(&row, 0, sizeof row);
  row.instability.cycle = 3;
  const vsc_field_desc *cyc = vsc_schema_field(VSC_GROUP_SWEEP, 8);
  CHECK(!vsc_schema_present(cyc, &row) && isnan(vsc_schema_number(cyc, &row)));
  row.instability.occurred = 1;
  CHECK(vsc_schema_present(cyc, &row) && vsc_schema_number(cyc, &row) == 3.0);
  CHECK(vsc_schema_present(vsc_schema_field(VSC_GROUP_SWEEP, 1), &row));
}

/* Every column a result names is the schema's: a homogeneous run with two
 * branches and a resistance, a circular run with its profiles. */
static void test_result_columns(void) {
  vsc_config c;
  vsc_config_init_seed(&c, VSC_SEED_CARBON_GREASE);
  c.voltage.cycles = 1;
  c.n_branches = 2;
  c.branch[1] = c.branch[0];
  snprintf(c.branch[1].name, sizeof c.branch[1].name, "slow");
  c.branch[1].tau_s = 4000.0;
  c.circuit.resistance_ohm = 1e9;
  c.geometry.electrode_radius_m = 0.01;
  vsc_result *r = NULL;
  vsc_error err;
  CHECK(vsc_run(&c, NULL, &r, &err) == VSC_OK);
  const char *const keys[] = {"time",    "voltage",      "stretch",      "xi_beta",
                              "xi_slow", "areal_strain", "film_voltage", "charge"};
  CHECK(vsc_result_history_cols(r) == sizeof keys / sizeof keys[0]);
  for (size_t j = 0; j < vsc_result_history_cols(r); j++) {
    char key[64] = "";
    const int i = vsc_schema_match(VSC_GROUP_HISTORY, vsc_result_history_name(r, j), key, sizeof key);
    CHECK(i >= 0 && strcmp(key, keys[j]) == 0);
    CHECK(vsc_result_history_column(r, vsc_result_history_name(r, j)) == j);
  }
  CHECK(vsc_result_history_column(r, "no_such_column") == (size_t)-1);
  /* the summary from the accessors; the steady state found */
  vsc_summary s;
  CHECK(vsc_result_summary(r, &s) == VSC_OK);
  CHECK(s.first_max_strain == vsc_result_first_max_strain(r) && s.shift == vsc_result_shift(r));
  CHECK(s.n_cycles == 1 && s.status == VSC_OK && strcmp(s.version, vsc_version()) == 0);
  CHECK(s.period_s == vsc_config_period_s(&c) && s.active_volume_m3 == vsc_config_active_volume_m3(&c));
  CHECK(s.steady_max_strain == vsc_result_steady(r)->max_strain);
  vsc_result_free(r);

  /* not computed: the steady state's values do not exist (NaN), nor its
   * map residual (the root finder never ran) */
  vsc_run_options o;
  vsc_run_options_default(&o);
  o.compute_steady = 0;
  c.circuit.resistance_ohm = 0.0;
  CHECK(vsc_run(&c, &o, &r, &err) == VSC_OK);
  const vsc_steady *st = vsc_result_steady(r);
  CHECK(!st->found && st->iterations == 0);
  CHECK(isnan(st->max_strain) && isnan(st->time_of_max_s) && isnan(st->residual_strain));
  CHECK(isnan(st->dissipation_J_per_m3) && isnan(st->film_peak_V) && isnan(st->map_residual));
  CHECK(vsc_result_summary(r, &s) == VSC_OK && isnan(s.steady_max_strain) && isnan(s.shift));
  vsc_result_free(r);

  /* circular: history and profile columns */
  c.geometry.shape = VSC_SHAPE_CIRCULAR;
  c.geometry.ring_radius_m = 0.03;
  c.geometry.elements = 16;
  CHECK(vsc_run(&c, NULL, &r, &err) == VSC_OK);
  for (size_t j = 0; j < vsc_result_history_cols(r); j++) {
    CHECK(vsc_schema_match(VSC_GROUP_HISTORY, vsc_result_history_name(r, j), NULL, 0) >= 0);
  }
  const char *const pkeys[] = {"R",        "r",        "lambda1",  "lambda2", "xi1_beta",
                               "xi2_beta", "xi1_slow", "xi2_slow", "s1",      "s2"};
  CHECK(vsc_result_profile_cols(r) == sizeof pkeys / sizeof pkeys[0]);
  for (size_t j = 0; j < vsc_result_profile_cols(r); j++) {
    char key[64] = "";
    CHECK(vsc_schema_match(VSC_GROUP_PROFILE_COLUMN, vsc_result_profile_name(r, j), key, sizeof key) >= 0);
    CHECK(strcmp(key, pkeys[j]) == 0);
    CHECK(vsc_result_profile_column(r, vsc_result_profile_name(r, j)) == j);
  }
  vsc_result_free(r);
}

static void test_version(void) {
  CHECK(vsc_version_number() == VSC_VERSION_NUMBER);
  char v[32];
  snprintf(v, sizeof v, "%d.%d.%d", VSC_VERSION_MAJOR, VSC_VERSION_MINOR, VSC_VERSION_PATCH);
  CHECK(strcmp(v, VSC_VERSION_STRING) == 0 && strcmp(v, vsc_version()) == 0);
  CHECK(VSC_VERSION_NUMBER == VSC_VERSION_MAJOR * 10000 + VSC_VERSION_MINOR * 100 + VSC_VERSION_PATCH);
  CHECK(strcmp(vsc_status_name(VSC_EUNKNOWN_KEY), "VSC_EUNKNOWN_KEY") == 0 && vsc_status_name(12345) == NULL);
}

/* The flag table a binding reads: every VSC_FIELD_* once, by its name,
 * distinct powers of two; and no flag of a field outside it. */
static void test_flags(void) {
  static const struct {
    const char *name;
    int value;
  } want[] = {
      {"presence", VSC_FIELD_PRESENCE}, {"sweep", VSC_FIELD_SWEEP},           {"energy", VSC_FIELD_ENERGY},
      {"table", VSC_FIELD_TABLE},       {"per_branch", VSC_FIELD_PER_BRANCH}, {"stability", VSC_FIELD_STABILITY},
      {"extra", VSC_FIELD_EXTRA}};
  const int n = (int)(sizeof want / sizeof want[0]);
  int all = 0;
  for (int i = 0; i < n; i++) {
    int v = 0;
    const char *name = vsc_schema_flag(i, &v);
    CHECK(name != NULL && strcmp(name, want[i].name) == 0 && v == want[i].value);
    CHECK(v > 0 && (v & (v - 1)) == 0 && (all & v) == 0);
    all |= v;
  }
  CHECK(vsc_schema_flag(n, NULL) == NULL && vsc_schema_flag(-1, NULL) == NULL);
  /* the value types by name: every vsc_value_type once, none other */
  const struct {
    const char *name;
    int value;
  } types[] = {{"real", VSC_TYPE_REAL},  {"count", VSC_TYPE_COUNT},   {"bool", VSC_TYPE_BOOL},
               {"enum", VSC_TYPE_ENUM},  {"status", VSC_TYPE_STATUS}, {"text", VSC_TYPE_TEXT},
               {"terms", VSC_TYPE_TERMS}};
  const int nt = (int)(sizeof types / sizeof types[0]);
  for (int i = 0; i < nt; i++) {
    int v = -1;
    const char *name = vsc_schema_value_type(i, &v);
    CHECK(name != NULL && strcmp(name, types[i].name) == 0 && v == types[i].value);
  }
  CHECK(vsc_schema_value_type(nt, NULL) == NULL && vsc_schema_value_type(-1, NULL) == NULL);
  for (int g = 0; g < VSC_N_GROUPS; g++) {
    for (int i = 0; i < vsc_schema_n_fields(g); i++) {
      CHECK((vsc_schema_field(g, i)->flags & ~all) == 0);
    }
  }
}

int main(void) {
  test_flags();
  test_coverage();
  test_layout();
  test_names();
  test_sweep_group();
  test_result_columns();
  test_version();
  VTEST_DONE();
}
