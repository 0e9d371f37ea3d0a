/*
 * internal.h: the scaffolding shared by libraycalc's kernels (not
 * installed): the build switches, the dispatch to the FMA copies, and
 * the entry checks and result bookkeeping of every kernel.  The
 * arithmetic they build on (exponents, double-double, bounded "xd"
 * values) is in dd.h, included below.
 *
 * Everything is static inline so that each archive member carries only
 * what it uses and no primitive drags another in at link time.
 */
#ifndef RC_INTERNAL_H
#define RC_INTERNAL_H

#include <assert.h>

#include <float.h>
#include <limits.h>
#include <stddef.h>
#include <stdint.h>
#include <math.h>
#include <string.h>

#include "raycalc.h"

/*
 * Keeps a cold path out of its caller: the hot path's frame then stays
 * small (every callee-saved register a big function spills is paid on
 * every call, before the first test).
 */
#if defined(__GNUC__)
#define RC_NOINLINE __attribute__((noinline))
/* a small helper whose loop must unroll into its caller's straight line */
#define RC_INLINE static inline __attribute__((always_inline))
/* before a loop over 3 coordinates on a hot path: -O2 does not unroll it,
   and unrolled, (i + 1) % 3 and the like fold to constants */
#define RC_UNROLL3 _Pragma("GCC unroll 3")
/* the branch of an entry's shortcut that the common call takes: laid out
   as the fall-through, so that the shortcut runs without a taken jump */
#define RC_LIKELY(x) __builtin_expect(!!(x), 1)
#else
#define RC_LIKELY(x) (x)
#define RC_NOINLINE
#define RC_INLINE static inline
#define RC_UNROLL3
#endif

/*
 * An FMA copy of each kernel.  Without a hardware FMA in the build target,
 * dd_two_prod below is Dekker's split, a dozen and a half operations;
 * where the Makefile finds that the compiler can target FMA, it builds
 * every kernel file a second time with -mfma -DRC_FMA_CLONE, under other
 * names, and the public functions call that copy when the CPU has FMA
 * (RC_DISPATCH).  Both copies give the same bits, as the two-product is
 * exact either way: answers never depend on the CPU.
 */

#if defined(RC_HAVE_FMA_CLONE) && !defined(RC_FMA_CLONE)
#define RC_DISPATCH(name, args) do { \
	if (__builtin_cpu_supports("fma")) \
		return rc__##name##_fma args; \
} while (0)
#else
#define RC_DISPATCH(name, args) do { } while (0)
#endif
/* Each kernel's FMA copy is declared in its own file, beside the
   #define that renames it (RC_FMA_CLONE): no list to keep here. */

#include "dd.h"

/*
 * The FMA copy's vectors (RC_VEC): a 3-vector in lanes 0-2 of one AVX
 * register, lane 3 zero.  Where a kernel's per-coordinate work is the
 * same operations on each coordinate, the FMA copy does them lane by lane
 * (-mfma implies AVX, and the dispatch runs that copy only on a CPU with
 * both): the same IEEE operations, so the same bits as the loop the other
 * copy runs, in a third of the instructions and registers.  Every sum over
 * the coordinates stays a scalar sum in the loop's order.
 */
#if defined(RC_FMA_CLONE) && defined(__AVX__) && defined(__FMA__) && \
    defined(__GNUC__)
#define RC_VEC 1
#include <immintrin.h>

/* p[0..2]; the masked load reads nothing past them */
static inline __m256d
rc__v3(const double *p)
{
	return _mm256_maskload_pd(p, _mm256_set_epi64x(0, -1, -1, -1));
}

/* (x1, x2, x0) and (x2, x0, x1): the coordinates j = i + 1 and k = i + 2
   (mod 3) of a cross product, lane i; AVX has no one-step permute of
   four doubles, so each is a swap of the halves and an interleave */
static inline __m256d
rc__vrot1(__m256d x)
{
	return _mm256_shuffle_pd(_mm256_permute2f128_pd(x, x, 0x00),
	    _mm256_permute2f128_pd(x, x, 0x01), 0x1);
}

static inline __m256d
rc__vrot2(__m256d x)
{
	return _mm256_shuffle_pd(_mm256_permute2f128_pd(x, x, 0x01), x, 0x4);
}

static inline __m256d
rc__vabs(__m256d x)
{
	return _mm256_andnot_pd(_mm256_set1_pd(-0.0), x);
}
#endif

/*
 * Exponent e with 2^(e-1) <= max |v_i| < 2^e.  The zero vector gets a
 * very negative exponent, so that it never wins a max() that picks a
 * common scale (a subnormal radius beside a zero offset must set it).
 */
static inline int
rc__exp3(const double *v)
{
	return rc__expo(fmax(fabs(v[0]), fmax(fabs(v[1]), fabs(v[2]))));
}

static inline int
rc__finite3(const double *v)
{
	return isfinite(v[0]) && isfinite(v[1]) && isfinite(v[2]);
}

static inline int
rc__zero3(const double *v)
{
	return v[0] == 0 && v[1] == 0 && v[2] == 0;
}

/*
 * How the sphere and the cylinder begin: f = o - c exactly, as dd, times
 * 2^-(k0 + ef).  k0 > 0 only when a value is near the top of the range
 * (then o - c could overflow); ef brings max(|f|, len) into [1/2, 1),
 * len being the primitive's largest length (radius, height), which the
 * caller scales by the same 2^-k0 then 2^-ef.
 */
static inline void
rc__center(const double *o0, const double *c0, double len0, dd f[3],
    int *k0p, int *efp)
{
	double m[3];
	int e = rc__exp3(o0), k0 = 0, ef, i;

	if (rc__exp3(c0) > e)
		e = rc__exp3(c0);
	if (rc__expo(len0) > e)
		e = rc__expo(len0);
	if (e > 1000)
		k0 = e - 1000;
	for (i = 0; i < 3; i++) {
		f[i] = dd_two_sum(rc__ldexp(o0[i], -k0), -rc__ldexp(c0[i], -k0));
		m[i] = f[i].hi;
	}
	ef = rc__exp3(m);
	if (rc__expo(rc__ldexp(len0, -k0)) > ef)
		ef = rc__expo(rc__ldexp(len0, -k0));
	for (i = 0; i < 3; i++) {
		f[i].hi = rc__ldexp(f[i].hi, -ef);
		f[i].lo = rc__ldexp(f[i].lo, -ef);
	}
	*k0p = k0;
	*efp = ef;
}

/* ------------------------------------------------------------------ */
/* Entry checks and result bookkeeping, shared by every kernel. */

/*
 * |x| as its bit pattern: for doubles of one sign the integer order is
 * the order of magnitudes, and NaN and the infinities come above every
 * finite value, so one integer max over all inputs rejects the
 * non-finite ones.
 */
static inline uint64_t
rc__abits(double x)
{
	uint64_t b;

	memcpy(&b, &x, sizeof b);
	return b & 0x7fffffffffffffffull;
}

#define RC_BITS_INF	0x7ff0000000000000ull	/* |x| >= this: not finite */

static inline uint64_t
rc__amax3(const double *v)
{
	uint64_t a = rc__abits(v[0]), b = rc__abits(v[1]), c = rc__abits(v[2]);

	a = a > b ? a : b;
	return a > c ? a : c;
}

/*
 * Exact scaling by a power of two, for the fast paths' rescue of inputs
 * whose magnitudes, not whose shapes, are out of the filters' range (a
 * sphere 1e300 across): the k with max |v_i| 2^k in [1, 2), and 1 when
 * every v_i 2^k is the double v_i 2^k exactly.  Scaling up (k >= 0)
 * always is (the largest lands below 2); scaling down is where no
 * nonzero v_i has its lowest set bit below 2^(-1074 - k), so that none
 * of its bits falls under 2^-1074 (a result may be subnormal, exactly).
 * 0 for a NaN, an infinity or all zeros (the caller's general path then
 * says what is wrong, or decides).
 */
static inline int
rc__scale_exp(const double *v, int n, int *k)
{
	int i, e, emax = INT_MIN, lmin = INT_MAX;

	for (i = 0; i < n; i++) {
		uint64_t b = rc__abits(v[i]), m = b & 0xfffffffffffffull;
		int l;

		if (b == 0)
			continue;
		if (b >= RC_BITS_INF)
			return 0;
		e = rc__expo_raw(v[i]) - 1;	/* |v_i| in [2^e, 2^(e+1)) */
		/* the lowest set bit's exponent: of the 53-bit significand
		   (the implicit bit of a normal number), or the subnormal's */
		if (b >> 52)
			m |= 1ull << 52;
#if defined(__GNUC__) || defined(__clang__)
		l = __builtin_ctzll(m);
#else
		for (l = 0; !(m & 1); l++)
			m >>= 1;
#endif
		l += b >> 52 ? (int)(b >> 52) - 1075 : -1074;
		emax = e > emax ? e : emax;
		lmin = l < lmin ? l : lmin;
	}
	if (emax == INT_MIN)
		return 0;
	*k = -emax;
	return *k >= 0 || lmin + *k >= -1074;
}

/* x 2^k when that is exactly a double (finite, and either 0 or normal),
   else NaN: for scaling a t or a bound back. */
static inline double
rc__unscale(double x, int k)
{
	double y;

	if (x == 0)
		return x;
	y = rc__ldexp(x, k);
	return isfinite(y) && fabs(y) >= DBL_MIN ? y : NAN;
}

/*
 * The fast paths' rescue by powers of two (sphere.c's sphere_rescue
 * says why it is exact).  A primitive lists its fields as
 * position (scaled with the ray's origin by 2^kp), free (a normal or
 * an axis: only its direction counts, so it is scaled on its own, to
 * [1, 2)), or a position times a free field (the plane's D = n.p, by
 * both); the ray's direction is scaled by 2^kd, so that every t
 * becomes t 2^(kp - kd).  rc__rescale_in fills the scaled copies r2 and
 * g2 (g2 a copy of the primitive g, gsize bytes) and *ks = kp - kd: 1
 * when every scaling is exact, the interval scales exactly, and some
 * magnitude is far enough from 1 (2^64) for the scaling to be worth it;
 * 0 otherwise (then the caller's general path runs, as before).
 * rc__rescale_out scales the hits' t and t_err back and forms the points
 * from the input as the fast paths form them (fma(t, d, o)); 0 when a t
 * or a bound would not come back exactly (below DBL_MIN, or past
 * DBL_MAX), and the caller runs its general path instead.  The verdict,
 * the case, the fronts, the normals and the lambdas are scale-free.
 */
#define RC__RESCUE_NO (-1)	/* the scaled call would fall back */

/* What a field of a primitive is, for the scaling */
enum {
	RC__POS,	/* a position (or a length): scaled with o, by 2^kp */
	RC__FREE,	/* only its direction counts: scaled to [1, 2) alone */
	RC__POSX	/* a position times a free field's magnitude (the
			   plane's D = n.p): by 2^(kp + that field's k) */
};

struct rc__fields {
	int n;			/* fields */
	size_t off[6];		/* their offsets in the primitive */
	int len[6];		/* their doubles */
	int kind[6];		/* RC__POS, RC__FREE or RC__POSX */
	int with[6];		/* RC__POSX: the free field it goes with */
};

/*
 * The ray's interval for the scaled call, t' = t 2^ks: tmin and tmax
 * scaled exactly (or 0, no rescue).  tmax = inf ends at DBL_MAX (a t
 * beyond the double range is no hit), which in the scaled call is
 * DBL_MAX 2^ks: past the scaled call's own end for ks >= 0, where it may
 * stay inf; for ks < 0 a verdict-only call (need = RC_NEED_HIT), which
 * lists no t that could be checked on the way back, gets it as its
 * tmax.  Other calls list the hit that decides their verdict, and
 * rc__rescale_out refuses a t that does not come back below 2^1023.
 */
static inline int
rc__rescale_t(const rc_ray *ray, rc_ray *r2, unsigned need, int ks)
{
	r2->tmin = rc__unscale(ray->tmin, ks);
	if (ray->tmax != INFINITY)
		r2->tmax = rc__unscale(ray->tmax, ks);
	else if (ks < 0 && (need & ~(unsigned)RC_NEED_HIT) == 0)
		r2->tmax = rc__unscale(DBL_MAX, ks);
	else
		r2->tmax = INFINITY;
	return r2->tmin == r2->tmin && r2->tmax == r2->tmax;
}

static inline int
rc__rescale_in(const rc_ray *ray, rc_ray *r2, const void *g, void *g2,
    size_t gsize, const struct rc__fields *f, unsigned need, int *ks)
{
	double pv[32], x;
	int i, j, n = 3, kp, kd, kf[6], far;

	assert(f->n <= 6);
	/* the free fields' own scales first: a POSX field needs its k */
	for (i = 0; i < f->n; i++) {
		const double *v = (const double *)(const void *)
		    ((const char *)g + f->off[i]);

		kf[i] = 0;
		if (f->kind[i] == RC__FREE &&
		    !rc__scale_exp(v, f->len[i], &kf[i]))
			return 0;
	}
	for (j = 0; j < 3; j++)
		pv[j] = ray->o[j];
	for (i = 0; i < f->n; i++)
		for (j = 0; f->kind[i] != RC__FREE && j < f->len[i]; j++) {
			assert(n < 32);
			memcpy(&x, (const char *)g + f->off[i] + j *
			    sizeof(double), sizeof x);
			/* a POSX value as a position: x 2^k, exactly or not */
			if (f->kind[i] == RC__POSX)
				x = rc__unscale(x, kf[f->with[i]]);
			if (!(x == x))
				return 0;
			pv[n++] = x;
		}
	if (!rc__scale_exp(pv, n, &kp) || !rc__scale_exp(ray->d, 3, &kd))
		return 0;
	far = kp <= -64 || kp >= 64 || kd <= -64 || kd >= 64;
	*r2 = *ray;
	memcpy(g2, g, gsize);
	for (j = 0; j < 3; j++) {
		r2->o[j] = rc__ldexp(ray->o[j], kp);
		r2->d[j] = rc__ldexp(ray->d[j], kd);
	}
	for (i = 0; i < f->n; i++) {
		double *v = (double *)(void *)((char *)g2 + f->off[i]);
		int k = f->kind[i] == RC__FREE ? kf[i] : f->kind[i] == RC__POS ?
		    kp : kp + kf[f->with[i]];

		far |= kf[i] <= -64 || kf[i] >= 64;
		for (j = 0; j < f->len[i]; j++)
			v[j] = rc__ldexp(v[j], k);
	}
	*ks = kp - kd;
	return far && rc__rescale_t(ray, r2, need, *ks);
}

static inline int
rc__rescale_out(const rc_ray *ray, rc_result *res, unsigned need, int ks)
{
	int i, j;

	for (i = 0; i < res->nhits; i++) {
		rc_hit *h = &res->hits[i];

		h->t = rc__unscale(h->t, -ks);
		if (need & RC_NEED_ERR)
			h->t_err = rc__unscale(h->t_err, -ks);
		/*
		 * A t that comes back at 2^1023 or more may lie past DBL_MAX
		 * exactly (one just past it rounds to DBL_MAX), and the scaled
		 * call's interval test knew nothing of that end when it listed
		 * a t: the general path decides it.  Below 2^1023 no certified
		 * t (a few ulps) can reach it.
		 */
		if (!(h->t == h->t) || !(h->t_err == h->t_err) ||
		    !(fabs(h->t) < 0x1p1023))
			return 0;
		if (need & RC_NEED_POINT)
			for (j = 0; j < 3; j++)
				h->point[j] = fma(h->t, ray->d[j], ray->o[j]);
	}
	return 1;
}

/*
 * The header every call writes, and all that a verdict-only answer
 * writes: the verdict, the index of the nearest front hit, the case; no
 * hit listed yet, no flag.
 */
static inline void
rc__head_n(rc_result *res, int hit, int nearest, int nhits, int kase)
{
	res->hit = hit;
	res->nearest = nearest;
	res->nhits = nhits;
	res->kase = kase;
	res->flags = 0;
}

static inline void
rc__head(rc_result *res, int hit, int nearest, int kase)
{
	rc__head_n(res, hit, nearest, 0, kase);
}

/* Zero the result's header and record the status: no hit is readable. */
static inline int
rc__fail(rc_result *res, int status)
{
	if (res)
		rc__head(res, 0, -1, 0);
	return status;
}

/*
 * The entry test of the shortcuts that answer a common call before any
 * dispatch (the caller tests the need and the method): nonzero for a 3D
 * ray over the default interval [0, inf) (tmin = +-0, tmax = +inf) when
 * other, the caller's own condition as bits, is 0.  One
 * integer test, the conditions as bits ORed together: every branch of an
 * entry costs what an operation of the filter does.
 */
static inline int
rc__plain(const rc_ray *ray, unsigned other)
{
	uint64_t lo, hi;

	memcpy(&lo, &ray->tmin, sizeof lo);
	memcpy(&hi, &ray->tmax, sizeof hi);
	return ((lo << 1) | (hi ^ RC_BITS_INF) |
	    (uint64_t)((unsigned)(ray->dim ^ 3) | other)) == 0;
}

/* 1 when x and y have the same sign bit. */
static inline int
rc__same_sign(double x, double y)
{
	uint64_t a, b;

	memcpy(&a, &x, sizeof a);
	memcpy(&b, &y, sizeof b);
	return ((a ^ b) >> 63) == 0;
}

/*
 * A hit with t and front, every other field zero: unrequested fields of
 * a filled hit read zero.  Not by memset, which gcc compiles to rep stos
 * at -O2 and costs more than a fast path's whole arithmetic, nor field by
 * field (13 stores): with the GNU vector extension, six 16-byte stores,
 * t in the first and front in the last (the hit is 8-aligned, hence
 * aligned(8); may_alias, as they cover its ints too).  The store port,
 * not the arithmetic, bounds the textbook shortcuts, whose header and
 * hit once took 15 stores.
 */
#if defined(__GNUC__)
typedef double rc__v2 __attribute__((vector_size(16), aligned(8),
    may_alias));
typedef int rc__i4 __attribute__((vector_size(16), aligned(8), may_alias));
_Static_assert(sizeof(rc_hit) == 6 * sizeof(rc__v2),
    "rc_hit is six 16-byte vectors: 11 doubles and 2 ints, no padding");
_Static_assert(offsetof(rc_hit, front) == 5 * sizeof(rc__v2) + 8 &&
    offsetof(rc_hit, part) == 5 * sizeof(rc__v2) + 12,
    "front and part are the last 16-byte vector's two upper ints");
#endif

static inline void
rc__put_hit(rc_hit *h, double t, int front)
{
#if defined(__GNUC__)
	const rc__v2 z = { 0, 0 };
	rc__v2 *p = (rc__v2 *)h;

	p[0] = (rc__v2){ t, 0 };
	p[1] = z;
	p[2] = z;
	p[3] = z;
	p[4] = z;
	*(rc__i4 *)&p[5] = (rc__i4){ 0, 0, front, 0 };
#else
	int i;

	h->t = t;
	h->t_err = 0;
	for (i = 0; i < 3; i++) {
		h->point[i] = 0;
		h->normal[i] = 0;
		h->bary[i] = 0;
	}
	h->front = front;
	h->part = 0;
#endif
}

/* The next hit, zeroed. */
static inline rc_hit *
rc__new_hit(rc_result *res)
{
	rc_hit *h = &res->hits[res->nhits++];

	rc__put_hit(h, 0, 0);
	return h;
}

/*
 * The textbook shortcuts' roots of a t^2 + b t + c' (sphere_tb, cyl_tb):
 * the notes' (-b -+ sqrt(disc)) / 2a in plain double, as rc__quad_naive
 * computes them, and the header and hits' t and front they give; the
 * caller fills points and normals.  Preconditions (the caller's folded
 * checks): a >= 2^-400 and disc finite, so that both roots are finite.
 */
static inline void
rc__tb_roots(double a, double b, double disc, double lo, double hi,
    unsigned need, rc_result *res)
{
	double s, t0, t1;
	int fr0, fr1, i, kase = (disc >= 0) + (disc > 0);	/* NONE, ONE, TWO */
	rc_hit *h;

	/* each way out writes the header once (see rc__put_hit) */
	assert(a >= 0x1p-400 && fabs(disc) <= DBL_MAX);
	if (disc < 0) {
		rc__head(res, 0, -1, kase);
		return;
	}
	if ((need & ~(unsigned)RC_NEED_HIT) == 0 && lo == 0 &&
	    hi == INFINITY) {
		/*
		 * The larger root (-b + s)/2a, the one that can be >= 0: with
		 * b <= 0 it is, and no root need be computed.  (With b > 0 a
		 * sign test would not do: a negative quotient that underflows
		 * to -0 counts as >= 0.)
		 */
		rc__head(res, b <= 0 || (-b + sqrt(disc)) / (2 * a) >= 0, -1,
		    kase);
		return;
	}
	s = sqrt(disc);
	t0 = (-b - s) / (2 * a);
	fr0 = (t0 >= lo) & (t0 <= hi);
	if (!(need & RC_NEED_ALL)) {
		/* the nearest front root alone: the larger one only when the
		   smaller is not in the interval (one division, mostly) */
		if (!fr0) {
			t0 = (-b + s) / (2 * a);
			if (!((disc > 0) & (t0 >= lo) & (t0 <= hi))) {
				rc__head(res, 0, -1, kase);
				return;
			}
		}
		if ((need & ~(unsigned)RC_NEED_HIT) == 0) {
			rc__head(res, 1, -1, kase);
			return;
		}
		rc__head_n(res, 1, 0, 1, kase);
		rc__put_hit(&res->hits[0], t0, 1);
		return;
	}
	/* every root, front or not */
	t1 = (-b + s) / (2 * a);
	fr1 = (disc > 0) & (t1 >= lo) & (t1 <= hi);
	rc__head(res, fr0 | fr1, fr0 ? 0 : fr1 ? 1 : -1, kase);
	for (i = 0; i <= (disc > 0); i++) {
		h = rc__new_hit(res);
		h->t = i ? t1 : t0;
		h->front = i ? fr1 : fr0;
	}
}

/*
 * The ray's interval.  A hit counts when tmin <= t <= min(tmax, DBL_MAX):
 * a t beyond the double range cannot be reported (RC_FLAG_OVERFLOW), so
 * the verdict must not count it either, whichever path decides it.
 */
static inline double
rc__hi(const rc_ray *ray)
{
	return ray->tmax < DBL_MAX ? ray->tmax : DBL_MAX;
}

/*
 * t >= x and t <= x decided from a t known to within err (t finite,
 * err >= 0): 1 or 0 when the bound settles it, -1 when only an exact
 * comparison can.  fl(t - x) is within u of t - x (exact when small,
 * Sterbenz), so fl(t - x) > err (1 + 2u) proves t - x > err.
 */
static inline int
rc__ge_bound(double t, double err, double x)
{
	double m = err * (1 + 2 * RC_U) + 0x1p-1074;

	if (t - x > m)
		return 1;
	if (x - t > m)
		return 0;
	return -1;
}

/* A vector as the kernels read it: z = 0 in 2D. */
static inline void
rc__vec_in(const double *v, int dim, double out[3])
{
	out[0] = v[0];
	out[1] = v[1];
	out[2] = dim == 2 ? 0 : v[2];
}

/* Order the hits by t (their front flags set) and set hit / nearest. */
void rc__finish_hits(rc_result *res);
/*
 * The common checks of a kernel's full path (status.c), in this order:
 * the dimension (RC_EDIM), a finite origin, direction and interval
 * (RC_ENONFINITE), a valid interval (RC_EINTERVAL), the primitive's own
 * numbers finite (in[0..nin): in[k].n components at in[k].v each;
 * RC_ENONFINITE) and a nonzero direction (RC_EDIRECTION).  Copies o and
 * d with z = 0 in 2D.  The primitive's own checks (a positive radius, a
 * nonzero normal, ...) follow in the caller.
 */
struct rc__in {
	const double *v;
	int n;
};
int rc__ray_in(const rc_ray *ray, int need3, double o[3], double d[3],
    const struct rc__in *in, int nin);

#endif /* RC_INTERNAL_H */
