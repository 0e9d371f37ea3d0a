/*
 * numfmt.c: locale-independent number writing, the shortest round-trip
 * form or a chosen number of significant digits; the contracts are in
 * num.h (reading is num.c).
 *
 * snprintf("%.*e") gives correctly rounded digits for a chosen
 * precision; the digits are lifted out of its output (ignoring whatever
 * decimal point the locale put there) and laid out by hand.  The
 * shortest digits come from Ryu where the compiler has 128-bit integers
 * (its tables in ryu_tables.h), else from a search that reads back.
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

/*
 * The decimal digits of v > 0 into dig (no NUL), most significant first;
 * returns their count (at most 20).  Two digits per step from a table:
 * the divisions by 100 are the whole cost, so halve their number.
 */
static size_t
u64_digits(uint64_t v, char *dig)
{
	static const char pairs[201] =
	    "00010203040506070809101112131415161718192021222324"
	    "25262728293031323334353637383940414243444546474849"
	    "50515253545556575859606162636465666768697071727374"
	    "75767778798081828384858687888990919293949596979899";
	char tmp[24];
	char *p = tmp + sizeof tmp;
	uint32_t w, r;
	size_t n;
	int k;

	/* 64-bit divisions only to cut 8-digit chunks; 32-bit within. */
	while (v >= 100000000) {
		w = (uint32_t)(v % 100000000);
		v /= 100000000;
		for (k = 0; k < 4; k++) {
			r = w % 100;
			w /= 100;
			p -= 2;
			memcpy(p, pairs + 2 * r, 2);
		}
	}
	w = (uint32_t)v;
	while (w >= 100) {
		r = w % 100;
		w /= 100;
		p -= 2;
		memcpy(p, pairs + 2 * r, 2);
	}
	if (w >= 10) {
		p -= 2;
		memcpy(p, pairs + 2 * w, 2);
	} else
		*--p = (char)('0' + w);
	n = (size_t)(tmp + sizeof tmp - p);
	memcpy(dig, p, n);
	return n;
}

static size_t
trim_zeros(const char *dig, size_t n)
{
	while (n > 1 && dig[n - 1] == '0')
		n--;
	return n;
}

#ifndef __SIZEOF_INT128__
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

#endif

#ifdef __SIZEOF_INT128__
/*
 * The shortest digits by Ryu (Ulf Adams, "Ryu: fast float-to-string
 * conversion", PLDI 2018), written after the paper's d2s: the rounding
 * interval of x, [x - ulp/2, x + ulp/2] (closed when the mantissa is even,
 * since strtod rounds ties to even; lopsided below a power of two), is
 * scaled by one 125-bit power of five so that its ends become integers
 * vm < vr < vp at 10^e10; digits are then dropped while vm and vp still
 * differ, the last one rounding vr to nearest (ties to even where the
 * scaled value is exact).  The result is the shortest decimal inside the
 * interval and of those the nearest to x, as num.h promises.  The tables
 * of powers of five are ryu_tables.h, written by cli/ryu_tables.py with
 * exact integer arithmetic:
 *	pow5_inv[i] = floor(2^(bitlen(5^i) - 1 + 125) / 5^i) + 1
 *	pow5[i]     = 5^i shifted to its top 125 bits
 */
__extension__ typedef unsigned __int128 u128;

#include "ryu_tables.h"

/* ceil(log2(5^e)) for 0 < e <= 3528 (1 for e = 0). */
static int
pow5bits(int e)
{
	return (int)(((uint32_t)e * 1217359u) >> 19) + 1;
}

/* floor(log10(2^e)) for 0 <= e <= 1650. */
static uint32_t
log10pow2(int e)
{
	return ((uint32_t)e * 78913u) >> 18;
}

/* floor(log10(5^e)) for 0 <= e <= 2620. */
static uint32_t
log10pow5(int e)
{
	return ((uint32_t)e * 732923u) >> 20;
}

static int
pow5factor(uint64_t v)
{
	int n = 0;

	while (v % 5 == 0) {
		v /= 5;
		n++;
	}
	return n;
}

static int
multiple_of_pow5(uint64_t v, uint32_t p)
{
	return pow5factor(v) >= (int)p;
}

static int
multiple_of_pow2(uint64_t v, uint32_t p)
{
	return (v & ((1ull << p) - 1)) == 0;
}

/* (m * mul) >> j, mul a 128-bit table entry, 64 < j < 192. */
static uint64_t
mulshift(uint64_t m, const uint64_t *mul, int j)
{
	u128 b0 = (u128)m * mul[0];
	u128 b2 = (u128)m * mul[1];

	return (uint64_t)(((b0 >> 64) + b2) >> (j - 64));
}

/*
 * The shortest decimal digits of ax > 0 that read back as ax: Ulf
 * Adams' Ryu (PLDI 2018), written here from the paper.  One function, as
 * the algorithm is one: the interval, the table lookups and the digit
 * removal share every variable, and splitting it would only pass them
 * around.
 */
static size_t
ryu_digits(double ax, char *dig, int *e10out)
{
	uint64_t bits, mant, m2, mv, vr, vp, vm, output;
	uint32_t expo, mmshift, q;
	int e2, e10, i, k, j, removed, last, roundup, n;
	int vm_tz = 0, vr_tz = 0, accept;

	memcpy(&bits, &ax, sizeof bits);
	mant = bits & ((1ull << 52) - 1);
	expo = (uint32_t)(bits >> 52) & 0x7ff;
	if (expo == 0) {
		e2 = 1 - 1023 - 52 - 2;
		m2 = mant;
	} else {
		e2 = (int)expo - 1023 - 52 - 2;
		m2 = (1ull << 52) | mant;
	}
	accept = (m2 & 1) == 0;
	mv = 4 * m2;
	mmshift = mant != 0 || expo <= 1;

	if (e2 >= 0) {
		q = log10pow2(e2) - (e2 > 3);
		e10 = (int)q;
		k = 125 + pow5bits((int)q) - 1;
		i = -e2 + (int)q + k;
		vr = mulshift(4 * m2, pow5_inv[q], i);
		vp = mulshift(4 * m2 + 2, pow5_inv[q], i);
		vm = mulshift(4 * m2 - 1 - mmshift, pow5_inv[q], i);
		if (q <= 21) {
			if (mv % 5 == 0)
				vr_tz = multiple_of_pow5(mv, q);
			else if (accept)
				vm_tz = multiple_of_pow5(mv - 1 - mmshift, q);
			else
				vp -= (uint64_t)multiple_of_pow5(mv + 2, q);
		}
	} else {
		q = log10pow5(-e2) - (-e2 > 1);
		e10 = (int)q + e2;
		i = -e2 - (int)q;
		k = pow5bits(i) - 125;
		j = (int)q - k;
		vr = mulshift(4 * m2, pow5[i], j);
		vp = mulshift(4 * m2 + 2, pow5[i], j);
		vm = mulshift(4 * m2 - 1 - mmshift, pow5[i], j);
		if (q <= 1) {
			vr_tz = 1;
			if (accept)
				vm_tz = mmshift == 1;
			else
				vp--;
		} else if (q < 63)
			vr_tz = multiple_of_pow2(mv, q);
	}

	removed = 0;
	last = 0;
	if (vm_tz || vr_tz) {
		/* Rare: an end of the interval or x itself is exact here. */
		while (vp / 10 > vm / 10) {
			vm_tz &= vm % 10 == 0;
			vr_tz &= last == 0;
			last = (int)(vr % 10);
			vr /= 10;
			vp /= 10;
			vm /= 10;
			removed++;
		}
		if (vm_tz)
			while (vm % 10 == 0) {
				vr_tz &= last == 0;
				last = (int)(vr % 10);
				vr /= 10;
				vp /= 10;
				vm /= 10;
				removed++;
			}
		if (vr_tz && last == 5 && vr % 2 == 0)
			last = 4;	/* an exact tie: to even */
		output = vr + ((vr == vm && (!accept || !vm_tz)) || last >= 5);
	} else {
		roundup = 0;
		if (vp / 100 > vm / 100) {
			roundup = vr % 100 >= 50;
			vr /= 100;
			vp /= 100;
			vm /= 100;
			removed += 2;
		}
		while (vp / 10 > vm / 10) {
			roundup = vr % 10 >= 5;
			vr /= 10;
			vp /= 10;
			vm /= 10;
			removed++;
		}
		output = vr + (vr == vm || roundup);
	}

	n = (int)u64_digits(output, dig);
	*e10out = e10 + removed + n - 1;
	return trim_zeros(dig, (size_t)n);
}
#endif

/* Lay out dig[0..n-1] (leading digit at 10^e10) as num.h describes. */
size_t
num_layout(char *buf, int neg, const char *dig, size_t n, int e10)
{
	char rev[8];
	char *p = buf;
	size_t k;
	int i;

	assert(n >= 1 && n <= 20 && dig[0] != '0' && dig[n - 1] != '0');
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
	size_t n;
	int e10;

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
		n = u64_digits(u, dig);
		e10 = (int)n - 1;
		n = trim_zeros(dig, n);
	} else if (digits <= 0)
#ifdef __SIZEOF_INT128__
		n = ryu_digits(ax, dig, &e10);
#else
		n = shortest_digits(ax, dig, &e10);
#endif
	else
		n = trim_zeros(dig, round_digits(ax, digits, dig, &e10));
	return num_layout(buf, x < 0, dig, n, e10);
}
