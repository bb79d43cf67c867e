/* Time integration of a vsc_system over waveform pieces with one of the
 * integrators (integrator.h), and the events the study needs: the fold
 * and wrinkling (terminal: instabilities), strain and film-voltage maxima
 * (reported), and the system's formulation switch.
 *
 * Every piece is integrated from its start (a kink of V(t)) to its end
 * exactly, the integrator restarted there. After each accepted step the
 * event functions are evaluated at its end; a sign change (falling, every
 * event here) is located on the continuous solution by Brent's method on
 * the integrator's dense output, and the outputs the tracker asks for
 * inside the step are taken from the same dense output, in time order
 * with the events. Neither changes the steps: those depend on the state
 * alone (and the warm start of a system's equilibrium solves is restored
 * after every evaluation the driver makes itself, system.h). */
#ifndef VSC_DRIVER_H
#define VSC_DRIVER_H

#include "integrator.h"
#include "system.h"
#include "tracker.h"
#include "waveform.h"

typedef struct vsc_driver vsc_driver;

/* Integrator kind for sys (sys and wf must outlive the driver). Returns
 * VSC_OK or a negative status (err filled). */
int vsc_driver_new(const vsc_system *sys, const vsc_waveform *wf, const vsc_solver_params *sp, vsc_integ_kind kind,
                   vsc_driver **out, vsc_error *err);
void vsc_driver_free(vsc_driver *d);

/* Integrate pieces [k0, k1) from state y (sys->n values), updated in place
 * to the state at the end. What happens goes to the tracker (may be NULL:
 * only the terminal events are then located). A fold or wrinkling stops
 * the integration with VSC_INSTABILITY (y: the state there). rtol_scale
 * multiplies the configured tolerances (1 for the run itself). The
 * quadratures of sys are set to 0 at every piece start; the tracker sums
 * them per cycle. k0 must be the first piece of a cycle. */
int vsc_driver_pieces(vsc_driver *d, int k0, int k1, double *y, double rtol_scale, vsc_tracker *tr, vsc_error *err);

/* Forget the steps remembered from earlier cycles (the explicit method
 * starts each piece from the steps the same piece took the last time):
 * the next integration depends on its start state alone. VSC_OK or
 * VSC_ENOMEM. */
int vsc_driver_forget(vsc_driver *d, vsc_error *err);

/* The configured relative tolerance (before any rtol_scale). */
double vsc_driver_rtol(const vsc_driver *d);

/* The solver parameters the driver was made with. */
const vsc_solver_params *vsc_driver_solver(const vsc_driver *d);

/* Statistics accumulated over every call so far. */
void vsc_driver_stats(const vsc_driver *d, vsc_stats *st);

#endif
