/*
 * xv.h: an exact-arithmetic oracle for the kernels of raycalc.h.
 *
 * Independent of lib/: nothing of the library is used but the types of
 * raycalc.h.  Every double is the dyadic rational m 2^e it denotes, and
 * every verdict is the sign of a polynomial in the input doubles, so a
 * small arbitrary-precision integer arithmetic decides each one exactly
 * (square roots are never taken: squares are compared instead).
 *
 * Two layers:
 *  - xv_t: exact dyadic numbers, sign and magnitude, the magnitude in
 *    32-bit limbs scaled by a power of 2^32.  Values live in an arena that
 *    the caller empties with xv_release(xv_mark()) around each case; a
 *    value is never modified after it is made.
 *  - xv_case: one kernel's exact answer: status, case, the hits of the
 *    line (each an exact algebraic number), their front flags and the
 *    verdict; xv_hit_* answer questions about an exact hit t.
 */
#ifndef XV_H
#define XV_H

#include <stddef.h>
#include <stdint.h>

#include "raycalc.h"

/* ------------------------------------------------------------------ */
/* Exact dyadic numbers */

typedef struct xv_num xv_num;
typedef const xv_num *xv_t;

/* A position in the arena: everything made after it is freed together. */
typedef struct xv_pos {
	int chunk;
	size_t used;
} xv_pos;

xv_pos	xv_mark(void);
void	xv_release(xv_pos p);
/* Frees the arena itself (at exit, so that leak checkers stay quiet). */
void	xv_arena_free(void);

xv_t	xv_d(double x);			/* x exactly; x finite */
xv_t	xv_i(int64_t v);
xv_t	xv_add(xv_t a, xv_t b);
xv_t	xv_sub(xv_t a, xv_t b);
xv_t	xv_mul(xv_t a, xv_t b);
xv_t	xv_neg(xv_t a);
xv_t	xv_shl(xv_t a, long k);		/* a 2^k, k of either sign */
int	xv_sgn(xv_t a);
int	xv_cmp(xv_t a, xv_t b);		/* sign of a - b */
/* Magnitude bits from the lowest set bit to the highest (0 for zero). */
long	xv_width(xv_t a);
/* a as an int64 when it is an integer that fits: 1, else 0. */
int	xv_to_i64(xv_t a, int64_t *v);
/* a ~ m 2^e with 0.5 <= |m| < 1 (m = 0 for zero), to about 2^-50. */
double	xv_approx(xv_t a, long *e);

/* ------------------------------------------------------------------ */
/* Exact answers of the kernels */

/*
 * An exact t.  XV_LIN: (P + Q sqrt(S)) / R with R > 0, S the case's
 * radicand (Q is NULL for a rational).  XV_QUAD: the smaller (upper = 0)
 * or larger root of the case's qa t^2 + 2 qb t + qc, qa > 0, with a
 * positive discriminant.  at_tmin: the hit is the first point of the
 * ray's interval (contained plane, ray in a cylinder's surface).
 */
enum { XV_LIN, XV_QUAD };
typedef struct xv_root {
	int kind;
	xv_t P, Q, R;
	int upper;
	int at_tmin;
} xv_root;

typedef struct xv_case {
	int prim;		/* enum rc_prim */
	int status;		/* RC_OK, or the (first) error expected */
	int nviol;		/* how many input rules are broken */
	int kase;		/* enum rc_case */
	int nhits;		/* hits of the line: 0, 1 or 2 */
	xv_root hit[RC_MAX_HITS];	/* ascending */
	int front[RC_MAX_HITS];	/* tmin <= t <= tmax exactly */
	int over[RC_MAX_HITS];	/* |t| > DBL_MAX */
	int verdict;		/* some hit is front */
	xv_t S, qa, qb, qc;	/* radicand and quadratic of the roots */
	double tmin, tmax;
} xv_case;

void	xv_sphere(const rc_ray *ray, const rc_sphere *s, xv_case *k);
void	xv_plane(const rc_ray *ray, const rc_plane *pl, xv_case *k);
void	xv_triangle(const rc_ray *ray, const rc_triangle *tri, xv_case *k);
void	xv_quad(const rc_ray *ray, const rc_parallelogram *q, xv_case *k);
void	xv_box(const rc_ray *ray, const rc_box *bx, xv_case *k);
void	xv_cylinder(const rc_ray *ray, const rc_cylinder *cy, xv_case *k);
void	xv_disk(const rc_ray *ray, const rc_disk *dk, xv_case *k);

/* The same case over another interval (front flags and verdict anew). */
void	xv_interval(xv_case *k, double tmin, double tmax);

/* Sign of t_i - x (x finite). */
int	xv_hit_cmp(const xv_case *k, int i, double x);
/* a <= t_i <= b; a may be -inf, b +inf. */
int	xv_hit_in(const xv_case *k, int i, double a, double b);
/* |t_i - t| <= n ulp(t): ulp the spacing of doubles at t (2^-1074 at 0). */
int	xv_hit_near(const xv_case *k, int i, double t, int n);
/* |t_i - t| <= err, err >= 0 (+inf allowed), exactly. */
int	xv_hit_within(const xv_case *k, int i, double t, double err);
/* |t_i| > DBL_MAX */
int	xv_hit_over(const xv_case *k, int i);
/* The double nearest t_i (ties to even); +-inf beyond the range. */
double	xv_hit_round(const xv_case *k, int i);
/* 1 when t_i is exactly the double xv_hit_round gives. */
int	xv_hit_exact(const xv_case *k, int i);

/* Barycentric: the exact sign of each lambda (A, B, C). */
typedef struct xv_bcase {
	int status, nviol;
	int sign[3];
	int inside;		/* all three >= 0 */
} xv_bcase;

void	xv_barycentric(const double A[3], const double B[3],
	    const double C[3], const double P[3], int dim, xv_bcase *k);

/* The spacing of doubles at x: 2^(exponent - 52), 2^-1074 below 2^-1022. */
double	xv_ulp(double x);

#endif /* XV_H */
