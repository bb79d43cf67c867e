/* The circular actuator as a radial boundary-value problem (physics and
 * the equilibrium solve at frozen dashpots). See docs/circular.md.
 *
 * Reference (unstretched) radius R in [0, B]; deformed radius r(R).
 * Stretches lambda1 = dr/dR (radial), lambda2 = r/R (hoop). The membrane
 * is electroded on R < A. Energy per unit reference volume:
 *   W = W_alpha(l1, l2) + sum_b W_b(l1/xi_b1, l2/xi_b2)
 *     + [R < A] ( w W_gamma(l1/lp, l2/lp) - (c/2) V^2 l1^2 l2^2 ),
 * W_k(b1, b2) the incompressible 2-D energy of spring k's law (spring.h,
 * vsc_spring_eval2; Gent: -(mu J/2) ln(1 - (b1^2 + b2^2 + b1^-2 b2^-2 - 3)/J)),
 * c = eps/H0^2, w = H2 lp^2 / H0. Nominal stresses s_i = dW/dl_i.
 *
 * A finite-linear branch (branch_fl.h) has W_b = psi(l1, l2; z), its
 * internal tensor z = (z_1, z_2, z_3) in the prestretched frame.
 *
 * Discretisation: linear finite elements for r on a mesh graded toward the
 * electrode edge (a node sits exactly at R = A), one-point (midpoint)
 * quadrature. Every element then has one pair (l1, l2) and carries its own
 * dashpot stretches (xi_b1, xi_b2): the viscous state lives at the element
 * midpoints. The potential energy
 *   Pi(r) = 2 pi H0 sum_e R_e h_e W_e
 * couples neighbouring nodes only: its Hessian is tridiagonal. The centre
 * element is exactly equibiaxial (r(0) = 0 and midpoint hoop stretch
 * r_1/2 / (h_0/2) = r_1/h_0).
 */
#ifndef VSC_CIRCULAR_H
#define VSC_CIRCULAR_H

#include "branch_fl.h"
#include "viscodea/viscodea.h"

/* Default number of elements; docs/circular.md shows the areal strain of
 * the seed's cases converged to better than 1e-6 at this size. */
#define VSC_CIRC_DEFAULT_ELEMENTS 32

typedef struct vsc_circ {
  int nb;            /* branches */
  int nv;            /* viscous states per element: 2 per maxwell branch (xi_b1, xi_b2), 3 per finite-linear one */
  int ne;            /* elements */
  int ne_disc;       /* elements 0 .. ne_disc-1 are electroded (R < A) */
  double lp;         /* prestretch */
  double c_F_per_m3; /* eps / H0^2 */
  double w;          /* electrode weight H2 lp^2 / H0 (0: compliant) */
  double mu_ref_Pa;  /* stress scale for dimensionless tests: sum of the initial shear moduli, Pa */
  double a_ref_m;    /* reference electrode radius A = electrode_radius / lp */
  double b_ref_m;    /* reference ring radius B = ring_radius / lp */
  double ring_m;     /* deformed ring radius, held fixed: ring_radius */
  vsc_spring alpha;
  vsc_spring gamma;
  vsc_spring beta[VSC_MAX_BRANCHES];
  double eta_Pa_s[VSC_MAX_BRANCHES]; /* dashpot viscosities, Pa s (maxwell) */
  int off[VSC_MAX_BRANCHES];         /* index of branch b's first state within an element's */
  int fl[VSC_MAX_BRANCHES];          /* 1: branch b is finite-linear (flb[b]) */
  vsc_fl flb[VSC_MAX_BRANCHES];
  /* mesh */
  double *rn; /* ne + 1 reference node radii, m (rn[0] = 0, rn[ne_disc] = A, rn[ne] = B) */
  double *rm; /* ne element midpoints, m */
  double *h;  /* ne element lengths, m */
  /* workspace of the equilibrium solve (interior nodes 1..ne-1) */
  double *g;   /* gradient of Pi / (2 pi H0), N/m... Pa m */
  double *kd;  /* Hessian diagonal */
  double *ko;  /* Hessian off-diagonal (j, j+1) */
  double *piv; /* LDL^T pivots */
  double *mul; /* LDL^T multipliers */
  double *dx;  /* Newton step / solve buffer */
  double *rt;  /* trial nodal radii (ne + 1) */
  double *rc;  /* current Newton iterate (ne + 1) */
  double *s;   /* 2 per element: total nominal stresses at the last assembly, Pa */
  double *k;   /* 3 per element: ds1/dl1, ds1/dl2, ds2/dl2 at the last assembly, Pa */
} vsc_circ;

/* Build from a validated configuration with shape = circular. Returns
 * VSC_OK or VSC_ENOMEM (err filled). */
int vsc_circ_alloc(const vsc_config *cfg, vsc_circ **out, vsc_error *err);
void vsc_circ_free(vsc_circ *m);

/* Size of the viscous state: nv per element, element e's at y[e nv ..],
 * branch b's from y[e nv + off[b]]: a maxwell branch's (xi_1, xi_2),
 * radial and hoop (with maxwell branches only, y[(e nb + b) 2 + i]); a
 * finite-linear one's (z_1, z_2, z_3). */
int vsc_circ_n_state(const vsc_circ *m);

/* The relaxed rest state (vsc_circ_n_state values): xi = lambda_p, z = 1. */
void vsc_circ_rest(const vsc_circ *m, double *xi);

/* The output columns of element e's viscous state xi_e: per maxwell
 * branch xi_1 (centre: the centre's equibiaxial xi only) and xi_2; per
 * finite-linear branch its viscous stretches xi_1, xi_2, xi_3 (centre: xi,
 * xi_3; vsc_fl_viscous_stretches). Returns their number. */
int vsc_circ_xi_columns(const vsc_circ *m, const double *xi_e, int centre, double *row);

/* Stretches of element e from nodal radii r (ne + 1). */
void vsc_circ_stretches(const vsc_circ *m, const double *r, int e, double *l1, double *l2);

/* Total nominal stresses (s[2], Pa) and tangent (k[3] = ds1/dl1, ds1/dl2,
 * ds2/dl2, Pa) of element e at stretches (l1, l2), viscous states xi_e
 * (nv), voltage V. k may be NULL. Returns -1 outside the admissible
 * range (a stretch <= 0, a Gent limit or an Arruda-Boyce lock reached). */
int vsc_circ_element(const vsc_circ *m, int e, double l1, double l2, const double *xi_e, double voltage_V, double *s,
                     double *k);

/* Rates of element e's viscous states (nv values, 1/s): a maxwell
 * branch's dashpots
 *   dxi_i/dt = xi_i (2 t_i - t_j - t_3) / eta,
 * t_k the principal Cauchy stresses of the branch's spring up to the
 * pressure, at b = (l1/xi_1, l2/xi_2, 1/(b1 b2)) (spring.h: flow of
 * vsc_spring_eval2; Gent: t_k = mu b_k^2 / (1 - (I - 3)/J)); equibiaxially
 * this is the seed's eq. (2), (xi/eta) sigma_beta(lambda/xi). A
 * finite-linear branch's dz_i/dt = (r_i^-2 - z_i)/tau (branch_fl.h).
 * If dsdt is not NULL it receives the rate of the element's stresses at
 * fixed stretches caused by these rates and by dV/dt (Pa/s). If
 * diss_W_per_m3 is not NULL it receives the element's viscous dissipation
 * per unit reference volume, -sum_b dW_b/dxi_b . dxi_b/dt
 * = sum_b sum_i t_i (dxi_i/dt)/xi_i (i = 1, 2, 3; W/m^3, >= 0) for the
 * maxwell branches, -dpsi/dz . dz/dt for the finite-linear ones. */
int vsc_circ_rates(const vsc_circ *m, int e, double l1, double l2, const double *xi_e, double voltage_V,
                   double dvdt_V_per_s, double *rate, double *dsdt, double *diss_W_per_m3);

/* Quadrature weight of element e per unit reference volume of the
 * electroded disc: 2 R_e h_e / A^2 (the weights of the disc's elements sum
 * to 1 exactly: R_e h_e = (R_e+1^2 - R_e^2)/2). A whole-membrane integral is
 * pi A^2 H0 sum_e weight_e (integrand)_e. */
double vsc_circ_weight(const vsc_circ *m, int e);

/* Stored free energy F and charge q, per unit reference volume of the
 * electroded disc (pi A^2 H0), at nodal radii r, dashpot stretches xi and
 * voltage V (docs/energy.md):
 *   F = sum_e weight_e (W_alpha + sum_b W_b + [disc] w W_gamma)
 *       + q V / 2,    q = c V sum_disc weight_e l1^2 l2^2  (C/m^3).
 * Returns -1 outside the admissible range. */
int vsc_circ_stored(const vsc_circ *m, const double *r, const double *xi, double voltage_V, double *free_J_per_m3,
                    double *charge_C_per_m3);

/* Outcome of the equilibrium solve. */
typedef struct vsc_circ_eq {
  int iters;     /* Newton iterations */
  int stable;    /* 1: converged to a point where the Hessian is positive definite */
  double margin; /* min_j gamma_j / K_jj, gamma_j = 1/(K^-1)_jj of the Hessian K at the solution:
                    in (0, 1] when stable, vanishes with its lowest eigenvalue (see circular.c) */
  int crit_node; /* node where the lowest mode of K is largest (smallest gamma_j) */
} vsc_circ_eq;

/* Minimise Pi over the interior nodal radii at fixed xi and V, by Newton
 * with a tridiagonal Hessian and step halving, starting from r (ne + 1
 * values, r[0] = 0 and r[ne] = ring are imposed). On success r holds the
 * solution and m->s, m->k, m->piv its stresses and factorisation. Returns
 * 0 when a stable equilibrium was found, -1 when not (past a fold, or no
 * convergence): r is then left at the input guess. */
int vsc_circ_equilibrium(vsc_circ *m, const double *xi, double voltage_V, double *r, vsc_circ_eq *out);

/* The gradient, stresses and tangents at nodal radii r (not an
 * equilibrium: the index-reduced formulation's state) into m->g, m->s,
 * m->k, and the factorised Hessian; *margin as vsc_circ_eq.margin, *crit
 * (may be NULL) the node of the critical mode. Returns -1 outside the
 * admissible range or where the Hessian is not positive definite. */
int vsc_circ_tangent(vsc_circ *m, const double *xi, double voltage_V, const double *r, double *margin, int *crit);

/* Given a factorised Hessian (after a successful vsc_circ_equilibrium or
 * vsc_circ_tangent), solve K x = b in place (b: ne - 1 values for interior
 * nodes 1..ne-1). */
void vsc_circ_hessian_solve(const vsc_circ *m, double *b);

/* Uniform prestretched state: r = lp R at every node. */
void vsc_circ_uniform(const vsc_circ *m, double *r);

#endif
