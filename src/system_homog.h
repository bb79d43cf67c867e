/* The homogeneous model as a vsc_system: state y = (xi_1 .. xi_nb). */
#ifndef VSC_SYSTEM_HOMOG_H
#define VSC_SYSTEM_HOMOG_H

#include "homog.h"
#include "system.h"

typedef struct vsc_homog_sys {
  vsc_homog m;
  double hint;     /* last equilibrium stretch: warm start, never the answer */
  long newton;     /* Newton iterations */
  char names[VSC_MAX_BRANCHES + 2][VSC_NAME_MAX + 8];
  const char *name_ptr[VSC_MAX_BRANCHES + 2];
} vsc_homog_sys;

void vsc_homog_system(vsc_homog_sys *hs, const vsc_config *cfg,
                      vsc_system *sys);

/* Equilibrium stretch at state y and voltage V; returns 0, or -1 when the
 * equilibrium solve failed. *beyond = 1 past the fold. */
int vsc_homog_sys_stretch(vsc_homog_sys *hs, double voltage_V,
                          const double *y, double *lam, int *beyond);

#endif
