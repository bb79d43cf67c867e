/* PLplot, loaded when the first plot is asked for (dlopen), not at start:
 * its dozen shared libraries (freetype, png, qhull, ...) cost about as
 * much start-up time as a whole `viscodea run --json` otherwise takes
 * (docs/numerics.md, "Performance"). plot.c is the only PLplot user; it
 * includes this header instead of <plplot.h> and calls PLplot by its
 * usual names, which resolve to the loaded library's functions. */
#ifndef VISCODEA_CLI_PLPLOT_DL_H
#define VISCODEA_CLI_PLPLOT_DL_H

#include <plplot.h>
#include <stddef.h>

/* Every PLplot function plot.c calls: X(name, the library's symbol). */
#define CLI_PLPLOT_FUNCTIONS(X)   \
  X(pladv, c_pladv)               \
  X(plbox, c_plbox)               \
  X(plcol0, c_plcol0)             \
  X(plcol1, c_plcol1)             \
  X(plend1, c_plend1)             \
  X(plfill, c_plfill)             \
  X(plgchr, c_plgchr)             \
  X(plgDevs, plgDevs)             \
  X(plgspa, c_plgspa)             \
  X(plgvpd, c_plgvpd)             \
  X(plinit, c_plinit)             \
  X(pllegend, c_pllegend)         \
  X(pllsty, c_pllsty)             \
  X(plline, c_plline)             \
  X(plmkstrm, c_plmkstrm)         \
  X(plmtex, c_plmtex)             \
  X(plscmap0n, c_plscmap0n)       \
  X(plscmap1l, c_plscmap1l)       \
  X(plscmap1n, c_plscmap1n)       \
  X(plschr, c_plschr)             \
  X(plscol0, c_plscol0)           \
  X(plscolbg, c_plscolbg)         \
  X(plsdev, c_plsdev)             \
  X(plsexit, plsexit)             \
  X(plsfnam, c_plsfnam)           \
  X(plslabelfunc, c_plslabelfunc) \
  X(plspage, c_plspage)           \
  X(plstyl, c_plstyl)             \
  X(plvpor, c_plvpor)             \
  X(plwidth, c_plwidth)           \
  X(plwind, c_plwind)

/* The loaded functions, typed as plplot.h declares them (members named by
 * the symbol: the name may be a macro of plplot.h's). */
#define CLI_PLPLOT_MEMBER(name, sym) __typeof__(sym) *sym;
typedef struct cli_plplot_api {
  CLI_PLPLOT_FUNCTIONS(CLI_PLPLOT_MEMBER)
} cli_plplot_api;
#undef CLI_PLPLOT_MEMBER

/* The loaded library's functions (valid after cli_plplot_load succeeded). */
extern cli_plplot_api cli_plplot;

/* Loads PLplot once (later calls return at once): 0, or -1 with a message
 * in msg ("cannot load the plotting library ...: why"). */
int cli_plplot_load(char *msg, size_t n);

/* PLplot's names call the loaded functions (not in plplot_dl.c, which
 * fills the table). */
#ifndef CLI_PLPLOT_DL_IMPL
#undef pladv
#define pladv (cli_plplot.c_pladv)
#undef plbox
#define plbox (cli_plplot.c_plbox)
#undef plcol0
#define plcol0 (cli_plplot.c_plcol0)
#undef plcol1
#define plcol1 (cli_plplot.c_plcol1)
#undef plend1
#define plend1 (cli_plplot.c_plend1)
#undef plfill
#define plfill (cli_plplot.c_plfill)
#undef plgchr
#define plgchr (cli_plplot.c_plgchr)
#define plgDevs (cli_plplot.plgDevs)
#undef plgspa
#define plgspa (cli_plplot.c_plgspa)
#undef plgvpd
#define plgvpd (cli_plplot.c_plgvpd)
#undef plinit
#define plinit (cli_plplot.c_plinit)
#undef pllegend
#define pllegend (cli_plplot.c_pllegend)
#undef pllsty
#define pllsty (cli_plplot.c_pllsty)
#undef plline
#define plline (cli_plplot.c_plline)
#undef plmkstrm
#define plmkstrm (cli_plplot.c_plmkstrm)
#undef plmtex
#define plmtex (cli_plplot.c_plmtex)
#undef plscmap0n
#define plscmap0n (cli_plplot.c_plscmap0n)
#undef plscmap1l
#define plscmap1l (cli_plplot.c_plscmap1l)
#undef plscmap1n
#define plscmap1n (cli_plplot.c_plscmap1n)
#undef plschr
#define plschr (cli_plplot.c_plschr)
#undef plscol0
#define plscol0 (cli_plplot.c_plscol0)
#undef plscolbg
#define plscolbg (cli_plplot.c_plscolbg)
#undef plsdev
#define plsdev (cli_plplot.c_plsdev)
#define plsexit (cli_plplot.plsexit)
#undef plsfnam
#define plsfnam (cli_plplot.c_plsfnam)
#undef plslabelfunc
#define plslabelfunc (cli_plplot.c_plslabelfunc)
#undef plspage
#define plspage (cli_plplot.c_plspage)
#undef plstyl
#define plstyl (cli_plplot.c_plstyl)
#undef plvpor
#define plvpor (cli_plplot.c_plvpor)
#undef plwidth
#define plwidth (cli_plplot.c_plwidth)
#undef plwind
#define plwind (cli_plplot.c_plwind)
#endif

#endif /* VISCODEA_CLI_PLPLOT_DL_H */
