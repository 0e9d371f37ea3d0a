/*
 * test_need.c: the need mask computes no more than asked (issue 5).
 * (Placeholder: the checks are being written.)
 */
#include "check.h"
#include "raycalc.h"

int
main(void)
{
	rc_ray r = { { 0, 0, -5 }, { 0, 0, 1 }, 3 };
	rc_sphere s = { { 0, 0, 0 }, 1 };
	rc_result res;

	rc_ray_sphere(&r, &s, RC_NEED_HIT, RC_METHOD_STABLE, &res);
	/* hand: the ray from z = -5 along +z meets the unit sphere at t = 4 */
	CHECK("need-1.1", "hit only: verdict", res.hit == 1);
	CHECK_EXIT();
}
