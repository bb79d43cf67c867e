/* Rewriting an INI text with new values (vsc_ini_rewrite, viscodea.h): the
 * writer of `viscodea fit -o` and of the Python binding's Config.write().
 * A pure function on text; its lines are classified by the library's INI
 * reader, so that this writer and the reader agree on what each line is. */
#include "viscodea/viscodea.h"

#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef struct sbuf {
  char *p;
  size_t len, cap;
  int oom;
} sbuf;

static void put(sbuf *b, const char *s, size_t n) {
  if (b->oom) {
    return;
  }
  if (b->len + n + 1 > b->cap) {
    size_t cap = b->cap ? b->cap : 1024;
    while (cap < b->len + n + 1) {
      cap *= 2;
    }
    char *q = realloc(b->p, cap);
    if (q == NULL) {
      b->oom = 1;
      return;
    }
    b->p = q;
    b->cap = cap;
  }
  memcpy(b->p + b->len, s, n);
  b->len += n;
  b->p[b->len] = '\0';
}

static void putf(sbuf *b, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
static void putf(sbuf *b, const char *fmt, ...) {
  char tmp[1024];
  va_list ap;
  va_start(ap, fmt);
  const int n = vsnprintf(tmp, sizeof tmp, fmt, ap);
  va_end(ap);
  if (n > 0) {
    put(b, tmp, (size_t)n < sizeof tmp ? (size_t)n : sizeof tmp - 1);
  }
}

static int is_blank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v'; }

/* One line of the input, classified by the library's INI reader: the
 * entry (section header or key) it holds, if any. */
typedef struct ini_line {
  const char *b, *e; /* the line without its '\n' */
  int is_section;
  const char *section; /* for a header: its name */
  int is_key;
  const char *key; /* for "key = value": the key */
  size_t indent;
} ini_line;

static void classify(ini_line *l, const vsc_ini *ini, const long *entry_of_line, int line) {
  const char *p = l->b;
  while (p < l->e && is_blank(*p)) {
    p++;
  }
  l->indent = (size_t)(p - l->b);
  l->is_section = l->is_key = 0;
  const long i = entry_of_line[line];
  if (i < 0) {
    return;
  }
  const char *key = NULL;
  vsc_ini_entry(ini, (size_t)i, &l->section, &key, NULL, NULL);
  l->is_section = key == NULL;
  l->is_key = key != NULL;
  l->key = key;
}

static void put_value(sbuf *b, size_t indent, const char *indent_text, const vsc_ini_value *v) {
  put(b, indent_text, indent);
  putf(b, "%s = %s", v->key, v->value);
  if (v->comment) {
    putf(b, " ; %s", v->comment);
  }
  put(b, "\n", 1);
}

int vsc_ini_rewrite(const vsc_ini *ini, const char *drop_prefix, const vsc_ini_value *vals, size_t n_vals,
                    const char *preamble, char **out, vsc_error *err) {
  if (out == NULL || ini == NULL || (n_vals > 0 && vals == NULL)) {
    return vsc_error_set(err, VSC_EINVAL, "", "vsc_ini_rewrite: NULL argument");
  }
  *out = NULL;
  size_t len = 0;
  const char *text = vsc_ini_text(ini, &len);
  /* entry_of_line[n]: the library's entry on line n, or -1 */
  size_t n_lines = 1;
  for (size_t k = 0; k < len; k++) {
    n_lines += text[k] == '\n';
  }
  long *entry_of_line = malloc((n_lines + 1) * sizeof *entry_of_line);
  if (entry_of_line == NULL) {
    return vsc_error_set(err, VSC_ENOMEM, "", "out of memory");
  }
  for (size_t k = 0; k <= n_lines; k++) {
    entry_of_line[k] = -1;
  }
  for (size_t k = 0; k < vsc_ini_n_entries(ini); k++) {
    int line = 0;
    vsc_ini_entry(ini, k, NULL, NULL, NULL, &line);
    if (line > 0 && (size_t)line <= n_lines) {
      entry_of_line[line] = (long)k;
    }
  }
  int line_no = 0;
  sbuf b = {NULL, 0, 0, 0};
  put(&b, "", 0);
  char *done = calloc(n_vals ? n_vals : 1, 1);
  if (done == NULL) {
    free(entry_of_line);
    free(b.p);
    return vsc_error_set(err, VSC_ENOMEM, "", "out of memory");
  }
  if (preamble) {
    const char *p = preamble;
    while (*p) {
      const char *nl = strchr(p, '\n');
      const size_t n = nl ? (size_t)(nl - p) : strlen(p);
      put(&b, "; ", 2);
      put(&b, p, n);
      put(&b, "\n", 1);
      p += n + (nl ? 1 : 0);
    }
    put(&b, ";\n", 2);
  }
  /* Pending insertions of a section are written after its last key line;
   * lines after that (blank, comments) belong to the next section. */
  char section[96] = "";
  int dropping = 0;
  const char *pending_from = NULL; /* first line after the last key line of the current section */
  size_t pos = 0;
  if (len >= 3 && memcmp(text, "\xEF\xBB\xBF", 3) == 0) {
    put(&b, text, 3);
    pos = 3;
  }
  const char *held_b = NULL; /* lines held back after the last key of a section */
  size_t held_len = 0;
  (void)pending_from;
  for (;;) {
    const int at_end = pos >= len;
    ini_line l;
    memset(&l, 0, sizeof l);
    if (!at_end) {
      l.b = text + pos;
      const char *nl = memchr(l.b, '\n', len - pos);
      l.e = nl ? nl : text + len;
      pos = (size_t)(l.e - text) + (nl ? 1 : 0);
      classify(&l, ini, entry_of_line, ++line_no);
    }
    if (at_end || l.is_section) {
      /* close the current section: missing keys go after its last key */
      if (!dropping) {
        for (size_t i = 0; i < n_vals; i++) {
          if (!done[i] && strcmp(vals[i].section, section) == 0) {
            put_value(&b, 0, "", &vals[i]);
            done[i] = 1;
          }
        }
      }
      if (held_b && !dropping) {
        put(&b, held_b, held_len);
      }
      held_b = NULL;
      held_len = 0;
      if (at_end) {
        break;
      }
      snprintf(section, sizeof section, "%s", l.section);
      dropping = drop_prefix && strncmp(section, drop_prefix, strlen(drop_prefix)) == 0;
    }
    const size_t line_len = (size_t)(l.e - l.b) + (pos <= len && l.e < text + len ? 1 : 0);
    if (dropping) {
      continue;
    }
    if (l.is_key || l.is_section) {
      if (held_b) {
        put(&b, held_b, held_len);
        held_b = NULL;
        held_len = 0;
      }
      int replaced = 0;
      for (size_t i = 0; l.is_key && i < n_vals; i++) {
        if (!done[i] && strcmp(vals[i].section, section) == 0 && strcmp(vals[i].key, l.key) == 0) {
          put_value(&b, l.indent, l.b, &vals[i]);
          done[i] = 1;
          replaced = 1;
        }
      }
      if (!replaced) {
        put(&b, l.b, line_len);
        if (l.e == text + len) {
          put(&b, "\n", 1); /* the file ended without a newline */
        }
      }
    } else {
      /* blank or comment: hold it until we know whether the section goes on */
      if (held_b == NULL) {
        held_b = l.b;
      }
      held_len = (size_t)(l.e - held_b) + (l.e < text + len ? 1 : 0);
    }
  }
  /* sections absent from the file */
  for (size_t i = 0; i < n_vals; i++) {
    if (done[i]) {
      continue;
    }
    putf(&b, "\n[%s]\n", vals[i].section);
    for (size_t j = i; j < n_vals; j++) {
      if (!done[j] && strcmp(vals[j].section, vals[i].section) == 0) {
        put_value(&b, 0, "", &vals[j]);
        done[j] = 1;
      }
    }
  }
  free(done);
  free(entry_of_line);
  if (b.oom) {
    free(b.p);
    return vsc_error_set(err, VSC_ENOMEM, "", "out of memory");
  }
  *out = b.p;
  return VSC_OK;
}

void vsc_free(void *p) { free(p); }
