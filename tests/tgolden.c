/*
 * tgolden.c: run raycalc's golden CLI tests (the .t files of tests/cli).
 *
 * usage: tgolden BUILD_DIR FILE.t...
 *
 * BUILD_DIR, made absolute, is put in front of PATH so that a test's
 * command line calls "raycalc".  A file is a list of tests:
 *
 *	# comment
 *	test ID description
 *	$ shell command line	(/bin/sh -c, stdin from /dev/null)
 *	> expected stdout line	(all '>' lines, in order, are the whole stdout)
 *	~ substring of stdout
 *	! expected stderr line	(all '!' lines are the whole stderr)
 *	!~ substring of stderr
 *	? N			(expected exit status; ends the test)
 *
 * Without '>' and '~' lines stdout must be empty; without '!' and '!~'
 * lines stderr must be empty.  "> " (or ">") alone is an empty line.
 * Several '$' lines are joined with newlines into one script.
 *
 * Each test prints "ok ID description" or "FAIL ID description: what",
 * the protocol of tests/check.h, with indented "#  " detail lines after a
 * failure.  The exit status is 1 if any test failed (or a file could not
 * be read or parsed), else 0.  Lines have no length limit.
 */
#include <errno.h>
#include <limits.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <fcntl.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

/* A command that runs longer than this is killed and fails. */
#define TIMEOUT_SEC 30

/* A growable byte buffer. */
struct buf {
	char *s;
	size_t n, cap;
};

/* A growable list of lines. */
struct lines {
	char **v;
	size_t n, cap;
};

struct test {
	char *id, *desc;	/* desc may be "" */
	const char *file;
	long line;		/* line of the "test" line */
	struct buf cmd;
	struct lines out, outsub, err, errsub;
	int status;
};

static int nfailed, npassed;

static void *
xrealloc(void *p, size_t n)
{
	p = realloc(p, n ? n : 1);
	if (p == NULL) {
		perror("tgolden");
		exit(2);
	}
	return p;
}

static char *
xstrdup(const char *s)
{
	size_t n = strlen(s) + 1;

	return memcpy(xrealloc(NULL, n), s, n);
}

static void
buf_add(struct buf *b, const char *s, size_t n)
{
	if (b->n + n + 1 > b->cap) {
		b->cap = (b->n + n + 1) * 2;
		b->s = xrealloc(b->s, b->cap);
	}
	memcpy(b->s + b->n, s, n);
	b->n += n;
	b->s[b->n] = '\0';
}

static void
lines_add(struct lines *l, const char *s)
{
	if (l->n == l->cap) {
		l->cap = l->cap ? l->cap * 2 : 8;
		l->v = xrealloc(l->v, l->cap * sizeof *l->v);
	}
	l->v[l->n++] = xstrdup(s);
}

static void
lines_free(struct lines *l)
{
	size_t i;

	for (i = 0; i < l->n; i++)
		free(l->v[i]);
	free(l->v);
	l->v = NULL;
	l->n = l->cap = 0;
}

static void
test_free(struct test *t)
{
	free(t->id);
	free(t->desc);
	free(t->cmd.s);
	lines_free(&t->out);
	lines_free(&t->outsub);
	lines_free(&t->err);
	lines_free(&t->errsub);
	memset(t, 0, sizeof *t);
}

/* Read a whole file into b (which starts empty). */
static int
slurp(const char *path, struct buf *b)
{
	char tmp[8192];
	size_t n;
	FILE *f = fopen(path, "rb");

	if (f == NULL)
		return -1;
	buf_add(b, "", 0);
	while ((n = fread(tmp, 1, sizeof tmp, f)) > 0)
		buf_add(b, tmp, n);
	fclose(f);
	return 0;
}

/*
 * Print s quoted on one line: printable bytes as they are, the others
 * (newline, tab, bytes >= 0x80 are kept: UTF-8 is readable) as C escapes.
 */
static void
put_quoted(FILE *f, const char *s, size_t n)
{
	size_t i;

	fputc('"', f);
	for (i = 0; i < n; i++) {
		unsigned char c = (unsigned char)s[i];

		if (c == '\n')
			fputs("\\n", f);
		else if (c == '\t')
			fputs("\\t", f);
		else if (c == '"' || c == '\\')
			fprintf(f, "\\%c", c);
		else if (c < 0x20 || c == 0x7f)
			fprintf(f, "\\x%02x", c);
		else
			fputc(c, f);
	}
	fputc('"', f);
}

/*
 * Reasons for a failure are collected here and printed on the FAIL line,
 * separated by "; ".  Detail lines follow, each starting with "#  ".
 */
static struct buf why, detail;

static void
why_add(const char *s)
{
	if (why.n)
		buf_add(&why, "; ", 2);
	buf_add(&why, s, strlen(s));
}

static void
detail_add(const char *label, const char *s, size_t n)
{
	size_t i, start = 0;

	for (i = 0; i <= n; i++) {
		if (i == n || s[i] == '\n') {
			if (i == n && i == start && n > 0)
				break;
			buf_add(&detail, "#  ", 3);
			buf_add(&detail, label, strlen(label));
			buf_add(&detail, s + start, i - start);
			buf_add(&detail, "\n", 1);
			start = i + 1;
		}
	}
}

/* Append to why a quoted rendition of s. */
static void
why_quoted(const char *pre, const char *s, size_t n)
{
	char *mem = NULL;
	size_t len = 0;
	FILE *f = open_memstream(&mem, &len);

	if (f == NULL) {
		why_add(pre);
		return;
	}
	fputs(pre, f);
	put_quoted(f, s, n);
	fclose(f);
	why_add(mem);
	free(mem);
}

/* Length of the line starting at s[i] (up to '\n' or n). */
static size_t
line_len(const char *s, size_t i, size_t n)
{
	size_t e = i;

	while (e < n && s[e] != '\n')
		e++;
	return e - i;
}

/*
 * Compare the whole stream got (n bytes) with the expected lines; on a
 * difference describe the first differing line.
 */
static int
cmp_lines(const char *what, const struct lines *want, const char *got,
    size_t n)
{
	struct buf exp = {0};
	size_t i, line, a, b, la, lb;
	char *mem = NULL;
	size_t memlen = 0;
	FILE *f;
	int same;

	buf_add(&exp, "", 0);
	for (i = 0; i < want->n; i++) {
		buf_add(&exp, want->v[i], strlen(want->v[i]));
		buf_add(&exp, "\n", 1);
	}
	same = exp.n == n && memcmp(exp.s, got, n) == 0;
	if (same) {
		free(exp.s);
		return 1;
	}
	/* Find the first line that differs (content or final newline). */
	a = b = 0;
	line = 1;
	for (;;) {
		if (a >= exp.n || b >= n)
			break;
		la = line_len(exp.s, a, exp.n);
		lb = line_len(got, b, n);
		if (la != lb || memcmp(exp.s + a, got + b, la) != 0 ||
		    b + lb == n)	/* got lacks the final newline */
			break;
		a += la + 1;
		b += lb + 1;
		line++;
	}
	f = open_memstream(&mem, &memlen);
	if (f == NULL) {
		why_add(what);
		why_add("differs");
	} else {
		fprintf(f, "%s line %zu: expected ", what, line);
		if (a >= exp.n)
			fprintf(f, "end of output");
		else
			put_quoted(f, exp.s + a, line_len(exp.s, a, exp.n));
		fprintf(f, ", got ");
		if (b >= n)
			fprintf(f, "end of output");
		else {
			lb = line_len(got, b, n);
			put_quoted(f, got + b, lb);
			if (b + lb == n)
				fprintf(f, " (no final newline)");
		}
		fclose(f);
		why_add(mem);
		free(mem);
	}
	detail_add(what[3] == 'o' ? "expected stdout: " : "expected stderr: ",
	    exp.s, exp.n);
	detail_add(what[3] == 'o' ? "got stdout:      " : "got stderr:      ",
	    got, n);
	free(exp.s);
	return 0;
}

static int
cmp_subs(const char *what, const struct lines *subs, const char *got,
    size_t n)
{
	size_t i;
	int ok = 1;
	char msg[64];

	for (i = 0; i < subs->n; i++) {
		/* got is NUL-terminated by buf_add; embedded NULs end it. */
		if (strstr(got, subs->v[i]) == NULL) {
			snprintf(msg, sizeof msg, "%s lacks ", what);
			why_quoted(msg, subs->v[i], strlen(subs->v[i]));
			ok = 0;
		}
	}
	if (!ok)
		detail_add(what[3] == 'o' ? "got stdout: " : "got stderr: ",
		    got, n);
	return ok;
}

static int
run_cmd(const char *cmd, const char *outpath, const char *errpath,
    int *wstatus)
{
	pid_t pid, r;
	int fd;
	struct timespec ts = {0, 10 * 1000 * 1000};
	long waited = 0;

	fflush(stdout);
	pid = fork();
	if (pid < 0)
		return -1;
	if (pid == 0) {
		setpgid(0, 0);
		fd = open("/dev/null", O_RDONLY);
		if (fd < 0 || dup2(fd, 0) < 0)
			_exit(126);
		fd = open(outpath, O_WRONLY | O_CREAT | O_TRUNC, 0600);
		if (fd < 0 || dup2(fd, 1) < 0)
			_exit(126);
		fd = open(errpath, O_WRONLY | O_CREAT | O_TRUNC, 0600);
		if (fd < 0 || dup2(fd, 2) < 0)
			_exit(126);
		execl("/bin/sh", "sh", "-c", cmd, (char *)NULL);
		_exit(127);
	}
	setpgid(pid, pid);	/* either side may win the race */
	for (;;) {
		r = waitpid(pid, wstatus, WNOHANG);
		if (r == pid)
			return 0;
		if (r < 0 && errno != EINTR)
			return -1;
		if (waited >= TIMEOUT_SEC * 100L) {
			kill(-pid, SIGKILL);
			kill(pid, SIGKILL);
			while (waitpid(pid, wstatus, 0) < 0 && errno == EINTR)
				;
			return 1;
		}
		nanosleep(&ts, NULL);
		waited++;
	}
}

static const char *tmpout, *tmperr;

static void
run_test(struct test *t)
{
	struct buf out = {0}, err = {0};
	int ws = 0, r, ok = 1;
	char msg[128];

	why.n = detail.n = 0;
	if (why.s)
		why.s[0] = '\0';
	if (t->cmd.n == 0) {
		why_add("no '$' command line");
		ok = 0;
		goto report;
	}
	r = run_cmd(t->cmd.s, tmpout, tmperr, &ws);
	if (r < 0) {
		why_add("could not run /bin/sh");
		ok = 0;
		goto report;
	}
	if (slurp(tmpout, &out) < 0 || slurp(tmperr, &err) < 0) {
		why_add("could not read the captured output");
		ok = 0;
		goto report;
	}
	if (r == 1) {
		snprintf(msg, sizeof msg, "timed out after %d s", TIMEOUT_SEC);
		why_add(msg);
		ok = 0;
	} else if (WIFSIGNALED(ws)) {
		snprintf(msg, sizeof msg, "exit status: expected %d, got signal %d",
		    t->status, WTERMSIG(ws));
		why_add(msg);
		ok = 0;
	} else if (!WIFEXITED(ws) || WEXITSTATUS(ws) != t->status) {
		snprintf(msg, sizeof msg, "exit status: expected %d, got %d",
		    t->status, WIFEXITED(ws) ? WEXITSTATUS(ws) : -1);
		why_add(msg);
		ok = 0;
	}
	if (t->out.n || t->outsub.n) {
		if (t->out.n && !cmp_lines("stdout", &t->out, out.s, out.n))
			ok = 0;
		if (!cmp_subs("stdout", &t->outsub, out.s, out.n))
			ok = 0;
	} else if (out.n) {
		why_quoted("stdout: expected nothing, got ", out.s,
		    out.n > 200 ? 200 : out.n);
		detail_add("got stdout: ", out.s, out.n);
		ok = 0;
	}
	if (t->err.n || t->errsub.n) {
		if (t->err.n && !cmp_lines("stderr", &t->err, err.s, err.n))
			ok = 0;
		if (!cmp_subs("stderr", &t->errsub, err.s, err.n))
			ok = 0;
	} else if (err.n) {
		why_quoted("stderr: expected nothing, got ", err.s,
		    err.n > 200 ? 200 : err.n);
		detail_add("got stderr: ", err.s, err.n);
		ok = 0;
	}
report:
	if (ok) {
		printf("ok %s%s%s\n", t->id, *t->desc ? " " : "", t->desc);
		npassed++;
	} else {
		printf("FAIL %s%s%s: %s\n", t->id, *t->desc ? " " : "",
		    t->desc, why.s);
		{
			const char *c = t->cmd.s ? t->cmd.s : "";
			size_t k = strcspn(c, "\n");

			printf("#  %s:%ld: $ %.*s\n", t->file, t->line, (int)k, c);
			while (c[k] == '\n') {
				c += k + 1;
				k = strcspn(c, "\n");
				printf("#  $ %.*s\n", (int)k, c);
			}
		}
		if (detail.n)
			fputs(detail.s, stdout);
		nfailed++;
	}
	free(out.s);
	free(err.s);
}

/* A line that is not part of any test: report it as a failed check. */
static void
parse_error(const char *file, long line, const char *what)
{
	printf("FAIL %s:%ld %s\n", file, line, what);
	nfailed++;
}

static void
run_file(const char *file)
{
	FILE *f = fopen(file, "r");
	char *line = NULL, *p, *end;
	size_t cap = 0;
	ssize_t len;
	long lineno = 0, st;
	struct test t = {0};
	int intest = 0;

	if (f == NULL) {
		printf("FAIL %s cannot be read: %s\n", file, strerror(errno));
		nfailed++;
		return;
	}
	while ((len = getline(&line, &cap, f)) >= 0) {
		lineno++;
		if (len > 0 && line[len - 1] == '\n')
			line[--len] = '\0';
		if (len > 0 && line[len - 1] == '\r')
			line[--len] = '\0';
		if (line[0] == '#' || strspn(line, " \t") == (size_t)len)
			continue;
		if (strncmp(line, "test ", 5) == 0) {
			if (intest) {
				parse_error(file, t.line, "test without a '?' line");
				test_free(&t);
			}
			p = line + 5;
			p += strspn(p, " \t");
			end = p + strcspn(p, " \t");
			if (end == p) {
				parse_error(file, lineno, "test without an ID");
				intest = 0;
				continue;
			}
			t.id = xrealloc(NULL, (size_t)(end - p) + 1);
			memcpy(t.id, p, (size_t)(end - p));
			t.id[end - p] = '\0';
			end += strspn(end, " \t");
			t.desc = xstrdup(end);
			t.file = file;
			t.line = lineno;
			intest = 1;
			continue;
		}
		if (!intest) {
			parse_error(file, lineno, "line outside a test");
			continue;
		}
		/* The one-character prefix is followed by one space. */
		if (line[0] == '$') {
			p = line + 1 + (line[1] == ' ');
			if (t.cmd.n)
				buf_add(&t.cmd, "\n", 1);
			buf_add(&t.cmd, p, strlen(p));
		} else if (line[0] == '>') {
			lines_add(&t.out, line + 1 + (line[1] == ' '));
		} else if (line[0] == '~') {
			lines_add(&t.outsub, line + 1 + (line[1] == ' '));
		} else if (line[0] == '!' && line[1] == '~') {
			lines_add(&t.errsub, line + 2 + (line[2] == ' '));
		} else if (line[0] == '!') {
			lines_add(&t.err, line + 1 + (line[1] == ' '));
		} else if (line[0] == '?') {
			errno = 0;
			st = strtol(line + 1, &end, 10);
			end += strspn(end, " \t");
			if (errno || end == line + 1 || *end || st < 0 ||
			    st > 255) {
				parse_error(file, lineno, "bad '?' line");
				test_free(&t);
				intest = 0;
				continue;
			}
			t.status = (int)st;
			run_test(&t);
			test_free(&t);
			intest = 0;
		} else
			parse_error(file, lineno, "unknown line");
	}
	if (intest) {
		parse_error(file, t.line, "test without a '?' line");
		test_free(&t);
	}
	free(line);
	fclose(f);
}

int
main(int argc, char **argv)
{
	char abs[PATH_MAX];
	const char *oldpath, *tmpdir;
	struct buf path = {0}, to = {0}, te = {0};
	int i, fd;

	if (argc < 3) {
		fprintf(stderr, "usage: tgolden BUILD_DIR FILE.t...\n");
		return 2;
	}
	/* BUILD_DIR made absolute: cd there and ask (realpath needs XSI,
	   not just POSIX); cwd is restored. */
	fd = open(".", O_RDONLY);
	if (fd < 0 || chdir(argv[1]) != 0 || getcwd(abs, sizeof abs) == NULL ||
	    fchdir(fd) != 0) {
		fprintf(stderr, "tgolden: %s: %s\n", argv[1], strerror(errno));
		return 2;
	}
	close(fd);
	oldpath = getenv("PATH");
	buf_add(&path, abs, strlen(abs));
	if (oldpath && *oldpath) {
		buf_add(&path, ":", 1);
		buf_add(&path, oldpath, strlen(oldpath));
	}
	if (setenv("PATH", path.s, 1) != 0) {
		perror("tgolden: setenv");
		return 2;
	}
	tmpdir = getenv("TMPDIR");
	if (tmpdir == NULL || *tmpdir == '\0')
		tmpdir = "/tmp";
	buf_add(&to, tmpdir, strlen(tmpdir));
	buf_add(&to, "/tgolden.out.XXXXXX", 19);
	buf_add(&te, tmpdir, strlen(tmpdir));
	buf_add(&te, "/tgolden.err.XXXXXX", 19);
	if ((fd = mkstemp(to.s)) < 0) {
		perror("tgolden: mkstemp");
		return 2;
	}
	close(fd);
	if ((fd = mkstemp(te.s)) < 0) {
		perror("tgolden: mkstemp");
		unlink(to.s);
		return 2;
	}
	close(fd);
	tmpout = to.s;
	tmperr = te.s;
	signal(SIGPIPE, SIG_DFL);
	for (i = 2; i < argc; i++)
		run_file(argv[i]);
	unlink(to.s);
	unlink(te.s);
	free(to.s);
	free(te.s);
	free(path.s);	/* setenv copied it */
	fflush(stdout);
	return nfailed != 0;
}
