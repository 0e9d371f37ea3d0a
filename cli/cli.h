/*
 * cli.h: the parsed exercise that main.c hands to the printers.  The
 * printers only read it: every number they print was computed by lib/.
 */
#ifndef CLI_H
#define CLI_H

#include <stddef.h>

#include "raycalc.h"

enum prim {
	P_SPHERE, P_PLANE, P_TRIANGLE, P_BOX, P_CYLINDER, P_BARYCENTRIC,
	P_NPRIM
};

struct opts {
	int json, brief, ascii, digits, errors;
	int method;		/* enum rc_method */
	int batch;		/* --batch */
	int exact;		/* --exact 1, --no-exact 0, automatic -1 */
};

/*
 * A parameter of a primitive: NAME (ALIAS), a vector or a number, and
 * its flags: PF_OPT when it may be left out (exercise_build fills in the
 * default), PF_TMIN and PF_TMAX for the ray's interval [tmin, tmax]
 * (defaults 0 and inf; tmax alone may be the word "inf").
 */
enum kind { K_VEC, K_NUM };
enum { PF_OPT = 1, PF_TMIN = 2, PF_TMAX = 4 };
struct pdef {
	const char *name, *alias;
	int kind;
	int flags;
};
extern const struct pdef *const prim_params[P_NPRIM];

#define MAXP 8

/* A parameter's value as typed. */
struct pval {
	const char *word;	/* NAME=VALUE as typed, NULL if not given */
	double v[3];
	int dim;		/* components (0 for a number) */
	int layer;		/* who gave it: 0 command line, 1 a batch line */
};

struct input {
	struct pval pv[MAXP];	/* indexed like prim_params[prim] */
};

struct exercise {
	int prim;		/* enum prim */
	int dim;		/* 2 or 3 */
	int method;
	struct input input;	/* the words it was built from */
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

extern const char *const prim_names[P_NPRIM];

/* parse.c: each returns 0, or -1 with a one-line message in err. */
int	prim_lookup(const char *name);
int	method_ok(int prim, int method);
void	list_methods(char *buf, size_t n, int prim);
/* Read one NAME=VALUE word into in; a parameter given twice within the
   same layer is an error, a later layer overrides an earlier one. */
int	parse_word(int prim, const char *word, struct input *in, int layer,
	    char *err, size_t n);
/* Index of the parameter NAME (not an alias) of prim, or -1. */
int	param_index(int prim, const char *name);
/*
 * The interval [tmin, tmax] of the words lo and hi (NULL or not given:
 * the defaults 0 and inf) into *tmin and *tmax; -1 with the message in
 * err when tmin > tmax.  (Each word alone was checked by parse_word.)
 */
int	interval_build(const struct pval *lo, const struct pval *hi,
	    double *tmin, double *tmax, char *err, size_t n);
/* 1 when the ray's interval is not the default [0, inf). */
int	interval_set(const rc_ray *ray);
/* Check the words, fill in defaults and build the exercise. */
int	exercise_build(int prim, const struct input *in, struct exercise *ex,
	    char *err, size_t n);
/* Run the kernel, computing only what need asks for. */
int	exercise_run(struct exercise *ex, int method, unsigned need,
	    char *err, size_t n);

/* The one error path of the command line: "raycalc: ..." and exit 2. */
void	cli_die(const char *fmt, ...);
/* Is the locale's codeset UTF-8?  (Only the derivation needs to know.) */
int	locale_is_utf8(void);
/*
 * The options that every mode shares (--json, --brief/-q, --ascii,
 * --errors, --exact, --no-exact, --method=M, --digits=N): 1 if a was one
 * of them, recorded in op (--ascii in *ascii, --method's word in
 * *method_word, checked later against the primitive), else 0.  A bad
 * --digits value exits with status 2.
 */
int	common_option(const char *a, struct opts *op, int *ascii,
	    const char **method_word);
/* Split a line in place at blanks; '#' starts a comment.  The number of
   words, or -1 when there are more than max. */
int	split_words(char *s, char **w, int max);

/* Name of the primitive as the header line says it ("circle" in 2D). */
const char *prim_title(const struct exercise *ex);
/* True when the exercise's answer is a hit / inside (exit status 0). */
int	exercise_hit(const struct exercise *ex);

/* batch.c: one exercise per stdin line over the command line's words;
   returns the exit status. */
int	batch_main(int prim, const struct input *base, const struct opts *op);
/* scene.c: raycalc [OPTION]... scene FILE NAME=VALUE...; argv as main's.
   Returns the exit status. */
int	scene_main(int argc, char **argv);
/* Print "raycalc VERSION" (main.c: the Makefile's VERSION) to stdout. */
void	cli_version(void);
/* bench.c: raycalc bench [OPTION]...; argv[0] is "bench". */
int	bench_main(int argc, char **argv);

/* "r(t) = o + t·d,  o = ...,  d = ..." with "t ∈ [tmin, tmax]" when the
   interval is not the default; the interval alone, "[4.5, ∞)". */
void	show_ray(const rc_ray *ray);
void	show_interval(const rc_ray *ray);
void	show_text(const struct exercise *ex, const struct opts *op);
void	show_brief(const struct exercise *ex);
void	show_json(const struct exercise *ex, const struct opts *op);

#endif
