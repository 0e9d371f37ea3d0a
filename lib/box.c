/*
 * box.c: ray-box (ray-rectangle in 2D), the slab test.
 *
 * Per axis the ray meets the planes min_i and max_i at
 * t = (min_i - o_i)/d_i and (max_i - o_i)/d_i; ordered, they give the
 * slab [t_near, t_far] (swapped when d_i < 0: the notes forget this).
 * A zero d_i has no division: the slab is all of t or nothing
 * (DESIGN.md).  The inverse-direction form (Williams et al. 2005) computes
 * 0 * inf = NaN when the origin lies on a face plane; Ize ("Robust BVH
 * ray traversal", JCGT 2013) widens t_far by 1 + 2 gamma(3) to survive
 * rounding.  The stable method instead computes each t as the correctly
 * rounded quotient of an exact difference, and decides near-ties between
 * t_min and t_max by an exact cross-multiplied comparison, so faces,
 * edges and corners are inclusive without any widening.
 */
#include "internal.h"
#include "numeric.h"

/*
 * (m - o)/d rounded, from the exact difference; sign exact.  Numerator
 * and divisor are scaled into [1/2, 1) first, so the error-free products
 * inside the division cannot overflow for coordinates near 1e308.
 */
static double
slab_t(double m, double o, double d, int *sign)
{
	double mo[2] = { m, o };
	int h = rc__big(mo, 2), en, ed;
	dd diff = dd_diff(m, o, h);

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
	diff.hi = ldexp(diff.hi, -en);
	diff.lo = ldexp(diff.lo, -en);
	return ldexp(dd_div_d_round(diff, ldexp(d, -ed)), en - ed + h);
}

/*
 * Exact comparison of (m1 - o1)/d1 and (m2 - o2)/d2 (d1, d2 nonzero):
 * the sign of their difference.  Cross-multiplying by d1*d2 flips the
 * sign when that product is negative.  The numerators share one scale
 * and the divisors another (powers of two), so the products stay exact.
 */
static int
slab_cmp(double m1, double o1, double d1, double m2, double o2, double d2)
{
	double v[4] = { m1, o1, m2, o2 };
	int h = rc__big(v, 4);
	dd a = dd_diff(m1, o1, h), b = dd_diff(m2, o2, h);
	int ea = rc__expo(fmax(fabs(a.hi), fabs(b.hi))), ed = rc__expo(fmax(fabs(d1),
	    fabs(d2)));
	double s1 = ldexp(d1, -ed), s2 = ldexp(d2, -ed);
	dd p[4];
	double t[8];
	int i, s;

	a.hi = ldexp(a.hi, -ea);
	a.lo = ldexp(a.lo, -ea);
	b.hi = ldexp(b.hi, -ea);
	b.lo = ldexp(b.lo, -ea);
	p[0] = dd_two_prod(a.hi, s2);
	p[1] = dd_two_prod(a.lo, s2);
	p[2] = dd_two_prod(b.hi, -s1);
	p[3] = dd_two_prod(b.lo, -s1);
	for (i = 0; i < 4; i++) {
		t[2 * i] = p[i].lo;
		t[2 * i + 1] = p[i].hi;
	}
	s = rc__sign_sum(t, 8);
	return (d1 < 0) != (d2 < 0) ? -s : s;
}

static void
box_point(rc_hit *h, const double *o, const double *d, int axis,
    double face, int dim, int entering, unsigned need)
{
	int i;

	if (need & (RC_NEED_POINT | RC_NEED_STEPS))
		for (i = 0; i < 3; i++)
			h->point[i] = fma(h->t, d[i], o[i]);
	if (axis >= 0 && axis < dim) {
		/* The point lies on that face by construction. */
		if (need & (RC_NEED_POINT | RC_NEED_STEPS))
			h->point[axis] = face;
		if (need & (RC_NEED_NORMAL | RC_NEED_STEPS))
			h->normal[axis] = (d[axis] > 0) == entering ? -1 : 1;
		h->part = RC_PART_FACE_X + axis;
	}
}

static int
box_run(const double *o, const double *d, const rc_box *bx, int dim,
    unsigned need, int method, rc_result *res)
{
	rc_slab sl[3];
	double tmin = -INFINITY, tmax = INFINITY;
	int i, j, imin = -1, imax = -1, s0, s1, miss = 0, nonfinite = 0;
	int near_sign = 0, far_sign = 0;

	memset(sl, 0, sizeof sl);
	for (i = 0; i < dim; i++) {
		rc_slab *s = &sl[i];

		if (method == RC_METHOD_INVERSE) {
			/* As fast ray tracers write it: no test for d == 0. */
			double inv = 1 / d[i];

			s->t_at_min = (bx->min[i] - o[i]) * inv;
			s->t_at_max = (bx->max[i] - o[i]) * inv;
			s->swapped = inv < 0;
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
		if (s->t_near > tmin || imin < 0) {
			tmin = s->t_near;
			imin = i;
			near_sign = s->swapped ? s1 : s0;
		}
		if (s->t_far < tmax || imax < 0) {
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
	if (method == RC_METHOD_STABLE && !miss && imin >= 0) {
		/*
		 * Rounding is monotone, so rounded t_min > t_max proves the
		 * exact one; only a near-tie can hide the other verdict.
		 * Then compare every (near, far) pair exactly.
		 */
		double big = fmax(fabs(tmin), fabs(tmax));

		if (isfinite(big) && fabs(tmin - tmax) <= 2 *
		    (rc__next_up(big) - big)) {
			res->flags |= RC_FLAG_REFINED;
			for (i = 0; i < dim && !miss; i++)
				for (j = 0; j < dim && !miss; j++) {
					double mi, mj;

					if (sl[i].zero || sl[j].zero)
						continue;
					mi = sl[i].swapped ? bx->max[i] : bx->min[i];
					mj = sl[j].swapped ? bx->min[j] : bx->max[j];
					if (slab_cmp(mi, o[i], d[i], mj, o[j],
					    d[j]) > 0)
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
	if (nonfinite && (isnan(tmin) || isnan(tmax))) {
		res->kase = RC_CASE_MISS;
		rc__finish_t0(res);
		return RC_OK;
	}
	if (miss) {
		res->kase = RC_CASE_MISS;
		rc__finish_t0(res);
		return RC_OK;
	}
	/* t_max < 0 decided by the exact sign of its numerator. */
	if (method == RC_METHOD_STABLE ? far_sign < 0 : tmax < 0)
		res->kase = RC_CASE_BEHIND;
	else
		res->kase = RC_CASE_HIT;
	if (method == RC_METHOD_STABLE) {
		/* Signed zeros of exact zeros: t = 0 is in front. */
		if (near_sign == 0 && imin >= 0)
			tmin = 0;
		if (far_sign == 0 && imax >= 0)
			tmax = 0;
	}
	if ((need & ~(unsigned)RC_NEED_HIT) == 0) {
		res->hit = res->kase == RC_CASE_HIT;
		return RC_OK;
	}
	if (!isfinite(tmin) || !isfinite(tmax)) {
		res->flags |= method == RC_METHOD_STABLE ? RC_FLAG_OVERFLOW :
		    RC_FLAG_NONFINITE;
		rc__finish_t0(res);
		return RC_OK;
	}
	res->hits[0].t = tmin;
	box_point(&res->hits[0], o, d, imin,
	    sl[imin].swapped ? bx->max[imin] : bx->min[imin], dim, 1, need);
	res->nhits = 1;
	if (tmax != tmin) {
		res->hits[1].t = tmax;
		box_point(&res->hits[1], o, d, imax,
		    sl[imax].swapped ? bx->min[imax] : bx->max[imax], dim, 0,
		    need);
		res->nhits = 2;
	}
	if (need & RC_NEED_ERR)
		for (i = 0; i < res->nhits; i++) {
			double t = fabs(res->hits[i].t);

			/* correctly rounded up to the dd quotient's 2^-100 */
			res->hits[i].t_err = method == RC_METHOD_STABLE ?
			    XD_UP(0.5 * (rc__next_up(t) - t) +
			    t * 0x1p-100) : 0;
		}
	rc__finish_t0(res);
	return RC_OK;
}

int
RC_API(ray_box)(const rc_ray *ray, const rc_box *bx0, unsigned need, int method,
    rc_result *res)
{
	uint64_t amax;
	double o[3], d[3];
	rc_box bx;
	int i, st;

	RC_DISPATCH(ray_box, (ray, bx0, need, method, res));

	if (res == NULL || ray == NULL || bx0 == NULL)
		return rc__fail(res, RC_ENULL);
	rc__fail(res, RC_OK);
	memset(res->hits, 0, sizeof res->hits);
	(void)amax;
	if ((st = rc__ray_in(ray, 0, o, d, &amax)) != RC_OK)
		return rc__fail(res, st);
	rc__vec_in(bx0->min, ray->dim, bx.min);
	rc__vec_in(bx0->max, ray->dim, bx.max);
	if (!rc__finite3(bx.min) || !rc__finite3(bx.max))
		return rc__fail(res, RC_ENONFINITE);
	if (rc__zero3(d))
		return rc__fail(res, RC_EDIRECTION);
	for (i = 0; i < 3; i++)
		if (bx.min[i] > bx.max[i])
			return rc__fail(res, RC_EBOX);
	if (method != RC_METHOD_STABLE && method != RC_METHOD_TEXTBOOK &&
	    method != RC_METHOD_INVERSE)
		return rc__fail(res, RC_EMETHOD);
	return box_run(o, d, &bx, ray->dim, need, method, res);
}
