/* `viscodea fit` outputs: the text report, the JSON object, the fitted
 * configuration (the user's INI with the values in place) and the
 * per-point residual CSV. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "fit/fit_cli.h"
#include "fit/fit_ini.h"
#include "io/json_out.h"

static const char *space_name(vsc_fit_space sp) {
  return sp == VSC_FIT_LOG ? "log" : "linear";
}

double cli_fit_dataset_rms(const fit_state *s, int i) {
  size_t n = 0;
  const double *m = vsc_fit_dataset_model(s->fit, i, &n);
  if (m == NULL || n == 0) {
    return NAN;
  }
  double ss = 0.0;
  for (size_t k = 0; k < n; k++) {
    const double r = m[k] - s->ds[i].y[k];
    ss += r * r;
  }
  return sqrt(ss / (double)n);
}

/* The product prod_j p_j^c_j that a combination of log-space parameters
 * (sum_j c_j ln p_j) stands for, into buf; 0 when a linear-space parameter
 * takes part (no product form). */
static int product_form(const fit_state *s, const double *c, char *buf, size_t n) {
  const vsc_fit_report *r = vsc_fit_get_report(s->fit);
  double cmax = 0.0;
  for (int j = 0; j < r->n_params; j++) {
    cmax = fmax(cmax, fabs(c[j]));
  }
  size_t used = 0;
  buf[0] = '\0';
  for (int j = 0; j < r->n_params; j++) {
    if (!(fabs(c[j]) >= 1e-3 * cmax) || c[j] == 0.0) {
      continue;
    }
    if (r->space[j] != VSC_FIT_LOG) {
      return 0;
    }
    char power[32] = "";
    snprintf(power, sizeof power, "^%.3g", c[j]);
    if (strcmp(power, "^1") == 0) {
      power[0] = '\0';
    }
    if (used < n) {
      used += (size_t)snprintf(buf + used, n - used, "%s%s%s", used ? " * " : "", vsc_fit_param_key(s->fit, j),
                               power);
    }
  }
  return used > 0 && used < n;
}

/* What the data say about parameter j, when they do not determine it. */
static void undetermined_text(const vsc_fit_report *r, int j, char *buf, size_t n) {
  switch (r->determination[j]) {
  case VSC_FIT_NO_EFFECT:
    snprintf(buf, n, "not determined: the data do not depend on it");
    break;
  case VSC_FIT_COMBINATION:
    snprintf(buf, n, "not determined alone: only in a combination (below)");
    break;
  case VSC_FIT_POORLY_DETERMINED:
    if (r->space[j] == VSC_FIT_LOG) {
      snprintf(buf, n, "not determined: 95 %% interval wider than a factor %.3g either way", exp(r->halfwidth_g[j]));
    } else {
      snprintf(buf, n, "not determined: 95 %% interval +-%.3g times the start's magnitude", r->halfwidth_g[j]);
    }
    break;
  case VSC_FIT_AT_BOUND:
    snprintf(buf, n, "at a bound: not determined by the data");
    break;
  default:
    snprintf(buf, n, "no errors (no Jacobian at the solution)");
    break;
  }
}

static void identifiability_text(FILE *out, const fit_state *s) {
  const vsc_fit_report *r = vsc_fit_get_report(s->fit);
  const int np = r->n_params;
  if (r->n_singular == 0) {
    return;
  }
  fprintf(out, "\n  singular values of the scaled Jacobian (strain per unit of ln p or p/|p0|):");
  for (int k = 0; k < r->n_singular; k++) {
    fprintf(out, " %.3g", r->singular_value[k]);
  }
  const double s_min = r->singular_value[r->n_singular - 1];
  if (s_min > 0.0) {
    fprintf(out, "  (condition number %.3g)\n", r->singular_value[0] / s_min);
  } else {
    fputc('\n', out);
  }
  if (r->identified) {
    return;
  }
  char text[1024];
  fprintf(out, "\n  NOT IDENTIFIED: the data do not determine every free parameter\n");
  for (int k = r->n_singular - r->n_undetermined; k < r->n_singular; k++) {
    vsc_fit_combination_string(s->fit, r->singular_vector + k * np, text, sizeof text);
    const double sv = r->singular_value[k];
    if (!(sv > VSC_FIT_RANK_RTOL * r->singular_value[0])) {
      fprintf(out, "    free direction (singular value %.3g, below %g of the largest: the fit does not change along it):\n      %s\n",
              sv, VSC_FIT_RANK_RTOL, text);
    } else {
      fprintf(out, "    poorly determined direction (singular value %.3g, 95 %% half-width %.3g):\n      %s\n", sv,
              r->t_quantile * r->sigma / sv, text);
    }
  }
  for (int i = 0; i < r->n_combinations; i++) {
    const double *c = r->combination + i * np;
    vsc_fit_combination_string(s->fit, c, text, sizeof text);
    const double v = r->combination_value[i], hw = r->combination_halfwidth[i];
    fprintf(out, "    %s: %s = %.6g +- %.3g (95 %%)\n",
            hw <= VSC_FIT_HALFWIDTH_MAX ? "determined" : "best determined, but still poorly", text, v, hw);
    char prod[512];
    if (product_form(s, c, prod, sizeof prod)) {
      fprintf(out, "      that is %s = %.6g, 95 %% interval [%.6g, %.6g]\n", prod, exp(v), exp(v - hw), exp(v + hw));
    }
  }
  int listed = 0;
  for (int j = 0; j < np; j++) {
    if (r->determination[j] == VSC_FIT_COMBINATION || r->determination[j] == VSC_FIT_POORLY_DETERMINED) {
      fprintf(out, "%s%s", listed++ ? ", " : "    ", vsc_fit_param_key(s->fit, j));
    }
  }
  if (listed > 0) {
    fprintf(out, ": %s\n", listed == 1 ? "not determined" : "each alone is not determined");
    const int fix = listed - r->n_combinations;
    if (r->n_combinations > 0) {
      fprintf(out, "    To fit them, fix %d of them at a known value (--set KEY=VALUE, not in --free), or add\n"
                   "    data that separate them (another experiment in a [dataset.NAME] section).\n",
              fix);
    } else {
      fprintf(out, "    Fix %s at a known value (--set KEY=VALUE, not in --free), or add data that depend\n"
                   "    on %s more strongly.\n",
              listed == 1 ? "it" : "them", listed == 1 ? "it" : "them");
    }
  }
  fprintf(out, "    The fitted configuration is not written (exit status 5).\n");
}

void cli_fit_report_text(FILE *out, const fit_state *s) {
  const vsc_fit_report *r = vsc_fit_get_report(s->fit);
  fprintf(out, "viscodea fit %s: %d dataset%s, %zu points, %d free parameter%s\n", s->a.config, s->n_ds,
          s->n_ds == 1 ? "" : "s", r->n_points, r->n_params, r->n_params == 1 ? "" : "s");
  fprintf(out, "  %-16s %7s  %-13s %12s  %s\n", "dataset", "points", "kind", "rms", "file");
  for (int i = 0; i < s->n_ds; i++) {
    const dataset *d = &s->ds[i];
    fprintf(out, "  %-16s %7zu  %-13s %12.4e  %s", d->name, d->n, cli_fit_kind_name(d->kind),
            cli_fit_dataset_rms(s, i), d->path);
    for (int k = 0; k < d->n_ovs; k++) {
      fprintf(out, "%s%s.%s=%s", k ? ", " : "  (", d->ovs[k].section, d->ovs[k].key, d->ovs[k].value);
    }
    fputs(d->n_ovs ? ")\n" : "\n", out);
  }
  fprintf(out, "\n%s\n", r->converged ? vsc_fit_reason_string(r->reason) : vsc_fit_reason_string(r->reason));
  fprintf(
      out,
      "  %d iteration%s (start %d of %d, %d converged), %ld evaluations (one simulation per dataset each), "
      "%ld failed\n",
      r->iterations, r->iterations == 1 ? "" : "s", r->best_start + 1, r->starts, r->starts_converged,
      r->evaluations, r->failed_evaluations);
  fprintf(out, "  residual rms %.4e (areal strain), sigma %.4e with %d degrees of freedom\n", r->rms,
          r->sigma, r->dof);
  if (!r->converged) {
    fputs("  NOT CONVERGED: the values below are the last iterate, not a fit; their errors are not "
          "meaningful\n",
          out);
  }
  fprintf(out, "\n  %-3s %-22s %-6s %13s %13s %12s   %s\n", "", "parameter", "space", "start",
          r->converged ? "fitted" : "last", "std error", "95 % interval");
  int clipped = 0;
  for (int j = 0; j < r->n_params; j++) {
    fprintf(out, "  [%d] %-22s %-6s %13.6g %13.6g ", j + 1, vsc_fit_param_key(s->fit, j),
            space_name(r->space[j]), s->fp[j].start, r->value[j]);
    if (r->identifiable[j]) {
      fprintf(out, "%12.4g   [%.6g%s, %.6g%s]\n", r->std_error[j], r->ci_low[j], r->ci_clipped[j] & 1 ? "*" : "",
              r->ci_high[j], r->ci_clipped[j] & 2 ? "*" : "");
      clipped += r->ci_clipped[j] != 0;
    } else {
      char why[160];
      undetermined_text(r, j, why, sizeof why);
      fprintf(out, "%12s   %s\n", "n/a", why);
    }
  }
  if (clipped) {
    fputs("  * the interval ends at the limit of the key's admissible range (or of its --bound)\n", out);
  }
  if (r->n_params > 1) {
    fputs("\n  correlation\n      ", out);
    for (int j = 0; j < r->n_params; j++) {
      char head[16];
      snprintf(head, sizeof head, "[%d]", j + 1);
      fprintf(out, " %7s", head);
    }
    fputc('\n', out);
    for (int i = 0; i < r->n_params; i++) {
      fprintf(out, "  [%d] ", i + 1);
      for (int j = 0; j < r->n_params; j++) {
        const double c = r->correlation[i * r->n_params + j];
        if (isfinite(c)) {
          fprintf(out, " %7.4f", c);
        } else {
          fprintf(out, " %7s", "n/a");
        }
      }
      fputc('\n', out);
    }
  }
  identifiability_text(out, s);
  if (r->note[0]) {
    fprintf(out, "\n  note: %s\n", r->note);
  }
}

/* {"key": coefficient} over the parameters a combination involves, and its text. */
static int add_combination(cJSON *obj, const fit_state *s, const double *c) {
  const vsc_fit_report *r = vsc_fit_get_report(s->fit);
  cJSON *co = cJSON_AddObjectToObject(obj, "coefficients");
  int ok = co != NULL;
  double cmax = 0.0;
  for (int j = 0; j < r->n_params; j++) {
    cmax = fmax(cmax, fabs(c[j]));
  }
  for (int j = 0; ok && j < r->n_params; j++) {
    if (fabs(c[j]) >= 1e-3 * cmax && c[j] != 0.0) {
      ok = cli_json_add_number(co, vsc_fit_param_key(s->fit, j), c[j]) == 0;
    }
  }
  char text[1024];
  vsc_fit_combination_string(s->fit, c, text, sizeof text);
  return ok && cJSON_AddStringToObject(obj, "text", text) != NULL;
}

/* "identifiability": the singular values, the undetermined directions and
 * the determined combinations (docs/fit.md). */
static int add_identifiability(cJSON *o, const fit_state *s) {
  const vsc_fit_report *r = vsc_fit_get_report(s->fit);
  const int np = r->n_params;
  cJSON *id = cJSON_AddObjectToObject(o, "identifiability");
  int ok = id != NULL;
  ok = ok && cJSON_AddNumberToObject(id, "rank", r->rank) != NULL;
  ok = ok && cli_json_add_number(id, "rank_rtol", VSC_FIT_RANK_RTOL) == 0;
  ok = ok && cli_json_add_number(id, "halfwidth_max", VSC_FIT_HALFWIDTH_MAX) == 0;
  cJSON *sv = ok ? cJSON_AddArrayToObject(id, "singular_values") : NULL;
  ok = ok && sv != NULL;
  for (int k = 0; ok && k < r->n_singular; k++) {
    cJSON *v = cJSON_CreateNumber(r->singular_value[k]);
    ok = v != NULL && cJSON_AddItemToArray(sv, v);
  }
  cJSON *dirs = ok ? cJSON_AddArrayToObject(id, "undetermined_directions") : NULL;
  ok = ok && dirs != NULL;
  for (int k = r->n_singular - r->n_undetermined; ok && k < r->n_singular; k++) {
    cJSON *d = cJSON_CreateObject();
    ok = d != NULL && cJSON_AddItemToArray(dirs, d);
    const double sk = r->singular_value[k];
    ok = ok && cli_json_add_number(d, "singular_value", sk) == 0;
    ok = ok && cJSON_AddBoolToObject(d, "rank_deficient", !(sk > VSC_FIT_RANK_RTOL * r->singular_value[0])) != NULL;
    ok = ok && cli_json_add_number(d, "halfwidth", sk > 0.0 ? r->t_quantile * r->sigma / sk : INFINITY) == 0;
    ok = ok && add_combination(d, s, r->singular_vector + k * np);
  }
  cJSON *combs = ok ? cJSON_AddArrayToObject(id, "determined_combinations") : NULL;
  ok = ok && combs != NULL;
  for (int i = 0; ok && i < r->n_combinations; i++) {
    cJSON *c = cJSON_CreateObject();
    ok = c != NULL && cJSON_AddItemToArray(combs, c);
    ok = ok && add_combination(c, s, r->combination + i * np);
    ok = ok && cli_json_add_number(c, "value", r->combination_value[i]) == 0;
    ok = ok && cli_json_add_number(c, "halfwidth", r->combination_halfwidth[i]) == 0;
    char prod[512];
    if (ok && product_form(s, r->combination + i * np, prod, sizeof prod)) {
      cJSON *pr = cJSON_AddObjectToObject(c, "product");
      const double v = r->combination_value[i], hw = r->combination_halfwidth[i];
      ok = pr != NULL && cJSON_AddStringToObject(pr, "text", prod) != NULL &&
           cli_json_add_number(pr, "value", exp(v)) == 0 && cli_json_add_number(pr, "low", exp(v - hw)) == 0 &&
           cli_json_add_number(pr, "high", exp(v + hw)) == 0;
    } else if (ok) {
      ok = cJSON_AddNullToObject(c, "product") != NULL;
    }
  }
  return ok;
}

cJSON *cli_fit_report_json(const fit_state *s) {
  const vsc_fit_report *r = vsc_fit_get_report(s->fit);
  int ok = 1;
  cJSON *o = cJSON_CreateObject();
  ok = ok && cJSON_AddStringToObject(o, "config", s->a.config) != NULL;
  ok = ok && cJSON_AddBoolToObject(o, "converged", r->converged) != NULL;
  ok = ok && cJSON_AddStringToObject(o, "reason", vsc_fit_reason_string(r->reason)) != NULL;
  ok = ok && cJSON_AddBoolToObject(o, "identified", r->identified) != NULL;
  ok = ok && cJSON_AddStringToObject(o, "note", r->note) != NULL;
  ok = ok && cJSON_AddNumberToObject(o, "iterations", r->iterations) != NULL;
  ok = ok && cJSON_AddNumberToObject(o, "evaluations", (double)r->evaluations) != NULL;
  ok = ok && cJSON_AddNumberToObject(o, "failed_evaluations", (double)r->failed_evaluations) != NULL;
  ok = ok && cJSON_AddNumberToObject(o, "starts", r->starts) != NULL;
  ok = ok && cJSON_AddNumberToObject(o, "starts_converged", r->starts_converged) != NULL;
  ok = ok && cJSON_AddNumberToObject(o, "best_start", r->best_start + 1) != NULL;
  ok = ok && cJSON_AddNumberToObject(o, "points", (double)r->n_points) != NULL;
  ok = ok && cJSON_AddNumberToObject(o, "dof", r->dof) != NULL;
  ok = ok && cli_json_add_number(o, "rms", r->rms) == 0;
  ok = ok && cli_json_add_number(o, "sigma", r->sigma) == 0;
  ok = ok && cli_json_add_number(o, "t_quantile", r->t_quantile) == 0;
  cJSON *ps = cJSON_AddArrayToObject(o, "parameters");
  ok = ok && ps != NULL;
  for (int j = 0; ok && j < r->n_params; j++) {
    cJSON *p = cJSON_CreateObject();
    ok = p != NULL && cJSON_AddItemToArray(ps, p);
    ok = ok && cJSON_AddStringToObject(p, "key", vsc_fit_param_key(s->fit, j)) != NULL;
    ok = ok && cJSON_AddStringToObject(p, "space", space_name(r->space[j])) != NULL;
    ok = ok && cli_json_add_number(p, "start", s->fp[j].start) == 0;
    ok = ok && cli_json_add_number(p, "value", r->value[j]) == 0;
    ok = ok && cli_json_add_number(p, "std_error", r->std_error[j]) == 0;
    cJSON *ci = cJSON_AddObjectToObject(p, "ci95");
    ok = ok && ci != NULL && cli_json_add_number(ci, "low", r->ci_low[j]) == 0 &&
         cli_json_add_number(ci, "high", r->ci_high[j]) == 0 &&
         cJSON_AddBoolToObject(ci, "low_clipped", (r->ci_clipped[j] & 1) != 0) != NULL &&
         cJSON_AddBoolToObject(ci, "high_clipped", (r->ci_clipped[j] & 2) != 0) != NULL;
    ok = ok && cJSON_AddBoolToObject(p, "identifiable", r->identifiable[j]) != NULL;
    ok = ok && cJSON_AddStringToObject(p, "determination", vsc_fit_determination_name(r->determination[j])) != NULL;
    ok = ok && cli_json_add_number(p, "halfwidth_g", r->halfwidth_g[j]) == 0;
    ok = ok && cli_json_add_number(p, "lower_bound", s->fp[j].lower) == 0 &&
         cli_json_add_number(p, "upper_bound", s->fp[j].upper) == 0;
  }
  cJSON *cm = cJSON_AddArrayToObject(o, "correlation");
  ok = ok && cm != NULL;
  for (int i = 0; ok && i < r->n_params; i++) {
    cJSON *row = cJSON_CreateArray();
    ok = row != NULL && cJSON_AddItemToArray(cm, row);
    for (int j = 0; ok && j < r->n_params; j++) {
      const double c = r->correlation[i * r->n_params + j];
      cJSON *v = isfinite(c) ? cJSON_CreateNumber(c) : cJSON_CreateNull();
      ok = v != NULL && cJSON_AddItemToArray(row, v);
    }
  }
  ok = ok && add_identifiability(o, s);
  cJSON *ds = cJSON_AddArrayToObject(o, "datasets");
  ok = ok && ds != NULL;
  for (int i = 0; ok && i < s->n_ds; i++) {
    const dataset *d = &s->ds[i];
    cJSON *dj = cJSON_CreateObject();
    ok = dj != NULL && cJSON_AddItemToArray(ds, dj);
    ok = ok && cJSON_AddStringToObject(dj, "name", d->name) != NULL;
    ok = ok && cJSON_AddStringToObject(dj, "file", d->path) != NULL;
    ok = ok &&
         cJSON_AddStringToObject(dj, "kind", d->kind == VSC_FIT_HISTORY ? "history" : "cycle_max") != NULL;
    ok = ok && cJSON_AddNumberToObject(dj, "points", (double)d->n) != NULL;
    ok = ok && cli_json_add_number(dj, "rms", cli_fit_dataset_rms(s, i)) == 0;
    cJSON *ov = cJSON_AddObjectToObject(dj, "overrides");
    ok = ok && ov != NULL;
    for (int k = 0; ok && k < d->n_ovs; k++) {
      char dotted[200];
      snprintf(dotted, sizeof dotted, "%s.%s", d->ovs[k].section, d->ovs[k].key);
      ok = cJSON_AddStringToObject(ov, dotted, d->ovs[k].value) != NULL;
    }
  }
  if (!ok) {
    cJSON_Delete(o);
    return NULL;
  }
  return o;
}

char *cli_fit_ini(const fit_state *s) {
  const vsc_fit_report *r = vsc_fit_get_report(s->fit);
  const int nv = r->n_params + s->a.sets.n;
  cli_ini_value *vals = calloc((size_t)nv + 1, sizeof *vals);
  char(*secs)[96] = calloc((size_t)nv + 1, sizeof *secs);
  char(*keys)[96] = calloc((size_t)nv + 1, sizeof *keys);
  char(*texts)[40] = calloc((size_t)nv + 1, sizeof *texts);
  char(*notes)[200] = calloc((size_t)nv + 1, sizeof *notes);
  char *out = NULL;
  char preamble[1024];
  if (!vals || !secs || !keys || !texts || !notes) {
    goto done;
  }
  int k = 0;
  /* --set values first, so that a fitted key set by --set takes the fitted value */
  for (int i = 0; i < s->a.sets.n; i++) {
    const char *arg = s->a.sets.items[i];
    const char *eq = strchr(arg, '=');
    const char *dot = NULL;
    for (const char *p = arg; p < eq; p++) {
      dot = *p == '.' ? p : dot;
    }
    if (eq == NULL || dot == NULL || (size_t)(dot - arg) >= 96 || (size_t)(eq - dot - 1) >= 96) {
      continue; /* it was applied, so it is well formed; be safe anyway */
    }
    memcpy(secs[k], arg, (size_t)(dot - arg));
    memcpy(keys[k], dot + 1, (size_t)(eq - dot - 1));
    char dotted[200];
    snprintf(dotted, sizeof dotted, "%s.%s", secs[k], keys[k]);
    if (cli_fit_find_free(s, dotted)) {
      continue;
    }
    snprintf(texts[k], sizeof texts[k], "%.39s", eq + 1);
    snprintf(notes[k], sizeof notes[k], "from --set %.150s", arg);
    vals[k] = (cli_ini_value){secs[k], keys[k], texts[k], notes[k]};
    k++;
  }
  for (int j = 0; j < r->n_params; j++) {
    const char *key = vsc_fit_param_key(s->fit, j);
    const char *dot = strrchr(key, '.');
    memcpy(secs[k], key, (size_t)(dot - key));
    snprintf(keys[k], sizeof keys[k], "%s", dot + 1);
    snprintf(texts[k], sizeof texts[k], "%.10g", r->value[j]);
    if (r->identifiable[j]) {
      snprintf(notes[k], sizeof notes[k], "fitted: std error %.3g, 95 %% interval [%.6g, %.6g]; start %.6g",
               r->std_error[j], r->ci_low[j], r->ci_high[j], s->fp[j].start);
    } else {
      snprintf(notes[k], sizeof notes[k], "fitted, but not determined by the data; start %.6g",
               s->fp[j].start);
    }
    vals[k] = (cli_ini_value){secs[k], keys[k], texts[k], notes[k]};
    k++;
  }
  size_t used = (size_t)snprintf(preamble, sizeof preamble,
                                 "Fitted by viscodea %s: viscodea fit %s (%s, %d iterations)\n"
                                 "residual rms %.4e over %zu points of %d dataset(s):",
                                 vsc_version(), s->a.config, vsc_fit_reason_string(r->reason), r->iterations,
                                 r->rms, r->n_points, s->n_ds);
  for (int i = 0; i < s->n_ds && used < sizeof preamble; i++) {
    used += (size_t)snprintf(preamble + used, sizeof preamble - used, "%s %s (%s)", i ? "," : "",
                             s->ds[i].name, s->ds[i].path);
  }
  if (used < sizeof preamble) {
    snprintf(preamble + used, sizeof preamble - used,
             "\nThe [dataset.*] sections are left out: this is the shared base configuration;\n"
             "a dataset's own keys are given with --set (viscodea run FILE --set KEY=VALUE).");
  }
  if (cli_ini_rewrite(s->ini, DATASET_PREFIX, vals, (size_t)k, preamble, &out) != 0) {
    out = NULL;
  }
done:
  free(vals);
  free(secs);
  free(keys);
  free(texts);
  free(notes);
  return out;
}

/* dataset,kind,x,measured,fitted,residual: one row per data point. */
int cli_fit_write_residuals(FILE *fp, const void *ctx) {
  const fit_state *s = ctx;
  fputs("dataset,kind,x,measured,fitted,residual\n", fp);
  for (int i = 0; i < s->n_ds; i++) {
    const dataset *d = &s->ds[i];
    size_t n = 0;
    const double *m = vsc_fit_dataset_model(s->fit, i, &n);
    for (size_t k = 0; m && k < n; k++) {
      fprintf(fp, "%s,%s,%.17g,%.17g,%.17g,%.17g\n", d->name,
              d->kind == VSC_FIT_HISTORY ? "history" : "cycle_max", d->x[k], d->y[k], m[k], m[k] - d->y[k]);
    }
  }
  return ferror(fp) ? -1 : 0;
}
