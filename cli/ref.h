/*
 * ref.h: an independent reference for tests/test_stiff.c and raycalc bench.
 *
 * Every function takes the same double inputs as the library kernels,
 * converts them exactly to __float128 (113-bit significand, 15-bit
 * exponent: products of up to four doubles never overflow or underflow)
 * and evaluates numerically good formulas there: exact sums of exact
 * products (error-free transformations), the Lagrange-identity
 * discriminant, stable roots.  Each result carries a conditioning flag:
 * when an a-priori bound on the reference's own rounding error cannot
 * decide the verdict (ill_case) or cannot guarantee a root to 2^-60
 * relative (ill_t), the caller must skip that case rather than assert.
 *
 * Uses libc/libm only (no libquadmath): the square root is a Newton
 * iteration from a double seed with explicit exponent handling.
 */
#ifndef REF_H
#define REF_H

/*
 * Without __float128 (the compiler does not define __SIZEOF_FLOAT128__)
 * nothing below is declared and REF_HAVE_Q is 0: raycalc bench then
 * reports its error columns as n/a.
 */
#if defined(__SIZEOF_FLOAT128__)
#define REF_HAVE_Q 1

typedef __float128 ref_q;

/* Square root of x >= 0 over the whole __float128 range. */
ref_q ref_sqrtq(ref_q x);
/* |x| */
ref_q ref_fabsq(ref_q x);
/* Nearest double; +-inf beyond the double range. */
double ref_todouble(ref_q x);

/* Quadratic primitives (sphere, infinite cylinder). */
typedef struct ref_quad {
	int n;			/* roots of the line: 0, 2 (1 only if parallel
				   handling gives a single one) */
	int parallel;		/* cylinder: ray parallel to the axis */
	int ill_case;		/* verdict (sign of disc) not decided */
	int ill_t;		/* some root not known to 2^-60 */
	int overflow;		/* some root beyond the double range */
	ref_q disc;		/* sign-carrying discriminant */
	ref_q disc_err;		/* bound on its error */
	ref_q tq[2];		/* roots, ascending */
	ref_q tq_err[2];	/* bounds on their own error */
	double t[2];		/* the same, rounded to double */
} ref_quad;

void ref_sphere(const double o[3], const double d[3], const double c[3],
    double r, ref_quad *out);
/* Infinite cylinder of radius r around c + s*w (w need not be unit). */
void ref_cylinder(const double o[3], const double d[3], const double c[3],
    const double w[3], double r, ref_quad *out);

/* Finite capped cylinder: every hit of the line, ascending, up to 4. */
typedef struct ref_fcyl {
	int n;
	int ill;		/* some hit's existence or value undecided */
	int overflow;
	ref_q tq[4];
	ref_q tq_err[4];
	double t[4];
	int part[4];		/* 0 side, 1 cap at c, 2 cap at c + h w/|w| */
} ref_fcyl;

/* open: the tube without its caps (its side roots within [0, h] only) */
void ref_cylinder_finite(const double o[3], const double d[3],
    const double c[3], const double w[3], double r, double h, int open,
    ref_fcyl *out);

/* Plane p.n = D. */
typedef struct ref_plane {
	int kase;		/* 1 one, 2 parallel, 3 contained */
	int ill;
	int overflow;
	ref_q tq, tq_err;
	double t;
	ref_q num, den;
} ref_plane_r;

void ref_plane(const double o[3], const double d[3], const double n[3],
    double D, ref_plane_r *out);

/* Axis-aligned box, slab by slab. */
typedef struct ref_box {
	int zero[3];		/* d_i == 0 */
	int between[3];		/* zero: min <= o <= max */
	ref_q tq_min[3], tq_max[3];	/* (min - o)/d, (max - o)/d */
	double t_at_min[3], t_at_max[3];
	ref_q tmin, tmax;	/* +-inf-free: valid only when have_* */
	int empty;		/* some zero slab excludes the origin */
	int kase;		/* 0 hit, 1 miss, 2 behind */
	int ill;		/* tmin vs tmax or tmax vs 0 too close */
	int overflow;		/* some slab t beyond the double range */
} ref_box_r;

void ref_box(const double o[3], const double d[3], const double mn[3],
    const double mx[3], ref_box_r *out);

/*
 * Triangle (both sides): edge functions det(d, B-o, C-o) etc. relative
 * to the ray, evaluated exactly (exact whenever the differences V - o
 * are exact in __float128, i.e. exponents within ~59 of each other).
 */
typedef struct ref_tri {
	int parallel;		/* d.N == 0 (exact sign) */
	int inside;		/* all edge functions of one sign (or 0) */
	int ill;		/* verdict or t undecided */
	int ill_bary;
	ref_q tq, tq_err;
	double t;
	ref_q bq[3];
	double bary[3];		/* for A, B, C */
	double bcond;		/* condition of the barycentrics: sum of
				   |terms| of the edge functions over |d.N|
				   (a double method errs by ~eps*bcond) */
} ref_tri;

void ref_triangle(const double o[3], const double d[3], const double A[3],
    const double B[3], const double C[3], ref_tri *out);

#else
#define REF_HAVE_Q 0
#endif /* __SIZEOF_FLOAT128__ */

/*
 * The deterministic generator (xorshift64) that the benchmark and the
 * stiff tests draw their exercises from, so that both can be rerun case
 * for case.  Independent of __float128.
 */
#include <stdint.h>
void	ref_seed(uint64_t s);
uint64_t ref_xs64(void);
double	ref_urand(void);			/* [0, 1) */
double	ref_urange(double lo, double hi);	/* [lo, hi) */
void	ref_set3(double v[3], double x, double y, double z);
void	ref_scale3(double v[3], double s);
void	ref_cross(const double a[3], const double b[3], double r[3]);
void	ref_normalize(double v[3]);
void	ref_unitvec(double v[3]);		/* random, uniform on the sphere */
/* Two unit vectors spanning the plane perpendicular to u. */
void	ref_perp(const double u[3], double e1[3], double e2[3]);
/* d from o at the silhouette of the sphere (c, r), at s*r off its centre. */
void	ref_aim(const double o[3], const double c[3], double r, double s,
	    double d[3]);
/* an s for ref_aim: clear hits, near-rim hits and misses, by k % 4 */
double	ref_pick_s(int k);
void	ref_aim_cylinder(double s, int tilt, double dist, double o[3],
	    double d[3], double c[3], double w[3], double *r);

#endif /* REF_H */
