/*
 * cli.h: the parsed exercise that main.c hands to the printers.  The
 * printers only read it: every number they print was computed by lib/.
 */
#ifndef CLI_H
#define CLI_H

#include "raycalc.h"

enum prim {
	P_SPHERE, P_PLANE, P_TRIANGLE, P_BOX, P_CYLINDER, P_BARYCENTRIC,
	P_NPRIM
};

struct opts {
	int json, brief, ascii, digits, errors;
	int method;		/* enum rc_method */
};

struct exercise {
	int prim;		/* enum prim */
	int dim;		/* 2 or 3 */
	rc_ray ray;
	rc_sphere sphere;
	rc_plane plane;
	rc_triangle tri;	/* also A, B, C of barycentric */
	rc_box box;
	rc_cylinder cyl;
	double p[3];		/* barycentric: the point */
	rc_result res;		/* all but barycentric */
	rc_bary_result bres;	/* barycentric */
};

/* Name of the primitive as the header line says it ("circle" in 2D). */
const char *prim_title(const struct exercise *ex);
extern const char *const prim_names[P_NPRIM];

/* True when the exercise's answer is a hit / inside (exit status 0). */
int	exercise_hit(const struct exercise *ex);

void	show_text(const struct exercise *ex, const struct opts *op);
void	show_brief(const struct exercise *ex);
void	show_json(const struct exercise *ex, const struct opts *op);

#endif
