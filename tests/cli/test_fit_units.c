/* Unit tests of the CLI's pure text functions used by `viscodea fit`: the
 * CSV reader (cli/csv_table.c) and the INI rewriter (cli/fit_ini.c). */
#include <stdlib.h>
#include <string.h>

#include "csv_table.h"
#include "fit_ini.h"
#include "vtest.h"

static cli_csv_table *parse(const char *text, int *rc, char *msg, size_t n) {
  cli_csv_table *t = NULL;
  *rc = cli_csv_parse(text, strlen(text), "f.csv", &t, msg, n);
  return t;
}

static void test_csv_good(void) {
  char msg[256];
  int rc = 0;
  /* BOM, CRLF, comments, blanks, quoted names, exponents, no final newline */
  const char *text =
      "\xEF\xBB\xBF# exported\r\n\r\n \"time\" , areal_strain\r\n0, 1e-3\r\n# gap\r\n 2.5 ,-4E-2";
  cli_csv_table *t = parse(text, &rc, msg, sizeof msg);
  CHECK(rc == 0 && t != NULL);
  if (t) {
    CHECK(t->n_cols == 2 && t->n_rows == 2 && t->header_line == 3);
    CHECK(strcmp(t->names[0], "time") == 0 && strcmp(t->names[1], "areal_strain") == 0);
    CHECK(t->values[0] == 0.0 && t->values[1] == 1e-3 && t->values[2] == 2.5 && t->values[3] == -4e-2);
    CHECK(t->lines[0] == 4 && t->lines[1] == 6);
    CHECK(cli_csv_column(t, "areal_strain") == 1 && cli_csv_column(t, "strain") == -1);
  }
  cli_csv_free(t);
  /* many rows: the row buffer grows */
  size_t cap = 64 + 20 * 5000;
  char *big = malloc(cap);
  size_t used = (size_t)snprintf(big, cap, "a,b,c\n");
  for (int i = 0; i < 5000; i++) {
    used += (size_t)snprintf(big + used, cap - used, "%d,%d.5,-%d\n", i, i, i);
  }
  t = NULL;
  CHECK(cli_csv_parse(big, used, "big", &t, msg, sizeof msg) == 0 && t && t->n_rows == 5000);
  if (t) {
    CHECK(t->values[3 * 4999 + 1] == 4999.5 && t->lines[4999] == 5001);
  }
  cli_csv_free(t);
  free(big);
}

static void test_csv_bad(void) {
  static const struct {
    const char *text;
    const char *want;
  } cases[] = {
      {"", "f.csv: no header line"},
      {"# c\n\n", "f.csv: no header line"},
      {"a,b\n", "f.csv:1: a header but no data rows"},
      {"a,,b\n1,2,3\n", "f.csv:1: header column 2 has no name"},
      {"a,a\n1,2\n", "f.csv:1: column 'a' appears twice"},
      {"a,\"b\n1,2\n", "f.csv:1: header column 2: quotes only around a whole name"},
      {"a,b\n1,2\n3\n", "f.csv:3: 1 cell(s), but the header (line 1) has 2 columns (missing 'b')"},
      {"a,b\n1,2,3,4\n", "f.csv:2: 4 cells, but the header (line 1) has 2 columns"},
      {"a,b\n1,\n", "f.csv:2: column 'b' is empty"},
      {"a,b\n1,x\n", "f.csv:2: column 'b': 'x' is not a number"},
      {"a,b\n1,2x\n", "f.csv:2: column 'b': '2x' is not a number"},
      {"a,b\n1,nan\n", "f.csv:2: column 'b': 'nan' is not a finite number"},
      {"a,b\n1,-inf\n", "f.csv:2: column 'b': '-inf' is not a finite number"},
      {"a,b\n1,1e999\n", "f.csv:2: column 'b': '1e999' is not a finite number"},
      {"a,b\n1,\"2\"\n", "f.csv:2: column 'b': '\"2\"' is not a number"},
      {"a;b\n1;2\n", "f.csv:2: column 'a;b': '1;2' is not a number"},
  };
  for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
    char msg[256];
    int rc = 0;
    cli_csv_table *t = parse(cases[i].text, &rc, msg, sizeof msg);
    CHECK(rc == -1 && t == NULL);
    if (strncmp(msg, cases[i].want, strlen(cases[i].want)) != 0) {
      fprintf(stderr, "case %zu: got '%s', want '%s...'\n", i, msg, cases[i].want);
      CHECK(0);
    }
  }
  /* a NUL byte inside the text */
  const char nul[] = "a\n1\n2\x00"
                     "3\n";
  char msg[256];
  cli_csv_table *t = NULL;
  CHECK(cli_csv_parse(nul, sizeof nul - 1, "f.csv", &t, msg, sizeof msg) == -1 && strstr(msg, "f.csv:3: ") &&
        strstr(msg, "NUL"));
  /* a very long cell is reported, not copied */
  char *longcell = malloc(2000);
  strcpy(longcell, "a\n");
  memset(longcell + 2, '1', 1500);
  strcpy(longcell + 1502, "\n");
  CHECK(cli_csv_parse(longcell, strlen(longcell), "f.csv", &t, msg, sizeof msg) == -1 &&
        strstr(msg, "f.csv:2:"));
  free(longcell);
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
  const cli_ini_value vals[] = {
      {"branch.beta", "mu", "41000", "fitted"},
      {"branch.beta", "tau", "399", NULL},
      {"equilibrium", "mu", "24500", "new"},
      {"voltage", "peak", "3500", NULL},
  };
  char *out = NULL;
  CHECK(cli_ini_rewrite(text, strlen(text), "dataset.", vals, 4, "line one\nline two", &out) == 0);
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
  CHECK(cli_ini_rewrite(plain, strlen(plain), NULL, NULL, 0, NULL, &out) == 0 && strcmp(out, plain) == 0);
  free(out);
}

int main(void) {
  test_csv_good();
  test_csv_bad();
  test_ini_rewrite();
  VTEST_DONE();
}
