/*
 * fuzz_batch.c: libFuzzer target for batch mode's own code, cli/batch.c:
 * the read(2) line reader (reader_next: buffer refills, over-long lines,
 * a last line without a newline), split_words, out_jstr and the
 * rows' brief hooks, with each line run through parse_word, exercise_build and
 * exercise_run as batch_main does.
 *
 * batch_main cannot run twice in one process (it exits on a write
 * error and reads fd 0 to its end), so this file includes batch.c and
 * drives the reader itself, with a small line limit (RAYCALC_MAX_LINE
 * is not read) so that over-long lines are reached often.  Input layout: byte 0 picks the primitive, byte 1
 * --json (bit 0), the exact answers (bits 1-2: automatic or --no-exact,
 * not --exact, which exits; FUZZ_NO_EXACT in the environment forces --no-exact) and
 * --digits (bits 4-7); the rest is standard input,
 * given to the reader as a file on fd 0.  stdout is /dev/null.
 */
#include <stdint.h>
#include <stdlib.h>

#include "batch.c"

int LLVMFuzzerInitialize(int *argc, char ***argv);
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

static int infd = -1;

int
LLVMFuzzerInitialize(int *argc, char ***argv)
{
	char path[] = "/tmp/raycalc-fuzz-batch.XXXXXX";

	(void)argc;
	(void)argv;
	if (freopen("/dev/null", "w", stdout) == NULL)
		abort();
	out_init(0, 0);
	if ((infd = mkstemp(path)) < 0)
		abort();
	unlink(path);
	return 0;
}

int
LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	struct line_reader rd;
	struct exercise ex;
	struct input in;
	struct opts op;
	char err[512], *w[MAX_WORDS], *line;
	size_t len;
	int prim, n, i, st;

	if (size < 2)
		return 0;
	prim = data[0] % RC_NPRIM;
	memset(&op, 0, sizeof op);
	op.json = data[1] & 1;
	/* Not --exact: its refusal of a fallback is die(), an exit. */
	op.exact = (data[1] >> 1 & 3) == 2 ? 0 : -1;
	if (getenv("FUZZ_NO_EXACT"))
		op.exact = 0;
	op.digits = (data[1] >> 4) > 0 && (data[1] >> 4) <= 17 ? data[1] >> 4 : 0;
	if (ftruncate(infd, 0) != 0 || pwrite(infd, data + 2, size - 2, 0) !=
	    (ssize_t)(size - 2) || lseek(infd, 0, SEEK_SET) != 0 ||
	    dup2(infd, 0) != 0)
		abort();
	if (reader_open(&rd, 0, 4096) != 0)
		abort();
	out_init(0, op.digits);
	while ((st = reader_next(&rd, &line, &len)) != 0) {
		if (st < 0)
			continue;
		if (strlen(line) > len || len > rd.max)
			abort();	/* the NUL is at or before len */
		n = split_words(line, w, MAX_WORDS);
		if (n <= 0)
			continue;
		memset(&in, 0, sizeof in);
		for (i = 0; i < n; i++)
			if (parse_word(prim, w[i], &in, 1, err, sizeof err) != 0)
				break;
		if (i < n || exercise_build(prim, &in, &ex, err, sizeof err) ||
		    exercise_run(&ex, RC_METHOD_STABLE, op.json ?
		    RC_NEED_EVERYTHING : RC_NEED_T | RC_NEED_POINT, err,
		    sizeof err)) {
			out_jstr(err);
			continue;
		}
		out_set_dim(ex.dim);
		if (op.json) {
			static struct exact xs;
			struct exact *X;

			(void)exact_once(&ex, op.exact, &xs, &X, err,
			    sizeof err);
			show_json(&ex, &op, X);
		}
		else if (!prims[prim]->brief(&ex, op.digits))
			out_raw("miss\n", 5);
	}
	reader_close(&rd);
	(void)out_finish();
	return 0;
}
