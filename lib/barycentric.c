/*
 * barycentric.c: lambda1..3 of a point P in triangle ABC.
 *
 * The notes' 2D formulas are Cramer's rule for P - A = l2 AB + l3 AC:
 *   l2 = (AC_x AP_y - AC_y AP_x) / (AC_x AB_y - AC_y AB_x)
 *   l3 = (AP_x AB_y - AP_y AB_x) / (AC_x AB_y - AC_y AB_x)
 *   l1 = 1 - l2 - l3.
 * In 3D (raycalc(1), barycentric) the same ratios become ratios of areas
 * along the normal N = AB x AC: l2 = ((AP x AC).N)/(N.N), l3 = ((AB x AP).N)/(N.N),
 * which are the lambdas of P's orthogonal projection onto the plane.
 * Each numerator is its own edge function (l1 from BC x BP, not
 * 1 - l2 - l3, which loses l1's digits near vertex A).
 *
 * Layers, as for the ray kernels: bary_fast, every sign certified by an
 * a-priori bound in double; bary_exact, the numerators and the
 * denominator exactly (bz.h), so that the verdict is right over the
 * whole double range and each lambda is its exact value rounded (to
 * within an ulp or two: two roundings and a division); bary_run, the
 * double-double derivation for RC_NEED_STEPS.
 */
#include "internal.h"
#include "numeric.h"
#include "bz.h"

/*
 * xd_mul and xd_add, with the bound of an exact operation: two exact
 * doubles (lo = 0, e = 0) multiply exactly in dd_two_prod and add
 * exactly in dd_two_sum (barring underflow, which xd_prod's RC_SLACK
 * covers), where xd_mul and xd_add would charge their relative 6u^2 and
 * 4u^2.  The values are those of xd_mul and xd_add (their dd operations
 * reduce to the same error-free transformations); only the bound is
 * tighter, so that steps of small integers, and a sum of such products
 * that cancels to an exact zero (a point in the plane of a tilted
 * triangle: dist = 0), pass STEP_OK instead of taking steps_exact.
 */
static xd
xmul(xd a, xd b)
{
	if (a.lo == 0 && b.lo == 0 && a.e == 0 && b.e == 0)
		return xd_prod(a.hi, b.hi);
	return xd_mul(a, b);
}

static xd
xadd(xd a, xd b)
{
	if (a.lo == 0 && b.lo == 0 && a.e == 0 && b.e == 0)
		return xd_dd(dd_two_sum(a.hi, b.hi), 0);
	return xd_add(a, b);
}

static xd
det2(xd ax, xd ay, xd bx, xd by)
{
	return xadd(xmul(ax, by), xd_neg(xmul(ay, bx)));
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
	return xadd(xadd(xmul(a[0], b[0]), xmul(a[1], b[1])),
	    xmul(a[2], b[2]));
}

/* ------------------------------------------------------------------ */
/* Exact lambdas (layer 3). */

/* out = the 2D determinant of (Q - P) and (R - S): (q-p)_x (r-s)_y - ... */
static void
ex_det2(const double *P, const double *Q, const double *S, const double *R,
    rc_bz *out)
{
	RC_BZ(ax, 1);
	RC_BZ(ay, 1);
	RC_BZ(bx, 1);
	RC_BZ(by, 1);
	RC_BZ(p, 2);
	RC_BZ(q, 2);

	rc__bz_diff(&ax, Q[0], P[0]);
	rc__bz_diff(&ay, Q[1], P[1]);
	rc__bz_diff(&bx, R[0], S[0]);
	rc__bz_diff(&by, R[1], S[1]);
	rc__bz_mul(&p, &ax, &by);
	rc__bz_mul(&q, &ay, &bx);
	rc__bz_sub(out, &p, &q);
}

/* out = (Q - P) x (R - S), each component of degree 2 */
static void
ex_cross3(const double *P, const double *Q, const double *S, const double *R,
    rc_bz *out)
{
	int i;

	for (i = 0; i < 3; i++) {
		int j = (i + 1) % 3, k = (i + 2) % 3;
		double p2[2] = { P[j], P[k] }, q2[2] = { Q[j], Q[k] };
		double s2[2] = { S[j], S[k] }, r2[2] = { R[j], R[k] };

		ex_det2(p2, q2, s2, r2, &out[i]);
	}
}

static void
ex_dot3(const rc_bz *a, const rc_bz *b, rc_bz *out)
{
	RC_BZ(p, 4);
	RC_BZ(s, 4);
	int i;

	rc__bz_set(out, 0);
	for (i = 0; i < 3; i++) {
		rc__bz_mul(&p, &a[i], &b[i]);
		rc__bz_add(&s, out, &p);
		rc__bz_copy(out, &s);
	}
}

/*
 * The numerators (for A, B, C) and the denominator exactly: 2D the
 * determinants det(C - B, P - B), det(A - C, P - C), det(B - A, P - A)
 * over det(B - A, C - A); 3D their cross products dotted with
 * N = (B - A) x (C - A), over N.N.  Then the lambdas, all scaled so
 * that the denominator is near 1 before rounding.  Returns RC_EDEGENERATE
 * for a zero denominator.
 */
static int
bary_exact(const double *A, const double *B, const double *C,
    const double *P, int dim, rc_bary_result *res)
{
	const double *V[3] = { A, B, C };
	RC_BZ(n0, 4);
	RC_BZ(n1, 4);
	RC_BZ(n2, 4);
	RC_BZ(den, 4);
	rc_bz num[3];
	int i, k, sd, inside = 1;
	double dv, err;

	num[0] = n0;
	num[1] = n1;
	num[2] = n2;
	if (dim == 2) {
		ex_det2(A, B, A, C, &den);
		for (i = 0; i < 3; i++)
			ex_det2(V[(i + 1) % 3], V[(i + 2) % 3], V[(i + 1) % 3], P,
			    &num[i]);
	} else {
		RC_BZ(N0, 2); RC_BZ(N1, 2); RC_BZ(N2, 2);
		RC_BZ(c0, 2); RC_BZ(c1, 2); RC_BZ(c2, 2);
		rc_bz N[3], cr[3];

		N[0] = N0; N[1] = N1; N[2] = N2;
		cr[0] = c0; cr[1] = c1; cr[2] = c2;
		ex_cross3(A, B, A, C, N);
		ex_dot3(N, N, &den);
		for (i = 0; i < 3; i++) {
			ex_cross3(V[(i + 1) % 3], V[(i + 2) % 3], V[(i + 1) % 3],
			    P, cr);
			ex_dot3(cr, N, &num[i]);
		}
	}
	sd = rc__bz_sign(&den);
	if (sd == 0)
		return RC_EDEGENERATE;
	k = rc__bz_ilogb(&den);
	rc__bz_scale(&den, &den, -k);
	dv = rc__bz_to_double(&den, &err);
	for (i = 0; i < 3; i++) {
		int s = rc__bz_sign(&num[i]) * sd;
		double l;

		inside &= s >= 0;
		rc__bz_scale(&num[i], &num[i], -k);
		l = rc__bz_to_double(&num[i], &err) / dv;
		/* a lambda whose quotient underflowed is a zero that keeps
		   the exact sign in its sign bit, never the wrong sign */
		res->lambda[i] = s == 0 ? 0 : (l < 0) == (s < 0) && l != 0 ? l :
		    copysign(0.0, (double)s);
	}
	res->inside = inside;
	return RC_OK;
}

/*
 * The steps that bary_run's double-double cannot bound well enough
 * (STEP_OK), exactly: den, num2, num3, and in 3D N and N.N, from the
 * input doubles themselves (no scaling: bz neither under- nor
 * overflows), each rounded once to the nearest double (+-inf beyond the
 * range); dist = (AP.N) / sqrt(N.N) from the exact AP.N and N.N in xe,
 * its error below 2^-100 relative before the one last rounding.  The
 * cost, a few microseconds, is paid only where a cross product or a dot
 * product cancels past 2^-106.
 */
static void
steps_exact(const double *A, const double *B, const double *C,
    const double *P, int dim, rc_bary_steps *st)
{
	RC_BZ(den, 4);
	RC_BZ(n2, 4);
	RC_BZ(n3, 4);
	double err;
	int i;

	assert(dim == 2 || dim == 3);
	if (dim == 2) {
		/* AC_x AB_y - AC_y AB_x, AC_x AP_y - AC_y AP_x, AP_x AB_y - ... */
		ex_det2(A, C, A, B, &den);
		ex_det2(A, C, A, P, &n2);
		ex_det2(A, P, A, B, &n3);
	} else {
		RC_BZ(N0, 2); RC_BZ(N1, 2); RC_BZ(N2, 2);
		RC_BZ(c0, 2); RC_BZ(c1, 2); RC_BZ(c2, 2);
		RC_BZ(a0, 1); RC_BZ(a1, 1); RC_BZ(a2, 1);
		RC_BZ(apn, 4);
		rc_bz N[3], cr[3], ap[3];

		N[0] = N0; N[1] = N1; N[2] = N2;
		cr[0] = c0; cr[1] = c1; cr[2] = c2;
		ap[0] = a0; ap[1] = a1; ap[2] = a2;
		ex_cross3(A, B, A, C, N);		/* AB x AC */
		ex_dot3(N, N, &den);
		ex_cross3(A, P, A, C, cr);		/* AP x AC */
		ex_dot3(cr, N, &n2);
		ex_cross3(A, B, A, P, cr);		/* AB x AP */
		ex_dot3(cr, N, &n3);
		for (i = 0; i < 3; i++) {
			rc__bz_diff(&ap[i], P[i], A[i]);
			st->normal[i] = rc__bz_to_double(&N[i], &err);
		}
		ex_dot3(ap, N, &apn);
		/* a degenerate triangle (N = 0) fails later; no NaN meanwhile */
		st->dist = rc__bz_sign(&den) == 0 || rc__bz_sign(&apn) == 0 ? 0 :
		    rc__xe_to_double(rc__xe_div(rc__xe_bz(&apn),
		    rc__xe_sqrt(rc__xe_bz(&den))), &err);
	}
	st->den = rc__bz_to_double(&den, &err);
	st->num2 = rc__bz_to_double(&n2, &err);
	st->num3 = rc__bz_to_double(&n3, &err);
}

/* ------------------------------------------------------------------ */
/* The fast path (layer 1). */

#define FAST_SLACK 0x1p-800	/* as in sphere.c: underflow, with room */

/*
 * 2D: each determinant of two rounded differences is within gamma(4) of
 * the magnitudes of its two products (each difference rounds once, the
 * product once, the difference of products once): 5u m.  3D: a cross
 * component likewise gamma(4), N's too, their dot product of three
 * terms gamma(10) of the magnitudes of its monomials: 11u m, with m the
 * dot of the magnitude vectors.  FAST_SLACK covers what underflow adds:
 * at most 2^-1075 a product, each multiplied at most once more, by a
 * factor below 2^201, which the test on fac (every cross component's
 * and N's magnitude sum at most 2^200) makes sure of; fewer than 2^5 of
 * them, so below 2^-869.  Without that test an N component that
 * underflowed to 0 (its magnitude too, so m does not see it) times a
 * cross component of 2^948 lost 2^-126, and a sign came out wrong.
 * Returns 1 when every sign is certified (then res is filled), else 0.
 */
static int
bary_fast(const double *A, const double *B, const double *C,
    const double *P, int dim, rc_bary_result *res)
{
	const double *V[3] = { A, B, C };
	double num[3], e[3], den, eden, mag = 0, fac = 0;
	int i, j, k, inside = 1;

	if (dim == 2) {
		double ux = B[0] - A[0], uy = B[1] - A[1], vx = C[0] - A[0];
		double vy = C[1] - A[1];

		den = ux * vy - uy * vx;
		eden = 5 * RC_U * (fabs(ux * vy) + fabs(uy * vx)) + FAST_SLACK;
		for (i = 0; i < 3; i++) {
			const double *Q = V[(i + 1) % 3], *R = V[(i + 2) % 3];
			double ax = R[0] - Q[0], ay = R[1] - Q[1];
			double bx = P[0] - Q[0], by = P[1] - Q[1];

			num[i] = ax * by - ay * bx;
			e[i] = 5 * RC_U * (fabs(ax * by) + fabs(ay * bx)) +
			    FAST_SLACK;
			mag += e[i];
		}
	} else {
		double N[3], Nm[3];

		for (i = 0; i < 3; i++) {
			j = (i + 1) % 3;
			k = (i + 2) % 3;
			N[i] = (B[j] - A[j]) * (C[k] - A[k]) - (B[k] - A[k]) *
			    (C[j] - A[j]);
			Nm[i] = fabs((B[j] - A[j]) * (C[k] - A[k])) +
			    fabs((B[k] - A[k]) * (C[j] - A[j]));
			fac += Nm[i];
		}
		den = N[0] * N[0] + N[1] * N[1] + N[2] * N[2];
		eden = 11 * RC_U * (Nm[0] * Nm[0] + Nm[1] * Nm[1] + Nm[2] *
		    Nm[2]) + FAST_SLACK;
		for (i = 0; i < 3; i++) {
			const double *Q = V[(i + 1) % 3], *R = V[(i + 2) % 3];
			double c, cm, m = 0;
			int l;

			num[i] = 0;
			for (l = 0; l < 3; l++) {
				j = (l + 1) % 3;
				k = (l + 2) % 3;
				c = (R[j] - Q[j]) * (P[k] - Q[k]) - (R[k] - Q[k]) *
				    (P[j] - Q[j]);
				cm = fabs((R[j] - Q[j]) * (P[k] - Q[k])) +
				    fabs((R[k] - Q[k]) * (P[j] - Q[j]));
				num[i] += c * N[l];
				m += cm * Nm[l];
				fac += cm;
			}
			e[i] = 11 * RC_U * m + FAST_SLACK;
			mag += e[i];
		}
	}
	/* finite and in range (an infinite input makes a magnitude NaN or
	   infinite), a certified nonzero denominator, certified signs */
	if (!(mag + eden <= 0x1p-53 * 0x1p200) || !(fac <= 0x1p200) ||
	    !(fabs(den) > eden))
		return 0;
	for (i = 0; i < 3; i++) {
		if (!(fabs(num[i]) > e[i]))
			return 0;
		inside &= (num[i] > 0) == (den > 0);
	}
	for (i = 0; i < 3; i++) {
		double l = num[i] / den;

		/* an underflow keeps the certified sign in the sign bit */
		res->lambda[i] = l != 0 ? l : copysign(0.0, (num[i] > 0) ==
		    (den > 0) ? 1.0 : -1.0);
	}
	res->inside = inside;
	return 1;
}

static int bary_run(const double *, const double *, const double *,
    const double *, int, rc_bary_result *);

/* A failed call leaves lambda, inside and flags zeroed. */
static int
bary_fail(rc_bary_result *res, int st)
{
	if (res) {
		res->lambda[0] = res->lambda[1] = res->lambda[2] = 0;
		res->inside = 0;
		res->flags = 0;
	}
	return st;
}

/* The FMA copy's name (RC_DISPATCH), declared in the file that calls
   and defines it. */
#if defined(RC_HAVE_FMA_CLONE) || defined(RC_FMA_CLONE)
int rc__barycentric_fma(const double [3], const double [3],
    const double [3], const double [3], int, unsigned, rc_bary_result *);
#endif

/* The FMA copy of this file (RC_FMA_CLONE) defines the function that
   RC_DISPATCH calls, rc__barycentric_fma, instead. */
#ifdef RC_FMA_CLONE
#define rc_barycentric rc__barycentric_fma
#endif

int
rc_barycentric(const double A[3], const double B[3], const double C[3],
    const double P[3], int dim, unsigned need, rc_bary_result *res)
{
	const double *V[4];
	double a[3], b[3], c[3], p[3];
	int i, j, st;

	RC_DISPATCH(barycentric, (A, B, C, P, dim, need, res));

	if (res == NULL || A == NULL || B == NULL || C == NULL || P == NULL)
		return bary_fail(res, RC_ENULL);
	bary_fail(res, RC_OK);
	if (dim != 2 && dim != 3)
		return bary_fail(res, RC_EDIM);
	rc__vec_in(A, dim, a);
	rc__vec_in(B, dim, b);
	rc__vec_in(C, dim, c);
	rc__vec_in(P, dim, p);
	V[0] = a;
	V[1] = b;
	V[2] = c;
	V[3] = p;
	for (i = 0; i < 4; i++)
		for (j = 0; j < 3; j++)
			if (!isfinite(V[i][j]))
				return bary_fail(res, RC_ENONFINITE);
	if (need & RC_NEED_STEPS) {
		st = bary_run(a, b, c, p, dim, res);
		if (st != RC_OK)
			return bary_fail(res, st);
	}
	if (bary_fast(a, b, c, p, dim, res))
		return RC_OK;
	if (!(need & RC_NEED_STEPS))
		res->flags |= RC_FLAG_FALLBACK;
	st = bary_exact(a, b, c, p, dim, res);
	return st == RC_OK ? RC_OK : bary_fail(res, st);
}

/*
 * The filter on a step value v of bary_run (the cheap path): accept it
 * when its running bound is v.e <= 2^-58 |v.hi|, tested as
 * 2^58 v.e <= |v.hi|, which is exact (2^-58 |hi| could round in the
 * subnormals; 2^58 e cannot, and an infinite or NaN e fails, as does
 * an infinite hi: every value here is scaled near 1).  Every xd result is
 * normalized (a fast two-sum last), so hi = fl(hi + lo) = y is the
 * double reported (times 2^k); |exact - (hi + lo)| <= v.e and
 * |hi + lo - y| <= ulp(y)/2; and u |y| < ulp(y), so v.e < 2^-5 ulp(y):
 * y is within 1/2 + 1/32 ulp of the exact value.  When 2^k takes y
 * below DBL_MIN it is rounded once more, by at most half a subnormal
 * ulp, and the error is below 1 + 1/32 of those.  An exact zero
 * (hi = lo = e = 0) passes; hi = 0 with e > 0 does not, nor a NaN.
 * A value that fails (a cancellation past the 2^-106 of double-double)
 * sends all of den, num2, num3, normal and dist to steps_exact.
 */
#define STEP_OK(v) ((v).e * 0x1p58 <= fabs((v).hi) && \
    fabs((v).hi) <= DBL_MAX)

/*
 * a * 2^k with its bound kept rigorous: xd_ldexp is exact but where a
 * part lands in the subnormals (a component far below the largest one
 * it is scaled with) and drops bits.  A nonzero part whose result is
 * below DBL_MIN may have lost up to 2^-1074 (a normal result is exact);
 * each adds that to the bound, rounded up, so that STEP_OK never takes
 * an underflowed value for an exact one.  (Compares, not a round trip
 * through rc__ldexp: this runs 27 times a call.)  An overflow to
 * infinity fails STEP_OK.
 */
static xd
xd_scale(xd a, int k)
{
	xd r = xd_ldexp(a, k);
	int n = (a.hi != 0 && fabs(r.hi) < DBL_MIN) +
	    (a.lo != 0 && fabs(r.lo) < DBL_MIN) +
	    (a.e != 0 && r.e < DBL_MIN);

	assert(a.e >= 0);
	if (n != 0)
		r.e = XD_UP(r.e + n * 0x1p-1074);
	return r;
}

static int
bary_run(const double *A, const double *B, const double *C, const double *P,
    int dim, rc_bary_result *res)
{
	double m[3], mp[3];
	dd ab[3], ac[3], ap[3], bc[3], bp[3];
	xd xab[3], xac[3], xap[3], xbc[3], xbp[3], den, num[3];
	int i, j, h, ke[3], kp, ok = 1;
	rc_bary_steps *st;

	st = &res->steps;
	memset(st, 0, sizeof *st);
	h = rc__big(A, dim) || rc__big(B, dim) || rc__big(C, dim) ||
	    rc__big(P, dim);
	for (j = 0; j < 3; j++) {
		double a = A[j], b = B[j], c = C[j], p = P[j];

		if (j >= dim)
			a = b = c = p = 0;
		/*
		 * Halving (h) is exact but for an odd subnormal, whose last
		 * bit it drops: then the differences below are not the
		 * exact ones their zero error bound claims, and only the
		 * exact path is right.
		 */
		if (h && (0.5 * a * 2 != a || 0.5 * b * 2 != b ||
		    0.5 * c * 2 != c || 0.5 * p * 2 != p))
			ok = 0;
		/* the correctly rounded differences, as steps (inf beyond
		   the range, as the exact difference rounds) */
		st->ab[j] = b - a;
		st->ac[j] = c - a;
		st->ap[j] = p - a;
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
		xab[j] = xd_scale(xd_dd(ab[j], 0), -ke[j]);
		xac[j] = xd_scale(xd_dd(ac[j], 0), -ke[j]);
		xap[j] = xd_scale(xd_dd(ap[j], 0), -ke[j] - kp);
		xbc[j] = xd_scale(xd_dd(bc[j], 0), -ke[j]);
		xbp[j] = xd_scale(xd_dd(bp[j], 0), -ke[j] - kp);
	}
	if (dim == 2) {
		int k2 = ke[0] + ke[1] + 2 * h;

		den = det2(xac[0], xac[1], xab[0], xab[1]);
		num[1] = det2(xac[0], xac[1], xap[0], xap[1]);
		num[2] = det2(xap[0], xap[1], xab[0], xab[1]);
		/* l1: BC x BP, oriented like AC x AB */
		num[0] = det2(xbp[0], xbp[1], xbc[0], xbc[1]);
		st->den = rc__ldexp(dd_round(xd_v(den)), k2);
		st->num2 = rc__ldexp(dd_round(xd_v(num[1])), k2 + kp);
		st->num3 = rc__ldexp(dd_round(xd_v(num[2])), k2 + kp);
		ok &= STEP_OK(den) & STEP_OK(num[1]) & STEP_OK(num[2]);
	} else {
		xd N[3], c[3][3], nn, len2, dist;
		double nm[3];
		int kn, kk = ke[0] + h;

		xcross(xab, xac, N);
		for (i = 0; i < 3; i++)
			nm[i] = N[i].hi;
		xcross(xap, xac, c[1]);
		xcross(xab, xap, c[2]);
		xcross(xbc, xbp, c[0]);
		/* N and the crosses at a common scale near 1 */
		kn = rc__exp3(nm);
		for (i = 0; i < 3; i++) {
			N[i] = xd_scale(N[i], -kn);
			for (j = 0; j < 3; j++)
				c[j][i] = xd_scale(c[j][i], -kn);
		}
		nn = xdot(N, N);
		den = nn;
		for (i = 0; i < 3; i++)
			num[i] = xdot(c[i], N);
		for (i = 0; i < 3; i++)
			st->normal[i] = rc__ldexp(dd_round(xd_v(N[i])), kn + 2 * kk);
		st->den = rc__ldexp(dd_round(xd_v(nn)), 2 * (kn + 2 * kk));
		st->num2 = rc__ldexp(dd_round(xd_v(num[1])), 2 * (kn + 2 * kk) + kp);
		st->num3 = rc__ldexp(dd_round(xd_v(num[2])), 2 * (kn + 2 * kk) + kp);
		len2 = xd_sqrt(nn);
		dist = xd_div(xdot(xap, N), len2);
		st->dist = rc__ldexp(dd_round(xd_v(dist)), kk + kp);
		for (i = 0; i < 3; i++)
			ok &= STEP_OK(N[i]);
		ok &= STEP_OK(nn) & STEP_OK(num[1]) & STEP_OK(num[2]) &
		    STEP_OK(dist);
	}
	if (!ok)
		steps_exact(A, B, C, P, dim, st);
	return RC_OK;
}
