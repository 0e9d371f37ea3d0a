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


static void
key(struct jout *J, const char *k)
{
	jw_key(&J->w, k);
}

static void
open_obj(struct jout *J)
{
	jw_open(&J->w, NULL, '{');
}

/* the end of the innermost object or array */
static void
close_obj(struct jout *J)
{
	jw_close(&J->w);
}

/* "k": [ ... ]: the array's elements are written as values (key NULL) */
static void
open_arr(struct jout *J, const char *k)
{
	jw_open(&J->w, k, '[');
}

static void
jnum(struct jout *J, const char *k, double x)
{
	jw_num(&J->w, k, x);
}

static void
jbool(struct jout *J, const char *k, int b)
{
	jw_bool(&J->w, k, b);
}

static void
jstr(struct jout *J, const char *k, const char *s)
{
	jw_str(&J->w, k, s);
}

/* The array of v[0..n-1], as the value of the key just written or as an
   array's element. */
static void
jvec_raw(struct jout *J, const double *v, int n)
{
	int i;

	jw_open(&J->w, NULL, '[');
	for (i = 0; i < n; i++)
		jw_num(&J->w, NULL, v[i]);
	jw_close(&J->w);
}

static void
jvec(struct jout *J, const char *k, const double *v, int n)
{
	key(J, k);
	jvec_raw(J, v, n);
}

/*
 * The exact value v correctly rounded (xround.h), the decimal the text
 * prints for it, into d (NUM_BUFSZ bytes); its length, 0 when v is not
 * valid (or memory ran out).
 */
static size_t
xfmt(struct jout *J, char *d, const xs *v)
{
	return exact_valid(v) ? xr_format(d, v, J->digits) : 0;
}

/* d as a JSON number (the value of the key just written, or an array's
   element); "inf"/"-inf" beyond the range of doubles. */
static void
xnum_out(struct jout *J, const char *d, size_t n)
{
	if (strcmp(d, "inf") == 0 || strcmp(d, "-inf") == 0)
		jw_str(&J->w, NULL, d);
	else
		jw_raw(&J->w, NULL, d, n);
}

static void
xnum(struct jout *J, const char *k, const xs *v)
{
	char d[NUM_BUFSZ];
	size_t n = xfmt(J, d, v);

	if (n == 0)
		return;
	key(J, k);
	xnum_out(J, d, n);
}

/* An array of n <= 3 rounded exact values, or nothing if one is not. */
static void
xnum_arr(struct jout *J, const char *k, const xs *v, int n)
{
	char d[3][NUM_BUFSZ];
	size_t len[3];
	int i;

	assert(n >= 1 && n <= 3);
	for (i = 0; i < n; i++)
		if ((len[i] = xfmt(J, d[i], &v[i])) == 0)
			return;
	open_arr(J, k);
	for (i = 0; i < n; i++)
		xnum_out(J, d[i], len[i]);
	close_obj(J);
}

/*
 * "k": and the string of the exact value v (k NULL: an array's element,
 * or the value of the key just written); "?" when out of memory.
 * exact_str's JSON style is digits, "+-*()/", "sqrt" and "?" only
 * (exact.h): nothing that JSON escapes, so the string goes out quoted
 * as it is, with its separator and key, in one write from the stack when
 * it fits (the usual case: a batch line prints a dozen of them).
 */
static void
xval(struct jout *J, const char *k, const xs *v)
{
	char buf[JW_PREFIX_MAX + 1024], *b;
	size_t p = jw_prefix(&J->w, k, buf), room = sizeof buf - p - 2, n;

	buf[p] = '"';
	n = exact_str(buf + p + 1, room, v, XS_JSON);
	if (n < room) {
		buf[p + 1 + n] = '"';
		out_raw(buf, p + n + 2);
		return;
	}
	out_raw(buf, p);
	b = exact_strdup(v, XS_JSON);
	out_jstr(b ? b : "?");
	free(b);
}

static void
xstr(struct jout *J, const char *k, const xs *v)
{
	if (!exact_valid(v))
		return;
	xval(J, k, v);
}

/*
 * The exact run's words and flags, each in one write (jw_raw): a case's
 * name (rc_case_name: a plain word, nothing to escape) quoted, and true
 * or false, the bytes jstr and jbool write.
 */
static void
xcase(struct jout *J, int kase)
{
	char b[32];
	const char *s = rc_case_name(kase);
	size_t n = strlen(s);

	assert(n + 2 <= sizeof b && strpbrk(s, "\"\\") == NULL);
	b[0] = '"';
	memcpy(b + 1, s, n);
	b[n + 1] = '"';
	jw_raw(&J->w, "case", b, n + 2);
}

static void
xbool(struct jout *J, const char *k, int v)
{
	jw_raw(&J->w, k, v ? "true" : "false", v ? 4 : 5);
}

static void
xe_str(struct jout *J, const char *k, const xe *v)
{
	if (v->inf) {
		jstr(J, k, v->inf > 0 ? "inf" : "-inf");
		return;
	}
	xstr(J, k, &v->v);
}

/* An array of n exact strings, or nothing if one is not exact. */
static void
xarr(struct jout *J, const char *k, const xs *v, int n)
{
	int i;

	for (i = 0; i < n; i++)
		if (!exact_valid(&v[i]))
			return;
	open_arr(J, k);
	for (i = 0; i < n; i++)
		xval(J, NULL, &v[i]);
	close_obj(J);
}

/*
 * steps.exact: the exact values of the scalar steps, one hook per
 * primitive (X is set whenever they are called).
 */
static void
exact_quadratic(struct jout *J)
{
	xstr(J, "a", &J->X->a);
	xstr(J, "b", &J->X->b);
	xstr(J, "c", &J->X->c);
	xstr(J, "discriminant", &J->X->disc);
	if (J->X->ok)	/* a verdict only from a whole exact run */
		xcase(J, J->X->kase);
	if (J->X->nroots)
		xarr(J, "t", J->X->root, J->X->nroots);
}

void
json_exact_quadric(struct jout *J, const struct exercise *ex)
{
	exact_quadratic(J);
	if (!(prims[ex->prim]->flags & PD_PARTS))
		return;
	/* the cylinder's: along the axis and at the caps */
	xarr(J, "perp", J->X->fperp, 3);
	xstr(J, "dw", &J->X->dw);
	xstr(J, "fw", &J->X->fw);
	if (ex->g.cyl.h > 0 && J->X->nroots)
		xarr(J, "s", J->X->s, J->X->nroots);
	if (J->X->caps) {
		xarr(J, "t_cap", J->X->t_cap, 2);
		xarr(J, "rho2", J->X->rho2, 2);
	}
}

/* the plane's D, t = numerator/denominator and the case (plane, triangle) */
static void
exact_plane_eq(struct jout *J)
{
	xstr(J, "D", &J->X->D);
	xstr(J, "numerator", &J->X->num);
	xstr(J, "denominator", &J->X->den);
	if (J->X->ok)	/* a verdict only from a whole exact run */
		xcase(J, J->X->kase);
}

void
json_exact_plane(struct jout *J, const struct exercise *ex)
{
	(void)ex;
	exact_plane_eq(J);
	if (J->X->kase == RC_CASE_ONE)
		xstr(J, "t", &J->X->t);
}

void
json_exact_triangle(struct jout *J, const struct exercise *ex)
{
	(void)ex;
	xarr(J, "normal", J->X->N, 3);
	exact_plane_eq(J);
	if (J->X->kase == RC_CASE_PARALLEL)
		return;
	xstr(J, "t", &J->X->t);
	xarr(J, "point", J->X->P, 3);
	xarr(J, "dots", J->X->dots, 3);
	if (J->X->ok)
		xbool(J, "inside", J->X->inside);
}

void
json_exact_box(struct jout *J, const struct exercise *ex)
{
	int i;

	open_arr(J, "slabs");
	for (i = 0; i < ex->dim; i++) {
		open_obj(J);
		if (!J->X->t_near[i].inf) {
			xe_str(J, "t_at_min", &J->X->t_at_min[i]);
			xe_str(J, "t_at_max", &J->X->t_at_max[i]);
		}
		xe_str(J, "t_near", &J->X->t_near[i]);
		xe_str(J, "t_far", &J->X->t_far[i]);
		close_obj(J);
	}
	close_obj(J);
	xe_str(J, "tmin", &J->X->tmin);
	xe_str(J, "tmax", &J->X->tmax);
	if (J->X->ok)	/* a verdict only from a whole exact run */
		xcase(J, J->X->kase);
}

void
json_exact_bary(struct jout *J, const struct exercise *ex)
{
	xstr(J, "denominator", &J->X->bden);
	xstr(J, "num2", &J->X->num2);
	xstr(J, "num3", &J->X->num3);
	if (ex->dim == 3)
		xstr(J, "distance", &J->X->dist);
	if (J->X->ok)
		xbool(J, "inside", J->X->inside);
}

static void
exact_steps(struct jout *J, const struct exercise *ex)
{
	if (!J->X)
		return;
	key(J, "exact");
	open_obj(J);
	prims[ex->prim]->json_exact(J, ex);
	close_obj(J);
}

/* After steps: whether the exact values agree, or why there are none. */
static void
exact_tail(struct jout *J)
{
	if (!J->X)
		return;
	if (!J->X->ok)
		jstr(J, "exact_fallback", J->X->why);
	/* a radicand may keep a square factor (exact.h): exact, not simplest */
	if (J->X->unsimplified)
		xbool(J, "exact_radicand_unsimplified", 1);
	/* an agreement is claimed only from a complete exact run */
	if (!J->X->ok)
		return;
	xbool(J, "exact_agrees", J->X->agree);
	if (!J->X->agree) {
		jstr(J, "exact_disagreement", J->X->disagree);
		/* why, for a script: the typed numbers are not all doubles,
		   or else the library's own arithmetic */
		jstr(J, "exact_disagreement_reason", J->X->rounded ?
		    "inputs_rounded" : "computation");
	}
}

void
json_hits_ray(struct jout *J, const struct exercise *ex, const struct opts *op)
{
	const rc_result *r = &ex->res;
	int i;

	open_arr(J, "hits");
	for (i = 0; i < r->nhits; i++) {
		const rc_hit *h = &r->hits[i];

		open_obj(J);
		jnum(J, "t", h->t);
		if (op->method == RC_METHOD_STABLE)
			jnum(J, "t_err", h->t_err);
		if (J->X && J->X->hits_paired) {
			xstr(J, "t_exact", &J->X->hit[i].t);
			xarr(J, "point_exact", J->X->hit[i].p, ex->dim);
			/* the decimals of the text: those rounded */
			xnum(J, "t_rounded", &J->X->hit[i].t);
			xnum_arr(J, "point_rounded", J->X->hit[i].p, ex->dim);
		}
		jvec(J, "point", h->point, ex->dim);
		jvec(J, "normal", h->normal, ex->dim);
		jbool(J, "front", h->front);
		if (prims[ex->prim]->flags & PD_PARTS)
			jstr(J, "part", h->part == RC_PART_CAP0 ? "cap0" :
			    h->part == RC_PART_CAP1 ? "cap1" : "side");
		close_obj(J);
	}
	close_obj(J);
}

static void
quad(struct jout *J, const rc_quad_steps *q)
{
	jnum(J, "a", q->a);
	jnum(J, "b", q->b);
	jnum(J, "c", q->c);
	jnum(J, "discriminant", q->disc);
	jnum(J, "discriminant_err", q->disc_err);
}

/*
 * The stable roots' own values (methods qroots and haines), after the
 * case: q = -(b + sign(b) sqrt(disc))/2 and the roots q/a and c/q as
 * computed (two roots only: a tangent's is -b/2a).
 */
static void
quad_q(struct jout *J, const struct exercise *ex, const rc_quad_steps *q)
{
	if ((ex->method != RC_METHOD_QROOTS && ex->method != RC_METHOD_HAINES)
	    || ex->res.kase != RC_CASE_TWO)
		return;
	jnum(J, "q", q->q);
	jnum(J, "q_over_a", q->t_qa);
	jnum(J, "c_over_q", q->t_cq);
}

/* Haines et al.'s intermediate values, after the quadratic's. */
static void
haines(struct jout *J, const rc_quad_steps *q, int n)
{
	jvec(J, "f", q->f, n);
	jnum(J, "b_prime", -0.5 * q->b);
	jnum(J, "fd_over_a", q->h_s);
	jvec(J, "l", q->h_l, 3);
	jnum(J, "l2", q->h_l2);
}

/* The geometric method's steps under its own names, then the case. */
void
json_geometric(struct jout *J, const struct exercise *ex)
{
	const rc_geo_steps *g = &ex->res.steps.geometric;
	int n = ex->dim, k = ex->res.kase;

	jvec(J, "L", g->L, n);
	jnum(J, "d_length", g->len);
	jvec(J, "d_unit", g->dhat, n);
	jnum(J, "LL", g->LL);
	jnum(J, "r2", g->r2);
	jbool(J, "outside", g->outside);
	jnum(J, "t_ca", g->tca);
	if (k != RC_CASE_BEHIND && !(ex->res.flags & RC_FLAG_NONFINITE))
		jnum(J, "d2", g->d2);
	if (k == RC_CASE_ONE || k == RC_CASE_TWO) {
		jnum(J, "t_hc", g->thc);
		jvec(J, "t", g->t, k == RC_CASE_TWO ? 2 : 1);
	}
	jstr(J, "case", rc_case_name(k));
}

/* Moller-Trumbore's steps under its own names, up to its exit. */
void
json_mt(struct jout *J, const struct exercise *ex)
{
	const rc_triangle_steps *s = &ex->res.steps.triangle;
	const struct rc_mt_steps *m = &s->mt;

	jvec(J, "e1", m->e1, 3);
	jvec(J, "e2", m->e2, 3);
	jvec(J, "P", m->P, 3);
	jnum(J, "det", m->det);
	jstr(J, "case", rc_case_name(ex->res.kase));
	if (ex->res.kase == RC_CASE_PARALLEL)	/* det = 0 */
		return;
	jnum(J, "inv_det", m->inv_det);
	jvec(J, "T", m->T, 3);
	jnum(J, "u", m->u);
	jvec(J, "Q", m->Q, 3);
	jnum(J, "v", m->v);
	jnum(J, "t", m->t);
	jbool(J, "inside", s->inside);
	jvec(J, "barycentric", s->bary, 3);
}

void
json_box(struct jout *J, const struct exercise *ex)
{
	const rc_box_steps *s = &ex->res.steps.box;
	char ax[2] = { 0, 0 };
	int i;

	open_arr(J, "slabs");
	for (i = 0; i < ex->dim; i++) {
		const rc_slab *sl = &s->slab[i];

		open_obj(J);
		ax[0] = "xyz"[i];
		jstr(J, "axis", ax);
		if (!sl->zero) {
			jnum(J, "t_at_min", sl->t_at_min);
			jnum(J, "t_at_max", sl->t_at_max);
		}
		jnum(J, "t_near", sl->t_near);
		jnum(J, "t_far", sl->t_far);
		jbool(J, "swapped", sl->swapped);
		jbool(J, "zero", sl->zero);
		close_obj(J);
	}
	close_obj(J);
	if (ex->method == RC_METHOD_INVERSE) {
		double inv[3];

		for (i = 0; i < ex->dim; i++)
			inv[i] = s->slab[i].inv;
		jvec(J, "inv", inv, ex->dim);
	}
	jnum(J, "tmin", s->tmin);
	jnum(J, "tmax", s->tmax);
	jstr(J, "case", rc_case_name(ex->res.kase));
}

void
json_cylinder(struct jout *J, const struct exercise *ex)
{
	const rc_cylinder_steps *s = &ex->res.steps.cylinder;
	int i, n;

	jstr(J, "case", rc_case_name(ex->res.kase));
	quad(J, &s->q);
	quad_q(J, ex, &s->q);
	jvec(J, "axis_unit", s->w, 3);
	jbool(J, "finite", s->finite);
	if (!s->finite)
		return;
	jnum(J, "h", s->h);
	jbool(J, "open", s->open);
	n = ex->res.kase == RC_CASE_TWO ? 2 : ex->res.kase == RC_CASE_ONE ?
	    1 : 0;
	open_arr(J, "side");
	for (i = 0; i < n; i++) {
		open_obj(J);
		jnum(J, "t", s->q.t[i]);
		jnum(J, "s", s->s[i]);
		jbool(J, "ok", s->side_ok[i]);
		close_obj(J);
	}
	close_obj(J);
	open_arr(J, "caps");
	if (s->dw != 0 || ex->res.kase == RC_CASE_PARALLEL)
		for (i = 0; i < 2; i++) {
			open_obj(J);
			jnum(J, "t", s->t_cap[i]);
			jnum(J, "rho2", s->rho2[i]);
			jbool(J, "hit", s->cap_ok[i]);
			close_obj(J);
		}
	close_obj(J);
}

int
method_json(struct jout *J, const struct exercise *ex)
{
	const struct pmethod *m = prim_method(ex);

	if (m == NULL)
		return 0;
	m->json_steps(J, ex);
	return 1;
}

void
json_triangle(struct jout *J, const struct exercise *ex)
{
	const rc_triangle_steps *s = &ex->res.steps.triangle;
	int i;

	if (method_json(J, ex))
		return;
	jvec(J, "normal", s->normal, 3);
	jnum(J, "D", s->D);
	jnum(J, "numerator", s->num);
	jnum(J, "denominator", s->den);
	jstr(J, "case", rc_case_name(ex->res.kase));
	if (ex->res.kase == RC_CASE_PARALLEL)
		return;
	jnum(J, "t", s->t);
	jvec(J, "point", s->p, 3);
	open_arr(J, "cross");
	for (i = 0; i < 3; i++)
		jvec_raw(J, s->cross[i], 3);
	close_obj(J);
	jvec(J, "dots", s->dots, 3);
	jbool(J, "inside", s->inside);
	jvec(J, "barycentric", s->bary, 3);
	if (J->X && J->X->kase == RC_CASE_INSIDE) {
		xarr(J, "barycentric_exact", J->X->bary, 3);
		xnum_arr(J, "barycentric_rounded", J->X->bary, 3);
	}
}

void
json_sphere(struct jout *J, const struct exercise *ex)
{
	const rc_quad_steps *q = &ex->res.steps.sphere;

	if (method_json(J, ex))
		return;
	quad(J, q);
	jstr(J, "case", rc_case_name(ex->res.kase));
	if (ex->method == RC_METHOD_HAINES)
		haines(J, q, ex->dim);
	quad_q(J, ex, q);
}

void
json_plane(struct jout *J, const struct exercise *ex)
{
	const rc_result *r = &ex->res;

	jnum(J, "D", r->steps.plane.D);
	jnum(J, "numerator", r->steps.plane.num);
	jnum(J, "denominator", r->steps.plane.den);
	jstr(J, "case", rc_case_name(r->kase));
}

/* barycentric answers no ray: no hits */
void
json_hits_bary(struct jout *J, const struct exercise *ex, const struct opts *op)
{
	(void)ex;
	(void)op;
	open_arr(J, "hits");
	close_obj(J);
}

void
json_bary(struct jout *J, const struct exercise *ex)
{
	jvec(J, "barycentric", ex->bres.lambda, 3);
	jbool(J, "inside", ex->bres.inside);
	if (ex->dim == 3) {
		jvec(J, "normal", ex->bres.steps.normal, 3);
		jnum(J, "distance", ex->bres.steps.dist);
	}
	if (J->X) {
		xarr(J, "barycentric_exact", J->X->bary, 3);
		xnum_arr(J, "barycentric_rounded", J->X->bary, 3);
	}
}

void
show_json(const struct exercise *ex, const struct opts *op, struct exact *x)
{
	const struct prim_desc *pr = prims[ex->prim];
	const rc_result *r = &ex->res;
	struct jout jo, *J = &jo;

	J->X = x;
	J->digits = op->digits;
	jw_init(&J->w, 0);
	open_obj(J);
	jstr(J, "primitive", pr->name);
	jnum(J, "dimension", ex->dim);
	jstr(J, "method", rc_method_name(op->method));
	/* the ray's interval, when it is not the default [0, inf) */
	if (pr->kernel && interval_set(&ex->ray)) {
		jnum(J, "tmin", ex->ray.tmin);
		jnum(J, "tmax", ex->ray.tmax);
	}
	jbool(J, "hit", exercise_hit(ex));
	pr->json_hits(J, ex, op);
	key(J, "steps");
	open_obj(J);
	pr->json_steps(J, ex);
	/* (barycentric has no flags: its result has none) */
	if (r->flags & RC_FLAG_OVERFLOW)
		jbool(J, "overflow", 1);
	if (r->flags & RC_FLAG_NONFINITE)
		jbool(J, "nonfinite", 1);
	if (r->flags & RC_FLAG_DISAGREE)
		jbool(J, "notes_disagree", 1);
	exact_steps(J, ex);
	close_obj(J);
	exact_tail(J);
	close_obj(J);
	out_c('\n');
}

/* ------------------------------------------------------------------ */
/* The writers for a primitive's own file (prim.h). */

void
json_num(struct jout *J, const char *k, double x)
{
	jnum(J, k, x);
}

void
json_bool(struct jout *J, const char *k, int b)
{
	jbool(J, k, b);
}

void
json_str(struct jout *J, const char *k, const char *s)
{
	jstr(J, k, s);
}

void
json_vec(struct jout *J, const char *k, const double *v, int n)
{
	jvec(J, k, v, n);
}

const struct exact *
json_exact(struct jout *J)
{
	return J->X;
}

void
json_xstr(struct jout *J, const char *k, const xs *v)
{
	xstr(J, k, v);
}

void
json_xarr(struct jout *J, const char *k, const xs *v, int n)
{
	xarr(J, k, v, n);
}

void
json_xnum_arr(struct jout *J, const char *k, const xs *v, int n)
{
	xnum_arr(J, k, v, n);
}
