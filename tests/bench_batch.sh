#!/bin/sh
# bench_batch.sh: batch mode's throughput against awk doing the same
# arithmetic (issue 14's batch figure): "raycalc --batch sphere r=3" on
# random rays with 17-digit numbers, and a mawk (or awk) program that
# reads the same lines and computes the same nearest t and point with the
# textbook formula, both timed in one run.  Not run by make test.
#
#	sh tests/bench_batch.sh [RAYCALC [N [AWK]]]
#
# RAYCALC defaults to build/raycalc, N (rays) to 1000000, AWK to mawk if
# installed, else awk.  The rays come from awk with a fixed seed, as in
# bench_exact.sh.  POSIX sh and awk only.
set -eu
RC=${1:-build/raycalc}
N=${2:-1000000}
AWK=${3:-$(command -v mawk || echo awk)}
test -x "$RC" || { echo "bench_batch.sh: no $RC (make first)" >&2; exit 2; }
tmp=${TMPDIR:-/tmp}/bench_batch.$$
trap 'rm -f "$tmp".rays "$tmp".o1 "$tmp".o2' EXIT INT TERM
. "$(dirname "$0")/bench_common.sh"
rays "$N" 17
# the same job in awk: split o= and d=, a = d.d, b = 2 d.o, c = o.o - 9,
# the nearer root >= 0, the point; "miss" otherwise
prog='{
	split(substr($1, 3), o, ","); split(substr($2, 3), d, ",")
	a = d[1]*d[1] + d[2]*d[2] + d[3]*d[3]
	b = 2 * (d[1]*o[1] + d[2]*o[2] + d[3]*o[3])
	c = o[1]*o[1] + o[2]*o[2] + o[3]*o[3] - 9
	disc = b*b - 4*a*c
	if (disc < 0) { print "miss"; next }
	s = sqrt(disc); t = (-b - s) / (2*a)
	if (t < 0) t = (-b + s) / (2*a)
	if (t < 0) { print "miss"; next }
	printf "%.17g %.17g %.17g %.17g\n", t, o[1]+t*d[1], o[2]+t*d[2], o[3]+t*d[3]
}'
t1=$(run "$tmp".o1 "$RC" --batch sphere r=3)
t2=$(run "$tmp".o2 "$AWK" "$prog")
echo "rays: $N ($(grep -vc miss "$tmp".o1) hits; $AWK: $(grep -vc miss "$tmp".o2))"
echo "raycalc --batch: $t1 s  ($(awk -v n="$N" -v t="$t1" 'BEGIN { printf "%.2f", n / t / 1e6 }') M lines/s)"
echo "$AWK:            $t2 s  ($(awk -v n="$N" -v t="$t2" 'BEGIN { printf "%.2f", n / t / 1e6 }') M lines/s)"
echo "ratio: $(awk -v a="$t1" -v b="$t2" 'BEGIN { printf "%.2f", b / a }')x (target >= 5x)"
