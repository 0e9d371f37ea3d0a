/*
 * plane.c: ray-plane (ray-line in 2D).
 *
 * The notes insert r(t) into p.n - D = 0: t = (D - o.n)/(d.n).  d.n = 0
 * has two cases (DESIGN.md): parallel, or the ray lies in the plane.
 * Naively, D - o.n cancels for far origins, o.n overflows for huge
 * inputs and d.n underflows for grazing rays with tiny normals.  The
 * stable method scales n, d and the positions by powers of two, forms the
 * numerator and the denominator in double-double with error bounds, and
 * decides d.n = 0 and the numerator's zero exactly.
 */
#include "internal.h"
#include "numeric.h"

/*
 * A sum whose terms (exact doubles) cancel: when the dd result is small
 * against its largest term, its own rounding is too, relatively, large
 * (an origin far off a plane it nearly touches, a grazing ray).  Then
 * sum the terms exactly.  Also gives the exact sign.
 */
static xd
settle(xd s, const double *terms, int nt, int *sgn)
{
	double e[RC_EXP_MAX], big = 0;
	int i, n;

	for (i = 0; i < nt; i++)
		big = fmax(big, fabs(terms[i]));
	*sgn = xd_sign(s);
	if (*sgn != 0 && fabs(s.hi) >= 0x1p-40 * big)
		return s;
	n = rc__exp_add(e, 0, terms, nt, 1);
	if (n < 0) {
		if (*sgn == 0)
			*sgn = rc__sign_sum(terms, nt);
		return s;
	}
	*sgn = rc__exp_sign(e, n);
	return rc__exp_to_xd(e, n);
}

/*
 * The numerator (D - o.n, or (p - o).n with has_point) as xd times
 * 2^*kn, and its exact sign where the bound leaves it open.
 */
static xd
numerator(const double *o, const double *ns, int en, const rc_plane *pl,
    int *kn, int *sgn)
{
	double terms[14];
	xd s;
	int i, nt = 0, eo, k;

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

			dd ph = dd_two_prod(fi.hi, ns[i]), pl2 = dd_two_prod(fi.lo, ns[i]);

			s = xd_add(s, xd_mul_d(fi, ns[i]));
			terms[nt++] = ph.hi;
			terms[nt++] = ph.lo;
			terms[nt++] = pl2.hi;
			terms[nt++] = pl2.lo;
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
		terms[nt++] = s.hi;
		for (i = 0; i < 3; i++) {
			dd p = dd_two_prod(os[i], ns[i]);

			s = xd_sub(s, xd_dd(p, RC_SLACK(p.hi, os[i] == 0,
			    ns[i] == 0)));
			terms[nt++] = -p.hi;
			terms[nt++] = -p.lo;
		}
		*kn = k + en;
	}
	return settle(s, terms, nt, sgn);
}

static int
plane_stable(const double *o, const double *d, const rc_plane *pl,
    unsigned need, rc_result *res)
{
	double ns[3], ds[3], terms[6], err, t;
	int en = rc__exp3(pl->n), ed = rc__exp3(d), kn, i, nsgn, dsgn;
	xd num, den;
	rc_hit *h;

	for (i = 0; i < 3; i++) {
		ns[i] = ldexp(pl->n[i], -en);
		ds[i] = ldexp(d[i], -ed);
	}
	num = numerator(o, ns, en, pl, &kn, &nsgn);
	den = xd_dot3(ds, ns);
	for (i = 0; i < 3; i++) {
		dd p = dd_two_prod(ds[i], ns[i]);

		terms[2 * i] = p.hi;
		terms[2 * i + 1] = p.lo;
	}
	if (xd_sign(den) == 0)
		res->flags |= RC_FLAG_REFINED;
	den = settle(den, terms, 6, &dsgn);
	if (need & RC_NEED_STEPS) {
		rc_plane_steps *s = &res->steps.plane;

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
			h = &res->hits[res->nhits++];
			if (need & (RC_NEED_POINT | RC_NEED_STEPS))
				memcpy(h->point, o, sizeof h->point);
		}
	} else {
		res->kase = RC_CASE_ONE;
		if ((need & ~(unsigned)RC_NEED_HIT) == 0) {
			res->hit = nsgn == 0 || nsgn == dsgn;
			return RC_OK;
		}
		if (nsgn == 0)
			t = 0;
		else {
			/* Both near 1 before dividing: an exact den of
			   2^-940 (a grazing ray) keeps its bound finite. */
			int kq = rc__expo(num.hi), kd = rc__expo(den.hi);

			t = xd_to_double(xd_div(xd_ldexp(num, -kq),
			    xd_ldexp(den, -kd)), kn - ed - en + kq - kd, &err);
		}
		if (!isfinite(t))
			res->flags |= RC_FLAG_OVERFLOW;
		else {
			h = &res->hits[res->nhits++];
			h->t = t;
			if (need & RC_NEED_ERR)
				h->t_err = nsgn == 0 ? 0 : err;
			if (need & (RC_NEED_POINT | RC_NEED_STEPS))
				for (i = 0; i < 3; i++)
					h->point[i] = fma(t, d[i], o[i]);
			if (need & RC_NEED_STEPS)
				res->steps.plane.t = t;
		}
	}
	if (res->nhits && (need & (RC_NEED_NORMAL | RC_NEED_STEPS))) {
		double len = sqrt(ns[0] * ns[0] + ns[1] * ns[1] + ns[2] * ns[2]);

		h = &res->hits[0];
		for (i = 0; i < 3; i++)
			h->normal[i] = ns[i] / len;
	}
	rc__finish_t0(res);
	return RC_OK;
}

static int
plane_textbook(const double *o, const double *d, const rc_plane *pl,
    unsigned need, rc_result *res)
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
		res->steps.plane.D = D;
		res->steps.plane.num = num;
		res->steps.plane.den = den;
	}
	if (!isfinite(num) || !isfinite(den)) {
		res->flags |= RC_FLAG_NONFINITE;
		res->kase = RC_CASE_ONE;
		rc__finish_t0(res);
		return RC_OK;
	}
	if (den == 0) {
		res->kase = num == 0 ? RC_CASE_CONTAINED : RC_CASE_PARALLEL;
		if (num != 0) {
			rc__finish_t0(res);
			return RC_OK;
		}
		t = 0;
	} else {
		res->kase = RC_CASE_ONE;
		t = num / den;
		if (!isfinite(t)) {
			res->flags |= RC_FLAG_NONFINITE;
			rc__finish_t0(res);
			return RC_OK;
		}
	}
	if (need & RC_NEED_STEPS)
		res->steps.plane.t = t;
	h = &res->hits[res->nhits++];
	h->t = t;
	len = sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
	for (i = 0; i < 3; i++) {
		if (need & (RC_NEED_POINT | RC_NEED_STEPS))
			h->point[i] = o[i] + t * d[i];
		if (need & (RC_NEED_NORMAL | RC_NEED_STEPS))
			h->normal[i] = n[i] / len;
	}
	rc__finish_t0(res);
	return RC_OK;
}

int
RC_API(ray_plane)(const rc_ray *ray, const rc_plane *pl0, unsigned need,
    int method, rc_result *res)
{
	uint64_t amax;
	double o[3], d[3];
	rc_plane pl;
	int st;

	RC_DISPATCH(ray_plane, (ray, pl0, need, method, res));

	if (res == NULL || ray == NULL || pl0 == NULL)
		return rc__fail(res, RC_ENULL);
	rc__fail(res, RC_OK);
	memset(res->hits, 0, sizeof res->hits);
	(void)amax;
	if ((st = rc__ray_in(ray, 0, o, d, &amax)) != RC_OK)
		return rc__fail(res, st);
	pl = *pl0;
	rc__vec_in(pl0->n, ray->dim, pl.n);
	rc__vec_in(pl0->p, ray->dim, pl.p);
	if (!rc__finite3(pl.n) ||
	    (pl.has_point ? !rc__finite3(pl.p) : !isfinite(pl.D)))
		return rc__fail(res, RC_ENONFINITE);
	if (rc__zero3(d))
		return rc__fail(res, RC_EDIRECTION);
	if (rc__zero3(pl.n))
		return rc__fail(res, RC_ENORMAL);
	switch (method) {
	case RC_METHOD_STABLE:
		return plane_stable(o, d, &pl, need, res);
	case RC_METHOD_TEXTBOOK:
		return plane_textbook(o, d, &pl, need, res);
	default:
		return rc__fail(res, RC_EMETHOD);
	}
}
