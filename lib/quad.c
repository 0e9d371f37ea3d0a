/*
 * quad.c: ray-parallelogram ("quad", Ray Tracing: The Next Week, 6).
 *
 * The parallelogram Q + alpha u + beta v, 0 <= alpha, beta <= 1.  The
 * book: the plane n.p = D with n = u x v, D = n.Q; t = (D - n.o)/(n.d);
 * the point p = o + t d, q = p - Q and, with w = n/(n.n),
 * alpha = w.(q x v), beta = w.(u x q).  Inside iff both are in [0, 1]
 * (the boundary counts, as a triangle's edges do).
 *
 * The stable verdict is exact, without the point p (which is rounded)
 * and without the corners Q + u, Q + v, Q + u + v (which are not
 * doubles).  With a = Q - o, the line o + t d meets the plane where
 * t d = a + alpha u + beta v; taking det(d, ., v) and det(d, u, .) of
 * both sides (det(d, d, .) = 0):
 *   alpha = -det(d, a, v)/det(d, u, v) = -Y/N,
 *   beta  =  det(d, a, u)/det(d, u, v) =  X/N,
 * with X = d.(a x u), Y = d.(a x v), N = d.(u x v) = n.d: polynomials
 * of degree 3 in the input doubles (a_i = Q_i - o_i exactly).  The four
 * edge functions of the corners P0 = Q, P1 = Q + u, P2 = Q + u + v,
 * P3 = Q + v, E_i = d.((P_i - o) x (P_i+1 - o)), are, expanded,
 *   E0 = X = beta N,        E1 = Y + N = (1 - alpha) N,
 *   E2 = N - X = (1 - beta) N,  E3 = -Y = alpha N,
 * so "both in [0, 1]" is "no E_i of the sign opposite to N" (N != 0),
 * the convex polygon's edge test.  A quad Q2 = Q + u that shares the edge
 * Q + u .. Q + u + v has E3' = -d.((Q + u - o) x v) = -E1 exactly: no ray
 * passes between the two.  t = num/N with num = a.(u x v) = D - n.o.
 *
 * Layers as in triangle.c: quad_fast decides the signs of X, Y, N, the
 * two sums and num - tmin N in double with a-priori bounds and certifies
 * t from compensated products; otherwise quad_run takes them exactly
 * (bz.h), t in double-double with its own exponent.
 */
#include "internal.h"
#include "bz.h"
#include "flat.h"

/* The FMA copy's name (RC_DISPATCH), declared here rather than in
   internal.h's list: only this file calls or defines it. */
#if defined(RC_HAVE_FMA_CLONE) || defined(RC_FMA_CLONE)
int rc__ray_quad_fma(const rc_ray *, const rc_parallelogram *, unsigned, int,
    rc_result *);
#endif

RC_INLINE void
cross(const double *a, const double *b, double *c)
{
	c[0] = a[1] * b[2] - a[2] * b[1];
	c[1] = a[2] * b[0] - a[0] * b[2];
	c[2] = a[0] * b[1] - a[1] * b[0];
}

RC_INLINE double
dot(const double *a, const double *b)
{
	return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

/* ------------------------------------------------------------------ */
/* Exact values (bz) */

/*
 * Component i of (u x v), exactly (degree 2; z needs RC_BZ_CAP(2)).
 */
static void
ex_uv_i(const double *u, const double *v, int i, rc_bz *z)
{
	RC_BZ(p, 2);
	int j = (i + 1) % 3, k = (i + 2) % 3;

	assert(i >= 0 && i < 3);
	rc__bz_set(&p, 0);
	rc__bz_add_prod(z, &p, u[j], v[k]);
	rc__bz_copy(&p, z);
	rc__bz_add_prod(z, &p, -u[k], v[j]);
}

/*
 * The exact X = d.(a x u), Y = d.(a x v), N = d.(u x v) and
 * num = a.(u x v), a = Q - o (each degree 3: RC_BZ_CAP(3)); and n = u x v
 * (degree 2) into n[] when it is not NULL.
 */
static void
ex_terms(const double *o, const double *d, const rc_parallelogram *pg,
    rc_bz *X, rc_bz *Y, rc_bz *N, rc_bz *num, rc_bz *n)
{
	RC_BZ(a0, 1);
	RC_BZ(a1, 1);
	RC_BZ(a2, 1);
	RC_BZ(c, 2);
	RC_BZ(c2, 2);
	RC_BZ(w, 3);
	RC_BZ(acc, 3);
	rc_bz a[3];
	const double *u = pg->u, *v = pg->v;
	int i;

	a[0] = a0;
	a[1] = a1;
	a[2] = a2;
	for (i = 0; i < 3; i++)
		rc__bz_diff(&a[i], pg->Q[i], o[i]);
	rc__bz_set(X, 0);
	rc__bz_set(Y, 0);
	rc__bz_set(N, 0);
	rc__bz_set(num, 0);
	for (i = 0; i < 3; i++) {
		int j = (i + 1) % 3, k = (i + 2) % 3;

		/* (a x u)_i = a_j u_k - a_k u_j, times d_i into X */
		rc__bz_mul_d(&c, &a[j], u[k]);
		rc__bz_mul_d(&c2, &a[k], -u[j]);
		rc__bz_add(&w, &c, &c2);
		rc__bz_mul_d(&acc, &w, d[i]);
		rc__bz_add(&w, X, &acc);
		rc__bz_copy(X, &w);
		/* (a x v)_i into Y */
		rc__bz_mul_d(&c, &a[j], v[k]);
		rc__bz_mul_d(&c2, &a[k], -v[j]);
		rc__bz_add(&w, &c, &c2);
		rc__bz_mul_d(&acc, &w, d[i]);
		rc__bz_add(&w, Y, &acc);
		rc__bz_copy(Y, &w);
		/* n_i = (u x v)_i: d_i n_i into N, a_i n_i into num */
		ex_uv_i(u, v, i, &c);
		if (n)
			rc__bz_copy(&n[i], &c);
		rc__bz_mul_d(&acc, &c, d[i]);
		rc__bz_add(&w, N, &acc);
		rc__bz_copy(N, &w);
		rc__bz_mul(&acc, &c, &a[i]);
		rc__bz_add(&w, num, &acc);
		rc__bz_copy(num, &w);
	}
}

/* u x v = 0 exactly? */
static int
ex_degenerate(const double *u, const double *v)
{
	RC_BZ(z, 2);
	int i;

	for (i = 0; i < 3; i++) {
		ex_uv_i(u, v, i, &z);
		if (rc__bz_sign(&z) != 0)
			return 0;
	}
	return 1;
}

/*
 * Degenerate?  A component of u x v clearly away from zero in double
 * settles it: its two products (one rounding each) and the difference
 * (one more) are within 3u of their magnitudes, and 5u (triangle.c's
 * figure, whose factors were rounded differences too) is above that;
 * 2^-1000 covers a product that underflowed.  Else the exact test.
 */
static int
degenerate(const double *u, const double *v)
{
	int i, j, k;

	for (i = 0; i < 3; i++) {
		double x, y;

		j = (i + 1) % 3;
		k = (i + 2) % 3;
		x = u[j] * v[k];
		y = u[k] * v[j];
		if (isfinite(x) && isfinite(y) && fabs(x - y) > 5 * RC_U *
		    (fabs(x) + fabs(y)) + 0x1p-1000)
			return 0;
	}
	return ex_degenerate(u, v);
}

/* A bz a rounded to double after scaling by 2^-k (k from the caller). */
static double
bz_scaled(const rc_bz *a, int k)
{
	RC_BZ(s, 3);
	double err;

	rc__bz_scale(&s, a, -k);
	return rc__bz_to_double(&s, &err);
}

/* ------------------------------------------------------------------ */
/* Layer 1: the signs in double with their bounds */

#define FAST_SLACK 0x1p-800	/* as in triangle.c: underflow, with room */

/*
 * a^ = fl(Q - o) is within u of a = Q - o; u and v are inputs, exact.
 * (a^ x u)_i: two products of one rounded factor (within gamma(2) each),
 * their difference gamma(3), times d_i gamma(4), the sum of three
 * gamma(6): X^ is within gamma(6) of sum |d_i| (|a_j u_k| + |a_k u_j|),
 * and with that sum from the computed magnitudes m (each within
 * (1 + gamma(3)) of the exact ones), below 7u m; 8u m, as in
 * triangle.c, with room.  So Y^.  N^ = d.(u x v): gamma(5) of its
 * magnitudes, below 8u m as well.  num^ = a^.(u x v): a^_i (gamma(1))
 * times n^_i (gamma(2)), rounded: gamma(4), the sum of three gamma(6):
 * 8u of its computed magnitudes.
 */
struct qsigns {
	double X, Y, N, num;		/* the four values */
	double eX, eY, eN, enm;		/* their bounds */
	double E1, E2, e1, e2;		/* Y + N and N - X, and theirs */
	double in;			/* sum of |a_i|, |u_i|, |v_i|, |d_i| */
};

RC_INLINE void
qsigns(const double *o, const double *d, const rc_parallelogram *pg,
    struct qsigns *g)
{
	const double *u = pg->u, *v = pg->v;
	double a[3], mX = 0, mY = 0, mN = 0, mn = 0;
	int i;

	RC_UNROLL3
	for (i = 0; i < 3; i++)
		a[i] = pg->Q[i] - o[i];
	g->X = g->Y = g->N = g->num = 0;
	g->in = 0;
	RC_UNROLL3
	for (i = 0; i < 3; i++) {
		int j = (i + 1) % 3, k = (i + 2) % 3;
		double p = a[j] * u[k], q = a[k] * u[j];
		double r = a[j] * v[k], s = a[k] * v[j];
		double x = u[j] * v[k], y = u[k] * v[j];

		g->X += d[i] * (p - q);
		mX += fabs(d[i]) * (fabs(p) + fabs(q));
		g->Y += d[i] * (r - s);
		mY += fabs(d[i]) * (fabs(r) + fabs(s));
		g->N += d[i] * (x - y);
		mN += fabs(d[i]) * (fabs(x) + fabs(y));
		g->num += a[i] * (x - y);
		mn += fabs(a[i]) * (fabs(x) + fabs(y));
		g->in += ((fabs(a[i]) + fabs(u[i])) + (fabs(v[i]) +
		    fabs(d[i])));
	}
	g->eX = 8 * RC_U * mX + FAST_SLACK;
	g->eY = 8 * RC_U * mY + FAST_SLACK;
	g->eN = 8 * RC_U * mN + FAST_SLACK;
	g->enm = 8 * RC_U * mn + FAST_SLACK;
	/*
	 * E1 = Y + N and E2 = N - X, each one more rounding: within
	 * eY + eN + u/(1 - u) |E1^| (1.01u covers u/(1 - u) and the
	 * rounding of that product); the bound's own three roundings, each
	 * down by at most a factor (1 - u), by (1 + 4u).
	 */
	g->E1 = g->Y + g->N;
	g->E2 = g->N - g->X;
	g->e1 = ((g->eY + g->eN) + 1.01 * RC_U * fabs(g->E1)) * (1 + 4 * RC_U);
	g->e2 = ((g->eX + g->eN) + 1.01 * RC_U * fabs(g->E2)) * (1 + 4 * RC_U);
}

/*
 * The verdict from the four edge functions beta N, (1 - alpha) N,
 * (1 - beta) N, alpha N (X, E1, E2, -Y): 1 inside, 0 outside, -1 when a
 * bound leaves it open.  N is certified nonzero by the caller; a strict
 * sign opposite to N's proves outside, four of N's sign inside.
 */
RC_INLINE int
inside_fast(const struct qsigns *g)
{
	int sN = g->N > 0 ? 1 : -1, out, in;
	double x = sN * g->X, e1 = sN * g->E1, e2 = sN * g->E2, y = -sN * g->Y;

	assert(g->eX > 0 && g->eY > 0 && g->e1 > 0 && g->e2 > 0);
	out = (x < -g->eX) | (e1 < -g->e1) | (e2 < -g->e2) | (y < -g->eY);
	if (out)
		return 0;
	in = (x > g->eX) & (e1 > g->e1) & (e2 > g->e2) & (y > g->eY);
	return in ? 1 : -1;
}

/* t certified to 4 ulp (flat.h): the corner Q and the edges u, v, exact
   inputs (their lo parts zero).  Fills n (hi) for the normal. */
static int
quad_fast_t(const double *o, const double *d, const rc_parallelogram *pg,
    double *tp, double *terr, double *Nh)
{
	static const double zero[3];

	return rc__flat_t(o, d, pg->Q, pg->u, zero, pg->v, zero, FAST_SLACK,
	    tp, terr, Nh);
}

/* n/|n| from n = ns * 2^k without overflow: the scale cancels. */
static void
unit_normal(const double *ns, double *unit)
{
	double n[3], len;
	int j, k = rc__exp3(ns);

	for (j = 0; j < 3; j++)
		n[j] = rc__ldexp(ns[j], -k);
	len = sqrt(dot(n, n));
	for (j = 0; j < 3; j++)
		unit[j] = n[j] / len;
}

static int quad_general(const rc_ray *, const rc_parallelogram *, unsigned,
    int, rc_result *);

/*
 * The book's formulas in double, in the one order that quad_run's
 * textbook method and its shortcut quad_tb share, so that their bits
 * agree: the plane (n = u x v, D = n.Q, num = D - n.o, den = n.d, n.n,
 * w = n/(n.n)), then for a t the point and alpha, beta (p = o + t d,
 * q = p - Q, alpha = w.(q x v), beta = w.(u x q)).
 */
RC_INLINE void
book_plane(const double *o, const double *d, const rc_parallelogram *pg,
    rc_parallelogram_steps *st)
{
	int i;

	cross(pg->u, pg->v, st->n);
	st->D = dot(st->n, pg->Q);
	st->num = st->D - dot(st->n, o);
	st->den = dot(st->n, d);
	st->nn = dot(st->n, st->n);
	for (i = 0; i < 3; i++)
		st->w[i] = st->n[i] / st->nn;
}

RC_INLINE void
book_point(const double *o, const double *d, const rc_parallelogram *pg,
    double t, rc_parallelogram_steps *st)
{
	int i;

	for (i = 0; i < 3; i++) {
		st->p[i] = o[i] + t * d[i];
		st->q[i] = st->p[i] - pg->Q[i];
	}
	cross(st->q, pg->v, st->qxv);
	cross(pg->u, st->q, st->uxq);
	st->alpha = dot(st->w, st->qxv);
	st->beta = dot(st->w, st->uxq);
}

/*
 * The textbook method's common case (3D over [0, inf), no derivation):
 * quad_run's book formulas in the same order, the entry's checks folded
 * into one test of the results.  Finite num, den, t, alpha and beta and
 * a nonzero den need finite inputs (an infinite or NaN component of o,
 * d, Q, u or v reaches num, den or p as an infinity or a NaN, whatever
 * it is multiplied by) and a nonzero d; and a nonzero computed u x v
 * (den != 0) is an exactly nonzero u x v (when u_j v_k = u_k v_j the
 * two rounded products are equal and their difference is 0): not
 * degenerate.  Then the answer is quad_run's, bit for bit.  0 when the
 * test fails: the full path decides.  Not inline: its steps, stored as
 * AVX vectors in the FMA copy, realigned the frame of quad_fast, the
 * stable method's, on every call.
 */
RC_NOINLINE static int
quad_tb(const rc_ray *ray, const rc_parallelogram *pg, unsigned need,
    rc_result *res)
{
	rc_parallelogram_steps st;
	double t, unit[3];
	int in, fr;
	rc_hit *h;

	book_plane(ray->o, ray->d, pg, &st);
	t = st.num / st.den;
	book_point(ray->o, ray->d, pg, t, &st);
	if (!((fabs(st.num) <= DBL_MAX) & (fabs(st.den) <= DBL_MAX) &
	    (st.den != 0) & (fabs(t) <= DBL_MAX) & (fabs(st.alpha) <=
	    DBL_MAX) & (fabs(st.beta) <= DBL_MAX)))
		return 0;
	in = st.alpha >= 0 && st.alpha <= 1 && st.beta >= 0 && st.beta <= 1;
	fr = in & (t >= 0);
	rc__head(res, fr, fr - 1, in ? RC_CASE_INSIDE : RC_CASE_OUTSIDE);
	if (!in || (need & ~(unsigned)RC_NEED_HIT) == 0)
		return 1;
	h = rc__new_hit(res);
	h->t = t;
	h->front = fr;
	if (need & RC_NEED_POINT)
		memcpy(h->point, st.p, sizeof h->point);
	if (need & RC_NEED_NORMAL) {
		unit_normal(st.n, unit);
		memcpy(h->normal, unit, sizeof unit);
	}
	if (need & RC_NEED_BARY) {
		h->bary[0] = st.alpha;
		h->bary[1] = st.beta;
	}
	rc__finish_hits(res);
	return 1;
}

/*
 * The fast path's rescue (sphere.c's sphere_rescue, triangle.c's): the
 * call once more on the copy scaled by powers of two, the corner Q and
 * the edges u, v with the ray's origin; a certified verdict of the
 * scaled exercise is the exercise's own, exactly, and t and t_err scale
 * back exactly (rc__rescale_out) or the general path runs.
 */
#define QUAD_SLOW() (scaled ? RC__RESCUE_NO : quad_rescue(ray, pg, need, \
	method, res))

RC_NOINLINE static int quad_fast(const rc_ray *, const rc_parallelogram *,
    unsigned, int, rc_result *, int);

static int
quad_rescue(const rc_ray *ray, const rc_parallelogram *pg, unsigned need,
    int method, rc_result *res)
{
	static const struct rc__fields f = { 3,
		{ offsetof(rc_parallelogram, Q), offsetof(rc_parallelogram, u),
		offsetof(rc_parallelogram, v) }, { 3, 3, 3 },
		{ RC__POS, RC__POS, RC__POS }, { 0 } };
	rc_ray r2;
	rc_parallelogram p2;
	int ks, st;

	if (!rc__rescale_in(ray, &r2, pg, &p2, sizeof p2, &f, need, &ks) ||
	    (st = quad_fast(&r2, &p2, need, method, res, 1)) ==
	    RC__RESCUE_NO || !rc__rescale_out(ray, res, need, ks))
		return quad_general(ray, pg, need, method, res);
	return st;
}

/*
 * Layer 1, and the entry of every call.  A certified nonzero N implies
 * u x v != 0 (not degenerate); the inputs within 2^100 are finite.
 */
RC_NOINLINE static int
quad_fast(const rc_ray *ray, const rc_parallelogram *pg, unsigned need,
    int method, rc_result *res, int scaled)
{
	struct qsigns g;
	double lo, hi, t, terr, Nh[3], x, ex;
	int in, fr, sd, i;
	rc_hit *h;

	if (method == RC_METHOD_TEXTBOOK && res != NULL && ray != NULL &&
	    pg != NULL && rc__plain(ray, need & RC_NEED_STEPS) &&
	    quad_tb(ray, pg, need, res))
		return RC_OK;
	if (res == NULL || ray == NULL || pg == NULL || ray->dim != 3 ||
	    method != RC_METHOD_STABLE || (need & RC_NEED_STEPS))
		return quad_general(ray, pg, need, method, res);
	lo = ray->tmin;
	hi = ray->tmax;
	qsigns(ray->o, ray->d, pg, &g);
	/*
	 * In range (triangle.c's argument): every a_i, u_i, v_i, d_i at most
	 * 2^100, so an underflowed product (2^-1075 absolute) is magnified
	 * by at most 2^200 into any bounded value, below FAST_SLACK; nothing
	 * overflows (degree 3: below 2^302).  A NaN in g.in fails the test.
	 */
	if (!(g.in <= 0x1p100) || !(fabs(lo) <= 0x1p100) || !(lo <= hi) ||
	    !(hi == INFINITY || fabs(hi) <= 0x1p100) ||
	    !(fabs(g.N) > g.eN))
		return QUAD_SLOW();
	in = inside_fast(&g);
	if (in < 0)
		return QUAD_SLOW();
	sd = g.N > 0 ? 1 : -1;
	fr = 0;
	if (in) {
		/*
		 * tmin <= t: num - lo N has N's sign; tmax >= t likewise.
		 * x^ = fl(num^ - fl(lo N^)) is within enm + |lo| eN of
		 * num - lo N before its own two roundings, u |lo N^| and
		 * u |x^|/(1 - u); 2.01u of their sum covers both and the
		 * rounding of the bound itself (triangle.c's test).
		 */
		x = g.num - lo * g.N;
		ex = g.enm + fabs(lo) * g.eN + 2.01 * RC_U * (fabs(lo * g.N) +
		    fabs(x));
		if (!(fabs(x) > ex))
			return QUAD_SLOW();
		fr = (x > 0 ? 1 : -1) == sd;
		if (fr && hi < INFINITY) {
			x = hi * g.N - g.num;
			ex = g.enm + fabs(hi) * g.eN + 2.01 * RC_U *
			    (fabs(hi * g.N) + fabs(x));
			if (!(fabs(x) > ex))
				return QUAD_SLOW();
			fr = (x > 0 ? 1 : -1) == sd;
		}
		/* a t beyond DBL_MAX is no hit: as triangle.c's test */
		if (fr && hi == INFINITY && !(fabs(g.num) + g.enm < 0x1p1000 *
		    (fabs(g.N) - g.eN)))
			return QUAD_SLOW();
	}
	if ((need & ~(unsigned)RC_NEED_HIT) == 0 || !in ||
	    (!fr && !(need & RC_NEED_ALL))) {
		rc__head(res, fr, -1, in ? RC_CASE_INSIDE : RC_CASE_OUTSIDE);
		return RC_OK;
	}
	if (!quad_fast_t(ray->o, ray->d, pg, &t, &terr, Nh))
		return QUAD_SLOW();
	rc__head(res, 0, -1, RC_CASE_INSIDE);
	h = rc__new_hit(res);
	h->t = t;
	h->front = fr;
	if (need & RC_NEED_ERR)
		h->t_err = terr;
	if (need & RC_NEED_POINT)
		for (i = 0; i < 3; i++)
			h->point[i] = fma(t, ray->d[i], ray->o[i]);
	if (need & RC_NEED_NORMAL)
		unit_normal(Nh, h->normal);
	if (need & RC_NEED_BARY) {
		/* alpha = -Y/N, beta = X/N: in [0, 1], as the verdict says */
		h->bary[0] = fmin(fmax(-g.Y / g.N, 0), 1);
		h->bary[1] = fmin(fmax(g.X / g.N, 0), 1);
	}
	res->hit = fr;
	res->nearest = fr ? 0 : -1;
	return RC_OK;
}

/* ------------------------------------------------------------------ */
/* Layer 2, the derivation's steps and the textbook method */

/* v with its infinities (a p beyond the double range) as +-DBL_MAX */
static void
sat3(const double *v, double *w)
{
	int i;

	for (i = 0; i < 3; i++)
		w[i] = fmax(fmin(v[i], DBL_MAX), -DBL_MAX);
}

/*
 * a x b for vectors of any size: each scaled by a power of two to near
 * 1 first, so that the products neither overflow into inf - inf = NaN
 * nor underflow to nothing; the result scaled back (an infinity where
 * it is beyond the double range, never a NaN).  An infinite component
 * (q of a p beyond the range) counts as DBL_MAX: such a step has no
 * value of its own to show, and nothing is decided on it.
 */
static void
cross_scaled(const double *a0, const double *b0, double *c)
{
	double a[3], b[3], as[3], bs[3];
	int ka, kb, i;

	sat3(a0, a);
	sat3(b0, b);
	if (rc__zero3(a) || rc__zero3(b)) {
		c[0] = c[1] = c[2] = 0;
		return;
	}
	ka = rc__exp3(a);
	kb = rc__exp3(b);
	for (i = 0; i < 3; i++) {
		as[i] = rc__ldexp(a[i], -ka);
		bs[i] = rc__ldexp(b[i], -kb);
	}
	cross(as, bs, c);
	for (i = 0; i < 3; i++)
		c[i] = rc__ldexp(c[i], ka + kb);
}

/* w.c for w = ns 2^kn / (ns.ns 2^2kn), c of any size: no NaN. */
static double
wdot_scaled(const double *ns, int kn, const double *c0)
{
	double c[3], cs[3];
	int kc, i;

	sat3(c0, c);
	if (rc__zero3(c))
		return 0;
	kc = rc__exp3(c);
	for (i = 0; i < 3; i++)
		cs[i] = rc__ldexp(c[i], -kc);
	return rc__ldexp(dot(ns, cs) / dot(ns, ns), kc - kn);
}

/*
 * The stable method: everything from the exact X, Y, N, num and n; the
 * steps' q, q x v, u x q from the rounded p, scaled (no NaN).
 */
static int
quad_stable(const double *o, const double *d, const rc_parallelogram *pg,
    unsigned need, rc_parallelogram_steps *st,
    int *inside, double *t, double *terr, double *ns, int *kb, int *ovf)
{
	RC_BZ(X, 3); RC_BZ(Y, 3); RC_BZ(N, 3); RC_BZ(num, 3);
	RC_BZ(n0, 2); RC_BZ(n1, 2); RC_BZ(n2, 2);
	RC_BZ(s, 3);
	RC_BZ(m, 4);
	RC_BZ(z, 4);
	rc_bz n[3];
	double err;
	int i, sN, sg[4], kn = INT_MIN, k, neg = 0;

	n[0] = n0;
	n[1] = n1;
	n[2] = n2;
	ex_terms(o, d, pg, &X, &Y, &N, &num, n);
	for (i = 0; i < 3; i++)
		if (rc__bz_sign(&n[i]) != 0 && rc__bz_ilogb(&n[i]) > kn)
			kn = rc__bz_ilogb(&n[i]);
	assert(kn != INT_MIN);	/* not degenerate: the caller checked */
	*kb = kn;
	for (i = 0; i < 3; i++) {
		st->n[i] = rc__bz_to_double(&n[i], &err);
		ns[i] = bz_scaled(&n[i], kn);
	}
	if (need & RC_NEED_STEPS) {
		/* D = n.Q exactly (degree 3), then rounded once */
		rc__bz_set(&s, 0);
		for (i = 0; i < 3; i++) {
			rc__bz_mul_d(&m, &n[i], pg->Q[i]);
			rc__bz_add(&z, &s, &m);
			rc__bz_copy(&s, &z);
		}
		st->D = rc__bz_to_double(&s, &err);
	}
	st->num = rc__bz_to_double(&num, &err);
	st->den = rc__bz_to_double(&N, &err);
	sN = rc__bz_sign(&N);
	*ovf = 0;
	if (sN == 0)
		return 0;
	*ovf = rc__bz_quot(&num, &N, t, terr);
	/* the signs of beta N, (1 - alpha) N, (1 - beta) N, alpha N */
	sg[0] = rc__bz_sign(&X);
	rc__bz_add(&s, &Y, &N);
	sg[1] = rc__bz_sign(&s);
	rc__bz_sub(&s, &N, &X);
	sg[2] = rc__bz_sign(&s);
	sg[3] = -rc__bz_sign(&Y);
	for (i = 0; i < 4; i++)
		neg += sg[i] * sN < 0;
	*inside = neg == 0;
	/* alpha = -Y/N, beta = X/N, both scaled so that N is near 1 */
	k = rc__bz_ilogb(&N);
	{
		double yv = bz_scaled(&Y, k), xv = bz_scaled(&X, k);
		double nv = bz_scaled(&N, k), al = -yv / nv, be = xv / nv;

		st->alpha = isfinite(al) ? al : al > 0 ? DBL_MAX : -DBL_MAX;
		st->beta = isfinite(be) ? be : be > 0 ? DBL_MAX : -DBL_MAX;
		if (*inside) {
			st->alpha = fmin(fmax(st->alpha, 0), 1);
			st->beta = fmin(fmax(st->beta, 0), 1);
		}
	}
	return sN;
}

/* t = num/N >= x exactly (its sign against N's): for quad_front. */
static int
ex_t_vs(const double *o, const double *d, const rc_parallelogram *pg,
    double x, int sN)
{
	RC_BZ(X, 3); RC_BZ(Y, 3); RC_BZ(N, 3); RC_BZ(num, 3);
	RC_BZ(m, 4);
	RC_BZ(z, 4);

	ex_terms(o, d, pg, &X, &Y, &N, &num, NULL);
	rc__bz_mul_d(&m, &N, -x);
	rc__bz_add(&z, &num, &m);
	return rc__bz_sign(&z) * sN;
}

/* tmin <= t <= tmax, for t within err, else exactly. */
static int
quad_front(const double *o, const double *d, const rc_parallelogram *pg,
    int sN, const rc_ray *ray, double t, double err, unsigned *flags)
{
	double hi = rc__hi(ray);
	int ge = rc__ge_bound(t, err, ray->tmin), le = rc__ge_bound(hi, err, t);

	if (ge < 0 || le < 0)
		*flags |= RC_FLAG_REFINED;
	if (ge < 0)
		ge = ex_t_vs(o, d, pg, ray->tmin, sN) >= 0;
	if (ge && le < 0)
		le = ex_t_vs(o, d, pg, hi, sN) <= 0;
	return ge && le;
}

/*
 * Layer 2 and the textbook method: the steps in the order of the
 * derivation, both methods side by side (one function, as triangle_run,
 * so that the two read against each other step by step).
 */
static int
quad_run(const double *o, const double *d, const rc_parallelogram *pg,
    const rc_ray *ray, unsigned need, int method, rc_result *res)
{
	const double *u = pg->u, *v = pg->v, *Q = pg->Q;
	rc_parallelogram_steps st;
	double t = 0, terr = 0, ns[3], unit[3];
	int i, inside = 0, ovf = 0, s, fr = 0, kn = 0;
	rc_hit *h;

	memset(&st, 0, sizeof st);
	if (method == RC_METHOD_STABLE) {
		s = quad_stable(o, d, pg, need, &st, &inside, &t, &terr, ns, &kn,
		    &ovf);
		st.nn = dot(st.n, st.n);
		/* w = n/(n.n) = ns/(ns.ns) 2^-kn from the scaled n = ns 2^kn:
		   no overflow into NaN */
		for (i = 0; i < 3; i++)
			st.w[i] = rc__ldexp(ns[i] / dot(ns, ns), -kn);
	} else {
		/* the book's formulas in double */
		book_plane(o, d, pg, &st);
		memcpy(ns, st.n, sizeof ns);
		s = st.den != 0;
		if (s) {
			t = st.num / st.den;
			if (!isfinite(t)) {
				res->flags |= RC_FLAG_NONFINITE;
				s = 0;
			}
		}
	}
	if (s == 0) {
		res->kase = RC_CASE_PARALLEL;
		if (need & RC_NEED_STEPS)
			res->steps.parallelogram = st;
		return RC_OK;
	}
	st.t = t;
	if (method == RC_METHOD_STABLE) {
		if (!ovf)
			for (i = 0; i < 3; i++)
				st.p[i] = fma(t, d[i], o[i]);
		if ((need & RC_NEED_STEPS) && !ovf) {
			for (i = 0; i < 3; i++)
				st.q[i] = st.p[i] - Q[i];
			cross_scaled(st.q, v, st.qxv);
			cross_scaled(u, st.q, st.uxq);
		}
		if (inside && ovf)
			res->flags |= RC_FLAG_OVERFLOW;
		if (inside && !ovf)
			fr = quad_front(o, d, pg, s, ray, t, terr, &res->flags);
		if ((need & RC_NEED_STEPS) && !ovf) {
			/* the book's own alpha, beta from the rounded p: where
			   they disagree with the exact verdict, say so */
			double a = wdot_scaled(ns, kn, st.qxv),
			    b = wdot_scaled(ns, kn, st.uxq);
			int book = a >= 0 && a <= 1 && b >= 0 && b <= 1;

			if (book != inside)
				res->flags |= RC_FLAG_DISAGREE;
		}
	} else {
		book_point(o, d, pg, t, &st);
		inside = st.alpha >= 0 && st.alpha <= 1 && st.beta >= 0 &&
		    st.beta <= 1;
		fr = t >= ray->tmin && t <= ray->tmax;
	}
	st.inside = inside;
	res->kase = inside ? RC_CASE_INSIDE : RC_CASE_OUTSIDE;
	if (need & RC_NEED_STEPS)
		res->steps.parallelogram = st;
	if (inside && !ovf) {
		h = rc__new_hit(res);
		h->t = t;
		h->front = fr;
		h->t_err = (need & RC_NEED_ERR) && method == RC_METHOD_STABLE ?
		    terr : 0;
		if (need & (RC_NEED_POINT | RC_NEED_STEPS))
			memcpy(h->point, st.p, sizeof h->point);
		if (need & (RC_NEED_NORMAL | RC_NEED_STEPS)) {
			unit_normal(ns, unit);
			memcpy(h->normal, unit, sizeof unit);
		}
		if (need & (RC_NEED_BARY | RC_NEED_STEPS)) {
			h->bary[0] = st.alpha;
			h->bary[1] = st.beta;
		}
	}
	rc__finish_hits(res);
	return RC_OK;
}

/* Everything the fast path leaves: full checks first. */
RC_NOINLINE static int
quad_general(const rc_ray *ray, const rc_parallelogram *pg, unsigned need,
    int method, rc_result *res)
{
	double o[3], d[3];
	struct rc__in in[3] = { { NULL, 3 }, { NULL, 3 }, { NULL, 3 } };
	int st;

	if (res == NULL || ray == NULL || pg == NULL)
		return rc__fail(res, RC_ENULL);
	rc__fail(res, RC_OK);
	in[0].v = pg->Q;
	in[1].v = pg->u;
	in[2].v = pg->v;
	if ((st = rc__ray_in(ray, 1, o, d, in, 3)) != RC_OK)
		return rc__fail(res, st);
	if (degenerate(pg->u, pg->v))
		return rc__fail(res, RC_EDEGENERATE);
	if (!rc_method_ok(RC_PRIM_QUAD, method))
		return rc__fail(res, RC_EMETHOD);
	if (method == RC_METHOD_STABLE && !(need & RC_NEED_STEPS))
		res->flags = RC_FLAG_FALLBACK;
	return quad_run(o, d, pg, ray, need, method, res);
}

/* The FMA copy of this file (RC_FMA_CLONE) defines the function that
   RC_DISPATCH calls, rc__ray_quad_fma, instead. */
#ifdef RC_FMA_CLONE
#define rc_ray_quad rc__ray_quad_fma
#endif

int
rc_ray_quad(const rc_ray *ray, const rc_parallelogram *pg, unsigned need,
    int method, rc_result *res)
{
	RC_DISPATCH(ray_quad, (ray, pg, need, method, res));
	return quad_fast(ray, pg, need, method, res, 0);
}
