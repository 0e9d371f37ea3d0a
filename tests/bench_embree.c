/*
 * bench_embree.c: the scene benchmark's comparison (issue 14): Embree 3
 * (Debian's libembree-dev), on one thread, on the same scene and rays as
 * raycalc's "scene FILE --batch --brief".  Built by tests/bench_scene.sh
 * only when Embree is installed; raycalc itself never uses it.
 *
 *	bench_embree SCENE RAYS
 *
 * Spheres are Embree's RTC_GEOMETRY_TYPE_SPHERE_POINT (true spheres),
 * triangles one RTC_GEOMETRY_TYPE_TRIANGLE mesh with a vertex per corner
 * (a soup; what raycalc stores too).  Embree computes in float, so its t
 * is compared with raycalc's to a relative 1e-4 by the script, and a
 * ray near a silhouette may be a hit for one and a miss for the other.
 *
 * stdout: "t line" (%.9g) or "miss" per ray; stderr, one line: the CPU
 * seconds of reading, building and tracing, each and in all, and the
 * microseconds a ray of the tracing.  The answers are kept and printed
 * after the rays, so that the tracing's clock holds Embree's work alone
 * (raycalc's time a ray also reads the ray's line and writes its
 * answer: a constant, of a few tenths of a microsecond).
 */
#define _POSIX_C_SOURCE 200809L	/* clock_gettime under -std=c11 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include <embree3/rtcore.h>

#include "scene_io.h"

static double
cpu_s(void)
{
	struct timespec ts;

	clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
	return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static void
fail(const char *what)
{
	fprintf(stderr, "bench_embree: %s\n", what);
	exit(2);
}

/* One function in the order of what is timed (read, build, trace, then
   the answers printed), so that each clock reading sits between two
   phases in plain sight. */
int
main(int argc, char **argv)
{
	struct sprim *p;
	struct sray *r;
	size_t np, nr, ns = 0, nt = 0, i, k, is = 0, it = 0;
	size_t *line_s, *line_t, *ans;
	float *tans;
	double t0, t1, t2, t3;
	RTCDevice dev;
	RTCScene sc;
	RTCGeometry gs = NULL, gt = NULL;
	unsigned ids = RTC_INVALID_GEOMETRY_ID, idt = RTC_INVALID_GEOMETRY_ID;
	struct RTCIntersectContext ctx;

	if (argc != 3) {
		fprintf(stderr, "usage: bench_embree SCENE RAYS\n");
		return 2;
	}
	t0 = cpu_s();
	p = sio_scene(argv[1], &np);
	r = sio_rays(argv[2], (size_t)-1, &nr);
	t1 = cpu_s();
	for (i = 0; i < np; i++) {
		ns += p[i].kind == 's';
		nt += p[i].kind == 't';
	}
	line_s = malloc((ns + 1) * sizeof *line_s);
	line_t = malloc((nt + 1) * sizeof *line_t);
	ans = malloc((nr + 1) * sizeof *ans);
	tans = malloc((nr + 1) * sizeof *tans);
	if (line_s == NULL || line_t == NULL || ans == NULL || tans == NULL)
		fail("out of memory");
	/* one thread: the comparison is per core */
	if ((dev = rtcNewDevice("threads=1")) == NULL)
		fail("rtcNewDevice failed");
	sc = rtcNewScene(dev);
	if (ns) {
		float *v;

		gs = rtcNewGeometry(dev, RTC_GEOMETRY_TYPE_SPHERE_POINT);
		v = rtcSetNewGeometryBuffer(gs, RTC_BUFFER_TYPE_VERTEX, 0,
		    RTC_FORMAT_FLOAT4, 4 * sizeof(float), ns);
		if (v == NULL)
			fail("no sphere buffer");
		for (i = 0; i < np; i++)
			if (p[i].kind == 's') {
				for (k = 0; k < 4; k++)
					v[4 * is + k] = (float)p[i].v[k];
				line_s[is++] = (size_t)p[i].line;
			}
		rtcCommitGeometry(gs);
		ids = rtcAttachGeometry(sc, gs);
	}
	if (nt) {
		float *v;
		unsigned *ix;

		gt = rtcNewGeometry(dev, RTC_GEOMETRY_TYPE_TRIANGLE);
		v = rtcSetNewGeometryBuffer(gt, RTC_BUFFER_TYPE_VERTEX, 0,
		    RTC_FORMAT_FLOAT3, 3 * sizeof(float), 3 * nt);
		ix = rtcSetNewGeometryBuffer(gt, RTC_BUFFER_TYPE_INDEX, 0,
		    RTC_FORMAT_UINT3, 3 * sizeof(unsigned), nt);
		if (v == NULL || ix == NULL)
			fail("no triangle buffers");
		for (i = 0; i < np; i++)
			if (p[i].kind == 't') {
				for (k = 0; k < 9; k++)
					v[9 * it + k] = (float)p[i].v[k];
				for (k = 0; k < 3; k++)
					ix[3 * it + k] = (unsigned)(3 * it + k);
				line_t[it++] = (size_t)p[i].line;
			}
		rtcCommitGeometry(gt);
		idt = rtcAttachGeometry(sc, gt);
	}
	rtcCommitScene(sc);
	t2 = cpu_s();
	rtcInitIntersectContext(&ctx);
	for (k = 0; k < nr; k++) {
		struct RTCRayHit rh;

		rh.ray.org_x = (float)r[k].o[0];
		rh.ray.org_y = (float)r[k].o[1];
		rh.ray.org_z = (float)r[k].o[2];
		rh.ray.dir_x = (float)r[k].d[0];
		rh.ray.dir_y = (float)r[k].d[1];
		rh.ray.dir_z = (float)r[k].d[2];
		rh.ray.tnear = 0;
		rh.ray.tfar = INFINITY;
		rh.ray.mask = (unsigned)-1;
		rh.ray.time = 0;
		rh.ray.flags = 0;
		rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
		rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
		rtcIntersect1(sc, &ctx, &rh);
		tans[k] = rh.ray.tfar;
		ans[k] = rh.hit.geomID == RTC_INVALID_GEOMETRY_ID ? 0 :
		    rh.hit.geomID == ids ? line_s[rh.hit.primID] :
		    rh.hit.geomID == idt ? line_t[rh.hit.primID] : 0;
	}
	t3 = cpu_s();
	for (k = 0; k < nr; k++)
		if (ans[k] == 0)
			puts("miss");
		else
			printf("%.9g %zu\n", tans[k], ans[k]);
	fprintf(stderr, "embree: read %.3f s, build %.3f s, trace %.3f s "
	    "(%.3f us a ray), total %.3f s (%zu primitives, %zu rays)\n",
	    t1 - t0, t2 - t1, t3 - t2, nr ? 1e6 * (t3 - t2) / (double)nr : 0,
	    t3 - t0, np, nr);
	if (gs)
		rtcReleaseGeometry(gs);
	if (gt)
		rtcReleaseGeometry(gt);
	rtcReleaseScene(sc);
	rtcReleaseDevice(dev);
	free(line_s);
	free(line_t);
	free(ans);
	free(tans);
	free(p);
	free(r);
	return 0;
}
