/*
 * sphere.c: ray-sphere (ray-circle in 2D).
 *
 * The notes insert r(t) into |p - c|^2 = r^2 and get the quadratic
 * a t^2 + b t + c' = 0 with a = d.d, b = 2 d.(o - c), c' = |o - c|^2 - r^2
 * (DESIGN.md corrects their simplification).  Evaluated naively this
 * fails three ways: b^2 - 4ac' cancels when the sphere is far away or
 * small (Haines, Gunther, Akenine-Moller, "Precision improvements for
 * ray/sphere intersection", Ray Tracing Gems 2019); -b + sqrt(disc)
 * cancels for the near root; and squaring unscaled inputs overflows past
 * 1e154.  The stable method translates to the centre exactly, scales by
 * powers of two, and works in double-double with the discriminant in
 * Lagrange's form b'^2 - a c' = a r^2 - |d x f|^2 (f = o - c), which is
 * Haines et al.'s r^2 - |f - (f.d^)d^|^2 times a, without the rounding of
 * d^; a sign its bound cannot decide is decided exactly.
 */
#include "internal.h"
#include "numeric.h"

/* Exact sign of a r^2 - |d x f|^2 with f = fh + fl; *ok = 0 if unsure. */
static int
exact_disc_sign(const double *d, const dd *f, double r, int kl, int *ok)
{
	double e[RC_EXP_MAX], cr[RC_EXP_MAX], sq[RC_EXP_MAX], d2[2], r2[2];
	int n = 0, m, k, i, j0, j1;
	dd p;

	/* r and each term of d x f scaled by 2^-kl: exact, as they are
	   normal numbers, and the squares no longer underflow */
	r = ldexp(r, -kl);
	p = dd_two_prod(r, r);
	r2[0] = p.lo;
	r2[1] = p.hi;
	for (i = 0; i < 3; i++) {
		p = dd_two_prod(d[i], d[i]);
		d2[0] = p.lo;
		d2[1] = p.hi;
		m = rc__exp_mul(d2, 2, r2, 2, sq);
		n = n >= 0 ? rc__exp_add(e, n, sq, m, 1) : -1;
	}
	for (i = 0; i < 3; i++) {
		j0 = (i + 1) % 3;
		j1 = (i + 2) % 3;
		/* (d x f)_i = d_j0 f_j1 - d_j1 f_j0 */
		k = rc__exp_add_prod(cr, 0, d[j0], f[j1].hi);
		k = rc__exp_add_prod(cr, k, d[j0], f[j1].lo);
		k = rc__exp_add_prod(cr, k, -d[j1], f[j0].hi);
		k = rc__exp_add_prod(cr, k, -d[j1], f[j0].lo);
		for (m = 0; m < k; m++)
			cr[m] = ldexp(cr[m], -kl);
		m = rc__exp_mul(cr, k, cr, k, sq);
		n = n >= 0 && m >= 0 ? rc__exp_add(e, n, sq, m, -1) : -1;
	}
	*ok = n >= 0;
	return rc__exp_sign(e, n);
}

/* |f|^2 - r^2 exactly: its sign, and its value as an xd in *c. */
static int
exact_c(const dd *f, double r, int *ok, xd *c)
{
	double e[RC_EXP_MAX];
	int n = 0, i;

	for (i = 0; i < 3; i++) {
		n = rc__exp_add_prod(e, n, f[i].hi, f[i].hi);
		n = rc__exp_add_prod(e, n, 2 * f[i].hi, f[i].lo);
		n = rc__exp_add_prod(e, n, f[i].lo, f[i].lo);
	}
	n = rc__exp_add_prod(e, n, -r, r);
	*ok = n >= 0;
	if (*ok)
		*c = rc__exp_to_xd(e, n);
	return rc__exp_sign(e, n);
}

/*
 * Exact expansions lose bits only when a product underflows: trust them
 * when every nonzero scaled input is at least 2^-240.
 */
static int
exact_trusted(const double *d, const dd *f, double r, int kl)
{
	int i;

	if (kl != 0)
		return 0;	/* d_i^2 r^2 terms may have underflowed */
	if (r < 0x1p-240)
		return 0;
	for (i = 0; i < 3; i++) {
		if ((d[i] != 0 && fabs(d[i]) < 0x1p-240) ||
		    (f[i].hi != 0 && fabs(f[i].hi) < 0x1p-240) ||
		    (f[i].lo != 0 && fabs(f[i].lo) < 0x1p-600))
			return 0;
	}
	return 1;
}

/* Fill a hit from the scaled root ts (t = ts * 2^k). */
static void
sphere_hit(rc_result *res, const double *o, const double *d,
    const xd *F, const double *ds, xd ts, int k, unsigned need)
{
	rc_hit *h = &res->hits[res->nhits];
	double err, t = xd_to_double(ts, k, &err), len;
	int i;

	if (!isfinite(t)) {
		res->flags |= RC_FLAG_OVERFLOW;
		return;
	}
	h->t = t;
	if (need & RC_NEED_ERR)
		h->t_err = err;
	if (need & (RC_NEED_POINT | RC_NEED_STEPS))
		for (i = 0; i < 3; i++)
			h->point[i] = fma(t, d[i], o[i]);
	if (need & (RC_NEED_NORMAL | RC_NEED_STEPS)) {
		/*
		 * (p - c)/r, as the direction of f + t d: no division by a
		 * radius that may be subnormal.  A sphere too small to resolve
		 * its point gives the zero vector; then the normal faces the
		 * ray (-d for the entry, d for the exit).
		 */
		double v[3];
		int kv;

		for (i = 0; i < 3; i++)
			v[i] = (F[i].hi + ts.hi * ds[i]) + F[i].lo;
		kv = rc__exp3(v);
		for (i = 0; i < 3; i++)
			v[i] = ldexp(v[i], -kv);
		len = sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
		if (!(len > 0) || !isfinite(len)) {
			len = sqrt(ds[0] * ds[0] + ds[1] * ds[1] + ds[2] * ds[2]);
			for (i = 0; i < 3; i++)
				v[i] = res->nhits == 0 ? -ds[i] : ds[i];
		}
		for (i = 0; i < 3; i++)
			h->normal[i] = v[i] / len;
	}
	res->nhits++;
}

/* |x| within [2^-400, 2^400] or zero: products of four cannot leave the
   normal range. */
static int
moderate(double x)
{
	double a = fabs(x);

	return a == 0 || (a > 0x1p-400 && a < 0x1p400);
}

/*
 * The verdict alone (a shadow ray) in plain double, with a-priori bounds
 * on the rounding of each sign it needs: the discriminant's (Lagrange's
 * form), |f|^2 - r^2 and d.f.  Returns 1 hit, 0 miss, -1 when a bound
 * leaves a sign open (the caller then runs the double-double kernel).
 * Each bound is a few u times the magnitudes it comes from (u = 2^-53):
 * f = o - c rounds once, each product and sum once more.
 */
static int
sphere_hit_filter(const double *o, const double *d, const double *c,
    double r)
{
	double f[3], cr[3], bc[3], A = 0, B = 0, Bb = 0, L2 = 0, L2b = 0;
	double F2 = 0, R2 = r * r, AR2, disc, db, C, cb;
	int i, j, k;

	if (!moderate(r))
		return -1;
	for (i = 0; i < 3; i++) {
		if (!moderate(o[i]) || !moderate(c[i]) || !moderate(d[i]))
			return -1;
		f[i] = o[i] - c[i];
	}
	for (i = 0; i < 3; i++) {
		j = (i + 1) % 3;
		k = (i + 2) % 3;
		cr[i] = d[j] * f[k] - d[k] * f[j];
		bc[i] = 4 * RC_U * (fabs(d[j] * f[k]) + fabs(d[k] * f[j]));
		A += d[i] * d[i];
		B += d[i] * f[i];
		Bb += fabs(d[i] * f[i]);
		F2 += f[i] * f[i];
	}
	for (i = 0; i < 3; i++) {
		L2 += cr[i] * cr[i];
		L2b += (2 * fabs(cr[i]) + bc[i]) * bc[i];
	}
	AR2 = A * R2;
	disc = AR2 - L2;
	db = 8 * RC_U * (AR2 + L2) + 1.01 * L2b;
	if (fabs(disc) <= db)
		return -1;
	if (disc < 0)
		return 0;
	C = F2 - R2;
	cb = 7 * RC_U * (F2 + R2);
	if (fabs(C) <= cb)
		return -1;
	if (C < 0)
		return 1;	/* inside: the exit point is ahead */
	if (fabs(B) <= 5 * RC_U * Bb)
		return -1;
	return B < 0;
}

static int
sphere_stable(const double *o0, const double *d, const double *c0, double r0,
    unsigned need, rc_result *res)
{
	double ds[3], r, R, Rl;
	dd f[3];
	xd F[3], A, B, C, cr[3], L2, R2, disc, t[2];
	int k0 = 0, ef, ed, e, i, sgn, csgn, amb = 0, ok, n, k, kl;

	if ((need & ~(unsigned)RC_NEED_HIT) == 0) {
		int v = sphere_hit_filter(o0, d, c0, r0);

		if (v >= 0) {
			res->hit = v;
			return RC_OK;
		}
	}

	/* Translate to the centre exactly; f, r and d into [1/2, 1). */
	rc__center(o0, c0, r0, f, &k0, &ef);
	for (i = 0; i < 3; i++)
		F[i] = xd_dd(f[i], 0);
	r = ldexp(r0, -k0);
	R = ldexp(r, -ef);
	ed = rc__exp3(d);
	for (i = 0; i < 3; i++)
		ds[i] = ldexp(d[i], -ed);
	k = ef + k0 - ed;	/* t = ts * 2^k */

	A = xd_dot3(ds, ds);
	B = xd_add(xd_add(xd_mul_d(F[0], ds[0]), xd_mul_d(F[1], ds[1])),
	    xd_mul_d(F[2], ds[2]));
	for (i = 0; i < 3; i++)
		cr[i] = xd_sub(xd_mul_d(F[(i + 2) % 3], ds[(i + 1) % 3]),
		    xd_mul_d(F[(i + 1) % 3], ds[(i + 2) % 3]));
	/*
	 * A small sphere passed closely, seen from far away: |d x f| and r
	 * may be 2^-600 while |f| is 1, and their squares, which decide the
	 * case, would underflow.  Scale them together (disc * 2^(2 kl)).
	 */
	kl = rc__expo(fmax(fmax(fabs(cr[0].hi), fabs(cr[1].hi)),
	    fabs(cr[2].hi)));
	e = rc__expo(r) - ef;		/* R's exponent, even if R underflowed */
	if (e > kl)
		kl = e;
	if (kl > -300)
		kl = 0;
	Rl = ldexp(r, -ef - kl);
	for (i = 0; i < 3; i++)
		cr[i] = xd_ldexp(cr[i], -kl);
	L2 = xd_add(xd_add(xd_sqr(cr[0]), xd_sqr(cr[1])), xd_sqr(cr[2]));
	R2 = xd_prod(R, R);
	disc = xd_sub(xd_mul(A, xd_prod(Rl, Rl)), L2);
	C = xd_sub(xd_add(xd_add(xd_sqr(F[0]), xd_sqr(F[1])), xd_sqr(F[2])),
	    R2);

	sgn = xd_sign(disc);
	if (sgn == 0) {
		res->flags |= RC_FLAG_REFINED;
		sgn = exact_disc_sign(ds, f, R, kl, &ok);
		if (!ok || !exact_trusted(ds, f, R, kl))
			amb = 1;
	}
	/*
	 * The origin near the surface: |f|^2 - r^2 cancels, and the small
	 * root c/q inherits dd's error relative to |f|^2.  Then compute c
	 * exactly (Haines et al. do the same with a compensated product).
	 */
	csgn = xd_sign(C);
	if (csgn == 0 || fabs(C.hi) < 0x1p-24 * R2.hi) {
		xd Cx;
		int s = exact_c(f, R, &ok, &Cx);

		if (ok && exact_trusted(ds, f, R, 0)) {
			csgn = s;
			C = Cx;
		} else if (csgn == 0)
			csgn = C.hi > 0 ? 1 : C.hi < 0 ? -1 : 0;
	}
	if (amb) {
		res->flags |= RC_FLAG_AMBIGUOUS;
		res->kase = RC_CASE_ONE;
	} else
		res->kase = sgn > 0 ? RC_CASE_TWO : sgn == 0 ? RC_CASE_ONE :
		    RC_CASE_NONE;

	if (need & RC_NEED_STEPS) {
		rc_quad_steps *s = &res->steps.sphere;
		int kb = ed + ef + k0, kc = 2 * (ef + k0);
		dd b2 = dd_mul(xd_v(B), xd_v(B)), ac = dd_mul(xd_v(A), xd_v(C));

		for (i = 0; i < 3; i++)
			s->f[i] = ldexp(dd_round(f[i]), ef + k0);
		s->a = ldexp(dd_round(xd_v(A)), 2 * ed);
		s->b = ldexp(dd_round(xd_v(B)), kb + 1);
		s->c = ldexp(dd_round(xd_v(C)), kc);
		s->b2 = ldexp(dd_round(b2), 2 * kb + 2);
		s->ac4 = ldexp(dd_round(ac), 2 * ed + kc + 2);
		s->disc = ldexp(dd_round(xd_v(disc)), 2 * kb + 2 + 2 * kl);
		s->disc_err = XD_UP(ldexp(disc.e, 2 * kb + 2 + 2 * kl));
		if (sgn == 0 && !amb)
			s->disc = s->disc_err = 0;
	}

	if ((need & ~(unsigned)RC_NEED_HIT) == 0) {
		/* Verdict only: a front root exists iff the origin is inside
		   or on the sphere, or the roots lie ahead (b < 0). */
		res->hit = (sgn >= 0 || amb) && (csgn <= 0 || B.hi < 0);
		return RC_OK;
	}
	n = rc__quad_roots(A, B, C, disc, kl, amb ? 0 : sgn, amb, csgn == 0,
	    t);
	for (i = 0; i < n; i++)
		sphere_hit(res, o0, d, F, ds, t[i], k, need);
	if (need & RC_NEED_STEPS)
		for (i = 0; i < res->nhits; i++)
			res->steps.sphere.t[i] = res->hits[i].t;
	rc__finish_hits(res);
	return RC_OK;
}

/* textbook, qroots, haines: plain double, as a student would code them. */
static int
sphere_naive(const double *o, const double *d, const double *c, double r,
    unsigned need, int method, rc_result *res)
{
	double f[3], a, b, cc, disc, t[2];
	int i, n;

	for (i = 0; i < 3; i++)
		f[i] = o[i] - c[i];
	a = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
	b = 2 * (d[0] * f[0] + d[1] * f[1] + d[2] * f[2]);
	cc = f[0] * f[0] + f[1] * f[1] + f[2] * f[2] - r * r;
	if (method == RC_METHOD_HAINES) {
		/* disc = 4 a (r^2 - |f - (f.d/a) d|^2) */
		double s = 0.5 * b / a, l2 = 0;

		for (i = 0; i < 3; i++) {
			double li = f[i] - s * d[i];

			l2 += li * li;
		}
		disc = 4 * a * (r * r - l2);
	} else
		disc = b * b - 4 * a * cc;
	if (need & RC_NEED_STEPS) {
		rc_quad_steps *s = &res->steps.sphere;

		memcpy(s->f, f, sizeof f);
		s->a = a;
		s->b = b;
		s->c = cc;
		s->b2 = b * b;
		s->ac4 = 4 * a * cc;
		s->disc = disc;
	}
	n = rc__quad_naive(a, b, cc, disc, method != RC_METHOD_TEXTBOOK, t);
	if (n < 0) {
		res->flags |= RC_FLAG_NONFINITE;
		res->kase = RC_CASE_NONE;
		rc__finish_hits(res);
		return RC_OK;
	}
	res->kase = n == 2 ? RC_CASE_TWO : n == 1 ? RC_CASE_ONE : RC_CASE_NONE;
	for (i = 0; i < n; i++) {
		rc_hit *h = &res->hits[i];
		int j;

		h->t = t[i];
		for (j = 0; j < 3; j++) {
			h->point[j] = o[j] + t[i] * d[j];
			h->normal[j] = (h->point[j] - c[j]) / r;
		}
		if (need & RC_NEED_STEPS)
			res->steps.sphere.t[i] = t[i];
	}
	res->nhits = n;
	rc__finish_hits(res);
	return RC_OK;
}

int
RC_API(ray_sphere)(const rc_ray *ray, const rc_sphere *s, unsigned need, int method,
    rc_result *res)
{
	double o[3], d[3], c[3];
	int st;

	RC_DISPATCH(ray_sphere, (ray, s, need, method, res));

	if (res == NULL || ray == NULL || s == NULL)
		return rc__fail(res, RC_ENULL);
	rc__fail(res, RC_OK);
	if ((st = rc__ray_in(ray, 0, o, d)) != RC_OK)
		return rc__fail(res, st);
	rc__vec_in(s->c, ray->dim, c);
	if (!rc__finite3(c) || !isfinite(s->r))
		return rc__fail(res, RC_ENONFINITE);
	if (rc__zero3(d))
		return rc__fail(res, RC_EDIRECTION);
	if (!(s->r > 0))
		return rc__fail(res, RC_ERADIUS);
	switch (method) {
	case RC_METHOD_STABLE:
		return sphere_stable(o, d, c, s->r, need, res);
	case RC_METHOD_TEXTBOOK:
	case RC_METHOD_QROOTS:
	case RC_METHOD_HAINES:
		return sphere_naive(o, d, c, s->r, need, method, res);
	default:
		return rc__fail(res, RC_EMETHOD);
	}
}
