/*
 * fuzz_verdict.c: libFuzzer target for the verdicts of the default method
 * against the exact oracle (tests/xv.c), with the checks of the sweep
 * tests/test_verdict.c (tests/xvgen.c's xvc_check): status, verdict with
 * every need mask, case, hit count, front flags, nearest, t within 4
 * ulp, t_err, no NaN; barycentric: inside and the lambdas' signs.  A
 * disagreement prints the input as a C initializer (doubles in %a) and
 * what the kernel said and what is exact, then abort()s.
 *
 * Input layout:
 *   byte 0: bit 0 the mode, bits 1-7 the primitive (% RC_NPRIM);
 *   byte 1: a need mask checked besides the sweep's five (0: none; with
 *           any bit beyond RC_NEED_HIT, RC_NEED_T is added);
 *   mode 1, the generator: the rest of the bytes drive tests/xvgen.c's
 *           generator, which aims at tangents, edges, faces and corners
 *           and chooses the interval around the exact hits (past the
 *           last byte it goes on pseudo-randomly, from a hash of them);
 *   mode 0, raw doubles: byte 2 flags (bit 0 dim 2 instead of 3, bit 1
 *           the plane's has_point, bit 2 tmax = +inf, bit 3 the
 *           cylinder's open), then 8-byte
 *           doubles (little-endian IEEE bit patterns; missing ones are 0)
 *           in this order: o[3] d[3] tmin tmax and then
 *             sphere c[3] r; plane n[3] D p[3]; triangle A[3] B[3] C[3];
 *             box min[3] max[3]; cylinder c[3] axis[3] r h;
 *             disk c[3] n[3] r;
 *             barycentric A[3] B[3] C[3] P[3] (no ray: o.. are skipped).
 *           Any exponent; a NaN or an infinity is rejected here (the
 *           kernels' refusal of those is test_api's business).  Inputs
 *           the kernel must refuse (r <= 0, d = 0, min > max, a
 *           degenerate triangle, tmin > tmax) are checked for their
 *           status.
 *
 * FUZZ_VERDICT_NO_INTERVAL in the environment keeps the interval at
 * [0, +inf), to fuzz past kernels that do not read tmin and tmax yet;
 * FUZZ_VERDICT_NO_ABORT counts disagreements instead of aborting, to fuzz
 * the oracle and the generator themselves (their asserts, ASan, UBSan).
 */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "xvgen.h"

int LLVMFuzzerInitialize(int *argc, char ***argv);
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

static xvc_stats st;
static int no_interval;

int
LLVMFuzzerInitialize(int *argc, char ***argv)
{
	(void)argc;
	(void)argv;
	no_interval = getenv("FUZZ_VERDICT_NO_INTERVAL") != NULL;
	xvc_init(&st, getenv("FUZZ_VERDICT_NO_ABORT") == NULL);
	return 0;
}

/* The raw doubles, one after the other; 0 past the end of the input. */
typedef struct rd {
	const uint8_t *p;
	size_t n, i;
	int bad;	/* a NaN or an infinity was read */
} rd;

static double
rd_next(rd *r)
{
	uint64_t b = 0;
	double x;
	int k;

	for (k = 0; k < 8; k++)
		b |= (uint64_t)(r->i < r->n ? r->p[r->i++] : 0) << (8 * k);
	memcpy(&x, &b, sizeof x);
	if (!isfinite(x))
		r->bad = 1;
	return x;
}

static void
rd_vec(rd *r, double v[3])
{
	v[0] = rd_next(r);
	v[1] = rd_next(r);
	v[2] = rd_next(r);
}

/* 1 when the bytes decode to finite inputs */
static int
decode_raw(int prim, const uint8_t *p, size_t n, xv_input *in)
{
	rd r = { p + 1, n > 0 ? n - 1 : 0, 0, 0 };
	int flags = n > 0 ? p[0] : 0;

	memset(in, 0, sizeof *in);
	in->prim = prim;
	if (prim == RC_PRIM_BARYCENTRIC) {
		in->u.bary.dim = flags & 1 ? 2 : 3;
		rd_vec(&r, in->u.bary.A);
		rd_vec(&r, in->u.bary.B);
		rd_vec(&r, in->u.bary.C);
		rd_vec(&r, in->u.bary.P);
		return !r.bad;
	}
	in->ray.dim = flags & 1 ? 2 : 3;
	rd_vec(&r, in->ray.o);
	rd_vec(&r, in->ray.d);
	in->ray.tmin = rd_next(&r);
	{
		/* tmax = +inf is the one infinity allowed */
		int bad = r.bad;

		in->ray.tmax = rd_next(&r);
		if (flags & 4 || in->ray.tmax == INFINITY) {
			in->ray.tmax = INFINITY;
			r.bad = bad;
		}
	}
	switch (prim) {
	case RC_PRIM_SPHERE:
		rd_vec(&r, in->u.sphere.c);
		in->u.sphere.r = rd_next(&r);
		break;
	case RC_PRIM_PLANE:
		rd_vec(&r, in->u.plane.n);
		in->u.plane.D = rd_next(&r);
		rd_vec(&r, in->u.plane.p);
		in->u.plane.has_point = (flags >> 1) & 1;
		break;
	case RC_PRIM_TRIANGLE:
		rd_vec(&r, in->u.tri.A);
		rd_vec(&r, in->u.tri.B);
		rd_vec(&r, in->u.tri.C);
		break;
	case RC_PRIM_BOX:
		rd_vec(&r, in->u.box.min);
		rd_vec(&r, in->u.box.max);
		break;
	case RC_PRIM_DISK:
		rd_vec(&r, in->u.disk.c);
		rd_vec(&r, in->u.disk.n);
		in->u.disk.r = rd_next(&r);
		break;
	case RC_PRIM_QUAD:
		rd_vec(&r, in->u.quad.Q);
		rd_vec(&r, in->u.quad.u);
		rd_vec(&r, in->u.quad.v);
		break;
	default:
		rd_vec(&r, in->u.cyl.c);
		rd_vec(&r, in->u.cyl.axis);
		in->u.cyl.r = rd_next(&r);
		in->u.cyl.h = rd_next(&r);
		in->u.cyl.open = (flags >> 3) & 1;
		break;
	}
	return !r.bad;
}

int
LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	xv_pos m;
	xv_input in;
	xv_case k;
	xv_bcase bk;
	const char *kind = "fuzz-raw";
	unsigned need;
	int prim;

	if (size < 2)
		return 0;
	prim = (data[0] >> 1) % RC_NPRIM;
	need = data[1];
	if (need & ~(unsigned)RC_NEED_HIT)
		need |= RC_NEED_T;
	m = xv_mark();
	if (data[0] & 1) {
		xvg g;

		xvg_bytes(&g, data + 2, size - 2);
		kind = xvg_geometry(&g, prim, &in);
		if (kind == NULL) {	/* the bytes steered it out of range */
			xv_release(m);
			return 0;
		}
		if (prim != RC_PRIM_BARYCENTRIC) {
			xv_eval(&in, &k);
			if (!no_interval)
				xvg_interval(&g, &in, &k);
		}
	} else {
		if (!decode_raw(prim, data + 2, size - 2, &in))
			goto out;
		if (no_interval && prim != RC_PRIM_BARYCENTRIC) {
			in.ray.tmin = 0;
			in.ray.tmax = INFINITY;
		}
		if (prim != RC_PRIM_BARYCENTRIC)
			xv_eval(&in, &k);
	}
	if (prim == RC_PRIM_BARYCENTRIC) {
		xv_barycentric(in.u.bary.A, in.u.bary.B, in.u.bary.C,
		    in.u.bary.P, in.u.bary.dim, &bk);
		xvc_check_bary(&st, &in, &bk, kind);
	} else {
		xvc_check(&st, &in, &k, kind);
		if (need)
			xvc_check_need(&st, &in, &k, kind, need);
	}
out:
	xv_release(m);
	return 0;
}
