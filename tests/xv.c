/*
 * xv.c: the exact oracle of xv.h.
 *
 * Numbers are sign and magnitude, the magnitude an array of 32-bit limbs
 * d[0..n-1] (least significant first) scaled by 2^(32 e): a double is
 * then at most three limbs, and aligning two numbers for a sum is a
 * shift by whole limbs.  Products take 64-bit intermediates (schoolbook
 * multiplication: the widest numbers here, products of 16 doubles over
 * 2^-1074..2^1024, are about 34000 bits, which schoolbook handles in
 * well under a millisecond).  Every result is normalised: no zero limb
 * at either end, zero is n = 0.
 *
 * The oracle functions follow the semantics written in xv.h and
 * tests/test_verdict.c; each decision is the sign of an exact polynomial
 * in the input doubles.
 */
#include <assert.h>
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "xv.h"

struct xv_num {
	int neg;		/* 1 when negative (never for zero) */
	int e;			/* value = sum d[i] 2^(32 (e + i)) */
	int n;			/* limbs in use, 0 for zero */
	uint32_t d[];
};

static const xv_num zero_num = { 0, 0, 0 };
#define ZERO (&zero_num)

/* ------------------------------------------------------------------ */
/* The arena: chunks of memory handed out in order, freed by position */

#define XV_CHUNK ((size_t)1 << 20)
#define XV_MAXCHUNK 4096

static struct {
	unsigned char *p;
	size_t cap;
} arena[XV_MAXCHUNK];
static int a_nchunk, a_cur;
static size_t a_used;

static void
die(const char *why)
{
	fprintf(stderr, "xv: %s\n", why);
	abort();
}

/* Move to the next chunk, making or enlarging it to hold sz bytes. */
static void
arena_next(size_t sz)
{
	int next = a_cur < a_nchunk ? a_cur + 1 : a_cur;
	size_t cap = sz > XV_CHUNK ? sz : XV_CHUNK;

	if (next >= XV_MAXCHUNK)
		die("arena exhausted (a case needs more than 4 GiB)");
	if (next >= a_nchunk || arena[next].cap < sz) {
		unsigned char *p = malloc(cap);

		if (p == NULL)
			die("out of memory");
		if (next < a_nchunk)
			free(arena[next].p);
		else
			a_nchunk = next + 1;
		arena[next].p = p;
		arena[next].cap = cap;
	}
	a_cur = next;
	a_used = 0;
}

static void *
arena_get(size_t sz)
{
	void *p;

	sz = (sz + 15) & ~(size_t)15;
	if (a_cur >= a_nchunk || a_used + sz > arena[a_cur].cap)
		arena_next(sz);
	p = arena[a_cur].p + a_used;
	a_used += sz;
	return p;
}

xv_pos
xv_mark(void)
{
	xv_pos m;

	m.chunk = a_cur;
	m.used = a_used;
	return m;
}

void
xv_release(xv_pos m)
{
	assert(m.chunk < a_cur || (m.chunk == a_cur && m.used <= a_used));
	a_cur = m.chunk;
	a_used = m.used;
}

void
xv_arena_free(void)
{
	int i;

	for (i = 0; i < a_nchunk; i++)
		free(arena[i].p);
	memset(arena, 0, sizeof arena);
	a_nchunk = a_cur = 0;
	a_used = 0;
}

/* ------------------------------------------------------------------ */
/* Limb arithmetic */

static xv_num *
num_new(int n)
{
	xv_num *r;

	assert(n >= 0);
	r = arena_get(sizeof *r + (size_t)n * sizeof r->d[0]);
	r->neg = 0;
	r->e = 0;
	r->n = n;
	return r;
}

/* Strip zero limbs at both ends; zero becomes the canonical zero. */
static xv_t
num_fix(xv_num *r)
{
	int lo = 0, hi = r->n;

	while (hi > 0 && r->d[hi - 1] == 0)
		hi--;
	while (lo < hi && r->d[lo] == 0)
		lo++;
	if (lo == hi) {
		r->n = r->e = r->neg = 0;
		return r;
	}
	if (lo > 0)
		memmove(r->d, r->d + lo, (size_t)(hi - lo) * sizeof r->d[0]);
	r->n = hi - lo;
	r->e += lo;
	/* exponents stay far from overflow: 16 doubles are ~1100 limbs */
	assert(r->e > -(1 << 24) && r->e < (1 << 24));
	return r;
}

/* Limb i (absolute position) of |a|. */
static uint32_t
limb(xv_t a, int i)
{
	int j = i - a->e;

	return j >= 0 && j < a->n ? a->d[j] : 0;
}

static int
imin(int a, int b)
{
	return a < b ? a : b;
}

static int
imax(int a, int b)
{
	return a > b ? a : b;
}

/* Sign of |a| - |b|. */
static int
mag_cmp(xv_t a, xv_t b)
{
	int ta, tb, i, lo;

	if (a->n == 0 || b->n == 0)
		return (a->n != 0) - (b->n != 0);
	ta = a->e + a->n;
	tb = b->e + b->n;
	if (ta != tb)
		return ta > tb ? 1 : -1;
	lo = imin(a->e, b->e);
	for (i = ta - 1; i >= lo; i--) {
		uint32_t x = limb(a, i), y = limb(b, i);

		if (x != y)
			return x > y ? 1 : -1;
	}
	return 0;
}

/* |a| + |b| with the given sign; both nonzero. */
static xv_t
mag_add(xv_t a, xv_t b, int neg)
{
	int lo = imin(a->e, b->e);
	int hi = imax(a->e + a->n, b->e + b->n), i;
	xv_num *r = num_new(hi - lo + 1);
	uint64_t carry = 0;

	for (i = lo; i < hi; i++) {
		uint64_t s = (uint64_t)limb(a, i) + limb(b, i) + carry;

		r->d[i - lo] = (uint32_t)s;
		carry = s >> 32;
	}
	r->d[hi - lo] = (uint32_t)carry;
	r->e = lo;
	r->neg = neg;
	return num_fix(r);
}

/* |a| - |b| with the given sign; |a| > |b| > 0. */
static xv_t
mag_sub(xv_t a, xv_t b, int neg)
{
	int lo = imin(a->e, b->e), hi = a->e + a->n, i;
	xv_num *r = num_new(hi - lo);
	uint64_t borrow = 0;

	assert(b->e + b->n <= hi);
	for (i = lo; i < hi; i++) {
		uint64_t x = limb(a, i), y = (uint64_t)limb(b, i) + borrow;

		borrow = x < y;
		r->d[i - lo] = (uint32_t)(x - y + (borrow << 32));
	}
	assert(borrow == 0);
	r->e = lo;
	r->neg = neg;
	return num_fix(r);
}

/* a + (-1)^flip b */
static xv_t
add_signed(xv_t a, xv_t b, int flip)
{
	int bneg = b->neg ^ flip, c;

	if (b->n == 0)
		return a;
	if (a->n == 0)
		return flip ? xv_neg(b) : b;
	if (a->neg == bneg)
		return mag_add(a, b, a->neg);
	c = mag_cmp(a, b);
	if (c == 0)
		return ZERO;
	return c > 0 ? mag_sub(a, b, a->neg) : mag_sub(b, a, bneg);
}

xv_t
xv_add(xv_t a, xv_t b)
{
	return add_signed(a, b, 0);
}

xv_t
xv_sub(xv_t a, xv_t b)
{
	return add_signed(a, b, 1);
}

xv_t
xv_neg(xv_t a)
{
	xv_num *r;

	if (a->n == 0)
		return a;
	r = num_new(a->n);
	memcpy(r->d, a->d, (size_t)a->n * sizeof a->d[0]);
	r->e = a->e;
	r->neg = !a->neg;
	return r;
}

/* Schoolbook product, 64-bit intermediates. */
xv_t
xv_mul(xv_t a, xv_t b)
{
	xv_num *r;
	int i, j;

	if (a->n == 0 || b->n == 0)
		return ZERO;
	r = num_new(a->n + b->n);
	memset(r->d, 0, (size_t)r->n * sizeof r->d[0]);
	for (i = 0; i < a->n; i++) {
		uint64_t carry = 0, x = a->d[i];

		for (j = 0; j < b->n; j++) {
			uint64_t t = x * b->d[j] + r->d[i + j] + carry;

			r->d[i + j] = (uint32_t)t;
			carry = t >> 32;
		}
		r->d[i + b->n] = (uint32_t)carry;
	}
	r->e = a->e + b->e;
	r->neg = a->neg ^ b->neg;
	return num_fix(r);
}

/* floor(k / 32) for either sign of k */
static long
floor32(long k)
{
	return k >= 0 ? k / 32 : -((-k + 31) / 32);
}

xv_t
xv_shl(xv_t a, long k)
{
	long q = floor32(k);
	int s = (int)(k - 32 * q), i;
	uint32_t carry = 0;
	xv_num *r;

	if (a->n == 0)
		return a;
	assert(q > -(1L << 24) && q < (1L << 24));
	r = num_new(a->n + 1);
	for (i = 0; i < a->n; i++) {
		r->d[i] = s ? (a->d[i] << s) | carry : a->d[i];
		carry = s ? a->d[i] >> (32 - s) : 0;
	}
	r->d[a->n] = carry;
	r->e = a->e + (int)q;
	r->neg = a->neg;
	return num_fix(r);
}

/* A double is m 2^ex exactly, m < 2^53, ex in [-1074, 971]. */
xv_t
xv_d(double x)
{
	uint64_t b, m, w0, w1;
	int be, ex;
	long q;
	xv_num *r;

	assert(isfinite(x));
	memcpy(&b, &x, sizeof b);
	be = (int)((b >> 52) & 0x7ff);
	m = b & ((UINT64_C(1) << 52) - 1);
	if (be == 0)
		ex = -1074;
	else {
		m |= UINT64_C(1) << 52;
		ex = be - 1075;
	}
	if (m == 0)
		return ZERO;
	q = floor32(ex);
	/* m << s (s < 32) in three limbs */
	w0 = (m & 0xffffffffu) << (ex - 32 * q);
	w1 = ((m >> 32) << (ex - 32 * q)) + (w0 >> 32);
	r = num_new(3);
	r->d[0] = (uint32_t)w0;
	r->d[1] = (uint32_t)w1;
	r->d[2] = (uint32_t)(w1 >> 32);
	r->e = (int)q;
	r->neg = (int)(b >> 63);
	return num_fix(r);
}

xv_t
xv_i(int64_t v)
{
	uint64_t u = v < 0 ? -(uint64_t)v : (uint64_t)v;
	xv_num *r = num_new(2);

	r->d[0] = (uint32_t)u;
	r->d[1] = (uint32_t)(u >> 32);
	r->neg = v < 0;
	return num_fix(r);
}

int
xv_sgn(xv_t a)
{
	return a->n == 0 ? 0 : a->neg ? -1 : 1;
}

int
xv_cmp(xv_t a, xv_t b)
{
	int sa = xv_sgn(a), sb = xv_sgn(b), c;

	if (sa != sb)
		return sa > sb ? 1 : -1;
	if (sa == 0)
		return 0;
	c = mag_cmp(a, b);
	return sa > 0 ? c : -c;
}

static int
bitlen32(uint32_t x)
{
	int n = 0;

	while (x) {
		n++;
		x >>= 1;
	}
	return n;
}

static int
ctz32(uint32_t x)
{
	int n = 0;

	assert(x != 0);
	while (!(x & 1)) {
		n++;
		x >>= 1;
	}
	return n;
}

long
xv_width(xv_t a)
{
	if (a->n == 0)
		return 0;
	return 32L * (a->n - 1) + bitlen32(a->d[a->n - 1]) - ctz32(a->d[0]);
}

int
xv_to_i64(xv_t a, int64_t *v)
{
	uint64_t u = 0;
	int i;

	if (a->n == 0) {
		*v = 0;
		return 1;
	}
	if (a->e < 0 || 32L * (a->e + a->n - 1) + bitlen32(a->d[a->n - 1]) > 64)
		return 0;
	for (i = 0; i < a->n; i++)
		u |= (uint64_t)a->d[i] << (32 * (a->e + i));
	if (a->neg) {
		if (u > (uint64_t)1 << 63)
			return 0;
		*v = u == (uint64_t)1 << 63 ? INT64_MIN : -(int64_t)u;
	} else {
		if (u > (uint64_t)INT64_MAX)
			return 0;
		*v = (int64_t)u;
	}
	return 1;
}

double
xv_approx(xv_t a, long *e)
{
	double v = 0, m;
	int take, i, fe;

	if (a->n == 0) {
		*e = 0;
		return 0;
	}
	take = a->n < 3 ? a->n : 3;
	for (i = 0; i < take; i++)
		v = v * 0x1p32 + a->d[a->n - 1 - i];
	m = frexp(v, &fe);
	*e = 32L * (a->e + a->n - take) + fe;
	return a->neg ? -m : m;
}

/* ------------------------------------------------------------------ */
/* Vectors of exact numbers */

typedef struct vec {
	xv_t x[3];
} vec;

/* v exactly; components from dim on are 0 (2D ignores z). */
static vec
v_in(const double v[3], int dim)
{
	vec r;
	int i;

	assert(dim == 2 || dim == 3);
	for (i = 0; i < 3; i++)
		r.x[i] = i < dim ? xv_d(v[i]) : ZERO;
	return r;
}

static vec
v_sub(vec a, vec b)
{
	vec r;
	int i;

	for (i = 0; i < 3; i++)
		r.x[i] = xv_sub(a.x[i], b.x[i]);
	return r;
}

static xv_t
v_dot(vec a, vec b)
{
	return xv_add(xv_add(xv_mul(a.x[0], b.x[0]), xv_mul(a.x[1], b.x[1])),
	    xv_mul(a.x[2], b.x[2]));
}

static vec
v_cross(vec a, vec b)
{
	vec r;
	int i;

	for (i = 0; i < 3; i++) {
		int j = (i + 1) % 3, k = (i + 2) % 3;

		r.x[i] = xv_sub(xv_mul(a.x[j], b.x[k]), xv_mul(a.x[k], b.x[j]));
	}
	return r;
}

static int
v_zero(vec a)
{
	return xv_sgn(a.x[0]) == 0 && xv_sgn(a.x[1]) == 0 &&
	    xv_sgn(a.x[2]) == 0;
}

/* 2D determinant det(a, b) = a_x b_y - a_y b_x */
static xv_t
det2(vec a, vec b)
{
	return xv_sub(xv_mul(a.x[0], b.x[1]), xv_mul(a.x[1], b.x[0]));
}

/* ------------------------------------------------------------------ */
/* Exact hits: comparisons */

/* Sign of a + b sqrt(S), S >= 0, b possibly NULL (0). */
static int
sgn_sqrt(xv_t a, xv_t b, xv_t S)
{
	int sa = xv_sgn(a), sb = b ? xv_sgn(b) : 0, c;

	if (sb == 0 || xv_sgn(S) == 0)
		return sa;
	assert(xv_sgn(S) > 0);
	if (sa == 0)
		return sb;
	if (sa == sb)
		return sa;
	/* opposite signs: whichever of a^2 and b^2 S is larger wins */
	c = xv_cmp(xv_mul(a, a), xv_mul(xv_mul(b, b), S));
	return c > 0 ? sa : c < 0 ? sb : 0;
}

/*
 * Where y lies against the roots r1 < r2 of q (positive discriminant),
 * from sq = sign q(y) and sl = sign (qa y + qb), half of q'(y): q(y) > 0
 * outside [r1, r2] (left of the vertex when sl < 0), q(y) < 0 between,
 * q(y) = 0 at r1 (sl < 0) or r2 (sl > 0).  Returns sign(root - y).
 */
static int
quad_rule(int upper, int sq, int sl)
{
	/* at the vertex q = -disc/qa < 0: sq >= 0 implies sl != 0 */
	assert(sq < 0 || sl != 0);
	if (!upper) {
		if (sq > 0)
			return sl < 0 ? 1 : -1;
		if (sq < 0)
			return -1;
		return sl < 0 ? 0 : -1;
	}
	if (sq > 0)
		return sl > 0 ? -1 : 1;
	if (sq < 0)
		return 1;
	return sl > 0 ? 0 : 1;
}

/* q1 r2 - q2 r1 with NULL as 0 (the sqrt parts of two LIN values) */
static xv_t
qdiff(xv_t q1, xv_t r2, xv_t q2, xv_t r1)
{
	xv_t a = q1 ? xv_mul(q1, r2) : ZERO, b = q2 ? xv_mul(q2, r1) : ZERO;

	return xv_sub(a, b);
}

/* Sign of root - y, y = (P + Q sqrt(S)) / R with R > 0. */
static int
root_vs(const xv_case *k, const xv_root *x, xv_t P, xv_t Q, xv_t R)
{
	xv_t A = k->qa, B = k->qb, C = k->qc, lin;
	int sq, sl;

	assert(xv_sgn(R) > 0);
	if (x->kind == XV_LIN)
		return sgn_sqrt(xv_sub(xv_mul(x->P, R), xv_mul(P, x->R)),
		    qdiff(x->Q, R, Q, x->R), k->S);
	assert(x->kind == XV_QUAD && xv_sgn(A) > 0);
	/* R^2 q(y) = A (P + Q sqrt S)^2 + 2 B R (P + Q sqrt S) + C R^2 */
	lin = xv_add(xv_mul(A, P), xv_mul(B, R));	/* R (A y + B), rational */
	if (Q == NULL) {
		sq = xv_sgn(xv_add(xv_mul(P, xv_add(lin, xv_mul(B, R))),
		    xv_mul(C, xv_mul(R, R))));
		sl = xv_sgn(lin);
	} else {
		xv_t rat = xv_add(xv_add(xv_mul(A, xv_add(xv_mul(P, P),
		    xv_mul(xv_mul(Q, Q), k->S))), xv_shl(xv_mul(xv_mul(B, R),
		    P), 1)), xv_mul(C, xv_mul(R, R)));
		xv_t irr = xv_shl(xv_mul(Q, lin), 1);

		sq = sgn_sqrt(rat, irr, k->S);
		sl = sgn_sqrt(lin, xv_mul(A, Q), k->S);
	}
	return quad_rule(x->upper, sq, sl);
}

/* Sign of a - b for two hits of one case. */
static int
root_cmp(const xv_case *k, const xv_root *a, const xv_root *b)
{
	if (b->kind == XV_LIN)
		return root_vs(k, a, b->P, b->Q, b->R);
	if (a->kind == XV_LIN)
		return -root_vs(k, b, a->P, a->Q, a->R);
	/* two roots of the one quadratic (positive discriminant) */
	return a->upper - b->upper;
}

static int
root_vs_num(const xv_case *k, const xv_root *x, xv_t y)
{
	return root_vs(k, x, y, NULL, xv_i(1));
}

static int
root_vs_d(const xv_case *k, const xv_root *x, double y)
{
	return root_vs_num(k, x, xv_d(y));
}

/* (P + Q sqrt S) / R, normalised to R > 0; Q NULL or zero: rational. */
static xv_root
lin(xv_t P, xv_t Q, xv_t R)
{
	xv_root r;

	assert(xv_sgn(R) != 0);
	if (Q != NULL && xv_sgn(Q) == 0)
		Q = NULL;
	if (xv_sgn(R) < 0) {
		P = xv_neg(P);
		Q = Q ? xv_neg(Q) : NULL;
		R = xv_neg(R);
	}
	memset(&r, 0, sizeof r);
	r.kind = XV_LIN;
	r.P = P;
	r.Q = Q;
	r.R = R;
	return r;
}

static xv_root
quad_root(int upper)
{
	xv_root r;

	memset(&r, 0, sizeof r);
	r.kind = XV_QUAD;
	r.upper = upper;
	return r;
}

static xv_root
tmin_root(double tmin)
{
	xv_root r = lin(xv_d(tmin), NULL, xv_i(1));

	r.at_tmin = 1;
	return r;
}

/* ------------------------------------------------------------------ */
/* Case bookkeeping */

static void
viol(xv_case *k, int status)
{
	if (k->nviol++ == 0)
		k->status = status;
}

static int
finite_n(const double *v, int n)
{
	int i;

	for (i = 0; i < n; i++)
		if (!isfinite(v[i]))
			return 0;
	return 1;
}

/*
 * The rules every ray kernel shares: the dimension (need3: 3D only), a
 * finite origin and direction, the interval.  Returns 1 when the
 * dimension is usable (the remaining rules can be read).
 */
static int
ray_rules(xv_case *k, int prim, const rc_ray *ray, int need3)
{
	memset(k, 0, sizeof *k);
	k->prim = prim;
	k->status = RC_OK;
	k->S = ZERO;
	k->tmin = ray->tmin;
	k->tmax = ray->tmax;
	if (ray->dim != 3 && (need3 || ray->dim != 2)) {
		viol(k, RC_EDIM);
		return 0;
	}
	if (!finite_n(ray->o, ray->dim) || !finite_n(ray->d, ray->dim) ||
	    isnan(ray->tmin) || isnan(ray->tmax))
		viol(k, RC_ENONFINITE);
	else if (!isfinite(ray->tmin) || ray->tmin > ray->tmax)
		viol(k, RC_EINTERVAL);
	return 1;
}

/* d = 0 (within the dimension) */
static void
direction_rule(xv_case *k, const rc_ray *ray)
{
	int i, z = 1;

	assert(ray->dim == 2 || ray->dim == 3);
	for (i = 0; i < ray->dim; i++)
		if (ray->d[i] != 0)
			z = 0;
	if (z)
		viol(k, RC_EDIRECTION);
}

static void
set_quad(xv_case *k, xv_t a, xv_t b, xv_t c)
{
	assert(xv_sgn(a) > 0);
	k->qa = a;
	k->qb = b;
	k->qc = c;
}

static void
add_hit(xv_case *k, xv_root r)
{
	assert(k->nhits < RC_MAX_HITS);
	k->hit[k->nhits++] = r;
}

static int
root_over(const xv_case *k, const xv_root *r)
{
	return root_vs_d(k, r, DBL_MAX) > 0 || root_vs_d(k, r, -DBL_MAX) < 0;
}

/* Hits are in: overflow, front flags, verdict. */
static void
case_finish(xv_case *k)
{
	int i;

	for (i = 0; i + 1 < k->nhits; i++)
		assert(root_cmp(k, &k->hit[i], &k->hit[i + 1]) < 0);
	for (i = 0; i < k->nhits; i++)
		k->over[i] = root_over(k, &k->hit[i]);
	xv_interval(k, k->tmin, k->tmax);
}

void
xv_interval(xv_case *k, double tmin, double tmax)
{
	int i;

	assert(k->status == RC_OK);
	assert(isfinite(tmin) && !isnan(tmax) && tmin <= tmax);
	k->tmin = tmin;
	k->tmax = tmax;
	k->verdict = 0;
	for (i = 0; i < k->nhits; i++) {
		const xv_root *h = &k->hit[i];

		if (h->at_tmin) {
			k->hit[i] = tmin_root(tmin);
			k->front[i] = 1;
			k->over[i] = 0;
		} else
			k->front[i] = root_vs_d(k, h, tmin) >= 0 &&
			    (isinf(tmax) || root_vs_d(k, h, tmax) <= 0);
		k->verdict |= k->front[i];
	}
	/* the box names its case after the front flags */
	if (k->prim == RC_PRIM_BOX && k->nhits > 0)
		k->kase = k->verdict ? RC_CASE_HIT : RC_CASE_BEHIND;
}

/* ------------------------------------------------------------------ */
/* The primitives */

/*
 * Sphere: A t^2 + 2 B t + C with A = d.d, B = d.f, C = f.f - r^2,
 * f = o - c; disc = B^2 - A C decides two, one (t = -B/A) or none.
 */
void
xv_sphere(const rc_ray *ray, const rc_sphere *s, xv_case *k)
{
	vec o, d, f;
	xv_t A, B, C, r;
	int sd;

	if (ray_rules(k, RC_PRIM_SPHERE, ray, 0)) {
		if (!finite_n(s->c, ray->dim) || !isfinite(s->r))
			viol(k, RC_ENONFINITE);
		else if (!(s->r > 0))
			viol(k, RC_ERADIUS);
		direction_rule(k, ray);
	}
	if (k->nviol)
		return;
	o = v_in(ray->o, ray->dim);
	d = v_in(ray->d, ray->dim);
	f = v_sub(o, v_in(s->c, ray->dim));
	r = xv_d(s->r);
	A = v_dot(d, d);
	B = v_dot(d, f);
	C = xv_sub(v_dot(f, f), xv_mul(r, r));
	set_quad(k, A, B, C);
	sd = xv_sgn(xv_sub(xv_mul(B, B), xv_mul(A, C)));
	if (sd > 0) {
		k->kase = RC_CASE_TWO;
		add_hit(k, quad_root(0));
		add_hit(k, quad_root(1));
	} else if (sd == 0) {
		k->kase = RC_CASE_ONE;
		add_hit(k, lin(xv_neg(B), NULL, A));
	} else
		k->kase = RC_CASE_NONE;
	case_finish(k);
}

/*
 * Plane p.n = D: den = d.n, num = D - o.n (with a point p: (p - o).n).
 * den != 0: one hit num/den; den = 0: parallel, or contained when
 * num = 0 too (the one hit is then the first point of the interval).
 */
void
xv_plane(const rc_ray *ray, const rc_plane *pl, xv_case *k)
{
	vec o, d, n;
	xv_t num, den;

	if (ray_rules(k, RC_PRIM_PLANE, ray, 0)) {
		if (!finite_n(pl->n, ray->dim) || (pl->has_point ?
		    !finite_n(pl->p, ray->dim) : !isfinite(pl->D)))
			viol(k, RC_ENONFINITE);
		else if (pl->n[0] == 0 && pl->n[1] == 0 &&
		    (ray->dim == 2 || pl->n[2] == 0))
			viol(k, RC_ENORMAL);
		direction_rule(k, ray);
	}
	if (k->nviol)
		return;
	o = v_in(ray->o, ray->dim);
	d = v_in(ray->d, ray->dim);
	n = v_in(pl->n, ray->dim);
	den = v_dot(d, n);
	if (pl->has_point)
		num = v_dot(v_sub(v_in(pl->p, ray->dim), o), n);
	else
		num = xv_sub(xv_d(pl->D), v_dot(o, n));
	if (xv_sgn(den) != 0) {
		k->kase = RC_CASE_ONE;
		add_hit(k, lin(num, NULL, den));
	} else if (xv_sgn(num) != 0)
		k->kase = RC_CASE_PARALLEL;
	else {
		k->kase = RC_CASE_CONTAINED;
		add_hit(k, tmin_root(ray->tmin));
	}
	case_finish(k);
}

/*
 * Disk (3D only): the plane through c with normal n.  den = d.n,
 * num = (c - o).n; den = 0 is parallel (no hit, the ray in the plane
 * included).  Else the line meets the plane at num/den, inside (the rim
 * included) when den^2 |p - c|^2 = |f den + num d|^2 <= r^2 den^2, with
 * f = o - c: the same comparison multiplied out, with no division.
 */
void
xv_disk(const rc_ray *ray, const rc_disk *dk, xv_case *k)
{
	vec o, d, n, f, q;
	xv_t num, den, r2;
	int i;

	if (ray_rules(k, RC_PRIM_DISK, ray, 1)) {
		if (!finite_n(dk->c, 3) || !finite_n(dk->n, 3) ||
		    !isfinite(dk->r))
			viol(k, RC_ENONFINITE);
		direction_rule(k, ray);
		if (dk->n[0] == 0 && dk->n[1] == 0 && dk->n[2] == 0)
			viol(k, RC_ENORMAL);
		if (isfinite(dk->r) && !(dk->r > 0))
			viol(k, RC_ERADIUS);
	}
	if (k->nviol)
		return;
	o = v_in(ray->o, 3);
	d = v_in(ray->d, 3);
	n = v_in(dk->n, 3);
	f = v_sub(o, v_in(dk->c, 3));
	den = v_dot(d, n);
	num = xv_neg(v_dot(f, n));
	if (xv_sgn(den) == 0) {
		k->kase = RC_CASE_PARALLEL;
		case_finish(k);
		return;
	}
	for (i = 0; i < 3; i++)
		q.x[i] = xv_add(xv_mul(f.x[i], den), xv_mul(num, d.x[i]));
	r2 = xv_mul(xv_d(dk->r), xv_d(dk->r));
	if (xv_cmp(v_dot(q, q), xv_mul(r2, xv_mul(den, den))) <= 0) {
		k->kase = RC_CASE_INSIDE;
		add_hit(k, lin(num, NULL, den));
	} else
		k->kase = RC_CASE_OUTSIDE;
	case_finish(k);
}

/*
 * Triangle: N = (B-A) x (C-A); d.N = 0 is parallel.  The line meets the
 * plane at ((A-o).N)/(d.N), inside (edges included) when the edge
 * functions d.((B-o)x(C-o)), d.((C-o)x(A-o)), d.((A-o)x(B-o)) -- whose
 * sum is d.N -- are not of mixed strict sign.
 */
void
xv_triangle(const rc_ray *ray, const rc_triangle *tri, xv_case *k)
{
	vec o, d, a, b, c, N;
	xv_t dN, e[3];
	int i, pos = 0, neg = 0;

	if (ray_rules(k, RC_PRIM_TRIANGLE, ray, 1)) {
		if (!finite_n(tri->A, 3) || !finite_n(tri->B, 3) ||
		    !finite_n(tri->C, 3))
			viol(k, RC_ENONFINITE);
		else {
			a = v_in(tri->A, 3);
			if (v_zero(v_cross(v_sub(v_in(tri->B, 3), a),
			    v_sub(v_in(tri->C, 3), a))))
				viol(k, RC_EDEGENERATE);
		}
		direction_rule(k, ray);
	}
	if (k->nviol)
		return;
	o = v_in(ray->o, 3);
	d = v_in(ray->d, 3);
	a = v_sub(v_in(tri->A, 3), o);
	b = v_sub(v_in(tri->B, 3), o);
	c = v_sub(v_in(tri->C, 3), o);
	N = v_cross(v_sub(b, a), v_sub(c, a));
	dN = v_dot(d, N);
	if (xv_sgn(dN) == 0) {
		k->kase = RC_CASE_PARALLEL;
		case_finish(k);
		return;
	}
	e[0] = v_dot(d, v_cross(b, c));
	e[1] = v_dot(d, v_cross(c, a));
	e[2] = v_dot(d, v_cross(a, b));
	assert(xv_cmp(xv_add(xv_add(e[0], e[1]), e[2]), dN) == 0);
	for (i = 0; i < 3; i++) {
		pos |= xv_sgn(e[i]) > 0;
		neg |= xv_sgn(e[i]) < 0;
	}
	if (pos && neg)
		k->kase = RC_CASE_OUTSIDE;
	else {
		k->kase = RC_CASE_INSIDE;
		add_hit(k, lin(v_dot(a, N), NULL, dN));
	}
	case_finish(k);
}

/*
 * Quad: an independent formulation of the parallelogram's test.  The
 * four corners P0 = Q, P1 = Q + u, P2 = Q + u + v, P3 = Q + v are exact
 * here (dyadic sums), and the line meets the closed convex polygon iff
 * its edge functions d.((P_i - o) x (P_i+1 - o)) have no two strict
 * signs that differ, their sum being 2 d.N with N = u x v (zero:
 * parallel, no hit).  t = ((Q - o).N)/(d.N).
 */
void
xv_quad(const rc_ray *ray, const rc_parallelogram *q, xv_case *k)
{
	vec o, d, P[4], u, v, N;
	xv_t dN, e, sum = ZERO;
	int i, pos = 0, neg = 0;

	if (ray_rules(k, RC_PRIM_QUAD, ray, 1)) {
		if (!finite_n(q->Q, 3) || !finite_n(q->u, 3) ||
		    !finite_n(q->v, 3))
			viol(k, RC_ENONFINITE);
		else if (v_zero(v_cross(v_in(q->u, 3), v_in(q->v, 3))))
			viol(k, RC_EDEGENERATE);
		direction_rule(k, ray);
	}
	if (k->nviol)
		return;
	o = v_in(ray->o, 3);
	d = v_in(ray->d, 3);
	u = v_in(q->u, 3);
	v = v_in(q->v, 3);
	P[0] = v_sub(v_in(q->Q, 3), o);
	for (i = 0; i < 3; i++) {
		P[1].x[i] = xv_add(P[0].x[i], u.x[i]);
		P[2].x[i] = xv_add(P[1].x[i], v.x[i]);
		P[3].x[i] = xv_add(P[0].x[i], v.x[i]);
	}
	N = v_cross(u, v);
	dN = v_dot(d, N);
	if (xv_sgn(dN) == 0) {
		k->kase = RC_CASE_PARALLEL;
		case_finish(k);
		return;
	}
	for (i = 0; i < 4; i++) {
		e = v_dot(d, v_cross(P[i], P[(i + 1) % 4]));
		sum = xv_add(sum, e);
		pos |= xv_sgn(e) > 0;
		neg |= xv_sgn(e) < 0;
	}
	/* twice the area: a x u + (a + u) x v + (u x a + u x v) + v x a */
	assert(xv_cmp(sum, xv_add(dN, dN)) == 0);
	if (pos && neg)
		k->kase = RC_CASE_OUTSIDE;
	else {
		k->kase = RC_CASE_INSIDE;
		add_hit(k, lin(v_dot(P[0], N), NULL, dN));
	}
	case_finish(k);
}

/*
 * Box: slab by slab, [(min-o)/d, (max-o)/d] ordered, or the whole line
 * (d_i = 0, min_i <= o_i <= max_i) or nothing.  The hits are the largest
 * start and the smallest end, when the first does not pass the second.
 */
void
xv_box(const rc_ray *ray, const rc_box *bx, xv_case *k)
{
	xv_root lo, hi, s0, s1;
	int i, have = 0, empty = 0;

	if (ray_rules(k, RC_PRIM_BOX, ray, 0)) {
		if (!finite_n(bx->min, ray->dim) || !finite_n(bx->max, ray->dim))
			viol(k, RC_ENONFINITE);
		else
			for (i = 0; i < ray->dim; i++)
				if (bx->min[i] > bx->max[i]) {
					viol(k, RC_EBOX);
					break;
				}
		direction_rule(k, ray);
	}
	if (k->nviol)
		return;
	memset(&lo, 0, sizeof lo);
	memset(&hi, 0, sizeof hi);
	for (i = 0; i < ray->dim; i++) {
		xv_t o = xv_d(ray->o[i]), d = xv_d(ray->d[i]);
		xv_t mn = xv_d(bx->min[i]), mx = xv_d(bx->max[i]);

		if (xv_sgn(d) == 0) {
			if (xv_cmp(o, mn) < 0 || xv_cmp(o, mx) > 0)
				empty = 1;
			continue;
		}
		s0 = lin(xv_sub(mn, o), NULL, d);
		s1 = lin(xv_sub(mx, o), NULL, d);
		if (xv_sgn(d) < 0) {
			xv_root t = s0;
			s0 = s1;
			s1 = t;
		}
		if (!have || root_cmp(k, &s0, &lo) > 0)
			lo = s0;
		if (!have || root_cmp(k, &s1, &hi) < 0)
			hi = s1;
		have = 1;
	}
	assert(have);		/* d != 0 */
	if (empty || root_cmp(k, &lo, &hi) > 0)
		k->kase = RC_CASE_MISS;
	else {
		add_hit(k, lo);
		if (root_cmp(k, &lo, &hi) < 0)
			add_hit(k, hi);
	}
	case_finish(k);
}

/* ------------------------------------------------------------------ */
/* Cylinder */

/* The exact quantities of a cylinder (c + s w, radius r, height h). */
typedef struct cyl {
	xv_t a, b, c;		/* side: a t^2 + 2 b t + c */
	xv_t fw, dw, H;		/* (o-c).w, d.w, h */
	int finite;
	int open;		/* finite without caps: the side alone */
} cyl;

/*
 * Parallel (d x w = 0): the line is inside (c < 0), on (c = 0) or
 * outside the side for every t.  Infinite: no end points, but for the
 * line in the surface (one hit at tmin).  Finite: the cap points; open:
 * the rims, of the line in the surface only.
 */
static void
cyl_parallel(xv_case *k, const cyl *q, double tmin)
{
	int in = xv_sgn(q->c);
	xv_root ta, tb;

	k->kase = RC_CASE_PARALLEL;
	if (!q->finite) {
		if (in == 0)
			add_hit(k, tmin_root(tmin));
		return;
	}
	if (in > 0 || (q->open && in < 0))
		return;
	assert(xv_sgn(q->dw) != 0);
	ta = lin(xv_neg(q->fw), NULL, q->dw);
	tb = lin(xv_neg(q->fw), q->H, q->dw);
	add_hit(k, xv_sgn(q->dw) > 0 ? ta : tb);
	add_hit(k, xv_sgn(q->dw) > 0 ? tb : ta);
}

/*
 * Not parallel: the side interval [lo, hi] from the quadratic, cut by
 * the slab 0 <= (p-c).w <= h |w| of a finite cylinder, whose ends are
 * -fw/dw and (h sqrt(w.w) - fw)/dw.  Open: each root alone, kept when it
 * lies in the slab.
 */
static void
cyl_side(xv_case *k, const cyl *q)
{
	xv_root lo, hi, slo, shi, in, out;
	int sd, c;

	set_quad(k, q->a, q->b, q->c);
	sd = xv_sgn(xv_sub(xv_mul(q->b, q->b), xv_mul(q->a, q->c)));
	k->kase = sd > 0 ? RC_CASE_TWO : sd == 0 ? RC_CASE_ONE : RC_CASE_NONE;
	if (sd < 0)
		return;
	if (sd > 0) {
		lo = quad_root(0);
		hi = quad_root(1);
	} else
		lo = hi = lin(xv_neg(q->b), NULL, q->a);
	if (q->finite && xv_sgn(q->dw) == 0) {
		/* the line runs at one height: all or nothing */
		if (xv_sgn(q->fw) < 0 ||
		    sgn_sqrt(xv_neg(q->fw), q->H, k->S) < 0)
			return;
	} else if (q->finite) {
		slo = lin(xv_neg(q->fw), NULL, q->dw);
		shi = lin(xv_neg(q->fw), q->H, q->dw);
		if (xv_sgn(q->dw) < 0) {
			in = slo;
			slo = shi;
			shi = in;
		}
		if (q->open) {
			int klo = root_cmp(k, &lo, &slo) >= 0 &&
			    root_cmp(k, &lo, &shi) <= 0;
			int khi = sd > 0 && root_cmp(k, &hi, &slo) >= 0 &&
			    root_cmp(k, &hi, &shi) <= 0;

			if (klo)
				add_hit(k, lo);
			if (khi)
				add_hit(k, hi);
			return;
		}
		in = root_cmp(k, &lo, &slo) >= 0 ? lo : slo;
		out = root_cmp(k, &hi, &shi) <= 0 ? hi : shi;
		c = root_cmp(k, &in, &out);
		if (c > 0)
			return;
		add_hit(k, in);
		if (c < 0)
			add_hit(k, out);
		return;
	}
	add_hit(k, lo);
	if (sd > 0)
		add_hit(k, hi);
}

/*
 * The solid is dist(p, axis) <= r, i.e. |(p-c) x w|^2 <= r^2 |w|^2: along
 * the line |F + t D|^2 - r^2 w.w with D = d x w, F = (o-c) x w.
 */
void
xv_cylinder(const rc_ray *ray, const rc_cylinder *cy, xv_case *k)
{
	vec o, d, w, f, D, F;
	xv_t r;
	cyl q;

	if (ray_rules(k, RC_PRIM_CYLINDER, ray, 1)) {
		if (!finite_n(cy->c, 3) || !finite_n(cy->axis, 3) ||
		    !isfinite(cy->r) || !isfinite(cy->h))
			viol(k, RC_ENONFINITE);
		else {
			if (cy->axis[0] == 0 && cy->axis[1] == 0 &&
			    cy->axis[2] == 0)
				viol(k, RC_EAXIS);
			if (!(cy->r > 0))
				viol(k, RC_ERADIUS);
			if (cy->h < 0)
				viol(k, RC_EHEIGHT);
		}
		direction_rule(k, ray);
	}
	if (k->nviol)
		return;
	o = v_in(ray->o, 3);
	d = v_in(ray->d, 3);
	w = v_in(cy->axis, 3);
	f = v_sub(o, v_in(cy->c, 3));
	r = xv_d(cy->r);
	k->S = v_dot(w, w);
	D = v_cross(d, w);
	F = v_cross(f, w);
	q.a = v_dot(D, D);
	q.b = v_dot(D, F);
	q.c = xv_sub(v_dot(F, F), xv_mul(xv_mul(r, r), k->S));
	q.fw = v_dot(f, w);
	q.dw = v_dot(d, w);
	q.H = xv_d(cy->h);
	q.finite = cy->h > 0;
	q.open = q.finite && cy->open;
	if (xv_sgn(q.a) == 0)
		cyl_parallel(k, &q, ray->tmin);
	else
		cyl_side(k, &q);
	case_finish(k);
}

/* ------------------------------------------------------------------ */
/* Questions about a hit */

int
xv_hit_cmp(const xv_case *k, int i, double x)
{
	assert(i >= 0 && i < k->nhits && isfinite(x));
	return root_vs_d(k, &k->hit[i], x);
}

int
xv_hit_in(const xv_case *k, int i, double a, double b)
{
	assert(i >= 0 && i < k->nhits && !isnan(a) && !isnan(b));
	if (!(isinf(a) && a < 0) && (isinf(a) || xv_hit_cmp(k, i, a) < 0))
		return 0;
	if (!(isinf(b) && b > 0) && (isinf(b) || xv_hit_cmp(k, i, b) > 0))
		return 0;
	return 1;
}

double
xv_ulp(double x)
{
	int e;

	assert(isfinite(x));
	if (fabs(x) < DBL_MIN)
		return 0x1p-1074;
	(void)frexp(fabs(x), &e);
	return ldexp(1.0, e - 53);
}

/* |t_i - t| <= err, err an exact number >= 0 */
static int
hit_within_num(const xv_case *k, int i, double t, xv_t err)
{
	xv_t x = xv_d(t);

	return root_vs_num(k, &k->hit[i], xv_sub(x, err)) >= 0 &&
	    root_vs_num(k, &k->hit[i], xv_add(x, err)) <= 0;
}

int
xv_hit_near(const xv_case *k, int i, double t, int n)
{
	assert(i >= 0 && i < k->nhits && n >= 0);
	if (!isfinite(t))
		return 0;
	return hit_within_num(k, i, t, xv_mul(xv_i(n), xv_d(xv_ulp(t))));
}

int
xv_hit_within(const xv_case *k, int i, double t, double err)
{
	assert(i >= 0 && i < k->nhits && err >= 0);
	if (!isfinite(t))
		return 0;
	if (isinf(err))
		return 1;
	return hit_within_num(k, i, t, xv_d(err));
}

int
xv_hit_over(const xv_case *k, int i)
{
	assert(i >= 0 && i < k->nhits);
	return k->over[i];
}

/* ------------------------------------------------------------------ */
/* Rounding a hit: an approximation, then exact steps */

/* m 2^e, 0.5 <= |m| < 1 or m = 0: a double with an unbounded exponent */
typedef struct wf {
	double m;
	long e;
} wf;

static wf
wf_mk(double m, long e)
{
	wf r;
	int fe;

	r.m = frexp(m, &fe);
	r.e = m == 0 ? 0 : e + fe;
	return r;
}

static wf
wf_of(xv_t a)
{
	wf r;

	r.m = xv_approx(a, &r.e);
	return r;
}

static wf
wf_mul(wf a, wf b)
{
	return wf_mk(a.m * b.m, a.e + b.e);
}

static wf
wf_div(wf a, wf b)
{
	assert(b.m != 0);
	return wf_mk(a.m / b.m, a.e - b.e);
}

static wf
wf_sqrt(wf a)
{
	assert(a.m >= 0);
	if (a.e % 2 != 0) {
		a.m *= 2;
		a.e -= 1;
	}
	return wf_mk(sqrt(a.m), a.e / 2);
}

static wf
wf_add(wf a, wf b)
{
	if (b.m == 0)
		return a;
	if (a.m == 0)
		return b;
	if (a.e < b.e) {
		wf t = a;
		a = b;
		b = t;
	}
	if (a.e - b.e > 200)
		return a;
	return wf_mk(a.m + ldexp(b.m, (int)(b.e - a.e)), a.e);
}

static wf
wf_neg(wf a)
{
	a.m = -a.m;
	return a;
}

static double
wf_dbl(wf a)
{
	if (a.m == 0 || a.e < -1200)
		return 0;
	if (a.e > 1100)
		return a.m > 0 ? DBL_MAX : -DBL_MAX;
	return ldexp(a.m, (int)a.e);
}

/* A few ulps from t: sums are arranged never to cancel. */
static double
root_approx(const xv_case *k, const xv_root *x)
{
	wf sd, b, q;

	if (x->kind == XV_LIN) {
		wf p = wf_of(x->P), r = wf_of(x->R), qs;

		if (x->Q == NULL)
			return wf_dbl(wf_div(p, r));
		qs = wf_mul(wf_of(x->Q), wf_sqrt(wf_of(k->S)));
		if (xv_sgn(x->P) == 0 || xv_sgn(x->P) == xv_sgn(x->Q))
			return wf_dbl(wf_div(wf_add(p, qs), r));
		/* (P^2 - Q^2 S) / (R (P - Q sqrt S)) */
		return wf_dbl(wf_div(wf_of(xv_sub(xv_mul(x->P, x->P),
		    xv_mul(xv_mul(x->Q, x->Q), k->S))),
		    wf_mul(r, wf_add(p, wf_neg(qs)))));
	}
	sd = wf_sqrt(wf_of(xv_sub(xv_mul(k->qb, k->qb),
	    xv_mul(k->qa, k->qc))));
	b = wf_of(k->qb);
	if (b.m == 0)
		return wf_dbl(wf_div(x->upper ? sd : wf_neg(sd), wf_of(k->qa)));
	/* q = -(b + sign(b) sqrt disc): the roots are q/a and c/q */
	q = b.m > 0 ? wf_neg(wf_add(b, sd)) : wf_add(wf_neg(b), sd);
	if ((b.m > 0) == !x->upper)
		return wf_dbl(wf_div(q, wf_of(k->qa)));
	return wf_dbl(wf_div(wf_of(k->qc), q));
}

/* doubles in order as integers: -0 and +0 both 0 */
static int64_t
dkey(double x)
{
	int64_t b;

	memcpy(&b, &x, sizeof b);
	return b < 0 ? -(b & INT64_MAX) : b;
}

static double
dfromkey(int64_t k)
{
	uint64_t b = k < 0 ? ((uint64_t)-k | (UINT64_C(1) << 63)) : (uint64_t)k;
	double x;

	memcpy(&x, &b, sizeof x);
	return x;
}

/*
 * Brackets t (not a double, within +-DBL_MAX) between adjacent doubles
 * *lo < t < *hi, from x with c = sign(t - x) != 0; returns 1, or 0 with
 * *lo the double equal to t.
 */
static int
bracket(const xv_case *k, const xv_root *h, double x, int c, double *lo,
    double *hi)
{
	int64_t a, b;
	int i, cy;

	for (i = 0; i < 8; i++) {	/* the approximation is near */
		double y = dfromkey(dkey(x) + c);

		cy = root_vs_d(k, h, y);
		if (cy == 0) {
			*lo = y;
			return 0;
		}
		if (cy != c) {
			*lo = c > 0 ? x : y;
			*hi = c > 0 ? y : x;
			return 1;
		}
		x = y;
	}
	/* it was not: bisection over the doubles between x and DBL_MAX */
	a = c > 0 ? dkey(x) : dkey(-DBL_MAX);
	b = c > 0 ? dkey(DBL_MAX) : dkey(x);
	cy = root_vs_d(k, h, c > 0 ? DBL_MAX : -DBL_MAX);
	if (cy == 0) {
		*lo = c > 0 ? DBL_MAX : -DBL_MAX;
		return 0;
	}
	while (b - a > 1) {
		int64_t m = a + (b - a) / 2;

		cy = root_vs_d(k, h, dfromkey(m));
		if (cy == 0) {
			*lo = dfromkey(m);
			return 0;
		}
		if (cy > 0)
			a = m;
		else
			b = m;
	}
	*lo = dfromkey(a);
	*hi = dfromkey(b);
	return 1;
}

double
xv_hit_round(const xv_case *k, int i)
{
	const xv_root *h;
	double x, lo, hi;
	int c;
	int64_t bits;

	assert(i >= 0 && i < k->nhits);
	h = &k->hit[i];
	if (k->over[i]) {
		/* DBL_MAX + half its ulp rounds to inf (DBL_MAX is odd) */
		xv_t lim = xv_add(xv_d(DBL_MAX), xv_d(0x1p970));
		int up = root_vs_d(k, h, 0) > 0;

		if (up)
			return root_vs_num(k, h, lim) < 0 ? DBL_MAX : INFINITY;
		return root_vs_num(k, h, xv_neg(lim)) > 0 ? -DBL_MAX : -INFINITY;
	}
	x = root_approx(k, h);
	if (isnan(x))
		x = 0;
	else if (isinf(x))	/* an approximation past DBL_MAX of a root
				   within the range: start at the end */
		x = copysign(DBL_MAX, x);
	c = root_vs_d(k, h, x);
	if (c == 0)
		return x;
	if (!bracket(k, h, x, c, &lo, &hi))
		return lo;
	c = root_vs_num(k, h, xv_shl(xv_add(xv_d(lo), xv_d(hi)), -1));
	if (c != 0)
		return c < 0 ? lo : hi;
	memcpy(&bits, &lo, sizeof bits);
	return bits % 2 == 0 ? lo : hi;
}

int
xv_hit_exact(const xv_case *k, int i)
{
	double x = xv_hit_round(k, i);

	return isfinite(x) && xv_hit_cmp(k, i, x) == 0;
}

/* ------------------------------------------------------------------ */
/* Barycentric coordinates */

/*
 * 2D: lambda_A = det(B-P, C-P)/det(B-A, C-A) and cyclically (the
 * numerators sum to the denominator).  3D, of P's projection onto the
 * plane: lambda_A = ((C-B) x (P-B)).N / N.N and cyclically, N = (B-A) x
 * (C-A); the numerators sum to N.N for any P.
 */
void
xv_barycentric(const double A[3], const double B[3], const double C[3],
    const double P[3], int dim, xv_bcase *k)
{
	vec a, b, c, p, N;
	xv_t n[3], den;
	int i, s;

	memset(k, 0, sizeof *k);
	k->status = RC_OK;
	if (dim != 2 && dim != 3) {
		k->status = RC_EDIM;
		k->nviol = 1;
		return;
	}
	if (!finite_n(A, dim) || !finite_n(B, dim) || !finite_n(C, dim) ||
	    !finite_n(P, dim)) {
		k->status = RC_ENONFINITE;
		k->nviol = 1;
		return;
	}
	a = v_in(A, dim);
	b = v_in(B, dim);
	c = v_in(C, dim);
	p = v_in(P, dim);
	if (dim == 2) {
		den = det2(v_sub(b, a), v_sub(c, a));
		n[0] = det2(v_sub(b, p), v_sub(c, p));
		n[1] = det2(v_sub(c, p), v_sub(a, p));
		n[2] = det2(v_sub(a, p), v_sub(b, p));
	} else {
		N = v_cross(v_sub(b, a), v_sub(c, a));
		den = v_dot(N, N);
		n[0] = v_dot(v_cross(v_sub(c, b), v_sub(p, b)), N);
		n[1] = v_dot(v_cross(v_sub(a, c), v_sub(p, c)), N);
		n[2] = v_dot(v_cross(v_sub(b, a), v_sub(p, a)), N);
	}
	if (xv_sgn(den) == 0) {
		k->status = RC_EDEGENERATE;
		k->nviol = 1;
		return;
	}
	assert(xv_cmp(xv_add(xv_add(n[0], n[1]), n[2]), den) == 0);
	s = xv_sgn(den);
	k->inside = 1;
	for (i = 0; i < 3; i++) {
		k->sign[i] = xv_sgn(n[i]) * s;
		if (k->sign[i] < 0)
			k->inside = 0;
	}
}
