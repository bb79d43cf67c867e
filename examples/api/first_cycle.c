/* The smallest use of libviscodea: the seed paper's actuator, one voltage
 * cycle, its maximum areal strain.
 *
 *   cc first_cycle.c $(pkg-config --cflags --libs viscodea) -o first_cycle
 *   ./first_cycle            # hydrogel electrodes
 *   ./first_cycle grease     # carbon-grease (compliant) electrodes
 *
 * Prints one line: "CASE first_max_strain VALUE". Exit status 0 on success,
 * 1 on a failure (the library's message on stderr). */
#include <stdio.h>
#include <string.h>

#include <viscodea/viscodea.h>

int main(int argc, char **argv) {
  const int grease = argc > 1 && strcmp(argv[1], "grease") == 0;
  vsc_config cfg;
  vsc_config_init_seed(&cfg, grease ? VSC_SEED_CARBON_GREASE : VSC_SEED_HYDROGEL);

  vsc_error err;
  /* One cycle is enough for its maximum: later cycles cannot change it. */
  if (vsc_config_set_number(&cfg, "voltage.cycles", 1, &err) != VSC_OK) {
    fprintf(stderr, "first_cycle: %s\n", err.message);
    return 1;
  }
  vsc_run_options opt;
  vsc_run_options_default(&opt);
  opt.record_history = 0;
  opt.compute_steady = 0;

  vsc_result *res = NULL;
  const int status = vsc_run(&cfg, &opt, &res, &err);
  if (status < 0) {
    /* res is NULL on failure: nothing to free. */
    fprintf(stderr, "first_cycle: %s: %s\n", vsc_status_string(status), err.message);
    return 1;
  }
  printf("%s first_max_strain %.10f\n", grease ? "grease" : "hydrogel", vsc_result_first_max_strain(res));
  vsc_result_free(res);
  return 0;
}
