/* The library's input layer (src/ini.c, src/table.c): the INI grammar and
 * its messages, overrides, a fit's [dataset.NAME] sections, paths relative
 * to the INI file, errors pointing at their line; the CSV table grammar,
 * the column-name rule with units, and the rule for measured strain. Every
 * error path once. */
#define _POSIX_C_SOURCE 200809L /* mkdtemp */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "viscodea/viscodea.h"
#include "vtest.h"

static int contains(const char *s, const char *part) { return strstr(s, part) != NULL; }

static const char SEED[] = "[elastomer]\n"
                           "thickness = 1e-3\n"
                           "prestretch = 3\n"
                           "permittivity = 4.11e-11\n"
                           "[equilibrium]\n"
                           "mu = 24.5e3\n"
                           "jlim = 110\n"
                           "[branch.beta]\n"
                           "mu = 40e3\n"
                           "jlim = 55\n"
                           "tau = 400\n"
                           "[electrode]\n"
                           "thickness = 0.5e-3\n"
                           "mu = 0.6e3\n"
                           "jlim = 500\n"
                           "[voltage]\n"
                           "peak = 4000\n"
                           "ramp = 250\n"
                           "cycles = 30\n";

/* Parse text and build its configuration; the status of the first error. */
static int config_of(const char *text, int flags, vsc_config *cfg, vsc_error *err) {
  vsc_ini *ini = NULL;
  memset(err, 0, sizeof *err);
  int rc = vsc_ini_parse(text, strlen(text), "t.ini", "dir", &ini, err);
  if (rc == VSC_OK) {
    rc = vsc_ini_config(ini, cfg, flags, err);
  }
  vsc_ini_free(ini);
  return rc;
}

/* The text must be refused with this status and a message starting so. */
static void expect_ini_error(const char *text, int status, const char *start) {
  vsc_config cfg;
  vsc_error err;
  const int rc = config_of(text, 0, &cfg, &err);
  CHECK(rc == status && err.status == status);
  CHECK(strncmp(err.message, start, strlen(start)) == 0);
  if (rc != status || strncmp(err.message, start, strlen(start)) != 0) {
    fprintf(stderr, "  got %d '%s', want %d '%s...'\n", rc, err.message, status, start);
  }
}

static void test_ini_grammar(void) {
  vsc_config a;
  vsc_config b;
  vsc_error err;
  vsc_config seed;
  vsc_config_init_seed(&seed, VSC_SEED_HYDROGEL);
  CHECK(config_of(SEED, 0, &a, &err) == VSC_OK);
  CHECK(vsc_config_validate(&a, &err) == VSC_OK);
  CHECK(a.n_branches == 1 && a.branch[0].tau_s == seed.branch[0].tau_s && a.voltage.cycles == 30);
  /* what the project's files use: BOM, CRLF, comments with ';' and '#'
   * (whole-line and after a blank, also after a header), indentation,
   * blanks inside brackets, tabs, no final newline, a section opened twice */
  const char *fancy = "\xEF\xBB\xBF; comment\r\n# another\r\n"
                      "[ elastomer ]   ; H0 and friends\r\n"
                      "\tthickness\t=\t1e-3   # m\r\n"
                      "  prestretch = 3 ; not stated by the seed\r\n"
                      "[equilibrium]\r\nmu = 24.5e3\r\njlim = 110\r\n"
                      "[branch.beta]\r\nmu = 40e3\r\njlim = 55\r\ntau = 400\r\n"
                      "[electrode]\r\nthickness = 0.5e-3\r\nmu = 0.6e3\r\njlim = 500\r\n"
                      "[voltage]\r\npeak = 4000\r\nramp = 250\r\ncycles = 30\r\n"
                      "[elastomer]\npermittivity = 4.11e-11";
  CHECK(config_of(fancy, 0, &b, &err) == VSC_OK);
  CHECK(memcmp(&a, &b, sizeof a) == 0);
  /* an empty value is a value (the key then says what it expects) */
  expect_ini_error("[voltage]\npeak =\n", VSC_EINVAL, "t.ini:2: [voltage] peak: voltage.peak = '': expected a number");
  /* a ';' or '#' glued to the value is part of it */
  expect_ini_error("[branch.beta]\ntau = 400;s\n", VSC_EINVAL, "t.ini:2: [branch.beta] tau: branch.beta.tau = '400;s'");
  expect_ini_error("[branch.beta]\ntau = 400#s\n", VSC_EINVAL, "t.ini:2: [branch.beta] tau: branch.beta.tau = '400#s'");
  /* every syntax error once, with its line */
  expect_ini_error("thickness = 1\n", VSC_EFORMAT, "t.ini:1: thickness: key outside any section");
  expect_ini_error("[elastomer]\nthickness = 1\nthickness = 2\n", VSC_EFORMAT,
                   "t.ini:3: [elastomer] thickness: duplicate key, already set on line 2");
  expect_ini_error("[elastomer]\nthickness = 1\n[elastomer]\nthickness = 2\n", VSC_EFORMAT,
                   "t.ini:4: [elastomer] thickness: duplicate key, already set on line 2");
  expect_ini_error("[elastomer\n", VSC_EFORMAT, "t.ini:1: a section header needs a closing ']'");
  expect_ini_error("[elastomer] x\n", VSC_EFORMAT, "t.ini:1: unexpected text after the section header");
  expect_ini_error("\n[ ]\n", VSC_EFORMAT, "t.ini:2: empty section name '[]'");
  expect_ini_error("[a[b]\n", VSC_EFORMAT, "t.ini:1: a section name cannot contain '[' or ']'");
  expect_ini_error("[elastomer]\njust words\n", VSC_EFORMAT,
                   "t.ini:2: expected '[section]' or 'key = value', found 'just words'");
  expect_ini_error("[elastomer]\nthickness: 1e-3\n", VSC_EFORMAT, "t.ini:2: expected '[section]' or 'key = value'");
  expect_ini_error("[elastomer]\n = 1\n", VSC_EFORMAT, "t.ini:2: expected 'key = value': no key before the '='");
  expect_ini_error("[elastomer]\nthick\xff = 1\n", VSC_EFORMAT, "t.ini:2: not UTF-8 text");
  expect_ini_error("[elastomer]\n\xC0\xAF = 1\n", VSC_EFORMAT, "t.ini:2: not UTF-8 text"); /* overlong '/' */
  char longname[200];
  snprintf(longname, sizeof longname, "[%096d]\n", 0);
  expect_ini_error(longname, VSC_EFORMAT, "t.ini:1: section name longer than 95 characters");
  snprintf(longname, sizeof longname, "[elastomer]\n%096d = 1\n", 0);
  expect_ini_error(longname, VSC_EFORMAT, "t.ini:2: key longer than 95 characters");
  const char nul[] = "[elastomer]\nthick\0ness = 1\n";
  vsc_ini *ini = NULL;
  CHECK(vsc_ini_parse(nul, sizeof nul - 1, "t.ini", NULL, &ini, &err) == VSC_EFORMAT && ini == NULL);
  CHECK(contains(err.message, "t.ini:2: the line contains a NUL byte") && err.line == 2);
  CHECK(strcmp(err.file, "t.ini") == 0);
  /* valid UTF-8 beyond ASCII is fine (in a comment, in a path) */
  CHECK(config_of("[elastomer] ; \xC2\xB5m, \xE2\x80\x94, \xF0\x9F\x98\x80\nthickness = 1e-3\n", 0, &b, &err) ==
        VSC_OK);
  /* the keys' meaning, at their line */
  expect_ini_error("[elastomr]\n", VSC_EUNKNOWN_SECTION,
                   "t.ini:1: [elastomr]: unknown section [elastomr] (did you mean 'elastomer'?)");
  expect_ini_error("[datset.grease]\n", VSC_EUNKNOWN_SECTION,
                   "t.ini:1: [datset.grease]: unknown section [datset.grease] (did you mean 'dataset.grease'?)");
  expect_ini_error("[elastomer]\nthicknes = 1\n", VSC_EUNKNOWN_KEY,
                   "t.ini:2: [elastomer] thicknes: unknown key 'thicknes' in [elastomer] (did you mean 'thickness'?)");
  expect_ini_error("[branch.a b]\n", VSC_EINVAL, "t.ini:1: [branch.a b]: [branch.a b]: a branch name is 1 to 47");
  /* the first error in the file is the one reported: in order of lines */
  expect_ini_error("[elastomer]\nthicknes = 1\n[voltag]\n", VSC_EUNKNOWN_KEY, "t.ini:2:");
  /* a fit's configuration run as a simulation: the hint */
  expect_ini_error("[dataset.grease]\nfile = g.csv\n", VSC_EUNKNOWN_SECTION,
                   "t.ini:1: [dataset.grease]: unknown section");
  CHECK(config_of("[dataset.grease]\nfile = g.csv\n", 0, &b, &err) == VSC_EUNKNOWN_SECTION);
  CHECK(contains(err.message, "`viscodea fit`") && contains(err.message, "viscodea fit -o"));
  /* too big */
  char *big = calloc(VSC_INI_MAX_BYTES + 2, 1);
  CHECK(big != NULL);
  if (big) {
    memset(big, '\n', VSC_INI_MAX_BYTES + 1);
    CHECK(vsc_ini_parse(big, VSC_INI_MAX_BYTES + 1, "big.ini", NULL, &ini, &err) == VSC_EFORMAT);
    CHECK(contains(err.message, "big.ini: larger than"));
    CHECK(vsc_ini_parse(big, VSC_INI_MAX_BYTES, "big.ini", NULL, &ini, &err) == VSC_OK);
    vsc_ini_free(ini);
    free(big);
  }
  /* many keys: duplicates found in linear time, every key found */
  size_t cap = 64 + 40 * 20000;
  char *many = malloc(cap);
  size_t used = (size_t)snprintf(many, cap, "[dataset.x]\nfile = d.csv\n");
  for (int i = 0; i < 20000; i++) {
    used += (size_t)snprintf(many + used, cap - used, "branch.b%d.tau = %d\n", i, i + 1);
  }
  CHECK(vsc_ini_parse(many, used, "many.ini", NULL, &ini, &err) == VSC_OK && vsc_ini_n_entries(ini) == 20002);
  CHECK(vsc_ini_line(ini, "dataset.x", "branch.b19999.tau") == 20002);
  vsc_ini_free(ini);
  used += (size_t)snprintf(many + used, cap - used, "branch.b7.tau = 1\n");
  CHECK(vsc_ini_parse(many, used, "many.ini", NULL, &ini, &err) == VSC_EFORMAT);
  CHECK(contains(err.message, "many.ini:20003: [dataset.x] branch.b7.tau: duplicate key, already set on line 10"));
  free(many);
}

static void test_ini_entries_and_locate(void) {
  vsc_ini *ini = NULL;
  vsc_error err;
  const char *text = "[elastomer]\nthickness = 1e-3\nprestretch = 3\npermittivity = 4.11e-11\n"
                     "[equilibrium]\nmu = 24.5e3\njlim = 110\n"
                     "[voltage]\npeak = 4000\nramp = 250\ncycles = 30\n";
  CHECK(vsc_ini_parse(text, strlen(text), "c.ini", NULL, &ini, &err) == VSC_OK);
  CHECK(vsc_ini_n_entries(ini) == 11);
  const char *section = NULL;
  const char *key = NULL;
  const char *value = NULL;
  int line = 0;
  CHECK(vsc_ini_entry(ini, 0, &section, &key, &value, &line) == VSC_OK);
  CHECK(strcmp(section, "elastomer") == 0 && key == NULL && value == NULL && line == 1);
  CHECK(vsc_ini_entry(ini, 5, &section, &key, &value, &line) == VSC_OK);
  CHECK(strcmp(section, "equilibrium") == 0 && strcmp(key, "mu") == 0 && strcmp(value, "24.5e3") == 0 && line == 6);
  CHECK(vsc_ini_entry(ini, 11, NULL, NULL, NULL, NULL) == VSC_ERANGE);
  CHECK(vsc_ini_line(ini, "voltage", NULL) == 8 && vsc_ini_line(ini, "voltage", "cycles") == 11);
  CHECK(vsc_ini_line(ini, "branch.beta", NULL) == 0);
  size_t len = 0;
  CHECK(strcmp(vsc_ini_text(ini, &len), text) == 0 && len == strlen(text));
  CHECK(strcmp(vsc_ini_file_name(ini), "c.ini") == 0);
  /* overrides: checked at once, applied after the file, the last one wins */
  CHECK(vsc_ini_override(ini, " voltage.peak = 3000 ", NULL, &err) == VSC_OK);
  CHECK(vsc_ini_override(ini, "voltage.peak=3500", NULL, &err) == VSC_OK);
  CHECK(vsc_ini_override(ini, "equilibrium.jlim=15", NULL, &err) == VSC_OK);
  CHECK(vsc_ini_override(ini, "voltage.peak 3000", NULL, &err) == VSC_EINVAL);
  CHECK(strcmp(err.message, "--set voltage.peak 3000: no '=': expected SECTION.KEY=VALUE, e.g. branch.beta.tau=150") ==
        0);
  CHECK(vsc_ini_override(ini, "peak=3", NULL, &err) == VSC_EINVAL &&
        contains(err.message, "'peak' is not SECTION.KEY"));
  CHECK(vsc_ini_override(ini, "voltage.peek=3", "set voltage.peek", &err) == VSC_EUNKNOWN_KEY);
  CHECK(strncmp(err.message, "set voltage.peek: unknown key 'peek'", strlen("set voltage.peek: unknown key 'peek'")) ==
            0 &&
        strcmp(err.key, "voltage.peek") == 0);
  CHECK(vsc_ini_override(ini, "voltag.peak=3", NULL, &err) == VSC_EUNKNOWN_SECTION);
  CHECK(vsc_ini_override(ini, "voltage.cycles=0", NULL, &err) == VSC_EINVAL);
  CHECK(contains(err.message, "--set voltage.cycles=0: voltage.cycles = 0: must be between 1 and 100000000"));
  vsc_config cfg;
  CHECK(vsc_ini_config(ini, &cfg, 0, &err) == VSC_OK && cfg.voltage.peak_V == 3500.0 && cfg.equilibrium.jlim == 15);
  /* a validation error points at the line, the override, or the section */
  CHECK(vsc_config_validate(&cfg, &err) == VSC_EINVAL && strcmp(err.key, "equilibrium.jlim") == 0);
  CHECK(vsc_ini_locate(ini, &err) == VSC_EINVAL);
  CHECK(contains(err.message, "--set equilibrium.jlim=15: equilibrium.jlim = 15: must be > 15.0123") &&
        strncmp(err.message, "--set ", 6) == 0);
  CHECK(err.file[0] == '\0' && err.line == 0);
  vsc_ini_free(ini);
  CHECK(vsc_ini_parse(text, strlen(text), "c.ini", NULL, &ini, &err) == VSC_OK);
  CHECK(vsc_ini_override(ini, "elastomer.prestretch=8", NULL, &err) == VSC_OK);
  CHECK(vsc_ini_config(ini, &cfg, 0, &err) == VSC_OK && vsc_config_validate(&cfg, &err) == VSC_EINVAL);
  vsc_ini_locate(ini, &err);
  CHECK(strncmp(err.message, "c.ini:7: [equilibrium] jlim: equilibrium.jlim = 110: must be >",
                strlen("c.ini:7: [equilibrium] jlim: equilibrium.jlim = 110: must be >")) == 0);
  CHECK(strcmp(err.file, "c.ini") == 0 && err.line == 7);
  /* located once: a second call leaves it */
  char first[sizeof err.message];
  snprintf(first, sizeof first, "%s", err.message);
  vsc_ini_locate(ini, &err);
  CHECK(strcmp(first, err.message) == 0);
  /* missing keys: at their section, or the file */
  vsc_error_set(&err, VSC_EMISSING, "voltage.frequency", "missing required key voltage.frequency");
  vsc_ini_locate(ini, &err);
  CHECK(strcmp(err.message, "c.ini:8: [voltage] frequency: missing required key voltage.frequency (add it to the "
                            "[voltage] section that starts on line 8)") == 0);
  vsc_error_set(&err, VSC_EMISSING, "branch.beta.tau", "missing required key branch.beta.tau");
  vsc_ini_locate(ini, &err);
  CHECK(strcmp(err.message, "c.ini: [branch.beta] tau: missing required key branch.beta.tau (the file has no "
                            "[branch.beta] section)") == 0);
  /* a default, and no key */
  vsc_error_set(&err, VSC_EINVAL, "solver.rtol", "solver.rtol = 1: bad");
  vsc_ini_locate(ini, &err);
  CHECK(strcmp(err.message, "c.ini: [solver] rtol: solver.rtol = 1: bad") == 0 && err.line == 0);
  vsc_error_set(&err, VSC_ESOLVER, "", "the integrator failed");
  vsc_ini_locate(ini, &err);
  CHECK(strcmp(err.message, "c.ini: the integrator failed") == 0);
  vsc_ini_free(ini);
  /* vsc_config_override: the same syntax on a configuration */
  vsc_config_init_seed(&cfg, VSC_SEED_HYDROGEL);
  CHECK(vsc_config_override(&cfg, "branch.beta.tau=150", NULL, &err) == VSC_OK && cfg.branch[0].tau_s == 150.0);
  CHECK(vsc_config_override(&cfg, "branch.beta.tau", "set x", &err) == VSC_EINVAL &&
        contains(err.message, "set x: no '='"));
  /* text of a key, read back by vsc_config_set to the same value */
  char text_buf[64];
  CHECK(vsc_config_get_text(&cfg, "branch.beta.tau", text_buf, sizeof text_buf, &err) == VSC_OK);
  CHECK(strcmp(text_buf, "150") == 0);
  cfg.thickness_m = 0.1 + 0.2;
  CHECK(vsc_config_get_text(&cfg, "elastomer.thickness", text_buf, sizeof text_buf, &err) == VSC_OK);
  CHECK(strcmp(text_buf, "0.30000000000000004") == 0);
  CHECK(vsc_config_get_text(&cfg, "equilibrium.model", text_buf, sizeof text_buf, &err) == VSC_OK);
  CHECK(strcmp(text_buf, "gent") == 0);
  CHECK(vsc_config_get_text(&cfg, "voltage.bipolar", text_buf, sizeof text_buf, &err) == VSC_OK);
  CHECK(strcmp(text_buf, "false") == 0);
  CHECK(vsc_config_get_text(&cfg, "voltage.cycles", text_buf, 2, &err) == VSC_EINVAL);
  CHECK(vsc_config_get_text(&cfg, "branch.gamma.tau", text_buf, sizeof text_buf, &err) == VSC_EUNKNOWN_KEY);
}

static void test_ini_datasets_and_paths(void) {
  char text[4096];
  snprintf(text, sizeof text,
           "%s[voltage]\nwaveform = csv\nfile = trace.csv\n"
           "[dataset.grease]\nfile = grease.csv\nelectrode.thickness = 0\n"
           "[dataset.abs]\nfile = /data/h.csv\nelectrode.thickness = -1\n",
           "[elastomer]\nthickness = 1e-3\nprestretch = 3\npermittivity = 4.11e-11\n"
           "[equilibrium]\nmu = 24.5e3\njlim = 110\n[electrode]\nthickness = 0.5e-3\nmu = 600\njlim = 500\n");
  /* the out-of-range -1 is refused when the dataset is checked, at its line */
  vsc_config cfg;
  vsc_error err;
  CHECK(config_of(text, VSC_INI_DATASETS, &cfg, &err) == VSC_EINVAL);
  CHECK(contains(err.message, "t.ini:20: [dataset.abs] electrode.thickness: electrode.thickness = -1: must be >= 0"));
  char *fix = strstr(text, "thickness = -1");
  memcpy(fix, "thickness = 9 ", 14);
  vsc_ini *ini = NULL;
  CHECK(vsc_ini_parse(text, strlen(text), "t.ini", "/cfg/dir", &ini, &err) == VSC_OK);
  CHECK(vsc_ini_config(ini, &cfg, VSC_INI_DATASETS, &err) == VSC_OK);
  /* a relative path in the file is beside it; an absolute one as it is */
  CHECK(strcmp(cfg.voltage.file, "/cfg/dir/trace.csv") == 0);
  CHECK(vsc_ini_n_datasets(ini) == 2);
  CHECK(strcmp(vsc_ini_dataset_name(ini, 0), "grease") == 0 &&
        strcmp(vsc_ini_dataset_file(ini, 0), "/cfg/dir/grease.csv") == 0);
  CHECK(strcmp(vsc_ini_dataset_file(ini, 1), "/data/h.csv") == 0 && vsc_ini_dataset_name(ini, 2) == NULL);
  vsc_config d;
  CHECK(vsc_ini_dataset_config(ini, 0, &cfg, &d, &err) == VSC_OK && d.electrode_thickness_m == 0.0);
  CHECK(vsc_ini_dataset_config(ini, 1, &cfg, &d, &err) == VSC_OK && d.electrode_thickness_m == 9.0);
  CHECK(vsc_ini_dataset_config(ini, 2, &cfg, &d, &err) == VSC_EINVAL);
  /* a dataset's validation error: at the line that set the key, else at its header */
  cfg.electrode.mu_Pa = NAN;
  CHECK(vsc_ini_dataset_config(ini, 1, &cfg, &d, &err) == VSC_EMISSING);
  CHECK(strcmp(err.message, "t.ini:18: [dataset.abs]: missing required key electrode.mu") == 0 && err.line == 18);
  cfg.electrode.mu_Pa = 600.0;
  cfg.equilibrium.jlim = 15.0;
  CHECK(vsc_ini_dataset_config(ini, 0, &cfg, &d, &err) == VSC_EINVAL && err.line == 15);
  cfg.equilibrium.jlim = 110.0;
  cfg.electrode.mu_Pa = -1.0; /* out of range only where the dataset keeps the electrode */
  CHECK(vsc_ini_dataset_config(ini, 1, &cfg, &d, &err) == VSC_EINVAL && err.line == 18);
  vsc_ini_free(ini);
  snprintf(text, sizeof text, "%s",
           "[dataset.a]\nelectrode.thickness = 0\n"
           "[dataset.b]\nfile = b.csv\nfile = c.csv\n");
  CHECK(config_of(text, VSC_INI_DATASETS, &cfg, &err) == VSC_EFORMAT && contains(err.message, "t.ini:5:"));
  CHECK(config_of("[dataset.a]\nelectrode.thickness = 0\n", VSC_INI_DATASETS, &cfg, &err) == VSC_EMISSING);
  CHECK(strcmp(err.message, "t.ini:1: [dataset.a]: no 'file = DATA.csv'") == 0);
  CHECK(config_of("[dataset.a b]\nfile = x.csv\n", VSC_INI_DATASETS, &cfg, &err) == VSC_EINVAL);
  CHECK(contains(err.message, "t.ini:1: [dataset.a b]: a dataset name is 1 to 47"));
  CHECK(config_of("[dataset.a]\nfile = x.csv\nthickness = 0\n", VSC_INI_DATASETS, &cfg, &err) == VSC_EINVAL);
  CHECK(contains(err.message, "t.ini:3: [dataset.a] thickness: expected 'file = DATA.csv' or an override"));
  CHECK(config_of("[dataset.a]\nfile =\n", VSC_INI_DATASETS, &cfg, &err) == VSC_EINVAL);
  CHECK(contains(err.message, "t.ini:2: [dataset.a] file: expected the name of a data file"));
  CHECK(config_of("[dataset.a]\nfile = x\nelectrode.thicknes = 0\n", VSC_INI_DATASETS, &cfg, &err) == VSC_EUNKNOWN_KEY);
  CHECK(contains(err.message, "t.ini:3: [dataset.a] electrode.thicknes: unknown key") &&
        contains(err.message, "did you mean 'thickness'"));
}

/* Files: the base folder is the INI file's, the convenience readers, I/O
 * errors. */
static void test_ini_files(void) {
  char dir[] = "/tmp/viscodea-input-XXXXXX";
  CHECK(mkdtemp(dir) != NULL);
  char path[300];
  char sub[256];
  snprintf(sub, sizeof sub, "%s/sub", dir);
  CHECK(mkdir(sub, 0700) == 0);
  snprintf(path, sizeof path, "%s/case.ini", sub);
  FILE *fp = fopen(path, "w");
  CHECK(fp != NULL);
  if (fp == NULL) {
    return;
  }
  fprintf(fp, "%s", SEED);
  fprintf(fp, "[geometry]\nelements = 1\n");
  fclose(fp);
  vsc_config cfg;
  vsc_error err;
  /* one call: read, configure, validate, locate */
  CHECK(vsc_config_read_ini(&cfg, path, &err) == VSC_EINVAL);
  char want[1024];
  snprintf(want, sizeof want, "%s:21: [geometry] elements: geometry.elements = 1: must be between 2 and 100000", path);
  CHECK(strcmp(err.message, want) == 0 && err.line == 21 && strcmp(err.file, path) == 0);
  fp = fopen(path, "w");
  fprintf(fp, "%s", SEED);
  fprintf(fp, "[voltage]\nwaveform = csv\nfile = trace.csv\n");
  fclose(fp);
  /* oops: [voltage] twice is fine, but peak/ramp/cycles twice are not: */
  CHECK(vsc_config_read_ini(&cfg, path, &err) == VSC_OK);
  snprintf(want, sizeof want, "%s/trace.csv", sub);
  CHECK(strcmp(cfg.voltage.file, want) == 0);
  /* the bytes reader with a base folder gives the same */
  vsc_config same;
  const char *text = "[elastomer]\nthickness = 1e-3\nprestretch = 3\npermittivity = 4.11e-11\n"
                     "[equilibrium]\nmu = 24.5e3\njlim = 110\n[voltage]\nwaveform = csv\nfile = trace.csv\n";
  CHECK(vsc_config_parse_ini(&same, text, strlen(text), "case.ini", sub, &err) == VSC_OK);
  CHECK(strcmp(same.voltage.file, want) == 0);
  CHECK(vsc_config_parse_ini(&same, text, strlen(text), "case.ini", NULL, &err) == VSC_OK);
  CHECK(strcmp(same.voltage.file, "trace.csv") == 0);
  /* a missing trace: an I/O error naming the file and the INI line */
  vsc_ini *ini = NULL;
  CHECK(vsc_ini_read(path, &ini, &err) == VSC_OK && vsc_ini_config(ini, &cfg, 0, &err) == VSC_OK);
  vsc_result *res = NULL;
  CHECK(vsc_run(&cfg, NULL, &res, &err) == VSC_EIO && res == NULL && strcmp(err.key, "voltage.file") == 0);
  vsc_ini_locate(ini, &err);
  snprintf(want, sizeof want, "%s:22: [voltage] file: cannot read the voltage trace '%s/trace.csv': ", path, sub);
  CHECK(strncmp(err.message, want, strlen(want)) == 0 && err.line == 22);
  /* ...and one given by an override stays relative to the working directory */
  CHECK(vsc_ini_override(ini, "voltage.file=rel.csv", NULL, &err) == VSC_OK);
  CHECK(vsc_ini_config(ini, &cfg, 0, &err) == VSC_OK && strcmp(cfg.voltage.file, "rel.csv") == 0);
  vsc_ini_free(ini);
  /* a path beside the file that does not fit */
  char longdir[600];
  snprintf(longdir, sizeof longdir, "/%0510d", 0); /* + "/trace.csv": 521 characters */
  CHECK(vsc_config_parse_ini(&same, text, strlen(text), "case.ini", longdir, &err) == VSC_EINVAL);
  CHECK(contains(err.message, "case.ini:10: [voltage] file: the path beside the configuration is longer than 511"));
  /* I/O */
  CHECK(vsc_ini_read(sub, &ini, &err) == VSC_EIO && contains(err.message, "it is a directory") && ini == NULL);
  snprintf(want, sizeof want, "%s/absent.ini", sub);
  CHECK(vsc_config_read_ini(&cfg, want, &err) == VSC_EIO);
  CHECK(contains(err.message, "cannot read configuration '") && contains(err.message, "absent.ini"));
  CHECK(err.file[0] == '\0');
  remove(path);
  rmdir(sub);
  rmdir(dir);
}

/* ---- CSV tables ---------------------------------------------------------- */

static vsc_table *table(const char *text, int *rc, vsc_error *err) {
  vsc_table *t = NULL;
  *rc = vsc_table_parse(text, strlen(text), "f.csv", &t, err);
  return t;
}

static void test_table_grammar(void) {
  vsc_error err;
  int rc = 0;
  /* BOM, CRLF, comments, blanks, quoted names, exponents, no final newline */
  const char *text = "\xEF\xBB\xBF# exported\r\n\r\n \"time\" , areal_strain\r\n0, 1e-3\r\n# gap\r\n 2.5 ,-4E-2";
  vsc_table *t = table(text, &rc, &err);
  CHECK(rc == VSC_OK && t != NULL);
  if (t) {
    CHECK(vsc_table_cols(t) == 2 && vsc_table_rows(t) == 2 && vsc_table_line(t, (size_t)-1) == 3);
    CHECK(strcmp(vsc_table_column_name(t, 0), "time") == 0 && strcmp(vsc_table_column_name(t, 1), "areal_strain") == 0);
    const double *v = vsc_table_data(t);
    CHECK(v[0] == 0.0 && v[1] == 1e-3 && v[2] == 2.5 && v[3] == -4e-2);
    CHECK(vsc_table_line(t, 0) == 4 && vsc_table_line(t, 1) == 6 && vsc_table_line(t, 2) == 0);
    CHECK(vsc_table_column_name(t, 2) == NULL && strcmp(vsc_table_file_name(t), "f.csv") == 0);
  }
  vsc_table_free(t);
  /* many rows: the row buffer grows */
  size_t cap = 64 + 20 * 5000;
  char *big = malloc(cap);
  size_t used = (size_t)snprintf(big, cap, "a,b,c\n");
  for (int i = 0; i < 5000; i++) {
    used += (size_t)snprintf(big + used, cap - used, "%d,%d.5,-%d\n", i, i, i);
  }
  t = NULL;
  CHECK(vsc_table_parse(big, used, "big", &t, &err) == VSC_OK && t && vsc_table_rows(t) == 5000);
  if (t) {
    CHECK(vsc_table_data(t)[3 * 4999 + 1] == 4999.5 && vsc_table_line(t, 4999) == 5001);
  }
  vsc_table_free(t);
  free(big);
  static const struct {
    const char *text;
    const char *want;
  } cases[] = {
      {"", "f.csv: no header line"},
      {"# c\n\n", "f.csv: no header line"},
      {"a,b\n", "f.csv:1: a header but no data rows"},
      {"0,1\n2,3\n", "f.csv:1: expected a header naming the columns (e.g. time_s,areal_strain), got numbers"},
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
      {"a,b\n1,\xff\n", "f.csv:2: not UTF-8 text"},
      /* the column-name rule */
      {"time (hours),x\n1,2\n",
       "f.csv:1: column 1 'time (hours)': unit 'hours' of time is not one of none (s), s, ms, min or h"},
      {"Voltage [mV]\n1\n", "f.csv:1: column 1 'Voltage [mV]': unit 'mV' of voltage is not one of none (V), V or kV"},
      {"areal_strain (pct)\n1\n", "f.csv:1: column 1 'areal_strain (pct)': unit 'pct' of areal_strain is not one of"},
      {"cycle [s]\n1\n", "f.csv:1: column 1 'cycle [s]': unit 's' of cycle is not one of none or -"},
      {"time_s,x,Time (ms)\n1,2,3\n", "f.csv:1: columns 1 'time_s' and 3 'Time (ms)' are both time: keep one"},
  };
  for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
    t = table(cases[i].text, &rc, &err);
    CHECK(rc == VSC_EFORMAT && t == NULL && strcmp(err.file, "f.csv") == 0);
    if (strncmp(err.message, cases[i].want, strlen(cases[i].want)) != 0) {
      fprintf(stderr, "case %zu: got '%s', want '%s...'\n", i, err.message, cases[i].want);
      CHECK(0);
    }
  }
  /* a NUL byte inside the text */
  const char nul[] = "a\n1\n2\x00"
                     "3\n";
  t = NULL;
  CHECK(vsc_table_parse(nul, sizeof nul - 1, "f.csv", &t, &err) == VSC_EFORMAT && contains(err.message, "f.csv:3: ") &&
        contains(err.message, "NUL") && err.line == 3);
  /* a very long cell is reported, not copied */
  char *longcell = malloc(2000);
  strcpy(longcell, "a\n");
  memset(longcell + 2, '1', 1500);
  strcpy(longcell + 1502, "\n");
  CHECK(vsc_table_parse(longcell, strlen(longcell), "f.csv", &t, &err) == VSC_EFORMAT &&
        contains(err.message, "f.csv:2:"));
  free(longcell);
  /* the file reader */
  CHECK(vsc_table_read("/nonexistent/data.csv", &t, &err) == VSC_EIO && t == NULL);
  CHECK(contains(err.message, "cannot read '/nonexistent/data.csv'") && err.file[0] == '\0');
}

/* One column-naming rule: units understood and converted, or refused. */
static void test_table_units(void) {
  vsc_error err;
  int rc = 0;
  vsc_table *t = table("Time (ms), voltage_kV ,Areal Strain [%],xi_beta,time_of_max_s,cycle-number\n"
                       "1500,2,30,7,9,1\n",
                       &rc, &err);
  CHECK(rc == VSC_OK && t != NULL);
  if (t == NULL) {
    return;
  }
  size_t c = 99;
  const double *v = vsc_table_data(t);
  CHECK(vsc_table_find(t, "time", &c, &err) == VSC_OK && c == 0 && v[0] == 1.5);
  CHECK(strcmp(vsc_table_column_unit(t, 0), "ms") == 0);
  CHECK(vsc_table_find(t, "voltage", &c, &err) == VSC_OK && c == 1 && v[1] == 2000.0);
  CHECK(strcmp(vsc_table_column_unit(t, 1), "kV") == 0 && strcmp(vsc_table_column_name(t, 1), "voltage_kV") == 0);
  CHECK(vsc_table_find(t, "areal_strain", &c, &err) == VSC_OK && c == 2 && v[2] == 0.3);
  /* other columns are kept as written: a branch's xi, a time_of_max_s */
  CHECK(v[3] == 7.0 && v[4] == 9.0 && strcmp(vsc_table_column_unit(t, 3), "") == 0);
  CHECK(vsc_table_find(t, "cycle", &c, &err) == VSC_EMISSING && contains(err.message, "f.csv:1: no 'cycle' column"));
  CHECK(vsc_table_find(t, "pressure", &c, &err) == VSC_EINVAL);
  vsc_table_free(t);
  /* the old --data rules, now refused or understood */
  t = table("time_s,area strain (%)\n0,1\n", &rc, &err);
  CHECK(rc == VSC_OK);
  vsc_fit_data_kind kind;
  size_t x = 0;
  size_t y = 0;
  size_t vc = 0;
  CHECK(vsc_table_strain_columns(t, &kind, &x, &y, &vc, &err) == VSC_EFORMAT);
  CHECK(contains(err.message, "f.csv:1: a time history needs the columns 'time'") &&
        contains(err.message, "is column 'area strain (%)' meant to be 'areal_strain'"));
  vsc_table_free(t);
  t = table("cycle,max_strain\n1,0.3\n2,0.31\n", &rc, &err);
  CHECK(vsc_table_strain_columns(t, &kind, &x, &y, &vc, &err) == VSC_OK);
  CHECK(kind == VSC_FIT_CYCLE_MAX && x == 0 && y == 1 && vc == (size_t)-1);
  vsc_table_free(t);
  t = table("time_s,voltage_V,stretch,xi_beta,areal_strain\n0,0,3,3,0\n", &rc, &err); /* run -o */
  CHECK(vsc_table_strain_columns(t, &kind, &x, &y, &vc, &err) == VSC_OK);
  CHECK(kind == VSC_FIT_HISTORY && x == 0 && y == 4 && vc == 1);
  vsc_table_free(t);
  t = table("time,cycle,areal_strain,max_strain\n1,1,0.1,0.1\n", &rc, &err);
  CHECK(vsc_table_strain_columns(t, &kind, NULL, NULL, NULL, &err) == VSC_EFORMAT && contains(err.message, "both"));
  vsc_table_free(t);
  t = table("cycle,strain\n1,0.1\n", &rc, &err);
  CHECK(vsc_table_strain_columns(t, &kind, NULL, NULL, NULL, &err) == VSC_EFORMAT &&
        contains(err.message, "'cycle' and 'max_strain'"));
  vsc_table_free(t);
  t = table("t,strain\n1,0.1\n", &rc, &err);
  CHECK(vsc_table_strain_columns(t, &kind, NULL, NULL, NULL, &err) == VSC_EFORMAT &&
        contains(err.message, "expected the columns") && contains(err.message, "found: t, strain"));
  vsc_table_free(t);
}

int main(void) {
  test_ini_grammar();
  test_ini_entries_and_locate();
  test_ini_datasets_and_paths();
  test_ini_files();
  test_table_grammar();
  test_table_units();
  VTEST_DONE();
}
