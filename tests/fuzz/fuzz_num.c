/*
 * fuzz_num.c: libFuzzer target for cli/num.c.
 *
 * The input is tried as a number (num_parse on the raw bytes, which need
 * not be NUL-terminated: ASan catches any read past len), as a vector
 * (vec_parse on a NUL-terminated copy), and, when it reads, printed back
 * with num_format and parsed again: the shortest form must read back to
 * the same double (-0 prints as 0), every --digits form must parse at
 * all.  The first 8 bytes are also taken as the bits of a double, so that
 * num_format sees NaNs, infinities and subnormals the parser never makes.
 */
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "num.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

static void
roundtrip(double x)
{
	char buf[NUM_BUFSZ + 8], guard[8];
	double y;
	size_t n;
	int dg;

	memset(guard, 0x5a, sizeof guard);
	memset(buf + NUM_BUFSZ, 0x5a, 8);
	for (dg = -1; dg <= 18; dg++) {
		n = num_format(buf, x, dg);
		if (n >= NUM_BUFSZ || buf[n] != '\0' || strlen(buf) != n ||
		    memcmp(buf + NUM_BUFSZ, guard, 8) != 0)
			abort();
		if (isnan(x)) {
			if (strcmp(buf, "nan") != 0)
				abort();
			continue;
		}
		if (isinf(x)) {
			if (strcmp(buf, x > 0 ? "inf" : "-inf") != 0)
				abort();
			continue;
		}
		y = 0;
		/* A rounded form may overflow (1.8e308 at 1 digit) or be a
		   bad underflow: only the shortest one must read back. */
		if (num_parse(buf, n, &y) != NUM_OK) {
			if (dg <= 0)
				abort();
			continue;
		}
		if (dg <= 0 && !(y == x || (x == 0 && y == 0)))
			abort();
		if (dg <= 0 && x != 0 && memcmp(&x, &y, sizeof x) != 0)
			abort();
	}
}

int
LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	double x, v[3];
	char *s;
	int dim, st;
	uint64_t bits;

	/* Exactly size bytes, in their own allocation (overreads trap). */
	s = malloc(size ? size : 1);
	if (s == NULL)
		return 0;
	memcpy(s, data, size);
	x = 12345;
	st = num_parse(s, size, &x);
	if (st == NUM_OK) {
		if (!isfinite(x))
			abort();
		roundtrip(x);
	} else if (x != 12345)
		abort();		/* *out must be left alone */
	if (num_strerror(st) == NULL)
		abort();
	free(s);

	s = malloc(size + 1);
	if (s == NULL)
		return 0;
	memcpy(s, data, size);
	s[size] = '\0';
	v[0] = v[1] = v[2] = 7;
	dim = 9;
	st = vec_parse(s, v, &dim);
	if (st == NUM_OK) {
		if ((dim != 2 && dim != 3) || !isfinite(v[0]) ||
		    !isfinite(v[1]) || !isfinite(v[2]) ||
		    (dim == 2 && v[2] != 0))
			abort();
	} else if (dim != 9 || v[0] != 7 || v[1] != 7 || v[2] != 7)
		abort();
	free(s);

	if (size >= 8) {
		memcpy(&bits, data, 8);
		memcpy(&x, &bits, 8);
		roundtrip(x);
	}
	return 0;
}
