/* Atomic output files: see atomic_file.h. POSIX: mkstemp, fsync, rename. */
#include "io/atomic_file.h"

#include <errno.h>
#include <fcntl.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "cli.h"

/* The directory part of path ("." when there is none); the caller frees. */
static char *dir_of(const char *path) {
  const char *slash = strrchr(path, '/');
  if (slash == NULL) {
    char *d = malloc(2);
    if (d != NULL) {
      strcpy(d, ".");
    }
    return d;
  }
  const size_t len = slash == path ? 1 : (size_t)(slash - path);
  char *d = malloc(len + 1);
  if (d != NULL) {
    memcpy(d, path, len);
    d[len] = '\0';
  }
  return d;
}

static const char *base_of(const char *path) {
  const char *slash = strrchr(path, '/');
  return slash ? slash + 1 : path;
}

/* Absolute path of path, which need not exist (its directory must):
 * realpath() of the directory joined with the last component, so that a
 * target that does not exist yet still compares equal to another spelling
 * of itself. NULL when the directory cannot be resolved; the caller frees. */
static char *resolve(const char *path) {
  char *full = realpath(path, NULL);
  if (full != NULL) {
    return full;
  }
  char *dir = dir_of(path);
  char *rdir = dir ? realpath(dir, NULL) : NULL;
  free(dir);
  if (rdir == NULL) {
    return NULL;
  }
  const char *base = base_of(path);
  const size_t len = strlen(rdir) + 1 + strlen(base) + 1;
  char *joined = malloc(len);
  if (joined != NULL) {
    snprintf(joined, len, "%s/%s", strcmp(rdir, "/") == 0 ? "" : rdir, base);
  }
  free(rdir);
  return joined;
}

int cli_is_stdout(const char *path) { return path != NULL && strcmp(path, CLI_STDOUT) == 0; }

int cli_outputs_stdout(const char *const *paths, size_t n) {
  for (size_t i = 0; i < n; i++) {
    if (cli_is_stdout(paths[i])) {
      return 1;
    }
  }
  return 0;
}

int cli_same_file(const char *a, const char *b) {
  if (cli_is_stdout(a) || cli_is_stdout(b)) {
    return cli_is_stdout(a) && cli_is_stdout(b);
  }
  struct stat sa;
  struct stat sb;
  if (stat(a, &sa) == 0 && stat(b, &sb) == 0) {
    return sa.st_dev == sb.st_dev && sa.st_ino == sb.st_ino;
  }
  char *ra = resolve(a);
  char *rb = resolve(b);
  const int same = (ra && rb) ? strcmp(ra, rb) == 0 : strcmp(a, b) == 0;
  free(ra);
  free(rb);
  return same;
}

int cli_output_check(const char *path, const char *const *inputs, size_t n_inputs, char *msg, size_t n) {
  if (cli_is_stdout(path)) {
    return CLI_EXIT_OK;
  }
  if (path[0] == '\0' || path[strlen(path) - 1] == '/') {
    cli_msgf(msg, n, "cannot write '%s': expected a file name", path);
    return CLI_EXIT_IO;
  }
  for (size_t i = 0; i < n_inputs; i++) {
    if (cli_same_file(path, inputs[i])) {
      cli_msgf(msg, n, "refusing to write '%s': it is the input file '%s'", path, inputs[i]);
      return CLI_EXIT_USAGE;
    }
  }
  struct stat st;
  if (stat(path, &st) == 0 && !S_ISREG(st.st_mode)) {
    /* rename() would replace a device node or fail late on a directory. */
    cli_msgf(msg, n, "cannot write '%s': it exists and is not a regular file", path);
    return CLI_EXIT_IO;
  }
  char *dir = dir_of(path);
  if (dir == NULL) {
    cli_msgf(msg, n, "cannot write '%s': out of memory", path);
    return CLI_EXIT_NUMERIC;
  }
  int rc = CLI_EXIT_OK;
  if (stat(dir, &st) != 0) {
    cli_msgf(msg, n, "cannot write '%s': directory '%s': %s", path, dir, strerror(errno));
    rc = CLI_EXIT_IO;
  } else if (!S_ISDIR(st.st_mode)) {
    cli_msgf(msg, n, "cannot write '%s': '%s' is not a directory", path, dir);
    rc = CLI_EXIT_IO;
  }
  free(dir);
  return rc;
}

int cli_outputs_check(const char *const *outs, const char *const *names, size_t n_outs, const char *const *inputs,
                      size_t n_inputs) {
  char msg[CLI_MSG_MAX];
  for (size_t i = 0; i < n_outs; i++) {
    const int rc = outs[i] ? cli_output_check(outs[i], inputs, n_inputs, msg, sizeof msg) : CLI_EXIT_OK;
    if (rc != CLI_EXIT_OK) {
      cli_errorf("%s", msg);
      return rc;
    }
  }
  for (size_t i = 0; i < n_outs; i++) {
    for (size_t j = i + 1; j < n_outs; j++) {
      if (outs[i] && outs[j] && cli_same_file(outs[i], outs[j])) {
        cli_errorf("%s and %s name the same file '%s'", names[i], names[j], outs[i]);
        return CLI_EXIT_USAGE;
      }
    }
  }
  return CLI_EXIT_OK;
}

/* Writes one output to a new temporary file, flushed to disk; 0 or -1. */
static int write_temp(cli_output *o, mode_t mode, char *msg, size_t n) {
  char *dir = dir_of(o->path);
  const size_t len = (dir ? strlen(dir) : 0) + strlen(base_of(o->path)) + 16;
  o->tmp_ = dir ? malloc(len) : NULL;
  if (o->tmp_ == NULL) {
    free(dir);
    cli_msgf(msg, n, "cannot write '%s': out of memory", o->path);
    return -1;
  }
  snprintf(o->tmp_, len, "%s/.%s.XXXXXX", dir, base_of(o->path));
  free(dir);
  const int fd = mkstemp(o->tmp_);
  if (fd < 0) {
    cli_msgf(msg, n, "cannot write '%s': cannot create a temporary file: %s", o->path, strerror(errno));
    free(o->tmp_);
    o->tmp_ = NULL;
    return -1;
  }
  /* mkstemp makes the file private (0600); an output is an ordinary file. */
  (void)fchmod(fd, mode);
  FILE *fp = fdopen(fd, "w");
  if (fp == NULL) {
    cli_msgf(msg, n, "cannot write '%s': %s", o->path, strerror(errno));
    close(fd);
    return -1;
  }
  errno = 0;
  int bad = o->write(fp, o->ctx) != 0;
  bad = bad || fflush(fp) != 0 || ferror(fp);
  /* fsync before rename: otherwise a crash can leave the new name on an
   * empty file. */
  bad = bad || fsync(fileno(fp)) != 0;
  const int saved = errno;
  if (fclose(fp) != 0 && !bad) {
    bad = 1;
  } else {
    errno = saved;
  }
  if (bad) {
    cli_msgf(msg, n, "cannot write '%s': %s", o->path, errno ? strerror(errno) : "write error");
    return -1;
  }
  return 0;
}

/* Makes the renames durable; a failure here cannot be undone, and the files
 * are complete either way, so it is not reported. */
static void sync_dir(const char *path) {
  char *dir = dir_of(path);
  if (dir == NULL) {
    return;
  }
  const int fd = open(dir, O_RDONLY | O_DIRECTORY);
  if (fd >= 0) {
    (void)fsync(fd);
    close(fd);
  }
  free(dir);
}

static void remove_temps(cli_output *outs, size_t n_outs) {
  for (size_t i = 0; i < n_outs; i++) {
    if (outs[i].tmp_ != NULL) {
      (void)unlink(outs[i].tmp_);
      free(outs[i].tmp_);
      outs[i].tmp_ = NULL;
    }
  }
}

int cli_write_outputs(cli_output *outs, size_t n_outs, char *msg, size_t n) {
  const mode_t mask = umask(0);
  umask(mask);
  const mode_t mode = (mode_t)(0666 & ~mask);
  for (size_t i = 0; i < n_outs; i++) {
    outs[i].tmp_ = NULL;
  }
  for (size_t i = 0; i < n_outs; i++) {
    if (!cli_is_stdout(outs[i].path) && write_temp(&outs[i], mode, msg, n) != 0) {
      remove_temps(outs, n_outs);
      return CLI_EXIT_IO;
    }
  }
  /* Every output is complete on disk: only now replace the targets. */
  for (size_t i = 0; i < n_outs; i++) {
    if (cli_is_stdout(outs[i].path)) {
      continue;
    }
    if (rename(outs[i].tmp_, outs[i].path) != 0) {
      cli_msgf(msg, n, "cannot write '%s': %s", outs[i].path, strerror(errno));
      remove_temps(outs, n_outs);
      return CLI_EXIT_IO;
    }
    free(outs[i].tmp_);
    outs[i].tmp_ = NULL;
    sync_dir(outs[i].path);
  }
  errno = 0;
  for (size_t i = 0; i < n_outs; i++) {
    if (cli_is_stdout(outs[i].path) && (outs[i].write(stdout, outs[i].ctx) != 0 || fflush(stdout) != 0)) {
      cli_msgf(msg, n, "cannot write to standard output: %s", errno ? strerror(errno) : "write error");
      return CLI_EXIT_IO;
    }
  }
  return CLI_EXIT_OK;
}
