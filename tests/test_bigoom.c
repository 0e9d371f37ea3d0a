/*
 * test_bigoom.c: every allocation of every cli/big.c operation failed in
 * turn.  Linked with a copy of big.c built with -DBIG_TEST_ALLOC, whose
 * allocator fails once big_test_alloc_left allocations have been made.
 *
 * For each operation, on fixed operands: run it once without a limit
 * (the reference state); then with the first allocation failing, then
 * the second, and so on until it succeeds.  Each failing run must
 * return BIG_ENOMEM, leave every big and rat well formed and the
 * operands that are not outputs unchanged, and crash nothing; the run
 * that succeeds must reach the reference state.  Leaks show under make
 * check (LeakSanitizer) and make valgrind.
 */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "big.h"
#include "check.h"

extern long big_test_alloc_left;

static big A, B, R, Q;
static rat RA, RB, RR, TT;
static char *S;
static double X;
static int C;

enum { oA = 1, oB = 2, oR = 4, oQ = 8, oRA = 16, oRB = 32, oRR = 64 };

/* Limbs in use within the allocation, no zero on top, no -0. */
static int
valid(const big *a)
{
	return a->n <= a->cap && (a->n == 0 || a->d[a->n - 1] != 0) &&
	    (a->n > 0 || a->neg == 0);
}

static int
valid_rat(const rat *a)
{
	return valid(&a->num) && valid(&a->den) && a->den.n > 0 &&
	    a->den.neg == 0;
}

/* The decimal of a, allocated without a limit, into buf. */
static void
show(char *buf, size_t n, const big *a)
{
	char *s = NULL;
	long keep = big_test_alloc_left;

	big_test_alloc_left = -1;
	if (big_to_dec(&s, a) == BIG_OK)
		snprintf(buf, n, "%s", s);
	else
		snprintf(buf, n, "(no memory)");
	free(s);
	big_test_alloc_left = keep;
}

/* The whole state as one string, in the order of the o* bits. */
static void
state(char *buf, size_t n, int mask)
{
	const big *v[10] = { &A, &B, &R, &Q, &RA.num, &RA.den, &RB.num,
		&RB.den, &RR.num, &RR.den };
	static const int bitof[10] = { oA, oB, oR, oQ, oRA, oRA, oRB, oRB,
		oRR, oRR };
	char one[1200];
	size_t len = 0;
	int i;

	buf[0] = '\0';
	for (i = 0; i < 10; i++) {
		if (!(bitof[i] & mask))
			continue;
		show(one, sizeof one, v[i]);
		len += (size_t)snprintf(buf + len, n - len, "%s ", one);
		if (len >= n)
			break;
	}
}

static void
seti(big *a, const char *s)
{
	(void)big_from_dec(a, s, strlen(s));
}

static int op_divmod_alias(void);
static int op_rat_copy(void);
static int op_rat_add25(void);
static int op_rat_add25_alias(void);
static int op_rat_mul25(void);
static int op_rat_dot(void);
static int op_rat_div25(void);
static int op_rat_axpy(void);
static int (*cur)(void);	/* the operation that setup prepares for */

/* Fixed operands of several limbs, so that every operation allocates
   more than once. */
static void
setup(void)
{
	big_test_alloc_left = -1;
	seti(&A, "-265613988875874769338781322035779626829233452653394495974"
	    "574961739092490901302182994384699044001");	/* -3^200 */
	seti(&B, "4953960343042323573376412309211433217");	/* 37 digits */
	seti(&R, "12345");
	seti(&Q, "-678");
	(void)rat_set_i64(&RA, -123456789012345678LL, 98765432109LL);
	(void)rat_set_i64(&RB, 31415926535897932LL, -2718281828459LL);
	(void)rat_set_i64(&RR, 1, 3);
	/* onto its operands, a quotient and remainder that fit them are
	   built on the stack (no allocation) below 65 limbs: A^8, 80 */
	/* rat_copy copies into the room its output has: give it more to
	   copy than RR holds, -3^200/B */
	if (cur == op_rat_copy)
		(void)rat_set_big(&RA, &A, &B);
	if (cur == op_rat_axpy)
		(void)rat_set_big(&TT, &A, &B);
	if (cur == op_divmod_alias)
		(void)(big_mul(&A, &A, &A) || big_mul(&A, &A, &A) ||
		    big_mul(&A, &A, &A));
	if (cur == op_rat_add25 || cur == op_rat_add25_alias ||
	    cur == op_rat_mul25 || cur == op_rat_dot || cur == op_rat_div25 ||
	    cur == op_rat_axpy) {
		(void)rat_from_dec(&RA, "-1234567.8901234567890125", 24);
		(void)rat_from_dec(&RB, "0.0031415926535897932384626", 26);
	}
	free(S);
	S = NULL;
}

static int op_copy(void) { return big_copy(&R, &A); }
static int op_set(void) { return big_set_i64(&R, INT64_MIN); }
static int op_neg(void) { return big_neg(&R, &A); }
static int op_add(void) { return big_add(&R, &A, &B); }
static int op_add_alias(void) { return big_add(&B, &A, &B); }
static int op_sub(void) { return big_sub(&R, &B, &A); }
static int op_mul(void) { return big_mul(&R, &A, &B); }
static int op_mul_alias(void) { return big_mul(&B, &A, &B); }
static int op_divmod(void) { return big_divmod(&Q, &R, &A, &B); }
static int op_divmod_alias(void) { return big_divmod(&A, &B, &A, &B); }
static int op_div1(void) { seti(&B, "7"); return big_divmod(&Q, &R, &A, &B); }
static int op_gcd(void) { return big_gcd(&R, &A, &B); }
static int op_shl(void) { return big_shl(&R, &A, 1000); }
static int op_shl_alias(void) { return big_shl(&A, &A, 77); }
static int op_shr(void) { return big_shr(&R, &A, 33); }
static int op_sqrt(void) { int e; B.neg = 0; return big_sqrt(&R, &e, &B); }
static int op_to_dec(void) { return big_to_dec(&S, &A); }
static int op_from_dec(void)
{
	static const char s[] = "-98765432109876543210987654321098765432109876";

	return big_from_dec(&R, s, sizeof s - 1);
}
static int op_from_double(void) { return big_from_double(&R, -0x1.23456789abcdp+700); }
static int op_rat_init(void) { rat_free(&RR); return rat_init(&RR); }
static int op_rat_copy(void) { return rat_copy(&RR, &RA); }
static int op_rat_set(void) { return rat_set_i64(&RR, -84, 36); }
static int op_rat_setbig(void) { return rat_set_big(&RR, &A, &B); }
static int op_rat_add(void) { return rat_add(&RR, &RA, &RB); }
static int op_rat_add_alias(void) { return rat_add(&RA, &RA, &RB); }
static int op_rat_sub(void) { return rat_sub(&RR, &RA, &RB); }
static int op_rat_mul(void) { return rat_mul(&RR, &RA, &RB); }
static int op_rat_div(void) { return rat_div(&RR, &RA, &RB); }
static int op_rat_cmp(void) { return rat_cmp(&C, &RA, &RB); }
static int op_rat_from_double(void) { return rat_from_double(&RR, 0x1.fedcba987654p-1060); }
static int op_rat_to_double(void) { return rat_to_double(&X, &RA); }
static int op_rat_from_dec(void)
{
	static const char s[] = "-12345.678901234567890123456789e-30";

	return rat_from_dec(&RR, s, sizeof s - 1);
}
static int op_rat_from_dec_big(void)
{
	static const char s[] = "6.02214076e23";

	return rat_from_dec(&RR, s, sizeof s - 1);
}
static int op_rat_from_dec_frac(void)
{
	static const char s[] = "-1.5e-3/7.25";

	return rat_from_dec(&RR, s, sizeof s - 1);
}
/* The 2^e2 5^e5 denominators' own path (big.h's d25): RA and RB are
   decimals for these (setup). */
static int op_rat_add25(void) { return rat_add(&RR, &RA, &RB); }
static int op_rat_add25_alias(void) { return rat_sub(&RA, &RA, &RB); }
static int op_rat_mul25(void) { return rat_mul(&RR, &RA, &RB); }
static int op_rat_div25(void) { return rat_div(&RR, &RA, &RB); }
/* o + t d with t = -3^200/B, o = RA, d = RB */
static int op_rat_axpy(void) { return rat_axpy(&RR, &RA, &TT, &RB); }
static int op_rat_dot(void)
{
	const rat *x[2] = { &RA, &RB }, *y[2] = { &RB, &RB };
	static const signed char ng[2] = { 0, 1 };

	return rat_dot(&RR, x, y, ng, 2);
}
static int op_rat_to_dec(void) { return rat_to_dec(&S, NULL, &RA, 30); }

static const struct {
	const char *name;
	int (*op)(void);
	int out;	/* what the operation writes */
} ops[] = {
	{ "big_copy", op_copy, oR },
	{ "big_set_i64", op_set, oR },
	{ "big_neg", op_neg, oR },
	{ "big_add", op_add, oR },
	{ "big_add in place", op_add_alias, oB },
	{ "big_sub", op_sub, oR },
	{ "big_mul", op_mul, oR },
	{ "big_mul in place", op_mul_alias, oB },
	{ "big_divmod", op_divmod, oQ | oR },
	{ "big_divmod onto its operands", op_divmod_alias, oA | oB },
	{ "big_divmod by one limb", op_div1, oQ | oR | oB },
	{ "big_gcd", op_gcd, oR },
	{ "big_shl", op_shl, oR },
	{ "big_shl in place", op_shl_alias, oA },
	{ "big_shr", op_shr, oR },
	{ "big_sqrt", op_sqrt, oR | oB },
	{ "big_to_dec", op_to_dec, 0 },
	{ "big_from_dec", op_from_dec, oR },
	{ "big_from_double", op_from_double, oR },
	{ "rat_init", op_rat_init, oRR },
	{ "rat_copy", op_rat_copy, oRR },
	{ "rat_set_i64", op_rat_set, oRR },
	{ "rat_set_big", op_rat_setbig, oRR },
	{ "rat_add", op_rat_add, oRR },
	{ "rat_add in place", op_rat_add_alias, oRA },
	{ "rat_sub", op_rat_sub, oRR },
	{ "rat_mul", op_rat_mul, oRR },
	{ "rat_add of decimals", op_rat_add25, oRR },
	{ "rat_sub of decimals in place", op_rat_add25_alias, oRA },
	{ "rat_mul of decimals", op_rat_mul25, oRR },
	{ "rat_dot of decimals", op_rat_dot, oRR },
	{ "rat_div of decimals", op_rat_div25, oRR },
	{ "rat_axpy of decimals", op_rat_axpy, oRR },
	{ "rat_div", op_rat_div, oRR },
	{ "rat_cmp", op_rat_cmp, 0 },
	{ "rat_from_double", op_rat_from_double, oRR },
	{ "rat_to_double", op_rat_to_double, 0 },
	{ "rat_from_dec", op_rat_from_dec, oRR },
	{ "rat_from_dec, positive exponent", op_rat_from_dec_big, oRR },
	{ "rat_from_dec p/q", op_rat_from_dec_frac, oRR },
	{ "rat_to_dec", op_rat_to_dec, 0 },
};

#define ALL (oA | oB | oR | oQ | oRA | oRB | oRR)

int
main(void)
{
	static char ref[16384], before[16384], after[16384], detail[512];
	char id[32], refs[2048], refx[64];
	size_t i;
	long k;
	int st, refst, good, fails, refc;

	big_init(&A);
	big_init(&B);
	big_init(&R);
	big_init(&Q);
	(void)rat_init(&RA);
	(void)rat_init(&RB);
	(void)rat_init(&RR);
	(void)rat_init(&TT);
	for (i = 0; i < sizeof ops / sizeof ops[0]; i++) {
		snprintf(id, sizeof id, "bigoom-1.%zu", i + 1);
		cur = ops[i].op;
		setup();
		refst = ops[i].op();
		state(ref, sizeof ref, ALL);
		snprintf(refs, sizeof refs, "%s", S ? S : "");
		snprintf(refx, sizeof refx, "%a", X);
		refc = C;
		good = refst != BIG_ENOMEM;
		snprintf(detail, sizeof detail, "reference run: status %d", refst);
		fails = 0;
		for (k = 0; good; k++) {
			setup();
			state(before, sizeof before, ALL & ~ops[i].out);
			big_test_alloc_left = k;
			st = ops[i].op();
			big_test_alloc_left = -1;
			if (st != BIG_ENOMEM) {
				state(after, sizeof after, ALL);
				good = st == refst && !strcmp(after, ref) &&
				    !strcmp(refs, S ? S : "") && refc == C;
				if (ops[i].op == op_rat_to_double) {
					char x[64];

					snprintf(x, sizeof x, "%a", X);
					good = good && !strcmp(x, refx);
				}
				snprintf(detail, sizeof detail, "allocation %ld "
				    "not failed: status %d (want %d), state %s",
				    k + 1, st, refst, good ? "as the reference" :
				    "differs from the reference");
				break;
			}
			fails++;
			state(after, sizeof after, ALL & ~ops[i].out);
			/* a failed rat_init leaves a rat only to be freed */
			good = valid(&A) && valid(&B) && valid(&R) && valid(&Q) &&
			    valid_rat(&RA) && valid_rat(&RB) &&
			    (ops[i].op == op_rat_init ? valid(&RR.num) &&
			    valid(&RR.den) : valid_rat(&RR)) &&
			    !strcmp(before, after);
			snprintf(detail, sizeof detail, "allocation %ld failed: %s",
			    k + 1, "an output is malformed or an input changed");
			if (k > 100000) {
				good = 0;
				snprintf(detail, sizeof detail, "runaway");
			}
		}
		{
			char what[128];

			snprintf(what, sizeof what, "%s: BIG_ENOMEM from each of "
			    "its %d allocations, nothing broken", ops[i].name,
			    fails);
			check_report(good && fails > 0, id, what, detail);
		}
	}
	big_free(&A);
	big_free(&B);
	big_free(&R);
	big_free(&Q);
	rat_free(&RA);
	rat_free(&RB);
	rat_free(&RR);
	rat_free(&TT);
	free(S);
	CHECK_EXIT();
}
