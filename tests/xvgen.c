/*
 * xvgen.c: the cases of the verdict sweep and fuzzer (xvgen.h).
 *
 * The generator builds most exercises as exact integer configurations --
 * a ray tangent to a sphere at a Pythagorean point, through a triangle's
 * edge at a point with integer coordinates, through a box's corner --
 * and then moves them to every exponent without losing exactness:
 *  - integer rotations (from a quaternion q: M M^T = |q|^4 I, lengths
 *    grow by |q|^2) and signed permutations keep tangency and incidence;
 *  - a translation by an integer keeps everything while the sums stay
 *    below 2^53;
 *  - powers of two: positions by 2^kp, directions by 2^kd (t scales by
 *    2^(kp-kd)); for the affine primitives (plane, triangle, box, 2D
 *    barycentric) also per axis, 2^ax_i, normals by 2^-ax_i;
 *  - through the origin: when the exact incidence point is 0, the
 *    primitive and the ray scale independently, axis by axis (a
 *    subnormal triangle against a ray of unit size, exactly on its edge).
 * An integer v times 2^k is exact when k >= -1074 and v 2^k < 2^1024.
 * A share of the cases is then nudged off the degeneracy: one ulp, a few
 * ulps, or a zero component made tiny (magnitudes mixed in one vector).
 * Plain random inputs, with independent exponents per component, fill
 * the rest.
 */
#include <assert.h>
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "xvgen.h"

/* ------------------------------------------------------------------ */
/* Randomness */

void
xvg_seed(xvg *g, uint64_t seed)
{
	memset(g, 0, sizeof *g);
	g->s = seed ? seed : UINT64_C(0x9e3779b97f4a7c15);
}

/* The state after the bytes: FNV-1a of them (never 0). */
void
xvg_bytes(xvg *g, const uint8_t *b, size_t n)
{
	uint64_t h = UINT64_C(0xcbf29ce484222325);
	size_t i;

	memset(g, 0, sizeof *g);
	g->b = b;
	g->n = n;
	for (i = 0; i < n; i++)
		h = (h ^ b[i]) * UINT64_C(0x100000001b3);
	g->s = h ? h : 1;
}

/*
 * nb random bytes' worth: the fuzzer's bytes while they last, then (and
 * for the sweep) xorshift64, so that every retry loop ends.
 */
static uint64_t
draw(xvg *g, int nb)
{
	uint64_t v = 0;
	int i;

	if (g->b != NULL && g->i < g->n) {
		for (i = 0; i < nb; i++)
			v = v << 8 | (g->i < g->n ? g->b[g->i++] : 0);
		return v;
	}
	g->s ^= g->s << 13;
	g->s ^= g->s >> 7;
	g->s ^= g->s << 17;
	return g->s;
}

uint64_t
xvg_u64(xvg *g)
{
	return draw(g, 8);
}

int64_t
xvg_int(xvg *g, int64_t lo, int64_t hi)
{
	uint64_t r;
	int nb;

	assert(lo <= hi);
	r = (uint64_t)hi - (uint64_t)lo + 1;
	nb = r <= 256 ? 1 : r <= 65536 ? 2 : r <= (1u << 24) ? 3 : 8;
	if (r == 0)		/* the whole int64 range */
		return (int64_t)draw(g, 8);
	return (int64_t)((uint64_t)lo + draw(g, nb) % r);
}

static int
irand(xvg *g, int lo, int hi)
{
	return (int)xvg_int(g, lo, hi);
}

/* true with pct per cent */
static int
chance(xvg *g, int pct)
{
	return irand(g, 0, 99) >= 100 - pct;
}

/* A random double of about 2^k (0.5 <= |x| 2^-k < 1), any k. */
static double
rdouble(xvg *g, int k)
{
	double m = 0.5 + (double)(draw(g, 8) >> 11) * 0x1p-54;

	if (k > 1024)
		k = 1024;
	if (k < -1100)
		k = -1100;
	return (chance(g, 50) ? -1 : 1) * ldexp(m, k);
}

/* A random vector about 2^k; mix: components at independent exponents. */
static void
rvec(xvg *g, double v[3], int k, int mix)
{
	int i, span = mix ? irand(g, 0, 2100) : 3;

	for (i = 0; i < 3; i++) {
		if (chance(g, 10))
			v[i] = chance(g, 50) ? 0.0 : -0.0;
		else
			v[i] = rdouble(g, k - irand(g, 0, span));
	}
}

static int
rexp(xvg *g)
{
	return irand(g, -1074, 1023);
}

/* ------------------------------------------------------------------ */
/* Exact integer configurations */

typedef int64_t iv[3];

#define IMAX ((int64_t)1 << 50)	/* kept below 2^53 with room */

/*
 * The constructions stay below 2^50 for the sweep's seeds; the fuzzer's
 * bytes can steer them past it.  Products are formed in 128 bits, and a
 * value out of range marks the case as not made (xvg_geometry then
 * returns NULL) instead of aborting.
 */
__extension__ typedef __int128 wide;
static int bad_case;

static int64_t
ichk(wide v)
{
	if (!(v > -IMAX && v < IMAX)) {
		bad_case = 1;
		return 0;
	}
	return (int64_t)v;
}

static void
iset(iv r, int64_t x, int64_t y, int64_t z)
{
	r[0] = ichk(x);
	r[1] = ichk(y);
	r[2] = ichk(z);
}

static void
icopy(iv r, const iv a)
{
	memcpy(r, a, sizeof(iv));
}

/* r = a + s b */
static void
iaxpy(iv r, const iv a, int64_t s, const iv b)
{
	int i;

	for (i = 0; i < 3; i++)
		r[i] = ichk((wide)a[i] + (wide)s * b[i]);
}

static void
icross(iv r, const iv a, const iv b)
{
	iv t;

	t[0] = ichk((wide)a[1] * b[2] - (wide)a[2] * b[1]);
	t[1] = ichk((wide)a[2] * b[0] - (wide)a[0] * b[2]);
	t[2] = ichk((wide)a[0] * b[1] - (wide)a[1] * b[0]);
	icopy(r, t);
}

static int64_t
idot(const iv a, const iv b)
{
	return ichk((wide)a[0] * b[0] + (wide)a[1] * b[1] + (wide)a[2] * b[2]);
}

static int
izero(const iv a, int dim)
{
	return a[0] == 0 && a[1] == 0 && (dim == 2 || a[2] == 0);
}

static void
irnd(xvg *g, iv r, int lim, int dim)
{
	int i;

	for (i = 0; i < 3; i++)
		r[i] = i < dim ? irand(g, -lim, lim) : 0;
}

/* a random nonzero vector, zero components likely */
static void
irnd_dir(xvg *g, iv r, int lim, int dim)
{
	int i;

	do {
		for (i = 0; i < 3; i++)
			r[i] = i < dim && !chance(g, 25) ? irand(g, -lim, lim) : 0;
		if (izero(r, dim))
			r[irand(g, 0, dim - 1)] = irand(g, 0, 1) ? 1 : -1;
	} while (izero(r, dim));
}

static int
bitlen64(int64_t v)
{
	uint64_t u = v < 0 ? -(uint64_t)v : (uint64_t)v;
	int n = 0;

	while (u) {
		n++;
		u >>= 1;
	}
	return n;
}

static int
ibits(const iv a)
{
	int i, b = 0;

	for (i = 0; i < 3; i++)
		if (bitlen64(a[i]) > b)
			b = bitlen64(a[i]);
	return b;
}

static int
imax4(int a, int b, int c, int d)
{
	int m = a > b ? a : b;

	m = m > c ? m : c;
	return m > d ? m : d;
}

/* v 2^k, exactly */
static double
ix(int64_t v, int k)
{
	double x;

	if (v == 0)
		return 0;
	assert(k >= -1074 && k + bitlen64(v) <= 1024);
	x = ldexp((double)v, k);
	assert(isfinite(x) && ldexp(x, -k) == (double)v);
	return x;
}

/* Pythagorean triples (2D) and quadruples (3D): a^2 + b^2 (+ c^2) = n^2 */
#define NPYTH 400
static int pyth2[NPYTH][3], npyth2;
static int pyth3[NPYTH][4], npyth3;

static void
pyth_init(void)
{
	int a, b, c, n;

	if (npyth2)
		return;
	for (n = 1; n <= 85 && npyth2 < NPYTH; n++)
		for (a = 0; a <= n; a++)
			for (b = a; b <= n; b++)
				if (a * a + b * b == n * n && npyth2 < NPYTH) {
					pyth2[npyth2][0] = a;
					pyth2[npyth2][1] = b;
					pyth2[npyth2++][2] = n;
				}
	for (n = 1; n <= 45 && npyth3 < NPYTH; n++)
		for (a = 0; a <= n; a++)
			for (b = a; b <= n; b++)
				for (c = b; c <= n; c++)
					if (a * a + b * b + c * c == n * n &&
					    npyth3 < NPYTH) {
						pyth3[npyth3][0] = a;
						pyth3[npyth3][1] = b;
						pyth3[npyth3][2] = c;
						pyth3[npyth3++][3] = n;
					}
}

static const int perm3[6][3] = {
	{ 0, 1, 2 }, { 0, 2, 1 }, { 1, 0, 2 }, { 1, 2, 0 }, { 2, 0, 1 },
	{ 2, 1, 0 }
};

/* r = a signed permutation of base (dim components) times m */
static void
signed_perm(xvg *g, iv r, const int base[3], int dim, int64_t m)
{
	int p = dim == 3 ? irand(g, 0, 5) : irand(g, 0, 1) * 2, i;

	for (i = 0; i < 3; i++)
		r[i] = 0;
	for (i = 0; i < dim; i++) {
		int src = dim == 3 ? perm3[p][i] : (p ? 1 - i : i);

		r[i] = ichk((wide)(irand(g, 0, 1) ? -1 : 1) * base[src] * m);
	}
}

/* A point at integer distance from 0: *n = |u|; base: its table row. */
static const int *
pyth_point(xvg *g, iv u, int dim, int64_t m, int64_t *n)
{
	const int *row;

	pyth_init();
	if (dim == 2) {
		row = pyth2[irand(g, 0, npyth2 - 1)];
		signed_perm(g, u, row, 2, m);
		*n = row[2] * m;
	} else {
		row = pyth3[irand(g, 0, npyth3 - 1)];
		signed_perm(g, u, row, 3, m);
		*n = row[3] * m;
	}
	return row;
}

/*
 * An integer rotation: M M^T = s^2 I, so |M v| = s |v|.  3D from a
 * quaternion q (s = |q|^2), 2D from a triple (p, q, s); identity (s = 1)
 * or a signed permutation half of the time.
 */
typedef struct irot {
	int64_t m[3][3];
	int64_t s;
} irot;

static void
rot_pick(xvg *g, irot *R, int dim)
{
	int i;

	memset(R, 0, sizeof *R);
	R->s = 1;
	if (chance(g, 50)) {
		int p = irand(g, 0, 5);

		for (i = 0; i < 3; i++)
			R->m[i][dim == 3 ? perm3[p][i] : i] =
			    i < dim && irand(g, 0, 1) ? -1 : 1;
		return;
	}
	if (dim == 2) {
		const int *t;

		pyth_init();
		t = pyth2[irand(g, 0, npyth2 < 12 ? npyth2 - 1 : 11)];
		R->m[0][0] = t[0];
		R->m[0][1] = -t[1];
		R->m[1][0] = t[1];
		R->m[1][1] = t[0];
		R->m[2][2] = 1;
		R->s = t[2];
		return;
	}
	{
		int64_t w, x, y, z;

		do {
			w = irand(g, -2, 2);
			x = irand(g, -2, 2);
			y = irand(g, -2, 2);
			z = irand(g, -2, 2);
		} while (w == 0 && x == 0 && y == 0 && z == 0);
		R->s = w * w + x * x + y * y + z * z;
		R->m[0][0] = w * w + x * x - y * y - z * z;
		R->m[0][1] = 2 * (x * y - w * z);
		R->m[0][2] = 2 * (x * z + w * y);
		R->m[1][0] = 2 * (x * y + w * z);
		R->m[1][1] = w * w - x * x + y * y - z * z;
		R->m[1][2] = 2 * (y * z - w * x);
		R->m[2][0] = 2 * (x * z - w * y);
		R->m[2][1] = 2 * (y * z + w * x);
		R->m[2][2] = w * w - x * x - y * y + z * z;
	}
}

static void
rot_apply(const irot *R, iv v)
{
	iv t;
	int i;

	for (i = 0; i < 3; i++)
		t[i] = ichk((wide)R->m[i][0] * v[0] + (wide)R->m[i][1] * v[1] +
		    (wide)R->m[i][2] * v[2]);
	icopy(v, t);
}

/*
 * Exponents for a configuration: positions 2^(kp + ax_i), directions
 * 2^(kd + ax_i), normals 2^(kn - ax_i); ax = 0 unless per-axis scaling
 * is allowed.  bp, bd, bn: the bit lengths of the integers to place.
 */
typedef struct scales {
	int kp, kd, kn, ax[3];
} scales;

/* [lo, hi] for k with k + s ax_i in [-1074, 1023 - bits] on every axis */
static int
krange(const int ax[3], int s, int bits, int *lo, int *hi)
{
	int i;

	*lo = -1074 - s * ax[0];
	*hi = 1023 - bits - s * ax[0];
	for (i = 1; i < 3; i++) {
		if (-1074 - s * ax[i] > *lo)
			*lo = -1074 - s * ax[i];
		if (1023 - bits - s * ax[i] < *hi)
			*hi = 1023 - bits - s * ax[i];
	}
	return *lo <= *hi;
}

/* k in [lo, hi]: uniform, or (half the time) near want */
static int
kpick(xvg *g, int lo, int hi, int want, int near)
{
	int k;

	assert(lo <= hi);
	if (!near)
		return irand(g, lo, hi);
	k = want + irand(g, -near, near);
	return k < lo ? lo : k > hi ? hi : k;
}

/*
 * bD > 0: a constant of bD bits (the plane's D = p.n) is placed at
 * 2^(kp + kn).  Per-axis spans that leave no room are halved until they
 * do; with no span every choice has room.
 */
static void
scales_pick(xvg *g, scales *sc, int peraxis, int bp, int bd, int bn, int bD)
{
	int lo, hi, i, span;

	memset(sc, 0, sizeof *sc);
	span = peraxis && chance(g, 40) ? irand(g, 1, 1000) : 0;
	for (;; span /= 2) {
		for (i = 0; i < 3; i++)
			sc->ax[i] = span ? irand(g, -span, span) : 0;
		if (!krange(sc->ax, 1, bp, &lo, &hi) ||
		    !krange(sc->ax, 1, bd, &lo, &hi) ||
		    !krange(sc->ax, -1, bn, &lo, &hi))
			continue;
		(void)krange(sc->ax, 1, bp, &lo, &hi);
		/* a quarter at unit scale, where other references work too */
		sc->kp = chance(g, 25) ? kpick(g, lo, hi, 0, 4) :
		    irand(g, lo, hi);
		(void)krange(sc->ax, -1, bn, &lo, &hi);
		if (bD > 0) {
			if (-1074 - sc->kp > lo)
				lo = -1074 - sc->kp;
			if (1023 - bD - sc->kp < hi)
				hi = 1023 - bD - sc->kp;
		}
		if (lo <= hi)
			break;
		assert(span > 0);
	}
	sc->kn = kpick(g, lo, hi, 0, chance(g, 50) ? 40 : 0);
	(void)krange(sc->ax, 1, bd, &lo, &hi);
	sc->kd = kpick(g, lo, hi, sc->kp, chance(g, 60) ? 40 : 0);
}

static void
place(double r[3], const iv v, int k, const int ax[3], int s)
{
	int i;

	for (i = 0; i < 3; i++)
		r[i] = ix(v[i], k + s * ax[i]);
}

/* ------------------------------------------------------------------ */
/* Nudges off the exact configuration */

/*
 * One of: one ulp either way, up to 2^12 ulps, a relative 2^-20..2^-52,
 * or for a zero: -0 or a tiny +-2^e well below big (mixed magnitudes).
 */
static void
nudge(xvg *g, double *x, double big)
{
	double y = *x;
	int e, eb;

	(void)frexp(big > 0 ? big : 1, &eb);
	switch (irand(g, 0, 4)) {
	case 0:
		y = nextafter(y, INFINITY);
		break;
	case 1:
		y = nextafter(y, -INFINITY);
		break;
	case 2:
		y = y + irand(g, -4096, 4096) * xv_ulp(y);
		break;
	case 3:
		if (y != 0) {
			y = y * (1 + (irand(g, 0, 1) ? 1 : -1) *
			    ldexp(1, -irand(g, 20, 52)));
			break;
		}
		/* FALLTHROUGH */
	default:
		e = eb - 30 < -1074 ? -1074 : irand(g, -1074, eb - 30);
		y = y == 0 && chance(g, 20) ? -0.0 :
		    y + (irand(g, 0, 1) ? 1 : -1) * ldexp(1, e);
		break;
	}
	if (isfinite(y))
		*x = y;
}

static double
maxabs(double *const *v, int n)
{
	double m = 0;
	int i;

	for (i = 0; i < n; i++)
		if (fabs(*v[i]) > m)
			m = fabs(*v[i]);
	return m;
}

/* With probability pct, nudge one or two of the n slots. */
static void
perturb(xvg *g, double *const *slot, int n, int pct)
{
	int times;

	if (!chance(g, pct))
		return;
	for (times = chance(g, 25) ? 2 : 1; times > 0; times--)
		nudge(g, slot[irand(g, 0, n - 1)], maxabs(slot, n));
}

/* z components of a 2D case are ignored: fill them with junk */
static double
junk(xvg *g)
{
	return chance(g, 50) ? 0 : rdouble(g, rexp(g));
}

/* ------------------------------------------------------------------ */
/* The ray of a random case */

static void
random_ray(xvg *g, rc_ray *ray, int dim, int k)
{
	int i;

	ray->dim = dim;
	rvec(g, ray->o, k + irand(g, -4, 4), chance(g, 30));
	do
		rvec(g, ray->d, chance(g, 50) ? k : rexp(g), chance(g, 30));
	while (ray->d[0] == 0 && ray->d[1] == 0 &&
	    (dim == 2 || ray->d[2] == 0));
	for (i = dim; i < 3; i++) {
		ray->o[i] = junk(g);
		ray->d[i] = junk(g);
	}
	ray->tmin = 0;
	ray->tmax = INFINITY;
}

/* d = target - o in double (rounded): a ray aimed near target */
static void
aim(rc_ray *ray, const double target[3], int dim)
{
	int i;

	for (i = 0; i < dim; i++)
		ray->d[i] = target[i] - ray->o[i];
	if (ray->d[0] == 0 && ray->d[1] == 0 && (dim == 2 || ray->d[2] == 0))
		ray->d[0] = 1;
	for (i = 0; i < dim; i++)
		if (!isfinite(ray->d[i]))
			ray->d[i] = target[i] * 0.5 - ray->o[i] * 0.5;
}

static void
int_ray(rc_ray *ray, const iv o, const iv d, const scales *sc, int dim,
    xvg *g)
{
	int i;

	ray->dim = dim;
	place(ray->o, o, sc->kp, sc->ax, 1);
	place(ray->d, d, sc->kd, sc->ax, 1);
	for (i = dim; i < 3; i++) {
		ray->o[i] = junk(g);
		ray->d[i] = junk(g);
	}
	ray->tmin = 0;
	ray->tmax = INFINITY;
}

/* a translation that keeps sums of b-bit integers exact */
static void
itrans(xvg *g, iv T, int b, int dim, int pct)
{
	int lim = 50 - b, i;

	for (i = 0; i < 3; i++)
		T[i] = 0;
	if (lim < 1 || !chance(g, pct))
		return;
	for (i = 0; i < dim; i++)
		T[i] = chance(g, 30) ? 0 : xvg_int(g, -((int64_t)1 << irand(g,
		    0, lim)), (int64_t)1 << irand(g, 0, lim));
}

/* ------------------------------------------------------------------ */
/* Sphere */

static const char *
gen_sphere(xvg *g, xv_input *in)
{
	rc_sphere *s = &in->u.sphere;
	int dim = chance(g, 25) ? 2 : 3, kind = irand(g, 0, 6), i;
	iv u, u2, v, d, o, c, T;
	int64_t r, m = irand(g, 1, 16), st = irand(g, -6, 6);
	const int *row;
	const char *name;
	scales sc;
	irot R;

	in->prim = RC_PRIM_SPHERE;
	if (kind == 0) {
		int k = rexp(g) - 4;

		random_ray(g, &in->ray, dim, k);
		rvec(g, s->c, k, chance(g, 30));
		s->r = fabs(rdouble(g, k - irand(g, -2, 60)));
		if (!(s->r > 0))
			s->r = 1;
		if (chance(g, 50))
			aim(&in->ray, s->c, dim);
		for (i = dim; i < 3; i++)
			s->c[i] = junk(g);
		return "sphere-random";
	}
	row = pyth_point(g, u, dim, m, &r);
	iset(c, 0, 0, 0);
	/* d perpendicular to u: the tangent plane at u */
	if (dim == 2)
		iset(d, -u[1] * irand(g, 1, 3), u[0] * irand(g, 1, 3), 0);
	else
		do {
			irnd(g, v, 8, 3);
			icross(d, u, v);
		} while (izero(d, 3));
	switch (kind) {
	case 1:		/* tangent at u: d perpendicular to u */
		iaxpy(o, u, -st, d);
		name = "sphere-tangent";
		break;
	case 2:		/* a chord between two points at distance r */
		signed_perm(g, u2, row, dim, m);
		if (memcmp(u, u2, sizeof u) == 0)
			iaxpy(u2, c, -1, u);
		iaxpy(d, u2, -1, u);
		iaxpy(o, u, -st, d);
		name = "sphere-chord";
		break;
	case 3:		/* the origin on the surface */
		icopy(o, u);
		if (chance(g, 40))
			irnd_dir(g, d, 9, dim);
		else if (chance(g, 50))
			iaxpy(d, c, -1, u);
		name = "sphere-surface";
		break;
	case 4:		/* the origin inside, or at the centre */
		for (i = 0; i < 3; i++)
			o[i] = i < dim && chance(g, 60) ? u[i] / 2 : 0;
		irnd_dir(g, d, 9, dim);
		name = "sphere-inside";
		break;
	case 5:		/* a tangent moved out or in by a unit */
		iaxpy(o, u, -st, d);
		o[irand(g, 0, dim - 1)] += irand(g, 0, 1) ? 1 : -1;
		name = "sphere-near-tangent";
		break;
	default:	/* through two points of a larger or smaller sphere */
		iaxpy(o, u, irand(g, 1, 3), u);
		irnd_dir(g, d, 9, dim);
		iaxpy(d, d, -1, o);
		name = "sphere-aimed";
		break;
	}
	rot_pick(g, &R, dim);
	rot_apply(&R, o);
	rot_apply(&R, d);
	r = ichk((wide)r * R.s);
	itrans(g, T, ibits(o) > bitlen64(r) ? ibits(o) : bitlen64(r), dim, 40);
	iaxpy(o, o, 1, T);
	iaxpy(c, c, 1, T);
	{
		int bp = ibits(o) > ibits(c) ? ibits(o) : ibits(c);

		if (bitlen64(r) > bp)
			bp = bitlen64(r);
		scales_pick(g, &sc, 0, bp, ibits(d), 0, 0);
	}
	int_ray(&in->ray, o, d, &sc, dim, g);
	place(s->c, c, sc.kp, sc.ax, 1);
	s->r = ix(r, sc.kp);
	for (i = dim; i < 3; i++)
		s->c[i] = junk(g);
	{
		double *slot[7] = { &in->ray.o[0], &in->ray.o[1],
		    &in->ray.d[0], &in->ray.d[1], &s->c[0], &s->r,
		    &in->ray.o[2] };
		double *slot3[9] = { &in->ray.o[0], &in->ray.o[1],
		    &in->ray.o[2], &in->ray.d[0], &in->ray.d[1],
		    &in->ray.d[2], &s->c[0], &s->c[2], &s->r };

		if (dim == 2)
			perturb(g, slot, 6, 40);
		else
			perturb(g, slot3, 9, 40);
	}
	if (!(s->r > 0))
		s->r = ix(1, sc.kp);
	return name;
}

/* ------------------------------------------------------------------ */
/* Plane */

static const char *
gen_plane(xvg *g, xv_input *in)
{
	rc_plane *pl = &in->u.plane;
	int dim = chance(g, 25) ? 2 : 3, kind = irand(g, 0, 5), i;
	iv n, e1, e2, v, p0, q, o, d, T;
	int64_t D, st = irand(g, -6, 6);
	const char *name;
	scales sc;
	irot R;

	in->prim = RC_PRIM_PLANE;
	memset(pl, 0, sizeof *pl);
	if (kind == 0) {
		int k = rexp(g) - 4;

		random_ray(g, &in->ray, dim, k);
		rvec(g, pl->n, rexp(g), chance(g, 30));
		if (pl->n[0] == 0 && pl->n[1] == 0)
			pl->n[1] = 1;
		pl->has_point = chance(g, 50);
		rvec(g, pl->p, k, chance(g, 30));
		pl->D = rdouble(g, rexp(g));
		for (i = dim; i < 3; i++)
			pl->n[i] = pl->p[i] = junk(g);
		return "plane-random";
	}
	irnd_dir(g, n, 6, dim);
	if (dim == 2) {
		iset(e1, -n[1], n[0], 0);
		icopy(e2, e1);
	} else {
		do {
			irnd(g, v, 4, 3);
			icross(e1, n, v);
		} while (izero(e1, 3));
		do {
			irnd(g, v, 4, 3);
			icross(e2, n, v);
		} while (izero(e2, 3));
	}
	irnd(g, p0, kind == 4 ? 0 : 64, dim);
	iaxpy(q, p0, irand(g, -5, 5), e1);
	iaxpy(q, q, irand(g, -5, 5), e2);
	irnd_dir(g, d, 8, dim);
	switch (kind) {
	case 1:		/* a hit at t = st exactly */
		iaxpy(o, q, -st, d);
		name = "plane-hit";
		break;
	case 2:		/* d in the plane: parallel, or contained */
		iaxpy(d, e1, irand(g, -3, 3), e2);
		if (izero(d, dim))
			icopy(d, e1);
		if (chance(g, 50))
			icopy(o, q);
		else
			iaxpy(o, q, irand(g, 0, 1) ? 1 : -1, n);
		name = "plane-graze";
		break;
	case 3:		/* the origin on the plane */
		icopy(o, q);
		name = "plane-origin-on";
		break;
	default:	/* through 0, the plane too; scaled apart below */
		iset(p0, 0, 0, 0);
		iaxpy(q, p0, irand(g, -3, 3), e1);
		iset(o, -st * d[0], -st * d[1], -st * d[2]);
		name = kind == 4 ? "plane-origin" : "plane-origin-graze";
		if (kind == 5)
			iaxpy(d, e1, irand(g, -3, 3), e2);
		if (izero(d, dim))
			icopy(d, e1);
		break;
	}
	rot_pick(g, &R, dim);
	rot_apply(&R, n);
	rot_apply(&R, o);
	rot_apply(&R, d);
	rot_apply(&R, q);
	itrans(g, T, ibits(o) > ibits(q) ? ibits(o) : ibits(q), dim,
	    kind >= 4 ? 0 : 40);
	iaxpy(o, o, 1, T);
	iaxpy(q, q, 1, T);
	D = idot(q, n);
	scales_pick(g, &sc, 1, imax4(ibits(o), ibits(q), 0, 0), ibits(d),
	    ibits(n), bitlen64(D));
	if (kind >= 4 && chance(g, 70)) {
		/* through 0: the ray's scales apart from the plane's */
		scales s2;

		scales_pick(g, &s2, 1, ibits(o), ibits(d), 0, 0);
		int_ray(&in->ray, o, d, &s2, dim, g);
	} else
		int_ray(&in->ray, o, d, &sc, dim, g);
	place(pl->n, n, sc.kn, sc.ax, -1);
	place(pl->p, q, sc.kp, sc.ax, 1);
	pl->has_point = chance(g, 50);
	pl->D = pl->has_point ? rdouble(g, rexp(g)) : ix(D, sc.kp + sc.kn);
	for (i = dim; i < 3; i++)
		pl->n[i] = pl->p[i] = junk(g);
	{
		double *slot[8] = { &in->ray.o[0], &in->ray.o[1],
		    &in->ray.d[0], &in->ray.d[1], &pl->n[0], &pl->n[1],
		    &in->ray.o[2], &in->ray.d[2] };

		perturb(g, slot, dim == 2 ? 6 : 8, 40);
	}
	if (pl->n[0] == 0 && pl->n[1] == 0 && (dim == 2 || pl->n[2] == 0))
		pl->n[0] = 1;
	return name;
}

/* ------------------------------------------------------------------ */
/* Triangle */

/*
 * Vertices a, b, c (multiples of m, z = 0 in 2D) of a nondegenerate
 * triangle and p = (w0 a + w1 b + w2 c)/m with integer weights summing
 * to m: on an edge, at a vertex, inside, outside, a unit off an edge.
 */
static const char *
tri_point(xvg *g, iv a, iv b, iv c, iv p, int64_t m, int dim)
{
	int64_t w[3];
	iv ab, ac;
	int pat = irand(g, 0, 4), i;
	static const char *const names[5] = {
		"triangle-edge", "triangle-vertex", "triangle-inside",
		"triangle-outside", "triangle-near-edge"
	};

	do {
		irnd(g, a, 12, dim);
		irnd(g, b, 12, dim);
		irnd(g, c, 12, dim);
		iaxpy(ab, b, -1, a);
		iaxpy(ac, c, -1, a);
		icross(p, ab, ac);
	} while (izero(p, 3));
	switch (pat) {
	case 0:		/* an edge: one weight 0 */
		w[0] = irand(g, 0, (int)m);
		w[1] = m - w[0];
		w[2] = 0;
		break;
	case 1:		/* a vertex */
		w[0] = m;
		w[1] = w[2] = 0;
		break;
	case 2:
		w[0] = irand(g, 0, (int)m);
		w[1] = irand(g, 0, (int)(m - w[0]));
		w[2] = m - w[0] - w[1];
		break;
	case 3:
		w[0] = -irand(g, 1, (int)m);
		w[1] = irand(g, 0, (int)(m - w[0]));
		w[2] = m - w[0] - w[1];
		break;
	default:	/* a unit inside or outside an edge */
		w[0] = irand(g, 0, 1) ? 1 : -1;
		w[1] = irand(g, 0, (int)(m - w[0]));
		w[2] = m - w[0] - w[1];
		break;
	}
	/* shuffle which vertex gets which weight */
	{
		int s = irand(g, 0, 5);
		int64_t t[3] = { w[perm3[s][0]], w[perm3[s][1]], w[perm3[s][2]] };

		memcpy(w, t, sizeof t);
	}
	for (i = 0; i < 3; i++)
		p[i] = ichk((wide)w[0] * a[i] + (wide)w[1] * b[i] + (wide)w[2] * c[i]);
	for (i = 0; i < 3; i++) {
		a[i] = ichk((wide)a[i] * m);
		b[i] = ichk((wide)b[i] * m);
		c[i] = ichk((wide)c[i] * m);
	}
	return names[pat];
}

static const char *
gen_triangle(xvg *g, xv_input *in)
{
	rc_triangle *t = &in->u.tri;
	int kind = irand(g, 0, 6), i, origin = 0;
	iv a, b, c, p, o, d, T, x;
	int64_t m = (int64_t)1 << irand(g, 0, 4), st = irand(g, -6, 6), wa;
	const char *name;
	scales sc;
	irot R;

	in->prim = RC_PRIM_TRIANGLE;
	if (kind == 0) {
		int k = rexp(g) - 4;
		double ctr[3];

		random_ray(g, &in->ray, 3, k);
		rvec(g, t->A, k, chance(g, 30));
		rvec(g, t->B, k, chance(g, 30));
		rvec(g, t->C, k, chance(g, 30));
		for (i = 0; i < 3; i++)
			ctr[i] = t->A[i] / 3 + t->B[i] / 3 + t->C[i] / 3;
		if (chance(g, 60))
			aim(&in->ray, chance(g, 50) ? ctr : t->A, 3);
		return "triangle-random";
	}
	name = tri_point(g, a, b, c, p, m, 3);
	irnd_dir(g, d, 8, 3);
	iaxpy(o, p, -st, d);
	switch (kind) {
	case 1:
		break;
	case 2:		/* aimed at a vertex: d = V - o exactly, t = 1 */
		irnd(g, o, 40, 3);
		iaxpy(d, a, -1, o);
		if (izero(d, 3))
			d[2] = 1;
		name = "triangle-vertex-aim";
		break;
	case 3:		/* the other triangle of a shared edge: (b, a, a+b-c) */
		/* p on the shared edge ab (a and b are multiples of m) */
		wa = irand(g, 0, (int)m);
		for (i = 0; i < 3; i++)
			p[i] = (wa * a[i] + (m - wa) * b[i]) / m;
		iaxpy(o, p, -st, d);
		if (chance(g, 50)) {
			icopy(x, c);
			iaxpy(c, a, 1, b);
			iaxpy(c, c, -1, x);
			icopy(x, a);
			icopy(a, b);
			icopy(b, x);
		}
		name = "triangle-shared-edge";
		break;
	case 4:		/* d in the plane: parallel (or in the plane) */
		iaxpy(x, b, -1, a);
		iaxpy(d, c, -1, a);
		iaxpy(d, x, irand(g, -2, 2), d);
		if (izero(d, 3))
			icopy(d, x);
		if (chance(g, 50))
			iaxpy(o, p, -st, d);
		name = "triangle-parallel";
		break;
	case 5:		/* a needle: c a unit off the middle of a long ab */
		iset(a, 0, 0, 0);
		iset(b, (int64_t)2 << irand(g, 4, 24), 0, 0);
		iset(c, b[0] / 2 + irand(g, -2, 2), irand(g, 0, 1) ? 1 : -1,
		    0);
		iset(p, b[0] / 2 * irand(g, 0, 1), 0, 0);
		if (chance(g, 50))
			iset(p, c[0], c[1], 0);
		iaxpy(o, p, -st, d);
		name = "triangle-needle";
		break;
	default:	/* p moved to 0: the triangle and ray scale apart */
		iaxpy(a, a, -1, p);
		iaxpy(b, b, -1, p);
		iaxpy(c, c, -1, p);
		iset(p, 0, 0, 0);
		iaxpy(o, p, -st, d);
		origin = 1;
		name = "triangle-origin";
		break;
	}
	rot_pick(g, &R, 3);
	rot_apply(&R, a);
	rot_apply(&R, b);
	rot_apply(&R, c);
	rot_apply(&R, o);
	rot_apply(&R, d);
	{
		int bp = ibits(a);

		if (ibits(b) > bp)
			bp = ibits(b);
		if (ibits(c) > bp)
			bp = ibits(c);
		if (ibits(o) > bp)
			bp = ibits(o);
		itrans(g, T, bp, 3, origin ? 0 : 30);
		iaxpy(a, a, 1, T);
		iaxpy(b, b, 1, T);
		iaxpy(c, c, 1, T);
		iaxpy(o, o, 1, T);
		bp = imax4(ibits(a), ibits(b), ibits(c), ibits(o));
		scales_pick(g, &sc, 1, bp, ibits(d), 0, 0);
	}
	place(t->A, a, sc.kp, sc.ax, 1);
	place(t->B, b, sc.kp, sc.ax, 1);
	place(t->C, c, sc.kp, sc.ax, 1);
	if (origin) {
		scales s2;

		scales_pick(g, &s2, 1, ibits(o), ibits(d), 0, 0);
		int_ray(&in->ray, o, d, &s2, 3, g);
	} else
		int_ray(&in->ray, o, d, &sc, 3, g);
	{
		double *slot[9] = { &in->ray.o[0], &in->ray.o[1],
		    &in->ray.o[2], &in->ray.d[0], &in->ray.d[1],
		    &in->ray.d[2], &t->A[0], &t->B[1], &t->C[2] };

		perturb(g, slot, 9, 35);
	}
	return name;
}

/* ------------------------------------------------------------------ */
/* Quad */

/*
 * An integer quad Q, u, v (u x v != 0) scaled by m, and the point
 * p = Q m + wa u + wb v of (alpha, beta) = (wa, wb)/m: inside, on an
 * edge (a weight 0 or m), at a corner (both), outside, a unit off an
 * edge or a corner.  Then a ray through p (or the kinds below), rotated,
 * translated, and placed at any scale (1e+-300, subnormals): u and v as
 * differences of positions.
 */
static const char *
gen_quad(xvg *g, xv_input *in)
{
	rc_parallelogram *q = &in->u.quad;
	int kind = irand(g, 0, 5), pat = irand(g, 0, 5), i;
	iv Q, u, v, p, o, d, T, n, x;
	int64_t m = (int64_t)1 << irand(g, 0, 4), st = irand(g, -6, 6), wa, wb;
	const char *name;
	static const char *const names[6] = {
		"quad-inside", "quad-edge", "quad-corner", "quad-outside",
		"quad-near-edge", "quad-near-corner"
	};
	scales sc;
	irot R;

	in->prim = RC_PRIM_QUAD;
	if (kind == 0) {
		int k = rexp(g) - 4;
		double ctr[3];

		random_ray(g, &in->ray, 3, k);
		rvec(g, q->Q, k, chance(g, 30));
		rvec(g, q->u, k, chance(g, 30));
		rvec(g, q->v, k, chance(g, 30));
		for (i = 0; i < 3; i++)
			ctr[i] = q->Q[i] + q->u[i] / 2 + q->v[i] / 2;
		if (chance(g, 60))
			aim(&in->ray, chance(g, 50) ? ctr : q->Q, 3);
		return "quad-random";
	}
	do {
		irnd(g, Q, 12, 3);
		irnd(g, u, 12, 3);
		irnd(g, v, 12, 3);
		icross(n, u, v);
	} while (izero(n, 3));
	switch (pat) {
	case 0:
		wa = irand(g, 0, (int)m);
		wb = irand(g, 0, (int)m);
		break;
	case 1:		/* an edge */
		wa = irand(g, 0, 1) ? m : 0;
		wb = irand(g, 0, (int)m);
		break;
	case 2:		/* a corner */
		wa = irand(g, 0, 1) ? m : 0;
		wb = irand(g, 0, 1) ? m : 0;
		break;
	case 3:
		wa = irand(g, 0, 1) ? -irand(g, 1, (int)m) : m + irand(g, 1,
		    (int)m);
		wb = irand(g, -(int)m, 2 * (int)m);
		break;
	case 4:		/* a unit off an edge, either way */
		wa = irand(g, 0, 1) ? irand(g, -1, 1) : m + irand(g, -1, 1);
		wb = irand(g, 0, (int)m);
		break;
	default:	/* a unit off a corner */
		wa = (irand(g, 0, 1) ? m : 0) + irand(g, -1, 1);
		wb = (irand(g, 0, 1) ? m : 0) + irand(g, -1, 1);
		break;
	}
	if (irand(g, 0, 1)) {	/* the roles of alpha and beta swapped */
		int64_t t = wa;

		wa = wb;
		wb = t;
	}
	name = names[pat];
	for (i = 0; i < 3; i++) {
		Q[i] = ichk((wide)Q[i] * m);
		p[i] = ichk((wide)Q[i] + (wide)wa * u[i] + (wide)wb * v[i]);
		u[i] = ichk((wide)u[i] * m);
		v[i] = ichk((wide)v[i] * m);
	}
	irnd_dir(g, d, 8, 3);
	iaxpy(o, p, -st, d);
	switch (kind) {
	case 1:
		break;
	case 2:		/* the neighbour across the edge Q + u .. Q + u + v:
			   Q2 = Q + u, u2 any with u2 x v != 0, v shared;
			   the ray through the shared edge */
		iaxpy(Q, Q, 1, u);
		do
			irnd(g, u, 12, 3);
		while (icross(n, u, v), izero(n, 3));
		for (i = 0; i < 3; i++)
			u[i] = ichk((wide)u[i] * m);
		wb = irand(g, 0, (int)m);
		for (i = 0; i < 3; i++)
			p[i] = ichk((wide)Q[i] + (wide)wb * v[i] / m);
		iaxpy(o, p, -st, d);
		name = "quad-shared-edge";
		break;
	case 3:		/* d in the plane: parallel, or the ray in it */
		iaxpy(d, u, irand(g, -2, 2), v);
		if (izero(d, 3))
			icopy(d, u);
		if (chance(g, 50))
			iaxpy(o, p, -st, d);
		name = "quad-parallel";
		break;
	case 4:		/* aimed at a corner: d = corner - o, t = 1 */
		irnd(g, o, 40, 3);
		icopy(x, Q);
		if (irand(g, 0, 1))
			iaxpy(x, x, 1, u);
		if (irand(g, 0, 1))
			iaxpy(x, x, 1, v);
		iaxpy(d, x, -1, o);
		if (izero(d, 3))
			d[2] = 1;
		name = "quad-corner-aim";
		break;
	default:	/* p moved to 0: the quad and the ray scale apart */
		iaxpy(Q, Q, -1, p);
		iset(p, 0, 0, 0);
		iaxpy(o, p, -st, d);
		name = "quad-origin";
		break;
	}
	rot_pick(g, &R, 3);
	rot_apply(&R, Q);
	rot_apply(&R, u);
	rot_apply(&R, v);
	rot_apply(&R, o);
	rot_apply(&R, d);
	{
		int bp = imax4(ibits(Q), ibits(u), ibits(v), ibits(o));

		itrans(g, T, bp + 1, 3, kind == 5 ? 0 : 30);
		iaxpy(Q, Q, 1, T);
		iaxpy(o, o, 1, T);
		/* the corner Q + u + v must be exact after scaling too */
		iaxpy(x, Q, 1, u);
		iaxpy(x, x, 1, v);
		bp = imax4(ibits(Q), ibits(x), ibits(o), ibits(u) + 1);
		if (ibits(v) + 1 > bp)
			bp = ibits(v) + 1;
		scales_pick(g, &sc, 1, bp, ibits(d), 0, 0);
	}
	place(q->Q, Q, sc.kp, sc.ax, 1);
	place(q->u, u, sc.kp, sc.ax, 1);
	place(q->v, v, sc.kp, sc.ax, 1);
	int_ray(&in->ray, o, d, &sc, 3, g);
	{
		double *slot[9] = { &in->ray.o[0], &in->ray.o[1],
		    &in->ray.o[2], &in->ray.d[0], &in->ray.d[1],
		    &in->ray.d[2], &q->Q[0], &q->u[1], &q->v[2] };

		perturb(g, slot, 9, 35);
	}
	return name;
}

/* ------------------------------------------------------------------ */
/* Box */

static const char *
gen_box(xvg *g, xv_input *in)
{
	rc_box *bx = &in->u.box;
	int dim = chance(g, 25) ? 2 : 3, kind = irand(g, 0, 5), i, on = 0;
	iv mn, mx, p, o, d, T;
	int64_t st = irand(g, -6, 6);
	const char *name;
	static const char *const names[4] = {
		"box-through", "box-face", "box-edge", "box-corner"
	};
	scales sc;

	in->prim = RC_PRIM_BOX;
	if (kind == 0) {
		int k = rexp(g) - 4;
		double ctr[3];

		random_ray(g, &in->ray, dim, k);
		rvec(g, bx->min, k, chance(g, 30));
		rvec(g, bx->max, k, chance(g, 30));
		for (i = 0; i < 3; i++) {
			if (bx->min[i] > bx->max[i]) {
				double x = bx->min[i];
				bx->min[i] = bx->max[i];
				bx->max[i] = x;
			}
			if (chance(g, 10))
				bx->max[i] = bx->min[i];
			ctr[i] = bx->min[i] / 2 + bx->max[i] / 2;
		}
		if (chance(g, 50))
			aim(&in->ray, ctr, dim);
		for (i = dim; i < 3; i++) {
			bx->min[i] = -fabs(junk(g));
			bx->max[i] = fabs(junk(g));
		}
		return "box-random";
	}
	for (i = 0; i < 3; i++) {
		mn[i] = i < dim ? irand(g, -20, 20) : 0;
		mx[i] = ichk(mn[i] + (i < dim && !chance(g, 15) ?
		    irand(g, 1, 12) : 0));
		/* the target's coordinate: min, max, between or outside */
		switch (i < dim ? irand(g, 0, 3) : 2) {
		case 0:
			p[i] = mn[i];
			on++;
			break;
		case 1:
			p[i] = mx[i];
			on++;
			break;
		case 2:
			p[i] = mn[i] + (mx[i] - mn[i]) / 2;
			on += p[i] == mn[i] && i < dim;
			break;
		default:
			p[i] = irand(g, 0, 1) ? mn[i] - irand(g, 1, 3) :
			    mx[i] + irand(g, 1, 3);
			break;
		}
	}
	name = names[on > 3 ? 3 : on];
	irnd_dir(g, d, 6, dim);
	switch (kind) {
	case 1:
		iaxpy(o, p, -st, d);
		break;
	case 2:		/* along a face: d_i = 0 with o_i at min or max */
		i = irand(g, 0, dim - 1);
		d[i] = 0;
		if (izero(d, dim))
			d[(i + 1) % dim] = 1;
		p[i] = irand(g, 0, 1) ? mn[i] : mx[i];
		iaxpy(o, p, -st, d);
		name = "box-along-face";
		break;
	case 3:		/* the target at 0: box and ray scale apart */
		iaxpy(mn, mn, -1, p);
		iaxpy(mx, mx, -1, p);
		iset(p, 0, 0, 0);
		iaxpy(o, p, -st, d);
		name = "box-origin";
		break;
	case 4:		/* from just past a face, away: t rounds to -0 */
		for (i = 0; i < 3; i++)
			p[i] = mn[i] + (mx[i] - mn[i]) / 2;
		icopy(o, p);
		i = irand(g, 0, dim - 1);
		o[i] = 0;
		mx[i] = 0;
		mn[i] = -irand(g, 0, 8);
		iset(d, 0, 0, 0);
		d[i] = 1;
		name = "box-tiny-behind";
		break;
	default:	/* a zero-thickness box */
		i = irand(g, 0, dim - 1);
		mx[i] = mn[i];
		p[i] = mn[i];
		iaxpy(o, p, -st, d);
		name = "box-flat";
		break;
	}
	itrans(g, T, imax4(ibits(mn), ibits(mx), ibits(o), 0), dim,
	    kind == 3 || kind == 4 ? 0 : 30);
	iaxpy(mn, mn, 1, T);
	iaxpy(mx, mx, 1, T);
	iaxpy(o, o, 1, T);
	{
		int bp = ibits(mn) > ibits(mx) ? ibits(mn) : ibits(mx);

		if (ibits(o) > bp)
			bp = ibits(o);
		scales_pick(g, &sc, 1, bp, ibits(d), 0, 0);
	}
	place(bx->min, mn, sc.kp, sc.ax, 1);
	place(bx->max, mx, sc.kp, sc.ax, 1);
	if (kind == 3 && chance(g, 70)) {
		scales s2;

		scales_pick(g, &s2, 1, ibits(o), ibits(d), 0, 0);
		int_ray(&in->ray, o, d, &s2, dim, g);
	} else
		int_ray(&in->ray, o, d, &sc, dim, g);
	if (kind == 4) {
		/* o_i a tiny step past max_i = 0, d_i huge */
		for (i = 0; i < dim; i++)
			if (in->ray.d[i] != 0) {
				in->ray.o[i] = ldexp(1, irand(g, -1074, -900));
				in->ray.d[i] = ldexp(1, irand(g, 900, 1023));
			}
	}
	for (i = 0; i < dim; i++) {
		if (in->ray.d[i] == 0 && chance(g, 30))
			in->ray.d[i] = -0.0;
		if (in->ray.o[i] == 0 && chance(g, 30))
			in->ray.o[i] = -0.0;
	}
	for (i = dim; i < 3; i++) {
		bx->min[i] = -fabs(junk(g));
		bx->max[i] = fabs(junk(g));
	}
	if (kind != 4) {
		double *slot[8] = { &in->ray.o[0], &in->ray.o[1],
		    &in->ray.d[0], &in->ray.d[1], &bx->min[0], &bx->max[1],
		    &in->ray.o[2], &in->ray.d[2] };

		perturb(g, slot, dim == 2 ? 6 : 8, 35);
		for (i = 0; i < dim; i++)
			if (bx->min[i] > bx->max[i])
				bx->max[i] = bx->min[i];
	}
	return name;
}

/* ------------------------------------------------------------------ */
/* Cylinder */

static const char *
gen_cylinder(xvg *g, xv_input *in)
{
	rc_cylinder *cy = &in->u.cyl;
	int kind = irand(g, 0, 6);
	iv u, u2, w, o, d, c, T, e, x;
	int64_t r, h = 0, m = irand(g, 1, 8), st = irand(g, -6, 6), z0;
	int64_t wz = irand(g, 1, 4) * (irand(g, 0, 1) ? 1 : -1);
	const int *row;
	const char *name;
	scales sc;
	irot R;
	int kw;

	in->prim = RC_PRIM_CYLINDER;
	if (kind == 0) {
		int k = rexp(g) - 4;

		random_ray(g, &in->ray, 3, k);
		rvec(g, cy->c, k, chance(g, 30));
		do
			rvec(g, cy->axis, rexp(g), chance(g, 30));
		while (cy->axis[0] == 0 && cy->axis[1] == 0 &&
		    cy->axis[2] == 0);
		cy->r = fabs(rdouble(g, k - irand(g, -2, 60)));
		if (!(cy->r > 0))
			cy->r = 1;
		cy->h = chance(g, 50) ? 0 : fabs(rdouble(g, k + irand(g, -8, 4)));
		if (chance(g, 50))
			aim(&in->ray, cy->c, 3);
		cy->open = cy->h > 0 && chance(g, 30);
		return "cylinder-random";
	}
	/* canonical frame: axis z through 0, caps at z = 0 and z = h */
	pyth_init();
	do
		row = pyth2[irand(g, 0, npyth2 - 1)];
	while (row[0] == 0 && chance(g, 50));
	signed_perm(g, u, row, 2, m);
	r = row[2] * m;
	iset(w, 0, 0, wz);
	iset(c, 0, 0, 0);
	iset(e, 0, 0, 1);
	h = chance(g, 50) || kind == 5 ? irand(g, 1, 40) : 0;
	z0 = h ? irand(g, 0, (int)h) : irand(g, -20, 20);
	switch (kind) {
	case 1:		/* tangent to the side at u + z0 e */
		iset(d, -u[1] * irand(g, 1, 3), u[0] * irand(g, 1, 3),
		    irand(g, -4, 4));
		iaxpy(x, u, z0, e);
		iaxpy(o, x, -st, d);
		name = "cylinder-tangent";
		break;
	case 2:		/* a chord between two points of the side */
		signed_perm(g, u2, row, 2, m);
		iaxpy(x, u, z0, e);
		iaxpy(u2, u2, h ? irand(g, 0, (int)h) : irand(g, -20, 20), e);
		iaxpy(d, u2, -1, x);
		if (izero(d, 3))
			iset(d, 1, 0, 1);
		iaxpy(o, x, -st, d);
		name = "cylinder-chord";
		break;
	case 3:		/* parallel to the axis: on, inside or outside */
		iset(d, 0, 0, irand(g, 1, 5) * (irand(g, 0, 1) ? 1 : -1));
		switch (irand(g, 0, 2)) {
		case 0:
			icopy(x, u);
			break;
		case 1:
			iset(x, u[0] / 2, u[1] / 2, 0);
			break;
		default:
			iaxpy(x, u, irand(g, 0, 1) ? 1 : -1, u);
			x[0] += irand(g, -1, 1);
			break;
		}
		iaxpy(o, x, irand(g, -30, 30), e);
		name = "cylinder-parallel";
		break;
	case 4:		/* the origin on the side */
		iaxpy(o, u, z0, e);
		irnd_dir(g, d, 6, 3);
		if (chance(g, 30))
			iset(d, -u[0], -u[1], irand(g, -3, 3));
		name = "cylinder-surface";
		break;
	case 5:		/* rims, caps and the cap centres */
		signed_perm(g, u2, row, 2, m);
		iaxpy(u2, u2, h, e);		/* on the far rim */
		switch (irand(g, 0, 3)) {
		case 0:		/* rim to rim */
			iaxpy(d, u2, -1, u);
			iaxpy(o, u, -st, d);
			break;
		case 1:		/* through a rim point, any direction */
			irnd_dir(g, d, 6, 3);
			iaxpy(o, irand(g, 0, 1) ? u : u2, -st, d);
			break;
		case 2:		/* through a cap centre */
			irnd_dir(g, d, 6, 3);
			iset(x, 0, 0, irand(g, 0, 1) ? h : 0);
			iaxpy(o, x, -st, d);
			break;
		default:	/* the origin on a cap */
			iset(o, u[0] / 2, u[1] / 2, irand(g, 0, 1) ? h : 0);
			irnd_dir(g, d, 6, 3);
			break;
		}
		name = "cylinder-rim";
		break;
	default:	/* aimed between the axis and beyond the side */
		iset(x, u[0] * irand(g, 0, 2) / 2, u[1] * irand(g, 0, 2) / 2,
		    irand(g, -5, 45));
		irnd_dir(g, d, 6, 3);
		iaxpy(o, x, -st, d);
		name = "cylinder-aimed";
		break;
	}
	rot_pick(g, &R, 3);
	rot_apply(&R, w);
	rot_apply(&R, o);
	rot_apply(&R, d);
	r = ichk((wide)r * R.s);
	h = ichk((wide)h * R.s);
	itrans(g, T, ibits(o) + 2, 3, 30);
	iaxpy(o, o, 1, T);
	iaxpy(c, c, 1, T);
	{
		int bp = ibits(o) > ibits(c) ? ibits(o) : ibits(c);

		if (bitlen64(r) > bp)
			bp = bitlen64(r);
		if (bitlen64(h) > bp)
			bp = bitlen64(h);
		scales_pick(g, &sc, 0, bp, ibits(d), 0, 0);
	}
	int_ray(&in->ray, o, d, &sc, 3, g);
	place(cy->c, c, sc.kp, sc.ax, 1);
	kw = irand(g, -1074, 1023 - ibits(w));
	place(cy->axis, w, chance(g, 50) ? 0 : kw, sc.ax, 1);
	cy->r = ix(r, sc.kp);
	cy->h = ix(h, sc.kp);
	{
		double *slot[10] = { &in->ray.o[0], &in->ray.o[1],
		    &in->ray.o[2], &in->ray.d[0], &in->ray.d[1],
		    &in->ray.d[2], &cy->axis[0], &cy->axis[1], &cy->r,
		    &cy->h };

		perturb(g, slot, h ? 10 : 9, 35);
	}
	if (!(cy->r > 0))
		cy->r = ix(1, sc.kp);
	if (cy->h < 0)
		cy->h = 0;
	if (cy->axis[0] == 0 && cy->axis[1] == 0 && cy->axis[2] == 0)
		cy->axis[2] = 1;
	/* the open tube (caps=no) in a third of the finite ones: its rims
	   and the roots just inside or outside the slab */
	cy->open = cy->h > 0 && chance(g, 33);
	return name;
}

/* ------------------------------------------------------------------ */
/* Barycentric */

static const char *
gen_bary(xvg *g, xv_input *in)
{
	xv_bary_in *y = &in->u.bary;
	int dim = chance(g, 50) ? 2 : 3, kind = irand(g, 0, 3), i;
	iv a, b, c, p, N, T;
	int64_t m = (int64_t)1 << irand(g, 0, 4);
	const char *name;
	scales sc;
	irot R;

	in->prim = RC_PRIM_BARYCENTRIC;
	memset(&in->ray, 0, sizeof in->ray);
	y->dim = dim;
	if (kind == 0) {	/* every component at its own exponent */
		int k = rexp(g) - 2;

		rvec(g, y->A, k, 1);
		rvec(g, y->B, k, 1);
		rvec(g, y->C, k, 1);
		rvec(g, y->P, k, chance(g, 50));
		name = "bary-random";
	} else if (kind == 1) {
		/* long thin triangles over many magnitudes, p near an edge */
		for (i = 0; i < 3; i++) {
			y->A[i] = chance(g, 20) ? 0 : rdouble(g, rexp(g));
			y->B[i] = chance(g, 20) ? 0 : rdouble(g, rexp(g));
			y->C[i] = chance(g, 20) ? 0 : rdouble(g, rexp(g));
		}
		for (i = 0; i < 3; i++)
			switch (irand(g, 0, 3)) {
			case 0:
				y->P[i] = y->B[i] * 0.5 + y->C[i] * 0.5;
				break;
			case 1:
				y->P[i] = 0;
				break;
			case 2:
				y->P[i] = y->A[i];
				break;
			default:
				y->P[i] = nextafter(y->B[i], chance(g, 50) ?
				    INFINITY : -INFINITY);
				break;
			}
		name = "bary-thin";
	} else {
		name = tri_point(g, a, b, c, p, m, dim);
		name = strchr(name, '-');
		name = !strcmp(name, "-edge") ? "bary-edge" :
		    !strcmp(name, "-vertex") ? "bary-vertex" :
		    !strcmp(name, "-inside") ? "bary-inside" :
		    !strcmp(name, "-outside") ? "bary-outside" :
		    "bary-near-edge";
		if (dim == 3 && kind == 3) {
			/* p off the plane along N: its projection stays */
			iv ab, ac;

			iaxpy(ab, b, -1, a);
			iaxpy(ac, c, -1, a);
			icross(N, ab, ac);
			iaxpy(p, p, irand(g, -3, 3), N);
		}
		rot_pick(g, &R, dim);
		rot_apply(&R, a);
		rot_apply(&R, b);
		rot_apply(&R, c);
		rot_apply(&R, p);
		{
			int bp = ibits(a);

			if (ibits(b) > bp)
				bp = ibits(b);
			if (ibits(c) > bp)
				bp = ibits(c);
			if (ibits(p) > bp)
				bp = ibits(p);
			itrans(g, T, bp, dim, 30);
			iaxpy(a, a, 1, T);
			iaxpy(b, b, 1, T);
			iaxpy(c, c, 1, T);
			iaxpy(p, p, 1, T);
			bp = imax4(ibits(a), ibits(b), ibits(c), ibits(p));
			/* 2D lambdas are affine invariant, 3D ones are not */
			scales_pick(g, &sc, dim == 2, bp, 0, 0, 0);
		}
		place(y->A, a, sc.kp, sc.ax, 1);
		place(y->B, b, sc.kp, sc.ax, 1);
		place(y->C, c, sc.kp, sc.ax, 1);
		place(y->P, p, sc.kp, sc.ax, 1);
		{
			double *slot[6] = { &y->P[0], &y->P[1], &y->A[0],
			    &y->B[1], &y->C[0], &y->P[2] };

			perturb(g, slot, dim == 2 ? 5 : 6, 30);
		}
	}
	for (i = dim; i < 3; i++)
		y->A[i] = y->B[i] = y->C[i] = y->P[i] = junk(g);
	return name;
}

/* ------------------------------------------------------------------ */
/* Disk */

/*
 * A disk from an exact configuration: u at integer distance r = |u|
 * from the centre (a Pythagorean quadruple times m) and the normal
 * n = u x v across it, so that c + u lies on the rim exactly.  The ray
 * goes through that rim point, or with r one more or less (just inside
 * or outside by a unit), through the centre, through c + u + w with
 * w = n x u in the plane (beyond the rim), starts on the rim, or runs in
 * the plane (d across n: parallel, or the ray in it).  Then rotated,
 * translated, scaled by powers of two over the whole range (subnormal
 * to 1e300) and nudged by ulps, as the other primitives' cases.
 */
static const char *
gen_disk(xvg *g, xv_input *in)
{
	rc_disk *dk = &in->u.disk;
	int kind = irand(g, 0, 6);
	iv u, v, w, n, p, o, d, c, T;
	int64_t r, m = irand(g, 1, 16), st = irand(g, -6, 6);
	const char *name;
	scales sc;
	irot R;

	in->prim = RC_PRIM_DISK;
	memset(dk, 0, sizeof *dk);
	if (kind == 0) {
		int k = rexp(g) - 4;

		random_ray(g, &in->ray, 3, k);
		rvec(g, dk->c, k, chance(g, 30));
		rvec(g, dk->n, rexp(g), chance(g, 30));
		if (dk->n[0] == 0 && dk->n[1] == 0 && dk->n[2] == 0)
			dk->n[2] = 1;
		dk->r = fabs(rdouble(g, k - irand(g, -2, 60)));
		if (!(dk->r > 0))
			dk->r = 1;
		if (chance(g, 50))
			aim(&in->ray, dk->c, 3);
		return "disk-random";
	}
	(void)pyth_point(g, u, 3, m, &r);
	do {
		irnd(g, v, 8, 3);
		icross(n, u, v);
	} while (izero(n, 3));
	iset(c, 0, 0, 0);
	icopy(p, u);
	irnd_dir(g, d, 8, 3);
	switch (kind) {
	case 1:		/* through the rim */
		name = "disk-rim";
		break;
	case 2:		/* the rim a unit farther or nearer */
		r += irand(g, 0, 1) || r == 1 ? 1 : -1;
		name = "disk-rim-unit";
		break;
	case 3:		/* through the centre */
		iset(p, 0, 0, 0);
		name = "disk-centre";
		break;
	case 4:		/* in the plane: parallel, or the ray in it */
		icross(d, n, u);
		if (chance(g, 50))
			icopy(d, u);
		name = "disk-graze";
		break;
	case 5:		/* from the rim */
		st = 0;
		name = "disk-origin-rim";
		break;
	default:	/* beyond the rim, in the plane */
		icross(w, n, u);
		iaxpy(p, u, 1, w);
		name = "disk-beyond";
		break;
	}
	iaxpy(o, p, -st, d);
	if (kind == 4 && chance(g, 50))
		iaxpy(o, o, irand(g, 0, 1) ? 1 : -1, n);
	rot_pick(g, &R, 3);
	rot_apply(&R, o);
	rot_apply(&R, d);
	rot_apply(&R, n);
	r = ichk((wide)r * R.s);
	itrans(g, T, ibits(o) > bitlen64(r) ? ibits(o) : bitlen64(r), 3, 40);
	iaxpy(o, o, 1, T);
	iaxpy(c, c, 1, T);
	{
		int bp = ibits(o) > ibits(c) ? ibits(o) : ibits(c);

		if (bitlen64(r) > bp)
			bp = bitlen64(r);
		scales_pick(g, &sc, 0, bp, ibits(d), ibits(n), 0);
	}
	int_ray(&in->ray, o, d, &sc, 3, g);
	place(dk->c, c, sc.kp, sc.ax, 1);
	place(dk->n, n, sc.kn, sc.ax, -1);
	dk->r = ix(r, sc.kp);
	{
		double *slot[11] = { &in->ray.o[0], &in->ray.o[1],
		    &in->ray.o[2], &in->ray.d[0], &in->ray.d[1],
		    &in->ray.d[2], &dk->c[0], &dk->c[1], &dk->n[0],
		    &dk->n[2], &dk->r };

		perturb(g, slot, 11, 40);
	}
	if (dk->n[0] == 0 && dk->n[1] == 0 && dk->n[2] == 0)
		dk->n[2] = 1;
	if (!(dk->r > 0))
		dk->r = ix(1, sc.kp);
	return name;
}

static const char *
gen_any(xvg *g, int prim, xv_input *in)
{
	switch (prim) {
	case RC_PRIM_SPHERE:
		return gen_sphere(g, in);
	case RC_PRIM_PLANE:
		return gen_plane(g, in);
	case RC_PRIM_TRIANGLE:
		return gen_triangle(g, in);
	case RC_PRIM_BOX:
		return gen_box(g, in);
	case RC_PRIM_CYLINDER:
		return gen_cylinder(g, in);
	case RC_PRIM_DISK:
		return gen_disk(g, in);
	case RC_PRIM_QUAD:
		return gen_quad(g, in);
	default:
		assert(prim == RC_PRIM_BARYCENTRIC);
		return gen_bary(g, in);
	}
}

const char *
xvg_geometry(xvg *g, int prim, xv_input *in)
{
	const char *name;

	memset(in, 0, sizeof *in);
	bad_case = 0;
	name = gen_any(g, prim, in);
	return bad_case ? NULL : name;
}

/* ------------------------------------------------------------------ */
/* The interval */

/* x moved by j doubles (j in -1..1), within +-DBL_MAX */
static double
step(double x, int j)
{
	if (j > 0)
		x = nextafter(x, INFINITY);
	else if (j < 0)
		x = nextafter(x, -INFINITY);
	return x > DBL_MAX ? DBL_MAX : x < -DBL_MAX ? -DBL_MAX : x;
}

void
xvg_interval(xvg *g, xv_input *in, xv_case *k)
{
	double h[RC_MAX_HITS], x, tmin = 0, tmax = INFINITY;
	int i, n = k->status == RC_OK ? k->nhits : 0;

	if (k->status != RC_OK)
		return;
	for (i = 0; i < n; i++) {
		h[i] = xv_hit_round(k, i);
		h[i] = h[i] > DBL_MAX ? DBL_MAX : h[i] < -DBL_MAX ? -DBL_MAX :
		    h[i];
	}
	x = n ? h[irand(g, 0, n - 1)] : chance(g, 50) ? 1 : rdouble(g, rexp(g));
	switch (irand(g, 0, 11)) {
	case 4:		/* the interval starts at a hit, or an ulp off */
		tmin = step(x, irand(g, -1, 1));
		break;
	case 5:		/* it ends there */
		tmin = chance(g, 50) ? 0 : -fabs(rdouble(g, rexp(g)));
		tmax = step(x, irand(g, -1, 1));
		break;
	case 6:		/* a single point at (or next to) a hit */
		tmin = tmax = step(x, irand(g, -1, 1));
		break;
	case 7:		/* random, negative start */
		tmin = -fabs(rdouble(g, rexp(g)));
		tmax = chance(g, 30) ? INFINITY : rdouble(g, rexp(g));
		break;
	case 8:
		switch (irand(g, 0, 2)) {
		case 0:
			tmin = tmax = 0;
			break;
		case 1:
			tmin = -DBL_MAX;
			break;
		default:
			tmin = -DBL_MAX;
			tmax = DBL_MAX;
			break;
		}
		break;
	case 9:		/* from one hit to the other */
		tmin = step(n ? h[0] : 0, irand(g, -1, 1));
		tmax = step(n > 1 ? h[1] : x, irand(g, -1, 1));
		break;
	case 10:	/* negative tmax */
		tmin = -DBL_MAX;
		tmax = chance(g, 50) ? -0.0 : -fabs(step(x, irand(g, -1, 1)));
		break;
	default:	/* the default interval [0, +inf) */
		break;
	}
	if (tmin > tmax) {
		double t = tmin;

		tmin = tmax;
		tmax = t;
	}
	if (!isfinite(tmin))
		tmin = -DBL_MAX;
	in->ray.tmin = tmin;
	in->ray.tmax = tmax;
	xv_interval(k, tmin, tmax);
}

/* ------------------------------------------------------------------ */
/* The oracle of an input */

void
xv_eval(const xv_input *in, xv_case *k)
{
	switch (in->prim) {
	case RC_PRIM_SPHERE:
		xv_sphere(&in->ray, &in->u.sphere, k);
		break;
	case RC_PRIM_PLANE:
		xv_plane(&in->ray, &in->u.plane, k);
		break;
	case RC_PRIM_TRIANGLE:
		xv_triangle(&in->ray, &in->u.tri, k);
		break;
	case RC_PRIM_BOX:
		xv_box(&in->ray, &in->u.box, k);
		break;
	case RC_PRIM_DISK:
		xv_disk(&in->ray, &in->u.disk, k);
		break;
	case RC_PRIM_QUAD:
		xv_quad(&in->ray, &in->u.quad, k);
		break;
	default:
		assert(in->prim == RC_PRIM_CYLINDER);
		xv_cylinder(&in->ray, &in->u.cyl, k);
		break;
	}
}

/* ------------------------------------------------------------------ */
/* The check */

const unsigned xvc_masks[XVC_NMASK] = {
	RC_NEED_HIT, RC_NEED_T, RC_NEED_T | RC_NEED_ALL,
	RC_NEED_T | RC_NEED_POINT | RC_NEED_NORMAL, RC_NEED_EVERYTHING
};

static const char *const prim_names[RC_NPRIM] = {
	"sphere", "plane", "triangle", "box", "cylinder", "barycentric",
	"disk", "quad"
};

static const char *const fam_ids[XVC_NFAM] = {
	"status", "verdict", "paths", "case", "nhits", "front", "nearest",
	"t", "err", "nan", "inside", "sign"
};

static const char *const fam_whats[XVC_NFAM] = {
	"status RC_OK (the expected error on bad input, header zeroed)",
	"res.hit is the exact verdict (some hit in [tmin, tmax]), every need mask",
	"the RC_NEED_HIT verdict agrees with the full paths",
	"res.kase is the exact case",
	"res.nhits is the exact number of hits of the line",
	"every hit's front flag is exact (tmin <= t <= tmax)",
	"res.nearest indexes the first front hit",
	"t within 4 ulp of the exact t (nearest; every hit with RC_NEED_ALL)",
	"the exact t lies in [t - t_err, t + t_err]",
	"no NaN in a filled field of a hit",
	"inside is exact (all lambdas >= 0)",
	"each lambda's sign is exact (0 exactly when 0)"
};

const char *
xvc_prim_name(int prim)
{
	assert(prim >= 0 && prim < RC_NPRIM);
	return prim_names[prim];
}

const char *
xvc_fam_id(int fam)
{
	assert(fam >= 0 && fam < XVC_NFAM);
	return fam_ids[fam];
}

const char *
xvc_fam_what(int fam)
{
	assert(fam >= 0 && fam < XVC_NFAM);
	return fam_whats[fam];
}

void
xvc_init(xvc_stats *st, int abort_on_fail)
{
	memset(st, 0, sizeof *st);
	st->abort_on_fail = abort_on_fail;
}

/* Appending to a buffer, never past its end. */
typedef struct sbuf {
	char *p;
	size_t n, len;
} sbuf;

static void sb_printf(sbuf *b, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;

#include <stdarg.h>

static void
sb_printf(sbuf *b, const char *fmt, ...)
{
	va_list ap;
	int r;

	if (b->len >= b->n)
		return;
	va_start(ap, fmt);
	r = vsnprintf(b->p + b->len, b->n - b->len, fmt, ap);
	va_end(ap);
	if (r > 0)
		b->len += (size_t)r;
	if (b->len >= b->n)
		b->len = b->n - 1;
}

/* a double as C source: %a, INFINITY for infinities */
static void
sb_d(sbuf *b, double x)
{
	if (isinf(x))
		sb_printf(b, "%sINFINITY", x < 0 ? "-" : "");
	else if (isnan(x))
		sb_printf(b, "NAN");
	else
		sb_printf(b, "%a", x);
}

static void
sb_v(sbuf *b, const double v[3])
{
	sb_printf(b, "{ ");
	sb_d(b, v[0]);
	sb_printf(b, ", ");
	sb_d(b, v[1]);
	sb_printf(b, ", ");
	sb_d(b, v[2]);
	sb_printf(b, " }");
}

void
xvc_format_input(char *buf, size_t n, const xv_input *in)
{
	sbuf b = { buf, n, 0 };
	static const char *const pn[RC_NPRIM] = {
		"RC_PRIM_SPHERE", "RC_PRIM_PLANE", "RC_PRIM_TRIANGLE",
		"RC_PRIM_BOX", "RC_PRIM_CYLINDER", "RC_PRIM_BARYCENTRIC",
		"RC_PRIM_DISK", "RC_PRIM_QUAD"
	};

	assert(n > 0 && in->prim >= 0 && in->prim < RC_NPRIM);
	buf[0] = '\0';
	sb_printf(&b, "{ %s, ", pn[in->prim]);
	if (in->prim != RC_PRIM_BARYCENTRIC) {
		sb_printf(&b, "{ ");
		sb_v(&b, in->ray.o);
		sb_printf(&b, ", ");
		sb_v(&b, in->ray.d);
		sb_printf(&b, ", %d, ", in->ray.dim);
		sb_d(&b, in->ray.tmin);
		sb_printf(&b, ", ");
		sb_d(&b, in->ray.tmax);
		sb_printf(&b, " }, ");
	}
	switch (in->prim) {
	case RC_PRIM_SPHERE:
		sb_printf(&b, ".u.sphere = { ");
		sb_v(&b, in->u.sphere.c);
		sb_printf(&b, ", ");
		sb_d(&b, in->u.sphere.r);
		break;
	case RC_PRIM_PLANE:
		sb_printf(&b, ".u.plane = { ");
		sb_v(&b, in->u.plane.n);
		sb_printf(&b, ", ");
		sb_d(&b, in->u.plane.D);
		sb_printf(&b, ", ");
		sb_v(&b, in->u.plane.p);
		sb_printf(&b, ", %d", in->u.plane.has_point);
		break;
	case RC_PRIM_TRIANGLE:
		sb_printf(&b, ".u.tri = { ");
		sb_v(&b, in->u.tri.A);
		sb_printf(&b, ", ");
		sb_v(&b, in->u.tri.B);
		sb_printf(&b, ", ");
		sb_v(&b, in->u.tri.C);
		break;
	case RC_PRIM_BOX:
		sb_printf(&b, ".u.box = { ");
		sb_v(&b, in->u.box.min);
		sb_printf(&b, ", ");
		sb_v(&b, in->u.box.max);
		break;
	case RC_PRIM_QUAD:
		sb_printf(&b, ".u.quad = { ");
		sb_v(&b, in->u.quad.Q);
		sb_printf(&b, ", ");
		sb_v(&b, in->u.quad.u);
		sb_printf(&b, ", ");
		sb_v(&b, in->u.quad.v);
		break;
	case RC_PRIM_CYLINDER:
		sb_printf(&b, ".u.cyl = { ");
		sb_v(&b, in->u.cyl.c);
		sb_printf(&b, ", ");
		sb_v(&b, in->u.cyl.axis);
		sb_printf(&b, ", ");
		sb_d(&b, in->u.cyl.r);
		sb_printf(&b, ", ");
		sb_d(&b, in->u.cyl.h);
		sb_printf(&b, ", %d", in->u.cyl.open);
		break;
	case RC_PRIM_DISK:
		sb_printf(&b, ".u.disk = { ");
		sb_v(&b, in->u.disk.c);
		sb_printf(&b, ", ");
		sb_v(&b, in->u.disk.n);
		sb_printf(&b, ", ");
		sb_d(&b, in->u.disk.r);
		break;
	default:
		sb_printf(&b, ".u.bary = { ");
		sb_v(&b, in->u.bary.A);
		sb_printf(&b, ", ");
		sb_v(&b, in->u.bary.B);
		sb_printf(&b, ", ");
		sb_v(&b, in->u.bary.C);
		sb_printf(&b, ", ");
		sb_v(&b, in->u.bary.P);
		sb_printf(&b, ", %d", in->u.bary.dim);
		break;
	}
	sb_printf(&b, " } }");
}

void
xvc_format_need(char *buf, size_t n, unsigned need)
{
	static const char *const bit[8] = {
		"HIT", "T", "ALL", "POINT", "NORMAL", "BARY", "STEPS", "ERR"
	};
	sbuf b = { buf, n, 0 };
	int i, first = 1;

	assert(n > 0);
	buf[0] = '\0';
	if (need == RC_NEED_EVERYTHING) {
		sb_printf(&b, "EVERYTHING");
		return;
	}
	for (i = 0; i < 8; i++)
		if (need & (1u << i)) {
			sb_printf(&b, "%s%s", first ? "" : "|", bit[i]);
			first = 0;
		}
}

/*
 * The names of cases and statuses, the judge's own (the library's
 * rc_case_name and rc_strerror are code under test).
 */
static const char *
case_name(int kase)
{
	static const char *const names[RC_NCASE] = {
		"none", "one", "two", "parallel", "contained", "inside",
		"outside", "hit", "miss", "behind"
	};

	return kase >= 0 && kase < RC_NCASE ? names[kase] : "?";
}

static const char *
status_name(int status)
{
	static const char *const names[RC_NSTATUS] = {
		"RC_OK", "RC_ENULL", "RC_ENONFINITE", "RC_EDIM", "RC_EMETHOD",
		"RC_EDIRECTION", "RC_ERADIUS", "RC_ENORMAL", "RC_EAXIS",
		"RC_EHEIGHT", "RC_EBOX", "RC_EDEGENERATE", "RC_EINTERVAL"
	};

	return status >= 0 && status < RC_NSTATUS ? names[status] : "?";
}

/* One call of a kernel, and what it is checked against. */
typedef struct ctx {
	xvc_stats *st;
	const xv_input *in;
	const xv_case *k;
	const xv_bcase *bk;
	const char *kind;
	unsigned need;
	int status;
	const rc_result *res;
	const rc_bary_result *bres;
} ctx;

static void
sb_kernel(sbuf *b, const ctx *c)
{
	const rc_result *r = c->res;
	int j;

	sb_printf(b, "kernel: status %d", c->status);
	if (c->bres) {
		sb_printf(b, ", inside %d, lambda ", c->bres->inside);
		sb_v(b, c->bres->lambda);
		return;
	}
	sb_printf(b, ", hit %d, case %s, nhits %d, nearest %d, flags %#x",
	    r->hit, case_name(r->kase), r->nhits, r->nearest, r->flags);
	for (j = 0; j < r->nhits && j < RC_MAX_HITS && j >= 0; j++) {
		sb_printf(b, "; t[%d] = ", j);
		sb_d(b, r->hits[j].t);
		sb_printf(b, " front %d", r->hits[j].front);
		if (c->need & RC_NEED_ERR) {
			sb_printf(b, " t_err ");
			sb_d(b, r->hits[j].t_err);
		}
	}
}

static void
sb_exact(sbuf *b, const ctx *c)
{
	const xv_case *k = c->k;
	int i;

	if (c->bk) {
		sb_printf(b, "exact: status %d, inside %d, signs %d %d %d",
		    c->bk->status, c->bk->inside, c->bk->sign[0],
		    c->bk->sign[1], c->bk->sign[2]);
		return;
	}
	sb_printf(b, "exact: status %d", k->status);
	if (k->status != RC_OK)
		return;
	sb_printf(b, ", verdict %d, case %s, %d hits", k->verdict,
	    case_name(k->kase), k->nhits);
	for (i = 0; i < k->nhits; i++) {
		double x = xv_hit_round(k, i);

		sb_printf(b, "; t[%d] %s ", i, xv_hit_exact(k, i) ? "=" : "~");
		sb_d(b, x);
		sb_printf(b, " front %d%s", k->front[i],
		    k->over[i] ? " (beyond DBL_MAX)" : "");
	}
}

/* Count a check; on failure keep (or, fuzzing, print and abort) it. */
static void note(ctx *c, int fam, int ok, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 4, 5)))
#endif
    ;

static void
note(ctx *c, int fam, int ok, const char *fmt, ...)
{
	xvc_stats *st = c->st;
	int p = c->in->prim, other, *kept;
	char need[64], *text;
	sbuf b;
	va_list ap;

	st->checks[p][fam]++;
	if (ok)
		return;
	other = p != RC_PRIM_BARYCENTRIC && (c->in->ray.tmin != 0 ||
	    c->in->ray.tmax != INFINITY);
	kept = &st->kept[p][fam][other];
	st->fails[p][fam]++;
	st->fails_other[p][fam] += other;
	/* one input per family and case: the masks repeat each other */
	if (!st->abort_on_fail && (*kept >= XVC_KEEP ||
	    st->kept_serial[p][fam] == st->serial))
		return;
	text = st->text[p][fam][other][*kept < XVC_KEEP ? *kept :
	    XVC_KEEP - 1];
	b.p = text;
	b.n = XVC_TEXT;
	b.len = 0;
	text[0] = '\0';
	xvc_format_need(need, sizeof need, c->need);
	sb_printf(&b, "[%s] need=%s: ", c->kind, need);
	va_start(ap, fmt);
	if (b.len < b.n) {
		int r = vsnprintf(b.p + b.len, b.n - b.len, fmt, ap);

		if (r > 0)
			b.len += (size_t)r;
		if (b.len >= b.n)
			b.len = b.n - 1;
	}
	va_end(ap);
	sb_printf(&b, "\n  input: ");
	xvc_format_input(b.p + b.len, b.n - b.len, c->in);
	b.len += strlen(b.p + b.len);
	sb_printf(&b, "\n  ");
	sb_kernel(&b, c);
	sb_printf(&b, "\n  ");
	sb_exact(&b, c);
	if (st->abort_on_fail) {
		fprintf(stderr, "FAIL verdict-%s-%s %s:\n%s\n",
		    prim_names[p], fam_ids[fam], fam_whats[fam], text);
		abort();
	}
	st->kept_serial[p][fam] = st->serial;
	(*kept)++;
}

int
xvc_call(const xv_input *in, unsigned need, rc_result *res)
{
	/* a garbage pattern: what the kernel leaves unwritten shows */
	memset(res, 0xff, sizeof *res);
	switch (in->prim) {
	case RC_PRIM_SPHERE:
		return rc_ray_sphere(&in->ray, &in->u.sphere, need,
		    RC_METHOD_STABLE, res);
	case RC_PRIM_PLANE:
		return rc_ray_plane(&in->ray, &in->u.plane, need,
		    RC_METHOD_STABLE, res);
	case RC_PRIM_TRIANGLE:
		return rc_ray_triangle(&in->ray, &in->u.tri, need,
		    RC_METHOD_STABLE, res);
	case RC_PRIM_BOX:
		return rc_ray_box(&in->ray, &in->u.box, need,
		    RC_METHOD_STABLE, res);
	case RC_PRIM_DISK:
		return rc_ray_disk(&in->ray, &in->u.disk, need,
		    RC_METHOD_STABLE, res);
	case RC_PRIM_QUAD:
		return rc_ray_quad(&in->ray, &in->u.quad, need,
		    RC_METHOD_STABLE, res);
	default:
		assert(in->prim == RC_PRIM_CYLINDER);
		return rc_ray_cylinder(&in->ray, &in->u.cyl, need,
		    RC_METHOD_STABLE, res);
	}
}

/* the status; 1 when the rest can be checked */
static int
check_status(ctx *c, int expect, int nviol, int zeroed)
{
	int ok;

	if (expect == RC_OK)
		ok = c->status == RC_OK;
	else
		ok = c->status != RC_OK && (nviol > 1 || c->status == expect)
		    && zeroed;
	note(c, XVC_STATUS, ok, "status %d (%s), expected %d (%s)%s",
	    c->status, status_name(c->status), expect, status_name(expect),
	    zeroed ? "" : ", header not zeroed");
	return ok && expect == RC_OK;
}

static int
has_nan(const double *v, int n)
{
	int i;

	for (i = 0; i < n; i++)
		if (isnan(v[i]))
			return 1;
	return 0;
}

/* The kernel's hit j is the oracle's map[j]. */
static int
hit_map(ctx *c, int map[RC_MAX_HITS])
{
	const xv_case *k = c->k;
	const rc_result *r = c->res;
	int i, n = 0, nover = 0;

	for (i = 0; i < k->nhits; i++)
		nover += k->over[i];
	/*
	 * raycalc.h: a t beyond the double range is not reported, and
	 * RC_FLAG_OVERFLOW says so.  (Once, any kernel's hits of the line
	 * counted whether they listed such a t or not: one that rounded to
	 * +-DBL_MAX was listed, and a sphere listed one root of two.)
	 */
	if (r->nhits == k->nhits && nover == 0) {
		for (i = 0; i < k->nhits; i++)
			map[i] = i;
		n = 1;
	} else if (nover && (r->flags & RC_FLAG_OVERFLOW) &&
	    r->nhits == k->nhits - nover) {
		for (i = 0; i < k->nhits; i++)
			if (!k->over[i])
				map[n++] = i;
		n = 1;
	} else if (!(c->need & RC_NEED_ALL) && r->nhits <= 1) {
		/* raycalc.h: without RC_NEED_ALL, hits[] may hold only the
		   nearest front hit (or nothing when there is none) */
		int f = -1;

		for (i = 0; i < k->nhits && f < 0; i++)
			if (k->front[i] && !k->over[i])
				f = i;
		if (r->nhits == 1 && f >= 0) {
			map[0] = f;
			n = 1;
		} else if (r->nhits == 0 && f < 0)
			n = 1;
	}
	note(c, XVC_NHITS, n, "nhits %d, exact %d (%d of them beyond DBL_MAX)%s",
	    r->nhits, k->nhits, nover,
	    r->flags & RC_FLAG_OVERFLOW ? ", RC_FLAG_OVERFLOW set" : "");
	return n;
}

static void
check_t(ctx *c, int j, int i)
{
	const rc_hit *h = &c->res->hits[j];

	note(c, XVC_T, xv_hit_near(c->k, i, h->t, 4),
	    "t[%d] = %a is not within 4 ulp of the exact t[%d] ~ %a", j, h->t,
	    i, xv_hit_round(c->k, i));
	if (c->need & RC_NEED_ERR)
		note(c, XVC_ERR, !isnan(h->t_err) && h->t_err >= 0 &&
		    xv_hit_within(c->k, i, h->t, h->t_err),
		    "t[%d] = %a, t_err %a does not reach the exact t[%d] ~ %a",
		    j, h->t, h->t_err, i, xv_hit_round(c->k, i));
}

/*
 * The exact verdict: some front hit within the double range (a hit past
 * DBL_MAX is none, raycalc.h; internal.h's rc__hi).  It once was -1,
 * anything goes, when only such hits were front.
 */
static int
want_verdict(const xv_case *k)
{
	int i, rep = 0;

	for (i = 0; i < k->nhits; i++)
		rep |= k->front[i] && !k->over[i];
	return rep;
}

static void
check_hits(ctx *c)
{
	const xv_case *k = c->k;
	const rc_result *r = c->res;
	int map[RC_MAX_HITS], j, want = -1;

	note(c, XVC_CASE, r->kase == k->kase || (k->kase == RC_CASE_HIT &&
	    r->kase == RC_CASE_BEHIND && !want_verdict(k)),
	    "case %s, exact %s", case_name(r->kase), case_name(k->kase));
	if (r->nhits < 0 || r->nhits > RC_MAX_HITS) {
		note(c, XVC_NHITS, 0, "nhits %d out of range", r->nhits);
		return;
	}
	for (j = 0; j < r->nhits; j++) {
		const rc_hit *h = &r->hits[j];

		note(c, XVC_NAN, !isnan(h->t) && !isnan(h->t_err) &&
		    !has_nan(h->point, 3) && !has_nan(h->normal, 3) &&
		    !has_nan(h->bary, 3), "NaN in hits[%d]", j);
	}
	if (!hit_map(c, map))
		return;
	for (j = 0; j < r->nhits; j++) {
		note(c, XVC_FRONT, !!r->hits[j].front == k->front[map[j]],
		    "hits[%d].front %d, exact %d", j, r->hits[j].front,
		    k->front[map[j]]);
		if (want < 0 && k->front[map[j]])
			want = j;
	}
	note(c, XVC_NEAREST, r->nearest == want, "nearest %d, exact %d",
	    r->nearest, want);
	if (c->need & RC_NEED_ALL) {
		for (j = 0; j < r->nhits; j++)
			check_t(c, j, map[j]);
	} else if (r->nearest >= 0 && r->nearest < r->nhits)
		check_t(c, r->nearest, map[r->nearest]);
}

/* One call with one need mask; *first: the verdict of the first call. */
static void
check_one(xvc_stats *st, const xv_input *in, const xv_case *k,
    const char *kind, unsigned need, int *first)
{
	rc_result res;
	ctx c;
	int want = want_verdict(k);

	memset(&c, 0, sizeof c);
	c.st = st;
	c.in = in;
	c.k = k;
	c.kind = kind;
	c.need = need;
	c.status = xvc_call(in, need, &res);
	c.res = &res;
	if (!check_status(&c, k->status, k->nviol, res.hit == 0 &&
	    res.nhits == 0 && res.nearest == -1 && res.kase == 0 &&
	    res.flags == 0))
		return;
	note(&c, XVC_VERDICT, !!res.hit == want,
	    "hit %d, exact verdict %d", res.hit, want);
	if (*first < 0)
		*first = !!res.hit;
	else
		note(&c, XVC_PATHS, !!res.hit == *first,
		    "hit %d, but %d with RC_NEED_HIT", res.hit, *first);
	if (need & ~(unsigned)RC_NEED_HIT)
		check_hits(&c);
}

void
xvc_check(xvc_stats *st, const xv_input *in, const xv_case *k,
    const char *kind)
{
	int m, first = -1;

	st->serial++;
	st->cases[in->prim]++;
	for (m = 0; m < XVC_NMASK; m++)
		check_one(st, in, k, kind, xvc_masks[m], &first);
}

void
xvc_check_need(xvc_stats *st, const xv_input *in, const xv_case *k,
    const char *kind, unsigned need)
{
	int first = -1;

	check_one(st, in, k, kind, need, &first);
}

static int
dsign(double x)
{
	return x > 0 ? 1 : x < 0 ? -1 : 0;
}

void
xvc_check_bary(xvc_stats *st, const xv_input *in, const xv_bcase *k,
    const char *kind)
{
	const xv_bary_in *y = &in->u.bary;
	rc_bary_result br;
	ctx c;
	int m, i;

	assert(in->prim == RC_PRIM_BARYCENTRIC);
	st->serial++;
	st->cases[in->prim]++;
	for (m = 0; m < XVC_NMASK; m++) {
		memset(&c, 0, sizeof c);
		c.st = st;
		c.in = in;
		c.bk = k;
		c.kind = kind;
		c.need = xvc_masks[m];
		memset(&br, 0xff, sizeof br);
		c.status = rc_barycentric(y->A, y->B, y->C, y->P, y->dim,
		    c.need, &br);
		c.bres = &br;
		if (!check_status(&c, k->status, k->nviol, 1))
			continue;
		note(&c, XVC_NAN, !has_nan(br.lambda, 3), "NaN in lambda");
		note(&c, XVC_INSIDE, !!br.inside == k->inside,
		    "inside %d, exact %d", br.inside, k->inside);
		for (i = 0; i < 3; i++)
			/* a lambda too small for a double rounds to a zero
			   that keeps the exact sign in its sign bit */
			note(&c, XVC_SIGN, (dsign(br.lambda[i]) == k->sign[i] ||
			    (br.lambda[i] == 0 && k->sign[i] != 0 &&
			    !!signbit(br.lambda[i]) == (k->sign[i] < 0))) &&
			    !isnan(br.lambda[i]),
			    "lambda[%d] = %a, exact sign %d", i, br.lambda[i],
			    k->sign[i]);
	}
}
