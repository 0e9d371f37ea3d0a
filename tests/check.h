/*
 * check.h: the unit-test protocol shared by every tests/test_*.c.
 *
 * Each check prints one line: "ok ID description" or
 * "FAIL ID description: details", or "skip ID description: why" for a
 * check that cannot run here.  tests/run.sh counts these lines over all
 * test programs and prints the closing "N skipped" and "N passed, N failed".
 * IDs are numbered like SQLite's (sphere-2.3) so that a failure names its
 * case.
 */
#ifndef CHECK_H
#define CHECK_H

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static int check_failed;

/* Distance in ulps between two doubles (0 when equal, huge across NaN). */
static inline double
check_ulps(double a, double b)
{
	int64_t ia, ib;

	if (isnan(a) || isnan(b))
		return INFINITY;
	if (a == b)
		return 0;
	memcpy(&ia, &a, sizeof ia);
	memcpy(&ib, &b, sizeof ib);
	if (ia < 0)
		ia = INT64_MIN - ia;
	if (ib < 0)
		ib = INT64_MIN - ib;
	return ia > ib ? (double)ia - (double)ib : (double)ib - (double)ia;
}

static inline void
check_report(int ok, const char *id, const char *what, const char *detail)
{
	if (ok)
		printf("ok %s %s\n", id, what);
	else {
		printf("FAIL %s %s: %s\n", id, what, detail);
		check_failed++;
	}
}

/*
 * A check that cannot run because the compiler or the machine lacks what
 * it needs (__int128, __float128).  Outside CI it is a counted skip; with
 * CI=true in the environment it is a failure, so that CI cannot pass
 * without running it (issue 12, item 10).
 */
static inline void
check_skip(const char *id, const char *what, const char *why)
{
	const char *ci = getenv("CI");

	if (ci != NULL && strcmp(ci, "true") == 0) {
		printf("FAIL %s %s: %s (CI=true: a check that cannot run "
		    "fails)\n", id, what, why);
		check_failed++;
	} else
		printf("skip %s %s: %s\n", id, what, why);
}

/* Check a boolean; detail is printed on failure. */
#define CHECK(id, what, cond) \
	check_report(!!(cond), (id), (what), #cond)

/* Check got within maxulp of want; prints both in %a and the distance. */
static inline void
check_ulp(const char *id, const char *what, double got, double want,
    double maxulp)
{
	char buf[256];
	double u = check_ulps(got, want);

	snprintf(buf, sizeof buf, "got %a (%.17g) want %a (%.17g): %.0f ulp > %g",
	    got, got, want, want, u, maxulp);
	check_report(u <= maxulp, id, what, buf);
}

/* Exit status of a test program: 1 if any check failed. */
#define CHECK_EXIT() return check_failed != 0
#endif
