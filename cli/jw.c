/*
 * jw.c: the JSON writer (jw.h).
 */
#include <assert.h>
#include <stdio.h>
#include <string.h>

#include "jw.h"
#include "out.h"

void
jw_init(struct jw *w, int spaced)
{
	assert(w != NULL);
	memset(w, 0, sizeof *w);
	w->spaced = spaced;
}

/* Before a member: the comma after the one before it, unless the member
   is the value of the key just written. */
static void
sep(struct jw *w)
{
	if (w->keyed) {
		w->keyed = 0;
		return;
	}
	if (w->depth == 0)
		return;
	if (w->any[w->depth - 1])
		out_raw(w->spaced && !w->brk ? ", " : ",", w->spaced &&
		    !w->brk ? 2 : 1);
	if (w->brk)
		out_c('\n');
	w->brk = 0;
	w->any[w->depth - 1] = 1;
}

/*
 * sep's bytes (at most 3) into b instead, their count returned, for
 * jw_prefix: the same decisions as sep, which writes its own at once
 * (the path of every other member, kept as it was).
 */
static size_t
sep_buf(struct jw *w, char *b)
{
	size_t n = 0;

	if (w->keyed) {
		w->keyed = 0;
		return 0;
	}
	if (w->depth == 0)
		return 0;
	if (w->any[w->depth - 1]) {
		b[n++] = ',';
		if (w->spaced && !w->brk)
			b[n++] = ' ';
	}
	if (w->brk)
		b[n++] = '\n';
	w->brk = 0;
	w->any[w->depth - 1] = 1;
	return n;
}

/* jw_key's "key": (": " when spaced) into b, which has room for it
   (JW_KEY_MAX + 4 bytes), for jw_prefix. */
static size_t
key_buf(const struct jw *w, const char *key, char *b)
{
	size_t n;

	b[0] = '"';
	for (n = 0; key[n]; n++) {
		assert(n < JW_KEY_MAX);
		assert(key[n] != '"' && key[n] != '\\' &&
		    (unsigned char)key[n] >= 0x20 && (unsigned char)key[n] < 0x7f);
		b[n + 1] = key[n];
	}
	b[++n] = '"';
	b[++n] = ':';
	if (w->spaced)
		b[++n] = ' ';
	return n + 1;
}

void
jw_key(struct jw *w, const char *key)
{
	char b[JW_KEY_MAX + 4];

	assert(w != NULL && key != NULL && !w->keyed);
	assert(w->depth > 0 && w->open[w->depth - 1] == '{');
	sep(w);
	/* a key is one of the program's own names (a JSON key or an OBJ
	   statement's kind): written as it is, no escape needed, in one
	   write with its quotes and colon */
	out_raw(b, key_buf(w, key, b));
	w->keyed = 1;
}

size_t
jw_prefix(struct jw *w, const char *key, char *b)
{
	size_t n;

	assert(w != NULL);
	if (key == NULL) {
		/* as member(): only an array takes a value without a key */
		assert(w->keyed || w->depth == 0 ||
		    w->open[w->depth - 1] == '[');
		return sep_buf(w, b);
	}
	assert(!w->keyed && w->depth > 0 && w->open[w->depth - 1] == '{');
	n = sep_buf(w, b);
	return n + key_buf(w, key, b + n);
}

/* The key, or the separator of an array's element. */
static void
member(struct jw *w, const char *key)
{
	assert(w != NULL);
	if (key) {
		jw_key(w, key);
		w->keyed = 0;	/* its value follows, here */
	} else {
		/* only an array takes a value without a key */
		assert(w->keyed || w->depth == 0 ||
		    w->open[w->depth - 1] == '[');
		sep(w);
	}
}

void
jw_open(struct jw *w, const char *key, int c)
{
	assert(c == '{' || c == '[');
	member(w, key);
	assert(w->depth < JW_DEPTH);
	out_c(c);
	w->open[w->depth] = (char)c;
	w->any[w->depth++] = 0;
}

void
jw_close(struct jw *w)
{
	assert(w != NULL && w->depth > 0 && !w->keyed);
	if (w->brk)
		out_c('\n');
	w->brk = 0;
	w->depth--;
	out_c(w->open[w->depth] == '{' ? '}' : ']');
}

void
jw_num(struct jw *w, const char *key, double x)
{
	member(w, key);
	out_jnum(x);
}

void
jw_int(struct jw *w, const char *key, long x)
{
	char b[24], *p = b + sizeof b;
	/* the magnitude as unsigned: -LONG_MIN overflows a long */
	unsigned long u = x < 0 ? 0UL - (unsigned long)x : (unsigned long)x;

	member(w, key);
	do
		*--p = (char)('0' + u % 10);
	while ((u /= 10) != 0);
	if (x < 0)
		*--p = '-';
	out_raw(p, (size_t)(b + sizeof b - p));
}

void
jw_bool(struct jw *w, const char *key, int b)
{
	member(w, key);
	out_raw(b ? "true" : "false", b ? 4 : 5);
}

void
jw_str(struct jw *w, const char *key, const char *s)
{
	member(w, key);
	out_jstr(s);
}

void
jw_null(struct jw *w, const char *key)
{
	member(w, key);
	out_raw("null", 4);
}

/* With its separator and key in one write when short (the exact values'
   numbers and words, json.c), as jw_prefix tells them. */
void
jw_raw(struct jw *w, const char *key, const char *v, size_t n)
{
	char b[JW_PREFIX_MAX + 32];
	size_t p;

	if (n > 32) {
		member(w, key);
		out_raw(v, n);
		return;
	}
	p = jw_prefix(w, key, b);
	memcpy(b + p, v, n);
	out_raw(b, p + n);
}

void
jw_break(struct jw *w)
{
	assert(w != NULL);
	w->brk = 1;
}
