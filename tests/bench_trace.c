/*
 * bench_trace.c: raycalc's tree on its own, as bench_embree.c times
 * Embree's: the scene read by raycalc's reader (cli/scene.h), the rays
 * by the benchmark's (scene_io.h), and the clock around the loop of
 * nearest-hit queries alone, so that a ray's time holds no reading of
 * its line and no writing of its answer (raycalc scene --batch's do: a
 * few tenths of a microsecond, more for a hit, whose four numbers are
 * written).  Built by tests/bench_scene.sh from build/'s objects.
 *
 *	bench_trace SCENE RAYS
 *
 * stdout: "t line" (%.17g) or "miss" per ray, as brute_scene prints
 * them (the line of a mesh's triangle is the mesh's f line); stderr,
 * one line: the CPU seconds of the tracing and the microseconds a ray.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include "cli.h"
#include "scene.h"
#include "scene_io.h"

/* scene_main's --version (main.c, beside main()): never asked here. */
void
cli_version(void)
{
	abort();
}

static double
cpu_s(void)
{
	struct timespec ts;

	clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
	return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

int
main(int argc, char **argv)
{
	struct scene_answer *a;
	struct input base;
	struct scene *sc;
	struct sray *r;
	rc_ray ray;
	size_t nr, k;
	double t0, t1;
	const char *name;
	long line;
	int prim;
	rc_geom g;

	(void)sio_scene;	/* scene_io.h's: raycalc's reader reads it */
	if (argc != 3) {
		fprintf(stderr, "usage: bench_trace SCENE RAYS\n");
		return 2;
	}
	r = sio_rays(argv[2], (size_t)-1, &nr);
	memset(&base, 0, sizeof base);
	if ((sc = scene_new(1000000000, NULL)) == NULL ||
	    (a = calloc(nr + 1, sizeof *a)) == NULL) {
		fprintf(stderr, "bench_trace: out of memory\n");
		return 2;
	}
	if (scene_read(sc, argv[1], &base, RC_METHOD_STABLE) != 0) {
		fprintf(stderr, "bench_trace: %s\n", scene_error(sc));
		return 2;
	}
	t0 = cpu_s();
	for (k = 0; k < nr; k++) {
		rc_ray_init(&ray, r[k].o, r[k].d, 3);
		if (scene_trace(sc, &ray, RC_METHOD_STABLE, SCENE_NEAREST,
		    &a[k]) != 0) {
			fprintf(stderr, "bench_trace: %s\n", scene_error(sc));
			return 2;
		}
	}
	t1 = cpu_s();
	for (k = 0; k < nr; k++)
		if (a[k].prim < 0)
			puts("miss");
		else if (scene_prim(sc, a[k].prim, &prim, &g, &line,
		    &name) == 0)
			printf("%.17g %ld\n", a[k].t, line);
	fprintf(stderr, "raycalc: trace %.3f s (%.3f us a ray, %zu rays)\n",
	    t1 - t0, nr ? 1e6 * (t1 - t0) / (double)nr : 0, nr);
	scene_free(sc);
	free(a);
	free(r);
	return 0;
}
