/* The helpers for language bindings (src/config_alloc.c): heap
 * configurations and struct layouts reported by name. */
#include <math.h>
#include <stddef.h>
#include <string.h>

#include "viscodea/viscodea.h"
#include "vtest.h"

static void check_field(const char *type, const char *field, size_t want_off, int want_kind, size_t want_size) {
  size_t off = 99999, size = 99999;
  int kind = -1;
  CHECK(vsc_struct_field(type, field, &off, &kind, &size) == VSC_OK);
  CHECK(off == want_off);
  CHECK(kind == want_kind);
  CHECK(size == want_size);
}

int main(void) {
  /* A heap configuration starts as vsc_config_init leaves one. */
  vsc_config *cfg = vsc_config_new();
  CHECK(cfg != NULL);
  vsc_config ref;
  vsc_config_init(&ref);
  double a = 0, b = 0;
  vsc_error err;
  CHECK(vsc_config_get_number(cfg, "solver.rtol", &a, &err) == VSC_OK);
  CHECK(vsc_config_get_number(&ref, "solver.rtol", &b, &err) == VSC_OK);
  CHECK(a == b && a > 0);
  CHECK(vsc_config_get_number(cfg, "elastomer.thickness", &a, &err) == VSC_OK);
  CHECK(isnan(a)); /* required keys start unset */
  CHECK(vsc_config_validate(cfg, &err) == VSC_EMISSING);
  CHECK(vsc_config_set(cfg, "branch.beta", "tau", "150", &err) == VSC_OK);
  CHECK(cfg->n_branches == 1 && cfg->branch[0].tau_s == 150.0);
  vsc_config_free(cfg);
  vsc_config_free(NULL); /* accepted, as free(NULL) */
  CHECK(vsc_config_sizeof() == sizeof(vsc_config));

  /* Sizes by name; 0 for anything else. */
  CHECK(vsc_struct_size("vsc_config") == sizeof(vsc_config));
  CHECK(vsc_struct_size("vsc_error") == sizeof(vsc_error));
  CHECK(vsc_struct_size("vsc_cycle") == sizeof(vsc_cycle));
  CHECK(vsc_struct_size("vsc_instability") == sizeof(vsc_instability));
  CHECK(vsc_struct_size("vsc_steady") == sizeof(vsc_steady));
  CHECK(vsc_struct_size("vsc_stats") == sizeof(vsc_stats));
  CHECK(vsc_struct_size("vsc_run_options") == sizeof(vsc_run_options));
  CHECK(vsc_struct_size("vsc_response_options") == sizeof(vsc_response_options));
  CHECK(vsc_struct_size("vsc_response_point") == sizeof(vsc_response_point));
  CHECK(vsc_struct_size("vsc_result") == 0); /* opaque */
  CHECK(vsc_struct_size("") == 0);
  CHECK(vsc_struct_size(NULL) == 0);

  /* Fields: what a binding reads, where the compiler put it. */
  check_field("vsc_cycle", "cycle", offsetof(vsc_cycle, cycle), VSC_FIELD_INT, sizeof(int));
  check_field("vsc_cycle", "max_strain", offsetof(vsc_cycle, max_strain), VSC_FIELD_DOUBLE, sizeof(double));
  check_field("vsc_cycle", "time_of_max_s", offsetof(vsc_cycle, time_of_max_s), VSC_FIELD_DOUBLE, sizeof(double));
  check_field("vsc_cycle", "residual_strain", offsetof(vsc_cycle, residual_strain), VSC_FIELD_DOUBLE, sizeof(double));
  check_field("vsc_error", "status", offsetof(vsc_error, status), VSC_FIELD_INT, sizeof(int));
  check_field("vsc_error", "key", offsetof(vsc_error, key), VSC_FIELD_CHARS, sizeof err.key);
  check_field("vsc_error", "message", offsetof(vsc_error, message), VSC_FIELD_CHARS, sizeof err.message);
  check_field("vsc_instability", "voltage_V", offsetof(vsc_instability, voltage_V), VSC_FIELD_DOUBLE, sizeof(double));
  check_field("vsc_steady", "note", offsetof(vsc_steady, note), VSC_FIELD_CHARS, sizeof(((vsc_steady *)0)->note));
  check_field("vsc_stats", "steps", offsetof(vsc_stats, steps), VSC_FIELD_LONG, sizeof(long));
  check_field("vsc_run_options", "compute_steady", offsetof(vsc_run_options, compute_steady), VSC_FIELD_INT,
              sizeof(int));
  check_field("vsc_response_options", "jobs", offsetof(vsc_response_options, jobs), VSC_FIELD_INT, sizeof(int));
  check_field("vsc_response_options", "qs_ratio", offsetof(vsc_response_options, qs_ratio), VSC_FIELD_DOUBLE,
              sizeof(double));
  /* a schema group's field, and its multipliers, which are none */
  check_field("vsc_response_point", "h1_phase_deg", offsetof(vsc_response_point, h1_phase_deg), VSC_FIELD_DOUBLE,
              sizeof(double));
  check_field("vsc_response_point", "n_multipliers", offsetof(vsc_response_point, n_multipliers), VSC_FIELD_INT,
              sizeof(int));
  check_field("vsc_response_point", "multiplier_im", offsetof(vsc_response_point, multiplier_im), VSC_FIELD_DOUBLE,
              VSC_RESPONSE_MULTIPLIERS * sizeof(double));
  check_field("vsc_sweep_options", "compute_stability", offsetof(vsc_sweep_options, compute_stability), VSC_FIELD_INT,
              sizeof(int));
  check_field("vsc_run_options", "progress", offsetof(vsc_run_options, progress), VSC_FIELD_POINTER, sizeof(void *));
  /* Optional outputs may be NULL. */
  CHECK(vsc_struct_field("vsc_cycle", "max_strain", NULL, NULL, NULL) == VSC_OK);

  /* Unknown type or field, NULL names: refused. */
  size_t off = 7;
  CHECK(vsc_struct_field("vsc_cycle", "max_strian", &off, NULL, NULL) == VSC_EINVAL);
  CHECK(off == 7); /* untouched on failure */
  CHECK(vsc_struct_field("vsc_cycl", "max_strain", NULL, NULL, NULL) == VSC_EINVAL);
  CHECK(vsc_struct_field("vsc_steady", "max_strain_s", NULL, NULL, NULL) == VSC_EINVAL);
  CHECK(vsc_struct_field(NULL, "max_strain", NULL, NULL, NULL) == VSC_EINVAL);
  CHECK(vsc_struct_field("vsc_cycle", NULL, NULL, NULL, NULL) == VSC_EINVAL);
  VTEST_DONE();
}
