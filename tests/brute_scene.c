/*
 * brute_scene.c: the nearest hit of each ray by a loop over every
 * primitive, no tree (issue 14: "answers equal a brute-force loop on
 * every ray of the benchmark scenes").  tests/bench_scene.sh compares
 * its lines with raycalc's "scene FILE --batch --brief".
 *
 *	brute_scene SCENE RAYS [N]
 *
 * For each of the first N rays (all by default) one line: "t line" of
 * the nearest hit with t >= 0, the smallest t and, among equal t, the
 * first line; "miss" when there is none.  t is printed with %.17g.  The
 * kernels are the library's (stable method, RC_NEED_T), as raycalc's
 * scene mode calls them; the tree is what is checked.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "../lib/raycalc.h"
#include "scene_io.h"

int
main(int argc, char **argv)
{
	struct sprim *p;
	struct sray *r;
	size_t np, nr, i, k;

	if (argc < 3 || argc > 4) {
		fprintf(stderr, "usage: brute_scene SCENE RAYS [N]\n");
		return 2;
	}
	p = sio_scene(argv[1], &np);
	r = sio_rays(argv[2], argc == 4 ? (size_t)strtoul(argv[3], NULL, 10) :
	    (size_t)-1, &nr);
	for (k = 0; k < nr; k++) {
		rc_ray ray;
		double best = INFINITY;
		int line = 0;

		rc_ray_init(&ray, r[k].o, r[k].d, 3);
		for (i = 0; i < np; i++) {
			rc_result res;
			int st;

			if (p[i].kind == 's') {
				rc_sphere s = { { p[i].v[0], p[i].v[1],
				    p[i].v[2] }, p[i].v[3] };

				st = rc_ray_sphere(&ray, &s, RC_NEED_T,
				    RC_METHOD_STABLE, &res);
			} else {
				rc_triangle t;
				int j;

				for (j = 0; j < 3; j++) {
					t.A[j] = p[i].v[j];
					t.B[j] = p[i].v[3 + j];
					t.C[j] = p[i].v[6 + j];
				}
				st = rc_ray_triangle(&ray, &t, RC_NEED_T,
				    RC_METHOD_STABLE, &res);
			}
			/* a degenerate triangle is refused by raycalc's
			   reader too: the scene script makes none */
			if (st != RC_OK) {
				fprintf(stderr, "brute_scene: line %d: %s\n",
				    p[i].line, rc_strerror(st));
				return 2;
			}
			if (res.hit && res.hits[res.nearest].t < best) {
				best = res.hits[res.nearest].t;
				line = p[i].line;
			}
		}
		if (line)
			printf("%.17g %d\n", best, line);
		else
			printf("miss\n");
	}
	free(p);
	free(r);
	return 0;
}
