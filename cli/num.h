/*
 * num.h: reading and printing the numbers of raycalc's command line.
 *
 * Everything here is locale-independent: '.' is the decimal point on
 * input and on output whatever LC_NUMERIC says, because an exercise typed
 * in one locale must give the same answer in every other.  Nothing here
 * allocates, keeps state or touches errno, so the functions are safe to
 * call from any thread.
 */
#ifndef NUM_H
#define NUM_H

#include <stddef.h>

/* Status codes; NUM_OK is 0 so that "if (status)" means failure. */
enum num_status {
	NUM_OK = 0,
	NUM_ESYNTAX,	/* not a number: bad character, empty, inf, nan, hex */
	NUM_ERANGE,	/* overflows, or nonzero but underflows to zero */
	NUM_EZERODIV,	/* p/q with q == 0 */
	NUM_ECOUNT	/* a vector without 2 or 3 components */
};

/*
 * Parse one number occupying exactly s[0..len-1]; s need not be
 * NUL-terminated and nothing beyond s[len-1] is read.
 *
 * Accepted:
 *	number   = decimal | decimal "/" decimal
 *	decimal  = [sign] mantissa [("e" | "E") [sign] digit+]
 *	mantissa = digit+ ["." digit*] | "." digit+
 *	sign     = "+" | "-" | U+2212 (the minus sign, UTF-8 E2 88 92)
 * for example "4", "-1.5", ".5", "5.", "+2e-3", "2E+3", "1/2", "1/-4".
 * Rejected with NUM_ESYNTAX: the empty string, spaces anywhere, trailing
 * junk, "inf", "nan", hex ("0x10", "0x1p3"), "1/2/3", "/2", "1/".
 *
 * A decimal is correctly rounded (round to nearest, ties to even) however
 * many digits it has.  A result that overflows (1e400), or a nonzero
 * decimal that underflows to zero (1e-400), is NUM_ERANGE; subnormal
 * results (4.9e-324) are accepted.  "-0" gives -0.0.
 *
 * A fraction p/q is the correctly rounded quotient of the two doubles
 * that p and q read as (so "1/3" == 1.0/3.0, and "0.1/3" is 0.1/3.0 in
 * double, not the exact rational 1/30 rounded).  q == 0 is NUM_EZERODIV;
 * a quotient that overflows, or that underflows to zero while p != 0, is
 * NUM_ERANGE.  If p or q is itself bad, that error is returned (p's
 * first).
 *
 * On NUM_OK the value is stored in *out; on error *out is left alone.
 */
int	num_parse(const char *s, size_t len, double *out);

/*
 * The sign at s[0..len-1], if any: its length in bytes (1 for '+' and
 * '-', 3 for U+2212, which raycalc prints and PDFs use), 0 for none; *neg
 * is set to 1 for a minus sign, else left alone.  The one definition of
 * "sign" for every reader of numbers (num.c, exact.c).
 */
size_t	num_sign(const char *s, size_t len, int *neg);

/*
 * Parse a NUL-terminated vector: 2 or 3 numbers (as num_parse) separated
 * by commas, optionally wrapped in one pair of parentheses: "0,0,-5",
 * "(0,0,-5)", "1/2,0".  No spaces are allowed anywhere ("1, 2" is
 * NUM_ESYNTAX), as a vector is one word of the command line.
 *
 * The shape is checked before the numbers: fewer than 2 or more than 3
 * components, or an empty component ("1,,2", "()", ""), is NUM_ECOUNT.
 * Otherwise the first bad component's num_parse status is returned; an
 * unbalanced parenthesis ("(1,2", "1,2)") thus leaves "(1" or "2)" as a
 * component and gives NUM_ESYNTAX.
 *
 * On NUM_OK fills v[0..*dim-1], sets v[2] = 0 when *dim == 2, and stores
 * the count in *dim.  On error neither v nor *dim is modified.
 */
int	vec_parse(const char *s, double v[3], int *dim);

/*
 * A short English phrase for a status, to follow "NAME=VALUE: " in an
 * error message: "not a number", "number out of range", "division by
 * zero", "expected 2 or 3 components".  Never NULL.
 */
const char *num_strerror(int status);

/*
 * Format x into buf, which must hold at least NUM_BUFSZ bytes; return the
 * length (excluding the terminating NUL, always written).
 *
 * digits == 0 (or negative): the shortest decimal that strtod reads back
 * to exactly x; when several of that length do, the one nearest to x.
 * digits 1..17: x rounded (to nearest, ties to even, on the exact binary
 * value) to that many significant digits, trailing zeros dropped; larger
 * values act as 17.
 *
 * Layout, as JavaScript's Number.prototype.toString but with no '+' in
 * the exponent: fixed notation when 1e-6 <= |x| < 1e21 after rounding
 * ("0.1", "4", "-10", "123000000000000000000", "0.000001"), otherwise
 * exponent notation ("1e21", "1e-7", "1.5e-7", "-2.5e300", "5e-324").
 * Integral values have no decimal point; -0 prints as "0"; NaN as "nan",
 * the infinities as "inf" and "-inf".
 */
#define NUM_BUFSZ	40
size_t	num_format(char *buf, double x, int digits);

/*
 * The layout of num_format for digits found elsewhere (the exact
 * values' correct rounding, xround.c): dig[0..n-1], 1 <= n <= 20 digits
 * with no trailing zero and dig[0] != '0', the leading one at 10^e10,
 * negative when neg, into buf (NUM_BUFSZ bytes); the length.
 */
size_t	num_layout(char *buf, int neg, const char *dig, size_t n, int e10);

#endif
