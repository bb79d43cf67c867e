/* Configuration keys of the spring laws, relative_permittivity and a
 * branch's viscosity: each key of its law accepted, a key of another law
 * refused naming the law's keys, range and missing-key messages naming
 * the key, exactly-one rules, did-you-mean, set/get by dotted name. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "viscodea/viscodea.h"
#include "vtest.h"

/* A configuration from "section.key=value" lines (the last dot separates
 * the key), on top of a base of the seed's carbon-grease case written as
 * keys. Returns the first failing status of set or validate, with err. */
static const char *const BASE[] = {"elastomer.thickness=1e-3",
                                   "elastomer.prestretch=3",
                                   "voltage.peak=3000",
                                   "voltage.ramp=250",
                                   "voltage.cycles=2",
                                   "branch.beta.tau=400",
                                   NULL};

static int build(vsc_config *c, const char *const *lines, vsc_error *err) {
  vsc_config_init(c);
  const char *const *sets[2] = {BASE, lines};
  for (int s = 0; s < 2; s++) {
    for (const char *const *l = sets[s]; *l; l++) {
      char section[96];
      char key[64];
      char value[64];
      const char *eq = strchr(*l, '=');
      const char *dot = eq;
      while (dot > *l && *dot != '.') {
        dot--;
      }
      snprintf(section, sizeof section, "%.*s", (int)(dot - *l), *l);
      snprintf(key, sizeof key, "%.*s", (int)(eq - dot - 1), dot + 1);
      snprintf(value, sizeof value, "%s", eq + 1);
      const int rc = vsc_config_set(c, section, key, value, err);
      if (rc != VSC_OK) {
        return rc;
      }
    }
  }
  return vsc_config_validate(c, err);
}

/* The configuration must fail with status on key, the message containing
 * every part. */
static void refused(const char *const *lines, int status, const char *key, const char *part1, const char *part2) {
  vsc_config c;
  vsc_error e;
  memset(&e, 0, sizeof e);
  const int rc = build(&c, lines, &e);
  const int ok = rc == status && strcmp(e.key, key) == 0 && strstr(e.message, part1) != NULL &&
                 (part2 == NULL || strstr(e.message, part2) != NULL);
  CHECK(ok);
  if (!ok) {
    fprintf(stderr, "  %s...: got %d key '%s': %s\n", lines[0], rc, e.key, e.message);
  }
}

static void accepted(const char *const *lines, vsc_config *out) {
  vsc_error e;
  const int rc = build(out, lines, &e);
  CHECK(rc == VSC_OK);
  if (rc != VSC_OK) {
    fprintf(stderr, "  %s...: %s\n", lines[0], e.message);
  }
}

#define LINES(...) ((const char *const[]){__VA_ARGS__, NULL})
#define SPRINGS "elastomer.permittivity=4.11e-11", "branch.beta.model=neo-hookean", "branch.beta.mu=40e3"

static void test_each_law_accepted(void) {
  vsc_config c;
  accepted(LINES(SPRINGS, "equilibrium.model=mooney-rivlin", "equilibrium.c10=10e3", "equilibrium.c01=2e3"), &c);
  CHECK(c.equilibrium.model == VSC_SPRING_MOONEY_RIVLIN && c.equilibrium.c10_Pa == 10e3 && c.equilibrium.c01_Pa == 2e3);
  CHECK(vsc_spring_shear_modulus_Pa(&c.equilibrium) == 24e3);
  /* the key order does not matter: the keys before the model */
  accepted(LINES(SPRINGS, "equilibrium.c10=10e3", "equilibrium.model=yeoh"), &c);
  CHECK(c.equilibrium.model == VSC_SPRING_YEOH && c.equilibrium.c20_Pa == 0.0 && c.equilibrium.c30_Pa == 0.0);
  accepted(
      LINES(SPRINGS, "equilibrium.model=yeoh", "equilibrium.c10=10e3", "equilibrium.c20=-100", "equilibrium.c30=5"),
      &c);
  accepted(LINES(SPRINGS, "equilibrium.model=ogden", "equilibrium.mu1=20e3", "equilibrium.alpha1=1.3",
                 "equilibrium.mu2=100", "equilibrium.alpha2=5", "equilibrium.mu3=4e3", "equilibrium.alpha3=-2"),
           &c);
  CHECK(c.equilibrium.model == VSC_SPRING_OGDEN && c.equilibrium.ogden_alpha[2] == -2.0);
  CHECK(vsc_spring_shear_modulus_Pa(&c.equilibrium) == 24.1e3);
  accepted(LINES(SPRINGS, "equilibrium.model=arruda-boyce", "equilibrium.mu=15.36e3", "equilibrium.lambda_lock=5.99"),
           &c);
  CHECK(c.equilibrium.lambda_lock == 5.99);
  /* six Ogden terms, the most */
  accepted(LINES(SPRINGS, "equilibrium.model=ogden", "equilibrium.mu1=1e3", "equilibrium.alpha1=1",
                 "equilibrium.mu2=1e3", "equilibrium.alpha2=2", "equilibrium.mu3=1e3", "equilibrium.alpha3=3",
                 "equilibrium.mu4=1e3", "equilibrium.alpha4=-1", "equilibrium.mu5=1e3", "equilibrium.alpha5=-2",
                 "equilibrium.mu6=1e3", "equilibrium.alpha6=50"),
           &c);
  CHECK(vsc_spring_shear_modulus_Pa(&c.equilibrium) == 6e3);
  /* any law in a branch and in the electrode */
  accepted(LINES("elastomer.permittivity=4.11e-11", "equilibrium.mu=24.5e3", "equilibrium.jlim=110",
                 "branch.beta.model=ogden", "branch.beta.mu1=40e3", "branch.beta.alpha1=2",
                 "electrode.thickness=0.5e-3", "electrode.model=mooney-rivlin", "electrode.c10=300", "electrode.c01=0"),
           &c);
  CHECK(c.branch[0].spring.model == VSC_SPRING_OGDEN && c.electrode.model == VSC_SPRING_MOONEY_RIVLIN);
  /* a neo-Hookean spring ignores a jlim (model = neo-hookean swept over a Gent file) */
  accepted(LINES(SPRINGS, "equilibrium.mu=24.5e3", "equilibrium.jlim=110", "equilibrium.model=neo-hookean"), &c);
}

static void test_keys_of_another_law(void) {
  refused(LINES(SPRINGS, "equilibrium.mu=24.5e3", "equilibrium.jlim=110", "equilibrium.c10=5e3"), VSC_EINVAL,
          "equilibrium.c10", "not a key of model = gent", "its keys: mu, jlim");
  refused(
      LINES(SPRINGS, "equilibrium.model=ogden", "equilibrium.mu1=1e3", "equilibrium.alpha1=2", "equilibrium.mu=24.5e3"),
      VSC_EINVAL, "equilibrium.mu", "not a key of model = ogden", "mu1, alpha1");
  refused(LINES(SPRINGS, "equilibrium.model=neo-hookean", "equilibrium.mu=1e3", "equilibrium.lambda_lock=5"),
          VSC_EINVAL, "equilibrium.lambda_lock", "model = neo-hookean", "its keys: mu)");
  refused(LINES(SPRINGS, "equilibrium.model=arruda-boyce", "equilibrium.mu=1e3", "equilibrium.lambda_lock=5",
                "equilibrium.jlim=110"),
          VSC_EINVAL, "equilibrium.jlim", "model = arruda-boyce", "mu, lambda_lock");
  refused(LINES(SPRINGS, "equilibrium.model=yeoh", "equilibrium.c10=1e3", "equilibrium.c01=1e3"), VSC_EINVAL,
          "equilibrium.c01", "model = yeoh", "c10, c20, c30");
  refused(LINES("elastomer.permittivity=4.11e-11", "equilibrium.mu=24.5e3", "equilibrium.jlim=110",
                "branch.beta.model=mooney-rivlin", "branch.beta.c10=1e3", "branch.beta.c01=0", "branch.beta.alpha1=2"),
          VSC_EINVAL, "branch.beta.alpha1", "model = mooney-rivlin", "c10, c01");
}

static void test_ranges_and_missing(void) {
  refused(LINES(SPRINGS, "equilibrium.model=mooney-rivlin", "equilibrium.c10=1e3"), VSC_EMISSING, "equilibrium.c01",
          "missing", NULL);
  refused(LINES(SPRINGS, "equilibrium.model=mooney-rivlin", "equilibrium.c01=1e3"), VSC_EMISSING, "equilibrium.c10",
          "missing", NULL);
  refused(LINES(SPRINGS, "equilibrium.model=mooney-rivlin", "equilibrium.c10=0", "equilibrium.c01=1"), VSC_EINVAL,
          "equilibrium.c10", "> 0", NULL);
  refused(LINES(SPRINGS, "equilibrium.model=mooney-rivlin", "equilibrium.c10=1e3", "equilibrium.c01=-1"), VSC_EINVAL,
          "equilibrium.c01", ">= 0", NULL);
  refused(LINES(SPRINGS, "equilibrium.model=yeoh"), VSC_EMISSING, "equilibrium.c10", "missing", NULL);
  refused(LINES(SPRINGS, "equilibrium.model=yeoh", "equilibrium.c10=1e3", "equilibrium.c30=-1"), VSC_EINVAL,
          "equilibrium.c30", ">= 0", NULL);
  /* c20 < 0 needs c20^2 < 3 c10 c30: 1e4 > 3 * 1e3 * 1 */
  refused(LINES(SPRINGS, "equilibrium.model=yeoh", "equilibrium.c10=1e3", "equilibrium.c20=-100", "equilibrium.c30=1"),
          VSC_EINVAL, "equilibrium.c20", "c20^2 < 3 c10 c30", "3000");
  refused(LINES(SPRINGS, "equilibrium.model=ogden"), VSC_EMISSING, "equilibrium.mu1", "missing", NULL);
  refused(LINES(SPRINGS, "equilibrium.model=ogden", "equilibrium.mu1=1e3"), VSC_EMISSING, "equilibrium.alpha1",
          "missing", NULL);
  refused(
      LINES(SPRINGS, "equilibrium.model=ogden", "equilibrium.mu1=1e3", "equilibrium.alpha1=2", "equilibrium.alpha2=3"),
      VSC_EMISSING, "equilibrium.mu2", "missing", NULL);
  refused(LINES(SPRINGS, "equilibrium.model=ogden", "equilibrium.mu1=1e3", "equilibrium.alpha1=2", "equilibrium.mu2=-5",
                "equilibrium.alpha2=-2"),
          VSC_EINVAL, "equilibrium.mu2", "must be > 0", "term 2");
  refused(LINES(SPRINGS, "equilibrium.model=ogden", "equilibrium.mu1=1e3", "equilibrium.alpha1=0"), VSC_EINVAL,
          "equilibrium.alpha1", "nonzero", "term 1");
  refused(LINES(SPRINGS, "equilibrium.model=ogden", "equilibrium.mu1=1e3", "equilibrium.alpha1=51"), VSC_EINVAL,
          "equilibrium.alpha1", "must be in [-50, 50]", "exponent");
  refused(LINES(SPRINGS, "equilibrium.model=ogden", "equilibrium.mu1=1e3", "equilibrium.alpha1=2",
                "equilibrium.mu3=1e3", "equilibrium.alpha3=2"),
          VSC_EINVAL, "equilibrium.mu3", "term 3 is given without term 2", NULL);
  refused(LINES(SPRINGS, "equilibrium.model=arruda-boyce", "equilibrium.mu=1e3"), VSC_EMISSING,
          "equilibrium.lambda_lock", "missing", NULL);
  /* the equilibrium spring sits at the prestretch 3: sqrt(I1/3) = sqrt((18 + 1/81)/3) = 2.4503 */
  refused(LINES(SPRINGS, "equilibrium.model=arruda-boyce", "equilibrium.mu=1e3", "equilibrium.lambda_lock=2.45"),
          VSC_EINVAL, "equilibrium.lambda_lock", "must be > 2.4503", "at rest");
  vsc_config c;
  accepted(LINES(SPRINGS, "equilibrium.model=arruda-boyce", "equilibrium.mu=1e3", "equilibrium.lambda_lock=2.451"), &c);
  /* a branch spring is at rest at stretch 1: lambda_lock > 1 */
  refused(LINES("elastomer.permittivity=4.11e-11", "equilibrium.mu=24.5e3", "equilibrium.jlim=110",
                "branch.beta.model=arruda-boyce", "branch.beta.mu=1e3", "branch.beta.lambda_lock=1"),
          VSC_EINVAL, "branch.beta.lambda_lock", "must be in (1, 1e+04]", NULL);
}

static void test_permittivity_and_viscosity(void) {
  vsc_config a;
  vsc_config r;
  accepted(LINES("elastomer.permittivity=4.11e-11", "equilibrium.mu=24.5e3", "equilibrium.jlim=110",
                 "branch.beta.mu=40e3", "branch.beta.jlim=55"),
           &a);
  accepted(LINES("elastomer.relative_permittivity=4.64", "equilibrium.mu=24.5e3", "equilibrium.jlim=110",
                 "branch.beta.mu=40e3", "branch.beta.jlim=55"),
           &r);
  CHECK(vsc_config_permittivity_F_per_m(&a) == 4.11e-11);
  CHECK(vsc_config_permittivity_F_per_m(&r) == 4.64 * 8.8541878128e-12);
  refused(LINES("elastomer.permittivity=4.11e-11", "elastomer.relative_permittivity=4.64", "equilibrium.mu=24.5e3",
                "equilibrium.jlim=110", "branch.beta.mu=40e3", "branch.beta.jlim=55"),
          VSC_EINVAL, "elastomer.relative_permittivity", "not both", NULL);
  refused(LINES("equilibrium.mu=24.5e3", "equilibrium.jlim=110", "branch.beta.mu=40e3", "branch.beta.jlim=55"),
          VSC_EMISSING, "elastomer.permittivity", "relative_permittivity", NULL);
  refused(LINES("elastomer.relative_permittivity=0.5", "equilibrium.mu=24.5e3", "equilibrium.jlim=110",
                "branch.beta.mu=40e3", "branch.beta.jlim=55"),
          VSC_EINVAL, "elastomer.relative_permittivity", "must be in [1, 1.129e+05]", NULL);
  refused(LINES("elastomer.relative_permittivity=4e-11", "equilibrium.mu=24.5e3", "equilibrium.jlim=110",
                "branch.beta.mu=40e3", "branch.beta.jlim=55"),
          VSC_EINVAL, "elastomer.relative_permittivity", "must be in [1, 1.129e+05]", NULL);
  /* a branch has tau or viscosity (the base gives beta tau = 400) */
  vsc_config v;
  vsc_error e;
  accepted(LINES(SPRINGS, "equilibrium.mu=24.5e3", "equilibrium.jlim=110", "branch.slow.model=ogden",
                 "branch.slow.mu1=10e3", "branch.slow.alpha1=3", "branch.slow.viscosity=5e7"),
           &v);
  CHECK(v.n_branches == 2 && v.branch[1].viscosity_Pa_s == 5e7 && isnan(v.branch[1].tau_s));
  CHECK(vsc_branch_tau_s(&v.branch[1]) == 5e3);
  CHECK(vsc_branch_viscosity_Pa_s(&v.branch[0]) == 400.0 * 40e3);
  refused(LINES(SPRINGS, "equilibrium.mu=24.5e3", "equilibrium.jlim=110", "branch.beta.viscosity=1e7"), VSC_EINVAL,
          "branch.beta.viscosity", "not both", NULL);
  refused(LINES(SPRINGS, "equilibrium.mu=24.5e3", "equilibrium.jlim=110", "branch.slow.model=neo-hookean",
                "branch.slow.mu=1e3"),
          VSC_EMISSING, "branch.slow.tau", "or branch.slow.viscosity", NULL);
  refused(LINES(SPRINGS, "equilibrium.mu=24.5e3", "equilibrium.jlim=110", "branch.slow.model=neo-hookean",
                "branch.slow.mu=1e3", "branch.slow.viscosity=-3"),
          VSC_EINVAL, "branch.slow.viscosity", "> 0", NULL);
  /* set/get by dotted name on the new keys (what fit --free and sweep --vary use) */
  double x = 0.0;
  CHECK(vsc_config_set_number(&v, "branch.slow.alpha1", 2.5, &e) == VSC_OK);
  CHECK(vsc_config_get_number(&v, "branch.slow.alpha1", &x, &e) == VSC_OK && x == 2.5);
  CHECK(vsc_config_set_number(&v, "branch.slow.viscosity", 6e7, &e) == VSC_OK && v.branch[1].viscosity_Pa_s == 6e7);
  CHECK(vsc_config_set_number(&v, "elastomer.relative_permittivity", 4.7, &e) == VSC_OK);
  CHECK(vsc_config_validate(&v, &e) == VSC_EINVAL && strcmp(e.key, "elastomer.relative_permittivity") == 0);
  CHECK(vsc_config_set_number(&v, "equilibrium.mu2", 5.0, &e) == VSC_OK && v.equilibrium.ogden_mu_Pa[1] == 5.0);
  CHECK(vsc_config_get_number(&v, "equilibrium.lambda_lock", &x, &e) == VSC_OK && isnan(x));
  CHECK(vsc_config_get_number(&v, "electrode.c20", &x, &e) == VSC_OK && x == 0.0);
  CHECK(vsc_config_set_number(&v, "equilibrium.model", 1.0, &e) == VSC_EINVAL);
  /* unknown keys: did-you-mean among every law's keys, the laws listed */
  vsc_config u;
  vsc_config_init(&u);
  CHECK(vsc_config_set(&u, "equilibrium", "c11", "1", &e) == VSC_EUNKNOWN_KEY);
  CHECK(strstr(e.message, "did you mean 'c10'") != NULL && strstr(e.message, "ogden: mu1, alpha1") != NULL);
  CHECK(vsc_config_set(&u, "branch.x", "alpha7", "1", &e) == VSC_EUNKNOWN_KEY);
  CHECK(strstr(e.message, "did you mean 'alpha1'") != NULL && strstr(e.message, "tau, viscosity") != NULL);
  CHECK(vsc_config_set(&u, "electrode", "lambda_lok", "1", &e) == VSC_EUNKNOWN_KEY);
  CHECK(strstr(e.message, "did you mean 'lambda_lock'") != NULL && strstr(e.message, "thickness") != NULL);
  CHECK(vsc_config_set(&u, "elastomer", "relative_permitivity", "1", &e) == VSC_EUNKNOWN_KEY);
  CHECK(strstr(e.message, "did you mean 'relative_permittivity'") != NULL);
  CHECK(vsc_config_set(&u, "equilibrium", "model", "ogdn", &e) == VSC_EINVAL);
  CHECK(strstr(e.message, "did you mean 'ogden'") != NULL && strstr(e.message, "arruda-boyce") != NULL);
  for (int m = 0; m < VSC_SPRING_N_MODELS; m++) {
    CHECK(vsc_config_set(&u, "equilibrium", "model", vsc_spring_model_name((vsc_spring_model)m), &e) == VSC_OK);
    CHECK((int)u.equilibrium.model == m);
  }
}

int main(void) {
  test_each_law_accepted();
  test_keys_of_another_law();
  test_ranges_and_missing();
  test_permittivity_and_viscosity();
  VTEST_DONE();
}
