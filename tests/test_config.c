/* Configuration keys: set/get by name, every class of bad input. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "viscodea/viscodea.h"
#include "vtest.h"

static int contains(const char *s, const char *part) { return strstr(s, part) != NULL; }

static void full(vsc_config *c) {
  vsc_error e;
  vsc_config_init(c);
  const char *kv[][3] = {
      {"elastomer", "thickness", "1e-3"}, {"elastomer", "prestretch", "3"}, {"elastomer", "permittivity", "4.11e-11"},
      {"equilibrium", "mu", "24.5e3"},    {"equilibrium", "jlim", "110"},   {"branch.beta", "mu", "40e3"},
      {"branch.beta", "jlim", "55"},      {"branch.beta", "tau", "400"},    {"electrode", "thickness", "0.5e-3"},
      {"electrode", "mu", "600"},         {"electrode", "jlim", "500"},     {"voltage", "peak", "4000"},
      {"voltage", "ramp", "250"},         {"voltage", "cycles", "30"},
  };
  for (size_t i = 0; i < sizeof kv / sizeof kv[0]; i++) {
    CHECK(vsc_config_set(c, kv[i][0], kv[i][1], kv[i][2], &e) == VSC_OK);
  }
}

/* set one key to a value, then validation must fail on that key */
static void expect_invalid(const char *section, const char *key, const char *value, int status, const char *msg_part) {
  vsc_config c;
  vsc_error e;
  full(&c);
  memset(&e, 0, sizeof e);
  int rc = vsc_config_set(&c, section, key, value, &e);
  if (rc == VSC_OK) {
    rc = vsc_config_validate(&c, &e);
  }
  char dotted[96];
  snprintf(dotted, sizeof dotted, "%s.%s", section, key);
  CHECK(rc == status);
  CHECK(strcmp(e.key, dotted) == 0);
  CHECK(contains(e.message, msg_part));
  if (rc != status || !contains(e.message, msg_part)) {
    fprintf(stderr, "  %s = %s -> %d '%s' (key '%s')\n", dotted, value, rc, e.message, e.key);
  }
}

/* One source for ranges: vsc_config_set(), vsc_config_validate() and
 * vsc_config_key_range() agree (issue 15, step 4). */
static void test_ranges(void) {
  vsc_config c;
  vsc_error e;
  full(&c);
  CHECK(vsc_config_set(&c, "voltage", "cycles", "1e3", &e) == VSC_OK && c.voltage.cycles == 1000);
  CHECK(vsc_config_set(&c, "solver", "max_steps", "2e6", &e) == VSC_OK && c.solver.max_steps == 2000000);
  full(&c);
  /* geometry.elements = 1: refused when set, and by validation when the
   * struct is filled in directly (it used to pass validation and run) */
  CHECK(vsc_config_set(&c, "geometry", "elements", "1", &e) == VSC_EINVAL);
  CHECK(strcmp(e.key, "geometry.elements") == 0 && contains(e.message, "between 2 and 100000"));
  c.geometry.elements = 1;
  memset(&e, 0, sizeof e);
  CHECK(vsc_config_validate(&c, &e) == VSC_EINVAL);
  CHECK(strcmp(e.key, "geometry.elements") == 0 && contains(e.message, "between 2 and 100000"));
  c.geometry.elements = 0; /* the default mesh */
  CHECK(vsc_config_validate(&c, &e) == VSC_OK);
  /* a double out of range, filled in directly: the same message as set's */
  char set_msg[sizeof e.message];
  CHECK(vsc_config_set(&c, "solver", "rtol", "0.5", &e) == VSC_EINVAL);
  snprintf(set_msg, sizeof set_msg, "%s", e.message);
  c.solver.rtol = 0.5;
  CHECK(vsc_config_validate(&c, &e) == VSC_EINVAL && strcmp(e.message, set_msg) == 0);
  CHECK(contains(e.message, "solver.rtol = 0.5: must be in [1e-14, 0.01]"));
  full(&c);
  c.solver.max_steps = 10;
  CHECK(vsc_config_validate(&c, &e) == VSC_EINVAL && strcmp(e.key, "solver.max_steps") == 0);
  full(&c);
  c.branch[0].tau_s = -1.0;
  CHECK(vsc_config_validate(&c, &e) == VSC_EINVAL && strcmp(e.key, "branch.beta.tau") == 0);
  CHECK(contains(e.message, "> 0 (relaxation time, s)"));
  full(&c);
  c.equilibrium.model = (vsc_spring_model)7;
  CHECK(vsc_config_validate(&c, &e) == VSC_EINVAL && strcmp(e.key, "equilibrium.model") == 0);

  /* the range itself */
  vsc_key_range r;
  CHECK(vsc_config_key_range("elastomer.prestretch", &r, &e) == VSC_OK);
  CHECK(r.lo == 1.0 && r.lo_open == 1 && isinf(r.hi) && r.hi > 0 && r.integer == 0);
  CHECK(vsc_config_key_range("branch.anyname.tau", &r, &e) == VSC_OK && r.lo == 0.0 && r.lo_open == 1);
  CHECK(vsc_config_key_range("solver.rtol", &r, &e) == VSC_OK && r.lo == 1e-14 && r.hi == 1e-2 && !r.hi_open);
  CHECK(vsc_config_key_range("geometry.elements", &r, &e) == VSC_OK && r.integer && r.lo == 2 && r.hi == 100000);
  CHECK(vsc_config_key_range("electrode.thickness", &r, &e) == VSC_OK && r.lo == 0.0 && r.lo_open == 0);
  CHECK(vsc_config_key_range("equilibrium.model", &r, &e) == VSC_EINVAL);
  CHECK(vsc_config_key_range("voltage.file", &r, &e) == VSC_EINVAL);
  CHECK(vsc_config_key_range("elastomer.thicknes", &r, &e) == VSC_EUNKNOWN_KEY);
  CHECK(vsc_config_key_range("elastomr.thickness", &r, &e) == VSC_EUNKNOWN_SECTION);
  CHECK(vsc_config_key_range("elastomer.thickness", NULL, &e) == VSC_EINVAL);
  /* every bound of the table as vsc_config_set sees it: the bound itself
   * is accepted exactly when it is closed */
  static const char *const keys[] = {"elastomer.thickness", "elastomer.prestretch", "voltage.peak",
                                     "solver.rtol",         "solver.atol",          "circuit.resistance",
                                     "voltage.cycles",      "solver.max_steps"};
  for (size_t i = 0; i < sizeof keys / sizeof keys[0]; i++) {
    CHECK(vsc_config_key_range(keys[i], &r, &e) == VSC_OK);
    full(&c);
    CHECK((vsc_config_set_number(&c, keys[i], r.lo, &e) == VSC_OK) == !r.lo_open);
    if (isfinite(r.hi)) {
      CHECK((vsc_config_set_number(&c, keys[i], r.hi, &e) == VSC_OK) == !r.hi_open);
    }
  }
}

/* Sections declared by name, with a did-you-mean (issue 15, step 2). */
static void test_sections(void) {
  vsc_config c;
  vsc_error e;
  vsc_config_init(&c);
  CHECK(vsc_config_declare_section(&c, "elastomer", &e) == VSC_OK);
  CHECK(vsc_config_declare_section(&c, "branch.slow", &e) == VSC_OK && c.n_branches == 1);
  CHECK(strcmp(c.branch[0].name, "slow") == 0 && isnan(c.branch[0].tau_s));
  CHECK(vsc_config_declare_section(&c, "branch.slow", &e) == VSC_OK && c.n_branches == 1);
  CHECK(vsc_config_validate(&c, &e) == VSC_EMISSING);
  CHECK(vsc_config_declare_section(&c, "branch.a b", &e) == VSC_EINVAL);
  CHECK(vsc_config_declare_section(&c, "elastomers", &e) == VSC_EUNKNOWN_SECTION);
  CHECK(contains(e.message, "did you mean 'elastomer'") && strcmp(e.key, "elastomers") == 0);
  CHECK(vsc_config_declare_section(&c, "datset.x", &e) == VSC_EUNKNOWN_SECTION);
  CHECK(contains(e.message, "did you mean 'dataset.x'"));
  CHECK(vsc_config_declare_section(&c, "brnch.x", &e) == VSC_EUNKNOWN_SECTION);
  CHECK(contains(e.message, "did you mean 'branch.x'"));
  /* a fit's dataset in a configuration to simulate: a hint, not a guess */
  CHECK(vsc_config_declare_section(&c, "dataset.grease", &e) == VSC_EUNKNOWN_SECTION);
  CHECK(contains(e.message, "viscodea fit") && contains(e.message, "[dataset.*]"));
  CHECK(vsc_config_declare_section(&c, "branch", &e) == VSC_EUNKNOWN_SECTION);
  CHECK(contains(e.message, "[branch.NAME]"));
  CHECK(strcmp(vsc_status_string(VSC_EUNKNOWN_SECTION), "unknown configuration section") == 0);
}

int main(void) {
  test_ranges();
  test_sections();
  vsc_config c;
  vsc_config seed;
  vsc_error e;
  full(&c);
  CHECK(vsc_config_validate(&c, &e) == VSC_OK);
  /* the text config equals the built-in seed preset */
  vsc_config_init_seed(&seed, VSC_SEED_HYDROGEL);
  CHECK(c.n_branches == 1 && strcmp(c.branch[0].name, "beta") == 0);
  CHECK(c.branch[0].tau_s == seed.branch[0].tau_s && c.thickness_m == seed.thickness_m);
  CHECK(c.electrode.mu_Pa == seed.electrode.mu_Pa && c.voltage.cycles == seed.voltage.cycles);

  /* numbers by dotted name; the last dot separates the key */
  double v = 0.0;
  CHECK(vsc_config_set_number(&c, "branch.beta.tau", 150.0, &e) == VSC_OK);
  CHECK(vsc_config_get_number(&c, "branch.beta.tau", &v, &e) == VSC_OK && v == 150.0);
  CHECK(vsc_config_set_number(&c, "voltage.cycles", 12, &e) == VSC_OK && c.voltage.cycles == 12);
  CHECK(vsc_config_set_number(&c, "voltage.cycles", 1.5, &e) == VSC_EINVAL);
  CHECK(vsc_config_get_number(&c, "elastomer.prestretch", &v, &e) == VSC_OK && v == 3.0);
  CHECK(vsc_config_get_number(&c, "equilibrium.model", &v, &e) == VSC_EINVAL);
  CHECK(vsc_config_get_number(&c, "branch.gamma.tau", &v, &e) == VSC_EUNKNOWN_KEY);
  CHECK(vsc_config_get_number(&c, "nodot", &v, &e) == VSC_EINVAL);
  CHECK(vsc_config_set_number(&c, "elastomer.thicknes", 1.0, &e) == VSC_EUNKNOWN_KEY);
  CHECK(contains(e.message, "did you mean 'thickness'"));

  /* unknown section / key with did-you-mean */
  CHECK(vsc_config_set(&c, "elastomr", "thickness", "1", &e) == VSC_EUNKNOWN_SECTION);
  CHECK(contains(e.message, "did you mean 'elastomer'"));
  CHECK(vsc_config_set(&c, "voltage", "peek", "1", &e) == VSC_EUNKNOWN_KEY);
  CHECK(contains(e.message, "did you mean 'peak'"));
  CHECK(strcmp(e.key, "voltage.peek") == 0);
  CHECK(vsc_config_set(&c, "branch", "mu", "1", &e) == VSC_EUNKNOWN_SECTION);
  CHECK(contains(e.message, "[branch.NAME]"));
  CHECK(vsc_config_set(&c, "branch.b/x", "mu", "1", &e) == VSC_EINVAL);
  CHECK(vsc_config_set(&c, "equilibrium", "model", "mooney", &e) == VSC_EINVAL);
  CHECK(contains(e.message, "gent"));

  /* not a number, not finite */
  expect_invalid("elastomer", "thickness", "1mm", VSC_EINVAL, "expected a number");
  expect_invalid("elastomer", "thickness", "", VSC_EINVAL, "expected a number");
  expect_invalid("elastomer", "thickness", "nan", VSC_EINVAL, "finite");
  expect_invalid("voltage", "peak", "inf", VSC_EINVAL, "finite");
  expect_invalid("voltage", "cycles", "2.5", VSC_EINVAL, "whole number");
  /* a whole number written as a real is read as one: 1e9 is out of range, not "not whole" */
  expect_invalid("voltage", "cycles", "1e9", VSC_EINVAL,
                 "voltage.cycles = 1000000000: must be between 1 and 100000000");
  expect_invalid("voltage", "cycles", "1e99", VSC_EINVAL, "must be between 1 and 100000000");
  /* non-physical values */
  expect_invalid("elastomer", "thickness", "0", VSC_EINVAL, "> 0");
  expect_invalid("elastomer", "thickness", "-1e-3", VSC_EINVAL, "> 0");
  expect_invalid("elastomer", "prestretch", "1", VSC_EINVAL, "> 1");
  expect_invalid("elastomer", "permittivity", "0", VSC_EINVAL, "must be in [8.845e-12, 1e-06]");
  /* a unit slip: below the vacuum permittivity, or a relative permittivity */
  expect_invalid("elastomer", "permittivity", "4.9e-324", VSC_EINVAL, "vacuum permittivity");
  expect_invalid("elastomer", "permittivity", "8.8e-12", VSC_EINVAL, "vacuum permittivity");
  expect_invalid("elastomer", "permittivity", "4.7", VSC_EINVAL, "relative permittivity");
  expect_invalid("equilibrium", "mu", "0", VSC_EINVAL, "> 0");
  expect_invalid("branch.beta", "mu", "-5", VSC_EINVAL, "> 0");
  expect_invalid("branch.beta", "tau", "0", VSC_EINVAL, "> 0");
  expect_invalid("electrode", "mu", "0", VSC_EINVAL, "> 0");
  expect_invalid("electrode", "thickness", "-1", VSC_EINVAL, ">= 0");
  /* jlim must exceed I1 - 3 at the prestretch: 2*9 + 1/81 - 3 = 15.0123 */
  expect_invalid("equilibrium", "jlim", "15", VSC_EINVAL, "15.0123");
  expect_invalid("branch.beta", "jlim", "0", VSC_EINVAL, "> 0");
  expect_invalid("voltage", "cycles", "0", VSC_EINVAL, "between 1 and");
  expect_invalid("voltage", "ramp", "0", VSC_EINVAL, "> 0");
  expect_invalid("voltage", "peak", "-1", VSC_EINVAL, ">= 0");
  expect_invalid("solver", "rtol", "1", VSC_EINVAL, "1e-14");
  /* a valid jlim just above the invariant */
  vsc_config j;
  full(&j);
  CHECK(vsc_config_set(&j, "equilibrium", "jlim", "15.02", &e) == VSC_OK);
  CHECK(vsc_config_validate(&j, &e) == VSC_OK);

  /* missing required keys, each named */
  const char *required[] = {"elastomer.thickness", "elastomer.prestretch", "elastomer.permittivity",
                            "equilibrium.mu",      "equilibrium.jlim",     "branch.beta.tau",
                            "voltage.peak",        "voltage.ramp",         "voltage.cycles"};
  for (size_t i = 0; i < sizeof required / sizeof required[0]; i++) {
    vsc_config m;
    full(&m);
    if (strcmp(required[i], "voltage.cycles") == 0) {
      m.voltage.cycles = 0;
    } else {
      double *field = NULL;
      if (strcmp(required[i], "elastomer.thickness") == 0)
        field = &m.thickness_m;
      if (strcmp(required[i], "elastomer.prestretch") == 0)
        field = &m.prestretch;
      if (strcmp(required[i], "elastomer.permittivity") == 0)
        field = &m.permittivity_F_per_m;
      if (strcmp(required[i], "equilibrium.mu") == 0)
        field = &m.equilibrium.mu_Pa;
      if (strcmp(required[i], "equilibrium.jlim") == 0)
        field = &m.equilibrium.jlim;
      if (strcmp(required[i], "branch.beta.tau") == 0)
        field = &m.branch[0].tau_s;
      if (strcmp(required[i], "voltage.peak") == 0)
        field = &m.voltage.peak_V;
      if (strcmp(required[i], "voltage.ramp") == 0)
        field = &m.voltage.ramp_V_per_s;
      *field = NAN;
    }
    CHECK(vsc_config_validate(&m, &e) == VSC_EMISSING);
    CHECK(strcmp(e.key, required[i]) == 0);
  }
  /* a neo-Hookean spring needs no jlim; the electrode needs mu only when it has a thickness */
  vsc_config nh;
  full(&nh);
  CHECK(vsc_config_set(&nh, "equilibrium", "model", "neo-hookean", &e) == VSC_OK);
  nh.equilibrium.jlim = NAN;
  nh.electrode_thickness_m = 0.0;
  nh.electrode.mu_Pa = NAN;
  CHECK(vsc_config_validate(&nh, &e) == VSC_OK);
  /* circular geometry needs both radii, ring outside the electrode */
  vsc_config g;
  full(&g);
  CHECK(vsc_config_set(&g, "geometry", "shape", "circular", &e) == VSC_OK);
  CHECK(vsc_config_validate(&g, &e) == VSC_EMISSING && strcmp(e.key, "geometry.electrode_radius") == 0);
  CHECK(vsc_config_set(&g, "geometry", "electrode_radius", "0.01", &e) == VSC_OK);
  CHECK(vsc_config_set(&g, "geometry", "ring_radius", "0.005", &e) == VSC_OK);
  CHECK(vsc_config_validate(&g, &e) == VSC_EINVAL && strcmp(e.key, "geometry.ring_radius") == 0);

  /* vsc_run refuses an invalid configuration with the same report */
  vsc_config bad;
  full(&bad);
  bad.voltage.ramp_V_per_s = -1.0;
  vsc_result *r = (vsc_result *)&bad; /* must be reset to NULL */
  CHECK(vsc_run(&bad, NULL, &r, &e) == VSC_EINVAL);
  CHECK(r == NULL);
  CHECK(strcmp(e.key, "voltage.ramp") == 0);
  CHECK(strcmp(vsc_status_string(VSC_INSTABILITY), "unknown status") != 0);
  CHECK(strcmp(vsc_status_string(12345), "unknown status") == 0);
  VTEST_DONE();
}
