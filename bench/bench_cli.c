#define _POSIX_C_SOURCE 200809L
#define _DEFAULT_SOURCE /* wait4 */
/* Whole-process wall times of the command-line tool (best of N spawns,
 * standard output to /dev/null), and the best CPU time (user + system, from
 * wait4: on a shared machine it does not count the time other processes
 * run): an empty process for scale, `viscodea
 * --version` (start-up: the dynamic loader and the libraries), `viscodea
 * run PRESET --json` and the joint fit of examples/fit/joint.ini on one
 * thread and on two (`-j 1`, `-j 2`; CPU time is that of every thread).
 *
 * Usage: bench_cli VISCODEA EXAMPLES_DIR [N]   (N default 20; the fit 5)
 * One JSON line per command. */
#include <fcntl.h>
#include <spawn.h>
#include <stdio.h>
#include <stdlib.h>
#include <sys/resource.h>
#include <sys/time.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

extern char **environ;

static double now_s(void) {
  struct timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

static double tv_s(struct timeval t) { return (double)t.tv_sec + 1e-6 * (double)t.tv_usec; }

/* best wall time of n runs of argv, s, and (*cpu) the best CPU time; -1
 * when a run fails */
static double best_of(int n, char *const argv[], double *cpu) {
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&fa, 2, "/dev/null", O_WRONLY, 0);
  double best = 1e30;
  for (int i = 0; i < n; i++) {
    pid_t pid;
    const double t0 = now_s();
    if (posix_spawn(&pid, argv[0], &fa, NULL, argv, environ) != 0) {
      best = -1.0;
      break;
    }
    int st = 0;
    struct rusage ru;
    wait4(pid, &st, 0, &ru);
    const double dt = now_s() - t0;
    const double c = tv_s(ru.ru_utime) + tv_s(ru.ru_stime);
    *cpu = (i == 0 || c < *cpu) ? c : *cpu;
    if (!WIFEXITED(st) || WEXITSTATUS(st) != 0) {
      best = -1.0;
      break;
    }
    best = dt < best ? dt : best;
  }
  posix_spawn_file_actions_destroy(&fa);
  return best;
}

static void report(const char *name, int n, char *const argv[]) {
  double cpu = 0.0;
  const double s = best_of(n, argv, &cpu);
  if (s < 0.0) {
    printf("{\"command\":\"%s\",\"error\":\"failed\"}\n", name);
  } else {
    printf("{\"command\":\"%s\",\"wall_seconds\":%.6g,\"cpu_seconds\":%.6g}\n", name, s, cpu);
  }
}

int main(int argc, char **argv) {
  if (argc < 3) {
    fprintf(stderr, "usage: bench_cli VISCODEA EXAMPLES_DIR [N]\n");
    return 2;
  }
  const int n = argc > 3 ? atoi(argv[3]) : 20;
  char preset[1024];
  char joint[1024];
  snprintf(preset, sizeof preset, "%s/paper-hydrogel.ini", argv[2]);
  snprintf(joint, sizeof joint, "%s/fit/joint.ini", argv[2]);
  char *tru[] = {"/bin/true", NULL};
  char *ver[] = {argv[1], "--version", NULL};
  char *run[] = {argv[1], "run", preset, "--json", NULL};
  /* the fit on one thread (the per-process figure) and on two
   * (the CLI's default is the number of cores) */
  char *fit[] = {argv[1], "fit", joint, "--free", "equilibrium.mu,branch.beta.mu,branch.beta.tau,electrode.mu",
                 "-j",    "1",   NULL};
  char *fit2[] = {argv[1], "fit", joint, "--free", "equilibrium.mu,branch.beta.mu,branch.beta.tau,electrode.mu",
                  "-j",    "2",   NULL};
  report("/bin/true", n, tru);
  report("viscodea --version", n, ver);
  report("viscodea run paper-hydrogel.ini --json", n, run);
  report("viscodea fit fit/joint.ini --free equilibrium.mu,branch.beta.mu,branch.beta.tau,electrode.mu -j 1",
         n > 5 ? 5 : n, fit);
  report("viscodea fit fit/joint.ini --free equilibrium.mu,branch.beta.mu,branch.beta.tau,electrode.mu -j 2",
         n > 5 ? 5 : n, fit2);
  return 0;
}
