/*
 * exact.h: exact answers for every valid input (issues 6 and 13):
 * rational arithmetic over arbitrary-precision integers (big.h) and
 * quadratic surds a + b*sqrt(k) with one radical k, a big integer.
 *
 * The exercise's words are read again, as typed: an integer, a
 * terminating decimal (0.25 = 1/4, 1e-3 = 1/1000, 1e-323 = 1/10^323) or
 * a fraction p/q is an exact rational; a value without a word (a
 * default, a scene's) is its double's exact value.  exact_compute() then
 * redoes the derivation of lib/ step by step with those rationals,
 * decides every case and sign exactly and compares the verdict and every
 * reported number with the library's (exact_agrees).
 *
 * Limits, so that a short input cannot take minutes or gigabytes: the
 * numerator and the denominator of every value have at most EXACT_BITS
 * bits (a radicand at most 2*EXACT_BITS), and an input word at most
 * BIG_DEC_DIGITS significant digits and exponents within +-BIG_DEC_EXP
 * (big.h).  A value past them, one that would need two different square
 * roots (the heights along a cylinder axis of non-square |axis|^2 when
 * the roots are irrational), or an allocation that fails, is marked
 * invalid; the printers then show the decimal alone.  A value is never
 * approximate.
 *
 * Canonical strings (JSON; the text uses the same shape with spaces, −
 * and √6, or sqrt(6) under --ascii):
 *
 *	value    = rational | surd
 *	rational = ["-"] int ["/" int]		reduced, denominator > 1
 *	surd     = term				when the rational part is 0
 *	         | whole ("+" | "-") term	when the common denominator is 1
 *	         | "(" whole ("+" | "-") term ")/" int	otherwise
 *	term     = [int "*"] "sqrt(" int ")"	after the common denominator
 *	           ["/" int]			(only when the rational part is 0)
 *	whole    = ["-"] int
 * e.g. "5-sqrt(6)", "(3+2*sqrt(2))/7", "(-1+sqrt(3))/2", "sqrt(3)/2",
 * "-2*sqrt(2)", "3/2".  The radicand k >= 2 is the squarefree part of
 * the numerator and of the denominator, each found by trial division:
 * by every number up to 10^6 for a part below 2^128, by the primes
 * below XS_TRIAL_BIG for a larger one, then a perfect-square test of
 * what is left.  A cofactor left that is not proven squarefree (it is
 * proven when below the cube of the trial bound) may keep a square
 * factor: the value is exact all the same, only not in its simplest
 * form, and X->unsimplified says so.
 */
#ifndef EXACT_H
#define EXACT_H

#include <stddef.h>
#include <stdint.h>

#include "big.h"
#include "cli.h"

/* Bits of a numerator or denominator at most (documented in raycalc(1)). */
#define EXACT_BITS 16384
/* Trial division of radicands above 2^128: the primes below this. */
#define XS_TRIAL_BIG 1000

/*
 * A rational in lowest terms, read-only, owned by the struct exact that
 * computed it (its arena); r == NULL marks an invalid value.
 */
typedef struct xq {
	const rat *r;
} xq;

/* a + b*sqrt(k); k == NULL (and b == 0) for a rational.  Invalid when a
   or b is. */
typedef struct xs {
	xq a, b;
	const big *k;
} xs;

/* An extended value for box slabs: inf = -1, +1 for -inf, +inf. */
typedef struct xe {
	int inf;
	xs v;
} xe;

struct xhit {
	xs t, p[3];
};

struct xnode;			/* one value of the arena (exact.c) */

/* struct exact's slots for a primitive's own values (own, own_i) */
#define EXACT_OWN	16
#define EXACT_OWN_I	8

/*
 * Zero-initialize before the first exact_compute (a static is); every
 * value stays valid until the next exact_compute or exact_free on it.
 */
struct exact {
	int ok;			/* every value below is valid */
	char why[200];		/* otherwise the first reason, one line */
	int agree;		/* verdict and numbers agree with lib/ */
	int vagree;		/* what lib/ promises agrees: every verdict
				   and case, and each hit's t within t_err
				   (a step's value may not, where it cancels
				   past lib/'s precision) */
	char disagree[300];	/* otherwise what differs */
	int kase;		/* enum rc_case, decided exactly */
	int nhits;
	struct xhit hit[2];	/* in the order of ex->res.hits */
	int hits_paired;	/* hit[] matches ex->res.hits one to one */

	/* sphere, cylinder */
	xs a, b, c, b2, ac4, disc, root[2];
	int nroots;
	/* cylinder */
	xs fperp[3], dw, fw, s[2], t_cap[2], rho2[2];
	int side_ok[2], cap_ok[2], caps;
	/* plane and triangle */
	xs D, num, den, t, P[3];
	/* triangle */
	xs N[3], edge[3][3], top[3][3], cross[3][3], dots[3];
	int inside;
	/* triangle and barycentric: lambda for A, B, C */
	xs bary[3];
	/* box */
	xe t_at_min[3], t_at_max[3], t_near[3], t_far[3], tmin, tmax;
	/* barycentric */
	xs ab[3], ac[3], ap[3], bden, num2, num3, bN[3], dist;
	/*
	 * A primitive's own values beyond those above, which the hooks of
	 * its own file (cli/disk.c, cli/quad.c) name by slot and check fit
	 * by a static assertion: the disk's p - c, |p - c|^2 and r^2 (with
	 * D, num, den, t, P); the quad's q, N.N, w, q x v, u x q and the
	 * signs of alpha, 1 - alpha, beta, 1 - beta (with N, D, num, den, t,
	 * P, inside, and alpha, beta in bary).
	 */
	xs own[EXACT_OWN];
	int own_i[EXACT_OWN_I];
	/* the ray's interval [tmin, tmax] as typed (ray_hi_inf: tmax = inf) */
	xs ray_lo, ray_hi;
	int ray_hi_inf;
	/* a radicand may keep a square factor (see the header comment) */
	int unsimplified;
	/* some typed number is not a double: the library sees it rounded,
	   and the two readings may differ (said in disagree) */
	int rounded;

	/* private to exact.c: the arena and the run's state */
	struct xnode *arena;
	int err;		/* first reason a value became invalid */
	int und;		/* some sign could not be decided */
};

/* Output styles of exact_str. */
enum { XS_JSON, XS_UTF8, XS_ASCII };

/*
 * Redo the exercise exactly.  Returns 0 when every value is exact (X->ok),
 * -1 otherwise with the reason in X->why; values that could be computed
 * are still valid (exact_valid).  The verdict comparison is in X->agree.
 */
int	exact_compute(const struct exercise *ex, struct exact *X);

/* Release X's values (X stays reusable). */
void	exact_free(struct exact *X);

/*
 * The exact values that every printer of ex reads, computed once per
 * exercise: *out is X, filled by exact_compute, or NULL under --no-exact
 * (want = opts.exact = 0).  With --exact (want = 1) an incomplete run is
 * a refusal: -1 with "--exact: WHY" in why (n bytes).  Called before
 * anything is printed, so that a refusal is an error like any other
 * (exit 2, or one bad batch line).  Else 0.
 */
int	exact_once(const struct exercise *ex, int want, struct exact *X,
	    struct exact **out, char *why, size_t n);

/* Is v a valid exact value? */
int	exact_valid(const xs *v);

/* Write v in style into buf (n bytes, truncated safely); the length. */
size_t	exact_str(char *buf, size_t n, const xs *v, int style);

/* v in style as a string from malloc, or NULL when out of memory. */
char	*exact_strdup(const xs *v, int style);

/* Are u and v the same valid value?  (Their canonical forms are equal.) */
int	exact_equal(const xs *u, const xs *v);

/*
 * The exact sign of a valid value v (-1, 0, 1), into *sign; 0, or -1
 * when v is not valid or memory ran out (then *sign is not set).
 */
int	exact_sign(const xs *v, int *sign);

/* Does the decimal string s (as num_format writes it) equal v exactly? */
int	exact_is_decimal(const xs *v, const char *s);

/*
 * The outward unit normal (p - c)/r of sphere hit i (0 <= i < X->nhits)
 * exactly, into n[0..2] (n[2] = 0 in 2D), for the printers, after a run
 * of exact_compute(ex, X) on the sphere ex; the values are X's, valid
 * until its next run.  0, or -1 when one is not exact (out of memory,
 * past the size limit).
 */
int	exact_sphere_normal(const struct exercise *ex, struct exact *X, int i,
	    xs *n);

/*
 * The square of ex's number parameter name (param_index finds it; dflt
 * is its double) as typed, exactly, into *sq, in X's arena as above:
 * r^2 for the printers.  0, or -1 when it is not exact.
 */
int	exact_param_sq(const struct exercise *ex, struct exact *X,
	    const char *name, const double *dflt, xs *sq);

/*
 * For the hooks of a primitive's own file (cli/disk.c): exact.c's
 * arithmetic, to be called only from a prim_desc.exact hook, while
 * exact_compute runs X.  xs_param is parameter i of ex as typed (n
 * components; its double dflt when not typed); xs_sgn and xs_cmp the
 * exact sign of v and of x - y (an undecided one marks the run); xs_hit
 * appends the hit o + t d; xs_verdict, xs_check and xs_pair_hits compare
 * with the library's answer in ex->res as the built-in primitives do.
 */
void	xs_param(const struct exercise *ex, struct exact *X, int i,
	    const double *dflt, xs *v, int n);
xs	xs_int(int n);
xs	xs_add(xs x, xs y);
xs	xs_sub(xs x, xs y);
xs	xs_mul(xs x, xs y);
xs	xs_div(xs x, xs y);
xs	xs_dot(const xs *x, const xs *y, int n);
/* r = x - y (n components), r = x cross y, p = o + t d (n components) */
void	xs_vsub(const xs *x, const xs *y, xs *r, int n);
void	xs_cross(const xs *x, const xs *y, xs *r);
void	xs_point(const xs *o, const xs *d, xs t, xs *p, int n);
int	xs_sgn(struct exact *X, xs v);
int	xs_cmp(struct exact *X, xs x, xs y);
void	xs_hit(struct exact *X, const xs *o, const xs *d, xs t, int n);
void	xs_verdict(struct exact *X, const char *what, int exact, int lib);
int	xs_check(struct exact *X, const char *name, const xs *v, double x,
	    double err);
void	xs_pair_hits(const struct exercise *ex, struct exact *X);

#endif
