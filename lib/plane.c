/*
 * plane.c: ray-plane (ray-line in 2D).
 *
 * The notes insert r(t) into p.n - D = 0: t = (D - o.n)/(d.n).  d.n = 0
 * has two cases (DESIGN.md): parallel, or the ray lies in the plane.
 * Naively, D - o.n cancels for far origins, o.n overflows for huge
 * inputs and d.n underflows for grazing rays with tiny normals.
 *
 * The stable method, as for the sphere, in three layers:
 *  1. plane_fast: the signs of the numerator and the denominator from
 *     plain double with a-priori bounds (a shadow ray), and for t both as
 *     compensated dot products (Ogita, Rump and Oishi's Dot2), whose
 *     quotient is certified to 4 ulp;
 *  2. plane_dd: double-double with running bounds, scaled by powers of
 *     two (the derivation, t_err, and whatever layer 1 leaves);
 *  3. exact arithmetic (bz.h) for every sign the bounds leave open.
 */
#include "internal.h"
#include "numeric.h"
#include "bz.h"

/* ------------------------------------------------------------------ */
/* Exact predicates (layer 3). */

/*
 * num = D - o.n (or (p - o).n with has_point) and den = d.n exactly, and
 * num - x den (degree 3) when want_x.
 */
static void
ex_plane(const double *o, const double *d, const rc_plane *pl, double x,
    int want_x, int *snum, int *sden, int *sx)
{
	RC_BZ(num, 2);
	RC_BZ(num2, 2);
	RC_BZ(den, 2);
	RC_BZ(den2, 2);
	RC_BZ(f, 1);
	RC_BZ(t, 2);
	RC_BZ(v, 3);
	int i;

	rc__bz_set(&num, pl->has_point ? 0 : pl->D);
	rc__bz_set(&den, 0);
	for (i = 0; i < 3; i++) {
		if (pl->has_point) {
			rc__bz_diff(&f, pl->p[i], o[i]);
			rc__bz_mul_d(&t, &f, pl->n[i]);
			rc__bz_add(&num2, &num, &t);
		} else
			rc__bz_add_prod(&num2, &num, -o[i], pl->n[i]);
		rc__bz_copy(&num, &num2);
		rc__bz_add_prod(&den2, &den, d[i], pl->n[i]);
		rc__bz_copy(&den, &den2);
	}
	*snum = rc__bz_sign(&num);
	*sden = rc__bz_sign(&den);
	if (want_x) {
		RC_BZ(xden, 3);

		rc__bz_mul_d(&xden, &den, x);
		rc__bz_sub(&v, &num, &xden);
		*sx = rc__bz_sign(&v);
	}
}

/* Is t = num/den (den != 0) >= x (le: <= x), exactly? */
static int
ex_t_vs(const double *o, const double *d, const rc_plane *pl, double x,
    int le)
{
	int sn, sd, sx;

	ex_plane(o, d, pl, x, 1, &sn, &sd, &sx);
	return (le ? -sx : sx) * sd >= 0;
}

/* lo <= t <= hi for t within err of the exact num/den, else exactly. */
static int
front(const double *o, const double *d, const rc_plane *pl,
    const rc_ray *ray, double t, double err, unsigned *flags)
{
	double hi = rc__hi(ray);
	int ge = rc__ge_bound(t, err, ray->tmin), le = rc__ge_bound(hi, err, t);

	if (ge < 0 || le < 0)
		*flags |= RC_FLAG_REFINED;
	if (ge < 0)
		ge = ex_t_vs(o, d, pl, ray->tmin, 0);
	if (ge && le < 0)
		le = ex_t_vs(o, d, pl, hi, 1);
	return ge && le;
}

/* ------------------------------------------------------------------ */
/* The fast path (layer 1). */

/*
 * Bounds, as in sphere.c: u = 2^-53, gamma(n) = n u/(1 - n u), each
 * constant rounded up with room for the rounding of the bound itself.
 * The fast path runs when the magnitude sums below are at most 2^200 and
 * the interval's ends at most 2^100 (so nothing overflows; |t| itself is
 * checked), and FAST_SLACK (2^-800) covers the absolute error of
 * products that underflow (at most 2^-1075 each, times factors below
 * 2^210, fewer than 2^6 of them).
 */
#define FAST_SLACK 0x1p-800

/*
 * Dot2 (Ogita, Rump and Oishi, "Accurate sum and dot product", 2005):
 * x.y as an unevaluated pair hi + lo.  Every TwoProduct and TwoSum is
 * exact, so x.y = hi + (the exact sum of the error terms), which lo sums
 * in floating point: with n products the error terms add to at most
 * n u sum |x_i y_i| (1 + u), and summing 2n - 1 of them rounds with
 * gamma(2n): |hi + lo - x.y| <= 2 n^2 u^2 sum |x_i y_i| (1 + 4nu).
 * *mag gets sum |fl(x_i y_i)|, which is within u of sum |x_i y_i|.
 */
static double
dot2(const double *x, const double *y, int n, double *lo, double *mag)
{
	double p = x[0] * y[0], s = fma(x[0], y[0], -p), m = fabs(p);
	int i;

	for (i = 1; i < n; i++) {
		double h = x[i] * y[i], r = fma(x[i], y[i], -h);
		double q = p + h, z = q - p;

		s += ((p - (q - z)) + (h - z)) + r;
		p = q;
		m += fabs(h);
	}
	*lo = s;
	*mag = m;
	return p;
}

static int plane_general(const rc_ray *, const rc_plane *, unsigned, int,
    rc_result *);

/*
 * The verdict alone: num and den in double, their signs certified.
 * den = d.n is within gamma(3) dm; num = D - o.n within gamma(4) om
 * (with a point, each p_i - o_i rounds once more: gamma(5)).  t >= x iff
 * num - x den has den's sign; fl(num - fl(x den)) is within its two
 * roundings and the bounds above, times |x| for den's.
 * Returns 1 or 0, or -1 to fall back.
 */
static int
plane_fast_hit(const double *o, const double *d, const rc_plane *pl,
    double lo, double hi)
{
	const double *n = pl->n;
	double den, dm, num, om, eden, enm, x, ex;
	int i, sd, valid;

	den = d[0] * n[0] + d[1] * n[1] + d[2] * n[2];
	dm = fabs(d[0] * n[0]) + fabs(d[1] * n[1]) + fabs(d[2] * n[2]);
	if (pl->has_point) {
		num = om = 0;
		for (i = 0; i < 3; i++) {
			double fi = (pl->p[i] - o[i]) * n[i];

			num += fi;
			om += fabs(fi);
		}
	} else {
		num = pl->D - (o[0] * n[0] + o[1] * n[1] + o[2] * n[2]);
		om = fabs(pl->D) + fabs(o[0] * n[0]) + fabs(o[1] * n[1]) +
		    fabs(o[2] * n[2]);
	}
	/*
	 * Valid input in range in one test: x * 0 is NaN for an infinite x,
	 * so dm and om are finite only when every input is.  d = 0 or n = 0
	 * make den = 0, which no bound certifies: plane_general then says why.
	 */
	valid = (dm <= 0x1p200) & (om <= 0x1p200) & (fabs(lo) <= 0x1p100) &
	    (lo <= hi) & ((hi == INFINITY) | (fabs(hi) <= 0x1p100));
	eden = 4 * RC_U * dm + FAST_SLACK;
	enm = 6 * RC_U * om + FAST_SLACK;
	if (!valid || !(fabs(den) > eden))
		return -1;
	sd = den > 0 ? 1 : -1;
	if (lo == 0 && hi == INFINITY) {
		if (!(fabs(num) > enm))
			return -1;
		return (num > 0) == (sd > 0);
	}
	x = num - lo * den;
	ex = enm + fabs(lo) * eden + 2.01 * RC_U * (fabs(lo * den) + fabs(x));
	if (!(fabs(x) > ex))
		return -1;
	if ((x > 0 ? 1 : -1) != sd)
		return 0;
	if (hi == INFINITY)
		return 1;
	x = hi * den - num;
	ex = enm + fabs(hi) * eden + 2.01 * RC_U * (fabs(hi * den) + fabs(x));
	if (!(fabs(x) > ex))
		return -1;
	return (x > 0 ? 1 : -1) == sd;
}

/*
 * t with a certified 4 ulp: num and den by Dot2 (bounds 32u^2 om and
 * 18u^2 dm, with point's p - o by TwoSum, whose low parts add below
 * 4u^2 om more), then t0 = nh/dh and one correction with the exact
 * remainder nh - t0 dh (an FMA): t is then within u|t| + 16u^2|t| of
 * (nh + nl)/(dh + dl), which is within |t| (eN/|N| + eD/|D|) (1.01) of
 * the exact quotient when both are more than 2^20 times their bounds.
 * Returns 1 when that is at most 4u|t|.
 */
static int
plane_fast_t(const double *o, const double *d, const rc_plane *pl,
    double *tp)
{
	const double *n = pl->n;
	double x[4], y[4], nh, nl, om, dh, dl, dm, eN, eD, t0, rho, t, ext;
	int i, k = 0;

	dh = dot2(d, n, 3, &dl, &dm);
	if (pl->has_point) {
		double extra = 0, fm = 0;

		for (i = 0; i < 3; i++) {
			double fh = pl->p[i] - o[i], z = fh - pl->p[i];
			double fl = (pl->p[i] - (fh - z)) - (o[i] + z);

			x[i] = fh;
			y[i] = n[i];
			extra += fl * n[i];
			fm += fabs(fl * n[i]);
		}
		nh = dot2(x, y, 3, &nl, &om);
		nl += extra;
		eN = 19 * RC_U2 * om + 4 * RC_U * fm + FAST_SLACK;
	} else {
		x[k] = pl->D;
		y[k++] = 1;
		for (i = 0; i < 3; i++) {
			x[k] = -o[i];
			y[k++] = n[i];
		}
		nh = dot2(x, y, 4, &nl, &om);
		eN = 33 * RC_U2 * om + FAST_SLACK;
	}
	eD = 19 * RC_U2 * dm + FAST_SLACK;
	/* far from zero, so that the relative errors stay linear (the
	   1.01 below covers (1 + 2^-19)^2) */
	if (!(fabs(nh + nl) > 0x1p20 * eN) || !(fabs(dh + dl) > 0x1p20 * eD))
		return 0;
	/* renormalize (TwoSum, exact): Dot2's lo part need not be small
	   against its hi part, and the correction below divides by dh */
	rc__renorm(&nh, &nl);
	rc__renorm(&dh, &dl);
	t0 = nh / dh;
	rho = (fma(-t0, dh, nh) + nl) - t0 * dl;
	t = t0 + rho / dh;
	ext = 1.01 * RC_U * fabs(t) + fabs(t) * (1.01 * (eN / fabs(nh + nl) +
	    eD / fabs(dh + dl)) + 16 * RC_U2);
	*tp = t;
	return isfinite(t) && t != 0 && ext <= 4 * RC_U * fabs(t);
}

/*
 * Layer 1, and the entry of every call: see sphere.c's sphere_fast for
 * the shape.  Falls back to plane_general for whatever it cannot certify
 * or is not for.
 */
RC_NOINLINE static int
plane_fast(const rc_ray *ray, const rc_plane *pl, unsigned need, int method,
    rc_result *res)
{
	const double *o, *d;
	double t, lo, hi, n2;
	rc_hit *h;
	int i, v;

	if (res == NULL || ray == NULL || pl == NULL || ray->dim != 3 ||
	    method != RC_METHOD_STABLE || (need & (RC_NEED_STEPS | RC_NEED_ERR)))
		return plane_general(ray, pl, need, method, res);
	o = ray->o;
	d = ray->d;
	lo = ray->tmin;
	hi = ray->tmax;
	v = plane_fast_hit(o, d, pl, lo, hi);
	if (v < 0)
		return plane_general(ray, pl, need, method, res);
	if ((need & ~(unsigned)RC_NEED_HIT) == 0) {
		rc__fail(res, RC_OK);
		res->kase = RC_CASE_ONE;
		res->hit = v;
		return RC_OK;
	}
	if (!v && !(need & RC_NEED_ALL)) {
		rc__fail(res, RC_OK);
		res->kase = RC_CASE_ONE;
		return RC_OK;
	}
	n2 = pl->n[0] * pl->n[0] + pl->n[1] * pl->n[1] + pl->n[2] * pl->n[2];
	if (!plane_fast_t(o, d, pl, &t) || ((need & RC_NEED_NORMAL) &&
	    !(n2 >= 0x1p-900 && n2 <= 0x1p900)))
		return plane_general(ray, pl, need, method, res);
	rc__fail(res, RC_OK);
	res->kase = RC_CASE_ONE;
	h = rc__new_hit(res);
	h->t = t;
	h->front = v;
	if (need & RC_NEED_POINT)
		for (i = 0; i < 3; i++)
			h->point[i] = fma(t, d[i], o[i]);
	if (need & RC_NEED_NORMAL) {
		double len = sqrt(n2);

		for (i = 0; i < 3; i++)
			h->normal[i] = pl->n[i] / len;
	}
	res->hit = v;
	res->nearest = v ? 0 : -1;
	return RC_OK;
}

/* ------------------------------------------------------------------ */
/* The double-double kernel (layer 2). */

/*
 * The numerator (D - o.n, or (p - o).n with has_point) as xd times
 * 2^*kn.  Where the bound leaves its sign open, or it cancels against
 * its terms (an origin far off a plane it nearly touches), it is
 * replaced by the exact value, rounded to dd.
 */
static xd
numerator(const double *o, const double *ns, int en, const rc_plane *pl,
    int *kn, int *sgn)
{
	double big = 0;
	xd s;
	int i, eo, k;

	if (pl->has_point) {
		dd f[3];
		double fh[3];
		int h = rc__big(pl->p, 3) || rc__big(o, 3);

		for (i = 0; i < 3; i++) {
			f[i] = dd_diff(pl->p[i], o[i], h);
			fh[i] = f[i].hi;
		}
		eo = rc__exp3(fh);
		s = xd_d(0);
		for (i = 0; i < 3; i++) {
			xd fi = { ldexp(f[i].hi, -eo), ldexp(f[i].lo, -eo), 0 };

			s = xd_add(s, xd_mul_d(fi, ns[i]));
			big = fmax(big, fabs(fi.hi * ns[i]));
		}
		*kn = eo + h + en;
	} else {
		double os[3];
		int eD = rc__expo(pl->D);

		eo = rc__exp3(o);
		k = eo > eD - en ? eo : eD - en;	/* common exponent */
		for (i = 0; i < 3; i++)
			os[i] = ldexp(o[i], -k);
		s = xd_d(ldexp(pl->D, -k - en));
		big = fabs(s.hi);
		for (i = 0; i < 3; i++) {
			dd p = dd_two_prod(os[i], ns[i]);

			s = xd_sub(s, xd_dd(p, RC_SLACK(p.hi, os[i] == 0,
			    ns[i] == 0)));
			big = fmax(big, fabs(p.hi));
		}
		*kn = k + en;
	}
	*sgn = xd_sign(s);
	if (*sgn == 0 || fabs(s.hi) < 0x1p-40 * big) {
		RC_BZ(num, 2);
		RC_BZ(t, 2);
		RC_BZ(f, 1);
		RC_BZ(fn, 2);

		/* the exact value, from the unscaled inputs, times 2^-kn */
		rc__bz_set(&num, pl->has_point ? 0 : pl->D);
		for (i = 0; i < 3; i++) {
			if (pl->has_point) {
				rc__bz_diff(&f, pl->p[i], o[i]);
				rc__bz_mul_d(&fn, &f, pl->n[i]);
				rc__bz_add(&t, &num, &fn);
			} else
				rc__bz_add_prod(&t, &num, -o[i], pl->n[i]);
			rc__bz_copy(&num, &t);
		}
		*sgn = rc__bz_sign(&num);
		rc__bz_scale(&t, &num, -*kn);
		s = rc__bz_to_xd(&t);
	}
	return s;
}

static void
plane_dd(const double *o, const double *d, const rc_plane *pl,
    const rc_ray *ray, unsigned need, rc_result *res)
{
	double ns[3], ds[3], err, t;
	int en = rc__exp3(pl->n), ed = rc__exp3(d), kn, i, nsgn, dsgn;
	xd num, den;
	rc_hit *h = NULL;

	for (i = 0; i < 3; i++) {
		ns[i] = ldexp(pl->n[i], -en);
		ds[i] = ldexp(d[i], -ed);
	}
	num = numerator(o, ns, en, pl, &kn, &nsgn);
	den = xd_dot3(ds, ns);
	dsgn = xd_sign(den);
	if (dsgn == 0 || fabs(den.hi) < 0x1p-40 * (fabs(ds[0] * ns[0]) +
	    fabs(ds[1] * ns[1]) + fabs(ds[2] * ns[2]))) {
		/* a grazing ray: d.n exactly (it may be 0: parallel), from the
		   unscaled inputs (scaling a subnormal down may lose a bit) */
		RC_BZ(e, 2);
		RC_BZ(e2, 2);

		if (dsgn == 0)
			res->flags |= RC_FLAG_REFINED;
		rc__bz_set(&e, 0);
		for (i = 0; i < 3; i++) {
			rc__bz_add_prod(&e2, &e, d[i], pl->n[i]);
			rc__bz_copy(&e, &e2);
		}
		dsgn = rc__bz_sign(&e);
		rc__bz_scale(&e2, &e, -(ed + en));
		den = rc__bz_to_xd(&e2);
	}
	if (need & RC_NEED_STEPS) {
		rc_plane_steps *s = &res->steps.plane;

		memset(s, 0, sizeof *s);
		s->num = nsgn == 0 ? 0 : ldexp(dd_round(xd_v(num)), kn);
		s->den = dsgn == 0 ? 0 : ldexp(dd_round(xd_v(den)), ed + en);
		if (pl->has_point) {
			xd D = xd_d(0);
			int ep = rc__exp3(pl->p);

			for (i = 0; i < 3; i++)
				D = xd_add(D, xd_prod(ldexp(pl->p[i], -ep), ns[i]));
			s->D = ldexp(dd_round(xd_v(D)), ep + en);
		} else
			s->D = pl->D;
	}
	if (dsgn == 0) {
		res->kase = nsgn == 0 ? RC_CASE_CONTAINED : RC_CASE_PARALLEL;
		if (res->kase == RC_CASE_CONTAINED) {
			/* every t is a hit: the first of the interval is reported */
			h = rc__new_hit(res);
			h->t = ray->tmin;
			h->front = 1;
			if (need & (RC_NEED_POINT | RC_NEED_STEPS))
				for (i = 0; i < 3; i++)
					h->point[i] = ray->tmin == 0 ? o[i] :
					    fma(ray->tmin, d[i], o[i]);
			if (need & RC_NEED_STEPS)
				res->steps.plane.t = ray->tmin;
		}
	} else {
		res->kase = RC_CASE_ONE;
		if (nsgn == 0) {
			t = 0;
			err = 0;
		} else {
			/* Both near 1 before dividing: an exact den of 2^-940
			   (a grazing ray) keeps its bound finite. */
			int kq = rc__expo(num.hi), kd = rc__expo(den.hi);

			t = xd_to_double(xd_div(xd_ldexp(num, -kq),
			    xd_ldexp(den, -kd)), kn - ed - en + kq - kd, &err);
		}
		if (!isfinite(t))
			res->flags |= RC_FLAG_OVERFLOW;
		else {
			int fr = nsgn == 0 ? ray->tmin <= 0 && 0 <= ray->tmax :
			    front(o, d, pl, ray, t, err, &res->flags);

			h = rc__new_hit(res);
			h->t = t;
			h->front = fr;
			if (need & RC_NEED_ERR)
				h->t_err = err;
			if (need & (RC_NEED_POINT | RC_NEED_STEPS))
				for (i = 0; i < 3; i++)
					h->point[i] = fma(t, d[i], o[i]);
			if (need & RC_NEED_STEPS)
				res->steps.plane.t = t;
		}
	}
	if (h && (need & (RC_NEED_NORMAL | RC_NEED_STEPS))) {
		double len = sqrt(ns[0] * ns[0] + ns[1] * ns[1] + ns[2] * ns[2]);

		for (i = 0; i < 3; i++)
			h->normal[i] = ns[i] / len;
	}
	rc__finish_hits(res);
}

/* ------------------------------------------------------------------ */

static int
plane_textbook(const double *o, const double *d, const rc_plane *pl,
    const rc_ray *ray, unsigned need, rc_result *res)
{
	const double *n = pl->n;
	double D, num, den, t, len;
	int i;
	rc_hit *h;

	D = pl->has_point ? pl->p[0] * n[0] + pl->p[1] * n[1] +
	    pl->p[2] * n[2] : pl->D;
	num = D - (o[0] * n[0] + o[1] * n[1] + o[2] * n[2]);
	den = d[0] * n[0] + d[1] * n[1] + d[2] * n[2];
	if (need & RC_NEED_STEPS) {
		memset(&res->steps.plane, 0, sizeof res->steps.plane);
		res->steps.plane.D = D;
		res->steps.plane.num = num;
		res->steps.plane.den = den;
	}
	if (!isfinite(num) || !isfinite(den)) {
		res->flags |= RC_FLAG_NONFINITE;
		res->kase = RC_CASE_ONE;
		return RC_OK;
	}
	if (den == 0) {
		res->kase = num == 0 ? RC_CASE_CONTAINED : RC_CASE_PARALLEL;
		if (num != 0)
			return RC_OK;
		t = ray->tmin;
	} else {
		res->kase = RC_CASE_ONE;
		t = num / den;
		if (!isfinite(t)) {
			res->flags |= RC_FLAG_NONFINITE;
			return RC_OK;
		}
	}
	if (need & RC_NEED_STEPS)
		res->steps.plane.t = t;
	h = rc__new_hit(res);
	h->t = t;
	h->front = t >= ray->tmin && t <= ray->tmax;
	len = sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
	for (i = 0; i < 3; i++) {
		if (need & (RC_NEED_POINT | RC_NEED_STEPS))
			h->point[i] = o[i] + t * d[i];
		if (need & (RC_NEED_NORMAL | RC_NEED_STEPS))
			h->normal[i] = n[i] / len;
	}
	rc__finish_hits(res);
	return RC_OK;
}

/*
 * Everything the fast path leaves: full checks first, then the fast path
 * once more for a 2D exercise (as the 3D one with z = 0), then the
 * double-double kernel.
 */
RC_NOINLINE static int
plane_general(const rc_ray *ray, const rc_plane *pl0, unsigned need,
    int method, rc_result *res)
{
	double o[3], d[3];
	uint64_t m, a;
	rc_plane pl;
	int st;

	if (res == NULL || ray == NULL || pl0 == NULL)
		return rc__fail(res, RC_ENULL);
	rc__fail(res, RC_OK);
	if ((st = rc__ray_in(ray, 0, o, d, &m)) != RC_OK)
		return rc__fail(res, st);
	pl = *pl0;
	rc__vec_in(pl0->n, ray->dim, pl.n);
	rc__vec_in(pl0->p, ray->dim, pl.p);
	a = rc__amax3(pl.n);
	m = m > a ? m : a;
	a = pl.has_point ? rc__amax3(pl.p) : rc__abits(pl.D);
	m = m > a ? m : a;
	if (m >= RC_BITS_INF)
		return rc__fail(res, RC_ENONFINITE);
	if (rc__zero3(d))
		return rc__fail(res, RC_EDIRECTION);
	if (rc__zero3(pl.n))
		return rc__fail(res, RC_ENORMAL);
	switch (method) {
	case RC_METHOD_STABLE:
		if (!(need & (RC_NEED_STEPS | RC_NEED_ERR))) {
			if (ray->dim == 2) {
				rc_ray r3 = *ray;

				memcpy(r3.o, o, sizeof o);
				memcpy(r3.d, d, sizeof d);
				r3.dim = 3;
				return plane_fast(&r3, &pl, need, method, res);
			}
			res->flags = RC_FLAG_FALLBACK;
		}
		plane_dd(o, d, &pl, ray, need, res);
		return RC_OK;
	case RC_METHOD_TEXTBOOK:
		return plane_textbook(o, d, &pl, ray, need, res);
	default:
		return rc__fail(res, RC_EMETHOD);
	}
}

int
RC_API(ray_plane)(const rc_ray *ray, const rc_plane *pl, unsigned need,
    int method, rc_result *res)
{
	RC_DISPATCH(ray_plane, (ray, pl, need, method, res));
	return plane_fast(ray, pl, need, method, res);
}
