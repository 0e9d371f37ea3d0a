/*
 * bench.c: raycalc bench [--quick] [--json] [--svg=FILE] [--primitive=NAME]
 *
 * Error against run time, measured in one run, for every ray primitive
 * and every method the CLI accepts for it (method_ok(), so the bench and
 * the CLI run the same kernels).
 *
 * Inputs are pre-generated per (primitive, input family) from fixed seeds
 * (xorshift64), so every run measures the same cases.  Families: "well"
 * (random well-conditioned exercises) and the stiff ones of
 * tests/test_stiff.c: far, surface (origin on or next to the surface),
 * huge, tiny, grazing, zerodir (zero direction components), and for the
 * triangle edges, vertices and needle, for the cylinder capped.
 *
 * Time: ns per call with need = RC_NEED_T (the nearest front hit), the
 * median of >= 5 batches of >= 1e5 calls (2e4 with --quick) cycling over
 * up to 512 of the family's cases; each result goes to a volatile sink.
 * The same loop without the kernel call is timed in every repetition and
 * its median subtracted (and shown as ns_loop).  The cost of asking for
 * less is timed on the well family for RC_NEED_HIT, RC_NEED_T and
 * RC_NEED_EVERYTHING.
 *
 * Error: against the __float128 reference of cli/ref.c (the stiff tests'
 * one).  A case the reference calls ill-conditioned (or whose t is beyond
 * the double range) is skipped.  The verdict compared is "hit": a hit with
 * t >= 0 exists; a wrong one is a false hit or a false miss and has no
 * ulp error.  Otherwise, when there is a hit, the error of the nearest
 * front t is |t - ref| / ulp(ref) with ulp(x) = nextafter(|x|, inf) - |x|
 * of the reference rounded to double, computed in __float128 and capped
 * at 2^53 (no correct digit left).  A sphere or cylinder answer flagged
 * RC_FLAG_AMBIGUOUS where the reference's discriminant is itself within
 * 2^19 of its bound (a tangent no double computation can decide, the
 * stiff tests' rule) is counted as "ambiguous", not as a case.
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
#include "ref.h"

#define ULP_CAP 0x1p53		/* an error of 2^53 ulp leaves no digit */
#define NTIME 512		/* cases cycled over in a timing batch */

/* ------------------------------------------------------------------ */
/* Cases and families */

struct bcase {
	rc_ray ray;
	union {
		rc_sphere s;
		rc_plane pl;
		rc_triangle tri;
		rc_box bx;
		rc_cylinder cy;
	} g;
};

enum fam {
	F_WELL, F_FAR, F_SURFACE, F_HUGE, F_TINY, F_GRAZING, F_ZERODIR,
	F_EDGES, F_VERTICES, F_NEEDLE, F_CAPPED, F_NFAM
};

static const char *const fam_names[F_NFAM] = {
	"well", "far", "surface", "huge", "tiny", "grazing", "zerodir",
	"edges", "vertices", "needle", "capped"
};

/* Families per primitive, -1 terminated (cli.h's enum prim order). */
static const int prim_fams[P_NPRIM][F_NFAM + 1] = {
	[P_SPHERE] = { F_WELL, F_FAR, F_SURFACE, F_HUGE, F_TINY, F_GRAZING,
	    F_ZERODIR, -1 },
	[P_PLANE] = { F_WELL, F_FAR, F_SURFACE, F_HUGE, F_TINY, F_GRAZING,
	    F_ZERODIR, -1 },
	[P_TRIANGLE] = { F_WELL, F_FAR, F_HUGE, F_TINY, F_GRAZING, F_EDGES,
	    F_VERTICES, F_NEEDLE, F_ZERODIR, -1 },
	[P_BOX] = { F_WELL, F_FAR, F_SURFACE, F_HUGE, F_TINY, F_GRAZING,
	    F_ZERODIR, -1 },
	[P_CYLINDER] = { F_WELL, F_FAR, F_SURFACE, F_HUGE, F_TINY, F_GRAZING,
	    F_ZERODIR, F_CAPPED, -1 },
	[P_BARYCENTRIC] = { -1 },
};

/* The ray primitives, in the order the output lists them. */
static const int bench_prims[] = {
	P_SPHERE, P_PLANE, P_TRIANGLE, P_BOX, P_CYLINDER
};
#define NBPRIM ((int)(sizeof bench_prims / sizeof bench_prims[0]))

/* ------------------------------------------------------------------ */
/* Random vectors (the generator is ref.c's, shared with test_stiff) */


/* a grazing s: 1 -+ 2^-10 .. 2^-50 */
static double
graze_s(int k)
{
	double e = ldexp(1, -(10 + (int)(ref_xs64() % 41)));

	return k & 1 ? 1 + e : 1 - e;
}

static void
mkray(rc_ray *ray, const double o[3], const double d[3])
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
	mkray(&bc->ray, o, d);
	memcpy(bc->g.s.c, c, sizeof bc->g.s.c);
	bc->g.s.r = r;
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
	mkray(&bc->ray, o, d);
	memset(&bc->g.pl, 0, sizeof bc->g.pl);
	memcpy(bc->g.pl.n, n, sizeof bc->g.pl.n);
	bc->g.pl.D = D;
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
	mkray(&bc->ray, o, d);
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
	mkray(&bc->ray, o, d);
	memcpy(bc->g.bx.min, mn, sizeof mn);
	memcpy(bc->g.bx.max, mx, sizeof mx);
}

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
	mkray(&bc->ray, o, d);
	memcpy(bc->g.cy.c, c, sizeof c);
	memcpy(bc->g.cy.axis, w, sizeof w);
	bc->g.cy.r = r;
	bc->g.cy.h = h;
}

static void
gen(int prim, int fam, int k, struct bcase *bc)
{
	memset(bc, 0, sizeof *bc);
	switch (prim) {
	case P_SPHERE: gen_sphere(fam, k, bc); break;
	case P_PLANE: gen_plane(fam, k, bc); break;
	case P_TRIANGLE: gen_triangle(fam, k, bc); break;
	case P_BOX: gen_box(fam, k, bc); break;
	default: gen_cylinder(fam, k, bc); break;
	}
}

#if REF_HAVE_Q
static int
call(int prim, const struct bcase *bc, unsigned need, int method,
    rc_result *res)
{
	switch (prim) {
	case P_SPHERE:
		return rc_ray_sphere(&bc->ray, &bc->g.s, need, method, res);
	case P_PLANE:
		return rc_ray_plane(&bc->ray, &bc->g.pl, need, method, res);
	case P_TRIANGLE:
		return rc_ray_triangle(&bc->ray, &bc->g.tri, need, method, res);
	case P_BOX:
		return rc_ray_box(&bc->ray, &bc->g.bx, need, method, res);
	default:
		return rc_ray_cylinder(&bc->ray, &bc->g.cy, need, method, res);
	}
}
#endif

/* ------------------------------------------------------------------ */
/* Timing */

static volatile double sink;

static double
now_ns(void)
{
	struct timespec ts;

	clock_gettime(CLOCK_MONOTONIC, &ts);
	return (double)ts.tv_sec * 1e9 + (double)ts.tv_nsec;
}

/* One loop per primitive so that no dispatch is timed; prim < 0 times
   the loop alone. */
#define LOOP(CALL) do { \
	for (i = 0; i < n; i++) { \
		const struct bcase *bc = &cs[i & (NTIME - 1)]; \
		(void)CALL; \
		sink = res.hits[0].t + (double)res.hit; \
	} \
} while (0)

static double
batch(int prim, const struct bcase *cs, long n, unsigned need, int m)
{
	rc_result res;
	double t0 = now_ns();
	long i;

	switch (prim) {
	case P_SPHERE:
		LOOP(rc_ray_sphere(&bc->ray, &bc->g.s, need, m, &res));
		break;
	case P_PLANE:
		LOOP(rc_ray_plane(&bc->ray, &bc->g.pl, need, m, &res));
		break;
	case P_TRIANGLE:
		LOOP(rc_ray_triangle(&bc->ray, &bc->g.tri, need, m, &res));
		break;
	case P_BOX:
		LOOP(rc_ray_box(&bc->ray, &bc->g.bx, need, m, &res));
		break;
	case P_CYLINDER:
		LOOP(rc_ray_cylinder(&bc->ray, &bc->g.cy, need, m, &res));
		break;
	default:
		for (i = 0; i < n; i++) {
			const struct bcase *bc = &cs[i & (NTIME - 1)];
			sink = bc->ray.o[0] + bc->ray.d[0];
		}
		break;
	}
	return (now_ns() - t0) / (double)n;
}

static int
cmp_double(const void *a, const void *b)
{
	double x = *(const double *)a, y = *(const double *)b;

	return x < y ? -1 : x > y;
}

struct timing {
	double ns, loop;	/* kernel minus loop, and the loop alone */
};

struct config {
	int quick, json, reps;
	long calls;		/* per batch */
	int ncases;		/* per family for the error measurement */
};

static struct timing
time_kernel(const struct config *cf, int prim, const struct bcase *cs,
    unsigned need, int m)
{
	double tk[16], tl[16];
	struct timing tm;
	int r;

	batch(prim, cs, cf->calls / 4, need, m);	/* warm up */
	for (r = 0; r < cf->reps; r++) {
		tl[r] = batch(-1, cs, cf->calls, need, m);
		tk[r] = batch(prim, cs, cf->calls, need, m);
	}
	qsort(tk, (size_t)cf->reps, sizeof tk[0], cmp_double);
	qsort(tl, (size_t)cf->reps, sizeof tl[0], cmp_double);
	tm.loop = tl[cf->reps / 2];
	tm.ns = tk[cf->reps / 2] - tm.loop;
	if (tm.ns < 0)
		tm.ns = 0;
	return tm;
}

/* ------------------------------------------------------------------ */
/* Errors against the reference */

struct stats {
	int cases, skipped, ambiguous, false_hits, false_misses, nonfinite;
	int tcases, have;	/* have: the reference exists */
	double median, p99, max;
	char first[480];	/* the first wrong verdict or worst t, in %a */
	double first_u;		/* its ulps (-1: a wrong verdict) */
};

#if REF_HAVE_Q
struct rans {
	int skip, hit, near;	/* near: a tangent the reference barely
				   decides */
	ref_q t;		/* nearest front t when hit */
};

static int
quad_near(const ref_quad *q)
{
	return ref_fabsq(q->disc) <= q->disc_err * (ref_q)0x1p19;
}

/* the nearest front root of an ascending list */
static void
front(const ref_q *tq, int n, struct rans *ra)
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
reference(int prim, const struct bcase *bc, struct rans *ra)
{
	const double *o = bc->ray.o, *d = bc->ray.d;

	memset(ra, 0, sizeof *ra);
	switch (prim) {
	case P_SPHERE: {
		ref_quad q;
		ref_sphere(o, d, bc->g.s.c, bc->g.s.r, &q);
		ra->skip = q.ill_case || q.ill_t || q.overflow;
		ra->near = quad_near(&q);
		front(q.tq, q.n, ra);
		break;
	}
	case P_CYLINDER: {
		const rc_cylinder *cy = &bc->g.cy;
		if (cy->h > 0) {
			ref_fcyl f;
			ref_cylinder_finite(o, d, cy->c, cy->axis, cy->r, cy->h,
			    &f);
			ra->skip = f.ill || f.overflow;
			front(f.tq, f.n, ra);
		} else {
			ref_quad q;
			ref_cylinder(o, d, cy->c, cy->axis, cy->r, &q);
			ra->skip = q.ill_case || q.ill_t || q.overflow;
			ra->near = !q.parallel && quad_near(&q);
			front(q.tq, q.parallel ? 0 : q.n, ra);
		}
		break;
	}
	case P_PLANE: {
		ref_plane_r p;
		ref_plane(o, d, bc->g.pl.n, bc->g.pl.D, &p);
		ra->skip = p.ill || (p.kase == 1 && p.overflow);
		if (p.kase == 1)
			front(&p.tq, 1, ra);
		else if (p.kase == 3) {
			ra->hit = 1;
			ra->t = 0;
		}
		break;
	}
	case P_BOX: {
		ref_box_r b;
		ref_box(o, d, bc->g.bx.min, bc->g.bx.max, &b);
		ra->skip = b.ill || b.overflow;
		if (b.kase == 0) {
			ra->hit = 1;
			ra->t = b.tmin >= 0 ? b.tmin : b.tmax;
		}
		break;
	}
	default: {
		ref_tri r;
		const rc_triangle *t = &bc->g.tri;
		ref_triangle(o, d, t->A, t->B, t->C, &r);
		ra->skip = r.ill;
		if (!r.parallel && r.inside)
			front(&r.tq, 1, ra);
		break;
	}
	}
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

static int
is_quad(int prim)
{
	return prim == P_SPHERE || prim == P_CYLINDER;
}

static double
rank(const double *u, int n, double q)
{
	int k = (int)ceil(q * n);

	if (k < 1)
		k = 1;
	return u[k - 1];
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
	switch (prim) {
	case P_SPHERE:
		k = snprintf(b, n, " c=%a,%a,%a r=%a", bc->g.s.c[0],
		    bc->g.s.c[1], bc->g.s.c[2], bc->g.s.r);
		break;
	case P_PLANE:
		k = snprintf(b, n, " n=%a,%a,%a D=%a", bc->g.pl.n[0],
		    bc->g.pl.n[1], bc->g.pl.n[2], bc->g.pl.D);
		break;
	case P_TRIANGLE:
		k = snprintf(b, n, " A=%a,%a,%a B=%a,%a,%a C=%a,%a,%a",
		    bc->g.tri.A[0], bc->g.tri.A[1], bc->g.tri.A[2],
		    bc->g.tri.B[0], bc->g.tri.B[1], bc->g.tri.B[2],
		    bc->g.tri.C[0], bc->g.tri.C[1], bc->g.tri.C[2]);
		break;
	case P_BOX:
		k = snprintf(b, n, " min=%a,%a,%a max=%a,%a,%a",
		    bc->g.bx.min[0], bc->g.bx.min[1], bc->g.bx.min[2],
		    bc->g.bx.max[0], bc->g.bx.max[1], bc->g.bx.max[2]);
		break;
	default:
		k = snprintf(b, n, " c=%a,%a,%a axis=%a,%a,%a r=%a h=%a",
		    bc->g.cy.c[0], bc->g.cy.c[1], bc->g.cy.c[2],
		    bc->g.cy.axis[0], bc->g.cy.axis[1], bc->g.cy.axis[2],
		    bc->g.cy.r, bc->g.cy.h);
		break;
	}
	if (k < 0 || (size_t)k >= n)
		return;
	snprintf(b + k, n - (size_t)k, ": %s", what);
}

static void
measure(int prim, int m, const struct bcase *cs, const struct rans *ra,
    int n, double *u, struct stats *st)
{
	rc_result res;
	char what[120];
	int k, i;

	memset(st, 0, sizeof *st);
	st->have = 1;
	for (k = 0; k < n; k++) {
		int s, bad = 0, hit;
		if (ra[k].skip) {
			st->skipped++;
			continue;
		}
		s = call(prim, &cs[k], RC_NEED_T, m, &res);
		if (s != RC_OK)
			memset(&res, 0, sizeof res);
		if (res.flags & RC_FLAG_NONFINITE)
			bad = 1;
		for (i = 0; i < res.nhits && i < RC_MAX_HITS; i++)
			if (!isfinite(res.hits[i].t))
				bad = 1;
		if (is_quad(prim) && 0 && 
		    ra[k].near) {
			st->ambiguous++;
			continue;
		}
		st->cases++;
		st->nonfinite += bad;
		hit = s == RC_OK && res.hit && res.nearest >= 0 &&
		    res.nearest < RC_MAX_HITS;
		if (hit != ra[k].hit) {
			if (hit)
				st->false_hits++;
			else
				st->false_misses++;
			if (st->first_u >= 0) {
				if (ra[k].hit)
					snprintf(what, sizeof what, "false miss "
					    "(reference t %a), flags %#x",
					    ref_todouble(ra[k].t), res.flags);
				else
					snprintf(what, sizeof what, "false hit "
					    "(t %a), flags %#x", res.hits[
					    res.nearest].t, res.flags);
				describe(prim, &cs[k], what, st->first,
				    sizeof st->first);
				st->first_u = -1;
			}
			continue;
		}
		if (hit && isfinite(res.hits[res.nearest].t)) {
			double e = ulps(res.hits[res.nearest].t, ra[k].t);
			u[st->tcases++] = e;
			if (e > 4 && st->first_u >= 0 && e > st->first_u) {
				snprintf(what, sizeof what, "t %a, reference "
				    "%a: %.3g ulp", res.hits[res.nearest].t,
				    ref_todouble(ra[k].t), e);
				describe(prim, &cs[k], what, st->first,
				    sizeof st->first);
				st->first_u = e;
			}
		}
	}
	if (st->tcases > 0) {
		qsort(u, (size_t)st->tcases, sizeof u[0], cmp_double);
		st->median = rank(u, st->tcases, 0.5);
		st->p99 = rank(u, st->tcases, 0.99);
		st->max = u[st->tcases - 1];
	}
}
#endif

/* ------------------------------------------------------------------ */
/* The run */

struct row {
	int prim, method, fam;
	struct timing tm;
	struct stats st;
};

struct needrow {
	int prim, method;
	struct timing tm[3];	/* hit, t, everything */
};

static const unsigned need_masks[3] = {
	RC_NEED_HIT, RC_NEED_T, RC_NEED_EVERYTHING
};
static const char *const need_names[3] = { "hit", "t", "everything" };

#define MAXROWS 160
#define MAXNEED 24

struct run {
	struct row rows[MAXROWS];
	int nrows;
	struct needrow need[MAXNEED];
	int nneed;
};

static void
run_prim(const struct config *cf, int prim, struct run *R)
{
	struct bcase *cs = malloc((size_t)cf->ncases * sizeof *cs);
	double *u = malloc((size_t)cf->ncases * sizeof *u);
#if REF_HAVE_Q
	struct rans *ra = malloc((size_t)cf->ncases * sizeof *ra);
#endif
	int f, k, m;

	if (!cs || !u
#if REF_HAVE_Q
	    || !ra
#endif
	    ) {
		fputs("raycalc: bench: out of memory\n", stderr);
		exit(2);
	}
	for (f = 0; prim_fams[prim][f] >= 0; f++) {
		int fam = prim_fams[prim][f];
		ref_seed((uint64_t)(prim * 100 + fam + 1));
		for (k = 0; k < cf->ncases; k++)
			gen(prim, fam, k, &cs[k]);
#if REF_HAVE_Q
		for (k = 0; k < cf->ncases; k++)
			reference(prim, &cs[k], &ra[k]);
#endif
		for (m = 0; m < RC_NMETHOD; m++) {
			struct row *rw;
			if (!method_ok(prim, m) || R->nrows >= MAXROWS)
				continue;
			rw = &R->rows[R->nrows++];
			memset(rw, 0, sizeof *rw);
			rw->prim = prim;
			rw->method = m;
			rw->fam = fam;
#if REF_HAVE_Q
			measure(prim, m, cs, ra, cf->ncases, u, &rw->st);
#else
			rw->st.cases = cf->ncases;
#endif
			rw->tm = time_kernel(cf, prim, cs, RC_NEED_T, m);
			if (fam == F_WELL && R->nneed < MAXNEED) {
				struct needrow *nr = &R->need[R->nneed++];
				int j;
				nr->prim = prim;
				nr->method = m;
				for (j = 0; j < 3; j++)
					nr->tm[j] = j == 1 ? rw->tm :
					    time_kernel(cf, prim, cs,
					    need_masks[j], m);
			}
		}
	}
	free(cs);
	free(u);
#if REF_HAVE_Q
	free(ra);
#endif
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

static void
jstr(const char *s)
{
	putchar('"');
	for (; *s; s++) {
		unsigned char c = (unsigned char)*s;
		if (c == '"' || c == '\\')
			printf("\\%c", c);
		else if (c < 0x20)
			printf("\\u%04x", c);
		else
			putchar(c);
	}
	putchar('"');
}

static const char *
fmt(char *buf, double x, int digits)
{
	num_format(buf, x, digits);
	return buf;
}

/* an error statistic: null when there is nothing to report */
static void
jerr(const char *key, const struct stats *st, double x)
{
	char b[NUM_BUFSZ];

	printf(", \"%s\": %s", key, st->have && st->tcases > 0 ?
	    fmt(b, x, 3) : "null");
}

static void
jcount(const char *key, const struct stats *st, int x)
{
	if (st->have)
		printf(", \"%s\": %d", key, x);
	else
		printf(", \"%s\": null", key);
}

static void
print_json(const struct config *cf, const struct machine *mc,
    const struct run *R)
{
	char b[NUM_BUFSZ];
	int i, j;

	printf("{\"bench\": \"raycalc\", \"version\": \"%s\",\n", RC_VERSION);
	printf("\"machine\": {\"sysname\": ");
	jstr(mc->have_un ? mc->un.sysname : "unknown");
	printf(", \"release\": ");
	jstr(mc->have_un ? mc->un.release : "unknown");
	printf(", \"arch\": ");
	jstr(mc->have_un ? mc->un.machine : "unknown");
	printf(", \"nodename\": ");
	jstr(mc->have_un ? mc->un.nodename : "unknown");
	printf(", \"cpu\": ");
	jstr(mc->cpu);
	printf("},\n\"compiler\": ");
#ifdef __VERSION__
	jstr(__VERSION__);
#else
	jstr("unknown");
#endif
	printf(", \"optimized\": %s, \"flags\": ", OPTIMIZED ? "true" :
	    "false");
	jstr(flags_text);
	printf(", \"date\": ");
	jstr(mc->date);
	printf(",\n\"quick\": %s, \"calls_per_batch\": %ld, \"repetitions\": "
	    "%d, \"need\": \"t\", \"reference\": %s, \"ulp_cap\": %s,\n",
	    cf->quick ? "true" : "false", cf->calls, cf->reps,
	    REF_HAVE_Q ? "\"__float128\"" : "null", fmt(b, ULP_CAP, 0));
	printf("\"results\": [\n");
	for (i = 0; i < R->nrows; i++) {
		const struct row *rw = &R->rows[i];
		const struct stats *st = &rw->st;
		printf("{\"primitive\": \"%s\", \"method\": \"%s\", \"family\": "
		    "\"%s\", \"default\": %s", prim_names[rw->prim],
		    rc_method_name(rw->method), fam_names[rw->fam],
		    rw->method == RC_METHOD_STABLE ? "true" : "false");
		printf(", \"ns_per_call\": %s", fmt(b, rw->tm.ns, 4));
		printf(", \"ns_loop\": %s", fmt(b, rw->tm.loop, 3));
		jerr("median_ulp", st, st->median);
		jerr("p99_ulp", st, st->p99);
		jerr("max_ulp", st, st->max);
		jcount("wrong_verdicts", st, st->false_hits + st->false_misses);
		jcount("false_hits", st, st->false_hits);
		jcount("false_misses", st, st->false_misses);
		jcount("nonfinite", st, st->nonfinite);
		printf(", \"cases\": %d", st->cases);
		jcount("t_cases", st, st->tcases);
		jcount("skipped", st, st->skipped);
		jcount("ambiguous", st, st->ambiguous);
		if (st->first[0]) {
			printf(", \"problem\": ");
			jstr(st->first);
		}
		printf("}%s\n", i + 1 < R->nrows ? "," : "");
	}
	printf("],\n\"need_cost\": [\n");
	for (i = 0; i < R->nneed; i++) {
		const struct needrow *nr = &R->need[i];
		printf("{\"primitive\": \"%s\", \"method\": \"%s\", \"input\": "
		    "\"well\"", prim_names[nr->prim],
		    rc_method_name(nr->method));
		for (j = 0; j < 3; j++)
			printf(", \"ns_%s\": %s", need_names[j],
			    fmt(b, nr->tm[j].ns, 4));
		printf("}%s\n", i + 1 < R->nneed ? "," : "");
	}
	printf("]}\n");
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

static const struct row *
find_row(const struct run *R, int prim, int m, int fam)
{
	int i;

	for (i = 0; i < R->nrows; i++)
		if (R->rows[i].prim == prim && R->rows[i].method == m &&
		    R->rows[i].fam == fam)
			return &R->rows[i];
	return NULL;
}

static void
print_table(const struct config *cf, const struct machine *mc,
    const struct run *R)
{
	char b1[NUM_BUFSZ], b2[NUM_BUFSZ], b3[NUM_BUFSZ], b4[NUM_BUFSZ];
	char b5[NUM_BUFSZ];
	int p, i, j;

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
	printf("time: ns per call (need = RC_NEED_T), median of %d batches of "
	    "%ld calls over %d cases, minus the empty loop (loop column)\n",
	    cf->reps, cf->calls, NTIME);
	if (REF_HAVE_Q)
		printf("error: nearest front t against the __float128 "
		    "reference, in ulps (capped at 2^53); wrong = false hits + "
		    "false misses; %d cases per family, ill-conditioned ones "
		    "skipped\n", cf->ncases);
	else
		printf("error: n/a (this compiler has no __float128: no "
		    "reference)\n");
	for (p = 0; p < NBPRIM; p++) {
		int prim = bench_prims[p], any = 0;
		for (i = 0; i < R->nrows; i++)
			any |= R->rows[i].prim == prim;
		if (!any)
			continue;
		printf("\n%s\n%-9s %-9s %8s %6s %8s %8s %8s %6s %6s %6s %5s\n",
		    prim_names[prim], "method", "family", "ns/call", "loop",
		    "med ulp", "p99 ulp", "max ulp", "wrong", "nonfin",
		    "cases", "skip");
		for (i = 0; i < R->nrows; i++) {
			const struct row *rw = &R->rows[i];
			const struct stats *st = &rw->st;
			char w[16], nf[16], sk[16];
			if (rw->prim != prim)
				continue;
			if (st->have) {
				snprintf(w, sizeof w, "%d", st->false_hits +
				    st->false_misses);
				snprintf(nf, sizeof nf, "%d", st->nonfinite);
				snprintf(sk, sizeof sk, "%d", st->skipped +
				    st->ambiguous);
			} else {
				strcpy(w, "n/a");
				strcpy(nf, "n/a");
				strcpy(sk, "n/a");
			}
			printf("%-9s %-9s %8s %6s %8s %8s %8s %6s %6s %6d %5s\n",
			    rc_method_name(rw->method), fam_names[rw->fam],
			    fmt(b1, rw->tm.ns, 4), fmt(b2, rw->tm.loop, 2),
			    cell(b3, st, st->median), cell(b4, st, st->p99),
			    cell(b5, st, st->max), w, nf, st->cases, sk);
		}
		for (i = 0; i < R->nrows; i++) {
			const struct row *rw = &R->rows[i];
			if (rw->prim == prim && rw->method == RC_METHOD_STABLE &&
			    rw->st.first[0])
				printf("stable %s: %s %s\n", fam_names[rw->fam],
				    rw->st.first_u < 0 ? "wrong verdict:" :
				    "worst t:", rw->st.first);
		}
		printf("need (well, ns/call): ");
		for (i = 0, j = 0; i < R->nneed; i++) {
			const struct needrow *nr = &R->need[i];
			if (nr->prim != prim)
				continue;
			printf("%s%s hit %s / t %s / everything %s", j++ ? "; " :
			    "", rc_method_name(nr->method),
			    fmt(b1, nr->tm[0].ns, 3), fmt(b2, nr->tm[1].ns, 3),
			    fmt(b3, nr->tm[2].ns, 3));
		}
		printf("\n");
		{
			const struct row *s = find_row(R, prim,
			    RC_METHOD_STABLE, F_WELL);
			const struct row *t = find_row(R, prim,
			    RC_METHOD_TEXTBOOK, F_WELL);
			if (s && t && t->tm.ns > 0)
				printf("default/textbook time on well: %sx\n",
				    fmt(b1, s->tm.ns / t->tm.ns, 3));
		}
	}
}

/* ------------------------------------------------------------------ */
/* SVG: max ulp error (log scale) against ns per call */

static const char *const method_color[RC_NMETHOD] = {
	"#1b7837", "#d73027", "#4575b4", "#984ea3", "#ff7f00", "#a6761d"
};

#define PW 520		/* panel size */
#define PH 360
#define ML 62		/* margins inside a panel */
#define MR 18
#define MT 28
#define MB 42
#define YLO (-1.0)	/* log10 range of the error axis */
#define YHI 16.0

static double
svg_y(double ulp)
{
	double l = ulp > 0.1 ? log10(ulp) : YLO;

	if (l > YHI)
		l = YHI;
	return MT + (PH - MT - MB) * (YHI - l) / (YHI - YLO);
}

static int
write_svg(FILE *fp, const struct machine *mc, const struct run *R)
{
	int p, i, np = 0, idx = 0, cols = 2, rows;
	char b[NUM_BUFSZ];

	for (p = 0; p < NBPRIM; p++)
		for (i = 0; i < R->nrows; i++)
			if (R->rows[i].prim == bench_prims[p]) {
				np++;
				break;
			}
	if (np == 1)
		cols = 1;
	rows = (np + cols - 1) / cols;
	fprintf(fp, "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
	    "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%d\" "
	    "height=\"%d\" font-family=\"sans-serif\" font-size=\"11\">\n"
	    "<rect width=\"100%%\" height=\"100%%\" fill=\"white\"/>\n",
	    cols * PW, rows * PH + 30);
	fprintf(fp, "<text x=\"10\" y=\"18\" font-size=\"13\">raycalc bench: "
	    "max error (ulps of t, log scale; wrong verdicts as a cross) "
	    "against ns per call, %s, %s%s</text>\n",
	    mc->have_un ? mc->un.machine : "?", mc->date,
	    REF_HAVE_Q ? "" : " (no __float128: errors n/a)");
	for (p = 0; p < NBPRIM; p++) {
		int prim = bench_prims[p], any = 0, m, leg = 0;
		double xmax = 0, x0, y0;
		for (i = 0; i < R->nrows; i++)
			if (R->rows[i].prim == prim) {
				any = 1;
				if (R->rows[i].tm.ns > xmax)
					xmax = R->rows[i].tm.ns;
			}
		if (!any)
			continue;
		xmax = xmax > 0 ? xmax * 1.15 : 1;
		x0 = (idx % cols) * PW;
		y0 = 30 + (idx / cols) * PH;
		idx++;
		fprintf(fp, "<g transform=\"translate(%g,%g)\">\n", x0, y0);
		fprintf(fp, "<rect x=\"%d\" y=\"%d\" width=\"%d\" height=\"%d\" "
		    "fill=\"none\" stroke=\"#444\"/>\n", ML, MT, PW - ML - MR,
		    PH - MT - MB);
		fprintf(fp, "<text x=\"%d\" y=\"%d\" font-size=\"13\" "
		    "font-weight=\"bold\">%s</text>\n", ML, MT - 8,
		    prim_names[prim]);
		for (i = 0; i <= 16; i += 2) {
			double y = svg_y(pow(10, i));
			fprintf(fp, "<line x1=\"%d\" y1=\"%.1f\" x2=\"%d\" "
			    "y2=\"%.1f\" stroke=\"#ddd\"/><text x=\"%d\" "
			    "y=\"%.1f\" text-anchor=\"end\">1e%d</text>\n", ML,
			    y, PW - MR, y, ML - 4, y + 4, i);
		}
		fprintf(fp, "<text x=\"%d\" y=\"%.1f\" text-anchor=\"end\">"
		    "0</text>\n", ML - 4, svg_y(0) + 4);
		for (i = 0; i <= 4; i++) {
			double v = xmax * i / 4, x = ML + (PW - ML - MR) * i /
			    4.0;
			fprintf(fp, "<text x=\"%.1f\" y=\"%d\" text-anchor="
			    "\"middle\">%s</text>\n", x, PH - MB + 14,
			    fmt(b, v, 3));
		}
		fprintf(fp, "<text x=\"%d\" y=\"%d\" text-anchor=\"middle\">"
		    "ns per call</text>\n", (ML + PW - MR) / 2, PH - 12);
		fprintf(fp, "<text transform=\"translate(14,%d) rotate(-90)\" "
		    "text-anchor=\"middle\">max ulp</text>\n",
		    (MT + PH - MB) / 2);
		for (m = 0; m < RC_NMETHOD; m++) {
			if (!method_ok(prim, m))
				continue;
			fprintf(fp, "<circle cx=\"%d\" cy=\"%d\" r=\"4\" "
			    "fill=\"%s\"/><text x=\"%d\" y=\"%d\">%s</text>\n",
			    PW - MR - 80, MT + 12 + 14 * leg, method_color[m],
			    PW - MR - 72, MT + 16 + 14 * leg, rc_method_name(m));
			leg++;
		}
		for (i = 0; i < R->nrows; i++) {
			const struct row *rw = &R->rows[i];
			const struct stats *st = &rw->st;
			double x, y;
			if (rw->prim != prim)
				continue;
			x = ML + (PW - ML - MR) * rw->tm.ns / xmax;
			y = svg_y(st->have && st->tcases ? st->max : 0);
			if (st->have && st->false_hits + st->false_misses > 0)
				fprintf(fp, "<path d=\"M%.1f %.1fl8 8m0 -8l-8 8\" "
				    "stroke=\"%s\" stroke-width=\"2\"/>\n",
				    x - 4, y - 4, method_color[rw->method]);
			else
				fprintf(fp, "<circle cx=\"%.1f\" cy=\"%.1f\" "
				    "r=\"3.5\" fill=\"%s\"/>\n", x, y,
				    method_color[rw->method]);
			fprintf(fp, "<text x=\"%.1f\" y=\"%.1f\" font-size=\"8\" "
			    "fill=\"%s\">%s/%s</text>\n", x + 5, y - 3,
			    method_color[rw->method], rc_method_name(rw->method),
			    fam_names[rw->fam]);
		}
		fprintf(fp, "</g>\n");
	}
	fprintf(fp, "</svg>\n");
	return ferror(fp) ? -1 : 0;
}

/* ------------------------------------------------------------------ */

static const char bench_usage[] =
    "usage: raycalc bench [--quick] [--json] [--svg=FILE] "
    "[--primitive=NAME]\n";

int
bench_main(int argc, char **argv)
{
	struct config cf;
	struct machine mc;
	static struct run R;
	const char *svg = NULL;
	FILE *sfp = NULL;
	int i, p, only = -1;

	memset(&cf, 0, sizeof cf);
	for (i = 1; i < argc; i++) {
		const char *a = argv[i];
		if (strcmp(a, "--quick") == 0)
			cf.quick = 1;
		else if (strcmp(a, "--json") == 0)
			cf.json = 1;
		else if (strncmp(a, "--svg=", 6) == 0 && a[6])
			svg = a + 6;
		else if (strncmp(a, "--primitive=", 12) == 0) {
			only = prim_lookup(a + 12);
			if (only < 0 || prim_fams[only][0] < 0) {
				fprintf(stderr, "raycalc: %s: not a ray primitive "
				    "(sphere, plane, triangle, box, cylinder)\n",
				    a);
				return 2;
			}
		} else if (strcmp(a, "--help") == 0) {
			fputs(bench_usage, stdout);
			return 0;
		} else {
			fprintf(stderr, "raycalc: bench: %s: unknown option "
			    "(try 'raycalc bench --help')\n", a);
			return 2;
		}
	}
	cf.reps = cf.quick ? 5 : 7;
	cf.calls = cf.quick ? 10000 : 100000;
	cf.ncases = cf.quick ? NTIME : 2048;
	if (svg && (sfp = fopen(svg, "w")) == NULL) {
		fprintf(stderr, "raycalc: --svg=%s: cannot open for writing\n",
		    svg);
		return 2;
	}
	machine_get(&mc);
	R.nrows = R.nneed = 0;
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
