/*
 * disk.c: everything the command line knows of the disk (its row in
 * prim.c's table names these hooks): the words into an rc_disk, the
 * derivation, the JSON steps, the exact engine's run and the scene
 * bounds.  Printing goes through the helpers prim.h exports from show.c
 * and json.c, the exact arithmetic through exact.h's xs_* functions, so
 * that a disk's numbers read as every other primitive's do.
 *
 * The derivation is the course's: the plane through c with normal n
 * (D = c.n), t = n.(c - o)/(n.d) (n.d = 0: parallel, no hit), the point
 * p = o + t d, then |p - c|^2 <= r^2 (the rim counts).
 */
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "cli.h"
#include "exact.h"
#include "out.h"
#include "prim.h"
#include "svg.h"
#include "bench.h"

/*
 * The disk's exact values in struct exact's own slots: p - c (three),
 * |p - c|^2, r^2.
 */
enum { XO_PC = 0, XO_DIST2 = 3, XO_R2 = 4, XO_N_ = 5 };
_Static_assert(XO_N_ <= EXACT_OWN,
    "the disk's exact values fit struct exact's own slots");

static double
dot(const double *a, const double *b)
{
	return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

/* The parameters; the pv[] indices below are their order. */
static const struct pdef params_disk[] = {
	PD_RAY_OD, { "c", "center", K_VEC, 0 }, { "n", "normal", K_VEC, 0 },
	{ "r", "radius", K_NUM, 0 }, PD_RAY_T, PD_END
};
enum { DK_O, DK_D, DK_C, DK_N, DK_R };

/* ------------------------------------------------------------------ */
/* The words, the kernel, the box */

static int
build_disk(const struct pval *pv, struct exercise *ex, char *err, size_t n)
{
	rc_disk *dk = &ex->g.disk;

	memcpy(dk->c, pv[DK_C].v, sizeof dk->c);
	memcpy(dk->n, pv[DK_N].v, sizeof dk->n);
	dk->r = pv[DK_R].v[0];
	if (vec_is_zero(dk->n))
		return cli_fail(err, n, "%.*s: normal must not be the zero "
		    "vector", WCUT(pv[DK_N].word));
	if (!(dk->r > 0))
		return cli_fail(err, n, "%.*s: radius must be positive",
		    WCUT(pv[DK_R].word));
	return 0;
}

static int
kernel_disk(const rc_ray *ray, const rc_geom *g, unsigned need, int method,
    rc_result *res)
{
	return rc_ray_disk(ray, &g->disk, need, method, res);
}

/*
 * The tight box: along axis i the disk reaches r sqrt(1 - n_i^2/|n|^2)
 * = r sqrt(n_j^2 + n_k^2)/|n| from c.  n is first divided by its largest
 * |component| (so that the squares neither overflow nor underflow; one
 * rounding each), then the squares (1), the sums (1 and 2), the
 * quotient (1), the square root (half of what is under it, plus 1) and
 * the product with r (1): at most about 7u relative, which
 * slack = 16 u r covers with room for the rounding of the bound itself.
 * (The scene pads c_i -+ e_i for their own rounding.)
 */
static int
bounds_disk(const rc_geom *g, double *lo, double *hi, double *slack)
{
	const rc_disk *dk = &g->disk;
	double m, u[3], L;
	int i;

	m = fmax(fabs(dk->n[0]), fmax(fabs(dk->n[1]), fabs(dk->n[2])));
	for (i = 0; i < 3; i++)
		u[i] = dk->n[i] / m;
	L = u[0] * u[0] + u[1] * u[1] + u[2] * u[2];
	for (i = 0; i < 3; i++) {
		double s = u[(i + 1) % 3] * u[(i + 1) % 3] +
		    u[(i + 2) % 3] * u[(i + 2) % 3];
		double e = dk->r * sqrt(s / L);

		lo[i] = dk->c[i] - e;
		hi[i] = dk->c[i] + e;
	}
	*slack = 16 * 0x1p-53 * dk->r;
	return 1;
}

/* ------------------------------------------------------------------ */
/* The derivation */

#define XV(f) (X ? &X->f : NULL)

/* "     LABEL     = " (a leading newline first), lined up as out.c
   prints the label (--ascii spells ² as ^2) */
static void
rim_col(const char *label)
{
	if (*label == '\n') {
		out_c('\n');
		label++;
	}
	out_s("     ");
	out_pad(label, 10);
	out_s("= ");
}

/* The rim step: |p - c|^2 against r^2, and where p lies. */
static void
show_rim(const struct show *S, const struct exercise *ex, const struct exact *X,
    int inside)
{
	const rc_disk_steps *s = &ex->res.steps.disk;
	int on;

	out_s("5. inside the rim?  |p − c|² ≤ r²\n");
	rim_col("p − c");
	show_xvec(S, XV(own[XO_PC]), s->pc);
	rim_col("\n|p − c|²");
	show_xn(S, XV(own[XO_DIST2]), s->dist2);
	rim_col("\nr²");
	show_xn(S, XV(own[XO_R2]), s->r2);
	out_s("\n     ");
	show_xd(S, XV(own[XO_DIST2]), s->dist2);
	on = X && exact_valid(&X->own[XO_DIST2]) &&
	    exact_valid(&X->own[XO_R2]) ? exact_equal(&X->own[XO_DIST2],
	    &X->own[XO_R2]) : s->dist2 == s->r2;
	if (inside && on)
		out_s(" = r²: p lies on the rim, which counts   → inside the "
		    "disk\n");
	else {
		out_s(inside ? " ≤ " : " > ");
		show_xd(S, XV(own[XO_R2]), s->r2);
		out_s(inside ? "   → inside the disk\n" : "   → outside the "
		    "disk\n");
	}
}

/*
 * The exercise as typed (typed.c's hooks): a hit that the library's
 * doubles do not have (a point on the rim as typed, 3/5 and 4/5, is just
 * outside it for the doubles 0.6 and 0.8) gets the library's normal
 * n/|n| (n scaled first by its largest component, so that neither huge
 * nor tiny n overflows); the steps the derivation branches on are the
 * exact run's, rounded.
 */
static void
typed_normal_disk(const struct exercise *ex, const struct exact *X, int i,
    rc_hit *h)
{
	const double *n = ex->g.disk.n;
	double m, l;
	int j;

	(void)X;
	(void)i;
	m = fmax(fabs(n[0]), fmax(fabs(n[1]), fabs(n[2])));
	for (j = 0; j < 3; j++)
		h->normal[j] = n[j] / m;
	l = sqrt(dot(h->normal, h->normal));
	for (j = 0; j < 3; j++)
		h->normal[j] /= l;
}

static void
typed_steps_disk(const struct exercise *ex, const struct exact *X, rc_result *r)
{
	rc_disk_steps *s = &r->steps.disk;
	int i;

	(void)ex;
	if (X->kase == RC_CASE_PARALLEL)
		return;
	(void)typed_round(&X->t, &s->plane.t);
	for (i = 0; i < 3; i++) {
		(void)typed_round(&X->P[i], &s->point[i]);
		(void)typed_round(&X->own[XO_PC + i], &s->pc[i]);
	}
	(void)typed_round(&X->own[XO_DIST2], &s->dist2);
	(void)typed_round(&X->own[XO_R2], &s->r2);
	s->inside = X->kase == RC_CASE_INSIDE;
}

/* Step 6, the unit normal n/|n| of the hit, as the library makes it. */
static void
show_normal(const struct show *S, const struct exercise *ex, int sg)
{
	show_flat_normal(S, ex, 6, "n̂ = n/|n|", sg);
}

static void
show_disk(const struct show *S, const struct exercise *ex,
    const struct opts *op)
{
	const rc_disk_steps *s = &ex->res.steps.disk;
	const rc_result *r = &ex->res;
	const struct exact *X = show_exact(S);
	const struct xhit *xh = r->nhits ? show_xhit(S, 0) : NULL;

	show_header(ex, "disk");
	show_echo(ex, "c", ex->g.disk.c, 1);
	show_echo(ex, "n", ex->g.disk.n, 1);
	show_echo(ex, "r", &ex->g.disk.r, 0);
	show_method_line(S, op);
	out_s("1. the disk's plane through c:  p·n = D,  D = c·n = ");
	show_xn(S, XV(D), s->plane.D);
	out_s("\n2. insert the ray:  (o + t·d)·n = D   ⇒   t = n·(c − o) / "
	    "(n·d)\n");
	out_s("     numerator    n·(c − o) = ");
	show_xn(S, XV(num), s->plane.num);
	out_s("\n     denominator  n·d       = ");
	show_xn(S, XV(den), s->plane.den);
	out_s("\n");
	if (r->kase == RC_CASE_PARALLEL) {
		out_s("3. n·d = 0: the ray is parallel to the disk's plane");
		if (show_xsgn(XV(num), s->plane.num) == 0)
			out_s(" (it lies in it, and meets the disk edge-on: no "
			    "hit, as for a triangle)");
		out_s("   → no intersection\n");
		out_s("miss: the ray never meets the disk's plane\n");
		return;
	}
	if (!isfinite(s->plane.t) || (r->flags & (RC_FLAG_OVERFLOW |
	    RC_FLAG_NONFINITE))) {
		out_s("3. t = ");
		show_xd(S, XV(num), s->plane.num);
		out_s(" / ");
		show_xd_p(S, XV(den), s->plane.den);
		out_s("\n");
		show_flags_notes(S, ex);
		out_s("miss: no representable intersection\n");
		return;
	}
	out_s("3. t = ");
	show_xd(S, XV(num), s->plane.num);
	out_s(" / ");
	show_xd_p(S, XV(den), s->plane.den);
	out_s(" = ");
	if (r->nhits)
		show_hit_t(S, "", &r->hits[0], op, xh ? &xh->t : NULL);
	else
		show_xn(S, XV(t), s->plane.t);
	out_s("\n4. point  p = o + t·d = ");
	if (r->nhits)
		show_xvec(S, xh ? xh->p : NULL, r->hits[0].point);
	else
		show_xvec(S, XV(P[0]), s->point);
	out_s("\n");
	show_rim(S, ex, X, r->kase == RC_CASE_INSIDE);
	if (r->kase != RC_CASE_INSIDE) {
		out_s("miss: the ray meets the plane outside the disk\n");
		return;
	}
	show_normal(S, ex, show_xsgn(XV(den), s->plane.den));
	show_verdict(S, ex, 7, "disk");
}

/* ------------------------------------------------------------------ */
/* JSON: the plane's keys, then the point and the rim test */

static void
json_disk(struct jout *J, const struct exercise *ex)
{
	const rc_disk_steps *s = &ex->res.steps.disk;

	json_num(J, "D", s->plane.D);
	json_num(J, "numerator", s->plane.num);
	json_num(J, "denominator", s->plane.den);
	json_str(J, "case", rc_case_name(ex->res.kase));
	if (ex->res.kase == RC_CASE_PARALLEL)
		return;
	json_num(J, "t", s->plane.t);
	json_vec(J, "point", s->point, 3);
	json_num(J, "distance2", s->dist2);
	json_num(J, "r2", s->r2);
	json_bool(J, "inside", ex->res.kase == RC_CASE_INSIDE);
}

static void
json_exact_disk(struct jout *J, const struct exercise *ex)
{
	const struct exact *X = json_exact(J);

	(void)ex;
	json_xstr(J, "D", &X->D);
	json_xstr(J, "numerator", &X->num);
	json_xstr(J, "denominator", &X->den);
	if (X->ok)	/* a verdict only from a whole exact run */
		json_str(J, "case", rc_case_name(X->kase));
	if (X->kase == RC_CASE_PARALLEL)
		return;
	json_xstr(J, "t", &X->t);
	json_xarr(J, "point", X->P, 3);
	json_xstr(J, "distance2", &X->own[XO_DIST2]);
	json_xstr(J, "r2", &X->own[XO_R2]);
	if (X->ok)
		json_bool(J, "inside", X->kase == RC_CASE_INSIDE);
}

/* ------------------------------------------------------------------ */
/* The exact run: the same steps in rationals (the disk is rational) */

static void
exact_disk(const struct exercise *ex, struct exact *X)
{
	const rc_disk_steps *st = &ex->res.steps.disk;
	xs o[3], d[3], c[3], n[3], r;
	int i, sd;

	xs_param(ex, X, DK_O, ex->ray.o, o, 3);
	xs_param(ex, X, DK_D, ex->ray.d, d, 3);
	xs_param(ex, X, DK_C, ex->g.disk.c, c, 3);
	xs_param(ex, X, DK_N, ex->g.disk.n, n, 3);
	xs_param(ex, X, DK_R, &ex->g.disk.r, &r, 1);
	X->D = xs_dot(c, n, 3);
	X->num = xs_sub(X->D, xs_dot(o, n, 3));
	X->den = xs_dot(d, n, 3);
	sd = xs_sgn(X, X->den);
	if (sd == 0) {
		X->kase = RC_CASE_PARALLEL;
		xs_verdict(X, "case", X->kase, ex->res.kase);
		return;
	}
	X->t = xs_div(X->num, X->den);
	for (i = 0; i < 3; i++) {
		X->P[i] = xs_add(o[i], xs_mul(X->t, d[i]));
		X->own[XO_PC + i] = xs_sub(X->P[i], c[i]);
	}
	X->own[XO_DIST2] = xs_dot(X->own + XO_PC, X->own + XO_PC, 3);
	X->own[XO_R2] = xs_mul(r, r);
	X->kase = xs_cmp(X, X->own[XO_DIST2], X->own[XO_R2]) <= 0 ?
	    RC_CASE_INSIDE :
	    RC_CASE_OUTSIDE;
	if (!(ex->res.flags & RC_FLAG_OVERFLOW))
		xs_verdict(X, "case", X->kase, ex->res.kase);
	xs_check(X, "t", &X->t, st->plane.t, ex->res.nhits ?
	    ex->res.hits[0].t_err : 0);
	xs_check(X, "distance2", &X->own[XO_DIST2], st->dist2, 0);
	if (X->kase == RC_CASE_INSIDE)
		xs_hit(X, o, d, X->t, 3);
	xs_pair_hits(ex, X);
}

/* ------------------------------------------------------------------ */
/* The picture: edge-on and in the disk's plane (svg.h's flat views) */

#define NRIM 32		/* points of the rim, for the fit and the edge */

struct disk_pic {
	const struct exercise *ex;
	double rim[NRIM][3];	/* c + r (cos a u1 + sin a u2) */
	const double *p;	/* the line's point on the plane, or NULL */
};

/* Edge-on: the plane a dashed line, the disk a thick stretch of it. */
static void
disk_edge(struct svg *sv, const struct panel *pn, const void *vctx)
{
	const struct disk_pic *dp = vctx;
	const rc_disk *dk = &dp->ex->g.disk;
	double xy[2], lo = INFINITY, hi = -INFINITY, y = 0;
	int i;

	svg_plane_line(sv, pn, dk->n, dot(dk->n, dk->c), "stroke=\"#99a\" "
	    "stroke-dasharray=\"6 3\"");
	for (i = 0; i < NRIM; i++) {
		svg_to_px(pn, dp->rim[i], xy);
		lo = fmin(lo, xy[0]);
		hi = fmax(hi, xy[0]);
		y += xy[1] / NRIM;
	}
	svg_printf(sv, "<line class=\"primitive\" x1=\"%c\" y1=\"%c\" "
	    "x2=\"%c\" y2=\"%c\" stroke=\"#225\" stroke-width=\"4\"/>\n", lo, y,
	    fmax(hi, lo + 1), y);
}

/* In its plane: the disk, c, and p with its distance from c. */
static void
disk_flat(struct svg *sv, const struct panel *pn, const void *vctx)
{
	const struct disk_pic *dp = vctx;
	const struct exercise *ex = dp->ex;
	const rc_disk *dk = &ex->g.disk;
	const rc_disk_steps *st = &ex->res.steps.disk;
	double c[2], xy[2];
	char text[96];
	int in = ex->res.kase == RC_CASE_INSIDE, right;

	svg_to_px(pn, dk->c, c);
	svg_printf(sv, "<circle class=\"primitive\" cx=\"%c\" cy=\"%c\" "
	    "r=\"%c\" fill=\"#eef\" stroke=\"#225\" stroke-width=\"1.5\"/>\n",
	    c[0], c[1], fmax(dk->r * svg_scale(pn), 1.5));
	svg_mark(sv, pn, dk->c, "c", "center");
	if (dp->p == NULL)
		return;
	svg_to_px(pn, dp->p, xy);
	svg_printf(sv, "<line x1=\"%c\" y1=\"%c\" x2=\"%c\" y2=\"%c\" "
	    "stroke=\"#777\" stroke-dasharray=\"3 3\"/>\n", c[0], c[1], xy[0],
	    xy[1]);
	if (ex->res.nhits > 0) {
		const rc_hit *h = &ex->res.hits[0];

		svg_printf(sv, "<circle class=\"hit\" data-t=\"%r\" "
		    "data-x=\"%r\" data-y=\"%r\" data-z=\"%r\" cx=\"%c\" "
		    "cy=\"%c\" r=\"4\" fill=\"#06c\"/>\n", h->t, h->point[0],
		    h->point[1], h->point[2], xy[0], xy[1]);
	} else
		svg_printf(sv, "<path class=\"p-outside\" d=\"M%c %cl8 8m0 "
		    "-8l-8 8\" stroke=\"#c00\" stroke-width=\"2\"/>\n",
		    xy[0] - 4, xy[1] - 4);
	if (svg_inset(pn))
		return;
	/*
	 * "p" beside the point on the side away from c (one letter: it stays
	 * in the panel), the test and its numbers below it, running towards
	 * c so that they stay in too.
	 */
	right = xy[0] > c[0];
	svg_label(sv, xy[0] + (right ? 8 : -8), xy[1] + 4, right ? "start" :
	    "end", "p");
	snprintf(text, sizeof text, "%s: |p - c|^2 %s r^2", in ?
	    "inside" : "outside", in ? "<=" : ">");
	svg_label(sv, xy[0] + (right ? -8 : 8), xy[1] + 16, right ? "end" :
	    "start", text);
	svg_printf(sv, "<text x=\"%c\" y=\"%c\" text-anchor=\"%s\" "
	    "font-size=\"10\" fill=\"#555\">|p - c|^2 = %g, r^2 = %g</text>\n",
	    xy[0] + (right ? -8 : 8), xy[1] + 30, right ? "end" : "start",
	    st->dist2, st->r2);
}

static void
svg_disk(const struct exercise *ex, struct svg *sv)
{
	const rc_disk *dk = &ex->g.disk;
	struct disk_pic dp;
	struct svg_flat fl;
	double nu[3], u1[3], u2[3], m, l;
	int i, j;

	m = fmax(fabs(dk->n[0]), fmax(fabs(dk->n[1]), fabs(dk->n[2])));
	for (i = 0; i < 3; i++)
		nu[i] = dk->n[i] / m;
	l = sqrt(dot(nu, nu));
	for (i = 0; i < 3; i++)
		nu[i] /= l;
	svg_in_plane(nu, u1);
	u2[0] = nu[1] * u1[2] - nu[2] * u1[1];
	u2[1] = nu[2] * u1[0] - nu[0] * u1[2];
	u2[2] = nu[0] * u1[1] - nu[1] * u1[0];
	memset(&dp, 0, sizeof dp);
	dp.ex = ex;
	for (j = 0; j < NRIM; j++) {
		double a = 6.283185307179586 * j / NRIM;	/* 2 pi */

		for (i = 0; i < 3; i++)
			dp.rim[j][i] = dk->c[i] + dk->r * (cos(a) * u1[i] +
			    sin(a) * u2[i]);
	}
	if (ex->res.kase != RC_CASE_PARALLEL &&
	    isfinite(ex->res.steps.disk.plane.t))
		dp.p = ex->res.steps.disk.point;
	memset(&fl, 0, sizeof fl);
	fl.n = dk->n;
	fl.q0 = dk->c;
	fl.e1 = u1;
	fl.fit = (const double (*)[3])dp.rim;
	fl.nfit = NRIM;
	fl.p = dp.p;
	fl.edge = disk_edge;
	fl.flat = disk_flat;
	fl.ctx = &dp;
	fl.edge_title = "edge-on: the ray meets the disk's plane";
	fl.flat_title = "the disk's plane: |p - c| against r";
	svg_flat_views(sv, ex, &fl);
}

/* ------------------------------------------------------------------ */
/*
 * The bench (bench.h): the cases of each family, bare (the notes'
 * formulas as plain functions on g = c, n, r) and the __float128
 * reference, and the row that hands them to bench.c.
 */

/*
 * A family's case k.  well: a random disk around 0 (|n| in [0.5, 2),
 * r in [0.5, 2)), the ray from 2 to 6 away aimed at c + s r u (u a
 * unit vector in the disk's plane, s in [0, 1.5): two thirds inside);
 * far: the origin 1e8 to 1e16 away; surface: aimed at the rim (s = 1,
 * rounded); huge and tiny: every length times 1e200 or 1e-300 (or n
 * alone); grazing: d nearly in the plane; zerodir: axis-aligned n and
 * d with zero components, small integers.
 */
static void
disk_bench_gen(const char *fam, int k, rc_ray *ray, rc_disk *dk)
{
	double c[3], n[3], o[3], d[3], u[3], w[3], q[3], r, s, sc = 1;
	int i;

	ref_unitvec(n);
	ref_perp(n, u, w);
	ref_scale3(n, ref_urange(0.5, 2));
	ref_unitvec(c);
	ref_scale3(c, ref_urange(0, 1));
	r = ref_urange(0.5, 2);
	s = strcmp(fam, "surface") == 0 ? 1 : ref_urange(0, 1.5);
	ref_unitvec(o);
	ref_scale3(o, strcmp(fam, "far") == 0 ? pow(10, ref_urange(8, 16)) :
	    ref_urange(2, 6));
	if (strcmp(fam, "grazing") == 0) {
		/* from far along u, dropping by 2^-10 .. 2^-50 of the way */
		for (i = 0; i < 3; i++)
			o[i] = -4 * u[i] + ldexp(1, -(10 + k % 41)) * n[i];
	}
	if (strcmp(fam, "zerodir") == 0) {
		ref_set3(n, 0, 0, 0);
		n[k % 3] = 1 + k % 2;
		ref_set3(c, k % 3, -(k % 2), 1);
		r = 1 + k % 3;
		ref_set3(o, c[0] + k % 4, c[1], c[2] + 3);
		o[k % 3] = c[k % 3] + 3;
		ref_set3(d, 0, 0, 0);
		d[k % 3] = k & 4 ? 1 : -1;	/* along n: front or back */
		if (k % 5 == 0)
			d[(k + 1) % 3] = 1;	/* across it: parallel */
	} else {
		for (i = 0; i < 3; i++) {
			q[i] = c[i] + s * r * u[i];
			o[i] += c[i];
			d[i] = q[i] - o[i];
		}
	}
	if (strcmp(fam, "huge") == 0 || strcmp(fam, "tiny") == 0) {
		sc = strcmp(fam, "huge") == 0 ? 1e200 : 1e-300;
		if (k % 2)
			ref_scale3(n, sc == 1e200 ? 1e300 : 1e-300);
		else {
			ref_scale3(c, sc);
			ref_scale3(o, sc);
			ref_scale3(d, sc);
			r *= sc;
		}
	}
	rc_ray_init(ray, o, d, 3);
	memcpy(dk->c, c, sizeof dk->c);
	memcpy(dk->n, n, sizeof dk->n);
	dk->r = r;
}

/* The notes' t, or -1 for no hit in front: g = c, n, r. */
static double
bare_t(const double *o, const double *d, const double *g)
{
	const double *c = g, *n = g + 3;
	double num = dot(n, c) - dot(n, o), den = dot(n, d), t, p, s = 0;
	int i;

	if (den == 0)
		return -1;
	t = num / den;
	if (!(t >= 0))
		return -1;
	for (i = 0; i < 3; i++) {
		p = o[i] + t * d[i] - c[i];
		s += p * p;
	}
	return s <= g[6] * g[6] ? t : -1;
}

static double
disk_bare_hit(const double *o, const double *d, const double *g, double *out)
{
	(void)out;
	return bare_t(o, d, g) >= 0;
}

static double
disk_bare_t(const double *o, const double *d, const double *g, double *out)
{
	(void)out;
	return bare_t(o, d, g);
}

static double
disk_bare_all(const double *o, const double *d, const double *g, double *out)
{
	double t = bare_t(o, d, g), len;
	int i;

	if (t >= 0) {
		len = sqrt(dot(g + 3, g + 3));
		for (i = 0; i < 3; i++) {
			out[i] = o[i] + t * d[i];
			out[3 + i] = g[3 + i] / len;
		}
	}
	return t;
}

#if REF_HAVE_Q
/*
 * The reference in __float128 (products of two doubles are exact, the
 * sums rounded at 2^-113): den = n.d, num = -n.f (f = o - c), the rim's
 * S = r^2 den^2 - |f den + num d|^2.  1 (skip) when den, num or S is
 * within 2^-90 of its magnitude sum (the reference's own rounding could
 * decide it) or t is beyond the double range; else *hit and *t, the
 * nearest front t over [tmin, inf).
 */
static int
disk_reference(const rc_ray *ray, const rc_disk *dk, int *hit, ref_q *t)
{
	const double *o = ray->o, *d = ray->d, *n = dk->n;
	ref_q f[3], af[3], den = 0, aden = 0, num = 0, anum = 0, S, M, qq = 0,
	    aqq = 0, r2;
	int i;

	*hit = 0;
	for (i = 0; i < 3; i++) {
		f[i] = (ref_q)o[i] - (ref_q)dk->c[i];
		af[i] = ref_fabsq(f[i]);
		den += (ref_q)n[i] * d[i];
		aden += ref_fabsq((ref_q)n[i] * d[i]);
		num -= (ref_q)n[i] * f[i];
		anum += ref_fabsq((ref_q)n[i]) * af[i];
	}
	if (den == 0)
		return 0;	/* parallel: no hit */
	if (ref_fabsq(den) <= 0x1p-90 * aden ||
	    ref_fabsq(num) <= 0x1p-90 * anum)
		return 1;
	for (i = 0; i < 3; i++) {
		ref_q qi = f[i] * den + num * d[i];
		ref_q ai = af[i] * aden + anum * ref_fabsq((ref_q)d[i]);

		qq += qi * qi;
		aqq += ai * ai;
	}
	r2 = (ref_q)dk->r * dk->r;
	S = r2 * den * den - qq;
	M = r2 * aden * aden + aqq;
	if (ref_fabsq(S) <= 0x1p-90 * M)
		return 1;
	*t = num / den;
	if (ref_fabsq(*t) > (ref_q)DBL_MAX)
		return 1;
	*hit = S >= 0 && *t >= ray->tmin;
	return 0;
}
#endif

/* The bench's row of the disk: its families, and the hooks above in
   bench.h's types. */
static const int fams_disk[] = { F_WELL, F_FAR, F_SURFACE, F_HUGE, F_TINY,
	F_GRAZING, F_ZERODIR, -1 };

static void
gen_disk(int fam, int k, struct bcase *bc)
{
	disk_bench_gen(bench_fam_names[fam], k, &bc->ray, &bc->g.disk);
}

static void
flat_disk(const rc_geom *g, double *x)
{
	memcpy(x, g->disk.c, 3 * sizeof *x);
	memcpy(x + 3, g->disk.n, 3 * sizeof *x);
	x[6] = g->disk.r;
}

typedef int disk_api(const rc_ray *, const rc_disk *, unsigned, int,
    rc_result *);
static disk_api *volatile vp_disk = rc_ray_disk;

static double
api_disk(const struct bcase *cs, long n, unsigned need, int m)
{
	disk_api *f = vp_disk;

	BENCH_API_LOOP(f, disk);
}

static void
ref_dk(const struct bcase *bc, struct rans *ra)
{
#if REF_HAVE_Q
	ra->skip = disk_reference(&bc->ray, &bc->g.disk, &ra->hit, &ra->t);
#else
	(void)bc;
	(void)ra;
#endif
}

static int
words_disk(const rc_geom *g, char *b, size_t n)
{
	return snprintf(b, n, " c=%a,%a,%a n=%a,%a,%a r=%a", g->disk.c[0],
	    g->disk.c[1], g->disk.c[2], g->disk.n[0], g->disk.n[1],
	    g->disk.n[2], g->disk.r);
}

static const struct bench_prim bench_disk = {
	fams_disk, gen_disk, flat_disk,
	{ disk_bare_hit, disk_bare_t, disk_bare_all },
	api_disk, ref_dk, words_disk
};

/* ------------------------------------------------------------------ */
/* The disk's row of the table (prim.c's prims[] points to it) */

const struct prim_desc prim_disk = {
	.name = "disk",
	.help = "o, d, c (center), n (normal), r (radius): the plane\n"
	    "through c within r of c; 3D only",
	.params = params_disk,
	.lib = RC_PRIM_DISK,
	.build = build_disk,
	.kernel = kernel_disk,
	.run = run_ray,
	.hit = hit_ray,
	.text = show_disk,
	.brief = brief_ray,
	.json_hits = json_hits_ray,
	.json_steps = json_disk,
	.json_exact = json_exact_disk,
	.exact = exact_disk,
	.typed_steps = typed_steps_disk,
	.typed_normal = typed_normal_disk,
	.bounds = bounds_disk,
	.bench = &bench_disk,
	.svg = svg_disk
};
