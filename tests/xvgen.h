/*
 * xvgen.h: the cases of the verdict sweep (tests/test_verdict.c) and of
 * its fuzzer (tests/fuzz/fuzz_verdict.c): one input of any primitive,
 * the generator that aims at the hard places, and the check of a kernel
 * of the library against the exact oracle of xv.h.
 */
#ifndef XVGEN_H
#define XVGEN_H

#include <stddef.h>
#include <stdint.h>

#include "raycalc.h"
#include "xv.h"

typedef struct xv_bary_in {
	double A[3], B[3], C[3], P[3];
	int dim;
} xv_bary_in;

/* One exercise: a primitive (enum rc_prim), its ray and its parameters. */
typedef struct xv_input {
	int prim;
	rc_ray ray;		/* not read for barycentric */
	union {
		rc_sphere sphere;
		rc_plane plane;
		rc_triangle tri;
		rc_box box;
		rc_cylinder cyl;
		xv_bary_in bary;
		rc_disk disk;
		rc_parallelogram quad;
	} u;
} xv_input;

/* The oracle of a ray primitive's input (not barycentric). */
void	xv_eval(const xv_input *in, xv_case *k);

/* ------------------------------------------------------------------ */
/* The generator */

/*
 * Its randomness: xorshift64 from a seed, or the bytes of a fuzzer's
 * input (then every draw takes as few bytes as its range needs, so that
 * a mutated byte changes one choice; past the end, xorshift64 seeded
 * from a hash of the bytes).
 */
typedef struct xvg {
	uint64_t s;
	const uint8_t *b;
	size_t n, i;
} xvg;

void	xvg_seed(xvg *g, uint64_t seed);
void	xvg_bytes(xvg *g, const uint8_t *b, size_t n);
uint64_t xvg_u64(xvg *g);
int64_t	xvg_int(xvg *g, int64_t lo, int64_t hi);	/* uniform, inclusive */

/*
 * A new input of primitive prim, its interval [0, +inf); returns the
 * name of the construction ("sphere-tangent", ...).
 */
const char *xvg_geometry(xvg *g, int prim, xv_input *in);
/*
 * The ray's interval chosen around the exact hits of k (at a hit, one
 * ulp before or after it, at 0, negative, +inf); k follows.
 */
void	xvg_interval(xvg *g, xv_input *in, xv_case *k);

/* ------------------------------------------------------------------ */
/* The check */

#define XVC_NMASK 5
extern const unsigned xvc_masks[XVC_NMASK];

enum xvc_fam {
	XVC_STATUS,	/* the status (and a zeroed header on errors) */
	XVC_VERDICT,	/* res.hit is the exact verdict, every mask */
	XVC_PATHS,	/* the verdict-only call agrees with the others */
	XVC_CASE,	/* res.kase */
	XVC_NHITS,	/* res.nhits (less hits beyond DBL_MAX, flagged) */
	XVC_FRONT,	/* every hit's front flag */
	XVC_NEAREST,	/* res.nearest is the first front hit */
	XVC_T,		/* t within 4 ulp of the exact t */
	XVC_ERR,	/* t_err bounds the exact error */
	XVC_NAN,	/* no NaN in a filled field */
	XVC_INSIDE,	/* barycentric: inside */
	XVC_SIGN,	/* barycentric: the sign of each lambda */
	XVC_NFAM
};

#define XVC_KEEP 3		/* disagreeing inputs kept per family */
#define XVC_TEXT 1600

/*
 * Disagreements are counted and kept in two classes: cases with the
 * default interval [0, +inf) (and barycentric), and cases with another
 * interval, so that a kernel that does not read tmin and tmax yet does
 * not hide its other errors.
 */
typedef struct xvc_stats {
	long cases[RC_NPRIM];
	long checks[RC_NPRIM][XVC_NFAM];
	long fails[RC_NPRIM][XVC_NFAM];
	long fails_other[RC_NPRIM][XVC_NFAM];	/* of them: not [0, inf) */
	int kept[RC_NPRIM][XVC_NFAM][2];
	long kept_serial[RC_NPRIM][XVC_NFAM];
	char text[RC_NPRIM][XVC_NFAM][2][XVC_KEEP][XVC_TEXT];
	long serial;		/* the case being checked */
	int abort_on_fail;	/* the fuzzer: print and abort() */
} xvc_stats;

void	xvc_init(xvc_stats *st, int abort_on_fail);
/* Every mask of xvc_masks against k, the oracle of in. */
void	xvc_check(xvc_stats *st, const xv_input *in, const xv_case *k,
	    const char *kind);
void	xvc_check_bary(xvc_stats *st, const xv_input *in, const xv_bcase *k,
	    const char *kind);
/* The stable method of in's primitive (not barycentric) with need, into
   res (first filled with a garbage pattern): its status. */
int	xvc_call(const xv_input *in, unsigned need, rc_result *res);
/* One more need mask (any bits) against k, after xvc_check of the case. */
void	xvc_check_need(xvc_stats *st, const xv_input *in, const xv_case *k,
	    const char *kind, unsigned need);

const char *xvc_prim_name(int prim);
const char *xvc_fam_id(int fam);
const char *xvc_fam_what(int fam);
/* in as a C initializer of xv_input, doubles in %a */
void	xvc_format_input(char *buf, size_t n, const xv_input *in);
/* "T|ALL" */
void	xvc_format_need(char *buf, size_t n, unsigned need);

#endif /* XVGEN_H */
