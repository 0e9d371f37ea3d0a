/*
 * bench.c: raycalc bench [--quick] [--json] [--svg=FILE] [--primitive=NAME]
 *
 * Error against run time, measured in one run, for every ray primitive
 * and every method the CLI accepts for it (method_ok(), so the bench and
 * the CLI run the same kernels), and for "bare": the textbook formulas as
 * plain functions with nothing around them, the floor that the library's
 * validation, result struct and certified answers are measured against.
 *
 * Inputs are pre-generated per (primitive, input family) from fixed seeds
 * (xorshift64), so every run measures the same cases.  Families: "well"
 * (random well-conditioned exercises) and the stiff ones of
 * tests/test_stiff.c: far, surface (origin on or next to the surface),
 * huge, tiny, grazing, zerodir (zero direction components), and for the
 * triangle edges, vertices and needle, for the cylinder capped.
 *
 * Rows: one per (primitive, method, family, need).  On the well family
 * every method and bare is run for each need (hit: RC_NEED_HIT, the
 * verdict; t: RC_NEED_T, the nearest front hit; everything:
 * RC_NEED_EVERYTHING less RC_NEED_STEPS, every field of every hit with
 * its error bound but not the derivation, which only the CLI's
 * explanation needs; for bare the t, point and normal); on the stiff
 * families every method for need t.  The rows of the default method carry
 * the fraction of the family's cases whose result has RC_FLAG_FALLBACK.
 *
 * Time: ns of the thread's CPU time per call (time slices given to other
 * programs do not count), the median of 15 batches of 5e4 calls (5 of 1e4
 * with --quick) over the family's first NTIME cases.  Every batch visits them
 * in the order of one precomputed stream of BENCH_NSTREAM random indices
 * (concatenated random permutations, seeded apart from the cases), so
 * the branch predictor cannot learn the hit/miss pattern as it would a
 * short cycle.  Each result goes to a volatile bench_sink; the kernels, the
 * library's and bare's alike, are called through pointers the compiler
 * cannot see through, so none is inlined into its loop.  The same loop
 * without the call (same stream, same data) is timed in every repetition
 * and its median subtracted (shown as ns_loop).  The rows of a family are
 * timed round robin, each repetition once each, so that a change of the
 * machine's load moves the rows of a ratio together.
 *
 * Error: against the __float128 reference of cli/ref.c (the stiff tests'
 * one).  A case the reference calls ill-conditioned (or whose t is beyond
 * the double range) is skipped.  The verdict compared is "hit": a hit with
 * t >= 0 exists; a wrong one is a false hit or a false miss and has no
 * ulp error.  Otherwise, when there is a hit and the need has a t, the
 * error of the nearest front t is |t - ref| / ulp(ref) with
 * ulp(x) = nextafter(|x|, inf) - |x| of the reference rounded to double,
 * computed in __float128 and capped at 2^53 (no correct digit left).
 * Percentiles are nearest-rank.  Without __float128 every error column
 * is null (JSON) or n/a (table).
 */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/utsname.h>
#include <time.h>

#include "cli.h"
#include "num.h"
#include "out.h"
#include "jw.h"
#include "ref.h"
#include "prim.h"
#include "bench.h"

#define ULP_CAP 0x1p53		/* an error of 2^53 ulp leaves no digit */
#define NTIME 512		/* the cases a timing batch visits */
#define STREAM_SEED 0x5ca7	/* not a family's (prim * 100 + fam + 1) */
#define NX 16			/* doubles per flattened case: o, d, the rest */

/* ------------------------------------------------------------------ */
/* Cases and families */


const char *const bench_fam_names[F_NFAM] = {
	"well", "far", "surface", "huge", "tiny", "grazing", "zerodir",
	"edges", "vertices", "needle", "capped", "open"
};

/* Families per primitive, -1 terminated. */
static const int fams_sphere[] = { F_WELL, F_FAR, F_SURFACE, F_HUGE, F_TINY,
	F_GRAZING, F_ZERODIR, -1 };
static const int fams_plane[] = { F_WELL, F_FAR, F_SURFACE, F_HUGE, F_TINY,
	F_GRAZING, F_ZERODIR, -1 };
static const int fams_triangle[] = { F_WELL, F_FAR, F_HUGE, F_TINY,
	F_GRAZING, F_EDGES, F_VERTICES, F_NEEDLE, F_ZERODIR, -1 };
static const int fams_box[] = { F_WELL, F_FAR, F_SURFACE, F_HUGE, F_TINY,
	F_GRAZING, F_ZERODIR, -1 };
static const int fams_cylinder[] = { F_WELL, F_FAR, F_SURFACE, F_HUGE,
	F_TINY, F_GRAZING, F_ZERODIR, F_CAPPED, F_OPEN, -1 };

/* The benchmarked primitives (those of the table with bench hooks), in
   the table's order, which the output lists them in: bench_main fills it. */
static int bench_prims[RC_NPRIM];
static int NBPRIM;

/* ------------------------------------------------------------------ */
/* Random vectors (the generator is ref.c's, shared with test_stiff) */


/* a grazing s: 1 -+ 2^-10 .. 2^-50 */
static double
graze_s(int k)
{
	double e = ldexp(1, -(10 + (int)(ref_xs64() % 41)));

	return k & 1 ? 1 + e : 1 - e;
}

void
bench_mkray(rc_ray *ray, const double o[3], const double d[3])
{
	memset(ray, 0, sizeof *ray);
	memcpy(ray->o, o, sizeof ray->o);
	memcpy(ray->d, d, sizeof ray->d);
	ray->dim = 3;
	ray->tmax = INFINITY;
}

/* ------------------------------------------------------------------ */
/* Generators: case k of a family */

static void
base_sphere(double s, double o[3], double d[3], double c[3], double *r)
{
	double u[3], dist;
	int i;

	ref_unitvec(c);
	ref_scale3(c, ref_urange(0, 2));
	*r = ref_urange(0.5, 2);
	dist = *r * ref_urange(1.5, 6);
	ref_unitvec(u);
	for (i = 0; i < 3; i++)
		o[i] = c[i] + dist * u[i];
	ref_aim(o, c, *r, s, d);
	ref_scale3(d, ref_urange(0.5, 2));
}

/*
 * Case k of family fam for the sphere (one switch over the families,
 * each a few lines: as gen_cylinder, a table of recipes rather than one
 * long computation).
 */
static void
gen_sphere(int fam, int k, struct bcase *bc)
{
	static const double huge[] = {1e200, 1e250, 1e300, 0x1p1000};
	static const double tiny[] = {1e-10, 1e-50, 1e-100, 1e-200};
	double o[3], d[3], c[3], u[3], r = 1;
	int i, ax;

	switch (fam) {
	case F_FAR: {	/* unit sphere 1e4..1e16 away, aimed at the rim */
		double R = pow(10, 4 + k % 13);
		ref_unitvec(o);
		ref_unitvec(u);
		for (i = 0; i < 3; i++)
			c[i] = o[i] + R * u[i];
		ref_aim(o, c, 1, ref_pick_s(k), d);
		ref_normalize(d);
		break;
	}
	case F_SURFACE:
		if (k % 2 == 0) {	/* origin rounded onto a huge sphere */
			r = k % 4 ? 1e12 : 0x1p60;
			ref_unitvec(c);
			ref_scale3(c, ref_urange(0, 1e3));
			ref_unitvec(o);
			ref_scale3(o, r);
			for (i = 0; i < 3; i++)
				o[i] += c[i];
			ref_unitvec(d);
		} else {	/* exactly on it, or a few units off */
			r = ldexp(1, 10 + (k / 2) % 40);
			ax = (k / 2) % 3;
			ref_set3(c, 0, 0, 0);
			ref_set3(o, 0, 0, 0);
			o[ax] = r + (double)((k / 6) % 8);
			ref_unitvec(d);
			d[ax] = -fabs(d[ax]) - 0.25;
		}
		break;
	case F_HUGE:
		base_sphere(ref_pick_s(k), o, d, c, &r);
		ref_scale3(o, huge[k % 4]);
		ref_scale3(c, huge[k % 4]);
		r *= huge[k % 4];
		break;
	case F_TINY: {	/* tiny spheres near 0, rays from distance 1 */
		double th = ref_urange(0, 6.283185307179586), s = ref_pick_s(k);
		r = tiny[(k / 4) % 4];
		ax = k % 3;
		ref_unitvec(c);
		ref_scale3(c, r * ref_urange(0, 3));
		ref_set3(o, 0, 0, 0);
		o[ax] = (k & 4 ? -1 : 1) * ref_urange(1, 2);
		for (i = 0; i < 3; i++)
			d[i] = c[i] - o[i];
		d[(ax + 1) % 3] += r * s * cos(th);
		d[(ax + 2) % 3] += r * s * sin(th);
		break;
	}
	case F_GRAZING:
		base_sphere(graze_s(k), o, d, c, &r);
		break;
	case F_ZERODIR: {	/* axis-parallel rays (+0 and -0 components) */
		double th = ref_urange(0, 6.283185307179586), s = ref_pick_s(k);
		double z = k & 8 ? -0.0 : 0.0;
		ax = k % 3;
		ref_unitvec(c);
		ref_scale3(c, ref_urange(0, 2));
		r = ref_urange(0.5, 2);
		memcpy(o, c, sizeof o);
		o[ax] -= (k & 4 ? -1 : 1) * r * ref_urange(1.5, 6);
		o[(ax + 1) % 3] += r * s * cos(th);
		o[(ax + 2) % 3] += r * s * sin(th);
		ref_set3(d, z, z, z);
		d[ax] = (k & 4 ? -1 : 1) * ref_urange(0.5, 2);
		break;
	}
	default:
		base_sphere(ref_pick_s(k), o, d, c, &r);
		break;
	}
	bench_mkray(&bc->ray, o, d);
	memcpy(bc->g.sphere.c, c, sizeof bc->g.sphere.c);
	bc->g.sphere.r = r;
}

static void
gen_plane(int fam, int k, struct bcase *bc)
{
	double n[3], o[3], d[3], p[3], D;
	int i;

	ref_unitvec(n);
	ref_scale3(n, ref_urange(0.5, 2));
	ref_unitvec(o);
	ref_scale3(o, ref_urange(0, 5));
	ref_unitvec(p);
	ref_scale3(p, ref_urange(0, 2));
	ref_unitvec(d);
	switch (fam) {
	case F_FAR:
		ref_scale3(o, pow(10, ref_urange(8, 16)));
		break;
	case F_SURFACE:	/* origin rounded onto the plane: t tiny */
		ref_scale3(o, pow(10, ref_urange(0, 6)));
		memcpy(p, o, sizeof p);
		break;
	case F_HUGE:
		if (k % 2)
			ref_scale3(n, 1e300);
		else {
			ref_scale3(o, 1e200);
			ref_scale3(p, 1e200);
		}
		break;
	case F_TINY:
		ref_scale3(n, k % 2 ? 1e-300 : 0x1p-1070);
		break;
	case F_GRAZING:	/* d.n = eps n_z exactly tiny */
		ref_set3(d, n[1], -n[0], pow(10, ref_urange(-300, -10)));
		break;
	case F_ZERODIR:
		switch (k % 4) {
		case 0:	/* n along z, d in the xy plane: parallel */
			ref_set3(n, 0, 0, ref_urange(0.5, 2));
			ref_set3(d, ref_urange(-1, 1), ref_urange(-1, 1), k & 4 ? -0.0 : 0.0);
			break;
		case 1:	/* exact integers, parallel or contained */
			ref_set3(n, 1, 2, 2);
			ref_set3(d, 2, -1, 0);
			ref_set3(o, (double)(k % 7), -(double)(k % 5), 3);
			ref_set3(p, o[0], o[1], o[2] + (k & 4 ? 1 : 0));
			break;
		case 2:	/* axis normal, one zero direction component */
			ref_set3(n, 0, 0, 0);
			n[k % 3] = ref_urange(0.5, 2);
			d[(k + 1) % 3] = k & 4 ? -0.0 : 0.0;
			break;
		default:	/* along the normal */
			ref_set3(n, 0, 0, 0);
			n[k % 3] = ref_urange(0.5, 2);
			ref_set3(d, 0, 0, 0);
			d[k % 3] = k & 4 ? -ref_urange(0.5, 2) : ref_urange(0.5, 2);
			break;
		}
		break;
	default:
		break;
	}
	D = 0;
	for (i = 0; i < 3; i++)
		D += p[i] * n[i];
	if (fam == F_SURFACE && k % 3 == 1)
		D = nextafter(D, k % 2 ? INFINITY : -INFINITY);
	bench_mkray(&bc->ray, o, d);
	memset(&bc->g.plane, 0, sizeof bc->g.plane);
	memcpy(bc->g.plane.n, n, sizeof bc->g.plane.n);
	bc->g.plane.D = D;
}

/* a random triangle around 0 with vertices A, B unit, C in [-1,1]^3 */
static void
base_tri(double A[3], double B[3], double C[3])
{
	int i;

	do {
		double e[3], f[3], nn[3];
		ref_unitvec(A);
		ref_unitvec(B);
		for (i = 0; i < 3; i++)
			C[i] = ref_urange(-1, 1);
		for (i = 0; i < 3; i++) {
			e[i] = B[i] - A[i];
			f[i] = C[i] - A[i];
		}
		ref_cross(e, f, nn);
		if (nn[0] * nn[0] + nn[1] * nn[1] + nn[2] * nn[2] > 1e-4)
			break;
	} while (1);
}

static void
tri_normal(const double A[3], const double B[3], const double C[3],
    double nn[3])
{
	double e[3], f[3];
	int i;

	for (i = 0; i < 3; i++) {
		e[i] = B[i] - A[i];
		f[i] = C[i] - A[i];
	}
	ref_cross(e, f, nn);
	ref_normalize(nn);
}

static void
gen_triangle(int fam, int k, struct bcase *bc)
{
	double A[3], B[3], C[3], P[3], o[3], d[3], nn[3], dir[3];
	double l1 = ref_urand(), l2 = ref_urand() * (1 - l1), l3, L = ref_urange(1, 10);
	double c0 = ref_urange(0.3, 1);
	int i;

	if (k % 3 == 2) {	/* outside */
		l1 = ref_urange(-0.2, 1.2);
		l2 = ref_urange(-0.2, 1.2);
	}
	l3 = 1 - l1 - l2;
	base_tri(A, B, C);
	if (fam == F_NEEDLE) {	/* C within 1e-9..4e-9 of AB's midpoint */
		double e[3];
		ref_unitvec(e);
		for (i = 0; i < 3; i++)
			C[i] = (A[i] + B[i]) / 2 + 1e-9 * (1 + k % 4) * e[i];
	}
	if (fam == F_FAR && k % 2 == 0)
		for (i = 0; i < 3; i++) {	/* triangle at 1e6 */
			A[i] += 1e6;
			B[i] += 1e6;
			C[i] += 1e6;
		}
	if (fam == F_ZERODIR && k % 2)	/* triangle in the plane z = 1/2 */
		A[2] = B[2] = C[2] = 0.5;
	if (fam == F_EDGES) {	/* a point of an edge */
		double s = ref_urange(0.001, 0.999);
		const double *U = k % 3 == 0 ? A : k % 3 == 1 ? B : C;
		const double *V = k % 3 == 0 ? B : k % 3 == 1 ? C : A;
		for (i = 0; i < 3; i++)
			P[i] = U[i] + s * (V[i] - U[i]);
	} else if (fam == F_VERTICES) {
		const double *U = k % 3 == 0 ? A : k % 3 == 1 ? B : C;
		memcpy(P, U, sizeof P);
	} else
		for (i = 0; i < 3; i++)
			P[i] = l1 * A[i] + l2 * B[i] + l3 * C[i];
	tri_normal(A, B, C, nn);
	ref_unitvec(dir);
	if (k & 1)
		c0 = -c0;
	if (fam == F_GRAZING)	/* nearly in the plane */
		c0 = (k & 1 ? -1 : 1) * pow(10, -ref_urange(2, 12));
	if (fam == F_FAR)
		L = k % 2 ? 1e4 * ref_urange(1, 10) : pow(10, ref_urange(6, 9));
	for (i = 0; i < 3; i++)
		o[i] = P[i] + L * (c0 * nn[i] + (1 - fabs(c0)) * dir[i]);
	if (fam == F_ZERODIR) {	/* axis-parallel ray through P */
		int ax = k % 2 ? 2 : (k / 2) % 3;
		memcpy(o, P, sizeof o);
		o[ax] -= (k & 4 ? -1 : 1) * L;
	}
	for (i = 0; i < 3; i++)
		d[i] = P[i] - o[i];
	if (fam == F_ZERODIR)	/* exact zeros already; their signs */
		for (i = 0; i < 3; i++)
			if (d[i] == 0)
				d[i] = k & 8 ? -0.0 : 0.0;
	if (fam == F_HUGE || fam == F_TINY) {
		double sc = fam == F_HUGE ? 1e200 : 1e-200;
		ref_scale3(A, sc);
		ref_scale3(B, sc);
		ref_scale3(C, sc);
		ref_scale3(o, sc);
	}
	bench_mkray(&bc->ray, o, d);
	memcpy(bc->g.tri.A, A, sizeof A);
	memcpy(bc->g.tri.B, B, sizeof B);
	memcpy(bc->g.tri.C, C, sizeof C);
}

static void
gen_box(int fam, int k, struct bcase *bc)
{
	double mn[3], mx[3], o[3], d[3], q[3], u[3], s = 1, dist;
	int i, ax = k % 3;

	for (i = 0; i < 3; i++) {
		double c = ref_urange(-1, 1), h = ref_urange(0.2, 2);
		mn[i] = c - h;
		mx[i] = c + h;
	}
	/* target: a point of the box grown by half its size */
	for (i = 0; i < 3; i++) {
		double h = (mx[i] - mn[i]) / 2, c = (mx[i] + mn[i]) / 2;
		q[i] = c + h * ref_urange(-1.5, 1.5);
	}
	dist = fam == F_FAR ? pow(10, 4 + k % 13) : ref_urange(3, 10);
	ref_unitvec(u);
	for (i = 0; i < 3; i++)
		o[i] = q[i] + dist * u[i];
	switch (fam) {
	case F_SURFACE:	/* origin on a face */
		o[ax] = k & 4 ? mn[ax] : mx[ax];
		break;
	case F_GRAZING:	/* through an edge or a corner, or along a face */
		for (i = 0; i < 3; i++)
			if (i == ax || (k & 1) || i == (ax + 1) % 3)
				q[i] = (k >> (i + 1)) & 1 ? mx[i] : mn[i];
		if (k % 5 == 4) {
			o[ax] = q[ax];
			u[ax] = 0;
		}
		break;
	case F_ZERODIR:
		if (k % 3 == 1)	/* origin on a face plane */
			o[ax] = k & 4 ? mn[ax] : mx[ax];
		break;
	default:
		break;
	}
	for (i = 0; i < 3; i++)
		d[i] = q[i] - o[i];
	if (fam == F_GRAZING && k % 5 == 4)
		d[ax] = 0;
	if (fam == F_ZERODIR) {
		d[ax] = k & 8 ? -0.0 : 0.0;
		if (k % 4 == 0)
			d[(ax + 1) % 3] = k & 16 ? -0.0 : 0.0;
	}
	if (fam == F_HUGE)
		s = k % 2 ? 1e300 : 1e200;
	if (fam == F_TINY)
		s = k % 2 ? 1e-300 : 0x1p-1060;
	ref_scale3(mn, s);
	ref_scale3(mx, s);
	ref_scale3(o, s);
	bench_mkray(&bc->ray, o, d);
	memcpy(bc->g.box.min, mn, sizeof mn);
	memcpy(bc->g.box.max, mx, sizeof mx);
}

/*
 * Case k of family fam for the cylinder: one switch over the families,
 * each a short recipe of its own (see gen_sphere).
 */
static void
gen_cylinder(int fam, int k, struct bcase *bc)
{
	static const double sc[] = {1e200, 1e250, 1e300, 1e-10, 1e-100,
	    1e-200, 0x1p-1060};
	double o[3], d[3], c[3], w[3], r, h = 0, wu[3], e1[3], e2[3];
	int i;

	switch (fam) {
	case F_FAR:
		ref_aim_cylinder(ref_pick_s(k), k & 1, pow(10, 4 + k % 13),
		    o, d, c, w, &r);
		break;
	case F_SURFACE:
		if (k % 2 == 0) {	/* origin rounded onto a huge cylinder */
			ref_aim_cylinder(ref_pick_s(k), 1, 0, o, d, c, w, &r);
			r = k % 4 ? 1e12 : 0x1p60;
			memcpy(wu, w, sizeof wu);
			ref_normalize(wu);
			ref_perp(wu, e1, e2);
			for (i = 0; i < 3; i++)
				o[i] = c[i] + r * e1[i] + ref_urange(-3, 3) * wu[i];
			ref_unitvec(d);
		} else {	/* axis z, on the surface or (m, 4m/3) off */
			double kk = ldexp(1, 2 + (k / 2) % 40);
			double m = (double)((k / 2) % 4);
			ref_set3(c, 0, 0, 0);
			ref_set3(w, 0, 0, k & 2 ? -2 : 1);
			r = 5 * kk;
			ref_set3(o, 3 * (kk + m), 4 * (kk + m), ref_urange(-5, 5));
			ref_unitvec(d);
			d[0] = -fabs(d[0]) - 0.1;
		}
		break;
	case F_HUGE:
	case F_TINY:
		ref_aim_cylinder(ref_pick_s(k), k & 1, 0, o, d, c, w, &r);
		{
			double f = sc[(fam == F_HUGE ? 0 : 3) + k % (fam ==
			    F_HUGE ? 3 : 4)];
			ref_scale3(o, f);
			ref_scale3(c, f);
			r *= f;
			if (k & 2)
				ref_scale3(w, f);
		}
		break;
	case F_GRAZING:
		ref_aim_cylinder(graze_s(k), k & 1, 0, o, d, c, w, &r);
		break;
	case F_ZERODIR: {	/* axis along x, y or z; zero components in d */
		int ax = k % 3;
		ref_set3(w, 0, 0, 0);
		w[ax] = ref_urange(0.5, 3);
		ref_unitvec(c);
		r = ref_urange(0.5, 2);
		for (i = 0; i < 3; i++)
			o[i] = c[i] + ref_urange(-3, 3) * r;
		o[(ax + 1) % 3] = c[(ax + 1) % 3] - r * ref_urange(1.5, 6);
		for (i = 0; i < 3; i++)
			d[i] = c[i] - o[i] + ref_urange(-1.2, 1.2) * r;
		d[ax] = k & 8 ? -0.0 : 0.0;
		if (k % 4 == 3) {	/* parallel to the axis */
			ref_set3(d, 0, 0, 0);
			d[ax] = k & 8 ? -1 : 1;
		}
		break;
	}
	case F_CAPPED:
	case F_OPEN:	/* the same rays; open: caps=no, through the ends */
		ref_aim_cylinder(ref_pick_s(k), 1, 0, o, d, c, w, &r);
		h = ref_urange(0.5, 4);
		if (k % 3 == 0) {	/* aim at a cap instead */
			double th = ref_urange(0, 6.3), rho = r * (k % 2 ?
			    ref_urange(0, 0.99) : ref_urange(1.01, 1.3));
			double cap = k % 4 ? 0 : h;
			memcpy(wu, w, sizeof wu);
			ref_normalize(wu);
			ref_perp(wu, e1, e2);
			for (i = 0; i < 3; i++)
				d[i] = c[i] + cap * wu[i] + rho * (cos(th) *
				    e1[i] + sin(th) * e2[i]) - o[i];
		}
		break;
	default:
		ref_aim_cylinder(ref_pick_s(k), 1, 0, o, d, c, w, &r);
		break;
	}
	bench_mkray(&bc->ray, o, d);
	memcpy(bc->g.cyl.c, c, sizeof c);
	memcpy(bc->g.cyl.axis, w, sizeof w);
	bc->g.cyl.r = r;
	bc->g.cyl.h = h;
	bc->g.cyl.open = fam == F_OPEN;
}

static void
gen(int prim, int fam, int k, struct bcase *bc)
{
	memset(bc, 0, sizeof *bc);
	prims[prim]->bench->gen(fam, k, bc);
}

/* Every case as plain doubles, for bare: o, d, then the primitive's. */
struct flat {
	double x[NX];
};

/* o, d, then the primitive's numbers as its flatten hook lays them out */
static void
flatten(int prim, const struct bcase *bc, struct flat *f)
{
	double *x = f->x;

	memset(f, 0, sizeof *f);
	memcpy(x, bc->ray.o, 3 * sizeof *x);
	memcpy(x + 3, bc->ray.d, 3 * sizeof *x);
	prims[prim]->bench->flatten(&bc->g, x + 6);
}

static void
flat_sphere(const rc_geom *g, double *x)
{
	memcpy(x, g->sphere.c, 3 * sizeof *x);
	x[3] = g->sphere.r;
}

static void
flat_plane(const rc_geom *g, double *x)
{
	memcpy(x, g->plane.n, 3 * sizeof *x);
	x[3] = g->plane.D;
}

static void
flat_triangle(const rc_geom *g, double *x)
{
	memcpy(x, g->tri.A, 3 * sizeof *x);
	memcpy(x + 3, g->tri.B, 3 * sizeof *x);
	memcpy(x + 6, g->tri.C, 3 * sizeof *x);
}

static void
flat_box(const rc_geom *g, double *x)
{
	memcpy(x, g->box.min, 3 * sizeof *x);
	memcpy(x + 3, g->box.max, 3 * sizeof *x);
}

static void
flat_cylinder(const rc_geom *g, double *x)
{
	memcpy(x, g->cyl.c, 3 * sizeof *x);
	memcpy(x + 3, g->cyl.axis, 3 * sizeof *x);
	x[6] = g->cyl.r;
}

/* ------------------------------------------------------------------ */
/*
 * "bare": the floor.  The notes' formulas, corrected as raycalc(1) says,
 * the way one writes them for speed: static functions on double arrays
 * (o, d and g = the primitive's numbers as flatten() lays them out), no
 * validation, no result struct, nothing the need does not ask for.  They
 * are right only where the well family's inputs are: the ray [0, inf),
 * valid geometry, infinite cylinders.  A hit function returns 1 or 0, a t
 * function the nearest t >= 0 or -1 (a miss), an everything function the
 * same t and, as the library's need everything does, every hit of the
 * line, behind the origin or not: out = point, unit outward normal of
 * each (entry then exit; BARE_OUT doubles).
 */
#define BARE_OUT 12
/* The nearest root >= 0 of a t^2 + b t + c (a > 0), the notes' roots
   (-b -+ sqrt(disc)) / 2a, or -1. */
BARE_INLINE double
quad_front(double a, double b, double c)
{
	double disc = b * b - 4 * a * c, s, t;

	if (disc < 0)
		return -1;
	s = sqrt(disc);
	t = (-b - s) / (2 * a);
	if (t >= 0)
		return t;
	t = (-b + s) / (2 * a);
	return t >= 0 ? t : -1;
}

/* The same verdict with no root and no sqrt: real roots, and either their
   product c/a <= 0 or both positive (their sum -b/a > 0). */
BARE_INLINE int
quad_hit(double a, double b, double c)
{
	return b * b - 4 * a * c >= 0 && (b <= 0 || c <= 0);
}

/* sphere: g = c, r.  a = d.d, b = 2 d.(o - c), c = |o - c|^2 - r^2 */
BARE_INLINE void
sphere_abc(const double *o, const double *d, const double *g, double *q)
{
	double f[3];
	int i;

	for (i = 0; i < 3; i++)
		f[i] = o[i] - g[i];
	q[0] = dot3(d, d);
	q[1] = 2 * dot3(d, f);
	q[2] = dot3(f, f) - g[3] * g[3];
}

static double
bare_sphere_hit(const double *o, const double *d, const double *g,
    double *out)
{
	double q[3];

	(void)out;
	sphere_abc(o, d, g, q);
	return quad_hit(q[0], q[1], q[2]);
}

static double
bare_sphere_t(const double *o, const double *d, const double *g, double *out)
{
	double q[3];

	(void)out;
	sphere_abc(o, d, g, q);
	return quad_front(q[0], q[1], q[2]);
}

static double
bare_sphere_all(const double *o, const double *d, const double *g,
    double *out)
{
	double q[3], disc, s, t[2];
	int i, k;

	sphere_abc(o, d, g, q);
	disc = q[1] * q[1] - 4 * q[0] * q[2];
	if (disc < 0)
		return -1;
	s = sqrt(disc);
	t[0] = (-q[1] - s) / (2 * q[0]);
	t[1] = (-q[1] + s) / (2 * q[0]);
	for (k = 0; k < 2; k++) {
		put_point(o, d, t[k], out + 6 * k);
		for (i = 0; i < 3; i++)
			out[6 * k + 3 + i] = (out[6 * k + i] - g[i]) / g[3];
	}
	return t[0] >= 0 ? t[0] : t[1] >= 0 ? t[1] : -1;
}

/* plane p.n = D: g = n, D.  t = (D - o.n) / d.n */
BARE_INLINE double
plane_t(const double *o, const double *d, const double *g)
{
	double num = g[3] - dot3(o, g), den = dot3(d, g), t;

	if (den == 0)	/* contained (every t, so 0) or parallel */
		return num == 0 ? 0 : -1;
	t = num / den;
	return t >= 0 ? t : -1;
}

static double
bare_plane_hit(const double *o, const double *d, const double *g,
    double *out)
{
	double num = g[3] - dot3(o, g), den = dot3(d, g);

	(void)out;
	/* t = num/den >= 0 read off the signs: no division */
	if (den == 0)
		return num == 0;
	return num == 0 || (num > 0) == (den > 0);
}

static double
bare_plane_t(const double *o, const double *d, const double *g, double *out)
{
	(void)out;
	return plane_t(o, d, g);
}

static double
bare_plane_all(const double *o, const double *d, const double *g,
    double *out)
{
	double t = plane_t(o, d, g), len;
	int i;

	if (t >= 0) {
		put_point(o, d, t, out);
		len = sqrt(dot3(g, g));
		for (i = 0; i < 3; i++)
			out[3 + i] = g[i] / len;
	}
	return t;
}

/* (V - U) x (p - U) . N: >= 0 when p lies on the inner side of edge UV */
BARE_INLINE double
edge_side(const double *U, const double *V, const double *p, const double *N)
{
	double e[3], q[3], c[3];
	int i;

	for (i = 0; i < 3; i++) {
		e[i] = V[i] - U[i];
		q[i] = p[i] - U[i];
	}
	cross3(e, q, c);
	return dot3(c, N);
}

/*
 * triangle: g = A, B, C.  The notes' method: N = AB x AC, t from the
 * plane p.N = A.N, p = o + t d, then the side of each edge (>= 0 counts,
 * so that edges and vertices are inside).  N is left for the normal.
 */
BARE_INLINE double
tri_t(const double *o, const double *d, const double *g, double *N)
{
	const double *A = g, *B = g + 3, *C = g + 6;
	double ab[3], ac[3], p[3], den, t;
	int i;

	for (i = 0; i < 3; i++) {
		ab[i] = B[i] - A[i];
		ac[i] = C[i] - A[i];
	}
	cross3(ab, ac, N);
	den = dot3(d, N);
	if (den == 0)
		return -1;
	t = (dot3(A, N) - dot3(o, N)) / den;
	if (!(t >= 0))
		return -1;
	put_point(o, d, t, p);
	if (edge_side(A, B, p, N) < 0 || edge_side(B, C, p, N) < 0 ||
	    edge_side(C, A, p, N) < 0)
		return -1;
	return t;
}

static double
bare_tri_hit(const double *o, const double *d, const double *g, double *out)
{
	double N[3];

	(void)out;
	return tri_t(o, d, g, N) >= 0;
}

static double
bare_tri_t(const double *o, const double *d, const double *g, double *out)
{
	double N[3];

	(void)out;
	return tri_t(o, d, g, N);
}

static double
bare_tri_all(const double *o, const double *d, const double *g, double *out)
{
	double N[3], t = tri_t(o, d, g, N), len;
	int i;

	if (t >= 0) {
		put_point(o, d, t, out);
		len = sqrt(dot3(N, N));
		for (i = 0; i < 3; i++)
			out[3 + i] = N[i] / len;
	}
	return t;
}

/*
 * box: g = min, max.  The slab test with divisions: per axis the ordered
 * t_near, t_far (a zero component divides nothing: all t or none), then
 * t_min = max t_near, t_max = min t_far; a miss when t_min > t_max or
 * t_max < 0.  *face: the axis of the answer's face, + 3 when it is the
 * exit (the origin inside).
 */
BARE_INLINE int
box_slabs(const double *o, const double *d, const double *g, double *tnp,
    double *tfp, int *anp, int *afp)
{
	double tn = -INFINITY, tf = INFINITY, t1, t2, u;
	int i, an = 0, af = 0;

	for (i = 0; i < 3; i++) {
		if (d[i] == 0) {
			if (o[i] < g[i] || o[i] > g[3 + i])
				return 0;
			continue;
		}
		t1 = (g[i] - o[i]) / d[i];
		t2 = (g[3 + i] - o[i]) / d[i];
		if (d[i] < 0) {
			u = t1;
			t1 = t2;
			t2 = u;
		}
		if (t1 > tn) {
			tn = t1;
			an = i;
		}
		if (t2 < tf) {
			tf = t2;
			af = i;
		}
	}
	*tnp = tn;
	*tfp = tf;
	*anp = an;
	*afp = af;
	return tn <= tf && tf >= 0;
}

BARE_INLINE double
box_t(const double *o, const double *d, const double *g, int *face)
{
	double tn, tf;
	int an, af;

	if (!box_slabs(o, d, g, &tn, &tf, &an, &af))
		return -1;
	*face = tn >= 0 ? an : 3 + af;
	return tn >= 0 ? tn : tf;
}

static double
bare_box_hit(const double *o, const double *d, const double *g, double *out)
{
	int face;

	(void)out;
	return box_t(o, d, g, &face) >= 0;
}

static double
bare_box_t(const double *o, const double *d, const double *g, double *out)
{
	int face;

	(void)out;
	return box_t(o, d, g, &face);
}

static double
bare_box_all(const double *o, const double *d, const double *g, double *out)
{
	double tn, tf;
	int an, af, k;

	if (!box_slabs(o, d, g, &tn, &tf, &an, &af))
		return -1;
	/* the entry and the exit; entering, the face looks against d */
	put_point(o, d, tn, out);
	put_point(o, d, tf, out + 6);
	for (k = 0; k < 3; k++)
		out[3 + k] = out[9 + k] = 0;
	out[3 + an] = d[an] > 0 ? -1 : 1;
	out[9 + af] = d[af] > 0 ? 1 : -1;
	return tn >= 0 ? tn : tf;
}

/*
 * infinite cylinder: g = c, w, r.  The quadratic across the axis: d and
 * f = o - c less their components along w (projected with w/(w.w), which
 * needs no unit axis), a = |d'|^2, b = 2 d'.f', c = |f'|^2 - r^2.
 */
BARE_INLINE void
cyl_abc(const double *o, const double *d, const double *g, double *q,
    double *dp, double *fp)
{
	const double *w = g + 3;
	double f[3], k, dw, fw;
	int i;

	for (i = 0; i < 3; i++)
		f[i] = o[i] - g[i];
	k = 1 / dot3(w, w);
	dw = dot3(d, w) * k;
	fw = dot3(f, w) * k;
	for (i = 0; i < 3; i++) {
		dp[i] = d[i] - dw * w[i];
		fp[i] = f[i] - fw * w[i];
	}
	q[0] = dot3(dp, dp);
	q[1] = 2 * dot3(dp, fp);
	q[2] = dot3(fp, fp) - g[6] * g[6];
}

/* a = 0: the ray runs parallel to the axis, on the surface or never on it */
BARE_INLINE double
cyl_t(const double *o, const double *d, const double *g, double *dp,
    double *fp)
{
	double q[3];

	cyl_abc(o, d, g, q, dp, fp);
	if (q[0] == 0)
		return q[2] == 0 ? 0 : -1;
	return quad_front(q[0], q[1], q[2]);
}

static double
bare_cyl_hit(const double *o, const double *d, const double *g, double *out)
{
	double q[3], dp[3], fp[3];

	(void)out;
	cyl_abc(o, d, g, q, dp, fp);
	if (q[0] == 0)
		return q[2] == 0;
	return quad_hit(q[0], q[1], q[2]);
}

static double
bare_cyl_t(const double *o, const double *d, const double *g, double *out)
{
	double dp[3], fp[3];

	(void)out;
	return cyl_t(o, d, g, dp, fp);
}

static double
bare_cyl_all(const double *o, const double *d, const double *g, double *out)
{
	double q[3], dp[3], fp[3], disc, s, t[2];
	int i, k;

	cyl_abc(o, d, g, q, dp, fp);
	disc = q[1] * q[1] - 4 * q[0] * q[2];
	if (q[0] == 0 || disc < 0)	/* along the axis: no point to show */
		return q[0] == 0 && q[2] == 0 ? 0 : -1;
	s = sqrt(disc);
	t[0] = (-q[1] - s) / (2 * q[0]);
	t[1] = (-q[1] + s) / (2 * q[0]);
	for (k = 0; k < 2; k++) {
		put_point(o, d, t[k], out + 6 * k);
		/* p - c across the axis, whose length is r on the surface */
		for (i = 0; i < 3; i++)
			out[6 * k + 3 + i] = (fp[i] + t[k] * dp[i]) / g[6];
	}
	return t[0] >= 0 ? t[0] : t[1] >= 0 ? t[1] : -1;
}

static const unsigned need_masks[NNEED] = {
	RC_NEED_HIT, RC_NEED_T, RC_NEED_EVERYTHING & ~(unsigned)RC_NEED_STEPS
};
static const char *const need_names[NNEED] = { "hit", "t", "everything" };


/* bare is a method of the bench only, numbered after the library's */
#define M_BARE RC_NMETHOD

static const char *
meth_name(int m)
{
	return m == M_BARE ? "bare" : rc_method_name(m);
}

/* The methods of a row: the CLI's for the primitive; bare on well only. */
static int
has_method(int prim, int fam, int m)
{
	return m == M_BARE ? fam == F_WELL : method_ok(prim, m);
}

static int
call(int prim, const struct bcase *bc, unsigned need, int method,
    rc_result *res)
{
	return prims[prim]->kernel(&bc->ray, &bc->g, need, method, res);
}

/* ------------------------------------------------------------------ */
/* The order of visits */

uint16_t bench_stream[BENCH_NSTREAM];

/*
 * Concatenated random permutations of the NTIME timed cases: each case is
 * visited equally often (so the mix of hits and misses is the family's),
 * and the hit/miss pattern repeats only after BENCH_NSTREAM calls, far more
 * than a branch predictor can hold.
 */
static void
make_stream(void)
{
	int b, i, j;
	uint16_t u, *p;

	ref_seed(STREAM_SEED);
	for (b = 0; b < BENCH_NSTREAM; b += NTIME) {
		p = bench_stream + b;
		for (i = 0; i < NTIME; i++)
			p[i] = (uint16_t)i;
		for (i = NTIME - 1; i > 0; i--) {
			j = (int)(ref_xs64() % (uint64_t)(i + 1));
			u = p[i];
			p[i] = p[j];
			p[j] = u;
		}
	}
}

/* ------------------------------------------------------------------ */
/* Timing */

volatile double bench_sink;

/*
 * The thread's CPU time: on a machine shared with other work, the time
 * slices the scheduler gives to others do not count (contention for the
 * caches and the memory still does).  A wall clock where there is none.
 */
#if defined(CLOCK_THREAD_CPUTIME_ID)
#define BENCH_CLOCK CLOCK_THREAD_CPUTIME_ID
#define BENCH_CLOCK_NAME "thread CPU time"
#else
#define BENCH_CLOCK CLOCK_MONOTONIC
#define BENCH_CLOCK_NAME "wall clock"
#endif

double
bench_now_ns(void)
{
	struct timespec ts;

	clock_gettime(BENCH_CLOCK, &ts);
	return (double)ts.tv_sec * 1e9 + (double)ts.tv_nsec;
}

typedef int sphere_api(const rc_ray *, const rc_sphere *, unsigned, int,
    rc_result *);
typedef int plane_api(const rc_ray *, const rc_plane *, unsigned, int,
    rc_result *);
typedef int triangle_api(const rc_ray *, const rc_triangle *, unsigned, int,
    rc_result *);
typedef int box_api(const rc_ray *, const rc_box *, unsigned, int,
    rc_result *);
typedef int cylinder_api(const rc_ray *, const rc_cylinder *, unsigned, int,
    rc_result *);

/*
 * Every timed call goes through one of these: a volatile pointer is read
 * at run time, so the compiler can neither inline bare's static functions
 * into their loop nor treat the library's calls any differently.
 */
static sphere_api *volatile vp_sphere = rc_ray_sphere;
static plane_api *volatile vp_plane = rc_ray_plane;
static triangle_api *volatile vp_triangle = rc_ray_triangle;
static box_api *volatile vp_box = rc_ray_box;
static cylinder_api *volatile vp_cylinder = rc_ray_cylinder;
static bare_fn *volatile bare_ptr;

/*
 * One timed loop per primitive (each its bench hook's api), so that no
 * dispatch is timed.  The bench_sink reads what the need returns, as bare's
 * functions return it: the verdict alone for need=hit (one int, as bare's
 * hit returns one value), else hits[0].t, which a miss leaves unwritten
 * (res starts zeroed), and the verdict.  Two loops, so that the choice is
 * not made in the timed one.
 */

static double
api_sphere(const struct bcase *cs, long n, unsigned need, int m)
{
	sphere_api *f = vp_sphere;

	BENCH_API_LOOP(f, sphere);
}

static double
api_plane(const struct bcase *cs, long n, unsigned need, int m)
{
	plane_api *f = vp_plane;

	BENCH_API_LOOP(f, plane);
}

static double
api_triangle(const struct bcase *cs, long n, unsigned need, int m)
{
	triangle_api *f = vp_triangle;

	BENCH_API_LOOP(f, tri);
}

static double
api_box(const struct bcase *cs, long n, unsigned need, int m)
{
	box_api *f = vp_box;

	BENCH_API_LOOP(f, box);
}

static double
api_cylinder(const struct bcase *cs, long n, unsigned need, int m)
{
	cylinder_api *f = vp_cylinder;

	BENCH_API_LOOP(f, cyl);
}

static double
bare_batch(bare_fn *fn, const struct flat *fx, long n)
{
	bare_fn *f;
	double out[BARE_OUT] = { 0 }, t0;
	long i;

	bare_ptr = fn;
	f = bare_ptr;
	t0 = bench_now_ns();
	for (i = 0; i < n; i++) {
		const double *x = fx[bench_stream[i & (BENCH_NSTREAM - 1)]].x;
		bench_sink = f(x, x + 3, x + 6, out);
	}
	return (bench_now_ns() - t0) / (double)n;
}

/* The loop alone: the same stream, the same data, no call. */
static double
empty_batch(int bare, const struct bcase *cs, const struct flat *fx, long n)
{
	double t0 = bench_now_ns();
	long i;

	if (bare)
		for (i = 0; i < n; i++) {
			const double *x =
			    fx[bench_stream[i & (BENCH_NSTREAM - 1)]].x;
			bench_sink = x[0] + x[3];
		}
	else
		for (i = 0; i < n; i++) {
			const struct bcase *bc =
			    &cs[bench_stream[i & (BENCH_NSTREAM - 1)]];
			bench_sink = bc->ray.o[0] + bc->ray.d[0];
		}
	return (bench_now_ns() - t0) / (double)n;
}

static int
cmp_double(const void *a, const void *b)
{
	double x = *(const double *)a, y = *(const double *)b;

	return x < y ? -1 : x > y;
}

struct timing {
	double ns, loop;	/* medians: kernel minus loop, the loop alone */
	double spread;		/* (max - min) / median of the kernel batches */
};

struct config {
	int quick, json, reps;
	long calls;		/* per batch */
	int ncases;		/* per family for the error measurement */
};

/* ------------------------------------------------------------------ */
/* Errors against the reference */

struct stats {
	int cases, skipped, false_hits, false_misses, nonfinite;
	int tcases, have;	/* have: the reference exists */
	double median, p99, max;
	char first[480];	/* the first wrong verdict or worst t, in %a */
	double first_u;		/* its ulps (-1: a wrong verdict) */
};

struct row {
	int prim, method, fam, need;	/* method: enum rc_method or M_BARE */
	struct timing tm;
	struct stats st;
	double fallback;	/* stable: the fraction of the family's cases
				   with RC_FLAG_FALLBACK; -1 for the others */
};

/* One family's cases, as the library and as bare take them. */
struct famdata {
	int prim, fam, n;
	struct bcase *cs;
	struct flat *fx;
	double *u;		/* scratch: the ulps of one row */
#if REF_HAVE_Q
	struct rans *ra;
#endif
};

/* One batch of a row's kernel, or with empty set its loop alone. */
static double
row_batch(const struct row *rw, const struct famdata *fd, long n, int empty)
{
	if (empty)
		return empty_batch(rw->method == M_BARE, fd->cs, fd->fx, n);
	if (rw->method == M_BARE)
		return bare_batch(prims[rw->prim]->bench->bare[rw->need],
		    fd->fx, n);
	return prims[rw->prim]->bench->api(fd->cs, n, need_masks[rw->need],
	    rw->method);
}

static struct timing
summarize(double *tk, double *tl, int reps)
{
	struct timing tm;
	double mk;

	qsort(tk, (size_t)reps, sizeof tk[0], cmp_double);
	qsort(tl, (size_t)reps, sizeof tl[0], cmp_double);
	mk = tk[reps / 2];
	tm.loop = tl[reps / 2];
	tm.ns = mk > tm.loop ? mk - tm.loop : 0;
	tm.spread = mk > 0 ? (tk[reps - 1] - tk[0]) / mk : 0;
	return tm;
}

#define MAXREPS 21
#define MAXFROWS 18	/* rows of one family: 6 methods x 3 needs at most
			   (sphere: 5 of the library's and bare) */

/*
 * The rows of one family, timed round robin: each repetition times every
 * row once (its empty loop, then its kernel), so that a change in the
 * machine's load shifts all the rows of a ratio alike.
 */
static void
time_rows(const struct config *cf, const struct famdata *fd, struct row *rw,
    int n)
{
	double tk[MAXFROWS][MAXREPS], tl[MAXFROWS][MAXREPS];
	int r, j;

	for (j = 0; j < n; j++)
		row_batch(&rw[j], fd, cf->calls / 4, 0);	/* warm up */
	for (r = 0; r < cf->reps; r++)
		for (j = 0; j < n; j++) {
			tl[j][r] = row_batch(&rw[j], fd, cf->calls, 1);
			tk[j][r] = row_batch(&rw[j], fd, cf->calls, 0);
		}
	for (j = 0; j < n; j++)
		rw[j].tm = summarize(tk[j], tl[j], cf->reps);
}

/* The fraction of the family's cases that the default's filter passed
   to the double-double path, for the row's need. */
static double
fallback_rate(const struct row *rw, const struct famdata *fd)
{
	rc_result res;
	int k, n = 0;

	for (k = 0; k < fd->n; k++)
		if (call(rw->prim, &fd->cs[k], need_masks[rw->need],
		    RC_METHOD_STABLE, &res) == RC_OK &&
		    (res.flags & RC_FLAG_FALLBACK))
			n++;
	return (double)n / fd->n;
}

#if REF_HAVE_Q
/* the nearest front root of an ascending list */
void
bench_front(const ref_q *tq, int n, struct rans *ra)
{
	int i;

	ra->hit = 0;
	for (i = 0; i < n; i++)
		if (tq[i] >= 0) {
			ra->hit = 1;
			ra->t = tq[i];
			return;
		}
}

static void
ref_cyl(const struct bcase *bc, struct rans *ra)
{
	const double *o = bc->ray.o, *d = bc->ray.d;
	const rc_cylinder *cy = &bc->g.cyl;

	if (cy->h > 0) {
		ref_fcyl f;
		ref_cylinder_finite(o, d, cy->c, cy->axis, cy->r, cy->h,
		    cy->open, &f);
		ra->skip = f.ill || f.overflow;
		bench_front(f.tq, f.n, ra);
	} else {
		ref_quad q;
		ref_cylinder(o, d, cy->c, cy->axis, cy->r, &q);
		ra->skip = q.ill_case || q.ill_t || q.overflow;
		bench_front(q.tq, q.parallel ? 0 : q.n, ra);
	}
}

static void
ref_sph(const struct bcase *bc, struct rans *ra)
{
	ref_quad q;

	ref_sphere(bc->ray.o, bc->ray.d, bc->g.sphere.c, bc->g.sphere.r, &q);
	ra->skip = q.ill_case || q.ill_t || q.overflow;
	bench_front(q.tq, q.n, ra);
}

static void
ref_pl(const struct bcase *bc, struct rans *ra)
{
	ref_plane_r p;

	ref_plane(bc->ray.o, bc->ray.d, bc->g.plane.n, bc->g.plane.D, &p);
	ra->skip = p.ill || (p.kase == 1 && p.overflow);
	if (p.kase == 1)
		bench_front(&p.tq, 1, ra);
	else if (p.kase == 3) {
		ra->hit = 1;
		ra->t = 0;
	}
}

static void
ref_bx(const struct bcase *bc, struct rans *ra)
{
	ref_box_r b;

	ref_box(bc->ray.o, bc->ray.d, bc->g.box.min, bc->g.box.max, &b);
	ra->skip = b.ill || b.overflow;
	if (b.kase == 0) {
		ra->hit = 1;
		ra->t = b.tmin >= 0 ? b.tmin : b.tmax;
	}
}

static void
ref_tr(const struct bcase *bc, struct rans *ra)
{
	const rc_triangle *t = &bc->g.tri;
	ref_tri r;

	ref_triangle(bc->ray.o, bc->ray.d, t->A, t->B, t->C, &r);
	ra->skip = r.ill;
	if (!r.parallel && r.inside)
		bench_front(&r.tq, 1, ra);
}

static void
reference(int prim, const struct bcase *bc, struct rans *ra)
{
	memset(ra, 0, sizeof *ra);
	prims[prim]->bench->reference(bc, ra);
}

/* |t - ref| in ulps of ref rounded to double, capped at ULP_CAP */
static double
ulps(double t, ref_q ref)
{
	double a = fabs(ref_todouble(ref)), u;
	ref_q e;

	u = a < 0x1p1023 ? nextafter(a, INFINITY) - a : a - nextafter(a, 0);
	e = ref_fabsq((ref_q)t - ref) / (ref_q)u;
	return e > (ref_q)ULP_CAP ? ULP_CAP : (double)e;
}

static double
rank(const double *u, int n, double q)
{
	int k = (int)ceil(q * n);

	if (k < 1)
		k = 1;
	return u[k - 1];
}

/* The primitive's words of a case, in %a (snprintf's count). */
static int
words_sphere(const rc_geom *g, char *b, size_t n)
{
	return snprintf(b, n, " c=%a,%a,%a r=%a", g->sphere.c[0],
	    g->sphere.c[1], g->sphere.c[2], g->sphere.r);
}

static int
words_plane(const rc_geom *g, char *b, size_t n)
{
	return snprintf(b, n, " n=%a,%a,%a D=%a", g->plane.n[0],
	    g->plane.n[1], g->plane.n[2], g->plane.D);
}

static int
words_triangle(const rc_geom *g, char *b, size_t n)
{
	return snprintf(b, n, " A=%a,%a,%a B=%a,%a,%a C=%a,%a,%a",
	    g->tri.A[0], g->tri.A[1], g->tri.A[2], g->tri.B[0], g->tri.B[1],
	    g->tri.B[2], g->tri.C[0], g->tri.C[1], g->tri.C[2]);
}

static int
words_box(const rc_geom *g, char *b, size_t n)
{
	return snprintf(b, n, " min=%a,%a,%a max=%a,%a,%a", g->box.min[0],
	    g->box.min[1], g->box.min[2], g->box.max[0], g->box.max[1],
	    g->box.max[2]);
}

static int
words_cylinder(const rc_geom *g, char *b, size_t n)
{
	return snprintf(b, n, " c=%a,%a,%a axis=%a,%a,%a r=%a h=%a",
	    g->cyl.c[0], g->cyl.c[1], g->cyl.c[2], g->cyl.axis[0],
	    g->cyl.axis[1], g->cyl.axis[2], g->cyl.r, g->cyl.h);
}

/* The inputs of a case as raycalc words, in %a, and what went wrong. */
static void
describe(int prim, const struct bcase *bc, const char *what, char *b,
    size_t n)
{
	const rc_ray *r = &bc->ray;
	int k;

	k = snprintf(b, n, "o=%a,%a,%a d=%a,%a,%a", r->o[0], r->o[1], r->o[2],
	    r->d[0], r->d[1], r->d[2]);
	if (k < 0 || (size_t)k >= n)
		return;
	b += k;
	n -= (size_t)k;
	k = prims[prim]->bench->words(&bc->g, b, n);
	if (k < 0 || (size_t)k >= n)
		return;
	snprintf(b + k, n - (size_t)k, ": %s", what);
}

/* What a row's kernel answered for one case. */
struct ans {
	int hit, nonfinite;
	double t;		/* the nearest front t, when hit and the need
				   has one */
	unsigned flags;
};

static void
api_answer(const struct row *rw, const struct bcase *bc, struct ans *a)
{
	rc_result res;
	int i;

	memset(a, 0, sizeof *a);
	if (call(rw->prim, bc, need_masks[rw->need], rw->method, &res) !=
	    RC_OK)
		return;
	a->flags = res.flags;
	a->nonfinite = (res.flags & RC_FLAG_NONFINITE) != 0;
	for (i = 0; i < res.nhits && i < RC_MAX_HITS; i++)
		if (!isfinite(res.hits[i].t))
			a->nonfinite = 1;
	if (rw->need == N_HIT) {
		a->hit = res.hit != 0;
		return;
	}
	a->hit = res.hit && res.nearest >= 0 && res.nearest < RC_MAX_HITS;
	if (a->hit)
		a->t = res.hits[res.nearest].t;
}

static void
bare_answer(const struct row *rw, const struct flat *fx, struct ans *a)
{
	double out[BARE_OUT], v;

	v = prims[rw->prim]->bench->bare[rw->need](fx->x, fx->x + 3,
	    fx->x + 6, out);
	memset(a, 0, sizeof *a);
	if (rw->need == N_HIT) {
		a->hit = v != 0;
		return;
	}
	a->hit = v >= 0;
	a->t = v;
	a->nonfinite = a->hit && !isfinite(v);
}

static void
note_wrong(const struct row *rw, const struct bcase *bc, const struct rans *ra,
    const struct ans *a, struct stats *st)
{
	char what[120];

	if (a->hit)
		st->false_hits++;
	else
		st->false_misses++;
	if (st->first_u < 0)
		return;
	if (ra->hit)
		snprintf(what, sizeof what, "false miss (reference t %a), "
		    "flags %#x", ref_todouble(ra->t), a->flags);
	else if (rw->need == N_HIT)
		snprintf(what, sizeof what, "false hit, flags %#x", a->flags);
	else
		snprintf(what, sizeof what, "false hit (t %a), flags %#x",
		    a->t, a->flags);
	describe(rw->prim, bc, what, st->first, sizeof st->first);
	st->first_u = -1;
}

static void
note_t(const struct row *rw, const struct bcase *bc, const struct rans *ra,
    const struct ans *a, double *u, struct stats *st)
{
	char what[120];
	double e = ulps(a->t, ra->t);

	u[st->tcases++] = e;
	if (e > 4 && st->first_u >= 0 && e > st->first_u) {
		snprintf(what, sizeof what, "t %a, reference %a: %.3g ulp",
		    a->t, ref_todouble(ra->t), e);
		describe(rw->prim, bc, what, st->first, sizeof st->first);
		st->first_u = e;
	}
}

static void
measure(const struct row *rw, const struct famdata *fd, struct stats *st)
{
	struct ans a;
	int k;

	memset(st, 0, sizeof *st);
	st->have = 1;
	for (k = 0; k < fd->n; k++) {
		const struct rans *ra = &fd->ra[k];

		if (ra->skip) {
			st->skipped++;
			continue;
		}
		if (rw->method == M_BARE)
			bare_answer(rw, &fd->fx[k], &a);
		else
			api_answer(rw, &fd->cs[k], &a);
		st->cases++;
		st->nonfinite += a.nonfinite;
		if (a.hit != ra->hit)
			note_wrong(rw, &fd->cs[k], ra, &a, st);
		else if (a.hit && rw->need != N_HIT && isfinite(a.t))
			note_t(rw, &fd->cs[k], ra, &a, fd->u, st);
	}
	if (st->tcases > 0) {
		qsort(fd->u, (size_t)st->tcases, sizeof fd->u[0], cmp_double);
		st->median = rank(fd->u, st->tcases, 0.5);
		st->p99 = rank(fd->u, st->tcases, 0.99);
		st->max = fd->u[st->tcases - 1];
	}
}
#endif

/* ------------------------------------------------------------------ */
/* The run */

#define MAXROWS 256

struct run {
	struct row rows[MAXROWS];
	int nrows;
};

static void
add_row(const struct famdata *fd, int m, int need, struct run *R)
{
	struct row *rw;

	if (R->nrows >= MAXROWS)
		return;
	rw = &R->rows[R->nrows++];
	memset(rw, 0, sizeof *rw);
	rw->prim = fd->prim;
	rw->method = m;
	rw->fam = fd->fam;
	rw->need = need;
#if REF_HAVE_Q
	measure(rw, fd, &rw->st);
#else
	rw->st.cases = fd->n;
#endif
	rw->fallback = m == RC_METHOD_STABLE ? fallback_rate(rw, fd) : -1;
}

/*
 * The rows of a family: on the well family every need of every method
 * and of bare, need by need (so that the methods of a need stand
 * together); on a stiff family need t of every method.
 */
static void
run_family(const struct config *cf, const struct famdata *fd, struct run *R)
{
	int first = R->nrows, k, m;

	for (k = 0; k < NNEED; k++) {
		if (fd->fam != F_WELL && k != N_T)
			continue;
		for (m = 0; m <= M_BARE; m++)
			if (has_method(fd->prim, fd->fam, m) &&
			    R->nrows - first < MAXFROWS)
				add_row(fd, m, k, R);
	}
	time_rows(cf, fd, R->rows + first, R->nrows - first);
}

static void *
xmalloc(size_t n)
{
	void *p = malloc(n);

	if (p == NULL) {
		fputs("raycalc: bench: out of memory\n", stderr);
		exit(2);
	}
	return p;
}

static void
fam_fill(struct famdata *fd, int fam)
{
	int k;

	fd->fam = fam;
	ref_seed((uint64_t)(fd->prim * 100 + fam + 1));
	for (k = 0; k < fd->n; k++) {
		gen(fd->prim, fam, k, &fd->cs[k]);
		flatten(fd->prim, &fd->cs[k], &fd->fx[k]);
	}
#if REF_HAVE_Q
	for (k = 0; k < fd->n; k++)
		reference(fd->prim, &fd->cs[k], &fd->ra[k]);
#endif
}

static void
run_prim(const struct config *cf, int prim, struct run *R)
{
	struct famdata fd;
	size_t n = (size_t)cf->ncases;
	int f;

	fd.prim = prim;
	fd.n = cf->ncases;
	fd.cs = xmalloc(n * sizeof *fd.cs);
	fd.fx = xmalloc(n * sizeof *fd.fx);
	fd.u = xmalloc(n * sizeof *fd.u);
#if REF_HAVE_Q
	fd.ra = xmalloc(n * sizeof *fd.ra);
#endif
	for (f = 0; prims[prim]->bench->fams[f] >= 0; f++) {
		fam_fill(&fd, prims[prim]->bench->fams[f]);
		run_family(cf, &fd, R);
	}
	free(fd.cs);
	free(fd.fx);
	free(fd.u);
#if REF_HAVE_Q
	free(fd.ra);
#endif
}

static const struct row *
find_row(const struct run *R, int prim, int m, int fam, int need)
{
	int i;

	for (i = 0; i < R->nrows; i++)
		if (R->rows[i].prim == prim && R->rows[i].method == m &&
		    R->rows[i].fam == fam && R->rows[i].need == need)
			return &R->rows[i];
	return NULL;
}

/* The ratios of ns per call on the well family, each of two rows. */
static const struct ratio {
	const char *key;
	int m1, n1, m2, n2;
	int line;		/* of the table's summary: 0 or 1 */
} ratios[] = {
	{ "stable_hit_over_bare_hit", RC_METHOD_STABLE, N_HIT, M_BARE,
	    N_HIT, 0 },
	{ "stable_t_over_bare_t", RC_METHOD_STABLE, N_T, M_BARE, N_T, 0 },
	{ "stable_hit_over_bare_t", RC_METHOD_STABLE, N_HIT, M_BARE, N_T, 0 },
	{ "stable_everything_over_bare_everything", RC_METHOD_STABLE,
	    N_EVERY, M_BARE, N_EVERY, 0 },
	{ "textbook_hit_over_bare_hit", RC_METHOD_TEXTBOOK, N_HIT, M_BARE,
	    N_HIT, 1 },
	{ "textbook_t_over_bare_t", RC_METHOD_TEXTBOOK, N_T, M_BARE, N_T, 1 },
	{ "textbook_everything_over_bare_everything", RC_METHOD_TEXTBOOK,
	    N_EVERY, M_BARE, N_EVERY, 1 },
	{ "stable_t_over_textbook_t", RC_METHOD_STABLE, N_T,
	    RC_METHOD_TEXTBOOK, N_T, 1 },
};
#define NRATIO ((int)(sizeof ratios / sizeof ratios[0]))

/* -1 when a row is missing or the denominator took no measurable time */
static double
ratio_of(const struct run *R, int prim, const struct ratio *q)
{
	const struct row *a = find_row(R, prim, q->m1, F_WELL, q->n1);
	const struct row *b = find_row(R, prim, q->m2, F_WELL, q->n2);

	if (a == NULL || b == NULL || !(b->tm.ns > 0))
		return -1;
	return a->tm.ns / b->tm.ns;
}

static int
prim_ran(const struct run *R, int prim)
{
	int i;

	for (i = 0; i < R->nrows; i++)
		if (R->rows[i].prim == prim)
			return 1;
	return 0;
}

/* The spread of the batches over the rows: their median and maximum. */
static void
spread_stats(const struct run *R, double *med, double *max)
{
	double s[MAXROWS];
	int i;

	*med = *max = 0;
	if (R->nrows == 0)
		return;
	for (i = 0; i < R->nrows; i++)
		s[i] = R->rows[i].tm.spread;
	qsort(s, (size_t)R->nrows, sizeof s[0], cmp_double);
	*med = s[R->nrows / 2];
	*max = s[R->nrows - 1];
}

/* ------------------------------------------------------------------ */
/* Machine description */

struct machine {
	struct utsname un;
	int have_un;
	char cpu[128];
	char date[40];
};

static void
machine_get(struct machine *mc)
{
	FILE *fp;
	char line[512];
	time_t now = time(NULL);
	struct tm tmv;

	memset(mc, 0, sizeof *mc);
	mc->have_un = uname(&mc->un) == 0;
	strcpy(mc->cpu, "unknown");
	if ((fp = fopen("/proc/cpuinfo", "r")) != NULL) {
		while (fgets(line, sizeof line, fp))
			if (strncmp(line, "model name", 10) == 0 ||
			    strncmp(line, "Model", 5) == 0) {
				char *p = strchr(line, ':');
				size_t n;
				if (!p)
					continue;
				for (p++; *p == ' ' || *p == '\t'; p++)
					;
				n = strcspn(p, "\n");
				if (n >= sizeof mc->cpu)
					n = sizeof mc->cpu - 1;
				memcpy(mc->cpu, p, n);
				mc->cpu[n] = '\0';
				break;
			}
		fclose(fp);
	}
	if (gmtime_r(&now, &tmv))
		strftime(mc->date, sizeof mc->date, "%Y-%m-%dT%H:%M:%SZ", &tmv);
}

#ifdef __OPTIMIZE__
#define OPTIMIZED 1
#else
#define OPTIMIZED 0
#endif

static const char flags_text[] =
    "see Makefile CFLAGS (always -std=c11 -ffp-contract=off)";

/* ------------------------------------------------------------------ */
/* Output */

static const char *
fmt(char *buf, double x, int digits)
{
	num_format(buf, x, digits);
	return buf;
}

/* x to digits significant digits, as a JSON number */
static void
jfmt(struct jw *w, const char *key, double x, int digits)
{
	char b[NUM_BUFSZ];

	jw_raw(w, key, b, num_format(b, x, digits));
}

/* an error statistic: null when there is nothing to report */
static void
jerr(struct jw *w, const char *key, const struct stats *st, double x)
{
	if (st->have && st->tcases > 0)
		jfmt(w, key, x, 3);
	else
		jw_null(w, key);
}

static void
jcount(struct jw *w, const char *key, const struct stats *st, int x)
{
	if (st->have)
		jw_int(w, key, x);
	else
		jw_null(w, key);
}

static void
json_row(struct jw *w, const struct row *rw)
{
	const struct stats *st = &rw->st;

	jw_break(w);
	jw_open(w, NULL, '{');
	jw_str(w, "primitive", prims[rw->prim]->name);
	jw_str(w, "method", meth_name(rw->method));
	jw_str(w, "family", bench_fam_names[rw->fam]);
	jw_str(w, "need", need_names[rw->need]);
	jw_bool(w, "default", rw->method == RC_METHOD_STABLE);
	jfmt(w, "ns_per_call", rw->tm.ns, 4);
	jfmt(w, "ns_loop", rw->tm.loop, 3);
	jfmt(w, "ns_spread", rw->tm.spread, 2);
	jerr(w, "median_ulp", st, st->median);
	jerr(w, "p99_ulp", st, st->p99);
	jerr(w, "max_ulp", st, st->max);
	jcount(w, "wrong_verdicts", st, st->false_hits + st->false_misses);
	jcount(w, "false_hits", st, st->false_hits);
	jcount(w, "false_misses", st, st->false_misses);
	jcount(w, "nonfinite", st, st->nonfinite);
	jw_int(w, "cases", st->cases);
	jcount(w, "t_cases", st, st->tcases);
	jcount(w, "skipped", st, st->skipped);
	if (rw->fallback >= 0)
		jfmt(w, "fallback_rate", rw->fallback, 4);
	if (st->first[0])
		jw_str(w, "problem", st->first);
	jw_close(w);
}

static void
json_ratios(struct jw *w, const struct run *R)
{
	int p, q;

	jw_break(w);
	jw_open(w, "ratios", '{');
	for (p = 0; p < NBPRIM; p++) {
		if (!prim_ran(R, bench_prims[p]))
			continue;
		jw_break(w);
		jw_open(w, prims[bench_prims[p]]->name, '{');
		jw_str(w, "family", "well");
		for (q = 0; q < NRATIO; q++) {
			double x = ratio_of(R, bench_prims[p], &ratios[q]);

			if (x < 0)
				jw_null(w, ratios[q].key);
			else
				jfmt(w, ratios[q].key, x, 3);
		}
		jw_close(w);
	}
	jw_break(w);
	jw_close(w);
}

/*
 * The document, through the JSON writer spaced for reading: a line for
 * the header's groups, each row and each primitive's ratios.
 */
static void
print_json(const struct config *cf, const struct machine *mc,
    const struct run *R)
{
	struct jw w;
	double smed, smax;
	int i;

	jw_init(&w, 1);
	jw_open(&w, NULL, '{');
	jw_str(&w, "bench", "raycalc");
	jw_str(&w, "version", RC_VERSION);
	jw_break(&w);
	jw_open(&w, "machine", '{');
	jw_str(&w, "sysname", mc->have_un ? mc->un.sysname : "unknown");
	jw_str(&w, "release", mc->have_un ? mc->un.release : "unknown");
	jw_str(&w, "arch", mc->have_un ? mc->un.machine : "unknown");
	jw_str(&w, "nodename", mc->have_un ? mc->un.nodename : "unknown");
	jw_str(&w, "cpu", mc->cpu);
	jw_close(&w);
	jw_break(&w);
#ifdef __VERSION__
	jw_str(&w, "compiler", __VERSION__);
#else
	jw_str(&w, "compiler", "unknown");
#endif
	jw_bool(&w, "optimized", OPTIMIZED);
	jw_str(&w, "flags", flags_text);
	jw_str(&w, "date", mc->date);
	spread_stats(R, &smed, &smax);
	jw_break(&w);
	jw_bool(&w, "quick", cf->quick);
	jw_int(&w, "calls_per_batch", cf->calls);
	jw_int(&w, "repetitions", cf->reps);
	jw_str(&w, "order", "random");
	jw_int(&w, "index_stream", BENCH_NSTREAM);
	jw_int(&w, "timed_cases", NTIME);
	jw_int(&w, "cases_per_family", cf->ncases);
	jfmt(&w, "spread_median", smed, 2);
	jfmt(&w, "spread_max", smax, 2);
	jw_break(&w);
	jw_str(&w, "clock", BENCH_CLOCK_NAME);
	if (REF_HAVE_Q)
		jw_str(&w, "reference", "__float128");
	else
		jw_null(&w, "reference");
	jfmt(&w, "ulp_cap", ULP_CAP, 0);
	jw_break(&w);
	jw_open(&w, "results", '[');
	for (i = 0; i < R->nrows; i++)
		json_row(&w, &R->rows[i]);
	jw_break(&w);
	jw_close(&w);
	json_ratios(&w, R);
	jw_close(&w);
	out_c('\n');
}

/* a table cell: an error statistic or n/a */
static const char *
cell(char *b, const struct stats *st, double x)
{
	if (!st->have)
		return "n/a";
	if (st->tcases == 0)
		return "-";
	return fmt(b, x, 3);
}

static void
print_header(const struct config *cf, const struct machine *mc)
{
	printf("raycalc bench%s, %s\n", cf->quick ? " --quick" : "", mc->date);
	printf("machine: %s %s %s, node %s, cpu %s\n",
	    mc->have_un ? mc->un.sysname : "?",
	    mc->have_un ? mc->un.release : "?",
	    mc->have_un ? mc->un.machine : "?",
	    mc->have_un ? mc->un.nodename : "?", mc->cpu);
#ifdef __VERSION__
	printf("compiler: %s, %s, flags: %s\n", __VERSION__, OPTIMIZED ?
	    "optimized (__OPTIMIZE__)" : "NOT optimized", flags_text);
#endif
	printf("time: ns per call (%s), median of %d batches of %ld calls, "
	    "minus the empty loop (loop column); cases visited in random "
	    "order (a stream of %d random indices over the family's first %d "
	    "cases), so the branch predictor cannot learn the hit/miss "
	    "pattern; spread = (max - min)/median of the batches\n",
	    BENCH_CLOCK_NAME, cf->reps, cf->calls, BENCH_NSTREAM, NTIME);
	printf("need: hit = RC_NEED_HIT (the verdict), t = RC_NEED_T (the "
	    "nearest front t), everything = RC_NEED_EVERYTHING; bare = the "
	    "textbook formula as a plain function on double arrays, no "
	    "validation, no result struct (everything = every hit, point, "
	    "normal): the floor\n");
	printf("fallback: the fraction of the family's cases whose stable "
	    "result has RC_FLAG_FALLBACK (the fast filter passed them to the "
	    "double-double path)\n");
	if (REF_HAVE_Q)
		printf("error: nearest front t against the __float128 "
		    "reference, in ulps (capped at 2^53); wrong = false hits + "
		    "false misses; %d cases per family, ill-conditioned ones "
		    "skipped\n", cf->ncases);
	else
		printf("error: n/a (this compiler has no __float128: no "
		    "reference)\n");
}

static void
print_row(const struct row *rw)
{
	const struct stats *st = &rw->st;
	char b1[NUM_BUFSZ], b2[NUM_BUFSZ], b3[NUM_BUFSZ], b4[NUM_BUFSZ];
	char b5[NUM_BUFSZ], b6[NUM_BUFSZ], sp[NUM_BUFSZ + 1];
	char w[16] = "n/a", nf[16] = "n/a", sk[16] = "n/a";

	if (st->have) {
		snprintf(w, sizeof w, "%d", st->false_hits + st->false_misses);
		snprintf(nf, sizeof nf, "%d", st->nonfinite);
		snprintf(sk, sizeof sk, "%d", st->skipped);
	}
	snprintf(sp, sizeof sp, "%s%%", fmt(b6, 100 * rw->tm.spread, 2));
	printf("%-9s %-8s %-10s %8s %5s %6s %8s %8s %8s %5s %6s %8s %6d %5s\n",
	    meth_name(rw->method), bench_fam_names[rw->fam],
	    need_names[rw->need],
	    fmt(b1, rw->tm.ns, 4), fmt(b2, rw->tm.loop, 2), sp,
	    cell(b3, st, st->median), cell(b4, st, st->p99),
	    cell(b5, st, st->max), w, nf, rw->fallback < 0 ? "-" :
	    fmt(b6, rw->fallback, 3), st->cases, sk);
}

/* "stable hit / bare hit 2.41x" from "stable_hit_over_bare_hit" */
static void
print_ratio(const struct run *R, int prim, const struct ratio *q, int first)
{
	char b[NUM_BUFSZ];
	double x = ratio_of(R, prim, q);

	printf("%s %s %s / %s %s ", first ? "" : ",", meth_name(q->m1),
	    need_names[q->n1], meth_name(q->m2), need_names[q->n2]);
	if (x < 0)
		printf("n/a");
	else
		printf("%sx", fmt(b, x, 3));
}

static void
print_prim(const struct run *R, int prim)
{
	int i, j, line;

	printf("\n%s\n%-9s %-8s %-10s %8s %5s %6s %8s %8s %8s %5s %6s %8s "
	    "%6s %5s\n", prims[prim]->name, "method", "family", "need",
	    "ns/call", "loop", "spread", "med ulp", "p99 ulp", "max ulp",
	    "wrong", "nonfin", "fallback", "cases", "skip");
	for (i = 0; i < R->nrows; i++)
		if (R->rows[i].prim == prim)
			print_row(&R->rows[i]);
	for (i = 0; i < R->nrows; i++) {
		const struct row *rw = &R->rows[i];
		if (rw->prim == prim && rw->method == RC_METHOD_STABLE &&
		    rw->st.first[0])
			printf("stable %s %s: %s %s\n",
			    bench_fam_names[rw->fam],
			    need_names[rw->need], rw->st.first_u < 0 ?
			    "wrong verdict:" : "worst t:", rw->st.first);
	}
	for (line = 0; line < 2; line++) {
		printf("ratios, well, ns per call:");
		for (i = 0, j = 0; i < NRATIO; i++)
			if (ratios[i].line == line)
				print_ratio(R, prim, &ratios[i], j++ == 0);
		printf("\n");
	}
}

static void
print_table(const struct config *cf, const struct machine *mc,
    const struct run *R)
{
	char b1[NUM_BUFSZ], b2[NUM_BUFSZ];
	double smed, smax;
	int p;

	print_header(cf, mc);
	for (p = 0; p < NBPRIM; p++)
		if (prim_ran(R, bench_prims[p]))
			print_prim(R, bench_prims[p]);
	spread_stats(R, &smed, &smax);
	printf("\nnoise: the batches of a row spread by %s%% of their median "
	    "(the median over the rows), %s%% at worst\n",
	    fmt(b1, 100 * smed, 2), fmt(b2, 100 * smax, 2));
}

/* ------------------------------------------------------------------ */
/*
 * SVG: max ulp error (log) against ns per call (log, so that a ratio is
 * a distance), one panel per primitive.  Circles are need t, squares need
 * everything; the verdict-only rows (need hit), which have no t error,
 * are triangles in a strip under the plot.  Dashed lines: bare's hit and
 * t, the floor.
 */

static const char *const method_color[RC_NMETHOD + 1] = {
	"#1b7837", "#d73027", "#4575b4", "#984ea3", "#ff7f00", "#a6761d",
	[RC_METHOD_GEOMETRIC] = "#666666", [M_BARE] = "#000000"
};

#define PW 520		/* panel size */
#define PH 380
#define ML 62		/* margins inside a panel */
#define MR 18
#define MT 28
#define MB 58		/* the hit strip, the ticks and the axis label */
#define STRIP 16	/* height of the hit strip */
#define YLO (-1.0)	/* log10 range of the error axis */
#define YHI 16.0

struct panel {
	double lo, hi;	/* log10 of the ns range */
};

static double
svg_y(double ulp)
{
	double l = ulp > 0.1 ? log10(ulp) : YLO;

	if (l > YHI)
		l = YHI;
	return MT + (PH - MT - MB) * (YHI - l) / (YHI - YLO);
}

static double
svg_x(const struct panel *pn, double ns)
{
	double l = ns > 0 ? log10(ns) : pn->lo;

	if (l < pn->lo)
		l = pn->lo;
	return ML + (PW - ML - MR) * (l - pn->lo) / (pn->hi - pn->lo);
}

static void
panel_range(const struct run *R, int prim, struct panel *pn)
{
	double mn = INFINITY, mx = 0;
	int i;

	for (i = 0; i < R->nrows; i++)
		if (R->rows[i].prim == prim && R->rows[i].tm.ns > 0) {
			mn = fmin(mn, R->rows[i].tm.ns);
			mx = fmax(mx, R->rows[i].tm.ns);
		}
	if (!(mx > 0)) {
		mn = 1;
		mx = 10;
	}
	pn->lo = log10(mn / 1.5);
	pn->hi = log10(mx * 1.5);
	if (pn->hi - pn->lo < 1)
		pn->hi = pn->lo + 1;
}

static void
svg_axes(FILE *fp, const struct panel *pn, int prim)
{
	char b[NUM_BUFSZ];
	static const int mant[] = { 1, 2, 5 };
	int i, k, j;

	fprintf(fp, "<rect x=\"%d\" y=\"%d\" width=\"%d\" height=\"%d\" "
	    "fill=\"none\" stroke=\"#444\"/>\n", ML, MT, PW - ML - MR,
	    PH - MT - MB);
	fprintf(fp, "<rect x=\"%d\" y=\"%d\" width=\"%d\" height=\"%d\" "
	    "fill=\"#f4f4f4\" stroke=\"#444\"/><text x=\"%d\" y=\"%d\" "
	    "text-anchor=\"end\">hit</text>\n", ML, PH - MB, PW - ML - MR,
	    STRIP, ML - 4, PH - MB + 12);
	fprintf(fp, "<text x=\"%d\" y=\"%d\" font-size=\"13\" "
	    "font-weight=\"bold\">%s</text>\n", ML, MT - 8, prims[prim]->name);
	for (i = 0; i <= 16; i += 2)
		fprintf(fp, "<line x1=\"%d\" y1=\"%.1f\" x2=\"%d\" y2=\"%.1f\" "
		    "stroke=\"#ddd\"/><text x=\"%d\" y=\"%.1f\" text-anchor="
		    "\"end\">1e%d</text>\n", ML, svg_y(pow(10, i)), PW - MR,
		    svg_y(pow(10, i)), ML - 4, svg_y(pow(10, i)) + 4, i);
	fprintf(fp, "<text x=\"%d\" y=\"%.1f\" text-anchor=\"end\">0</text>\n",
	    ML - 4, svg_y(0) + 4);
	for (k = (int)floor(pn->lo); k <= (int)ceil(pn->hi); k++)
		for (j = 0; j < 3; j++) {
			double v = mant[j] * pow(10, k), x;
			if (log10(v) < pn->lo || log10(v) > pn->hi)
				continue;
			x = svg_x(pn, v);
			fprintf(fp, "<line x1=\"%.1f\" y1=\"%d\" x2=\"%.1f\" "
			    "y2=\"%d\" stroke=\"#ddd\"/><text x=\"%.1f\" y=\"%d\" "
			    "text-anchor=\"middle\">%s</text>\n", x, MT, x,
			    PH - MB, x, PH - MB + STRIP + 14, fmt(b, v, 3));
		}
	fprintf(fp, "<text x=\"%d\" y=\"%d\" text-anchor=\"middle\">ns per "
	    "call (log)</text>\n", (ML + PW - MR) / 2, PH - 10);
	fprintf(fp, "<text transform=\"translate(14,%d) rotate(-90)\" "
	    "text-anchor=\"middle\">max ulp</text>\n", (MT + PH - MB) / 2);
}

static void
svg_legend(FILE *fp, int prim)
{
	int m, leg = 0;

	for (m = 0; m <= M_BARE; m++) {
		if (!has_method(prim, F_WELL, m))
			continue;
		fprintf(fp, "<circle cx=\"%d\" cy=\"%d\" r=\"4\" fill=\"%s\"/>"
		    "<text x=\"%d\" y=\"%d\">%s</text>\n", PW - MR - 80,
		    MT + 12 + 14 * leg, method_color[m], PW - MR - 72,
		    MT + 16 + 14 * leg, meth_name(m));
		leg++;
	}
}

/* bare's hit and t: dashed lines across the plot and the strip */
static void
svg_floor(FILE *fp, const struct panel *pn, const struct run *R, int prim)
{
	int k;

	for (k = 0; k < 2; k++) {
		const struct row *rw = find_row(R, prim, M_BARE, F_WELL,
		    k ? N_T : N_HIT);
		double x;
		if (rw == NULL)
			continue;
		x = svg_x(pn, rw->tm.ns);
		fprintf(fp, "<line x1=\"%.1f\" y1=\"%d\" x2=\"%.1f\" y2=\"%d\" "
		    "stroke=\"#000\" stroke-dasharray=\"4 3\"/><text x=\"%.1f\" "
		    "y=\"%d\" font-size=\"9\">bare %s</text>\n", x, MT, x,
		    PH - MB + STRIP, x + 3, MT + 10 + 11 * k,
		    need_names[rw->need]);
	}
}

static void
svg_point(FILE *fp, const struct panel *pn, const struct row *rw)
{
	const struct stats *st = &rw->st;
	const char *col = method_color[rw->method];
	double x = svg_x(pn, rw->tm.ns), y;

	y = rw->need == N_HIT ? PH - MB + STRIP / 2 :
	    svg_y(st->have && st->tcases ? st->max : 0);
	if (st->have && st->false_hits + st->false_misses > 0)
		fprintf(fp, "<path d=\"M%.1f %.1fl8 8m0 -8l-8 8\" stroke=\"%s\" "
		    "stroke-width=\"2\"/>\n", x - 4, y - 4, col);
	else if (rw->need == N_HIT)
		fprintf(fp, "<path d=\"M%.1f %.1fl4 7h-8z\" fill=\"%s\"/>\n", x,
		    y - 4, col);
	else if (rw->need == N_EVERY)
		fprintf(fp, "<rect x=\"%.1f\" y=\"%.1f\" width=\"7\" "
		    "height=\"7\" fill=\"%s\"/>\n", x - 3.5, y - 3.5, col);
	else
		fprintf(fp, "<circle cx=\"%.1f\" cy=\"%.1f\" r=\"3.5\" "
		    "fill=\"%s\"/>\n", x, y, col);
	if (rw->need != N_HIT)
		fprintf(fp, "<text x=\"%.1f\" y=\"%.1f\" font-size=\"8\" "
		    "fill=\"%s\">%s/%s</text>\n", x + 5, y - 3, col,
		    meth_name(rw->method), rw->need == N_T ?
		    bench_fam_names[rw->fam] : "everything");
}

static void
svg_panel(FILE *fp, const struct run *R, int prim, double x0, double y0)
{
	struct panel pn;
	int i;

	panel_range(R, prim, &pn);
	fprintf(fp, "<g transform=\"translate(%g,%g)\">\n", x0, y0);
	svg_axes(fp, &pn, prim);
	svg_legend(fp, prim);
	svg_floor(fp, &pn, R, prim);
	for (i = 0; i < R->nrows; i++)
		if (R->rows[i].prim == prim)
			svg_point(fp, &pn, &R->rows[i]);
	fprintf(fp, "</g>\n");
}

static int
write_svg(FILE *fp, const struct machine *mc, const struct run *R)
{
	int p, np = 0, idx = 0, cols = 2, rows;

	for (p = 0; p < NBPRIM; p++)
		np += prim_ran(R, bench_prims[p]);
	if (np == 1)
		cols = 1;
	rows = (np + cols - 1) / cols;
	fprintf(fp, "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
	    "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%d\" "
	    "height=\"%d\" font-family=\"sans-serif\" font-size=\"11\">\n"
	    "<rect width=\"100%%\" height=\"100%%\" fill=\"white\"/>\n",
	    cols * PW, rows * PH + 44);
	fprintf(fp, "<text x=\"10\" y=\"18\" font-size=\"13\">raycalc bench: "
	    "max error (ulps of t, log) against ns per call (log), %s, "
	    "%s%s</text>\n", mc->have_un ? mc->un.machine : "?", mc->date,
	    REF_HAVE_Q ? "" : " (no __float128: errors n/a)");
	fprintf(fp, "<text x=\"10\" y=\"34\">circle: need t (every family), "
	    "square: need everything (well), triangle in the strip: need hit "
	    "(well), cross: wrong verdicts; dashed: bare, the textbook "
	    "formula as a plain function (the floor)</text>\n");
	for (p = 0; p < NBPRIM; p++) {
		if (!prim_ran(R, bench_prims[p]))
			continue;
		svg_panel(fp, R, bench_prims[p], (idx % cols) * PW,
		    44 + (idx / cols) * PH);
		idx++;
	}
	fprintf(fp, "</svg>\n");
	return ferror(fp) ? -1 : 0;
}

/* ------------------------------------------------------------------ */

static const char bench_usage[] =
    "usage: raycalc bench [--quick] [--json] [--svg=FILE] "
    "[--primitive=NAME]\n"
    "Times every method of every ray primitive, and bare (the textbook\n"
    "formula as a plain function: the floor), and measures the error of\n"
    "each against a __float128 reference: one row per primitive, method,\n"
    "input family and need (hit, t, everything), the cases visited in\n"
    "random order, and the ratios of the times on the well family.\n"
    "  --quick           fewer, shorter batches and fewer cases\n"
    "  --json            one JSON document instead of the table\n"
    "  --svg=FILE        also draw error against time into FILE\n";

/*
 * The usage, with --primitive's names from the table (the primitives
 * with a bench row), "a, b or c only", wrapped at 70 columns.
 */
static void
bench_help(FILE *fp)
{
	const char *ind = "                    ";
	size_t col;
	int p, k = 0, n = 0;

	fputs(bench_usage, fp);
	for (p = 0; p < RC_NPRIM; p++)
		n += prims[p]->bench != NULL;
	col = (size_t)fprintf(fp, "  --primitive=NAME  ");
	for (p = 0; p < RC_NPRIM; p++) {
		char w[64];
		size_t len;

		if (!prims[p]->bench)
			continue;
		k++;
		len = (size_t)snprintf(w, sizeof w, "%s%s", prims[p]->name,
		    k == n ? " only" : k == n - 1 ? " or" : ",");
		if (col > strlen(ind) && col + 1 + len > 70) {
			fprintf(fp, "\n%s", ind);
			col = strlen(ind);
		} else if (col > strlen(ind))
			col += (size_t)fprintf(fp, " ");
		col += (size_t)fprintf(fp, "%s", w);
	}
	fputs("\nSee BENCHMARK in raycalc(1).\n", fp);
}

static int
parse_args(int argc, char **argv, struct config *cf, const char **svg,
    int *only)
{
	int i;

	for (i = 1; i < argc; i++) {
		const char *a = argv[i];
		if (strcmp(a, "--quick") == 0)
			cf->quick = 1;
		else if (strcmp(a, "--json") == 0)
			cf->json = 1;
		else if (strncmp(a, "--svg=", 6) == 0 && a[6])
			*svg = a + 6;
		else if (strncmp(a, "--primitive=", 12) == 0) {
			*only = prim_lookup(a + 12);
			if (*only < 0 || !prims[*only]->bench) {
				char list[128];

				list_prims(list, sizeof list, 1);
				fprintf(stderr, "raycalc: %s: not a ray primitive "
				    "(%s)\n", a, list);
				return 2;
			}
		} else if (strcmp(a, "--help") == 0) {
			bench_help(stdout);
			return 0;
		} else {
			fprintf(stderr, "raycalc: bench: %s: unknown option "
			    "(try 'raycalc bench --help')\n", a);
			return 2;
		}
	}
	return -1;
}

int
bench_main(int argc, char **argv)
{
	struct config cf;
	struct machine mc;
	static struct run R;
	const char *svg = NULL;
	FILE *sfp = NULL;
	int p, only = -1, st;

	memset(&cf, 0, sizeof cf);
	for (p = NBPRIM = 0; p < RC_NPRIM; p++)
		if (prims[p]->bench)
			bench_prims[NBPRIM++] = p;
	if ((st = parse_args(argc, argv, &cf, &svg, &only)) >= 0)
		return st;
	/* 15 batches of 5e4 rather than 7 of 1e5: the same calls, but a
	   median of 15 is moved less by the bursts of a shared machine (the
	   plane's rows, at 3-5 ns, moved by 30% between runs with 7) */
	cf.reps = cf.quick ? 5 : 15;
	cf.calls = cf.quick ? 10000 : 50000;
	cf.ncases = cf.quick ? NTIME : 4 * NTIME;
	if (svg && (sfp = fopen(svg, "w")) == NULL) {
		fprintf(stderr, "raycalc: --svg=%s: cannot open for writing\n",
		    svg);
		return 2;
	}
	machine_get(&mc);
	make_stream();
	R.nrows = 0;
	for (p = 0; p < NBPRIM; p++)
		if (only < 0 || bench_prims[p] == only)
			run_prim(&cf, bench_prims[p], &R);
	if (cf.json)
		print_json(&cf, &mc, &R);
	else
		print_table(&cf, &mc, &R);
	if (sfp) {
		int bad = write_svg(sfp, &mc, &R);
		if (fclose(sfp) != 0 || bad) {
			fprintf(stderr, "raycalc: --svg=%s: write error\n", svg);
			return 2;
		}
	}
	if (fflush(stdout) != 0 || ferror(stdout)) {
		fputs("raycalc: bench: write error on stdout\n", stderr);
		return 2;
	}
	return 0;
}

/* ------------------------------------------------------------------ */
/* The rows' bench hooks (cli.h declares them for prim.c's table). */

const struct bench_prim bench_sphere = {
	fams_sphere, gen_sphere, flat_sphere,
	{ bare_sphere_hit, bare_sphere_t, bare_sphere_all },
	api_sphere, ref_sph, words_sphere
};
const struct bench_prim bench_plane = {
	fams_plane, gen_plane, flat_plane,
	{ bare_plane_hit, bare_plane_t, bare_plane_all },
	api_plane, ref_pl, words_plane
};
const struct bench_prim bench_triangle = {
	fams_triangle, gen_triangle, flat_triangle,
	{ bare_tri_hit, bare_tri_t, bare_tri_all },
	api_triangle, ref_tr, words_triangle
};
const struct bench_prim bench_box = {
	fams_box, gen_box, flat_box,
	{ bare_box_hit, bare_box_t, bare_box_all },
	api_box, ref_bx, words_box
};
const struct bench_prim bench_cylinder = {
	fams_cylinder, gen_cylinder, flat_cylinder,
	{ bare_cyl_hit, bare_cyl_t, bare_cyl_all },
	api_cylinder, ref_cyl, words_cylinder
};

