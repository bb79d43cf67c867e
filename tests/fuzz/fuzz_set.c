/* Fuzz harness: `--set SECTION.KEY=VALUE` (cli/overrides.c), applied on top
 * of the seed preset, then validation and the message that points back at
 * the offending --set. Each input line is one --set argument.
 *
 * Properties: no crash, leak or undefined behaviour; a refused argument
 * gets a one-line message that starts with "--set ". */
#include <string.h>

#include "cli.h"
#include "fuzz.h"
#include "origins.h"
#include "overrides.h"
#include "viscodea/viscodea.h"

#define MAX_ARGS 16

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
  /* The arguments must outlive the origins (as argv does): keep them all. */
  char *args[MAX_ARGS];
  int n_args = 0;
  size_t pos = 0;
  while (pos < size && n_args < MAX_ARGS) {
    const uint8_t *nl = memchr(data + pos, '\n', size - pos);
    const size_t len = nl ? (size_t)(nl - (data + pos)) : size - pos;
    args[n_args] = malloc(len + 1);
    if (args[n_args] == NULL) {
      break;
    }
    memcpy(args[n_args], data + pos, len);
    args[n_args][len] = '\0'; /* argv strings end at the first NUL, as here */
    n_args++;
    pos += len + 1;
  }
  vsc_config cfg;
  vsc_config_init_seed(&cfg, VSC_SEED_HYDROGEL);
  cli_origins org;
  cli_origins_init(&org, "seed.ini");
  char msg[CLI_MSG_MAX];
  int refused = 0;
  for (int i = 0; i < n_args && !refused; i++) {
    msg[0] = '\0';
    const int rc = cli_override_apply(&cfg, &org, args[i], msg, sizeof msg);
    FUZZ_ASSERT(rc == CLI_EXIT_OK || rc == CLI_EXIT_USAGE);
    if (rc != CLI_EXIT_OK) {
      FUZZ_ASSERT(strncmp(msg, "--set ", 6) == 0 && strchr(msg, '\n') == NULL);
      refused = 1;
    }
  }
  if (!refused) {
    vsc_error err;
    memset(&err, 0, sizeof err);
    if (vsc_config_validate(&cfg, &err) != VSC_OK) {
      FUZZ_ASSERT(err.message[0] != '\0');
      cli_origins_explain(&org, &err, msg, sizeof msg);
      FUZZ_ASSERT(msg[0] != '\0' && strnlen(msg, sizeof msg) < sizeof msg);
    }
  }
  cli_origins_free(&org);
  for (int i = 0; i < n_args; i++) {
    free(args[i]);
  }
  return 0;
}
