#!/bin/sh
# bench_check.sh: check "raycalc bench --quick --json" for structure and
# for the relations that hold on every machine; never absolute timings
# (how fast a method is, is the benchmark's business, not a test's).
#
#	sh tests/bench_check.sh BUILD_DIR
#
# Prints "ok bench-N.M ..." / "FAIL bench-N.M ...: why" lines (run.sh
# counts them):
#   bench-1.*  the run: exit status 0, nothing on stderr, every line of
#              stdout one of the document's line shapes (bench-1.1); one
#              JSON document, machine keys, cases visited in random
#              order; the rows are exactly the (primitive, method,
#              family, need) that raycalc.1 documents (bench-1.5): on
#              the well family every method and bare for each need, on
#              each stiff family every method for need t
#   bench-2.*  every (primitive, method) the CLI accepts is present, plus
#              bare, and nothing else: the methods come from the CLI's
#              own error message for --method=none; no row twice
#   bench-3.*  every result object has all keys, numbers or null, and a
#              need of hit, t or everything; with a reference the counts
#              are numbers, never null, and the ulp statistics are null
#              exactly when no t was compared (t_cases 0): always for
#              need hit, never for need t or everything
#   bench-4.*  counts consistent: cases > 0, wrong_verdicts and nonfinite
#              <= cases, false hits + false misses = wrong_verdicts,
#              median <= p99 <= max, ns_per_call >= 0; a need=hit row
#              has no t error
#   bench-5.*  the default method (stable), each family and need:
#              max_ulp <= 4, no wrong verdict, no NaN/inf answer
#   bench-6.*  the default never less accurate than textbook, each
#              family and need: max_ulp <= max(textbook's, 1) (below one
#              ulp both are rounding) and wrong_verdicts <= textbook's
#   bench-7.*  each primitive: bare, stable and textbook rows for the
#              needs hit, t and everything on the well family; bare on
#              no other family
#   bench-8.*  each primitive: fallback_rate in [0, 1] on every stable
#              row and on no other row
#   bench-9.*  each primitive: the ratios object has every documented
#              ratio, each a positive number that is the quotient of its
#              two rows' ns_per_call (within their printed rounding), or
#              null only where the denominator took 0 ns
# A null where a number is expected fails (bench-3); the accuracy checks
# 5 and 6 read a null ulp statistic only where bench-3 has established
# that no t was compared.  Without a reference (JSON "reference": null,
# no __float128) the accuracy checks 5 and 6 are a counted skip, and a
# FAIL under CI=true.
#
# POSIX sh (dash), grep, sed and awk (mawk) only.

B=${1:-build}
RC=$B/raycalc
TMP=$(mktemp -d "${TMPDIR:-/tmp}/bench-check.XXXXXX") || exit 1
trap 'rm -rf "$TMP"' EXIT
trap 'rm -rf "$TMP"; exit 1' HUP INT TERM

if [ ! -x "$RC" ]; then
	echo "FAIL bench-1.1 $RC: not built"
	exit 1
fi

"$RC" bench --quick --json >"$TMP/out" 2>"$TMP/err" </dev/null
st=$?
if [ "$st" -ne 0 ] || [ ! -s "$TMP/out" ]; then
	echo "FAIL bench-1.1 raycalc bench --quick --json: status $st, $(sed -n 1p "$TMP/err")"
	exit 1
fi

# The methods each ray primitive accepts, from the CLI itself:
# "raycalc: --method=none: unknown method for sphere (stable, textbook)".
: >"$TMP/methods"
for p in sphere plane triangle box cylinder disk quad; do
	case $p in
	sphere) args="o=0,0,-5 d=0,0,1" ;;
	plane) args="o=0,0,-5 d=0,0,1 n=0,0,1 D=0" ;;
	triangle) args="o=0,0,-5 d=0,0,1 A=-1,-1,0 B=1,-1,0 C=0,1,0" ;;
	box) args="o=0,0,-5 d=0,0,1 min=-1,-1,-1 max=1,1,1" ;;
	cylinder) args="o=-5,0,0 d=1,0,0" ;;
	disk) args="o=0,0,-5 d=0,0,1 c=0,0,0 n=0,0,1 r=1" ;;
	quad) args="o=0,0,-5 d=0,0,1 Q=0,0,0 u=1,0,0 v=0,1,0" ;;
	esac
	# shellcheck disable=SC2086
	"$RC" --method=none $p $args >/dev/null 2>"$TMP/m.err" </dev/null
	sed -n 's/.*unknown method for [a-z]* (\(.*\)).*/\1/p' "$TMP/m.err" |
	    tr ',' '\n' | sed 's/^ *//; s/ *$//' | sed '/^$/d' |
	    sed "s/^/$p /" >>"$TMP/methods"
	echo "$p bare" >>"$TMP/methods"
done

awk -v mf="$TMP/methods" -v errsz="$(wc -c <"$TMP/err" | tr -d ' ')" \
    -v ci="${CI:-}" '
function val(line, key,    s) {
	# the value of "key": as text (a number, null, true, false or a
	# quoted string without embedded quotes); "" when the key is absent
	if (!match(line, "\"" key "\": (\"[^\"]*\"|[^,}]*)"))
		return ""
	s = substr(line, RSTART, RLENGTH)
	sub("^\"" key "\": ", "", s)
	gsub(/"/, "", s)
	return s
}
function isnum(s) {
	return s ~ /^-?[0-9]+(\.[0-9]+)?(e-?[0-9]+)?$/
}
# z: a number already checked to be one (bench-3, bench-4), or a
# count that bench-4 reports when null
function z(s) { return s == "null" ? 0 : s + 0 }
function report(ok, id, what, why) {
	if (ok)
		print "ok " id " " what
	else
		print "FAIL " id " " what ": " why
}
BEGIN {
	while ((getline l < mf) > 0) {
		split(l, a, " ")
		want[a[1] " " a[2]] = 1
		nwant++
	}
	nkeys = split("primitive method family need ns_per_call ns_loop " \
	    "median_ulp p99_ulp max_ulp wrong_verdicts nonfinite cases",
	    keys, " ")
	nprim = split("sphere plane triangle box cylinder disk quad", prims, " ")
	# the stiff families of each primitive (raycalc.1, bench: far,
	# near-surface, huge, tiny, grazing, zero direction components,
	# shared triangle edges and vertices, needles, capped and open cylinders)
	stiff["sphere"] = stiff["plane"] = stiff["box"] = stiff["disk"] = \
	    "far surface huge tiny grazing zerodir"
	stiff["triangle"] = "far huge tiny grazing edges vertices needle zerodir"
	stiff["cylinder"] = "far surface huge tiny grazing zerodir capped open"
	stiff["quad"] = "far huge tiny grazing edges vertices zerodir"
	nneed = split("hit t everything", needs, " ")
	nratio = split("stable_hit_over_bare_hit stable_t_over_bare_t " \
	    "stable_hit_over_bare_t stable_everything_over_bare_everything " \
	    "textbook_hit_over_bare_hit textbook_t_over_bare_t " \
	    "textbook_everything_over_bare_everything " \
	    "stable_t_over_textbook_t", ratios, " ")
}
NR == 1 { first = $0 }
{ last = $0 }
# every line is one of the shapes of the document (the header, machine,
# compiler, run, clock lines, the results and ratios brackets, a row, a
# primitive'"'"'s ratios, the end)
!/^\{"bench": "raycalc", "version": "[^"]+",$/ &&
    !/^"machine": \{.*\},$/ && !/^"compiler": ".*",$/ &&
    !/^"quick": (true|false), .*,$/ && !/^"clock": "[^"]+", "reference": /  &&
    !/^"results": \[$/ && !/^\],$/ && !/^"ratios": \{$/ &&
    !/^\{"primitive": "[a-z]+", "method": "[a-z]+", "family": "[a-z]+", "need": "[a-z]+", .*\},?$/ &&
    !/^"[a-z]+": \{"family": "well", .*\},?$/ && !/^\}\}$/ {
	badline = badline (badline == "" ? "" : "; ") "line " NR ": " substr($0, 1, 60)
}
/^\{"bench": / { hdr = $0 }
/"machine": / { mach = $0 }
/"compiler": / { comp = $0 }
/"quick": / { run = $0 }
/"reference": / { refl = $0 }
/^\{"primitive": / && /"method": / {
	n++
	line[n] = $0
	pm = val($0, "primitive") " " val($0, "method")
	have[pm] = 1
	key[n] = pm " " val($0, "family") " " val($0, "need")
	seen[key[n]]++
	byrow[key[n]] = n
}
/^"[a-z]+": \{"family": / {
	p = $0
	sub(/^"/, "", p)
	sub(/".*/, "", p)
	ratio[p] = $0
}
END {
	report(badline == "" && errsz == 0 && n > 0, "bench-1.1",
	    "raycalc bench --quick --json exits 0, nothing on stderr, " \
	    "every line a row or a line of the document", (errsz ? \
	    "stderr not empty; " : "") (n ? "" : "no row; ") badline)
	report(first ~ /^\{"bench": "raycalc"/ && last == "}}", "bench-1.2",
	    "one JSON document: {\"bench\": \"raycalc\", ... }}",
	    "first line " substr(first, 1, 40) ", last line " last)
	report(mach ~ /"arch": "[^"]+"/ && mach ~ /"cpu": / &&
	    comp ~ /"compiler": "[^"]+"/ && comp ~ /"date": "[0-9-]+T/ &&
	    comp ~ /"flags": "/, "bench-1.3",
	    "machine, compiler, flags and date are printed",
	    "machine line: " mach)
	ns = z(val(run, "index_stream")); nt = z(val(run, "timed_cases"))
	report(val(run, "order") == "random" && ns > nt && nt > 0,
	    "bench-1.4", "cases visited in random order, a stream longer " \
	    "than the cases", "run line: " run)
	noref = refl ~ /"reference": null/

	# 1.5: the rows are the documented set, each once: for each
	# primitive, every method and bare for each need on well, and every
	# method (not bare) for need t on each of its stiff families
	nexp = 0; miss = ""
	for (pm in want) {
		split(pm, a, " ")
		for (h = 1; h <= nneed; h++) {
			nexp++
			if (!((pm " well " needs[h]) in byrow))
				miss = miss " (" pm " well " needs[h] ")"
		}
		if (a[2] == "bare")
			continue
		nf = split(stiff[a[1]], fl, " ")
		for (j = 1; j <= nf; j++) {
			nexp++
			if (!((pm " " fl[j] " t") in byrow))
				miss = miss " (" pm " " fl[j] " t)"
		}
	}
	report(miss == "" && n == nexp, "bench-1.5", "the rows are the " \
	    nexp " documented (primitive, method, family, need), no other",
	    n " rows;" (miss == "" ? "" : " missing" miss))

	# 2: presence
	report(nwant >= 15, "bench-2.0", "the CLI lists the methods of " \
	    "each ray primitive", nwant " (primitive, method) pairs found")
	k = 0
	for (pm in want) {
		k++
		report(pm in have, "bench-2." k, "(" pm ") is benchmarked",
		    "no result object for it")
	}
	extra = ""
	for (pm in have)
		if (!(pm in want))
			extra = extra " (" pm ")"
	report(extra == "", "bench-2." (k + 1), "no method the CLI does " \
	    "not accept", "extra:" extra)
	twice = ""
	for (r in seen)
		if (seen[r] > 1)
			twice = twice " (" r ")"
	report(twice == "", "bench-2." (k + 2), "no row twice", "twice:" twice)

	# 3, 4: keys and counts, one check per object
	for (i = 1; i <= n; i++) {
		l = line[i]
		miss = ""
		for (j = 1; j <= nkeys; j++) {
			v = val(l, keys[j])
			if (v == "")
				miss = miss " " keys[j]
			else if (j >= 5 && !isnum(v) && v != "null")
				miss = miss " " keys[j] "=" v
		}
		nd = val(l, "need")
		if (nd != "hit" && nd != "t" && nd != "everything")
			miss = miss " need=" nd
		if (val(l, "ns_per_call") == "null" || val(l, "cases") == "null")
			miss = miss " (ns_per_call and cases are never null)"
		tc = val(l, "t_cases")
		if (!noref) {
			# with a reference, no null where a number is expected
			split("wrong_verdicts false_hits false_misses nonfinite " \
			    "t_cases skipped", cnt, " ")
			for (j = 1; j <= 6; j++)
				if (!isnum(val(l, cnt[j])))
					miss = miss " " cnt[j] "=" val(l, cnt[j])
			if (isnum(tc) && (tc + 0 == 0) != (val(l, "max_ulp") == "null"))
				miss = miss " t_cases=" tc " but max_ulp=" \
				    val(l, "max_ulp")
			if (nd == "hit" && tc != "0")
				miss = miss " need=hit with t_cases=" tc
			# a need with t compares one wherever both answers
			# hit: none only if every case missed, or was wrong or
			# not finite (textbook on huge), never for the default
			bad = z(val(l, "wrong_verdicts")) + z(val(l, "nonfinite"))
			if (nd != "hit" && !(tc + 0 > 0) &&
			    (val(l, "method") == "stable" || bad == 0))
				miss = miss " need=" nd " with t_cases=" tc
		} else if (val(l, "max_ulp") != "null" || val(l, "wrong_verdicts") != "null")
			miss = miss " (a number without a reference)"
		report(miss == "", "bench-3." i, key[i] ": every key, a " \
		    "number or null", "missing or bad:" miss)

		c = z(val(l, "cases")); w = val(l, "wrong_verdicts")
		nf = val(l, "nonfinite"); fh = val(l, "false_hits")
		fm = val(l, "false_misses")
		md = val(l, "median_ulp"); p9 = val(l, "p99_ulp")
		mx = val(l, "max_ulp"); ns = val(l, "ns_per_call")
		why = ""
		if (!(c > 0)) why = why " cases=" c
		if (w != "null" && (z(w) < 0 || z(w) > c)) why = why " wrong=" w
		if (nf != "null" && (z(nf) < 0 || z(nf) > c))
			why = why " nonfinite=" nf
		if (w != "null" && fh != "" && z(fh) + z(fm) != z(w))
			why = why " false_hits+false_misses=" fh "+" fm
		if ((md == "null") != (mx == "null") || (p9 == "null") != \
		    (mx == "null"))
			why = why " ulps partly null"
		else if (md != "null" && !(z(md) >= 0 && z(md) <= z(p9) &&
		    z(p9) <= z(mx)))
			why = why " median/p99/max " md "/" p9 "/" mx
		if (nd == "hit" && mx != "null")
			why = why " need=hit with a t error " mx
		if (!(z(ns) >= 0)) why = why " ns_per_call=" ns
		report(why == "", "bench-4." i, key[i] ": counts consistent",
		    why)
	}

	# 7: the rows of the comparison, on the well family
	for (q = 1; q <= nprim; q++) {
		p = prims[q]
		miss = ""
		split("bare stable textbook", cmp, " ")
		for (j = 1; j <= 3; j++)
			for (h = 1; h <= nneed; h++)
				if (!((p " " cmp[j] " well " needs[h]) in byrow))
					miss = miss " " cmp[j] "/" needs[h]
		for (i = 1; i <= n; i++)
			if (val(line[i], "primitive") == p &&
			    val(line[i], "method") == "bare" &&
			    val(line[i], "family") != "well")
				miss = miss " bare on " val(line[i], "family")
		report(miss == "", "bench-7." q, p ": bare, stable and " \
		    "textbook for hit, t and everything on well", "missing " \
		    "or extra:" miss)
	}

	# 8: fallback_rate where the default is measured, and only there
	for (q = 1; q <= nprim; q++) {
		p = prims[q]
		why = ""
		for (i = 1; i <= n; i++) {
			l = line[i]
			if (val(l, "primitive") != p)
				continue
			f = val(l, "fallback_rate")
			if (val(l, "method") == "stable") {
				if (!isnum(f) || z(f) < 0 || z(f) > 1)
					why = why " (" key[i] ": " f ")"
			} else if (f != "")
				why = why " (" key[i] " has one)"
		}
		report(why == "", "bench-8." q, p ": fallback_rate in [0, 1] " \
		    "on every stable row, on no other", why)
	}

	# 9: the ratios, from the rows of the same run
	for (q = 1; q <= nprim; q++) {
		p = prims[q]
		why = ""
		if (!(p in ratio))
			why = " no ratios object"
		for (j = 1; j <= nratio && why != " no ratios object"; j++) {
			x = val(ratio[p], ratios[j])
			split(ratios[j], ab, "_over_")
			m1 = ab[1]; sub(/_.*/, "", m1); n1 = ab[1]; sub(/^[a-z]*_/, "", n1)
			m2 = ab[2]; sub(/_.*/, "", m2); n2 = ab[2]; sub(/^[a-z]*_/, "", n2)
			r1 = p " " m1 " well " n1; r2 = p " " m2 " well " n2
			if (!(r1 in byrow) || !(r2 in byrow)) {
				why = why " " ratios[j] ": no rows"
				continue
			}
			a1 = z(val(line[byrow[r1]], "ns_per_call"))
			a2 = z(val(line[byrow[r2]], "ns_per_call"))
			if (x == "null") {
				if (a2 > 0)
					why = why " " ratios[j] ": null"
			} else if (!isnum(x) || !(z(x) > 0))
				why = why " " ratios[j] "=" x
			else if (a2 > 0 && (z(x) - a1 / a2 > 0.01 * z(x) ||
			    a1 / a2 - z(x) > 0.01 * z(x)))
				why = why " " ratios[j] "=" x " but " a1 "/" a2
		}
		report(why == "", "bench-9." q, p ": every ratio, positive " \
		    "and the quotient of its rows", why)
	}

	# 5, 6: accuracy of the default method
	if (noref) {
		if (ci == "true")
			print "FAIL bench-5 accuracy of the default: no __float128 " \
			    "reference (CI=true: a check that cannot run fails)"
		else
			print "skip bench-5 accuracy of the default: no __float128 reference"
		exit
	}
	k = 0
	for (i = 1; i <= n; i++) {
		l = line[i]
		if (val(l, "method") != "stable")
			continue
		k++
		mx = z(val(l, "max_ulp")); w = z(val(l, "wrong_verdicts"))
		nf = z(val(l, "nonfinite"))
		why = ""
		if (mx > 4) why = why " max_ulp " mx
		if (w > 0) why = why " wrong_verdicts " w
		if (nf > 0) why = why " nonfinite " nf
		pr = val(l, "problem")
		if (why != "" && pr != "")
			why = why "; " pr
		report(why == "", "bench-5." k, key[i] ": max_ulp <= 4, no " \
		    "wrong verdict, no NaN/inf", why)
	}
	k = 0
	for (i = 1; i <= n; i++) {
		l = line[i]
		if (val(l, "method") != "stable")
			continue
		split(key[i], a, " ")
		tk = a[1] " textbook " a[3] " " a[4]
		if (!(tk in byrow))
			continue
		k++
		t = line[byrow[tk]]
		ms = z(val(l, "max_ulp")); mt = z(val(t, "max_ulp"))
		ws = z(val(l, "wrong_verdicts")); wt = z(val(t, "wrong_verdicts"))
		why = ""
		if (ms > (mt > 1 ? mt : 1))
			why = why " max_ulp " ms " > textbook " mt
		if (ws > wt)
			why = why " wrong_verdicts " ws " > textbook " wt
		report(why == "", "bench-6." k, a[1] " " a[3] " " a[4] ": " \
		    "stable at least as accurate as textbook", why)
	}
}
' "$TMP/out"
