#!/bin/sh
# bench_exact.sh: the cost of the exact engine in batch mode (issue 13,
# item 5): "--batch --json" with exact values against the same run with
# --no-exact, on random rays with 17-digit numbers, measured in one run.
# The target is a ratio of at most 1.5.  Not run by make test (timings
# are the machine's business, not a test's).
#
#	sh tests/bench_exact.sh [RAYCALC [N [PRIMITIVE [NAME=VALUE]...]]]
#
# RAYCALC defaults to build/raycalc, N (rays) to 20000.  The rays come
# from awk with a fixed seed: o uniform in [-10,10]^3, d in [-1,1]^3,
# each printed with %.17g.  Without a PRIMITIVE, every primitive is
# measured in turn against the fixed geometry below (sphere first, the
# figure the issue quotes); barycentric takes the ray's o as its point
# p.  POSIX sh and awk only.
set -eu
RC=${1:-build/raycalc}
N=${2:-20000}
test -x "$RC" || { echo "bench_exact.sh: no $RC (make first)" >&2; exit 2; }
tmp=${TMPDIR:-/tmp}/bench_exact.$$
trap 'rm -f "$tmp".rays "$tmp".base "$tmp".o1 "$tmp".o2' EXIT INT TERM
. "$(dirname "$0")/bench_common.sh"
rays "$N" 13
mv "$tmp".rays "$tmp".base

# one PRIMITIVE [NAME=VALUE]...: the two runs on the same lines (run()
# reads $tmp.rays), the ratio, and how many lines had a hit (or an
# inside point) and how many fell back from exact values
one() {
	if [ "$1" = barycentric ]; then
		sed 's/^o=/p=/; s/ d=.*//' "$tmp".base > "$tmp".rays
	else
		cp "$tmp".base "$tmp".rays
	fi
	te=$(run "$tmp".o1 "$RC" --json --batch "$@")
	tf=$(run "$tmp".o2 "$RC" --json --batch --no-exact "$@")
	hits=$(grep -c '"hit":true\|"inside":true' "$tmp".o1 || :)
	noex=$(grep -c '"exact_fallback"' "$tmp".o1 || :)
	awk -v a="$te" -v b="$tf" -v w="$*" -v h="$hits" -v f="$noex" 'BEGIN {
		r = b > 0 ? sprintf("%.2fx", a / b) : "n/a"
		printf "%-42s exact %6.3f s  no-exact %6.3f s  ratio %6s" \
		    "  (%d hits, %d without exact)\n", w, a, b, r, h, f
	}'
}

echo "rays: $N, target ratio <= 1.5x"
if [ $# -gt 2 ]; then
	shift 2
	one "$@"
	exit 0
fi
one sphere r=3
one plane n=1,2,3 D=1
one triangle A=-5,-5,0 B=5,-5,0 C=0,5,0
one box min=-3,-3,-3 max=3,3,3
one cylinder r=2
one cylinder r=2 h=4
one barycentric A=-5,-5,0 B=5,-5,0 C=0,5,1
