/* Status codes and their messages, defined once in VSC_STATUS_TABLE, and
 * the one function that records an error. */
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

#include "viscodea/viscodea.h"

const char *vsc_status_string(int status) {
#define VSC_STATUS_CASE_(name, value, text) \
  case value:                               \
    return text;
  switch (status) { VSC_STATUS_TABLE(VSC_STATUS_CASE_) }
#undef VSC_STATUS_CASE_
  return "unknown status";
}

const char *vsc_status_name(int status) {
#define VSC_STATUS_NAME_(name, value, text) \
  case value:                               \
    return #name;
  switch (status) { VSC_STATUS_TABLE(VSC_STATUS_NAME_) }
#undef VSC_STATUS_NAME_
  return NULL;
}

const char *vsc_version(void) { return VSC_VERSION_STRING; }

int vsc_version_number(void) { return VSC_VERSION_NUMBER; }

int vsc_error_set(vsc_error *err, int status, const char *key, const char *fmt, ...) {
  if (err == NULL) {
    return status;
  }
  /* Format into locals first: key and the arguments may alias err. */
  char k[sizeof err->key];
  char m[sizeof err->message];
  snprintf(k, sizeof k, "%s", key ? key : "");
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(m, sizeof m, fmt, ap);
  va_end(ap);
  err->status = status;
  memcpy(err->key, k, sizeof k);
  memcpy(err->message, m, sizeof m);
  err->file[0] = '\0';
  err->line = 0;
  return status;
}
