/*
 * scene.h: the scene reader and its hierarchy (scene.c), for raycalc
 * scene and for tests/fuzz/fuzz_scene.c.
 *
 * Reading a scene returns its failure instead of exiting, so that a
 * fuzzer may feed it any bytes and free what was read: the message is
 * the one line that raycalc scene prints after "raycalc: " before it
 * exits with status 2 (cli_die), cut as cli_die cuts it.  Nothing here
 * prints or exits.
 */
#ifndef SCENE_H
#define SCENE_H

#include <stddef.h>

#include "raycalc.h"

struct scene;
struct input;

/*
 * What the reader asks of its surroundings: open, a file descriptor of
 * the scene file or a mesh line's OBJ file to read (scene_read closes
 * it), or -1 with errno set; line_max, the longest line it may take,
 * asked when the first file is read.  raycalc's are open(2) and
 * line_max() (RAYCALC_MAX_LINE: a bad value exits there, as every
 * limit of the environment does); the fuzzer serves its input and no
 * file.
 */
struct scene_io {
	int	(*open)(void *arg, const char *path);
	size_t	(*line_max)(void *arg);
	void	*arg;
};

/* A new empty scene of at most max primitives, read through io (NULL:
   raycalc's); NULL when out of memory. */
struct scene *scene_new(int max, const struct scene_io *io);
void	scene_free(struct scene *sc);

/*
 * Read the scene file (as named in messages; "-" is standard input, and
 * a name ending in .obj, any case, is a Wavefront OBJ mesh, the whole
 * scene), every line checked with the command line's o and d in base
 * (either may be missing) and method, then build its hierarchy: 0, or
 * -1 with the message in scene_error.  Once only on a scene.
 */
int	scene_read(struct scene *sc, const char *file,
	    const struct input *base, int method);
const char *scene_error(const struct scene *sc);

/* The number of primitives, and their dimension (2 or 3; 0 while
   the scene is empty). */
int	scene_size(const struct scene *sc);
int	scene_dim(const struct scene *sc);

/*
 * Primitive i (0 <= i < scene_size) as its kind (enum rc_prim), its
 * numbers, its line of the file and its name (NULL for none; a mesh
 * triangle's is valid until the next call): 0, or -1 when out of
 * memory (scene_error).
 */
int	scene_prim(struct scene *sc, int i, int *prim, rc_geom *g,
	    long *line, const char **name);

/* The tree's invariants (the counts, each bounded primitive once in
   the leaves, every box holding what is under it, the names ending
   inside their store): NULL, or the first one broken. */
const char *scene_check(const struct scene *sc);

/* The queries of raycalc scene: the nearest hit in the ray's interval,
   the first found (--any), every intersection of the line (--all). */
enum scene_query { SCENE_NEAREST, SCENE_ANY, SCENE_ALL };

struct scene_answer {
	int hit;	/* a hit in the ray's interval */
	int prim;	/* the nearest hit's primitive (--any: the first
			   found), or -1; -1 for SCENE_ALL */
	double t;	/* the nearest hit's t (SCENE_NEAREST) */
	int tested;	/* primitives whose kernel ran */
	int nall;	/* SCENE_ALL: intersections at any t */
};

/* One query through the tree, as raycalc scene makes it: 0, or -1 when
   a kernel failed (scene_error). */
int	scene_trace(struct scene *sc, const rc_ray *ray, int method,
	    enum scene_query q, struct scene_answer *a);

#endif
