/*
 * scene.c: raycalc [OPTION]... scene FILE o=... d=...
 *
 * A scene file holds one primitive per line in the command line's own
 * syntax ("sphere c=0,0,0 r=1 name=ball"), with '#' comments and blank
 * lines.  Every line is checked before anything is computed; a bad one is
 * "raycalc: FILE:LINE: message" and exit status 2 with nothing on stdout.
 *
 * Queries: the nearest hit in the ray's interval [tmin, tmax] (default
 * [0, inf): in front of the origin), --any (is anything hit in the
 * interval: exit status only, stopping at the first hit found) and --all
 * (every intersection of the line with every primitive, sorted by t; the
 * interval says which are "front").
 *
 * Cost: primitives with a finite bounding box go into a bounding volume
 * hierarchy, built top-down by splitting each node's primitives at the
 * median centroid along the longest axis of their centroids' extent
 * (quickselect: O(n) per level, O(n log n) in all, 2n nodes).  Planes and
 * infinite cylinders have no finite box and sit in a list that every
 * query tests first.  A query walks the tree iteratively, the nearer
 * child first, and skips a node whose box the ray meets only outside
 * [tmin, tmax], or enters beyond the nearest hit found so far (--any
 * stops at the first hit), so it tests
 * about O(log n) boxes and few primitives for a ray in a spread-out
 * scene, O(n) at worst (every box on the ray, or --all).  Reading and
 * checking the file is O(n) and dominates for one ray.
 */
#include <errno.h>
#include <float.h>
#include <langinfo.h>
#include <locale.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "num.h"
#include "out.h"

#define die cli_die

enum query { Q_NEAREST, Q_ANY, Q_ALL };

static const char *const query_names[] = { "nearest", "any", "all" };

/* One primitive of the scene: only what the kernels need, kept small. */
struct sprim {
	int prim;		/* enum prim */
	int bounded;		/* has a finite bounding box */
	long line;		/* 1-based line of the scene file */
	const char *name;	/* name=WORD, or NULL */
	double lo[3], hi[3];	/* bounding box (bounded only) */
	union geom g;
};

/* A BVH node: its box, and either a leaf's primitives or its children
   (the left child follows the node; right is the index of the other). */
struct node {
	double lo[3], hi[3];
	int first, count;	/* leaf: idx[first .. first+count) */
	int right;
};

/* A hit of --all. */
struct shit {
	int prim;		/* index in the scene */
	rc_hit h;
};

#define LEAF_SIZE	4
#define STACK_MAX	128	/* median splits: depth <= log2(n) + 1 */

struct scene {
	const char *file;	/* as shown in messages */
	struct sprim *p;
	int n, cap;
	int *idx;		/* bounded primitives, in BVH leaf order */
	int nb;
	struct node *nodes;
	int nnodes;
	int *unb;		/* unbounded primitives */
	int nu;
	double (*cen)[3];	/* centroids while building */
};

/* What a query found. */
struct answer {
	int hit;
	int best;		/* nearest (or --any's first) hit, or -1 */
	double best_t;
	int tested;
	unsigned char *was_tested;	/* per primitive */
	struct shit *all;
	int nall, capall;
};

static void *
xrealloc(void *p, size_t n)
{
	p = realloc(p, n ? n : 1);
	if (p == NULL)
		die("out of memory");
	return p;
}

/* The whole of a file (or stdin for "-"), NUL-terminated. */
static char *
slurp(const char *path, size_t *len)
{
	FILE *f = strcmp(path, "-") == 0 ? stdin : fopen(path, "r");
	size_t n = 0, cap = 1 << 16, k;
	char *buf;

	if (f == NULL)
		die("%s: %s", path, strerror(errno));
	buf = xrealloc(NULL, cap);
	for (;;) {
		if (cap - n < 2) {
			cap *= 2;
			buf = xrealloc(buf, cap);
		}
		k = fread(buf + n, 1, cap - n - 1, f);
		n += k;
		if (k == 0)
			break;
	}
	if (ferror(f))
		die("%s: %s", path, strerror(errno));
	if (f != stdin)
		fclose(f);
	buf[n] = '\0';
	*len = n;
	return buf;
}

static int
name_ok(const char *s)
{
	if (*s == '\0')
		return 0;
	for (; *s; s++)
		if (!((*s >= 'a' && *s <= 'z') || (*s >= 'A' && *s <= 'Z') ||
		    (*s >= '0' && *s <= '9') || *s == '_' || *s == '-' ||
		    *s == '.'))
			return 0;
	return 1;
}

/* Is word NAME=... with NAME one of the given spellings? */
static int
word_is(const char *w, const char *a, const char *b)
{
	size_t k = strcspn(w, "=");

	return w[k] == '=' && ((strlen(a) == k && strncmp(w, a, k) == 0) ||
	    (b && strlen(b) == k && strncmp(w, b, k) == 0));
}

/* Pad a box outward so that rounding in its corners never loses a hit. */
static double
pad(double v)
{
	return fabs(v) * 0x1p-44 + 0x1p-1000;
}

/*
 * The bounding box of a primitive into lo, hi; 0 for an unbounded one.
 * With padded set it is pushed outward so that rounding in its corners
 * (c + r, the unit axis) never loses a hit; the unpadded box is the one
 * the text reports.
 */
static int
prim_bounds(const struct sprim *sp, int dim, double *lo, double *hi,
    int padded)
{
	double slack;
	int i;

	if (!prims[sp->prim].bounds(&sp->g, lo, hi, &slack))
		return 0;
	for (i = 0; i < 3; i++) {
		if (i >= dim)
			lo[i] = hi[i] = 0;
		if (padded) {
			lo[i] -= pad(lo[i]) + slack;
			hi[i] += pad(hi[i]) + slack;
		}
	}
	return 1;
}

/*
 * Read and check every line of the scene.  base holds the command line's
 * o and d at layer 0; each line's words go on top at layer 1.
 */
static void
load(struct scene *sc, char *text, size_t len, const struct input *base,
    int method)
{
	char *end = text + len;
	static const rc_ray probe = { { 0, 0, 0 }, { 0, 0, 1 }, 3, 0, INFINITY };
	struct exercise ex;
	struct input in;
	struct sprim *sp;
	rc_result res;
	char err[512], list[128], *w[64], *line, *nl;
	long lineno = 0;
	int k, n, prim;

	for (line = text; line != NULL; line = nl ? nl + 1 : NULL) {
		const char *name = NULL;

		nl = memchr(line, '\n', (size_t)(end - line));
		lineno++;
		if (memchr(line, '\0', (size_t)((nl ? nl : end) - line)))
			die("%s:%ld: a NUL byte (not a text file?)", sc->file,
			    lineno);
		if (nl)
			*nl = '\0';
		n = split_words(line, w, 64);
		if (n == 0)
			continue;
		if (n < 0)
			die("%s:%ld: more than 64 words", sc->file, lineno);
		if ((prim = prim_find(w[0], 1, err, sizeof err)) < 0)
			die("%s:%ld: %s", sc->file, lineno, err);
		if (!method_ok(prim, method)) {
			list_methods(list, sizeof list, prim);
			die("%s:%ld: --method=%s: unknown method for %s (%s)",
			    sc->file, lineno, rc_method_name(method),
			    prims[prim].name, list);
		}
		in = *base;
		for (k = 1; k < n; k++) {
			if (strncmp(w[k], "name=", 5) == 0) {
				if (name)
					die("%s:%ld: %.80s: name given twice", sc->file,
					    lineno, w[k]);
				if (!name_ok(w[k] + 5))
					die("%s:%ld: %.80s: a name is letters, digits, "
					    "'_', '-' and '.'", sc->file, lineno, w[k]);
				name = w[k] + 5;
				continue;
			}
			if (word_is(w[k], "o", "origin") ||
			    word_is(w[k], "d", "direction") ||
			    word_is(w[k], "tmin", NULL) ||
			    word_is(w[k], "tmax", NULL))
				die("%s:%ld: %.80s: the ray is given on the command "
				    "line, not in the scene", sc->file, lineno, w[k]);
			if (parse_arg(prim, w + k, n - k, &in, 1, err,
			    sizeof err) != 0)
				die("%s:%ld: %s", sc->file, lineno, err);
		}
		if (exercise_build(prim, &in, &ex, err, sizeof err) != 0)
			die("%s:%ld: %s", sc->file, lineno, err);
		/* the kernel's own checks, once, on a probe ray (a
		   degenerate triangle is refused here, not at every ray) */
		if (prims[prim].degenerate && prims[prim].kernel(&probe, &ex.g,
		    RC_NEED_HIT, RC_METHOD_STABLE, &res) == RC_EDEGENERATE)
			die("%s:%ld: %.80s: %s", sc->file, lineno,
			    in.pv[param_index(prim,
			    prims[prim].degenerate_param)].word,
			    prims[prim].degenerate);
		if (sc->n == sc->cap) {
			sc->cap = sc->cap ? 2 * sc->cap : 1024;
			sc->p = xrealloc(sc->p, (size_t)sc->cap * sizeof *sc->p);
		}
		sp = &sc->p[sc->n++];
		memset(sp, 0, sizeof *sp);
		sp->prim = prim;
		sp->line = lineno;
		sp->name = name;
		sp->g = ex.g;
		sp->bounded = prim_bounds(sp, ex.dim, sp->lo, sp->hi, 1);
	}
}

/* ------------------------------------------------------------------ */
/* The hierarchy */

static void
box_of(const struct scene *sc, int first, int count, double *lo, double *hi)
{
	int i, j;

	for (j = 0; j < 3; j++) {
		lo[j] = INFINITY;
		hi[j] = -INFINITY;
	}
	for (i = first; i < first + count; i++) {
		const struct sprim *sp = &sc->p[sc->idx[i]];

		for (j = 0; j < 3; j++) {
			if (sp->lo[j] < lo[j])
				lo[j] = sp->lo[j];
			if (sp->hi[j] > hi[j])
				hi[j] = sp->hi[j];
		}
	}
}

/* Reorder idx[lo..hi) so that idx[k] has the k-th centroid on axis. */
static void
select_kth(struct scene *sc, int lo, int hi, int k, int axis)
{
	int *a = sc->idx, i, j, t;
	double piv;

	hi--;
	while (lo < hi) {
		/* median of three as the pivot value */
		double x = sc->cen[a[lo]][axis], y = sc->cen[a[(lo + hi) / 2]][axis],
		    z = sc->cen[a[hi]][axis];

		piv = x < y ? (y < z ? y : (x < z ? z : x)) :
		    (x < z ? x : (y < z ? z : y));
		i = lo;
		j = hi;
		while (i <= j) {
			while (sc->cen[a[i]][axis] < piv)
				i++;
			while (sc->cen[a[j]][axis] > piv)
				j--;
			if (i <= j) {
				t = a[i];
				a[i] = a[j];
				a[j] = t;
				i++;
				j--;
			}
		}
		if (k <= j)
			hi = j;
		else if (k >= i)
			lo = i;
		else
			return;
	}
}

static int
build(struct scene *sc, int first, int count)
{
	struct node *nd;
	double clo[3], chi[3], ext;
	int k = sc->nnodes++, i, j, axis, mid;

	nd = &sc->nodes[k];
	nd->first = first;
	nd->count = count;
	nd->right = -1;
	if (count <= LEAF_SIZE) {
		box_of(sc, first, count, nd->lo, nd->hi);
		return k;
	}
	for (j = 0; j < 3; j++) {
		clo[j] = INFINITY;
		chi[j] = -INFINITY;
	}
	for (i = first; i < first + count; i++)
		for (j = 0; j < 3; j++) {
			double c = sc->cen[sc->idx[i]][j];

			if (c < clo[j])
				clo[j] = c;
			if (c > chi[j])
				chi[j] = c;
		}
	axis = 0;
	ext = chi[0] - clo[0];
	for (j = 1; j < 3; j++)
		if (chi[j] - clo[j] > ext) {
			ext = chi[j] - clo[j];
			axis = j;
		}
	mid = first + count / 2;
	select_kth(sc, first, first + count, mid, axis);
	sc->nodes[k].count = 0;
	build(sc, first, mid - first);
	i = build(sc, mid, first + count - mid);
	/* an inner box is the union of its children's (sc->nodes may not
	   move: it was sized for all 2n - 1 nodes) */
	nd = &sc->nodes[k];
	nd->right = i;
	for (j = 0; j < 3; j++) {
		nd->lo[j] = fmin(sc->nodes[k + 1].lo[j], sc->nodes[i].lo[j]);
		nd->hi[j] = fmax(sc->nodes[k + 1].hi[j], sc->nodes[i].hi[j]);
	}
	return k;
}

static void
build_bvh(struct scene *sc)
{
	int i, j;

	sc->idx = xrealloc(NULL, (size_t)(sc->n ? sc->n : 1) * sizeof *sc->idx);
	sc->unb = xrealloc(NULL, (size_t)(sc->n ? sc->n : 1) * sizeof *sc->unb);
	sc->cen = xrealloc(NULL, (size_t)(sc->n ? sc->n : 1) * sizeof *sc->cen);
	sc->nb = sc->nu = 0;
	for (i = 0; i < sc->n; i++) {
		if (sc->p[i].bounded) {
			sc->idx[sc->nb++] = i;
			for (j = 0; j < 3; j++)
				sc->cen[i][j] = sc->p[i].lo[j] / 2 +
				    sc->p[i].hi[j] / 2;
		} else
			sc->unb[sc->nu++] = i;
	}
	sc->nodes = xrealloc(NULL, (size_t)(2 * sc->nb + 1) * sizeof *sc->nodes);
	sc->nnodes = 0;
	if (sc->nb > 0)
		build(sc, 0, sc->nb);
	free(sc->cen);
	sc->cen = NULL;
}

/*
 * Slab test of the ray against [lo, hi], restricted to t in [t0, t1]:
 * 1 and the entry t in *entry when the ray meets the box there.  The
 * interval of each slab is widened by a few ulps (pbrt's gamma(3)
 * argument) so that rounding never culls a box the exact ray touches;
 * a zero direction component compares the origin instead of dividing.
 */
static int
ray_box_eps(const rc_ray *r, const double *lo, const double *hi, double t0,
    double t1, double *entry, double eps)
{
	double tn, tf, x;
	int i;

	for (i = 0; i < r->dim; i++) {
		if (r->d[i] == 0) {
			if (r->o[i] < lo[i] || r->o[i] > hi[i])
				return 0;
			continue;
		}
		tn = (lo[i] - r->o[i]) / r->d[i];
		tf = (hi[i] - r->o[i]) / r->d[i];
		if (tn > tf) {
			x = tn;
			tn = tf;
			tf = x;
		}
		tn -= fabs(tn) * eps;
		tf += fabs(tf) * eps;
		if (tn > t0)
			t0 = tn;
		if (tf < t1)
			t1 = tf;
		if (t0 > t1)
			return 0;
	}
	*entry = t0;
	return 1;
}

static int
ray_box(const rc_ray *r, const double *lo, const double *hi, double t0,
    double t1, double *entry)
{
	return ray_box_eps(r, lo, hi, t0, t1, entry, 4 * DBL_EPSILON);
}

/* ------------------------------------------------------------------ */
/* Queries */

static int
run_kernel(const struct sprim *sp, const rc_ray *ray, unsigned need,
    int method, rc_result *res)
{
	return prims[sp->prim].kernel(ray, &sp->g, need, method, res);
}

struct ctx {
	const struct scene *sc;
	const rc_ray *ray;
	int method;
	enum query q;
	unsigned need;
	struct answer *an;
};

/* Test primitive i; returns 1 when --any may stop. */
static int
test_prim(struct ctx *cx, int i)
{
	const struct sprim *sp = &cx->sc->p[i];
	struct answer *an = cx->an;
	rc_result res;
	double t;
	int k, st;

	an->tested++;
	st = run_kernel(sp, cx->ray, cx->need, cx->method, &res);
	if (st != RC_OK)
		die("%s:%ld: %s: %s", cx->sc->file, sp->line,
		    prims[sp->prim].name, rc_strerror(st));
	/* 1 + the number of intersections (--all) */
	an->was_tested[i] = (unsigned char)(1 + (cx->q == Q_ALL ? res.nhits : 0));
	if (cx->q == Q_ALL) {
		for (k = 0; k < res.nhits; k++) {
			if (an->nall == an->capall) {
				an->capall = an->capall ? 2 * an->capall : 64;
				an->all = xrealloc(an->all,
				    (size_t)an->capall * sizeof *an->all);
			}
			an->all[an->nall].prim = i;
			an->all[an->nall++].h = res.hits[k];
		}
	}
	if (!res.hit)
		return 0;
	if (cx->q == Q_ANY) {
		an->hit = 1;
		an->best = i;
		return 1;
	}
	t = res.hits[res.nearest].t;
	/* equal t: the earlier line wins, whatever the visiting order */
	if (!an->hit || t < an->best_t || (t == an->best_t &&
	    sp->line < cx->sc->p[an->best].line)) {
		an->hit = 1;
		an->best = i;
		an->best_t = t;
	}
	return 0;
}

static void
query(struct ctx *cx)
{
	const struct scene *sc = cx->sc;
	const struct node *nd;
	struct answer *an = cx->an;
	struct {
		int node;
		double entry;
	} stack[STACK_MAX];
	/*
	 * A box is culled when the ray meets it only outside [t0, t1]: the
	 * ray's interval (the whole line for --all), for the nearest query
	 * also cut at the nearest hit so far.  The interval is the one the
	 * kernels judge "front" by, so no primitive hit in it is culled; in
	 * particular a tmin > 0 (a shadow ray leaving its own surface) or
	 * a tmin < 0 (hits behind the origin that count) moves t0 with it.
	 */
	double t0 = cx->q == Q_ALL ? -INFINITY : cx->ray->tmin;
	double t1 = cx->q == Q_ALL ? INFINITY : cx->ray->tmax, tl, tr, e;
	int sp = 0, i, k, l, r, hl, hr;

	an->best = -1;
	an->best_t = INFINITY;
	for (i = 0; i < sc->nu; i++)
		if (test_prim(cx, sc->unb[i]))
			return;
	if (sc->nb == 0 || !ray_box(cx->ray, sc->nodes[0].lo, sc->nodes[0].hi,
	    t0, t1, &e))
		return;
	stack[sp].node = 0;
	stack[sp++].entry = e;
	while (sp > 0) {
		sp--;
		if (cx->q == Q_NEAREST && stack[sp].entry > an->best_t)
			continue;
		nd = &sc->nodes[stack[sp].node];
		if (nd->count > 0) {
			for (k = nd->first; k < nd->first + nd->count; k++) {
				const struct sprim *p = &sc->p[sc->idx[k]];

				if (!ray_box(cx->ray, p->lo, p->hi, t0,
				    cx->q == Q_NEAREST ? fmin(t1, an->best_t) : t1,
				    &e))
					continue;
				if (test_prim(cx, sc->idx[k]))
					return;
			}
			continue;
		}
		l = stack[sp].node + 1;
		r = nd->right;
		hl = ray_box(cx->ray, sc->nodes[l].lo, sc->nodes[l].hi, t0,
		    cx->q == Q_NEAREST ? fmin(t1, an->best_t) : t1, &tl);
		hr = ray_box(cx->ray, sc->nodes[r].lo, sc->nodes[r].hi, t0,
		    cx->q == Q_NEAREST ? fmin(t1, an->best_t) : t1, &tr);
		/* push the farther first, so the nearer is visited first */
		if (hl && hr && tr < tl) {
			stack[sp].node = l;
			stack[sp++].entry = tl;
			stack[sp].node = r;
			stack[sp++].entry = tr;
		} else {
			if (hr) {
				stack[sp].node = r;
				stack[sp++].entry = tr;
			}
			if (hl) {
				stack[sp].node = l;
				stack[sp++].entry = tl;
			}
		}
	}
}

static int
cmp_hit(const void *a, const void *b)
{
	const struct shit *x = a, *y = b;

	if (x->h.t < y->h.t)
		return -1;
	if (x->h.t > y->h.t)
		return 1;
	return (x->prim > y->prim) - (x->prim < y->prim);
}

/* ------------------------------------------------------------------ */
/* Output */

/* Why an untested primitive needed no work. */
enum why { W_MISSED, W_BEYOND, W_ANY };

static enum why
why_skipped(const struct scene *sc, const struct answer *an, enum query q,
    const rc_ray *ray, int i, double *entry)
{
	const struct sprim *sp = &sc->p[i];
	double lo[3], hi[3], t0 = q == Q_ALL ? -INFINITY : ray->tmin;
	double t1 = q == Q_ALL ? INFINITY : ray->tmax;

	/* the conservative test decides (on query's interval); the plain
	   box gives the number */
	if (!ray_box(ray, sp->lo, sp->hi, t0, t1, entry))
		return W_MISSED;
	if (prim_bounds(sp, ray->dim, lo, hi, 0))
		ray_box_eps(ray, lo, hi, t0, t1, entry, 0);
	if (q == Q_ANY)
		return W_ANY;
	(void)an;
	return W_BEYOND;
}

static void
show_who(const struct sprim *sp)
{
	out_f("line %d", (int)sp->line);
	if (sp->name)
		out_f(" (%s)", sp->name);
}

/* "NAME-or-line" of --brief */
static void
brief_who(const struct sprim *sp)
{
	if (sp->name)
		out_s(sp->name);
	else
		out_f("%d", (int)sp->line);
}

static void
make_ex(const struct sprim *sp, const rc_ray *ray, int method,
    struct exercise *ex, const struct scene *sc)
{
	int st;

	memset(ex, 0, sizeof *ex);
	ex->prim = sp->prim;
	ex->dim = ray->dim;
	ex->method = method;
	ex->ray = *ray;
	ex->g = sp->g;
	st = run_kernel(sp, ray, RC_NEED_EVERYTHING, method, &ex->res);
	if (st != RC_OK)
		die("%s:%ld: %s: %s", sc->file, sp->line, prims[sp->prim].name,
		    rc_strerror(st));
}

static void
json_who(const struct sprim *sp)
{
	out_f("\"line\":%d,\"name\":", (int)sp->line);
	if (sp->name)
		out_jstr(sp->name);
	else
		out_s("null");
	out_f(",\"primitive\":\"%s\"", prims[sp->prim].name);
}

static void
json_vec(const double *v, int dim)
{
	int i;

	out_c('[');
	for (i = 0; i < dim; i++) {
		if (i)
			out_c(',');
		out_jnum(v[i]);
	}
	out_c(']');
}

static void
show_scene_json(const struct scene *sc, const struct answer *an, enum query q,
    const rc_ray *ray, int method)
{
	struct exercise ex;
	double entry;
	int i, first;

	out_f("{\"query\":\"%s\"", query_names[q]);
	if (interval_set(ray)) {
		out_s(",\"tmin\":");
		out_jnum(ray->tmin);
		out_s(",\"tmax\":");
		out_jnum(ray->tmax);
	}
	out_f(",\"hit\":%s,\"nearest\":", an->hit ? "true" : "false");
	if (q != Q_ANY && an->hit) {
		const rc_hit *h;

		make_ex(&sc->p[an->best], ray, method, &ex, sc);
		h = &ex.res.hits[ex.res.nearest];
		out_c('{');
		json_who(&sc->p[an->best]);
		out_s(",\"t\":");
		out_jnum(h->t);
		out_s(",\"point\":");
		json_vec(h->point, ray->dim);
		out_s(",\"normal\":");
		json_vec(h->normal, ray->dim);
		if (prims[ex.prim].flags & PD_BARY) {
			out_s(",\"barycentric\":");
			json_vec(h->bary, 3);
		}
		out_c('}');
	} else
		out_s("null");
	if (q == Q_ANY && an->hit) {
		out_s(",\"first\":{");
		json_who(&sc->p[an->best]);
		out_c('}');
	}
	out_s(",\"hits\":[");
	for (i = 0; i < an->nall; i++) {
		const struct shit *s = &an->all[i];

		if (i)
			out_c(',');
		out_c('{');
		json_who(&sc->p[s->prim]);
		out_s(",\"t\":");
		out_jnum(s->h.t);
		out_s(",\"point\":");
		json_vec(s->h.point, ray->dim);
		out_f(",\"front\":%s}", s->h.front ? "true" : "false");
	}
	out_f("],\"tested\":%d,\"culled\":%d,\"skipped\":[", an->tested,
	    sc->n - an->tested);
	first = 1;
	for (i = 0; i < sc->n; i++) {
		static const char *const reason[] = { "missed", "beyond", "any" };
		enum why w;

		if (an->was_tested[i])
			continue;
		w = why_skipped(sc, an, q, ray, i, &entry);
		if (!first)
			out_c(',');
		first = 0;
		out_f("{\"line\":%d,\"reason\":\"%s\"", (int)sc->p[i].line,
		    reason[w]);
		if (w == W_BEYOND) {
			out_s(",\"entry\":");
			out_jnum(entry);
		}
		out_c('}');
	}
	out_s("]}\n");
}

/* "in front of the origin", or "in [tmin, tmax]" for another interval */
static void
where(const rc_ray *ray)
{
	if (!interval_set(ray)) {
		out_s("in front of the origin");
		return;
	}
	out_s("in ");
	show_interval(ray);
}

static void
show_scene_text(const struct scene *sc, const struct answer *an,
    enum query q, const rc_ray *ray, const struct opts *op)
{
	struct exercise ex;
	double entry;
	int i;

	out_f("scene %s: %d primitive%s (%d in a bounding volume hierarchy of "
	    "%d node%s, %d unbounded)\n", sc->file, sc->n, sc->n == 1 ? "" :
	    "s", sc->nb, sc->nnodes, sc->nnodes == 1 ? "" : "s", sc->nu);
	out_s("ray ");
	show_ray(ray);
	out_f(";  query: %s\n", query_names[q]);

	/* The derivations that decide the answer. */
	if (q == Q_ALL) {
		for (i = 0; i < sc->n; i++) {
			if (an->was_tested[i] < 2)
				continue;
			out_s("\n== ");
			show_who(&sc->p[i]);
			out_s("\n");
			make_ex(&sc->p[i], ray, op->method, &ex, sc);
			show_text(&ex, op);
		}
	} else if (an->hit) {
		out_s("\n== ");
		show_who(&sc->p[an->best]);
		out_s(q == Q_ANY ? ": the first hit found\n" :
		    ": the nearest hit\n");
		make_ex(&sc->p[an->best], ray, op->method, &ex, sc);
		show_text(&ex, op);
	}

	/* Why nothing more was computed for the others. */
	out_s("\n");
	for (i = 0; i < sc->n; i++) {
		const struct sprim *sp = &sc->p[i];

		if (i == an->best && q != Q_ALL)
			continue;
		show_who(sp);
		out_f(": %s: ", prims[sp->prim].name);
		if (an->was_tested[i]) {
			rc_result res;

			if (q == Q_ALL) {
				int cnt = an->was_tested[i] - 1;

				if (cnt)
					out_f("tested: %d intersection%s\n", cnt,
					    cnt > 1 ? "s" : "");
				else
					out_s("tested: no intersection\n");
				continue;
			}
			run_kernel(sp, ray, RC_NEED_T, op->method, &res);
			if (res.hit)
				out_f("tested: hit at t = %g, not nearer than "
				    "t = %g\n", res.hits[res.nearest].t, an->best_t);
			else {
				out_s("tested: no hit ");
				where(ray);
				out_s("\n");
			}
			continue;
		}
		switch (why_skipped(sc, an, q, ray, i, &entry)) {
		case W_MISSED:
			if (q == Q_ALL)
				out_s("the line misses its bounding box\n");
			else if (interval_set(ray)) {
				out_s("the ray misses its bounding box in ");
				show_interval(ray);
				out_s("\n");
			} else
				out_s("the ray misses its bounding box\n");
			break;
		case W_ANY:
			out_s("not needed for --any\n");
			break;
		default:
			out_f("bounding box entered at t = %g beyond the nearest "
			    "hit t = %g\n", entry, an->best_t);
			break;
		}
	}

	out_s("\n");
	if (q == Q_ALL) {
		out_f("%d intersection%s, by t:\n", an->nall,
		    an->nall == 1 ? "" : "s");
		for (i = 0; i < an->nall; i++) {
			const struct shit *s = &an->all[i];

			out_f("  t = %g  at %v  ", s->h.t, s->h.point);
			show_who(&sc->p[s->prim]);
			out_f(" %s", prims[sc->p[s->prim].prim].name);
			if (!s->h.front && interval_set(ray)) {
				out_s("  (outside ");
				show_interval(ray);
				out_s(")");
			} else if (!s->h.front)
				out_s("  (behind the origin)");
			out_s("\n");
		}
	} else if (!an->hit) {
		out_s("no hit ");
		where(ray);
		out_s("\n");
	} else if (q == Q_ANY) {
		out_s("hit: ");
		show_who(&sc->p[an->best]);
		out_s(" is hit ");
		where(ray);
		out_s("\n");
	} else {
		const rc_hit *h;

		make_ex(&sc->p[an->best], ray, op->method, &ex, sc);
		h = &ex.res.hits[ex.res.nearest];
		out_s("nearest hit: ");
		show_who(&sc->p[an->best]);
		out_f(" %s at t = %g, point %v, normal %v",
		    prims[ex.prim].name, h->t, h->point, h->normal);
		if (prims[ex.prim].flags & PD_BARY)
			out_f(", λ = (%g, %g, %g)", h->bary[0], h->bary[1],
			    h->bary[2]);
		out_s("\n");
	}
	out_f("tested %d, culled %d of %d\n", an->tested, sc->n - an->tested,
	    sc->n);
}

static void
show_scene_brief(const struct scene *sc, const struct answer *an,
    enum query q, const rc_ray *ray, int method)
{
	struct exercise ex;
	const rc_hit *h;
	int i, k;

	if (q == Q_ALL) {
		for (k = 0; k < an->nall; k++) {
			h = &an->all[k].h;
			out_num(h->t);
			for (i = 0; i < ray->dim; i++) {
				out_c(' ');
				out_num(h->point[i]);
			}
			out_c(' ');
			brief_who(&sc->p[an->all[k].prim]);
			out_c('\n');
		}
		return;
	}
	if (q == Q_ANY || !an->hit)
		return;
	make_ex(&sc->p[an->best], ray, method, &ex, sc);
	h = &ex.res.hits[ex.res.nearest];
	out_num(h->t);
	for (i = 0; i < ray->dim; i++) {
		out_c(' ');
		out_num(h->point[i]);
	}
	out_c(' ');
	brief_who(&sc->p[an->best]);
	out_c('\n');
}

/* ------------------------------------------------------------------ */

static const char scene_usage[] =
    "usage: raycalc [OPTION]... scene FILE o=X,Y,Z d=X,Y,Z [tmin=T] [tmax=T]\n"
    "  FILE: one primitive per line (sphere, plane, triangle, box,\n"
    "  cylinder) with its NAME=VALUE words and an optional name=WORD;\n"
    "  '#' comments; '-' reads standard input.\n"
    "  tmin, tmax: the interval of t that counts (default 0 and inf)\n"
    "  --any   is anything hit (exit status 0/1), stop at the first hit\n"
    "  --all   every intersection of every primitive, sorted by t\n"
    "  --json, --brief (-q), --ascii, --digits=N, --method=M, --errors\n";

int
scene_main(int argc, char **argv)
{
	struct scene sc;
	struct answer an;
	struct ctx cx;
	struct opts op;
	struct input base, rin;
	enum query q = Q_NEAREST;
	const char *file = NULL, *method_word = NULL;
	char err[512], *text;
	size_t len;
	int i, seen_scene = 0, nopt_end = 0, ascii_opt = 0, any = 0, all = 0;
	rc_ray ray;

	memset(&op, 0, sizeof op);
	memset(&base, 0, sizeof base);
	memset(&rin, 0, sizeof rin);
	op.exact = -1;
	for (i = 1; i < argc; i++) {
		const char *a = argv[i];

		if (!nopt_end && a[0] == '-' && a[1] != '\0' &&
		    common_option(a, &op, &ascii_opt, &method_word))
			continue;
		if (!nopt_end && a[0] == '-' && a[1] != '\0' &&
		    strchr(a, '=') == NULL) {
			if (strcmp(a, "--") == 0)
				nopt_end = 1;
			else if (strcmp(a, "--any") == 0)
				any = 1;
			else if (strcmp(a, "--all") == 0)
				all = 1;
			else if (strcmp(a, "--help") == 0 || strcmp(a, "-h") == 0) {
				fputs(scene_usage, stdout);
				return out_finish() ? 2 : 0;
			} else if (strcmp(a, "--version") == 0) {
				cli_version();
				return out_finish() ? 2 : 0;
			} else
				unknown_option(a, 1);
			continue;
		}
		if (!nopt_end && a[0] == '-' && a[1] == '-')
			unknown_option(a, 1);
		if (!seen_scene) {
			if (strcmp(a, "scene") != 0)
				die("%.80s: unexpected before 'scene' (usage: raycalc "
				    "[OPTION]... scene FILE o=... d=...)", a);
			seen_scene = 1;
			continue;
		}
		if (file == NULL) {
			file = a;
			continue;
		}
		/* the ray's words, read as a sphere's (o, d, tmin, tmax) */
		if (!word_is(a, "o", "origin") && !word_is(a, "d", "direction") &&
		    !word_is(a, "tmin", NULL) && !word_is(a, "tmax", NULL))
			die("%.80s: unknown parameter for scene (o, d, tmin, tmax: "
			    "the primitives are in the file)", a);
		if (parse_arg(P_SPHERE, argv + i, argc - i, &rin, 0, err,
		    sizeof err) != 0)
			die("%s", err);
	}
	/* the primitives' lines are built over o and d only: their own
	   tables put other parameters where the sphere has tmin, tmax */
	base.pv[0] = rin.pv[0];
	base.pv[1] = rin.pv[1];
	if (file == NULL)
		die("scene: missing FILE (usage: raycalc [OPTION]... scene FILE "
		    "o=... d=...)");
	if (base.pv[0].word == NULL)
		die("scene: missing parameter o (origin)");
	if (base.pv[1].word == NULL)
		die("scene: missing parameter d (direction)");
	if (base.pv[0].dim != base.pv[1].dim)
		die("%.80s: %d components, but %.80s has %d", base.pv[1].word,
		    base.pv[1].dim, base.pv[0].word, base.pv[0].dim);
	if (base.pv[1].v[0] == 0 && base.pv[1].v[1] == 0 &&
	    base.pv[1].v[2] == 0)
		die("%.80s: direction must not be the zero vector",
		    base.pv[1].word);
	rc_ray_init(&ray, base.pv[0].v, base.pv[1].v, base.pv[0].dim);
	if (interval_build(&rin.pv[param_index(P_SPHERE, "tmin")],
	    &rin.pv[param_index(P_SPHERE, "tmax")], &ray.tmin, &ray.tmax, err,
	    sizeof err) != 0)
		die("%s", err);
	if (any && all)
		die("--any and --all: choose one query");
	q = any ? Q_ANY : all ? Q_ALL : Q_NEAREST;
	op.method = RC_METHOD_STABLE;
	if (method_word && (op.method = rc_method_lookup(method_word + 9)) < 0)
		die("%s: unknown method", method_word);
	opts_check(&op);

	memset(&sc, 0, sizeof sc);
	sc.file = strcmp(file, "-") == 0 ? "(standard input)" : file;
	text = slurp(file, &len);
	load(&sc, text, len, &base, op.method);
	build_bvh(&sc);


	memset(&an, 0, sizeof an);
	an.was_tested = xrealloc(NULL, (size_t)(sc.n ? sc.n : 1));
	memset(an.was_tested, 0, (size_t)(sc.n ? sc.n : 1));
	cx.sc = &sc;
	cx.ray = &ray;
	cx.method = op.method;
	cx.q = q;
	cx.an = &an;
	cx.need = q == Q_ANY ? RC_NEED_HIT : q == Q_ALL ?
	    RC_NEED_T | RC_NEED_ALL | RC_NEED_POINT : RC_NEED_T;
	query(&cx);
	if (q == Q_ALL) {
		qsort(an.all, (size_t)an.nall, sizeof *an.all, cmp_hit);
		for (i = 0; i < an.nall; i++)
			if (an.all[i].h.front) {
				an.hit = 1;
				break;
			}
	}

	out_init(ascii_opt || !locale_is_utf8(), op.digits);
	op.ascii = ascii_opt;
	out_set_dim(ray.dim);
	if (op.json)
		show_scene_json(&sc, &an, q, &ray, op.method);
	else if (op.brief)
		show_scene_brief(&sc, &an, q, &ray, op.method);
	else
		show_scene_text(&sc, &an, q, &ray, &op);
	free(an.all);
	free(an.was_tested);
	free(sc.p);
	free(sc.idx);
	free(sc.unb);
	free(sc.nodes);
	free(text);
	if (out_finish() != 0) {
		fprintf(stderr, "raycalc: write error: %s\n", strerror(errno));
		return 2;
	}
	return an.hit ? 0 : 1;
}
