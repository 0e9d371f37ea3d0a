/*
 * test_stiff.c: stiff and extreme cases for the default method
 * (RC_METHOD_STABLE), against the independent __float128 reference of
 * tests/ref.c, with demonstrations that the textbook (and other non-default)
 * methods fail where they should.
 *
 * Families (IDs stiff-FAMILY-GROUP.CASE):
 *   ref-*            self-test of the reference on hand-derived values
 *   sphere-far       unit sphere 1e4..1e16 away, rays at/just off the rim
 *   sphere-tb        textbook at 1e8 (demonstration: it must fail)
 *   sphere-tiny, sphere-huge, sphere-sub, sphere-dir
 *   sphere-surf      origin on/just off a huge sphere, exact integers
 *   sphere-tan       exact tangents (case ONE) and one-ulp near tangents
 *   cyl-*            the same for infinite cylinders (axis z and tilted),
 *                    parallel rays, finite capped cylinders
 *   plane-*          normals 1e-300/1e300, grazing rays, far origins
 *   box-*            zero/-0 directions, faces/edges/corners, flat boxes,
 *                    1e300 coordinates, the INVERSE demonstration
 *   tri-*            shared-edge crack test, shared-vertex fan, needles,
 *                    1e200-scaled triangles
 *   overflow-*       t beyond the double range gives RC_FLAG_OVERFLOW
 * Every family also checks that no default-method result holds a NaN and
 * that each reported t_err contains the reference (FAMILY-nan, FAMILY-eb).
 * Seeds are fixed (xorshift64), so every run checks the same cases.
 */
#include <float.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "raycalc.h"
#include "internal.h"	/* the scaling helpers are tested directly */
#include "check.h"
#include "ref.h"

#define NE RC_NEED_EVERYTHING

/* ------------------------------------------------------------------ */
/* Random vectors (the generator is cli/ref.c's, shared with raycalc bench) */


/* ------------------------------------------------------------------ */
/* Families, worst errors */

typedef struct fam {
	const char *name;
	int cases, skipped, nan, nanfirst;
	int eb_n, eb_bad;
	char eb_first[600];
	char nan_first[900];
} fam;

enum { P_SPHERE, P_CYL, P_PLANE, P_BOX, P_TRI, NPRIM };
static const char *prim_name[NPRIM] = {
	"sphere", "cylinder", "plane", "box", "triangle"
};
static double worst[NPRIM][2];
static char worst_id[NPRIM][2][64];
static int wrong_tb[NPRIM], total_tb[NPRIM];
static double worst_bary;
static int merged;

static void
note_worst(int prim, int m, double u, const char *id)
{
	if (u > worst[prim][m] || worst_id[prim][m][0] == 0) {
		if (u >= worst[prim][m]) {
			worst[prim][m] = u;
			snprintf(worst_id[prim][m], sizeof worst_id[prim][m],
			    "%s", id);
		}
	}
}

static void
fam_begin(fam *F, const char *name)
{
	memset(F, 0, sizeof *F);
	F->name = name;
}

static void
fam_end(fam *F)
{
	char id[80], buf[1200];

	printf("# %s: %d cases checked, %d skipped (reference "
	    "ill-conditioned)\n", F->name, F->cases, F->skipped);
	snprintf(id, sizeof id, "stiff-%s-nan", F->name);
	snprintf(buf, sizeof buf, "%d results with a NaN, first %s", F->nan,
	    F->nan_first);
	check_report(F->nan == 0, id, "no NaN in any default-method result",
	    buf);
	if (F->eb_n > 0) {
		snprintf(id, sizeof id, "stiff-%s-eb", F->name);
		snprintf(buf, sizeof buf, "%d of %d t_err bounds violated "
		    "(or 0 for an inexact t); first: %s", F->eb_bad, F->eb_n,
		    F->eb_first);
		check_report(F->eb_bad == 0, id,
		    "every t_err contains the reference t", buf);
	}
}

static int
isbad(double x)
{
	return isnan(x);
}

/* any NaN in the parts of a result that a caller may read */
static const char *
res_nan_field(const rc_result *r, int prim)
{
	int i, j;

	for (i = 0; i < r->nhits && i < RC_MAX_HITS; i++) {
		const rc_hit *h = &r->hits[i];
		if (isbad(h->t) || isbad(h->t_err))
			return "h->t or h->t_err";
		for (j = 0; j < 3; j++)
			if (isbad(h->point[j]) || isbad(h->normal[j]) ||
			    isbad(h->bary[j]))
				return "h->point[j] or h->normal[j] or h->bary[j]";
	}
	switch (prim) {
	case P_SPHERE: case P_CYL: {
		const rc_quad_steps *q = prim == P_SPHERE ? &r->steps.sphere :
		    &r->steps.cylinder.q;
		const double *v[] = {&q->a, &q->b, &q->c, &q->b2, &q->ac4,
		    &q->disc, &q->disc_err, &q->f[0], &q->f[1], &q->f[2]};
		for (i = 0; i < (int)(sizeof v / sizeof v[0]); i++)
			if (isbad(*v[i]))
				return "quad steps a, b, c, b2, ac4, disc, disc_err or f";
		if (prim == P_CYL) {
			const rc_cylinder_steps *c = &r->steps.cylinder;
			if (isbad(c->dw) || isbad(c->fw) || isbad(c->w[0]) ||
			    isbad(c->w[1]) || isbad(c->w[2]))
				return "c->dw or c->fw or c->w[0] or c->w[1] or c->w[2]";
		}
		break;
	}
	case P_PLANE:
		if (isbad(r->steps.plane.D) || isbad(r->steps.plane.num) ||
		    isbad(r->steps.plane.den) || isbad(r->steps.plane.t))
			return "plane steps D, num, den or t";
		break;
	case P_BOX:
		for (i = 0; i < 3; i++) {
			const rc_slab *s = &r->steps.box.slab[i];
			if (isbad(s->t_at_min) || isbad(s->t_at_max) ||
			    isbad(s->t_near) || isbad(s->t_far))
				return "s->t_at_min or s->t_at_max or s->t_near or s->t_far";
		}
		if (isbad(r->steps.box.tmin) || isbad(r->steps.box.tmax))
			return "r->steps.box.tmin or r->steps.box.tmax";
		break;
	case P_TRI: {
		const rc_triangle_steps *t = &r->steps.triangle;
		if (isbad(t->num) || isbad(t->den) || isbad(t->D))
			return "t->num or t->den or t->D";
		for (i = 0; i < 3; i++)
			if (isbad(t->normal[i]) || isbad(t->dots[i]))
				return "t->normal[i] or t->dots[i]";
		if (r->kase != RC_CASE_PARALLEL) {
			if (isbad(t->t))
				return "t->t";
			for (i = 0; i < 3; i++)
				if (isbad(t->bary[i]) || isbad(t->p[i]))
					return "t->bary[i] or t->p[i]";
		}
		break;
	}
	}
	return NULL;
}

static int
res_nan(const rc_result *r, int prim)
{
	return res_nan_field(r, prim) != NULL;
}

static void
fam_nan(fam *F, const rc_result *r, int prim, const char *id,
    const char *inputs)
{
	const char *f = res_nan_field(r, prim);

	if (f != NULL) {
		if (F->nan++ == 0)
			snprintf(F->nan_first, sizeof F->nan_first, "%s (%s) %s",
			    id, f, inputs);
	}
}

/* error bound of one hit against the reference value */
/*
 * Error bound of one hit against the reference value want, itself known
 * to within referr: a violation is counted only when it is certain.
 */
static void
fam_eb(fam *F, const rc_hit *h, ref_q want, ref_q referr, const char *id,
    const char *inputs)
{
	ref_q diff = ref_fabsq((ref_q)h->t - want);
	int bad;

	F->eb_n++;
	if (h->t_err > 0)
		bad = !(diff <= (ref_q)h->t_err + referr);
	else
		bad = diff > referr;
	if (bad && F->eb_bad++ == 0)
		snprintf(F->eb_first, sizeof F->eb_first,
		    "%s %s t=%a t_err=%a |t-ref|=%La", id, inputs, h->t,
		    h->t_err, (long double)diff);
}

/* ------------------------------------------------------------------ */
/* Formatting */

static int
fmt3(char *b, size_t n, const char *name, const double v[3])
{
	return snprintf(b, n, "%s=(%a,%a,%a) ", name, v[0], v[1], v[2]);
}

static void
fmt_ray(char *b, size_t n, const rc_ray *ray)
{
	int k = fmt3(b, n, "o", ray->o);
	fmt3(b + k, n - (size_t)k, "d", ray->d);
}

static void
mkray(rc_ray *ray, const double o[3], const double d[3])
{
	memset(ray, 0, sizeof *ray);
	memcpy(ray->o, o, sizeof ray->o);
	memcpy(ray->d, d, sizeof ray->d);
	ray->dim = 3;
	ray->tmax = INFINITY;
}

/* ------------------------------------------------------------------ */
/* Quadratic primitives against ref_quad */

/*
 * Compare a sphere/infinite-cylinder result with the reference.
 * Returns -1 skipped, 0 agreement, 1 wrong (verdict/count/t beyond tol).
 * The largest ulp distance over the compared roots goes to *umax; *mrg
 * is 1 when two roots that round to one double were reported once.
 * Every sign is exact since 0.2 (RC_FLAG_AMBIGUOUS is gone), so every
 * case is compared: none is set aside as undecided near a tangent.
 */
static int
cmp_quad(int prim, const rc_result *res, int st, const ref_quad *ref,
    double tol, double *umax, int *mrg, char *why, size_t nwhy)
{
	int i;

	(void)prim;
	*umax = 0;
	*mrg = 0;
	why[0] = 0;
	if (ref->ill_case || ref->ill_t || ref->overflow)
		return -1;
	if (st != RC_OK) {
		snprintf(why, nwhy, "status %d", st);
		return 1;
	}
	if (ref->parallel) {
		if (res->kase != RC_CASE_PARALLEL || res->nhits != 0) {
			snprintf(why, nwhy, "want parallel, got case %d nhits "
			    "%d flags %#x", res->kase, res->nhits, res->flags);
			return 1;
		}
		return 0;
	}
	if (ref->n == 0) {
		if (res->kase != RC_CASE_NONE || res->nhits != 0 || res->hit) {
			snprintf(why, nwhy, "want none, got case %d nhits %d "
			    "hit %d flags %#x", res->kase, res->nhits, res->hit,
			    res->flags);
			return 1;
		}
		return 0;
	}
	if (res->kase == RC_CASE_TWO && res->nhits == 1 &&
	    ref->t[0] == ref->t[1]) {
		/* two roots that round to one double, reported once */
		double u = check_ulps(res->hits[0].t, ref->t[0]);
		*umax = u;
		*mrg = 1;
		snprintf(why, nwhy, "t got %a want %a (%.0f ulp), merged",
		    res->hits[0].t, ref->t[0], u);
		return u > tol;
	}
	if (res->kase != RC_CASE_TWO || res->nhits != 2) {
		snprintf(why, nwhy, "want two (t %a %a), got case %d nhits %d "
		    "flags %#x", ref->t[0], ref->t[1], res->kase, res->nhits,
		    res->flags);
		return 1;
	}
	{
		int want_hit = ref->tq[1] >= 0;
		int want_near = ref->tq[0] >= 0 ? 0 : want_hit ? 1 : -1;
		int k = 0;
		for (i = 0; i < 2; i++) {
			double u = check_ulps(res->hits[i].t, ref->t[i]);
			if (u > *umax)
				*umax = u;
			k += snprintf(why + k, nwhy - (size_t)k,
			    "t%d got %a want %a (%.0f ulp) ", i,
			    res->hits[i].t, ref->t[i], u);
		}
		if (res->hit != want_hit || res->nearest != want_near) {
			snprintf(why + k, nwhy - (size_t)k, "hit %d nearest %d"
			    " want %d %d", res->hit, res->nearest, want_hit,
			    want_near);
			return 1;
		}
		if (*umax > tol)
			return 1;
	}
	return 0;
}

/* one default-method check line for a quadratic case */
static void
check_quad_case(fam *F, int prim, const char *id, const char *inputs,
    const rc_result *res, int st, const ref_quad *ref)
{
	double u;
	int mrg, rc, i;
	char why[400], buf[1200];

	fam_nan(F, res, prim, id, inputs);
	rc = cmp_quad(prim, res, st, ref, 4, &u, &mrg, why, sizeof why);
	if (rc < 0) {
		F->skipped++;
		return;
	}
	F->cases++;
	merged += mrg;
	note_worst(prim, 0, u, id);
	if (rc == 0) {
		if (mrg) {	/* merged double root: the nearer one */
			ref_q d0 = ref_fabsq((ref_q)res->hits[0].t -
			    ref->tq[0]);
			ref_q d1 = ref_fabsq((ref_q)res->hits[0].t -
			    ref->tq[1]);
			i = d1 < d0;
			fam_eb(F, &res->hits[0], ref->tq[i], ref->tq_err[i], id,
			    inputs);
		} else
			for (i = 0; i < res->nhits && ref->n == 2; i++)
				fam_eb(F, &res->hits[i], ref->tq[i],
				    ref->tq_err[i], id, inputs);
	}
	snprintf(buf, sizeof buf, "%s: %s", inputs, why);
	check_report(rc == 0, id, "verdict as reference, t within 4 ulp",
	    buf);
}

/* textbook statistics only: is the textbook answer wrong? */
static int
textbook_quad(int prim, const char *id, const rc_result *res, int st,
    const ref_quad *ref, double *uerr)
{
	double u;
	int mrg, rc;
	char why[400];

	rc = cmp_quad(prim, res, st, ref, 4, &u, &mrg, why, sizeof why);
	*uerr = u;
	if (rc < 0)
		return -1;
	total_tb[prim]++;
	if (rc == 0 || (rc == 1 && res->kase == RC_CASE_TWO &&
	    ref->n == 2 && res->nhits == 2))
		note_worst(prim, 1, u, id);
	if (rc == 1 && !(res->kase == RC_CASE_TWO && ref->n == 2 &&
	    res->nhits == 2)) {
		wrong_tb[prim]++;
		*uerr = INFINITY;
	}
	return rc;
}

static void
sphere_inputs(char *b, size_t n, const rc_ray *ray, const rc_sphere *s)
{
	int k;

	fmt_ray(b, n, ray);
	k = (int)strlen(b);
	k += fmt3(b + k, n - (size_t)k, "c", s->c);
	snprintf(b + k, n - (size_t)k, "r=%a", s->r);
}

static void
cyl_inputs(char *b, size_t n, const rc_ray *ray, const rc_cylinder *cy)
{
	int k;

	fmt_ray(b, n, ray);
	k = (int)strlen(b);
	k += fmt3(b + k, n - (size_t)k, "c", cy->c);
	k += fmt3(b + k, n - (size_t)k, "axis", cy->axis);
	snprintf(b + k, n - (size_t)k, "r=%a h=%a%s", cy->r, cy->h, cy->open ?
	    " caps=no" : "");
}

/* run the default method on a sphere case and check it */
static void
sphere_case(fam *F, const char *id, const double o[3], const double d[3],
    const double c[3], double r)
{
	rc_ray ray;
	rc_sphere s;
	rc_result res;
	ref_quad ref;
	char in[400];
	int st;

	mkray(&ray, o, d);
	memset(&s, 0, sizeof s);
	memcpy(s.c, c, sizeof s.c);
	s.r = r;
	st = rc_ray_sphere(&ray, &s, NE, RC_METHOD_STABLE, &res);
	ref_sphere(o, d, c, r, &ref);
	sphere_inputs(in, sizeof in, &ray, &s);
	check_quad_case(F, P_SPHERE, id, in, &res, st, &ref);
}

static void
cyl_case(fam *F, const char *id, const double o[3], const double d[3],
    const double c[3], const double w[3], double r)
{
	rc_ray ray;
	rc_cylinder cy;
	rc_result res;
	ref_quad ref;
	char in[500];
	int st;

	mkray(&ray, o, d);
	memset(&cy, 0, sizeof cy);
	memcpy(cy.c, c, sizeof cy.c);
	memcpy(cy.axis, w, sizeof cy.axis);
	cy.r = r;
	cy.h = 0;
	st = rc_ray_cylinder(&ray, &cy, NE, RC_METHOD_STABLE, &res);
	ref_cylinder(o, d, c, w, r, &ref);
	cyl_inputs(in, sizeof in, &ray, &cy);
	check_quad_case(F, P_CYL, id, in, &res, st, &ref);
}

/* ------------------------------------------------------------------ */
/* Reference self-test */

static void
test_ref(void)
{
	double o[3], d[3], c[3], w[3];
	ref_quad q;
	ref_q x;
	int i;

	x = ref_sqrtq(2);
	CHECK("stiff-ref-1.1", "sqrt(2)^2 = 2 to 2^-110",
	    ref_fabsq(x * x - 2) < (ref_q)0x1p-110);
	for (i = -4000; i <= 4000; i += 500) {
		char id[40];
		ref_q p = 1, s;
		int j;
		for (j = 0; j < (i < 0 ? -i : i); j++)
			p *= i < 0 ? (ref_q)0.5 : (ref_q)2;
		s = ref_sqrtq(p * 3);
		snprintf(id, sizeof id, "stiff-ref-1.%d", 2 + (i + 4000) / 500);
		CHECK(id, "sqrt(3*2^k)^2 over the exponent range",
		    ref_fabsq(s * s / p - 3) < (ref_q)0x1p-110);
	}
	ref_set3(o, 0, 0, -5);
	ref_set3(d, 0, 0, 1);
	ref_set3(c, 0, 0, 0);
	ref_sphere(o, d, c, 1, &q);
	CHECK("stiff-ref-2.1", "sphere o=(0,0,-5) d=(0,0,1) r=1: t=4,6",
	    q.n == 2 && !q.ill_case && !q.ill_t && q.t[0] == 4 &&
	    q.t[1] == 6);
	ref_set3(o, 0, 0, 1e12 + 1);
	ref_set3(d, 0, 0, -1);
	ref_sphere(o, d, c, 1e12, &q);
	CHECK("stiff-ref-2.2", "sphere r=1e12 o=(0,0,1e12+1): t=1, 2e12+1",
	    q.n == 2 && !q.ill_t && q.t[0] == 1 && q.t[1] == 2e12 + 1);
	ref_set3(o, 1, 0, -5);
	ref_set3(d, 0, 0, 1);
	ref_sphere(o, d, c, 1, &q);
	CHECK("stiff-ref-2.3", "exact tangent: reference flags ill_case",
	    q.ill_case && q.disc == 0);
	ref_set3(o, nextafter(1, 0), 0, -5);
	ref_sphere(o, d, c, 1, &q);
	CHECK("stiff-ref-2.4", "one ulp inside the tangent: two roots",
	    q.n == 2 && !q.ill_case);
	ref_set3(o, nextafter(1, 2), 0, -5);
	ref_sphere(o, d, c, 1, &q);
	CHECK("stiff-ref-2.5", "one ulp outside the tangent: none",
	    q.n == 0 && !q.ill_case);
	/* cylinder axis (0,1,1) radius 1 through 0: o=(1,0,-5) tangent */
	ref_set3(w, 0, 1, 1);
	ref_set3(o, -3, 0, 0);
	ref_set3(d, 1, 0, 0);
	ref_cylinder(o, d, c, w, 1, &q);
	CHECK("stiff-ref-3.1", "cylinder axis (0,1,1) r=1, ray along x "
	    "from -3: t=2,4", q.n == 2 && !q.ill_t && q.t[0] == 2 &&
	    q.t[1] == 4);
	ref_set3(o, 1, 0, -5);
	ref_set3(d, 0, 0, 1);
	ref_cylinder(o, d, c, w, 1, &q);
	CHECK("stiff-ref-3.2", "tilted tangent: disc exactly 0",
	    q.ill_case && q.disc == 0);
	ref_set3(d, 0, 2, 2);
	ref_cylinder(o, d, c, w, 1, &q);
	CHECK("stiff-ref-3.3", "parallel to the axis", q.parallel);
	{
		ref_plane_r p;
		double n[3] = {0, 0, 1e-300};
		ref_set3(o, 0, 0, -1);
		ref_set3(d, 1, 0, 1e-300);
		ref_plane(o, d, n, 0, &p);
		CHECK("stiff-ref-4.1", "plane: case one", p.kase == 1);
		check_ulp("stiff-ref-4.2", "plane: t = 1e300 within 1 ulp",
		    p.t, 1e300, 1);
	}
	{
		ref_box_r b;
		double mn[3] = {-1, -1, -1}, mx[3] = {1, 1, 1};
		ref_set3(o, 2, 0, 0);
		ref_set3(d, -1, 1, 1);
		ref_box(o, d, mn, mx, &b);
		CHECK("stiff-ref-5.1", "box: corner touch at t=1 is a hit",
		    b.kase == 0 && b.tmin == 1 && b.tmax == 1);
	}
	{
		ref_tri t;
		double A[3] = {0, 0, 0}, B[3] = {1, 0, 0}, C[3] = {0, 1, 0};
		ref_set3(o, 0.25, 0.25, -2);
		ref_set3(d, 0, 0, 0.5);
		ref_triangle(o, d, A, B, C, &t);
		CHECK("stiff-ref-6.1", "triangle: t=4, bary (.5,.25,.25)",
		    !t.ill && t.inside && t.t == 4 && t.bary[0] == 0.5 &&
		    t.bary[1] == 0.25 && t.bary[2] == 0.25);
	}
}

/* ------------------------------------------------------------------ */
/* Sphere families */

static void
test_sphere_far(void)
{
	fam F;
	int e, k;
	char id[64];

	fam_begin(&F, "sphere-far");
	ref_seed(1);
	for (e = 4; e <= 16; e++) {
		for (k = 0; k < 24; k++) {
			double o[3], u[3], c[3], d[3], R = pow(10, e);
			int i;
			ref_unitvec(o);
			ref_unitvec(u);
			for (i = 0; i < 3; i++)
				c[i] = o[i] + R * u[i];
			ref_aim(o, c, 1, ref_pick_s(k), d);
			ref_normalize(d);
			snprintf(id, sizeof id, "stiff-sphere-far-%d.%d",
			    e - 3, k + 1);
			sphere_case(&F, id, o, d, c, 1);
		}
	}
	fam_end(&F);
}

/* textbook demonstration at 1e8 */
static void
test_sphere_textbook(void)
{
	int k, n = 0, wrong = 0, huge = 0;
	char id[64], buf[200];
	double worstu = 0;

	ref_seed(2);
	for (k = 0; k < 400; k++) {
		double o[3], u[3], c[3], d[3], R = 1e8, uerr;
		rc_ray ray;
		rc_sphere s;
		rc_result res;
		ref_quad ref;
		int i, st, rc;
		ref_unitvec(o);
		ref_unitvec(u);
		for (i = 0; i < 3; i++)
			c[i] = o[i] + R * u[i];
		ref_aim(o, c, 1, ref_pick_s(k), d);
		ref_normalize(d);
		mkray(&ray, o, d);
		memset(&s, 0, sizeof s);
		memcpy(s.c, c, sizeof s.c);
		s.r = 1;
		st = rc_ray_sphere(&ray, &s, NE, RC_METHOD_TEXTBOOK, &res);
		ref_sphere(o, d, c, 1, &ref);
		snprintf(id, sizeof id, "stiff-sphere-tb-1.%d", k + 1);
		rc = textbook_quad(P_SPHERE, id, &res, st, &ref, &uerr);
		if (rc < 0)
			continue;
		n++;
		if (rc)
			wrong++;
		if (uerr > 1048576)
			huge++;
		if (uerr > worstu && isfinite(uerr))
			worstu = uerr;
	}
	printf("# sphere textbook at 1e8: %d of %d wrong (verdict or > 4 ulp)"
	    ", %d with verdict wrong or error > 2^20 ulp, worst finite %.3g "
	    "ulp\n", wrong, n, huge, worstu);
	snprintf(buf, sizeof buf, "only %d of %d textbook answers wrong by "
	    "> 2^20 ulp or in the verdict", huge, n);
	check_report(huge > 0, "stiff-sphere-tb-1.0",
	    "demonstration: textbook fails at distance 1e8", buf);
}

/*
 * A base sphere case at unit scale: sphere (c, r), o outside at a few
 * radii, d aimed at the silhouette, not unit length.
 */
static void
base_sphere(int k, double o[3], double d[3], double c[3], double *r)
{
	double u[3], dist;
	int i;

	ref_unitvec(c);
	ref_scale3(c, ref_urange(0, 2));
	*r = ref_urange(0.5, 2);
	dist = *r * ref_urange(1.5, 6);
	ref_unitvec(u);
	for (i = 0; i < 3; i++)
		o[i] = c[i] + dist * u[i];
	ref_aim(o, c, *r, ref_pick_s(k), d);
	ref_scale3(d, ref_urange(0.5, 2));
}

static void
test_sphere_scaled(void)
{
	fam F;
	int g, k;
	char id[64];
	static const double huge[] = {1e200, 1e250, 1e300, 0x1p1000};
	static const double dirs[] = {1e-200, 1e200, 0x1p-1000, 0x1p1000};

	/* tiny spheres near the origin, rays from distance 1 */
	fam_begin(&F, "sphere-tiny");
	ref_seed(3);
	for (g = 0; g < 4; g++) {
		static const double rr[] = {1e-10, 1e-50, 1e-100, 1e-200};
		for (k = 0; k < 24; k++) {
			double o[3] = {0, 0, 0}, d[3], c[3], r = rr[g];
			double th = ref_urange(0, 6.283185307179586), s = ref_pick_s(k);
			int ax = k % 3, i;
			ref_unitvec(c);
			ref_scale3(c, r * ref_urange(0, 3));
			o[ax] = (k & 4 ? -1 : 1) * ref_urange(1, 2);
			/* aim laterally: the lateral offsets survive in d */
			for (i = 0; i < 3; i++)
				d[i] = c[i] - o[i];
			d[(ax + 1) % 3] += r * s * cos(th);
			d[(ax + 2) % 3] += r * s * sin(th);
			snprintf(id, sizeof id, "stiff-sphere-tiny-%d.%d",
			    g + 1, k + 1);
			sphere_case(&F, id, o, d, c, r);
		}
	}
	fam_end(&F);

	/* huge: coordinates and radius scaled to 1e200..1e300 */
	fam_begin(&F, "sphere-huge");
	ref_seed(4);
	for (g = 0; g < 4; g++)
		for (k = 0; k < 24; k++) {
			double o[3], d[3], c[3], r;
			base_sphere(k, o, d, c, &r);
			ref_scale3(o, huge[g]);
			ref_scale3(c, huge[g]);
			r *= huge[g];
			snprintf(id, sizeof id, "stiff-sphere-huge-%d.%d",
			    g + 1, k + 1);
			sphere_case(&F, id, o, d, c, r);
		}
	fam_end(&F);

	/* subnormal: everything (or all but d) scaled by 2^-1060 */
	fam_begin(&F, "sphere-sub");
	ref_seed(5);
	for (g = 0; g < 3; g++)
		for (k = 0; k < 24; k++) {
			double o[3], d[3], c[3], r;
			double sc = g == 2 ? 0x1p-1070 : 0x1p-1060;
			base_sphere(k, o, d, c, &r);
			ref_scale3(o, sc);
			ref_scale3(c, sc);
			r *= sc;
			if (g != 1)
				ref_scale3(d, sc);
			snprintf(id, sizeof id, "stiff-sphere-sub-%d.%d",
			    g + 1, k + 1);
			sphere_case(&F, id, o, d, c, r);
		}
	fam_end(&F);

	/* direction lengths 1e-200 and 1e200: t scales inversely */
	fam_begin(&F, "sphere-dir");
	ref_seed(6);
	for (g = 0; g < 4; g++)
		for (k = 0; k < 24; k++) {
			double o[3], d[3], c[3], r;
			base_sphere(k, o, d, c, &r);
			ref_scale3(d, dirs[g]);
			snprintf(id, sizeof id, "stiff-sphere-dir-%d.%d",
			    g + 1, k + 1);
			sphere_case(&F, id, o, d, c, r);
		}
	fam_end(&F);
}

/* exact expected roots t0 < t1 (two), for hand-derived cases */
static void
check_exact2(fam *F, int prim, const char *id, const char *inputs,
    const rc_result *res, int st, double t0, double t1)
{
	char buf[900];
	int ok;

	fam_nan(F, res, prim, id, inputs);
	F->cases++;
	ok = st == RC_OK && res->kase == RC_CASE_TWO && res->nhits == 2 &&
	    check_ulps(res->hits[0].t, t0) <= 4 &&
	    check_ulps(res->hits[1].t, t1) <= 4;
	snprintf(buf, sizeof buf, "%s: status %d case %d nhits %d flags %#x"
	    " t got %a %a want %a %a (%.0f, %.0f ulp)", inputs, st, res->kase,
	    res->nhits, res->flags, res->hits[0].t, res->hits[1].t, t0, t1,
	    check_ulps(res->hits[0].t, t0), check_ulps(res->hits[1].t, t1));
	check_report(ok, id, "exact roots (hand-derived) within 4 ulp", buf);
	if (ok) {
		note_worst(prim, 0, fmax(check_ulps(res->hits[0].t, t0),
		    check_ulps(res->hits[1].t, t1)), id);
		fam_eb(F, &res->hits[0], t0, 0, id, inputs);
		fam_eb(F, &res->hits[1], t1, 0, id, inputs);
	}
}

static void
check_exact1(fam *F, int prim, const char *id, const char *inputs,
    const rc_result *res, int st, double t0)
{
	char buf[900];
	int ok;

	fam_nan(F, res, prim, id, inputs);
	F->cases++;
	ok = st == RC_OK && res->kase == RC_CASE_ONE && res->nhits >= 1 &&
	    check_ulps(res->hits[0].t, t0) <= 4 &&
	    (res->nhits == 1 || check_ulps(res->hits[1].t, t0) <= 4);
	snprintf(buf, sizeof buf, "%s: status %d case %d nhits %d flags %#x"
	    " t got %a want %a (%.0f ulp)", inputs, st, res->kase, res->nhits,
	    res->flags, res->hits[0].t, t0, check_ulps(res->hits[0].t, t0));
	check_report(ok, id, "exact tangent: case ONE, t within 4 ulp", buf);
}

static void
test_sphere_surface(void)
{
	fam F;
	int k, j;
	char id[64], in[400];
	rc_ray ray;
	rc_sphere s;
	rc_result res;
	int st;

	fam_begin(&F, "sphere-surf");
	/* 1.1: the brief's case */
	{
		double o[3] = {0, 0, 1e12 + 1}, d[3] = {0, 0, -1};
		mkray(&ray, o, d);
		memset(&s, 0, sizeof s);
		ref_set3(s.c, 0, 0, 0);
		s.r = 1e12;
		st = rc_ray_sphere(&ray, &s, NE, RC_METHOD_STABLE, &res);
		sphere_inputs(in, sizeof in, &ray, &s);
		check_exact2(&F, P_SPHERE, "stiff-sphere-surf-1.1", in, &res, st,
		    1, 2e12 + 1);
	}
	/* 1.x: r = 2^k, o = (0,0,2^k + m): t = m, 2^(k+1) + m */
	for (k = 10, j = 2; k <= 50; k += 5, j++) {
		double r = ldexp(1, k), m = (double)(j * 7 - 3);
		double o[3] = {0, 0, r + m}, d[3] = {0, 0, -1};
		int ax = j % 3;
		if (ax) {	/* rotate the axes */
			ref_set3(o, 0, 0, 0);
			ref_set3(d, 0, 0, 0);
			o[ax] = r + m;
			d[ax] = -1;
		}
		mkray(&ray, o, d);
		memset(&s, 0, sizeof s);
		ref_set3(s.c, 0, 0, 0);
		s.r = r;
		st = rc_ray_sphere(&ray, &s, NE, RC_METHOD_STABLE, &res);
		sphere_inputs(in, sizeof in, &ray, &s);
		snprintf(id, sizeof id, "stiff-sphere-surf-1.%d", j);
		check_exact2(&F, P_SPHERE, id, in, &res, st, m, 2 * r + m);
	}
	/* 2.x: origin on the surface: o = k(3,4,0), d = -(3,4,0): t = 0, 2k
	   3.x: just off: o = (k+1)(3,4,0): t = 1, 2k+1
	   4.x: r = 5k, o = (3k, 0, z0), d = (0,0,-1): t = z0 - 4k, z0 + 4k */
	for (j = 0; j < 16; j++) {
		double kk = j < 8 ? ldexp(1, 10 + 5 * j) :
		    pow(10, (double)(j - 4));	/* 1e4..1e11, exact */
		double o[3], d[3], z0 = 3 * kk + 7;
		memset(&s, 0, sizeof s);
		ref_set3(s.c, 0, 0, 0);
		s.r = 5 * kk;
		ref_set3(o, 3 * kk, 4 * kk, 0);
		ref_set3(d, -3, -4, 0);
		mkray(&ray, o, d);
		st = rc_ray_sphere(&ray, &s, NE, RC_METHOD_STABLE, &res);
		sphere_inputs(in, sizeof in, &ray, &s);
		snprintf(id, sizeof id, "stiff-sphere-surf-2.%d", j + 1);
		check_exact2(&F, P_SPHERE, id, in, &res, st, 0, 2 * kk);
		ref_set3(o, 3 * (kk + 1), 4 * (kk + 1), 0);
		mkray(&ray, o, d);
		st = rc_ray_sphere(&ray, &s, NE, RC_METHOD_STABLE, &res);
		sphere_inputs(in, sizeof in, &ray, &s);
		snprintf(id, sizeof id, "stiff-sphere-surf-3.%d", j + 1);
		check_exact2(&F, P_SPHERE, id, in, &res, st, 1, 2 * kk + 1);
		ref_set3(o, 3 * kk, 0, z0);
		ref_set3(d, 0, 0, -1);
		mkray(&ray, o, d);
		st = rc_ray_sphere(&ray, &s, NE, RC_METHOD_STABLE, &res);
		sphere_inputs(in, sizeof in, &ray, &s);
		snprintf(id, sizeof id, "stiff-sphere-surf-4.%d", j + 1);
		check_exact2(&F, P_SPHERE, id, in, &res, st, z0 - 4 * kk,
		    z0 + 4 * kk);
	}
	/* 5.x: origin rounded onto a huge sphere, random directions */
	ref_seed(7);
	for (k = 0; k < 48; k++) {
		double o[3], d[3], c[3], r = k < 24 ? 1e12 : 0x1p60;
		ref_unitvec(c);
		ref_scale3(c, ref_urange(0, 1e3));
		ref_unitvec(o);
		ref_scale3(o, r);
		o[0] += c[0];
		o[1] += c[1];
		o[2] += c[2];
		ref_unitvec(d);
		snprintf(id, sizeof id, "stiff-sphere-surf-5.%d", k + 1);
		sphere_case(&F, id, o, d, c, r);
	}
	fam_end(&F);
}

static void
test_sphere_tangent(void)
{
	fam F;
	int j, k;
	char id[64], in[400];
	rc_ray ray;
	rc_sphere s;
	rc_result res;
	int st;

	fam_begin(&F, "sphere-tan");
	/* 1.x: o = 2^a (1,0,-5), d = 2^b (0,0,1), r = 2^a: t = 5*2^(a-b);
	   and axis permutations */
	for (j = 0; j < 12; j++) {
		int a = (j * 37) % 200 - 100, b = (j * 53) % 100 - 50;
		double o[3] = {0, 0, 0}, d[3] = {0, 0, 0};
		int p = j % 3, q = (j + 1) % 3;
		o[p] = ldexp(j & 1 ? -1 : 1, a);
		o[q] = ldexp(-5, a);
		d[q] = ldexp(1, b);
		mkray(&ray, o, d);
		memset(&s, 0, sizeof s);
		ref_set3(s.c, 0, 0, 0);
		s.r = ldexp(1, a);
		st = rc_ray_sphere(&ray, &s, NE, RC_METHOD_STABLE, &res);
		sphere_inputs(in, sizeof in, &ray, &s);
		snprintf(id, sizeof id, "stiff-sphere-tan-1.%d", j + 1);
		check_exact1(&F, P_SPHERE, id, in, &res, st, ldexp(5, a - b));
	}
	/* 2.x: Pythagorean: r = 5k, o = (3k, 4k, -L) + c, d = (0,0,1):
	   tangent at t = L */
	for (j = 0; j < 12; j++) {
		double kk = ldexp(1, 3 * j) * 3, L = 1000 + j;
		double cc[3] = {j * 16.0, -j * 8.0, 2.0 * j};
		double o[3] = {3 * kk + cc[0], 4 * kk + cc[1], -L + cc[2]};
		double d[3] = {0, 0, 1};
		mkray(&ray, o, d);
		memset(&s, 0, sizeof s);
		memcpy(s.c, cc, sizeof s.c);
		s.r = 5 * kk;
		st = rc_ray_sphere(&ray, &s, NE, RC_METHOD_STABLE, &res);
		sphere_inputs(in, sizeof in, &ray, &s);
		snprintf(id, sizeof id, "stiff-sphere-tan-2.%d", j + 1);
		check_exact1(&F, P_SPHERE, id, in, &res, st, L);
	}
	/* 3.x: near tangents: the tangent origins of 1.x/2.x moved by one
	   ulp on either side in each coordinate (and d by one ulp) */
	ref_seed(8);
	for (j = 0, k = 0; j < 12; j++) {
		double kk = ldexp(1, 3 * j) * 3;
		int side, comp;
		for (comp = 0; comp < 3; comp++)
			for (side = 0; side < 2; side++) {
				double o[3] = {3 * kk, 4 * kk, -1000};
				double d[3] = {0, 0, 1}, c[3] = {0, 0, 0};
				if (comp < 2)
					o[comp] = nextafter(o[comp],
					    side ? INFINITY : 0);
				else
					d[j % 2] = side ? 0x1p-60 : -0x1p-60;
				snprintf(id, sizeof id,
				    "stiff-sphere-tan-3.%d", ++k);
				sphere_case(&F, id, o, d, c, 5 * kk);
			}
	}
	fam_end(&F);
}

/* ------------------------------------------------------------------ */
/* Cylinder families */

static void
test_cylinder(void)
{
	fam F;
	int e, k, g, j;
	char id[64], in[500];
	rc_ray ray;
	rc_cylinder cy;
	rc_result res;
	int st;

	fam_begin(&F, "cyl-far");
	ref_seed(11);
	for (g = 0; g < 2; g++)
		for (e = 4; e <= 16; e += 2)
			for (k = 0; k < 16; k++) {
				double o[3], d[3], c[3], w[3], r;
				ref_aim_cylinder(ref_pick_s(k), g, pow(10, e),
				    o, d, c, w, &r);
				snprintf(id, sizeof id, "stiff-cyl-far-%d.%d",
				    g * 10 + (e - 2) / 2, k + 1);
				cyl_case(&F, id, o, d, c, w, r);
			}
	fam_end(&F);

	/* textbook demonstration at 1e8 */
	{
		int n = 0, huge = 0;
		char buf[200];
		ref_seed(12);
		for (k = 0; k < 400; k++) {
			double o[3], d[3], c[3], w[3], r, uerr;
			ref_quad ref;
			int rc;
			ref_aim_cylinder(ref_pick_s(k), k & 1, 1e8,
			    o, d, c, w, &r);
			mkray(&ray, o, d);
			memset(&cy, 0, sizeof cy);
			memcpy(cy.c, c, sizeof cy.c);
			memcpy(cy.axis, w, sizeof cy.axis);
			cy.r = r;
			cy.h = 0;
			st = rc_ray_cylinder(&ray, &cy, NE, RC_METHOD_TEXTBOOK,
			    &res);
			ref_cylinder(o, d, c, w, r, &ref);
			snprintf(id, sizeof id, "stiff-cyl-tb-1.%d", k + 1);
			rc = textbook_quad(P_CYL, id, &res, st, &ref, &uerr);
			if (rc < 0)
				continue;
			n++;
			if (uerr > 1048576)
				huge++;
		}
		printf("# cylinder textbook at 1e8: %d of %d with verdict "
		    "wrong or error > 2^20 ulp\n", huge, n);
		snprintf(buf, sizeof buf, "only %d of %d wrong", huge, n);
		check_report(huge > 0, "stiff-cyl-tb-1.0",
		    "demonstration: textbook fails at distance 1e8", buf);
	}

	fam_begin(&F, "cyl-scaled");
	ref_seed(13);
	for (g = 0; g < 10; g++)
		for (k = 0; k < 16; k++) {
			static const double sc[] = {1e-10, 1e-100, 1e-200,
			    1e200, 1e250, 1e300, 0x1p-1060, 0x1p-1060,
			    1e-200, 1e200};
			double o[3], d[3], c[3], w[3], r;
			ref_aim_cylinder(ref_pick_s(k), k & 1, 0,
			    o, d, c, w, &r);
			if (g < 8) {	/* positions and radius */
				ref_scale3(o, sc[g]);
				ref_scale3(c, sc[g]);
				r *= sc[g];
			}
			if (g == 6 || g >= 8)	/* direction */
				ref_scale3(d, sc[g]);
			if (g == 2 && (k & 2))	/* axis length too */
				ref_scale3(w, 1e-200);
			if (g == 5 && (k & 2))
				ref_scale3(w, 1e200);
			snprintf(id, sizeof id, "stiff-cyl-scaled-%d.%d",
			    g + 1, k + 1);
			cyl_case(&F, id, o, d, c, w, r);
		}
	fam_end(&F);

	fam_begin(&F, "cyl-exact");
	/* 1.x: origin on the surface, axis z: r = 5k, o = (3k,4k,z),
	   d = (-3,-4,dz): t = 0, 2k; 2.x: just off: o = (k+1)(3,4) */
	for (j = 0; j < 12; j++) {
		double kk = ldexp(1, 4 * j + 2), o[3], d[3];
		memset(&cy, 0, sizeof cy);
		ref_set3(cy.c, 0, 0, 0);
		ref_set3(cy.axis, 0, 0, j & 1 ? -2 : 1);
		cy.r = 5 * kk;
		cy.h = 0;
		ref_set3(o, 3 * kk, 4 * kk, j * 3.0);
		ref_set3(d, -3, -4, j - 5.0);
		mkray(&ray, o, d);
		st = rc_ray_cylinder(&ray, &cy, NE, RC_METHOD_STABLE, &res);
		cyl_inputs(in, sizeof in, &ray, &cy);
		snprintf(id, sizeof id, "stiff-cyl-exact-1.%d", j + 1);
		check_exact2(&F, P_CYL, id, in, &res, st, 0, 2 * kk);
		ref_set3(o, 3 * (kk + 1), 4 * (kk + 1), j * 3.0);
		mkray(&ray, o, d);
		st = rc_ray_cylinder(&ray, &cy, NE, RC_METHOD_STABLE, &res);
		cyl_inputs(in, sizeof in, &ray, &cy);
		snprintf(id, sizeof id, "stiff-cyl-exact-2.%d", j + 1);
		check_exact2(&F, P_CYL, id, in, &res, st, 1, 2 * kk + 1);
	}
	/* 3.x: tilted axis (0,1,1) through 0, r = 1: ray along x from
	   (-3*2^a, 0, 0): |p x w|^2/|w|^2 = x^2 -> t = 2, 4 (scaled) */
	for (j = 0; j < 8; j++) {
		int a = j * 20 - 80;
		double o[3] = {ldexp(-3, a), 0, 0}, d[3] = {ldexp(1, a), 0, 0};
		memset(&cy, 0, sizeof cy);
		ref_set3(cy.c, 0, 0, 0);
		ref_set3(cy.axis, 0, ldexp(1, -a), ldexp(1, -a));
		cy.r = ldexp(1, a);
		cy.h = 0;
		mkray(&ray, o, d);
		st = rc_ray_cylinder(&ray, &cy, NE, RC_METHOD_STABLE, &res);
		cyl_inputs(in, sizeof in, &ray, &cy);
		snprintf(id, sizeof id, "stiff-cyl-exact-3.%d", j + 1);
		check_exact2(&F, P_CYL, id, in, &res, st, 2, 4);
	}
	fam_end(&F);

	fam_begin(&F, "cyl-tan");
	/* 1.x: axis z, o = (5k, -L, z0), d = (0, 1, dz): tangent at t = L;
	   2.x: axis (0,1,1), o = 2^a (1, 0, -5), d = (0,0,1): t = 5*2^a */
	for (j = 0; j < 10; j++) {
		double kk = ldexp(1, 5 * j - 20), L = 100.0 + j;
		double o[3] = {5 * kk, -L, j * 1.0}, d[3] = {0, 1, j - 4.0};
		memset(&cy, 0, sizeof cy);
		ref_set3(cy.c, 0, 0, 0);
		ref_set3(cy.axis, 0, 0, 1);
		cy.r = 5 * kk;
		cy.h = 0;
		mkray(&ray, o, d);
		st = rc_ray_cylinder(&ray, &cy, NE, RC_METHOD_STABLE, &res);
		cyl_inputs(in, sizeof in, &ray, &cy);
		snprintf(id, sizeof id, "stiff-cyl-tan-1.%d", j + 1);
		check_exact1(&F, P_CYL, id, in, &res, st, L);
	}
	for (j = 0; j < 10; j++) {
		int a = j * 30 - 150;
		double o[3] = {ldexp(1, a), 0, ldexp(-5, a)}, d[3] = {0, 0, 1};
		memset(&cy, 0, sizeof cy);
		ref_set3(cy.c, 0, 0, 0);
		ref_set3(cy.axis, 0, 3, 3);
		cy.r = ldexp(1, a);
		cy.h = 0;
		mkray(&ray, o, d);
		st = rc_ray_cylinder(&ray, &cy, NE, RC_METHOD_STABLE, &res);
		cyl_inputs(in, sizeof in, &ray, &cy);
		snprintf(id, sizeof id, "stiff-cyl-tan-2.%d", j + 1);
		check_exact1(&F, P_CYL, id, in, &res, st, ldexp(5, a));
		/* 3.x: one ulp either side */
		{
			double w[3] = {0, 3, 3}, c[3] = {0, 0, 0}, o2[3];
			memcpy(o2, o, sizeof o2);
			o2[0] = nextafter(o[0], 0);
			snprintf(id, sizeof id, "stiff-cyl-tan-3.%d", 2 * j + 1);
			cyl_case(&F, id, o2, d, c, w, ldexp(1, a));
			o2[0] = nextafter(o[0], INFINITY);
			snprintf(id, sizeof id, "stiff-cyl-tan-3.%d", 2 * j + 2);
			cyl_case(&F, id, o2, d, c, w, ldexp(1, a));
		}
	}
	fam_end(&F);

	/* parallel rays: d an exact multiple of the axis */
	fam_begin(&F, "cyl-par");
	ref_seed(14);
	for (j = 0; j < 24; j++) {
		double w[3], o[3], d[3], c[3] = {0, 0, 0};
		int i;
		if (j < 8)
			ref_set3(w, 0, 0, 1);
		else
			ref_set3(w, (double)(j % 5 + 1), -(double)(j % 3),
			    (double)(j % 7 - 3));
		for (i = 0; i < 3; i++)
			d[i] = w[i] * ldexp(j & 1 ? -1 : 1, j * 7 - 80);
		ref_unitvec(o);
		ref_scale3(o, ref_urange(0, 4));
		snprintf(id, sizeof id, "stiff-cyl-par-1.%d", j + 1);
		cyl_case(&F, id, o, d, c, w, 1.5);
	}
	fam_end(&F);

	/* finite capped cylinders */
	fam_begin(&F, "cyl-cap");
	{
		struct {
			double o[3], d[3];
			int n;
			double t[2];
			int kase;
		} cs[] = {
			{{0.5, 0, -5}, {0, 0, 1}, 2, {5, 7}, RC_CASE_PARALLEL},
			{{0, 0.25, 9}, {0, 0, -2}, 2, {3.5, 4.5},
			    RC_CASE_PARALLEL},
			{{0, 0, -1}, {0.25, 0, 1}, 2, {1, 3}, -1},
			{{-2, 0, 1}, {1, 0, 0}, 2, {1, 3}, RC_CASE_TWO},
			{{-2, 0, 3}, {1, 0, 0}, 0, {0, 0}, -1},
			{{1.5, 0, -5}, {0, 0, 1}, 0, {0, 0}, RC_CASE_PARALLEL},
			{{-0.5, 0, -2}, {0.5, 0, 1}, 2, {2, 3}, -1},
		};
		for (j = 0; j < (int)(sizeof cs / sizeof cs[0]); j++) {
			char buf[900];
			int ok, i;
			double uw = 0;
			memset(&cy, 0, sizeof cy);
			ref_set3(cy.c, 0, 0, 0);
			ref_set3(cy.axis, 0, 0, 4);
			cy.r = 1;
			cy.h = 2;
			mkray(&ray, cs[j].o, cs[j].d);
			st = rc_ray_cylinder(&ray, &cy, NE, RC_METHOD_STABLE, &res);
			cyl_inputs(in, sizeof in, &ray, &cy);
			snprintf(id, sizeof id, "stiff-cyl-cap-1.%d", j + 1);
			fam_nan(&F, &res, P_CYL, id, in);
			F.cases++;
			ok = st == RC_OK && res.nhits == cs[j].n &&
			    (cs[j].kase < 0 || res.kase == cs[j].kase);
			for (i = 0; ok && i < cs[j].n; i++) {
				double u = check_ulps(res.hits[i].t, cs[j].t[i]);
				uw = fmax(uw, u);
				ok = u <= 4;
			}
			snprintf(buf, sizeof buf, "%s: status %d case %d nhits "
			    "%d t %a %a want n=%d %a %a case %d", in, st,
			    res.kase, res.nhits, res.hits[0].t, res.hits[1].t,
			    cs[j].n, cs[j].t[0], cs[j].t[1], cs[j].kase);
			check_report(ok, id, "capped cylinder: hits (caps and "
			    "side) as derived by hand", buf);
			if (ok)
				note_worst(P_CYL, 0, uw, id);
		}
	}
	/*
	 * 2.x: random tilted capped cylinders against ref_cylinder_finite;
	 * then the same rays (the same seed) against open ones, caps=no.
	 */
	for (k = 0; k < 240; k++) {
		int open = k >= 120;
		double o[3], d[3], c[3], w[3], r, h;
		ref_fcyl fr;
		char buf[1200];
		int ok, i, n = 0;
		double uw = 0;

		if (k % 120 == 0)
			ref_seed(15);
		h = ref_urange(0.5, 4);
		ref_aim_cylinder(ref_pick_s(k), 1, 0, o, d, c, w, &r);
		if (k % 3 == 0) {	/* aim at a cap instead */
			double wu[3], e1[3], e2[3], th = ref_urange(0, 6.3);
			double rho = r * (k % 2 ? ref_urange(0, 0.99) :
			    ref_urange(1.01, 1.3)), cap = k % 4 ? 0 : h;
			memcpy(wu, w, sizeof wu);
			ref_normalize(wu);
			ref_perp(wu, e1, e2);
			for (i = 0; i < 3; i++)
				d[i] = c[i] + cap * wu[i] + rho * (cos(th) *
				    e1[i] + sin(th) * e2[i]) - o[i];
			if (k % 6 == 0)	/* start above the cap */
				for (i = 0; i < 3; i++) {
					o[i] = c[i] + (h + 3) * wu[i] + 0.3 *
					    e1[i];
					d[i] = c[i] + cap * wu[i] + rho *
					    (cos(th) * e1[i] + sin(th) *
					    e2[i]) - o[i];
				}
		}
		mkray(&ray, o, d);
		memset(&cy, 0, sizeof cy);
		memcpy(cy.c, c, sizeof cy.c);
		memcpy(cy.axis, w, sizeof cy.axis);
		cy.r = r;
		cy.h = h;
		cy.open = open;
		st = rc_ray_cylinder(&ray, &cy, NE, RC_METHOD_STABLE, &res);
		ref_cylinder_finite(o, d, c, w, r, h, open, &fr);
		cyl_inputs(in, sizeof in, &ray, &cy);
		snprintf(id, sizeof id, open ? "stiff-cyl-open-2.%d" :
		    "stiff-cyl-cap-2.%d", k % 120 + 1);
		fam_nan(&F, &res, P_CYL, id, in);
		if (fr.ill || fr.overflow) {
			F.skipped++;
			continue;
		}
		F.cases++;
		/* a line meets a convex solid in at most two points; a
		   single touching point may be reported once or twice */
		ok = st == RC_OK && res.nhits == fr.n;
		n = snprintf(buf, sizeof buf, "%s: status %d nhits %d want %d:",
		    in, st, res.nhits, fr.n);
		for (i = 0; i < fr.n && i < RC_MAX_HITS; i++) {
			double u = check_ulps(res.hits[i].t, fr.t[i]);
			uw = fmax(uw, u);
			n += snprintf(buf + n, sizeof buf - (size_t)n,
			    " t%d got %a want %a (%.0f ulp, part %d want %d)",
			    i, res.hits[i].t, fr.t[i], u, res.hits[i].part,
			    fr.part[i]);
			if (u > 4 || res.hits[i].part != fr.part[i])
				ok = 0;
		}
		if (ok && res.hit != (fr.n > 0 && fr.tq[fr.n - 1] >= 0))
			ok = 0;
		check_report(ok, id, open ? "open cylinder: hits as reference, "
		    "t within 4 ulp" : "capped cylinder: hits and parts as "
		    "reference, t within 4 ulp", buf);
		if (ok) {
			note_worst(P_CYL, 0, uw, id);
			for (i = 0; i < fr.n; i++)
				fam_eb(&F, &res.hits[i], fr.tq[i], fr.tq_err[i],
				    id, in);
		}
	}
	fam_end(&F);
}

/* ------------------------------------------------------------------ */
/* Planes */

static void
plane_inputs(char *b, size_t n, const rc_ray *ray, const rc_plane *pl)
{
	int k;

	fmt_ray(b, n, ray);
	k = (int)strlen(b);
	k += fmt3(b + k, n - (size_t)k, "n", pl->n);
	snprintf(b + k, n - (size_t)k, "D=%a", pl->D);
}

static void
plane_case(fam *F, const char *id, const double o[3], const double d[3],
    const double nn[3], double D, double tol)
{
	rc_ray ray;
	rc_plane pl;
	rc_result res;
	ref_plane_r ref;
	char in[400], buf[900];
	int st, ok;
	double u = 0;

	mkray(&ray, o, d);
	memset(&pl, 0, sizeof pl);
	memcpy(pl.n, nn, sizeof pl.n);
	pl.D = D;
	st = rc_ray_plane(&ray, &pl, NE, RC_METHOD_STABLE, &res);
	ref_plane(o, d, nn, D, &ref);
	plane_inputs(in, sizeof in, &ray, &pl);
	fam_nan(F, &res, P_PLANE, id, in);
	F->cases++;
	if (ref.kase == 1 && ref.overflow) {
		ok = st == RC_OK && (res.flags & RC_FLAG_OVERFLOW) &&
		    !res.hit && res.nhits == 0;
		snprintf(buf, sizeof buf, "%s: want overflow (t=%.3Lg), got "
		    "status %d flags %#x hit %d nhits %d t %a", in,
		    (long double)ref.tq, st, res.flags, res.hit, res.nhits,
		    res.hits[0].t);
		check_report(ok, id, "t beyond the double range: "
		    "RC_FLAG_OVERFLOW, no hit", buf);
		return;
	}
	if (ref.kase == 1) {
		u = check_ulps(res.hits[0].t, ref.t);
		ok = st == RC_OK && res.kase == RC_CASE_ONE &&
		    res.nhits == 1 && u <= tol &&
		    res.hit == (ref.tq >= 0);
	} else
		ok = st == RC_OK && res.kase == (ref.kase == 2 ?
		    RC_CASE_PARALLEL : RC_CASE_CONTAINED);
	snprintf(buf, sizeof buf, "%s: status %d case %d nhits %d hit %d "
	    "flags %#x t got %a want %a (%.0f ulp) want case %d", in, st,
	    res.kase, res.nhits, res.hit, res.flags, res.hits[0].t, ref.t, u,
	    ref.kase);
	check_report(ok, id, "plane: case as reference, t within 2 ulp", buf);
	if (ref.kase == 1 && res.nhits == 1)
		note_worst(P_PLANE, 0, u, id);
	if (ok && ref.kase == 1) {
		fam_eb(F, &res.hits[0], ref.tq, ref.tq_err, id, in);
	}
	if (ref.kase == 1) {	/* textbook statistics */
		rc_result tb;
		int s2 = rc_ray_plane(&ray, &pl, NE, RC_METHOD_TEXTBOOK, &tb);
		total_tb[P_PLANE]++;
		if (s2 == RC_OK && tb.kase == RC_CASE_ONE && tb.nhits == 1)
			note_worst(P_PLANE, 1, check_ulps(tb.hits[0].t, ref.t),
			    id);
		else
			wrong_tb[P_PLANE]++;
	}
}

static void
test_plane(void)
{
	fam F;
	int g, k;
	char id[64];

	fam_begin(&F, "plane");
	ref_seed(21);
	/* 1.x, 2.x: normals 1e-300 and 1e300 in magnitude, origins up to
	   1e15 away */
	for (g = 0; g < 4; g++)
		for (k = 0; k < 30; k++) {
			static const double ns[] = {1e-300, 1e300, 0x1p-1070,
			    1};
			double nn[3], o[3], d[3], p[3], D;
			int i;
			ref_unitvec(nn);
			ref_scale3(nn, ns[g] * ref_urange(0.5, 2));
			ref_unitvec(o);
			ref_scale3(o, pow(10, ref_urange(0, 15)));
			ref_unitvec(p);
			D = 0;
			for (i = 0; i < 3; i++)
				D += p[i] * nn[i];
			ref_unitvec(d);
			snprintf(id, sizeof id, "stiff-plane-%d.%d", g + 1,
			    k + 1);
			plane_case(&F, id, o, d, nn, D, 2);
		}
	/* 5.x: grazing: n = (a,b,c), d = (b,-a,eps): d.n = eps*c exactly
	   tiny, with num small enough that t is representable */
	for (k = 0; k < 40; k++) {
		double nn[3], o[3], d[3], D;
		double eps = pow(10, ref_urange(-300, -250));
		ref_unitvec(nn);
		ref_unitvec(o);
		ref_set3(d, nn[1], -nn[0], eps);
		D = o[0] * nn[0] + o[1] * nn[1] + o[2] * nn[2];
		if (k % 2)	/* exact num: o.n computed exactly below */
			D = nextafter(D, k % 4 == 1 ? 1e300 : -1e300);
		snprintf(id, sizeof id, "stiff-plane-5.%d", k + 1);
		plane_case(&F, id, o, d, nn, D, 2);
	}
	/* 6.x: exact parallel and contained: n = (1,2,2), d = (2,-1,0)
	   and (0,1,-1); o on the plane p.n = 9 or not */
	{
		double nn[3] = {1, 2, 2}, o[3] = {1, 2, 1}, d[3] = {2, -1, 0};
		plane_case(&F, "stiff-plane-6.1", o, d, nn, 7, 0);
		plane_case(&F, "stiff-plane-6.2", o, d, nn, 9, 0);
		ref_set3(d, 0, 0x1p-1074, -0x1p-1074);
		plane_case(&F, "stiff-plane-6.3", o, d, nn, 7, 0);
		plane_case(&F, "stiff-plane-6.4", o, d, nn, 9, 0);
		ref_set3(d, 0x1p-1074, 0, 0);	/* d.n = 2^-1074: not parallel */
		plane_case(&F, "stiff-plane-6.5", o, d, nn, 9, 0);
	}
	fam_end(&F);
}

/* ------------------------------------------------------------------ */
/* Boxes */

static void
box_inputs(char *b, size_t n, const rc_ray *ray, const rc_box *bx)
{
	int k;

	fmt_ray(b, n, ray);
	k = (int)strlen(b);
	k += fmt3(b + k, n - (size_t)k, "min", bx->min);
	fmt3(b + k, n - (size_t)k, "max", bx->max);
}

static const int box_case_of[3] = {RC_CASE_HIT, RC_CASE_MISS,
	RC_CASE_BEHIND};

/* returns 1 when the method's answer is wrong (for demonstrations) */
static int
box_case(fam *F, const char *id, const double o[3], const double d[3],
    const double mn[3], const double mx[3], int method, int want_kase)
{
	rc_ray ray;
	rc_box bx;
	rc_result res;
	ref_box_r ref;
	char in[500], buf[1500];
	int st, ok, i, n;
	double uw = 0;

	mkray(&ray, o, d);
	memset(&bx, 0, sizeof bx);
	memcpy(bx.min, mn, sizeof bx.min);
	memcpy(bx.max, mx, sizeof bx.max);
	st = rc_ray_box(&ray, &bx, NE, method, &res);
	ref_box(o, d, mn, mx, &ref);
	box_inputs(in, sizeof in, &ray, &bx);
	if (ref.overflow) {
		if (F)
			F->skipped++;
		return 0;
	}
	ok = st == RC_OK && res.kase == box_case_of[ref.kase] &&
	    res.hit == (ref.kase == 0);
	if (want_kase >= 0 && box_case_of[ref.kase] != want_kase)
		ok = 0;	/* the hand derivation and reference disagree */
	n = snprintf(buf, sizeof buf, "%s: status %d case %d hit %d flags "
	    "%#x, want case %d (hand %d);", in, st, res.kase, res.hit,
	    res.flags, box_case_of[ref.kase], want_kase);
	for (i = 0; i < 3 && st == RC_OK; i++) {
		const rc_slab *s = &res.steps.box.slab[i];
		if (ref.zero[i]) {
			if (!s->zero || s->between != ref.between[i]) {
				ok = 0;
				n += snprintf(buf + n, sizeof buf - (size_t)n,
				    " slab %d zero %d between %d want %d;", i,
				    s->zero, s->between, ref.between[i]);
			}
			continue;
		}
		{
			double u1 = check_ulps(s->t_at_min, ref.t_at_min[i]);
			double u2 = check_ulps(s->t_at_max, ref.t_at_max[i]);
			uw = fmax(uw, fmax(u1, u2));
			if (u1 > 1 || u2 > 1) {
				ok = 0;
				n += snprintf(buf + n, sizeof buf - (size_t)n,
				    " slab %d t_at_min %a want %a, t_at_max %a "
				    "want %a;", i, s->t_at_min, ref.t_at_min[i],
				    s->t_at_max, ref.t_at_max[i]);
			}
		}
	}
	if (st == RC_OK && ref.kase != 1 && res.nhits >= 1) {
		double want0 = ref_todouble(ref.tmin);
		double want1 = ref_todouble(ref.tmax);
		double u1 = check_ulps(res.hits[0].t, want0);
		double u2 = check_ulps(res.hits[res.nhits - 1].t, want1);
		uw = fmax(uw, fmax(u1, u2));
		if (u1 > 1 || u2 > 1) {
			ok = 0;
			snprintf(buf + n, sizeof buf - (size_t)n, " hits t %a .. "
			    "%a want %a .. %a", res.hits[0].t,
			    res.hits[res.nhits - 1].t, want0, want1);
		}
		if (F && ok && method == RC_METHOD_STABLE) {
			fam_eb(F, &res.hits[0], ref.tmin,
			    ref_fabsq(ref.tmin) * (ref_q)0x1p-111, id, in);
			if (res.nhits > 1)
				fam_eb(F, &res.hits[res.nhits - 1], ref.tmax,
				    ref_fabsq(ref.tmax) * (ref_q)0x1p-111, id,
				    in);
		}
	} else if (st == RC_OK && ref.kase == 0 && res.nhits == 0)
		ok = 0;
	if (method == RC_METHOD_STABLE) {
		F->cases++;
		fam_nan(F, &res, P_BOX, id, in);
		check_report(ok, id, "box: case as reference, slab t within "
		    "1 ulp of (m - o)/d", buf);
		if (!res_nan(&res, P_BOX))
			note_worst(P_BOX, 0, uw, id);
	} else if (method == RC_METHOD_TEXTBOOK) {
		total_tb[P_BOX]++;
		if (ok || (st == RC_OK && res.kase == box_case_of[ref.kase]))
			note_worst(P_BOX, 1, uw, id);
		else
			wrong_tb[P_BOX]++;
	}
	if (method != RC_METHOD_STABLE && (res.flags & RC_FLAG_NONFINITE))
		return 1;
	return !ok || res_nan(&res, P_BOX);
}

static void
test_box(void)
{
	fam F;
	int j, k, g, bad;
	char id[64];
	double mn[3] = {-1, -1, -1}, mx[3] = {1, 1, 1};

	fam_begin(&F, "box");
	/* 1.x: exact constructions at scale 2^a (hand verdicts) */
	for (g = 0; g < 6; g++) {
		static const int ex[] = {0, -40, 40, -1000, 1000, 20};
		double s = ldexp(1, ex[g]), m1[3], m2[3];
		struct {
			double o[3], d[3];
			int kase;
		} cs[] = {
			/* zero and -0 components */
			{{0.5, -0.25, -5}, {0, -0.0, 1}, RC_CASE_HIT},
			{{2, 0, -5}, {-0.0, 0, 1}, RC_CASE_MISS},
			{{0.5, 0.5, 5}, {-0.0, -0.0, 1}, RC_CASE_BEHIND},
			/* origin exactly on a face plane, d_i = 0 */
			{{1, 0, -5}, {0, 0, 1}, RC_CASE_HIT},
			{{-1, 0, -5}, {-0.0, 0, 1}, RC_CASE_HIT},
			{{1, 1, -5}, {0, -0.0, 2}, RC_CASE_HIT},
			{{-1, 1, -1}, {0, 0, 0.5}, RC_CASE_HIT},
			/* along a face */
			{{1, -3, 0.5}, {0, 1, 0}, RC_CASE_HIT},
			/* through an edge only (touch at t=1) */
			{{2, 0, 0}, {-1, 1, 0}, RC_CASE_HIT},
			/* through a corner only */
			{{2, 0, 0}, {-1, 1, 1}, RC_CASE_HIT},
			{{-3, -3, -3}, {1, 1, 1}, RC_CASE_HIT},
			/* just missing an edge */
			{{2, 0, 0}, {-1, 1, 0x1p-30}, RC_CASE_HIT},
			{{2.0000000000000004, 0, 0}, {-1, 1, 0}, RC_CASE_MISS},
			/* from inside */
			{{0, 0, 0}, {1, 2, 3}, RC_CASE_HIT},
			{{1, 1, 1}, {1, 1, 1}, RC_CASE_HIT},
			{{1, 1, 1}, {-0.0, 1, 0}, RC_CASE_HIT},
		};
		for (j = 0; j < (int)(sizeof cs / sizeof cs[0]); j++) {
			double o[3], d[3];
			int i;
			for (i = 0; i < 3; i++) {
				o[i] = cs[j].o[i] * s;
				d[i] = cs[j].d[i];
				m1[i] = mn[i] * s;
				m2[i] = mx[i] * s;
			}
			snprintf(id, sizeof id, "stiff-box-%d.%d", g + 1, j + 1);
			box_case(&F, id, o, d, m1, m2, RC_METHOD_STABLE,
			    cs[j].kase);
			box_case(&F, id, o, d, m1, m2, RC_METHOD_TEXTBOOK, -1);
		}
	}
	/* 7.x: zero-thickness boxes */
	{
		double a[3] = {0, -1, -1}, b[3] = {0, 1, 1};
		double o1[3] = {-5, 0.5, 0.5}, d1[3] = {1, 0, 0};
		double o2[3] = {0, 0.5, -5}, d2[3] = {0, 0, 1};
		double o3[3] = {0, 0.5, -5}, d3[3] = {1, 0, 1};
		double o4[3] = {0x1p-1074, 0.5, -5}, d4[3] = {0, 0, 1};
		double p[3] = {0, 0, 0}, q[3] = {0, 0, 0};
		box_case(&F, "stiff-box-7.1", o1, d1, a, b, 0, RC_CASE_HIT);
		box_case(&F, "stiff-box-7.2", o2, d2, a, b, 0, RC_CASE_HIT);
		/* x slab [0,0] at t = 0, z slab [4,6]: empty */
		box_case(&F, "stiff-box-7.3", o3, d3, a, b, 0, RC_CASE_MISS);
		box_case(&F, "stiff-box-7.4", o4, d4, a, b, 0, RC_CASE_MISS);
		box_case(&F, "stiff-box-7.5", o1, d1, p, q, 0, RC_CASE_MISS);
		ref_set3(o1, -5, 0, 0);
		box_case(&F, "stiff-box-7.6", o1, d1, p, q, 0, RC_CASE_HIT);
	}
	/* 8.x: coordinates near 1e300 and the double limit: (max - o)
	   may overflow in double while t does not */
	{
		double a[3] = {-1.5e308, -1e300, -1e300};
		double b[3] = {1.5e308, 1e300, 1e300};
		double o1[3] = {-1.6e308, 0, 0}, d1[3] = {4, 1, -1};
		double o2[3] = {1.7e308, 5e299, -5e299}, d2[3] = {-2, 0, 0};
		double o3[3] = {-1e300, -1e300, -1e300}, d3[3] = {1, 1, 1};
		double o4[3] = {0, 0, 0}, d4[3] = {1e-300, 1, 0};
		box_case(&F, "stiff-box-8.1", o1, d1, a, b, 0, -1);
		box_case(&F, "stiff-box-8.2", o2, d2, a, b, 0, RC_CASE_HIT);
		box_case(&F, "stiff-box-8.3", o3, d3, a, b, 0, RC_CASE_HIT);
		box_case(&F, "stiff-box-8.4", o4, d4, a, b, 0, RC_CASE_HIT);
	}
	/* 9.x: random boxes at many scales, with random zero components */
	ref_seed(31);
	for (k = 0; k < 300; k++) {
		double s = pow(10, ref_urange(-300, 300)), o[3], d[3], a[3], b[3];
		int i;
		for (i = 0; i < 3; i++) {
			double x = ref_urange(-1, 1) * s, y = ref_urange(-1, 1) * s;
			a[i] = fmin(x, y);
			b[i] = fmax(x, y);
			if (k % 7 == 0 && i == 1)
				b[i] = a[i];
			o[i] = ref_urange(-2, 2) * s;
			d[i] = ref_urange(-1, 1) * pow(10, ref_urange(-5, 5));
			if ((k >> i) % 5 == 0)
				d[i] = (k & 8) ? -0.0 : 0.0;
			if ((k >> i) % 11 == 1)	/* origin on a face */
				o[i] = (k & 16) ? a[i] : b[i];
		}
		if (d[0] == 0 && d[1] == 0 && d[2] == 0)
			d[2] = 1;
		snprintf(id, sizeof id, "stiff-box-9.%d", k + 1);
		box_case(&F, id, o, d, a, b, RC_METHOD_STABLE, -1);
		box_case(&F, id, o, d, a, b, RC_METHOD_TEXTBOOK, -1);
	}
	fam_end(&F);

	/* INVERSE: origin on a face with a zero direction gives 0 * inf */
	bad = 0;
	for (j = 0; j < 8; j++) {
		double o[3] = {1, 0, -5}, d[3] = {0, 0, 1};
		if (j & 1)
			o[0] = -1;
		if (j & 2)
			d[0] = -0.0;
		if (j & 4) {
			o[1] = 1;
			d[1] = j & 1 ? -0.0 : 0.0;
		}
		snprintf(id, sizeof id, "stiff-box-inv-1.%d", j + 1);
		bad += box_case(NULL, id, o, d, mn, mx, RC_METHOD_INVERSE, -1);
	}
	{
		char buf[120];
		snprintf(buf, sizeof buf, "%d of 8 wrong/NaN/NONFINITE", bad);
		printf("# box INVERSE origin-on-face zero direction: %s\n", buf);
		check_report(bad > 0, "stiff-box-inv-1.0", "demonstration: "
		    "INVERSE (1/d) fails for an origin on a face with d_i = 0",
		    buf);
	}
}

/* ------------------------------------------------------------------ */
/* Triangles */

static int
tri_hits(const rc_ray *ray, const double A[3], const double B[3],
    const double C[3], int method)
{
	rc_triangle t;
	rc_result res;

	memset(&t, 0, sizeof t);
	memcpy(t.A, A, sizeof t.A);
	memcpy(t.B, B, sizeof t.B);
	memcpy(t.C, C, sizeof t.C);
	if (rc_ray_triangle(ray, &t, RC_NEED_EVERYTHING, method, &res) != RC_OK)
		return 0;
	return res.kase == RC_CASE_INSIDE;
}

static void
test_tri_crack(void)
{
	static const int methods[3] = {RC_METHOD_STABLE, RC_METHOD_TEXTBOOK,
		RC_METHOD_MT};
	static const char *mname[3] = {"stable", "textbook", "mt"};
	int gaps[3][3], rays[3], g, k, m;
	double A[3], B[3], C[3], D[3], P[3], o[3], d[3], nrm[3];
	char first[3][3][400];

	memset(gaps, 0, sizeof gaps);
	memset(first, 0, sizeof first);
	ref_seed(41);
	for (g = 0; g < 3; g++) {
		static const double off[] = {0, 1e6, 0}, sc[] = {1, 1, 1e-10};
		rays[g] = 0;
		for (k = 0; k < 40000; k++) {
			int i;
			if (k % 100 == 0) {	/* new pair of triangles */
				double e[3], s = ref_urange(-0.3, 0.3);
				for (i = 0; i < 3; i++) {
					A[i] = off[g] + sc[g] * ref_urange(-1, 1);
					B[i] = off[g] + sc[g] * ref_urange(-1, 1);
					C[i] = off[g] + sc[g] * ref_urange(-1, 1);
				}
				/* D opposite C across AB, nearly coplanar */
				for (i = 0; i < 3; i++)
					D[i] = A[i] + B[i] - C[i] +
					    s * (B[i] - A[i]);
				for (i = 0; i < 3; i++)
					e[i] = B[i] - A[i];
				{
					double f[3];
					for (i = 0; i < 3; i++)
						f[i] = C[i] - A[i];
					ref_cross(e, f, nrm);
					ref_normalize(nrm);
				}
			}
			{
				double s = ref_urange(0.001, 0.999), dir[3], L;
				double c0 = ref_urange(0.3, 1);
				for (i = 0; i < 3; i++)
					P[i] = A[i] + s * (B[i] - A[i]);
				ref_unitvec(dir);
				L = sc[g] * ref_urange(0.5, 20);
				if (k & 1)
					c0 = -c0;
				/* mostly normal, random tangent part */
				for (i = 0; i < 3; i++)
					o[i] = P[i] + L * (c0 * nrm[i] +
					    (1 - fabs(c0)) * dir[i]);
				for (i = 0; i < 3; i++)
					d[i] = P[i] - o[i];
			}
			{
				rc_ray ray;
				mkray(&ray, o, d);
				rays[g]++;
				for (m = 0; m < 3; m++) {
					int h = tri_hits(&ray, A, B, C,
					    methods[m]) ||
					    tri_hits(&ray, B, A, D,
					    methods[m]);
					if (!h && gaps[g][m]++ == 0) {
						int n = fmt3(first[g][m], 400,
						    "A", A);
						n += fmt3(first[g][m] + n,
						    400 - (size_t)n, "B", B);
						n += fmt3(first[g][m] + n,
						    400 - (size_t)n, "C", C);
						n += fmt3(first[g][m] + n,
						    400 - (size_t)n, "D", D);
						fmt_ray(first[g][m] + n,
						    400 - (size_t)n, &ray);
					}
				}
			}
		}
	}
	for (g = 0; g < 3; g++) {
		static const char *gn[] = {"unit", "offset 1e6", "scale 1e-10"};
		char id[64], buf[1000];
		snprintf(id, sizeof id, "stiff-tri-crack-%d.1", g + 1);
		snprintf(buf, sizeof buf, "%d gaps in %d rays; first: %.400s",
		    gaps[g][0], rays[g], first[g][0]);
		check_report(gaps[g][0] == 0, id, "stable: no ray through a "
		    "shared edge misses both triangles", buf);
		for (m = 1; m < 3; m++) {
			printf("# tri crack %s (%s): %d gaps in %d rays\n",
			    gn[g], mname[m], gaps[g][m], rays[g]);
			if (gaps[g][m] == 0)
				printf("# note: %s left no gap here\n",
				    mname[m]);
			else
				printf("# first %s gap: %s\n", mname[m],
				    first[g][m]);
		}
	}
	{
		int tb = gaps[0][1] + gaps[1][1] + gaps[2][1];
		int mt = gaps[0][2] + gaps[1][2] + gaps[2][2];
		char buf[100];
		snprintf(buf, sizeof buf, "textbook %d gaps, mt %d gaps", tb,
		    mt);
		/*
		 * The rays must be able to find a crack, or crack-1.1 to
		 * 3.1 prove nothing: textbook (not watertight) must leave a
		 * gap in each of the three sets, MT in one at least (it has
		 * none at offset 1e6, where its rounding happens to agree).
		 */
		check_report(gaps[0][1] > 0 && gaps[1][1] > 0 &&
		    gaps[2][1] > 0 && mt > 0, "stiff-tri-crack-4.1",
		    "the rays find cracks: textbook leaves gaps in each set, "
		    "MT in one at least", buf);
		printf("# tri crack totals: %s (stable %d)\n", buf,
		    gaps[0][0] + gaps[1][0] + gaps[2][0]);
	}
}

/* The fan's grid: 2^-52 of a bound on |V| + |o| (|o - V| <= 21). */
static double
fan_q(double v)
{
	return ldexp(1, ilogb(fabs(v) + 64) - 51);
}

static void
test_tri_fan(void)
{
	double V[3], Q[6][3], e1[3], e2[3], nrm[3], o[3], d[3];
	int k, j, i, misses = 0, n = 0, tbm = 0, mtm = 0;
	char first[400] = "", buf[600];

	ref_seed(42);
	for (k = 0; k < 20000; k++) {
		rc_ray ray;
		int h = 0, ht = 0, hm = 0;
		double sc = k < 10000 ? 1 : 1e6;
		if (k % 200 == 0) {
			ref_unitvec(nrm);
			ref_perp(nrm, e1, e2);
			/*
			 * V and every origin lie on a grid q fine enough
			 * for 53 bits and coarse enough that d = V - o is
			 * exact: the ray passes exactly through V.  (With a
			 * rounded d it passes beside V, and a non-planar fan
			 * may then rightly be missed.)
			 */
			for (i = 0; i < 3; i++) {
				V[i] = (k >= 10000 ? 1e6 : 0) + ref_urange(-1, 1);
				V[i] = nearbyint(V[i] / fan_q(V[i])) *
				    fan_q(V[i]);
			}
			for (j = 0; j < 6; j++) {
				double th = j * 1.0471975511965976 +
				    ref_urange(-0.3, 0.3), R = ref_urange(0.5, 2);
				for (i = 0; i < 3; i++)
					Q[j][i] = V[i] + R * (cos(th) * e1[i] +
					    sin(th) * e2[i]) + ref_urange(-0.05,
					    0.05) * nrm[i];
			}
		}
		{
			double dir[3], c0 = ref_urange(0.3, 1) * (k & 1 ? -1 : 1);
			double L = ref_urange(0.5, 20) * (sc > 1 ? 1 : 1);
			ref_unitvec(dir);
			for (i = 0; i < 3; i++) {
				o[i] = V[i] + L * (c0 * nrm[i] + (1 - fabs(c0)) *
				    dir[i]);
				o[i] = nearbyint(o[i] / fan_q(V[i])) *
				    fan_q(V[i]);
				d[i] = V[i] - o[i];	/* exact on the grid */
			}
		}
		mkray(&ray, o, d);
		for (j = 0; j < 6; j++) {
			h += tri_hits(&ray, V, Q[j], Q[(j + 1) % 6],
			    RC_METHOD_STABLE);
			ht += tri_hits(&ray, V, Q[j], Q[(j + 1) % 6],
			    RC_METHOD_TEXTBOOK);
			hm += tri_hits(&ray, V, Q[j], Q[(j + 1) % 6],
			    RC_METHOD_MT);
		}
		n++;
		if (!ht)
			tbm++;
		if (!hm)
			mtm++;
		if (!h && misses++ == 0) {
			int m = fmt3(first, sizeof first, "V", V);
			fmt_ray(first + m, sizeof first - (size_t)m, &ray);
			printf("# first fan miss: triangles (V, Q[j], Q[j+1 mod 6])"
			    ",");
			for (j = 0; j < 6; j++)
				printf(" Q%d=(%a,%a,%a)", j, Q[j][0], Q[j][1],
				    Q[j][2]);
			printf("\n");
			if (getenv("STIFF_DEBUG"))
				for (j = 0; j < 6; j++) {
					rc_triangle tt;
					rc_result rr;
					int s3;
					memset(&tt, 0, sizeof tt);
					memcpy(tt.A, V, sizeof tt.A);
					memcpy(tt.B, Q[j], sizeof tt.B);
					memcpy(tt.C, Q[(j + 1) % 6], sizeof tt.C);
					s3 = rc_ray_triangle(&ray, &tt, NE,
					    RC_METHOD_STABLE, &rr);
					{
						ref_tri rt;
						ref_triangle(ray.o, ray.d, V,
						    Q[j], Q[(j + 1) % 6], &rt);
						printf("# dbg ref %d: inside %d "
						    "ill %d bary %a %a %a\n", j,
						    rt.inside, rt.ill,
						    rt.bary[0], rt.bary[1],
						    rt.bary[2]);
					}
					printf("# dbg tri %d: st %d case %d "
					    "flags %#x dots %a %a %a B=(%a,%a,%a)"
					    "\n", j, s3, rr.kase, rr.flags,
					    rr.steps.triangle.dots[0],
					    rr.steps.triangle.dots[1],
					    rr.steps.triangle.dots[2], Q[j][0],
					    Q[j][1], Q[j][2]);
				}
		}
	}
	snprintf(buf, sizeof buf, "%d of %d rays through the shared vertex "
	    "hit none of the 6 triangles; first %s", misses, n, first);
	check_report(misses == 0, "stiff-tri-fan-1.1", "stable: a ray "
	    "through the vertex of a 6-fan hits at least one", buf);
	printf("# tri fan: textbook %d misses, mt %d misses of %d\n", tbm,
	    mtm, n);
}

static void
tri_case(fam *F, const char *id, const double o[3], const double d[3],
    const double A[3], const double B[3], const double C[3])
{
	rc_ray ray;
	rc_triangle t;
	rc_result res, tb;
	ref_tri ref;
	char in[600], buf[1400];
	int st, ok, n, i;
	double u = 0, sum, bmax = 0, btol;

	mkray(&ray, o, d);
	memset(&t, 0, sizeof t);
	memcpy(t.A, A, sizeof t.A);
	memcpy(t.B, B, sizeof t.B);
	memcpy(t.C, C, sizeof t.C);
	st = rc_ray_triangle(&ray, &t, NE, RC_METHOD_STABLE, &res);
	ref_triangle(o, d, A, B, C, &ref);
	fmt_ray(in, sizeof in, &ray);
	n = (int)strlen(in);
	n += fmt3(in + n, sizeof in - (size_t)n, "A", A);
	n += fmt3(in + n, sizeof in - (size_t)n, "B", B);
	fmt3(in + n, sizeof in - (size_t)n, "C", C);
	fam_nan(F, &res, P_TRI, id, in);
	if (ref.ill || ref.parallel) {
		F->skipped++;
		return;
	}
	F->cases++;
	/* 2^-40, or 64 eps times the condition of the barycentrics */
	btol = fmax(0x1p-40, 64 * DBL_EPSILON * ref.bcond);
	ok = st == RC_OK && res.kase == (ref.inside ? RC_CASE_INSIDE :
	    RC_CASE_OUTSIDE);
	n = snprintf(buf, sizeof buf, "%s: status %d case %d want %s;", in,
	    st, res.kase, ref.inside ? "inside" : "outside");
	if (ok && ref.inside) {
		u = check_ulps(res.hits[0].t, ref.t);
		sum = res.hits[0].bary[0] + res.hits[0].bary[1] +
		    res.hits[0].bary[2];
		for (i = 0; i < 3; i++)
			bmax = fmax(bmax, fabs(res.hits[0].bary[i] -
			    ref.bary[i]));
		n += snprintf(buf + n, sizeof buf - (size_t)n, " t got %a want"
		    " %a (%.0f ulp) bary %a %a %a want %a %a %a (sum-1 %a, "
		    "max err %a)", res.hits[0].t, ref.t, u,
		    res.hits[0].bary[0], res.hits[0].bary[1],
		    res.hits[0].bary[2], ref.bary[0], ref.bary[1],
		    ref.bary[2], sum - 1, bmax);
		n += snprintf(buf + n, sizeof buf - (size_t)n, " (bary "
		    "tolerance %a)", btol);
		if (res.nhits < 1 || u > 16 || fabs(sum - 1) > 4 * DBL_EPSILON ||
		    (!ref.ill_bary && bmax > btol))
			ok = 0;
		if (bmax > worst_bary)
			worst_bary = bmax;
		if (ok)
			fam_eb(F, &res.hits[0], ref.tq, ref.tq_err, id, in);
	}
	check_report(ok, id, "triangle: verdict as reference, t within 16 ulp,"
	    " bary sum 1 within 4 eps, bary within max(2^-40, 64 eps cond)",
	    buf);
	note_worst(P_TRI, 0, u, id);
	if (rc_ray_triangle(&ray, &t, NE, RC_METHOD_TEXTBOOK, &tb) == RC_OK) {
		total_tb[P_TRI]++;
		if (tb.kase == res.kase && ok) {
			if (ref.inside && tb.nhits >= 1)
				note_worst(P_TRI, 1, check_ulps(tb.hits[0].t,
				    ref.t), id);
		} else if (ok)
			wrong_tb[P_TRI]++;
	}
}

static void
test_tri_misc(void)
{
	fam F;
	int g, k, i;
	char id[64];

	fam_begin(&F, "tri");
	ref_seed(43);
	for (g = 0; g < 5; g++)
		for (k = 0; k < 60; k++) {
			static const double sc[] = {1, 1, 1e200, 1e-200, 1};
			double A[3], B[3], C[3], o[3], d[3], P[3], m[3], e[3];
			double l1 = ref_urand(), l2 = ref_urand() * (1 - l1), l3;
			if (k % 3 == 2) {	/* outside */
				l1 = ref_urange(-0.2, 1.2);
				l2 = ref_urange(-0.2, 1.2);
			}
			l3 = 1 - l1 - l2;
			ref_unitvec(A);
			ref_unitvec(B);
			for (i = 0; i < 3; i++)
				m[i] = (A[i] + B[i]) / 2;
			ref_unitvec(e);
			for (i = 0; i < 3; i++) {
				if (g == 1)	/* needle: C near AB */
					C[i] = m[i] + 1e-9 * (1 + k % 4) *
					    e[i];
				else
					C[i] = ref_urange(-1, 1);
			}
			if (g == 4) {	/* far origin, triangle at 1e6 */
				for (i = 0; i < 3; i++) {
					A[i] += 1e6;
					B[i] += 1e6;
					C[i] += 1e6;
				}
			}
			for (i = 0; i < 3; i++)
				P[i] = l1 * A[i] + l2 * B[i] + l3 * C[i];
			ref_unitvec(o);
			ref_scale3(o, ref_urange(1, 10) * (g == 4 ? 1e4 : 1));
			for (i = 0; i < 3; i++) {
				o[i] += P[i];
				d[i] = P[i] - o[i];
			}
			ref_scale3(A, sc[g]);
			ref_scale3(B, sc[g]);
			ref_scale3(C, sc[g]);
			ref_scale3(o, sc[g]);
			snprintf(id, sizeof id, "stiff-tri-%d.%d", g + 1, k + 1);
			tri_case(&F, id, o, d, A, B, C);
		}
	fam_end(&F);
}

/* ------------------------------------------------------------------ */
/* Overflow: t beyond the double range */

static void
test_overflow(void)
{
	fam F;
	rc_ray ray;
	rc_result res;
	char buf[600], in[400];
	int st, ok;

	fam_begin(&F, "overflow");
	{	/* plane: num 1e300, den 1e-300 */
		double nn[3] = {0, 0, 1}, o[3] = {0, 0, -1e300};
		double d[3] = {1, 0, 1e-300};
		plane_case(&F, "stiff-overflow-1.1", o, d, nn, 0, 2);
		ref_set3(nn, 0, 0, 1e300);
		plane_case(&F, "stiff-overflow-1.2", o, d, nn, 0, 2);
		ref_set3(o, 0, 0, 1e300);	/* behind: t = -1e600 */
		plane_case(&F, "stiff-overflow-1.3", o, d, nn, 0, 2);
	}
	{	/* sphere: d = 1e-300, sphere 1e10 away: t ~ 1e310 */
		double o[3] = {0, 0, -1e10}, d[3] = {0, 0, 1e-300};
		rc_sphere s = {{0, 0, 0}, 1};
		mkray(&ray, o, d);
		st = rc_ray_sphere(&ray, &s, NE, RC_METHOD_STABLE, &res);
		sphere_inputs(in, sizeof in, &ray, &s);
		fam_nan(&F, &res, P_SPHERE, "stiff-overflow-2.1", in);
		ok = st == RC_OK && (res.flags & RC_FLAG_OVERFLOW) && !res.hit;
		snprintf(buf, sizeof buf, "%s: status %d flags %#x hit %d nhits"
		    " %d", in, st, res.flags, res.hit, res.nhits);
		check_report(ok, "stiff-overflow-2.1", "sphere t ~ 1e310: "
		    "RC_FLAG_OVERFLOW, no hit", buf);
		F.cases++;
	}
	{	/* cylinder */
		double o[3] = {-1e10, 0, 0}, d[3] = {1e-300, 0, 0};
		rc_cylinder cy = {{0, 0, 0}, {0, 0, 1}, 1, 0, 0};
		mkray(&ray, o, d);
		st = rc_ray_cylinder(&ray, &cy, NE, RC_METHOD_STABLE, &res);
		cyl_inputs(in, sizeof in, &ray, &cy);
		fam_nan(&F, &res, P_CYL, "stiff-overflow-3.1", in);
		ok = st == RC_OK && (res.flags & RC_FLAG_OVERFLOW) && !res.hit;
		snprintf(buf, sizeof buf, "%s: status %d flags %#x hit %d nhits"
		    " %d", in, st, res.flags, res.hit, res.nhits);
		check_report(ok, "stiff-overflow-3.1", "cylinder t ~ 1e310: "
		    "RC_FLAG_OVERFLOW, no hit", buf);
		F.cases++;
	}
	{	/* box */
		double o[3] = {-1e10, 0, 0}, d[3] = {1e-300, 0, 0};
		rc_box bx = {{-1, -1, -1}, {1, 1, 1}};
		mkray(&ray, o, d);
		st = rc_ray_box(&ray, &bx, NE, RC_METHOD_STABLE, &res);
		box_inputs(in, sizeof in, &ray, &bx);
		fam_nan(&F, &res, P_BOX, "stiff-overflow-4.1", in);
		ok = st == RC_OK && (res.flags & RC_FLAG_OVERFLOW) && !res.hit;
		snprintf(buf, sizeof buf, "%s: status %d flags %#x hit %d nhits"
		    " %d case %d", in, st, res.flags, res.hit, res.nhits,
		    res.kase);
		check_report(ok, "stiff-overflow-4.1", "box t ~ 1e310: "
		    "RC_FLAG_OVERFLOW, no hit", buf);
		F.cases++;
	}
	fam_end(&F);
}

/*
 * The library scales by powers of two with its own rc__ldexp (no libm
 * call, no errno) and steps to the next double with rc__next_up: both
 * must agree bit for bit with libm's ldexp and nextafter, subnormals,
 * overflow and signed zeros included.
 */
static void
test_scaling(void)
{
	static const double xs[] = { 1, 1.5, -3, 0x1p-1074, 0x1.8p-1073,
		-0x1p-1022, 0x1.fffffffffffffp1023, -7.25e-310, 1e300, 1e-300,
		0.1, -0x1.fffffffffffffp-1 };
	long bad = 0, n = 0, badn = 0;
	char buf[200];
	int i, k;

	for (i = 0; i < (int)(sizeof xs / sizeof xs[0]); i++)
		for (k = -2300; k <= 2300; k++) {
			double a = (ldexp)(xs[i], k), b = rc__ldexp(xs[i], k);

			n++;
			if (memcmp(&a, &b, sizeof a) != 0 && bad++ == 0)
				snprintf(buf, sizeof buf, "x=%a k=%d: ldexp %a, "
				    "rc__ldexp %a", xs[i], k, a, b);
		}
	ref_seed(77);
	for (i = 0; i < 200000; i++) {
		double x = (ldexp)(ref_urange(-1, 1), (int)(ref_xs64() % 2150) -
		    1075);
		double a, b;

		k = (int)(ref_xs64() % 4400) - 2200;
		a = (ldexp)(x, k);
		b = rc__ldexp(x, k);
		n++;
		if (memcmp(&a, &b, sizeof a) != 0 && bad++ == 0)
			snprintf(buf, sizeof buf, "x=%a k=%d: ldexp %a, "
			    "rc__ldexp %a", x, k, a, b);
		if (isfinite(x) && x != DBL_MAX && -x != DBL_MAX) {
			a = nextafter(fabs(x), INFINITY);
			b = rc__next_up(x);
			if (memcmp(&a, &b, sizeof a) != 0)
				badn++;
		}
	}
	if (bad == 0)
		snprintf(buf, sizeof buf, "%ld cases", n);
	check_report(bad == 0, "stiff-scale-1.1", "rc__ldexp equals libm "
	    "ldexp bit for bit", buf);
	snprintf(buf, sizeof buf, "%ld of 200000 differ", badn);
	check_report(badn == 0, "stiff-scale-1.2", "rc__next_up equals "
	    "nextafter(|x|, inf)", buf);
}

int
main(void)
{
	int p;

	test_scaling();
	test_ref();
	test_sphere_far();
	test_sphere_textbook();
	test_sphere_scaled();
	test_sphere_surface();
	test_sphere_tangent();
	test_cylinder();
	test_plane();
	test_box();
	test_tri_crack();
	test_tri_fan();
	test_tri_misc();
	test_overflow();
	printf("# %d case-TWO results listed a double root once (accepted)\n",
	    merged);
	printf("# worst triangle barycentric error (stable): %a\n",
	    worst_bary);
	for (p = 0; p < NPRIM; p++) {
		printf("# worst %s stable: %.0f ulp (%s)\n", prim_name[p],
		    worst[p][0], worst_id[p][0]);
		printf("# worst %s textbook: %.4g ulp (%s), wrong verdict in "
		    "%d of %d\n", prim_name[p], worst[p][1], worst_id[p][1],
		    wrong_tb[p], total_tb[p]);
	}
	CHECK_EXIT();
}
