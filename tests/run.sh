#!/bin/sh
# run.sh: raycalc's whole test suite; "make test" runs it as
#	sh tests/run.sh build
# from the top of the source tree.
#
# Every check prints "ok ID description" or "FAIL ID description: why"
# (tests/check.h).  In order: the unit tests (test_num, test_lib,
# test_stiff, test_need, test_api, test_big, test_bigoom, test_xround;
# test_table: the
# table of primitives against --help and the man page), the FMA copies
# against the plain kernels (clone_dump), the golden CLI tests (tgolden on
# tests/cli/*.t), the examples (examples/*.sh: "# expect: " lines are the --brief stdout,
# "# status: N" the exit status), the EXAMPLES of the man page, the
# README's examples, the man
# page lint (groff), --latex on the examples (KaTeX through node and
# npm, pdflatex where installed), every SVG well-formed (xmllint) and
# rendered not blank (rsvg-convert, node), the link-time leave-out check (nm), the
# benchmark check (tests/bench_check.sh) and the rest
# numbered below; last, test_verdict: the exact-arithmetic sweep of
# RC_SWEEP_CASES cases, which runs beside all of that from the start.  A
# test program that was not built is a FAIL, not a skip.
#
# Skips are counted, never silent: a check that cannot run prints "skip
# ID description: why".  When the reason is a missing tool (groff, nm,
# pkg-config, bash, make, timeout, xmllint, rsvg-convert, node, npm) or a
# missing compiler feature
# (__int128, __float128), CI=true in the environment turns the skip into
# a FAIL, so that CI cannot pass without running every check.  The two
# stream checks that make check leaves out (ulimit -v and the default
# scene limit, too much memory under the sanitizers) stay skips in CI.
# RAYCALC_TEST_MISSING="groff nm ..." makes run.sh act as if those tools
# were not installed (to test the above).
# The summary is two lines: "N skipped", then last "N passed, N failed"
# (exactly that form, which tooling matches); the exit status is 1 if any
# check failed or none ran.
#
# POSIX sh (dash), coreutils, grep, sed and awk (mawk) only.

B=${1:-build}
if [ ! -d "$B" ]; then
	echo "FAIL run.sh: build directory $B does not exist"
	echo "0 skipped"
	echo "0 passed, 1 failed"
	exit 1
fi
BABS=$(cd "$B" && pwd) || exit 1

TMP=$(mktemp -d "${TMPDIR:-/tmp}/raycalc-test.XXXXXX") || exit 1
trap 'rm -rf "$TMP"' EXIT
trap 'rm -rf "$TMP"; exit 1' HUP INT TERM
LOG=$TMP/log
: >"$LOG"

# section FILE: print and log a finished section's output.
section() {
	cat "$1"
	cat "$1" >>"$LOG"
}

# same FILE1 FILE2: true if the two files are byte for byte equal.
# (cmp is not in coreutils; the trailing x keeps final newlines.)
same() {
	[ "$(cat "$1"; echo x)" = "$(cat "$2"; echo x)" ]
}

# firstdiff EXPECTED GOT: describe the first differing line.
firstdiff() {
	awk -v ef="$1" -v gf="$2" '
	function q(s) { gsub(/\\/, "\\\\", s); gsub(/"/, "\\\"", s)
		gsub(/\t/, "\\t", s); return "\"" s "\"" }
	BEGIN {
		n = 0
		for (;;) {
			a = (getline x < ef); b = (getline y < gf); n++
			if (a <= 0 && b <= 0) { print "final newline differs"; exit }
			if (a <= 0) { print "line " n ": expected end of output, got " q(y); exit }
			if (b <= 0) { print "line " n ": expected " q(x) ", got end of output"; exit }
			if (x != y) { print "line " n ": expected " q(x) ", got " q(y); exit }
		}
	}'
}

# UNESC: an awk function unesc(s) undoing mdoc's escapes (\e a
# backslash, \- a minus, \& nothing), for the man page sections below.
UNESC='
function unesc(s,    r, c, i) {
	r = ""
	for (i = 1; i <= length(s); i++) {
		c = substr(s, i, 1)
		if (c == "\\" && i < length(s)) {
			c = substr(s, i + 1, 1)
			if (c == "e") { r = r "\\"; i++; continue }
			if (c == "-") { r = r "-"; i++; continue }
			if (c == "&") { i++; continue }
			c = "\\"
		}
		r = r c
	}
	return r
}
'

# have TOOL: true if TOOL is installed and not named in
# RAYCALC_TEST_MISSING.
have() {
	case " ${RAYCALC_TEST_MISSING:-} " in
	*" $1 "*) return 1 ;;
	esac
	command -v "$1" >/dev/null 2>&1
}

# skip_tool ID TOOL WHAT: the check ID (WHAT) cannot run without TOOL: a
# counted skip, or a FAIL under CI=true.
skip_tool() {
	if [ "${CI:-}" = true ]; then
		echo "FAIL $1 $3: $2 not installed (CI=true: a check that cannot run fails)"
	else
		echo "skip $1 $3: $2 not installed"
	fi
}

# indent FILE: a file as "#  " detail lines.
indent() {
	sed 's/^/#  /' "$1"
}

# 1. Unit tests.  Each program prints ok/FAIL lines; a crash or a failing
# exit status without a FAIL line is reported too.  unit T writes T's
# checks to $TMP/T.out; unit T ARG... passes T the arguments.
unit() {
	t=$1
	shift
	out=$TMP/$t.out
	if [ ! -x "$B/$t" ]; then
		echo "FAIL $t: $B/$t was not built" >"$out"
	else
		"$B/$t" "$@" >"$out" 2>&1 </dev/null
		st=$?
		if [ "$st" -ne 0 ] && ! grep -q '^FAIL ' "$out"; then
			echo "FAIL $t-status: $B/$t exited with status $st but printed no FAIL line" >>"$out"
		fi
		if ! grep -q -e '^ok ' -e '^FAIL ' "$out"; then
			echo "FAIL $t-empty: $B/$t printed no check" >>"$out"
		fi
	fi
}
# The verdict sweep takes a third of the suite's time: it runs beside
# the rest, on a second core where there is one, and its section comes
# last.
unit test_verdict &
VPID=$!
for t in test_num test_lib test_stiff test_need test_api test_big test_bigoom test_xround; do
	unit "$t"
	section "$TMP/$t.out"
done
# the table of primitives against --help and the man page
unit test_table "$B/raycalc" man/raycalc.1
section "$TMP/test_table.out"

# 1b. The FMA copies of the kernels against the plain ones: clone_dump
# (tests/clone_dump.c) linked with the library as built and with one
# built without the copies; every line (an input's results, hashed) must
# agree.  Without FMA in the build or the CPU both run the same code.
out=$TMP/clones.out
if [ ! -x "$B/clone_dump" ] || [ ! -x "$B/clone_dump_nofma" ]; then
	echo "FAIL clones: $B/clone_dump or $B/clone_dump_nofma was not built" >"$out"
else
	"$B/clone_dump" 20000 >"$TMP/clone.a" 2>&1 </dev/null
	sa=$?
	"$B/clone_dump_nofma" 20000 >"$TMP/clone.b" 2>&1 </dev/null
	sb=$?
	n=$(wc -l <"$TMP/clone.a" | tr -d ' ')
	if [ "$sa" -ne 0 ] || [ "$sb" -ne 0 ]; then
		echo "FAIL clones: clone_dump exited with $sa and $sb" >"$out"
	elif [ "$n" -lt 100000 ]; then
		echo "FAIL clones: only $n inputs" >"$out"
	elif same "$TMP/clone.a" "$TMP/clone.b"; then
		echo "ok clones the FMA copies give the bits of the plain kernels on $n inputs, every method and 5 need masks" >"$out"
	else
		echo "FAIL clones the FMA copies give the bits of the plain kernels: $(firstdiff "$TMP/clone.b" "$TMP/clone.a")" >"$out"
	fi
fi
section "$out"

# 2. Golden CLI tests.
out=$TMP/tgolden.out
if [ ! -x "$B/tgolden" ]; then
	echo "FAIL tgolden: $B/tgolden was not built" >"$out"
else
	set -- tests/cli/*.t
	if [ ! -f "$1" ]; then
		echo "FAIL tgolden: no tests/cli/*.t files" >"$out"
	else
		"$B/tgolden" "$B" "$@" >"$out" 2>&1 </dev/null
		st=$?
		if [ "$st" -ne 0 ] && ! grep -q '^FAIL ' "$out"; then
			echo "FAIL tgolden-status: $B/tgolden exited with status $st but printed no FAIL line" >>"$out"
		fi
	fi
fi
section "$out"

# 3. The examples: each examples/X.sh run with --brief, its stdout against
# the "# expect: " lines and its status against "# status: N" (default 0).
out=$TMP/examples.out
: >"$out"
n=0
for ex in examples/*.sh; do
	[ -f "$ex" ] || continue
	name=${ex##*/}
	name=${name%.sh}
	n=$((n + 1))
	sed -n 's/^# expect: //p' "$ex" >"$TMP/ex.exp"
	want=$(sed -n 's/^# status: *\([0-9][0-9]*\) *$/\1/p' "$ex" | sed -n 1p)
	[ -n "$want" ] || want=0
	PATH=$BABS:$PATH sh "$ex" --brief >"$TMP/ex.got" 2>"$TMP/ex.err" </dev/null
	st=$?
	why=
	if ! same "$TMP/ex.exp" "$TMP/ex.got"; then
		why="stdout $(firstdiff "$TMP/ex.exp" "$TMP/ex.got")"
	fi
	if [ "$st" -ne "$want" ]; then
		why="${why:+$why; }exit status: expected $want, got $st"
	fi
	if [ -z "$why" ]; then
		echo "ok example-$name $ex --brief" >>"$out"
	else
		echo "FAIL example-$name $ex --brief: $why" >>"$out"
		indent "$TMP/ex.got" >>"$out"
		indent "$TMP/ex.err" >>"$out"
	fi
done
[ "$n" -gt 0 ] || echo "# note: no examples/*.sh" >>"$out"
section "$out"

# 4. The man page's EXAMPLES: every .Bd -literal block whose first line is
# "$ raycalc ..." is a test; the rest of the block is the expected stdout.
# mdoc escapes: \e is a backslash, \- a minus, \& nothing.
out=$TMP/man.out
: >"$out"
MAN=man/raycalc.1
if [ ! -f "$MAN" ]; then
	echo "FAIL man: $MAN does not exist" >"$out"
else
	mkdir "$TMP/man"
	awk -v dir="$TMP/man" "$UNESC"'
	/^\.Bd[ \t]+-literal/ { inbd = 1; first = 1; next }
	inbd && /^\.Ed/ {
		if (cur != "") { close(cur); close(cmdf) }
		inbd = 0; cur = ""; next
	}
	inbd && first {
		first = 0
		line = unesc($0)
		if (line ~ /^\$ raycalc/) {
			k++
			cmdf = dir "/" k ".cmd"; cur = dir "/" k ".exp"
			printf "%s\n", substr(line, 3) > cmdf
			printf "" > cur
		}
		next
	}
	inbd && cur != "" { printf "%s\n", unesc($0) > cur }
	END { print k + 0 > (dir "/count") }
	' "$MAN"
	k=$(cat "$TMP/man/count" 2>/dev/null)
	k=${k:-0}
	if [ "$k" -eq 0 ]; then
		echo "FAIL man: no \"\$ raycalc\" example in $MAN" >>"$out"
	fi
	i=1
	while [ "$i" -le "$k" ]; do
		cmd=$(cat "$TMP/man/$i.cmd")
		PATH=$BABS:$PATH sh -c "$cmd" >"$TMP/man/$i.got" 2>"$TMP/man/$i.err" </dev/null
		st=$?
		if same "$TMP/man/$i.exp" "$TMP/man/$i.got"; then
			echo "ok man-$i $cmd" >>"$out"
		else
			echo "FAIL man-$i $cmd: stdout $(firstdiff "$TMP/man/$i.exp" "$TMP/man/$i.got") (exit status $st)" >>"$out"
			indent "$TMP/man/$i.got" >>"$out"
			indent "$TMP/man/$i.err" >>"$out"
		fi
		i=$((i + 1))
	done
fi
section "$out"

# 4b. The README's examples: in every ``` block, a line "$ CMD" (with
# the lines that follow while CMD ends in | or \) is a test and the lines
# up to the next "$ " or the block's end its stdout, where a line "..."
# stands for any lines (the README shows the derivation's end alone).
# "$ make" and "$ export ..." are the setup the README describes, already
# done here.  The commands run in a scratch directory with tests/ linked
# in (the README's paths are from the top of the tree), so that
# --svg=examples/sphere.svg writes there; that file must then be the
# picture committed under examples/.
out=$TMP/readme.out
: >"$out"
if [ ! -f README.md ]; then
	echo "FAIL readme: README.md does not exist" >"$out"
else
	mkdir "$TMP/readme" "$TMP/readme/run" "$TMP/readme/run/examples"
	ln -s "$(pwd)/tests" "$TMP/readme/run/tests"
	awk -v dir="$TMP/readme" '
	function endcmd() { printf "%s\n", cmd > (dir "/" k ".cmd")
		close(dir "/" k ".cmd"); incmd = 0 }
	/^```/ { inb = !inb; if (cur != "") close(cur); cur = ""; next }
	!inb { next }
	incmd { cmd = cmd "\n" $0; if ($0 !~ /[|\\]$/) endcmd(); next }
	/^\$ / {
		if (cur != "") close(cur)
		cur = ""
		c = substr($0, 3)
		if (c ~ /^(make|export)( |$)/)
			next
		k++
		cur = dir "/" k ".exp"
		printf "" > cur
		cmd = c
		if (c ~ /[|\\]$/) incmd = 1; else endcmd()
		next
	}
	cur != "" { print > cur }
	END { print k + 0 > (dir "/count") }
	' README.md
	k=$(cat "$TMP/readme/count" 2>/dev/null)
	k=${k:-0}
	if [ "$k" -eq 0 ]; then
		echo "FAIL readme: no \"\$ raycalc\" example in README.md" >>"$out"
	fi
	i=1
	while [ "$i" -le "$k" ]; do
		cmd=$(cat "$TMP/readme/$i.cmd")
		(cd "$TMP/readme/run" && PATH=$BABS:$PATH sh -c "$cmd") \
		    >"$TMP/readme/$i.got" 2>"$TMP/readme/$i.err" </dev/null
		st=$?
		# a glob match of lines, "..." the star (the classic
		# backtracking to the last star)
		if awk 'FILENAME == ARGV[1] { e[++ne] = $0; next }
		    { g[++ng] = $0 }
		    END {
			i = 1; j = 1; star = 0
			while (j <= ng) {
				if (i <= ne && e[i] == "...") {
					star = 1; si = ++i; sj = j; continue
				}
				if (i <= ne && e[i] == g[j]) { i++; j++; continue }
				if (star) { i = si; j = ++sj; continue }
				exit 1
			}
			while (i <= ne && e[i] == "...") i++
			exit i <= ne
		    }' "$TMP/readme/$i.exp" "$TMP/readme/$i.got"; then
			echo "ok readme-$i $(head -n 1 "$TMP/readme/$i.cmd")" >>"$out"
		else
			echo "FAIL readme-$i $(head -n 1 "$TMP/readme/$i.cmd"): stdout $(firstdiff "$TMP/readme/$i.exp" "$TMP/readme/$i.got") (exit status $st)" >>"$out"
			indent "$TMP/readme/$i.got" >>"$out"
			indent "$TMP/readme/$i.err" >>"$out"
		fi
		i=$((i + 1))
	done
	for f in "$TMP"/readme/run/examples/*.svg; do
		[ -f "$f" ] || continue
		b=${f##*/}
		if same "examples/$b" "$f"; then
			echo "ok readme-svg-$b README's --svg example writes examples/$b as committed" >>"$out"
		else
			echo "FAIL readme-svg-$b README's --svg example: examples/$b is not what it writes: $(firstdiff "examples/$b" "$f")" >>"$out"
		fi
	done
fi
section "$out"

# 4c. Every pair of options, both orders, on one exercise and one scene
# (issue 12: options that never lie).  A pair is refused (exit 2, one
# "raycalc: " line on stderr, nothing on stdout) exactly when OPTIONS in
# raycalc(1) says it contradicts itself, or when one of the two has no
# meaning there (--any, --all, --explain outside a scene; --svg, --latex
# and --standalone in a scene; --standalone without --latex).  Any other pair must give the same stdout and status in both
# orders, status 0 (both exercises hit), something on stdout, nothing on
# stderr, no nan (and something on stdout but for the status-only brief
# answer of --any); and --json with --brief, -q, --ascii or -u (or, for
# the exercise, --errors) must print the JSON of --json alone: the JSON
# object wins.
out=$TMP/pairs.out
: >"$out"
mkdir "$TMP/pairs"
PO="--json --brief -q --ascii --errors -u --exact --no-exact --method=textbook --method=stable --digits=3 --digits=5 --svg=- --svg=p.svg --latex --standalone --any --all --explain --batch"
# refused MODE A B: true if the pair must be refused (MODE ex or scene)
refused() {
	for o in "$2" "$3"; do
		case $1:$o in
		ex:--any|ex:--all|ex:--explain|scene:--svg=*|scene:--latex|\
		scene:--standalone) return 0 ;;
		esac
	done
	# (--standalone is --latex's: with any other option, it has none)
	case "$2 $3" in
	"--standalone --latex"|"--latex --standalone") ;;
	"--standalone "*|*" --standalone") return 0 ;;
	esac
	case "$2 $3" in
	"--exact --no-exact"|"--method=textbook --method=stable"|\
	"--digits=3 --digits=5"|"--svg=- --svg=p.svg"|\
	"--errors --brief"|"--errors -q"|"--errors --method=textbook"|\
	"--errors --batch")
		return 0 ;;
	esac
	case $1:$2:$3 in
	ex:--json:--svg=-|ex:--brief:--svg=-|ex:-q:--svg=-|\
	ex:--svg=*:--batch|scene:--any:--all|scene:--explain:--batch|\
	ex:--latex:--json|ex:--latex:--brief|ex:--latex:-q|ex:--latex:--svg=-|\
	ex:--latex:--batch|\
	scene:--json:--errors)
		return 0 ;;
	esac
	return 1
}
prun() {	# prun FILE OPTION... : run raycalc in the scratch directory
	f=$1
	shift
	(cd "$TMP/pairs" && printf 'o=0,0,-10 d=0,0,1\n' |
	    "$BABS/raycalc" "$@" $PEX) >"$f.o" 2>"$f.e"
	echo $? >"$f.s"
}
np=0
for mode in ex scene; do
	if [ $mode = ex ]; then
		PEX="sphere o=0,0,-5 d=0,0,1"
	else
		PEX="scene $(pwd)/tests/scenes/basic.scene o=0,0,-10 d=0,0,1"
	fi
	prun "$TMP/pairs/json" --json
	i=0
	for a in $PO; do
		i=$((i + 1))
		j=0
		for b in $PO; do
			j=$((j + 1))
			[ "$j" -gt "$i" ] || continue
			np=$((np + 1))
			prun "$TMP/pairs/1" "$a" "$b"
			prun "$TMP/pairs/2" "$b" "$a"
			s1=$(cat "$TMP/pairs/1.s")
			s2=$(cat "$TMP/pairs/2.s")
			why=
			if refused $mode "$a" "$b" || refused $mode "$b" "$a"; then
				for k in 1 2; do
					e=$TMP/pairs/$k
					if [ "$(cat "$e.s")" != 2 ] || [ -s "$e.o" ] ||
					    [ "$(wc -l <"$e.e")" -ne 1 ] ||
					    ! grep -q '^raycalc: ' "$e.e"; then
						why="$why; order $k: not refused with one message (status $(cat "$e.s"), $(wc -c <"$e.o") bytes out, stderr $(head -c 200 "$e.e"))"
					fi
				done
				what="refused"
			else
				what="accepted"
				same "$TMP/pairs/1.o" "$TMP/pairs/2.o" ||
				    why="$why; the two orders differ: $(firstdiff "$TMP/pairs/1.o" "$TMP/pairs/2.o")"
				[ "$s1" = "$s2" ] || why="$why; statuses $s1 and $s2"
				[ "$s1" = 0 ] || why="$why; status $s1, not 0 (a hit): $(head -c 200 "$TMP/pairs/1.e")"
				# (the brief answer of an occlusion query is its
				# status alone, as grep -q's)
				case $mode:$a:$b in
				scene:--brief:--any|scene:-q:--any) ;;
				*) [ -s "$TMP/pairs/1.o" ] ||
				    why="$why; nothing on stdout" ;;
				esac
				[ -s "$TMP/pairs/1.e" ] && why="$why; stderr: $(head -c 200 "$TMP/pairs/1.e")"
				grep -qiw 'nan' "$TMP/pairs/1.o" && why="$why; nan on stdout"
				case $mode:$a:$b in
				*:--json:--brief|*:--json:-q|*:--json:--ascii|\
				*:--json:-u|ex:--json:--errors)
					same "$TMP/pairs/json.o" "$TMP/pairs/1.o" ||
					    why="$why; not the JSON of --json alone: $(firstdiff "$TMP/pairs/json.o" "$TMP/pairs/1.o")" ;;
				esac
			fi
			if [ -n "$why" ]; then
				echo "FAIL pairs-$mode $a $b ($what)${why}" >>"$out"
			fi
		done
	done
done
grep -q FAIL "$out" ||
    echo "ok pairs every pair of $(echo $PO | wc -w) options in both orders, on an exercise and a scene ($((np / 2)) pairs each): refused exactly as raycalc(1) says, else order-free and the JSON winning" >>"$out"
section "$out"

# 4d. --latex on every example (issue 15): each examples/X.sh run with
# --latex and with --latex --exact, the exit status that of "# status:";
# every align* block of
# the output typeset by KaTeX with throwOnError (tests/katex_check.js),
# and, where pdflatex is installed, the --latex --standalone document
# compiled.  KaTeX is installed with npm into a test-only folder,
# git-ignored: build/katex (RAYCALC_KATEX_DIR overrides), once.  Without
# node or npm, or when npm cannot install katex, the KaTeX check is a
# skip, and under CI=true a FAIL; without pdflatex the compile is a
# counted skip (.ci/run installs it, so CI compiles them).
out=$TMP/latex.out
: >"$out"
mkdir "$TMP/latex"
nl=0
for ex in examples/[0-9]*.sh; do
	[ -f "$ex" ] || continue
	name=${ex##*/}
	name=${name%.sh}
	want=$(sed -n 's/^# status: *\([0-9][0-9]*\) *$/\1/p' "$ex" | sed -n 1p)
	[ -n "$want" ] || want=0
	PATH=$BABS:$PATH sh "$ex" --latex >"$TMP/latex/$name.tex" 2>"$TMP/latex/$name.err" </dev/null
	st=$?
	PATH=$BABS:$PATH sh "$ex" --latex --exact >"$TMP/latex/$name-exact.tex" 2>>"$TMP/latex/$name.err" </dev/null
	st2=$?
	[ "$st2" -eq "$st" ] || st="$st (--exact: $st2)"
	PATH=$BABS:$PATH sh "$ex" --latex --standalone >"$TMP/latex/$name-doc.tex" 2>>"$TMP/latex/$name.err" </dev/null
	if [ "$st" != "$want" ] || [ -s "$TMP/latex/$name.err" ] ||
	    ! grep -q '^\\begin{align\*}$' "$TMP/latex/$name.tex"; then
		echo "FAIL latex-$name $ex --latex: exit status $st (expected $want), $(head -c 200 "$TMP/latex/$name.err")" >>"$out"
	else
		echo "ok latex-$name $ex --latex (and --exact): exit status $st, align* blocks" >>"$out"
	fi
	nl=$((nl + 1))
done
[ "$nl" -gt 0 ] || echo "FAIL latex: no examples/*.sh" >>"$out"
KATEX_DIR=${RAYCALC_KATEX_DIR:-build/katex}
if ! have node; then
	skip_tool latex-katex node "KaTeX typesets the --latex output of every example" >>"$out"
elif [ ! -f "$KATEX_DIR/node_modules/katex/package.json" ] && ! have npm; then
	skip_tool latex-katex npm "KaTeX typesets the --latex output of every example (npm installs katex)" >>"$out"
else
	if [ ! -f "$KATEX_DIR/node_modules/katex/package.json" ]; then
		mkdir -p "$KATEX_DIR"
		(cd "$KATEX_DIR" && npm install --no-audit --no-fund --no-save \
		    --silent katex) >"$TMP/npm.log" 2>&1 </dev/null
	fi
	if [ ! -f "$KATEX_DIR/node_modules/katex/package.json" ]; then
		if [ "${CI:-}" = true ]; then
			echo "FAIL latex-katex KaTeX typesets the --latex output of every example: npm could not install katex into $KATEX_DIR (CI=true: a check that cannot run fails)" >>"$out"
		else
			echo "skip latex-katex KaTeX typesets the --latex output of every example: npm could not install katex into $KATEX_DIR" >>"$out"
		fi
		indent "$TMP/npm.log" >>"$out"
	else
		ls "$TMP"/latex/*.tex | grep -v -e '-doc\.tex$' >"$TMP/latex.list"
		# shellcheck disable=SC2046
		node tests/katex_check.js "$KATEX_DIR" katex $(cat "$TMP/latex.list") \
		    >>"$out" 2>&1 </dev/null
	fi
fi
if have pdflatex; then
	for f in "$TMP"/latex/*-doc.tex; do
		name=${f##*/}
		name=${name%-doc.tex}
		if (cd "$TMP/latex" && pdflatex -interaction=nonstopmode \
		    -halt-on-error "$name-doc.tex") >"$TMP/latex/$name.log" 2>&1 </dev/null &&
		    [ -s "$TMP/latex/$name-doc.pdf" ]; then
			echo "ok pdflatex-$name the --latex --standalone document of examples/$name.sh compiles" >>"$out"
		else
			echo "FAIL pdflatex-$name the --latex --standalone document of examples/$name.sh compiles: $(grep -m 1 '^!' "$TMP/latex/$name.log")" >>"$out"
		fi
	done
else
	echo "skip pdflatex the --latex --standalone documents of the examples compile: pdflatex not installed" >>"$out"
fi
section "$out"

# 4e. Every SVG that the examples and the golden tests draw (issue 15):
# well-formed XML (xmllint --noout), and rendered by a real renderer
# (rsvg-convert) to a PNG that is not blank, more than one colour
# (tests/png_check.js, node).  The examples draw with --svg=FILE; the
# golden tests' pictures are those of each "$ raycalc ... --svg=- ..."
# line of tests/cli/*.t (its command up to the first "|"), with the
# committed examples/*.svg beside them.  A missing xmllint, rsvg-convert
# or node is a skip, and under CI=true a FAIL.
out=$TMP/svgcheck.out
: >"$out"
mkdir "$TMP/svg"
for ex in examples/[0-9]*.sh; do
	[ -f "$ex" ] || continue
	name=${ex##*/}
	name=${name%.sh}
	PATH=$BABS:$PATH sh "$ex" --brief --svg="$TMP/svg/ex-$name.svg" \
	    >/dev/null 2>"$TMP/svg/err" </dev/null
	[ -s "$TMP/svg/ex-$name.svg" ] ||
	    echo "FAIL svg-draw-$name $ex --svg=FILE writes no picture: $(head -c 200 "$TMP/svg/err")" >>"$out"
done
for f in examples/*.svg; do
	[ -f "$f" ] || continue
	b=${f##*/}
	cp "$f" "$TMP/svg/committed-${b%.svg}.svg"
done
sed -n 's/^\$ \(raycalc [^|]*--svg=- [^|]*\).*/\1/p' tests/cli/*.t |
    grep -v -e '--json' -e '--brief' -e '--latex' -e '-q ' | sort -u >"$TMP/svg/cmds"
k=0
while read -r cmd; do
	k=$((k + 1))
	(cd "$TMP/svg" && PATH=$BABS:$PATH sh -c "$cmd") >"$TMP/svg/golden-$k.svg" 2>/dev/null </dev/null
	# (an input the tests refuse draws nothing: no picture to check)
	[ -s "$TMP/svg/golden-$k.svg" ] || rm -f "$TMP/svg/golden-$k.svg"
done <"$TMP/svg/cmds"
nsvg=$(ls "$TMP"/svg/*.svg 2>/dev/null | wc -l)
if ! have xmllint; then
	skip_tool svg-xml xmllint "every SVG of the examples and golden tests is well-formed" >>"$out"
else
	bad=
	for f in "$TMP"/svg/*.svg; do
		xmllint --noout "$f" >"$TMP/svg/xml.err" 2>&1 ||
		    bad="$bad ${f##*/}: $(head -n 1 "$TMP/svg/xml.err");"
	done
	if [ -z "$bad" ] && [ "$nsvg" -gt 0 ]; then
		echo "ok svg-xml every SVG of the examples and golden tests is well-formed ($nsvg pictures, xmllint --noout)" >>"$out"
	else
		echo "FAIL svg-xml every SVG of the examples and golden tests is well-formed ($nsvg pictures):$bad" >>"$out"
	fi
fi
if ! have rsvg-convert; then
	skip_tool svg-render rsvg-convert "every SVG renders to a PNG that is not blank" >>"$out"
elif ! have node; then
	skip_tool svg-render node "every SVG renders to a PNG that is not blank" >>"$out"
else
	for f in "$TMP"/svg/*.svg; do
		if ! rsvg-convert -f png -o "${f%.svg}.png" "$f" \
		    >"$TMP/svg/rsvg.err" 2>&1 </dev/null; then
			b=${f##*/}
			echo "FAIL svg-render-${b%.svg} rsvg-convert $b: $(head -n 1 "$TMP/svg/rsvg.err")" >>"$out"
			rm -f "${f%.svg}.png"
		fi
	done
	node tests/png_check.js svg-render "$TMP"/svg/*.png >>"$out" 2>&1 </dev/null
fi
section "$out"

# 5. Man page lint with groff: no warning at all.
out=$TMP/lint.out
if have groff; then
	groff -ww -z -mdoc "$MAN" >"$TMP/lint.got" 2>&1
	st=$?
	if [ "$st" -eq 0 ] && [ ! -s "$TMP/lint.got" ]; then
		echo "ok man-lint groff -ww -z -mdoc $MAN" >"$out"
	else
		echo "FAIL man-lint groff -ww -z -mdoc $MAN: status $st, $(sed -n 1p "$TMP/lint.got")" >"$out"
		indent "$TMP/lint.got" >>"$out"
	fi
	# The library's page (issue 7): with -mandoc, as a user's man(1) would.
	groff -ww -z -mandoc man/raycalc.3 >"$TMP/lint3.got" 2>&1
	st=$?
	if [ "$st" -eq 0 ] && [ ! -s "$TMP/lint3.got" ]; then
		echo "ok man-lint-3 groff -ww -z -mandoc man/raycalc.3" >>"$out"
	else
		echo "FAIL man-lint-3 groff -ww -z -mandoc man/raycalc.3: status $st, $(sed -n 1p "$TMP/lint3.got")" >>"$out"
		indent "$TMP/lint3.got" >>"$out"
	fi
	# Quotes that open and never close, as ".Pq Qq a , Qq b" renders
	# them ("a, "b""): every quoted word of the rendered pages is
	# closed before the next one opens.
	for m in "$MAN" man/raycalc.3; do
		groff -mandoc -Tutf8 -P-cbou "$m" 2>/dev/null |
		    grep -n -E '"[A-Za-z_.]+, "|"""|[a-z]""' >"$TMP/quote.got"
		if [ -s "$TMP/quote.got" ]; then
			echo "FAIL man-quotes $m: a quote that opens and does not close: $(sed -n 1p "$TMP/quote.got")" >>"$out"
		else
			echo "ok man-quotes $m: every quotation renders closed" >>"$out"
		fi
	done
else
	skip_tool man-lint groff "groff -ww -z on man/raycalc.1 and raycalc.3" >"$out"
fi
section "$out"

# 5b. The step lists of DESCRIPTION against the derivation as printed:
# for each primitive, the numbers of the steps the man page lists (lines
# "N." in the literal blocks of its .Ss section) and those the program
# prints (--ascii lines "N."), on a case per outcome.  One case per
# primitive must print exactly the listed steps, every other case a
# subset, so a step added to one and not the other fails here.
out=$TMP/steps.out
: >"$out"
man_steps() {
	awk -v P="$1" '/^\.Ss /{ s = ($2 == P) } s && /^\.Bd -literal/ { b = 1; next }
	    s && /^\.Ed/ { b = 0 } s && b { n = split($0, w, /[.] /)
	    for (i = 1; i < n; i++) if (w[i] ~ /(^|[ ,])[0-9]+$/) {
		x = w[i]; sub(/.*[ ,]/, "", x); print x } }' "$MAN" | sort -n -u | tr '\n' ' '
}
got_steps() {
	"$B/raycalc" --ascii "$@" 2>/dev/null | sed -n 's/^\([0-9][0-9]*\)\. .*/\1/p' |
	    sort -n -u | tr '\n' ' '
}
# step_case ID PRIM full|part WORDS...: the case's steps against the list
step_case() {
	id=$1 prim=$2 kind=$3
	shift 3
	want=$(man_steps "$prim")
	got=$(got_steps "$prim" "$@")
	if [ -z "$got" ]; then
		echo "FAIL $id $prim $*: no numbered step printed" >>"$out"
		return
	fi
	if [ "$kind" = full ]; then
		if [ "$got" = "$want" ]; then
			echo "ok $id $prim $*: steps $got as the man page lists" >>"$out"
		else
			echo "FAIL $id $prim $*: prints steps $got, the man page lists $want" >>"$out"
		fi
		return
	fi
	for k in $got; do
		case " $want " in
		*" $k "*) ;;
		*) echo "FAIL $id $prim $*: prints step $k, the man page lists $want" >>"$out"
		   return ;;
		esac
	done
	echo "ok $id $prim $*: steps $got among the man page's $want" >>"$out"
}
step_case manstep-1.1 sphere full o=0,0,0 d=0,0,1
step_case manstep-1.5 sphere part o=0,0,-5 d=0,0,1
step_case manstep-1.2 sphere part o=1,0,-5 d=0,0,1
step_case manstep-1.3 sphere part o=3,0,-5 d=0,0,1
step_case manstep-1.4 sphere part o=0,0,5 d=0,0,1
step_case manstep-2.1 plane full o=0,0,-5 d=0,0,1 n=0,0,1 D=0 tmin=1
step_case manstep-2.4 plane part o=0,0,-5 d=0,0,1 n=0,0,1 D=0
step_case manstep-2.2 plane part o=0,0,-5 d=1,0,0 n=0,0,1 D=0
step_case manstep-2.3 plane part o=0,0,5 d=0,0,1 n=0,0,1 D=0
step_case manstep-3.1 triangle full o=0.2,0.2,-5 d=0,0,1 A=0,0,0 B=1,0,0 C=0,1,0
step_case manstep-3.2 triangle part o=2,2,-5 d=0,0,1 A=0,0,0 B=1,0,0 C=0,1,0
step_case manstep-3.3 triangle part o=0,0,-5 d=1,0,0 A=0,0,0 B=1,0,0 C=0,1,0
step_case manstep-4.1 box full o=-5,0.5,0.5 d=1,0,0 min=0,0,0 max=1,1,1
step_case manstep-4.2 box part o=-5,3,0.5 d=1,0,0 min=0,0,0 max=1,1,1
step_case manstep-4.3 box part o=5,0.5,0.5 d=1,0,0 min=0,0,0 max=1,1,1
step_case manstep-5.1 cylinder full o=-5,0,1 d=1,0,0 h=2
step_case manstep-5.2 cylinder part o=-5,0,0 d=1,0,0
step_case manstep-5.3 cylinder part o=-5,3,0 d=1,0,0
step_case manstep-5.4 cylinder part o=0,0,-5 d=0,0,1 h=2
step_case manstep-5.5 cylinder part o=0.5,0,0 d=0,0,1
step_case manstep-6.1 barycentric full A=0,0 B=1,0 C=0,1 p=0.2,0.2
step_case manstep-6.2 barycentric full A=0,0,0 B=1,0,0 C=0,1,0 p=0.2,0.2,1
step_case manstep-6.3 barycentric part A=0,0 B=1,0 C=0,1 p=2,2
step_case manstep-7.1 quad full o=1,1,5 d=0,0,-1 Q=0,0,0 u=4,0,0 v=0,2,0 tmin=1
step_case manstep-7.2 quad part o=5,1,5 d=0,0,-1 Q=0,0,0 u=4,0,0 v=0,2,0
step_case manstep-7.3 quad part o=1,1,5 d=1,0,0 Q=0,0,0 u=4,0,0 v=0,2,0
step_case manstep-7.4 quad part o=1,1,-5 d=0,0,-1 Q=0,0,0 u=4,0,0 v=0,2,0
section "$out"

# 6. Link-time leave-out: a sphere-only program must not pull in the code
# of the other primitives from libraycalc.a.
out=$TMP/nm.out
: >"$out"
if ! have nm; then
	skip_tool link nm "example_sphere leaves out the other primitives" >"$out"
elif [ ! -x "$B/example_sphere" ]; then
	echo "FAIL link-1 $B/example_sphere: not built (from examples/sphere_only.c)" >"$out"
else
	if nm "$B/example_sphere" >"$TMP/nm.got" 2>"$TMP/nm.err"; then
		i=1
		for sym in rc_ray_triangle rc_ray_box rc_ray_cylinder rc_ray_plane rc_barycentric \
		    rc_ray_disk rc_ray_quad; do
			# defined symbols: any type but U (undefined) or w/v (weak undefined)
			hits=$(awk -v s="$sym" 'index($NF, s) && $(NF-1) !~ /^[Uwv]$/ { print $NF }' "$TMP/nm.got" | tr '\n' ' ')
			if [ -z "$hits" ]; then
				echo "ok link-$i example_sphere leaves out $sym" >>"$out"
			else
				echo "FAIL link-$i example_sphere leaves out $sym: defines $hits" >>"$out"
			fi
			i=$((i + 1))
		done
	else
		echo "FAIL link-1 nm $B/example_sphere: $(sed -n 1p "$TMP/nm.err")" >"$out"
	fi
fi
section "$out"

# 7. raycalc bench --quick --json: structure and the machine-independent
# relations (tests/bench_check.sh); never absolute timings.
out=$TMP/bench.out
if [ ! -f tests/bench_check.sh ]; then
	echo "FAIL bench: tests/bench_check.sh does not exist" >"$out"
else
	sh tests/bench_check.sh "$B" >"$out" 2>&1 </dev/null
fi
section "$out"

# 7. The EXAMPLES program of raycalc.3: its first literal block is a
# complete program, compiled against $B/libraycalc.a (with the sanitizer
# flags of "make check" when it runs us: RC_CHECK_CFLAGS), run, and its
# stdout compared with the second block.
out=$TMP/man3.out
CC=${CC:-cc}
MAN3=man/raycalc.3
if [ ! -f "$MAN3" ]; then
	echo "FAIL man3-example: $MAN3 does not exist" >"$out"
else
	awk -v dir="$TMP" "$UNESC"'
	/^\.Sh / { ex = ($0 ~ /^\.Sh EXAMPLES/) }
	ex && /^\.Bd[ \t]+-literal/ { n++; inbd = 1; next }
	inbd && /^\.Ed/ { inbd = 0; next }
	inbd && n == 1 { print unesc($0) > (dir "/man3.c") }
	inbd && n == 2 { print unesc($0) > (dir "/man3.exp") }
	' "$MAN3"
	if [ ! -s "$TMP/man3.c" ] || [ ! -f "$TMP/man3.exp" ]; then
		echo "FAIL man3-example: no program and output blocks in EXAMPLES of $MAN3" >"$out"
	elif ! $CC -std=c11 -Ilib $RC_CHECK_CFLAGS -o "$TMP/man3" "$TMP/man3.c" \
	    "$B/libraycalc.a" -lm >"$TMP/man3.err" 2>&1; then
		echo "FAIL man3-example: $CC cannot build the EXAMPLES program of $MAN3" >"$out"
		indent "$TMP/man3.err" >>"$out"
	else
		"$TMP/man3" >"$TMP/man3.got" 2>"$TMP/man3.err" </dev/null
		st=$?
		if [ "$st" -eq 0 ] && same "$TMP/man3.exp" "$TMP/man3.got"; then
			echo "ok man3-example the EXAMPLES program of $MAN3 prints its output block" >"$out"
		else
			echo "FAIL man3-example the EXAMPLES program of $MAN3: exit status $st, stdout $(firstdiff "$TMP/man3.exp" "$TMP/man3.got")" >"$out"
			indent "$TMP/man3.got" >>"$out"
			indent "$TMP/man3.err" >>"$out"
		fi
	fi
fi
section "$out"

# 8. --help and --version against the manual: the usage lines of --help
# are the SYNOPSIS of raycalc.1 (as groff renders it), every option of
# the help is an option of the man page's OPTIONS and back, and
# --version prints "raycalc VERSION" with the Makefile's VERSION.
out=$TMP/usage.out
: >"$out"
"$B/raycalc" --help >"$TMP/help.got" 2>&1 </dev/null
vers=$(sed -n 's/^VERSION *= *//p' Makefile)
"$B/raycalc" --version >"$TMP/version.got" 2>&1 </dev/null
if [ "$(cat "$TMP/version.got")" = "raycalc $vers" ]; then
	echo "ok usage-1 --version prints raycalc $vers" >>"$out"
else
	echo "FAIL usage-1 --version prints raycalc $vers: got \"$(sed -n 1p "$TMP/version.got")\"" >>"$out"
fi
if have groff; then
	groff -mandoc -Tascii -P-c -P-b -P-u man/raycalc.1 2>/dev/null |
	    awk '/^SYNOPSIS/ { s = 1; next } /^[A-Z]/ { s = 0 } s && NF' |
	    sed 's/^ *//; s/ *$//' >"$TMP/synopsis"
	sed -n '1,/^$/p' "$TMP/help.got" | sed 's/^usage: *//; s/^ *//; s/ *$//' |
	    awk 'NF' >"$TMP/usage"
	if [ -s "$TMP/usage" ] && same "$TMP/synopsis" "$TMP/usage"; then
		echo "ok usage-2 the usage lines of --help are the SYNOPSIS of raycalc.1" >>"$out"
	else
		echo "FAIL usage-2 the usage lines of --help are the SYNOPSIS of raycalc.1: $(firstdiff "$TMP/synopsis" "$TMP/usage")" >>"$out"
		indent "$TMP/usage" >>"$out"
	fi
else
	skip_tool usage-2 groff "the usage lines of --help are the SYNOPSIS of raycalc.1" >>"$out"
fi
# Options: "-x" and "--word" at the start of a help line (after spaces,
# or after "-x, "); in the man page, ".It Fl" items of OPTIONS.
sed -n 's/^  *\(-[a-zA-Z], \)\{0,1\}\(--*[a-z][a-z-]*\).*/\1\2/p' "$TMP/help.got" |
    tr ',' '\n' | sed 's/^ *//' | awk 'NF' | sort -u >"$TMP/help.opts"
sed -n '/^\.Sh OPTIONS/,/^\.Sh /p' man/raycalc.1 | sed -n 's/^\.It Fl //p' |
    sed 's/ Ns .*//; s/ , Fl /\n/g' | tr -s ' \n' '\n' | sed 's/^/-/; s/,$//' |
    awk 'NF' | sort -u >"$TMP/man.opts"
if [ -s "$TMP/help.opts" ] && same "$TMP/help.opts" "$TMP/man.opts"; then
	echo "ok usage-3 the options of --help are those of OPTIONS in raycalc.1" >>"$out"
else
	echo "FAIL usage-3 the options of --help are those of OPTIONS in raycalc.1: only in --help: $(comm -23 "$TMP/help.opts" "$TMP/man.opts" | tr '\n' ' ')only in raycalc.1: $(comm -13 "$TMP/help.opts" "$TMP/man.opts" | tr '\n' ' ')" >>"$out"
fi
section "$out"

# 9. Fuzzer findings, replayed through the CLI: each
# tests/fuzz/regress/cli/NAME.args holds one line of raycalc arguments
# (plain words, no quoting; '#' lines are comments), run in the default,
# --json and --brief modes.  Whatever the answer, raycalc must exit 0, 1
# or 2, print no sanitizer report, and print no NaN ("nan" in text,
# "null" in JSON).
out=$TMP/regress.out
: >"$out"
n=0
for f in tests/fuzz/regress/cli/*.args; do
	[ -f "$f" ] || continue
	name=${f##*/}
	name=${name%.args}
	args=$(grep -v '^#' "$f" | awk 'NF' | sed -n 1p)
	for mode in text json brief; do
		case $mode in
		text) opt= ;;
		json) opt=--json ;;
		brief) opt=--brief ;;
		esac
		n=$((n + 1))
		# shellcheck disable=SC2086
		"$B/raycalc" $opt $args >"$TMP/rg.out" 2>"$TMP/rg.err" </dev/null
		st=$?
		why=
		[ "$st" -le 2 ] || why="exit status $st"
		if grep -q -e 'Sanitizer' -e 'runtime error' "$TMP/rg.err"; then
			why="${why:+$why; }sanitizer: $(grep -m1 -e 'ERROR' -e 'runtime error' "$TMP/rg.err")"
		fi
		if [ "$mode" = json ] && grep -q 'null' "$TMP/rg.out"; then
			why="${why:+$why; }null in the JSON"
		elif [ "$mode" != json ] && grep -q -w -i 'nan' "$TMP/rg.out"; then
			why="${why:+$why; }nan in the output"
		fi
		if [ -z "$why" ]; then
			echo "ok fuzz-regress-$name-$mode raycalc $opt $(printf '%.60s' "$args")" >>"$out"
		else
			echo "FAIL fuzz-regress-$name-$mode raycalc $opt $(printf '%.60s' "$args"): $why" >>"$out"
			sed -n 1,6p "$TMP/rg.out" | indent /dev/stdin >>"$out"
			sed -n 1,6p "$TMP/rg.err" | indent /dev/stdin >>"$out"
		fi
	done
done
[ "$n" -gt 0 ] || echo "# note: no tests/fuzz/regress/cli/*.args" >>"$out"
section "$out"

# 10. The bash completion: it parses, and its tables are raycalc's own:
# per primitive, the parameter names (raycalc lists them when a name is
# unknown) and the methods (listed when a method is unknown).
out=$TMP/completion.out
: >"$out"
COMP=cli/raycalc.bash
if ! have bash; then
	skip_tool completion bash "the bash completion" >"$out"
elif ! bash -n "$COMP" >"$TMP/comp.err" 2>&1; then
	echo "FAIL completion-1 bash -n $COMP" >"$out"
	indent "$TMP/comp.err" >>"$out"
else
	echo "ok completion-1 bash -n $COMP" >"$out"
	i=1
	PRIMS=$("$B/raycalc" --list | awk '{print $1}')
	for prim in $PRIMS; do
		i=$((i + 1))
		# The names, without aliases, as raycalc lists them.
		want=$("$B/raycalc" "$prim" zzz=1 2>&1 >/dev/null </dev/null |
		    sed -n 's/.*unknown parameter for [a-z]* (\(.*\))$/\1/p' | tr -d ',')
		got=$(PATH="$B:$PATH" bash -c '. "$1"; _raycalc_params "$2"' sh "$COMP" "$prim" |
		    sed 's/|[a-zA-Z]*//g')
		if [ -n "$want" ] && [ "$want" = "$got" ]; then
			echo "ok completion-$i $prim parameters: $got" >>"$out"
		else
			echo "FAIL completion-$i $prim parameters: raycalc says \"$want\", the completion \"$got\"" >>"$out"
		fi
		i=$((i + 1))
		want=$("$B/raycalc" --method=zzz "$prim" 2>&1 >/dev/null </dev/null |
		    sed -n 's/.*unknown method for [a-z]* (\(.*\))$/\1/p' | tr -d ',')
		got=$(PATH="$B:$PATH" bash -c '. "$1"; _raycalc_methods "$2"' sh "$COMP" "$prim")
		if [ -n "$want" ] && [ "$want" = "$got" ]; then
			echo "ok completion-$i $prim methods: $got" >>"$out"
		else
			echo "FAIL completion-$i $prim methods: raycalc says \"$want\", the completion \"$got\"" >>"$out"
		fi
	done
	# Every alias the completion offers is one raycalc knows.
	i=$((i + 1))
	bad=
	for prim in $PRIMS; do
		for a in $(PATH="$B:$PATH" bash -c '. "$1"; _raycalc_params "$2"' sh "$COMP" "$prim" |
		    tr ' ' '\n' | sed -n 's/.*|//p'); do
			"$B/raycalc" "$prim" "$a=1" 2>&1 >/dev/null </dev/null |
			    grep -q 'unknown parameter' && bad="$bad $prim:$a"
		done
	done
	if [ -z "$bad" ]; then
		echo "ok completion-$i every alias in the completion is a raycalc parameter" >>"$out"
	else
		echo "FAIL completion-$i every alias in the completion is a raycalc parameter:$bad" >>"$out"
	fi
	# The options: what _raycalc offers for the line "raycalc ... -",
	# one a line, without the "=" of --method= and --digits=.
	comp_opts() {
		PATH="$B:$PATH" bash -c '. "$1"; COMP_LINE=$2; COMP_POINT=${#COMP_LINE}
		    read -ra COMP_WORDS <<<"$COMP_LINE"; COMP_CWORD=$((${#COMP_WORDS[@]} - 1))
		    _raycalc; printf "%s\n" "${COMPREPLY[@]}"' sh "$COMP" "$1" |
		    sed 's/=$//' | awk 'NF' | sort -u
	}
	# Before a primitive or scene: every option of --help ($TMP/help.opts,
	# section 8), --any and --all among them.
	i=$((i + 1))
	comp_opts "raycalc -" >"$TMP/comp.opts"
	miss=$(comm -23 "$TMP/help.opts" "$TMP/comp.opts" | tr '\n' ' ')
	if [ -s "$TMP/help.opts" ] && [ -z "$miss" ]; then
		echo "ok completion-$i every option of --help is offered" >>"$out"
	else
		echo "FAIL completion-$i every option of --help is offered: missing $miss" >>"$out"
	fi
	# After a primitive, and after "scene FILE": every option offered is
	# one raycalc accepts there (--any and --all are a scene's, --batch a
	# primitive's).
	for ctx in "sphere:sphere o=0,0,-5 d=0,0,1" \
	    "scene F:scene tests/scenes/basic.scene o=0,0,-10 d=0,0,1"; do
		i=$((i + 1))
		words=${ctx%%:*}
		args=${ctx#*:}
		bad=
		for o in $(comp_opts "raycalc $words -"); do
			case $o in
			--method) o=--method=stable ;;
			--digits) o=--digits=3 ;;
			esac
			# shellcheck disable=SC2086
			"$B/raycalc" "$o" $args >/dev/null 2>"$TMP/comp.err" </dev/null
			grep -q 'unknown option' "$TMP/comp.err" && bad="$bad $o"
		done
		if [ -z "$bad" ]; then
			echo "ok completion-$i every option offered after \"raycalc $words\" is accepted there" >>"$out"
		else
			echo "FAIL completion-$i every option offered after \"raycalc $words\" is accepted there: unknown$bad" >>"$out"
		fi
	done
	# After "bench": the options of its usage line and --help, no other.
	i=$((i + 1))
	"$B/raycalc" bench --help 2>&1 </dev/null | sed -n 1p | tr ' []' '\n\n\n' |
	    sed -n 's/^\(--[a-z]*\).*/\1/p' >"$TMP/bench.opts"
	echo --help >>"$TMP/bench.opts"
	sort -u "$TMP/bench.opts" -o "$TMP/bench.opts"
	comp_opts "raycalc bench -" >"$TMP/comp.opts"
	if [ "$(wc -l <"$TMP/bench.opts")" -gt 1 ] && same "$TMP/bench.opts" "$TMP/comp.opts"; then
		echo "ok completion-$i after bench, the options of raycalc bench --help" >>"$out"
	else
		echo "FAIL completion-$i after bench, the options of raycalc bench --help: want $(tr '\n' ' ' <"$TMP/bench.opts")got $(tr '\n' ' ' <"$TMP/comp.opts")" >>"$out"
	fi
fi
section "$out"

# 11. make install into a temporary DESTDIR with a temporary PREFIX: the
# files are there, the installed raycalc runs, examples/sphere_only.c
# builds against the installed copy with pkg-config (PKG_CONFIG_PATH and
# PKG_CONFIG_SYSROOT_DIR, the usual way into a DESTDIR) and runs, and
# make uninstall leaves no file behind.
out=$TMP/install.out
: >"$out"
if ! have make; then
	skip_tool install make "make install and make uninstall" >"$out"
else
	D=$TMP/destdir
	P=/opt/raycalc-test
	mkdir "$D"
	if ! make install B="$B" DESTDIR="$D" PREFIX="$P" >"$TMP/inst.log" 2>&1 </dev/null; then
		echo "FAIL install-1 make install DESTDIR=... PREFIX=$P" >>"$out"
		indent "$TMP/inst.log" >>"$out"
	else
		echo "ok install-1 make install DESTDIR=... PREFIX=$P" >>"$out"
		i=1
		for f in bin/raycalc lib/libraycalc.a include/raycalc.h \
		    share/man/man1/raycalc.1 share/man/man3/raycalc.3 \
		    lib/pkgconfig/raycalc.pc share/bash-completion/completions/raycalc; do
			i=$((i + 1))
			if [ -f "$D$P/$f" ]; then
				echo "ok install-$i $P/$f installed" >>"$out"
			else
				echo "FAIL install-$i $P/$f installed: missing" >>"$out"
			fi
		done
		(cd "$D" && find . -type f | sort) >"$TMP/inst.files"
		i=$((i + 1))
		nf=$(awk 'END { print NR }' "$TMP/inst.files")
		if [ "$nf" -eq 7 ]; then
			echo "ok install-$i exactly 7 files installed" >>"$out"
		else
			echo "FAIL install-$i exactly 7 files installed: $nf" >>"$out"
			indent "$TMP/inst.files" >>"$out"
		fi
		i=$((i + 1))
		if [ "$("$D$P/bin/raycalc" --brief sphere o=0,0,-5 d=0,0,1 2>&1)" = "4 0 0 -1" ]; then
			echo "ok install-$i the installed raycalc runs" >>"$out"
		else
			echo "FAIL install-$i the installed raycalc runs" >>"$out"
		fi
		i=$((i + 1))
		if grep -q "^prefix=$P\$" "$D$P/lib/pkgconfig/raycalc.pc" &&
		    grep -q "^Version: $(sed -n 's/^VERSION *= *//p' Makefile)\$" "$D$P/lib/pkgconfig/raycalc.pc"; then
			echo "ok install-$i raycalc.pc has the prefix and the version" >>"$out"
		else
			echo "FAIL install-$i raycalc.pc has the prefix and the version" >>"$out"
			indent "$D$P/lib/pkgconfig/raycalc.pc" >>"$out"
		fi
		i=$((i + 1))
		if ! have pkg-config; then
			skip_tool install-$i pkg-config "examples/sphere_only.c builds with pkg-config and runs" >>"$out"
		else
			flags=$(PKG_CONFIG_PATH=$D$P/lib/pkgconfig PKG_CONFIG_SYSROOT_DIR=$D \
			    pkg-config --cflags --libs raycalc 2>"$TMP/pc.err")
			# shellcheck disable=SC2086
			if [ -z "$flags" ]; then
				echo "FAIL install-$i pkg-config --cflags --libs raycalc: $(sed -n 1p "$TMP/pc.err")" >>"$out"
			elif ! ${CC:-cc} -std=c11 $RC_CHECK_CFLAGS -o "$TMP/sphere_only" \
			    examples/sphere_only.c $flags >"$TMP/pc.err" 2>&1; then
				echo "FAIL install-$i examples/sphere_only.c builds with pkg-config ($flags)" >>"$out"
				indent "$TMP/pc.err" >>"$out"
			elif ! "$TMP/sphere_only" >"$TMP/pc.got" 2>&1 </dev/null ||
			    ! grep -q 'radius must be positive' "$TMP/pc.got"; then
				echo "FAIL install-$i the pkg-config build of examples/sphere_only.c runs" >>"$out"
				indent "$TMP/pc.got" >>"$out"
			else
				echo "ok install-$i examples/sphere_only.c builds with pkg-config and runs" >>"$out"
			fi
		fi
		i=$((i + 1))
		if make uninstall B="$B" DESTDIR="$D" PREFIX="$P" >"$TMP/inst.log" 2>&1 </dev/null &&
		    [ -z "$(cd "$D" && find . -type f)" ]; then
			echo "ok install-$i make uninstall leaves no file" >>"$out"
		else
			echo "FAIL install-$i make uninstall leaves no file" >>"$out"
			(cd "$D" && find . -type f) | indent /dev/stdin >>"$out"
			indent "$TMP/inst.log" >>"$out"
		fi
	fi
fi
section "$out"

# 12. Streams: batch mode against a reader that goes away, a co-process,
# and endless input.  The ray o=(0,0,-5) d=(0,0,1) meets the unit sphere
# at the origin at t = 5 - 1 = 4, the point (0,0,-1): "4 0 0 -1", and
# from (0,0,-3) at t = 3 - 1 = 2, the same point; a scene's answers add
# the primitive's name.  Each run is under timeout(1), so that a
# regression fails instead of hanging.
out=$TMP/stream.out
: >"$out"
i=0
printf 'sphere name=ball\n' >"$TMP/ball.scene"
if ! have timeout; then
	skip_tool stream timeout "batch mode against pipes, co-processes and endless input" >"$out"
else
	# stream_pipe WHAT RAYCALC-ARGS ANSWER: yes(1) into raycalc with
	# SIGPIPE ignored, head -1 reading one answer: raycalc must stop by
	# itself with status 2 and a write error once head has gone.
	stream_pipe() {
		i=$((i + 1))
		# shellcheck disable=SC2086
		timeout 60 sh -c 'yes "o=0,0,-5 d=0,0,1" |
		    (trap "" PIPE; "$1" $2 2>"$3.err"; echo $? >"$3.st") |
		    head -n 1 >"$3.got"' sh "$B/raycalc" "$2" "$TMP/pipe$i"
		if [ "$(cat "$TMP/pipe$i.got")" = "$3" ] &&
		    [ "$(cat "$TMP/pipe$i.st" 2>/dev/null)" = 2 ] &&
		    grep -q '^raycalc: write error: ' "$TMP/pipe$i.err"; then
			echo "ok stream-$i $1" >>"$out"
		else
			echo "FAIL stream-$i $1: answer '$(cat "$TMP/pipe$i.got")', status '$(cat "$TMP/pipe$i.st" 2>/dev/null)'" >>"$out"
			indent "$TMP/pipe$i.err" >>"$out"
		fi
	}
	stream_pipe "SIGPIPE ignored: a write error ends --batch (exit 2)" \
	    "--batch sphere" "4 0 0 -1"
	stream_pipe "SIGPIPE ignored: a write error ends scene --batch (exit 2)" \
	    "scene $TMP/ball.scene --batch" "4 0 0 -1 ball"
	# stream_coproc WHAT RAYCALC-ARGS ANSWERS: two lines written to
	# raycalc, one at a time, through a FIFO that stays open, each answer
	# read back before the next line is written; without -u the answer
	# would wait for the end of input and read(1) would time out.
	stream_coproc() {
		i=$((i + 1))
		rm -f "$TMP/in.fifo" "$TMP/out.fifo"
		mkfifo "$TMP/in.fifo" "$TMP/out.fifo"
		# shellcheck disable=SC2086
		timeout 20 sh -c '"$1" $2 <"$3/in.fifo" >"$3/out.fifo" &
		    exec 3>"$3/in.fifo" 4<"$3/out.fifo"
		    echo "o=0,0,-5 d=0,0,1" >&3
		    read -r a <&4; echo "$a"
		    echo "o=0,0,-3 d=0,0,1" >&3
		    read -r a <&4; echo "$a"
		    exec 3>&-; wait' sh "$B/raycalc" "$2" "$TMP" >"$TMP/coproc$i.got" 2>&1
		if [ "$(cat "$TMP/coproc$i.got")" = "$3" ]; then
			echo "ok stream-$i $1" >>"$out"
		else
			echo "FAIL stream-$i $1" >>"$out"
			indent "$TMP/coproc$i.got" >>"$out"
		fi
	}
	stream_coproc "-u: a co-process gets each answer before the next line" \
	    "-u --batch sphere" "4 0 0 -1
2 0 0 -1"
	stream_coproc "scene --batch -u: a co-process gets each answer" \
	    "scene $TMP/ball.scene --batch -u" "4 0 0 -1 ball
2 0 0 -1 ball"
	# The issue's endless scene, at the default limit of 4000000
	# primitives (about 2 s; not under the sanitizers of make check,
	# where scene-11.2 checks the same with a small limit).
	i=$((i + 1))
	if [ -n "${RC_CHECK_CFLAGS:-}" ]; then
		echo "skip stream-$i an endless scene ends at the default limit: too much memory under the sanitizers (the limit is checked small in scene-11.2)" >>"$out"
	else
		timeout 120 sh -c 'yes "sphere r=1" | "$1" scene - o=0,0,-5 d=0,0,1' \
		    sh "$B/raycalc" >"$TMP/endless.got" 2>&1
		if [ "$(cat "$TMP/endless.got")" = "raycalc: (standard input):4000001: more than 4000000 primitives (RAYCALC_MAX_PRIMS sets the limit)" ]; then
			echo "ok stream-$i an endless scene ends at the default limit" >>"$out"
		else
			echo "FAIL stream-$i an endless scene ends at the default limit" >>"$out"
			indent "$TMP/endless.got" >>"$out"
		fi
	fi
	# Out of memory (a 300 MB address space, the limit lifted): the
	# message names the file, the line and what was being read.  Not
	# under the sanitizers, whose shadow memory needs more.
	i=$((i + 1))
	if [ -n "${RC_CHECK_CFLAGS:-}" ]; then
		echo "skip stream-$i out of memory: the message names what was read: ulimit -v is too small for the sanitizers' shadow memory" >>"$out"
	else
		timeout 120 sh -c 'ulimit -v 300000 && yes "sphere r=1" |
		    RAYCALC_MAX_PRIMS=100000000 "$1" scene - o=0,0,-5 d=0,0,1
		    echo "status $?"' sh "$B/raycalc" >"$TMP/oom.got" 2>&1
		if grep -q '^raycalc: (standard input):[0-9]*: reading the scene ([0-9]* primitives so far): out of memory$' "$TMP/oom.got" &&
		    grep -q '^status 2$' "$TMP/oom.got"; then
			echo "ok stream-$i out of memory: the message names what was read" >>"$out"
		else
			echo "FAIL stream-$i out of memory: the message names what was read" >>"$out"
			indent "$TMP/oom.got" >>"$out"
		fi
	fi
fi
# scene --batch answers as one raycalc per ray does (--brief; "miss" for
# the empty answer), on 300 spheres and 200 rays made by awk's own
# generator: the tree is built once, and nothing of one ray leaks into
# the next.
i=$((i + 1))
awk 'BEGIN { srand(7); for (k = 0; k < 300; k++)
	printf "sphere c=%.3f,%.3f,%.3f r=%.3f\n", rand() * 20, rand() * 20,
	    rand() * 20, 0.2 + rand() }' >"$TMP/rand.scene"
awk 'BEGIN { srand(8); for (k = 0; k < 200; k++)
	printf "o=%.3f,%.3f,-5 d=%.3f,%.3f,1\n", rand() * 20, rand() * 20,
	    rand() - 0.5, rand() - 0.5 }' >"$TMP/rand.rays"
"$B/raycalc" scene "$TMP/rand.scene" --batch <"$TMP/rand.rays" >"$TMP/rand.batch" 2>&1
while read -r o d; do
	a=$("$B/raycalc" -q scene "$TMP/rand.scene" "$o" "$d" 2>&1 </dev/null)
	echo "${a:-miss}"
done <"$TMP/rand.rays" >"$TMP/rand.one"
if same "$TMP/rand.one" "$TMP/rand.batch" &&
    [ "$(grep -c miss "$TMP/rand.one")" -lt 200 ]; then
	echo "ok stream-$i scene --batch answers as one run per ray" >>"$out"
else
	echo "FAIL stream-$i scene --batch answers as one run per ray: $(firstdiff "$TMP/rand.one" "$TMP/rand.batch")" >>"$out"
fi
section "$out"

# 13. The verdict sweep of section 1, started there.
wait "$VPID"
section "$TMP/test_verdict.out"

passed=$(grep -c '^ok ' "$LOG")
failed=$(grep -c '^FAIL ' "$LOG")
skipped=$(grep -c '^skip ' "$LOG")
echo "$skipped skipped"
echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ] && [ "$passed" -gt 0 ]
