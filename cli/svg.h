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
/* A unit vector in the plane across the unit nu: the coordinate axis
   most across nu, its part along nu taken out. */
void	svg_in_plane(const double *nu, double *u);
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

/* whether labels are ASCII (--ascii) */
int	svg_ascii(const struct svg *sv);
/* text at p's pixel plus (dx, dy); nothing in an inset */
void	svg_label_at(struct svg *sv, const struct panel *pn, const double *p,
	    double dx, double dy, const char *anchor, const char *text);
/* a closed path through p[0..n-1]; attrs its SVG attributes */
void	svg_polygon(struct svg *sv, const struct panel *pn,
	    const double (*p)[3], int n, const char *attrs);
void	svg_segment(struct svg *sv, const struct panel *pn, const double *a,
	    const double *b, const char *attrs);
/* the cross of a point of the plane beyond the primitive */
void	svg_outside_mark(struct svg *sv, const struct panel *pn,
	    const double *p);
/* a flat primitive edge-on: the plane n.p = k, and the stretch of it
   that the points pts[0..npts-1] cover */
void	svg_edge_on(struct svg *sv, const struct panel *pn, const double *n,
	    double k, const double (*pts)[3], int npts);
/* the dot of the nearest hit in the panel */
void	svg_hit_dot(struct svg *sv, const struct panel *pn);

#endif
