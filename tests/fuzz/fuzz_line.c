/*
 * fuzz_line.c: libFuzzer target for the line parser that --batch and
 * scene files share: parse_word over the words of a line, as a layer on
 * top of the command line's words (cli/parse.c), then exercise_build,
 * exercise_run with the --brief need, and show_brief.
 *
 * Input layout: byte 0 picks the primitive (unless the first word of the
 * first line names one); the first line holds the command line's words
 * (layer 0); every further line is one exercise (layer 1, over a copy of
 * the first line's words), blank lines and '#' comments skipped, as
 * raycalc(1)'s BATCH MODE says.  Words are split at spaces and tabs.
 * stdout is /dev/null.
 */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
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
	out_init(0, 0);
	return 0;
}

static int
split(char *s, char **w)
{
	int k = 0, in = 0;

	for (; *s; s++) {
		if (*s == ' ' || *s == '\t' || *s == '\r') {
			*s = '\0';
			in = 0;
		} else if (!in && k < MAXW) {
			w[k++] = s;
			in = 1;
		}
	}
	return k;
}

/* One exercise line over base: 0 answered, -1 a bad line (message). */
static int
line(int prim, const struct input *base, char *s)
{
	struct exercise ex;
	struct opts op;
	struct input in = *base;
	char err[512], *w[MAXW];
	int i, nw;

	nw = split(s, w);
	if (nw == 0 || w[0][0] == '#')
		return 0;
	for (i = 0; i < nw; i++) {
		err[0] = '\0';
		if (parse_word(prim, w[i], &in, 1, err, sizeof err) != 0) {
			if (err[0] == '\0')
				abort();
			return -1;
		}
	}
	err[0] = '\0';
	if (exercise_build(prim, &in, &ex, err, sizeof err) != 0 ||
	    exercise_run(&ex, RC_METHOD_STABLE, RC_NEED_T | RC_NEED_POINT, err,
	    sizeof err) != 0) {
		if (err[0] == '\0')
			abort();
		return -1;
	}
	if (ex.prim != RC_PRIM_BARYCENTRIC && ex.res.hit &&
	    (ex.res.nearest < 0 || ex.res.nearest >= ex.res.nhits ||
	    isnan(ex.res.hits[ex.res.nearest].t)))
		abort();
	out_set_dim(ex.dim);
	/* a batch line without --exact: the doubles' answer */
	memset(&op, 0, sizeof op);
	(void)show_brief(&ex, &op, NULL, NULL);
	return 0;
}

int
LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	struct input base;
	char err[512], *s, *nl, *p, *w[MAXW];
	int prim, i, nw, first = 0;

	if (size < 1)
		return 0;
	prim = data[0] % RC_NPRIM;
	s = malloc(size);
	if (s == NULL)
		return 0;
	memcpy(s, data + 1, size - 1);
	s[size - 1] = '\0';

	/* The command line: the first line. */
	nl = strchr(s, '\n');
	if (nl)
		*nl = '\0';
	nw = split(s, w);
	if (nw > 0 && prim_lookup(w[0]) >= 0) {
		prim = prim_lookup(w[0]);
		first = 1;
	}
	memset(&base, 0, sizeof base);
	for (i = first; i < nw; i++)
		if (parse_word(prim, w[i], &base, 0, err, sizeof err) != 0)
			goto out;

	/* The exercise lines. */
	for (p = nl ? nl + 1 : NULL; p; p = nl) {
		nl = strchr(p, '\n');
		if (nl)
			*nl++ = '\0';
		(void)line(prim, &base, p);
	}
	(void)out_finish();
out:
	free(s);
	return 0;
}
