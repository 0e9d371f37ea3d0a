/*
 * fuzz_scene.c: libFuzzer target for the scene reader and its tree,
 * cli/scene.c through cli/scene.h: scene_read (the lines, the mesh
 * lines, an OBJ scene, the limits), the hierarchy's build and the
 * traversal.
 *
 * Input layout: the bytes up to a line "%%" are the scene file, those
 * after it the OBJ file that every mesh line's file= opens (a file=
 * with "missing" in it is not found instead).  A scene whose first line
 * is "#obj" is itself read as an OBJ file (named fuzz.obj), and one
 * that has a line "#textbook" is read and traced with
 * --method=textbook.  No file is opened: scene_io's open serves the two
 * parts as pipes (a part is cut at PART_MAX bytes, within a pipe's
 * buffer).  The limits are small, SCENE_MAX primitives and lines of MAXLINE
 * bytes, so that both are reached often.
 *
 * Checked besides memory, leaks and UB: a failed read leaves a one-line
 * message; every descriptor served is closed when scene_read returns; a
 * scene read passes scene_check, and each primitive has a line inside
 * the input and a NUL-terminated name of the characters a name may
 * have; and for fixed rays and a ray at each of the first primitives,
 * in the default interval and in a short one around the origin:
 *  - the nearest hit through the tree is that of a loop over every
 *    primitive with the library's kernels (the same primitive and the
 *    same t bit for bit, equal t going to the first primitive);
 *  - --any finds a hit exactly when the loop does, on a primitive hit;
 *  - --all counts the intersections of the line the loop counts;
 *  - a query tests no more primitives than the scene has
 * (with --method=textbook only what the tree answers is checked, see
 * trace).
 * A violation is abort(), with the scene's size and the ray on stderr.
 */
#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "cli.h"
#include "scene.h"

int LLVMFuzzerInitialize(int *argc, char ***argv);
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

#define SCENE_MAX		40
#define MAXLINE		160
#define PART_MAX	32768
#define MAXFD		1024
#define AIMED		8

/* The two parts of the input, and the descriptors served. */
struct src {
	const char *name;	/* the scene's file name */
	const uint8_t *scene, *obj;
	size_t nscene, nobj;
	long lines;		/* the input's lines: no line number beyond */
	int fds[MAXFD], nfds;
};

/* scene_main's --version (main.c, beside main()): never asked here. */
void
cli_version(void)
{
	abort();
}

int
LLVMFuzzerInitialize(int *argc, char ***argv)
{
	(void)argc;
	(void)argv;
	if (freopen("/dev/null", "w", stdout) == NULL)
		abort();
	return 0;
}

static int
serve(void *arg, const char *path)
{
	struct src *s = arg;
	const uint8_t *p = s->obj;
	size_t n = s->nobj;
	int fd[2];

	if (strstr(path, "missing")) {
		errno = ENOENT;
		return -1;
	}
	if (strcmp(path, s->name) == 0) {
		p = s->scene;
		n = s->nscene;
	}
	if (pipe(fd) != 0 || (n > 0 && write(fd[1], p, n) != (ssize_t)n) ||
	    close(fd[1]) != 0)
		abort();
	if (s->nfds < MAXFD)
		s->fds[s->nfds++] = fd[0];
	return fd[0];
}

static size_t
small_lines(void *arg)
{
	(void)arg;
	return MAXLINE;
}

static void
violated(const char *what, const struct scene *sc, const rc_ray *ray)
{
	fprintf(stderr, "fuzz_scene: %s (%d primitives; ray o=%a,%a,%a "
	    "d=%a,%a,%a tmin=%a tmax=%a)\n", what, scene_size(sc), ray->o[0],
	    ray->o[1], ray->o[2], ray->d[0], ray->d[1], ray->d[2], ray->tmin,
	    ray->tmax);
	abort();
}

/* A point of primitive g, to aim a ray at. */
static void
aim_point(int prim, const rc_geom *g, double *p)
{
	double nn;
	int j;

	for (j = 0; j < 3; j++) {
		switch (prim) {
		case RC_PRIM_SPHERE:
			p[j] = g->sphere.c[j];
			break;
		case RC_PRIM_PLANE:
			nn = g->plane.n[0] * g->plane.n[0] + g->plane.n[1] *
			    g->plane.n[1] + g->plane.n[2] * g->plane.n[2];
			p[j] = g->plane.has_point ? g->plane.p[j] :
			    g->plane.n[j] * g->plane.D / nn;
			break;
		case RC_PRIM_TRIANGLE:
			p[j] = g->tri.A[j] / 3 + g->tri.B[j] / 3 + g->tri.C[j] / 3;
			break;
		case RC_PRIM_BOX:
			p[j] = g->box.min[j] / 2 + g->box.max[j] / 2;
			break;
		case RC_PRIM_CYLINDER:
			p[j] = g->cyl.c[j];
			break;
		case RC_PRIM_DISK:
			p[j] = g->disk.c[j];
			break;
		default:
			p[j] = g->quad.Q[j] + g->quad.u[j] / 2 + g->quad.v[j] / 2;
		}
	}
}

/* The loop's answers on ray: the nearest hit (its primitive, or -1,
   and its t), --any's (any hit at all), and --all's count. */
struct brute {
	int nearest, any, nall;
	double t;
};

static void
brute(struct scene *sc, const rc_ray *ray, int method, struct brute *b)
{
	rc_result res;
	rc_geom g;
	const char *name;
	long line;
	int i, prim, all = RC_NEED_T | RC_NEED_ALL | RC_NEED_POINT;
	int (*k)(const rc_ray *, const rc_geom *, unsigned, int, rc_result *);

	b->nearest = -1;
	b->any = b->nall = 0;
	b->t = INFINITY;
	for (i = 0; i < scene_size(sc); i++) {
		if (scene_prim(sc, i, &prim, &g, &line, &name) != 0)
			abort();
		k = prims[prim]->kernel;
		if (k(ray, &g, RC_NEED_T, method, &res) != RC_OK)
			violated("a kernel fails on a primitive read", sc, ray);
		if (res.hit && (b->nearest < 0 || res.hits[res.nearest].t <
		    b->t)) {
			b->nearest = i;
			b->t = res.hits[res.nearest].t;
		}
		if (k(ray, &g, RC_NEED_HIT, method, &res) != RC_OK)
			abort();
		b->any |= res.hit;
		if (k(ray, &g, (unsigned)all, method, &res) != RC_OK)
			abort();
		b->nall += res.nhits;
	}
}

/* Primitive i's verdict on ray with need (RC_NEED_HIT or RC_NEED_T),
   and its nearest t. */
static int
hit_by(struct scene *sc, int i, const rc_ray *ray, unsigned need,
    int method, double *t)
{
	rc_result res;
	rc_geom g;
	const char *name;
	long line;
	int prim;

	if (scene_prim(sc, i, &prim, &g, &line, &name) != 0 ||
	    prims[prim]->kernel(ray, &g, need, method, &res) != RC_OK)
		abort();
	/* the verdict alone (RC_NEED_HIT) leaves no hit to read */
	*t = res.hit && res.nearest >= 0 ? res.hits[res.nearest].t : INFINITY;
	return res.hit;
}

/*
 * The three queries through the tree on ray, against the loop.  With
 * the default method the answers are the loop's; with another the tree
 * may cull a hit that its method puts outside the primitive's box (a
 * rounding artifact of the textbook formulas, raycalc(1) SCENES), so
 * only what the tree reports is checked: a hit of that primitive at
 * that t, never nearer than the loop's, and no more intersections.
 */
static void
trace(struct scene *sc, const rc_ray *ray, int method)
{
	struct scene_answer a;
	struct brute b;
	double t;
	int n = scene_size(sc), exact = method == RC_METHOD_STABLE;

	brute(sc, ray, method, &b);
	if (scene_trace(sc, ray, method, SCENE_NEAREST, &a) != 0)
		violated("the tree's kernel fails", sc, ray);
	if (a.tested < 0 || a.tested > n || a.hit != (a.prim >= 0) ||
	    a.prim >= n)
		violated("the counts of a query are out of range", sc, ray);
	if (exact ? a.prim != b.nearest || (a.hit && memcmp(&a.t, &b.t,
	    sizeof a.t) != 0) : a.hit && (!hit_by(sc, a.prim, ray, RC_NEED_T,
	    method, &t) || memcmp(&a.t, &t, sizeof t) != 0 || a.t < b.t ||
	    (a.t == b.t && a.prim < b.nearest)))
		violated("the nearest hit differs from the loop's", sc, ray);
	if (scene_trace(sc, ray, method, SCENE_ANY, &a) != 0)
		violated("the tree's kernel fails (--any)", sc, ray);
	if (a.prim >= n || a.hit != (a.prim >= 0) || (exact && a.hit !=
	    b.any) || (a.hit && !hit_by(sc, a.prim, ray, RC_NEED_HIT, method,
	    &t)))
		violated("--any differs from the loop's", sc, ray);
	if (scene_trace(sc, ray, method, SCENE_ALL, &a) != 0)
		violated("the tree's kernel fails (--all)", sc, ray);
	if (exact ? a.nall != b.nall : a.nall > b.nall)
		violated("--all counts other intersections", sc, ray);
}

/* ray from o to d (2D: their first two numbers), in the default
   interval and in [-2, 3.5]; nothing for a zero direction. */
static void
trace_both(struct scene *sc, const double *o, const double *d, int method)
{
	rc_ray ray;
	int dim = scene_dim(sc);

	if (d[0] == 0 && d[1] == 0 && (dim == 2 || d[2] == 0))
		return;
	if (!isfinite(d[0]) || !isfinite(d[1]) || !isfinite(d[2]))
		return;
	rc_ray_init(&ray, o, d, dim);
	if (dim == 2)
		ray.o[2] = ray.d[2] = 0;
	trace(sc, &ray, method);
	ray.tmin = -2;
	ray.tmax = 3.5;
	trace(sc, &ray, method);
}

/* The checks of a scene read (see the top). */
static void
check_scene(struct scene *sc, const struct src *s, int method)
{
	static const double fixed[][2][3] = {
		{ { 0, 0, -5 }, { 0, 0, 1 } },
		{ { 0.25, -0.5, -10 }, { 0.01, 0.03, 1 } },
		{ { 0, 0, 0 }, { 1, 1, 1 } },
		{ { 3, -2, 1 }, { -1, 0.5, 0.25 } },
		{ { -7, 0, 0 }, { 1, 0, 0 } },
		{ { 0, 7, 0.5 }, { 0, -1, 0 } },
		{ { 1e10, 1e10, 1e10 }, { -1, -1, -1 } },
	};
	static const double from[3] = { -3.25, 2.5, -6 };
	const char *why, *name, *c;
	rc_geom g;
	double p[3], d[3];
	long line;
	int i, j, prim;

	if (scene_size(sc) > SCENE_MAX)
		abort();
	if ((why = scene_check(sc)) != NULL) {
		fprintf(stderr, "fuzz_scene: scene_check: %s\n", why);
		abort();
	}
	for (i = 0; i < scene_size(sc); i++) {
		if (scene_prim(sc, i, &prim, &g, &line, &name) != 0)
			abort();
		if (line < 1 || line > s->lines)
			abort();
		for (c = name; c && *c; c++)
			if (!strchr("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMN"
			    "OPQRSTUVWXYZ0123456789_-.#", *c))
				abort();
		if (name && (name[0] == '\0' || c - name > 3 * MAXLINE + 32))
			abort();
	}
	if (scene_size(sc) == 0)
		return;
	for (i = 0; i < (int)(sizeof fixed / sizeof fixed[0]); i++)
		trace_both(sc, fixed[i][0], fixed[i][1], method);
	for (i = 0; i < scene_size(sc) && i < AIMED; i++) {
		if (scene_prim(sc, i, &prim, &g, &line, &name) != 0)
			abort();
		aim_point(prim, &g, p);
		for (j = 0; j < 3; j++)
			d[j] = p[j] - from[j];
		trace_both(sc, from, d, method);
	}
}

/* Is s (NUL-terminated) a whole line of data[0..n)? */
static int
has_line(const uint8_t *data, size_t n, const char *s)
{
	size_t k, len = strlen(s);

	for (k = 0; k + len <= n; k++)
		if ((k == 0 || data[k - 1] == '\n') &&
		    memcmp(data + k, s, len) == 0 &&
		    (k + len == n || data[k + len] == '\n'))
			return 1;
	return 0;
}

/* Where the line "%%" starts in data[0..n), or n. */
static size_t
split_at(const uint8_t *data, size_t n)
{
	size_t k;

	for (k = 0; k + 2 <= n; k++)
		if ((k == 0 || data[k - 1] == '\n') && data[k] == '%' &&
		    data[k + 1] == '%' && (k + 2 == n || data[k + 2] == '\n'))
			return k;
	return n;
}

int
LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	struct scene_io io;
	struct scene *sc;
	struct input base;
	struct src s;
	size_t k = split_at(data, size), i;
	int method, st;

	memset(&s, 0, sizeof s);
	s.scene = data;
	s.nscene = k;
	s.obj = k + 3 <= size ? data + k + 3 : data + size;
	s.nobj = (size_t)(data + size - s.obj);
	s.nscene = s.nscene > PART_MAX ? PART_MAX : s.nscene;
	s.nobj = s.nobj > PART_MAX ? PART_MAX : s.nobj;
	s.name = k >= 5 && memcmp(data, "#obj\n", 5) == 0 ? "fuzz.obj" :
	    "fuzz.scene";
	for (i = 0, s.lines = 1; i < size; i++)
		s.lines += data[i] == '\n';
	method = has_line(data, k, "#textbook") ? RC_METHOD_TEXTBOOK :
	    RC_METHOD_STABLE;
	io.open = serve;
	io.line_max = small_lines;
	io.arg = &s;
	if ((sc = scene_new(SCENE_MAX, &io)) == NULL)
		abort();
	memset(&base, 0, sizeof base);
	st = scene_read(sc, s.name, &base, method);
	for (i = 0; i < (size_t)s.nfds; i++)
		if (fcntl(s.fds[i], F_GETFD) != -1)
			abort();	/* a descriptor left open */
	if (st != 0) {
		const char *m = scene_error(sc);

		if (m[0] == '\0' || strchr(m, '\n'))
			abort();
	} else
		check_scene(sc, &s, method);
	scene_free(sc);
	return 0;
}
