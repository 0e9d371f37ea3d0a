/*
 * sphere.c: ray-sphere (ray-circle in 2D).
 *
 * The notes insert r(t) into |p - c|^2 = r^2 and get the quadratic
 * a t^2 + b t + c' = 0 with a = d.d, b = 2 d.(o - c), c' = |o - c|^2 - r^2
 * (raycalc(1), COMMON MISTAKES, corrects their simplification).
 * Evaluated naively this fails three ways: b^2 - 4ac' cancels when the sphere is far away or
 * small (Haines, Gunther, Akenine-Moller, "Precision improvements for
 * ray/sphere intersection", Ray Tracing Gems 2019); -b + sqrt(disc)
 * cancels for the near root; and squaring unscaled inputs overflows past
 * 1e154.  Below, with f = o - c, A = d.d, B = d.f (half the notes' b),
 * C = c', the quadratic is q(t) = A t^2 + 2 B t + C and its quarter
 * discriminant B^2 - A C is computed in Lagrange's form A r^2 - |d x f|^2,
 * which is Haines et al.'s r^2 - |f - (f.d^)d^|^2 times A without the
 * rounding of d^, and never cancels like B^2 - A C.
 *
 * The stable method has three layers:
 *  1. a fast path in plain double (sphere_fast) whose every sign is
 *     certified by an a-priori bound, and whose t is certified to 4 ulp
 *     by an exact-residual correction step;
 *  2. where a bound leaves a sign or a t open, and for the derivation and
 *     t_err, the exact-input kernel (sphere_ex): the coefficients exactly
 *     (bz.h), the roots from them in double-double with exponents of
 *     their own, right over the whole double range;
 *  3. the exact predicates below, for a root against the ray's interval
 *     when its bound leaves it open.
 */
#include "internal.h"
#include "numeric.h"
#include "bz.h"

/* ------------------------------------------------------------------ */
/* Exact predicates on the input doubles (layer 3). */

/*
 * Signs of q(x) = |f + x d|^2 - r^2 and of q'(x)/2 = d.(f + x d), f = o - c,
 * exactly: where these vanish the root is x itself.  Degree 4 and 3.
 */
static void
ex_shift(const double *o, const double *d, const double *c, double r,
    double x, int *qs, int *vs)
{
	RC_BZ(g, 2);
	RC_BZ(f, 1);
	RC_BZ(t, 4);
	RC_BZ(q, 4);
	RC_BZ(q2, 4);
	RC_BZ(v, 3);
	RC_BZ(v2, 3);
	RC_BZ(dz, 1);
	int i;

	rc__bz_set(&q, 0);
	rc__bz_set(&v, 0);
	for (i = 0; i < 3; i++) {
		rc__bz_diff(&f, o[i], c[i]);
		rc__bz_add_prod(&g, &f, x, d[i]);	/* f_i + x d_i */
		rc__bz_mul(&t, &g, &g);
		rc__bz_add(&q2, &q, &t);
		rc__bz_copy(&q, &q2);
		rc__bz_set(&dz, d[i]);
		rc__bz_mul(&t, &g, &dz);
		rc__bz_add(&v2, &v, &t);
		rc__bz_copy(&v, &v2);
	}
	rc__bz_set(&dz, 0);
	rc__bz_add_prod(&t, &dz, -r, r);
	rc__bz_add(&q2, &q, &t);
	*qs = rc__bz_sign(&q2);
	*vs = rc__bz_sign(&v);
}

/*
 * Is root i of n (n = 2: 0 the smaller; n = 1: the tangent -B/A) >= x,
 * exactly?  The roots bracket the vertex -B/A: the smaller is >= x iff x
 * lies left of the vertex with q(x) >= 0, the larger iff x lies left of
 * the vertex or q(x) <= 0.  le: the same for <= x, mirrored.
 */
static int
ex_root_vs(const double *o, const double *d, const double *c, double r,
    int i, int n, double x, int le)
{
	int qs, vs;

	ex_shift(o, d, c, r, x, &qs, &vs);
	if (le) {
		vs = -vs;
		i = n == 2 ? 1 - i : i;
	}
	if (n == 1)
		return vs <= 0;
	return i == 0 ? vs <= 0 && qs >= 0 : vs <= 0 || qs <= 0;
}

/* lo <= root i of n <= hi, from its value t within err, else exactly. */
static int
front(const double *o, const double *d, const double *c, double r,
    const rc_ray *ray, int i, int n, double t, double err, unsigned *flags)
{
	double lo = ray->tmin, hi = rc__hi(ray);
	int ge = rc__ge_bound(t, err, lo), le = rc__ge_bound(hi, err, t);

	if (ge < 0 || le < 0)
		*flags |= RC_FLAG_REFINED;
	if (ge < 0)
		ge = ex_root_vs(o, d, c, r, i, n, lo, 0);
	if (ge && le < 0)
		le = ex_root_vs(o, d, c, r, i, n, hi, 1);
	return ge && le;
}

/*
 * Whether root i of n, known to within err of its finite rounding t, lies
 * beyond the double range exactly (raycalc.h: then it is no hit, and
 * RC_FLAG_OVERFLOW says so).  An exact root just past DBL_MAX rounds to
 * DBL_MAX itself, so isfinite() alone listed it; only a t this close to
 * DBL_MAX needs the exact test.
 */
static int
beyond(const double *o, const double *d, const double *c, double r, int i,
    int n, double t, double err)
{
	if (rc__ge_bound(DBL_MAX, err, fabs(t)) == 1)
		return 0;
	return t > 0 ? !ex_root_vs(o, d, c, r, i, n, DBL_MAX, 1) :
	    !ex_root_vs(o, d, c, r, i, n, -DBL_MAX, 0);
}

/* ------------------------------------------------------------------ */
/* The fast path (layer 1). */

/*
 * Rounding-error bounds.  u = 2^-53 and gamma(n) = n u/(1 - n u) as in
 * Higham and pbrt-v4: a sum of n rounded products of exact doubles is
 * within gamma(n) times the sum of their magnitudes.  The constants below
 * round each gamma(n) up with room for the rounding of the bound's own
 * few operations (each bound is a sum of nonnegative terms, computed
 * with relative error below gamma(4) < 4.01u, absorbed into the next
 * integer).
 *
 * The fast path runs only when every input is at most 2^100 in magnitude
 * and the direction has a component of at least 2^-100, so nothing below
 * overflows: |f| < 2^102, a root computed as q/A or C/q is below 2^303
 * (|q| >= sqrt(disc) > 2^-400), and every product formed from these stays
 * below 2^900.  (A NaN or infinity would fail every comparison and fall
 * back anyway.)  What may happen is underflow: a product or FMA below
 * 2^-1022 carries an absolute error of at most 2^-1075 besides its
 * relative one.  Such an error is multiplied by at most 2^210 on its
 * way into any quantity bounded here (|d x f| < 2^204, |g| < 2^104) and
 * fewer than 2^6 of them add up: below 2^-859.  FAST_SLACK covers that
 * with room and is added to every bound; a quantity smaller than it is
 * left to the slower layers.
 */
#define FAST_SLACK 0x1p-800

/* Three-valued logic: 1 true, 0 false, -1 not certified. */
static int
and3(int a, int b)
{
	return a == 0 || b == 0 ? 0 : a == 1 && b == 1 ? 1 : -1;
}

static int
or3(int a, int b)
{
	return a == 1 || b == 1 ? 1 : a == 0 && b == 0 ? 0 : -1;
}

/* x <= 0 / x >= 0 for x = v within e: 1, 0, or -1 (unknown). */
static int
le0(double v, double e)
{
	return v < -e ? 1 : v > e ? 0 : -1;
}

static int
ge0(double v, double e)
{
	return v > e ? 1 : v < -e ? 0 : -1;
}

/*
 * q(x) and q'(x)/2 at x (the origin moved to o + x d, g = f + x d),
 * each within its bound.  With g_i computed as fl(f_i + fl(x d_i)) and
 * f_i = fl(o_i - c_i), |g^_i - g_i| <= gamma(2) m_i, m_i = |f_i| + |x d_i|.
 *   q = |g|^2 - r^2: |sum g^_i^2 - sum g_i^2| <= sum gamma(2) m_i (2|g^_i| +
 *     gamma(2) m_i) <= 6.1u sum m_i^2, and the rounding of the sum of squares
 *     and r^2 adds 1.01u |q^| + 3.01u (|g^|^2 + r^2): bound 2u|q^| +
 *     4u (G2 + R2) + 7u M2.
 *   v = d.g: gamma(3) sum |d_i g^_i| for the dot, plus sum |d_i| gamma(2) m_i:
 *     bound 4u sum |d_i| (|g^_i| + m_i).
 */
struct shift {
	double q, eq, v, ev;
};

static void
shifted(const double *f, const double *d, double R2, double x,
    struct shift *s)
{
	double g, m, G2 = 0, M2 = 0, v = 0, vm = 0;
	int i;

	for (i = 0; i < 3; i++) {
		double xdi = x * d[i];

		g = f[i] + xdi;
		m = fabs(f[i]) + fabs(xdi);
		G2 += g * g;
		M2 += m * m;
		v += d[i] * g;
		vm += fabs(d[i]) * (fabs(g) + m);
	}
	s->q = G2 - R2;
	s->eq = 2 * RC_U * fabs(s->q) + 4 * RC_U * (G2 + R2) + 7 * RC_U * M2 +
	    FAST_SLACK;
	s->v = v;
	s->ev = 4 * RC_U * vm + FAST_SLACK;
}

/*
 * What sph_filter leaves for the roots: the coefficients, the quarter
 * discriminant and its bound, the magnitudes Bm = sum |d_i f_i| and
 * F2 = |f|^2 (certify's bounds use them), and which roots the interval
 * holds.
 */
struct sph_k {
	double A, B, C, disc, edisc, Bm, F2;
	int fr[2];		/* fronts' verdicts: 1, 0, or -1 (open) */
};

/*
 * certify's per-coordinate work, for g = f + tt d as gh + gl: f_i = fh +
 * fl exactly (TwoSum), tt d_i = ph + pl (TwoProduct), gh = fl(fh + ph)
 * with its error sl by TwoSum; gl = fl(sl + fl(fl + pl)) (fl and pl do
 * not wait for the TwoSum); then hh_i = fl(gh_i^2) and lx_i = fl(2 gh_i
 * gl_i + (gh_i^2 - hh_i)), the square's error exact by FMA, and d_i gh_i.
 * Sums over i are (x_0 + x_1) + x_2.  The magnitudes the bounds need,
 * sums over i of |d_i| (|fh_i| + |ph_i|) and of (|fh_i| + |ph_i|)^2, come
 * from the filter's sums instead (see certify): three fewer terms each.
 */
struct cert_coords {
	double gh[3], hh[3], lowx, v;
};

#ifdef RC_VEC
/* The FMA copy's: the loop below lane by lane (internal.h's RC_VEC). */
RC_INLINE void
cert_coords(const double *o, const double *c, const double *d, double tt,
    struct cert_coords *L)
{
	__m256d vo = rc__v3(o), vc = rc__v3(c), vd = rc__v3(d);
	__m256d vt = _mm256_set1_pd(tt);
	__m256d fh = vo - vc, z = fh - vo;
	__m256d fl = (vo - (fh - z)) - (vc + z);
	__m256d ph = vt * vd, pl = _mm256_fmsub_pd(vt, vd, ph);
	__m256d sh = fh + ph, y = sh - fh;
	__m256d sl = (fh - (sh - y)) + (ph - y), gl = sl + (fl + pl);
	__m256d hh = sh * sh;
	__m256d lx = _mm256_fmadd_pd(2 * sh, gl, _mm256_fmsub_pd(sh, sh, hh));
	__m256d vv = vd * sh;

	L->gh[0] = sh[0];
	L->gh[1] = sh[1];
	L->gh[2] = sh[2];
	L->hh[0] = hh[0];
	L->hh[1] = hh[1];
	L->hh[2] = hh[2];
	L->lowx = (lx[0] + lx[1]) + lx[2];
	L->v = (vv[0] + vv[1]) + vv[2];
}
#else
RC_INLINE void
cert_coords(const double *o, const double *c, const double *d, double tt,
    struct cert_coords *L)
{
	double lx[3], vv[3];
	int i;

	RC_UNROLL3
	for (i = 0; i < 3; i++) {
		double fh = o[i] - c[i], z = fh - o[i];
		double fl = (o[i] - (fh - z)) - (c[i] + z);
		double ph = tt * d[i], pl = fma(tt, d[i], -ph);
		double sh = fh + ph, y = sh - fh;
		double sl = (fh - (sh - y)) + (ph - y), gl = sl + (fl + pl);

		L->gh[i] = sh;
		L->hh[i] = sh * sh;
		lx[i] = fma(2 * sh, gl, fma(sh, sh, -L->hh[i]));
		vv[i] = d[i] * sh;
	}
	L->lowx = (lx[0] + lx[1]) + lx[2];
	L->v = (vv[0] + vv[1]) + vv[2];
}
#endif

/*
 * Certify and correct an approximate root tt of q, the one on the side
 * of the vertex that sgn (-1 left: the smaller root, +1 right) names.
 * For any t^, the roots of q are t^ + delta with
 *   A delta^2 + 2 v delta + q(t^) = 0,  v = q'(t^)/2 = d.(f + t^ d),
 * whose discriminant is v^2 - A q(t^) = B^2 - A C: so the root on t^'s
 * side of the vertex is exactly
 *   t^ + delta,  delta = -q(t^) / (v + sgn sqrt(disc)),
 * as long as v has the sign sgn (then the denominator does not cancel).
 * The residual q(t^) = |g|^2 - r^2, g = f + t^ d, cancels to nothing near
 * the root, so g is formed exactly (f = o - c by TwoSum, t^ d by
 * TwoProduct) and |g|^2 - r^2 compensated (Ogita, Rump and Oishi's Sum2
 * over the TwoProduct squares): its error is a few u^2 of the squares'
 * size, delta is good to a few u of itself, and t = fl(t^ + delta) is
 * within u|t| plus that of the exact root.  Returns 1 and the corrected
 * t when the bound proves 4 ulp (4u|t| < 4 ulp(t)), else 0.
 *
 * s, es: sqrt(disc) as computed and its error bound; gh: g^ for the
 * normal.
 */
RC_INLINE int
certify(const double *o, const double *c, const double *d, double r,
    const struct sph_k *k, double tt, int sgn, double s, double es,
    double *t, double *terr, double *gh)
{
	struct cert_coords L;
	double W2, dW, v, lowx, h0, h1, h2, rr, re, x1, y1;
	double x2, y2, x3, y3, rho, erho, den, eden, inv, del, edel, S;

	assert((sgn == 1 || sgn == -1) && s >= 0 && es >= 0);
	/* a root this large is garbage of a cancelled q: not certifiable,
	   and the magnitudes FAST_SLACK assumes would not hold */
	if (!(fabs(tt) <= 0x1p210))
		return 0;
	cert_coords(o, c, d, tt, &L);
	gh[0] = L.gh[0];
	gh[1] = L.gh[1];
	gh[2] = L.gh[2];
	h0 = L.hh[0];
	h1 = L.hh[1];
	h2 = L.hh[2];
	lowx = L.lowx;
	v = L.v;
	/*
	 * The magnitudes, with W_i = |fh_i| + |ph_i| (fh_i = fl(o_i - c_i),
	 * the filter's f_i; ph_i = fl(tt d_i)), from the filter's sums rather
	 * than term by term.  Each sum of three rounded nonnegative terms is
	 * at least (1 - u)^3 of the exact sum of its terms' exact values, so
	 * sum |d_i fh_i| <= (1 + 3.01u) Bm, sum fh_i^2 <= (1 + 3.01u) F2 and
	 * sum d_i^2 <= (1 + 3.01u) A; |ph_i| <= (1 + u)|tt d_i|.
	 *  - dW^ = fl(Bm + fl(|tt| A)), within (1 - u)^2 of its exact value:
	 *    sum |d_i| W_i <= (1 + 4.01u)(Bm + |tt| A) <= (1 + 6.02u) dW^.
	 *  - W2^ = fl(F2 + fl(fl(tt tt) A)), within (1 - u)^3: sum W_i^2 <=
	 *    2 sum (fh_i^2 + ph_i^2) <= 2 (1 + 5.02u)(1 + 3.01u)(F2 + tt^2 A)
	 *    <= 2 (1 + 11.1u) W2^.
	 * (|tt| <= 2^210 and A <= 2^200: no overflow.)
	 */
	dW = k->Bm + fabs(tt) * k->A;
	W2 = k->F2 + (tt * tt) * k->A;
	rr = r * r;
	re = fma(r, r, -rr);
	/*
	 * Sum2 of h0 + h1 + h2 - rr as a tree, so that the two first
	 * TwoSums run side by side: h0 + h1 = x1 + y1, h2 - rr = x2 + y2,
	 * x1 + x2 = x3 + y3, all exactly.
	 */
	x1 = h0 + h1;
	y1 = x1 - h0;
	y1 = (h0 - (x1 - y1)) + (h1 - y1);
	x2 = h2 - rr;
	y2 = x2 - h2;
	y2 = (h2 - (x2 - y2)) + (-rr - y2);
	x3 = x1 + x2;
	y3 = x3 - x1;
	y3 = (x1 - (x3 - y3)) + (x2 - y3);
	rho = x3 + ((((y1 + y2) + y3) - re) + lowx);
	S = (x1 + h2) + rr;
	/*
	 * Error of rho.  With W_i as above: |sl_i|, |fl_i|, |pl_i| are
	 * at most u of |sh_i|, |fh_i|, |ph_i|, so |gl_i| <= 2.01u W_i, and gl_i's
	 * own rounding is at most 4.05u^2 W_i.  The dropped gl_i^2 is at most
	 * 4.1u^2 W_i^2; 2 sh gl misses 8.2u^2 W_i^2 through gl's rounding; the
	 * low sum's 10 terms, each at most u S (S = h0 + h1 + h2 + rr, which
	 * S^ = fl((x1 + h2) + rr) is within 3.01u of) or 4.1u W_i^2, round with
	 * gamma(10); the last addition u |rho|.  Altogether below 2u|rho| +
	 * 45u^2 S + 64u^2 sum W_i^2, and 64 sum W_i^2 <= 128.01 W2^ (above):
	 * 129u^2 W2^ covers it and the rounding of the product.
	 */
	erho = 2 * RC_U * fabs(rho) + 45 * RC_U2 * S +
	    129 * RC_U2 * W2 + FAST_SLACK;
	/*
	 * v = d.g^ misses d.gl (<= 2.01u sum |d_i| W_i) and rounds gamma(3)
	 * of sum |d_i sh_i| <= 1.01 sum |d_i| W_i: within 5.1u (1 + 6.02u) dW^
	 * < 5.2u dW^, and 6u dW^ leaves room for that product's rounding.
	 * It must be certified on sgn's side: then |v| + sqrt(disc) does not
	 * cancel.
	 */
	if ((v > 0) - (v < 0) != sgn || fabs(v) <= 6 * RC_U * dW + FAST_SLACK)
		return 0;
	den = fabs(v) + s;
	eden = 6 * RC_U * dW + es + RC_U * den + FAST_SLACK;
	if (!(den > 2 * eden))
		return 0;
	/*
	 * delta = -sgn rho_exact / den_exact.  del^ = fl(-sgn rho fl(1/den))
	 * is within 2.01u of -sgn rho/den (two roundings); rho/den is within
	 * erho/den of rho_exact/den, and that within (|rho| + erho) eden /
	 * (den (den - eden)) of delta.  With den > 2 eden, 1/(den - eden) <
	 * 2/den, and 1/den <= inv (1 + 1.01u): one division for all of it.
	 */
	inv = 1 / den;
	del = -sgn * rho * inv;
	/*
	 * The products are grouped so that none underflows to hide a term:
	 * (|rho| + erho) eden (the old order) was 2^-1129 for a tiny sphere
	 * near its tangent (rho 2^-741, eden 2^-388) and vanished, though
	 * the term was 2^-366.  eden >= u den, so eden inv >= u(1 - u) never
	 * underflows; whatever else does loses under 2^-1074 each, five
	 * places at most, times factors of at most 1/2 or 2.03: 0x1p-1070
	 * covers them (and sends a subnormal t to the exact path).
	 */
	edel = 2.03 * RC_U * fabs(del) + 1.01 * erho * inv +
	    2.03 * ((fabs(rho) + erho) * inv) * (eden * inv) + 0x1p-1070;
	*t = tt + del;
	*terr = XD_UP(1.01 * RC_U * fabs(*t) + edel);
	return *terr <= 4 * RC_U * fabs(*t) && *t != 0;
}

/*
 * Which roots lie in [lo, hi] (fr[0] the smaller, fr[1] the larger: 1,
 * 0, or -1 when a bound leaves it open), from the signs of q and q' at
 * the ends; lo = 0 uses C and B themselves.  The larger root is >= lo
 * iff lo lies left of the vertex or q(lo) <= 0; the smaller iff lo lies
 * left of the vertex and q(lo) >= 0; mirrored for hi.
 */
static void
fronts(const double *f, const double *d, double R2, double lo, double hi,
    double B, double eB, double C, double eC, int fr[2])
{
	struct shift sl, sh;

	/* the default interval [0, inf) is sph_filter's, from B and C alone */
	assert(!(lo == 0 && hi == INFINITY));
	if (lo == 0) {
		sl.q = C;
		sl.eq = eC;
		sl.v = B;
		sl.ev = eB;
	} else
		shifted(f, d, R2, lo, &sl);
	fr[0] = and3(le0(sl.v, sl.ev), ge0(sl.q, sl.eq));
	fr[1] = or3(le0(sl.v, sl.ev), le0(sl.q, sl.eq));
	if (hi < INFINITY) {
		shifted(f, d, R2, hi, &sh);
		fr[0] = and3(fr[0], or3(ge0(sh.v, sh.ev), le0(sh.q, sh.eq)));
		fr[1] = and3(fr[1], and3(ge0(sh.v, sh.ev), ge0(sh.q, sh.eq)));
	}
}

static int sphere_general(const rc_ray *, const rc_sphere *, unsigned, int,
    rc_result *);

#ifndef RC_FMA_CLONE	/* the base copy's entry runs it */
/*
 * The textbook method's common case without a detour (3D, no derivation
 * asked): the notes' formulas in plain double as sphere_naive computes
 * them and no more than asked, giving the bits sphere_naive gives.  Its
 * checks are folded into one test: a finite discriminant needs finite
 * a, b and c', so finite o, c, d and r (an infinity or NaN anywhere makes
 * it infinite or NaN); a >= 2^-400 keeps both roots finite, as sphere_naive
 * requires (|b| and sqrt(disc) are below 2^513 when disc is finite, so
 * |t| <= 2^513 / 2^-399), and excludes d = 0.  Anything else returns
 * RC__RESCUE_NO, and sphere_tb_entry goes on to sphere_general, which
 * says why.
 */
RC_INLINE int
sphere_tb(const rc_ray *ray, const rc_sphere *sp, unsigned need,
    rc_result *res)
{
	const double *o, *d, *c;
	double r, lo, hi, f0, f1, f2, a, b, cc, disc, t;
	int k;
	rc_hit *h;

	if (res == NULL || ray == NULL || sp == NULL || ray->dim != 3 ||
	    (need & RC_NEED_STEPS))
		return RC__RESCUE_NO;
	o = ray->o;
	d = ray->d;
	c = sp->c;
	r = sp->r;
	lo = ray->tmin;
	hi = ray->tmax;
	f0 = o[0] - c[0];
	f1 = o[1] - c[1];
	f2 = o[2] - c[2];
	a = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
	b = 2 * (d[0] * f0 + d[1] * f1 + d[2] * f2);
	cc = f0 * f0 + f1 * f1 + f2 * f2 - r * r;
	disc = b * b - 4 * a * cc;
	if (!((fabs(disc) <= DBL_MAX) & (a >= 0x1p-400) & (r > 0) &
	    (fabs(lo) <= DBL_MAX) & (lo <= hi)))
		return RC__RESCUE_NO;
	rc__tb_roots(a, b, disc, lo, hi, need, res);
	if (need & (RC_NEED_POINT | RC_NEED_NORMAL))
		for (h = res->hits; h < res->hits + res->nhits; h++) {
			t = h->t;
			for (k = 0; k < 3; k++) {
				h->point[k] = o[k] + t * d[k];
				if (need & RC_NEED_NORMAL)
					h->normal[k] = (h->point[k] - c[k]) / r;
			}
		}
	return RC_OK;
}
#endif



/*
 * Layer 1's common part: the coefficients and the discriminant in double
 * with their a-priori bounds, and which roots lie in the ray's interval.
 * It runs on unchecked input: the checks that make the fast path valid
 * are folded into its first results (see "valid" below), and a NaN fails
 * every comparison.  Returns 1 with k filled (k->disc > 0 certified),
 * 0 for a certain miss (disc < 0), -1 when a bound leaves the case open.
 */
RC_INLINE int
sph_filter(const rc_ray *ray, const rc_sphere *sp, struct sph_k *k)
{
	const double *o = ray->o, *d = ray->d, *c = sp->c;
	double f0, f1, f2, A, F2, R2, FR, B, Bm, C, eB, eC, disc, edisc;
	double r = sp->r, lo = ray->tmin, hi = ray->tmax;
	int valid, dflt;

	f0 = o[0] - c[0];
	f1 = o[1] - c[1];
	f2 = o[2] - c[2];
	A = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
	F2 = f0 * f0 + f1 * f1 + f2 * f2;
	R2 = r * r;
	B = d[0] * f0 + d[1] * f1 + d[2] * f2;
	Bm = fabs(d[0] * f0) + fabs(d[1] * f1) + fabs(d[2] * f2);
	FR = F2 + R2;
	/*
	 * Valid input in the fast path's range, in one test: F2, A and R2 are
	 * finite only when o - c, d and r are (o and c themselves may be huge
	 * as long as their difference is not: fl(o - c) is then still within
	 * u of it), and the bounds on them are the ones the error analysis
	 * assumes.  d = 0, r <= 0, a bad interval or anything NaN fails here,
	 * and sphere_general's checks then say why.
	 */
	dflt = (lo == 0) & (hi == INFINITY);	/* the default interval */
	valid = (FR + A <= 0x1p200) & (A >= 0x1p-200) & (r > 0);
	if (!dflt)
		valid &= (lo * lo <= 0x1p200) & (lo <= hi) &
		    ((hi == INFINITY) | (hi * hi <= 0x1p200));
	if (!valid)
		return -1;
	/*
	 * B = d.f, C = |f|^2 - r^2 and the quarter discriminant B^2 - A C, in
	 * double.  f^_i = fl(o_i - c_i) is within u of f_i, so B sums 3
	 * products of 4 roundings each: within gamma(4) sum |d_i f_i| <=
	 * 5u Bm.  F2 sums 3 squares of rounded values (gamma(5) F2), and
	 * C = F2 - R2 adds u r^2 and u |C|: within 7u FR.  Then
	 * |B^2 - B^^2| <= eB (2|B| + eB) <= 8.05u Bm^2, |A C - A^ C^| <=
	 * gamma(3) A |C^| + A eC <= 9.1u A FR, and the three roundings of the
	 * discriminant add at most 2.02u (Bm^2 + A FR): within 12u (Bm^2 + A FR).
	 */
	C = F2 - R2;
	eB = 5 * RC_U * Bm + FAST_SLACK;
	eC = 7 * RC_U * FR + FAST_SLACK;
	disc = B * B - A * C;
	edisc = 12 * RC_U * (Bm * Bm + A * FR) + FAST_SLACK;
	if (!(fabs(disc) > edisc)) {
		/*
		 * It cancels (a far or small sphere, a grazing ray): Lagrange's
		 * form A r^2 - |d x f|^2 of the same number.  (d x f)_i is within
		 * gamma(3) p_i (p_i = |d_j f_k| + |d_k f_j|) of the exact one, so
		 * |L2^ - L2| <= (3 gamma(3) + O(u^2)) sum p_i^2 <= 9.1u P2; A r^2
		 * rounds gamma(5); the difference u: 2u|disc| + 7u AR + 11u P2.
		 */
		double x0 = d[1] * f2, y0 = d[2] * f1, x1 = d[2] * f0;
		double y1 = d[0] * f2, x2 = d[0] * f1, y2 = d[1] * f0;
		double k0 = x0 - y0, k1 = x1 - y1, k2 = x2 - y2;
		double p0 = fabs(x0) + fabs(y0), p1 = fabs(x1) + fabs(y1);
		double p2 = fabs(x2) + fabs(y2), AR = A * R2;

		disc = AR - ((k0 * k0 + k1 * k1) + k2 * k2);
		edisc = 2 * RC_U * fabs(disc) + 7 * RC_U * AR + 11 * RC_U *
		    ((p0 * p0 + p1 * p1) + p2 * p2) + FAST_SLACK;
		if (!(fabs(disc) > edisc))
			return -1;
	}
	if (disc < 0)
		return 0;
	k->A = A;
	k->B = B;
	k->C = C;
	k->disc = disc;
	k->edisc = edisc;
	k->Bm = Bm;
	k->F2 = F2;
	if (dflt) {
		/*
		 * The default interval: the smaller root is >= 0 iff B <= 0 and
		 * C >= 0, the larger iff B <= 0 or C <= 0.
		 */
		int bn = B < -eB, bp = B > eB, cn = C < -eC, cp = C > eC;

		k->fr[0] = bn & cp ? 1 : bp | cn ? 0 : -1;
		k->fr[1] = bn | cn ? 1 : bp & cp ? 0 : -1;
	} else {
		/* through locals, so that k's address does not escape into
		   fronts: where k's fields are dead (the verdict alone), gcc
		   then drops their stores, which it had packed into an AVX
		   store that realigned the frame of every call */
		double f[3];
		int fr[2];

		f[0] = f0;
		f[1] = f1;
		f[2] = f2;
		fronts(f, d, R2, lo, hi, B, eB, C, eC, fr);
		k->fr[0] = fr[0];
		k->fr[1] = fr[1];
	}
	return 1;
}

/*
 * The fast path's rescue.  Its range (|o - c|^2 + r^2 + |d|^2 <= 2^200,
 * |d|^2 >= 2^-200) is one of magnitudes, not of shapes: a sphere 1e300
 * across, seen from 1e300 away, is the unit sphere's exercise scaled by
 * a power of two, and rc__scale_exp's scalings are exact.  So where the
 * filter turns an input away and its positions (o, c, r) or its
 * direction d lie far from 1, the call is tried once more on the scaled
 * copy, positions by 2^kp and d by 2^kd: the roots become t 2^(kp - kd),
 * and the interval is scaled the same way (when that is exact).  Every
 * bound of the filter and of certify is relative, or absolute only by
 * FAST_SLACK, far below the scaled values, so the scaled call proves
 * what it proves of the exercise itself: the same verdict and case, and
 * roots and bounds that scale back exactly (rc__unscale checks: no
 * underflow or overflow on the way back).  The points are then formed
 * from the input, fma(t, d, o) as sph_hit forms them; the normals are
 * the scaled call's (a direction is scale-free).  Whatever the scaled
 * call cannot decide, or what cannot be scaled, goes to sphere_general
 * on the input as it was.  Scaled once only: the scaled input lies near
 * 1, where no scaling is tried.
 */
#define SPHERE_SLOW() (scaled ? RC__RESCUE_NO : sphere_rescue(ray, sp, need, \
	method, res))

RC_NOINLINE static int sphere_fast_v(const rc_ray *, const rc_sphere *,
    unsigned, int, rc_result *, int);
RC_NOINLINE static int sphere_fast_tv(const rc_ray *, const rc_sphere *,
    unsigned, int, rc_result *, int);

static int
sphere_rescue(const rc_ray *ray, const rc_sphere *sp, unsigned need,
    int method, rc_result *res)
{
	static const struct rc__fields f = { 2,
		{ offsetof(rc_sphere, c), offsetof(rc_sphere, r) },
		{ 3, 1 }, { RC__POS, RC__POS }, { 0 } };
	rc_ray r2;
	rc_sphere s2;
	int ks, st;

	if (!rc__rescale_in(ray, &r2, sp, &s2, sizeof s2, &f, need, &ks) ||
	    (st = (need & ~(unsigned)RC_NEED_HIT) == 0 ?
	    sphere_fast_v(&r2, &s2, need, method, res, 1) :
	    sphere_fast_tv(&r2, &s2, need, method, res, 1)) == RC__RESCUE_NO ||
	    !rc__rescale_out(ray, res, need, ks))
		return sphere_general(ray, sp, need, method, res);
	return st;
}

/* The verdict alone (need = RC_NEED_HIT). */
RC_NOINLINE static int
sphere_fast_v(const rc_ray *ray, const rc_sphere *sp, unsigned need,
    int method, rc_result *res, int scaled)
{
	struct sph_k k;
	int v = sph_filter(ray, sp, &k), kase = RC_CASE_NONE;

	if (v > 0) {
		kase = RC_CASE_TWO;
		v = k.fr[1] == 1 || k.fr[0] == 1 ? 1 : k.fr[0] == 0 &&
		    k.fr[1] == 0 ? 0 : -1;
	}
	if (v < 0)
		return SPHERE_SLOW();
	rc__head(res, v, -1, kase);
	return RC_OK;
}

/* One certified root: its t, t_err and g^ = f + t d for the normal. */
struct sph_root {
	double t, te, gh[3];
};

/* A certified root as the hit h: t, t_err, point and normal as asked. */
RC_INLINE void
sph_hit(rc_hit *h, const struct sph_root *rt, int front, const double *o,
    const double *d, unsigned need)
{
	const double *g = rt->gh;
	int j;

	h->t = rt->t;
	h->front = front;
	if (need & RC_NEED_ERR)
		h->t_err = rt->te;
	if (need & RC_NEED_POINT) {
		RC_UNROLL3
		for (j = 0; j < 3; j++)
			h->point[j] = fma(rt->t, d[j], o[j]);
	}
	if (need & RC_NEED_NORMAL) {
		double len = sqrt(g[0] * g[0] + g[1] * g[1] + g[2] * g[2]);

		RC_UNROLL3
		for (j = 0; j < 3; j++)
			h->normal[j] = g[j] / len;
	}
}

/*
 * certify's second try at root i (0 the smaller), from the stable
 * formula: q = -(B + sign(B) sqrt(disc)), roots q/A and C/q, which never
 * cancel; with B >= 0 q/A is the smaller.
 */
RC_NOINLINE static int
certify_stable(const double *o, const double *c, const double *d, double r,
    const struct sph_k *k, int i, double s, double es, struct sph_root *rt)
{
	double q = k->B >= 0 ? -(k->B + s) : s - k->B;

	return certify(o, c, d, r, k, (i == 0) == (k->B >= 0) ? q / k->A :
	    k->C / q, i == 0 ? -1 : 1, s, es, &rt->t, &rt->te, rt->gh);
}

/*
 * The fast path's t (layer 1, continued): the roots that need asks for
 * (all, or the nearest in the interval), each approximated in double
 * and then certified and corrected by certify.  |sqrt(disc^) -
 * sqrt(disc)| <= edisc / sqrt(disc^), then sqrt's own u.
 */
RC_NOINLINE static int
sphere_fast_tv(const rc_ray *ray, const rc_sphere *sp, unsigned need,
    int method, rc_result *res, int scaled)
{
	const double *o = ray->o, *d = ray->d, *c = sp->c;
	struct sph_k k;
	struct sph_root rt[2];
	double s, es, invA, mBA;
	int i, lo, hi, v = sph_filter(ray, sp, &k);

	if (v == 0) {
		rc__fail(res, RC_OK);
		return RC_OK;
	}
	if (v < 0 || k.fr[0] < 0 || k.fr[1] < 0)
		return SPHERE_SLOW();
	/* the filter certified both: a real quadratic with two roots */
	assert(k.A > 0 && k.disc > 0);
	if (need & RC_NEED_ALL) {
		lo = 0;
		hi = 1;
	} else if (k.fr[0] | k.fr[1])
		lo = hi = k.fr[0] ? 0 : 1;
	else {
		rc__head(res, 0, -1, RC_CASE_TWO);
		return RC_OK;
	}
	/*
	 * certify takes any approximation on the root's side of the vertex
	 * and proves or refuses the corrected t, so the first try is the one
	 * that waits least: -B/A and 1/A are ready when the square root is,
	 * and the root is one FMA away.  Where -B and -+sqrt(disc) cancel
	 * (the root near 0 of an origin near the surface) that loses digits
	 * and certify may refuse it; the second try is then the stable
	 * formula, whose division waits for the square root.
	 */
	invA = 1 / k.A;
	mBA = -k.B * invA;
	s = sqrt(k.disc);
	es = 1.01 * k.edisc / s + RC_U * s;
	for (i = lo; i <= hi; i++) {
		int sgn = i == 0 ? -1 : 1;

		if (!certify(o, c, d, sp->r, &k, fma(sgn * s, invA, mBA), sgn,
		    s, es, &rt[i].t, &rt[i].te, rt[i].gh) &&
		    !certify_stable(o, c, d, sp->r, &k, i, s, es, &rt[i]))
			return SPHERE_SLOW();
	}
	rc__head(res, 0, -1, RC_CASE_TWO);
	for (i = lo; i <= hi; i++) {
		sph_hit(rc__new_hit(res), &rt[i], k.fr[i], o, d, need);
		if (k.fr[i] && res->nearest < 0) {
			res->nearest = res->nhits - 1;
			res->hit = 1;
		}
	}
	return RC_OK;
}

/*
 * The entry of every call of the stable method.  Whatever the fast path
 * cannot decide, and every call it is not for (2D, another method, the
 * derivation asked for), goes on to sphere_general, which checks
 * everything in full.  The verdict and the t are functions of their own,
 * so that each frame holds only what it needs.
 */
static int
sphere_fast(const rc_ray *ray, const rc_sphere *sp, unsigned need, int method,
    rc_result *res)
{
	if (res == NULL || ray == NULL || sp == NULL || ray->dim != 3 ||
	    method != RC_METHOD_STABLE || (need & RC_NEED_STEPS))
		return sphere_general(ray, sp, need, method, res);
	if ((need & ~(unsigned)RC_NEED_HIT) == 0)
		return sphere_fast_v(ray, sp, need, method, res, 0);
	return sphere_fast_tv(ray, sp, need, method, res, 0);
}

/* ------------------------------------------------------------------ */
/* The exact-input kernel (layer 2). */

/*
 * Everything the fast path leaves, and the derivation: the coefficients
 * exactly (bz.h), f = o - c, A = d.d, B = d.f, C = |f|^2 - r^2 and the
 * quarter discriminant in Lagrange's form A r^2 - |d x f|^2, so the case
 * is exact; then the roots from them in double-double, each value with
 * its own power of two (rc__xe_quad), so that none under- or overflows
 * whatever the inputs' magnitudes: every t within 2^-100 of itself, and
 * t_err the bound carried through.  Degree 4 at most.
 */
struct sph_ex {
	rc_bz f[3], A, B, C, disc;
	rc_limb sf[3][RC_BZ_CAP(1)], sA[RC_BZ_CAP(2)], sB[RC_BZ_CAP(2)];
	rc_limb sC[RC_BZ_CAP(2)], sdisc[RC_BZ_CAP(4)];
};

static void
bzi(rc_bz *z, rc_limb *w, int cap)
{
	z->neg = z->n = z->exp = 0;
	z->cap = cap;
	z->w = w;
}

static void
sph_ex_init(struct sph_ex *x, const double *o, const double *d,
    const double *c, double r)
{
	RC_BZ(t, 4);
	RC_BZ(k, 2);
	RC_BZ(k1, 2);
	RC_BZ(k2, 2);
	RC_BZ(L, 4);
	RC_BZ(p, 4);
	int i;

	for (i = 0; i < 3; i++) {
		bzi(&x->f[i], x->sf[i], RC_BZ_CAP(1));
		rc__bz_diff(&x->f[i], o[i], c[i]);
	}
	bzi(&x->A, x->sA, RC_BZ_CAP(2));
	bzi(&x->B, x->sB, RC_BZ_CAP(2));
	bzi(&x->C, x->sC, RC_BZ_CAP(2));
	bzi(&x->disc, x->sdisc, RC_BZ_CAP(4));
	rc__bz_set(&x->A, 0);
	rc__bz_set(&x->B, 0);
	rc__bz_set(&x->C, 0);
	rc__bz_set(&L, 0);
	for (i = 0; i < 3; i++) {
		int j = (i + 1) % 3, l = (i + 2) % 3;

		rc__bz_add_prod(&t, &x->A, d[i], d[i]);
		rc__bz_copy(&x->A, &t);
		rc__bz_mul_d(&k, &x->f[i], d[i]);
		rc__bz_add(&t, &x->B, &k);
		rc__bz_copy(&x->B, &t);
		rc__bz_mul(&k, &x->f[i], &x->f[i]);
		rc__bz_add(&t, &x->C, &k);
		rc__bz_copy(&x->C, &t);
		/* (d x f)_i = d_j f_l - d_l f_j */
		rc__bz_mul_d(&k1, &x->f[l], d[j]);
		rc__bz_mul_d(&k2, &x->f[j], d[l]);
		rc__bz_sub(&k, &k1, &k2);
		rc__bz_mul(&p, &k, &k);
		rc__bz_add(&t, &L, &p);
		rc__bz_copy(&L, &t);
	}
	rc__bz_add_prod(&t, &x->C, -r, r);
	rc__bz_copy(&x->C, &t);
	rc__bz_set(&k1, 0);
	rc__bz_add_prod(&k, &k1, r, r);
	rc__bz_mul(&p, &x->A, &k);
	rc__bz_sub(&x->disc, &p, &L);
}

/* The nearest double to a bz, and to k times it. */
static double
bz_d(const rc_bz *a)
{
	double e;

	return rc__bz_to_double(a, &e);
}

static double
bz_dk(const rc_bz *a, int k)
{
	rc_limb w[RC_BZ_CAP(8)];
	rc_bz s = { 0, 0, RC_BZ_CAP(8), 0, w };
	double e;

	rc__bz_scale(&s, a, k);
	return rc__bz_to_double(&s, &e);
}

/*
 * The unit outward normal at t: the direction of f + t d, exactly formed
 * and scaled to near 1 before rounding (no division by a radius that may
 * be subnormal).  A zero vector (t rounded onto the centre of a sphere
 * too small to resolve) faces the ray: -d entering, d leaving.
 */
static void
sph_normal(const struct sph_ex *x, const double *d, double t, int leaving,
    double *nv)
{
	RC_BZ(g0, 2);
	RC_BZ(g1, 2);
	RC_BZ(g2, 2);
	rc_bz g[3];
	double v[3], len;
	int i, k = INT_MIN;

	g[0] = g0;
	g[1] = g1;
	g[2] = g2;
	for (i = 0; i < 3; i++) {
		rc__bz_add_prod(&g[i], &x->f[i], t, d[i]);
		if (rc__bz_sign(&g[i]) != 0 && rc__bz_ilogb(&g[i]) > k)
			k = rc__bz_ilogb(&g[i]);
	}
	if (k == INT_MIN) {
		for (i = 0; i < 3; i++)
			v[i] = leaving ? d[i] : -d[i];
		k = rc__exp3(v);
		for (i = 0; i < 3; i++)
			v[i] = rc__ldexp(v[i], -k);
	} else
		for (i = 0; i < 3; i++)
			v[i] = bz_dk(&g[i], -k);
	len = sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
	for (i = 0; i < 3; i++)
		nv[i] = v[i] / len;
}

static void
sphere_ex(const double *o, const double *d, const double *c, double r,
    const rc_ray *ray, unsigned need, rc_result *res)
{
	struct sph_ex x;
	xe t[2];
	int i, n = 0, sgn;

	sph_ex_init(&x, o, d, c, r);
	sgn = rc__bz_sign(&x.disc);
	res->kase = sgn > 0 ? RC_CASE_TWO : sgn == 0 ? RC_CASE_ONE :
	    RC_CASE_NONE;
	if (sgn >= 0)
		n = rc__xe_quad(&x.A, &x.B, &x.C, &x.disc, t);
	if (need & RC_NEED_STEPS) {
		rc_quad_steps *s = &res->steps.sphere;
		RC_BZ(p, 4);

		memset(s, 0, sizeof *s);
		for (i = 0; i < 3; i++)
			s->f[i] = bz_d(&x.f[i]);
		s->a = bz_d(&x.A);
		s->b = bz_dk(&x.B, 1);
		s->c = bz_d(&x.C);
		rc__bz_mul(&p, &x.B, &x.B);
		s->b2 = bz_dk(&p, 2);
		rc__bz_mul(&p, &x.A, &x.C);
		s->ac4 = bz_dk(&p, 2);
		s->disc = bz_dk(&x.disc, 2);
		s->disc_err = 0;	/* exact, then rounded once */
	}
	for (i = 0; i < n; i++) {
		double err, tv = rc__xe_to_double(t[i], &err);
		rc_hit *h;
		int fr;

		if (!isfinite(tv) || beyond(o, d, c, r, i, n, tv, err)) {
			res->flags |= RC_FLAG_OVERFLOW;
			continue;
		}
		fr = front(o, d, c, r, ray, i, n, tv, err, &res->flags);
		h = rc__new_hit(res);
		h->t = tv;
		h->front = fr;
		if (need & RC_NEED_ERR)
			h->t_err = err;
		if (need & (RC_NEED_POINT | RC_NEED_STEPS))
			for (int j = 0; j < 3; j++)
				h->point[j] = fma(tv, d[j], o[j]);
		if (need & (RC_NEED_NORMAL | RC_NEED_STEPS))
			sph_normal(&x, d, tv, i == n - 1 && n == 2, h->normal);
		if (need & RC_NEED_STEPS)
			res->steps.sphere.t[res->nhits - 1] = tv;
	}
	rc__finish_hits(res);
}

/* ------------------------------------------------------------------ */

/* textbook, qroots, haines: plain double, as a student would code them. */
static int
sphere_naive(const double *o, const double *d, const double *c, double r,
    const rc_ray *ray, unsigned need, int method, rc_result *res)
{
	double f[3], a, b, cc, disc, t[2];
	int i, n;

	for (i = 0; i < 3; i++)
		f[i] = o[i] - c[i];
	a = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
	b = 2 * (d[0] * f[0] + d[1] * f[1] + d[2] * f[2]);
	cc = f[0] * f[0] + f[1] * f[1] + f[2] * f[2] - r * r;
	if (method == RC_METHOD_HAINES) {
		/* disc = 4 a (r^2 - |f - (f.d/a) d|^2) */
		double s = 0.5 * b / a, l2 = 0;

		for (i = 0; i < 3; i++) {
			double li = f[i] - s * d[i];

			l2 += li * li;
		}
		disc = 4 * a * (r * r - l2);
		if (need & RC_NEED_STEPS) {
			rc_quad_steps *hs = &res->steps.sphere;

			memset(hs, 0, sizeof *hs);
			hs->h_s = s;
			for (i = 0; i < 3; i++)
				hs->h_l[i] = f[i] - s * d[i];
			hs->h_l2 = l2;
		}
	} else
		disc = b * b - 4 * a * cc;
	if (need & RC_NEED_STEPS) {
		rc_quad_steps *s = &res->steps.sphere;

		if (method != RC_METHOD_HAINES)
			memset(s, 0, sizeof *s);
		memcpy(s->f, f, sizeof f);
		s->a = a;
		s->b = b;
		s->c = cc;
		s->b2 = b * b;
		s->ac4 = 4 * a * cc;
		s->disc = disc;
		if (method != RC_METHOD_TEXTBOOK)
			rc__quad_q(a, b, cc, disc, s);
	}
	n = rc__quad_naive(a, b, cc, disc, method != RC_METHOD_TEXTBOOK, t);
	if (n < 0) {
		res->flags |= RC_FLAG_NONFINITE;
		res->kase = RC_CASE_NONE;
		return RC_OK;
	}
	res->kase = n == 2 ? RC_CASE_TWO : n == 1 ? RC_CASE_ONE : RC_CASE_NONE;
	for (i = 0; i < n; i++) {
		rc_hit *h = rc__new_hit(res);
		int j;

		h->t = t[i];
		h->front = t[i] >= ray->tmin && t[i] <= ray->tmax;
		if (need & (RC_NEED_POINT | RC_NEED_NORMAL | RC_NEED_STEPS))
			for (j = 0; j < 3; j++) {
				h->point[j] = o[j] + t[i] * d[j];
				h->normal[j] = (h->point[j] - c[j]) / r;
			}
		if (need & RC_NEED_STEPS)
			res->steps.sphere.t[i] = t[i];
	}
	rc__finish_hits(res);
	return RC_OK;
}

/*
 * The geometric method (rc_geo_steps in raycalc.h), in plain double as
 * it is taught: L = c - o, t_ca = L.d^, d^2 = L.L - t_ca^2,
 * t_hc = sqrt(r^2 - d^2), t = t_ca -+ t_hc, each over |d| to be in
 * units of d.  Its two early exits are the method's own: the origin
 * outside with the centre behind it (both roots then lie behind the
 * origin, so only when tmin >= 0), and d^2 > r^2.
 */
static int
sphere_geometric(const double *o, const double *d, const double *c,
    double r, const rc_ray *ray, unsigned need, rc_result *res)
{
	rc_geo_steps g;
	int i, n;

	assert(r > 0 && !(d[0] == 0 && d[1] == 0 && d[2] == 0));
	memset(&g, 0, sizeof g);
	for (i = 0; i < 3; i++)
		g.L[i] = c[i] - o[i];
	g.len = sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
	for (i = 0; i < 3; i++)
		g.dhat[i] = d[i] / g.len;
	g.LL = g.L[0] * g.L[0] + g.L[1] * g.L[1] + g.L[2] * g.L[2];
	g.r2 = r * r;
	g.outside = g.LL > g.r2;
	g.tca = g.L[0] * g.dhat[0] + g.L[1] * g.dhat[1] + g.L[2] * g.dhat[2];
	g.d2 = g.LL - g.tca * g.tca;
	if (need & RC_NEED_STEPS)
		res->steps.geometric = g;
	if (!isfinite(g.d2) || !isfinite(g.r2) || !(g.len > 0)) {
		res->flags |= RC_FLAG_NONFINITE;
		res->kase = RC_CASE_NONE;
		return RC_OK;
	}
	if (g.outside && g.tca < 0 && ray->tmin >= 0) {
		res->kase = RC_CASE_BEHIND;
		rc__finish_hits(res);
		return RC_OK;
	}
	if (g.d2 > g.r2) {
		res->kase = RC_CASE_NONE;
		rc__finish_hits(res);
		return RC_OK;
	}
	g.thc = sqrt(g.r2 - g.d2);
	g.t[0] = (g.tca - g.thc) / g.len;
	g.t[1] = (g.tca + g.thc) / g.len;
	n = g.thc == 0 ? 1 : 2;
	if (!isfinite(g.t[0]) || !isfinite(g.t[1])) {
		res->flags |= RC_FLAG_NONFINITE;
		n = 0;
	}
	if (need & RC_NEED_STEPS)
		res->steps.geometric = g;
	res->kase = n == 2 ? RC_CASE_TWO : n == 1 ? RC_CASE_ONE : RC_CASE_NONE;
	for (i = 0; i < n; i++) {
		rc_hit *h = rc__new_hit(res);
		int j;

		h->t = g.t[i];
		h->front = g.t[i] >= ray->tmin && g.t[i] <= ray->tmax;
		if (need & (RC_NEED_POINT | RC_NEED_NORMAL | RC_NEED_STEPS))
			for (j = 0; j < 3; j++) {
				h->point[j] = o[j] + g.t[i] * d[j];
				h->normal[j] = (h->point[j] - c[j]) / r;
			}
	}
	rc__finish_hits(res);
	return RC_OK;
}

/*
 * Everything the fast path leaves: full checks first (the first failing
 * one names the status), then the fast path once more for a 2D
 * exercise (as the 3D one with z = 0), then the double-double kernel.
 */
RC_NOINLINE static int
sphere_general(const rc_ray *ray, const rc_sphere *s, unsigned need,
    int method, rc_result *res)
{
	double o[3], d[3], c[3];
	struct rc__in in[2];
	int st;

	if (res == NULL || ray == NULL || s == NULL)
		return rc__fail(res, RC_ENULL);
	rc__fail(res, RC_OK);
	in[0].v = s->c;
	in[0].n = ray->dim;	/* 2D: z is not read */
	in[1].v = &s->r;
	in[1].n = 1;
	if ((st = rc__ray_in(ray, 0, o, d, in, 2)) != RC_OK)
		return rc__fail(res, st);
	rc__vec_in(s->c, ray->dim, c);
	if (!(s->r > 0))
		return rc__fail(res, RC_ERADIUS);
	switch (method) {
	case RC_METHOD_STABLE:
		if (!(need & RC_NEED_STEPS)) {
			if (ray->dim == 2) {
				rc_ray r3 = *ray;
				rc_sphere s3 = *s;

				memcpy(r3.o, o, sizeof o);
				memcpy(r3.d, d, sizeof d);
				memcpy(s3.c, c, sizeof c);
				r3.dim = 3;
				return sphere_fast(&r3, &s3, need, method, res);
			}
			res->flags = RC_FLAG_FALLBACK;
		}
		sphere_ex(o, d, c, s->r, ray, need, res);
		return RC_OK;
	case RC_METHOD_TEXTBOOK:
	case RC_METHOD_QROOTS:
	case RC_METHOD_HAINES:
		return sphere_naive(o, d, c, s->r, ray, need, method, res);
	case RC_METHOD_GEOMETRIC:
		return sphere_geometric(o, d, c, s->r, ray, need, res);
	default:
		return rc__fail(res, RC_EMETHOD);
	}
}

/* The FMA copy's name (RC_DISPATCH), declared in the file that calls
   and defines it. */
#if defined(RC_HAVE_FMA_CLONE) || defined(RC_FMA_CLONE)
int rc__ray_sphere_fma(const rc_ray *, const rc_sphere *, unsigned, int,
    rc_result *);
#endif

/* The FMA copy of this file (RC_FMA_CLONE) defines the function that
   RC_DISPATCH calls, rc__ray_sphere_fma, instead. */
#ifdef RC_FMA_CLONE
#define rc_ray_sphere rc__ray_sphere_fma
#else
/*
 * The textbook's calls, from the base copy's entry: its common case runs
 * here, before the dispatch (it has no FMA, and the FMA copy would give
 * the same bits one call later); the rest goes to sphere_general in the
 * copy the dispatch picks.  A function of its own, so that the entry of
 * the other methods saves no registers for it.
 */
RC_NOINLINE static int
sphere_tb_entry(const rc_ray *ray, const rc_sphere *s, unsigned need,
    int method, rc_result *res)
{
	int st = sphere_tb(ray, s, need, res);

	if (st != RC__RESCUE_NO)
		return st;
	RC_DISPATCH(ray_sphere, (ray, s, need, method, res));
	return sphere_general(ray, s, need, method, res);
}
#endif

int
rc_ray_sphere(const rc_ray *ray, const rc_sphere *s, unsigned need,
    int method, rc_result *res)
{
#ifndef RC_FMA_CLONE
	if (method == RC_METHOD_TEXTBOOK)
		return sphere_tb_entry(ray, s, need, method, res);
#endif
	RC_DISPATCH(ray_sphere, (ray, s, need, method, res));
	if (method == RC_METHOD_TEXTBOOK)
		return sphere_general(ray, s, need, method, res);
	return sphere_fast(ray, s, need, method, res);
}
