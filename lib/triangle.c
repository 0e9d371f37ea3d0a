/*
 * triangle.c: ray-triangle.
 *
 * The notes: intersect the plane N.p = D with N = AB x AC, D = A.N, then
 * the inside-outside test: AB x AP, BC x BP, CA x CP dotted with N all
 * >= 0 (raycalc(1): >= so that edges and vertices count).  Both that test
 * and Moller-Trumbore round P or their edge terms differently in two
 * triangles that share an edge, so a ray through the edge can slip
 * between them (Woop, Benthin and Wald, "Watertight ray/triangle
 * intersection", JCGT 2013).
 *
 * The stable verdict is exact, and so watertight without a shear: with
 * a = A - o, b = B - o, c = C - o the line meets the closed triangle iff
 * the three edge functions (Plucker's side products)
 *   E_A = d.(b x c),  E_B = d.(c x a),  E_C = d.(a x b)
 * have no two strict signs that differ; their sum is d.N, zero exactly
 * when the ray is parallel.  A shared edge has the same exact function,
 * up to sign, in both of its triangles, so no ray passes between them.
 * The lambdas of the hit are E_A, E_B, E_C over d.N, and
 * t = det(a, b, c)/(d.N) = ((A - o).N)/(d.N).
 *
 * Layers, as for the sphere: triangle_fast decides the signs in double
 * with a-priori bounds, and certifies t from compensated products;
 * triangle_dd is the double-double kernel with the notes' steps; bz.h
 * decides every sign they leave open.
 */
#include "internal.h"
#include "numeric.h"
#include "bz.h"
#include "flat.h"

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

/*
 * Component i of (U - W) x (V - W), exactly (degree 2): ex_edge's
 * (P - o) x (Q - o), and the normal AB x AC.  z needs RC_BZ_CAP(2).
 */
static void
ex_cross_i(const double *U, const double *V, const double *W, int i,
    rc_bz *z)
{
	RC_BZ(u0, 1);
	RC_BZ(u1, 1);
	RC_BZ(v0, 1);
	RC_BZ(v1, 1);
	RC_BZ(x, 2);
	RC_BZ(y, 2);
	int j = (i + 1) % 3, k = (i + 2) % 3;

	assert(i >= 0 && i < 3);
	/* u_j v_k - u_k v_j */
	rc__bz_diff(&u0, U[j], W[j]);
	rc__bz_diff(&v0, V[k], W[k]);
	rc__bz_diff(&u1, U[k], W[k]);
	rc__bz_diff(&v1, V[j], W[j]);
	rc__bz_mul(&x, &u0, &v0);
	rc__bz_mul(&y, &u1, &v1);
	rc__bz_sub(z, &x, &y);
}

/* The exact edge function d.((P - o) x (Q - o)), as a bz (degree 3). */
static void
ex_edge(const double *o, const double *d, const double *P, const double *Q,
    rc_bz *e)
{
	RC_BZ(z, 2);
	RC_BZ(w, 3);
	RC_BZ(acc, 3);
	int i;

	rc__bz_set(&acc, 0);
	for (i = 0; i < 3; i++) {
		ex_cross_i(P, Q, o, i, &z);
		rc__bz_mul_d(&w, &z, d[i]);
		rc__bz_add(e, &acc, &w);
		rc__bz_copy(&acc, e);
	}
}

/*
 * (A - o - x d).N with N = (B - A) x (C - A), exactly: num - x den
 * (degree 4), whose sign against den's says t >= x.
 */
static int
ex_plane_vs(const double *o, const double *d, const double *A,
    const double *B, const double *C, double x)
{
	RC_BZ(ni, 2);
	RC_BZ(g, 2);
	RC_BZ(g2, 2);
	RC_BZ(t, 4);
	RC_BZ(acc, 4);
	RC_BZ(acc2, 4);
	int i;

	rc__bz_set(&acc, 0);
	for (i = 0; i < 3; i++) {
		ex_cross_i(B, C, A, i, &ni);
		rc__bz_diff(&g, A[i], o[i]);
		rc__bz_add_prod(&g2, &g, -x, d[i]);
		rc__bz_mul(&t, &g2, &ni);
		rc__bz_add(&acc2, &acc, &t);
		rc__bz_copy(&acc, &acc2);
	}
	return rc__bz_sign(&acc);
}

/* AB x AC = 0 exactly (collinear or coincident vertices)? */
static int
ex_degenerate(const double *A, const double *B, const double *C)
{
	RC_BZ(ni, 2);
	int i;

	for (i = 0; i < 3; i++) {
		ex_cross_i(B, C, A, i, &ni);
		if (rc__bz_sign(&ni) != 0)
			return 0;
	}
	return 1;
}

/*
 * Degenerate?  A component of AB x AC clearly away from zero in double
 * (its two products and three roundings are within 5u of their
 * magnitudes) settles it without the exact test.
 */
static int
degenerate(const double *A, const double *B, const double *C)
{
	double ab[3], ac[3];
	int i, j, k;

	for (i = 0; i < 3; i++) {
		ab[i] = B[i] - A[i];
		ac[i] = C[i] - A[i];
	}
	for (i = 0; i < 3; i++) {
		double x, y;

		j = (i + 1) % 3;
		k = (i + 2) % 3;
		x = ab[j] * ac[k];
		y = ab[k] * ac[j];
		if (isfinite(x) && isfinite(y) && fabs(x - y) > 5 * RC_U *
		    (fabs(x) + fabs(y)) + 0x1p-1000)
			return 0;
	}
	return ex_degenerate(A, B, C);
}

/*
 * The plane exactly: N = (B - A) x (C - A) (degree 2), D = A.N,
 * num = (A - o).N and den = d.N (degree 3), then t = num/den in
 * double-double with exponents of its own (no under- or overflow, as a
 * scaled computation had for a tiny numerator beside a huge normal):
 * within 2^-100 of itself, *terr its bound.  Ns: N scaled by 2^-kN to
 * near 1.  Returns den's sign (0: parallel).
 */
static int
plane_t(const double *o, const double *d, const double *A, const double *B,
    const double *C, double *t, double *terr, double *Nout, double *Ns,
    int *kN, double *Dout, double *numout, double *denout, int *ovf)
{
	RC_BZ(u0, 1); RC_BZ(u1, 1); RC_BZ(v0, 1); RC_BZ(v1, 1);
	RC_BZ(p, 2); RC_BZ(q, 2);
	RC_BZ(N0, 2); RC_BZ(N1, 2); RC_BZ(N2, 2);
	RC_BZ(g, 1);
	RC_BZ(x, 3);
	RC_BZ(y, 3);
	RC_BZ(D, 3);
	RC_BZ(num, 3);
	RC_BZ(den, 3);
	rc_bz N[3];
	double err;
	int i, k = INT_MIN, s;

	N[0] = N0;
	N[1] = N1;
	N[2] = N2;
	rc__bz_set(&D, 0);
	rc__bz_set(&num, 0);
	rc__bz_set(&den, 0);
	for (i = 0; i < 3; i++) {
		int j = (i + 1) % 3, l = (i + 2) % 3;

		rc__bz_diff(&u0, B[j], A[j]);
		rc__bz_diff(&v0, C[l], A[l]);
		rc__bz_diff(&u1, B[l], A[l]);
		rc__bz_diff(&v1, C[j], A[j]);
		rc__bz_mul(&p, &u0, &v0);
		rc__bz_mul(&q, &u1, &v1);
		rc__bz_sub(&N[i], &p, &q);
		if (rc__bz_sign(&N[i]) != 0 && rc__bz_ilogb(&N[i]) > k)
			k = rc__bz_ilogb(&N[i]);
	}
	for (i = 0; i < 3; i++) {
		rc__bz_mul_d(&x, &N[i], A[i]);
		rc__bz_add(&y, &D, &x);
		rc__bz_copy(&D, &y);
		rc__bz_diff(&g, A[i], o[i]);
		rc__bz_mul(&x, &g, &N[i]);
		rc__bz_add(&y, &num, &x);
		rc__bz_copy(&num, &y);
		rc__bz_mul_d(&x, &N[i], d[i]);
		rc__bz_add(&y, &den, &x);
		rc__bz_copy(&den, &y);
	}
	*kN = k == INT_MIN ? 0 : k;
	for (i = 0; i < 3; i++) {
		Nout[i] = rc__bz_to_double(&N[i], &err);
		rc__bz_scale(&p, &N[i], -*kN);
		Ns[i] = rc__bz_to_double(&p, &err);
	}
	*Dout = rc__bz_to_double(&D, &err);
	*numout = rc__bz_to_double(&num, &err);
	*denout = rc__bz_to_double(&den, &err);
	s = rc__bz_sign(&den);
	*ovf = 0;
	if (s == 0)
		return 0;
	*ovf = rc__bz_quot(&num, &den, t, terr);
	return s;
}

/* N/|N| from N = Ns * 2^kN without overflow: the scale cancels. */
static void
unit_normal(const double *Ns, double *unit)
{
	double n[3], len;
	int j, k = rc__exp3(Ns);

	for (j = 0; j < 3; j++)
		n[j] = rc__ldexp(Ns[j], -k);
	len = sqrt(dot(n, n));
	for (j = 0; j < 3; j++)
		unit[j] = n[j] / len;
}

/*
 * The notes' edges, vectors to P, crosses and their dots with N, as the
 * derivation prints them.  The textbook method computes them in plain
 * double (plain), as the notes do and as triangle_tb does without the
 * derivation, wherever tb_plain says nothing can overflow (so the two
 * agree bit for bit).  Elsewhere, and for the other methods'
 * derivations, they are scaled by powers of two so that a product too
 * large or too small for a double becomes an infinity or a zero, never
 * inf - inf = NaN; the signs (the inside test) survive either way.
 */
/*
 * The textbook's plain-double range: every coordinate of A, B, C, o, d
 * and P at most 2^100 in magnitude (their sum is), and N.N >= 2^-1000.
 * Then nothing overflows: the crosses are below 2^203, the dots below
 * 2^406, |n_i| <= sqrt(N.N), and a lambda = dot / N.N is below |e||q| /
 * |N| <= 2^202 / 2^-500.  (What underflows, underflows as in the notes.)
 */
RC_INLINE double
abs3(const double *v)
{
	return fabs(v[0]) + fabs(v[1]) + fabs(v[2]);
}

RC_INLINE int
tb_plain(const double *A, const double *B, const double *C, const double *o,
    const double *d, const double *P, double nn)
{
	double m = ((abs3(A) + abs3(B)) + (abs3(C) + abs3(o))) +
	    (abs3(d) + abs3(P));

	return (m <= 0x1p100) & (nn >= 0x1p-1000);
}

static int
notes_scaled(rc_triangle_steps *st, const double *Ns, int kN, int ke, int kn,
    double *lambda, double *unit)
{
	double e[3], t[3], c[3], n[3], ds[3], nn;
	int i, j, fin = 1;

	for (j = 0; j < 3; j++)
		n[j] = rc__ldexp(Ns[j], -kn);
	kn += kN;
	nn = dot(n, n);
	for (j = 0; j < 3; j++) {
		unit[j] = n[j] / sqrt(nn);
		fin &= fabs(unit[j]) <= DBL_MAX;
	}
	for (i = 0; i < 3; i++) {
		for (j = 0; j < 3; j++) {
			e[j] = rc__ldexp(st->edge[i][j], -ke);
			t[j] = rc__ldexp(st->top[i][j], -ke);
		}
		cross(e, t, c);
		ds[i] = dot(c, n);
		st->dots[i] = rc__ldexp(ds[i], 2 * ke + kn);
		fin &= fabs(st->dots[i]) <= DBL_MAX;
		for (j = 0; j < 3; j++) {
			st->cross[i][j] = rc__ldexp(c[j], 2 * ke);
			fin &= fabs(st->cross[i][j]) <= DBL_MAX;
		}
	}
	/* lambda_A from BC x BP, lambda_B from CA x CP, lambda_C from AB x AP */
	for (i = 0; i < 3; i++) {
		lambda[i] = rc__ldexp(ds[(i + 1) % 3] / nn, 2 * ke - kn);
		fin &= fabs(lambda[i]) <= DBL_MAX;
	}
	return fin;
}

static void
notes_steps(rc_triangle_steps *st, const double *A, const double *B,
    const double *C, const double *Ns, int kN, int plain, double *lambda,
    double *unit)
{
	const double *V[3] = { A, B, C };
	double m[3];
	int i, j;

	for (i = 0; i < 3; i++) {
		const double *P0 = V[i], *P1 = V[(i + 1) % 3];

		for (j = 0; j < 3; j++) {
			st->edge[i][j] = P1[j] - P0[j];
			st->top[i][j] = st->p[j] - P0[j];
		}
	}
	if (plain) {
		(void)notes_scaled(st, Ns, kN, 0, 0, lambda, unit);
		return;
	}
	for (i = 0; i < 3; i++) {
		m[i] = 0;
		for (j = 0; j < 3; j++)
			m[i] = fmax(m[i], fmax(fabs(st->edge[j][i]),
			    fabs(st->top[j][i])));
	}
	/* N = Ns * 2^kN, finite even where N itself overflows */
	(void)notes_scaled(st, Ns, kN, rc__exp3(m), rc__exp3(Ns), lambda,
	    unit);
}

/*
 * Moller and Trumbore (1997).  -1 when det = 0 (parallel), else whether
 * u, v is inside.  ms, when not NULL, gets every value as computed (the
 * derivation); nothing after det when it is 0.
 */
static int
moller_trumbore(const double *o, const double *d, const double *A,
    const double *B, const double *C, double *t, double *uv,
    struct rc_mt_steps *ms)
{
	double e1[3], e2[3], p[3], s[3], q[3], det, inv, u, v;
	int i;

	for (i = 0; i < 3; i++) {
		e1[i] = B[i] - A[i];
		e2[i] = C[i] - A[i];
		s[i] = o[i] - A[i];
	}
	cross(d, e2, p);
	det = dot(e1, p);
	if (ms) {
		memset(ms, 0, sizeof *ms);
		memcpy(ms->e1, e1, sizeof e1);
		memcpy(ms->e2, e2, sizeof e2);
		memcpy(ms->P, p, sizeof p);
		ms->det = det;
	}
	if (det == 0)
		return -1;
	inv = 1 / det;
	u = dot(s, p) * inv;
	cross(s, e1, q);
	v = dot(d, q) * inv;
	*t = dot(e2, q) * inv;
	uv[0] = u;
	uv[1] = v;
	if (ms) {
		ms->inv_det = inv;
		memcpy(ms->T, s, sizeof s);
		ms->u = u;
		memcpy(ms->Q, q, sizeof q);
		ms->v = v;
		ms->t = *t;
	}
	return u >= 0 && v >= 0 && u + v <= 1;
}

/* ------------------------------------------------------------------ */
/* The edge functions in double, with their bounds (layers 1 and 2). */

/*
 * a^ = fl(A - o) etc. are within u of the exact differences; a product
 * of two of them within 3 roundings, their difference 4, times d_i 5,
 * the sum of three 7: E^ is within gamma(7) sum |d_i| (|P_j Q_k| +
 * |P_k Q_j|) of the exact E, below 8u m with m that sum of the computed
 * magnitudes.  The cross product b x c is also kept for
 * det(a, b, c) = a.(b x c), within gamma(8) of its magnitudes: 9u.
 */
struct edges {
	double E[3], e[3];	/* E_A, E_B, E_C and their bounds */
	double den, eden;	/* d.N = E_A + E_B + E_C */
	double num, enm;	/* det(a, b, c) = (A - o).N */
	double mag;		/* sum of every magnitude: range check */
	double in;		/* sum of |a_i|, |b_i|, |c_i|, |d_i| */
};

#define FAST_SLACK 0x1p-800	/* as in sphere.c: underflow, with room */

/* one component of the edge function's cross product P x Q, and its size */
#define EDGE_K(i, j, l) do { \
	double x = P[j] * Q[l], y = P[l] * Q[j]; \
	k[i] = x - y; \
	km[i] = fabs(x) + fabs(y); \
} while (0)

RC_INLINE double
edge_fn(const double *d, const double *P, const double *Q, double *k,
    double *km, double *m)
{
	EDGE_K(0, 1, 2);
	EDGE_K(1, 2, 0);
	EDGE_K(2, 0, 1);
	*m = (fabs(d[0]) * km[0] + fabs(d[1]) * km[1]) + fabs(d[2]) * km[2];
	return (d[0] * k[0] + d[1] * k[1]) + d[2] * k[2];
}

#undef EDGE_K

RC_INLINE void
edges(const double *o, const double *d, const double *A, const double *B,
    const double *C, struct edges *g)
{
	double a[3], b[3], c[3], k[3], km[3], m[3], nm;
	int i;

	RC_UNROLL3
	for (i = 0; i < 3; i++) {
		a[i] = A[i] - o[i];
		b[i] = B[i] - o[i];
		c[i] = C[i] - o[i];
	}
	g->in = ((fabs(a[0]) + fabs(a[1])) + (fabs(a[2]) + fabs(b[0]))) +
	    ((fabs(b[1]) + fabs(b[2])) + (fabs(c[0]) + fabs(c[1]))) +
	    ((fabs(c[2]) + fabs(d[0])) + (fabs(d[1]) + fabs(d[2])));
	g->E[0] = edge_fn(d, b, c, k, km, &m[0]);
	g->num = a[0] * k[0] + a[1] * k[1] + a[2] * k[2];
	nm = fabs(a[0]) * km[0] + fabs(a[1]) * km[1] + fabs(a[2]) * km[2];
	g->E[1] = edge_fn(d, c, a, k, km, &m[1]);
	g->E[2] = edge_fn(d, a, b, k, km, &m[2]);
	g->e[0] = 8 * RC_U * m[0] + FAST_SLACK;
	g->e[1] = 8 * RC_U * m[1] + FAST_SLACK;
	g->e[2] = 8 * RC_U * m[2] + FAST_SLACK;
	g->enm = 9 * RC_U * nm + FAST_SLACK;
	g->den = (g->E[0] + g->E[1]) + g->E[2];
	g->eden = (g->e[0] + g->e[1] + g->e[2]) * (1 + 4 * RC_U) +
	    2.01 * RC_U * (fabs(g->E[0]) + fabs(g->E[1]) + fabs(g->E[2]));
	g->mag = m[0] + m[1] + m[2] + nm;
}

/*
 * The verdict from the edge functions: 1 inside, 0 outside, -1 when a
 * bound leaves it open.  Two strict signs that differ prove outside
 * whatever the third; three of den's sign prove inside.
 */
RC_INLINE int
inside_fast(const struct edges *g)
{
	int p0, n0, p1, n1, p2, n2;

	/* each bound at least FAST_SLACK: a zero is never a strict sign */
	assert(g->e[0] > 0 && g->e[1] > 0 && g->e[2] > 0);
	p0 = g->E[0] > g->e[0];
	n0 = g->E[0] < -g->e[0];
	p1 = g->E[1] > g->e[1];
	n1 = g->E[1] < -g->e[1];
	p2 = g->E[2] > g->e[2];
	n2 = g->E[2] < -g->e[2];
	if ((p0 | p1 | p2) & (n0 | n1 | n2))
		return 0;
	return (p0 | n0) & (p1 | n1) & (p2 | n2) ? 1 : -1;
}

/*
 * The exact verdict, where inside_fast leaves it open (bz.h); an edge
 * function its bound decides keeps that sign when trust says the bounds
 * hold (triangle_fast's range).
 */
static int
inside_exact(const double *o, const double *d, const double *A,
    const double *B, const double *C, const struct edges *g, int trust,
    int *sg)
{
	RC_BZ(e, 3);
	int i, pos = 0, neg = 0;
	const double *V[3] = { A, B, C };

	for (i = 0; i < 3; i++) {
		sg[i] = !trust ? 2 : g->E[i] > g->e[i] ? 1 : g->E[i] < -g->e[i] ?
		    -1 : 2;
		if (sg[i] == 2) {
			ex_edge(o, d, V[(i + 1) % 3], V[(i + 2) % 3], &e);
			sg[i] = rc__bz_sign(&e);
		}
		pos += sg[i] > 0;
		neg += sg[i] < 0;
	}
	return !(pos && neg) && (pos || neg);
}

/* t = num/den >= x (le: <= x) for t within err, else exactly. */
static int
tri_front(const double *o, const double *d, const double *A,
    const double *B, const double *C, int dsgn, const rc_ray *ray,
    double t, double err, unsigned *flags)
{
	double hi = rc__hi(ray);
	int ge = rc__ge_bound(t, err, ray->tmin), le = rc__ge_bound(hi, err, t);

	if (ge < 0 || le < 0)
		*flags |= RC_FLAG_REFINED;
	if (ge < 0)
		ge = ex_plane_vs(o, d, A, B, C, ray->tmin) * dsgn >= 0;
	if (ge && le < 0)
		le = ex_plane_vs(o, d, A, B, C, hi) * dsgn <= 0;
	return ge && le;
}

/* ------------------------------------------------------------------ */
/* The fast path (layer 1). */

/* t certified to 4 ulp (flat.h), with the edges B - A and C - A exact
   (TwoSum).  Fills N (hi) for the normal. */
static int
tri_fast_t(const double *o, const double *d, const double *A,
    const double *B, const double *C, double *tp, double *terr, double *Nh)
{
	double e1h[3], e1l[3], e2h[3], e2l[3];
	int i;

	for (i = 0; i < 3; i++) {
		double z;

		e1h[i] = B[i] - A[i];
		z = e1h[i] - B[i];
		e1l[i] = (B[i] - (e1h[i] - z)) - (A[i] + z);
		e2h[i] = C[i] - A[i];
		z = e2h[i] - C[i];
		e2l[i] = (C[i] - (e2h[i] - z)) - (A[i] + z);
	}
	return rc__flat_t(o, d, A, e1h, e1l, e2h, e2l, FAST_SLACK, tp, terr,
	    Nh);
}

static int triangle_general(const rc_ray *, const rc_triangle *, unsigned,
    int, rc_result *);

/*
 * The fast path's rescue, as sphere.c's sphere_rescue: where the filter
 * turned the input away and its positions (o, A, B, C) or its direction
 * lie far from 1, the call once more on the copy scaled by powers of two
 * (rc__scale_exp: exactly), positions by 2^kp and d by 2^kd, so that t
 * becomes t 2^(kp - kd).  The filter's bounds are relative or absolute
 * only by FAST_SLACK, so a certified verdict of the scaled exercise is
 * the exercise's own, exactly: what makes the triangle watertight (every
 * verdict the exact one) is kept.  t and t_err scale back exactly
 * (rc__unscale), the point is formed from the input as triangle_fast
 * forms it; the normal and the lambdas are ratios, scale-free.  What the
 * scaled call cannot decide, or cannot be scaled, goes to
 * triangle_general as it was given.
 */
#define TRI_SLOW() (scaled ? RC__RESCUE_NO : triangle_rescue(ray, tr, need, \
	method, res))

RC_NOINLINE static int triangle_fast(const rc_ray *, const rc_triangle *,
    unsigned, int, rc_result *, int);

static int
triangle_rescue(const rc_ray *ray, const rc_triangle *tr, unsigned need,
    int method, rc_result *res)
{
	static const struct rc__fields f = { 3,
		{ offsetof(rc_triangle, A), offsetof(rc_triangle, B),
		offsetof(rc_triangle, C) }, { 3, 3, 3 }, { RC__POS, RC__POS,
		RC__POS }, { 0 } };
	rc_ray r2;
	rc_triangle t2;
	int ks, st;

	if (!rc__rescale_in(ray, &r2, tr, &t2, sizeof t2, &f, need, &ks) ||
	    (st = triangle_fast(&r2, &t2, need, method, res, 1)) ==
	    RC__RESCUE_NO || !rc__rescale_out(ray, res, need, ks))
		return triangle_general(ray, tr, need, method, res);
	return st;
}

/*
 * Layer 1, and the entry of every call (see sphere.c's sphere_fast).
 * A certified "inside" implies d.N != 0, so the triangle is not
 * degenerate; "outside" is only trusted with d.N certified nonzero too.
 */
RC_NOINLINE static int
triangle_fast(const rc_ray *ray, const rc_triangle *tr, unsigned need,
    int method, rc_result *res, int scaled)
{
	struct edges g;
	double lo, hi, t, terr, Nh[3], x, ex;
	int in, fr, sd, i;
	rc_hit *h;

	if (res == NULL || ray == NULL || tr == NULL || ray->dim != 3 ||
	    method != RC_METHOD_STABLE || (need & RC_NEED_STEPS))
		return triangle_general(ray, tr, need, method, res);
	lo = ray->tmin;
	hi = ray->tmax;
	edges(ray->o, ray->d, tr->A, tr->B, tr->C, &g);
	/*
	 * Finite and in range: every difference and d at most 2^100, so an
	 * underflowed product (an absolute 2^-1075) is magnified by at most
	 * 2^200 into any bounded value, below FAST_SLACK; x * 0 is NaN for an
	 * infinite x.  And a nonzero d.N.
	 */
	if (!(g.in <= 0x1p100) || !(fabs(lo) <= 0x1p100) || !(lo <= hi) ||
	    !(hi == INFINITY || fabs(hi) <= 0x1p100) ||
	    !(fabs(g.den) > g.eden))
		return TRI_SLOW();
	in = inside_fast(&g);
	if (in < 0)
		return TRI_SLOW();
	sd = g.den > 0 ? 1 : -1;
	fr = 0;
	if (in) {
		/* lo <= t: num - lo den has den's sign; so for hi */
		x = g.num - lo * g.den;
		ex = g.enm + fabs(lo) * g.eden + 2.01 * RC_U * (fabs(lo *
		    g.den) + fabs(x));
		if (!(fabs(x) > ex))
			return TRI_SLOW();
		fr = (x > 0 ? 1 : -1) == sd;
		if (fr && hi < INFINITY) {
			x = hi * g.den - g.num;
			ex = g.enm + fabs(hi) * g.eden + 2.01 * RC_U *
			    (fabs(hi * g.den) + fabs(x));
			if (!(fabs(x) > ex))
				return TRI_SLOW();
			fr = (x > 0 ? 1 : -1) == sd;
		}
		/*
		 * tmax = inf still ends at DBL_MAX (rc__hi): a t beyond the
		 * double range is no hit.  |num| + enm < 2^1000 (|den| -
		 * eden) proves |t| < 2^1000; else the full path decides.
		 */
		if (fr && hi == INFINITY && !(fabs(g.num) + g.enm < 0x1p1000 *
		    (fabs(g.den) - g.eden)))
			return TRI_SLOW();
	}
	if ((need & ~(unsigned)RC_NEED_HIT) == 0 || !in ||
	    (!fr && !(need & RC_NEED_ALL))) {
		rc__head(res, fr, -1, in ? RC_CASE_INSIDE : RC_CASE_OUTSIDE);
		return RC_OK;
	}
	if (!tri_fast_t(ray->o, ray->d, tr->A, tr->B, tr->C, &t, &terr, Nh))
		return TRI_SLOW();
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
	if (need & RC_NEED_BARY)
		for (i = 0; i < 3; i++)
			h->bary[i] = fmax(g.E[i] / g.den, 0);
	res->hit = fr;
	res->nearest = fr ? 0 : -1;
	return RC_OK;
}

/* ------------------------------------------------------------------ */
/* Layer 2 and the other methods. */

/*
 * Moller-Trumbore as it is taught, in plain double: its own det =
 * E1.(d x E2) decides that the ray is parallel (det = 0), u and v that
 * it is outside, and t = (E2.Q)/det where it meets the triangle.  The
 * notes' plane (N.p = D, d.N) is not consulted: in double the two can
 * disagree (det = 2^-54 beside d.N = 0, or det = 0 beside d.N != 0),
 * and the case, the verdict and the derivation must be the method's.
 * N = E1 x E2 is computed only for the normal of a hit and the steps.
 */
static int
triangle_mt(const double *o, const double *d, const rc_triangle *tr,
    const rc_ray *ray, unsigned need, rc_result *res)
{
	rc_triangle_steps st;
	double t = 0, uv[2] = { 0, 0 }, e1[3], e2[3];
	int i, r, fr;
	rc_hit *h;

	memset(&st, 0, sizeof st);
	r = moller_trumbore(o, d, tr->A, tr->B, tr->C, &t, uv,
	    (need & RC_NEED_STEPS) ? &st.mt : NULL);
	if (need & (RC_NEED_NORMAL | RC_NEED_STEPS)) {
		for (i = 0; i < 3; i++) {
			e1[i] = tr->B[i] - tr->A[i];
			e2[i] = tr->C[i] - tr->A[i];
		}
		cross(e1, e2, st.normal);
	}
	res->kase = r < 0 ? RC_CASE_PARALLEL : r ? RC_CASE_INSIDE :
	    RC_CASE_OUTSIDE;
	if (r >= 0) {
		st.t = t;
		for (i = 0; i < 3; i++)
			st.p[i] = o[i] + t * d[i];
		st.bary[0] = 1 - uv[0] - uv[1];
		st.bary[1] = uv[0];
		st.bary[2] = uv[1];
	}
	st.inside = r == 1;
	if (r == 1 && !isfinite(t))
		res->flags |= RC_FLAG_NONFINITE;
	if (need & RC_NEED_STEPS)
		res->steps.triangle = st;
	if (r == 1 && isfinite(t)) {
		fr = t >= ray->tmin && t <= ray->tmax;
		h = rc__new_hit(res);
		h->t = t;
		h->front = fr;
		memcpy(h->point, st.p, sizeof h->point);
		if (need & (RC_NEED_NORMAL | RC_NEED_STEPS))
			unit_normal(st.normal, h->normal);
		memcpy(h->bary, st.bary, sizeof st.bary);
	}
	rc__finish_hits(res);
	return RC_OK;
}

static int
triangle_run(const double *o, const double *d, const rc_triangle *tr,
    const rc_ray *ray, unsigned need, int method, rc_result *res)
{
	const double *A = tr->A, *B = tr->B, *C = tr->C;
	double N[3], D, num, den, t = 0, terr = 0, nb[3], unit[3], Ns[3];
	int i, inside = 0, ovf = 0, s, kN = 0, notes, fr = 0;
	rc_triangle_steps st;
	rc_hit *h;

	if (method == RC_METHOD_MT)
		return triangle_mt(o, d, tr, ray, need, res);
	memset(&st, 0, sizeof st);
	if (method == RC_METHOD_STABLE) {
		s = plane_t(o, d, A, B, C, &t, &terr, N, Ns, &kN, &D, &num, &den,
		    &ovf);
	} else {
		double ab[3], ac[3];

		for (i = 0; i < 3; i++) {
			ab[i] = B[i] - A[i];
			ac[i] = C[i] - A[i];
		}
		cross(ab, ac, N);
		memcpy(Ns, N, sizeof N);
		D = dot(A, N);
		num = D - dot(o, N);
		den = dot(d, N);
		s = den != 0;
		if (s) {
			t = num / den;
			if (!isfinite(t)) {
				res->flags |= RC_FLAG_NONFINITE;
				s = 0;
			}
		}
	}
	memcpy(st.normal, N, sizeof N);
	st.D = D;
	st.num = num;
	st.den = den;
	if (s == 0) {
		res->kase = RC_CASE_PARALLEL;
		if (need & RC_NEED_STEPS)
			res->steps.triangle = st;
		return RC_OK;
	}
	st.t = t;
	for (i = 0; i < 3; i++)
		st.p[i] = fma(t, d[i], o[i]);

	/* The notes' steps: for the derivation, and as the textbook test. */
	notes = (need & (RC_NEED_STEPS | RC_NEED_BARY)) ||
	    method == RC_METHOD_TEXTBOOK;
	if (notes && !ovf)
		notes_steps(&st, A, B, C, Ns, kN, method == RC_METHOD_TEXTBOOK &&
		    tb_plain(A, B, C, o, d, st.p, dot(Ns, Ns)), nb, unit);
	if (method == RC_METHOD_STABLE) {
		struct edges g;
		int sg[3];

		edges(o, d, A, B, C, &g);
		/* the bounds hold only in triangle_fast's range */
		inside = g.in <= 0x1p100 ? inside_fast(&g) : -1;
		if (inside < 0) {
			res->flags |= RC_FLAG_REFINED;
			inside = inside_exact(o, d, A, B, C, &g,
			    g.in <= 0x1p100, sg);
		}
		if (inside && (need & (RC_NEED_BARY | RC_NEED_STEPS))) {
			/* lambda_i = E_i / d.N, from their exact values, all
			   scaled so that d.N is near 1 (no overflow) */
			RC_BZ(e0, 3);
			RC_BZ(e1, 3);
			RC_BZ(e2, 3);
			RC_BZ(sum, 3);
			RC_BZ(tmp, 3);
			rc_bz *e[3] = { &e0, &e1, &e2 };
			const double *V[3] = { A, B, C };
			double ev[3], dv, err;
			int k;

			rc__bz_set(&sum, 0);
			for (i = 0; i < 3; i++) {
				ex_edge(o, d, V[(i + 1) % 3], V[(i + 2) % 3], e[i]);
				rc__bz_add(&tmp, &sum, e[i]);
				rc__bz_copy(&sum, &tmp);
			}
			k = rc__bz_ilogb(&sum);
			for (i = 0; i < 3; i++) {
				rc__bz_scale(e[i], e[i], -k);
				ev[i] = rc__bz_to_double(e[i], &err);
			}
			rc__bz_scale(&sum, &sum, -k);
			dv = rc__bz_to_double(&sum, &err);
			for (i = 0; i < 3; i++) {
				double l = ev[i] / dv;

				st.bary[i] = l > 0 && isfinite(l) ? l : 0;
			}
		} else if (notes)
			memcpy(st.bary, nb, sizeof nb);
		if (inside && ovf)
			res->flags |= RC_FLAG_OVERFLOW;
		if (inside && !ovf)
			fr = tri_front(o, d, A, B, C, s, ray, t, terr,
			    &res->flags);
	} else {
		inside = st.dots[0] >= 0 && st.dots[1] >= 0 && st.dots[2] >= 0;
		memcpy(st.bary, nb, sizeof nb);
		fr = t >= ray->tmin && t <= ray->tmax;
	}
	if (method != RC_METHOD_TEXTBOOK && (need & RC_NEED_STEPS) && !ovf) {
		int sides = st.dots[0] >= 0 && st.dots[1] >= 0 &&
		    st.dots[2] >= 0;

		if (sides != inside)
			res->flags |= RC_FLAG_DISAGREE;
	}
	st.inside = inside;
	res->kase = inside ? RC_CASE_INSIDE : RC_CASE_OUTSIDE;
	if (need & RC_NEED_STEPS)
		res->steps.triangle = st;
	if (inside && !ovf) {
		h = rc__new_hit(res);
		h->t = t;
		h->front = fr;
		h->t_err = (need & RC_NEED_ERR) && method == RC_METHOD_STABLE ?
		    terr : 0;
		if (need & (RC_NEED_POINT | RC_NEED_STEPS))
			memcpy(h->point, st.p, sizeof h->point);
		if (need & (RC_NEED_NORMAL | RC_NEED_STEPS)) {
			if (!notes)
				unit_normal(Ns, unit);
			memcpy(h->normal, unit, sizeof unit);
		}
		if (need & (RC_NEED_BARY | RC_NEED_STEPS))
			memcpy(h->bary, st.bary, sizeof st.bary);
	}
	rc__finish_hits(res);
	return RC_OK;
}

/* Everything the fast path leaves: full checks first. */
RC_NOINLINE static int
triangle_general(const rc_ray *ray, const rc_triangle *tr, unsigned need,
    int method, rc_result *res)
{
	double o[3], d[3];
	struct rc__in in[3] = { { NULL, 3 }, { NULL, 3 }, { NULL, 3 } };
	int st;

	if (res == NULL || ray == NULL || tr == NULL)
		return rc__fail(res, RC_ENULL);
	rc__fail(res, RC_OK);
	in[0].v = tr->A;
	in[1].v = tr->B;
	in[2].v = tr->C;
	if ((st = rc__ray_in(ray, 1, o, d, in, 3)) != RC_OK)
		return rc__fail(res, st);
	if (degenerate(tr->A, tr->B, tr->C))
		return rc__fail(res, RC_EDEGENERATE);
	if (!rc_method_ok(RC_PRIM_TRIANGLE, method))
		return rc__fail(res, RC_EMETHOD);
	if (method == RC_METHOD_STABLE && !(need & RC_NEED_STEPS))
		res->flags = RC_FLAG_FALLBACK;
	return triangle_run(o, d, tr, ray, need, method, res);
}

/*
 * The textbook method's common case from the entry (3D, no derivation):
 * the notes' plane t and their three cross products with N, in plain
 * double.  N certified nonzero (5u of its products, as in degenerate())
 * rules out a degenerate triangle; finite values need finite inputs.
 */
/* (R - Q) x (P - Q) . N, as triangle_run computes it for the textbook */
RC_INLINE double
tb_edge(const double *Q, const double *R, const double *P, const double *N)
{
	double e[3], q[3], c[3];

	e[0] = R[0] - Q[0];
	e[1] = R[1] - Q[1];
	e[2] = R[2] - Q[2];
	q[0] = P[0] - Q[0];
	q[1] = P[1] - Q[1];
	q[2] = P[2] - Q[2];
	cross(e, q, c);
	return dot(c, N);
}

RC_NOINLINE static int
triangle_tb(const rc_ray *ray, const rc_triangle *tr, unsigned need,
    int method, rc_result *res)
{
	const double *o, *d, *A, *B, *C;
	double ab[3], ac[3], N[3], P[3], num, den, t, dots, nn;
	int i, in, fr, nm;
	rc_hit *h;

	if (res == NULL || ray == NULL || tr == NULL || ray->dim != 3 ||
	    (need & RC_NEED_STEPS))
		return triangle_general(ray, tr, need, method, res);
	o = ray->o;
	d = ray->d;
	A = tr->A;
	B = tr->B;
	C = tr->C;
	ab[0] = B[0] - A[0];
	ab[1] = B[1] - A[1];
	ab[2] = B[2] - A[2];
	ac[0] = C[0] - A[0];
	ac[1] = C[1] - A[1];
	ac[2] = C[2] - A[2];
	cross(ab, ac, N);
	/* some N_i certainly nonzero: above its difference's rounding */
	nm = (fabs(N[0]) > 5 * RC_U * (fabs(ab[1] * ac[2]) +
	    fabs(ab[2] * ac[1])) + 0x1p-1000) |
	    (fabs(N[1]) > 5 * RC_U * (fabs(ab[2] * ac[0]) +
	    fabs(ab[0] * ac[2])) + 0x1p-1000) |
	    (fabs(N[2]) > 5 * RC_U * (fabs(ab[0] * ac[1]) +
	    fabs(ab[1] * ac[0])) + 0x1p-1000);
	num = dot(A, N) - dot(o, N);
	den = dot(d, N);
	t = num / den;
	/* as triangle_run has it */
	P[0] = fma(t, d[0], o[0]);
	P[1] = fma(t, d[1], o[1]);
	P[2] = fma(t, d[2], o[2]);
	/*
	 * The full path's plain-double range (tb_plain), where it computes
	 * what this does; it implies finite inputs and a finite num and den
	 * (products below 2^303).  N certainly nonzero (nm), as the full
	 * path's degeneracy test needs.
	 */
	nn = dot(N, N);
	if (!((fabs(t) <= DBL_MAX) & (fabs(ray->tmin) <= DBL_MAX) &
	    (nm > 0) & (den != 0) & (ray->tmin <= ray->tmax)) ||
	    !tb_plain(A, B, C, o, d, P, nn))
		return triangle_general(ray, tr, need, method, res);
	/* the edges AB, BC, CA in turn, up to the first outside */
	dots = tb_edge(A, B, P, N);
	if (dots >= 0)
		dots = tb_edge(B, C, P, N);
	if (dots >= 0)
		dots = tb_edge(C, A, P, N);
	in = dots >= 0;
	if (!(fabs(dots) <= DBL_MAX))
		return triangle_general(ray, tr, need, method, res);
	fr = in && t >= ray->tmin && t <= ray->tmax;
	rc__head(res, fr, fr - 1, in ? RC_CASE_INSIDE : RC_CASE_OUTSIDE);
	if ((need & ~(unsigned)RC_NEED_HIT) == 0 || !in ||
	    (!fr && !(need & RC_NEED_ALL)))
		return RC_OK;
	h = rc__new_hit(res);
	h->t = t;
	h->front = fr;
	if (need & RC_NEED_POINT)
		memcpy(h->point, P, sizeof P);
	if (need & RC_NEED_NORMAL) {
		double len = sqrt(nn);

		for (i = 0; i < 3; i++)
			h->normal[i] = N[i] / len;
	}
	if (need & RC_NEED_BARY) {
		/* the notes' lambdas: the cross products over N.N */
		double l[3];
		const double *V[3] = { A, B, C };

		for (i = 0; i < 3; i++) {
			const double *Q = V[(i + 1) % 3], *R = V[(i + 2) % 3];
			double e[3], q[3], c[3];
			int j;

			for (j = 0; j < 3; j++) {
				e[j] = R[j] - Q[j];
				q[j] = P[j] - Q[j];
			}
			cross(e, q, c);
			l[i] = dot(c, N) / nn;
		}
		memcpy(h->bary, l, sizeof l);
	}
	return RC_OK;
}

/* The FMA copy's name (RC_DISPATCH), declared in the file that calls
   and defines it. */
#if defined(RC_HAVE_FMA_CLONE) || defined(RC_FMA_CLONE)
int rc__ray_triangle_fma(const rc_ray *, const rc_triangle *, unsigned, int,
    rc_result *);
#endif

/* The FMA copy of this file (RC_FMA_CLONE) defines the function that
   RC_DISPATCH calls, rc__ray_triangle_fma, instead. */
#ifdef RC_FMA_CLONE
#define rc_ray_triangle rc__ray_triangle_fma
#endif

int
rc_ray_triangle(const rc_ray *ray, const rc_triangle *tr, unsigned need,
    int method, rc_result *res)
{
	RC_DISPATCH(ray_triangle, (ray, tr, need, method, res));
	if (method == RC_METHOD_TEXTBOOK)
		return triangle_tb(ray, tr, need, method, res);
	return triangle_fast(ray, tr, need, method, res, 0);
}
