/*
 * numeric.h: numerics several kernels share (not installed): the stable
 * roots of a*t^2 + 2*b*t + c = 0 in double-double with error bounds, and
 * in plain double for the naive methods.  Static, so that each kernel
 * file's FMA copy has its own copy of them, under the same name.
 */
#ifndef RC_NUMERIC_H
#define RC_NUMERIC_H

#include "internal.h"

/*
 * Roots of A t^2 + 2 B t + C = 0, A > 0, in the caller's scaled domain.
 * disc * 2^(2 kd) is B^2 - A C as the caller computed it (accurately:
 * never as the difference of B^2 and A C, which cancels); sgn is its
 * sign, decided exactly where the bound could not.  cz says C is
 * exactly zero: the origin is on the surface and the root C/q is
 * exactly 0.
 *
 * The roots are q/A and C/q with q = -(B + sign(B) sqrt(disc)): the two
 * terms of q never cancel, and C/q gives the small root without the
 * cancellation of -B + sqrt(disc) (the notes' formula, numerically).
 */
static inline int
rc__quad_roots(xd A, xd B, xd C, xd disc, int kd, int sgn, int cz, xd t[2])
{
	xd sq, q, u;

	if (sgn < 0)
		return 0;
	if (sgn == 0) {
		t[0] = xd_div(xd_neg(B), A);	/* the tangent */
		return 1;
	}
	sq = xd_ldexp(xd_sqrt(disc), kd);
	q = B.hi >= 0 ? xd_neg(xd_add(B, sq)) : xd_sub(sq, B);
	if (fabs(q.hi) <= q.e) {
		/* B and disc both vanish to their bounds: -B/A -+ sq/A. */
		t[0] = xd_div(xd_sub(xd_neg(B), sq), A);
		t[1] = xd_div(xd_add(xd_neg(B), sq), A);
		return 2;
	}
	t[0] = xd_div(q, A);
	t[1] = cz ? xd_d(0) : xd_div(C, q);
	/* ascending by the dd value: equal doubles keep the exact order */
	if (t[1].hi < t[0].hi || (t[1].hi == t[0].hi && t[1].lo < t[0].lo)) {
		u = t[0];
		t[0] = t[1];
		t[1] = u;
	}
	return 2;
}

/*
 * The naive methods (textbook, qroots, haines) in plain double: roots of
 * a t^2 + b t + c = 0 given disc = b^2 - 4ac as the method computed it.
 * stable_roots picks q = -(b + sign(b) sqrt(disc))/2, t = q/a, c/q over
 * the notes' (-b -+ sqrt(disc))/(2a).  Returns the number of roots; a
 * non-finite coefficient or root is reported as -1.
 */
static inline int
rc__quad_naive(double a, double b, double c, double disc, int stable_roots,
    double t[2])
{
	double s, q, u;
	int n;

	if (!isfinite(a) || !isfinite(b) || !isfinite(c) || !isfinite(disc))
		return -1;
	if (disc < 0)
		return 0;
	if (disc == 0) {
		t[0] = -b / (2 * a);
		n = 1;
	} else {
		s = sqrt(disc);
		if (stable_roots) {
			q = -0.5 * (b + (b >= 0 ? s : -s));
			t[0] = q / a;
			t[1] = c / q;
		} else {
			t[0] = (-b - s) / (2 * a);
			t[1] = (-b + s) / (2 * a);
		}
		if (t[1] < t[0]) {
			u = t[0];
			t[0] = t[1];
			t[1] = u;
		}
		n = 2;
	}
	while (n-- > 0)
		if (!isfinite(t[n]))
			return -1;
	return disc == 0 ? 1 : 2;
}
/*
 * The derivation of rc__quad_naive's stable roots (methods qroots and
 * haines): q and the two quotients, with its arithmetic, so that the
 * steps show the numbers the roots came from.  Only for disc > 0 (with
 * disc = 0 the root is -b/2a); left zero otherwise.
 */
static inline void
rc__quad_q(double a, double b, double c, double disc, rc_quad_steps *st)
{
	double s;

	st->q = st->t_qa = st->t_cq = 0;
	if (!(disc > 0) || !isfinite(a) || !isfinite(b) || !isfinite(c) ||
	    !isfinite(disc))
		return;
	s = sqrt(disc);
	st->q = -0.5 * (b + (b >= 0 ? s : -s));
	st->t_qa = st->q / a;
	st->t_cq = c / st->q;
}
#endif
