/*
 * sphere_only.c: a small program that uses only the sphere kernel of
 * libraycalc (so only the sphere code and the shared numerics are linked
 * in: no triangle, box, cylinder or plane code).
 *
 * It shoots a few rays at the unit sphere at the origin, asking for the
 * nearest t and the point (RC_NEED_T | RC_NEED_POINT) with the default,
 * robust method, and shows the error message for a bad radius.
 *
 * Build and run:  make build/example_sphere && build/example_sphere
 *
 * Output:
 *   ray o=(0, 0, -5) d=(0, 0, 1): t = 4  point = (0, 0, -1)
 *   ray o=(0, 0, 0) d=(0, 0.5, 0): t = 2  point = (0, 1, 0)
 *   ray o=(-2, 1, 0) d=(1, 0, 0): t = 2  point = (0, 1, 0)
 *   ray o=(0, 2, -5) d=(0, 0, 1): miss
 *   ray o=(0, 0, 5) d=(0, 0, 1): miss
 *   ray o=(0, 0.5, -5) d=(0, 0, 1): t = 4.1339745962155616  point = (0, 0.5, -0.86602540378443837)
 *   sphere r=-1: error: radius must be positive
 *
 * The sixth ray has an irrational answer: t = 5 - sqrt(3)/2 =
 * 4.1339745962155614 (17 digits), whose nearest double prints as
 * 4.1339745962155616; the point is o + t*d with that t, rounded once.
 */
#include <math.h>
#include <stdio.h>

#include "raycalc.h"

static void
shoot(const rc_ray *ray, const rc_sphere *s)
{
	rc_result res;
	int st;

	st = rc_ray_sphere(ray, s, RC_NEED_T | RC_NEED_POINT,
	    RC_METHOD_STABLE, &res);
	if (s->r != 1)
		printf("sphere r=%.17g: ", s->r);
	else
		printf("ray o=(%.17g, %.17g, %.17g) d=(%.17g, %.17g, %.17g): ",
		    ray->o[0], ray->o[1], ray->o[2],
		    ray->d[0], ray->d[1], ray->d[2]);
	if (st != RC_OK) {
		printf("error: %s\n", rc_strerror(st));
		return;
	}
	if (!res.hit) {
		printf("miss\n");
		return;
	}
	const rc_hit *h = &res.hits[res.nearest];
	printf("t = %.17g  point = (%.17g, %.17g, %.17g)\n",
	    h->t, h->point[0], h->point[1], h->point[2]);
}

int
main(void)
{
	static const rc_ray rays[] = {
		{ { 0, 0, -5 }, { 0, 0, 1 }, 3, 0, INFINITY },	/* two hits: t = 4, 6 */
		{ { 0, 0, 0 }, { 0, 0.5, 0 }, 3, 0, INFINITY },	/* from the centre */
		{ { -2, 1, 0 }, { 1, 0, 0 }, 3, 0, INFINITY },	/* tangent at (0, 1, 0) */
		{ { 0, 2, -5 }, { 0, 0, 1 }, 3, 0, INFINITY },	/* passes beside */
		{ { 0, 0, 5 }, { 0, 0, 1 }, 3, 0, INFINITY },	/* sphere behind */
		{ { 0, 0.5, -5 }, { 0, 0, 1 }, 3, 0, INFINITY },	/* t = 5 - sqrt(3)/2 */
	};
	const rc_sphere unit = { { 0, 0, 0 }, 1 };
	const rc_sphere bad = { { 0, 0, 0 }, -1 };
	size_t i;

	for (i = 0; i < sizeof rays / sizeof rays[0]; i++)
		shoot(&rays[i], &unit);
	shoot(&rays[0], &bad);
	return 0;
}
