/* Running the cases of a sweep, on several threads (OpenMP when the build
 * has it). Every case is independent and writes only its own row, so the
 * rows, and the CSV made from them, do not depend on the thread count. */
#ifndef VISCODEA_CLI_SWEEP_ENGINE_H
#define VISCODEA_CLI_SWEEP_ENGINE_H

#include "sweep_spec.h"

/* Called after each finished case with the number done so far and the
 * total, never concurrently (the engine serialises the calls). */
typedef void (*sweep_progress_fn)(void *ctx, long done, long total);

/* Run case sweep_spec index first + k*stride into rows[k], k = 0 .. count-1
 * (stride > 1: the share of one MPI rank). threads <= 0 means one.
 * A case that cannot be set up or run records its error in its row;
 * the sweep always goes on. */
void sweep_run_cases(const sweep_spec *s, const vsc_config *base, long first,
                     long stride, long count, sweep_row *rows, int threads,
                     sweep_progress_fn progress, void *progress_ctx);

/* One case: apply its values to base, run it (no history, limit cycle on,
 * energy accounting when s->energy), and fill row. */
void sweep_run_one(const sweep_spec *s, const vsc_config *base,
                   long case_index, sweep_row *row);

/* Number of threads the engine can use at most (1 without OpenMP). */
int sweep_max_threads(void);

#endif
