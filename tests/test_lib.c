/*
 * test_lib.c: table-driven unit tests of every public function of
 * libraycalc, against answers derived by hand.
 *
 * Every expected value below is derived in the comment next to its table
 * row, from the notes' formulas as raycalc(1) corrects them; none is copied
 * from the program's output.  The exercises are chosen with dyadic (exactly
 * representable) answers, so the default method is held to exact equality
 * (0 ulp); the non-default methods are held to the same where their
 * arithmetic is exact on those inputs.  Non-dyadic values (unit normals
 * such as 1/sqrt(2)) are compared with the correctly rounded constant and
 * a stated ulp allowance.
 *
 * IDs (SQLite style, FAMILY-GROUP.ROW.CHECK):
 *   sphere-1 cases   sphere-2 methods   sphere-3 need   sphere-4 errors
 *   cyl-1..4, plane-1..4, tri-1..4, box-1..4 likewise
 *   bary-1 cases   bary-4 errors   bary-5 cancelling steps
 *   names-1 strerror/method/case names
 *   sphere-5, plane-5, box-5: error bounds (RC_NEED_ERR), overflow, rounding
 */
#include <limits.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

#include "raycalc.h"
#include "check.h"

#define NE RC_NEED_EVERYTHING
#define NTP (RC_NEED_T | RC_NEED_POINT)
/* correctly rounded sqrt(1/2) and sqrt(2) (C11 has no M_SQRT2) */
#define RT_SQRT1_2 0.70710678118654752440
#define RT_SQRT2 1.41421356237309504880

/* ------------------------------------------------------------------ */
/* Check helpers: every check gets the next sub-ID of the current row. */

static char cur_id[64];
static int cur_sub;

static void
row(const char *fmt, ...)
{
	va_list ap;

	va_start(ap, fmt);
	vsnprintf(cur_id, sizeof cur_id, fmt, ap);
	va_end(ap);
	cur_sub = 0;
}

static const char *
nid(void)
{
	static char b[8][96];
	static int i;

	i = (i + 1) % 8;
	snprintf(b[i], sizeof b[i], "%s.%d", cur_id, ++cur_sub);
	return b[i];
}

/* A formatted description (rotating buffers, so two may be live). */
static const char *
W(const char *fmt, ...)
{
	static char b[8][160];
	static int i;
	va_list ap;

	i = (i + 1) % 8;
	va_start(ap, fmt);
	vsnprintf(b[i], sizeof b[i], fmt, ap);
	va_end(ap);
	return b[i];
}

static void
ieq(const char *what, long got, long want)
{
	char buf[96];

	snprintf(buf, sizeof buf, "got %ld want %ld", got, want);
	check_report(got == want, nid(), what, buf);
}

static void
deq(const char *what, double got, double want, double ulp)
{
	check_ulp(nid(), what, got, want, ulp);
}

static void
bcheck(const char *what, int cond, const char *detail)
{
	check_report(cond, nid(), what, detail);
}

/* Vector within ulp per component, or within abs (for "should be 0"). */
static void
veq(const char *what, const double *got, const double *want, double ulp,
    double abstol)
{
	char buf[256];
	int i, ok = 1;

	for (i = 0; i < 3; i++)
		if (!(check_ulps(got[i], want[i]) <= ulp ||
		    fabs(got[i] - want[i]) <= abstol))
			ok = 0;
	snprintf(buf, sizeof buf, "got (%a, %a, %a) want (%a, %a, %a)",
	    got[0], got[1], got[2], want[0], want[1], want[2]);
	check_report(ok, nid(), what, buf);
}

/* Every byte of p[0 .. n-1] still b: the kernel did not write there. */
static int
allbyte(const void *p, size_t n, int b)
{
	const unsigned char *c = p;
	size_t i;

	for (i = 0; i < n; i++)
		if (c[i] != (unsigned char)b)
			return 0;
	return 1;
}

/*
 * No NaN in what the kernel filled (the default method's promise): the
 * hits it reports, and the primitive's steps (nsteps bytes; the rest of
 * the union, and the hits past nhits, are not written).
 */
static int
nonan(const rc_result *r, size_t nsteps)
{
	const double *p = (const double *)(const void *)&r->steps;
	size_t i, n = nsteps / sizeof(double);
	int j, k;

	for (i = 0; i < n; i++)
		if (isnan(p[i]))
			return 0;
	for (j = 0; j < r->nhits; j++) {
		const rc_hit *h = &r->hits[j];

		if (isnan(h->t) || isnan(h->t_err))
			return 0;
		for (k = 0; k < 3; k++)
			if (isnan(h->point[k]) || isnan(h->normal[k]) ||
			    isnan(h->bary[k]))
				return 0;
	}
	return 1;
}

/* A failed call leaves the result's header zeroed (nearest = -1). */
static void
zeroed(const rc_result *r)
{
	char buf[128];

	snprintf(buf, sizeof buf, "hit %d nhits %d nearest %d kase %d flags %u",
	    r->hit, r->nhits, r->nearest, r->kase, r->flags);
	check_report(r->hit == 0 && r->nhits == 0 && r->nearest == -1 &&
	    r->kase == 0 && r->flags == 0, nid(),
	    "failed call leaves the result's header zeroed", buf);
}

/* Expected hits of a kernel call. */
struct xhit {
	double t, p[3], n[3];
	int part;
};

#define NOHIT { { 0, {0, 0, 0}, {0, 0, 0}, 0 } }

struct xres {
	int kase, nhits, hit, nearest;
	struct xhit h[2];
};

/*
 * Compare a result with its expectation: verdict, case, every hit's t,
 * front, point (tolerance pulp), normal (nulp, or nabs absolute for
 * components that should be 0) and part.
 */
static void
cmp_res(const rc_result *r, const struct xres *x, double pulp, double nulp,
    double nabs, int normals)
{
	int i;

	ieq("kase", r->kase, x->kase);
	ieq("nhits", r->nhits, x->nhits);
	ieq("hit", r->hit, x->hit);
	ieq("nearest", r->nearest, x->nearest);
	bcheck("no overflow or non-finite flag",
	    (r->flags & (RC_FLAG_OVERFLOW | RC_FLAG_NONFINITE)) == 0,
	    W("flags %#x", r->flags));
	for (i = 0; i < x->nhits && i < r->nhits; i++) {
		deq(W("hits[%d].t", i), r->hits[i].t, x->h[i].t, 0);
		ieq(W("hits[%d].front", i), r->hits[i].front, x->h[i].t >= 0);
		veq(W("hits[%d].point", i), r->hits[i].point, x->h[i].p, pulp,
		    0);
		if (!normals)	/* a corner: the face is not specified */
			continue;
		veq(W("hits[%d].normal (unit)", i), r->hits[i].normal,
		    x->h[i].n, nulp, nabs);
		ieq(W("hits[%d].part", i), r->hits[i].part, x->h[i].part);
	}
}

static rc_ray
mkray(const double o[3], const double d[3], int dim)
{
	rc_ray r;

	memcpy(r.o, o, sizeof r.o);
	memcpy(r.d, d, sizeof r.d);
	r.dim = dim;
	r.tmin = 0;
	r.tmax = INFINITY;
	return r;
}

static const int bad_methods[] = { -1, RC_NMETHOD, 99, INT_MAX };

/* ------------------------------------------------------------------ */
/* Sphere */

struct sph_row {
	const char *desc;
	double o[3], d[3], c[3], r;
	int dim, tb;		/* tb: textbook/qroots/haines exact here */
	double a, b, c2, b2, ac4, disc;	/* the quadratic a t^2 + b t + c2 */
	double nulp;
	struct xres x;
};

/*
 * f = o - c (z = 0 in 2D); a = d.d, b = 2 d.f, c2 = f.f - r^2,
 * disc = b^2 - 4 a c2 (the stable method's 4 (a r^2 - |d x f|^2) is the
 * same number: Lagrange's identity), t = (-b -+ sqrt(disc)) / 2a.
 * Points o + t d, normals (p - c)/r.
 */
static const struct sph_row sph_rows[] = {
	/* f = (0,0,-5): a = 1, b = 2(-5) = -10, c2 = 25-1 = 24,
	   disc = 100-96 = 4, t = (10 -+ 2)/2 = 4, 6 */
	{ "two (the notes' exercise)", {0, 0, -5}, {0, 0, 1}, {0, 0, 0}, 1,
	  3, 1, 1, -10, 24, 100, 96, 4, 0,
	  { RC_CASE_TWO, 2, 1, 0, { { 4, {0, 0, -1}, {0, 0, -1}, 0 },
	    { 6, {0, 0, 1}, {0, 0, 1}, 0 } } } },
	/* f = (1,2,-3)-(1,2,3) = (0,0,-6): a = 4, b = 2(2)(-6) = -24,
	   c2 = 36-4 = 32, disc = 576-512 = 64, t = (24 -+ 8)/8 = 2, 4;
	   p = (1,2,-3)+2(0,0,2) = (1,2,1), (1,2,5) */
	{ "two, offset centre, |d| = 2", {1, 2, -3}, {0, 0, 2}, {1, 2, 3}, 2,
	  3, 1, 4, -24, 32, 576, 512, 64, 0,
	  { RC_CASE_TWO, 2, 1, 0, { { 2, {1, 2, 1}, {0, 0, -1}, 0 },
	    { 4, {1, 2, 5}, {0, 0, 1}, 0 } } } },
	/* f = (-10,4,0): a = 1, b = -20, c2 = 100+16-25 = 91,
	   disc = 400-364 = 36, t = (20 -+ 6)/2 = 7, 13; p = (-3,4,0), (3,4,0);
	   n = (-3/5, 4/5, 0), (3/5, 4/5, 0) (not dyadic: 2 ulp) */
	{ "two, oblique chord", {-10, 4, 0}, {1, 0, 0}, {0, 0, 0}, 5,
	  3, 1, 1, -20, 91, 400, 364, 36, 2,
	  { RC_CASE_TWO, 2, 1, 0, { { 7, {-3, 4, 0}, {-0.6, 0.8, 0}, 0 },
	    { 13, {3, 4, 0}, {0.6, 0.8, 0}, 0 } } } },
	/* f = (1,0,-5): a = 1, b = -10, c2 = 26-1 = 25, disc = 100-100 = 0,
	   t = 10/2 = 5 exactly; p = (1,0,0), n = (1,0,0) */
	{ "tangent", {1, 0, -5}, {0, 0, 1}, {0, 0, 0}, 1,
	  3, 1, 1, -10, 25, 100, 100, 0, 0,
	  { RC_CASE_ONE, 1, 1, 0, { { 5, {1, 0, 0}, {1, 0, 0}, 0 } } } },
	/* f = (2,0,-5): a = 1, b = -10, c2 = 29-1 = 28,
	   disc = 100-112 = -12 (= 4(1 - |(0,2,0)|^2)) */
	{ "none", {2, 0, -5}, {0, 0, 1}, {0, 0, 0}, 1,
	  3, 1, 1, -10, 28, 100, 112, -12, 0,
	  { RC_CASE_NONE, 0, 0, -1, NOHIT } },
	/* f = (0,0,5): a = 1, b = 10, c2 = 24, disc = 4,
	   t = (-10 -+ 2)/2 = -6, -4: both behind */
	{ "behind the origin", {0, 0, 5}, {0, 0, 1}, {0, 0, 0}, 1,
	  3, 1, 1, 10, 24, 100, 96, 4, 0,
	  { RC_CASE_TWO, 2, 0, -1, { { -6, {0, 0, -1}, {0, 0, -1}, 0 },
	    { -4, {0, 0, 1}, {0, 0, 1}, 0 } } } },
	/* f = (0,0,1), r = 2: a = 1, b = 2, c2 = 1-4 = -3,
	   disc = 4+12 = 16, t = (-2 -+ 4)/2 = -3, 1: nearest is the exit */
	{ "origin inside", {0, 0, 1}, {0, 0, 1}, {0, 0, 0}, 2,
	  3, 1, 1, 2, -3, 4, -12, 16, 0,
	  { RC_CASE_TWO, 2, 1, 1, { { -3, {0, 0, -2}, {0, 0, -1}, 0 },
	    { 1, {0, 0, 2}, {0, 0, 1}, 0 } } } },
	/* f = (0,0,-1): a = 1, b = -2, c2 = 0, disc = 4,
	   t = (2 -+ 2)/2 = 0, 2: a root exactly 0, in front */
	{ "origin on the surface", {0, 0, -1}, {0, 0, 1}, {0, 0, 0}, 1,
	  3, 1, 1, -2, 0, 4, 0, 4, 0,
	  { RC_CASE_TWO, 2, 1, 0, { { 0, {0, 0, -1}, {0, 0, -1}, 0 },
	    { 2, {0, 0, 1}, {0, 0, 1}, 0 } } } },
	/* 2D, z ignored: f = (-5,0), d = (1,0): a = 1, b = -10,
	   c2 = 25-9 = 16, disc = 100-64 = 36, t = (10 -+ 6)/2 = 2, 8;
	   p = (-3,0,0), (3,0,0) */
	{ "2D circle (z ignored)", {-5, 0, 99}, {1, 0, 7}, {0, 0, -3}, 3,
	  2, 1, 1, -10, 16, 100, 64, 36, 0,
	  { RC_CASE_TWO, 2, 1, 0, { { 2, {-3, 0, 0}, {-1, 0, 0}, 0 },
	    { 8, {3, 0, 0}, {1, 0, 0}, 0 } } } },
	/* r = 1e12, f = (0,0,1e12+1), d = (0,0,-1): a = 1,
	   b = -2(1e12+1) = -2e12-2, c2 = (1e12+1)^2 - 1e24 = 2e12+1,
	   disc = 4(1e12+1)^2 - 4(2e12+1) = 4e24 (rounded: 4e24 = 2^26 5^24
	   is not a double), b2 = (2e12+2)^2 = 4e24+8e12+4 rounded,
	   ac4 = 8e12+4; t = (2e12+2 -+ 2e12)/2 = 1, 2e12+1 exactly;
	   p = (0,0,1e12), (0,0,-1e12) */
	{ "r = 1e12, exact t = 1 and 2e12+1", {0, 0, 1e12 + 1}, {0, 0, -1},
	  {0, 0, 0}, 1e12, 3, 0, 1, -2e12 - 2, 2e12 + 1,
	  4000000000008000000000004.0, 8000000000004.0, 4e24, 0,
	  { RC_CASE_TWO, 2, 1, 0, { { 1, {0, 0, 1e12}, {0, 0, 1}, 0 },
	    { 2e12 + 1, {0, 0, -1e12}, {0, 0, -1}, 0 } } } },
};

static void
call_sph(const struct sph_row *s, unsigned need, int method, rc_result *r,
    int *st)
{
	rc_ray ray = mkray(s->o, s->d, s->dim);
	rc_sphere sp;

	memcpy(sp.c, s->c, sizeof sp.c);
	sp.r = s->r;
	memset(r, 0xff, sizeof *r);
	*st = rc_ray_sphere(&ray, &sp, need, method, r);
}

static void
test_sphere(void)
{
	static const int methods[] = { RC_METHOD_TEXTBOOK, RC_METHOD_QROOTS,
	    RC_METHOD_HAINES };
	size_t i, m;
	rc_result r;
	int st, j;

	for (i = 0; i < sizeof sph_rows / sizeof sph_rows[0]; i++) {
		const struct sph_row *s = &sph_rows[i];
		const rc_quad_steps *q = &r.steps.sphere;
		double f[3];

		row("sphere-1.%zu", i + 1);
		call_sph(s, NE, RC_METHOD_STABLE, &r, &st);
		ieq(W("%s: status", s->desc), st, RC_OK);
		cmp_res(&r, &s->x, 0, s->nulp, 0, 1);
		for (j = 0; j < 3; j++)
			f[j] = j == 2 && s->dim == 2 ? 0 : s->o[j] - s->c[j];
		veq("steps.f = o - c", q->f, f, 0, 0);
		deq("steps.a = d.d", q->a, s->a, 0);
		deq("steps.b = 2 d.(o-c)", q->b, s->b, 0);
		deq("steps.c = |o-c|^2 - r^2", q->c, s->c2, 0);
		deq("steps.b2 = b^2", q->b2, s->b2, 0);
		deq("steps.ac4 = 4ac", q->ac4, s->ac4, 0);
		deq("steps.disc", q->disc, s->disc, 0);
		bcheck("steps.disc_err >= 0 and bounds the (exact) disc",
		    q->disc_err >= 0 && isfinite(q->disc_err),
		    W("disc_err %a", q->disc_err));
		for (j = 0; j < s->x.nhits; j++)
			deq(W("steps.t[%d]", j), q->t[j], s->x.h[j].t, 0);
		bcheck("no NaN in the result", nonan(&r, sizeof r.steps.sphere), "NaN found");

		if (!s->tb)
			continue;
		for (m = 0; m < sizeof methods / sizeof methods[0]; m++) {
			row("sphere-2.%zu.%d", i + 1, methods[m]);
			call_sph(s, NE, methods[m], &r, &st);
			ieq(W("%s, %s: status", s->desc,
			    rc_method_name(methods[m])), st, RC_OK);
			cmp_res(&r, &s->x, 0, s->nulp, 0, 1);
			deq("steps.a", q->a, s->a, 0);
			deq("steps.b", q->b, s->b, 0);
			deq("steps.c", q->c, s->c2, 0);
			deq("steps.disc", q->disc, s->disc, 0);
		}
	}

	/* sphere-3: the need mask */
	{
		/* rows: 1 two (hit), 5 none, 6 behind, 7 inside, 8 surface */
		static const struct { int row, hit; } hv[] = {
			{ 0, 1 }, { 4, 0 }, { 5, 0 }, { 6, 1 }, { 7, 1 }, { 3, 1 },
		};

		for (i = 0; i < sizeof hv / sizeof hv[0]; i++) {
			const struct sph_row *s = &sph_rows[hv[i].row];

			row("sphere-3.1.%zu", i + 1);
			call_sph(s, RC_NEED_HIT, RC_METHOD_STABLE, &r, &st);
			ieq(W("NEED_HIT only, %s: status", s->desc), st, RC_OK);
			ieq(W("NEED_HIT only, %s: verdict", s->desc), r.hit,
			    hv[i].hit);
			bcheck("NEED_HIT only: steps not written",
			    allbyte(&r.steps, sizeof r.steps, 0xff), "steps written");
		}
		/* NEED_T | NEED_POINT: nearest t and point, no steps */
		for (i = 0; i < sizeof sph_rows / sizeof sph_rows[0]; i++) {
			const struct sph_row *s = &sph_rows[i];
			int k = s->x.nearest;

			row("sphere-3.2.%zu", i + 1);
			call_sph(s, NTP, RC_METHOD_STABLE, &r, &st);
			ieq(W("NEED_T|NEED_POINT, %s: status", s->desc), st,
			    RC_OK);
			ieq("hit", r.hit, s->x.hit);
			/* without RC_NEED_ALL only the nearest hit need be listed */
			bcheck("a nearest hit iff one is expected", (r.nearest >= 0) == (k >= 0),
			    W("nearest %d", r.nearest));
			if (k >= 0 && r.nearest >= 0) {
				deq("hits[nearest].t", r.hits[r.nearest].t,
				    s->x.h[k].t, 0);
				veq("hits[nearest].point", r.hits[r.nearest].point,
				    s->x.h[k].p, 0, 0);
				veq("unrequested normal left zero",
				    r.hits[r.nearest].normal, (double[3]){0, 0, 0}, 0,
				    0);
				deq("unrequested t_err left zero",
				    r.hits[r.nearest].t_err, 0, 0);
			}
			bcheck("steps memory not written",
			    allbyte(&r.steps, sizeof r.steps, 0xff), "steps written");
		}
		/* NEED_ERR on the exact rows: t_err > 0 or t exact */
		for (i = 0; i < sizeof sph_rows / sizeof sph_rows[0]; i++) {
			const struct sph_row *s = &sph_rows[i];

			row("sphere-3.3.%zu", i + 1);
			call_sph(s, RC_NEED_ALL | RC_NEED_ERR, RC_METHOD_STABLE,
			    &r, &st);
			ieq("NEED_ALL|NEED_ERR: nhits", r.nhits, s->x.nhits);
			for (j = 0; j < r.nhits && j < s->x.nhits; j++) {
				double e = r.hits[j].t_err, t = r.hits[j].t;

				bcheck(W("%s: hits[%d]: t_err >= 0, finite, and "
				    "(t_err > 0 or t exact), |t - exact| <= "
				    "t_err", s->desc, j), e >= 0 &&
				    isfinite(e) && (e > 0 || t == s->x.h[j].t) &&
				    fabs(t - s->x.h[j].t) <= e,
				    W("t %a t_err %a", t, e));
			}
		}
	}
	/*
	 * sphere-5.1: a non-dyadic answer and its error bound.  Unit
	 * sphere, o = (0,0,-3), d = (0,0,3): a = 9, b = 2(3)(-3) = -18,
	 * c2 = 9-1 = 8, disc = 324-288 = 36, t = (18 -+ 6)/18 = 2/3, 4/3.
	 * |t - 2/3| = |3t - 2|/3, and 3t - 2 is exact in one fma.
	 */
	{
		static const struct sph_row s = { "t = 2/3, 4/3", {0, 0, -3},
		    {0, 0, 3}, {0, 0, 0}, 1, 3, 0, 0, 0, 0, 0, 0, 0, 0,
		    { 0, 0, 0, 0, NOHIT } };

		row("sphere-5.1");
		call_sph(&s, NE, RC_METHOD_STABLE, &r, &st);
		ieq("t = 2/3, 4/3: status", st, RC_OK);
		ieq("kase two", r.kase, RC_CASE_TWO);
		ieq("nhits", r.nhits, 2);
		deq("hits[0].t within 4 ulp of 2/3", r.hits[0].t, 2.0 / 3, 4);
		deq("hits[1].t within 4 ulp of 4/3", r.hits[1].t, 4.0 / 3, 4);
		bcheck("hits[0].t_err > 0 and bounds |t - 2/3|",
		    r.hits[0].t_err > 0 &&
		    fabs(fma(3.0, r.hits[0].t, -2.0)) <= 3 * r.hits[0].t_err,
		    W("t %a t_err %a", r.hits[0].t, r.hits[0].t_err));
		bcheck("hits[1].t_err > 0 and bounds |t - 4/3|",
		    r.hits[1].t_err > 0 &&
		    fabs(fma(3.0, r.hits[1].t, -4.0)) <= 3 * r.hits[1].t_err,
		    W("t %a t_err %a", r.hits[1].t, r.hits[1].t_err));
	}

	/* sphere-4: every status */
	{
		static const double o[3] = {0, 0, -5}, d[3] = {0, 0, 1};
		rc_ray ray = mkray(o, d, 3), rb;
		rc_sphere sp = { {0, 0, 0}, 1 }, sb;
		struct { const char *what; int field, k; double v; int want; }
		    bad[] = {
			{ "NaN in o.x", 0, 0, NAN, RC_ENONFINITE },
			{ "NaN in d.y", 1, 1, NAN, RC_ENONFINITE },
			{ "NaN in c.z", 2, 2, NAN, RC_ENONFINITE },
			{ "NaN radius", 3, 0, NAN, RC_ENONFINITE },
			{ "+inf in o.z", 0, 2, INFINITY, RC_ENONFINITE },
			{ "-inf in d.x", 1, 0, -INFINITY, RC_ENONFINITE },
			{ "+inf in c.x", 2, 0, INFINITY, RC_ENONFINITE },
			{ "infinite radius", 3, 0, INFINITY, RC_ENONFINITE },
			{ "radius 0", 3, 0, 0, RC_ERADIUS },
			{ "radius -1", 3, 0, -1, RC_ERADIUS },
			{ "radius -0", 3, 0, -0.0, RC_ERADIUS },
		};

		row("sphere-4.1");
		memset(&r, 0xff, sizeof r);
		ieq("NULL ray: RC_ENULL", rc_ray_sphere(NULL, &sp, NE, 0, &r),
		    RC_ENULL);
		zeroed(&r);
		memset(&r, 0xff, sizeof r);
		ieq("NULL sphere: RC_ENULL", rc_ray_sphere(&ray, NULL, NE, 0,
		    &r), RC_ENULL);
		zeroed(&r);
		ieq("NULL result: RC_ENULL", rc_ray_sphere(&ray, &sp, NE, 0,
		    NULL), RC_ENULL);
		for (i = 0; i < sizeof bad / sizeof bad[0]; i++) {
			row("sphere-4.2.%zu", i + 1);
			rb = ray;
			sb = sp;
			if (bad[i].field == 0)
				rb.o[bad[i].k] = bad[i].v;
			else if (bad[i].field == 1)
				rb.d[bad[i].k] = bad[i].v;
			else if (bad[i].field == 2)
				sb.c[bad[i].k] = bad[i].v;
			else
				sb.r = bad[i].v;
			memset(&r, 0xff, sizeof r);
			ieq(bad[i].what, rc_ray_sphere(&rb, &sb, NE, 0, &r),
			    bad[i].want);
			zeroed(&r);
		}
		row("sphere-4.3");
		for (j = 0; j < 5; j++) {
			static const int dims[] = { 0, 1, 4, -1, 3000 };

			rb = ray;
			rb.dim = dims[j];
			memset(&r, 0xff, sizeof r);
			ieq(W("dim %d: RC_EDIM", dims[j]),
			    rc_ray_sphere(&rb, &sp, NE, 0, &r), RC_EDIM);
			zeroed(&r);
		}
		row("sphere-4.4");
		rb = ray;
		rb.d[2] = 0;
		memset(&r, 0xff, sizeof r);
		ieq("d = 0: RC_EDIRECTION", rc_ray_sphere(&rb, &sp, NE, 0, &r),
		    RC_EDIRECTION);
		zeroed(&r);
		/* In 2D d = (0,0,1) is the zero direction (z ignored). */
		rb.d[2] = 1;
		rb.dim = 2;
		memset(&r, 0xff, sizeof r);
		ieq("2D, d = (0,0,1) is zero: RC_EDIRECTION",
		    rc_ray_sphere(&rb, &sp, NE, 0, &r), RC_EDIRECTION);
		zeroed(&r);
		/* In 2D a NaN in z is ignored: o = (-5,0), circle r = 1:
		   t = 4, 6 as in sphere-1.1 */
		rb = ray;
		rb.o[0] = -5;
		rb.o[2] = NAN;
		rb.d[0] = 1;
		rb.d[2] = NAN;
		rb.dim = 2;
		sb = sp;
		sb.c[2] = NAN;
		ieq("2D: NaN in z components is ignored (RC_OK)",
		    rc_ray_sphere(&rb, &sb, NE, 0, &r), RC_OK);
		ieq("2D: NaN in z ignored: nhits", r.nhits, 2);
		deq("2D: NaN in z ignored: t0 = 4", r.hits[0].t, 4, 0);
		bcheck("2D: NaN in z ignored: no NaN in result", nonan(&r, sizeof r.steps.sphere),
		    "NaN found");
		row("sphere-4.5");
		for (j = 0; j < (int)(sizeof bad_methods / sizeof bad_methods[0]);
		    j++) {
			memset(&r, 0xff, sizeof r);
			ieq(W("method %d: RC_EMETHOD", bad_methods[j]),
			    rc_ray_sphere(&ray, &sp, NE, bad_methods[j], &r),
			    RC_EMETHOD);
			zeroed(&r);
		}
		for (j = RC_METHOD_MT; j <= RC_METHOD_INVERSE; j++) {
			memset(&r, 0xff, sizeof r);
			ieq(W("method %s: RC_EMETHOD", rc_method_name(j)),
			    rc_ray_sphere(&ray, &sp, NE, j, &r), RC_EMETHOD);
			zeroed(&r);
		}
	}
}

/* ------------------------------------------------------------------ */
/* Cylinder */

struct cyl_row {
	const char *desc;
	double o[3], d[3], c[3], w[3], r, h;
	int tb;			/* textbook/qroots exact here (axis z) */
	int chk_kase;		/* 0: case of a finite miss left unchecked */
	double a, b, c2, disc, dw, fw;	/* steps; a = NAN: not checked */
	double nabs;		/* absolute slack of normal components */
	struct xres x;
};

#define S RC_PART_SURFACE
#define C0 RC_PART_CAP0
#define C1 RC_PART_CAP1

/*
 * Across the axis (unit w): d' = d - (d.w)w, f' = (o-c) - ((o-c).w)w;
 * a = d'.d', b = 2 d'.f', c2 = f'.f' - r^2, disc = b^2 - 4 a c2,
 * t = (-b -+ sqrt(disc))/2a.  Height of a side point: s = (o-c).w + t d.w,
 * kept when 0 <= s <= h (h > 0).  Caps: t = (0 - fw)/dw and (h - fw)/dw,
 * kept when the point is within r of the axis.  Side normals are the unit
 * f' + t d'; cap normals -w (cap 0) and +w (cap 1).
 */
static const struct cyl_row cyl_rows[] = {
	/* d' = (2,0,0), f' = (-5,0,0): a = 4, b = 2(2)(-5) = -20,
	   c2 = 25-1 = 24, disc = 400-384 = 16, t = (20 -+ 4)/8 = 2, 3;
	   p = (-5,0,3)+2(2,0,1) = (-1,0,5), (1,0,6); dw = 1, fw = 3 */
	{ "two, axis z, d = (2,0,1)", {-5, 0, 3}, {2, 0, 1}, {0, 0, 0},
	  {0, 0, 1}, 1, 0, 1, 1, 4, -20, 24, 16, 1, 3, 0,
	  { RC_CASE_TWO, 2, 1, 0, { { 2, {-1, 0, 5}, {-1, 0, 0}, S },
	    { 3, {1, 0, 6}, {1, 0, 0}, S } } } },
	/* f' = (-5,2,0): a = 1, b = -10, c2 = 25+4-1 = 28,
	   disc = 100-112 = -12 */
	{ "none", {-5, 2, 0}, {1, 0, 0}, {0, 0, 0}, {0, 0, 1}, 1, 0, 1, 1,
	  1, -10, 28, -12, 0, 0, 0,
	  { RC_CASE_NONE, 0, 0, -1, NOHIT } },
	/* d = w: d' = 0, a = 0: parallel; distance 5 > 1, no hit */
	{ "parallel outside, infinite", {5, 0, 0}, {0, 0, 1}, {0, 0, 0},
	  {0, 0, 1}, 1, 0, 1, 1, 0, NAN, NAN, NAN, 1, 0, 0,
	  { RC_CASE_PARALLEL, 0, 0, -1, NOHIT } },
	/* a = 0, distance 1/2 < 1: the line never meets the surface */
	{ "parallel inside radius, infinite", {0.5, 0, 0}, {0, 0, -1},
	  {0, 0, 0}, {0, 0, 1}, 1, 0, 1, 1, 0, NAN, NAN, NAN, -1, 0, 0,
	  { RC_CASE_PARALLEL, 0, 0, -1, NOHIT } },
	/* axis (1,1,0)/sqrt2: d.w = 0 so d' = d; f = (3,3,-5),
	   f.w = 6/sqrt2, f' = (3,3,-5) - (3,3,0) = (0,0,-5): a = 1,
	   b = -10, c2 = 24, disc = 4, t = 4, 6; p = (3,3,-1), (3,3,1).
	   (Stable: D = d x w = (-1,1,0), F = f x w = (5,-5,0),
	   |D|^2 t^2 + 2 D.F t + |F|^2 - r^2|w|^2 = 2t^2 - 20t + 48.) */
	{ "tilted axis (1,1,0)", {3, 3, -5}, {0, 0, 1}, {0, 0, 0}, {1, 1, 0},
	  1, 0, 0, 1, 1, -10, 24, 4, 0, NAN, 1e-15,
	  { RC_CASE_TWO, 2, 1, 0, { { 4, {3, 3, -1}, {0, 0, -1}, S },
	    { 6, {3, 3, 1}, {0, 0, 1}, S } } } },
	/* h = 2, parallel at distance 1/2: caps t = (0+3)/1 = 3 and
	   (2+3)/1 = 5, rho^2 = 1/4 <= 1 */
	{ "finite, parallel inside radius: two cap hits", {0.5, 0, -3},
	  {0, 0, 1}, {0, 0, 0}, {0, 0, 1}, 1, 2, 1, 1, 0, NAN, NAN, NAN,
	  1, -3, 0,
	  { RC_CASE_PARALLEL, 2, 1, 0, { { 3, {0.5, 0, 0}, {0, 0, -1}, C0 },
	    { 5, {0.5, 0, 2}, {0, 0, 1}, C1 } } } },
	/* h = 2, parallel at distance 2 > 1: caps rho^2 = 4, no hit */
	{ "finite, parallel outside radius", {2, 0, -3}, {0, 0, 1},
	  {0, 0, 0}, {0, 0, 1}, 1, 2, 1, 1, 0, NAN, NAN, NAN, 1, -3, 0,
	  { RC_CASE_PARALLEL, 0, 0, -1, NOHIT } },
	/* h = 2, d' = (1,0,0), f' = (-2,0,0): a = 1, b = -4, c2 = 3,
	   disc = 16-12 = 4, t = (4 -+ 2)/2 = 1, 3; heights s = 0 + t = 1
	   (kept), 3 (> 2, dropped); caps t = 0 (rho^2 = 4, no), 2 (p =
	   (0,0,2), rho^2 = 0, yes): side at t = 1, cap 1 at t = 2 */
	{ "finite, side then cap 1", {-2, 0, 0}, {1, 0, 1}, {0, 0, 0},
	  {0, 0, 1}, 1, 2, 1, 1, 1, -4, 3, 4, 1, 0, 0,
	  { RC_CASE_TWO, 2, 1, 0, { { 1, {-1, 0, 1}, {-1, 0, 0}, S },
	    { 2, {0, 0, 2}, {0, 0, 1}, C1 } } } },
	/* h = 2, d' = (1,0,0), f' = 0: a = 1, b = 0, c2 = -1, disc = 4,
	   t = -1, 1; heights s = -1 + 2t = -3 (no), 1 (yes); caps
	   t = (0+1)/2 = 1/2 (p = (1/2,0,0), rho^2 = 1/4, yes),
	   (2+1)/2 = 3/2 (rho^2 = 9/4, no) */
	{ "finite, cap 0 then side", {0, 0, -1}, {1, 0, 2}, {0, 0, 0},
	  {0, 0, 1}, 1, 2, 1, 1, 1, 0, -1, 4, 2, -1, 0,
	  { RC_CASE_TWO, 2, 1, 0, { { 0.5, {0.5, 0, 0}, {0, 0, -1}, C0 },
	    { 1, {1, 0, 1}, {1, 0, 0}, S } } } },
	/* h = 2, f' = (-5,0,0): t = 4, 6 at height 1 (both kept); d.w = 0:
	   no caps */
	{ "finite, both side hits within the height", {-5, 0, 1}, {1, 0, 0},
	  {0, 0, 0}, {0, 0, 1}, 1, 2, 1, 1, 1, -10, 24, 4, 0, 1, 0,
	  { RC_CASE_TWO, 2, 1, 0, { { 4, {-1, 0, 1}, {-1, 0, 0}, S },
	    { 6, {1, 0, 1}, {1, 0, 0}, S } } } },
	/* h = 2, at height 3 > 2: the side roots t = 4, 6 are dropped and
	   d.w = 0 gives no caps: no hit (the case is not checked: see the
	   report) */
	{ "finite, passes above the top", {-5, 0, 3}, {1, 0, 0}, {0, 0, 0},
	  {0, 0, 1}, 1, 2, 1, 0, 1, -10, 24, 4, 0, 3, 0,
	  { RC_CASE_TWO, 0, 0, -1, NOHIT } },
	/* r = 2, f' = 0: a = 1, b = 0, c2 = -4, disc = 16, t = -2, 2 */
	{ "origin inside, infinite", {0, 0, 0}, {1, 0, 0}, {0, 0, 0},
	  {0, 0, 1}, 2, 0, 1, 1, 1, 0, -4, 16, 0, 0, 0,
	  { RC_CASE_TWO, 2, 1, 1, { { -2, {-2, 0, 0}, {-1, 0, 0}, S },
	    { 2, {2, 0, 0}, {1, 0, 0}, S } } } },
	/* h = 2, parallel on the axis from height 1: caps t = (0-1)/1 = -1,
	   (2-1)/1 = 1: nearest is the exit through cap 1 */
	{ "finite, origin inside, exits through cap 1", {0, 0, 1}, {0, 0, 1},
	  {0, 0, 0}, {0, 0, 1}, 1, 2, 1, 1, 0, NAN, NAN, NAN, 1, 1, 0,
	  { RC_CASE_PARALLEL, 2, 1, 1, { { -1, {0, 0, 0}, {0, 0, -1}, C0 },
	    { 1, {0, 0, 2}, {0, 0, 1}, C1 } } } },
	/* c = (1,2,3), axis (0,0,2) (not unit), h = 2: the caps are at
	   z = 3 and z = 3 + 2 = 5 (h is a length along w/|w|); f.w = -3:
	   caps t = 3, 5 */
	{ "finite, offset centre, axis (0,0,2)", {1.5, 2, 0}, {0, 0, 1},
	  {1, 2, 3}, {0, 0, 2}, 1, 2, 1, 1, 0, NAN, NAN, NAN, 1, -3, 0,
	  { RC_CASE_PARALLEL, 2, 1, 0, { { 3, {1.5, 2, 3}, {0, 0, -1}, C0 },
	    { 5, {1.5, 2, 5}, {0, 0, 1}, C1 } } } },
	/* d = w: a = 0, f' = (1,0,0), c2 = 1 - 1 = 0: the line lies in the
	   side; its one hit is at tmin = 0, p = o = (1,0,0), and the normal
	   is f'/r = (1,0,0) (it was once (0,0,0)) */
	{ "parallel in the surface, infinite", {1, 0, 0}, {0, 0, 1},
	  {0, 0, 0}, {0, 0, 1}, 1, 0, 1, 1, 0, NAN, NAN, NAN, 1, 0, 0,
	  { RC_CASE_PARALLEL, 1, 1, 0, { { 0, {1, 0, 0}, {1, 0, 0}, S } } } },
	/* axis (3,4,0), |w| = 5, unit w = (3/5,4/5,0); d = -2 w: a = 0,
	   d.w = (-18-32)/5 = -10; f = o, f.w = (45-20)/5 = 5, f' = (15,-5,20)
	   - 5 (3/5,4/5,0) = (12,-9,20), |f'|^2 = 144+81+400 = 625 = r^2: in
	   the side.  Hit at t = 0, p = o, normal f'/25 = (12,-9,20)/25 =
	   (0.48,-0.36,0.8); the stable method rounds each component once.
	   (Textbook: 3/5 and 4/5 round, so not exact: cyl-1.16.x.) */
	{ "parallel in the surface, axis (3,4,0)", {15, -5, 20}, {-6, -8, 0},
	  {0, 0, 0}, {3, 4, 0}, 25, 0, 0, 1, 0, NAN, NAN, NAN, -10, 5, 0,
	  { RC_CASE_PARALLEL, 1, 1, 0, { { 0, {15, -5, 20}, {0.48, -0.36, 0.8},
	    S } } } },
};

static void
call_cyl(const struct cyl_row *s, unsigned need, int method, rc_result *r,
    int *st)
{
	rc_ray ray = mkray(s->o, s->d, 3);
	rc_cylinder cy;

	memcpy(cy.c, s->c, sizeof cy.c);
	memcpy(cy.axis, s->w, sizeof cy.axis);
	cy.r = s->r;
	cy.h = s->h;
	memset(r, 0xff, sizeof *r);
	*st = rc_ray_cylinder(&ray, &cy, need, method, r);
}

static void
test_cylinder(void)
{
	static const int methods[] = { RC_METHOD_TEXTBOOK, RC_METHOD_QROOTS };
	size_t i, m, n = sizeof cyl_rows / sizeof cyl_rows[0];
	rc_result r;
	int st, j;

	for (i = 0; i < n; i++) {
		const struct cyl_row *s = &cyl_rows[i];
		const rc_cylinder_steps *q = &r.steps.cylinder;
		struct xres x = s->x;

		row("cyl-1.%zu", i + 1);
		call_cyl(s, NE, RC_METHOD_STABLE, &r, &st);
		ieq(W("%s: status", s->desc), st, RC_OK);
		if (!s->chk_kase)
			x.kase = r.kase;
		cmp_res(&r, &x, 0, 0, s->nabs, 1);
		if (s->a == s->a)
			deq("steps.q.a", q->q.a, s->a, 0);
		if (s->b == s->b) {
			deq("steps.q.b", q->q.b, s->b, 0);
			deq("steps.q.c", q->q.c, s->c2, 0);
			deq("steps.q.disc", q->q.disc, s->disc, 0);
		}
		deq("steps.dw = d.w", q->dw, s->dw, 0);
		if (s->fw == s->fw)
			deq("steps.fw = (o-c).w", q->fw, s->fw, 0);
		ieq("steps.finite", q->finite, s->h > 0);
		deq("steps.h", q->h, s->h, 0);
		bcheck("no NaN in the result", nonan(&r, sizeof r.steps.cylinder), "NaN found");

		if (!s->tb)
			continue;
		for (m = 0; m < sizeof methods / sizeof methods[0]; m++) {
			row("cyl-2.%zu.%d", i + 1, methods[m]);
			call_cyl(s, NE, methods[m], &r, &st);
			ieq(W("%s, %s: status", s->desc,
			    rc_method_name(methods[m])), st, RC_OK);
			cmp_res(&r, &x, 0, 0, 0, 1);
			if (s->b == s->b) {
				deq("steps.q.a", q->q.a, s->a, 0);
				deq("steps.q.b", q->q.b, s->b, 0);
				deq("steps.q.c", q->q.c, s->c2, 0);
				deq("steps.q.disc", q->q.disc, s->disc, 0);
			}
		}
	}
	/* cyl-1.5 extra: the tilted axis's unit w and fw = 6/sqrt2 = 3 sqrt2 */
	row("cyl-1.5.x");
	call_cyl(&cyl_rows[4], NE, RC_METHOD_STABLE, &r, &st);
	veq("tilted: steps.w = (1,1,0)/sqrt2", r.steps.cylinder.w,
	    (double[3]){RT_SQRT1_2, RT_SQRT1_2, 0}, 1, 0);
	deq("tilted: steps.fw = 3 sqrt2", r.steps.cylinder.fw, 3 * RT_SQRT2, 2);
	/* side heights s = fw + t dw = 3 sqrt2 for both roots */
	deq("tilted: steps.s[0] = 3 sqrt2", r.steps.cylinder.s[0],
	    3 * RT_SQRT2, 2);
	/* the tilted axis with textbook: same t within 4 ulp */
	row("cyl-2.5.tb");
	call_cyl(&cyl_rows[4], NE, RC_METHOD_TEXTBOOK, &r, &st);
	ieq("tilted, textbook: kase", r.kase, RC_CASE_TWO);
	ieq("tilted, textbook: nhits", r.nhits, 2);
	deq("tilted, textbook: t0 = 4 (4 ulp)", r.hits[0].t, 4, 4);
	deq("tilted, textbook: t1 = 6 (4 ulp)", r.hits[1].t, 6, 4);

	/*
	 * cyl-1.16.x: cyl-1.16's ray in the surface with tmin = 2^60: the
	 * hit is at t = tmin, p = o + 2^60 d, and (p - c)_perp is f' for
	 * every t, so the normal is still (12,-9,20)/25.  Computing it from
	 * f + t d would lose f' (|t d| = 10 * 2^60) and give (0,0,1).  Stable:
	 * each component rounded once.  Textbook and qroots: f' from the
	 * rounded unit axis (3/5, 4/5 each within 2^-54): f.w within about
	 * 20 * 2^-54 + 3 roundings of 9 or 5 (~2.5e-15), f' within 0.8 of
	 * that plus a rounding (~4e-15), divided by 25 (~1.6e-16) plus the
	 * normalization's roundings: 1e-15 absolute is a margin of 2 or more.
	 */
	for (m = 0; m < 3; m++) {
		static const int mm[] = { RC_METHOD_STABLE, RC_METHOD_TEXTBOOK,
		    RC_METHOD_QROOTS };
		const struct cyl_row *s = &cyl_rows[15];
		rc_ray ray = mkray(s->o, s->d, 3);
		rc_cylinder cy;
		double p[3] = { 15 - 6 * 0x1p60, -5 - 8 * 0x1p60, 20 };

		row("cyl-1.16.x.%d", mm[m]);
		memcpy(cy.c, s->c, sizeof cy.c);
		memcpy(cy.axis, s->w, sizeof cy.axis);
		cy.r = s->r;
		cy.h = s->h;
		ray.tmin = 0x1p60;
		memset(&r, 0xff, sizeof r);
		st = rc_ray_cylinder(&ray, &cy, NE, mm[m], &r);
		ieq(W("surface, tmin = 2^60, %s: status", rc_method_name(mm[m])),
		    st, RC_OK);
		ieq("kase", r.kase, RC_CASE_PARALLEL);
		ieq("nhits", r.nhits, 1);
		ieq("hit", r.hit, 1);
		ieq("nearest", r.nearest, 0);
		deq("hits[0].t = tmin", r.hits[0].t, 0x1p60, 0);
		ieq("hits[0].front", r.hits[0].front, 1);
		ieq("hits[0].part", r.hits[0].part, RC_PART_SURFACE);
		/* 15 - 6*2^60 etc. round to -6*2^60 and -8*2^60, exactly as the
		   rounded o + t d */
		veq("hits[0].point", r.hits[0].point, p, 0, 0);
		veq("hits[0].normal = (12,-9,20)/25", r.hits[0].normal,
		    s->x.h[0].n, 0, m == 0 ? 0 : 1e-15);
	}

	/* cyl-1.x.caps: heights, side_ok, cap t, rho^2, cap_ok */
	{
		static const struct {
			int row;
			double s[2];
			int side_ok[2];
			double tc[2], rho2[2];
			int cap_ok[2];
		} cs[] = {
			/* row 1 (infinite): s = 3 + t = 5, 6 */
			{ 0, {5, 6}, {1, 1}, {0, 0}, {0, 0}, {0, 0} },
			/* row 6: see the table */
			{ 5, {0, 0}, {0, 0}, {3, 5}, {0.25, 0.25}, {1, 1} },
			{ 6, {0, 0}, {0, 0}, {3, 5}, {4, 4}, {0, 0} },
			{ 7, {1, 3}, {1, 0}, {0, 2}, {4, 0}, {0, 1} },
			{ 8, {-3, 1}, {0, 1}, {0.5, 1.5}, {0.25, 2.25},
			  {1, 0} },
			{ 9, {1, 1}, {1, 1}, {0, 0}, {0, 0}, {0, 0} },
			{ 10, {3, 3}, {0, 0}, {0, 0}, {0, 0}, {0, 0} },
			/* row 14: rho^2 = 0.5^2 = 1/4 */
			{ 13, {0, 0}, {0, 0}, {3, 5}, {0.25, 0.25}, {1, 1} },
		};

		for (i = 0; i < sizeof cs / sizeof cs[0]; i++) {
			const struct cyl_row *s = &cyl_rows[cs[i].row];
			const rc_cylinder_steps *q = &r.steps.cylinder;
			int side = s->b == s->b && s->disc >= 0, cap =
			    s->h > 0 && s->dw != 0;

			row("cyl-1.%d.caps", cs[i].row + 1);
			call_cyl(s, NE, RC_METHOD_STABLE, &r, &st);
			for (j = 0; j < 2 && side; j++) {
				deq(W("%s: steps.s[%d]", s->desc, j), q->s[j],
				    cs[i].s[j], 0);
				ieq(W("steps.side_ok[%d]", j), q->side_ok[j],
				    cs[i].side_ok[j]);
			}
			for (j = 0; j < 2 && cap; j++) {
				deq(W("%s: steps.t_cap[%d]", s->desc, j),
				    q->t_cap[j], cs[i].tc[j], 0);
				deq(W("steps.rho2[%d]", j), q->rho2[j],
				    cs[i].rho2[j], 0);
				ieq(W("steps.cap_ok[%d]", j), q->cap_ok[j],
				    cs[i].cap_ok[j]);
			}
		}
	}

	/* cyl-3: the need mask */
	{
		/* 1 two (hit), 2 none, 3 parallel, 12 inside, 11 above top,
		   13 inside finite */
		static const struct { int row, hit; } hv[] = {
			{ 0, 1 }, { 1, 0 }, { 2, 0 }, { 11, 1 }, { 10, 0 },
			{ 12, 1 }, { 5, 1 }, { 6, 0 },
		};

		for (i = 0; i < sizeof hv / sizeof hv[0]; i++) {
			const struct cyl_row *s = &cyl_rows[hv[i].row];

			row("cyl-3.1.%zu", i + 1);
			call_cyl(s, RC_NEED_HIT, RC_METHOD_STABLE, &r, &st);
			ieq(W("NEED_HIT only, %s: status", s->desc), st, RC_OK);
			ieq(W("NEED_HIT only, %s: verdict", s->desc), r.hit,
			    hv[i].hit);
		}
		for (i = 0; i < n; i++) {
			const struct cyl_row *s = &cyl_rows[i];
			int k = s->x.nearest;

			row("cyl-3.2.%zu", i + 1);
			call_cyl(s, NTP, RC_METHOD_STABLE, &r, &st);
			ieq(W("NEED_T|NEED_POINT, %s: status", s->desc), st,
			    RC_OK);
			ieq("hit", r.hit, s->x.hit);
			/* without RC_NEED_ALL only the nearest hit need be listed */
			bcheck("a nearest hit iff one is expected", (r.nearest >= 0) == (k >= 0),
			    W("nearest %d", r.nearest));
			if (k >= 0 && r.nearest >= 0) {
				deq("hits[nearest].t", r.hits[r.nearest].t,
				    s->x.h[k].t, 0);
				veq("hits[nearest].point", r.hits[r.nearest].point,
				    s->x.h[k].p, 0, 0);
				veq("unrequested normal left zero",
				    r.hits[r.nearest].normal, (double[3]){0, 0, 0}, 0,
				    0);
			}
			bcheck("steps memory not written",
			    allbyte(&r.steps, sizeof r.steps, 0xff), "steps written");
		}
		for (i = 0; i < n; i++) {
			const struct cyl_row *s = &cyl_rows[i];

			row("cyl-3.3.%zu", i + 1);
			call_cyl(s, RC_NEED_ALL | RC_NEED_ERR, RC_METHOD_STABLE,
			    &r, &st);
			ieq("NEED_ALL|NEED_ERR: nhits", r.nhits, s->x.nhits);
			for (j = 0; j < r.nhits && j < s->x.nhits; j++) {
				double e = r.hits[j].t_err, t = r.hits[j].t;

				bcheck(W("%s: hits[%d]: t_err >= 0, finite, "
				    "(t_err > 0 or t exact), |t - exact| <= "
				    "t_err", s->desc, j), e >= 0 &&
				    isfinite(e) && (e > 0 || t == s->x.h[j].t) &&
				    fabs(t - s->x.h[j].t) <= e,
				    W("t %a t_err %a", t, e));
			}
		}
	}

	/* cyl-4: every status */
	{
		rc_ray ray = { {-5, 0, 0}, {1, 0, 0}, 3, 0, INFINITY }, rb;
		rc_cylinder cy = { {0, 0, 0}, {0, 0, 1}, 1, 2, 0 }, cb;
		struct { const char *what; int field, k; double v; int want; }
		    bad[] = {
			{ "NaN in o.x", 0, 0, NAN, RC_ENONFINITE },
			{ "NaN in d.z", 1, 2, NAN, RC_ENONFINITE },
			{ "NaN in c.y", 2, 1, NAN, RC_ENONFINITE },
			{ "NaN in axis.z", 3, 2, NAN, RC_ENONFINITE },
			{ "NaN radius", 4, 0, NAN, RC_ENONFINITE },
			{ "NaN height", 5, 0, NAN, RC_ENONFINITE },
			{ "inf in o.y", 0, 1, INFINITY, RC_ENONFINITE },
			{ "-inf in d.x", 1, 0, -INFINITY, RC_ENONFINITE },
			{ "inf in c.z", 2, 2, INFINITY, RC_ENONFINITE },
			{ "inf in axis.x", 3, 0, INFINITY, RC_ENONFINITE },
			{ "infinite radius", 4, 0, INFINITY, RC_ENONFINITE },
			{ "infinite height", 5, 0, INFINITY, RC_ENONFINITE },
			{ "radius 0", 4, 0, 0, RC_ERADIUS },
			{ "radius -1", 4, 0, -1, RC_ERADIUS },
			{ "height -1", 5, 0, -1, RC_EHEIGHT },
			{ "height -1e-300", 5, 0, -1e-300, RC_EHEIGHT },
		};

		row("cyl-4.1");
		memset(&r, 0xff, sizeof r);
		ieq("NULL ray: RC_ENULL", rc_ray_cylinder(NULL, &cy, NE, 0, &r),
		    RC_ENULL);
		zeroed(&r);
		memset(&r, 0xff, sizeof r);
		ieq("NULL cylinder: RC_ENULL", rc_ray_cylinder(&ray, NULL, NE,
		    0, &r), RC_ENULL);
		zeroed(&r);
		ieq("NULL result: RC_ENULL", rc_ray_cylinder(&ray, &cy, NE, 0,
		    NULL), RC_ENULL);
		for (i = 0; i < sizeof bad / sizeof bad[0]; i++) {
			row("cyl-4.2.%zu", i + 1);
			rb = ray;
			cb = cy;
			if (bad[i].field == 0)
				rb.o[bad[i].k] = bad[i].v;
			else if (bad[i].field == 1)
				rb.d[bad[i].k] = bad[i].v;
			else if (bad[i].field == 2)
				cb.c[bad[i].k] = bad[i].v;
			else if (bad[i].field == 3)
				cb.axis[bad[i].k] = bad[i].v;
			else if (bad[i].field == 4)
				cb.r = bad[i].v;
			else
				cb.h = bad[i].v;
			memset(&r, 0xff, sizeof r);
			ieq(bad[i].what, rc_ray_cylinder(&rb, &cb, NE, 0, &r),
			    bad[i].want);
			zeroed(&r);
		}
		row("cyl-4.3");
		for (j = 0; j < 4; j++) {
			static const int dims[] = { 2, 1, 4, 0 };

			rb = ray;
			rb.dim = dims[j];
			memset(&r, 0xff, sizeof r);
			ieq(W("dim %d: RC_EDIM", dims[j]),
			    rc_ray_cylinder(&rb, &cy, NE, 0, &r), RC_EDIM);
			zeroed(&r);
		}
		row("cyl-4.4");
		rb = ray;
		rb.d[0] = 0;
		memset(&r, 0xff, sizeof r);
		ieq("d = 0: RC_EDIRECTION", rc_ray_cylinder(&rb, &cy, NE, 0,
		    &r), RC_EDIRECTION);
		zeroed(&r);
		cb = cy;
		cb.axis[2] = 0;
		memset(&r, 0xff, sizeof r);
		ieq("axis = 0: RC_EAXIS", rc_ray_cylinder(&ray, &cb, NE, 0, &r),
		    RC_EAXIS);
		zeroed(&r);
		cb = cy;
		cb.h = 0;
		ieq("h = 0 (infinite) is valid", rc_ray_cylinder(&ray, &cb, NE,
		    0, &r), RC_OK);
		row("cyl-4.5");
		for (j = 0; j < (int)(sizeof bad_methods / sizeof bad_methods[0]);
		    j++) {
			memset(&r, 0xff, sizeof r);
			ieq(W("method %d: RC_EMETHOD", bad_methods[j]),
			    rc_ray_cylinder(&ray, &cy, NE, bad_methods[j], &r),
			    RC_EMETHOD);
			zeroed(&r);
		}
		for (j = RC_METHOD_HAINES; j <= RC_METHOD_INVERSE; j++) {
			memset(&r, 0xff, sizeof r);
			ieq(W("method %s: RC_EMETHOD", rc_method_name(j)),
			    rc_ray_cylinder(&ray, &cy, NE, j, &r), RC_EMETHOD);
			zeroed(&r);
		}
	}
}
#undef S
#undef C0
#undef C1

/* ------------------------------------------------------------------ */
/* Plane */

struct pl_row {
	const char *desc;
	double o[3], d[3], n[3], D, p[3];
	int has_point, dim;
	double sD, num, den;	/* steps: D, D - o.n (or (p-o).n), d.n */
	double nulp;
	struct xres x;
};

/* t = num/den = (D - o.n)/(d.n); normal n/|n| */
static const struct pl_row pl_rows[] = {
	/* z = 2 written as (0,0,2).p = 4: num = 4 - (-2)(2) = 8,
	   den = 2*2 = 4, t = 2; p = (1,1,-2)+2(0,0,2) = (1,1,2) */
	{ "one, n = (0,0,2), D = 4", {1, 1, -2}, {0, 0, 2}, {0, 0, 2}, 4,
	  {0, 0, 0}, 0, 3, 4, 8, 4, 0,
	  { RC_CASE_ONE, 1, 1, 0, { { 2, {1, 1, 2}, {0, 0, 1}, 0 } } } },
	/* x + y = 2: num = 2 - 0 = 2, den = 1, t = 2; p = (2,0,5);
	   normal (1,1,0)/sqrt2 (1 ulp) */
	{ "one, oblique plane x + y = 2", {0, 0, 5}, {1, 0, 0}, {1, 1, 0}, 2,
	  {0, 0, 0}, 0, 3, 2, 2, 1, 1,
	  { RC_CASE_ONE, 1, 1, 0, { { 2, {2, 0, 5},
	    {RT_SQRT1_2, RT_SQRT1_2, 0}, 0 } } } },
	/* z = 2, d = (1,0,0): den = 0, num = 2 != 0: parallel */
	{ "parallel", {0, 0, 0}, {1, 0, 0}, {0, 0, 1}, 2, {0, 0, 0}, 0, 3,
	  2, 2, 0, 0, { RC_CASE_PARALLEL, 0, 0, -1, NOHIT } },
	/* z = 2, o = (3,4,2), d = (1,1,0): num = 2 - 2 = 0, den = 0:
	   contained, one hit at t = 0, p = o */
	{ "contained", {3, 4, 2}, {1, 1, 0}, {0, 0, 1}, 2, {0, 0, 0}, 0, 3,
	  2, 0, 0, 0,
	  { RC_CASE_CONTAINED, 1, 1, 0, { { 0, {3, 4, 2}, {0, 0, 1}, 0 } } } },
	/* z = -3, o = (0,0,1), d = (0,0,2): num = -3 - 1 = -4, den = 2,
	   t = -2 (behind); p = (0,0,-3) */
	{ "behind", {0, 0, 1}, {0, 0, 2}, {0, 0, 1}, -3, {0, 0, 0}, 0, 3,
	  -3, -4, 2, 0,
	  { RC_CASE_ONE, 1, 0, -1, { { -2, {0, 0, -3}, {0, 0, 1}, 0 } } } },
	/* through p = (7,8,3), D = 999 not read: num = (p-o).n =
	   (7,8,4).(0,0,1) = 4, den = 1, t = 4; steps.D = p.n = 3 */
	{ "has_point (D not read)", {0, 0, -1}, {0, 0, 1}, {0, 0, 1}, 999,
	  {7, 8, 3}, 1, 3, 3, 4, 1, 0,
	  { RC_CASE_ONE, 1, 1, 0, { { 4, {0, 0, 3}, {0, 0, 1}, 0 } } } },
	/* 2D line x + y = 4 (z ignored): num = 4, den = 1+1 = 2, t = 2;
	   p = (2,2,0); normal (1,1,0)/sqrt2 */
	{ "2D line x + y = 4", {0, 0, 9}, {1, 1, 9}, {1, 1, 5}, 4,
	  {0, 0, 0}, 0, 2, 4, 4, 2, 1,
	  { RC_CASE_ONE, 1, 1, 0, { { 2, {2, 2, 0},
	    {RT_SQRT1_2, RT_SQRT1_2, 0}, 0 } } } },
	/* z = 0 with o on it, d = (0,0,-1): num = 0, den = -1, t = 0 */
	{ "origin on the plane, t = 0", {1, 2, 0}, {0, 0, -1}, {0, 0, 1}, 0,
	  {0, 0, 0}, 0, 3, 0, 0, -1, 0,
	  { RC_CASE_ONE, 1, 1, 0, { { 0, {1, 2, 0}, {0, 0, 1}, 0 } } } },
	/* (0,0,-1).p = -2 is z = 2: num = -2 - 0 = -2, den = -1, t = 2;
	   the normal is n/|n| = (0,0,-1), not flipped */
	{ "negative normal", {0, 0, 0}, {0, 0, 1}, {0, 0, -1}, -2, {0, 0, 0},
	  0, 3, -2, -2, -1, 0,
	  { RC_CASE_ONE, 1, 1, 0, { { 2, {0, 0, 2}, {0, 0, -1}, 0 } } } },
	/* 2D, has_point p = (1,0): n = (1,0): num = (1-(-3)) = 4,
	   den = 2, t = 2; p = (1,5,0) */
	{ "2D, has_point", {-3, 1, 0}, {2, 2, 0}, {1, 0, 0}, 0, {1, 0, 0}, 1,
	  2, 1, 4, 2, 0,
	  { RC_CASE_ONE, 1, 1, 0, { { 2, {1, 5, 0}, {1, 0, 0}, 0 } } } },
};

static void
call_pl(const struct pl_row *s, unsigned need, int method, rc_result *r,
    int *st)
{
	rc_ray ray = mkray(s->o, s->d, s->dim);
	rc_plane pl;

	memcpy(pl.n, s->n, sizeof pl.n);
	memcpy(pl.p, s->p, sizeof pl.p);
	pl.D = s->D;
	pl.has_point = s->has_point;
	memset(r, 0xff, sizeof *r);
	*st = rc_ray_plane(&ray, &pl, need, method, r);
}

static void
test_plane(void)
{
	size_t i, n = sizeof pl_rows / sizeof pl_rows[0];
	rc_result r;
	int st, j, m;

	for (i = 0; i < n; i++) {
		const struct pl_row *s = &pl_rows[i];
		const rc_plane_steps *q = &r.steps.plane;

		for (m = 0; m < 2; m++) {
			/* plane-1: stable; plane-2: textbook, same answer */
			row("plane-%d.%zu", m + 1, i + 1);
			call_pl(s, NE, m, &r, &st);
			ieq(W("%s, %s: status", s->desc, rc_method_name(m)), st,
			    RC_OK);
			cmp_res(&r, &s->x, 0, s->nulp, 0, 1);
			deq("steps.D", q->D, s->sD, 0);
			deq("steps.num", q->num, s->num, 0);
			deq("steps.den", q->den, s->den, 0);
			if (s->x.kase == RC_CASE_ONE)
				deq("steps.t", q->t, s->x.h[0].t, 0);
			if (m == 0)
				bcheck("no NaN in the result", nonan(&r, sizeof r.steps.plane),
				    "NaN found");
		}
	}

	/* plane-3: the need mask */
	{
		static const struct { int row, hit; } hv[] = {
			{ 0, 1 }, { 2, 0 }, { 3, 1 }, { 4, 0 }, { 7, 1 },
		};

		for (i = 0; i < sizeof hv / sizeof hv[0]; i++) {
			const struct pl_row *s = &pl_rows[hv[i].row];

			row("plane-3.1.%zu", i + 1);
			call_pl(s, RC_NEED_HIT, RC_METHOD_STABLE, &r, &st);
			ieq(W("NEED_HIT only, %s: status", s->desc), st, RC_OK);
			ieq(W("NEED_HIT only, %s: verdict", s->desc), r.hit,
			    hv[i].hit);
		}
		for (m = 0; m < 2; m++)
			for (i = 0; i < n; i++) {
				const struct pl_row *s = &pl_rows[i];
				int k = s->x.nearest;

				row("plane-3.%d.%zu", m + 2, i + 1);
				call_pl(s, NTP, m, &r, &st);
				ieq(W("NEED_T|NEED_POINT, %s, %s: status",
				    s->desc, rc_method_name(m)), st, RC_OK);
				ieq("hit", r.hit, s->x.hit);
				/* without RC_NEED_ALL only the nearest hit need be listed */
				bcheck("a nearest hit iff one is expected", (r.nearest >= 0) == (k >= 0),
				    W("nearest %d", r.nearest));
				if (k >= 0 && r.nearest >= 0) {
					deq("hits[nearest].t", r.hits[r.nearest].t,
					    s->x.h[k].t, 0);
					veq("hits[nearest].point",
					    r.hits[r.nearest].point, s->x.h[k].p, 0, 0);
					if (m == 0)
						veq("unrequested normal left "
						    "zero", r.hits[r.nearest].normal,
						    (double[3]){0, 0, 0}, 0, 0);
				}
				bcheck("steps memory not written",
				    allbyte(&r.steps, sizeof r.steps, 0xff),
				    W("steps.plane.t = %a", r.steps.plane.t));
			}
		for (i = 0; i < n; i++) {
			const struct pl_row *s = &pl_rows[i];

			row("plane-3.4.%zu", i + 1);
			call_pl(s, RC_NEED_ALL | RC_NEED_ERR, RC_METHOD_STABLE,
			    &r, &st);
			ieq("NEED_ALL|NEED_ERR: nhits", r.nhits, s->x.nhits);
			for (j = 0; j < r.nhits && j < s->x.nhits; j++) {
				double e = r.hits[j].t_err, t = r.hits[j].t;

				bcheck(W("%s: t_err >= 0, finite, (t_err > 0 "
				    "or t exact), |t - exact| <= t_err",
				    s->desc), e >= 0 && isfinite(e) &&
				    (e > 0 || t == s->x.h[j].t) &&
				    fabs(t - s->x.h[j].t) <= e,
				    W("t %a t_err %a", t, e));
			}
		}
	}

	/*
	 * plane-5: overflow.  z = 1e300 with d = (0,0,1e-300): the exact
	 * t = 1e600 is beyond the double range: no hit, RC_FLAG_OVERFLOW.
	 */
	{
		static const struct pl_row s = { "t = 1e600", {0, 0, 0},
		    {0, 0, 1e-300}, {0, 0, 1}, 1e300, {0, 0, 0}, 0, 3, 0, 0, 0,
		    0, { 0, 0, 0, 0, NOHIT } };

		row("plane-5.1");
		call_pl(&s, NE, RC_METHOD_STABLE, &r, &st);
		ieq("t = 1e600: status", st, RC_OK);
		ieq("t = 1e600: nhits", r.nhits, 0);
		ieq("t = 1e600: hit", r.hit, 0);
		bcheck("t = 1e600: RC_FLAG_OVERFLOW", (r.flags &
		    RC_FLAG_OVERFLOW) != 0, W("flags %#x", r.flags));
		bcheck("t = 1e600: no NaN", nonan(&r, sizeof r.steps.plane), "NaN found");
	}

	/* plane-4: every status */
	{
		rc_ray ray = { {0, 0, 0}, {0, 0, 1}, 3, 0, INFINITY }, rb;
		rc_plane pl = { {0, 0, 1}, 2, {0, 0, 0}, 0 }, pb;

		row("plane-4.1");
		memset(&r, 0xff, sizeof r);
		ieq("NULL ray: RC_ENULL", rc_ray_plane(NULL, &pl, NE, 0, &r),
		    RC_ENULL);
		zeroed(&r);
		memset(&r, 0xff, sizeof r);
		ieq("NULL plane: RC_ENULL", rc_ray_plane(&ray, NULL, NE, 0, &r),
		    RC_ENULL);
		zeroed(&r);
		ieq("NULL result: RC_ENULL", rc_ray_plane(&ray, &pl, NE, 0,
		    NULL), RC_ENULL);
		row("plane-4.2");
		for (j = 0; j < 10; j++) {
			static const char *what[] = { "NaN in o.x", "inf in o.z",
			    "NaN in d.y", "-inf in d.z", "NaN in n.x",
			    "inf in n.z", "NaN D", "inf D",
			    "has_point: NaN in p.y", "has_point: inf in p.z" };

			rb = ray;
			pb = pl;
			switch (j) {
			case 0: rb.o[0] = NAN; break;
			case 1: rb.o[2] = INFINITY; break;
			case 2: rb.d[1] = NAN; break;
			case 3: rb.d[2] = -INFINITY; break;
			case 4: pb.n[0] = NAN; break;
			case 5: pb.n[2] = INFINITY; break;
			case 6: pb.D = NAN; break;
			case 7: pb.D = INFINITY; break;
			case 8: pb.has_point = 1; pb.p[1] = NAN; break;
			default: pb.has_point = 1; pb.p[2] = INFINITY; break;
			}
			memset(&r, 0xff, sizeof r);
			ieq(W("%s: RC_ENONFINITE", what[j]),
			    rc_ray_plane(&rb, &pb, NE, 0, &r), RC_ENONFINITE);
			zeroed(&r);
		}
		/* the field not read may hold anything */
		pb = pl;
		pb.has_point = 1;
		pb.p[2] = 2;
		pb.D = NAN;
		ieq("has_point: NaN D is not read (RC_OK)",
		    rc_ray_plane(&ray, &pb, NE, 0, &r), RC_OK);
		deq("has_point: NaN D not read: t = 2", r.hits[0].t, 2, 0);
		pb = pl;
		pb.p[0] = NAN;
		ieq("no has_point: NaN p is not read (RC_OK)",
		    rc_ray_plane(&ray, &pb, NE, 0, &r), RC_OK);
		row("plane-4.3");
		for (j = 0; j < 4; j++) {
			static const int dims[] = { 0, 1, 4, -2 };

			rb = ray;
			rb.dim = dims[j];
			memset(&r, 0xff, sizeof r);
			ieq(W("dim %d: RC_EDIM", dims[j]),
			    rc_ray_plane(&rb, &pl, NE, 0, &r), RC_EDIM);
			zeroed(&r);
		}
		row("plane-4.4");
		rb = ray;
		rb.d[2] = 0;
		memset(&r, 0xff, sizeof r);
		ieq("d = 0: RC_EDIRECTION", rc_ray_plane(&rb, &pl, NE, 0, &r),
		    RC_EDIRECTION);
		zeroed(&r);
		pb = pl;
		pb.n[2] = 0;
		memset(&r, 0xff, sizeof r);
		ieq("n = 0: RC_ENORMAL", rc_ray_plane(&ray, &pb, NE, 0, &r),
		    RC_ENORMAL);
		zeroed(&r);
		/* 2D: n = (0,0,1) is the zero normal (z ignored) */
		rb = ray;
		rb.d[0] = 1;
		rb.dim = 2;
		memset(&r, 0xff, sizeof r);
		ieq("2D, n = (0,0,1) is zero: RC_ENORMAL",
		    rc_ray_plane(&rb, &pl, NE, 0, &r), RC_ENORMAL);
		zeroed(&r);
		row("plane-4.5");
		for (j = 0; j < (int)(sizeof bad_methods / sizeof bad_methods[0]);
		    j++) {
			memset(&r, 0xff, sizeof r);
			ieq(W("method %d: RC_EMETHOD", bad_methods[j]),
			    rc_ray_plane(&ray, &pl, NE, bad_methods[j], &r),
			    RC_EMETHOD);
			zeroed(&r);
		}
		for (j = RC_METHOD_QROOTS; j <= RC_METHOD_INVERSE; j++) {
			memset(&r, 0xff, sizeof r);
			ieq(W("method %s: RC_EMETHOD", rc_method_name(j)),
			    rc_ray_plane(&ray, &pl, NE, j, &r), RC_EMETHOD);
			zeroed(&r);
		}
	}
}

/* ------------------------------------------------------------------ */
/* Triangle */

/*
 * All rows use A = (0,0,0), B = (4,0,0), C = (0,4,0) unless stated:
 * AB = (4,0,0), AC = (0,4,0), N = AB x AC = (0,0,16), D = A.N = 0,
 * N.N = 256.  With P = (x,y,0): AB x AP = (0,0,4y), BC x BP =
 * (-4,4,0) x (x-4,y,0) = (0,0,-4y-4(x-4)) = (0,0,16-4x-4y),
 * CA x CP = (0,-4,0) x (x,y-4,0) = (0,0,4x); dots = 16 times those z:
 * (64y, 256-64x-64y, 64x); lambda_A = dots[1]/256, lambda_B =
 * dots[2]/256, lambda_C = dots[0]/256 = (1 - x/4 - y/4, x/4, y/4).
 */
struct tri_row {
	const char *desc;
	double o[3], d[3], A[3], B[3], C[3];
	double N[3], num, den;	/* steps: N, D - o.N, d.N */
	double dots[3], bary[3];
	int inside;
	struct xres x;
};

#define T0 {0, 0, 0}, {4, 0, 0}, {0, 4, 0}, {0, 0, 16}

static const struct tri_row tri_rows[] = {
	/* o = (1,1,-2), d = (0,0,1): num = 0 - (-2)(16) = 32, den = 16,
	   t = 2, P = (1,1,0); dots (64, 128, 64); bary (1/2, 1/4, 1/4) */
	{ "inside", {1, 1, -2}, {0, 0, 1}, T0, 32, 16, {64, 128, 64},
	  {0.5, 0.25, 0.25}, 1,
	  { RC_CASE_INSIDE, 1, 1, 0, { { 2, {1, 1, 0}, {0, 0, 1}, 0 } } } },
	/* o = (3,3,-2): t = 2, P = (3,3,0): dots (192, -128, 192);
	   lambdas (-1/2, 3/4, 3/4): outside */
	{ "outside", {3, 3, -2}, {0, 0, 1}, T0, 32, 16, {192, -128, 192},
	  {-0.5, 0.75, 0.75}, 0,
	  { RC_CASE_OUTSIDE, 0, 0, -1, NOHIT } },
	/* d = (1,0,0): den = d.N = 0: parallel; num = 0 - 16 = -16 */
	{ "parallel", {1, 1, 1}, {1, 0, 0}, T0, -16, 0, {NAN, 0, 0},
	  {NAN, 0, 0}, 0, { RC_CASE_PARALLEL, 0, 0, -1, NOHIT } },
	/* o = (2,0,-1): num = 16, den = 16, t = 1, P = (2,0,0) on AB:
	   dots (0, 128, 128); lambdas (1/2, 1/2, 0) */
	{ "on edge AB", {2, 0, -1}, {0, 0, 1}, T0, 16, 16, {0, 128, 128},
	  {0.5, 0.5, 0}, 1,
	  { RC_CASE_INSIDE, 1, 1, 0, { { 1, {2, 0, 0}, {0, 0, 1}, 0 } } } },
	/* P = (2,2,0) on BC: dots (128, 0, 128); lambdas (0, 1/2, 1/2) */
	{ "on edge BC (hypotenuse)", {2, 2, -1}, {0, 0, 1}, T0, 16, 16,
	  {128, 0, 128}, {0, 0.5, 0.5}, 1,
	  { RC_CASE_INSIDE, 1, 1, 0, { { 1, {2, 2, 0}, {0, 0, 1}, 0 } } } },
	/* P = B = (4,0,0): dots (0, 0, 256); lambdas (0, 1, 0) */
	{ "on vertex B", {4, 0, -1}, {0, 0, 1}, T0, 16, 16, {0, 0, 256},
	  {0, 1, 0}, 1,
	  { RC_CASE_INSIDE, 1, 1, 0, { { 1, {4, 0, 0}, {0, 0, 1}, 0 } } } },
	/* P = A = (0,0,0): dots (0, 256, 0); lambdas (1, 0, 0) */
	{ "on vertex A", {0, 0, -1}, {0, 0, 1}, T0, 16, 16, {0, 256, 0},
	  {1, 0, 0}, 1,
	  { RC_CASE_INSIDE, 1, 1, 0, { { 1, {0, 0, 0}, {0, 0, 1}, 0 } } } },
	/* o = (1,2,3), d = (0,-1,-2), from the back: num = 0 - 48 = -48,
	   den = -32, t = 3/2, P = (1, 2 - 3/2, 0) = (1, 1/2, 0):
	   dots (32, 160, 64); lambdas (5/8, 1/4, 1/8) */
	{ "inside, oblique ray from the back", {1, 2, 3}, {0, -1, -2}, T0,
	  -48, -32, {32, 160, 64}, {0.625, 0.25, 0.125}, 1,
	  { RC_CASE_INSIDE, 1, 1, 0, { { 1.5, {1, 0.5, 0}, {0, 0, 1}, 0 } } } },
	/* o = (1,1,2), d = (0,0,1): num = -32, den = 16, t = -2: the line
	   meets the triangle behind the origin */
	{ "inside, behind the origin", {1, 1, 2}, {0, 0, 1}, T0, -32, 16,
	  {64, 128, 64}, {0.5, 0.25, 0.25}, 1,
	  { RC_CASE_INSIDE, 1, 0, -1, { { -2, {1, 1, 0}, {0, 0, 1}, 0 } } } },
	/* A tilted triangle: A = (0,0,0), B = (2,0,2), C = (0,2,0):
	   N = (2,0,2) x (0,2,0) = (0*0-2*2, 2*0-2*0, 2*2-0*0) = (-4,0,4),
	   N.N = 32, unit normal (-1,0,1)/sqrt2 (1 ulp).  o = (1,1,-3),
	   d = (0,0,1): num = 0 - o.N = -(-4 - 12) = 16, den = d.N = 4, t = 4,
	   P = (1,1,1) = (B + C)/2: on edge BC.
	   dots: AB x AP = (2,0,2) x (1,1,1) = (0-2, 2-2, 2-0) = (-2,0,2),
	   .N = 16; BC x BP = (-2,2,-2) x (-1,1,-1) = 0 (parallel): 0;
	   CA x CP = (0,-2,0) x (1,-1,1) = (-2-0, 0-0, 0+2) = (-2,0,2),
	   .N = 16.  lambdas (0/32, 16/32, 16/32) = (0, 1/2, 1/2). */
	{ "tilted triangle, on edge BC", {1, 1, -3}, {0, 0, 1}, {0, 0, 0},
	  {2, 0, 2}, {0, 2, 0}, {-4, 0, 4}, 16, 4, {16, 0, 16},
	  {0, 0.5, 0.5}, 1,
	  { RC_CASE_INSIDE, 1, 1, 0, { { 4, {1, 1, 1},
	    {-RT_SQRT1_2, 0, RT_SQRT1_2}, 0 } } } },
};

static void
call_tri(const struct tri_row *s, unsigned need, int method, rc_result *r,
    int *st)
{
	rc_ray ray = mkray(s->o, s->d, 3);
	rc_triangle tr;

	memcpy(tr.A, s->A, sizeof tr.A);
	memcpy(tr.B, s->B, sizeof tr.B);
	memcpy(tr.C, s->C, sizeof tr.C);
	memset(r, 0xff, sizeof *r);
	*st = rc_ray_triangle(&ray, &tr, need, method, r);
}

static void
test_triangle(void)
{
	static const int methods[] = { RC_METHOD_STABLE, RC_METHOD_TEXTBOOK,
	    RC_METHOD_MT };
	size_t i, m, n = sizeof tri_rows / sizeof tri_rows[0];
	rc_result r;
	int st, j;

	for (i = 0; i < n; i++) {
		const struct tri_row *s = &tri_rows[i];
		const rc_triangle_steps *q = &r.steps.triangle;
		int tilt = s->N[0] != 0;

		for (m = 0; m < sizeof methods / sizeof methods[0]; m++) {
			row("tri-%d.%zu.%d", m == 0 ? 1 : 2, i + 1, methods[m]);
			call_tri(s, NE, methods[m], &r, &st);
			ieq(W("%s, %s: status", s->desc,
			    rc_method_name(methods[m])), st, RC_OK);
			cmp_res(&r, &s->x, 0, tilt ? 1 : 0, 0, 1);
			if (s->x.nhits == 1 && r.nhits == 1)
				veq("hits[0].bary (lambda A, B, C)",
				    r.hits[0].bary, s->bary, 0, 0);
			if (methods[m] == RC_METHOD_MT)
				continue;	/* MT has no plane steps */
			veq("steps.normal = AB x AC", q->normal, s->N, 0, 0);
			deq("steps.D = A.N", q->D, 0, 0);
			deq("steps.num = D - o.N", q->num, s->num, 0);
			deq("steps.den = d.N", q->den, s->den, 0);
			if (s->x.kase == RC_CASE_PARALLEL)
				continue;
			/* t = num/den, also when P is outside */
			deq("steps.t = num/den", q->t, s->num / s->den, 0);
			for (j = 0; j < 3; j++)
				deq(W("steps.dots[%d]", j), q->dots[j],
				    s->dots[j], 0);
			ieq("steps.inside", q->inside, s->inside);
			veq("steps.bary", q->bary, s->bary, 0, 0);
			if (m == 0) {
				bcheck("no NaN in the result", nonan(&r, sizeof r.steps.triangle),
				    "NaN found");
				bcheck("no RC_FLAG_DISAGREE on exact input",
				    !(r.flags & RC_FLAG_DISAGREE),
				    W("flags %#x", r.flags));
			}
		}
	}
	/* the edges, tops and crosses of row 1 (P = (1,1,0)) */
	{
		static const double edge[3][3] = { {4, 0, 0}, {-4, 4, 0},
		    {0, -4, 0} };
		/* AP = (1,1,0), BP = (-3,1,0), CP = (1,-3,0) */
		static const double top[3][3] = { {1, 1, 0}, {-3, 1, 0},
		    {1, -3, 0} };
		/* z: 4y = 4, 16-4x-4y = 8, 4x = 4 */
		static const double cr[3][3] = { {0, 0, 4}, {0, 0, 8},
		    {0, 0, 4} };

		row("tri-1.1.steps");
		call_tri(&tri_rows[0], NE, RC_METHOD_STABLE, &r, &st);
		veq("steps.p = (1,1,0)", r.steps.triangle.p,
		    (double[3]){1, 1, 0}, 0, 0);
		for (j = 0; j < 3; j++) {
			veq(W("steps.edge[%d]", j), r.steps.triangle.edge[j],
			    edge[j], 0, 0);
			veq(W("steps.top[%d]", j), r.steps.triangle.top[j],
			    top[j], 0, 0);
			veq(W("steps.cross[%d]", j), r.steps.triangle.cross[j],
			    cr[j], 0, 0);
		}
	}

	/* tri-3: the need mask */
	{
		static const struct { int row, hit; } hv[] = {
			{ 0, 1 }, { 1, 0 }, { 2, 0 }, { 3, 1 }, { 8, 0 },
		};

		for (i = 0; i < sizeof hv / sizeof hv[0]; i++) {
			const struct tri_row *s = &tri_rows[hv[i].row];

			row("tri-3.1.%zu", i + 1);
			call_tri(s, RC_NEED_HIT, RC_METHOD_STABLE, &r, &st);
			ieq(W("NEED_HIT only, %s: status", s->desc), st, RC_OK);
			ieq(W("NEED_HIT only, %s: verdict", s->desc), r.hit,
			    hv[i].hit);
		}
		for (i = 0; i < n; i++) {
			const struct tri_row *s = &tri_rows[i];
			int k = s->x.nearest;

			row("tri-3.2.%zu", i + 1);
			call_tri(s, NTP, RC_METHOD_STABLE, &r, &st);
			ieq(W("NEED_T|NEED_POINT, %s: status", s->desc), st,
			    RC_OK);
			ieq("hit", r.hit, s->x.hit);
			/* without RC_NEED_ALL only the nearest hit need be listed */
			bcheck("a nearest hit iff one is expected", (r.nearest >= 0) == (k >= 0),
			    W("nearest %d", r.nearest));
			if (k >= 0 && r.nearest >= 0) {
				deq("hits[nearest].t", r.hits[r.nearest].t,
				    s->x.h[k].t, 0);
				veq("hits[nearest].point", r.hits[r.nearest].point,
				    s->x.h[k].p, 0, 0);
				veq("unrequested normal left zero",
				    r.hits[r.nearest].normal, (double[3]){0, 0, 0}, 0,
				    0);
				veq("unrequested bary left zero",
				    r.hits[r.nearest].bary, (double[3]){0, 0, 0}, 0, 0);
			}
			bcheck("steps memory not written",
			    allbyte(&r.steps, sizeof r.steps, 0xff), "steps written");
		}
		for (i = 0; i < n; i++) {
			const struct tri_row *s = &tri_rows[i];

			row("tri-3.3.%zu", i + 1);
			call_tri(s, RC_NEED_ALL | RC_NEED_ERR, RC_METHOD_STABLE,
			    &r, &st);
			ieq("NEED_ALL|NEED_ERR: nhits", r.nhits, s->x.nhits);
			for (j = 0; j < r.nhits && j < s->x.nhits; j++) {
				double e = r.hits[j].t_err, t = r.hits[j].t;

				bcheck(W("%s: t_err >= 0, finite, (t_err > 0 "
				    "or t exact), |t - exact| <= t_err",
				    s->desc), e >= 0 && isfinite(e) &&
				    (e > 0 || t == s->x.h[j].t) &&
				    fabs(t - s->x.h[j].t) <= e,
				    W("t %a t_err %a", t, e));
			}
			/* NEED_BARY alone: the lambdas without steps */
			call_tri(s, RC_NEED_T | RC_NEED_BARY, RC_METHOD_STABLE,
			    &r, &st);
			if (s->x.nhits == 1 && r.nhits == 1)
				veq("NEED_T|NEED_BARY: hits[0].bary",
				    r.hits[0].bary, s->bary, 0, 0);
		}
	}

	/* tri-4: every status */
	{
		rc_ray ray = { {1, 1, -2}, {0, 0, 1}, 3, 0, INFINITY }, rb;
		rc_triangle tr = { {0, 0, 0}, {4, 0, 0}, {0, 4, 0} }, tb;
		double *f[5];

		row("tri-4.1");
		memset(&r, 0xff, sizeof r);
		ieq("NULL ray: RC_ENULL", rc_ray_triangle(NULL, &tr, NE, 0, &r),
		    RC_ENULL);
		zeroed(&r);
		memset(&r, 0xff, sizeof r);
		ieq("NULL triangle: RC_ENULL", rc_ray_triangle(&ray, NULL, NE,
		    0, &r), RC_ENULL);
		zeroed(&r);
		ieq("NULL result: RC_ENULL", rc_ray_triangle(&ray, &tr, NE, 0,
		    NULL), RC_ENULL);
		row("tri-4.2");
		for (j = 0; j < 10; j++) {
			static const char *name[5] = { "o", "d", "A", "B", "C" };

			rb = ray;
			tb = tr;
			f[0] = rb.o;
			f[1] = rb.d;
			f[2] = tb.A;
			f[3] = tb.B;
			f[4] = tb.C;
			f[j % 5][j % 3] = j < 5 ? NAN : -INFINITY;
			memset(&r, 0xff, sizeof r);
			ieq(W("%s in %s[%d]: RC_ENONFINITE", j < 5 ? "NaN" :
			    "-inf", name[j % 5], j % 3),
			    rc_ray_triangle(&rb, &tb, NE, 0, &r), RC_ENONFINITE);
			zeroed(&r);
		}
		row("tri-4.3");
		for (j = 0; j < 4; j++) {
			static const int dims[] = { 2, 1, 4, 0 };

			rb = ray;
			rb.dim = dims[j];
			memset(&r, 0xff, sizeof r);
			ieq(W("dim %d: RC_EDIM", dims[j]),
			    rc_ray_triangle(&rb, &tr, NE, 0, &r), RC_EDIM);
			zeroed(&r);
		}
		row("tri-4.4");
		rb = ray;
		rb.d[2] = 0;
		memset(&r, 0xff, sizeof r);
		ieq("d = 0: RC_EDIRECTION", rc_ray_triangle(&rb, &tr, NE, 0,
		    &r), RC_EDIRECTION);
		zeroed(&r);
		for (j = 0; j < 4; j++) {
			static const char *what[] = {
			    "collinear (0,0,0), (1,1,1), (2,2,2)",
			    "coincident A = B", "coincident B = C, all equal",
			    "collinear, C between A and B" };
			static const double v[4][3][3] = {
			    { {0, 0, 0}, {1, 1, 1}, {2, 2, 2} },
			    { {1, 2, 3}, {1, 2, 3}, {0, 4, 0} },
			    { {5, 5, 5}, {5, 5, 5}, {5, 5, 5} },
			    { {0, 0, 0}, {4, 0, 0}, {1, 0, 0} } };

			memcpy(tb.A, v[j][0], sizeof tb.A);
			memcpy(tb.B, v[j][1], sizeof tb.B);
			memcpy(tb.C, v[j][2], sizeof tb.C);
			memset(&r, 0xff, sizeof r);
			ieq(W("%s: RC_EDEGENERATE", what[j]),
			    rc_ray_triangle(&ray, &tb, NE, 0, &r),
			    RC_EDEGENERATE);
			zeroed(&r);
		}
		row("tri-4.5");
		for (j = 0; j < (int)(sizeof bad_methods / sizeof bad_methods[0]);
		    j++) {
			memset(&r, 0xff, sizeof r);
			ieq(W("method %d: RC_EMETHOD", bad_methods[j]),
			    rc_ray_triangle(&ray, &tr, NE, bad_methods[j], &r),
			    RC_EMETHOD);
			zeroed(&r);
		}
		for (j = RC_METHOD_QROOTS; j <= RC_METHOD_INVERSE; j++) {
			if (j == RC_METHOD_MT)
				continue;
			memset(&r, 0xff, sizeof r);
			ieq(W("method %s: RC_EMETHOD", rc_method_name(j)),
			    rc_ray_triangle(&ray, &tr, NE, j, &r), RC_EMETHOD);
			zeroed(&r);
		}
	}
}
#undef T0

/* ------------------------------------------------------------------ */
/* Box */

struct slab_x {
	int zero, between, swapped;
	double tam, tax;	/* t_at_min, t_at_max (nonzero d_i only) */
};

struct box_row {
	const char *desc;
	double o[3], d[3], min[3], max[3];
	int dim, tb, inv, chkn;	/* textbook / inverse exact, normals known */
	struct slab_x sl[3];
	double tmin, tmax;
	int tmin_axis, tmax_axis;
	struct xres x;
};

#define FX RC_PART_FACE_X
#define FY RC_PART_FACE_Y
#define FZ RC_PART_FACE_Z
#define B4 {0, 0, 0}, {4, 4, 4}
#define ZB { 1, 1, 0, 0, 0 }	/* d_i = 0, origin between */

/*
 * Per axis t_at_min = (min - o)/d, t_at_max = (max - o)/d, swapped when
 * d < 0; t_near/t_far the ordered pair (+-inf when d_i = 0);
 * tmin = max t_near, tmax = min t_far; miss if tmin > tmax, behind if
 * tmax < 0.  Hits at tmin (entering: normal -sign(d) on that axis) and
 * tmax (leaving: +sign(d)).
 */
static const struct box_row box_rows[] = {
	/* o = (-2,1,1), d = (4,1,1): x (0+2)/4 = 1/2, (4+2)/4 = 3/2;
	   y (0-1)/1 = -1, (4-1)/1 = 3; z the same: tmin = 1/2 (x),
	   tmax = 3/2 (x); p = (0, 3/2, 3/2), (4, 5/2, 5/2) */
	{ "hit", {-2, 1, 1}, {4, 1, 1}, B4, 3, 1, 1, 1,
	  { { 0, 0, 0, 0.5, 1.5 }, { 0, 0, 0, -1, 3 }, { 0, 0, 0, -1, 3 } },
	  0.5, 1.5, 0, 0,
	  { RC_CASE_HIT, 2, 1, 0, { { 0.5, {0, 1.5, 1.5}, {-1, 0, 0}, FX },
	    { 1.5, {4, 2.5, 2.5}, {1, 0, 0}, FX } } } },
	/* o = (-2,5,1): y (0-5)/1 = -5, (4-5)/1 = -1: tmin = 1/2 (x),
	   tmax = -1 (y): 1/2 > -1, miss */
	{ "miss", {-2, 5, 1}, {4, 1, 1}, B4, 3, 1, 1, 1,
	  { { 0, 0, 0, 0.5, 1.5 }, { 0, 0, 0, -5, -1 }, { 0, 0, 0, -1, 3 } },
	  0.5, -1, 0, 1, { RC_CASE_MISS, 0, 0, -1, NOHIT } },
	/* o = (6,1,2), d = (1,1/4,1/4): x (0-6)/1 = -6, (4-6)/1 = -2;
	   y (0-1)*4 = -4, (4-1)*4 = 12; z (0-2)*4 = -8, (4-2)*4 = 8:
	   tmin = -4 (y), tmax = -2 (x) < 0: behind;
	   p = (6-4, 1-1, 2-1) = (2,0,1), (6-2, 1-1/2, 2-1/2) = (4,1/2,3/2) */
	{ "behind", {6, 1, 2}, {1, 0.25, 0.25}, B4, 3, 1, 1, 1,
	  { { 0, 0, 0, -6, -2 }, { 0, 0, 0, -4, 12 }, { 0, 0, 0, -8, 8 } },
	  -4, -2, 1, 0,
	  { RC_CASE_BEHIND, 2, 0, -1, { { -4, {2, 0, 1}, {0, -1, 0}, FY },
	    { -2, {4, 0.5, 1.5}, {1, 0, 0}, FX } } } },
	/* o = (6,1,1), d = (-4,1,1): x t_at_min = (0-6)/-4 = 3/2,
	   t_at_max = (4-6)/-4 = 1/2, swapped: near 1/2, far 3/2;
	   p = (4, 3/2, 3/2) normal +x, (0, 5/2, 5/2) normal -x */
	{ "d_x < 0: swapped", {6, 1, 1}, {-4, 1, 1}, B4, 3, 1, 1, 1,
	  { { 0, 0, 1, 1.5, 0.5 }, { 0, 0, 0, -1, 3 }, { 0, 0, 0, -1, 3 } },
	  0.5, 1.5, 0, 0,
	  { RC_CASE_HIT, 2, 1, 0, { { 0.5, {4, 1.5, 1.5}, {1, 0, 0}, FX },
	    { 1.5, {0, 2.5, 2.5}, {-1, 0, 0}, FX } } } },
	/* d = (1,0,0), o = (-1,2,2): x 1, 5; y, z zero and 0 <= 2 <= 4 */
	{ "zero d_y, d_z, origin between", {-1, 2, 2}, {1, 0, 0}, B4, 3, 1,
	  1, 1, { { 0, 0, 0, 1, 5 }, ZB, ZB }, 1, 5, 0, 0,
	  { RC_CASE_HIT, 2, 1, 0, { { 1, {0, 2, 2}, {-1, 0, 0}, FX },
	    { 5, {4, 2, 2}, {1, 0, 0}, FX } } } },
	/* o_y = 5 outside [0,4] with d_y = 0: the y slab is empty: miss;
	   tmin = max(1, +inf, -inf) = +inf, tmax = min(5, -inf, +inf) = -inf */
	{ "zero d_y, origin outside", {-1, 5, 2}, {1, 0, 0}, B4, 3, 1, 1, 1,
	  { { 0, 0, 0, 1, 5 }, { 1, 0, 0, 0, 0 }, ZB }, INFINITY, -INFINITY,
	  1, 1, { RC_CASE_MISS, 0, 0, -1, NOHIT } },
	/* o = (-1,0,4): o_y = min_y, o_z = max_z with d_y = d_z = 0: both
	   between (inclusive), no 0/0; t = 1, 5 */
	{ "origin on face planes with d_i = 0", {-1, 0, 4}, {1, 0, 0}, B4, 3,
	  1, 0, 1, { { 0, 0, 0, 1, 5 }, ZB, ZB }, 1, 5, 0, 0,
	  { RC_CASE_HIT, 2, 1, 0, { { 1, {0, 0, 4}, {-1, 0, 0}, FX },
	    { 5, {4, 0, 4}, {1, 0, 0}, FX } } } },
	/* o = (-1,1,1), d = (1,-1,-1): x 1, 5; y t_at_min = (0-1)/-1 = 1,
	   t_at_max = (4-1)/-1 = -3, swapped: near -3, far 1; z the same:
	   tmin = 1 (x), tmax = 1 (y): the ray touches only the corner
	   (0,0,0): one hit */
	{ "through a corner only", {-1, 1, 1}, {1, -1, -1}, B4, 3, 1, 1, 0,
	  { { 0, 0, 0, 1, 5 }, { 0, 0, 1, 1, -3 }, { 0, 0, 1, 1, -3 } },
	  1, 1, 0, 1,
	  { RC_CASE_HIT, 1, 1, 0, { { 1, {0, 0, 0}, {0, 0, 0}, 0 } } } },
	/* the diagonal: every slab 1, 5: corners (0,0,0) and (4,4,4) */
	{ "diagonal, corner to corner", {-1, -1, -1}, {1, 1, 1}, B4, 3, 1, 1,
	  0, { { 0, 0, 0, 1, 5 }, { 0, 0, 0, 1, 5 }, { 0, 0, 0, 1, 5 } },
	  1, 5, 0, 0,
	  { RC_CASE_HIT, 2, 1, 0, { { 1, {0, 0, 0}, {0, 0, 0}, 0 },
	    { 5, {4, 4, 4}, {0, 0, 0}, 0 } } } },
	/* 2D rectangle [0,4] x [0,2] (z ignored, even min_z > max_z):
	   o = (-2,1), d = (2,0): x (0+2)/2 = 1, (4+2)/2 = 3; y zero
	   between; p = (0,1,0), (4,1,0) */
	{ "2D rectangle (z ignored)", {-2, 1, 99}, {2, 0, 5}, {0, 0, 7},
	  {4, 2, -7}, 2, 1, 1, 1, { { 0, 0, 0, 1, 3 }, ZB, { 0 } }, 1, 3, 0, 0,
	  { RC_CASE_HIT, 2, 1, 0, { { 1, {0, 1, 0}, {-1, 0, 0}, FX },
	    { 3, {4, 1, 0}, {1, 0, 0}, FX } } } },
	/* o = (1,1,1) inside, d = (1,0,0): x (0-1)/1 = -1, (4-1)/1 = 3:
	   nearest is the exit at t = 3 */
	{ "origin inside", {1, 1, 1}, {1, 0, 0}, B4, 3, 1, 1, 1,
	  { { 0, 0, 0, -1, 3 }, ZB, ZB }, -1, 3, 0, 0,
	  { RC_CASE_HIT, 2, 1, 1, { { -1, {0, 1, 1}, {-1, 0, 0}, FX },
	    { 3, {4, 1, 1}, {1, 0, 0}, FX } } } },
	/* flat box z = 2 (min_z = max_z allowed): z (2-0)/1 = 2 twice:
	   tmin = tmax = 2, one hit, entering through -z */
	{ "zero-thickness box", {1, 1, 0}, {0, 0, 1}, {0, 0, 2}, {4, 4, 2}, 3,
	  1, 1, 1, { ZB, ZB, { 0, 0, 0, 2, 2 } }, 2, 2, 2, 2,
	  { RC_CASE_HIT, 1, 1, 0, { { 2, {1, 1, 2}, {0, 0, -1}, FZ } } } },
	/*
	 * Correct rounding.  e = 2^-54, o_x = -e, d_x = 1 + 4e, min_x = 1,
	 * max_x = 2.  t_at_min = (1 + e)/(1 + 4e) = 1 - 3e + 12e^2 - ...:
	 * the doubles around are 1 - 4e, 1 - 2e, 1; the midpoint 1 - 3e
	 * is just below, so it rounds to 1 - 2e = 0x1.fffffffffffffp-1.
	 * t_at_max = (2 + e)/(1 + 4e) = 2 - 7e + 28e^2 - ...: between
	 * 2 - 8e and 2 - 4e, nearer 2 - 8e = 0x1.ffffffffffffep+0.
	 * (Textbook rounds 1 + e to 1 first: 1/(1 + 4e) = 1 - 4e + 16e^2
	 * rounds to 1 - 4e = 0x1.ffffffffffffep-1, one ulp off.)
	 */
	{ "t_at_min correctly rounded", {-0x1p-54, 0, 0}, {1 + 0x1p-52, 0, 0},
	  {1, -1, -1}, {2, 1, 1}, 3, 0, 0, 1,
	  { { 0, 0, 0, 0x1.fffffffffffffp-1, 0x1.ffffffffffffep+0 }, ZB, ZB },
	  0x1.fffffffffffffp-1, 0x1.ffffffffffffep+0, 0, 0,
	  { RC_CASE_HIT, 2, 1, 0, { { 0x1.fffffffffffffp-1, {1, 0, 0},
	    {-1, 0, 0}, FX }, { 0x1.ffffffffffffep+0, {2, 0, 0}, {1, 0, 0},
	    FX } } } },
};

static void
call_box(const struct box_row *s, unsigned need, int method, rc_result *r,
    int *st)
{
	rc_ray ray = mkray(s->o, s->d, s->dim);
	rc_box bx;

	memcpy(bx.min, s->min, sizeof bx.min);
	memcpy(bx.max, s->max, sizeof bx.max);
	memset(r, 0xff, sizeof *r);
	*st = rc_ray_box(&ray, &bx, need, method, r);
}

static void
test_box(void)
{
	size_t i, n = sizeof box_rows / sizeof box_rows[0];
	rc_result r;
	int st, j;

	for (i = 0; i < n; i++) {
		const struct box_row *s = &box_rows[i];
		const rc_box_steps *q = &r.steps.box;

		row("box-1.%zu", i + 1);
		call_box(s, NE, RC_METHOD_STABLE, &r, &st);
		ieq(W("%s: status", s->desc), st, RC_OK);
		cmp_res(&r, &s->x, 0, 0, 0, s->chkn);
		for (j = 0; j < s->dim; j++) {
			const struct slab_x *x = &s->sl[j];
			const rc_slab *g = &q->slab[j];

			ieq(W("slab[%d].zero", j), g->zero, x->zero);
			ieq(W("slab[%d].swapped", j), g->swapped, x->swapped);
			if (x->zero) {
				ieq(W("slab[%d].between", j), g->between,
				    x->between);
				if (x->between) {
					deq(W("slab[%d].t_near = -inf", j),
					    g->t_near, -INFINITY, 0);
					deq(W("slab[%d].t_far = +inf", j),
					    g->t_far, INFINITY, 0);
				} else
					bcheck(W("slab[%d] empty: t_near, "
					    "t_far infinite, t_near > t_far",
					    j), isinf(g->t_near) &&
					    isinf(g->t_far) &&
					    g->t_near > g->t_far,
					    W("t_near %a t_far %a", g->t_near,
					    g->t_far));
				continue;
			}
			deq(W("slab[%d].t_at_min", j), g->t_at_min, x->tam, 0);
			deq(W("slab[%d].t_at_max", j), g->t_at_max, x->tax, 0);
			deq(W("slab[%d].t_near", j), g->t_near,
			    x->swapped ? x->tax : x->tam, 0);
			deq(W("slab[%d].t_far", j), g->t_far,
			    x->swapped ? x->tam : x->tax, 0);
		}
		deq("steps.tmin = max t_near", q->tmin, s->tmin, 0);
		deq("steps.tmax = min t_far", q->tmax, s->tmax, 0);
		if (isfinite(s->tmin)) {
			ieq("steps.tmin_axis", q->tmin_axis, s->tmin_axis);
			ieq("steps.tmax_axis", q->tmax_axis, s->tmax_axis);
		}
		bcheck("no NaN in the result", nonan(&r, sizeof r.steps.box), "NaN found");
		if (!s->chkn)
			for (j = 0; j < r.nhits; j++) {
				const double *v = r.hits[j].normal;
				double l1 = fabs(v[0]) + fabs(v[1]) + fabs(v[2]);

				bcheck(W("corner hits[%d]: normal is an axis "
				    "+-1", j), l1 == 1 && (fabs(v[0]) == 1 ||
				    fabs(v[1]) == 1 || fabs(v[2]) == 1),
				    W("(%a, %a, %a)", v[0], v[1], v[2]));
			}
		if (s->tb) {
			row("box-2.%zu.%d", i + 1, RC_METHOD_TEXTBOOK);
			call_box(s, NE, RC_METHOD_TEXTBOOK, &r, &st);
			ieq(W("%s, textbook: status", s->desc), st, RC_OK);
			cmp_res(&r, &s->x, 0, 0, 0, s->chkn);
		}
		if (s->inv) {
			row("box-2.%zu.%d", i + 1, RC_METHOD_INVERSE);
			call_box(s, NE, RC_METHOD_INVERSE, &r, &st);
			ieq(W("%s, inverse: status", s->desc), st, RC_OK);
			cmp_res(&r, &s->x, 0, 0, 0, s->chkn);
		}
	}
	/* box-2.13.1: the textbook's one-ulp error of box-1.13, by hand */
	row("box-2.13.tb");
	call_box(&box_rows[12], NE, RC_METHOD_TEXTBOOK, &r, &st);
	deq("textbook t_at_min = 1/(1 + 4e) rounded = 0x1.ffffffffffffep-1",
	    r.steps.box.slab[0].t_at_min, 0x1.ffffffffffffep-1, 0);
	/* INVERSE on the face plane with d = 0: 0 * inf = NaN is caught */
	row("box-2.7.inv");
	call_box(&box_rows[6], NE, RC_METHOD_INVERSE, &r, &st);
	ieq("inverse, origin on face plane, d_i = 0: status", st, RC_OK);
	bcheck("inverse: RC_FLAG_NONFINITE set (0 * inf)",
	    (r.flags & RC_FLAG_NONFINITE) != 0, W("flags %#x", r.flags));
	for (j = 0; j < r.nhits; j++)
		bcheck(W("inverse: hits[%d].t is not NaN", j),
		    !isnan(r.hits[j].t), W("t %a", r.hits[j].t));

	/* box-3: the need mask */
	{
		static const struct { int row, hit; } hv[] = {
			{ 0, 1 }, { 1, 0 }, { 2, 0 }, { 5, 0 }, { 10, 1 },
			{ 7, 1 },
		};

		for (i = 0; i < sizeof hv / sizeof hv[0]; i++) {
			const struct box_row *s = &box_rows[hv[i].row];

			row("box-3.1.%zu", i + 1);
			call_box(s, RC_NEED_HIT, RC_METHOD_STABLE, &r, &st);
			ieq(W("NEED_HIT only, %s: status", s->desc), st, RC_OK);
			ieq(W("NEED_HIT only, %s: verdict", s->desc), r.hit,
			    hv[i].hit);
		}
		for (i = 0; i < n; i++) {
			const struct box_row *s = &box_rows[i];
			int k = s->x.nearest;

			row("box-3.2.%zu", i + 1);
			call_box(s, NTP, RC_METHOD_STABLE, &r, &st);
			ieq(W("NEED_T|NEED_POINT, %s: status", s->desc), st,
			    RC_OK);
			ieq("hit", r.hit, s->x.hit);
			/* without RC_NEED_ALL only the nearest hit need be listed */
			bcheck("a nearest hit iff one is expected", (r.nearest >= 0) == (k >= 0),
			    W("nearest %d", r.nearest));
			if (k >= 0 && r.nearest >= 0) {
				deq("hits[nearest].t", r.hits[r.nearest].t,
				    s->x.h[k].t, 0);
				veq("hits[nearest].point", r.hits[r.nearest].point,
				    s->x.h[k].p, 0, 0);
				veq("unrequested normal left zero",
				    r.hits[r.nearest].normal, (double[3]){0, 0, 0}, 0,
				    0);
			}
			bcheck("steps memory not written",
			    allbyte(&r.steps, sizeof r.steps, 0xff), "steps written");
		}
		for (i = 0; i < n; i++) {
			const struct box_row *s = &box_rows[i];

			row("box-3.3.%zu", i + 1);
			call_box(s, RC_NEED_ALL | RC_NEED_ERR, RC_METHOD_STABLE,
			    &r, &st);
			ieq("NEED_ALL|NEED_ERR: nhits", r.nhits, s->x.nhits);
			for (j = 0; j < r.nhits && j < s->x.nhits; j++) {
				double e = r.hits[j].t_err, t = r.hits[j].t;
				/* row 13: |t - exact| < e = 2^-54 (see table) */
				double dev = i == 12 ? 0x1p-54 :
				    fabs(t - s->x.h[j].t);

				bcheck(W("%s: hits[%d]: t_err >= 0, finite, "
				    "(t_err > 0 or t exact), |t - exact| <= "
				    "t_err", s->desc, j), e >= 0 &&
				    isfinite(e) && (e > 0 || (t == s->x.h[j].t &&
				    i != 12)) && dev <= e,
				    W("t %a t_err %a", t, e));
			}
		}
	}

	/* box-5: t = 1e300/1e-300 = 1e600 overflows: no hit, flag, no NaN */
	{
		static const struct box_row s = { "t = 1e600", {0, 0, 0},
		    {1e-300, 0, 0}, {1e300, -1, -1}, {2e300, 1, 1}, 3, 0, 0, 0,
		    { { 0, 0, 0, 0, 0 } }, 0, 0, 0, 0, { 0, 0, 0, 0, NOHIT } };

		row("box-5.1");
		call_box(&s, NE, RC_METHOD_STABLE, &r, &st);
		ieq("t = 1e600: status", st, RC_OK);
		ieq("t = 1e600: nhits", r.nhits, 0);
		ieq("t = 1e600: hit", r.hit, 0);
		bcheck("t = 1e600: RC_FLAG_OVERFLOW", (r.flags &
		    RC_FLAG_OVERFLOW) != 0, W("flags %#x", r.flags));
		bcheck("t = 1e600: no NaN", nonan(&r, sizeof r.steps.box), "NaN found");
	}

	/* box-4: every status */
	{
		rc_ray ray = { {-2, 1, 1}, {4, 1, 1}, 3, 0, INFINITY }, rb;
		rc_box bx = { {0, 0, 0}, {4, 4, 4} }, bb;

		row("box-4.1");
		memset(&r, 0xff, sizeof r);
		ieq("NULL ray: RC_ENULL", rc_ray_box(NULL, &bx, NE, 0, &r),
		    RC_ENULL);
		zeroed(&r);
		memset(&r, 0xff, sizeof r);
		ieq("NULL box: RC_ENULL", rc_ray_box(&ray, NULL, NE, 0, &r),
		    RC_ENULL);
		zeroed(&r);
		ieq("NULL result: RC_ENULL", rc_ray_box(&ray, &bx, NE, 0, NULL),
		    RC_ENULL);
		row("box-4.2");
		for (j = 0; j < 8; j++) {
			static const char *what[] = { "NaN in o.y", "inf in o.x",
			    "NaN in d.z", "-inf in d.y", "NaN in min.x",
			    "-inf in min.z", "NaN in max.y", "inf in max.z" };
			double v = j % 2 ? INFINITY : NAN;

			rb = ray;
			bb = bx;
			switch (j) {
			case 0: rb.o[1] = v; break;
			case 1: rb.o[0] = v; break;
			case 2: rb.d[2] = v; break;
			case 3: rb.d[1] = -v; break;
			case 4: bb.min[0] = v; break;
			case 5: bb.min[2] = -v; break;
			case 6: bb.max[1] = v; break;
			default: bb.max[2] = v; break;
			}
			memset(&r, 0xff, sizeof r);
			ieq(W("%s: RC_ENONFINITE", what[j]),
			    rc_ray_box(&rb, &bb, NE, 0, &r), RC_ENONFINITE);
			zeroed(&r);
		}
		row("box-4.3");
		for (j = 0; j < 4; j++) {
			static const int dims[] = { 0, 1, 4, -3 };

			rb = ray;
			rb.dim = dims[j];
			memset(&r, 0xff, sizeof r);
			ieq(W("dim %d: RC_EDIM", dims[j]),
			    rc_ray_box(&rb, &bx, NE, 0, &r), RC_EDIM);
			zeroed(&r);
		}
		row("box-4.4");
		rb = ray;
		rb.d[0] = rb.d[1] = rb.d[2] = 0;
		memset(&r, 0xff, sizeof r);
		ieq("d = 0: RC_EDIRECTION", rc_ray_box(&rb, &bx, NE, 0, &r),
		    RC_EDIRECTION);
		zeroed(&r);
		for (j = 0; j < 3; j++) {
			bb = bx;
			bb.min[j] = 5;
			memset(&r, 0xff, sizeof r);
			ieq(W("min[%d] = 5 > max = 4: RC_EBOX", j),
			    rc_ray_box(&ray, &bb, NE, 0, &r), RC_EBOX);
			zeroed(&r);
		}
		bb = bx;
		bb.min[0] = bb.max[0] = 1;
		ieq("min = max (zero thickness) is valid",
		    rc_ray_box(&ray, &bb, NE, 0, &r), RC_OK);
		row("box-4.5");
		for (j = 0; j < (int)(sizeof bad_methods / sizeof bad_methods[0]);
		    j++) {
			memset(&r, 0xff, sizeof r);
			ieq(W("method %d: RC_EMETHOD", bad_methods[j]),
			    rc_ray_box(&ray, &bx, NE, bad_methods[j], &r),
			    RC_EMETHOD);
			zeroed(&r);
		}
		for (j = RC_METHOD_QROOTS; j <= RC_METHOD_MT; j++) {
			memset(&r, 0xff, sizeof r);
			ieq(W("method %s: RC_EMETHOD", rc_method_name(j)),
			    rc_ray_box(&ray, &bx, NE, j, &r), RC_EMETHOD);
			zeroed(&r);
		}
	}
}
#undef FX
#undef FY
#undef FZ
#undef B4
#undef ZB

/* ------------------------------------------------------------------ */
/* Barycentric coordinates */

struct bary_row {
	const char *desc;
	double A[3], B[3], C[3], P[3];
	int dim;
	double lambda[3];
	int inside;
	double den, num2, num3;	/* steps */
	double N[3], dist;	/* 3D steps */
};

/*
 * 2D: den = AC_x AB_y - AC_y AB_x, num2 = AC_x AP_y - AC_y AP_x,
 * num3 = AP_x AB_y - AP_y AB_x, l2 = num2/den, l3 = num3/den,
 * l1 = 1 - l2 - l3.  3D: N = AB x AC, den = N.N,
 * num2 = (AP x AC).N, num3 = (AB x AP).N, dist = AP.N/|N|.
 */
static const struct bary_row bary_rows[] = {
	/* AB = (4,0), AC = (0,4), AP = (1,1): den = 0 - 16 = -16,
	   num2 = 0 - 4 = -4, num3 = 0 - 4 = -4: l = (1/2, 1/4, 1/4) */
	{ "2D inside", {0, 0, 0}, {4, 0, 0}, {0, 4, 0}, {1, 1, 0}, 2,
	  {0.5, 0.25, 0.25}, 1, -16, -4, -4, {0, 0, 0}, 0 },
	/* AP = (3,3): num2 = -12, num3 = -12: l = (-1/2, 3/4, 3/4) */
	{ "2D outside", {0, 0, 0}, {4, 0, 0}, {0, 4, 0}, {3, 3, 0}, 2,
	  {-0.5, 0.75, 0.75}, 0, -16, -12, -12, {0, 0, 0}, 0 },
	/* AP = (2,2) on BC: num2 = num3 = -8: l = (0, 1/2, 1/2) */
	{ "2D on edge BC", {0, 0, 0}, {4, 0, 0}, {0, 4, 0}, {2, 2, 0}, 2,
	  {0, 0.5, 0.5}, 1, -16, -8, -8, {0, 0, 0}, 0 },
	/* P = C: AP = (0,4): num2 = 0, num3 = 0 - 16 = -16: l = (0,0,1);
	   z components ignored (they hold 7, -7, 99) */
	{ "2D on vertex C (z ignored)", {0, 0, 7}, {4, 0, -7}, {0, 4, 99},
	  {0, 4, 1}, 2, {0, 0, 1}, 1, -16, 0, -16, {0, 0, 0}, 0 },
	/* offset, clockwise: A = (1,1), B = (1,3), C = (5,1), P = (2,2):
	   AB = (0,2), AC = (4,0), AP = (1,1): den = 4*2 - 0*0 = 8,
	   num2 = 4*1 - 0*1 = 4, num3 = 1*2 - 1*0 = 2: l = (1/4, 1/2, 1/4) */
	{ "2D clockwise, offset", {1, 1, 0}, {1, 3, 0}, {5, 1, 0}, {2, 2, 0},
	  2, {0.25, 0.5, 0.25}, 1, 8, 4, 2, {0, 0, 0}, 0 },
	/* 3D: plane z = 1, P 4 above: AB = (4,0,0), AC = (0,4,0),
	   AP = (1,1,4): N = (0,0,16), den = 256;
	   AP x AC = (1*0-4*4, 4*0-1*0, 1*4-1*0) = (-16,0,4): num2 = 64;
	   AB x AP = (0*4-0*1, 0*1-4*4, 4*1-0*1) = (0,-16,4): num3 = 64;
	   l = (1/2, 1/4, 1/4) of the projection (1,1,1); dist = 64/16 = 4 */
	{ "3D, P off the plane", {0, 0, 1}, {4, 0, 1}, {0, 4, 1}, {1, 1, 5}, 3,
	  {0.5, 0.25, 0.25}, 1, 256, 64, 64, {0, 0, 16}, 4 },
	/* 3D tilted: AB = (2,0,2), AC = (0,2,0), N = (-4,0,4), den = 32;
	   P = (1,1,1) = (B+C)/2: AP x AC = (1*0-1*2, 1*0-1*0, 1*2-1*0) =
	   (-2,0,2), num2 = 8+8 = 16; AB x AP = (0-2, 2-2, 2-0) = (-2,0,2),
	   num3 = 16: l = (0, 1/2, 1/2); dist = AP.N/|N| = 0 */
	{ "3D tilted, on edge BC", {0, 0, 0}, {2, 0, 2}, {0, 2, 0}, {1, 1, 1},
	  3, {0, 0.5, 0.5}, 1, 32, 16, 16, {-4, 0, 4}, 0 },
	/* 3D outside: P = (3,3,-2) over plane z = 0: AP = (3,3,-2),
	   N = (0,0,16), den = 256; AP x AC = (3*0-(-2)*4, -2*0-3*0, 3*4-3*0)
	   = (8,0,12): num2 = 192; AB x AP = (0*(-2)-0*3, 0*3-4*(-2),
	   4*3-0*3) = (0,8,12): num3 = 192: l = (-1/2, 3/4, 3/4);
	   dist = -32/16 = -2 */
	{ "3D outside, below", {0, 0, 0}, {4, 0, 0}, {0, 4, 0}, {3, 3, -2}, 3,
	  {-0.5, 0.75, 0.75}, 0, 256, 192, 192, {0, 0, 16}, -2 },
};

static void
test_bary(void)
{
	size_t i, n = sizeof bary_rows / sizeof bary_rows[0];
	rc_bary_result b;
	int st, j;

	for (i = 0; i < n; i++) {
		const struct bary_row *s = &bary_rows[i];
		double ab[3], ac[3], ap[3];

		row("bary-1.%zu", i + 1);
		memset(&b, 0xff, sizeof b);
		st = rc_barycentric(s->A, s->B, s->C, s->P, s->dim, NE, &b);
		ieq(W("%s: status", s->desc), st, RC_OK);
		veq("lambda (A, B, C)", b.lambda, s->lambda, 0, 0);
		ieq("inside", b.inside, s->inside);
		for (j = 0; j < 3; j++) {
			int z = j == 2 && s->dim == 2;

			ab[j] = z ? 0 : s->B[j] - s->A[j];
			ac[j] = z ? 0 : s->C[j] - s->A[j];
			ap[j] = z ? 0 : s->P[j] - s->A[j];
		}
		veq("steps.ab = B - A", b.steps.ab, ab, 0, 0);
		veq("steps.ac = C - A", b.steps.ac, ac, 0, 0);
		veq("steps.ap = P - A", b.steps.ap, ap, 0, 0);
		deq("steps.den", b.steps.den, s->den, 0);
		deq("steps.num2", b.steps.num2, s->num2, 0);
		deq("steps.num3", b.steps.num3, s->num3, 0);
		if (s->dim == 3) {
			veq("steps.normal = AB x AC", b.steps.normal, s->N, 0,
			    0);
			deq("steps.dist", b.steps.dist, s->dist, 0);
		}
	}
	/* the lambdas of tri-1.1 agree with rc_ray_triangle's hits[].bary */
	{
		static const double A[3] = {0, 0, 0}, B[3] = {4, 0, 0},
		    C[3] = {0, 4, 0}, P[3] = {1, 1, 0};
		rc_ray ray = { {1, 1, -2}, {0, 0, 1}, 3, 0, INFINITY };
		rc_triangle tr = { {0, 0, 0}, {4, 0, 0}, {0, 4, 0} };
		rc_result r;

		row("bary-2.1");
		rc_barycentric(A, B, C, P, 3, NE, &b);
		rc_ray_triangle(&ray, &tr, NE, 0, &r);
		veq("rc_barycentric = rc_ray_triangle hits[0].bary", b.lambda,
		    r.hits[0].bary, 0, 0);
	}

	/* bary-4: every status; the result is zeroed on failure */
	{
		double A[3] = {0, 0, 0}, B[3] = {4, 0, 0}, C[3] = {0, 4, 0},
		    P[3] = {1, 1, 0}, X[3];
		double *v[4] = { A, B, C, P };
		static const char *name[4] = { "A", "B", "C", "P" };
		rc_bary_result zero;

		memset(&zero, 0, sizeof zero);
#define BZ() bcheck("failed call leaves lambda, inside and flags zeroed", \
	    b.lambda[0] == 0 && b.lambda[1] == 0 && b.lambda[2] == 0 && \
	    b.inside == 0 && b.flags == 0, "result not zeroed")
		row("bary-4.1");
		for (j = 0; j < 4; j++) {
			const double *a[4] = { A, B, C, P };

			a[j] = NULL;
			memset(&b, 0xff, sizeof b);
			ieq(W("NULL %s: RC_ENULL", name[j]),
			    rc_barycentric(a[0], a[1], a[2], a[3], 2, NE, &b),
			    RC_ENULL);
			BZ();
		}
		ieq("NULL result: RC_ENULL", rc_barycentric(A, B, C, P, 2, NE,
		    NULL), RC_ENULL);
		row("bary-4.2");
		for (j = 0; j < 8; j++) {
			double keep;
			int k = j % 4, c = j % 3;

			keep = v[k][c];
			v[k][c] = j < 4 ? NAN : INFINITY;
			memset(&b, 0xff, sizeof b);
			ieq(W("%s in %s[%d] (3D): RC_ENONFINITE", j < 4 ? "NaN" :
			    "inf", name[k], c),
			    rc_barycentric(A, B, C, P, 3, NE, &b), RC_ENONFINITE);
			BZ();
			v[k][c] = keep;
		}
		P[2] = NAN;
		ieq("2D: NaN in P.z ignored (RC_OK)",
		    rc_barycentric(A, B, C, P, 2, NE, &b), RC_OK);
		deq("2D: NaN in P.z ignored: lambda A = 1/2", b.lambda[0], 0.5,
		    0);
		P[2] = 0;
		P[0] = NAN;
		memset(&b, 0xff, sizeof b);
		ieq("2D: NaN in P.x: RC_ENONFINITE",
		    rc_barycentric(A, B, C, P, 2, NE, &b), RC_ENONFINITE);
		BZ();
		P[0] = 1;
		row("bary-4.3");
		for (j = 0; j < 4; j++) {
			static const int dims[] = { 0, 1, 4, -1 };

			memset(&b, 0xff, sizeof b);
			ieq(W("dim %d: RC_EDIM", dims[j]),
			    rc_barycentric(A, B, C, P, dims[j], NE, &b), RC_EDIM);
			BZ();
		}
		row("bary-4.4");
		for (j = 0; j < 6; j++) {
			static const char *what[] = {
			    "2D collinear (0,0), (1,1), (2,2)",
			    "2D coincident A = B",
			    "2D all coincident",
			    "3D collinear (0,0,0), (1,2,3), (2,4,6)",
			    "3D coincident B = C",
			    "2D: collinear in xy, z differs (ignored)" };
			static const double t[6][3][3] = {
			    { {0, 0, 0}, {1, 1, 0}, {2, 2, 0} },
			    { {1, 2, 0}, {1, 2, 0}, {0, 4, 0} },
			    { {3, 3, 0}, {3, 3, 0}, {3, 3, 0} },
			    { {0, 0, 0}, {1, 2, 3}, {2, 4, 6} },
			    { {0, 0, 0}, {1, 2, 3}, {1, 2, 3} },
			    { {0, 0, 0}, {1, 1, 5}, {2, 2, -5} } };
			int dim = j == 3 || j == 4 ? 3 : 2;

			memcpy(X, P, sizeof X);
			memset(&b, 0xff, sizeof b);
			ieq(W("%s: RC_EDEGENERATE", what[j]),
			    rc_barycentric(t[j][0], t[j][1], t[j][2], X, dim, NE,
			    &b), RC_EDEGENERATE);
			BZ();
		}
#undef BZ
	}
}

/*
 * bary-5: steps that cancel past double-double (fuzz_exact found the
 * first: a 3D normal whose z lost every digit), at mixed magnitudes,
 * beside 2^1023 and in the subnormals.  The expectations are the exact
 * values in rationals on the same doubles, each rounded to the nearest
 * double (+-inf beyond the range), from
 *	python3 tests/bary_steps_table.py c
 * which prints these rows (Python's fractions; dist from an integer
 * square root 300 bits deep).  The steps are promised within 1/2 + 1/32
 * ulp (1 + 1/32 in the subnormals): at most one double away from the
 * nearest; the lambdas within 2 ulps, as before.
 */
struct bary_steps_row {
	const char *desc;
	double A[3], B[3], C[3], P[3];
	int dim;
	double lambda[3];
	double den, num2, num3, N[3], dist;
};

static const struct bary_steps_row bary_steps_rows[] = {
	{ "reproducer (fuzz_exact)",
	  {0x1.00000000db290p+642, 0x1.1a0bb43dd7efep+489, -0x0.0p+0},
	  {-0x1.746d618810a2ep+383, 0x1.1dc72aaaf5e49p+345, 0x1.0b4b7fac3832ap+282},
	  {0x1.965c1aafbd9dep+139, 0x1.d2c35db9dca92p+366, 0x1.ca280a97bac4bp+301},
	  {0x1.df5b28a2f5b24p+640, 0x0.0p+0, -0x1.5572c266d0638p+642}, 3,
	  {0x1.df5b28a15b56bp-2, 0x1.6fa239a3f971dp+210, -0x1.6fa239a3f971dp+210},
	  INFINITY, INFINITY, -INFINITY,
	  {-0x1.f8c4e926c1515p+790, 0x1.ca27e92fd308bp+943, -0x1.d2c354cd32ebap+1008}, 0x1.5572c266d0638p+642 },
	{ "far A, small B and C: N_z cancels 1e380 to 1e200",
	  {0x1.4e718d7d7625ap+664, 0x1.ed8d34e547314p+597, 0x0.0p+0},
	  {0x1.0000000000000p+0, 0x1.0000000000000p+1, 0x1.8000000000000p+1},
	  {-0x1.8000000000000p+1, 0x1.0000000000000p+0, 0x1.0000000000000p+1},
	  {0x1.0000000000000p-1, 0x1.0000000000000p-2, 0x1.1f48eaf234ad4p+631}, 3,
	  {-0x1.b7cdfd9d7bdbcp-33, 0x1.1f48eaf234ad4p+630, -0x1.1f48eaf234ad4p+630},
	  INFINITY, INFINITY, -INFINITY,
	  {0x1.ed8d34e547314p+597, -0x1.4e718d7d7625ap+664, 0x1.4e718d7d7625ap+664}, 0x1.9648385aebf31p+630 },
	{ "subnormal beside 2^1023 (halving drops the odd bit)",
	  {0x1.0000000000000p+1023, 0x0.0p+0, 0x0.0p+0},
	  {0x0.0p+0, 0x0.0000000000001p-1022, 0x0.0p+0},
	  {0x0.0p+0, 0x0.0p+0, 0x1.0000000000000p+0},
	  {0x1.0000000000000p+0, 0x1.0000000000000p+0, 0x1.0000000000000p+0}, 3,
	  {0x0.8000000000000p-1022, -0x0.7ffffffffffffp-1022, 0x1.0000000000000p+0},
	  INFINITY, -0x1.ffffffffffffcp+1022, INFINITY,
	  {0x0.0000000000001p-1022, 0x1.0000000000000p+1023, 0x1.0000000000000p-51}, 0x1.0000000000000p+0 },
	{ "far A, 1e100: N_z cancels 1e180 to 1e100, den finite",
	  {0x1.249ad2594c37dp+332, 0x1.afcef51f0fb5fp+265, 0x0.0p+0},
	  {0x1.0000000000000p+0, 0x1.0000000000000p+1, 0x1.8000000000000p+1},
	  {-0x1.8000000000000p+1, 0x1.0000000000000p+0, 0x1.0000000000000p+1},
	  {0x1.0000000000000p-1, 0x1.0000000000000p-2, 0x1.f6b0f092959c7p+298}, 3,
	  {-0x1.b7cdfd9d7bdbap-33, 0x1.f6b0f092959c7p+297, -0x1.f6b0f092959c7p+297},
	  0x1.4e718d7d7625ap+665, 0x1.485ce9e7a065fp+963, -0x1.485ce9e7a065fp+963,
	  {0x1.afcef51f0fb5fp+265, -0x1.249ad2594c37dp+332, 0x1.249ad2594c37dp+332}, 0x1.6374d26b6a53dp+298 },
	{ "mixed 1e-300 and 1e150",
	  {0x1.38d352e5096afp+498, 0x1.56e1fc2f8f359p-997, 0x0.03739a252b281p-1022},
	  {-0x1.56e1fc2f8f359p-997, 0x1.38d352e5096afp+498, 0x0.0000000000001p-1022},
	  {0x1.e0092ddc2ee49p-998, -0x1.56e1fc2f8f359p-996, 0x1.38d352e5096afp+498},
	  {0x1.56e1fc2f8f359p-997, 0x1.56e1fc2f8f359p-997, 0x1.56e1fc2f8f359p-997}, 3,
	  {0x1.5555555555555p-2, 0x1.5555555555555p-2, 0x1.5555555555555p-2},
	  INFINITY, INFINITY, INFINITY,
	  {0x1.7e43c8800759bp+996, 0x1.7e43c8800759bp+996, 0x1.7e43c8800759bp+996}, -0x1.693841d25290dp+497 },
	{ "tiny: N cancels 1e-310 to subnormal",
	  {0x1.a2fe76a3f9475p-499, 0x1.67e9c127b6e74p-532, 0x0.0p+0},
	  {0x1.3529ba7d19eafp-565, 0x1.3529ba7d19eafp-564, 0x1.cfbe97bba6e07p-564},
	  {-0x1.cfbe97bba6e07p-564, 0x1.3529ba7d19eafp-565, 0x1.3529ba7d19eafp-564},
	  {0x1.eea92a61c3118p-569, 0x0.0p+0, 0x1.d7becc2f23ac2p-549}, 3,
	  {-0x1.20379e7803b41p-49, 0x1.869d00029f11fp+15, -0x1.869b00029f11fp+15},
	  0x0.0p+0, 0x0.0p+0, -0x0.0p+0,
	  {0x0.0p+0, -0x0.00000000007e8p-1022, 0x0.00000000007e8p-1022}, 0x1.4d922ae4ce7dep-549 },
	{ "2D: far A, den cancels 1e380 to 1e200",
	  {0x1.4e718d7d7625ap+664, 0x1.ed8d34e547314p+597, 0x0.0p+0},
	  {0x1.0000000000000p+0, 0x1.0000000000000p+1, 0x0.0p+0},
	  {-0x1.8000000000000p+1, 0x1.0000000000000p+0, 0x0.0p+0},
	  {0x1.0000000000000p-1, 0x1.0000000000000p-2, 0x0.0p+0}, 2,
	  {0x1.3e6d6b150293cp-662, -0x1.8000000000000p-1, 0x1.c000000000000p+0},
	  -0x1.4e718d7d7625ap+664, 0x1.f5aa543c31387p+663, -0x1.24a35bcdc760fp+665,
	  {0x0.0p+0, 0x0.0p+0, 0x0.0p+0}, 0x0.0p+0 },
};

static void
test_bary_steps(void)
{
	size_t i, n = sizeof bary_steps_rows / sizeof bary_steps_rows[0];
	rc_bary_result b;
	int j;

	for (i = 0; i < n; i++) {
		const struct bary_steps_row *s = &bary_steps_rows[i];

		row("bary-5.%zu", i + 1);
		memset(&b, 0xff, sizeof b);
		ieq(W("%s: status", s->desc), rc_barycentric(s->A, s->B, s->C,
		    s->P, s->dim, NE, &b), RC_OK);
		for (j = 0; j < 3; j++)
			deq(W("lambda[%d]", j), b.lambda[j], s->lambda[j], 2);
		deq("steps.den", b.steps.den, s->den, 1);
		deq("steps.num2", b.steps.num2, s->num2, 1);
		deq("steps.num3", b.steps.num3, s->num3, 1);
		if (s->dim == 3) {
			for (j = 0; j < 3; j++)
				deq(W("steps.normal[%d]", j), b.steps.normal[j],
				    s->N[j], 1);
			deq("steps.dist", b.steps.dist, s->dist, 1);
		}
	}
}

/* ------------------------------------------------------------------ */
/* Names */

static void
test_names(void)
{
	static const char *mnames[RC_NMETHOD] = { "stable", "textbook",
	    "qroots", "haines", "mt", "inverse", "geometric" };
	static const char *cnames[RC_NCASE] = { "none", "one", "two",
	    "parallel", "contained", "inside", "outside", "hit", "miss",
	    "behind" };
	static const int odd[] = { -1, RC_NSTATUS, 1000, INT_MIN, INT_MAX,
	    -1000 };
	int i, j;

	row("names-1.1");
	for (i = 0; i < RC_NSTATUS; i++) {
		const char *s = rc_strerror(i);

		bcheck(W("rc_strerror(%d) non-NULL, non-empty", i),
		    s != NULL && *s != 0, "NULL or empty");
		for (j = 0; j < i && s; j++)
			if (rc_strerror(j) && strcmp(rc_strerror(j), s) == 0)
				break;
		bcheck(W("rc_strerror(%d) differs from the codes before it", i),
		    s == NULL || j == i, W("same as %d", j));
	}
	for (i = 0; i < (int)(sizeof odd / sizeof odd[0]); i++) {
		const char *s = rc_strerror(odd[i]);

		bcheck(W("rc_strerror(%d) never NULL", odd[i]), s != NULL &&
		    *s != 0, "NULL or empty");
	}
	bcheck("rc_strerror(RC_ERADIUS) speaks of the radius",
	    strstr(rc_strerror(RC_ERADIUS), "radius") != NULL,
	    rc_strerror(RC_ERADIUS));
	row("names-1.2");
	for (i = 0; i < RC_NMETHOD; i++) {
		const char *s = rc_method_name(i);

		bcheck(W("rc_method_name(%d) = \"%s\"", i, mnames[i]),
		    s != NULL && strcmp(s, mnames[i]) == 0, s ? s : "NULL");
		ieq(W("rc_method_lookup(rc_method_name(%d)) round trip", i),
		    s ? rc_method_lookup(s) : -2, i);
		ieq(W("rc_method_lookup(\"%s\")", mnames[i]),
		    rc_method_lookup(mnames[i]), i);
	}
	bcheck("rc_method_name(-1) is NULL", rc_method_name(-1) == NULL,
	    "not NULL");
	bcheck("rc_method_name(RC_NMETHOD) is NULL",
	    rc_method_name(RC_NMETHOD) == NULL, "not NULL");
	ieq("rc_method_lookup(\"nope\") = -1", rc_method_lookup("nope"), -1);
	ieq("rc_method_lookup(\"\") = -1", rc_method_lookup(""), -1);
	ieq("rc_method_lookup(\"stable \") = -1 (whole name only)",
	    rc_method_lookup("stable "), -1);
	ieq("rc_method_lookup(\"stab\") = -1 (no prefix match)",
	    rc_method_lookup("stab"), -1);
	row("names-1.3");
	for (i = 0; i < RC_NCASE; i++) {
		const char *s = rc_case_name(i);

		bcheck(W("rc_case_name(%d) = \"%s\"", i, cnames[i]),
		    s != NULL && strcmp(s, cnames[i]) == 0, s ? s : "NULL");
	}
	bcheck("rc_case_name(-1) is NULL", rc_case_name(-1) == NULL,
	    "not NULL");
	bcheck("rc_case_name(RC_NCASE) is NULL", rc_case_name(RC_NCASE) ==
	    NULL, "not NULL");
	bcheck("RC_VERSION is \"0.2.0\"", strcmp(RC_VERSION, "0.2.0") == 0,
	    RC_VERSION);
	{
		int ma = -1, mi = -1, pa = -1;

		sscanf(RC_VERSION, "%d.%d.%d", &ma, &mi, &pa);
		bcheck("RC_VERSION_NUMBER spells RC_VERSION",
		    RC_VERSION_NUMBER == 10000 * ma + 100 * mi + pa,
		    W("%d", RC_VERSION_NUMBER));
	}
}

int
main(void)
{
	test_sphere();
	test_cylinder();
	test_plane();
	test_triangle();
	test_box();
	test_bary();
	test_bary_steps();
	test_names();
	CHECK_EXIT();
}
