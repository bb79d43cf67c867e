/* Reading a whole input file into memory, with the CLI's diagnostics. */
#ifndef VISCODEA_CLI_READ_FILE_H
#define VISCODEA_CLI_READ_FILE_H

#include <stddef.h>

/* Reads the file at path (a pipe works as well as a regular file) into a
 * malloc'd buffer the caller frees (not NUL-terminated). what names the
 * kind of file in messages ("configuration " or ""); a file larger than max
 * bytes is refused with "PATH: larger than MAX bytes" + too_big_tail.
 * Returns CLI_EXIT_OK, or an exit status with msg set. */
int cli_read_file(const char *path, const char *what, long max, const char *too_big_tail, char **text,
                  size_t *len, char *msg, size_t n);

#endif
