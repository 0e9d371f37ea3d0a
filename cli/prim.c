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
 * below (and in exact.c).
 */
#define RAY_OD PD_RAY_OD
#define RAY_T PD_RAY_T
#define END PD_END

/* ------------------------------------------------------------------ */
/* The kernel and the answer of every ray primitive */

int
run_ray(struct exercise *ex, unsigned need)
{
	return prims[ex->prim]->kernel(&ex->ray, &ex->g, need, ex->method,
	    &ex->res);
}

const struct pmethod *
prim_method(const struct exercise *ex)
{
	const struct pmethod *m = prims[ex->prim]->methods;

	for (; m && m->method >= 0; m++)
		if (m->method == ex->method)
			return m;
	return NULL;
}

int
hit_ray(const struct exercise *ex)
{
	return ex->res.hit;
}

/* "t x y z" of the nearest hit (num_format writes -0 as 0), built in one
   buffer and written with one call (batch mode prints millions). */
int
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
kernel_sphere(const rc_ray *ray, const rc_geom *g, unsigned need,
    int method, rc_result *res)
{
	return rc_ray_sphere(ray, &g->sphere, need, method, res);
}

static int
bounds_sphere(const rc_geom *g, double *lo, double *hi, double *slack)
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
kernel_plane(const rc_ray *ray, const rc_geom *g, unsigned need,
    int method, rc_result *res)
{
	return rc_ray_plane(ray, &g->plane, need, method, res);
}

/* a plane has no bounding box: a scene tests it against every ray */
static int
bounds_plane(const rc_geom *g, double *lo, double *hi, double *slack)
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
kernel_triangle(const rc_ray *ray, const rc_geom *g, unsigned need,
    int method, rc_result *res)
{
	return rc_ray_triangle(ray, &g->tri, need, method, res);
}

static int
bounds_triangle(const rc_geom *g, double *lo, double *hi, double *slack)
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
kernel_box(const rc_ray *ray, const rc_geom *g, unsigned need,
    int method, rc_result *res)
{
	return rc_ray_box(ray, &g->box, need, method, res);
}

static int
bounds_box(const rc_geom *g, double *lo, double *hi, double *slack)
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
	{ "h", "height", K_NUM, PF_OPT }, { "caps", NULL, K_YESNO, PF_OPT },
	RAY_T, END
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
	/* caps=no: the open tube (The Ray Tracer Challenge's truncated
	   cylinder); an infinite one has no caps to keep or leave out */
	if (pv[6].word && !pv[5].word)
		return cli_fail(err, n, "%.*s: an infinite cylinder has no caps; "
		    "give its height h", WCUT(pv[6].word));
	cy->open = pv[6].word && pv[6].v[0] == 0;
	return 0;
}

static int
kernel_cylinder(const rc_ray *ray, const rc_geom *g, unsigned need,
    int method, rc_result *res)
{
	return rc_ray_cylinder(ray, &g->cyl, need, method, res);
}

/* An infinite cylinder is unbounded; a finite one lies in the box of its
   end discs, each in the box of its centre +- r. */
static int
bounds_cylinder(const rc_geom *g, double *lo, double *hi, double *slack)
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

/* the bench's rows of each primitive (bench.c) */
extern const struct bench_prim bench_sphere, bench_plane, bench_triangle,
    bench_box, bench_cylinder;

/*
 * The rows, each by field name (cli.h documents every hook): a hook left
 * out is NULL, which tests/test_table.c accepts only where cli.h says a
 * NULL means something.
 */
/* The methods taught with a derivation of their own (struct pmethod). */
static const struct pmethod methods_sphere[] = {
	{ RC_METHOD_GEOMETRIC, show_geometric, json_geometric },
	{ -1, NULL, NULL }
};
static const struct pmethod methods_triangle[] = {
	{ RC_METHOD_MT, show_mt, json_mt },
	{ -1, NULL, NULL }
};

const struct prim_desc prim_sphere = {
	.name = "sphere",
	.help = "o (origin), d (direction), c (center, default 0),\n"
	    "r (radius, default 1); 2D vectors give a circle",
	.name2d = "circle",
	.params = params_sphere,
	.lib = RC_PRIM_SPHERE,
	.flags = PD_EXACT_NORMAL,
	.build = build_sphere,
	.kernel = kernel_sphere,
	.run = run_ray,
	.hit = hit_ray,
	.methods = methods_sphere,
	.text = show_sphere,
	.brief = brief_ray,
	.json_hits = json_hits_ray,
	.json_steps = json_sphere,
	.json_exact = json_exact_quadric,
	.exact = exact_sphere,
	.typed_steps = typed_steps_sphere,
	.typed_normal = typed_normal_sphere,
	.bounds = bounds_sphere,
	.bench = &bench_sphere,
	.svg = svg_sphere
};

const struct prim_desc prim_plane = {
	.name = "plane",
	.help = "o, d, n (normal) and D (dist: p.n = D) or p (point);\n"
	    "2D vectors give a line",
	.name2d = "line",
	.params = params_plane,
	.lib = RC_PRIM_PLANE,
	.flags = 0,
	.build = build_plane,
	.kernel = kernel_plane,
	.run = run_ray,
	.hit = hit_ray,
	.text = show_plane,
	.brief = brief_ray,
	.json_hits = json_hits_ray,
	.json_steps = json_plane,
	.json_exact = json_exact_plane,
	.exact = exact_plane,
	.typed_steps = typed_steps_plane,
	.typed_normal = typed_normal_plane,
	.bounds = bounds_plane,
	.bench = &bench_plane,
	.svg = svg_plane
};

const struct prim_desc prim_triangle = {
	.name = "triangle",
	.help = "o, d, A (vertexA), B (vertexB), C (vertexC); 3D only",
	.name2d = NULL,
	.params = params_triangle,
	.lib = RC_PRIM_TRIANGLE,
	.flags = PD_BARY,
	.degenerate = TRI_DEGENERATE,
	.degenerate_param = "C",
	.build = build_triangle,
	.kernel = kernel_triangle,
	.run = run_ray,
	.hit = hit_ray,
	.methods = methods_triangle,
	.text = show_triangle,
	.brief = brief_ray,
	.json_hits = json_hits_ray,
	.json_steps = json_triangle,
	.json_exact = json_exact_triangle,
	.exact = exact_triangle,
	.typed_steps = typed_steps_triangle,
	.typed_normal = typed_normal_triangle,
	.bounds = bounds_triangle,
	.bench = &bench_triangle,
	.svg = svg_triangle
};

const struct prim_desc prim_box = {
	.name = "box",
	.help = "o, d, min, max; 2D vectors give a rectangle",
	.name2d = "rectangle",
	.params = params_box,
	.lib = RC_PRIM_BOX,
	.flags = 0,
	.build = build_box,
	.kernel = kernel_box,
	.run = run_ray,
	.hit = hit_ray,
	.text = show_box,
	.brief = brief_ray,
	.json_hits = json_hits_ray,
	.json_steps = json_box,
	.json_exact = json_exact_box,
	.exact = exact_box,
	.typed_steps = typed_steps_box,
	.typed_normal = typed_normal_box,
	.bounds = bounds_box,
	.bench = &bench_box,
	.svg = svg_box
};

const struct prim_desc prim_cylinder = {
	.name = "cylinder",
	.help = "o, d, r (radius, default 1), c (center: a point on the\n"
	    "axis, default 0), axis (default 0,0,1), h (height: finite\n"
	    "and capped from c along axis), caps (yes, or no for the\n"
	    "open tube; with h only); 3D only",
	.name2d = NULL,
	.params = params_cylinder,
	.lib = RC_PRIM_CYLINDER,
	.flags = PD_PARTS,
	.build = build_cylinder,
	.kernel = kernel_cylinder,
	.run = run_ray,
	.hit = hit_ray,
	.text = show_cylinder,
	.brief = brief_ray,
	.json_hits = json_hits_ray,
	.json_steps = json_cylinder,
	.json_exact = json_exact_quadric,
	.exact = exact_cylinder,
	.typed_steps = typed_steps_cylinder,
	.typed_normal = typed_normal_cylinder,
	.bounds = bounds_cylinder,
	.bench = &bench_cylinder,
	.svg = svg_cylinder
};

const struct prim_desc prim_barycentric = {
	.name = "barycentric",
	.help = "A (vertexA), B (vertexB), C (vertexC), p (point): the\n"
	    "lambdas of p in ABC",
	.name2d = "barycentric",
	.params = params_bary,
	.lib = RC_PRIM_BARYCENTRIC,
	.flags = 0,
	.degenerate = TRI_DEGENERATE,
	.degenerate_param = "C",
	.build = build_bary,
	.run = run_bary,
	.hit = hit_bary,
	.text = show_bary,
	.brief = brief_bary,
	.json_hits = json_hits_bary,
	.json_steps = json_bary,
	.json_exact = json_exact_bary,
	.exact = exact_bary,
	.svg = svg_bary
};

/* Every row by its name, prim_NAME (declared in prim.h from the same
   list): a primitive with its row in its own file (cli/disk.c,
   cli/quad.c) does not touch this file. */
#define PRIM_ROW_(N, n, m) [RC_PRIM_##N] = &prim_##n,
const struct prim_desc *const prims[RC_NPRIM] = {
	RC_PRIM_LIST(PRIM_ROW_)
};

void
list_prims(char *buf, size_t n, int rays_only)
{
	size_t k = 0;
	int i;

	buf[0] = '\0';
	for (i = 0; i < RC_NPRIM && k < n; i++)
		if (!rays_only || prims[i]->kernel)
			k += (size_t)snprintf(buf + k, n - k, "%s%s",
			    k ? ", " : "", prims[i]->name);
}
