/*
 * xround.h: the decimals of exact values (exact.h), correctly rounded
 * (issue 12 item 3, issue 13 item 4).
 *
 * Where the exact value v of a number is known, every decimal printed
 * for it is v correctly rounded: the shortest round-trip form of the
 * double nearest to v (ties to even), or v rounded to --digits
 * significant digits (half to even on v itself, not on its double).
 * A rational is rounded by big.h's rat_to_double; a surd a + b*sqrt(k)
 * by exact comparisons with doubles and with the midpoints between
 * them (a gallop from an approximation, then bisection on the bit
 * patterns), so the rounding is certain however much a + b*sqrt(k)
 * cancels.
 */
#ifndef XROUND_H
#define XROUND_H

#include <stddef.h>

#include "exact.h"

/*
 * *c = the sign of v - m (-1, 0, 1) for a valid v and a rational m
 * (NULL: 0).  0, or -1 when v is not valid or memory ran out (*c not
 * set).
 */
int	xr_cmp(const xs *v, const rat *m, int *c);

/*
 * *x = v rounded to the nearest double, ties to even; +-inf when |v|
 * rounds beyond DBL_MAX (|v| >= 2^1024 - 2^970), a signed zero below
 * the subnormals.  0, or -1 as xr_cmp (*x not set).
 */
int	xr_double(const xs *v, double *x);

/*
 * v as num_format (num.h) writes a number, into buf (NUM_BUFSZ bytes):
 * digits <= 0, the shortest round trip of xr_double(v); 1 to 17 (more
 * act as 17), v rounded half to even to that many significant digits.
 * A v whose double is 0 or infinite is written as that double.  The
 * length, or 0 (buf unspecified) when v is not valid or memory ran out.
 */
size_t	xr_format(char *buf, const xs *v, int digits);

/*
 * typed.c: *t = *ex, and when X is a complete exact run of ex (X->ok)
 * its answer replaced by the exercise as typed: the case, the hits (t,
 * point, front, the nearest), and the steps the derivation branches on
 * (roots, heights, caps, inside, lambdas, tmin and tmax), each the exact
 * value correctly rounded.  1 when t follows the typed reading; 0 when
 * it is ex as the library answered it (no exact run, an incomplete one,
 * or a value whose double is not finite).
 */
int	typed_exercise(const struct exercise *ex, const struct exact *X,
	    struct exercise *t);

#endif
