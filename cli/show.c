/*
 * show.c: the derivation (default output) and the --brief answer.
 *
 * The steps are the lecture notes' steps, numbered, each with its formula
 * and the value the library computed; the printing stops where the
 * exercise is decided.  Symbols are UTF-8 here and spelled out by out.c
 * under --ascii.
 */
#include <assert.h>
#include <langinfo.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "exact.h"
#include "num.h"
#include "out.h"
#include "prim.h"
#include "xround.h"

static const char *const sub[3] = { "₁", "₂", "₃" };


#define XV(f) (S->X ? &S->X->f : NULL)
#define XH(i, f) (S->X && (S->X->hits_paired || S->typed) ? \
    &S->X->hit[i].f : NULL)

/*
 * The decimal of a number into d (NUM_BUFSZ bytes): its exact value v
 * correctly rounded when v is valid (xround.h), else the double x, to
 * --digits.  One quantity is so printed the same way in every step.
 */
static size_t
dec(const struct show *S, char *d, const xs *v, double x)
{
	size_t n = S->xround && v && exact_valid(v) ?
	    xr_format(d, v, S->xdigits) : 0;

	return n ? n : num_format(d, x == 0 ? 0 : x, S->xdigits);
}

/* The decimal alone (as %g, infinities as out_num writes them). */
static void
xd(const struct show *S, const xs *v, double x)
{
	char d[NUM_BUFSZ];

	if (!isfinite(x)) {
		out_num(x);
		return;
	}
	out_raw(d, dec(S, d, v, x));
}

/* As xd, in parentheses when negative (as %p). */
static void
xd_p(const struct show *S, const xs *v, double x)
{
	char d[NUM_BUFSZ];
	size_t n;

	if (!isfinite(x)) {
		out_f("%p", x);
		return;
	}
	n = dec(S, d, v, x);
	if (d[0] == '-')
		out_c('(');
	out_raw(d, n);
	if (d[0] == '-')
		out_c(')');
}

/* r² of the radius r (as typed: its exact square rounded), as %g. */
static void
r2(const struct show *S, const struct exercise *ex, const double *r)
{
	xs sq;

	if (S->xround && S->X && exact_param_sq(ex, S->X, "r", r, &sq) == 0)
		xd(S, &sq, *r * *r);
	else
		out_num(*r * *r);
}

/* The three λs as decimals, "(l1, l2, l3)", and the line's end. */
static void
xdvec3(const struct show *S, const xs *v, const double *x)
{
	int i;

	out_c('(');
	for (i = 0; i < 3; i++) {
		out_s(i ? ", " : "");
		xd(S, v ? &v[i] : NULL, x[i]);
	}
	out_s(")\n");
}

/* A vector of decimals, "(x, y, z)" in the current dimension (as %v). */
static void
xdvec(const struct show *S, const xs *v, const double *x)
{
	int i;

	out_c('(');
	for (i = 0; i < out_dim(); i++) {
		out_s(i ? ", " : "");
		xd(S, v ? &v[i] : NULL, x[i]);
	}
	out_c(')');
}

/* v's exact form, whatever its length (e[] below only compares). */
static void
out_exact(const struct show *S, const xs *v)
{
	char *e = exact_strdup(v, S->xstyle);

	out_s(e ? e : "?");
	free(e);
}

/*
 * A value with its exact form in front when that reads differently:
 * "3/2 = 1.5" (the decimal is the same number), "5 − √6 ≈ 2.5505102572168";
 * the decimal alone when v is NULL, not exact, or spelled the same ("4").
 */
static void
xn(const struct show *S, const xs *v, double x)
{
	char e[200], d[NUM_BUFSZ];

	if (v == NULL || !exact_valid(v) || !isfinite(x)) {
		out_num(x);
		return;
	}
	dec(S, d, v, x);
	exact_str(e, sizeof e, v, S->xstyle);
	if (strcmp(e, d) != 0) {
		out_exact(S, v);
		out_s(exact_is_decimal(v, d) ? " = " : " ≈ ");
	}
	out_raw(d, strlen(d));
}

/* A vector: "(1/2, 0, −√2) ≈ (0.5, 0, -1.4142135623731)" or as %v. */
static void
xvec(const struct show *S, const xs *v, const double *x)
{
	char e[200], d[NUM_BUFSZ];
	int i, same = 1, isdec = 1, n = out_dim();

	for (i = 0; v && i < n; i++) {
		if (!exact_valid(&v[i]) || !isfinite(x[i])) {
			v = NULL;
			break;
		}
		dec(S, d, &v[i], x[i]);
		exact_str(e, sizeof e, &v[i], S->xstyle);
		if (strcmp(e, d) != 0)
			same = 0;
		if (!exact_is_decimal(&v[i], d))
			isdec = 0;
	}
	if (v && !same) {
		out_c('(');
		for (i = 0; i < n; i++) {
			out_s(i ? ", " : "");
			out_exact(S, &v[i]);
		}
		out_s(isdec ? ") = " : ") ≈ ");
	}
	xdvec(S, v, x);
}

/* Work out the exact values; --exact insists on them (nothing printed yet). */
static void
exact_setup(struct show *S, const struct exercise *ex, const struct opts *op,
    struct exact *x)
{
	const char *cs = nl_langinfo(CODESET);
	int utf8 = cs && (strcmp(cs, "UTF-8") == 0 || strcmp(cs, "utf8") == 0);

	S->X = x;
	S->xdigits = op->digits;
	S->xstyle = op->ascii || (!utf8 && !op->latex) ? XS_ASCII : XS_UTF8;
	S->typed = 0;
	S->xround = op->method == RC_METHOD_STABLE;
	S->tx = *ex;
	if (S->X == NULL)
		return;
	/* the exercise as typed is the default method's answer; another
	   method's is its own (with the note where they differ) */
	if (S->xround)
		S->typed = typed_exercise(ex, S->X, &S->tx);
}

/* The one line saying where exact arithmetic stopped, or disagrees. */
static void
exact_note(const struct show *S)
{
	if (S->X == NULL)
		return;
	/* a disagreement is claimed only from a complete run, as JSON's
	   exact_agrees is */
	if (!S->X->ok) {
		out_f("note: exact values stop here: %s; the derivation goes "
		    "on in floating point\n", S->X->why);
		return;
	}
	if (!S->X->agree && S->typed && S->X->rounded)
		out_f("note: the exercise as typed and the doubles the library "
		    "computes with disagree (%s); shown: the exercise as "
		    "typed\n", S->X->disagree);
	else if (!S->X->agree)
		out_f("note: the exact values disagree with the floating-point "
		    "ones (%s)%s\n", S->X->disagree, S->typed ?
		    "; the answer shown is the exact one" : "");
}

/*
 * The derivation's "=" columns: "     LABEL   = ", the label padded to w
 * columns as out.c prints it (so --ascii, where ² is "^2", lines up as
 * well); eq_width is the w that fits every label of a group, at least w.
 */
static size_t
eq_width(const char *const *label, int n, size_t w)
{
	int i;

	for (i = 0; i < n; i++)
		if (out_width(label[i]) + 1 > w)
			w = out_width(label[i]) + 1;
	return w;
}

static void
eq_col(const char *label, size_t w)
{
	out_s("     ");
	out_pad(label, w);
	out_s("= ");
}

/*
 * The sign of a value: its exact one when v is a valid exact value (the
 * exact engine decided it), else that of the double f.
 */
static int
xsgn(const xs *v, double f)
{
	int sg;

	if (v && exact_sign(v, &sg) == 0)
		return sg;
	return (f > 0) - (f < 0);
}

/*
 * The value of parameter name as the user typed it ("2/3", "(2/3,0,1)"
 * as "(2/3, 0, 1)"), so that the header echoes the exercise as it is
 * written; the double (v, a vector when vec) when it was not typed (a
 * default, or a scene's ray).  A word that parsed holds only the
 * characters of numbers (the U+2212 minus included), so it is safe to
 * print.
 */
static void
echo_val(const struct exercise *ex, const char *name, const double *v, int vec)
{
	int i = param_index(ex->prim, name);
	const char *w = i >= 0 ? ex->input.pv[i].word : NULL, *s, *e;
	size_t n;

	if (w == NULL || (s = strchr(w, '=')) == NULL) {
		if (vec)
			out_f("%v", v);
		else
			out_num(*v);
		return;
	}
	s++;
	if (!vec) {
		out_s(s);
		return;
	}
	if (*s == '(')
		s++;
	n = strlen(s);
	if (n > 0 && s[n - 1] == ')')
		n--;
	out_c('(');
	for (;;) {
		char part[NUM_BUFSZ];

		for (e = s; e < s + n && *e != ','; e++)
			;
		snprintf(part, sizeof part, "%.*s", (int)(e - s), s);
		out_s(part);
		if (e >= s + n)
			break;
		out_s(", ");
		n -= (size_t)(e + 1 - s);
		s = e + 1;
	}
	out_c(')');
}

/* ",  NAME = VALUE" of the header, the value as typed. */
static void
echo(const struct exercise *ex, const char *name, const double *v, int vec)
{
	out_f(",  %s = ", name);
	echo_val(ex, name, v, vec);
}

/*
 * The header's "r(t) = o + t·d,  o = ...,  d = ..." (show_ray) with the
 * words as typed, and the interval when it is not [0, inf).
 */
static void
header_ray(const struct exercise *ex)
{
	const rc_ray *ray = &ex->ray;

	out_s("r(t) = o + t·d");
	if (interval_set(ray)) {
		out_s(",  t ∈ [");
		echo_val(ex, "tmin", &ray->tmin, 0);
		out_s(", ");
		if (ray->tmax == INFINITY)
			out_s("∞)");
		else {
			echo_val(ex, "tmax", &ray->tmax, 0);
			out_s("]");
		}
	}
	echo(ex, "o", ray->o, 1);
	echo(ex, "d", ray->d, 1);
}

/*
 * What the ray does where it meets the surface, told by the sign of
 * d·n (n the unit normal at the hit): enters or leaves a solid, meets
 * the front or the back face of a plane or a triangle, or neither.
 */
enum face {
	FACE_ENTER, FACE_LEAVE, FACE_GRAZE, FACE_ALONG, FACE_ONCE,
	FACE_FRONT, FACE_BACK, FACE_IN
};

static const char *const face_words[] = {
	"d·n̂ < 0: front face, the ray enters",
	"d·n̂ > 0: back face, the ray leaves",
	("d·n̂ = 0: the ray touches the surface here (tangent), neither "
	    "entering nor leaving"),
	"d·n̂ = 0: the ray runs along the surface",
	"the ray enters and leaves at this one point",
	"d·n̂ < 0: front face (the side n̂ points to)",
	"d·n̂ > 0: back face (the side n̂ points away from)",
	"d·n̂ = 0: the ray lies in the surface, on neither face"
};

/*
 * The step after the points: the unit normal at each hit of the line
 * (the library's, formula says how it is made) and the face, face[i]
 * for hits[i].  The faces are decided by the case, not by the rounded
 * d·n: of two hits of a convex solid the first enters and the second
 * leaves, a single one is a tangent.
 */
static void
normals(const struct show *S, const struct exercise *ex, int step,
    const char *formula, const enum face *face)
{
	const rc_result *r = &ex->res;
	int i;

	out_f("%d. unit normal  %s\n", step, formula);
	for (i = 0; i < r->nhits; i++) {
		xs n[3];

		out_f("     n̂%s = ", r->nhits > 1 ? sub[i] : "");
		/* a sphere's (p - c)/r has an exact value: shown rounded, as
		   p is (the other primitives' normals are the library's) */
		if (S->xround && (prims[ex->prim]->flags & PD_EXACT_NORMAL) &&
		    XH(i, t) != NULL &&
		    exact_sphere_normal(ex, S->X, i, n) == 0)
			xvec(S, n, r->hits[i].normal);
		else
			out_f("%v", r->hits[i].normal);
		out_f("   %s\n", face_words[face[i]]);
	}
}

/* Faces of a convex solid's hits: in, out; one hit is a tangent. */
static void
solid_faces(const rc_result *r, enum face *face)
{
	face[0] = r->nhits == 1 ? FACE_GRAZE : FACE_ENTER;
	face[1] = FACE_LEAVE;
}

/*
 * An open cylinder's: each hit is one of the side's roots, and the
 * smaller root enters the infinite cylinder, the larger leaves it (one
 * root: the tangent), whichever of them the heights kept.
 */
static void
tube_faces(const struct exercise *ex, enum face *face)
{
	const rc_result *r = &ex->res;
	const rc_cylinder_steps *s = &r->steps.cylinder;
	int i;

	for (i = 0; i < r->nhits && i < 2; i++)
		face[i] = r->kase == RC_CASE_ONE ? FACE_GRAZE :
		    r->nhits == 2 ? (i == 0 ? FACE_ENTER : FACE_LEAVE) :
		    s->side_ok[0] ? FACE_ENTER : FACE_LEAVE;
}

/* A plane's or a triangle's face from the sign of d·n, sg. */
static void
flat_faces(int sg, enum face *face)
{
	face[0] = face[1] = sg < 0 ? FACE_FRONT : sg > 0 ? FACE_BACK : FACE_IN;
}

/*
 * The verdict's line, after the note that t is in units of |d| when d
 * is not a unit vector (|d| computed in floating point, shortest form
 * not 1): the distance along the ray is then |d|·t, not t.
 */
static void
hit_line(const struct show *S, const struct exercise *ex)
{
	int k = ex->res.nearest;
	const rc_hit *h = &ex->res.hits[k];
	double dd = 0, len;
	int i;

	for (i = 0; i < ex->dim; i++)
		dd += ex->ray.d[i] * ex->ray.d[i];
	len = sqrt(dd);
	if (len != 1) {
		out_f("note: |d| = %g ≠ 1: t counts in units of |d|; the "
		    "distance along the ray is |d|·t = %g·", len, len);
		xd_p(S, XH(k, t), h->t);
		out_f(" = %g\n", len * h->t);
	}
	out_s("hit: t = ");
	xd(S, XH(k, t), h->t);
	out_s(" at ");
	xdvec(S, XH(k, p[0]), h->point);
	out_s("\n");
}

/* "t₁ = 4" or, with --errors, "t₁ = 4 ± 4.4e-16"; v its exact value */
static void
show_t(const struct show *S, const char *label, const rc_hit *h,
    const struct opts *op, const xs *v)
{
	if (*label)
		out_f("%s = ", label);
	xn(S, v, h->t);
	if (op->errors)
		out_f(" ± %e", h->t_err);
}

static void
method_line(const struct show *S, const struct opts *op)
{
	if (op->method != RC_METHOD_STABLE)
		out_f("   (method: %s)", rc_method_name(op->method));
	out_s("\n");
	exact_note(S);
}

/*
 * The refinement note, when the exact values show that nothing was left
 * to rounding: a t that is exactly an end of the interval (the origin on
 * the surface, t = 0 = tmin; tmin=4 with t = 4).  The filter could not
 * certify t - tmin = 0 from its error bound, but the numbers were exact,
 * and a student who sees "4 = 4" should not read that rounding was in
 * doubt.  Says which t is on which end and returns 1; 0 (nothing said)
 * when there are no exact values or no t is exactly an end.
 */
static int
exact_on_end(const struct show *S, const struct exercise *ex)
{
	static const char *const l1[] = { "t" }, *const l2[] = { "t₁", "t₂" };
	const rc_result *r = &ex->res;
	int i, said = 0;

	/* the exercise as typed is shown (typed) even where the readings
	   disagree, and its hits are X's */
	if (S->X == NULL || !S->X->ok || !(S->X->agree || S->typed) ||
	    !(S->X->hits_paired || S->typed) || S->X->nhits != r->nhits)
		return 0;
	for (i = 0; i < r->nhits; i++) {
		int on_lo, on_hi;

		on_lo = exact_equal(&S->X->hit[i].t, &S->X->ray_lo);
		on_hi = !S->X->ray_hi_inf && exact_equal(&S->X->hit[i].t,
		    &S->X->ray_hi);
		if (!on_lo && !on_hi)
			continue;
		out_f("note: %s = %g is exactly %s = %g, an end of the "
		    "interval, which counts (tmin ≤ t ≤ tmax)\n",
		    (r->nhits == 2 ? l2 : l1)[i], r->hits[i].t,
		    on_lo ? "tmin" : "tmax", on_lo ? ex->ray.tmin : ex->ray.tmax);
		said = 1;
	}
	return said;
}

static void
flags_notes(const struct show *S, const struct exercise *ex)
{
	unsigned f = ex->res.flags;

	if (f & RC_FLAG_NONFINITE)
		out_s("note: this method produced a non-finite value "
		    "(NaN or ∞); such values are not answers\n");
	if (f & RC_FLAG_OVERFLOW)
		out_s("note: a t lies beyond the double range (|t| > "
		    "1.8e308): it is not reported as a hit\n");
	/* the kernels set it for a t against an end of the interval and
	   (cylinder) for two ts of the solid, never for the case */
	if (ex->method != RC_METHOD_STABLE || !(f & RC_FLAG_REFINED))
		return;
	if (!exact_on_end(S, ex))
		out_s("note: rounding could not tell where a t lies (against "
		    "an end of the interval, or another t): exact arithmetic "
		    "decided it\n");
}

void
show_interval(const rc_ray *ray)
{
	out_f("[%g, %g%s", ray->tmin, ray->tmax, ray->tmax == INFINITY ?
	    ")" : "]");
}

void
show_ray(const rc_ray *ray)
{
	out_s("r(t) = o + t·d,  ");
	if (interval_set(ray)) {
		out_s("t ∈ ");
		show_interval(ray);
		out_s(",  ");
	}
	out_f("o = %v,  d = %v", ray->o, ray->d);
}

/*
 * With an interval other than [0, inf): each t of the line against it,
 * as the library decided on the exact t.  A t that prints as an end of
 * the interval but is not in it lies just outside (only its rounding is
 * the end); say so, or the line would contradict itself.  labels[i]
 * names hits[i].
 */
static void
interval_step(const struct show *S, const struct exercise *ex, int step,
    const char *const *labels)
{
	const rc_result *r = &ex->res;
	int i;

	out_f("%d. in the ray's interval ", step);
	show_interval(&ex->ray);
	out_s(" (tmin ≤ t ≤ tmax):");
	for (i = 0; i < r->nhits; i++) {
		const rc_hit *h = &r->hits[i];

		out_f("   %s = ", labels[i]);
		xd(S, XH(i, t), h->t);
		out_s(h->front ? " ✓" : " ✗");
		if (!h->front && (h->t == ex->ray.tmin || h->t == ex->ray.tmax))
			out_s(" (exactly, just outside)");
	}
	out_s("\n");
}

/* The miss line of a ray whose line meets the primitive, but not in the
   ray's interval ("in front of the origin" for the default one). */
static void
miss_in_front(const struct exercise *ex)
{
	if (!interval_set(&ex->ray)) {
		out_s("miss: no intersection in front of the origin\n");
		return;
	}
	out_s("miss: no intersection in ");
	show_interval(&ex->ray);
	out_s("\n");
}

/*
 * The last step every ray primitive shares: which t is the answer.
 * step is the step number.
 */
static void
verdict(const struct show *S, const struct exercise *ex, int step,
    const char *what)
{
	static const char *const l1[] = { "t" }, *const l2[] = { "t₁", "t₂" };
	const rc_result *r = &ex->res;

	if (interval_set(&ex->ray)) {
		if (r->nhits > 0)
			interval_step(S, ex, step, r->nhits == 2 ? l2 : l1);
	} else if (r->nhits == 2 && !r->hits[0].front && r->hits[1].front)
		out_f("%d. t₁ < 0 ≤ t₂: the origin is inside the %s; the exit "
		    "point t₂ is the hit\n", step, what);
	else if (r->nhits > 0 && !r->hit)
		out_f("%d. %s < 0: %s behind the origin\n", step,
		    r->nhits == 2 ? "t₁, t₂" : "t",
		    r->nhits == 2 ? "both intersections lie" : "the intersection lies");
	flags_notes(S, ex);
	if (r->hit)
		hit_line(S, ex);
	else
		miss_in_front(ex);
}

/* What a ray that lies in the surface reports: its one hit at tmin. */
static void
reported_tmin(const struct exercise *ex)
{
	if (interval_set(&ex->ray))
		out_f("reported: t = tmin = %g", ex->ray.tmin);
	else
		out_s("reported: t = 0");
}

static void
points(const struct show *S, const rc_result *r, int step)
{
	int i;

	out_f("%d. point%s r(t)  ", step, r->nhits > 1 ? "s" : "");
	for (i = 0; i < r->nhits; i++) {
		out_f("   p%s = ", r->nhits > 1 ? sub[i] : "");
		xvec(S, XH(i, p[0]), r->hits[i].point);
	}
	out_s("\n");
}

/*
 * A symbol that out.c's --ascii table does not spell (d̂, b′): its
 * ASCII form under the same style the exact values use.
 */
static const char *
sym(const struct show *S, const char *utf8, const char *ascii)
{
	return S->xstyle == XS_ASCII ? ascii : utf8;
}

/* The methods whose roots are q/a and c/q, shown with their q. */
static int
stable_q(int method)
{
	return method == RC_METHOD_QROOTS || method == RC_METHOD_HAINES;
}

/*
 * Haines et al.'s discriminant (Ray Tracing Gems, ch. 7): from the
 * squared distance |l|^2 of the centre to the line, l = f - ((f·d)/a)·d,
 * as lib/sphere.c computes it, instead of the cancelling b² − 4·a·c.
 * The case and the rest of the line are quadratic()'s.
 */
static void
haines_disc(const struct show *S, const struct exercise *ex,
    const rc_quad_steps *q, int step)
{
	static const char *const lab[3] = { "(f·d)/a = −b′/a",
	    "l = f − ((f·d)/a)·d", "|l|²" };
	size_t w = eq_width(lab, 3, 25);

	out_f("%d. discriminant from the centre's distance to the line (no "
	    "b² − 4·a·c′):\n", step);
	eq_col(lab[0], w);
	out_f("%g\n", q->h_s);
	eq_col(lab[1], w);
	out_f("%v\n", q->h_l);
	eq_col(lab[2], w);
	out_f("%g\n", q->h_l2);
	out_f("     Δ = 4·a·(r² − |l|²) = 4·%p·(", q->a);
	r2(S, ex, &ex->g.sphere.r);
	out_f(" − %p) = ", q->h_l2);
	xn(S, XV(disc), q->disc);
}

/* Steps 2 and 3 of a quadratic: the discriminant, its case, the roots. */
static int
quadratic(const struct show *S, const struct exercise *ex,
    const rc_quad_steps *q, int step, const struct opts *op, int nroots,
    const double *roots)
{
	const rc_result *r = &ex->res;
	rc_hit tmp;
	int i;

	if (ex->method == RC_METHOD_HAINES)
		haines_disc(S, ex, q, step);
	else {
		out_f("%d. discriminant  Δ = b² − 4·a·c′ = ", step);
		xd(S, XV(b2), q->b2);
		out_s(" − ");
		xd_p(S, XV(ac4), q->ac4);
		out_s(" = ");
		xn(S, XV(disc), q->disc);
	}
	if (r->kase == RC_CASE_TWO)
		out_s(" > 0   → two intersection points\n");
	else if (r->kase == RC_CASE_ONE)
		out_s("   → one intersection point (tangent)\n");
	else {
		out_s(" < 0   → no intersection\n");
		return 0;
	}
	step++;
	memset(&tmp, 0, sizeof tmp);
	if (nroots == 1 || r->kase == RC_CASE_ONE) {
		tmp.t = roots[0];
		tmp.t_err = r->nhits ? r->hits[0].t_err : 0;
		out_f("%d. t = −b / (2·a)      ", step);
		show_t(S, "t", &tmp, op, S->X && S->X->nroots == 1 ?
		    &S->X->root[0] : NULL);
		out_s("\n");
	} else {
		if (stable_q(ex->method))
			out_f("%d. stable roots  q = −(b + sign(b)·√Δ)/2 = %g,   "
			    "t = q/a = %g and c′/q = %g, in order:", step, q->q,
			    q->t_qa, q->t_cq);
		else
			out_f("%d. t₁,₂ = (−b ∓ √Δ) / (2·a)     ", step);
		for (i = 0; i < nroots; i++) {
			tmp.t = roots[i];
			tmp.t_err = 0;
			if (i < r->nhits && r->hits[i].t == roots[i])
				tmp.t_err = r->hits[i].t_err;
			out_s("   ");
			show_t(S, i ? "t₂" : "t₁", &tmp, op,
			    S->X && S->X->nroots == 2 ? &S->X->root[i] : NULL);
		}
		out_s("\n");
		if (op->method == RC_METHOD_STABLE)
			out_s("     (computed stably: q = −(b + sign(b)·√Δ)/2, "
			    "t = q/a and c′/q)\n");
	}
	return 1;
}

/* Haines et al.'s step 1: f = o − c and the coefficients with b′ = −f·d. */
static void
haines_coefficients(const rc_quad_steps *q)
{
	static const char *const lab[4] = { "f = o − c", "a = d·d",
	    "b′ = −f·d", "c′ = |f|² − r²" };
	size_t w = eq_width(lab, 4, 25);

	out_s("1. Haines et al. (Ray Tracing Gems, ch. 7):  a·t² − 2·b′·t + c′ "
	    "= 0  with f = o − c\n");
	eq_col(lab[0], w);
	out_f("%v\n", q->f);
	eq_col(lab[1], w);
	out_f("%g\n", q->a);
	eq_col(lab[2], w);
	out_f("%g   (the notes' b = −2·b′ = %g)\n", -0.5 * q->b, q->b);
	eq_col(lab[3], w);
	out_f("%g\n", q->c);
}

/*
 * The end of a sphere's derivation, from step k on: the points, the
 * unit normals with the faces, then the verdict.
 */
static void
sphere_end(const struct show *S, const struct exercise *ex, int k)
{
	enum face face[2];

	if (ex->res.nhits) {
		points(S, &ex->res, k);
		solid_faces(&ex->res, face);
		normals(S, ex, k + 1, "n̂ = (p − c)/r  (outward)", face);
	}
	verdict(S, ex, k + 2, prim_title(ex));
}

/*
 * The geometric method (lib's rc_geo_steps): L, the unit direction,
 * where the origin is, t_ca, d², t_hc and the roots, stopping at its
 * two early exits.
 */
void
show_geometric(const struct show *S, const struct exercise *ex)
{
	const rc_geo_steps *g = &ex->res.steps.geometric;
	const rc_result *r = &ex->res;
	const char *dh = sym(S, "d̂", "d^");
	char tca[32];

	/* the two "=" at one column: d̂ is one column (a combining hat) */
	snprintf(tca, sizeof tca, "4. t_ca = L·%s", dh);
	out_pad("1. L = c − o", 30);
	out_f("= %v\n", g->L);
	out_f("2. unit direction  %s = d / |d|,  |d| = %g:   %s = %v\n", dh,
	    g->len, dh, g->dhat);
	out_f("3. L·L = %g,  r² = %g   → the origin is %s the %s\n", g->LL,
	    g->r2, g->outside ? "outside" : g->LL == g->r2 ? "on" : "inside",
	    prim_title(ex));
	out_pad(tca, 30);
	out_f("= %g\n", g->tca);
	if (r->kase == RC_CASE_BEHIND) {
		out_s("     t_ca < 0 and the origin is outside: the centre lies "
		    "behind the origin   → no intersection in front\n");
		flags_notes(S, ex);
		out_f("miss: the %s lies behind the origin\n", prim_title(ex));
		return;
	}
	if (g->outside && g->tca < 0)
		out_s("     (t_ca < 0 with the origin outside, but the interval "
		    "starts behind the origin, tmin < 0: no early exit)\n");
	out_f("5. d² = L·L − t_ca² = %g − %g = %g", g->LL, g->tca * g->tca,
	    g->d2);
	if (r->flags & RC_FLAG_NONFINITE) {
		out_s("\n");
		flags_notes(S, ex);
		out_s("miss: no representable intersection\n");
		return;
	}
	if (!(g->d2 <= g->r2)) {
		out_f(" > r² = %g   → the line passes the %s: no intersection\n",
		    g->r2, prim_title(ex));
		flags_notes(S, ex);
		out_f("miss: the ray does not meet the %s\n", prim_title(ex));
		return;
	}
	out_f(" ≤ r² = %g\n", g->r2);
	out_f("6. t_hc = √(r² − d²) = √(%g − %p) = %g", g->r2, g->d2, g->thc);
	if (r->kase == RC_CASE_ONE) {
		out_s("   → one intersection point (tangent)\n");
		out_f("7. t = t_ca / |d| = %g\n", g->t[0]);
	} else {
		out_s(" > 0   → two intersection points\n");
		out_f("7. t₁,₂ = (t_ca ∓ t_hc) / |d|      t₁ = %g   t₂ = %g\n",
		    g->t[0], g->t[1]);
	}
	sphere_end(S, ex, 8);
}

void
show_sphere(const struct show *S, const struct exercise *ex,
    const struct opts *op)
{
	const rc_quad_steps *q = &ex->res.steps.sphere;
	const rc_result *r = &ex->res;
	int n;

	out_f("ray–%s   ", prim_title(ex));
	header_ray(ex);
	echo(ex, "c", ex->g.sphere.c, 1);
	echo(ex, "r", &ex->g.sphere.r, 0);
	method_line(S, op);
	if (method_text(S, ex))
		return;
	if (ex->method == RC_METHOD_HAINES)
		haines_coefficients(q);
	else {
		static const char *const lab[3] = { "a = d·d",
		    "b = 2·d·(o − c)", "c′ = |o − c|² − r²" };
		size_t w = eq_width(lab, 3, 21);

		out_s("1. insert the ray into |p − c|² = r²:  a·t² + b·t + c′ = "
		    "0\n");
		eq_col(lab[0], w);
		xn(S, XV(a), q->a);
		out_s("\n");
		eq_col(lab[1], w);
		xn(S, XV(b), q->b);
		out_s("\n");
		eq_col(lab[2], w);
		xn(S, XV(c), q->c);
		out_s("\n");
	}
	n = r->kase == RC_CASE_TWO ? 2 : r->kase == RC_CASE_ONE ? 1 : 0;
	if (!quadratic(S, ex, q, 2, op, n, q->t)) {
		flags_notes(S, ex);
		out_s("miss: the ray does not meet the ");
		out_s(prim_title(ex));
		out_s("\n");
		return;
	}
	sphere_end(S, ex, 4);
}

/*
 * The ray-cylinder derivation, every step in the order it is printed.
 * One function on purpose (as show_box, show_triangle): the steps share
 * the step counter and the values of the steps before them, and the
 * code read top to bottom is the derivation read top to bottom; the
 * pieces that repeat across primitives (points, faces, normals, the
 * verdict) are functions of their own.
 */
void
show_cylinder(const struct show *S, const struct exercise *ex,
    const struct opts *op)
{
	const rc_cylinder_steps *s = &ex->res.steps.cylinder;
	const rc_quad_steps *q = &s->q;
	const rc_result *r = &ex->res;
	static const char *const lab[3] = { "a = d⊥·d⊥", "b = 2·d⊥·(o − c)⊥",
	    "c′ = |(o − c)⊥|² − r²" };
	enum face face[2];
	size_t w;
	int step = 2, i, n;

	out_s("ray–cylinder   ");
	header_ray(ex);
	out_s(",  axis through c = ");
	echo_val(ex, "c", ex->g.cyl.c, 1);
	out_s(" along ");
	echo_val(ex, "axis", ex->g.cyl.axis, 1);
	echo(ex, "r", &ex->g.cyl.r, 0);
	if (s->finite)
		echo(ex, "h", &ex->g.cyl.h, 0);
	if (s->open)
		out_s(",  open: no caps");
	method_line(S, op);
	out_s("1. insert the ray into |(p − c)⊥|² = r² (⊥: the part across "
	    "the axis ŵ):  a·t² + b·t + c′ = 0\n");
	out_s("     (o − c)⊥ = ");
	xvec(S, XV(fperp[0]), q->f);
	out_s(",   d·ŵ = ");
	xn(S, XV(dw), s->dw);
	out_s("\n");
	w = eq_width(lab, 3, 23);
	eq_col(lab[0], w);
	xn(S, XV(a), q->a);
	out_s("\n");
	eq_col(lab[1], w);
	xn(S, XV(b), q->b);
	out_s("\n");
	eq_col(lab[2], w);
	xn(S, XV(c), q->c);
	out_s("\n");
	if (r->kase == RC_CASE_PARALLEL) {
		out_f("%d. a = 0: the ray is parallel to the axis (so b = 0 too) "
		    "and the quadratic is just c′ = 0", step++);
		if (s->open && r->nhits)
			out_s(", true for every t: the ray runs in the wall, "
			    "from rim to rim\n");
		else if (s->open)
			out_s(": the ray never crosses the side, and the open "
			    "cylinder has no caps\n");
		else if (s->finite)
			out_s(": the ray never crosses the side; only the caps "
			    "can be met\n");
		else if (r->nhits) {
			out_s(", true for every t: the ray runs along the side "
			    "and touches the cylinder at every point\n");
			out_s("     convention (as for a ray in a plane): it is "
			    "reported as one hit, the first point of the ray, ");
			if (interval_set(&ex->ray))
				out_f("t = tmin = %g\n", ex->ray.tmin);
			else
				out_s("t = 0\n");
		} else
			/* the stable kernel leaves q->c at 0 when a = 0: the
			   sign from the exact c′, else from (o − c)⊥ */
			out_s(xsgn(XV(c), q->f[0] * q->f[0] + q->f[1] * q->f[1] +
			    q->f[2] * q->f[2] - ex->g.cyl.r * ex->g.cyl.r) < 0 ?
			    ", false for every t (c′ < 0): the ray "
			    "runs inside the cylinder and never meets it\n" :
			    ", false for every t (c′ > 0): the ray runs outside "
			    "the cylinder and never meets it\n");
	} else {
		n = r->kase == RC_CASE_TWO ? 2 : r->kase == RC_CASE_ONE ? 1 : 0;
		if (!quadratic(S, ex, q, step, op, n, q->t)) {
			flags_notes(S, ex);
			out_s("miss: the ray does not meet the cylinder\n");
			return;
		}
		step += 2;
		if (s->finite) {
			out_f("%d. height along the axis  s = (r(t) − c)·ŵ, kept "
			    "when 0 ≤ s ≤ h = %g\n", step++, s->h);
			for (i = 0; i < n; i++) {
				out_f("     t%s = ", n > 1 ? sub[i] : "");
				xd(S, S->X && S->X->nroots == n ?
				    &S->X->root[i] : NULL, q->t[i]);
				out_s(":  s = ");
				xn(S, XV(s[i]), s->s[i]);
				out_f("  %s\n", s->side_ok[i] ? "∈ [0, h] ✓" :
				    "∉ [0, h] ✗");
			}
		}
	}
	if (s->open && r->kase == RC_CASE_PARALLEL && r->nhits) {
		out_f("%d. rims: t where (r(t) − c)·ŵ = 0 and = h\n", step++);
		for (i = 0; i < 2; i++) {
			out_f("     rim at %s:  t = ", i ? "c + h·ŵ" : "c");
			xn(S, S->X && S->X->caps ? &S->X->t_cap[i] : NULL,
			    s->t_cap[i]);
			out_s("\n");
		}
	} else if (s->open && r->kase != RC_CASE_PARALLEL)
		out_f("%d. caps: none (caps=no): the hits are the side's "
		    "roots kept above\n", step++);
	else if (s->finite) {
		if (s->dw == 0 && r->kase != RC_CASE_PARALLEL)
			out_f("%d. caps: d·ŵ = 0, the ray never meets the cap "
			    "planes\n", step++);
		else {
			out_f("%d. caps: t where (r(t) − c)·ŵ = 0 and = h, kept "
			    "when the distance² from the axis ≤ r² = ", step++);
			r2(S, ex, &ex->g.cyl.r);
			out_s("\n");
			for (i = 0; i < 2; i++) {
				int x = S->X && S->X->caps;

				out_f("     cap at %s:  t = ", i ? "c + h·ŵ" : "c");
				xn(S, x ? &S->X->t_cap[i] : NULL, s->t_cap[i]);
				out_s(",  |(r(t) − c)⊥|² = ");
				xn(S, x ? &S->X->rho2[i] : NULL, s->rho2[i]);
				out_f("  %s\n", s->cap_ok[i] ? "≤ r² ✓" :
				    "> r² ✗");
			}
		}
	}
	if (r->nhits == 0) {
		flags_notes(S, ex);
		out_s("miss: the ray does not meet the cylinder\n");
		return;
	}
	if (s->finite && !s->open) {
		out_s("     the line enters and leaves the solid at t = ");
		xd(S, XH(0, t), r->hits[0].t);
		if (r->nhits > 1) {
			out_s(" and ");
			xd(S, XH(1, t), r->hits[1].t);
		}
		out_s("\n");
	}
	if (s->finite && !s->open && r->nhits == 1)
		out_s("     (a single point: the line touches the cylinder)\n");
	points(S, r, step++);
	if (r->kase == RC_CASE_PARALLEL && (!s->finite || s->open))
		face[0] = face[1] = FACE_ALONG;
	else if (r->nhits == 2 && r->hits[0].t == r->hits[1].t)
		face[0] = face[1] = FACE_ONCE;
	else if (s->open)
		tube_faces(ex, face);
	else
		solid_faces(r, face);
	normals(S, ex, step++, s->open ? "n̂ = (p − c)⊥/r  (outward; from "
	    "inside the tube the ray meets its back face)" : s->finite ?
	    "n̂ = (p − c)⊥/r on the side, −ŵ on the cap at c, ŵ on the cap "
	    "at c + h·ŵ  (outward)" : "n̂ = (p − c)⊥/r  (outward)", face);
	verdict(S, ex, step, "cylinder");
}

void
show_plane(const struct show *S, const struct exercise *ex,
    const struct opts *op)
{
	const rc_plane_steps *s = &ex->res.steps.plane;
	const rc_result *r = &ex->res;
	const char *what = ex->dim == 2 ? "line" : "plane";
	enum face face[2];

	out_f("ray–%s   ", what);
	header_ray(ex);
	echo(ex, "n", ex->g.plane.n, 1);
	if (ex->g.plane.has_point)
		echo(ex, "p", ex->g.plane.p, 1);
	else
		echo(ex, "D", &ex->g.plane.D, 0);
	method_line(S, op);
	if (ex->g.plane.has_point)
		out_f("1. %s p·n = D through p:  D = p·n = ", what);
	else
		out_f("1. %s p·n = D,  D = ", what);
	xn(S, XV(D), s->D);
	out_s("\n2. insert the ray:  (o + t·d)·n = D   ⇒   t = (D − o·n) / (d·n)\n");
	out_s("     numerator    D − o·n = ");
	xn(S, XV(num), s->num);
	out_s("\n     denominator  d·n     = ");
	xn(S, XV(den), s->den);
	out_s("\n");
	if (r->kase == RC_CASE_PARALLEL) {
		out_f("3. d·n = 0 and D − o·n ≠ 0: the ray is parallel to the "
		    "%s   → no intersection\n", what);
		out_s("miss: the ray never meets the ");
		out_s(what);
		out_s("\n");
		return;
	}
	if (r->kase == RC_CASE_CONTAINED) {
		out_f("3. d·n = 0 and D − o·n = 0: the ray lies in the %s   → "
		    "every t is a hit (", what);
		reported_tmin(ex);
		out_s(")\n");
		flat_faces(0, face);
		normals(S, ex, 4, "n̂ = n/|n|", face);
		hit_line(S, ex);
		return;
	}
	if (r->nhits == 0) {
		out_s("3. t = ");
		xd(S, XV(num), s->num);
		out_s(" / ");
		xd(S, XV(den), s->den);
		out_s("\n");
		flags_notes(S, ex);
		out_s("miss: no representable intersection\n");
		return;
	}
	out_s("3. t = ");
	xd(S, XV(num), s->num);
	out_s(" / ");
	xd_p(S, XV(den), s->den);
	out_s(" = ");
	show_t(S, "", &r->hits[0], op, XH(0, t));
	out_s("\n");
	points(S, r, 4);
	flat_faces(xsgn(XV(den), s->den), face);
	normals(S, ex, 5, "n̂ = n/|n|", face);
	verdict(S, ex, 6, what);
}

/*
 * Moller-Trumbore's derivation (lib's struct rc_mt_steps): the edges,
 * P and det (0: parallel), then u, v and t with their early exits as
 * the method is written (u outside [0, 1]; v < 0 or u + v > 1).
 * The negated tests also stop at a NaN, as the library's do.
 */
void
show_mt(const struct show *S, const struct exercise *ex)
{
	const struct rc_mt_steps *m = &ex->res.steps.triangle.mt;
	const rc_result *r = &ex->res;

	out_f("1. edges  E1 = B − A = %v,   E2 = C − A = %v\n", m->e1, m->e2);
	out_f("2. P = d × E2 = %v,   det = E1·P = %g", m->P, m->det);
	if (r->kase == RC_CASE_PARALLEL) {	/* det = 0: the library's */
		out_s("   → det = 0: the ray is parallel to the triangle's "
		    "plane   → no intersection\n");
		out_s("miss: the ray never meets the triangle's plane\n");
		return;
	}
	out_f("\n3. inv_det = 1/det = %g,   T = o − A = %v\n", m->inv_det, m->T);
	out_f("4. u = (T·P)·inv_det = %g", m->u);
	if (!(m->u >= 0 && m->u <= 1)) {
		out_s(m->u < 0 ? "   u < 0" : m->u > 1 ? "   u > 1" :
		    "   u is not a number");
		out_s("   → outside the triangle\n");
		out_s("miss: the ray meets the plane outside the triangle\n");
		return;
	}
	out_s("   0 ≤ u ≤ 1 ✓\n");
	out_f("5. Q = T × E1 = %v,   v = (d·Q)·inv_det = %g", m->Q, m->v);
	if (!(m->v >= 0 && m->u + m->v <= 1)) {
		if (m->v < 0)
			out_s("   v < 0");
		else if (m->u + m->v > 1)
			out_f("   u + v = %g > 1", m->u + m->v);
		else
			out_s("   v is not a number");
		out_s("   → outside the triangle\n");
		out_s("miss: the ray meets the plane outside the triangle\n");
		return;
	}
	out_f("   v ≥ 0 and u + v = %g ≤ 1 ✓   → inside\n", m->u + m->v);
	out_f("6. t = (E2·Q)·inv_det = %g\n", m->t);
	out_f("     u and v are λ₂ and λ₃ (the barycentric coordinates of B "
	    "and C);  λ₁ = 1 − u − v = %g\n", r->steps.triangle.bary[0]);
	if (r->nhits) {
		enum face face[2];

		points(S, r, 7);
		/* det = E1·(d × E2) = −d·N */
		flat_faces(m->det > 0 ? -1 : 1, face);
		normals(S, ex, 8, "n̂ = N/|N|,  N = E1 × E2 = AB × AC", face);
	}
	verdict(S, ex, 9, "triangle");
}

/* The edge opposite each vertex: lambda_i is 0 on it (BC for lambda1). */
static const char *const opp_edge[3] = { "BC", "CA", "AB" };

/*
 * Where on the boundary P lies, from the λs that are exactly 0: "on
 * edge BC" (one), "at vertex A" (two) into buf, the zeros in z[], and
 * 1; 0 when no λ is 0 or when that cannot be told exactly.  The zeros
 * are the exact engine's (xl, when it agrees with the library or the
 * exercise as typed is shown), else
 * the library's λs l when lib_exact says they are the exact values
 * rounded (a 0 is then a 0).
 */
static int
on_boundary(const struct show *S, const xs *xl, const double *l, int lib_exact,
    char *buf, size_t n, int *z)
{
	int i, nz = 0, ex = xl && S->X && (S->X->agree || S->typed);

	for (i = 0; i < 3; i++)
		if (ex && !exact_valid(&xl[i]))
			ex = 0;
	if (!ex && !lib_exact)
		return 0;
	for (i = 0; i < 3; i++) {
		int sg = 1;

		z[i] = ex ? exact_sign(&xl[i], &sg) == 0 && sg == 0 : l[i] == 0;
		nz += z[i];
	}
	if (nz == 1)
		for (i = 0; i < 3; i++)
			if (z[i])
				snprintf(buf, n, "on edge %s", opp_edge[i]);
	if (nz == 2)
		for (i = 0; i < 3; i++)
			if (!z[i])
				snprintf(buf, n, "at vertex %c", "ABC"[i]);
	return nz == 1 || nz == 2;
}

/* The edges beyond which P lies (its λ < 0) after "beyond ": "edge BC",
   "edges BC and CA"; sg[i] the sign of λ_i. */
static void
beyond_edges(const int *sg)
{
	int i, k = 0, n = (sg[0] < 0) + (sg[1] < 0) + (sg[2] < 0);

	out_s(n > 1 ? "edges " : "edge ");
	for (i = 0; i < 3; i++)
		if (sg[i] < 0) {
			out_s(k == 0 ? "" : " and ");
			out_s(opp_edge[i]);
			k++;
		}
}

/*
 * The ray-triangle derivation, every step in the order it is printed
 * (one function: see show_cylinder).
 */
void
show_triangle(const struct show *S, const struct exercise *ex,
    const struct opts *op)
{
	const rc_triangle_steps *s = &ex->res.steps.triangle;
	const rc_result *r = &ex->res;
	static const char *const en[3] = { "AB", "BC", "CA" };
	static const char *const pn[3] = { "AP", "BP", "CP" };
	char where[32];
	enum face face[2];
	rc_hit tmp;
	int i, k, sg[3], z[3];

	out_s("ray–triangle   ");
	header_ray(ex);
	echo(ex, "A", ex->g.tri.A, 1);
	echo(ex, "B", ex->g.tri.B, 1);
	echo(ex, "C", ex->g.tri.C, 1);
	method_line(S, op);
	if (method_text(S, ex))
		return;
	out_s("1. normal  N = AB × AC = ");
	xvec(S, XV(N[0]), s->normal);
	out_s("\n2. plane  N·p = D,  D = A·N = ");
	xn(S, XV(D), s->D);
	out_s("\n3. t = (D − o·N) / (d·N):   D − o·N = ");
	xn(S, XV(num), s->num);
	out_s(",   d·N = ");
	xn(S, XV(den), s->den);
	out_s("\n");
	if (r->kase == RC_CASE_PARALLEL) {
		out_s("     d·N = 0: the ray is parallel to the triangle's "
		    "plane   → no intersection\n");
		out_s("miss: the ray never meets the triangle's plane\n");
		return;
	}
	if (r->flags & RC_FLAG_OVERFLOW) {
		flags_notes(S, ex);
		out_s("miss: no representable intersection\n");
		return;
	}
	memset(&tmp, 0, sizeof tmp);
	tmp.t = s->t;
	tmp.t_err = r->nhits ? r->hits[0].t_err : 0;
	out_s("     ");
	show_t(S, "t", &tmp, op, XV(t));
	out_s("\n4. point  P = r(t) = ");
	xvec(S, XV(P[0]), s->p);
	out_s("\n");
	out_s("5. inside-outside test: every (edge × (P − its start))·N ≥ 0\n");
	for (i = 0; i < 3; i++) {
		out_f("     %s = ", en[i]);
		xvec(S, XV(edge[i][0]), s->edge[i]);
		out_f("   %s = ", pn[i]);
		xvec(S, XV(top[i][0]), s->top[i]);
		out_f("   %s × %s = ", en[i], pn[i]);
		xvec(S, XV(cross[i][0]), s->cross[i]);
		out_s("   ·N = ");
		xn(S, XV(dots[i]), s->dots[i]);
		out_f("  %s\n", xsgn(XV(dots[i]), s->dots[i]) >= 0 ? "≥ 0" :
		    "< 0");
	}
	if (r->flags & RC_FLAG_DISAGREE)
		out_f("     note: P lies within rounding of an edge; the "
		    "watertight (Woop et al.) test decides it is %s, which the "
		    "signs above do not show\n", s->inside ? "inside" :
		    "outside");
	/* lambda_i goes with the dot of the edge opposite vertex i */
	for (i = 0; i < 3; i++)
		sg[i] = xsgn(XV(dots[(i + 1) % 3]), s->dots[(i + 1) % 3]);
	if (!s->inside) {
		if (sg[0] < 0 || sg[1] < 0 || sg[2] < 0) {
			out_s("     ");
			for (i = 0, k = 0; i < 3; i++)
				if (sg[i] < 0)
					out_f("%s(%s × %s)·N", k++ ? " and " : "",
					    opp_edge[i], pn[(i + 1) % 3]);
			out_s(" < 0   → P lies beyond ");
			beyond_edges(sg);
			out_s(": outside the triangle\n");
		} else
			out_s("     a dot is < 0   → P is outside the "
			    "triangle\n");
	} else if (on_boundary(S, XV(bary[0]), s->bary, ex->method ==
	    RC_METHOD_STABLE, where, sizeof where, z)) {
		out_s("     all ≥ 0, and ");
		for (i = 0, k = 0; i < 3; i++)
			if (z[i])
				out_f("%s(%s × %s)·N", k++ ? " = " : "",
				    opp_edge[i], pn[(i + 1) % 3]);
		out_f(" = 0 exactly   → P is %s (%s counts as inside)\n",
		    where, k == 1 ? "a point of an edge" : "a vertex");
	} else
		out_s("     all ≥ 0   → P is inside the triangle (edges and "
		    "vertices count)\n");
	out_s("6. barycentric  λ₁ = (BC × BP)·N / N·N = ");
	xn(S, XV(bary[0]), s->bary[0]);
	out_s(",  λ₂ = (CA × CP)·N / N·N = ");
	xn(S, XV(bary[1]), s->bary[1]);
	out_s(",  λ₃ = (AB × AP)·N / N·N = ");
	xn(S, XV(bary[2]), s->bary[2]);
	out_s("\n");
	if (!s->inside) {
		out_s("miss: the ray meets the plane outside the triangle\n");
		return;
	}
	if (r->nhits) {
		flat_faces(xsgn(XV(den), s->den), face);
		normals(S, ex, 7, "n̂ = N/|N|", face);
	}
	verdict(S, ex, 8, "triangle");
}

/*
 * The slab-test derivation, every step in the order it is printed (one
 * function: see show_cylinder).
 */
void
show_box(const struct show *S, const struct exercise *ex, const struct opts *op)
{
	const rc_box_steps *s = &ex->res.steps.box;
	const rc_result *r = &ex->res;
	/* the inverse method multiplies by 1/d, also where d = 0 */
	int i, inv = ex->method == RC_METHOD_INVERSE;
	enum face face[2];
	const char *by = inv ? "·(1/" : "/", *end = inv ? ")" : "";

	out_f("ray–%s   ", prim_title(ex));
	header_ray(ex);
	echo(ex, "min", ex->g.box.min, 1);
	echo(ex, "max", ex->g.box.max, 1);
	method_line(S, op);
	out_f("1. slabs: t_at_min = (min − o)%sd%s, t_at_max = (max − o)%sd%s; "
	    "t_near = the smaller, t_far = the larger\n", by, end, by, end);
	for (i = 0; i < ex->dim; i++) {
		const rc_slab *sl = &s->slab[i];
		char ax = "xyz"[i];

		if (sl->zero) {
			out_f("     %c:  d_%c = 0: no division; ", ax, ax);
			out_f("%g ≤ %g ≤ %g is %s   → ", ex->g.box.min[i],
			    ex->ray.o[i], ex->g.box.max[i], sl->between ? "true" :
			    "false");
			out_s(sl->between ? "the slab is all of t: t_near = −∞, "
			    "t_far = ∞\n" : "never inside the slab: t_near = ∞, "
			    "t_far = −∞ (empty)\n");
			continue;
		}
		out_f("     %c:  t_at_min = (%g − %p)%s%p%s = ", ax,
		    ex->g.box.min[i], ex->ray.o[i], by, ex->ray.d[i], end);
		xn(S, XV(t_at_min[i].v), sl->t_at_min);
		out_f("   t_at_max = (%g − %p)%s%p%s = ", ex->g.box.max[i],
		    ex->ray.o[i], by, ex->ray.d[i], end);
		xn(S, XV(t_at_max[i].v), sl->t_at_max);
		out_s("   t_near = ");
		xn(S, XV(t_near[i].v), sl->t_near);
		out_s("  t_far = ");
		xn(S, XV(t_far[i].v), sl->t_far);
		if (sl->swapped)
			out_f("  (%sd_%c < 0: swapped)", inv ? "1/" : "", ax);
		out_s("\n");
		/* lib/box.c compares t_near > t_min and t_far < t_max: false
		   for a NaN, which so drops out of both */
		if (isnan(sl->t_near) || isnan(sl->t_far))
			out_f("        (d_%c = 0 and the origin lies on a plane of "
			    "the slab: 0·∞ = NaN, which every comparison below "
			    "passes over)\n", ax);
	}
	out_s("2. t_min = max(t_near) = ");
	xn(S, XV(tmin.v), s->tmin);
	if (s->tmin_axis >= 0)
		out_f(" (%c)", "xyz"[s->tmin_axis]);
	out_s("     t_max = min(t_far) = ");
	xn(S, XV(tmax.v), s->tmax);
	if (s->tmax_axis >= 0)
		out_f(" (%c)", "xyz"[s->tmax_axis]);
	out_s("\n");
	if (r->kase == RC_CASE_MISS) {
		out_s("3. t_min > t_max   → the slabs do not overlap: no "
		    "intersection\n");
		flags_notes(S, ex);
		out_s("miss: the ray does not meet the ");
		out_s(prim_title(ex));
		out_s("\n");
		return;
	}
	if (r->kase == RC_CASE_BEHIND) {
		if (interval_set(&ex->ray)) {
			out_s("3. t_min ≤ t_max, but neither lies in the ray's "
			    "interval ");
			show_interval(&ex->ray);
			out_s("   → the box is met outside the interval\n");
		} else
			out_s("3. t_min ≤ t_max but t_max < 0   → the box is "
			    "behind the origin\n");
		flags_notes(S, ex);
		miss_in_front(ex);
		return;
	}
	if (interval_set(&ex->ray)) {
		out_s("3. t_min ≤ t_max, and t_min or t_max lies in the ray's "
		    "interval ");
		show_interval(&ex->ray);
		out_s("   → hit\n");
	} else
		out_s("3. t_min ≤ t_max and t_max ≥ 0   → hit\n");
	if (r->nhits == 0) {
		flags_notes(S, ex);
		out_s("miss: no representable intersection\n");
		return;
	}
	if (op->errors)
		for (i = 0; i < r->nhits; i++) {
			out_s("     ");
			show_t(S, i ? "t_max" : "t_min", &r->hits[i], op,
			    XH(i, t));
			out_s("\n");
		}
	points(S, r, 4);
	for (i = 0; i < r->nhits; i++)
		face[i] = s->tmin == s->tmax ? FACE_ONCE :
		    r->hits[i].t == s->tmin ? FACE_ENTER : FACE_LEAVE;
	normals(S, ex, 5,
	    "n̂ = ± the axis of the face crossed: the slab of t_min "
	    "(entry) or of t_max (exit)", face);
	if (interval_set(&ex->ray)) {
		static const char *const l1[] = { "t" },
		    *const l2[] = { "t_min", "t_max" };

		interval_step(S, ex, 6, r->nhits == 2 ? l2 : l1);
	} else if (r->nhits == 2 && !r->hits[0].front && r->hits[1].front)
		out_s("6. t_min < 0 ≤ t_max: the origin is inside; the exit "
		    "point is the hit\n");
	flags_notes(S, ex);
	hit_line(S, ex);
}

/*
 * The barycentric derivation, every step in the order it is printed (one
 * function: see show_cylinder).
 */
void
show_bary(const struct show *S, const struct exercise *ex,
    const struct opts *op)
{
	const rc_bary_steps *s = &ex->bres.steps;
	const double *l = ex->bres.lambda;
	static const char *const lam[3] = { "λ₁", "λ₂", "λ₃" };
	char where[32];
	int i, k, sg[3], z[3];

	(void)op;
	out_s("barycentric   P = λ₁·A + λ₂·B + λ₃·C with λ₁ + λ₂ + λ₃ = 1");
	echo(ex, "A", ex->g.tri.A, 1);
	echo(ex, "B", ex->g.tri.B, 1);
	echo(ex, "C", ex->g.tri.C, 1);
	out_s(",  P = ");
	echo_val(ex, "p", ex->p, 1);
	out_s("\n");
	exact_note(S);
	out_s("1. AB = B − A = ");
	xvec(S, XV(ab[0]), s->ab);
	out_s(",   AC = C − A = ");
	xvec(S, XV(ac[0]), s->ac);
	out_s(",   AP = P − A = ");
	xvec(S, XV(ap[0]), s->ap);
	out_s("\n");
	if (ex->dim == 2) {
		out_s("2. λ₂ = (AC_x·AP_y − AC_y·AP_x) / (AC_x·AB_y − AC_y·AB_x) "
		    "= ");
		xd(S, XV(num2), s->num2);
		out_s(" / ");
		xd_p(S, XV(bden), s->den);
		out_s(" = ");
		xn(S, XV(bary[1]), l[1]);
		out_s("\n3. λ₃ = (AP_x·AB_y − AP_y·AB_x) / (AC_x·AB_y − AC_y·AB_x) "
		    "= ");
		xd(S, XV(num3), s->num3);
		out_s(" / ");
		xd_p(S, XV(bden), s->den);
		out_s(" = ");
		xn(S, XV(bary[2]), l[2]);
		out_s("\n");
	} else {
		out_s("   N = AB × AC = ");
		xvec(S, XV(bN[0]), s->normal);
		if (s->dist != 0) {
			out_s(";  P is ");
			xn(S, XV(dist), s->dist);
			out_s(" off the plane: the λs are those of its "
			    "orthogonal projection");
		}
		out_s("\n");
		out_s("2. λ₂ = ((AP × AC)·N) / (N·N) = ");
		xd(S, XV(num2), s->num2);
		out_s(" / ");
		xd(S, XV(bden), s->den);
		out_s(" = ");
		xn(S, XV(bary[1]), l[1]);
		out_s("\n3. λ₃ = ((AB × AP)·N) / (N·N) = ");
		xd(S, XV(num3), s->num3);
		out_s(" / ");
		xd(S, XV(bden), s->den);
		out_s(" = ");
		xn(S, XV(bary[2]), l[2]);
		out_s("\n");
	}
	out_s("4. λ₁ = 1 − λ₂ − λ₃ = ");
	xn(S, XV(bary[0]), l[0]);
	out_s("\n");
	if (ex->bres.inside && on_boundary(S, XV(bary[0]), l, 1, where,
	    sizeof where, z)) {
		out_s("5. all λ ≥ 0, and ");
		for (i = 0, k = 0; i < 3; i++)
			if (z[i])
				out_f("%s%s", k++ ? " = " : "", lam[i]);
		out_f(" = 0 exactly   → P is %s (%s counts as inside)\n"
		    "inside (%s): λ = ", where, k == 1 ?
		    "a point of an edge" : "a vertex", where);
		xdvec3(S, XV(bary[0]), l);
	} else if (ex->bres.inside) {
		out_s("5. all λ ≥ 0   → P is inside the triangle\ninside: λ = ");
		xdvec3(S, XV(bary[0]), l);
	} else {
		for (i = 0; i < 3; i++)
			sg[i] = xsgn(XV(bary[i]), l[i]);
		out_s("5. ");
		for (i = 0, k = 0; i < 3; i++)
			if (sg[i] < 0)
				out_f("%s%s", k++ ? ", " : "", lam[i]);
		out_s(k ? " < 0   → P is outside the triangle, beyond " :
		    "some λ < 0   → P is outside the triangle");
		if (k)
			beyond_edges(sg);
		out_s("\noutside: λ = ");
		xdvec3(S, XV(bary[0]), l);
	}
}

int
method_text(const struct show *S, const struct exercise *ex)
{
	const struct pmethod *m = prim_method(ex);

	if (m == NULL)
		return 0;
	m->text(S, ex);
	return 1;
}

int
show_text(const struct exercise *ex, const struct opts *op, struct exact *x)
{
	struct show sc;

	exact_setup(&sc, ex, op, x);
	prims[sc.tx.prim]->text(&sc, &sc.tx, op);
	return exercise_hit(&sc.tx);
}

/*
 * The --brief line of the exercise as typed: "t x y z" of the nearest
 * hit in front (nothing on a miss), or "l1 l2 l3", each the exact value
 * correctly rounded.  1 when a line was printed.
 */
static int
brief_typed(const struct show *S, const struct exercise *ex)
{
	int i, k = ex->res.nearest;

	if (prims[ex->prim]->kernel == NULL) {
		for (i = 0; i < 3; i++) {
			out_s(i ? " " : "");
			xd(S, &S->X->bary[i], ex->bres.lambda[i]);
		}
		out_s("\n");
		return 1;
	}
	if (!ex->res.hit)
		return 0;
	assert(k >= 0 && k < S->X->nhits);
	xd(S, &S->X->hit[k].t, ex->res.hits[k].t);
	for (i = 0; i < ex->dim; i++) {
		out_s(" ");
		xd(S, &S->X->hit[k].p[i], ex->res.hits[k].point[i]);
	}
	out_s("\n");
	return 1;
}

int
show_brief(const struct exercise *ex, const struct opts *op, struct exact *x,
    int *hit)
{
	struct opts o = *op;
	struct show sc;
	int printed;

	/* no symbols in the brief line: the exact engine's style unused */
	o.ascii = 1;
	exact_setup(&sc, ex, &o, x);
	if (sc.typed)
		printed = brief_typed(&sc, &sc.tx);
	else
		printed = prims[ex->prim]->brief(ex, op->digits);
	if (hit)
		*hit = exercise_hit(&sc.tx);
	return printed;
}

/* ------------------------------------------------------------------ */
/*
 * The derivation's helpers for a primitive's own file (prim.h): the
 * same numbers, exact forms and lines as the built-in primitives print,
 * to be called only from a prim_desc.text hook (exact_setup has run).
 */

const struct exact *
show_exact(const struct show *S)
{
	return S->X;
}

const struct xhit *
show_xhit(const struct show *S, int i)
{
	return S->X && (S->X->hits_paired || S->typed) ? &S->X->hit[i] : NULL;
}

void
show_header_ray(const struct exercise *ex)
{
	header_ray(ex);
}

void
show_header(const struct exercise *ex, const char *title)
{
	out_f("ray–%s   ", title);
	header_ray(ex);
}

void
show_echo(const struct exercise *ex, const char *name, const double *v, int vec)
{
	echo(ex, name, v, vec);
}

void
show_method_line(const struct show *S, const struct opts *op)
{
	method_line(S, op);
}

void
show_xn(const struct show *S, const xs *v, double x)
{
	xn(S, v, x);
}

void
show_xd(const struct show *S, const xs *v, double x)
{
	xd(S, v, x);
}

void
show_xd_p(const struct show *S, const xs *v, double x)
{
	xd_p(S, v, x);
}

void
show_xvec(const struct show *S, const xs *v, const double *x)
{
	xvec(S, v, x);
}

int
show_xsgn(const xs *v, double f)
{
	return xsgn(v, f);
}

void
show_hit_t(const struct show *S, const char *label, const rc_hit *h,
    const struct opts *op, const xs *v)
{
	show_t(S, label, h, op, v);
}

void
show_points(const struct show *S, const struct exercise *ex, int step)
{
	points(S, &ex->res, step);
}

void
show_flat_normal(const struct show *S, const struct exercise *ex, int step,
    const char *formula, int sg)
{
	enum face face[2];

	flat_faces(sg, face);
	normals(S, ex, step, formula, face);
}

void
show_verdict(const struct show *S, const struct exercise *ex, int step,
    const char *what)
{
	verdict(S, ex, step, what);
}

void
show_flags_notes(const struct show *S, const struct exercise *ex)
{
	flags_notes(S, ex);
}
