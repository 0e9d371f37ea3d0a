/*
 * obj.c: the Wavefront OBJ subset that scenes read (obj.h; raycalc(1),
 * SCENES).
 *
 * Read: "v x y z [w]" (w, a weight of rational curves and surfaces, is
 * checked as a number and dropped: a polygon has no use for it), "f"
 * with v, v/vt, v//vn or v/vt/vn references, 1-based or negative
 * (relative: -1 is the latest vertex), "o" and "g" names.  A polygon of
 * m > 3 vertices is fanned from its first vertex into the m - 2
 * triangles (v1, vi, vi+1), which is exact for the convex planar faces
 * that exporters write.  vt and vn are counted so that a face's
 * texture and normal indices are checked like its vertex indices;
 * every other statement (vt, vn, vp, s, usemtl, mtllib, l, p, any other
 * keyword) and every comment line is counted and ignored.  A backslash
 * at the end of a line joins the next line to it, as a blank.  '#'
 * starts a comment anywhere; a line may end in CR LF.
 *
 * Numbers go through num_parse, the command line's reader (Eisel-Lemire
 * with a correct fallback): decimals only, a fraction "1/2" being no OBJ
 * number.  Memory: the vertices (24 bytes each, at most max_vertices)
 * and the one joined statement (at most max_line bytes); a face is
 * fanned as it is read, so its length costs nothing.
 */
#include <assert.h>
#include <limits.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "num.h"
#include "obj.h"

#define ISDIGIT(c)	((unsigned char)((c) - '0') < 10)

const char *const obj_kind_names[OBJ_NKIND] = {
	"vt", "vn", "vp", "s", "usemtl", "mtllib", "l", "p", "other",
	"comment"
};

static int
fail(char *err, size_t n, const char *fmt, ...)
{
	va_list ap;

	va_start(ap, fmt);
	vsnprintf(err, n, fmt, ap);
	va_end(ap);
	return -1;
}

static int
is_blank(int c)
{
	return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f';
}

/* The next word at *p (blanks skipped; '#' ends the statement): its
   length, 0 at the end, *p moved past it. */
static size_t
next_word(char **p, char **w)
{
	char *s = *p;

	while (is_blank((unsigned char)*s))
		s++;
	*w = s;
	while (*s != '\0' && *s != '#' && !is_blank((unsigned char)*s))
		s++;
	if (*s == '#')
		*s = '\0';	/* the rest is a comment */
	*p = s;
	return (size_t)(s - *w);
}

int
obj_init(struct obj *o, long max_vertices, size_t max_line,
    obj_tri_fn tri, void *arg)
{
	assert(max_vertices > 0 && max_line > 0 && tri != NULL);
	memset(o, 0, sizeof *o);
	o->max_vertices = max_vertices;
	o->max_line = max_line;
	o->tri = tri;
	o->arg = arg;
	/* a name is at most a statement long: object, '.', group */
	o->name = malloc(2 * max_line + 2);
	o->join = malloc(max_line + 1);
	if (o->name == NULL || o->join == NULL) {
		obj_free(o);
		return -1;
	}
	o->name[0] = '\0';
	return 0;
}

void
obj_free(struct obj *o)
{
	free(o->v);
	free(o->name);
	free(o->join);
	o->v = NULL;
	o->name = o->join = NULL;
}

/* "v x y z [w]" */
static int
vertex(struct obj *o, char *p, char *err, size_t n)
{
	double x[4];
	char *w;
	size_t len;
	int k = 0, st;

	while ((len = next_word(&p, &w)) > 0) {
		if (k == 4)
			return fail(err, n, "v: more than 4 numbers (expected x y "
			    "z [w])");
		if (memchr(w, '/', len) != NULL)
			return fail(err, n, "v: %.*s: not a number", (int)(len >
			    80 ? 80 : len), w);
		if ((st = num_parse(w, len, &x[k])) != NUM_OK)
			return fail(err, n, "v: %.*s: %s", (int)(len > 80 ? 80 :
			    len), w, num_strerror(st));
		k++;
	}
	if (k < 3)
		return fail(err, n, "v: %d number%s (expected x y z [w])", k,
		    k == 1 ? "" : "s");
	if (o->nv == o->max_vertices)
		return fail(err, n, "more than %ld vertices (3 times "
		    "RAYCALC_MAX_PRIMS, which sets the limit)", o->max_vertices);
	if (o->nv == o->capv) {
		long cap = o->capv ? 2 * o->capv : 1024;
		void *q;

		if (cap > o->max_vertices)
			cap = o->max_vertices;
		if ((q = realloc(o->v, (size_t)cap * sizeof *o->v)) == NULL)
			return fail(err, n, "reading the vertices (%ld so far): "
			    "out of memory", o->nv);
		o->v = q;
		o->capv = cap;
	}
	memcpy(o->v[o->nv++], x, sizeof o->v[0]);
	return 0;
}

/*
 * One index of a face's vertex reference, w[0..len): of a vertex, a
 * texture coordinate or a normal (what), of which count have been
 * read; into *out as 0-based.  1..count counts from the first, -1..-count
 * back from the latest.
 */
static int
face_index(const char *w, size_t len, long count, const char *what,
    const char *whats, long *out, char *err, size_t n)
{
	size_t i = 0;
	long k = 0;
	int big = 0;
	const int shown = (int)(len > 40 ? 40 : len);

	assert(count >= 0 && out != NULL);
	if (len > 0 && w[0] == '-')
		i = 1;
	if (i == len)
		return fail(err, n, "f: %s index %.*s: not an integer", what,
		    shown, w);
	for (; i < len; i++) {
		if (!ISDIGIT(w[i]))
			return fail(err, n, "f: %s index %.*s: not an integer",
			    what, shown, w);
		if (k > (LONG_MAX - 9) / 10)
			big = 1;	/* beyond any count: out of range */
		else
			k = 10 * k + (w[i] - '0');
	}
	if (k == 0 && !big)
		return fail(err, n, "f: %s index %.*s (indices start at 1, or "
		    "-1 for the latest)", what, shown, w);
	if (big || k > count)
		return fail(err, n, "f: %s index %.*s out of range (%ld %s)",
		    what, shown, w, count, count == 1 ? what : whats);
	*out = w[0] == '-' ? count - k : k - 1;
	return 0;
}

/* A face's vertex reference, v, v/vt, v//vn or v/vt/vn: its vertex. */
static int
vertex_ref(const struct obj *o, const char *w, size_t len, long *vi,
    char *err, size_t n)
{
	const char *s1, *s2, *end = w + len;
	long unused;

	assert(len > 0);
	s1 = memchr(w, '/', len);
	if (face_index(w, (size_t)((s1 ? s1 : end) - w), o->nv, "vertex",
	    "vertices", vi, err, n) != 0)
		return -1;
	if (s1 == NULL)
		return 0;
	s2 = memchr(s1 + 1, '/', (size_t)(end - s1 - 1));
	if ((s2 == NULL && s1 + 1 == end) || (s2 != NULL && s2 + 1 == end))
		return fail(err, n, "f: %.*s: a reference is v, v/vt, v//vn or "
		    "v/vt/vn", (int)(len > 80 ? 80 : len), w);
	if ((s2 == NULL || s2 > s1 + 1) && face_index(s1 + 1,
	    (size_t)((s2 ? s2 : end) - s1 - 1), o->nvt, "texture coordinate",
	    "texture coordinates", &unused, err, n) != 0)
		return -1;
	if (s2 != NULL && face_index(s2 + 1, (size_t)(end - s2 - 1), o->nvn,
	    "normal", "normals", &unused, err, n) != 0)
		return -1;
	return 0;
}

/* "f v1 v2 v3 ...": fanned into triangles (v1, vi, vi+1) as read. */
static int
face(struct obj *o, char *p, char *err, size_t n)
{
	long vi[3], first = -1, prev = -1, cur, m = 0;
	char *w;
	size_t len;

	while ((len = next_word(&p, &w)) > 0) {
		if (vertex_ref(o, w, len, &cur, err, n) != 0)
			return -1;
		if (m == 0)
			first = cur;
		else if (m >= 2) {
			vi[0] = first;
			vi[1] = prev;
			vi[2] = cur;
			o->ntris++;
			if (o->tri(o->arg, o, vi, err, n) != 0)
				return -1;
		}
		prev = cur;
		m++;
	}
	if (m < 3)
		return fail(err, n, "f: a face with %ld vert%s (at least 3)", m,
		    m == 1 ? "ex" : "ices");
	o->nfaces++;
	return 0;
}

/*
 * "o NAME" (object) or "g NAME..." (group; the first name is kept):
 * the name of the faces that follow.  Without a name, o ends the object
 * and g the group.
 */
static void
set_name(struct obj *o, int object, char *p)
{
	char *w, *q;
	size_t len, i;

	len = next_word(&p, &w);
	if (object)
		o->olen = 0;
	q = o->name + o->olen;
	if (len > 0 && !object && o->olen > 0)
		*q++ = '.';
	for (i = 0; i < len; i++) {
		int c = (unsigned char)w[i];

		*q++ = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') ||
		    ISDIGIT(c) || c == '_' || c == '-' || c == '.' ? (char)c :
		    '_';
	}
	*q = '\0';
	if (object)
		o->olen = len;
}

/* One statement, continuations joined: s is NUL-terminated. */
static int
statement(struct obj *o, char *s, char *err, size_t n)
{
	static const char *const kw[OBJ_OTHER] = {
		"vt", "vn", "vp", "s", "usemtl", "mtllib", "l", "p"
	};
	char *p = s, *w;
	size_t len;
	int k;

	while (is_blank((unsigned char)*p))
		p++;
	if (*p == '#') {
		o->ignored[OBJ_COMMENT]++;
		return 0;
	}
	if ((len = next_word(&p, &w)) == 0)
		return 0;
	if (len == 1 && w[0] == 'v')
		return vertex(o, p, err, n);
	if (len == 1 && w[0] == 'f')
		return face(o, p, err, n);
	if (len == 1 && (w[0] == 'o' || w[0] == 'g')) {
		set_name(o, w[0] == 'o', p);
		return 0;
	}
	for (k = 0; k < OBJ_OTHER; k++)
		if (strlen(kw[k]) == len && memcmp(kw[k], w, len) == 0)
			break;
	if (k == OBJ_VT)
		o->nvt++;
	else if (k == OBJ_VN)
		o->nvn++;
	o->ignored[k]++;
	return 0;
}

int
obj_line(struct obj *o, char *s, size_t len, long lineno, char *err,
    size_t n)
{
	int cont;

	assert(s != NULL && s[len] == '\0' && len <= o->max_line);
	assert(lineno > 0 && o->name != NULL);
	while (len > 0 && s[len - 1] == '\r')
		len--;
	s[len] = '\0';
	cont = len > 0 && s[len - 1] == '\\';
	if (cont)
		s[len - 1] = ' ';
	if (!o->joining && !cont) {
		o->line = lineno;
		return statement(o, s, err, n);
	}
	if (!o->joining) {
		o->line = lineno;
		o->njoin = 0;
		o->joining = 1;
	}
	if (len > o->max_line - o->njoin)
		return fail(err, n, "a statement continued to line %ld is "
		    "longer than %zu bytes (RAYCALC_MAX_LINE sets the limit)",
		    lineno, o->max_line);
	memcpy(o->join + o->njoin, s, len);
	o->njoin += len;
	o->join[o->njoin] = '\0';
	if (cont)
		return 0;
	o->joining = 0;
	return statement(o, o->join, err, n);
}

int
obj_end(struct obj *o, char *err, size_t n)
{
	if (!o->joining)
		return 0;
	o->joining = 0;
	return statement(o, o->join, err, n);
}
