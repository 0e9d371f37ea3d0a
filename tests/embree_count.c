/*
 * embree_count.c: how many primitives Embree's tree hands a ray, on the
 * scene benchmark's scenes and rays (tests/bench_scene.sh, COUNT=1), to
 * set beside raycalc's own count (cc -DRAYCALC_SCENE_STATS: "item
 * boxes" a ray, the primitives of the leaves it reaches).  Embree 3's
 * release build counts no node visits, so the primitives are given to
 * it as user geometry (RTC_GEOMETRY_TYPE_USER: their boxes, and an
 * intersection callback that counts its calls): its builder and
 * traversal then call back once for each primitive of each leaf a ray
 * reaches, nearest first, with tfar cut at the nearest hit so far.  The
 * callback's own test is the library's kernel (link build/libraycalc.a):
 * only the count is the point, its time is not Embree's (bench_embree.c
 * times Embree's own primitives).
 *
 *	embree_count SCENE RAYS
 *
 * stdout, one line: primitives, rays, the primitives reached a ray and
 * the fraction of the rays that hit.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include <embree3/rtcore.h>

#include "raycalc.h"
#include "scene_io.h"

static unsigned long long calls;

static void
bounds(const struct RTCBoundsFunctionArguments *a)
{
	const struct sprim *p = (const struct sprim *)a->geometryUserPtr +
	    a->primID;
	struct RTCBounds *b = a->bounds_o;
	float lo[3], hi[3];
	int k, v;

	for (k = 0; k < 3; k++) {
		if (p->kind == 's') {
			lo[k] = (float)(p->v[k] - p->v[3]);
			hi[k] = (float)(p->v[k] + p->v[3]);
		} else {
			lo[k] = hi[k] = (float)p->v[k];
			for (v = 1; v < 3; v++) {
				lo[k] = fminf(lo[k], (float)p->v[3 * v + k]);
				hi[k] = fmaxf(hi[k], (float)p->v[3 * v + k]);
			}
		}
		/* a float's rounding, outward */
		lo[k] = nextafterf(lo[k], -INFINITY);
		hi[k] = nextafterf(hi[k], INFINITY);
	}
	b->lower_x = lo[0];
	b->lower_y = lo[1];
	b->lower_z = lo[2];
	b->upper_x = hi[0];
	b->upper_y = hi[1];
	b->upper_z = hi[2];
}

/* The nearest t of the ray o + t d on primitive p within [lo, hi], or
   NAN: the library's own kernels (the default method), as
   brute_scene.c uses them. */
static double
hit_t(const struct sprim *p, const double *o, const double *d, double lo,
    double hi)
{
	rc_ray ray;
	rc_result res;
	int st;

	rc_ray_init(&ray, o, d, 3);
	ray.tmin = lo;
	ray.tmax = hi;
	if (p->kind == 's') {
		rc_sphere sp = { { p->v[0], p->v[1], p->v[2] }, p->v[3] };

		st = rc_ray_sphere(&ray, &sp, RC_NEED_T, RC_METHOD_STABLE, &res);
	} else {
		rc_triangle tr = { { p->v[0], p->v[1], p->v[2] },
		    { p->v[3], p->v[4], p->v[5] }, { p->v[6], p->v[7], p->v[8] } };

		st = rc_ray_triangle(&ray, &tr, RC_NEED_T, RC_METHOD_STABLE,
		    &res);
	}
	return st == RC_OK && res.hit ? res.hits[res.nearest].t : NAN;
}

static void
intersect(const struct RTCIntersectFunctionNArguments *a)
{
	const struct sprim *p = (const struct sprim *)a->geometryUserPtr +
	    a->primID;
	struct RTCRayHit *rh = (struct RTCRayHit *)a->rayhit;
	double o[3], d[3], t;

	if (a->N != 1 || !a->valid[0])
		return;
	calls++;
	o[0] = rh->ray.org_x;
	o[1] = rh->ray.org_y;
	o[2] = rh->ray.org_z;
	d[0] = rh->ray.dir_x;
	d[1] = rh->ray.dir_y;
	d[2] = rh->ray.dir_z;
	t = hit_t(p, o, d, rh->ray.tnear, rh->ray.tfar);
	if (isnan(t))
		return;
	rh->ray.tfar = (float)t;
	rh->hit.geomID = a->geomID;
	rh->hit.primID = a->primID;
	rh->hit.Ng_x = rh->hit.Ng_y = 0;
	rh->hit.Ng_z = 1;
	rh->hit.u = rh->hit.v = 0;
	rh->hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
}

int
main(int argc, char **argv)
{
	struct RTCIntersectContext ctx;
	struct sprim *p;
	struct sray *r;
	size_t np, nr, k, hits = 0;
	RTCDevice dev;
	RTCScene sc;
	RTCGeometry g;

	if (argc != 3) {
		fprintf(stderr, "usage: embree_count SCENE RAYS\n");
		return 2;
	}
	p = sio_scene(argv[1], &np);
	r = sio_rays(argv[2], (size_t)-1, &nr);
	if ((dev = rtcNewDevice("threads=1")) == NULL) {
		fprintf(stderr, "embree_count: rtcNewDevice failed\n");
		return 2;
	}
	sc = rtcNewScene(dev);
	g = rtcNewGeometry(dev, RTC_GEOMETRY_TYPE_USER);
	rtcSetGeometryUserPrimitiveCount(g, (unsigned)np);
	rtcSetGeometryUserData(g, p);
	rtcSetGeometryBoundsFunction(g, bounds, NULL);
	rtcSetGeometryIntersectFunction(g, intersect);
	rtcCommitGeometry(g);
	rtcAttachGeometry(sc, g);
	rtcCommitScene(sc);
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
		hits += rh.hit.geomID != RTC_INVALID_GEOMETRY_ID;
	}
	printf("%zu primitives, %zu rays: %.2f primitives reached a ray, "
	    "%.1f%% hit\n", np, nr, nr ? (double)calls / (double)nr : 0,
	    nr ? 100.0 * (double)hits / (double)nr : 0);
	rtcReleaseGeometry(g);
	rtcReleaseScene(sc);
	rtcReleaseDevice(dev);
	free(p);
	free(r);
	return 0;
}
