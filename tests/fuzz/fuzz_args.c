/*
 * fuzz_args.c: libFuzzer target for the whole argument path of
 * raycalc(1) after option parsing: cli/parse.c (parse_arg, parse_word,
 * exercise_build, exercise_run) and the three printers.
 *
 * Input layout: byte 0 picks the primitive (or, when the first word is a
 * primitive's name, that word does), byte 1 the method, byte 2 the
 * printer (text, JSON, brief or --latex), --ascii and --digits, byte 3 the need mask and (bits 0-1)
 * the exact answers: automatic as main.c's default or --no-exact
 * (not --exact, whose refusal of a fallback exits) (FUZZ_NO_EXACT in the environment forces --no-exact, to
 * fuzz past a known bug there); the rest is split
 * at spaces, tabs, newlines and NULs into NAME=VALUE words.  stdout is
 * /dev/null, so the printers run fully but nothing is kept.
 *
 * Checked besides memory and UB: a word that parse_word refuses, a build
 * or a run that fails, leaves a message; a successful run of the default
 * method leaves no NaN in the result.
 */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "exact.h"
#include "latex.h"
#include "out.h"

int LLVMFuzzerInitialize(int *argc, char ***argv);
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

#define MAXW 64

int
LLVMFuzzerInitialize(int *argc, char ***argv)
{
	(void)argc;
	(void)argv;
	if (freopen("/dev/null", "w", stdout) == NULL)
		abort();
	return 0;
}

static int
nan_in(const double *v, int n)
{
	int i;

	for (i = 0; i < n; i++)
		if (isnan(v[i]))
			return 1;
	return 0;
}

static void
check_result(const struct exercise *ex, unsigned need)
{
	const rc_result *r = &ex->res;
	int i;

	if (ex->prim == RC_PRIM_BARYCENTRIC) {
		if (nan_in(ex->bres.lambda, 3))
			abort();
		return;
	}
	if (r->nhits < 0 || r->nhits > RC_MAX_HITS)
		abort();
	/* RC_NEED_HIT alone fills the verdict and leaves the hits zero. */
	if ((need & (RC_NEED_T | RC_NEED_ALL)) && r->hit &&
	    (r->nearest < 0 || r->nearest >= r->nhits))
		abort();
	for (i = 0; i < r->nhits; i++)
		if (isnan(r->hits[i].t) || nan_in(r->hits[i].point, 3) ||
		    nan_in(r->hits[i].normal, 3))
			abort();
}

/* The words of the rest of the input; returns their count. */
static int
split(char *s, size_t n, char **w)
{
	size_t i;
	int k = 0, in = 0;

	for (i = 0; i < n; i++) {
		char c = s[i];

		if (c == ' ' || c == '\t' || c == '\n' || c == '\0') {
			s[i] = '\0';
			in = 0;
		} else if (!in && k < MAXW) {
			w[k++] = s + i;
			in = 1;
		}
	}
	return k;
}

int
LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	static const unsigned needs[] = {
		RC_NEED_EVERYTHING, RC_NEED_T | RC_NEED_POINT, RC_NEED_HIT,
		RC_NEED_ALL | RC_NEED_STEPS, RC_NEED_STEPS
	};
	static struct exact xs;	/* large: not on the stack */
	struct exact *X;
	struct exercise ex;
	struct input in;
	struct opts op;
	char err[512], *s, *w[MAXW];
	int prim, method, mode, nw, i, first = 0;
	unsigned need;

	if (size < 4)
		return 0;
	prim = data[0] % RC_NPRIM;
	method = data[1] % (RC_NMETHOD + 1);	/* one past: EMETHOD */
	mode = data[2];
	need = data[3] < 0xe0 ? RC_NEED_EVERYTHING :
	    needs[data[3] % (sizeof needs / sizeof needs[0])];
	s = malloc(size - 4 + 1);
	if (s == NULL)
		return 0;
	memcpy(s, data + 4, size - 4);
	s[size - 4] = '\0';
	nw = split(s, size - 4, w);
	if (nw > 0 && prim_lookup(w[0]) >= 0) {
		prim = prim_lookup(w[0]);
		first = 1;
	}

	memset(&in, 0, sizeof in);
	memset(&op, 0, sizeof op);
	for (i = first; i < nw; i++) {
		err[0] = '\0';
		if (parse_arg(prim, w + i, nw - i, &in, 0, err, sizeof err) != 0) {
			if (err[0] == '\0')
				abort();
			goto out;
		}
	}
	err[0] = '\0';
	if (exercise_build(prim, &in, &ex, err, sizeof err) != 0) {
		if (err[0] == '\0')
			abort();
		goto out;
	}
	if (!method_ok(prim, method))
		method = RC_METHOD_STABLE;
	err[0] = '\0';
	if (exercise_run(&ex, method, need, err, sizeof err) != 0) {
		if (err[0] == '\0')
			abort();
		goto out;
	}
	if (method == RC_METHOD_STABLE)
		check_result(&ex, need);
	(void)exercise_hit(&ex);
	(void)prim_title(&ex);

	op.method = method;
	/* Not --exact: its refusal of a fallback is die(), an exit. */
	op.exact = (data[3] & 3) == 3 ? 0 : -1;
	if (getenv("FUZZ_NO_EXACT"))
		op.exact = 0;
	op.ascii = (mode >> 2) & 1;
	op.errors = (mode >> 3) & 1;
	op.digits = (mode >> 4) & 1 ? (mode >> 5) + 1 : 0;
	fflush(stdout);
	op.latex = (mode & 3) == 3;
	/* --latex reads the text back in UTF-8, as main.c prints it */
	out_init(op.latex ? 0 : op.ascii, op.digits);
	out_set_dim(ex.dim);
	/* The printers are written for the need main.c asks for, and read
	   the exact values main.c computes once */
	(void)exact_once(&ex, need == RC_NEED_EVERYTHING ? op.exact : 0, &xs,
	    &X, err, sizeof err);
	switch (mode & 3) {
	case 0:
		if (need == RC_NEED_EVERYTHING)
			show_text(&ex, &op, X);
		break;
	case 3:
		/* --latex (--standalone by --ascii's bit) */
		if (need == RC_NEED_EVERYTHING)
			(void)latex_print(&ex, &op, X, (mode >> 2) & 1);
		break;
	case 1:
		op.json = 1;
		if (need == RC_NEED_EVERYTHING)
			show_json(&ex, &op, X);
		break;
	case 2:
		op.brief = 1;
		/* main.c asks for the brief need only under --no-exact: the
		   exact engine and the typed answer read the steps */
		if (need == RC_NEED_EVERYTHING ||
		    (need == (RC_NEED_T | RC_NEED_POINT) && op.exact == 0))
			(void)show_brief(&ex, &op, X, NULL);
		break;
	}
	(void)out_finish();
out:
	free(s);
	return 0;
}
