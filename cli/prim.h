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

void	show_sphere(const struct exercise *ex, const struct opts *op);
void	show_plane(const struct exercise *ex, const struct opts *op);
void	show_triangle(const struct exercise *ex, const struct opts *op);
void	show_box(const struct exercise *ex, const struct opts *op);
void	show_cylinder(const struct exercise *ex, const struct opts *op);
void	show_bary(const struct exercise *ex, const struct opts *op);

void	json_hits_ray(const struct exercise *ex, const struct opts *op);
void	json_hits_bary(const struct exercise *ex, const struct opts *op);
void	json_sphere(const struct exercise *ex);
void	json_plane(const struct exercise *ex);
void	json_triangle(const struct exercise *ex);
void	json_box(const struct exercise *ex);
void	json_cylinder(const struct exercise *ex);
void	json_bary(const struct exercise *ex);
/* sphere and cylinder share the quadratic's exact keys */
void	json_exact_quadric(const struct exercise *ex);
void	json_exact_plane(const struct exercise *ex);
void	json_exact_triangle(const struct exercise *ex);
void	json_exact_box(const struct exercise *ex);
void	json_exact_bary(const struct exercise *ex);

/* the pictures (svg.c): the views of each, in raycalc(1) */
void	svg_sphere(const struct exercise *ex, struct svg *sv);
void	svg_plane(const struct exercise *ex, struct svg *sv);
void	svg_triangle(const struct exercise *ex, struct svg *sv);
void	svg_box(const struct exercise *ex, struct svg *sv);
void	svg_cylinder(const struct exercise *ex, struct svg *sv);
void	svg_bary(const struct exercise *ex, struct svg *sv);

void	exact_sphere(const struct exercise *ex, struct exact *X);
void	exact_plane(const struct exercise *ex, struct exact *X);
void	exact_triangle(const struct exercise *ex, struct exact *X);
void	exact_box(const struct exercise *ex, struct exact *X);
void	exact_cylinder(const struct exercise *ex, struct exact *X);
void	exact_bary(const struct exercise *ex, struct exact *X);

/*
 * A primitive in a file of its own (cli/quad.c): its hooks, and the
 * pieces of show.c (sk_), json.c (jk_) and exact.c (xk_) that they
 * call, each the helper of the same name there.  sk_exact and jk_exact
 * are the exact values of the exercise being printed (NULL without).
 */
extern const struct pdef params_quad[];
extern const struct bench_prim bench_quad;	/* in bench.c (see there) */
int	quad_build(const struct pval *pv, struct exercise *ex, char *err,
	    size_t n);
int	quad_kernel(const rc_ray *ray, const union geom *g, unsigned need,
	    int method, rc_result *res);
void	quad_show(const struct exercise *ex, const struct opts *op);
void	quad_json(const struct exercise *ex);
void	quad_json_exact(const struct exercise *ex);
void	quad_exact(const struct exercise *ex, struct exact *X);
int	quad_bounds(const union geom *g, double *lo, double *hi,
	    double *slack);
void	quad_svg(const struct exercise *ex, struct svg *sv);
#define QUAD_DEGENERATE "quad is degenerate (u and v are parallel, " \
	"or one is zero: u x v = 0)"

const struct exact *sk_exact(void);
const xs *sk_xh_t(int i);
void	sk_header_ray(const struct exercise *ex);
void	sk_echo(const struct exercise *ex, const char *name, const double *v,
	    int vec);
void	sk_method_line(const struct opts *op);
void	sk_xn(const xs *v, double x);
void	sk_xd(const xs *v, double x);
void	sk_xd_p(const xs *v, double x);
void	sk_xvec(const xs *v, const double *x);
int	sk_xsgn(const xs *v, double f);
void	sk_show_t(const char *label, const rc_hit *h, const struct opts *op,
	    const xs *v);
void	sk_points(const struct exercise *ex, int step);
/* the unit normal step of a flat primitive, the face from sg = sign(d.n) */
void	sk_flat_normals(const struct exercise *ex, int step,
	    const char *formula, int sg);
void	sk_flags_notes(const struct exercise *ex);
void	sk_verdict(const struct exercise *ex, int step, const char *what);

const struct exact *jk_exact(void);
void	jk_num(const char *k, double x);
void	jk_bool(const char *k, int b);
void	jk_str(const char *k, const char *s);
void	jk_vec(const char *k, const double *v, int n);
void	jk_xstr(const char *k, const xs *v);
void	jk_xarr(const char *k, const xs *v, int n);
void	jk_xnum_arr(const char *k, const xs *v, int n);

void	xk_param(const struct exercise *ex, int i, const double *dflt, xs *v,
	    int n, struct exact *X);
xs	xk_int(int n);
xs	xk_sub(xs x, xs y);
xs	xk_div(xs x, xs y);
xs	xk_dot(const xs *x, const xs *y, int n);
void	xk_vsub(const xs *x, const xs *y, xs *r, int n);
void	xk_cross(const xs *x, const xs *y, xs *r);
void	xk_point(const xs *o, const xs *d, xs t, xs *p, int n);
int	xk_sgn(struct exact *X, xs v);
void	xk_verdict(struct exact *X, const char *what, int exact, int lib);
int	xk_check(struct exact *X, const char *name, const xs *v, double x,
	    double err);
void	xk_set_hit(struct exact *X, const xs *o, const xs *d, xs t, int n);
void	xk_pair_hits(const struct exercise *ex, struct exact *X);

#endif
