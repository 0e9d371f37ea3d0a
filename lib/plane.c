/*
 * plane.c: ray-plane (ray-line in 2D).
 *
 * The notes insert r(t) into p.n - D = 0: t = (D - o.n)/(d.n).  d.n = 0
 * has two cases (raycalc(1), plane): parallel, or the ray lies in the plane.
 * Naively, D - o.n cancels for far origins, o.n overflows for huge
 * inputs and d.n underflows for grazing rays with tiny normals.
 *
 * The stable method, as for the sphere, in three layers:
 *  1. plane_fast: the signs of the numerator and the denominator from
 *     plain double with a-priori bounds (a shadow ray), and for t both as
 *     compensated dot products (Ogita, Rump and Oishi's Dot2), whose
 *     quotient is certified to 4 ulp;
 *  2. plane_ex: the numerator and denominator exactly, t their quotient
 *     in double-double with exponents of its own (the derivation, t_err,
 *     and whatever layer 1 leaves);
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
RC_INLINE double
dot2(const double *x, const double *y, int n, double *lo, double *mag)
{
	double p = x[0] * y[0], s = fma(x[0], y[0], -p), m = fabs(p);
	int i;

	RC_UNROLL3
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
 * The default interval's certificate, t >= 0 iff num and den agree in
 * sign: den within 4u dm and num within 6u om (plane_fast_hit derives
 * them), dm + om <= 2^100 saying that every input is finite (x * 0 is
 * NaN).  1 or 0, or -1 where the bounds do not decide.
 */
RC_INLINE int
plane_sign0(double num, double den, double dm, double om)
{
	return ((dm + om <= 0x1p100) & (fabs(den) > 4 * RC_U * dm +
	    FAST_SLACK) & (fabs(num) > 6 * RC_U * om + FAST_SLACK)) ?
	    rc__same_sign(num, den) : -1;
}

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
	if (lo == 0 && hi == INFINITY)
		return plane_sign0(num, den, dm, om);
	eden = 4 * RC_U * dm + FAST_SLACK;
	enm = 6 * RC_U * om + FAST_SLACK;
	valid = (dm + om + fabs(lo) <= 0x1p100) & (lo <= hi) &
	    ((hi == INFINITY) | (fabs(hi) <= 0x1p100));
	if (!valid || !(fabs(den) > eden))
		return -1;
	sd = den > 0 ? 1 : -1;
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
 * t with a certified 4 ulp: num and den by Dot2 (bounds 33u^2 om and
 * 19u^2 dm, with point's p - o by TwoSum, whose low parts add below
 * 4u^2 om more), then t0 = nh/dh and one correction with the exact
 * remainder nh - t0 dh (an FMA): t is then within u|t| + 16u^2|t| of
 * (nh + nl)/(dh + dl), which is within |t| (eN/|N| + eD/|D|) (1.01) of
 * the exact quotient N/D when both are more than 2^20 times their bounds
 * (the 1.01 covers (1 + 2^-19)^2 and |fl(nh + nl)| against |N|).
 * Altogether 1.01u|t| + |t| (1.01 (eN/|N| + eD/|D|) + 16u^2), which is
 * at most 4u|t| when eN <= 1.4u|N| and eD <= 1.4u|D| (1.01 * 2.8u + 1.01u
 * + 16u^2 < 3.9u): that test needs no division, and implies the 2^20.
 * Returns 1 when it holds, with *terr the bound itself under want_err
 * (else 4u|t|); *mag the magnitude sum the caller's range test needs
 * (dm + om: finite and small only for valid input in range).
 */
RC_NOINLINE static int
plane_fast_t(const double *o, const double *d, const rc_plane *pl,
    int want_err, double *tp, double *terr, double *mag)
{
	const double *n = pl->n;
	double x[4], y[4], nh, nl, om, dh, dl, dm, eN, eD, t0, rho, t, N, Dn;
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
	*mag = dm + om;
	N = fabs(nh + nl);
	Dn = fabs(dh + dl);
	if (!((eN <= 1.4 * RC_U * N) & (eD <= 1.4 * RC_U * Dn)))
		return 0;
	/* renormalize (TwoSum, exact): Dot2's lo part need not be small
	   against its hi part, and the correction below divides by dh */
	rc__renorm(&nh, &nl);
	rc__renorm(&dh, &dl);
	t0 = nh / dh;
	rho = (fma(-t0, dh, nh) + nl) - t0 * dl;
	t = t0 + rho / dh;
	*tp = t;
	*terr = want_err ? XD_UP(1.01 * RC_U * fabs(t) + fabs(t) *
	    (1.01 * (eN / N + eD / Dn) + 16 * RC_U2)) : 4 * RC_U * fabs(t);
	return fabs(t) <= DBL_MAX && t != 0;
}

/*
 * The fast path's rescue (sphere.c's sphere_rescue): the call once more
 * on a copy scaled by powers of two, exactly.  The normal n by 2^kn of
 * its own (to [1, 2)); the origin, and the plane's point or D 2^kn, by
 * 2^kp (so D by 2^(kn + kp), n.x = D staying the same plane); d by 2^kd.
 * num = D - n.o and den = n.d then scale by 2^(kn + kp) and 2^(kn + kd),
 * and t by 2^(kp - kd): the filter's bounds are relative (or absolute by
 * FAST_SLACK, far below the scaled values), so the scaled call's
 * certified verdict is the exercise's own, and t and t_err come back
 * exactly (rc__rescale_out) or plane_general runs on the input.
 */
#define PLANE_SLOW() (scaled ? RC__RESCUE_NO : plane_rescue(ray, pl, need, \
	method, res))

RC_NOINLINE static int plane_fast_v(const rc_ray *, const rc_plane *,
    unsigned, int, rc_result *, int);
RC_NOINLINE static int plane_fast_tv(const rc_ray *, const rc_plane *,
    unsigned, int, rc_result *, int);

static int
plane_rescue(const rc_ray *ray, const rc_plane *pl, unsigned need,
    int method, rc_result *res)
{
	/* n free; the point a position, or D = n.p a position times n */
	static const struct rc__fields bypoint = { 2,
		{ offsetof(rc_plane, n), offsetof(rc_plane, p) }, { 3, 3 },
		{ RC__FREE, RC__POS }, { 0 } };
	static const struct rc__fields byD = { 2,
		{ offsetof(rc_plane, n), offsetof(rc_plane, D) }, { 3, 1 },
		{ RC__FREE, RC__POSX }, { 0, 0 } };
	rc_ray r2;
	rc_plane p2;
	int ks, st;

	if (!rc__rescale_in(ray, &r2, pl, &p2, sizeof p2, pl->has_point ?
	    &bypoint : &byD, need, &ks) ||
	    (st = (need & ~(unsigned)RC_NEED_HIT) == 0 ?
	    plane_fast_v(&r2, &p2, need, method, res, 1) :
	    plane_fast_tv(&r2, &p2, need, method, res, 1)) == RC__RESCUE_NO ||
	    !rc__rescale_out(ray, res, need, ks))
		return plane_general(ray, pl, need, method, res);
	return st;
}

/* The verdict alone (need = RC_NEED_HIT), from plane_fast_hit's signs. */
RC_NOINLINE static int
plane_fast_v(const rc_ray *ray, const rc_plane *pl, unsigned need,
    int method, rc_result *res, int scaled)
{
	int v = plane_fast_hit(ray->o, ray->d, pl, ray->tmin, ray->tmax);

	if (v < 0)
		return PLANE_SLOW();
	rc__head(res, v, -1, RC_CASE_ONE);
	return RC_OK;
}

/*
 * A t: from plane_fast_t, and its verdict from that t and its bound (no
 * second pass over the inputs).
 */
RC_NOINLINE static int
plane_fast_tv(const rc_ray *ray, const rc_plane *pl, unsigned need,
    int method, rc_result *res, int scaled)
{
	const double *o = ray->o, *d = ray->d;
	double t, terr, lo = ray->tmin, hi = ray->tmax, n2 = 0, mag;
	rc_hit *h;
	int i, v;

	/*
	 * The range test of plane_fast_hit on the magnitude sums (NaN or
	 * infinite for invalid input), then the verdict: the exact t lies
	 * within terr of t.
	 */
	if (!plane_fast_t(o, d, pl, need & RC_NEED_ERR, &t, &terr, &mag) ||
	    !((mag + fabs(lo) <= 0x1p100) & (lo <= hi) &
	    ((hi == INFINITY) | (fabs(hi) <= 0x1p100))))
		return PLANE_SLOW();
	v = rc__ge_bound(t, terr, lo);
	i = rc__ge_bound(rc__hi(ray), terr, t);
	if ((v < 0) | (i < 0))
		return PLANE_SLOW();
	v &= i;
	if (need & RC_NEED_NORMAL) {
		n2 = pl->n[0] * pl->n[0] + pl->n[1] * pl->n[1] +
		    pl->n[2] * pl->n[2];
		if (!(n2 >= 0x1p-900 && n2 <= 0x1p900))
			return PLANE_SLOW();
	}
	rc__head(res, v, v - 1, RC_CASE_ONE);
	/*
	 * The hit is filled either way and listed when it counts (or ALL
	 * asks for it): no branch on the verdict, which is a coin flip per
	 * call on a random stream of rays.
	 */
	h = rc__new_hit(res);
	res->nhits = v | ((need & RC_NEED_ALL) != 0);
	h->t = t;
	h->front = v;
	if (need & RC_NEED_ERR)
		h->t_err = terr;
	if (need & RC_NEED_POINT)
		for (i = 0; i < 3; i++)
			h->point[i] = fma(t, d[i], o[i]);
	if (need & RC_NEED_NORMAL) {
		double len = sqrt(n2);

		for (i = 0; i < 3; i++)
			h->normal[i] = pl->n[i] / len;
	}
	return RC_OK;
}

/*
 * Layer 1, and the entry of every call: see sphere.c's sphere_fast for
 * the shape.  Its two halves are functions of their own, so that the
 * verdict's frame stays small.  Falls back to plane_general for whatever
 * they cannot certify or are not for.
 */
static int
plane_fast(const rc_ray *ray, const rc_plane *pl, unsigned need, int method,
    rc_result *res)
{
	if (res == NULL || ray == NULL || pl == NULL || ray->dim != 3 ||
	    method != RC_METHOD_STABLE || (need & RC_NEED_STEPS))
		return plane_general(ray, pl, need, method, res);
	if ((need & ~(unsigned)RC_NEED_HIT) == 0)
		return plane_fast_v(ray, pl, need, method, res, 0);
	return plane_fast_tv(ray, pl, need, method, res, 0);
}

/* ------------------------------------------------------------------ */
/* The exact-input kernel (layer 2). */

/*
 * Everything the fast path leaves, and the derivation: the numerator
 * and the denominator exactly (bz.h), so the case is exact, then t as
 * their quotient in double-double, each with its own power of two
 * (nothing under- or overflows, as a scaled computation did for a tiny
 * d.n beside a huge D): t within 2^-100 of itself, t_err carried.
 */
static void
plane_ex(const double *o, const double *d, const rc_plane *pl,
    const rc_ray *ray, unsigned need, rc_result *res)
{
	RC_BZ(num, 2);
	RC_BZ(den, 2);
	RC_BZ(t1, 2);
	RC_BZ(f, 1);
	RC_BZ(fn, 2);
	double err, t, ns[3], len;
	int i, sn, sd, en = rc__exp3(pl->n);
	rc_hit *h = NULL;

	rc__bz_set(&num, pl->has_point ? 0 : pl->D);
	rc__bz_set(&den, 0);
	for (i = 0; i < 3; i++) {
		if (pl->has_point) {
			rc__bz_diff(&f, pl->p[i], o[i]);
			rc__bz_mul_d(&fn, &f, pl->n[i]);
			rc__bz_add(&t1, &num, &fn);
		} else
			rc__bz_add_prod(&t1, &num, -o[i], pl->n[i]);
		rc__bz_copy(&num, &t1);
		rc__bz_add_prod(&t1, &den, d[i], pl->n[i]);
		rc__bz_copy(&den, &t1);
	}
	sn = rc__bz_sign(&num);
	sd = rc__bz_sign(&den);
	if (need & RC_NEED_STEPS) {
		rc_plane_steps *s = &res->steps.plane;

		memset(s, 0, sizeof *s);
		s->num = rc__bz_to_double(&num, &err);
		s->den = rc__bz_to_double(&den, &err);
		if (pl->has_point) {
			RC_BZ(D, 2);

			rc__bz_set(&D, 0);
			for (i = 0; i < 3; i++) {
				rc__bz_add_prod(&t1, &D, pl->p[i], pl->n[i]);
				rc__bz_copy(&D, &t1);
			}
			s->D = rc__bz_to_double(&D, &err);
		} else
			s->D = pl->D;
	}
	if (sd == 0) {
		res->kase = sn == 0 ? RC_CASE_CONTAINED : RC_CASE_PARALLEL;
		if (sn == 0) {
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
		if (rc__bz_quot(&num, &den, &t, &err))
			res->flags |= RC_FLAG_OVERFLOW;
		else {
			int fr = sn == 0 ? ray->tmin <= 0 && 0 <= ray->tmax :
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
		for (i = 0; i < 3; i++)
			ns[i] = rc__ldexp(pl->n[i], -en);
		len = sqrt(ns[0] * ns[0] + ns[1] * ns[1] + ns[2] * ns[2]);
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
	struct rc__in in[2];
	rc_plane pl;
	int st;

	if (res == NULL || ray == NULL || pl0 == NULL)
		return rc__fail(res, RC_ENULL);
	rc__fail(res, RC_OK);
	/* n, and p or D (2D: z is not read) */
	in[0].v = pl0->n;
	in[0].n = ray->dim;
	in[1].v = pl0->has_point ? pl0->p : &pl0->D;
	in[1].n = pl0->has_point ? ray->dim : 1;
	if ((st = rc__ray_in(ray, 0, o, d, in, 2)) != RC_OK)
		return rc__fail(res, st);
	pl = *pl0;
	rc__vec_in(pl0->n, ray->dim, pl.n);
	rc__vec_in(pl0->p, ray->dim, pl.p);
	if (rc__zero3(pl.n))
		return rc__fail(res, RC_ENORMAL);
	switch (method) {
	case RC_METHOD_STABLE:
		if (!(need & RC_NEED_STEPS)) {
			if (ray->dim == 2) {
				rc_ray r3 = *ray;

				memcpy(r3.o, o, sizeof o);
				memcpy(r3.d, d, sizeof d);
				r3.dim = 3;
				return plane_fast(&r3, &pl, need, method, res);
			}
			res->flags = RC_FLAG_FALLBACK;
		}
		plane_ex(o, d, &pl, ray, need, res);
		return RC_OK;
	case RC_METHOD_TEXTBOOK:
		return plane_textbook(o, d, &pl, ray, need, res);
	default:
		return rc__fail(res, RC_EMETHOD);
	}
}

/*
 * The textbook's answer from its t and whether it counts (fr): the
 * header, and unless the verdict alone is asked, the one hit, filled
 * either way and listed when it counts (see plane_fast_tv).
 */
RC_INLINE void
plane_tb_fill(rc_result *res, const double *o, const double *d,
    const double *n, double t, int fr, unsigned need)
{
	double len;
	rc_hit *h;
	int i;

	rc__head(res, fr, fr - 1, RC_CASE_ONE);
	if ((need & ~(unsigned)RC_NEED_HIT) == 0)
		return;
	h = rc__new_hit(res);
	res->nhits = fr | ((need & RC_NEED_ALL) != 0);
	h->t = t;
	h->front = fr;
	if (need & RC_NEED_POINT)
		for (i = 0; i < 3; i++)
			h->point[i] = o[i] + t * d[i];
	if (need & RC_NEED_NORMAL) {
		len = sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
		for (i = 0; i < 3; i++)
			h->normal[i] = n[i] / len;
	}
}

/*
 * The textbook method's common case from the entry (3D, no derivation):
 * the notes' t = (D - o.n)/(d.n) in plain double as plane_textbook
 * computes it, the checks folded in (a finite nonzero d.n and a finite
 * numerator need finite inputs and nonzero d and n).  Anything else,
 * d.n = 0 included, goes to plane_general.
 */
RC_NOINLINE static int
plane_tb(const rc_ray *ray, const rc_plane *pl, unsigned need, int method,
    rc_result *res)
{
	const double *o, *d, *n;
	double D, num, den, t;

	if (res == NULL || ray == NULL || pl == NULL || ray->dim != 3 ||
	    (need & RC_NEED_STEPS))
		return plane_general(ray, pl, need, method, res);
	o = ray->o;
	d = ray->d;
	n = pl->n;
	D = pl->has_point ? pl->p[0] * n[0] + pl->p[1] * n[1] +
	    pl->p[2] * n[2] : pl->D;
	num = D - (o[0] * n[0] + o[1] * n[1] + o[2] * n[2]);
	den = d[0] * n[0] + d[1] * n[1] + d[2] * n[2];
	t = num / den;
	/* a finite den too: an infinite d with n finite makes den infinite
	   and num finite, and t = 0 (it once counted as a hit) */
	if (!((fabs(num) + fabs(den) + fabs(t) + fabs(ray->tmin) <= DBL_MAX) &
	    (den != 0) & (ray->tmin <= ray->tmax)))
		return plane_general(ray, pl, need, method, res);
	plane_tb_fill(res, o, d, n, t, t >= ray->tmin && t <= ray->tmax, need);
	return RC_OK;
}

/* The FMA copy's name (RC_DISPATCH), declared in the file that calls
   and defines it. */
#if defined(RC_HAVE_FMA_CLONE) || defined(RC_FMA_CLONE)
int rc__ray_plane_fma(const rc_ray *, const rc_plane *, unsigned, int,
    rc_result *);
#endif

/* The FMA copy of this file (RC_FMA_CLONE) defines the function that
   RC_DISPATCH calls, rc__ray_plane_fma, instead. */
#ifdef RC_FMA_CLONE
#define rc_ray_plane rc__ray_plane_fma
#endif

#ifndef RC_FMA_CLONE	/* the shortcuts of the base copy's entry */
/*
 * The stable verdict alone for [0, inf), the plane by D: plane_fast_hit's
 * num, den and their magnitude sums, straight-line for this case (its
 * has_point and interval branches left out), and plane_sign0.
 */
RC_INLINE int
plane_hit0(const double *o, const double *d, const rc_plane *pl)
{
	const double *n = pl->n;
	double p0 = o[0] * n[0], p1 = o[1] * n[1], p2 = o[2] * n[2];
	double q0 = d[0] * n[0], q1 = d[1] * n[1], q2 = d[2] * n[2];
	double num = pl->D - (p0 + p1 + p2), den = q0 + q1 + q2;
	double dm = fabs(q0) + fabs(q1) + fabs(q2);
	double om = fabs(pl->D) + fabs(p0) + fabs(p1) + fabs(p2);

	return plane_sign0(num, den, dm, om);
}

/* The shortcuts' common condition: see rc_ray_plane. */
RC_INLINE int
plane_plain(const rc_ray *ray, const rc_plane *pl, unsigned need,
    const rc_result *res)
{
	return ((uintptr_t)res & (uintptr_t)ray & (uintptr_t)pl) != 0 &&
	    rc__plain(ray, (unsigned)pl->has_point | (need & RC_NEED_STEPS));
}

#endif

int
rc_ray_plane(const rc_ray *ray, const rc_plane *pl, unsigned need,
    int method, rc_result *res)
{
	/*
	 * The common calls, 3D over [0, inf) with the plane by D and no
	 * derivation, answered here before the dispatch to the FMA copy
	 * (neither has an FMA), without a call:
	 *  - textbook, any need: plane_tb's t and test.  A finite t excludes
	 *    a zero den (num/0 is infinite or NaN) and a non-finite num
	 *    (inf/den and NaN/den are not finite); a finite den then
	 *    excludes the one case left, an infinite den with t = 0.  A
	 *    finite num and den exclude non-finite input (an infinite or NaN
	 *    input times a component, zero or not, is infinite or NaN; o and
	 *    D enter num, d den, n both).  The verdict costs a division
	 *    here, no more.
	 *  - stable, the verdict alone: plane_hit0's filter.
	 * The FMA copy leaves them out: the entry of the base copy tried
	 * them before it dispatched.
	 */
#ifndef RC_FMA_CLONE
	if (RC_LIKELY(plane_plain(ray, pl, need, res))) {
		const double *o = ray->o, *d = ray->d, *n = pl->n;

		if (RC_LIKELY(method == RC_METHOD_TEXTBOOK)) {
			double num = pl->D - (o[0] * n[0] + o[1] * n[1] +
			    o[2] * n[2]);
			double den = d[0] * n[0] + d[1] * n[1] + d[2] * n[2];
			double t = num / den;

			if (RC_LIKELY(fabs(den) + fabs(t) <= DBL_MAX)) {
				plane_tb_fill(res, o, d, n, t, t >= 0, need);
				return RC_OK;
			}
		} else if (method == RC_METHOD_STABLE &&
		    need == RC_NEED_HIT) {
			int v = plane_hit0(o, d, pl);

			if (v >= 0) {
				rc__head(res, v, -1, RC_CASE_ONE);
				return RC_OK;
			}
		}
	}
#endif
	RC_DISPATCH(ray_plane, (ray, pl, need, method, res));
	if (method == RC_METHOD_TEXTBOOK)
		return plane_tb(ray, pl, need, method, res);
	return plane_fast(ray, pl, need, method, res);
}
