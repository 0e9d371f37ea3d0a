/*
 * raycalc: a calculator for ray-intersection exercises.
 *
 * main.c reads the command line, checks every input, runs the library
 * kernel and hands the result to one printer.  Nothing reaches stdout
 * until the whole input is known to be valid: a bad input gives one line
 * on stderr, "raycalc: NAME=VALUE: problem", and exit status 2.
 */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "cli.h"
#include "exact.h"
#include "num.h"
#include "out.h"
#include "latex.h"
#include "svg.h"

#define die cli_die

#ifndef RC_VERSION_STRING
#define RC_VERSION_STRING RC_VERSION
#endif

static const char usage_text[] =
    "usage: raycalc [OPTION]... PRIMITIVE NAME=VALUE...\n"
    "       raycalc [OPTION]... --batch PRIMITIVE [NAME=VALUE]... < lines\n"
    "       raycalc [OPTION]... scene FILE NAME=VALUE...\n"
    "       raycalc [OPTION]... scene FILE --batch [NAME=VALUE]... < rays\n"
    "       raycalc bench [--quick] [--json] [--svg=FILE] [--primitive=NAME]\n"
    "       raycalc --help | --version | --list\n";

static const char help_text[] =
    "Intersect a ray r(t) = o + t*d with a primitive and show each step of\n"
    "the derivation.  PRIMITIVE and its parameters (alias):\n";

/* after the primitives (prim_desc.help) */
static const char help_rest[] =
    "Every primitive but barycentric takes the ray o (origin), d (direction),\n"
    "and tmin and tmax: a hit counts when tmin <= t <= tmax (default 0 and\n"
    "inf; tmax=inf is allowed).\n"
    "A vector is 2 or 3 numbers: 0,0,-5 or (0,0,-5); a number may be a\n"
    "fraction p/q.\n"
    "\n"
    "Options:\n"
    "  --json         one JSON object instead of the derivation\n"
    "  -q, --brief    only the answer: t x y z of the nearest hit\n"
    "                 (barycentric: l1 l2 l3); nothing on a miss;\n"
    "                 with --json, the JSON is printed whole\n"
    "  --method=M     stable (default), textbook; sphere also qroots,\n"
    "                 haines and geometric, cylinder qroots, triangle mt,\n"
    "                 box inverse; each prints its own derivation\n"
    "  --errors       show the error bound of each t (method stable; not\n"
    "                 with --brief or --batch unless --json)\n"
    "  --batch        one exercise per stdin line, over the command line's\n"
    "                 parameters; one answer line each (brief or JSON);\n"
    "                 for a scene, one ray per line\n"
    "  -u, --unbuffered  batch: write each answer as soon as it is known\n"
    "                 (for a co-process that writes a line and waits)\n"
    "  --any          scene: stop at the first hit (a shadow ray)\n"
    "  --all          scene: report every hit, sorted by t\n"
    "  --explain      scene: list every primitive and why it was culled\n"
    "                 (above 20 primitives the default is counts by reason)\n"
    "  --exact        insist on exact answers (fractions, square roots)\n"
    "  --no-exact     leave the exact answers out (not with --exact)\n"
    "  --digits=N     print N significant digits (1-17)\n"
    "  --ascii        ASCII symbols only (default in a non-UTF-8 locale)\n"
    "  --svg=FILE     also draw the exercise as an SVG picture into FILE;\n"
    "                 --svg=- writes it to stdout instead of the derivation\n"
    "                 (not with --json or --brief; not in batch or scene mode)\n"
    "  --latex        the derivation as LaTeX (amsmath align* blocks, one per\n"
    "                 step; not with --json, --brief or --svg=-; not in batch\n"
    "                 or scene mode)\n"
    "  --standalone   with --latex: a whole document for pdflatex\n"
    "  --help         show this help and exit\n"
    "  --version      show the version and exit\n"
    "  --list         list the primitives, their parameters and methods\n"
    "                 (one a line, for scripts and completion) and exit\n"
    "\n"
    "'raycalc scene FILE o=... d=... [tmin=T] [tmax=T]' intersects one ray\n"
    "with a scene file (one primitive per line, as on the command line;\n"
    "optional name=WORD; 'mesh file=F.obj' reads a Wavefront OBJ mesh, and\n"
    "a FILE ending in .obj is one); with --batch, each stdin line is a ray\n"
    "(o=, d=, tmin=, tmax=, name=), the tree built once.  RAYCALC_MAX_LINE\n"
    "and RAYCALC_MAX_PRIMS bound a line and a scene.\n"
    "'raycalc bench' measures each method's error against its run time.\n"
    "\n"
    "Exit status: 0 hit in [tmin, tmax] (or inside), 1 miss (or outside),\n"
    "2 bad input.\n"
    "See raycalc(1) for the formulas.\n"
    "\n"
    "Examples:\n"
    "  raycalc sphere o=0,0,-5 d=0,0,1 c=0,0,0 r=1\n"
    "  raycalc --brief triangle o=0.2,0.2,-1 d=0,0,1 A=0,0,0 B=1,0,0 C=0,1,0\n";

/* Flush stdout: a failed write is an error like any other (exit 2). */
static int
finish(int status)
{
	if (out_finish() != 0) {
		fprintf(stderr, "raycalc: write error: %s\n", strerror(errno));
		return 2;
	}
	return status;
}

/* --version, here and after "scene FILE" (scene.c): the build's version */
void
cli_version(void)
{
	puts("raycalc " RC_VERSION_STRING);
}

/*
 * What the chosen output needs from the kernel, and no more.  --json
 * wins over --brief (as it does in batch mode and for scenes): the JSON
 * object is the whole derivation whatever else was asked, so a script
 * that adds -q to a --json command still gets every step and bound.
 */
static unsigned
need_for(const struct opts *op, const char *svg)
{
	/* the exact engine and the typed answer read the steps */
	if (op->brief && !op->json && svg == NULL && op->exact == 0)
		return RC_NEED_T | RC_NEED_POINT;
	return RC_NEED_EVERYTHING;
}

/*
 * The command line: options in any order before the primitive, then its
 * NAME=VALUE words, then one exercise or batch mode.  One function: the
 * option loop and the checks of their combinations read as the usage
 * text does; each mode is a function of its own (batch_main,
 * scene_main, bench_main).
 */
/*
 * --help: the usage, then each primitive's entry from its table row (the
 * ray primitives in the table's order, then those without a ray), then
 * the rest.
 */
static void
print_help(void)
{
	int pass, p;

	fputs(usage_text, stdout);
	fputs("\n", stdout);
	fputs(help_text, stdout);
	for (pass = 0; pass < 2; pass++)
		for (p = 0; p < RC_NPRIM; p++) {
			const char *h = prims[p]->help, *nl;

			if ((prims[p]->kernel == NULL) != pass)
				continue;
			printf("  %-12s ", prims[p]->name);
			/* each line of the entry, the later ones indented */
			for (; (nl = strchr(h, '\n')) != NULL; h = nl + 1)
				printf("%.*s\n%15s", (int)(nl - h), h, "");
			printf("%s\n", h);
		}
	fputs(help_rest, stdout);
}

/*
 * --list: the table for scripts and the bash completion, one primitive
 * a line, the fields separated by spaces: its name; params=NAME|ALIAS,...
 * in the table's order (an alias only where it has one); yesno=NAME,...
 * when some parameter takes yes or no; methods=M,... (the default
 * first); and the word bench when raycalc bench times it.
 */
static void
print_list(void)
{
	int p, m, k;

	for (p = 0; p < RC_NPRIM; p++) {
		const struct prim_desc *pr = prims[p];
		const struct pdef *pd;

		printf("%s params=", pr->name);
		for (pd = pr->params, k = 0; pd->name; pd++, k++)
			printf("%s%s%s%s", k ? "," : "", pd->name,
			    pd->alias ? "|" : "", pd->alias ? pd->alias : "");
		for (pd = pr->params, k = 0; pd->name; pd++)
			if (pd->kind == K_YESNO)
				printf("%s%s", k++ ? "," : " yesno=", pd->name);
		for (m = 0, k = 0; m < RC_NMETHOD; m++)
			if (method_ok(p, m))
				printf("%s%s", k++ ? "," : " methods=",
				    rc_method_name(m));
		printf("%s\n", pr->bench ? " bench" : "");
	}
}

int
main(int argc, char **argv)
{
	static struct exact xstore;	/* large: not on the stack */
	struct opts op;
	struct exercise ex;
	struct exact *X;
	struct input in;
	const char *method_word = NULL, *svg = NULL;
	char err[512], list[128];
	int i, prim = -1, ascii_opt = 0, nopt_end = 0, hit, standalone = 0;

	memset(&op, 0, sizeof op);
	memset(&in, 0, sizeof in);
	op.exact = -1;

	/* Sub-commands with their own options. */
	for (i = 1; i < argc; i++) {
		if (strcmp(argv[i], "bench") == 0 && i == 1)
			return bench_main(argc - 1, argv + 1);
		if (strcmp(argv[i], "scene") == 0)
			return scene_main(argc, argv);
		if (argv[i][0] != '-')
			break;
	}

	/* Options anywhere; the first other word is the primitive. */
	for (i = 1; i < argc; i++) {
		const char *a = argv[i];

		if (!nopt_end && a[0] == '-' && common_option(a, &op, &ascii_opt,
		    &method_word))
			continue;
		if (!nopt_end && strncmp(a, "--svg", 5) == 0 &&
		    (a[5] == '=' || a[5] == '\0')) {
			if (a[5] == '\0' || a[6] == '\0')
				die("%s: give the picture's file, --svg=FILE "
				    "(--svg=- for stdout)", a);
			if (svg && strcmp(svg, a + 6) != 0)
				die("--svg=%.80s and %.80s: choose one", svg, a);
			svg = a + 6;
			continue;
		}
		if (!nopt_end && a[0] == '-' && strchr(a, '=') == NULL) {
			if (strcmp(a, "--") == 0)
				nopt_end = 1;
			else if (strcmp(a, "--batch") == 0)
				op.batch = 1;
			else if (strcmp(a, "--latex") == 0)
				op.latex = 1;
			else if (strcmp(a, "--standalone") == 0)
				standalone = 1;
			else if (strcmp(a, "--help") == 0 || strcmp(a, "-h") == 0) {
				print_help();
				return finish(0);
			} else if (strcmp(a, "--version") == 0) {
				cli_version();
				return finish(0);
			} else if (strcmp(a, "--list") == 0) {
				print_list();
				return finish(0);
			} else
				unknown_option(a, 0);
			continue;
		}
		if (!nopt_end && a[0] == '-' && a[1] == '-')
			unknown_option(a, 0);
		if (prim < 0) {
			if ((prim = prim_find(a, 0, err, sizeof err)) < 0)
				die("%s", err);
			continue;
		}
		if (parse_arg(prim, argv + i, argc - i, &in, 0, err,
		    sizeof err) != 0)
			die("%s", err);
	}
	if (prim < 0)
		die("missing primitive (usage: raycalc [OPTION]... PRIMITIVE "
		    "NAME=VALUE...; try 'raycalc --help')");
	op.method = RC_METHOD_STABLE;
	if (method_word) {
		op.method = rc_method_lookup(method_word + 9);
		if (op.method < 0 || !method_ok(prim, op.method)) {
			list_methods(list, sizeof list, prim);
			die("%s: unknown method for %s (%s)", method_word,
			    prims[prim]->name, list);
		}
	}
	opts_check(&op);
	if (svg && op.batch)
		die("--svg and --batch: a picture is of one exercise, not of "
		    "a batch");
	if (svg && strcmp(svg, "-") == 0 && (op.json || op.brief))
		die("--svg=- and %s: both would write stdout (give --svg a "
		    "file)", op.json ? "--json" : "--brief");
	if (svg && prims[prim]->svg == NULL)
		die("--svg: no picture for %s", prims[prim]->name);
	if (standalone && !op.latex)
		die("--standalone: a whole LaTeX document, only with --latex");
	if (op.latex && (op.json || op.brief))
		die("--latex and %s: choose one output", op.json ? "--json" :
		    "--brief");
	if (op.latex && op.batch)
		die("--latex and --batch: a write-up is of one exercise, not "
		    "of a batch");
	if (op.latex && svg && strcmp(svg, "-") == 0)
		die("--latex and --svg=-: both would write stdout (give --svg "
		    "a file)");
	if (op.batch) {
		/* batch prints --brief or JSON Lines: no symbols */
		out_init(1, op.digits);
		op.ascii = ascii_opt;
		return batch_main(prim, &in, &op);
	}
	if (exercise_build(prim, &in, &ex, err, sizeof err) != 0 ||
	    exercise_run(&ex, op.method, need_for(&op, svg), err,
	    sizeof err) != 0 ||
	    exact_once(&ex, op.exact, &xstore, &X, err, sizeof err) != 0)
		die("%s", err);

	/* Only the derivation has symbols: the locale is looked up (a file
	   read) only when it matters. */
	out_init(!op.latex && (ascii_opt || (!op.json && !op.brief &&
	    !locale_is_utf8())), op.digits);
	op.ascii = ascii_opt;
	out_set_dim(ex.dim);
	/* the picture first: a file that cannot be written is an error
	   before anything reaches stdout */
	if (svg && svg_write(&ex, &op, svg, err, sizeof err) != 0)
		die("%s", err);
	if (svg && strcmp(svg, "-") == 0)
		return finish(exercise_hit(&ex) ? 0 : 1);
	/* JSON's "hit" and hits are the library's, and so its status is;
	   the text and --brief follow the exercise as typed (show.c) */
	hit = exercise_hit(&ex);
	if (op.latex)
		hit = latex_print(&ex, &op, X, standalone);
	else if (op.json)
		show_json(&ex, &op, X);
	else if (op.brief)
		(void)show_brief(&ex, &op, X, &hit);
	else
		hit = show_text(&ex, &op, X);
	return finish(hit ? 0 : 1);
}
