/*
 * out.h: everything raycalc prints goes through here, so that --ascii and
 * --digits apply everywhere and a write error is noticed once, at exit.
 */
#ifndef OUT_H
#define OUT_H

#include <stddef.h>
#include <stdio.h>

/* Settings: ASCII only, significant digits (0: shortest round trip), and
   the dimension in which %v prints vectors. */
void	out_init(int ascii, int digits);
void	out_set_dim(int dim);
int	out_dim(void);
/* Send everything printed to f instead of stdout (NULL: back to
   stdout); --latex (latex.c) reads the text derivation back this way. */
void	out_set_sink(FILE *f);

/* Text in UTF-8; under --ascii each non-ASCII symbol is spelled out
   (- * ^2 sqrt D l1 -> x ...). */
void	out_s(const char *utf8);
/* A JSON string: s in quotes, with quotes, backslashes and control
   characters (C0, DEL, C1) escaped, and each byte that is not part of
   valid UTF-8 replaced by \ufffd, so that any JSON reader takes it;
   other characters as they are (a word the user typed is quoted as
   typed, even under --ascii). */
void	out_jstr(const char *s);
/* The columns out_s(s) takes on the terminal, in the current mode; and
   s followed by blanks up to width columns (none when it is wider). */
size_t	out_width(const char *s);
void	out_pad(const char *s, size_t width);
/* The length (1 to 4) of the valid UTF-8 character that starts s, or 0
   when s starts none (a stray, overlong, surrogate or truncated
   sequence) or is empty. */
size_t	utf8_seq(const char *s);
/* The length of the control character that starts s: 1 for C0 (but NUL)
   and DEL, 2 for a C1 control (U+0080..U+009F, bytes c2 80..c2 9f),
   which a terminal acts on as well; 0 for anything else. */
size_t	ctl_seq(const char *s);
/* Bytes as they are (JSON, numbers). */
void	out_raw(const char *s, size_t n);
void	out_c(int c);
/* A number: shortest round trip or --digits; -0 as 0; infinities as
   "∞" / "−∞" in text. */
void	out_num(double x);
/* A number in JSON: infinities as the strings "inf" and "-inf", NaN as
   null (only the non-default methods can make one). */
void	out_jnum(double x);
/*
 * Formatted text: %s UTF-8 text, %g a number (out_num), %p a number in
 * parentheses when negative ("(-1)"), %v a vector (const double *) as
 * "(x, y, z)" in the current dimension, %e an error bound (two digits,
 * rounded up), %d an int, %c a character, %% a percent sign.
 */
void	out_f(const char *fmt, ...);
/* Flush stdout; 0 on success, -1 on a write error. */
int	out_finish(void);
/*
 * Batch mode: with on set (-u), every answer line is flushed when done.
 * A failed write ends the run wherever it is noticed, "raycalc: write
 * error: ..." and exit status 2, so that a reader gone away stops the
 * run even when SIGPIPE is ignored.
 */
void	out_set_unbuffered(int on);
/* The end of one batch answer line: flushed under -u; a write error
   found so far ends the run as above. */
void	out_line_done(void);

#endif
