/*
 * test_xround.c: the correct rounding of exact values (cli/xround.c)
 * against tests/xround_cases.h, which tests/xround_table.py computes
 * with Python's fractions and decimal modules, independently of
 * raycalc: for each rational or surd a + b*sqrt(k), the double nearest
 * to it (ties to even) and its rounding to --digits significant digits
 * as num_format lays numbers out.
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "check.h"
#include "num.h"
#include "xround.h"

struct xcase {
	const char *an, *ad, *bn, *bd, *k;
	int digits;
	double x;
	const char *s;
};

static const struct xcase cases[] = {
#include "xround_cases.h"
};

static int
rat_of(rat *r, const char *n, const char *d)
{
	big bn, bd;
	int st;

	big_init(&bn);
	big_init(&bd);
	st = big_from_dec(&bn, n, strlen(n)) || big_from_dec(&bd, d, strlen(d)) ||
	    rat_set_big(r, &bn, &bd);
	big_free(&bn);
	big_free(&bd);
	return st;
}

int
main(void)
{
	size_t i, n = sizeof cases / sizeof cases[0];
	char id[32], what[128], detail[256], buf[NUM_BUFSZ], want[NUM_BUFSZ];

	for (i = 0; i < n; i++) {
		const struct xcase *c = &cases[i];
		rat a, b;
		big k;
		xs v;
		double x = NAN;
		int ok;

		rat_init(&a);
		rat_init(&b);
		big_init(&k);
		ok = rat_of(&a, c->an, c->ad) == 0 && rat_of(&b, c->bn, c->bd) == 0 &&
		    big_from_dec(&k, c->k, strlen(c->k)) == 0;
		v.a.r = &a;
		v.b.r = &b;
		v.k = strcmp(c->k, "0") ? &k : NULL;
		snprintf(id, sizeof id, "xround-1.%zu", i + 1);
		snprintf(what, sizeof what, "(%.12s/%.12s) + (%.8s/%.8s)*sqrt(%.12s)",
		    c->an, c->ad, c->bn, c->bd, c->k);
		ok = ok && xr_double(&v, &x) == 0;
		snprintf(detail, sizeof detail, "got %a, expected %a (%g ulps)",
		    x, c->x, check_ulps(x, c->x));
		check_report(ok && x == c->x, id, what, detail);

		snprintf(id, sizeof id, "xround-2.%zu", i + 1);
		if (c->s[0])
			snprintf(want, sizeof want, "%s", c->s);
		else
			num_format(want, c->x, c->digits);
		buf[0] = '\0';
		ok = xr_format(buf, &v, c->digits) > 0;
		snprintf(detail, sizeof detail, "--digits=%d: got \"%s\", "
		    "expected \"%s\"", c->digits, buf, want);
		check_report(ok && strcmp(buf, want) == 0, id, what, detail);
		rat_free(&a);
		rat_free(&b);
		big_free(&k);
	}
	return check_failed != 0;
}
