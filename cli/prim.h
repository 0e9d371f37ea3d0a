/*
 * prim.h: the hooks of the primitives' table rows (prim.c) that live
 * with their kind of output: the derivations (show.c), the JSON
 * (json.c), the exact engine (exact.c) and the pictures (svg.c).  Only prim.c calls them
 * directly; everything else goes through prims[].
 */
#ifndef PRIM_H
#define PRIM_H

#include "cli.h"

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

/* the exercise as typed (typed.c): a typed hit's normal and part where
   the library has none paired with it, and the steps rounded from X */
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

#endif
