/*
 * num.c: locale-independent number reading and shortest round-trip
 * printing; the contracts are in num.h.
 *
 * Reading: the syntax is checked here, then the significant digits are
 * rewritten as "DIGITSeEXP" (no decimal point, so strtod's LC_NUMERIC
 * dependence cannot matter) and handed to strtod, which glibc rounds
 * correctly.  Printing: snprintf("%.*e") gives correctly rounded digits
 * for a chosen precision; the digits are lifted out of its output (again
 * ignoring whatever decimal point the locale put there) and laid out by
 * hand.
 */
#include <float.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "num.h"

#define ISDIGIT(c)	((unsigned char)((c) - '0') < 10)

/*
 * Significant digits kept from an input.  The exact midpoint between two
 * adjacent doubles has at most 767 significant digits, so truncating a
 * longer input to KEEP > 767 digits and appending a nonzero "sticky"
 * digit when anything nonzero was dropped leaves it strictly on the same
 * side of every midpoint: the rounding is unchanged, and inputs of any
 * length need only a fixed buffer.
 */
#define KEEP		800

/*
 * Decimal exponents are saturated at EXP_SAT while read and clamped to
 * EXP_MAX when written for strtod: with at most KEEP + 1 digits any such
 * exponent already overflows or underflows, as the true one does.
 */
#define EXP_SAT		100000000000000000LL
#define EXP_MAX		99999999LL

/* Every power of ten up to 1e22 is exact in a double (5^22 < 2^53). */
static const double pow10tab[] = {
	1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9, 1e10, 1e11,
	1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22
};

/*
 * The double nearest to the integer dig[0..n-1] times 10^e (n >= 1,
 * n <= KEEP + 1, dig[0] != '0').
 */
static double
decode(const char *dig, size_t n, long long e)
{
	char buf[KEEP + 16], rev[24];
	char *p;
	size_t i, k;

#if FLT_EVAL_METHOD == 0
	/*
	 * Clinger's fast path: with at most 15 digits the integer is exact,
	 * and so is 10^|e| for |e| <= 22, so one IEEE multiplication or
	 * division rounds the exact value once, correctly.  It needs
	 * operations evaluated in double itself, hence the guard (x87
	 * extended precision would round twice).
	 */
	if (n <= 15 && e >= -22 && e <= 22) {
		double m = 0;

		for (i = 0; i < n; i++)
			m = m * 10 + (dig[i] - '0');
		return e < 0 ? m / pow10tab[-e] : m * pow10tab[e];
	}
#endif
	if (e > EXP_MAX)
		e = EXP_MAX;
	if (e < -EXP_MAX)
		e = -EXP_MAX;
	memcpy(buf, dig, n);
	p = buf + n;
	*p++ = 'e';
	if (e < 0) {
		*p++ = '-';
		e = -e;
	}
	k = 0;
	do {
		rev[k++] = (char)('0' + e % 10);
		e /= 10;
	} while (e > 0);
	while (k > 0)
		*p++ = rev[--k];
	*p = '\0';
	return strtod(buf, NULL);
}

/* One decimal (no fraction bar) occupying exactly s[0..len-1]. */
static int
parse_decimal(const char *s, size_t len, double *out)
{
	char dig[KEEP + 1];
	const char *run[2];
	size_t runlen[2], i, j, r, n, nsig, nint, nfrac;
	long long e, exp;
	int neg, eneg, sticky;
	double d;

	i = 0;
	neg = 0;
	if (i < len && (s[i] == '+' || s[i] == '-'))
		neg = s[i++] == '-';
	run[0] = s + i;
	while (i < len && ISDIGIT(s[i]))
		i++;
	nint = i - (size_t)(run[0] - s);
	run[1] = s + i;
	nfrac = 0;
	if (i < len && s[i] == '.') {
		run[1] = s + ++i;
		while (i < len && ISDIGIT(s[i]))
			i++;
		nfrac = i - (size_t)(run[1] - s);
	}
	if (nint + nfrac == 0)
		return NUM_ESYNTAX;
	e = 0;
	if (i < len && (s[i] == 'e' || s[i] == 'E')) {
		i++;
		eneg = 0;
		if (i < len && (s[i] == '+' || s[i] == '-'))
			eneg = s[i++] == '-';
		j = i;
		for (; i < len && ISDIGIT(s[i]); i++)
			if (e < EXP_SAT)
				e = e * 10 + (s[i] - '0');
		if (i == j)
			return NUM_ESYNTAX;
		if (eneg)
			e = -e;
	}
	if (i != len)
		return NUM_ESYNTAX;

	/* The value is (integer digits, fraction digits) * 10^(e - nfrac). */
	runlen[0] = nint;
	runlen[1] = nfrac;
	n = nsig = 0;
	sticky = 0;
	for (r = 0; r < 2; r++)
		for (j = 0; j < runlen[r]; j++) {
			char c = run[r][j];

			if (nsig == 0 && c == '0')
				continue;
			if (nsig < KEEP)
				dig[n++] = c;
			else if (c != '0')
				sticky = 1;
			nsig++;
		}
	exp = e - (long long)nfrac + (long long)(nsig - n);
	if (sticky) {
		dig[n++] = '1';
		exp--;
	}
	/* Fewer digits lets more inputs take decode()'s fast path. */
	while (n > 0 && dig[n - 1] == '0') {
		n--;
		exp++;
	}
	if (n == 0) {
		*out = neg ? -0.0 : 0.0;
		return NUM_OK;
	}
	d = decode(dig, n, exp);
	if (isinf(d) || d == 0)
		return NUM_ERANGE;
	*out = neg ? -d : d;
	return NUM_OK;
}

int
num_parse(const char *s, size_t len, double *out)
{
	const char *bar;
	double p, q, r;
	int st;

	bar = len > 0 ? memchr(s, '/', len) : NULL;
	if (bar == NULL)
		return parse_decimal(s, len, out);
	if ((st = parse_decimal(s, (size_t)(bar - s), &p)) != NUM_OK)
		return st;
	if ((st = parse_decimal(bar + 1, len - (size_t)(bar - s) - 1, &q)) !=
	    NUM_OK)
		return st;
	if (q == 0)
		return NUM_EZERODIV;
	r = p / q;
	if (isinf(r) || (r == 0 && p != 0))
		return NUM_ERANGE;
	*out = r;
	return NUM_OK;
}

int
vec_parse(const char *s, double v[3], int *dim)
{
	const char *start[3], *end, *p;
	size_t len[3], slen;
	double w[3];
	int i, n, st;

	slen = strlen(s);
	end = s + slen;
	/* Only a balanced outer pair is a wrapper; a lone one stays put. */
	if (slen >= 2 && s[0] == '(' && s[slen - 1] == ')') {
		s++;
		end--;
	}
	n = 0;
	for (p = s;; p++) {
		if (p == end || *p == ',') {
			if (n == 3 || p == s)
				return NUM_ECOUNT;
			start[n] = s;
			len[n++] = (size_t)(p - s);
			if (p == end)
				break;
			s = p + 1;
		}
	}
	if (n < 2)
		return NUM_ECOUNT;
	for (i = 0; i < n; i++)
		if ((st = num_parse(start[i], len[i], &w[i])) != NUM_OK)
			return st;
	if (n == 2)
		w[2] = 0;
	memcpy(v, w, sizeof w);
	*dim = n;
	return NUM_OK;
}

const char *
num_strerror(int status)
{
	switch (status) {
	case NUM_OK:
		return "no error";
	case NUM_ESYNTAX:
		return "not a number";
	case NUM_ERANGE:
		return "number out of range";
	case NUM_EZERODIV:
		return "division by zero";
	case NUM_ECOUNT:
		return "expected 2 or 3 components";
	}
	return "unknown error";
}

/*
 * The decimal digits of ax > 0 correctly rounded to prec significant
 * digits, into dig (prec of them, no NUL), and the power of ten of the
 * first one into *e10.  Only digits, 'e' and the exponent are taken
 * from snprintf's output, so the locale's decimal point never matters.
 */
static size_t
round_digits(double ax, int prec, char *dig, int *e10)
{
	char tmp[64];
	const char *p;
	size_t n;
	int e, eneg;

	snprintf(tmp, sizeof tmp, "%.*e", prec - 1, ax);
	n = 0;
	for (p = tmp; *p != '\0' && *p != 'e' && *p != 'E'; p++)
		if (ISDIGIT(*p) && n < 17)
			dig[n++] = *p;
	e = 0;
	eneg = 0;
	if (*p != '\0')
		p++;
	if (*p == '+' || *p == '-')
		eneg = *p++ == '-';
	for (; ISDIGIT(*p); p++)
		e = e * 10 + (*p - '0');
	*e10 = eneg ? -e : e;
	return n;
}

static size_t
trim_zeros(const char *dig, size_t n)
{
	while (n > 1 && dig[n - 1] == '0')
		n--;
	return n;
}

/* Whether dig[0..n-1] with leading digit at 10^e10 reads back as ax. */
static int
reads_back(const char *dig, size_t n, int e10, double ax)
{
	n = trim_zeros(dig, n);
	return decode(dig, n, (long long)e10 - (long long)n + 1) == ax;
}

/*
 * The shortest digits that read back as ax > 0, finite.
 *
 * For a normal double, DBL_DIG = 15 promises that every decimal of at
 * most 15 digits survives decimal -> double -> 15 digits.  So if any
 * decimal of <= 15 digits reads back as ax, it is ax rounded to 15 digits
 * (zero-padded): trimming the 15-digit rounding gives the shortest, and
 * if that rounding does not read back, nothing of <= 15 digits does.
 * At 16 digits the nearest candidate can fail where the other neighbour
 * of ax succeeds: at a power of two, where the gap below ax is half the
 * gap above, the rounding interval is lopsided.  So the 16-digit decimal
 * on the far side is tried too; 17 digits always read back.
 *
 * Subnormals have fewer bits than DBL_DIG assumes (5e-324 is one digit),
 * but their spacing is uniform, so their rounding interval is symmetric
 * and the nearest decimal of each length is the one to try: a plain
 * loop over lengths.
 */
static size_t
shortest_digits(double ax, char *dig, int *e10)
{
	char alt[17];
	size_t n, i;
	int prec, e;

	if (ax < DBL_MIN) {
		for (prec = 1; prec < 17; prec++) {
			n = round_digits(ax, prec, dig, e10);
			if (reads_back(dig, n, *e10, ax))
				return trim_zeros(dig, n);
		}
		return trim_zeros(dig, round_digits(ax, 17, dig, e10));
	}
	n = round_digits(ax, 15, dig, e10);
	if (reads_back(dig, n, *e10, ax))
		return trim_zeros(dig, n);
	n = round_digits(ax, 16, dig, e10);
	if (reads_back(dig, n, *e10, ax))
		return trim_zeros(dig, n);
	if (decode(dig, n, (long long)*e10 - (long long)n + 1) < ax) {
		/* One unit up in the 16th digit. */
		memcpy(alt, dig, n);
		e = *e10;
		for (i = n; i > 0 && alt[i - 1] == '9'; i--)
			alt[i - 1] = '0';
		if (i > 0)
			alt[i - 1]++;
		else {
			alt[0] = '1';
			e++;
		}
		if (reads_back(alt, n, e, ax)) {
			memcpy(dig, alt, n);
			*e10 = e;
			return trim_zeros(dig, n);
		}
	}
	return trim_zeros(dig, round_digits(ax, 17, dig, e10));
}

/* Lay out dig[0..n-1] (leading digit at 10^e10) as num.h describes. */
static size_t
layout(char *buf, int neg, const char *dig, size_t n, int e10)
{
	char rev[8];
	char *p = buf;
	size_t k;
	int i;

	if (neg)
		*p++ = '-';
	if (e10 >= -6 && e10 <= 20) {
		if (e10 >= (int)n - 1) {
			memcpy(p, dig, n);
			p += n;
			for (i = e10 - ((int)n - 1); i > 0; i--)
				*p++ = '0';
		} else if (e10 >= 0) {
			memcpy(p, dig, (size_t)e10 + 1);
			p += e10 + 1;
			*p++ = '.';
			memcpy(p, dig + e10 + 1, n - (size_t)e10 - 1);
			p += n - (size_t)e10 - 1;
		} else {
			*p++ = '0';
			*p++ = '.';
			for (i = -e10 - 1; i > 0; i--)
				*p++ = '0';
			memcpy(p, dig, n);
			p += n;
		}
	} else {
		*p++ = dig[0];
		if (n > 1) {
			*p++ = '.';
			memcpy(p, dig + 1, n - 1);
			p += n - 1;
		}
		*p++ = 'e';
		if (e10 < 0) {
			*p++ = '-';
			e10 = -e10;
		}
		k = 0;
		do {
			rev[k++] = (char)('0' + e10 % 10);
			e10 /= 10;
		} while (e10 > 0);
		while (k > 0)
			*p++ = rev[--k];
	}
	*p = '\0';
	return (size_t)(p - buf);
}

size_t
num_format(char *buf, double x, int digits)
{
	char dig[20];
	double ax;
	uint64_t u;
	size_t i, n;
	int e10;
	char t;

	if (isnan(x))
		return (size_t)(stpcpy(buf, "nan") - buf);
	if (isinf(x))
		return (size_t)(stpcpy(buf, x < 0 ? "-inf" : "inf") - buf);
	if (x == 0)
		return (size_t)(stpcpy(buf, "0") - buf);
	if (digits > 17)
		digits = 17;
	ax = fabs(x);

	/*
	 * Integers up to 2^53 are spaced at most 1 apart, so no shorter
	 * decimal reads back as one: their own digits are the shortest,
	 * and at most 16 of them.  The common case in exercises, and it
	 * needs no snprintf.
	 */
	if ((digits <= 0 || digits >= 16) && ax <= 9007199254740992.0 &&
	    (double)(u = (uint64_t)ax) == ax) {
		n = 0;
		while (u > 0) {
			dig[n++] = (char)('0' + u % 10);
			u /= 10;
		}
		e10 = (int)n - 1;
		for (i = 0; i < n / 2; i++) {
			t = dig[i];
			dig[i] = dig[n - 1 - i];
			dig[n - 1 - i] = t;
		}
		n = trim_zeros(dig, n);
	} else if (digits <= 0)
		n = shortest_digits(ax, dig, &e10);
	else
		n = trim_zeros(dig, round_digits(ax, digits, dig, &e10));
	return layout(buf, x < 0, dig, n, e10);
}
