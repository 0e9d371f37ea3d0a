/*
 * status.c: names of statuses, methods and cases, and the hit bookkeeping
 * that every kernel shares.  Nothing here is specific to a primitive, so
 * linking it brings in no other primitive's code.
 */
#include <string.h>

#include "internal.h"

static const char *const status_text[RC_NSTATUS] = {
	[RC_OK] = "success",
	[RC_ENULL] = "null pointer argument",
	[RC_ENONFINITE] = "input is not a finite number",
	[RC_EDIM] = "wrong dimension",
	[RC_EMETHOD] = "method not available for this primitive",
	[RC_EDIRECTION] = "direction must not be the zero vector",
	[RC_ERADIUS] = "radius must be positive",
	[RC_ENORMAL] = "normal must not be the zero vector",
	[RC_EAXIS] = "axis must not be the zero vector",
	[RC_EHEIGHT] = "height must be positive",
	[RC_EBOX] = "min must not exceed max on any axis",
	[RC_EDEGENERATE] = "triangle is degenerate (collinear or coincident vertices; quad: u x v = 0)",
	[RC_EINTERVAL] = "tmin must be finite and not exceed tmax",
};

const char *
rc_strerror(int status)
{
	if (status < 0 || status >= RC_NSTATUS)
		return "unknown status";
	return status_text[status];
}

static const char *const method_names[RC_NMETHOD] = {
	[RC_METHOD_STABLE] = "stable",
	[RC_METHOD_TEXTBOOK] = "textbook",
	[RC_METHOD_QROOTS] = "qroots",
	[RC_METHOD_HAINES] = "haines",
	[RC_METHOD_MT] = "mt",
	[RC_METHOD_INVERSE] = "inverse",
	[RC_METHOD_GEOMETRIC] = "geometric",
};

const char *
rc_method_name(int method)
{
	if (method < 0 || method >= RC_NMETHOD)
		return NULL;
	return method_names[method];
}

int
rc_method_lookup(const char *name)
{
	int i;

	if (name == NULL)
		return -1;
	for (i = 0; i < RC_NMETHOD; i++)
		if (strcmp(name, method_names[i]) == 0)
			return i;
	return -1;
}

/* Which methods each primitive has (bit m for method m), from
   raycalc.h's one list. */
#define PRIM_METHODS_(N, n, m) [RC_PRIM_##N] = (m),
static const unsigned prim_methods[RC_NPRIM] = {
	RC_PRIM_LIST(PRIM_METHODS_)
};

int
rc_method_ok(int prim, int method)
{
	if (prim < 0 || prim >= RC_NPRIM || method < 0 ||
	    method >= RC_NMETHOD)
		return 0;
	return (prim_methods[prim] >> method) & 1;
}

void
rc_ray_init(rc_ray *ray, const double o[3], const double d[3], int dim)
{
	int i;

	for (i = 0; i < 3; i++) {
		ray->o[i] = o[i];
		ray->d[i] = d[i];
	}
	ray->dim = dim;
	ray->tmin = 0;
	ray->tmax = INFINITY;
}

static const char *const case_names[RC_NCASE] = {
	[RC_CASE_NONE] = "none",
	[RC_CASE_ONE] = "one",
	[RC_CASE_TWO] = "two",
	[RC_CASE_PARALLEL] = "parallel",
	[RC_CASE_CONTAINED] = "contained",
	[RC_CASE_INSIDE] = "inside",
	[RC_CASE_OUTSIDE] = "outside",
	[RC_CASE_HIT] = "hit",
	[RC_CASE_MISS] = "miss",
	[RC_CASE_BEHIND] = "behind",
};

const char *
rc_case_name(int kase)
{
	if (kase < 0 || kase >= RC_NCASE)
		return NULL;
	return case_names[kase];
}

/*
 * Order the hits by t (there are at most two; ties keep their order) and
 * pick the first front one, whose front flag the kernel decided exactly.
 */
void
rc__finish_hits(rc_result *res)
{
	int i;

	if (res->nhits == 2 && res->hits[1].t < res->hits[0].t) {
		rc_hit h = res->hits[0];

		res->hits[0] = res->hits[1];
		res->hits[1] = h;
	}
	res->nearest = -1;
	res->hit = 0;
	for (i = 0; i < res->nhits; i++)
		if (res->hits[i].front) {
			res->nearest = i;
			res->hit = 1;
			break;
		}
}

int
rc__ray_in(const rc_ray *ray, int need3, double o[3], double d[3],
    const struct rc__in *in, int nin)
{
	uint64_t m, a;
	int k, i;

	if (ray->dim != 3 && (need3 || ray->dim != 2))
		return RC_EDIM;
	rc__vec_in(ray->o, ray->dim, o);
	rc__vec_in(ray->d, ray->dim, d);
	m = rc__amax3(o);
	a = rc__amax3(d);
	m = m > a ? m : a;
	if (m >= RC_BITS_INF || isnan(ray->tmin) || isnan(ray->tmax))
		return RC_ENONFINITE;
	if (isinf(ray->tmin) || ray->tmin > ray->tmax)
		return RC_EINTERVAL;
	a = rc__abits(ray->tmin);
	m = m > a ? m : a;
	if (ray->tmax < INFINITY) {
		a = rc__abits(ray->tmax);
		m = m > a ? m : a;
	}
	for (k = 0; k < nin; k++)
		for (i = 0; i < in[k].n; i++) {
			a = rc__abits(in[k].v[i]);
			m = m > a ? m : a;
		}
	if (m >= RC_BITS_INF)
		return RC_ENONFINITE;
	if (rc__zero3(d))
		return RC_EDIRECTION;
	return RC_OK;
}
