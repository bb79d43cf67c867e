/* Configuration: defaults, keys by name, their ranges, validation.
 *
 * The INI syntax is read by ini.c; this file owns what the keys mean, so
 * that the INI reader, the fitter, sweeps and the Python binding address
 * parameters the same way ("branch.beta.tau"). */
#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "input.h"
#include "internal.h"
#include "spring.h"
#include "viscodea/viscodea.h"

#define M_PI_VALUE 3.14159265358979323846

/* epsilon_0, F/m (CODATA 2018), and the largest permittivity accepted. */
#define VSC_VACUUM_PERMITTIVITY_F_PER_M 8.8541878128e-12
#define VSC_MAX_PERMITTIVITY_F_PER_M 1e-6

/* A spring as a configuration file starts it: Gent, every key unset
 * (NaN), Yeoh's c20 and c30 at their default 0. */
static void spring_unset(vsc_spring *s) {
  *s = (vsc_spring){.model = VSC_SPRING_GENT,
                    .mu_Pa = NAN,
                    .jlim = NAN,
                    .c10_Pa = NAN,
                    .c01_Pa = NAN,
                    .c20_Pa = 0.0,
                    .c30_Pa = 0.0,
                    .lambda_lock = NAN};
  for (int p = 0; p < VSC_OGDEN_MAX_TERMS; p++) {
    s->ogden_mu_Pa[p] = NAN;
    s->ogden_alpha[p] = NAN;
  }
}

void vsc_config_init(vsc_config *cfg) {
  memset(cfg, 0, sizeof *cfg);
  cfg->thickness_m = NAN;
  cfg->prestretch = NAN;
  cfg->permittivity_F_per_m = NAN;
  cfg->relative_permittivity = NAN;
  spring_unset(&cfg->equilibrium);
  cfg->n_branches = 0;
  cfg->electrode_thickness_m = 0.0;
  spring_unset(&cfg->electrode);
  cfg->voltage.waveform = VSC_WAVE_TRIANGLE;
  cfg->voltage.peak_V = NAN;
  cfg->voltage.ramp_V_per_s = NAN;
  cfg->voltage.cycles = 0;
  cfg->voltage.frequency_Hz = NAN;
  cfg->voltage.bipolar = 0;
  cfg->voltage.hold_high_s = 0.0;
  cfg->voltage.hold_low_s = 0.0;
  cfg->voltage.rise_s = NAN;
  cfg->voltage.hold_s = NAN;
  cfg->voltage.file[0] = '\0';
  cfg->voltage.period_s = NAN;
  cfg->voltage.offset_V = NAN;
  cfg->voltage.amplitude_V = NAN;
  cfg->electrode_density_kg_per_m3 = NAN;
  cfg->inertia.density_kg_per_m3 = NAN;
  cfg->solver.rtol = 1e-9;
  cfg->solver.atol = 1e-11;
  cfg->solver.max_steps = 5000000;
  cfg->solver.samples_per_segment = 64;
  cfg->geometry.shape = VSC_SHAPE_HOMOGENEOUS;
  cfg->geometry.electrode_radius_m = NAN;
  cfg->geometry.ring_radius_m = NAN;
  cfg->geometry.elements = 0;
  cfg->circuit.resistance_ohm = 0.0;
}

void vsc_config_init_seed(vsc_config *cfg, vsc_seed_case which) {
  vsc_config_init(cfg);
  cfg->thickness_m = 1e-3;
  cfg->prestretch = 3.0; /* not stated by the seed: the project's assumption */
  cfg->permittivity_F_per_m = 4.11e-11;
  cfg->equilibrium.mu_Pa = 24.5e3;
  cfg->equilibrium.jlim = 110.0;
  cfg->n_branches = 1;
  snprintf(cfg->branch[0].name, sizeof cfg->branch[0].name, "beta");
  spring_unset(&cfg->branch[0].spring);
  cfg->branch[0].spring.mu_Pa = 40e3;
  cfg->branch[0].spring.jlim = 55.0;
  cfg->branch[0].tau_s = 400.0;
  cfg->branch[0].viscosity_Pa_s = NAN;
  cfg->electrode.mu_Pa = 0.6e3;
  cfg->electrode.jlim = 500.0;
  cfg->electrode_thickness_m = (which == VSC_SEED_HYDROGEL) ? 0.5e-3 : 0.0;
  cfg->voltage.waveform = VSC_WAVE_TRIANGLE;
  cfg->voltage.peak_V = 4000.0;
  cfg->voltage.ramp_V_per_s = 250.0;
  cfg->voltage.cycles = 30;
}

const char *vsc_spring_model_name(vsc_spring_model model) {
  switch (model) {
  case VSC_SPRING_NEO_HOOKEAN:
    return "neo-hookean";
  case VSC_SPRING_MOONEY_RIVLIN:
    return "mooney-rivlin";
  case VSC_SPRING_YEOH:
    return "yeoh";
  case VSC_SPRING_OGDEN:
    return "ogden";
  case VSC_SPRING_ARRUDA_BOYCE:
    return "arruda-boyce";
  case VSC_SPRING_GENT:
    break;
  }
  return "gent";
}

const char *vsc_branch_kind_name(vsc_branch_kind kind) {
  return kind == VSC_BRANCH_FINITE_LINEAR ? "finite-linear" : "maxwell";
}

const char *vsc_shape_name(vsc_shape shape) { return shape == VSC_SHAPE_CIRCULAR ? "circular" : "homogeneous"; }

const char *vsc_method_name(vsc_method method) {
  return method == VSC_METHOD_ADAMS      ? "adams"
         : method == VSC_METHOD_BDF      ? "bdf"
         : method == VSC_METHOD_EXPLICIT ? "explicit"
                                         : "auto";
}

const char *vsc_waveform_name(vsc_waveform_kind kind) {
  switch (kind) {
  case VSC_WAVE_SINE:
    return "sine";
  case VSC_WAVE_TRAPEZOID:
    return "trapezoid";
  case VSC_WAVE_STEP:
    return "step";
  case VSC_WAVE_CSV:
    return "csv";
  case VSC_WAVE_TRIANGLE:
    break;
  }
  return "triangle";
}

/* ---- key table ---------------------------------------------------------
 * Every key is one row: where it lives in vsc_config (or in vsc_branch for
 * [branch.NAME]), how its text is parsed, and its admissible range. set,
 * get, validate, vsc_config_key_range() and the did-you-mean lists all read
 * this table, so adding a key is adding a row. */

/* K_BOOL: an int 0/1 written true/false, yes/no, on/off or 1/0.
 * K_STRING: a char array of `hi` bytes (the value must fit). */
typedef enum key_type { K_DOUBLE, K_INT, K_LONG, K_ENUM, K_BOOL, K_STRING } key_type;

typedef struct enum_name {
  const char *name;
  int value;
} enum_name;

static const enum_name spring_models[] = {{"gent", VSC_SPRING_GENT},
                                          {"neo-hookean", VSC_SPRING_NEO_HOOKEAN},
                                          {"neohookean", VSC_SPRING_NEO_HOOKEAN},
                                          {"mooney-rivlin", VSC_SPRING_MOONEY_RIVLIN},
                                          {"yeoh", VSC_SPRING_YEOH},
                                          {"ogden", VSC_SPRING_OGDEN},
                                          {"arruda-boyce", VSC_SPRING_ARRUDA_BOYCE},
                                          {NULL, 0}};

static const enum_name branch_kinds[] = {
    {"maxwell", VSC_BRANCH_MAXWELL}, {"finite-linear", VSC_BRANCH_FINITE_LINEAR}, {NULL, 0}};

static const enum_name waveforms[] = {
    {"triangle", VSC_WAVE_TRIANGLE}, {"sine", VSC_WAVE_SINE}, {"trapezoid", VSC_WAVE_TRAPEZOID},
    {"step", VSC_WAVE_STEP},         {"csv", VSC_WAVE_CSV},   {NULL, 0}};
static const enum_name methods[] = {{"auto", VSC_METHOD_AUTO},
                                    {"adams", VSC_METHOD_ADAMS},
                                    {"bdf", VSC_METHOD_BDF},
                                    {"explicit", VSC_METHOD_EXPLICIT},
                                    {NULL, 0}};
static const enum_name shapes[] = {{"homogeneous", VSC_SHAPE_HOMOGENEOUS}, {"circular", VSC_SHAPE_CIRCULAR}, {NULL, 0}};

/* open: which bounds are excluded. */
#define OPEN_LO 1 /* value > lo */
#define OPEN_HI 2 /* value < hi */
/* flags */
#define ZERO_UNSET 1 /* 0 means unset (missing, or the default): not range-checked by validate */

typedef struct key_def {
  const char *section; /* "branch" rows are relative to a vsc_branch */
  const char *key;
  key_type type;
  size_t offset;
  double lo, hi;          /* admissible range of a number; K_STRING: hi is the buffer size */
  int open;               /* OPEN_LO | OPEN_HI */
  int flags;              /* ZERO_UNSET */
  const char *note;       /* unit and meaning, for range messages: "... must be > 0 (m)" */
  const enum_name *names; /* K_ENUM */
} key_def;

#define INF INFINITY
#define CFG(field) offsetof(vsc_config, field)
#define BR(field) offsetof(vsc_branch, field)
/* A number: type, field, range, open bounds, flags, note. */
#define NUM(sec, key, type, field, lo, hi, open, flags, note) \
  { sec, key, type, field, lo, hi, open, flags, note, NULL }
#define ENUM(sec, key, field, names) \
  { sec, key, K_ENUM, field, 0, 0, 0, 0, NULL, names }
static const key_def key_table[] = {
    NUM("elastomer", "thickness", K_DOUBLE, CFG(thickness_m), 0, INF, OPEN_LO, 0, "m"),
    NUM("elastomer", "prestretch", K_DOUBLE, CFG(prestretch), 1, INF, OPEN_LO, 0, "equibiaxial prestretch"),
    /* No dielectric is below the vacuum (relative permittivity >= 1), and
     * none far above 1e5 times it: a value outside is a unit slip (most
     * often the relative permittivity itself, "4.7"), whose results would
     * look plausible and be wrong by ten orders of magnitude. */
    NUM("elastomer", "permittivity", K_DOUBLE, CFG(permittivity_F_per_m), VSC_VACUUM_PERMITTIVITY_F_PER_M * 0.999,
        VSC_MAX_PERMITTIVITY_F_PER_M, 0, 0,
        "F/m: the absolute permittivity, relative permittivity x 8.854e-12 F/m, from the vacuum permittivity "
        "to relative permittivity 1e5"),
    /* the alternative to permittivity: exactly one (vsc_config_validate) */
    NUM("elastomer", "relative_permittivity", K_DOUBLE, CFG(relative_permittivity), 1,
        VSC_MAX_PERMITTIVITY_F_PER_M / VSC_VACUUM_PERMITTIVITY_F_PER_M, 0, 0,
        "relative permittivity: 1 for the vacuum, about 4.7 for VHB 4910"),
    /* [equilibrium], [branch.NAME] and [electrode] also hold the spring
     * keys (spring_keys below) */
    NUM("branch", "tau", K_DOUBLE, BR(tau_s), 0, INF, OPEN_LO, 0, "relaxation time, s"),
    /* the alternative to tau (exactly one); 0 is unset, as in a zero-initialised branch */
    NUM("branch", "viscosity", K_DOUBLE, BR(viscosity_Pa_s), 0, INF, OPEN_LO, ZERO_UNSET, "dashpot viscosity, Pa s"),
    /* maxwell (the default) or finite-linear (check_branch: its keys) */
    ENUM("branch", "kind", BR(kind), branch_kinds),
    NUM("electrode", "thickness", K_DOUBLE, CFG(electrode_thickness_m), 0, INF, 0, 0, "m; 0 for a compliant electrode"),
    NUM("electrode", "density", K_DOUBLE, CFG(electrode_density_kg_per_m3), 0, INF, OPEN_LO, 0,
        "kg/m^3, of the electrode layers (with [inertia])"),
    ENUM("voltage", "waveform", CFG(voltage.waveform), waveforms),
    NUM("voltage", "peak", K_DOUBLE, CFG(voltage.peak_V), 0, INF, 0, 0, "V"),
    NUM("voltage", "ramp", K_DOUBLE, CFG(voltage.ramp_V_per_s), 0, INF, OPEN_LO, 0, "V/s"),
    NUM("voltage", "cycles", K_INT, CFG(voltage.cycles), 1, 100000000, 0, ZERO_UNSET, NULL),
    NUM("voltage", "frequency", K_DOUBLE, CFG(voltage.frequency_Hz), 0, INF, OPEN_LO, 0, "Hz"),
    NUM("voltage", "bipolar", K_BOOL, CFG(voltage.bipolar), 0, 1, 0, 0, NULL),
    NUM("voltage", "hold_high", K_DOUBLE, CFG(voltage.hold_high_s), 0, INF, 0, 0, "s"),
    NUM("voltage", "hold_low", K_DOUBLE, CFG(voltage.hold_low_s), 0, INF, 0, 0, "s"),
    NUM("voltage", "rise", K_DOUBLE, CFG(voltage.rise_s), 0, INF, OPEN_LO, 0, "s"),
    NUM("voltage", "hold", K_DOUBLE, CFG(voltage.hold_s), 0, INF, 0, 0, "s"),
    NUM("voltage", "file", K_STRING, CFG(voltage.file), 0, VSC_PATH_MAX, 0, 0, NULL),
    NUM("voltage", "period", K_DOUBLE, CFG(voltage.period_s), 0, INF, OPEN_LO, 0, "s"),
    /* sine, the bias-plus-signal form: V = offset + amplitude sin(2 pi f t) */
    NUM("voltage", "offset", K_DOUBLE, CFG(voltage.offset_V), -INF, INF, 0, 0, "V, the bias of a sine"),
    NUM("voltage", "amplitude", K_DOUBLE, CFG(voltage.amplitude_V), 0, INF, 0, 0, "V, the signal of a sine"),
    ENUM("solver", "method", CFG(solver.method), methods),
    NUM("solver", "rtol", K_DOUBLE, CFG(solver.rtol), 1e-14, 1e-2, 0, 0, NULL),
    NUM("solver", "atol", K_DOUBLE, CFG(solver.atol), 0, 1e-2, OPEN_LO, 0, "stretch"),
    NUM("solver", "max_steps", K_LONG, CFG(solver.max_steps), 100, 2000000000, 0, 0, NULL),
    NUM("solver", "samples_per_segment", K_INT, CFG(solver.samples_per_segment), 1, 1000000, 0, 0, NULL),
    ENUM("geometry", "shape", CFG(geometry.shape), shapes),
    NUM("geometry", "electrode_radius", K_DOUBLE, CFG(geometry.electrode_radius_m), 0, INF, OPEN_LO, 0,
        "m, prestretched state"),
    NUM("geometry", "ring_radius", K_DOUBLE, CFG(geometry.ring_radius_m), 0, INF, OPEN_LO, 0, "m, prestretched state"),
    /* 0: the model's default mesh */
    NUM("geometry", "elements", K_INT, CFG(geometry.elements), 2, 100000, 0, ZERO_UNSET, NULL),
    NUM("circuit", "resistance", K_DOUBLE, CFG(circuit.resistance_ohm), 0, INF, 0, 0, "ohm"),
    /* absent: the quasi-static model, unchanged */
    NUM("inertia", "density", K_DOUBLE, CFG(inertia.density_kg_per_m3), 0, INF, OPEN_LO, 0,
        "kg/m^3, of the elastomer (VHB about 960)"),
};
#define N_KEYS (sizeof key_table / sizeof key_table[0])

/* The spring keys: one sub-table relative to a vsc_spring, used by every
 * section that holds a spring (spring_sections). laws: the models that
 * read the key (bit 1 << vsc_spring_model); a key of another law is
 * refused by vsc_config_validate (except jlim under neo-hookean, the Gent
 * law's J -> infinity, so that model = neo-hookean can be swept over a
 * Gent preset), and only the law's keys are range-checked there. */
typedef struct spring_key {
  key_def def; /* section "spring", offset within vsc_spring */
  unsigned laws;
  const char *unit; /* "Pa" or "" */
  int term;         /* Ogden term 1 .. VSC_OGDEN_MAX_TERMS, 0 for the other keys */
} spring_key;

#define SP(field) offsetof(vsc_spring, field)
#define LAW(m) (1u << (m))
#define L_GENT LAW(VSC_SPRING_GENT)
#define L_NH LAW(VSC_SPRING_NEO_HOOKEAN)
#define L_MR LAW(VSC_SPRING_MOONEY_RIVLIN)
#define L_YEOH LAW(VSC_SPRING_YEOH)
#define L_OGDEN LAW(VSC_SPRING_OGDEN)
#define L_AB LAW(VSC_SPRING_ARRUDA_BOYCE)
/* key, field, range, open bounds, note; the laws that read it, its unit, the Ogden term */
#define SPRING_KEY(key, field, lo, hi, open, note, laws, unit, term) \
  { NUM("spring", key, K_DOUBLE, SP(field), lo, hi, open, 0, note), laws, unit, term }
#define OGDEN_TERM(n)                                                                                           \
  SPRING_KEY("mu" #n, ogden_mu_Pa[(n)-1], 0, INF, OPEN_LO,                                                      \
             "Pa: Ogden term " #n "'s share of the initial shear modulus; in W = sum 2 mu_p/alpha_p^2 (...) a " \
             "term stiffens for either sign of alpha_p when mu_p > 0",                                          \
             L_OGDEN, "Pa", n),                                                                                 \
      SPRING_KEY("alpha" #n, ogden_alpha[(n)-1], -50, 50, 0, "Ogden term " #n "'s exponent, nonzero", L_OGDEN, "", n)
static const spring_key spring_keys[] = {
    {ENUM("spring", "model", SP(model), spring_models), ~0u, "", 0},
    SPRING_KEY("mu", mu_Pa, 0, INF, OPEN_LO, "shear modulus, Pa", L_GENT | L_NH | L_AB, "Pa", 0),
    SPRING_KEY("jlim", jlim, 0, INF, OPEN_LO, "Gent limit of I1 - 3", L_GENT, "", 0),
    SPRING_KEY("c10", c10_Pa, 0, INF, OPEN_LO, "coefficient of I1 - 3, Pa", L_MR | L_YEOH, "Pa", 0),
    SPRING_KEY("c01", c01_Pa, 0, INF, 0,
               "Pa, coefficient of I2 - 3; 0 is neo-Hookean with mu = 2 c10; a negative c01 makes the stress fall "
               "at large strain",
               L_MR, "Pa", 0),
    SPRING_KEY("c20", c20_Pa, -INF, INF, 0, "Pa", L_YEOH, "Pa", 0),
    SPRING_KEY("c30", c30_Pa, 0, INF, 0, "Pa; with c30 < 0 the stress falls at large strain", L_YEOH, "Pa", 0),
    OGDEN_TERM(1),
    OGDEN_TERM(2),
    OGDEN_TERM(3),
    OGDEN_TERM(4),
    OGDEN_TERM(5),
    OGDEN_TERM(6),
    SPRING_KEY("lambda_lock", lambda_lock, 1, 1e4, OPEN_LO, "Arruda-Boyce locking stretch of the chains", L_AB, "", 0),
};
#define N_SPRING_KEYS (sizeof spring_keys / sizeof spring_keys[0])

/* Sections holding a spring, and where it lives in their base struct
 * (vsc_config, or vsc_branch for [branch.NAME]). */
static const struct {
  const char *section;
  size_t offset;
} spring_sections[] = {{"equilibrium", CFG(equilibrium)}, {"branch", BR(spring)}, {"electrode", CFG(electrode)}};
#undef NUM
#undef ENUM
#undef CFG
#undef BR

static int spring_section(const char *table_section, size_t *offset) {
  for (size_t i = 0; i < sizeof spring_sections / sizeof spring_sections[0]; i++) {
    if (strcmp(spring_sections[i].section, table_section) == 0) {
      if (offset) {
        *offset = spring_sections[i].offset;
      }
      return 1;
    }
  }
  return 0;
}

static const char *const section_names[] = {"elastomer", "equilibrium", "branch.NAME", "electrode", "voltage",
                                            "solver",    "geometry",    "circuit",     "inertia",   NULL};
#define N_SECTIONS (sizeof section_names / sizeof section_names[0] - 1)

static void join(const char *const *words, size_t n_words, char *buf, size_t n) {
  buf[0] = '\0';
  size_t used = 0;
  for (size_t i = 0; i < n_words && used + 2 < n; i++) {
    const int w = snprintf(buf + used, n - used, "%s%s", i ? ", " : "", words[i]);
    if (w < 0) {
      break;
    }
    used += (size_t)w;
  }
}

/* Keys of a table section (the spring keys included), for messages. */
static size_t section_keys(const char *table_section, const char **out, size_t max) {
  size_t n = 0;
  for (size_t i = 0; i < N_KEYS && n < max; i++) {
    if (strcmp(key_table[i].section, table_section) == 0) {
      out[n++] = key_table[i].key;
    }
  }
  if (spring_section(table_section, NULL)) {
    for (size_t i = 0; i < N_SPRING_KEYS && n < max; i++) {
      out[n++] = spring_keys[i].def.key;
    }
  }
  return n;
}

/* "mu, jlim": the keys of a spring law, for messages. */
static void law_keys(vsc_spring_model model, char *buf, size_t n) {
  const char *words[N_SPRING_KEYS];
  size_t k = 0;
  for (size_t i = 1; i < N_SPRING_KEYS; i++) {
    if (spring_keys[i].laws & LAW(model)) {
      words[k++] = spring_keys[i].def.key;
    }
  }
  if (model == VSC_SPRING_OGDEN) {
    snprintf(buf, n, "mu1, alpha1, ... up to mu%d, alpha%d", VSC_OGDEN_MAX_TERMS, VSC_OGDEN_MAX_TERMS);
    return;
  }
  join(words, k, buf, n);
}

/* ---- ranges ------------------------------------------------------------- */

static int read_number(const key_def *k, const void *base, double *v);

static int is_number(const key_def *k) {
  return k->type == K_DOUBLE || k->type == K_INT || k->type == K_LONG || k->type == K_BOOL;
}

static int in_range(const key_def *k, double v) {
  const int lo_ok = (k->open & OPEN_LO) ? v > k->lo : v >= k->lo;
  const int hi_ok = (k->open & OPEN_HI) ? v < k->hi : v <= k->hi;
  return lo_ok && hi_ok;
}

/* "> 0", "in [1e-14, 0.01]", "between 1 and 100000000". */
static void describe_range(const key_def *k, char *buf, size_t n) {
  if (k->type != K_DOUBLE) {
    if (isinf(k->hi)) {
      snprintf(buf, n, ">= %.0f", k->lo);
    } else {
      snprintf(buf, n, "between %.0f and %.0f", k->lo, k->hi);
    }
  } else if (isinf(k->hi)) {
    snprintf(buf, n, "%s %.6g", (k->open & OPEN_LO) ? ">" : ">=", k->lo);
  } else if (isinf(k->lo)) {
    snprintf(buf, n, "%s %.6g", (k->open & OPEN_HI) ? "<" : "<=", k->hi);
  } else {
    snprintf(buf, n, "in %c%.4g, %.4g%c", (k->open & OPEN_LO) ? '(' : '[', k->lo, k->hi,
             (k->open & OPEN_HI) ? ')' : ']');
  }
}

/* "dotted = value: must be RANGE (note)". */
static int range_error(const key_def *k, const char *dotted, double v, vsc_error *err) {
  char range[96];
  describe_range(k, range, sizeof range);
  char value[40];
  if (k->type == K_DOUBLE) {
    snprintf(value, sizeof value, "%g", v);
  } else {
    snprintf(value, sizeof value, "%.0f", v);
  }
  return vsc_error_set(err, VSC_EINVAL, dotted, "%s = %s: must be %s%s%s%s", dotted, value, range, k->note ? " (" : "",
                       k->note ? k->note : "", k->note ? ")" : "");
}

static int parse_double(const key_def *k, const char *dotted, const char *value, double *out, vsc_error *err) {
  errno = 0;
  char *end = NULL;
  const double v = strtod(value, &end);
  while (end && isspace((unsigned char)*end)) {
    end++;
  }
  if (end == value || (end && *end != '\0')) {
    return vsc_error_set(err, VSC_EINVAL, dotted, "%s = '%s': expected a number", dotted, value);
  }
  if (!isfinite(v)) {
    return vsc_error_set(err, VSC_EINVAL, dotted, "%s = '%s': must be a finite number", dotted, value);
  }
  if (!in_range(k, v)) {
    return range_error(k, dotted, v, err);
  }
  *out = v;
  return VSC_OK;
}

static int parse_long(const key_def *k, const char *dotted, const char *value, long *out, vsc_error *err) {
  errno = 0;
  char *end = NULL;
  long v = strtol(value, &end, 10);
  while (end && isspace((unsigned char)*end)) {
    end++;
  }
  if (end == value || (end && *end != '\0') || errno == ERANGE) {
    /* a whole number written as a real ("1e3", "30.0") is that number, so
     * that "1e9" is told its range rather than "not a whole number" */
    char *rend = NULL;
    const double d = strtod(value, &rend);
    while (rend && isspace((unsigned char)*rend)) {
      rend++;
    }
    if (rend == value || *rend != '\0' || !isfinite(d) || d != floor(d)) {
      return vsc_error_set(err, VSC_EINVAL, dotted, "%s = '%s': expected a whole number", dotted, value);
    }
    if (!in_range(k, d)) {
      return range_error(k, dotted, d, err);
    }
    v = (long)d;
  }
  if (!in_range(k, (double)v)) {
    return range_error(k, dotted, (double)v, err);
  }
  *out = v;
  return VSC_OK;
}

static int parse_enum(const key_def *k, const char *dotted, const char *value, int *out, vsc_error *err) {
  for (const enum_name *e = k->names; e->name; e++) {
    if (strcmp(e->name, value) == 0) {
      *out = e->value;
      return VSC_OK;
    }
  }
  const char *words[16];
  size_t n = 0;
  for (const enum_name *e = k->names; e->name && n < 16; e++) {
    words[n++] = e->name;
  }
  char list[160];
  char hint[96];
  join(words, n, list, sizeof list);
  vsc_did_you_mean(value, words, n, hint, sizeof hint);
  return vsc_error_set(err, VSC_EINVAL, dotted, "%s = '%s': expected one of %s%s", dotted, value, list, hint);
}

static int parse_bool(const char *dotted, const char *value, int *out, vsc_error *err) {
  static const char *const yes[] = {"true", "yes", "on", "1"};
  static const char *const no[] = {"false", "no", "off", "0"};
  for (size_t i = 0; i < sizeof yes / sizeof yes[0]; i++) {
    if (strcmp(value, yes[i]) == 0) {
      *out = 1;
      return VSC_OK;
    }
    if (strcmp(value, no[i]) == 0) {
      *out = 0;
      return VSC_OK;
    }
  }
  return vsc_error_set(err, VSC_EINVAL, dotted, "%s = '%s': expected true or false", dotted, value);
}

/* Store text into the field k describes, at base. */
static int store(const key_def *k, void *base, const char *dotted, const char *value, vsc_error *err) {
  char *field = (char *)base + k->offset;
  int rc = VSC_OK;
  switch (k->type) {
  case K_DOUBLE: {
    double v = 0.0;
    if ((rc = parse_double(k, dotted, value, &v, err)) == VSC_OK) {
      memcpy(field, &v, sizeof v);
    }
    break;
  }
  case K_INT:
  case K_LONG: {
    long v = 0;
    if ((rc = parse_long(k, dotted, value, &v, err)) == VSC_OK) {
      if (k->type == K_INT) {
        const int iv = (int)v;
        memcpy(field, &iv, sizeof iv);
      } else {
        memcpy(field, &v, sizeof v);
      }
    }
    break;
  }
  case K_ENUM: {
    int v = 0;
    if ((rc = parse_enum(k, dotted, value, &v, err)) == VSC_OK) {
      memcpy(field, &v, sizeof v); /* every vsc_* enum is int-sized */
    }
    break;
  }
  case K_BOOL: {
    int v = 0;
    if ((rc = parse_bool(dotted, value, &v, err)) == VSC_OK) {
      memcpy(field, &v, sizeof v);
    }
    break;
  }
  case K_STRING: {
    const size_t len = strlen(value);
    if (len == 0 || len >= (size_t)k->hi) {
      rc = vsc_error_set(err, VSC_EINVAL, dotted, "%s: expected a non-empty text of at most %.0f characters", dotted,
                         k->hi - 1);
    } else {
      memcpy(field, value, len + 1);
    }
    break;
  }
  }
  return rc;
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

static vsc_branch *find_branch(const vsc_config *cfg, const char *name) {
  for (int b = 0; b < cfg->n_branches; b++) {
    if (strcmp(cfg->branch[b].name, name) == 0) {
      return (vsc_branch *)&cfg->branch[b];
    }
  }
  return NULL;
}

/* Look a key up: the row, and in *extra the offset of the struct its
 * offset is relative to inside the section's base (vsc_config, or
 * vsc_branch for [branch.NAME]): 0, or the spring's for a spring key. */
static const key_def *lookup(const char *section, const char *key, const char **table_section, size_t *extra) {
  *table_section = strncmp(section, "branch.", 7) == 0 ? "branch" : section;
  *extra = 0;
  if (strcmp(section, "branch") == 0) {
    return NULL; /* the "branch" rows need a [branch.NAME] */
  }
  for (size_t i = 0; i < N_KEYS; i++) {
    if (strcmp(key_table[i].section, *table_section) == 0 && strcmp(key_table[i].key, key) == 0) {
      return &key_table[i];
    }
  }
  if (spring_section(*table_section, extra)) {
    for (size_t i = 0; i < N_SPRING_KEYS; i++) {
      if (strcmp(spring_keys[i].def.key, key) == 0) {
        return &spring_keys[i].def;
      }
    }
  }
  return NULL;
}

/* VSC_EUNKNOWN_SECTION for [section], with a did-you-mean; key names the
 * error (the dotted key of a vsc_config_set(), or the section). */
static int unknown_section(const char *section, const char *key, vsc_error *err) {
  char hint[256];
  char list[200];
  hint[0] = '\0';
  const char *dot = strchr(section, '.');
  if (strcmp(section, "branch") == 0) {
    snprintf(hint, sizeof hint, " (a branch section is [branch.NAME], e.g. [branch.beta])");
  } else if (strncmp(section, "dataset.", 8) == 0 && section[8] != '\0') {
    snprintf(hint, sizeof hint,
             ": a fit's dataset, read by `viscodea fit` only; a configuration to simulate has no "
             "[dataset.*] sections (`viscodea fit -o` writes the fitted one without them, or drop them "
             "with --unset %s)",
             section);
  } else if (dot != NULL && dot != section && dot[1] != '\0') {
    /* [datset.x]: a misspelt prefix of a section with a name */
    static const char *const named[] = {"branch", "dataset"};
    char prefix[96];
    snprintf(prefix, sizeof prefix, "%.*s", (int)(dot - section), section);
    for (size_t i = 0; i < sizeof named / sizeof named[0]; i++) {
      if (vsc_edit_distance(prefix, named[i]) <= 2) {
        snprintf(hint, sizeof hint, " (did you mean '%s.%s'?)", named[i], dot + 1);
        break;
      }
    }
  } else {
    vsc_did_you_mean(section, section_names, N_SECTIONS, hint, sizeof hint);
  }
  join(section_names, N_SECTIONS, list, sizeof list);
  return vsc_error_set(err, VSC_EUNKNOWN_SECTION, key, "unknown section [%s]%s; known sections: %s", section, hint,
                       list);
}

static int unknown(const char *section, const char *key, const char *table_section, vsc_error *err) {
  char dotted[96];
  snprintf(dotted, sizeof dotted, "%s.%s", section, key);
  const char *words[48];
  const size_t n = section_keys(table_section, words, 48);
  if (n == 0 || strcmp(section, "branch") == 0) {
    return unknown_section(section, dotted, err);
  }
  char hint[96];
  char list[200];
  vsc_did_you_mean(key, words, n, hint, sizeof hint);
  if (spring_section(table_section, NULL)) {
    /* the section's own keys, then the spring's by law */
    const char *own[8];
    size_t n_own = 0;
    for (size_t i = 0; i < N_KEYS && n_own < 8; i++) {
      if (strcmp(key_table[i].section, table_section) == 0) {
        own[n_own++] = key_table[i].key;
      }
    }
    char laws[256];
    size_t used = 0;
    laws[0] = '\0';
    for (int m = 0; m < VSC_SPRING_N_MODELS; m++) {
      char keys[96];
      law_keys((vsc_spring_model)m, keys, sizeof keys);
      const int w = snprintf(laws + used, sizeof laws - used, "%s%s: %s", m ? "; " : "",
                             vsc_spring_model_name((vsc_spring_model)m), keys);
      if (w < 0 || (size_t)w >= sizeof laws - used) {
        break;
      }
      used += (size_t)w;
    }
    join(own, n_own, list, sizeof list);
    return vsc_error_set(err, VSC_EUNKNOWN_KEY, dotted,
                         "unknown key '%s' in [%s]%s; known keys: %s%smodel and, by model, %s", key, section, hint,
                         list, n_own ? ", " : "", laws);
  }
  join(words, n, list, sizeof list);
  return vsc_error_set(err, VSC_EUNKNOWN_KEY, dotted, "unknown key '%s' in [%s]%s; known keys: %s", key, section, hint,
                       list);
}

/* [branch.NAME]: the branch, created (model gent, keys unset) when new. */
static int branch_of(vsc_config *cfg, const char *section, const char *key, vsc_branch **out, vsc_error *err) {
  const char *name = section + 7;
  if (!valid_branch_name(name)) {
    return vsc_error_set(err, VSC_EINVAL, key, "[%s]: a branch name is 1 to %d letters, digits, '_' or '-'", section,
                         VSC_NAME_MAX - 1);
  }
  vsc_branch *br = find_branch(cfg, name);
  if (br == NULL) {
    if (cfg->n_branches >= VSC_MAX_BRANCHES) {
      return vsc_error_set(err, VSC_EINVAL, key, "[%s]: at most %d branches", section, VSC_MAX_BRANCHES);
    }
    br = &cfg->branch[cfg->n_branches++];
    memset(br, 0, sizeof *br);
    snprintf(br->name, sizeof br->name, "%s", name);
    spring_unset(&br->spring);
    br->tau_s = NAN;
    br->viscosity_Pa_s = NAN;
    br->kind = VSC_BRANCH_MAXWELL;
  }
  *out = br;
  return VSC_OK;
}

/* The keys of a finite-linear branch, for messages. */
#define FL_KEYS "kind, mu (its modulus G, Pa), tau (s)"

/* A key of [branch.NAME]. A finite-linear branch has no spring law: its
 * model is refused, and kind = finite-linear after a model other than
 * neo-Hookean (the law of its instantaneous response) is refused too; the
 * kind makes the spring neo-Hookean, so that --set ...kind=maxwell turns
 * it into the maxwell branch of the same modulus. (A "model = gent" line
 * before the kind is refused by vsc_ini_config(), which sees the line.) */
static int set_branch_key(vsc_branch *br, const key_def *k, size_t extra, const char *section, const char *dotted,
                          const char *value, vsc_error *err) {
  const int of_spring = extra == offsetof(vsc_branch, spring);
  if (of_spring && strcmp(k->key, "model") == 0 && br->kind == VSC_BRANCH_FINITE_LINEAR) {
    return vsc_error_set(err, VSC_EINVAL, dotted,
                         "%s = %s: a finite-linear branch has no spring law (its keys: " FL_KEYS
                         "); remove the model, or set %s.kind = maxwell",
                         dotted, value, section);
  }
  const vsc_branch_kind before = br->kind;
  const int rc = store(k, (char *)br + extra, dotted, value, err);
  if (rc != VSC_OK || of_spring || strcmp(k->key, "kind") != 0 || br->kind != VSC_BRANCH_FINITE_LINEAR) {
    return rc;
  }
  const vsc_spring_model m = br->spring.model;
  if (m != VSC_SPRING_GENT && m != VSC_SPRING_NEO_HOOKEAN) {
    br->kind = before;
    return vsc_error_set(err, VSC_EINVAL, dotted,
                         "%s = finite-linear: the branch has model = %s, but a finite-linear branch has no spring "
                         "law (its keys: " FL_KEYS ")",
                         dotted, vsc_spring_model_name(m));
  }
  br->spring.model = VSC_SPRING_NEO_HOOKEAN;
  return VSC_OK;
}

int vsc_config_set(vsc_config *cfg, const char *section, const char *key, const char *value, vsc_error *err) {
  if (cfg == NULL || section == NULL || key == NULL || value == NULL) {
    return vsc_error_set(err, VSC_EINVAL, "", "vsc_config_set: NULL argument");
  }
  char dotted[96];
  snprintf(dotted, sizeof dotted, "%s.%s", section, key);
  const char *table_section = NULL;
  size_t extra = 0;
  const key_def *k = lookup(section, key, &table_section, &extra);
  if (k == NULL) {
    return unknown(section, key, table_section, err);
  }
  if (strcmp(table_section, "branch") != 0) {
    return store(k, (char *)cfg + extra, dotted, value, err);
  }
  vsc_branch *br = NULL;
  const int rc = branch_of(cfg, section, dotted, &br, err);
  return rc != VSC_OK ? rc : set_branch_key(br, k, extra, section, dotted, value, err);
}

int vsc_config_declare_section(vsc_config *cfg, const char *section, vsc_error *err) {
  if (cfg == NULL || section == NULL) {
    return vsc_error_set(err, VSC_EINVAL, "", "vsc_config_declare_section: NULL argument");
  }
  if (strncmp(section, "branch.", 7) == 0) {
    vsc_branch *br = NULL;
    return branch_of(cfg, section, section, &br, err);
  }
  for (size_t i = 0; i < N_SECTIONS; i++) {
    if (strcmp(section, section_names[i]) == 0 && strchr(section, '.') == NULL) {
      return VSC_OK;
    }
  }
  return unknown_section(section, section, err);
}

/* Split "a.b.c" at the last dot into section "a.b" and key "c". */
static int split_key(const char *dotted, char *section, size_t ns, char *key, size_t nk, vsc_error *err) {
  const char *dot = dotted ? strrchr(dotted, '.') : NULL;
  if (dot == NULL || dot == dotted || dot[1] == '\0' || (size_t)(dot - dotted) >= ns || strlen(dot + 1) >= nk) {
    return vsc_error_set(err, VSC_EINVAL, dotted ? dotted : "", "'%s': expected SECTION.KEY",
                         dotted ? dotted : "(null)");
  }
  memcpy(section, dotted, (size_t)(dot - dotted));
  section[dot - dotted] = '\0';
  snprintf(key, nk, "%s", dot + 1);
  return VSC_OK;
}

/* A key's row and the address of its value. */
static int key_field(const vsc_config *cfg, const char *dotted_key, const key_def **k, const char **field,
                     vsc_error *err) {
  char section[96];
  char key[48];
  int rc = split_key(dotted_key, section, sizeof section, key, sizeof key, err);
  if (rc != VSC_OK) {
    return rc;
  }
  const char *table_section = NULL;
  size_t extra = 0;
  *k = lookup(section, key, &table_section, &extra);
  if (*k == NULL) {
    return unknown(section, key, table_section, err);
  }
  const void *base = cfg;
  if (strcmp(table_section, "branch") == 0) {
    base = find_branch(cfg, section + 7);
    if (base == NULL) {
      return vsc_error_set(err, VSC_EUNKNOWN_KEY, dotted_key, "%s: the configuration has no [%s] section", dotted_key,
                           section);
    }
  }
  *field = (const char *)base + extra + (*k)->offset;
  return VSC_OK;
}

/* The numeric key's row and the address of its value. */
static int numeric_field(const vsc_config *cfg, const char *dotted_key, const key_def **k, const char **field,
                         vsc_error *err) {
  const int rc = key_field(cfg, dotted_key, k, field, err);
  if (rc == VSC_OK && !is_number(*k)) {
    return vsc_error_set(err, VSC_EINVAL, dotted_key, "%s is not a numeric key", dotted_key);
  }
  return rc;
}

int vsc_config_get_text(const vsc_config *cfg, const char *dotted_key, char *buf, size_t n, vsc_error *err) {
  if (cfg == NULL || buf == NULL || n == 0) {
    return vsc_error_set(err, VSC_EINVAL, "", "vsc_config_get_text: NULL argument");
  }
  const key_def *k = NULL;
  const char *field = NULL;
  int rc = key_field(cfg, dotted_key, &k, &field, err);
  if (rc != VSC_OK) {
    return rc;
  }
  int w = 0;
  if (k->type == K_STRING) {
    w = snprintf(buf, n, "%s", field);
  } else if (k->type == K_ENUM) {
    int v = 0;
    memcpy(&v, field, sizeof v);
    const enum_name *e = k->names;
    while (e->name && e->value != v) {
      e++;
    }
    w = snprintf(buf, n, "%s", e->name ? e->name : "?");
  } else if (k->type == K_BOOL) {
    int v = 0;
    memcpy(&v, field, sizeof v);
    w = snprintf(buf, n, "%s", v ? "true" : "false");
  } else {
    double v = 0.0;
    read_number(k, (const char *)field - k->offset, &v);
    char text[40];
    /* the fewest digits that read back as the same double */
    for (int digits = 1; digits <= 17; digits++) {
      snprintf(text, sizeof text, "%.*g", digits, v);
      if (strtod(text, NULL) == v || isnan(v)) {
        break;
      }
    }
    if (strchr(text, 'e') != NULL && v == floor(v) && fabs(v) < 1e15) {
      snprintf(text, sizeof text, "%.0f", v); /* 150, not 1.5e+02 */
    }
    w = snprintf(buf, n, "%s", text);
  }
  if (w < 0 || (size_t)w >= n) {
    return vsc_error_set(err, VSC_EINVAL, dotted_key, "%s: the value does not fit in %zu bytes", dotted_key, n);
  }
  return VSC_OK;
}

int vsc_config_set_number(vsc_config *cfg, const char *dotted_key, double value, vsc_error *err) {
  const key_def *k = NULL;
  const char *field = NULL;
  int rc = numeric_field(cfg, dotted_key, &k, &field, err);
  if (rc != VSC_OK) {
    return rc;
  }
  char text[40];
  if (k->type == K_BOOL) {
    if (value != 0.0 && value != 1.0) {
      return vsc_error_set(err, VSC_EINVAL, dotted_key, "%s = %.17g: expected 0 or 1", dotted_key, value);
    }
    snprintf(text, sizeof text, "%.0f", value);
  } else if (k->type != K_DOUBLE) {
    if (value != floor(value) || fabs(value) > 1e15) {
      return vsc_error_set(err, VSC_EINVAL, dotted_key, "%s = %.17g: expected a whole number", dotted_key, value);
    }
    snprintf(text, sizeof text, "%.0f", value);
  } else {
    snprintf(text, sizeof text, "%.17g", value);
  }
  return store(k, (char *)field - k->offset, dotted_key, text, err);
}

int vsc_config_get_number(const vsc_config *cfg, const char *dotted_key, double *value, vsc_error *err) {
  const key_def *k = NULL;
  const char *field = NULL;
  int rc = numeric_field(cfg, dotted_key, &k, &field, err);
  if (rc != VSC_OK) {
    return rc;
  }
  if (k->type == K_DOUBLE) {
    memcpy(value, field, sizeof *value);
  } else if (k->type == K_INT || k->type == K_BOOL) {
    int v = 0;
    memcpy(&v, field, sizeof v);
    *value = v;
  } else {
    long v = 0;
    memcpy(&v, field, sizeof v);
    *value = (double)v;
  }
  return VSC_OK;
}

/* ---- validation ------------------------------------------------------- */

/* The value of a numeric row at base, as a double; 0 when unset (NaN
 * double, or 0 for a ZERO_UNSET integer). */
static int read_number(const key_def *k, const void *base, double *v) {
  const char *field = (const char *)base + k->offset;
  if (k->type == K_DOUBLE) {
    memcpy(v, field, sizeof *v);
    return !isnan(*v) && !((k->flags & ZERO_UNSET) && *v == 0.0);
  }
  if (k->type == K_LONG) {
    long l = 0;
    memcpy(&l, field, sizeof l);
    *v = (double)l;
  } else {
    int i = 0;
    memcpy(&i, field, sizeof i);
    *v = i;
  }
  return !(k->flags & ZERO_UNSET) || *v != 0.0;
}

/* Every set value of the rows of table_section at base inside its range
 * (what vsc_config_set() checks, for a configuration filled in directly),
 * every enum one of its names. prefix names the section in keys. */
static int check_rows(const char *table_section, const char *prefix, const void *base, vsc_error *err) {
  for (size_t i = 0; i < N_KEYS; i++) {
    const key_def *k = &key_table[i];
    if (strcmp(k->section, table_section) != 0) {
      continue;
    }
    /* the key's name is formatted for an error only (a valid
     * configuration is checked at every run) */
    char dotted[96];
    if (k->type == K_ENUM) {
      int v = 0;
      memcpy(&v, (const char *)base + k->offset, sizeof v);
      const enum_name *e = k->names;
      while (e->name && e->value != v) {
        e++;
      }
      if (e->name == NULL) {
        snprintf(dotted, sizeof dotted, "%s.%s", prefix, k->key);
        return vsc_error_set(err, VSC_EINVAL, dotted, "%s: unknown value %d", dotted, v);
      }
      continue;
    }
    double v = 0.0;
    if (is_number(k) && read_number(k, base, &v) && !in_range(k, v)) {
      snprintf(dotted, sizeof dotted, "%s.%s", prefix, k->key);
      return range_error(k, dotted, v, err);
    }
  }
  size_t off = 0;
  if (spring_section(table_section, &off)) {
    const vsc_spring *sp = (const vsc_spring *)((const char *)base + off);
    char dotted[112];
    if (!((int)sp->model >= 0 && (int)sp->model < VSC_SPRING_N_MODELS)) {
      snprintf(dotted, sizeof dotted, "%s.model", prefix);
      return vsc_error_set(err, VSC_EINVAL, dotted, "%s: unknown value %d", dotted, (int)sp->model);
    }
    /* the law's own keys (another law's are refused by check_spring) */
    const int terms = vsc_spring_ogden_terms(sp);
    for (size_t i = 1; i < N_SPRING_KEYS; i++) {
      const spring_key *k = &spring_keys[i];
      double v = 0.0;
      if ((k->laws & LAW(sp->model)) && k->term <= terms && read_number(&k->def, sp, &v) && !in_range(&k->def, v)) {
        snprintf(dotted, sizeof dotted, "%s.%s", prefix, k->def.key);
        return range_error(&k->def, dotted, v, err);
      }
    }
  }
  return VSC_OK;
}

static int check_ranges(const vsc_config *cfg, vsc_error *err) {
  static const char *const plain[] = {"elastomer", "equilibrium", "electrode", "voltage",
                                      "solver",    "geometry",    "circuit",   "inertia"};
  for (size_t i = 0; i < sizeof plain / sizeof plain[0]; i++) {
    const int rc = check_rows(plain[i], plain[i], cfg, err);
    if (rc != VSC_OK) {
      return rc;
    }
    if (i == 1) { /* the branches come after [equilibrium], as in a file */
      for (int b = 0; b < cfg->n_branches; b++) {
        char section[96];
        snprintf(section, sizeof section, "branch.%s", cfg->branch[b].name);
        const int brc = check_rows("branch", section, &cfg->branch[b], err);
        if (brc != VSC_OK) {
          return brc;
        }
      }
    }
  }
  return VSC_OK;
}

static int need(double v, const char *key, vsc_error *err) {
  if (isnan(v)) {
    return vsc_error_set(err, VSC_EMISSING, key, "missing required key %s", key);
  }
  return VSC_OK;
}

/* A spring key's value in s (NaN for a key that is not a number). */
static double spring_value(const vsc_spring *s, const spring_key *k) {
  double v = NAN;
  if (k->def.type == K_DOUBLE) {
    memcpy(&v, (const char *)s + k->def.offset, sizeof v);
  }
  return v;
}

/* A required spring key (its range is the table's). */
static int need_spring(double v, const char *section, const char *key, vsc_error *err) {
  if (!isnan(v)) {
    return VSC_OK;
  }
  char dotted[112];
  snprintf(dotted, sizeof dotted, "%s.%s", section, key);
  return need(v, dotted, err);
}

/* Yeoh: dW/dI1 = c10 + 2 c20 x + 3 c30 x^2 > 0 for every x = I1 - 3 >= 0,
 * so that the spring stiffens in every deformation (c10 > 0 and c30 >= 0
 * are the table's ranges). */
static int check_yeoh(const vsc_spring *s, const char *section, vsc_error *err) {
  int rc = need_spring(s->c10_Pa, section, "c10", err);
  if (rc != VSC_OK) {
    return rc;
  }
  const double c20 = isnan(s->c20_Pa) ? 0.0 : s->c20_Pa;
  const double c30 = isnan(s->c30_Pa) ? 0.0 : s->c30_Pa;
  if (c20 < 0.0 && !(c20 * c20 < 3.0 * s->c10_Pa * c30)) {
    char key[112];
    snprintf(key, sizeof key, "%s.c20", section);
    return vsc_error_set(err, VSC_EINVAL, key,
                         "%s = %g: dW/dI1 = c10 + 2 c20 (I1-3) + 3 c30 (I1-3)^2 turns negative; a negative c20 "
                         "needs c20^2 < 3 c10 c30 = %g Pa^2",
                         key, c20, 3.0 * s->c10_Pa * c30);
  }
  return VSC_OK;
}

/* Ogden: 1 to 6 terms numbered without gaps, each with mu_p (> 0, the
 * table's range) and a nonzero alpha_p. */
static int check_ogden(const vsc_spring *s, const char *section, vsc_error *err) {
  const int n = vsc_spring_ogden_terms(s);
  char key[112];
  if (n == 0) {
    snprintf(key, sizeof key, "%s.mu1", section);
    return vsc_error_set(err, VSC_EMISSING, key, "missing required key %s (model = ogden: mu1, alpha1, ...)", key);
  }
  for (int p = 0; p < n; p++) {
    snprintf(key, sizeof key, "%s.mu%d", section, p + 1);
    int rc = need(s->ogden_mu_Pa[p], key, err);
    if (rc != VSC_OK) {
      return rc;
    }
    snprintf(key, sizeof key, "%s.alpha%d", section, p + 1);
    if ((rc = need(s->ogden_alpha[p], key, err)) != VSC_OK) {
      return rc;
    }
    if (s->ogden_alpha[p] == 0.0) {
      return vsc_error_set(err, VSC_EINVAL, key, "%s = 0: must be nonzero (Ogden term %d's exponent)", key, p + 1);
    }
  }
  for (int p = n + 1; p < VSC_OGDEN_MAX_TERMS; p++) {
    if (vsc_spring_given(s->ogden_mu_Pa[p]) || vsc_spring_given(s->ogden_alpha[p])) {
      snprintf(key, sizeof key, "%s.%s%d", section, vsc_spring_given(s->ogden_mu_Pa[p]) ? "mu" : "alpha", p + 1);
      return vsc_error_set(err, VSC_EINVAL, key,
                           "%s: Ogden term %d is given without term %d (terms are numbered 1, 2, ... without gaps)",
                           key, p + 1, n + 1);
    }
  }
  return VSC_OK;
}

/* I1 - 3 under equibiaxial stretch a. */
static double i1m3_equibiaxial(double a) {
  const double a2 = a * a;
  return 2.0 * a2 + 1.0 / (a2 * a2) - 3.0;
}

/* A required spring key above the value of what it limits at rest. */
static int above_at_rest(double v, const char *section, const char *name, double bound, const char *what,
                         double stretch_at_rest, vsc_error *err) {
  if (v > bound) { /* (NaN, a missing key, is not) */
    return VSC_OK;
  }
  char key[112];
  snprintf(key, sizeof key, "%s.%s", section, name);
  const int rc = need(v, key, err);
  if (rc != VSC_OK) {
    return rc;
  }
  return vsc_error_set(err, VSC_EINVAL, key,
                       "%s = %g: must be > %.6g, the %s this spring already has at rest (stretch %.6g)", key, v, bound,
                       what, stretch_at_rest);
}

/* A spring: no key of another law, the law's required keys, and the
 * ranges that depend on the stretch at rest: a Gent limit above the
 * invariant I1 - 3 the spring already has, an Arruda-Boyce lock above its
 * chain stretch. */
static int check_spring(const vsc_spring *s, const char *section, double stretch_at_rest, vsc_error *err) {
  char key[112];
  for (size_t i = 1; i < N_SPRING_KEYS; i++) {
    const spring_key *k = &spring_keys[i];
    if ((k->laws & LAW(s->model)) || !vsc_spring_given(spring_value(s, k)) ||
        (s->model == VSC_SPRING_NEO_HOOKEAN && k->laws == L_GENT)) {
      continue;
    }
    char keys[96];
    law_keys(s->model, keys, sizeof keys);
    snprintf(key, sizeof key, "%s.%s", section, k->def.key);
    return vsc_error_set(err, VSC_EINVAL, key, "%s = %g: not a key of model = %s (its keys: %s)", key,
                         spring_value(s, k), vsc_spring_model_name(s->model), keys);
  }
  int rc = VSC_OK;
  const double inv = i1m3_equibiaxial(stretch_at_rest);
  switch (s->model) {
  case VSC_SPRING_GENT:
  case VSC_SPRING_NEO_HOOKEAN:
    if ((rc = need_spring(s->mu_Pa, section, "mu", err)) != VSC_OK || s->model == VSC_SPRING_NEO_HOOKEAN) {
      return rc;
    }
    return above_at_rest(s->jlim, section, "jlim", inv, "invariant I1 - 3", stretch_at_rest, err);
  case VSC_SPRING_MOONEY_RIVLIN:
    if ((rc = need_spring(s->c10_Pa, section, "c10", err)) != VSC_OK) {
      return rc;
    }
    return need_spring(s->c01_Pa, section, "c01", err);
  case VSC_SPRING_YEOH:
    return check_yeoh(s, section, err);
  case VSC_SPRING_OGDEN:
    return check_ogden(s, section, err);
  case VSC_SPRING_ARRUDA_BOYCE: {
    if ((rc = need_spring(s->mu_Pa, section, "mu", err)) != VSC_OK) {
      return rc;
    }
    /* locked where lambda_bar = sqrt(I1/3) reaches lambda_L */
    return above_at_rest(s->lambda_lock, section, "lambda_lock", sqrt((inv + 3.0) / 3.0), "chain stretch sqrt(I1/3)",
                         stretch_at_rest, err);
  }
  }
  return VSC_OK;
}

/* A finite-linear branch: mu (G) and tau, no spring law (its spring is
 * the neo-Hookean one of mu, or the unset default), no other spring key,
 * no viscosity. */
static int check_finite_linear(const vsc_branch *br, const char *section, vsc_error *err) {
  char key[112];
  const vsc_spring *s = &br->spring;
  if (s->model != VSC_SPRING_NEO_HOOKEAN && s->model != VSC_SPRING_GENT) {
    snprintf(key, sizeof key, "%s.model", section);
    return vsc_error_set(err, VSC_EINVAL, key,
                         "%s = %s: a finite-linear branch has no spring law (its keys: " FL_KEYS ")", key,
                         vsc_spring_model_name(s->model));
  }
  for (size_t i = 1; i < N_SPRING_KEYS; i++) {
    const spring_key *k = &spring_keys[i];
    if (strcmp(k->def.key, "mu") == 0 || !vsc_spring_given(spring_value(s, k))) {
      continue;
    }
    snprintf(key, sizeof key, "%s.%s", section, k->def.key);
    return vsc_error_set(err, VSC_EINVAL, key, "%s = %g: not a key of kind = finite-linear (its keys: " FL_KEYS ")",
                         key, spring_value(s, k));
  }
  if (vsc_spring_given(br->viscosity_Pa_s)) {
    snprintf(key, sizeof key, "%s.viscosity", section);
    return vsc_error_set(err, VSC_EINVAL, key,
                         "%s = %g: not a key of kind = finite-linear (its keys: " FL_KEYS
                         "; its relaxation is given by tau)",
                         key, br->viscosity_Pa_s);
  }
  int rc = need_spring(s->mu_Pa, section, "mu", err);
  if (rc != VSC_OK) {
    return rc;
  }
  snprintf(key, sizeof key, "%s.tau", section);
  if ((rc = need(br->tau_s, key, err)) != VSC_OK) {
    return vsc_error_set(err, VSC_EMISSING, key, "missing required key %s (kind = finite-linear: relaxation time, s)",
                         key);
  }
  return VSC_OK;
}

/* [branch.NAME]: its kind, its spring, and exactly one of tau and
 * viscosity (their ranges are the table's; a viscosity of 0 is unset, as
 * in a zero-initialised branch). */
static int check_branch(const vsc_branch *br, vsc_error *err) {
  char section[96];
  char key[112];
  snprintf(section, sizeof section, "branch.%s", br->name);
  if (br->kind == VSC_BRANCH_FINITE_LINEAR) {
    return check_finite_linear(br, section, err);
  }
  if (br->kind != VSC_BRANCH_MAXWELL) {
    return vsc_error_set(err, VSC_EINVAL, section, "[%s]: unknown branch kind %d", section, (int)br->kind);
  }
  int rc = check_spring(&br->spring, section, 1.0, err);
  if (rc != VSC_OK) {
    return rc;
  }
  const int has_eta = vsc_spring_given(br->viscosity_Pa_s);
  const int has_tau = !isnan(br->tau_s) && !(br->tau_s == 0.0 && has_eta);
  if (has_tau && has_eta) {
    snprintf(key, sizeof key, "%s.viscosity", section);
    return vsc_error_set(err, VSC_EINVAL, key,
                         "%s = %g: give %s.tau (relaxation time, s) or %s.viscosity (Pa s), not both", key,
                         br->viscosity_Pa_s, section, section);
  }
  if (!has_tau && !has_eta) {
    snprintf(key, sizeof key, "%s.tau", section);
    return vsc_error_set(err, VSC_EMISSING, key, "missing required key %s (relaxation time, s; or %s.viscosity, Pa s)",
                         key, section);
  }
  return VSC_OK;
}

static int need_cycles(const vsc_voltage_params *v, vsc_error *err) {
  if (v->cycles == 0) {
    return vsc_error_set(err, VSC_EMISSING, "voltage.cycles", "missing required key voltage.cycles (waveform %s)",
                         vsc_waveform_name(v->waveform));
  }
  return VSC_OK;
}

int vsc_config_inertial(const vsc_config *cfg) { return !isnan(cfg->inertia.density_kg_per_m3); }

int vsc_voltage_biased(const vsc_voltage_params *v) {
  return v->waveform == VSC_WAVE_SINE && (!isnan(v->amplitude_V) || !isnan(v->offset_V));
}

/* A sine is given in one of two forms: peak (with bipolar), or offset and
 * amplitude. Mixing them is refused: which one was meant is not clear. */
static int check_sine_form(const vsc_voltage_params *v, vsc_error *err) {
  if (!vsc_voltage_biased(v)) {
    return VSC_OK;
  }
  const char *key = !isnan(v->amplitude_V) ? "voltage.amplitude" : "voltage.offset";
  if (!isnan(v->peak_V) || v->bipolar) {
    return vsc_error_set(err, VSC_EINVAL, key,
                         "%s: a sine is given either by peak (and bipolar) or by offset and amplitude "
                         "(V = offset + amplitude sin 2 pi f t), not both: remove voltage.%s",
                         key, !isnan(v->peak_V) ? "peak" : "bipolar");
  }
  return need(v->amplitude_V, "voltage.amplitude", err);
}

/* Keys a waveform needs (their ranges are checked with every key's); keys
 * it does not use are not required, so that --set voltage.waveform=...
 * works on any preset. The csv trace itself is read (and checked line by
 * line) by vsc_run(). */
static int check_voltage(const vsc_voltage_params *v, vsc_error *err) {
  int rc = VSC_OK;
  if (v->waveform == VSC_WAVE_SINE && (rc = check_sine_form(v, err)) != VSC_OK) {
    return rc;
  }
  if (v->waveform != VSC_WAVE_CSV && !vsc_voltage_biased(v) && (rc = need(v->peak_V, "voltage.peak", err)) != VSC_OK) {
    return rc;
  }
  switch (v->waveform) {
  case VSC_WAVE_TRIANGLE:
    if ((rc = need(v->ramp_V_per_s, "voltage.ramp", err)) != VSC_OK) {
      return rc;
    }
    return need_cycles(v, err);
  case VSC_WAVE_SINE:
    if ((rc = need(v->frequency_Hz, "voltage.frequency", err)) != VSC_OK) {
      return rc;
    }
    return need_cycles(v, err);
  case VSC_WAVE_TRAPEZOID:
    if ((rc = need(v->ramp_V_per_s, "voltage.ramp", err)) != VSC_OK ||
        (rc = need(v->hold_high_s, "voltage.hold_high", err)) != VSC_OK ||
        (rc = need(v->hold_low_s, "voltage.hold_low", err)) != VSC_OK) {
      return rc;
    }
    return need_cycles(v, err);
  case VSC_WAVE_STEP:
    if ((rc = need(v->rise_s, "voltage.rise", err)) != VSC_OK ||
        (rc = need(v->hold_s, "voltage.hold", err)) != VSC_OK) {
      return rc;
    }
    return VSC_OK;
  case VSC_WAVE_CSV:
    if (v->file[0] == '\0') {
      return vsc_error_set(err, VSC_EMISSING, "voltage.file",
                           "missing required key voltage.file (waveform csv: a CSV trace with columns time, voltage)");
    }
    return VSC_OK;
  }
  return vsc_error_set(err, VSC_EINVAL, "voltage.waveform", "voltage.waveform: unknown waveform %d", (int)v->waveform);
}

int vsc_config_validate(const vsc_config *cfg, vsc_error *err) {
  int rc;
  if (cfg == NULL) {
    return vsc_error_set(err, VSC_EINVAL, "", "NULL configuration");
  }
  if (cfg->n_branches < 0 || cfg->n_branches > VSC_MAX_BRANCHES) {
    return vsc_error_set(err, VSC_EINVAL, "", "n_branches = %d: must be between 0 and %d", cfg->n_branches,
                         VSC_MAX_BRANCHES);
  }
  /* One value at a time: the ranges of the key table. */
  if ((rc = check_ranges(cfg, err)) != VSC_OK) {
    return rc;
  }
  /* Then completeness, and the constraints between keys. */
  if ((rc = need(cfg->thickness_m, "elastomer.thickness", err)) != VSC_OK ||
      (rc = need(cfg->prestretch, "elastomer.prestretch", err)) != VSC_OK) {
    return rc;
  }
  const int has_rel = !isnan(cfg->relative_permittivity);
  if (has_rel && !isnan(cfg->permittivity_F_per_m)) {
    return vsc_error_set(err, VSC_EINVAL, "elastomer.relative_permittivity",
                         "elastomer.relative_permittivity = %g: give elastomer.permittivity (absolute, F/m) or "
                         "elastomer.relative_permittivity, not both",
                         cfg->relative_permittivity);
  }
  if (!has_rel && isnan(cfg->permittivity_F_per_m)) {
    return vsc_error_set(err, VSC_EMISSING, "elastomer.permittivity",
                         "missing required key elastomer.permittivity (absolute, F/m; or "
                         "elastomer.relative_permittivity)");
  }
  if ((rc = check_spring(&cfg->equilibrium, "equilibrium", cfg->prestretch, err)) != VSC_OK) {
    return rc;
  }
  for (int b = 0; b < cfg->n_branches; b++) {
    if ((rc = check_branch(&cfg->branch[b], err)) != VSC_OK) {
      return rc;
    }
  }
  if (cfg->electrode_thickness_m > 0.0 && (rc = check_spring(&cfg->electrode, "electrode", 1.0, err)) != VSC_OK) {
    return rc;
  }
  if ((rc = check_voltage(&cfg->voltage, err)) != VSC_OK) {
    return rc;
  }
  if (cfg->geometry.shape == VSC_SHAPE_CIRCULAR) {
    if ((rc = need(cfg->geometry.electrode_radius_m, "geometry.electrode_radius", err)) != VSC_OK ||
        (rc = need(cfg->geometry.ring_radius_m, "geometry.ring_radius", err)) != VSC_OK) {
      return rc;
    }
    if (!(cfg->geometry.ring_radius_m > cfg->geometry.electrode_radius_m)) {
      return vsc_error_set(err, VSC_EINVAL, "geometry.ring_radius",
                           "geometry.ring_radius = %g: must be > geometry.electrode_radius = %g (m)",
                           cfg->geometry.ring_radius_m, cfg->geometry.electrode_radius_m);
    }
  }
  if (!isnan(cfg->inertia.density_kg_per_m3)) {
    /* the kinetic energy of the disc needs its radius (homogeneous: of the
     * electroded disc; circular: the mesh has it), and the electrode layers
     * move with the elastomer */
    if (isnan(cfg->geometry.electrode_radius_m)) {
      return vsc_error_set(err, VSC_EMISSING, "geometry.electrode_radius",
                           "missing required key geometry.electrode_radius: [inertia] needs the radius of the "
                           "electroded disc for its kinetic energy (m, prestretched state)");
    }
    if (cfg->electrode_thickness_m > 0.0 && isnan(cfg->electrode_density_kg_per_m3)) {
      return vsc_error_set(err, VSC_EMISSING, "electrode.density",
                           "missing required key electrode.density: with [inertia] a solid electrode layer "
                           "(electrode.thickness > 0) moves with the elastomer (kg/m^3)");
    }
  }
  if (cfg->circuit.resistance_ohm > 0.0 && isnan(cfg->geometry.electrode_radius_m)) {
    /* The capacitance C = eps (electrode area) lambda^4 / H0 needs the area. */
    return vsc_error_set(err, VSC_EMISSING, "geometry.electrode_radius",
                         "missing required key geometry.electrode_radius: circuit.resistance > 0 needs the electrode "
                         "area for the capacitance (m, prestretched state)");
  }
  return VSC_OK;
}

int vsc_config_key_range(const char *dotted_key, vsc_key_range *range, vsc_error *err) {
  char section[96];
  char key[48];
  if (range == NULL) {
    return vsc_error_set(err, VSC_EINVAL, "", "vsc_config_key_range: NULL range");
  }
  int rc = split_key(dotted_key, section, sizeof section, key, sizeof key, err);
  if (rc != VSC_OK) {
    return rc;
  }
  const char *table_section = NULL;
  size_t extra = 0;
  const key_def *k = lookup(section, key, &table_section, &extra);
  if (k == NULL) {
    return unknown(section, key, table_section, err);
  }
  if (!is_number(k)) {
    return vsc_error_set(err, VSC_EINVAL, dotted_key, "%s is not a numeric key", dotted_key);
  }
  range->lo = k->lo;
  range->hi = k->hi;
  range->lo_open = (k->open & OPEN_LO) != 0;
  range->hi_open = (k->open & OPEN_HI) != 0;
  range->integer = k->type != K_DOUBLE;
  return VSC_OK;
}

double vsc_config_period_s(const vsc_config *cfg) {
  const vsc_voltage_params *v = &cfg->voltage;
  /* A zero peak still needs ramps of some duration: as long as 1 V takes. */
  const double ramp_s = (v->peak_V > 0.0 ? v->peak_V : 1.0) / v->ramp_V_per_s;
  switch (v->waveform) {
  case VSC_WAVE_SINE:
    return 1.0 / v->frequency_Hz;
  case VSC_WAVE_TRAPEZOID:
    return 2.0 * ramp_s + v->hold_high_s + v->hold_low_s;
  case VSC_WAVE_STEP:
    return v->rise_s + v->hold_s;
  case VSC_WAVE_CSV:
    return v->period_s;
  case VSC_WAVE_TRIANGLE:
    break;
  }
  return 2.0 * ramp_s;
}

double vsc_config_active_volume_m3(const vsc_config *cfg) {
  const double r_ref = cfg->geometry.electrode_radius_m / cfg->prestretch;
  return isnan(r_ref) ? NAN : M_PI_VALUE * r_ref * r_ref * cfg->thickness_m;
}

double vsc_config_permittivity_F_per_m(const vsc_config *cfg) {
  if (cfg == NULL) {
    return NAN;
  }
  return isnan(cfg->relative_permittivity) ? cfg->permittivity_F_per_m
                                           : cfg->relative_permittivity * VSC_VACUUM_PERMITTIVITY_F_PER_M;
}

int vsc_spring_key(const vsc_spring *spring, int i, const char **key, double *value, const char **unit) {
  if (spring == NULL || i < 0) {
    return VSC_ERANGE;
  }
  const int terms = spring->model == VSC_SPRING_OGDEN ? vsc_spring_ogden_terms(spring) : 0;
  int seen = 0;
  for (size_t r = 1; r < N_SPRING_KEYS; r++) {
    const spring_key *k = &spring_keys[r];
    if (!(k->laws & LAW(spring->model))) {
      continue;
    }
    if (k->term > terms) {
      continue;
    }
    if (seen++ == i) {
      if (key) {
        *key = k->def.key;
      }
      if (value) {
        *value = spring_value(spring, k);
      }
      if (unit) {
        *unit = k->unit;
      }
      return VSC_OK;
    }
  }
  return VSC_ERANGE;
}

double vsc_config_prestress_Pa(const vsc_config *cfg) { return vsc_spring_stress(&cfg->equilibrium, cfg->prestretch); }

/* ---- for the fit engine ----------------------------------------------- */

int vsc_config_key_is_real(const char *dotted_key) {
  char section[96];
  char key[48];
  if (split_key(dotted_key, section, sizeof section, key, sizeof key, NULL) != VSC_OK) {
    return 0;
  }
  const char *table_section = NULL;
  size_t extra = 0;
  const key_def *k = lookup(section, key, &table_section, &extra);
  return k != NULL && k->type == K_DOUBLE;
}
