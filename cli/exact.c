/*
 * exact.c: the exercise redone in exact arithmetic (see exact.h).
 *
 * Rationals are int64 over int64, reduced, with every intermediate in
 * __int128: a sum or product of two int64 products cannot overflow
 * there, so the only overflow is the final fit into int64, which mk()
 * checks.  An invalid value (d == 0) propagates through every operation
 * like a NaN; the first reason is kept in xerr for the one-line message.
 */
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "exact.h"
#include "num.h"
#include "prim.h"

__extension__ typedef __int128 i128;
__extension__ typedef unsigned __int128 u128;

#define I64MAX ((i128)INT64_MAX)

/* Reasons, kept in the n of an invalid xq. */
enum { XE_OVERFLOW = 1, XE_RADICALS, XE_DIVZERO };

static int xerr;		/* first reason in this computation */
static int xund;		/* some sign could not be decided */

static xq
bad(int why)
{
	xq r;

	if (!xerr)
		xerr = why;
	r.n = why;
	r.d = 0;
	return r;
}

static u128
gcd128(u128 a, u128 b)
{
	while (b) {
		u128 t = a % b;

		a = b;
		b = t;
	}
	return a;
}

static int64_t
gcd64(int64_t a, int64_t b)
{
	if (a < 0)
		a = -a;
	if (b < 0)
		b = -b;
	while (b) {
		int64_t t = a % b;

		a = b;
		b = t;
	}
	return a;
}

/* n/d reduced, or invalid when it does not fit. */
static xq
mk(i128 n, i128 d)
{
	xq r;
	u128 g;

	if (d == 0)
		return bad(XE_DIVZERO);
	if (d < 0) {
		n = -n;
		d = -d;
	}
	g = gcd128((u128)(n < 0 ? -n : n), (u128)d);
	if (g > 1) {
		n /= (i128)g;
		d /= (i128)g;
	}
	if (n > I64MAX || n < -I64MAX || d > I64MAX)
		return bad(XE_OVERFLOW);
	r.n = (int64_t)n;
	r.d = (int64_t)d;
	return r;
}

static xq
qi(int64_t n)
{
	xq r = { n, 1 };

	return r;
}

#define QOK(x) ((x).d != 0)

static xq
qadd(xq x, xq y)
{
	if (!QOK(x))
		return x;
	if (!QOK(y))
		return y;
	return mk((i128)x.n * y.d + (i128)y.n * x.d, (i128)x.d * y.d);
}

static xq
qneg(xq x)
{
	if (QOK(x))
		x.n = -x.n;
	return x;
}

static xq
qsub(xq x, xq y)
{
	return qadd(x, qneg(y));
}

static xq
qmul(xq x, xq y)
{
	if (!QOK(x))
		return x;
	if (!QOK(y))
		return y;
	return mk((i128)x.n * y.n, (i128)x.d * y.d);
}

static xq
qdiv(xq x, xq y)
{
	if (!QOK(x))
		return x;
	if (!QOK(y))
		return y;
	return mk((i128)x.n * y.d, (i128)x.d * y.n);
}

/* Sign of x, exact; 0 for an invalid x (callers check validity). */
static int
qsign(xq x)
{
	return QOK(x) ? (x.n > 0) - (x.n < 0) : 0;
}

/* x <=> y: -1, 0, 1; exact in 128 bits. */
static int
qcmp(xq x, xq y)
{
	i128 l = (i128)x.n * y.d, r = (i128)y.n * x.d;

	return (l > r) - (l < r);
}

/* ------------------------------------------------------------------ */
/* Surds a + b sqrt(k) */

static xs
S(xq a)
{
	xs r;

	r.a = a;
	r.b = qi(0);
	r.k = 0;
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
	if (SOK(r) && r.b.n == 0)
		r.k = 0;
	return r;
}

static xs
sadd(xs x, xs y)
{
	xs r;

	if (!SOK(x))
		return x;
	if (!SOK(y))
		return y;
	if (x.k && y.k && x.k != y.k)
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
	return sadd(x, sneg(y));
}

static xs
sscale(xs x, xq q)
{
	x.a = qmul(x.a, q);
	x.b = qmul(x.b, q);
	return snorm(x);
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
	if (x.k == y.k) {
		r.a = qadd(qmul(x.a, y.a), qmul(qmul(x.b, y.b), qi(x.k)));
		r.b = qadd(qmul(x.a, y.b), qmul(x.b, y.a));
		r.k = x.k;
		return snorm(r);
	}
	if (x.a.n == 0 && y.a.n == 0) {
		/* b1 sqrt(k1) b2 sqrt(k2) = b1 b2 g sqrt(k1/g k2/g) */
		int64_t g = gcd64(x.k, y.k);
		i128 k = (i128)(x.k / g) * (y.k / g);

		if (k > I64MAX)
			return SBAD(XE_OVERFLOW);
		r.a = qi(0);
		r.b = qmul(qmul(x.b, y.b), qi(g));
		r.k = (int64_t)k;
		return snorm(r);
	}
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
	n = qsub(qmul(y.a, y.a), qmul(qmul(y.b, y.b), qi(y.k)));
	return sdivq(smul(x, c), n);
}

/*
 * Exact sign of a + b sqrt(k).  With opposite signs compare a^2 and
 * b^2 k, never equal because k is not a square.  *ok = 0 if a product
 * overflows.
 */
static int
ssign(xs x, int *ok)
{
	int sa, sb, c;
	xq l, r;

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
	l = qmul(x.a, x.a);
	r = qmul(qmul(x.b, x.b), qi(x.k));
	if (!QOK(l) || !QOK(r)) {
		*ok = 0;
		return 0;
	}
	c = qcmp(l, r);
	return c > 0 ? sa : sb;
}

static long double
qeval(xq x)
{
	return (long double)x.n / (long double)x.d;
}

static long double
seval(xs x)
{
	return qeval(x.a) + qeval(x.b) * sqrtl((long double)x.k);
}

/* The magnitude of the terms, for the rounding allowance. */
static long double
sscale_of(xs x)
{
	return fabsl(qeval(x.a)) + fabsl(qeval(x.b)) * sqrtl((long double)x.k);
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
 * correct, not simplest).
 */
#define TRIAL 1000000u

static void
squarefree(u128 n, u128 *s, u128 *k)
{
	u128 sq = 1, kk = 1, r;
	uint64_t p, step = 4;

	/* 2, 3, then 5, 7, 11, 13, ...: the numbers 6j -+ 1 */
	for (p = 2; p <= TRIAL && (u128)p * p <= n;
	    p += p < 5 ? (p == 2 ? 1 : 2) : (step = 6 - step)) {
		if (n % p)
			continue;
		{
			int e = 0;

			while (n % p == 0) {
				n /= p;
				e++;
			}
			while (e >= 2) {
				sq *= p;
				e -= 2;
			}
			if (e)
				kk *= p;
		}
	}
	r = isqrt128(n);
	if (r * r == n)
		sq *= r;
	else
		kk *= n;
	*s = sq;
	*k = kk;
}

/*
 * sqrt(p/q) = sqrt(p q)/q = s sqrt(k)/q, for p/q >= 0.
 */
static xs
ssqrt(xq x)
{
	xs r;
	u128 s, k;

	if (!QOK(x))
		return S(x);
	if (x.n < 0)
		return SBAD(XE_DIVZERO);
	squarefree((u128)x.n * (u128)x.d, &s, &k);
	if (s > (u128)INT64_MAX || k > (u128)INT64_MAX)
		return SBAD(XE_OVERFLOW);
	if (k == 1)
		return S(mk((i128)s, x.d));
	r.a = qi(0);
	r.b = mk((i128)s, x.d);
	r.k = (int64_t)k;
	return snorm(r);
}

/* ------------------------------------------------------------------ */
/* Reading the words as typed */

/* One decimal s[0..len-1] (num.h's grammar, already checked by parse.c). */
static xq
read_decimal(const char *s, size_t len)
{
	i128 m = 0, p = 1;
	long e = 0, fd = 0, ex = 0;
	int neg = 0, eneg = 0, seen = 0;
	size_t i = 0;

	i = num_sign(s, len, &neg);
	for (; i < len && ((s[i] >= '0' && s[i] <= '9') || s[i] == '.'); i++) {
		if (s[i] == '.') {
			seen = 1;
			continue;
		}
		if (m > I64MAX * 1000)
			return bad(XE_OVERFLOW);
		m = m * 10 + (s[i] - '0');
		if (seen)
			fd++;
	}
	if (i < len && (s[i] == 'e' || s[i] == 'E')) {
		i++;
		i += num_sign(s + i, len - i, &eneg);
		for (; i < len && s[i] >= '0' && s[i] <= '9'; i++) {
			if (ex > 100000)
				continue;
			ex = ex * 10 + (s[i] - '0');
		}
	}
	if (i != len)
		return bad(XE_DIVZERO);
	e = (eneg ? -ex : ex) - fd;
	if (m == 0)
		return qi(0);
	/* strip trailing zeros so that 1.50000e3 needs no large power */
	while (m % 10 == 0) {
		m /= 10;
		e++;
	}
	for (; e > 0; e--) {
		if (m > I64MAX)
			return bad(XE_OVERFLOW);
		m *= 10;
	}
	for (; e < 0; e++) {
		if (p > I64MAX)
			return bad(XE_OVERFLOW);
		p *= 10;
	}
	return mk(neg ? -m : m, p);
}

static xq
read_number(const char *s, size_t len)
{
	const char *bar = memchr(s, '/', len);

	if (bar == NULL)
		return read_decimal(s, len);
	return qdiv(read_decimal(s, (size_t)(bar - s)),
	    read_decimal(bar + 1, len - (size_t)(bar - s) - 1));
}

/* The value of parameter i as typed: n components into v. */
static void
read_param(const struct exercise *ex, int i, xq *v, int n)
{
	const char *w = ex->input.pv[i].word, *s, *e;
	int j;

	s = strchr(w, '=') + 1;
	if (*s == '(')
		s++;
	for (j = 0; j < 3; j++)
		v[j] = qi(0);
	for (j = 0; j < n && *s; j++) {
		e = s;
		while (*e && *e != ',' && *e != ')')
			e++;
		v[j] = read_number(s, (size_t)(e - s));
		s = *e == ',' ? e + 1 : e;
	}
}

/*
 * The exact value of a finite double, n/2^k reduced, or invalid when it
 * does not fit 64-bit integers.
 */
static xq
qdouble(double x)
{
	int e, k;
	int64_t m;

	if (x == 0)
		return qi(0);
	/* x = m 2^(e - 53) with the integer |m| < 2^53 */
	m = (int64_t)ldexp(frexp(x, &e), 53);
	e -= 53;
	while (m % 2 == 0) {
		m /= 2;
		e++;
	}
	k = e < 0 ? -e : e;
	if (k > 62 || (e > 0 && (m > (INT64_MAX >> k) || -m > (INT64_MAX >> k))))
		return bad(XE_OVERFLOW);
	return e >= 0 ? mk((i128)m * ((i128)1 << k), 1) :
	    mk(m, (i128)1 << k);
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
	int j;

	if (w == NULL)
		w = prims[ex->prim].params[i].name;
	if (ex->input.pv[i].word)
		read_param(ex, i, q, n);
	else
		for (j = 0; j < n; j++)
			q[j] = qdouble(dflt[j]);
	for (j = 0; j < n; j++) {
		v[j] = S(q[j]);
		if (!QOK(q[j]) && !*why)
			snprintf(why, nwhy, "%.80s: does not fit 64-bit "
			    "integers as a fraction", w);
		/* the double is the rounding of the rational, or a bug */
		if (QOK(q[j]) && fabsl(qeval(q[j]) - dflt[j]) >
		    4 * DBL_EPSILON * fabs(dflt[j]) + DBL_MIN) {
			v[j] = SBAD(XE_OVERFLOW);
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

static xs
sdot(const xs *x, const xs *y, int n)
{
	xs r = S(qi(0));
	int i;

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

	for (i = 0; i < 3; i++)
		t[i] = ssub(smul(x[(i + 1) % 3], y[(i + 2) % 3]),
		    smul(x[(i + 2) % 3], y[(i + 1) % 3]));
	memcpy(r, t, sizeof t);
}

/* o + t d */
static void
spoint(const xs *o, const xs *d, xs t, xs *p, int n)
{
	int i;

	for (i = 0; i < 3; i++)
		p[i] = i < n ? sadd(o[i], smul(t, d[i])) : S(qi(0));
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
static void
check(struct exact *X, const char *name, const xs *v, double x, double err)
{
	long double e, tol;

	if (!X->agree || !SOK(*v) || xund)
		return;
	e = seval(*v);
	tol = err + 32 * DBL_EPSILON * (fabsl(e) + sscale_of(*v) + fabs(x)) +
	    DBL_MIN;
	if (isnan(x) || fabsl(e - (long double)x) > tol) {
		X->agree = 0;
		snprintf(X->disagree, sizeof X->disagree, "%s: exact %.17Lg, "
		    "library %.17g", name, e, x);
	}
}

static void
verdict(struct exact *X, const char *what, int exact, int lib)
{
	if (X->agree && !xund && exact != lib) {
		X->agree = 0;
		snprintf(X->disagree, sizeof X->disagree, "%s: exact %d, "
		    "library %d", what, exact, lib);
	}
}

static int
sgn(struct exact *X, xs v)
{
	int ok = 1, s = ssign(v, &ok);

	if (!ok) {
		xund = 1;
		if (SOK(v) && !*X->why)
			snprintf(X->why, sizeof X->why, "a comparison outgrows "
			    "64-bit integers");
	}
	return s;
}

/*
 * Is t in the ray's interval?  The library decides "front" on the exact
 * t for the given doubles; here both t and the ends are the exact values
 * as typed, so the two agree wherever the typed numbers are doubles.
 */
static int
in_interval(struct exact *X, xs t)
{
	return sgn(X, ssub(t, X->ray_lo)) >= 0 &&
	    (X->ray_hi_inf || sgn(X, ssub(X->ray_hi, t)) >= 0);
}

/* The interval's ends from the words tmin and tmax (defaults 0, inf). */
static void
ray_interval(const struct exercise *ex, struct exact *X)
{
	int lo = param_index(ex->prim, "tmin"), hi = param_index(ex->prim,
	    "tmax");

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

	if ((r->flags & RC_FLAG_OVERFLOW) || xund)
		return;
	verdict(X, "number of hits", X->nhits, r->nhits);
	if (X->nhits != r->nhits)
		return;
	X->hits_paired = 1;
	for (i = 0; i < r->nhits; i++) {
		const rc_hit *h = &r->hits[i];

		check(X, "t", &X->hit[i].t, h->t, h->t_err);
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

	param(ex, 0, ex->ray.o, o, n, X->why, sizeof X->why);
	param(ex, 1, ex->ray.d, d, n, X->why, sizeof X->why);
	param(ex, 2, ex->g.sphere.c, c, n, X->why, sizeof X->why);
	param(ex, 3, &ex->g.sphere.r, &r, 1, X->why, sizeof X->why);
	svsub(o, c, f, n);
	X->a = sdot(d, d, n);
	X->b = smul(S(qi(2)), sdot(d, f, n));
	X->c = ssub(sdot(f, f, n), smul(r, r));
	quad_roots(X);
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
		check(X, "b", &X->b, q->b, 0);
		check(X, "discriminant", &X->disc, q->disc, q->disc_err);
	}
	pair_hits(ex, X);
}

void
exact_cylinder(const struct exercise *ex, struct exact *X)
{
	const rc_cylinder_steps *st = &ex->res.steps.cylinder;
	xs o[3], d[3], c[3], w[3], r, h, f[3], dp[3], m, fw, dw, il, len;
	xs cand[4];
	int nc = 0, i, lo, hi, finite = ex->g.cyl.h > 0;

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
	for (i = 0; i < X->nroots; i++) {
		X->side_ok[i] = 1;
		if (finite) {
			/* s = (p - c).w/|w| = (fw + t dw)/|w| */
			X->s[i] = smul(sadd(fw, smul(X->root[i], dw)), il);
			X->side_ok[i] = sgn(X, X->s[i]) >= 0 &&
			    sgn(X, ssub(h, X->s[i])) >= 0;
			check(X, "s", &X->s[i], st->s[i], 0);
			verdict(X, "side in [0, h]", X->side_ok[i],
			    st->side_ok[i]);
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
			X->cap_ok[i] = sgn(X, ssub(smul(r, r), X->rho2[i])) >= 0;
			check(X, "cap t", &X->t_cap[i], st->t_cap[i], 0);
			verdict(X, "cap within r", X->cap_ok[i], st->cap_ok[i]);
			if (X->cap_ok[i])
				cand[nc++] = t;
		}
	}
	/* the ray lies in the surface: its one hit is at tmin */
	if (X->kase == RC_CASE_PARALLEL && !finite && sgn(X, X->c) == 0)
		cand[nc++] = X->ray_lo;
	if (nc == 0) {
		pair_hits(ex, X);
		return;
	}
	lo = hi = 0;
	for (i = 1; i < nc; i++) {
		if (sgn(X, ssub(cand[i], cand[lo])) < 0)
			lo = i;
		if (sgn(X, ssub(cand[i], cand[hi])) > 0)
			hi = i;
	}
	set_hit(X, o, d, cand[lo], 3);
	if (sgn(X, ssub(cand[hi], cand[lo])) != 0 && (finite || nc >= 2))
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
	return sgn(X, ssub(x->v, y->v));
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

	if (!X->agree || xund)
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
			int between = sgn(X, ssub(o[i], lo[i])) >= 0 &&
			    sgn(X, ssub(hi[i], o[i])) >= 0;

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
		check(X, "distance", &X->dist, br->steps.dist, 0);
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
	return xerr == 0 && !*X->why;
}

int
exact_compute(const struct exercise *ex, struct exact *X)
{
	static const char *const reason[] = {
		"", "the numbers outgrow 64-bit integers",
		("the heights along the axis need sqrt(|axis|^2) beside "
		"sqrt(D): two different square roots"),
		"a division by zero"
	};

	memset(X, 0, sizeof *X);
	xerr = xund = 0;
	X->agree = 1;
	if (prims[ex->prim].kernel)
		ray_interval(ex, X);
	prims[ex->prim].exact(ex, X);
	X->ok = all_valid(X);
	if (!X->ok && !*X->why)
		snprintf(X->why, sizeof X->why, "%s", reason[xerr]);
	return X->ok ? 0 : -1;
}

/* ------------------------------------------------------------------ */
/* Printing */

struct sb {
	char *s;
	size_t n, len;
};

static void
put(struct sb *b, const char *s)
{
	size_t k = strlen(s);

	if (b->len + 1 < b->n) {
		size_t room = b->n - b->len - 1;

		memcpy(b->s + b->len, s, k < room ? k : room);
		b->s[b->len + (k < room ? k : room)] = '\0';
	}
	b->len += k;
}

static void
puti(struct sb *b, int64_t v)
{
	char t[32];

	snprintf(t, sizeof t, "%lld", (long long)v);
	put(b, t);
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
put_rad(struct sb *b, int64_t coef, int64_t k, int style)
{
	char t[32];

	if (coef != 1) {
		puti(b, coef);
		if (style != XS_UTF8)
			put(b, "*");
	}
	if (style == XS_UTF8) {
		snprintf(t, sizeof t, "√%lld", (long long)k);
		put(b, t);
	} else {
		snprintf(t, sizeof t, "sqrt(%lld)", (long long)k);
		put(b, t);
	}
}

size_t
exact_str(char *buf, size_t n, const xs *v, int style)
{
	struct sb b;
	const char *sp = style == XS_JSON ? "" : " ";
	i128 den, pa, pb;

	b.s = buf;
	b.n = n;
	b.len = 0;
	if (n)
		buf[0] = '\0';
	if (!SOK(*v)) {
		put(&b, "?");
		return b.len;
	}
	if (!v->k) {
		if (v->a.n < 0)
			put(&b, "-");
		puti(&b, v->a.n < 0 ? -v->a.n : v->a.n);
		if (v->a.d != 1) {
			put(&b, "/");
			puti(&b, v->a.d);
		}
		return b.len;
	}
	if (v->a.n == 0) {
		if (v->b.n < 0)
			put(&b, "-");
		put_rad(&b, v->b.n < 0 ? -v->b.n : v->b.n, v->k, style);
		if (v->b.d != 1) {
			put(&b, "/");
			puti(&b, v->b.d);
		}
		return b.len;
	}
	/* common denominator: lcm of the two */
	den = (i128)v->a.d / gcd64(v->a.d, v->b.d) * v->b.d;
	pa = pb = 0;
	if (den <= I64MAX) {
		pa = v->a.n * (den / v->a.d);
		pb = v->b.n * (den / v->b.d);
	}
	if (den > I64MAX || pa > I64MAX || pa < -I64MAX || pb > I64MAX ||
	    pb < -I64MAX) {
		/* write the two terms apart */
		xs t = *v;

		t.b = qi(0);
		t.k = 0;
		b.len += exact_str(buf + (b.len < n ? b.len : n),
		    b.len < n ? n - b.len : 0, &t, style);
		put(&b, sp);
		put(&b, v->b.n < 0 ? op_minus(style) : "+");
		put(&b, sp);
		t.a = qi(0);
		t.b = v->b;
		t.b.n = t.b.n < 0 ? -t.b.n : t.b.n;
		t.k = v->k;
		b.len += exact_str(buf + (b.len < n ? b.len : n),
		    b.len < n ? n - b.len : 0, &t, style);
		return b.len;
	}
	if (den != 1)
		put(&b, "(");
	if (pa < 0)
		put(&b, "-");
	puti(&b, (int64_t)(pa < 0 ? -pa : pa));
	put(&b, sp);
	put(&b, pb < 0 ? op_minus(style) : "+");
	put(&b, sp);
	put_rad(&b, (int64_t)(pb < 0 ? -pb : pb), v->k, style);
	if (den != 1) {
		put(&b, ")/");
		puti(&b, (int64_t)den);
	}
	return b.len;
}

int
exact_is_decimal(const xs *v, const char *s)
{
	xq q;
	int save = xerr;

	if (!SOK(*v) || v->k)
		return 0;
	if (strchr(s, 'n') || strchr(s, 'i'))
		return 0;
	q = read_number(s, strlen(s));
	xerr = save;
	return QOK(q) && qcmp(q, v->a) == 0;
}


int
exact_required(const struct exercise *ex, char *why, size_t n)
{
	static struct exact X;	/* large: not on the stack */

	if (exact_compute(ex, &X) == 0)
		return 0;
	snprintf(why, n, "--exact: %s", X.why);
	return -1;
}
