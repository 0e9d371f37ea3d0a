/*
 * dd.h: the floating-point toolbox of libraycalc's kernels (not
 * installed; lib/internal.h includes it).
 *
 * Exponents and exact scaling by powers of two; double-double ("dd")
 * arithmetic from error-free transformations; and "xd" values: a dd with
 * a rigorous bound on its absolute error, carried through every
 * operation (running error analysis, as pbrt's EFloat/Interval but with
 * the tighter dd rounding).  The relative error constants of the dd
 * operations are those proved by Joldes, Muller and Popescu, "Tight and
 * rigorous error bounds for basic building blocks of double-word
 * arithmetic" (ACM TOMS 2017), rounded up.
 *
 * Everything is static inline so that each archive member carries only
 * what it uses and no primitive drags another in at link time.
 */
#ifndef RC_DD_H
#define RC_DD_H

#include <float.h>
#include <limits.h>
#include <math.h>
#include <stdint.h>
#include <string.h>

#define RC_U	0x1p-53			/* unit roundoff */
#define RC_U2	0x1p-106		/* u^2 */
/*
 * Absolute slack added to every product bound: an error term that
 * underflows below the subnormal range is lost, at most this much.  All
 * kernels scale their inputs so the quantities they bound are far larger.
 */
#define RC_TINY	0x1p-1020

/*
 * The slack a product p needs: none when |p| >= 2^-900 (then every
 * partial product and error term is a normal number, and the relative
 * bounds hold), none for an exact zero factor, RC_TINY otherwise.  A
 * blanket RC_TINY would be magnified by the kernels' later rescaling.
 */
#define RC_SLACK(p, za, zb) \
	(fabs(p) >= 0x1p-900 || (za) || (zb) ? 0.0 : RC_TINY)
#define XD_ZERO(a) ((a).hi == 0 && (a).lo == 0 && (a).e == 0)

/* frexp's exponent of a finite nonzero x: 2^(e-1) <= |x| < 2^e. */
static inline int
rc__expo_raw(double x)
{
	uint64_t b;
	int e;

	memcpy(&b, &x, sizeof b);
	e = (int)((b >> 52) & 0x7ff);
	if (e != 0)
		return e - 1022;
	(frexp)(x, &e);		/* subnormal; frexp sets no errno */
	return e;
}

/*
 * Scaling by powers of two is on every kernel's path, and libm's ldexp
 * and frexp are out-of-line calls that cost more than the arithmetic
 * they serve.  x * 2^k is the same correctly rounded result as
 * ldexp(x, k) whenever 2^k is itself a normal double; only beyond that
 * is the call needed.
 */
static inline double
rc__pow2(int k)		/* 2^k for -1022 <= k <= 1023 */
{
	uint64_t b = (uint64_t)(k + 1023) << 52;
	double p;

	memcpy(&p, &b, sizeof p);
	return p;
}

static inline double
rc__ldexp(double x, int k)
{
	int e;

	if (k >= -1022 && k <= 1023)
		return x * rc__pow2(k);
	/*
	 * Farther: bring x to [1, 2) exactly, then one multiplication (or
	 * two exact ones and a last, rounding one into the subnormals), so
	 * the result is rounded once, as ldexp's, and errno, which libm's
	 * ldexp may set on overflow, is never touched.
	 */
	if (x == 0 || !isfinite(x))
		return x;
	e = rc__expo_raw(x) - 1;	/* -1075 <= e <= 1023 */
	/* x to [1, 2) in two exact steps, each 2^s a normal double */
	x = x * rc__pow2(-e / 2) * rc__pow2(-e - (-e / 2));
	/* k + e without overflowing int: |e| <= 1075 */
	if (k > INT_MAX - 2048)
		k = INT_MAX - 2048;
	if (k < INT_MIN + 2048)
		k = INT_MIN + 2048;
	k += e;
	if (k > 1023)
		return x * rc__pow2(1023) * 2;		/* overflows to inf */
	if (k >= -1022)
		return x * rc__pow2(k);
	if (k < -1076)
		return x * 0;				/* signed zero */
	return x * rc__pow2(-1022) * rc__pow2(k + 1022);
}

/* The next double above |x| (x finite), without libm's errno. */
static inline double
rc__next_up(double x)
{
	uint64_t b;

	x = fabs(x);
	memcpy(&b, &x, sizeof b);
	b++;
	memcpy(&x, &b, sizeof x);
	return x;
}

/* frexp's exponent: 2^(e-1) <= |x| < 2^e; RC_EXP_ZERO for 0. */
#define RC_EXP_ZERO (INT_MIN / 4)

static inline int
rc__expo(double x)
{
	uint64_t b;
	int e;

	memcpy(&b, &x, sizeof b);
	e = (int)((b >> 52) & 0x7ff);
	if (e != 0 && e != 0x7ff)
		return e - 1022;
	if (x == 0)
		return RC_EXP_ZERO;
	(frexp)(x, &e);
	return e;
}

typedef struct dd {
	double hi, lo;
} dd;

/* A dd value v with |v - exact| <= e. */
typedef struct xd {
	double hi, lo, e;
} xd;

/* s + e == a + b exactly (Knuth). */
static inline dd
dd_two_sum(double a, double b)
{
	dd r;
	double bb;

	r.hi = a + b;
	bb = r.hi - a;
	r.lo = (a - (r.hi - bb)) + (b - bb);
	return r;
}

/* Requires |a| >= |b| or a == 0 (Dekker). */
static inline dd
dd_fast_two_sum(double a, double b)
{
	dd r;

	r.hi = a + b;
	r.lo = b - (r.hi - a);
	return r;
}

/*
 * p + e == a * b exactly, barring underflow.  With a hardware FMA the
 * compiler turns fma() into one instruction; without one, Dekker's split
 * avoids a slow library call (and needs |a|, |b| < 2^995, which the
 * kernels' scaling guarantees).  Both give the same, exact, answer.
 */
static inline dd
dd_two_prod(double a, double b)
{
	dd r;

	r.hi = a * b;
#if defined(__FMA__) || defined(__ARM_FEATURE_FMA)
	r.lo = fma(a, b, -r.hi);
#else
	{
		const double split = 134217729.0;	/* 2^27 + 1 */
		double ta = split * a, tb = split * b;
		double ah = ta - (ta - a), al = a - ah;
		double bh = tb - (tb - b), bl = b - bh;

		r.lo = ((ah * bh - r.hi) + ah * bl + al * bh) + al * bl;
	}
#endif
	return r;
}

/* (*hi, *lo) renormalized: the same exact sum, |lo| <= ulp(hi)/2. */
static inline void
rc__renorm(double *hi, double *lo)
{
	dd s = dd_two_sum(*hi, *lo);

	*hi = s.hi;
	*lo = s.lo;
}

static inline dd
dd_d(double a)
{
	dd r = { a, 0 };
	return r;
}

static inline dd
dd_neg(dd a)
{
	a.hi = -a.hi;
	a.lo = -a.lo;
	return a;
}

/* Accurate sum (JMP: relative error <= 3u^2 + 13u^3). */
static inline dd
dd_add(dd a, dd b)
{
	dd s = dd_two_sum(a.hi, b.hi), t = dd_two_sum(a.lo, b.lo);

	s.lo += t.hi;
	s = dd_fast_two_sum(s.hi, s.lo);
	s.lo += t.lo;
	return dd_fast_two_sum(s.hi, s.lo);
}

static inline dd
dd_sub(dd a, dd b)
{
	return dd_add(a, dd_neg(b));
}

/* dd times double (relative error <= 2u^2). */
static inline dd
dd_mul_d(dd a, double b)
{
	dd p = dd_two_prod(a.hi, b);

	p.lo += a.lo * b;
	return dd_fast_two_sum(p.hi, p.lo);
}

/* dd times dd (relative error <= 5u^2). */
static inline dd
dd_mul(dd a, dd b)
{
	dd p = dd_two_prod(a.hi, b.hi);

	p.lo += a.hi * b.lo + a.lo * b.hi;
	return dd_fast_two_sum(p.hi, p.lo);
}

/*
 * dd over dd: JMP's DWDivDW2, two divisions (relative error
 * <= 15u^2 + 56u^3).
 */
static inline dd
dd_div(dd a, dd b)
{
	double th = a.hi / b.hi, dh, dl;
	dd r = dd_mul_d(b, th);

	dh = a.hi - r.hi;
	dl = a.lo - r.lo;
	return dd_fast_two_sum(th, (dh + dl) / b.hi);
}

/*
 * dd over a double: one more division corrects the first quotient with
 * its exact remainder; the sum rounds to the correctly rounded quotient
 * but in a halfway case 2^-100 close (relative error <= 2^-102).
 */
static inline double
dd_div_d_round(dd a, double b)
{
	double q = a.hi / b;
	dd p = dd_two_prod(q, b);

	return q + (((a.hi - p.hi) - p.lo) + a.lo) / b;
}

/* Square root of a >= 0 (relative error <= 4u^2 after one Newton step). */
static inline dd
dd_sqrt(dd a)
{
	double s, c;
	dd p;

	if (a.hi <= 0)
		return dd_d(0);
	s = sqrt(a.hi);
	p = dd_two_prod(s, s);
	c = ((a.hi - p.hi) - p.lo + a.lo) / (2 * s);
	return dd_fast_two_sum(s, c);
}

/* Round a dd to the nearest double (hi is already that, bar ties). */
static inline double
dd_round(dd a)
{
	return a.hi + a.lo;
}

/*
 * a - b exactly, as a dd times 2^-h.  h = 1 halves first, which only a
 * value near the top of the range needs (the difference could overflow)
 * and which would cost a subnormal its last bit; see rc__big.
 */
static inline dd
dd_diff(double a, double b, int h)
{
	return h ? dd_two_sum(0.5 * a, -0.5 * b) : dd_two_sum(a, -b);
}

/* 1 when some |v[i]| >= 2^1022, so that differences must be halved. */
static inline int
rc__big(const double *v, int n)
{
	int i;

	for (i = 0; i < n; i++)
		if (fabs(v[i]) >= 0x1p1022)
			return 1;
	return 0;
}

/* ------------------------------------------------------------------ */
/* xd: dd with a running absolute error bound. */

/*
 * The bound itself is computed in double with round-to-nearest; every
 * update multiplies by (1 + 4u) so that its own rounding cannot make it
 * too small.
 */
#define XD_UP(x) ((x) * (1 + 4 * RC_U))

static inline xd
xd_d(double a)		/* an exact input */
{
	xd r = { a, 0, 0 };
	return r;
}

static inline xd
xd_dd(dd a, double e)
{
	xd r = { a.hi, a.lo, e };
	return r;
}

static inline dd
xd_v(xd a)
{
	dd r = { a.hi, a.lo };
	return r;
}

static inline double
xd_abs(xd a)		/* an upper bound on |value| */
{
	return fabs(a.hi) * (1 + 2 * RC_U);
}

static inline xd
xd_neg(xd a)
{
	a.hi = -a.hi;
	a.lo = -a.lo;
	return a;
}

static inline xd
xd_add(xd a, xd b)
{
	dd s = dd_add(xd_v(a), xd_v(b));

	return xd_dd(s, XD_UP(a.e + b.e + fabs(s.hi) * (4 * RC_U2)));
}

static inline xd
xd_sub(xd a, xd b)
{
	return xd_add(a, xd_neg(b));
}

static inline xd
xd_mul(xd a, xd b)
{
	dd p = dd_mul(xd_v(a), xd_v(b));

	return xd_dd(p, XD_UP(xd_abs(a) * b.e + xd_abs(b) * a.e + a.e * b.e +
	    fabs(p.hi) * (6 * RC_U2) + RC_SLACK(p.hi, XD_ZERO(a), XD_ZERO(b))));
}

static inline xd
xd_mul_d(xd a, double b)	/* b exact */
{
	dd p = dd_mul_d(xd_v(a), b);

	return xd_dd(p, XD_UP(fabs(b) * a.e + fabs(p.hi) * (3 * RC_U2) +
	    RC_SLACK(p.hi, XD_ZERO(a), b == 0)));
}

static inline xd
xd_sqr(xd a)
{
	return xd_mul(a, a);
}

/* Product of two exact doubles: exact as a dd (barring underflow). */
static inline xd
xd_prod(double a, double b)
{
	dd p = dd_two_prod(a, b);

	return xd_dd(p, RC_SLACK(p.hi, a == 0, b == 0));
}

/* a / b; the caller guarantees |b| > b.e (else the bound is infinite). */
static inline xd
xd_div(xd a, xd b)
{
	dd q = dd_div(xd_v(a), xd_v(b));
	double bl = fabs(b.hi) * (1 - 2 * RC_U) - b.e, e;

	if (bl <= 0)
		e = INFINITY;
	else
		e = (xd_abs(a) * b.e + xd_abs(b) * a.e) / (fabs(b.hi) * bl);
	return xd_dd(q, XD_UP(e + fabs(q.hi) * (16 * RC_U2) +
	    RC_SLACK(q.hi, XD_ZERO(a), 0)));
}

/*
 * sqrt(a).  When a is within its error of zero the true value may be 0,
 * and the bound is sqrt(a.e) (the sqrt of an uncertainty).
 */
static inline xd
xd_sqrt(xd a)
{
	dd s = dd_sqrt(xd_v(a));
	double lo = a.hi - a.e, e;

	if (lo > 0)
		e = a.e / (sqrt(lo) + fabs(s.hi) * (1 - 2 * RC_U));
	else
		e = sqrt(a.e + fabs(a.hi)) * (1 + 4 * RC_U);
	return xd_dd(s, XD_UP(e + fabs(s.hi) * (8 * RC_U2) +
	    RC_SLACK(s.hi, XD_ZERO(a), 0)));
}

/* Sign of a, or 0 if its error bound does not decide it. */
static inline int
xd_sign(xd a)
{
	if (a.hi > a.e)
		return 1;
	if (a.hi < -a.e)
		return -1;
	return 0;
}

/* Scale by 2^k exactly (barring under/overflow). */
static inline xd
xd_ldexp(xd a, int k)
{
	a.hi = rc__ldexp(a.hi, k);
	a.lo = rc__ldexp(a.lo, k);
	a.e = rc__ldexp(a.e, k);
	return a;
}

/*
 * Final rounding of a scaled xd to double: the value times 2^k, and its
 * bound.  Three parts: the dd's own bound; rounding hi + lo to 53 bits,
 * which moves it by exactly |lo| when the result is hi and by at most half
 * an ulp otherwise (so a dd that is exactly a double keeps its tiny
 * bound); and, when 2^k pushes the result into the subnormal range, the
 * second rounding there.
 */
static inline double
xd_to_double(xd a, int k, double *err)
{
	double v53 = dd_round(xd_v(a)), v = rc__ldexp(v53, k), r, e;

	if (err) {
		if (v53 == a.hi)
			r = fabs(a.lo) * (1 + 2 * RC_U);
		else
			r = 0.5 * (rc__next_up(v53) - fabs(v53));
		e = rc__ldexp(a.e + r, k);
		/* a subnormal result, or bound, was rounded once more */
		if (rc__ldexp(v, -k) != v53 || fabs(v) < DBL_MIN || e < 0x1p-1000)
			e += 0x1p-1074;
		*err = XD_UP(e);
	}
	return v;
}

/* ------------------------------------------------------------------ */
/* Exact dot products and determinants of doubles, as xd. */

static inline xd
xd_dot3(const double *a, const double *b)
{
	xd s = xd_prod(a[0], b[0]);

	s = xd_add(s, xd_prod(a[1], b[1]));
	return xd_add(s, xd_prod(a[2], b[2]));
}

#endif /* RC_DD_H */
