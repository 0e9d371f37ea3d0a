/*
 * cylinder.c: ray-cylinder, infinite or finite with caps.
 *
 * For the notes' cylinder x^2 + y^2 = r^2 (axis z through the origin)
 * the quadratic has a = d_x^2 + d_y^2, b = 2 (o_x d_x + o_y d_y) (the
 * notes write 2 (d_x + d_y): DESIGN.md) and c = o_x^2 + o_y^2 - r^2.  For
 * an axis w through c the same holds for the components across the axis.
 * The stable method uses the cross products with w, which need no unit
 * axis and no division: with f = o - c, D = d x w and F = f x w,
 *   |D|^2 t^2 + 2 (D.F) t + |F|^2 - r^2 |w|^2 = 0,
 * whose quarter discriminant is |w|^2 (|D|^2 r^2 - (d.F)^2): the ray hits
 * iff its distance |d.(f x w)|/|d x w| from the axis is at most r.  That
 * form does not cancel like b^2 - 4ac; a sign its bound leaves open is
 * decided exactly.  a = 0 (d parallel to w) is the parallel case.
 */
#include "internal.h"
#include "numeric.h"

struct cand {
	double t, err;
	int part;
};

/* Exact sign of |D|^2 R^2 - (d.F)^2, D = d x w, F = f x w. */
static int
exact_core_sign(const double *d, const double *w, const dd *f, double R,
    int *ok)
{
	double e[RC_EXP_MAX], A[RC_EXP_MAX], Di[8], Fi[8], det[RC_EXP_MAX];
	double r2[2], t[RC_EXP_MAX], s[RC_EXP_MAX];
	int i, j, k, nA = 0, nd = 0, n, m, nD, nF;
	dd p = dd_two_prod(R, R);

	r2[0] = p.lo;
	r2[1] = p.hi;
	for (i = 0; i < 3; i++) {
		j = (i + 1) % 3;
		k = (i + 2) % 3;
		nD = rc__exp_add_prod(Di, 0, d[j], w[k]);
		nD = rc__exp_add_prod(Di, nD, -d[k], w[j]);
		m = rc__exp_mul(Di, nD, Di, nD, t);
		nA = nA >= 0 ? rc__exp_add(A, nA, t, m, 1) : -1;
		nF = rc__exp_add_prod(Fi, 0, f[j].hi, w[k]);
		nF = rc__exp_add_prod(Fi, nF, f[j].lo, w[k]);
		nF = rc__exp_add_prod(Fi, nF, -f[k].hi, w[j]);
		nF = rc__exp_add_prod(Fi, nF, -f[k].lo, w[j]);
		m = rc__exp_mul(Fi, nF, &d[i], 1, t);
		nd = nd >= 0 ? rc__exp_add(det, nd, t, m, 1) : -1;
	}
	n = rc__exp_mul(A, nA, r2, 2, e);
	m = rc__exp_mul(det, nd, det, nd, s);
	n = n >= 0 ? rc__exp_add(e, n, s, m, -1) : -1;
	*ok = n >= 0 && m >= 0;
	return rc__exp_sign(e, n);
}

/* Exact sign of |f x w|^2 - R^2 |w|^2 (the origin's side of the surface). */
static int
exact_c_sign(const double *w, const dd *f, double R, int *ok)
{
	double e[RC_EXP_MAX], Fi[8], t[RC_EXP_MAX], rw[4];
	int i, j, k, n = 0, m, nF, nr;

	for (i = 0; i < 3; i++) {
		j = (i + 1) % 3;
		k = (i + 2) % 3;
		nF = rc__exp_add_prod(Fi, 0, f[j].hi, w[k]);
		nF = rc__exp_add_prod(Fi, nF, f[j].lo, w[k]);
		nF = rc__exp_add_prod(Fi, nF, -f[k].hi, w[j]);
		nF = rc__exp_add_prod(Fi, nF, -f[k].lo, w[j]);
		m = rc__exp_mul(Fi, nF, Fi, nF, t);
		n = n >= 0 ? rc__exp_add(e, n, t, m, 1) : -1;
		nr = rc__exp_add_prod(rw, 0, R, w[i]);
		m = rc__exp_mul(rw, nr, rw, nr, t);
		n = n >= 0 ? rc__exp_add(e, n, t, m, -1) : -1;
	}
	*ok = n >= 0;
	return rc__exp_sign(e, n);
}

/*
 * Turn the candidates (side roots within the height, cap hits) into the
 * hits of the line: a finite cylinder is convex, so the line meets its
 * boundary where it enters and where it leaves the solid.
 */
static void
cyl_hits(rc_result *res, const struct cand *cd, int nc, int finite,
    const double *o, const double *d, const double *c, const double *wu,
    unsigned need)
{
	int i, j, lo = 0, hi = 0;
	rc_hit *h;

	if (nc == 0)
		return;
	for (i = 1; i < nc; i++) {
		if (cd[i].t < cd[lo].t)
			lo = i;
		if (cd[i].t > cd[hi].t)
			hi = i;
	}
	for (i = 0; i < 2; i++) {
		const struct cand *k = &cd[i == 0 ? lo : hi];

		if (i == 1 && (cd[hi].t == cd[lo].t || (!finite && nc < 2)))
			break;
		h = &res->hits[res->nhits++];
		h->t = k->t;
		if (need & RC_NEED_ERR)
			h->t_err = k->err;
		h->part = k->part;
		if (need & (RC_NEED_POINT | RC_NEED_STEPS))
			for (j = 0; j < 3; j++)
				h->point[j] = fma(k->t, d[j], o[j]);
		if (need & (RC_NEED_NORMAL | RC_NEED_STEPS)) {
			double v[3], vw, len;

			if (k->part == RC_PART_CAP0 || k->part == RC_PART_CAP1) {
				for (j = 0; j < 3; j++)
					h->normal[j] = k->part == RC_PART_CAP0 ?
					    -wu[j] : wu[j];
				continue;
			}
			for (j = 0; j < 3; j++)
				v[j] = (o[j] - c[j]) + k->t * d[j];
			vw = v[0] * wu[0] + v[1] * wu[1] + v[2] * wu[2];
			for (j = 0; j < 3; j++)
				v[j] -= vw * wu[j];
			len = sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
			for (j = 0; j < 3; j++)
				h->normal[j] = len > 0 ? v[j] / len : 0;
		}
	}
}

static int
cyl_stable(const double *o0, const double *d, const double *c0,
    const double *w, double r0, double h0, unsigned need, rc_result *res)
{
	double ds[3], ws[3], wu[3], r, h, R, H, errs;
	dd f[3];
	xd F[3], D[3], Fx[3], W, A, B, C, det, core, disc, R2, t[2], sF, sD;
	xd Hw;
	struct cand cd[4];
	int k0 = 0, ef, ed, ew, i, j, k, sgn, csgn, amb = 0, ok, n = 0;
	int nc = 0, parallel, ks, finite = h0 > 0, dsg;
	rc_cylinder_steps *st = &res->steps.cylinder;

	rc__center(o0, c0, fmax(r0, h0), f, &k0, &ef);
	for (i = 0; i < 3; i++)
		F[i] = xd_dd(f[i], 0);
	r = ldexp(r0, -k0);
	h = ldexp(h0, -k0);
	R = ldexp(r, -ef);
	H = ldexp(h, -ef);
	ed = rc__exp3(d);
	ew = rc__exp3(w);
	for (i = 0; i < 3; i++) {
		ds[i] = ldexp(d[i], -ed);
		ws[i] = ldexp(w[i], -ew);
	}
	ks = ef + k0 - ed;

	W = xd_dot3(ws, ws);
	for (i = 0; i < 3; i++) {
		j = (i + 1) % 3;
		k = (i + 2) % 3;
		D[i] = xd_sub(xd_prod(ds[j], ws[k]), xd_prod(ds[k], ws[j]));
		Fx[i] = xd_sub(xd_mul_d(F[j], ws[k]), xd_mul_d(F[k], ws[j]));
	}
	A = xd_add(xd_add(xd_sqr(D[0]), xd_sqr(D[1])), xd_sqr(D[2]));
	/* d parallel to w: d x w = 0 exactly; asked only when A could be 0 */
	parallel = 0;
	if (xd_sign(A) == 0) {
		parallel = 1;
		for (i = 0; i < 3; i++)
			if (rc__sign_det2(ds[(i + 1) % 3], ws[(i + 2) % 3],
			    ds[(i + 2) % 3], ws[(i + 1) % 3]) != 0)
				parallel = 0;
	}
	B = xd_add(xd_add(xd_mul(D[0], Fx[0]), xd_mul(D[1], Fx[1])),
	    xd_mul(D[2], Fx[2]));
	R2 = xd_prod(R, R);
	C = xd_sub(xd_add(xd_add(xd_sqr(Fx[0]), xd_sqr(Fx[1])), xd_sqr(Fx[2])),
	    xd_mul(R2, W));
	det = xd_add(xd_add(xd_mul_d(Fx[0], ds[0]), xd_mul_d(Fx[1], ds[1])),
	    xd_mul_d(Fx[2], ds[2]));
	core = xd_sub(xd_mul(A, R2), xd_sqr(det));
	disc = xd_mul(W, core);
	csgn = xd_sign(C);
	if (csgn == 0) {
		csgn = exact_c_sign(ws, f, R, &ok);
		if (!ok)
			csgn = C.hi > 0 ? 1 : C.hi < 0 ? -1 : 0;
	}
	{
		double len = sqrt(dd_round(xd_v(W)));

		for (i = 0; i < 3; i++)
			wu[i] = ws[i] / len;
	}
	/* heights along the axis: for the finite cylinder and the steps */
	if (finite || (need & RC_NEED_STEPS)) {
		sF = xd_add(xd_add(xd_mul_d(F[0], ws[0]), xd_mul_d(F[1],
		    ws[1])), xd_mul_d(F[2], ws[2]));
		sD = xd_dot3(ds, ws);
	} else
		sF = sD = xd_d(0);

	if (parallel) {
		res->kase = RC_CASE_PARALLEL;
		sgn = -1;
	} else {
		sgn = xd_sign(core);
		if (sgn == 0) {
			res->flags |= RC_FLAG_REFINED;
			sgn = exact_core_sign(ds, ws, f, R, &ok);
			if (!ok)
				amb = 1;
		}
		if (amb) {
			res->flags |= RC_FLAG_AMBIGUOUS;
			res->kase = RC_CASE_ONE;
		} else
			res->kase = sgn > 0 ? RC_CASE_TWO : sgn == 0 ?
			    RC_CASE_ONE : RC_CASE_NONE;
		n = rc__quad_roots(A, B, C, disc, 0, amb ? 0 : sgn, csgn == 0,
		    t);
	}
	if (need & RC_NEED_STEPS) {
		rc_quad_steps *q = &st->q;
		int kb = ed + ef + k0, kc = 2 * (ef + k0);
		dd b2 = dd_mul(xd_v(B), xd_v(B)), ac = dd_mul(xd_v(A), xd_v(C));
		dd Wv = xd_v(W), W2 = dd_mul(Wv, Wv);
		double fw = dd_round(dd_div(xd_v(sF), dd_d(sqrt(Wv.hi))));

		for (i = 0; i < 3; i++)
			q->f[i] = ldexp(dd_round(f[i]) - fw * wu[i], ef + k0);
		q->a = ldexp(dd_round(dd_div(xd_v(A), Wv)), 2 * ed);
		q->b = ldexp(dd_round(dd_div(xd_v(B), Wv)), kb + 1);
		q->c = ldexp(dd_round(dd_div(xd_v(C), Wv)), kc);
		q->b2 = ldexp(dd_round(dd_div(b2, W2)), 2 * kb + 2);
		q->ac4 = ldexp(dd_round(dd_div(ac, W2)), 2 * ed + kc + 2);
		q->disc = ldexp(dd_round(dd_div(xd_v(core), Wv)), 2 * kb + 2);
		q->disc_err = XD_UP(ldexp(core.e / (Wv.hi * (1 - 4 * RC_U)),
		    2 * kb + 2));
		if (sgn == 0 && !amb && !parallel)
			q->disc = q->disc_err = 0;
		if (parallel)
			q->a = q->b = q->disc = q->b2 = q->ac4 = q->disc_err = 0;
		memcpy(st->w, wu, sizeof wu);
		st->dw = ldexp(dd_round(dd_div(xd_v(sD), dd_d(sqrt(Wv.hi)))),
		    ed);
		st->fw = ldexp(fw, ef + k0);
		st->finite = finite;
		st->h = h0;
	}

	/* Side roots, kept when their height lies in [0, h]. */
	Hw = finite ? xd_mul_d(xd_sqrt(W), H) : xd_d(0);
	for (i = 0; i < n; i++) {
		double tt = xd_to_double(t[i], ks, &errs);
		xd s = xd_d(0);
		int okside = 1;

		if (!isfinite(tt)) {
			res->flags |= RC_FLAG_OVERFLOW;
			continue;
		}
		if (finite || (need & RC_NEED_STEPS))
			s = xd_add(sF, xd_mul(sD, t[i]));
		if (finite)
			okside = xd_sign(s) >= 0 && xd_sign(xd_sub(Hw, s)) >= 0;
		if (need & RC_NEED_STEPS) {
			st->q.t[i] = tt;
			st->s[i] = ldexp(dd_round(dd_div(xd_v(s),
			    dd_d(sqrt(W.hi)))), ef + k0);
			st->side_ok[i] = okside;
		}
		if (okside) {
			cd[nc].t = tt;
			cd[nc].err = errs;
			cd[nc++].part = RC_PART_SURFACE;
		}
	}
	/* Caps: where the ray meets the planes s = 0 and s = h. */
	dsg = xd_sign(sD);
	if (dsg == 0) {
		double tm[6];

		for (i = 0; i < 3; i++) {
			dd p = dd_two_prod(ds[i], ws[i]);

			tm[2 * i] = p.lo;
			tm[2 * i + 1] = p.hi;
		}
		dsg = rc__sign_sum(tm, 6);
	}
	if (finite && dsg != 0) {
		for (i = 0; i < 2; i++) {
			xd num = i == 0 ? xd_neg(sF) : xd_sub(Hw, sF);
			xd tc = xd_div(num, sD), g = xd_d(0);
			double tt = xd_to_double(tc, ks, &errs);
			int okcap;

			for (j = 0; j < 3; j++)
				g = xd_add(g, xd_sqr(xd_add(Fx[j], xd_mul(D[j],
				    tc))));
			okcap = xd_sign(xd_sub(xd_mul(R2, W), g)) >= 0;
			if (need & RC_NEED_STEPS) {
				st->t_cap[i] = tt;
				st->rho2[i] = ldexp(dd_round(dd_div(xd_v(g),
				    xd_v(W))), 2 * (ef + k0));
				st->cap_ok[i] = okcap && isfinite(tt);
			}
			if (!isfinite(tt)) {
				res->flags |= RC_FLAG_OVERFLOW;
				continue;
			}
			if (okcap) {
				cd[nc].t = tt;
				cd[nc].err = errs;
				cd[nc++].part = RC_PART_CAP0 + i;
			}
		}
	}
	if (parallel && !finite && csgn == 0) {
		/* The ray lies on the surface: every t is a hit. */
		cd[nc].t = cd[nc].err = 0;
		cd[nc++].part = RC_PART_SURFACE;
	}
	cyl_hits(res, cd, nc, finite, o0, d, c0, wu, need);
	rc__finish_t0(res);
	return RC_OK;
}

static int
cyl_naive(const double *o, const double *d, const double *c, const double *w,
    double r, double h, unsigned need, int method, rc_result *res)
{
	double wu[3], len, f[3], dp[3], fp[3], dw, fw, a, b, cc, disc, t[2];
	struct cand cd[4];
	int i, n, nc = 0, finite = h > 0;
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
		st->h = h;
	}
	if (a == 0) {
		res->kase = RC_CASE_PARALLEL;
		n = 0;
	} else {
		n = rc__quad_naive(a, b, cc, disc, method == RC_METHOD_QROOTS, t);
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
			cd[nc].t = t[i];
			cd[nc].err = 0;
			cd[nc++].part = RC_PART_SURFACE;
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
				st->cap_ok[i] = g <= r * r && isfinite(tc);
			}
			if (g <= r * r && isfinite(tc)) {
				cd[nc].t = tc;
				cd[nc].err = 0;
				cd[nc++].part = RC_PART_CAP0 + i;
			}
		}
	if (a == 0 && !finite && cc == 0) {
		cd[nc].t = cd[nc].err = 0;
		cd[nc++].part = RC_PART_SURFACE;
	}
	cyl_hits(res, cd, nc, finite, o, d, c, wu, need);
	rc__finish_t0(res);
	return RC_OK;
}

int
RC_API(ray_cylinder)(const rc_ray *ray, const rc_cylinder *cy, unsigned need,
    int method, rc_result *res)
{
	uint64_t amax;
	double o[3], d[3];
	int st;

	RC_DISPATCH(ray_cylinder, (ray, cy, need, method, res));

	if (res == NULL || ray == NULL || cy == NULL)
		return rc__fail(res, RC_ENULL);
	rc__fail(res, RC_OK);
	memset(res->hits, 0, sizeof res->hits);
	(void)amax;
	if ((st = rc__ray_in(ray, 1, o, d, &amax)) != RC_OK)
		return rc__fail(res, st);
	if (!rc__finite3(cy->c) || !rc__finite3(cy->axis) ||
	    !isfinite(cy->r) || !isfinite(cy->h))
		return rc__fail(res, RC_ENONFINITE);
	if (rc__zero3(d))
		return rc__fail(res, RC_EDIRECTION);
	if (rc__zero3(cy->axis))
		return rc__fail(res, RC_EAXIS);
	if (!(cy->r > 0))
		return rc__fail(res, RC_ERADIUS);
	if (cy->h < 0)
		return rc__fail(res, RC_EHEIGHT);
	switch (method) {
	case RC_METHOD_STABLE:
		return cyl_stable(o, d, cy->c, cy->axis, cy->r, cy->h, need,
		    res);
	case RC_METHOD_TEXTBOOK:
	case RC_METHOD_QROOTS:
		return cyl_naive(o, d, cy->c, cy->axis, cy->r, cy->h, need,
		    method, res);
	default:
		return rc__fail(res, RC_EMETHOD);
	}
}
