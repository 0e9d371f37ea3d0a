/*
 * barycentric.c: lambda1..3 of a point P in triangle ABC.
 *
 * The notes' 2D formulas are Cramer's rule for P - A = l2 AB + l3 AC:
 *   l2 = (AC_x AP_y - AC_y AP_x) / (AC_x AB_y - AC_y AB_x)
 *   l3 = (AP_x AB_y - AP_y AB_x) / (AC_x AB_y - AC_y AB_x)
 *   l1 = 1 - l2 - l3.
 * In 3D (DESIGN.md) the same ratios become ratios of areas along the
 * normal N = AB x AC: l2 = ((AP x AC).N)/(N.N), l3 = ((AB x AP).N)/(N.N),
 * which are the lambdas of P's orthogonal projection onto the plane.
 * Differences are exact (double-double); each numerator is its own edge
 * function (l1 from BC x BP, not 1 - l2 - l3, which loses l1's digits near
 * vertex A), and in 2D the inside test uses exact signs.
 */
#include "internal.h"
#include "numeric.h"

/* Exact sign of ax*by - ay*bx for dd inputs. */
static int
det2_sign(dd ax, dd ay, dd bx, dd by)
{
	double e[RC_EXP_MAX], a[2][2] = { { ax.hi, ax.lo }, { ay.hi, ay.lo } };
	double b[2][2] = { { bx.hi, bx.lo }, { by.hi, by.lo } };
	int n = 0, i, j;

	for (i = 0; i < 2; i++)
		for (j = 0; j < 2; j++) {
			n = rc__exp_add_prod(e, n, a[0][i], b[1][j]);
			n = rc__exp_add_prod(e, n, -a[1][i], b[0][j]);
		}
	return rc__exp_sign(e, n);
}

static xd
det2(xd ax, xd ay, xd bx, xd by)
{
	return xd_sub(xd_mul(ax, by), xd_mul(ay, bx));
}

static void
xcross(const xd *a, const xd *b, xd *c)
{
	c[0] = det2(a[1], a[2], b[1], b[2]);
	c[1] = det2(a[2], a[0], b[2], b[0]);
	c[2] = det2(a[0], a[1], b[0], b[1]);
}

static xd
xdot(const xd *a, const xd *b)
{
	return xd_add(xd_add(xd_mul(a[0], b[0]), xd_mul(a[1], b[1])),
	    xd_mul(a[2], b[2]));
}

static int bary_run(const double *, const double *, const double *,
    const double *, int, rc_bary_result *);

/* A failed call leaves the whole result zeroed, as for the kernels. */
int
RC_API(barycentric)(const double A[3], const double B[3], const double C[3],
    const double P[3], int dim, unsigned need, rc_bary_result *res)
{
	int st;

	RC_DISPATCH(barycentric, (A, B, C, P, dim, need, res));

	(void)need;	/* every lambda needs the same work */
	if (res == NULL || A == NULL || B == NULL || C == NULL || P == NULL) {
		if (res)
			memset(res, 0, sizeof *res);
		return RC_ENULL;
	}
	st = bary_run(A, B, C, P, dim, res);
	if (st != RC_OK)
		memset(res, 0, sizeof *res);
	return st;
}

static int
bary_run(const double *A, const double *B, const double *C, const double *P,
    int dim, rc_bary_result *res)
{
	const double *V[4] = { A, B, C, P };
	double m[3], mp[3];
	dd ab[3], ac[3], ap[3], bc[3], bp[3];
	xd xab[3], xac[3], xap[3], xbc[3], xbp[3], den, num[3];
	int i, j, sd, s[3], h, ke[3], kp;
	rc_bary_steps *st;

	memset(res, 0, sizeof *res);
	st = &res->steps;
	if (dim != 2 && dim != 3)
		return RC_EDIM;
	for (i = 0; i < 4; i++)
		for (j = 0; j < dim; j++)
			if (!isfinite(V[i][j]))
				return RC_ENONFINITE;
	h = rc__big(A, dim) || rc__big(B, dim) || rc__big(C, dim) ||
	    rc__big(P, dim);
	for (j = 0; j < 3; j++) {
		double a = A[j], b = B[j], c = C[j], p = P[j];

		if (j >= dim)
			a = b = c = p = 0;
		ab[j] = dd_diff(b, a, h);
		ac[j] = dd_diff(c, a, h);
		ap[j] = dd_diff(p, a, h);
		bc[j] = dd_diff(c, b, h);
		bp[j] = dd_diff(p, b, h);
		m[j] = fmax(fabs(ab[j].hi), fabs(ac[j].hi));
		mp[j] = fmax(fabs(ap[j].hi), fabs(bp[j].hi));
	}
	/*
	 * Scales by powers of two, so that no product leaves the double
	 * range: in 2D each axis has its own (every term of a 2x2
	 * determinant then carries the same factor 2^-(kx + ky), and the
	 * ratios are exact); in 3D one common scale, and the cross products
	 * are rescaled together before they are dotted.
	 */
	for (j = 0; j < 3; j++) {
		ke[j] = dim == 2 ? rc__expo(m[j]) : rc__exp3(m);
		if (ke[j] == RC_EXP_ZERO)
			ke[j] = 0;	/* a flat axis: nothing to scale */
	}
	if (dim == 2)
		ke[2] = 0;
	/*
	 * P far from a small triangle: the vectors to P get one more common
	 * scale 2^-kp (every numerator is linear in them), given back to the
	 * lambdas at the end.
	 */
	kp = 0;
	for (j = 0; j < 3; j++)
		if (rc__expo(mp[j]) - ke[j] > kp)
			kp = rc__expo(mp[j]) - ke[j];
	for (j = 0; j < 3; j++) {
		xab[j] = xd_ldexp(xd_dd(ab[j], 0), -ke[j]);
		xac[j] = xd_ldexp(xd_dd(ac[j], 0), -ke[j]);
		xap[j] = xd_ldexp(xd_dd(ap[j], 0), -ke[j] - kp);
		xbc[j] = xd_ldexp(xd_dd(bc[j], 0), -ke[j]);
		xbp[j] = xd_ldexp(xd_dd(bp[j], 0), -ke[j] - kp);
		st->ab[j] = ldexp(dd_round(ab[j]), h);
		st->ac[j] = ldexp(dd_round(ac[j]), h);
		st->ap[j] = ldexp(dd_round(ap[j]), h);
	}
	if (dim == 2) {
		int k2 = ke[0] + ke[1] + 2 * h;

		den = det2(xac[0], xac[1], xab[0], xab[1]);
		num[1] = det2(xac[0], xac[1], xap[0], xap[1]);
		num[2] = det2(xap[0], xap[1], xab[0], xab[1]);
		/* l1: BC x BP, oriented like AC x AB */
		num[0] = det2(xbp[0], xbp[1], xbc[0], xbc[1]);
		sd = det2_sign(xd_v(xac[0]), xd_v(xac[1]), xd_v(xab[0]),
		    xd_v(xab[1]));
		if (sd == 0)
			return RC_EDEGENERATE;
		s[1] = det2_sign(xd_v(xac[0]), xd_v(xac[1]), xd_v(xap[0]),
		    xd_v(xap[1]));
		s[2] = det2_sign(xd_v(xap[0]), xd_v(xap[1]), xd_v(xab[0]),
		    xd_v(xab[1]));
		s[0] = det2_sign(xd_v(xbp[0]), xd_v(xbp[1]), xd_v(xbc[0]),
		    xd_v(xbc[1]));
		st->den = ldexp(dd_round(xd_v(den)), k2);
		st->num2 = ldexp(dd_round(xd_v(num[1])), k2 + kp);
		st->num3 = ldexp(dd_round(xd_v(num[2])), k2 + kp);
	} else {
		xd N[3], c[3][3], nn, len2;
		double nm[3];
		int kn, kk = ke[0] + h;

		xcross(xab, xac, N);
		for (i = 0; i < 3; i++)
			nm[i] = N[i].hi;
		if (rc__zero3(nm) || xd_sign(xdot(N, N)) == 0) {
			/* exact: all components of AB x AC zero? */
			int z = 1;

			for (i = 0; i < 3 && z; i++) {
				int i1 = (i + 1) % 3, i2 = (i + 2) % 3;

				z = det2_sign(xd_v(xab[i1]), xd_v(xab[i2]),
				    xd_v(xac[i1]), xd_v(xac[i2])) == 0;
			}
			if (z)
				return RC_EDEGENERATE;
		}
		xcross(xap, xac, c[1]);
		xcross(xab, xap, c[2]);
		xcross(xbc, xbp, c[0]);
		/* N and the crosses at a common scale near 1 */
		kn = rc__exp3(nm);
		for (i = 0; i < 3; i++) {
			N[i] = xd_ldexp(N[i], -kn);
			for (j = 0; j < 3; j++)
				c[j][i] = xd_ldexp(c[j][i], -kn);
		}
		nn = xdot(N, N);
		den = nn;
		for (i = 0; i < 3; i++)
			num[i] = xdot(c[i], N);
		sd = 1;
		for (i = 0; i < 3; i++) {
			s[i] = xd_sign(num[i]);
			if (s[i] == 0) {
				res->flags |= RC_FLAG_REFINED;
				s[i] = (num[i].hi > 0) - (num[i].hi < 0);
				if (num[i].hi != 0)
					res->flags |= RC_FLAG_AMBIGUOUS;
			}
		}
		for (i = 0; i < 3; i++)
			st->normal[i] = ldexp(dd_round(xd_v(N[i])), kn + 2 * kk);
		st->den = ldexp(dd_round(xd_v(nn)), 2 * (kn + 2 * kk));
		st->num2 = ldexp(dd_round(xd_v(num[1])), 2 * (kn + 2 * kk) + kp);
		st->num3 = ldexp(dd_round(xd_v(num[2])), 2 * (kn + 2 * kk) + kp);
		len2 = xd_sqrt(nn);
		st->dist = ldexp(dd_round(xd_v(xd_div(xdot(xap, N), len2))),
		    kk + kp);
	}
	for (i = 0; i < 3; i++) {
		res->lambda[i] = s[i] == 0 ? 0 :
		    ldexp(dd_round(xd_v(xd_div(num[i], den))), kp);
		if (s[i] != 0 && (res->lambda[i] < 0) != (s[i] * sd < 0))
			res->lambda[i] = 0;	/* underflow kept its sign */
	}
	res->inside = s[0] * sd >= 0 && s[1] * sd >= 0 && s[2] * sd >= 0;
	return RC_OK;
}
