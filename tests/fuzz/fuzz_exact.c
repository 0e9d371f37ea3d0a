/*
 * fuzz_exact.c: libFuzzer target for the exact engine (cli/exact.c on
 * cli/big.c; issue 13) against the library, on exercises whose typed
 * numbers are doubles, so that the exercise as typed and as the library
 * sees it are one and the same and the library must agree with the exact
 * run everywhere (raycalc(1), EXACT ANSWERS).
 *
 * The bytes drive tests/xvgen.c's generator (the verdict sweep's, which
 * aims at tangents, edges, faces and corners, at every exponent from
 * subnormal to 1e308), whose doubles are written as words with every
 * digit of their exact decimal value ("%.767e": no double has more
 * significant digits) and read back through the command line's own path
 * (parse_arg, exercise_build, exercise_run with the stable method); then
 * exact_compute.  Byte 0 picks the primitive; the interval is the
 * default one, or [0, tmax] / [tmin, inf) chosen by the generator when
 * bit 7 of byte 0 is set.
 *
 * Checked, besides memory and UB:
 *  - the exact run reports no typed number as rounded (every word is a
 *    double exactly; X->rounded would be a reading bug);
 *  - a run that is not exact all the way says why, with one of the
 *    documented reasons (the size limit, two different square roots, a
 *    division by zero, out of memory), and nothing else;
 *  - a complete run agrees with the library on what it promises
 *    (X->vagree: every verdict and case exactly, each hit's t within
 *    t_err).  Other step values (X->agree) are no promise, but
 *  - a barycentric exercise's steps (den, num2, num3, and in 3D N and
 *    the distance) are, within 17/32 ulp (test_verdict's verdict-bsteps
 *    checks them too): the library's double is the exact value
 *    correctly rounded or a neighbour of it.
 * A failure prints the words and the engine's message, then abort()s.
 */
#include <assert.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "exact.h"
#include "xround.h"
#include "xvgen.h"

int LLVMFuzzerInitialize(int *argc, char ***argv);
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

#define WORDMAX 2600	/* "axis=" and three 775-byte numbers */
#define NWORDS 9	/* o d tmin tmax, and a cylinder's c axis r h caps */

static char words[NWORDS][WORDMAX];
static int nwords;

int
LLVMFuzzerInitialize(int *argc, char ***argv)
{
	(void)argc;
	(void)argv;
	return 0;
}

/* name=v[0],...,v[n-1] as the next word, each number exactly (n = 0:
   name is the whole word). */
static void
word(const char *name, const double *v, int n)
{
	char *w;
	size_t k;
	int i;

	assert(nwords < NWORDS);
	w = words[nwords++];
	k = (size_t)snprintf(w, WORDMAX, n ? "%s=" : "%s", name);
	for (i = 0; i < n; i++) {
		if (isinf(v[i]))
			k += (size_t)snprintf(w + k, WORDMAX - k, "%s%s",
			    i ? "," : "", v[i] > 0 ? "inf" : "-inf");
		else
			k += (size_t)snprintf(w + k, WORDMAX - k, "%s%.767e",
			    i ? "," : "", v[i]);
		if (k >= WORDMAX)
			abort();	/* WORDMAX is too small */
	}
}

static void
words_of(const xv_input *in)
{
	int dim = in->prim == RC_PRIM_BARYCENTRIC ? in->u.bary.dim :
	    in->ray.dim;

	nwords = 0;
	if (in->prim != RC_PRIM_BARYCENTRIC) {
		word("o", in->ray.o, dim);
		word("d", in->ray.d, dim);
		if (in->ray.tmin != 0)
			word("tmin", &in->ray.tmin, 1);
		if (in->ray.tmax != INFINITY)
			word("tmax", &in->ray.tmax, 1);
	}
	switch (in->prim) {
	case RC_PRIM_SPHERE:
		word("c", in->u.sphere.c, dim);
		word("r", &in->u.sphere.r, 1);
		break;
	case RC_PRIM_PLANE:
		word("n", in->u.plane.n, dim);
		if (in->u.plane.has_point)
			word("p", in->u.plane.p, dim);
		else
			word("D", &in->u.plane.D, 1);
		break;
	case RC_PRIM_TRIANGLE:
		word("A", in->u.tri.A, 3);
		word("B", in->u.tri.B, 3);
		word("C", in->u.tri.C, 3);
		break;
	case RC_PRIM_BOX:
		word("min", in->u.box.min, dim);
		word("max", in->u.box.max, dim);
		break;
	case RC_PRIM_QUAD:
		word("Q", in->u.quad.Q, 3);
		word("u", in->u.quad.u, 3);
		word("v", in->u.quad.v, 3);
		break;
	case RC_PRIM_CYLINDER:
		word("c", in->u.cyl.c, 3);
		word("axis", in->u.cyl.axis, 3);
		word("r", &in->u.cyl.r, 1);
		if (in->u.cyl.h > 0)
			word("h", &in->u.cyl.h, 1);
		if (in->u.cyl.h > 0 && in->u.cyl.open)
			word("caps=no", NULL, 0);
		break;
	case RC_PRIM_DISK:
		word("c", in->u.disk.c, 3);
		word("n", in->u.disk.n, 3);
		word("r", &in->u.disk.r, 1);
		break;
	default:
		word("A", in->u.bary.A, dim);
		word("B", in->u.bary.B, dim);
		word("C", in->u.bary.C, dim);
		word("p", in->u.bary.P, dim);
		break;
	}
}

static void
fail(const char *prim, const char *what, const char *detail)
{
	int i;

	fprintf(stderr, "fuzz_exact: %s: %s\n  raycalc %s", what, detail, prim);
	for (i = 0; i < nwords; i++)
		fprintf(stderr, " %s", words[i]);
	fputc('\n', stderr);
	abort();
}

/*
 * A barycentric step against its exact value: rc_barycentric promises
 * each within 1/2 + 1/32 ulp (raycalc(3)), so the library's double is
 * the exact value correctly rounded (xr_double) or one of its two
 * neighbours; an exact value beyond the double range is not compared.
 */
static void
bary_step(const char *prim, const char *what, const xs *v, double lib)
{
	char msg[200];
	double r;

	if (!exact_valid(v) || xr_double(v, &r) != 0 || isinf(r))
		return;
	if (lib == r || lib == nextafter(r, INFINITY) ||
	    lib == nextafter(r, -INFINITY))
		return;
	snprintf(msg, sizeof msg, "%s: library %.17g, exact rounded %.17g",
	    what, lib, r);
	fail(prim, "a barycentric step is not within its promise", msg);
}

static void
bary_steps(const char *prim, const struct exercise *ex,
    const struct exact *X)
{
	const rc_bary_steps *st = &ex->bres.steps;
	int i;

	bary_step(prim, "den", &X->bden, st->den);
	bary_step(prim, "num2", &X->num2, st->num2);
	bary_step(prim, "num3", &X->num3, st->num3);
	if (ex->dim == 3) {
		for (i = 0; i < 3; i++)
			bary_step(prim, "normal", &X->bN[i], st->normal[i]);
		bary_step(prim, "dist", &X->dist, st->dist);
	}
}

/* The documented reasons for an exact run that stops short. */
static int
known_reason(const char *why)
{
	return strstr(why, "size limit") != NULL ||
	    strstr(why, "two different square roots") != NULL ||
	    strstr(why, "division by zero") != NULL ||
	    strstr(why, "out of memory") != NULL;
}

int
LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	static const char *const names[RC_NPRIM] = { "sphere", "plane",
	    "triangle", "box", "cylinder", "barycentric", "disk", "quad" };
	static struct exact X;
	struct exercise ex;
	struct input inp;
	xv_input in;
	xv_case k;
	xvg g;
	char err[512], *w[NWORDS];
	int rp, prim, i;

	if (size < 2)
		return 0;
	rp = data[0] % RC_NPRIM;
	xvg_bytes(&g, data + 1, size - 1);
	(void)xvg_geometry(&g, rp, &in);
	if ((data[0] & 0x80) && rp != RC_PRIM_BARYCENTRIC) {
		xv_eval(&in, &k);
		xvg_interval(&g, &in, &k);
	}
	words_of(&in);
	prim = prim_lookup(names[rp]);
	if (prim < 0)
		abort();
	memset(&inp, 0, sizeof inp);
	for (i = 0; i < nwords; i++)
		w[i] = words[i];
	for (i = 0; i < nwords; i++)
		if (parse_arg(prim, w + i, nwords - i, &inp, 0, err,
		    sizeof err) != 0)
			fail(names[rp], "a double's exact decimal was refused",
			    err);
	/* the library may refuse the input (a degenerate triangle, a zero
	   direction): the exact engine then has nothing to check */
	if (exercise_build(prim, &inp, &ex, err, sizeof err) != 0 ||
	    exercise_run(&ex, RC_METHOD_STABLE, RC_NEED_EVERYTHING, err,
	    sizeof err) != 0)
		return 0;
	(void)exact_compute(&ex, &X);
	if (X.rounded)
		fail(names[rp], "a typed double counted as rounded", X.why);
	if (!X.ok) {
		if (!known_reason(X.why))
			fail(names[rp], "stopped short for no documented reason",
			    X.why);
	} else if (!X.vagree)
		fail(names[rp], "the library and the exact run disagree",
		    X.disagree);
	else if (rp == RC_PRIM_BARYCENTRIC)
		bary_steps(names[rp], &ex, &X);
	exact_free(&X);
	return 0;
}
