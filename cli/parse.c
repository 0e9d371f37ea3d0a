/*
 * parse.c: an exercise from NAME=VALUE words, checked completely before
 * anything is computed or printed.  Shared by the command line, batch
 * mode and scene files: each failure is one message (without the
 * "raycalc: " prefix) in the caller's buffer, and a -1 return; and
 * the splitting of a line into words.  The shared options are
 * options.c's.
 */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "cli.h"
#include "num.h"

int
cli_fail(char *err, size_t n, const char *fmt, ...)
{
	va_list ap;

	va_start(ap, fmt);
	vsnprintf(err, n, fmt, ap);
	va_end(ap);
	return -1;
}

int
prim_lookup(const char *name)
{
	int k;

	for (k = 0; k < RC_NPRIM; k++)
		if (strcmp(name, prims[k]->name) == 0)
			return k;
	return -1;
}

int
prim_find(const char *name, int scene, char *err, size_t n)
{
	const char *names[2 * RC_NPRIM + 1];
	char list[160];
	int k;

	if ((k = prim_lookup(name)) >= 0 && (!scene || prims[k]->bounds))
		return k;
	if (!scene && strcmp(name, "mesh") == 0)
		return cli_fail(err, n, "mesh: a line of a scene file (mesh "
		    "file=F.obj), not an exercise: raycalc scene F.obj o=... "
		    "d=...");
	list_prims(list, sizeof list, scene);
	if (k >= 0)
		return cli_fail(err, n, "%.*s: not a primitive of scenes, which "
		    "take a ray (%s)", WCUT(name), list);
	/* the 2D names too: "circle" is a sphere with 2D vectors */
	for (k = 0; k < RC_NPRIM; k++) {
		int ok = !scene || prims[k]->bounds;

		names[2 * k] = ok ? prims[k]->name : NULL;
		names[2 * k + 1] = ok ? prims[k]->name2d : NULL;
	}
	names[2 * RC_NPRIM] = scene ? "mesh" : NULL;
	k = nearest_name(name, strlen(name), names, 2 * RC_NPRIM + 1);
	if (k == 2 * RC_NPRIM)
		return cli_fail(err, n, "%.*s: unknown primitive: did you mean "
		    "mesh (mesh file=F.obj)?", WCUT(name));
	if (k >= 0 && k % 2)
		return cli_fail(err, n, "%.*s: unknown primitive: did you mean "
		    "%s (with 2D vectors, a %s)?", WCUT(name), prims[k / 2]->name,
		    prims[k / 2]->name2d);
	if (k >= 0)
		return cli_fail(err, n, "%.*s: unknown primitive: did you mean "
		    "%s?", WCUT(name), prims[k / 2]->name);
	/* a scene's lines may also be meshes */
	return cli_fail(err, n, "%.*s: unknown primitive (%s%s)", WCUT(name),
	    list, scene ? "; or mesh file=F.obj" : "");
}

int
method_ok(int prim, int m)
{
	return rc_method_ok(prims[prim]->lib, m);
}

void
list_methods(char *buf, size_t n, int prim)
{
	size_t k = 0;
	int m;

	buf[0] = '\0';
	for (m = 0; m < RC_NMETHOD && k < n; m++)
		if (rc_method_ok(prims[prim]->lib, m))
			k += (size_t)snprintf(buf + k, n - k, "%s%s",
			    k ? ", " : "", rc_method_name(m));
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

/* Does the value spell inf or nan somewhere?  (The number parser refuses
   them as syntax; the message should say why.) */
static int
nonfinite_word(const char *s)
{
	const char *p;

	for (p = s; *p; p++)
		if (strncasecmp(p, "inf", 3) == 0 || strncasecmp(p, "nan", 3) == 0)
			return 1;
	return 0;
}

static const char *
why(const char *value, int st)
{
	return nonfinite_word(value) ? "not a finite number" :
	    num_strerror(st);
}


int
param_index(int prim, const char *name)
{
	const struct pdef *pd = prims[prim]->params;
	int i;

	for (i = 0; pd[i].name; i++)
		if (strcmp(pd[i].name, name) == 0)
			return i;
	return -1;
}

/*
 * An end of the ray's interval.  tmin is a finite number like any other;
 * tmax may also be "inf", the default spelled out (the number reader
 * rejects infinities everywhere else, so this is the only place one is
 * accepted).  A NaN is refused for both.
 */
static int
parse_end(const struct pdef *pd, const char *a, const char *v, double *x,
    char *err, size_t n)
{
	int st;

	if ((pd->flags & PF_TMAX) && strcmp(v, "inf") == 0) {
		*x = INFINITY;
		return 0;
	}
	st = num_parse(v, strlen(v), x);
	if (st == NUM_OK)
		return 0;
	if (strchr(v, ','))
		return cli_fail(err, n, "%.*s: expected a number, not a vector",
		    WCUT(a));
	/* an overflowing decimal tmax probably meant no bound */
	if (st == NUM_ERANGE && (pd->flags & PF_TMAX) &&
	    isinf(strtod(v, NULL)))
		return cli_fail(err, n, "%.*s: %s (tmax=inf for no upper bound)",
		    WCUT(a), num_strerror(st));
	if (!nonfinite_word(v))
		return cli_fail(err, n, "%.*s: %s", WCUT(a), num_strerror(st));
	if (pd->flags & PF_TMIN)
		return cli_fail(err, n, "%.*s: tmin must be a finite number", WCUT(a));
	return cli_fail(err, n, "%.*s: expected a number or inf", WCUT(a));
}

/* "raduis=2: unknown parameter for sphere: did you mean r (radius)?",
   or the list of the parameters when none is near. */
static int
unknown_param(int prim, const char *a, size_t len, char *err, size_t n)
{
	const struct pdef *pd = prims[prim]->params;
	const char *names[2 * MAXP];
	char list[128];
	int i, k;

	for (i = 0; pd[i].name; i++) {
		names[2 * i] = pd[i].name;
		names[2 * i + 1] = pd[i].alias;
	}
	if ((k = nearest_name(a, len, names, 2 * i)) >= 0) {
		k /= 2;
		if (pd[k].alias)
			return cli_fail(err, n, "%.*s: unknown parameter for %s: "
			    "did you mean %s (%s)?", WCUT(a), prims[prim]->name,
			    pd[k].name, pd[k].alias);
		return cli_fail(err, n, "%.*s: unknown parameter for %s: did "
		    "you mean %s?", WCUT(a), prims[prim]->name, pd[k].name);
	}
	list_params(list, sizeof list, pd);
	return cli_fail(err, n, "%.*s: unknown parameter for %s (%s)", WCUT(a),
	    prims[prim]->name, list);
}

int
parse_word(int prim, const char *a, struct input *in, int layer, char *err,
    size_t n)
{
	const struct pdef *pd = prims[prim]->params;
	const char *eq = strchr(a, '=');
	struct pval *v;
	int j, st;

	if (eq == NULL || eq == a)
		return cli_fail(err, n, "%.*s: expected NAME=VALUE", WCUT(a));
	j = find_param(pd, a, (size_t)(eq - a));
	if (j < 0)
		return unknown_param(prim, a, (size_t)(eq - a), err, n);
	v = &in->pv[j];
	if (v->word && v->layer == layer)
		return cli_fail(err, n, "%.*s: %s given twice (also as %.*s)", WCUT(a),
		    pd[j].name, WCUT(v->word));
	if (pd[j].flags & (PF_TMIN | PF_TMAX)) {
		if (parse_end(&pd[j], a, eq + 1, &v->v[0], err, n) != 0)
			return -1;
		v->v[1] = v->v[2] = 0;
		v->dim = 0;
	} else if (pd[j].kind == K_YESNO) {
		if (strcmp(eq + 1, "yes") != 0 && strcmp(eq + 1, "no") != 0)
			return cli_fail(err, n, "%.*s: expected %s=yes or %s=no",
			    WCUT(a), pd[j].name, pd[j].name);
		v->v[0] = eq[1] == 'y';
		v->v[1] = v->v[2] = 0;
		v->dim = 0;
	} else if (pd[j].kind == K_NUM) {
		double x;

		st = num_parse(eq + 1, strlen(eq + 1), &x);
		if (st != NUM_OK) {
			if (strchr(eq + 1, ','))
				return cli_fail(err, n, "%.*s: expected a number, "
				    "not a vector", WCUT(a));
			return cli_fail(err, n, "%.*s: %s", WCUT(a), why(eq + 1, st));
		}
		v->v[0] = x;
		v->v[1] = v->v[2] = 0;
		v->dim = 0;
	} else {
		double x[3];
		int dim;

		st = vec_parse(eq + 1, x, &dim);
		if (st != NUM_OK && vec_teach(a, err, n) != 0)
			return -1;
		if (st != NUM_OK)
			return cli_fail(err, n, "%.*s: %s", WCUT(a), why(eq + 1, st));
		memcpy(v->v, x, sizeof x);
		v->dim = dim;
	}
	v->word = a;
	v->layer = layer;
	return 0;
}

/* A piece of a vector that the shell split off: "0," or "-5" or "5)". */
static int
vec_piece(const char *w)
{
	size_t len = strlen(w), i = 0, k;
	int neg;

	while (i < len) {
		if ((k = num_sign(w + i, len - i, &neg)) == 0)
			k = strchr("0123456789.eE/(),", w[i]) ? 1 : 0;
		if (k == 0)
			return 0;
		i += k;
	}
	return len > 0;
}

int
parse_arg(int prim, char *const *w, int nw, struct input *in, int layer,
    char *err, size_t n)
{
	const struct pdef *pd = prims[prim]->params;
	const char *eq = strchr(w[0], '=');
	char joined[256];
	size_t k;
	double x[3];
	int i, j, dim;

	if (parse_word(prim, w[0], in, layer, err, n) == 0)
		return 0;
	/* a vector's value was at fault, and number pieces follow */
	if (eq == NULL || (j = find_param(pd, w[0], (size_t)(eq - w[0]))) < 0 ||
	    pd[j].kind != K_VEC || (pd[j].flags & (PF_TMIN | PF_TMAX)) ||
	    vec_parse(eq + 1, x, &dim) == NUM_OK || nw < 2 || !vec_piece(w[1]))
		return -1;
	k = (size_t)snprintf(joined, sizeof joined, "%s", w[0]);
	for (i = 1; i < nw && i < 4 && vec_piece(w[i]) && k < sizeof joined;
	    i++)
		k += (size_t)snprintf(joined + k, sizeof joined - k, " %s", w[i]);
	if (k < sizeof joined)
		(void)vec_teach(joined, err, n);
	return -1;
}

int
vec_is_zero(const double *v)
{
	return v[0] == 0 && v[1] == 0 && v[2] == 0;
}

int
interval_build(const struct pval *lo, const struct pval *hi, double *tmin,
    double *tmax, char *err, size_t n)
{
	int has_lo = lo && lo->word, has_hi = hi && hi->word;

	*tmin = has_lo ? lo->v[0] : 0;
	*tmax = has_hi ? hi->v[0] : INFINITY;
	if (*tmin <= *tmax)
		return 0;
	if (has_lo && has_hi)
		return cli_fail(err, n, "%.*s: tmin must not exceed tmax (%.*s)",
		    WCUT(lo->word), WCUT(hi->word));
	if (has_hi)
		return cli_fail(err, n, "%.*s: tmax must not be less than tmin "
		    "(0 when not given)", WCUT(hi->word));
	/* tmin > inf cannot be: parse_word keeps tmin finite */
	return cli_fail(err, n, "%.*s: tmin must not exceed tmax", WCUT(lo->word));
}

int
interval_set(const rc_ray *ray)
{
	return !(ray->tmin == 0 && ray->tmax == INFINITY);
}

int
exercise_build(int prim, const struct input *in, struct exercise *ex,
    char *err, size_t n)
{
	const struct prim_desc *pr = prims[prim];
	const struct pdef *pd = pr->params;
	const struct pval *pv = in->pv;
	const char *dim_word = NULL;
	int i, ndim = 0;

	memset(ex, 0, sizeof *ex);
	ex->prim = prim;
	for (i = 0; pd[i].name; i++) {
		if (pd[i].kind != K_VEC || pv[i].word == NULL)
			continue;
		if (ndim == 0) {
			ndim = pv[i].dim;
			dim_word = pv[i].word;
		} else if (pv[i].dim != ndim)
			return cli_fail(err, n, "%.*s: %d components, but %.*s has %d",
			    WCUT(pv[i].word), pv[i].dim, WCUT(dim_word), ndim);
	}
	if (ndim == 0)
		ndim = 3;
	if (pr->name2d == NULL && ndim != 3)
		return cli_fail(err, n, "%.*s: %s needs 3D vectors", WCUT(dim_word),
		    pr->name);
	ex->dim = ndim;

	/* Required parameters; the hook fills in the defaults. */
	for (i = 0; pd[i].name; i++) {
		if (!(pd[i].flags & PF_OPT) && pv[i].word == NULL) {
			if (pd[i].alias)
				return cli_fail(err, n, "%s: missing parameter %s (%s)",
				    pr->name, pd[i].name, pd[i].alias);
			return cli_fail(err, n, "%s: missing parameter %s",
			    pr->name, pd[i].name);
		}
	}
	if (pr->kernel) {
		/* a ray primitive's parameters start with o and d */
		memcpy(ex->ray.o, pv[0].v, sizeof ex->ray.o);
		memcpy(ex->ray.d, pv[1].v, sizeof ex->ray.d);
		ex->ray.dim = ndim;
		if (vec_is_zero(ex->ray.d))
			return cli_fail(err, n, "%.*s: direction must not be the zero "
			    "vector", WCUT(pv[1].word));
		if (interval_build(&pv[param_index(prim, "tmin")],
		    &pv[param_index(prim, "tmax")], &ex->ray.tmin,
		    &ex->ray.tmax, err, n) != 0)
			return -1;
	}
	if (pr->build(pv, ex, err, n) != 0)
		return -1;
	ex->input = *in;
	return 0;
}

int
exercise_run(struct exercise *ex, int method, unsigned need, char *err,
    size_t n)
{
	const struct prim_desc *pr = prims[ex->prim];
	int st;

	ex->method = method;
	st = pr->run(ex, need);
	if (st == RC_EDEGENERATE && pr->degenerate) {
		const struct pval *c =
		    &ex->input.pv[param_index(ex->prim, pr->degenerate_param)];

		return cli_fail(err, n, "%.*s: %s", WCUT(c->word), pr->degenerate);
	}
	if (st != RC_OK)
		return cli_fail(err, n, "%s: %s", pr->name, rc_strerror(st));
	return 0;
}

int
exercise_hit(const struct exercise *ex)
{
	return prims[ex->prim]->hit(ex);
}

const char *
prim_title(const struct exercise *ex)
{
	const struct prim_desc *pr = prims[ex->prim];

	return ex->dim == 2 && pr->name2d ? pr->name2d : pr->name;
}

/* ------------------------------------------------------------------ */
/* Lines into words. */

static int
is_blank(int c)
{
	return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f';
}

int
split_words(char *s, char **w, int max)
{
	int n = 0;

	for (;;) {
		while (is_blank(*s))
			s++;
		if (*s == '\0' || *s == '#')
			return n;
		if (n == max)
			return -1;
		w[n++] = s;
		while (*s && !is_blank(*s) && *s != '#')
			s++;
		if (*s == '\0')
			return n;
		if (*s == '#') {
			*s = '\0';
			return n;
		}
		*s++ = '\0';
	}
}
