/*
 * test_num.c: unit tests of cli/num.c and cli/numfmt.c (number reading and printing).
 *
 * Expected values come from outside the code under test: hex literals
 * checked against Python's correctly rounded float() and float.hex(),
 * hand-derived strings, or an independent brute force (strtod over
 * printf's "%.*e" at every precision).
 */
#include <float.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "num.h"

static char detail[512];

static const char *
stname(int st)
{
	static const char *names[] = {
		"NUM_OK", "NUM_ESYNTAX", "NUM_ERANGE", "NUM_EZERODIV",
		"NUM_ECOUNT"
	};

	return st >= 0 && st <= NUM_ECOUNT ? names[st] : "?";
}

/* A readable description of a possibly huge input. */
static const char *
shown(const char *s)
{
	static char buf[80];
	size_t len = strlen(s);

	if (len < 48)
		snprintf(buf, sizeof buf, "\"%s\"", s);
	else
		snprintf(buf, sizeof buf, "\"%.20s...\" (%zu chars)", s, len);
	return buf;
}

static void
parse_ok(const char *id, const char *s, double want)
{
	char what[128];
	double got = 12345;
	int st;

	snprintf(what, sizeof what, "num_parse %s", shown(s));
	st = num_parse(s, strlen(s), &got);
	if (st != NUM_OK) {
		snprintf(detail, sizeof detail, "status %s, want NUM_OK",
		    stname(st));
		check_report(0, id, what, detail);
		return;
	}
	if (want == 0 && signbit(got) != signbit(want)) {
		snprintf(detail, sizeof detail, "got %a want %a", got, want);
		check_report(0, id, what, detail);
		return;
	}
	check_ulp(id, what, got, want, 0);
}

static void
parse_err(const char *id, const char *s, int want)
{
	char what[128];
	double got = 12345;
	int st;

	snprintf(what, sizeof what, "num_parse %s is %s", shown(s),
	    stname(want));
	st = num_parse(s, strlen(s), &got);
	snprintf(detail, sizeof detail, "status %s, value %a", stname(st),
	    got);
	check_report(st == want && got == 12345, id, what, detail);
}

static void
fmt(const char *id, double x, int digits, const char *want)
{
	char what[128], buf[NUM_BUFSZ];
	size_t n;

	snprintf(what, sizeof what, "num_format(%a, %d) is \"%s\"", x, digits,
	    want);
	memset(buf, 'X', sizeof buf);
	n = num_format(buf, x, digits);
	snprintf(detail, sizeof detail, "got \"%.*s\" length %zu",
	    NUM_BUFSZ - 1, buf, n);
	check_report(n < NUM_BUFSZ && strcmp(buf, want) == 0 &&
	    n == strlen(want), id, what, detail);
}

static void
vec_ok(const char *id, const char *s, int wantdim, double x, double y,
    double z)
{
	char what[128];
	double v[3] = { 7, 7, 7 };
	int dim = 9, st;

	snprintf(what, sizeof what, "vec_parse \"%s\"", s);
	st = vec_parse(s, v, &dim);
	snprintf(detail, sizeof detail, "status %s dim %d v %a %a %a",
	    stname(st), dim, v[0], v[1], v[2]);
	check_report(st == NUM_OK && dim == wantdim && v[0] == x &&
	    v[1] == y && v[2] == z, id, what, detail);
}

static void
vec_err(const char *id, const char *s, int want)
{
	char what[128];
	double v[3] = { 7, 7, 7 };
	int dim = 9, st;

	snprintf(what, sizeof what, "vec_parse \"%s\" is %s, v untouched", s,
	    stname(want));
	st = vec_parse(s, v, &dim);
	snprintf(detail, sizeof detail, "status %s dim %d v %a %a %a",
	    stname(st), dim, v[0], v[1], v[2]);
	check_report(st == want && dim == 9 && v[0] == 7 && v[1] == 7 &&
	    v[2] == 7, id, what, detail);
}

static uint64_t rng = 0x9e3779b97f4a7c15ULL;

/* Marsaglia's xorshift64: a fixed seed, so failures reproduce. */
static uint64_t
xorshift(void)
{
	rng ^= rng << 13;
	rng ^= rng >> 7;
	rng ^= rng << 17;
	return rng;
}

static double
frombits(uint64_t u)
{
	double d;

	memcpy(&d, &u, sizeof d);
	return d;
}

static uint64_t
tobits(double d)
{
	uint64_t u;

	memcpy(&u, &d, sizeof u);
	return u;
}

/* Significant digits in a num_format result (leading/trailing zeros out). */
static int
sigdigits(const char *s)
{
	char d[64];
	int n = 0, i = 0;

	for (; *s != '\0' && *s != 'e'; s++)
		if (*s >= '0' && *s <= '9' && n < 63)
			d[n++] = *s;
	while (i < n && d[i] == '0')
		i++;
	while (n > i && d[n - 1] == '0')
		n--;
	return n - i;
}

/* Smallest printf precision whose nearest decimal reads back as x. */
static int
brute_shortest(double x)
{
	char buf[64];
	int p;

	for (p = 1; p < 17; p++) {
		snprintf(buf, sizeof buf, "%.*e", p - 1, x);
		if (strtod(buf, NULL) == x)
			return p;
	}
	return 17;
}

/*
 * Whether some decimal of k significant digits reads back as x.  The
 * rounding interval of x is an interval around x, so if any k-digit
 * decimal lies in it, so does the k-digit decimal just below or just
 * above x: the nearest one or its neighbour on the other side.  Try the
 * nearest and both its neighbours, as an integer mantissa and exponent.
 */
static int
some_k_digits(double x, int k)
{
	char buf[64], *p;
	unsigned long long m;
	int e, delta;

	snprintf(buf, sizeof buf, "%.*e", k - 1, fabs(x));
	m = 0;
	for (p = buf; *p != 'e'; p++)
		if (*p >= '0' && *p <= '9')
			m = m * 10 + (unsigned long long)(*p - '0');
	e = atoi(p + 1) - (k - 1);
	for (delta = -1; delta <= 1; delta++) {
		snprintf(buf, sizeof buf, "%llue%d", m + (unsigned long long)delta,
		    e);
		if (strtod(buf, NULL) == fabs(x))
			return 1;
	}
	return 0;
}

/*
 * Check that s reads back as x bit for bit (zero as either zero) and is
 * the shortest: no decimal with one digit fewer reads back.
 */
static int
shortest_ok(double x, const char *s, int brute, char *why, size_t whysz)
{
	double back = strtod(s, NULL), mine;
	int k = sigdigits(s);

	if (x == 0 ? back != 0 : tobits(back) != tobits(x)) {
		snprintf(why, whysz, "%a printed \"%s\" reads back %a", x, s,
		    back);
		return 0;
	}
	if (num_parse(s, strlen(s), &mine) != NUM_OK ||
	    (x == 0 ? mine != 0 : tobits(mine) != tobits(x))) {
		snprintf(why, whysz, "%a printed \"%s\": num_parse disagrees",
		    x, s);
		return 0;
	}
	if (brute > 0 && k > brute) {
		snprintf(why, whysz, "%a printed \"%s\" (%d digits), %%.%dg "
		    "reads back", x, s, k, brute);
		return 0;
	}
	if (brute > 0 && k > 1 && some_k_digits(x, k - 1)) {
		snprintf(why, whysz, "%a printed \"%s\": %d digits suffice", x,
		    s, k - 1);
		return 0;
	}
	return 1;
}

static void
test_accept(void)
{
	parse_ok("num-1.1", "0", 0.0);
	parse_ok("num-1.2", "-0", -0.0);
	parse_ok("num-1.3", "+0", 0.0);
	parse_ok("num-1.4", "4", 4);
	parse_ok("num-1.5", "+4", 4);
	parse_ok("num-1.6", "-10", -10);
	parse_ok("num-1.7", "-1.5", -1.5);
	parse_ok("num-1.8", ".5", 0.5);
	parse_ok("num-1.9", "-.5", -0.5);
	parse_ok("num-1.10", "5.", 5);
	parse_ok("num-1.11", "2e-3", 0x1.0624dd2f1a9fcp-9);
	parse_ok("num-1.12", "2E+3", 2000);
	parse_ok("num-1.13", "2e3", 2000);
	parse_ok("num-1.14", "1.e2", 100);
	parse_ok("num-1.15", ".5e1", 5);
	parse_ok("num-1.16", "007", 7);
	parse_ok("num-1.17", "0.1", 0x1.999999999999ap-4);
	parse_ok("num-1.18", "0.000000000000000000000000000001e30", 1);
	parse_ok("num-1.19", "123456789012345678901234567890",
	    0x1.8ee90ff6c373ep+96);
	parse_ok("num-1.20", "1e23", 0x1.52d02c7e14af6p+76);
	parse_ok("num-1.21", "8.9255e-308", 0x1.00b9970eb38c2p-1020);
	parse_ok("num-1.22", "0e400", 0.0);
	parse_ok("num-1.23", "-0.000e-99999999999999999999", -0.0);
	parse_ok("num-1.24", "1E0", 1);
	parse_ok("num-1.25", "3.14159", 0x1.921f9f01b866ep+1);
}

static void
test_reject(void)
{
	static const struct {
		const char *s;
		int st;
	} t[] = {
		{ "", NUM_ESYNTAX }, { " 1", NUM_ESYNTAX },
		{ "1 ", NUM_ESYNTAX }, { "1 2", NUM_ESYNTAX },
		{ "+", NUM_ESYNTAX }, { "-", NUM_ESYNTAX },
		{ ".", NUM_ESYNTAX }, { "-.", NUM_ESYNTAX },
		{ "e5", NUM_ESYNTAX }, { ".e5", NUM_ESYNTAX },
		{ "1e", NUM_ESYNTAX }, { "1e+", NUM_ESYNTAX },
		{ "1e-", NUM_ESYNTAX }, { "1.2.3", NUM_ESYNTAX },
		{ "1..2", NUM_ESYNTAX }, { "--1", NUM_ESYNTAX },
		{ "+-1", NUM_ESYNTAX }, { "inf", NUM_ESYNTAX },
		{ "-inf", NUM_ESYNTAX }, { "infinity", NUM_ESYNTAX },
		{ "nan", NUM_ESYNTAX }, { "NaN", NUM_ESYNTAX },
		{ "0x10", NUM_ESYNTAX }, { "0x1p3", NUM_ESYNTAX },
		{ "0X1", NUM_ESYNTAX }, { "1f", NUM_ESYNTAX },
		{ "1,5", NUM_ESYNTAX }, { "1e5.5", NUM_ESYNTAX },
		{ "1_000", NUM_ESYNTAX }, { "\xc2\xbd", NUM_ESYNTAX },
		{ "1/", NUM_ESYNTAX }, { "/2", NUM_ESYNTAX },
		{ "/", NUM_ESYNTAX }, { "1/2/3", NUM_ESYNTAX },
		{ "1//2", NUM_ESYNTAX }, { "1/ 2", NUM_ESYNTAX },
		{ "x/0", NUM_ESYNTAX }, { "(1)", NUM_ESYNTAX },
		{ "1e400", NUM_ERANGE }, { "-1e400", NUM_ERANGE },
		{ "1e-400", NUM_ERANGE }, { "-1e-400", NUM_ERANGE },
		{ "1.8e308", NUM_ERANGE },
		{ "1.7976931348623159e308", NUM_ERANGE },
		{ "2.4703282292062327e-324", NUM_ERANGE },
		{ "1e99999999999999999999999", NUM_ERANGE },
		{ "1e-99999999999999999999999", NUM_ERANGE },
		{ "1e400/2", NUM_ERANGE }, { "1/1e400", NUM_ERANGE },
		{ "1e308/1e-308", NUM_ERANGE }, { "-1e300/1e-300", NUM_ERANGE },
		{ "1e-300/1e300", NUM_ERANGE },
		{ "1/0", NUM_EZERODIV }, { "0/0", NUM_EZERODIV },
		{ "1/0.0", NUM_EZERODIV }, { "1/-0", NUM_EZERODIV },
		{ "5/0e10", NUM_EZERODIV }, { "1e400/0", NUM_ERANGE },
		{ "x/1e400", NUM_ESYNTAX },
	};
	char id[32];
	size_t i;

	for (i = 0; i < sizeof t / sizeof t[0]; i++) {
		snprintf(id, sizeof id, "num-2.%zu", i + 1);
		parse_err(id, t[i].s, t[i].st);
	}
}

static void
test_fraction(void)
{
	volatile double three = 3, seven = 7;

	parse_ok("num-3.1", "1/2", 0.5);
	parse_ok("num-3.2", "-3/4", -0.75);
	parse_ok("num-3.3", "1/-4", -0.25);
	parse_ok("num-3.4", "-1/-4", 0.25);
	parse_ok("num-3.5", "+1/+4", 0.25);
	parse_ok("num-3.6", "1e3/7", 1000 / seven);
	parse_ok("num-3.7", "1/3", 1.0 / three);
	parse_ok("num-3.8", "2/3", 2.0 / three);
	parse_ok("num-3.9", "0.5/0.25", 2);
	parse_ok("num-3.10", "-0/5", -0.0);
	parse_ok("num-3.11", "0/-5", -0.0);
	parse_ok("num-3.12", "1e-300/1e10", 0x0.012688b70e62bp-1022);
	parse_ok("num-3.13", ".5/.5", 1);
	parse_ok("num-3.14", "6/2e0", 3);
}

static void
test_range(void)
{
	parse_ok("num-4.1", "1.7976931348623157e308", DBL_MAX);
	parse_ok("num-4.2", "1.7976931348623158e308", DBL_MAX);
	parse_ok("num-4.3", "-1.7976931348623157e308", -DBL_MAX);
	parse_ok("num-4.4", "4.9e-324", 0x0.0000000000001p-1022);
	parse_ok("num-4.5", "5e-324", 0x0.0000000000001p-1022);
	parse_ok("num-4.6", "2.4703282292062328e-324", 0x0.0000000000001p-1022);
	parse_ok("num-4.7", "-4.9e-324", -0x0.0000000000001p-1022);
	parse_ok("num-4.8", "1e-310", 0x0.012688b70e62bp-1022);
	parse_ok("num-4.9", "2.2250738585072011e-308", 0x0.fffffffffffffp-1022);
	parse_ok("num-4.10", "2.2250738585072012e-308", DBL_MIN);
	parse_ok("num-4.11", "2.2250738585072014e-308", DBL_MIN);
	/* Ties round to even; one digit more breaks the tie. */
	parse_ok("num-4.12", "9007199254740993", 0x1p53);
	parse_ok("num-4.13", "9007199254740995", 0x1.0000000000002p+53);
	parse_ok("num-4.14", "9007199254740993.0000000000000000001",
	    0x1.0000000000001p+53);
	parse_ok("num-4.15", "9007199254740994.9999", 0x1.0000000000001p+53);
	parse_ok("num-4.16", "1.00000000000000011102230246251565404236316680908203125",
	    1);
	parse_ok("num-4.17", "1.00000000000000011102230246251565404236316680908203126",
	    0x1.0000000000001p+0);
}

/* 2^-1075 is these digits times 10^-1075 (from Python's decimal). */
#define HALF_MIN_SUB \
	    "247032822920623272088284396434110686182529901307162382212792" \
	    "841250337753635104375932649918180817996189898282347722858865" \
	    "463328355177969898199387398005390939063150356595155702263922" \
	    "908583924491051844359318028499365361525003193704576782492193" \
	    "656236698636584807570015857692699037063119282795585513329278" \
	    "343384093519780155312465972635795746227664652728272200563740" \
	    "064854999770965994704540208281662262378573934507363390079677" \
	    "619305775067401763246736009689513405355374585166611342237666" \
	    "786041621596804619144672918403005300575308490487653917113865" \
	    "916462395249126236538818796362393732804238910186723484976682" \
	    "350898633885879256283027559956575244555072551893136908362547" \
	    "791869486679949683240497058210285131854513962138377228261454" \
	    "37693412532098591327667236328125"

/* Build "head" + n copies of c + "tail" in a malloc'd string. */
static char *
build(const char *head, size_t n, char c, const char *tail)
{
	size_t hl = strlen(head), tl = strlen(tail);
	char *s = malloc(hl + n + tl + 1);

	if (s == NULL) {
		perror("malloc");
		exit(2);
	}
	memcpy(s, head, hl);
	memset(s + hl, c, n);
	memcpy(s + hl + n, tail, tl + 1);
	return s;
}

static void
test_long(void)
{
	char *s;
	char unterminated[3] = { '1', '.', '5' };
	double d = 0;
	int st;

	/* 5000 mantissa digits; only the last decides the rounding. */
	s = build("9007199254740993", 4983, '0', "1e-4984");
	parse_ok("num-5.1", s, 0x1.0000000000001p+53);
	free(s);
	s = build("9007199254740993", 4983, '0', "0e-4984");
	parse_ok("num-5.2", s, 0x1p53);
	free(s);
	s = build("0.", 4998, '0', "1e4999");
	parse_ok("num-5.3", s, 1);
	free(s);
	s = build("0.", 5000, '3', "");
	parse_ok("num-5.4", s, 1.0 / 3);
	free(s);
	s = build("0.", 4999, '9', "");
	parse_ok("num-5.5", s, 1);
	free(s);
	s = build("1", 4999, '0', "");
	parse_err("num-5.6", s, NUM_ERANGE);
	free(s);
	s = build("1", 4999, '0', "e-4999");
	parse_ok("num-5.7", s, 1);
	free(s);
	s = build("1.", 99998, '0', "1");
	parse_ok("num-5.8", s, 1);
	free(s);
	s = build("1", 300, '0', "/1e300");
	parse_ok("num-5.9", s, 1);
	free(s);
	s = build("1", 5000, '0', "/1e5000");
	parse_err("num-5.17", s, NUM_ERANGE);
	free(s);
	s = build("1", 5000, '0', "x");
	parse_err("num-5.10", s, NUM_ESYNTAX);
	free(s);
	/*
	 * The exact midpoint 2^-1075 between 0 and the smallest subnormal
	 * (752 digits), then 1000 zeros: a 1 after them breaks the tie
	 * upwards, without it the tie goes to even, to 0.
	 */
	s = build(HALF_MIN_SUB, 1000, '0', "1e-2076");
	parse_ok("num-5.11", s, 0x0.0000000000001p-1022);
	free(s);
	s = build(HALF_MIN_SUB, 1000, '0', "e-2075");
	parse_err("num-5.12", s, NUM_ERANGE);
	free(s);

	st = num_parse("12345", 2, &d);
	CHECK("num-5.13", "num_parse reads only len bytes",
	    st == NUM_OK && d == 12);
	st = num_parse(unterminated, sizeof unterminated, &d);
	CHECK("num-5.14", "num_parse of an unterminated buffer",
	    st == NUM_OK && d == 1.5);
	st = num_parse("1/2", 1, &d);
	CHECK("num-5.15", "num_parse stops before a '/' beyond len",
	    st == NUM_OK && d == 1);
	st = num_parse("12", 0, &d);
	CHECK("num-5.16", "num_parse of zero bytes is NUM_ESYNTAX",
	    st == NUM_ESYNTAX);
}

static void
test_vec(void)
{
	vec_ok("num-6.1", "0,0,-5", 3, 0, 0, -5);
	vec_ok("num-6.2", "(0,0,-5)", 3, 0, 0, -5);
	vec_ok("num-6.3", "1/2,0", 2, 0.5, 0, 0);
	vec_ok("num-6.4", "(1,2)", 2, 1, 2, 0);
	vec_ok("num-6.5", "-1.5,2e3,.5", 3, -1.5, 2000, 0.5);
	vec_ok("num-6.6", "(1/2,-3/4,1/-4)", 3, 0.5, -0.75, -0.25);
	vec_ok("num-6.7", "4.9e-324,0", 2, 0x0.0000000000001p-1022, 0, 0);
	vec_err("num-6.8", "1", NUM_ECOUNT);
	vec_err("num-6.9", "1,2,3,4", NUM_ECOUNT);
	vec_err("num-6.10", "1,,2", NUM_ECOUNT);
	vec_err("num-6.11", ",1,2", NUM_ECOUNT);
	vec_err("num-6.12", "1,2,", NUM_ECOUNT);
	vec_err("num-6.13", "", NUM_ECOUNT);
	vec_err("num-6.14", "()", NUM_ECOUNT);
	vec_err("num-6.15", "(,)", NUM_ECOUNT);
	vec_err("num-6.16", "(1)", NUM_ECOUNT);
	vec_err("num-6.17", "1,2,3,4,5", NUM_ECOUNT);
	vec_err("num-6.18", "1;2", NUM_ECOUNT);
	vec_err("num-6.19", "x,y,z,w", NUM_ECOUNT);
	vec_err("num-6.20", "(1,2", NUM_ESYNTAX);
	vec_err("num-6.21", "1,2)", NUM_ESYNTAX);
	vec_err("num-6.22", "((1,2))", NUM_ESYNTAX);
	vec_err("num-6.23", "1, 2", NUM_ESYNTAX);
	vec_err("num-6.24", " 1,2", NUM_ESYNTAX);
	vec_err("num-6.25", "1,x", NUM_ESYNTAX);
	vec_err("num-6.26", "1,1e400,x", NUM_ERANGE);
	vec_err("num-6.27", "1,1/0", NUM_EZERODIV);
	vec_err("num-6.28", "1,2,inf", NUM_ESYNTAX);
	vec_err("num-6.29", "(1,2,3))", NUM_ESYNTAX);
}

static void
test_strerror(void)
{
	CHECK("num-6.30", "num_strerror(NUM_ESYNTAX)",
	    strcmp(num_strerror(NUM_ESYNTAX), "not a number") == 0);
	CHECK("num-6.31", "num_strerror(NUM_ERANGE)",
	    strcmp(num_strerror(NUM_ERANGE), "number out of range") == 0);
	CHECK("num-6.32", "num_strerror(NUM_EZERODIV)",
	    strcmp(num_strerror(NUM_EZERODIV), "division by zero") == 0);
	CHECK("num-6.33", "num_strerror(NUM_ECOUNT)",
	    strcmp(num_strerror(NUM_ECOUNT), "expected 2 or 3 components") ==
	    0);
	CHECK("num-6.34", "num_strerror of an unknown status is not NULL",
	    num_strerror(-1) != NULL && num_strerror(99) != NULL &&
	    num_strerror(NUM_OK) != NULL);
}

static void
test_format(void)
{
	volatile double three = 3;

	fmt("num-7.1", 0.1, 0, "0.1");
	fmt("num-7.2", 4, 0, "4");
	fmt("num-7.3", -10, 0, "-10");
	fmt("num-7.4", 123456789012.0, 0, "123456789012");
	fmt("num-7.5", 0.000001, 0, "0.000001");
	fmt("num-7.6", 1e21, 0, "1e21");
	fmt("num-7.7", 1.5e-7, 0, "1.5e-7");
	fmt("num-7.8", -2.5e300, 0, "-2.5e300");
	fmt("num-7.9", 0x0.0000000000001p-1022, 0, "5e-324");
	fmt("num-7.10", -0.0, 0, "0");
	fmt("num-7.11", 0.0, 0, "0");
	fmt("num-7.12", NAN, 0, "nan");
	fmt("num-7.13", INFINITY, 0, "inf");
	fmt("num-7.14", -INFINITY, 0, "-inf");
	fmt("num-7.15", 1 / three, 0, "0.3333333333333333");
	fmt("num-7.16", 0x1p53, 0, "9007199254740992");
	fmt("num-7.17", 1e23, 0, "1e23");
	fmt("num-7.18", 0.3, 0, "0.3");
	fmt("num-7.19", 100, 0, "100");
	fmt("num-7.20", 123e18, 0, "123000000000000000000");
	fmt("num-7.21", 1e-7, 0, "1e-7");
	fmt("num-7.22", 0.1 + 0.2, 0, "0.30000000000000004");
	fmt("num-7.23", DBL_MAX, 0, "1.7976931348623157e308");
	fmt("num-7.24", DBL_MIN, 0, "2.2250738585072014e-308");
	fmt("num-7.25", 0x0.fffffffffffffp-1022, 0, "2.225073858507201e-308");
	fmt("num-7.26", 0x0.0000000000002p-1022, 0, "1e-323");
	fmt("num-7.27", 0x1p63, 0, "9223372036854776000");
	fmt("num-7.28", 999999999999999900000.0, 0, "999999999999999900000");
	fmt("num-7.29", -0.000001234, 0, "-0.000001234");
	fmt("num-7.30", 12.5, 0, "12.5");
	fmt("num-7.31", 1e22, 0, "1e22");
	fmt("num-7.32", 0x1.0000000000001p+53, 0, "9007199254740994");
	fmt("num-7.33", 9007199254740991.0, 0, "9007199254740991");
	fmt("num-7.34", -1.5, 0, "-1.5");
	fmt("num-7.35", 5e-7, 0, "5e-7");
	fmt("num-7.36", 1.2345678901234568e-300, 0, "1.2345678901234568e-300");
	fmt("num-7.37", -123.456, 0, "-123.456");
	fmt("num-7.38", 2e-3, 0, "0.002");
	fmt("num-7.39", 1e100, 0, "1e100");
	fmt("num-7.40", 5e-324 * 3, 0, "1.5e-323");
	/* Powers of two whose shortest is not the nearest 16 digits. */
	fmt("num-7.41", 0x1p-1022 * 0x1p+1, 0, "4.450147717014403e-308");
	fmt("num-7.42", 0x1p+1023, 0, "8.98846567431158e307");
	fmt("num-7.43", 0x1p-1070, 0, "8e-323");
}

static void
test_digits(void)
{
	fmt("num-8.1", 3.14159, 3, "3.14");
	fmt("num-8.2", 2.5505102572168, 5, "2.5505");
	fmt("num-8.3", 1234567, 3, "1230000");
	fmt("num-8.4", 9.996, 3, "10");
	fmt("num-8.5", 0.00001234567, 3, "0.0000123");
	fmt("num-8.6", 9.9999e20, 2, "1e21");
	fmt("num-8.7", 0.1, 17, "0.10000000000000001");
	fmt("num-8.8", 0.1, 99, "0.10000000000000001");
	fmt("num-8.9", 0.1, -1, "0.1");
	fmt("num-8.10", 2.5, 1, "2");
	fmt("num-8.11", 3.5, 1, "4");
	fmt("num-8.12", -0.0, 3, "0");
	fmt("num-8.13", 1.0 / 3, 1, "0.3");
	fmt("num-8.14", 4, 3, "4");
	fmt("num-8.15", 9.99999999e-7, 3, "0.000001");
	fmt("num-8.16", 1e300, 3, "1e300");
	fmt("num-8.17", 0x1p53, 16, "9007199254740992");
	fmt("num-8.18", 0x1p53, 15, "9007199254740990");
	fmt("num-8.19", 123456789, 17, "123456789");
	fmt("num-8.20", -2.5505102572168, 5, "-2.5505");
	fmt("num-8.21", 0x0.0000000000001p-1022, 3, "4.94e-324");
}

/* Random finite doubles: every sixteenth forced subnormal. */
static double
random_double(int i)
{
	uint64_t u;
	double x;

	do {
		u = xorshift();
		if (i % 16 == 0)
			u &= 0x800fffffffffffffULL;
		x = frombits(u);
	} while (!isfinite(x));
	return x;
}

static void
test_roundtrip(void)
{
	char buf[NUM_BUFSZ], ref[64], msg[256], why[256];
	char what[128];
	double x, y, back;
	int i, k, d, bad, shorter;

	bad = shorter = 0;
	why[0] = '\0';
	for (i = 0; i < 200000; i++) {
		x = random_double(i);
		if (num_format(buf, x, 0) >= NUM_BUFSZ) {
			if (bad++ == 0)
				snprintf(why, sizeof why, "%a overflows buf", x);
			continue;
		}
		k = i % 10 == 0 ? brute_shortest(x) : 0;
		if (!shortest_ok(x, buf, k, msg, sizeof msg) && bad++ == 0)
			snprintf(why, sizeof why, "%s", msg);
		if (k > 0 && sigdigits(buf) < k)
			shorter++;
	}
	snprintf(what, sizeof what, "200000 random doubles read back exactly,"
	    " 20000 of them checked shortest (%d beat %%.Ng)", shorter);
	snprintf(detail, sizeof detail, "%d bad, first: %s", bad, why);
	check_report(bad == 0, "num-9.1", what, detail);

	/* The lopsided rounding intervals: every power of two, both signs. */
	bad = shorter = 0;
	for (i = -1074; i <= 1023; i++) {
		x = ldexp(i % 2 ? -1.0 : 1.0, i);
		num_format(buf, x, 0);
		k = brute_shortest(x);
		if (!shortest_ok(x, buf, k, msg, sizeof msg) && bad++ == 0)
			snprintf(why, sizeof why, "%s", msg);
		if (sigdigits(buf) < k)
			shorter++;
	}
	snprintf(what, sizeof what, "all powers of two are shortest "
	    "(%d beat %%.Ng)", shorter);
	snprintf(detail, sizeof detail, "%d bad, first: %s", bad, why);
	check_report(bad == 0, "num-9.2", what, detail);

	/* Neighbours of the edges of the range and of powers of ten. */
	bad = 0;
	for (i = 0; i < 4000; i++) {
		static const double base[] = {
			DBL_MIN, DBL_MAX, 0x0.0000000000001p-1022, 1e21, 1e-6,
			1e-7, 1, 0x1p53, 1e15, 1e16, 1e17, 1e23, 0.1, 1e308
		};

		x = base[i % (sizeof base / sizeof base[0])];
		for (k = i / 28; k > 0; k--)
			x = i % 2 ? nextafter(x, 0) : nextafter(x, INFINITY);
		if (!isfinite(x))
			continue;
		num_format(buf, x, 0);
		if (!shortest_ok(x, buf, brute_shortest(x), msg, sizeof msg) &&
		    bad++ == 0)
			snprintf(why, sizeof why, "%s", msg);
	}
	snprintf(detail, sizeof detail, "%d bad, first: %s", bad, why);
	check_report(bad == 0, "num-9.3",
	    "neighbours of range edges and powers of ten are shortest", detail);

	/* Digits mode against printf's own rounding to d digits. */
	bad = 0;
	for (i = 0; i < 20000; i++) {
		x = random_double(i);
		d = 1 + i % 17;
		num_format(buf, x, d);
		snprintf(ref, sizeof ref, "%.*e", d - 1, x);
		back = strtod(buf, NULL);
		y = strtod(ref, NULL);
		if ((x == 0 ? back != 0 : back != y) || sigdigits(buf) > d) {
			if (bad++ == 0)
				snprintf(why, sizeof why, "%a digits %d: \"%s\", "
				    "printf \"%s\"", x, d, buf, ref);
		}
	}
	snprintf(detail, sizeof detail, "%d bad, first: %s", bad, why);
	check_report(bad == 0, "num-9.4",
	    "20000 random doubles in digits mode match %.*e", detail);
}

/*
 * The one-pass fast path (<= 19 digits, |exp10| <= 22, integer <= 2^53)
 * and its edges: halfway cases just past 2^53 must go to the general
 * path and round to even; subnormal halfway cases too.  Expected values
 * from Python's float() (correctly rounded), as hex.
 */
static void
test_fast(void)
{
	char s[64], why[160];
	double got, want;
	int i, bad, nd, e, k, st;

	parse_ok("num-10.1", "9007199254740992", 0x1p53);
	/* 2^53 + 1: halfway between 2^53 and 2^53 + 2, to even */
	parse_ok("num-10.2", "9007199254740993", 0x1p53);
	/* 2^53 + 3: halfway between 2^53 + 2 and 2^53 + 4, to even */
	parse_ok("num-10.3", "9007199254740995", 0x1.0000000000002p+53);
	/* 2^52 + 1.5: halfway, to even 2^52 + 2 */
	parse_ok("num-10.4", "4503599627370497.5", 0x1.0000000000002p+52);
	parse_ok("num-10.5", "1e22", 1e22);
	parse_ok("num-10.6", "1e-22", 0x1.e392010175ee6p-74);
	parse_ok("num-10.7", "12345678901234567890", 0x1.56a95319d63e1p+63);
	parse_ok("num-10.8", "1844674407370955161.5", 0x1.999999999999ap+60);
	parse_ok("num-10.9", "2.2250738585072011e-308", 0x0.fffffffffffffp-1022);
	parse_ok("num-10.10", "2.2250738585072012e-308", 0x1p-1022);
	/* 1.5 * 2^-1074: halfway between the two smallest subnormals */
	parse_ok("num-10.11", "7.4109846876186982e-324", 0x0.0000000000002p-1022);
	parse_ok("num-10.12", "4.9406564584124654e-324", 0x0.0000000000001p-1022);
	parse_ok("num-10.13", "1.7976931348623158e308", 0x1.fffffffffffffp+1023);
	parse_ok("num-10.14", "-0.3", -0x1.3333333333333p-2);
	parse_ok("num-10.15", "0.000000000000000000000000000000", 0.0);
	parse_ok("num-10.16", "-00.00e5", -0.0);

	/* Random short decimals against glibc's correctly rounded strtod. */
	bad = 0;
	why[0] = '\0';
	for (i = 0; i < 200000; i++) {
		uint64_t u = xorshift();
		int n;

		nd = 1 + (int)(u % 19);
		e = (int)((u >> 8) % 61) - 30;
		n = snprintf(s, sizeof s, "%s", (u >> 20) & 1 ? "-" : "");
		for (k = 0; k < nd; k++)
			s[n++] = (char)('0' + (xorshift() % 10));
		if ((u >> 21) & 1 && nd > 1) {
			/* a decimal point somewhere inside */
			int at = 1 + (int)((u >> 24) % (uint64_t)(nd - 1));
			memmove(s + n - nd + at + 1, s + n - nd + at,
			    (size_t)(nd - at));
			s[n - nd + at] = '.';
			n++;
		}
		n += snprintf(s + n, sizeof s - (size_t)n, "e%d", e);
		want = strtod(s, NULL);
		got = 12345;
		if (num_parse(s, (size_t)n, &got) != NUM_OK ||
		    memcmp(&got, &want, sizeof got) != 0) {
			if (bad++ == 0)
				snprintf(why, sizeof why, "\"%s\": got %a want %a",
				    s, got, want);
		}
	}
	snprintf(detail, sizeof detail, "%d bad, first: %s", bad, why);
	check_report(bad == 0, "num-10.17",
	    "200000 random decimals of 1-19 digits match strtod", detail);

	/*
	 * The Eisel-Lemire range: 1-19 significant digits with exponents
	 * over the whole double range and past it (-360 .. 330), and the
	 * 17-digit forms of random doubles, every one against strtod.
	 */
	bad = 0;
	why[0] = '\0';
	for (i = 0; i < 400000; i++) {
		uint64_t u = xorshift();
		int n;

		if (i % 2) {
			nd = 1 + (int)(u % 19);
			e = (int)((u >> 8) % 691) - 360;
			n = 0;
			for (k = 0; k < nd; k++)
				s[n++] = (char)('0' + (xorshift() % 10));
			n += snprintf(s + n, sizeof s - (size_t)n, "e%d", e);
		} else
			n = snprintf(s, sizeof s, "%.*g", 15 + (int)(u % 5),
			    random_double(i / 2));
		want = strtod(s, NULL);
		got = 12345;
		st = num_parse(s, (size_t)n, &got);
		/* num.h: a nonzero decimal that over- or underflows to 0 or
		   inf is NUM_ERANGE (every digit string here is nonzero but
		   for all zeros, which strtod reads as 0 too) */
		if ((want == 0 && strspn(s, "0") < strcspn(s, "e")) ||
		    isinf(want) ? st != NUM_ERANGE : (st != NUM_OK ||
		    memcmp(&got, &want, sizeof got) != 0)) {
			if (bad++ == 0)
				snprintf(why, sizeof why, "\"%s\": status %d got "
				    "%a want %a", s, st, got, want);
		}
	}
	snprintf(detail, sizeof detail, "%d bad, first: %s", bad, why);
	check_report(bad == 0, "num-10.26", "400000 random decimals of 1-19 "
	    "digits at every exponent, and 15-19 digit forms of random doubles,"
	    " match strtod", detail);

	/*
	 * Hard cases for the fast reader: the decimal midpoints between
	 * adjacent doubles, cut to 19 digits and nudged a unit either way
	 * (so each lies just off a tie and must round to its side), and
	 * exact ties of small exponents (2^53 + 1 times a power of ten
	 * that keeps it exact: to even).
	 */
	bad = 0;
	why[0] = '\0';
	for (i = 0; i < 20000; i++) {
		double x = fabs(random_double(i)), y = nextafter(x, INFINITY);
		char mid[64];
		int n, j;

		if (!isfinite(y) || x < 0x1p-1000)
			continue;
		/* (x + y)/2 in 19 significant digits: %.18e of the long
		   double midpoint is not exact, so go through both ends */
		snprintf(mid, sizeof mid, "%.18e", x / 2 + y / 2);
		for (j = -1; j <= 1; j++) {
			n = snprintf(s, sizeof s, "%s", mid);
			if (j != 0) {
				/* the last mantissa digit moved by one */
				char *ep = strchr(s, 'e');

				if (ep == NULL || ep[-1] == '.' ||
				    (j < 0 && ep[-1] == '0') ||
				    (j > 0 && ep[-1] == '9'))
					continue;
				ep[-1] = (char)(ep[-1] + j);
			}
			want = strtod(s, NULL);
			got = 12345;
			if (num_parse(s, (size_t)n, &got) != NUM_OK ||
			    memcmp(&got, &want, sizeof got) != 0) {
				if (bad++ == 0)
					snprintf(why, sizeof why, "\"%s\": got %a "
					    "want %a", s, got, want);
			}
		}
	}
	/* exact ties through the fast reader's range (num-10.2 and 10.3
	   read the same values as plain integers): 2^53 + 1 = 9007199254740993
	   is halfway between 2^53 and 2^53 + 2, to even 2^53; 2^53 + 3 to
	   2^53 + 4; DBL_MAX's neighbourhood; the smallest normal */
	parse_ok("num-10.27", "90071992547409930e-1", 0x1p53);
	parse_ok("num-10.28", "9007199254740995000e-3", 0x1p53 + 4);
	parse_ok("num-10.29", "1.7976931348623157e308", DBL_MAX);
	parse_ok("num-10.30", "2.2250738585072014e-308", 0x1p-1022);
	parse_ok("num-10.31", "1.7976931348623158e308", DBL_MAX);
	snprintf(detail, sizeof detail, "%d bad, first: %s", bad, why);
	check_report(bad == 0, "num-10.32", "near-midpoints of 20000 random "
	    "double pairs, 19 digits, match strtod", detail);

	/* Subnormal and boundary printing, from Python's repr(). */
	fmt("num-10.18", 0x0.8p-1022, 0, "1.1125369292536007e-308");
	fmt("num-10.19", 0x1p-1060, 0, "8.095e-320");
	fmt("num-10.20", 0x0.000000000007bp-1022, 0, "6.1e-322");
	fmt("num-10.21", 0x0.123456789abcdp-1022, 0, "1.58227474382734e-309");
	fmt("num-10.22", 0x0.0000000000009p-1022, 0, "4.4e-323");
	fmt("num-10.23", 0x1.0000000000001p+0, 0, "1.0000000000000002");
	fmt("num-10.24", 0x1.ffffffffffffep+52, 0, "9007199254740990");
	fmt("num-10.25", 0x1.0000000000001p-1022 * 3, 0,
	    "6.675221575521606e-308");
}

int
main(void)
{
	test_accept();
	test_reject();
	test_fraction();
	test_range();
	test_long();
	test_vec();
	test_strerror();
	test_format();
	test_digits();
	test_roundtrip();
	test_fast();
	CHECK_EXIT();
}
