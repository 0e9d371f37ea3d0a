/*
 * disk.c: ray-disk (3D only).
 *
 * A disk is the part of the plane through its centre c with normal n
 * (D = n.c) within radius r of c.  The course's derivation: the plane's
 * t = n.(c - o)/(n.d) (d.n = 0: parallel, no hit, even when the ray lies
 * in the plane, as for the triangle), the point p = o + t d, then the
 * test |p - c|^2 <= r^2 (the rim counts, as a triangle's edges do).
 *
 * The stable method: the plane part is rc_ray_plane's, with the plane
 * through the point c, so that t, t_err, the case and the exact front
 * flag are the plane kernel's own (a disk links the plane's member).
 * The rim test needs no t: with f = o - c, num = n.(c - o) = -n.f and
 * den = n.d, den (p - c) = f den + num d = n x (f x d) =: q exactly, so
 *   |p - c|^2 <= r^2   iff   S = r^2 den^2 - |q|^2 >= 0   (den != 0),
 * a polynomial of degree 6 in the inputs: a filter in double with the
 * a-priori bound derived at disk_filter, and its exact sign (bz.h) where
 * the bound cannot decide.  The hit's normal is n/|n|, as the plane's
 * (it does not turn to face the ray).
 *
 * The textbook method: the same steps naively in double.
 */
#include "internal.h"
#include "bz.h"

/*
 * Bounds: u = 2^-53, gamma(k) = k u/(1 - k u).  disk_filter evaluates
 *   f = o - c, g = f x d, q = n x g, qq = q.q, rd = r (n.d), S = rd^2 - qq
 * with at most 9 roundings on any path from an input to S (f 1, the
 * products of g 2 and its difference 3, q 4 and 5, the squares 6 and
 * their two sums 8; n.d 3, r times it 4, squared 5; S 9).  So (Higham,
 * Lemma 3.4) |fl(S) - S| <= gamma(9) M, where M is the same expression
 * with every input by its absolute value and every difference a sum,
 * evaluated exactly.  Computed in double, M's terms are all >= 0 and
 * each has at most 9 roundings, so fl(M) >= M (1 - gamma(9)): the error
 * is below gamma(9)/(1 - gamma(9)) fl(M) < 9.001 u fl(M), and 10 u fl(M),
 * rounded twice more (the product and the sum with DISK_SLACK, each a
 * factor of at least 1 - u), still exceeds it.
 *
 * Underflow: the model above holds for products that do not underflow;
 * one that does adds an absolute error eta <= 2^-1075 (a sum or
 * difference of doubles that underflows is exact).  The filter runs only
 * when every input is at most 2^100 in magnitude, so |f| <= 2^101, every
 * magnitude is below 2^(101 k + 8) at a node of degree k, and nothing
 * overflows (M < 2^(6 * 101 + 8)).  An eta at a product of degree k
 * (there are 20: 6 in g, 6 in q, 3 squares, 3 in n.d, r n.d and its
 * square) reaches S times the partial derivative of S by that node, a
 * polynomial of degree 6 - k <= 5 whose magnitude is below
 * 2^8 2^(101 (6 - k)) (for a node of g: 2 * 3 |q| |n| <= 2^(4 * 101 + 8)),
 * to first order; the products of two etas, or of an eta and a
 * rounding, are smaller still.  Altogether below
 * 20 * 2^8 * 2^505 * 2^-1075 (1 + 2^-40) < 2^-557, and the same for the
 * products of M that underflow (fl(M) can come out that much lower).
 * DISK_SLACK = 2^-500 covers both.
 */
#define DISK_SLACK 0x1p-500
#define DISK_BITS_MAX 0x4630000000000000ull	/* rc__abits(0x1p100) */

/*
 * The sign of S = r^2 (n.d)^2 - |n x ((o - c) x d)|^2 from doubles: 1
 * (strictly inside the rim) or 0 (strictly outside), 2 when S = 0 is
 * within the bound (then only the exact sign can tell; the rim is
 * inside), and -1 outside the filter's range (NaN and infinities among
 * them: their bits exceed DISK_BITS_MAX).  Within the range it leaves
 * n.d and sum |n_i d_i| in *pden and *paden, for the caller's signs.
 */
RC_INLINE int
disk_filter(const double *o, const double *d, const rc_disk *dk,
    double *pden, double *paden)
{
	const double *c = dk->c, *n = dk->n;
	double f[3], af[3], g[3], ag[3], q[3], aq[3], den, aden, rd, ard, S,
	    M;
	uint64_t m;
	int i;

	m = rc__amax3(o);
	m = m > rc__amax3(d) ? m : rc__amax3(d);
	m = m > rc__amax3(c) ? m : rc__amax3(c);
	m = m > rc__amax3(n) ? m : rc__amax3(n);
	m = m > rc__abits(dk->r) ? m : rc__abits(dk->r);
	if (m > DISK_BITS_MAX)
		return -1;
	RC_UNROLL3
	for (i = 0; i < 3; i++) {
		f[i] = o[i] - c[i];
		af[i] = fabs(o[i]) + fabs(c[i]);
	}
	RC_UNROLL3
	for (i = 0; i < 3; i++) {
		int j = (i + 1) % 3, k = (i + 2) % 3;

		g[i] = f[j] * d[k] - f[k] * d[j];
		ag[i] = af[j] * fabs(d[k]) + af[k] * fabs(d[j]);
	}
	RC_UNROLL3
	for (i = 0; i < 3; i++) {
		int j = (i + 1) % 3, k = (i + 2) % 3;

		q[i] = n[j] * g[k] - n[k] * g[j];
		aq[i] = fabs(n[j]) * ag[k] + fabs(n[k]) * ag[j];
	}
	den = n[0] * d[0] + n[1] * d[1] + n[2] * d[2];
	aden = fabs(n[0] * d[0]) + fabs(n[1] * d[1]) + fabs(n[2] * d[2]);
	rd = dk->r * den;
	ard = dk->r * aden;
	*pden = den;
	*paden = aden;
	S = rd * rd - (q[0] * q[0] + q[1] * q[1] + q[2] * q[2]);
	M = ard * ard + (aq[0] * aq[0] + aq[1] * aq[1] + aq[2] * aq[2]);
	M = 10 * RC_U * M + DISK_SLACK;
	if (S > M)
		return 1;
	if (S < -M)
		return 0;
	return 2;
}

/*
 * S exactly (bz.h): f_i = o_i - c_i (degree 1), den = n.d and
 * num = -n.f (2), q_i = f_i den + num d_i (3), |q|^2 and (r den)^2 (6).
 * Returns the sign of S; with steps, s gets |p - c|^2 = |q|^2/den^2 and
 * p - c = q/den, each rounded once from a double-double (den != 0).
 */
static int
disk_exact(const double *o, const double *d, const rc_disk *dk,
    rc_disk_steps *s)
{
	RC_BZ(f0, 1);
	RC_BZ(f1, 1);
	RC_BZ(f2, 1);
	RC_BZ(den, 2);
	RC_BZ(num, 2);
	RC_BZ(t2, 2);
	RC_BZ(a3, 3);
	RC_BZ(b3, 3);
	RC_BZ(q0, 3);
	RC_BZ(q1, 3);
	RC_BZ(q2, 3);
	RC_BZ(rd, 3);
	RC_BZ(qq, 6);
	RC_BZ(sq, 6);
	RC_BZ(t6, 6);
	rc_bz *f[3] = { &f0, &f1, &f2 }, *q[3] = { &q0, &q1, &q2 };
	double err;
	int i;

	rc__bz_set(&den, 0);
	rc__bz_set(&num, 0);
	for (i = 0; i < 3; i++) {
		rc__bz_diff(f[i], o[i], dk->c[i]);
		rc__bz_add_prod(&t2, &den, dk->n[i], d[i]);
		rc__bz_copy(&den, &t2);
		rc__bz_mul_d(&a3, f[i], dk->n[i]);	/* degree 2 in a3 */
		rc__bz_sub(&t2, &num, &a3);
		rc__bz_copy(&num, &t2);
	}
	rc__bz_set(&qq, 0);
	for (i = 0; i < 3; i++) {
		rc__bz_mul(&a3, f[i], &den);
		rc__bz_mul_d(&b3, &num, d[i]);
		rc__bz_add(q[i], &a3, &b3);
		rc__bz_mul(&sq, q[i], q[i]);
		rc__bz_add(&t6, &qq, &sq);
		rc__bz_copy(&qq, &t6);
	}
	rc__bz_mul_d(&rd, &den, dk->r);
	rc__bz_mul(&sq, &rd, &rd);
	if (s != NULL && rc__bz_sign(&den) != 0) {
		xe de = rc__xe_bz(&den);

		rc__bz_mul(&t6, &den, &den);
		s->dist2 = rc__xe_to_double(rc__xe_div(rc__xe_bz(&qq),
		    rc__xe_bz(&t6)), &err);
		for (i = 0; i < 3; i++)
			s->pc[i] = rc__xe_to_double(rc__xe_div(rc__xe_bz(q[i]),
			    de), &err);
	}
	return rc__bz_cmp(&sq, &qq);
}

/*
 * The stable verdict alone over [0, inf) (a shadow ray), from doubles:
 * 1 when decided (the header set), 0 to go the full way.  The rim is
 * disk_filter's.  t >= 0 iff num = n.(c - o) and den = n.d agree in sign
 * (num = 0: t = 0), each decided by its bound: every term of num is
 * rounded four times (c - o, the product, two additions), so num is
 * within gamma(4) <= 4.01u of sum |n_i| (|c_i| + |o_i|); den's three,
 * gamma(3) <= 3.01u of sum |n_i d_i|; DISK_SLACK covers underflow (in
 * disk_filter's range a product's absolute error is below 2^-1074).  A
 * rim strictly inside (S > 0) needs n.d != 0; strictly outside, the
 * case is OUTSIDE only when den is certified nonzero (else PARALLEL,
 * for the full path).  r <= 0 and every bad input go the full way too
 * (disk_filter's range excludes NaN and infinities; d = 0 or n = 0 makes
 * S = 0, within its bound).
 */
static int
disk_hit_fast(const rc_ray *ray, const rc_disk *dk, rc_result *res)
{
	const double *o = ray->o, *d = ray->d, *n = dk->n, *c = dk->c;
	double num = 0, anum = 0, den, aden;
	int v, i, fr;

	if (!(dk->r > 0) || (v = disk_filter(o, d, dk, &den, &aden)) < 0 ||
	    v == 2)
		return 0;
	for (i = 0; i < 3; i++) {
		num += n[i] * (c[i] - o[i]);
		anum += fabs(n[i]) * (fabs(c[i]) + fabs(o[i]));
	}
	if (!(fabs(den) > 3.01 * RC_U * aden + DISK_SLACK))
		return 0;
	if (v == 0) {
		rc__head(res, 0, -1, RC_CASE_OUTSIDE);
		return 1;
	}
	if (!(fabs(num) > 4.01 * RC_U * anum + DISK_SLACK))
		return 0;
	fr = (num > 0) == (den > 0);
	rc__head(res, fr, fr - 1, RC_CASE_INSIDE);
	return 1;
}

/*
 * disk_filter, and where its range turns the input away, disk_filter
 * once more on a copy scaled by powers of two (rc__rescale_in: o, c and
 * r by 2^kp, d by 2^kd, n to [1, 2) by its own): S = r^2 (n.d)^2 -
 * |n x ((o - c) x d)|^2 is homogeneous, of degree 2 in the positions,
 * in d and in n, so it only scales by 2^(2 kp + 2 kd + 2 kn), and its
 * sign and n.d's are the exercise's own.  The filter's bound is relative
 * but for DISK_SLACK, far below the scaled values, so the copy also
 * decides where tiny inputs left S within DISK_SLACK (v = 2).  The
 * first answer stands when the copy cannot be made exactly, or is not
 * far from the input, or does not decide either.
 */
static int
disk_filter_rescue(const rc_ray *ray, const rc_disk *dk, double *pden,
    double *paden)
{
	static const struct rc__fields f = { 3,
		{ offsetof(rc_disk, c), offsetof(rc_disk, r), offsetof(rc_disk,
		n) }, { 3, 1, 3 }, { RC__POS, RC__POS, RC__FREE }, { 0 } };
	rc_ray r2;
	rc_disk d2;
	double den, aden;
	int ks, v = disk_filter(ray->o, ray->d, dk, pden, paden), w;

	/* the rim test reads no t: any need but the verdict's alone */
	if (v == 0 || v == 1 || !rc__rescale_in(ray, &r2, dk, &d2, sizeof d2,
	    &f, RC_NEED_ALL, &ks))
		return v;
	w = disk_filter(r2.o, r2.d, &d2, &den, &aden);
	if (w == 0 || w == 1) {
		*pden = den;
		*paden = aden;
		return w;
	}
	return v;
}

/* The hit of the plane kept when inside, else none: the disk's case. */
static void
disk_verdict(rc_result *res, int inside)
{
	if (res->kase != RC_CASE_ONE) {
		/* parallel, or the ray in the plane: the disk's PARALLEL */
		rc__head(res, 0, -1, RC_CASE_PARALLEL);
		return;
	}
	res->kase = inside ? RC_CASE_INSIDE : RC_CASE_OUTSIDE;
	if (!inside) {
		res->hit = 0;
		res->nearest = -1;
		res->nhits = 0;
	}
}

/*
 * The stable method: the plane's kernel for t and the front flag (its
 * steps, under RC_NEED_STEPS, are the first member of the disk's), the
 * rim test by disk_filter or disk_exact.
 */
static int
disk_stable(const rc_ray *ray, const rc_disk *dk, unsigned need,
    rc_result *res)
{
	rc_plane pl;
	double den, aden;
	int st, v, i;
	unsigned fl;

	memcpy(pl.n, dk->n, sizeof pl.n);
	memcpy(pl.p, dk->c, sizeof pl.p);
	pl.D = 0;
	pl.has_point = 1;
	st = rc_ray_plane(ray, &pl, need, RC_METHOD_STABLE, res);
	if (st != RC_OK)
		return st;
	fl = res->flags;
	v = (need & RC_NEED_STEPS) ? -1 : disk_filter_rescue(ray, dk, &den,
	    &aden);
	if (v < 0 || v == 2) {
		/* the derivation, out of range, or S within the bound */
		rc_disk_steps *s = (need & RC_NEED_STEPS) ? &res->steps.disk :
		    NULL;

		if (s != NULL) {
			for (i = 0; i < 3; i++)
				s->point[i] = s->pc[i] = 0;
			s->dist2 = 0;
			s->r2 = dk->r * dk->r;
		}
		if (s == NULL)
			fl |= RC_FLAG_FALLBACK | (v == 2 ? RC_FLAG_REFINED : 0);
		v = disk_exact(ray->o, ray->d, dk, s) >= 0;
		if (s != NULL) {
			if (res->kase == RC_CASE_ONE && res->nhits > 0)
				memcpy(s->point, res->hits[0].point,
				    sizeof s->point);
			s->inside = res->kase == RC_CASE_ONE && v;
		}
	}
	disk_verdict(res, v);
	res->flags = fl;
	return RC_OK;
}

/*
 * The notes' formulas in double, in the one order that disk_textbook and
 * its shortcut disk_tb share, so that their bits agree: the plane (D =
 * n.c, num = D - n.o, den = n.d), the point and its distance (p = o + t d,
 * p - c, |p - c|^2), the unit normal n/|n|.
 */
RC_INLINE void
book_plane(const double *o, const double *d, const rc_disk *dk, double *D,
    double *num, double *den)
{
	const double *n = dk->n, *c = dk->c;

	*D = n[0] * c[0] + n[1] * c[1] + n[2] * c[2];
	*num = *D - (n[0] * o[0] + n[1] * o[1] + n[2] * o[2]);
	*den = n[0] * d[0] + n[1] * d[1] + n[2] * d[2];
}

RC_INLINE double
book_rim(const double *o, const double *d, const double *c, double t,
    double *p, double *pc)
{
	double dist2 = 0;
	int i;

	for (i = 0; i < 3; i++) {
		p[i] = o[i] + t * d[i];
		pc[i] = p[i] - c[i];
		dist2 += pc[i] * pc[i];
	}
	return dist2;
}

RC_INLINE void
book_normal(const double *n, double *u)
{
	double len = sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
	int i;

	for (i = 0; i < 3; i++)
		u[i] = n[i] / len;
}

/* The notes' steps naively in double: D, num, den, t, p, |p - c|^2. */
static int
disk_textbook(const double *o, const double *d, const rc_disk *dk,
    const rc_ray *ray, unsigned need, rc_result *res)
{
	const double *n = dk->n, *c = dk->c;
	double D, num, den, t, p[3], pc[3], dist2, r2;
	int in, fr;
	rc_hit *h;

	book_plane(o, d, dk, &D, &num, &den);
	r2 = dk->r * dk->r;
	if (need & RC_NEED_STEPS) {
		memset(&res->steps.disk, 0, sizeof res->steps.disk);
		res->steps.disk.plane.D = D;
		res->steps.disk.plane.num = num;
		res->steps.disk.plane.den = den;
		res->steps.disk.r2 = r2;
	}
	rc__head(res, 0, -1, RC_CASE_PARALLEL);
	if (!isfinite(num) || !isfinite(den)) {
		res->flags |= RC_FLAG_NONFINITE;
		res->kase = RC_CASE_OUTSIDE;
		return RC_OK;
	}
	if (den == 0)
		return RC_OK;
	t = num / den;
	dist2 = book_rim(o, d, c, t, p, pc);
	in = dist2 <= r2;
	res->kase = in ? RC_CASE_INSIDE : RC_CASE_OUTSIDE;
	if (need & RC_NEED_STEPS) {
		rc_disk_steps *s = &res->steps.disk;

		s->plane.t = t;
		memcpy(s->point, p, sizeof p);
		memcpy(s->pc, pc, sizeof pc);
		s->dist2 = dist2;
		s->inside = in;
	}
	if (!isfinite(t) || !isfinite(dist2)) {
		res->flags |= RC_FLAG_NONFINITE;
		return RC_OK;
	}
	if (!in)
		return RC_OK;
	fr = t >= ray->tmin && t <= ray->tmax;
	if (!fr && !(need & RC_NEED_ALL))
		return RC_OK;
	h = rc__new_hit(res);
	h->t = t;
	h->front = fr;
	if (need & (RC_NEED_POINT | RC_NEED_STEPS))
		memcpy(h->point, p, sizeof p);
	if (need & (RC_NEED_NORMAL | RC_NEED_STEPS))
		book_normal(n, h->normal);
	rc__finish_hits(res);
	return RC_OK;
}

/*
 * The textbook method's common case (3D over [0, inf), no derivation):
 * disk_textbook's formulas in the same order, the entry's checks folded
 * into one test of the results.  Finite num, den, t and |p - c|^2 and a
 * nonzero den need finite inputs (an infinite or NaN component of o, c,
 * n or d times a component of n or d, zero or not, is infinite or NaN,
 * and it reaches num, den or p) and nonzero d and n; r > 0 with a
 * finite r^2 is a valid radius.  Then the answer is disk_textbook's,
 * bit for bit.  0 when the test fails: the full path decides.
 */
static int
disk_tb(const rc_ray *ray, const rc_disk *dk, unsigned need, rc_result *res)
{
	const double *o = ray->o, *d = ray->d, *n = dk->n, *c = dk->c;
	double D, num, den, t, p[3], pc[3], dist2, r2;
	int in, fr;
	rc_hit *h;

	book_plane(o, d, dk, &D, &num, &den);
	r2 = dk->r * dk->r;
	t = num / den;
	dist2 = book_rim(o, d, c, t, p, pc);
	if (!((fabs(num) <= DBL_MAX) & (fabs(den) <= DBL_MAX) & (den != 0) &
	    (fabs(t) <= DBL_MAX) & (dist2 <= DBL_MAX) & (dk->r > 0) &
	    (r2 <= DBL_MAX)))
		return 0;
	in = dist2 <= r2;
	fr = in & (t >= 0);
	rc__head(res, fr, fr - 1, in ? RC_CASE_INSIDE : RC_CASE_OUTSIDE);
	if (!in || (!fr && !(need & RC_NEED_ALL)) ||
	    (need & ~(unsigned)RC_NEED_HIT) == 0)
		return 1;
	h = rc__new_hit(res);
	h->t = t;
	h->front = fr;
	if (need & RC_NEED_POINT)
		memcpy(h->point, p, sizeof p);
	if (need & RC_NEED_NORMAL)
		book_normal(n, h->normal);
	rc__finish_hits(res);
	return 1;
}

int
rc_ray_disk(const rc_ray *ray, const rc_disk *dk, unsigned need,
    int method, rc_result *res)
{
	double o[3], d[3];
	struct rc__in in[3] = { { NULL, 3 }, { NULL, 3 }, { NULL, 1 } };
	int st;

	if (method == RC_METHOD_TEXTBOOK && res != NULL && ray != NULL &&
	    dk != NULL && rc__plain(ray, need & RC_NEED_STEPS) &&
	    disk_tb(ray, dk, need, res))
		return RC_OK;
	if (method == RC_METHOD_STABLE && need == RC_NEED_HIT && res != NULL &&
	    ray != NULL && dk != NULL && rc__plain(ray, 0) &&
	    disk_hit_fast(ray, dk, res))
		return RC_OK;
	if (res == NULL || ray == NULL || dk == NULL)
		return rc__fail(res, RC_ENULL);
	in[0].v = dk->c;
	in[1].v = dk->n;
	in[2].v = &dk->r;
	if ((st = rc__ray_in(ray, 1, o, d, in, 3)) != RC_OK)
		return rc__fail(res, st);
	if (rc__zero3(dk->n))
		return rc__fail(res, RC_ENORMAL);
	if (!(dk->r > 0))
		return rc__fail(res, RC_ERADIUS);
	if (!rc_method_ok(RC_PRIM_DISK, method))
		return rc__fail(res, RC_EMETHOD);
	switch (method) {
	case RC_METHOD_STABLE:
		return disk_stable(ray, dk, need, res);
	case RC_METHOD_TEXTBOOK:
		return disk_textbook(o, d, dk, ray, need, res);
	default:
		return rc__fail(res, RC_EMETHOD);
	}
}
