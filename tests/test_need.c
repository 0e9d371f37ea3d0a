/*
 * test_need.c: the need mask computes no more than asked (issue 5),
 * checked through the public API only.
 *
 * For every primitive, a hit and a miss whose answers are derived by
 * hand (in the table's comments) are run with three masks:
 *
 *  - RC_NEED_HIT: the verdict must be right and result.steps must stay
 *    all zero (the derivation was not asked for).  hits[] may be empty.
 *  - RC_NEED_T | RC_NEED_POINT (what --brief and batch mode ask): the
 *    nearest t and its point must be right, steps must stay zero.
 *  - RC_NEED_EVERYTHING: the same answer, and steps filled (nonzero),
 *    so that the zero checks above mean something.
 *
 * The result is filled with a garbage pattern before each call, so "stays
 * zero" also checks that the kernel clears what it does not compute.
 * What a kernel computes beyond the contract (hits listed for a hit-only
 * query, normals or lambdas nobody asked for) is not an error -- a kernel
 * computes "at least what is asked" -- but it is work that could be
 * skipped, so it is reported as "# note:" lines for the library owner.
 */
#include <stdio.h>
#include <string.h>

#include "check.h"
#include <stdint.h>

#include "raycalc.h"

enum { SPHERE, PLANE, TRIANGLE, BOX, CYLINDER, CYLINDER_INF, QUAD, DISK };

static const char *const kname[] = {
	"sphere", "plane", "triangle", "box", "cylinder", "cylinder (infinite)",
	"quad", "disk"
};

struct tcase {
	const char *id;
	int prim;
	rc_ray ray;
	int hit;		/* expected verdict */
	double t, p[3];		/* expected nearest front hit */
};

/* The primitives, one of each. */
static const rc_sphere sph = { { 0, 0, 0 }, 1 };
static const rc_plane pln = { { 0, 0, 1 }, 2, { 0, 0, 0 }, 0 };
static const rc_triangle tri = {
	{ -1, -1, 3 }, { 1, -1, 3 }, { 0, 1, 3 }
};
static const rc_box box = { { -1, -1, -1 }, { 1, 1, 1 } };
static const rc_cylinder cyl = { { 0, 0, 0 }, { 0, 0, 1 }, 1, 2, 0 };
static const rc_cylinder cylinf = { { 0, 0, 0 }, { 0, 0, 1 }, 1, 0, 0 };
/* the square -1 <= x, y <= 1 at z = 3 */
static const rc_parallelogram quad = {
	{ -1, -1, 3 }, { 2, 0, 0 }, { 0, 2, 0 }
};

static const struct tcase cases[] = {
	/* unit sphere from z = -5: b = -10, c' = 24, disc = 4, t = 4, 6 */
	{ "need-1.1", SPHERE, { { 0, 0, -5 }, { 0, 0, 1 }, 3, 0, INFINITY }, 1, 4,
	    { 0, 0, -1 } },
	/* from (0,5,-5): c' = 49, disc = 100 - 196 < 0 */
	{ "need-1.2", SPHERE, { { 0, 5, -5 }, { 0, 0, 1 }, 3, 0, INFINITY }, 0, 0,
	    { 0, 0, 0 } },
	/* circle from (0,-5): t = 4 at (0,-1) */
	{ "need-1.3", SPHERE, { { 0, -5, 0 }, { 0, 1, 0 }, 2, 0, INFINITY }, 1, 4,
	    { 0, -1, 0 } },
	/* plane z = 2: t = (2 - (-5))/1 = 7 */
	{ "need-2.1", PLANE, { { 0, 0, -5 }, { 0, 0, 1 }, 3, 0, INFINITY }, 1, 7,
	    { 0, 0, 2 } },
	/* away from it: t = -7, behind */
	{ "need-2.2", PLANE, { { 0, 0, -5 }, { 0, 0, -1 }, 3, 0, INFINITY }, 0, 0,
	    { 0, 0, 0 } },
	/* parallel: d.n = 0 */
	{ "need-2.3", PLANE, { { 0, 0, -5 }, { 1, 0, 0 }, 3, 0, INFINITY }, 0, 0,
	    { 0, 0, 0 } },
	/* triangle in z = 3: t = 8 at (0,0,3), inside */
	{ "need-3.1", TRIANGLE, { { 0, 0, -5 }, { 0, 0, 1 }, 3, 0, INFINITY }, 1, 8,
	    { 0, 0, 3 } },
	/* the plane at (5,5,3), outside */
	{ "need-3.2", TRIANGLE, { { 5, 5, -5 }, { 0, 0, 1 }, 3, 0, INFINITY }, 0, 0,
	    { 0, 0, 0 } },
	/* box [-1,1]^3 from x = -5: t_near = 4 at (-1,0,0) */
	{ "need-4.1", BOX, { { -5, 0, 0 }, { 1, 0, 0 }, 3, 0, INFINITY }, 1, 4,
	    { -1, 0, 0 } },
	/* y = 3 is outside the y slab (zero direction component) */
	{ "need-4.2", BOX, { { -5, 3, 0 }, { 1, 0, 0 }, 3, 0, INFINITY }, 0, 0,
	    { 0, 0, 0 } },
	/* capped cylinder r = 1, z in [0,2]: side at x = -1, t = 4 */
	{ "need-5.1", CYLINDER, { { -5, 0, 1 }, { 1, 0, 0 }, 3, 0, INFINITY }, 1, 4,
	    { -1, 0, 1 } },
	/* above the cap: z = 3 */
	{ "need-5.2", CYLINDER, { { -5, 0, 3 }, { 1, 0, 0 }, 3, 0, INFINITY }, 0, 0,
	    { 0, 0, 0 } },
	/* down the axis onto the top cap z = 2: t = 3 at (0,0,2) */
	{ "need-5.3", CYLINDER, { { 0, 0, 5 }, { 0, 0, -1 }, 3, 0, INFINITY }, 1, 3,
	    { 0, 0, 2 } },
	/* infinite: z = 3 is on it too */
	{ "need-6.1", CYLINDER_INF, { { -5, 0, 3 }, { 1, 0, 0 }, 3, 0, INFINITY }, 1, 4,
	    { -1, 0, 3 } },
	/* y = 3 > r */
	{ "need-6.2", CYLINDER_INF, { { -5, 3, 0 }, { 1, 0, 0 }, 3, 0, INFINITY }, 0, 0,
	    { 0, 0, 0 } },
	/* n = (0,0,4), D = 12; from (0,0,-5) up: n.o = -20, num = 32,
	   n.d = 4, t = 8 at (0,0,3), alpha = beta = 1/2 */
	{ "need-7.1", QUAD, { { 0, 0, -5 }, { 0, 0, 1 }, 3, 0, INFINITY }, 1, 8,
	    { 0, 0, 3 } },
	/* x = 2: alpha = 3/2 > 1, a miss */
	{ "need-7.2", QUAD, { { 2, 0, -5 }, { 0, 0, 1 }, 3, 0, INFINITY }, 0, 0,
	    { 0, 0, 0 } },
	/* the corner (1,1,3): alpha = beta = 1, a hit at t = 8 */
	{ "need-7.3", QUAD, { { 1, 1, -5 }, { 0, 0, 1 }, 3, 0, INFINITY }, 1, 8,
	    { 1, 1, 3 } },
};

#define NCASES (sizeof cases / sizeof cases[0])

/* Which kernels did extra work, for the notes at the end. */
static unsigned extra_hits, extra_fields;

static int
run(const struct tcase *c, unsigned need, rc_result *res)
{
	memset(res, 0xab, sizeof *res);
	switch (c->prim) {
	case SPHERE:
		return rc_ray_sphere(&c->ray, &sph, need, RC_METHOD_STABLE, res);
	case PLANE:
		return rc_ray_plane(&c->ray, &pln, need, RC_METHOD_STABLE, res);
	case TRIANGLE:
		return rc_ray_triangle(&c->ray, &tri, need, RC_METHOD_STABLE,
		    res);
	case BOX:
		return rc_ray_box(&c->ray, &box, need, RC_METHOD_STABLE, res);
	case CYLINDER:
		return rc_ray_cylinder(&c->ray, &cyl, need, RC_METHOD_STABLE,
		    res);
	case QUAD:
		return rc_ray_quad(&c->ray, &quad, need, RC_METHOD_STABLE, res);
	default:
		return rc_ray_cylinder(&c->ray, &cylinf, need, RC_METHOD_STABLE,
		    res);
	}
}

/* Every byte still 0xab (what run() filled it with): never written. */
static int
untouched(const void *p, size_t n)
{
	const unsigned char *b = p;
	size_t i;

	for (i = 0; i < n; i++)
		if (b[i] != 0xab)
			return 0;
	return 1;
}

static int
vec_zero(const double *v)
{
	return v[0] == 0 && v[1] == 0 && v[2] == 0;
}

static void
check_case(const struct tcase *c)
{
	char id[64], what[160], detail[256];
	rc_result r;
	const rc_hit *h;
	int st, i, ok;

	/* 1. hit only */
	st = run(c, RC_NEED_HIT, &r);
	snprintf(id, sizeof id, "%s.1", c->id);
	snprintf(what, sizeof what, "%s, RC_NEED_HIT: verdict %s", kname[c->prim],
	    c->hit ? "hit" : "miss");
	snprintf(detail, sizeof detail, "status %d hit %d", st, r.hit);
	check_report(st == RC_OK && r.hit == c->hit, id, what, detail);
	snprintf(id, sizeof id, "%s.2", c->id);
	snprintf(what, sizeof what, "%s, RC_NEED_HIT: steps not written",
	    kname[c->prim]);
	check_report(st == RC_OK && untouched(&r.steps, sizeof r.steps), id, what,
	    "result.steps was written");
	snprintf(id, sizeof id, "%s.3", c->id);
	snprintf(what, sizeof what, "%s, RC_NEED_HIT: nhits in range",
	    kname[c->prim]);
	check_report(r.nhits >= 0 && r.nhits <= RC_MAX_HITS, id, what,
	    "nhits out of range");
	if (st == RC_OK && r.nhits > 0)
		extra_hits |= 1u << c->prim;

	/* 2. what --brief asks */
	st = run(c, RC_NEED_T | RC_NEED_POINT, &r);
	h = r.hit && r.nearest >= 0 && r.nearest < r.nhits ?
	    &r.hits[r.nearest] : NULL;
	snprintf(id, sizeof id, "%s.4", c->id);
	snprintf(what, sizeof what, "%s, RC_NEED_T|RC_NEED_POINT: t and point",
	    kname[c->prim]);
	if (c->hit) {
		ok = st == RC_OK && h != NULL && h->t == c->t &&
		    h->point[0] == c->p[0] && h->point[1] == c->p[1] &&
		    (c->ray.dim == 2 || h->point[2] == c->p[2]);
		snprintf(detail, sizeof detail, "status %d hit %d t %a point "
		    "(%a, %a, %a), want t %a", st, r.hit, h ? h->t : 0,
		    h ? h->point[0] : 0, h ? h->point[1] : 0,
		    h ? h->point[2] : 0, c->t);
	} else {
		ok = st == RC_OK && !r.hit && r.nearest == -1;
		snprintf(detail, sizeof detail, "status %d hit %d nearest %d", st,
		    r.hit, r.nearest);
	}
	check_report(ok, id, what, detail);
	snprintf(id, sizeof id, "%s.5", c->id);
	snprintf(what, sizeof what, "%s, RC_NEED_T|RC_NEED_POINT: steps not "
	    "written", kname[c->prim]);
	check_report(st == RC_OK && untouched(&r.steps, sizeof r.steps), id, what,
	    "result.steps was written");
	for (i = 0; st == RC_OK && i < r.nhits && i < RC_MAX_HITS; i++)
		if (!vec_zero(r.hits[i].normal) || !vec_zero(r.hits[i].bary) ||
		    r.hits[i].t_err != 0)
			extra_fields |= 1u << c->prim;

	/* 3. everything: same answer, and steps really are filled */
	st = run(c, RC_NEED_EVERYTHING, &r);
	h = r.hit && r.nearest >= 0 && r.nearest < r.nhits ?
	    &r.hits[r.nearest] : NULL;
	snprintf(id, sizeof id, "%s.6", c->id);
	snprintf(what, sizeof what, "%s, RC_NEED_EVERYTHING: same answer, steps "
	    "filled", kname[c->prim]);
	ok = st == RC_OK && r.hit == c->hit &&
	    (!c->hit || (h != NULL && h->t == c->t)) &&
	    !untouched(&r.steps, sizeof r.steps);
	snprintf(detail, sizeof detail, "status %d hit %d t %a", st, r.hit,
	    h ? h->t : 0);
	check_report(ok, id, what, detail);
}

/* Barycentric: without RC_NEED_STEPS the steps are not written. */
static void
check_bary(void)
{
	static const double A[3] = { 0, 0, 0 }, B[3] = { 1, 0, 0 },
	    C[3] = { 0, 1, 0 }, P[3] = { 0.25, 0.25, 0 };
	rc_bary_result b;
	int st;

	/* p = (1/4, 1/4): l2 = l3 = 1/4, l1 = 1/2 */
	memset(&b, 0xab, sizeof b);
	st = rc_barycentric(A, B, C, P, 2, RC_NEED_BARY, &b);
	CHECK("need-7.1", "barycentric, RC_NEED_BARY: lambdas",
	    st == RC_OK && b.lambda[0] == 0.5 && b.lambda[1] == 0.25 &&
	    b.lambda[2] == 0.25 && b.inside);
	CHECK("need-7.2", "barycentric, RC_NEED_BARY: status", st == RC_OK);
	CHECK("need-7.4", "barycentric, RC_NEED_BARY: steps not written",
	    untouched(&b.steps, sizeof b.steps));
	memset(&b, 0xab, sizeof b);
	st = rc_barycentric(A, B, C, P, 2, RC_NEED_EVERYTHING, &b);
	CHECK("need-7.3", "barycentric, RC_NEED_EVERYTHING: steps filled",
	    st == RC_OK && !untouched(&b.steps, sizeof b.steps));
}

/*
 * need-8: the textbook method answers a query without the derivation
 * from a shortcut at the entry; with RC_NEED_STEPS it takes the full
 * path.  Both evaluate the same formulas in the same order, so on random
 * exercises their verdicts, cases, nearest t and points must be equal
 * bit for bit (xorshift64, fixed seed): half of them well-conditioned,
 * half scaled by powers of two over the whole double range (lengths by
 * 2^-1000..2^1000, d by 2^-600..2^600), where a shortcut's folded checks
 * meet underflow, overflow and the full path's non-finite cases.
 */
static uint64_t rng = 0x9e3779b97f4a7c15ull;

static double
urand(void)
{
	rng ^= rng << 13;
	rng ^= rng >> 7;
	rng ^= rng << 17;
	return (double)(rng >> 11) * 0x1p-53 * 4 - 2;
}

static int
tb_run(int k, const rc_ray *ray, const double *g, double sc, unsigned need,
    rc_result *res)
{
	switch (k) {
	case SPHERE: {
		rc_sphere s = { { g[0], g[1], g[2] }, sc * (0.5 + fabs(g[3])) };

		return rc_ray_sphere(ray, &s, need, RC_METHOD_TEXTBOOK, res);
	}
	case PLANE: {
		rc_plane p = { { g[0], g[1], g[2] }, g[3], { 0, 0, 0 }, 0 };

		return rc_ray_plane(ray, &p, need, RC_METHOD_TEXTBOOK, res);
	}
	case TRIANGLE: {
		rc_triangle t = { { g[0], g[1], g[2] }, { g[3], g[4], g[5] },
		    { g[6], g[7], g[8] } };

		return rc_ray_triangle(ray, &t, need, RC_METHOD_TEXTBOOK, res);
	}
	case BOX: {
		rc_box b = { { -fabs(g[0]), -fabs(g[1]), -fabs(g[2]) },
		    { fabs(g[3]), fabs(g[4]), fabs(g[5]) } };

		return rc_ray_box(ray, &b, need, RC_METHOD_TEXTBOOK, res);
	}
	case QUAD: {
		rc_parallelogram q = { { g[0], g[1], g[2] }, { g[3], g[4], g[5] },
		    { g[6], g[7], g[8] } };

		return rc_ray_quad(ray, &q, need, RC_METHOD_TEXTBOOK, res);
	}
	case DISK: {
		rc_disk dk = { { g[0], g[1], g[2] }, { g[3], g[4], g[5] },
		    sc * (0.5 + fabs(g[6])) };

		return rc_ray_disk(ray, &dk, need, RC_METHOD_TEXTBOOK, res);
	}
	default: {
		rc_cylinder c = { { g[0], g[1], g[2] }, { g[3], g[4], g[5] },
		    sc * (0.5 + fabs(g[6])), 0, 0 };

		return rc_ray_cylinder(ray, &c, need, RC_METHOD_TEXTBOOK, res);
	}
	}
}

static void
check_textbook_paths(void)
{
	static const unsigned needs[] = { RC_NEED_HIT, RC_NEED_T,
	    RC_NEED_T | RC_NEED_POINT | RC_NEED_NORMAL | RC_NEED_BARY };
	int k, i, j, bad;
	char id[32], what[128], detail[512];

	for (k = SPHERE; k <= DISK; k++) {
		bad = 0;
		detail[0] = 0;
		for (i = 0; i < 3000; i++) {
			double o[3], d[3], g[9];
			rc_ray ray;
			rc_result full, fast;
			int m;

			double sc = 1, sd = 1;

			if (i >= 1500) {
				sc = ldexp(1, (int)(rng % 2001) - 1000);
				sd = ldexp(1, (int)(rng >> 40 & 1023) % 1201 - 600);
			}
			for (j = 0; j < 3; j++) {
				o[j] = 3 * urand() * sc;
				d[j] = urand() * sd;
			}
			for (j = 0; j < 9; j++)
				g[j] = urand() * sc;
			if (k == CYLINDER_INF)	/* the axis is a direction */
				for (j = 3; j < 6; j++)
					g[j] = g[j] / sc * sd;
			rc_ray_init(&ray, o, d, 3);
			if (i % 7 == 0)
				ray.tmin = urand() + 1;
			if (tb_run(k, &ray, g, sc, RC_NEED_EVERYTHING, &full) !=
			    RC_OK)
				continue;
			for (m = 0; m < 3; m++) {
				const rc_hit *a, *b;

				if (tb_run(k, &ray, g, sc, needs[m], &fast) !=
				    RC_OK || fast.hit != full.hit ||
				    fast.kase != full.kase) {
					if (!bad++)
						snprintf(detail, sizeof detail,
						    "case %d need %#x: hit %d case %d, full "
						    "path %d case %d", i, needs[m], fast.hit,
						    fast.kase, full.hit, full.kase);
					continue;
				}
				if (m == 0 || !full.hit)
					continue;
				a = &fast.hits[fast.nearest];
				b = &full.hits[full.nearest];
				if (a->t != b->t || (m == 2 &&
				    (memcmp(a->point, b->point, sizeof a->point) ||
				    memcmp(a->normal, b->normal,
				    sizeof a->normal) || (k == TRIANGLE &&
				    memcmp(a->bary, b->bary, sizeof a->bary))))) {
					if (!bad++)
						snprintf(detail, sizeof detail,
						    "case %d need %#x: t %a p %a %a %a n %a, "
						    "full path t %a p %a %a %a n %a", i,
						    needs[m], a->t, a->point[0], a->point[1],
						    a->point[2], a->normal[0], b->t,
						    b->point[0], b->point[1], b->point[2],
						    b->normal[0]);
				}
			}
		}
		snprintf(id, sizeof id, "need-8.%d", k + 1);
		snprintf(what, sizeof what, "%s, textbook: the shortcut without "
		    "steps equals the full path on 3000 exercises", kname[k]);
		check_report(bad == 0, id, what, detail);
	}
}

/*
 * The textbook plane's verdict alone (the entry's shortcut, which skips
 * the full path's checks) must be the division's own t = num/den >= 0
 * at the edges of the double range too: where the quotient underflows
 * to -0 (a hit: -0 >= 0), overflows, or num or den is subnormal.  With o = 0,
 * n = (1, 0, 0), D = num and d = (den, 0, 0), the kernel's num and den
 * are these exactly (every other product is 0), so the expected verdict
 * is the test's own division.  Magnitudes 2^e·m for e across the range
 * (the filter's edges 2^-511 and 2^512 on both sides, subnormals, the
 * largest finite), three mantissas, both signs and zero.
 */
static void
check_plane_tb_signs(void)
{
	static const int ex[] = { -1074, -1073, -1060, -1022, -600, -513,
	    -512, -511, -510, -1, 0, 1, 510, 511, 512, 513, 600, 1000, 1023 };
	static const double mant[] = { 1, 1.5, 0x1.fffffffffffffp0 };
	enum { NV = 2 * 19 * 3 + 2 };
	double v[NV];
	int i, j, nv = 0, bad = 0, n = 0;
	char detail[256] = "";

	for (i = 0; i < 19; i++)
		for (j = 0; j < 3; j++) {
			/* below 2^-1022 ldexp rounds the mantissa: still a
			   double, and a subnormal one */
			v[nv] = ldexp(mant[j], ex[i]);
			v[nv + 1] = -v[nv];
			nv += 2;
		}
	v[nv++] = 0;
	v[nv++] = -0.0;
	for (i = 0; i < nv; i++)
		for (j = 0; j < nv; j++) {
			double o[3] = { 0, 0, 0 }, d[3] = { v[j], 0, 0 }, t;
			rc_plane p = { { 1, 0, 0 }, v[i], { 0, 0, 0 }, 0 };
			rc_ray ray;
			rc_result hit, full;
			int rh, rf;

			if (v[j] == 0)
				continue;
			rc_ray_init(&ray, o, d, 3);
			rh = rc_ray_plane(&ray, &p, RC_NEED_HIT,
			    RC_METHOD_TEXTBOOK, &hit);
			rf = rc_ray_plane(&ray, &p, RC_NEED_EVERYTHING,
			    RC_METHOD_TEXTBOOK, &full);
			t = v[i] / v[j];
			n++;
			if (rh != rf || hit.hit != full.hit ||
			    (rh == RC_OK && isfinite(t) && hit.hit != (t >= 0))) {
				if (!bad++)
					snprintf(detail, sizeof detail, "num %a den %a: "
					    "verdict %d (status %d), full path %d "
					    "(status %d), t = %a", v[i], v[j], hit.hit,
					    rh, full.hit, rf, t);
			}
		}
	check_report(bad == 0 && n > 10000, "need-8.9", "plane, textbook: the "
	    "verdict alone is the division's t >= 0 at the exponent edges "
	    "(num, den from 2^-1074 to 2^1024, both signs, zero)", detail);
}

int
main(void)
{
	size_t i;
	int k;

	for (i = 0; i < NCASES; i++)
		check_case(&cases[i]);
	check_bary();
	check_textbook_paths();
	check_plane_tb_signs();
	for (k = SPHERE; k <= CYLINDER_INF; k++) {
		if (extra_hits & (1u << k))
			printf("# note: %s: RC_NEED_HIT alone still fills hits[] "
			    "(work a shadow ray does not need)\n", kname[k]);
		if (extra_fields & (1u << k))
			printf("# note: %s: RC_NEED_T|RC_NEED_POINT also fills "
			    "normal, bary or t_err\n", kname[k]);
	}
	CHECK_EXIT();
}
