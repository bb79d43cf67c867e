/* The seed paper's study in the library (vsc_paper_*): its results checked
 * against independent runs (a case against vsc_run() of its preset, a
 * bisection's answer against runs on either side of it, a grid row
 * against vsc_run() of its configuration), the texts' structure, the
 * progress callback and its stop, the accessors' ranges. The byte-for-byte
 * comparison of the texts with docs/paper is tests/cli/test_reproduce_paper.py. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "viscodea/viscodea.h"
#include "vtest.h"

/* The steady max strain of the hydrogel preset, one cycle, with
 * parameter key at v (as the bisection runs it). */
static double hydrogel_steady(const char *key, double v) {
  vsc_config cfg;
  vsc_config_init_seed(&cfg, VSC_SEED_HYDROGEL);
  cfg.voltage.cycles = 1;
  if (strcmp(key, "electrode.mu") == 0) {
    cfg.electrode.mu_Pa = v;
  } else {
    cfg.electrode_thickness_m = v;
  }
  vsc_run_options opt;
  vsc_run_options_default(&opt);
  opt.record_history = 0;
  vsc_result *res = NULL;
  vsc_error err;
  double out = NAN;
  if (vsc_run(&cfg, &opt, &res, &err) >= 0 && vsc_result_steady(res)->found) {
    out = vsc_result_steady(res)->max_strain;
  }
  vsc_result_free(res);
  return out;
}

static void test_case_is_run_of_its_preset(const vsc_paper *p) {
  const int i = vsc_paper_case_find("carbon-grease-4kV-500");
  CHECK(i >= 0 && strcmp(vsc_paper_case_info(i)->id, "carbon-grease-4kV-500") == 0);
  vsc_config cfg;
  vsc_config_init_seed(&cfg, VSC_SEED_CARBON_GREASE);
  cfg.voltage.ramp_V_per_s = 500.0;
  vsc_run_options opt;
  vsc_run_options_default(&opt);
  opt.compute_energy = 1;
  opt.record_history = 0;
  vsc_result *res = NULL;
  vsc_error err;
  CHECK(vsc_run(&cfg, &opt, &res, &err) == VSC_OK);
  const vsc_result *got = vsc_paper_case_result(p, i);
  CHECK(vsc_result_n_cycles(got) == vsc_result_n_cycles(res) && vsc_result_n_cycles(got) == 30);
  CHECK(vsc_result_shift(got) == vsc_result_shift(res));
  CHECK(vsc_result_cycle(got, 29)->dissipation_J_per_m3 == vsc_result_cycle(res, 29)->dissipation_J_per_m3);
  vsc_result_free(res);
  /* the history run has the history, the other none */
  CHECK(vsc_result_history_rows(vsc_paper_case_history(p, i)) > 0);
  CHECK(vsc_result_history_rows(vsc_paper_case_result(p, i)) == 0);
}

/* Each bisection's value reaches its target, and 1e-3 below it does not
 * (the bracket's width). */
static void test_bisections(const vsc_paper *p) {
  CHECK(vsc_paper_n_bisections() == 4);
  for (int i = 0; i < vsc_paper_n_bisections(); i++) {
    const vsc_paper_bisection *b = vsc_paper_bisection_of(p, i);
    CHECK(b != NULL && isfinite(b->value) && b->note[0] == '\0' && b->runs > 2);
    if (b == NULL || !isfinite(b->value)) {
      continue;
    }
    const double at = hydrogel_steady(b->parameter, b->value);
    const double below = hydrogel_steady(b->parameter, b->value / (1.0 + 1.5e-3));
    CHECK(at == b->achieved_max_strain);
    CHECK(at <= b->target_max_strain && below > b->target_max_strain);
  }
  CHECK(vsc_paper_bisection_of(p, 4) == NULL && vsc_paper_bisection_of(p, -1) == NULL);
  /* the targets are the cases' numbers */
  const vsc_result *cg = vsc_paper_case_result(p, vsc_paper_case_find("carbon-grease-4kV-250"));
  CHECK(vsc_paper_bisection_of(p, 0)->target_max_strain == 0.5 * vsc_result_steady(cg)->max_strain);
}

/* A grid's row k is vsc_run() of the base with its axes' values. */
static void test_grid_row(const vsc_paper *p) {
  CHECK(vsc_paper_n_grids() == 4);
  const vsc_paper_grid *g = vsc_paper_grid_info(0);
  CHECK(g != NULL && strcmp(g->name, "relaxation_time") == 0 && g->n_axes == 2);
  long n = 0;
  const vsc_sweep_row *rows = vsc_paper_grid_rows(p, 0, &n);
  CHECK(rows != NULL && n == (long)g->counts[0] * g->counts[1]);
  /* row (tau index 2, ramp index 1): the last axis fastest */
  const long k = 2 * g->counts[1] + 1;
  vsc_config cfg;
  vsc_config_init_seed(&cfg, VSC_SEED_CARBON_GREASE);
  cfg.voltage.cycles = 1;
  cfg.branch[0].tau_s = g->values[0][2];
  cfg.voltage.ramp_V_per_s = g->values[1][1];
  vsc_run_options opt;
  vsc_run_options_default(&opt);
  opt.record_history = 0;
  vsc_result *res = NULL;
  vsc_error err;
  CHECK(vsc_run(&cfg, &opt, &res, &err) == VSC_OK);
  CHECK(rows[k].status == VSC_OK && rows[k].summary.shift == vsc_result_shift(res));
  vsc_result_free(res);
  CHECK(vsc_paper_grid_rows(p, 4, &n) == NULL && vsc_paper_grid_info(-1) == NULL);
}

static void test_texts(const vsc_paper *p) {
  char *report = NULL;
  vsc_error err;
  CHECK(vsc_paper_report(p, &report, &err) == VSC_OK && report != NULL);
  CHECK(report && strncmp(report, "# viscodea paper", 16) == 0 && strstr(report, "## Figures") != NULL);
  vsc_free(report);
  for (int i = 0; i < vsc_paper_n_figures(); i++) {
    char *csv = NULL;
    CHECK(vsc_paper_figure_csv(p, i, &csv, &err) == VSC_OK && csv != NULL);
    /* a header and rows, each with the header's number of commas */
    const char *nl = csv ? strchr(csv, '\n') : NULL;
    CHECK(nl != NULL && nl[1] != '\0');
    size_t commas = 0;
    for (const char *c = csv; c && c < nl; c++) {
      commas += *c == ',';
    }
    size_t line_commas = 0, lines = 0;
    int same = 1;
    for (const char *c = nl ? nl + 1 : ""; *c; c++) {
      if (*c == ',') {
        line_commas++;
      } else if (*c == '\n') {
        same = same && line_commas == commas;
        line_commas = 0;
        lines++;
      }
    }
    CHECK(same && lines > 0);
    vsc_free(csv);
  }
  char *none = (char *)1;
  CHECK(vsc_paper_figure_csv(p, vsc_paper_n_figures(), &none, &err) == VSC_ERANGE && none == NULL);
  /* fig5's measured series is the seed's */
  char id[96], label[96];
  double s30[3], shift[3];
  CHECK(vsc_paper_shift_series(p, 0, id, label, sizeof id, s30, shift) == VSC_OK && strcmp(id, "measured") == 0);
  CHECK(s30[0] == 0.26 && isnan(shift[0]));
  CHECK(vsc_paper_shift_series(p, vsc_paper_n_shift_series(), id, label, sizeof id, s30, shift) == VSC_ERANGE);
}

typedef struct seen {
  int calls, last_done, total, stop_at;
} seen;

static int on_step(int done, int total, const char *what, void *user) {
  seen *s = user;
  CHECK(done == s->calls && what != NULL && what[0] != '\0');
  s->calls++;
  s->last_done = done;
  s->total = total;
  return s->stop_at >= 0 && done >= s->stop_at;
}

/* The index of the figure named name. */
static int figure_index(const char *name) {
  for (int i = 0; i < vsc_paper_n_figures(); i++) {
    if (strcmp(vsc_paper_figure_info(i)->name, name) == 0) {
      return i;
    }
  }
  return -1;
}

/* A legend label says what varies between the figure's cases, and only
 * that: the electrode and peak in fig3a (one ramp), the ramp in fig3b. */
static void test_case_labels(void) {
  char buf[128];
  const int a = figure_index("fig3a");
  const int b = figure_index("fig3b");
  CHECK(a >= 0 && b >= 0);
  const char *cases_a[3] = {"hydrogel-4kV-250", "carbon-grease-3.5kV-250", "carbon-grease-4kV-250"};
  const char *want_a[3] = {"hydrogel, 4 kV", "carbon grease, 3.5 kV", "carbon grease, 4 kV"};
  for (int k = 0; k < 3; k++) {
    CHECK(vsc_paper_case_label(a, cases_a[k], buf, sizeof buf) == VSC_OK);
    CHECK(strcmp(buf, want_a[k]) == 0);
  }
  const char *cases_b[3] = {"carbon-grease-4kV-250", "carbon-grease-4kV-500", "carbon-grease-4kV-1000"};
  const char *want_b[3] = {"250 V/s", "500 V/s", "1000 V/s"};
  for (int k = 0; k < 3; k++) {
    CHECK(vsc_paper_case_label(b, cases_b[k], buf, sizeof buf) == VSC_OK);
    CHECK(strcmp(buf, want_b[k]) == 0);
  }
  /* truncated to the buffer, NUL-terminated */
  char small[6];
  CHECK(vsc_paper_case_label(a, cases_a[1], small, sizeof small) == VSC_OK && strcmp(small, "carbo") == 0);
  strcpy(buf, "x");
  CHECK(vsc_paper_case_label(vsc_paper_n_figures(), cases_a[0], buf, sizeof buf) == VSC_ERANGE && buf[0] == '\0');
  CHECK(vsc_paper_case_label(a, "no-such-case", buf, sizeof buf) == VSC_ERANGE);
}

int main(void) {
  test_case_labels();
  vsc_paper_options opt;
  vsc_paper_options_default(&opt);
  seen s = {0, -1, 0, -1};
  opt.progress = on_step;
  opt.user = &s;
  vsc_paper *p = NULL;
  vsc_error err;
  CHECK(vsc_paper_run(&opt, &p, &err) == VSC_OK && p != NULL);
  CHECK(s.calls == s.total && s.total == vsc_paper_n_cases() + 5);
  CHECK(vsc_paper_n_runs(p) > 2 * vsc_paper_n_cases());
  if (p != NULL) {
    test_case_is_run_of_its_preset(p);
    test_bisections(p);
    test_grid_row(p);
    test_texts(p);
  }
  vsc_paper_free(p);
  /* stopped in the cases and in the studies: no study, VSC_ESTOPPED */
  const int stops[2] = {2, vsc_paper_n_cases() + 1};
  for (int k = 0; k < 2; k++) {
    seen t = {0, -1, 0, stops[k]};
    opt.user = &t;
    p = (vsc_paper *)1;
    CHECK(vsc_paper_run(&opt, &p, &err) == VSC_ESTOPPED && p == NULL && err.status == VSC_ESTOPPED);
    CHECK(t.calls == stops[k] + 1);
  }
  CHECK(vsc_paper_run(NULL, NULL, &err) == VSC_EINVAL);
  CHECK(vsc_paper_case_info(vsc_paper_n_cases()) == NULL && vsc_paper_case_find("no-such-case") == -1);
  CHECK(vsc_paper_figure_info(-1) == NULL && vsc_paper_case_result(NULL, 0) == NULL);
  vsc_paper_free(NULL);
  VTEST_DONE();
}
