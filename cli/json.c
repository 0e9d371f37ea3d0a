/*
 * json.c: --json, one compact object per exercise (DESIGN.md, JSON).
 * Keys are written in a fixed order; numbers use the shared shortest
 * round-trip formatter; infinities are the strings "inf" and "-inf".
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "exact.h"
#include "out.h"

static int first;

/* The exact values (NULL under --no-exact): exact.h has the grammar. */
static struct exact xx;
static const struct exact *X;

static void
key(const char *k)
{
	if (!first)
		out_c(',');
	first = 0;
	out_c('"');
	out_raw(k, strlen(k));
	out_raw("\":", 2);
}

static void
open_obj(void)
{
	out_c('{');
	first = 1;
}

static void
close_obj(void)
{
	out_c('}');
	first = 0;
}

static void
jnum(const char *k, double x)
{
	key(k);
	out_jnum(x);
}

static void
jbool(const char *k, int b)
{
	key(k);
	out_s(b ? "true" : "false");
}

static void
jstr(const char *k, const char *s)
{
	key(k);
	out_c('"');
	out_s(s);
	out_c('"');
}

static void
jvec_raw(const double *v, int n)
{
	int i;

	out_c('[');
	for (i = 0; i < n; i++) {
		if (i)
			out_c(',');
		out_jnum(v[i]);
	}
	out_c(']');
}

static void
jvec(const char *k, const double *v, int n)
{
	key(k);
	jvec_raw(v, n);
}

/* A string of the exact value; "inf"/"-inf" for an infinite slab end. */
static void
xraw(const xs *v)
{
	char b[200];

	out_c('"');
	out_raw(b, exact_str(b, sizeof b, v, XS_JSON) < sizeof b ?
	    strlen(b) : strlen(b));
	out_c('"');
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
	key(k);
	out_c('[');
	for (i = 0; i < n; i++) {
		if (i)
			out_c(',');
		xraw(&v[i]);
	}
	out_c(']');
}

/* steps.exact: the exact values of the scalar steps. */
static void
exact_steps(const struct exercise *ex)
{
	int i;

	if (!X)
		return;
	key("exact");
	open_obj();
	switch (ex->prim) {
	case P_SPHERE:
	case P_CYLINDER:
		xstr("a", &X->a);
		xstr("b", &X->b);
		xstr("c", &X->c);
		xstr("discriminant", &X->disc);
		if (X->ok)	/* a verdict only from a whole exact run */
			jstr("case", rc_case_name(X->kase));
		if (X->nroots)
			xarr("t", X->root, X->nroots);
		if (ex->prim == P_SPHERE)
			break;
		xarr("perp", X->fperp, 3);
		xstr("dw", &X->dw);
		xstr("fw", &X->fw);
		if (ex->cyl.h > 0 && X->nroots)
			xarr("s", X->s, X->nroots);
		if (X->caps) {
			xarr("t_cap", X->t_cap, 2);
			xarr("rho2", X->rho2, 2);
		}
		break;
	case P_PLANE:
		xstr("D", &X->D);
		xstr("numerator", &X->num);
		xstr("denominator", &X->den);
		if (X->ok)	/* a verdict only from a whole exact run */
			jstr("case", rc_case_name(X->kase));
		if (X->kase == RC_CASE_ONE)
			xstr("t", &X->t);
		break;
	case P_TRIANGLE:
		xarr("normal", X->N, 3);
		xstr("D", &X->D);
		xstr("numerator", &X->num);
		xstr("denominator", &X->den);
		if (X->ok)	/* a verdict only from a whole exact run */
			jstr("case", rc_case_name(X->kase));
		if (X->kase == RC_CASE_PARALLEL)
			break;
		xstr("t", &X->t);
		xarr("point", X->P, 3);
		xarr("dots", X->dots, 3);
		if (X->ok)
			jbool("inside", X->inside);
		break;
	case P_BOX:
		key("slabs");
		out_c('[');
		for (i = 0; i < ex->dim; i++) {
			if (i)
				out_c(',');
			open_obj();
			if (!X->t_near[i].inf) {
				xe_str("t_at_min", &X->t_at_min[i]);
				xe_str("t_at_max", &X->t_at_max[i]);
			}
			xe_str("t_near", &X->t_near[i]);
			xe_str("t_far", &X->t_far[i]);
			close_obj();
		}
		out_c(']');
		first = 0;
		xe_str("tmin", &X->tmin);
		xe_str("tmax", &X->tmax);
		if (X->ok)	/* a verdict only from a whole exact run */
			jstr("case", rc_case_name(X->kase));
		break;
	default:
		xstr("denominator", &X->bden);
		xstr("num2", &X->num2);
		xstr("num3", &X->num3);
		if (ex->dim == 3)
			xstr("distance", &X->dist);
		if (X->ok)
			jbool("inside", X->inside);
		break;
	}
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
	jbool("exact_agrees", X->agree);
	if (!X->agree)
		jstr("exact_disagreement", X->disagree);
}

static void
hits(const struct exercise *ex, const struct opts *op)
{
	const rc_result *r = &ex->res;
	int i;

	key("hits");
	out_c('[');
	for (i = 0; i < r->nhits; i++) {
		const rc_hit *h = &r->hits[i];

		if (i)
			out_c(',');
		open_obj();
		jnum("t", h->t);
		if (op->method == RC_METHOD_STABLE)
			jnum("t_err", h->t_err);
		if (X && X->hits_paired) {
			xstr("t_exact", &X->hit[i].t);
			xarr("point_exact", X->hit[i].p, ex->dim);
		}
		jvec("point", h->point, ex->dim);
		jvec("normal", h->normal, ex->dim);
		jbool("front", h->front);
		if (ex->prim == P_CYLINDER)
			jstr("part", h->part == RC_PART_CAP0 ? "cap0" :
			    h->part == RC_PART_CAP1 ? "cap1" : "side");
		close_obj();
	}
	out_c(']');
	first = 0;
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

static void
box_steps(const struct exercise *ex)
{
	const rc_box_steps *s = &ex->res.steps.box;
	char ax[2] = { 0, 0 };
	int i;

	key("slabs");
	out_c('[');
	for (i = 0; i < ex->dim; i++) {
		const rc_slab *sl = &s->slab[i];

		if (i)
			out_c(',');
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
	out_c(']');
	first = 0;
	jnum("tmin", s->tmin);
	jnum("tmax", s->tmax);
}

static void
cylinder_steps(const struct exercise *ex)
{
	const rc_cylinder_steps *s = &ex->res.steps.cylinder;
	int i, n;

	quad(&s->q);
	jvec("axis_unit", s->w, 3);
	jbool("finite", s->finite);
	if (!s->finite)
		return;
	jnum("h", s->h);
	n = ex->res.kase == RC_CASE_TWO ? 2 : ex->res.kase == RC_CASE_ONE ?
	    1 : 0;
	key("side");
	out_c('[');
	for (i = 0; i < n; i++) {
		if (i)
			out_c(',');
		open_obj();
		jnum("t", s->q.t[i]);
		jnum("s", s->s[i]);
		jbool("ok", s->side_ok[i]);
		close_obj();
	}
	out_c(']');
	first = 0;
	key("caps");
	out_c('[');
	if (s->dw != 0 || ex->res.kase == RC_CASE_PARALLEL)
		for (i = 0; i < 2; i++) {
			if (i)
				out_c(',');
			open_obj();
			jnum("t", s->t_cap[i]);
			jnum("rho2", s->rho2[i]);
			jbool("hit", s->cap_ok[i]);
			close_obj();
		}
	out_c(']');
	first = 0;
}

static void
triangle_steps(const struct exercise *ex)
{
	const rc_triangle_steps *s = &ex->res.steps.triangle;
	int i;

	jvec("normal", s->normal, 3);
	jnum("D", s->D);
	jnum("numerator", s->num);
	jnum("denominator", s->den);
	jstr("case", rc_case_name(ex->res.kase));
	if (ex->res.kase == RC_CASE_PARALLEL)
		return;
	jnum("t", s->t);
	jvec("point", s->p, 3);
	key("cross");
	out_c('[');
	for (i = 0; i < 3; i++) {
		if (i)
			out_c(',');
		jvec_raw(s->cross[i], 3);
	}
	out_c(']');
	first = 0;
	jvec("dots", s->dots, 3);
	jbool("inside", s->inside);
	jvec("barycentric", s->bary, 3);
	if (X && X->kase == RC_CASE_INSIDE)
		xarr("barycentric_exact", X->bary, 3);
}

void
show_json(const struct exercise *ex, const struct opts *op)
{
	const rc_result *r = &ex->res;

	X = NULL;
	if (op->exact != 0) {
		/* --exact was checked before printing (exact_required) */
		(void)exact_compute(ex, &xx);
		X = &xx;
	}
	open_obj();
	jstr("primitive", prim_names[ex->prim]);
	jnum("dimension", ex->dim);
	jstr("method", rc_method_name(op->method));
	/* the ray's interval, when it is not the default [0, inf) */
	if (ex->prim != P_BARYCENTRIC && interval_set(&ex->ray)) {
		jnum("tmin", ex->ray.tmin);
		jnum("tmax", ex->ray.tmax);
	}
	jbool("hit", exercise_hit(ex));
	if (ex->prim == P_BARYCENTRIC) {
		key("hits");
		out_raw("[]", 2);
		key("steps");
		open_obj();
		jvec("barycentric", ex->bres.lambda, 3);
		jbool("inside", ex->bres.inside);
		if (ex->dim == 3) {
			jvec("normal", ex->bres.steps.normal, 3);
			jnum("distance", ex->bres.steps.dist);
		}
		if (X)
			xarr("barycentric_exact", X->bary, 3);
		exact_steps(ex);
		close_obj();
		exact_tail();
		close_obj();
		out_c('\n');
		return;
	}
	hits(ex, op);
	key("steps");
	open_obj();
	switch (ex->prim) {
	case P_SPHERE:
		quad(&r->steps.sphere);
		jstr("case", rc_case_name(r->kase));
		break;
	case P_CYLINDER:
		jstr("case", rc_case_name(r->kase));
		cylinder_steps(ex);
		break;
	case P_PLANE:
		jnum("D", r->steps.plane.D);
		jnum("numerator", r->steps.plane.num);
		jnum("denominator", r->steps.plane.den);
		jstr("case", rc_case_name(r->kase));
		break;
	case P_TRIANGLE:
		triangle_steps(ex);
		break;
	case P_BOX:
		box_steps(ex);
		jstr("case", rc_case_name(r->kase));
		break;
	}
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
