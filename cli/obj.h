/*
 * obj.h: the Wavefront OBJ reader of scenes (obj.c; raycalc(1), SCENES).
 *
 * The reader is fed one physical line at a time and does no I/O of its
 * own, so that the scene code owns the file (its line reader, its
 * limits, its messages) and a fuzzer can feed it bytes.  It keeps the
 * vertices, fan-triangulates each face and hands every triangle to the
 * caller; everything else is counted and ignored.
 */
#ifndef OBJ_H
#define OBJ_H

#include <stddef.h>

/* The statements counted and ignored, in the order they are reported. */
enum obj_kind {
	OBJ_VT, OBJ_VN, OBJ_VP, OBJ_S, OBJ_USEMTL, OBJ_MTLLIB, OBJ_L, OBJ_P,
	OBJ_OTHER,		/* any other keyword (cstype, curv, mg, ...) */
	OBJ_COMMENT,		/* a line that is only a '#' comment */
	OBJ_NKIND
};

/* The kinds' names as reported ("vt", ..., "other", "comment"). */
extern const char *const obj_kind_names[OBJ_NKIND];

struct obj;

/*
 * A triangle of a face: vi[0..2] are 0-based indices into o->v (the
 * face's first vertex, then two consecutive ones: the fan v1, vi, vi+1);
 * o->name, o->ntris and o->line say what and where it is.  0, or -1
 * with a message in err (the reader then returns -1 with it).
 */
typedef int (*obj_tri_fn)(void *arg, const struct obj *o, const long *vi,
    char *err, size_t n);

struct obj {
	/* Set by the caller (obj_init): */
	long max_vertices;	/* one more is an error */
	size_t max_line;	/* a statement, continuations joined */
	obj_tri_fn tri;
	void *arg;

	/* What was read: */
	double (*v)[3];		/* the vertices, x y z (a w is dropped) */
	long nv, capv;
	long nvt, nvn;		/* vt and vn seen: range of a face's indices */
	long nfaces, ntris;	/* ntris: the number of the latest triangle */
	long ignored[OBJ_NKIND];
	/*
	 * The name of the faces that follow: "OBJECT.GROUP", "OBJECT",
	 * "GROUP" or "" (o sets the object and ends the group; g sets
	 * the group), NUL-terminated; bytes other than letters, digits,
	 * '_', '-' and '.' are written as '_'.
	 */
	char *name;
	size_t olen;		/* the object's part of name */
	long line;		/* first physical line of the statement */

	/* A statement continued by a backslash at the end of its line: */
	char *join;
	size_t njoin;
	int joining;
};

/* o ready for its first line: 0, or -1 when out of memory. */
int	obj_init(struct obj *o, long max_vertices, size_t max_line,
	    obj_tri_fn tri, void *arg);
void	obj_free(struct obj *o);

/*
 * Physical line lineno (1-based), s[0..len-1] without its newline
 * (NUL-terminated, at most max_line bytes, and s may be written to):
 * 0, or -1 with a one-line message in err, to be shown after
 * "FILE:o->line: ".  After -1 the reader is only to be freed.
 */
int	obj_line(struct obj *o, char *s, size_t len, long lineno, char *err,
	    size_t n);

/* The end of the input (a statement left continued is read now): 0 or
   -1 as obj_line. */
int	obj_end(struct obj *o, char *err, size_t n);

#endif
