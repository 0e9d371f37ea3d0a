/*
 * scene_io.h: the scene and ray reader of the scene benchmark's two
 * helper programs (tests/brute_scene.c, tests/bench_embree.c): the lines
 * that tests/bench_scene.sh writes, "sphere c=X,Y,Z r=R" and "triangle
 * A=X,Y,Z B=X,Y,Z C=X,Y,Z", and rays "o=X,Y,Z d=X,Y,Z", read with
 * strtod.  Not raycalc's reader on purpose: the checks are independent
 * of it.  A header of static functions, as both programs are one file.
 */
#ifndef SCENE_IO_H
#define SCENE_IO_H

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

struct sprim {
	int kind;		/* 's' sphere, 't' triangle */
	int line;		/* 1-based line in the scene file */
	double v[9];		/* sphere: c, r; triangle: A, B, C */
};

struct sray {
	double o[3], d[3];
};

/* n numbers after "key=" in s, separated by commas; 0 or -1. */
static int
sio_vec(const char *s, const char *key, double *v, int n)
{
	const char *p = strstr(s, key);
	char *end;
	int i;

	if (p == NULL)
		return -1;
	p += strlen(key);
	for (i = 0; i < n; i++) {
		v[i] = strtod(p, &end);
		if (end == p)
			return -1;
		p = end;
		if (i + 1 < n) {
			if (*p != ',')
				return -1;
			p++;
		}
	}
	return 0;
}

static void *
sio_grow(void *a, size_t *cap, size_t n, size_t size)
{
	if (n < *cap)
		return a;
	*cap = *cap ? 2 * *cap : 1024;
	if ((a = realloc(a, *cap * size)) == NULL) {
		fprintf(stderr, "scene_io: out of memory\n");
		exit(2);
	}
	return a;
}

/* The primitives of FILE (spheres and triangles; other lines skipped). */
static struct sprim *
sio_scene(const char *file, size_t *np)
{
	static char line[4096];
	struct sprim *p = NULL;
	size_t n = 0, cap = 0;
	FILE *fp = fopen(file, "r");
	int ln = 0, bad;

	if (fp == NULL) {
		perror(file);
		exit(2);
	}
	while (fgets(line, sizeof line, fp)) {
		ln++;
		bad = 0;
		p = sio_grow(p, &cap, n, sizeof *p);
		if (strncmp(line, "sphere ", 7) == 0) {
			p[n].kind = 's';
			bad = sio_vec(line, "c=", p[n].v, 3) ||
			    sio_vec(line, "r=", p[n].v + 3, 1);
		} else if (strncmp(line, "triangle ", 9) == 0) {
			p[n].kind = 't';
			bad = sio_vec(line, "A=", p[n].v, 3) ||
			    sio_vec(line, "B=", p[n].v + 3, 3) ||
			    sio_vec(line, "C=", p[n].v + 6, 3);
		} else
			continue;
		if (bad) {
			fprintf(stderr, "%s:%d: not read\n", file, ln);
			exit(2);
		}
		p[n++].line = ln;
	}
	fclose(fp);
	*np = n;
	return p;
}

/* The rays of FILE, at most max of them. */
static struct sray *
sio_rays(const char *file, size_t max, size_t *nr)
{
	static char line[4096];
	struct sray *r = NULL;
	size_t n = 0, cap = 0;
	FILE *fp = fopen(file, "r");

	if (fp == NULL) {
		perror(file);
		exit(2);
	}
	while (n < max && fgets(line, sizeof line, fp)) {
		r = sio_grow(r, &cap, n, sizeof *r);
		if (sio_vec(line, "o=", r[n].o, 3) ||
		    sio_vec(line, "d=", r[n].d, 3)) {
			fprintf(stderr, "%s: ray %zu not read\n", file, n + 1);
			exit(2);
		}
		n++;
	}
	fclose(fp);
	*nr = n;
	return r;
}

#endif
