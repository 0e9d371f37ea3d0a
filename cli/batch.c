/*
 * batch.c: --batch, one exercise per stdin line (raycalc(1), BATCH MODE).
 *
 * Each line's NAME=VALUE words are read into a copy of the command
 * line's input at layer 1, so a line may override a command-line word
 * but may not repeat one of its own.  Blank lines and comments ('#' to
 * the end of the line, at the start or after a word) are skipped.  Every
 * other line gives exactly one output line: the --brief answer, "miss",
 * or "error" (its message on stderr as "raycalc: line N: ..."); with
 * --json one object per line (JSON Lines), an error line being
 * {"line":N,"error":"..."}.  A bad line does not stop the run; the exit
 * status is 2 if any line was bad, else 0.
 *
 * The loop is meant for millions of lines: stdin is read with read(2)
 * into one fixed buffer, lines are split in place, and nothing is
 * allocated per line.  A line longer than the limit (line_max():
 * RAYCALC_MAX_LINE, default 65536 bytes) is an error for that line,
 * reported as soon as the limit is passed; its other bytes are skipped
 * up to the next newline.  The reader (reader_next) is scenes' too.
 */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "cli.h"
#include "exact.h"
#include "jw.h"
#include "num.h"
#include "out.h"

/* The read size (a line may be longer: the buffer grows to hold it). */
#define BUF_SIZE	(256 * 1024)

long
env_limit(const char *name, long dflt, long lo, long hi)
{
	const char *s = getenv(name);
	char *end;
	long v;

	if (s == NULL || *s == '\0')
		return dflt;
	errno = 0;
	v = strtol(s, &end, 10);
	if (errno || *end != '\0' || v < lo || v > hi)
		cli_die("%s=%.80s: expected an integer from %ld to %ld", name, s,
		    lo, hi);
	return v;
}

size_t
line_max(void)
{
	return (size_t)env_limit("RAYCALC_MAX_LINE", LINE_MAX_DEFAULT, 16,
	    1L << 30);
}

/*
 * The buffer holds the longest line and its NUL, or one read's worth,
 * whichever is larger, so that a line is always whole in it.
 */
int
reader_open(struct line_reader *r, int fd, size_t max)
{
	memset(r, 0, sizeof *r);
	r->fd = fd;
	r->max = max;
	r->size = (max > BUF_SIZE ? max : BUF_SIZE) + 1;
	r->buf = malloc(r->size + 1);
	return r->buf ? 0 : -1;
}

void
reader_close(struct line_reader *r)
{
	free(r->buf);
	r->buf = NULL;
}

/*
 * An over-long line is reported as soon as it passes the limit, not at
 * its newline: a stream without newlines (/dev/zero) gets its error at
 * once, and the rest of the line is then read and dropped in fixed
 * memory.
 */
int
reader_next(struct line_reader *r, char **line, size_t *len)
{
	size_t scanned = 0;
	char *nl;
	ssize_t k;

	for (;;) {
		nl = memchr(r->buf + r->start + scanned, '\n',
		    r->end - r->start - scanned);
		if (nl != NULL) {
			*nl = '\0';
			*line = r->buf + r->start;
			*len = (size_t)(nl - *line);
			r->start = (size_t)(nl - r->buf) + 1;
			scanned = 0;
			if (r->skipping) {
				/* the end of a line already reported */
				r->skipping = 0;
				continue;
			}
			return *len > r->max ? -1 : 1;
		}
		if (r->skipping) {
			r->start = r->end = 0;
			scanned = 0;
		} else if (r->end - r->start > r->max) {
			r->skipping = 1;
			r->start = r->end = 0;
			return -1;
		}
		if (r->eof) {
			if (r->start == r->end)
				return 0;
			/* a last line without a newline */
			r->buf[r->end] = '\0';
			*line = r->buf + r->start;
			*len = r->end - r->start;
			r->start = r->end;
			return 1;
		}
		scanned = r->end - r->start;
		if (r->start > 0) {
			memmove(r->buf, r->buf + r->start, scanned);
			r->end = scanned;
			r->start = 0;
		}
		do
			k = read(r->fd, r->buf + r->end, r->size - r->end);
		while (k < 0 && errno == EINTR);
		if (k < 0) {
			r->err = errno;
			r->eof = 1;
		} else if (k == 0)
			r->eof = 1;
		else
			r->end += (size_t)k;
	}
}

void
batch_error(long lineno, const char *name, const char *msg, int json)
{
	struct jw j;

	cli_msg("line %ld: %s", lineno, msg);
	if (json) {
		jw_init(&j, 0);
		jw_open(&j, NULL, '{');
		if (name)
			jw_str(&j, "ray", name);
		jw_int(&j, "line", lineno);
		jw_str(&j, "error", msg);
		jw_close(&j);
		out_c('\n');
	} else {
		if (name) {
			out_s(name);
			out_c(' ');
		}
		out_raw("error\n", 6);
	}
	out_line_done();
}

int
batch_next(struct line_reader *r, long *lineno, char **w, int *n,
    char *err, size_t errsz)
{
	char *line;
	size_t len;
	int st;

	while ((st = reader_next(r, &line, &len)) != 0) {
		++*lineno;
		*n = -1;
		if (st < 0)
			snprintf(err, errsz, "line longer than %zu bytes "
			    "(RAYCALC_MAX_LINE sets the limit)", r->max);
		else if (memchr(line, '\0', len))
			snprintf(err, errsz, "a NUL byte (not a text file?)");
		else if ((*n = split_words(line, w, MAX_WORDS)) < 0)
			snprintf(err, errsz, "more than %d words", MAX_WORDS);
		else if (*n == 0)
			continue;
		return 1;
	}
	return 0;
}

int
batch_main(int prim, const struct input *base, const struct opts *op)
{
	static struct exact xstore;	/* large: not on the stack; reused */
	struct line_reader rd;
	struct exercise ex;
	struct exact *X;
	struct input in;
	char err[512], *w[MAX_WORDS];
	unsigned need;
	long lineno = 0;
	int i, n, bad = 0;

	/* --brief is the default: the answer only, as a script wants it. */
	need = op->json || op->exact == 1 ? RC_NEED_EVERYTHING :
	    RC_NEED_T | RC_NEED_POINT;
	out_set_unbuffered(op->unbuffered);
	if (reader_open(&rd, 0, line_max()) != 0)
		cli_die("out of memory for the line buffer of standard input");
	while (batch_next(&rd, &lineno, w, &n, err, sizeof err)) {
		if (n < 0) {
			batch_error(lineno, NULL, err, op->json);
			bad = 1;
			continue;
		}
		in = *base;
		for (i = 0; i < n; i++)
			if (parse_arg(prim, w + i, n - i, &in, 1, err,
			    sizeof err) != 0)
				break;
		if (i < n || exercise_build(prim, &in, &ex, err, sizeof err) ||
		    exercise_run(&ex, op->method, need, err, sizeof err) ||
		    exact_once(&ex, op->exact == 1 || op->json ? op->exact : 0,
		    &xstore, &X, err, sizeof err)) {
			batch_error(lineno, NULL, err, op->json);
			bad = 1;
			continue;
		}
		out_set_dim(ex.dim);
		if (op->json)
			show_json(&ex, op, X);
		else if (op->exact == 1 ? !show_brief(&ex, op, X, NULL) :
		    !prims[prim]->brief(&ex, op->digits))
			/* the doubles' answer, for speed, unless --exact asks
			   for the exercise as typed */
			out_raw("miss\n", 5);
		out_line_done();
	}
	reader_close(&rd);
	if (rd.err) {
		fprintf(stderr, "raycalc: standard input: %s\n",
		    strerror(rd.err));
		bad = 1;
	}
	if (out_finish() != 0) {
		fprintf(stderr, "raycalc: write error: %s\n", strerror(errno));
		return 2;
	}
	return bad ? 2 : 0;
}
