/*
 * big.c: arbitrary-precision integers and rationals (see big.h).
 *
 * Sign and magnitude; the magnitude is n 32-bit limbs, least significant
 * first, with no zero limb on top, so that zero is n == 0 and every
 * value has one representation.  Products and carries are computed in
 * uint64_t, which holds (2^32-1)^2 + 2·(2^32-1) exactly.
 *
 * Results are built in fresh storage or in place in an order that never
 * reads a limb already written, so outputs may alias inputs; an
 * allocation is always done before the output is touched, so a failure
 * leaves it as it was.
 */
#include <assert.h>
#include <float.h>
#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "big.h"

/* The conversions read the fields of an IEEE 754 binary64. */
_Static_assert(sizeof(double) == sizeof(uint64_t) && DBL_MANT_DIG == 53 &&
    DBL_MAX_EXP == 1024 && DBL_MIN_EXP == -1021, "double is not binary64");

#define LIMB_BITS 32
#define LIMB_MAX 0xFFFFFFFFu
#define TEN9 1000000000u	/* the largest power of ten in a limb */
#define FIVE13 1220703125u	/* and of five */

/* Double words for the gcd (GCC's and Clang's, as lib/bz.h uses). */
__extension__ typedef unsigned __int128 u128;
__extension__ typedef __int128 i128;

#ifdef BIG_TEST_ALLOC
/*
 * Test builds only: allocations left before each one fails (negative:
 * never), so that a test can fail every allocation of an operation in
 * turn and see BIG_ENOMEM each time.
 */
long big_test_alloc_left = -1;
#endif

/* The one allocator: realloc of bytes, NULL on failure or on overflow. */
static void *
xrealloc(void *p, size_t count, size_t size)
{
	if (count == 0)
		count = 1;
	if (count > SIZE_MAX / size)
		return NULL;
#ifdef BIG_TEST_ALLOC
	if (big_test_alloc_left == 0)
		return NULL;
	if (big_test_alloc_left > 0)
		big_test_alloc_left--;
#endif
	return realloc(p, count * size);
}

/* Room for n limbs in a; on failure a is unchanged. */
static int
grow(big *a, size_t n)
{
	uint32_t *d;

	if (n <= a->cap)
		return BIG_OK;
	d = xrealloc(a->d, n, sizeof *d);
	if (d == NULL)
		return BIG_ENOMEM;
	a->d = d;
	a->cap = n;
	return BIG_OK;
}

/* Drop zero limbs from the top, restoring the one representation. */
static void
trim(big *a)
{
	while (a->n > 0 && a->d[a->n - 1] == 0)
		a->n--;
	if (a->n == 0)
		a->neg = 0;
}

/* Give r the limbs d (n of them, cap allocated), freeing r's own. */
static void
adopt(big *r, uint32_t *d, size_t n, size_t cap, int neg)
{
	free(r->d);
	r->d = d;
	r->n = n;
	r->cap = cap;
	r->neg = neg;
	trim(r);
}

/* Leading zero bits of a nonzero limb (the normalization of big_divmod):
   the instruction under GCC and Clang, else bit by bit. */
static int
clz32(uint32_t x)
{
	assert(x != 0);
#if defined(__GNUC__) || defined(__clang__)
	return __builtin_clz(x) - (int)(CHAR_BIT * sizeof(unsigned) - 32);
#else
	{
		int n = 0;

		while (!(x & 0x80000000u)) {
			x <<= 1;
			n++;
		}
		return n;
	}
#endif
}

/* An empty integer, zero; allocates nothing, so it cannot fail. */
void
big_init(big *a)
{
	a->d = NULL;
	a->n = 0;
	a->cap = 0;
	a->neg = 0;
}

/* Release a's limbs; a is zero again and may be reused. */
void
big_free(big *a)
{
	free(a->d);
	big_init(a);
}

/* r = a. */
int
big_copy(big *r, const big *a)
{
	if (r == a)
		return BIG_OK;
	if (grow(r, a->n))
		return BIG_ENOMEM;
	if (a->n > 0)
		memcpy(r->d, a->d, a->n * sizeof *a->d);
	r->n = a->n;
	r->neg = a->neg;
	return BIG_OK;
}

/* r = the magnitude v, with sign neg. */
static int
set_u64(big *r, uint64_t v, int neg)
{
	if (grow(r, 2))
		return BIG_ENOMEM;
	r->d[0] = (uint32_t)v;
	r->d[1] = (uint32_t)(v >> 32);
	r->n = 2;
	r->neg = neg;
	trim(r);
	return BIG_OK;
}

/* r = v; INT64_MIN too (its magnitude is taken in unsigned). */
int
big_set_i64(big *r, int64_t v)
{
	uint64_t m = v < 0 ? 0 - (uint64_t)v : (uint64_t)v;

	return set_u64(r, m, v < 0);
}

/* r = -a. */
int
big_neg(big *r, const big *a)
{
	if (big_copy(r, a))
		return BIG_ENOMEM;
	r->neg = r->n > 0 ? !r->neg : 0;
	return BIG_OK;
}

/* -1, 0 or 1 as |a| <, =, > |b|. */
int
big_cmpabs(const big *a, const big *b)
{
	size_t i;

	if (a->n != b->n)
		return a->n < b->n ? -1 : 1;
	for (i = a->n; i-- > 0;)
		if (a->d[i] != b->d[i])
			return a->d[i] < b->d[i] ? -1 : 1;
	return 0;
}

/* -1, 0 or 1 as a <, =, > b. */
int
big_cmp(const big *a, const big *b)
{
	int c;

	if (a->neg != b->neg)
		return a->neg ? -1 : 1;
	c = big_cmpabs(a, b);
	return a->neg ? -c : c;
}

/* -1, 0 or 1: the sign of a. */
int
big_sign(const big *a)
{
	return a->n == 0 ? 0 : a->neg ? -1 : 1;
}


long double
big_top_ld(const big *a, long *e)
{
	long double m = 0;
	size_t i, lo = a->n > 3 ? a->n - 3 : 0;

	for (i = a->n; i > lo; i--)
		m = m * 4294967296.0L + a->d[i - 1];
	*e = (long)(LIMB_BITS * lo);
	return a->neg ? -m : m;
}

/*
 * r = a + b with b's sign taken as bneg: the one routine behind add and
 * sub.  Limb i of the result is written after limb i of the inputs is
 * read, so r may be a or b.
 */
static int
addsub(big *r, const big *a, const big *b, int bneg)
{
	const big *x = a, *y = b;
	uint64_t t;
	size_t i;
	int neg = a->neg, c;

	if (a->neg == bneg) {
		if (x->n < y->n) {
			x = b;
			y = a;
		}
		if (grow(r, x->n + 1))
			return BIG_ENOMEM;
		for (i = 0, t = 0; i < x->n; i++) {
			t += (uint64_t)x->d[i] + (i < y->n ? y->d[i] : 0);
			r->d[i] = (uint32_t)t;
			t >>= 32;
		}
		r->d[x->n] = (uint32_t)t;
		r->n = x->n + 1;
	} else {
		c = big_cmpabs(a, b);
		if (c < 0) {
			x = b;
			y = a;
			neg = bneg;
		}
		if (grow(r, x->n))
			return BIG_ENOMEM;
		/* t is the borrow: 1 when the last limb went below 0 */
		for (i = 0, t = 0; i < x->n; i++) {
			uint64_t s = (uint64_t)x->d[i] -
			    (i < y->n ? y->d[i] : 0) - t;

			r->d[i] = (uint32_t)s;
			t = s >> 63;
		}
		r->n = x->n;
	}
	r->neg = neg;
	trim(r);
	return BIG_OK;
}

/* r = a + b. */
int
big_add(big *r, const big *a, const big *b)
{
	return addsub(r, a, b, b->neg);
}

/* r = a - b. */
int
big_sub(big *r, const big *a, const big *b)
{
	return addsub(r, a, b, b->n > 0 ? !b->neg : 0);
}

/* Limbs of an aliased product built on the stack (big_mul), beyond
   them in fresh storage. */
#define MUL_STACK 64

/* d[0..na+nb-1] = a·b, schoolbook (d zeroed here). */
static void
mul_limbs(uint32_t *d, const uint32_t *a, size_t na, const uint32_t *b,
    size_t nb)
{
	size_t i, j;

	memset(d, 0, (na + nb) * sizeof *d);
	for (i = 0; i < na; i++) {
		uint64_t t = 0;

		for (j = 0; j < nb; j++) {
			t += (uint64_t)a[i] * b[j] + d[i + j];
			d[i + j] = (uint32_t)t;
			t >>= 32;
		}
		d[i + nb] = (uint32_t)t;
	}
}

/*
 * r = a·b, schoolbook.  Into r's own limbs, grown if need be, so that a
 * result reused from one exercise to the next allocates nothing.  When
 * r is a or b the product is built apart first: on the stack up to
 * MUL_STACK limbs (the squares of the exact engine's comparisons, every
 * few operations), then copied, and grown into only after, so that a
 * failed allocation leaves r as it was; beyond that in fresh limbs
 * that r adopts.
 */
int
big_mul(big *r, const big *a, const big *b)
{
	uint32_t stack[MUL_STACK], *d;
	size_t n;
	int alias = r == a || r == b, neg = a->neg ^ b->neg;

	if (a->n == 0 || b->n == 0) {
		r->n = 0;
		r->neg = 0;
		return BIG_OK;
	}
	n = a->n + b->n;
	if (n < a->n)
		return BIG_ENOMEM;
	if (!alias) {
		if (grow(r, n))
			return BIG_ENOMEM;
		mul_limbs(r->d, a->d, a->n, b->d, b->n);
	} else if (n <= MUL_STACK) {
		mul_limbs(stack, a->d, a->n, b->d, b->n);
		if (grow(r, n))
			return BIG_ENOMEM;
		memcpy(r->d, stack, n * sizeof *d);
	} else {
		if ((d = xrealloc(NULL, n, sizeof *d)) == NULL)
			return BIG_ENOMEM;
		mul_limbs(d, a->d, a->n, b->d, b->n);
		adopt(r, d, n, n, neg);
		return BIG_OK;
	}
	r->n = n;
	r->neg = neg;
	trim(r);
	return BIG_OK;
}

/* |a| = |a|·m + add in place; a's sign is kept (0 stays positive). */
static int
mul_small(big *a, uint32_t m, uint32_t add)
{
	uint64_t t = add;
	size_t i;

	if (grow(a, a->n + 1))
		return BIG_ENOMEM;
	for (i = 0; i < a->n; i++) {
		t += (uint64_t)a->d[i] * m;
		a->d[i] = (uint32_t)t;
		t >>= 32;
	}
	a->d[a->n++] = (uint32_t)t;
	trim(a);
	return BIG_OK;
}

/* |a| = floor(|a| / m) in place; returns |a| mod m.  Cannot fail. */
static uint32_t
div_small(big *a, uint32_t m)
{
	uint64_t t = 0;
	size_t i;

	assert(m != 0);
	for (i = a->n; i-- > 0;) {
		t = t << 32 | a->d[i];
		a->d[i] = (uint32_t)(t / m);
		t %= m;
	}
	trim(a);
	return (uint32_t)t;
}

/* |a| mod m, a untouched. */
static uint32_t
mod_small(const big *a, uint32_t m)
{
	uint64_t t = 0;
	size_t i;

	for (i = a->n; i-- > 0;)
		t = (t << 32 | a->d[i]) % m;
	return (uint32_t)t;
}

uint32_t
big_rem_u32(const big *a, uint32_t m)
{
	assert(m != 0);
	return mod_small(a, m);
}

uint32_t
big_div_u32(big *a, uint32_t m)
{
	uint32_t r = div_small(a, m);

	if (a->n == 0)
		a->neg = 0;
	return r;
}

/*
 * Knuth's algorithm D (TAOCP 4.3.1; the shape of Hacker's Delight's
 * divmnu): u has m + 1 limbs (u[m] spare), v has n >= 2 limbs and its top
 * bit set (normalized), m >= n.  Leaves the quotient's m - n + 1 limbs in
 * q and the remainder in u[0..n-1].  The estimate qhat from the top two
 * limbs of u over the top limb of v is at most 2 too big once corrected
 * with v's second limb, and at most 1 too big after: the rare
 * overshoot is repaired by adding v back.
 */
static void
divknuth(uint32_t *q, uint32_t *u, size_t m, const uint32_t *v, size_t n)
{
	const uint64_t base = (uint64_t)1 << 32;
	size_t i, j;

	for (j = m - n + 1; j-- > 0;) {
		uint64_t num = (uint64_t)u[j + n] << 32 | u[j + n - 1];
		uint64_t qhat = num / v[n - 1], rhat = num % v[n - 1];
		uint64_t carry = 0, borrow = 0, t;

		while (qhat >= base ||
		    qhat * v[n - 2] > (rhat << 32 | u[j + n - 2])) {
			qhat--;
			rhat += v[n - 1];
			if (rhat >= base)
				break;
		}
		/* u[j..j+n] -= qhat·v */
		for (i = 0; i < n; i++) {
			uint64_t p = qhat * v[i] + carry;

			carry = p >> 32;
			t = (uint64_t)u[i + j] - (uint32_t)p - borrow;
			u[i + j] = (uint32_t)t;
			borrow = t >> 63;
		}
		t = (uint64_t)u[j + n] - carry - borrow;
		u[j + n] = (uint32_t)t;
		if (t >> 63) {
			/* qhat was one too big: add v back */
			qhat--;
			for (i = 0, carry = 0; i < n; i++) {
				t = (uint64_t)u[i + j] + v[i] + carry;
				u[i + j] = (uint32_t)t;
				carry = t >> 32;
			}
			u[j + n] += (uint32_t)carry;
		}
		q[j] = (uint32_t)qhat;
	}
}

/*
 * Truncating division, as C's / and %: q = a / b rounded toward zero,
 * rem = a - q·b, so rem has a's sign and |rem| < |b|.  Either output may
 * be NULL; they must not be the same big.  b != 0 is a precondition.
 * Quotient and remainder are built apart from a and b, in stack buffers
 * for a dividend of at most DIV_STACK limbs (then copied into the
 * outputs' own storage, so that a value reused allocates nothing), else
 * in fresh limbs that the outputs adopt; so they may alias a or b, and
 * a failure changes neither.  One function: the long division's
 * normalization, its buffers and the quotient digits' carries are shared
 * by every step, which read top to bottom is Knuth's algorithm D.
 */
#define DIV_STACK 64

int
big_divmod(big *q, big *rem, const big *a, const big *b)
{
	uint32_t su[DIV_STACK + 1], sv[DIV_STACK], sq[DIV_STACK];
	uint32_t *u = NULL, *v = NULL, *qd = NULL;
	size_t m = a->n, n = b->n, i;
	int s, qneg = a->neg ^ b->neg, aneg = a->neg;

	assert(b->n > 0 && "big_divmod: division by zero");
	assert(q == NULL || q != rem);
	if (big_cmpabs(a, b) < 0) {
		if (rem != NULL && big_copy(rem, a))
			return BIG_ENOMEM;
		if (q != NULL) {
			q->n = 0;
			q->neg = 0;
		}
		return BIG_OK;
	}
	if (m > DIV_STACK) {
		u = xrealloc(NULL, m + 1, sizeof *u);
		v = xrealloc(NULL, n, sizeof *v);
		qd = xrealloc(NULL, m - n + 1, sizeof *qd);
		if (u == NULL || v == NULL || qd == NULL) {
			free(u);
			free(v);
			free(qd);
			return BIG_ENOMEM;
		}
	} else {
		u = su;
		v = sv;
		qd = sq;
	}
	if (n == 1) {
		uint64_t t = 0;

		for (i = m; i-- > 0;) {
			t = t << 32 | a->d[i];
			qd[i] = (uint32_t)(t / b->d[0]);
			t %= b->d[0];
		}
		u[0] = (uint32_t)t;
	} else {
		/* normalize: shift both so that v's top bit is set */
		s = clz32(b->d[n - 1]);
		for (i = n; i-- > 1;)
			v[i] = b->d[i] << s |
			    (s ? b->d[i - 1] >> (LIMB_BITS - s) : 0);
		v[0] = b->d[0] << s;
		u[m] = s ? a->d[m - 1] >> (LIMB_BITS - s) : 0;
		for (i = m; i-- > 1;)
			u[i] = a->d[i] << s |
			    (s ? a->d[i - 1] >> (LIMB_BITS - s) : 0);
		u[0] = a->d[0] << s;
		divknuth(qd, u, m, v, n);
		for (i = 0; i < n; i++)
			u[i] = u[i] >> s |
			    (s ? u[i + 1] << (LIMB_BITS - s) : 0);
	}
	if (u != su) {
		free(v);
		if (q != NULL)
			adopt(q, qd, m - n + 1, m - n + 1, qneg);
		else
			free(qd);
		if (rem != NULL)
			adopt(rem, u, n, m + 1, aneg);
		else
			free(u);
		return BIG_OK;
	}
	/* a and b are read: the outputs may be grown (both before either
	   is written, so that a failure changes neither) and filled */
	if ((q != NULL && grow(q, m - n + 1)) || (rem != NULL && grow(rem, n)))
		return BIG_ENOMEM;
	if (q != NULL) {
		memcpy(q->d, qd, (m - n + 1) * sizeof *qd);
		q->n = m - n + 1;
		q->neg = qneg;
		trim(q);
	}
	if (rem != NULL) {
		memcpy(rem->d, u, n * sizeof *u);
		rem->n = n;
		rem->neg = aneg;
		trim(rem);
	}
	return BIG_OK;
}

/* |a| < 2^64 as an integer */
static uint64_t
to_u64(const big *a)
{
	return a->n == 0 ? 0 : a->n == 1 ? a->d[0] :
	    (uint64_t)a->d[1] << 32 | a->d[0];
}

/* Trailing zero bits of x != 0: the instruction under GCC and Clang,
   else a byte at a time, then a bit. */
static int
ctz64(uint64_t x)
{
	assert(x != 0);
#if defined(__GNUC__) || defined(__clang__)
	return __builtin_ctzll(x);
#else
	{
		int n = 0;

		while (!(x & 0xFF)) {
			x >>= 8;
			n += 8;
		}
		while (!(x & 1)) {
			x >>= 1;
			n++;
		}
		return n;
	}
#endif
}

/* gcd of two words, gcd(0, y) = y: the binary algorithm on registers
   (Stein; TAOCP 4.5.2 algorithm B). */
static uint64_t
gcd_u64(uint64_t x, uint64_t y)
{
	int k;

	if (x == 0 || y == 0)
		return x | y;
	k = ctz64(x | y);
	x >>= ctz64(x);
	while (y) {
		y >>= ctz64(y);
		if (x > y) {
			uint64_t t = x;

			x = y;
			y = t;
		}
		y -= x;
	}
	return x << k;
}

/* 64 bits of |a| from bit pos up: floor(|a| / 2^pos) mod 2^64. */
static uint64_t
bits64_at(const big *a, size_t pos)
{
	size_t w = pos / LIMB_BITS, i;
	int s = (int)(pos % LIMB_BITS);
	uint64_t v = 0;
	uint32_t l[3];

	for (i = 0; i < 3; i++)
		l[i] = w + i < a->n ? a->d[w + i] : 0;
	v = (uint64_t)l[1] << 32 | l[0];
	if (s)
		v = v >> s | (uint64_t)l[2] << (64 - s);
	return v;
}

/* |x| mod y for 0 < y < 2^64: one pass, as mod_small. */
static uint64_t
mod_u64(const big *x, uint64_t y)
{
	u128 t = 0;
	size_t i;

	assert(y != 0);
	for (i = x->n; i-- > 0;)
		t = (t << 32 | x->d[i]) % y;
	return (uint64_t)t;
}

/*
 * One step of Lehmer's algorithm (TAOCP 4.5.2 algorithm L, in the form
 * of HAC 14.57 with Collins's test) on x >= y > 0: the quotients of
 * Euclid's algorithm on the top LEHMER_BITS bits of x (and the same
 * bits of y), taken while the two bounds (xh + A)/(yh + C) and
 * (xh + B)/(yh + D) agree, are those of x and y themselves, so the
 * cofactors A, B, C, D they build take x, y to A x + B y, C x + D y,
 * two consecutive remainders.  Returns 0 with the matrix in m[] when at
 * least one quotient was found, -1 when none was (then the caller does
 * one division step).  With xh < 2^61 every cofactor, and every
 * intermediate sum, stays below 2^62 in magnitude.
 */
#define LEHMER_BITS 61
static int
lehmer_matrix(const big *x, const big *y, int64_t m[4])
{
	size_t bits = big_bits(x);
	size_t pos = bits > LEHMER_BITS ? bits - LEHMER_BITS : 0;
	int64_t xh = (int64_t)bits64_at(x, pos), yh = (int64_t)bits64_at(y, pos);
	int64_t A = 1, B = 0, C = 0, D = 1, q, t;

	assert(big_cmpabs(x, y) >= 0 && y->n > 0);
	while (yh + C != 0 && yh + D != 0) {
		q = (xh + A) / (yh + C);
		if (q != (xh + B) / (yh + D))
			break;
		t = A - q * C;
		A = C;
		C = t;
		t = B - q * D;
		B = D;
		D = t;
		t = xh - q * yh;
		xh = yh;
		yh = t;
	}
	if (B == 0)
		return -1;
	m[0] = A;
	m[1] = B;
	m[2] = C;
	m[3] = D;
	return 0;
}

/* (x, y) = (m0 x + m1 y, m2 x + m3 y) in place, limb by limb; y has
   room for x->n limbs.  Both results are known to be >= 0. */
static void
lehmer_apply(big *x, big *y, const int64_t m[4])
{
	i128 s = 0, t = 0;
	size_t i, n = x->n;

	for (i = y->n; i < n; i++)
		y->d[i] = 0;
	for (i = 0; i < n; i++) {
		i128 xi = x->d[i], yi = y->d[i];

		s += m[0] * xi + m[1] * yi;
		t += m[2] * xi + m[3] * yi;
		x->d[i] = (uint32_t)(s & LIMB_MAX);
		y->d[i] = (uint32_t)(t & LIMB_MAX);
		/* exact divisions: floor(s / 2^32) without a signed shift */
		s = (s - (s & LIMB_MAX)) / ((i128)1 << 32);
		t = (t - (t & LIMB_MAX)) / ((i128)1 << 32);
	}
	assert(s == 0 && t == 0);
	y->n = n;
	trim(x);
	trim(y);
}

/*
 * r = gcd(|a|, |b|): Lehmer's algorithm on two copies while the larger
 * has more than 64 bits, a division step where its matrix is trivial
 * (the quotient is too large for the leading words), then the binary
 * algorithm in registers.  Each Lehmer step removes about 30 bits at
 * the cost of one pass over the limbs.
 */
int
big_gcd(big *r, const big *a, const big *b)
{
	big x, y, t;
	int64_t m[4];
	int st = BIG_ENOMEM;

	big_init(&x);
	big_init(&y);
	if (big_cmpabs(a, b) < 0) {
		const big *c = a;

		a = b;
		b = c;
	}
	/* |a| >= |b| */
	if (b->n > 0 && b->n <= 2) {
		/* one pass: |a| mod b fits in registers (so no copies) */
		uint64_t v = to_u64(b);

		st = set_u64(r, gcd_u64(v, a->n <= 2 ? to_u64(a) :
		    mod_u64(a, v)), 0);
		goto out;
	}
	if (big_copy(&x, a) || big_copy(&y, b) || grow(&y, x.n))
		goto out;
	x.neg = y.neg = 0;
	while (x.n > 2 && y.n > 0) {
		if (y.n <= 2) {
			/* one pass: x mod y fits in registers */
			uint64_t v = to_u64(&y);

			(void)set_u64(&x, gcd_u64(v, mod_u64(&x, v)), 0);
			y.n = 0;
			break;
		}
		if (lehmer_matrix(&x, &y, m) == 0)
			lehmer_apply(&x, &y, m);
		else {
			/* x mod y, then swap: |rem| < |y| */
			if (big_divmod(NULL, &x, &x, &y))
				goto out;
			t = x;
			x = y;
			y = t;
		}
	}
	if (y.n > 0 && set_u64(&x, gcd_u64(to_u64(&x), to_u64(&y)), 0))
		goto out;	/* cannot fail: x has room for 2 limbs */
	t = *r;
	*r = x;
	x = t;
	st = BIG_OK;
out:
	big_free(&x);
	big_free(&y);
	return st;
}

/* r = a·2^bits, top limb first so that r may be a. */
int
big_shl(big *r, const big *a, size_t bits)
{
	size_t w = bits / LIMB_BITS, n = a->n, i;
	int s = (int)(bits % LIMB_BITS);

	if (n == 0) {
		r->n = 0;
		r->neg = 0;
		return BIG_OK;
	}
	if (bits == 0 && r == a)
		return BIG_OK;
	if (n + w + 1 < n || grow(r, n + w + 1))
		return BIG_ENOMEM;
	/* after grow: if r is a, a->d is the new array */
	r->d[n + w] = s ? a->d[n - 1] >> (LIMB_BITS - s) : 0;
	for (i = n; i-- > 0;)
		r->d[i + w] = a->d[i] << s |
		    (s && i > 0 ? a->d[i - 1] >> (LIMB_BITS - s) : 0);
	for (i = 0; i < w; i++)
		r->d[i] = 0;
	r->n = n + w + 1;
	r->neg = a->neg;
	trim(r);
	return BIG_OK;
}

/*
 * r = a / 2^bits truncated toward zero (the magnitude is shifted, the
 * sign kept), like big_divmod by a power of two; bottom limb first so
 * that r may be a.
 */
int
big_shr(big *r, const big *a, size_t bits)
{
	size_t w = bits / LIMB_BITS, n = a->n, i;
	int s = (int)(bits % LIMB_BITS);

	if (bits == 0 && r == a)
		return BIG_OK;
	if (w >= n) {
		r->n = 0;
		r->neg = 0;
		return BIG_OK;
	}
	if (grow(r, n - w))
		return BIG_ENOMEM;
	for (i = 0; i + w < n; i++)
		r->d[i] = a->d[i + w] >> s |
		    (s && i + w + 1 < n ? a->d[i + w + 1] << (LIMB_BITS - s) : 0);
	r->n = n - w;
	r->neg = a->neg;
	trim(r);
	return BIG_OK;
}

/*
 * r = floor(sqrt(a)) for a >= 0 (a precondition); *exact (if not NULL)
 * = 1 when a is a perfect square.  Newton's iteration x' = (x + a/x)/2
 * from x = 2^ceil(bits/2) >= sqrt(a) decreases strictly until it reaches
 * floor(sqrt(a)), where the next step does not decrease: stop there.
 */
int
big_sqrt(big *r, int *exact, const big *a)
{
	big x, y, t;
	int st = BIG_ENOMEM;

	assert(a->neg == 0 && "big_sqrt: negative argument");
	big_init(&x);
	big_init(&y);
	if (a->n > 0 && (big_set_i64(&x, 1) ||
	    big_shl(&x, &x, (big_bits(a) + 1) / 2)))
		goto out;
	while (x.n > 0) {
		if (big_divmod(&y, NULL, a, &x) || big_add(&y, &y, &x) ||
		    big_shr(&y, &y, 1))
			goto out;
		if (big_cmp(&y, &x) >= 0)
			break;
		t = x;
		x = y;
		y = t;
	}
	if (exact != NULL) {
		if (big_mul(&y, &x, &x))
			goto out;
		*exact = big_cmp(&y, a) == 0;
	}
	t = *r;
	*r = x;
	x = t;
	st = BIG_OK;
out:
	big_free(&x);
	big_free(&y);
	return st;
}

/* The digits "00" to "99", for writing two at a time. */
static const char two_digits[] =
    "00010203040506070809101112131415161718192021222324252627282930"
    "31323334353637383940414243444546474849505152535455565758596061"
    "62636465666768697071727374757677787980818283848586878889909192"
    "93949596979899";

/* The nine digits of c < 10^9, zeros in front, ending before p. */
static char *
nine_digits(char *p, uint32_t c)
{
	int k;

	for (k = 0; k < 4; k++) {
		p -= 2;
		memcpy(p, two_digits + 2 * (c % 100), 2);
		c /= 100;
	}
	*--p = (char)('0' + c);
	return p;
}

/*
 * 10^19, the largest power of ten in a 64-bit word, and its reciprocal
 * for Moeller and Granlund's division of a two-word number by a
 * one-word constant ("Improved division by invariant integers", IEEE
 * Trans. Computers 60 (2011), algorithm 4): DEC_V = floor((2^128 - 1)
 * / 10^19) - 2^64.  10^19 > 2^63 is normalized as the algorithm needs.
 */
#define DEC_D UINT64_C(10000000000000000000)
#define DEC_V UINT64_C(0xd83c94fb6d2ac34a)

/* (u1 2^64 + u0) / DEC_D for u1 < DEC_D: the quotient, *r the remainder;
   two multiplications instead of a 128-bit division call. */
static uint64_t
div_dec(uint64_t u1, uint64_t u0, uint64_t *r)
{
	u128 q = (u128)DEC_V * u1 + ((u128)u1 << 64 | u0);
	uint64_t q1 = (uint64_t)(q >> 64) + 1, q0 = (uint64_t)q, rr;

	rr = u0 - q1 * DEC_D;
	if (rr > q0) {
		q1--;
		rr += DEC_D;
	}
	if (rr >= DEC_D) {
		q1++;
		rr -= DEC_D;
	}
	*r = rr;
	return q1;
}

/* Limbs of a converted on the stack by big_to_dec_buf, beyond them in
   scratch from malloc. */
#define DEC_STACK_LIMBS 64

/*
 * The decimal digits of the magnitude q[0..n-1] (32-bit limbs), written
 * backwards ending just before end, which has room for 10 n + 20 chars
 * before it (19 a pass, the last pass padded with zeros); returns their
 * count (1 for zero, no leading zeros).  x is scratch of (n + 1)/2
 * words, q read as 64-bit words there.  Nineteen digits a division pass
 * by 10^19: a quarter of the word steps of passes by 10^9 over 32-bit
 * limbs, each step two multiplications (div_dec).
 */
static size_t
dec_digits(char *end, const uint32_t *q, size_t n, uint64_t *x)
{
	size_t i, m = (n + 1) / 2;
	char *p = end;

	for (i = 0; i < m; i++)
		x[i] = (uint64_t)q[2 * i] | (2 * i + 1 < n ?
		    (uint64_t)q[2 * i + 1] << 32 : 0);
	while (m > 0 && x[m - 1] == 0)
		m--;
	do {
		uint64_t rem = 0;

		for (i = m; i-- > 0;)
			x[i] = div_dec(rem, x[i], &rem);
		while (m > 0 && x[m - 1] == 0)
			m--;
		/* 19 digits: two runs of nine, then one */
		p = nine_digits(p, (uint32_t)(rem % 1000000000));
		rem /= 1000000000;
		p = nine_digits(p, (uint32_t)(rem % 1000000000));
		*--p = (char)('0' + rem / 1000000000);
	} while (m > 0);
	while (*p == '0' && p + 1 < end)
		p++;
	return (size_t)(end - p);
}

/*
 * The decimal of a ("-123", "0") into buf (size bytes, NUL-terminated,
 * cut short if it must); returns its whole length, as snprintf does, or
 * (size_t)-1 when scratch for a's limbs could not be allocated.
 */
size_t
big_to_dec_buf(char *buf, size_t size, const big *a)
{
	uint64_t stack[DEC_STACK_LIMBS / 2], *x = stack;
	/* 10 chars a limb (2^32 < 10^10), and 19 for the last pass's pad */
	char sdig[DEC_STACK_LIMBS * 10 + 20], *dig = sdig, *end;
	size_t len, neg = a->neg != 0, k;

	if (a->n > DEC_STACK_LIMBS) {
		x = xrealloc(NULL, (a->n + 1) / 2, sizeof *x);
		dig = xrealloc(NULL, a->n * 10 + 20, 1);
		if (x == NULL || dig == NULL) {
			free(x);
			free(dig);
			return (size_t)-1;
		}
	}
	end = dig + (a->n > DEC_STACK_LIMBS ? a->n * 10 + 20 : sizeof sdig);
	len = dec_digits(end, a->d, a->n, x);
	if (size > 0) {
		k = neg < size - 1 ? neg : size - 1;
		memcpy(buf, "-", k);
		if (len > size - 1 - k)
			memcpy(buf + k, end - len, size - 1 - k);
		else
			memcpy(buf + k, end - len, len);
		buf[k + len < size - 1 ? k + len : size - 1] = '\0';
	}
	if (x != stack) {
		free(x);
		free(dig);
	}
	return neg + len;
}

/*
 * *s = a in decimal ("-123", "0"), NUL-terminated, in storage from
 * malloc that the caller frees: big_to_dec_buf into a buffer of 10
 * chars a limb (a limb has at most 9.64 digits) plus the sign and NUL.
 */
int
big_to_dec(char **s, const big *a)
{
	size_t size = a->n * 10 + 12;
	char *buf = xrealloc(NULL, size, 1);

	if (buf == NULL || big_to_dec_buf(buf, size, a) == (size_t)-1) {
		free(buf);
		return BIG_ENOMEM;
	}
	*s = buf;
	return BIG_OK;
}

/* |r| = the decimal digits of s[from..to-1], skipping a '.'. */
static int
digits_to_big(big *r, const char *s, size_t from, size_t to)
{
	uint32_t chunk = 0, scale = 1;
	size_t i;

	r->n = 0;
	r->neg = 0;
	for (i = from; i < to; i++) {
		if (s[i] == '.')
			continue;
		chunk = chunk * 10 + (uint32_t)(s[i] - '0');
		scale *= 10;
		if (scale == TEN9) {
			if (mul_small(r, scale, chunk))
				return BIG_ENOMEM;
			chunk = 0;
			scale = 1;
		}
	}
	if (scale > 1 && mul_small(r, scale, chunk))
		return BIG_ENOMEM;
	return BIG_OK;
}

/* An ASCII digit, whatever the locale (isdigit() need not be). */
static int
isdig(char c)
{
	return c >= '0' && c <= '9';
}

/*
 * r = the integer s[0..len-1]: [sign] digit+, nothing else (no spaces,
 * no point), at most BIG_DEC_DIGITS digits after leading zeros
 * (BIG_ERANGE beyond).  s need not be NUL-terminated.  On an error r is
 * unchanged.
 */
int
big_from_dec(big *r, const char *s, size_t len)
{
	size_t i = 0, start;
	int neg = 0;
	big t;

	if (i < len && (s[i] == '+' || s[i] == '-'))
		neg = s[i++] == '-';
	start = i;
	while (i < len && isdig(s[i]))
		i++;
	if (i == start || i != len)
		return BIG_ESYNTAX;
	while (start < len - 1 && s[start] == '0')
		start++;
	if (len - start > BIG_DEC_DIGITS)
		return BIG_ERANGE;
	big_init(&t);
	if (digits_to_big(&t, s, start, len)) {
		big_free(&t);
		return BIG_ENOMEM;
	}
	t.neg = t.n > 0 ? neg : 0;
	big_free(r);
	*r = t;
	return BIG_OK;
}

/*
 * A finite double as ±m·2^e exactly, m < 2^53 an integer: the fields of
 * the binary64, so subnormals come out right (e = -1074, no hidden bit).
 */
static void
split_double(double x, uint64_t *m, int *e, int *neg)
{
	uint64_t u;
	int be;

	memcpy(&u, &x, sizeof u);
	*neg = (int)(u >> 63);
	be = (int)(u >> 52 & 0x7FF);
	*m = u & (((uint64_t)1 << 52) - 1);
	if (be == 0) {
		*e = -1074;
	} else {
		*m |= (uint64_t)1 << 52;
		*e = be - 1075;
	}
}

/*
 * r = x exactly for a finite integral double x (-0 gives 0); BIG_EDOM
 * for NaN, ±inf or a non-integer, with r unchanged.
 */
int
big_from_double(big *r, double x)
{
	uint64_t m;
	int e, neg;

	if (!isfinite(x) || x != floor(x))
		return BIG_EDOM;
	split_double(x, &m, &e, &neg);
	if (e < 0) {
		/* an integer: the low -e bits of m are zero */
		m = -e < 64 ? m >> -e : 0;
		e = 0;
	}
	if (grow(r, 3 + (size_t)e / LIMB_BITS))
		return BIG_ENOMEM;
	(void)set_u64(r, m, neg);	/* cannot fail: room for 2 limbs */
	return big_shl(r, r, (size_t)e);	/* cannot fail: room made */
}

/* Bit i of |a|. */
static int
bit(const big *a, size_t i)
{
	size_t w = i / LIMB_BITS;

	return w < a->n && (a->d[w] >> (i % LIMB_BITS) & 1);
}

/* Whether any of bits 0..i-1 of |a| is set. */
static int
low_bits_nonzero(const big *a, size_t i)
{
	size_t w = i / LIMB_BITS, k;

	for (k = 0; k < w && k < a->n; k++)
		if (a->d[k] != 0)
			return 1;
	return w < a->n && (a->d[w] & ((1u << (i % LIMB_BITS)) - 1)) != 0;
}

/* Bits lo..lo+63 of |a| as an integer. */
static uint64_t
bits_from(const big *a, size_t lo)
{
	uint64_t v = 0;
	int k;

	for (k = 63; k >= 0; k--)
		v = v << 1 | (uint64_t)bit(a, lo + (size_t)k);
	return v;
}

/*
 * *x = ±(m + δ)·2^e correctly rounded (to nearest, ties to even), where
 * m > 0 is an integer and 0 <= δ < 1 is known only by sticky (δ > 0).
 * The precision is 53 bits for a normal result and fewer below 2^-1022
 * (the bits down to 2^-1074 are kept), so subnormal results round once,
 * right.  When sticky, m must have more bits than are kept, so that δ
 * lies wholly below the rounding bit.  BIG_ERANGE, *x = ±inf, when the
 * rounded value is 2^1024 or more.
 */
static int
round_double(double *x, const big *m, long e, int sticky, int neg)
{
	long nb = (long)big_bits(m), E = nb - 1 + e, p, shift;
	uint64_t top;
	int half = 0;
	double v;

	assert(nb > 0);
	if (E > 1023) {
		*x = neg ? -HUGE_VAL : HUGE_VAL;
		return BIG_ERANGE;
	}
	/* 2^E <= value < 2^(E+1); keep the bits from 2^E down to
	   2^-1074 in the subnormal range */
	p = E >= -1022 ? 53 : E + 1075;
	if (p < 0) {
		/* value < 2^-1075, half the smallest subnormal */
		*x = neg ? -0.0 : 0.0;
		return BIG_OK;
	}
	shift = nb - p;
	if (shift <= 0) {
		assert(!sticky);
		top = bits_from(m, 0) << -shift;
	} else {
		top = bits_from(m, (size_t)shift);
		half = bit(m, (size_t)shift - 1);
		sticky |= low_bits_nonzero(m, (size_t)shift - 1);
	}
	if (half && (sticky || (top & 1)))
		top++;
	v = ldexp((double)top, (int)(e + shift));
	*x = neg ? -v : v;
	return isinf(v) ? BIG_ERANGE : BIG_OK;
}

/*
 * *x = a correctly rounded (to nearest, ties to even); BIG_ERANGE with
 * *x = ±inf when |a| rounds to 2^1024 or more.  Cannot fail otherwise:
 * it allocates nothing.
 */
int
big_to_double(double *x, const big *a)
{
	if (a->n == 0) {
		*x = 0;
		return BIG_OK;
	}
	return round_double(x, a, 0, 0, a->neg);
}

/* Rationals. */

/* a = 0/1; BIG_ENOMEM (a still freeable) if the 1 cannot be stored. */
int
rat_init(rat *a)
{
	big_init(&a->num);
	big_init(&a->den);
	a->d25 = 1;
	a->e2 = a->e5 = 0;
	return big_set_i64(&a->den, 1);
}

/* a = 0/1 in place: a valid rat's den has a limb to hold the 1. */
void
rat_set_zero(rat *a)
{
	assert(a->den.cap >= 1);
	a->num.n = 0;
	a->num.neg = 0;
	a->den.d[0] = 1;
	a->den.n = 1;
	a->den.neg = 0;
	a->d25 = 1;
	a->e2 = a->e5 = 0;
}

/* Release a's storage. */
void
rat_free(rat *a)
{
	big_free(&a->num);
	big_free(&a->den);
}

/* r = a, in r's own storage (grown if need be); on BIG_ENOMEM r is 0/1. */
int
rat_copy(rat *r, const rat *a)
{
	if (r == a)
		return BIG_OK;
	if (big_copy(&r->num, &a->num) || big_copy(&r->den, &a->den)) {
		rat_set_zero(r);
		return BIG_ENOMEM;
	}
	r->d25 = a->d25;
	r->e2 = a->e2;
	r->e5 = a->e5;
	return BIG_OK;
}

/* Is |a| 1? */
static int
is_one(const big *a)
{
	return a->n == 1 && a->d[0] == 1;
}

/* Trailing zero bits of a != 0. */
static size_t
low_zeros(const big *a)
{
	size_t i = 0;

	assert(a->n > 0);
	while (a->d[i] == 0)
		i++;
	return i * LIMB_BITS + (size_t)ctz64(a->d[i]);
}

/* Is |a| a power of two (a != 0)? */
static int
is_pow2(const big *a)
{
	size_t z = low_zeros(a);

	return z / LIMB_BITS == a->n - 1 &&
	    a->d[a->n - 1] == (uint32_t)1 << (z % LIMB_BITS);
}

/*
 * r->d25 from what a glance at the denominator tells: 1 and the powers
 * of two (the doubles' denominators) are tagged, anything else is left
 * unclaimed rather than factored.
 */
static void
tag_den(rat *r)
{
	r->d25 = 0;
	if (is_one(&r->den) || is_pow2(&r->den)) {
		r->d25 = 1;
		r->e2 = (int)low_zeros(&r->den);
		r->e5 = 0;
	}
}

/*
 * r = n/d, known to be in lowest terms (gcd(n, d) = 1, d != 0), taking
 * ownership of n and d: only the sign moves to the numerator, and zero
 * becomes 0/1.  Cannot fail but for that 1.
 */
static int
adopt_rat(rat *r, big *n, big *d)
{
	int st = BIG_OK;

	assert(d->n > 0);
	if (d->neg) {
		d->neg = 0;
		n->neg = n->n > 0 ? !n->neg : 0;
	}
	if (n->n == 0 && (st = big_set_i64(d, 1)) != BIG_OK) {
		big_free(n);
		big_free(d);
		return st;
	}
	rat_free(r);
	r->num = *n;
	r->den = *d;
	big_init(n);
	big_init(d);
	tag_den(r);
	return BIG_OK;
}

/*
 * r = n/d in lowest terms with d > 0, taking ownership of n and d (freed
 * whatever happens).  d == 0 is BIG_EZERODIV, r unchanged.  A
 * denominator 1 needs no gcd, and a power of two only a shift (the
 * exact values of doubles).
 */
static int
make(rat *r, big *n, big *d)
{
	big g;
	size_t z;
	int st = BIG_ENOMEM;

	big_init(&g);
	if (d->n == 0) {
		st = BIG_EZERODIV;
		goto out;
	}
	if (n->n == 0 || is_one(d))
		return adopt_rat(r, n, d);
	if (is_pow2(d)) {
		z = low_zeros(n) < low_zeros(d) ? low_zeros(n) : low_zeros(d);
		(void)big_shr(n, n, z);		/* in place: cannot fail */
		(void)big_shr(d, d, z);
		return adopt_rat(r, n, d);
	}
	if (big_gcd(&g, n, d))
		goto out;
	if (!is_one(&g) &&
	    (big_divmod(n, NULL, n, &g) || big_divmod(d, NULL, d, &g)))
		goto out;
	big_free(&g);
	return adopt_rat(r, n, d);
out:
	big_free(&g);
	big_free(n);
	big_free(d);
	return st;
}

/* r = num/den reduced; BIG_EZERODIV if den == 0. */
int
rat_set_i64(rat *r, int64_t num, int64_t den)
{
	big n, d;

	big_init(&n);
	big_init(&d);
	if (big_set_i64(&n, num) || big_set_i64(&d, den)) {
		big_free(&n);
		big_free(&d);
		return BIG_ENOMEM;
	}
	return make(r, &n, &d);
}

/* r = num/den reduced; BIG_EZERODIV if den == 0. */
int
rat_set_big(rat *r, const big *num, const big *den)
{
	big n, d;

	big_init(&n);
	big_init(&d);
	if (big_copy(&n, num) || big_copy(&d, den)) {
		big_free(&n);
		big_free(&d);
		return BIG_ENOMEM;
	}
	return make(r, &n, &d);
}

/*
 * Rationals whose denominators are 2^e2 5^e5 (d25, big.h): a sum or a
 * product has a denominator of the same kind, and gcd(n, 2^E2 5^E5) is
 * made of 2s and 5s only, so lowest terms take a count of trailing zero
 * bits and a few divisions by 5 instead of a gcd.  The exponents are
 * kept below E25_MAX so that a sum of two stays an int; a denominator
 * that large (2^28 bits, 32 MiB) is far beyond the exact engine's
 * EXACT_BITS, and past it the general code takes over.
 */
#define E25_MAX (1 << 28)

/* 5^k for k <= 27, the largest power of five below 2^63 (5^27 < 2^62.7) */
static uint64_t
pow5_u64(int k)
{
	uint64_t p = 1;

	assert(k >= 0 && k <= 27);
	while (k-- > 0)
		p *= 5;
	return p;
}

/* |a| *= 5^k in place, thirteen fives a pass (5^13 < 2^32). */
static int
mul_pow5(big *a, long k)
{
	for (; k >= 13; k -= 13)
		if (mul_small(a, FIVE13, 0))
			return BIG_ENOMEM;
	return k > 0 ? mul_small(a, (uint32_t)pow5_u64((int)k), 0) : BIG_OK;
}

/* r = a·2^s2·5^s5 (sign kept), in r's storage; r is not a. */
static int
scale25(big *r, const big *a, long s2, long s5)
{
	assert(r != a && s2 >= 0 && s5 >= 0);
	return big_copy(r, a) || big_shl(r, r, (size_t)s2) ||
	    mul_pow5(r, s5) ? BIG_ENOMEM : BIG_OK;
}

/*
 * 5^k for k <= P5_MAX, the denominators' fives of the values an exercise
 * with 17-digit decimals meets (a discriminant's 10^-68 has 5^68; their
 * products twice that): built once, by repeated multiplication by 5, in
 * a table of P5_LIMBS limbs a row: 5^P5_MAX < 2^(P5_MAX log2 5) =
 * 2^371.5 needs 12 limbs.  Not reentrant on its first use, as the CLI
 * and the exact engine are not.
 */
#define P5_MAX 160
#define P5_LIMBS 12
static uint32_t p5_tab[P5_MAX + 1][P5_LIMBS];
static size_t p5_len[P5_MAX + 1];

static void
p5_init(void)
{
	uint64_t t;
	size_t k, i, n = 1;

	p5_tab[0][0] = 1;
	p5_len[0] = 1;
	for (k = 1; k <= P5_MAX; k++) {
		for (i = 0, t = 0; i < n; i++) {
			t += (uint64_t)p5_tab[k - 1][i] * 5;
			p5_tab[k][i] = (uint32_t)t;
			t >>= 32;
		}
		if (t) {
			assert(n < P5_LIMBS);
			p5_tab[k][n++] = (uint32_t)t;
		}
		p5_len[k] = n;
	}
}

/* r = 2^e2 5^e5: 5^e5 from the table (or built) and shifted. */
int
big_set_pow25(big *r, long e2, long e5)
{
	big p;

	assert(e2 >= 0 && e5 >= 0);
	if (e5 > P5_MAX)
		return set_u64(r, 1, 0) || mul_pow5(r, e5) ||
		    big_shl(r, r, (size_t)e2) ? BIG_ENOMEM : BIG_OK;
	if (p5_len[0] == 0)
		p5_init();
	/* a read-only view of the row: big_shl only reads its operand */
	p.d = p5_tab[e5];
	p.n = p.cap = p5_len[e5];
	p.neg = 0;
	return big_shl(r, &p, (size_t)e2);
}

/* r's den = 2^e2 5^e5 and its tag, the numerator already in lowest
   terms against it: seal25's end and dec_small's.  On BIG_ENOMEM r is
   0/1. */
static int
seal_den(rat *r, long e2, long e5)
{
	if (big_set_pow25(&r->den, e2, e5)) {
		rat_set_zero(r);
		return BIG_ENOMEM;
	}
	r->d25 = 1;
	r->e2 = (int)e2;
	r->e5 = (int)e5;
	return BIG_OK;
}

/*
 * r = r->num / (2^e2 5^e5) in lowest terms, tagged: the common 2s by a
 * shift, the common 5s by divisions (one test of the remainder mod 5
 * settles the usual case, a numerator that 5 does not divide), then
 * den built in place.  On BIG_ENOMEM r is 0/1.
 */
static int
seal25(rat *r, long e2, long e5)
{
	size_t z;

	assert(e2 >= 0 && e5 >= 0);
	if (r->num.n == 0)
		e2 = e5 = 0;
	else {
		z = low_zeros(&r->num);
		if (z > (size_t)e2)
			z = (size_t)e2;
		(void)big_shr(&r->num, &r->num, z);	/* in place: no allocation */
		e2 -= (long)z;
		if (e5 > 0 && mod_small(&r->num, 5) == 0) {
			while (e5 >= 13 && mod_small(&r->num, FIVE13) == 0) {
				(void)div_small(&r->num, FIVE13);
				e5 -= 13;
			}
			while (e5 > 0 && mod_small(&r->num, 5) == 0) {
				(void)div_small(&r->num, 5);
				e5--;
			}
		}
	}
	return seal_den(r, e2, e5);
}

/* Both tagged, with exponents that the sums below keep within an int. */
static int
both25(const rat *a, const rat *b)
{
	return a->d25 && b->d25 && a->e2 < E25_MAX && a->e5 < E25_MAX &&
	    b->e2 < E25_MAX && b->e5 < E25_MAX;
}

/*
 * r = a ± b (op '+', '-') or a·b (op '*') for both25 operands, r not
 * one of them.  A sum is taken over the denominator 2^max(e2) 5^max(e5):
 * at most one operand needs scaling in each prime, so a temporary is
 * needed only when each needs some.  On BIG_ENOMEM r is 0/1.
 */
static int
rat25(rat *r, const rat *a, const rat *b, int op)
{
	long E2, E5, a2, a5, b2, b5;
	big t;
	int st;

	assert(r != a && r != b && both25(a, b));
	if (op == '*') {
		if (big_mul(&r->num, &a->num, &b->num)) {
			rat_set_zero(r);
			return BIG_ENOMEM;
		}
		return seal25(r, (long)a->e2 + b->e2, (long)a->e5 + b->e5);
	}
	E2 = a->e2 > b->e2 ? a->e2 : b->e2;
	E5 = a->e5 > b->e5 ? a->e5 : b->e5;
	a2 = E2 - a->e2;
	a5 = E5 - a->e5;
	b2 = E2 - b->e2;
	b5 = E5 - b->e5;
	if (a2 == 0 && a5 == 0 && b2 == 0 && b5 == 0)
		st = op == '-' ? big_sub(&r->num, &a->num, &b->num) :
		    big_add(&r->num, &a->num, &b->num);
	else if (a2 == 0 && a5 == 0)
		/* addsub lets its output be its second operand */
		st = scale25(&r->num, &b->num, b2, b5) || (op == '-' ?
		    big_sub(&r->num, &a->num, &r->num) :
		    big_add(&r->num, &a->num, &r->num));
	else if (b2 == 0 && b5 == 0)
		st = scale25(&r->num, &a->num, a2, a5) || (op == '-' ?
		    big_sub(&r->num, &r->num, &b->num) :
		    big_add(&r->num, &r->num, &b->num));
	else {
		big_init(&t);
		st = scale25(&t, &b->num, b2, b5) ||
		    scale25(&r->num, &a->num, a2, a5) || (op == '-' ?
		    big_sub(&r->num, &r->num, &t) :
		    big_add(&r->num, &r->num, &t));
		big_free(&t);
	}
	if (st) {
		rat_set_zero(r);
		return BIG_ENOMEM;
	}
	return seal25(r, E2, E5);
}

/* rat25 for any r, an alias of an operand included (via a temporary). */
static int
rat25_any(rat *r, const rat *a, const rat *b, int op)
{
	rat t;

	if (r != a && r != b)
		return rat25(r, a, b, op);
	if (rat_init(&t) || rat25(&t, a, b, op)) {
		rat_free(&t);
		return BIG_ENOMEM;
	}
	rat_free(r);
	*r = t;
	return BIG_OK;
}

/*
 * r = a ± b as in TAOCP 4.5.1: with g = gcd(ad, bd), the sum is
 * t/(ad/g · bd) where t = an·(bd/g) ± bn·(ad/g), and gcd(t, ad/g · bd)
 * = gcd(t, g), so the one gcd taken is of t with g, not of the full
 * numerator and denominator; none at all when g = 1 (coprime
 * denominators, an integer among them).  Equal denominators are the
 * case g = ad.
 */
static int
rat_addsub(rat *r, const rat *a, const rat *b, int sub)
{
	big n, d, t, g, s;
	int st = BIG_ENOMEM;

	if (both25(a, b))
		return rat25_any(r, a, b, sub ? '-' : '+');
	big_init(&n);
	big_init(&d);
	big_init(&t);
	big_init(&g);
	big_init(&s);
	if (is_one(&a->den) || is_one(&b->den)) {
		/* an + bn·ad over ad, or an·bd + bn over bd: reduced, as
		   gcd(an + bn·ad, ad) = gcd(an, ad) = 1 */
		const rat *x = is_one(&a->den) ? b : a;

		if (big_mul(&t, is_one(&a->den) ? &a->num : &b->num, &x->den) ||
		    (x == a ? (sub ? big_sub(&n, &a->num, &t) :
		    big_add(&n, &a->num, &t)) : (sub ? big_sub(&n, &t, &b->num) :
		    big_add(&n, &t, &b->num))) || big_copy(&d, &x->den))
			goto fail;
		goto reduced;
	}
	if (big_cmp(&a->den, &b->den) == 0) {
		if ((sub ? big_sub(&n, &a->num, &b->num) :
		    big_add(&n, &a->num, &b->num)) || big_copy(&d, &a->den))
			goto fail;
		goto unreduced;
	}
	if (big_gcd(&g, &a->den, &b->den))
		goto fail;
	if (is_one(&g)) {
		if (big_mul(&n, &a->num, &b->den) ||
		    big_mul(&t, &b->num, &a->den) ||
		    (sub ? big_sub(&n, &n, &t) : big_add(&n, &n, &t)) ||
		    big_mul(&d, &a->den, &b->den))
			goto fail;
		goto reduced;
	}
	/* s = ad/g, t = bd/g; n = an·t ± bn·s; then gcd(n, g) */
	if (big_divmod(&s, NULL, &a->den, &g) ||
	    big_divmod(&t, NULL, &b->den, &g) ||
	    big_mul(&n, &a->num, &t) || big_mul(&t, &b->num, &s) ||
	    (sub ? big_sub(&n, &n, &t) : big_add(&n, &n, &t)))
		goto fail;
	if (n.n == 0)
		goto reduced;	/* 0, and d is set to 1 */
	if (big_gcd(&t, &n, &g))
		goto fail;
	if (is_one(&t)) {
		if (big_mul(&d, &s, &b->den))
			goto fail;
	} else if (big_divmod(&n, NULL, &n, &t) ||
	    big_divmod(&d, NULL, &b->den, &t) || big_mul(&d, &d, &s))
		goto fail;
reduced:
	if (d.n == 0 && big_set_i64(&d, 1))
		goto fail;
	st = adopt_rat(r, &n, &d);
	goto out;
unreduced:
	st = make(r, &n, &d);
	goto out;
fail:
	big_free(&n);
	big_free(&d);
out:
	big_free(&t);
	big_free(&g);
	big_free(&s);
	return st;
}

/*
 * r = ±x[0]·y[0] ± ... ± x[n-1]·y[n-1] over the one denominator
 * 2^max(e2) 5^max(e5) of the products, reduced once at the end (seal25):
 * integer products, shifts and multiplications by 5 into r->num, each
 * term built in r->den (a scratch until seal25 rebuilds it).  For d25
 * operands only: BIG_EDOM, r unchanged, otherwise.  On BIG_ENOMEM r is
 * 0/1.
 */
int
rat_dot(rat *r, const rat *const x[], const rat *const y[],
    const signed char neg[], int n)
{
	long E2 = 0, E5 = 0, e2, e5;
	int i;

	assert(n >= 1);
	for (i = 0; i < n; i++) {
		assert(x[i] != r && y[i] != r);
		if (!both25(x[i], y[i]))
			return BIG_EDOM;
		e2 = (long)x[i]->e2 + y[i]->e2;
		e5 = (long)x[i]->e5 + y[i]->e5;
		E2 = e2 > E2 ? e2 : E2;
		E5 = e5 > E5 ? e5 : E5;
	}
	r->num.n = 0;
	r->num.neg = 0;
	for (i = 0; i < n; i++) {
		big *t = &r->den;

		if (big_mul(t, &x[i]->num, &y[i]->num) ||
		    big_shl(t, t, (size_t)(E2 - x[i]->e2 - y[i]->e2)) ||
		    mul_pow5(t, E5 - x[i]->e5 - y[i]->e5) ||
		    (neg != NULL && neg[i] ? big_sub(&r->num, &r->num, t) :
		    big_add(&r->num, &r->num, t))) {
			rat_set_zero(r);
			return BIG_ENOMEM;
		}
	}
	return seal25(r, E2, E5);
}

/*
 * r = o + t·d, a point of a ray, for d25 operands o and d and any t:
 * with L = 2^x 5^y the lcm of their denominators and M = dn·L/Dd,
 * o + t·d = N/(td·L), N = on·(L/Do)·td + tn·M.  As N = tn·M (mod td)
 * and tn is prime to td, g = gcd(N, td) = gcd(M, td), of which M is
 * small (the direction's numerator): one gcd, mostly a one-limb pass.
 * N/g is then prime to td/g, so what it shares with td/g·L is only 2s
 * and 5s of L, stripped as seal25 strips.  BIG_EDOM, r unchanged, for
 * untagged o or d.  r must not be an operand.  On BIG_ENOMEM r is 0/1.
 */
int
rat_axpy(rat *r, const rat *o, const rat *t, const rat *d)
{
	big m, g, p;
	long x, y;
	size_t z;
	int st = BIG_ENOMEM;

	assert(r != o && r != t && r != d);
	if (!both25(o, d))
		return BIG_EDOM;
	if (d->num.n == 0 || t->num.n == 0)
		return rat_copy(r, o);
	x = o->e2 > d->e2 ? o->e2 : d->e2;
	y = o->e5 > d->e5 ? o->e5 : d->e5;
	big_init(&m);
	big_init(&g);
	big_init(&p);
	if (scale25(&m, &d->num, x - d->e2, y - d->e5) ||
	    big_gcd(&g, &t->den, &m) ||
	    scale25(&r->num, &o->num, x - o->e2, y - o->e5) ||
	    big_mul(&r->num, &r->num, &t->den) ||
	    big_mul(&p, &t->num, &m) || big_add(&r->num, &r->num, &p))
		goto fail;
	if (is_one(&g) ? big_copy(&r->den, &t->den) :
	    big_divmod(&r->num, NULL, &r->num, &g) ||
	    big_divmod(&r->den, NULL, &t->den, &g))
		goto fail;
	if (r->num.n == 0) {
		rat_set_zero(r);
		st = BIG_OK;
		goto out;
	}
	z = low_zeros(&r->num);
	if (z > (size_t)x)
		z = (size_t)x;
	(void)big_shr(&r->num, &r->num, z);	/* in place: no allocation */
	x -= (long)z;
	while (y > 0 && mod_small(&r->num, 5) == 0) {
		(void)div_small(&r->num, 5);
		y--;
	}
	r->d25 = is_one(&r->den);
	if (big_shl(&r->den, &r->den, (size_t)x) || mul_pow5(&r->den, y))
		goto fail;
	r->den.neg = 0;
	if (r->d25) {
		r->e2 = (int)x;
		r->e5 = (int)y;
	} else
		tag_den(r);
	st = BIG_OK;
	goto out;
fail:
	rat_set_zero(r);
out:
	big_free(&m);
	big_free(&g);
	big_free(&p);
	return st;
}

/* r = a + b. */
int
rat_add(rat *r, const rat *a, const rat *b)
{
	return rat_addsub(r, a, b, 0);
}

/* r = a - b. */
int
rat_sub(rat *r, const rat *a, const rat *b)
{
	return rat_addsub(r, a, b, 1);
}

/*
 * The cross cancellation: *xp = p / gcd(p, q) and *yq = q / gcd(p, q),
 * signs kept; no gcd when |p| or |q| is 1.
 */
static int
cancel(big *xp, big *yq, const big *p, const big *q)
{
	big g;
	int st = BIG_ENOMEM;

	if (is_one(q) || is_one(p))
		return big_copy(xp, p) || big_copy(yq, q) ? BIG_ENOMEM : BIG_OK;
	big_init(&g);
	if (big_gcd(&g, p, q) == BIG_OK && (is_one(&g) ?
	    big_copy(xp, p) == BIG_OK && big_copy(yq, q) == BIG_OK :
	    big_divmod(xp, NULL, p, &g) == BIG_OK &&
	    big_divmod(yq, NULL, q, &g) == BIG_OK))
		st = BIG_OK;
	big_free(&g);
	return st;
}

/*
 * cancel(xp, yq, p, q) for q = 2^e2 5^e5 (a d25 denominator): gcd(p, q)
 * is 2^min(v2(p), e2) 5^min(v5(p), e5), read off by a shift and
 * divisions by 5, not by a gcd and two long divisions.  xp must not be
 * p; p != 0.
 */
static int
cancel25(big *xp, big *yq, const big *p, long e2, long e5)
{
	size_t z;

	assert(xp != p && p->n > 0);
	if (big_copy(xp, p))
		return BIG_ENOMEM;
	z = low_zeros(xp);
	if (z > (size_t)e2)
		z = (size_t)e2;
	(void)big_shr(xp, xp, z);	/* in place: no allocation */
	e2 -= (long)z;
	while (e5 > 0 && mod_small(xp, 5) == 0) {
		(void)div_small(xp, 5);
		e5--;
	}
	return big_set_pow25(yq, e2, e5);
}

/*
 * r = a/b for both25 operands, a != 0, b != 0, r not one of them:
 * (an/2^i 5^j) / (bn/2^k 5^l) = (an/g 2^(k-m) 5^(l-n)) / (bn/g 2^(i-m)
 * 5^(j-n)) with g = gcd(an, bn), m = min(i, k), n = min(j, l): in
 * lowest terms, as an and bn are prime to their own denominators.  The
 * gcd of the denominators' side is read off the tags, so the one gcd
 * taken is gcd(an, bn) (one pass when bn has one or two limbs), built in
 * r's own storage (r->den holds g meanwhile).  The denominator is
 * tagged when bn/g is 1.  On BIG_ENOMEM r is 0/1.
 */
static int
rat_div25(rat *r, const rat *a, const rat *b)
{
	long m2 = a->e2 < b->e2 ? a->e2 : b->e2;
	long m5 = a->e5 < b->e5 ? a->e5 : b->e5;
	int neg = a->num.neg ^ b->num.neg;

	assert(r != a && r != b && both25(a, b));
	assert(a->num.n > 0 && b->num.n > 0);
	if (big_gcd(&r->den, &a->num, &b->num))
		goto fail;
	if (is_one(&r->den)) {
		if (big_copy(&r->num, &a->num) || big_copy(&r->den, &b->num))
			goto fail;
	} else if (big_divmod(&r->num, NULL, &a->num, &r->den) ||
	    big_divmod(&r->den, NULL, &b->num, &r->den))
		goto fail;
	r->num.neg = neg;
	r->den.neg = 0;
	r->d25 = 0;
	if (is_one(&r->den)) {
		r->d25 = 1;
		r->e2 = (int)(a->e2 - m2);
		r->e5 = (int)(a->e5 - m5);
	}
	if (big_shl(&r->num, &r->num, (size_t)(b->e2 - m2)) ||
	    mul_pow5(&r->num, b->e5 - m5) ||
	    big_shl(&r->den, &r->den, (size_t)(a->e2 - m2)) ||
	    mul_pow5(&r->den, a->e5 - m5))
		goto fail;
	if (!r->d25)
		tag_den(r);
	return BIG_OK;
fail:
	rat_set_zero(r);
	return BIG_ENOMEM;
}

/* rat_div25 for any r, an alias of an operand included. */
static int
rat_div25_any(rat *r, const rat *a, const rat *b)
{
	rat t;

	if (r != a && r != b)
		return rat_div25(r, a, b);
	if (rat_init(&t) || rat_div25(&t, a, b)) {
		rat_free(&t);
		return BIG_ENOMEM;
	}
	rat_free(r);
	*r = t;
	return BIG_OK;
}

/*
 * r = (an·bn) / (ad·bd), or with b inverted, as in TAOCP 4.5.1: with
 * g1 = gcd(an, bd) and g2 = gcd(bn, ad), (an/g1 · bn/g2) / (ad/g2 ·
 * bd/g1) is in lowest terms, both gcds of operands half the size of the
 * product's.  A square (b is a) needs none: an^2/ad^2 is reduced.
 */
static int
rat_muldiv(rat *r, const rat *a, const rat *b, int div)
{
	const big *bn = div ? &b->den : &b->num, *bd = div ? &b->num : &b->den;
	big n1, d1, n2, d2;
	int st = BIG_ENOMEM;

	if (div && b->num.n == 0)
		return BIG_EZERODIV;
	if (!div && both25(a, b))
		return rat25_any(r, a, b, '*');
	big_init(&n1);
	big_init(&d1);
	big_init(&n2);
	big_init(&d2);
	if (div && both25(a, b) && a->num.n > 0)
		return rat_div25_any(r, a, b);
	if (a == b && !div) {
		if (big_mul(&n1, &a->num, &a->num) ||
		    big_mul(&d1, &a->den, &a->den))
			goto fail;
		return adopt_rat(r, &n1, &d1);
	}
	if (a->num.n == 0 || bn->n == 0) {
		if (big_set_i64(&d1, 1))
			goto fail;
		return adopt_rat(r, &n1, &d1);
	}
	/* an/g1 -> n1, bd/g1 -> d2; bn/g2 -> n2, ad/g2 -> d1; a d25
	   denominator's gcd from its tag (a point's t d, a t's d/2a) */
	if ((!div && b->d25 ? cancel25(&n1, &d2, &a->num, b->e2, b->e5) :
	    cancel(&n1, &d2, &a->num, bd)) ||
	    (a->d25 ? cancel25(&n2, &d1, bn, a->e2, a->e5) :
	    cancel(&n2, &d1, bn, &a->den)) ||
	    big_mul(&n1, &n1, &n2) || big_mul(&d1, &d1, &d2))
		goto fail;
	n1.neg = a->num.neg ^ bn->neg ^ bd->neg;
	if (n1.n == 0)
		n1.neg = 0;
	d1.neg = 0;
	big_free(&n2);
	big_free(&d2);
	return adopt_rat(r, &n1, &d1);
fail:
	big_free(&n1);
	big_free(&d1);
	big_free(&n2);
	big_free(&d2);
	return st;
}

/* r = a·b. */
int
rat_mul(rat *r, const rat *a, const rat *b)
{
	return rat_muldiv(r, a, b, 0);
}

/* r = a / b; BIG_EZERODIV, r unchanged, if b == 0. */
int
rat_div(rat *r, const rat *a, const rat *b)
{
	return rat_muldiv(r, a, b, 1);
}

/* -1, 0 or 1: the sign of a (the numerator's: den > 0). */
int
rat_sign(const rat *a)
{
	return big_sign(&a->num);
}

/*
 * *c = -1, 0 or 1 as a <, =, > b.  A status because the cross products
 * an·bd and bn·ad are allocated, except when the signs decide.
 */
int
rat_cmp(int *c, const rat *a, const rat *b)
{
	big x, y;
	int sa = rat_sign(a), sb = rat_sign(b);

	if (sa != sb || sa == 0) {
		*c = sa < sb ? -1 : sa > sb;
		return BIG_OK;
	}
	big_init(&x);
	big_init(&y);
	if (big_mul(&x, &a->num, &b->den) || big_mul(&y, &b->num, &a->den)) {
		big_free(&x);
		big_free(&y);
		return BIG_ENOMEM;
	}
	*c = big_cmp(&x, &y);
	big_free(&x);
	big_free(&y);
	return BIG_OK;
}

/*
 * r = x exactly: ±m·2^e with the common factors of two cancelled, so
 * 0.1 is 3602879701896397/36028797018963968.  -0 gives 0.  BIG_EDOM for
 * NaN or ±inf, r unchanged.
 */
int
rat_from_double(rat *r, double x)
{
	uint64_t m;
	int e, neg;
	big n, d;

	if (!isfinite(x))
		return BIG_EDOM;
	split_double(x, &m, &e, &neg);
	if (m == 0)
		e = 0;
	while (e < 0 && !(m & 1)) {
		m >>= 1;
		e++;
	}
	big_init(&n);
	big_init(&d);
	if (set_u64(&n, m, neg) || big_set_i64(&d, 1) ||
	    big_shl(e >= 0 ? &n : &d, e >= 0 ? &n : &d,
	    (size_t)(e >= 0 ? e : -e))) {
		big_free(&n);
		big_free(&d);
		return BIG_ENOMEM;
	}
	return make(r, &n, &d);
}

/*
 * *x = a correctly rounded (to nearest, ties to even), subnormal results
 * included; BIG_ERANGE with *x = ±inf when |a| rounds to 2^1024 or more.
 * The quotient num·2^k / den is taken with k chosen so that it has 56 or
 * 57 bits, and its remainder is the sticky bit: enough for round_double
 * to round once, from the exact value.  Values far outside the double
 * range are decided from the bit lengths alone.
 */
int
rat_to_double(double *x, const rat *a)
{
	long dbits, k;
	big n, d, q, rem;
	int st = BIG_ENOMEM, neg = a->num.neg;

	if (a->num.n == 0) {
		*x = 0;
		return BIG_OK;
	}
	/* 2^(dbits-1) < |a| < 2^(dbits+1) */
	dbits = (long)big_bits(&a->num) - (long)big_bits(&a->den);
	if (dbits > 1025) {
		*x = neg ? -HUGE_VAL : HUGE_VAL;
		return BIG_ERANGE;
	}
	if (dbits < -1077) {
		*x = neg ? -0.0 : 0.0;
		return BIG_OK;
	}
	k = 56 - dbits;
	big_init(&n);
	big_init(&d);
	big_init(&q);
	big_init(&rem);
	if (big_shl(&n, &a->num, (size_t)(k > 0 ? k : 0)) ||
	    big_shl(&d, &a->den, (size_t)(k < 0 ? -k : 0)) ||
	    big_divmod(&q, &rem, &n, &d))
		goto out;
	st = round_double(x, &q, -k, rem.n > 0, neg);
out:
	big_free(&n);
	big_free(&d);
	big_free(&q);
	big_free(&rem);
	return st;
}

/* r = 10^k (k >= 0), nine zeros at a time. */
static int
pow10_big(big *r, long k)
{
	static const uint32_t p10[9] = {
		1, 10, 100, 1000, 10000, 100000, 1000000, 10000000, 100000000
	};

	if (big_set_i64(r, 1))
		return BIG_ENOMEM;
	for (; k >= 9; k -= 9)
		if (mul_small(r, TEN9, 0))
			return BIG_ENOMEM;
	return mul_small(r, p10[k], 0);
}

/* |a| *= 10^k (k >= 0) in place, nine zeros at a time. */
static int
mul_pow10(big *a, long k)
{
	static const uint32_t p10[9] = {
		1, 10, 100, 1000, 10000, 100000, 1000000, 10000000, 100000000
	};

	for (; k >= 9; k -= 9)
		if (mul_small(a, TEN9, 0))
			return BIG_ENOMEM;
	return k > 0 ? mul_small(a, p10[k], 0) : BIG_OK;
}

/*
 * A decimal of s[0..len-1], [sign] (digit+ ["." digit*] | "." digit+)
 * [("e"|"E") [sign] digit+], as its sign, the span [*from, *to) of its
 * significant digits (leading and trailing zeros cut off; may contain
 * the '.'; empty for zero) and the exponent *e10 of the last of them:
 * the value is ±digits·10^e10.  The exponent saturates far beyond any
 * limit, so no input overflows it.
 */
static int
dec_scan(const char *s, size_t len, int *neg, size_t *from, size_t *to,
    long long *e10)
{
	const long long sat = 1000000000000000LL;	/* 10^15 */
	size_t i = 0, mfrom, mto, nfrac = 0, k;
	long long ex = 0;
	int eneg = 0, ndig = 0, point = 0;

	*neg = 0;
	if (i < len && (s[i] == '+' || s[i] == '-'))
		*neg = s[i++] == '-';
	mfrom = i;
	for (; i < len && (isdig(s[i]) || (s[i] == '.' && !point)); i++) {
		if (s[i] == '.')
			point = 1;
		else {
			ndig = 1;
			nfrac += point;
		}
	}
	mto = i;
	if (!ndig)
		return BIG_ESYNTAX;
	if (i < len && (s[i] == 'e' || s[i] == 'E')) {
		i++;
		if (i < len && (s[i] == '+' || s[i] == '-'))
			eneg = s[i++] == '-';
		if (i == len || !isdig(s[i]))
			return BIG_ESYNTAX;
		for (; i < len && isdig(s[i]); i++)
			if (ex < sat)
				ex = ex * 10 + (s[i] - '0');
	}
	if (i != len)
		return BIG_ESYNTAX;
	ex = eneg ? -ex : ex;
	/* the fraction digits, then the cut trailing zeros, move e10 */
	ex -= nfrac < (size_t)sat ? (long long)nfrac : sat;
	while (mfrom < mto && (s[mfrom] == '0' || s[mfrom] == '.'))
		mfrom++;
	for (k = 0; mto > mfrom && (s[mto - 1] == '0' || s[mto - 1] == '.');
	    mto--)
		k += s[mto - 1] == '0';
	ex += k < (size_t)sat ? (long long)k : sat;
	*from = mfrom;
	*to = mto;
	*e10 = ex;
	return BIG_OK;
}

/*
 * dec_value for at most 19 digits over 10^k (k >= 0), the numbers an
 * exercise types: the digits in a word (< 10^19 < 2^64), and lowest
 * terms as seal25 finds them, the 2s by a shift and the 5s by word
 * divisions, before any limb is written.  The same value in the same
 * one representation as the general path, at a fraction of its cost
 * (a batch line reads six such numbers).  On BIG_ENOMEM r is 0/1.
 */
static int
dec_small(rat *r, const char *s, size_t from, size_t to, int neg, long k)
{
	uint64_t m = 0;
	long e2 = k, e5 = k;
	size_t i;
	int z;

	for (i = from; i < to; i++)
		if (s[i] != '.')
			m = m * 10 + (uint64_t)(s[i] - '0');
	assert(m != 0);		/* the last significant digit is not 0 */
	z = ctz64(m);
	if (z > e2)
		z = (int)e2;
	m >>= z;
	e2 -= z;
	while (e5 > 0 && m % 5 == 0) {
		m /= 5;
		e5--;
	}
	if (set_u64(&r->num, m, neg)) {
		rat_set_zero(r);
		return BIG_ENOMEM;
	}
	return seal_den(r, e2, e5);
}

/*
 * r = the decimal s[0..len-1] exactly.  The value is digits·10^e10: for
 * e10 < 0 the denominator is 10^-e10 = 2^k·5^k, and since the digits
 * end in a nonzero one they are not divisible by 10, so the common
 * factor is a power of two or a power of five alone: cancelled by a
 * shift or by divisions by 5 (seal25), not by a gcd of big numbers.
 * Built in r's own storage once the text is known good, so a syntax or
 * range error leaves r unchanged; after BIG_ENOMEM r is 0/1.
 */
static int
dec_value(rat *r, const char *s, size_t len)
{
	size_t from, to, nd;
	long long e10;
	long k;
	int neg, st;

	if ((st = dec_scan(s, len, &neg, &from, &to, &e10)) != BIG_OK)
		return st;
	/* the span's digits: its length, less a point inside it */
	nd = to - from - (memchr(s + from, '.', to - from) != NULL);
	if (nd == 0) {
		rat_set_zero(r);	/* zero, whatever its exponent */
		return BIG_OK;
	}
	if (nd > BIG_DEC_DIGITS || e10 > BIG_DEC_EXP || e10 < -BIG_DEC_EXP)
		return BIG_ERANGE;
	k = (long)(e10 < 0 ? -e10 : e10);
	if (nd <= 19 && e10 <= 0)
		return dec_small(r, s, from, to, neg, k);
	if (digits_to_big(&r->num, s, from, to) ||
	    (e10 > 0 && mul_pow10(&r->num, k))) {
		rat_set_zero(r);
		return BIG_ENOMEM;
	}
	r->num.neg = neg;
	return seal25(r, e10 < 0 ? k : 0, e10 < 0 ? k : 0);
}

/*
 * r = the number s[0..len-1] exactly: a decimal, [sign] (digit+ ["."
 * digit*] | "." digit+) [("e"|"E") [sign] digit+], or two of them as
 * "p/q" (the syntax of num_parse in num.h).  "0.1" is 1/10, "-1.5e-3"
 * -3/2000.  Beyond BIG_DEC_DIGITS or BIG_DEC_EXP: BIG_ERANGE; a bad
 * number: BIG_ESYNTAX; q == 0: BIG_EZERODIV.  On an error r is
 * unchanged.
 */
int
rat_from_dec(rat *r, const char *s, size_t len)
{
	const char *slash = memchr(s, '/', len);
	rat p, q;
	int st;

	/* a plain decimal straight into r (dec_value) */
	if (slash == NULL)
		return dec_value(r, s, len);
	/* both freeable whichever rat_init fails */
	big_init(&q.num);
	big_init(&q.den);
	if (rat_init(&p) || rat_init(&q)) {
		st = BIG_ENOMEM;
		goto out;
	}
	if ((st = dec_value(&p, s, (size_t)(slash - s))) != BIG_OK ||
	    (st = dec_value(&q, slash + 1, len - (size_t)(slash - s) - 1)) !=
	    BIG_OK)
		goto out;
	st = rat_div(r, &p, &q);
out:
	rat_free(&p);
	rat_free(&q);
	return st;
}

/*
 * The n-digit integer q with 10^(n-1) <= q < 10^n nearest |a|·10^(n-1-x)
 * (ties to even) and the exponent x, so that |a| rounds to q·10^(x-n+1)
 * with q's first digit in the 10^x place; *exact when no rounding was
 * needed.  x starts from the bit lengths (off by at most one) and is
 * corrected until the quotient has n digits.
 */
static int
dec_round(big *q, long *x, int *exact, const rat *a, int n)
{
	big lo, hi, num, den, rem;
	long dbits = (long)big_bits(&a->num) - (long)big_bits(&a->den), k;
	int st = BIG_ENOMEM, c, tries;

	big_init(&lo);
	big_init(&hi);
	big_init(&num);
	big_init(&den);
	big_init(&rem);
	if (pow10_big(&lo, n - 1) || pow10_big(&hi, n))
		goto out;
	/* 2^(dbits-1) < |a| < 2^(dbits+1) */
	*x = (long)floor((double)dbits * 0.30102999566398120);
	for (tries = 0;; tries++) {
		assert(tries < 4);
		/* q = floor(|a|·10^k), k = n - 1 - x */
		k = n - 1 - *x;
		if (k >= 0 ? pow10_big(&num, k) ||
		    big_mul(&num, &num, &a->num) || big_copy(&den, &a->den) :
		    pow10_big(&den, -k) || big_mul(&den, &den, &a->den) ||
		    big_copy(&num, &a->num))
			goto out;
		if (big_divmod(q, &rem, &num, &den))
			goto out;
		q->neg = rem.neg = 0;
		if (big_cmp(q, &lo) < 0)
			(*x)--;
		else if (big_cmp(q, &hi) >= 0)
			(*x)++;
		else
			break;
	}
	*exact = rem.n == 0;
	/* round half to even: compare 2·rem with den */
	if (big_shl(&rem, &rem, 1))
		goto out;
	c = big_cmp(&rem, &den);
	if (c > 0 || (c == 0 && (q->d[0] & 1))) {
		if (mul_small(q, 1, 1))
			goto out;
		if (big_cmp(q, &hi) == 0) {
			if (big_copy(q, &lo))
				goto out;
			(*x)++;
		}
	}
	st = BIG_OK;
out:
	big_free(&lo);
	big_free(&hi);
	big_free(&num);
	big_free(&den);
	big_free(&rem);
	return st;
}

/*
 * buf = the digits dg[0..nd-1] (nd >= 1, no trailing zero unless dg is
 * "0") with the first in the 10^x place, laid out as printf's %.*g:
 * positional for -4 <= x < digits, else d.ddde±xx.  buf has room for
 * nd + |x| + 32 chars.
 */
static void
layout(char *buf, const char *dg, long nd, long x, int digits)
{
	char *p = buf;
	long i;

	if (x < -4 || x >= digits) {
		*p++ = dg[0];
		if (nd > 1) {
			*p++ = '.';
			memcpy(p, dg + 1, (size_t)nd - 1);
			p += nd - 1;
		}
		sprintf(p, "e%c%02ld", x < 0 ? '-' : '+', x < 0 ? -x : x);
		return;
	}
	if (x < 0) {
		*p++ = '0';
		*p++ = '.';
		for (i = -1; i > x; i--)
			*p++ = '0';
		memcpy(p, dg, (size_t)nd);
		p += nd;
	} else {
		for (i = 0; i <= x; i++)
			*p++ = i < nd ? dg[i] : '0';
		if (nd > x + 1) {
			*p++ = '.';
			memcpy(p, dg + x + 1, (size_t)(nd - x - 1));
			p += nd - x - 1;
		}
	}
	*p = '\0';
}

/*
 * *s = a rounded to `digits` significant digits (>= 1), half to even on
 * the exact value (dec_round), laid out as printf's "%.*g" lays out a
 * double (layout), with a '-' before a negative value.  *exact (if not
 * NULL) = 1 when no rounding happened.  The string is from malloc.
 */
int
rat_to_dec(char **s, int *exact, const rat *a, int digits)
{
	big q;
	char *dg = NULL, *buf;
	long x = 0, nd;
	int ex = 1;

	assert(digits >= 1);
	big_init(&q);
	if ((a->num.n > 0 && dec_round(&q, &x, &ex, a, digits)) ||
	    big_to_dec(&dg, &q)) {
		big_free(&q);
		return BIG_ENOMEM;
	}
	big_free(&q);
	for (nd = (long)strlen(dg); nd > 1 && dg[nd - 1] == '0'; nd--)
		;
	buf = xrealloc(NULL, (size_t)nd + (size_t)(x < 0 ? -x : x) + 32, 1);
	if (buf == NULL) {
		free(dg);
		return BIG_ENOMEM;
	}
	buf[0] = '-';
	layout(buf + a->num.neg, dg, nd, x, digits);
	free(dg);
	if (exact != NULL)
		*exact = ex;
	*s = buf;
	return BIG_OK;
}
