/* Unit tests of the CLI's pure functions: the INI rewriter of `viscodea
 * fit -o` (cli/fit_ini.c), over the library's INI reader, and the one
 * status -> exit status map of every command (cli/cli.c). (The CSV and
 * INI readers are the library's: tests/test_input.c.) */
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "vtest.h"

/* Every status of the library's table has its documented exit status. */
static void test_exit_map(void) {
#define EXPECT_(name, value, text)                                                                         \
  {                                                                                                        \
    const int code = cli_exit_for_status(name);                                                            \
    int want = CLI_EXIT_USAGE;                                                                             \
    if (name == VSC_OK) {                                                                                  \
      want = CLI_EXIT_OK;                                                                                  \
    } else if (name == VSC_INSTABILITY) {                                                                  \
      want = CLI_EXIT_INSTABILITY;                                                                         \
    } else if (name == VSC_EIO) {                                                                          \
      want = CLI_EXIT_IO;                                                                                  \
    } else if (name == VSC_ENOMEM || name == VSC_ESOLVER || name == VSC_ENOEQUIL || name == VSC_ENOCONV || \
               name == VSC_ESTOPPED || name == VSC_ELIMIT) {                                               \
      want = CLI_EXIT_NUMERIC;                                                                             \
    }                                                                                                      \
    CHECK(code == want);                                                                                   \
    if (code != want) {                                                                                    \
      fprintf(stderr, "  %s -> %d, want %d\n", #name, code, want);                                         \
    }                                                                                                      \
  }
  VSC_STATUS_TABLE(EXPECT_)
#undef EXPECT_
  /* the two statuses the issue found handled differently by two commands */
  CHECK(cli_exit_for_status(VSC_EUNKNOWN_KEY) == CLI_EXIT_USAGE);
  CHECK(cli_exit_for_status(VSC_EIO) == CLI_EXIT_IO);
  CHECK(cli_exit_for_status(-1000) == CLI_EXIT_NUMERIC); /* a code this map does not know */
}

/* The rewrite of text, or NULL. */
static char *rewrite(const char *text, const char *drop, const vsc_ini_value *vals, size_t n, const char *pre) {
  vsc_ini *ini = NULL;
  vsc_error err;
  if (vsc_ini_parse(text, strlen(text), "t.ini", NULL, &ini, &err) != VSC_OK) {
    fprintf(stderr, "parse: %s\n", err.message);
    return NULL;
  }
  char *buf = NULL;
  char *out = NULL;
  if (vsc_ini_rewrite(ini, drop, vals, n, pre, &buf, &err) == VSC_OK) {
    out = strdup(buf);
  }
  vsc_free(buf);
  vsc_ini_free(ini);
  return out;
}

static void test_ini_rewrite(void) {
  const char *text = "; head\n"
                     "[elastomer]\n"
                     "thickness = 1e-3 ; m\n"
                     "\n"
                     "[branch.beta]\n"
                     "  mu = 40e3\n"
                     "jlim = 55\n"
                     "; trailing comment\n"
                     "\n"
                     "[dataset.a]\n"
                     "file = a.csv\n"
                     "electrode.thickness = 0\n"
                     "[voltage]\n"
                     "peak = 4000";
  const vsc_ini_value vals[] = {
      {"branch.beta", "mu", "41000", "fitted"},
      {"branch.beta", "tau", "399", NULL},
      {"equilibrium", "mu", "24500", "new"},
      {"voltage", "peak", "3500", NULL},
  };
  char *out = rewrite(text, "dataset.", vals, 4, "line one\nline two");
  const char *want = "; line one\n"
                     "; line two\n"
                     ";\n"
                     "; head\n"
                     "[elastomer]\n"
                     "thickness = 1e-3 ; m\n"
                     "\n"
                     "[branch.beta]\n"
                     "  mu = 41000 ; fitted\n"
                     "jlim = 55\n"
                     "tau = 399\n"
                     "; trailing comment\n"
                     "\n"
                     "[voltage]\n"
                     "peak = 3500\n"
                     "\n"
                     "[equilibrium]\n"
                     "mu = 24500 ; new\n";
  CHECK(out != NULL && strcmp(out, want) == 0);
  if (out && strcmp(out, want) != 0) {
    fprintf(stderr, "got:\n%s\n---\nwant:\n%s\n", out, want);
  }
  free(out);
  /* nothing to change, nothing dropped: the text comes back byte for byte */
  const char *plain = "[a]\nx = 1 ; c\n\n# end\n";
  out = rewrite(plain, NULL, NULL, 0, NULL);
  CHECK(out != NULL && strcmp(out, plain) == 0);
  free(out);
  /* a ';' glued to the value is part of it, as the reader sees it; the
   * BOM and the other lines are kept byte for byte (CRLF included), the
   * replaced line ends in LF */
  const char *crlf = "\xEF\xBB\xBF[a]\r\nx = 1;2\r\n";
  const vsc_ini_value one[] = {{"a", "x", "3", NULL}};
  out = rewrite(crlf, NULL, one, 1, NULL);
  CHECK(out != NULL && strcmp(out, "\xEF\xBB\xBF[a]\r\nx = 3\n") == 0);
  free(out);
}

int main(void) {
  test_exit_map();
  test_ini_rewrite();
  VTEST_DONE();
}
