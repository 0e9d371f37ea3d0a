/*
 * numeric.c: numerics several kernels share: the stable roots
 * of a*t^2 + 2*b*t + c = 0 with error bounds, and exact expansion
 * arithmetic to decide a sign that double-double cannot.
 */
#include "internal.h"
#include "numeric.h"

/*
 * Grow the nonoverlapping expansion e (ascending magnitude, n terms) by
 * the double b (Shewchuk, "Adaptive precision floating-point arithmetic",
 * GROW-EXPANSION with zero elimination).  Returns the new length, or -1
 * when it would not fit in RC_EXP_MAX terms.
 */
static int
exp_grow(double *e, int n, double b)
{
	int i, k = 0;

	for (i = 0; i < n; i++) {
		dd s = dd_two_sum(b, e[i]);

		b = s.hi;
		if (s.lo != 0)
			e[k++] = s.lo;
	}
	if (b != 0) {
		if (k >= RC_EXP_MAX)
			return -1;
		e[k++] = b;
	}
	return k;
}

int
rc__exp_add_prod(double *e, int n, double a, double b)
{
	dd p = dd_two_prod(a, b);

	if (n >= 0)
		n = exp_grow(e, n, p.lo);
	if (n >= 0)
		n = exp_grow(e, n, p.hi);
	return n;
}

int
rc__exp_add(double *e, int n, const double *f, int m, double sign)
{
	int i;

	for (i = 0; i < m && n >= 0; i++)
		n = exp_grow(e, n, sign * f[i]);
	return n;
}

int
rc__exp_mul(const double *e, int n, const double *f, int m, double *h)
{
	int i, j, k = 0;

	if (n < 0 || m < 0)
		return -1;
	for (i = 0; i < n; i++)
		for (j = 0; j < m && k >= 0; j++)
			k = rc__exp_add_prod(h, k, e[i], f[j]);
	return k;
}

/*
 * The value of an expansion as an xd: summed from the smallest component
 * up in dd, so the result is good to about 2^-104 of the value itself
 * (not of the terms that cancelled to make it).
 */
xd
rc__exp_to_xd(const double *e, int n)
{
	dd s = dd_d(0);
	double err = 0;
	int i;

	for (i = 0; i < n; i++) {
		s = dd_add(s, dd_d(e[i]));
		err += fabs(s.hi) * (4 * RC_U2);
	}
	return xd_dd(s, XD_UP(err + RC_SLACK(s.hi, n == 0, 0)));
}

int
rc__exp_sign(const double *e, int n)
{
	if (n <= 0)
		return 0;
	return e[n - 1] > 0 ? 1 : -1;
}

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
int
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
int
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
