/* Fuzz harness: the library's INI reader, bytes in (src/ini.c:
 * vsc_ini_parse, vsc_ini_config, the [dataset.NAME] sections of a fit's
 * configuration) and vsc_config_set() / vsc_config_validate() /
 * vsc_ini_locate(), the path every `viscodea run CONFIG.ini` and
 * `viscodea.run()` take before they simulate.
 *
 * Properties, for every input: no crash, leak or undefined behaviour (the
 * sanitizers); a status from the documented set; a refusal carries a
 * one-line message that starts with the file's name and names it in
 * err.file; a configuration the validator accepts has finite, in-range
 * values, inside every key's vsc_config_key_range(). */
#include <math.h>
#include <string.h>

#include "fuzz.h"
#include "viscodea/viscodea.h"

static const char NAME[] = "fuzz.ini";

static void check_message(const vsc_error *err) {
  const size_t len = strnlen(err->message, sizeof err->message);
  FUZZ_ASSERT(len > 0 && len < sizeof err->message);
  FUZZ_ASSERT(strncmp(err->message, NAME, sizeof NAME - 1) == 0);
  FUZZ_ASSERT(strcmp(err->file, NAME) == 0 && err->line >= 0);
  FUZZ_ASSERT(strchr(err->message, '\n') == NULL);
}

static void check_in_range(const vsc_config *c, const char *dotted) {
  vsc_key_range r;
  double v = NAN;
  FUZZ_ASSERT(vsc_config_key_range(dotted, &r, NULL) == VSC_OK);
  FUZZ_ASSERT(vsc_config_get_number(c, dotted, &v, NULL) == VSC_OK);
  if (isnan(v)) {
    return; /* unset */
  }
  FUZZ_ASSERT(r.lo_open ? v > r.lo : v >= r.lo);
  FUZZ_ASSERT(r.hi_open ? v < r.hi : v <= r.hi);
}

static void check_valid(const vsc_config *c) {
  FUZZ_ASSERT(isfinite(c->thickness_m) && c->thickness_m > 0.0);
  FUZZ_ASSERT(isfinite(c->prestretch) && c->prestretch > 1.0);
  FUZZ_ASSERT(c->n_branches >= 0 && c->n_branches <= VSC_MAX_BRANCHES);
  const double eps = vsc_config_permittivity_F_per_m(c);
  FUZZ_ASSERT(isfinite(eps) && eps > 0.0);
  /* the equilibrium spring holds the prestretch: finite, admissible */
  FUZZ_ASSERT(isfinite(vsc_config_prestress_Pa(c)));
  FUZZ_ASSERT(vsc_spring_shear_modulus_Pa(&c->equilibrium) > 0.0);
  for (int b = 0; b < c->n_branches; b++) {
    const size_t len = strnlen(c->branch[b].name, VSC_NAME_MAX);
    FUZZ_ASSERT(len > 0 && len < VSC_NAME_MAX);
    const double tau = vsc_branch_tau_s(&c->branch[b]);
    const double g0 = vsc_spring_shear_modulus_Pa(&c->branch[b].spring);
    FUZZ_ASSERT(tau > 0.0 && isfinite(tau));
    FUZZ_ASSERT(g0 > 0.0 && isfinite(g0));
    if (c->branch[b].kind == VSC_BRANCH_FINITE_LINEAR) {
      /* no dashpot, and its modulus G as a neo-Hookean spring's */
      FUZZ_ASSERT(isnan(vsc_branch_viscosity_Pa_s(&c->branch[b])));
      FUZZ_ASSERT(c->branch[b].spring.model == VSC_SPRING_NEO_HOOKEAN || c->branch[b].spring.model == VSC_SPRING_GENT);
    } else {
      FUZZ_ASSERT(c->branch[b].kind == VSC_BRANCH_MAXWELL);
      FUZZ_ASSERT(vsc_branch_viscosity_Pa_s(&c->branch[b]) > 0.0);
    }
    /* a branch spring is stress-free at rest */
    FUZZ_ASSERT(vsc_spring_stress(&c->branch[b].spring, 1.0) == 0.0);
  }
  /* step and csv have their own notion of a cycle (one, or the trace's) */
  const int periodic = c->voltage.waveform == VSC_WAVE_TRIANGLE || c->voltage.waveform == VSC_WAVE_SINE ||
                       c->voltage.waveform == VSC_WAVE_TRAPEZOID;
  FUZZ_ASSERT(!periodic || c->voltage.cycles >= 1);
  const int biased = c->voltage.waveform == VSC_WAVE_SINE &&
                     (!isnan(c->voltage.amplitude_V) || !isnan(c->voltage.offset_V));
  if (biased) {
    /* the bias-plus-signal sine: offset and amplitude, no peak */
    FUZZ_ASSERT(isnan(c->voltage.peak_V) && !c->voltage.bipolar);
    FUZZ_ASSERT(isfinite(c->voltage.amplitude_V) && c->voltage.amplitude_V >= 0.0);
    FUZZ_ASSERT(isnan(c->voltage.offset_V) || isfinite(c->voltage.offset_V));
  } else {
    FUZZ_ASSERT(c->voltage.waveform == VSC_WAVE_CSV || (isfinite(c->voltage.peak_V) && c->voltage.peak_V >= 0.0));
  }
  if (periodic) {
    const double period = vsc_config_period_s(c);
    FUZZ_ASSERT(!isnan(period) && period > 0.0);
  }
  FUZZ_ASSERT(c->solver.max_steps >= 100);
  static const char *const keys[] = {
      "elastomer.thickness", "elastomer.prestretch", "elastomer.permittivity", "equilibrium.mu",
      "solver.rtol",         "solver.atol",          "solver.max_steps",       "voltage.peak",
      "voltage.ramp",        "voltage.period",       "circuit.resistance",     "geometry.ring_radius",
      "voltage.offset",      "voltage.amplitude",    "inertia.density",        "electrode.density"};
  for (size_t i = 0; i < sizeof keys / sizeof keys[0]; i++) {
    check_in_range(c, keys[i]);
  }
  if (c->geometry.elements != 0) {
    check_in_range(c, "geometry.elements");
  }
}

static int documented(int rc) {
  return rc == VSC_OK || rc == VSC_EFORMAT || rc == VSC_EINVAL || rc == VSC_EUNKNOWN_KEY ||
         rc == VSC_EUNKNOWN_SECTION || rc == VSC_EMISSING || rc == VSC_ENOMEM;
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
  vsc_ini *ini = NULL;
  vsc_error err;
  memset(&err, 0, sizeof err);
  int rc = vsc_ini_parse((const char *)data, size, NAME, "base", &ini, &err);
  FUZZ_ASSERT(documented(rc));
  if (rc != VSC_OK) {
    FUZZ_ASSERT(ini == NULL && err.status == rc);
    if (rc != VSC_ENOMEM) {
      check_message(&err);
    }
    return 0;
  }
  /* every entry is on a line of the input, in order */
  int prev = 0;
  for (size_t i = 0; i < vsc_ini_n_entries(ini); i++) {
    const char *section = NULL;
    const char *key = NULL;
    const char *value = NULL;
    int line = 0;
    FUZZ_ASSERT(vsc_ini_entry(ini, i, &section, &key, &value, &line) == VSC_OK);
    FUZZ_ASSERT(section != NULL && section[0] != '\0' && line >= prev && line >= 1);
    FUZZ_ASSERT((key == NULL) == (value == NULL));
    prev = line;
  }
  /* as `run` reads it, then as `fit` reads it */
  for (int flags = 0; flags <= VSC_INI_DATASETS; flags += VSC_INI_DATASETS) {
    vsc_config cfg;
    memset(&err, 0, sizeof err);
    rc = vsc_ini_config(ini, &cfg, flags, &err);
    FUZZ_ASSERT(documented(rc));
    if (rc != VSC_OK) {
      if (rc != VSC_ENOMEM) {
        check_message(&err);
      }
      continue;
    }
    const int vrc = vsc_config_validate(&cfg, &err);
    FUZZ_ASSERT(vrc == VSC_OK || vrc == VSC_EINVAL || vrc == VSC_EMISSING);
    if (vrc != VSC_OK) {
      FUZZ_ASSERT(err.status == vrc && err.message[0] != '\0');
      FUZZ_ASSERT(vsc_ini_locate(ini, &err) == vrc);
      check_message(&err);
      continue;
    }
    check_valid(&cfg);
    for (int d = 0; flags && d < vsc_ini_n_datasets(ini); d++) {
      FUZZ_ASSERT(vsc_ini_dataset_name(ini, d) != NULL && vsc_ini_dataset_file(ini, d) != NULL);
      FUZZ_ASSERT(strncmp(vsc_ini_dataset_file(ini, d), "/", 1) == 0 ||
                  strncmp(vsc_ini_dataset_file(ini, d), "base/", 5) == 0);
      vsc_config dcfg;
      const int drc = vsc_ini_dataset_config(ini, d, &cfg, &dcfg, &err);
      FUZZ_ASSERT(documented(drc));
      if (drc == VSC_OK) {
        check_valid(&dcfg);
      } else if (drc != VSC_ENOMEM) {
        check_message(&err);
      }
    }
  }
  vsc_ini_free(ini);
  return 0;
}
