/*
 * json.c: --json, one compact object per exercise (raycalc(1), JSON).
 * Keys are written in a fixed order; numbers use the shared shortest
 * round-trip formatter; infinities are the strings "inf" and "-inf".
 */
#include <assert.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "exact.h"
#include "jw.h"
#include "out.h"
#include "num.h"
#include "prim.h"
#include "xround.h"

/* The object being written (jw.h has the writer). */
static struct jw J;

/* The exact values, the caller's (NULL under --no-exact): exact.h has
   the grammar. */
static const struct exact *X;
static int jdigits;		/* --digits */

static void
key(const char *k)
{
	jw_key(&J, k);
}

static void
open_obj(void)
{
	jw_open(&J, NULL, '{');
}

/* the end of the innermost object or array */
static void
close_obj(void)
{
	jw_close(&J);
}

/* "k": [ ... ]: the array's elements are written as values (key NULL) */
static void
open_arr(const char *k)
{
	jw_open(&J, k, '[');
}

static void
jnum(const char *k, double x)
{
	jw_num(&J, k, x);
}

static void
jbool(const char *k, int b)
{
	jw_bool(&J, k, b);
}

static void
jstr(const char *k, const char *s)
{
	jw_str(&J, k, s);
}

/* The array of v[0..n-1], as the value of the key just written or as an
   array's element. */
static void
jvec_raw(const double *v, int n)
{
	int i;

	jw_open(&J, NULL, '[');
	for (i = 0; i < n; i++)
		jw_num(&J, NULL, v[i]);
	jw_close(&J);
}

static void
jvec(const char *k, const double *v, int n)
{
	key(k);
	jvec_raw(v, n);
}

/*
 * The exact value v correctly rounded (xround.h), the decimal the text
 * prints for it, into d (NUM_BUFSZ bytes); its length, 0 when v is not
 * valid (or memory ran out).
 */
static size_t
xfmt(char *d, const xs *v)
{
	return exact_valid(v) ? xr_format(d, v, jdigits) : 0;
}

/* d as a JSON number (the value of the key just written, or an array's
   element); "inf"/"-inf" beyond the range of doubles. */
static void
xnum_out(const char *d, size_t n)
{
	if (strcmp(d, "inf") == 0 || strcmp(d, "-inf") == 0)
		jw_str(&J, NULL, d);
	else
		jw_raw(&J, NULL, d, n);
}

static void
xnum(const char *k, const xs *v)
{
	char d[NUM_BUFSZ];
	size_t n = xfmt(d, v);

	if (n == 0)
		return;
	key(k);
	xnum_out(d, n);
}

/* An array of n <= 3 rounded exact values, or nothing if one is not. */
static void
xnum_arr(const char *k, const xs *v, int n)
{
	char d[3][NUM_BUFSZ];
	size_t len[3];
	int i;

	assert(n >= 1 && n <= 3);
	for (i = 0; i < n; i++)
		if ((len[i] = xfmt(d[i], &v[i])) == 0)
			return;
	open_arr(k);
	for (i = 0; i < n; i++)
		xnum_out(d[i], len[i]);
	close_obj();
}

/* A string of the exact value (the value of the key just written, or
   an array's element); "inf"/"-inf" for an infinite slab end. */
static void
xraw(const xs *v)
{
	char *b = exact_strdup(v, XS_JSON);

	jw_str(&J, NULL, b ? b : "?");
	free(b);
}

static void
xstr(const char *k, const xs *v)
{
	if (!exact_valid(v))
		return;
	key(k);
	xraw(v);
}

static void
xe_str(const char *k, const xe *v)
{
	if (v->inf) {
		jstr(k, v->inf > 0 ? "inf" : "-inf");
		return;
	}
	xstr(k, &v->v);
}

/* An array of n exact strings, or nothing if one is not exact. */
static void
xarr(const char *k, const xs *v, int n)
{
	int i;

	for (i = 0; i < n; i++)
		if (!exact_valid(&v[i]))
			return;
	open_arr(k);
	for (i = 0; i < n; i++)
		xraw(&v[i]);
	close_obj();
}

/*
 * steps.exact: the exact values of the scalar steps, one hook per
 * primitive (X is set whenever they are called).
 */
static void
exact_quadratic(void)
{
	xstr("a", &X->a);
	xstr("b", &X->b);
	xstr("c", &X->c);
	xstr("discriminant", &X->disc);
	if (X->ok)	/* a verdict only from a whole exact run */
		jstr("case", rc_case_name(X->kase));
	if (X->nroots)
		xarr("t", X->root, X->nroots);
}

void
json_exact_quadric(const struct exercise *ex)
{
	exact_quadratic();
	if (!(prims[ex->prim]->flags & PD_PARTS))
		return;
	/* the cylinder's: along the axis and at the caps */
	xarr("perp", X->fperp, 3);
	xstr("dw", &X->dw);
	xstr("fw", &X->fw);
	if (ex->g.cyl.h > 0 && X->nroots)
		xarr("s", X->s, X->nroots);
	if (X->caps) {
		xarr("t_cap", X->t_cap, 2);
		xarr("rho2", X->rho2, 2);
	}
}

/* the plane's D, t = numerator/denominator and the case (plane, triangle) */
static void
exact_plane_eq(void)
{
	xstr("D", &X->D);
	xstr("numerator", &X->num);
	xstr("denominator", &X->den);
	if (X->ok)	/* a verdict only from a whole exact run */
		jstr("case", rc_case_name(X->kase));
}

void
json_exact_plane(const struct exercise *ex)
{
	(void)ex;
	exact_plane_eq();
	if (X->kase == RC_CASE_ONE)
		xstr("t", &X->t);
}

void
json_exact_triangle(const struct exercise *ex)
{
	(void)ex;
	xarr("normal", X->N, 3);
	exact_plane_eq();
	if (X->kase == RC_CASE_PARALLEL)
		return;
	xstr("t", &X->t);
	xarr("point", X->P, 3);
	xarr("dots", X->dots, 3);
	if (X->ok)
		jbool("inside", X->inside);
}

void
json_exact_box(const struct exercise *ex)
{
	int i;

	open_arr("slabs");
	for (i = 0; i < ex->dim; i++) {
		open_obj();
		if (!X->t_near[i].inf) {
			xe_str("t_at_min", &X->t_at_min[i]);
			xe_str("t_at_max", &X->t_at_max[i]);
		}
		xe_str("t_near", &X->t_near[i]);
		xe_str("t_far", &X->t_far[i]);
		close_obj();
	}
	close_obj();
	xe_str("tmin", &X->tmin);
	xe_str("tmax", &X->tmax);
	if (X->ok)	/* a verdict only from a whole exact run */
		jstr("case", rc_case_name(X->kase));
}

void
json_exact_bary(const struct exercise *ex)
{
	xstr("denominator", &X->bden);
	xstr("num2", &X->num2);
	xstr("num3", &X->num3);
	if (ex->dim == 3)
		xstr("distance", &X->dist);
	if (X->ok)
		jbool("inside", X->inside);
}

static void
exact_steps(const struct exercise *ex)
{
	if (!X)
		return;
	key("exact");
	open_obj();
	prims[ex->prim]->json_exact(ex);
	close_obj();
}

/* After steps: whether the exact values agree, or why there are none. */
static void
exact_tail(void)
{
	if (!X)
		return;
	if (!X->ok)
		jstr("exact_fallback", X->why);
	/* a radicand may keep a square factor (exact.h): exact, not simplest */
	if (X->unsimplified)
		jbool("exact_radicand_unsimplified", 1);
	/* an agreement is claimed only from a complete exact run */
	if (!X->ok)
		return;
	jbool("exact_agrees", X->agree);
	if (!X->agree) {
		jstr("exact_disagreement", X->disagree);
		/* why, for a script: the typed numbers are not all doubles,
		   or else the library's own arithmetic */
		jstr("exact_disagreement_reason", X->rounded ?
		    "inputs_rounded" : "computation");
	}
}

void
json_hits_ray(const struct exercise *ex, const struct opts *op)
{
	const rc_result *r = &ex->res;
	int i;

	open_arr("hits");
	for (i = 0; i < r->nhits; i++) {
		const rc_hit *h = &r->hits[i];

		open_obj();
		jnum("t", h->t);
		if (op->method == RC_METHOD_STABLE)
			jnum("t_err", h->t_err);
		if (X && X->hits_paired) {
			xstr("t_exact", &X->hit[i].t);
			xarr("point_exact", X->hit[i].p, ex->dim);
			/* the decimals of the text: those rounded */
			xnum("t_rounded", &X->hit[i].t);
			xnum_arr("point_rounded", X->hit[i].p, ex->dim);
		}
		jvec("point", h->point, ex->dim);
		jvec("normal", h->normal, ex->dim);
		jbool("front", h->front);
		if (prims[ex->prim]->flags & PD_PARTS)
			jstr("part", h->part == RC_PART_CAP0 ? "cap0" :
			    h->part == RC_PART_CAP1 ? "cap1" : "side");
		close_obj();
	}
	close_obj();
}

static void
quad(const rc_quad_steps *q)
{
	jnum("a", q->a);
	jnum("b", q->b);
	jnum("c", q->c);
	jnum("discriminant", q->disc);
	jnum("discriminant_err", q->disc_err);
}

/*
 * The stable roots' own values (methods qroots and haines), after the
 * case: q = -(b + sign(b) sqrt(disc))/2 and the roots q/a and c/q as
 * computed (two roots only: a tangent's is -b/2a).
 */
static void
quad_q(const struct exercise *ex, const rc_quad_steps *q)
{
	if ((ex->method != RC_METHOD_QROOTS && ex->method != RC_METHOD_HAINES)
	    || ex->res.kase != RC_CASE_TWO)
		return;
	jnum("q", q->q);
	jnum("q_over_a", q->t_qa);
	jnum("c_over_q", q->t_cq);
}

/* Haines et al.'s intermediate values, after the quadratic's. */
static void
haines(const rc_quad_steps *q, int n)
{
	jvec("f", q->f, n);
	jnum("b_prime", -0.5 * q->b);
	jnum("fd_over_a", q->h_s);
	jvec("l", q->h_l, 3);
	jnum("l2", q->h_l2);
}

/* The geometric method's steps under its own names, then the case. */
static void
json_geometric(const struct exercise *ex)
{
	const rc_geo_steps *g = &ex->res.steps.geometric;
	int n = ex->dim, k = ex->res.kase;

	jvec("L", g->L, n);
	jnum("d_length", g->len);
	jvec("d_unit", g->dhat, n);
	jnum("LL", g->LL);
	jnum("r2", g->r2);
	jbool("outside", g->outside);
	jnum("t_ca", g->tca);
	if (k != RC_CASE_BEHIND && !(ex->res.flags & RC_FLAG_NONFINITE))
		jnum("d2", g->d2);
	if (k == RC_CASE_ONE || k == RC_CASE_TWO) {
		jnum("t_hc", g->thc);
		jvec("t", g->t, k == RC_CASE_TWO ? 2 : 1);
	}
	jstr("case", rc_case_name(k));
}

/* Moller-Trumbore's steps under its own names, up to its exit. */
static void
json_mt(const struct exercise *ex)
{
	const rc_triangle_steps *s = &ex->res.steps.triangle;
	const struct rc_mt_steps *m = &s->mt;

	jvec("e1", m->e1, 3);
	jvec("e2", m->e2, 3);
	jvec("P", m->P, 3);
	jnum("det", m->det);
	jstr("case", rc_case_name(ex->res.kase));
	if (ex->res.kase == RC_CASE_PARALLEL || m->det == 0)
		return;
	jnum("inv_det", m->inv_det);
	jvec("T", m->T, 3);
	jnum("u", m->u);
	jvec("Q", m->Q, 3);
	jnum("v", m->v);
	jnum("t", m->t);
	jbool("inside", s->inside);
	jvec("barycentric", s->bary, 3);
}

void
json_box(const struct exercise *ex)
{
	const rc_box_steps *s = &ex->res.steps.box;
	char ax[2] = { 0, 0 };
	int i;

	open_arr("slabs");
	for (i = 0; i < ex->dim; i++) {
		const rc_slab *sl = &s->slab[i];

		open_obj();
		ax[0] = "xyz"[i];
		jstr("axis", ax);
		if (!sl->zero) {
			jnum("t_at_min", sl->t_at_min);
			jnum("t_at_max", sl->t_at_max);
		}
		jnum("t_near", sl->t_near);
		jnum("t_far", sl->t_far);
		jbool("swapped", sl->swapped);
		jbool("zero", sl->zero);
		close_obj();
	}
	close_obj();
	if (ex->method == RC_METHOD_INVERSE) {
		double inv[3];

		for (i = 0; i < ex->dim; i++)
			inv[i] = s->slab[i].inv;
		jvec("inv", inv, ex->dim);
	}
	jnum("tmin", s->tmin);
	jnum("tmax", s->tmax);
	jstr("case", rc_case_name(ex->res.kase));
}

void
json_cylinder(const struct exercise *ex)
{
	const rc_cylinder_steps *s = &ex->res.steps.cylinder;
	int i, n;

	jstr("case", rc_case_name(ex->res.kase));
	quad(&s->q);
	quad_q(ex, &s->q);
	jvec("axis_unit", s->w, 3);
	jbool("finite", s->finite);
	if (!s->finite)
		return;
	jnum("h", s->h);
	jbool("open", s->open);
	n = ex->res.kase == RC_CASE_TWO ? 2 : ex->res.kase == RC_CASE_ONE ?
	    1 : 0;
	open_arr("side");
	for (i = 0; i < n; i++) {
		open_obj();
		jnum("t", s->q.t[i]);
		jnum("s", s->s[i]);
		jbool("ok", s->side_ok[i]);
		close_obj();
	}
	close_obj();
	open_arr("caps");
	if (s->dw != 0 || ex->res.kase == RC_CASE_PARALLEL)
		for (i = 0; i < 2; i++) {
			open_obj();
			jnum("t", s->t_cap[i]);
			jnum("rho2", s->rho2[i]);
			jbool("hit", s->cap_ok[i]);
			close_obj();
		}
	close_obj();
}

void
json_triangle(const struct exercise *ex)
{
	const rc_triangle_steps *s = &ex->res.steps.triangle;
	int i;

	if (ex->method == RC_METHOD_MT) {
		json_mt(ex);
		return;
	}
	jvec("normal", s->normal, 3);
	jnum("D", s->D);
	jnum("numerator", s->num);
	jnum("denominator", s->den);
	jstr("case", rc_case_name(ex->res.kase));
	if (ex->res.kase == RC_CASE_PARALLEL)
		return;
	jnum("t", s->t);
	jvec("point", s->p, 3);
	open_arr("cross");
	for (i = 0; i < 3; i++)
		jvec_raw(s->cross[i], 3);
	close_obj();
	jvec("dots", s->dots, 3);
	jbool("inside", s->inside);
	jvec("barycentric", s->bary, 3);
	if (X && X->kase == RC_CASE_INSIDE) {
		xarr("barycentric_exact", X->bary, 3);
		xnum_arr("barycentric_rounded", X->bary, 3);
	}
}

void
json_sphere(const struct exercise *ex)
{
	const rc_quad_steps *q = &ex->res.steps.sphere;

	if (ex->method == RC_METHOD_GEOMETRIC) {
		json_geometric(ex);
		return;
	}
	quad(q);
	jstr("case", rc_case_name(ex->res.kase));
	if (ex->method == RC_METHOD_HAINES)
		haines(q, ex->dim);
	quad_q(ex, q);
}

void
json_plane(const struct exercise *ex)
{
	const rc_result *r = &ex->res;

	jnum("D", r->steps.plane.D);
	jnum("numerator", r->steps.plane.num);
	jnum("denominator", r->steps.plane.den);
	jstr("case", rc_case_name(r->kase));
}

/* barycentric answers no ray: no hits */
void
json_hits_bary(const struct exercise *ex, const struct opts *op)
{
	(void)ex;
	(void)op;
	open_arr("hits");
	close_obj();
}

void
json_bary(const struct exercise *ex)
{
	jvec("barycentric", ex->bres.lambda, 3);
	jbool("inside", ex->bres.inside);
	if (ex->dim == 3) {
		jvec("normal", ex->bres.steps.normal, 3);
		jnum("distance", ex->bres.steps.dist);
	}
	if (X) {
		xarr("barycentric_exact", X->bary, 3);
		xnum_arr("barycentric_rounded", X->bary, 3);
	}
}

void
show_json(const struct exercise *ex, const struct opts *op, struct exact *x)
{
	const struct prim_desc *pr = prims[ex->prim];
	const rc_result *r = &ex->res;

	X = x;
	jdigits = op->digits;
	jw_init(&J, 0);
	open_obj();
	jstr("primitive", pr->name);
	jnum("dimension", ex->dim);
	jstr("method", rc_method_name(op->method));
	/* the ray's interval, when it is not the default [0, inf) */
	if (pr->kernel && interval_set(&ex->ray)) {
		jnum("tmin", ex->ray.tmin);
		jnum("tmax", ex->ray.tmax);
	}
	jbool("hit", exercise_hit(ex));
	pr->json_hits(ex, op);
	key("steps");
	open_obj();
	pr->json_steps(ex);
	/* (barycentric has no flags: its result has none) */
	if (r->flags & RC_FLAG_OVERFLOW)
		jbool("overflow", 1);
	if (r->flags & RC_FLAG_NONFINITE)
		jbool("nonfinite", 1);
	if (r->flags & RC_FLAG_DISAGREE)
		jbool("notes_disagree", 1);
	exact_steps(ex);
	close_obj();
	exact_tail();
	close_obj();
	out_c('\n');
}

/* ------------------------------------------------------------------ */
/* The writers for a primitive's own file (prim.h). */

void
json_num(const char *k, double x)
{
	jnum(k, x);
}

void
json_bool(const char *k, int b)
{
	jbool(k, b);
}

void
json_str(const char *k, const char *s)
{
	jstr(k, s);
}

void
json_vec(const char *k, const double *v, int n)
{
	jvec(k, v, n);
}

const struct exact *
json_exact(void)
{
	return X;
}

void
json_xstr(const char *k, const xs *v)
{
	xstr(k, v);
}

void
json_xarr(const char *k, const xs *v, int n)
{
	xarr(k, v, n);
}

void
json_xnum_arr(const char *k, const xs *v, int n)
{
	xnum_arr(k, v, n);
}
