/* Helpers shared by the commands. */
#include "args.h"

#include <stdio.h>
#include <string.h>

#include "cli.h"
#include "overrides.h"

const char *cli_option_value(int argc, char **argv, int *i, const char *name, int *missing) {
  const char *arg = argv[*i];
  const size_t len = strlen(name);
  if (strncmp(arg, name, len) != 0) {
    return NULL;
  }
  if (arg[len] == '=' && name[1] == '-') {
    return arg + len + 1;
  }
  if (arg[len] != '\0') {
    return NULL;
  }
  if (*i + 1 >= argc) {
    *missing = 1;
    return NULL;
  }
  return argv[++*i];
}

void cli_print_diagnostic(const char *path, const char *msg) {
  const size_t len = strlen(path);
  if (strncmp(msg, path, len) == 0 && msg[len] == ':') {
    fprintf(stderr, "%s\n", msg);
  } else {
    cli_errorf("%s", msg);
  }
}

int cli_load_config(const char *path, const cli_config_extra *extra, const char *const *sets, int n_sets,
                    int validate, vsc_config *cfg, cli_origins *org) {
  char msg[CLI_MSG_MAX];
  int rc = cli_config_load_ex(path, cfg, org, extra, msg, sizeof msg);
  for (int i = 0; i < n_sets && rc == CLI_EXIT_OK; i++) {
    rc = cli_override_apply(cfg, org, sets[i], msg, sizeof msg);
  }
  if (rc == CLI_EXIT_OK) {
    rc = cli_config_resolve_paths(path, cfg, org, msg, sizeof msg);
  }
  vsc_error err;
  memset(&err, 0, sizeof err);
  if (rc == CLI_EXIT_OK && validate && vsc_config_validate(cfg, &err) != VSC_OK) {
    cli_origins_explain(org, &err, msg, sizeof msg);
    rc = CLI_EXIT_USAGE;
  }
  if (rc != CLI_EXIT_OK) {
    cli_print_diagnostic(path, msg);
  }
  return rc;
}
