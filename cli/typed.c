/*
 * typed.c: the exercise as typed (issue 13 item 3).  When the exact
 * engine finished (X->ok), the derivation, --brief and the exit status
 * follow its reading of the words as typed, not the library's of their
 * nearest doubles: 0.3 means 3/10.  typed_exercise makes a copy of the
 * exercise whose answer is the exact one, every number in it the exact
 * value correctly rounded (xround.c), so that the printers, which read
 * an exercise, show that reading without knowing it.
 *
 * What the exact engine does not hold (the unit normals, a hit's part)
 * is the library's where the two readings have the same hits, else
 * computed here from the rounded point by the kernel's own formula.
 */
#include <assert.h>
#include <math.h>
#include <string.h>

#include "cli.h"
#include "prim.h"
#include "xround.h"

/* *x = v rounded, if v is valid and its double finite; else unchanged.
   1 when set (prim.h: typed_round, for a primitive's own typed hooks). */
int
typed_round(const xs *v, double *x)
{
	double y;

	if (xr_double(v, &y) != 0 || !isfinite(y))
		return 0;
	*x = y;
	return 1;
}

static void
unit(double *v, int n)
{
	double s = 0;
	int i;

	for (i = 0; i < n; i++)
		s += v[i] * v[i];
	s = sqrt(s);
	for (i = 0; s > 0 && i < n; i++)
		v[i] /= s;
}

/* Is the exact t inside the typed interval [tmin, tmax]? */
static int
in_interval(const struct exact *X, const xs *t, int *in)
{
	int lo, hi = -1;

	assert(X->ray_lo.k == NULL && (X->ray_hi_inf || X->ray_hi.k == NULL));
	if (xr_cmp(t, X->ray_lo.a.r, &lo) != 0 ||
	    (!X->ray_hi_inf && xr_cmp(t, X->ray_hi.a.r, &hi) != 0))
		return -1;
	*in = lo >= 0 && hi <= 0;
	return 0;
}

/*
 * The normal and part of typed hit i, where the library has no hit
 * paired with it (the prim_desc.typed_normal hooks): the kernels'
 * formulas (raycalc.h), on the library's doubles of the primitive and
 * the rounded point h->point.  h->normal is zero and h->part
 * RC_PART_SURFACE on entry.
 */
void
typed_normal_sphere(const struct exercise *ex, const struct exact *X, int i,
    rc_hit *h)
{
	int j;

	(void)X;
	(void)i;
	for (j = 0; j < ex->dim; j++)
		h->normal[j] = (h->point[j] - ex->g.sphere.c[j]) /
		    ex->g.sphere.r;
}

void
typed_normal_cylinder(const struct exercise *ex, const struct exact *X,
    int i, rc_hit *h)
{
	const double *w = ex->res.steps.cylinder.w;
	double f[3], fw = 0;
	int j, k;

	/* a cap's t: on it (an open cylinder's rims are its side's) */
	for (j = 0; j < 2 && X->caps && !ex->g.cyl.open; j++)
		if (exact_equal(&X->hit[i].t, &X->t_cap[j])) {
			h->part = j ? RC_PART_CAP1 : RC_PART_CAP0;
			for (k = 0; k < 3; k++)
				h->normal[k] = j ? w[k] : -w[k];
			return;
		}
	for (j = 0; j < 3; j++) {
		f[j] = h->point[j] - ex->g.cyl.c[j];
		fw += f[j] * w[j];
	}
	for (j = 0; j < 3; j++)
		h->normal[j] = (f[j] - fw * w[j]) / ex->g.cyl.r;
}

void
typed_normal_plane(const struct exercise *ex, const struct exact *X, int i,
    rc_hit *h)
{
	(void)X;
	(void)i;
	memcpy(h->normal, ex->g.plane.n, sizeof h->normal);
	unit(h->normal, ex->dim);
}

void
typed_normal_triangle(const struct exercise *ex, const struct exact *X,
    int i, rc_hit *h)
{
	int j;

	memcpy(h->normal, ex->res.steps.triangle.normal, sizeof h->normal);
	unit(h->normal, 3);
	for (j = 0; j < 3; j++)
		(void)typed_round(&X->bary[j], &h->bary[j]);
	(void)i;
}

/* the face of the slab whose t_near (entry) or t_far (exit) this t is */
void
typed_normal_box(const struct exercise *ex, const struct exact *X, int i,
    rc_hit *h)
{
	int j;

	for (j = 0; j < ex->dim; j++) {
		double s = ex->ray.d[j] > 0 ? 1 : -1;

		if (X->t_near[j].inf || X->t_far[j].inf)
			continue;
		if (exact_equal(&X->hit[i].t, &X->t_near[j].v))
			h->normal[j] = -s;
		else if (exact_equal(&X->hit[i].t, &X->t_far[j].v))
			h->normal[j] = s;
		else
			continue;
		h->part = RC_PART_FACE_X + j;
		break;
	}
}

/*
 * The steps that the derivation branches on or prints beside the case
 * (the prim_desc.typed_steps hooks), rounded from X into r.
 */
void
typed_steps_sphere(const struct exercise *ex, const struct exact *X,
    rc_result *r)
{
	int i;

	if (ex->method == RC_METHOD_GEOMETRIC)
		return;
	for (i = 0; i < X->nroots; i++)
		(void)typed_round(&X->root[i], &r->steps.sphere.t[i]);
}

void
typed_steps_cylinder(const struct exercise *ex, const struct exact *X,
    rc_result *r)
{
	int i;

	(void)ex;
	for (i = 0; i < X->nroots; i++) {
		(void)typed_round(&X->root[i], &r->steps.cylinder.q.t[i]);
		(void)typed_round(&X->s[i], &r->steps.cylinder.s[i]);
		r->steps.cylinder.side_ok[i] = X->side_ok[i];
	}
	for (i = 0; i < 2 && X->caps; i++) {
		(void)typed_round(&X->t_cap[i], &r->steps.cylinder.t_cap[i]);
		(void)typed_round(&X->rho2[i], &r->steps.cylinder.rho2[i]);
		r->steps.cylinder.cap_ok[i] = X->cap_ok[i];
	}
}

void
typed_steps_plane(const struct exercise *ex, const struct exact *X,
    rc_result *r)
{
	(void)ex;
	if (X->kase == RC_CASE_ONE)
		(void)typed_round(&X->t, &r->steps.plane.t);
}

void
typed_steps_triangle(const struct exercise *ex, const struct exact *X,
    rc_result *r)
{
	int i;

	if (ex->method == RC_METHOD_MT || X->kase == RC_CASE_PARALLEL)
		return;
	r->steps.triangle.inside = X->inside;
	(void)typed_round(&X->t, &r->steps.triangle.t);
	for (i = 0; i < 3; i++) {
		(void)typed_round(&X->P[i], &r->steps.triangle.p[i]);
		(void)typed_round(&X->bary[i], &r->steps.triangle.bary[i]);
		(void)typed_round(&X->dots[i], &r->steps.triangle.dots[i]);
	}
}

void
typed_steps_box(const struct exercise *ex, const struct exact *X,
    rc_result *r)
{
	(void)ex;
	if (!X->tmin.inf)
		(void)typed_round(&X->tmin.v, &r->steps.box.tmin);
	if (!X->tmax.inf)
		(void)typed_round(&X->tmax.v, &r->steps.box.tmax);
}

static int
typed_ray(const struct exercise *ex, const struct exact *X,
    struct exercise *t)
{
	rc_result *r = &t->res;
	int i, j, in;

	assert(X->nhits >= 0 && X->nhits <= RC_MAX_HITS);
	r->kase = X->kase;
	r->nhits = X->nhits;
	r->hit = 0;
	r->nearest = -1;
	for (i = 0; i < X->nhits; i++) {
		rc_hit *h = &r->hits[i];

		if (X->hits_paired)
			*h = ex->res.hits[i];
		else
			memset(h, 0, sizeof *h);
		if (!typed_round(&X->hit[i].t, &h->t) ||
		    in_interval(X, &X->hit[i].t, &in) != 0)
			return -1;
		for (j = 0; j < ex->dim; j++)
			if (!typed_round(&X->hit[i].p[j], &h->point[j]))
				return -1;
		/* the library has no t of its own here: the bound is that
		   of the correct rounding, half an ulp */
		if (!X->hits_paired) {
			memset(h->normal, 0, sizeof h->normal);
			h->part = RC_PART_SURFACE;
			if (prims[ex->prim]->typed_normal)
				prims[ex->prim]->typed_normal(ex, X, i, h);
			h->t_err = (nextafter(fabs(h->t), INFINITY) -
			    fabs(h->t)) / 2;
		}
		h->front = in;
		if (in && !r->hit) {
			r->hit = 1;
			r->nearest = i;
		}
	}
	if (prims[ex->prim]->typed_steps)
		prims[ex->prim]->typed_steps(ex, X, r);
	/* the doubles' signs against their robust verdict: the typed
	   signs and verdict are one exact computation */
	r->flags &= ~(unsigned)RC_FLAG_DISAGREE;
	/* the library's refinement was of its own hits, not of these */
	if (!X->hits_paired)
		r->flags &= ~(unsigned)RC_FLAG_REFINED;
	return 0;
}

int
typed_exercise(const struct exercise *ex, const struct exact *X,
    struct exercise *t)
{
	int i, st = 0;

	assert(ex != NULL && t != NULL);
	*t = *ex;
	if (X == NULL || !X->ok)
		return 0;
	if (prims[ex->prim]->kernel == NULL) {
		t->bres.inside = X->inside;
		for (i = 0; i < 3; i++)
			(void)typed_round(&X->bary[i], &t->bres.lambda[i]);
	} else
		st = typed_ray(ex, X, t);
	if (st != 0) {
		*t = *ex;
		return 0;
	}
	return 1;
}
