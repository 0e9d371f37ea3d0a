/*
 * triangle.c: ray-triangle.
 *
 * The notes: intersect the plane N.p = D with N = AB x AC, D = A.N, then
 * the inside-outside test: AB x AP, BC x BP, CA x CP dotted with N all
 * >= 0 (DESIGN.md: >= so that edges and vertices count).  Both that test
 * and Moller-Trumbore round P or their edge terms differently in two
 * triangles that share an edge, so a ray through the edge can slip
 * between them.  The stable verdict is the watertight test of Woop,
 * Benthin and Wald ("Watertight ray/triangle intersection", JCGT 2013):
 * shear the vertices into the ray's frame, where the edge functions of a
 * shared edge are computed from the same numbers with opposite signs;
 * where one is zero its sign is decided exactly.  t comes from the plane
 * equation in double-double, the lambdas from the edge functions.
 */
#include "internal.h"
#include "numeric.h"

static void
cross(const double *a, const double *b, double *c)
{
	c[0] = a[1] * b[2] - a[2] * b[1];
	c[1] = a[2] * b[0] - a[0] * b[2];
	c[2] = a[0] * b[1] - a[1] * b[0];
}

static double
dot(const double *a, const double *b)
{
	return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

/*
 * Exact test of AB x AC = 0 (collinear or coincident vertices): each
 * component is a 2x2 determinant of exact differences.
 */
static int
degenerate(const double *A, const double *B, const double *C)
{
	double e[RC_EXP_MAX], m[3], ab[3], ac[3], N[3], w;
	dd u[3], v[3];
	int i, j, k, n, s, h;

	/*
	 * Filter: in double, with a bound on the rounding of B - A, C - A
	 * and the cross product (5u of the products' magnitudes is ample),
	 * a component clearly away from zero settles it without the exact
	 * expansions.  Inputs whose products under- or overflow go exact.
	 */
	for (i = 0; i < 3; i++) {
		ab[i] = B[i] - A[i];
		ac[i] = C[i] - A[i];
	}
	for (i = 0; i < 3; i++) {
		j = (i + 1) % 3;
		k = (i + 2) % 3;
		N[i] = ab[j] * ac[k] - ab[k] * ac[j];
		w = fabs(ab[j] * ac[k]) + fabs(ab[k] * ac[j]);
		if (isfinite(w) && w > 0x1p-900 && fabs(N[i]) > 5 * RC_U * w)
			return 0;
	}

	h = rc__big(A, 3) || rc__big(B, 3) || rc__big(C, 3);
	for (i = 0; i < 3; i++) {
		u[i] = dd_diff(B[i], A[i], h);
		v[i] = dd_diff(C[i], A[i], h);
		m[i] = fmax(fabs(u[i].hi), fabs(v[i].hi));
	}
	/* one power-of-two scale: the products then cannot underflow */
	s = rc__exp3(m);
	for (i = 0; i < 3; i++) {
		u[i].hi = ldexp(u[i].hi, -s);
		u[i].lo = ldexp(u[i].lo, -s);
		v[i].hi = ldexp(v[i].hi, -s);
		v[i].lo = ldexp(v[i].lo, -s);
	}
	for (i = 0; i < 3; i++) {
		j = (i + 1) % 3;
		k = (i + 2) % 3;
		/* u_j v_k - u_k v_j */
		n = rc__exp_add_prod(e, 0, u[j].hi, v[k].hi);
		n = rc__exp_add_prod(e, n, u[j].hi, v[k].lo);
		n = rc__exp_add_prod(e, n, u[j].lo, v[k].hi);
		n = rc__exp_add_prod(e, n, u[j].lo, v[k].lo);
		n = rc__exp_add_prod(e, n, -u[k].hi, v[j].hi);
		n = rc__exp_add_prod(e, n, -u[k].hi, v[j].lo);
		n = rc__exp_add_prod(e, n, -u[k].lo, v[j].hi);
		n = rc__exp_add_prod(e, n, -u[k].lo, v[j].lo);
		if (n != 0)
			return 0;
	}
	return 1;
}

/*
 * The plane in double-double: t = ((A - o).N)/(d.N), N = AB x AC, all
 * scaled by powers of two.  Returns the sign of d.N (exact where the
 * bound leaves it open); fills *t (and its bound) when nonzero.
 */
static int
plane_t(const double *o, const double *d, const double *A, const double *B,
    const double *C, double *t, double *terr, double *Nout, double *Ns,
    int *kN, double *Dout, double *numout, double *denout, int *ovf)
{
	dd ab[3], ac[3], ao[3];
	xd e1[3], e2[3], f[3], N[3], num, den;
	double m1[3], m2[3], m3[3], ds[3];
	int i, j, k, k1, k2, k3, ed, s, h;

	h = rc__big(A, 3) || rc__big(B, 3) || rc__big(C, 3) || rc__big(o, 3);
	for (i = 0; i < 3; i++) {
		ab[i] = dd_diff(B[i], A[i], h);
		ac[i] = dd_diff(C[i], A[i], h);
		ao[i] = dd_diff(A[i], o[i], h);
		m1[i] = ab[i].hi;
		m2[i] = ac[i].hi;
		m3[i] = ao[i].hi;
	}
	k1 = rc__exp3(m1);
	k2 = rc__exp3(m2);
	k3 = rc__exp3(m3);
	ed = rc__exp3(d);
	for (i = 0; i < 3; i++) {
		e1[i] = xd_dd(ab[i], 0);
		e1[i] = xd_ldexp(e1[i], -k1);
		e2[i] = xd_ldexp(xd_dd(ac[i], 0), -k2);
		f[i] = xd_ldexp(xd_dd(ao[i], 0), -k3);
		ds[i] = ldexp(d[i], -ed);
	}
	for (i = 0; i < 3; i++) {
		j = (i + 1) % 3;
		k = (i + 2) % 3;
		N[i] = xd_sub(xd_mul(e1[j], e2[k]), xd_mul(e1[k], e2[j]));
	}
	num = xd_d(0);
	den = xd_d(0);
	for (i = 0; i < 3; i++) {
		num = xd_add(num, xd_mul(f[i], N[i]));
		den = xd_add(den, xd_mul_d(N[i], ds[i]));
	}
	/* N is (AB x AC)/2^(2h + k1 + k2) */
	for (i = 0; i < 3; i++) {
		Ns[i] = dd_round(xd_v(N[i]));
		Nout[i] = ldexp(Ns[i], 2 * h + k1 + k2);
	}
	*kN = 2 * h + k1 + k2;
	*Dout = 0;
	*numout = ldexp(dd_round(xd_v(num)), h + k3 + 2 * h + k1 + k2);
	*denout = ldexp(dd_round(xd_v(den)), ed + 2 * h + k1 + k2);
	s = xd_sign(den);
	if (s == 0) {
		/* d.N exactly: sum over i of d_i (e1_j e2_k - e1_k e2_j). */
		double ex[RC_EXP_MAX];
		int n = 0;

		for (i = 0; i < 3; i++) {
			xd ua = e1[(i + 1) % 3], vb = e2[(i + 2) % 3];
			xd uc = e1[(i + 2) % 3], vd = e2[(i + 1) % 3];
			double pa[2] = { ua.hi, ua.lo }, pb[2] = { vb.hi, vb.lo };
			double pc[2] = { uc.hi, uc.lo }, pd[2] = { vd.hi, vd.lo };
			int x, y;

			for (x = 0; x < 2; x++)
				for (y = 0; y < 2; y++) {
					dd p = dd_two_prod(pa[x], pb[y]);
					dd q = dd_two_prod(pc[x], pd[y]);

					n = rc__exp_add_prod(ex, n, p.hi, ds[i]);
					n = rc__exp_add_prod(ex, n, p.lo, ds[i]);
					n = rc__exp_add_prod(ex, n, -q.hi, ds[i]);
					n = rc__exp_add_prod(ex, n, -q.lo, ds[i]);
				}
		}
		s = rc__exp_sign(ex, n);
		if (s == 0) {
			*denout = 0;
			return 0;
		}
	}
	*t = xd_to_double(xd_div(num, den), h + k3 - ed, terr);
	*ovf = !isfinite(*t);
	{
		/* D = A.N for the derivation, rounded from a dd dot product */
		xd Dx = xd_d(0);
		int ka = rc__exp3(A);

		for (i = 0; i < 3; i++)
			Dx = xd_add(Dx, xd_mul_d(N[i], ldexp(A[i], -ka)));
		*Dout = ldexp(dd_round(xd_v(Dx)), ka + 2 * h + k1 + k2);
	}
	return s;
}

/*
 * Exact signs of the three edge functions d.((B-o) x (C-o)),
 * d.((C-o) x (A-o)), d.((A-o) x (B-o)): the ray's side of each edge line,
 * in exact expansion arithmetic.  The last word where the sheared,
 * rounded test leaves a ray near an edge or vertex outside every
 * triangle: a vertex's shear may round it off the ray, and a non-planar
 * fan seen edge-on need not cover the rounded neighbourhood.  Returns 0
 * when an expansion did not fit (the caller keeps its verdict).
 */
static int
exact_edges(const double *o, const double *d, const double *A,
    const double *B, const double *C, int *sg)
{
	const double *V[3] = { A, B, C };
	dd p[3][3];
	double m[3], ds[3], ex[RC_EXP_MAX], cx[64];
	int i, j, k, n, nc, e, ed, v, a, b, x, y, h;

	h = rc__big(A, 3) || rc__big(B, 3) || rc__big(C, 3) || rc__big(o, 3);
	for (v = 0; v < 3; v++)
		for (i = 0; i < 3; i++)
			p[v][i] = dd_diff(V[v][i], o[i], h);
	for (i = 0; i < 3; i++)
		m[i] = fmax(fabs(p[0][i].hi), fmax(fabs(p[1][i].hi),
		    fabs(p[2][i].hi)));
	e = rc__exp3(m);
	ed = rc__exp3(d);
	for (v = 0; v < 3; v++)
		for (i = 0; i < 3; i++) {
			p[v][i].hi = ldexp(p[v][i].hi, -e);
			p[v][i].lo = ldexp(p[v][i].lo, -e);
		}
	for (i = 0; i < 3; i++)
		ds[i] = ldexp(d[i], -ed);
	for (v = 0; v < 3; v++) {
		const dd *P = p[(v + 1) % 3], *Q = p[(v + 2) % 3];

		n = 0;
		for (i = 0; i < 3; i++) {
			double pj[2], pk[2], qj[2], qk[2];

			j = (i + 1) % 3;
			k = (i + 2) % 3;
			pj[0] = P[j].hi; pj[1] = P[j].lo;
			pk[0] = P[k].hi; pk[1] = P[k].lo;
			qj[0] = Q[j].hi; qj[1] = Q[j].lo;
			qk[0] = Q[k].hi; qk[1] = Q[k].lo;
			/* (P x Q)_i = P_j Q_k - P_k Q_j, then times d_i */
			nc = 0;
			for (x = 0; x < 2; x++)
				for (y = 0; y < 2; y++) {
					nc = rc__exp_add_prod(cx, nc, pj[x], qk[y]);
					nc = rc__exp_add_prod(cx, nc, -pk[x], qj[y]);
				}
			if (nc < 0)
				return 0;
			for (a = 0; a < nc; a++) {
				b = rc__exp_add_prod(ex, n, cx[a], ds[i]);
				if (b < 0)
					return 0;
				n = b;
			}
		}
		sg[v] = rc__exp_sign(ex, n);
	}
	return 1;
}

/*
 * Woop et al.'s watertight edge functions.  Returns 1 inside (edges and
 * vertices included), 0 outside; fills U, V, W (for A, B, C) and their
 * sum det.
 */
static int
watertight(const double *o, const double *d, const double *A,
    const double *B, const double *C, double *uvw, double *detp,
    int *refined)
{
	int kz = 0, kx, ky, i, su, sv, sw;
	double Sx, Sy, a[3], b[3], c[3], ax, ay, bx, by, cx, cy, U, V, W;

	for (i = 1; i < 3; i++)
		if (fabs(d[i]) > fabs(d[kz]))
			kz = i;
	kx = (kz + 1) % 3;
	ky = (kx + 1) % 3;
	if (d[kz] < 0) {
		i = kx;
		kx = ky;
		ky = i;
	}
	Sx = d[kx] / d[kz];
	Sy = d[ky] / d[kz];
	/*
	 * Halved so that A - o cannot overflow.  Every step below depends
	 * on one vertex only (watertightness needs a shared vertex to give
	 * the same numbers in every triangle); the per-triangle power-of-two
	 * scale before the products changes no sign.
	 */
	for (i = 0; i < 3; i++) {
		a[i] = 0.5 * A[i] - 0.5 * o[i];
		b[i] = 0.5 * B[i] - 0.5 * o[i];
		c[i] = 0.5 * C[i] - 0.5 * o[i];
	}
	ax = a[kx] - Sx * a[kz];
	ay = a[ky] - Sy * a[kz];
	bx = b[kx] - Sx * b[kz];
	by = b[ky] - Sy * b[kz];
	cx = c[kx] - Sx * c[kz];
	cy = c[ky] - Sy * c[kz];
	{
		double m[3] = { fmax(fabs(ax), fabs(ay)), fmax(fabs(bx), fabs(by)),
		    fmax(fabs(cx), fabs(cy)) };
		int k = rc__exp3(m);

		ax = ldexp(ax, -k);
		ay = ldexp(ay, -k);
		bx = ldexp(bx, -k);
		by = ldexp(by, -k);
		cx = ldexp(cx, -k);
		cy = ldexp(cy, -k);
	}
	U = cx * by - cy * bx;
	V = ax * cy - ay * cx;
	W = bx * ay - by * ax;
	/* A rounded zero may hide a sign: decide it exactly (the paper
	   falls back to double from float; we go to exact). */
	su = U == 0 ? rc__sign_det2(cx, by, cy, bx) : (U > 0) - (U < 0);
	sv = V == 0 ? rc__sign_det2(ax, cy, ay, cx) : (V > 0) - (V < 0);
	sw = W == 0 ? rc__sign_det2(bx, ay, by, ax) : (W > 0) - (W < 0);
	uvw[0] = U;
	uvw[1] = V;
	uvw[2] = W;
	*detp = U + V + W;
	/*
	 * Within rounding of an edge or a vertex (an edge function tiny:
	 * the coordinates are in [-1, 1)), the shear's rounding may put the
	 * ray on either side: ask the exact test, which is both watertight
	 * and right.  Two triangles sharing that edge see the same tiny
	 * function, so both are asked.
	 */
	if (fabs(U) <= 0x1p-40 || fabs(V) <= 0x1p-40 || fabs(W) <= 0x1p-40) {
		int sg[3];

		if (exact_edges(o, d, A, B, C, sg)) {
			*refined = 1;
			if ((sg[0] < 0 || sg[1] < 0 || sg[2] < 0) &&
			    (sg[0] > 0 || sg[1] > 0 || sg[2] > 0))
				return 0;
			return sg[0] != 0 || sg[1] != 0 || sg[2] != 0;
		}
	}
	if ((su < 0 || sv < 0 || sw < 0) && (su > 0 || sv > 0 || sw > 0))
		return 0;
	return *detp != 0;
}

/* N/|N| from N = Ns * 2^kN without overflow: the scale cancels. */
static void
unit_normal(const double *Ns, double *unit)
{
	double n[3], len;
	int j, k = rc__exp3(Ns);

	for (j = 0; j < 3; j++)
		n[j] = ldexp(Ns[j], -k);
	len = sqrt(dot(n, n));
	for (j = 0; j < 3; j++)
		unit[j] = n[j] / len;
}

/*
 * The notes' edges, vectors to P, crosses and their dots with N, as the
 * derivation prints them.  Scaled by powers of two so that a product too
 * large or too small for a double becomes an infinity or a zero, never
 * inf - inf = NaN; the signs (the inside test) survive either way.
 */
static void
notes_steps(rc_triangle_steps *st, const double *A, const double *B,
    const double *C, const double *Ns, int kN, double *lambda, double *unit)
{
	const double *V[3] = { A, B, C };
	double e[3], t[3], c[3], n[3], m[3], ds[3], nn;
	int i, j, ke, kn;

	for (i = 0; i < 3; i++) {
		const double *P0 = V[i], *P1 = V[(i + 1) % 3];

		for (j = 0; j < 3; j++) {
			st->edge[i][j] = P1[j] - P0[j];
			st->top[i][j] = st->p[j] - P0[j];
		}
	}
	for (i = 0; i < 3; i++) {
		m[i] = 0;
		for (j = 0; j < 3; j++)
			m[i] = fmax(m[i], fmax(fabs(st->edge[j][i]),
			    fabs(st->top[j][i])));
	}
	/* N = Ns * 2^kN, finite even where N itself overflows */
	ke = rc__exp3(m);
	kn = rc__exp3(Ns);
	for (j = 0; j < 3; j++)
		n[j] = ldexp(Ns[j], -kn);
	kn += kN;
	nn = dot(n, n);
	for (j = 0; j < 3; j++)
		unit[j] = n[j] / sqrt(nn);
	for (i = 0; i < 3; i++) {
		for (j = 0; j < 3; j++) {
			e[j] = ldexp(st->edge[i][j], -ke);
			t[j] = ldexp(st->top[i][j], -ke);
		}
		cross(e, t, c);
		ds[i] = dot(c, n);
		st->dots[i] = ldexp(ds[i], 2 * ke + kn);
		for (j = 0; j < 3; j++)
			st->cross[i][j] = ldexp(c[j], 2 * ke);
	}
	/* lambda_A from BC x BP, lambda_B from CA x CP, lambda_C from AB x AP */
	for (i = 0; i < 3; i++)
		lambda[i] = ldexp(ds[(i + 1) % 3] / nn, 2 * ke - kn);
}

static int
moller_trumbore(const double *o, const double *d, const double *A,
    const double *B, const double *C, double *t, double *uv)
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
	if (det == 0)
		return -1;
	inv = 1 / det;
	u = dot(s, p) * inv;
	cross(s, e1, q);
	v = dot(d, q) * inv;
	*t = dot(e2, q) * inv;
	uv[0] = u;
	uv[1] = v;
	return u >= 0 && v >= 0 && u + v <= 1;
}

int
RC_API(ray_triangle)(const rc_ray *ray, const rc_triangle *tr, unsigned need,
    int method, rc_result *res)
{
	uint64_t amax;
	const double *A, *B, *C;
	double o[3], d[3], N[3], D, num, den, t = 0, terr = 0, uvw[3], det, nb[3], unit[3];
	double Ns[3];
	int i, inside = 0, ovf = 0, s, kN = 0, notes;
	rc_triangle_steps st;
	rc_hit *h;

	RC_DISPATCH(ray_triangle, (ray, tr, need, method, res));

	if (res == NULL || ray == NULL || tr == NULL)
		return rc__fail(res, RC_ENULL);
	rc__fail(res, RC_OK);
	memset(res->hits, 0, sizeof res->hits);
	(void)amax;
	if ((s = rc__ray_in(ray, 1, o, d, &amax)) != RC_OK)
		return rc__fail(res, s);
	A = tr->A;
	B = tr->B;
	C = tr->C;
	if (!rc__finite3(A) || !rc__finite3(B) || !rc__finite3(C))
		return rc__fail(res, RC_ENONFINITE);
	if (rc__zero3(d))
		return rc__fail(res, RC_EDIRECTION);
	if (degenerate(A, B, C))
		return rc__fail(res, RC_EDEGENERATE);
	if (method != RC_METHOD_STABLE && method != RC_METHOD_TEXTBOOK &&
	    method != RC_METHOD_MT)
		return rc__fail(res, RC_EMETHOD);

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
	if (s == 0 || ovf) {
		res->kase = RC_CASE_PARALLEL;
		if (ovf) {
			res->kase = RC_CASE_OUTSIDE;
			res->flags |= RC_FLAG_OVERFLOW;
		}
		if (need & RC_NEED_STEPS)
			res->steps.triangle = st;
		rc__finish_t0(res);
		return RC_OK;
	}
	st.t = t;
	for (i = 0; i < 3; i++)
		st.p[i] = fma(t, d[i], o[i]);

	/* The notes' steps: for the derivation, and as the textbook test. */
	notes = (need & (RC_NEED_STEPS | RC_NEED_BARY)) ||
	    method == RC_METHOD_TEXTBOOK;
	if (notes)
		notes_steps(&st, A, B, C, Ns, kN, nb, unit);
	if (method == RC_METHOD_STABLE) {
		int refined = 0;

		inside = watertight(o, d, A, B, C, uvw, &det, &refined);
		if (refined)
			res->flags |= RC_FLAG_REFINED;
		/*
		 * The lambdas from the edge functions (they sum to det); where
		 * the exact test settled a verdict the rounded functions
		 * missed, a lambda of the wrong sign is a rounded zero.
		 */
		if (inside && det != 0)
			for (i = 0; i < 3; i++) {
				st.bary[i] = uvw[i] / det;
				if (refined && st.bary[i] < 0)
					st.bary[i] = 0;
			}
		else if (notes)
			memcpy(st.bary, nb, sizeof nb);
	} else if (method == RC_METHOD_MT) {
		double uv[2] = { 0, 0 }, tm = 0;
		int r = moller_trumbore(o, d, A, B, C, &tm, uv);

		inside = r == 1;
		if (r >= 0 && isfinite(tm)) {
			t = st.t = tm;
			for (i = 0; i < 3; i++)
				st.p[i] = o[i] + t * d[i];
		}
		st.bary[0] = 1 - uv[0] - uv[1];
		st.bary[1] = uv[0];
		st.bary[2] = uv[1];
	} else {
		inside = st.dots[0] >= 0 && st.dots[1] >= 0 && st.dots[2] >= 0;
		memcpy(st.bary, nb, sizeof nb);
	}
	if (method != RC_METHOD_TEXTBOOK && (need & RC_NEED_STEPS)) {
		int sides = st.dots[0] >= 0 && st.dots[1] >= 0 &&
		    st.dots[2] >= 0;

		if (sides != inside)
			res->flags |= RC_FLAG_DISAGREE;
	}
	st.inside = inside;
	res->kase = inside ? RC_CASE_INSIDE : RC_CASE_OUTSIDE;
	if (need & RC_NEED_STEPS)
		res->steps.triangle = st;
	if (inside) {
		h = &res->hits[res->nhits++];
		h->t = t;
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
	rc__finish_t0(res);
	return RC_OK;
}
