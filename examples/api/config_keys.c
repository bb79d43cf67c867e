/* A configuration built key by key, as a config file would set it, with
 * the library's error reporting; then a run and its per-cycle metrics.
 *
 *   cc config_keys.c $(pkg-config --cflags --libs viscodea) -o config_keys
 *   ./config_keys
 *
 * Prints the message for a misspelt key (the library suggests the right
 * one), then "cycle N max_strain X residual_strain Y" for each of the 3
 * cycles and "first_max_strain X". */
#include <stdio.h>

#include <viscodea/viscodea.h>

/* The seed paper's actuator with hydrogel electrodes, in config-file terms
 * (section, key, value; SI units). */
static const char *const keys[][3] = {
    {"elastomer", "thickness", "1e-3"}, {"elastomer", "prestretch", "3"},     {"elastomer", "permittivity", "4.11e-11"},
    {"equilibrium", "model", "gent"},   {"equilibrium", "mu", "24.5e3"},      {"equilibrium", "jlim", "110"},
    {"branch.beta", "model", "gent"},   {"branch.beta", "mu", "40e3"},        {"branch.beta", "jlim", "55"},
    {"branch.beta", "tau", "400"},      {"electrode", "thickness", "0.5e-3"}, {"electrode", "model", "gent"},
    {"electrode", "mu", "0.6e3"},       {"electrode", "jlim", "500"},         {"voltage", "waveform", "triangle"},
    {"voltage", "peak", "4000"},        {"voltage", "ramp", "250"},           {"voltage", "cycles", "3"},
};

int main(void) {
  vsc_config cfg;
  vsc_config_init(&cfg);
  vsc_error err;

  /* A typo is refused with the key named and a suggestion. */
  if (vsc_config_set(&cfg, "elastomer", "thicknes", "1e-3", &err) == VSC_EUNKNOWN_KEY) {
    printf("refused %s: %s\n", err.key, err.message);
  } else {
    fprintf(stderr, "config_keys: a misspelt key was accepted\n");
    return 1;
  }

  for (size_t i = 0; i < sizeof keys / sizeof keys[0]; i++) {
    if (vsc_config_set(&cfg, keys[i][0], keys[i][1], keys[i][2], &err) != VSC_OK) {
      fprintf(stderr, "config_keys: [%s] %s: %s\n", keys[i][0], keys[i][1], err.message);
      return 1;
    }
  }
  if (vsc_config_validate(&cfg, &err) != VSC_OK) {
    fprintf(stderr, "config_keys: %s: %s\n", err.key, err.message);
    return 1;
  }

  vsc_result *res = NULL;
  const int status = vsc_run(&cfg, NULL, &res, &err); /* NULL: default options */
  if (status < 0) {
    fprintf(stderr, "config_keys: %s: %s\n", vsc_status_string(status), err.message);
    return 1;
  }
  for (int i = 0; i < vsc_result_n_cycles(res); i++) {
    const vsc_cycle *c = vsc_result_cycle(res, i); /* owned by res */
    printf("cycle %d max_strain %.10f residual_strain %.10f\n", c->cycle, c->max_strain, c->residual_strain);
  }
  printf("first_max_strain %.10f\n", vsc_result_first_max_strain(res));
  if (status == VSC_INSTABILITY) {
    printf("instability at t = %g s\n", vsc_result_instability(res)->time_s);
  }
  vsc_result_free(res);
  return 0;
}
