/*
 * big.h: arbitrary-precision integers (big_*) and rationals (rat_*) for
 * the CLI's exact engine, where 128-bit fractions run out.
 *
 * Small on purpose, in the manner of mini-gmp: sign and magnitude, the
 * magnitude in 32-bit limbs (least significant first) with 64-bit
 * intermediates, schoolbook algorithms.  Fine for the few-hundred-digit
 * numbers of an exercise; quadratic, so not for millions of digits.
 *
 * Memory.  A big or rat owns its limbs; init it before use, free it
 * after.  Every function that may allocate returns a status: BIG_OK (0)
 * or BIG_ENOMEM, never aborting.  After BIG_ENOMEM the output holds some
 * valid value (unspecified) and can still be freed or reused; the inputs
 * that are not also the output are unchanged.  Outputs may alias inputs
 * (big_add(&a, &a, &b) is fine) unless a function says otherwise.
 * tests/test_bigoom.c fails every allocation of every function in turn.
 *
 * Preconditions (a nonzero divisor for big_divmod, a nonnegative
 * argument for big_sqrt, digits >= 1 for rat_to_dec) are assert()ed:
 * they are the caller's bugs, not the data's.  What the data can get
 * wrong (a zero denominator from the user, a bad decimal, a double that
 * overflows) is a status.  Arguments must have been initialized.
 */
#ifndef BIG_H
#define BIG_H

#include <stddef.h>
#include <stdint.h>

/* Status codes; BIG_OK is 0 so that "if (status)" means failure. */
enum big_status {
	BIG_OK = 0,
	BIG_ENOMEM = -1,	/* an allocation failed */
	BIG_ERANGE = -2,	/* ±inf in a conversion to double, or beyond
				   the decimal limits below */
	BIG_ESYNTAX = -3,	/* not a decimal number */
	BIG_EDOM = -4,		/* NaN or inf given; a non-integral double
				   to big_from_double */
	BIG_EZERODIV = -5	/* a rational with denominator zero */
};

/*
 * Limits of decimal input (rat_from_dec, big_from_dec), so that a short
 * text cannot ask for a number that takes minutes or gigabytes: at most
 * BIG_DEC_DIGITS significant digits (leading and trailing zeros do not
 * count) and a value M·10^E (M the significant digits as an integer)
 * with |E| <= BIG_DEC_EXP.  The exact decimal of every double (at most
 * 767 significant digits, E >= -1074) is well inside.
 */
#define BIG_DEC_DIGITS 20000
#define BIG_DEC_EXP 20000

/* An integer: sign and magnitude.  Zero is n == 0, neg == 0. */
typedef struct {
	uint32_t *d;	/* limbs, least significant first */
	size_t n;	/* limbs in use; d[n-1] != 0 when n > 0 */
	size_t cap;	/* limbs allocated */
	int neg;	/* 1 if negative */
} big;

/*
 * A rational num/den in lowest terms with den > 0 (zero is 0/1).
 *
 * d25 caches what the arithmetic below mostly meets: d25 = 1 says that
 * den = 2^e2 * 5^e5 exactly (e2, e5 >= 0), as for every typed decimal
 * and every double.  Sums and products of two such rationals are such
 * rationals again, reduced by stripping 2s and 5s instead of a gcd, so
 * they are computed without one.  d25 = 0 claims nothing (always safe:
 * a zero-initialized rat claims nothing).  Only big.c sets it, and
 * rat_set_zero and rat_init.
 */
typedef struct {
	big num;
	big den;
	int d25;	/* den == 2^e2 * 5^e5 is known */
	int e2, e5;
} rat;

/*
 * Results come first, as in mini-gmp: big_add(r, a, b) is r = a + b.
 * Unless "cannot fail" is said, each returns BIG_OK or BIG_ENOMEM, and
 * the other statuses where listed.
 */

/* Integers. */
void	big_init(big *a);		/* a = 0; allocates nothing */
void	big_free(big *a);		/* release; a = 0, reusable */
int	big_copy(big *r, const big *a);
int	big_set_i64(big *r, int64_t v);	/* INT64_MIN included */
int	big_neg(big *r, const big *a);
int	big_add(big *r, const big *a, const big *b);
int	big_sub(big *r, const big *a, const big *b);
int	big_mul(big *r, const big *a, const big *b);
/*
 * Truncating division, as C's / and %: q = a/b rounded toward zero and
 * rem = a - q·b, so rem has a's sign (or is 0) and |rem| < |b|.  q or
 * rem may be NULL, not both the same big.  b != 0 is a precondition.
 * Schoolbook (Knuth's algorithm D): O(len(a)·len(b)).
 */
int	big_divmod(big *q, big *rem, const big *a, const big *b);
/* r = gcd(|a|, |b|) >= 0; gcd(0, 0) = 0.  Lehmer's algorithm on 61-bit
   leading words, then binary in registers: quadratic, ~30 bits a pass. */
int	big_gcd(big *r, const big *a, const big *b);
/* -1, 0 or 1 as a <, =, > b (big_cmpabs: as |a| <, =, > |b|).  These
   and big_sign and big_bits cannot fail. */
int	big_cmp(const big *a, const big *b);
int	big_cmpabs(const big *a, const big *b);
int	big_sign(const big *a);		/* -1, 0 or 1 */
/* Bits of |a|: 2^(bits-1) <= |a| < 2^bits; 0 for a = 0.  Inline (the
   exact engine asks it of every operand and result, for the size
   limit), with the instruction under GCC and Clang. */
static inline size_t
big_bits(const big *a)
{
	uint32_t x;
	size_t n = 32;

	if (a->n == 0)
		return 0;
	x = a->d[a->n - 1];
#if defined(__GNUC__) || defined(__clang__)
	n -= (size_t)(__builtin_clz(x) - (int)(8 * sizeof(unsigned) - 32));
#else
	while (!(x & 0x80000000u)) {
		x <<= 1;
		n--;
	}
#endif
	return (a->n - 1) * 32 + n;
}
/* a ~ m 2^*e from its top three limbs (64 bits and more, no allocation):
   m, a long double of a's sign; a guess for filters and searches. */
long double big_top_ld(const big *a, long *e);
/* r = a·2^bits; r = a/2^bits truncated toward zero (the magnitude is
   shifted, the sign kept: -5 >> 1 is -2), as big_divmod would give. */
int	big_shl(big *r, const big *a, size_t bits);
int	big_shr(big *r, const big *a, size_t bits);
/* r = 2^e2 5^e5 (e2, e5 >= 0, a precondition), in r's own storage. */
int	big_set_pow25(big *r, long e2, long e5);
/* |a| mod m, and |a| = floor(|a|/m) in place returning |a| mod m (the
   sign kept; 0 stays 0): for trial division by small numbers, one pass
   over the limbs.  m >= 1 is a precondition; neither can fail. */
uint32_t big_rem_u32(const big *a, uint32_t m);
uint32_t big_div_u32(big *a, uint32_t m);
/* r = floor(sqrt(a)) for a >= 0 (a precondition); *exact (unless NULL)
   = 1 when a is a perfect square, else 0. */
int	big_sqrt(big *r, int *exact, const big *a);
/* *s = a in decimal ("-123", "0"): a NUL-terminated string from
   malloc, which the caller frees. */
int	big_to_dec(char **s, const big *a);
/* The same decimal into buf (size bytes, NUL-terminated, cut short if
   it must); returns its whole length, as snprintf does, or (size_t)-1
   when out of memory (only for a of more than 64 limbs). */
size_t	big_to_dec_buf(char *buf, size_t size, const big *a);
/*
 * r = the integer s[0..len-1]: [+-]digit+, the whole of it (s need not
 * be NUL-terminated).  BIG_ESYNTAX for anything else; BIG_ERANGE beyond
 * BIG_DEC_DIGITS digits.  r is unchanged on an error.
 */
int	big_from_dec(big *r, const char *s, size_t len);
/* r = x exactly, for a finite integral double (-0 gives 0); BIG_EDOM,
   r unchanged, for NaN, ±inf or a non-integer. */
int	big_from_double(big *r, double x);
/*
 * *x = a rounded to the nearest double, ties to even.  BIG_ERANGE with
 * *x = ±inf when |a| rounds to 2^1024 or beyond (|a| >= 2^1024 - 2^970).
 * Cannot fail otherwise.
 */
int	big_to_double(double *x, const big *a);

/* Rationals: every result is in lowest terms with den > 0. */
int	rat_init(rat *a);		/* a = 0/1; rat_free-able even
					   after BIG_ENOMEM */
void	rat_free(rat *a);
/* a = 0/1 in a's own storage (kept for reuse); a must be valid or just
   rat_init-ed.  Cannot fail. */
void	rat_set_zero(rat *a);
int	rat_copy(rat *r, const rat *a);
/* r = num/den reduced; BIG_EZERODIV, r unchanged, if den == 0. */
int	rat_set_i64(rat *r, int64_t num, int64_t den);
int	rat_set_big(rat *r, const big *num, const big *den);
int	rat_add(rat *r, const rat *a, const rat *b);
int	rat_sub(rat *r, const rat *a, const rat *b);
int	rat_mul(rat *r, const rat *a, const rat *b);
/* r = a/b; BIG_EZERODIV, r unchanged, if b == 0. */
int	rat_div(rat *r, const rat *a, const rat *b);
/*
 * r = sum of (neg[i] ? -1 : 1)·x[i]·y[i] for i < n (n >= 1; neg may be
 * NULL: all +), the dot products and 2x2 determinants of the exact
 * engine, over one common denominator and reduced once.  Only for
 * operands with d25 denominators: BIG_EDOM, r unchanged, when one has
 * not (the caller then adds the products itself).  r must not be an
 * operand.
 */
int	rat_dot(rat *r, const rat *const x[], const rat *const y[],
	    const signed char neg[], int n);
/* r = o + t·d (a point of a ray), reduced by one gcd: for o and d with
   d25 denominators, t any; BIG_EDOM, r unchanged, otherwise.  r must
   not be an operand. */
int	rat_axpy(rat *r, const rat *o, const rat *t, const rat *d);
/* *c = -1, 0 or 1 as a <, =, > b; a status, as the cross products
   are allocated (not when the signs decide). */
int	rat_cmp(int *c, const rat *a, const rat *b);
int	rat_sign(const rat *a);		/* -1, 0 or 1; cannot fail */
/* r = x exactly (every finite double is m·2^e): 0.1 gives
   3602879701896397/2^55; subnormals too; -0 gives 0.  BIG_EDOM, r
   unchanged, for NaN or ±inf. */
int	rat_from_double(rat *r, double x);
/*
 * *x = a correctly rounded (to nearest, ties to even) from its exact
 * value, results in the subnormal range and those that round to zero
 * included (a tiny negative a gives -0.0).  BIG_ERANGE with *x = ±inf
 * when |a| rounds to 2^1024 or beyond.
 */
int	rat_to_double(double *x, const rat *a);
/*
 * r = the number s[0..len-1] exactly, the whole of it (s need not be
 * NUL-terminated), in the syntax of num_parse (num.h):
 *	number   = decimal | decimal "/" decimal
 *	decimal  = [sign] mantissa [("e" | "E") [sign] digit+]
 *	mantissa = digit+ ["." digit*] | "." digit+
 * so "0.1" is 1/10, "-1.5e-3" -3/2000, "1e-323" 1/10^323, "1/3" 1/3.
 * BIG_ESYNTAX for anything else (spaces, inf, nan, hex); BIG_ERANGE
 * beyond BIG_DEC_DIGITS or BIG_DEC_EXP ("1e999999999"), decided from
 * the text before any big number is built; BIG_EZERODIV for p/0.  r is
 * unchanged after those three; after BIG_ENOMEM it holds some valid
 * value, as everywhere (a plain decimal is built in r's own storage).
 */
int	rat_from_dec(rat *r, const char *s, size_t len);
/*
 * *s = a rounded to `digits` (>= 1, a precondition) significant decimal
 * digits, half to even on the exact value, written as printf's "%.*g"
 * writes a double: positional when the rounded value's decimal exponent
 * x is -4 <= x < digits, else d.ddde±xx (two exponent digits at least);
 * trailing zeros dropped; zero is "0".  So 1/8 to 2 digits is "0.12",
 * 3/8 "0.38", 10^100 to 3 "1e+100".  *exact (unless NULL) = 1 when the
 * string is a's value exactly.  The string is from malloc; the caller
 * frees it.
 */
int	rat_to_dec(char **s, int *exact, const rat *a, int digits);

#endif
