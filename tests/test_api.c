/*
 * test_api.c: the robustness table of the public API (issue 7).
 *
 * Every public function of lib/raycalc.h is called with what its header
 * says it must survive: NULL for each pointer (RC_ENULL), NaN and the
 * infinities in each input component (RC_ENONFINITE), and the degenerate
 * inputs each kernel names (zero direction, normal or axis, radius <= 0,
 * h < 0, min > max, collinear or coincident vertices, a bad dimension or
 * method), each with the status code documented for it.  On every status
 * but RC_OK the result must be zeroed: the test fills it with a byte
 * pattern first and checks that no byte of it survives (nearest may be
 * -1, "no front hit").  In 2D every z component is ignored, a NaN
 * included, as the header says.  The name
 * functions are called out of range.  Normal cases are test_lib's.
 *
 * IDs: api-PRIM-N (one check per table row; a row runs every method the
 * primitive has and names the first that fails), api-names-N.
 */
#include <float.h>
#include <limits.h>
#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <string.h>

#include "raycalc.h"
#include "check.h"

enum { SPHERE, CYLINDER, PLANE, TRIANGLE, BOX, BARY, DISK, NPRIM };
static const char *const pname[NPRIM] = {
	"sphere", "cylinder", "plane", "triangle", "box", "bary", "disk"
};
/* Methods each kernel documents, -1 ended. */
static const int methods[NPRIM][6] = {
	{ RC_METHOD_STABLE, RC_METHOD_TEXTBOOK, RC_METHOD_QROOTS,
	    RC_METHOD_HAINES, RC_METHOD_GEOMETRIC, -1 },
	{ RC_METHOD_STABLE, RC_METHOD_TEXTBOOK, RC_METHOD_QROOTS, -1 },
	{ RC_METHOD_STABLE, RC_METHOD_TEXTBOOK, -1 },
	{ RC_METHOD_STABLE, RC_METHOD_TEXTBOOK, RC_METHOD_MT, -1 },
	{ RC_METHOD_STABLE, RC_METHOD_TEXTBOOK, RC_METHOD_INVERSE, -1 },
	{ RC_METHOD_STABLE, -1 },	/* rc_barycentric has no method */
	{ RC_METHOD_STABLE, RC_METHOD_TEXTBOOK, -1 },
};

/* Every input of every kernel, so that a row can name a field. */
struct args {
	rc_ray ray;
	rc_sphere s;
	rc_cylinder cy;
	rc_plane pl;
	rc_triangle tri;
	rc_box box;
	double A[3], B[3], C[3], P[3];
	int bdim;
	unsigned need;
	rc_disk dk;
};

/* Valid inputs that hit: each row changes one thing. */
static void
base(struct args *a)
{
	static const struct args b = {
		{ { 0, 0, -5 }, { 0, 0, 1 }, 3, 0, INFINITY },
		{ { 0, 0, 0 }, 1 },
		{ { 0, 0, 0 }, { 1, 0, 0 }, 1, 0, 0 },
		{ { 0, 0, 1 }, 2, { 0, 0, 2 }, 0 },
		{ { -1, -1, 0 }, { 4, 0, 0 }, { 0, 4, 0 } },
		{ { -1, -1, -1 }, { 1, 1, 1 } },
		{ 0, 0, 0 }, { 4, 0, 0 }, { 0, 4, 0 }, { 1, 1, 0 },
		3, RC_NEED_EVERYTHING,
		{ { 0, 0, 0 }, { 0, 0, 1 }, 1 }
	};

	*a = b;
}

/* Which pointer to pass as NULL: bit k is the k-th pointer argument. */
#define NUL_RES (1u << 7)

static int
call(int prim, const struct args *a, int method, unsigned nul, void *res)
{
	const rc_ray *ray = (nul & 1) ? NULL : &a->ray;
	rc_result *r = (nul & NUL_RES) ? NULL : res;

	switch (prim) {
	case SPHERE:
		return rc_ray_sphere(ray, (nul & 2) ? NULL : &a->s, a->need,
		    method, r);
	case CYLINDER:
		return rc_ray_cylinder(ray, (nul & 2) ? NULL : &a->cy, a->need,
		    method, r);
	case PLANE:
		return rc_ray_plane(ray, (nul & 2) ? NULL : &a->pl, a->need,
		    method, r);
	case TRIANGLE:
		return rc_ray_triangle(ray, (nul & 2) ? NULL : &a->tri, a->need,
		    method, r);
	case BOX:
		return rc_ray_box(ray, (nul & 2) ? NULL : &a->box, a->need,
		    method, r);
	case DISK:
		return rc_ray_disk(ray, (nul & 2) ? NULL : &a->dk, a->need,
		    method, r);
	default:
		return rc_barycentric((nul & 1) ? NULL : a->A,
		    (nul & 2) ? NULL : a->B, (nul & 4) ? NULL : a->C,
		    (nul & 8) ? NULL : a->P, a->bdim, a->need,
		    (nul & NUL_RES) ? NULL : (rc_bary_result *)res);
	}
}

static int
has_nan(const double *v, int n)
{
	int i;

	for (i = 0; i < n; i++)
		if (isnan(v[i]))
			return 1;
	return 0;
}

/*
 * What a failed call promises (raycalc.h): the header zeroed, with
 * nearest = -1, so that no hit can be read; for barycentric the lambdas,
 * the verdict and the flags zeroed.
 */
static int
failed_header(int prim, const void *res)
{
	const rc_result *r = res;
	const rc_bary_result *b = res;

	if (prim == BARY)
		return b->lambda[0] == 0 && b->lambda[1] == 0 &&
		    b->lambda[2] == 0 && b->inside == 0 && b->flags == 0;
	return r->hit == 0 && r->nhits == 0 && r->nearest == -1 &&
	    r->kase == 0 && r->flags == 0;
}

/*
 * Run one row over every method; 0 if all behave, else -1 with why.
 * want RC_OK also asks for no NaN in the hits (or the lambdas) of the
 * default method.
 */
static int
run(int prim, const struct args *a, unsigned nul, int want, int only,
    char *why, size_t n)
{
	union {
		rc_result r;
		rc_bary_result b;
	} res;
	int i, m, st;

	for (i = 0; (m = methods[prim][i]) >= 0; i++) {
		if (only >= 0 && m != only)
			continue;
		memset(&res, 0xa5, sizeof res);
		st = call(prim, a, m, nul, &res);
		if (st != want) {
			snprintf(why, n, "method %s: status %d (%s), want %d (%s)",
			    rc_method_name(m), st, rc_strerror(st), want,
			    rc_strerror(want));
			return -1;
		}
		if (st != RC_OK && !(nul & NUL_RES) && !failed_header(prim,
		    &res)) {
			snprintf(why, n, "method %s: status %d but the result's "
			    "header is not zeroed (hit %d nhits %d nearest %d)",
			    rc_method_name(m), st, res.r.hit, res.r.nhits,
			    res.r.nearest);
			return -1;
		}
		if (st == RC_OK && m == RC_METHOD_STABLE && prim == BARY &&
		    has_nan(res.b.lambda, 3)) {
			snprintf(why, n, "NaN lambda");
			return -1;
		}
		if (st == RC_OK && m == RC_METHOD_STABLE && prim != BARY) {
			int h;

			if (res.r.nhits < 0 || res.r.nhits > RC_MAX_HITS) {
				snprintf(why, n, "nhits %d", res.r.nhits);
				return -1;
			}
			for (h = 0; h < res.r.nhits; h++)
				if (isnan(res.r.hits[h].t) ||
				    has_nan(res.r.hits[h].point, 3) ||
				    has_nan(res.r.hits[h].normal, 3) ||
				    has_nan(res.r.hits[h].bary, 3)) {
					const rc_hit *x = &res.r.hits[h];

					snprintf(why, n, "NaN in hit %d: t %g point "
					    "(%g, %g, %g) normal (%g, %g, %g) bary "
					    "(%g, %g, %g)", h, x->t, x->point[0],
					    x->point[1], x->point[2], x->normal[0],
					    x->normal[1], x->normal[2], x->bary[0],
					    x->bary[1], x->bary[2]);
					return -1;
				}
		}
	}
	return 0;
}

static int seq[NPRIM];

static void
row(int prim, const struct args *a, unsigned nul, int want, int only,
    const char *what)
{
	char id[64], why[256];
	int ok;

	snprintf(id, sizeof id, "api-%s-%d", pname[prim], ++seq[prim]);
	ok = run(prim, a, nul, want, only, why, sizeof why) == 0;
	check_report(ok, id, what, why);
}

/* The double inputs of each primitive, by offset in struct args. */
struct field {
	const char *name;
	size_t off;
	int n;		/* components */
};
#define F(name, member, n) { name, offsetof(struct args, member), n }
static const struct field fields[NPRIM][7] = {
	{ F("o", ray.o, 3), F("d", ray.d, 3), F("c", s.c, 3), F("r", s.r, 1) },
	{ F("o", ray.o, 3), F("d", ray.d, 3), F("c", cy.c, 3),
	    F("axis", cy.axis, 3), F("r", cy.r, 1), F("h", cy.h, 1) },
	{ F("o", ray.o, 3), F("d", ray.d, 3), F("n", pl.n, 3), F("D", pl.D, 1) },
	{ F("o", ray.o, 3), F("d", ray.d, 3), F("A", tri.A, 3),
	    F("B", tri.B, 3), F("C", tri.C, 3) },
	{ F("o", ray.o, 3), F("d", ray.d, 3), F("min", box.min, 3),
	    F("max", box.max, 3) },
	{ F("A", A, 3), F("B", B, 3), F("C", C, 3), F("P", P, 3) },
	{ F("o", ray.o, 3), F("d", ray.d, 3), F("c", dk.c, 3), F("n", dk.n, 3),
	    F("r", dk.r, 1) },
};

static double *
at(struct args *a, const struct field *f, int k)
{
	return (double *)((char *)a + f->off) + k;
}

/*
 * The base inputs with no zero component where one multiplies another
 * (the ray's direction, the plane's normal, the axis, the centres), so
 * that an infinite component never meets a zero: inf * 0 is NaN, which
 * any check catches, while inf * 2 is inf, and x / inf is 0, which a
 * check on the quotient alone does not (the textbook plane once took an
 * infinite d[0] against n = (1, 1, 1) for a hit at t = 0).  Still hits.
 */
static void
dense(struct args *a)
{
	static const double o[3] = { 0.25, 0.5, -5 }, d[3] = { 0.0625, 0.125, 1 };
	static const double n[3] = { 0.5, 0.25, 1 }, w[3] = { 0.25, 0.5, 1 };
	int i;

	base(a);
	for (i = 0; i < 3; i++) {
		a->ray.o[i] = o[i];
		a->ray.d[i] = d[i];
		a->s.c[i] = 0.125 * (i + 1);
		a->cy.c[i] = 0.125 * (i + 1);
		a->cy.axis[i] = w[i];
		a->pl.n[i] = n[i];
		a->dk.c[i] = 0.125 * (i + 1);
		a->dk.n[i] = n[i];
	}
	a->pl.D = 1;
	a->dk.r = 4;
}

/*
 * One non-finite value in each input component, of the base inputs and
 * of the dense ones, for each need: RC_ENONFINITE from every method.
 */
static void
nonfinite_rows(int prim, int dim)
{
	static const char *const vname[3] = { "NaN", "inf", "-inf" };
	static const char *const bname[2] = { "", " dense" };
	static const unsigned needs[3] = { RC_NEED_HIT, RC_NEED_T,
	    RC_NEED_EVERYTHING };
	const double val[3] = { NAN, INFINITY, -INFINITY };
	const struct field *f;
	struct args a;
	char what[160];
	int k, v, b, nd;

	for (b = 0; b < 2; b++)
		for (nd = 0; nd < 3; nd++)
			for (f = fields[prim]; f->name; f++)
				for (k = 0; k < (f->n == 1 ? 1 : dim); k++)
					for (v = 0; v < 3; v++) {
						if (b)
							dense(&a);
						else
							base(&a);
						a.need = needs[nd];
						a.ray.dim = a.bdim = dim;
						*at(&a, f, k) = val[v];
						snprintf(what, sizeof what, "%dD%s need "
						    "%#x %s[%d] = %s: RC_ENONFINITE",
						    dim, bname[b], needs[nd], f->name,
						    f->n == 1 ? 0 : k, vname[v]);
						row(prim, &a, 0, RC_ENONFINITE, -1,
						    what);
					}
}

/* 2D ignores every z component (the header: "treats as 0"), NaN too. */
static void
ignored_z_rows(int prim)
{
	const struct field *f;
	struct args a;
	char what[128];

	for (f = fields[prim]; f->name; f++) {
		if (f->n != 3)
			continue;
		base(&a);
		a.ray.dim = a.bdim = 2;
		a.ray.o[1] = -5;
		a.ray.d[1] = 1;
		a.pl.n[1] = 1;		/* (0, 0, 1) is zero in 2D */
		*at(&a, f, 2) = NAN;
		snprintf(what, sizeof what, "2D %s[2] = NaN (ignored): RC_OK, "
		    "no NaN", f->name);
		row(prim, &a, 0, RC_OK, RC_METHOD_STABLE, what);
	}
}

static void
null_rows(int prim)
{
	static const char *const kname[] = { "ray", "primitive" };
	static const char *const bname[] = { "A", "B", "C", "P" };
	struct args a;
	char what[128];
	int k, nptr = prim == BARY ? 4 : 2;

	for (k = 0; k < nptr; k++) {
		base(&a);
		snprintf(what, sizeof what, "NULL %s: RC_ENULL, header zeroed",
		    prim == BARY ? bname[k] : kname[k]);
		row(prim, &a, 1u << k, RC_ENULL, -1, what);
	}
	base(&a);
	row(prim, &a, NUL_RES, RC_ENULL, -1, "NULL result: RC_ENULL");
	base(&a);
	row(prim, &a, NUL_RES | 1, RC_ENULL, -1, "all NULL: RC_ENULL");
}

/* Rows common to the ray kernels. */
static void
ray_rows(int prim)
{
	struct args a;
	int m;

	base(&a);
	row(prim, &a, 0, RC_OK, -1, "the base case: RC_OK");
	base(&a);
	a.ray.d[0] = a.ray.d[1] = a.ray.d[2] = 0;
	row(prim, &a, 0, RC_EDIRECTION, -1, "d = 0: RC_EDIRECTION");
	base(&a);
	a.ray.d[2] = -0.0;
	a.ray.d[0] = a.ray.d[1] = 0;
	row(prim, &a, 0, RC_EDIRECTION, -1, "d = (0, 0, -0): RC_EDIRECTION");
	base(&a);
	a.ray.d[2] = 4.9406564584124654e-324;
	row(prim, &a, 0, RC_OK, -1, "d subnormal (not zero): RC_OK, no NaN");
	base(&a);
	a.ray.d[2] = DBL_MAX;
	a.ray.o[2] = -DBL_MAX;
	row(prim, &a, 0, RC_OK, -1, "o, d at DBL_MAX: RC_OK, no NaN");
	base(&a);
	a.ray.o[0] = a.ray.o[1] = 1e-300;
	a.ray.d[0] = a.ray.d[1] = -1e300;
	row(prim, &a, 0, RC_OK, -1, "o tiny, d huge: RC_OK, no NaN");
	base(&a);
	a.ray.dim = 0;
	row(prim, &a, 0, RC_EDIM, -1, "dim 0: RC_EDIM");
	base(&a);
	a.ray.dim = 1;
	row(prim, &a, 0, RC_EDIM, -1, "dim 1: RC_EDIM");
	base(&a);
	a.ray.dim = 4;
	row(prim, &a, 0, RC_EDIM, -1, "dim 4: RC_EDIM");
	base(&a);
	a.ray.dim = INT_MIN;
	row(prim, &a, 0, RC_EDIM, -1, "dim INT_MIN: RC_EDIM");
	for (m = -1; m <= RC_NMETHOD; m++) {
		int i, known = 0;
		char what[96];
		union {
			rc_result r;
		} res;
		char id[64];
		int st;

		for (i = 0; methods[prim][i] >= 0; i++)
			known |= methods[prim][i] == m;
		if (known)
			continue;
		base(&a);
		memset(&res, 0xa5, sizeof res);
		st = call(prim, &a, m, 0, &res);
		snprintf(id, sizeof id, "api-%s-%d", pname[prim], ++seq[prim]);
		snprintf(what, sizeof what, "method %d (%s): RC_EMETHOD, "
		    "header zeroed", m, rc_method_name(m) ? rc_method_name(m) :
		    "out of range");
		{
			char why[128];

			snprintf(why, sizeof why, "status %d (%s)%s", st,
			    rc_strerror(st), failed_header(prim, &res) ? "" :
			    ", header not zeroed");
			check_report(st == RC_EMETHOD &&
			    failed_header(prim, &res), id, what, why);
		}
	}
	base(&a);
	a.need = 0;
	row(prim, &a, 0, RC_OK, -1, "need 0: RC_OK");
	base(&a);
	a.need = RC_NEED_HIT;
	row(prim, &a, 0, RC_OK, -1, "need HIT only: RC_OK");
	base(&a);
	a.need = ~0u;
	row(prim, &a, 0, RC_OK, -1, "need with unknown bits: RC_OK");
	base(&a);
	a.ray.d[0] = a.ray.d[1] = a.ray.d[2] = 0;
	a.ray.o[0] = NAN;
	row(prim, &a, 1, RC_ENULL, -1, "NULL ray before NaN: RC_ENULL");
}

static void
sphere_rows(void)
{
	struct args a;

	base(&a);
	a.s.r = 0;
	row(SPHERE, &a, 0, RC_ERADIUS, -1, "r = 0: RC_ERADIUS");
	base(&a);
	a.s.r = -0.0;
	row(SPHERE, &a, 0, RC_ERADIUS, -1, "r = -0: RC_ERADIUS");
	base(&a);
	a.s.r = -1;
	row(SPHERE, &a, 0, RC_ERADIUS, -1, "r = -1: RC_ERADIUS");
	base(&a);
	a.s.r = 4.9406564584124654e-324;
	row(SPHERE, &a, 0, RC_OK, -1, "r subnormal: RC_OK, no NaN");
	base(&a);
	a.s.r = DBL_MAX;
	row(SPHERE, &a, 0, RC_OK, -1, "r = DBL_MAX: RC_OK, no NaN");
	base(&a);
	a.ray.dim = 2;
	a.ray.o[2] = a.ray.d[2] = a.s.c[2] = 7;
	a.ray.o[1] = -5;
	a.ray.d[1] = 1;
	row(SPHERE, &a, 0, RC_OK, -1, "2D with junk z: RC_OK");
}

static void
cylinder_rows(void)
{
	struct args a;

	base(&a);
	a.cy.axis[0] = a.cy.axis[1] = a.cy.axis[2] = 0;
	row(CYLINDER, &a, 0, RC_EAXIS, -1, "axis = 0: RC_EAXIS");
	base(&a);
	a.cy.r = 0;
	row(CYLINDER, &a, 0, RC_ERADIUS, -1, "r = 0: RC_ERADIUS");
	base(&a);
	a.cy.r = -2;
	row(CYLINDER, &a, 0, RC_ERADIUS, -1, "r = -2: RC_ERADIUS");
	base(&a);
	a.cy.h = -1;
	row(CYLINDER, &a, 0, RC_EHEIGHT, -1, "h = -1: RC_EHEIGHT");
	base(&a);
	a.cy.h = -4.9406564584124654e-324;
	row(CYLINDER, &a, 0, RC_EHEIGHT, -1, "h = -min subnormal: RC_EHEIGHT");
	base(&a);
	a.cy.h = 0;
	row(CYLINDER, &a, 0, RC_OK, -1, "h = 0 (infinite): RC_OK");
	base(&a);
	a.cy.h = 2;
	a.cy.c[0] = -1;
	row(CYLINDER, &a, 0, RC_OK, -1, "h = 2 (capped): RC_OK");
	base(&a);
	a.ray.dim = 2;
	row(CYLINDER, &a, 0, RC_EDIM, -1, "dim 2: RC_EDIM (3D only)");
	base(&a);
	a.ray.d[0] = 0;
	a.ray.d[2] = 0;
	a.ray.d[1] = 0;
	a.cy.axis[0] = 0;
	row(CYLINDER, &a, 0, RC_EDIRECTION, -1,
	    "d = 0 and axis = 0: an error, not a crash");
	base(&a);
	a.cy.axis[0] = 1e-300;
	row(CYLINDER, &a, 0, RC_OK, -1, "axis tiny (1e-300): RC_OK, no NaN");
	base(&a);
	a.cy.axis[0] = 1e300;
	a.cy.axis[1] = 1e300;
	row(CYLINDER, &a, 0, RC_OK, -1, "axis huge (1e300): RC_OK, no NaN");
}

static void
plane_rows(void)
{
	struct args a;

	base(&a);
	a.pl.n[0] = a.pl.n[1] = a.pl.n[2] = 0;
	row(PLANE, &a, 0, RC_ENORMAL, -1, "n = 0: RC_ENORMAL");
	base(&a);
	a.pl.n[0] = a.pl.n[1] = a.pl.n[2] = 0;
	a.pl.has_point = 1;
	row(PLANE, &a, 0, RC_ENORMAL, -1, "n = 0 with a point: RC_ENORMAL");
	base(&a);
	a.ray.dim = 2;
	a.ray.d[0] = 1;
	a.pl.n[2] = 5;
	a.pl.n[0] = a.pl.n[1] = 0;
	row(PLANE, &a, 0, RC_ENORMAL, -1,
	    "2D, n = (0, 0, 5): z ignored, so RC_ENORMAL");
	base(&a);
	a.pl.has_point = 1;
	a.pl.p[0] = NAN;
	row(PLANE, &a, 0, RC_ENONFINITE, -1, "p[0] NaN with has_point: "
	    "RC_ENONFINITE");
	base(&a);
	a.pl.has_point = 1;
	a.pl.p[2] = INFINITY;
	row(PLANE, &a, 0, RC_ENONFINITE, -1, "p[2] inf with has_point: "
	    "RC_ENONFINITE");
	base(&a);
	a.pl.has_point = 1;
	a.pl.D = NAN;
	row(PLANE, &a, 0, RC_OK, -1, "D NaN with has_point (D not read): "
	    "RC_OK");
	base(&a);
	a.ray.d[2] = 0;
	a.ray.d[0] = 1;
	row(PLANE, &a, 0, RC_OK, -1, "parallel: RC_OK");
}

static void
triangle_rows(void)
{
	struct args a;

	base(&a);
	a.tri.C[0] = 9;		/* A + 2 (B - A) */
	a.tri.C[1] = 1;
	row(TRIANGLE, &a, 0, RC_EDEGENERATE, -1, "collinear: RC_EDEGENERATE");
	base(&a);
	memcpy(a.tri.B, a.tri.A, sizeof a.tri.B);
	row(TRIANGLE, &a, 0, RC_EDEGENERATE, -1, "A = B: RC_EDEGENERATE");
	base(&a);
	memcpy(a.tri.B, a.tri.A, sizeof a.tri.B);
	memcpy(a.tri.C, a.tri.A, sizeof a.tri.C);
	row(TRIANGLE, &a, 0, RC_EDEGENERATE, -1, "A = B = C: "
	    "RC_EDEGENERATE");
	base(&a);
	memset(&a.tri, 0, sizeof a.tri);
	a.tri.B[0] = a.tri.B[2] = ldexp(1, -1000);
	a.tri.C[0] = a.tri.C[2] = ldexp(1, -999);
	row(TRIANGLE, &a, 0, RC_EDEGENERATE, -1, "collinear at 2^-1000: "
	    "RC_EDEGENERATE");
	base(&a);
	a.tri.C[0] = 9 * 0x1p900;	/* A + 2 (B - A), scaled */
	a.tri.C[1] = 0x1p900;
	a.tri.A[0] = a.tri.A[1] = -0x1p900;
	a.tri.B[0] = 4 * 0x1p900;
	row(TRIANGLE, &a, 0, RC_EDEGENERATE, -1, "collinear at 2^900 "
	    "(AB x AC overflows in double): RC_EDEGENERATE");
	base(&a);
	a.tri.A[0] = 0; a.tri.A[1] = 0; a.tri.A[2] = 0;
	a.tri.B[0] = 1e-200; a.tri.B[1] = 0; a.tri.B[2] = 0;
	a.tri.C[0] = 0; a.tri.C[1] = 1e-200; a.tri.C[2] = 0;
	a.ray.o[0] = a.ray.o[1] = 1e-201;
	row(TRIANGLE, &a, 0, RC_OK, -1, "tiny (1e-200) but not degenerate: "
	    "RC_OK (AB x AC underflows in double)");
	base(&a);
	a.ray.dim = 2;
	row(TRIANGLE, &a, 0, RC_EDIM, -1, "dim 2: RC_EDIM (3D only)");
	base(&a);
	a.ray.d[2] = 0;
	a.ray.d[0] = 1;
	row(TRIANGLE, &a, 0, RC_OK, -1, "parallel: RC_OK");
}

static void
box_rows(void)
{
	struct args a;
	char what[64];
	int k;

	for (k = 0; k < 3; k++) {
		base(&a);
		a.box.min[k] = 2;
		snprintf(what, sizeof what, "min > max on axis %c: RC_EBOX",
		    "xyz"[k]);
		row(BOX, &a, 0, RC_EBOX, -1, what);
	}
	base(&a);
	a.box.min[0] = a.box.max[0];
	row(BOX, &a, 0, RC_OK, -1, "zero thickness: RC_OK");
	base(&a);
	a.box.min[0] = a.box.max[0] = 0;
	a.box.min[1] = a.box.max[1] = 0;
	a.box.min[2] = a.box.max[2] = 0;
	row(BOX, &a, 0, RC_OK, -1, "a point box: RC_OK");
	base(&a);
	a.ray.dim = 2;
	a.box.min[2] = 5;
	a.box.max[2] = -5;
	a.ray.o[1] = -5;
	a.ray.d[1] = 1;
	a.ray.d[2] = 0;
	row(BOX, &a, 0, RC_OK, -1, "2D with min.z > max.z (z ignored): RC_OK");
	base(&a);
	a.box.min[0] = -0.0;
	a.box.max[0] = 0.0;
	row(BOX, &a, 0, RC_OK, -1, "min -0, max +0: RC_OK");
	base(&a);
	a.box.min[0] = -DBL_MAX;
	a.box.max[0] = DBL_MAX;
	row(BOX, &a, 0, RC_OK, -1, "min, max at +-DBL_MAX: RC_OK, no NaN");
}

static void
bary_rows(void)
{
	struct args a;

	base(&a);
	row(BARY, &a, 0, RC_OK, -1, "the base case: RC_OK");
	base(&a);
	a.bdim = 2;
	row(BARY, &a, 0, RC_OK, -1, "2D: RC_OK");
	base(&a);
	a.C[0] = 8;
	a.C[1] = 0;
	row(BARY, &a, 0, RC_EDEGENERATE, -1, "3D collinear: RC_EDEGENERATE");
	base(&a);
	a.bdim = 2;
	a.C[0] = 8;
	a.C[1] = 0;
	a.C[2] = 9;
	row(BARY, &a, 0, RC_EDEGENERATE, -1, "2D collinear, z junk: "
	    "RC_EDEGENERATE");
	base(&a);
	a.bdim = 2;
	a.A[2] = 1;
	a.B[2] = 2;
	a.C[2] = 3;
	row(BARY, &a, 0, RC_OK, -1, "2D with junk z: RC_OK");
	base(&a);
	a.bdim = 2;
	a.C[0] = 8;
	a.C[1] = 0;
	a.C[2] = 0;
	row(BARY, &a, 0, RC_EDEGENERATE, -1, "2D collinear (z ignored): "
	    "RC_EDEGENERATE");
	base(&a);
	memcpy(a.C, a.A, sizeof a.C);
	memcpy(a.B, a.A, sizeof a.B);
	row(BARY, &a, 0, RC_EDEGENERATE, -1, "A = B = C: RC_EDEGENERATE");
	base(&a);
	a.bdim = 1;
	row(BARY, &a, 0, RC_EDIM, -1, "dim 1: RC_EDIM");
	base(&a);
	a.bdim = 4;
	row(BARY, &a, 0, RC_EDIM, -1, "dim 4: RC_EDIM");
	base(&a);
	a.P[0] = 1e308;
	a.P[1] = -1e308;
	row(BARY, &a, 0, RC_OK, -1, "P far (1e308): RC_OK, no NaN");
	base(&a);
	a.need = 0;
	row(BARY, &a, 0, RC_OK, -1, "need 0: RC_OK");
}

static void
disk_rows(void)
{
	struct args a;

	base(&a);
	a.dk.r = 0;
	row(DISK, &a, 0, RC_ERADIUS, -1, "r = 0: RC_ERADIUS");
	base(&a);
	a.dk.r = -0.0;
	row(DISK, &a, 0, RC_ERADIUS, -1, "r = -0: RC_ERADIUS");
	base(&a);
	a.dk.r = -1;
	row(DISK, &a, 0, RC_ERADIUS, -1, "r = -1: RC_ERADIUS");
	base(&a);
	a.dk.n[0] = a.dk.n[1] = a.dk.n[2] = 0;
	row(DISK, &a, 0, RC_ENORMAL, -1, "n = 0: RC_ENORMAL");
	base(&a);
	a.dk.n[2] = -0.0;
	row(DISK, &a, 0, RC_ENORMAL, -1, "n = (0, 0, -0): RC_ENORMAL");
	base(&a);
	a.dk.r = 4.9406564584124654e-324;
	row(DISK, &a, 0, RC_OK, -1, "r subnormal: RC_OK, no NaN");
	base(&a);
	a.dk.r = DBL_MAX;
	a.dk.n[2] = DBL_MAX;
	row(DISK, &a, 0, RC_OK, -1, "r, n at DBL_MAX: RC_OK, no NaN");
	base(&a);
	a.dk.n[2] = 4.9406564584124654e-324;
	row(DISK, &a, 0, RC_OK, -1, "n subnormal: RC_OK, no NaN");
	base(&a);
	a.ray.dim = 2;
	row(DISK, &a, 0, RC_EDIM, -1, "dim 2: RC_EDIM (3D only)");
	base(&a);
	a.ray.d[2] = 0;
	a.ray.d[0] = 1;
	row(DISK, &a, 0, RC_OK, -1, "parallel: RC_OK");
	base(&a);
	a.ray.o[2] = 0;
	a.ray.d[2] = 0;
	a.ray.d[0] = 1;
	row(DISK, &a, 0, RC_OK, -1, "the ray in the plane: RC_OK");
}

static void
name_rows(void)
{
	static const int bad[] = { -1, INT_MIN, INT_MAX };
	char id[32], what[96];
	int i, k = 0, ok;

	for (i = 0; i < RC_NSTATUS; i++) {
		const char *s = rc_strerror(i);

		snprintf(id, sizeof id, "api-names-%d", ++k);
		snprintf(what, sizeof what, "rc_strerror(%d) is a phrase", i);
		ok = s != NULL && s[0] != '\0' &&
		    strcmp(s, rc_strerror(RC_NSTATUS)) != 0;
		check_report(ok, id, what, s ? s : "NULL");
	}
	for (i = 0; i < 4; i++) {
		int st = i < 3 ? bad[i] : RC_NSTATUS;
		const char *s = rc_strerror(st);

		snprintf(id, sizeof id, "api-names-%d", ++k);
		snprintf(what, sizeof what, "rc_strerror(%d) out of range: "
		    "not NULL", st);
		check_report(s != NULL && s[0] != '\0', id, what, "NULL or empty");
	}
	for (i = 0; i < RC_NMETHOD; i++) {
		const char *s = rc_method_name(i);

		snprintf(id, sizeof id, "api-names-%d", ++k);
		snprintf(what, sizeof what, "rc_method_name(%d) reads back "
		    "with rc_method_lookup", i);
		check_report(s != NULL && rc_method_lookup(s) == i, id, what,
		    s ? s : "NULL");
	}
	for (i = 0; i < 4; i++) {
		int m = i < 3 ? bad[i] : RC_NMETHOD;

		snprintf(id, sizeof id, "api-names-%d", ++k);
		snprintf(what, sizeof what, "rc_method_name(%d) is NULL", m);
		check_report(rc_method_name(m) == NULL, id, what, "not NULL");
	}
	{
		static const char *const names[] = { "", "STABLE", "stable ",
			"stab", "inverse2", "unknown status" };

		snprintf(id, sizeof id, "api-names-%d", ++k);
		check_report(rc_method_lookup(NULL) == -1, id,
		    "rc_method_lookup(NULL) is -1", "not -1");
		for (i = 0; i < (int)(sizeof names / sizeof names[0]); i++) {
			snprintf(id, sizeof id, "api-names-%d", ++k);
			snprintf(what, sizeof what, "rc_method_lookup(\"%s\") is -1",
			    names[i]);
			check_report(rc_method_lookup(names[i]) == -1, id, what,
			    "not -1");
		}
	}
	for (i = 0; i < RC_NCASE; i++) {
		const char *s = rc_case_name(i);

		snprintf(id, sizeof id, "api-names-%d", ++k);
		snprintf(what, sizeof what, "rc_case_name(%d) is a name", i);
		check_report(s != NULL && s[0] != '\0', id, what, "NULL or empty");
	}
	for (i = 0; i < 4; i++) {
		int c = i < 3 ? bad[i] : RC_NCASE;

		snprintf(id, sizeof id, "api-names-%d", ++k);
		snprintf(what, sizeof what, "rc_case_name(%d) is NULL", c);
		check_report(rc_case_name(c) == NULL, id, what, "not NULL");
	}
	snprintf(id, sizeof id, "api-names-%d", ++k);
	check_report(strcmp(RC_VERSION, "") != 0, id, "RC_VERSION is set", "");
}

int
main(void)
{
	int p;

	(void)check_ulp;	/* check.h's ulp helper: not needed here */
	for (p = 0; p < NPRIM; p++) {
		null_rows(p);
		if (p != BARY)
			ray_rows(p);
		nonfinite_rows(p, 3);
		if (p != CYLINDER && p != TRIANGLE && p != DISK) {
			nonfinite_rows(p, 2);
			ignored_z_rows(p);
		}
	}
	sphere_rows();
	cylinder_rows();
	plane_rows();
	triangle_rows();
	box_rows();
	bary_rows();
	disk_rows();
	name_rows();
	CHECK_EXIT();
}
