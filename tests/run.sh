#!/bin/sh
# run.sh: raycalc's whole test suite; "make test" runs it as
#	sh tests/run.sh build
# from the top of the source tree.
#
# Every check prints "ok ID description" or "FAIL ID description: why"
# (tests/check.h).  In order: the unit tests (test_num, test_lib,
# test_stiff), the golden CLI tests (tgolden on tests/cli/*.t), the
# examples (examples/*.sh: "# expect: " lines are the --brief stdout,
# "# status: N" the exit status), the EXAMPLES of the man page, the man
# page lint (groff, if installed), the link-time leave-out check (nm,
# if installed) and the benchmark check (tests/bench_check.sh).  A test
# program that was not built is a FAIL, not a skip.
# The last line is "N passed, N failed"; the exit status is 1 if any
# check failed or none ran.
#
# POSIX sh (dash), coreutils, grep, sed and awk (mawk) only.

B=${1:-build}
if [ ! -d "$B" ]; then
	echo "FAIL run.sh: build directory $B does not exist"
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

# indent FILE: a file as "#  " detail lines.
indent() {
	sed 's/^/#  /' "$1"
}

# 1. Unit tests.  Each program prints ok/FAIL lines; a crash or a failing
# exit status without a FAIL line is reported too.
for t in test_num test_lib test_stiff test_need; do
	out=$TMP/$t.out
	if [ ! -x "$B/$t" ]; then
		echo "FAIL $t: $B/$t was not built" >"$out"
	else
		"$B/$t" >"$out" 2>&1 </dev/null
		st=$?
		if [ "$st" -ne 0 ] && ! grep -q '^FAIL ' "$out"; then
			echo "FAIL $t-status: $B/$t exited with status $st but printed no FAIL line" >>"$out"
		fi
		if ! grep -q -e '^ok ' -e '^FAIL ' "$out"; then
			echo "FAIL $t-empty: $B/$t printed no check" >>"$out"
		fi
	fi
	section "$out"
done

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
	awk -v dir="$TMP/man" '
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

# 5. Man page lint, when groff is installed: no warning at all.
out=$TMP/lint.out
if command -v groff >/dev/null 2>&1; then
	groff -ww -z -mdoc "$MAN" >"$TMP/lint.got" 2>&1
	st=$?
	if [ "$st" -eq 0 ] && [ ! -s "$TMP/lint.got" ]; then
		echo "ok man-lint groff -ww -z -mdoc $MAN" >"$out"
	else
		echo "FAIL man-lint groff -ww -z -mdoc $MAN: status $st, $(sed -n 1p "$TMP/lint.got")" >"$out"
		indent "$TMP/lint.got" >>"$out"
	fi
else
	echo "# skip: groff not installed" >"$out"
fi
section "$out"

# 6. Link-time leave-out: a sphere-only program must not pull in the code
# of the other primitives from libraycalc.a.
out=$TMP/nm.out
: >"$out"
if ! command -v nm >/dev/null 2>&1; then
	echo "# skip: nm not installed" >"$out"
elif [ ! -x "$B/example_sphere" ]; then
	echo "FAIL link-1 $B/example_sphere: not built (from examples/sphere_only.c)" >"$out"
else
	if nm "$B/example_sphere" >"$TMP/nm.got" 2>"$TMP/nm.err"; then
		i=1
		for sym in rc_ray_triangle rc_ray_box rc_ray_cylinder rc_ray_plane rc_barycentric; do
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

passed=$(grep -c '^ok ' "$LOG")
failed=$(grep -c '^FAIL ' "$LOG")
echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ] && [ "$passed" -gt 0 ]
