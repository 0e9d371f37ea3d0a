/*
 * latex.h: --latex, the derivation as a LaTeX fragment (amsmath only).
 */
#ifndef LATEX_H
#define LATEX_H

#include <stddef.h>

struct exercise;
struct opts;
struct exact;

/*
 * Print the text derivation of ex (show_text, with op and the exact
 * values X) as LaTeX on stdout: one align* block for the exercise, one
 * for each numbered step, one for the closing lines (note:, hit:, miss:,
 * inside:, outside:).  The steps and numbers are those of the text,
 * character for character; only the notation changes (raycalc(1),
 * LATEX).  With standalone, a whole document around them that compiles
 * with pdflatex.  Returns show_text's hit.  The locale plays no part:
 * the output is ASCII.
 */
int	latex_print(const struct exercise *ex, const struct opts *op,
	    struct exact *X, int standalone);

#endif
