/* Helpers every command shares (cli.h). Kept out of main.c so that code
 * which is not a command, such as the fuzz harnesses in tests/fuzz/, can
 * link the CLI's readers without its main(). */
#include "cli.h"

#include <errno.h>
#include <stdarg.h>
#include <stdio.h>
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

int cli_finish_stdout(void) {
  errno = 0;
  if (fflush(stdout) != 0 || ferror(stdout)) {
    cli_errorf("cannot write to standard output: %s", errno ? strerror(errno) : "write error");
    return CLI_EXIT_IO;
  }
  return CLI_EXIT_OK;
}
