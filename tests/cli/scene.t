# scene.t: raycalc scene FILE o=... d=... (issue 5).  Fixtures are in
# tests/scenes/.  basic.scene, with the ray o=(0,0,-5) d=(0,0,1) down the
# z axis (hand derivation, line numbers of the file):
#   line 2 near:  unit sphere at 0: b=-10 c'=24 disc=4, t = 4, 6
#   line 3 far:   sphere c=(0,0,5) r=1: f=(0,0,-10) b=-20 c'=99 disc=4,
#                 t = 9, 11; its box z in [4,6] is entered at t = 9
#   line 5 box2:  z slab [9,10]: t = 14, 15
#   line 6:       triangle in z = 3 at t = 8; (0,0) has lambdas 1/4 1/4 1/2
#                 (-l1 + l2 = 0, -l1 - l2 + l3 = 0, sum 1); its box z = 3
#   line 7:       sphere at (10,10,10): off the ray
#   line 8 wall:  plane z = 20: t = (20 + 5)/1 = 25

# --- 1. nearest -------------------------------------------------------

test scene-1.1 nearest, --brief: t x y z NAME
$ raycalc -q scene tests/scenes/basic.scene o=0,0,-5 d=0,0,1
> 4 0 0 -1 near
? 0

# Culling: the plane is unbounded and always tested; the BVH finds "near"
# first, then every other box is entered beyond t = 4 or missed.
test scene-1.2 nearest, text: the derivation and why the others were culled
$ raycalc --ascii scene tests/scenes/basic.scene o=0,0,-5 d=0,0,1
~ scene tests/scenes/basic.scene: 6 primitives (5 in a bounding volume hierarchy of 3 nodes, 1 unbounded)
~ == line 2 (near): the nearest hit
~ ray-sphere   r(t) = o + t*d,  o = (0, 0, -5),  d = (0, 0, 1),  c = (0, 0, 0),  r = 1
~ hit: t = 4 at (0, 0, -1)
~ line 3 (far): sphere: bounding box entered at t = 9 beyond the nearest hit t = 4
~ line 5 (box2): box: bounding box entered at t = 14 beyond the nearest hit t = 4
~ line 6: triangle: bounding box entered at t = 8 beyond the nearest hit t = 4
~ line 7: sphere: the ray misses its bounding box
~ line 8 (wall): plane: tested: hit at t = 25, not nearer than t = 4
~ nearest hit: line 2 (near) sphere at t = 4, point (0, 0, -1), normal (0, 0, -1)
~ tested 2, culled 4 of 6
? 0

# JSON counts the culled by reason: far (entered at 9), box2 (14) and the
# triangle (8) beyond t = 4, line 7 missed; near and the plane tested.
test scene-1.3 nearest, --json: culled primitives counted by reason
$ raycalc --json scene tests/scenes/basic.scene o=0,0,-5 d=0,0,1
> {"query":"nearest","hit":true,"nearest":{"line":2,"name":"near","primitive":"sphere","t":4,"point":[0,0,-1],"normal":[0,0,-1]},"hits":[],"tested":2,"culled":4,"culled_by":{"missed":1,"beyond":3,"any":0}}
? 0

test scene-1.3.1 nearest, --json --explain: each culled primitive too
$ raycalc --json --explain scene tests/scenes/basic.scene o=0,0,-5 d=0,0,1
> {"query":"nearest","hit":true,"nearest":{"line":2,"name":"near","primitive":"sphere","t":4,"point":[0,0,-1],"normal":[0,0,-1]},"hits":[],"tested":2,"culled":4,"culled_by":{"missed":1,"beyond":3,"any":0},"skipped":[{"line":3,"reason":"beyond","entry":9},{"line":5,"reason":"beyond","entry":14},{"line":6,"reason":"beyond","entry":8},{"line":7,"reason":"missed"}]}
? 0

# From o=(0,0,2): the triangle (z = 3) at t = 1 is nearest, normal
# AB x AC = (2,0,0) x (1,2,0) = (0,0,4) -> (0,0,1); "near" lies behind.
# With --explain: near's box (z in [-1,1]) is met only for t in [-3,-1],
# behind the origin, so missed, as is line 7's; box2's (z in [9,10]) is
# entered at t = 7, beyond t = 1.
test scene-1.4 a triangle is nearest: its lambdas are reported
$ raycalc --json --explain scene tests/scenes/basic.scene o=0,0,2 d=0,0,1
~ "nearest":{"line":6,"name":null,"primitive":"triangle","t":1,"point":[0,0,3],"normal":[0,0,1],"barycentric":[0.25,0.25,0.5]}
~ {"line":2,"reason":"missed"}
~ {"line":5,"reason":"beyond","entry":7}
? 0

test scene-1.5 an unnamed primitive is named by its line in --brief
$ raycalc -q scene tests/scenes/basic.scene o=0,0,2 d=0,0,1
> 1 0 0 3 6
? 0

test scene-1.6 text of a triangle answer
$ raycalc --ascii scene tests/scenes/basic.scene o=0,0,2 d=0,0,1
~ nearest hit: line 6 triangle at t = 1, point (0, 0, 3), normal (0, 0, 1), l = (0.25, 0.25, 0.5)
~ line 5 (box2): box: bounding box entered at t = 7 beyond the nearest hit t = 1
? 0

# Pointing away from everything (-z from (5,5,-5)): the plane is behind.
test scene-1.7 nothing hit: status 1, nothing in --brief
$ raycalc -q scene tests/scenes/basic.scene o=5,5,-5 d=0,0,-1
? 1

test scene-1.8 nothing hit, --json
$ raycalc --json scene tests/scenes/basic.scene o=5,5,-5 d=0,0,-1
~ {"query":"nearest","hit":false,"nearest":null,"hits":[],"tested":1,"culled":5,
? 1

# Two equal spheres: the same t = 4; the earlier line wins.
test scene-1.9 ties go to the earlier line
$ printf 'sphere name=first\nsphere name=second\n' | raycalc -q scene - o=0,0,-5 d=0,0,1
> 4 0 0 -1 first
? 0

# --- 2. --any -----------------------------------------------------------

test scene-2.1 --any: status only
$ raycalc -q --any scene tests/scenes/basic.scene o=0,0,-5 d=0,0,1
? 0

test scene-2.2 --any, nothing hit
$ raycalc -q --any scene tests/scenes/basic.scene o=5,5,-5 d=0,0,-1
? 1

# The unbounded plane is tested first; it is hit, so the search stops
# before the bounding volume hierarchy: no other primitive, and no box,
# was looked at, so all five are "any" (not needed), none "missed"
# (line 7's box is off the ray, but nothing tested it: issue 12, 7).
test scene-2.3 --any --json: the first hit found, the rest not needed
$ raycalc --any --json --explain scene tests/scenes/basic.scene o=0,0,-5 d=0,0,1
> {"query":"any","hit":true,"nearest":null,"first":{"line":8,"name":"wall","primitive":"plane"},"hits":[],"tested":1,"culled":5,"culled_by":{"missed":0,"beyond":0,"any":5},"skipped":[{"line":2,"reason":"any"},{"line":3,"reason":"any"},{"line":5,"reason":"any"},{"line":6,"reason":"any"},{"line":7,"reason":"any"}]}
? 0

test scene-2.4 --any, text
$ raycalc --ascii --any scene tests/scenes/basic.scene o=0,0,-5 d=0,0,1
~ == line 8 (wall): the first hit found
~ line 2 (near): sphere: not needed for --any
~ line 7: sphere: not needed for --any
~ hit: line 8 (wall) is hit in front of the origin
~ tested 1, culled 5 of 6
? 0

# --- 3. --all -------------------------------------------------------------

test scene-3.1 --all: every intersection, sorted by t
$ raycalc -q --all scene tests/scenes/basic.scene o=0,0,-5 d=0,0,1
> 4 0 0 -1 near
> 6 0 0 1 near
> 8 0 0 3 6
> 9 0 0 4 far
> 11 0 0 6 far
> 14 0 0 9 box2
> 15 0 0 10 box2
> 25 0 0 20 wall
? 0

# From the centre of "near": its hits are t = -1 (behind) and 1; every
# other t is 5 less than in 3.1.
test scene-3.2 --all lists the whole line, behind the origin too
$ raycalc -q --all scene tests/scenes/basic.scene o=0,0,0 d=0,0,1
> -1 0 0 -1 near
> 1 0 0 1 near
> 3 0 0 3 6
> 4 0 0 4 far
> 6 0 0 6 far
> 9 0 0 9 box2
> 10 0 0 10 box2
> 20 0 0 20 wall
? 0

test scene-3.3 --all --json
$ raycalc --all --json scene tests/scenes/basic.scene o=0,0,0 d=0,0,1
~ {"query":"all","hit":true,"nearest":{"line":2,"name":"near","primitive":"sphere","t":1,"point":[0,0,1],"normal":[0,0,1]},"hits":[{"line":2,"name":"near","primitive":"sphere","t":-1,"point":[0,0,-1],"front":false},{"line":2,"name":"near","primitive":"sphere","t":1,"point":[0,0,1],"front":true},{"line":6,"name":null,"primitive":"triangle","t":3,"point":[0,0,3],"front":true},
~ {"line":8,"name":"wall","primitive":"plane","t":20,"point":[0,0,20],"front":true}],"tested":5,"culled":1,"culled_by":{"missed":1,"beyond":0,"any":0}}
? 0

test scene-3.4 --all, text
$ raycalc --ascii --all scene tests/scenes/basic.scene o=0,0,-5 d=0,0,1
~ 8 intersections, by t:
~   t = 4  at (0, 0, -1)  line 2 (near) sphere
~   t = 25  at (0, 0, 20)  line 8 (wall) plane
~ line 7: sphere: the line misses its bounding box
? 0

# 2D: circle t = 4, 6 at x = -1, 1; rectangle x in [2,3]: t = 7, 8.
test scene-3.5 a 2D scene
$ raycalc -q --all scene tests/scenes/flat.scene o=-5,0 d=1,0
> 4 -1 0 2
> 6 1 0 2
> 7 2 0 rect
> 8 3 0 rect
? 0

# Capped cylinder r=1 around z from 0 to 2 (in the BVH): the side at
# x = -1, 1 (t = 4, 6) at height 1; the infinite one around x = 10 with
# r = 2 (unbounded): x = 8, 12 -> t = 13, 17.
test scene-3.6 cylinders, capped and infinite
$ raycalc -q --all scene tests/scenes/cyl.scene o=-5,0,1 d=1,0,0
> 4 -1 0 1 can
> 6 1 0 1 can
> 13 8 0 1 pole
> 17 12 0 1 pole
? 0

# A line that meets nothing (fuzz_scene): along x at y = z = 50 every
# sphere and box lies below (z <= 11), the triangle is at z = 3, and the
# plane z = 20 is parallel to it (d.n = 0, o.n = 50 != 20).  No
# intersection at all, so the sort of none: once qsort(NULL, 0, ...),
# undefined behaviour (UBSan under make check and the fuzzer).
test scene-3.7 --all on a line that meets nothing: nothing, status 1
$ raycalc -q --all scene tests/scenes/basic.scene o=50,50,50 d=1,0,0
? 1

test scene-3.8 --all --json on a line that meets nothing
$ raycalc --json --all scene tests/scenes/basic.scene o=50,50,50 d=1,0,0
~ {"query":"all","hit":false,
~ "hits":[],
? 1

# --- 4. standard input ------------------------------------------------------

# r=2: b=-10 c'=25-4=21 disc=16, t=(10-4)/2=3, p=(0,0,-2).
test scene-4.1 FILE - reads standard input
$ printf '# from stdin\nsphere r=2 name=a\n' | raycalc -q scene - o=0,0,-5 d=0,0,1
> 3 0 0 -2 a
? 0

test scene-4.2 an empty scene hits nothing
$ printf '# nothing\n\n' | raycalc --json scene - o=0,0,-5 d=0,0,1
> {"query":"nearest","hit":false,"nearest":null,"hits":[],"tested":0,"culled":0,"culled_by":{"missed":0,"beyond":0,"any":0}}
? 1

test scene-4.3 options after the ray
$ printf 'sphere\n' | raycalc scene - o=0,0,-5 d=0,0,1 --brief
> 4 0 0 -1 1
? 0

# --- 5. bad scenes: FILE:LINE, status 2, nothing on stdout -----------------

test scene-5.1 a bad line in a file
$ raycalc scene tests/scenes/bad.scene o=0,0,-5 d=0,0,1
! raycalc: tests/scenes/bad.scene:4: r=-1: radius must be positive
? 2

test scene-5.2 a bad line on standard input
$ printf 'sphere\nsphere r=1 r=2\n' | raycalc scene - o=0,0,-5 d=0,0,1
! raycalc: (standard input):2: r=2: r given twice (also as r=1)
? 2

test scene-5.3 unknown and non-ray primitives
$ printf '\ncone r=1\n' | raycalc scene - o=0,0,-5 d=0,0,1
! raycalc: (standard input):2: cone: unknown primitive (sphere, plane, triangle, box, cylinder, disk, quad; or mesh file=F.obj)
? 2

test scene-5.4 barycentric is not a scene primitive
$ printf 'barycentric A=0,0 B=1,0 C=0,1 p=0,0\n' | raycalc scene - o=0,0,-5 d=0,0,1
! raycalc: (standard input):1: barycentric: not a primitive of scenes, which take a ray (sphere, plane, triangle, box, cylinder, disk, quad)
? 2

test scene-5.5 the ray belongs on the command line
$ printf 'sphere o=0,0,0\n' | raycalc scene - o=0,0,-5 d=0,0,1
! raycalc: (standard input):1: o=0,0,0: the ray is given on the command line, not in the scene
? 2

test scene-5.6 a degenerate triangle
$ printf 'triangle A=0,0,0 B=1,1,1 C=2,2,2\n' | raycalc scene - o=0,0,-5 d=0,0,1
! raycalc: (standard input):1: C=2,2,2: triangle is degenerate (A, B and C are collinear or coincide)
? 2

test scene-5.7 names: once, and a plain word
$ printf 'sphere name=a name=b\n' | raycalc scene - o=0,0,-5 d=0,0,1
! raycalc: (standard input):1: name=b: name given twice
? 2

test scene-5.8 a name with a quote is refused
$ printf 'sphere name=a"b\n' | raycalc scene - o=0,0,-5 d=0,0,1
! raycalc: (standard input):1: name=a"b: a name is letters, digits, '_', '-' and '.'
? 2

test scene-5.9 a 3D primitive under a 2D ray
$ printf 'sphere c=0,0,0\n' | raycalc scene - o=0,-5 d=0,1
! raycalc: (standard input):1: c=0,0,0: 3 components, but o=0,-5 has 2
? 2

test scene-5.10 a method a primitive does not have
$ printf 'sphere\n' | raycalc --method=mt scene - o=0,0,-5 d=0,0,1
! raycalc: (standard input):1: --method=mt: unknown method for sphere (stable, textbook, qroots, haines, geometric)
? 2

test scene-5.11 a missing file
$ raycalc scene tests/scenes/no-such.scene o=0,0,-5 d=0,0,1
! raycalc: tests/scenes/no-such.scene: No such file or directory
? 2

test scene-5.12 the ray is required
$ printf 'sphere\n' | raycalc scene - d=0,0,1
! raycalc: scene: missing parameter o (origin)
? 2

test scene-5.13 only the ray (o, d, tmin, tmax) on the command line
$ printf 'sphere\n' | raycalc scene - o=0,0,-5 d=0,0,1 r=2
! raycalc: r=2: unknown parameter for scene (o, d, tmin, tmax: the primitives are in the file)
? 2

test scene-5.14 --any and --all exclude each other
$ printf 'sphere\n' | raycalc --any --all scene - o=0,0,-5 d=0,0,1
! raycalc: --any and --all: choose one query
? 2

test scene-5.15 a zero direction
$ printf 'sphere\n' | raycalc scene - o=0,0,-5 d=0,0,0
! raycalc: d=0,0,0: direction must not be the zero vector
? 2

test scene-5.16 missing FILE
$ raycalc scene
! raycalc: scene: missing FILE (usage: raycalc [OPTION]... scene FILE o=... d=...)
? 2

# --- 6. culling at scale ---------------------------------------------------

# 1000 unit spheres at x = 0, 3, 6, ...; the ray from x = -5 along +x
# meets the first at t = 4 and the last (x = 2997) leaves at x = 2998,
# t = 3003.  The BVH tests only a few of them for the nearest.
test scene-6.1 a long row of spheres: nearest found, almost all culled
$ awk 'BEGIN { for (i = 0; i < 1000; i++) print "sphere c=" 3 * i ",0,0 r=1" }' | raycalc --json scene - o=-5,0,0 d=1,0,0 | awk '{ i = index($0, "\"tested\":"); n = substr($0, i + 9) + 0; print (index($0, "\"t\":4,\"point\":[-1,0,0]") ? "t=4" : "wrong"), (n >= 1 && n <= 20 ? "few tested" : "tested " n) }'
> t=4 few tested
? 0

test scene-6.2 --all on the row: 2000 intersections
$ awk 'BEGIN { for (i = 0; i < 1000; i++) print "sphere c=" 3 * i ",0,0 r=1" }' | raycalc -q --all scene - o=-5,0,0 d=1,0,0 | awk 'END { print NR, $1 }'
> 2000 3003
? 0

# The tree's degenerate cases (binned SAH with a median fallback).
# 3000 copies of one unit sphere at the origin: every centroid in one
# bin, so every split is the median; the ray from (0,0,-5) meets them all
# at t = 4, and the tie goes to the first line.
test scene-6.3 3000 coincident spheres: the median splits, the first line wins
$ awk 'BEGIN { for (i = 0; i < 3000; i++) print "sphere c=0,0,0 r=1" }' | raycalc -q scene - o=0,0,-5 d=0,0,1
> 4 0 0 -1 1
? 0

# Spheres of radius 1/4 at x = 2^k, k = 0..60: each split cuts off the
# farthest one, which would make a path 60 levels deep; the ray from
# x = -1 along +x meets the first at t = 1 - 1/4 + 1 = 1.75, (0.75, 0,
# 0), line 1; from x = 2^40 + 1 going back (-x) it meets the sphere at
# 2^40 first, at t = 1 - 1/4 = 0.75, line 41.
test scene-6.4 spheres at 2^k: a lopsided tree, nearest found both ways
$ f=${TMPDIR:-/tmp}/raycalc-scene-6.4.$$; awk 'BEGIN { x = 1; for (k = 0; k <= 60; k++) { printf "sphere c=%.17g,0,0 r=0.25\n", x; x *= 2 } }' > "$f"; raycalc -q scene "$f" o=-1,0,0 d=1,0,0; raycalc -q scene "$f" o=1099511627777,0,0 d=-1,0,0; rm -f "$f"
> 1.75 0.75 0 0 1
> 0.75 1099511627776.25 0 0 41
? 0

# Boxes near the end of the double range: the SAH's areas overflow to
# infinity (2e299 squared), so the median splits; the sphere of radius
# 1e299 at x = 1e300, line 1 of 200 spread to 2e303, is met from the
# origin along +x at x = 1e300 - 1e299 = 9e299, t = 9e299.
test scene-6.5 a scene at 1e300: the median where areas overflow
$ awk 'BEGIN { for (i = 0; i < 200; i++) printf "sphere c=%.17g,0,0 r=1e299\n", 1e300 * (1 + 10 * i) }' | raycalc -q scene - o=0,0,0 d=1,0,0
> 9e299 9e299 0 0 1
? 0

# A method other than the default in a scene (raycalc(1) SCENES).  The
# line from (1e10,1e10,1e10) along -(1,1,1) passes through the origin:
# its distance to c = (0,0,5) is sqrt(|c|^2 - (c.u)^2) = sqrt(25 - 25/3)
# = 4.08 > r = 1, so the ray misses the sphere, and its z = x stays
# outside the sphere's box z in [4,6] while x, y are in [-1,1]: it misses
# the box too.  The textbook quadratic's discriminant is -188 exactly
# (b^2 = (6e10 - 10)^2 against 4ac' = 12 ((1e10)^2 + (1e10)^2 + (1e10 -
# 5)^2 - 1)) but b^2 ~ 3.6e21 rounds by ~1e6 in double, so the textbook
# kernel alone may call it a hit; the tree tests the box first, and the
# scene's answer is the true one (fuzz_scene found the difference).
test scene-6.6 --method=textbook: a hit off the primitive is culled with its box
$ printf 'sphere c=0,0,5 r=1\n' | raycalc -q --method=textbook scene - o=1e10,1e10,1e10 d=-1,-1,-1
? 1

test scene-5.17 a NUL byte in a scene
$ printf 'sphere\n\0sphere\n' | raycalc scene - o=0,0,-5 d=0,0,1
! raycalc: (standard input):2: a NUL byte (not a text file?)
? 2

# --- 7. --version after "scene" -------------------------------------------

# --version is an option like --help: also after "scene FILE" (the
# completion offers it there), before the file is read.
test scene-7.1 --version after scene FILE, and before scene
$ raycalc scene tests/scenes/basic.scene o=0,0,-5 d=0,0,1 --version | sed 's/[0-9][0-9]*\.[0-9][0-9]*\.[0-9][0-9]*$/VERSION/'; raycalc --version scene /nonexistent | sed 's/[0-9][0-9]*\.[0-9][0-9]*\.[0-9][0-9]*$/VERSION/'
> raycalc VERSION
> raycalc VERSION
? 0

# --- 8. the heading's counts ------------------------------------------------

# One unit sphere: 1 primitive, bounded, so the hierarchy is its one leaf:
# "1 primitive", "1 node" (it once said "1 primitives", "1 nodes").  The
# ray o=(0,0,-5) d=(0,0,1) hits it at t = 4, (0,0,-1).
test scene-8.1 one primitive: singular "primitive" and "node"
$ printf 'sphere r=1 name=ball\n' | raycalc --ascii scene - o=0,0,-5 d=0,0,1
~ scene (standard input): 1 primitive (1 in a bounding volume hierarchy of 1 node, 0 unbounded)
~ hit: t = 4 at (0, 0, -1)
? 0

# A sphere and a plane: 2 primitives, the plane unbounded; 1 in the
# hierarchy, again 1 node.
test scene-8.2 two primitives, one unbounded: "1 node"
$ printf 'sphere r=1\nplane n=0,0,1 D=3\n' | raycalc --ascii scene - o=0,0,-5 d=0,0,1
~ scene (standard input): 2 primitives (1 in a bounding volume hierarchy of 1 node, 1 unbounded)
? 0

# --- 9. --batch: many rays against one scene ---------------------------------

# The rays of the file's header: from (0,0,-5) along +z "near" at t = 4,
# (0,0,-1); from (0,0,2) the triangle (line 6, unnamed) at t = 1, (0,0,3);
# from (5,5,-5) along -z nothing (the plane z = 20 is behind).
test scene-9.1 --batch after FILE: one answer a line, brief by default
$ printf 'o=0,0,-5 d=0,0,1\no=0,0,2 d=0,0,1\no=5,5,-5 d=0,0,-1\n' | raycalc scene tests/scenes/basic.scene --batch
> 4 0 0 -1 near
> 1 0 0 3 6
> miss
? 0

test scene-9.2 --batch before scene, as for a primitive
$ printf 'o=0,0,-5 d=0,0,1\n' | raycalc --batch scene tests/scenes/basic.scene
> 4 0 0 -1 near
? 0

# Blank and comment lines give no answer; name= comes first on its answer
# line; a zero direction and a primitive's word are bad lines (5 and 6):
# "error", the message on stderr, the run goes on, exit status 2.
test scene-9.3 names, comments, bad lines
$ printf 'o=0,0,-5 d=0,0,1\n\n# a comment\no=0,0,2 d=0,0,1 name=up\no=0,0,-5 d=0,0,0\nr=2\no=5,5,-5 d=0,0,-1 name=away\n' | raycalc scene tests/scenes/basic.scene --batch
> 4 0 0 -1 near
> up 1 0 0 3 6
> error
> error
> away miss
! raycalc: line 5: d=0,0,0: direction must not be the zero vector
! raycalc: line 6: r=2: unknown parameter for scene (o, d, tmin, tmax, name: the primitives are in the file)
? 2

# The command line's ray words are every line's defaults, which a line
# may override.  near's t are 4 and 6: with tmin=5 the nearest hit is
# near's far side, t = 6 at (0,0,1) (the triangle is at t = 8); with
# tmax=3 there is none.
test scene-9.4 the command line's o, d, tmin, tmax under each line's
$ printf 'o=0,0,-5\no=0,0,2\no=0,0,-5 tmin=5\no=0,0,-5 tmax=3\n' | raycalc scene tests/scenes/basic.scene --batch d=0,0,1
> 4 0 0 -1 near
> 1 0 0 3 6
> 6 0 0 1 near
> miss
? 0

test scene-9.5 --batch --any: hit or miss
$ printf 'o=0,0,-5 d=0,0,1\no=5,5,-5 d=0,0,-1\n' | raycalc --any scene tests/scenes/basic.scene --batch
> hit
> miss
? 0

# The first line's intersections are those of scene-3.1.  From
# (10,10,-10) along +z: line 7's sphere (centre (10,10,10), r = 1) at
# t = 20 -+ 1 = 19, 21 and the plane z = 20 at t = 30; everything else is
# at x, y within 1 of 0.  From (50,50,50) along +x nothing at all.
test scene-9.6 --batch --all: every intersection on one line, "; " apart
$ printf 'o=0,0,-5 d=0,0,1\no=10,10,-10 d=0,0,1 name=side\no=50,50,50 d=1,0,0\n' | raycalc --all scene tests/scenes/basic.scene --batch
> 4 0 0 -1 near; 6 0 0 1 near; 8 0 0 3 6; 9 0 0 4 far; 11 0 0 6 far; 14 0 0 9 box2; 15 0 0 10 box2; 25 0 0 20 wall
> side 19 10 10 9 7; 21 10 10 11 7; 30 10 10 20 wall
> miss
? 0

# JSON Lines: the object of one ray without the per-primitive reasons
# (culled_by, skipped: O(n) a ray), "ray" for a named one; a bad line is
# {"line":N,"error":...} as in batch mode.
test scene-9.7 --batch --json: JSON Lines
$ printf 'o=0,0,-5 d=0,0,1 name=a\no=0,0,-5 d=0,0,0\n' | raycalc --json scene tests/scenes/basic.scene --batch
~ {"ray":"a","query":"nearest","hit":true,"nearest":{"line":2,"name":"near","primitive":"sphere","t":4,"point":[0,0,-1],"normal":[0,0,-1]},"hits":[],"tested":
~ 
~ {"line":2,"error":"d=0,0,0: direction must not be the zero vector"}
! raycalc: line 2: d=0,0,0: direction must not be the zero vector
? 2

# A bad line keeps its name, so that a co-process can match the answer:
# line 2's 2D origin against a 3D direction is an error, answered under
# its name=bad (placed before or after the bad word alike); line 3 has a
# bad name itself and gets a bare "error".  Line 1: the unit sphere 10
# ahead, t = 9 at (0, 0, -1).
test scene-9.7b a bad batch line answers under its name
$ printf 'o=0,0,-10 d=0,0,1 name=a\no=0,0 d=0,0,1 name=bad\nname=b@d o=0,0,-10 d=0,0,1\n' | raycalc --batch scene tests/scenes/basic.scene 2>/dev/null
> a 9 0 0 -1 near
> bad error
> error
? 2

test scene-9.7c the same in JSON Lines
$ printf 'name=bad o=0,0 d=0,0,1\n' | raycalc --json --batch scene tests/scenes/basic.scene 2>/dev/null
> {"ray":"bad","line":1,"error":"d=0,0,1: 3 components, but o=0,0 has 2"}
? 2

# flat.scene is 2D: the circle (line 2) from (-5,0) along +x at t = 4,
# (-1,0); a 3D ray is a bad line.
test scene-9.8 a 2D scene: rays of its dimension only
$ printf 'o=-5,0 d=1,0\no=-5,0,0 d=1,0,0\n' | raycalc --batch scene tests/scenes/flat.scene
> 4 -1 0 2
> error
! raycalc: line 2: o=-5,0,0: 3 components, but the scene is 2D
? 2

# Without a ray on the command line each primitive's dimension is its
# own; they must agree (the scene is read from fd 3, stdin being rays).
test scene-9.9 --batch: every primitive has the first one's dimension
$ printf 'sphere c=0,0 r=1\nsphere c=0,0,0\n' | raycalc scene /dev/fd/3 --batch 3<&0 </dev/null
! raycalc: /dev/fd/3:2: a 3D sphere in a 2D scene (every primitive has the dimension of the first)
? 2

test scene-9.10 --batch: a bad scene stops before any ray is read
$ printf 'o=0,0,-5 d=0,0,1\n' | raycalc scene tests/scenes/bad.scene --batch
! raycalc: tests/scenes/bad.scene:4: r=-1: radius must be positive
? 2

test scene-9.11 --batch: the scene cannot be standard input
$ printf 'o=0,0,-5 d=0,0,1\n' | raycalc scene - --batch
! raycalc: scene -: with --batch the rays are on standard input; give the scene as a file
? 2

test scene-9.12 --explain is for one ray
$ printf 'o=0,0,-5 d=0,0,1\n' | raycalc --explain scene tests/scenes/basic.scene --batch
! raycalc: --explain and --batch: --explain reports on one ray
? 2

# The limit holds for the scene's lines too: the scene "sphere name=ball"
# (16 bytes; from fd 3) and the rays "o=0,0,-5 d=0,0,1" (16 bytes: t = 4
# at (0,0,-1)) fit in 20 bytes, the second ray's 31 do not.
test scene-9.13 a line over RAYCALC_MAX_LINE is a bad line
$ printf 'sphere name=ball\n' | { printf 'o=0,0,-5 d=0,0,1\no=0,0,-5 d=0,0,1 tmin=0 tmax=10\n' | RAYCALC_MAX_LINE=20 raycalc scene /dev/fd/3 --batch; } 3<&0
> 4 0 0 -1 ball
> error
! raycalc: line 2: line longer than 20 bytes (RAYCALC_MAX_LINE sets the limit)
? 2

# --- 10. the report of one ray does not grow with the scene ----------------

# 33 primitives, more than the 20 listed one by one: the unit sphere
# "target", the plane z = 20 (unbounded: always tested; hit at
# t = (20 + 5)/1 = 25, not nearer), the plane x = 5 (parallel to the ray:
# d.n = 0, o.n = 0 != 5, no hit) and 30 unit spheres at (0, 3i, 0),
# i = 1..30, whose boxes (y in [3i-1, 3i+1]) the ray x = y = 0 misses.
test scene-10.1 a larger scene: counts by reason, not a line each
$ awk 'BEGIN { print "sphere name=target"; print "plane n=0,0,1 D=20"; print "plane n=1,0,0 D=5"; for (i = 1; i <= 30; i++) print "sphere c=0," 3 * i ",0" }' | raycalc --ascii scene - o=0,0,-5 d=0,0,1 | sed -n '/other primitives/,$p'
> 32 other primitives (--explain lists each):
>   1 tested: hit, not nearer than t = 4
>   1 tested: no hit in front of the origin
>   30 culled: the ray misses its bounding box
> 
> nearest hit: line 1 (target) sphere at t = 4, point (0, 0, -1), normal (0, 0, -1)
> tested 3, culled 30 of 33
? 0

test scene-10.2 --explain lists each primitive of a larger scene
$ awk 'BEGIN { print "sphere name=target"; print "plane n=0,0,1 D=20"; print "plane n=1,0,0 D=5"; for (i = 1; i <= 30; i++) print "sphere c=0," 3 * i ",0" }' | raycalc --ascii --explain scene - o=0,0,-5 d=0,0,1 | grep -c '^line '
> 32
? 0

test scene-10.3 --explain: the lines are today's
$ awk 'BEGIN { print "sphere name=target"; print "plane n=0,0,1 D=20"; print "plane n=1,0,0 D=5"; for (i = 1; i <= 30; i++) print "sphere c=0," 3 * i ",0" }' | raycalc --ascii --explain scene - o=0,0,-5 d=0,0,1
~ line 2: plane: tested: hit at t = 25, not nearer than t = 4
~ line 3: plane: tested: no hit in front of the origin
~ line 33: sphere: the ray misses its bounding box
? 0

test scene-10.4 JSON: the same counts
$ awk 'BEGIN { print "sphere name=target"; print "plane n=0,0,1 D=20"; print "plane n=1,0,0 D=5"; for (i = 1; i <= 30; i++) print "sphere c=0," 3 * i ",0" }' | raycalc --json scene - o=0,0,-5 d=0,0,1
~ "tested":3,"culled":30,"culled_by":{"missed":30,"beyond":0,"any":0}}
? 0

# --any: the unbounded planes come first, and z = 20 (t = 25) is a hit,
# so the search stops there, before any box is tested: all 32 others
# were not needed (the 30 boxes off the ray were never looked at).
test scene-10.5 --any on the larger scene
$ awk 'BEGIN { print "sphere name=target"; print "plane n=0,0,1 D=20"; print "plane n=1,0,0 D=5"; for (i = 1; i <= 30; i++) print "sphere c=0," 3 * i ",0" }' | raycalc --ascii --any scene - o=0,0,-5 d=0,0,1 | sed -n '/other primitives/,$p'
> 32 other primitives (--explain lists each):
>   32 culled: not needed for --any
>
> hit: line 2 is hit in front of the origin
> tested 1, culled 32 of 33
? 0

# --- 11. bounded input: FILE:LINE past a limit ------------------------------

# basic.scene's primitives are on lines 2, 3, 5 (line 4 is blank), and
# the 4th, the triangle, on line 6.
test scene-11.1 RAYCALC_MAX_PRIMS: one more is an error at its line
$ RAYCALC_MAX_PRIMS=3 raycalc scene tests/scenes/basic.scene o=0,0,-5 d=0,0,1
! raycalc: tests/scenes/basic.scene:6: more than 3 primitives (RAYCALC_MAX_PRIMS sets the limit)
? 2

test scene-11.2 an endless scene on standard input ends at the limit
$ yes 'sphere r=1' | RAYCALC_MAX_PRIMS=1000 raycalc scene - o=0,0,-5 d=0,0,1
! raycalc: (standard input):1001: more than 1000 primitives (RAYCALC_MAX_PRIMS sets the limit)
? 2

test scene-11.3 a file without newlines ends at the line limit
$ raycalc scene /dev/zero o=0,0,-5 d=0,0,1
! raycalc: /dev/zero:1: line longer than 65536 bytes (RAYCALC_MAX_LINE sets the limit)
? 2

# basic.scene's first line, a comment, is 72 bytes.
test scene-11.4 RAYCALC_MAX_LINE applies to scene files
$ RAYCALC_MAX_LINE=16 raycalc scene tests/scenes/basic.scene o=0,0,-5 d=0,0,1
! raycalc: tests/scenes/basic.scene:1: line longer than 16 bytes (RAYCALC_MAX_LINE sets the limit)
? 2

test scene-11.5 a bad RAYCALC_MAX_PRIMS
$ RAYCALC_MAX_PRIMS=0 raycalc scene tests/scenes/basic.scene o=0,0,-5 d=0,0,1
! raycalc: RAYCALC_MAX_PRIMS=0: expected an integer from 1 to 1000000000
? 2
