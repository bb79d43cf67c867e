/* A parallel for over independent tasks on POSIX threads (internal).
 *
 * vsc_parallel_for(n, jobs, fn, ctx) calls fn(ctx, task, thread) once for
 * every task 0 .. n-1 on at most min(jobs, n) threads, the calling thread
 * being thread 0 and the others 1 .. threads-1. The tasks are handed out
 * one at a time in increasing order to whichever thread is free (a counter
 * under a mutex), so that tasks of unequal cost balance; with one thread
 * they run in order on the caller.
 *
 * A task writes only its own outputs (and scratch of its thread's index);
 * the caller reduces them afterwards in task order, so that its result
 * does not depend on jobs or on the schedule. The fit's Jacobian (fit.c)
 * and the response's monodromy columns (response.c) are such loops.
 *
 * A thread that cannot be started is not an error: its tasks run on the
 * threads that did start (at worst all on the caller), with the same
 * outputs. */
#ifndef VSC_PARALLEL_H
#define VSC_PARALLEL_H

/* The most threads a loop of the library uses (the sweep's limit). */
#define VSC_PARALLEL_MAX_JOBS 4096

typedef void (*vsc_task_fn)(void *ctx, int task, int thread);

/* Runs fn on every task; returns the number of threads used (1 when
 * jobs <= 1 or n <= 1; 0 when n <= 0, nothing run). */
int vsc_parallel_for(int n, int jobs, vsc_task_fn fn, void *ctx);

#endif
