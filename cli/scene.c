/*
 * scene.c: raycalc [OPTION]... scene FILE o=... d=...
 *	    raycalc [OPTION]... scene FILE --batch [o=...] [d=...] < rays
 *
 * A scene file holds one primitive per line in the command line's own
 * syntax ("sphere c=0,0,0 r=1 name=ball"), with '#' comments and blank
 * lines, or a line "mesh file=F.obj [name=WORD]" that reads a Wavefront
 * OBJ mesh (obj.c) into triangles; a FILE named *.obj (any case) is
 * read as an OBJ file, the whole scene.  Every line is checked before anything is computed; a bad one is
 * "raycalc: FILE:LINE: message" and exit status 2 with nothing on stdout.
 * The file is read a line at a time (the line reader of batch.c) and
 * what it may take is bounded: a line by RAYCALC_MAX_LINE bytes, the
 * scene by RAYCALC_MAX_PRIMS primitives, each past its limit a
 * FILE:LINE: error, so that no input (/dev/zero, an endless pipe) makes
 * raycalc grow until memory runs out.  The reader (scene_read, scene.h)
 * does not exit: each failure, a bad line or memory run out, returns
 * its one-line message in sc->err, and scene_main exits with it, so
 * that a fuzzer can read any bytes and free what was read.
 *
 * Queries: the nearest hit in the ray's interval [tmin, tmax] (default
 * [0, inf): in front of the origin), --any (is anything hit in the
 * interval: exit status only, stopping at the first hit found) and --all
 * (every intersection of the line with every primitive, sorted by t; the
 * interval says which are "front").
 *
 * With --batch the tree is built once and every line of standard input
 * is a ray (o=, d=, tmin=, tmax=, name=, over the command line's), one
 * answer line each, as in batch mode.  Nothing is O(n) per ray: the
 * record of which primitives were tested, which only the report of one
 * ray needs, is not kept.
 *
 * Cost: primitives with a finite bounding box go into a bounding volume
 * hierarchy, built top-down by a binned surface area heuristic (the
 * median below DEPTH_MAX), 2n nodes at most.  Planes and infinite
 * cylinders have no finite box and sit in a list that every query tests
 * first.  A query walks the tree iteratively, the nearer child first,
 * and skips a node whose box the ray meets only outside [tmin, tmax], or
 * enters beyond the nearest hit found so far (--any stops at the first
 * hit), so it tests about O(log n) boxes and few primitives for a ray in
 * a spread-out scene, O(n) at worst (every box on the ray, or --all).
 * Reading and checking the file is O(n) and dominates for one ray.
 *
 * Memory (issue 14: a mesh at most 48 bytes a triangle beyond its
 * vertices): a mesh keeps its vertices once (24 bytes each) and a
 * triangle is a struct item, its three vertex numbers and its number in
 * the scene (16 bytes), plus its OBJ line (4 bytes) when the OBJ file is
 * the scene; its name is made when a report needs it, from its mesh's
 * runs of o/g names, and its box from its vertices.  A node is 32 bytes
 * (float boxes rounded outward), about half a node a triangle.  The
 * other primitives are a struct sprim each, 144 bytes.
 */
#include <assert.h>
#include <errno.h>
#include <fcntl.h>
#include <float.h>
#include <langinfo.h>
#include <limits.h>
#include <locale.h>
#include <math.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <unistd.h>

#include "cli.h"
#include "exact.h"
#include "jw.h"
#include "num.h"
#include "obj.h"
#include "out.h"
#include "scene.h"

#define die cli_die

/* A message's room: cli_die's own (diag.c), so that a message of the
   reader is cut where cli_die cut it when the reader still exited. */
#define MSG_SIZE	2048

/* sc->file of a scene on standard input */
static const char stdin_name[] = "(standard input)";

enum query { Q_NEAREST, Q_ANY, Q_ALL };

static const char *const query_names[] = { "nearest", "any", "all" };

/*
 * A primitive of a scene line (not a mesh's triangle, see struct item):
 * only what the kernels need.
 */
struct sprim {
	int prim;		/* enum rc_prim */
	int bounded;		/* has a finite bounding box */
	long line;		/* 1-based line of the scene file */
	long name;		/* name=WORD at names + name, or -1 */
	double lo[3], hi[3];	/* bounding box (bounded only) */
	rc_geom g;
};

/*
 * A bounded primitive in the hierarchy, in leaf order: a mesh's
 * triangle, its vertices A, B, C (the face's fan order, so that two
 * faces sharing an edge give the kernel the same two points) in sc->v,
 * or (v[0] == ITEM_PRIM) a scene line's primitive, sc->p[v[1]].  id is
 * its number in the scene (the order of its line, or of its triangle in
 * the mesh), which breaks ties and indexes the report.  Vertex numbers
 * are below ITEM_PRIM (load_mesh checks), ids below 2^30.
 */
struct item {
	uint32_t v[3];
	uint32_t id;
};

#define ITEM_PRIM	UINT32_MAX

/*
 * A BVH node: its box, rounded outward to floats (to_float_box), and
 * either a leaf's primitives, items[first .. first+count), or (count 0)
 * its children, side by side at first and first + 1.  32 bytes: the
 * two boxes a visit tests are one 64-byte line (the pairs are aligned,
 * build_bvh).
 */
struct node {
	float lo[3], hi[3];
	int first, count;
};

/* A hit of --all. */
struct shit {
	int prim;		/* index in the scene */
	rc_hit h;
};

#define LEAF_SIZE	4
/*
 * The tree is split by a binned surface area heuristic (SAH_BINS bins of
 * the centroids a node, on each axis) down to DEPTH_MAX, by the median
 * below it, whose depth is log2(n) + 1 more at most (n <= 2^30, so 31):
 * a path is never longer than DEPTH_MAX + 31 nodes, and the traversal's
 * stack, one entry a level plus the sibling pushed beside it, fits
 * STACK_MAX.
 */
#define SAH_BINS	16
#define DEPTH_MAX	64
#define STACK_MAX	(DEPTH_MAX + 31 + 2)

/*
 * The most primitives a scene may have unless RAYCALC_MAX_PRIMS says
 * otherwise.  Measured as the peak resident memory of --batch on 10^6
 * of them: a mesh's triangle takes 37 bytes beyond its vertices (its
 * item, its f line, half a node), a scene line's primitive about 250
 * (its struct sprim, its item, its float box, half a node, and its
 * dbox while the tree is built); so 160 MB to 1 GB at the limit, and
 * the meshes' vertices (24 bytes each, three a triangle at most).  The
 * report of one ray adds up to 5 bytes a primitive (was_tested, pos).
 */
#define MAX_PRIMS_DEFAULT	4000000
#define MAX_PRIMS_LIMIT		1000000000	/* 2n + 1 nodes fit an int */

/* A scene of at most this many primitives is reported one primitive a
   line by default (an exercise's scene); a larger one by counts. */
#define LIST_MAX	20

/* A run of a mesh's triangles under one o/g name, from triangle k on. */
struct nrun {
	long k;			/* 1-based, in the mesh */
	long name;		/* at sc->names + name */
};

/*
 * A mesh read from a Wavefront OBJ file (obj.c): what the report says
 * of it, and what its triangles' names and lines are made from.  Its
 * triangles are the scene's primitives first .. first + triangles - 1,
 * after the psofar primitives of scene lines before it.
 */
struct mesh {
	char *file;		/* the path opened, as in messages */
	long line;		/* the scene's mesh line; 0: the OBJ is the scene */
	long vertices, faces, triangles;
	long ignored[OBJ_NKIND];
	int first, psofar;
	long prefix;		/* the mesh line's name=, at sc->names, or -1 */
	struct nrun *runs;	/* by k; runs[0].k == 1 */
	long nruns, capruns;
	uint32_t *lines;	/* OBJ scene: each triangle's f line; else NULL */
	long caplines;
};

struct scene {
	const char *file;	/* as shown in messages */
	int dim;		/* of every primitive; 0 while empty */
	int n, max;		/* primitives, meshes' triangles included;
				   max: RAYCALC_MAX_PRIMS */
	struct sprim *p;	/* the primitives of scene lines */
	int np, capp;
	char *names;		/* the name=WORDs, NUL-terminated, in a row */
	size_t nnames, capnames;
	double (*v)[3];		/* every mesh's vertices */
	long nv;
	struct item *items;	/* bounded primitives, in BVH leaf order
				   once built, in the scene's before */
	int nb, capitems;
	float (*fbox)[6];	/* with a scene line's primitive among them:
				   items[k]'s box, rounded outward (lo, hi),
				   read in a row; NULL for meshes alone */
	struct node *nodes;	/* nodemem + 1 (build_bvh) */
	struct node *nodemem;
	double (*nbox)[6];	/* the nodes' boxes in double, when the
				   scene's do not fit floats (float_fits);
				   else NULL */
	int nnodes;
	struct uprim {		/* unbounded primitives */
		int id, pi;	/* in the scene, in p */
	} *unb;
	int nu, capu;
	struct mesh *meshes;
	int nmeshes;
	char *namebuf;		/* a mesh triangle's name (tri_name) */
	size_t capnamebuf;
	int *pos;		/* the report of one ray: primitive i is
				   items[pos[i]] (-1: unbounded); else NULL */
	struct scene_io io;	/* how files are opened, the longest line */
	size_t line_max;	/* io.line_max's answer, once asked; or 0 */
	char err[MSG_SIZE];	/* why scene_read or scene_trace failed */
};

/* What a query found. */
struct answer {
	int hit;
	int best;		/* nearest (or --any's first) hit, or -1 */
	int best_k;		/* its item, or -1 (unbounded) */
	double best_t;
	int tested;
	/* per primitive, for the report of one ray only (NULL in batch
	   mode): 0 not tested, else 1 + its number of intersections */
	unsigned char *was_tested;
	struct shit *all;
	int nall, capall;
#ifdef RAYCALC_SCENE_STATS
	/* cc -DRAYCALC_SCENE_STATS: --batch ends with the averages a ray */
	long st_rays, st_nodes, st_items;
	long st_tested;
#endif
};

/* realloc, or exit with "raycalc: WHAT: out of memory", WHAT naming
   what was being built or reported (a query's, the report's). */
static void *
grow(void *p, size_t n, const char *fmt, ...)
{
	char what[512];
	va_list ap;

	if ((p = realloc(p, n ? n : 1)) != NULL)
		return p;
	va_start(ap, fmt);
	vsnprintf(what, sizeof what, fmt, ap);
	va_end(ap);
	die("%s: out of memory", what);
	return NULL;
}

/*
 * The reader's failure: the message into sc->err, and -1.  The reader
 * returns where raycalc used to exit, so every failure of it is one of
 * these, and what it allocated hangs off sc for scene_free.
 */
static int
sc_fail(struct scene *sc, const char *fmt, ...)
{
	va_list ap;

	va_start(ap, fmt);
	vsnprintf(sc->err, sizeof sc->err, fmt, ap);
	va_end(ap);
	return -1;
}

/* The reader's realloc: NULL with "WHAT: out of memory" in sc->err, p
   kept (and still the caller's to free), as grow would have said it. */
static void *
sc_grow(struct scene *sc, void *p, size_t n, const char *fmt, ...)
{
	char what[512];
	va_list ap;
	void *q;

	if ((q = realloc(p, n ? n : 1)) != NULL)
		return q;
	va_start(ap, fmt);
	vsnprintf(what, sizeof what, fmt, ap);
	va_end(ap);
	sc_fail(sc, "%s: out of memory", what);
	return NULL;
}

/* The longest line the reader takes, asked of io once. */
static size_t
sc_line_max(struct scene *sc)
{
	if (sc->line_max == 0)
		sc->line_max = sc->io.line_max(sc->io.arg);
	return sc->line_max;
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

static int
ray_word_is(const char *w)
{
	return word_is(w, "o", "origin") || word_is(w, "d", "direction") ||
	    word_is(w, "tmin", NULL) || word_is(w, "tmax", NULL);
}

/*
 * A name=WORD word into *name (the caller's buffer, a scene line or a
 * ray line): 0, or -1 with the message in err.
 */
static int
name_word(const char *w, const char **name, char *err, size_t n)
{
	if (*name)
		return cli_fail(err, n, "%.*s: name given twice", WCUT(w));
	if (!name_ok(w + 5))
		return cli_fail(err, n, "%.*s: a name is letters, digits, '_', "
		    "'-' and '.'", WCUT(w));
	*name = w + 5;
	return 0;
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

	if (!prims[sp->prim]->bounds(&sp->g, lo, hi, &slack))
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
 * In batch mode without o= and d= on the command line a scene line has
 * no ray to be built over: it gets o = 0 and d along the last axis, of
 * the dimension of the line's first vector (else the scene's, else 3),
 * only so that exercise_build checks the primitive's own words.
 */
static void
stand_in_ray(int prim, struct input *in, int scene_dim)
{
	static const char *const words[2][2] = {
		{ "o=0,0", "d=0,1" }, { "o=0,0,0", "d=0,0,1" }
	};
	const struct pdef *pd = prims[prim]->params;
	int j, dim = 0;

	for (j = 0; pd[j].name && dim == 0; j++)
		if (pd[j].kind == K_VEC && in->pv[j].word)
			dim = in->pv[j].dim;
	if (dim == 0)
		dim = scene_dim ? scene_dim : 3;
	for (j = 0; j < 2; j++) {
		if (in->pv[j].word)
			continue;
		memset(&in->pv[j], 0, sizeof in->pv[j]);
		in->pv[j].word = words[dim == 3][j];
		in->pv[j].dim = dim;
		if (j == 1)
			in->pv[j].v[dim - 1] = 1;
	}
}

/* A copy of name, read at file:lineno, in the scene's names: its
   offset, or -1 (sc_fail). */
static long
keep_name(struct scene *sc, const char *file, const char *name,
    long lineno)
{
	size_t k = strlen(name) + 1, cap;
	long at = (long)sc->nnames;
	char *p;

	if (sc->capnames - sc->nnames < k) {
		cap = 2 * sc->capnames + k + 4096;
		if ((p = sc_grow(sc, sc->names, cap, "%s:%ld: the names of %d "
		    "primitives", file, lineno, sc->n)) == NULL)
			return -1;
		sc->names = p;
		sc->capnames = cap;
	}
	memcpy(sc->names + sc->nnames, name, k);
	sc->nnames += k;
	return at;
}

/* One more primitive of the scene, read at file:lineno (a scene's line
   or a mesh's), within RAYCALC_MAX_PRIMS: its number, or -1. */
static int
count_prim(struct scene *sc, const char *file, long lineno)
{
	if (sc->n == sc->max)
		return sc_fail(sc, "%s:%ld: more than %d primitives "
		    "(RAYCALC_MAX_PRIMS sets the limit)", file, lineno, sc->max);
	return sc->n++;
}

/* A bounded primitive's item, in the scene's order (build_bvh puts the
   items in leaf order): 0 or -1. */
static int
push_item(struct scene *sc, uint32_t a, uint32_t b, uint32_t c, int id,
    const char *file, long lineno)
{
	struct item *it;
	int cap;

	if (sc->nb == sc->capitems) {
		cap = sc->capitems ? 2 * sc->capitems : 1024;
		if (cap > sc->max)
			cap = sc->max;
		if ((it = sc_grow(sc, sc->items, (size_t)cap * sizeof *it,
		    "%s:%ld: reading the scene (%d primitives so far)", file,
		    lineno, sc->n)) == NULL)
			return -1;
		sc->items = it;
		sc->capitems = cap;
	}
	it = &sc->items[sc->nb++];
	it->v[0] = a;
	it->v[1] = b;
	it->v[2] = c;
	it->id = (uint32_t)id;
	return 0;
}

/* The next slot of sc->p, grown by doubling up to the limit, counted as
   a primitive of the scene; NULL (sc_fail) past the limit. */
static struct sprim *
new_prim(struct scene *sc, long lineno)
{
	struct sprim *p;
	int cap;

	if (count_prim(sc, sc->file, lineno) < 0)
		return NULL;
	if (sc->np == sc->capp) {
		cap = sc->capp ? 2 * sc->capp : 1024;
		if (cap > sc->max)
			cap = sc->max;
		if ((p = sc_grow(sc, sc->p, (size_t)cap * sizeof *p, "%s:%ld: "
		    "reading the scene (%d primitives so far)", sc->file,
		    lineno, sc->n)) == NULL)
			return NULL;
		sc->p = p;
		sc->capp = cap;
	}
	return &sc->p[sc->np++];
}

/* Primitive sc->p[pi] just read, number id: into the hierarchy or the
   list of unbounded ones.  0 or -1. */
static int
place_prim(struct scene *sc, int pi, int id, long lineno)
{
	struct uprim *u;
	int cap;

	if (sc->p[pi].bounded)
		return push_item(sc, ITEM_PRIM, (uint32_t)pi, 0, id, sc->file,
		    lineno);
	if (sc->nu == sc->capu) {
		cap = sc->capu ? 2 * sc->capu : 64;
		if ((u = sc_grow(sc, sc->unb, (size_t)cap * sizeof *u,
		    "%s:%ld: reading the scene (%d primitives so far)",
		    sc->file, lineno, sc->n)) == NULL)
			return -1;
		sc->unb = u;
		sc->capu = cap;
	}
	sc->unb[sc->nu].id = id;
	sc->unb[sc->nu++].pi = pi;
	return 0;
}

/* ------------------------------------------------------------------ */
/* Primitives by number: a scene line's, or a mesh's triangle made one */

/*
 * The mesh whose triangle primitive i is, or NULL with *pi its index in
 * sc->p.  The meshes are in the scene's order, each after the psofar
 * scene-line primitives read before it: the last one starting at or
 * before i holds i, or i is the (i - its end)-th scene-line primitive
 * after it.
 */
static const struct mesh *
locate(const struct scene *sc, int i, int *pi)
{
	int lo = 0, hi = sc->nmeshes, mid;
	const struct mesh *m;

	while (lo < hi) {	/* the first mesh starting after i */
		mid = lo + (hi - lo) / 2;
		if (sc->meshes[mid].first <= i)
			lo = mid + 1;
		else
			hi = mid;
	}
	if (lo == 0) {
		*pi = i;
		return NULL;
	}
	m = &sc->meshes[lo - 1];
	if (i < m->first + m->triangles)
		return m;
	*pi = m->psofar + (int)(i - m->first - m->triangles);
	return NULL;
}

/* Triangle k (1-based) of mesh m: its line (the f line's in an OBJ
   scene, else the mesh line's). */
static long
tri_line(const struct mesh *m, long k)
{
	return m->lines ? (long)m->lines[k - 1] : m->line;
}

/*
 * Triangle k of mesh m: its name, [PREFIX.][NAME]#K (tri_name of the
 * reader, where NAME is the o/g name it is under), in sc->namebuf, valid
 * until the next call.  By hand, as sprintf took an eighth of the time
 * of reading a mesh when every triangle was named as read.
 */
static const char *
tri_name(const struct scene *sc, const struct mesh *m, long k)
{
	char digits[24], *p = sc->namebuf;
	const char *name;
	size_t len;
	long lo = 0, hi = m->nruns, mid, x = k;
	int nd = 0;

	assert(k >= 1 && k <= m->triangles && m->nruns > 0);
	while (hi - lo > 1) {	/* the last run starting at or before k */
		mid = lo + (hi - lo) / 2;
		if (m->runs[mid].k <= k)
			lo = mid;
		else
			hi = mid;
	}
	name = sc->names + m->runs[lo].name;
	if (m->prefix >= 0) {
		len = strlen(sc->names + m->prefix);
		memcpy(p, sc->names + m->prefix, len);
		p += len;
		if (name[0])
			*p++ = '.';
	}
	len = strlen(name);
	memcpy(p, name, len);
	p += len;
	*p++ = '#';
	for (; x > 0; x /= 10)
		digits[nd++] = (char)('0' + x % 10);
	while (nd > 0)
		*p++ = digits[--nd];
	*p = '\0';
	return sc->namebuf;
}

/* Who primitive i is in a report: its kind, line and name (NULL when it
   has none; a mesh triangle's is valid until the next call). */
struct who {
	int prim;
	long line;
	const char *name;
	int mesh;		/* a mesh's triangle */
};

static void
who_of(const struct scene *sc, int i, struct who *w)
{
	const struct mesh *m;
	const struct sprim *sp;
	int pi;

	if ((m = locate(sc, i, &pi)) != NULL) {
		w->prim = RC_PRIM_TRIANGLE;
		w->line = tri_line(m, i - m->first + 1);
		w->name = tri_name(sc, m, i - m->first + 1);
		w->mesh = 1;
		return;
	}
	sp = &sc->p[pi];
	w->prim = sp->prim;
	w->line = sp->line;
	w->name = sp->name < 0 ? NULL : sc->names + sp->name;
	w->mesh = 0;
}

/*
 * Primitive i as a struct sprim: sc->p's, or a mesh's triangle made into
 * *tmp from its item, items[k] (k < 0: found through sc->pos), with the
 * box prim_bounds gives it, the one it had in the hierarchy.
 */
static const struct sprim *
prim_get(const struct scene *sc, int i, int k, struct sprim *tmp)
{
	const struct item *it;
	const struct mesh *m;
	int pi, j;

	if ((m = locate(sc, i, &pi)) == NULL)
		return &sc->p[pi];
	if (k < 0) {
		assert(sc->pos != NULL);
		k = sc->pos[i];
	}
	it = &sc->items[k];
	assert(it->id == (uint32_t)i);
	memset(tmp, 0, sizeof *tmp);
	tmp->prim = RC_PRIM_TRIANGLE;
	tmp->line = tri_line(m, i - m->first + 1);
	tmp->name = -1;
	for (j = 0; j < 3; j++) {
		tmp->g.tri.A[j] = sc->v[it->v[0]][j];
		tmp->g.tri.B[j] = sc->v[it->v[1]][j];
		tmp->g.tri.C[j] = sc->v[it->v[2]][j];
	}
	tmp->bounded = prim_bounds(tmp, 3, tmp->lo, tmp->hi, 1);
	return tmp;
}

/* ------------------------------------------------------------------ */
/* Meshes: Wavefront OBJ files (obj.c) */

/* What a triangle of the mesh being read needs to become a primitive. */
struct meshload {
	struct scene *sc;
	struct mesh *m;		/* sc->meshes' last */
	const char *path;	/* the OBJ file, as in messages */
	long vbase;		/* its first vertex in sc->v */
	int failed;		/* mesh_tri failed, the message in sc->err */
};

/* A file named *.obj (any case) is read as a Wavefront OBJ mesh. */
static int
is_obj(const char *file)
{
	size_t k = strlen(file);

	return k > 4 && strcasecmp(file + k - 4, ".obj") == 0 &&
	    file[k - 5] != '/';
}

/* mesh_tri's failure of the scene's own (its limit, its memory): the
   message is whole in sc->err, not one for "FILE:LINE: " before it. */
static int
mesh_failed(struct meshload *ml)
{
	ml->failed = 1;
	return -1;
}

/* The f line of triangle o->ntris of an OBJ scene: 32 bits, as
   RAYCALC_MAX_LINE bytes a line would take 256 GB to pass them. */
static int
keep_f_line(struct meshload *ml, const struct obj *o, char *err, size_t n)
{
	struct mesh *m = ml->m;
	uint32_t *l;
	long cap;

	if (o->line > (long)UINT32_MAX)
		return cli_fail(err, n, "a face beyond line %lu",
		    (unsigned long)UINT32_MAX);
	if (o->ntris > m->caplines) {
		cap = m->caplines ? 2 * m->caplines : 1024;
		if ((l = sc_grow(ml->sc, m->lines, (size_t)cap * sizeof *l,
		    "%s:%ld: reading the scene (%d primitives so far)",
		    ml->path, o->line, ml->sc->n)) == NULL)
			return mesh_failed(ml);
		m->lines = l;
		m->caplines = cap;
	}
	m->lines[o->ntris - 1] = (uint32_t)o->line;
	return 0;
}

/* A new run of the mesh's triangles, from o->ntris on, under the name
   o->name. */
static int
new_run(struct meshload *ml, const struct obj *o)
{
	struct mesh *m = ml->m;
	struct nrun *r;
	long cap, at;

	if (m->nruns == m->capruns) {
		cap = m->capruns ? 2 * m->capruns : 16;
		if ((r = sc_grow(ml->sc, m->runs, (size_t)cap * sizeof *r,
		    "%s:%ld: the names of the triangles", ml->path,
		    o->line)) == NULL)
			return mesh_failed(ml);
		m->runs = r;
		m->capruns = cap;
	}
	if ((at = keep_name(ml->sc, ml->path, o->name, o->line)) < 0)
		return mesh_failed(ml);
	m->runs[m->nruns].k = o->ntris;
	m->runs[m->nruns++].name = at;
	return 0;
}

/*
 * A triangle of the mesh (obj_tri_fn): checked as a scene's triangle
 * line is, by the kernel on a probe ray (a degenerate one is refused),
 * and kept as an item of its vertices; named [PREFIX.][NAME]#K when a
 * report shows it, K its number in the mesh, NAME the o/g name it is
 * under (a new run of m->runs where that changes): so every triangle of
 * a mesh has a name of its own.
 */
static int
mesh_tri(void *arg, const struct obj *o, const long *vi, char *err,
    size_t n)
{
	static const rc_ray probe = { { 0, 0, 0 }, { 0, 0, 1 }, 3, 0, INFINITY };
	struct meshload *ml = arg;
	struct scene *sc = ml->sc;
	struct mesh *m = ml->m;
	rc_geom g;
	rc_result res;
	int id;

	assert(vi[0] >= 0 && vi[0] < o->nv && vi[1] >= 0 && vi[1] < o->nv &&
	    vi[2] >= 0 && vi[2] < o->nv);
	memset(&g, 0, sizeof g);
	memcpy(g.tri.A, o->v[vi[0]], sizeof g.tri.A);
	memcpy(g.tri.B, o->v[vi[1]], sizeof g.tri.B);
	memcpy(g.tri.C, o->v[vi[2]], sizeof g.tri.C);
	if (prims[RC_PRIM_TRIANGLE]->kernel(&probe, &g, RC_NEED_HIT,
	    RC_METHOD_STABLE, &res) == RC_EDEGENERATE)
		return cli_fail(err, n, "f: vertices %ld, %ld, %ld: %s",
		    vi[0] + 1, vi[1] + 1, vi[2] + 1, prims[RC_PRIM_TRIANGLE]->degenerate);
	if ((id = count_prim(sc, ml->path, o->line)) < 0)
		return mesh_failed(ml);
	/* a vertex number is 32 bits (struct item), ITEM_PRIM excluded */
	if (o->nv > (long)(ITEM_PRIM - 1) - ml->vbase)
		return cli_fail(err, n, "more than %lu vertices in the scene's "
		    "meshes", (unsigned long)(ITEM_PRIM - 1));
	if (push_item(sc, (uint32_t)(ml->vbase + vi[0]),
	    (uint32_t)(ml->vbase + vi[1]), (uint32_t)(ml->vbase + vi[2]), id,
	    ml->path, o->line) != 0)
		return mesh_failed(ml);
	if ((m->nruns == 0 || strcmp(o->name, sc->names +
	    m->runs[m->nruns - 1].name) != 0) && new_run(ml, o) != 0)
		return -1;
	if (m->line == 0)
		return keep_f_line(ml, o, err, n);
	return 0;
}

/*
 * The most vertices a mesh may have: three a primitive, so that a
 * triangle soup (no vertex shared) of up to RAYCALC_MAX_PRIMS triangles
 * is read, at 24 bytes a vertex against 20 a triangle and its share of
 * the hierarchy.
 */
static long
max_vertices(const struct scene *sc)
{
	long m = sc->max;

	return m <= LONG_MAX / 3 ? 3 * m : LONG_MAX;
}

/*
 * A mesh's checks before its file is read (the method, the ray's and
 * the scene's dimension), then its file opened: the descriptor, or -1.
 * at is ":LINE" of the scene's mesh line, or "" for an OBJ scene.
 */
static int
mesh_open(struct scene *sc, const char *path, const char *typed,
    const char *at, const struct input *base, int method)
{
	char list[128];
	int fd;

	if (!method_ok(RC_PRIM_TRIANGLE, method)) {
		list_methods(list, sizeof list, RC_PRIM_TRIANGLE);
		return sc_fail(sc, "%s%s: --method=%s: unknown method for "
		    "triangle, which a mesh is made of (%s)", sc->file, at,
		    rc_method_name(method), list);
	}
	if (base->pv[0].word && base->pv[0].dim != 3)
		return sc_fail(sc, "%s%s: a mesh is 3D, but %.80s has %d "
		    "components", sc->file, at, base->pv[0].word,
		    base->pv[0].dim);
	if (sc->dim && sc->dim != 3)
		return sc_fail(sc, "%s%s: a 3D mesh in a %dD scene (every "
		    "primitive has the dimension of the first)", sc->file, at,
		    sc->dim);
	sc->dim = 3;
	if ((fd = sc->io.open(sc->io.arg, path)) >= 0)
		return fd;
	if (typed && strcmp(typed, path) != 0)
		return sc_fail(sc, "%s%s: file=%.80s: %s: %s", sc->file, at,
		    typed, path, strerror(errno));
	if (typed)
		return sc_fail(sc, "%s%s: file=%s: %s", sc->file, at, path,
		    strerror(errno));
	return sc_fail(sc, "%s: %s", path, strerror(errno));
}

/* The scene's next mesh, from the OBJ file path, before its file is
   read; NULL when out of memory. */
static struct mesh *
mesh_add(struct scene *sc, const char *path, const char *prefix,
    long scene_line)
{
	struct mesh *m;

	if ((m = sc_grow(sc, sc->meshes, (size_t)(sc->nmeshes + 1) *
	    sizeof *sc->meshes, "%s: the list of meshes", path)) == NULL)
		return NULL;
	sc->meshes = m;
	m = &sc->meshes[sc->nmeshes++];
	memset(m, 0, sizeof *m);
	m->prefix = -1;
	if ((m->file = sc_grow(sc, NULL, strlen(path) + 1, "%s: its name",
	    path)) == NULL)
		return NULL;
	strcpy(m->file, path);
	m->line = scene_line;
	m->first = sc->n;
	m->psofar = sc->np;
	if (prefix && (m->prefix = keep_name(sc, sc->file, prefix,
	    scene_line)) < 0)
		return NULL;
	return m;
}

/* The OBJ file's lines from fd into o (and the scene's triangles,
   mesh_tri): 0, or -1. */
static int
read_obj(struct meshload *ml, struct obj *o, int fd, size_t max)
{
	struct scene *sc = ml->sc;
	struct line_reader rd;
	const char *path = ml->path;
	char err[512], *line;
	size_t len;
	long lineno = 0;
	int st, r = 0;

	if (reader_open(&rd, fd, max) != 0)
		return sc_fail(sc, "%s: out of memory for the line buffer", path);
	while (r == 0 && (st = reader_next(&rd, &line, &len)) != 0) {
		lineno++;
		if (st < 0)
			r = sc_fail(sc, "%s:%ld: line longer than %zu bytes "
			    "(RAYCALC_MAX_LINE sets the limit)", path, lineno,
			    max);
		else if (memchr(line, '\0', len))
			r = sc_fail(sc, "%s:%ld: a NUL byte (not a text file?)",
			    path, lineno);
		else if (obj_line(o, line, len, lineno, err, sizeof err) != 0)
			r = ml->failed ? -1 : sc_fail(sc, "%s:%ld: %s", path,
			    o->line, err);
	}
	if (r == 0 && rd.err)
		r = sc_fail(sc, "%s: %s", path, strerror(rd.err));
	if (r == 0 && obj_end(o, err, sizeof err) != 0)
		r = ml->failed ? -1 : sc_fail(sc, "%s:%ld: %s", path, o->line,
		    err);
	reader_close(&rd);
	return r;
}

/* What the mesh read into o leaves the scene: its counts, its
   vertices (stored once: the triangles' items point into them), room
   for its triangles' names. */
static int
mesh_store(struct scene *sc, struct mesh *m, struct obj *o,
    const char *prefix, size_t max, const char *path)
{
	double (*v)[3];
	char *nb;
	size_t len;

	m->vertices = o->nv;
	m->faces = o->nfaces;
	m->triangles = o->ntris;
	memcpy(m->ignored, o->ignored, sizeof m->ignored);
	if (sc->v == NULL) {
		sc->v = o->v;
		o->v = NULL;
	} else if (o->nv > 0) {
		if ((v = sc_grow(sc, sc->v, (size_t)(sc->nv + o->nv) *
		    sizeof *sc->v, "%s: the vertices of %d meshes", path,
		    sc->nmeshes)) == NULL)
			return -1;
		sc->v = v;
		memcpy(sc->v + sc->nv, o->v, (size_t)o->nv * sizeof *sc->v);
	}
	sc->nv += o->nv;
	/* a name: [PREFIX.][NAME]#K, NAME as long as a statement */
	len = (prefix ? strlen(prefix) : 0) + 2 * max + 32;
	if (len > sc->capnamebuf) {
		if ((nb = sc_grow(sc, sc->namebuf, len, "%s: the names of the "
		    "triangles", path)) == NULL)
			return -1;
		sc->namebuf = nb;
		sc->capnamebuf = len;
	}
	return 0;
}

/*
 * Read the OBJ file path into triangles of the scene: 0, or -1.
 * scene_line is the scene's mesh line (0 when the OBJ is the scene),
 * where the messages about the mesh as a whole point; typed its file=
 * as typed (NULL for an OBJ scene), prefix its name= (or NULL).  base
 * holds the command line's ray words, whose dimension must be 3.
 */
static int
load_mesh(struct scene *sc, const char *path, const char *typed,
    const char *prefix, long scene_line, const struct input *base,
    int method)
{
	struct meshload ml;
	struct obj o;
	char at[64];
	size_t max = sc_line_max(sc);
	int fd, st;

	assert(sc != NULL && path != NULL && base != NULL);
	assert(scene_line > 0 || (typed == NULL && prefix == NULL));
	at[0] = '\0';
	if (scene_line)
		snprintf(at, sizeof at, ":%ld", scene_line);
	if ((fd = mesh_open(sc, path, typed, at, base, method)) < 0)
		return -1;
	ml.sc = sc;
	ml.path = path;
	ml.vbase = sc->nv;
	ml.failed = 0;
	if ((ml.m = mesh_add(sc, path, prefix, scene_line)) == NULL) {
		close(fd);
		return -1;
	}
	if (obj_init(&o, max_vertices(sc), max, mesh_tri, &ml) != 0) {
		close(fd);
		return sc_fail(sc, "%s: out of memory for the line buffer",
		    path);
	}
	st = read_obj(&ml, &o, fd, max);
	close(fd);
	if (st == 0)
		st = mesh_store(sc, ml.m, &o, prefix, max, path);
	obj_free(&o);
	return st;
}

/*
 * A scene's line "mesh file=PATH [name=WORD]": the OBJ file PATH, which
 * when relative is relative to the scene file's directory (to the
 * working directory for a scene on standard input).  0, or -1.
 */
static int
mesh_line(struct scene *sc, char **w, int n, long lineno,
    const struct input *base, int method)
{
	const char *file = NULL, *name = NULL, *slash;
	char err[512], *path;
	size_t dir;
	int k, st;

	for (k = 1; k < n; k++) {
		if (strncmp(w[k], "name=", 5) == 0) {
			if (name_word(w[k], &name, err, sizeof err) != 0)
				return sc_fail(sc, "%s:%ld: %s", sc->file,
				    lineno, err);
		} else if (strncmp(w[k], "file=", 5) == 0) {
			if (file)
				return sc_fail(sc, "%s:%ld: %.80s: file given "
				    "twice", sc->file, lineno, w[k]);
			if (w[k][5] == '\0')
				return sc_fail(sc, "%s:%ld: file=: the path is "
				    "empty", sc->file, lineno);
			file = w[k] + 5;
		} else if (ray_word_is(w[k]))
			return sc_fail(sc, "%s:%ld: %.80s: the ray is given on "
			    "the command line, not in the scene", sc->file,
			    lineno, w[k]);
		else
			return sc_fail(sc, "%s:%ld: %.80s: unknown word for mesh "
			    "(file, name)", sc->file, lineno, w[k]);
	}
	if (file == NULL)
		return sc_fail(sc, "%s:%ld: mesh: missing file=PATH", sc->file,
		    lineno);
	slash = strrchr(sc->file, '/');
	dir = file[0] == '/' || sc->file == stdin_name || slash == NULL ? 0 :
	    (size_t)(slash - sc->file) + 1;
	if ((path = sc_grow(sc, NULL, dir + strlen(file) + 1, "%s:%ld: the "
	    "mesh's path", sc->file, lineno)) == NULL)
		return -1;
	memcpy(path, sc->file, dir);
	strcpy(path + dir, file);
	st = load_mesh(sc, path, file, name, lineno, base, method);
	free(path);
	return st;
}

/* One line of the scene (not blank), checked, into a new primitive:
   0, or -1. */
static int
load_line(struct scene *sc, char **w, int n, long lineno,
    const struct input *base, int method)
{
	static const rc_ray probe = { { 0, 0, 0 }, { 0, 0, 1 }, 3, 0, INFINITY };
	struct exercise ex;
	struct input in;
	struct sprim *sp;
	rc_result res;
	const char *name = NULL;
	char err[512], list[128];
	long at = -1;
	int k, prim;

	if (strcmp(w[0], "mesh") == 0)
		return mesh_line(sc, w, n, lineno, base, method);
	if ((prim = prim_find(w[0], 1, err, sizeof err)) < 0)
		return sc_fail(sc, "%s:%ld: %s", sc->file, lineno, err);
	if (!method_ok(prim, method)) {
		list_methods(list, sizeof list, prim);
		return sc_fail(sc, "%s:%ld: --method=%s: unknown method for %s "
		    "(%s)", sc->file, lineno, rc_method_name(method),
		    prims[prim]->name, list);
	}
	in = *base;
	for (k = 1; k < n; k++) {
		if (strncmp(w[k], "name=", 5) == 0) {
			if (name_word(w[k], &name, err, sizeof err) != 0)
				return sc_fail(sc, "%s:%ld: %s", sc->file,
				    lineno, err);
			continue;
		}
		if (ray_word_is(w[k]))
			return sc_fail(sc, "%s:%ld: %.80s: the ray is given on "
			    "the command line, not in the scene", sc->file,
			    lineno, w[k]);
		if (parse_arg(prim, w + k, n - k, &in, 1, err, sizeof err) != 0)
			return sc_fail(sc, "%s:%ld: %s", sc->file, lineno, err);
	}
	stand_in_ray(prim, &in, sc->dim);
	if (exercise_build(prim, &in, &ex, err, sizeof err) != 0)
		return sc_fail(sc, "%s:%ld: %s", sc->file, lineno, err);
	if (sc->dim && ex.dim != sc->dim)
		return sc_fail(sc, "%s:%ld: a %dD %s in a %dD scene (every "
		    "primitive has the dimension of the first)", sc->file,
		    lineno, ex.dim, prims[prim]->name, sc->dim);
	sc->dim = ex.dim;
	/* the kernel's own checks, once, on a probe ray (a degenerate
	   triangle is refused here, not at every ray) */
	if (prims[prim]->degenerate && prims[prim]->kernel(&probe, &ex.g,
	    RC_NEED_HIT, RC_METHOD_STABLE, &res) == RC_EDEGENERATE)
		return sc_fail(sc, "%s:%ld: %.80s: %s", sc->file, lineno,
		    in.pv[param_index(prim, prims[prim]->degenerate_param)].word,
		    prims[prim]->degenerate);
	if ((sp = new_prim(sc, lineno)) == NULL)
		return -1;
	memset(sp, 0, sizeof *sp);
	sp->prim = prim;
	sp->line = lineno;
	sp->name = -1;
	if (name && (at = keep_name(sc, sc->file, name, lineno)) < 0)
		return -1;
	sp->name = at;
	sp->g = ex.g;
	sp->bounded = prim_bounds(sp, ex.dim, sp->lo, sp->hi, 1);
	return place_prim(sc, sc->np - 1, sc->n - 1, lineno);
}

/*
 * Read and check every line of the scene from fd: 0, or -1.  base holds
 * the command line's o and d at layer 0 (either may be missing in batch
 * mode); each line's words go on top at layer 1.
 */
static int
load_scene(struct scene *sc, int fd, const struct input *base, int method)
{
	struct line_reader rd;
	char err[512], *w[MAX_WORDS];
	long lineno = 0;
	int n, r = 0;

	if (reader_open(&rd, fd, sc_line_max(sc)) != 0)
		return sc_fail(sc, "%s: out of memory for the line buffer",
		    sc->file);
	while (r == 0 && batch_next(&rd, &lineno, w, &n, err, sizeof err)) {
		if (n < 0)
			r = sc_fail(sc, "%s:%ld: %s", sc->file, lineno, err);
		else
			r = load_line(sc, w, n, lineno, base, method);
	}
	if (r == 0 && rd.err)
		r = sc_fail(sc, "%s: %s", sc->file, strerror(rd.err));
	reader_close(&rd);
	return r;
}

/* ------------------------------------------------------------------ */
/* The hierarchy */

/* min and max of box coordinates, never NaN (fmin and fmax are calls
   at -O2, which tripled the binning's time) */
#define MIN(x, y) ((x) < (y) ? (x) : (y))
#define MAX(x, y) ((x) > (y) ? (x) : (y))

/*
 * The padded box of a mesh's triangle from its vertices, lo then hi in
 * b: the box prim_bounds gives its struct sprim (prim_get), bit for bit.
 * MIN and MAX differ from bounds_triangle's fmin and fmax only in the
 * sign of a zero, which the padding makes -2^-1000 and 2^-1000 either
 * way.  Recomputed where it is needed rather than kept: 48 bytes a
 * triangle more than the 48 the issue allows in all.
 */
static void
tri_box(const struct scene *sc, const struct item *it, double *b)
{
	const double *A = sc->v[it->v[0]], *B = sc->v[it->v[1]];
	const double *C = sc->v[it->v[2]];
	double lo, hi;
	int j;

	for (j = 0; j < 3; j++) {
		lo = MIN(A[j], MIN(B[j], C[j]));
		hi = MAX(A[j], MAX(B[j], C[j]));
		b[j] = lo - pad(lo);
		b[3 + j] = hi + pad(hi);
	}
}

/*
 * The tree is built over sc->items, which the splits reorder in place
 * (into leaf order), and the items' padded boxes: dbox, an array
 * reordered with them, when some item is a scene line's primitive
 * (reading each through the scene's large struct sprims missed the
 * cache at every level: the binned SAH took 2.5 s of 3 for 10^6
 * spheres when it did), else, for meshes alone, each triangle's box
 * recomputed from its vertices (tri_box), so that building costs no
 * memory beyond the items.  A centroid is lo/2 + hi/2 of the box.
 */
struct bstate {
	struct scene *sc;
	double (*dbox)[6];	/* or NULL */
};

static void
item_box(const struct bstate *bs, int k, double *b)
{
	if (bs->dbox)
		memcpy(b, bs->dbox[k], sizeof bs->dbox[k]);
	else
		tri_box(bs->sc, &bs->sc->items[k], b);
}

/* The centroid of item k on axis (that coordinate only). */
static double
centroid(const struct bstate *bs, int k, int axis)
{
	double (*v)[3] = bs->sc->v;
	const struct item *it;
	double lo, hi, x, y, z;

	if (bs->dbox)
		return bs->dbox[k][axis] / 2 + bs->dbox[k][3 + axis] / 2;
	it = &bs->sc->items[k];
	x = v[it->v[0]][axis];
	y = v[it->v[1]][axis];
	z = v[it->v[2]][axis];
	lo = MIN(x, MIN(y, z));
	hi = MAX(x, MAX(y, z));
	return (lo - pad(lo)) / 2 + (hi + pad(hi)) / 2;
}

static void
box_of(const struct bstate *bs, int first, int count, double *lo,
    double *hi)
{
	double b[6];
	int i, j;

	for (j = 0; j < 3; j++) {
		lo[j] = INFINITY;
		hi[j] = -INFINITY;
	}
	for (i = first; i < first + count; i++) {
		item_box(bs, i, b);
		for (j = 0; j < 3; j++) {
			lo[j] = MIN(lo[j], b[j]);
			hi[j] = MAX(hi[j], b[3 + j]);
		}
	}
}

static void
swap_items(const struct bstate *bs, int i, int j)
{
	struct item t = bs->sc->items[i];
	double b[6];

	bs->sc->items[i] = bs->sc->items[j];
	bs->sc->items[j] = t;
	if (bs->dbox) {
		memcpy(b, bs->dbox[i], sizeof b);
		memcpy(bs->dbox[i], bs->dbox[j], sizeof b);
		memcpy(bs->dbox[j], b, sizeof b);
	}
}

/* Reorder items [lo..hi) so that the k-th has the k-th centroid on
   axis. */
static void
select_kth(const struct bstate *bs, int lo, int hi, int k, int axis)
{
	int i, j;
	double piv;

	hi--;
	while (lo < hi) {
		/* median of three as the pivot value */
		double x = centroid(bs, lo, axis);
		double y = centroid(bs, (lo + hi) / 2, axis);
		double z = centroid(bs, hi, axis);

		piv = x < y ? (y < z ? y : (x < z ? z : x)) :
		    (x < z ? x : (y < z ? z : y));
		i = lo;
		j = hi;
		while (i <= j) {
			while (centroid(bs, i, axis) < piv)
				i++;
			while (centroid(bs, j, axis) > piv)
				j--;
			if (i <= j)
				swap_items(bs, i++, j--);
		}
		if (k <= j)
			hi = j;
		else if (k >= i)
			lo = i;
		else
			return;
	}
}

/* Half the surface area of the box [lo, hi] (the SAH's weight). */
static double
half_area(const double *lo, const double *hi)
{
	double x = hi[0] - lo[0], y = hi[1] - lo[1], z = hi[2] - lo[2];

	return x * y + y * z + z * x;
}

/* The bin of centroid coordinate c, for sah_split's counting and its
   partition alike (the same expression, so the two agree). */
static int
bin_of(double c, double lo, double scale)
{
	int b = (int)((c - lo) * scale);

	return b < 0 ? 0 : b >= SAH_BINS ? SAH_BINS - 1 : b;
}

/*
 * The binned SAH split of items [first .. first+count), the centroids
 * within [clo, chi]: on the axis of their widest extent (the three axes
 * cost three times the build for a few percent of a ray's time), the
 * primitives are counted into SAH_BINS bins of equal width with the box
 * of each bin, and the split between bins s-1 and s minimizing
 * area(left)*n(left) + area(right)*n(right) is taken (the expected cost
 * of a ray's visit up to a constant; Wald 2007).  The items are
 * partitioned there; the first index of the right side is returned, or
 * -1 when no split leaves both sides non-empty (the centroids in one
 * bin).
 */
static int
sah_split(const struct bstate *bs, int first, int count, const double *clo,
    const double *chi)
{
	double blo[SAH_BINS][3], bhi[SAH_BINS][3], rlo[3], rhi[3], llo[3];
	double lhi[3], rcost[SAH_BINS], best = INFINITY, scale, bx[6];
	int cnt[SAH_BINS], axis = 0, split = -1, i, j, b, s, nl, nr;

	for (j = 1; j < 3; j++)
		if (chi[j] - clo[j] > chi[axis] - clo[axis])
			axis = j;
	if (!(chi[axis] > clo[axis]))
		return -1;
	scale = SAH_BINS / (chi[axis] - clo[axis]);
	for (b = 0; b < SAH_BINS; b++) {
		cnt[b] = 0;
		for (j = 0; j < 3; j++) {
			blo[b][j] = INFINITY;
			bhi[b][j] = -INFINITY;
		}
	}
	for (i = first; i < first + count; i++) {
		item_box(bs, i, bx);
		b = bin_of(bx[axis] / 2 + bx[3 + axis] / 2, clo[axis], scale);
		cnt[b]++;
		for (j = 0; j < 3; j++) {
			blo[b][j] = MIN(blo[b][j], bx[j]);
			bhi[b][j] = MAX(bhi[b][j], bx[3 + j]);
		}
	}
	/* right to left: the cost of bins s.. as the right side */
	for (j = 0; j < 3; j++) {
		rlo[j] = llo[j] = INFINITY;
		rhi[j] = lhi[j] = -INFINITY;
	}
	for (s = SAH_BINS - 1, nr = 0; s > 0; s--) {
		nr += cnt[s];
		for (j = 0; j < 3; j++) {
			rlo[j] = MIN(rlo[j], blo[s][j]);
			rhi[j] = MAX(rhi[j], bhi[s][j]);
		}
		rcost[s] = nr ? half_area(rlo, rhi) * nr : INFINITY;
	}
	for (s = 1, nl = 0; s < SAH_BINS; s++) {
		double c;

		nl += cnt[s - 1];
		for (j = 0; j < 3; j++) {
			llo[j] = MIN(llo[j], blo[s - 1][j]);
			lhi[j] = MAX(lhi[j], bhi[s - 1][j]);
		}
		if (nl == 0 || nl == count)
			continue;
		/* a NaN or infinite area (boxes near the end of the double
		   range) is never taken: the median is */
		c = half_area(llo, lhi) * nl + rcost[s];
		if (c < best) {
			best = c;
			split = s;
		}
	}
	if (split < 0)
		return -1;
	/* partition: bins < split to the left */
	i = first;
	j = first + count - 1;
	while (i <= j)
		if (bin_of(centroid(bs, i, axis), clo[axis], scale) < split)
			i++;
		else
			swap_items(bs, i, j--);
	assert(i > first && i < first + count);
	return i;
}

/*
 * The float nearest below and above x: a node's box rounded outward, so
 * that it holds the double box it stands for.  (float)x is one of the
 * two floats around x (C11 6.3.1.5, x within the float range, as the
 * tests before it make sure), compared exactly once widened back to a
 * double; when it lies on the wrong side of x the other one, its
 * neighbour, is taken.  Beyond the float range the box reaches the
 * largest float or infinity: a larger box, still correct (ray_box
 * meets an infinite coordinate only as a near -inf or a far +inf, which
 * it takes as no bound).
 */
static float
float_down(double x)
{
	float f;

	if (x > FLT_MAX)
		return FLT_MAX;
	if (x < -FLT_MAX)
		return -INFINITY;
	f = (float)x;
	return (double)f > x ? nextafterf(f, -INFINITY) : f;
}

static float
float_up(double x)
{
	float f;

	if (x < -FLT_MAX)
		return -FLT_MAX;
	if (x > FLT_MAX)
		return INFINITY;
	f = (float)x;
	return (double)f < x ? nextafterf(f, INFINITY) : f;
}

static void
to_float_box(float *flo, float *fhi, const double *lo, const double *hi)
{
	int j;

	for (j = 0; j < 3; j++) {
		flo[j] = float_down(lo[j]);
		fhi[j] = float_up(hi[j]);
	}
}

/* Node k's box: in floats, rounded outward, or kept in double. */
static void
set_box(struct scene *sc, int k, const double *lo, const double *hi)
{
	to_float_box(sc->nodes[k].lo, sc->nodes[k].hi, lo, hi);
	if (sc->nbox) {
		memcpy(sc->nbox[k], lo, 3 * sizeof *lo);
		memcpy(sc->nbox[k] + 3, hi, 3 * sizeof *hi);
	}
}

/*
 * Do the items' boxes fit floats: every coordinate within the float
 * range and, but for a zero's padding (+-2^-1000, prim_bounds), not
 * below its normal numbers?  Where they do, a float box is the double
 * box widened by a float's rounding, 2^-24 of it, and a ray enters the
 * nodes in the same order as their double boxes but where two entries
 * agree to that (not once in the 3.8 million answers of the benchmark's
 * scenes, nearest, --any and --all).  Where they do not (a scene near
 * 1e+-300), a float box can be infinite or swallow the scene, and the
 * nodes keep their double boxes (nbox), so that --any's first hit and
 * the counts of tested primitives are still those of the double tree.
 */
static int
float_fits(const struct bstate *bs)
{
	double b[6], c;
	int i, j;

	for (i = 0; i < bs->sc->nb; i++) {
		item_box(bs, i, b);
		for (j = 0; j < 6; j++) {
			c = fabs(b[j]);
			if (!(c <= FLT_MAX) || (c < FLT_MIN && c != 0x1p-1000))
				return 0;
		}
	}
	return 1;
}

/*
 * Node k (allocated by the caller) over items [first .. first+count):
 * its box, in double, into lo and hi, so that the parent's box is the
 * union of its children's exact boxes and the tree is the one the
 * double boxes give (the float box of a node only culls).
 */
static void
build(const struct bstate *bs, int k, int first, int count, int depth,
    double *lo, double *hi)
{
	struct scene *sc = bs->sc;
	struct node *nd;
	double clo[3], chi[3], llo[3], lhi[3], rlo[3], rhi[3], bx[6];
	int i, j, axis, mid, c;

	nd = &sc->nodes[k];
	nd->first = first;
	nd->count = count;
	if (count <= LEAF_SIZE) {
		box_of(bs, first, count, lo, hi);
		set_box(sc, k, lo, hi);
		return;
	}
	for (j = 0; j < 3; j++) {
		clo[j] = INFINITY;
		chi[j] = -INFINITY;
	}
	for (i = first; i < first + count; i++) {
		item_box(bs, i, bx);
		for (j = 0; j < 3; j++) {
			double x = bx[j] / 2 + bx[3 + j] / 2;

			clo[j] = MIN(clo[j], x);
			chi[j] = MAX(chi[j], x);
		}
	}
	mid = depth < DEPTH_MAX ? sah_split(bs, first, count, clo, chi) : -1;
	if (mid < 0) {
		/* the median of the widest axis: depth log2(count) at most */
		axis = 0;
		for (j = 1; j < 3; j++)
			if (chi[j] - clo[j] > chi[axis] - clo[axis])
				axis = j;
		mid = first + count / 2;
		select_kth(bs, first, first + count, mid, axis);
	}
	/* the two children side by side (sc->nodes may not move: it was
	   sized for all 2n - 1 nodes) */
	c = sc->nnodes;
	sc->nnodes += 2;
	build(bs, c, first, mid - first, depth + 1, llo, lhi);
	build(bs, c + 1, mid, first + count - mid, depth + 1, rlo, rhi);
	/* an inner box is the union of its children's */
	nd = &sc->nodes[k];
	nd->count = 0;
	nd->first = c;
	for (j = 0; j < 3; j++) {
		lo[j] = MIN(llo[j], rlo[j]);
		hi[j] = MAX(lhi[j], rhi[j]);
	}
	set_box(sc, k, lo, hi);
}

/*
 * The hierarchy over sc->items.  The nodes are allocated for the most
 * a tree of nb leaves may have, 2 nb - 1 (the pages never used cost
 * nothing), with node 0 at an odd place of a 64-byte aligned block so
 * that each pair of children (1 and 2, 3 and 4, ...) is one cache line.
 * A scene line's primitive among the items gets each item a float box
 * in leaf order (fbox), which a leaf tests before the exact box, when
 * the boxes fit floats.  0, or -1 when out of memory.
 */
static int
build_bvh(struct scene *sc)
{
	static const char what[] = "%s: the hierarchy of %d primitives";
	struct bstate bs;
	double lo[3], hi[3];
	size_t size;
	int i, any = 0, fits;

	bs.sc = sc;
	bs.dbox = NULL;
	for (i = 0; i < sc->nb && !any; i++)
		any = sc->items[i].v[0] == ITEM_PRIM;
	if (any) {
		if ((bs.dbox = sc_grow(sc, NULL, (size_t)sc->nb *
		    sizeof *bs.dbox, what, sc->file, sc->n)) == NULL)
			return -1;
		for (i = 0; i < sc->nb; i++) {
			const struct item *it = &sc->items[i];
			const struct sprim *sp = &sc->p[it->v[1]];

			if (it->v[0] != ITEM_PRIM)
				tri_box(sc, it, bs.dbox[i]);
			else {
				memcpy(bs.dbox[i], sp->lo, sizeof sp->lo);
				memcpy(bs.dbox[i] + 3, sp->hi, sizeof sp->hi);
			}
		}
	}
	/* 2 nb + 1 nodes, and one before node 0, a multiple of 64 bytes */
	size = ((size_t)(2 * sc->nb + 2) * sizeof *sc->nodes + 63) / 64 * 64;
	if ((sc->nodemem = aligned_alloc(64, size)) == NULL) {
		free(bs.dbox);
		return sc_fail(sc, "%s: the hierarchy of %d primitives: out of "
		    "memory", sc->file, sc->n);
	}
	sc->nodes = sc->nodemem + 1;
	sc->nnodes = 1;
	fits = float_fits(&bs);
	if (!fits && (sc->nbox = sc_grow(sc, NULL, (size_t)(2 * sc->nb + 1) *
	    sizeof *sc->nbox, what, sc->file, sc->n)) == NULL) {
		free(bs.dbox);
		return -1;
	}
	if (sc->nb > 0)
		build(&bs, 0, 0, sc->nb, 0, lo, hi);
	if (any && fits) {
		if ((sc->fbox = sc_grow(sc, NULL, (size_t)sc->nb *
		    sizeof *sc->fbox, what, sc->file, sc->n)) == NULL) {
			free(bs.dbox);
			return -1;
		}
		for (i = 0; i < sc->nb; i++)
			to_float_box(sc->fbox[i], sc->fbox[i] + 3, bs.dbox[i],
			    bs.dbox[i] + 3);
	}
	free(bs.dbox);
	return 0;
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

/*
 * The traversal's slab test, as ray_box_eps with eps = 4 DBL_EPSILON but
 * with the ray's reciprocal direction inv (1/d_i, computed once per
 * ray; 0 where d_i = 0, which compares the origin instead): no division
 * per box.  Each slab value fl(fl(m - o_i) inv_i), inv_i itself rounded,
 * is within (1 + u)^3 - 1 < 3.01u of (m - o_i)/d_i (u = DBL_EPSILON/2),
 * well inside the 8u widening; an underflow to 0 or a subnormal there is
 * covered as in ray_box_eps, the value being compared only after the
 * widening (|t| eps) and against t0 and t1 that bound the ray's own
 * interval.  The ends of a slab are ordered by inv's sign.
 */
/* The ray's reciprocal direction for ray_box, computed once per ray. */
struct rinv {
	double inv[3];	/* 1/d_i, 0 where d_i = 0 or beyond the dimension */
	int nr[3], fr[3];	/* the near and far end of slab i: lo[nr[i]]
			   and lo[fr[i]] of a box whose hi follows lo */
	int plain;	/* 3D without a zero d_i: ray_box's straight line */
};

static void
ray_inv(const rc_ray *r, struct rinv *x)
{
	int i;

	x->plain = r->dim == 3;
	for (i = 0; i < 3; i++) {
		x->inv[i] = i < r->dim && r->d[i] != 0 ? 1 / r->d[i] : 0;
		x->plain &= x->inv[i] != 0;
		x->nr[i] = i + 3 * (x->inv[i] < 0);
		x->fr[i] = i + 3 * (x->inv[i] >= 0);
	}
}

static int
ray_box(const rc_ray *r, const struct rinv *x, const double *lo,
    const double *hi, double t0, double t1, double *entry)
{
	const double eps = 4 * DBL_EPSILON;
	double tn, tf;
	int i;

	/*
	 * The common case, 3D with no zero d_i and the box's hi right after
	 * its lo (a node's, a primitive's): each slab's near and far end
	 * chosen by the ray's signs, the three slabs met with min and max,
	 * one test at the end.  No branch on the data: which slab ends the
	 * interval first is a coin flip to a branch predictor, and this
	 * test is most of a scene query's time.
	 */
	if (x->plain && hi == lo + 3) {
		const double *o = r->o, *v = x->inv;
		double n0 = (lo[x->nr[0]] - o[0]) * v[0];
		double n1 = (lo[x->nr[1]] - o[1]) * v[1];
		double n2 = (lo[x->nr[2]] - o[2]) * v[2];
		double f0 = (lo[x->fr[0]] - o[0]) * v[0];
		double f1 = (lo[x->fr[1]] - o[1]) * v[1];
		double f2 = (lo[x->fr[2]] - o[2]) * v[2];

		n0 -= fabs(n0) * eps;
		n1 -= fabs(n1) * eps;
		n2 -= fabs(n2) * eps;
		f0 += fabs(f0) * eps;
		f1 += fabs(f1) * eps;
		f2 += fabs(f2) * eps;
		n0 = n0 > n1 ? n0 : n1;
		n2 = n2 > t0 ? n2 : t0;
		t0 = n0 > n2 ? n0 : n2;
		f0 = f0 < f1 ? f0 : f1;
		f2 = f2 < t1 ? f2 : t1;
		t1 = f0 < f2 ? f0 : f2;
		*entry = t0;
		return t0 <= t1;
	}
	for (i = 0; i < r->dim; i++) {
		if (r->d[i] == 0) {
			if (r->o[i] < lo[i] || r->o[i] > hi[i])
				return 0;
			continue;
		}
		tn = (lo[i] - r->o[i]) * x->inv[i];
		tf = (hi[i] - r->o[i]) * x->inv[i];
		if (x->inv[i] < 0) {
			double y = tn;

			tn = tf;
			tf = y;
		}
		tn -= fabs(tn) * eps;
		tf += fabs(tf) * eps;
		t0 = tn > t0 ? tn : t0;
		t1 = tf < t1 ? tf : t1;
		if (t0 > t1)
			return 0;
	}
	*entry = t0;
	return 1;
}

/*
 * ray_box on a float box (a node's, or fbox's): the same test on its
 * corners widened to doubles, exactly; a box rounded outward holds the
 * double box it stands for, and ray_box is monotone in the box (each
 * slab end goes through rounded subtractions, products and widenings,
 * all nondecreasing), so the float box passes whenever the double box
 * would.  (Short of a product that overflows to infinity in the double
 * box's slab and not in the larger float box's, which ray_box drops as
 * no bound: then every t in the box is beyond DBL_MAX, where no kernel
 * reports a hit, so that a tested count may change, never an answer.)
 */
static int
ray_boxf(const rc_ray *r, const struct rinv *x, const float *lo,
    const float *hi, double t0, double t1, double *entry)
{
	double b[6];
	int j;

	for (j = 0; j < 3; j++) {
		b[j] = lo[j];
		b[3 + j] = hi[j];
	}
	return ray_box(r, x, b, b + 3, t0, t1, entry);
}

/* ------------------------------------------------------------------ */
/* Queries */

static int
run_kernel(const struct sprim *sp, const rc_ray *ray, unsigned need,
    int method, rc_result *res)
{
	return prims[sp->prim]->kernel(ray, &sp->g, need, method, res);
}

struct ctx {
	const struct scene *sc;
	const rc_ray *ray;
	struct rinv inv;	/* the ray's reciprocal direction (ray_box) */
	int method;
	enum query q;
	unsigned need;
	struct answer *an;
	char *err;		/* a kernel's failure (failed set), and the */
	size_t nerr;		/* room for it */
	int failed;
};

/* Test primitive id, kind prim, geometry g, items[k] (-1: unbounded);
   returns 1 when --any may stop, or when the kernel failed (cx->failed,
   the message in cx->err: every query stops there). */
static int
test_prim(struct ctx *cx, int id, int k, int prim, const rc_geom *g)
{
	struct answer *an = cx->an;
	struct who w;
	rc_result res;
	double t;
	int j, st;

	an->tested++;
	st = prims[prim]->kernel(cx->ray, g, cx->need, cx->method, &res);
	if (st != RC_OK) {
		who_of(cx->sc, id, &w);
		cli_fail(cx->err, cx->nerr, "%s:%ld: %s: %s", cx->sc->file,
		    w.line, prims[prim]->name, rc_strerror(st));
		cx->failed = 1;
		return 1;
	}
	/* 1 + the number of intersections (--all) */
	if (an->was_tested)
		an->was_tested[id] =
		    (unsigned char)(1 + (cx->q == Q_ALL ? res.nhits : 0));
	if (cx->q == Q_ALL) {
		for (j = 0; j < res.nhits; j++) {
			if (an->nall == an->capall) {
				an->capall = an->capall ? 2 * an->capall : 64;
				an->all = grow(an->all, (size_t)an->capall *
				    sizeof *an->all, "the %d hits of the ray",
				    an->nall);
			}
			an->all[an->nall].prim = id;
			an->all[an->nall++].h = res.hits[j];
		}
	}
	if (!res.hit)
		return 0;
	if (cx->q == Q_ANY) {
		an->hit = 1;
		an->best = id;
		an->best_k = k;
		return 1;
	}
	t = res.hits[res.nearest].t;
	/* equal t: the earlier primitive (line, or triangle of a mesh)
	   wins, whatever the visiting order */
	if (!an->hit || t < an->best_t || (t == an->best_t && id < an->best)) {
		an->hit = 1;
		an->best = id;
		an->best_k = k;
		an->best_t = t;
	}
	return 0;
}

/*
 * The items of a leaf, [first, first+count): each whose box the ray
 * meets in [t0, t1] (cut at the nearest hit so far) is tested; 1 when
 * --any may stop.  A mesh's triangle has its box made from its vertices,
 * which its test reads anyway; another primitive's float box (fbox) is
 * tested first, in leaf order, and the exact one in its struct sprim
 * only when the float box is met: the same verdict (ray_boxf) from the
 * primitive's memory only when its kernel is likely to need it.
 */
static int
test_leaf(struct ctx *cx, int first, int count, double t0, double t1)
{
	const struct scene *sc = cx->sc;
	const struct item *it;
	const struct sprim *sp;
	rc_geom g;
	double b[6], e, t;
	int k, j;

	for (k = first; k < first + count; k++) {
		it = &sc->items[k];
		t = cx->q == Q_NEAREST ? MIN(t1, cx->an->best_t) : t1;
#ifdef RAYCALC_SCENE_STATS
		cx->an->st_items++;
#endif
		if (sc->fbox && !ray_boxf(cx->ray, &cx->inv, sc->fbox[k],
		    sc->fbox[k] + 3, t0, t, &e))
			continue;
		if (it->v[0] == ITEM_PRIM) {
			sp = &sc->p[it->v[1]];
			if (!ray_box(cx->ray, &cx->inv, sp->lo, sp->hi, t0, t,
			    &e))
				continue;
			if (test_prim(cx, (int)it->id, k, sp->prim, &sp->g))
				return 1;
			continue;
		}
		tri_box(sc, it, b);
		if (!ray_box(cx->ray, &cx->inv, b, b + 3, t0, t, &e))
			continue;
		for (j = 0; j < 3; j++) {
			g.tri.A[j] = sc->v[it->v[0]][j];
			g.tri.B[j] = sc->v[it->v[1]][j];
			g.tri.C[j] = sc->v[it->v[2]][j];
		}
		if (test_prim(cx, (int)it->id, k, RC_PRIM_TRIANGLE, &g))
			return 1;
	}
	return 0;
}

/* The ray against node k's box, as ray_box. */
static int
node_box(const struct ctx *cx, int k, double t0, double t1, double *entry)
{
	const struct scene *sc = cx->sc;

	if (sc->nbox)
		return ray_box(cx->ray, &cx->inv, sc->nbox[k], sc->nbox[k] + 3,
		    t0, t1, entry);
	return ray_boxf(cx->ray, &cx->inv, sc->nodes[k].lo, sc->nodes[k].hi,
	    t0, t1, entry);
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
	double t1 = cx->q == Q_ALL ? INFINITY : cx->ray->tmax, tl, tr, e, tc;
	int sp = 0, i, l, r, hl, hr;

	an->best = -1;
	an->best_k = -1;
	an->best_t = INFINITY;
	for (i = 0; i < sc->nu; i++) {
		const struct sprim *p = &sc->p[sc->unb[i].pi];

		if (test_prim(cx, sc->unb[i].id, -1, p->prim, &p->g))
			return;
	}
	ray_inv(cx->ray, &cx->inv);
	if (sc->nb == 0 || !node_box(cx, 0, t0, t1, &e))
		return;
	stack[sp].node = 0;
	stack[sp++].entry = e;
	while (sp > 0) {
		sp--;
		if (cx->q == Q_NEAREST && stack[sp].entry > an->best_t)
			continue;
		nd = &sc->nodes[stack[sp].node];
#ifdef RAYCALC_SCENE_STATS
		an->st_nodes++;
#endif
		if (nd->count > 0) {
			if (test_leaf(cx, nd->first, nd->count, t0, t1))
				return;
			continue;
		}
		l = nd->first;
		r = l + 1;
		tc = cx->q == Q_NEAREST ? MIN(t1, an->best_t) : t1;
		hl = node_box(cx, l, t0, tc, &tl);
		hr = node_box(cx, r, t0, tc, &tr);
		/* a path is at most DEPTH_MAX + 31 nodes (see STACK_MAX) */
		assert(sp + 2 <= STACK_MAX);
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


/*
 * One query on ray: the answer in an, which is reset first (its buffers,
 * an->all and an->was_tested, are kept for the next ray).  0, or -1
 * with the message in err[n] when a kernel failed.
 */
static int
run_query(const struct scene *sc, struct answer *an, enum query q,
    const rc_ray *ray, int method, char *err, size_t n)
{
	struct ctx cx;
	int i;

	an->hit = 0;
	an->tested = 0;
	an->nall = 0;
	cx.sc = sc;
	cx.ray = ray;
	cx.method = method;
	cx.q = q;
	cx.an = an;
	cx.need = q == Q_ANY ? RC_NEED_HIT : q == Q_ALL ?
	    RC_NEED_T | RC_NEED_ALL | RC_NEED_POINT : RC_NEED_T;
	cx.err = err;
	cx.nerr = n;
	cx.failed = 0;
	query(&cx);
	if (cx.failed)
		return -1;
	if (q == Q_ALL) {
		/* not qsort(NULL, 0, ...): its array must not be NULL even
		   then (C11 7.1.4), and a line that meets nothing has none */
		if (an->nall > 1)
			qsort(an->all, (size_t)an->nall, sizeof *an->all,
			    cmp_hit);
		for (i = 0; i < an->nall; i++)
			if (an->all[i].h.front) {
				an->hit = 1;
				break;
			}
	}
	return 0;
}

/* ------------------------------------------------------------------ */
/* Output */

/*
 * What became of a primitive that is not the answer: tested (hit, but
 * not nearer; no hit; --all: intersections or none) or culled (the ray
 * misses its box; the box is entered beyond the nearest hit; --any had
 * its hit already).
 */
enum fate {
	F_FARTHER, F_NOHIT, F_INTER, F_NOINTER, F_MISSED, F_BEYOND, F_ANY,
	F_NFATE
};

static const char *const fate_json[F_NFATE] = {
	NULL, NULL, NULL, NULL, "missed", "beyond", "any"
};

/*
 * The fate of primitive i (not the answer), and in *x its number: the t
 * of its hit (F_FARTHER), the t its unpadded box is entered at
 * (F_BEYOND) or its number of intersections (F_INTER).
 */
static enum fate
fate_of(const struct scene *sc, const struct answer *an, enum query q,
    const rc_ray *ray, int method, int i, double *x)
{
	struct sprim tmp;
	const struct sprim *sp = prim_get(sc, i, -1, &tmp);
	struct rinv inv;
	double lo[3], hi[3], t0 = q == Q_ALL ? -INFINITY : ray->tmin;
	double t1 = q == Q_ALL ? INFINITY : ray->tmax;
	rc_result res;

	if (an->was_tested[i]) {
		*x = an->was_tested[i] - 1;
		if (q == Q_ALL)
			return *x > 0 ? F_INTER : F_NOINTER;
		run_kernel(sp, ray, RC_NEED_T, method, &res);
		if (!res.hit)
			return F_NOHIT;
		*x = res.hits[res.nearest].t;
		return F_FARTHER;
	}
	/* --any stops at its first hit, and the unbounded primitives come
	   first: what it did not test it may never have looked at, not even
	   its box, so no box is tested here after the fact (an unbounded
	   primitive is untested only then) */
	if ((q == Q_ANY && an->hit) || !sp->bounded)
		return F_ANY;
	/* the conservative test decides (on query's interval); the plain
	   box gives the number */
	ray_inv(ray, &inv);		/* as query's: the same test */
	if (!ray_box(ray, &inv, sp->lo, sp->hi, t0, t1, x))
		return F_MISSED;
	if (prim_bounds(sp, ray->dim, lo, hi, 0))
		ray_box_eps(ray, lo, hi, t0, t1, x, 0);
	return q == Q_ANY ? F_ANY : F_BEYOND;
}

/* Is primitive i the answer, whose derivation was shown? */
static int
is_answer(const struct answer *an, enum query q, int i)
{
	return q != Q_ALL && i == an->best;
}

static void
show_who(const struct scene *sc, int i)
{
	struct who w;

	who_of(sc, i, &w);
	out_f("line %d", (int)w.line);
	if (w.name)
		out_f(" (%s)", w.name);
}

/* "NAME-or-line" of --brief */
static void
brief_who(const struct scene *sc, int i)
{
	struct who w;

	who_of(sc, i, &w);
	if (w.name)
		out_s(w.name);
	else
		out_f("%d", (int)w.line);
}

/* The exercise of primitive i (its item k, or -1: prim_get) on ray,
   solved. */
static void
make_ex(const struct scene *sc, int i, int k, const rc_ray *ray,
    int method, struct exercise *ex)
{
	struct sprim tmp;
	const struct sprim *sp = prim_get(sc, i, k, &tmp);
	int st;

	memset(ex, 0, sizeof *ex);
	ex->prim = sp->prim;
	ex->dim = ray->dim;
	ex->method = method;
	ex->ray = *ray;
	ex->g = sp->g;
	st = run_kernel(sp, ray, RC_NEED_EVERYTHING, method, &ex->res);
	if (st != RC_OK)
		die("%s:%ld: %s: %s", sc->file, sp->line, prims[sp->prim]->name,
		    rc_strerror(st));
}

/* line, name and primitive of a primitive, as members of the open object */
static void
json_who(struct jw *w, const struct scene *sc, int i)
{
	struct who wh;

	who_of(sc, i, &wh);
	jw_int(w, "line", wh.line);
	if (wh.name)
		jw_str(w, "name", wh.name);
	else
		jw_null(w, "name");
	jw_str(w, "primitive", prims[wh.prim]->name);
}

static void
json_vec(struct jw *w, const char *key, const double *v, int dim)
{
	int i;

	jw_open(w, key, '[');
	for (i = 0; i < dim; i++)
		jw_num(w, NULL, v[i]);
	jw_close(w);
}

/*
 * The JSON object of one ray as far as "tested" and "culled", which is
 * all that batch mode prints (the rest is O(n) a ray), left open for
 * the caller's members; rayname is a batch line's name=, or NULL.
 */
static void
json_answer(struct jw *w, const struct scene *sc, const struct answer *an,
    enum query q, const rc_ray *ray, int method, const char *rayname)
{
	struct exercise ex;
	int i;

	jw_init(w, 0);
	jw_open(w, NULL, '{');
	if (rayname)
		jw_str(w, "ray", rayname);
	jw_str(w, "query", query_names[q]);
	if (interval_set(ray)) {
		jw_num(w, "tmin", ray->tmin);
		jw_num(w, "tmax", ray->tmax);
	}
	jw_bool(w, "hit", an->hit);
	if (q != Q_ANY && an->hit) {
		const rc_hit *h;

		make_ex(sc, an->best, an->best_k, ray, method, &ex);
		h = &ex.res.hits[ex.res.nearest];
		jw_open(w, "nearest", '{');
		json_who(w, sc, an->best);
		jw_num(w, "t", h->t);
		json_vec(w, "point", h->point, ray->dim);
		json_vec(w, "normal", h->normal, ray->dim);
		if (prims[ex.prim]->flags & PD_BARY)
			json_vec(w, "barycentric", h->bary, 3);
		jw_close(w);
	} else
		jw_null(w, "nearest");
	if (q == Q_ANY && an->hit) {
		jw_open(w, "first", '{');
		json_who(w, sc, an->best);
		jw_close(w);
	}
	jw_open(w, "hits", '[');
	for (i = 0; i < an->nall; i++) {
		const struct shit *s = &an->all[i];

		jw_open(w, NULL, '{');
		json_who(w, sc, s->prim);
		jw_num(w, "t", s->h.t);
		json_vec(w, "point", s->h.point, ray->dim);
		jw_bool(w, "front", s->h.front);
		jw_close(w);
	}
	jw_close(w);
	jw_int(w, "tested", an->tested);
	jw_int(w, "culled", sc->n - an->tested);
}

/* A count (out_f's %d is an int's) */
static void
out_count(long k)
{
	char buf[24];

	out_raw(buf, (size_t)snprintf(buf, sizeof buf, "%ld", k));
}

/* Each mesh of the scene: where it was read, what it became, and the
   statements it ignored, by kind ("ignored: vt 8, comment 2"). */
static void
show_meshes_text(const struct scene *sc)
{
	const struct mesh *m;
	int i, k, none;

	for (i = 0; i < sc->nmeshes; i++) {
		m = &sc->meshes[i];
		out_f("mesh %s", m->file);
		if (m->line)
			out_f(" (line %d)", (int)m->line);
		out_s(": ");
		out_count(m->vertices);
		out_s(m->vertices == 1 ? " vertex, " : " vertices, ");
		out_count(m->faces);
		out_s(m->faces == 1 ? " face, " : " faces, ");
		out_count(m->triangles);
		out_s(m->triangles == 1 ? " triangle; ignored:" :
		    " triangles; ignored:");
		none = 1;
		for (k = 0; k < OBJ_NKIND; k++)
			if (m->ignored[k]) {
				out_f("%s %s ", none ? "" : ",", obj_kind_names[k]);
				out_count(m->ignored[k]);
				none = 0;
			}
		out_s(none ? " nothing\n" : "\n");
	}
}

/* "meshes": each mesh as show_meshes_text, every kind counted. */
static void
json_meshes(struct jw *w, const struct scene *sc)
{
	const struct mesh *m;
	int i, k;

	jw_open(w, "meshes", '[');
	for (i = 0; i < sc->nmeshes; i++) {
		m = &sc->meshes[i];
		jw_open(w, NULL, '{');
		jw_str(w, "file", m->file);
		if (m->line)
			jw_int(w, "line", m->line);
		else
			jw_null(w, "line");
		jw_int(w, "vertices", m->vertices);
		jw_int(w, "faces", m->faces);
		jw_int(w, "triangles", m->triangles);
		jw_open(w, "ignored", '{');
		for (k = 0; k < OBJ_NKIND; k++)
			jw_int(w, obj_kind_names[k], m->ignored[k]);
		jw_close(w);
		jw_close(w);
	}
	jw_close(w);
}

/* One ray's JSON: the counts of culled primitives by reason; with
   explain, each of them. */
static void
show_scene_json(const struct scene *sc, const struct answer *an, enum query q,
    const rc_ray *ray, int method, int explain)
{
	int count[F_NFATE] = { 0 }, i;
	struct who wh;
	struct jw w;
	enum fate f;
	double x;

	json_answer(&w, sc, an, q, ray, method, NULL);
	for (i = 0; i < sc->n; i++)
		if (!an->was_tested[i])
			count[fate_of(sc, an, q, ray, method, i, &x)]++;
	jw_open(&w, "culled_by", '{');
	jw_int(&w, "missed", count[F_MISSED]);
	jw_int(&w, "beyond", count[F_BEYOND]);
	jw_int(&w, "any", count[F_ANY]);
	jw_close(&w);
	if (sc->nmeshes > 0)
		json_meshes(&w, sc);
	if (explain) {
		jw_open(&w, "skipped", '[');
		for (i = 0; i < sc->n; i++) {
			if (an->was_tested[i])
				continue;
			f = fate_of(sc, an, q, ray, method, i, &x);
			who_of(sc, i, &wh);
			jw_open(&w, NULL, '{');
			jw_int(&w, "line", wh.line);
			/* a mesh's triangle: its line is the mesh's, shared */
			if (wh.mesh)
				jw_str(&w, "name", wh.name);
			jw_str(&w, "reason", fate_json[f]);
			if (f == F_BEYOND)
				jw_num(&w, "entry", x);
			jw_close(&w);
		}
		jw_close(&w);
	}
	jw_close(&w);
	out_c('\n');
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

/* A fate in words, after "tested: " or "culled: "; x as fate_of's
   (NAN in a count, where each primitive has its own). */
static void
fate_words(enum fate f, double x, enum query q, const rc_ray *ray,
    double best_t)
{
	switch (f) {
	case F_FARTHER:
		out_s("hit");
		if (!isnan(x))
			out_f(" at t = %g", x);
		out_f(", not nearer than t = %g", best_t);
		break;
	case F_NOHIT:
		out_s("no hit ");
		where(ray);
		break;
	case F_INTER:
		if (isnan(x))
			out_s("intersections (derived above)");
		else
			out_f("%d intersection%s", (int)x, x > 1 ? "s" : "");
		break;
	case F_NOINTER:
		out_s("no intersection");
		break;
	case F_MISSED:
		if (q == Q_ALL)
			out_s("the line misses its bounding box");
		else if (interval_set(ray)) {
			out_s("the ray misses its bounding box in ");
			show_interval(ray);
		} else
			out_s("the ray misses its bounding box");
		break;
	case F_BEYOND:
		out_s("bounding box entered ");
		if (!isnan(x))
			out_f("at t = %g ", x);
		out_f("beyond the nearest hit t = %g", best_t);
		break;
	default:
		out_s("not needed for --any");
		break;
	}
}

/* Each primitive but the answer, one a line: what was done with it. */
static void
list_each(const struct scene *sc, const struct answer *an, enum query q,
    const rc_ray *ray, int method)
{
	struct who w;
	enum fate f;
	double x;
	int i;

	for (i = 0; i < sc->n; i++) {
		if (is_answer(an, q, i))
			continue;
		f = fate_of(sc, an, q, ray, method, i, &x);
		who_of(sc, i, &w);
		show_who(sc, i);
		out_f(": %s: %s", prims[w.prim]->name, f < F_MISSED ?
		    "tested: " : "");
		fate_words(f, x, q, ray, an->best_t);
		out_s("\n");
	}
}

/* The same as counts, a line for each fate that some primitive has:
   the length of the report does not grow with the scene. */
static void
list_counts(const struct scene *sc, const struct answer *an, enum query q,
    const rc_ray *ray, int method)
{
	int count[F_NFATE] = { 0 }, i, others = 0;
	double x;

	for (i = 0; i < sc->n; i++)
		if (!is_answer(an, q, i)) {
			count[fate_of(sc, an, q, ray, method, i, &x)]++;
			others++;
		}
	out_f("%d %sprimitive%s (--explain lists each):\n", others,
	    q == Q_ALL ? "" : "other ", others == 1 ? "" : "s");
	for (i = 0; i < F_NFATE; i++) {
		if (count[i] == 0)
			continue;
		out_f("  %d %s: ", count[i], i < F_MISSED ? "tested" : "culled");
		fate_words((enum fate)i, NAN, q, ray, an->best_t);
		out_s("\n");
	}
}

/*
 * The text report of one ray: the ray, each primitive tested (or the
 * counts by reason above the listing limit), the answer.  One function:
 * its parts share the listing decision and the ray's words.
 */
/* One primitive's derivation, with its exact values (never refused
   here: a scene's --exact is the derivation's best effort). */
static void
derivation(const struct exercise *ex, const struct opts *op)
{
	static struct exact xstore;	/* large: not on the stack; reused */
	struct exact *X;
	char why[200];

	(void)exact_once(ex, op->exact != 0 ? -1 : 0, &xstore, &X, why,
	    sizeof why);
	(void)show_text(ex, op, X);
}

static void
show_scene_text(const struct scene *sc, const struct answer *an,
    enum query q, const rc_ray *ray, const struct opts *op, int explain)
{
	struct exercise ex;
	struct who w;
	int i;

	out_f("scene %s: %d primitive%s (%d in a bounding volume hierarchy of "
	    "%d node%s, %d unbounded)\n", sc->file, sc->n, sc->n == 1 ? "" :
	    "s", sc->nb, sc->nnodes, sc->nnodes == 1 ? "" : "s", sc->nu);
	show_meshes_text(sc);
	out_s("ray ");
	show_ray(ray);
	out_f(";  query: %s\n", query_names[q]);

	/* The derivations that decide the answer. */
	if (q == Q_ALL) {
		for (i = 0; i < sc->n; i++) {
			if (an->was_tested[i] < 2)
				continue;
			out_s("\n== ");
			show_who(sc, i);
			out_s("\n");
			make_ex(sc, i, -1, ray, op->method, &ex);
			derivation(&ex, op);
		}
	} else if (an->hit) {
		out_s("\n== ");
		show_who(sc, an->best);
		out_s(q == Q_ANY ? ": the first hit found\n" :
		    ": the nearest hit\n");
		make_ex(sc, an->best, an->best_k, ray, op->method, &ex);
		derivation(&ex, op);
	}

	/* Why nothing more was computed for the others. */
	out_s("\n");
	if (explain || sc->n <= LIST_MAX)
		list_each(sc, an, q, ray, op->method);
	else
		list_counts(sc, an, q, ray, op->method);

	out_s("\n");
	if (q == Q_ALL) {
		out_f("%d intersection%s, by t:\n", an->nall,
		    an->nall == 1 ? "" : "s");
		for (i = 0; i < an->nall; i++) {
			const struct shit *s = &an->all[i];

			out_f("  t = %g  at %v  ", s->h.t, s->h.point);
			show_who(sc, s->prim);
			who_of(sc, s->prim, &w);
			out_f(" %s", prims[w.prim]->name);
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
		show_who(sc, an->best);
		out_s(" is hit ");
		where(ray);
		out_s("\n");
	} else {
		const rc_hit *h;

		make_ex(sc, an->best, an->best_k, ray, op->method, &ex);
		h = &ex.res.hits[ex.res.nearest];
		out_s("nearest hit: ");
		show_who(sc, an->best);
		out_f(" %s at t = %g, point %v, normal %v",
		    prims[ex.prim]->name, h->t, h->point, h->normal);
		if (prims[ex.prim]->flags & PD_BARY)
			out_f(", λ = (%g, %g, %g)", h->bary[0], h->bary[1],
			    h->bary[2]);
		out_s("\n");
	}
	out_f("tested %d, culled %d of %d\n", an->tested, sc->n - an->tested,
	    sc->n);
}

/* "t x y z NAME-or-line" of a hit of primitive i */
static void
brief_hit(const struct scene *sc, const rc_hit *h, int i, int dim)
{
	int k;

	out_num(h->t);
	for (k = 0; k < dim; k++) {
		out_c(' ');
		out_num(h->point[k]);
	}
	out_c(' ');
	brief_who(sc, i);
}

/* The nearest hit's point (the query kept only its t). */
static void
brief_nearest(const struct scene *sc, const struct answer *an,
    const rc_ray *ray, int method)
{
	struct sprim tmp;
	const struct sprim *sp = prim_get(sc, an->best, an->best_k, &tmp);
	rc_result res;
	int st;

	st = run_kernel(sp, ray, RC_NEED_T | RC_NEED_POINT, method, &res);
	if (st != RC_OK)
		die("%s:%ld: %s: %s", sc->file, sp->line, prims[sp->prim]->name,
		    rc_strerror(st));
	brief_hit(sc, &res.hits[res.nearest], an->best, ray->dim);
}

static void
show_scene_brief(const struct scene *sc, const struct answer *an,
    enum query q, const rc_ray *ray, int method)
{
	int k;

	if (q == Q_ALL) {
		for (k = 0; k < an->nall; k++) {
			brief_hit(sc, &an->all[k].h, an->all[k].prim, ray->dim);
			out_c('\n');
		}
		return;
	}
	if (q == Q_ANY || !an->hit)
		return;
	brief_nearest(sc, an, ray, method);
	out_c('\n');
}

/*
 * The answer line of one batch ray, [NAME ]ANSWER: nearest "t x y z
 * WHO" or "miss"; --any "hit" or "miss"; --all every intersection's
 * "t x y z WHO", by t, separated by "; ", or "miss" when there is none.
 */
static void
batch_brief(const struct scene *sc, const struct answer *an, enum query q,
    const rc_ray *ray, int method, const char *rayname)
{
	int k;

	if (rayname) {
		out_s(rayname);
		out_c(' ');
	}
	if (q == Q_ALL) {
		for (k = 0; k < an->nall; k++) {
			if (k)
				out_s("; ");
			brief_hit(sc, &an->all[k].h, an->all[k].prim, ray->dim);
		}
		if (an->nall == 0)
			out_s("miss");
	} else if (!an->hit)
		out_s("miss");
	else if (q == Q_ANY)
		out_s("hit");
	else
		brief_nearest(sc, an, ray, method);
	out_c('\n');
}

/* ------------------------------------------------------------------ */
/* The ray */

/*
 * The ray word w[0] (of nw words) of the command line or of a batch line
 * into rin (read as a sphere's o, d, tmin, tmax); with name (batch lines)
 * also name=WORD.  The words after it only rejoin a vector the shell
 * split, for the message.
 */
static int
ray_word(char *const *w, int nw, struct input *rin, int layer,
    const char **name, char *err, size_t n)
{
	if (name && strncmp(w[0], "name=", 5) == 0)
		return name_word(w[0], name, err, n);
	if (!ray_word_is(w[0]))
		return cli_fail(err, n, "%.*s: unknown parameter for scene (o, d, "
		    "tmin, tmax%s: the primitives are in the file)", WCUT(w[0]),
		    name ? ", name" : "");
	return parse_arg(RC_PRIM_SPHERE, w, nw, rin, layer, err, n);
}

/* The ray of the words in rin, checked (against the scene's dimension
   when dim is not 0). */
static int
ray_build(const struct input *rin, int dim, rc_ray *ray, char *err,
    size_t n)
{
	const struct pval *o = &rin->pv[0], *d = &rin->pv[1];

	if (o->word == NULL)
		return cli_fail(err, n, "scene: missing parameter o (origin)");
	if (d->word == NULL)
		return cli_fail(err, n, "scene: missing parameter d (direction)");
	if (o->dim != d->dim)
		return cli_fail(err, n, "%.*s: %d components, but %.*s has %d",
		    WCUT(d->word), d->dim, WCUT(o->word), o->dim);
	if (dim && o->dim != dim)
		return cli_fail(err, n, "%.*s: %d components, but the scene is "
		    "%dD", WCUT(o->word), o->dim, dim);
	if (vec_is_zero(d->v))
		return cli_fail(err, n, "%.*s: direction must not be the zero "
		    "vector", WCUT(d->word));
	rc_ray_init(ray, o->v, d->v, o->dim);
	return interval_build(&rin->pv[param_index(RC_PRIM_SPHERE, "tmin")],
	    &rin->pv[param_index(RC_PRIM_SPHERE, "tmax")], &ray->tmin, &ray->tmax,
	    err, n);
}

/*
 * --batch: a ray a line of standard input over the command line's ray
 * words (cmd), one answer line each; the exit status of batch mode.
 */
static int
scene_batch(const struct scene *sc, enum query q, const struct input *cmd,
    const struct opts *op)
{
	struct line_reader rd;
	struct answer an;
	struct input in;
	rc_ray ray;
	const char *name;
	char err[512], msg[MSG_SIZE], *w[MAX_WORDS];
	long lineno = 0;
	int k, n, bad = 0;

	out_set_unbuffered(op->unbuffered);
	if (reader_open(&rd, 0, line_max()) != 0)
		die("out of memory for the line buffer of standard input");
	memset(&an, 0, sizeof an);
	while (batch_next(&rd, &lineno, w, &n, err, sizeof err)) {
		in = *cmd;
		name = NULL;
		for (k = 0; k < n; k++)
			if (ray_word(w + k, n - k, &in, 1, &name, err,
			    sizeof err) != 0)
				break;
		if (n < 0 || k < n || ray_build(&in, sc->dim, &ray, err,
		    sizeof err) != 0) {
			/* a bad line keeps its name, if it has a good one
			   anywhere, so that a reader can match the answer */
			for (k = 0; name == NULL && k < n; k++)
				if (strncmp(w[k], "name=", 5) == 0 &&
				    name_ok(w[k] + 5))
					name = w[k] + 5;
			batch_error(lineno, name, err, op->json);
			bad = 1;
			continue;
		}
		if (run_query(sc, &an, q, &ray, op->method, msg,
		    sizeof msg) != 0)
			die("%s", msg);
#ifdef RAYCALC_SCENE_STATS
		an.st_rays++;
		an.st_tested += an.tested;
#endif
		out_set_dim(ray.dim);
		if (op->json) {
			struct jw jw;

			json_answer(&jw, sc, &an, q, &ray, op->method, name);
			jw_close(&jw);
			out_c('\n');
		} else
			batch_brief(sc, &an, q, &ray, op->method, name);
		out_line_done();
	}
	reader_close(&rd);
#ifdef RAYCALC_SCENE_STATS
	if (an.st_rays > 0)
		fprintf(stderr, "raycalc: %ld rays: a ray %.2f nodes, %.2f item "
		    "boxes, %.2f tested\n", an.st_rays,
		    (double)an.st_nodes / an.st_rays,
		    (double)an.st_items / an.st_rays,
		    (double)an.st_tested / an.st_rays);
#endif
	free(an.all);
	if (rd.err) {
		fprintf(stderr, "raycalc: standard input: %s\n",
		    strerror(rd.err));
		bad = 1;
	}
	return bad ? 2 : 0;
}

/* ------------------------------------------------------------------ */
/* The reader's interface (scene.h) */

static int
sys_open(void *arg, const char *path)
{
	(void)arg;
	return open(path, O_RDONLY);
}

static size_t
env_line_max(void *arg)
{
	(void)arg;
	return line_max();
}

struct scene *
scene_new(int max, const struct scene_io *io)
{
	struct scene *sc;

	assert(max >= 1 && max <= MAX_PRIMS_LIMIT);
	if ((sc = calloc(1, sizeof *sc)) == NULL)
		return NULL;
	sc->max = max;
	sc->io.open = io && io->open ? io->open : sys_open;
	sc->io.line_max = io && io->line_max ? io->line_max : env_line_max;
	sc->io.arg = io ? io->arg : NULL;
	return sc;
}

void
scene_free(struct scene *sc)
{
	int i;

	if (sc == NULL)
		return;
	free(sc->p);
	free(sc->names);
	free(sc->v);
	free(sc->items);
	free(sc->fbox);
	free(sc->nodemem);
	free(sc->nbox);
	free(sc->unb);
	for (i = 0; i < sc->nmeshes; i++) {
		free(sc->meshes[i].file);
		free(sc->meshes[i].runs);
		free(sc->meshes[i].lines);
	}
	free(sc->meshes);
	free(sc->namebuf);
	free(sc->pos);
	free(sc);
}

int
scene_read(struct scene *sc, const char *file, const struct input *base,
    int method)
{
	int fd, st;

	assert(sc->file == NULL && sc->n == 0);
	sc->file = strcmp(file, "-") == 0 ? stdin_name : file;
	if (sc->file == stdin_name)
		st = load_scene(sc, 0, base, method);
	else if (is_obj(file))
		st = load_mesh(sc, file, NULL, NULL, 0, base, method);
	else if ((fd = sc->io.open(sc->io.arg, file)) < 0)
		return sc_fail(sc, "%s: %s", file, strerror(errno));
	else {
		st = load_scene(sc, fd, base, method);
		close(fd);
	}
	return st != 0 ? st : build_bvh(sc);
}

const char *
scene_error(const struct scene *sc)
{
	return sc->err;
}

int
scene_size(const struct scene *sc)
{
	return sc->n;
}

int
scene_dim(const struct scene *sc)
{
	return sc->dim;
}

/* sc->pos, for what looks at every primitive (a report, scene_prim):
   0, or -1 when out of memory. */
static int
index_items(struct scene *sc)
{
	int i;

	if (sc->pos)
		return 0;
	if ((sc->pos = sc_grow(sc, NULL, (size_t)sc->n * sizeof *sc->pos,
	    "%s: the report of %d primitives", sc->file, sc->n)) == NULL)
		return -1;
	for (i = 0; i < sc->n; i++)
		sc->pos[i] = -1;
	for (i = 0; i < sc->nb; i++)
		sc->pos[sc->items[i].id] = i;
	return 0;
}

int
scene_prim(struct scene *sc, int i, int *prim, rc_geom *g, long *line,
    const char **name)
{
	struct sprim tmp;
	const struct sprim *sp;
	struct who w;

	assert(i >= 0 && i < sc->n);
	if (sc->nmeshes > 0 && index_items(sc) != 0)
		return -1;
	sp = prim_get(sc, i, -1, &tmp);
	*prim = sp->prim;
	*g = sp->g;
	who_of(sc, i, &w);
	*line = w.line;
	*name = w.name;
	return 0;
}

int
scene_trace(struct scene *sc, const rc_ray *ray, int method,
    enum scene_query q, struct scene_answer *a)
{
	struct answer an;
	int st;

	memset(&an, 0, sizeof an);
	st = run_query(sc, &an, q == SCENE_ANY ? Q_ANY : q == SCENE_ALL ?
	    Q_ALL : Q_NEAREST, ray, method, sc->err, sizeof sc->err);
	a->hit = an.hit;
	a->prim = q == SCENE_ALL || !an.hit ? -1 : an.best;
	a->t = an.best_t;
	a->tested = an.tested;
	a->nall = an.nall;
	free(an.all);
	return st;
}

/* Does the float box [flo, fhi] hold the box b (lo then hi)? */
static int
holds(const float *flo, const float *fhi, const double *b)
{
	int j;

	for (j = 0; j < 3; j++)
		if (!(flo[j] <= b[j] && b[3 + j] <= fhi[j]))
			return 0;
	return 1;
}

/* Item k's padded box, lo then hi, as the tree was built over it. */
static void
check_box(const struct scene *sc, int k, double *b)
{
	const struct item *it = &sc->items[k];
	const struct sprim *sp;

	if (it->v[0] != ITEM_PRIM) {
		tri_box(sc, it, b);
		return;
	}
	sp = &sc->p[it->v[1]];
	memcpy(b, sp->lo, sizeof sp->lo);
	memcpy(b + 3, sp->hi, sizeof sp->hi);
}

/* scene_check's of the items and the unbounded list: every primitive
   once, where locate finds it; seen is sc->n bytes of zeros. */
static const char *
check_items(const struct scene *sc, unsigned char *seen)
{
	const struct item *it;
	long tris = 0;
	int i, pi, j;

	for (i = 0; i < sc->nmeshes; i++)
		tris += sc->meshes[i].triangles;
	if (sc->nb + sc->nu != sc->n || sc->np + tris != sc->n)
		return "the counts of primitives disagree";
	for (i = 0; i < sc->nb; i++) {
		it = &sc->items[i];
		if (it->id >= (uint32_t)sc->n || seen[it->id]++)
			return "an item's number is out of range or repeated";
		if ((locate(sc, (int)it->id, &pi) == NULL) !=
		    (it->v[0] == ITEM_PRIM))
			return "an item is not where locate finds it";
		if (it->v[0] == ITEM_PRIM && (it->v[1] != (uint32_t)pi ||
		    !sc->p[pi].bounded))
			return "a scene line's item is not its primitive";
		for (j = 0; j < 3 && it->v[0] != ITEM_PRIM; j++)
			if (it->v[j] >= (uint64_t)sc->nv)
				return "a triangle's vertex is out of range";
		if (sc->fbox) {
			double b[6];

			check_box(sc, i, b);
			if (!holds(sc->fbox[i], sc->fbox[i] + 3, b))
				return "an item's float box does not hold it";
		}
	}
	for (i = 0; i < sc->nu; i++)
		if (sc->unb[i].id < 0 || sc->unb[i].id >= sc->n ||
		    seen[sc->unb[i].id]++ || locate(sc, sc->unb[i].id, &pi) ||
		    pi != sc->unb[i].pi || sc->p[pi].bounded)
			return "an unbounded primitive is not once in its list";
	return NULL;
}

/* Does the double box o (lo then hi) hold the box b? */
static int
dholds(const double *o, const double *b)
{
	int j;

	for (j = 0; j < 3; j++)
		if (!(o[j] <= b[j] && b[3 + j] <= o[3 + j]))
			return 0;
	return 1;
}

/* Does node k's box hold the box b: its float box, and its double box
   where the nodes keep one? */
static int
node_holds(const struct scene *sc, int k, const double *b)
{
	return holds(sc->nodes[k].lo, sc->nodes[k].hi, b) &&
	    (sc->nbox == NULL || dholds(sc->nbox[k], b));
}

/* Node k's box, lo then hi: its double box, or its float box widened. */
static void
node_dbox(const struct scene *sc, int k, double *b)
{
	int j;

	for (j = 0; j < 3; j++) {
		b[j] = sc->nbox ? sc->nbox[k][j] : sc->nodes[k].lo[j];
		b[3 + j] = sc->nbox ? sc->nbox[k][3 + j] : sc->nodes[k].hi[j];
	}
}

/*
 * scene_check's of the tree, walked as query walks it (the left child
 * first): the leaves in leaf order, at most LEAF_SIZE items each and
 * together all of them, a path no longer than STACK_MAX allows, each
 * pair of children at an odd index (one cache line, build_bvh), each
 * box holding its children's or its items' (the float box, and the
 * double one where kept).
 */
static const char *
check_tree(const struct scene *sc)
{
	struct { int node, depth; } stack[STACK_MAX];
	const struct node *nd;
	double b[6];
	int sp = 0, next = 0, k, d, i;

	if (sc->nb == 0)
		return NULL;
	if (sc->nnodes < 1 || sc->nnodes > 2 * sc->nb - 1)
		return "more nodes than a tree of its leaves has";
	stack[sp].node = 0;
	stack[sp++].depth = 1;
	while (sp > 0) {
		k = stack[--sp].node;
		d = stack[sp].depth;
		nd = &sc->nodes[k];
		if (d > DEPTH_MAX + 32)
			return "a path of the tree is too long";
		if (nd->count > 0) {
			if (nd->first != next || nd->count > LEAF_SIZE ||
			    nd->first + nd->count > sc->nb)
				return "a leaf is out of leaf order or too large";
			next += nd->count;
			for (i = nd->first; i < nd->first + nd->count; i++) {
				check_box(sc, i, b);
				if (!node_holds(sc, k, b))
					return "a leaf's box does not hold an item";
			}
			continue;
		}
		/* children after their parent: no cycle */
		if (nd->first % 2 != 1 || nd->first <= k ||
		    nd->first + 1 >= sc->nnodes || sp + 2 > STACK_MAX)
			return "an inner node's children are misplaced";
		for (i = 1; i >= 0; i--) {
			node_dbox(sc, nd->first + i, b);
			if (!node_holds(sc, k, b))
				return "a node's box does not hold a child's";
			stack[sp].node = nd->first + i;
			stack[sp++].depth = d + 1;
		}
	}
	return next == sc->nb ? NULL : "the leaves do not hold every item";
}

/* scene_check's of the names: each one's offset inside sc->names and
   its NUL there; a mesh's runs in order from its first triangle. */
static const char *
check_names(const struct scene *sc)
{
	const struct mesh *m;
	int i;
	long r;

#define NAME_IN(off) ((off) >= 0 && (size_t)(off) < sc->nnames && \
	memchr(sc->names + (off), '\0', sc->nnames - (size_t)(off)) != NULL)
	for (i = 0; i < sc->np; i++)
		if (sc->p[i].name != -1 && !NAME_IN(sc->p[i].name))
			return "a primitive's name is outside the names";
	for (i = 0; i < sc->nmeshes; i++) {
		m = &sc->meshes[i];
		if (m->prefix != -1 && !NAME_IN(m->prefix))
			return "a mesh's name is outside the names";
		if (m->triangles > 0 && (m->nruns == 0 || m->runs[0].k != 1))
			return "a mesh's names do not start at its first triangle";
		for (r = 0; r < m->nruns; r++)
			if (!NAME_IN(m->runs[r].name) || (r > 0 &&
			    m->runs[r].k <= m->runs[r - 1].k) ||
			    m->runs[r].k > m->triangles)
				return "a mesh's names are out of order or outside";
	}
#undef NAME_IN
	return NULL;
}

const char *
scene_check(const struct scene *sc)
{
	unsigned char *seen;
	const char *why;

	if ((seen = calloc((size_t)sc->n + 1, 1)) == NULL)
		return "out of memory for the check";
	why = check_items(sc, seen);
	free(seen);
	if (why == NULL)
		why = check_tree(sc);
	if (why == NULL)
		why = check_names(sc);
	return why;
}

/* ------------------------------------------------------------------ */

static const char scene_usage[] =
    "usage: raycalc [OPTION]... scene FILE o=X,Y,Z d=X,Y,Z [tmin=T] [tmax=T]\n"
    "       raycalc [OPTION]... scene FILE --batch [o=...] [d=...] < rays\n"
    "  FILE: one primitive per line (sphere, plane, triangle, box,\n"
    "  cylinder) with its NAME=VALUE words and an optional name=WORD, or\n"
    "  'mesh file=F.obj [name=WORD]' (F relative to FILE's directory);\n"
    "  '#' comments; '-' reads standard input (not with --batch).\n"
    "  A FILE ending in .obj (any case) is a Wavefront OBJ mesh: v, f\n"
    "  (v, v/vt, v//vn, v/vt/vn; negative indices; polygons fanned), o, g;\n"
    "  the rest is counted and ignored.  Triangle K is named NAME#K.\n"
    "  tmin, tmax: the interval of t that counts (default 0 and inf)\n"
    "  --any      is anything hit (exit status 0/1), stop at the first hit\n"
    "  --all      every intersection of every primitive, sorted by t\n"
    "  --explain  one ray: each primitive and why it was culled, not counts\n"
    "  --batch    a ray per stdin line (o=, d=, tmin=, tmax=, name=), one\n"
    "             answer line each; -u writes each answer at once\n"
    "  --json, --brief (-q), --ascii, --digits=N, --method=M, --errors\n";

/*
 * raycalc [OPTION]... scene FILE [RAY WORDS]: the options (the shared
 * ones through common_option), the file, the ray's words, the checks of
 * their combinations, then one ray or --batch.  One function, as main:
 * the argument loop follows the usage text above it.
 */
int
scene_main(int argc, char **argv)
{
	struct scene *sc;
	struct answer an;
	struct opts op;
	struct input base, rin;
	enum query q = Q_NEAREST;
	const char *file = NULL, *method_word = NULL;
	char err[512];
	int i, st, seen_scene = 0, nopt_end = 0, ascii_opt = 0, any = 0,
	    all = 0, batch = 0, explain = 0;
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
			else if (strcmp(a, "--batch") == 0)
				batch = 1;
			else if (strcmp(a, "--explain") == 0)
				explain = 1;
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
		if (ray_word(argv + i, argc - i, &rin, 0, NULL, err,
		    sizeof err) != 0)
			die("%s", err);
	}
	if (file == NULL)
		die("scene: missing FILE (usage: raycalc [OPTION]... scene FILE "
		    "o=... d=...)");
	if (!batch && ray_build(&rin, 0, &ray, err, sizeof err) != 0)
		die("%s", err);
	if (batch && strcmp(file, "-") == 0)
		die("scene -: with --batch the rays are on standard input; give "
		    "the scene as a file");
	if (batch && explain)
		die("--explain and --batch: --explain reports on one ray");
	if (any && all)
		die("--any and --all: choose one query");
	q = any ? Q_ANY : all ? Q_ALL : Q_NEAREST;
	op.method = RC_METHOD_STABLE;
	if (method_word && (op.method = rc_method_lookup(method_word + 9)) < 0)
		die("%s: unknown method", method_word);
	/* the bounds are in the derivation of one ray; a scene's JSON, brief
	   and batch answers have none (opts_check would point to JSON) */
	if (op.errors && (op.json || op.brief || batch))
		die("--errors and %s: a scene's %s answer has no error bounds "
		    "(the derivation of one ray has them: raycalc --errors "
		    "scene FILE o=... d=...)", op.json ? "--json" : op.brief ?
		    "--brief" : "--batch", op.json ? "JSON" : op.brief ?
		    "brief" : "batch");
	opts_check(&op);

	/* the primitives' lines are built over o and d only: their own
	   tables put other parameters where the sphere has tmin, tmax */
	base.pv[0] = rin.pv[0];
	base.pv[1] = rin.pv[1];
	if ((sc = scene_new((int)env_limit("RAYCALC_MAX_PRIMS",
	    MAX_PRIMS_DEFAULT, 1, MAX_PRIMS_LIMIT), NULL)) == NULL)
		die("%s: out of memory", file);
	if (scene_read(sc, file, &base, op.method) != 0)
		die("%s", sc->err);

	if (batch) {
		/* brief or JSON Lines: no symbols */
		out_init(1, op.digits);
		st = scene_batch(sc, q, &rin, &op);
	} else {
		memset(&an, 0, sizeof an);
		an.was_tested = grow(NULL, (size_t)sc->n, "%s: the report of "
		    "%d primitives", sc->file, sc->n);
		memset(an.was_tested, 0, (size_t)sc->n);
		if (run_query(sc, &an, q, &ray, op.method, sc->err,
		    sizeof sc->err) != 0)
			die("%s", sc->err);
		/* the text and JSON reports look at every primitive: a
		   mesh's triangle by its item (prim_get) */
		if (!op.brief && sc->nmeshes > 0 && index_items(sc) != 0)
			die("%s", sc->err);
		out_init(ascii_opt || !locale_is_utf8(), op.digits);
		op.ascii = ascii_opt;
		out_set_dim(ray.dim);
		if (op.json)
			show_scene_json(sc, &an, q, &ray, op.method, explain);
		else if (op.brief)
			show_scene_brief(sc, &an, q, &ray, op.method);
		else
			show_scene_text(sc, &an, q, &ray, &op, explain);
		st = an.hit ? 0 : 1;
		free(an.all);
		free(an.was_tested);
	}
	scene_free(sc);
	if (out_finish() != 0) {
		fprintf(stderr, "raycalc: write error: %s\n", strerror(errno));
		return 2;
	}
	return st;
}
