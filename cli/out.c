/*
 * out.c: buffered output with the --ascii transliteration and the one
 * number formatter shared by the text, brief and JSON printers.
 */
#include <errno.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <math.h>

#include "num.h"
#include "out.h"

static int ascii, digits, dim = 3, unbuffered;
/* where the output goes: stdout, or the memory stream of --latex
   (out_set_sink) */
static FILE *sink;

#define SINK (sink ? sink : stdout)

/*
 * Every write is checked: a write error (EPIPE when the reader has gone
 * and SIGPIPE is ignored, ENOSPC) ends the run at once instead of
 * leaving a batch run writing into the void forever.
 */
static void
write_failed(void)
{
	fprintf(stderr, "raycalc: write error: %s\n", strerror(errno));
	exit(2);
}

static void
put_c(int c)
{
	if (putc(c, SINK) == EOF)
		write_failed();
}

static void
put_s(const char *s)
{
	if (fputs(s, SINK) == EOF)
		write_failed();
}

/* UTF-8 symbols of the derivation and their ASCII spelling. */
static const struct {
	const char *u, *a;
} translit[] = {
	{ "√Δ", "sqrt(disc)" }, { "Δ", "disc" },
	{ "−", "-" }, { "·", "*" }, { "²", "^2" },
	{ "√", "sqrt" }, { "λ", "l" }, { "₁", "1" }, { "₂", "2" },
	{ "₃", "3" }, { "→", "->" }, { "×", "x" }, { "–", "-" },
	{ "≥", ">=" }, { "≤", "<=" }, { "∞", "inf" }, { "∓", "-+" },
	{ "±", "+-" }, { "≈", "~" }, { "⊥", "_perp" }, { "∈", "in" },
	{ "∉", "not in" }, { "≠", "!=" }, { "ŵ", "w^" }, { "⇒", "=>" },
	{ "✓", "ok" }, { "✗", "no" }, { "‖", "|" }, { "ö", "o" },
	{ "′", "'" }, { "\xcc\x82", "^" },	/* U+0302, the hat of d̂ */
	{ "α", "alpha" }, { "β", "beta" },	/* the quad's */
};

void
out_init(int a, int d)
{
	static char buf[1 << 16];

	ascii = a;
	digits = d;
	setvbuf(stdout, buf, _IOFBF, sizeof buf);
}

void
out_set_dim(int d)
{
	dim = d;
}

void
out_set_sink(FILE *f)
{
	sink = f;
}

int
out_dim(void)
{
	return dim;
}

void
out_raw(const char *s, size_t n)
{
	if (fwrite(s, 1, n, SINK) != n)
		write_failed();
}

void
out_c(int c)
{
	put_c(c);
}

/* The symbol at *s (a UTF-8 sequence) spelled in ASCII; *s moves past
   it.  An unlisted symbol is a '?'. */
static void
put_ascii(const char **s)
{
	size_t i, k;

	for (i = 0; i < sizeof translit / sizeof translit[0]; i++) {
		k = strlen(translit[i].u);
		if (strncmp(*s, translit[i].u, k) == 0) {
			put_s(translit[i].a);
			*s += k;
			return;
		}
	}
	put_c('?');
	(*s)++;
	while ((**s & 0xc0) == 0x80)
		(*s)++;
}

void
out_s(const char *s)
{
	size_t n;

	if (!ascii) {
		put_s(s);
		return;
	}
	while (*s) {
		for (n = 0; s[n] && !(s[n] & 0x80); n++)
			;
		out_raw(s, n);
		s += n;
		if (*s)
			put_ascii(&s);
	}
}

/*
 * The columns s takes as out_s prints it: a character a column, but a
 * combining accent (U+0300..U+036F: the hat of d̂) none; under --ascii
 * each symbol as long as its spelling.  The derivation's "=" columns
 * are aligned with it, so that they line up in both modes.
 */
size_t
out_width(const char *s)
{
	const unsigned char *u = (const unsigned char *)s;
	size_t w = 0, i, k;

	while (*u) {
		if (*u < 0x80) {
			w++;
			u++;
			continue;
		}
		if (ascii) {
			for (i = 0; i < sizeof translit / sizeof translit[0]; i++) {
				k = strlen(translit[i].u);
				if (strncmp((const char *)u, translit[i].u, k) == 0)
					break;
			}
			if (i < sizeof translit / sizeof translit[0]) {
				w += strlen(translit[i].a);
				u += k;
				continue;
			}
		}
		/* U+0300..U+036F are cc 80 .. cd af */
		if (!ascii && (u[0] == 0xcc || (u[0] == 0xcd && u[1] < 0xb0))) {
			u += 2;
			continue;
		}
		w++;
		u++;
		while ((*u & 0xc0) == 0x80)
			u++;
	}
	return w;
}

void
out_pad(const char *s, size_t width)
{
	size_t w = out_width(s);

	out_s(s);
	for (; w < width; w++)
		put_c(' ');
}

size_t
utf8_seq(const char *s)
{
	const unsigned char *u = (const unsigned char *)s;
	unsigned c = u[0];
	size_t k, i;

	if (c < 0x80)
		return c != 0;
	if (c < 0xc2 || c > 0xf4)	/* a continuation byte, or overlong */
		return 0;
	k = c < 0xe0 ? 2 : c < 0xf0 ? 3 : 4;
	for (i = 1; i < k; i++)
		if ((u[i] & 0xc0) != 0x80)
			return 0;
	/* overlong 3- and 4-byte forms, surrogates, beyond U+10FFFF */
	if ((c == 0xe0 && u[1] < 0xa0) || (c == 0xed && u[1] >= 0xa0) ||
	    (c == 0xf0 && u[1] < 0x90) || (c == 0xf4 && u[1] >= 0x90))
		return 0;
	return k;
}

size_t
ctl_seq(const char *s)
{
	unsigned char c = (unsigned char)s[0], c1 = (unsigned char)s[1];

	if ((c > 0 && c < 0x20) || c == 0x7f)
		return 1;
	return c == 0xc2 && c1 >= 0x80 && c1 < 0xa0 ? 2 : 0;
}

void
out_jstr(const char *s)
{
	static const char hex[] = "0123456789abcdef";
	char esc[6];
	size_t k;

	put_c('"');
	while (*s) {
		const char *run = s;
		unsigned char c;

		/* a run of printable ASCII that needs no escape: one write (a
		   JSON line is mostly such runs) */
		while ((unsigned char)*s >= 0x20 && (unsigned char)*s < 0x7f &&
		    *s != '"' && *s != '\\')
			s++;
		if (s > run)
			out_raw(run, (size_t)(s - run));
		if (*s == '\0')
			break;
		c = (unsigned char)*s;
		if (c == '"' || c == '\\') {
			esc[0] = '\\';
			esc[1] = (char)c;
			out_raw(esc, 2);
		} else if ((k = ctl_seq(s)) > 0) {
			/* C0, DEL and C1 as \u00XX: the code point's last byte */
			s += k - 1;
			c = (unsigned char)*s;
			memcpy(esc, "\\u00", 4);
			esc[4] = hex[c >> 4];
			esc[5] = hex[c & 15];
			out_raw(esc, 6);
		} else if ((k = utf8_seq(s)) == 0)
			/* JSON is UTF-8: a byte that is not becomes U+FFFD */
			out_raw("\\ufffd", 6);
		else {
			out_raw(s, k);
			s += k;
			continue;
		}
		s++;
	}
	put_c('"');
}

void
out_num(double x)
{
	char buf[NUM_BUFSZ];

	if (isinf(x)) {
		out_s(x > 0 ? "∞" : "−∞");
		return;
	}
	if (x == 0)
		x = 0;		/* -0 prints as 0 */
	out_raw(buf, num_format(buf, x, digits));
}

void
out_jnum(double x)
{
	char buf[NUM_BUFSZ];

	if (isnan(x))
		put_s("null");
	else if (isinf(x))
		put_s(x > 0 ? "\"inf\"" : "\"-inf\"");
	else {
		if (x == 0)
			x = 0;
		out_raw(buf, num_format(buf, x, digits));
	}
}

/*
 * An error bound with two significant digits, rounded up so that the
 * printed bound still holds: 1.1102e-16 prints as 1.2e-16.
 */
static void
out_bound(double x)
{
	char buf[NUM_BUFSZ];
	double p, m, y;

	if (!(x > 0) || isinf(x)) {
		out_num(x);
		return;
	}
	p = pow(10, floor(log10(x)) - 1);
	m = ceil(x / p);
	y = m * p;
	if (y < x)
		y = (m + 1) * p;
	out_raw(buf, num_format(buf, y, 2));
}

static void
out_vec(const double *v)
{
	int i;

	out_c('(');
	for (i = 0; i < dim; i++) {
		if (i)
			out_raw(", ", 2);
		out_num(v[i]);
	}
	out_c(')');
}

void
out_f(const char *fmt, ...)
{
	va_list ap;
	const char *p;
	char tmp[256];
	size_t n;
	double x;

	va_start(ap, fmt);
	while (*fmt) {
		p = strchr(fmt, '%');
		n = p ? (size_t)(p - fmt) : strlen(fmt);
		while (n > 0) {
			size_t k = n < sizeof tmp - 1 ? n : sizeof tmp - 1;

			memcpy(tmp, fmt, k);
			tmp[k] = '\0';
			out_s(tmp);
			fmt += k;
			n -= k;
		}
		if (!p)
			break;
		switch (p[1]) {
		case 's':
			out_s(va_arg(ap, const char *));
			break;
		case 'g':
			out_num(va_arg(ap, double));
			break;
		case 'p':
			x = va_arg(ap, double);
			if (x < 0)
				out_c('(');
			out_num(x);
			if (x < 0)
				out_c(')');
			break;
		case 'v':
			out_vec(va_arg(ap, const double *));
			break;
		case 'c':
			out_c(va_arg(ap, int));
			break;
		case 'e':
			out_bound(va_arg(ap, double));
			break;
		case 'd':
			n = (size_t)snprintf(tmp, sizeof tmp, "%d", va_arg(ap, int));
			out_raw(tmp, n);
			break;
		case '%':
			out_c('%');
			break;
		default:
			out_c('%');
			fmt = p + 1;
			continue;
		}
		fmt = p + 2;
	}
	va_end(ap);
}

int
out_finish(void)
{
	if (fflush(stdout) != 0 || ferror(stdout))
		return -1;
	return 0;
}

void
out_set_unbuffered(int on)
{
	unbuffered = on;
}

void
out_line_done(void)
{
	if ((unbuffered && fflush(stdout) != 0) || ferror(stdout))
		write_failed();
}
