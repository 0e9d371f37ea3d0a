/*
 * latex.c: --latex, the derivation as a LaTeX fragment (amsmath only).
 *
 * The text printer (show.c, through out.c) runs into a memory stream,
 * and each of its lines is transliterated into one row of an align*
 * block: one block for the exercise, one for each numbered step, one
 * for the closing lines.  So the LaTeX has the text's steps and numbers
 * by construction, for every primitive and method, with nothing to keep
 * in step when a derivation changes; only the notation is new:
 *
 *	words of prose		\text{...}
 *	a/b, k√m/n, √m		\frac{a}{b}, \frac{k\sqrt{m}}{n}, \sqrt{m}
 *	1.5e-30			1.5\times 10^{-30}
 *	(x, y, z) of numbers	a pmatrix column vector
 *	· × − ≤ ≥ → ⇒ ∓ ± ≈ ≠ ∈ ∉ ∞ Δ λ α β
 *				\cdot \times - \le \ge \rightarrow ...
 *	² ₁,₂ ⊥ n̂ ŵ		^2 _{1,2} ^{\perp} \hat{n} \hat{w}
 *	t_near, t_at_min	t_{\mathrm{near}}, t_{\mathrm{at\_min}}
 *	sign( max( min( det	\operatorname{sign} \max \min \det
 *	min, max otherwise	\mathrm{min}, \mathrm{max} (the box's)
 *	two or more blanks	\quad (the text's column gaps)
 *
 * A word is prose when it has two letters or more and a lower-case one
 * (the, ray, disk's), and is not one of the functions above; names of
 * the derivation are one letter (t, d, n̂), upper case (AB, N, E1) or
 * carry a subscript, prime or hat (t_near, c′).  The one-letter "a" is
 * prose between two words of prose ("as for a triangle").
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "latex.h"
#include "out.h"

/* A growable string. */
struct sb {
	char *s;
	size_t n, cap;
};

static void
oom(void)
{
	fputs("raycalc: --latex: out of memory\n", stderr);
	exit(2);
}

static void
sb_add(struct sb *b, const char *s, size_t n)
{
	char *t;
	size_t cap;

	if (b->n + n + 1 > b->cap) {
		cap = b->cap ? b->cap : 64;
		while (cap < b->n + n + 1)
			cap *= 2;
		if ((t = realloc(b->s, cap)) == NULL)
			oom();
		b->s = t;
		b->cap = cap;
	}
	memcpy(b->s + b->n, s, n);
	b->n += n;
	b->s[b->n] = '\0';
}

static void
sb_puts(struct sb *b, const char *s)
{
	sb_add(b, s, strlen(s));
}

static int
is_letter(int c)
{
	return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z');
}

static int
is_digit(int c)
{
	return c >= '0' && c <= '9';
}

static int
starts(const char *s, const char *p)
{
	return strncmp(s, p, strlen(p)) == 0;
}

/* The symbols of the derivation in math mode (a control word ends in a
   blank, so that a letter after it stays a letter). */
static const struct {
	const char *u, *tex;
} msym[] = {
	{ "·", "\\cdot " }, { "−", "-" }, { "×", "\\times " },
	{ "≤", "\\le " }, { "≥", "\\ge " }, { "→", "\\rightarrow " },
	{ "⇒", "\\Rightarrow " }, { "∓", "\\mp " }, { "±", "\\pm " },
	{ "Δ", "\\Delta " }, { "λ", "\\lambda " }, { "α", "\\alpha " },
	{ "β", "\\beta " }, { "∞", "\\infty " }, { "≈", "\\approx " },
	{ "≠", "\\ne " }, { "∈", "\\in " }, { "∉", "\\notin " },
	{ "⊥", "^{\\perp}" }, { "‖", "\\|" }, { "²", "^2" }, { "′", "'" },
	/* amsmath has no check mark: the words, as --ascii has them */
	{ "✓", "\\ \\text{yes}" }, { "✗", "\\ \\text{no}" },
	{ "–", "\\text{--}" },
};

/* Words of the derivation that are functions or names, not prose: a
   function (fn) when a parenthesis follows, max(t_near); else a name,
   the box's min and max. */
static const struct {
	const char *w, *tex;
	int fn;
} mword[] = {
	{ "sign", "\\operatorname{sign}", 1 }, { "max", "\\max ", 1 },
	{ "min", "\\min ", 1 }, { "det", "\\det ", 0 },
	{ "tmin", "t_{\\min}", 0 }, { "tmax", "t_{\\max}", 0 },
};

#define NELEM(a) (sizeof (a) / sizeof (a)[0])

/* ------------------------------------------------------------------ */
/* Words */

/*
 * The length of the word at s: letters, then letters, digits, '_',
 * primes (' and ′) and hats (U+0302; ŵ); a '-' or '–' between letters
 * (edge-on, ray–sphere); ö (Möller).  0 when s starts none.
 */
static size_t
word_len(const char *s)
{
	size_t i = 0;

	for (;;) {
		unsigned char c = (unsigned char)s[i];

		if (is_letter(c) || (i > 0 && (is_digit(c) || c == '_' ||
		    c == '\''))) {
			i++;
		} else if (starts(s + i, "ŵ") || starts(s + i, "ö") ||
		    (i > 0 && starts(s + i, "\xcc\x82"))) {
			i += 2;
		} else if (i > 0 && starts(s + i, "′")) {
			i += 3;
		} else if (i > 0 && is_letter((unsigned char)s[i - 1]) &&
		    c == '-' && is_letter((unsigned char)s[i + 1])) {
			i++;
		} else if (i > 0 && is_letter((unsigned char)s[i - 1]) &&
		    starts(s + i, "–") && is_letter((unsigned char)s[i + 3])) {
			i += 3;
		} else
			return i;
	}
}

/* Prose: two letters or more, one of them lower case, nothing but
   letters (and a possessive 's or '), not a function's name. */
static int
is_prose(const char *w, size_t n)
{
	size_t i, letters = 0, lower = 0;

	if (n > 2 && w[n - 2] == '\'' && w[n - 1] == 's')
		n -= 2;
	else if (n > 2 && w[n - 1] == '\'')
		n--;
	for (i = 0; i < NELEM(mword); i++)
		if (strlen(mword[i].w) == n && strncmp(w, mword[i].w, n) == 0)
			return 0;
	for (i = 0; i < n; i++) {
		unsigned char c = (unsigned char)w[i];

		if (starts(w + i, "ö") || starts(w + i, "–")) {
			letters++;
			lower++;
			i += c == 0xc3 ? 1 : 2;
		} else if (is_letter(c)) {
			letters++;
			lower += c >= 'a';
		} else if (c != '-')
			return 0;
	}
	return letters >= 2 && lower > 0;
}

/* w[0..n) in \mathrm{}, '_' escaped. */
static void
mathrm(struct sb *b, const char *w, size_t n)
{
	size_t i;

	sb_puts(b, "\\mathrm{");
	for (i = 0; i < n; i++)
		if (w[i] == '_')
			sb_puts(b, "\\_");
		else
			sb_add(b, w + i, 1);
	sb_puts(b, "}");
}

/* A name of the derivation: t, n̂, ŵ, c′, AB, E1, t_near, inv_det;
   call: a parenthesis follows. */
static void
math_word(struct sb *b, const char *w, size_t n, int call)
{
	size_t i, base, primes = 0;

	for (i = 0; i < NELEM(mword); i++)
		if (strlen(mword[i].w) == n && strncmp(w, mword[i].w, n) == 0 &&
		    (call || !mword[i].fn)) {
			sb_puts(b, mword[i].tex);
			return;
		}
	for (;;) {
		if (n > 0 && w[n - 1] == '\'')
			n--;
		else if (n >= 3 && starts(w + n - 3, "′"))
			n -= 3;
		else
			break;
		primes++;
	}
	for (base = 0; base < n && w[base] != '_'; base++)
		;
	if (base == 1)
		sb_add(b, w, 1);
	else if (base == 3 && starts(w + 1, "\xcc\x82")) {
		sb_puts(b, "\\hat{");
		sb_add(b, w, 1);
		sb_puts(b, "}");
	} else if (base == 2 && starts(w, "ŵ"))
		sb_puts(b, "\\hat{w}");
	else {
		int upper = 1;

		for (i = 0; i < base; i++)
			if (!(w[i] >= 'A' && w[i] <= 'Z') && !is_digit(w[i]))
				upper = 0;
		if (!upper) {
			/* inv_det: one name of several letters */
			mathrm(b, w, n);
			base = n;
		} else
			sb_add(b, w, base);
	}
	if (base + 1 < n) {
		if (n - base - 1 == 1) {
			sb_puts(b, "_{");
			sb_add(b, w + base + 1, 1);
			sb_puts(b, "}");
		} else {
			sb_puts(b, "_{");
			mathrm(b, w + base + 1, n - base - 1);
			sb_puts(b, "}");
		}
	}
	while (primes-- > 0)
		sb_puts(b, "'");
}

/* ------------------------------------------------------------------ */
/* Numbers */

static size_t
digits(const char *s)
{
	size_t i = 0;

	while (is_digit((unsigned char)s[i]))
		i++;
	return i;
}

/*
 * The number at s, as the text prints it: [-]M[.F][eX] (shortest round
 * trip, --digits; the header's as typed), a fraction p/q, and the exact
 * forms k√m, k√m/q, √m/q (exact.c).  0 when s starts none.
 */
static size_t
number(struct sb *b, const char *s)
{
	struct sb num = { NULL, 0, 0 };
	size_t i = 0, m, k;
	int neg = 0;

	if (s[0] == '-') {
		neg = 1;
		i++;
	}
	m = digits(s + i);
	if (m > 0) {
		sb_add(&num, s + i, m);
		i += m;
		if (s[i] == '.' && is_digit((unsigned char)s[i + 1])) {
			k = 1 + digits(s + i + 1);
			sb_add(&num, s + i, k);
			i += k;
		}
		/* (the header echoes a number as typed: 1E3 too) */
		if ((s[i] == 'e' || s[i] == 'E') &&
		    (is_digit((unsigned char)s[i + 1]) ||
		    ((s[i + 1] == '-' || s[i + 1] == '+') &&
		    is_digit((unsigned char)s[i + 2])))) {
			char buf[32];

			snprintf(buf, sizeof buf, "\\times 10^{%ld}",
			    strtol(s + i + 1, NULL, 10));
			sb_puts(&num, buf);
			i += 1 + (s[i + 1] == '-' || s[i + 1] == '+');
			i += digits(s + i);
		}
	}
	if (starts(s + i, "√") && is_digit((unsigned char)s[i + 3])) {
		k = digits(s + i + 3);
		sb_puts(&num, "\\sqrt{");
		sb_add(&num, s + i + 3, k);
		sb_puts(&num, "}");
		i += 3 + k;
	} else if (m == 0) {
		free(num.s);
		return 0;
	}
	if (neg)
		sb_puts(b, "-");
	if (s[i] == '/' && is_digit((unsigned char)s[i + 1])) {
		k = digits(s + i + 1);
		sb_puts(b, "\\frac{");
		sb_puts(b, num.s);
		sb_puts(b, "}{");
		sb_add(b, s + i + 1, k);
		sb_puts(b, "}");
		i += 1 + k;
	} else
		sb_puts(b, num.s);
	free(num.s);
	return i;
}

static void convert(struct sb *b, const char *s, size_t n, int mathonly);

/*
 * A vector of numbers, "(x, y)" or "(x, y, z)" (also λ's triple), as a
 * pmatrix column; 0 when the parenthesis at s opens none.
 */
static size_t
vector(struct sb *b, const char *s)
{
	size_t i, start, close, items = 0;
	int num;

	for (close = 1; s[close] && s[close] != ')'; close++)
		if (s[close] == '(')
			return 0;
	if (s[close] != ')')
		return 0;
	/* each item: numbers, blanks, signs, √ and ∞ only, with a digit or ∞ */
	for (start = 1, num = 0, i = 1; i <= close; i++) {
		if (i == close || s[i] == ',') {
			if (!num)
				return 0;
			items++;
			num = 0;
			start = i + 1;
			continue;
		}
		if (is_digit((unsigned char)s[i]) || starts(s + i, "∞"))
			num = 1;
		if (starts(s + i, "√") || starts(s + i, "−") ||
		    starts(s + i, "∞"))
			i += 2;
		else if (!strchr("0123456789.eE+-/ ", s[i]))
			return 0;
	}
	(void)start;
	if (items < 2 || items > 3)
		return 0;
	sb_puts(b, "\\begin{pmatrix}");
	for (start = 1, i = 1; i <= close; i++)
		if (i == close || s[i] == ',') {
			while (s[start] == ' ')
				start++;
			if (start > 1)
				sb_puts(b, "\\\\ ");
			convert(b, s + start, i - start, 1);
			start = i + 1;
		}
	sb_puts(b, "\\end{pmatrix}");
	return close + 1;
}

/* ------------------------------------------------------------------ */
/* A line */

enum { K_MATH, K_WORD, K_PUNCT, K_SP, K_GAP };

struct piece {
	int kind, text;		/* text: set in \text{} */
	const char *src;	/* K_WORD, K_PUNCT: the source */
	size_t n;
	char *tex;		/* K_MATH: its LaTeX (malloc'd) */
};

struct pieces {
	struct piece *v;
	size_t n, cap;
};

static struct piece *
add_piece(struct pieces *p, int kind, const char *src, size_t n)
{
	struct piece *t;

	if (p->n == p->cap) {
		p->cap = p->cap ? 2 * p->cap : 32;
		if ((t = realloc(p->v, p->cap * sizeof *t)) == NULL)
			oom();
		p->v = t;
	}
	t = &p->v[p->n++];
	t->kind = kind;
	t->text = 0;
	t->src = src;
	t->n = n;
	t->tex = NULL;
	return t;
}

static void
add_math(struct pieces *p, struct sb *tex)
{
	add_piece(p, K_MATH, NULL, 0)->tex = tex->s;
	tex->s = NULL;
	tex->n = tex->cap = 0;
}

/* A subscript run ₁ or ₁,₂ at s, as "_{1,2}"; 0 when none. */
static int
is_sub(const char *s)
{
	/* U+2080..U+2089: e2 82 80..89 */
	return starts(s, "\xe2\x82") && (unsigned char)s[2] >= 0x80 &&
	    (unsigned char)s[2] <= 0x89;
}

static size_t
subscript(struct sb *b, const char *s)
{
	size_t i = 0;

	if (!is_sub(s))
		return 0;
	sb_puts(b, "_{");
	for (;;) {
		if (is_sub(s + i)) {
			sb_add(b, &"0123456789"[(unsigned char)s[i + 2] - 0x80],
			    1);
			i += 3;
		} else if (s[i] == ',' && i > 0 && is_sub(s + i + 1))
			sb_add(b, s + i++, 1);
		else
			break;
	}
	sb_puts(b, "}");
	return i;
}

/* Split s[0..n) into pieces. */
static void
tokenize(struct pieces *p, const char *s, size_t n)
{
	struct sb m = { NULL, 0, 0 };
	size_t i = 0, k, j;

	while (i < n) {
		const char *c = s + i;

		if (*c == ' ') {
			for (k = 0; i + k < n && c[k] == ' '; k++)
				;
			add_piece(p, k == 1 ? K_SP : K_GAP, c, k);
			i += k;
			continue;
		}
		if (*c == '(' && (k = vector(&m, c)) > 0) {
			add_math(p, &m);
			i += k;
			continue;
		}
		free(m.s);
		m.s = NULL;
		m.n = m.cap = 0;
		if ((is_digit((unsigned char)*c) || (*c == '-' &&
		    (is_digit((unsigned char)c[1]) || starts(c + 1, "√"))) ||
		    starts(c, "√")) && (k = number(&m, c)) > 0) {
			add_math(p, &m);
			i += k;
			continue;
		}
		if (starts(c, "√")) {
			/* √ is 3 bytes, Δ 2 */
			if (starts(c + 3, "Δ")) {
				sb_puts(&m, "\\sqrt{\\Delta}");
				k = 5;
			} else if (c[3] == '(' && c[4 + (j = strcspn(c + 4,
			    "()"))] == ')') {
				sb_puts(&m, "\\sqrt{");
				convert(&m, c + 4, j, 1);
				sb_puts(&m, "}");
				k = 5 + j;
			} else {
				sb_puts(&m, "\\surd ");
				k = 3;
			}
			add_math(p, &m);
			i += k;
			continue;
		}
		if ((k = subscript(&m, c)) > 0) {
			add_math(p, &m);
			i += k;
			continue;
		}
		if ((k = word_len(c)) > 0) {
			add_piece(p, K_WORD, c, k);
			i += k;
			continue;
		}
		if (strchr(",;:.!?()", *c)) {
			add_piece(p, K_PUNCT, c, 1);
			i++;
			continue;
		}
		for (j = 0; j < NELEM(msym); j++)
			if (starts(c, msym[j].u))
				break;
		if (j < NELEM(msym)) {
			sb_puts(&m, msym[j].tex);
			k = strlen(msym[j].u);
		} else if ((unsigned char)*c >= 0x80) {
			/* a symbol this table lacks: visible, and still LaTeX */
			sb_puts(&m, "\\text{?}");
			for (k = 1; (c[k] & 0xc0) == 0x80; k++)
				;
		} else {
			const char *esc = strchr("{}%&#$_", *c) ? "\\" : "";

			sb_puts(&m, esc);
			if (*c == '\\')
				sb_puts(&m, "\\backslash ");
			else if (*c == '~')
				sb_puts(&m, "\\sim ");
			else if (*c == '^')
				sb_puts(&m, "\\hat{}");
			else
				sb_add(&m, c, 1);
			k = 1;
		}
		add_math(p, &m);
		i += k;
	}
	free(m.s);
}

/* Which pieces are prose, in \text{}: see the head of the file. */
static void
classify(struct pieces *p)
{
	struct piece *v = p->v;
	size_t i, n = p->n;

	for (i = 0; i < n; i++)
		if (v[i].kind == K_WORD)
			v[i].text = is_prose(v[i].src, v[i].n);
	for (i = 2; i + 2 < n; i++)
		if (v[i].kind == K_WORD && v[i].n == 1 && v[i].src[0] == 'a' &&
		    v[i - 1].kind == K_SP && v[i + 1].kind == K_SP &&
		    v[i - 2].kind == K_WORD && v[i - 2].text &&
		    v[i + 2].kind == K_WORD && v[i + 2].text)
			v[i].text = 1;
	/* an opening parenthesis before prose, other punctuation after it */
	for (i = 0; i < n; i++)
		if (v[i].kind == K_PUNCT) {
			if (v[i].src[0] == '(')
				v[i].text = i + 1 < n && v[i + 1].kind ==
				    K_WORD && v[i + 1].text;
			else
				v[i].text = i > 0 && v[i - 1].text &&
				    v[i - 1].kind != K_SP;
		}
	/* a blank beside prose is the prose's */
	for (i = 0; i < n; i++)
		if (v[i].kind == K_SP)
			v[i].text = (i > 0 && v[i - 1].text) ||
			    (i + 1 < n && v[i + 1].text);
}

/* Prose in \text{}: its specials escaped. */
static void
text_esc(struct sb *b, const char *s, size_t n)
{
	size_t i;

	for (i = 0; i < n; i++) {
		if (starts(s + i, "–")) {
			sb_puts(b, "--");
			i += 2;
		} else if (starts(s + i, "ö")) {
			sb_puts(b, "\\\"o");
			i++;
		} else if (strchr("{}%&#$_", s[i]) && s[i] != '\0') {
			sb_puts(b, "\\");
			sb_add(b, s + i, 1);
		} else
			sb_add(b, s + i, 1);
	}
}

/* s[0..n) in LaTeX (math mode) into b; mathonly: no prose (a vector's
   item). */
static void
convert(struct sb *b, const char *s, size_t n, int mathonly)
{
	struct pieces p = { NULL, 0, 0 };
	size_t i;
	int intext = 0, lastsup = 0;
	char *t;

	/* a string of its own: the scanners stop at its NUL */
	if ((t = malloc(n + 1)) == NULL)
		oom();
	memcpy(t, s, n);
	t[n] = '\0';
	tokenize(&p, t, n);
	if (!mathonly)
		classify(&p);
	for (i = 0; i < p.n; i++) {
		struct piece *v = &p.v[i];

		if (v->text && !intext) {
			sb_puts(b, "\\text{");
			intext = 1;
		} else if (!v->text && intext) {
			sb_puts(b, "}");
			intext = 0;
		}
		if (v->text) {
			text_esc(b, v->src, v->n);
			lastsup = 0;
			continue;
		}
		switch (v->kind) {
		case K_SP:
			sb_puts(b, " ");
			break;
		case K_GAP:
			sb_puts(b, "\\quad ");
			break;
		case K_WORD:
			math_word(b, v->src, v->n, i + 1 < p.n &&
			    p.v[i + 1].kind == K_PUNCT && p.v[i + 1].src[0] == '(');
			lastsup = 0;
			break;
		case K_PUNCT:
			sb_add(b, v->src, 1);
			lastsup = 0;
			break;
		default:
			/* (o − c)⊥², never printed today: a double
			   superscript would not compile */
			if (v->tex[0] == '^' && lastsup)
				sb_puts(b, "{}");
			lastsup = v->tex[0] == '^';
			sb_puts(b, v->tex);
			free(v->tex);
		}
	}
	if (intext)
		sb_puts(b, "}");
	free(p.v);
	free(t);
}

/* One line of the derivation as an align* row: "&", the indentation as
   \qquad, a step's number in bold. */
static void
row(struct sb *b, const char *s, size_t n)
{
	size_t ind = 0, k;

	while (n > 0 && s[n - 1] == ' ')
		n--;
	while (ind < n && s[ind] == ' ')
		ind++;
	sb_puts(b, "&");
	if (ind > 0)
		sb_puts(b, ind >= 7 ? "\\qquad\\qquad " : "\\qquad ");
	s += ind;
	n -= ind;
	k = digits(s);
	if (ind == 0 && k > 0 && k + 1 < n && s[k] == '.' && s[k + 1] == ' ') {
		sb_puts(b, "\\textbf{");
		sb_add(b, s, k + 1);
		sb_puts(b, "}\\ ");
		s += k + 2;
		n -= k + 2;
	}
	convert(b, s, n, 0);
}

/* ------------------------------------------------------------------ */

/* fleqn, no indent: the steps' blocks flush left, one under another,
   instead of each centred by its own width; one-inch margins (with the
   kernel's lengths, no package) for the long rows of a triangle */
static const char doc_head[] =
    "\\documentclass[fleqn]{article}\n"
    "\\usepackage{amsmath}\n"
    "\\setlength{\\mathindent}{0pt}\n"
    "\\setlength{\\oddsidemargin}{0pt}\n"
    "\\setlength{\\textwidth}{\\paperwidth}\n"
    "\\addtolength{\\textwidth}{-2in}\n"
    "\\begin{document}\n";
static const char doc_tail[] = "\\end{document}\n";

/*
 * The blocks: the exercise (the first line), each step (a line "N. "
 * and the indented lines under it), the closing lines (any other line
 * at the margin: note:, hit:, miss:, inside:, outside:).
 */
static void
blocks(struct sb *b, const char *s)
{
	const char *nl;
	int open = 0, tail = 0, head = 0, first = 1;
	size_t n, k;

	for (; *s; s = nl + (*nl != '\0')) {
		int step, cont;

		nl = s + strcspn(s, "\n");
		n = (size_t)(nl - s);
		if (n == 0)
			continue;
		k = digits(s);
		step = k > 0 && s[k] == '.' && s[k + 1] == ' ';
		cont = s[0] == ' ';
		if (open && (head || step || (!cont && !tail))) {
			sb_puts(b, "\n\\end{align*}\n");
			open = 0;
		}
		if (open)
			sb_puts(b, " \\\\\n");
		else {
			sb_puts(b, "\\begin{align*}\n");
			open = 1;
			tail = !first && !step && !cont;
			head = first;
		}
		first = 0;
		row(b, s, n);
		if (*nl == '\0')
			break;
	}
	if (open)
		sb_puts(b, "\n\\end{align*}\n");
}

int
latex_print(const struct exercise *ex, const struct opts *op,
    struct exact *X, int standalone)
{
	struct sb b = { NULL, 0, 0 };
	char *text = NULL;
	size_t len = 0;
	FILE *f;
	int hit;

	if ((f = open_memstream(&text, &len)) == NULL)
		oom();
	out_set_sink(f);
	hit = show_text(ex, op, X);
	out_set_sink(NULL);
	if (fclose(f) != 0 || text == NULL)
		oom();
	if (standalone)
		sb_puts(&b, doc_head);
	blocks(&b, text);
	if (standalone)
		sb_puts(&b, doc_tail);
	out_raw(b.s, b.n);
	free(b.s);
	free(text);
	return hit;
}
