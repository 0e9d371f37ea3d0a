/*
 * options.c: the options that the command line, batch mode and scenes
 * share (common_option), the checks of their combinations, and the
 * locale's character set; parse.c reads the exercise's words.
 */
#include <errno.h>
#include <langinfo.h>
#include <locale.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"

int
locale_is_utf8(void)
{
	const char *cs;

	if (setlocale(LC_CTYPE, "") == NULL)
		return 0;
	cs = nl_langinfo(CODESET);
	return cs && (strcmp(cs, "UTF-8") == 0 || strcmp(cs, "utf8") == 0);
}

static int
parse_digits(const char *s)
{
	char *end;
	long v;

	errno = 0;
	v = strtol(s, &end, 10);
	if (errno || *s == '\0' || *end != '\0' || v < 1 || v > 17)
		return -1;
	return (int)v;
}

int
common_option(const char *a, struct opts *op, int *ascii,
    const char **method_word)
{
	if (strcmp(a, "--json") == 0)
		op->json = 1;
	else if (strcmp(a, "--brief") == 0 || strcmp(a, "-q") == 0)
		op->brief = 1;
	else if (strcmp(a, "--ascii") == 0)
		*ascii = 1;
	else if (strcmp(a, "--errors") == 0)
		op->errors = 1;
	else if (strcmp(a, "--unbuffered") == 0 || strcmp(a, "-u") == 0)
		op->unbuffered = 1;
	else if (strcmp(a, "--exact") == 0 || strcmp(a, "--no-exact") == 0) {
		int x = a[2] == 'e';

		if (op->exact == !x)
			cli_die("%s and %s: choose one", x ? "--no-exact" :
			    "--exact", a);
		op->exact = x;
	} else if (strncmp(a, "--method=", 9) == 0) {
		if (*method_word && strcmp(*method_word, a) != 0)
			cli_die("%.80s and %.80s: choose one method",
			    *method_word, a);
		*method_word = a;
	} else if (strncmp(a, "--digits=", 9) == 0) {
		int d = parse_digits(a + 9);

		if (d < 0)
			cli_die("%.80s: expected an integer from 1 to 17", a);
		if (op->digits && op->digits != d)
			cli_die("--digits=%d and %.80s: choose one", op->digits,
			    a);
		op->digits = d;
	} else
		return 0;
	return 1;
}

/*
 * The brief answer (--brief, and batch mode's lines) has no room for the
 * error bounds that --errors asks for; JSON carries them ("t_err"), so
 * with --json there is no conflict.  op->method must be resolved.
 */
void
opts_check(const struct opts *op)
{
	if (op->errors && !op->json && op->brief)
		cli_die("--errors and --brief: the brief answer has no error "
		    "bounds (--json gives them as t_err)");
	if (op->errors && !op->json && op->batch)
		cli_die("--errors and --batch: a batch answer has no error "
		    "bounds (--json gives them as t_err)");
	/* the other methods reproduce formulas; they bound nothing, and
	   "t = 1e8 +- 0" for a wrong t would be a lie */
	if (op->errors && op->method != RC_METHOD_STABLE)
		cli_die("--errors and --method=%s: only the stable method "
		    "has error bounds", rc_method_name(op->method));
}

