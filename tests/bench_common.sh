# bench_common.sh: what tests/bench_exact.sh and tests/bench_batch.sh
# share; sourced, with $tmp set to a file prefix of the caller's.
#
# rays N SEED: N random rays into $tmp.rays: o uniform in [-10,10]^3,
# d in [-1,1]^3, each number printed with %.17g (awk's srand(SEED)).
rays() {
	awk -v n="$1" -v seed="$2" 'BEGIN {
		srand(seed)
		for (i = 0; i < n; i++) {
			for (k = 0; k < 3; k++) o[k] = 20 * rand() - 10
			for (k = 0; k < 3; k++) d[k] = 2 * rand() - 1
			printf "o=%.17g,%.17g,%.17g d=%.17g,%.17g,%.17g\n", \
			    o[0], o[1], o[2], d[0], d[1], d[2]
		}
	}' > "$tmp".rays
}

# run OUT CMD...: CMD < $tmp.rays > OUT; prints the seconds of user +
# system time it took, via times(1)
run() {
	out=$1
	shift
	sh -c 'r=$0 o=$1; shift; "$@" < "$r" > "$o"; times' "$tmp".rays "$out" "$@" |
	    awk 'NR == 2 {
		t = 0
		for (i = 1; i <= 2; i++) {
			split($i, p, "m")
			sub("s", "", p[2])
			t += p[1] * 60 + p[2]
		}
		printf "%.3f\n", t
	}'
}
