/* Helpers every command shares (cli.h). Kept out of main.c so that code
 * which is not a command, such as the fuzz harnesses in tests/fuzz/, can
 * link the CLI's readers without its main(). */
#include "cli.h"

#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

void cli_errorf(const char *fmt, ...) {
  va_list ap;
  va_start(ap, fmt);
  fputs("viscodea: ", stderr);
  vfprintf(stderr, fmt, ap);
  fputc('\n', stderr);
  va_end(ap);
}

void cli_msgf(char *msg, size_t n, const char *fmt, ...) {
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(msg, n, fmt, ap);
  va_end(ap);
}

void cli_format_double(char *buf, size_t n, double v) {
  if (!isfinite(v)) {
    snprintf(buf, n, "%s", "");
    return;
  }
  for (int digits = 15; digits <= 17; digits++) {
    snprintf(buf, n, "%.*g", digits, v);
    if (strtod(buf, NULL) == v) {
      return;
    }
  }
}

int cli_finish_stdout(void) {
  errno = 0;
  if (fflush(stdout) != 0 || ferror(stdout)) {
    cli_errorf("cannot write to standard output: %s", errno ? strerror(errno) : "write error");
    return CLI_EXIT_IO;
  }
  return CLI_EXIT_OK;
}

int cli_exit_for_status(int status) {
  switch (status) {
  case VSC_OK:
    return CLI_EXIT_OK;
  case VSC_INSTABILITY:
    return CLI_EXIT_INSTABILITY;
  case VSC_EIO:
    return CLI_EXIT_IO;
  case VSC_EINVAL:
  case VSC_ERANGE:
  case VSC_EUNKNOWN_KEY:
  case VSC_EMISSING:
  case VSC_EUNKNOWN_SECTION:
  case VSC_EFORMAT:
    return CLI_EXIT_USAGE;
  default: /* VSC_ENOMEM, VSC_ESOLVER, VSC_ENOEQUIL, VSC_ENOCONV, VSC_ESTOPPED, a newer code */
    return status > 0 ? CLI_EXIT_OK : CLI_EXIT_NUMERIC;
  }
}

void cli_print_error(const char *prefix, const vsc_error *err) {
  if (err->file[0] != '\0') {
    fprintf(stderr, "%s\n", err->message);
  } else {
    cli_errorf("%s%s", prefix ? prefix : "", err->message);
  }
}
