/* The variational equations of a system over a waveform piece, for the
 * monodromy matrix of a large inertial model (response.c).
 *
 * vsc_variational wraps a system whose model states are all free (n_alg
 * = 0) into one that also carries, as quadratures, D = S - I with S the
 * sensitivity dy(t)/dy(t0) of the model state to its value at the piece's
 * start: S' = J(t, y) S, J the Jacobian of the model's right-hand side,
 * applied by the inner system's own jac_apply (a structured difference
 * quotient, system_circular_dyn.c). The driver restarts quadratures at 0 at
 * every piece (S = I there), so that the piece's propagator is I + D at its
 * end and the one-period monodromy matrix is the product of the pieces'.
 * The quadratures are outside the error test: the wrapped system takes the
 * steps of the inner one, and its model state is the inner one's P(x). For
 * the explicit method only (CVODES quadratures cannot depend on
 * themselves). */
#ifndef VSC_VARIATIONAL_H
#define VSC_VARIATIONAL_H

#include "driver.h"
#include "system.h"

typedef struct vsc_variational {
  const vsc_system *inner; /* with its jac_apply and jac_ctx */
  vsc_system sys;          /* the wrapper */
  vsc_system_ops ops;
  int n;          /* model states of the inner system */
  int nq_in;      /* its quadratures */
  double *atol_v; /* the wrapper's absolute tolerance scales */
  double *s;      /* n x n scratch: I + D */
} vsc_variational;

/* VSC_OK, VSC_EINVAL (the inner system applies no Jacobian) or
 * VSC_ENOMEM. The inner system (and its jac_ctx) must outlive the wrapper;
 * free with vsc_variational_free. */
int vsc_variational_new(vsc_variational *v, const vsc_system *inner, vsc_error *err);
void vsc_variational_free(vsc_variational *v);

/* The offset of D in the wrapper's state. */
int vsc_variational_offset(const vsc_variational *v);

/* One period of the inner system from its model state x0 (v->n values;
 * the inner quadratures from 0), pieces [k0, k1) on the driver vd of the
 * wrapper (a fresh start: vsc_driver_forget), at tolerance scale ts: the
 * state at the end into px (n), the monodromy dP/dx0 into m (n x n,
 * row-major), the product of the pieces' propagators I + D. full: the
 * wrapper's state (v->sys.n), work. VSC_OK, VSC_INSTABILITY (a stop
 * event), or a failure (err). */
int vsc_variational_period(vsc_variational *v, vsc_driver *vd, int k0, int k1, const double *x0, double *full,
                           double ts, double *px, double *m, vsc_error *err);

#endif
