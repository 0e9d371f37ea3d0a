/*
 * test_big.c: unit tests of cli/big.c (big integers and rationals).
 *
 * Expected values come from outside the code under test: decimal
 * strings computed with Python's integers, fractions and decimal
 * modules (the expression is given beside each), the hardware's
 * correctly rounded IEEE division, glibc's printf (which formats the
 * exact binary value of a double, rounding half to even), native 64-
 * and 128-bit integer arithmetic, or a hand derivation.  Random operands
 * come from a fixed-seed PRNG, so every run checks the same cases.
 */
#include <float.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "big.h"
#include "check.h"

static char detail[2048];
static char what[1024];

/* splitmix64 (Steele, Lea, Flood 2014): a fixed stream of 64-bit words. */
static uint64_t rng_state = 0x2545F4914F6CDD1DULL;

static uint64_t
rnd(void)
{
	uint64_t z = (rng_state += 0x9E3779B97F4A7C15ULL);

	z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
	z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
	return z ^ (z >> 31);
}

/* A status that must be BIG_OK; a failed setup is a FAIL, not a crash. */
static int
ok(const char *id, int st)
{
	if (st != BIG_OK) {
		snprintf(detail, sizeof detail, "status %d", st);
		check_report(0, id, "setup", detail);
		return 0;
	}
	return 1;
}

/* a's decimal, in a rotating set of static buffers (for messages). */
static const char *
dec(const big *a)
{
	static char bufs[4][2048];
	static int k;
	char *s, *b = bufs[k++ % 4];

	if (big_to_dec(&s, a) != BIG_OK)
		return "(no memory)";
	snprintf(b, sizeof bufs[0], "%s", s);
	free(s);
	return b;
}

/* a = the decimal literal s (or a FAIL). */
static void
setdec(const char *id, big *a, const char *s)
{
	ok(id, big_from_dec(a, s, strlen(s)));
}

static void
check_big(const char *id, const char *desc, const big *got, const char *want)
{
	const char *g = dec(got);

	snprintf(detail, sizeof detail, "got %.900s want %.900s", g, want);
	check_report(strcmp(g, want) == 0, id, desc, detail);
}

static void
check_rat(const char *id, const char *desc, const rat *got,
    const char *wnum, const char *wden)
{
	const char *n = dec(&got->num), *d = dec(&got->den);
	big p;
	int tag = 1;

	/* a d25 tag must tell the truth: den = 2^e2 5^e5 */
	big_init(&p);
	if (got->d25)
		tag = big_set_pow25(&p, got->e2, got->e5) == BIG_OK &&
		    big_cmp(&p, &got->den) == 0;
	big_free(&p);
	snprintf(detail, sizeof detail, "got %.500s/%.400s%s want "
	    "%.500s/%.400s", n, d, tag ? "" : " (a wrong d25 tag)", wnum, wden);
	check_report(tag && strcmp(n, wnum) == 0 && strcmp(d, wden) == 0, id,
	    desc, detail);
}

/* Bit-for-bit equality of doubles (so -0 is not 0). */
static int
same_bits(double a, double b)
{
	uint64_t x, y;

	memcpy(&x, &a, sizeof x);
	memcpy(&y, &b, sizeof y);
	return x == y;
}

static double
from_bits(uint64_t u)
{
	double x;

	memcpy(&x, &u, sizeof x);
	return x;
}

/* A random big of up to maxlimbs limbs, with runs of 0 and ~0 limbs so
   that carries and borrows travel, and a random sign. */
static int
rand_big(big *r, int maxlimbs)
{
	big t;
	int n = (int)(rnd() % (uint64_t)(maxlimbs + 1)), i, st = BIG_OK;

	big_init(&t);
	r->n = 0;
	r->neg = 0;
	for (i = 0; i < n && st == BIG_OK; i++) {
		uint64_t k = rnd(), v;

		v = k % 8 == 0 ? 0 : k % 8 == 1 ? 0xFFFFFFFFu : rnd() >> 32;
		if ((st = big_shl(r, r, 32)) == BIG_OK &&
		    (st = big_set_i64(&t, (int64_t)v)) == BIG_OK)
			st = big_add(r, r, &t);
	}
	if (st == BIG_OK && (rnd() & 1))
		st = big_neg(r, r);
	big_free(&t);
	return st;
}

/*
 * big_to_dec on decimals built by big_from_dec (Horner by 10^9, an
 * independent path): every length to 700 digits, so every place of the
 * 19-digit passes of dec_digits and both sides of its 64 limbs on the
 * stack; digits that are all 9s, a 1 and zeros, a 1 at both ends, and
 * pseudo-random; and the word boundaries 2^64 - 1, 2^64, 2^128 - 1,
 * 10^19 - 1, 10^19, 10^38 (Python's str(2**64 - 1) and the like).
 */
static void
test_dec_round_trip(void)
{
	static const struct {
		int shift;	/* 2^shift - sub */
		int sub;
		const char *want;
	} pw[] = {
		{ 64, 1, "18446744073709551615" },
		{ 64, 0, "18446744073709551616" },
		{ 128, 1, "340282366920938463463374607431768211455" },
		{ 63, 0, "9223372036854775808" },
	};
	big a, one;
	char in[720], id[40], *s = NULL;
	int len, kind, i, good, bad = 0;

	big_init(&a);
	big_init(&one);
	for (len = 1; len <= 700; len++)
		for (kind = 0; kind < 4; kind++) {
			for (i = 0; i < len; i++)
				in[i] = kind == 0 ? '9' : kind == 3 ?
				    (char)('0' + (i == 0 ? 1 + rnd() % 9 :
				    rnd() % 10)) : i == 0 || (kind == 2 &&
				    i == len - 1) ? '1' : '0';
			in[len] = '\0';
			snprintf(id, sizeof id, "big-1.10.%d.%d", len, kind);
			good = big_from_dec(&a, in, (size_t)len) == BIG_OK &&
			    big_to_dec(&s, &a) == BIG_OK && strcmp(s, in) == 0;
			snprintf(detail, sizeof detail, "%.300s", good ? "" :
			    s ? s : "(none)");
			/* only the failures are reported, one by one */
			if (!good && ++bad <= 10)
				check_report(0, id, "big_to_dec(big_from_dec(s)) "
				    "= s", detail);
			free(s);
			s = NULL;
		}
	snprintf(detail, sizeof detail, "%d of them differ", bad);
	check_report(bad == 0, "big-1.10", "big_to_dec(big_from_dec(s)) = s, "
	    "2800 strings", detail);
	for (i = 0; i < 4; i++) {
		snprintf(id, sizeof id, "big-1.11.%d", i + 1);
		good = big_set_i64(&one, 1) == BIG_OK &&
		    big_shl(&a, &one, (size_t)pw[i].shift) == BIG_OK &&
		    big_set_i64(&one, pw[i].sub) == BIG_OK &&
		    big_sub(&a, &a, &one) == BIG_OK &&
		    big_to_dec(&s, &a) == BIG_OK && strcmp(s, pw[i].want) == 0;
		check_report(good, id, "big_to_dec(2^k - j)", pw[i].want);
		free(s);
		s = NULL;
	}
	for (i = 0; i < 3; i++) {
		static const char *const tens[] = { "9999999999999999999",
		    "10000000000000000000",
		    "100000000000000000000000000000000000000" };

		snprintf(id, sizeof id, "big-1.12.%d", i + 1);
		good = big_from_dec(&a, tens[i], strlen(tens[i])) == BIG_OK &&
		    big_neg(&a, &a) == BIG_OK && big_to_dec(&s, &a) == BIG_OK &&
		    s[0] == '-' && strcmp(s + 1, tens[i]) == 0;
		check_report(good, id, "big_to_dec(-(10^k - j))", tens[i]);
		free(s);
		s = NULL;
	}
	big_free(&a);
	big_free(&one);
}

/* big_to_dec_buf: the same string as big_to_dec, cut short safely. */
static void
test_to_dec_buf(void)
{
	big a;
	char *s = NULL, buf[800];
	int i, good;
	size_t len, n, k;

	big_init(&a);
	for (i = 0; i < 200; i++) {
		char id[32];

		snprintf(id, sizeof id, "big-1.9.%d", i + 1);
		if (!ok(id, rand_big(&a, i < 100 ? 8 : 70)) ||
		    !ok(id, big_to_dec(&s, &a)))
			continue;
		len = strlen(s);
		good = big_to_dec_buf(buf, sizeof buf, &a) == len &&
		    (len >= sizeof buf || strcmp(buf, s) == 0);
		for (n = 0; good && n < 30 && n < sizeof buf; n++) {
			memset(buf, 'x', sizeof buf);
			k = big_to_dec_buf(buf, n, &a);
			good = k == len && (n == 0 ? buf[0] == 'x' :
			    strncmp(buf, s, n - 1) == 0 &&
			    buf[(n - 1 < len ? n - 1 : len)] == '\0');
		}
		snprintf(detail, sizeof detail, "%.200s", s);
		check_report(good, id, "big_to_dec_buf = big_to_dec, cut short "
		    "to 0..29 bytes", detail);
		free(s);
		s = NULL;
	}
	big_free(&a);
}

/*
 * big_mul onto its own operands (r = a·b with r a, r b, r a = b), in the
 * stack buffer (up to 64 limbs of product) and in fresh limbs (above):
 * the same as into a separate output, which is checked apart against
 * divisions (a·b / b = a in test_identities).
 */
static void
test_mul_alias(void)
{
	big a, b, p, s, x;
	int i, good;
	char id[32];

	big_init(&a);
	big_init(&b);
	big_init(&p);
	big_init(&s);
	big_init(&x);
	for (i = 0; i < 300; i++) {
		snprintf(id, sizeof id, "big-2.8.%d", i + 1);
		if (!ok(id, rand_big(&a, i % 3 == 0 ? 50 : 1 + i % 33)) ||
		    !ok(id, rand_big(&b, i % 3 == 0 ? 40 : 1 + i % 31)))
			continue;
		good = big_mul(&p, &a, &b) == BIG_OK &&
		    big_mul(&s, &a, &a) == BIG_OK &&
		    big_copy(&x, &a) == BIG_OK &&
		    big_mul(&x, &x, &b) == BIG_OK && big_cmp(&x, &p) == 0 &&
		    big_copy(&x, &b) == BIG_OK &&
		    big_mul(&x, &a, &x) == BIG_OK && big_cmp(&x, &p) == 0 &&
		    big_copy(&x, &a) == BIG_OK &&
		    big_mul(&x, &x, &x) == BIG_OK && big_cmp(&x, &s) == 0;
		snprintf(detail, sizeof detail, "a %.300s b %.300s", dec(&a),
		    dec(&b));
		check_report(good, id, "big_mul(a, a, b), (b, a, b) and (a, a, "
		    "a) = big_mul into another", detail);
	}
	big_free(&a);
	big_free(&b);
	big_free(&p);
	big_free(&s);
	big_free(&x);
}

/* big_divmod onto its own operands, in the stack buffers (small) and in
   fresh limbs (above 64 limbs): the same as into separate outputs. */
static void
test_divmod_alias(void)
{
	big a, b, q, r, x, y;
	int i, good;
	char id[32];

	big_init(&a);
	big_init(&b);
	big_init(&q);
	big_init(&r);
	big_init(&x);
	big_init(&y);
	for (i = 0; i < 300; i++) {
		snprintf(id, sizeof id, "big-2.9.%d", i + 1);
		if (!ok(id, rand_big(&a, i % 2 ? 8 : 90)) ||
		    !ok(id, rand_big(&b, i % 2 ? 5 : 70)))
			continue;
		if (b.n == 0 && !ok(id, big_set_i64(&b, 7)))
			continue;
		good = big_divmod(&q, &r, &a, &b) == BIG_OK &&
		    big_copy(&x, &a) == BIG_OK && big_copy(&y, &b) == BIG_OK &&
		    big_divmod(&x, &y, &x, &y) == BIG_OK &&
		    big_cmp(&x, &q) == 0 && big_cmp(&y, &r) == 0 &&
		    big_copy(&x, &a) == BIG_OK && big_copy(&y, &b) == BIG_OK &&
		    big_divmod(&y, &x, &x, &y) == BIG_OK &&
		    big_cmp(&y, &q) == 0 && big_cmp(&x, &r) == 0;
		snprintf(detail, sizeof detail, "a %.300s b %.300s", dec(&a),
		    dec(&b));
		check_report(good, id, "big_divmod(a, b, a, b) and (b, a, a, b) "
		    "= big_divmod(q, r, a, b)", detail);
	}
	big_free(&a);
	big_free(&b);
	big_free(&q);
	big_free(&r);
	big_free(&x);
	big_free(&y);
}

/* 1. Small values, decimal in and out, syntax. */
static void
test_basic(void)
{
	static const struct {
		int64_t v;
		const char *s;
	} v[] = {
		{ 0, "0" }, { 1, "1" }, { -1, "-1" }, { 999999999, "999999999" },
		{ 1000000000, "1000000000" }, { 4294967295, "4294967295" },
		{ 4294967296, "4294967296" },
		{ INT64_MAX, "9223372036854775807" },
		{ INT64_MIN, "-9223372036854775808" },
	};
	static const struct {
		const char *in, *out;
	} rt[] = {
		{ "0", "0" }, { "-0", "0" }, { "+0", "0" }, { "007", "7" },
		{ "-000123", "-123" }, { "+42", "42" },
		{ "123456789012345678901234567890", "123456789012345678901234567890" },
		{ "-1000000000000000000000000000000000000",
		    "-1000000000000000000000000000000000000" },
	};
	static const char *bad[] = {
		"", "+", "-", " 1", "1 ", "1a", "0x10", "1.0", "1e3", "--1", "+-1",
	};
	big a, b;
	char id[32], *p;
	size_t i;
	int st;

	big_init(&a);
	big_init(&b);
	for (i = 0; i < sizeof v / sizeof v[0]; i++) {
		snprintf(id, sizeof id, "big-1.1.%zu", i + 1);
		snprintf(what, sizeof what, "big_set_i64 %s", v[i].s);
		if (ok(id, big_set_i64(&a, v[i].v)))
			check_big(id, what, &a, v[i].s);
	}
	for (i = 0; i < sizeof rt / sizeof rt[0]; i++) {
		snprintf(id, sizeof id, "big-1.2.%zu", i + 1);
		snprintf(what, sizeof what, "big_from_dec \"%s\"", rt[i].in);
		if (ok(id, big_from_dec(&a, rt[i].in, strlen(rt[i].in))))
			check_big(id, what, &a, rt[i].out);
	}
	big_set_i64(&a, 77);
	for (i = 0; i < sizeof bad / sizeof bad[0]; i++) {
		snprintf(id, sizeof id, "big-1.3.%zu", i + 1);
		snprintf(what, sizeof what, "big_from_dec \"%s\" is "
		    "BIG_ESYNTAX, the target unchanged", bad[i]);
		st = big_from_dec(&a, bad[i], strlen(bad[i]));
		snprintf(detail, sizeof detail, "status %d, value %s", st,
		    dec(&a));
		check_report(st == BIG_ESYNTAX && strcmp(dec(&a), "77") == 0,
		    id, what, detail);
	}
	/* Not NUL-terminated: only len chars are read. */
	st = big_from_dec(&a, "12345", 3);
	check_report(st == BIG_OK && strcmp(dec(&a), "123") == 0, "big-1.4",
	    "big_from_dec reads only len chars", dec(&a));
	/* The digit limit: BIG_DEC_DIGITS digits pass, one more does not;
	   leading zeros do not count. */
	p = malloc(BIG_DEC_DIGITS + 10);
	if (p != NULL) {
		memset(p, '9', BIG_DEC_DIGITS + 1);
		st = big_from_dec(&a, p, BIG_DEC_DIGITS + 1);
		check_report(st == BIG_ERANGE, "big-1.5",
		    "big_from_dec of BIG_DEC_DIGITS+1 digits is BIG_ERANGE",
		    "status not BIG_ERANGE");
		p[0] = '0';
		st = big_from_dec(&a, p, BIG_DEC_DIGITS + 1);
		/* 10^BIG_DEC_DIGITS - 1 has BIG_DEC_DIGITS bits·log2(10) */
		check_report(st == BIG_OK && big_bits(&a) == 66439, "big-1.6",
		    "big_from_dec of 0 then BIG_DEC_DIGITS nines",
		    "status or bit count wrong (want 66439 = "
		    "(10**20000-1).bit_length())");
		free(p);
	}
	/* sign, bits, cmp on hand-picked values */
	big_set_i64(&a, -5);
	big_set_i64(&b, 3);
	CHECK("big-1.7.1", "sign(-5) = -1", big_sign(&a) == -1);
	CHECK("big-1.7.2", "-5 < 3", big_cmp(&a, &b) < 0 && big_cmp(&b, &a) > 0);
	CHECK("big-1.7.3", "|-5| > |3|", big_cmpabs(&a, &b) > 0);
	CHECK("big-1.7.4", "bits(-5) = 3", big_bits(&a) == 3);
	big_set_i64(&a, 0);
	CHECK("big-1.7.5", "sign(0) = 0, bits(0) = 0",
	    big_sign(&a) == 0 && big_bits(&a) == 0);
	big_neg(&b, &a);
	CHECK("big-1.7.6", "-0 is 0, not negative", b.neg == 0 && b.n == 0);
	big_free(&a);
	big_free(&b);
}

/* 2. Known values computed in Python. */
static void
test_known(void)
{
	/* 2**521 - 1 */
	static const char m521[] = "686479766013060971498190079908139321726943530014330540939446"
	    "345918554318339765605212255964066145455497729631139148085803"
	    "7121987999716643812574028291115057151";
	/* math.factorial(100) */
	static const char f100[] = "933262154439441526816992388562667004907159682643816214685929"
	    "638952175999932299156089414639761565182862536979208272237582"
	    "51185210916864000000000000000000000000";
	/* divmod(math.factorial(100), 2**521 - 1) */
	static const char q13[] = "13";
	static const char r13[] = "408384586224622638693452846820858866621330936251865114646493"
	    "892580553860906038693134818864755760907154884587273797260376"
	    "8599366920547630436537632215504257037";
	/* A = math.factorial(60)*(3**50+2), B = math.factorial(60)*(5**40+4),
	   math.gcd(A, B) */
	static const char A[] = "597361990384688251123165209777269999511398495756805321122524"
	    "9657185362736586868662981990809600000000000000";
	static const char B[] = "756789369255910982635790895700026632290931441208721599288934"
	    "57523016690425444983809797110785638400000000000000";
	static const char G[] = "832098711274139014427634118322336438075417260636124595244927"
	    "7696409600000000000000";
	/* n = int('1234567890'*6); math.isqrt(n) */
	static const char N[] = "123456789012345678901234567890123456789012345678901234567890";
	static const char SN[] = "351364182882014425311122238169";
	/* math.isqrt(math.factorial(100)) */
	static const char SF[] = "966054943799492973133000870362309068674974070396662776244736"
	    "1940629179634967623";
	big a, b, q, r, one, t;
	int i, ex = -1;

	big_init(&a);
	big_init(&b);
	big_init(&q);
	big_init(&r);
	big_init(&one);
	big_init(&t);
	big_set_i64(&one, 1);
	if (ok("big-2.1", big_shl(&a, &one, 521)) &&
	    ok("big-2.1", big_sub(&a, &a, &one)))
		check_big("big-2.1", "2^521-1 by shift and subtract", &a, m521);
	big_set_i64(&b, 1);
	for (i = 2; i <= 100; i++) {
		big_set_i64(&t, i);
		if (!ok("big-2.2", big_mul(&b, &b, &t)))
			break;
	}
	check_big("big-2.2", "100! by 99 multiplications", &b, f100);
	if (ok("big-2.3", big_divmod(&q, &r, &b, &a))) {
		check_big("big-2.3.1", "100! / (2^521-1) quotient", &q, q13);
		check_big("big-2.3.2", "100! / (2^521-1) remainder", &r, r13);
	}
	/* truncation: -100! / (2^521-1) = -13 rem -r13 */
	big_neg(&t, &b);
	if (ok("big-2.4", big_divmod(&q, &r, &t, &a))) {
		char w[sizeof r13 + 1];

		snprintf(w, sizeof w, "-%s", r13);
		check_big("big-2.4.1", "-100! / (2^521-1) quotient truncates",
		    &q, "-13");
		check_big("big-2.4.2", "-100! / (2^521-1) remainder has a's sign",
		    &r, w);
	}
	/* 100! / 2^97 exactly: 100! has 97 factors of 2 (Legendre:
	   50+25+12+6+3+1 = 97); python: math.factorial(100) >> 97 */
	if (ok("big-2.5", big_shr(&t, &b, 97)) &&
	    ok("big-2.5", big_shl(&q, &t, 97)))
		CHECK("big-2.5", "(100! >> 97) << 97 = 100! (97 factors of 2)",
		    big_cmp(&q, &b) == 0);
	if (ok("big-2.6", big_shr(&t, &b, 98)) &&
	    ok("big-2.6", big_shl(&q, &t, 98)))
		CHECK("big-2.6", "(100! >> 98) << 98 != 100!",
		    big_cmp(&q, &b) != 0);
	setdec("big-2.7", &a, A);
	setdec("big-2.7", &t, B);
	if (ok("big-2.7", big_gcd(&q, &a, &t)))
		check_big("big-2.7", "gcd(60!(3^50+2), 60!(5^40+4))", &q, G);
	big_neg(&a, &a);
	if (ok("big-2.8", big_gcd(&q, &t, &a)))
		check_big("big-2.8", "gcd(B, -A) is the same and positive", &q, G);
	setdec("big-2.9", &a, N);
	if (ok("big-2.9", big_sqrt(&q, &ex, &a))) {
		check_big("big-2.9.1", "isqrt of a 60-digit number", &q, SN);
		CHECK("big-2.9.2", "which is not a perfect square", ex == 0);
	}
	if (ok("big-2.10", big_sqrt(&q, &ex, &b))) {
		check_big("big-2.10.1", "isqrt(100!)", &q, SF);
		CHECK("big-2.10.2", "100! is not a perfect square", ex == 0);
	}
	/* (isqrt(100!))^2 is a perfect square with that root */
	if (ok("big-2.11", big_sqrt(&q, NULL, &b)) &&
	    ok("big-2.11", big_mul(&t, &q, &q)) &&
	    ok("big-2.11", big_sqrt(&r, &ex, &t))) {
		CHECK("big-2.11", "isqrt(s^2) = s, exact",
		    big_cmp(&r, &q) == 0 && ex == 1);
	}
	/* small divisors (python: n % 4294967291, n // 4294967291 for the
	   60-digit n; math.factorial(100) % 999999937) */
	setdec("big-2.17", &a, N);
	CHECK("big-2.17.1", "n mod 4294967291 (the largest 32-bit prime)",
	    big_rem_u32(&a, 4294967291u) == 1814133895u);
	CHECK("big-2.17.2", "n / 4294967291 returns the remainder",
	    big_div_u32(&a, 4294967291u) == 1814133895u);
	check_big("big-2.17.3", "n / 4294967291 in place", &a,
	    "28744523682647453927079177816752192069025082984945");
	CHECK("big-2.17.4", "100! mod 999999937",
	    big_rem_u32(&b, 999999937u) == 311613153u);
	big_set_i64(&t, -7);
	CHECK("big-2.17.5", "|-7| / 8 = 0, remainder 7, zero not negative",
	    big_div_u32(&t, 8) == 7 && t.n == 0 && t.neg == 0);
	big_set_i64(&t, 0);
	if (ok("big-2.12", big_sqrt(&q, &ex, &t)))
		CHECK("big-2.12", "isqrt(0) = 0, exact", q.n == 0 && ex == 1);
	big_set_i64(&t, 1);
	big_set_i64(&a, 0);
	if (ok("big-2.13", big_gcd(&q, &a, &a)))
		CHECK("big-2.13", "gcd(0, 0) = 0", q.n == 0);
	if (ok("big-2.14", big_gcd(&q, &a, &b)))
		CHECK("big-2.14", "gcd(0, 100!) = 100!", big_cmp(&q, &b) == 0);
	/* aliasing: a = a*a, a = a - a */
	big_set_i64(&a, 4294967296LL);
	if (ok("big-2.15", big_mul(&a, &a, &a)))
		check_big("big-2.15", "a = a*a in place (2^64)", &a,
		    "18446744073709551616");
	if (ok("big-2.16", big_sub(&a, &a, &a)))
		check_big("big-2.16", "a = a - a in place", &a, "0");
	/*
	 * Knuth's "add back" step, which random operands reach with
	 * probability about 2^-31: two cases found by simulating algorithm
	 * D's estimate in Python over limbs from {0, 1, 2, 2^31 - 1, 2^31,
	 * 2^32 - 2, 2^32 - 1}; quotient and remainder by Python's divmod.
	 */
	for (i = 0; i < 2; i++) {
		static const char *ab[2][4] = {
			{ "730750819005733825943552717307251779666190532607",
			    "79228162495817593524129366014", "9223372043297226751",
			    "79228162486594221500159492093" },
			{ "680564733762648764421708249308994732031",
			    "79228162505040965560984141823", "8589934591",
			    "79228162477370849461157232638" },
		};
		char id[32];

		snprintf(id, sizeof id, "big-2.17.%d", i + 1);
		setdec(id, &a, ab[i][0]);
		setdec(id, &b, ab[i][1]);
		if (ok(id, big_divmod(&q, &r, &a, &b))) {
			check_big(id, "a quotient with Knuth's add-back step",
			    &q, ab[i][2]);
			check_big(id, "and its remainder", &r, ab[i][3]);
		}
	}
	big_free(&a);
	big_free(&b);
	big_free(&q);
	big_free(&r);
	big_free(&one);
	big_free(&t);
}

#ifdef __SIZEOF_INT128__
__extension__ typedef __int128 i128;
__extension__ typedef unsigned __int128 u128;

/* v in decimal, independently of big.c. */
static const char *
dec128(i128 v)
{
	static char buf[64];
	char *p = buf + sizeof buf;
	u128 u = v < 0 ? -(u128)v : (u128)v;

	*--p = '\0';
	do {
		*--p = (char)('0' + (int)(u % 10));
		u /= 10;
	} while (u);
	if (v < 0)
		*--p = '-';
	return p;
}

/*
 * 3.1. Products, sums and quotients of int64 operands against the
 * compiler's 128-bit arithmetic (and C's / and %, which truncate).
 */
static void
test_vs_int128(void)
{
	big a, b, r, q;
	char id[32];
	int i;

	big_init(&a);
	big_init(&b);
	big_init(&r);
	big_init(&q);
	for (i = 0; i < 300; i++) {
		int64_t x = (int64_t)rnd(), y = (int64_t)rnd();
		i128 p, s;

		if (i % 3 == 1)
			y >>= rnd() % 63;
		if (i % 5 == 2)
			x = INT64_MIN;
		if (y == 0)
			y = 7;
		big_set_i64(&a, x);
		big_set_i64(&b, y);
		p = (i128)x * y;
		s = (i128)x + y;
		snprintf(id, sizeof id, "big-3.1.%d", i + 1);
		if (!ok(id, big_mul(&r, &a, &b)) ||
		    !ok(id, big_add(&q, &a, &b)))
			continue;
		snprintf(what, sizeof what, "%lld * %lld and + (int128)",
		    (long long)x, (long long)y);
		{
			char want[2][64], got[2][64];

			snprintf(want[0], 64, "%s", dec128(p));
			snprintf(want[1], 64, "%s", dec128(s));
			snprintf(got[0], 64, "%s", dec(&r));
			snprintf(got[1], 64, "%s", dec(&q));
			snprintf(detail, sizeof detail, "got %s, %s want %s, %s",
			    got[0], got[1], want[0], want[1]);
			check_report(!strcmp(want[0], got[0]) &&
			    !strcmp(want[1], got[1]), id, what, detail);
		}
		/* quotient of the 128-bit product by a third int64 */
		{
			int64_t z = (int64_t)rnd() >> (rnd() % 60);
			i128 qq, rr;
			char want[2][64], got[2][64];

			if (z == 0)
				z = -3;
			qq = p / z;
			rr = p % z;
			big_set_i64(&b, z);
			snprintf(id, sizeof id, "big-3.2.%d", i + 1);
			if (!ok(id, big_divmod(&q, &a, &r, &b)))
				continue;
			snprintf(what, sizeof what, "%s / %lld truncates as C's",
			    dec128(p), (long long)z);
			snprintf(want[0], 64, "%s", dec128(qq));
			snprintf(want[1], 64, "%s", dec128(rr));
			snprintf(got[0], 64, "%s", dec(&q));
			snprintf(got[1], 64, "%s", dec(&a));
			snprintf(detail, sizeof detail, "got q %s r %s want q %s r %s",
			    got[0], got[1], want[0], want[1]);
			check_report(!strcmp(want[0], got[0]) &&
			    !strcmp(want[1], got[1]), id, what, detail);
		}
	}
	big_free(&a);
	big_free(&b);
	big_free(&r);
	big_free(&q);
}
#endif

/*
 * 3.3 - 3.6. Identities on random operands of up to 40 limbs: a = q·b +
 * r with |r| < |b| and r of a's sign; (a + b) - b = a; a·b / b = a
 * exactly; the decimal round trip; shifts against multiplication and
 * division by powers of two.
 */
static void
test_identities(void)
{
	big a, b, q, r, t, u, p2;
	char id[32];
	int i, ok_all;

	big_init(&a);
	big_init(&b);
	big_init(&q);
	big_init(&r);
	big_init(&t);
	big_init(&u);
	big_init(&p2);
	for (i = 0; i < 400; i++) {
		size_t k = (size_t)(rnd() % 200);

		snprintf(id, sizeof id, "big-3.3.%d", i + 1);
		if (!ok(id, rand_big(&a, 40)) || !ok(id, rand_big(&b, 1 + i % 20)))
			continue;
		if (b.n == 0)
			big_set_i64(&b, -1);
		if (!ok(id, big_divmod(&q, &r, &a, &b)) ||
		    !ok(id, big_mul(&t, &q, &b)) || !ok(id, big_add(&t, &t, &r)))
			continue;
		snprintf(what, sizeof what, "a = q*b + r, |r| < |b|, sign(r) "
		    "in {0, sign(a)} (%zu/%zu limbs)", a.n, b.n);
		snprintf(detail, sizeof detail, "a %.300s b %.300s q %.100s r %.100s",
		    dec(&a), dec(&b), dec(&q), dec(&r));
		check_report(big_cmp(&t, &a) == 0 && big_cmpabs(&r, &b) < 0 &&
		    (r.n == 0 || r.neg == a.neg), id, what, detail);

		snprintf(id, sizeof id, "big-3.4.%d", i + 1);
		ok_all = ok(id, big_add(&t, &a, &b)) && ok(id, big_sub(&t, &t, &b)) &&
		    ok(id, big_sub(&u, &a, &b)) && ok(id, big_add(&u, &u, &b));
		snprintf(detail, sizeof detail, "a %.300s b %.300s", dec(&a),
		    dec(&b));
		check_report(ok_all && big_cmp(&t, &a) == 0 &&
		    big_cmp(&u, &a) == 0, id, "(a+b)-b = a and (a-b)+b = a",
		    detail);

		snprintf(id, sizeof id, "big-3.5.%d", i + 1);
		ok_all = ok(id, big_mul(&t, &a, &b)) &&
		    ok(id, big_divmod(&q, &r, &t, &b));
		check_report(ok_all && big_cmp(&q, &a) == 0 && r.n == 0, id,
		    "a*b / b = a, remainder 0", detail);

		snprintf(id, sizeof id, "big-3.6.%d", i + 1);
		{
			char *s = NULL;

			ok_all = ok(id, big_to_dec(&s, &a)) &&
			    ok(id, big_from_dec(&t, s, strlen(s)));
			free(s);
		}
		check_report(ok_all && big_cmp(&t, &a) == 0, id,
		    "big_from_dec(big_to_dec(a)) = a", detail);

		snprintf(id, sizeof id, "big-3.7.%d", i + 1);
		snprintf(what, sizeof what, "a << %zu = a*2^%zu; a >> %zu = "
		    "a / 2^%zu truncated", k, k, k, k);
		ok_all = ok(id, big_set_i64(&p2, 1)) &&
		    ok(id, big_shl(&p2, &p2, k)) && ok(id, big_shl(&t, &a, k)) &&
		    ok(id, big_mul(&u, &a, &p2));
		if (ok_all && big_cmp(&t, &u) == 0) {
			ok_all = ok(id, big_shr(&t, &a, k)) &&
			    ok(id, big_divmod(&u, NULL, &a, &p2));
			check_report(ok_all && big_cmp(&t, &u) == 0, id, what,
			    detail);
		} else
			check_report(0, id, what, detail);
	}
	big_free(&a);
	big_free(&b);
	big_free(&q);
	big_free(&r);
	big_free(&t);
	big_free(&u);
	big_free(&p2);
}

/*
 * 4. gcd on random operands with a planted common factor c: g = gcd(a·c,
 * b·c) divides both, gcd(a·c/g, b·c/g) = 1, and c divides g.
 */
static void
test_gcd(void)
{
	big a, b, c, g, t, u, r;
	char id[32];
	int i, good;

	big_init(&a);
	big_init(&b);
	big_init(&c);
	big_init(&g);
	big_init(&t);
	big_init(&u);
	big_init(&r);
	for (i = 0; i < 300; i++) {
		snprintf(id, sizeof id, "big-4.%d", i + 1);
		if (!ok(id, rand_big(&a, 12)) || !ok(id, rand_big(&b, 12)) ||
		    !ok(id, rand_big(&c, 6)))
			continue;
		if (c.n == 0)
			big_set_i64(&c, 12);
		if (a.n == 0)
			big_set_i64(&a, -1);
		if (!ok(id, big_mul(&a, &a, &c)) || !ok(id, big_mul(&b, &b, &c)) ||
		    !ok(id, big_gcd(&g, &a, &b)))
			continue;
		good = g.neg == 0 && g.n > 0;
		if (good && ok(id, big_divmod(&t, &r, &a, &g)))
			good = r.n == 0;
		if (good && ok(id, big_divmod(&u, &r, &b, &g)))
			good = r.n == 0;
		if (good && ok(id, big_gcd(&r, &t, &u)))
			good = r.n == 1 && r.d[0] == 1;
		if (good && ok(id, big_divmod(NULL, &r, &g, &c)))
			good = r.n == 0;
		snprintf(detail, sizeof detail, "a %.300s b %.300s g %.300s",
		    dec(&a), dec(&b), dec(&g));
		check_report(good, id, "g = gcd(a, b) > 0 divides both, "
		    "gcd(a/g, b/g) = 1, the planted factor divides g", detail);
	}
	big_free(&a);
	big_free(&b);
	big_free(&c);
	big_free(&g);
	big_free(&t);
	big_free(&u);
	big_free(&r);
}

/* Trailing zero bits of a != 0, from the limbs. */
static size_t
tz(const big *a)
{
	size_t i = 0, z = 0;
	uint32_t v;

	while (a->d[i] == 0)
		i++;
	for (v = a->d[i]; !(v & 1); v >>= 1)
		z++;
	return i * 32 + z;
}

/*
 * The oracle: gcd(|a|, |b|) by the plain binary algorithm (Stein) on
 * the public operations alone, one bit at a time: slow, obviously
 * right, and independent of big_gcd.
 */
static int
slow_gcd(big *r, const big *a, const big *b)
{
	big x, y, t;
	size_t k;
	int st;

	big_init(&x);
	big_init(&y);
	if ((st = big_copy(&x, a)) || (st = big_copy(&y, b)))
		goto out;
	x.neg = y.neg = 0;
	if (x.n == 0 || y.n == 0) {
		st = big_copy(r, x.n == 0 ? &y : &x);
		goto out;
	}
	k = tz(&x) < tz(&y) ? tz(&x) : tz(&y);
	if ((st = big_shr(&x, &x, tz(&x))))
		goto out;
	while (y.n > 0) {
		if ((st = big_shr(&y, &y, tz(&y))))
			goto out;
		if (big_cmp(&x, &y) > 0) {
			t = x;
			x = y;
			y = t;
		}
		if ((st = big_sub(&y, &y, &x)))
			goto out;
	}
	st = big_shl(r, &x, k);
out:
	big_free(&x);
	big_free(&y);
	return st;
}

/* x = 2^k */
static int
pow2(big *x, size_t k)
{
	return big_set_i64(x, 1) || big_shl(x, x, k);
}

/*
 * 4b. big_gcd against slow_gcd, each order and sign: random operands of
 * 0 to 20 limbs; planted common factors of up to 12 limbs; equal
 * operands; 1; powers of two (alone and as factors); consecutive
 * Fibonacci numbers (every quotient 1: the longest Euclid); a and
 * a·q + 1 and a + 1 (large or tiny quotients, equal leading words); and
 * operands of 1 to 4 limbs (the register paths).
 */
static void
test_gcd_oracle(void)
{
	big a, b, c, g, h, f0, f1;
	char id[32];
	int i, kind, good, nfail = 0, ncase = 0;

	big_init(&a);
	big_init(&b);
	big_init(&c);
	big_init(&g);
	big_init(&h);
	big_init(&f0);
	big_init(&f1);
	for (i = 0; i < 3000; i++) {
		int st = 0;

		kind = i % 10;
		snprintf(id, sizeof id, "big-4b.%d", kind + 1);
		switch (kind) {
		case 0:	/* random, any sizes */
			st = rand_big(&a, 20) || rand_big(&b, 20);
			break;
		case 1:	/* a planted large factor */
			st = rand_big(&a, 8) || rand_big(&b, 8) ||
			    rand_big(&c, 12) || big_mul(&a, &a, &c) ||
			    big_mul(&b, &b, &c);
			break;
		case 2:	/* equal, or equal up to the sign */
			st = rand_big(&a, 16) || big_copy(&b, &a) ||
			    (i & 16 ? big_neg(&b, &b) : 0);
			break;
		case 3:	/* 1 and something */
			st = rand_big(&a, 16) || big_set_i64(&b, i & 16 ? -1 : 1);
			break;
		case 4:	/* powers of two, and times them */
			st = pow2(&a, (size_t)(rnd() % 700)) ||
			    pow2(&b, (size_t)(rnd() % 700)) ||
			    (i & 16 ? rand_big(&c, 6) || big_mul(&b, &b, &c) : 0);
			break;
		case 5:	/* consecutive Fibonacci numbers, F(n), F(n+1) */
			st = big_set_i64(&f0, 0) || big_set_i64(&f1, 1);
			for (int j = (int)(rnd() % 900); !st && j > 0; j--)
				st = big_add(&g, &f0, &f1) ||
				    big_copy(&f0, &f1) || big_copy(&f1, &g);
			st = st || big_copy(&a, &f0) || big_copy(&b, &f1) ||
			    (i & 16 ? rand_big(&c, 4) || big_mul(&a, &a, &c) ||
			    big_mul(&b, &b, &c) : 0);
			break;
		case 6:	/* a and a·q + 1, q of 1 to 3 limbs */
			st = rand_big(&a, 14) || rand_big(&c, 3) ||
			    big_mul(&b, &a, &c) || big_set_i64(&g, 1) ||
			    big_add(&b, &b, &g);
			break;
		case 7:	/* a and a + 1, a + 2^k: equal leading words */
			st = rand_big(&a, 14) || pow2(&g, (size_t)(rnd() % 64)) ||
			    big_add(&b, &a, &g);
			break;
		case 8:	/* small: the register paths */
			st = rand_big(&a, 4) || rand_big(&b, 4);
			break;
		default: /* one large, one small, and a shared factor */
			st = rand_big(&a, 18) || rand_big(&b, 3) ||
			    rand_big(&c, 2) || big_mul(&a, &a, &c) ||
			    big_mul(&b, &b, &c);
			break;
		}
		if (!ok(id, st ? BIG_ENOMEM : BIG_OK) ||
		    !ok(id, slow_gcd(&h, &a, &b)))
			continue;
		ncase++;
		good = 1;
		/* both orders, and b aliased as the result */
		if (ok(id, big_gcd(&g, &a, &b)))
			good &= big_cmp(&g, &h) == 0;
		if (ok(id, big_gcd(&g, &b, &a)))
			good &= big_cmp(&g, &h) == 0;
		if (ok(id, big_copy(&c, &b)) && ok(id, big_gcd(&c, &a, &c)))
			good &= big_cmp(&c, &h) == 0;
		if (!good && nfail++ < 5) {
			snprintf(detail, sizeof detail, "a %.400s b %.400s "
			    "want %.300s got %.300s", dec(&a), dec(&b), dec(&h),
			    dec(&g));
			check_report(0, id, "big_gcd = the binary gcd", detail);
		}
	}
	snprintf(detail, sizeof detail, "%d of %d cases differ", nfail, ncase);
	check_report(nfail == 0 && ncase == 3000, "big-4b",
	    "big_gcd equals an independent binary gcd on 3000 operand pairs "
	    "of ten kinds", detail);
	big_free(&a);
	big_free(&b);
	big_free(&c);
	big_free(&g);
	big_free(&h);
	big_free(&f0);
	big_free(&f1);
}

/*
 * 5. isqrt on random n >= 0, and on s^2, s^2 - 1 and s^2 + 1 of random s:
 * r^2 <= n < (r+1)^2, and the perfect-square flag exactly when r^2 = n.
 */
static void
test_sqrt(void)
{
	big n, s, r, t, one;
	char id[32];
	int i, ex, good;

	big_init(&n);
	big_init(&s);
	big_init(&r);
	big_init(&t);
	big_init(&one);
	big_set_i64(&one, 1);
	for (i = 0; i < 400; i++) {
		snprintf(id, sizeof id, "big-5.%d", i + 1);
		if (i % 4 == 0) {
			if (!ok(id, rand_big(&n, 30)))
				continue;
			n.neg = 0;
		} else {
			if (!ok(id, rand_big(&s, 15)) || !ok(id, big_mul(&n, &s, &s)))
				continue;
			if (i % 4 == 2 && n.n > 0 && !ok(id, big_sub(&n, &n, &one)))
				continue;
			if (i % 4 == 3 && !ok(id, big_add(&n, &n, &one)))
				continue;
		}
		if (!ok(id, big_sqrt(&r, &ex, &n)) || !ok(id, big_mul(&t, &r, &r)))
			continue;
		good = big_cmp(&t, &n) <= 0 && ex == (big_cmp(&t, &n) == 0);
		if (good && ok(id, big_add(&t, &r, &one)) &&
		    ok(id, big_mul(&t, &t, &t)))
			good = big_cmp(&n, &t) < 0;
		if (i % 4 == 1)
			good = good && ex == 1 && big_cmpabs(&r, &s) == 0;
		snprintf(detail, sizeof detail, "n %.400s r %.300s exact %d",
		    dec(&n), dec(&r), ex);
		check_report(good, id, i % 4 == 1 ? "isqrt(s^2) = |s|, exact" :
		    "isqrt(n)^2 <= n < (isqrt(n)+1)^2, exact iff equal", detail);
	}
	big_free(&n);
	big_free(&s);
	big_free(&r);
	big_free(&t);
	big_free(&one);
}

/*
 * 6. Integers and doubles.  Ties by hand: 2^53+1 lies halfway between
 * 2^53 and 2^53+2 and goes to the even 2^53; 2^53+3 between 2^53+2 and
 * 2^53+4 goes to 2^53+4.  2^1024 - 2^970 is halfway between DBL_MAX =
 * 2^1024 - 2^971 and 2^1024: to even, 2^1024, so out of range.
 */
static void
test_big_double(void)
{
	big a, t;
	double x;
	int st, i;
	char id[32];

	big_init(&a);
	big_init(&t);
	big_set_i64(&a, (1LL << 53) + 1);
	st = big_to_double(&x, &a);
	check_ulp("big-6.1", "2^53+1 -> 2^53 (tie to even)", x, 0x1p53, 0);
	big_set_i64(&a, (1LL << 53) + 3);
	st = big_to_double(&x, &a);
	check_ulp("big-6.2", "2^53+3 -> 2^53+4 (tie to even)", x,
	    0x1p53 + 4, 0);
	big_set_i64(&a, (1LL << 54) + 3);
	st = big_to_double(&x, &a);
	check_ulp("big-6.3", "2^54+3 -> 2^54+4 (above the tie)", x,
	    0x1p54 + 4, 0);
	big_set_i64(&a, -(1LL << 53) - 1);
	st = big_to_double(&x, &a);
	check_ulp("big-6.4", "-(2^53+1) -> -2^53", x, -0x1p53, 0);
	big_set_i64(&a, INT64_MAX);
	st = big_to_double(&x, &a);
	check_ulp("big-6.5", "2^63-1 -> 2^63", x, 0x1p63, 0);
	/* 2^1024 - 2^970 -> overflow; minus one -> DBL_MAX */
	big_set_i64(&a, 1);
	big_set_i64(&t, 1);
	big_shl(&a, &a, 1024);
	big_shl(&t, &t, 970);
	big_sub(&a, &a, &t);
	st = big_to_double(&x, &a);
	check_report(st == BIG_ERANGE && x == HUGE_VAL, "big-6.6",
	    "2^1024 - 2^970 is BIG_ERANGE, +inf", "not ERANGE/inf");
	big_set_i64(&t, 1);
	big_sub(&a, &a, &t);
	st = big_to_double(&x, &a);
	check_report(st == BIG_OK && x == DBL_MAX, "big-6.7",
	    "2^1024 - 2^970 - 1 is DBL_MAX", "not DBL_MAX");
	big_neg(&a, &a);
	big_shl(&a, &a, 5000);
	st = big_to_double(&x, &a);
	check_report(st == BIG_ERANGE && x == -HUGE_VAL, "big-6.8",
	    "-2^6024-ish is BIG_ERANGE, -inf", "not ERANGE/-inf");
	/* exact from double: python int(1e300) */
	st = big_from_double(&a, 1e300);
	check_big("big-6.9", "big_from_double(1e300) exactly", &a,
	    "100000000000000005250476025520442024870446858110815915491585"
	    "411551180245798890819578637137508044786404370444383288387817"
	    "694252323536043057564479218478670698284838720092657580373783"
	    "023379478809005936895323497079994508111903896764088007465274"
	    "278014249457925878882005684283811566947219638686545940054016"
	    "0");
	st = big_from_double(&a, -0.0);
	check_report(st == BIG_OK && a.n == 0 && a.neg == 0, "big-6.10",
	    "big_from_double(-0) is 0", "not 0");
	big_set_i64(&a, 5);
	st = big_from_double(&a, 0.5);
	check_report(st == BIG_EDOM && strcmp(dec(&a), "5") == 0, "big-6.11",
	    "big_from_double(0.5) is BIG_EDOM, r unchanged", dec(&a));
	st = big_from_double(&a, NAN);
	CHECK("big-6.12", "big_from_double(NaN) is BIG_EDOM", st == BIG_EDOM);
	st = big_from_double(&a, -INFINITY);
	CHECK("big-6.13", "big_from_double(-inf) is BIG_EDOM", st == BIG_EDOM);
	st = big_from_double(&a, -DBL_MAX);
	check_big("big-6.14", "big_from_double(-DBL_MAX) = -(2^1024-2^971)",
	    &a,
	    "-17976931348623157081452742373170435679807056752584499659891"
	    "747680315726078002853876058955863276687817154045895351438246"
	    "423432132688946418276846754670353751698604991057655128207624"
	    "549009038932894407586850845513394230458323690322294816580855"
	    "933212334827479782620414472316873817718091929988125040402618"
	    "4124858368");
	/* round trip of random integral doubles of every size */
	for (i = 0; i < 300; i++) {
		double y = ldexp((double)(rnd() >> 11), (int)(rnd() % 970));

		if (i % 2)
			y = -y;
		snprintf(id, sizeof id, "big-6.15.%d", i + 1);
		if (ok(id, big_from_double(&a, y))) {
			st = big_to_double(&x, &a);
			snprintf(what, sizeof what, "big_to_double(big_from_double"
			    "(%a))", y);
			check_ulp(id, what, x, y, 0);
		}
	}
	/* int64 -> big -> double agrees with the correctly rounded
	   conversion (double)v of the hardware */
	for (i = 0; i < 300; i++) {
		int64_t v = (int64_t)rnd() >> (rnd() % 64);

		snprintf(id, sizeof id, "big-6.16.%d", i + 1);
		big_set_i64(&a, v);
		st = big_to_double(&x, &a);
		snprintf(what, sizeof what, "big_to_double(%lld) = (double)",
		    (long long)v);
		check_ulp(id, what, x, (double)v, 0);
	}
	(void)st;
	big_free(&a);
	big_free(&t);
}

/* 7. Rationals from decimal text: Python's fractions.Fraction(s). */
static void
test_rat_dec(void)
{
	static const struct {
		const char *in, *num, *den;
	} v[] = {
		{ "0.1", "1", "10" },
		{ "-1.5e-3", "-3", "2000" },
		{ "1e-323", "1", NULL },	/* den: 10**323, built below */
		{ "0", "0", "1" },
		{ "-0", "0", "1" },
		{ "-0.000e5", "0", "1" },
		{ "0e999999999", "0", "1" },
		{ ".5", "1", "2" },
		{ "5.", "5", "1" },
		{ "+2e-3", "1", "500" },
		{ "2E+3", "2000", "1" },
		{ "00012.3400e2", "1234", "1" },
		{ "12.34e-1", "617", "500" },
		{ "1/3", "1", "3" },
		{ "2/-4", "-1", "2" },
		{ "-0.5/0.25", "-2", "1" },
		{ "0.125", "1", "8" },
		{ "3.90625e-3", "1", "256" },
		{ "1.6e-3", "1", "625" },
		{ "123456789012345678901234567890", "123456789012345678901234567890", "1" },
		/* Fraction('7.000000000000000000000000000000000001') */
		/* five to the 13th and more over powers of ten */
		{ "0.0001220703125", "1", "8192" },
		{ "1220703125e-20", "1", "81920000000" },
		{ "-6103515625e-14", "-1", "16384" },
		{ "7.000000000000000000000000000000000001",
		    "7000000000000000000000000000000000001",
		    "1000000000000000000000000000000000000" },
		/* up to 19 digits over 10^k, read in a word (dec_small);
		   Python's Fraction(s) */
		{ "9999999999999999999", "9999999999999999999", "1" },
		{ "-0.9999999999999999999", "-9999999999999999999",
		    "10000000000000000000" },
		{ "-1234567890123456.768", "-154320986265432096", "125" },
		{ "1.220703125e-7", "1", "8192000" },
		{ "0.0000000000000000000000000000000000000390625", "1",
		    "25600000000000000000000000000000000000" },
		{ "8.589934592e-10", "16384", "19073486328125" },
		{ "99999999999999999.99e-3", "9999999999999999999", "100000" },
	};
	static const char *syntax[] = {
		"", ".", "+", "-", "e5", "1e", "1e+", "1.2.3", " 1", "1 ", "inf",
		"nan", "0x10", "1/", "/2", "1/2/3", "--1", "1,5", "1e5.5",
	};
	rat r;
	char id[32], tens[400];
	size_t i;
	int st;

	if (!ok("rat-1", rat_init(&r)))
		return;
	tens[0] = '1';
	memset(tens + 1, '0', 323);
	tens[324] = '\0';
	for (i = 0; i < sizeof v / sizeof v[0]; i++) {
		snprintf(id, sizeof id, "rat-1.1.%zu", i + 1);
		snprintf(what, sizeof what, "rat_from_dec \"%s\"", v[i].in);
		if (ok(id, rat_from_dec(&r, v[i].in, strlen(v[i].in))))
			check_rat(id, what, &r, v[i].num,
			    v[i].den ? v[i].den : tens);
	}
	rat_set_i64(&r, 5, 7);
	for (i = 0; i < sizeof syntax / sizeof syntax[0]; i++) {
		snprintf(id, sizeof id, "rat-1.2.%zu", i + 1);
		snprintf(what, sizeof what, "rat_from_dec \"%s\" is BIG_ESYNTAX, "
		    "the target unchanged", syntax[i]);
		st = rat_from_dec(&r, syntax[i], strlen(syntax[i]));
		snprintf(detail, sizeof detail, "status %d", st);
		check_report(st == BIG_ESYNTAX && !strcmp(dec(&r.num), "5") &&
		    !strcmp(dec(&r.den), "7"), id, what, detail);
	}
	{
		static const struct {
			const char *in;
			int st;
		} lim[] = {
			{ "1e999999999", BIG_ERANGE },
			{ "1e-999999999999999999999999", BIG_ERANGE },
			{ "1e20001", BIG_ERANGE },
			{ "1e-20001", BIG_ERANGE },
			{ "1e20000", BIG_OK },
			{ "1e-20000", BIG_OK },
			{ "0.1e20001", BIG_OK },	/* 10^20000 */
			{ "1000e-20003", BIG_OK },	/* 10^-20000 */
			{ "1/0", BIG_EZERODIV },
			{ "0/0.000", BIG_EZERODIV },
		};

		for (i = 0; i < sizeof lim / sizeof lim[0]; i++) {
			snprintf(id, sizeof id, "rat-1.3.%zu", i + 1);
			snprintf(what, sizeof what, "rat_from_dec \"%s\" is %s",
			    lim[i].in, lim[i].st == BIG_OK ? "BIG_OK" :
			    lim[i].st == BIG_ERANGE ? "BIG_ERANGE" :
			    "BIG_EZERODIV");
			st = rat_from_dec(&r, lim[i].in, strlen(lim[i].in));
			snprintf(detail, sizeof detail, "status %d", st);
			check_report(st == lim[i].st, id, what, detail);
		}
	}
	/* not NUL-terminated: only len chars are read */
	st = rat_from_dec(&r, "0.1259", 5);
	check_report(st == BIG_OK && !strcmp(dec(&r.num), "1") &&
	    !strcmp(dec(&r.den), "8"), "rat-1.5", "rat_from_dec reads only len "
	    "chars (\"0.125\" of \"0.1259\")", dec(&r.den));
	/* the limit on significant digits: BIG_DEC_DIGITS pass, one more
	   does not; zeros around them do not count */
	{
		char *p = malloc(BIG_DEC_DIGITS + 40);

		if (p != NULL) {
			strcpy(p, "000");
			memset(p + 3, '7', BIG_DEC_DIGITS);
			strcpy(p + 3 + BIG_DEC_DIGITS, ".000");
			st = rat_from_dec(&r, p, strlen(p));
			check_report(st == BIG_OK, "rat-1.4.1", "000 then "
			    "BIG_DEC_DIGITS sevens then .000 is accepted", "not OK");
			memset(p + 3, '7', BIG_DEC_DIGITS + 1);
			p[3 + BIG_DEC_DIGITS + 1] = '\0';
			st = rat_from_dec(&r, p, strlen(p));
			check_report(st == BIG_ERANGE, "rat-1.4.2",
			    "BIG_DEC_DIGITS+1 significant digits is BIG_ERANGE",
			    "not ERANGE");
			free(p);
		}
	}
	rat_free(&r);
}

/*
 * 8. Rationals from doubles: Python's fractions.Fraction(x), and the
 * round trip rat_to_double(rat_from_double(x)) == x bit for bit on random
 * doubles of every exponent, a third of them subnormal.
 */
static void
test_rat_double(void)
{
	rat r;
	double x, y;
	char id[32];
	int i, st;

	if (!ok("rat-2", rat_init(&r)))
		return;
	if (ok("rat-2.1", rat_from_double(&r, 0.1)))
		check_rat("rat-2.1", "rat_from_double(0.1) = Fraction(0.1)", &r,
		    "3602879701896397", "36028797018963968");
	if (ok("rat-2.2", rat_from_double(&r, -0.0)))
		check_rat("rat-2.2", "rat_from_double(-0.0) = 0/1", &r, "0", "1");
	if (ok("rat-2.3", rat_from_double(&r, 5e-324)))
		/* Fraction(5e-324) = 1/2**1074 */
		check_rat("rat-2.3", "rat_from_double(2^-1074) = 1/2^1074", &r,
		    "1",
		    "202402253307310618352495346718917307049556649764142118356901"
		    "358027430339567995346891960383701437124495187077864316811911"
		    "389808737385793476867013399940738509921517424276566361364466"
		    "907742093216341239767678472745068562007483424692698618103355"
		    "649159556340810056512358769552333414615230502532186327508646"
		    "006263307707741093494784");
	if (ok("rat-2.4", rat_from_double(&r, -0x1.8p-1070)))
		/* -1.5·2^-1070 = -3/2^1071: Fraction(-0x1.8p-1070).numerator */
		CHECK("rat-2.4", "rat_from_double(-0x1.8p-1070) = -3/2^1071",
		    !strcmp(dec(&r.num), "-3") && big_bits(&r.den) == 1072 &&
		    r.den.d[0] == 0);
	if (ok("rat-2.5", rat_from_double(&r, 6.0)))
		check_rat("rat-2.5", "rat_from_double(6) = 6/1", &r, "6", "1");
	rat_set_i64(&r, 2, 3);
	st = rat_from_double(&r, NAN);
	CHECK("rat-2.6", "rat_from_double(NaN) is BIG_EDOM, r unchanged",
	    st == BIG_EDOM && !strcmp(dec(&r.num), "2"));
	st = rat_from_double(&r, INFINITY);
	CHECK("rat-2.7", "rat_from_double(inf) is BIG_EDOM", st == BIG_EDOM);
	for (i = 0; i < 1200; i++) {
		uint64_t u = rnd();

		if (i % 3 == 0)
			u &= 0x800FFFFFFFFFFFFFULL;	/* subnormal (or 0) */
		else if (i % 3 == 1)
			u = (u & 0x800FFFFFFFFFFFFFULL) |
			    (uint64_t)(rnd() % 0x7FF) << 52;
		x = from_bits(u);
		if (!isfinite(x))
			x = DBL_MAX;
		snprintf(id, sizeof id, "rat-2.8.%d", i + 1);
		if (!ok(id, rat_from_double(&r, x)))
			continue;
		st = rat_to_double(&y, &r);
		snprintf(what, sizeof what, "rat_to_double(rat_from_double(%a))"
		    " bit for bit", x);
		snprintf(detail, sizeof detail, "status %d, got %a", st, y);
		check_report(st == BIG_OK && (same_bits(x, y) ||
		    (x == 0 && y == 0)), id, what, detail);
	}
	rat_free(&r);
}

/* *x of p/q, for the hand-built cases. */
static int
ratio_double(double *x, const big *p, const big *q)
{
	rat r;
	int st;

	if ((st = rat_init(&r)) == BIG_OK &&
	    (st = rat_set_big(&r, p, q)) == BIG_OK)
		st = rat_to_double(x, &r);
	rat_free(&r);
	return st;
}

/*
 * 9. rat_to_double rounds once, from the exact value.  Hand-built cases
 * at the ties and the edges of the range (p/q with p, q powers of two
 * plus or minus one), then a/b of random doubles against the hardware's
 * division, which IEEE 754 makes correctly rounded (subnormal and
 * overflowing quotients included).
 */
static void
test_rat_round(void)
{
	static const struct {
		const char *id, *what;
		int pa, pb, psign;	/* p = 2^pa + psign·2^pb (pb < 0: no term) */
		int qa;			/* q = 2^qa */
		double want;
		int st;
	} v[] = {
		{ "rat-3.1", "(2^53+1)/1 -> 2^53", 53, 0, 1, 0, 0x1p53, BIG_OK },
		{ "rat-3.2", "(2^53+3)/1 -> 2^53+4 (tie to even, up)",
		    53, -2, 1, 0, 0x1p53 + 4, BIG_OK },	/* special: +3 */
		{ "rat-3.3", "2^-1075 -> 0 (tie between 0 and 2^-1074, to even)",
		    0, -1, 1, 1075, 0, BIG_OK },
		{ "rat-3.4", "3/2^1076 = 1.5·2^-1075 -> 2^-1074",
		    1, 0, 1, 1076, 0x1p-1074, BIG_OK },
		{ "rat-3.5", "3/2^1075 = 1.5·2^-1074 -> 2^-1073 (tie, to even)",
		    1, 0, 1, 1075, 0x1p-1073, BIG_OK },
		{ "rat-3.6", "5/2^1076 = 1.25·2^-1074 -> 2^-1074",
		    2, 0, 1, 1076, 0x1p-1074, BIG_OK },
		{ "rat-3.7", "2^-1076 -> 0", 0, -1, 1, 1076, 0, BIG_OK },
		{ "rat-3.8", "(2^1022 - 1)/2^2044 = 2^-1022 - 2^-2044 -> 2^-1022",
		    1022, 0, -1, 2044, 0x1p-1022, BIG_OK },
		{ "rat-3.9", "(2^53 - 1)/2^1075 = 2^-1074·(2^52 - 1/2) "
		    "-> tie, to even 2^-1022",
		    53, 0, -1, 1075, 0x1p-1022, BIG_OK },
		{ "rat-3.10", "(2^54 - 1)/2^1 -> 2^53 (2^53 - 1/2, tie)",
		    54, 0, -1, 1, 0x1p53, BIG_OK },
		{ "rat-3.11", "(2^1024 - 2^970)/1 -> overflow (tie to even 2^1024)",
		    1024, 970, -1, 0, HUGE_VAL, BIG_ERANGE },
		{ "rat-3.12", "(2^1025 - 2^972)/2 = DBL_MAX exactly",
		    1025, 972, -1, 1, DBL_MAX, BIG_OK },
		{ "rat-3.13", "2^2000/2^975 = 2^1025 -> overflow", 2000, -1, 1,
		    975, HUGE_VAL, BIG_ERANGE },
		{ "rat-3.14", "1/2^5000 -> 0", 0, -1, 1, 5000, 0, BIG_OK },
		{ "rat-3.15", "2^5000/1 -> overflow", 5000, -1, 1, 0, HUGE_VAL,
		    BIG_ERANGE },
	};
	big p, q, t;
	rat a, b, c;
	double x, xa, y, z;
	char id[32];
	size_t i;
	int j, st, ok_all;

	big_init(&p);
	big_init(&q);
	big_init(&t);
	for (i = 0; i < sizeof v / sizeof v[0]; i++) {
		big_set_i64(&p, 1);
		big_shl(&p, &p, (size_t)v[i].pa);
		if (v[i].pb >= 0) {
			big_set_i64(&t, v[i].psign);
			big_shl(&t, &t, (size_t)v[i].pb);
			big_add(&p, &p, &t);
		} else if (v[i].pb == -2) {
			big_set_i64(&t, 3);
			big_add(&p, &p, &t);
		}
		big_set_i64(&q, 1);
		big_shl(&q, &q, (size_t)v[i].qa);
		st = ratio_double(&x, &p, &q);
		snprintf(detail, sizeof detail, "status %d (want %d), got %a "
		    "want %a", st, v[i].st, x, v[i].want);
		check_report(st == v[i].st && same_bits(x, v[i].want), v[i].id,
		    v[i].what, detail);
		/* and the negation */
		big_neg(&p, &p);
		st = ratio_double(&x, &p, &q);
		snprintf(id, sizeof id, "%s.neg", v[i].id);
		snprintf(detail, sizeof detail, "status %d, got %a want %a", st,
		    x, -v[i].want);
		check_report(st == v[i].st && same_bits(x, -v[i].want), id,
		    "the same negated (-0 for a zero)", detail);
	}
	/* 1/3 and 1/10 as the hardware divides 1.0 */
	big_set_i64(&p, 1);
	big_set_i64(&q, 3);
	st = ratio_double(&x, &p, &q);
	check_ulp("rat-3.16", "1/3 = 1.0/3.0", x, 1.0 / 3.0, 0);
	big_set_i64(&q, 10);
	st = ratio_double(&x, &p, &q);
	check_ulp("rat-3.17", "1/10 = 0.1", x, 0.1, 0);
	/* (2^1024 - 2^970 - 1)/1, just below the overflow tie */
	big_set_i64(&p, 1);
	big_shl(&p, &p, 1024);
	big_set_i64(&t, 1);
	big_shl(&t, &t, 970);
	big_sub(&p, &p, &t);
	big_set_i64(&t, 1);
	big_sub(&p, &p, &t);
	big_set_i64(&q, 1);
	st = ratio_double(&x, &p, &q);
	check_report(st == BIG_OK && x == DBL_MAX, "rat-3.18",
	    "(2^1024 - 2^970 - 1)/1 -> DBL_MAX (just below the tie)",
	    "not DBL_MAX");
	/* the same value times 2^2000 over 2^2000: the quotient path */
	big_shl(&p, &p, 2000);
	big_shl(&q, &q, 2000);
	big_add(&q, &q, &q);
	big_add(&p, &p, &p);
	st = ratio_double(&x, &p, &q);
	check_report(st == BIG_OK && x == DBL_MAX, "rat-3.19",
	    "(2^1024 - 2^970 - 1)·2^2001 / 2^2001 -> DBL_MAX", "not DBL_MAX");
	big_free(&p);
	big_free(&q);
	big_free(&t);

	st = rat_init(&a);
	ok_all = ok("rat-4", st);
	st = rat_init(&b);
	ok_all = ok("rat-4", st) && ok_all;
	st = rat_init(&c);
	ok_all = ok("rat-4", st) && ok_all;
	if (!ok_all) {
		rat_free(&a);
		rat_free(&b);
		rat_free(&c);
		return;
	}
	for (j = 0; j < 1500; j++) {
		uint64_t ua = rnd(), ub = rnd();
		int ea, eb;

		/* exponent fields: anywhere, or placed so that the quotient
		   lands near or in the subnormal range, or near overflow */
		switch (j % 4) {
		case 0:
			ea = (int)(rnd() % 2047);
			eb = (int)(rnd() % 2047);
			break;
		case 1:
			ea = (int)(rnd() % 60);
			eb = 1023 + (int)(rnd() % 40);
			break;
		case 2:
			ea = 1023 - 1022 + (int)(rnd() % 4);
			eb = 1023 + (int)(rnd() % 60);
			break;
		default:
			ea = 2046 - (int)(rnd() % 4);
			eb = 1023 - (int)(rnd() % 4);
			break;
		}
		ua = (ua & 0x800FFFFFFFFFFFFFULL) | (uint64_t)ea << 52;
		ub = (ub & 0x800FFFFFFFFFFFFFULL) | (uint64_t)eb << 52;
		xa = from_bits(ua);
		y = from_bits(ub);
		if (xa == 0)
			xa = 0x1p-1074;
		if (y == 0)
			y = 3;
		z = xa / y;
		snprintf(id, sizeof id, "rat-4.%d", j + 1);
		ok_all = ok(id, rat_from_double(&a, xa)) &&
		    ok(id, rat_from_double(&b, y)) && ok(id, rat_div(&c, &a, &b));
		if (!ok_all)
			continue;
		st = rat_to_double(&x, &c);
		snprintf(what, sizeof what, "rat_to_double(%a / %a) = the IEEE "
		    "quotient", xa, y);
		snprintf(detail, sizeof detail, "status %d, got %a want %a", st,
		    x, z);
		check_report(same_bits(x, z) &&
		    st == (isinf(z) ? BIG_ERANGE : BIG_OK), id, what, detail);
	}
	rat_free(&a);
	rat_free(&b);
	rat_free(&c);
}

/* A random rat num/den from int64 halves, den != 0. */
static int
rand_rat(rat *r)
{
	int64_t n = (int64_t)rnd() >> (rnd() % 64), d = (int64_t)rnd() >> (rnd() % 64);

	return rat_set_i64(r, n, d == 0 ? 1 : d);
}

/* Lowest terms and a positive denominator. */
static int
canonical(const rat *r)
{
	big g;
	int good;

	big_init(&g);
	good = r->den.neg == 0 && r->den.n > 0 &&
	    big_gcd(&g, &r->num, &r->den) == BIG_OK && g.n == 1 && g.d[0] == 1;
	big_free(&g);
	return good;
}

/* A random decimal word: up to 20 digits, some ending in 5s and 0s, a
   point somewhere, an exponent sometimes; or a double's exact value. */
static int
rand_dec25(rat *r)
{
	char buf[64];
	int nd = 1 + (int)(rnd() % 20), i, k = 0, pt = (int)(rnd() % 22);

	if (rnd() % 5 == 0)
		return rat_from_double(r, ldexp((double)(int64_t)rnd(),
		    -(int)(rnd() % 140)));
	if (rnd() & 1)
		buf[k++] = '-';
	for (i = 0; i < nd; i++) {
		if (i == pt)
			buf[k++] = '.';
		buf[k++] = (char)(i == nd - 1 && rnd() % 3 == 0 ? '5' :
		    '0' + (int)(rnd() % 10));
	}
	if (rnd() % 4 == 0)
		k += snprintf(buf + k, sizeof buf - (size_t)k, "e%d",
		    (int)(rnd() % 41) - 20);
	return rat_from_dec(r, buf, (size_t)k);
}

/* Does r's tag tell the truth: den = 2^e2 5^e5? */
static int
tag_true(const rat *r)
{
	big p, f;
	int i, good;

	if (!r->d25)
		return 1;
	big_init(&p);
	big_init(&f);
	good = r->e2 >= 0 && r->e5 >= 0 && big_set_i64(&p, 1) == BIG_OK &&
	    big_set_i64(&f, 5) == BIG_OK;
	for (i = 0; good && i < r->e5; i++)
		good = big_mul(&p, &p, &f) == BIG_OK;
	good = good && big_shl(&p, &p, (size_t)r->e2) == BIG_OK &&
	    big_cmp(&p, &r->den) == 0;
	big_free(&p);
	big_free(&f);
	return good;
}

/*
 * 10b. The 2^e2 5^e5 denominators (big.h's d25): a sum, difference or
 * product of two typed decimals or doubles is computed by the tagged
 * path, and must be the same rational, in lowest terms, as the general
 * path gives for the same operands untagged; its own tag must be true;
 * in place too.
 */
static void
test_rat_d25(void)
{
	rat a, b, c, ua, ub, uc;
	char id[32];
	int i, k, good, st = 0;
	static const char ops[] = "+-*/";

	st |= rat_init(&a) | rat_init(&b) | rat_init(&c);
	st |= rat_init(&ua) | rat_init(&ub) | rat_init(&uc);
	if (!ok("rat-5b", st))
		goto out;
	for (i = 0; i < 3000; i++) {
		snprintf(id, sizeof id, "rat-5b.%d", i + 1);
		if (!ok(id, rand_dec25(&a)) || !ok(id, rand_dec25(&b)) ||
		    !ok(id, rat_copy(&ua, &a)) || !ok(id, rat_copy(&ub, &b)))
			continue;
		ua.d25 = ub.d25 = 0;
		k = rat_sign(&b) ? i % 4 : i % 3;
		good = a.d25 && b.d25 && tag_true(&a) && tag_true(&b);
		st = k == 0 ? rat_add(&c, &a, &b) : k == 1 ?
		    rat_sub(&c, &a, &b) : k == 2 ? rat_mul(&c, &a, &b) :
		    rat_div(&c, &a, &b);
		st |= k == 0 ? rat_add(&uc, &ua, &ub) : k == 1 ?
		    rat_sub(&uc, &ua, &ub) : k == 2 ? rat_mul(&uc, &ua, &ub) :
		    rat_div(&uc, &ua, &ub);
		good = good && st == BIG_OK && canonical(&c) &&
		    (c.d25 || k == 3) &&
		    tag_true(&c) && big_cmp(&c.num, &uc.num) == 0 &&
		    big_cmp(&c.den, &uc.den) == 0;
		/* in place: a op= b */
		st = k == 0 ? rat_add(&a, &a, &b) : k == 1 ?
		    rat_sub(&a, &a, &b) : k == 2 ? rat_mul(&a, &a, &b) :
		    rat_div(&a, &a, &b);
		good = good && st == BIG_OK && tag_true(&a) &&
		    big_cmp(&a.num, &c.num) == 0 && big_cmp(&a.den, &c.den) == 0;
		/* dec() has four buffers: two calls of four */
		k = snprintf(detail, sizeof detail, "a %s/%s b %s/%s: ",
		    dec(&ua.num), dec(&ua.den), dec(&ub.num), dec(&ub.den));
		snprintf(detail + k, sizeof detail - (size_t)k, "got %s/%s, "
		    "untagged %s/%s", dec(&c.num), dec(&c.den), dec(&uc.num),
		    dec(&uc.den));
		k = rat_sign(&b) ? i % 4 : i % 3;
		snprintf(what, sizeof what, "a %c b tagged = untagged, lowest "
		    "terms, tag true, in place too", ops[k]);
		check_report(good, id, what, detail);
	}
	/*
	 * One operand tagged, the other not (a point's t d, t's d/2a):
	 * the tagged one's side of the cross cancellation is read off its
	 * tag (cancel25); the same rational as both untagged.
	 */
	for (i = 0; i < 2000; i++) {
		big n, d;

		snprintf(id, sizeof id, "rat-5c.%d", i + 1);
		big_init(&n);
		big_init(&d);
		good = ok(id, rand_dec25(&a)) && ok(id, rand_big(&n, 4)) &&
		    ok(id, rand_big(&d, 3));
		if (good && d.n == 0)
			good = ok(id, big_set_i64(&d, 3));
		/* b = n/d with factors 2 and 5 on both sides, some shared */
		if (good && i % 2)
			good = ok(id, big_shl(&n, &n, (size_t)(i % 7))) &&
			    ok(id, big_set_i64(&c.num, 50)) &&
			    ok(id, big_mul(&d, &d, &c.num));
		good = good && ok(id, rat_set_big(&b, &n, &d)) &&
		    ok(id, rat_copy(&ua, &a)) && ok(id, rat_copy(&ub, &b));
		big_free(&n);
		big_free(&d);
		if (!good)
			continue;
		ua.d25 = ub.d25 = 0;
		k = i % 4;
		if (k >= 2 && (rat_sign(k == 2 ? &b : &a) == 0))
			k -= 2;
		st = k == 0 ? rat_mul(&c, &a, &b) : k == 1 ? rat_mul(&c, &b, &a) :
		    k == 2 ? rat_div(&c, &a, &b) : rat_div(&c, &b, &a);
		st |= k == 0 ? rat_mul(&uc, &ua, &ub) : k == 1 ?
		    rat_mul(&uc, &ub, &ua) : k == 2 ? rat_div(&uc, &ua, &ub) :
		    rat_div(&uc, &ub, &ua);
		good = st == BIG_OK && canonical(&c) && tag_true(&c) &&
		    big_cmp(&c.num, &uc.num) == 0 &&
		    big_cmp(&c.den, &uc.den) == 0;
		k = snprintf(detail, sizeof detail, "a %s/%s b %s/%s: ",
		    dec(&ua.num), dec(&ua.den), dec(&ub.num), dec(&ub.den));
		snprintf(detail + k, sizeof detail - (size_t)k, "got %s/%s, "
		    "untagged %s/%s", dec(&c.num), dec(&c.den), dec(&uc.num),
		    dec(&uc.den));
		check_report(good, id, "a tagged times or over b untagged = "
		    "both untagged, lowest terms, tag true", detail);
	}
	/* rat_dot: the sum of signed products, against rat_mul and rat_add */
	for (i = 0; i < 1000; i++) {
		rat x[4], y[4], want, t;
		const rat *xp[4], *yp[4];
		signed char ng[4];
		int n = 1 + i % 4, j;

		snprintf(id, sizeof id, "rat-5b.d.%d", i + 1);
		st = rat_init(&want) | rat_init(&t);
		for (j = 0; j < n; j++) {
			st |= rat_init(&x[j]) | rat_init(&y[j]);
			st |= rand_dec25(&x[j]) | rand_dec25(&y[j]);
			ng[j] = (signed char)(rnd() & 1);
			xp[j] = &x[j];
			yp[j] = &y[j];
			st |= rat_mul(&t, &x[j], &y[j]);
			st |= ng[j] ? rat_sub(&want, &want, &t) :
			    rat_add(&want, &want, &t);
		}
		good = st == BIG_OK && rat_dot(&c, xp, yp, i % 5 ? ng : NULL,
		    n) == BIG_OK;
		if (good && i % 5 == 0) {
			/* neg NULL: all added */
			rat_set_zero(&want);
			for (j = 0; j < n; j++)
				good = good && rat_mul(&t, &x[j], &y[j]) == BIG_OK &&
				    rat_add(&want, &want, &t) == BIG_OK;
		}
		good = good && canonical(&c) && tag_true(&c) &&
		    big_cmp(&c.num, &want.num) == 0 &&
		    big_cmp(&c.den, &want.den) == 0;
		snprintf(detail, sizeof detail, "n %d: got %s/%s want %s/%s", n,
		    dec(&c.num), dec(&c.den), dec(&want.num), dec(&want.den));
		check_report(good, id, "rat_dot = the products added one by one",
		    detail);
		for (j = 0; j < n; j++) {
			rat_free(&x[j]);
			rat_free(&y[j]);
		}
		rat_free(&want);
		rat_free(&t);
	}
	/* rat_axpy: o + t d against rat_mul and rat_add, t any rational */
	for (i = 0; i < 1000; i++) {
		rat t, want;

		snprintf(id, sizeof id, "rat-5b.p.%d", i + 1);
		st = rat_init(&t) | rat_init(&want);
		st |= rand_dec25(&a) | rand_dec25(&b);
		st |= i % 3 ? rand_rat(&t) : rand_dec25(&t);
		if (i % 7 == 0)
			rat_set_zero(i % 2 ? &t : &b);
		st |= rat_mul(&want, &t, &b) | rat_add(&want, &want, &a);
		good = st == BIG_OK && rat_axpy(&c, &a, &t, &b) == BIG_OK &&
		    canonical(&c) && tag_true(&c) &&
		    big_cmp(&c.num, &want.num) == 0 &&
		    big_cmp(&c.den, &want.den) == 0;
		snprintf(detail, sizeof detail, "got %s/%s want %s/%s",
		    dec(&c.num), dec(&c.den), dec(&want.num), dec(&want.den));
		check_report(good, id, "rat_axpy(o, t, d) = o + t*d", detail);
		rat_free(&t);
		rat_free(&want);
	}
	/* an untagged operand: BIG_EDOM, the result unchanged */
	if (ok("rat-5b.e", rat_set_i64(&a, 1, 3)) &&
	    ok("rat-5b.e", rat_set_i64(&c, 5, 8))) {
		const rat *xp[1] = { &a }, *yp[1] = { &a };

		st = rat_dot(&c, xp, yp, NULL, 1);
		check_report(st == BIG_EDOM && !strcmp(dec(&c.num), "5") &&
		    !strcmp(dec(&c.den), "8"), "rat-5b.e", "rat_dot of 1/3: "
		    "BIG_EDOM, the result unchanged", "");
	}
out:
	rat_free(&a);
	rat_free(&b);
	rat_free(&c);
	rat_free(&ua);
	rat_free(&ub);
	rat_free(&uc);
}

/*
 * 10. Rational arithmetic: the harmonic number H30 (Python:
 * sum(Fraction(1, k) for k in range(1, 31))); then identities on random
 * operands: (a+b)-b = a, (a·b)/b = a, a-a = 0, each result in lowest
 * terms, and rat_cmp agreeing with the sign of a-b and with long
 * double's comparison of the int64 cross products.
 */
static void
test_rat_arith(void)
{
	rat a, b, c, d;
	char id[32];
	int i, st, cmp, good;

	/* all four initialized (and freeable) before any check */
	st = rat_init(&a);
	good = ok("rat-5", st);
	st = rat_init(&b);
	good = ok("rat-5", st) && good;
	st = rat_init(&c);
	good = ok("rat-5", st) && good;
	st = rat_init(&d);
	good = ok("rat-5", st) && good;
	if (!good)
		goto out;
	rat_set_i64(&a, 0, 1);
	for (i = 1; i <= 30; i++) {
		rat_set_i64(&b, 1, i);
		if (!ok("rat-5.1", rat_add(&a, &a, &b)))
			break;
	}
	check_rat("rat-5.1", "H30 = 1 + 1/2 + ... + 1/30", &a,
	    "9304682830147", "2329089562800");
	rat_set_i64(&b, 0, 5);
	st = rat_div(&c, &a, &b);
	CHECK("rat-5.2", "a / 0 is BIG_EZERODIV", st == BIG_EZERODIV);
	st = rat_set_i64(&c, 1, 0);
	CHECK("rat-5.3", "rat_set_i64(1, 0) is BIG_EZERODIV", st == BIG_EZERODIV);
	rat_set_i64(&c, INT64_MIN, INT64_MIN);
	check_rat("rat-5.4", "INT64_MIN/INT64_MIN = 1", &c, "1", "1");
	rat_set_i64(&c, 6, -INT64_MAX);
	/* INT64_MAX = 7·73·127·337·92737·649657: 6 shares nothing */
	check_rat("rat-5.5", "6/-INT64_MAX keeps its sign on top", &c, "-6",
	    "9223372036854775807");
	rat_set_i64(&c, -10, -4);
	check_rat("rat-5.6", "-10/-4 = 5/2", &c, "5", "2");
	if (ok("rat-5.6.1", rat_copy(&d, &c)) && ok("rat-5.6.1", rat_copy(&d, &d)))
		check_rat("rat-5.6.1", "rat_copy, also onto itself", &d, "5", "2");
	for (i = 0; i < 400; i++) {
		snprintf(id, sizeof id, "rat-5.7.%d", i + 1);
		if (!ok(id, rand_rat(&a)) || !ok(id, rand_rat(&b)))
			continue;
		good = ok(id, rat_add(&c, &a, &b)) && canonical(&c) &&
		    ok(id, rat_sub(&c, &c, &b)) && canonical(&c) &&
		    ok(id, rat_cmp(&cmp, &c, &a)) && cmp == 0;
		snprintf(detail, sizeof detail, "a %s/%s b %s/%s", dec(&a.num),
		    dec(&a.den), dec(&b.num), dec(&b.den));
		check_report(good, id, "(a+b)-b = a, results in lowest terms",
		    detail);
		snprintf(id, sizeof id, "rat-5.8.%d", i + 1);
		good = ok(id, rat_mul(&c, &a, &b)) && canonical(&c);
		if (good && rat_sign(&b) != 0)
			good = ok(id, rat_div(&c, &c, &b)) && canonical(&c) &&
			    ok(id, rat_cmp(&cmp, &c, &a)) && cmp == 0;
		check_report(good, id, "(a*b)/b = a, results in lowest terms",
		    detail);
		snprintf(id, sizeof id, "rat-5.9.%d", i + 1);
		good = ok(id, rat_sub(&c, &a, &a)) && rat_sign(&c) == 0 &&
		    !strcmp(dec(&c.den), "1");
		check_report(good, id, "a-a = 0/1", detail);
		snprintf(id, sizeof id, "rat-5.10.%d", i + 1);
		good = ok(id, rat_sub(&d, &a, &b)) && ok(id, rat_cmp(&cmp, &a, &b));
		if (good) {
			double x, y;

			good = cmp == rat_sign(&d);
			/* independent: rounding is monotone, so where the
			   doubles of a and b differ they have a and b's order */
			if (good && rat_to_double(&x, &a) == BIG_OK &&
			    rat_to_double(&y, &b) == BIG_OK && x != y)
				good = cmp == (x < y ? -1 : 1);
		}
		check_report(good, id, "rat_cmp(a, b) = sign(a-b), and the "
		    "doubles' order where they differ", detail);
	}
out:
	rat_free(&a);
	rat_free(&b);
	rat_free(&c);
	rat_free(&d);
}

/* rat_to_dec(a, n) against want, with the exactness flag. */
static void
check_dec(const char *id, const rat *a, int n, const char *want, int wexact)
{
	char *s = NULL;
	int ex = -1, st;

	st = rat_to_dec(&s, &ex, a, n);
	snprintf(what, sizeof what, "rat_to_dec(%.200s/%.100s, %d) = %.300s%s",
	    dec(&a->num), dec(&a->den), n, want, wexact ? " exactly" : "");
	snprintf(detail, sizeof detail, "status %d, got %.700s, exact %d", st,
	    s ? s : "(null)", ex);
	check_report(st == BIG_OK && s && !strcmp(s, want) && ex == wexact,
	    id, what, detail);
	free(s);
}

/*
 * 11. Decimal output.  Ties by hand (1/8 = 0.125 to 2 digits: 0.12 and
 * 0.13 are equally near, 2 is even; 3/8 = 0.375: 0.38), the exact
 * expansion of the double 0.1 (Python: decimal.Decimal(0.1)), printf's
 * %g layout; then rat_from_double(x) to n digits against glibc's
 * printf("%.*g", n, x), which rounds the exact binary value of x half to
 * even, for random doubles of every exponent.
 */
static void
test_rat_to_dec(void)
{
	static const struct {
		int64_t n, d;
		int digits;
		const char *want;
		int exact;
	} v[] = {
		{ 1, 8, 2, "0.12", 0 }, { 3, 8, 2, "0.38", 0 },
		{ -1, 8, 2, "-0.12", 0 }, { -3, 8, 2, "-0.38", 0 },
		{ 5, 2, 1, "2", 0 }, { 7, 2, 1, "4", 0 }, { 1, 2, 1, "0.5", 1 },
		{ 1, 8, 3, "0.125", 1 }, { 1, 8, 10, "0.125", 1 },
		{ 1, 3, 10, "0.3333333333", 0 }, { 2, 3, 10, "0.6666666667", 0 },
		{ 19, 2, 1, "1e+01", 0 },	/* 9.5 -> 10: printf("%.1g", 9.5) */
		{ 95, 1, 1, "1e+02", 0 }, { 95, 1, 2, "95", 1 },
		{ 100, 1, 3, "100", 1 }, { 100, 1, 2, "1e+02", 1 },
		{ 123456, 1, 3, "1.23e+05", 0 }, { 1, 10000, 3, "0.0001", 1 },
		{ 1, 100000, 3, "1e-05", 1 }, { 15, 100000000, 2, "1.5e-07", 1 },
		{ 0, 1, 5, "0", 1 }, { 25, 1000, 1, "0.02", 0 },
		{ 35, 1000, 1, "0.04", 0 }, { 999999, 1, 5, "1e+06", 0 },
		{ 9999949, 10000000, 5, "0.99999", 0 },
		{ 9999950, 10000000, 5, "1", 0 },	/* 0.999995 tie -> 1.0000 */
		{ 9999850, 10000000, 5, "0.99998", 0 },	/* tie -> even 8 */
		{ INT64_MAX, 1, 19, "9223372036854775807", 1 },
		{ INT64_MAX, 1, 3, "9.22e+18", 0 },
		{ 1, 7, 30, "0.142857142857142857142857142857", 0 },
	};
	static const char tenth[] =	/* decimal.Decimal(0.1) */
	    "0.1000000000000000055511151231257827021181583404541015625";
	rat a;
	char id[32], *s = NULL, want[128];
	size_t i;
	int j, n, st;
	double x;

	if (!ok("rat-6", rat_init(&a)))
		return;
	for (i = 0; i < sizeof v / sizeof v[0]; i++) {
		snprintf(id, sizeof id, "rat-6.1.%zu", i + 1);
		if (ok(id, rat_set_i64(&a, v[i].n, v[i].d)))
			check_dec(id, &a, v[i].digits, v[i].want, v[i].exact);
	}
	if (ok("rat-6.2", rat_from_double(&a, 0.1))) {
		check_dec("rat-6.2.1", &a, 55, tenth, 1);
		check_dec("rat-6.2.2", &a, 80, tenth, 1);
		check_dec("rat-6.2.3", &a, 17, "0.10000000000000001", 0);
		check_dec("rat-6.2.4", &a, 54,
		    "0.100000000000000005551115123125782702118158340454101562", 0);
	}
	/* 10^100 and 10^-323, exactly from text */
	if (ok("rat-6.3", rat_from_dec(&a, "1e100", 5)))
		check_dec("rat-6.3", &a, 3, "1e+100", 1);
	if (ok("rat-6.4", rat_from_dec(&a, "-1e-323", 7)))
		check_dec("rat-6.4", &a, 1, "-1e-323", 1);
	if (ok("rat-6.5", rat_from_dec(&a, "2.5e-400", 8)))
		check_dec("rat-6.5", &a, 1, "2e-400", 0);
	if (ok("rat-6.6", rat_from_dec(&a, "3.5e400", 7)))
		check_dec("rat-6.6", &a, 1, "4e+400", 0);
	for (j = 0; j < 1000; j++) {
		uint64_t u = rnd();

		if (j % 4 == 0)
			u &= 0x800FFFFFFFFFFFFFULL;
		else if (j % 4 == 1)	/* exponents near 1: %g positional */
			u = (u & 0x800FFFFFFFFFFFFFULL) |
			    (uint64_t)(1023 - 20 + (int)(rnd() % 60)) << 52;
		x = from_bits(u);
		if (!isfinite(x))
			x = -DBL_MAX;
		n = 1 + (int)(rnd() % (j % 2 ? 40 : 17));
		if (j % 8 == 3) {
			/* short decimals, where ties of the exact binary value
			   do not happen but near-ties do: k/2^m */
			x = ldexp((double)(rnd() % 100000), -(int)(rnd() % 20));
			n = 1 + (int)(rnd() % 6);
		}
		snprintf(want, sizeof want, "%.*g", n, x);
		snprintf(id, sizeof id, "rat-6.7.%d", j + 1);
		if (!ok(id, rat_from_double(&a, x)))
			continue;
		st = rat_to_dec(&s, NULL, &a, n);
		snprintf(what, sizeof what, "rat_to_dec(%a, %d) = printf "
		    "%%.%dg", x, n, n);
		snprintf(detail, sizeof detail, "status %d got %s want %s", st,
		    s ? s : "(null)", want);
		/* printf keeps the sign of -0; rat has no -0 */
		check_report(st == BIG_OK && s && (!strcmp(s, want) ||
		    (x == 0 && !strcmp(s, "0"))), id, what, detail);
		free(s);
		s = NULL;
	}
	rat_free(&a);
}

int
main(void)
{
	test_basic();
	test_to_dec_buf();
	test_dec_round_trip();
	test_mul_alias();
	test_divmod_alias();
	test_known();
#ifdef __SIZEOF_INT128__
	test_vs_int128();
#else
	check_skip("big-3", "products and quotients against __int128",
	    "no __int128 in this compiler");
#endif
	test_identities();
	test_gcd();
	test_gcd_oracle();
	test_sqrt();
	test_big_double();
	test_rat_dec();
	test_rat_double();
	test_rat_round();
	test_rat_arith();
	test_rat_d25();
	test_rat_to_dec();
	CHECK_EXIT();
}
