#!/bin/sh
# bench_exact.sh: the cost of the exact engine in batch mode (issue 13,
# item 5): "--batch --json" with exact values against the same run with
# --no-exact, on random rays with 17-digit numbers, measured in one run.
# The target is a ratio of at most 1.5.  Not run by make test (timings
# are the machine's business, not a test's).
#
#	sh tests/bench_exact.sh [RAYCALC [N]]
#
# RAYCALC defaults to build/raycalc, N (rays) to 20000.  The rays come
# from awk with a fixed seed: o uniform in [-10,10]^3, d in [-1,1]^3,
# each printed with %.17g.  POSIX sh and awk only.
set -eu
RC=${1:-build/raycalc}
N=${2:-20000}
test -x "$RC" || { echo "bench_exact.sh: no $RC (make first)" >&2; exit 2; }
tmp=${TMPDIR:-/tmp}/bench_exact.$$
trap 'rm -f "$tmp".rays "$tmp".t1 "$tmp".t2 "$tmp".o1 "$tmp".o2' EXIT INT TERM
. "$(dirname "$0")/bench_common.sh"
rays "$N" 13
te=$(run "$tmp".o1 "$RC" --json --batch sphere r=3)
tf=$(run "$tmp".o2 "$RC" --json --batch --no-exact sphere r=3)
lines=$(wc -l < "$tmp".o1)
hits=$(grep -c '"hit":true' "$tmp".o1 || :)
echo "rays: $N ($lines output lines, $hits hits)"
echo "exact:    $te s  (--json --batch sphere r=3)"
echo "no-exact: $tf s  (--json --batch --no-exact sphere r=3)"
awk -v a="$te" -v b="$tf" 'BEGIN {
	if (b <= 0) { print "ratio: n/a (no-exact took 0 s)"; exit }
	printf "ratio:    %.2fx (target <= 1.5x)\n", a / b
}'
