/*
 * cylinder.c: ray-cylinder, infinite, or finite with caps or open.
 *
 * For the notes' cylinder x^2 + y^2 = r^2 (axis z through the origin)
 * the quadratic has a = d_x^2 + d_y^2, b = 2 (o_x d_x + o_y d_y) (the
 * notes write 2 (d_x + d_y): raycalc(1), COMMON MISTAKES) and
 * c = o_x^2 + o_y^2 - r^2.  For an axis w through c the same holds for
 * the components across the axis.
 * The stable method uses the cross products with w, which need no unit
 * axis and no division: with f = o - c, D = d x w and F = f x w,
 *   q(t) = |D|^2 t^2 + 2 (D.F) t + |F|^2 - r^2 |w|^2 = 0,
 * whose quarter discriminant is |w|^2 (|D|^2 r^2 - (d.F)^2): the ray hits
 * iff its distance |d.(f x w)|/|d x w| from the axis is at most r.  That
 * form does not cancel like b^2 - 4ac.  a = 0 (d parallel to w) is the
 * parallel case.
 *
 * A finite cylinder is the solid 0 <= (p - c).w <= h |w| of the infinite
 * one: the line meets it where the side's interval [t1, t2] overlaps the
 * slab between the cap planes, t = -f.w/d.w and (h |w| - f.w)/d.w, and
 * its hits are that overlap's ends.  An open one (no caps) is the tube
 * alone: its hits are the side roots whose height lies in the slab, and
 * a cap plane ends only a line that lies in the wall.
 * |w| is irrational in general, so the
 * far cap's exact comparisons are signs of x + y sqrt(|w|^2) (bz.h).
 *
 * Layers, as for the sphere: cyl_fast (a-priori filters, the t of a side
 * root certified by an exact-residual correction; caps left to layer
 * 2), cyl_ex (exact coefficients, roots and cap planes in double-double
 * with exponents of their own, the derivation, every comparison of ends
 * settled by bounds or exactly), and the exact predicates below.
 */
#include "internal.h"
#include "numeric.h"
#include "bz.h"

/* ------------------------------------------------------------------ */
/* Exact predicates (layer 3). */

/*
 * The exact inputs of every predicate, built once: f = o - c, D = d x w,
 * F = f x w, W = w.w, RW = r^2 W, A = |D|^2, dw = d.w, fw = f.w, and h.
 * Storage per degree (bz.h's RC_BZ_CAP).
 */
#define C1 RC_BZ_CAP(1)
#define C2 RC_BZ_CAP(2)
#define C4 RC_BZ_CAP(4)
struct cx {
	const double *o, *d, *c, *w;
	double r, h;
	rc_bz f[3], D[3], F[3], W, RW, A, dw, fw;
	rc_limb sf[3][C1], sD[3][C2], sF[3][C2], sW[C2], sRW[C4], sA[C4];
	rc_limb sdw[C2], sfw[C2];
};

static void
bz_init(rc_bz *z, rc_limb *w, int cap)
{
	z->neg = z->n = z->exp = 0;
	z->cap = cap;
	z->w = w;
}

/* out = a + b, a += b through a temporary, in z's storage class */
static void
acc(rc_bz *a, const rc_bz *b, rc_bz *tmp)
{
	rc__bz_add(tmp, a, b);
	rc__bz_copy(a, tmp);
}

/* out_i = (v x w)_i = v_j w_k - v_k w_j, v of degree < 8 */
static void
ex_cross(const rc_bz *v, const double *w, rc_bz *out)
{
	int i;

	for (i = 0; i < 3; i++) {
		int j = (i + 1) % 3, k = (i + 2) % 3;
		RC_BZ(x, 8);
		RC_BZ(y, 8);

		rc__bz_mul_d(&x, &v[j], w[k]);
		rc__bz_mul_d(&y, &v[k], w[j]);
		rc__bz_sub(&out[i], &x, &y);
	}
}

/* out = a.b, the result of degree <= 16 */
static void
ex_dot(const rc_bz *a, const rc_bz *b, rc_bz *out)
{
	RC_BZ(p, 16);
	RC_BZ(s, 16);
	int i;

	rc__bz_set(out, 0);
	for (i = 0; i < 3; i++) {
		rc__bz_mul(&p, &a[i], &b[i]);
		acc(out, &p, &s);
	}
}

static void
cx_init(struct cx *x, const double *o, const double *d, const double *c,
    const double *w, double r, double h)
{
	RC_BZ(dv0, 1);
	RC_BZ(dv1, 1);
	RC_BZ(dv2, 1);
	RC_BZ(rr, 2);
	RC_BZ(z, 1);
	rc_bz dv[3];
	int i;

	x->o = o;
	x->d = d;
	x->c = c;
	x->w = w;
	x->r = r;
	x->h = h;
	dv[0] = dv0;
	dv[1] = dv1;
	dv[2] = dv2;
	for (i = 0; i < 3; i++) {
		bz_init(&x->f[i], x->sf[i], C1);
		bz_init(&x->D[i], x->sD[i], C2);
		bz_init(&x->F[i], x->sF[i], C2);
		rc__bz_diff(&x->f[i], o[i], c[i]);
		rc__bz_set(&dv[i], d[i]);
	}
	bz_init(&x->W, x->sW, C2);
	bz_init(&x->RW, x->sRW, C4);
	bz_init(&x->A, x->sA, C4);
	bz_init(&x->dw, x->sdw, C2);
	bz_init(&x->fw, x->sfw, C2);
	ex_cross(dv, w, x->D);
	ex_cross(x->f, w, x->F);
	rc__bz_set(&x->W, 0);
	rc__bz_set(&x->dw, 0);
	rc__bz_set(&x->fw, 0);
	for (i = 0; i < 3; i++) {
		RC_BZ(t, 2);

		rc__bz_add_prod(&t, &x->W, w[i], w[i]);
		rc__bz_copy(&x->W, &t);
		rc__bz_add_prod(&t, &x->dw, d[i], w[i]);
		rc__bz_copy(&x->dw, &t);
		{
			RC_BZ(p, 2);

			rc__bz_mul_d(&p, &x->f[i], w[i]);
			acc(&x->fw, &p, &t);
		}
	}
	rc__bz_set(&z, 0);
	rc__bz_add_prod(&rr, &z, r, r);
	rc__bz_mul(&x->RW, &rr, &x->W);
	ex_dot(x->D, x->D, &x->A);
}

/* d x w = 0: the ray runs parallel to the axis */
static int
cx_parallel(const struct cx *x)
{
	return rc__bz_sign(&x->A) == 0;
}

/*
 * Where root i of n (0 the smaller; n = 1 the tangent) lies against a
 * point whose q and q'/2 have the signs qs and vs: sign(t_i - point).
 * q < 0 between the roots; q > 0 outside, left of the vertex when
 * q' < 0; q = 0 at a root, the smaller when q' < 0.
 */
static int
root_vs(int i, int n, int qs, int vs)
{
	if (qs == 0) {
		if (n == 1 || vs == 0)
			return 0;
		return i == 0 ? (vs < 0 ? 0 : -1) : (vs > 0 ? 0 : 1);
	}
	if (qs > 0)
		return vs < 0 ? 1 : -1;
	return i == 0 ? -1 : 1;
}

/* q and q'/2 at the double x (degrees 6 and 5): g = f + x d, G = g x w */
static void
cx_at_x(const struct cx *x, double t, int *qs, int *vs)
{
	RC_BZ(g0, 2); RC_BZ(g1, 2); RC_BZ(g2, 2);
	RC_BZ(G0, 3); RC_BZ(G1, 3); RC_BZ(G2, 3);
	RC_BZ(q, 6);
	RC_BZ(s, 6);
	RC_BZ(v, 5);
	rc_bz g[3], G[3];
	int i;

	g[0] = g0; g[1] = g1; g[2] = g2;
	G[0] = G0; G[1] = G1; G[2] = G2;
	for (i = 0; i < 3; i++)
		rc__bz_add_prod(&g[i], &x->f[i], t, x->d[i]);
	ex_cross(g, x->w, G);
	ex_dot(G, G, &q);
	rc__bz_sub(&s, &q, &x->RW);
	ex_dot(x->D, G, &v);
	*qs = rc__bz_sign(&s);
	*vs = rc__bz_sign(&v);
}

/*
 * q and q'/2 at cap j's plane, t = (j h sqrt(W) - fw)/dw (dw != 0): with
 * G = F dw - fw D (degree 4), dw^2 q(tau) = |G + j h sqrt(W) D|^2 -
 * r^2 W dw^2 and dw q'(tau)/2 = D.G + j h sqrt(W) A: signs of
 * x + y sqrt(W), degree 8 and 7 (6 and 5), compared by squares (16).
 */
static void
cx_at_cap(const struct cx *x, int j, int *qs, int *vs)
{
	RC_BZ(G0, 4); RC_BZ(G1, 4); RC_BZ(G2, 4);
	RC_BZ(G2s, 8);
	RC_BZ(DG, 6);
	RC_BZ(X, 8);
	RC_BZ(Y, 7);
	RC_BZ(t, 8);
	RC_BZ(u, 8);
	RC_BZ(t1, 16);
	RC_BZ(t2, 16);
	rc_bz G[3];
	int i, sdw = rc__bz_sign(&x->dw);

	G[0] = G0; G[1] = G1; G[2] = G2;
	for (i = 0; i < 3; i++) {
		RC_BZ(a, 4);
		RC_BZ(b, 4);

		rc__bz_mul(&a, &x->F[i], &x->dw);
		rc__bz_mul(&b, &x->fw, &x->D[i]);
		rc__bz_sub(&G[i], &a, &b);
	}
	ex_dot(G, G, &G2s);
	ex_dot(x->D, G, &DG);
	/* X = |G|^2 + j h^2 W A - r^2 W dw^2 */
	rc__bz_mul(&t, &x->dw, &x->dw);
	rc__bz_mul(&u, &x->RW, &t);
	rc__bz_sub(&X, &G2s, &u);
	if (j) {
		RC_BZ(hh, 2);
		RC_BZ(z, 1);
		RC_BZ(hw, 4);

		rc__bz_set(&z, 0);
		rc__bz_add_prod(&hh, &z, x->h, x->h);
		rc__bz_mul(&hw, &hh, &x->W);
		rc__bz_mul(&t, &hw, &x->A);
		rc__bz_add(&u, &X, &t);
		rc__bz_copy(&X, &u);
		rc__bz_mul_d(&t, &DG, x->h);
		rc__bz_add(&Y, &t, &t);		/* 2 h D.G */
		*qs = rc__bz_sign_surd(&X, &Y, &x->W, &t1, &t2);
		rc__bz_mul_d(&Y, &x->A, x->h);
		*vs = rc__bz_sign_surd(&DG, &Y, &x->W, &t1, &t2) * sdw;
	} else {
		*qs = rc__bz_sign(&X);
		*vs = rc__bz_sign(&DG) * sdw;
	}
}

/*
 * sign(tau_j - t) for the double t: s(t) = fw + t dw, and tau_0 - t =
 * -s(t)/dw, tau_1 - t = (h sqrt(W) - s(t))/dw.  Degree 3 (6 squared).
 */
static int
cx_cap_vs(const struct cx *x, int j, double t)
{
	RC_BZ(s, 3);
	RC_BZ(ms, 3);
	RC_BZ(hz, 1);
	RC_BZ(t1, 6);
	RC_BZ(t2, 6);
	RC_BZ(p, 3);
	int sdw = rc__bz_sign(&x->dw);

	rc__bz_mul_d(&p, &x->dw, t);
	rc__bz_add(&s, &x->fw, &p);
	if (!j)
		return -rc__bz_sign(&s) * sdw;
	rc__bz_set(&hz, 0);
	rc__bz_sub(&ms, &hz, &s);
	rc__bz_set(&hz, x->h);
	return rc__bz_sign_surd(&ms, &hz, &x->W, &t1, &t2) * sdw;
}

/* d.w = 0: is the whole line inside the slab, 0 <= fw <= h sqrt(W)? */
static int
cx_in_slab(const struct cx *x)
{
	RC_BZ(ms, 2);
	RC_BZ(z, 1);
	RC_BZ(hz, 1);
	RC_BZ(t1, 4);
	RC_BZ(t2, 4);

	if (rc__bz_sign(&x->fw) < 0)
		return 0;
	rc__bz_set(&z, 0);
	rc__bz_sub(&ms, &z, &x->fw);
	rc__bz_set(&hz, x->h);
	return rc__bz_sign_surd(&ms, &hz, &x->W, &t1, &t2) >= 0;
}

/* ------------------------------------------------------------------ */
/* The ends of the solid interval (layers 2 and 3). */

enum { K_ROOT, K_CAP };

/* A candidate end: side root i (of n), or cap plane i, at t within err. */
struct cand {
	int kind, i;
	double t, err;
};

/* The exact context, built the first time a bound does not decide. */
struct lazy {
	struct cx x;
	int ready, n;
	int open;		/* a finite cylinder without caps */
	unsigned *flags;
};

static struct cx *
lazy_cx(struct lazy *lz)
{
	if (!lz->ready) {
		cx_init(&lz->x, lz->x.o, lz->x.d, lz->x.c, lz->x.w, lz->x.r,
		    lz->x.h);
		lz->ready = 1;
	}
	return &lz->x;
}

/* sign(a - b): their bounds, else exactly */
static int
cand_cmp(const struct cand *a, const struct cand *b, struct lazy *lz)
{
	double m = (a->err + b->err) * (1 + 2 * RC_U) + 0x1p-1074;
	struct cx *x;
	int qs, vs;

	if (a->kind == b->kind && a->i == b->i)
		return 0;
	if (a->t - b->t > m)
		return 1;
	if (b->t - a->t > m)
		return -1;
	if (a->kind == K_ROOT && b->kind == K_ROOT)
		return lz->n == 1 ? 0 : a->i - b->i;
	*lz->flags |= RC_FLAG_REFINED;
	x = lazy_cx(lz);
	if (a->kind == K_CAP && b->kind == K_CAP)
		/* tau_1 - tau_0 = h sqrt(W)/dw */
		return (a->i - b->i) * rc__bz_sign(&x->dw);
	if (a->kind == K_ROOT) {
		cx_at_cap(x, b->i, &qs, &vs);
		return root_vs(a->i, lz->n, qs, vs);
	}
	cx_at_cap(x, a->i, &qs, &vs);
	return -root_vs(b->i, lz->n, qs, vs);
}

/* sign(a - t) for a double t */
static int
cand_vs(const struct cand *a, double t, struct lazy *lz)
{
	double m = a->err * (1 + 2 * RC_U) + 0x1p-1074;
	struct cx *x;
	int qs, vs;

	if (a->t - t > m)
		return 1;
	if (t - a->t > m)
		return -1;
	*lz->flags |= RC_FLAG_REFINED;
	x = lazy_cx(lz);
	if (a->kind == K_CAP)
		return cx_cap_vs(x, a->i, t);
	cx_at_x(x, t, &qs, &vs);
	return root_vs(a->i, lz->n, qs, vs);
}

static void cx_surface_normal(const struct cx *x, double *n);

/*
 * One hit at an end, its point and normal as asked.  An end at a cap
 * plane of an open cylinder is a rim point of a line that lies in the
 * wall (the only way such an end is valid): a point of the side, with
 * the wall's normal for every t.
 */
static void
cyl_hit(rc_result *res, const double *o, const double *d, const double *c,
    const double *wu, const struct cand *e, int front, unsigned need,
    struct lazy *lz)
{
	rc_hit *h = rc__new_hit(res);
	int j, part = e->kind == K_CAP && !lz->open ? RC_PART_CAP0 + e->i :
	    RC_PART_SURFACE;

	h->t = e->t;
	h->front = front;
	h->part = part;
	if (need & RC_NEED_ERR)
		h->t_err = e->err;
	if (need & (RC_NEED_POINT | RC_NEED_STEPS))
		for (j = 0; j < 3; j++)
			h->point[j] = fma(e->t, d[j], o[j]);
	if (need & (RC_NEED_NORMAL | RC_NEED_STEPS)) {
		double v[3], vw, len;
		int k, s;

		if (part != RC_PART_SURFACE) {
			for (j = 0; j < 3; j++)
				h->normal[j] = part == RC_PART_CAP0 ? -wu[j] :
				    wu[j];
			return;
		}
		if (e->kind == K_CAP) {
			cx_surface_normal(lazy_cx(lz), h->normal);
			return;
		}
		/*
		 * (p - c) less its part along w, normalized.  Near DBL_MAX
		 * the sum (o - c) + t d and the dot with w can overflow, and
		 * t d itself can lie beyond the double range (the point is
		 * then reported infinite, but its normal is still a unit
		 * vector).  So every term is formed at 2^s, s from the
		 * exponents (|t d_j| < 2^(e(t) + e(d_j)), rc__expo), so that
		 * each is below 2^1016, where the three terms of a sum and of
		 * the dot with the unit w stay finite.  What the scaling
		 * pushes into the subnormals loses at most 2^-1075 against
		 * a largest term above 2^1000, far below the rounding of the
		 * sum.  v is then brought to [1, 2) by a power of two before
		 * it is squared, so that neither huge nor tiny v overflows
		 * or underflows there.
		 */
		s = 0;
		for (j = 0; j < 3; j++) {
			int m = rc__expo(o[j]), mc = rc__expo(c[j]);
			int mt = rc__expo(e->t) + rc__expo(d[j]);

			m = mc > m ? mc : m;
			m = mt > m ? mt : m;
			if (1016 - m < s)
				s = 1016 - m;
		}
		for (j = 0; j < 3; j++)
			v[j] = (rc__ldexp(o[j], s) - rc__ldexp(c[j], s)) + e->t *
			    rc__ldexp(d[j], s);
		vw = v[0] * wu[0] + v[1] * wu[1] + v[2] * wu[2];
		for (j = 0; j < 3; j++)
			v[j] -= vw * wu[j];
		k = rc__exp3(v);
		for (j = 0; j < 3; j++)
			v[j] = rc__ldexp(v[j], -k);
		len = sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
		for (j = 0; j < 3; j++)
			h->normal[j] = len > 0 ? v[j] / len : 0;
	}
}

/*
 * The outward normal of a line that lies in the surface (d x w = 0 and
 * |F|^2 = r^2 W): (p - c) less its part along w is then (o - c) less its
 * part along w for every t, (W f - fw w)/W, nonzero because |F| = r |w|.
 * Its direction W f - fw w exactly, normalized in xe: no cancellation
 * from a large t, no overflow or underflow; each component within an
 * ulp or so.
 */
static void
cx_surface_normal(const struct cx *x, double *n)
{
	RC_BZ(p0, 3); RC_BZ(p1, 3); RC_BZ(p2, 3);
	RC_BZ(len2, 6);
	RC_BZ(sq, 6);
	RC_BZ(s, 6);
	rc_bz p[3];
	xe len;
	double e;
	int i;

	p[0] = p0; p[1] = p1; p[2] = p2;
	rc__bz_set(&len2, 0);
	for (i = 0; i < 3; i++) {
		RC_BZ(a, 3);
		RC_BZ(b, 3);

		rc__bz_mul(&a, &x->f[i], &x->W);
		rc__bz_mul_d(&b, &x->fw, x->w[i]);
		rc__bz_sub(&p[i], &a, &b);
		rc__bz_mul(&sq, &p[i], &p[i]);
		rc__bz_add(&s, &len2, &sq);
		rc__bz_copy(&len2, &s);
	}
	len = rc__xe_sqrt(rc__xe_bz(&len2));
	for (i = 0; i < 3; i++)
		n[i] = rc__xe_to_double(rc__xe_div(rc__xe_bz(&p[i]), len), &e);
}

/*
 * The hits of the line: where it enters and leaves the solid, the
 * smallest and largest valid candidate, each in the ray's interval or not.
 */
static void
cyl_ends(rc_result *res, const struct cand *cd, const int *valid, int nc,
    const double *o, const double *d, const double *c, const double *wu,
    const rc_ray *ray, struct lazy *lz, unsigned need)
{
	int i, lo = -1, hi = -1, k;
	double hmax = rc__hi(ray);

	for (i = 0; i < nc; i++) {
		if (!valid[i])
			continue;
		if (lo < 0 || cand_cmp(&cd[i], &cd[lo], lz) < 0)
			lo = i;
		if (hi < 0 || cand_cmp(&cd[i], &cd[hi], lz) > 0)
			hi = i;
	}
	if (lo < 0)
		return;
	for (k = 0; k < 2; k++) {
		const struct cand *e = &cd[k == 0 ? lo : hi];
		int fr;

		if (k == 1 && cand_cmp(&cd[hi], &cd[lo], lz) == 0)
			break;
		fr = cand_vs(e, ray->tmin, lz) >= 0 && cand_vs(e, hmax, lz) <= 0;
		cyl_hit(res, o, d, c, wu, e, fr, need, lz);
	}
}

/* ------------------------------------------------------------------ */
/* The exact-input kernel (layer 2). */

/* v as xe from a bz; the nearest double of a/b for bz a, b */
static double
xe_q(xe a, xe b)
{
	double e;

	return rc__xe_to_double(rc__xe_div(a, b), &e);
}

static double
bz_q(const rc_bz *a, const rc_bz *b)
{
	return rc__bz_sign(a) == 0 ? 0 : xe_q(rc__xe_bz(a), rc__xe_bz(b));
}

/*
 * The cap planes' t from exact inputs: tau_0 = -fw/dw, and tau_1 =
 * (h sqrt(W) - fw)/dw, whose numerator would cancel near the far cap:
 * with fw > 0 it is taken as (h^2 W - fw^2)/(h sqrt(W) + fw), the first
 * exact and the second a sum of positives.
 */
static xe
cap_t(const struct cx *x, int j)
{
	xe fw = rc__xe_bz(&x->fw), dw = rc__xe_bz(&x->dw), num;

	if (j == 0)
		return rc__xe_div(rc__xe_neg(fw), dw);
	{
		xe hw = rc__xe_mul(rc__xe_d(x->h), rc__xe_sqrt(rc__xe_bz(&x->W)));

		if (rc__bz_sign(&x->fw) > 0) {
			RC_BZ(hh, 2);
			RC_BZ(z, 1);
			RC_BZ(hw2, 4);
			RC_BZ(f2, 4);
			RC_BZ(df, 4);

			rc__bz_set(&z, 0);
			rc__bz_add_prod(&hh, &z, x->h, x->h);
			rc__bz_mul(&hw2, &hh, &x->W);
			rc__bz_mul(&f2, &x->fw, &x->fw);
			rc__bz_sub(&df, &hw2, &f2);
			num = rc__xe_div(rc__xe_bz(&df), rc__xe_add(hw, fw));
		} else
			num = rc__xe_add(hw, rc__xe_neg(fw));
	}
	return rc__xe_div(num, dw);
}

/* the derivation's values across and along the axis (bz.h, rounded) */
static void
cyl_steps(const struct cx *x, const rc_bz *B, const rc_bz *C,
    const rc_bz *core, const struct cand *cd, const int *valid, int n,
    int nc, int parallel, int sgn, rc_cylinder_steps *st)
{
	rc_quad_steps *q = &st->q;
	xe W = rc__xe_bz(&x->W), sW = rc__xe_sqrt(W);
	RC_BZ(p, 8);
	RC_BZ(t, 4);
	RC_BZ(u, 4);
	int i, j;

	memset(st, 0, sizeof *st);
	/* f less its part along w: (f W - fw w)/W */
	for (i = 0; i < 3; i++) {
		rc__bz_mul(&t, &x->f[i], &x->W);
		rc__bz_mul_d(&u, &x->fw, x->w[i]);
		rc__bz_sub(&p, &t, &u);
		q->f[i] = bz_q(&p, &x->W);
		st->w[i] = xe_q(rc__xe_d(x->w[i]), sW);
	}
	if (!parallel) {
		q->a = bz_q(&x->A, &x->W);
		q->b = 2 * bz_q(B, &x->W);
		q->c = bz_q(C, &x->W);
		rc__bz_mul(&p, B, B);
		q->b2 = 4 * xe_q(rc__xe_bz(&p), rc__xe_mul(W, W));
		rc__bz_mul(&p, &x->A, C);
		q->ac4 = 4 * xe_q(rc__xe_bz(&p), rc__xe_mul(W, W));
		q->disc = sgn == 0 ? 0 : 4 * bz_q(core, &x->W);
		q->disc_err = 0;
	} else
		/* a = b = 0 exactly, and the quadratic is c' = 0: c' says
		   whether the line runs in, on or off the surface */
		q->c = bz_q(C, &x->W);
	st->dw = xe_q(rc__xe_bz(&x->dw), sW);
	st->fw = xe_q(rc__xe_bz(&x->fw), sW);
	st->finite = x->h > 0;
	st->h = x->h;
	for (i = 0; i < nc; i++) {
		const struct cand *e = &cd[i];
		RC_BZ(s, 3);
		RC_BZ(g0, 2); RC_BZ(g1, 2); RC_BZ(g2, 2);
		RC_BZ(G0, 3); RC_BZ(G1, 3); RC_BZ(G2, 3);
		RC_BZ(G2s, 6);
		rc_bz g[3], G[3];

		if (e->kind == K_ROOT) {
			/* height (fw + t dw)/sqrt(W) */
			rc__bz_mul_d(&t, &x->dw, e->t);
			rc__bz_add(&s, &x->fw, &t);
			q->t[e->i] = e->t;
			st->s[e->i] = rc__bz_sign(&s) == 0 ? 0 :
			    xe_q(rc__xe_bz(&s), sW);
			st->side_ok[e->i] = valid[i];
			continue;
		}
		/* distance^2 from the axis at the cap point, |G|^2 / W */
		g[0] = g0; g[1] = g1; g[2] = g2;
		G[0] = G0; G[1] = G1; G[2] = G2;
		for (j = 0; j < 3; j++)
			rc__bz_add_prod(&g[j], &x->f[j], e->t, x->d[j]);
		ex_cross(g, x->w, G);
		ex_dot(G, G, &G2s);
		(void)n;
		st->t_cap[e->i] = e->t;
		st->rho2[e->i] = bz_q(&G2s, &x->W);
		st->cap_ok[e->i] = valid[i];
	}
}

/*
 * Everything the fast path leaves, and the derivation: the coefficients
 * of the side quadratic exactly (A = |D|^2, B = D.F, C = |F|^2 - r^2 W,
 * the quarter discriminant W (A r^2 - (d.F)^2)), its roots in
 * double-double with exponents of their own (rc__xe_quad), the cap
 * planes likewise; then the solid's ends compared by bounds or exactly.
 */
static void
cyl_ex(const double *o, const double *d, const double *c, const double *w,
    double r, double h, int open, const rc_ray *ray, unsigned need,
    rc_result *res)
{
	struct lazy lz;
	struct cx *x;
	struct cand cd[4];
	double wu[3], err;
	xe t[2];
	int i, n = 0, nc = 0, sgn = -1, csgn = 1, parallel, finite = h > 0;
	int dsg = 0, valid[4];
	RC_BZ(B, 4);
	RC_BZ(C, 4);
	RC_BZ(core, 6);
	RC_BZ(Wcore, 8);
	RC_BZ(tmp, 6);

	lz.x.o = o;
	lz.x.d = d;
	lz.x.c = c;
	lz.x.w = w;
	lz.x.r = r;
	lz.x.h = h;
	lz.ready = 0;
	lz.open = open && finite;
	lz.flags = &res->flags;
	x = lazy_cx(&lz);
	ex_dot(x->D, x->F, &B);
	ex_dot(x->F, x->F, &tmp);
	rc__bz_sub(&C, &tmp, &x->RW);
	parallel = cx_parallel(x);
	{
		int k = rc__exp3(w);

		for (i = 0; i < 3; i++)
			wu[i] = rc__ldexp(w[i], -k);
		err = sqrt(wu[0] * wu[0] + wu[1] * wu[1] + wu[2] * wu[2]);
		for (i = 0; i < 3; i++)
			wu[i] /= err;
	}
	if (finite)
		dsg = rc__bz_sign(&x->dw);
	if (parallel) {
		res->kase = RC_CASE_PARALLEL;
		csgn = rc__bz_sign(&C);
	} else {
		/* core = A r^2 - (d.F)^2: the case; W core the discriminant */
		RC_BZ(dF, 3);
		RC_BZ(rr, 2);
		RC_BZ(z, 1);
		RC_BZ(a, 6);
		RC_BZ(pp, 6);

		rc__bz_set(&dF, 0);
		for (i = 0; i < 3; i++) {
			RC_BZ(m, 3);

			rc__bz_mul_d(&m, &x->F[i], d[i]);
			rc__bz_add(&tmp, &dF, &m);
			rc__bz_copy(&dF, &tmp);
		}
		rc__bz_set(&z, 0);
		rc__bz_add_prod(&rr, &z, r, r);
		rc__bz_mul(&a, &x->A, &rr);
		rc__bz_mul(&pp, &dF, &dF);
		rc__bz_sub(&core, &a, &pp);
		sgn = rc__bz_sign(&core);
		res->kase = sgn > 0 ? RC_CASE_TWO : sgn == 0 ? RC_CASE_ONE :
		    RC_CASE_NONE;
		if (sgn >= 0) {
			rc__bz_mul(&Wcore, &core, &x->W);
			n = rc__xe_quad(&x->A, &B, &C, &Wcore, t);
		}
	}
	lz.n = n;
	for (i = 0; i < n; i++) {
		cd[nc].kind = K_ROOT;
		cd[nc].i = i;
		cd[nc].t = rc__xe_to_double(t[i], &cd[nc].err);
		if (!isfinite(cd[nc].t)) {
			res->flags |= RC_FLAG_OVERFLOW;
			cd[nc].t = t[i].m.hi > 0 ? DBL_MAX : -DBL_MAX;
			cd[nc].err = INFINITY;
		}
		nc++;
	}
	if (finite && dsg != 0)
		for (i = 0; i < 2; i++) {
			xe tc = cap_t(x, i);

			cd[nc].kind = K_CAP;
			cd[nc].i = i;
			cd[nc].t = rc__xe_to_double(tc, &cd[nc].err);
			if (!isfinite(cd[nc].t)) {
				res->flags |= RC_FLAG_OVERFLOW;
				cd[nc].t = tc.m.hi > 0 ? DBL_MAX : -DBL_MAX;
				cd[nc].err = INFINITY;
			}
			nc++;
		}
	/*
	 * A t that rounds to +-DBL_MAX may lie beyond it: then it is beyond
	 * the double range, as one that rounds to an infinity (decided
	 * exactly, as every comparison of an end).
	 */
	for (i = 0; i < nc; i++)
		if (fabs(cd[i].t) == DBL_MAX && !isinf(cd[i].err) &&
		    cand_vs(&cd[i], cd[i].t, &lz) * (cd[i].t > 0 ? 1 : -1) > 0) {
			res->flags |= RC_FLAG_OVERFLOW;
			cd[i].err = INFINITY;
		}
	/* which candidates bound the solid: exact comparisons where needed */
	for (i = 0; i < nc; i++) {
		const struct cand *e = &cd[i];

		valid[i] = 1;
		if (e->kind == K_ROOT && finite) {
			if (dsg == 0)
				valid[i] = cx_in_slab(x);
			else
				valid[i] = cand_cmp(e, &cd[n + (dsg > 0 ? 0 : 1)],
				    &lz) >= 0 && cand_cmp(e, &cd[n + (dsg > 0 ?
				    1 : 0)], &lz) <= 0;
		} else if (e->kind == K_CAP && lz.open)
			/* no cap: a cap plane ends only a line in the wall */
			valid[i] = parallel && csgn == 0;
		else if (e->kind == K_CAP)
			valid[i] = parallel ? csgn <= 0 : n > 0 &&
			    cand_cmp(e, &cd[0], &lz) >= 0 &&
			    cand_cmp(e, &cd[n - 1], &lz) <= 0;
		/* an end beyond the double range is no hit */
		if (isinf(e->err))
			valid[i] = 0;
	}
	if (need & RC_NEED_STEPS) {
		cyl_steps(x, &B, &C, &core, cd, valid, n, nc, parallel, sgn,
		    &res->steps.cylinder);
		/* no cap is hit: a rim point of a line in the wall is a
		   point of the side */
		if (lz.open) {
			res->steps.cylinder.open = 1;
			res->steps.cylinder.cap_ok[0] = 0;
			res->steps.cylinder.cap_ok[1] = 0;
		}
	}
	if (parallel && !finite && csgn == 0) {
		/* The ray lies on the surface: every t is a hit, the first of
		   the interval is reported. */
		rc_hit *hh = rc__new_hit(res);
		int j;

		hh->t = ray->tmin;
		hh->front = 1;
		if (need & (RC_NEED_POINT | RC_NEED_STEPS))
			for (j = 0; j < 3; j++)
				hh->point[j] = fma(ray->tmin, d[j], o[j]);
		if (need & (RC_NEED_NORMAL | RC_NEED_STEPS))
			cx_surface_normal(x, hh->normal);
	} else
		cyl_ends(res, cd, valid, nc, o, d, c, wu, ray, &lz, need);
	rc__finish_hits(res);
}

/* ------------------------------------------------------------------ */

static int
cyl_naive(const double *o, const double *d, const double *c, const double *w,
    double r, double h, int open, const rc_ray *ray, unsigned need,
    int method, rc_result *res)
{
	double wu[3], len, f[3], dp[3], fp[3], dw, fw, a, b, cc, disc, t[2];
	double ct[4];
	int i, n, nc = 0, cpart[4], finite = h > 0, lo, hi;
	rc_cylinder_steps *st = &res->steps.cylinder;

	len = sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]);
	for (i = 0; i < 3; i++) {
		wu[i] = w[i] / len;
		f[i] = o[i] - c[i];
	}
	dw = d[0] * wu[0] + d[1] * wu[1] + d[2] * wu[2];
	fw = f[0] * wu[0] + f[1] * wu[1] + f[2] * wu[2];
	for (i = 0; i < 3; i++) {
		dp[i] = d[i] - dw * wu[i];
		fp[i] = f[i] - fw * wu[i];
	}
	a = dp[0] * dp[0] + dp[1] * dp[1] + dp[2] * dp[2];
	b = 2 * (dp[0] * fp[0] + dp[1] * fp[1] + dp[2] * fp[2]);
	cc = fp[0] * fp[0] + fp[1] * fp[1] + fp[2] * fp[2] - r * r;
	disc = b * b - 4 * a * cc;
	if (need & RC_NEED_STEPS) {
		memset(st, 0, sizeof *st);
		memcpy(st->q.f, fp, sizeof fp);
		st->q.a = a;
		st->q.b = b;
		st->q.c = cc;
		st->q.b2 = b * b;
		st->q.ac4 = 4 * a * cc;
		st->q.disc = disc;
		memcpy(st->w, wu, sizeof wu);
		st->dw = dw;
		st->fw = fw;
		st->finite = finite;
		st->open = open && finite;
		st->h = h;
	}
	if (a == 0) {
		res->kase = RC_CASE_PARALLEL;
		n = 0;
	} else {
		n = rc__quad_naive(a, b, cc, disc, method == RC_METHOD_QROOTS, t);
		if ((need & RC_NEED_STEPS) && method == RC_METHOD_QROOTS)
			rc__quad_q(a, b, cc, disc, &st->q);
		if (n < 0) {
			res->flags |= RC_FLAG_NONFINITE;
			n = 0;
		}
		res->kase = n == 2 ? RC_CASE_TWO : n == 1 ? RC_CASE_ONE :
		    RC_CASE_NONE;
	}
	for (i = 0; i < n; i++) {
		double s = fw + t[i] * dw;
		int ok = !finite || (s >= 0 && s <= h);

		if (need & RC_NEED_STEPS) {
			st->q.t[i] = t[i];
			st->s[i] = s;
			st->side_ok[i] = ok;
		}
		if (ok) {
			ct[nc] = t[i];
			cpart[nc++] = RC_PART_SURFACE;
		}
	}
	if (finite && dw != 0)
		for (i = 0; i < 2; i++) {
			double tc = ((i == 0 ? 0 : h) - fw) / dw, g = 0;
			int j;

			for (j = 0; j < 3; j++)
				g += (fp[j] + tc * dp[j]) * (fp[j] + tc * dp[j]);
			if (need & RC_NEED_STEPS) {
				st->t_cap[i] = tc;
				st->rho2[i] = g;
				st->cap_ok[i] = !open && g <= r * r &&
				    isfinite(tc);
			}
			/* open: the rims end only a line in the wall */
			if (open && a == 0 && cc == 0 && isfinite(tc)) {
				ct[nc] = tc;
				cpart[nc++] = RC_PART_SURFACE;
			} else if (!open && g <= r * r && isfinite(tc)) {
				ct[nc] = tc;
				cpart[nc++] = RC_PART_CAP0 + i;
			}
		}
	if (a == 0 && !finite && cc == 0) {
		ct[nc] = ray->tmin;
		cpart[nc++] = RC_PART_SURFACE;
	}
	if (nc == 0)
		return RC_OK;
	lo = hi = 0;
	for (i = 1; i < nc; i++) {
		if (ct[i] < ct[lo])
			lo = i;
		if (ct[i] > ct[hi])
			hi = i;
	}
	for (i = 0; i < 2; i++) {
		int k = i == 0 ? lo : hi, j;
		rc_hit *hh;

		if (i == 1 && (ct[hi] == ct[lo] || (!finite && nc < 2)))
			break;
		hh = rc__new_hit(res);
		hh->t = ct[k];
		hh->front = ct[k] >= ray->tmin && ct[k] <= ray->tmax;
		hh->part = cpart[k];
		if (need & (RC_NEED_POINT | RC_NEED_STEPS))
			for (j = 0; j < 3; j++)
				hh->point[j] = o[j] + ct[k] * d[j];
		if (need & (RC_NEED_NORMAL | RC_NEED_STEPS)) {
			double v[3];

			if (cpart[k] != RC_PART_SURFACE) {
				for (j = 0; j < 3; j++)
					hh->normal[j] = cpart[k] == RC_PART_CAP0 ?
					    -wu[j] : wu[j];
				continue;
			}
			/* (p - c) less its part along the axis over r, the
			   notes' normal (as the sphere's (p - c)/r): fp + t dp,
			   the projection of f + t d; for a ray in the surface
			   (a = 0) fp itself, for every t, where the sum would
			   lose it to rounding at a large t */
			if (a == 0)
				memcpy(v, fp, sizeof v);
			else
				for (j = 0; j < 3; j++)
					v[j] = fp[j] + ct[k] * dp[j];
			for (j = 0; j < 3; j++)
				hh->normal[j] = v[j] / r;
		}
	}
	rc__finish_hits(res);
	return RC_OK;
}

/* ------------------------------------------------------------------ */

static int cyl_fast(const rc_ray *, const rc_cylinder *, unsigned, int,
    rc_result *, int);

/*
 * The fast path's rescue (sphere.c's sphere_rescue): the call once more
 * on a copy scaled by powers of two, exactly: o, c, r and h by 2^kp, d
 * by 2^kd, the axis to [1, 2) by its own (only its direction counts: h
 * is measured along the unit axis).  The scaled call's certified
 * answers are the exercise's own, t and t_err scaled back exactly
 * (rc__rescale_out); else cyl_general on the input.
 */
#define CYL_SLOW() (scaled ? RC__RESCUE_NO : cyl_rescue(ray, cy, need, \
	method, res))

static int cyl_general(const rc_ray *, const rc_cylinder *, unsigned, int,
    rc_result *);

static int
cyl_rescue(const rc_ray *ray, const rc_cylinder *cy, unsigned need,
    int method, rc_result *res)
{
	static const struct rc__fields f = { 4,
		{ offsetof(rc_cylinder, c), offsetof(rc_cylinder, axis),
		offsetof(rc_cylinder, r), offsetof(rc_cylinder, h) },
		{ 3, 3, 1, 1 }, { RC__POS, RC__FREE, RC__POS, RC__POS },
		{ 0 } };
	rc_ray r2;
	rc_cylinder c2;
	int ks, st;

	if (!rc__rescale_in(ray, &r2, cy, &c2, sizeof c2, &f, need, &ks) ||
	    (st = cyl_fast(&r2, &c2, need, method, res, 1)) ==
	    RC__RESCUE_NO || !rc__rescale_out(ray, res, need, ks))
		return cyl_general(ray, cy, need, method, res);
	return st;
}

/* Everything the fast path leaves: full checks first. */
RC_NOINLINE static int
cyl_general(const rc_ray *ray, const rc_cylinder *cy, unsigned need,
    int method, rc_result *res)
{
	double o[3], d[3];
	struct rc__in in[4] = { { NULL, 3 }, { NULL, 3 }, { NULL, 1 }, { NULL, 1 } };
	int st;

	if (res == NULL || ray == NULL || cy == NULL)
		return rc__fail(res, RC_ENULL);
	rc__fail(res, RC_OK);
	in[0].v = cy->c;
	in[1].v = cy->axis;
	in[2].v = &cy->r;
	in[3].v = &cy->h;
	if ((st = rc__ray_in(ray, 1, o, d, in, 4)) != RC_OK)
		return rc__fail(res, st);
	if (rc__zero3(cy->axis))
		return rc__fail(res, RC_EAXIS);
	if (!(cy->r > 0))
		return rc__fail(res, RC_ERADIUS);
	if (cy->h < 0)
		return rc__fail(res, RC_EHEIGHT);
	if (!rc_method_ok(RC_PRIM_CYLINDER, method))
		return rc__fail(res, RC_EMETHOD);
	if (method != RC_METHOD_STABLE)
		return cyl_naive(o, d, cy->c, cy->axis, cy->r, cy->h,
		    cy->open != 0, ray, need, method, res);
	if (!(need & RC_NEED_STEPS))
		res->flags = RC_FLAG_FALLBACK;
	cyl_ex(o, d, cy->c, cy->axis, cy->r, cy->h, cy->open != 0, ray, need,
	    res);
	return RC_OK;
}

#ifndef RC_FMA_CLONE	/* the base copy's entry runs it */
/*
 * The textbook method's common case from the entry (3D, infinite, no
 * derivation): cyl_naive's projection across the unit axis and the
 * notes' roots in plain double, the checks folded in.  Anything else
 * returns RC__RESCUE_NO, and cyl_tb_entry goes on to cyl_general.
 */
RC_INLINE int
cyl_tb(const rc_ray *ray, const rc_cylinder *cy, unsigned need,
    rc_result *res)
{
	const double *o, *d, *c, *w;
	double wu[3], len, f[3], dp[3], fp[3], dw, fw, a, b, cc, disc, t, r;
	double lo, hi;
	int i, k;
	rc_hit *h;

	if (res == NULL || ray == NULL || cy == NULL ||
	    ((unsigned)(ray->dim ^ 3) | (need & RC_NEED_STEPS)) || cy->h != 0)
		return RC__RESCUE_NO;
	o = ray->o;
	d = ray->d;
	c = cy->c;
	w = cy->axis;
	r = cy->r;
	lo = ray->tmin;
	hi = ray->tmax;
	len = sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]);
	RC_UNROLL3
	for (i = 0; i < 3; i++) {
		wu[i] = w[i] / len;
		f[i] = o[i] - c[i];
	}
	dw = d[0] * wu[0] + d[1] * wu[1] + d[2] * wu[2];
	fw = f[0] * wu[0] + f[1] * wu[1] + f[2] * wu[2];
	RC_UNROLL3
	for (i = 0; i < 3; i++) {
		dp[i] = d[i] - dw * wu[i];
		fp[i] = f[i] - fw * wu[i];
	}
	a = dp[0] * dp[0] + dp[1] * dp[1] + dp[2] * dp[2];
	b = 2 * (dp[0] * fp[0] + dp[1] * fp[1] + dp[2] * fp[2]);
	cc = fp[0] * fp[0] + fp[1] * fp[1] + fp[2] * fp[2] - r * r;
	disc = b * b - 4 * a * cc;
	/*
	 * One test for the checks, as in sphere_tb: a finite discriminant
	 * needs finite a, b and c' (an infinity or NaN among the inputs, or
	 * w = 0, makes it infinite or NaN); a >= 2^-400 keeps both roots
	 * finite (|b| and sqrt(disc) below 2^513) and excludes a ray along
	 * the axis; a finite len keeps the unit axis what it is.
	 */
	if (!((fabs(disc) <= DBL_MAX) & (a >= 0x1p-400) & (len <= DBL_MAX) &
	    (r > 0) & (fabs(lo) <= DBL_MAX) & (lo <= hi)))
		return RC__RESCUE_NO;
	rc__tb_roots(a, b, disc, lo, hi, need, res);
	if (need & (RC_NEED_POINT | RC_NEED_NORMAL))
		for (h = res->hits; h < res->hits + res->nhits; h++) {
			t = h->t;
			if (need & RC_NEED_POINT)
				for (k = 0; k < 3; k++)
					h->point[k] = o[k] + t * d[k];
			if (need & RC_NEED_NORMAL)
				/* (p - c) across the axis, fp + t dp, over r:
				   the notes' normal (as cyl_naive) */
				for (k = 0; k < 3; k++)
					h->normal[k] = (fp[k] + t * dp[k]) / r;
		}
	return RC_OK;
}
#endif

/* The FMA copy's name (RC_DISPATCH), declared in the file that calls
   and defines it. */
#if defined(RC_HAVE_FMA_CLONE) || defined(RC_FMA_CLONE)
int rc__ray_cylinder_fma(const rc_ray *, const rc_cylinder *, unsigned, int,
    rc_result *);
#endif

/* The FMA copy of this file (RC_FMA_CLONE) defines the function that
   RC_DISPATCH calls, rc__ray_cylinder_fma, instead. */
#ifdef RC_FMA_CLONE
#define rc_ray_cylinder rc__ray_cylinder_fma
#else
/* The textbook's calls from the base copy's entry (as sphere_tb_entry). */
RC_NOINLINE static int
cyl_tb_entry(const rc_ray *ray, const rc_cylinder *cy, unsigned need,
    int method, rc_result *res)
{
	int st = cyl_tb(ray, cy, need, res);

	if (st != RC__RESCUE_NO)
		return st;
	RC_DISPATCH(ray_cylinder, (ray, cy, need, method, res));
	return cyl_general(ray, cy, need, method, res);
}
#endif

int
rc_ray_cylinder(const rc_ray *ray, const rc_cylinder *cy, unsigned need,
    int method, rc_result *res)
{
#ifndef RC_FMA_CLONE
	if (method == RC_METHOD_TEXTBOOK)
		return cyl_tb_entry(ray, cy, need, method, res);
#endif
	RC_DISPATCH(ray_cylinder, (ray, cy, need, method, res));
	if (method == RC_METHOD_TEXTBOOK)
		return cyl_general(ray, cy, need, method, res);
	return cyl_fast(ray, cy, need, method, res, 0);
}

/* ------------------------------------------------------------------ */
/* The fast path (layer 1). */

#define FAST_SLACK 0x1p-600	/* as in sphere.c: underflow (here up to
				   2^400 times 2^-1075 times 2^6 terms) */

/*
 * The side quadratic's root tt certified and corrected, as sphere.c's
 * certify does for the sphere: the roots are tt + delta with
 * delta = -q(tt)/(v + sgn sqrt(B^2 - A C)), v = D.G, G = (f + tt d) x w,
 * q(tt) = |G|^2 - r^2 W.  g = f + tt d is exact as gh + gl (TwoSum,
 * TwoProduct); each G_i = gh_j w_k - gh_k w_j is hi + lo by TwoProduct
 * and TwoSum, with the first-order gl terms in lo: within 34u^2 Hm_i
 * (Hm_i = V_j |w_k| + V_k |w_j|, V = |fh| + |ph|), and |lo| <= 4.1u Hm_i;
 * r^2 W is P + Pl within 22u^2 r^2 W (Dot2 of w.w, TwoProduct of r r).
 * |G|^2 - r^2 W by Sum2 over the TwoProduct squares, then: within
 * 2u|rho| + 72u^2 (H + P) + 190u^2 sum Hm_i^2.  v = D.G with the rounded
 * D (gamma(2) Dm_i): within 10u sum Dm_i Hm_i.  Returns 1 and t within
 * 4u|t| of the exact root, else 0; gh for the normal.
 *
 * Not inline: the FMA copy's vectors spill 32-byte values, and the frame
 * of whichever function holds them is realigned on every call, the
 * verdict's included.
 */
RC_NOINLINE static int
cyl_certify(const double *o, const double *c, const double *d,
    const double *w, const double *D, const double *Dm, double r, double tt,
    int sgn, double s, double es, double *t, double *terr, double *gh)
{
	double hh[3], low = 0, H2 = 0;
#ifndef RC_VEC
	double gl[3], V[3], Gl[3], Hm[3];
#endif
	double v = 0, ev = 0, Wh, Wl, rr, re, P, Pl, x1, y1, x2, y2, x3, y3;
	double rho, erho, den, eden, iden, del, edel;
	int i;

	assert((sgn == 1 || sgn == -1) && s >= 0 && es >= 0);
	if (!(fabs(tt) <= 0x1p210))
		return 0;
#ifdef RC_VEC
	{
		/* the two loops below, lane by lane (internal.h's RC_VEC) */
		__m256d vo = rc__v3(o), vc = rc__v3(c), vd = rc__v3(d);
		__m256d vw = rc__v3(w), vt = _mm256_set1_pd(tt);
		__m256d fh = vo - vc, z = fh - vo;
		__m256d fl = (vo - (fh - z)) - (vc + z);
		__m256d ph = vt * vd, pl = _mm256_fmsub_pd(vt, vd, ph);
		__m256d sh = fh + ph, y = sh - fh;
		__m256d sl = (fh - (sh - y)) + (ph - y);
		__m256d vgl = (sl + fl) + pl, vV = rc__vabs(fh) + rc__vabs(ph);
		__m256d gj = rc__vrot1(sh), gk = rc__vrot2(sh);
		__m256d wj = rc__vrot1(vw), wk = rc__vrot2(vw);
		__m256d a = gj * wk, ae = _mm256_fmsub_pd(gj, wk, a);
		__m256d b = gk * wj, be = _mm256_fmsub_pd(gk, wj, b);
		__m256d g = a - b, yy = g - a, ge = (a - (g - yy)) + (-b - yy);
		__m256d vGl = (ge + (ae - be)) + (rc__vrot1(vgl) * wk -
		    rc__vrot2(vgl) * wj);
		__m256d vHm = rc__vrot1(vV) * rc__vabs(wk) + rc__vrot2(vV) *
		    rc__vabs(wj);
		__m256d vhh = g * g;
		__m256d lw = _mm256_fmsub_pd(g, g, vhh) + 2 * g * vGl;
		__m256d h2 = vHm * vHm, vv = rc__v3(D) * g;
		__m256d evv = rc__v3(Dm) * vHm;

		RC_UNROLL3
		for (i = 0; i < 3; i++) {
			gh[i] = sh[i];
			hh[i] = vhh[i];
			low += lw[i];
			H2 += h2[i];
			v += vv[i];
			ev += evv[i];
		}
	}
#else
	RC_UNROLL3
	for (i = 0; i < 3; i++) {
		double fh = o[i] - c[i], z = fh - o[i];
		double fl = (o[i] - (fh - z)) - (c[i] + z);
		double ph = tt * d[i], pl = fma(tt, d[i], -ph);
		double sh = fh + ph, y = sh - fh;
		double sl = (fh - (sh - y)) + (ph - y);

		gh[i] = sh;
		gl[i] = (sl + fl) + pl;
		V[i] = fabs(fh) + fabs(ph);
	}
	RC_UNROLL3
	for (i = 0; i < 3; i++) {
		int j = (i + 1) % 3, k = (i + 2) % 3;
		double a = gh[j] * w[k], ae = fma(gh[j], w[k], -a);
		double b = gh[k] * w[j], be = fma(gh[k], w[j], -b);
		double g = a - b, y = g - a, ge = (a - (g - y)) + (-b - y);


		Gl[i] = (ge + (ae - be)) + (gl[j] * w[k] - gl[k] * w[j]);
		Hm[i] = V[j] * fabs(w[k]) + V[k] * fabs(w[j]);
		hh[i] = g * g;
		low += fma(g, g, -hh[i]) + 2 * g * Gl[i];
		H2 += Hm[i] * Hm[i];
		v += D[i] * g;
		ev += Dm[i] * Hm[i];
	}
#endif
	/* r^2 W = P + Pl */
	Wh = w[0] * w[0];
	Wl = fma(w[0], w[0], -Wh);
	for (i = 1; i < 3; i++) {
		double h = w[i] * w[i], e = fma(w[i], w[i], -h);
		double x = Wh + h, z = x - Wh;

		Wl += ((Wh - (x - z)) + (h - z)) + e;
		Wh = x;
	}
	rr = r * r;
	re = fma(r, r, -rr);
	P = rr * Wh;
	Pl = fma(rr, Wh, -P) + (rr * Wl + re * Wh);
	/* Sum2 of hh0 + hh1 + hh2 - P */
	x1 = hh[0] + hh[1];
	y1 = x1 - hh[0];
	y1 = (hh[0] - (x1 - y1)) + (hh[1] - y1);
	x2 = x1 + hh[2];
	y2 = x2 - x1;
	y2 = (x1 - (x2 - y2)) + (hh[2] - y2);
	x3 = x2 - P;
	y3 = x3 - x2;
	y3 = (x2 - (x3 - y3)) + (-P - y3);
	rho = x3 + ((((y1 + y2) + y3) - Pl) + low);
	erho = 2 * RC_U * fabs(rho) + 72 * RC_U2 * (x2 + P) +
	    190 * RC_U2 * H2 + FAST_SLACK;
	ev = 10 * RC_U * ev + FAST_SLACK;
	if ((v > 0) - (v < 0) != sgn || fabs(v) <= ev)
		return 0;
	den = fabs(v) + s;
	eden = ev + es + RC_U * den + FAST_SLACK;
	if (!(den > 2 * eden))
		return 0;
	/*
	 * One division: iden = fl(1/den) is within u of 1/den, so del =
	 * fl(rho iden) is within (1 + u)^2 - 1 < 2.01u of rho/den, and the
	 * bound's own products by iden lose one rounding more, which its
	 * 1.01 factors cover.  The last term, the error of dividing by a
	 * den known within eden, is (|rho| + erho) eden / (den (den - eden))
	 * at most, and den - eden > den / 2 (tested above): 2 iden^2 bounds
	 * the 1 / (den (den - eden)) without a second division.
	 */
	iden = 1 / den;
	del = -sgn * rho * iden;
	/* grouped, and 0x1p-1070 added, so that no underflow hides a term
	   (see sphere.c's certify: (|rho| + erho) eden can underflow while
	   the term itself is far above it) */
	edel = 2.01 * RC_U * fabs(del) + 1.01 * erho * iden +
	    2.02 * ((fabs(rho) + erho) * iden) * (eden * iden) + 0x1p-1070;
	*t = tt + del;
	*terr = XD_UP(1.01 * RC_U * fabs(*t) + edel);
	return *terr <= 4 * RC_U * fabs(*t) && *t != 0;
}

/*
 * Layer 1, and the entry of every call (see sphere.c's sphere_fast):
 * the default interval only, and of a finite cylinder only a line whose
 * side roots both lie well inside the slab (the caps are layer 2's).
 * The bounds, as in sphere.c: D_i is within gamma(2) Dm_i, F_i within
 * gamma(3) Fm_i (f rounds once); so A = |D|^2 within 8u sum Dm_i^2,
 * d.F within 7u sum |d_i| Fm_i, B = D.F within 9u sum Dm_i Fm_i,
 * C = |F|^2 - r^2 W within 10u sum Fm_i^2 + 6u r^2 W + 2u |C|, and
 * core = A r^2 - (d.F)^2, W core = B^2 - A C, as the expressions below.
 */
RC_NOINLINE static int
cyl_fast(const rc_ray *ray, const rc_cylinder *cy, unsigned need, int method,
    rc_result *res, int scaled)
{
	const double *o, *d, *c, *w;
	double f[3], D[3], Dm[3], F[3], Fm[3], A, eA, dF, edF, W, R2, core;
	double ecore, B, eB, C, eC, dq, s, es, q, t[2], te[2], gh[2][3], r, h;
	double DM2 = 0;
	double FM2 = 0, DFm = 0, dFm = 0, mag;
	int i, fr[2], want[2];

	if (res == NULL || ray == NULL || cy == NULL || !rc__plain(ray,
	    (unsigned)method | (need & RC_NEED_STEPS)))
		return cyl_general(ray, cy, need, method, res);
	o = ray->o;
	d = ray->d;
	c = cy->c;
	w = cy->axis;
	r = cy->r;
	h = cy->h;
	RC_UNROLL3
	for (i = 0; i < 3; i++)
		f[i] = o[i] - c[i];
	A = dF = W = B = C = 0;
	RC_UNROLL3
	for (i = 0; i < 3; i++) {
		int j = (i + 1) % 3, k = (i + 2) % 3;
		double x = d[j] * w[k], y = d[k] * w[j];
		double u = f[j] * w[k], v = f[k] * w[j];

		D[i] = x - y;
		Dm[i] = fabs(x) + fabs(y);
		F[i] = u - v;
		Fm[i] = fabs(u) + fabs(v);
		A += D[i] * D[i];
		DM2 += Dm[i] * Dm[i];
		FM2 += Fm[i] * Fm[i];
		DFm += Dm[i] * Fm[i];
		W += w[i] * w[i];
	}
	RC_UNROLL3
	for (i = 0; i < 3; i++) {
		dF += d[i] * F[i];
		dFm += fabs(d[i]) * Fm[i];
		B += D[i] * F[i];
		C += F[i] * F[i];
	}
	R2 = r * r;
	C -= R2 * W;
	/*
	 * Valid input in range: |d|^2, |f|^2, W, r^2 and h^2 at most 2^200
	 * bound every component by 2^100, so an underflowed product (2^-1075)
	 * is magnified by at most 2^400 into any bounded value, below
	 * FAST_SLACK; a parallel ray or a bad radius fails the tests below.
	 */
	mag = d[0] * d[0] + d[1] * d[1] + d[2] * d[2] + f[0] * f[0] +
	    f[1] * f[1] + f[2] * f[2] + W + R2 + h * h;
	eA = 8 * RC_U * DM2 + FAST_SLACK;
	if (!((mag <= 0x1p200) & (A > 2 * eA) & (r > 0) & (h >= 0) &
	    (W >= 0x1p-200)))
		return CYL_SLOW();
	edF = 7 * RC_U * dFm + FAST_SLACK;
	core = A * R2 - dF * dF;
	ecore = 1.01 * (eA + RC_U * A) * R2 + 1.01 * edF * (2 * fabs(dF) +
	    edF) + 2.01 * RC_U * (fabs(core) + A * R2 + dF * dF) + FAST_SLACK;
	if (!(fabs(core) > ecore))
		return CYL_SLOW();
	if (core < 0) {
		rc__head(res, 0, -1, RC_CASE_NONE);
		return RC_OK;
	}
	eB = 9 * RC_U * DFm + FAST_SLACK;
	eC = 10 * RC_U * FM2 + 6 * RC_U * R2 * W + 2 * RC_U * fabs(C) +
	    FAST_SLACK;
	{
		int bn = B < -eB, bp = B > eB, cn = C < -eC, cp = C > eC;

		fr[0] = bn & cp ? 1 : bp | cn ? 0 : -1;
		fr[1] = bn | cn ? 1 : bp & cp ? 0 : -1;
	}
	if (fr[0] < 0 || fr[1] < 0)
		return CYL_SLOW();
	if (h == 0 && (need & ~(unsigned)RC_NEED_HIT) == 0) {
		rc__head(res, fr[0] || fr[1], -1, RC_CASE_TWO);
		return RC_OK;
	}
	/* the roots: all of them for a finite cylinder (both must lie in
	   the slab), else as need asks */
	want[0] = h > 0 || (need & RC_NEED_ALL) || fr[0];
	want[1] = h > 0 || (need & RC_NEED_ALL) || (fr[1] && !fr[0]);
	dq = W * core;
	s = sqrt(dq);
	es = 1.01 * (1.01 * W * ecore + 4.1 * RC_U * dq) / s + RC_U * s;
	q = B >= 0 ? -(B + s) : s - B;
	for (i = 0; i < 2; i++)
		if (want[i] && !cyl_certify(o, c, d, w, D, Dm, r, (i == 0) ==
		    (B >= 0) ? q / A : C / q, i == 0 ? -1 : 1, s, es, &t[i],
		    &te[i], gh[i]))
			return CYL_SLOW();
	if (h > 0) {
		/*
		 * s(t) = f.w + t d.w, each t within 4u|t|: f.w within
		 * gamma(4) sum |f_i w_i|, d.w within gamma(3), s within the sum
		 * of those, |d.w| 4u|t| and u|s|; h sqrt(W) within 3u of itself.
		 */
		double fw = 0, fwm = 0, dw = 0, dwm = 0, hw = h * sqrt(W);
		double ehw = 3 * RC_U * hw;

		RC_UNROLL3
		for (i = 0; i < 3; i++) {
			fw += f[i] * w[i];
			fwm += fabs(f[i] * w[i]);
			dw += d[i] * w[i];
			dwm += fabs(d[i] * w[i]);
		}
		for (i = 0; i < 2; i++) {
			double si = fw + t[i] * dw, e = 5 * RC_U * fwm +
			    fabs(t[i]) * (4 * RC_U * dwm + 4 * RC_U * fabs(dw)) +
			    2 * RC_U * fabs(si) + FAST_SLACK;

			if (!(si > e && si + e < hw - ehw))
				return CYL_SLOW();
		}
		if ((need & ~(unsigned)RC_NEED_HIT) == 0) {
			rc__head(res, fr[0] || fr[1], -1, RC_CASE_TWO);
			return RC_OK;
		}
		want[0] = (need & RC_NEED_ALL) || fr[0];
		want[1] = (need & RC_NEED_ALL) || (fr[1] && !fr[0]);
	}
	rc__head(res, 0, -1, RC_CASE_TWO);
	for (i = 0; i < 2; i++) {
		rc_hit *hh;
		int j;

		if (!want[i])
			continue;
		hh = rc__new_hit(res);
		hh->t = t[i];
		hh->front = fr[i];
		if (need & RC_NEED_ERR)
			hh->t_err = te[i];
		if (need & RC_NEED_POINT)
			for (j = 0; j < 3; j++)
				hh->point[j] = fma(t[i], d[j], o[j]);
		if (need & RC_NEED_NORMAL) {
			/* gh less its part along w, normalized */
			double gw = (gh[i][0] * w[0] + gh[i][1] * w[1] +
			    gh[i][2] * w[2]) / W, v[3], len;

			for (j = 0; j < 3; j++)
				v[j] = gh[i][j] - gw * w[j];
			len = sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
			for (j = 0; j < 3; j++)
				hh->normal[j] = v[j] / len;
		}
		if (fr[i] && res->nearest < 0) {
			res->nearest = res->nhits - 1;
			res->hit = 1;
		}
	}
	return RC_OK;
}
