/*
 * test_table.c: the table of primitives (cli/prim.c) is complete, and
 * what the user reads says the same as the table.
 *
 *	test_table RAYCALC MANPAGE
 *
 * table-1.*: every row has every hook it needs (a missing one would be
 *	a NULL called at run time), consistent flags and a lookup that
 *	finds it;
 * table-2.*: the ray primitives' parameters start with o and d and end
 *	with tmin, tmax; barycentric has none of them;
 * help-*: RAYCALC --help names every primitive, each parameter and alias
 *	in the primitive's entry (the ray's anywhere), and every method
 *	beyond the default and textbook with the primitives that have it;
 * man-*: MANPAGE has a section per primitive listing its parameters and
 *	aliases (.Cm), the ray's in DESCRIPTION, and an item per method
 *	naming the primitives that have it.
 * The completion's tables are checked against raycalc's own messages
 * (which come from this table) by tests/run.sh, section 10.
 */
#include <ctype.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "check.h"
#include "cli.h"

static char *
slurp(FILE *f)
{
	size_t n = 0, cap = 1 << 16;
	char *s = malloc(cap);

	if (s == NULL)
		return NULL;
	for (;;) {
		size_t k = fread(s + n, 1, cap - n - 1, f);

		n += k;
		if (k == 0)
			break;
		if (n + 1 == cap) {
			char *t = realloc(s, cap *= 2);

			if (t == NULL) {
				free(s);
				return NULL;
			}
			s = t;
		}
	}
	s[n] = '\0';
	return s;
}

/* Is w a whole word of s[0..len)?  (Words: letters and digits.)
   With ci, in any case. */
static int
word_in(const char *s, size_t len, const char *w, int ci)
{
	size_t k = strlen(w), i;

	for (i = 0; i + k <= len; i++)
		if ((ci ? strncasecmp(s + i, w, k) : strncmp(s + i, w, k)) == 0 &&
		    (i == 0 || !isalnum((unsigned char)s[i - 1])) &&
		    (i + k == len || !isalnum((unsigned char)s[i + k])))
			return 1;
	return 0;
}

static int
has_word(const char *s, size_t len, const char *w)
{
	return word_in(s, len, w, 0);
}

static int
is_ray_param(const char *name)
{
	return strcmp(name, "o") == 0 || strcmp(name, "d") == 0 ||
	    strcmp(name, "tmin") == 0 || strcmp(name, "tmax") == 0;
}

static void
check_rows(void)
{
	char id[64], what[160];
	int p, i, j;

	for (p = 0; p < RC_NPRIM; p++) {
		const struct prim_desc *pr = prims[p];
		const char *nm = pr->name ? pr->name : "(unnamed)";
		int ray = pr->kernel != NULL, np = 0, found = 0;

		snprintf(id, sizeof id, "table-1.%d", p + 1);
		snprintf(what, sizeof what, "%s: every required hook is set",
		    nm);
		CHECK(id, what, pr->name && pr->help && pr->params && pr->build &&
		    pr->run && pr->hit && pr->text && pr->brief &&
		    pr->json_hits && pr->json_steps && pr->json_exact &&
		    pr->exact);
		snprintf(id, sizeof id, "table-1.%d.1", p + 1);
		snprintf(what, sizeof what, "%s: a ray primitive has scene "
		    "bounds, bench and typed hooks (typed_steps, typed_normal), "
		    "a primitive without a ray none of them", nm);
		CHECK(id, what, ray == (pr->bounds != NULL) &&
		    ray == (pr->bench != NULL) &&
		    ray == (pr->typed_steps != NULL) &&
		    ray == (pr->typed_normal != NULL));
		if (!pr->name || !pr->params)
			continue;
		snprintf(id, sizeof id, "table-1.%d.2", p + 1);
		snprintf(what, sizeof what, "%s: prim_lookup finds the row", nm);
		CHECK(id, what, prim_lookup(pr->name) == p);
		snprintf(id, sizeof id, "table-1.%d.3", p + 1);
		snprintf(what, sizeof what, "%s: the library knows it and its "
		    "default method", nm);
		CHECK(id, what, pr->lib >= 0 && pr->lib < RC_NPRIM &&
		    rc_method_ok(pr->lib, RC_METHOD_STABLE) &&
		    method_ok(p, RC_METHOD_STABLE));
		for (i = 0; pr->params[i].name; i++)
			np++;
		snprintf(id, sizeof id, "table-1.%d.4", p + 1);
		snprintf(what, sizeof what, "%s: 1 to %d parameters with unique "
		    "names and aliases", nm, MAXP);
		found = np > 0 && np <= MAXP;
		for (i = 0; i < np; i++)
			for (j = 0; j < np; j++) {
				const struct pdef *a = &pr->params[i];
				const struct pdef *b = &pr->params[j];

				if (i != j && strcmp(a->name, b->name) == 0)
					found = 0;
				if (a->alias && (strcmp(a->alias, b->name) == 0 ||
				    (i != j && b->alias &&
				    strcmp(a->alias, b->alias) == 0)))
					found = 0;
			}
		CHECK(id, what, found);
		snprintf(id, sizeof id, "table-1.%d.5", p + 1);
		snprintf(what, sizeof what, "%s: a degenerate message names "
		    "one of its parameters", nm);
		CHECK(id, what, (pr->degenerate == NULL) ==
		    (pr->degenerate_param == NULL) && (!pr->degenerate ||
		    param_index(p, pr->degenerate_param) >= 0));

		snprintf(id, sizeof id, "table-1.%d.6", p + 1);
		snprintf(what, sizeof what, "%s: each method with a derivation "
		    "of its own is one of its methods, not the default, listed "
		    "once, with both printers", nm);
		found = 1;
		for (i = 0; pr->methods && pr->methods[i].method >= 0; i++) {
			const struct pmethod *m = &pr->methods[i];

			if (m->method == RC_METHOD_STABLE || !m->text ||
			    !m->json_steps || !rc_method_ok(pr->lib, m->method))
				found = 0;
			for (j = 0; j < i; j++)
				if (pr->methods[j].method == m->method)
					found = 0;
		}
		CHECK(id, what, found);

		snprintf(id, sizeof id, "table-2.%d", p + 1);
		if (ray) {
			snprintf(what, sizeof what, "%s: o, d first, tmin, tmax "
			    "last", nm);
			CHECK(id, what, np >= 4 &&
			    strcmp(pr->params[0].name, "o") == 0 &&
			    strcmp(pr->params[1].name, "d") == 0 &&
			    (pr->params[np - 2].flags & PF_TMIN) &&
			    (pr->params[np - 1].flags & PF_TMAX));
		} else {
			found = 0;
			for (i = 0; i < np; i++)
				found |= is_ray_param(pr->params[i].name);
			snprintf(what, sizeof what, "%s: no ray parameters", nm);
			CHECK(id, what, !found);
		}
	}
}

/* The text of --help from the line starting "  NAME " up to the next
   line that starts with two blanks and a letter. */
static const char *
help_entry(const char *help, const char *name, size_t *len)
{
	char key[64];
	const char *s, *e;

	snprintf(key, sizeof key, "\n  %s ", name);
	if ((s = strstr(help, key)) == NULL)
		return NULL;
	s++;
	for (e = strchr(s, '\n'); e && e[1] == ' ' && e[2] == ' ' &&
	    e[3] == ' '; e = strchr(e + 1, '\n'))
		;
	*len = e ? (size_t)(e - s) : strlen(s);
	return s;
}

static void
check_help(const char *raycalc)
{
	char cmd[512], id[64], what[160];
	const char *e, *m;
	char *help;
	size_t len, mlen;
	FILE *f;
	int p, i, k = 0;

	snprintf(cmd, sizeof cmd, "'%s' --help", raycalc);
	if ((f = popen(cmd, "r")) == NULL || (help = slurp(f)) == NULL) {
		check_report(0, "help-0", "raycalc --help runs", cmd);
		return;
	}
	pclose(f);
	/* the --method=M paragraph */
	m = help_entry(help, "--method=M", &mlen);
	CHECK("help-0", "--help has a --method=M entry", m != NULL);
	for (p = 0; p < RC_NPRIM; p++) {
		const struct prim_desc *pr = prims[p];

		e = help_entry(help, pr->name, &len);
		snprintf(id, sizeof id, "help-%d", ++k);
		snprintf(what, sizeof what, "--help lists %s", pr->name);
		CHECK(id, what, e != NULL);
		if (e == NULL)
			continue;
		snprintf(id, sizeof id, "help-%d.0", k);
		snprintf(what, sizeof what, "--help's %s entry says %s%s",
		    pr->name, pr->name2d ? "its 2D name " : "3D only",
		    pr->name2d ? pr->name2d : "");
		CHECK(id, what, pr->name2d ? strcmp(pr->name2d, pr->name) == 0 ||
		    has_word(e, len, pr->name2d) : strstr(e, "3D only") != NULL &&
		    (size_t)(strstr(e, "3D only") - e) < len);
		for (i = 0; pr->params[i].name; i++) {
			const struct pdef *d = &pr->params[i];
			int ok;

			/* the ray's are said once for all ray primitives */
			if (is_ray_param(d->name))
				ok = has_word(help, strlen(help), d->name) &&
				    (!d->alias || has_word(help, strlen(help),
				    d->alias));
			else
				ok = has_word(e, len, d->name) && (!d->alias ||
				    has_word(e, len, d->alias));
			snprintf(id, sizeof id, "help-%d.%d", k, i + 1);
			snprintf(what, sizeof what, "--help's %s entry names %s%s%s",
			    pr->name, d->name, d->alias ? " and " : "",
			    d->alias ? d->alias : "");
			CHECK(id, what, ok);
		}
		for (i = RC_METHOD_TEXTBOOK + 1; m && i < RC_NMETHOD; i++) {
			if (!method_ok(p, i))
				continue;
			snprintf(id, sizeof id, "help-%d.m%d", k, i);
			snprintf(what, sizeof what, "--help's --method names %s "
			    "with %s", rc_method_name(i), pr->name);
			CHECK(id, what, has_word(m, mlen, rc_method_name(i)) &&
			    has_word(m, mlen, pr->name));
		}
	}
	free(help);
}

/* From the line ".Ss NAME" (or ".It Cm NAME") up to the next .Ss/.Sh
   (or .It/.El). */
static const char *
man_part(const char *man, const char *head, const char *name,
    const char *const *ends, size_t *len)
{
	char key[64];
	const char *s, *best = NULL;
	int i;

	snprintf(key, sizeof key, "\n%s %s\n", head, name);
	if ((s = strstr(man, key)) == NULL)
		return NULL;
	s++;
	for (i = 0; ends[i]; i++) {
		const char *e = strstr(s + 1, ends[i]);

		if (e && (!best || e < best))
			best = e;
	}
	*len = best ? (size_t)(best - s) : strlen(s);
	return s;
}

static void
check_man(const char *path)
{
	static const char *const sec_end[] = { "\n.Ss ", "\n.Sh ", NULL };
	static const char *const item_end[] = { "\n.It ", "\n.El", NULL };
	char id[64], what[160], cm[80];
	const char *sec, *desc;
	size_t len, dlen;
	char *man;
	FILE *f;
	int p, i, k = 0;

	if ((f = fopen(path, "r")) == NULL || (man = slurp(f)) == NULL) {
		check_report(0, "man-0", "the man page can be read", path);
		return;
	}
	fclose(f);
	desc = man_part(man, ".Sh", "DESCRIPTION", sec_end + 1, &dlen);
	CHECK("man-0", "the man page has DESCRIPTION", desc != NULL);
	for (p = 0; p < RC_NPRIM; p++) {
		const struct prim_desc *pr = prims[p];

		sec = man_part(man, ".Ss", pr->name, sec_end, &len);
		snprintf(id, sizeof id, "man-%d", ++k);
		snprintf(what, sizeof what, "PRIMITIVES has .Ss %s", pr->name);
		CHECK(id, what, sec != NULL);
		for (i = 0; sec && desc && pr->params[i].name; i++) {
			const struct pdef *d = &pr->params[i];
			const char *in = is_ray_param(d->name) ? desc : sec;
			size_t n = is_ray_param(d->name) ? dlen : len;
			int ok;

			snprintf(cm, sizeof cm, "Cm %s", d->name);
			ok = has_word(in, n, cm + 3) && strstr(in, cm) != NULL;
			if (d->alias) {
				snprintf(cm, sizeof cm, "Cm %s", d->alias);
				ok = ok && strstr(in, cm) != NULL;
			}
			snprintf(id, sizeof id, "man-%d.%d", k, i + 1);
			snprintf(what, sizeof what, "the man page gives %s's %s%s%s "
			    "(%s)", pr->name, d->name, d->alias ? " and " : "",
			    d->alias ? d->alias : "", in == desc ?
			    "DESCRIPTION" : "its section");
			CHECK(id, what, ok);
		}
	}
	/* each method's item names the primitives that have it */
	for (i = 0; i < RC_NMETHOD; i++) {
		const char *it = man_part(man, ".It Cm", rc_method_name(i),
		    item_end, &len);

		snprintf(id, sizeof id, "man-m%d", i);
		snprintf(what, sizeof what, "OPTIONS has .It Cm %s",
		    rc_method_name(i));
		CHECK(id, what, it != NULL);
		/* the primitives come first: "Sphere and cylinder: ..." */
		if (it && memchr(it, ':', len))
			len = (size_t)((const char *)memchr(it, ':', len) - it);
		for (p = 0; it && i != RC_METHOD_STABLE && p < RC_NPRIM; p++) {
			snprintf(id, sizeof id, "man-m%d.%d", i, p + 1);
			snprintf(what, sizeof what, "the man page's %s %s %s",
			    rc_method_name(i), method_ok(p, i) ? "names" :
			    "does not name", prims[p]->name);
			CHECK(id, what, method_ok(p, i) ==
			    word_in(it, len, prims[p]->name, 1));
		}
	}
	free(man);
}

int
main(int argc, char **argv)
{
	if (argc != 3) {
		fprintf(stderr, "usage: test_table RAYCALC MANPAGE\n");
		return 2;
	}
	check_rows();
	check_help(argv[1]);
	check_man(argv[2]);
	CHECK_EXIT();
}
