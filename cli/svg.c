/*
 * svg.c: --svg=FILE, a picture of the exercise (issue 15, item 1).
 *
 * Every picture is made of panels.  A panel is an orthographic view: a
 * point q0 and two orthonormal axes e1, e2 (in 2D the xy plane itself),
 * chosen per primitive so that the view shows the derivation (the
 * sphere's cross-section through the ray and the centre, the plane seen
 * edge-on, the box from three sides, the cylinder along its axis).  The
 * scale is true (the same in both directions) and fits the origin, the
 * primitive and the hits; when the primitive is then smaller than a few
 * pixels (a sphere of radius 1 at 1e8) the panel says that the scale is
 * broken and an inset shows the primitive at its own scale.
 *
 * The output is deterministic: pixel coordinates are rounded to 0.01
 * and printed with %.6g, labels with num_format (6 digits, or --digits),
 * and the data-t, data-x, data-y (data-z) attributes of each hit with
 * the shortest decimal that reads back to the double, as --brief does.
 * The body is built in memory (its height is known only at the end) and
 * written to a temporary file that is renamed to FILE: a failed run
 * leaves no partial picture.
 */
#include <assert.h>
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "cli.h"
#include "num.h"
#include "prim.h"
#include "svg.h"

#define CW 640.0	/* canvas width */
#define PW 640.0	/* one panel alone */
#define PH 440.0
#define PW2 320.0	/* panels two to a row */
#define PH2 320.0
#define MARGIN 44.0	/* inside a panel, around the fitted content */
#define TICK 6.0	/* half length of a hit's tick mark */
#define NLEN 30.0	/* a unit normal is drawn this long (pixels) */
#define SMALL 4.0	/* a primitive under this many pixels: broken scale */
#define MAXNOTES 6

/* The SVG being built: its body in a growing buffer. */
struct svg {
	const struct exercise *ex;
	int ascii, digits;
	char *buf;
	size_t n, cap;
	int oom;		/* an allocation failed: the run fails */
	double y;		/* the next row of panels starts here */
	int clip;		/* clip paths made so far (their ids) */
	const char *notes[MAXNOTES];
	int nnotes;
	char note_buf[MAXNOTES][160];
};

/* An orthographic view: p -> ((p - q0).e1, (p - q0).e2). */
struct view {
	double q0[3], e1[3], e2[3];
};

struct bbox {
	double lo[2], hi[2];
	int n;
};

/* A panel on the canvas: its rectangle, the view and the fitted scale. */
struct panel {
	double x0, y0, w, h;
	struct view v;
	double cu, cv;		/* view coordinates at the centre */
	double s;		/* pixels per unit */
	int inset;		/* drawn small, inside another panel */
	int crowded;		/* broken scale: hits drawn without labels */
};

/* ------------------------------------------------------------------ */
/* Output: the body buffer and its formats */

static void
put(struct svg *sv, const char *s, size_t k)
{
	if (sv->oom)
		return;
	if (sv->n + k + 1 > sv->cap) {
		size_t cap = sv->cap ? sv->cap : 8192;
		char *b;

		while (sv->n + k + 1 > cap)
			cap *= 2;
		if ((b = realloc(sv->buf, cap)) == NULL) {
			sv->oom = 1;
			return;
		}
		sv->buf = b;
		sv->cap = cap;
	}
	memcpy(sv->buf + sv->n, s, k);
	sv->n += k;
	sv->buf[sv->n] = '\0';
}

/* A pixel coordinate: rounded to 0.01, bounded (a point far outside the
   panel is clipped anyway), never -0 and never NaN. */
static void
put_px(struct svg *sv, double x)
{
	char b[32];
	int k;

	assert(!isnan(x));
	if (x > 1e5)
		x = 1e5;
	if (x < -1e5)
		x = -1e5;
	x = round(x * 100) / 100 + 0.0;
	k = snprintf(b, sizeof b, "%.7g", x);
	put(sv, b, (size_t)k);
}

/* Text into XML: the markup characters escaped, control bytes as '?'. */
static void
put_esc(struct svg *sv, const char *s)
{
	for (; *s; s++) {
		unsigned char c = (unsigned char)*s;

		if (c == '<')
			put(sv, "&lt;", 4);
		else if (c == '>')
			put(sv, "&gt;", 4);
		else if (c == '&')
			put(sv, "&amp;", 5);
		else if (c == '"')
			put(sv, "&quot;", 6);
		else if (c < 0x20 || c == 0x7f)
			put(sv, "?", 1);
		else
			put(sv, s, 1);
	}
}

/* A number in a label: 6 significant digits (or --digits); ∞ for an
   infinity, "undefined" for a NaN (which only the inverse method's
   slabs can hold), so that no NaN is ever drawn. */
static void
put_lab(struct svg *sv, double x)
{
	char b[NUM_BUFSZ];
	size_t k;

	if (isnan(x)) {
		put(sv, "undefined", 9);
		return;
	}
	if (isinf(x)) {
		if (sv->ascii)
			put(sv, x < 0 ? "-inf" : "inf", x < 0 ? 4 : 3);
		else
			put_esc(sv, x < 0 ? "\xe2\x88\x92\xe2\x88\x9e" :
			    "\xe2\x88\x9e");
		return;
	}
	k = num_format(b, x, sv->digits ? sv->digits : 6);
	put(sv, b, k);
}

/* The exact double, as --brief prints it (data-* attributes). */
static void
put_raw(struct svg *sv, double x)
{
	char b[NUM_BUFSZ];

	assert(isfinite(x));
	put(sv, b, num_format(b, x, 0));
}

/*
 * A number of the legend's answer line: as the derivation's hit line
 * prints it (the shortest exact form, or --digits), not rounded to a
 * label's 6 digits, which made t = 99999999 read "t = 100000000".
 */
static void
put_ans(struct svg *sv, double x)
{
	char b[NUM_BUFSZ];

	assert(isfinite(x));
	put(sv, b, num_format(b, x, sv->digits));
}

/*
 * Formatted body text: %c a pixel coordinate (double), %g a number in a
 * label, %a a number of the answer (put_ans), %r a number exactly
 * (data-*), %s markup as it is, %e text to escape, %d an int, %% a
 * percent sign.
 */
static void
sv_vf(struct svg *sv, const char *fmt, va_list ap)
{
	char b[32];
	const char *p;

	for (p = fmt; *p; p++) {
		const char *q = strchr(p, '%');

		if (q == NULL) {
			put(sv, p, strlen(p));
			break;
		}
		put(sv, p, (size_t)(q - p));
		p = q + 1;
		switch (*p) {
		case 'c':
			put_px(sv, va_arg(ap, double));
			break;
		case 'g':
			put_lab(sv, va_arg(ap, double));
			break;
		case 'r':
			put_raw(sv, va_arg(ap, double));
			break;
		case 'a':
			put_ans(sv, va_arg(ap, double));
			break;
		case 's':
			q = va_arg(ap, const char *);
			put(sv, q, strlen(q));
			break;
		case 'e':
			put_esc(sv, va_arg(ap, const char *));
			break;
		case 'd':
			put(sv, b, (size_t)snprintf(b, sizeof b, "%d",
			    va_arg(ap, int)));
			break;
		default:
			assert(*p == '%');
			put(sv, "%", 1);
			break;
		}
	}
}

static void
sv_f(struct svg *sv, const char *fmt, ...)
{
	va_list ap;

	va_start(ap, fmt);
	sv_vf(sv, fmt, ap);
	va_end(ap);
}

/* A note for the legend (the broken scale, a ray seen end-on). */
static void
note(struct svg *sv, const char *fmt, ...)
{
	va_list ap;
	int i;

	if (sv->nnotes == MAXNOTES)
		return;
	va_start(ap, fmt);
	vsnprintf(sv->note_buf[sv->nnotes], sizeof sv->note_buf[0], fmt, ap);
	va_end(ap);
	for (i = 0; i < sv->nnotes; i++)	/* each note once */
		if (strcmp(sv->notes[i], sv->note_buf[sv->nnotes]) == 0)
			return;
	sv->notes[sv->nnotes] = sv->note_buf[sv->nnotes];
	sv->nnotes++;
}

/* A subscript digit, or the digit itself under --ascii. */
static const char *
sub(const struct svg *sv, int i)
{
	static const char *const u[] = { "\xe2\x82\x81", "\xe2\x82\x82",
		"\xe2\x82\x83" };
	static const char *const a[] = { "1", "2", "3" };

	assert(i >= 1 && i <= 3);
	return sv->ascii ? a[i - 1] : u[i - 1];
}

/* ------------------------------------------------------------------ */
/* Vectors, views and fitting */

static double
dot3(const double *a, const double *b)
{
	return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

static void
cross3(const double *a, const double *b, double *c)
{
	c[0] = a[1] * b[2] - a[2] * b[1];
	c[1] = a[2] * b[0] - a[0] * b[2];
	c[2] = a[0] * b[1] - a[1] * b[0];
}

/* a/|a|, with the length computed without overflow; 0 when a = 0. */
static int
unit3(const double *a, double *u)
{
	double m = fmax(fabs(a[0]), fmax(fabs(a[1]), fabs(a[2]))), l;
	int i;

	if (!(m > 0) || !isfinite(m))
		return 0;
	for (i = 0; i < 3; i++)
		u[i] = a[i] / m;
	l = sqrt(dot3(u, u));
	for (i = 0; i < 3; i++)
		u[i] /= l;
	return 1;
}

/* A unit vector perpendicular to the unit vector a: the coordinate axis
   most across a, with its part along a taken out (x for a = z). */
static void
perp3(const double *a, double *p)
{
	double e[3] = { 0, 0, 0 }, c[3];
	int k = 0, i;

	for (i = 1; i < 3; i++)
		if (fabs(a[i]) < fabs(a[k]))
			k = i;
	e[k] = 1;
	for (i = 0; i < 3; i++)
		c[i] = e[i] - a[k] * a[i];
	(void)unit3(c, p);
}

/* The view with first axis along the unit u, the second along the part
   of w across u (any perpendicular when w is along u), origin q0. */
static void
view_make(struct view *v, const double *q0, const double *u, const double *w)
{
	double k = dot3(w, u), r[3];
	int i;

	memcpy(v->q0, q0, sizeof v->q0);
	memcpy(v->e1, u, sizeof v->e1);
	for (i = 0; i < 3; i++)
		r[i] = w[i] - k * u[i];
	if (!unit3(r, v->e2) ||
	    fabs(dot3(r, r)) <= 1e-24 * dot3(w, w))
		perp3(u, v->e2);
}

/* The xy plane (2D exercises), or the plane of axes i and j of 3D. */
static void
view_axes(struct view *v, int i, int j)
{
	memset(v, 0, sizeof *v);
	v->e1[i] = 1;
	v->e2[j] = 1;
}

static void
project(const struct view *v, const double *p, double *uv)
{
	double d[3];
	int i;

	for (i = 0; i < 3; i++)
		d[i] = p[i] - v->q0[i];
	uv[0] = dot3(d, v->e1);
	uv[1] = dot3(d, v->e2);
}

static void
project_dir(const struct view *v, const double *d, double *uv)
{
	uv[0] = dot3(d, v->e1);
	uv[1] = dot3(d, v->e2);
}

static void
bb_add(struct bbox *b, double u, double v)
{
	if (!isfinite(u) || !isfinite(v))
		return;
	if (b->n++ == 0) {
		b->lo[0] = b->hi[0] = u;
		b->lo[1] = b->hi[1] = v;
		return;
	}
	b->lo[0] = fmin(b->lo[0], u);
	b->hi[0] = fmax(b->hi[0], u);
	b->lo[1] = fmin(b->lo[1], v);
	b->hi[1] = fmax(b->hi[1], v);
}

static void
bb_point(struct bbox *b, const struct view *v, const double *p)
{
	double uv[2];

	project(v, p, uv);
	bb_add(b, uv[0], uv[1]);
}

/* A circle of radius r around the view point uv. */
static void
bb_circle(struct bbox *b, const double *uv, double r)
{
	bb_add(b, uv[0] - r, uv[1] - r);
	bb_add(b, uv[0] + r, uv[1] + r);
}

static void
bb_union(struct bbox *b, const struct bbox *a)
{
	if (a->n) {
		bb_add(b, a->lo[0], a->lo[1]);
		bb_add(b, a->hi[0], a->hi[1]);
	}
}

/* The larger side of b (halves first: no overflow). */
static double
bb_size(const struct bbox *b)
{
	return 2 * fmax(b->hi[0] / 2 - b->lo[0] / 2,
	    b->hi[1] / 2 - b->lo[1] / 2);
}

/* The scale and centre of pn that fit b with a margin, true to scale. */
static void
fit(struct panel *pn, const struct bbox *b)
{
	double ex, ey, top = pn->inset ? 4 : 20, m = pn->inset ? 10 : MARGIN;
	double aw = pn->w - 2 * m, ah = pn->h - 2 * m - top;

	assert(b->n > 0);
	ex = b->hi[0] / 2 - b->lo[0] / 2;
	ey = b->hi[1] / 2 - b->lo[1] / 2;
	pn->cu = b->lo[0] / 2 + b->hi[0] / 2;
	pn->cv = b->lo[1] / 2 + b->hi[1] / 2;
	if (!(ex > 0) && !(ey > 0))
		ex = ey = fmax(1, fabs(pn->cu) + fabs(pn->cv)) * 1e-3;
	pn->s = fmin(ex > 0 ? aw / (2 * ex) : INFINITY,
	    ey > 0 ? ah / (2 * ey) : INFINITY);
	if (!isfinite(pn->s) || !(pn->s > 0))
		pn->s = 1e-300;
	pn->cv -= top / 2 / pn->s;	/* the title's strip at the top */
}

/* View coordinates to pixels (SVG's y grows downwards). */
static double
px(const struct panel *pn, double u)
{
	return pn->x0 + pn->w / 2 + (u - pn->cu) * pn->s;
}

static double
py(const struct panel *pn, double v)
{
	return pn->y0 + pn->h / 2 - (v - pn->cv) * pn->s;
}

static void
to_px(const struct panel *pn, const double *p, double *xy)
{
	double uv[2];

	project(&pn->v, p, uv);
	xy[0] = px(pn, uv[0]);
	xy[1] = py(pn, uv[1]);
}

/*
 * The range [*ta, *tb] of s for which a + s*d (pixels) is inside the
 * panel (Liang and Barsky's clipping); 0 when the line misses it.
 */
static int
clip_line(const struct panel *pn, const double *a, const double *d,
    double *ta, double *tb)
{
	double lo[2] = { pn->x0, pn->y0 }, hi[2] = { pn->x0 + pn->w,
		pn->y0 + pn->h };
	int i;

	*ta = -INFINITY;
	*tb = INFINITY;
	for (i = 0; i < 2; i++) {
		if (d[i] == 0) {
			if (a[i] < lo[i] || a[i] > hi[i])
				return 0;
			continue;
		}
		double s0 = (lo[i] - a[i]) / d[i], s1 = (hi[i] - a[i]) / d[i];

		*ta = fmax(*ta, fmin(s0, s1));
		*tb = fmin(*tb, fmax(s0, s1));
	}
	return *ta < *tb && isfinite(*ta) && isfinite(*tb);
}

/* An infinite line through the view point uv along the view direction
   dir, clipped to the panel. */
static void
draw_line(struct svg *sv, const struct panel *pn, const double *uv,
    const double *dir, const char *attrs)
{
	double a[2] = { px(pn, uv[0]), py(pn, uv[1]) };
	double d[2] = { dir[0], -dir[1] }, ta, tb;

	if (!clip_line(pn, a, d, &ta, &tb))
		return;
	sv_f(sv, "<line x1=\"%c\" y1=\"%c\" x2=\"%c\" y2=\"%c\" %s/>\n",
	    a[0] + ta * d[0], a[1] + ta * d[1], a[0] + tb * d[0],
	    a[1] + tb * d[1], attrs);
}

static void
arrow_head(struct svg *sv, double x, double y, double dx, double dy,
    const char *color)
{
	double l = hypot(dx, dy), ux, uy;

	if (!(l > 0))
		return;
	ux = dx / l;
	uy = dy / l;
	sv_f(sv, "<path d=\"M%c %cL%c %cL%c %cz\" fill=\"%s\"/>\n", x, y,
	    x - 9 * ux - 4 * uy, y - 9 * uy + 4 * ux, x - 9 * ux + 4 * uy,
	    y - 9 * uy - 4 * ux, color);
}

/* An arrow of len pixels from (x, y) along (dx, dy). */
static void
arrow(struct svg *sv, double x, double y, double dx, double dy, double len,
    const char *color)
{
	double l = hypot(dx, dy);

	if (!(l > 0))
		return;
	dx = dx / l * len;
	dy = dy / l * len;
	sv_f(sv, "<line x1=\"%c\" y1=\"%c\" x2=\"%c\" y2=\"%c\" stroke=\"%s\" "
	    "stroke-width=\"1.5\"/>\n", x, y, x + dx, y + dy, color);
	arrow_head(sv, x + dx, y + dy, dx, dy, color);
}

static void
label(struct svg *sv, double x, double y, const char *anchor,
    const char *text)
{
	sv_f(sv, "<text x=\"%c\" y=\"%c\" text-anchor=\"%s\">%e</text>\n", x,
	    y, anchor, text);
}

/* A dot with a name beside it (o, c, A, ...). */
static void
point_mark(struct svg *sv, const struct panel *pn, const double *p,
    const char *name, const char *cls)
{
	double xy[2];

	to_px(pn, p, xy);
	sv_f(sv, "<circle class=\"%s\" cx=\"%c\" cy=\"%c\" r=\"3\" "
	    "fill=\"#000\"/>\n", cls, xy[0], xy[1]);
	if (name && !pn->inset)
		label(sv, xy[0] + 6, xy[1] - 6, "start", name);
}

/* ------------------------------------------------------------------ */
/* The ray, its hits and their normals: the same in every panel */

/*
 * The line o + t*d across the panel: solid where t is in [tmin, tmax],
 * dashed elsewhere (behind the origin, by default), an arrow d from o.
 * A ray along the line of sight is a point: it says so.
 */
static void
draw_ray(struct svg *sv, const struct panel *pn)
{
	const rc_ray *ray = &sv->ex->ray;
	double o[2], d[2], uv[2], ta, tb, lo, hi;

	to_px(pn, ray->o, o);
	project_dir(&pn->v, ray->d, uv);
	d[0] = uv[0] * pn->s;
	d[1] = -uv[1] * pn->s;
	if (!(hypot(d[0], d[1]) > 1e-6 * (1 + pn->s * sqrt(dot3(ray->d,
	    ray->d))))) {
		sv_f(sv, "<circle cx=\"%c\" cy=\"%c\" r=\"6\" fill=\"none\" "
		    "stroke=\"#c00\"/>\n", o[0], o[1]);
		point_mark(sv, pn, ray->o, "o", "origin");
		note(sv, "the ray runs along the line of sight of a view: "
		    "drawn there as a point");
		return;
	}
	if (clip_line(pn, o, d, &ta, &tb)) {
		lo = fmax(ta, ray->tmin);
		hi = fmin(tb, ray->tmax);
		if (ta < lo)
			sv_f(sv, "<line class=\"behind\" x1=\"%c\" y1=\"%c\" "
			    "x2=\"%c\" y2=\"%c\" stroke=\"#c00\" "
			    "stroke-dasharray=\"5 4\"/>\n", o[0] + ta * d[0],
			    o[1] + ta * d[1], o[0] + fmin(lo, tb) * d[0],
			    o[1] + fmin(lo, tb) * d[1]);
		if (lo < hi)
			sv_f(sv, "<line class=\"ray\" x1=\"%c\" y1=\"%c\" "
			    "x2=\"%c\" y2=\"%c\" stroke=\"#c00\" "
			    "stroke-width=\"1.5\"/>\n", o[0] + lo * d[0],
			    o[1] + lo * d[1], o[0] + hi * d[0],
			    o[1] + hi * d[1]);
		if (hi < tb)
			sv_f(sv, "<line class=\"beyond\" x1=\"%c\" y1=\"%c\" "
			    "x2=\"%c\" y2=\"%c\" stroke=\"#c00\" "
			    "stroke-dasharray=\"5 4\"/>\n",
			    o[0] + fmax(hi, ta) * d[0],
			    o[1] + fmax(hi, ta) * d[1], o[0] + tb * d[0],
			    o[1] + tb * d[1]);
	}
	if (!pn->inset) {
		arrow(sv, o[0], o[1], d[0], d[1], 40, "#c00");
		label(sv, o[0] + 40 * d[0] / hypot(d[0], d[1]) - 10 * d[1] /
		    hypot(d[0], d[1]), o[1] + 40 * d[1] / hypot(d[0], d[1]) +
		    10 * d[0] / hypot(d[0], d[1]) + 4, "middle", "d");
	}
	point_mark(sv, pn, ray->o, "o", "origin");
}

/*
 * Hit i of the result: a tick across the ray, the point (filled when it
 * counts, t in [tmin, tmax]; hollow when not), "t1 = 4" and the unit
 * normal, drawn NLEN pixels long.  A normal along the line of sight is
 * a dot in a circle (towards the viewer) or a cross (away).
 */
static void
draw_hit(struct svg *sv, const struct panel *pn, int i)
{
	const struct exercise *ex = sv->ex;
	const rc_hit *h = &ex->res.hits[i];
	double xy[2], d[2], n[2], l, side = i ? -1 : 1, z[3];
	char name[32];

	to_px(pn, h->point, xy);
	project_dir(&pn->v, ex->ray.d, d);
	d[1] = -d[1];
	if ((l = hypot(d[0], d[1])) > 0) {
		d[0] /= l;
		d[1] /= l;
		sv_f(sv, "<line x1=\"%c\" y1=\"%c\" x2=\"%c\" y2=\"%c\" "
		    "stroke=\"#000\" stroke-width=\"1.5\"/>\n",
		    xy[0] - TICK * d[1], xy[1] + TICK * d[0],
		    xy[0] + TICK * d[1], xy[1] - TICK * d[0]);
	} else {
		d[0] = 1;
		d[1] = 0;
	}
	sv_f(sv, "<circle class=\"hit\" data-t=\"%r\" data-x=\"%r\" "
	    "data-y=\"%r\"", h->t, h->point[0], h->point[1]);
	if (ex->dim == 3)
		sv_f(sv, " data-z=\"%r\"", h->point[2]);
	sv_f(sv, " cx=\"%c\" cy=\"%c\" r=\"4\" fill=\"%s\" stroke=\"#06c\" "
	    "stroke-width=\"1.5\"/>\n", xy[0], xy[1], h->front ? "#06c" :
	    "#fff");
	if (!pn->crowded && !pn->inset) {
		/* 18 px off the ray, square to it, and 14 px along it
		   (back towards o for the first hit, on for the second),
		   off the surface that the point is on; where that is
		   sideways the text starts (or ends) there, so that it runs
		   away from the point instead of across it */
		double ox = -18 * side * d[1] - 14 * side * d[0];
		double oy = 18 * side * d[0] - 14 * side * d[1];
		double lx = xy[0] + ox;
		/* the way the text runs from lx: -1 left (anchor end), 0
		   both ways (middle), 1 right (start) */
		int dir = fabs(ox) <= 2 * fabs(oy) ? 0 : ox > 0 ? 1 : -1;
		static const char *const anchor[3] = { "end", "middle",
		    "start" };
		/* kept inside the panel: "t2 = 5.86603" is about 90 px
		   wide at 12 px type (7 px a character, 13 characters) */
		const double half = 45, left = pn->x0 + 4,
		    right = pn->x0 + pn->w - 4;

		snprintf(name, sizeof name, "t%s = ", ex->res.nhits > 1 ?
		    sub(sv, i + 1) : "");
		if (dir == 0)
			lx = fmin(fmax(lx, left + half), right - half);
		else if (dir > 0 ? lx + 2 * half > right :
		    lx - 2 * half < left) {
			/* the other side of the point, running the other way */
			lx = xy[0] - ox;
			dir = -dir;
		}
		sv_f(sv, "<text x=\"%c\" y=\"%c\" text-anchor=\"%s\" "
		    "fill=\"#06c\">%e%g%s</text>\n", lx, xy[1] + oy + 4,
		    anchor[dir + 1], name, h->t, h->front ? "" :
		    " (not counted)");
	}
	project_dir(&pn->v, h->normal, n);
	n[1] = -n[1];
	if (hypot(n[0], n[1]) > 0.05)
		arrow(sv, xy[0], xy[1], n[0], n[1], NLEN * hypot(n[0], n[1]),
		    "#080");
	else {
		cross3(pn->v.e1, pn->v.e2, z);
		sv_f(sv, "<circle cx=\"%c\" cy=\"%c\" r=\"7\" fill=\"none\" "
		    "stroke=\"#080\"/>\n", xy[0] + 12, xy[1] - 12);
		if (dot3(h->normal, z) > 0)
			sv_f(sv, "<circle cx=\"%c\" cy=\"%c\" r=\"2\" "
			    "fill=\"#080\"/>\n", xy[0] + 12, xy[1] - 12);
		else
			sv_f(sv, "<path d=\"M%c %cl10 10m0 -10l-10 10\" "
			    "stroke=\"#080\"/>\n", xy[0] + 7, xy[1] - 17);
	}
}

static void
draw_hits(struct svg *sv, const struct panel *pn)
{
	int i;

	for (i = 0; i < sv->ex->res.nhits; i++)
		draw_hit(sv, pn, i);
}

/* The hits' points into b (in the view v). */
static void
bb_hits(struct bbox *b, const struct view *v, const struct exercise *ex)
{
	int i;

	for (i = 0; i < ex->res.nhits; i++)
		bb_point(b, v, ex->res.hits[i].point);
}

/*
 * The closest approach of the line o + t*d to the point c (a miss of a
 * sphere; of a cylinder, c and d taken across the axis): t* into *t and
 * the point into q.
 */
static void
closest(const rc_ray *ray, const double *c, double *t, double *q)
{
	double f[3];
	int i;

	for (i = 0; i < 3; i++)
		f[i] = c[i] - ray->o[i];
	*t = dot3(f, ray->d) / dot3(ray->d, ray->d);
	for (i = 0; i < 3; i++)
		q[i] = ray->o[i] + *t * ray->d[i];
}

/* The closest approach: a dotted line from c to q, and its mark. */
static void
draw_closest(struct svg *sv, const struct panel *pn, const double *c,
    const double *q, double t, double dist, double r)
{
	double a[2], b[2];

	to_px(pn, c, a);
	to_px(pn, q, b);
	sv_f(sv, "<line x1=\"%c\" y1=\"%c\" x2=\"%c\" y2=\"%c\" stroke=\"#555\""
	    " stroke-dasharray=\"2 3\"/>\n", a[0], a[1], b[0], b[1]);
	sv_f(sv, "<path class=\"closest\" data-t=\"%r\" d=\"M%c %cl8 8m0 "
	    "-8l-8 8\" stroke=\"#c00\" stroke-width=\"2\"/>\n", t, b[0] - 4,
	    b[1] - 4);
	if (!pn->inset && !pn->crowded) {
		int right = b[0] > pn->x0 + pn->w / 2;

		sv_f(sv, "<text x=\"%c\" y=\"%c\" text-anchor=\"%s\" "
		    "fill=\"#c00\">closest: t = %g, distance %g "
		    "%e r = %g</text>\n", b[0] + (right ? -8 : 8), b[1] + 16,
		    right ? "end" : "start", t, dist, dist > r ? ">" : "=", r);
	}
}

/* ------------------------------------------------------------------ */
/* Panels */

/* What a primitive draws in a panel, the part under the ray. */
typedef void draw_fn(struct svg *sv, const struct panel *pn, const void *ctx);

struct figure {
	struct view v;
	struct bbox prim;	/* the primitive (n = 0: unbounded) */
	struct bbox all;	/* with the origin, hits, closest approach */
	draw_fn *draw;
	const void *ctx;
	const char *title;
	int ray;		/* draw the ray and the hits */
};

static void
panel_body(struct svg *sv, struct panel *pn, const struct figure *f)
{
	int id = ++sv->clip;

	sv_f(sv, "<clipPath id=\"c%d\"><rect x=\"%c\" y=\"%c\" width=\"%c\" "
	    "height=\"%c\"/></clipPath>\n<g clip-path=\"url(#c%d)\">\n", id,
	    pn->x0, pn->y0, pn->w, pn->h, id);
	sv_f(sv, "<rect x=\"%c\" y=\"%c\" width=\"%c\" height=\"%c\" "
	    "fill=\"%s\" stroke=\"#888\"/>\n", pn->x0, pn->y0, pn->w, pn->h,
	    pn->inset ? "#f4f4f4" : "#fff");
	f->draw(sv, pn, f->ctx);
	if (f->ray) {
		draw_ray(sv, pn);
		draw_hits(sv, pn);
	}
	sv_f(sv, "</g>\n");
}

/*
 * The figure in the panel at (x0, y0), w by h; with an inset at its
 * lower right when the primitive comes out smaller than SMALL pixels.
 */
static void
panel(struct svg *sv, const struct figure *f, double x0, double y0, double w,
    double h)
{
	struct panel pn, in;
	struct bbox all = f->all;

	memset(&pn, 0, sizeof pn);
	pn.x0 = x0;
	pn.y0 = y0;
	pn.w = w;
	pn.h = h;
	pn.v = f->v;
	bb_union(&all, &f->prim);
	fit(&pn, &all);
	pn.crowded = f->prim.n && bb_size(&f->prim) * pn.s < SMALL;
	panel_body(sv, &pn, f);
	sv_f(sv, "<text x=\"%c\" y=\"%c\" font-weight=\"bold\">%e</text>\n",
	    x0 + 8, y0 + 16, f->title);
	if (!pn.crowded)
		return;
	note(sv, "scale broken: the %s is under %g pixels at the scale that "
	    "shows the origin; the inset shows it at its own scale",
	    prim_title(sv->ex), SMALL);
	in = pn;
	in.inset = 1;
	in.crowded = 0;
	in.w = w * 0.42;
	in.h = h * 0.42;
	in.x0 = x0 + w - in.w - 6;
	in.y0 = y0 + h - in.h - 6;
	all = f->prim;
	bb_hits(&all, &f->v, sv->ex);
	fit(&in, &all);
	panel_body(sv, &in, f);
	sv_f(sv, "<text x=\"%c\" y=\"%c\" font-size=\"10\">inset: 1 px = %g"
	    "</text>\n", in.x0 + 4, in.y0 + 12, 1 / in.s);
}

/* One panel alone, or panels two to a row. */
static void
panels(struct svg *sv, const struct figure *f, int nf)
{
	int i;

	assert(nf >= 1);
	if (nf == 1) {
		panel(sv, f, 0, sv->y, PW, PH);
		sv->y += PH;
		return;
	}
	for (i = 0; i < nf; i++)
		panel(sv, &f[i], (i % 2) * PW2, sv->y + (i / 2) * PH2, PW2,
		    PH2);
	sv->y += ((nf + 1) / 2) * PH2;
}

static void
figure_init(struct figure *f, draw_fn *draw, const void *ctx,
    const char *title)
{
	memset(f, 0, sizeof *f);
	f->draw = draw;
	f->ctx = ctx;
	f->title = title;
	f->ray = 1;
}

/* The origin and the hits into f->all. */
static void
figure_ray(struct figure *f, const struct exercise *ex)
{
	bb_point(&f->all, &f->v, ex->ray.o);
	bb_hits(&f->all, &f->v, ex);
}

/* The xy plane of a 2D exercise. */
static void
view_2d(struct view *v)
{
	view_axes(v, 0, 1);
}

/* ------------------------------------------------------------------ */
/* sphere: the cross-section through the ray and the centre */

struct sphere_ctx {
	const struct exercise *ex;
	double q[3], tq, dist;	/* a miss: the closest approach */
};

static void
draw_sphere(struct svg *sv, const struct panel *pn, const void *vctx)
{
	const struct sphere_ctx *cx = vctx;
	const rc_sphere *s = &cx->ex->g.sphere;
	double c[2];

	to_px(pn, s->c, c);
	sv_f(sv, "<circle class=\"primitive\" cx=\"%c\" cy=\"%c\" r=\"%c\" "
	    "fill=\"#eef\" stroke=\"#225\" stroke-width=\"1.5\"/>\n", c[0],
	    c[1], fmax(s->r * pn->s, 1.5));
	point_mark(sv, pn, s->c, "c", "center");
	if (cx->ex->res.nhits == 0)
		draw_closest(sv, pn, s->c, cx->q, cx->tq, cx->dist, s->r);
}

void
svg_sphere(const struct exercise *ex, struct svg *sv)
{
	struct sphere_ctx cx;
	struct figure f;
	double u[3], w[3], uv[2];
	int i;

	memset(&cx, 0, sizeof cx);
	cx.ex = ex;
	figure_init(&f, draw_sphere, &cx, ex->dim == 2 ? "the xy plane" :
	    "the plane through o spanned by d and c - o (true scale)");
	if (ex->dim == 2)
		view_2d(&f.v);
	else {
		for (i = 0; i < 3; i++)
			w[i] = ex->g.sphere.c[i] - ex->ray.o[i];
		(void)unit3(ex->ray.d, u);
		view_make(&f.v, ex->ray.o, u, w);
	}
	project(&f.v, ex->g.sphere.c, uv);
	bb_circle(&f.prim, uv, ex->g.sphere.r);
	figure_ray(&f, ex);
	if (ex->res.nhits == 0) {
		closest(&ex->ray, ex->g.sphere.c, &cx.tq, cx.q);
		for (i = 0; i < 3; i++)
			w[i] = cx.q[i] - ex->g.sphere.c[i];
		cx.dist = sqrt(dot3(w, w));
		bb_point(&f.all, &f.v, cx.q);
	}
	panels(sv, &f, 1);
}

/* ------------------------------------------------------------------ */
/* plane: the line in 2D, edge-on in 3D; the triangle's plane */

/*
 * The plane n.p = k (k = D, or n.p of the point given) where it meets
 * the view plane: the line n2.x = k - n.q0 of view coordinates, with
 * n2 the normal's projection.
 */
static void
draw_plane_line(struct svg *sv, const struct panel *pn, const double *n,
    double k, const char *attrs)
{
	double n2[2], l2, x0[2], dir[2];

	project_dir(&pn->v, n, n2);
	l2 = n2[0] * n2[0] + n2[1] * n2[1];
	if (!(l2 > 0))
		return;
	k -= dot3(n, pn->v.q0);
	x0[0] = n2[0] * k / l2;
	x0[1] = n2[1] * k / l2;
	dir[0] = -n2[1];
	dir[1] = n2[0];
	draw_line(sv, pn, x0, dir, attrs);
}

static double
plane_k(const rc_plane *pl)
{
	return pl->has_point ? dot3(pl->n, pl->p) : pl->D;
}

static void
draw_plane(struct svg *sv, const struct panel *pn, const void *vctx)
{
	const struct exercise *ex = vctx;

	draw_plane_line(sv, pn, ex->g.plane.n, plane_k(&ex->g.plane),
	    "class=\"primitive\" stroke=\"#225\" stroke-width=\"2\"");
	if (ex->g.plane.has_point)
		point_mark(sv, pn, ex->g.plane.p, "p", "point");
}

/* The edge-on view of the plane with unit normal nu through o: the
   normal points up, the ray's direction across it to the right. */
static void
view_edge_on(struct view *v, const rc_ray *ray, const double *nu)
{
	double u[3];

	view_make(v, ray->o, nu, ray->d);
	/* view_make gave e1 = n, e2 = d across n: swap, so that n is up */
	memcpy(u, v->e1, sizeof u);
	memcpy(v->e1, v->e2, sizeof u);
	memcpy(v->e2, u, sizeof u);
}

/* The foot of the perpendicular from o to the plane n.p = k into q. */
static void
plane_foot(const rc_ray *ray, const double *n, double k, double *q)
{
	double s = (k - dot3(n, ray->o)) / dot3(n, n);
	int i;

	for (i = 0; i < 3; i++)
		q[i] = ray->o[i] + s * n[i];
}

/* |a - b|, scaled so that it neither overflows nor underflows */
static double
dist3(const double *a, const double *b)
{
	double v[3];
	int i;

	for (i = 0; i < 3; i++)
		v[i] = a[i] - b[i];
	return hypot(hypot(v[0], v[1]), v[2]);
}

/* The plane's own view: the foot of o, P, and the ray's shadow between. */
struct plane_ctx {
	const struct exercise *ex;
	double foot[3];		/* the foot of the perpendicular from o */
	const double *p;	/* P, where the line meets the plane, or NULL */
};

static void
draw_plane_flat(struct svg *sv, const struct panel *pn, const void *vctx)
{
	const struct plane_ctx *cx = vctx;
	const struct exercise *ex = cx->ex;

	if (cx->p) {
		/* the ray's shadow on the plane runs from o's foot through P */
		const rc_hit *h = &ex->res.hits[0];
		double xy[2];

		svg_segment(sv, pn, cx->foot, cx->p, "stroke=\"#c00\" "
		    "stroke-dasharray=\"4 3\"");
		/* P hollow when its t is outside the interval, as edge-on */
		to_px(pn, h->point, xy);
		sv_f(sv, "<circle class=\"hit\" data-t=\"%r\" data-x=\"%r\" "
		    "data-y=\"%r\" data-z=\"%r\" cx=\"%c\" cy=\"%c\" r=\"4\" "
		    "%s/>\n", h->t, h->point[0], h->point[1], h->point[2],
		    xy[0], xy[1], h->front ? "fill=\"#06c\"" :
		    "fill=\"#fff\" stroke=\"#06c\" stroke-width=\"2\"");
	}
	point_mark(sv, pn, cx->foot, "foot of o", "foot");
	if (ex->g.plane.has_point)
		point_mark(sv, pn, ex->g.plane.p, "p", "point");
	if (cx->p && !pn->inset) {
		double xy[2];

		to_px(pn, cx->p, xy);
		label(sv, xy[0] + 8, xy[1] + 16, "start", "P");
	}
}

/* Edge-on: the plane's line (draw_plane, on the context's exercise). */
static void
draw_plane_edge(struct svg *sv, const struct panel *pn, const void *vctx)
{
	const struct plane_ctx *cx = vctx;

	draw_plane(sv, pn, cx->ex);
}

/*
 * 3D: edge-on (the plane a line, the ray meeting it) and the plane
 * itself, centred on the foot of o with the ray's shadow as its x axis
 * (any direction in the plane when d is along n), where P lies; 2D: the
 * line in the xy plane.
 */
void
svg_plane(const struct exercise *ex, struct svg *sv)
{
	struct figure f;
	struct plane_ctx cx;
	struct svg_flat fl;
	double nu[3], q[3], e1[3], e2[3], fit[5][3], dn, L;
	int i;

	if (ex->dim == 3) {
		(void)unit3(ex->g.plane.n, nu);
		cx.ex = ex;
		plane_foot(&ex->ray, ex->g.plane.n, plane_k(&ex->g.plane),
		    cx.foot);
		cx.p = ex->res.nhits > 0 ? ex->res.hits[0].point : NULL;
		/* e1: d without its part along n, else an axis across n */
		dn = dot3(ex->ray.d, nu);
		for (i = 0; i < 3; i++)
			e1[i] = ex->ray.d[i] - dn * nu[i];
		if (!unit3(e1, e1))
			svg_in_plane(nu, e1);
		/*
		 * The plane has no size of its own: the views fit a square of
		 * it around the foot of o, as large as the largest of o's
		 * distance to the plane, P's and p's distance to the foot (1
		 * if all are 0), so that the scale is the exercise's and never
		 * "broken" by a primitive of no extent.
		 */
		L = dist3(ex->ray.o, cx.foot);
		if (cx.p)
			L = fmax(L, dist3(cx.p, cx.foot));
		if (ex->g.plane.has_point)
			L = fmax(L, dist3(ex->g.plane.p, cx.foot));
		if (!(L > 0) || !isfinite(L))
			L = 1;
		cross3(nu, e1, e2);
		for (i = 0; i < 3; i++) {
			fit[0][i] = cx.foot[i] - L * e1[i];
			fit[1][i] = cx.foot[i] + L * e1[i];
			fit[2][i] = cx.foot[i] - L * e2[i];
			fit[3][i] = cx.foot[i] + L * e2[i];
			fit[4][i] = ex->g.plane.has_point ? ex->g.plane.p[i] :
			    cx.foot[i];
		}
		memset(&fl, 0, sizeof fl);
		fl.n = ex->g.plane.n;
		fl.q0 = cx.foot;
		fl.e1 = e1;
		fl.fit = (const double (*)[3])fit;
		fl.nfit = 5;
		fl.p = cx.p;
		fl.edge = draw_plane_edge;
		fl.flat = draw_plane_flat;
		fl.ctx = &cx;
		fl.edge_title = "edge-on: the ray meets the plane";
		fl.flat_title = "the plane: P, and the foot of o";
		svg_flat_views(sv, ex, &fl);
		return;
	}
	figure_init(&f, draw_plane, ex, "the xy plane");
	view_2d(&f.v);
	figure_ray(&f, ex);
	plane_foot(&ex->ray, ex->g.plane.n, plane_k(&ex->g.plane), q);
	bb_point(&f.all, &f.v, q);
	if (ex->g.plane.has_point)
		bb_point(&f.all, &f.v, ex->g.plane.p);
	/* o + d: the direction shows even when the ray runs along the
	   plane's line (parallel, contained) */
	for (i = 0; i < 3; i++)
		q[i] = ex->ray.o[i] + ex->ray.d[i];
	bb_point(&f.all, &f.v, q);
	panels(sv, &f, 1);
}

struct tri_ctx {
	const struct exercise *ex;
	const rc_triangle *t;
	double n[3];		/* AB x AC */
	const double *p;	/* P (NULL: the ray is parallel) */
	const double *lam;	/* its lambdas for A, B, C */
	int inside;
};

/* Edge-on: the plane as a line, the triangle a thick stretch of it. */
static void
draw_tri_edge(struct svg *sv, const struct panel *pn, const void *vctx)
{
	const struct tri_ctx *cx = vctx;
	const rc_triangle *t = &cx->ex->g.tri;
	const double *v[3] = { t->A, t->B, t->C };
	double lo = INFINITY, hi = -INFINITY, xy[2], y = 0;
	int i;

	draw_plane_line(sv, pn, cx->n, dot3(cx->n, t->A), "stroke=\"#99a\" "
	    "stroke-dasharray=\"6 3\"");
	for (i = 0; i < 3; i++) {
		to_px(pn, v[i], xy);
		lo = fmin(lo, xy[0]);
		hi = fmax(hi, xy[0]);
		y = xy[1];
	}
	sv_f(sv, "<line class=\"primitive\" x1=\"%c\" y1=\"%c\" x2=\"%c\" "
	    "y2=\"%c\" stroke=\"#225\" stroke-width=\"4\"/>\n", lo, y,
	    fmax(hi, lo + 1), y);
}

/* In its own plane: the triangle, its edges' winding, P and the lines
   from P to the vertices that make the three λ regions. */
static void
draw_tri_plane(struct svg *sv, const struct panel *pn, const void *vctx)
{
	const struct tri_ctx *cx = vctx;
	const rc_triangle *t = cx->t;
	const double *v[3] = { t->A, t->B, t->C };
	static const char *const name[3] = { "A", "B", "C" };
	double xy[3][2], p[2];
	char lam[48];
	int i;

	for (i = 0; i < 3; i++)
		to_px(pn, v[i], xy[i]);
	sv_f(sv, "<path class=\"primitive\" d=\"M%c %cL%c %cL%c %cz\" "
	    "fill=\"#eef\" stroke=\"#225\" stroke-width=\"1.5\"/>\n",
	    xy[0][0], xy[0][1], xy[1][0], xy[1][1], xy[2][0], xy[2][1]);
	for (i = 0; i < 3; i++) {
		const double *a = xy[i], *b = xy[(i + 1) % 3];

		/* the winding AB, BC, CA: a head in the middle of each */
		arrow_head(sv, (a[0] + b[0]) / 2 + 4 * (b[0] - a[0]) /
		    fmax(hypot(b[0] - a[0], b[1] - a[1]), 1e-9), (a[1] + b[1]) /
		    2 + 4 * (b[1] - a[1]) / fmax(hypot(b[0] - a[0], b[1] -
		    a[1]), 1e-9), b[0] - a[0], b[1] - a[1], "#225");
		point_mark(sv, pn, v[i], name[i], "vertex");
	}
	if (cx->p == NULL)
		return;
	to_px(pn, cx->p, p);
	/*
	 * The three λ regions, shaded: λ of vertex i is the signed area of
	 * the triangle of P and the other two vertices over the whole one's,
	 * so its region is tinted in its own colour where λ >= 0 and red,
	 * paler, where λ < 0 (P beyond the edge opposite that vertex: the
	 * region then lies partly outside the triangle).
	 */
	for (i = 0; i < 3; i++) {
		static const char *const tint[3] = { "#e07b39", "#4caf50",
		    "#3b7dd8" };
		const double *b = xy[(i + 1) % 3], *c = xy[(i + 2) % 3];
		int neg = cx->lam[i] < 0;

		sv_f(sv, "<path class=\"lambda%s\" data-vertex=\"%s\" "
		    "d=\"M%c %cL%c %cL%c %cz\" fill=\"%s\" fill-opacity=\"%s\" "
		    "stroke=\"none\"/>\n", neg ? " lambda-negative" : "",
		    name[i], p[0], p[1], b[0], b[1], c[0], c[1], neg ? "#c00" :
		    tint[i], neg ? "0.12" : "0.22");
	}
	for (i = 0; i < 3; i++)
		sv_f(sv, "<line x1=\"%c\" y1=\"%c\" x2=\"%c\" y2=\"%c\" "
		    "stroke=\"#777\" stroke-dasharray=\"3 3\"/>\n", p[0], p[1],
		    xy[i][0], xy[i][1]);
	if (!pn->inset)
		for (i = 0; i < 3; i++) {
			/* λ of vertex i: the region opposite it, P and the
			   other two vertices */
			const double *b = xy[(i + 1) % 3], *c = xy[(i + 2) % 3];

			snprintf(lam, sizeof lam, "%s%s", sv->ascii ? "l" :
			    "\xce\xbb", sub(sv, i + 1));
			sv_f(sv, "<text x=\"%c\" y=\"%c\" text-anchor=\"middle\" "
			    "font-size=\"10\" fill=\"#555\">%e = %g</text>\n",
			    (p[0] + b[0] + c[0]) / 3, (p[1] + b[1] + c[1]) / 3,
			    lam, cx->lam[i]);
		}
	if (!cx->inside)
		sv_f(sv, "<path class=\"p-outside\" d=\"M%c %cl8 8m0 -8l-8 8\" "
		    "stroke=\"#c00\" stroke-width=\"2\"/>\n", p[0] - 4, p[1] - 4);
	if (!pn->inset)
		label(sv, p[0] + 8, p[1] + 16, "start", cx->inside ? "P (inside)"
		    : "P (outside: a lambda < 0)");
}

/* the triangle's plane: only P (a hit) is drawn of the ray there */
static void
draw_tri_plane_hits(struct svg *sv, const struct panel *pn,
    const void *vctx)
{
	const struct tri_ctx *cx = vctx;
	double xy[2];
	const rc_hit *h;

	draw_tri_plane(sv, pn, vctx);
	if (cx->ex->res.nhits == 0)
		return;
	h = &cx->ex->res.hits[0];
	to_px(pn, h->point, xy);
	sv_f(sv, "<circle class=\"hit\" data-t=\"%r\" data-x=\"%r\" "
	    "data-y=\"%r\" data-z=\"%r\" cx=\"%c\" cy=\"%c\" r=\"4\" "
	    "fill=\"#06c\"/>\n", h->t, h->point[0], h->point[1], h->point[2],
	    xy[0], xy[1]);
}

void
svg_triangle(const struct exercise *ex, struct svg *sv)
{
	struct tri_ctx cx;
	struct figure f[2];
	const rc_triangle *t = &ex->g.tri;
	double ab[3], ac[3], nu[3], e1[3], e2[3];
	int i;

	memset(&cx, 0, sizeof cx);
	cx.ex = ex;
	cx.t = t;
	if (ex->res.kase != RC_CASE_PARALLEL) {
		cx.p = ex->res.steps.triangle.p;
		cx.lam = ex->res.steps.triangle.bary;
		cx.inside = ex->res.nhits > 0;
	}
	for (i = 0; i < 3; i++) {
		ab[i] = t->B[i] - t->A[i];
		ac[i] = t->C[i] - t->A[i];
	}
	cross3(ab, ac, cx.n);
	(void)unit3(cx.n, nu);
	figure_init(&f[0], draw_tri_edge, &cx, "edge-on: the ray meets the "
	    "plane");
	view_edge_on(&f[0].v, &ex->ray, nu);
	figure_init(&f[1], draw_tri_plane_hits, &cx, "the triangle's plane");
	f[1].ray = 0;
	(void)unit3(ab, e1);
	cross3(nu, e1, e2);
	memcpy(f[1].v.q0, t->A, sizeof f[1].v.q0);
	memcpy(f[1].v.e1, e1, sizeof e1);
	memcpy(f[1].v.e2, e2, sizeof e2);
	for (i = 0; i < 2; i++) {
		bb_point(&f[i].prim, &f[i].v, t->A);
		bb_point(&f[i].prim, &f[i].v, t->B);
		bb_point(&f[i].prim, &f[i].v, t->C);
		if (ex->res.kase != RC_CASE_PARALLEL)
			bb_point(&f[i].all, &f[i].v, ex->res.steps.triangle.p);
	}
	figure_ray(&f[0], ex);
	panels(sv, f, 2);
}

/* ------------------------------------------------------------------ */
/* box: three orthographic views (one in 2D), the slabs marked */

static const char *const axis_name[3] = { "x", "y", "z" };
static const char *const axis_color[3] = { "#d62728", "#2ca02c", "#1f77b4" };

struct box_ctx {
	const struct exercise *ex;
	int ax[2];		/* the view's axes */
};

/*
 * In the view of axes i, j: the slabs of i and j as light bands, the
 * box as their overlap, and on the ray each slab's [t_near, t_far] as a
 * band of its colour beside the line.
 */
static void
draw_box(struct svg *sv, const struct panel *pn, const void *vctx)
{
	const struct box_ctx *cx = vctx;
	const struct exercise *ex = cx->ex;
	const rc_box *b = &ex->g.box;
	const rc_box_steps *st = &ex->res.steps.box;
	double lo[2], hi[2], uv[2], o[2], d[2], p0[2], p1[2], l;
	int k;

	for (k = 0; k < 2; k++) {
		lo[k] = b->min[cx->ax[k]];
		hi[k] = b->max[cx->ax[k]];
	}
	/* the bands: u in [lo0, hi0] and v in [lo1, hi1] */
	sv_f(sv, "<rect x=\"%c\" y=\"%c\" width=\"%c\" height=\"%c\" "
	    "fill=\"%s\" fill-opacity=\"0.08\"/>\n", px(pn, lo[0]), pn->y0,
	    px(pn, hi[0]) - px(pn, lo[0]), pn->h, axis_color[cx->ax[0]]);
	sv_f(sv, "<rect x=\"%c\" y=\"%c\" width=\"%c\" height=\"%c\" "
	    "fill=\"%s\" fill-opacity=\"0.08\"/>\n", pn->x0, py(pn, hi[1]),
	    pn->w, py(pn, lo[1]) - py(pn, hi[1]), axis_color[cx->ax[1]]);
	sv_f(sv, "<rect class=\"primitive\" x=\"%c\" y=\"%c\" width=\"%c\" "
	    "height=\"%c\" fill=\"#eef\" fill-opacity=\"0.6\" stroke=\"#225\" "
	    "stroke-width=\"1.5\"/>\n", px(pn, lo[0]), py(pn, hi[1]),
	    fmax(px(pn, hi[0]) - px(pn, lo[0]), 1.5),
	    fmax(py(pn, lo[1]) - py(pn, hi[1]), 1.5));
	/* each slab's interval on the ray, offset to its own side */
	to_px(pn, ex->ray.o, o);
	project_dir(&pn->v, ex->ray.d, uv);
	d[0] = uv[0] * pn->s;
	d[1] = -uv[1] * pn->s;
	if (!((l = hypot(d[0], d[1])) > 0) || ex->res.nhits == 0 ||
	    st->tmin > st->tmax)
		goto names;
	for (k = 0; k < 2; k++) {
		const rc_slab *sl = &st->slab[cx->ax[k]];
		double a = sl->t_near, z = sl->t_far, off = k ? -5 : 5, ta, tb;

		if (isnan(a) || isnan(z) || !clip_line(pn, o, d, &ta, &tb))
			continue;
		a = fmax(a, ta);
		z = fmin(z, tb);
		if (!(a < z))
			continue;
		p0[0] = o[0] + a * d[0] - off * d[1] / l;
		p0[1] = o[1] + a * d[1] + off * d[0] / l;
		p1[0] = o[0] + z * d[0] - off * d[1] / l;
		p1[1] = o[1] + z * d[1] + off * d[0] / l;
		sv_f(sv, "<line class=\"slab\" data-axis=\"%s\" x1=\"%c\" "
		    "y1=\"%c\" x2=\"%c\" y2=\"%c\" stroke=\"%s\" "
		    "stroke-width=\"4\" stroke-opacity=\"0.7\"/>\n",
		    axis_name[cx->ax[k]], p0[0], p0[1], p1[0], p1[1],
		    axis_color[cx->ax[k]]);
	}
names:
	if (pn->inset)
		return;
	for (k = 0; k < 2; k++)
		sv_f(sv, "<text x=\"%c\" y=\"%c\" fill=\"%s\">%s slab</text>\n",
		    pn->x0 + pn->w - 60, pn->y0 + pn->h - 24 + 14 * k,
		    axis_color[cx->ax[k]], axis_name[cx->ax[k]]);
}

void
svg_box(const struct exercise *ex, struct svg *sv)
{
	static const int pairs[3][2] = { { 0, 1 }, { 0, 2 }, { 1, 2 } };
	static const char *const titles[3] = { "xy (seen along z)",
		"xz (seen along y)", "yz (seen along x)" };
	struct box_ctx cx[3];
	struct figure f[3];
	int i, nf = ex->dim == 2 ? 1 : 3;

	for (i = 0; i < nf; i++) {
		cx[i].ex = ex;
		cx[i].ax[0] = pairs[i][0];
		cx[i].ax[1] = pairs[i][1];
		figure_init(&f[i], draw_box, &cx[i], ex->dim == 2 ?
		    "the xy plane" : titles[i]);
		view_axes(&f[i].v, pairs[i][0], pairs[i][1]);
		bb_point(&f[i].prim, &f[i].v, ex->g.box.min);
		bb_point(&f[i].prim, &f[i].v, ex->g.box.max);
		figure_ray(&f[i], ex);
	}
	panels(sv, f, nf);
}

/* ------------------------------------------------------------------ */
/* cylinder: along the axis (a circle), and from the side */

struct cyl_ctx {
	const struct exercise *ex;
	double w[3];		/* unit axis */
	double q[3], tq, dist;	/* a miss: closest approach to the axis */
	int have_q;
};

static void
draw_cyl_axis(struct svg *sv, const struct panel *pn, const void *vctx)
{
	const struct cyl_ctx *cx = vctx;
	const rc_cylinder *cy = &cx->ex->g.cyl;
	double c[2], a[3];
	int i;

	to_px(pn, cy->c, c);
	sv_f(sv, "<circle class=\"primitive\" cx=\"%c\" cy=\"%c\" r=\"%c\" "
	    "fill=\"#eef\" stroke=\"#225\" stroke-width=\"1.5\"/>\n", c[0],
	    c[1], fmax(cy->r * pn->s, 1.5));
	point_mark(sv, pn, cy->c, "axis", "center");
	if (cx->have_q) {
		/* the axis' point nearest to q: it projects onto c */
		double s = 0;

		for (i = 0; i < 3; i++)
			s += (cx->q[i] - cy->c[i]) * cx->w[i];
		for (i = 0; i < 3; i++)
			a[i] = cy->c[i] + s * cx->w[i];
		draw_closest(sv, pn, a, cx->q, cx->tq, cx->dist, cy->r);
	}
}

static void
draw_cyl_side(struct svg *sv, const struct panel *pn, const void *vctx)
{
	const struct cyl_ctx *cx = vctx;
	const rc_cylinder *cy = &cx->ex->g.cyl;
	double c[2], dir[2] = { 0, 1 }, uv[2];

	project(&pn->v, cy->c, uv);
	if (cy->h > 0) {
		double x0, y0, x1, y1;

		to_px(pn, cy->c, c);
		x0 = c[0] - cy->r * pn->s;
		y0 = c[1] - cy->h * pn->s;
		x1 = x0 + fmax(2 * cy->r * pn->s, 1.5);
		y1 = y0 + fmax(cy->h * pn->s, 1.5);
		/* open (caps=no): the wall solid, the missing caps dashed */
		sv_f(sv, "<rect class=\"primitive\" x=\"%c\" y=\"%c\" "
		    "width=\"%c\" height=\"%c\" fill=\"#eef\" stroke=\"%s\" "
		    "stroke-width=\"1.5\"/>\n", x0, y0, x1 - x0, y1 - y0,
		    cy->open ? "none" : "#225");
		if (cy->open)
			sv_f(sv, "<path d=\"M%c %cV%cM%c %cV%c\" stroke=\"#225\" "
			    "stroke-width=\"1.5\"/>\n<path d=\"M%c %cH%cM%c %cH%c\" "
			    "stroke=\"#225\" stroke-dasharray=\"4 3\"/>\n", x0, y0,
			    y1, x1, y0, y1, x0, y0, x1, x0, y1, x1);
		if (!pn->inset)
			sv_f(sv, "<text x=\"%c\" y=\"%c\" text-anchor=\"end\">"
			    "h = %g</text>\n", c[0] - cy->r * pn->s - 6,
			    c[1] - cy->h * pn->s / 2, cy->h);
		return;
	}
	uv[0] -= cy->r;
	draw_line(sv, pn, uv, dir, "class=\"primitive\" stroke=\"#225\" "
	    "stroke-width=\"1.5\"");
	uv[0] += 2 * cy->r;
	draw_line(sv, pn, uv, dir, "stroke=\"#225\" stroke-width=\"1.5\"");
}

void
svg_cylinder(const struct exercise *ex, struct svg *sv)
{
	const rc_cylinder *cy = &ex->g.cyl;
	struct cyl_ctx cx;
	struct figure f[2];
	double e1[3], e2[3], top[3], f3[3], dp[3], uv[2], t;
	int i;

	memset(&cx, 0, sizeof cx);
	cx.ex = ex;
	(void)unit3(cy->axis, cx.w);
	/* along the axis, looking down it: e1 x e2 = w, towards the eye */
	perp3(cx.w, e1);
	cross3(cx.w, e1, e2);
	figure_init(&f[0], draw_cyl_axis, &cx, "along the axis");
	memcpy(f[0].v.q0, cy->c, sizeof e1);
	memcpy(f[0].v.e1, e1, sizeof e1);
	memcpy(f[0].v.e2, e2, sizeof e2);
	/* from the side: the axis up, d's part across it to the right */
	figure_init(&f[1], draw_cyl_side, &cx, cy->h > 0 && cy->open ?
	    "from the side, across d (h; open, no caps)" : cy->h > 0 ?
	    "from the side, across d (h and the caps)" : "from the side, "
	    "across d");
	view_make(&f[1].v, cy->c, cx.w, ex->ray.d);
	memcpy(e1, f[1].v.e1, sizeof e1);
	memcpy(f[1].v.e1, f[1].v.e2, sizeof e1);
	memcpy(f[1].v.e2, e1, sizeof e1);
	project(&f[0].v, cy->c, uv);
	bb_circle(&f[0].prim, uv, cy->r);
	project(&f[1].v, cy->c, uv);
	bb_add(&f[1].prim, uv[0] - cy->r, uv[1]);
	for (i = 0; i < 3; i++)
		top[i] = cy->c[i] + cy->h * cx.w[i];
	project(&f[1].v, top, uv);
	bb_add(&f[1].prim, uv[0] + cy->r, uv[1]);
	for (i = 0; i < 2; i++)
		figure_ray(&f[i], ex);
	/* a miss of the side: the line's closest approach to the axis */
	if (ex->res.nhits == 0 && ex->res.kase != RC_CASE_PARALLEL) {
		double dd, fd;

		for (i = 0; i < 3; i++)
			f3[i] = cy->c[i] - ex->ray.o[i];
		fd = dot3(f3, cx.w);
		dd = dot3(ex->ray.d, cx.w);
		for (i = 0; i < 3; i++) {
			f3[i] -= fd * cx.w[i];
			dp[i] = ex->ray.d[i] - dd * cx.w[i];
		}
		t = dot3(f3, dp) / dot3(dp, dp);
		for (i = 0; i < 3; i++) {
			cx.q[i] = ex->ray.o[i] + t * ex->ray.d[i];
			f3[i] = t * dp[i] - f3[i];
		}
		cx.tq = t;
		cx.dist = sqrt(dot3(f3, f3));
		cx.have_q = 1;
		for (i = 0; i < 2; i++)
			bb_point(&f[i].all, &f[i].v, cx.q);
	}
	panels(sv, f, 2);
}

/* ------------------------------------------------------------------ */
/* barycentric: the triangle, p and the three λ regions */

static void
draw_bary(struct svg *sv, const struct panel *pn, const void *vctx)
{
	const struct tri_ctx *cx = vctx;
	const struct exercise *ex = cx->ex;
	double xy[2];

	draw_tri_plane(sv, pn, cx);
	to_px(pn, ex->p, xy);
	sv_f(sv, "<circle class=\"point\" data-x=\"%r\" data-y=\"%r\" "
	    "data-l1=\"%r\" data-l2=\"%r\" data-l3=\"%r\" cx=\"%c\" "
	    "cy=\"%c\" r=\"4\" fill=\"%s\" stroke=\"#06c\"/>\n", ex->p[0],
	    ex->p[1], ex->bres.lambda[0], ex->bres.lambda[1],
	    ex->bres.lambda[2], xy[0], xy[1], ex->bres.inside ? "#06c" :
	    "#fff");
}

void
svg_bary(const struct exercise *ex, struct svg *sv)
{
	struct figure f;
	struct tri_ctx cx;

	memset(&cx, 0, sizeof cx);
	cx.ex = ex;
	cx.t = &ex->g.tri;
	cx.p = ex->p;
	cx.lam = ex->bres.lambda;
	cx.inside = ex->bres.inside;
	figure_init(&f, draw_bary, &cx, "the xy plane");
	f.ray = 0;
	view_2d(&f.v);
	bb_point(&f.prim, &f.v, ex->g.tri.A);
	bb_point(&f.prim, &f.v, ex->g.tri.B);
	bb_point(&f.prim, &f.v, ex->g.tri.C);
	bb_point(&f.all, &f.v, ex->p);
	panels(sv, &f, 1);
}

/* ------------------------------------------------------------------ */
/* The document */

/* The legend: the exercise as typed, the answer, the notes. */
static void
legend(const struct svg *sv, struct svg *tmp0, double *y)
{
	const struct exercise *ex = sv->ex;
	const struct pdef *pd = prims[ex->prim]->params;
	struct svg *tmp = tmp0;
	int i;

	sv_f(tmp, "<text x=\"8\" y=\"%c\" font-weight=\"bold\">raycalc %e",
	    *y, prims[ex->prim]->name);
	for (i = 0; pd[i].name; i++)
		if (ex->input.pv[i].word)
			sv_f(tmp, " %e", ex->input.pv[i].word);
	sv_f(tmp, "</text>\n");
	*y += 18;
	if (prims[ex->prim]->kernel == NULL)	/* no ray: barycentric */
		sv_f(tmp, "<text x=\"8\" y=\"%c\">%s: %s1 = %a, %s2 = %a, "
		    "%s3 = %a</text>\n", *y, ex->bres.inside ? "inside" :
		    "outside", sv->ascii ? "l" : "\xce\xbb", ex->bres.lambda[0],
		    sv->ascii ? "l" : "\xce\xbb", ex->bres.lambda[1], sv->ascii ?
		    "l" : "\xce\xbb", ex->bres.lambda[2]);
	else if (ex->res.hit) {
		const rc_hit *h = &ex->res.hits[ex->res.nearest];

		sv_f(tmp, "<text x=\"8\" y=\"%c\">hit: t = %a at (%a, %a", *y,
		    h->t, h->point[0], h->point[1]);
		if (ex->dim == 3)
			sv_f(tmp, ", %a", h->point[2]);
		sv_f(tmp, ")</text>\n");
	} else
		sv_f(tmp, "<text x=\"8\" y=\"%c\">miss: %s</text>\n", *y,
		    ex->res.nhits ? "no intersection with t in the ray's "
		    "interval" : "the line does not meet the primitive");
	*y += 18;
	if (prims[ex->prim]->kernel != NULL) {
		sv_f(tmp, "<text x=\"8\" y=\"%c\" font-size=\"10\" "
		    "fill=\"#555\">red: the ray, dashed outside [tmin, tmax] "
		    "(behind o); blue: hits (hollow: not counted); green: "
		    "unit normals (not to scale)</text>\n", *y);
		*y += 16;
	}
	for (i = 0; i < sv->nnotes; i++) {
		sv_f(tmp, "<text x=\"8\" y=\"%c\" font-size=\"10\" "
		    "fill=\"#c00\">note: %e</text>\n", *y, sv->notes[i]);
		*y += 16;
	}
}

/* The picture into fp; -1 on a write or allocation error. */
static int
svg_emit(const struct exercise *ex, const struct opts *op, FILE *fp)
{
	struct svg sv, leg;
	double y = 22;
	int bad;

	memset(&sv, 0, sizeof sv);
	sv.ex = ex;
	sv.ascii = op->ascii;
	sv.digits = op->digits;
	prims[ex->prim]->svg(ex, &sv);
	/* the legend last: the drawing's notes go into it */
	memset(&leg, 0, sizeof leg);
	leg.ex = ex;
	leg.ascii = sv.ascii;
	leg.digits = sv.digits;
	legend(&sv, &leg, &y);
	fprintf(fp, "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
	    "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" "
	    "width=\"%d\" height=\"%d\" font-family=\"sans-serif\" "
	    "font-size=\"12\">\n<rect width=\"100%%\" height=\"100%%\" "
	    "fill=\"#fff\"/>\n", (int)CW, (int)(y + sv.y + 4));
	if (leg.buf)
		fputs(leg.buf, fp);
	fprintf(fp, "<g transform=\"translate(0,%d)\">\n", (int)y);
	if (sv.buf)
		fputs(sv.buf, fp);
	fputs("</g>\n</svg>\n", fp);
	bad = sv.oom || leg.oom;
	free(sv.buf);
	free(leg.buf);
	return bad ? -1 : 0;
}

int
svg_write(const struct exercise *ex, const struct opts *op, const char *path,
    char *err, size_t n)
{
	char *tmp;
	size_t len = strlen(path);
	mode_t um;
	FILE *fp;
	int fd, e;

	assert(path && *path);
	assert(prims[ex->prim]->svg != NULL);
	if (strcmp(path, "-") == 0) {
		if (svg_emit(ex, op, stdout) != 0)
			return cli_fail(err, n, "--svg=-: out of memory");
		return 0;
	}
	if ((tmp = malloc(len + 8)) == NULL)
		return cli_fail(err, n, "--svg=%.*s: out of memory", WCUT(path));
	memcpy(tmp, path, len);
	memcpy(tmp + len, ".XXXXXX", 8);
	if ((fd = mkstemp(tmp)) < 0 || (fp = fdopen(fd, "w")) == NULL) {
		e = errno;
		if (fd >= 0) {
			close(fd);
			unlink(tmp);
		}
		free(tmp);
		return cli_fail(err, n, "--svg=%.*s: cannot create: %s",
		    WCUT(path), strerror(e));
	}
	/* mkstemp makes the file 0600: a picture is as readable as any
	   file the user makes */
	um = umask(0);
	umask(um);
	(void)fchmod(fd, 0666 & ~um);
	e = svg_emit(ex, op, fp);
	if (fflush(fp) != 0 || ferror(fp))
		e = -1;
	if (fclose(fp) != 0)
		e = -1;
	if (e == 0 && rename(tmp, path) != 0)
		e = -1;
	if (e != 0) {
		e = errno;
		unlink(tmp);
		free(tmp);
		return cli_fail(err, n, "--svg=%.*s: cannot write: %s",
		    WCUT(path), e ? strerror(e) : "out of memory");
	}
	free(tmp);
	return 0;
}

/* ------------------------------------------------------------------ */
/*
 * For a primitive's own file (svg.h): the two views of a flat
 * primitive, as the triangle has them, and the pieces to draw in them.
 */

void
svg_printf(struct svg *sv, const char *fmt, ...)
{
	va_list ap;

	va_start(ap, fmt);
	sv_vf(sv, fmt, ap);
	va_end(ap);
}

void
svg_to_px(const struct panel *pn, const double *p, double *xy)
{
	to_px(pn, p, xy);
}

double
svg_scale(const struct panel *pn)
{
	return pn->s;
}

int
svg_inset(const struct panel *pn)
{
	return pn->inset;
}

void
svg_mark(struct svg *sv, const struct panel *pn, const double *p,
    const char *name, const char *cls)
{
	point_mark(sv, pn, p, name, cls);
}

void
svg_label(struct svg *sv, double x, double y, const char *anchor,
    const char *text)
{
	label(sv, x, y, anchor, text);
}

void
svg_plane_line(struct svg *sv, const struct panel *pn, const double *n,
    double k, const char *attrs)
{
	draw_plane_line(sv, pn, n, k, attrs);
}

/*
 * Edge-on (the normal up, d across it to the right: the ray and its
 * hits drawn) and in the plane (centred on fl->q0, with fl->e1 and
 * n x e1 as its axes; only the hits of the ray), each fitted to the
 * points fl->fit and the hits, and fl->p in the plane's view.
 */
void
svg_flat_views(struct svg *sv, const struct exercise *ex,
    const struct svg_flat *fl)
{
	struct figure f[2];
	double nu[3], e2[3];
	int i, j;

	assert(fl->nfit >= 1);
	(void)unit3(fl->n, nu);
	figure_init(&f[0], fl->edge, fl->ctx, fl->edge_title);
	view_edge_on(&f[0].v, &ex->ray, nu);
	figure_init(&f[1], fl->flat, fl->ctx, fl->flat_title);
	f[1].ray = 0;
	cross3(nu, fl->e1, e2);
	memcpy(f[1].v.q0, fl->q0, sizeof f[1].v.q0);
	memcpy(f[1].v.e1, fl->e1, sizeof f[1].v.e1);
	memcpy(f[1].v.e2, e2, sizeof e2);
	for (i = 0; i < 2; i++) {
		for (j = 0; j < fl->nfit; j++)
			bb_point(&f[i].prim, &f[i].v, fl->fit[j]);
		if (fl->p)
			bb_point(&f[i].all, &f[i].v, fl->p);
	}
	figure_ray(&f[0], ex);
	panels(sv, f, 2);
}

/* ------------------------------------------------------------------ */
/*
 * More pieces for a primitive's own file (svg.h): a label beside a
 * point, polygons and segments, the cross of a point beyond the
 * primitive, a flat primitive edge-on and the dot of its hit.
 */

void
svg_in_plane(const double *nu, double *u)
{
	double l;
	int k = 0, i;

	for (i = 1; i < 3; i++)
		if (fabs(nu[i]) < fabs(nu[k]))
			k = i;
	for (i = 0; i < 3; i++)
		u[i] = (i == k) - nu[k] * nu[i];
	l = sqrt(dot3(u, u));
	for (i = 0; i < 3; i++)
		u[i] /= l;
}

int
svg_ascii(const struct svg *sv)
{
	return sv->ascii;
}




void
svg_label_at(struct svg *sv, const struct panel *pn, const double *p,
    double dx, double dy, const char *anchor, const char *text)
{
	double xy[2];

	if (pn->inset)
		return;
	to_px(pn, p, xy);
	label(sv, xy[0] + dx, xy[1] + dy, anchor, text);
}

void
svg_polygon(struct svg *sv, const struct panel *pn, const double (*p)[3],
    int n, const char *attrs)
{
	double xy[2];
	int i;

	assert(n >= 2);
	sv_f(sv, "<path %s d=\"", attrs);
	for (i = 0; i < n; i++) {
		to_px(pn, p[i], xy);
		sv_f(sv, "%s%c %c", i ? "L" : "M", xy[0], xy[1]);
	}
	sv_f(sv, "z\"/>\n");
}

void
svg_segment(struct svg *sv, const struct panel *pn, const double *a,
    const double *b, const char *attrs)
{
	double p[2], q[2];

	to_px(pn, a, p);
	to_px(pn, b, q);
	sv_f(sv, "<line %s x1=\"%c\" y1=\"%c\" x2=\"%c\" y2=\"%c\"/>\n", attrs,
	    p[0], p[1], q[0], q[1]);
}

void
svg_outside_mark(struct svg *sv, const struct panel *pn, const double *p)
{
	double xy[2];

	to_px(pn, p, xy);
	sv_f(sv, "<path class=\"p-outside\" d=\"M%c %cl8 8m0 -8l-8 8\" "
	    "stroke=\"#c00\" stroke-width=\"2\"/>\n", xy[0] - 4, xy[1] - 4);
}

/* Edge-on: the plane n.p = k as a dashed line, the primitive (its
   points pts) a thick stretch of it. */
void
svg_edge_on(struct svg *sv, const struct panel *pn, const double *n,
    double k, const double (*pts)[3], int npts)
{
	double lo = INFINITY, hi = -INFINITY, xy[2], y = 0;
	int i;

	draw_plane_line(sv, pn, n, k, "stroke=\"#99a\" "
	    "stroke-dasharray=\"6 3\"");
	for (i = 0; i < npts; i++) {
		to_px(pn, pts[i], xy);
		lo = fmin(lo, xy[0]);
		hi = fmax(hi, xy[0]);
		y = xy[1];
	}
	sv_f(sv, "<line class=\"primitive\" x1=\"%c\" y1=\"%c\" x2=\"%c\" "
	    "y2=\"%c\" stroke=\"#225\" stroke-width=\"4\"/>\n", lo, y,
	    fmax(hi, lo + 1), y);
}

/* The first hit as a dot with its data-* attributes (the plane view,
   which draws no ray). */
void
svg_hit_dot(struct svg *sv, const struct panel *pn)
{
	const struct exercise *ex = sv->ex;
	const rc_hit *h;
	double xy[2];

	if (ex->res.nhits == 0)
		return;
	h = &ex->res.hits[0];
	to_px(pn, h->point, xy);
	sv_f(sv, "<circle class=\"hit\" data-t=\"%r\" data-x=\"%r\" "
	    "data-y=\"%r\" data-z=\"%r\" cx=\"%c\" cy=\"%c\" r=\"4\" "
	    "fill=\"#06c\"/>\n", h->t, h->point[0], h->point[1], h->point[2],
	    xy[0], xy[1]);
}

/*
 * A flat primitive's two views, as svg_triangle's: edge-on (the plane's
 * unit normal nu up, the ray across) with the ray and its hits, and the
 * plane itself (axes e1, e2 from q0) without the ray; pts are the
 * primitive's points that each view must show, p the point where the
 * ray meets the plane (NULL: parallel).
 */
