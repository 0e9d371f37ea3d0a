/*
 * xround.c: exact values correctly rounded to doubles and decimals (see
 * xround.h).
 *
 * Everything reduces to one exact question, the sign of v - m for a
 * rational m, asked with big.h's arithmetic: for v = a + b*sqrt(k),
 * a - m and b*sqrt(k) either share a sign, or the larger of
 * (a - m)^2 and b^2*k decides it.  Nothing is approximate but the
 * starting guesses, and a bad guess only costs more questions.
 */
#include <assert.h>
#include <float.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "num.h"
#include "xround.h"

/* Bit patterns of the nonnegative doubles are ordered as the values. */
#define INF_BITS 0x7FF0000000000000u

static double
from_bits(uint64_t u)
{
	double x;

	memcpy(&x, &u, sizeof x);
	return x;
}

static uint64_t
to_bits(double x)
{
	uint64_t u;

	memcpy(&u, &x, sizeof u);
	return u;
}

/* As exact_valid (exact.c), which this file does not link: both parts
   are there. */
static int
valid(const xs *v)
{
	return v->a.r != NULL && v->b.r != NULL;
}

/* Is v a rational (no radical, or a zero coefficient of it)? */
static int
is_rat(const xs *v)
{
	return v->k == NULL || rat_sign(v->b.r) == 0;
}

int
xr_cmp(const xs *v, const rat *m, int *c)
{
	rat d;
	big l, r;
	int st, sa, sb, cc;

	assert(v != NULL && c != NULL);
	if (!valid(v))
		return -1;
	if (rat_init(&d) != BIG_OK) {
		rat_free(&d);
		return -1;
	}
	st = m ? rat_sub(&d, v->a.r, m) : rat_copy(&d, v->a.r);
	sa = rat_sign(&d);
	sb = is_rat(v) ? 0 : rat_sign(v->b.r);
	if (st == BIG_OK) {
		if (sb == 0)
			*c = sa;
		else if (sa == 0 || sa == sb)
			*c = sb;
		else {
			/* |a - m| against |b| sqrt(k), both squared */
			big_init(&l);
			big_init(&r);
			st = big_mul(&l, &d.num, &v->b.r->den) ||
			    big_mul(&l, &l, &l) ||
			    big_mul(&r, &v->b.r->num, &d.den) ||
			    big_mul(&r, &r, &r) || big_mul(&r, &r, v->k);
			cc = big_cmpabs(&l, &r);
			*c = cc > 0 ? sa : cc < 0 ? sb : 0;
			big_free(&l);
			big_free(&r);
		}
	}
	rat_free(&d);
	return st == BIG_OK ? 0 : -1;
}

/*
 * The sign of |v| - m for m >= 0, where s = sign(v) != 0:
 * s * sign(v - s*m).
 */
static int
cmp_abs(const xs *v, int s, rat *m, int *c)
{
	int st = 0;

	assert(s == 1 || s == -1);
	if (s < 0)
		st = big_neg(&m->num, &m->num);
	if (st == BIG_OK && xr_cmp(v, m, c) == 0) {
		*c *= s;
		st = s < 0 ? big_neg(&m->num, &m->num) : 0;
		return st == BIG_OK ? 0 : -1;
	}
	return -1;
}

/*
 * The nonnegative dyadic M 2^E of the double with bit pattern u, or
 * 2^1024 for INF_BITS (the next power past DBL_MAX, for the midpoint).
 */
static int
dyadic(uint64_t u, big *M, long *E)
{
	uint64_t frac = u & ((UINT64_C(1) << 52) - 1);
	int ex = (int)(u >> 52);

	assert(u <= INF_BITS);
	if (u == INF_BITS) {
		*E = 1024;
		return big_set_i64(M, 1);
	}
	*E = ex == 0 ? -1074 : ex - 1075;
	return big_set_i64(M, (int64_t)(ex == 0 ? frac :
	    frac | UINT64_C(1) << 52));
}

/*
 * sign(|v| - M 2^E) (s = sign(v) != 0), in integers alone, the question
 * the rounding to a double asks most: with v = an/ad + (bn/bd) sqrt(k),
 * v - s M 2^E = A/D + (bn/bd) sqrt(k) over D = ad 2^max(-E, 0) > 0, so
 * its sign is that of A bd + bn D sqrt(k), found as xr_cmp finds it but
 * with no fraction reduced.
 */
static int
cmp_abs_dy(const xs *v, int s, const big *M, long E, int *c)
{
	const rat *a = v->a.r, *b = v->b.r;
	big A, D, t, L, R;
	int st, sl, sr, cc;

	assert(s == 1 || s == -1);
	big_init(&A);
	big_init(&D);
	big_init(&t);
	big_init(&L);
	big_init(&R);
	if (E >= 0)
		st = big_shl(&t, M, (size_t)E) || big_mul(&t, &t, &a->den) ||
		    big_copy(&A, &a->num) || big_copy(&D, &a->den);
	else
		st = big_mul(&t, M, &a->den) ||
		    big_shl(&A, &a->num, (size_t)-E) ||
		    big_shl(&D, &a->den, (size_t)-E);
	st = st || (s > 0 ? big_sub(&A, &A, &t) : big_add(&A, &A, &t));
	st = st || big_mul(&L, &A, &b->den);
	if (!st && !is_rat(v))
		st = big_mul(&R, &b->num, &D);
	if (!st) {
		sl = big_sign(&L);
		sr = is_rat(v) ? 0 : big_sign(&R);
		if (sr == 0 || sl == sr)
			cc = sl ? sl : sr;
		else if (sl == 0)
			cc = sr;
		else {
			/* L^2 against R^2 k */
			st = big_mul(&L, &L, &L) || big_mul(&R, &R, &R) ||
			    big_mul(&R, &R, v->k);
			cc = big_cmpabs(&L, &R) > 0 ? sl :
			    big_cmpabs(&L, &R) < 0 ? sr : 0;
		}
		*c = s * cc;
	}
	big_free(&A);
	big_free(&D);
	big_free(&t);
	big_free(&L);
	big_free(&R);
	return st ? -1 : 0;
}

/* sign(|v| - x) for the double of bit pattern u < INF_BITS. */
static int
cmp_abs_dbl(const xs *v, int s, uint64_t u, int *c)
{
	big M;
	long E;
	int st;

	big_init(&M);
	st = dyadic(u, &M, &E) || cmp_abs_dy(v, s, &M, E, c);
	big_free(&M);
	return st ? -1 : 0;
}

/* sign(|v| - (x_lo + x_hi)/2) for adjacent patterns lo < hi. */
static int
cmp_abs_mid(const xs *v, int s, uint64_t lo, uint64_t hi, int *c)
{
	big M, H;
	long E, EH;
	int st;

	assert(hi == lo + 1);
	big_init(&M);
	big_init(&H);
	/* align to the smaller exponent, add, halve */
	st = dyadic(lo, &M, &E) || dyadic(hi, &H, &EH);
	if (!st && EH > E)
		st = big_shl(&H, &H, (size_t)(EH - E));
	else if (!st && E > EH) {
		st = big_shl(&M, &M, (size_t)(E - EH));
		E = EH;
	}
	st = st || big_add(&M, &M, &H) || cmp_abs_dy(v, s, &M, E - 1, c);
	big_free(&M);
	big_free(&H);
	return st ? -1 : 0;
}

/*
 * x 2^e.  The exponent is mostly 0 (numbers of at most three limbs, or
 * a numerator and a denominator of one length), and ldexpl is a libm
 * call of tens of cycles even then: x itself, exactly as ldexpl gives.
 */
static long double
scale2(long double x, long e)
{
	return e == 0 ? x : ldexpl(x, (int)e);
}

static long double
guess_rat(const rat *q)
{
	long en, ed;
	long double n = big_top_ld(&q->num, &en), d = big_top_ld(&q->den, &ed);

	return scale2(n / d, en - ed);
}

static double
guess(const xs *v)
{
	long e;
	long double k, x = guess_rat(v->a.r);

	if (!is_rat(v)) {
		k = big_top_ld(v->k, &e);
		if (e % 2) {
			k *= 2;
			e--;
		}
		x += guess_rat(v->b.r) * scale2(sqrtl(k), e / 2);
	}
	return (double)fabsl(x);
}

/*
 * The double nearest to |v| (s = sign(v) != 0), for a surd: find lo, hi
 * adjacent patterns with lo <= |v| < hi (hi = INF_BITS standing for
 * 2^1024), galloping from the guess and bisecting, then compare |v|
 * with their midpoint.  *u its bit pattern (INF_BITS: beyond range).
 * One function: the gallop, the bisection and the midpoint test share
 * lo, hi and the exact comparisons' scratch values.
 */
static int
nearest_abs(const xs *v, int s, uint64_t *u)
{
	uint64_t lo, hi, t, step, u0;
	double g = guess(v);
	int c;

	u0 = !isfinite(g) ? INF_BITS - 1 : g == 0 ? 1 : to_bits(g);
	/*
	 * The common case, two questions: the guess's double is the
	 * answer when |v| lies between its midpoints with the doubles on
	 * either side (a tie at one goes to the even pattern).
	 */
	if (u0 > 0 && u0 < INF_BITS - 1) {
		int up, down;

		if (cmp_abs_mid(v, s, u0, u0 + 1, &up) ||
		    cmp_abs_mid(v, s, u0 - 1, u0, &down))
			return -1;
		if ((up < 0 || (up == 0 && u0 % 2 == 0)) &&
		    (down > 0 || (down == 0 && u0 % 2 == 0))) {
			*u = u0;
			return 0;
		}
	}
	if (cmp_abs_dbl(v, s, u0, &c))
		return -1;
	if (c == 0) {
		*u = u0;
		return 0;
	}
	if (c > 0) {
		lo = u0;
		for (step = 1;; step *= 2) {
			t = INF_BITS - lo > step ? lo + step : INF_BITS;
			if (t == INF_BITS) {
				hi = t;
				break;
			}
			if (cmp_abs_dbl(v, s, t, &c))
				return -1;
			if (c == 0) {
				*u = t;
				return 0;
			}
			if (c < 0) {
				hi = t;
				break;
			}
			lo = t;
		}
	} else {
		hi = u0;
		/* |v| > 0 = the double of pattern 0 */
		for (step = 1;; step *= 2) {
			t = hi > step ? hi - step : 0;
			if (t == 0) {
				lo = 0;
				break;
			}
			if (cmp_abs_dbl(v, s, t, &c))
				return -1;
			if (c == 0) {
				*u = t;
				return 0;
			}
			if (c > 0) {
				lo = t;
				break;
			}
			hi = t;
		}
	}
	while (hi - lo > 1) {
		t = lo + (hi - lo) / 2;
		if (cmp_abs_dbl(v, s, t, &c))
			return -1;
		if (c == 0) {
			*u = t;
			return 0;
		}
		if (c > 0)
			lo = t;
		else
			hi = t;
	}
	/* the midpoint (lo + hi)/2, with 2^1024 for INF_BITS */
	if (cmp_abs_mid(v, s, lo, hi, &c))
		return -1;
	*u = c < 0 || (c == 0 && lo % 2 == 0) ? lo : hi;
	return 0;
}

/*
 * The filter: *x from v's long double guess when the guess's error bound
 * leaves one double possible; 1 then, else 0 (ask exactly).  The bound,
 * to first order in u = LDBL_EPSILON/2: a part of a big read from its
 * top 96 bits (guess_part) is within ep = 2u + 2^-64 of it relatively
 * (two roundings, and the limbs left out); a quotient within 2 ep + u,
 * sqrt(k) within ep/2 + u, b sqrt(k) within 2.5 ep + 3u, so g = a +
 * b sqrt(k) is within (2.5 ep + 3u)(|a| + |b sqrt(k)|) + u|g| of v; eps
 * is twice that, for the second-order terms.  The nearest double x0 of
 * g is then v's when g -+ eps stay strictly inside the midpoints x0 -+
 * ulp/2, which long double holds exactly with 64 bits (so the filter
 * needs them); |g - x0| is exact (Sterbenz), and the margin 2 eps' of
 * the comparison covers its own rounding.  Normal doubles only.
 */
#if LDBL_MANT_DIG >= 64
/*
 * Does long double arithmetic carry the 64 bits its type promises?  Not
 * when the x87's precision control is set to double, nor under valgrind,
 * which computes long double in double: then the filter's bound is
 * wrong, and it is left out (the exact path decides).  Asked once.
 */
static int
ld_carries_64(void)
{
	static int known = -1;

	if (known < 0) {
		volatile long double one = 1, tiny = 0x1p-63L, sum;

		sum = one + tiny;
		known = sum - one == tiny;
	}
	return known;
}
#endif

static int
round_filter(const xs *v, double *x)
{
#if LDBL_MANT_DIG >= 64
	const long double u = LDBL_EPSILON / 2, ep = 2 * u + 0x1p-64L;
	long double a, bk = 0, g, eps, d, up, down, m;
	double x0;
	long e;

	if (!ld_carries_64())
		return 0;
	a = guess_rat(v->a.r);

	if (!is_rat(v)) {
		long double k = big_top_ld(v->k, &e);

		if (e % 2) {
			k *= 2;
			e--;
		}
		bk = guess_rat(v->b.r) * scale2(sqrtl(k), e / 2);
	}
	g = a + bk;
	eps = 2 * ((2.5L * ep + 3 * u) * (fabsl(a) + fabsl(bk)) + u * fabsl(g));
	x0 = (double)g;
	if (!isfinite(eps) || !isnormal(x0) || fabs(x0) >= DBL_MAX / 2)
		return 0;
	d = g - x0;
	up = (long double)nextafter(x0, INFINITY) - x0;
	down = x0 - (long double)nextafter(x0, -INFINITY);
	m = (up < down ? up : down) / 2;
	if (!(fabsl(d) + eps < m * (1 - 4 * u)))
		return 0;
	*x = x0;
	return 1;
#else
	(void)v;
	(void)x;
	return 0;
#endif
}

int
xr_double(const xs *v, double *x)
{
	uint64_t u;
	int s;

	assert(v != NULL && x != NULL);
	if (!valid(v))
		return -1;
	if (round_filter(v, x))
		return 0;
	if (is_rat(v)) {
		int st = rat_to_double(x, v->a.r);

		return st == BIG_OK || st == BIG_ERANGE ? 0 : -1;
	}
	if (xr_cmp(v, NULL, &s))
		return -1;
	if (s == 0) {
		*x = 0;
		return 0;
	}
	if (nearest_abs(v, s, &u))
		return -1;
	*x = s * (u == INF_BITS ? INFINITY : from_bits(u));
	return 0;
}

/* m = num/den * 10^e (num, den > 0 small). */
static int
scaled(rat *m, int64_t num, int64_t den, int e)
{
	big n, d, ten;
	int i, st;

	big_init(&n);
	big_init(&d);
	big_init(&ten);
	st = big_set_i64(&n, num) || big_set_i64(&d, den) ||
	    big_set_i64(&ten, 10);
	for (i = 0; !st && i < (e < 0 ? -e : e); i++)
		st = big_mul(e < 0 ? &d : &n, e < 0 ? &d : &n, &ten);
	st = st || rat_set_big(m, &n, &d);
	big_free(&n);
	big_free(&d);
	big_free(&ten);
	return st;
}

/* sign(|v| - num * 10^e), num > 0 (s = sign(v) != 0). */
static int
cmp_pow(const xs *v, int s, int64_t num, int64_t den, int e, int *c)
{
	rat m;
	int st;

	if (rat_init(&m) != BIG_OK) {
		rat_free(&m);
		return -1;
	}
	st = scaled(&m, num, den, e) || cmp_abs(v, s, &m, c);
	rat_free(&m);
	return st ? -1 : 0;
}

/*
 * |v| (s = sign(v)) rounded half to even to n <= 17 significant
 * digits, as M (n digits) times 10^(*e10 - n + 1).  Exactly, in three
 * steps, each started from the rounding of v's double x (which is close
 * to v, but not within a digit where x is subnormal): the decade
 * 10^E <= |v| < 10^(E+1); F = floor(|v| / 10^(E-n+1)), from the guess
 * or else by bisection over the n-digit integers; then F or F + 1 by
 * the midpoint, ties to the even one.  F + 1 = 10^n is 10^(n-1) in the
 * next decade.
 */
static int
round_dec(const xs *v, int s, double x, int n, uint64_t *mant, int *e10)
{
	char tmp[64], *p;
	uint64_t M = 0, lo10 = 1, lo, hi, mid;
	int i, e, c, c2;

	assert(n >= 1 && n <= 17 && x != 0 && isfinite(x));
	for (i = 1; i < n; i++)
		lo10 *= 10;
	snprintf(tmp, sizeof tmp, "%.*e", n - 1, fabs(x));
	for (p = tmp; *p && *p != 'e'; p++)
		if (*p >= '0' && *p <= '9')
			M = M * 10 + (uint64_t)(*p - '0');
	e = (int)strtol(p + 1, NULL, 10);
	/* the decade: x is within a factor 2 of v, so a step or two */
	for (;;) {
		if (cmp_pow(v, s, 1, 1, e, &c))
			return -1;
		if (c < 0) {
			e--;
			continue;
		}
		if (cmp_pow(v, s, 1, 1, e + 1, &c))
			return -1;
		if (c >= 0) {
			e++;
			continue;
		}
		break;
	}
	/* F: the guess M when M <= |v|/10^g < M + 1, else bisect */
	if (M < lo10 || M >= 10 * lo10)
		M = lo10;
	if (cmp_pow(v, s, (int64_t)M, 1, e - n + 1, &c) ||
	    cmp_pow(v, s, (int64_t)M + 1, 1, e - n + 1, &c2))
		return -1;
	if (c < 0 || c2 >= 0) {
		/* lo <= |v|/10^g < hi */
		lo = lo10;
		hi = 10 * lo10;
		while (hi - lo > 1) {
			mid = lo + (hi - lo) / 2;
			if (cmp_pow(v, s, (int64_t)mid, 1, e - n + 1, &c))
				return -1;
			if (c >= 0)
				lo = mid;
			else
				hi = mid;
		}
		M = lo;
	}
	/* the midpoint M + 1/2 */
	if (cmp_pow(v, s, (int64_t)(2 * M + 1), 2, e - n + 1, &c))
		return -1;
	if (c > 0 || (c == 0 && M % 2 == 1)) {
		if (++M == 10 * lo10) {
			M = lo10;
			e++;
		}
	}
	*mant = M;
	*e10 = e;
	return 0;
}

size_t
xr_format(char *buf, const xs *v, int digits)
{
	char dig[24];
	uint64_t M;
	double x;
	int s, e10, i, n;

	assert(buf != NULL && v != NULL);
	if (xr_double(v, &x))
		return 0;
	if (digits <= 0 || x == 0 || !isfinite(x))
		return num_format(buf, x, digits);
	n = digits > 17 ? 17 : digits;
	s = x < 0 ? -1 : 1;
	if (round_dec(v, s, x, n, &M, &e10))
		return 0;
	for (i = n - 1; i >= 0; i--) {
		dig[i] = (char)('0' + M % 10);
		M /= 10;
	}
	while (n > 1 && dig[n - 1] == '0')
		n--;
	return num_layout(buf, s < 0, dig, (size_t)n, e10);
}
