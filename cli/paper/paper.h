/* `viscodea paper`: the seed paper's study. The study, its results, the
 * report and the CSVs of the figures' data are the library's (vsc_paper_*,
 * viscodea.h; src/paper*.c), so that the CLI and the Python binding write
 * the same bytes; the CLI draws the figures with PLplot (figures.c) and
 * writes every file (cmd_paper.c). Private to cli/paper/. */
#ifndef VISCODEA_CLI_PAPER_H
#define VISCODEA_CLI_PAPER_H

#include "plot/plot.h"
#include "viscodea/viscodea.h"

/* Figure i of the study p (vsc_paper_figure_info(i)), drawn; NULL when out
 * of memory. */
cli_figure *paper_build_figure(const vsc_paper *p, int i);

#endif /* VISCODEA_CLI_PAPER_H */
