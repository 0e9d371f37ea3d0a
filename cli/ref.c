/*
 * ref.c: __float128 reference for the stiff tests (see ref.h).
 *
 * Error-free building blocks:
 *  - a product of two doubles is exact in __float128 (<= 106 bits, and
 *    the exponent range covers even subnormal squares);
 *  - a product of three doubles is exact as two __float128 terms after a
 *    Veltkamp split of the first product (56 + 57 bits);
 *  - sums of such terms are accumulated exactly as a nonoverlapping
 *    expansion (Shewchuk's Grow-Expansion with zero elimination), whose
 *    sign is exact and whose rounded value is within 2 eps of the sum.
 * Everything else carries an explicit a-priori bound, eps = 2^-113.
 */
#include <float.h>
#include <math.h>
#include <stdint.h>
#include <string.h>

#include "ref.h"

#if REF_HAVE_Q

#define EPS ((ref_q)0x1p-113)
#define TRUST ((ref_q)0x1p-60)	/* relative accuracy a root must have */

ref_q
ref_fabsq(ref_q x)
{
	return x < 0 ? -x : x;
}

double
ref_todouble(ref_q x)
{
	if (x > (ref_q)DBL_MAX || x < -(ref_q)DBL_MAX) {
		/* beyond DBL_MAX: inf unless it rounds down to DBL_MAX */
		ref_q lim = (ref_q)DBL_MAX + (ref_q)0x1p970;
		if (ref_fabsq(x) < lim)
			return x < 0 ? -DBL_MAX : DBL_MAX;
		return x < 0 ? -INFINITY : INFINITY;
	}
	return (double)x;
}

/* 2^k as __float128, |k| <= 16000. */
static ref_q
pow2q(int k)
{
	ref_q x;
	uint64_t w[2];

	w[0] = 0;
	w[1] = (uint64_t)(16383 + k) << 48;
	memcpy(&x, w, sizeof x);
	return x;
}

static int
expq(ref_q x)
{
	uint64_t w[2];

	memcpy(w, &x, sizeof w);
	return (int)((w[1] >> 48) & 0x7fff) - 16383;
}

ref_q
ref_sqrtq(ref_q x)
{
	int e, k, i;
	ref_q m, y;

	if (!(x > 0))
		return 0;
	e = expq(x);
	if (e == -16383) {	/* subnormal __float128: not reached here */
		x *= pow2q(200);
		return ref_sqrtq(x) * pow2q(-100);
	}
	k = e >= 0 ? e / 2 : -((-e + 1) / 2);	/* floor(e/2) */
	m = x * pow2q(-2 * k);	/* in [1, 4) */
	y = (ref_q)sqrt((double)m);
	for (i = 0; i < 3; i++)
		y = (y + m / y) * (ref_q)0.5;
	/* final correction: pick the neighbour with the smallest residual */
	{
		ref_q u = y * (ref_q)0x1p-112, best = y, br, r;
		int j;

		br = ref_fabsq(y * y - m);
		for (j = -1; j <= 1; j += 2) {
			ref_q z = y + j * u;
			r = ref_fabsq(z * z - m);
			if (r < br) {
				br = r;
				best = z;
			}
		}
		y = best;
	}
	return y * pow2q(k);
}

/* ------------------------------------------------------------------ */
/* Exact sums */

typedef struct xsum {
	ref_q c[128];
	int n;
} xsum;

static void
two_sum(ref_q a, ref_q b, ref_q *s, ref_q *e)
{
	ref_q x = a + b, bv = x - a, av = x - bv;

	*s = x;
	*e = (a - av) + (b - bv);
}

static void
xs_init(xsum *s)
{
	s->n = 0;
}

static void
xs_add(xsum *s, ref_q b)
{
	ref_q q = b, h;
	int i, m = 0;

	if (b == 0)
		return;
	for (i = 0; i < s->n; i++) {
		two_sum(q, s->c[i], &q, &h);
		if (h != 0)
			s->c[m++] = h;
	}
	if (q != 0)
		s->c[m++] = q;
	s->n = m;
}

/* x*y, exact */
static void
xs_add2(xsum *s, double x, double y)
{
	xs_add(s, (ref_q)x * (ref_q)y);
}

/* x*y*z, exact: split the exact 106-bit x*y into 56 + 57 bits */
static void
xs_add3(xsum *s, double x, double y, double z)
{
	ref_q p = (ref_q)x * (ref_q)y;
	ref_q c = p * (ref_q)(0x1p57 + 1.0);
	ref_q hi = c - (c - p), lo = p - hi;

	xs_add(s, hi * (ref_q)z);
	xs_add(s, lo * (ref_q)z);
}

static ref_q
xs_val(const xsum *s)
{
	ref_q v = 0;
	int i;

	for (i = 0; i < s->n; i++)
		v += s->c[i];
	return v;
}

static int
xs_zero(const xsum *s)
{
	return s->n == 0;
}

/* Dekker's product: a*b = *p + *e exactly (Veltkamp split, 57 bits) */
static void
two_prod(ref_q a, ref_q b, ref_q *p, ref_q *e)
{
	const ref_q F = (ref_q)(0x1p57 + 1.0);
	ref_q ca = a * F, ah = ca - (ca - a), al = a - ah;
	ref_q cb = b * F, bh = cb - (cb - b), bl = b - bh;

	*p = a * b;
	*e = (((ah * bh - *p) + ah * bl) + al * bh) + al * bl;
}

/* x ~ hi + lo to about 2^-226 relative */
static void
xs_top2(const xsum *x, ref_q *hi, ref_q *lo)
{
	xsum y = *x;

	*hi = xs_val(x);
	xs_add(&y, -*hi);
	*lo = xs_val(&y);
}

/* s += sign * x^2, to about 2^-222 relative */
static void
xs_add_sq(xsum *s, const xsum *x, int sign)
{
	ref_q hi, lo, p, e;

	xs_top2(x, &hi, &lo);
	two_prod(hi, hi, &p, &e);
	xs_add(s, sign * p);
	xs_add(s, sign * e);
	two_prod(hi, 2 * lo, &p, &e);
	xs_add(s, sign * p);
	xs_add(s, sign * e);
	xs_add(s, sign * (lo * lo));
}

/* s += sign * x * y, y a __float128, to about 2^-222 relative */
static void
xs_add_mul(xsum *s, const xsum *x, ref_q y, int sign)
{
	ref_q hi, lo, p, e;

	xs_top2(x, &hi, &lo);
	two_prod(hi, y, &p, &e);
	xs_add(s, sign * p);
	xs_add(s, sign * e);
	two_prod(lo, y, &p, &e);
	xs_add(s, sign * p);
	xs_add(s, sign * e);
}

#define EPS2 ((ref_q)0x1p-210)	/* bound factor of the sums above */

/* ------------------------------------------------------------------ */

static void
sort2(ref_quad *out)
{
	if (out->tq[1] < out->tq[0]) {
		ref_q t = out->tq[0];
		out->tq[0] = out->tq[1];
		out->tq[1] = t;
		t = out->tq_err[0];
		out->tq_err[0] = out->tq_err[1];
		out->tq_err[1] = t;
	}
	out->t[0] = ref_todouble(out->tq[0]);
	out->t[1] = ref_todouble(out->tq[1]);
	out->overflow = ref_fabsq(out->tq[0]) > (ref_q)DBL_MAX ||
	    ref_fabsq(out->tq[1]) > (ref_q)DBL_MAX;
}

/*
 * Stable roots of A t^2 + 2 B t + C = 0 given S = sqrt(B^2 - A C) with
 * their relative-error inputs; fills tq[] and ill_t.
 */
static void
roots(ref_q A, ref_q relA, ref_q B, ref_q errB, ref_q S, ref_q errS,
    ref_q C, ref_q errC, int Czero, ref_quad *out)
{
	ref_q q = -(B + (B >= 0 ? S : -S));
	ref_q relq, rel1, rel2;

	if (q == 0) {
		out->tq[0] = out->tq[1] = 0;
		out->ill_t = 1;
		return;
	}
	relq = (errB + errS) / ref_fabsq(q) + EPS;
	out->tq[0] = q / A;
	rel1 = relq + relA + EPS;
	if (Czero) {
		out->tq[1] = 0;
		rel2 = 0;
	} else {
		out->tq[1] = C / q;
		rel2 = errC / ref_fabsq(C) + relq + EPS;
	}
	out->tq_err[0] = rel1 * ref_fabsq(out->tq[0]);
	out->tq_err[1] = rel2 * ref_fabsq(out->tq[1]);
	if (Czero)
		out->tq_err[1] = 0;
	if (rel1 > TRUST || rel2 > TRUST)
		out->ill_t = 1;
}

void
ref_sphere(const double o[3], const double d[3], const double c[3],
    double r, ref_quad *out)
{
	xsum sa, sb, sc, su, sdisc;
	ref_q a, b, cc, u[3], U = 0, R, disc, err, S, errS;
	int i, j, k;

	memset(out, 0, sizeof *out);
	xs_init(&sa);
	xs_init(&sb);
	xs_init(&sc);
	for (i = 0; i < 3; i++) {
		xs_add2(&sa, d[i], d[i]);
		xs_add2(&sb, d[i], o[i]);
		xs_add2(&sb, -d[i], c[i]);
		xs_add2(&sc, o[i], o[i]);
		xs_add2(&sc, -o[i], c[i]);
		xs_add2(&sc, -o[i], c[i]);
		xs_add2(&sc, c[i], c[i]);
	}
	xs_add2(&sc, -r, r);
	a = xs_val(&sa);
	b = xs_val(&sb);
	cc = xs_val(&sc);
	/* u = d x f, f = o - c; disc = a r^2 - |u|^2 = b'^2 - a c' */
	xs_init(&sdisc);
	xs_add_mul(&sdisc, &sa, (ref_q)r * (ref_q)r, 1);
	for (i = 0; i < 3; i++) {
		j = (i + 1) % 3;
		k = (i + 2) % 3;
		xs_init(&su);
		xs_add2(&su, d[j], o[k]);
		xs_add2(&su, -d[j], c[k]);
		xs_add2(&su, -d[k], o[j]);
		xs_add2(&su, d[k], c[j]);
		u[i] = xs_val(&su);
		U += u[i] * u[i];
		xs_add_sq(&sdisc, &su, -1);
	}
	R = a * ((ref_q)r * (ref_q)r);
	disc = xs_val(&sdisc);
	err = EPS2 * (R + U) + 2 * EPS * ref_fabsq(disc);
	out->disc = disc;
	out->disc_err = err;
	if (disc > err)
		out->n = 2;
	else if (disc < -err) {
		out->n = 0;
		return;
	} else {
		out->ill_case = 1;
		out->n = disc >= 0 ? 2 : 0;
		if (disc < 0)
			return;
	}
	S = ref_sqrtq(disc);
	errS = disc > 0 ? S * (err / disc / 2 + 2 * EPS) : 0;
	roots(a, 2 * EPS, b, 2 * EPS * ref_fabsq(b), S, errS, cc,
	    2 * EPS * ref_fabsq(cc), xs_zero(&sc), out);
	sort2(out);
}

/* Parts of the cylinder computation shared by the finite one. */
typedef struct cyl_parts {
	ref_q p[3], qv[3];	/* d x w, (o - c) x w */
	ref_q A, W2, Wn, fw, dw;
	xsum sA, sdet;		/* |d x w|^2 and det(d, f, w), exact-ish */
	int parallel;
} cyl_parts;

static void
cyl_prep(const double o[3], const double d[3], const double c[3],
    const double w[3], cyl_parts *cp, ref_q *det)
{
	xsum s, sdet, sw, sfw, sdw;
	int i, j, k, pz = 1;

	xs_init(&sdet);
	xs_init(&cp->sA);
	xs_init(&sw);
	xs_init(&sfw);
	xs_init(&sdw);
	cp->A = 0;
	for (i = 0; i < 3; i++) {
		j = (i + 1) % 3;
		k = (i + 2) % 3;
		xs_init(&s);
		xs_add2(&s, d[j], w[k]);
		xs_add2(&s, -d[k], w[j]);
		if (!xs_zero(&s))
			pz = 0;
		cp->p[i] = xs_val(&s);
		cp->A += cp->p[i] * cp->p[i];
		xs_add_sq(&cp->sA, &s, 1);
		xs_init(&s);
		xs_add2(&s, o[j], w[k]);
		xs_add2(&s, -c[j], w[k]);
		xs_add2(&s, -o[k], w[j]);
		xs_add2(&s, c[k], w[j]);
		cp->qv[i] = xs_val(&s);
		/* det(d, f, w) = d . (f x w) */
		xs_add3(&sdet, d[i], o[j], w[k]);
		xs_add3(&sdet, -d[i], c[j], w[k]);
		xs_add3(&sdet, -d[i], o[k], w[j]);
		xs_add3(&sdet, d[i], c[k], w[j]);
		xs_add2(&sw, w[i], w[i]);
		xs_add2(&sfw, o[i], w[i]);
		xs_add2(&sfw, -c[i], w[i]);
		xs_add2(&sdw, d[i], w[i]);
	}
	cp->parallel = pz;
	cp->W2 = xs_val(&sw);
	cp->Wn = ref_sqrtq(cp->W2);
	cp->fw = xs_val(&sfw);
	cp->dw = xs_val(&sdw);
	*det = xs_val(&sdet);
	cp->sdet = sdet;
}

static void
cyl_side(const cyl_parts *cp, ref_q det, double r, ref_quad *out)
{
	ref_q r2 = (ref_q)r * (ref_q)r, Ar2, E, errE, B = 0, errB = 0;
	ref_q Q2 = 0, C, errC, S, errS;
	int i;

	memset(out, 0, sizeof *out);
	if (cp->parallel) {
		out->parallel = 1;
		out->n = 0;
		return;
	}
	Ar2 = cp->A * r2;
	{
		xsum sE;

		xs_init(&sE);
		xs_add_mul(&sE, &cp->sA, r2, 1);
		xs_add_sq(&sE, &cp->sdet, -1);
		E = xs_val(&sE);
	}
	errE = EPS2 * (Ar2 + det * det) + 2 * EPS * ref_fabsq(E);
	out->disc = E;
	out->disc_err = errE;
	if (E > errE)
		out->n = 2;
	else if (E < -errE) {
		out->n = 0;
		return;
	} else {
		out->ill_case = 1;
		out->n = E >= 0 ? 2 : 0;
		if (E < 0)
			return;
	}
	for (i = 0; i < 3; i++) {
		B += cp->p[i] * cp->qv[i];
		errB += ref_fabsq(cp->p[i] * cp->qv[i]);
		Q2 += cp->qv[i] * cp->qv[i];
	}
	errB *= 8 * EPS;
	C = Q2 - r2 * cp->W2;
	errC = 8 * EPS * Q2 + 4 * EPS * r2 * cp->W2 + EPS * ref_fabsq(C);
	S = cp->Wn * ref_sqrtq(E);
	errS = E > 0 ? S * (errE / E / 2 + 5 * EPS) : 0;
	roots(cp->A, 8 * EPS, B, errB, S, errS, C, errC, C == 0 && Q2 == 0,
	    out);
	if (C == 0 && Q2 != 0)
		out->ill_t = 1;
	sort2(out);
}

void
ref_cylinder(const double o[3], const double d[3], const double c[3],
    const double w[3], double r, ref_quad *out)
{
	cyl_parts cp;
	ref_q det;

	cyl_prep(o, d, c, w, &cp, &det);
	cyl_side(&cp, det, r, out);
}

void
ref_cylinder_finite(const double o[3], const double d[3],
    const double c[3], const double w[3], double r, double h, int open,
    ref_fcyl *out)
{
	cyl_parts cp;
	ref_quad side;
	ref_q det, hq = h, r2 = (ref_q)r * (ref_q)r, tol = (ref_q)0x1p-50;
	int i, j;

	memset(out, 0, sizeof *out);
	cyl_prep(o, d, c, w, &cp, &det);
	cyl_side(&cp, det, r, &side);
	if (side.ill_case || side.ill_t)
		out->ill = 1;
	for (i = 0; i < side.n; i++) {
		/* height of the hit along the unit axis */
		ref_q s = (cp.fw + side.tq[i] * cp.dw) / cp.Wn;
		if (ref_fabsq(s) <= tol * hq || ref_fabsq(s - hq) <= tol * hq)
			out->ill = 1;
		if (s >= 0 && s <= hq) {
			out->tq[out->n] = side.tq[i];
			out->tq_err[out->n] = side.tq_err[i];
			out->part[out->n++] = 0;
		}
	}
	if (cp.dw != 0 && !open) {
		for (j = 0; j < 2; j++) {
			ref_q t = ((j ? hq * cp.Wn : 0) - cp.fw) / cp.dw;
			ref_q rho2 = 0;
			for (i = 0; i < 3; i++) {
				ref_q x = cp.qv[i] + t * cp.p[i];
				rho2 += x * x;
			}
			rho2 /= cp.W2;
			if (ref_fabsq(rho2 - r2) <= tol * r2)
				out->ill = 1;
			if (rho2 <= r2 && out->n < 4) {
				out->tq[out->n] = t;
				out->tq_err[out->n] = 8 * EPS * ((hq * cp.Wn +
				    ref_fabsq(cp.fw)) / ref_fabsq(cp.dw) +
				    ref_fabsq(t));
				out->part[out->n++] = 1 + j;
			}
		}
	}
	/* sort ascending */
	for (i = 1; i < out->n; i++)
		for (j = i; j > 0 && out->tq[j] < out->tq[j - 1]; j--) {
			ref_q t = out->tq[j], te = out->tq_err[j];
			int p = out->part[j];
			out->tq[j] = out->tq[j - 1];
			out->tq_err[j] = out->tq_err[j - 1];
			out->part[j] = out->part[j - 1];
			out->tq[j - 1] = t;
			out->tq_err[j - 1] = te;
			out->part[j - 1] = p;
		}
	for (i = 0; i < out->n; i++) {
		out->t[i] = ref_todouble(out->tq[i]);
		if (ref_fabsq(out->tq[i]) > (ref_q)DBL_MAX)
			out->overflow = 1;
	}
}

void
ref_plane(const double o[3], const double d[3], const double n[3],
    double D, ref_plane_r *out)
{
	xsum sn, sd;
	int i;

	memset(out, 0, sizeof *out);
	xs_init(&sn);
	xs_init(&sd);
	xs_add(&sn, D);
	for (i = 0; i < 3; i++) {
		xs_add2(&sn, -o[i], n[i]);
		xs_add2(&sd, d[i], n[i]);
	}
	out->num = xs_val(&sn);
	out->den = xs_val(&sd);
	if (xs_zero(&sd)) {
		out->kase = xs_zero(&sn) ? 3 : 2;
		out->tq = 0;
		out->t = 0;
		return;
	}
	out->kase = 1;
	out->tq = out->num / out->den;
	out->tq_err = 6 * EPS * ref_fabsq(out->tq);
	out->t = ref_todouble(out->tq);
	out->overflow = ref_fabsq(out->tq) > (ref_q)DBL_MAX;
}

/*
 * Exact comparison of slab values (m1 - o1)/d1 and (m2 - o2)/d2:
 * sign of the difference.
 */
static int
cmp_slab(double m1, double o1, double d1, double m2, double o2, double d2)
{
	xsum s;
	ref_q v;

	xs_init(&s);
	xs_add2(&s, m1, d2);
	xs_add2(&s, -o1, d2);
	xs_add2(&s, -m2, d1);
	xs_add2(&s, o2, d1);
	v = xs_val(&s);
	if ((d1 < 0) != (d2 < 0))
		v = -v;
	return v > 0 ? 1 : v < 0 ? -1 : 0;
}

void
ref_box(const double o[3], const double d[3], const double mn[3],
    const double mx[3], ref_box_r *out)
{
	/* best near and far: plane value m_i and axis */
	int i, have = 0, ni = 0, fi = 0;
	double nm = 0, fm = 0;

	memset(out, 0, sizeof *out);
	for (i = 0; i < 3; i++) {
		if (d[i] == 0) {
			out->zero[i] = 1;
			out->between[i] = mn[i] <= o[i] && o[i] <= mx[i];
			if (!out->between[i])
				out->empty = 1;
			continue;
		}
		out->tq_min[i] = ((ref_q)mn[i] - (ref_q)o[i]) / (ref_q)d[i];
		out->tq_max[i] = ((ref_q)mx[i] - (ref_q)o[i]) / (ref_q)d[i];
		out->t_at_min[i] = ref_todouble(out->tq_min[i]);
		out->t_at_max[i] = ref_todouble(out->tq_max[i]);
		if (ref_fabsq(out->tq_min[i]) > (ref_q)DBL_MAX ||
		    ref_fabsq(out->tq_max[i]) > (ref_q)DBL_MAX)
			out->overflow = 1;
		{
			double nearm = d[i] > 0 ? mn[i] : mx[i];
			double farm = d[i] > 0 ? mx[i] : mn[i];
			if (!have || cmp_slab(nearm, o[i], d[i], nm, o[ni],
			    d[ni]) > 0) {
				nm = nearm;
				ni = i;
			}
			if (!have || cmp_slab(farm, o[i], d[i], fm, o[fi],
			    d[fi]) < 0) {
				fm = farm;
				fi = i;
			}
			have = 1;
		}
	}
	out->tmin = ((ref_q)nm - (ref_q)o[ni]) / (ref_q)d[ni];
	out->tmax = ((ref_q)fm - (ref_q)o[fi]) / (ref_q)d[fi];
	if (out->empty || cmp_slab(nm, o[ni], d[ni], fm, o[fi], d[fi]) > 0)
		out->kase = 1;
	else if (d[fi] > 0 ? fm < o[fi] : fm > o[fi])
		out->kase = 2;	/* tmax < 0, exactly */
	else
		out->kase = 0;
}

/*
 * s += det(x, y, z) exactly (two_prod chains: every partial product of
 * three __float128 values is a sum of four exact terms); *m gets the sum
 * of the |terms|.
 */
static void
det3x(const ref_q x[3], const ref_q y[3], const ref_q z[3], xsum *s,
    ref_q *m)
{
	static const int P[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 2, 0},
	    {1, 0, 2}, {2, 0, 1}, {2, 1, 0}};
	int i;

	*m = 0;
	for (i = 0; i < 6; i++) {
		ref_q p, e, p1, e1, p2, e2;
		int sg = i % 2 ? -1 : 1;

		two_prod(y[P[i][1]], z[P[i][2]], &p, &e);
		two_prod(x[P[i][0]], p, &p1, &e1);
		two_prod(x[P[i][0]], e, &p2, &e2);
		xs_add(s, sg * p1);
		xs_add(s, sg * e1);
		xs_add(s, sg * p2);
		xs_add(s, sg * e2);
		*m += ref_fabsq(p1);
	}
}

static void
xs_addx(xsum *s, const xsum *x)
{
	int i;

	for (i = 0; i < x->n; i++)
		xs_add(s, x->c[i]);
}

/* (ref_q)a - (ref_q)b, and whether that was exact */
static ref_q
diffq(double a, double b, int *exact)
{
	ref_q s, e;

	two_sum((ref_q)a, -(ref_q)b, &s, &e);
	if (e != 0)
		*exact = 0;
	return s;
}

void
ref_triangle(const double o[3], const double d[3], const double A[3],
    const double B[3], const double C[3], ref_tri *out)
{
	ref_q a[3], b[3], c[3], dq[3], e[3], er[3], m[3], num, ernum, mnum;
	ref_q den, erden, inex;
	xsum se[3], sden, snum;
	int i, pos = 0, neg = 0, exact = 1;

	memset(out, 0, sizeof *out);
	for (i = 0; i < 3; i++) {
		a[i] = diffq(A[i], o[i], &exact);
		b[i] = diffq(B[i], o[i], &exact);
		c[i] = diffq(C[i], o[i], &exact);
		dq[i] = d[i];
	}
	/* inexact differences perturb each factor by eps: 3 eps per term */
	inex = exact ? 0 : 4 * EPS;
	for (i = 0; i < 3; i++)
		xs_init(&se[i]);
	xs_init(&sden);
	xs_init(&snum);
	det3x(dq, b, c, &se[0], &m[0]);
	det3x(dq, c, a, &se[1], &m[1]);
	det3x(dq, a, b, &se[2], &m[2]);
	det3x(a, b, c, &snum, &mnum);
	for (i = 0; i < 3; i++) {
		xs_addx(&sden, &se[i]);
		e[i] = xs_val(&se[i]);
		er[i] = inex * m[i] + 2 * EPS * ref_fabsq(e[i]);
	}
	num = xs_val(&snum);
	ernum = inex * mnum + 2 * EPS * ref_fabsq(num);
	den = xs_val(&sden);
	erden = inex * (m[0] + m[1] + m[2]) + 2 * EPS * ref_fabsq(den);
	if (xs_zero(&sden) || ref_fabsq(den) <= erden) {
		out->parallel = xs_zero(&sden) && exact;
		out->ill = !out->parallel;
		return;
	}
	for (i = 0; i < 3; i++) {
		if (xs_zero(&se[i]) && exact)
			continue;	/* exactly on the edge: inside */
		if (ref_fabsq(e[i]) <= inex * m[i]) {
			out->ill = 1;
			continue;
		}
		if (e[i] > 0)
			pos++;
		else
			neg++;
	}
	out->inside = !(pos && neg);
	out->bcond = ref_todouble((m[0] + m[1] + m[2]) / ref_fabsq(den));
	out->tq = num / den;
	out->t = ref_todouble(out->tq);
	out->tq_err = ref_fabsq(out->tq) * (ernum / ref_fabsq(num) +
	    erden / ref_fabsq(den) + EPS);
	if (xs_zero(&snum))
		out->tq_err = exact ? 0 : inex * mnum / ref_fabsq(den);
	if (out->tq_err > TRUST * ref_fabsq(out->tq))
		out->ill = 1;
	for (i = 0; i < 3; i++) {
		out->bq[i] = e[i] / den;
		out->bary[i] = ref_todouble(out->bq[i]);
		if ((er[i] + erden * ref_fabsq(out->bq[i])) / ref_fabsq(den) >
		    TRUST * (ref_fabsq(out->bq[i]) + (ref_q)0x1p-20))
			out->ill_bary = 1;
	}
}

#else /* !REF_HAVE_Q */

#endif /* REF_HAVE_Q */

static uint64_t rng = 1;

void
ref_seed(uint64_t s)
{
	rng = s * 0x9E3779B97F4A7C15ull + 0x2545F4914F6CDD1Dull;
	if (rng == 0)
		rng = 1;
}

uint64_t
ref_xs64(void)
{
	rng ^= rng << 13;
	rng ^= rng >> 7;
	rng ^= rng << 17;
	return rng;
}

double
ref_urand(void)
{
	return (double)(ref_xs64() >> 11) * 0x1p-53;
}

double
ref_urange(double lo, double hi)
{
	return lo + (hi - lo) * ref_urand();
}

/* Vectors for the generators of the benchmark and the stiff tests. */

void
ref_set3(double v[3], double x, double y, double z)
{
	v[0] = x;
	v[1] = y;
	v[2] = z;
}

void
ref_scale3(double v[3], double s)
{
	v[0] *= s;
	v[1] *= s;
	v[2] *= s;
}

void
ref_cross(const double a[3], const double b[3], double r[3])
{
	double x = a[1] * b[2] - a[2] * b[1];
	double y = a[2] * b[0] - a[0] * b[2];
	double z = a[0] * b[1] - a[1] * b[0];

	r[0] = x;
	r[1] = y;
	r[2] = z;
}

void
ref_normalize(double v[3])
{
	double n = sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);

	v[0] /= n;
	v[1] /= n;
	v[2] /= n;
}

void
ref_unitvec(double v[3])
{
	double n2;

	do {
		v[0] = ref_urange(-1, 1);
		v[1] = ref_urange(-1, 1);
		v[2] = ref_urange(-1, 1);
		n2 = v[0] * v[0] + v[1] * v[1] + v[2] * v[2];
	} while (n2 < 0.01 || n2 > 1);
	n2 = sqrt(n2);
	v[0] /= n2;
	v[1] /= n2;
	v[2] /= n2;
}

/* two unit vectors perpendicular to v and to each other */
void
ref_perp(const double v[3], double e1[3], double e2[3])
{
	double a[3] = {0, 0, 0}, u[3];

	memcpy(u, v, sizeof u);
	ref_normalize(u);
	if (fabs(u[0]) <= fabs(u[1]) && fabs(u[0]) <= fabs(u[2]))
		a[0] = 1;
	else if (fabs(u[1]) <= fabs(u[2]))
		a[1] = 1;
	else
		a[2] = 1;
	ref_cross(u, a, e1);
	ref_normalize(e1);
	ref_cross(u, e1, e2);
	ref_normalize(e2);
}

/* a ray from o aimed at the silhouette of the sphere (c, r) at s*r */
void
ref_aim(const double o[3], const double c[3], double r, double s, double d[3])
{
	double v[3], e1[3], e2[3], th = ref_urange(0, 6.283185307179586);
	int i;

	for (i = 0; i < 3; i++)
		v[i] = c[i] - o[i];
	ref_perp(v, e1, e2);
	for (i = 0; i < 3; i++)
		d[i] = (c[i] + r * s * (cos(th) * e1[i] + sin(th) * e2[i])) -
		    o[i];
}

/* an s for ref_aim(): a mix of clear hits, near-rim and misses */
double
ref_pick_s(int k)
{
	switch (k % 4) {
	case 0: return ref_urange(0, 0.99);
	case 1: return ref_urange(0.999, 0.9999999);
	case 2: return ref_urange(1.0000001, 1.001);
	default: return ref_urange(1.001, 1.5);
	}
}

/*
 * An infinite cylinder around c along w (axis z, or random when tilt), a
 * ray from dist (a radius 1 cylinder; 0: radius and distance random)
 * aimed across the axis at s*r from it.
 */
void
ref_aim_cylinder(double s, int tilt, double dist, double o[3], double d[3],
    double c[3], double w[3], double *r)
{
	double wu[3], e[3], g[3], tmp[3], th, tau, zeta;
	int i;

	if (tilt) {
		ref_unitvec(w);
		ref_scale3(w, ref_urange(0.5, 3));
	} else
		ref_set3(w, 0, 0, ref_urange(0.5, 3));
	memcpy(wu, w, sizeof wu);
	ref_normalize(wu);
	ref_perp(wu, e, tmp);
	th = ref_urange(0, 6.283185307179586);
	for (i = 0; i < 3; i++)
		e[i] = cos(th) * e[i] + sin(th) * tmp[i];
	ref_cross(wu, e, g);
	ref_unitvec(c);
	ref_scale3(c, ref_urange(0, 2));
	*r = dist > 0 ? 1 : ref_urange(0.5, 2);
	if (dist <= 0)
		dist = *r * ref_urange(1.5, 6);
	tau = ref_urange(-3, 3);
	zeta = ref_urange(-3, 3);
	for (i = 0; i < 3; i++) {
		o[i] = c[i] + dist * e[i] + zeta * wu[i];
		d[i] = (c[i] + tau * wu[i] + *r * s * g[i]) - o[i];
	}
	ref_scale3(d, ref_urange(0.5, 2));
}
