/*
 * test_verdict.c: every verdict of the default method (RC_METHOD_STABLE)
 * against exact arithmetic.
 *
 * The judge is tests/xv.c: its own integer arithmetic, none of lib/.
 * In order (IDs verdict-GROUP-N):
 *   xv-*      the bignum against identities and known values (TwoSum and
 *             TwoProduct of doubles, int64 products, binomials on numbers
 *             of thousands of bits, the conversion of 2^-1074, DBL_MAX, 0.1)
 *   oracle-*  the oracle on hand-derived cases (sphere hits 4 and 6, box
 *             hits 0.25 and 0.75, rays through a triangle's edge, ...)
 *   ref-*     the oracle against the __float128 reference of cli/ref.c
 *             on well-conditioned random cases (an independent second
 *             implementation; skipped without __float128)
 *   reg-*     named regression inputs, each a case that must agree
 *   PRIM-FAM  the sweep: RC_SWEEP_CASES cases (default 1000000) from the
 *             generator of tests/xvgen.c, fixed seed, every primitive,
 *             each kernel called with 5 need masks and checked by family
 *             (status, verdict, case, nhits, front, nearest, t, err, nan;
 *             barycentric: inside, sign).  A FAIL line gives the number
 *             of disagreeing checks and the first inputs as C
 *             initializers of xv_input (doubles in %a), the need mask,
 *             what the kernel said and what is exact.
 */
#include <float.h>
#include <math.h>
#include <stdint.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "raycalc.h"
#include "bz.h"
#include "check.h"
#include "ref.h"
#include "xv.h"
#include "xvgen.h"

static char buf[512];

/* ------------------------------------------------------------------ */
/* The bignum */

static xv_t
pow2(long k)
{
	return xv_shl(xv_i(1), k);
}

static int
eq(xv_t a, xv_t b)
{
	return xv_cmp(a, b) == 0;
}

/* a random double over the whole range, subnormals included */
static double
any_double(xvg *g)
{
	uint64_t b;
	double x;

	do {
		b = xvg_u64(g);
		memcpy(&x, &b, sizeof x);
	} while (!isfinite(x));
	return x;
}

/* a random double of exponent in [lo, hi] */
static double
exp_double(xvg *g, int lo, int hi)
{
	double m = 1 + (double)(xvg_u64(g) >> 12) * 0x1p-52;

	return (xvg_int(g, 0, 1) ? -1 : 1) * ldexp(m, (int)xvg_int(g, lo, hi));
}

/* a wide number: a sum of n random doubles of any exponent */
static xv_t
wide(xvg *g, int n)
{
	xv_t s = xv_i(0);

	while (n-- > 0)
		s = xv_add(s, xv_d(any_double(g)));
	return s;
}

static void
test_conversion(void)
{
	xv_pos m = xv_mark();
	int64_t v;

	CHECK("verdict-xv-1.1", "2^-1074 is 2^-1074 (one bit)",
	    eq(xv_d(0x1p-1074), pow2(-1074)) && xv_width(xv_d(0x1p-1074)) == 1);
	CHECK("verdict-xv-1.2", "DBL_MAX is (2^53 - 1) 2^971",
	    eq(xv_d(DBL_MAX), xv_mul(xv_i((INT64_C(1) << 53) - 1), pow2(971))));
	CHECK("verdict-xv-1.3", "DBL_MIN is 2^-1022; the largest subnormal is (2^52 - 1) 2^-1074",
	    eq(xv_d(DBL_MIN), pow2(-1022)) &&
	    eq(xv_d(0x0.fffffffffffffp-1022),
	    xv_mul(xv_i((INT64_C(1) << 52) - 1), pow2(-1074))));
	CHECK("verdict-xv-1.4", "0.1 is 0x1999999999999a 2^-56",
	    eq(xv_d(0.1), xv_mul(xv_i(INT64_C(0x1999999999999a)), pow2(-56))));
	CHECK("verdict-xv-1.5", "-0.0 and 0.0 are zero, 1.0 is one, -3 is -3",
	    xv_sgn(xv_d(-0.0)) == 0 && xv_sgn(xv_d(0.0)) == 0 &&
	    eq(xv_d(1.0), xv_i(1)) && eq(xv_d(-3.0), xv_i(-3)));
	CHECK("verdict-xv-1.6", "int64 round trip of -2^63 and 2^63 - 1",
	    xv_to_i64(xv_i(INT64_MIN), &v) && v == INT64_MIN &&
	    xv_to_i64(xv_i(INT64_MAX), &v) && v == INT64_MAX &&
	    !xv_to_i64(xv_d(0x1p64), &v) && !xv_to_i64(xv_d(0.5), &v));
	xv_release(m);
}

/* ------------------------------------------------------------------ */
/* lib/bz.c's rounding to double */

/*
 * The rounding as lib/bz.c did it up to 2026-12, a bit at a time (the
 * plain reading of round-to-nearest-even, kept here as a second opinion
 * on the word-at-a-time code that replaced it): the value and *err must
 * be the same bits.
 */
static unsigned
old_bit(const rc_bz *a, int i)
{
	return i >= 0 && i / RC_LIMB_BITS < a->n ?
	    (unsigned)(a->w[i / RC_LIMB_BITS] >> (i % RC_LIMB_BITS)) & 1 : 0;
}

static double
old_bz_to_double(const rc_bz *a, double *err)
{
	uint64_t m = 0;
	int bits, q, s, i, inexact = 0, LB = RC_LIMB_BITS;
	unsigned rnd = 0, sticky = 0;
	double v;

	if (a->n == 0) {
		*err = 0;
		return 0;
	}
	bits = LB * (a->n - 1);
	for (i = 0; i < LB && (a->w[a->n - 1] >> i) != 0; i++)
		;
	bits += i;
	q = LB * a->exp + bits - 53;
	if (q < -1074)
		q = -1074;
	s = q - LB * a->exp;
	if (s <= 0) {
		for (i = bits - 1; i >= 0; i--)
			m = (m << 1) | old_bit(a, i);
		v = ldexp((double)m, LB * a->exp);
	} else {
		for (i = bits - 1; i >= s; i--)
			m = (m << 1) | old_bit(a, i);
		rnd = old_bit(a, s - 1);
		for (i = 0; i < s - 1 && !sticky; i++)
			sticky = old_bit(a, i);
		inexact = rnd || sticky;
		if (rnd && (sticky || (m & 1)))
			m++;
		v = ldexp((double)m, q);
	}
	if (a->neg)
		v = -v;
	if (!isfinite(v))
		*err = INFINITY;
	else
		*err = inexact ? ldexp(1.0, q) : 0;
	return v;
}

static xv_t
xv_abs(xv_t a)
{
	return xv_sgn(a) < 0 ? xv_neg(a) : a;
}

/*
 * Is v the double nearest x (ties to even), and err a bound on the
 * error that is 0 exactly when there is none?  Decided in xv, from
 * first principles: no neighbour of v is nearer, and beyond the range
 * (|x| >= 2^1024 - 2^970, the midpoint past DBL_MAX) the answer is inf.
 */
static int
rounds_to(xv_t x, double v, double err)
{
	xv_t big = xv_sub(pow2(1024), pow2(970)), d0;
	double u[2];
	int i, c;

	if (isinf(v))
		return xv_cmp(xv_abs(x), big) >= 0 && (v > 0) == (xv_sgn(x) > 0) &&
		    isinf(err);
	if (xv_cmp(xv_abs(x), big) >= 0)
		return 0;
	d0 = xv_abs(xv_sub(x, xv_d(v)));
	u[0] = nextafter(v, INFINITY);
	u[1] = nextafter(v, -INFINITY);
	for (i = 0; i < 2; i++) {
		uint64_t b;

		if (!isfinite(u[i]))
			continue;
		c = xv_cmp(d0, xv_abs(xv_sub(x, xv_d(u[i]))));
		memcpy(&b, &v, sizeof b);
		if (c > 0 || (c == 0 && (b & 1)))
			return 0;
	}
	if ((xv_sgn(d0) == 0) != (err == 0))
		return 0;
	return xv_cmp(xv_d(err), d0) >= 0;
}

/*
 * rc__bz_to_double against the exact value (xv) and the old code, on
 * what the kernels round: sums of up to four products of one to three
 * doubles of every exponent (subnormals and 1e308 mixed, so that the
 * results run from 2^-3222 to past the overflow), and the hard cases of
 * rounding: v +- ulp/2 exactly (ties, both parities), and a tie nudged
 * by 2^-2148 either way (the sticky bit far below the round bit).
 */
static void
test_bz_round(xvg *g)
{
	int i, j, k, bad = 0, badold = 0, ties = 0, over = 0, sub = 0;

	for (i = 0; i < 60000; i++) {
		xv_pos mk = xv_mark();
		RC_BZ(z, 3);
		RC_BZ(t, 3);
		RC_BZ(p, 3);
		RC_BZ(q, 3);
		xv_t x = xv_i(0);
		double v, e, vo, eo;

		if (i % 3 != 2) {
			int terms = 1 + (int)xvg_int(g, 0, 3);

			for (j = 0; j < terms; j++) {
				int deg = 1 + (int)xvg_int(g, 0, 2);
				xv_t px;
				double f = i % 2 ? any_double(g) :
				    exp_double(g, -400, 300);

				rc__bz_set(&p, f);
				px = xv_d(f);
				for (k = 1; k < deg; k++) {
					f = i % 2 ? any_double(g) :
					    exp_double(g, -400, 300);
					rc__bz_mul_d(&q, &p, f);
					rc__bz_copy(&p, &q);
					px = xv_mul(px, xv_d(f));
				}
				rc__bz_add(&t, &z, &p);
				rc__bz_copy(&z, &t);
				x = xv_add(x, px);
			}
		} else {
			/* v + s ulp(v)/2 (+- 2^-2148 on every other one) */
			double w = any_double(g), ulp = nextafter(fabs(w),
			    INFINITY) - fabs(w), s = xvg_int(g, 0, 1) ? 0.5 : -0.5;

			if (!isfinite(ulp))
				ulp = 0x1p971;
			rc__bz_set(&p, w);
			rc__bz_add_prod(&z, &p, ulp, s);
			x = xv_add(xv_d(w), xv_mul(xv_d(ulp), xv_d(s)));
			if (i % 2) {
				double n = xvg_int(g, 0, 1) ? 0x1p-1074 :
				    -0x1p-1074;

				rc__bz_add_prod(&t, &z, n, 0x1p-1074);
				rc__bz_copy(&z, &t);
				x = xv_add(x, xv_mul(xv_d(n), xv_d(0x1p-1074)));
			} else
				ties++;
		}
		v = rc__bz_to_double(&z, &e);
		vo = old_bz_to_double(&z, &eo);
		if (memcmp(&v, &vo, sizeof v) != 0 || memcmp(&e, &eo,
		    sizeof e) != 0)
			badold++;
		if (!rounds_to(x, v, e))
			bad++;
		over += isinf(v) != 0;
		sub += v != 0 && fabs(v) < DBL_MIN;
		xv_release(mk);
	}
	snprintf(buf, sizeof buf, "%d of 60000 wrong (%d exact ties, %d "
	    "overflows, %d subnormal results)", bad, ties, over, sub);
	check_report(bad == 0 && ties > 0 && over > 0 && sub > 0,
	    "verdict-bz-1.1", "bz to double is the nearest double, ties to "
	    "even, with err >= |error| and 0 only when exact", buf);
	snprintf(buf, sizeof buf, "%d of 60000 differ", badold);
	check_report(badold == 0, "verdict-bz-1.2",
	    "the word-at-a-time rounding gives the bit-at-a-time one's value "
	    "and err", buf);
}

/* x*y (exactly, as an int64 when it fits) against the bignum */
static void
test_small(xvg *g)
{
	int i, bad = 0;

	for (i = 0; i < 100000; i++) {
		xv_pos m = xv_mark();
		int64_t a = (int32_t)xvg_u64(g), b = (int32_t)xvg_u64(g), v;
		xv_t p = xv_mul(xv_i(a), xv_i(b));

		if (!xv_to_i64(p, &v) || v != a * b ||
		    !eq(xv_add(xv_i(a), xv_i(b)), xv_i(a + b)) ||
		    !eq(xv_sub(xv_i(a), xv_i(b)), xv_i(a - b)) ||
		    xv_cmp(xv_i(a), xv_i(b)) != (a > b) - (a < b))
			bad++;
		xv_release(m);
	}
	snprintf(buf, sizeof buf, "%d of 100000 disagree", bad);
	check_report(bad == 0, "verdict-xv-2.1",
	    "32-bit products, sums, differences, comparisons agree with int64",
	    buf);
}

/*
 * Error-free transformations of doubles are exact identities: a + b =
 * s + e (TwoSum, any doubles), a b = p + e (p = a*b, e = fma(a, b, -p),
 * when the product neither overflows nor underflows).
 */
static void
test_eft(xvg *g)
{
	int i, bad_cmp = 0, bad_sum = 0, bad_prod = 0;

	for (i = 0; i < 100000; i++) {
		xv_pos m = xv_mark();
		double a = any_double(g), b = i % 2 ? any_double(g) :
		    exp_double(g, -1074, 1023), s, bv, av, e, p;

		if (xv_cmp(xv_d(a), xv_d(b)) != (a > b) - (a < b))
			bad_cmp++;
		s = a + b;
		if (isfinite(s)) {
			bv = s - a;
			av = s - bv;
			e = (a - av) + (b - bv);
			if (!eq(xv_add(xv_d(a), xv_d(b)), xv_add(xv_d(s), xv_d(e))))
				bad_sum++;
		}
		a = exp_double(g, -480, 500);
		b = exp_double(g, -480, 500);
		p = a * b;
		e = fma(a, b, -p);
		if (!eq(xv_mul(xv_d(a), xv_d(b)), xv_add(xv_d(p), xv_d(e))))
			bad_prod++;
		xv_release(m);
	}
	snprintf(buf, sizeof buf, "%d of 100000 disagree", bad_cmp);
	check_report(bad_cmp == 0, "verdict-xv-3.1",
	    "comparisons of random doubles (subnormals too) agree with <", buf);
	snprintf(buf, sizeof buf, "%d of 100000 disagree", bad_sum);
	check_report(bad_sum == 0, "verdict-xv-3.2",
	    "a + b = s + e (TwoSum) over the whole range", buf);
	snprintf(buf, sizeof buf, "%d of 100000 disagree", bad_prod);
	check_report(bad_prod == 0, "verdict-xv-3.3",
	    "a b = p + fma(a, b, -p) (TwoProduct)", buf);
}

/* Ring identities on numbers thousands of bits wide. */
static void
test_identities(xvg *g)
{
	int i, bad = 0;
	long widest = 0;

	for (i = 0; i < 2000; i++) {
		xv_pos m = xv_mark();
		xv_t a = wide(g, 4), b = wide(g, 4), c = wide(g, 3), a2, b2;
		long k = (long)xvg_int(g, -3000, 3000);

		if (xv_width(a) > widest)
			widest = xv_width(a);
		a2 = xv_mul(a, a);
		b2 = xv_mul(b, b);
		if (!eq(xv_mul(xv_add(a, b), xv_add(a, b)),
		    xv_add(xv_add(a2, xv_shl(xv_mul(a, b), 1)), b2)) ||
		    !eq(xv_mul(xv_sub(a, b), xv_add(a, b)), xv_sub(a2, b2)) ||
		    !eq(xv_mul(xv_mul(a, b), c), xv_mul(a, xv_mul(b, c))) ||
		    !eq(xv_mul(a, xv_add(b, c)),
		    xv_add(xv_mul(a, b), xv_mul(a, c))) ||
		    xv_sgn(xv_sub(a, a)) != 0 ||
		    !eq(xv_shl(xv_shl(a, k), -k), a) ||
		    !eq(xv_neg(xv_neg(b)), b) ||
		    (xv_sgn(a) != 0 && xv_cmp(xv_add(a, pow2(-5000)), a) <= 0))
			bad++;
		xv_release(m);
	}
	snprintf(buf, sizeof buf, "%d of 2000 disagree", bad);
	check_report(bad == 0, "verdict-xv-4.1",
	    "(a+b)^2, (a-b)(a+b), associativity, distributivity, shifts on wide numbers",
	    buf);
	snprintf(buf, sizeof buf, "widest operand %ld bits", widest);
	check_report(widest > 1900, "verdict-xv-4.2",
	    "the identities reached numbers of over 1900 bits", buf);
}

/* Products of 16 doubles at both ends of the range: ~34000 bits. */
static void
test_extremes(void)
{
	xv_pos m = xv_mark();
	xv_t big = xv_i(1), tiny = xv_i(1), sum, q = xv_i(1);
	int i;

	for (i = 0; i < 16; i++) {
		big = xv_mul(big, xv_d(DBL_MAX));
		tiny = xv_mul(tiny, xv_d(0x1p-1074));
		q = xv_mul(q, xv_i((INT64_C(1) << 53) - 1));
	}
	sum = xv_add(big, tiny);
	CHECK("verdict-xv-5.1", "DBL_MAX^16 is (2^53-1)^16 2^15536",
	    eq(big, xv_mul(q, pow2(971L * 16))));
	CHECK("verdict-xv-5.2", "(2^-1074)^16 is 2^-17184",
	    eq(tiny, pow2(-1074L * 16)));
	snprintf(buf, sizeof buf, "width %ld", xv_width(sum));
	check_report(xv_width(sum) == 16383 + 17184 + 1, "verdict-xv-5.3",
	    "DBL_MAX^16 + 2^-17184 is 33568 bits wide", buf);
	CHECK("verdict-xv-5.4", "(DBL_MAX^16 + tiny) - DBL_MAX^16 is tiny",
	    eq(xv_sub(sum, big), tiny) && xv_cmp(sum, big) > 0);
	xv_release(m);
}

static void
test_approx(xvg *g)
{
	int i, bad = 0;

	for (i = 0; i < 20000; i++) {
		xv_pos m = xv_mark();
		double x = any_double(g), y;
		long e;
		int fe;

		y = xv_approx(xv_d(x), &e);
		if (x == 0 ? y != 0 : (y != frexp(x, &fe) || e != fe))
			bad++;
		xv_release(m);
	}
	snprintf(buf, sizeof buf, "%d of 20000 disagree", bad);
	check_report(bad == 0, "verdict-xv-6.1",
	    "xv_approx of a double is its frexp", buf);
}

/* ------------------------------------------------------------------ */
/* The oracle on hand-derived cases */

static rc_ray
ray3(double ox, double oy, double oz, double dx, double dy, double dz)
{
	rc_ray r;

	r.o[0] = ox;
	r.o[1] = oy;
	r.o[2] = oz;
	r.d[0] = dx;
	r.d[1] = dy;
	r.d[2] = dz;
	r.dim = 3;
	r.tmin = 0;
	r.tmax = INFINITY;
	return r;
}

/* kase, the hits' exact values (NAN: not a double) and front flags */
static int
is_case(const xv_case *k, int kase, int n, double t0, int f0, double t1,
    int f1)
{
	double t[2] = { t0, t1 };
	int f[2] = { f0, f1 }, i;

	if (k->status != RC_OK || k->kase != kase || k->nhits != n)
		return 0;
	for (i = 0; i < n; i++) {
		if (!isnan(t[i]) && (xv_hit_cmp(k, i, t[i]) != 0 ||
		    xv_hit_round(k, i) != t[i] || !xv_hit_exact(k, i)))
			return 0;
		if (k->front[i] != f[i])
			return 0;
	}
	return 1;
}

static void
oracle_sphere(void)
{
	xv_pos m = xv_mark();
	rc_sphere s = { { 0, 0, 0 }, 1 };
	rc_ray r = ray3(0, 0, -5, 0, 0, 1);
	xv_case k;
	double want;

	/* A = 1, B = -5, C = 24: disc = 1, t = 5 -+ 1 */
	xv_sphere(&r, &s, &k);
	CHECK("verdict-oracle-1.1", "sphere o=0,0,-5 d=0,0,1 r=1: hits 4 and 6, both front",
	    is_case(&k, RC_CASE_TWO, 2, 4, 1, 6, 1) && k.verdict);
	r.o[0] = 1;		/* B = -5, C = 25: disc = 0, t = 5 */
	xv_sphere(&r, &s, &k);
	CHECK("verdict-oracle-1.2", "from x = 1 the ray is tangent at t = 5",
	    is_case(&k, RC_CASE_ONE, 1, 5, 1, 0, 0));
	r.o[0] = nextafter(1, 2);
	xv_sphere(&r, &s, &k);
	CHECK("verdict-oracle-1.3", "one ulp outside the tangent: no hit",
	    is_case(&k, RC_CASE_NONE, 0, 0, 0, 0, 0) && !k.verdict);
	r.o[0] = nextafter(1, 0);
	xv_sphere(&r, &s, &k);
	/* disc = 2^-52 - 2^-106: t = 5 -+ (just under 2^-26) */
	CHECK("verdict-oracle-1.4", "one ulp inside: two hits 5 -+ ~2^-26, not doubles",
	    is_case(&k, RC_CASE_TWO, 2, NAN, 1, NAN, 1) &&
	    xv_hit_in(&k, 0, 5 - 0x1p-26, 5 - 0x1p-27) &&
	    xv_hit_in(&k, 1, 5 + 0x1p-27, 5 + 0x1p-26));
	r = ray3(0, 0, 0, 0, 0, 1);	/* from the centre: -1 behind, 1 */
	xv_sphere(&r, &s, &k);
	CHECK("verdict-oracle-1.5", "from the centre: hits -1 (behind) and 1",
	    is_case(&k, RC_CASE_TWO, 2, -1, 0, 1, 1));
	/* o = (0.5, 0, -5): t = 5 -+ sqrt(0.75), irrational */
	r = ray3(0.5, 0, -5, 0, 0, 1);
	xv_sphere(&r, &s, &k);
	want = 5 - sqrt(0.75);
	CHECK("verdict-oracle-1.6", "t = 5 - sqrt(0.75) rounds as libm's sqrt gives it (within 1 ulp)",
	    k.nhits == 2 && fabs(xv_hit_round(&k, 0) - want) <= xv_ulp(want) &&
	    xv_hit_near(&k, 0, want, 1) && !xv_hit_near(&k, 0, want + 1e-9, 4));
	/* intervals: [4, 4] holds the hit 4; from just past 4 the hit is 6 */
	r = ray3(0, 0, -5, 0, 0, 1);
	r.tmin = r.tmax = 4;
	xv_sphere(&r, &s, &k);
	CHECK("verdict-oracle-1.7", "interval [4, 4]: the hit 4 is front, 6 is not",
	    is_case(&k, RC_CASE_TWO, 2, 4, 1, 6, 0) && k.verdict);
	xv_interval(&k, nextafter(4, 5), INFINITY);
	CHECK("verdict-oracle-1.8", "interval [4+ulp, inf): only 6",
	    k.front[0] == 0 && k.front[1] == 1 && k.verdict);
	xv_interval(&k, 7, INFINITY);
	CHECK("verdict-oracle-1.9", "interval [7, inf): no front hit",
	    !k.front[0] && !k.front[1] && !k.verdict);
	/* 2D: z is ignored */
	r = ray3(0, -5, 123, 0, 1, -7);
	r.dim = 2;
	s.c[2] = 1e300;
	xv_sphere(&r, &s, &k);
	CHECK("verdict-oracle-1.10", "circle o=0,-5 d=0,1 (z junk ignored): hits 4 and 6",
	    is_case(&k, RC_CASE_TWO, 2, 4, 1, 6, 1));
	xv_release(m);
}

static void
oracle_box(void)
{
	xv_pos m = xv_mark();
	rc_box b = { { 0, 0, 0 }, { 2, 2, 2 } }, u = { { 0, 0, 0 }, { 1, 1, 1 } };
	rc_ray r = ray3(3, 0.5, 1.5, -4, 0, 0);
	xv_case k;

	/* x slab: (2 - 3)/-4 = 0.25 to (0 - 3)/-4 = 0.75 */
	xv_box(&r, &b, &k);
	CHECK("verdict-oracle-2.1", "box o=3,0.5,1.5 d=-4,0,0 [0,2]^3: hits 0.25 and 0.75",
	    is_case(&k, RC_CASE_HIT, 2, 0.25, 1, 0.75, 1));
	r.o[1] = 3;		/* y slab empty: d_y = 0, o_y > max */
	xv_box(&r, &b, &k);
	CHECK("verdict-oracle-2.2", "outside the y slab with d_y = 0: miss",
	    is_case(&k, RC_CASE_MISS, 0, 0, 0, 0, 0));
	r.o[1] = 2;		/* on the face y = max: inclusive */
	xv_box(&r, &b, &k);
	CHECK("verdict-oracle-2.3", "along the face y = 2: hits 0.25 and 0.75",
	    is_case(&k, RC_CASE_HIT, 2, 0.25, 1, 0.75, 1));
	r = ray3(3, 0.5, 1.5, 4, 0, 0);
	xv_box(&r, &b, &k);
	CHECK("verdict-oracle-2.4", "pointing away: hits -0.75 and -0.25, behind",
	    is_case(&k, RC_CASE_BEHIND, 2, -0.75, 0, -0.25, 0));
	r = ray3(-1, -1, -1, 1, 1, 1);
	xv_box(&r, &u, &k);
	CHECK("verdict-oracle-2.5", "through two corners of [0,1]^3: hits 1 and 2",
	    is_case(&k, RC_CASE_HIT, 2, 1, 1, 2, 1));
	/* x = -1 + t in [0,1] for t in [1,2], y = t for t in [0,1] */
	r = ray3(-1, 0, 0.5, 1, 1, 0);
	xv_box(&r, &u, &k);
	CHECK("verdict-oracle-2.6", "through the edge x=0, y=1 only: one hit at t = 1",
	    is_case(&k, RC_CASE_HIT, 1, 1, 1, 0, 0));
	xv_release(m);
}

static void
oracle_plane_triangle(void)
{
	xv_pos m = xv_mark();
	rc_plane p = { { 0, 0, 1 }, 2, { 0, 0, 0 }, 0 };
	rc_triangle t = { { 0, 0, 0 }, { 4, 0, 0 }, { 0, 4, 0 } };
	rc_ray r = ray3(0, 0, -5, 0, 0, 1);
	xv_case k;

	xv_plane(&r, &p, &k);
	CHECK("verdict-oracle-3.1", "plane z = 2 from z = -5: t = 7",
	    is_case(&k, RC_CASE_ONE, 1, 7, 1, 0, 0));
	r = ray3(0, 0, -5, 1, 0, 0);
	xv_plane(&r, &p, &k);
	CHECK("verdict-oracle-3.2", "d.n = 0, off the plane: parallel",
	    is_case(&k, RC_CASE_PARALLEL, 0, 0, 0, 0, 0));
	r = ray3(0, 0, 2, 1, 0, 0);
	r.tmin = -3;
	xv_plane(&r, &p, &k);
	CHECK("verdict-oracle-3.3", "in the plane: contained, the hit at tmin = -3, front",
	    is_case(&k, RC_CASE_CONTAINED, 1, -3, 1, 0, 0) && k.verdict);
	p.has_point = 1;
	p.D = 12345;		/* not read */
	p.p[2] = 2;
	r = ray3(0, 0, -5, 0, 0, -1);
	xv_plane(&r, &p, &k);
	CHECK("verdict-oracle-3.4", "with a point: away from it, t = -7 behind",
	    is_case(&k, RC_CASE_ONE, 1, -7, 0, 0, 0) && !k.verdict);
	/* the triangle z = 0: (1,1,2) + t (1,1,-2) meets it at (2,2,0), t = 1,
	   on the edge BC (x + y = 4) */
	r = ray3(1, 1, 2, 1, 1, -2);
	xv_triangle(&r, &t, &k);
	CHECK("verdict-oracle-3.5", "triangle: through the edge BC at t = 1: inside",
	    is_case(&k, RC_CASE_INSIDE, 1, 1, 1, 0, 0));
	r = ray3(1, 1, 2, 2, 2, -2);	/* (3,3,0): x + y = 6 */
	xv_triangle(&r, &t, &k);
	CHECK("verdict-oracle-3.6", "past the edge: outside",
	    is_case(&k, RC_CASE_OUTSIDE, 0, 0, 0, 0, 0));
	r = ray3(0, 0, 5, 0, 0, -1);
	xv_triangle(&r, &t, &k);
	CHECK("verdict-oracle-3.7", "through the vertex A at t = 5: inside",
	    is_case(&k, RC_CASE_INSIDE, 1, 5, 1, 0, 0));
	r = ray3(1, 1, 0, 1, 0, 0);
	xv_triangle(&r, &t, &k);
	CHECK("verdict-oracle-3.8", "in the triangle's plane: parallel, no hit",
	    is_case(&k, RC_CASE_PARALLEL, 0, 0, 0, 0, 0));
	t.A[0] = 0;
	t.B[0] = 0;
	t.B[1] = 0;
	t.B[2] = 0;
	xv_triangle(&r, &t, &k);
	CHECK("verdict-oracle-3.9", "A = B: degenerate",
	    k.status == RC_EDEGENERATE);
	xv_release(m);
}

/*
 * The quad's oracle on cases derived by hand: Q = 0, u = (4,0,0),
 * v = (0,2,0) in z = 0 (n = u x v = (0,0,8)); a ray down from height 5
 * meets the plane at t = 5, at (x, y), alpha = x/4, beta = y/2.
 */
static void
oracle_quad(void)
{
	xv_pos m = xv_mark();
	rc_parallelogram q = { { 0, 0, 0 }, { 4, 0, 0 }, { 0, 2, 0 } };
	rc_ray r = ray3(1, 1, 5, 0, 0, -1);
	xv_case k;

	xv_quad(&r, &q, &k);
	CHECK("verdict-oracle-q.1", "quad: (1,1): alpha 1/4, beta 1/2, inside at t = 5",
	    is_case(&k, RC_CASE_INSIDE, 1, 5, 1, 0, 0) && k.verdict);
	r = ray3(5, 1, 5, 0, 0, -1);
	xv_quad(&r, &q, &k);
	CHECK("verdict-oracle-q.2", "(5,1): alpha 5/4 > 1, outside",
	    is_case(&k, RC_CASE_OUTSIDE, 0, 0, 0, 0, 0) && !k.verdict);
	r = ray3(4, 1, 5, 0, 0, -1);
	xv_quad(&r, &q, &k);
	CHECK("verdict-oracle-q.3", "(4,1): alpha = 1 exactly, the edge: inside",
	    is_case(&k, RC_CASE_INSIDE, 1, 5, 1, 0, 0));
	r = ray3(4, 2, 5, 0, 0, -1);
	xv_quad(&r, &q, &k);
	CHECK("verdict-oracle-q.4", "(4,2): the corner Q + u + v: inside",
	    is_case(&k, RC_CASE_INSIDE, 1, 5, 1, 0, 0));
	r = ray3(1, 1, -5, 0, 0, -1);
	xv_quad(&r, &q, &k);
	CHECK("verdict-oracle-q.5", "from below, going down: t = -5, behind",
	    is_case(&k, RC_CASE_INSIDE, 1, -5, 0, 0, 0) && !k.verdict);
	r = ray3(1, 1, 0, 1, 0, 0);
	xv_quad(&r, &q, &k);
	CHECK("verdict-oracle-q.6", "in the plane: parallel, no hit",
	    is_case(&k, RC_CASE_PARALLEL, 0, 0, 0, 0, 0));
	q.v[0] = 2;
	q.v[1] = 0;
	xv_quad(&r, &q, &k);
	CHECK("verdict-oracle-q.7", "v parallel to u: degenerate",
	    k.status == RC_EDEGENERATE);
	xv_release(m);
}

/*
 * Watertight: the quads (Q, u, v) and (Q + u, u2, v) share the edge
 * Q + u .. Q + u + v exactly (small integers, so Q + u is a double).
 * A line through the point p = Q + u + s v of the shared edge's
 * interior (s in (0, 1), a multiple of 1/256: exact) meets both closed
 * quads there, at t = 3: both must hit.  Nudged off p by a few 2^-50
 * (far less than the 1/256 from the edge's ends), it crosses the union
 * near the edge: with d.(u x v) and d.(u2 x v) of one sign (coplanar
 * neighbours, u2 = u, always; hinged ones, u2 out of the plane, when
 * the line crosses the fold from one side), the shared edge function
 * is E for one quad and -E for the other against the same sign, so one
 * of them must hit.  (Of opposite signs, a line passing outside the
 * fold truly misses both: not counted.)
 */
static void
quad_watertight(xvg *g)
{
	long n = 0, bad = 0, exact = 0, i;

	for (i = 0; i < 40000; i++) {
		rc_parallelogram a, b;
		rc_ray r;
		rc_result ra, rb;
		double s = (double)xvg_int(g, 1, 255) / 256, na = 0, nb = 0;
		int j, hinge = (int)(i % 2), nudge = i % 4 >= 2;

		for (j = 0; j < 3; j++) {
			a.Q[j] = (double)xvg_int(g, -8, 8);
			a.u[j] = (double)xvg_int(g, -8, 8);
			a.v[j] = (double)xvg_int(g, -8, 8);
		}
		for (j = 0; j < 3; j++) {
			b.Q[j] = a.Q[j] + a.u[j];
			b.v[j] = a.v[j];
			b.u[j] = hinge ? (double)xvg_int(g, -8, 8) : a.u[j];
			r.d[j] = (double)xvg_int(g, -8, 8);
			r.o[j] = b.Q[j] + s * b.v[j] - 3 * r.d[j];
		}
		if (nudge)
			r.o[xvg_int(g, 0, 2)] += (double)xvg_int(g, -3, 3) *
			    0x1p-50;
		r.dim = 3;
		r.tmin = 0;
		r.tmax = INFINITY;
		if (rc_ray_quad(&r, &a, RC_NEED_HIT, RC_METHOD_STABLE, &ra) !=
		    RC_OK || rc_ray_quad(&r, &b, RC_NEED_HIT, RC_METHOD_STABLE,
		    &rb) != RC_OK)
			continue;	/* degenerate, or d = 0 */
		/* d.(u x v) and d.(u2 x v): small integers, exact */
		for (j = 0; j < 3; j++) {
			int k = (j + 1) % 3, l = (j + 2) % 3;

			na += r.d[j] * (a.u[k] * a.v[l] - a.u[l] * a.v[k]);
			nb += r.d[j] * (b.u[k] * b.v[l] - b.u[l] * b.v[k]);
		}
		if (na == 0 || nb == 0)
			continue;	/* parallel to a plane */
		if (!nudge) {
			exact++;
			bad += !(ra.hit && rb.hit);
			continue;
		}
		if ((na > 0) != (nb > 0))
			continue;
		n++;
		bad += !ra.hit && !rb.hit;
	}
	snprintf(buf, sizeof buf, "%ld rays exactly through a shared edge, "
	    "%ld nudged off it; %ld lost", exact, n, bad);
	printf("# quad watertight: %s\n", buf);
	check_report(n > 5000 && exact > 5000 && bad == 0,
	    "verdict-quad-watertight", "two quads sharing an edge: a ray "
	    "through it hits both, one nudged off it hits one", buf);
}

/*
 * No NaN in the stable method's quad steps (raycalc.h: never NaN), on
 * the generator's cases at every scale and their intervals: every
 * double of steps.parallelogram after a call with RC_NEED_EVERYTHING.
 */
static void
quad_steps_nan(void)
{
	xvg g;
	long i, n = 0, bad = 0;

	xvg_seed(&g, 0x9a4d);
	for (i = 0; i < 20000; i++) {
		xv_pos m = xv_mark();
		xv_input in;
		rc_result r;
		const double *x = (const double *)&r.steps.parallelogram;
		size_t j, nd = offsetof(rc_parallelogram_steps, inside) /
		    sizeof(double);

		if (xvg_geometry(&g, RC_PRIM_QUAD, &in) == NULL) {
			xv_release(m);
			continue;
		}
		xv_release(m);
		if (rc_ray_quad(&in.ray, &in.u.quad, RC_NEED_EVERYTHING,
		    RC_METHOD_STABLE, &r) != RC_OK)
			continue;
		n++;
		for (j = 0; j < nd; j++)
			if (isnan(x[j])) {
				bad++;
				break;
			}
	}
	snprintf(buf, sizeof buf, "%ld of %ld calls with a NaN step", bad, n);
	check_report(n > 10000 && bad == 0, "verdict-quad-steps-nan",
	    "the stable quad's steps are never NaN", buf);
}

static void
oracle_cylinder(void)
{
	xv_pos m = xv_mark();
	rc_cylinder c = { { 0, 0, 0 }, { 0, 0, 1 }, 1, 0, 0 };
	rc_ray r = ray3(-5, 0, 0, 1, 0, 0);
	xv_case k;
	double want;

	xv_cylinder(&r, &c, &k);
	CHECK("verdict-oracle-4.1", "infinite cylinder from x = -5: hits 4 and 6",
	    is_case(&k, RC_CASE_TWO, 2, 4, 1, 6, 1));
	r.o[1] = 1;
	xv_cylinder(&r, &c, &k);
	CHECK("verdict-oracle-4.2", "tangent at t = 5",
	    is_case(&k, RC_CASE_ONE, 1, 5, 1, 0, 0));
	r = ray3(1, 0, 0, 0, 0, 3);
	r.tmin = -2;
	xv_cylinder(&r, &c, &k);
	CHECK("verdict-oracle-4.3", "parallel in the surface: one hit at tmin",
	    is_case(&k, RC_CASE_PARALLEL, 1, -2, 1, 0, 0));
	r.o[0] = 0.5;
	xv_cylinder(&r, &c, &k);
	CHECK("verdict-oracle-4.4", "parallel inside an infinite cylinder: no hit",
	    is_case(&k, RC_CASE_PARALLEL, 0, 0, 0, 0, 0));
	c.h = 2;
	r = ray3(0.5, 0, -5, 0, 0, 1);
	xv_cylinder(&r, &c, &k);
	CHECK("verdict-oracle-4.5", "parallel inside a finite one: the caps, 5 and 7",
	    is_case(&k, RC_CASE_PARALLEL, 2, 5, 1, 7, 1));
	r = ray3(0, 0, -1, 0.5, 0, 1);	/* cap z = 0 at t = 1, side at t = 2 */
	xv_cylinder(&r, &c, &k);
	CHECK("verdict-oracle-4.6", "in through the cap at t = 1, out through the side at t = 2",
	    is_case(&k, RC_CASE_TWO, 2, 1, 1, 2, 1));
	r = ray3(1, -1, 2, 0, 1, 0);	/* grazes the rim point (1, 0, 2) */
	xv_cylinder(&r, &c, &k);
	CHECK("verdict-oracle-4.7", "touching the rim only: one hit at t = 1",
	    is_case(&k, RC_CASE_ONE, 1, 1, 1, 0, 0));
	r.o[2] = nextafter(2, 3);
	xv_cylinder(&r, &c, &k);
	CHECK("verdict-oracle-4.8", "one ulp above the rim: no hit (the side still touches)",
	    is_case(&k, RC_CASE_ONE, 0, 0, 0, 0, 0));
	/* axis (1,1,0), |w| = sqrt 2: the far cap at (p.w) = h sqrt 2 */
	c.axis[0] = 1;
	c.axis[1] = 1;
	c.axis[2] = 0;
	c.h = 1;
	r = ray3(0, 0, 0, 1, 1, 0);
	xv_cylinder(&r, &c, &k);
	want = sqrt(0.5);
	CHECK("verdict-oracle-4.9", "along the axis (1,1,0), h = 1: caps at 0 and sqrt(1/2)",
	    k.kase == RC_CASE_PARALLEL && k.nhits == 2 &&
	    xv_hit_cmp(&k, 0, 0) == 0 && xv_hit_round(&k, 1) == want &&
	    !xv_hit_exact(&k, 1));
	/*
	 * The open tube x^2 + y^2 = 1, 0 <= z <= 2 (caps=no), by hand: the
	 * side roots of each ray, kept when their z lies in [0, 2].
	 */
	c = (rc_cylinder){ { 0, 0, 0 }, { 0, 0, 1 }, 1, 2, 1 };
	r = ray3(0.5, 0, -5, 0, 0, 1);
	xv_cylinder(&r, &c, &k);
	CHECK("verdict-oracle-4.10", "open: parallel inside (4.5's ray): no cap to hit",
	    is_case(&k, RC_CASE_PARALLEL, 0, 0, 0, 0, 0));
	r = ray3(0, 0, -1, 0.5, 0, 1);	/* x = t/2 = +-1 at t = -+2: z = -3, 1 */
	xv_cylinder(&r, &c, &k);
	CHECK("verdict-oracle-4.11", "open: 4.6's ray enters the open end, leaves the side at t = 2",
	    is_case(&k, RC_CASE_TWO, 1, 2, 1, 0, 0));
	r = ray3(1, 0, -5, 0, 0, 1);	/* in the wall from z = 0 to z = 2 */
	xv_cylinder(&r, &c, &k);
	CHECK("verdict-oracle-4.12", "open: a ray in the wall meets it from rim to rim, t = 5 and 7",
	    is_case(&k, RC_CASE_PARALLEL, 2, 5, 1, 7, 1));
	r = ray3(-5, 0, 1, 1, 0, 0);	/* x = -5 + t = -+1 at t = 4, 6; z = 1 */
	xv_cylinder(&r, &c, &k);
	CHECK("verdict-oracle-4.13", "open: across the tube at z = 1: the side at 4 and 6",
	    is_case(&k, RC_CASE_TWO, 2, 4, 1, 6, 1));
	r = ray3(-5, 0, 3, 1, 0, 0);
	xv_cylinder(&r, &c, &k);
	CHECK("verdict-oracle-4.14", "open: across above the tube (z = 3): no hit",
	    is_case(&k, RC_CASE_TWO, 0, 0, 0, 0, 0));
	xv_release(m);
}

static void
oracle_bary(void)
{
	xv_pos m = xv_mark();
	double A[3] = { 0, 0, 99 }, B[3] = { 4, 0, -1 }, C[3] = { 0, 4, 7 };
	double P[3] = { 1, 1, 0 };
	xv_bcase k;

	xv_barycentric(A, B, C, P, 2, &k);
	CHECK("verdict-oracle-5.1", "2D (1,1) in (0,0) (4,0) (0,4): all positive",
	    k.status == RC_OK && k.inside && k.sign[0] > 0 && k.sign[1] > 0 &&
	    k.sign[2] > 0);
	P[0] = P[1] = 2;
	xv_barycentric(A, B, C, P, 2, &k);
	CHECK("verdict-oracle-5.2", "(2,2) on the edge BC: lambda_A = 0, inside",
	    k.inside && k.sign[0] == 0 && k.sign[1] > 0 && k.sign[2] > 0);
	P[0] = P[1] = 3;
	xv_barycentric(A, B, C, P, 2, &k);
	CHECK("verdict-oracle-5.3", "(3,3): lambda_A < 0, outside",
	    !k.inside && k.sign[0] < 0);
	A[2] = B[2] = C[2] = 0;
	P[0] = 4;
	P[1] = 0;
	P[2] = 3;
	xv_barycentric(A, B, C, P, 3, &k);
	CHECK("verdict-oracle-5.4", "3D: above the vertex B: (0, 1, 0)",
	    k.inside && k.sign[0] == 0 && k.sign[1] > 0 && k.sign[2] == 0);
	xv_release(m);
}

/* ------------------------------------------------------------------ */
/* The __float128 reference, on well-conditioned random cases */

#if REF_HAVE_Q
/* a double in [-4, 4) with a full mantissa */
static double
r4(xvg *g)
{
	return (double)(int64_t)(xvg_u64(g) >> 1) * 0x1p-60 - 4;
}

static void
rv(xvg *g, double v[3])
{
	v[0] = r4(g);
	v[1] = r4(g);
	v[2] = r4(g);
}

/* kept: cases the reference could decide; bad: disagreements */
typedef struct tally {
	int kept, bad;
	char first[900];
} tally;

static void
tally_bad(tally *t, const xv_input *in, const char *why)
{
	if (t->bad++ == 0) {
		char s[700];

		xvc_format_input(s, sizeof s, in);
		snprintf(t->first, sizeof t->first, "%s: %s", why, s);
	}
}

static void
tally_report(const tally *t, const char *id, const char *what)
{
	snprintf(buf, sizeof buf, "%d of %d disagree; first %.400s", t->bad,
	    t->kept, t->first);
	check_report(t->bad == 0 && t->kept > 1000, id, what, buf);
}

/* the oracle's hits against reference t values (1 ulp: ref is 2^-60) */
static int
same_hits(const xv_case *k, int n, const double *t)
{
	int i;

	if (k->nhits != n)
		return 0;
	for (i = 0; i < n; i++)
		if (!xv_hit_near(k, i, t[i], 1))
			return 0;
	return 1;
}

static void
ref_compare(xvg *g)
{
	tally ts = { 0 }, tc = { 0 }, tf = { 0 }, tp = { 0 }, tb = { 0 },
	    tt = { 0 };
	int i;

	for (i = 0; i < 6000; i++) {
		xv_pos m = xv_mark();
		xv_input in;
		xv_case k;
		ref_quad q;
		ref_fcyl fc;
		ref_plane_r pr;
		ref_box_r br;
		ref_tri tr;

		memset(&in, 0, sizeof in);
		in.ray = ray3(r4(g), r4(g), r4(g), r4(g), r4(g), r4(g));
		/* sphere */
		in.prim = RC_PRIM_SPHERE;
		rv(g, in.u.sphere.c);
		in.u.sphere.r = fabs(r4(g)) + 0x1p-10;
		xv_eval(&in, &k);
		ref_sphere(in.ray.o, in.ray.d, in.u.sphere.c, in.u.sphere.r, &q);
		if (!q.ill_case && !q.ill_t) {
			ts.kept++;
			if ((q.n == 2) != (k.kase == RC_CASE_TWO) ||
			    (q.n == 0) != (k.kase == RC_CASE_NONE) ||
			    !same_hits(&k, q.n, q.t))
				tally_bad(&ts, &in, "sphere");
		}
		/* infinite and finite cylinder */
		in.prim = RC_PRIM_CYLINDER;
		rv(g, in.u.cyl.c);
		rv(g, in.u.cyl.axis);
		in.u.cyl.r = fabs(r4(g)) + 0x1p-10;
		in.u.cyl.h = 0;
		xv_eval(&in, &k);
		ref_cylinder(in.ray.o, in.ray.d, in.u.cyl.c, in.u.cyl.axis,
		    in.u.cyl.r, &q);
		if (!q.ill_case && !q.ill_t && !q.parallel) {
			tc.kept++;
			if ((q.n == 2) != (k.kase == RC_CASE_TWO) ||
			    !same_hits(&k, q.n, q.t))
				tally_bad(&tc, &in, "cylinder");
		}
		in.u.cyl.h = fabs(r4(g)) + 0x1p-10;
		xv_eval(&in, &k);
		ref_cylinder_finite(in.ray.o, in.ray.d, in.u.cyl.c,
		    in.u.cyl.axis, in.u.cyl.r, in.u.cyl.h, in.u.cyl.open, &fc);
		if (!fc.ill && fc.n <= 2) {
			tf.kept++;
			if (!same_hits(&k, fc.n, fc.t))
				tally_bad(&tf, &in, "finite cylinder");
		}
		/* plane p.n = D */
		in.prim = RC_PRIM_PLANE;
		rv(g, in.u.plane.n);
		in.u.plane.D = r4(g);
		in.u.plane.has_point = 0;
		xv_eval(&in, &k);
		ref_plane(in.ray.o, in.ray.d, in.u.plane.n, in.u.plane.D, &pr);
		if (!pr.ill) {
			tp.kept++;
			if (pr.kase != 1 || k.kase != RC_CASE_ONE ||
			    !same_hits(&k, 1, &pr.t))
				tally_bad(&tp, &in, "plane");
		}
		/* box */
		in.prim = RC_PRIM_BOX;
		rv(g, in.u.box.min);
		rv(g, in.u.box.max);
		{
			int j;

			for (j = 0; j < 3; j++)
				if (in.u.box.min[j] > in.u.box.max[j]) {
					double x = in.u.box.min[j];
					in.u.box.min[j] = in.u.box.max[j];
					in.u.box.max[j] = x;
				}
		}
		xv_eval(&in, &k);
		ref_box(in.ray.o, in.ray.d, in.u.box.min, in.u.box.max, &br);
		if (!br.ill) {
			double t[2];

			tb.kept++;
			t[0] = ref_todouble(br.tmin);
			t[1] = ref_todouble(br.tmax);
			if (br.kase != (k.kase == RC_CASE_HIT ? 0 :
			    k.kase == RC_CASE_MISS ? 1 : 2) ||
			    (br.kase != 1 && !same_hits(&k, 2, t)))
				tally_bad(&tb, &in, "box");
		}
		/* triangle */
		in.prim = RC_PRIM_TRIANGLE;
		rv(g, in.u.tri.A);
		rv(g, in.u.tri.B);
		rv(g, in.u.tri.C);
		xv_eval(&in, &k);
		ref_triangle(in.ray.o, in.ray.d, in.u.tri.A, in.u.tri.B,
		    in.u.tri.C, &tr);
		if (!tr.ill && !tr.parallel && k.status == RC_OK) {
			tt.kept++;
			if (tr.inside != (k.kase == RC_CASE_INSIDE) ||
			    (tr.inside && !same_hits(&k, 1, &tr.t)))
				tally_bad(&tt, &in, "triangle");
		}
		xv_release(m);
	}
	tally_report(&ts, "verdict-ref-1", "sphere: case and hits (1 ulp) agree with __float128");
	tally_report(&tc, "verdict-ref-2", "infinite cylinder: case and hits agree with __float128");
	tally_report(&tf, "verdict-ref-3", "finite cylinder: hits agree with __float128");
	tally_report(&tp, "verdict-ref-4", "plane: t agrees with __float128");
	tally_report(&tb, "verdict-ref-5", "box: case and hits agree with __float128");
	tally_report(&tt, "verdict-ref-6", "triangle: inside and t agree with __float128");
}
#endif

/* ------------------------------------------------------------------ */
/* Regressions: each input a case that must agree */

#define R3(x, y, z) { x, y, z }
#define RAY(o, d, dim, tmin, tmax) { o, d, dim, tmin, tmax }

static const struct reg {
	const char *name;
	xv_input in;
} regs[] = {
	/* the line passes ~9 units from a subnormal triangle */
	{ "triangle-subnormal-miss", { RC_PRIM_TRIANGLE,
	    RAY(R3(8, 4, -4), R3(-2, -1, -2), 3, 0, INFINITY),
	    .u.tri = { R3(8e-323, -1.6e-322, 3.16e-322),
	    R3(3.16e-322, 2.37e-322, -8e-323), R3(8e-323, 0, 3.16e-322) } } },
	/* a miss by 0.13e100 of a sphere of radius 1e100 (verdict only) */
	{ "sphere-1e100-miss", { RC_PRIM_SPHERE,
	    RAY(R3(-3e100, 0.8e100, 0.8e100), R3(1e100, 0, 0), 3, 0, INFINITY),
	    .u.sphere = { R3(0, 0, 0), 1e100 } } },
	{ "cylinder-1e100", { RC_PRIM_CYLINDER,
	    RAY(R3(0, 0, 0), R3(0, 1, 1e90), 3, 0, INFINITY),
	    .u.cyl = { R3(0, 1e20, 1e100), R3(0, 0, 1), 1, 1e20 } } },
	/* the exact lambda_1 is negative */
	{ "barycentric-2d-1e300", { RC_PRIM_BARYCENTRIC,
	    RAY(R3(0, 0, 0), R3(0, 0, 0), 0, 0, 0),
	    .u.bary = { R3(1e300, 1, 0), R3(1, 0, 0), R3(0, 1e-300, 0),
	    R3(0, 0, 0), 2 } } },
	/* the exact t ~ -4e-352 < 0: not a hit */
	{ "plane-2d-t-below-zero", { RC_PRIM_PLANE,
	    RAY(R3(1e-323, 3e-323, 0), R3(3.75e83, 8.4e83, 0), 2, 0, INFINITY),
	    .u.plane = { R3(7.7e-7, -3.5e-7, 0), 1.41e-278, R3(0, 0, 0), 0 } } },
	/* the box analogue: the exit t = -1e-323/1e300 rounds to -0 */
	{ "box-t-rounds-to-minus-0", { RC_PRIM_BOX,
	    RAY(R3(1e-323, 0, 0), R3(1e300, 0, 0), 3, 0, INFINITY),
	    .u.box = { R3(-1, -1, -1), R3(0, 1, 1) } } },
	{ "box-2d-t-rounds-to-minus-0", { RC_PRIM_BOX,
	    RAY(R3(1e-323, 0.5, 0), R3(1e300, 0, 0), 2, 0, INFINITY),
	    .u.box = { R3(-1, 0, 0), R3(0, 1, 0) } } },
	/* hits 4 and 6 against intervals at, just past and after them */
	{ "sphere-interval-4-4", { RC_PRIM_SPHERE,
	    RAY(R3(0, 0, -5), R3(0, 0, 1), 3, 4, 4),
	    .u.sphere = { R3(0, 0, 0), 1 } } },
	{ "sphere-interval-past-4", { RC_PRIM_SPHERE,
	    RAY(R3(0, 0, -5), R3(0, 0, 1), 3, 4.000000000000001, INFINITY),
	    .u.sphere = { R3(0, 0, 0), 1 } } },
	{ "sphere-interval-7", { RC_PRIM_SPHERE,
	    RAY(R3(0, 0, -5), R3(0, 0, 1), 3, 7, INFINITY),
	    .u.sphere = { R3(0, 0, 0), 1 } } },
	/* a subnormal quad u = (2^-1070, 0, 0), v = (0, 2^-1071, 0): the
	   line x = 2^-1070, y = 2^-1072 meets it at alpha = 1 (its edge),
	   beta = 1/2, t = 1 */
	{ "quad-subnormal-edge", { RC_PRIM_QUAD,
	    RAY(R3(0x1p-1070, 0x1p-1072, 1), R3(0, 0, -1), 3, 0, INFINITY),
	    .u.quad = { R3(0, 0, 0), R3(0x1p-1070, 0, 0),
	    R3(0, 0x1p-1071, 0) } } },
	/* Q = (2^1000, 2^1000, 5), u = (2^1000, 0, 0), v = (0, 2^1000, 0):
	   the corner Q + u + v = (2^1001, 2^1001, 5), reached at t = 5 */
	{ "quad-1e301-corner", { RC_PRIM_QUAD,
	    RAY(R3(0x1p1001, 0x1p1001, 0), R3(0, 0, 1), 3, 0, INFINITY),
	    .u.quad = { R3(0x1p1000, 0x1p1000, 5), R3(0x1p1000, 0, 0),
	    R3(0, 0x1p1000, 0) } } },
	/* the same, x one ulp past the corner: alpha = 1 + 2^-52, outside */
	{ "quad-1e301-past-corner", { RC_PRIM_QUAD,
	    RAY(R3(0x1.0000000000001p1001, 0x1p1001, 0), R3(0, 0, 1), 3, 0,
	    INFINITY),
	    .u.quad = { R3(0x1p1000, 0x1p1000, 5), R3(0x1p1000, 0, 0),
	    R3(0, 0x1p1000, 0) } } },
	/* bad input: a NaN edge (RC_ENONFINITE), a 2D ray (RC_EDIM), a
	   zero edge (RC_EDEGENERATE); the oracle's status against the
	   kernel's, every need mask */
	{ "quad-nan-edge", { RC_PRIM_QUAD,
	    RAY(R3(0, 0, 5), R3(0, 0, -1), 3, 0, INFINITY),
	    .u.quad = { R3(0, 0, 0), R3(NAN, 0, 0), R3(0, 1, 0) } } },
	{ "quad-2d", { RC_PRIM_QUAD,
	    RAY(R3(0, 0, 0), R3(0, 1, 0), 2, 0, INFINITY),
	    .u.quad = { R3(0, 0, 0), R3(1, 0, 0), R3(0, 1, 0) } } },
	{ "quad-zero-edge", { RC_PRIM_QUAD,
	    RAY(R3(0, 0, 5), R3(0, 0, -1), 3, 0, INFINITY),
	    .u.quad = { R3(0, 0, 0), R3(0, 0, 0), R3(0, 1, 0) } } },
	/* d = u + v lies in the plane z = 5: parallel, no hit */
	{ "quad-in-plane", { RC_PRIM_QUAD,
	    RAY(R3(0, 0, 5), R3(0x1p1000, 0x1p1000, 0), 3, 0, INFINITY),
	    .u.quad = { R3(0x1p1000, 0x1p1000, 5), R3(0x1p1000, 0, 0),
	    R3(0, 0x1p1000, 0) } } },
	/* found by the disk's reshuffled sweep: near DBL_MAX, (o - c) + t d
	   and its dot with the axis overflowed into a NaN normal */
	{ "cylinder-normal-near-dbl-max", { RC_PRIM_CYLINDER,
	    RAY(R3(-0x1.2p+1022, -0x1.2000000000012p+1021, -0x1.2p+1022),
	    R3(0x1p+1016, 0x1.cp+1017, 0x1p+1018), 3, 0, 0),
	    .u.cyl = { R3(0, 0, 0), R3(-0x1p+1021, -0x1p+1020, -0x1p+1021),
	    0x1.ep+1022, 0, 0 } } },
	/* a cap's t rounds to DBL_MAX but lies beyond it: beyond the double
	   range, as the other end that rounds to an infinity (it was kept
	   as a hit of the line) */
	/* found by fuzz_verdict: d tiny, so the quad's one hit lies beyond
	   DBL_MAX; the verdict-only path counted it (tmax = inf taken as no
	   bound at all), the full path, rightly, not */
	{ "quad-t-beyond-dbl-max", { RC_PRIM_QUAD,
	    RAY(R3(0x1.2p+87, -0x1.b8p+88, -0x1.58p+89),
	    R3(-0x1p-941, -0x1p-943, -0x1p-943), 3, 0, INFINITY),
	    .u.quad = { R3(0x1p+86, -0x1.cp+88, -0x1.2p+89),
	    R3(0x1.cp+88, 0x1.4p+88, 0), R3(-0x1p+87, -0x1p+87, -0x1p+87) } } },
	{ "cylinder-end-rounds-to-dbl-max", { RC_PRIM_CYLINDER,
	    RAY(R3(0, -0x1.2p+878, -0x1.2p+877),
	    R3(0, 0x1.2p-146, 0x1.1ffffffffffffp-147), 3, DBL_MAX, DBL_MAX),
	    .u.cyl = { R3(0, 0, 0), R3(8, 8, -4), 0x1.4dp+881, 0x1.38p+878,
	    0 } } },
	/* found by fuzz_verdict, 3D: N_y = -AB_x AC_z underflows to 0
	   while the cross component it multiplies is ~2^948 (P_x), so the
	   fast path's bound missed 2^-126 and certified lambda2 =
	   +1.7e-184; exactly (Python fractions) lambda1 = -6.59e11,
	   lambda2 = -4.66e-37, lambda3 = +6.59e11 */
	{ "barycentric-3d-underflowed-normal", { RC_PRIM_BARYCENTRIC,
	    RAY(R3(0, 0, 0), R3(0, 0, 0), 0, 0, 0),
	    .u.bary = { R3(0x0.00000000001p-1022, 0, 0),
	    R3(0, 0x1.000000000401p+1, 0), R3(0x0.0000000004p-1022,
	    0x0.0000000004p-1022, -0x1.02518ca020072p-76),
	    R3(0x1.3d6de2c136d1dp+947, 0x1.b1f723f1ed92ep-611,
	    -0x1.c49d294441771p-556), 3 } } },
	/* found by fuzz_verdict: both hits' t d lie beyond the double
	   range (t ~ 2^62, d ~ 2^969), so the points are infinite, and the
	   normal, formed at a fixed 2^-8, came out NaN and 0.  The
	   origin is inside (c' = |f_perp|^2 - r^2 < 0 in Python's
	   fractions), so the two roots, -6.58e18 and 1.10e19, have
	   opposite signs */
	{ "cylinder-points-beyond-range", { RC_PRIM_CYLINDER,
	    RAY(R3(0x1p+991, 0x1p+989, -0x1.cp+990),
	    R3(0x1p+969, 0x1p+969, -0x1p+968), 3, 0, INFINITY),
	    .u.cyl = { R3(0, 0, 0), R3(0x1.0000000000f22p+2, 0x1p+2, -0x1p+1),
	    0x1.8p+991, 0, 0 } } },
	/* found by fuzz_verdict: a tiny sphere (r ~ 2^-351) near its
	   tangent, where certify's bound term (|rho| + erho) eden underflowed
	   (2^-1129) and vanished: t came out 869 ulp off, certified.  Roots,
	   from Python's exact coefficients and an 80-digit square root:
	   0x1.7ffff6ff5348fp-329 and 0x1.80000900af3f8p-329, both ahead
	   (C > 0: the origin is outside) */
	{ "sphere-tiny-near-tangent", { RC_PRIM_SPHERE,
	    RAY(R3(0x1.a4p-347, 0x1.e94f8p-342, -0x1.c82d6fffff8dfp-341),
	    R3(-0x1.26p-18, 0x1.cep-17, -0x1.5p-19), 3, 0, INFINITY),
	    .u.sphere = { R3(0, 0x1.0a79cp-341, -0x1.cbc97p-341),
	    0x1.f8p-351 } } },
	/* found by fuzz_verdict: d ~ 2^-1016, both roots behind and beyond
	   -DBL_MAX (Python's fractions: the vertex -B/A < -DBL_MAX and
	   q(-DBL_MAX) > 0); one rounded to -inf and was dropped, the other
	   to -DBL_MAX and was listed */
	{ "sphere-roots-beyond-dbl-max", { RC_PRIM_SPHERE,
	    RAY(R3(-0x1.08p+9, -0x1.6bp+9, -0x1.08p+10), R3(-0x1.6p-1016,
	    -0x1.e4p-1016, -0x1.6000000000001p-1015), 3, 0, INFINITY),
	    .u.sphere = { R3(0, 0, 0), 0x1.cep+8 } } },
	/* t = DBL_MAX + 1 exactly, which rounds to DBL_MAX: beyond the
	   double range, so no hit of the line (it was listed, not front,
	   without RC_FLAG_OVERFLOW); for the sphere and the cylinder the
	   other root, DBL_MAX - 1, is in range and ahead */
	{ "plane-t-past-dbl-max", { RC_PRIM_PLANE,
	    RAY(R3(-1, 0, 0), R3(1, 0, 0), 3, 0, INFINITY),
	    .u.plane = { R3(1, 0, 0), DBL_MAX, R3(0, 0, 0), 0 } } },
	{ "box-t-past-dbl-max", { RC_PRIM_BOX,
	    RAY(R3(-1, 0, 0), R3(1, 0, 0), 3, 0, INFINITY),
	    .u.box = { R3(DBL_MAX, -1, -1), R3(DBL_MAX, 1, 1) } } },
	{ "triangle-t-past-dbl-max", { RC_PRIM_TRIANGLE,
	    RAY(R3(-1, 0, 0), R3(1, 0, 0), 3, 0, INFINITY),
	    .u.tri = { R3(DBL_MAX, -1, -1), R3(DBL_MAX, 1, -1),
	    R3(DBL_MAX, 0, 1) } } },
	{ "quad-t-past-dbl-max", { RC_PRIM_QUAD,
	    RAY(R3(-1, 0, 0), R3(1, 0, 0), 3, 0, INFINITY),
	    .u.quad = { R3(DBL_MAX, -1, -1), R3(0, 2, 0), R3(0, 0, 2) } } },
	{ "disk-t-past-dbl-max", { RC_PRIM_DISK,
	    RAY(R3(-1, 0, 0), R3(1, 0, 0), 3, 0, INFINITY),
	    .u.disk = { R3(DBL_MAX, 0, 0), R3(1, 0, 0), 1 } } },
	{ "sphere-root-past-dbl-max", { RC_PRIM_SPHERE,
	    RAY(R3(0, 0, 0), R3(1, 0, 0), 3, 0, INFINITY),
	    .u.sphere = { R3(DBL_MAX, 0, 0), 1 } } },
	{ "cylinder-root-past-dbl-max", { RC_PRIM_CYLINDER,
	    RAY(R3(0, 0, 0), R3(1, 0, 0), 3, 0, INFINITY),
	    .u.cyl = { R3(DBL_MAX, 0, 0), R3(0, 1, 0), 1, 0, 0 } } },
};

/* what the brief says of each regression input, derived by hand */
static int
reg_expect(int i, const xv_case *k, const xv_bcase *bk)
{
	switch (i) {
	case 0:
		return k->kase == RC_CASE_OUTSIDE && !k->verdict;
	case 1:
		return k->kase == RC_CASE_NONE && !k->verdict;
	case 2:		/* side roots 1e20 -+ 1, the slab near t = 1e10 */
		return k->kase == RC_CASE_TWO && k->nhits == 0;
	case 3:
		return bk->sign[0] < 0 && !bk->inside;
	case 4:
		return k->kase == RC_CASE_ONE && xv_hit_cmp(k, 0, 0) < 0 &&
		    xv_hit_cmp(k, 0, -0x1p-1074) > 0 && !k->verdict;
	case 5:
	case 6:
		return k->nhits == 2 && xv_hit_cmp(k, 1, 0) < 0 &&
		    k->kase == RC_CASE_BEHIND && !k->verdict;
	case 7:
		return k->verdict && k->front[0] && !k->front[1];
	case 8:
		return k->verdict && !k->front[0] && k->front[1];
	case 10:
		return k->kase == RC_CASE_INSIDE && k->verdict &&
		    xv_hit_cmp(k, 0, 1) == 0;
	case 11:
		return k->kase == RC_CASE_INSIDE && k->verdict &&
		    xv_hit_cmp(k, 0, 5) == 0;
	case 12:
		return k->kase == RC_CASE_OUTSIDE && !k->verdict;
	case 13:
		return k->status == RC_ENONFINITE;
	case 14:
		return k->status == RC_EDIM;
	case 15:
		return k->status == RC_EDEGENERATE;
	case 16:
		return k->kase == RC_CASE_PARALLEL && !k->verdict;
	case 18:	/* one hit of the line, |t| beyond DBL_MAX */
		return k->kase == RC_CASE_INSIDE && k->nhits == 1 &&
		    xv_hit_over(k, 0);
	case 21:	/* two hits of the line, the first behind */
		return k->kase == RC_CASE_TWO && k->nhits == 2 &&
		    xv_hit_cmp(k, 0, 0) < 0 && xv_hit_cmp(k, 1, 0) > 0 &&
		    k->verdict;
	case 22:	/* two roots, both ahead, the first as Python has it */
		return k->kase == RC_CASE_TWO && k->nhits == 2 &&
		    xv_hit_cmp(k, 0, 0) > 0 && k->verdict &&
		    xv_hit_round(k, 0) == 0x1.7ffff6ff5348fp-329 &&
		    xv_hit_round(k, 1) == 0x1.80000900af3f8p-329;
	case 23:	/* two roots, both behind and beyond the range */
		return k->kase == RC_CASE_TWO && k->nhits == 2 &&
		    xv_hit_over(k, 0) && xv_hit_over(k, 1) &&
		    xv_hit_cmp(k, 1, 0) < 0 && !k->verdict;
	case 24:	/* plane, box, triangle, quad, disk: one t, past DBL_MAX
			   (the oracle's verdict counts it; the kernel's must
			   not, which check_one tests) */
	case 25:
	case 26:
	case 27:
	case 28:
		return k->nhits >= 1 && xv_hit_over(k, 0) &&
		    xv_hit_cmp(k, 0, DBL_MAX) > 0;
	case 29:	/* DBL_MAX - 1 ahead, DBL_MAX + 1 beyond */
	case 30:
		return k->kase == RC_CASE_TWO && k->nhits == 2 &&
		    !xv_hit_over(k, 0) && xv_hit_over(k, 1) &&
		    xv_hit_cmp(k, 0, DBL_MAX) < 0 && k->verdict;
	case 20:	/* the signs Python's fractions give */
		return bk->sign[0] < 0 && bk->sign[1] < 0 && bk->sign[2] > 0 &&
		    !bk->inside;
	default:
		return !k->verdict;
	}
}

static xvc_stats st;

/* The kept disagreements of family f as "#  " lines. */
static void
print_kept(const xvc_stats *s, int p, int f, const char *label)
{
	int c, i;

	for (c = 0; c < 2; c++)
		for (i = 0; i < s->kept[p][f][c]; i++) {
			const char *t = s->text[p][f][c][i], *nl;

			printf("#  %s", label);
			for (; (nl = strchr(t, '\n')) != NULL; t = nl + 1)
				printf("%.*s\n#  ", (int)(nl - t), t);
			printf("%s\n", t);
		}
}

static void
report_fails(const xvc_stats *s, const char *id, const char *what, int p,
    long ncalls)
{
	int f;
	long n = 0;

	for (f = 0; f < XVC_NFAM; f++)
		n += s->fails[p][f];
	snprintf(buf, sizeof buf, "%ld of %ld checks disagree", n, ncalls);
	check_report(n == 0, id, what, buf);
	for (f = 0; f < XVC_NFAM; f++) {
		char label[32];

		snprintf(label, sizeof label, "%s: ", xvc_fam_id(f));
		print_kept(s, p, f, label);
	}
}

/*
 * The fast paths' rescue by powers of two (sphere.c's sphere_rescue and
 * its like in the other kernels): the sweep's constructions, scaled by
 * 2^kp (every position: the ray's origin, centres, vertices, corners,
 * edges, radii, heights, the plane's point and D) and 2^kd (the ray's
 * direction), with kp of +-500 or +-900 and kd of 0 or +-400, far
 * outside the filters' range.  Each scaled input is checked against
 * the oracle as the sweep checks, under an interval chosen around its
 * exact hits.  And the rescue's point: of the inputs the fast path
 * certifies as they are (no RC_FLAG_FALLBACK for need t), the share it
 * still certifies scaled, which before the rescue was 0 for every
 * scaled input (the range test turned them all away).
 */
static xvc_stats st_scaled;

/* x 2^k into *y when that is exact (0, or a normal result); else 0 */
static int
scale_ok(double x, int k, double *y)
{
	*y = ldexp(x, k);
	return x == 0 || (isfinite(*y) && fabs(*y) >= DBL_MIN &&
	    ldexp(*y, -k) == x);
}

static int
scale_vec(double *v, int n, int k)
{
	int i, ok = 1;

	for (i = 0; i < n; i++)
		ok &= scale_ok(v[i], k, &v[i]);
	return ok;
}

static int
scale_input(xv_input *in, int kp, int kd)
{
	int ok = scale_vec(in->ray.o, 3, kp) & scale_vec(in->ray.d, 3, kd);

	switch (in->prim) {
	case RC_PRIM_SPHERE:
		return ok & scale_vec(in->u.sphere.c, 3, kp) &
		    scale_vec(&in->u.sphere.r, 1, kp);
	case RC_PRIM_PLANE:
		return ok & scale_vec(in->u.plane.p, 3, kp) &
		    scale_vec(&in->u.plane.D, 1, kp);
	case RC_PRIM_TRIANGLE:
		return ok & scale_vec(in->u.tri.A, 3, kp) &
		    scale_vec(in->u.tri.B, 3, kp) &
		    scale_vec(in->u.tri.C, 3, kp);
	case RC_PRIM_CYLINDER:
		return ok & scale_vec(in->u.cyl.c, 3, kp) &
		    scale_vec(&in->u.cyl.r, 1, kp) &
		    scale_vec(&in->u.cyl.h, 1, kp);
	case RC_PRIM_DISK:
		return ok & scale_vec(in->u.disk.c, 3, kp) &
		    scale_vec(&in->u.disk.r, 1, kp);
	default:
		assert(in->prim == RC_PRIM_QUAD);
		return ok & scale_vec(in->u.quad.Q, 3, kp) &
		    scale_vec(in->u.quad.u, 3, kp) &
		    scale_vec(in->u.quad.v, 3, kp);
	}
}

/*
 * Whether the fast path certifies in's answer for need t (no
 * RC_FLAG_FALLBACK), and in *t the t that must be a normal double once
 * scaled for the fast path to give it: the nearest front hit's, 0 on a
 * miss; for a disk that misses, its plane's t (the disk's kernel finds
 * the plane's hit first, whether or not the rim then keeps it).
 */
static int
fast_certified(const xv_input *in, double *t)
{
	rc_result r;
	int status = xvc_call(in, RC_NEED_T, &r);

	*t = status == RC_OK && r.hit ? r.hits[r.nearest].t : 0;
	if (in->prim == RC_PRIM_DISK && status == RC_OK && !r.hit) {
		rc_plane pl;
		rc_result q;

		memcpy(pl.n, in->u.disk.n, sizeof pl.n);
		memcpy(pl.p, in->u.disk.c, sizeof pl.p);
		pl.D = 0;
		pl.has_point = 1;
		if (rc_ray_plane(&in->ray, &pl, RC_NEED_T | RC_NEED_ALL,
		    RC_METHOD_STABLE, &q) == RC_OK && q.nhits > 0)
			*t = q.hits[0].t;
	}
	return status == RC_OK && !(r.flags & RC_FLAG_FALLBACK);
}

static void
test_rescue(xvg *g)
{
	static const int prims[] = { RC_PRIM_SPHERE, RC_PRIM_PLANE,
		RC_PRIM_TRIANGLE, RC_PRIM_CYLINDER, RC_PRIM_DISK, RC_PRIM_QUAD };
	static const int kps[] = { -900, -500, 500, 900 }, kds[] = { -400, 0,
		400 };
	size_t j;

	xvc_init(&st_scaled, 0);
	for (j = 0; j < sizeof prims / sizeof prims[0]; j++) {
		int p = prims[j], i;
		long cases = 0, cert = 0, kept = 0;
		char id[64], what[160];

		for (i = 0; i < 6000; i++) {
			xv_pos m = xv_mark();
			xv_input in, sc;
			const char *name;
			xv_case k;
			int kp = kps[xvg_int(g, 0, 3)], kd = kds[xvg_int(g, 0, 2)];

			while ((name = xvg_geometry(g, p, &in)) == NULL)
				;
			sc = in;
			if (scale_input(&sc, kp, kd)) {
				double t0, t1, ts;
				int c0 = fast_certified(&in, &t0);

				/*
				 * Counted where the scaled exercise's t is a
				 * normal double (else no fast path can give
				 * it: 2^45 2^-1300 is below the subnormals)
				 */
				ts = ldexp(t0, kp - kd);
				if (c0 && (t0 == 0 || (fabs(ts) >= DBL_MIN &&
				    fabs(ts) <= DBL_MAX))) {
					cert++;
					kept += fast_certified(&sc, &t1);
				}
				xv_eval(&sc, &k);
				xvg_interval(g, &sc, &k);
				xvc_check(&st_scaled, &sc, &k, name);
				cases++;
			}
			xv_release(m);
		}
		snprintf(id, sizeof id, "verdict-rescue-%s.1", xvc_prim_name(p));
		snprintf(what, sizeof what, "%ld sweep inputs scaled by 2^+-500, "
		    "2^+-900 (d by 1, 2^+-400) agree with the oracle, every "
		    "need mask", cases);
		report_fails(&st_scaled, id, what, p, cases);
		snprintf(id, sizeof id, "verdict-rescue-%s.2", xvc_prim_name(p));
		snprintf(buf, sizeof buf, "%ld of the %ld inputs certified as "
		    "they are (whose scaled t is a normal double)", kept, cert);
		check_report(cert > 500 && kept >= cert * 95 / 100, id,
		    "the fast path still certifies 95% of them scaled", buf);
	}
}

static void
test_regressions(void)
{
	size_t i;

	for (i = 0; i < sizeof regs / sizeof regs[0]; i++) {
		xv_pos m = xv_mark();
		const xv_input *in = &regs[i].in;
		xv_case k;
		xv_bcase bk;
		long calls = 0;
		int f;
		char id[64], what[160];

		memset(&k, 0, sizeof k);
		memset(&bk, 0, sizeof bk);
		xvc_init(&st, 0);
		if (in->prim == RC_PRIM_BARYCENTRIC) {
			xv_barycentric(in->u.bary.A, in->u.bary.B, in->u.bary.C,
			    in->u.bary.P, in->u.bary.dim, &bk);
			xvc_check_bary(&st, in, &bk, regs[i].name);
		} else {
			xv_eval(in, &k);
			xvc_check(&st, in, &k, regs[i].name);
		}
		snprintf(id, sizeof id, "verdict-reg-%d.1", (int)i + 1);
		snprintf(what, sizeof what, "%s: the oracle says what was derived by hand",
		    regs[i].name);
		CHECK(id, what, reg_expect((int)i, &k, &bk));
		for (f = 0; f < XVC_NFAM; f++)
			calls += st.checks[in->prim][f];
		snprintf(id, sizeof id, "verdict-reg-%d.2", (int)i + 1);
		snprintf(what, sizeof what, "%s: the kernel agrees with the oracle, every need mask",
		    regs[i].name);
		report_fails(&st, id, what, in->prim, calls);
		xv_release(m);
	}
}

/* ------------------------------------------------------------------ */
/* The failures the issue that asked for this sweep listed, as families */

/* every need mask of one input against the oracle, counted in s */
static void
check_input(xvc_stats *s, xv_input *in, const char *kind)
{
	xv_pos m = xv_mark();
	xv_case k;

	memset(&k, 0, sizeof k);
	xv_eval(in, &k);
	xvc_check(s, in, &k, kind);
	xv_release(m);
}

static double
urand(xvg *g, double lo, double hi)
{
	return lo + (hi - lo) * (double)xvg_int(g, 0, 1 << 30) * 0x1p-30;
}

/*
 * issue-1: a triangle 1e-6 across at distance 1e8, rays from the origin
 * through points of its edges and a few ulps beside them (a fixed
 * threshold once settled 3 of 192 wrongly).  issue-2: a unit sphere with
 * the origin an ulp off its surface and the ray nearly tangent (a t once
 * came out 4.78 ulp off, against the promised 4).  issue-3: every need
 * of every primitive at mixed magnitudes near 1e+-300, where t_err was
 * once NaN: the checks' "no NaN" and t_err families cover it.
 */
static void
test_issue_cases(xvg *g)
{
	static const char *const what[3] = {
		"a 1e-6 triangle at 1e8, rays through and beside its edges",
		"an origin an ulp off a unit sphere, nearly tangent rays",
		"mixed magnitudes near 1e+-300, every primitive",
	};
	int f, i, j;

	for (f = 0; f < 3; f++) {
		long calls = 0;
		int p, q;
		char id[32];

		xvc_init(&st, 0);
		for (i = 0; i < 3000; i++) {
			xv_input in;

			memset(&in, 0, sizeof in);
			if (f == 0) {
				double V[3][3], w = urand(g, 0, 1), e;
				int a = i % 3, b = (i + 1) % 3;

				for (j = 0; j < 3; j++) {
					V[j][0] = urand(g, -5e-7, 5e-7);
					V[j][1] = urand(g, -5e-7, 5e-7);
					V[j][2] = 1e8 + urand(g, -1e-7, 1e-7);
				}
				in.prim = RC_PRIM_TRIANGLE;
				memcpy(in.u.tri.A, V[0], sizeof V[0]);
				memcpy(in.u.tri.B, V[1], sizeof V[1]);
				memcpy(in.u.tri.C, V[2], sizeof V[2]);
				e = (double)xvg_int(g, -4, 4) * 0x1p-52;
				for (j = 0; j < 3; j++)
					in.ray.d[j] = (V[a][j] + w * (V[b][j] -
					    V[a][j])) * (1 + e);
				rc_ray_init(&in.ray, in.ray.o, in.ray.d, 3);
			} else if (f == 1) {
				double ang = urand(g, 0, 6.283), off;
				int k = (int)xvg_int(g, -3, 3);

				in.prim = RC_PRIM_SPHERE;
				in.u.sphere.r = 1;
				in.ray.o[0] = cos(ang);
				in.ray.o[1] = sin(ang);
				in.ray.o[2] = 0;
				for (j = 0; j < k; j++)
					in.ray.o[0] = nextafter(in.ray.o[0], 2);
				for (j = 0; j > k; j--)
					in.ray.o[0] = nextafter(in.ray.o[0], -2);
				/* nearly along the tangent -sin, cos */
				off = (double)xvg_int(g, -8, 8) *
				    ldexp(1, -(int)xvg_int(g, 20, 52));
				in.ray.d[0] = -sin(ang) + off * cos(ang);
				in.ray.d[1] = cos(ang) + off * sin(ang);
				in.ray.d[2] = urand(g, -1e-9, 1e-9);
				rc_ray_init(&in.ray, in.ray.o, in.ray.d, 3);
			} else {
				double *v = (double *)(void *)&in.u;
				size_t nv = sizeof in.u / sizeof(double);

				in.prim = (int)(i % 5);
				for (j = 0; j < 3; j++) {
					in.ray.o[j] = ldexp(urand(g, -1, 1),
					    (int)xvg_int(g, -1000, 1000));
					in.ray.d[j] = ldexp(urand(g, -1, 1),
					    (int)xvg_int(g, -1000, 1000));
				}
				for (j = 0; j < (int)nv; j++)
					v[j] = ldexp(urand(g, -1, 1),
					    (int)xvg_int(g, -1000, 1000));
				if (in.prim == RC_PRIM_SPHERE)
					in.u.sphere.r = fabs(in.u.sphere.r);
				if (in.prim == RC_PRIM_CYLINDER) {
					in.u.cyl.r = fabs(in.u.cyl.r);
					in.u.cyl.h = i % 2 ? fabs(in.u.cyl.h) : 0;
				}
				if (in.prim == RC_PRIM_PLANE)
					in.u.plane.has_point = i % 2;
				if (in.prim == RC_PRIM_BOX)
					for (j = 0; j < 3; j++)
						if (in.u.box.min[j] > in.u.box.max[j]) {
							double x = in.u.box.min[j];

							in.u.box.min[j] = in.u.box.max[j];
							in.u.box.max[j] = x;
						}
				rc_ray_init(&in.ray, in.ray.o, in.ray.d, 3);
			}
			check_input(&st, &in, "issue");
		}
		for (p = 0; p < RC_NPRIM; p++)
			for (q = 0; q < XVC_NFAM; q++)
				calls += st.checks[p][q];
		snprintf(id, sizeof id, "verdict-issue-%d", f + 1);
		for (p = 0; p < RC_NPRIM; p++) {
			long n = 0;

			for (q = 0; q < XVC_NFAM; q++)
				n += st.fails[p][q];
			if (n || p == RC_NPRIM - 1) {
				report_fails(&st, id, what[f], p, calls);
				if (n)
					break;
			}
		}
	}
}

/* ------------------------------------------------------------------ */
/* The sweep */

/*
 * Share of the cases per primitive, per mille of RC_SWEEP_CASES.  The
 * first six (sphere to barycentric) make up the total, interleaved, from
 * one generator; a primitive added after them (the disk, the quad) draws its
 * share on top from a generator of its own, so that adding it leaves
 * every case of the others as it was.
 */
#define NSWEEP6 (RC_PRIM_BARYCENTRIC + 1)
static const int share[RC_NPRIM] = { 200, 150, 200, 170, 160, 120, 100,
    100 };

#define NKIND 64
static struct kindstat {
	const char *name;
	long cases, bad;
} kinds[RC_NPRIM][NKIND];

static struct kindstat *
kind_of(int p, const char *name)
{
	int i;

	for (i = 0; i < NKIND - 1 && kinds[p][i].name; i++)
		if (strcmp(kinds[p][i].name, name) == 0)
			return &kinds[p][i];
	kinds[p][i].name = name;
	return &kinds[p][i];
}

static long
total_fails(const xvc_stats *s, int p)
{
	long n = 0;
	int f;

	for (f = 0; f < XVC_NFAM; f++)
		n += s->fails[p][f];
	return n;
}

static void
sweep_one(xvg *g, int p)
{
	xv_pos m = xv_mark();
	xv_input in;
	const char *name;
	struct kindstat *ks;
	long before;

	while ((name = xvg_geometry(g, p, &in)) == NULL)
		;	/* out of range: never with the sweep's seed, but safe */
	ks = kind_of(p, name);
	before = total_fails(&st, p);

	if (p == RC_PRIM_BARYCENTRIC) {
		xv_bcase bk;

		xv_barycentric(in.u.bary.A, in.u.bary.B, in.u.bary.C,
		    in.u.bary.P, in.u.bary.dim, &bk);
		xvc_check_bary(&st, &in, &bk, name);
	} else {
		xv_case k;

		xv_eval(&in, &k);
		xvg_interval(g, &in, &k);
		xvc_check(&st, &in, &k, name);
	}
	ks->cases++;
	ks->bad += total_fails(&st, p) != before;
	xv_release(m);
}

static void
sweep_report(void)
{
	int p, f, i;

	for (p = 0; p < RC_NPRIM; p++)
		for (f = 0; f < XVC_NFAM; f++) {
			char id[64];

			if (st.checks[p][f] == 0)
				continue;
			snprintf(id, sizeof id, "verdict-%s-%s", xvc_prim_name(p),
			    xvc_fam_id(f));
			snprintf(buf, sizeof buf, "%ld of %ld checks disagree "
			    "(%ld with the default interval [0, inf), %ld with "
			    "another); the first inputs of each:", st.fails[p][f],
			    st.checks[p][f], st.fails[p][f] - st.fails_other[p][f],
			    st.fails_other[p][f]);
			check_report(st.fails[p][f] == 0, id, xvc_fam_what(f), buf);
			print_kept(&st, p, f, "");
		}
	for (p = 0; p < RC_NPRIM; p++) {
		printf("# %s: %ld cases;", xvc_prim_name(p), st.cases[p]);
		for (i = 0; i < NKIND && kinds[p][i].name; i++)
			printf(" %s %ld (%ld disagree)", kinds[p][i].name,
			    kinds[p][i].cases, kinds[p][i].bad);
		printf("\n");
	}
}

static void
sweep(void)
{
	const char *env = getenv("RC_SWEEP_CASES");
	long total = 1000000, n[RC_NPRIM], i, all = 0;
	struct timespec t0, t1;
	int p;
	xvg g;

	if (env && *env) {
		char *end;

		total = strtol(env, &end, 10);
		if (*end || total < 0)
			total = 1000000;
	}
	for (p = 0; p < RC_NPRIM; p++) {
		n[p] = total * share[p] / 1000;
		if (p < NSWEEP6)
			all += n[p];
	}
	n[0] += total - all;
	for (p = NSWEEP6; p < RC_NPRIM; p++)
		all += n[p];
	printf("# sweep: %ld cases%s, %d need masks each, seed 20240601 "
	    "(the disk's 20240608)\n", all, env && *env ?
	    " (RC_SWEEP_CASES)" : "", XVC_NMASK);
	xvc_init(&st, 0);
	xvg_seed(&g, 20240601);
	clock_gettime(CLOCK_MONOTONIC, &t0);
	/* interleaved, so that a shortened run still sees every primitive */
	for (i = 0; i < total; i++) {
		p = (int)(i % NSWEEP6);
		if (st.cases[p] >= n[p]) {
			for (p = 0; p < NSWEEP6 && st.cases[p] >= n[p]; p++)
				;
			if (p == NSWEEP6)
				break;
		}
		sweep_one(&g, p);
	}
	xvg_seed(&g, 20240608);
	for (p = NSWEEP6; p < RC_NPRIM; p++)
		while (st.cases[p] < n[p])
			sweep_one(&g, p);
	clock_gettime(CLOCK_MONOTONIC, &t1);
	sweep_report();
	printf("# sweep: %ld cases in %.1f s:", all,
	    (double)(t1.tv_sec - t0.tv_sec) + 1e-9 * (double)(t1.tv_nsec - t0.tv_nsec));
	for (p = 0; p < RC_NPRIM; p++)
		printf(" %s %ld (%ld disagreeing checks)", xvc_prim_name(p),
		    st.cases[p], total_fails(&st, p));
	printf("\n");
}

/* ------------------------------------------------------------------ */
/* The barycentric steps against their exact values */

/*
 * The tolerance of a reported step g, exactly: 17/32 ulp(g) (within
 * 1/2 + 1/32 ulp, raycalc(3)), 33/32 of 2^-1074 below DBL_MIN.
 */
static xv_t
step_tol(double g)
{
	int e;

	if (fabs(g) < DBL_MIN)
		return xv_shl(xv_i(33), -1074 - 5);
	(void)frexp(g, &e);
	return xv_shl(xv_i(17), e - 53 - 5);
}

/* g is x to within step_tol, or +-inf for an |x| beyond DBL_MAX */
static int
step_near(double g, xv_t x)
{
	if (isinf(g))
		return xv_sgn(x) == (g > 0 ? 1 : -1) &&
		    xv_cmp(xv_mul(x, x), xv_mul(xv_d(DBL_MAX), xv_d(DBL_MAX))) > 0;
	if (!isfinite(g))
		return 0;
	return xv_cmp(xv_sub(xv_d(g), x), step_tol(g)) <= 0 &&
	    xv_cmp(xv_sub(x, xv_d(g)), step_tol(g)) <= 0;
}

/* l sqrt(D) <= n, D >= 0, by squares (no root is taken) */
static int
le_sqrt(xv_t l, xv_t n, xv_t D)
{
	int sl = xv_sgn(l), sn = xv_sgn(n);

	if (sl <= 0 && sn >= 0)
		return 1;
	if (sl > 0 && sn <= 0)
		return sn == 0 && xv_sgn(D) == 0;
	/* same strict sign: compare l^2 D with n^2 */
	return sl > 0 ? xv_cmp(xv_mul(xv_mul(l, l), D), xv_mul(n, n)) <= 0 :
	    xv_cmp(xv_mul(xv_mul(l, l), D), xv_mul(n, n)) >= 0;
}

/* g is n / sqrt(D) (D > 0) to within step_tol, or +-inf beyond DBL_MAX */
static int
step_near_q(double g, xv_t n, xv_t D)
{
	xv_t lo, hi;

	if (isinf(g))
		return xv_sgn(n) == (g > 0 ? 1 : -1) && xv_cmp(xv_mul(n, n),
		    xv_mul(xv_mul(xv_d(DBL_MAX), xv_d(DBL_MAX)), D)) > 0;
	if (!isfinite(g))
		return 0;
	lo = xv_sub(xv_d(g), step_tol(g));
	hi = xv_add(xv_d(g), step_tol(g));
	return le_sqrt(lo, n, D) && le_sqrt(xv_neg(hi), xv_neg(n), D);
}

static xv_t
xdet2(xv_t ax, xv_t ay, xv_t bx, xv_t by)
{
	return xv_sub(xv_mul(ax, by), xv_mul(ay, bx));
}

/*
 * One case: 1 when every step of rc_barycentric is within step_tol of
 * its exact value (den, num2, num3; in 3D N, dist), else 0, the first
 * bad step named in *what.
 */
static int
bsteps_one(const double *A, const double *B, const double *C,
    const double *P, int dim, const char **what)
{
	rc_bary_result r;
	xv_t ab[3], ac[3], ap[3], N[3], den, n2, n3, apn;
	int i, j, k;

	*what = "status";
	if (rc_barycentric(A, B, C, P, dim, RC_NEED_EVERYTHING, &r) != RC_OK)
		return 1;	/* degenerate: no steps promised */
	for (i = 0; i < 3; i++) {
		int z = i >= dim;

		ab[i] = z ? xv_i(0) : xv_sub(xv_d(B[i]), xv_d(A[i]));
		ac[i] = z ? xv_i(0) : xv_sub(xv_d(C[i]), xv_d(A[i]));
		ap[i] = z ? xv_i(0) : xv_sub(xv_d(P[i]), xv_d(A[i]));
	}
	if (dim == 2) {
		den = xdet2(ac[0], ac[1], ab[0], ab[1]);
		n2 = xdet2(ac[0], ac[1], ap[0], ap[1]);
		n3 = xdet2(ap[0], ap[1], ab[0], ab[1]);
	} else {
		xv_t c2[3], c3[3];

		for (i = 0; i < 3; i++) {
			j = (i + 1) % 3;
			k = (i + 2) % 3;
			N[i] = xdet2(ab[j], ab[k], ac[j], ac[k]);
			c2[i] = xdet2(ap[j], ap[k], ac[j], ac[k]);
			c3[i] = xdet2(ab[j], ab[k], ap[j], ap[k]);
		}
		den = n2 = n3 = apn = xv_i(0);
		for (i = 0; i < 3; i++) {
			den = xv_add(den, xv_mul(N[i], N[i]));
			n2 = xv_add(n2, xv_mul(c2[i], N[i]));
			n3 = xv_add(n3, xv_mul(c3[i], N[i]));
			apn = xv_add(apn, xv_mul(ap[i], N[i]));
		}
		for (i = 0; i < 3; i++) {
			*what = i == 0 ? "normal[0]" : i == 1 ? "normal[1]" :
			    "normal[2]";
			if (!step_near(r.steps.normal[i], N[i]))
				return 0;
		}
		*what = "dist";
		if (!step_near_q(r.steps.dist, apn, den))
			return 0;
	}
	*what = "den";
	if (!step_near(r.steps.den, den))
		return 0;
	*what = "num2";
	if (!step_near(r.steps.num2, n2))
		return 0;
	*what = "num3";
	return step_near(r.steps.num3, n3);
}

/*
 * verdict-bsteps: the steps on the sweep generator's barycentric cases
 * (edges, vertices, every exponent) and on vertices whose coordinates
 * each have a random exponent from the subnormals to 2^1023 (where the
 * cross products cancel past double-double, as in the fuzz_exact case
 * of test_lib bary-5).
 */
static void
bsteps(void)
{
	long n = 0, bad = 0, i;
	const char *what = "", *first = NULL;
	double fv[4][3] = { { 0 } };
	int fdim = 0;
	xvg g;

	xvg_seed(&g, 20261221);
	for (i = 0; i < 40000; i++) {
		xv_pos m = xv_mark();
		double V[4][3];
		int dim, j, c;
		xv_input in;

		if (i % 2 == 0) {
			if (xvg_geometry(&g, RC_PRIM_BARYCENTRIC, &in) == NULL) {
				xv_release(m);
				continue;
			}
			memcpy(V[0], in.u.bary.A, sizeof V[0]);
			memcpy(V[1], in.u.bary.B, sizeof V[1]);
			memcpy(V[2], in.u.bary.C, sizeof V[2]);
			memcpy(V[3], in.u.bary.P, sizeof V[3]);
			dim = in.u.bary.dim;
		} else {
			int lo = (int)xvg_int(&g, -1074, 1023);
			int hi = (int)xvg_int(&g, lo, 1023);

			for (j = 0; j < 4; j++)
				for (c = 0; c < 3; c++)
					V[j][c] = xvg_int(&g, 0, 7) == 0 ? 0 :
					    exp_double(&g, lo, hi);
			dim = xvg_int(&g, 0, 3) == 0 ? 2 : 3;
		}
		n++;
		if (!bsteps_one(V[0], V[1], V[2], V[3], dim, &what)) {
			if (bad++ == 0) {
				first = what;
				memcpy(fv, V, sizeof fv);
				fdim = dim;
			}
		}
		xv_release(m);
	}
	snprintf(buf, sizeof buf, "%ld of %ld cases have a step off; the "
	    "first: %s of A=%a,%a,%a B=%a,%a,%a C=%a,%a,%a P=%a,%a,%a dim %d",
	    bad, n, first ? first : "-", fv[0][0], fv[0][1], fv[0][2],
	    fv[1][0], fv[1][1], fv[1][2], fv[2][0], fv[2][1], fv[2][2],
	    fv[3][0], fv[3][1], fv[3][2], fdim);
	check_report(bad == 0, "verdict-bsteps", "barycentric steps within "
	    "17/32 ulp of exact (den, num2, num3, normal, dist)", buf);
}

int
main(void)
{
	xvg g;

	xvg_seed(&g, 1);
	test_conversion();
	test_bz_round(&g);
	test_small(&g);
	test_eft(&g);
	test_identities(&g);
	test_extremes();
	test_approx(&g);
	oracle_sphere();
	oracle_box();
	oracle_plane_triangle();
	oracle_cylinder();
	oracle_bary();
	oracle_quad();
	quad_watertight(&g);
	quad_steps_nan();
	bsteps();
#if REF_HAVE_Q
	ref_compare(&g);
#else
	check_skip("verdict-ref", "the sweep against a __float128 reference",
	    "no __float128 in this compiler");
#endif
	test_regressions();
	test_issue_cases(&g);
	test_rescue(&g);
	sweep();
	xv_arena_free();
	CHECK_EXIT();
}
