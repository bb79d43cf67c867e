/* `viscodea fit` outputs: the text report, the JSON object, the fitted
 * configuration (the user's INI with the values in place) and the
 * per-point residual CSV. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "fit/fit_cli.h"
#include "io/json_out.h"

static const char *space_name(vsc_fit_space sp) { return sp == VSC_FIT_LOG ? "log" : "linear"; }

double cli_fit_dataset_rms(const fit_state *s, int i) {
  vsc_fit_dataset_result d;
  return vsc_fit_get_dataset(s->fit, i, &d) == VSC_OK ? d.rms : NAN;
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
      fprintf(out,
              "    free direction (singular value %.3g, below %g of the largest: the fit does not change along it):\n  "
              "    %s\n",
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
    vsc_fit_combination comb;
    if (vsc_fit_get_combination(s->fit, i, &comb) == VSC_OK && comb.has_product) {
      fprintf(out, "      that is %s = %.6g, 95 %% interval [%.6g, %.6g]\n", comb.product_text, comb.product_value,
              comb.product_low, comb.product_high);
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
      fprintf(out,
              "    To fit them, fix %d of them at a known value (--set KEY=VALUE, not in --free), or add\n"
              "    data that separate them (another experiment in a [dataset.NAME] section).\n",
              fix);
    } else {
      fprintf(out,
              "    Fix %s at a known value (--set KEY=VALUE, not in --free), or add data that depend\n"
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
    fprintf(out, "  %-16s %7zu  %-13s %12.4e  %s", d->name, d->n, cli_fit_kind_name(d->kind), cli_fit_dataset_rms(s, i),
            d->path);
    for (int k = 0; k < d->n_ovs; k++) {
      fprintf(out, "%s%s.%s=%s", k ? ", " : "  (", d->ovs[k].section, d->ovs[k].key, d->ovs[k].value);
    }
    fputs(d->n_ovs ? ")\n" : "\n", out);
  }
  fprintf(out, "\n%s\n", r->converged ? vsc_fit_reason_string(r->reason) : vsc_fit_reason_string(r->reason));
  fprintf(out,
          "  %d iteration%s (start %d of %d, %d converged), %ld evaluations (one simulation per dataset each), "
          "%ld failed\n",
          r->iterations, r->iterations == 1 ? "" : "s", r->best_start + 1, r->starts, r->starts_converged,
          r->evaluations, r->failed_evaluations);
  fprintf(out, "  residual rms %.4e (areal strain), sigma %.4e with %d degrees of freedom\n", r->rms, r->sigma, r->dof);
  if (!r->converged) {
    fputs("  NOT CONVERGED: the values below are the last iterate, not a fit; their errors are not "
          "meaningful\n",
          out);
  }
  fprintf(out, "\n  %-3s %-22s %-6s %13s %13s %12s   %s\n", "", "parameter", "space", "start",
          r->converged ? "fitted" : "last", "std error", "95 % interval");
  int clipped = 0;
  for (int j = 0; j < r->n_params; j++) {
    fprintf(out, "  [%d] %-22s %-6s %13.6g %13.6g ", j + 1, vsc_fit_param_key(s->fit, j), space_name(r->space[j]),
            s->fp[j].start, r->value[j]);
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

/* An array under the group's key ("parameters", or nested:
 * "identifiability.undetermined_directions" in o's object
 * "identifiability"), of the n records get(fit, i, record) of the group,
 * each with its fields (fit_terms naming the coefficients). NULL when out
 * of memory. */
typedef int (*fit_getter)(const vsc_fit *, int, void *);

static cJSON *add_records(cJSON *o, int group, int n, fit_getter get, const fit_state *s, const char *const *terms) {
  const vsc_group_desc *g = vsc_schema_group(group);
  const char *dot = strchr(g->key, '.');
  cJSON *parent = o;
  if (dot != NULL) {
    char prefix[96];
    snprintf(prefix, sizeof prefix, "%.*s", (int)(dot - g->key), g->key);
    parent = cJSON_GetObjectItemCaseSensitive(o, prefix);
    if (parent == NULL && (parent = cJSON_AddObjectToObject(o, prefix)) == NULL) {
      return NULL;
    }
  }
  cJSON *arr = cJSON_AddArrayToObject(parent, dot ? dot + 1 : g->key);
  void *rec = malloc(g->size);
  int ok = arr != NULL && rec != NULL;
  for (int i = 0; ok && i < n; i++) {
    cJSON *item = cJSON_CreateObject();
    ok = item != NULL && cJSON_AddItemToArray(arr, item) && get(s->fit, i, rec) == VSC_OK &&
         cli_json_add_fields_terms(item, group, rec, terms, vsc_fit_n_params(s->fit)) == 0;
  }
  free(rec);
  return ok ? arr : NULL;
}

static int get_parameter(const vsc_fit *f, int i, void *out) { return vsc_fit_get_parameter(f, i, out); }
static int get_direction(const vsc_fit *f, int i, void *out) { return vsc_fit_get_direction(f, i, out); }
static int get_combination(const vsc_fit *f, int i, void *out) { return vsc_fit_get_combination(f, i, out); }
static int get_dataset(const vsc_fit *f, int i, void *out) { return vsc_fit_get_dataset(f, i, out); }

/* The fit --json object, from the result schema (docs/output.md: groups
 * fit, fit_parameter, fit_direction, fit_combination, fit_dataset), with
 * the arrays the schema has no record for: the correlation matrix, the
 * singular values, and each dataset's file and overrides. */
cJSON *cli_fit_report_json(const fit_state *s) {
  const vsc_fit_report *r = vsc_fit_get_report(s->fit);
  const char *terms[VSC_FIT_MAX_PARAMS];
  for (int j = 0; j < r->n_params; j++) {
    terms[j] = vsc_fit_param_key(s->fit, j);
  }
  cJSON *o = cJSON_CreateObject();
  int ok = o != NULL && cJSON_AddStringToObject(o, "config", s->a.config) != NULL;
  vsc_fit_summary sum;
  ok = ok && vsc_fit_get_summary(s->fit, &sum) == VSC_OK &&
       cli_json_add_fields_terms(o, VSC_GROUP_FIT, &sum, terms, r->n_params) == 0;
  ok = ok && add_records(o, VSC_GROUP_FIT_PARAMETER, r->n_params, get_parameter, s, terms) != NULL;
  cJSON *cm = ok ? cJSON_AddArrayToObject(o, "correlation") : NULL;
  ok = ok && cm != NULL;
  for (int i = 0; ok && i < r->n_params; i++) {
    cJSON *row = cJSON_CreateArray();
    ok = row != NULL && cJSON_AddItemToArray(cm, row);
    for (int j = 0; ok && j < r->n_params; j++) {
      const double c = r->correlation[i * r->n_params + j];
      cJSON *v = cli_json_create_number(c);
      ok = v != NULL && cJSON_AddItemToArray(row, v);
    }
  }
  cJSON *id = ok ? cJSON_GetObjectItemCaseSensitive(o, "identifiability") : NULL;
  cJSON *sv = id ? cJSON_AddArrayToObject(id, "singular_values") : NULL;
  ok = ok && sv != NULL;
  for (int k = 0; ok && k < r->n_singular; k++) {
    cJSON *v = cli_json_create_number(r->singular_value[k]);
    ok = v != NULL && cJSON_AddItemToArray(sv, v);
  }
  ok = ok && add_records(o, VSC_GROUP_FIT_DIRECTION, vsc_fit_n_directions(s->fit), get_direction, s, terms) != NULL;
  ok = ok &&
       add_records(o, VSC_GROUP_FIT_COMBINATION, vsc_fit_n_combinations(s->fit), get_combination, s, terms) != NULL;
  cJSON *ds = ok ? add_records(o, VSC_GROUP_FIT_DATASET, s->n_ds, get_dataset, s, terms) : NULL;
  ok = ok && ds != NULL;
  for (int i = 0; ok && i < s->n_ds; i++) {
    const dataset *d = &s->ds[i];
    cJSON *dj = cJSON_GetArrayItem(ds, i);
    ok = cJSON_AddStringToObject(dj, "file", d->path) != NULL;
    cJSON *ov = ok ? cJSON_AddObjectToObject(dj, "overrides") : NULL;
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
  vsc_ini_value *vals = calloc((size_t)nv + 1, sizeof *vals);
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
    vals[k] = (vsc_ini_value){secs[k], keys[k], texts[k], notes[k]};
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
      snprintf(notes[k], sizeof notes[k], "fitted, but not determined by the data; start %.6g", s->fp[j].start);
    }
    vals[k] = (vsc_ini_value){secs[k], keys[k], texts[k], notes[k]};
    k++;
  }
  size_t used = (size_t)snprintf(preamble, sizeof preamble,
                                 "Fitted by viscodea %s: viscodea fit %s (%s, %d iterations)\n"
                                 "residual rms %.4e over %zu points of %d dataset(s):",
                                 vsc_version(), s->a.config, vsc_fit_reason_string(r->reason), r->iterations, r->rms,
                                 r->n_points, s->n_ds);
  for (int i = 0; i < s->n_ds && used < sizeof preamble; i++) {
    used += (size_t)snprintf(preamble + used, sizeof preamble - used, "%s %s (%s)", i ? "," : "", s->ds[i].name,
                             s->ds[i].path);
  }
  if (used < sizeof preamble) {
    snprintf(preamble + used, sizeof preamble - used,
             "\nThe [dataset.*] sections are left out: this is the shared base configuration;\n"
             "a dataset's own keys are given with --set (viscodea run FILE --set KEY=VALUE).");
  }
  char *text = NULL;
  vsc_error err;
  memset(&err, 0, sizeof err);
  if (vsc_ini_rewrite(s->ini, DATASET_PREFIX, vals, (size_t)k, preamble, &text, &err) == VSC_OK) {
    out = strdup(text); /* the caller frees it with free() */
  }
  vsc_free(text);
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
      fprintf(fp, "%s,%s,%.17g,%.17g,%.17g,%.17g\n", d->name, d->kind == VSC_FIT_HISTORY ? "history" : "cycle_max",
              d->x[k], d->y[k], m[k], m[k] - d->y[k]);
    }
  }
  return ferror(fp) ? -1 : 0;
}
