/* Helpers of the input readers: see input.h. */
#define _POSIX_C_SOURCE 200809L /* fileno, fstat */
#include "input.h"

#include <ctype.h>
#include <errno.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

int vsc_input_blank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v'; }

int vsc_input_read_file(const char *path, long max, const char *what, const char *too_big_tail, char **text,
                        size_t *len, vsc_error *err) {
  *text = NULL;
  *len = 0;
  FILE *fp = fopen(path, "rb");
  if (fp == NULL) {
    return vsc_error_set(err, VSC_EIO, "", "cannot read %s'%s': %s", what, path, strerror(errno));
  }
  struct stat st;
  if (fstat(fileno(fp), &st) == 0 && S_ISDIR(st.st_mode)) {
    fclose(fp);
    return vsc_error_set(err, VSC_EIO, "", "cannot read %s'%s': it is a directory", what, path);
  }
  size_t cap = 0;
  size_t used = 0;
  char *buf = NULL;
  int rc = VSC_OK;
  for (;;) {
    if (used + 1 >= cap) {
      if (cap > (size_t)max + 1) {
        break; /* too big: reported below */
      }
      const size_t want = cap ? 2 * cap : 4096;
      char *bigger = realloc(buf, want);
      if (bigger == NULL) {
        rc = vsc_error_set(err, VSC_ENOMEM, "", "%s: out of memory reading the file", path);
        break;
      }
      buf = bigger;
      cap = want;
    }
    const size_t got = fread(buf + used, 1, cap - 1 - used, fp);
    used += got;
    if (got == 0) {
      if (ferror(fp)) {
        rc = vsc_error_set(err, VSC_EIO, "", "cannot read %s'%s': %s", what, path, strerror(errno));
      }
      break;
    }
  }
  fclose(fp);
  if (rc == VSC_OK && used > (size_t)max) {
    rc = vsc_error_set(err, VSC_EFORMAT, "", "%s: larger than %ld bytes%s", path, max, too_big_tail);
  }
  if (rc != VSC_OK) {
    free(buf);
    return rc;
  }
  buf[used] = '\0';
  *text = buf;
  *len = used;
  return VSC_OK;
}

int vsc_input_utf8(const char *p, size_t n) {
  const unsigned char *s = (const unsigned char *)p;
  size_t i = 0;
  while (i < n) {
    const unsigned c = s[i];
    if (c < 0x80) {
      i++;
      continue;
    }
    size_t k;
    unsigned cp;
    unsigned min;
    if ((c & 0xE0) == 0xC0) {
      k = 1, cp = c & 0x1F, min = 0x80;
    } else if ((c & 0xF0) == 0xE0) {
      k = 2, cp = c & 0x0F, min = 0x800;
    } else if ((c & 0xF8) == 0xF0) {
      k = 3, cp = c & 0x07, min = 0x10000;
    } else {
      return 0;
    }
    if (n - i <= k) { /* the k continuation bytes must follow */
      return 0;
    }
    for (size_t j = 1; j <= k; j++) {
      if ((s[i + j] & 0xC0) != 0x80) {
        return 0;
      }
      cp = (cp << 6) | (s[i + j] & 0x3F);
    }
    if (cp < min || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF)) {
      return 0;
    }
    i += k + 1;
  }
  return 1;
}

void vsc_input_excerpt(const char *b, const char *e, char *out, size_t n) {
  size_t k = 0;
  for (const char *p = b; p < e && k + 4 < n && k < 40; p++) {
    const unsigned char c = (unsigned char)*p;
    out[k++] = (c >= 0x20 && c != 0x7f) ? (char)c : '?';
  }
  if (e - b > 40 && k + 4 < n) {
    memcpy(out + k, "...", 3);
    k += 3;
  }
  out[k] = '\0';
}

int vsc_error_at(vsc_error *err, int status, const char *key, const char *file, int line, const char *fmt, ...) {
  if (err == NULL) {
    return status;
  }
  char reason[sizeof err->message];
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(reason, sizeof reason, fmt, ap);
  va_end(ap);
  char where[sizeof err->file];
  snprintf(where, sizeof where, "%s", file ? file : "");
  if (line > 0) {
    vsc_error_set(err, status, key, "%s:%d: %s", where, line, reason);
  } else {
    vsc_error_set(err, status, key, "%s: %s", where, reason);
  }
  memcpy(err->file, where, sizeof where);
  err->line = line > 0 ? line : 0;
  return status;
}

char *vsc_input_join(const char *dir, const char *path) {
  if (path[0] == '/' || dir == NULL || dir[0] == '\0') {
    const size_t n = strlen(path) + 1;
    char *p = malloc(n);
    if (p) {
      memcpy(p, path, n);
    }
    return p;
  }
  size_t dl = strlen(dir);
  while (dl > 1 && dir[dl - 1] == '/') {
    dl--;
  }
  const size_t pl = strlen(path);
  char *p = malloc(dl + 1 + pl + 1);
  if (p) {
    memcpy(p, dir, dl);
    p[dl] = '/';
    memcpy(p + dl + 1, path, pl + 1);
  }
  return p;
}

size_t vsc_edit_distance(const char *a, const char *b) {
  const size_t la = strlen(a);
  const size_t lb = strlen(b);
  if (la > 63 || lb > 63) {
    return 64;
  }
  size_t prev[64];
  size_t cur[64];
  for (size_t j = 0; j <= lb; j++) {
    prev[j] = j;
  }
  for (size_t i = 1; i <= la; i++) {
    cur[0] = i;
    for (size_t j = 1; j <= lb; j++) {
      const size_t sub = prev[j - 1] + (tolower((unsigned char)a[i - 1]) != tolower((unsigned char)b[j - 1]));
      const size_t del = prev[j] + 1;
      const size_t ins = cur[j - 1] + 1;
      cur[j] = sub < del ? (sub < ins ? sub : ins) : (del < ins ? del : ins);
    }
    memcpy(prev, cur, (lb + 1) * sizeof *prev);
  }
  return prev[lb];
}

void vsc_did_you_mean(const char *word, const char *const *cands, size_t n_cands, char *buf, size_t n) {
  buf[0] = '\0';
  size_t best = 64;
  const char *pick = NULL;
  for (size_t i = 0; i < n_cands; i++) {
    const size_t dist = vsc_edit_distance(word, cands[i]);
    if (dist < best) {
      best = dist;
      pick = cands[i];
    }
  }
  const size_t len = strlen(word);
  if (pick && best <= (len < 5 ? 1u : len / 3 + 1)) {
    snprintf(buf, n, " (did you mean '%s'?)", pick);
  }
}
