/* --set overrides: see overrides.h. */
#include "overrides.h"

#include <string.h>

#include "cli.h"

static int is_blank(char ch) {
  return ch == ' ' || ch == '\t';
}

/* Copies [p, p + len) without surrounding blanks; -1 when it does not fit. */
static int copy_trimmed(const char *p, size_t len, char *out, size_t n) {
  while (len > 0 && is_blank(*p)) {
    p++;
    len--;
  }
  while (len > 0 && is_blank(p[len - 1])) {
    len--;
  }
  if (len >= n) {
    return -1;
  }
  memcpy(out, p, len);
  out[len] = '\0';
  return 0;
}

int cli_override_apply(vsc_config *cfg, cli_origins *org, const char *arg, char *msg, size_t n) {
  static const char expected[] = "expected SECTION.KEY=VALUE, e.g. --set branch.beta.tau=150";
  const char *eq = strchr(arg, '=');
  if (eq == NULL) {
    cli_msgf(msg, n, "--set %s: no '=': %s", arg, expected);
    return CLI_EXIT_USAGE;
  }
  char dotted[192];
  if (copy_trimmed(arg, (size_t)(eq - arg), dotted, sizeof dotted) != 0) {
    cli_msgf(msg, n, "--set %s: key too long: %s", arg, expected);
    return CLI_EXIT_USAGE;
  }
  const char *dot = strrchr(dotted, '.');
  if (dot == NULL || dot == dotted || dot[1] == '\0') {
    cli_msgf(msg, n, "--set %s: '%s' is not SECTION.KEY: %s", arg, dotted, expected);
    return CLI_EXIT_USAGE;
  }
  char section[96];
  char key[96];
  if (copy_trimmed(dotted, (size_t)(dot - dotted), section, sizeof section) != 0 ||
      copy_trimmed(dot + 1, strlen(dot + 1), key, sizeof key) != 0 || section[0] == '\0' || key[0] == '\0') {
    cli_msgf(msg, n, "--set %s: '%s' is not SECTION.KEY: %s", arg, dotted, expected);
    return CLI_EXIT_USAGE;
  }
  char value[256];
  if (copy_trimmed(eq + 1, strlen(eq + 1), value, sizeof value) != 0) {
    cli_msgf(msg, n, "--set %s: value too long", arg);
    return CLI_EXIT_USAGE;
  }
  vsc_error err;
  memset(&err, 0, sizeof err);
  if (vsc_config_set(cfg, section, key, value, &err) != VSC_OK) {
    cli_msgf(msg, n, "--set %s: %s", arg, err.message);
    return CLI_EXIT_USAGE;
  }
  if (cli_origins_set_key(org, section, key, 0, arg) != 0) {
    cli_msgf(msg, n, "--set %s: out of memory", arg);
    return CLI_EXIT_NUMERIC;
  }
  return CLI_EXIT_OK;
}
