/* Status codes and their messages, defined once in VSC_STATUS_TABLE. */
#include "viscodea/viscodea.h"

const char *vsc_status_string(int status) {
#define VSC_STATUS_CASE_(name, value, text) \
  case value:                               \
    return text;
  switch (status) { VSC_STATUS_TABLE(VSC_STATUS_CASE_) }
#undef VSC_STATUS_CASE_
  return "unknown status";
}

const char *vsc_version(void) { return VSC_VERSION_STRING; }
