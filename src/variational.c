/* The variational equations of a system (variational.h). */
#include "variational.h"

#include <stdlib.h>
#include <string.h>

int vsc_variational_offset(const vsc_variational *v) { return v->n + v->nq_in; }

static int v_initial(void *ctx, double *y) {
  vsc_variational *v = ctx;
  const int rc = v->inner->ops->initial(v->inner->ctx, y);
  memset(y + vsc_variational_offset(v), 0, (size_t)v->n * (size_t)v->n * sizeof *y);
  return rc;
}

static int v_rhs(void *ctx, double t_s, double voltage_V, double dvdt, const double *y, double *ydot) {
  vsc_variational *v = ctx;
  const int rc = v->inner->ops->rhs(v->inner->ctx, t_s, voltage_V, dvdt, y, ydot);
  if (rc != 0) {
    return rc;
  }
  const int n = v->n;
  const double *d = y + vsc_variational_offset(v);
  /* S = I + D */
  memcpy(v->s, d, (size_t)n * (size_t)n * sizeof *v->s);
  for (int i = 0; i < n; i++) {
    v->s[i * n + i] += 1.0;
  }
  return v->inner->jac_apply(v->inner->jac_ctx, t_s, voltage_V, dvdt, y, ydot, v->s,
                             ydot + vsc_variational_offset(v)) == 0
             ? 0
             : 1;
}

static int v_events(void *ctx, double t_s, double voltage_V, double dvdt, const double *y, double *g) {
  vsc_variational *v = ctx;
  return v->inner->ops->events(v->inner->ctx, t_s, voltage_V, dvdt, y, g);
}

static int v_observe(void *ctx, double voltage_V, const double *y, double *stretch, double *strain, double *film_V) {
  vsc_variational *v = ctx;
  return v->inner->ops->observe(v->inner->ctx, voltage_V, y, stretch, strain, film_V);
}

static int v_history_row(void *ctx, double voltage_V, const double *y, double *row) {
  vsc_variational *v = ctx;
  return v->inner->ops->history_row(v->inner->ctx, voltage_V, y, row);
}

static int v_locate(void *ctx, int event, double voltage_V, const double *y, vsc_event_site *site) {
  vsc_variational *v = ctx;
  return v->inner->ops->locate ? v->inner->ops->locate(v->inner->ctx, event, voltage_V, y, site) : 0;
}

void vsc_variational_free(vsc_variational *v) {
  free(v->atol_v);
  free(v->s);
  memset(v, 0, sizeof *v);
}

int vsc_variational_new(vsc_variational *v, const vsc_system *inner, vsc_error *err) {
  memset(v, 0, sizeof *v);
  if (inner->jac_apply == NULL) {
    return vsc_error_set(err, VSC_EINVAL, NULL, "the variational equations need the system's jac_apply");
  }
  v->inner = inner;
  v->n = inner->n - inner->n_quad;
  v->nq_in = inner->n_quad;
  const size_t nn = (size_t)v->n * (size_t)v->n;
  const size_t total = (size_t)inner->n + nn;
  v->atol_v = malloc(total * sizeof *v->atol_v);
  v->s = malloc(nn * sizeof *v->s);
  if (v->atol_v == NULL || v->s == NULL) {
    vsc_variational_free(v);
    return vsc_error_set(err, VSC_ENOMEM, NULL, "out of memory for the variational equations");
  }
  for (size_t i = 0; i < total; i++) {
    v->atol_v[i] = (int)i < inner->n ? vsc_system_state_scale(inner, (int)i) : 1.0;
  }
  v->ops = (vsc_system_ops){
      .initial = v_initial,
      .rhs = v_rhs,
      .events = v_events,
      .observe = v_observe,
      .history_row = v_history_row,
      .locate = v_locate,
  };
  v->sys = *inner;
  v->sys.ops = &v->ops;
  v->sys.ctx = v;
  v->sys.n = (int)total;
  v->sys.n_quad = inner->n_quad + (int)nn;
  v->sys.atol_scale_v = v->atol_v;
  v->sys.large = 1;
  v->sys.jac_apply = NULL; /* the wrapper's own state has no Jacobian to apply */
  v->sys.jac_ctx = NULL;
  v->sys.warm_len = 0;
  return VSC_OK;
}

int vsc_variational_period(vsc_variational *v, vsc_driver *vd, int k0, int k1, const double *x0, double *full,
                           double ts, double *px, double *m, vsc_error *err) {
  const int n = v->n;
  const int off = vsc_variational_offset(v);
  const size_t nn = (size_t)n * (size_t)n;
  double *tmp = malloc(nn * sizeof *tmp);
  if (tmp == NULL) {
    return vsc_error_set(err, VSC_ENOMEM, NULL, "out of memory for the monodromy matrix");
  }
  memset(full, 0, (size_t)v->sys.n * sizeof *full);
  memcpy(full, x0, (size_t)n * sizeof *x0);
  memset(m, 0, nn * sizeof *m);
  for (int i = 0; i < n; i++) {
    m[(size_t)i * (size_t)n + (size_t)i] = 1.0;
  }
  int rc = vsc_driver_forget(vd, err);
  for (int k = k0; k < k1 && rc == VSC_OK; k++) {
    rc = vsc_driver_pieces(vd, k, k + 1, full, ts, NULL, err);
    if (rc != VSC_OK) {
      break;
    }
    /* M <- (I + D) M */
    const double *d = full + off;
    for (int i = 0; i < n; i++) {
      for (int j = 0; j < n; j++) {
        double acc = m[(size_t)i * (size_t)n + (size_t)j];
        for (int l = 0; l < n; l++) {
          acc += d[(size_t)i * (size_t)n + (size_t)l] * m[(size_t)l * (size_t)n + (size_t)j];
        }
        tmp[(size_t)i * (size_t)n + (size_t)j] = acc;
      }
    }
    memcpy(m, tmp, nn * sizeof *m);
  }
  free(tmp);
  if (rc == VSC_OK) {
    memcpy(px, full, (size_t)n * sizeof *px);
  }
  return rc;
}
