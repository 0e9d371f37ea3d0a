#!/bin/sh
# bench_scene.sh: scenes at scale (issue 14): for random spheres, a
# random triangle soup and a mesh (an OBJ height field) of 10^3 to 10^6
# primitives, the CPU time of raycalc's "scene FILE --batch --brief" on
# R random rays and on one ray (the difference over R-1 is the time of a
# ray), its answers against a loop over every primitive with the
# library's kernels (tests/brute_scene.c) on the first rays, and, when
# Embree 3 is installed (Debian's libembree-dev), Embree on one thread
# on the same scene and rays (tests/bench_embree.c; its t is float).
# Not run by make test: timings are the machine's business.
#
#	sh tests/bench_scene.sh [RAYCALC [R [SIZES]]]
#
# RAYCALC defaults to build/raycalc, R to 100000, SIZES to
# "1000 10000 100000 1000000"; in the environment KINDS (default
# "spheres soup mesh") picks the scenes and REPEAT (default 1) runs
# raycalc, its one ray and Embree in turn that many times, each time
# the fastest (the machine is shared: the fastest is the least
# disturbed).  Embree's time a ray is its tracing's own clock over R
# (bench_embree.c), raycalc's the difference of the two runs, and its
# tree's alone the same clock around raycalc's queries (bench_trace.c,
# linked with build/'s objects: no reading of a ray's line, no writing
# of its answer).  STATS, a
# raycalc built with -DRAYCALC_SCENE_STATS (make B=DIR CFLAGS="-O2
# -DRAYCALC_SCENE_STATS"), adds a "# counts" line a scene: its nodes,
# item boxes and kernels a ray, and with Embree the primitives its own
# tree hands a ray (tests/embree_count.c).  The scenes fill the cube [-10,10]^3 at
# the same density whatever their size (spheres of radius
# 0.5*(1000/n)^(1/3), triangles of that size), the mesh is z =
# sin(x)cos(y) over [-10,10]^2; rays as tests/bench_common.sh makes them.
# POSIX sh, awk and a C compiler (cc, or $CC).
set -eu
RC=${1:-build/raycalc}
R=${2:-100000}
SIZES=${3:-"1000 10000 100000 1000000"}
KINDS=${KINDS:-"spheres soup mesh"}
REPEAT=${REPEAT:-1}
STATS=${STATS:-}
CC=${CC:-cc}
test -x "$RC" || { echo "bench_scene.sh: no $RC (make first)" >&2; exit 2; }
top=$(dirname "$0")/..
lib=$top/build/libraycalc.a
test -f "$lib" || { echo "bench_scene.sh: no $lib (make first)" >&2; exit 2; }
tmp=${TMPDIR:-/tmp}/bench_scene.$$
mkdir "$tmp"
trap 'rm -rf "$tmp"' EXIT INT TERM
. "$(dirname "$0")/bench_common.sh"
tmp=$tmp/r
rays "$R" 17
head -n 1 "$tmp".rays > "$tmp".ray1
$CC -O2 -o "$tmp".brute "$top"/tests/brute_scene.c "$lib" -lm
$CC -O2 -D_POSIX_C_SOURCE=200809L -I"$top"/lib -I"$top"/cli -o "$tmp".trace \
    "$top"/tests/bench_trace.c $(ls "$top"/build/cli/*.o | grep -v /main.o) \
    "$lib" -lm
if $CC -O2 -o "$tmp".embree "$top"/tests/bench_embree.c -lembree3 -lm \
    2>/dev/null && $CC -O2 -I"$top"/lib -o "$tmp".ecount \
    "$top"/tests/embree_count.c "$lib" -lembree3 -lm 2>/dev/null; then
	embree=1
else
	embree=0
	echo "# Embree 3 not installed (libembree-dev): its column is n/a"
fi

# gen KIND N FILE: the scene (spheres, soup: scene lines; mesh: an OBJ
# and the same triangles as scene lines in FILE.tri, for the checkers)
gen() {
	awk -v kind="$1" -v n="$2" -v f="$3" 'BEGIN {
		srand(5)
		s = 0.5 * (1000 / n) ^ (1 / 3)
		if (kind == "spheres")
			for (i = 0; i < n; i++)
				printf "sphere c=%.17g,%.17g,%.17g r=%.17g\n",
				    20 * rand() - 10, 20 * rand() - 10,
				    20 * rand() - 10, s > f
		else if (kind == "soup")
			for (i = 0; i < n; i++) {
				for (k = 0; k < 3; k++)
					c[k] = 20 * rand() - 10
				printf "triangle" > f
				for (v = 0; v < 3; v++) {
					printf " %c=", 65 + v > f
					for (k = 0; k < 3; k++)
						printf "%s%.17g", k ? "," : "",
						    c[k] + 2 * s * (rand() - 0.5) > f
				}
				printf "\n" > f
			}
		else {
			# a K x K grid of quads, two triangles each, as f
			# lines after the (K+1)^2 v lines
			K = int(sqrt(n / 2) + 0.5)
			for (j = 0; j <= K; j++)
				for (i = 0; i <= K; i++) {
					x[i, j] = -10 + 20 * i / K
					y[i, j] = -10 + 20 * j / K
					z[i, j] = sin(x[i, j]) * cos(y[i, j])
					printf "v %.17g %.17g %.17g\n", x[i, j],
					    y[i, j], z[i, j] > f
				}
			for (j = 0; j < K; j++)
				for (i = 0; i < K; i++) {
					a = j * (K + 1) + i + 1
					printf "f %d %d %d\nf %d %d %d\n", a, a + 1,
					    a + K + 2, a, a + K + 2, a + K + 1 > f
					tri(i, j, i + 1, j, i + 1, j + 1)
					tri(i, j, i + 1, j + 1, i, j + 1)
				}
			print (K + 1) * (K + 1) > (f ".nv")
		}
	}
	function tri(i0, j0, i1, j1, i2, j2) {
		printf "triangle A=%.17g,%.17g,%.17g B=%.17g,%.17g,%.17g " \
		    "C=%.17g,%.17g,%.17g\n", x[i0, j0], y[i0, j0], z[i0, j0],
		    x[i1, j1], y[i1, j1], z[i1, j1], x[i2, j2], y[i2, j2],
		    z[i2, j2] > (f ".tri")
	}'
}

# min A B: the smaller number, A empty the first time
min() {
	awk -v a="$1" -v b="$2" 'BEGIN { print (a == "" || b + 0 < a + 0) ? b : a }'
}

printf '%-8s %8s %9s %9s %8s %8s %9s %9s %8s %5s %11s %s\n' scene n \
    "rc s" "rc 1ray" "us/ray" "tree us" embree "rc/emb" "emb us" "hit%" \
    "brute rays" "emb: hit/t differ"
for kind in $KINDS; do
	for n in $SIZES; do
		f=$tmp.$kind.$n
		if [ $kind = mesh ]; then
			sc=$f.obj
			gen $kind "$n" "$sc"
			chk=$sc.tri
			off=$(cat "$sc".nv)	# an f line is its triangle + nv
		else
			sc=$f.scene
			gen $kind "$n" "$sc"
			chk=$sc
			off=0
		fi
		np=$(wc -l < "$chk")
		ta= t1= te= eu= tu=
		i=0
		while [ $i -lt "$REPEAT" ]; do
			i=$((i + 1))
			ta=$(min "$ta" "$(run "$f".out "$RC" scene "$sc" --batch \
			    --brief)")
			t1=$(min "$t1" "$(sh -c '"$@" < "$0" > /dev/null; times' \
			    "$tmp".ray1 "$RC" scene "$sc" --batch --brief |
			    awk 'NR == 2 {
				t = 0
				for (i = 1; i <= 2; i++) {
					split($i, p, "m"); sub("s", "", p[2])
					t += p[1] * 60 + p[2]
				}
				printf "%.3f\n", t }')")
			"$tmp".trace "$sc" "$tmp".rays >/dev/null 2>"$f".trt
			tu=$(min "$tu" "$(sed -n 's/.*(\([0-9.]*\) us a ray.*/\1/p' \
			    "$f".trt)")
			[ $embree = 1 ] || continue
			te=$(min "$te" "$(run "$f".emb "$tmp".embree "$chk" \
			    "$tmp".rays 2>"$f".embt)")
			sed 's/^/# /' "$f".embt
			eu=$(min "$eu" "$(sed -n 's/.*(\([0-9.]*\) us a ray).*/\1/p' \
			    "$f".embt)")
		done
		hits=$(awk '$1 != "miss" { h++ } END { printf "%.0f", 100 * h / NR }' \
		    "$f".out)
		if [ -n "$STATS" ]; then
			c=$("$STATS" scene "$sc" --batch --brief < "$tmp".rays \
			    2>&1 >/dev/null | sed 's/^raycalc: //')
			[ $embree = 0 ] ||
			    c="$c; Embree: $("$tmp".ecount "$chk" "$tmp".rays)"
			echo "# counts $kind $np: $c"
		fi
		# the brute-force check: 5e7 kernel calls at most
		nb=$(awk -v n="$np" -v r="$R" 'BEGIN { b = int(5e7 / n)
			if (b > r) b = r; if (b > 20000) b = 20000; print b }')
		"$tmp".brute "$chk" "$tmp".rays "$nb" > "$f".brute
		bad=$(head -n "$nb" "$f".out | awk -v off="$off" '
		    NR == FNR { bt[FNR] = $1; bl[FNR] = $2; next }
		    {
			if ($1 == "miss" || bt[FNR] == "miss") {
				if ($1 != bt[FNR]) b++
			} else if ($1 + 0 != bt[FNR] + 0 ||
			    $5 + 0 != bl[FNR] + off) {
				# the same t from another primitive is a
				# tie, not an error
				if ($1 + 0 != bt[FNR] + 0) b++
			}
		    }
		    END { print b + 0 }' "$f".brute -)
		if [ $embree = 1 ]; then
			rat=$(awk -v a="$ta" -v b="$te" 'BEGIN {
				if (b > 0) printf "%.2fx", a / b; else print "n/a" }')
			diff=$(awk 'NR == FNR { e[FNR] = $1; next }
			    {
				h1 = $1 != "miss"; h2 = e[FNR] != "miss"
				if (h1 != h2) dh++
				else if (h1 && (($1 - e[FNR]) ^ 2 > 1e-8 * $1 * $1 + 1e-12)) dt++
			    }
			    END { printf "%d/%d\n", dh, dt }' "$f".emb "$f".out)
		else
			te=n/a
			eu=n/a
			rat=n/a
			diff=n/a
		fi
		us=$(awk -v a="$ta" -v b="$t1" -v r="$R" 'BEGIN {
			printf "%.2f", (r > 1 ? 1e6 * (a - b) / (r - 1) : 0) }')
		printf '%-8s %8d %9s %9s %8s %8s %9s %9s %8s %5s %6d (%d bad) %s\n' \
		    $kind "$np" "$ta" "$t1" "$us" "$tu" "$te" "$rat" "$eu" \
		    "$hits" "$nb" "$bad" "$diff"
		rm -f "$f".*
		rm -f "$sc" "$sc".tri "$sc".nv
	done
done
echo "# rc s: raycalc scene --batch --brief on $R rays, CPU s (user+sys);"
echo "# rc 1ray: the same on one ray (read and build); us/ray: the"
echo "# difference over the rays; tree us: raycalc's queries alone, us a"
echo "# ray (bench_trace.c); embree: the same scene and rays, one"
echo "# thread, CPU s; emb us: Embree's tracing alone, us a ray; hit%:"
echo "# the rays that hit something; brute rays: how many first rays were checked"
echo "# against the loop over every primitive, and how many differ in t"
echo "# (must be 0); hit/t differ: rays where Embree's float answer"
echo "# differs from raycalc's in the verdict / in t beyond 1e-4."
