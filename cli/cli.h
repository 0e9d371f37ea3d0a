/*
 * cli.h: the parsed exercise that main.c hands to the printers.  The
 * printers only read it: every number they print was computed by lib/.
 */
#ifndef CLI_H
#define CLI_H

#include <stddef.h>

#include "raycalc.h"


struct opts {
	int json, brief, ascii, digits, errors;
	int method;		/* enum rc_method */
	int batch;		/* --batch */
	int exact;		/* --exact 1, --no-exact 0, automatic -1 */
	int unbuffered;		/* -u, --unbuffered: batch answers flushed */
	int latex;		/* --latex: the text is read back (latex.c), in
				   UTF-8 whatever the locale */
};

/*
 * A parameter of a primitive: NAME (ALIAS), a vector, a number or a yes/no
 * switch (K_YESNO: v[0] is 1 for yes, 0 for no), and its flags: PF_OPT when it may be left out (exercise_build fills in the
 * default), PF_TMIN and PF_TMAX for the ray's interval [tmin, tmax]
 * (defaults 0 and inf; tmax alone may be the word "inf").
 */
enum kind { K_VEC, K_NUM, K_YESNO };
enum { PF_OPT = 1, PF_TMIN = 2, PF_TMAX = 4 };
struct pdef {
	const char *name, *alias;
	int kind;
	int flags;
};

/*
 * A parameter table's common rows: every ray primitive starts with the
 * ray, PD_RAY_OD, and ends with its interval, PD_RAY_T; PD_END ends it.
 */
#define PD_RAY_OD { "o", "origin", K_VEC, 0 }, { "d", "direction", K_VEC, 0 }
#define PD_RAY_T { "tmin", NULL, K_NUM, PF_OPT | PF_TMIN }, \
	{ "tmax", NULL, K_NUM, PF_OPT | PF_TMAX }
#define PD_END { NULL, NULL, 0, 0 }

#define MAXP 10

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
	int prim;		/* enum rc_prim */
	int dim;		/* 2 or 3 */
	int method;
	struct input input;	/* the words it was built from */
	rc_ray ray;
	rc_geom g;		/* the primitive (tri: also A, B, C of
				   barycentric) */
	double p[3];		/* barycentric: the point */
	rc_result res;		/* all but barycentric */
	rc_bary_result bres;	/* barycentric */
};

struct exact;
struct show;
struct jout;
struct bench_prim;
struct svg;

/*
 * A method taught with a derivation of its own (Moller-Trumbore's E1,
 * E2, P, det, ..., the geometric sphere's L, t_ca, d², t_hc), listed in
 * its primitive's row (prim_desc.methods): its library number, the body
 * of its derivation after the row's header line (show.c), and its keys
 * of "steps" (json.c).  The default method and the methods that are
 * variants of its derivation (qroots, haines, inverse and textbook
 * change a few lines of it) are not listed; they print through the
 * row's text and json_steps.
 */
struct pmethod {
	int	method;		/* enum rc_method; -1 ends the list */
	void	(*text)(const struct show *S, const struct exercise *ex);
	void	(*json_steps)(struct jout *J, const struct exercise *ex);
};

/*
 * What the command line knows of a primitive: one row of the table in
 * prim.c (prims[], indexed by the library's enum rc_prim).  Every mode dispatches through
 * it: the parser, the printers, the exact engine, scenes and the bench.
 * Every hook is required unless its comment says when it is NULL;
 * tests/test_table.c checks that, and that --help, the man page and the
 * bash completion name the same primitives, parameters and methods.
 */
struct prim_desc {
	const char *name;	/* the word typed, and JSON's "primitive" */
	const char *help;	/* its --help entry: the parameters (alias),
				   defaults and dimensions, lines split by \n */
	const char *name2d;	/* the header's name in 2D ("circle"); NULL
				   for a primitive that needs 3D vectors */
	const struct pdef *params;	/* NULL-terminated; the order is the
				   one struct input's pv[] and the hooks use */
	int lib;		/* enum rc_prim: its methods are those
				   rc_method_ok accepts, RC_METHOD_STABLE
				   (0, the default) first */
	int flags;		/* PD_* below */
	/* the library's RC_EDEGENERATE in words, and the parameter named
	   in the message (NULL for a primitive that cannot be degenerate) */
	const char *degenerate, *degenerate_param;

	/* The primitive's part of exercise_build: the checked words pv[]
	   (required ones present, vectors of ex->dim components; ex->ray
	   already built for a ray primitive) into ex->g and ex->p. */
	int	(*build)(const struct pval *pv, struct exercise *ex, char *err,
		    size_t n);
	/* The library's kernel on one ray; NULL for barycentric, which has
	   no ray (and so no tmin/tmax, scenes or bench). */
	int	(*kernel)(const rc_ray *ray, const rc_geom *g, unsigned need,
		    int method, rc_result *res);
	/* Run the exercise (a ray primitive: through kernel). */
	int	(*run)(struct exercise *ex, unsigned need);
	/* The answer: a hit (or inside), which is exit status 0. */
	int	(*hit)(const struct exercise *ex);
	/* The methods with a derivation of their own, ended by method -1;
	   NULL: none.  The row's text and json_steps hand over to the
	   method's (method_text, method_json) after the header. */
	const struct pmethod *methods;
	/* The derivation (show.c), once the exact values are set up in S,
	   of the exercise ex (S's exercise as typed or the one given). */
	void	(*text)(const struct show *S, const struct exercise *ex,
		    const struct opts *op);
	/* The --brief line with digits significant digits (0: shortest);
	   0 when there is nothing to print (a miss). */
	int	(*brief)(const struct exercise *ex, int digits);
	/* JSON (json.c): "hits", the primitive's keys of "steps", and those
	   of "steps.exact" (called only when there are exact values). */
	void	(*json_hits)(struct jout *J, const struct exercise *ex,
		    const struct opts *op);
	void	(*json_steps)(struct jout *J, const struct exercise *ex);
	void	(*json_exact)(struct jout *J, const struct exercise *ex);
	/* The exact derivation (exact.c) into X, which exact_compute set up. */
	void	(*exact)(const struct exercise *ex, struct exact *X);
	/* The exercise as typed (typed.c), from the complete exact run X:
	   the steps its derivation branches on, rounded into r; and the
	   normal and part of a typed hit h (number i) that the library has
	   none paired with (h->normal zero, h->part RC_PART_SURFACE on
	   entry).  NULL exactly for a primitive without a ray. */
	void	(*typed_steps)(const struct exercise *ex,
		    const struct exact *X, rc_result *r);
	void	(*typed_normal)(const struct exercise *ex,
		    const struct exact *X, int i, rc_hit *h);
	/* Scenes: the axis-aligned box of g (3D) into lo, hi, and in
	   *slack an extra margin for the rounding of the box's own
	   arithmetic; 0 when g is unbounded.  NULL: not allowed in a scene. */
	int	(*bounds)(const rc_geom *g, double *lo, double *hi,
		    double *slack);
	/* The bench's generators, references and bare floor (bench.c);
	   NULL: not benchmarked. */
	const struct bench_prim *bench;
	/* --svg=FILE: the picture (svg.c) of ex, run with everything
	   needed; NULL: the primitive has no picture (--svg is refused). */
	void	(*svg)(const struct exercise *ex, struct svg *sv);
};

/* prim_desc.flags */
enum {
	PD_PARTS = 1,		/* a hit names its part (side or cap) */
	PD_BARY = 2,		/* a hit carries barycentric coordinates */
	PD_EXACT_NORMAL = 4	/* its unit normal has an exact value
				   (exact_sphere_normal), shown rounded */
};

/* The table, indexed by enum rc_prim, and its rows: prim_NAME for each
   primitive of raycalc.h's RC_PRIM_LIST, defined in prim.c or in the
   primitive's own file. */
extern const struct prim_desc *const prims[RC_NPRIM];
#define PRIM_EXTERN_(N, n, m) extern const struct prim_desc prim_##n;
RC_PRIM_LIST(PRIM_EXTERN_)
#undef PRIM_EXTERN_

/* The row's entry for ex->method in its methods[], or NULL. */
const struct pmethod *prim_method(const struct exercise *ex);

/* The hooks every ray primitive's row shares (prim.c): run through the
   row's kernel, hit = ex->res.hit, the --brief line "t x y z". */
int	run_ray(struct exercise *ex, unsigned need);
int	hit_ray(const struct exercise *ex);
int	brief_ray(const struct exercise *ex, int digits);

/* The primitives' names, ", "-separated, into buf (rays_only: those that
   take a ray, as a scene does). */
void	list_prims(char *buf, size_t n, int rays_only);

/* parse.c: each returns 0, or -1 with a one-line message in err. */
/* The message into err[n], and -1: the failure return of them all. */
int	cli_fail(char *err, size_t n, const char *fmt, ...)
	    __attribute__((format(printf, 3, 4)));
/* Words shown in messages are cut to a readable length: "%.*s", WCUT(w). */
#define WCUT(s) (int)(strlen(s) > 80 ? 80 : strlen(s)), (s)
int	vec_is_zero(const double *v);
int	prim_lookup(const char *name);
/* prim_lookup, or -1 with "NAME: unknown primitive" and the nearest
   name or the list in err; scene: only the primitives a scene takes
   (those with bounds). */
int	prim_find(const char *name, int scene, char *err, size_t n);
int	method_ok(int prim, int method);
void	list_methods(char *buf, size_t n, int prim);
/* Read one NAME=VALUE word into in; a parameter given twice within the
   same layer is an error, a later layer overrides an earlier one. */
int	parse_word(int prim, const char *word, struct input *in, int layer,
	    char *err, size_t n);
/* parse_word of w[0], where w[1..nw-1] are the words that follow it:
   when w[0] is a vector that the shell split at spaces ("o=0," "0,"
   "-5"), the message shows the words joined and the accepted form. */
int	parse_arg(int prim, char *const *w, int nw, struct input *in,
	    int layer, char *err, size_t n);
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

/*
 * diag.c: the messages.  The one error path of the command line,
 * "raycalc: ..." and exit 2 (cli_die), and a message without the exit
 * (cli_msg: batch mode's "line N: ..."); both show control bytes and
 * invalid UTF-8 of the text escaped as \xHH, since it echoes what the
 * user or a file typed.
 */
void	cli_die(const char *fmt, ...)
	    __attribute__((format(printf, 1, 2), noreturn));
void	cli_msg(const char *fmt, ...) __attribute__((format(printf, 1, 2)));
/* The index of the names[i] (NULL ones skipped) nearest to w[0..len-1]
   in edit distance, ignoring case, if it is near enough to be a slip of
   the keyboard; else -1. */
int	nearest_name(const char *w, size_t len, const char *const *names,
	    int n);
/* An unknown option a: the message, with the nearest option's name if
   there is one (--any and --all outside a scene: what they are for);
   exits 2.  scene: the options of raycalc scene. */
void	unknown_option(const char *a, int scene)
	    __attribute__((noreturn));
/* A NAME=VALUE word whose vector vec_parse refused (or words the shell
   split, joined with spaces): -1 with a message in err that shows the
   accepted form, when one can be told; else 0. */
int	vec_teach(const char *word, char *err, size_t n);
/* Options that contradict each other once all are read and the method
   is known (--errors with the brief answer, or with a method that has
   no error bounds): the message, exit 2. */
void	opts_check(const struct opts *op);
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
/* Split a line in place at blanks; '#' starts a comment, also inside a
   word ("d=0,0,1#x" is d=0,0,1).  The number of
   words, or -1 when there are more than max. */
int	split_words(char *s, char **w, int max);

/* Name of the primitive as the header line says it ("circle" in 2D). */
const char *prim_title(const struct exercise *ex);
/* True when the exercise's answer is a hit / inside (exit status 0). */
int	exercise_hit(const struct exercise *ex);

/* batch.c: one exercise per stdin line over the command line's words;
   returns the exit status. */
int	batch_main(int prim, const struct input *base, const struct opts *op);
/* Most words on one batch or scene line: every parameter twice is
   already an error. */
#define MAX_WORDS	64
/* A bad batch line: "raycalc: line N: msg" on stderr, and "error" (with
   json, {"line":N,"error":msg}) as its answer line on stdout; a scene
   ray's name (or NULL) first, "NAME error" and {"ray":NAME,...}. */
void	batch_error(long lineno, const char *name, const char *msg,
	    int json);

/*
 * Lines from a file descriptor (batch mode's stdin, scene files), read
 * with read(2) into one buffer: no allocation per line, and no more
 * input is waited for than the line asked for (a co-process gets its
 * answer).  A line is at most max bytes.
 */
#define LINE_MAX_DEFAULT	65536
struct line_reader {
	int fd;
	size_t max;		/* longest line accepted */
	char *buf;
	size_t size;		/* of buf, without its NUL */
	size_t start, end;	/* unread bytes are buf[start..end) */
	int eof, err;		/* err: read(2)'s errno, or 0 */
	int skipping;		/* the rest of an over-long line is dropped */
};
/* 0, or -1 when the buffer cannot be allocated. */
int	reader_open(struct line_reader *r, int fd, size_t max);
void	reader_close(struct line_reader *r);
/* The next line, NUL-terminated in place without its newline: 1; 0 at
   the end of input (or a read error, in r->err); -1 for a line over
   max bytes, as soon as it is seen (its rest is skipped). */
int	reader_next(struct line_reader *r, char **line, size_t *len);
/*
 * The next batch line that is not blank or a comment: 1 with its words
 * in w[0..*n) (split in place), or 1 with *n = -1 and the message in
 * err for a line bad as a line (too long, a NUL byte, more than
 * MAX_WORDS words); 0 at the end of input.  *lineno counts every line.
 */
int	batch_next(struct line_reader *r, long *lineno, char **w, int *n,
	    char *err, size_t errsz);
/* The environment's limit NAME (a decimal from lo to hi), or dflt when
   unset or empty; a bad value exits with status 2. */
long	env_limit(const char *name, long dflt, long lo, long hi);
/* The longest input line: RAYCALC_MAX_LINE, default LINE_MAX_DEFAULT. */
size_t	line_max(void);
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
/*
 * The derivation, and the --brief line (1 when one was printed); both
 * follow the exercise as typed when the exact run (unless op->exact is
 * 0) is complete, else the library's answer, and return or set in *hit
 * the truth of exit status 0 for the reading they showed.
 */
struct exact;
/*
 * X is the exercise's exact values, computed once by exact_once (exact.h)
 * and handed to whichever printer runs; NULL under --no-exact.
 */
int	show_text(const struct exercise *ex, const struct opts *op,
	    struct exact *X);
int	show_brief(const struct exercise *ex, const struct opts *op,
	    struct exact *X, int *hit);
void	show_json(const struct exercise *ex, const struct opts *op,
	    struct exact *X);

#endif
