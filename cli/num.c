/*
 * num.c: locale-independent number reading; the contracts are in num.h
 * (writing is numfmt.c).
 *
 * The syntax is checked here, then the significant digits are rewritten
 * as "DIGITSeEXP" (no decimal point, so strtod's LC_NUMERIC dependence
 * cannot matter) and handed to strtod, which glibc rounds correctly,
 * unless the fast path below can round them itself.
 */
#include <assert.h>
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

#ifdef __SIZEOF_INT128__
#include "lemire_tables.h"

__extension__ typedef unsigned __int128 u128;

/* floor(x / 2^16) for any sign (>> of a negative number is the
   implementation's business in C). */
static int
floor_shr16(int64_t x)
{
	return x >= 0 ? (int)(x >> 16) : -(int)((-x + 65535) >> 16);
}

/*
 * Eisel and Lemire's reader (Lemire 2021, "Number parsing at a gigabyte
 * per second", sections 5 and 6), written here from the paper: the
 * double nearest to w * 10^q for every significant digit in the integer
 * w (nonzero, so at most 19 digits), -342 <= q <= 308.  w, normalized to
 * bit 63, times the 128-bit truncated power of five T (lemire_tables.h)
 * gives the product's top bits; T is within one unit of its last bit of
 * 5^q (scaled), so the true product lies in [w T, w (T + 1)), and when
 * the 9 bits below the 55 kept (52 + the hidden bit + a rounding bit +
 * a possible leading zero) are not all ones, no carry from the missing
 * part can reach the kept ones; else a second product with T's low
 * half refines them.  An all-ones low word after that could still take a
 * carry from beyond T's 128 bits, unless the product is exact enough
 * there: T is 5^q itself for 0 <= q <= 55 (5^55 < 2^128), and the paper
 * shows the same for -27 <= q < 0; elsewhere such a number is left to
 * strtod.  The binary exponent is floor(q log2(10)), from 217706/2^16
 * (exact over the range), plus the normalization.  An exact tie (possible only for -4 <= q <=
 * 23, where w 5^q is exact in the product) rounds to even.  Returns 1
 * with *out, or 0 to leave the number to strtod: the tie test undecided,
 * a subnormal or zero result, or an overflow.
 */
static int
eisel_lemire(uint64_t w, int q, double *out)
{
	const uint64_t *t;
	u128 p;
	uint64_t hi, lo, m, bits;
	int lz, up, e2;

	assert(w != 0);
	if (q < -342 || q > 308)
		return 0;
	t = pow10_128[q + 342];
	lz = __builtin_clzll(w);
	w <<= lz;
	p = (u128)w * t[0];
	hi = (uint64_t)(p >> 64);
	lo = (uint64_t)p;
	if ((hi & 0x1ff) == 0x1ff) {
		uint64_t c = (uint64_t)(((u128)w * t[1]) >> 64);

		lo += c;
		hi += lo < c;	/* w T < 2^192: no carry out of hi */
	}
	if (lo == UINT64_MAX && (q < -27 || q > 55))
		return 0;
	up = (int)(hi >> 63);
	m = hi >> (up + 9);
	e2 = floor_shr16((int64_t)q * 217706) + 63 + up - lz + 1023;
	if (e2 <= 0)
		return 0;
	if (lo <= 1 && q >= -4 && q <= 23 && (m & 3) == 1 &&
	    (m << (up + 9)) == hi)
		m &= ~(uint64_t)1;	/* exactly halfway: to even */
	m += m & 1;
	m >>= 1;
	if (m >= (2ull << 52)) {	/* rounding carried into bit 53 */
		m = 1ull << 52;
		e2++;
	}
	if (e2 >= 0x7ff)
		return 0;
	bits = (m & ~(1ull << 52)) | (uint64_t)e2 << 52;
	memcpy(out, &bits, sizeof *out);
	return 1;
}
#endif

/*
 * Eight decimal digits at once, when p[0..7] (within end) are all
 * digits: *m = *m * 10^8 + their value, and 1; else 0 and *m unchanged.
 * The eight bytes as one little-endian word: a byte is a digit iff its
 * high nibble is 3 and adding 6 does not carry into it; then pairs,
 * quads and the eight are combined by three multiplications (the
 * "SWAR" reading of Lemire's fast_float, written here from the idea).
 * Only where the byte order is known to be little-endian.
 */
static int
eight_digits(const char *p, const char *end, uint64_t *m)
{
#if defined(__BYTE_ORDER__) && __BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__
	uint64_t v;

	if (end - p < 8)
		return 0;
	memcpy(&v, p, sizeof v);
	if (((v & 0xf0f0f0f0f0f0f0f0u) | (((v + 0x0606060606060606u) &
	    0xf0f0f0f0f0f0f0f0u) >> 4)) != 0x3333333333333333u)
		return 0;
	v -= 0x3030303030303030u;	/* eight values 0..9, first lowest */
	v = v * 10 + (v >> 8);		/* byte 2k: the pair 10 a + b */
	v = ((v & 0x000000ff000000ffu) * (100 + (1000000ull << 32)) +
	    ((v >> 16) & 0x000000ff000000ffu) * (1 + (10000ull << 32))) >> 32;
	*m = *m * 100000000u + (v & 0xffffffffu);
	return 1;
#else
	(void)p;
	(void)end;
	(void)m;
	return 0;
#endif
}

#if FLT_EVAL_METHOD == 0
/*
 * The common short decimal ("-1.25", "0.5", "3e-2") in one pass: at most
 * 19 significant digits accumulate exactly in a uint64_t; when that
 * integer is at most 2^53 and the power of ten at most 22 either way,
 * both are exact doubles and one IEEE multiplication or division rounds
 * the exact quotient once, correctly (Clinger 1990).  Returns 1 with *out
 * set, or 0 when the input needs the general path (which also reports
 * every syntax error).
 */
static int
fast_decimal(const char *s, size_t len, double *out)
{
	const char *p = s, *end = s + len;
	uint64_t m = 0;
	int neg = 0, nd = 0, any = 0, e = 0, ee, eneg;
	double d;

	p += num_sign(p, (size_t)(end - p), &neg);
	for (; p < end && ISDIGIT(*p); p++) {
		any = 1;
		if (m == 0 && *p == '0')
			continue;
		if (nd + 8 <= 19 && eight_digits(p, end, &m)) {
			nd += 8;
			p += 7;
			continue;
		}
		if (++nd > 19)
			return 0;
		m = m * 10 + (uint64_t)(*p - '0');
	}
	if (p < end && *p == '.') {
		for (p++; p < end && ISDIGIT(*p); p++) {
			any = 1;
			if (m != 0 && nd + 8 <= 19 && eight_digits(p, end, &m)) {
				nd += 8;
				e -= 8;
				p += 7;
				continue;
			}
			e--;
			if (m == 0 && *p == '0')
				continue;
			if (++nd > 19)
				return 0;
			m = m * 10 + (uint64_t)(*p - '0');
		}
	}
	if (!any)
		return 0;
	if (p < end && (*p == 'e' || *p == 'E')) {
		p++;
		eneg = 0;
		p += num_sign(p, (size_t)(end - p), &eneg);
		if (p == end || !ISDIGIT(*p))
			return 0;
		for (ee = 0; p < end && ISDIGIT(*p); p++) {
			if (ee > 1000)
				return 0;
			ee = ee * 10 + (*p - '0');
		}
		e += eneg ? -ee : ee;
	}
	if (p != end)
		return 0;
	if (m == 0) {
		*out = neg ? -0.0 : 0.0;
		return 1;
	}
	if (m > (1ull << 53) || e < -22 || e > 22) {
#ifdef __SIZEOF_INT128__
		/* every significant digit is in m: Eisel-Lemire decides */
		if (!eisel_lemire(m, e, &d))
			return 0;
		*out = neg ? -d : d;
		return 1;
#else
		return 0;
#endif
	}
	d = (double)m;
	d = e < 0 ? d / pow10tab[-e] : d * pow10tab[e];
	*out = neg ? -d : d;
	return 1;
}
#endif

size_t
num_sign(const char *s, size_t len, int *neg)
{
	if (len >= 1 && (s[0] == '+' || s[0] == '-')) {
		if (s[0] == '-')
			*neg = 1;
		return 1;
	}
	if (len >= 3 && memcmp(s, "\xe2\x88\x92", 3) == 0) {
		*neg = 1;
		return 3;
	}
	return 0;
}

/*
 * One decimal (no fraction bar) occupying exactly s[0..len-1].  One
 * function: the sign, the digits, the point and the exponent are read in
 * one pass whose states share the digit count and the scale.
 */
static int
parse_decimal(const char *s, size_t len, double *out)
{
	char dig[KEEP + 1];
	const char *run[2];
	size_t runlen[2], i, j, r, n, nsig, nint, nfrac;
	long long e, exp;
	int neg, eneg, sticky;
	double d;

#if FLT_EVAL_METHOD == 0
	if (fast_decimal(s, len, out))
		return NUM_OK;
#endif
	neg = 0;
	i = num_sign(s, len, &neg);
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
		i += num_sign(s + i, len - i, &eneg);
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
