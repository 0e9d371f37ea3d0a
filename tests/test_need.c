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
#include "raycalc.h"

enum { SPHERE, PLANE, TRIANGLE, BOX, CYLINDER, CYLINDER_INF };

static const char *const kname[] = {
	"sphere", "plane", "triangle", "box", "cylinder", "cylinder (infinite)"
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
static const rc_cylinder cyl = { { 0, 0, 0 }, { 0, 0, 1 }, 1, 2 };
static const rc_cylinder cylinf = { { 0, 0, 0 }, { 0, 0, 1 }, 1, 0 };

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

int
main(void)
{
	size_t i;
	int k;

	for (i = 0; i < NCASES; i++)
		check_case(&cases[i]);
	check_bary();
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
