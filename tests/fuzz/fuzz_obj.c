/*
 * fuzz_obj.c: libFuzzer target for cli/obj.c, the Wavefront OBJ reader
 * of scenes.
 *
 * The input is split at newlines and each line handed to obj_line as
 * the scene code does (NUL-terminated, without its newline), until the
 * first error, then obj_end.  The limits are small (64 vertices, lines
 * of 128 bytes) so that they are reached often.  Every triangle must
 * name three vertices that were read, as counted (ntris) and named
 * (a NUL-terminated name of letters, digits, '_', '-' and '.'); the
 * counts must agree at the end; ASan and UBSan watch the rest.
 */
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "obj.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

#define MAXV	64
#define MAXLINE	128

static long ntris;

static int
tri(void *arg, const struct obj *o, const long *vi, char *err, size_t n)
{
	const char *s;
	int k;

	(void)arg;
	(void)err;
	(void)n;
	for (k = 0; k < 3; k++)
		if (vi[k] < 0 || vi[k] >= o->nv)
			abort();
	if (o->ntris != ++ntris)
		abort();
	for (s = o->name; *s; s++)
		if (!((*s >= 'a' && *s <= 'z') || (*s >= 'A' && *s <= 'Z') ||
		    (*s >= '0' && *s <= '9') || *s == '_' || *s == '-' ||
		    *s == '.'))
			abort();
	return 0;
}

int
LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	struct obj o;
	char err[512], *line;
	const uint8_t *p = data, *end = data + size, *nl;
	size_t len;
	long lineno = 0;
	int st = 0;

	ntris = 0;
	if (obj_init(&o, MAXV, MAXLINE, tri, NULL) != 0)
		abort();
	while (p < end && st == 0) {
		nl = memchr(p, '\n', (size_t)(end - p));
		len = (size_t)((nl ? nl : end) - p);
		lineno++;
		/* the scene's reader refuses longer lines and NUL bytes */
		if (len <= MAXLINE && memchr(p, '\0', len) == NULL) {
			if ((line = malloc(len + 1)) == NULL)
				abort();
			memcpy(line, p, len);
			line[len] = '\0';
			st = obj_line(&o, line, len, lineno, err, sizeof err);
			free(line);
		}
		p += len + (nl != NULL);
	}
	if (st == 0)
		st = obj_end(&o, err, sizeof err);
	if (o.nv > MAXV || o.ntris != ntris || (st != 0 && err[0] == '\0'))
		abort();
	obj_free(&o);
	return 0;
}
