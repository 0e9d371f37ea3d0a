/*
 * raycalc: a calculator for ray-intersection exercises.
 *
 * main.c reads the command line, checks every input, runs the library
 * kernel and hands the result to one printer.  Nothing reaches stdout
 * until the whole input is known to be valid: a bad input gives one line
 * on stderr, "raycalc: NAME=VALUE: problem", and exit status 2.
 */
#include <errno.h>
#include <langinfo.h>
#include <locale.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "cli.h"
#include "num.h"
#include "out.h"

#ifndef RC_VERSION_STRING
#define RC_VERSION_STRING RC_VERSION
#endif

static const char usage_text[] =
    "usage: raycalc [OPTION]... PRIMITIVE NAME=VALUE...\n"
    "       raycalc --help | --version\n";

static const char help_text[] =
    "Intersect a ray r(t) = o + t*d with a primitive and show each step of\n"
    "the derivation.  PRIMITIVE and its parameters (alias):\n"
    "  sphere       o (origin), d (direction), c (center, default 0),\n"
    "               r (radius, default 1); 2D vectors give a circle\n"
    "  plane        o, d, n (normal) and D (dist: p.n = D) or p (point)\n"
    "  triangle     o, d, A (vertexA), B (vertexB), C (vertexC); 3D only\n"
    "  box          o, d, min, max; 2D vectors give a rectangle\n"
    "  cylinder     o, d, r (radius, default 1), c (center: a point on the\n"
    "               axis, default 0), axis (default 0,0,1), h (height: finite\n"
    "               and capped from c along axis); 3D only\n"
    "  barycentric  A, B, C, p (point): the lambdas of p in ABC\n"
    "A vector is 2 or 3 numbers: 0,0,-5 or (0,0,-5); a number may be a\n"
    "fraction p/q.\n"
    "\n"
    "Options:\n"
    "  --json         one JSON object instead of the derivation\n"
    "  -q, --brief    only the answer: t x y z of the nearest hit\n"
    "                 (barycentric: l1 l2 l3); nothing on a miss\n"
    "  --method=M     stable (default), textbook; sphere also qroots and\n"
    "                 haines, cylinder qroots, triangle mt, box inverse\n"
    "  --errors       show the error bound of each t\n"
    "  --digits=N     print N significant digits (1-17)\n"
    "  --ascii        ASCII symbols only (default in a non-UTF-8 locale)\n"
    "  --help         show this help and exit\n"
    "  --version      show the version and exit\n"
    "\n"
    "Exit status: 0 hit (or inside), 1 miss (or outside), 2 bad input.\n"
    "See raycalc(1) for the formulas.\n";

const char *const prim_names[P_NPRIM] = {
	"sphere", "plane", "triangle", "box", "cylinder", "barycentric"
};

enum kind { K_VEC, K_NUM };

struct pdef {
	const char *name, *alias;
	int kind;
};

/* Parameter tables; index order is what main() reads below. */
static const struct pdef params_sphere[] = {
	{ "o", "origin", K_VEC }, { "d", "direction", K_VEC },
	{ "c", "center", K_VEC }, { "r", "radius", K_NUM }, { NULL, NULL, 0 }
};
static const struct pdef params_plane[] = {
	{ "o", "origin", K_VEC }, { "d", "direction", K_VEC },
	{ "n", "normal", K_VEC }, { "D", "dist", K_NUM },
	{ "p", "point", K_VEC }, { NULL, NULL, 0 }
};
static const struct pdef params_triangle[] = {
	{ "o", "origin", K_VEC }, { "d", "direction", K_VEC },
	{ "A", "vertexA", K_VEC }, { "B", "vertexB", K_VEC },
	{ "C", "vertexC", K_VEC }, { NULL, NULL, 0 }
};
static const struct pdef params_box[] = {
	{ "o", "origin", K_VEC }, { "d", "direction", K_VEC },
	{ "min", NULL, K_VEC }, { "max", NULL, K_VEC }, { NULL, NULL, 0 }
};
static const struct pdef params_cylinder[] = {
	{ "o", "origin", K_VEC }, { "d", "direction", K_VEC },
	{ "r", "radius", K_NUM }, { "c", "center", K_VEC },
	{ "axis", NULL, K_VEC }, { "h", "height", K_NUM }, { NULL, NULL, 0 }
};
static const struct pdef params_bary[] = {
	{ "A", "vertexA", K_VEC }, { "B", "vertexB", K_VEC },
	{ "C", "vertexC", K_VEC }, { "p", "point", K_VEC }, { NULL, NULL, 0 }
};
static const struct pdef *const params[P_NPRIM] = {
	params_sphere, params_plane, params_triangle, params_box,
	params_cylinder, params_bary
};

/* Methods each primitive accepts, default first. */
static const int methods[P_NPRIM][5] = {
	{ RC_METHOD_STABLE, RC_METHOD_TEXTBOOK, RC_METHOD_QROOTS,
	    RC_METHOD_HAINES, -1 },
	{ RC_METHOD_STABLE, RC_METHOD_TEXTBOOK, -1 },
	{ RC_METHOD_STABLE, RC_METHOD_TEXTBOOK, RC_METHOD_MT, -1 },
	{ RC_METHOD_STABLE, RC_METHOD_TEXTBOOK, RC_METHOD_INVERSE, -1 },
	{ RC_METHOD_STABLE, RC_METHOD_TEXTBOOK, RC_METHOD_QROOTS, -1 },
	{ RC_METHOD_STABLE, -1 },
};

#define MAXP 6

struct pval {
	const char *word;	/* NAME=VALUE as typed, NULL if not given */
	double v[3];
	int dim;
};

/* The one error path: a line on stderr and exit status 2. */
static void
die(const char *fmt, ...)
{
	va_list ap;

	fputs("raycalc: ", stderr);
	va_start(ap, fmt);
	vfprintf(stderr, fmt, ap);
	va_end(ap);
	fputc('\n', stderr);
	exit(2);
}

static int
find_param(const struct pdef *pd, const char *name, size_t len)
{
	int i;

	for (i = 0; pd[i].name; i++)
		if ((strlen(pd[i].name) == len &&
		    strncmp(pd[i].name, name, len) == 0) ||
		    (pd[i].alias && strlen(pd[i].alias) == len &&
		    strncmp(pd[i].alias, name, len) == 0))
			return i;
	return -1;
}

static void
list_params(char *buf, size_t n, const struct pdef *pd)
{
	size_t k = 0;
	int i;

	buf[0] = '\0';
	for (i = 0; pd[i].name && k < n; i++)
		k += (size_t)snprintf(buf + k, n - k, "%s%s", i ? ", " : "",
		    pd[i].name);
}

static void
list_methods(char *buf, size_t n, int prim)
{
	size_t k = 0;
	int i;

	buf[0] = '\0';
	for (i = 0; methods[prim][i] >= 0 && k < n; i++)
		k += (size_t)snprintf(buf + k, n - k, "%s%s", i ? ", " : "",
		    rc_method_name(methods[prim][i]));
}

static int
method_ok(int prim, int m)
{
	int i;

	for (i = 0; methods[prim][i] >= 0; i++)
		if (methods[prim][i] == m)
			return 1;
	return 0;
}

static int
is_zero(const double *v)
{
	return v[0] == 0 && v[1] == 0 && v[2] == 0;
}

/* The word's name part, for messages such as "o given twice". */
static const char *
pname(const struct pdef *pd, int i)
{
	return pd[i].name;
}

/* Does the value spell inf or nan somewhere?  (They are refused by the
   parser as syntax; the message should say why.) */
static int
nonfinite_word(const char *s)
{
	const char *p;

	for (p = s; *p; p++)
		if (strncasecmp(p, "inf", 3) == 0 || strncasecmp(p, "nan", 3) == 0)
			return 1;
	return 0;
}

static int
parse_digits(const char *s)
{
	char *end;
	long v;

	errno = 0;
	v = strtol(s, &end, 10);
	if (errno || *s == '\0' || *end != '\0' || v < 1 || v > 17)
		return -1;
	return (int)v;
}

static int
locale_is_utf8(void)
{
	const char *cs;

	if (setlocale(LC_CTYPE, "") == NULL)
		return 0;
	cs = nl_langinfo(CODESET);
	return cs && (strcmp(cs, "UTF-8") == 0 || strcmp(cs, "utf8") == 0);
}

int
exercise_hit(const struct exercise *ex)
{
	if (ex->prim == P_BARYCENTRIC)
		return ex->bres.inside;
	return ex->res.hit;
}

const char *
prim_title(const struct exercise *ex)
{
	static const char *const t2[P_NPRIM] = {
		"circle", "line", "triangle", "rectangle", "cylinder",
		"barycentric"
	};

	return ex->dim == 2 ? t2[ex->prim] : prim_names[ex->prim];
}

/* What the chosen output needs from the kernel, and no more. */
static unsigned
need_for(const struct opts *op)
{
	if (op->brief)
		return RC_NEED_T | RC_NEED_POINT;
	return RC_NEED_EVERYTHING;
}

int
main(int argc, char **argv)
{
	struct opts op;
	struct exercise ex;
	struct pval pv[MAXP];
	const struct pdef *pd;
	const char *prim_word = NULL, *method_word = NULL, *dim_word = NULL;
	char list[256];
	int i, k, st, ascii_opt = 0, nopt_end = 0, ndim = 0;

	memset(&op, 0, sizeof op);
	memset(&ex, 0, sizeof ex);
	memset(pv, 0, sizeof pv);
	ex.prim = -1;

	/* Options anywhere; the first other word is the primitive. */
	for (i = 1; i < argc; i++) {
		const char *a = argv[i];

		if (!nopt_end && a[0] == '-' && strchr(a, '=') == NULL) {
			if (strcmp(a, "--") == 0)
				nopt_end = 1;
			else if (strcmp(a, "--json") == 0)
				op.json = 1;
			else if (strcmp(a, "--brief") == 0 || strcmp(a, "-q") == 0)
				op.brief = 1;
			else if (strcmp(a, "--ascii") == 0)
				ascii_opt = 1;
			else if (strcmp(a, "--errors") == 0)
				op.errors = 1;
			else if (strcmp(a, "--help") == 0 || strcmp(a, "-h") == 0) {
				fputs(usage_text, stdout);
				fputs("\n", stdout);
				fputs(help_text, stdout);
				return out_finish() ? 2 : 0;
			} else if (strcmp(a, "--version") == 0) {
				puts("raycalc " RC_VERSION_STRING);
				return out_finish() ? 2 : 0;
			} else
				die("%s: unknown option (try 'raycalc --help')", a);
			continue;
		}
		if (!nopt_end && strncmp(a, "--method=", 9) == 0) {
			method_word = a;
			continue;
		}
		if (!nopt_end && strncmp(a, "--digits=", 9) == 0) {
			if ((op.digits = parse_digits(a + 9)) < 0)
				die("%s: expected an integer from 1 to 17", a);
			continue;
		}
		if (!nopt_end && a[0] == '-' && a[1] == '-')
			die("%s: unknown option (try 'raycalc --help')", a);
		if (prim_word == NULL) {
			prim_word = a;
			for (k = 0; k < P_NPRIM; k++)
				if (strcmp(a, prim_names[k]) == 0)
					ex.prim = k;
			if (ex.prim < 0)
				die("%s: unknown primitive (sphere, plane, "
				    "triangle, box, cylinder, barycentric)", a);
			continue;
		}
		/* NAME=VALUE */
		{
			const char *eq = strchr(a, '=');
			int j;

			pd = params[ex.prim];
			if (eq == NULL || eq == a)
				die("%s: expected NAME=VALUE", a);
			j = find_param(pd, a, (size_t)(eq - a));
			if (j < 0) {
				list_params(list, sizeof list, pd);
				die("%s: unknown parameter for %s (%s)", a,
				    prim_names[ex.prim], list);
			}
			if (pv[j].word)
				die("%s: %s given twice (also as %s)", a,
				    pname(pd, j), pv[j].word);
			pv[j].word = a;
			if (pd[j].kind == K_NUM) {
				st = num_parse(eq + 1, strlen(eq + 1), &pv[j].v[0]);
				if (st != NUM_OK) {
					if (strchr(eq + 1, ','))
						die("%s: expected a number, not a vector", a);
					die("%s: %s", a, nonfinite_word(eq + 1) ?
					    "not a finite number" : num_strerror(st));
				}
			} else {
				st = vec_parse(eq + 1, pv[j].v, &pv[j].dim);
				if (st != NUM_OK)
					die("%s: %s", a, nonfinite_word(eq + 1) ?
					    "not a finite number" : num_strerror(st));
				if (ndim == 0) {
					ndim = pv[j].dim;
					dim_word = a;
				} else if (pv[j].dim != ndim)
					die("%s: %d components, but %s has %d", a,
					    pv[j].dim, dim_word, ndim);
			}
		}
	}
	if (prim_word == NULL)
		die("missing primitive (usage: raycalc [OPTION]... PRIMITIVE "
		    "NAME=VALUE...; try 'raycalc --help')");
	pd = params[ex.prim];
	op.method = RC_METHOD_STABLE;
	if (method_word) {
		op.method = rc_method_lookup(method_word + 9);
		if (op.method < 0 || !method_ok(ex.prim, op.method)) {
			list_methods(list, sizeof list, ex.prim);
			die("%s: unknown method for %s (%s)", method_word,
			    prim_names[ex.prim], list);
		}
	}
	if (ndim == 0)
		ndim = 3;
	if ((ex.prim == P_TRIANGLE || ex.prim == P_CYLINDER) && ndim != 3)
		die("%s: %s needs 3D vectors", dim_word, prim_names[ex.prim]);
	ex.dim = ndim;

	/* Required parameters (defaults are filled per primitive below). */
	for (i = 0; pd[i].name; i++) {
		int optional = 0;

		switch (ex.prim) {
		case P_SPHERE:
			optional = i >= 2;
			break;
		case P_PLANE:
			optional = i >= 3;	/* D or p: checked below */
			break;
		case P_CYLINDER:
			optional = i >= 2;
			break;
		}
		if (!optional && pv[i].word == NULL) {
			if (pd[i].alias)
				die("%s: missing parameter %s (%s)",
				    prim_names[ex.prim], pd[i].name, pd[i].alias);
			die("%s: missing parameter %s", prim_names[ex.prim],
			    pd[i].name);
		}
	}
	if (ex.prim != P_BARYCENTRIC) {
		memcpy(ex.ray.o, pv[0].v, sizeof ex.ray.o);
		memcpy(ex.ray.d, pv[1].v, sizeof ex.ray.d);
		ex.ray.dim = ndim;
		if (is_zero(ex.ray.d))
			die("%s: direction must not be the zero vector",
			    pv[1].word);
	}

	switch (ex.prim) {
	case P_SPHERE:
		memcpy(ex.sphere.c, pv[2].v, sizeof ex.sphere.c);
		ex.sphere.r = pv[3].word ? pv[3].v[0] : 1;
		if (!(ex.sphere.r > 0))
			die("%s: radius must be positive", pv[3].word);
		st = rc_ray_sphere(&ex.ray, &ex.sphere, need_for(&op), op.method,
		    &ex.res);
		break;
	case P_PLANE:
		memcpy(ex.plane.n, pv[2].v, sizeof ex.plane.n);
		if (is_zero(ex.plane.n))
			die("%s: normal must not be the zero vector", pv[2].word);
		if (pv[3].word && pv[4].word)
			die("%s: give either D or p, not both (D given as %s)",
			    pv[4].word, pv[3].word);
		if (!pv[3].word && !pv[4].word)
			die("plane: missing parameter D (dist) or p (point)");
		if (pv[4].word) {
			ex.plane.has_point = 1;
			memcpy(ex.plane.p, pv[4].v, sizeof ex.plane.p);
		} else
			ex.plane.D = pv[3].v[0];
		st = rc_ray_plane(&ex.ray, &ex.plane, need_for(&op), op.method,
		    &ex.res);
		break;
	case P_TRIANGLE:
		memcpy(ex.tri.A, pv[2].v, sizeof ex.tri.A);
		memcpy(ex.tri.B, pv[3].v, sizeof ex.tri.B);
		memcpy(ex.tri.C, pv[4].v, sizeof ex.tri.C);
		st = rc_ray_triangle(&ex.ray, &ex.tri, need_for(&op) |
		    RC_NEED_BARY, op.method, &ex.res);
		if (st == RC_EDEGENERATE)
			die("%s: triangle is degenerate (A, B and C are "
			    "collinear or coincide)", pv[4].word);
		break;
	case P_BOX:
		memcpy(ex.box.min, pv[2].v, sizeof ex.box.min);
		memcpy(ex.box.max, pv[3].v, sizeof ex.box.max);
		for (i = 0; i < ndim; i++)
			if (ex.box.min[i] > ex.box.max[i])
				die("%s: min exceeds max on the %c axis (%s)",
				    pv[2].word, "xyz"[i], pv[3].word);
		st = rc_ray_box(&ex.ray, &ex.box, need_for(&op), op.method,
		    &ex.res);
		break;
	case P_CYLINDER:
		ex.cyl.r = pv[2].word ? pv[2].v[0] : 1;
		if (!(ex.cyl.r > 0))
			die("%s: radius must be positive", pv[2].word);
		memcpy(ex.cyl.c, pv[3].v, sizeof ex.cyl.c);
		if (pv[4].word) {
			memcpy(ex.cyl.axis, pv[4].v, sizeof ex.cyl.axis);
			if (is_zero(ex.cyl.axis))
				die("%s: axis must not be the zero vector",
				    pv[4].word);
		} else
			ex.cyl.axis[2] = 1;
		if (pv[5].word) {
			ex.cyl.h = pv[5].v[0];
			if (!(ex.cyl.h > 0))
				die("%s: height must be positive", pv[5].word);
		}
		st = rc_ray_cylinder(&ex.ray, &ex.cyl, need_for(&op), op.method,
		    &ex.res);
		break;
	default:
		memcpy(ex.tri.A, pv[0].v, sizeof ex.tri.A);
		memcpy(ex.tri.B, pv[1].v, sizeof ex.tri.B);
		memcpy(ex.tri.C, pv[2].v, sizeof ex.tri.C);
		memcpy(ex.p, pv[3].v, sizeof ex.p);
		st = rc_barycentric(ex.tri.A, ex.tri.B, ex.tri.C, ex.p, ndim,
		    RC_NEED_EVERYTHING, &ex.bres);
		if (st == RC_EDEGENERATE)
			die("%s: triangle is degenerate (A, B and C are "
			    "collinear or coincide)", pv[2].word);
		break;
	}
	if (st != RC_OK)
		die("%s: %s", prim_names[ex.prim], rc_strerror(st));

	out_init(ascii_opt || !locale_is_utf8(), op.digits);
	op.ascii = ascii_opt;
	out_set_dim(ndim);
	if (op.json)
		show_json(&ex, &op);
	else if (op.brief)
		show_brief(&ex);
	else
		show_text(&ex, &op);
	if (out_finish() != 0) {
		fprintf(stderr, "raycalc: write error: %s\n", strerror(errno));
		return 2;
	}
	return exercise_hit(&ex) ? 0 : 1;
}
