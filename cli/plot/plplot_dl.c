/* PLplot loaded on first use (plplot_dl.h). */
#define CLI_PLPLOT_DL_IMPL
#include "plot/plplot_dl.h"

#include <dlfcn.h>
#include <string.h>

#include "cli.h"

/* the library's run-time name (its soname), from the build (cli/CMakeLists.txt) */
#ifndef CLI_PLPLOT_SONAME
#define CLI_PLPLOT_SONAME "libplplot.so"
#endif

cli_plplot_api cli_plplot;

static int loaded; /* 1 once every function is resolved */

int cli_plplot_load(char *msg, size_t n) {
  if (loaded) {
    return 0;
  }
  /* never closed: PLplot's drivers and exit handler live as long as the
   * process */
  void *lib = dlopen(CLI_PLPLOT_SONAME, RTLD_NOW | RTLD_LOCAL);
  if (lib == NULL) {
    const char *why = dlerror();
    cli_msgf(msg, n, "cannot load the plotting library %s: %s", CLI_PLPLOT_SONAME, why ? why : "unknown error");
    return -1;
  }
  cli_plplot_api api;
  memset(&api, 0, sizeof api);
  /* a function pointer from dlsym's void * (POSIX guarantees the
   * conversion; C does not, hence memcpy) */
#define CLI_PLPLOT_RESOLVE(name, sym)                                                                 \
  {                                                                                                   \
    void *p = dlsym(lib, #sym);                                                                       \
    if (p == NULL) {                                                                                  \
      cli_msgf(msg, n, "cannot load the plotting library %s: it has no %s", CLI_PLPLOT_SONAME, #sym); \
      return -1;                                                                                      \
    }                                                                                                 \
    memcpy(&api.sym, &p, sizeof p);                                                                   \
  }
  CLI_PLPLOT_FUNCTIONS(CLI_PLPLOT_RESOLVE)
#undef CLI_PLPLOT_RESOLVE
  cli_plplot = api;
  loaded = 1;
  return 0;
}
