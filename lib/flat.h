/*
 * flat.h: the plane of a flat primitive (triangle.c, quad.c): its t
 * certified to 4 ulp by one shared computation (not installed).
 */
#ifndef RC_FLAT_H
#define RC_FLAT_H

#include "internal.h"

/*
 * t certified to 4 ulp: t = (g.N)/(d.N) with g = P - o exact (TwoSum:
 * gh + gl), the corner P, and N = e1 x e2 from the edges e1 = e1h + e1l,
 * e2 = e2h + e2l (the triangle's B - A and C - A by TwoSum; the quad's
 * u and v exactly, their lo parts zero, so every term the bound counts
 * for them is zero and the bound holds as derived).  N is compensated:
 * each component is hi + lo within 44u^2 M_i (M_i = |p| + |q| of its two
 * products: the TwoProduct and TwoSum errors and the first-order lo
 * cross terms are each at most u M_i, their sum rounds with gamma(10),
 * the dropped lo*lo terms 2u^2 M_i).  Then d.N by Dot2 is within
 * 80u^2 sum |d_i| M_i, and g.N within 94u^2 sum |g_i| M_i (the same,
 * plus the first-order g_lo and N_lo products rounded with gamma(6)).
 * The quotient with one correction, as in plane.c.  slack is the
 * caller's FAST_SLACK, its allowance for underflow in the bounds.
 * Fills Nh, N's hi parts, for the normal; 1 when t is certified.
 */
static inline int
rc__flat_t(const double *o, const double *d, const double *P,
    const double *e1h, const double *e1l, const double *e2h,
    const double *e2l, double slack, double *tp, double *terr, double *Nh)
{
	double gh[3], gl[3], Nl[3], M[3];
	double dh, dl, nh, nl, gm = 0, dm = 0, eD, eN, t0, rho, t, ext;
	double cr = 0;
	int i;

	for (i = 0; i < 3; i++) {
		double z;

		gh[i] = P[i] - o[i];
		z = gh[i] - P[i];
		gl[i] = (P[i] - (gh[i] - z)) - (o[i] + z);
	}
	for (i = 0; i < 3; i++) {
		int j = (i + 1) % 3, k = (i + 2) % 3;
		double p = e1h[j] * e2h[k], pe = fma(e1h[j], e2h[k], -p);
		double q = e1h[k] * e2h[j], qe = fma(e1h[k], e2h[j], -q);
		double s = p - q, y = s - p, se = (p - (s - y)) + (-q - y);

		Nh[i] = s;
		Nl[i] = (se + (pe - qe)) + ((e1h[j] * e2l[k] + e1l[j] * e2h[k]) -
		    (e1h[k] * e2l[j] + e1l[k] * e2h[j]));
		M[i] = fabs(p) + fabs(q);
	}
	/* d.N: Dot2 on the hi parts, the lo parts in double */
	dh = d[0] * Nh[0];
	dl = fma(d[0], Nh[0], -dh);
	nh = gh[0] * Nh[0];
	nl = fma(gh[0], Nh[0], -nh);
	for (i = 1; i < 3; i++) {
		double h = d[i] * Nh[i], r = fma(d[i], Nh[i], -h);
		double x = dh + h, z = x - dh;

		dl += ((dh - (x - z)) + (h - z)) + r;
		dh = x;
		h = gh[i] * Nh[i];
		r = fma(gh[i], Nh[i], -h);
		x = nh + h;
		z = x - nh;
		nl += ((nh - (x - z)) + (h - z)) + r;
		nh = x;
	}
	for (i = 0; i < 3; i++) {
		dl += d[i] * Nl[i];
		cr += gh[i] * Nl[i] + gl[i] * Nh[i];
		dm += fabs(d[i]) * M[i];
		gm += fabs(gh[i]) * M[i];
	}
	nl += cr;
	eD = 80 * RC_U2 * dm + slack;
	eN = 94 * RC_U2 * gm + slack;
	if (!(fabs(nh + nl) > 0x1p20 * eN) || !(fabs(dh + dl) > 0x1p20 * eD))
		return 0;
	/* renormalize (TwoSum, exact): Dot2's lo part need not be small
	   against its hi part, and the correction below divides by dh */
	rc__renorm(&nh, &nl);
	rc__renorm(&dh, &dl);
	t0 = nh / dh;
	rho = (fma(-t0, dh, nh) + nl) - t0 * dl;
	t = t0 + rho / dh;
	ext = 1.01 * RC_U * fabs(t) + fabs(t) * (1.01 * (eN / fabs(nh + nl) +
	    eD / fabs(dh + dl)) + 16 * RC_U2);
	*tp = t;
	*terr = XD_UP(ext);
	return isfinite(t) && t != 0 && ext <= 4 * RC_U * fabs(t);
}

#endif
