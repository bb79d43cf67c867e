/* Configuration: defaults, keys by name, validation.
 *
 * The INI syntax is read by the CLI; this file owns what the keys mean, so
 * that the CLI, the fitter, sweeps and the Python binding address
 * parameters the same way ("branch.beta.tau"). */
#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "spring.h"
#include "viscodea/viscodea.h"

static int set_error(vsc_error *err, int status, const char *key,
                     const char *fmt, ...) {
  if (err) {
    err->status = status;
    snprintf(err->key, sizeof err->key, "%s", key ? key : "");
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(err->message, sizeof err->message, fmt, ap);
    va_end(ap);
  }
  return status;
}

void vsc_config_init(vsc_config *cfg) {
  memset(cfg, 0, sizeof *cfg);
  cfg->thickness_m = NAN;
  cfg->prestretch = NAN;
  cfg->permittivity_F_per_m = NAN;
  cfg->equilibrium.model = VSC_SPRING_GENT;
  cfg->equilibrium.mu_Pa = NAN;
  cfg->equilibrium.jlim = NAN;
  cfg->n_branches = 0;
  cfg->electrode_thickness_m = 0.0;
  cfg->electrode.model = VSC_SPRING_GENT;
  cfg->electrode.mu_Pa = NAN;
  cfg->electrode.jlim = NAN;
  cfg->voltage.waveform = VSC_WAVE_TRIANGLE;
  cfg->voltage.peak_V = NAN;
  cfg->voltage.ramp_V_per_s = NAN;
  cfg->voltage.cycles = 0;
  cfg->solver.rtol = 1e-8;
  cfg->solver.atol = 1e-10;
  cfg->solver.max_steps = 5000000;
  cfg->solver.samples_per_segment = 64;
}

void vsc_config_init_seed(vsc_config *cfg, vsc_seed_case which) {
  vsc_config_init(cfg);
  cfg->thickness_m = 1e-3;
  cfg->prestretch = 3.0; /* not stated by the seed: the project's assumption */
  cfg->permittivity_F_per_m = 4.11e-11;
  cfg->equilibrium = (vsc_spring){VSC_SPRING_GENT, 24.5e3, 110.0};
  cfg->n_branches = 1;
  snprintf(cfg->branch[0].name, sizeof cfg->branch[0].name, "beta");
  cfg->branch[0].spring = (vsc_spring){VSC_SPRING_GENT, 40e3, 55.0};
  cfg->branch[0].tau_s = 400.0;
  cfg->electrode = (vsc_spring){VSC_SPRING_GENT, 0.6e3, 500.0};
  cfg->electrode_thickness_m = (which == VSC_SEED_HYDROGEL) ? 0.5e-3 : 0.0;
  cfg->voltage.waveform = VSC_WAVE_TRIANGLE;
  cfg->voltage.peak_V = 4000.0;
  cfg->voltage.ramp_V_per_s = 250.0;
  cfg->voltage.cycles = 30;
}

const char *vsc_spring_model_name(vsc_spring_model model) {
  return model == VSC_SPRING_NEO_HOOKEAN ? "neo-hookean" : "gent";
}

const char *vsc_method_name(vsc_method method) {
  return method == VSC_METHOD_ADAMS ? "adams" : method == VSC_METHOD_BDF ? "bdf" : "auto";
}

const char *vsc_waveform_name(vsc_waveform_kind kind) {
  (void)kind;
  return "triangle";
}

/* ---- key tables ------------------------------------------------------- */

static const char *const elastomer_keys[] = {"thickness", "prestretch", "permittivity", NULL};
static const char *const spring_keys[] = {"model", "mu", "jlim", NULL};
static const char *const branch_keys[] = {"model", "mu", "jlim", "tau", NULL};
static const char *const electrode_keys[] = {"thickness", "model", "mu", "jlim", NULL};
static const char *const voltage_keys[] = {"waveform", "peak", "ramp", "cycles", NULL};
static const char *const solver_keys[] = {"method", "rtol", "atol", "max_steps", "samples_per_segment", NULL};
static const char *const section_names[] = {"elastomer", "equilibrium", "branch.NAME", "electrode",
                                            "voltage", "solver", NULL};

static size_t edit_distance(const char *a, const char *b) {
  const size_t la = strlen(a);
  const size_t lb = strlen(b);
  if (la > 63 || lb > 63) {
    return 64;
  }
  size_t prev[64];
  size_t cur[64];
  for (size_t j = 0; j <= lb; j++) {
    prev[j] = j;
  }
  for (size_t i = 1; i <= la; i++) {
    cur[0] = i;
    for (size_t j = 1; j <= lb; j++) {
      const size_t sub = prev[j - 1] + (tolower((unsigned char)a[i - 1]) != tolower((unsigned char)b[j - 1]));
      const size_t del = prev[j] + 1;
      const size_t ins = cur[j - 1] + 1;
      cur[j] = sub < del ? (sub < ins ? sub : ins) : (del < ins ? del : ins);
    }
    memcpy(prev, cur, (lb + 1) * sizeof *prev);
  }
  return prev[lb];
}

/* Writes " (did you mean 'x'?)" into buf when a candidate is close. */
static void did_you_mean(const char *word, const char *const *cands, char *buf, size_t n) {
  buf[0] = '\0';
  size_t best = 64;
  const char *pick = NULL;
  for (size_t i = 0; cands[i]; i++) {
    const size_t dist = edit_distance(word, cands[i]);
    if (dist < best) {
      best = dist;
      pick = cands[i];
    }
  }
  const size_t len = strlen(word);
  if (pick && best <= (len < 5 ? 1u : len / 3 + 1)) {
    snprintf(buf, n, " (did you mean '%s'?)", pick);
  }
}

static void list_keys(const char *const *keys, char *buf, size_t n) {
  buf[0] = '\0';
  size_t used = 0;
  for (size_t i = 0; keys[i] && used + 2 < n; i++) {
    const int w = snprintf(buf + used, n - used, "%s%s", i ? ", " : "", keys[i]);
    if (w < 0) {
      break;
    }
    used += (size_t)w;
  }
}

static int parse_double(const char *dotted, const char *value, double *out, vsc_error *err) {
  errno = 0;
  char *end = NULL;
  const double v = strtod(value, &end);
  while (end && isspace((unsigned char)*end)) {
    end++;
  }
  if (end == value || (end && *end != '\0')) {
    return set_error(err, VSC_EINVAL, dotted, "%s = '%s': expected a number", dotted, value);
  }
  if (!isfinite(v)) {
    return set_error(err, VSC_EINVAL, dotted, "%s = '%s': must be a finite number", dotted, value);
  }
  *out = v;
  return VSC_OK;
}

static int parse_long(const char *dotted, const char *value, long *out, vsc_error *err) {
  errno = 0;
  char *end = NULL;
  const long v = strtol(value, &end, 10);
  while (end && isspace((unsigned char)*end)) {
    end++;
  }
  if (end == value || (end && *end != '\0') || errno == ERANGE) {
    return set_error(err, VSC_EINVAL, dotted, "%s = '%s': expected a whole number", dotted, value);
  }
  *out = v;
  return VSC_OK;
}

static int parse_model(const char *dotted, const char *value, vsc_spring_model *m, vsc_error *err) {
  if (strcmp(value, "gent") == 0) {
    *m = VSC_SPRING_GENT;
  } else if (strcmp(value, "neo-hookean") == 0 || strcmp(value, "neohookean") == 0) {
    *m = VSC_SPRING_NEO_HOOKEAN;
  } else {
    return set_error(err, VSC_EINVAL, dotted, "%s = '%s': expected 'gent' or 'neo-hookean'", dotted, value);
  }
  return VSC_OK;
}

static int set_spring(vsc_spring *s, const char *dotted, const char *key, const char *value, vsc_error *err) {
  if (strcmp(key, "model") == 0) {
    return parse_model(dotted, value, &s->model, err);
  }
  if (strcmp(key, "mu") == 0) {
    return parse_double(dotted, value, &s->mu_Pa, err);
  }
  if (strcmp(key, "jlim") == 0) {
    return parse_double(dotted, value, &s->jlim, err);
  }
  return VSC_EUNKNOWN_KEY;
}

static int valid_branch_name(const char *name) {
  if (*name == '\0' || strlen(name) >= VSC_NAME_MAX) {
    return 0;
  }
  for (const char *p = name; *p; p++) {
    if (!isalnum((unsigned char)*p) && *p != '_' && *p != '-') {
      return 0;
    }
  }
  return 1;
}

static vsc_branch *find_branch(vsc_config *cfg, const char *name) {
  for (int b = 0; b < cfg->n_branches; b++) {
    if (strcmp(cfg->branch[b].name, name) == 0) {
      return &cfg->branch[b];
    }
  }
  return NULL;
}

static int unknown_key(const char *section, const char *key, const char *const *keys, vsc_error *err) {
  char dotted[96];
  char hint[96];
  char list[160];
  snprintf(dotted, sizeof dotted, "%s.%s", section, key);
  did_you_mean(key, keys, hint, sizeof hint);
  list_keys(keys, list, sizeof list);
  return set_error(err, VSC_EUNKNOWN_KEY, dotted, "unknown key '%s' in [%s]%s; known keys: %s", key, section, hint,
                   list);
}

int vsc_config_set(vsc_config *cfg, const char *section, const char *key, const char *value, vsc_error *err) {
  if (cfg == NULL || section == NULL || key == NULL || value == NULL) {
    return set_error(err, VSC_EINVAL, "", "vsc_config_set: NULL argument");
  }
  char dotted[96];
  snprintf(dotted, sizeof dotted, "%s.%s", section, key);
  int rc = VSC_EUNKNOWN_KEY;
  const char *const *keys = NULL;
  if (strcmp(section, "elastomer") == 0) {
    keys = elastomer_keys;
    if (strcmp(key, "thickness") == 0) {
      rc = parse_double(dotted, value, &cfg->thickness_m, err);
    } else if (strcmp(key, "prestretch") == 0) {
      rc = parse_double(dotted, value, &cfg->prestretch, err);
    } else if (strcmp(key, "permittivity") == 0) {
      rc = parse_double(dotted, value, &cfg->permittivity_F_per_m, err);
    }
  } else if (strcmp(section, "equilibrium") == 0) {
    keys = spring_keys;
    rc = set_spring(&cfg->equilibrium, dotted, key, value, err);
  } else if (strncmp(section, "branch.", 7) == 0) {
    keys = branch_keys;
    const char *name = section + 7;
    if (!valid_branch_name(name)) {
      return set_error(err, VSC_EINVAL, dotted,
                       "[%s]: a branch name is 1 to %d letters, digits, '_' or '-'", section, VSC_NAME_MAX - 1);
    }
    int known = 0;
    for (size_t i = 0; keys[i]; i++) {
      known |= strcmp(keys[i], key) == 0;
    }
    if (!known) {
      return unknown_key(section, key, keys, err);
    }
    vsc_branch *br = find_branch(cfg, name);
    if (br == NULL) {
      if (cfg->n_branches >= VSC_MAX_BRANCHES) {
        return set_error(err, VSC_EINVAL, dotted, "[%s]: at most %d branches", section, VSC_MAX_BRANCHES);
      }
      br = &cfg->branch[cfg->n_branches++];
      memset(br, 0, sizeof *br);
      snprintf(br->name, sizeof br->name, "%s", name);
      br->spring.model = VSC_SPRING_GENT;
      br->spring.mu_Pa = NAN;
      br->spring.jlim = NAN;
      br->tau_s = NAN;
    }
    if (strcmp(key, "tau") == 0) {
      rc = parse_double(dotted, value, &br->tau_s, err);
    } else {
      rc = set_spring(&br->spring, dotted, key, value, err);
    }
  } else if (strcmp(section, "electrode") == 0) {
    keys = electrode_keys;
    if (strcmp(key, "thickness") == 0) {
      rc = parse_double(dotted, value, &cfg->electrode_thickness_m, err);
    } else {
      rc = set_spring(&cfg->electrode, dotted, key, value, err);
    }
  } else if (strcmp(section, "voltage") == 0) {
    keys = voltage_keys;
    if (strcmp(key, "waveform") == 0) {
      if (strcmp(value, "triangle") != 0) {
        return set_error(err, VSC_EINVAL, dotted, "%s = '%s': expected 'triangle'", dotted, value);
      }
      cfg->voltage.waveform = VSC_WAVE_TRIANGLE;
      rc = VSC_OK;
    } else if (strcmp(key, "peak") == 0) {
      rc = parse_double(dotted, value, &cfg->voltage.peak_V, err);
    } else if (strcmp(key, "ramp") == 0) {
      rc = parse_double(dotted, value, &cfg->voltage.ramp_V_per_s, err);
    } else if (strcmp(key, "cycles") == 0) {
      long v = 0;
      rc = parse_long(dotted, value, &v, err);
      if (rc == VSC_OK) {
        if (v < 1 || v > 100000000L) {
          return set_error(err, VSC_EINVAL, dotted, "%s = %ld: must be between 1 and 100000000", dotted, v);
        }
        cfg->voltage.cycles = (int)v;
      }
    }
  } else if (strcmp(section, "solver") == 0) {
    keys = solver_keys;
    if (strcmp(key, "method") == 0) {
      if (strcmp(value, "auto") == 0) {
        cfg->solver.method = VSC_METHOD_AUTO;
      } else if (strcmp(value, "adams") == 0) {
        cfg->solver.method = VSC_METHOD_ADAMS;
      } else if (strcmp(value, "bdf") == 0) {
        cfg->solver.method = VSC_METHOD_BDF;
      } else {
        return set_error(err, VSC_EINVAL, dotted, "%s = '%s': expected 'auto', 'adams' or 'bdf'", dotted, value);
      }
      rc = VSC_OK;
    } else if (strcmp(key, "rtol") == 0) {
      rc = parse_double(dotted, value, &cfg->solver.rtol, err);
    } else if (strcmp(key, "atol") == 0) {
      rc = parse_double(dotted, value, &cfg->solver.atol, err);
    } else if (strcmp(key, "max_steps") == 0) {
      rc = parse_long(dotted, value, &cfg->solver.max_steps, err);
    } else if (strcmp(key, "samples_per_segment") == 0) {
      long v = 0;
      rc = parse_long(dotted, value, &v, err);
      if (rc == VSC_OK) {
        if (v < 1 || v > 1000000) {
          return set_error(err, VSC_EINVAL, dotted, "%s = %ld: must be between 1 and 1000000", dotted, v);
        }
        cfg->solver.samples_per_segment = (int)v;
      }
    }
  } else {
    char hint[96];
    char list[160];
    did_you_mean(section, section_names, hint, sizeof hint);
    if (strcmp(section, "branch") == 0) {
      snprintf(hint, sizeof hint, " (a branch section is [branch.NAME], e.g. [branch.beta])");
    }
    list_keys(section_names, list, sizeof list);
    return set_error(err, VSC_EUNKNOWN_KEY, dotted, "unknown section [%s]%s; known sections: %s", section, hint,
                     list);
  }
  if (rc == VSC_EUNKNOWN_KEY) {
    return unknown_key(section, key, keys, err);
  }
  return rc;
}

/* Split "a.b.c" at the last dot into section "a.b" and key "c". */
static int split_key(const char *dotted, char *section, size_t ns, char *key, size_t nk, vsc_error *err) {
  const char *dot = dotted ? strrchr(dotted, '.') : NULL;
  if (dot == NULL || dot == dotted || dot[1] == '\0' || (size_t)(dot - dotted) >= ns || strlen(dot + 1) >= nk) {
    return set_error(err, VSC_EINVAL, dotted ? dotted : "", "'%s': expected SECTION.KEY",
                     dotted ? dotted : "(null)");
  }
  memcpy(section, dotted, (size_t)(dot - dotted));
  section[dot - dotted] = '\0';
  snprintf(key, nk, "%s", dot + 1);
  return VSC_OK;
}

static int is_text_key(const char *key) {
  return strcmp(key, "model") == 0 || strcmp(key, "waveform") == 0 || strcmp(key, "method") == 0;
}

int vsc_config_set_number(vsc_config *cfg, const char *dotted_key, double value, vsc_error *err) {
  char section[96];
  char key[48];
  int rc = split_key(dotted_key, section, sizeof section, key, sizeof key, err);
  if (rc != VSC_OK) {
    return rc;
  }
  if (is_text_key(key)) {
    return set_error(err, VSC_EINVAL, dotted_key, "%s is not a numeric key", dotted_key);
  }
  char text[40];
  if (strcmp(key, "cycles") == 0 || strcmp(key, "max_steps") == 0 || strcmp(key, "samples_per_segment") == 0) {
    if (value != floor(value) || fabs(value) > 1e15) {
      return set_error(err, VSC_EINVAL, dotted_key, "%s = %.17g: expected a whole number", dotted_key, value);
    }
    snprintf(text, sizeof text, "%.0f", value);
  } else {
    snprintf(text, sizeof text, "%.17g", value);
  }
  return vsc_config_set(cfg, section, key, text, err);
}

int vsc_config_get_number(const vsc_config *cfg, const char *dotted_key, double *value, vsc_error *err) {
  char section[96];
  char key[48];
  int rc = split_key(dotted_key, section, sizeof section, key, sizeof key, err);
  if (rc != VSC_OK) {
    return rc;
  }
  const vsc_spring *spring = NULL;
  if (strcmp(section, "elastomer") == 0) {
    if (strcmp(key, "thickness") == 0) {
      *value = cfg->thickness_m;
      return VSC_OK;
    }
    if (strcmp(key, "prestretch") == 0) {
      *value = cfg->prestretch;
      return VSC_OK;
    }
    if (strcmp(key, "permittivity") == 0) {
      *value = cfg->permittivity_F_per_m;
      return VSC_OK;
    }
  } else if (strcmp(section, "equilibrium") == 0) {
    spring = &cfg->equilibrium;
  } else if (strcmp(section, "electrode") == 0) {
    if (strcmp(key, "thickness") == 0) {
      *value = cfg->electrode_thickness_m;
      return VSC_OK;
    }
    spring = &cfg->electrode;
  } else if (strncmp(section, "branch.", 7) == 0) {
    for (int b = 0; b < cfg->n_branches; b++) {
      if (strcmp(cfg->branch[b].name, section + 7) == 0) {
        if (strcmp(key, "tau") == 0) {
          *value = cfg->branch[b].tau_s;
          return VSC_OK;
        }
        spring = &cfg->branch[b].spring;
      }
    }
    if (spring == NULL) {
      return set_error(err, VSC_EUNKNOWN_KEY, dotted_key, "%s: no [%s] section in the configuration", dotted_key,
                       section);
    }
  } else if (strcmp(section, "voltage") == 0) {
    if (strcmp(key, "peak") == 0) {
      *value = cfg->voltage.peak_V;
      return VSC_OK;
    }
    if (strcmp(key, "ramp") == 0) {
      *value = cfg->voltage.ramp_V_per_s;
      return VSC_OK;
    }
    if (strcmp(key, "cycles") == 0) {
      *value = cfg->voltage.cycles;
      return VSC_OK;
    }
  } else if (strcmp(section, "solver") == 0) {
    if (strcmp(key, "rtol") == 0) {
      *value = cfg->solver.rtol;
      return VSC_OK;
    }
    if (strcmp(key, "atol") == 0) {
      *value = cfg->solver.atol;
      return VSC_OK;
    }
    if (strcmp(key, "max_steps") == 0) {
      *value = (double)cfg->solver.max_steps;
      return VSC_OK;
    }
    if (strcmp(key, "samples_per_segment") == 0) {
      *value = cfg->solver.samples_per_segment;
      return VSC_OK;
    }
  }
  if (spring != NULL) {
    if (strcmp(key, "mu") == 0) {
      *value = spring->mu_Pa;
      return VSC_OK;
    }
    if (strcmp(key, "jlim") == 0) {
      *value = spring->jlim;
      return VSC_OK;
    }
  }
  return set_error(err, VSC_EUNKNOWN_KEY, dotted_key, "%s is not a numeric configuration key", dotted_key);
}

/* ---- validation ------------------------------------------------------- */

static int need(double v, const char *key, vsc_error *err) {
  if (isnan(v)) {
    return set_error(err, VSC_EMISSING, key, "missing required key %s", key);
  }
  return VSC_OK;
}

static int check_spring(const vsc_spring *s, const char *section, double stretch_at_rest, vsc_error *err) {
  char key[96];
  snprintf(key, sizeof key, "%s.mu", section);
  int rc = need(s->mu_Pa, key, err);
  if (rc != VSC_OK) {
    return rc;
  }
  if (!(s->mu_Pa > 0.0)) {
    return set_error(err, VSC_EINVAL, key, "%s = %g: must be > 0 (shear modulus, Pa)", key, s->mu_Pa);
  }
  if (s->model == VSC_SPRING_GENT) {
    snprintf(key, sizeof key, "%s.jlim", section);
    if ((rc = need(s->jlim, key, err)) != VSC_OK) {
      return rc;
    }
    const double a2 = stretch_at_rest * stretch_at_rest;
    const double inv = 2.0 * a2 + 1.0 / (a2 * a2) - 3.0;
    if (!(s->jlim > inv)) {
      return set_error(err, VSC_EINVAL, key,
                       "%s = %g: must be > %.6g, the invariant I1 - 3 this spring already has at rest "
                       "(stretch %.6g)",
                       key, s->jlim, inv, stretch_at_rest);
    }
  }
  return VSC_OK;
}

int vsc_config_validate(const vsc_config *cfg, vsc_error *err) {
  int rc;
  if (cfg == NULL) {
    return set_error(err, VSC_EINVAL, "", "NULL configuration");
  }
  if ((rc = need(cfg->thickness_m, "elastomer.thickness", err)) != VSC_OK ||
      (rc = need(cfg->prestretch, "elastomer.prestretch", err)) != VSC_OK ||
      (rc = need(cfg->permittivity_F_per_m, "elastomer.permittivity", err)) != VSC_OK) {
    return rc;
  }
  if (!(cfg->thickness_m > 0.0)) {
    return set_error(err, VSC_EINVAL, "elastomer.thickness", "elastomer.thickness = %g: must be > 0 (m)",
                     cfg->thickness_m);
  }
  if (!(cfg->prestretch > 1.0)) {
    return set_error(err, VSC_EINVAL, "elastomer.prestretch",
                     "elastomer.prestretch = %g: must be > 1 (equibiaxial prestretch)", cfg->prestretch);
  }
  if (!(cfg->permittivity_F_per_m > 0.0)) {
    return set_error(err, VSC_EINVAL, "elastomer.permittivity", "elastomer.permittivity = %g: must be > 0 (F/m)",
                     cfg->permittivity_F_per_m);
  }
  if ((rc = check_spring(&cfg->equilibrium, "equilibrium", cfg->prestretch, err)) != VSC_OK) {
    return rc;
  }
  for (int b = 0; b < cfg->n_branches; b++) {
    char section[96];
    char key[112];
    snprintf(section, sizeof section, "branch.%s", cfg->branch[b].name);
    if ((rc = check_spring(&cfg->branch[b].spring, section, 1.0, err)) != VSC_OK) {
      return rc;
    }
    snprintf(key, sizeof key, "%s.tau", section);
    if ((rc = need(cfg->branch[b].tau_s, key, err)) != VSC_OK) {
      return rc;
    }
    if (!(cfg->branch[b].tau_s > 0.0)) {
      return set_error(err, VSC_EINVAL, key, "%s = %g: must be > 0 (relaxation time, s)", key,
                       cfg->branch[b].tau_s);
    }
  }
  if (!(cfg->electrode_thickness_m >= 0.0)) {
    return set_error(err, VSC_EINVAL, "electrode.thickness",
                     "electrode.thickness = %g: must be >= 0 (m; 0 for a compliant electrode)",
                     cfg->electrode_thickness_m);
  }
  if (cfg->electrode_thickness_m > 0.0 && (rc = check_spring(&cfg->electrode, "electrode", 1.0, err)) != VSC_OK) {
    return rc;
  }
  if ((rc = need(cfg->voltage.peak_V, "voltage.peak", err)) != VSC_OK ||
      (rc = need(cfg->voltage.ramp_V_per_s, "voltage.ramp", err)) != VSC_OK) {
    return rc;
  }
  if (cfg->voltage.cycles == 0) {
    return set_error(err, VSC_EMISSING, "voltage.cycles", "missing required key voltage.cycles");
  }
  if (!(cfg->voltage.peak_V >= 0.0)) {
    return set_error(err, VSC_EINVAL, "voltage.peak", "voltage.peak = %g: must be >= 0 (V)", cfg->voltage.peak_V);
  }
  if (!(cfg->voltage.ramp_V_per_s > 0.0)) {
    return set_error(err, VSC_EINVAL, "voltage.ramp", "voltage.ramp = %g: must be > 0 (V/s)",
                     cfg->voltage.ramp_V_per_s);
  }
  if (cfg->voltage.cycles < 1) {
    return set_error(err, VSC_EINVAL, "voltage.cycles", "voltage.cycles = %d: must be >= 1", cfg->voltage.cycles);
  }
  if (!(cfg->solver.rtol >= 1e-14 && cfg->solver.rtol <= 1e-2)) {
    return set_error(err, VSC_EINVAL, "solver.rtol", "solver.rtol = %g: must be in [1e-14, 1e-2]", cfg->solver.rtol);
  }
  if (!(cfg->solver.atol > 0.0 && cfg->solver.atol <= 1e-2)) {
    return set_error(err, VSC_EINVAL, "solver.atol", "solver.atol = %g: must be in (0, 1e-2] (stretch)",
                     cfg->solver.atol);
  }
  if (cfg->solver.max_steps < 100) {
    return set_error(err, VSC_EINVAL, "solver.max_steps", "solver.max_steps = %ld: must be >= 100",
                     cfg->solver.max_steps);
  }
  if (cfg->solver.samples_per_segment < 1) {
    return set_error(err, VSC_EINVAL, "solver.samples_per_segment", "solver.samples_per_segment = %d: must be >= 1",
                     cfg->solver.samples_per_segment);
  }
  return VSC_OK;
}

double vsc_config_period_s(const vsc_config *cfg) {
  const double peak = cfg->voltage.peak_V > 0.0 ? cfg->voltage.peak_V : 1.0;
  return 2.0 * peak / cfg->voltage.ramp_V_per_s;
}

double vsc_config_prestress_Pa(const vsc_config *cfg) { return vsc_spring_stress(&cfg->equilibrium, cfg->prestretch); }
