/* Whole-file reader shared by the configuration and data readers. */
#include "read_file.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "cli.h"

int cli_read_file(const char *path, const char *what, long max, const char *too_big_tail, char **text,
                  size_t *len, char *msg, size_t n) {
  FILE *fp = fopen(path, "rb");
  if (fp == NULL) {
    cli_msgf(msg, n, "cannot read %s'%s': %s", what, path, strerror(errno));
    return CLI_EXIT_IO;
  }
  struct stat st;
  if (fstat(fileno(fp), &st) == 0 && S_ISDIR(st.st_mode)) {
    fclose(fp);
    cli_msgf(msg, n, "cannot read %s'%s': it is a directory", what, path);
    return CLI_EXIT_IO;
  }
  size_t cap = 0;
  size_t used = 0;
  char *buf = NULL;
  int rc = CLI_EXIT_OK;
  for (;;) {
    if (used == cap) {
      if (cap > (size_t)max) {
        break; /* too big: reported below */
      }
      char *bigger = realloc(buf, cap ? 2 * cap : 4096);
      if (bigger == NULL) {
        cli_msgf(msg, n, "%s: out of memory reading the file", path);
        rc = CLI_EXIT_NUMERIC;
        break;
      }
      buf = bigger;
      cap = cap ? 2 * cap : 4096;
    }
    const size_t got = fread(buf + used, 1, cap - used, fp);
    used += got;
    if (got == 0) {
      if (ferror(fp)) {
        cli_msgf(msg, n, "cannot read %s'%s': %s", what, path, strerror(errno));
        rc = CLI_EXIT_IO;
      }
      break;
    }
  }
  fclose(fp);
  if (rc == CLI_EXIT_OK && used > (size_t)max) {
    cli_msgf(msg, n, "%s: larger than %ld bytes%s", path, max, too_big_tail);
    rc = CLI_EXIT_USAGE;
  }
  if (rc != CLI_EXIT_OK) {
    free(buf);
    return rc;
  }
  *text = buf;
  *len = used;
  return CLI_EXIT_OK;
}
