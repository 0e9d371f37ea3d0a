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
 * callback's own test is in double (the sphere's quadratic, Moller-
 * Trumbore for a triangle): only the count is the point, its time is
 * not Embree's (bench_embree.c times Embree's own primitives).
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

static double
dot(const double *a, const double *b)
{
	return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

static void
cross(const double *a, const double *b, double *c)
{
	c[0] = a[1] * b[2] - a[2] * b[1];
	c[1] = a[2] * b[0] - a[0] * b[2];
	c[2] = a[0] * b[1] - a[1] * b[0];
}

/* The nearest t of the ray o + t d on primitive p within [lo, hi], or
   NAN. */
static double
hit_t(const struct sprim *p, const double *o, const double *d, double lo,
    double hi)
{
	double e1[3], e2[3], s[3], q[3], h[3], a, f, u, v, t, b, c, disc, r;
	int k;

	if (p->kind == 's') {
		for (k = 0; k < 3; k++)
			s[k] = o[k] - p->v[k];
		a = dot(d, d);
		b = dot(d, s);
		c = dot(s, s) - p->v[3] * p->v[3];
		if ((disc = b * b - a * c) < 0)
			return NAN;
		r = -(b + copysign(sqrt(disc), b));
		t = r / a;
		u = r != 0 ? c / r : t;
		if (t > u) {
			v = t;
			t = u;
			u = v;
		}
		return t >= lo && t <= hi ? t : u >= lo && u <= hi ? u : NAN;
	}
	for (k = 0; k < 3; k++) {
		e1[k] = p->v[3 + k] - p->v[k];
		e2[k] = p->v[6 + k] - p->v[k];
		s[k] = o[k] - p->v[k];
	}
	cross(d, e2, h);
	if ((a = dot(e1, h)) == 0)
		return NAN;
	f = 1 / a;
	u = f * dot(s, h);
	cross(s, e1, q);
	v = f * dot(d, q);
	t = f * dot(e2, q);
	return u >= 0 && v >= 0 && u + v <= 1 && t >= lo && t <= hi ? t : NAN;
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
