/*
 * quad.c: everything the command line knows of the quad (a
 * parallelogram Q + alpha u + beta v, 0 <= alpha, beta <= 1, as in Ray
 * Tracing: The Next Week): its parameters and checks, the derivation of
 * both methods, its JSON steps, its exact values, its scene bounds, its
 * picture and its bench generators.  prim.c's table row points here;
 * the printing pieces are show.c's, json.c's and exact.c's (prim.h: the
 * sk_, jk_ and xk_ functions).
 */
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
 * The quad's exact values in struct exact's own slots: q = P - Q, N.N,
 * w = N/(N.N), q x v, u x q (three each but N.N); own_i: the exact signs
 * of alpha, 1 - alpha, beta, 1 - beta.
 */
enum { XO_QQ = 0, XO_QNN = 3, XO_QW = 4, XO_QXV = 7, XO_UXQ = 10, XO_N_ = 13 };
enum { XI_QSG = 0, XI_N_ = 4 };
_Static_assert(XO_N_ <= EXACT_OWN && XI_N_ <= EXACT_OWN_I,
    "the quad's exact values fit struct exact's own slots");

/* ------------------------------------------------------------------ */
/* Parameters, build, kernel, bounds */

static const struct pdef params_quad[] = {
	PD_RAY_OD, { "Q", "corner", K_VEC, 0 }, { "u", NULL, K_VEC, 0 },
	{ "v", NULL, K_VEC, 0 }, PD_RAY_T, PD_END
};

/* u x v = 0 is the library's exact test (RC_EDEGENERATE, named at v). */
static int
build_quad(const struct pval *pv, struct exercise *ex, char *err, size_t n)
{
	(void)err;
	(void)n;
	memcpy(ex->g.quad.Q, pv[2].v, sizeof ex->g.quad.Q);
	memcpy(ex->g.quad.u, pv[3].v, sizeof ex->g.quad.u);
	memcpy(ex->g.quad.v, pv[4].v, sizeof ex->g.quad.v);
	return 0;
}

static int
kernel_quad(const rc_ray *ray, const rc_geom *g, unsigned need, int method,
    rc_result *res)
{
	return rc_ray_quad(ray, &g->quad, need, method, res);
}

/*
 * The box of the four corners Q, Q + u, Q + v, Q + u + v.  Each is
 * computed with at most two roundings: fl(fl(Q + u) + v) is within
 * u |Q + u| + u |fl(Q + u) + v| <= 2u (1 + u) (|Q| + |u| + |v|) of the
 * exact corner on its axis; slack is 2.01u times the largest such sum
 * (an absolute margin, as the box is pushed out on every axis), which
 * also covers a cancelling Q + u far smaller than Q.
 */
static int
bounds_quad(const rc_geom *g, double *lo, double *hi, double *slack)
{
	const rc_parallelogram *q = &g->quad;
	double m = 0;
	int i;

	for (i = 0; i < 3; i++) {
		double a = q->Q[i], b = q->Q[i] + q->u[i], c = q->Q[i] + q->v[i];
		double e = b + q->v[i];

		lo[i] = fmin(fmin(a, b), fmin(c, e));
		hi[i] = fmax(fmax(a, b), fmax(c, e));
		m = fmax(m, fabs(q->Q[i]) + fabs(q->u[i]) + fabs(q->v[i]));
	}
	*slack = 2.01 * 0x1p-53 * m;
	return 1;
}

/* ------------------------------------------------------------------ */
/* The derivation */

#define XV(f) (X ? &X->f : NULL)

/* The edge on which alpha or beta is 0 or 1: index k of qsg[]. */
static const char *const edge_name[4] = {
	"α = 0 (Q to Q + v)", "α = 1 (Q + u to Q + u + v)",
	"β = 0 (Q to Q + u)", "β = 1 (Q + v to Q + u + v)"
};
static const char *const test_name[4] = {
	"α < 0", "α > 1", "β < 0", "β > 1"
};

/*
 * The signs of alpha, 1 - alpha, beta, 1 - beta into sg[]: the exact
 * ones when the exact run is complete and agrees, else those of the
 * method's numbers.  Returns 1 when they are exact (a 0 is a 0).
 */
static int
signs(const struct exercise *ex, const struct exact *X, int *sg)
{
	const rc_parallelogram_steps *s = &ex->res.steps.parallelogram;
	int i;

	if (X && X->ok && X->agree && ex->method == RC_METHOD_STABLE) {
		for (i = 0; i < 4; i++)
			sg[i] = X->own_i[XI_QSG + i];
		return 1;
	}
	sg[0] = (s->alpha > 0) - (s->alpha < 0);
	sg[1] = (s->alpha < 1) - (s->alpha > 1);
	sg[2] = (s->beta > 0) - (s->beta < 0);
	sg[3] = (s->beta < 1) - (s->beta > 1);
	return 0;
}

/* Step 5's verdict line: inside (on an edge, at a corner) or beyond. */
static void
inside_line(const struct exercise *ex, const struct exact *X)
{
	const rc_parallelogram_steps *s = &ex->res.steps.parallelogram;
	int sg[4], exact = signs(ex, X, sg), i, k, nz = 0;

	if (!s->inside) {
		out_s("     ");
		for (i = 0, k = 0; i < 4; i++)
			if (sg[i] < 0)
				out_f("%s%s", k++ ? " and " : "", test_name[i]);
		if (k == 0) {
			out_s("α or β is outside [0, 1] (within rounding of "
			    "its end)   → p is outside the quad\n");
			return;
		}
		out_s(k > 1 ? "   → p lies beyond the edges" :
		    "   → p lies beyond the edge");
		for (i = 0, k = 0; i < 4; i++)
			if (sg[i] < 0)
				out_f("%s %s", k++ ? " and" : "", edge_name[i]);
		out_s(": outside the quad\n");
		return;
	}
	for (i = 0; i < 4; i++)
		nz += exact && sg[i] == 0;
	if (nz == 0) {
		out_s("     0 ≤ α ≤ 1 and 0 ≤ β ≤ 1 ✓   → p is inside the quad "
		    "(edges and corners count)\n");
		return;
	}
	out_s("     0 ≤ α ≤ 1 and 0 ≤ β ≤ 1 ✓, and exactly ");
	for (i = 0, k = 0; i < 4; i++)
		if (sg[i] == 0)
			out_f("%s%s", k++ ? " and " : "", (const char *[]){ "α = 0",
			    "α = 1", "β = 0", "β = 1" }[i]);
	if (nz == 1) {
		for (i = 0; i < 4; i++)
			if (sg[i] == 0)
				out_f("   → p is on the edge %s, which counts "
				    "as inside\n", edge_name[i]);
		return;
	}
	/* two zeros, one of alpha's and one of beta's: a corner */
	out_f("   → p is the corner %s, which counts as inside\n",
	    (const char *[]){ "Q", "Q + u", "Q + v", "Q + u + v" }[
	    (sg[1] == 0) + 2 * (sg[3] == 0)]);
}

/*
 * The exercise as typed (typed.c's hooks): a hit that the library's
 * doubles lack gets the library's normal, the unit u x v (scaled by its
 * largest component first, so that neither huge nor tiny u, v
 * overflows), and its alpha, beta; the steps the derivation branches on
 * are the exact run's, rounded.
 */
static void
typed_normal_quad(const struct exercise *ex, const struct exact *X, int i,
    rc_hit *h)
{
	const rc_parallelogram *pg = &ex->g.quad;
	double n[3], m, l;
	int j;

	(void)i;
	for (j = 0; j < 3; j++)
		n[j] = pg->u[(j + 1) % 3] * pg->v[(j + 2) % 3] -
		    pg->u[(j + 2) % 3] * pg->v[(j + 1) % 3];
	m = fmax(fabs(n[0]), fmax(fabs(n[1]), fabs(n[2])));
	for (j = 0; m > 0 && j < 3; j++)
		n[j] /= m;
	l = sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
	for (j = 0; l > 0 && j < 3; j++)
		h->normal[j] = n[j] / l;
	(void)typed_round(&X->bary[0], &h->bary[0]);
	(void)typed_round(&X->bary[1], &h->bary[1]);
}

static void
typed_steps_quad(const struct exercise *ex, const struct exact *X, rc_result *r)
{
	rc_parallelogram_steps *s = &r->steps.parallelogram;
	int i;

	(void)ex;
	if (X->kase == RC_CASE_PARALLEL)
		return;
	(void)typed_round(&X->t, &s->t);
	for (i = 0; i < 3; i++) {
		(void)typed_round(&X->P[i], &s->p[i]);
		(void)typed_round(&X->own[XO_QQ + i], &s->q[i]);
	}
	(void)typed_round(&X->bary[0], &s->alpha);
	(void)typed_round(&X->bary[1], &s->beta);
	s->inside = X->inside;
}

static void
show_quad(const struct show *S, const struct exercise *ex,
    const struct opts *op)
{
	const rc_parallelogram_steps *s = &ex->res.steps.parallelogram;
	const rc_result *r = &ex->res;
	const struct exact *X = show_exact(S);
	rc_hit tmp;

	out_s("ray–quad   ");
	show_header_ray(ex);
	show_echo(ex, "Q", ex->g.quad.Q, 1);
	show_echo(ex, "u", ex->g.quad.u, 1);
	show_echo(ex, "v", ex->g.quad.v, 1);
	show_method_line(S, op);
	out_s("1. plane  n = u × v = ");
	show_xvec(S, XV(N[0]), s->n);
	out_s(",   D = n·Q = ");
	show_xn(S, XV(D), s->D);
	out_s("\n2. t = (D − n·o) / (n·d):   D − n·o = ");
	show_xn(S, XV(num), s->num);
	out_s(",   n·d = ");
	show_xn(S, XV(den), s->den);
	out_s("\n");
	if (r->kase == RC_CASE_PARALLEL) {
		out_s("     n·d = 0: the ray is parallel to the quad's plane   → "
		    "no intersection\n");
		show_flags_notes(S, ex);
		out_s("miss: the ray never meets the quad's plane\n");
		return;
	}
	if (r->flags & RC_FLAG_OVERFLOW) {
		show_flags_notes(S, ex);
		out_s("miss: no representable intersection\n");
		return;
	}
	memset(&tmp, 0, sizeof tmp);
	tmp.t = s->t;
	tmp.t_err = r->nhits ? r->hits[0].t_err : 0;
	out_s("     ");
	show_hit_t(S, "t", &tmp, op, XV(t));
	out_s("\n3. point  p = r(t) = ");
	show_xvec(S, XV(P[0]), s->p);
	out_s("\n4. in the plane  q = p − Q = ");
	show_xvec(S, XV(own[XO_QQ]), s->q);
	out_s(",   w = n / (n·n) = ");
	show_xvec(S, XV(own[XO_QW]), s->w);
	out_s("\n5. α = w·(q × v),  q × v = ");
	show_xvec(S, XV(own[XO_QXV]), s->qxv);
	out_s("   α = ");
	show_xn(S, XV(bary[0]), s->alpha);
	out_s("\n   β = w·(u × q),  u × q = ");
	show_xvec(S, XV(own[XO_UXQ]), s->uxq);
	out_s("   β = ");
	show_xn(S, XV(bary[1]), s->beta);
	out_s("\n");
	inside_line(ex, X);
	if (r->flags & RC_FLAG_DISAGREE)
		out_s("     note: p lies within rounding of an edge: the book's "
		    "α, β computed from the rounded p give the other verdict; "
		    "the exact signs of α n·d, (1 − α) n·d, β n·d, (1 − β) n·d "
		    "decide it\n");
	if (!s->inside) {
		out_s("miss: the ray meets the plane outside the quad\n");
		return;
	}
	if (r->nhits)
		show_flat_normal(S, ex, 6, "n̂ = n/|n|", show_xsgn(XV(den),
		    s->den));
	show_verdict(S, ex, 7, "quad");
}

/* ------------------------------------------------------------------ */
/* JSON */

static void
json_quad(struct jout *J, const struct exercise *ex)
{
	const rc_parallelogram_steps *s = &ex->res.steps.parallelogram;

	json_vec(J, "n", s->n, 3);
	json_num(J, "D", s->D);
	json_num(J, "numerator", s->num);
	json_num(J, "denominator", s->den);
	json_str(J, "case", rc_case_name(ex->res.kase));
	if (ex->res.kase == RC_CASE_PARALLEL)
		return;
	json_num(J, "t", s->t);
	json_vec(J, "point", s->p, 3);
	json_vec(J, "q", s->q, 3);
	json_num(J, "nn", s->nn);
	json_vec(J, "w", s->w, 3);
	json_vec(J, "q_cross_v", s->qxv, 3);
	json_vec(J, "u_cross_q", s->uxq, 3);
	json_num(J, "alpha", s->alpha);
	json_num(J, "beta", s->beta);
	json_bool(J, "inside", s->inside);
}

static void
json_exact_quad(struct jout *J, const struct exercise *ex)
{
	const struct exact *X = json_exact(J);

	(void)ex;
	json_xarr(J, "n", X->N, 3);
	json_xstr(J, "D", &X->D);
	json_xstr(J, "numerator", &X->num);
	json_xstr(J, "denominator", &X->den);
	if (X->ok)	/* a verdict only from a whole exact run */
		json_str(J, "case", rc_case_name(X->kase));
	if (X->kase == RC_CASE_PARALLEL)
		return;
	json_xstr(J, "t", &X->t);
	json_xarr(J, "point", X->P, 3);
	json_xstr(J, "alpha", &X->bary[0]);
	json_xstr(J, "beta", &X->bary[1]);
	json_xnum_arr(J, "alpha_beta_rounded", X->bary, 2);
	if (X->ok)
		json_bool(J, "inside", X->inside);
}

/* ------------------------------------------------------------------ */
/* The exact engine: the book's steps with rationals */

static void
exact_quad(const struct exercise *ex, struct exact *X)
{
	const rc_parallelogram_steps *st = &ex->res.steps.parallelogram;
	xs o[3], d[3], Q[3], u[3], v[3], one = xs_int(1);
	int i;

	xs_param(ex, X, 0, ex->ray.o, o, 3);
	xs_param(ex, X, 1, ex->ray.d, d, 3);
	xs_param(ex, X, 2, ex->g.quad.Q, Q, 3);
	xs_param(ex, X, 3, ex->g.quad.u, u, 3);
	xs_param(ex, X, 4, ex->g.quad.v, v, 3);
	xs_cross(u, v, X->N);
	X->D = xs_dot(X->N, Q, 3);
	X->num = xs_sub(X->D, xs_dot(X->N, o, 3));
	X->den = xs_dot(X->N, d, 3);
	if (xs_sgn(X, X->den) == 0) {
		X->kase = RC_CASE_PARALLEL;
		xs_verdict(X, "case", X->kase, ex->res.kase);
		return;
	}
	X->t = xs_div(X->num, X->den);
	xs_point(o, d, X->t, X->P, 3);
	xs_vsub(X->P, Q, X->own + XO_QQ, 3);
	X->own[XO_QNN] = xs_dot(X->N, X->N, 3);
	for (i = 0; i < 3; i++)
		X->own[XO_QW + i] = xs_div(X->N[i], X->own[XO_QNN]);
	xs_cross(X->own + XO_QQ, v, X->own + XO_QXV);
	xs_cross(u, X->own + XO_QQ, X->own + XO_UXQ);
	X->bary[0] = xs_dot(X->own + XO_QW, X->own + XO_QXV, 3);
	X->bary[1] = xs_dot(X->own + XO_QW, X->own + XO_UXQ, 3);
	X->own_i[XI_QSG + 0] = xs_sgn(X, X->bary[0]);
	X->own_i[XI_QSG + 1] = xs_sgn(X, xs_sub(one, X->bary[0]));
	X->own_i[XI_QSG + 2] = xs_sgn(X, X->bary[1]);
	X->own_i[XI_QSG + 3] = xs_sgn(X, xs_sub(one, X->bary[1]));
	X->inside = X->own_i[XI_QSG + 0] >= 0 &&
	    X->own_i[XI_QSG + 1] >= 0 && X->own_i[XI_QSG + 2] >= 0 &&
	    X->own_i[XI_QSG + 3] >= 0;
	X->kase = X->inside ? RC_CASE_INSIDE : RC_CASE_OUTSIDE;
	if (!(ex->res.flags & RC_FLAG_OVERFLOW)) {
		xs_verdict(X, "case", X->kase, ex->res.kase);
		xs_verdict(X, "inside", X->inside, st->inside);
	}
	xs_check(X, "t", &X->t, st->t, ex->res.nhits ?
	    ex->res.hits[0].t_err : 0);
	if (X->inside) {
		xs_hit(X, o, d, X->t, 3);
		xs_check(X, "alpha", &X->bary[0], st->alpha, 0);
		xs_check(X, "beta", &X->bary[1], st->beta, 0);
	}
	xs_pair_hits(ex, X);
}

/* ------------------------------------------------------------------ */
/* The picture: edge-on, and the quad's own plane with alpha, beta */

struct quad_ctx {
	const struct exercise *ex;
	double n[3], k;		/* the plane n.p = k */
	double c[4][3];		/* corners Q, Q + u, Q + u + v, Q + v */
	const double *p;	/* where the ray meets the plane, or NULL */
	double alpha, beta;
	int inside;
};

static void
draw_quad_edge(struct svg *sv, const struct panel *pn, const void *vctx)
{
	const struct quad_ctx *cx = vctx;

	svg_edge_on(sv, pn, cx->n, cx->k, (const double (*)[3])cx->c, 4);
}

/*
 * In its own plane: the strips 0 <= alpha <= 1 (along v) and
 * 0 <= beta <= 1 (along u), each tinted, whose overlap is the quad;
 * the quad, its corners, and through p the lines alpha = const and
 * beta = const back to the edges alpha = 0 and beta = 0, with the
 * values; p red-crossed when outside.
 */
static void
draw_quad_plane(struct svg *sv, const struct panel *pn, const void *vctx)
{
	const struct quad_ctx *cx = vctx;
	const rc_parallelogram *q = &cx->ex->g.quad;
	static const char *const name[4] = { "Q", "Q + u", "Q + u + v",
	    "Q + v" };
	double s[4][3], a0[3], b0[3], L = 50;
	char txt[96];
	int i;

	/* the alpha strip: Q + a u + s v, a in [0, 1], s in [-L, L] */
	for (i = 0; i < 3; i++) {
		s[0][i] = q->Q[i] - L * q->v[i];
		s[1][i] = q->Q[i] + q->u[i] - L * q->v[i];
		s[2][i] = q->Q[i] + q->u[i] + L * q->v[i];
		s[3][i] = q->Q[i] + L * q->v[i];
	}
	svg_polygon(sv, pn, (const double (*)[3])s, 4, "class=\"alpha-strip\" "
	    "fill=\"#e07b39\" fill-opacity=\"0.12\" stroke=\"none\"");
	for (i = 0; i < 3; i++) {
		s[0][i] = q->Q[i] - L * q->u[i];
		s[1][i] = q->Q[i] - L * q->u[i] + q->v[i];
		s[2][i] = q->Q[i] + L * q->u[i] + q->v[i];
		s[3][i] = q->Q[i] + L * q->u[i];
	}
	svg_polygon(sv, pn, (const double (*)[3])s, 4, "class=\"beta-strip\" "
	    "fill=\"#3b7dd8\" fill-opacity=\"0.12\" stroke=\"none\"");
	svg_polygon(sv, pn, (const double (*)[3])cx->c, 4, "class=\"primitive\" "
	    "fill=\"#eef\" fill-opacity=\"0.6\" stroke=\"#225\" "
	    "stroke-width=\"1.5\"");
	/* the corners' names towards the quad's centre, inside the panel */
	for (i = 0; i < 4; i++) {
		double xy[2], mid[2], m[3];
		int j, right;

		for (j = 0; j < 3; j++)
			m[j] = (cx->c[0][j] + cx->c[2][j]) / 2;
		svg_to_px(pn, cx->c[i], xy);
		svg_to_px(pn, m, mid);
		right = xy[0] > mid[0];
		svg_mark(sv, pn, cx->c[i], NULL, "vertex");
		svg_label_at(sv, pn, cx->c[i], right ? -6 : 6, xy[1] > mid[1] ? 14 :
		    -6, right ? "end" : "start", name[i]);
	}
	if (cx->p == NULL)
		return;
	/* p - beta v is on beta = 0 at alpha; p - alpha u on alpha = 0 */
	for (i = 0; i < 3; i++) {
		a0[i] = cx->p[i] - cx->beta * q->v[i];
		b0[i] = cx->p[i] - cx->alpha * q->u[i];
	}
	svg_segment(sv, pn, cx->p, a0, "class=\"alpha-line\" stroke=\"#e07b39\" "
	    "stroke-dasharray=\"3 3\"");
	svg_segment(sv, pn, cx->p, b0, "class=\"beta-line\" stroke=\"#3b7dd8\" "
	    "stroke-dasharray=\"3 3\"");
	snprintf(txt, sizeof txt, "%s = %.6g", svg_ascii(sv) ? "alpha" : "α",
	    cx->alpha);
	svg_label_at(sv, pn, a0, 0, 14, "middle", txt);
	snprintf(txt, sizeof txt, "%s = %.6g", svg_ascii(sv) ? "beta" : "β",
	    cx->beta);
	svg_label_at(sv, pn, b0, 6, -4, "start", txt);
	if (!cx->inside)
		svg_outside_mark(sv, pn, cx->p);
	{
		double xy[2], mid[2], m[3];

		for (i = 0; i < 3; i++)
			m[i] = (cx->c[0][i] + cx->c[2][i]) / 2;
		svg_to_px(pn, cx->p, xy);
		svg_to_px(pn, m, mid);
		svg_label_at(sv, pn, cx->p, xy[0] > mid[0] ? -8 : 8, 16,
		    xy[0] > mid[0] ? "end" : "start", cx->inside ?
		    "p (inside)" : "p (outside)");
	}
	svg_hit_dot(sv, pn);
}

static void
unit(const double *a, double *u)
{
	double m = fmax(fabs(a[0]), fmax(fabs(a[1]), fabs(a[2]))), l;
	int i;

	for (i = 0; i < 3; i++)
		u[i] = m > 0 ? a[i] / m : 0;
	l = sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
	for (i = 0; i < 3; i++)
		u[i] = l > 0 ? u[i] / l : 0;
}

static void
svg_quad(const struct exercise *ex, struct svg *sv)
{
	const rc_parallelogram *q = &ex->g.quad;
	const rc_parallelogram_steps *st = &ex->res.steps.parallelogram;
	struct quad_ctx cx;
	struct svg_flat fl;
	double nu[3], e1[3];
	int i;

	memset(&cx, 0, sizeof cx);
	cx.ex = ex;
	for (i = 0; i < 3; i++) {
		cx.c[0][i] = q->Q[i];
		cx.c[1][i] = q->Q[i] + q->u[i];
		cx.c[2][i] = q->Q[i] + q->u[i] + q->v[i];
		cx.c[3][i] = q->Q[i] + q->v[i];
	}
	cx.n[0] = q->u[1] * q->v[2] - q->u[2] * q->v[1];
	cx.n[1] = q->u[2] * q->v[0] - q->u[0] * q->v[2];
	cx.n[2] = q->u[0] * q->v[1] - q->u[1] * q->v[0];
	unit(cx.n, nu);
	memcpy(cx.n, nu, sizeof nu);	/* the plane nu.p = k */
	cx.k = nu[0] * q->Q[0] + nu[1] * q->Q[1] + nu[2] * q->Q[2];
	if (ex->res.kase != RC_CASE_PARALLEL) {
		cx.p = st->p;
		cx.alpha = st->alpha;
		cx.beta = st->beta;
		cx.inside = st->inside;
	}
	unit(q->u, e1);	/* svg_flat_views's second axis: nu x e1 */
	memset(&fl, 0, sizeof fl);
	fl.n = nu;
	fl.q0 = q->Q;
	fl.e1 = e1;
	fl.edge = draw_quad_edge;
	fl.flat = draw_quad_plane;
	fl.ctx = &cx;
	fl.edge_title = "edge-on: the ray meets the plane";
	fl.flat_title = "the quad's plane: alpha along u, beta along v";
	fl.fit = (const double (*)[3])cx.c;
	fl.nfit = 4;
	fl.p = cx.p;
	svg_flat_views(sv, ex, &fl);
}

/* ------------------------------------------------------------------ */
/*
 * The bench (bench.h): the cases of each family, bare (the book's
 * formulas as plain functions on g = Q, u, v), the timed loop, the
 * __float128 reference, and the row that hands them to bench.c.
 */

static const int fams_quad[] = { F_WELL, F_FAR, F_HUGE, F_TINY, F_GRAZING,
	F_EDGES, F_VERTICES, F_ZERODIR, -1 };

/*
 * The quad: Q within [-1, 1]^3, u and v unit with |u x v| > 0.3 (well
 * conditioned), P = Q + alpha u + beta v with alpha, beta in [0, 1]
 * (every third case in [-0.2, 1.2]: a third of them outside), the ray
 * from a point L away towards P as the triangle's; the stiff families
 * as the triangle's: far (the quad at 1e6, or the origin 1e4..1e9
 * away), huge and tiny (everything times 1e200, 1e-200), grazing (the
 * ray within 1e-2..1e-12 of the plane), edges (alpha or beta 0 or 1),
 * vertices (a corner), zerodir (an axis-parallel ray, the quad in the
 * plane z = 1/2 for odd k).
 */
static void
gen_quad(int fam, int k, struct bcase *bc)
{
	double Q[3], u[3], v[3], P[3], o[3], d[3], nn[3], dir[3];
	double al = ref_urand(), be = ref_urand(), L = ref_urange(1, 10);
	double c0 = ref_urange(0.3, 1);
	int i;

	for (i = 0; i < 3; i++)
		Q[i] = ref_urange(-1, 1);
	do {
		ref_unitvec(u);
		ref_unitvec(v);
		ref_cross(u, v, nn);
	} while (nn[0] * nn[0] + nn[1] * nn[1] + nn[2] * nn[2] < 0.09);
	if (k % 3 == 2) {	/* outside, some of them */
		al = ref_urange(-0.2, 1.2);
		be = ref_urange(-0.2, 1.2);
	}
	if (fam == F_ZERODIR && k % 2) {	/* the quad in z = 1/2 */
		Q[2] = 0.5;
		u[2] = v[2] = 0;
		ref_normalize(u);
		ref_normalize(v);
		ref_cross(u, v, nn);
		if (nn[0] * nn[0] + nn[1] * nn[1] + nn[2] * nn[2] < 0.09) {
			ref_set3(u, 1, 0, 0);
			ref_set3(v, 0.6, 0.8, 0);
		}
	}
	if (fam == F_FAR && k % 2 == 0)
		for (i = 0; i < 3; i++)
			Q[i] += 1e6;
	if (fam == F_EDGES) {
		if (k % 2)
			al = (k / 2) % 2;
		else
			be = (k / 2) % 2;
	} else if (fam == F_VERTICES) {
		al = k % 2;
		be = (k / 2) % 2;
	}
	for (i = 0; i < 3; i++)
		P[i] = Q[i] + al * u[i] + be * v[i];
	ref_cross(u, v, nn);
	ref_normalize(nn);
	ref_unitvec(dir);
	if (k & 1)
		c0 = -c0;
	if (fam == F_GRAZING)
		c0 = (k & 1 ? -1 : 1) * pow(10, -ref_urange(2, 12));
	if (fam == F_FAR)
		L = k % 2 ? 1e4 * ref_urange(1, 10) : pow(10, ref_urange(6, 9));
	for (i = 0; i < 3; i++)
		o[i] = P[i] + L * (c0 * nn[i] + (1 - fabs(c0)) * dir[i]);
	if (fam == F_ZERODIR) {
		int ax = k % 2 ? 2 : (k / 2) % 3;
		memcpy(o, P, sizeof o);
		o[ax] -= (k & 4 ? -1 : 1) * L;
	}
	for (i = 0; i < 3; i++)
		d[i] = P[i] - o[i];
	if (fam == F_ZERODIR)
		for (i = 0; i < 3; i++)
			if (d[i] == 0)
				d[i] = k & 8 ? -0.0 : 0.0;
	if (fam == F_HUGE || fam == F_TINY) {
		double sc = fam == F_HUGE ? 1e200 : 1e-200;
		ref_scale3(Q, sc);
		ref_scale3(u, sc);
		ref_scale3(v, sc);
		ref_scale3(o, sc);
	}
	bench_mkray(&bc->ray, o, d);
	memcpy(bc->g.quad.Q, Q, sizeof Q);
	memcpy(bc->g.quad.u, u, sizeof u);
	memcpy(bc->g.quad.v, v, sizeof v);
}

static void
flat_quad(const rc_geom *g, double *x)
{
	memcpy(x, g->quad.Q, 3 * sizeof *x);
	memcpy(x + 3, g->quad.u, 3 * sizeof *x);
	memcpy(x + 6, g->quad.v, 3 * sizeof *x);
}

/*
 * quad: g = Q, u, v.  Ray Tracing: The Next Week's method: n = u x v,
 * t = (n.Q - n.o)/(n.d), p = o + t d, q = p - Q, w = n/(n.n),
 * alpha = w.(q x v), beta = w.(u x q), both in [0, 1].  n is left for
 * the normal.
 */
BARE_INLINE double
quad_t(const double *o, const double *d, const double *g, double *n)
{
	const double *Q = g, *u = g + 3, *v = g + 6;
	double p[3], q[3], c[3], den, t, nn, a, b;
	int i;

	cross3(u, v, n);
	den = dot3(n, d);
	if (den == 0)
		return -1;
	t = (dot3(n, Q) - dot3(n, o)) / den;
	if (!(t >= 0))
		return -1;
	put_point(o, d, t, p);
	for (i = 0; i < 3; i++)
		q[i] = p[i] - Q[i];
	nn = dot3(n, n);
	cross3(q, v, c);
	a = dot3(n, c) / nn;
	cross3(u, q, c);
	b = dot3(n, c) / nn;
	if (!(a >= 0 && a <= 1 && b >= 0 && b <= 1))
		return -1;
	return t;
}

static double
bare_quad_hit(const double *o, const double *d, const double *g, double *out)
{
	double n[3];

	(void)out;
	return quad_t(o, d, g, n) >= 0;
}

static double
bare_quad_t(const double *o, const double *d, const double *g, double *out)
{
	double n[3];

	(void)out;
	return quad_t(o, d, g, n);
}

static double
bare_quad_all(const double *o, const double *d, const double *g, double *out)
{
	double n[3], t = quad_t(o, d, g, n), len;
	int i;

	if (t >= 0) {
		put_point(o, d, t, out);
		len = sqrt(dot3(n, n));
		for (i = 0; i < 3; i++)
			out[3 + i] = n[i] / len;
	}
	return t;
}


typedef int quad_api(const rc_ray *, const rc_parallelogram *, unsigned, int,
    rc_result *);
static quad_api *volatile vp_quad = rc_ray_quad;

static double
api_quad(const struct bcase *cs, long n, unsigned need, int m)
{
	quad_api *f = vp_quad;

	BENCH_API_LOOP(f, quad);
}

/*
 * The quad's reference in __float128 (113 bits): with a = Q - o (exact:
 * the bench's differences lose fewer than 60 bits), X = d.(a x u),
 * Y = d.(a x v), N = d.(u x v), num = a.(u x v), each a sum of
 * products of three doubles, within a relative 2^-105 or so of its
 * magnitudes; inside iff X, N - X, -Y, Y + N have no sign opposite to
 * N's (kernel's edge functions), t = num/N.  A case where one of them
 * is within 2^-90 of its magnitudes (a ray within rounding of an edge,
 * or of parallel) is ill-conditioned for the reference: skipped.
 */
static void
ref_qd(const struct bcase *bc, struct rans *ra)
{
	const double *o = bc->ray.o, *d = bc->ray.d;
	const rc_parallelogram *g = &bc->g.quad;
	ref_q a[3], X = 0, Y = 0, N = 0, num = 0, mX = 0, mY = 0, mN = 0, mn = 0;
	ref_q e[4], tol = (ref_q)0x1p-90;
	int i, sN, out = 0;

	for (i = 0; i < 3; i++)
		a[i] = (ref_q)g->Q[i] - (ref_q)o[i];
	for (i = 0; i < 3; i++) {
		int j = (i + 1) % 3, k = (i + 2) % 3;
		ref_q xu = a[j] * g->u[k] - a[k] * g->u[j];
		ref_q xv = a[j] * g->v[k] - a[k] * g->v[j];
		ref_q nv = (ref_q)g->u[j] * g->v[k] - (ref_q)g->u[k] * g->v[j];
		ref_q nm = ref_fabsq((ref_q)g->u[j] * g->v[k]) +
		    ref_fabsq((ref_q)g->u[k] * g->v[j]);

		X += d[i] * xu;
		Y += d[i] * xv;
		N += d[i] * nv;
		num += a[i] * nv;
		mX += ref_fabsq(d[i] * a[j] * g->u[k]) +
		    ref_fabsq(d[i] * a[k] * g->u[j]);
		mY += ref_fabsq(d[i] * a[j] * g->v[k]) +
		    ref_fabsq(d[i] * a[k] * g->v[j]);
		mN += ref_fabsq((ref_q)d[i]) * nm;
		mn += ref_fabsq(a[i]) * nm;
	}
	e[0] = X;
	e[1] = N - X;
	e[2] = -Y;
	e[3] = Y + N;
	ra->skip = ref_fabsq(N) <= tol * mN || ref_fabsq(num) <= tol * mn;
	if (ref_fabsq(e[0]) <= tol * (mX + mN) ||
	    ref_fabsq(e[1]) <= tol * (mX + mN) ||
	    ref_fabsq(e[2]) <= tol * (mY + mN) ||
	    ref_fabsq(e[3]) <= tol * (mY + mN))
		ra->skip = 1;
	if (N == 0)
		return;
	sN = N > 0 ? 1 : -1;
	for (i = 0; i < 4; i++)
		out |= sN * e[i] < 0;
	if (!out) {
		ref_q t = num / N;

		bench_front(&t, 1, ra);
	}
}

static int
words_quad(const rc_geom *g, char *b, size_t n)
{
	return snprintf(b, n, " Q=%a,%a,%a u=%a,%a,%a v=%a,%a,%a",
	    g->quad.Q[0], g->quad.Q[1], g->quad.Q[2], g->quad.u[0],
	    g->quad.u[1], g->quad.u[2], g->quad.v[0], g->quad.v[1],
	    g->quad.v[2]);
}

static const struct bench_prim bench_quad = {
	fams_quad, gen_quad, flat_quad,
	{ bare_quad_hit, bare_quad_t, bare_quad_all },
	api_quad, ref_qd, words_quad
};

/* ------------------------------------------------------------------ */
/* The quad's row of the table (prim.c's prims[] points to it) */

const struct prim_desc prim_quad = {
	.name = "quad",
	.help = "o, d, Q (corner), u, v: the parallelogram\n"
	    "Q + alpha u + beta v, 0 <= alpha, beta <= 1; 3D only",
	.params = params_quad,
	.lib = RC_PRIM_QUAD,
	.degenerate = "quad is degenerate (u and v are parallel, or one is "
	    "zero: u x v = 0)",
	.degenerate_param = "v",
	.build = build_quad,
	.kernel = kernel_quad,
	.run = run_ray,
	.hit = hit_ray,
	.text = show_quad,
	.brief = brief_ray,
	.json_hits = json_hits_ray,
	.json_steps = json_quad,
	.json_exact = json_exact_quad,
	.exact = exact_quad,
	.typed_steps = typed_steps_quad,
	.typed_normal = typed_normal_quad,
	.bounds = bounds_quad,
	.bench = &bench_quad,
	.svg = svg_quad
};
