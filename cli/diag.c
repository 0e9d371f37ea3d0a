/*
 * diag.c: the messages of the command line (raycalc(1), DIAGNOSTICS),
 * made to teach: what was seen, and the form that is accepted.
 *
 * Everything a message echoes came from the user or from a file, so it
 * reaches the terminal through one writer, msg_put(), which shows
 * control bytes and invalid UTF-8 escaped ("\x1b"): an untrusted scene
 * file or batch line cannot move the cursor or retitle the terminal.
 */
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "num.h"
#include "out.h"

/* ------------------------------------------------------------------ */
/* Escaped messages */

/* One byte as "\xHH". */
static void
put_hex(unsigned char c, FILE *f)
{
	static const char hex[] = "0123456789abcdef";

	fputc('\\', f);
	fputc('x', f);
	fputc(hex[c >> 4], f);
	fputc(hex[c & 15], f);
}

/*
 * s to f with every byte that a terminal could act on escaped: C0
 * controls (ESC, CR, LF...), DEL, the C1 controls U+0080..U+009F (their
 * two UTF-8 bytes), and every byte that is not part of valid UTF-8.
 * Valid UTF-8 text (the "−" and "Δ" of messages, a name in Greek) stays.
 */
static void
msg_put(const char *s, FILE *f)
{
	size_t k;

	while (*s) {
		if ((k = ctl_seq(s)) > 0 || (k = utf8_seq(s)) == 0) {
			/* a control (all its bytes), or one stray byte */
			for (k = k ? k : 1; k > 0; k--)
				put_hex((unsigned char)*s++, f);
			continue;
		}
		fwrite(s, 1, k, f);
		s += k;
	}
}

static void
vmsg(const char *fmt, va_list ap)
{
	char buf[2048];

	vsnprintf(buf, sizeof buf, fmt, ap);
	fputs("raycalc: ", stderr);
	msg_put(buf, stderr);
	fputc('\n', stderr);
}

void
cli_msg(const char *fmt, ...)
{
	va_list ap;

	va_start(ap, fmt);
	vmsg(fmt, ap);
	va_end(ap);
}

void
cli_die(const char *fmt, ...)
{
	va_list ap;

	va_start(ap, fmt);
	vmsg(fmt, ap);
	va_end(ap);
	exit(2);
}

/* ------------------------------------------------------------------ */
/* The nearest name */

#define NAME_MAX_LEN 32

static int
lower(int c)
{
	return c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c;
}

/*
 * The optimal-string-alignment distance between a[0..na-1] and b,
 * ignoring case: insertions, deletions, substitutions and swaps of two
 * neighbours ("spehre") cost 1.  NAME_MAX_LEN + 1 for longer words.
 */
static int
name_dist(const char *a, size_t na, const char *b)
{
	int d[NAME_MAX_LEN + 1][NAME_MAX_LEN + 1];
	size_t nb = strlen(b), i, j;

	if (na > NAME_MAX_LEN || nb > NAME_MAX_LEN)
		return NAME_MAX_LEN + 1;
	for (i = 0; i <= na; i++)
		d[i][0] = (int)i;
	for (j = 0; j <= nb; j++)
		d[0][j] = (int)j;
	for (i = 1; i <= na; i++)
		for (j = 1; j <= nb; j++) {
			int sub = lower(a[i - 1]) != lower(b[j - 1]);
			int v = d[i - 1][j - 1] + sub;

			if (d[i - 1][j] + 1 < v)
				v = d[i - 1][j] + 1;
			if (d[i][j - 1] + 1 < v)
				v = d[i][j - 1] + 1;
			if (i > 1 && j > 1 && lower(a[i - 1]) == lower(b[j - 2]) &&
			    lower(a[i - 2]) == lower(b[j - 1]) &&
			    d[i - 2][j - 2] + 1 < v)
				v = d[i - 2][j - 2] + 1;
			d[i][j] = v;
		}
	return d[na][nb];
}

int
nearest_name(const char *w, size_t len, const char *const *names, int n)
{
	int i, best = -1, bestd = NAME_MAX_LEN + 1;

	for (i = 0; i < n; i++) {
		size_t nl;
		int dist;

		if (names[i] == NULL)
			continue;
		nl = strlen(names[i]);
		dist = name_dist(w, len, names[i]);
		/* close enough to be a slip, not another word: at most 2
		   edits, and fewer than half the longer word ("x" is not
		   "r") */
		if (dist <= 2 && 2 * (size_t)dist < (len > nl ? len : nl) &&
		    dist < bestd) {
			best = i;
			bestd = dist;
		}
	}
	return best;
}

/* ------------------------------------------------------------------ */
/* Options */

enum { OM_MAIN = 1, OM_SCENE = 2 };

static const struct {
	const char *name;	/* with "=X" when it takes a value */
	int modes;
} options[] = {
	{ "--json", OM_MAIN | OM_SCENE }, { "--brief", OM_MAIN | OM_SCENE },
	{ "--ascii", OM_MAIN | OM_SCENE }, { "--errors", OM_MAIN | OM_SCENE },
	{ "--exact", OM_MAIN | OM_SCENE }, { "--no-exact", OM_MAIN | OM_SCENE },
	{ "--method=M", OM_MAIN | OM_SCENE },
	{ "--digits=N", OM_MAIN | OM_SCENE }, { "--batch", OM_MAIN },
	{ "--any", OM_SCENE }, { "--all", OM_SCENE },
	{ "--svg=FILE", OM_MAIN }, { "--latex", OM_MAIN },
	{ "--standalone", OM_MAIN },
	{ "--help", OM_MAIN | OM_SCENE }, { "--version", OM_MAIN | OM_SCENE },
};
#define NOPTIONS (int)(sizeof options / sizeof options[0])

void
unknown_option(const char *a, int scene)
{
	char keys[NOPTIONS][NAME_MAX_LEN + 1];
	const char *names[NOPTIONS], *eq = strchr(a, '='), *ke;
	int i, k, mode = scene ? OM_SCENE : OM_MAIN;

	if (!scene && (strcmp(a, "--any") == 0 || strcmp(a, "--all") == 0))
		cli_die("%s: a query for scenes only (raycalc %s scene FILE "
		    "o=... d=...)", a, a);
	if (!scene && strcmp(a, "--explain") == 0)
		cli_die("--explain: the report of a scene query (raycalc "
		    "--explain scene FILE o=... d=...)");
	if (scene && strncmp(a, "--svg", 5) == 0)
		cli_die("%.80s: a picture is of one exercise, not in scene "
		    "mode (draw the primitive alone: raycalc --svg=FILE "
		    "PRIMITIVE ...)", a);
	if (scene && (strcmp(a, "--latex") == 0 ||
	    strcmp(a, "--standalone") == 0))
		cli_die("%s: a write-up is of one exercise, not in scene mode "
		    "(raycalc --latex PRIMITIVE ...)", a);
	/* the names compared without their "=X", as the word without its
	   "=value" */
	for (i = 0; i < NOPTIONS; i++) {
		snprintf(keys[i], sizeof keys[i], "%s", options[i].name);
		keys[i][strcspn(keys[i], "=")] = '\0';
		names[i] = options[i].modes & mode ? keys[i] : NULL;
	}
	k = nearest_name(a, eq ? (size_t)(eq - a) : strlen(a), names,
	    NOPTIONS);
	if (k < 0)
		cli_die("%.80s: unknown option (try 'raycalc --help')", a);
	ke = strchr(options[k].name, '=');
	if (ke && eq)	/* --metod=mt: did you mean --method=mt? */
		cli_die("%.80s: unknown option: did you mean %s%.80s?", a,
		    keys[k], eq);
	cli_die("%.80s: unknown option: did you mean %s?", a, options[k].name);
}

/* ------------------------------------------------------------------ */
/* Vectors */

/*
 * The value v with its blanks taken out, and a comma put where blanks
 * alone separated two numbers ("(0 0 -5)" is "(0,0,-5)"), into fix[n];
 * 1 when v had a comma of its own.
 */
static int
unspace(const char *v, char *fix, size_t n)
{
	size_t k = 0;
	int comma = 0;

	while (*v && k + 2 < n) {
		if (*v == ' ' || *v == '\t') {
			char p = k ? fix[k - 1] : '(';

			while (*v == ' ' || *v == '\t')
				v++;
			if (p != ',' && p != '(' && *v != ',' && *v != ')' &&
			    *v != '\0')
				fix[k++] = ',';
			continue;
		}
		comma |= *v == ',';
		fix[k++] = *v++;
	}
	fix[k] = '\0';
	return comma;
}

/* The first empty component of v (1-based), 0 when there is none. */
static int
empty_component(const char *v)
{
	size_t len = strlen(v);
	const char *end = v + len;
	int i = 1;

	if (len >= 2 && v[0] == '(' && v[len - 1] == ')') {
		v++;
		end--;
	}
	for (;; v++, i++) {
		const char *c = memchr(v, ',', (size_t)(end - v));

		if ((c ? c : end) == v)
			return i;
		if (c == NULL)
			return 0;
		v = c;
	}
}

int
vec_teach(const char *word, char *err, size_t n)
{
	static const char open[] = "[{<", close[] = "]}>";
	const char *eq = strchr(word, '='), *v, *o;
	char fix[256];
	double x[3];
	size_t len;
	int dim, name, k;

	if (eq == NULL)
		return 0;
	name = (int)(eq - word);
	v = eq + 1;
	len = strlen(v);
	if (len + 2 > sizeof fix || name > 80)
		return 0;
	if (strpbrk(v, " \t")) {
		int comma = unspace(v, fix, sizeof fix);

		if (vec_parse(fix, x, &dim) == NUM_OK)
			return cli_fail(err, n, comma ?
			    "%.*s: a vector is written without spaces: %.*s=%s" :
			    "%.*s: a vector's numbers are separated by commas, "
			    "not spaces: %.*s=%s", WCUT(word), name, word, fix);
	}
	if (len >= 2 && (o = strchr(open, v[0])) != NULL && *o &&
	    v[len - 1] == close[o - open]) {
		memcpy(fix, v + 1, len - 2);
		fix[len - 2] = '\0';
		if (vec_parse(fix, x, &dim) == NUM_OK)
			return cli_fail(err, n, "%.*s: a vector is written "
			    "without brackets: %.*s=%s (or in parentheses)",
			    WCUT(word), name, word, fix);
	}
	if ((k = empty_component(v)) > 0)
		return cli_fail(err, n, "%.*s: component %d is empty (a vector "
		    "is 2 or 3 numbers: %.*s=X,Y,Z or %.*s=X,Y)", WCUT(word), k,
		    name, word, name, word);
	return 0;
}
