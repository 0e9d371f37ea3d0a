/*
 * exact.c: the exercise redone in exact arithmetic (see exact.h).
 *
 * Rationals are big.h's, each result a fresh read-only value in the
 * arena of the struct exact being computed, so that the functions below
 * take and return values (xq, xs) as plain numbers would, and the whole
 * computation is released at once (exact_free, or the next run).  An
 * invalid value (r == NULL) propagates through every operation like a
 * NaN; the first reason is kept in cx->err for the one-line message.
 *
 * cx is the run in progress: the arithmetic has no context argument, to
 * read like the formulas.  Not reentrant, as the printers are not.
 */
#include <assert.h>
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "exact.h"
#include "num.h"
#include "prim.h"

__extension__ typedef unsigned __int128 u128;

/* Reasons, kept in cx->err. */
enum { XE_SIZE = 1, XE_RADICALS, XE_DIVZERO, XE_NOMEM };

struct xnode {
	struct xnode *next;
	rat r;
};

static struct exact *cx;	/* the run in progress */

/*
 * The constants 0 to 4, allocation-free and shared: read-only rats
 * whose limbs are these statics (a zero has no limbs), tagged with
 * their denominator 1 = 2^0 5^0 (big.h's d25).
 */
static uint32_t small_limb[5] = { 0, 1, 2, 3, 4 };
static rat small_rat[5] = {
	{ { NULL, 0, 0, 0 }, { &small_limb[1], 1, 1, 0 }, 1, 0, 0 },
	{ { &small_limb[1], 1, 1, 0 }, { &small_limb[1], 1, 1, 0 }, 1, 0, 0 },
	{ { &small_limb[2], 1, 1, 0 }, { &small_limb[1], 1, 1, 0 }, 1, 0, 0 },
	{ { &small_limb[3], 1, 1, 0 }, { &small_limb[1], 1, 1, 0 }, 1, 0, 0 },
	{ { &small_limb[4], 1, 1, 0 }, { &small_limb[1], 1, 1, 0 }, 1, 0, 0 },
};
#define ONE (&small_rat[1].num)

static xq
bad(int why)
{
	xq r = { NULL };

	assert(cx != NULL);
	if (!cx->err)
		cx->err = why;
	return r;
}

/*
 * Nodes released by exact_free, with their limbs, for the next run's
 * values: in batch use every exercise builds about as many values as
 * the last, so after the first line fresh() rarely calls malloc.  The
 * pool holds at most the largest run's nodes; it stays reachable, so it
 * is not a leak, and it lasts until the process exits.
 */
static struct xnode *pool;

/* A fresh 0/1 in the arena, or NULL when out of memory. */
static rat *
fresh(void)
{
	struct xnode *n = pool;

	assert(cx != NULL);
	if (n != NULL) {
		pool = n->next;
		rat_set_zero(&n->r);	/* a pooled rat is valid: no allocation */
	} else {
		if ((n = malloc(sizeof *n)) == NULL)
			return NULL;
		if (rat_init(&n->r)) {
			rat_free(&n->r);
			free(n);
			return NULL;
		}
	}
	n->next = cx->arena;
	cx->arena = n;
	return &n->r;
}

/* Release X's values to the pool, their limbs kept for reuse. */
void
exact_free(struct exact *X)
{
	struct xnode *n, *next;

	assert(X != NULL);
	for (n = X->arena; n; n = next) {
		next = n->next;
		n->next = pool;
		pool = n;
	}
	X->arena = NULL;
}

/* Seal r, the result of an operation with status st, as a value. */
static xq
done(const rat *r, int st)
{
	xq q;

	if (r == NULL || st == BIG_ENOMEM)
		return bad(XE_NOMEM);
	if (st == BIG_EZERODIV)
		return bad(XE_DIVZERO);
	assert(st == BIG_OK);
	if (big_bits(&r->num) > EXACT_BITS || big_bits(&r->den) > EXACT_BITS)
		return bad(XE_SIZE);
	q.r = r;
	return q;
}

static xq
qi(int64_t n)
{
	xq r;
	rat *f;

	if (n >= 0 && n <= 4) {
		r.r = &small_rat[n];
		return r;
	}
	f = fresh();
	return done(f, f ? rat_set_i64(f, n, 1) : BIG_ENOMEM);
}

/* The integer k as a value (an intermediate: its size is not limited). */
static xq
qbig(const big *k)
{
	rat *f = fresh();
	xq r;

	if (f == NULL || rat_set_big(f, k, ONE))
		return bad(XE_NOMEM);
	r.r = f;
	return r;
}

#define QOK(x) ((x).r != NULL)

typedef int ratop(rat *, const rat *, const rat *);

static xq
qop(ratop *f, xq x, xq y)
{
	rat *r;

	if (!QOK(x))
		return x;
	if (!QOK(y))
		return y;
	r = fresh();
	return done(r, r ? f(r, x.r, y.r) : BIG_ENOMEM);
}

static int
qzero(xq x)
{
	return QOK(x) && x.r->num.n == 0;
}

static xq
qadd(xq x, xq y)
{
	if (qzero(x))
		return y;
	if (qzero(y))
		return x;
	return qop(rat_add, x, y);
}

static xq
qsub(xq x, xq y)
{
	return qzero(y) ? x : qop(rat_sub, x, y);
}

static xq
qneg(xq x)
{
	rat *r;

	if (!QOK(x) || qzero(x))
		return x;
	r = fresh();
	if (r == NULL || rat_copy(r, x.r))
		return bad(XE_NOMEM);
	r->num.neg = !r->num.neg;
	return done(r, BIG_OK);
}

static xq
qmul(xq x, xq y)
{
	if (qzero(x) || qzero(y))
		return QOK(x) ? (QOK(y) ? qi(0) : y) : x;
	return qop(rat_mul, x, y);
}

static xq
qdiv(xq x, xq y)
{
	/* x/1 = x (the cylinder's |axis|^2 of a unit axis) */
	if (QOK(x) && QOK(y) && !y.r->num.neg && big_cmp(&y.r->num, ONE) == 0 &&
	    big_cmp(&y.r->den, ONE) == 0)
		return x;
	return qop(rat_div, x, y);
}

/* Sign of x, exact; 0 for an invalid x (callers check validity). */
static int
qsign(xq x)
{
	return QOK(x) ? rat_sign(x.r) : 0;
}

/* ------------------------------------------------------------------ */
/* Surds a + b sqrt(k) */

static xs
S(xq a)
{
	xs r;

	r.a = a;
	r.b = qi(0);
	r.k = NULL;
	return r;
}

static xs
SBAD(int why)
{
	return S(bad(why));
}

int
exact_valid(const xs *v)
{
	return QOK(v->a) && QOK(v->b);
}

#define SOK(x) (QOK((x).a) && QOK((x).b))

static xs
snorm(xs r)
{
	if (SOK(r) && qzero(r.b))
		r.k = NULL;
	return r;
}

/* Do x and y have the same radical (or none)? */
static int
same_k(const big *x, const big *y)
{
	return x == y || (x && y && big_cmp(x, y) == 0);
}

static xs
sadd(xs x, xs y)
{
	xs r;

	if (!SOK(x))
		return x;
	if (!SOK(y))
		return y;
	if (x.k && y.k && !same_k(x.k, y.k))
		return SBAD(XE_RADICALS);
	r.a = qadd(x.a, y.a);
	r.b = qadd(x.b, y.b);
	r.k = x.k ? x.k : y.k;
	return snorm(r);
}

static xs
sneg(xs x)
{
	x.a = qneg(x.a);
	x.b = qneg(x.b);
	return x;
}

static xs
ssub(xs x, xs y)
{
	/* two rationals: one difference, not a negated copy and a sum */
	if (SOK(x) && SOK(y) && !x.k && !y.k)
		return S(qsub(x.a, y.a));
	return sadd(x, sneg(y));
}

static xs
sscale(xs x, xq q)
{
	x.a = qmul(x.a, q);
	x.b = qmul(x.b, q);
	return snorm(x);
}

/* b1 sqrt(k1) b2 sqrt(k2) = b1 b2 g sqrt(k1/g k2/g), g = gcd(k1, k2) */
static xs
smul_radicals(xs x, xs y)
{
	big g, k1, k2;
	rat *kk = fresh();
	xs r;
	int st;

	big_init(&g);
	big_init(&k1);
	big_init(&k2);
	st = kk == NULL || big_gcd(&g, x.k, y.k) ||
	    big_divmod(&k1, NULL, x.k, &g) || big_divmod(&k2, NULL, y.k, &g) ||
	    big_mul(&kk->num, &k1, &k2);
	r.a = qi(0);
	r.b = st ? bad(XE_NOMEM) : qmul(qmul(x.b, y.b), qbig(&g));
	r.k = st ? NULL : &kk->num;
	big_free(&g);
	big_free(&k1);
	big_free(&k2);
	if (!st && big_bits(r.k) > 2 * EXACT_BITS)
		return SBAD(XE_SIZE);
	return snorm(r);
}

static xs
smul(xs x, xs y)
{
	xs r;

	if (!SOK(x))
		return x;
	if (!SOK(y))
		return y;
	if (!x.k)
		return sscale(y, x.a);
	if (!y.k)
		return sscale(x, y.a);
	if (same_k(x.k, y.k)) {
		r.a = qadd(qmul(x.a, y.a), qmul(qmul(x.b, y.b), qbig(x.k)));
		r.b = qadd(qmul(x.a, y.b), qmul(x.b, y.a));
		r.k = x.k;
		return snorm(r);
	}
	if (qzero(x.a) && qzero(y.a))
		return smul_radicals(x, y);
	return SBAD(XE_RADICALS);
}

static xs
sdivq(xs x, xq q)
{
	x.a = qdiv(x.a, q);
	x.b = qdiv(x.b, q);
	return snorm(x);
}

/* x / y by the conjugate: x (a - b sqrt k) / (a^2 - b^2 k). */
static xs
sdiv(xs x, xs y)
{
	xs c;
	xq n;

	if (!SOK(y))
		return y;
	if (!y.k)
		return sdivq(x, y.a);
	c = y;
	c.b = qneg(c.b);
	n = qsub(qmul(y.a, y.a), qmul(qmul(y.b, y.b), qbig(y.k)));
	return sdivq(smul(x, c), n);
}

/*
 * Exact sign of a + b sqrt(k).  With opposite signs compare a^2 and
 * b^2 k, never equal because k is not a square: an^2 bd^2 against
 * bn^2 k ad^2, in temporaries past the size limit (the inputs are
 * bounded, so are these).  *ok = 0 when out of memory.
 */
static int
ssign(xs x, int *ok)
{
	big l, r, t;
	int sa, sb, c = 0, st;

	if (!SOK(x)) {
		*ok = 0;
		return 0;
	}
	sa = qsign(x.a);
	sb = qsign(x.b);
	if (!x.k || sb == 0)
		return sa;
	if (sa == 0 || sa == sb)
		return sb;
	big_init(&l);
	big_init(&r);
	big_init(&t);
	st = big_mul(&l, &x.a.r->num, &x.b.r->den) || big_mul(&l, &l, &l) ||
	    big_mul(&r, &x.b.r->num, &x.a.r->den) || big_mul(&r, &r, &r) ||
	    big_mul(&r, &r, x.k);
	if (st)
		*ok = 0;
	else
		c = big_cmpabs(&l, &r);
	big_free(&l);
	big_free(&r);
	big_free(&t);
	return c > 0 ? sa : sb;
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
qeval(xq x)
{
	long en, ed;
	long double n = big_top_ld(&x.r->num, &en), d = big_top_ld(&x.r->den, &ed);

	return scale2(n / d, en - ed);
}

static long double
keval(const big *k)
{
	long e;
	long double m = big_top_ld(k, &e);

	/* sqrt(m 2^e) with e even */
	if (e % 2) {
		m *= 2;
		e--;
	}
	return scale2(sqrtl(m), e / 2);
}

/*
 * x in long double; *scale (unless NULL) the magnitude of its terms,
 * |a| + |b| sqrt(k), for the rounding allowance: from the same
 * evaluations of the parts (a long double division each, and a square
 * root), not from a second round of them.
 */
static long double
seval_scale(xs x, long double *scale)
{
	long double a = qeval(x.a), bk = x.k ? qeval(x.b) * keval(x.k) : 0;

	if (scale != NULL)
		*scale = fabsl(a) + (x.k ? fabsl(bk) : 0);
	return x.k ? a + bk : a;
}

static long double
seval(xs x)
{
	return seval_scale(x, NULL);
}

/* floor(sqrt(n)) for n < 2^127. */
static u128
isqrt128(u128 n)
{
	u128 r = (u128)sqrtl((long double)n);

	while (r > 0 && r * r > n)
		r--;
	while ((r + 1) * (r + 1) <= n)
		r++;
	return r;
}

/*
 * n = s^2 k with k squarefree as far as trial division by every d up to
 * TRIAL (and a final square test of the cofactor) can tell: a cofactor
 * below TRIAL^3 with no factor up to TRIAL is a prime, a product of two
 * (a square only if it passes the square test), so every n < 10^18 is
 * simplified completely; a larger one may keep a square factor (still
 * correct, not simplest: *partial = 1).  For n < 2^127.
 */
#define TRIAL 1000000u
#define NTRIAL 78498		/* the primes up to TRIAL, 2 among them */
/*
 * squarefree128 tries the numbers 6j -+ 1 for a root up to WHEEL_MAX,
 * and for the first WHEEL_RUNS longer ones: building the table of
 * primes below takes about as long as one whole such run, so it pays
 * only where many radicands come (a batch), and a single exercise does
 * not wait for it.
 */
#define WHEEL_MAX 40000u
#define WHEEL_RUNS 4

/*
 * The odd primes up to TRIAL and their inverses mod 2^128, for the
 * radicands whose trial division is long (a root above WHEEL_MAX).
 * With q = n p^-1 mod 2^128 (mod 2^64 for a word n, the inverse's low
 * half), p divides n exactly when q p < 2^128 (2^64), as q is then
 * n/p, and otherwise q p = n + j 2^128 with j >= 1: two small products
 * instead of a 128-bit division a prime (Granlund and Montgomery,
 * "Division by invariant integers using multiplication", PLDI 1994,
 * section 9).  Sieved once, when a radicand first needs them (20 bytes
 * a prime, 1.5 MiB, static: no allocation to fail; about a
 * millisecond).  Trying only primes finds what trying every 6j -+ 1
 * finds: a composite's factors are divided out before it is reached.
 */
static struct {
	uint32_t p[NTRIAL];
	uint64_t inv_lo[NTRIAL], inv_hi[NTRIAL];
	size_t n;
} odd_primes;

static void
odd_primes_init(void)
{
	static unsigned char comp[TRIAL / 2 + 1];	/* 2i + 1 composite */
	uint64_t q, x;
	u128 x2;
	size_t i, j;
	int k;

	for (i = 1; 2 * i + 1 <= TRIAL; i++) {
		if (comp[i])
			continue;
		q = 2 * i + 1;
		for (j = (size_t)(q * q / 2); j <= TRIAL / 2; j += q)
			comp[j] = 1;
		assert(odd_primes.n < NTRIAL);
		/* Newton's x = x (2 - q x) doubles the good low bits:
		   q q = 1 mod 8 gives 3, five steps 96 >= 64, one more in
		   128 bits */
		for (x = q, k = 0; k < 5; k++)
			x *= 2 - q * x;
		x2 = (u128)x * (2 - (u128)q * x);
		odd_primes.p[odd_primes.n] = (uint32_t)q;
		odd_primes.inv_lo[odd_primes.n] = (uint64_t)x2;
		odd_primes.inv_hi[odd_primes.n++] = (uint64_t)(x2 >> 64);
	}
	assert(odd_primes.n == NTRIAL - 1);
}

/* Does the odd prime i divide n? */
static int
odd_prime_divides(u128 n, size_t i)
{
	uint64_t p = odd_primes.p[i];
	u128 q;

	if (n <= UINT64_MAX)
		return ((u128)((uint64_t)n * odd_primes.inv_lo[i]) * p) >> 64 ==
		    0;
	q = n * ((u128)odd_primes.inv_hi[i] << 64 | odd_primes.inv_lo[i]);
	/* q p < 2^128: its high word times p, and the carry of the low */
	return (u128)(uint64_t)(q >> 64) * p +
	    ((u128)(uint64_t)q * p >> 64) <= UINT64_MAX;
}

/* n /= p^e with e maximal; *sq *= p^(e/2), *kk *= p^(e%2). */
static void
take_u128(u128 *n, u128 *sq, u128 *kk, uint64_t p)
{
	int e;

	for (e = 0; *n % p == 0; e++)
		*n /= p;
	for (; e >= 2; e -= 2)
		*sq *= p;
	if (e)
		*kk *= p;
}

static void
squarefree128(u128 n, u128 *s, u128 *k, int *partial)
{
	static int runs;	/* long ones by the wheel */
	u128 sq = 1, kk = 1, r;
	uint64_t p, step = 4;
	size_t i;

	r = isqrt128(n);
	if (r <= WHEEL_MAX || (odd_primes.n == 0 && runs++ < WHEEL_RUNS)) {
		/* 2, 3, then 5, 7, 11, 13, ...: the numbers 6j -+ 1 */
		for (p = 2; p <= TRIAL && (u128)p * p <= n;
		    p += p < 5 ? (p == 2 ? 1 : 2) : (step = 6 - step))
			if (n % p == 0)
				take_u128(&n, &sq, &kk, p);
	} else {
		if (odd_primes.n == 0)
			odd_primes_init();
		/* 2, then the odd primes while p <= floor(sqrt(n)), that
		   is p^2 <= n, the root taken again when n shrinks */
		if (n % 2 == 0)
			take_u128(&n, &sq, &kk, 2);
		r = isqrt128(n);
		for (i = 0; i < odd_primes.n && odd_primes.p[i] <= r; i++)
			if (odd_prime_divides(n, i)) {
				take_u128(&n, &sq, &kk, odd_primes.p[i]);
				r = isqrt128(n);
			}
	}
	r = isqrt128(n);
	if (r * r == n)
		sq *= r;
	else {
		kk *= n;
		if (n >= (u128)TRIAL * TRIAL * TRIAL)
			*partial = 1;
	}
	*s = sq;
	*k = kk;
}

/* r = v (< 2^128), 32 bits at a time. */
static int
big_set_u128(big *r, u128 v)
{
	big t;
	int i, st = big_set_i64(r, 0);

	big_init(&t);
	for (i = 3; i >= 0 && !st; i--)
		st = big_shl(r, r, 32) ||
		    big_set_i64(&t, (int64_t)(uint32_t)(v >> (32 * i))) ||
		    big_add(r, r, &t);
	big_free(&t);
	return st;
}

/*
 * The primes below XS_TRIAL_BIG in products below 2^32, so that one pass
 * over a big number's limbs tests several: a list of groups, each its
 * product, its count and its primes; a product 0 ends it.
 */
static const uint32_t *
prime_groups(void)
{
	static uint32_t g[2 * XS_TRIAL_BIG];
	static int made;
	uint32_t p, q;
	size_t n = 0, head = 0;

	if (made)
		return g;
	g[0] = 1;
	g[1] = 0;
	for (p = 2; p < XS_TRIAL_BIG; p++) {
		for (q = 2; q * q <= p && p % q; q++)
			;
		if (q * q <= p)
			continue;
		if ((uint64_t)g[head] * p > UINT32_MAX) {
			head += 2 + g[head + 1];
			g[head] = 1;
			g[head + 1] = 0;
		}
		g[head] *= p;
		g[head + 2 + g[head + 1]++] = p;
	}
	n = head + 2 + g[head + 1];
	assert(n < sizeof g / sizeof g[0]);
	g[n] = 0;
	made = 1;
	return g;
}

/* n = n / p^e with e maximal; s *= p^(e/2), k *= p^(e%2).  n != 0. */
static int
take_prime(big *n, big *s, big *k, uint32_t p)
{
	big t;
	int e = 0, st = 0;

	big_init(&t);
	while (!st && big_rem_u32(n, p) == 0) {
		(void)big_div_u32(n, p);
		e++;
		if (e % 2 == 0)
			st = big_set_i64(&t, p) || big_mul(s, s, &t);
	}
	if (!st && e % 2)
		st = big_set_i64(&t, p) || big_mul(k, k, &t);
	big_free(&t);
	return st;
}

/*
 * Can m >= 0 be a perfect square?  0 when its residues mod 64, 63, 65
 * and 11 are not squares' residues there (the classic filter: a
 * non-square passes it with probability 12/64 16/63 21/65 6/11, under
 * 1%), so that the cofactor left after trial division, a square almost
 * never, takes its Newton square root only when it may be one.
 */
static int
maybe_square(const big *m)
{
	static unsigned char sq64[64], sq63[63], sq65[65], sq11[11];
	static int made;
	uint32_t r;
	unsigned i;

	if (!made) {
		for (i = 0; i < 65; i++) {
			sq64[i * i % 64] = sq63[i * i % 63] = 1;
			sq65[i * i % 65] = sq11[i * i % 11] = 1;
		}
		made = 1;
	}
	if (m->n == 0)
		return 1;
	if (!sq64[m->d[0] % 64])
		return 0;
	r = big_rem_u32(m, 63 * 65 * 11);
	return sq63[r % 63] && sq65[r % 65] && sq11[r % 11];
}

/*
 * n = s^2 k as far as trial division tells (exact.h), n >= 1: the u128
 * one below 2^127, else the primes below XS_TRIAL_BIG and a square test.
 * s and k are fresh; a status.
 */
static int
squarefree(const big *n, big *s, big *k, int *partial)
{
	const uint32_t *g;
	big m, r;
	int st, perfect;

	assert(big_sign(n) > 0);
	if (big_bits(n) < 127) {
		u128 v = 0, vs, vk;
		size_t i;

		for (i = n->n; i-- > 0;)
			v = v << 32 | n->d[i];
		squarefree128(v, &vs, &vk, partial);
		return big_set_u128(s, vs) || big_set_u128(k, vk);
	}
	big_init(&m);
	big_init(&r);
	st = big_copy(&m, n) || big_set_i64(s, 1) || big_set_i64(k, 1);
	for (g = prime_groups(); !st && *g; g += 2 + g[1]) {
		uint32_t rem = big_rem_u32(&m, g[0]), i;

		for (i = 0; !st && i < g[1]; i++)
			if (rem % g[2 + i] == 0)
				st = take_prime(&m, s, k, g[2 + i]);
	}
	perfect = 0;
	if (!st && maybe_square(&m))
		st = big_sqrt(&r, &perfect, &m);
	if (!st && perfect)
		st = big_mul(s, s, &r);
	else if (!st) {
		st = big_mul(k, k, &m);
		big_set_i64(&r, (int64_t)XS_TRIAL_BIG * XS_TRIAL_BIG *
		    XS_TRIAL_BIG);
		if (big_cmp(&m, &r) >= 0)
			*partial = 1;
	}
	big_free(&m);
	big_free(&r);
	return st;
}

/*
 * x's denominator 2^e2 5^e5 (its d25 tag) = s^2 k with s = 2^(e2/2)
 * 5^(e5/2) and k = 2^(e2%2) 5^(e5%2), squarefree: what squarefree()
 * finds by trial division, read off the tag.  s and k are fresh.
 */
static int
squarefree25(const rat *x, big *s, big *k)
{
	assert(x->d25);
	return big_set_pow25(s, x->e2 / 2, x->e5 / 2) ||
	    big_set_pow25(k, x->e2 % 2, x->e5 % 2);
}

/*
 * sqrt(p/q) for p/q >= 0 (p, q coprime): with p = s1^2 k1, q = s2^2 k2,
 * sqrt(p/q) = s1 sqrt(k1 k2) / (s2 k2), k1 k2 squarefree as k1 and k2
 * are and coprime.  The parts are simplified apart, as each is smaller
 * than p q (and q is mostly 2s and 5s for typed decimals).
 */
static xs
ssqrt(xq x)
{
	rat *s1 = fresh(), *k1 = fresh(), *s2 = fresh(), *k2 = fresh();
	rat *k = fresh();
	xs r;

	if (!QOK(x))
		return S(x);
	if (qsign(x) < 0)
		return SBAD(XE_DIVZERO);
	if (qzero(x))
		return S(x);
	if (!s1 || !k1 || !s2 || !k2 || !k ||
	    squarefree(&x.r->num, &s1->num, &k1->num, &cx->unsimplified) ||
	    (x.r->d25 ? squarefree25(x.r, &s2->num, &k2->num) :
	    squarefree(&x.r->den, &s2->num, &k2->num, &cx->unsimplified)) ||
	    big_mul(&k->num, &k1->num, &k2->num) ||
	    big_mul(&s2->num, &s2->num, &k2->num))
		return SBAD(XE_NOMEM);
	if (big_bits(&k->num) > 2 * EXACT_BITS)
		return SBAD(XE_SIZE);
	r.a = qi(0);
	r.b = qdiv(done(s1, BIG_OK), done(s2, BIG_OK));
	r.k = &k->num;
	if (big_cmp(r.k, ONE) == 0)
		return S(r.b);
	return snorm(r);
}

/* ------------------------------------------------------------------ */
/* Reading the words as typed */

/*
 * The number s[0..len-1] (num.h's grammar, already checked by parse.c);
 * *st the status of rat_from_dec.  Its signs may be U+2212 (num_sign),
 * which rat_from_dec does not take: those are rewritten as "-" first.
 */
static xq
read_number(const char *s, size_t len, int *st)
{
	rat *r = fresh();
	char *t;
	size_t i, n = 0;

	/* U+2212 is the bytes E2 88 92: without an E2 the word is as typed */
	if (r != NULL && memchr(s, 0xE2, len) == NULL) {
		*st = rat_from_dec(r, s, len);
		if (*st == BIG_ESYNTAX || *st == BIG_EZERODIV)
			return bad(XE_DIVZERO);
		return done(r, *st == BIG_ERANGE ? BIG_OK : *st);
	}
	t = malloc(len + 1);
	*st = BIG_ENOMEM;
	if (r && t) {
		for (i = 0; i < len; i++) {
			int neg = 0;
			size_t k = num_sign(s + i, len - i, &neg);

			t[n++] = k == 3 ? '-' : s[i];
			i += k == 3 ? 2 : 0;
		}
		*st = rat_from_dec(r, t, n);
	}
	free(t);
	if (*st == BIG_ESYNTAX || *st == BIG_EZERODIV)
		return bad(XE_DIVZERO);	/* parse.c let a bad word through */
	return done(r, *st == BIG_ERANGE ? BIG_OK : *st);
}

/* The value of parameter i as typed: n components into v; the first
   failing status into *st. */
static void
read_param(const struct exercise *ex, int i, xq *v, int n, int *st)
{
	const char *w = ex->input.pv[i].word, *s, *e;
	int j, sj;

	s = strchr(w, '=') + 1;
	if (*s == '(')
		s++;
	for (j = 0; j < 3; j++)
		v[j] = qi(0);
	*st = BIG_OK;
	for (j = 0; j < n && *s; j++) {
		e = s;
		while (*e && *e != ',' && *e != ')')
			e++;
		v[j] = read_number(s, (size_t)(e - s), &sj);
		if (sj == BIG_ERANGE)
			v[j] = bad(XE_SIZE);
		if (!*st)
			*st = sj;
		s = *e == ',' ? e + 1 : e;
	}
}

/* The exact value of a finite double; the defaults 0 and 1 (and the
   other shared constants) without an allocation. */
static xq
qdouble(double x)
{
	rat *r;

	if (x == 0 || x == 1 || x == 2 || x == 3 || x == 4)
		return qi((int64_t)x);
	r = fresh();
	return done(r, r ? rat_from_double(r, x) : BIG_ENOMEM);
}

/*
 * Is q not the double x exactly (the typed number was rounded)?  Every
 * double is m 2^e, so a q whose reduced denominator has a factor 5 (as
 * most typed decimals have: 0.1 = 1/(2 5)) is no double at all, and
 * that is read from its tag without building x's value.
 */
static int
rounded_input(xq q, double x)
{
	xq e;
	int c = 1;

	if (q.r->d25 && q.r->e5 > 0)
		return 1;
	/*
	 * q = n/2^e2 with |n| < 2^53 and e2 <= 1074 is n 2^(1074-e2)
	 * 2^-1074, a multiple of the smallest subnormal with at most 53
	 * significant bits: a double, so ldexp makes it exactly, and the
	 * comparison with x is exact.
	 */
	if (q.r->d25 && q.r->e2 <= 1074 && big_bits(&q.r->num) <= 53) {
		const big *n = &q.r->num;
		uint64_t m = n->n == 0 ? 0 : n->n == 1 ? n->d[0] :
		    (uint64_t)n->d[1] << 32 | n->d[0];
		double v = ldexp((double)m, -q.r->e2);

		return (n->neg ? -v : v) != x;
	}
	e = qdouble(x);
	return QOK(e) && rat_cmp(&c, q.r, e.r) == 0 && c != 0;
}

/*
 * A parameter: the typed word when given, else the double itself: the
 * default the parser filled in (0, 1, the axis 0,0,1, tmin 0), or a
 * value without a word (a scene's primitives and ray are shown from
 * their doubles).
 */
static void
param(const struct exercise *ex, int i, const double *dflt, xs *v, int n,
    char *why, size_t nwhy)
{
	const char *w = ex->input.pv[i].word;
	xq q[3];
	int j, st = BIG_OK;

	if (w == NULL)
		w = prims[ex->prim]->params[i].name;
	if (ex->input.pv[i].word)
		read_param(ex, i, q, n, &st);
	else
		for (j = 0; j < n; j++)
			q[j] = qdouble(dflt[j]);
	for (j = 0; j < n; j++) {
		v[j] = S(q[j]);
		if (!QOK(q[j]) && !*why) {
			if (st == BIG_ERANGE)
				snprintf(why, nwhy, "%.80s: more digits or a "
				    "larger exponent than exact arithmetic "
				    "takes", w);
			else if (cx->err == XE_SIZE)
				snprintf(why, nwhy, "%.80s: beyond the exact "
				    "size limit of %d bits", w, EXACT_BITS);
			else
				snprintf(why, nwhy, "%.80s: out of memory", w);
		}
		/* is the typed number a double itself? */
		if (ex->input.pv[i].word && QOK(q[j]) && rounded_input(q[j],
		    dflt[j]))
			cx->rounded = 1;
		/* the double is the rounding of the rational, or a bug */
		if (QOK(q[j]) && fabsl(qeval(q[j]) - dflt[j]) >
		    4 * DBL_EPSILON * fabs(dflt[j]) + DBL_MIN) {
			v[j] = SBAD(XE_SIZE);
			if (!*why)
				snprintf(why, nwhy, "%.80s: the exact value "
				    "does not match the parsed one", w);
		}
	}
	/* a 2D vector's z is 0; a number (n == 1) has no more slots */
	for (; n > 1 && j < 3; j++)
		v[j] = S(qi(0));
}

/* ------------------------------------------------------------------ */
/* Vectors of surds (rational here) */

/*
 * Operands that rat_dot takes in one pass, no result of it can differ
 * from the step-by-step sum's: valid rationals, d25-tagged, of at most
 * FAST_BITS bits a numerator or denominator.  With FAST_BITS =
 * EXACT_BITS/8 a product has at most EXACT_BITS/4 bits a part, a sum of
 * up to four over their lcm (2^max a 5^max b, at most the product of
 * two such denominators) at most EXACT_BITS/2 + 2: no partial sum the
 * step-by-step code seals can reach the size limit, so both ways give
 * the same value and the same validity.
 */
#define FAST_BITS (EXACT_BITS / 8)

static int
fast_q(const xs *v)
{
	return SOK(*v) && v->k == NULL && v->a.r->d25 &&
	    big_bits(&v->a.r->num) <= FAST_BITS &&
	    big_bits(&v->a.r->den) <= FAST_BITS;
}

/*
 * *out = sum of (neg[i] ? -1 : 1) x[i] y[i], i < n <= 4, as one rat_dot
 * (big.h) when every operand is fast_q: the products and sums without a
 * value, a reduction or a size check each.  0 when it does not apply
 * (the caller adds step by step), else 1.
 */
static int
qdot(const xs *x, const xs *y, const signed char *neg, int n, xs *out)
{
	const rat *xr[4], *yr[4];
	rat *f;
	int i, st;

	assert(n >= 1 && n <= 4);
	for (i = 0; i < n; i++) {
		if (!fast_q(&x[i]) || !fast_q(&y[i]))
			return 0;
		xr[i] = x[i].a.r;
		yr[i] = y[i].a.r;
	}
	if ((f = fresh()) == NULL) {
		*out = SBAD(XE_NOMEM);
		return 1;
	}
	st = rat_dot(f, xr, yr, neg, n);
	assert(st != BIG_EDOM);		/* fast_q checked the tags */
	*out = S(done(f, st));
	return 1;
}

static xs
sdot(const xs *x, const xs *y, int n)
{
	xs r = S(qi(0));
	int i;

	if (n >= 1 && qdot(x, y, NULL, n, &r))
		return r;
	for (i = 0; i < n; i++)
		r = sadd(r, smul(x[i], y[i]));
	return r;
}

static void
svsub(const xs *x, const xs *y, xs *r, int n)
{
	int i;

	for (i = 0; i < 3; i++)
		r[i] = i < n ? ssub(x[i], y[i]) : S(qi(0));
}

static void
scross(const xs *x, const xs *y, xs *r)
{
	xs t[3];
	int i;

	static const signed char minus[2] = { 0, 1 };

	for (i = 0; i < 3; i++) {
		xs u[2], v[2];

		u[0] = x[(i + 1) % 3];
		v[0] = y[(i + 2) % 3];
		u[1] = x[(i + 2) % 3];
		v[1] = y[(i + 1) % 3];
		if (!qdot(u, v, minus, 2, &t[i]))
			t[i] = ssub(smul(u[0], v[0]), smul(u[1], v[1]));
	}
	memcpy(r, t, sizeof t);
}

/*
 * o + t d, as sadd(o, smul(t, d)): for rational o and d (fast_q) and a
 * t whose parts are at most FAST_BITS bits (so that no partial result
 * of the step-by-step code reaches the size limit), the rational part
 * is rat_axpy's one pass and the radical part tb d a product.
 */
static xs
saxpy(xs o, xs t, xs d)
{
	xs r;
	rat *f;
	int st;

	if (!fast_q(&o) || !fast_q(&d) || !SOK(t) ||
	    big_bits(&t.a.r->num) > FAST_BITS ||
	    big_bits(&t.a.r->den) > FAST_BITS)
		return sadd(o, smul(t, d));
	if ((f = fresh()) == NULL)
		return SBAD(XE_NOMEM);
	st = rat_axpy(f, o.a.r, t.a.r, d.a.r);
	assert(st != BIG_EDOM);		/* fast_q checked the tags */
	r.a = done(f, st);
	r.b = qmul(t.b, d.a);
	r.k = t.k;
	return snorm(r);
}

/* o + t d */
static void
spoint(const xs *o, const xs *d, xs t, xs *p, int n)
{
	int i;

	for (i = 0; i < 3; i++)
		p[i] = i < n ? saxpy(o[i], t, d[i]) : S(qi(0));
}

/* ------------------------------------------------------------------ */
/* Agreement with the library's doubles */

/*
 * Does the exact v agree with the double x to rounding?  Allowed: the
 * library's own bound err, 32 ulp of the larger of x and v's terms (the
 * inputs were rounded to double, the long double evaluation rounds).
 * A NaN (a method other than stable) agrees with no exact value: every
 * comparison with it is false, so it is tested first.
 */
static int
check(struct exact *X, const char *name, const xs *v, double x, double err)
{
	long double e, tol, scale;

	if (!SOK(*v) || cx->und)
		return 0;
	e = seval_scale(*v, &scale);
	tol = err + 32 * DBL_EPSILON * (fabsl(e) + scale + fabs(x)) + DBL_MIN;
	if (!isnan(x) && fabsl(e - (long double)x) <= tol)
		return 0;
	/* the first disagreement is the one said */
	if (X->agree)
		snprintf(X->disagree, sizeof X->disagree, "%s: exact %.17Lg, "
		    "library %.17g", name, e, x);
	X->agree = 0;
	return 1;
}

/* A verdict differs: X->vagree too (whatever a step said before). */
static void
verdict(struct exact *X, const char *what, int exact, int lib)
{
	if (cx->und || exact == lib)
		return;
	if (X->vagree) {
		/* in words: a case by its name, a yes-no test as one */
		if (strcmp(what, "case") == 0)
			snprintf(X->disagree, sizeof X->disagree, "case: "
			    "exact %s, library %s", rc_case_name(exact),
			    rc_case_name(lib));
		else if (strcmp(what, "number of hits") == 0)
			snprintf(X->disagree, sizeof X->disagree, "%s: exact "
			    "%d, library %d", what, exact, lib);
		else
			snprintf(X->disagree, sizeof X->disagree, "%s: exact "
			    "%s, library %s", what, exact ? "yes" : "no",
			    lib ? "yes" : "no");
	}
	X->agree = 0;
	X->vagree = 0;
}

static int
sgn(struct exact *X, xs v)
{
	int ok = 1, s = ssign(v, &ok);

	if (!ok) {
		cx->und = 1;
		if (SOK(v) && !*X->why)
			snprintf(X->why, sizeof X->why, "out of memory for "
			    "an exact comparison");
	}
	return s;
}

/*
 * The sign of x - y, as sgn(X, ssub(x, y)) gives it: for two rationals
 * small enough that their difference could not reach the size limit
 * (small_q: at most EXACT_BITS/8 bits a part, so the difference has at
 * most EXACT_BITS/4 + 1), by rat_cmp's cross products, without making
 * the difference a value.
 */
static int
small_q(const xs *v)
{
	return SOK(*v) && v->k == NULL &&
	    big_bits(&v->a.r->num) <= FAST_BITS &&
	    big_bits(&v->a.r->den) <= FAST_BITS;
}

static int
scmp(struct exact *X, xs x, xs y)
{
	int c;

	if (small_q(&x) && small_q(&y)) {
		if (rat_cmp(&c, x.a.r, y.a.r) == BIG_OK)
			return c;
		/* as the difference that could not be made: no value, and
		   no sign */
		(void)bad(XE_NOMEM);
		cx->und = 1;
		return 0;
	}
	return sgn(X, ssub(x, y));
}

/*
 * Is t in the ray's interval?  The library decides "front" on the exact
 * t for the given doubles; here both t and the ends are the exact values
 * as typed, so the two agree wherever the typed numbers are doubles.
 */
static int
in_interval(struct exact *X, xs t)
{
	return scmp(X, t, X->ray_lo) >= 0 &&
	    (X->ray_hi_inf || scmp(X, X->ray_hi, t) >= 0);
}

/* The interval's ends from the words tmin and tmax (defaults 0, inf). */
static void
ray_interval(const struct exercise *ex, struct exact *X)
{
	/* the slots of tmin and tmax, looked up by name once a primitive */
	static int slot[RC_NPRIM][2], known[RC_NPRIM];
	int lo, hi;

	assert(ex->prim >= 0 && ex->prim < RC_NPRIM);
	if (!known[ex->prim]) {
		slot[ex->prim][0] = param_index(ex->prim, "tmin");
		slot[ex->prim][1] = param_index(ex->prim, "tmax");
		known[ex->prim] = 1;
	}
	lo = slot[ex->prim][0];
	hi = slot[ex->prim][1];

	param(ex, lo, &ex->ray.tmin, &X->ray_lo, 1, X->why, sizeof X->why);
	X->ray_hi_inf = ex->ray.tmax == INFINITY;
	X->ray_hi = S(qi(0));
	if (!X->ray_hi_inf)
		param(ex, hi, &ex->ray.tmax, &X->ray_hi, 1, X->why,
		    sizeof X->why);
}

/* Compare the exact hits with ex->res.hits. */
static void
pair_hits(const struct exercise *ex, struct exact *X)
{
	const rc_result *r = &ex->res;
	int i, j;

	if ((r->flags & RC_FLAG_OVERFLOW) || cx->und)
		return;
	verdict(X, "number of hits", X->nhits, r->nhits);
	if (X->nhits != r->nhits)
		return;
	X->hits_paired = 1;
	for (i = 0; i < r->nhits; i++) {
		const rc_hit *h = &r->hits[i];

		if (check(X, "t", &X->hit[i].t, h->t, h->t_err)) {
			/* the promise broken is said, over a step's */
			if (X->vagree && strncmp(X->disagree, "t: ", 3) != 0)
				snprintf(X->disagree, sizeof X->disagree,
				    "t: beyond t_err of the exact value");
			X->vagree = 0;
		}
		for (j = 0; j < ex->dim; j++)
			check(X, "point", &X->hit[i].p[j], h->point[j],
			    fabs(ex->ray.d[j]) * h->t_err);
		verdict(X, "front", in_interval(X, X->hit[i].t), h->front);
	}
}

static void
set_hit(struct exact *X, const xs *o, const xs *d, xs t, int n)
{
	struct xhit *h = &X->hit[X->nhits++];

	h->t = t;
	spoint(o, d, t, h->p, n);
}

/* ------------------------------------------------------------------ */
/* The quadratic of sphere and cylinder */

static void
quad_roots(struct exact *X)
{
	xs sq, two_a;
	int s;

	X->b2 = smul(X->b, X->b);
	X->ac4 = smul(smul(S(qi(4)), X->a), X->c);
	X->disc = ssub(X->b2, X->ac4);
	s = sgn(X, X->disc);
	X->kase = s > 0 ? RC_CASE_TWO : s == 0 ? RC_CASE_ONE : RC_CASE_NONE;
	if (s < 0)
		return;		/* no roots: 2a is not needed */
	two_a = smul(S(qi(2)), X->a);
	if (s == 0) {
		X->nroots = 1;
		X->root[0] = sdiv(sneg(X->b), two_a);
	} else if (s > 0) {
		sq = ssqrt(X->disc.a);
		X->nroots = 2;
		X->root[0] = sdiv(ssub(sneg(X->b), sq), two_a);
		X->root[1] = sdiv(sadd(sneg(X->b), sq), two_a);
	}
}

void
exact_sphere(const struct exercise *ex, struct exact *X)
{
	xs o[3], d[3], c[3], r, f[3];
	int n = ex->dim, i;
	const rc_quad_steps *q = &ex->res.steps.sphere;
	double mb = 0, mc = 0, round_b, round_disc;

	param(ex, 0, ex->ray.o, o, n, X->why, sizeof X->why);
	param(ex, 1, ex->ray.d, d, n, X->why, sizeof X->why);
	param(ex, 2, ex->g.sphere.c, c, n, X->why, sizeof X->why);
	param(ex, 3, &ex->g.sphere.r, &r, 1, X->why, sizeof X->why);
	svsub(o, c, f, n);
	X->a = sdot(d, d, n);
	X->b = smul(S(qi(2)), sdot(d, f, n));
	{
		/* c = f.f - r r in one pass where it can be */
		xs u[4];
		signed char ng[4] = { 0, 0, 0, 0 };

		memcpy(u, f, (size_t)n * sizeof *u);
		u[n] = r;
		ng[n] = 1;
		if (!qdot(u, u, ng, n + 1, &X->c))
			X->c = ssub(sdot(f, f, n), smul(r, r));
	}
	quad_roots(X);
	/*
	 * The typed numbers reach the library rounded to doubles, each by
	 * a relative u = DBL_EPSILON/2: b = 2 d.(o - c) moves by up to
	 * about 3u 2 sum |d_i| (|o_i| + |c_i|), c by 3u (sum (|o_i| +
	 * |c_i|)^2 + r^2), and the discriminant by 2|b| db + 4|c| da +
	 * 4a dc (first order; computed from the library's doubles, with a
	 * factor 2 to spare).  That is allowed beside the library's own
	 * error, as cancellation in b or the discriminant makes it large
	 * next to the value itself.
	 */
	for (i = 0; i < n; i++) {
		double m = fabs(ex->ray.o[i]) + fabs(ex->g.sphere.c[i]);

		mb += 2 * fabs(ex->ray.d[i]) * m;
		mc += m * m;
	}
	mc += ex->g.sphere.r * ex->g.sphere.r;
	round_b = 3 * DBL_EPSILON * mb;
	round_disc = 3 * DBL_EPSILON * (2 * fabs(q->b) * mb +
	    4 * fabs(q->c) * q->a + 4 * q->a * mc);
	/*
	 * The geometric method stops early where the origin is outside
	 * (c' > 0) and the centre behind it (t_ca < 0, b > 0): no hits,
	 * case "behind".  It has no a, b, c' of its own to check.
	 */
	if (ex->method == RC_METHOD_GEOMETRIC && ex->ray.tmin >= 0 &&
	    sgn(X, X->c) > 0 && sgn(X, X->b) > 0)
		X->kase = RC_CASE_BEHIND;
	verdict(X, "case", X->kase, ex->res.kase);
	if (X->kase == RC_CASE_BEHIND)
		return;
	for (i = 0; i < X->nroots; i++)
		set_hit(X, o, d, X->root[i], n);
	if (ex->method != RC_METHOD_GEOMETRIC) {
		check(X, "a", &X->a, q->a, 0);
		check(X, "b", &X->b, q->b, round_b);
		check(X, "discriminant", &X->disc, q->disc, q->disc_err +
		    round_disc);
	}
	pair_hits(ex, X);
}

/*
 * What the library's height s = ((o - c).w + t d.w)/|w| of a root may be
 * off by beside its own rounding: s cancels where the hit is near the
 * plane through c across the axis, so its error is relative to the terms'
 * magnitudes (sum |o_i - c_i||w_i| + |t| sum |d_i||w_i|)/|w|, not to s.
 * Each dot product and the sum round by a few u of those (u =
 * DBL_EPSILON/2; 6 roundings at most on a term's path, and |w| one
 * more); 32 DBL_EPSILON of them is 64u, ten times that, the same spare
 * as check's own 32 ulp.  (fuzz_exact found s = 6.4e-231 exactly, the
 * library's 3.5e-230: a cancellation, not a wrong side.)
 */
static double
s_scale(const struct exercise *ex, double t)
{
	const double *o = ex->ray.o, *d = ex->ray.d, *c = ex->g.cyl.c;
	const double *w = ex->g.cyl.axis;
	double mf = 0, md = 0, len;
	int i;

	for (i = 0; i < 3; i++) {
		mf += fabs(o[i] - c[i]) * fabs(w[i]);
		md += fabs(d[i]) * fabs(w[i]);
	}
	len = sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]);
	if (!(len > 0) || !isfinite(t))
		return 0;
	/* and t's own error, at least the spacing of doubles at 0 where the
	   exact root is below it and t = 0 (then s uses 0: fuzz_exact found
	   s = -9.2e-169 exactly, the library's 6.7e-171 from t = 0 for an
	   exact 1e-401, with |d.w| = 1e234) */
	return (32 * DBL_EPSILON * (mf + fabs(t) * md) + 0x1p-1074 * md) /
	    len;
}

/*
 * The cylinder's derivation redone exactly, step for step as the library
 * and show_cylinder take it: the projection across the axis, the side's
 * quadratic and roots, their heights, the caps.  One function, as
 * show_cylinder is one: each step uses the values of the steps before.
 */
void
exact_cylinder(const struct exercise *ex, struct exact *X)
{
	const rc_cylinder_steps *st = &ex->res.steps.cylinder;
	xs o[3], d[3], c[3], w[3], r, h, f[3], dp[3], m, fw, dw, il, len;
	xs cand[4];
	int nc = 0, i, lo, hi, finite = ex->g.cyl.h > 0;
	int open = finite && ex->g.cyl.open, wall;

	param(ex, 0, ex->ray.o, o, 3, X->why, sizeof X->why);
	param(ex, 1, ex->ray.d, d, 3, X->why, sizeof X->why);
	param(ex, 2, &ex->g.cyl.r, &r, 1, X->why, sizeof X->why);
	param(ex, 3, ex->g.cyl.c, c, 3, X->why, sizeof X->why);
	param(ex, 4, ex->g.cyl.axis, w, 3, X->why, sizeof X->why);
	if (finite)
		param(ex, 5, &ex->g.cyl.h, &h, 1, X->why, sizeof X->why);
	else
		h = S(qi(0));
	svsub(o, c, f, 3);
	m = sdot(w, w, 3);
	fw = sdot(f, w, 3);		/* (o - c).w, |w| times fw of lib */
	dw = sdot(d, w, 3);
	for (i = 0; i < 3; i++) {
		X->fperp[i] = ssub(f[i], sdiv(smul(fw, w[i]), m));
		dp[i] = ssub(d[i], sdiv(smul(dw, w[i]), m));
	}
	il = ssqrt(sdiv(S(qi(1)), m).a);	/* 1/|w| */
	len = smul(m, il);			/* |w| */
	X->dw = smul(dw, il);
	X->fw = smul(fw, il);
	X->a = sdot(dp, dp, 3);
	X->b = smul(S(qi(2)), sdot(dp, X->fperp, 3));
	X->c = ssub(sdot(X->fperp, X->fperp, 3), smul(r, r));
	if (sgn(X, X->a) == 0) {
		X->kase = RC_CASE_PARALLEL;
		X->b2 = X->ac4 = X->disc = S(qi(0));
	} else
		quad_roots(X);
	verdict(X, "case", X->kase, ex->res.kase);
	/* a line in the wall (parallel, c' = 0) */
	wall = X->kase == RC_CASE_PARALLEL && sgn(X, X->c) == 0;
	for (i = 0; i < X->nroots; i++) {
		X->side_ok[i] = 1;
		if (finite) {
			/* s = (p - c).w/|w| = (fw + t dw)/|w| */
			X->s[i] = smul(sadd(fw, smul(X->root[i], dw)), il);
			X->side_ok[i] = sgn(X, X->s[i]) >= 0 &&
			    scmp(X, h, X->s[i]) >= 0;
			/* a root beyond the double range is an overflow (the
			   library's t is DBL_MAX, its s that t's): nothing of
			   it to compare */
			if (fabs(st->q.t[i]) < DBL_MAX) {
				check(X, "s", &X->s[i], st->s[i], s_scale(ex,
				    st->q.t[i]));
				verdict(X, "side in [0, h]", X->side_ok[i],
				    st->side_ok[i]);
			}
		}
		if (X->side_ok[i])
			cand[nc++] = X->root[i];
	}
	if (finite && sgn(X, dw) != 0) {
		X->caps = 1;
		for (i = 0; i < 2; i++) {
			xs num = i == 0 ? sneg(fw) : ssub(smul(h, len), fw);
			xs t = sdiv(num, dw);

			X->t_cap[i] = t;
			/* |f_perp + t d_perp|^2 = a t^2 + b t + c + r^2 */
			X->rho2[i] = sadd(sadd(smul(X->a, smul(t, t)),
			    smul(X->b, t)), sadd(X->c, smul(r, r)));
			/* open: no cap to hit, but the rims end a line in
			   the wall */
			X->cap_ok[i] = !open && scmp(X, smul(r, r), X->rho2[i]) >=
			    0;
			/* as a side root's: beyond the double range, the
			   library's DBL_MAX is an overflow, not a value */
			if (fabs(st->t_cap[i]) < DBL_MAX) {
				check(X, "cap t", &X->t_cap[i], st->t_cap[i],
				    0);
				verdict(X, "cap within r", X->cap_ok[i],
				    st->cap_ok[i]);
			}
			if (X->cap_ok[i] || (open && wall))
				cand[nc++] = t;
		}
	}
	/* the ray lies in the surface: its one hit is at tmin */
	if (!finite && wall)
		cand[nc++] = X->ray_lo;
	if (nc == 0) {
		pair_hits(ex, X);
		return;
	}
	lo = hi = 0;
	for (i = 1; i < nc; i++) {
		if (scmp(X, cand[i], cand[lo]) < 0)
			lo = i;
		if (scmp(X, cand[i], cand[hi]) > 0)
			hi = i;
	}
	set_hit(X, o, d, cand[lo], 3);
	if (scmp(X, cand[hi], cand[lo]) != 0 && (finite || nc >= 2))
		set_hit(X, o, d, cand[hi], 3);
	pair_hits(ex, X);
}

void
exact_plane(const struct exercise *ex, struct exact *X)
{
	xs o[3], d[3], n[3], p[3];
	int dim = ex->dim, sd, sn;

	param(ex, 0, ex->ray.o, o, dim, X->why, sizeof X->why);
	param(ex, 1, ex->ray.d, d, dim, X->why, sizeof X->why);
	param(ex, 2, ex->g.plane.n, n, dim, X->why, sizeof X->why);
	if (ex->g.plane.has_point) {
		param(ex, 4, ex->g.plane.p, p, dim, X->why, sizeof X->why);
		X->D = sdot(p, n, dim);
	} else
		param(ex, 3, &ex->g.plane.D, &X->D, 1, X->why, sizeof X->why);
	X->num = ssub(X->D, sdot(o, n, dim));
	X->den = sdot(d, n, dim);
	sd = sgn(X, X->den);
	sn = sgn(X, X->num);
	if (sd != 0) {
		X->kase = RC_CASE_ONE;
		X->t = sdiv(X->num, X->den);
		set_hit(X, o, d, X->t, dim);
		memcpy(X->P, X->hit[0].p, sizeof X->P);
	} else if (sn == 0) {
		/* every t is a hit: the one reported is tmin */
		X->kase = RC_CASE_CONTAINED;
		set_hit(X, o, d, X->ray_lo, dim);
	} else
		X->kase = RC_CASE_PARALLEL;
	verdict(X, "case", X->kase, ex->res.kase);
	pair_hits(ex, X);
}

void
exact_triangle(const struct exercise *ex, struct exact *X)
{
	const rc_triangle_steps *st = &ex->res.steps.triangle;
	xs o[3], d[3], V[3][3], NN;
	int i, j;

	param(ex, 0, ex->ray.o, o, 3, X->why, sizeof X->why);
	param(ex, 1, ex->ray.d, d, 3, X->why, sizeof X->why);
	param(ex, 2, ex->g.tri.A, V[0], 3, X->why, sizeof X->why);
	param(ex, 3, ex->g.tri.B, V[1], 3, X->why, sizeof X->why);
	param(ex, 4, ex->g.tri.C, V[2], 3, X->why, sizeof X->why);
	for (i = 0; i < 3; i++)
		svsub(V[(i + 1) % 3], V[i], X->edge[i], 3);
	scross(X->edge[0], (xs[3]){ sneg(X->edge[2][0]), sneg(X->edge[2][1]),
	    sneg(X->edge[2][2]) }, X->N);
	X->D = sdot(V[0], X->N, 3);
	X->num = ssub(X->D, sdot(o, X->N, 3));
	X->den = sdot(d, X->N, 3);
	if (sgn(X, X->den) == 0) {
		X->kase = RC_CASE_PARALLEL;
		verdict(X, "case", X->kase, ex->res.kase);
		return;
	}
	X->t = sdiv(X->num, X->den);
	spoint(o, d, X->t, X->P, 3);
	NN = sdot(X->N, X->N, 3);
	X->inside = 1;
	for (i = 0; i < 3; i++) {
		svsub(X->P, V[i], X->top[i], 3);
		scross(X->edge[i], X->top[i], X->cross[i]);
		X->dots[i] = sdot(X->cross[i], X->N, 3);
		if (sgn(X, X->dots[i]) < 0)
			X->inside = 0;
	}
	for (i = 0; i < 3; i++)
		X->bary[i] = sdiv(X->dots[(i + 1) % 3], NN);
	X->kase = X->inside ? RC_CASE_INSIDE : RC_CASE_OUTSIDE;
	if (!(ex->res.flags & RC_FLAG_OVERFLOW)) {
		verdict(X, "case", X->kase, ex->res.kase);
		verdict(X, "inside", X->inside, st->inside);
	}
	check(X, "t", &X->t, st->t, ex->res.nhits ? ex->res.hits[0].t_err : 0);
	if (X->inside) {
		set_hit(X, o, d, X->t, 3);
		for (j = 0; j < 3; j++)
			check(X, "barycentric", &X->bary[j], st->bary[j], 0);
	}
	pair_hits(ex, X);
}

/* Extended comparison: -inf < finite < inf. */
static int
ecmp(struct exact *X, const xe *x, const xe *y)
{
	if (x->inf || y->inf)
		return (x->inf > y->inf) - (x->inf < y->inf);
	return scmp(X, x->v, y->v);
}

static xe
efin(xs v)
{
	xe e;

	e.inf = 0;
	e.v = v;
	return e;
}

static xe
einf(int s)
{
	xe e;

	e.inf = s;
	e.v = S(qi(0));
	return e;
}

/*
 * A slab whose d_i is exactly 0: the origin between its planes (all of
 * t) or not (empty).  The stable and textbook methods say so (zero,
 * between).  The inverse method divides by d_i all the same: with
 * 1/d_i = +-inf its t_at_min and t_at_max are (min_i - o_i)*inf and
 * (max_i - o_i)*inf, +-inf, or NaN (0*inf) for an origin on a plane;
 * its slab is then judged by what it holds: all of t is [-inf, inf],
 * and a NaN is no slab at all, whatever the method makes of it later.
 */
static void
zero_slab(struct exact *X, const rc_slab *sl, int axis, int between)
{
	char what[48];
	double tn = sl->t_near, tf = sl->t_far;

	if (!X->agree || cx->und)
		return;
	snprintf(what, sizeof what, "slab %c between the planes", "xyz"[axis]);
	if (sl->zero) {
		verdict(X, what, between, sl->between);
		return;
	}
	if (isnan(tn) || isnan(tf)) {
		/* the exact ends: (-inf, inf) between, else (inf, -inf) */
		int near = isnan(tn) != 0, sg = near == between ? -1 : 1;

		X->agree = 0;
		snprintf(X->disagree, sizeof X->disagree, "slab %c %s: exact "
		    "%s, library nan, 0*inf: d_%c = 0 and the origin lies on "
		    "a plane of the slab", "xyz"[axis], near ? "t_near" :
		    "t_far", sg < 0 ? "-inf" : "inf", "xyz"[axis]);
		return;
	}
	verdict(X, what, between, tn == -INFINITY && tf == INFINITY);
}

void
exact_box(const struct exercise *ex, struct exact *X)
{
	const rc_box_steps *st = &ex->res.steps.box;
	xs o[3], d[3], lo[3], hi[3];
	int n = ex->dim, i;

	param(ex, 0, ex->ray.o, o, n, X->why, sizeof X->why);
	param(ex, 1, ex->ray.d, d, n, X->why, sizeof X->why);
	param(ex, 2, ex->g.box.min, lo, n, X->why, sizeof X->why);
	param(ex, 3, ex->g.box.max, hi, n, X->why, sizeof X->why);
	X->tmin = einf(-1);
	X->tmax = einf(1);
	for (i = 0; i < n; i++) {
		int s = sgn(X, d[i]);

		if (s == 0) {
			int between = scmp(X, o[i], lo[i]) >= 0 &&
			    scmp(X, hi[i], o[i]) >= 0;

			X->t_near[i] = einf(between ? -1 : 1);
			X->t_far[i] = einf(between ? 1 : -1);
			zero_slab(X, &st->slab[i], i, between);
		} else {
			X->t_at_min[i] = efin(sdiv(ssub(lo[i], o[i]), d[i]));
			X->t_at_max[i] = efin(sdiv(ssub(hi[i], o[i]), d[i]));
			X->t_near[i] = s > 0 ? X->t_at_min[i] : X->t_at_max[i];
			X->t_far[i] = s > 0 ? X->t_at_max[i] : X->t_at_min[i];
			check(X, "t_at_min", &X->t_at_min[i].v,
			    st->slab[i].t_at_min, 0);
			check(X, "t_at_max", &X->t_at_max[i].v,
			    st->slab[i].t_at_max, 0);
		}
		if (ecmp(X, &X->t_near[i], &X->tmin) > 0)
			X->tmin = X->t_near[i];
		if (ecmp(X, &X->t_far[i], &X->tmax) < 0)
			X->tmax = X->t_far[i];
	}
	/* a hit when the line enters or leaves the box inside the ray's
	   interval; else it meets the box outside it ("behind") */
	if (ecmp(X, &X->tmin, &X->tmax) > 0)
		X->kase = RC_CASE_MISS;
	else if ((!X->tmin.inf && in_interval(X, X->tmin.v)) ||
	    (!X->tmax.inf && in_interval(X, X->tmax.v)))
		X->kase = RC_CASE_HIT;
	else
		X->kase = RC_CASE_BEHIND;
	if (ex->res.flags & RC_FLAG_OVERFLOW) {
		/*
		 * The library's convention (raycalc(1), NUMERICAL ACCURACY):
		 * a t beyond the double range is an overflow, not a hit, and
		 * its slab ends are infinite.  The exact run checks the claim
		 * instead of the case: an end of the exact interval is beyond
		 * DBL_MAX (long double holds it; found by fuzz_exact).
		 */
		long double elo = X->tmin.inf ? 0 : fabsl(seval(X->tmin.v));
		long double ehi = X->tmax.inf ? 0 : fabsl(seval(X->tmax.v));

		if (X->agree && !cx->und && !(elo > DBL_MAX || ehi > DBL_MAX)) {
			X->agree = 0;
			snprintf(X->disagree, sizeof X->disagree, "overflow: "
			    "exact t_min %.6Lg, t_max %.6Lg are doubles", elo,
			    ehi);
		}
		pair_hits(ex, X);
		return;
	}
	verdict(X, "case", X->kase, ex->res.kase);
	if (!X->tmin.inf && !X->tmax.inf) {
		check(X, "tmin", &X->tmin.v, st->tmin, 0);
		check(X, "tmax", &X->tmax.v, st->tmax, 0);
	}
	if (X->kase == RC_CASE_MISS || X->tmin.inf || X->tmax.inf) {
		pair_hits(ex, X);
		return;
	}
	set_hit(X, o, d, X->tmin.v, n);
	if (ecmp(X, &X->tmax, &X->tmin) != 0)
		set_hit(X, o, d, X->tmax.v, n);
	pair_hits(ex, X);
}

/*
 * What a barycentric distance (AP.N)/|N| may be off by: it cancels for a
 * point near the plane, so its error is relative to sum |AP_i N_i| / |N|
 * (the library's is a few ulp of that; 32 DBL_EPSILON is check's spare),
 * not to the distance (fuzz_exact: exact 2.6e-222, the library's 0).
 */
static double
dist_scale(const struct exercise *ex)
{
	const double *nv = ex->bres.steps.normal;
	double m = 0, nl = sqrt(nv[0] * nv[0] + nv[1] * nv[1] + nv[2] * nv[2]);
	int i;

	for (i = 0; i < 3; i++)
		m += fabs(ex->p[i] - ex->g.tri.A[i]) * fabs(nv[i]);
	return nl > 0 && isfinite(m / nl) ? 32 * DBL_EPSILON * m / nl : 0;
}

void
exact_bary(const struct exercise *ex, struct exact *X)
{
	const rc_bary_result *br = &ex->bres;
	xs A[3], B[3], C[3], P[3], c[3];
	int n = ex->dim, i, inside = 1;

	param(ex, 0, ex->g.tri.A, A, n, X->why, sizeof X->why);
	param(ex, 1, ex->g.tri.B, B, n, X->why, sizeof X->why);
	param(ex, 2, ex->g.tri.C, C, n, X->why, sizeof X->why);
	param(ex, 3, ex->p, P, n, X->why, sizeof X->why);
	svsub(B, A, X->ab, n);
	svsub(C, A, X->ac, n);
	svsub(P, A, X->ap, n);
	if (n == 2) {
		X->bden = ssub(smul(X->ac[0], X->ab[1]), smul(X->ac[1],
		    X->ab[0]));
		X->num2 = ssub(smul(X->ac[0], X->ap[1]), smul(X->ac[1],
		    X->ap[0]));
		X->num3 = ssub(smul(X->ap[0], X->ab[1]), smul(X->ap[1],
		    X->ab[0]));
	} else {
		scross(X->ab, X->ac, X->bN);
		X->bden = sdot(X->bN, X->bN, 3);
		scross(X->ap, X->ac, c);
		X->num2 = sdot(c, X->bN, 3);
		scross(X->ab, X->ap, c);
		X->num3 = sdot(c, X->bN, 3);
		/* (AP.N)/|N| = (AP.N) sqrt(1/N.N) */
		X->dist = smul(sdot(X->ap, X->bN, 3),
		    ssqrt(sdiv(S(qi(1)), X->bden).a));
		check(X, "distance", &X->dist, br->steps.dist,
		    dist_scale(ex));
	}
	X->bary[1] = sdiv(X->num2, X->bden);
	X->bary[2] = sdiv(X->num3, X->bden);
	X->bary[0] = ssub(ssub(S(qi(1)), X->bary[1]), X->bary[2]);
	for (i = 0; i < 3; i++) {
		if (sgn(X, X->bary[i]) < 0)
			inside = 0;
		check(X, "barycentric", &X->bary[i], br->lambda[i], 0);
	}
	X->inside = inside;
	verdict(X, "inside", inside, br->inside);
}

/* Every value of the structure valid?  (A scan is simpler than tracking.) */
static int
all_valid(const struct exact *X)
{
	return X->err == 0 && !*X->why;
}

int
exact_compute(const struct exercise *ex, struct exact *X)
{
	static char size[80];
	const char *reason[] = {
		"", size,
		("the heights along the axis need sqrt(|axis|^2) beside "
		"sqrt(D): two different square roots"),
		"a division by zero", "out of memory for the exact values"
	};

	assert(ex != NULL && X != NULL);
	/* the one reason with a number in it, written once */
	if (size[0] == '\0')
		snprintf(size, sizeof size, "the numbers outgrow the exact "
		    "size limit of %d bits", EXACT_BITS);
	exact_free(X);
	memset(X, 0, sizeof *X);
	cx = X;
	X->agree = 1;
	X->vagree = 1;
	if (prims[ex->prim]->kernel)
		ray_interval(ex, X);
	prims[ex->prim]->exact(ex, X);
	X->ok = all_valid(X);
	if (!X->agree && X->rounded) {
		size_t k = strlen(X->disagree);

		snprintf(X->disagree + k, sizeof X->disagree - k, "; the typed "
		    "inputs were rounded to doubles, and the library computes "
		    "with those");
	}
	if (!X->ok && !*X->why)
		snprintf(X->why, sizeof X->why, "%s", reason[X->err]);
	cx = NULL;
	return X->ok ? 0 : -1;
}

/* ------------------------------------------------------------------ */
/* Printing */

struct sb {
	char *s;
	size_t n, len;
	int nomem;		/* a temporary could not be allocated */
};

/* s[0..k-1] appended, cut short at the buffer's end (its length still
   counted, for a second pass with room). */
static void
put_n(struct sb *b, const char *s, size_t k)
{
	if (b->len + 1 < b->n) {
		size_t room = b->n - b->len - 1;

		memcpy(b->s + b->len, s, k < room ? k : room);
		b->s[b->len + (k < room ? k : room)] = '\0';
	}
	b->len += k;
}

static void
put(struct sb *b, const char *s)
{
	put_n(b, s, strlen(s));
}

/* |v| in decimal, converted in place (cut short as put_n cuts) up to
   64 limbs (617 digits), the usual case, else from malloc. */
static void
put_abs(struct sb *b, const big *v)
{
	char *s;
	big m = *v;		/* a view of |v|: only read */

	m.neg = 0;
	if (v->n <= 64) {
		/* no allocation below 64 limbs */
		b->len += b->len + 1 < b->n ? big_to_dec_buf(b->s + b->len,
		    b->n - b->len, &m) : big_to_dec_buf(NULL, 0, &m);
		return;
	}
	if (big_to_dec(&s, &m)) {
		b->nomem = 1;
		return;
	}
	put(b, s);
	free(s);
}

/*
 * |v| as put_abs writes it, from a small table of the last few such
 * numbers when v is one of them (its limbs compared): for the radicands
 * and the surds' denominators, which a hit prints about ten times (its
 * t twice, each point's coordinates, with the same sqrt(k) and often
 * the same denominator), so each is converted once.  Only up to
 * RCACHE_LIMBS limbs; the other numbers of a line are mostly new, and
 * go straight to put_abs.
 */
#define RCACHE 4
#define RCACHE_LIMBS 16

static void
put_abs_seen(struct sb *b, const big *v)
{
	static struct {
		size_t n, len;		/* n == 0: empty */
		uint32_t d[RCACHE_LIMBS];
		char s[RCACHE_LIMBS * 10 + 1];
	} c[RCACHE];
	static int next;
	big m = *v;
	int i;

	if (v->n == 0 || v->n > RCACHE_LIMBS) {
		put_abs(b, v);
		return;
	}
	for (i = 0; i < RCACHE; i++)
		if (c[i].n == v->n && memcmp(c[i].d, v->d, v->n *
		    sizeof *v->d) == 0) {
			put_n(b, c[i].s, c[i].len);
			return;
		}
	i = next;
	next = (next + 1) % RCACHE;
	m.neg = 0;
	/* 16 limbs have at most 155 digits: the string fits */
	c[i].len = big_to_dec_buf(c[i].s, sizeof c[i].s, &m);
	c[i].n = v->n;
	memcpy(c[i].d, v->d, v->n * sizeof *v->d);
	put_n(b, c[i].s, c[i].len);
}

/*
 * The operator between two terms is "−" in UTF-8 text; a sign is always
 * "-", as in the decimals.
 */
static const char *
op_minus(int style)
{
	return style == XS_UTF8 ? "−" : "-";
}

static void
put_rad(struct sb *b, const big *coef, const big *k, int style)
{
	if (big_cmpabs(coef, ONE) != 0) {
		put_abs(b, coef);
		if (style != XS_UTF8)
			put(b, "*");
	}
	put(b, style == XS_UTF8 ? "√" : "sqrt(");
	put_abs_seen(b, k);
	if (style != XS_UTF8)
		put(b, ")");
}

/*
 * The decimal of a denominator 2^e2 5^e5 (d25) is that of 2^(e2-e5) or
 * 5^(e5-e2) followed by min(e2, e5) zeros: 10^-34 for the products of
 * two 17-digit decimals, 2^3 10^31 or 5^2 10^32 after a reduction.  The
 * powers that fit a word (2^63, 5^27) are written once, on first use,
 * and then copied with the zeros: no conversion at all for the
 * denominators of a batch line, which are about half of its exact
 * digits.  Others are converted.
 */
#define ZEROS 64

static void
put_den(struct sb *b, const rat *q)
{
	static char pow2[64][24], pow5[28][24];	/* "" until first used */
	static const char zeros[ZEROS + 1] = "0000000000000000000000000000000"
	    "000000000000000000000000000000000";
	char *s;
	int j, z;
	uint64_t p;

	if (!q->d25 || (q->e2 >= q->e5 ? q->e2 - q->e5 > 63 :
	    q->e5 - q->e2 > 27)) {
		put_abs(b, &q->den);
		return;
	}
	j = q->e2 >= q->e5 ? q->e2 - q->e5 : q->e5 - q->e2;
	s = q->e2 >= q->e5 ? pow2[j] : pow5[j];
	if (s[0] == '\0') {
		for (p = 1, z = 0; z < j; z++)
			p *= q->e2 >= q->e5 ? 2 : 5;
		snprintf(s, sizeof pow2[0], "%llu", (unsigned long long)p);
	}
	put(b, s);
	for (z = q->e2 < q->e5 ? q->e2 : q->e5; z > 0; z -= ZEROS)
		put_n(b, zeros, (size_t)(z < ZEROS ? z : ZEROS));
}

/* A rational: ["-"] n ["/" d] */
static void
put_rat(struct sb *b, const rat *q)
{
	if (q->num.neg)
		put(b, "-");
	put_abs(b, &q->num);
	if (big_cmp(&q->den, ONE) != 0) {
		put(b, "/");
		put_den(b, q);
	}
}

/* "(pa ± pb sqrt(k))/den" over the common denominator lcm(ad, bd). */
static void
put_surd(struct sb *b, const xs *v, int style)
{
	const rat *a = v->a.r, *c = v->b.r;
	const char *sp = style == XS_JSON ? "" : " ";
	big g, den, pa, pb;

	big_init(&g);
	big_init(&den);
	big_init(&pa);
	big_init(&pb);
	if (big_gcd(&g, &a->den, &c->den) ||
	    big_divmod(&den, NULL, &a->den, &g) ||
	    big_mul(&den, &den, &c->den) ||
	    big_divmod(&pa, NULL, &den, &a->den) ||
	    big_mul(&pa, &pa, &a->num) ||
	    big_divmod(&pb, NULL, &den, &c->den) ||
	    big_mul(&pb, &pb, &c->num))
		b->nomem = 1;
	else {
		int whole = big_cmp(&den, ONE) == 0;

		put(b, whole ? "" : "(");
		put(b, pa.neg ? "-" : "");
		put_abs(b, &pa);
		put(b, sp);
		put(b, pb.neg ? op_minus(style) : "+");
		put(b, sp);
		put_rad(b, &pb, v->k, style);
		if (!whole) {
			put(b, ")/");
			put_abs_seen(b, &den);
		}
	}
	big_free(&g);
	big_free(&den);
	big_free(&pa);
	big_free(&pb);
}

size_t
exact_str(char *buf, size_t n, const xs *v, int style)
{
	struct sb b;

	b.s = buf;
	b.n = n;
	b.len = 0;
	b.nomem = 0;
	if (n)
		buf[0] = '\0';
	if (!SOK(*v)) {
		put(&b, "?");
		return b.len;
	}
	if (!v->k)
		put_rat(&b, v->a.r);
	else if (v->a.r->num.n == 0) {
		const rat *c = v->b.r;

		put(&b, c->num.neg ? "-" : "");
		put_rad(&b, &c->num, v->k, style);
		if (big_cmp(&c->den, ONE) != 0) {
			put(&b, "/");
			put_abs_seen(&b, &c->den);
		}
	} else
		put_surd(&b, v, style);
	if (b.nomem) {
		b.len = 0;
		if (n)
			buf[0] = '\0';
		put(&b, "?");
	}
	return b.len;
}

char *
exact_strdup(const xs *v, int style)
{
	char buf[1024];
	size_t n = exact_str(buf, sizeof buf, v, style) + 1;
	char *s;

	/* one pass when the string fits the buffer (the usual case) */
	if (n <= sizeof buf) {
		if ((s = malloc(n)) != NULL)
			memcpy(s, buf, n);
		return s;
	}
	s = malloc(n);
	if (s != NULL && exact_str(s, n, v, style) + 1 > n) {
		/* out of memory in the first pass only: not this string */
		free(s);
		s = NULL;
	}
	return s;
}

int
exact_sign(const xs *v, int *sign)
{
	int ok = 1, sg;

	if (!exact_valid(v))
		return -1;
	sg = ssign(*v, &ok);
	if (!ok)
		return -1;
	*sign = sg;
	return 0;
}

int
exact_equal(const xs *u, const xs *v)
{
	int ca = 1, cb = 1;

	if (!SOK(*u) || !SOK(*v) || !same_k(u->k, v->k))
		return 0;
	/* after a failed comparison (no memory) c stays 1: not equal */
	(void)rat_cmp(&ca, u->a.r, v->a.r);
	(void)rat_cmp(&cb, u->b.r, v->b.r);
	return ca == 0 && cb == 0;
}

int
exact_is_decimal(const xs *v, const char *s)
{
	rat q;
	int c = 1;

	if (!SOK(*v) || v->k)
		return 0;
	if (strchr(s, 'n') || strchr(s, 'i'))
		return 0;
	if (rat_init(&q) == 0 && rat_from_dec(&q, s, strlen(s)) == 0 &&
	    rat_cmp(&c, &q, v->a.r) != 0)
		c = 1;
	rat_free(&q);
	return c == 0;
}

int
exact_once(const struct exercise *ex, int want, struct exact *X,
    struct exact **out, char *why, size_t n)
{
	assert(ex != NULL && X != NULL && out != NULL);
	*out = NULL;
	if (want == 0)
		return 0;
	*out = X;
	if (exact_compute(ex, X) != 0 && want == 1) {
		snprintf(why, n, "--exact: %s", X->why);
		return -1;
	}
	return 0;
}

/*
 * The outward unit normal (p - c)/r of sphere hit i, exactly (added for
 * the correctly rounded decimals of issue 12 item 3; the run's other
 * values are untouched).
 */
int
exact_sphere_normal(const struct exercise *ex, struct exact *X, int i,
    xs *n)
{
	char why[200] = "";
	xs c[3], r;
	int j, ok = 1;

	assert(ex != NULL && X != NULL && n != NULL);
	assert(ex->prim == RC_PRIM_SPHERE && i >= 0 && i < X->nhits);
	cx = X;
	param(ex, 2, ex->g.sphere.c, c, ex->dim, why, sizeof why);
	param(ex, 3, &ex->g.sphere.r, &r, 1, why, sizeof why);
	for (j = 0; j < 3; j++) {
		n[j] = j < ex->dim ? sdiv(ssub(X->hit[i].p[j], c[j]), r) :
		    S(qi(0));
		ok = ok && SOK(n[j]);
	}
	cx = NULL;
	return ok ? 0 : -1;
}

/*
 * The square of the number parameter name (r^2 of a radius) as typed,
 * exactly, into *sq; dflt its double (a default or a scene's value).
 */
int
exact_param_sq(const struct exercise *ex, struct exact *X, const char *name,
    const double *dflt, xs *sq)
{
	char why[200] = "";
	int i = param_index(ex->prim, name);
	xs v;

	assert(ex != NULL && X != NULL && name != NULL && sq != NULL);
	assert(i >= 0 && dflt != NULL);
	cx = X;
	param(ex, i, dflt, &v, 1, why, sizeof why);
	*sq = smul(v, v);
	cx = NULL;
	return SOK(*sq) ? 0 : -1;
}

/* ------------------------------------------------------------------ */
/*
 * The arithmetic above for a primitive's own file (exact.h, "for the
 * hooks of a primitive's own file"): called from its exact hook, while
 * exact_compute has X as the run in progress.
 */

void
xs_param(const struct exercise *ex, struct exact *X, int i,
    const double *dflt, xs *v, int n)
{
	assert(cx == X);
	param(ex, i, dflt, v, n, X->why, sizeof X->why);
}

xs
xs_int(int n)
{
	return S(qi(n));
}

xs
xs_add(xs x, xs y)
{
	return sadd(x, y);
}

xs
xs_sub(xs x, xs y)
{
	return ssub(x, y);
}

xs
xs_mul(xs x, xs y)
{
	return smul(x, y);
}

xs
xs_div(xs x, xs y)
{
	return sdiv(x, y);
}

xs
xs_dot(const xs *x, const xs *y, int n)
{
	return sdot(x, y, n);
}

void
xs_vsub(const xs *x, const xs *y, xs *r, int n)
{
	svsub(x, y, r, n);
}

void
xs_cross(const xs *x, const xs *y, xs *r)
{
	scross(x, y, r);
}

void
xs_point(const xs *o, const xs *d, xs t, xs *p, int n)
{
	spoint(o, d, t, p, n);
}

int
xs_sgn(struct exact *X, xs v)
{
	assert(cx == X);
	return sgn(X, v);
}

int
xs_cmp(struct exact *X, xs x, xs y)
{
	assert(cx == X);
	return scmp(X, x, y);
}

void
xs_hit(struct exact *X, const xs *o, const xs *d, xs t, int n)
{
	assert(cx == X);
	set_hit(X, o, d, t, n);
}

void
xs_verdict(struct exact *X, const char *what, int exact, int lib)
{
	assert(cx == X);
	verdict(X, what, exact, lib);
}

int
xs_check(struct exact *X, const char *name, const xs *v, double x,
    double err)
{
	assert(cx == X);
	return check(X, name, v, x, err);
}

void
xs_pair_hits(const struct exercise *ex, struct exact *X)
{
	assert(cx == X);
	pair_hits(ex, X);
}
