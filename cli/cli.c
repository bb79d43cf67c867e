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
#include <unistd.h>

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

/* snprintf's "%.*g" of a number with p (< 17) significant digits from
 * its 17 significant digits d[0..16] (the leading one nonzero unless the
 * number is 0) and decimal exponent x10: rounded half up, which is the
 * correct rounding of the number itself unless the dropped digits are
 * exactly a half at 17 digits (then the 17 digits are themselves rounded
 * and the tie is undecided: returns 0 and the caller asks snprintf).
 * out holds at least 32 characters. */
static int g_from_digits(char *out, int neg, const char *d17, int x10, int p) {
  char d[17];
  memcpy(d, d17, sizeof d);
  int rest = 0; /* the dropped digits after the first are not all zero */
  for (int i = p + 1; i < 17; i++) {
    rest |= d[i] != '0';
  }
  if (p < 17) {
    if (d[p] == '5' && !rest) {
      return 0;
    }
    if (d[p] >= '5') {
      int i = p - 1;
      while (i >= 0 && d[i] == '9') {
        d[i--] = '0';
      }
      if (i >= 0) {
        d[i]++;
      } else {
        d[0] = '1'; /* 9.99..9 -> 10.0 */
        x10++;
      }
    }
  }
  int k = p; /* significant digits left after dropping trailing zeros */
  while (k > 1 && d[k - 1] == '0') {
    k--;
  }
  char *o = out;
  if (neg) {
    *o++ = '-';
  }
  if (x10 < -4 || x10 >= p) {
    *o++ = d[0];
    if (k > 1) {
      *o++ = '.';
      memcpy(o, d + 1, (size_t)(k - 1));
      o += k - 1;
    }
    const int e = x10 < 0 ? -x10 : x10;
    *o++ = 'e';
    *o++ = x10 < 0 ? '-' : '+';
    if (e >= 100) {
      *o++ = (char)('0' + e / 100);
    }
    *o++ = (char)('0' + e / 10 % 10);
    *o++ = (char)('0' + e % 10);
  } else if (x10 >= 0) {
    for (int i = 0; i <= x10; i++) {
      *o++ = i < k ? d[i] : '0';
    }
    if (k > x10 + 1) {
      *o++ = '.';
      memcpy(o, d + x10 + 1, (size_t)(k - x10 - 1));
      o += k - x10 - 1;
    }
  } else {
    *o++ = '0';
    *o++ = '.';
    for (int i = 0; i < -x10 - 1; i++) {
      *o++ = '0';
    }
    memcpy(o, d, (size_t)k);
    o += k;
  }
  *o = '\0';
  return 1;
}

void cli_format_double(char *buf, size_t n, double v) {
  if (!isfinite(v)) {
    snprintf(buf, n, "%s", "");
    return;
  }
  /* One conversion to 17 digits, and the 15- and 16-digit texts rounded
   * from its digits (as snprintf would print them: tests/cli); snprintf
   * per precision where a tie leaves the rounding undecided. */
  char e17[40];
  char text[40];
  snprintf(e17, sizeof e17, "%.16e", v);
  const int neg = e17[0] == '-';
  const char *m = e17 + neg; /* d.dddddddddddddddde+XX */
  char d[17];
  d[0] = m[0];
  memcpy(d + 1, m + 2, 16);
  const int x10 = atoi(m + 19);
  for (int digits = 15; digits <= 17; digits++) {
    if (!g_from_digits(text, neg, d, x10, digits)) {
      snprintf(text, sizeof text, "%.*g", digits, v);
    }
    if (digits == 17 || strtod(text, NULL) == v) {
      break;
    }
  }
  if (n > 0) {
    const size_t len = strlen(text);
    const size_t k = len < n ? len : n - 1;
    memcpy(buf, text, k);
    buf[k] = '\0';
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
  default: /* VSC_ENOMEM, VSC_ESOLVER, VSC_ENOEQUIL, VSC_ENOCONV, VSC_ELIMIT, VSC_ESTOPPED, a newer code */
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

/* The threads by default: OMP_NUM_THREADS when it is a positive whole
 * number (the variable a user of parallel programs sets), else the cores. */
int cli_default_threads(void) {
  const char *env = getenv("OMP_NUM_THREADS");
  char *end = NULL;
  const long n = env ? strtol(env, &end, 10) : 0;
  if (env && end != env && (*end == '\0' || *end == ',') && n >= 1 && n <= CLI_MAX_THREADS) {
    return (int)n;
  }
  const long cores = sysconf(_SC_NPROCESSORS_ONLN);
  return cores >= 1 ? (int)(cores < CLI_MAX_THREADS ? cores : CLI_MAX_THREADS) : 1;
}
