/*
 * raycalc.h: ray-primitive intersection with the derivation as data.
 *
 * This is the only public header of libraycalc.  Every kernel takes its
 * inputs by const pointer, a mask of what the caller needs, a method, and a
 * caller-owned result that it fills.  The library never prints, never
 * allocates, never reads or writes errno and keeps no global state; it is
 * safe to call from any number of threads on distinct results.
 *
 * Conventions that hold for every function below:
 *
 *  - A ray is r(t) = o + t*d for t in its interval [tmin, tmax] (0 and
 *    +inf by default: rc_ray_init).  Vectors are double[3]; a 2D exercise
 *    sets ray.dim = 2 and ignores (treats as 0) every z component.
 *  - Inputs must be finite, but for tmax, which may be +inf.  A NaN or an
 *    infinity in the inputs gives RC_ENONFINITE; an infinite tmin or
 *    tmin > tmax gives RC_EINTERVAL.
 *  - A NULL pointer for any argument gives RC_ENULL.
 *  - On any status other than RC_OK the result's header is zeroed
 *    (hit = 0, nhits = 0, nearest = -1, kase = 0, flags = 0), so a caller
 *    that ignores the status never reads a hit.
 *  - On RC_OK the header is set and hits[0 .. nhits-1] are filled; within
 *    a filled hit every field the need mask did not ask for is zero.
 *    Hits past nhits, and steps unless RC_NEED_STEPS, are not written.
 *  - hits[] lists the intersections of the whole line, ascending in t
 *    (where the line enters and leaves the solid, for the solids); a hit
 *    is "front" when tmin <= t <= tmax, decided on the exact t, never on
 *    its rounding; "hit" is true when some hit is front, and "nearest"
 *    indexes the first such (or is -1).
 *  - No NaN ever reaches a result of the default method (RC_METHOD_STABLE).
 *    A t whose exact value lies beyond the double range is not reported as
 *    a hit: RC_FLAG_OVERFLOW is set instead.
 */
#ifndef RAYCALC_H
#define RAYCALC_H

#define RC_VERSION "0.2.0"
/* 10000 * major + 100 * minor + patch, for #if tests. */
#define RC_VERSION_NUMBER 200

#ifdef __cplusplus
extern "C" {
#endif

/* Status codes.  rc_strerror() gives a short English phrase for each. */
enum rc_status {
	RC_OK = 0,
	RC_ENULL,	/* a pointer argument is NULL */
	RC_ENONFINITE,	/* an input is NaN or infinite */
	RC_EDIM,	/* dimension not 2 or 3, or 2 where only 3 is allowed */
	RC_EMETHOD,	/* method unknown for this primitive */
	RC_EDIRECTION,	/* ray direction is the zero vector */
	RC_ERADIUS,	/* radius not positive */
	RC_ENORMAL,	/* plane normal is the zero vector */
	RC_EAXIS,	/* cylinder axis is the zero vector */
	RC_EHEIGHT,	/* cylinder height not positive */
	RC_EBOX,	/* box min > max on some axis */
	RC_EDEGENERATE,	/* triangle vertices collinear or coincident;
			   quad: u x v = 0 */
	RC_EINTERVAL,	/* tmin infinite, or tmin > tmax */
	RC_NSTATUS
};

/*
 * What the caller needs.  A kernel computes at least what is asked and
 * skips what is not; RC_NEED_HIT alone is the cheapest query (a shadow
 * ray).  Within a filled hit, unrequested fields are zero.  Without
 * RC_NEED_ALL, hits[] may hold only the nearest front hit (or nothing
 * when there is none); with RC_NEED_HIT alone it may be empty.
 * RC_NEED_STEPS (the derivation) is the one request that takes the
 * exact-input path of the default method (microseconds, not tens of
 * nanoseconds); RC_NEED_ERR does not.
 */
enum rc_need {
	RC_NEED_HIT = 1u << 0,		/* hit (verdict) only */
	RC_NEED_T = 1u << 1,		/* nearest front hit: hits[nearest].t */
	RC_NEED_ALL = 1u << 2,		/* every intersection of the line */
	RC_NEED_POINT = 1u << 3,	/* hits[].point */
	RC_NEED_NORMAL = 1u << 4,	/* hits[].normal (unit, outward) */
	RC_NEED_BARY = 1u << 5,		/* triangle, quad: hits[].bary */
	RC_NEED_STEPS = 1u << 6,	/* result.steps: the derivation */
	RC_NEED_ERR = 1u << 7,		/* hits[].t_err: error bounds */
	RC_NEED_EVERYTHING = 0xffu
};

/*
 * Methods.  RC_METHOD_STABLE (0) is the default for every primitive and
 * the only one that promises the accuracy documented here; the others are
 * kept so that their errors can be shown (the benchmark compares them).
 * A method that does not exist for a primitive gives RC_EMETHOD.
 *
 * RC_METHOD_STABLE, for every primitive, in three layers:
 *  1. a fast path in plain double: every sign it decides (a
 *     discriminant, an edge function, the place of a root against tmin
 *     and tmax) is certified by an a-priori error bound derived in the
 *     source; t is certified to within 4 ulp by a compensated
 *     (error-free) correction step.  It runs when every input is within
 *     2^+-100 or so of 1 and the bounds decide;
 *  2. otherwise, and for the derivation, an exact-input path: the
 *     coefficients computed exactly with big integers on the input
 *     doubles, then t in double-double with an exponent of its own;
 *  3. every sign a bound leaves open decided exactly.
 * So: the verdict, the case and every hit's front flag are exact over the
 * whole double range, subnormals and 1e308 mixed; every t is within
 * 4 ulp of its exact value (in practice within 0.5 ulp); t_err is a
 * rigorous bound.  RC_FLAG_FALLBACK says that layer 1 did not decide.
 * The exact layer uses up to about 40 KiB of stack (the far cap of a
 * tilted finite cylinder), nothing else.
 */
enum rc_method {
	RC_METHOD_STABLE = 0,	/* all: the robust default */
	RC_METHOD_TEXTBOOK,	/* all: the notes' formulas, naively in double */
	RC_METHOD_QROOTS,	/* sphere, cylinder: textbook coefficients,
				   stable roots q = -(b + sign(b) sqrt(D))/2 */
	RC_METHOD_HAINES,	/* sphere: Haines et al. discriminant in double
				   plus stable roots */
	RC_METHOD_MT,		/* triangle: Moller-Trumbore */
	RC_METHOD_INVERSE,	/* box: slab test with 1/d and IEEE infinities */
	RC_METHOD_GEOMETRIC,	/* sphere: the geometric method, L = c - o,
				   t_ca = L.d^, d^2 = L.L - t_ca^2, in double */
	RC_NMETHOD
};

/* Name of a method ("stable", "textbook", ...), NULL if out of range. */
const char *rc_method_name(int method);
/* Method number for a name, or -1. */
int rc_method_lookup(const char *name);

/*
 * The one list of the primitives: X(NAME, name, methods) a row, in the
 * order of enum rc_prim (the numbers are the ABI: a new primitive goes
 * at the end).  NAME makes RC_PRIM_NAME; name is the command line's
 * word and the stem of its files (lib/name.c, cli/name.c, whose row of
 * the command line's table is prim_name); methods has bit m set for
 * each method m the kernel accepts.  enum rc_prim, rc_method_ok's table
 * and the command line's table are all made from it, so that a
 * primitive added here is added everywhere.
 */
#define RC_M_(m) (1u << RC_METHOD_##m)
#define RC_PRIM_LIST(X) \
	X(SPHERE, sphere, RC_M_(STABLE) | RC_M_(TEXTBOOK) | RC_M_(QROOTS) | \
	    RC_M_(HAINES) | RC_M_(GEOMETRIC)) \
	X(PLANE, plane, RC_M_(STABLE) | RC_M_(TEXTBOOK)) \
	X(TRIANGLE, triangle, RC_M_(STABLE) | RC_M_(TEXTBOOK) | RC_M_(MT)) \
	X(BOX, box, RC_M_(STABLE) | RC_M_(TEXTBOOK) | RC_M_(INVERSE)) \
	X(CYLINDER, cylinder, RC_M_(STABLE) | RC_M_(TEXTBOOK) | \
	    RC_M_(QROOTS)) \
	X(BARYCENTRIC, barycentric, RC_M_(STABLE)) \
	X(DISK, disk, RC_M_(STABLE) | RC_M_(TEXTBOOK)) \
	X(QUAD, quad, RC_M_(STABLE) | RC_M_(TEXTBOOK))

/* The primitives: RC_PRIM_SPHERE (0), RC_PRIM_PLANE, ... as listed. */
#define RC_PRIM_ENUM_(N, n, m) RC_PRIM_##N,
enum rc_prim {
	RC_PRIM_LIST(RC_PRIM_ENUM_)
	RC_NPRIM
};
#undef RC_PRIM_ENUM_

/*
 * 1 when the kernel of primitive prim (enum rc_prim) accepts method,
 * else 0 (then the kernel would fail with RC_EMETHOD).  The one list of
 * which methods exist for which primitive.
 */
int rc_method_ok(int prim, int method);

/* Short phrase for a status ("radius must be positive"). Never NULL. */
const char *rc_strerror(int status);

/* ------------------------------------------------------------------ */
/* Inputs */

typedef struct rc_ray {
	double o[3];	/* origin */
	double d[3];	/* direction: need not be unit length, not zero */
	int dim;	/* 2 or 3 */
	double tmin;	/* the interval of t that counts: finite, <= tmax */
	double tmax;	/* may be +inf */
} rc_ray;

/* o, d and dim as given, the interval [0, +inf): the whole ray. */
void rc_ray_init(rc_ray *ray, const double o[3], const double d[3], int dim);

typedef struct rc_sphere {
	double c[3];	/* centre */
	double r;	/* radius > 0 */
} rc_sphere;

/*
 * Plane p.n = D (a line in 2D).  n need not be unit length.  With
 * has_point set the plane is the one through p instead, and D is not
 * read: the kernel then uses (p - o).n, which is exact where D - o.n
 * would first round D = p.n.
 */
typedef struct rc_plane {
	double n[3];
	double D;
	double p[3];
	int has_point;
} rc_plane;

typedef struct rc_triangle {
	double A[3], B[3], C[3];	/* 3D only */
} rc_triangle;

typedef struct rc_box {
	double min[3], max[3];		/* min <= max on every axis */
} rc_box;

/*
 * Parallelogram ("quad", Ray Tracing: The Next Week): the points
 * Q + alpha u + beta v with 0 <= alpha, beta <= 1.  u x v must not be
 * zero.  3D only.  (Not rc_quad: rc_quad_steps is the quadratic's.)
 */
typedef struct rc_parallelogram {
	double Q[3];		/* a corner */
	double u[3], v[3];	/* the edges from Q */
} rc_parallelogram;

/*
 * Cylinder of radius r around the line c + s*axis.  h == 0 means infinite;
 * h > 0 means the finite cylinder from c to c + h*axis/|axis|, closed by
 * its two caps (discs), or, with open = 1, the tube without them (its hits
 * are the side's, each at a height within [0, h]).  open is ignored when
 * h == 0; a zero-initialized open is the closed cylinder.  3D only.
 */
typedef struct rc_cylinder {
	double c[3];
	double axis[3];
	double r;
	double h;
	int open;		/* 1: no caps (h > 0 only) */
} rc_cylinder;

/*
 * Disk: the points of the plane through c with normal n (any nonzero
 * length) within distance r > 0 of c, the rim included.  3D only.
 */
typedef struct rc_disk {
	double c[3];
	double n[3];
	double r;
} rc_disk;

/*
 * Any primitive's numbers, for a caller that keeps primitives of several
 * kinds side by side (raycalc's scenes and bench): the member is the one
 * its enum rc_prim names (barycentric coordinates use tri).  A type
 * only: it links no kernel.
 */
typedef union rc_geom {
	rc_sphere sphere;
	rc_plane plane;
	rc_triangle tri;
	rc_box box;
	rc_cylinder cyl;
	rc_disk disk;
	rc_parallelogram quad;
} rc_geom;

/* ------------------------------------------------------------------ */
/* Results */

#define RC_MAX_HITS 2

/* Where on the primitive a hit lies (cylinder and box). */
enum rc_part {
	RC_PART_SURFACE = 0,	/* sphere, plane, triangle, cylinder side */
	RC_PART_CAP0,		/* cylinder cap at c */
	RC_PART_CAP1,		/* cylinder cap at c + h*axis/|axis| */
	RC_PART_FACE_X, RC_PART_FACE_Y, RC_PART_FACE_Z	/* box */
};

typedef struct rc_hit {
	double t;
	double t_err;		/* |t - t_exact| <= t_err (RC_NEED_ERR) */
	double point[3];	/* o + t*d */
	double normal[3];	/* unit outward normal (see each kernel) */
	double bary[3];		/* triangle: lambda for A, B, C; quad:
				   alpha, beta (and 0) */
	int front;		/* tmin <= t <= tmax (exactly) */
	int part;		/* enum rc_part */
} rc_hit;

/* Cases, as raycalc(1) names them in the JSON "case" key. */
enum rc_case {
	RC_CASE_NONE = 0,	/* sphere/cylinder: no intersection */
	RC_CASE_ONE,		/* one intersection (tangent; plane: one) */
	RC_CASE_TWO,		/* two intersections */
	RC_CASE_PARALLEL,	/* plane, triangle, cylinder */
	RC_CASE_CONTAINED,	/* plane: the ray lies in the plane */
	RC_CASE_INSIDE,		/* triangle: line meets the triangle */
	RC_CASE_OUTSIDE,	/* triangle: line meets the plane outside */
	RC_CASE_HIT,		/* box: a hit within [tmin, tmax] */
	RC_CASE_MISS,		/* box: t_min > t_max, the line misses */
	RC_CASE_BEHIND,		/* box: the line meets the box outside
				   [tmin, tmax] (behind the origin, by
				   default); sphere, geometric method:
				   the early exit, origin outside and
				   centre behind it */
	RC_NCASE
};

/* JSON name of a case ("two", "parallel", ...), NULL if out of range. */
const char *rc_case_name(int kase);

/* Result flags. */
enum rc_flag {
	RC_FLAG_REFINED = 1u << 1,	/* some deciding sign needed exact
					   arithmetic */
	RC_FLAG_OVERFLOW = 1u << 2,	/* some t is beyond the double range */
	RC_FLAG_NONFINITE = 1u << 3,	/* a non-default method produced NaN
					   or infinity; such hits are dropped */
	RC_FLAG_DISAGREE = 1u << 4,	/* triangle: the notes' cross-product
					   signs disagree with the robust
					   verdict (only within rounding) */
	RC_FLAG_FALLBACK = 1u << 5	/* stable: the fast filtered path
					   could not certify its answer, and
					   the exact-input path ran */
};

/*
 * Sphere and cylinder: the quadratic a t^2 + b t + c = 0 of the notes, as
 * the method computed it.  b2 and ac4 are the two terms of the
 * discriminant b^2 - 4ac as printed; disc is the discriminant the method
 * used to decide the case (for the stable method computed exactly, in the
 * form 4*(a*r^2 - |d x f|^2), which never cancels like b2 - ac4, and
 * rounded once: disc_err is then 0).  The stable method's a, b, c, b2,
 * ac4 and disc are their exact values rounded once (the cylinder's, being
 * quotients by |w|^2, to within an ulp), infinite where they exceed the
 * double range, never NaN.
 */
typedef struct rc_quad_steps {
	double f[3];		/* o - c (cylinder: component across the axis) */
	double a, b, c;
	double b2, ac4, disc;
	double disc_err;	/* |disc - disc_exact| <= disc_err */
	double t[2];		/* the roots, ascending, when disc >= 0 */
	/*
	 * qroots and haines, when disc > 0: the stable root formula
	 * q = -(b + sign(b) sqrt(disc))/2, and the two roots as computed,
	 * t_qa = q/a and t_cq = c/q (t[] holds them in ascending order).
	 */
	double q, t_qa, t_cq;
	/*
	 * haines (sphere): Haines et al.'s discriminant, with f = o - c:
	 * h_s = (f.d)/a = -b'/a (b' = -f.d = -b/2), h_l = f - h_s d (the
	 * vector from the centre to the line's nearest point), h_l2 = |h_l|^2;
	 * disc = 4 a (r^2 - h_l2).
	 */
	double h_s, h_l[3], h_l2;
} rc_quad_steps;

/*
 * Sphere, method GEOMETRIC: the geometric derivation (Scratchapixel, and
 * Haines' "Essential ray tracing algorithms").  A direction of any
 * length is first made a unit vector, so that t_ca and t_hc are
 * distances; the roots are divided by |d| at the end, so that t is in
 * units of d as with every other method (with a unit d that division
 * is exact, and nothing changes).  The method stops early: when the
 * origin is outside (L.L > r^2) and the centre behind it (t_ca < 0),
 * with tmin >= 0 (case BEHIND: no hit, the roots not computed); and
 * when d^2 > r^2 (case NONE).
 */
typedef struct rc_geo_steps {
	double L[3];		/* c - o */
	double len;		/* |d| = sqrt(d.d) */
	double dhat[3];		/* d/|d| */
	double LL;		/* L.L */
	double r2;		/* r^2 */
	int outside;		/* LL > r2 (strictly) */
	double tca;		/* L.d^: the centre's projection on the ray */
	double d2;		/* LL - tca^2: squared distance from the line */
	double thc;		/* sqrt(r2 - d2), when d2 <= r2 */
	double t[2];		/* (tca -+ thc)/len, ascending */
} rc_geo_steps;

typedef struct rc_cylinder_steps {
	rc_quad_steps q;	/* the side: infinite cylinder */
	double w[3];		/* unit axis */
	double dw, fw;		/* d.w and (o - c).w */
	double s[2];		/* side roots: height (p - c).w of each */
	int side_ok[2];		/* 0 <= s <= h (always 1 when infinite) */
	int finite;
	int open;		/* finite without caps: cap_ok stays 0, t_cap
				   and rho2 are the rims' planes */
	double h;
	double t_cap[2];	/* caps: t where the ray meets each cap plane */
	double rho2[2];		/* squared distance from the axis there */
	int cap_ok[2];		/* rho2 <= r^2 and d.w != 0 */
} rc_cylinder_steps;

typedef struct rc_plane_steps {
	double D;		/* p.n = D */
	double num;		/* D - o.n */
	double den;		/* d.n */
	double t;		/* num/den (case one) */
} rc_plane_steps;

/*
 * Disk: the plane's steps (through c: D = n.c, num = n.(c - o), den =
 * d.n, t = num/den), then p = o + t d, p - c, |p - c|^2 against r^2.
 * The stable method's D, num, den, p - c and dist2 are their exact values
 * rounded once (p - c as q/den, q = n x ((o - c) x d)), t as the
 * plane's; the textbook's are as computed in double.
 */
typedef struct rc_disk_steps {
	rc_plane_steps plane;	/* first: rc_ray_plane fills it */
	double point[3];	/* p = o + t d */
	double pc[3];		/* p - c */
	double dist2;		/* |p - c|^2 */
	double r2;		/* r^2 */
	int inside;		/* dist2 <= r2, as the method decided it */
} rc_disk_steps;

typedef struct rc_triangle_steps {
	double normal[3];	/* N = AB x AC */
	double D;		/* A.N: the plane p.N = D */
	double num, den;	/* D - o.N and d.N */
	double t;
	double p[3];		/* o + t*d */
	double edge[3][3];	/* AB, BC, CA */
	double top[3][3];	/* AP, BP, CP */
	double cross[3][3];	/* AB x AP, BC x BP, CA x CP */
	double dots[3];		/* cross[i] . N */
	int inside;		/* the verdict the method used */
	double bary[3];		/* lambda for A, B, C */
	/*
	 * Method MT (Moller and Trumbore 1997), as computed: E1 = B - A,
	 * E2 = C - A, P = d x E2, det = E1.P (0: parallel, and nothing
	 * after it is computed), inv_det = 1/det, T = o - A,
	 * u = (T.P) inv_det, Q = T x E1, v = (d.Q) inv_det,
	 * t = (E2.Q) inv_det.  u and v are lambda2 and lambda3.
	 */
	struct rc_mt_steps {
		double e1[3], e2[3], P[3], det, inv_det;
		double T[3], u, Q[3], v, t;
	} mt;
} rc_triangle_steps;

/*
 * Quad: the book's steps.  n = u x v, D = n.Q, num = D - n.o, den = n.d,
 * t = num/den, p = o + t d, q = p - Q, nn = n.n, w = n/nn,
 * alpha = w.(q x v), beta = w.(u x q).  The stable method's n, D, num
 * and den are their exact values rounded once, alpha and beta the exact
 * -d.((Q - o) x v)/den and d.((Q - o) x u)/den (within 2 ulp: the
 * numerator and den each rounded once after a common scaling, then the
 * quotient; clamped to [0, 1] inside, and to +-DBL_MAX beyond the range;
 * a |alpha| below DBL_MIN is rounded as a subnormal, or to 0: the
 * verdict never depends on it); q, qxv, uxq are computed from the
 * rounded p, scaled so that they are never NaN.  RC_FLAG_DISAGREE: the book's alpha, beta from that rounded p
 * give the other verdict (p within rounding of an edge).
 */
typedef struct rc_parallelogram_steps {
	double n[3], D, num, den, t;
	double p[3], q[3], nn, w[3];
	double qxv[3], uxq[3];		/* q x v, u x q */
	double alpha, beta;
	int inside;			/* the verdict the method used */
} rc_parallelogram_steps;

typedef struct rc_slab {
	double t_at_min, t_at_max;	/* (min - o)/d, (max - o)/d */
	double t_near, t_far;		/* ordered; +-inf when d_i == 0
					   (inverse method: NaN where o_i
					   is also min_i or max_i) */
	int zero;			/* d_i == 0: no division */
	int between;			/* zero: min <= o <= max */
	int swapped;			/* d_i < 0: t_at_max came first */
	double inv;			/* inverse method: 1/d_i (+-inf
					   for d_i = +-0), else 0 */
} rc_slab;

typedef struct rc_box_steps {
	rc_slab slab[3];
	double tmin, tmax;	/* max of t_near, min of t_far */
	int tmin_axis, tmax_axis;
} rc_box_steps;

typedef struct rc_result {
	int hit;		/* a hit with t >= 0 exists */
	int nearest;		/* index in hits of the nearest front hit */
	int nhits;
	int kase;		/* enum rc_case */
	unsigned flags;		/* enum rc_flag */
	rc_hit hits[RC_MAX_HITS];	/* the header above is what every
					   call writes: one cache line */
	union {
		rc_quad_steps sphere;
		rc_cylinder_steps cylinder;
		rc_plane_steps plane;
		rc_triangle_steps triangle;
		rc_box_steps box;
		rc_geo_steps geometric;	/* sphere, method GEOMETRIC */
		rc_disk_steps disk;
		rc_parallelogram_steps parallelogram;	/* quad */
	} steps;		/* RC_NEED_STEPS */
} rc_result;

/* ------------------------------------------------------------------ */
/* Kernels.  Each returns an enum rc_status. */

/*
 * rc_ray_sphere: ray against a sphere (a circle in 2D).
 * Fails with RC_EDIRECTION (d = 0), RC_ERADIUS (r <= 0), RC_EDIM,
 * RC_ENONFINITE, RC_EINTERVAL, RC_EMETHOD (methods: STABLE, TEXTBOOK,
 * QROOTS, HAINES, GEOMETRIC).  Cases NONE, ONE (tangent), TWO; and, for
 * GEOMETRIC alone, BEHIND (its early exit: origin outside, centre behind
 * it, tmin >= 0; no hits listed).  A ray from inside
 * has one front hit, the exit point.  Normals are (p - c)/r.
 */
int rc_ray_sphere(const rc_ray *ray, const rc_sphere *s, unsigned need,
    int method, rc_result *res);

/*
 * rc_ray_cylinder: ray against a cylinder, infinite (h == 0) or capped.
 * Fails as rc_ray_sphere, plus RC_EAXIS, RC_EHEIGHT (h < 0), RC_EDIM (dim 2).
 * Cases NONE, ONE, TWO (of the side's quadratic), PARALLEL (the ray runs
 * parallel to the axis: a = 0; a finite cylinder is then hit on its caps
 * if within the radius, and a ray on the surface of an infinite one has
 * its one hit at tmin, with the normal (o - c) across the axis, over its
 * length).  The hits are where the line enters and leaves
 * the solid.  Methods STABLE, TEXTBOOK, QROOTS.
 */
int rc_ray_cylinder(const rc_ray *ray, const rc_cylinder *cy, unsigned need,
    int method, rc_result *res);

/*
 * rc_ray_plane: ray against the plane p.n = D (a line in 2D).
 * Fails with RC_ENORMAL (n = 0) and as above.  Cases ONE, PARALLEL (no
 * hit), CONTAINED (the ray lies in the plane: every t is a hit, and the
 * one reported is at t = tmin).  The normal is n/|n|.  Methods STABLE,
 * TEXTBOOK.
 */
int rc_ray_plane(const rc_ray *ray, const rc_plane *pl, unsigned need,
    int method, rc_result *res);

/*
 * rc_ray_triangle: ray against triangle ABC (3D only; both sides count).
 * Fails with RC_EDEGENERATE (AB x AC = 0) and as above.  Cases INSIDE,
 * OUTSIDE, PARALLEL (d.N = 0).  Points on an edge or a vertex are inside.
 * The normal is the unit AB x AC.  Methods STABLE (the exact signs of the
 * three edge functions d.((B-o) x (C-o)) etc., and so watertight: a ray
 * never passes between two triangles that share an edge), TEXTBOOK (the
 * notes' plane and cross products), MT (Moller-Trumbore).
 */
int rc_ray_triangle(const rc_ray *ray, const rc_triangle *tri, unsigned need,
    int method, rc_result *res);

/*
 * rc_ray_box: ray against the axis-aligned box [min, max] (a rectangle in
 * 2D).  Fails with RC_EBOX (min > max) and as above; zero-thickness boxes
 * are allowed.  Cases HIT, MISS, BEHIND (the line meets the box outside
 * [tmin, tmax]).  Faces, edges and corners are inclusive.  Methods
 * STABLE, TEXTBOOK, INVERSE.
 */
int rc_ray_box(const rc_ray *ray, const rc_box *box, unsigned need,
    int method, rc_result *res);

/*
 * rc_ray_disk: ray against the disk (3D only): the plane through c with
 * normal n, then |p - c|^2 <= r^2 (the rim is inside).  Fails with
 * RC_EDIM (dim 2), RC_ENORMAL (n = 0), RC_ERADIUS (r <= 0) and as
 * above.  Cases INSIDE (the line meets the plane within the rim: one
 * hit, front or not), OUTSIDE (beyond the rim: no hit), PARALLEL
 * (d.n = 0, the ray in the plane included: no hit).  t, t_err and the
 * front flag are rc_ray_plane's for the plane through c; the rim test
 * is exact (a filter whose bound is derived in disk.c, then bz.h).  The
 * normal is n/|n|, as the plane's.  Methods STABLE, TEXTBOOK.
 */
int rc_ray_disk(const rc_ray *ray, const rc_disk *dk, unsigned need,
    int method, rc_result *res);

/*
 * rc_ray_quad: ray against the parallelogram Q + alpha u + beta v,
 * 0 <= alpha, beta <= 1 (3D only; both sides count).  Fails with
 * RC_EDEGENERATE (u x v = 0) and as rc_ray_triangle.  Cases INSIDE,
 * OUTSIDE, PARALLEL (n.d = 0, also for a ray in the plane: no hit).
 * Edges and corners are inside.  A hit's bary[0], bary[1] are alpha and
 * beta (RC_NEED_BARY); the normal is the unit u x v.  Methods STABLE
 * (the exact signs of the four edge functions, alpha n.d, (1 - alpha)
 * n.d, beta n.d, (1 - beta) n.d, polynomials in the inputs; so
 * watertight: two quads sharing an edge exactly lose no ray between
 * them), TEXTBOOK (the book's formulas in double).
 */
int rc_ray_quad(const rc_ray *ray, const rc_parallelogram *pg, unsigned need,
    int method, rc_result *res);

/* ------------------------------------------------------------------ */
/* Barycentric coordinates of a point */

typedef struct rc_bary_steps {
	double ab[3], ac[3], ap[3];	/* B - A, C - A, P - A */
	double den;		/* 2D: AC_x AB_y - AC_y AB_x; 3D: N.N */
	double num2, num3;	/* numerators of lambda2 and lambda3 */
	double normal[3];	/* 3D: N = AB x AC */
	double dist;		/* 3D: signed distance of P from the plane */
} rc_bary_steps;

typedef struct rc_bary_result {
	double lambda[3];	/* for A, B, C; sums to 1 */
	int inside;		/* all lambda >= 0 */
	unsigned flags;
	rc_bary_steps steps;
} rc_bary_result;

/*
 * rc_barycentric: lambda1..3 with P = l1 A + l2 B + l3 C, l1+l2+l3 = 1.
 * dim 2: the notes' formulas.  dim 3: the lambdas of P's orthogonal
 * projection onto the plane of ABC (area ratios (cross . N)/(N . N)).
 * The sign of each lambda, and so inside, is exact; a lambda too small
 * for a double is a zero with that sign in its sign bit.  need: steps
 * only under RC_NEED_STEPS; then ab, ac, ap are the correctly rounded
 * differences, and den, num2, num3, normal and dist are each within
 * 1/2 + 1/32 ulp of their exact value on the given doubles (1 + 1/32 of
 * 2^-1074 below DBL_MIN; +-inf beyond the double range), whatever the
 * cancellation.  Fails with RC_EDEGENERATE, RC_EDIM,
 * RC_ENONFINITE, RC_ENULL, leaving lambda, inside and flags zero.
 */
int rc_barycentric(const double A[3], const double B[3], const double C[3],
    const double P[3], int dim, unsigned need, rc_bary_result *res);

#ifdef __cplusplus
}
#endif

#endif /* RAYCALC_H */
