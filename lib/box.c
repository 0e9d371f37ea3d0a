/*
 * box.c: ray-box (ray-rectangle in 2D), the slab test.
 *
 * Per axis the ray meets the planes min_i and max_i at
 * t = (min_i - o_i)/d_i and (max_i - o_i)/d_i; ordered, they give the
 * slab [t_near, t_far] (swapped when d_i < 0: the notes forget this).
 * A zero d_i has no division: the slab is all of t or nothing
 * (raycalc(1), box).  The line meets the box on [t_min, t_max], the largest
 * t_near and the smallest t_far; its hits are t_min and t_max.  The
 * inverse-direction form (Williams et al. 2005) computes 0 * inf = NaN
 * when the origin lies on a face plane; Ize ("Robust BVH ray traversal",
 * JCGT 2013) widens t_far by 1 + 2 gamma(3) to survive rounding.
 *
 * The stable method never widens: every comparison it makes is exact.
 *  1. box_fast: each slab value in double is within 2 roundings of the
 *     exact quotient, so comparisons whose difference exceeds both
 *     bounds are certified; the reported t is the exact difference's
 *     quotient, correctly rounded;
 *  2. box_dd: every slab value correctly rounded, near-ties compared by
 *     exact cross-multiplication (bz.h), and each hit's place in the
 *     ray's interval decided exactly.
 */
#include "internal.h"
#include "numeric.h"
#include "bz.h"

/* ------------------------------------------------------------------ */
/* Exact comparisons (bz.h). */

/*
 * Sign of (m1 - o1)/d1 - (m2 - o2)/d2 (d1, d2 nonzero): cross-multiplied
 * by d1 d2, whose sign then flips it.  Degree 2.
 */
static int
ex_cmp(double m1, double o1, double d1, double m2, double o2, double d2)
{
	RC_BZ(a, 1);
	RC_BZ(b, 1);
	RC_BZ(p, 2);
	RC_BZ(q, 2);
	RC_BZ(r, 2);
	int s;

	rc__bz_diff(&a, m1, o1);
	rc__bz_diff(&b, m2, o2);
	rc__bz_mul_d(&p, &a, d2);
	rc__bz_mul_d(&q, &b, d1);
	rc__bz_sub(&r, &p, &q);
	s = rc__bz_sign(&r);
	return (d1 < 0) != (d2 < 0) ? -s : s;
}

/* Sign of (m - o)/d - x: of (m - o) - x d, times d's sign.  Degree 2. */
static int
ex_vs(double m, double o, double d, double x)
{
	RC_BZ(a, 1);
	RC_BZ(p, 2);
	int s;

	rc__bz_diff(&a, m, o);
	rc__bz_add_prod(&p, &a, -x, d);
	s = rc__bz_sign(&p);
	return d < 0 ? -s : s;
}

/*
 * (m - o)/d correctly rounded (but in a halfway case 2^-100 close), from
 * the exact difference.  Numerator and divisor are scaled into [1/2, 1)
 * first, so the error-free products inside the division cannot overflow
 * for coordinates near 1e308.  *sign: the exact sign of the quotient.
 */
static double
slab_t(double m, double o, double d, int *sign)
{
	double mo[2] = { m, o };
	int h = rc__big(mo, 2), en, ed;
	dd diff;

	assert(d != 0);
	diff = dd_diff(m, o, h);

	*sign = (diff.hi > 0) - (diff.hi < 0);
	if (d < 0)
		*sign = -*sign;
	if (diff.hi == 0)
		return 0;
	/* An exact difference needs one division, correctly rounded by IEEE
	   (that includes subnormal results). */
	if (diff.lo == 0 && h == 0)
		return diff.hi / d;
	en = rc__expo(diff.hi);
	ed = rc__expo(d);
	diff.hi = rc__ldexp(diff.hi, -en);
	diff.lo = rc__ldexp(diff.lo, -en);
	return rc__ldexp(dd_div_d_round(diff, rc__ldexp(d, -ed)), en - ed + h);
}

/*
 * The bound of a slab value from slab_t: correctly rounded up to the dd
 * quotient's 2^-100; a zero or subnormal t may be a whole spacing off.
 */
static double
slab_err(double t)
{
	t = fabs(t);
	return XD_UP((t < 0x1p-1021 ? 1 : 0.5) * (rc__next_up(t) - t) + t *
	    0x1p-100);
}

/* A hit on the face of axis (< dim), point and normal as asked. */
static void
box_hit(rc_result *res, const double *o, const double *d, double t,
    int axis, double face, int dim, int entering, int front, unsigned need)
{
	rc_hit *h = rc__new_hit(res);
	int i;

	h->t = t;
	h->front = front;
	if (need & (RC_NEED_POINT | RC_NEED_STEPS))
		for (i = 0; i < 3; i++)
			h->point[i] = fma(t, d[i], o[i]);
	if (axis >= 0 && axis < dim) {
		/* The point lies on that face by construction. */
		if (need & (RC_NEED_POINT | RC_NEED_STEPS))
			h->point[axis] = face;
		if (need & (RC_NEED_NORMAL | RC_NEED_STEPS))
			h->normal[axis] = (d[axis] > 0) == entering ? -1 : 1;
		h->part = RC_PART_FACE_X + axis;
	}
}

/* ------------------------------------------------------------------ */
/* The fast path (layer 1). */

static int box_general(const rc_ray *, const rc_box *, unsigned, int,
    rc_result *);

/*
 * x >= y for x within ex and y within ey of their exact values: 1, 0,
 * or -1 when the bounds overlap.  fl(x - y) is within u of x - y.
 */
static int
ge2(double x, double ex, double y, double ey)
{
	double m = (ex + ey) * (1 + 2 * RC_U) + 0x1p-1070;

	assert(ex >= 0 && ey >= 0);

	return x - y > m ? 1 : y - x > m ? 0 : -1;
}

/*
 * t_min (near) or t_max, correctly rounded.  The axis whose rounded slab
 * value won may not be the one whose exact value is the max: every axis
 * within twice the bound e of the winner t may be, so each is taken
 * correctly rounded, and rounding is monotone: the max of the rounded
 * values is the rounded max.  *axis: the winner.
 */
static double
end_t(const double *o, const double *d, const rc_box *bx, double t, double e,
    int near, int *axis)
{
	double best = 0;
	int i, st, first = 1;

	RC_UNROLL3
	for (i = 0; i < 3; i++) {
		double m, a, v;

		if (d[i] == 0)
			continue;
		m = (d[i] < 0) == near ? bx->max[i] : bx->min[i];
		a = (m - o[i]) / d[i];
		if (!(fabs(a - t) <= 2 * e * (1 + 4 * RC_U) + 0x1p-1069))
			continue;
		v = slab_t(m, o[i], d[i], &st);
		if (first || (near ? v > best : v < best)) {
			best = v;
			*axis = i;
			first = 0;
		}
	}
	return best;
}


/*
 * One slab of box_fast in double: its entry a and exit b (a <= b), each
 * a quotient of a rounded difference, so within 2.01u of itself; 0.  For
 * d_i = 0 no division: 1 when o_i lies in the slab (all of t), 2 when it
 * does not (no t).  -1: min_i > max_i, or a value not finite (anything
 * NaN or infinite, or an overflowing quotient): box_general decides.
 */
RC_INLINE int
slab1(double mn, double mx, double oi, double di, double *a, double *b)
{
	double x, y;

	if (!(mn <= mx) || !(fabs(di) <= DBL_MAX))
		return -1;
	if (di == 0)	/* no quotient to check: every input, then (an
			   infinite min once let a ray through) */
		return !((fabs(mn) <= DBL_MAX) & (fabs(mx) <= DBL_MAX) &
		    (fabs(oi) <= DBL_MAX)) ? -1 : mn <= oi && oi <= mx ? 1 : 2;
	x = (mn - oi) / di;
	y = (mx - oi) / di;
	if (!(fabs(x) <= DBL_MAX && fabs(y) <= DBL_MAX))
		return -1;
	*a = di < 0 ? y : x;
	*b = di < 0 ? x : y;
	return 0;
}

/*
 * Layer 1, and the entry of every call (see sphere.c's sphere_fast).
 * Each slab value fl(fl(m - o)/d) is the exact quotient times
 * (1 + e1)(1 + e2), |e| <= u: within 2.01u of itself (and, when it is
 * subnormal, 2^-1075 more, which ge2's absolute slack covers).  The max
 * and min of such values are within the same bounds of the exact max and
 * min.  Comparing t_min with t_max, and both with the interval's ends,
 * is then certified unless they are within the bounds of each other.
 */
RC_NOINLINE static int
box_fast(const rc_ray *ray, const rc_box *bx, unsigned need, int method,
    rc_result *res)
{
	const double *o, *d;
	double tn = -INFINITY, tf = INFINITY, lo, hi, en = 0, ef = 0;
	double mn = 0, mf = 0, fn = 0, ff = 0, t, s;
	int i, an = -1, af = -1, meets, frn, frf;

	if (res == NULL || ray == NULL || bx == NULL || ray->dim != 3 ||
	    method != RC_METHOD_STABLE || (need & RC_NEED_STEPS))
		return box_general(ray, bx, need, method, res);
	o = ray->o;
	d = ray->d;
	lo = ray->tmin;
	hi = ray->tmax;
	/*
	 * Valid input: every slab value finite (so are o, d, min, max), and
	 * min <= max, and the interval, in the tests below; d = 0 leaves
	 * no axis to divide by (an = -1).  Anything else: box_general says why.
	 */
	s = fabs(lo) + (hi == INFINITY ? 0 : fabs(hi));
	if (!(s <= DBL_MAX) || !(lo <= hi) || (d[0] == 0 && d[1] == 0 &&
	    d[2] == 0))
		return box_general(ray, bx, need, method, res);
	hi = rc__hi(ray);
	{
		double a[3] = { 0, 0, 0 }, b[3] = { 0, 0, 0 };
		int s0 = slab1(bx->min[0], bx->max[0], o[0], d[0], &a[0], &b[0]);
		int s1 = slab1(bx->min[1], bx->max[1], o[1], d[1], &a[1], &b[1]);
		int s2 = slab1(bx->min[2], bx->max[2], o[2], d[2], &a[2], &b[2]);

		if ((s0 | s1 | s2) < 0)
			return box_general(ray, bx, need, method, res);
		if ((s0 == 2) | (s1 == 2) | (s2 == 2)) {
			/* a zero component outside its slab: the line misses */
			rc__head(res, 0, -1, RC_CASE_MISS);
			return RC_OK;
		}
		/* t_min the first largest entry, t_max the first smallest exit */
#define BOX_AXIS(i, si) do { \
	if ((si) == 0) { \
		if (a[i] > tn || an < 0) { \
			tn = a[i]; \
			an = i; \
		} \
		if (b[i] < tf || af < 0) { \
			tf = b[i]; \
			af = i; \
		} \
		mn = fabs(a[i]) > mn ? fabs(a[i]) : mn; \
		mf = fabs(b[i]) > mf ? fabs(b[i]) : mf; \
	} \
} while (0)
		BOX_AXIS(0, s0);
		BOX_AXIS(1, s1);
		BOX_AXIS(2, s2);
#undef BOX_AXIS
	}
	/* the max of values each within 2.01u of itself is within 2.01u of
	   the largest of them in magnitude of the exact max; so the min */
	en = 2.01 * RC_U * mn;
	ef = 2.01 * RC_U * mf;
	meets = ge2(tf, ef, tn, en);
	if (meets < 0)
		return box_general(ray, bx, need, method, res);
	if (!meets) {
		rc__head(res, 0, -1, RC_CASE_MISS);
		return RC_OK;
	}
	/* each end in [lo, hi], hi clipped to the double range */
	frn = ge2(tn, en, lo, 0);
	frf = ge2(tf, ef, lo, 0);
	{
		int a = ge2(hi, 0, tn, en), b = ge2(hi, 0, tf, ef);

		frn = frn == 0 || a == 0 ? 0 : frn < 0 || a < 0 ? -1 : 1;
		frf = frf == 0 || b == 0 ? 0 : frf < 0 || b < 0 ? -1 : 1;
	}
	if ((need & ~(unsigned)RC_NEED_HIT) == 0) {
		int v = frn == 1 || frf == 1 ? 1 : frn == 0 && frf == 0 ? 0 : -1;

		if (v < 0)
			return box_general(ray, bx, need, method, res);
		rc__head(res, v, -1, v ? RC_CASE_HIT : RC_CASE_BEHIND);
		return RC_OK;
	}
	if (frn < 0 || frf < 0)
		return box_general(ray, bx, need, method, res);
	rc__head(res, 0, -1, frn || frf ? RC_CASE_HIT : RC_CASE_BEHIND);
	/* the hits asked for, each the correctly rounded quotient (t_err
	   below, as box_run's) */
	if (!(need & RC_NEED_ALL)) {
		/* the nearest front end alone, by selects (as box_tb) */
		if (frn | frf) {
			int ax = frn ? an : af;

			t = end_t(o, d, bx, frn ? tn : tf, frn ? en : ef, frn,
			    &ax);
			fn = (d[ax] < 0) == frn ? bx->max[ax] : bx->min[ax];
			box_hit(res, o, d, t, ax, fn, 3, frn, 1, need);
		}
	} else {
		t = end_t(o, d, bx, tn, en, 1, &an);
		fn = d[an] < 0 ? bx->max[an] : bx->min[an];
		box_hit(res, o, d, t, an, fn, 3, 1, frn, need);
		t = end_t(o, d, bx, tf, ef, 0, &af);
		ff = d[af] < 0 ? bx->min[af] : bx->max[af];
		box_hit(res, o, d, t, af, ff, 3, 0, frf, need);
	}
	if (need & RC_NEED_ERR)
		for (i = 0; i < res->nhits; i++)
			res->hits[i].t_err = slab_err(res->hits[i].t);
	rc__finish_hits(res);
	return RC_OK;
}

/* ------------------------------------------------------------------ */
/* Layer 2, and the other methods. */

/*
 * Is the slab value (m - o)/d, correctly rounded to t (but in a halfway
 * case), within [lo, hi] of the ray?  Rounding is monotone, so t on the
 * far side of an end by more than half an ulp and 2^-100 decides it; a
 * near-tie is decided exactly.  sign: the exact sign of the value, which
 * settles a t that rounded to zero from either side.
 */
static int
slab_front(double m, double o, double d, double t, int sign,
    const rc_ray *ray, unsigned *flags)
{
	double err = XD_UP(0.5 * (rc__next_up(t) - fabs(t)) + fabs(t) *
	    0x1p-100) + 0x1p-1074, hi = rc__hi(ray);
	int ge = rc__ge_bound(t, err, ray->tmin), le = rc__ge_bound(hi, err, t);

	if (ray->tmin == 0 && ge < 0)
		ge = sign >= 0;
	if (ge < 0 || le < 0)
		*flags |= RC_FLAG_REFINED;
	if (ge < 0)
		ge = ex_vs(m, o, d, ray->tmin) >= 0;
	if (ge && le < 0)
		le = ex_vs(m, o, d, hi) <= 0;
	return ge && le;
}

/* Whether t, (m - o)/d rounded to +-DBL_MAX, lies beyond it exactly. */
static int
slab_beyond(double m, double o, double d, double t)
{
	assert(fabs(t) == DBL_MAX && d != 0);
	return t > 0 ? ex_vs(m, o, d, DBL_MAX) > 0 :
	    ex_vs(m, o, d, -DBL_MAX) < 0;
}

/* the planes of axis i's near and far ends */
#define NEAR(i) (d[i] < 0 ? bx->max[i] : bx->min[i])
#define FAR(i) (d[i] < 0 ? bx->min[i] : bx->max[i])

static int
box_run(const double *o, const double *d, const rc_box *bx,
    const rc_ray *ray, unsigned need, int method, rc_result *res)
{
	rc_slab sl[3];
	double tmin = -INFINITY, tmax = INFINITY, mn, mf;
	int i, j, dim = ray->dim, imin = -1, imax = -1, s0, s1, miss = 0;
	int nonfinite = 0, near_sign = 0, far_sign = 0, frn, frf, two;
	int stable = method == RC_METHOD_STABLE;

	memset(sl, 0, sizeof sl);
	for (i = 0; i < dim; i++) {
		rc_slab *s = &sl[i];

		if (method == RC_METHOD_INVERSE) {
			/* As fast ray tracers write it: no test for d == 0. */
			double inv = 1 / d[i];

			s->t_at_min = (bx->min[i] - o[i]) * inv;
			s->t_at_max = (bx->max[i] - o[i]) * inv;
			s->swapped = inv < 0;
			s->inv = inv;
			s->t_near = s->swapped ? s->t_at_max : s->t_at_min;
			s->t_far = s->swapped ? s->t_at_min : s->t_at_max;
			if (isnan(s->t_near) || isnan(s->t_far))
				nonfinite = 1;
			if (s->t_near > tmin) {
				tmin = s->t_near;
				imin = i;
			}
			if (s->t_far < tmax) {
				tmax = s->t_far;
				imax = i;
			}
			continue;
		}
		if (d[i] == 0) {
			s->zero = 1;
			s->between = bx->min[i] <= o[i] && o[i] <= bx->max[i];
			s->t_near = s->between ? -INFINITY : INFINITY;
			s->t_far = s->between ? INFINITY : -INFINITY;
			if (!s->between) {
				/* an empty slab: t_min = inf, t_max = -inf */
				miss = 1;
				tmin = INFINITY;
				tmax = -INFINITY;
				imin = imax = i;
			}
			continue;
		}
		if (method == RC_METHOD_TEXTBOOK) {
			s->t_at_min = (bx->min[i] - o[i]) / d[i];
			s->t_at_max = (bx->max[i] - o[i]) / d[i];
			s0 = s1 = 0;
		} else {
			s->t_at_min = slab_t(bx->min[i], o[i], d[i], &s0);
			s->t_at_max = slab_t(bx->max[i], o[i], d[i], &s1);
		}
		s->swapped = d[i] < 0;
		s->t_near = s->swapped ? s->t_at_max : s->t_at_min;
		s->t_far = s->swapped ? s->t_at_min : s->t_at_max;
		/* rounded ties (both 0, say) are settled exactly, so that the
		   axis of t_min is that of the exact max */
		if (imin < 0 || s->t_near > tmin || (stable &&
		    s->t_near == tmin && ex_cmp(NEAR(i), o[i], d[i],
		    NEAR(imin), o[imin], d[imin]) > 0)) {
			tmin = s->t_near;
			imin = i;
			near_sign = s->swapped ? s1 : s0;
		}
		if (imax < 0 || s->t_far < tmax || (stable &&
		    s->t_far == tmax && ex_cmp(FAR(i), o[i], d[i],
		    FAR(imax), o[imax], d[imax]) < 0)) {
			tmax = s->t_far;
			imax = i;
			far_sign = s->swapped ? s0 : s1;
		}
		if (miss) {
			/* an empty slab already decided it; keep its infinities */
			tmin = INFINITY;
			tmax = -INFINITY;
		}
	}
	if (stable && !miss && imin >= 0) {
		/*
		 * Rounding is monotone, so rounded t_min > t_max proves the
		 * exact one; only a near-tie can hide the other verdict.
		 * Then compare every (near, far) pair exactly.
		 */
		double big = fmax(fabs(tmin), fabs(tmax));

		/* a near-tie, or an end beyond the double range, whose
		   infinities say nothing about the order */
		if (!isfinite(big) || fabs(tmin - tmax) <= 2 *
		    (rc__next_up(big) - big)) {
			res->flags |= RC_FLAG_REFINED;
			for (i = 0; i < dim && !miss; i++)
				for (j = 0; j < dim && !miss; j++) {
					double mi, mj;

					if (sl[i].zero || sl[j].zero)
						continue;
					mi = sl[i].swapped ? bx->max[i] : bx->min[i];
					mj = sl[j].swapped ? bx->min[j] : bx->max[j];
					if (ex_cmp(mi, o[i], d[i], mj, o[j], d[j]) > 0)
						miss = 1;
				}
			/* An exact tie that rounding split: one point. */
			if (!miss && tmin > tmax)
				tmax = tmin;
		} else if (tmin > tmax)
			miss = 1;
	} else if (tmin > tmax)
		miss = 1;
	if (nonfinite)
		res->flags |= RC_FLAG_NONFINITE;
	if (need & RC_NEED_STEPS) {
		memcpy(res->steps.box.slab, sl, sizeof sl);
		res->steps.box.tmin = tmin;
		res->steps.box.tmax = tmax;
		res->steps.box.tmin_axis = imin;
		res->steps.box.tmax_axis = imax;
	}
	if (miss || imin < 0 || imax < 0 || (nonfinite && (isnan(tmin) ||
	    isnan(tmax)))) {
		res->kase = RC_CASE_MISS;
		rc__finish_hits(res);
		return RC_OK;
	}
	if (stable) {
		/* Signed zeros of exact zeros: t = 0 is a t of 0. */
		if (near_sign == 0 && imin >= 0)
			tmin = 0;
		if (far_sign == 0 && imax >= 0)
			tmax = 0;
		if (need & RC_NEED_STEPS) {
			res->steps.box.tmin = tmin;
			res->steps.box.tmax = tmax;
		}
	}
	mn = sl[imin].swapped ? bx->max[imin] : bx->min[imin];
	mf = sl[imax].swapped ? bx->min[imax] : bx->max[imax];
	/*
	 * A t beyond the double range is no hit (raycalc.h): the others are.
	 * The stable t of a slab is within half an ulp and 2^-100 of itself
	 * (slab_err), so only one that rounds to +-DBL_MAX can lie past it:
	 * that is decided exactly, and dropped as an infinite one is.
	 */
	if (stable && fabs(tmin) == DBL_MAX && slab_beyond(mn, o[imin],
	    d[imin], tmin))
		tmin = -INFINITY;
	if (stable && fabs(tmax) == DBL_MAX && slab_beyond(mf, o[imax],
	    d[imax], tmax))
		tmax = INFINITY;
	if (!isfinite(tmin) || !isfinite(tmax))
		res->flags |= stable ? RC_FLAG_OVERFLOW : RC_FLAG_NONFINITE;
	if (stable) {
		frn = isfinite(tmin) && slab_front(mn, o[imin], d[imin], tmin,
		    near_sign, ray, &res->flags);
		frf = isfinite(tmax) && slab_front(mf, o[imax], d[imax], tmax,
		    far_sign, ray, &res->flags);
	} else {
		frn = isfinite(tmin) && tmin >= ray->tmin && tmin <= ray->tmax;
		frf = isfinite(tmax) && tmax >= ray->tmin && tmax <= ray->tmax;
	}
	res->kase = frn || frf ? RC_CASE_HIT : RC_CASE_BEHIND;
	/* two hits unless t_min = t_max exactly (rounding may merge two) */
	two = tmax != tmin || (stable && imin >= 0 && imax >= 0 &&
	    ex_cmp(mn, o[imin], d[imin], mf, o[imax], d[imax]) != 0);
	if (isfinite(tmin))
		box_hit(res, o, d, tmin, imin, mn, dim, 1, frn, need);
	if (isfinite(tmax) && two)
		box_hit(res, o, d, tmax, imax, mf, dim, 0, frf, need);
	if (need & RC_NEED_ERR)
		for (i = 0; i < res->nhits; i++) {
			double t = fabs(res->hits[i].t);

			res->hits[i].t_err = stable ? slab_err(t) : 0;
		}
	rc__finish_hits(res);
	return RC_OK;
}

/* The case from whether the line misses and whether a hit counts, as
   arithmetic: a branch on either would be a coin flip per call. */
RC_INLINE int
box_kase(int miss, int hit)
{
	return miss * RC_CASE_MISS + !miss * (hit * RC_CASE_HIT + !hit *
	    RC_CASE_BEHIND);
}

/* Everything the fast path leaves: full checks first. */
RC_NOINLINE static int
box_general(const rc_ray *ray, const rc_box *bx0, unsigned need, int method,
    rc_result *res)
{
	double o[3], d[3];
	struct rc__in in[2];
	rc_box bx;
	int i, st;

	if (res == NULL || ray == NULL || bx0 == NULL)
		return rc__fail(res, RC_ENULL);
	rc__fail(res, RC_OK);
	in[0].v = bx0->min;
	in[0].n = in[1].n = ray->dim;	/* 2D: z is not read */
	in[1].v = bx0->max;
	if ((st = rc__ray_in(ray, 0, o, d, in, 2)) != RC_OK)
		return rc__fail(res, st);
	rc__vec_in(bx0->min, ray->dim, bx.min);
	rc__vec_in(bx0->max, ray->dim, bx.max);
	for (i = 0; i < 3; i++)
		if (bx.min[i] > bx.max[i])
			return rc__fail(res, RC_EBOX);
	if (!rc_method_ok(RC_PRIM_BOX, method))
		return rc__fail(res, RC_EMETHOD);
	if (method == RC_METHOD_STABLE && !(need & RC_NEED_STEPS)) {
		if (ray->dim == 2) {
			rc_ray r3 = *ray;

			memcpy(r3.o, o, sizeof o);
			memcpy(r3.d, d, sizeof d);
			r3.dim = 3;
			return box_fast(&r3, &bx, need, method, res);
		}
		res->flags = RC_FLAG_FALLBACK;
	}
	return box_run(o, d, &bx, ray, need, method, res);
}

/*
 * The notes' slabs straight-line, for box_tb and box_hit0: per axis the
 * two quotients ordered (ln the entry, hf the exit: a min and a max, the
 * swap for d < 0 while both are finite), *tn the largest entry and *tf
 * the smallest exit.  Returns 1 when they may be used: min <= max on
 * every axis, and a finite sum of the quotients' and of d's magnitudes,
 * which says that no quotient is infinite or NaN, so that no d component
 * is zero (x/0 is infinite or NaN) and every input is finite (an
 * infinite d would make a quotient 0: hence d's own term).  A huge finite
 * sum, or a zero d component (the slab decided by the origin's place),
 * returns 0 for the caller's general path.
 */
RC_INLINE int
tb_slabs(const double *o, const double *d, const rc_box *bx, double *ln,
    double *hf, double *tn, double *tf)
{
	double a, b, qs = 0;
	int i, ok = 1;

	RC_UNROLL3
	for (i = 0; i < 3; i++) {
		a = (bx->min[i] - o[i]) / d[i];
		b = (bx->max[i] - o[i]) / d[i];
		ln[i] = a < b ? a : b;
		hf[i] = a > b ? a : b;
		qs += (fabs(a) + fabs(b)) + fabs(d[i]);
		ok &= bx->min[i] <= bx->max[i];
	}
	*tn = ln[1] > ln[0] ? ln[1] : ln[0];
	*tn = ln[2] > *tn ? ln[2] : *tn;
	*tf = hf[1] < hf[0] ? hf[1] : hf[0];
	*tf = hf[2] < *tf ? hf[2] : *tf;
	return ok & (qs <= DBL_MAX);
}

/*
 * The textbook method's common case from the entry (3D, no derivation):
 * the slabs by division as box_run's textbook branch computes them,
 * straight-line, the checks folded in.  A zero direction component (the
 * slab decided by the origin's place) and whatever fails a check go to
 * box_general, which computes the same from validated input.
 */
RC_NOINLINE static int
box_tb(const rc_ray *ray, const rc_box *bx, unsigned need, int method,
    rc_result *res)
{
	const double *o, *d;
	double ln[3], hf[3], tn, tf, lo, hi;
	int an, af, frn, frf;

	if (!((res != NULL) & (ray != NULL) & (bx != NULL)) ||
	    ((ray->dim != 3) | ((need & RC_NEED_STEPS) != 0)))
		return box_general(ray, bx, need, method, res);
	o = ray->o;
	d = ray->d;
	lo = ray->tmin;
	hi = ray->tmax;
	if (!(tb_slabs(o, d, bx, ln, hf, &tn, &tf) & (fabs(lo) <= DBL_MAX) &
	    (lo <= hi)))
		return box_general(ray, bx, need, method, res);
	frn = (tn >= lo) & (tn <= hi) & (tn <= tf);
	frf = (tf >= lo) & (tf <= hi) & (tn <= tf);
	rc__head(res, frn | frf, -1, box_kase(tn > tf, frn | frf));
	if ((need & ~(unsigned)RC_NEED_HIT) == 0 || tn > tf)
		return RC_OK;
	/* the face of each end: the first axis that attains it */
	an = (ln[0] != tn) * (1 + (ln[1] != tn));	/* as arithmetic: the */
	af = (hf[0] != tf) * (1 + (hf[1] != tf));	/* axis is a coin flip */
	if (!(need & RC_NEED_ALL)) {
		/*
		 * The nearest front end alone, chosen by selects rather than
		 * branches: whether the origin is inside is the coin a well
		 * family tosses on every call.
		 */
		int ax = frn ? an : af;
		double t = frn ? tn : tf, lo_f = bx->min[ax], hi_f = bx->max[ax];

		if (!(frn | frf))
			return RC_OK;
		res->nearest = 0;
		box_hit(res, o, d, t, ax, (d[ax] < 0) == frn ? hi_f : lo_f, 3,
		    frn, 1, need);
		return RC_OK;
	}
	box_hit(res, o, d, tn, an, d[an] < 0 ? bx->max[an] : bx->min[an], 3,
	    1, frn, need);
	if (tf != tn)
		box_hit(res, o, d, tf, af, d[af] < 0 ? bx->min[af] :
		    bx->max[af], 3, 0, frf, need);
	rc__finish_hits(res);
	return RC_OK;
}

/* The FMA copy's name (RC_DISPATCH), declared in the file that calls
   and defines it. */
#if defined(RC_HAVE_FMA_CLONE) || defined(RC_FMA_CLONE)
int rc__ray_box_fma(const rc_ray *, const rc_box *, unsigned, int,
    rc_result *);
#endif

/* The FMA copy of this file (RC_FMA_CLONE) defines the function that
   RC_DISPATCH calls, rc__ray_box_fma, instead. */
#ifdef RC_FMA_CLONE
#define rc_ray_box rc__ray_box_fma
#endif

#ifndef RC_FMA_CLONE	/* the shortcut of the base copy's entry */
/*
 * The stable verdict alone over [0, inf), straight-line: box_fast's
 * certificate for the common case, every d component nonzero.  The slab
 * values and their checks are tb_slabs' (each value within 2.01u of
 * itself, as box_fast says); t_min is within
 * en = 2.01u max|entry| of the exact max, t_max within ef likewise.
 * With hi clipped to DBL_MAX (rc__hi), the ray hits iff the line meets
 * the box (t_min <= t_max) and t_max >= 0: given the first, t_min or
 * t_max lies in [0, DBL_MAX] iff t_max >= 0 (the magnitude sum, at least
 * |t_min| + |t_max|, is finite only when both are at most DBL_MAX / 2,
 * exactly too).  The slab values of an axis keep their exact order
 * (rounding is monotone), so the min of an axis' two is its entry.
 * Each comparison is ge2's: certain beyond (ex + ey)(1 + 2u) + 2^-1070.
 * 1 or 0 with *kase, or -1 for box_fast to decide (the case must be
 * certain too, so that every need reports the same one).
 */
RC_INLINE int
box_hit0(const double *o, const double *d, const rc_box *bx, int *kase)
{
	double ln[3], hf[3], tn, tf, mn, mf, m1, mf1;
	int ok, meet1, meet0, f1, f0;

	ok = tb_slabs(o, d, bx, ln, hf, &tn, &tf);
	mn = fabs(ln[0]) > fabs(ln[1]) ? fabs(ln[0]) : fabs(ln[1]);
	mn = fabs(ln[2]) > mn ? fabs(ln[2]) : mn;
	mf = fabs(hf[0]) > fabs(hf[1]) ? fabs(hf[0]) : fabs(hf[1]);
	mf = fabs(hf[2]) > mf ? fabs(hf[2]) : mf;
	m1 = 2.01 * RC_U * (mn + mf) * (1 + 2 * RC_U) + 0x1p-1070;
	mf1 = 2.01 * RC_U * mf * (1 + 2 * RC_U) + 0x1p-1070;
	meet1 = tf - tn > m1;
	meet0 = tn - tf > m1;
	f1 = tf > mf1;
	f0 = -tf > mf1;
	if (!(ok & (meet1 | meet0) & (meet0 | f1 | f0)))
		return -1;
	*kase = box_kase(meet0, f1);
	return meet1 & f1;
}

#endif

int
rc_ray_box(const rc_ray *ray, const rc_box *bx, unsigned need,
    int method, rc_result *res)
{
	/* the stable (0) verdict alone, here: box_hit0 has no FMA (and the
	   FMA copy leaves it out: the base copy's entry tried it) */
#ifndef RC_FMA_CLONE
	if (need == RC_NEED_HIT && method == RC_METHOD_STABLE && res != NULL &&
	    ray != NULL && bx != NULL &&
	    rc__plain(ray, 0)) {
		int kase, v = box_hit0(ray->o, ray->d, bx, &kase);

		if (v >= 0) {
			rc__head(res, v, -1, kase);
			return RC_OK;
		}
	}
#endif
	RC_DISPATCH(ray_box, (ray, bx, need, method, res));
	if (method == RC_METHOD_TEXTBOOK)
		return box_tb(ray, bx, need, method, res);
	return box_fast(ray, bx, need, method, res);
}
