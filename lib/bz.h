/*
 * bz.h: exact arithmetic on doubles for the kernels' last word (not
 * installed).
 *
 * A double is an integer times a power of two, and every sign a kernel
 * must decide is the sign of a polynomial in its input doubles.  A
 * "bz" holds such a value exactly: (-1)^neg * W * 2^(L exp), W an unsigned
 * integer of n L-bit limbs (L = RC_LIMB_BITS: 64 where the compiler has
 * a 128-bit integer for the products, else 32).  Unlike floating-point expansions (Shewchuk),
 * nothing here can underflow or overflow, so a sign computed with bz is
 * right over the whole double range, subnormals and 1e308 mixed in one
 * product.  The price is width: the caller gives each value its storage,
 * sized by RC_BZ_CAP below from the degree of the polynomial.
 *
 * Capacity.  A nonzero double is m * 2^e with m < 2^53 and
 * -1074 <= e <= 971, so its value bits lie in [-1074, 1024).  A product of
 * k doubles has its bits in [-1074 k, 1024 k), and a sum of at most 2^s
 * such products in [-1074 k, 1024 k + s): at most 2098 k + s bits, that
 * is (2098 k + s) / L limbs, plus one limb for the alignment of the
 * lowest bit inside its limb, one for the highest and one for a carry.
 * RC_BZ_CAP(k) takes s <= 32 (no kernel sums 2^32 products).
 *
 * Everything here is C11 (with GCC's and Clang's unsigned __int128 where
 * they have it), no allocation; assert() guards every capacity, which
 * the derivation above says can never be exceeded.
 */
#ifndef RC_BZ_H
#define RC_BZ_H

#include <stdint.h>

#include "internal.h"

#if defined(__SIZEOF_INT128__)
typedef uint64_t rc_limb;
__extension__ typedef unsigned __int128 rc_limb2;
#define RC_LIMB_BITS 64
#else
typedef uint32_t rc_limb;
typedef uint64_t rc_limb2;
#define RC_LIMB_BITS 32
#endif

#define RC_BZ_CAP(k) ((2098 * (k) + 32) / RC_LIMB_BITS + 4)

typedef struct rc_bz {
	int neg;		/* 1 when negative (never for zero) */
	int n;			/* limbs in use; 0 for zero */
	int cap;		/* limbs of storage */
	int exp;		/* the value is W * 2^(RC_LIMB_BITS exp) */
	rc_limb *w;		/* W, least significant limb first */
} rc_bz;

/* Declare a bz named name with storage for a degree-k polynomial. */
#define RC_BZ(name, k) \
	rc_limb name##_w_[RC_BZ_CAP(k)]; \
	rc_bz name = { 0, 0, RC_BZ_CAP(k), 0, name##_w_ }

/* z = x (x finite). */
void rc__bz_set(rc_bz *z, double x);
/* z = a + b, z = a - b, z = a * b.  z must not be a or b. */
void rc__bz_add(rc_bz *z, const rc_bz *a, const rc_bz *b);
void rc__bz_sub(rc_bz *z, const rc_bz *a, const rc_bz *b);
void rc__bz_mul(rc_bz *z, const rc_bz *a, const rc_bz *b);
/* z = a; z = a * x, z = a + x * y (x, y finite; z not a). */
void rc__bz_copy(rc_bz *z, const rc_bz *a);
void rc__bz_mul_d(rc_bz *z, const rc_bz *a, double x);
void rc__bz_add_prod(rc_bz *z, const rc_bz *a, double x, double y);
/* z = x - y exactly. */
void rc__bz_diff(rc_bz *z, double x, double y);
/* -1, 0 or 1. */
int rc__bz_sign(const rc_bz *a);
/* sign of a - b */
int rc__bz_cmp(const rc_bz *a, const rc_bz *b);
/*
 * The nearest double to a, with *err >= |a - result| (0 when exact); +-inf
 * beyond the double range (then *err is inf).
 */
double rc__bz_to_double(const rc_bz *a, double *err);
/* a as a double-double with a bound on its error (a dd's worth of bits). */
xd rc__bz_to_xd(const rc_bz *a);
/* floor(log2 |a|) for a != 0 (the position of its top bit). */
int rc__bz_ilogb(const rc_bz *a);
/* z = a * 2^k exactly (z may be a). */
void rc__bz_scale(rc_bz *z, const rc_bz *a, int k);
/*
 * t = num/den (den != 0, both of degree 3 at most) as the nearest double,
 * *err >= |t - num/den| (0 for num = 0, t = +0), and 1 when the exact
 * quotient lies beyond the double range (raycalc.h: then it is no hit,
 * RC_FLAG_OVERFLOW instead), decided exactly: one just past DBL_MAX
 * rounds to DBL_MAX, not to an infinity.
 */
int rc__bz_quot(const rc_bz *num, const rc_bz *den, double *t, double *err);
/*
 * Sign of x + y sqrt(w), w >= 0: the signs when they agree, else the sign
 * of x^2 - y^2 w, which needs storage for their degree (tmp1, tmp2).
 */
int rc__bz_sign_surd(const rc_bz *x, const rc_bz *y, const rc_bz *w,
    rc_bz *tmp1, rc_bz *tmp2);

/*
 * xe: a double-double with a rigorous error bound (an xd) times its own
 * power of two, so that values of any size, each computed from exact bz
 * inputs, combine without underflow or overflow: m * 2^e with
 * 1/2 <= |m.hi| < 1 (or m = 0).  The operations are xd's (Joldes, Muller
 * and Popescu's bounds), the exponents plain integers.
 */
typedef struct xe {
	xd m;
	int e;
} xe;

/* a, within 2^-104 of itself (two roundings of a bz). */
xe rc__xe_bz(const rc_bz *a);
xe rc__xe_d(double x);
xe rc__xe_add(xe a, xe b);
xe rc__xe_neg(xe a);
xe rc__xe_mul(xe a, xe b);
/* a / b; b must be bounded away from zero (|b.m.hi| > 2 b.m.e). */
xe rc__xe_div(xe a, xe b);
xe rc__xe_sqrt(xe a);		/* a >= 0 */
int rc__xe_sign(xe a);		/* -1, 0, 1, or 2 when its bound holds 0 */
/* The nearest double, and a bound on |value - result| (inf beyond range). */
double rc__xe_to_double(xe a, double *err);

/*
 * The roots of A t^2 + 2 B t + C = 0 (A > 0) from their exact
 * coefficients and the exact quarter discriminant B^2 - A C = disc >= 0
 * (the caller's form, which need not cancel): q = -(B + sign(B) sqrt(disc)),
 * roots q/A and C/q, ascending; one root -B/A when disc = 0.  Returns the
 * number of roots, each as xe.
 */
int rc__xe_quad(const rc_bz *A, const rc_bz *B, const rc_bz *C,
    const rc_bz *disc, xe t[2]);

#endif /* RC_BZ_H */
