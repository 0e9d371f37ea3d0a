/*
 * bz.c: the exact arithmetic of bz.h.  Schoolbook algorithms on 32-bit
 * limbs; values are normalized so that the top limb is nonzero and the
 * lowest limb is nonzero (its zero limbs folded into exp), which keeps
 * the common case (a few doubles of similar size) at a few limbs.
 */
#include <assert.h>
#include <math.h>
#include <string.h>

#include "internal.h"
#include "bz.h"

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
		z->exp += 32 * lo;
	}
	if (z->n == 0) {
		z->neg = 0;
		z->exp = 0;
	}
}

void
rc__bz_set(rc_bz *z, double x)
{
	uint64_t b, m;
	int e;

	assert(isfinite(x) && z->cap >= 2);
	memcpy(&b, &x, sizeof b);
	e = (int)((b >> 52) & 0x7ff);
	m = b & 0xfffffffffffffull;
	if (e == 0)
		e = 1;		/* subnormal: m * 2^-1074 */
	else
		m |= 1ull << 52;
	z->neg = (int)(b >> 63) && m != 0;
	z->exp = e - 1075;
	z->w[0] = (uint32_t)m;
	z->w[1] = (uint32_t)(m >> 32);
	z->n = 2;
	norm(z);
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

/* Limb k of the magnitude of a times 2^s (s >= 0). */
static uint32_t
limb(const rc_bz *a, int s, int k)
{
	int q = s / 32, r = s % 32, i = k - q;
	uint32_t hi = i >= 0 && i < a->n ? a->w[i] : 0;
	uint32_t lo = i - 1 >= 0 && i - 1 < a->n ? a->w[i - 1] : 0;

	if (r == 0)
		return hi;
	return (uint32_t)(hi << r) | (lo >> (32 - r));
}

/* Limbs of a times 2^s. */
static int
len(const rc_bz *a, int s)
{
	return a->n == 0 ? 0 : a->n + (s + 31) / 32;
}

/* Compare |a| 2^sa with |b| 2^sb. */
static int
cmp_mag(const rc_bz *a, int sa, const rc_bz *b, int sb)
{
	int k = len(a, sa) > len(b, sb) ? len(a, sa) : len(b, sb);

	while (k-- > 0) {
		uint32_t x = limb(a, sa, k), y = limb(b, sb, k);

		if (x != y)
			return x < y ? -1 : 1;
	}
	return 0;
}

/* z = a + (sub ? -b : b), no aliasing. */
static void
addsub(rc_bz *z, const rc_bz *a, const rc_bz *b, int sub)
{
	int bneg = b->neg ^ sub, e, sa, sb, n, k, c;
	const rc_bz *x, *y;
	int sx, sy;
	uint64_t carry = 0;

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
	sa = a->exp - e;
	sb = b->exp - e;
	n = (len(a, sa) > len(b, sb) ? len(a, sa) : len(b, sb)) + 1;
	assert(n <= z->cap);
	z->exp = e;
	if (a->neg == bneg) {
		for (k = 0; k < n; k++) {
			carry += (uint64_t)limb(a, sa, k) + limb(b, sb, k);
			z->w[k] = (uint32_t)carry;
			carry >>= 32;
		}
		z->neg = a->neg;
	} else {
		/* |x| >= |y|: z = x - y, with x's sign */
		c = cmp_mag(a, sa, b, sb);
		if (c == 0) {
			z->n = 0;
			norm(z);
			return;
		}
		x = c > 0 ? a : b;
		y = c > 0 ? b : a;
		sx = c > 0 ? sa : sb;
		sy = c > 0 ? sb : sa;
		z->neg = c > 0 ? a->neg : bneg;
		for (k = 0; k < n; k++) {
			uint64_t d = (uint64_t)limb(x, sx, k) -
			    limb(y, sy, k) - carry;

			z->w[k] = (uint32_t)d;
			carry = (d >> 32) & 1;
		}
	}
	z->n = n;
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
		uint64_t carry = 0;

		for (j = 0; j < b->n; j++) {
			carry += (uint64_t)a->w[i] * b->w[j] + z->w[i + j];
			z->w[i + j] = (uint32_t)carry;
			carry >>= 32;
		}
		for (j = i + b->n; carry; j++) {
			carry += z->w[j];
			z->w[j] = (uint32_t)carry;
			carry >>= 32;
		}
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
	int e, sa, sb, c;

	if (a->neg != b->neg || a->n == 0 || b->n == 0) {
		int x = rc__bz_sign(a), y = rc__bz_sign(b);

		return x != y ? (x > y) - (x < y) : 0;
	}
	e = a->exp < b->exp ? a->exp : b->exp;
	sa = a->exp - e;
	sb = b->exp - e;
	c = cmp_mag(a, sa, b, sb);
	return a->neg ? -c : c;
}

/* Bit i of W. */
static unsigned
bit(const rc_bz *a, int i)
{
	return i >= 0 && i / 32 < a->n ? (a->w[i / 32] >> (i % 32)) & 1 : 0;
}

/*
 * Round to nearest even, once.  q is the weight of the last kept bit:
 * 53 bits below the top, but never below 2^-1074 (the subnormals'
 * spacing); the bits under it give the round bit and the sticky bit.
 * The kept integer m <= 2^53 converts exactly, and m * 2^q is exact
 * unless it overflows, where RN gives inf as it should.
 */
double
rc__bz_to_double(const rc_bz *a, double *err)
{
	uint64_t m = 0;
	int bits, q, s, i, inexact = 0;
	unsigned rnd = 0, sticky = 0;
	double v;

	if (a->n == 0) {
		*err = 0;
		return 0;
	}
	bits = 32 * (a->n - 1);
	for (i = 0; i < 32 && (a->w[a->n - 1] >> i) != 0; i++)
		;
	bits += i;
	q = a->exp + bits - 53;
	if (q < -1074)
		q = -1074;
	s = q - a->exp;			/* low bits of W to drop */
	if (s <= 0) {
		for (i = bits - 1; i >= 0; i--)
			m = (m << 1) | bit(a, i);
		v = ldexp((double)m, a->exp);
	} else {
		for (i = bits - 1; i >= s; i--)
			m = (m << 1) | bit(a, i);
		rnd = bit(a, s - 1);
		for (i = 0; i < s - 1 && !sticky; i++)
			sticky = bit(a, i);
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

/*
 * The nearest double v1, then the nearest double to the rest a - v1:
 * v1 + v2 is a's value to about 2^-106 relative, and the only error is
 * the second rounding (v1 + v2 needs no renormalizing: |v2| is at most
 * half an ulp of v1).  The rest fits a's storage plus a limb or two.
 */
xd
rc__bz_to_xd(const rc_bz *a)
{
	uint32_t w[RC_BZ_CAP(16)];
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
	int k = 0;

	assert(a->n > 0);
	while (k < 32 && (a->w[a->n - 1] >> k) != 0)
		k++;
	return a->exp + 32 * (a->n - 1) + k - 1;
}

void
rc__bz_scale(rc_bz *z, const rc_bz *a, int k)
{
	rc__bz_copy(z, a);
	if (z->n)
		z->exp += k;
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
