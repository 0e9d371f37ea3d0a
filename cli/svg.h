/*
 * svg.h: --svg=FILE, the picture of one exercise (svg.c).  The
 * primitives' drawing hooks are in prim.h with the other hooks.
 */
#ifndef SVG_H
#define SVG_H

#include <stddef.h>

#include "cli.h"

/*
 * Draw the exercise ex (built and run with RC_NEED_EVERYTHING; its
 * primitive has an svg hook) into path: "-" is stdout; any other path
 * is written to a temporary file beside it and renamed, so that a
 * failed run leaves no partial file.  0, or -1 with a one-line message
 * in err.  The same exercise and options give the same bytes.
 */
int	svg_write(const struct exercise *ex, const struct opts *op,
	    const char *path, char *err, size_t n);

/*
 * For the svg hook of a primitive's own file (cli/disk.c): a flat
 * primitive's two views, as the triangle's, and what to draw in them.
 * A draw function is called per panel (and for an inset) with the
 * panel; svg_to_px maps a point to its pixels there, svg_scale is its
 * pixels per unit, svg_inset says the panel is the small inset;
 * svg_printf writes SVG as svg.c's own writer does (%c a pixel, %g a
 * label number, %r a number exactly, %s markup, %e escaped text, %d).
 */
struct panel;
typedef void svg_draw_fn(struct svg *sv, const struct panel *pn,
    const void *ctx);
struct svg_flat {
	const double *n;	/* the plane's normal, any length */
	const double *q0;	/* a point of the plane: the plane view's centre */
	const double *e1;	/* a unit vector in the plane: its x axis */
	const double (*fit)[3];	/* nfit points of the primitive, fitted */
	int nfit;
	const double *p;	/* the line's point on the plane, or NULL */
	svg_draw_fn *edge, *flat;	/* what each view draws */
	const void *ctx;
	const char *edge_title, *flat_title;
};
void	svg_flat_views(struct svg *sv, const struct exercise *ex,
	    const struct svg_flat *fl);
void	svg_printf(struct svg *sv, const char *fmt, ...);
void	svg_to_px(const struct panel *pn, const double *p, double *xy);
double	svg_scale(const struct panel *pn);
int	svg_inset(const struct panel *pn);
/* a dot with its name (class cls), a label, the plane n.p = k's line */
void	svg_mark(struct svg *sv, const struct panel *pn, const double *p,
	    const char *name, const char *cls);
void	svg_label(struct svg *sv, double x, double y, const char *anchor,
	    const char *text);
void	svg_plane_line(struct svg *sv, const struct panel *pn,
	    const double *n, double k, const char *attrs);

/*
 * The pieces of svg.c for a primitive whose picture hook lives in its
 * own file (cli/quad.c), each the svg.c helper of the same name: a
 * panel's drawing, in view coordinates turned into pixels (svk_to_px);
 * svk_inset is 1 in the small inset of a broken scale (no labels).
 */
typedef void svk_draw_fn(struct svg *sv, const struct panel *pn,
    const void *ctx);
struct svk_flat {
	const double *nu;		/* the plane's unit normal */
	const double *q0, *e1, *e2;	/* the plane view's origin and axes */
	svk_draw_fn *edge, *plane;	/* the two views' drawings */
	const void *ctx;
	const char *plane_title;
	const double (*pts)[3];		/* the primitive's points */
	int npts;
	const double *p;		/* the ray's point in the plane, or NULL */
};
int	svk_ascii(const struct svg *sv);
int	svk_inset(const struct panel *pn);
void	svk_to_px(const struct panel *pn, const double *p, double *xy);
void	svk_point(struct svg *sv, const struct panel *pn, const double *p,
	    const char *name, const char *cls);
/* text at p's pixel plus (dx, dy); nothing in an inset */
void	svk_label(struct svg *sv, const struct panel *pn, const double *p,
	    double dx, double dy, const char *anchor, const char *text);
/* a closed path through p[0..n-1]; attrs its SVG attributes */
void	svk_polygon(struct svg *sv, const struct panel *pn,
	    const double (*p)[3], int n, const char *attrs);
void	svk_segment(struct svg *sv, const struct panel *pn, const double *a,
	    const double *b, const char *attrs);
void	svk_outside_mark(struct svg *sv, const struct panel *pn,
	    const double *p);
void	svk_edge_on(struct svg *sv, const struct panel *pn, const double *n,
	    double k, const double (*pts)[3], int npts);
void	svk_hit_dot(struct svg *sv, const struct panel *pn);
void	svk_flat(struct svg *sv, const struct svk_flat *fl);

#endif
