/*
 * bz.c: the exact arithmetic of bz.h.  Schoolbook algorithms on limbs; values are normalized so that the top limb is nonzero and the
 * lowest limb is nonzero (its zero limbs folded into exp), which keeps
 * the common case (a few doubles of similar size) at a few limbs.
 */
#include <assert.h>
#include <math.h>
#include <string.h>

#include "internal.h"
#include "bz.h"

#define LB RC_LIMB_BITS

/*
 * The exponent counts whole limbs: the value is W * 2^(LB exp).  So
 * aligning two values for a sum is an offset of whole limbs, never a
 * bit shift; only the conversions from and to double shift bits.
 */
static void
norm(rc_bz *z)
{
	int lo = 0, i;

	while (z->n > 0 && z->w[z->n - 1] == 0)
		z->n--;
	while (lo < z->n && z->w[lo] == 0)
		lo++;
	if (lo > 0) {
		for (i = lo; i < z->n; i++)
			z->w[i - lo] = z->w[i];
		z->n -= lo;
		z->exp += lo;
	}
	if (z->n == 0) {
		z->neg = 0;
		z->exp = 0;
	}
}

/* z = m 2^e, m < 2^53: on the limb grid it takes at most 3 limbs */
static void
set_me(rc_bz *z, uint64_t m, int e, int neg)
{
	int q = e >= 0 ? e / LB : -((-e + LB - 1) / LB), r = e - LB * q, i;
	uint64_t lo = m << r, hi = r ? m >> (64 - r) : 0;

	assert(z->cap >= 3 && r >= 0 && r < LB);
	if (LB == 64) {
		z->w[0] = (rc_limb)lo;
		z->w[1] = (rc_limb)hi;
		z->n = 2;
	} else {
		for (i = 0; i < 2; i++)
			z->w[i] = (rc_limb)(lo >> (32 * i));
		z->w[2] = (rc_limb)hi;
		z->n = 3;
	}
	z->exp = q;
	z->neg = neg && m != 0;
	norm(z);
}

void
rc__bz_set(rc_bz *z, double x)
{
	uint64_t b, m;
	int e;

	assert(isfinite(x));
	memcpy(&b, &x, sizeof b);
	e = (int)((b >> 52) & 0x7ff);
	m = b & 0xfffffffffffffull;
	if (e == 0)
		e = 1;		/* subnormal: m * 2^-1074 */
	else
		m |= 1ull << 52;
	set_me(z, m, e - 1075, (int)(b >> 63));
}

void
rc__bz_copy(rc_bz *z, const rc_bz *a)
{
	assert(a->n <= z->cap);
	if (z != a) {
		memcpy(z->w, a->w, (size_t)a->n * sizeof *a->w);
		z->n = a->n;
		z->neg = a->neg;
		z->exp = a->exp;
	}
}

/*
 * Compare |a| and |b| (their exponents aligned at e <= both, n limbs
 * from e covering both): from the top limb down, each operand's limb
 * read by its offset, 0 outside its n limbs.
 */
static int
cmp_mag(const rc_bz *a, const rc_bz *b, int e, int n)
{
	int oa = a->exp - e, ob = b->exp - e, k;

	assert(oa >= 0 && ob >= 0);
	for (k = n - 1; k >= 0; k--) {
		rc_limb x = k >= oa && k - oa < a->n ? a->w[k - oa] : 0;
		rc_limb y = k >= ob && k - ob < b->n ? b->w[k - ob] : 0;

		if (x != y)
			return x < y ? -1 : 1;
	}
	return 0;
}

/*
 * z = x + y (sub 0) or x - y (sub 1, |x| >= |y|) in magnitude, aligned
 * at e = min(x->exp, y->exp), n limbs: x's limbs copied into place, then
 * y's added or subtracted at their offset, the carry or borrow run up
 * only as far as it goes.  No limb is read through a bounds test.
 */
static void
mag_addsub(rc_bz *z, const rc_bz *x, const rc_bz *y, int e, int n, int sub)
{
	int ox = x->exp - e, oy = y->exp - e, k;
	rc_limb2 c = 0;

	assert(ox >= 0 && oy >= 0 && ox + x->n <= n && oy + y->n <= n &&
	    n <= z->cap);
	memset(z->w, 0, (size_t)n * sizeof *z->w);
	memcpy(z->w + ox, x->w, (size_t)x->n * sizeof *x->w);
	if (!sub) {
		for (k = 0; k < y->n; k++) {
			c += (rc_limb2)z->w[oy + k] + y->w[k];
			z->w[oy + k] = (rc_limb)c;
			c >>= LB;
		}
		for (k = oy + y->n; c != 0 && k < n; k++) {
			c += z->w[k];
			z->w[k] = (rc_limb)c;
			c >>= LB;
		}
		assert(c == 0);		/* the extra top limb takes it */
	} else {
		for (k = 0; k < y->n; k++) {
			rc_limb2 d = (rc_limb2)z->w[oy + k] - y->w[k] - c;

			z->w[oy + k] = (rc_limb)d;
			c = (d >> LB) & 1;
		}
		for (k = oy + y->n; c != 0 && k < n; k++) {
			rc_limb2 d = (rc_limb2)z->w[k] - c;

			z->w[k] = (rc_limb)d;
			c = (d >> LB) & 1;
		}
		assert(c == 0);		/* |x| >= |y| */
	}
	z->exp = e;
	z->n = n;
}

/* z = a + (sub ? -b : b), no aliasing. */
static void
addsub(rc_bz *z, const rc_bz *a, const rc_bz *b, int sub)
{
	int bneg = b->neg ^ sub, e, n, c;

	assert(z != a && z != b);
	if (b->n == 0) {
		rc__bz_copy(z, a);
		return;
	}
	if (a->n == 0) {
		rc__bz_copy(z, b);
		z->neg = bneg;
		return;
	}
	e = a->exp < b->exp ? a->exp : b->exp;
	n = (a->exp + a->n > b->exp + b->n ? a->exp + a->n : b->exp + b->n) -
	    e + 1;
	assert(n <= z->cap);
	if (a->neg == bneg) {
		mag_addsub(z, a, b, e, n, 0);
		z->neg = a->neg;
	} else {
		/* |x| >= |y|: z = x - y, with x's sign */
		c = cmp_mag(a, b, e, n);
		if (c == 0) {
			z->n = 0;
			norm(z);
			return;
		}
		mag_addsub(z, c > 0 ? a : b, c > 0 ? b : a, e, n, 1);
		z->neg = c > 0 ? a->neg : bneg;
	}
	norm(z);
}

void
rc__bz_add(rc_bz *z, const rc_bz *a, const rc_bz *b)
{
	addsub(z, a, b, 0);
}

void
rc__bz_sub(rc_bz *z, const rc_bz *a, const rc_bz *b)
{
	addsub(z, a, b, 1);
}

void
rc__bz_mul(rc_bz *z, const rc_bz *a, const rc_bz *b)
{
	int i, j, n = a->n + b->n;

	assert(z != a && z != b);
	if (a->n == 0 || b->n == 0) {
		z->n = 0;
		norm(z);
		return;
	}
	assert(n <= z->cap);
	memset(z->w, 0, (size_t)n * sizeof *z->w);
	for (i = 0; i < a->n; i++) {
		rc_limb2 carry = 0, ai = a->w[i];

		for (j = 0; j < b->n; j++) {
			carry += ai * b->w[j] + z->w[i + j];
			z->w[i + j] = (rc_limb)carry;
			carry >>= LB;
		}
		z->w[i + b->n] = (rc_limb)carry;
	}
	z->n = n;
	z->neg = a->neg ^ b->neg;
	z->exp = a->exp + b->exp;
	norm(z);
}

void
rc__bz_mul_d(rc_bz *z, const rc_bz *a, double x)
{
	RC_BZ(t, 1);

	rc__bz_set(&t, x);
	rc__bz_mul(z, a, &t);
}

void
rc__bz_add_prod(rc_bz *z, const rc_bz *a, double x, double y)
{
	RC_BZ(tx, 1);
	RC_BZ(ty, 1);
	RC_BZ(p, 2);

	rc__bz_set(&tx, x);
	rc__bz_set(&ty, y);
	rc__bz_mul(&p, &tx, &ty);
	rc__bz_add(z, a, &p);
}

void
rc__bz_diff(rc_bz *z, double x, double y)
{
	RC_BZ(tx, 1);
	RC_BZ(ty, 1);

	rc__bz_set(&tx, x);
	rc__bz_set(&ty, y);
	rc__bz_sub(z, &tx, &ty);
}

int
rc__bz_sign(const rc_bz *a)
{
	return a->n == 0 ? 0 : a->neg ? -1 : 1;
}

int
rc__bz_cmp(const rc_bz *a, const rc_bz *b)
{
	int e, n, c;

	if (a->neg != b->neg || a->n == 0 || b->n == 0) {
		int x = rc__bz_sign(a), y = rc__bz_sign(b);

		return x != y ? (x > y) - (x < y) : 0;
	}
	e = a->exp < b->exp ? a->exp : b->exp;
	n = (a->exp + a->n > b->exp + b->n ? a->exp + a->n : b->exp + b->n) - e;
	c = cmp_mag(a, b, e, n);
	return a->neg ? -c : c;
}

/* Bits of the limb x != 0: 2^(bits-1) <= x < 2^bits. */
static int
limb_bits(rc_limb x)
{
	int n = 0;

	assert(x != 0);
#if defined(__GNUC__) || defined(__clang__)
	n = LB == 64 ? 64 - __builtin_clzll((unsigned long long)x) :
	    32 - __builtin_clz((unsigned)x);
#else
	while (n < LB && (x >> n) != 0)
		n++;
#endif
	return n;
}

/*
 * Bits lo .. lo + k - 1 of W (k <= 64, lo >= 0) as an integer, the bits
 * past W's top reading as 0: a word or two (three of 32-bit limbs), not
 * a bit at a time.
 */
static uint64_t
bits_at(const rc_bz *a, int lo, int k)
{
	uint64_t v = 0;
	int i = lo / LB, off = lo % LB, got = 0;

	assert(lo >= 0 && k >= 1 && k <= 64);
	for (; got < k && i < a->n; i++, off = 0) {
		v |= (uint64_t)(a->w[i] >> off) << got;
		got += LB - off;
	}
	return k == 64 ? v : v & ((UINT64_C(1) << k) - 1);
}

/* Is any of bits 0 .. k - 1 of W set (k >= 0)? */
static int
any_below(const rc_bz *a, int k)
{
	int i, whole = k / LB;

	for (i = 0; i < whole && i < a->n; i++)
		if (a->w[i] != 0)
			return 1;
	return k % LB != 0 && whole < a->n &&
	    (a->w[whole] & (((rc_limb)1 << (k % LB)) - 1)) != 0;
}

/*
 * Round to nearest even, once.  q is the weight of the last kept bit:
 * 53 bits below the top, but never below 2^-1074 (the subnormals'
 * spacing); the bits under it give the round bit and the sticky bit.
 * The kept integer m <= 2^53 converts exactly, and m * 2^q is exact
 * unless it overflows, where RN gives inf as it should.  W's bits are
 * read a word at a time (bits_at, any_below).
 */
double
rc__bz_to_double(const rc_bz *a, double *err)
{
	uint64_t m;
	int bits, q, s, inexact = 0;
	double v;

	if (a->n == 0) {
		*err = 0;
		return 0;
	}
	bits = LB * (a->n - 1) + limb_bits(a->w[a->n - 1]);
	q = LB * a->exp + bits - 53;
	if (q < -1074)
		q = -1074;
	s = q - LB * a->exp;		/* low bits of W to drop */
	if (s <= 0) {
		/* bits <= 53 here: W itself, scaled exactly */
		m = bits_at(a, 0, bits);
		v = rc__ldexp((double)m, LB * a->exp);
	} else {
		unsigned rnd = s - 1 < bits ? (unsigned)bits_at(a, s - 1, 1) :
		    0;
		int sticky = any_below(a, s - 1 < bits ? s - 1 : bits);

		m = s < bits ? bits_at(a, s, bits - s) : 0;
		inexact = rnd || sticky;
		if (rnd && (sticky || (m & 1)))
			m++;
		v = rc__ldexp((double)m, q);
	}
	if (a->neg)
		v = -v;
	if (!isfinite(v))
		*err = INFINITY;
	else
		*err = inexact ? rc__ldexp(1.0, q) : 0;
	return v;
}

/*
 * The nearest double v1, then the nearest double to the rest a - v1:
 * v1 + v2 is a's value to about 2^-106 relative, and the only error is
 * the second rounding (v1 + v2 needs no renormalizing: |v2| is at most
 * half an ulp of v1).  The rest fits a's storage plus a limb or two.
 */
xd
rc__bz_to_xd(const rc_bz *a)
{
	rc_limb w[RC_BZ_CAP(16)];
	rc_bz rest = { 0, 0, RC_BZ_CAP(16), 0, w };
	RC_BZ(hi, 0);
	double e1, e2, v1, v2;
	xd r;

	v1 = rc__bz_to_double(a, &e1);
	if (e1 == 0 || !isfinite(v1))
		return xd_dd(dd_d(v1), e1);
	rc__bz_set(&hi, v1);
	rc__bz_sub(&rest, a, &hi);
	v2 = rc__bz_to_double(&rest, &e2);
	r.hi = v1;
	r.lo = v2;
	r.e = e2;
	return r;
}

int
rc__bz_ilogb(const rc_bz *a)
{
	assert(a->n > 0);
	return LB * (a->exp + a->n - 1) + limb_bits(a->w[a->n - 1]) - 1;
}

/*
 * rc__bz_quot: only a t within err of DBL_MAX can be near it (err is a
 * few units of 2^-100 |t|); then num/den > DBL_MAX iff num - DBL_MAX den
 * has den's sign, and < -DBL_MAX iff num + DBL_MAX den has the opposite
 * one: degree 4, exact.
 */
int
rc__bz_quot(const rc_bz *num, const rc_bz *den, double *t, double *err)
{
	RC_BZ(m, 4);
	RC_BZ(z, 4);
	int sd = rc__bz_sign(den), sz;

	assert(sd != 0);
	if (rc__bz_sign(num) == 0) {
		*t = 0;
		*err = 0;
		return 0;
	}
	*t = rc__xe_to_double(rc__xe_div(rc__xe_bz(num), rc__xe_bz(den)), err);
	if (!isfinite(*t))
		return 1;
	if (rc__ge_bound(DBL_MAX, *err, fabs(*t)) == 1)
		return 0;
	rc__bz_mul_d(&m, den, *t > 0 ? DBL_MAX : -DBL_MAX);
	rc__bz_sub(&z, num, &m);
	sz = rc__bz_sign(&z) * sd;
	return *t > 0 ? sz > 0 : sz < 0;
}

/* z = a * 2^k: whole limbs by the exponent, the rest by a bit shift. */
void
rc__bz_scale(rc_bz *z, const rc_bz *a, int k)
{
	int q = k >= 0 ? k / LB : -((-k + LB - 1) / LB), r = k - LB * q, i;
	rc_limb carry = 0;

	rc__bz_copy(z, a);
	if (z->n == 0)
		return;
	z->exp += q;
	if (r == 0)
		return;
	assert(z->n + 1 <= z->cap);
	for (i = 0; i < z->n; i++) {
		rc_limb w = z->w[i];

		z->w[i] = (w << r) | carry;
		carry = w >> (LB - r);
	}
	z->w[z->n++] = carry;
	norm(z);
}

int
rc__bz_sign_surd(const rc_bz *x, const rc_bz *y, const rc_bz *w, rc_bz *t1,
    rc_bz *t2)
{
	int sx = rc__bz_sign(x), sy = rc__bz_sign(y);

	assert(rc__bz_sign(w) >= 0);
	if (sy == 0 || rc__bz_sign(w) == 0)
		return sx;
	if (sx == sy || sx == 0)
		return sy;
	/* opposite signs: |x| against |y| sqrt(w), by their squares */
	rc__bz_mul(t1, y, y);
	rc__bz_mul(t2, t1, w);		/* y^2 w */
	rc__bz_mul(t1, x, x);		/* x^2 */
	return rc__bz_cmp(t1, t2) * sx;
}

/* ------------------------------------------------------------------ */
/* xe: double-double with its own exponent. */

/* m to [1/2, 1), the exponent to match (exact scaling). */
static xe
xe_norm(xd m, int e)
{
	xe r;
	int k;

	if (m.hi == 0 && m.lo == 0) {
		r.m = m;
		r.e = 0;
		return r;
	}
	k = rc__expo(m.hi);
	r.m = xd_ldexp(m, -k);
	r.e = e + k;
	return r;
}

xe
rc__xe_bz(const rc_bz *a)
{
	rc_limb w[RC_BZ_CAP(16)];
	rc_bz s = { 0, 0, RC_BZ_CAP(16), 0, w };
	int k;

	if (a->n == 0)
		return xe_norm(xd_d(0), 0);
	k = rc__bz_ilogb(a);
	rc__bz_scale(&s, a, -k);
	return xe_norm(rc__bz_to_xd(&s), k);
}

xe
rc__xe_d(double x)
{
	int k;

	if (x == 0)
		return xe_norm(xd_d(0), 0);
	k = rc__expo(x);
	return xe_norm(xd_d(rc__ldexp(x, -k)), k);
}

xe
rc__xe_neg(xe a)
{
	a.m = xd_neg(a.m);
	return a;
}

/*
 * b brought to a's exponent: exact unless it drops below the subnormals
 * there, when the whole of it (less than 2^(b.e - a.e)) joins the bound.
 */
static xd
xe_align(xe b, int e)
{
	int s = b.e - e;

	if (b.m.hi == 0 && b.m.lo == 0)
		return b.m;
	if (s >= -900)
		return xd_ldexp(b.m, s);
	return xd_dd(dd_d(0), 0x1p-900);
}

xe
rc__xe_add(xe a, xe b)
{
	int e;

	if (a.m.hi == 0 && a.m.lo == 0 && a.m.e == 0)
		return b;
	if (b.m.hi == 0 && b.m.lo == 0 && b.m.e == 0)
		return a;
	e = a.e > b.e ? a.e : b.e;
	return xe_norm(xd_add(xe_align(a, e), xe_align(b, e)), e);
}

xe
rc__xe_mul(xe a, xe b)
{
	return xe_norm(xd_mul(a.m, b.m), a.e + b.e);
}

xe
rc__xe_div(xe a, xe b)
{
	return xe_norm(xd_div(a.m, b.m), a.e - b.e);
}

xe
rc__xe_sqrt(xe a)
{
	if (a.e % 2) {
		a.m = xd_ldexp(a.m, 1);
		a.e--;
	}
	return xe_norm(xd_sqrt(a.m), a.e / 2);
}

int
rc__xe_sign(xe a)
{
	int s = xd_sign(a.m);

	return s != 0 ? s : (a.m.hi == 0 && a.m.lo == 0 && a.m.e == 0) ? 0 : 2;
}

double
rc__xe_to_double(xe a, double *err)
{
	double e;
	double v = xd_to_double(a.m, a.e, &e);

	*err = isfinite(v) ? e : INFINITY;
	return v;
}

int
rc__xe_quad(const rc_bz *A, const rc_bz *B, const rc_bz *C,
    const rc_bz *disc, xe t[2])
{
	xe a = rc__xe_bz(A), b = rc__xe_bz(B), s, q;
	int sb = rc__bz_sign(B);

	assert(rc__bz_sign(A) > 0 && rc__bz_sign(disc) >= 0);
	if (rc__bz_sign(disc) == 0) {
		t[0] = rc__xe_div(rc__xe_neg(b), a);
		return 1;
	}
	s = rc__xe_sqrt(rc__xe_bz(disc));
	/* q = -(B + sign(B) s): the two terms never cancel */
	q = sb >= 0 ? rc__xe_neg(rc__xe_add(b, s)) : rc__xe_add(s,
	    rc__xe_neg(b));
	t[sb >= 0 ? 0 : 1] = rc__xe_div(q, a);
	t[sb >= 0 ? 1 : 0] = rc__bz_sign(C) == 0 ? rc__xe_d(0) :
	    rc__xe_div(rc__xe_bz(C), q);
	return 2;
}
