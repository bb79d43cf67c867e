/* The growing text of the study's report and CSVs (paper.h). */
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "paper.h"

/* Room for n more bytes and the terminator; 0, or -1 (oom set). */
static int reserve(paper_text *t, size_t n) {
  if (t->oom) {
    return -1;
  }
  if (t->len + n + 1 <= t->cap) {
    return 0;
  }
  size_t cap = t->cap ? t->cap : 4096;
  while (cap < t->len + n + 1) {
    cap *= 2;
  }
  char *q = realloc(t->p, cap);
  if (q == NULL) {
    t->oom = 1;
    return -1;
  }
  t->p = q;
  t->cap = cap;
  return 0;
}

static void put(paper_text *t, const char *s, size_t n) {
  if (reserve(t, n) == 0) {
    memcpy(t->p + t->len, s, n);
    t->len += n;
    t->p[t->len] = '\0';
  }
}

void paper_puts(paper_text *t, const char *s) { put(t, s, strlen(s)); }

void paper_putc(paper_text *t, char c) { put(t, &c, 1); }

void paper_printf(paper_text *t, const char *fmt, ...) {
  va_list ap;
  va_start(ap, fmt);
  va_list again;
  va_copy(again, ap);
  const int n = vsnprintf(NULL, 0, fmt, ap);
  va_end(ap);
  if (n < 0) {
    t->oom = 1;
  } else if (reserve(t, (size_t)n) == 0) {
    vsnprintf(t->p + t->len, (size_t)n + 1, fmt, again);
    t->len += (size_t)n;
  }
  va_end(again);
}

int paper_text_finish(paper_text *t, char **out, vsc_error *err) {
  *out = NULL;
  if (t->oom || reserve(t, 0) != 0) {
    free(t->p);
    return vsc_error_set(err, VSC_ENOMEM, "", "paper: out of memory");
  }
  *out = t->p;
  return VSC_OK;
}
