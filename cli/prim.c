/*
 * prim.c: the table of primitives (cli.h, struct prim_desc), and what
 * every primitive's row needs that is not printing: its parameters and
 * methods, the checks and defaults that turn words into the library's
 * struct, the kernel call and the scene bounds.  Adding a primitive is
 * one row here, its hooks, and lib/'s kernel.
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "cli.h"
#include "exact.h"
#include "num.h"
#include "out.h"
#include "prim.h"

/*
 * Parameter tables.  The index order is the one pv[] has in the hooks
 * below (and in exact.c).  Every ray primitive starts with the ray and
 * ends with its interval, RAY_T.
 */
#define RAY_OD { "o", "origin", K_VEC, 0 }, { "d", "direction", K_VEC, 0 }
#define RAY_T { "tmin", NULL, K_NUM, PF_OPT | PF_TMIN }, \
	{ "tmax", NULL, K_NUM, PF_OPT | PF_TMAX }
#define END { NULL, NULL, 0, 0 }

/* ------------------------------------------------------------------ */
/* The kernel and the answer of every ray primitive */

static int
run_ray(struct exercise *ex, unsigned need)
{
	return prims[ex->prim].kernel(&ex->ray, &ex->g, need, ex->method,
	    &ex->res);
}

static int
hit_ray(const struct exercise *ex)
{
	return ex->res.hit;
}

/* "t x y z" of the nearest hit (num_format writes -0 as 0), built in one
   buffer and written with one call (batch mode prints millions). */
static int
brief_ray(const struct exercise *ex, int digits)
{
	char line[4 * NUM_BUFSZ + 4], *p = line;
	const rc_hit *h;
	int i;

	/* nearest is -1 on a miss: no hit to point at */
	if (!ex->res.hit)
		return 0;
	h = &ex->res.hits[ex->res.nearest];
	p += num_format(p, h->t, digits);
	for (i = 0; i < ex->dim; i++) {
		*p++ = ' ';
		p += num_format(p, h->point[i], digits);
	}
	*p++ = '\n';
	out_raw(line, (size_t)(p - line));
	return 1;
}

/* ------------------------------------------------------------------ */
/* sphere: centre c (default the origin), radius r > 0 (default 1) */

static const struct pdef params_sphere[] = {
	RAY_OD, { "c", "center", K_VEC, PF_OPT },
	{ "r", "radius", K_NUM, PF_OPT }, RAY_T, END
};

static int
build_sphere(const struct pval *pv, struct exercise *ex, char *err, size_t n)
{
	memcpy(ex->g.sphere.c, pv[2].v, sizeof ex->g.sphere.c);
	ex->g.sphere.r = pv[3].word ? pv[3].v[0] : 1;
	if (!(ex->g.sphere.r > 0))
		return cli_fail(err, n, "%.*s: radius must be positive",
		    WCUT(pv[3].word));
	return 0;
}

static int
kernel_sphere(const rc_ray *ray, const union geom *g, unsigned need,
    int method, rc_result *res)
{
	return rc_ray_sphere(ray, &g->sphere, need, method, res);
}

static int
bounds_sphere(const union geom *g, double *lo, double *hi, double *slack)
{
	int i;

	for (i = 0; i < 3; i++) {
		lo[i] = g->sphere.c[i] - g->sphere.r;
		hi[i] = g->sphere.c[i] + g->sphere.r;
	}
	*slack = 0;
	return 1;
}

/* ------------------------------------------------------------------ */
/* plane: normal n and either D (p.n = D) or a point p on it */

static const struct pdef params_plane[] = {
	RAY_OD, { "n", "normal", K_VEC, 0 }, { "D", "dist", K_NUM, PF_OPT },
	{ "p", "point", K_VEC, PF_OPT }, RAY_T, END
};

static int
build_plane(const struct pval *pv, struct exercise *ex, char *err, size_t n)
{
	rc_plane *pl = &ex->g.plane;

	memcpy(pl->n, pv[2].v, sizeof pl->n);
	if (vec_is_zero(pl->n))
		return cli_fail(err, n, "%.*s: normal must not be the zero vector",
		    WCUT(pv[2].word));
	if (pv[3].word && pv[4].word)
		return cli_fail(err, n, "%.*s: give either D or p, not both "
		    "(D given as %.*s)", WCUT(pv[4].word), WCUT(pv[3].word));
	if (!pv[3].word && !pv[4].word)
		return cli_fail(err, n, "plane: missing parameter D (dist) or p "
		    "(point)");
	if (pv[4].word) {
		pl->has_point = 1;
		memcpy(pl->p, pv[4].v, sizeof pl->p);
	} else
		pl->D = pv[3].v[0];
	return 0;
}

static int
kernel_plane(const rc_ray *ray, const union geom *g, unsigned need,
    int method, rc_result *res)
{
	return rc_ray_plane(ray, &g->plane, need, method, res);
}

/* a plane has no bounding box: a scene tests it against every ray */
static int
bounds_plane(const union geom *g, double *lo, double *hi, double *slack)
{
	(void)g;
	(void)lo;
	(void)hi;
	*slack = 0;
	return 0;
}

/* ------------------------------------------------------------------ */
/* triangle: vertices A, B, C (3D) */

static const struct pdef params_triangle[] = {
	RAY_OD, { "A", "vertexA", K_VEC, 0 }, { "B", "vertexB", K_VEC, 0 },
	{ "C", "vertexC", K_VEC, 0 }, RAY_T, END
};

static int
build_triangle(const struct pval *pv, struct exercise *ex, char *err,
    size_t n)
{
	(void)err;
	(void)n;
	memcpy(ex->g.tri.A, pv[2].v, sizeof ex->g.tri.A);
	memcpy(ex->g.tri.B, pv[3].v, sizeof ex->g.tri.B);
	memcpy(ex->g.tri.C, pv[4].v, sizeof ex->g.tri.C);
	return 0;
}

static int
kernel_triangle(const rc_ray *ray, const union geom *g, unsigned need,
    int method, rc_result *res)
{
	return rc_ray_triangle(ray, &g->tri, need, method, res);
}

static int
bounds_triangle(const union geom *g, double *lo, double *hi, double *slack)
{
	const rc_triangle *t = &g->tri;
	int i;

	for (i = 0; i < 3; i++) {
		lo[i] = fmin(t->A[i], fmin(t->B[i], t->C[i]));
		hi[i] = fmax(t->A[i], fmax(t->B[i], t->C[i]));
	}
	*slack = 0;
	return 1;
}

/* ------------------------------------------------------------------ */
/* box: corners min <= max on every axis */

static const struct pdef params_box[] = {
	RAY_OD, { "min", NULL, K_VEC, 0 }, { "max", NULL, K_VEC, 0 }, RAY_T,
	END
};

static int
build_box(const struct pval *pv, struct exercise *ex, char *err, size_t n)
{
	rc_box *b = &ex->g.box;
	int i;

	memcpy(b->min, pv[2].v, sizeof b->min);
	memcpy(b->max, pv[3].v, sizeof b->max);
	for (i = 0; i < ex->dim; i++)
		if (b->min[i] > b->max[i])
			return cli_fail(err, n, "%.*s: min exceeds max on the %c "
			    "axis (%.*s)", WCUT(pv[2].word), "xyz"[i],
			    WCUT(pv[3].word));
	return 0;
}

static int
kernel_box(const rc_ray *ray, const union geom *g, unsigned need,
    int method, rc_result *res)
{
	return rc_ray_box(ray, &g->box, need, method, res);
}

static int
bounds_box(const union geom *g, double *lo, double *hi, double *slack)
{
	memcpy(lo, g->box.min, 3 * sizeof *lo);
	memcpy(hi, g->box.max, 3 * sizeof *hi);
	*slack = 0;
	return 1;
}

/* ------------------------------------------------------------------ */
/* cylinder: radius r (default 1), a point c on the axis (default the
   origin), the axis (default z), and a height h > 0 for a capped one */

static const struct pdef params_cylinder[] = {
	RAY_OD, { "r", "radius", K_NUM, PF_OPT },
	{ "c", "center", K_VEC, PF_OPT }, { "axis", NULL, K_VEC, PF_OPT },
	{ "h", "height", K_NUM, PF_OPT }, RAY_T, END
};

static int
build_cylinder(const struct pval *pv, struct exercise *ex, char *err,
    size_t n)
{
	rc_cylinder *cy = &ex->g.cyl;

	cy->r = pv[2].word ? pv[2].v[0] : 1;
	if (!(cy->r > 0))
		return cli_fail(err, n, "%.*s: radius must be positive",
		    WCUT(pv[2].word));
	memcpy(cy->c, pv[3].v, sizeof cy->c);
	if (pv[4].word) {
		memcpy(cy->axis, pv[4].v, sizeof cy->axis);
		if (vec_is_zero(cy->axis))
			return cli_fail(err, n, "%.*s: axis must not be the zero "
			    "vector", WCUT(pv[4].word));
	} else
		cy->axis[2] = 1;
	if (pv[5].word) {
		cy->h = pv[5].v[0];
		if (!(cy->h > 0))
			return cli_fail(err, n, "%.*s: height must be positive",
			    WCUT(pv[5].word));
	}
	return 0;
}

static int
kernel_cylinder(const rc_ray *ray, const union geom *g, unsigned need,
    int method, rc_result *res)
{
	return rc_ray_cylinder(ray, &g->cyl, need, method, res);
}

/* An infinite cylinder is unbounded; a finite one lies in the box of its
   end discs, each in the box of its centre +- r. */
static int
bounds_cylinder(const union geom *g, double *lo, double *hi, double *slack)
{
	const rc_cylinder *cy = &g->cyl;
	double w[3], len, p1[3];
	int i;

	*slack = 0;
	if (cy->h == 0)
		return 0;
	len = sqrt(cy->axis[0] * cy->axis[0] + cy->axis[1] * cy->axis[1] +
	    cy->axis[2] * cy->axis[2]);
	for (i = 0; i < 3; i++) {
		w[i] = cy->axis[i] / len;
		p1[i] = cy->c[i] + cy->h * w[i];
		lo[i] = fmin(cy->c[i], p1[i]) - cy->r;
		hi[i] = fmax(cy->c[i], p1[i]) + cy->r;
	}
	/* the unit axis itself was rounded */
	*slack = cy->h * 0x1p-40;
	return 1;
}

/* ------------------------------------------------------------------ */
/* barycentric: the point p against the triangle A, B, C (2D or 3D) */

static const struct pdef params_bary[] = {
	{ "A", "vertexA", K_VEC, 0 }, { "B", "vertexB", K_VEC, 0 },
	{ "C", "vertexC", K_VEC, 0 }, { "p", "point", K_VEC, 0 }, END
};

static int
build_bary(const struct pval *pv, struct exercise *ex, char *err, size_t n)
{
	(void)err;
	(void)n;
	memcpy(ex->g.tri.A, pv[0].v, sizeof ex->g.tri.A);
	memcpy(ex->g.tri.B, pv[1].v, sizeof ex->g.tri.B);
	memcpy(ex->g.tri.C, pv[2].v, sizeof ex->g.tri.C);
	memcpy(ex->p, pv[3].v, sizeof ex->p);
	return 0;
}

static int
run_bary(struct exercise *ex, unsigned need)
{
	return rc_barycentric(ex->g.tri.A, ex->g.tri.B, ex->g.tri.C, ex->p,
	    ex->dim, need, &ex->bres);
}

static int
hit_bary(const struct exercise *ex)
{
	return ex->bres.inside;
}

/* "l1 l2 l3", inside or not */
static int
brief_bary(const struct exercise *ex, int digits)
{
	char line[3 * NUM_BUFSZ + 3], *p = line;
	int i;

	for (i = 0; i < 3; i++) {
		if (i)
			*p++ = ' ';
		p += num_format(p, ex->bres.lambda[i], digits);
	}
	*p++ = '\n';
	out_raw(line, (size_t)(p - line));
	return 1;
}

/* ------------------------------------------------------------------ */

#define TRI_DEGENERATE "triangle is degenerate (A, B and C are collinear " \
	"or coincide)"

const struct prim_desc prims[P_NPRIM] = {
	[P_SPHERE] = {
		"sphere", "circle", params_sphere, RC_PRIM_SPHERE, 0,
		NULL, NULL,
		build_sphere, kernel_sphere, run_ray, hit_ray, show_sphere,
		brief_ray, json_hits_ray, json_sphere, json_exact_quadric,
		exact_sphere, bounds_sphere, &bench_sphere, svg_sphere
	},
	[P_PLANE] = {
		"plane", "line", params_plane, RC_PRIM_PLANE, 0, NULL, NULL,
		build_plane, kernel_plane, run_ray, hit_ray, show_plane,
		brief_ray, json_hits_ray, json_plane, json_exact_plane,
		exact_plane, bounds_plane, &bench_plane, svg_plane
	},
	[P_TRIANGLE] = {
		"triangle", NULL, params_triangle, RC_PRIM_TRIANGLE, PD_BARY,
		TRI_DEGENERATE, "C",
		build_triangle, kernel_triangle, run_ray, hit_ray,
		show_triangle, brief_ray, json_hits_ray, json_triangle,
		json_exact_triangle, exact_triangle, bounds_triangle,
		&bench_triangle, svg_triangle
	},
	[P_BOX] = {
		"box", "rectangle", params_box, RC_PRIM_BOX, 0, NULL, NULL,
		build_box, kernel_box, run_ray, hit_ray, show_box, brief_ray,
		json_hits_ray, json_box, json_exact_box, exact_box, bounds_box,
		&bench_box, svg_box
	},
	[P_CYLINDER] = {
		"cylinder", NULL, params_cylinder, RC_PRIM_CYLINDER, PD_PARTS,
		NULL, NULL,
		build_cylinder, kernel_cylinder, run_ray, hit_ray,
		show_cylinder, brief_ray, json_hits_ray, json_cylinder,
		json_exact_quadric, exact_cylinder, bounds_cylinder,
		&bench_cylinder, svg_cylinder
	},
	[P_BARYCENTRIC] = {
		"barycentric", "barycentric", params_bary, RC_PRIM_BARYCENTRIC, 0,
		TRI_DEGENERATE, "C",
		build_bary, NULL, run_bary, hit_bary, show_bary, brief_bary,
		json_hits_bary, json_bary, json_exact_bary, exact_bary, NULL,
		NULL, svg_bary
	},
	/* quad: its hooks are in quad.c */
	[P_QUAD] = {
		"quad", NULL, params_quad, RC_PRIM_QUAD, 0,
		QUAD_DEGENERATE, "v",
		quad_build, quad_kernel, run_ray, hit_ray, quad_show, brief_ray,
		json_hits_ray, quad_json, quad_json_exact, quad_exact,
		quad_bounds, &bench_quad, quad_svg
	},
};

void
list_prims(char *buf, size_t n, int rays_only)
{
	size_t k = 0;
	int i;

	buf[0] = '\0';
	for (i = 0; i < P_NPRIM && k < n; i++)
		if (!rays_only || prims[i].kernel)
			k += (size_t)snprintf(buf + k, n - k, "%s%s",
			    k ? ", " : "", prims[i].name);
}
