/*
 * jw.h: the one JSON writer of every mode: a single exercise's object
 * (json.c), batch mode's JSON Lines, a scene's answer (scene.c) and the
 * bench's document (bench.c).
 *
 * A struct jw is one document being written.  It remembers, for each
 * object or array still open, whether a member has been written, so the
 * commas come out right wherever the members are written from; a key
 * makes the next value that key's.  Keys and strings are escaped
 * (out_jstr), numbers are the shortest round-trip form or --digits
 * (out_jnum: infinities are the strings "inf" and "-inf", NaN null).
 * Everything goes through out.h, so a write error is noticed as for
 * any other output.
 */
#ifndef JW_H
#define JW_H

#include <stddef.h>

#define JW_DEPTH 16		/* objects and arrays open at once */
#define JW_KEY_MAX 60		/* bytes of a key at most (as jw_key takes) */
/* Bytes of jw_prefix at most: a separator, a key, its quotes, ": ". */
#define JW_PREFIX_MAX (JW_KEY_MAX + 8)

struct jw {
	int depth;			/* open objects and arrays */
	int keyed;			/* a key was written, its value is next */
	int spaced;			/* ", " and ": " (the bench), else "," ":" */
	int brk;			/* the next separator ends the line */
	char open[JW_DEPTH];		/* '{' or '[' at each depth */
	unsigned char any[JW_DEPTH];	/* a member was written there */
};

/* A new document: compact (spaced 0, the JSON Lines of every mode) or
   spaced for reading (the bench). */
void	jw_init(struct jw *w, int spaced);
/* "KEY": in the open object; the next value written is its value. */
void	jw_key(struct jw *w, const char *key);
/*
 * Open an object ('{') or an array ('['), as the value of key (NULL: an
 * array's element, or the document itself), and close the innermost one.
 */
void	jw_open(struct jw *w, const char *key, int c);
void	jw_close(struct jw *w);
/* A member: "key": value in an object, or an array's element (key NULL,
   or the value of a key just written). */
void	jw_num(struct jw *w, const char *key, double x);
void	jw_int(struct jw *w, const char *key, long x);
void	jw_bool(struct jw *w, const char *key, int b);
void	jw_str(struct jw *w, const char *key, const char *s);
void	jw_null(struct jw *w, const char *key);
/* A value already in JSON form (n bytes): a number formatted to the
   bench's digits, an exact value's string. */
void	jw_raw(struct jw *w, const char *key, const char *v, size_t n);
/*
 * What jw_raw(w, key, v, n) writes before v, into b (JW_PREFIX_MAX
 * bytes), its length returned, the state changed as if it had been
 * written: the caller writes b and v in one out_raw, as the exact
 * values' strings are (json.c).
 */
size_t	jw_prefix(struct jw *w, const char *key, char *b);
/* Start the next member on a new line (the bench's document). */
void	jw_break(struct jw *w);

#endif
