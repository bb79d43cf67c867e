/* Reentrancy of the library: the same cases run concurrently on several
 * threads must give results identical, bit for bit, to serial runs
 * (cycle metrics, instability, limit cycle, solver statistics, history).
 * A shared mutable static, or a workspace shared between runs, would show
 * up here as a difference or (under ThreadSanitizer, `make tsan`) a race. */
#include <pthread.h>
#include <stdlib.h>
#include <string.h>

#include "viscodea/viscodea.h"
#include "vtest.h"

#define N_CASES 6
#define N_THREADS 4

typedef struct outcome {
  int rc;
  vsc_error err;
  int n_cycles;
  vsc_cycle cycles[64];
  vsc_instability inst;
  vsc_steady steady;
  vsc_stats stats;
  size_t rows, cols;
  double *hist; /* owned copy */
} outcome;

static void make_case(int i, vsc_config *c) {
  vsc_config_init_seed(c, (i % 2) ? VSC_SEED_CARBON_GREASE : VSC_SEED_HYDROGEL);
  c->voltage.cycles = 10;
  switch (i) {
  case 2:
    c->voltage.ramp_V_per_s = 1000.0;
    break;
  case 3:
    c->prestretch = 2.0; /* folds: 8 kV is above the instantaneous critical voltage */
    c->voltage.peak_V = 8000.0;
    break;
  case 4:
    c->prestretch = 0.5; /* invalid: the run must fail with a message */
    break;
  case 5:
    c->solver.method = VSC_METHOD_BDF;
    c->voltage.peak_V = 3500.0;
    break;
  default:
    break;
  }
}

static void run_case(int i, outcome *o) {
  memset(o, 0, sizeof *o);
  vsc_config c;
  make_case(i, &c);
  vsc_result *r = NULL;
  o->rc = vsc_run(&c, NULL, &r, &o->err);
  if (r == NULL) {
    return;
  }
  o->n_cycles = vsc_result_n_cycles(r);
  for (int k = 0; k < o->n_cycles && k < 64; k++) {
    o->cycles[k] = *vsc_result_cycle(r, k);
  }
  o->inst = *vsc_result_instability(r);
  o->steady = *vsc_result_steady(r);
  o->stats = *vsc_result_stats(r);
  o->rows = vsc_result_history_rows(r);
  o->cols = vsc_result_history_cols(r);
  o->hist = malloc(o->rows * o->cols * sizeof(double) + 1);
  if (o->hist) {
    memcpy(o->hist, vsc_result_history_data(r), o->rows * o->cols * sizeof(double));
  }
  vsc_result_free(r);
}

static int same_d(double a, double b) { return memcmp(&a, &b, sizeof a) == 0; }

/* Field by field: struct padding is not part of the result. */
static int same_cycle(const vsc_cycle *a, const vsc_cycle *b) {
  return a->cycle == b->cycle && same_d(a->max_strain, b->max_strain) && same_d(a->time_of_max_s, b->time_of_max_s) &&
         same_d(a->max_stretch, b->max_stretch) && same_d(a->residual_strain, b->residual_strain) &&
         same_d(a->residual_stretch, b->residual_stretch) && same_d(a->end_time_s, b->end_time_s);
}

static int same(const outcome *a, const outcome *b) {
  int ok = a->rc == b->rc && a->err.status == b->err.status && strcmp(a->err.key, b->err.key) == 0 &&
           strcmp(a->err.message, b->err.message) == 0 && a->n_cycles == b->n_cycles;
  for (int k = 0; ok && k < a->n_cycles && k < 64; k++) {
    ok = same_cycle(&a->cycles[k], &b->cycles[k]);
  }
  ok = ok && a->inst.occurred == b->inst.occurred && same_d(a->inst.time_s, b->inst.time_s) &&
       same_d(a->inst.voltage_V, b->inst.voltage_V) && same_d(a->inst.stretch, b->inst.stretch) &&
       same_d(a->inst.strain, b->inst.strain) && a->inst.cycle == b->inst.cycle;
  ok = ok && a->steady.found == b->steady.found && same_d(a->steady.max_strain, b->steady.max_strain) &&
       same_d(a->steady.time_of_max_s, b->steady.time_of_max_s) &&
       same_d(a->steady.residual_strain, b->steady.residual_strain) && a->steady.iterations == b->steady.iterations &&
       same_d(a->steady.map_residual, b->steady.map_residual) && strcmp(a->steady.note, b->steady.note) == 0;
  ok = ok && memcmp(&a->stats, &b->stats, sizeof a->stats) == 0; /* longs only: no padding */
  ok = ok && a->rows == b->rows && a->cols == b->cols &&
       (a->rows == 0 || (a->hist && b->hist && memcmp(a->hist, b->hist, a->rows * a->cols * sizeof(double)) == 0));
  return ok;
}

typedef struct job {
  int thread;
  outcome out[N_CASES];
} job;

static void *worker(void *arg) {
  job *j = arg;
  /* each thread walks the cases in a different order, so that different
   * cases overlap in time */
  for (int k = 0; k < N_CASES; k++) {
    const int i = (k + j->thread) % N_CASES;
    run_case(i, &j->out[i]);
  }
  return NULL;
}

int main(void) {
  outcome *serial = calloc(N_CASES, sizeof *serial);
  job *jobs = calloc(N_THREADS, sizeof *jobs);
  CHECK(serial && jobs);
  if (!serial || !jobs) {
    VTEST_DONE();
  }
  for (int i = 0; i < N_CASES; i++) {
    run_case(i, &serial[i]);
  }
  /* the cases cover success, instability and failure */
  CHECK(serial[0].rc == VSC_OK && serial[0].rows > 0 && serial[0].steady.found);
  CHECK(serial[3].rc == VSC_INSTABILITY && serial[3].inst.occurred);
  CHECK(serial[4].rc == VSC_EINVAL && strstr(serial[4].err.key, "prestretch") != NULL);
  pthread_t tid[N_THREADS];
  for (int t = 0; t < N_THREADS; t++) {
    jobs[t].thread = t;
    CHECK(pthread_create(&tid[t], NULL, worker, &jobs[t]) == 0);
  }
  for (int t = 0; t < N_THREADS; t++) {
    pthread_join(tid[t], NULL);
  }
  for (int t = 0; t < N_THREADS; t++) {
    for (int i = 0; i < N_CASES; i++) {
      CHECK(same(&jobs[t].out[i], &serial[i]));
      free(jobs[t].out[i].hist);
    }
  }
  for (int i = 0; i < N_CASES; i++) {
    free(serial[i].hist);
  }
  free(serial);
  free(jobs);
  VTEST_DONE();
}
