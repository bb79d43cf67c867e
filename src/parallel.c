/* The library's parallel for (parallel.h). */
#include "parallel.h"

#include <pthread.h>
#include <stdlib.h>

typedef struct loop {
  int n;
  vsc_task_fn fn;
  void *ctx;
  pthread_mutex_t lock;
  int next; /* the next task to hand out, under lock */
} loop;

typedef struct thread_arg {
  loop *l;
  int thread;
} thread_arg;

static void run_tasks(loop *l, int thread) {
  for (;;) {
    pthread_mutex_lock(&l->lock);
    const int task = l->next < l->n ? l->next++ : -1;
    pthread_mutex_unlock(&l->lock);
    if (task < 0) {
      return;
    }
    l->fn(l->ctx, task, thread);
  }
}

static void *thread_main(void *arg) {
  const thread_arg *a = arg;
  run_tasks(a->l, a->thread);
  return NULL;
}

int vsc_parallel_for(int n, int jobs, vsc_task_fn fn, void *ctx) {
  if (n <= 0) {
    return 0;
  }
  int want = jobs < n ? jobs : n;
  want = want > VSC_PARALLEL_MAX_JOBS ? VSC_PARALLEL_MAX_JOBS : want;
  loop l = {.n = n, .fn = fn, .ctx = ctx, .next = 0};
  pthread_t *th = NULL;
  thread_arg *args = NULL;
  if (want > 1 && pthread_mutex_init(&l.lock, NULL) == 0) {
    th = malloc((size_t)(want - 1) * sizeof *th);
    args = malloc((size_t)(want - 1) * sizeof *args);
    int started = 0;
    if (th != NULL && args != NULL) {
      /* threads 1, 2, ... in order: the ones that cannot start leave
       * their tasks to the others */
      for (int k = 0; k < want - 1; k++) {
        args[started] = (thread_arg){&l, started + 1};
        started += pthread_create(&th[started], NULL, thread_main, &args[started]) == 0;
      }
    }
    run_tasks(&l, 0);
    for (int k = 0; k < started; k++) {
      pthread_join(th[k], NULL);
    }
    pthread_mutex_destroy(&l.lock);
    free(th);
    free(args);
    return started + 1;
  }
  for (int task = 0; task < n; task++) {
    fn(ctx, task, 0);
  }
  return 1;
}
