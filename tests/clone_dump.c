/*
 * clone_dump.c: every result of every kernel, every method and five need
 * masks on the verdict sweep's inputs (tests/xvgen.c: tangents, edges,
 * faces, corners, over the whole double range): one line per input,
 * the hash of every call's results (FNV-1a of their bits) in hex.
 *
 * Built twice: against the library as built (whose public functions run
 * the FMA copy of each kernel on a CPU with FMA, lib/internal.h) and
 * against a copy built without the FMA copies.  tests/run.sh compares
 * the two outputs line for line: the library promises that the answers
 * do not depend on the CPU, and no other test runs the copy without FMA
 * on a machine that has it.
 *
 * usage: clone_dump [cases per primitive]  (default 4000)
 */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "raycalc.h"
#include "xvgen.h"

/* FNV-1a over bytes */
static uint64_t
fnv(uint64_t h, const void *p, size_t n)
{
	const unsigned char *b = p;

	while (n-- > 0) {
		h ^= *b++;
		h *= 0x100000001b3ull;
	}
	return h;
}

static uint64_t
fnv_d(uint64_t h, double x)
{
	uint64_t u;

	memcpy(&u, &x, sizeof u);
	return fnv(h, &u, sizeof u);
}

/*
 * The hash of what the contract defines: the status, the header, the
 * filled hits field by field (not the padding), and the steps when they
 * were asked for, field by field through the hits' doubles only (the
 * derivation's own values are the CLI tests' business).
 */
static uint64_t
hash_result(int st, const rc_result *r)
{
	uint64_t h = 0xcbf29ce484222325ull;
	int i, j;

	h = fnv(h, &st, sizeof st);
	h = fnv(h, &r->hit, sizeof r->hit);
	h = fnv(h, &r->nearest, sizeof r->nearest);
	h = fnv(h, &r->nhits, sizeof r->nhits);
	h = fnv(h, &r->kase, sizeof r->kase);
	h = fnv(h, &r->flags, sizeof r->flags);
	for (i = 0; i < r->nhits && i < RC_MAX_HITS; i++) {
		const rc_hit *x = &r->hits[i];

		h = fnv_d(h, x->t);
		h = fnv_d(h, x->t_err);
		for (j = 0; j < 3; j++) {
			h = fnv_d(h, x->point[j]);
			h = fnv_d(h, x->normal[j]);
			h = fnv_d(h, x->bary[j]);
		}
		h = fnv(h, &x->front, sizeof x->front);
		h = fnv(h, &x->part, sizeof x->part);
	}
	return h;
}

static int
call(const xv_input *in, unsigned need, int method, rc_result *r)
{
	switch (in->prim) {
	case RC_PRIM_SPHERE:
		return rc_ray_sphere(&in->ray, &in->u.sphere, need, method, r);
	case RC_PRIM_PLANE:
		return rc_ray_plane(&in->ray, &in->u.plane, need, method, r);
	case RC_PRIM_TRIANGLE:
		return rc_ray_triangle(&in->ray, &in->u.tri, need, method, r);
	case RC_PRIM_BOX:
		return rc_ray_box(&in->ray, &in->u.box, need, method, r);
	case RC_PRIM_DISK:
		return rc_ray_disk(&in->ray, &in->u.disk, need, method, r);
	case RC_PRIM_QUAD:
		return rc_ray_quad(&in->ray, &in->u.quad, need, method, r);
	default:
		return rc_ray_cylinder(&in->ray, &in->u.cyl, need, method, r);
	}
}

int
main(int argc, char **argv)
{
	long n = argc > 1 ? atol(argv[1]) : 4000, i;
	int prim, m, k;
	xvg g;
	xv_input in;
	rc_result r;
	rc_bary_result b;

	for (prim = 0; prim < RC_NPRIM; prim++) {
		xvg_seed(&g, 0x5eed0000u + (unsigned)prim);
		for (i = 0; i < n; i++) {
			const char *kind = xvg_geometry(&g, prim, &in);
			uint64_t h;

			if (kind == NULL)
				continue;
			if (prim == RC_PRIM_BARYCENTRIC) {
				const xv_bary_in *q = &in.u.bary;

				h = 0xcbf29ce484222325ull;
				for (k = 0; k < 2; k++) {
					int st = rc_barycentric(q->A, q->B, q->C,
					    q->P, q->dim, k ? RC_NEED_EVERYTHING :
					    RC_NEED_HIT, &b);

					h = fnv(h, &st, sizeof st);
					h = fnv(h, &b.inside, sizeof b.inside);
					h = fnv(h, &b.flags, sizeof b.flags);
					h = fnv_d(h, b.lambda[0]);
					h = fnv_d(h, b.lambda[1]);
					h = fnv_d(h, b.lambda[2]);
				}
				printf("%s %ld %s %016llx\n", xvc_prim_name(prim),
				    i, kind, (unsigned long long)h);
				continue;
			}
			/* every fifth case with an interval that is not [0, inf) */
			if (i % 5 == 4) {
				in.ray.tmin = in.ray.d[0] != 0 ? 0.5 : -1;
				in.ray.tmax = i % 10 == 9 ? 1e3 : in.ray.tmax;
			}
			h = 0;
			for (m = 0; m < RC_NMETHOD; m++) {
				if (!rc_method_ok(prim, m))
					continue;
				for (k = 0; k < XVC_NMASK; k++) {
					int st;

					memset(&r, 0, sizeof r);
					st = call(&in, xvc_masks[k], m, &r);
					h = h * 31 + hash_result(st, &r);
				}
			}
			printf("%s %ld %s %016llx\n", xvc_prim_name(prim), i,
			    kind, (unsigned long long)h);
		}
	}
	return ferror(stdout) ? 1 : 0;
}
