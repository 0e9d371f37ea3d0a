/*
 * bench.h: what a primitive gives the benchmark (bench.c), through its
 * row of the table (prim_desc.bench): its families of cases, a generator
 * of each, its numbers flattened for bare, bare's three functions, the
 * timed loop through the library, the __float128 reference and its
 * words for a report.  A primitive whose file defines these touches
 * neither bench.c nor this header.
 */
#ifndef BENCH_H
#define BENCH_H

#include <time.h>

#include "cli.h"
#include "ref.h"

/* A case: a ray and the primitive. */
struct bcase {
	rc_ray ray;
	rc_geom g;
};

/* bare's functions: o, d, g the primitive's numbers (flatten's order),
   out its answer; the return value is the sink */
typedef double bare_fn(const double *o, const double *d, const double *g,
    double *out);
enum { N_HIT, N_T, N_EVERY, NNEED };

/* The families of cases (bench.c names them "well", "far", ...). */
enum fam {
	F_WELL, F_FAR, F_SURFACE, F_HUGE, F_TINY, F_GRAZING, F_ZERODIR,
	F_EDGES, F_VERTICES, F_NEEDLE, F_CAPPED, F_OPEN, F_NFAM
};

/* The reference's answer for a case: skip (ill-conditioned for it),
   hit, and the nearest front t. */
#if REF_HAVE_Q
struct rans {
	int skip, hit;
	ref_q t;
};
#else
struct rans;
#endif

struct bench_prim {
	const int *fams;	/* enum fam, F_WELL first, -1 terminated */
	void	(*gen)(int fam, int k, struct bcase *bc);
	void	(*flatten)(const rc_geom *g, double *x);
	bare_fn *bare[NNEED];
	double	(*api)(const struct bcase *cs, long n, unsigned need, int m);
	void	(*reference)(const struct bcase *bc, struct rans *ra);
	int	(*words)(const rc_geom *g, char *b, size_t n);
};

/*
 * bare's helpers, inlined into each bare function as one would write
 * them by hand: the floor pays no call but its own.
 */
#if defined(__GNUC__)
#define BARE_INLINE static inline __attribute__((always_inline))
#else
#define BARE_INLINE static inline
#endif

BARE_INLINE double
dot3(const double *a, const double *b)
{
	return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

BARE_INLINE void
cross3(const double *a, const double *b, double *r)
{
	r[0] = a[1] * b[2] - a[2] * b[1];
	r[1] = a[2] * b[0] - a[0] * b[2];
	r[2] = a[0] * b[1] - a[1] * b[0];
}


/* The three points of a hit that everything asks for besides t. */
BARE_INLINE void
put_point(const double *o, const double *d, double t, double *out)
{
	int i;

	for (i = 0; i < 3; i++)
		out[i] = o[i] + t * d[i];
}

/* A ray o + t d over [0, inf), the rest zero. */
void	bench_mkray(rc_ray *ray, const double o[3], const double d[3]);

#if REF_HAVE_Q
/* ra's answer from the ascending list of the line's n roots tq: the
   nearest one >= 0 (hit 0 when none is). */
void	bench_front(const ref_q *tq, int n, struct rans *ra);
#endif

/* The family's name ("well"). */
extern const char *const bench_fam_names[F_NFAM];

/*
 * The timed loop through the library (a primitive's api hook): n calls
 * of F (a volatile pointer to the kernel, so that nothing is inlined
 * into the loop) on the cases cs[] in the random order of
 * bench_stream[], with the primitive as member G of rc_geom, each
 * result read into bench_sink; the ns per call.
 */
#define BENCH_NSTREAM 65536
extern uint16_t bench_stream[BENCH_NSTREAM];
extern volatile double bench_sink;
double	bench_now_ns(void);

#define BENCH_API_LOOP(F, G) \
	rc_result res; \
	double t0; \
	long i; \
	memset(&res, 0, sizeof res); \
	t0 = bench_now_ns(); \
	if (need == RC_NEED_HIT) \
		for (i = 0; i < n; i++) { \
			const struct bcase *bc = \
			    &cs[bench_stream[i & (BENCH_NSTREAM - 1)]]; \
			(void)F(&bc->ray, &bc->g.G, need, m, &res); \
			bench_sink = (double)res.hit; \
		} \
	else \
		for (i = 0; i < n; i++) { \
			const struct bcase *bc = \
			    &cs[bench_stream[i & (BENCH_NSTREAM - 1)]]; \
			(void)F(&bc->ray, &bc->g.G, need, m, &res); \
			bench_sink = res.hits[0].t + (double)res.hit; \
		} \
	return (bench_now_ns() - t0) / (double)n

#endif
