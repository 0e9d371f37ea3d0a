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
 * allocated per line.  A line longer than LINE_MAX_LEN bytes is an error
 * for that line (its bytes are skipped up to the next newline).
 */
#include <errno.h>
#include <stdio.h>
#include <string.h>
#include <unistd.h>

#include "cli.h"
#include "exact.h"
#include "num.h"
#include "out.h"

/* Longest accepted line, and the read buffer (which must hold one). */
#define LINE_MAX_LEN	(64 * 1024)
#define BUF_SIZE	(256 * 1024)

/* Most words on one line: every parameter twice is already an error. */
#define MAX_WORDS	64

struct reader {
	char buf[BUF_SIZE + 1];
	size_t start, end;	/* unread bytes are buf[start..end) */
	int eof, err;
};

/*
 * The next line, NUL-terminated in place without its newline, in *line
 * and its length in *len.  Returns 1 for a line, 0 at the end of input,
 * -1 for a line over LINE_MAX_LEN (already skipped).
 */
static int
next_line(struct reader *r, char **line, size_t *len)
{
	size_t scanned = 0;
	int toolong = 0;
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
			if (toolong || *len > LINE_MAX_LEN)
				return -1;
			return 1;
		}
		if (r->eof) {
			if (r->start == r->end)
				return toolong ? -1 : 0;
			/* a last line without a newline */
			r->buf[r->end] = '\0';
			*line = r->buf + r->start;
			*len = r->end - r->start;
			r->start = r->end;
			if (toolong || *len > LINE_MAX_LEN)
				return -1;
			return 1;
		}
		if (r->end - r->start > LINE_MAX_LEN) {
			/* drop the head of an over-long line, remember it */
			toolong = 1;
			r->start = r->end = 0;
			scanned = 0;
		} else {
			scanned = r->end - r->start;
			if (r->start > 0) {
				memmove(r->buf, r->buf + r->start, scanned);
				r->end = scanned;
				r->start = 0;
			}
		}
		do
			k = read(0, r->buf + r->end, BUF_SIZE - r->end);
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

static void
bad_line(long lineno, const char *msg, const struct opts *op)
{
	char num[24];

	cli_msg("line %ld: %s", lineno, msg);
	if (op->json) {
		out_raw(num, (size_t)snprintf(num, sizeof num,
		    "{\"line\":%ld,\"error\":", lineno));
		out_jstr(msg);
		out_raw("}\n", 2);
	} else
		out_raw("error\n", 6);
}

int
batch_main(int prim, const struct input *base, const struct opts *op)
{
	static struct reader rd;
	struct exercise ex;
	struct input in;
	char err[512], *w[MAX_WORDS], *line;
	unsigned need;
	size_t len;
	long lineno = 0;
	int i, n, st, bad = 0;

	/* --brief is the default: the answer only, as a script wants it. */
	need = op->json ? RC_NEED_EVERYTHING : RC_NEED_T | RC_NEED_POINT;
	while ((st = next_line(&rd, &line, &len)) != 0) {
		lineno++;
		if (st < 0) {
			snprintf(err, sizeof err, "line longer than %d bytes",
			    LINE_MAX_LEN);
			bad_line(lineno, err, op);
			bad = 1;
			continue;
		}
		if (memchr(line, '\0', len)) {
			bad_line(lineno, "a NUL byte in the line", op);
			bad = 1;
			continue;
		}
		n = split_words(line, w, MAX_WORDS);
		if (n == 0)
			continue;
		if (n < 0) {
			snprintf(err, sizeof err, "more than %d words",
			    MAX_WORDS);
			bad_line(lineno, err, op);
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
		    (op->exact == 1 && exact_required(&ex, err, sizeof err))) {
			bad_line(lineno, err, op);
			bad = 1;
			continue;
		}
		out_set_dim(ex.dim);
		if (op->json)
			show_json(&ex, op);
		else if (!prims[prim].brief(&ex, op->digits))
			out_raw("miss\n", 5);
	}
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
