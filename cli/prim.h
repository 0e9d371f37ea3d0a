/*
 * prim.h: the hooks of the primitives' table rows (prim.c) that live
 * with their kind of output: the derivations (show.c), the JSON
 * (json.c), the exact engine (exact.c) and the pictures (svg.c).  Only prim.c calls them
 * directly; everything else goes through prims[].
 */
#ifndef PRIM_H
#define PRIM_H

#include "cli.h"
#include "exact.h"
#include "jw.h"
#include "ref.h"

/*
 * The printer context of a derivation (show.c sets it up for each
 * exercise, and every text printer and helper takes it): the exact
 * values (NULL under --no-exact) and the style and --digits they are
 * written in; the exercise shown, the one given or (typed set) the
 * exercise as typed, whose answer and hits are the exact engine's
 * (typed.c) when its run was complete, its hits then X->hit[] one to
 * one; and xround, set for the default method, whose decimals are the
 * exact values rounded (another method's derivation shows the numbers
 * that method computes, beside the exact forms).
 */
struct show {
	struct exact *X;
	int xstyle, xdigits;
	struct exercise tx;
	int typed;
	int xround;
};

void	show_sphere(const struct show *S, const struct exercise *ex,
	    const struct opts *op);
void	show_plane(const struct show *S, const struct exercise *ex,
	    const struct opts *op);
void	show_triangle(const struct show *S, const struct exercise *ex,
	    const struct opts *op);
void	show_box(const struct show *S, const struct exercise *ex,
	    const struct opts *op);
void	show_cylinder(const struct show *S, const struct exercise *ex,
	    const struct opts *op);
void	show_bary(const struct show *S, const struct exercise *ex,
	    const struct opts *op);
/* The methods with a derivation of their own (struct pmethod). */
void	show_geometric(const struct show *S, const struct exercise *ex);
void	show_mt(const struct show *S, const struct exercise *ex);
/* In a row's text hook after its header: the derivation of ex's method
   when it has one of its own (1), else 0 (the row's follows). */
int	method_text(const struct show *S, const struct exercise *ex);

/*
 * The printer context of one JSON object (json.c sets it up for each
 * exercise, and every JSON writer and hook takes it): the writer
 * (jw.h), the exact values (NULL under --no-exact; exact.h has the
 * grammar) and --digits.
 */
struct jout {
	struct jw w;
	const struct exact *X;
	int digits;
};

void	json_hits_ray(struct jout *J, const struct exercise *ex,
	    const struct opts *op);
void	json_geometric(struct jout *J, const struct exercise *ex);
void	json_mt(struct jout *J, const struct exercise *ex);
/* In a row's json_steps hook: the steps of ex's method when it has a
   derivation of its own (1), else 0. */
int	method_json(struct jout *J, const struct exercise *ex);
void	json_hits_bary(struct jout *J, const struct exercise *ex,
	    const struct opts *op);
void	json_sphere(struct jout *J, const struct exercise *ex);
void	json_plane(struct jout *J, const struct exercise *ex);
void	json_triangle(struct jout *J, const struct exercise *ex);
void	json_box(struct jout *J, const struct exercise *ex);
void	json_cylinder(struct jout *J, const struct exercise *ex);
void	json_bary(struct jout *J, const struct exercise *ex);
/* sphere and cylinder share the quadratic's exact keys */
void	json_exact_quadric(struct jout *J, const struct exercise *ex);
void	json_exact_plane(struct jout *J, const struct exercise *ex);
void	json_exact_triangle(struct jout *J, const struct exercise *ex);
void	json_exact_box(struct jout *J, const struct exercise *ex);
void	json_exact_bary(struct jout *J, const struct exercise *ex);

/* the pictures (svg.c): the views of each, in raycalc(1) */
void	svg_sphere(const struct exercise *ex, struct svg *sv);
void	svg_plane(const struct exercise *ex, struct svg *sv);
void	svg_triangle(const struct exercise *ex, struct svg *sv);
void	svg_box(const struct exercise *ex, struct svg *sv);
void	svg_cylinder(const struct exercise *ex, struct svg *sv);
void	svg_bary(const struct exercise *ex, struct svg *sv);

/* the exercise as typed (typed.c): a typed hit's normal and part where
   the library has none paired with it, and the steps rounded from X;
   typed_round, *x = v correctly rounded when v is valid and its double
   finite (1), else *x unchanged (0) */
int	typed_round(const xs *v, double *x);
void	typed_normal_sphere(const struct exercise *ex, const struct exact *X,
	    int i, rc_hit *h);
void	typed_normal_plane(const struct exercise *ex, const struct exact *X,
	    int i, rc_hit *h);
void	typed_normal_triangle(const struct exercise *ex, const struct exact *X,
	    int i, rc_hit *h);
void	typed_normal_box(const struct exercise *ex, const struct exact *X,
	    int i, rc_hit *h);
void	typed_normal_cylinder(const struct exercise *ex, const struct exact *X,
	    int i, rc_hit *h);
void	typed_steps_sphere(const struct exercise *ex, const struct exact *X,
	    rc_result *r);
void	typed_steps_plane(const struct exercise *ex, const struct exact *X,
	    rc_result *r);
void	typed_steps_triangle(const struct exercise *ex, const struct exact *X,
	    rc_result *r);
void	typed_steps_box(const struct exercise *ex, const struct exact *X,
	    rc_result *r);
void	typed_steps_cylinder(const struct exercise *ex, const struct exact *X,
	    rc_result *r);

void	exact_sphere(const struct exercise *ex, struct exact *X);
void	exact_plane(const struct exercise *ex, struct exact *X);
void	exact_triangle(const struct exercise *ex, struct exact *X);
void	exact_box(const struct exercise *ex, struct exact *X);
void	exact_cylinder(const struct exercise *ex, struct exact *X);
void	exact_bary(const struct exercise *ex, struct exact *X);


/*
 * For the hooks of a primitive's own file (cli/disk.c), the pieces the
 * built-in ones are printed with.  show_*: from a text hook only, with
 * the hook's S (show.c has set up the exact values: show_exact, NULL
 * under --no-exact, and show_xhit(S, i), the exact hit paired with
 * ex->res.hits[i] or NULL); the
 * header line "ray–TITLE   r(t) = ..." and ",  NAME = VALUE" as typed;
 * a value with its exact form (xn), its decimal alone (xd, xd_p in
 * parentheses when negative), a vector (xvec), an exact sign; a hit's
 * t (with --errors its bound); the points step; the unit normal step of
 * a flat primitive (sg the sign of d.n); the last step and the notes.
 */
const struct exact *show_exact(const struct show *S);
const struct xhit *show_xhit(const struct show *S, int i);
void	show_header(const struct exercise *ex, const char *title);
void	show_header_ray(const struct exercise *ex);
void	show_echo(const struct exercise *ex, const char *name, const double *v,
	    int vec);
void	show_method_line(const struct show *S, const struct opts *op);
void	show_xn(const struct show *S, const xs *v, double x);
void	show_xd(const struct show *S, const xs *v, double x);
void	show_xd_p(const struct show *S, const xs *v, double x);
void	show_xvec(const struct show *S, const xs *v, const double *x);
int	show_xsgn(const xs *v, double f);
void	show_hit_t(const struct show *S, const char *label, const rc_hit *h,
	    const struct opts *op, const xs *v);
void	show_points(const struct show *S, const struct exercise *ex, int step);
void	show_flat_normal(const struct show *S, const struct exercise *ex,
	    int step, const char *formula, int sg);
void	show_verdict(const struct show *S, const struct exercise *ex, int step,
	    const char *what);
void	show_flags_notes(const struct show *S, const struct exercise *ex);
/*
 * json_*: from a json_steps or json_exact hook only, with the hook's J:
 * a key and its value, written through J's writer (jw.h); json_exact,
 * the exact values (NULL under --no-exact); json_xstr and json_xarr, an
 * exact value as its string and an array of n of them (nothing when one
 * is not exact).
 */
void	json_num(struct jout *J, const char *k, double x);
void	json_bool(struct jout *J, const char *k, int b);
void	json_str(struct jout *J, const char *k, const char *s);
void	json_vec(struct jout *J, const char *k, const double *v, int n);
const struct exact *json_exact(struct jout *J);
void	json_xstr(struct jout *J, const char *k, const xs *v);
void	json_xarr(struct jout *J, const char *k, const xs *v, int n);
void	json_xnum_arr(struct jout *J, const char *k, const xs *v, int n);

#endif
