# obj.t: Wavefront OBJ meshes in scenes (issue 14, item 2): raycalc scene
# F.obj, and the scene line "mesh file=F.obj [name=N]".  Fixtures in
# tests/scenes/; every expected value is derived by hand below.
#
# square.obj: the unit square in z = 0, one quad 1/1/1 2/2/1 3/3/1 4/4/1
# (line 13), v1..v4 = (0,0) (1,0) (1,1) (0,1).  Fanned (v1, vi, vi+1):
#   square#1 = A (0,0,0), B (1,0,0), C (1,1,0): the half y <= x
#   square#2 = A (0,0,0), B (1,1,0), C (0,1,0): the half y >= x
# A ray straight down from (px, py, 1), d = (0,0,-1), meets z = 0 at
# t = 1, point (px, py, 0).  In square#2, P = A + l2 (B - A) + l3 (C - A)
# = (l2, l2 + l3): (0.25, 0.75) is l2 = 0.25, l3 = 0.5, l1 = 0.25, and
# the normal AB x AC = (1,1,0) x (0,1,0) = (0,0,1).  In square#1,
# P = (l2 + l3, l3): (0.75, 0.25) is l3 = 0.25, l2 = 0.5, l1 = 0.25.

# --- 1. faces: the v/vt/vn forms, a quad and a pentagon fanned ----------

test obj-1.1 a quad in the v/vt/vn form is two triangles, (v1,v2,v3) and (v1,v3,v4)
$ raycalc -q scene tests/scenes/square.obj o=0.25,0.75,1 d=0,0,-1; raycalc -q scene tests/scenes/square.obj o=0.75,0.25,1 d=0,0,-1
> 1 0.25 0.75 0 square#2
> 1 0.75 0.25 0 square#1
? 0

test obj-1.2 the nearest triangle's line (the f line), normal and barycentrics
$ raycalc --json scene tests/scenes/square.obj o=0.25,0.75,1 d=0,0,-1
~ "nearest":{"line":13,"name":"square#2","primitive":"triangle","t":1,"point":[0.25,0.75,0],"normal":[0,0,1],"barycentric":[0.25,0.25,0.5]}
? 0

test obj-1.3 the other half of the quad
$ raycalc --json scene tests/scenes/square.obj o=0.75,0.25,1 d=0,0,-1
~ "nearest":{"line":13,"name":"square#1","primitive":"triangle","t":1,"point":[0.75,0.25,0],"normal":[0,0,1],"barycentric":[0.25,0.5,0.25]}
? 0

# pentagon.obj: f -5//-1 ... -1//-1 after five vertices is f 1 2 3 4 5
# of (0,0) (2,0) (2,2) (1,3) (0,2) in z = 0.  Fanned from (0,0):
#   #1 = (0,0) (2,0) (2,2): P = (2 l2 + 2 l3, 2 l3); (1.5, 0.5) is
#        l3 = 0.25, l2 = 0.5, l1 = 0.25
#   #2 = (0,0) (2,2) (1,3): P = (2 l2 + l3, 2 l2 + 3 l3); (1, 2.5) is
#        2 l3 = 1.5, l3 = 0.75, l2 = 0.125, l1 = 0.125
#   #3 = (0,0) (1,3) (0,2): P = (l2, 3 l2 + 2 l3); (0.5, 2) is
#        l2 = 0.5, l3 = 0.25, l1 = 0.25
# From z = 4 with d = (0,0,-2): t = 4/2 = 2.  No o or g: the names are
# "#K" alone.
test obj-1.4 a pentagon of negative indices in the v//vn form: three triangles of a fan
$ printf 'o=1.5,0.5,4\no=1,2.5,4\no=0.5,2,4\n' | raycalc scene tests/scenes/pentagon.obj --batch d=0,0,-2
> 2 1.5 0.5 0 #1
> 2 1 2.5 0 #2
> 2 0.5 2 0 #3
? 0

test obj-1.5 the pentagon's barycentrics, each in its own triangle
$ printf 'o=1.5,0.5,4\no=1,2.5,4\no=0.5,2,4\n' | raycalc --json scene tests/scenes/pentagon.obj --batch d=0,0,-2
~ "name":"#1","primitive":"triangle","t":2,"point":[1.5,0.5,0],"normal":[0,0,1],"barycentric":[0.25,0.5,0.25]}
~ "name":"#2","primitive":"triangle","t":2,"point":[1,2.5,0],"normal":[0,0,1],"barycentric":[0.125,0.125,0.75]}
~ "name":"#3","primitive":"triangle","t":2,"point":[0.5,2,0],"normal":[0,0,1],"barycentric":[0.25,0.5,0.25]}
? 0

# Outside the pentagon: (1.9, 2.5) is above the edge (2,2)-(1,3), where
# x + y = 4 (1.9 + 2.5 = 4.4 > 4); nothing else is in the scene.
test obj-1.6 a ray beside the polygon misses every triangle of its fan
$ raycalc -q scene tests/scenes/pentagon.obj o=1.9,2.5,4 d=0,0,-2
? 1

test obj-1.7 the report of one ray counts what the mesh became and ignored
$ raycalc --ascii scene tests/scenes/square.obj o=0.25,0.75,1 d=0,0,-1
~ scene tests/scenes/square.obj: 2 primitives (2 in a bounding volume hierarchy of 1 node, 0 unbounded)
~ mesh tests/scenes/square.obj: 4 vertices, 1 face, 2 triangles; ignored: vt 4, vn 1, comment 2
~ == line 13 (square#2): the nearest hit
~ line 13 (square#1): triangle: tested: no hit in front of the origin
~ nearest hit: line 13 (square#2) triangle at t = 1, point (0.25, 0.75, 0), normal (0, 0, 1), l = (0.25, 0.25, 0.5)
? 0

test obj-1.8 the extension is .obj in any case
$ raycalc -q scene tests/scenes/case.OBJ o=0.25,0.25,1 d=0,0,-1
> 1 0.25 0.25 0 #1
? 0

# "-" is always a scene file, never an OBJ: "v" is no primitive.
test obj-1.9 standard input is a scene file
$ printf 'v 0 0 0\n' | raycalc scene - o=0,0,1 d=0,0,-1
!~ (standard input):1: v: unknown primitive
? 2

# --- 2. names: [NAME.][OBJECT[.GROUP]]#K ----------------------------------

# names.obj: seven triangles (0,0) (1,0) (0,1) at z = 1..7, the K-th at
# z = K; the ray up from (0.25, 0.25, 0) meets the K-th at t = K.  The
# names: none (#1); o body (body#2); g left arm: the first group name
# (body.left#3); g alone ends the group (body#4); o alone ends the
# object (#5); g solo without an object (solo#6); o odd$name" with '$'
# and '"' written as '_' (odd_name_#7).
test obj-2.1 o and g name the triangles that follow
$ raycalc -q --all scene tests/scenes/names.obj o=0.25,0.25,0 d=0,0,1
> 1 0.25 0.25 1 #1
> 2 0.25 0.25 2 body#2
> 3 0.25 0.25 3 body.left#3
> 4 0.25 0.25 4 body#4
> 5 0.25 0.25 5 #5
> 6 0.25 0.25 6 solo#6
> 7 0.25 0.25 7 odd_name_#7
? 0

# A scene on standard input: file= relative to the working directory.
test obj-2.2 a mesh line's name= comes first
$ printf 'mesh file=tests/scenes/names.obj name=pile\n' | raycalc -q --all scene - o=0.25,0.25,0 d=0,0,1
> 1 0.25 0.25 1 pile#1
> 2 0.25 0.25 2 pile.body#2
> 3 0.25 0.25 3 pile.body.left#3
> 4 0.25 0.25 4 pile.body#4
> 5 0.25 0.25 5 pile#5
> 6 0.25 0.25 6 pile.solo#6
> 7 0.25 0.25 7 pile.odd_name_#7
? 0

# --- 3. ignored statements, counted ---------------------------------------

# ignored.obj (CR LF): 2 comment lines, mtllib, o thing, v 0 0 0 1 (a w),
# v 2 0 0, v 0 2 0, 3 vt, 1 vn, 1 vp, usemtl, "s off" and "s 1", l, p,
# cstype (another keyword), and f 1/1/1 2/2/1 3/3/1 continued over lines
# 18-20 with a comment after it.  The triangle (0,0) (2,0) (0,2): P =
# (2 l2, 2 l3); (0.5, 0.5) is l2 = l3 = 0.25, l1 = 0.5; t = 1 from z = 1.
test obj-3.1 JSON counts every ignored kind; a continued face is read whole
$ raycalc --json scene tests/scenes/ignored.obj o=0.5,0.5,1 d=0,0,-1
> {"query":"nearest","hit":true,"nearest":{"line":18,"name":"thing#1","primitive":"triangle","t":1,"point":[0.5,0.5,0],"normal":[0,0,1],"barycentric":[0.5,0.25,0.25]},"hits":[],"tested":1,"culled":0,"culled_by":{"missed":0,"beyond":0,"any":0},"meshes":[{"file":"tests/scenes/ignored.obj","line":null,"vertices":3,"faces":1,"triangles":1,"ignored":{"vt":3,"vn":1,"vp":1,"s":2,"usemtl":1,"mtllib":1,"l":1,"p":1,"other":1,"comment":2}}]}
? 0

test obj-3.2 the text lists the kinds ignored
$ raycalc --ascii scene tests/scenes/ignored.obj o=0.5,0.5,1 d=0,0,-1
~ mesh tests/scenes/ignored.obj: 3 vertices, 1 face, 1 triangle; ignored: vt 3, vn 1, vp 1, s 2, usemtl 1, mtllib 1, l 1, p 1, other 1, comment 2
? 0

# The mesh from fd 3 through a scene on standard input: v v v f, nothing
# else.  (0,0) (1,0) (0,1) at z = 0, (0.25, 0.25) inside, t = 1.
test obj-3.3 nothing ignored
$ printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n' | { printf 'mesh file=/dev/fd/3\n' | raycalc --ascii scene - o=0.25,0.25,1 d=0,0,-1; } 3<&0
~ mesh /dev/fd/3 (line 1): 3 vertices, 1 face, 1 triangle; ignored: nothing
~ nearest hit: line 1 (#1) triangle at t = 1, point (0.25, 0.25, 0), normal (0, 0, 1), l = (0.5, 0.25, 0.25)
? 0

# --- 4. a mesh line in a scene --------------------------------------------

# mesh.scene: line 3 the sphere "ball", c = (0.25, 0.75, 3), r = 1; line 4
# "mesh file=square.obj name=floor", relative to tests/scenes/.  Down
# from (0.25, 0.75, 5): the sphere at z = 4 and 2 (t = 1, 3), the floor
# at z = 0 (t = 5) in its half y >= x, floor.square#2.
test obj-4.1 a mesh line: its path is relative to the scene file
$ raycalc -q --all scene tests/scenes/mesh.scene o=0.25,0.75,5 d=0,0,-1
> 1 0.25 0.75 4 ball
> 3 0.25 0.75 2 ball
> 5 0.25 0.75 0 floor.square#2
? 0

# From below, (0.75, 0.25, -1) up: the floor's half y <= x at t = 1, before
# the sphere (its nearest point z = 2 is at t = 3; the ray, at distance
# sqrt(0.5^2 + 0.5^2) = 0.707 < 1 from its centre, does meet it).
test obj-4.2 the nearest is a triangle of the mesh, named and at the mesh's line
$ raycalc --json scene tests/scenes/mesh.scene o=0.75,0.25,-1 d=0,0,1
~ "nearest":{"line":4,"name":"floor.square#1","primitive":"triangle","t":1,"point":[0.75,0.25,0],"normal":[0,0,1],"barycentric":[0.25,0.5,0.25]}
~ "meshes":[{"file":"tests/scenes/square.obj","line":4,"vertices":4,"faces":1,"triangles":2,"ignored":{"vt":4,"vn":1,"vp":0,"s":0,"usemtl":0,"mtllib":0,"l":0,"p":0,"other":0,"comment":2}}]
? 0

test obj-4.3 text: the mesh's line in the heading and each triangle's name
$ raycalc --ascii scene tests/scenes/mesh.scene o=0.25,0.75,5 d=0,0,-1
~ scene tests/scenes/mesh.scene: 3 primitives (3 in a bounding volume hierarchy of 1 node, 0 unbounded)
~ mesh tests/scenes/square.obj (line 4): 4 vertices, 1 face, 2 triangles; ignored: vt 4, vn 1, comment 2
~ line 4 (floor.square#1): triangle: bounding box entered at t = 5 beyond the nearest hit t = 1
~ line 4 (floor.square#2): triangle: bounding box entered at t = 5 beyond the nearest hit t = 1
~ nearest hit: line 3 (ball) sphere at t = 1, point (0.25, 0.75, 4), normal (0, 0, 1)
? 0

# The two triangles share line 4: --explain's JSON names them.
test obj-4.4 --explain JSON: a mesh triangle's name beside its line
$ raycalc --json --explain scene tests/scenes/mesh.scene o=0.25,0.75,5 d=0,0,-1
~ "skipped":[{"line":4,"name":"floor.square#1","reason":"beyond","entry":5},{"line":4,"name":"floor.square#2","reason":"beyond","entry":5}]
? 0

# From standard input the path is the working directory's, where there
# is no square.obj: the relative path of 4.1 is the scene file's.
test obj-4.5 from standard input a relative path is the working directory's
$ printf 'mesh file=square.obj\n' | raycalc scene - o=0,0,1 d=0,0,-1
! raycalc: (standard input):1: file=square.obj: No such file or directory
? 2

test obj-4.6 a missing mesh file: the scene's line, the path as typed and as opened
$ printf '\nmesh file=no-such.obj\n' >"${TMPDIR:-/tmp}/raycalc-obj-4.6.scene"; raycalc scene "${TMPDIR:-/tmp}/raycalc-obj-4.6.scene" o=0,0,1 d=0,0,-1 2>&1 | sed "s|${TMPDIR:-/tmp}|TMP|g"; rm -f "${TMPDIR:-/tmp}/raycalc-obj-4.6.scene"
> raycalc: TMP/raycalc-obj-4.6.scene:2: file=no-such.obj: TMP/no-such.obj: No such file or directory
? 0

test obj-4.7 a missing OBJ scene
$ raycalc scene tests/scenes/no-such.obj o=0,0,1 d=0,0,-1
! raycalc: tests/scenes/no-such.obj: No such file or directory
? 2

test obj-4.8 a mesh line needs file=
$ printf 'sphere\nmesh name=m\n' | raycalc scene - o=0,0,5 d=0,0,-1
! raycalc: (standard input):2: mesh: missing file=PATH
? 2

test obj-4.9 a mesh line takes file= and name= only
$ printf 'mesh file=tests/scenes/square.obj r=1\n' | raycalc scene - o=0,0,5 d=0,0,-1
! raycalc: (standard input):1: r=1: unknown word for mesh (file, name)
? 2

test obj-4.10 file= once
$ printf 'mesh file=a.obj file=b.obj\n' | raycalc scene - o=0,0,5 d=0,0,-1
! raycalc: (standard input):1: file=b.obj: file given twice
? 2

test obj-4.11 a mesh is 3D: not under a 2D ray
$ raycalc scene tests/scenes/square.obj o=0,0 d=0,1
! raycalc: tests/scenes/square.obj: a mesh is 3D, but o=0,0 has 2 components
? 2

# In batch mode without a ray the first primitive sets the dimension
# (the scene from fd 3, the rays on stdin).
test obj-4.12 a mesh is 3D: not in a 2D scene
$ printf 'sphere c=0,0\nmesh file=tests/scenes/square.obj\n' | raycalc scene /dev/fd/3 --batch 3<&0 </dev/null
! raycalc: /dev/fd/3:2: a 3D mesh in a 2D scene (every primitive has the dimension of the first)
? 2

test obj-4.13 a mesh is made of triangles: their methods only
$ raycalc --method=geometric scene tests/scenes/square.obj o=0,0,5 d=0,0,-1
! raycalc: tests/scenes/square.obj: --method=geometric: unknown method for triangle, which a mesh is made of (stable, textbook, mt)
? 2

# --method=mt is the triangle's: E1 = B - A = (1,1,0), E2 = C - A =
# (0,1,0) of square#2, and t = 5 from z = 5; u, v = l2, l3 = 0.25, 0.5.
test obj-4.14 a triangle's method applies to the mesh
$ raycalc --ascii --method=mt scene tests/scenes/square.obj o=0.25,0.75,5 d=0,0,-1
~ 1. edges  E1 = B - A = (1, 1, 0),   E2 = C - A = (0, 1, 0)
~ nearest hit: line 13 (square#2) triangle at t = 5, point (0.25, 0.75, 0), normal (0, 0, 1), l = (0.25, 0.25, 0.5)
? 0

# --- 5. watertight, and many rays -----------------------------------------

# octa.obj: |x| + |y| + |z| = 1.  Along d = (1,1,0) from the centre the
# line crosses the edge (1,0,0)-(0,1,0) at (0.5,0.5,0), t = 0.5, which
# faces #1 (1 3 5) and #5 (1 6 3) share, and behind, the edge
# (-1,0,0)-(0,-1,0) at t = -0.5, of faces #4 (2 4 5) and #8 (2 6 4).  A
# shared edge is hit in both faces, none is lost between them; equal t
# go by the triangles' order in the file.
test obj-5.1 a ray along a shared edge hits both faces
$ raycalc -q --all scene tests/scenes/octa.obj o=0,0,0 d=1,1,0; raycalc -q scene tests/scenes/octa.obj o=0,0,0 d=1,1,0
> -0.5 -0.5 -0.5 0 #4
> -0.5 -0.5 -0.5 0 #8
> 0.5 0.5 0.5 0 #1
> 0.5 0.5 0.5 0 #5
> 0.5 0.5 0.5 0 #1
? 0

# From the centre along d the octahedron is met at t = 1/(|dx| + |dy| +
# |dz|): 124 directions of {-2..2}^3, through vertices (d = (1,0,0)),
# edges (d = (1,1,0)) and faces, none missed, each t and point within
# 1e-15 of the exact ones (1/3, 1/5 are not doubles).
test obj-5.2 watertight: every direction of a grid, through vertices and edges, hits
$ awk 'BEGIN { for (x = -2; x <= 2; x++) for (y = -2; y <= 2; y++) for (z = -2; z <= 2; z++) if (x || y || z) print "o=0,0,0 d=" x "," y "," z " name=" x "_" y "_" z }' | raycalc scene tests/scenes/octa.obj --batch | awk 'function a(x) { return x < 0 ? -x : x } { split($1, d, "_"); s = a(d[1]) + a(d[2]) + a(d[3]); if ($2 == "miss" || a($2 * s - 1) > 1e-15 || a(a($3) + a($4) + a($5) - 1) > 1e-15) bad++ } END { print NR " rays, " bad + 0 " wrong" }'
> 124 rays, 0 wrong
? 0

# 10^4 random directions with 17 digits: the same t = 1/|d|_1, within
# 1e-15 relative.
test obj-5.3 scene F.obj --batch answers many rays, one line each
$ awk 'BEGIN { srand(14); for (i = 0; i < 10000; i++) printf "o=0,0,0 d=%.17g,%.17g,%.17g\n", rand() - 0.5, rand() - 0.5, rand() - 0.5 }' >"${TMPDIR:-/tmp}/raycalc-obj-5.3"; raycalc scene tests/scenes/octa.obj --batch <"${TMPDIR:-/tmp}/raycalc-obj-5.3" | paste -d ' ' "${TMPDIR:-/tmp}/raycalc-obj-5.3" - | awk 'function a(x) { return x < 0 ? -x : x } { split(substr($2, 3), d, ","); s = a(d[1]) + a(d[2]) + a(d[3]); if ($3 == "miss" || a($3 * s - 1) > 1e-15 || a(a($4) + a($5) + a($6) - 1) > 1e-15) bad++ } END { print NR " rays, " bad + 0 " wrong" }'; rm -f "${TMPDIR:-/tmp}/raycalc-obj-5.3"
> 10000 rays, 0 wrong
? 0

# --- 6. bad OBJ input: FILE:LINE, status 2, nothing on stdout --------------

# bad-index.obj: 2 comment lines, 8 vertices, f 1 2 9 on line 11.
test obj-6.1 a face index out of range
$ raycalc scene tests/scenes/bad-index.obj o=0,0,5 d=0,0,-1
! raycalc: tests/scenes/bad-index.obj:11: f: vertex index 9 out of range (8 vertices)
? 2

test obj-6.2 a face index 0
$ printf 'v 0 0 0\nf 1 0 1\n' | { printf 'mesh file=/dev/fd/3\n' | raycalc scene - o=0,0,5 d=0,0,-1; } 3<&0
! raycalc: /dev/fd/3:2: f: vertex index 0 (indices start at 1, or -1 for the latest)
? 2

test obj-6.3 a negative index before the first vertex
$ printf 'v 0 0 0\nf 1 -2 1\n' | { printf 'mesh file=/dev/fd/3\n' | raycalc scene - o=0,0,5 d=0,0,-1; } 3<&0
! raycalc: /dev/fd/3:2: f: vertex index -2 out of range (1 vertex)
? 2

test obj-6.4 an index too large for any count
$ printf 'v 0 0 0\nf 99999999999999999999999 1 1\n' | { printf 'mesh file=/dev/fd/3\n' | raycalc scene - o=0,0,5 d=0,0,-1; } 3<&0
! raycalc: /dev/fd/3:2: f: vertex index 99999999999999999999999 out of range (1 vertex)
? 2

test obj-6.5 a face of fewer than 3 vertices
$ printf 'v 0 0 0\nv 1 0 0\n\nf 1 2\n' | { printf 'mesh file=/dev/fd/3\n' | raycalc scene - o=0,0,5 d=0,0,-1; } 3<&0
! raycalc: /dev/fd/3:4: f: a face with 2 vertices (at least 3)
? 2

test obj-6.6 a bad number
$ printf 'v 0 0 0\nv 1 0.5.0 0\n' | { printf 'mesh file=/dev/fd/3\n' | raycalc scene - o=0,0,5 d=0,0,-1; } 3<&0
! raycalc: /dev/fd/3:2: v: 0.5.0: not a number
? 2

test obj-6.7 a number out of range
$ printf 'v 1e400 0 0\n' | { printf 'mesh file=/dev/fd/3\n' | raycalc scene - o=0,0,5 d=0,0,-1; } 3<&0
! raycalc: /dev/fd/3:1: v: 1e400: number out of range
? 2

test obj-6.8 no fraction: "/" separates a face's indices
$ printf 'v 1/2 0 0\n' | { printf 'mesh file=/dev/fd/3\n' | raycalc scene - o=0,0,5 d=0,0,-1; } 3<&0
! raycalc: /dev/fd/3:1: v: 1/2: not a number
? 2

test obj-6.9 a vertex is 3 or 4 numbers
$ printf 'v 0 0\n' | { printf 'mesh file=/dev/fd/3\n' | raycalc scene - o=0,0,5 d=0,0,-1; } 3<&0; printf 'v 0 0 0 1 1\n' | { printf 'mesh file=/dev/fd/3\n' | raycalc scene - o=0,0,5 d=0,0,-1; } 3<&0
! raycalc: /dev/fd/3:1: v: 2 numbers (expected x y z [w])
! raycalc: /dev/fd/3:1: v: more than 4 numbers (expected x y z [w])
? 2

# (0,0,0) (1,1,1) (2,2,2) are collinear, as in scene-5.6.
test obj-6.10 a degenerate triangle, as a scene's triangle line
$ printf 'v 0 0 0\nv 1 1 1\nv 2 2 2\nf 1 2 3\n' | { printf 'mesh file=/dev/fd/3\n' | raycalc scene - o=0,0,5 d=0,0,-1; } 3<&0
! raycalc: /dev/fd/3:4: f: vertices 1, 2, 3: triangle is degenerate (A, B and C are collinear or coincide)
? 2

# A square fanned from a vertex has no degenerate triangle, but a fan
# from (0,0) over the collinear (1,0), (2,0): its first triangle.
test obj-6.11 a degenerate triangle of a fan
$ printf 'v 0 0 0\nv 1 0 0\nv 2 0 0\nv 1 1 0\nf 1 2 3 4\n' | { printf 'mesh file=/dev/fd/3\n' | raycalc scene - o=0,0,5 d=0,0,-1; } 3<&0
! raycalc: /dev/fd/3:5: f: vertices 1, 2, 3: triangle is degenerate (A, B and C are collinear or coincide)
? 2

test obj-6.12 texture and normal indices are checked against vt and vn
$ printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nf 1/1 2/2 3/1\n' | { printf 'mesh file=/dev/fd/3\n' | raycalc scene - o=0,0,5 d=0,0,-1; } 3<&0; printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nf 1//1 2//-2 3//1\n' | { printf 'mesh file=/dev/fd/3\n' | raycalc scene - o=0,0,5 d=0,0,-1; } 3<&0
! raycalc: /dev/fd/3:5: f: texture coordinate index 2 out of range (1 texture coordinate)
! raycalc: /dev/fd/3:5: f: normal index -2 out of range (1 normal)
? 2

test obj-6.13 a reference is v, v/vt, v//vn or v/vt/vn
$ printf 'v 0 0 0\nf 1/ 1 1\n' | { printf 'mesh file=/dev/fd/3\n' | raycalc scene - o=0,0,5 d=0,0,-1; } 3<&0; printf 'v 0 0 0\nf 1 1 x\n' | { printf 'mesh file=/dev/fd/3\n' | raycalc scene - o=0,0,5 d=0,0,-1; } 3<&0
! raycalc: /dev/fd/3:2: f: 1/: a reference is v, v/vt, v//vn or v/vt/vn
! raycalc: /dev/fd/3:2: f: vertex index x: not an integer
? 2

# An error in a continued statement is at its first line (2).
test obj-6.14 a continued statement is reported at its first line
$ printf 'v 0 0 0\nf 1 \\\n 1 \\\n 7\n' | { printf 'mesh file=/dev/fd/3\n' | raycalc scene - o=0,0,5 d=0,0,-1; } 3<&0
! raycalc: /dev/fd/3:2: f: vertex index 7 out of range (1 vertex)
? 2

test obj-6.15 a NUL byte
$ printf 'v 0 0 0\nv 1\0 0 0\n' | { printf 'mesh file=/dev/fd/3\n' | raycalc scene - o=0,0,5 d=0,0,-1; } 3<&0
! raycalc: /dev/fd/3:2: a NUL byte (not a text file?)
? 2

# --- 7. bounded input ---------------------------------------------------------

# octa.obj: 3 comment lines, the vertices on lines 4-9, the faces 10-17.
# With at most 3 primitives: the 4th triangle (line 13) is one too many;
# with at most 1, the vertices may be 3: the 4th (line 7) is too many.
test obj-7.1 RAYCALC_MAX_PRIMS bounds the triangles
$ RAYCALC_MAX_PRIMS=3 raycalc scene tests/scenes/octa.obj o=0,0,5 d=0,0,-1
! raycalc: tests/scenes/octa.obj:13: more than 3 primitives (RAYCALC_MAX_PRIMS sets the limit)
? 2

test obj-7.2 and three times as many vertices
$ RAYCALC_MAX_PRIMS=1 raycalc scene tests/scenes/octa.obj o=0,0,5 d=0,0,-1
! raycalc: tests/scenes/octa.obj:7: more than 3 vertices (3 times RAYCALC_MAX_PRIMS, which sets the limit)
? 2

# The limit counts a mesh's triangles with the scene's primitives: the
# sphere on line 1 and 3 of octa.obj's 8 (its line 12) fill 4.
test obj-7.3 a mesh's triangles count toward the scene's limit
$ printf 'sphere\nmesh file=tests/scenes/octa.obj\n' | RAYCALC_MAX_PRIMS=4 raycalc scene - o=0,0,5 d=0,0,-1
! raycalc: tests/scenes/octa.obj:13: more than 4 primitives (RAYCALC_MAX_PRIMS sets the limit)
? 2

# octa.obj's first line is 70 bytes.
test obj-7.4 RAYCALC_MAX_LINE applies to OBJ files
$ RAYCALC_MAX_LINE=40 raycalc scene tests/scenes/octa.obj o=0,0,5 d=0,0,-1
! raycalc: tests/scenes/octa.obj:1: line longer than 40 bytes (RAYCALC_MAX_LINE sets the limit)
? 2

test obj-7.5 a file without newlines ends at the line limit
$ printf 'mesh file=/dev/zero\n' | raycalc scene - o=0,0,5 d=0,0,-1
! raycalc: /dev/zero:1: line longer than 65536 bytes (RAYCALC_MAX_LINE sets the limit)
? 2

# The lines, 11 and 10 bytes, fit in 20 each (as does the scene's
# mesh line, 19), but not joined.
test obj-7.6 and to a statement's continued lines joined
$ printf 'f 1 2 3 4 \\\n 5 6 7 8 9\n' | { printf 'mesh file=/dev/fd/3\n' | RAYCALC_MAX_LINE=20 raycalc scene - o=0,0,5 d=0,0,-1; } 3<&0
! raycalc: /dev/fd/3:1: a statement continued to line 2 is longer than 20 bytes (RAYCALC_MAX_LINE sets the limit)
? 2

# A backslash on the last line continues into the end of the file: the
# face is read as it stands.  (0,0) (1,0) (0,1), (0.25, 0.25) inside.
test obj-7.7 a continuation at the end of the file
$ printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3 \\' | { printf 'mesh file=/dev/fd/3\n' | raycalc -q scene - o=0.25,0.25,5 d=0,0,-1; } 3<&0
> 5 0.25 0.25 0 #1
? 0

# --- 8. scene lines and meshes interleaved -----------------------------------

# mixed.scene: line 3 the sphere "top", c = (0.5, 0.25, 20), r = 1; line 4
# square.obj named floor (4 vertices); line 5 the sphere "low", c = (0.5,
# 0.25, -5), r = 1; line 6 names.obj (21 vertices, after square.obj's 4).
# Up the line x = 0.5, y = 0.25 from z = -10: through low's centre, at
# z = -6 and -4 (t = 4, 6); the floor at z = 0 (t = 10) in its half
# y <= x, floor.square#1; names.obj's K-th triangle, (0,0) (1,0) (0,1) at
# z = K, x + y = 0.75 < 1 inside, at t = 10 + K; top's centre, z = 19
# and 21 (t = 29, 31).  floor.square#2 (y >= x) is met by its box only.
test obj-8.1 interleaved: each mesh's triangles and the lines around them, by t
$ raycalc -q --all scene tests/scenes/mixed.scene o=0.5,0.25,-10 d=0,0,1
> 4 0.5 0.25 -6 low
> 6 0.5 0.25 -4 low
> 10 0.5 0.25 0 floor.square#1
> 11 0.5 0.25 1 #1
> 12 0.5 0.25 2 body#2
> 13 0.5 0.25 3 body.left#3
> 14 0.5 0.25 4 body#4
> 15 0.5 0.25 5 #5
> 16 0.5 0.25 6 solo#6
> 17 0.5 0.25 7 odd_name_#7
> 29 0.5 0.25 19 top
> 31 0.5 0.25 21 top
? 0

# The 11 primitives: top, floor's 2, low, names.obj's 7; each box is on
# the line, so --all tests all 11, and each mesh triangle is at its mesh
# line.
test obj-8.2 interleaved, JSON: each triangle at its own mesh's line
$ raycalc --json --all scene tests/scenes/mixed.scene o=0.5,0.25,-10 d=0,0,1
~ {"line":4,"name":"floor.square#1","primitive":"triangle","t":10,"point":[0.5,0.25,0],"front":true}
~ {"line":5,"name":"low","primitive":"sphere","t":4,"point":[0.5,0.25,-6],"front":true}
~ {"line":6,"name":"odd_name_#7","primitive":"triangle","t":17,"point":[0.5,0.25,7],"front":true}
~ "tested":11,"culled":0,
? 0

test obj-8.3 interleaved, text: the triangle without an intersection is listed at its mesh line
$ raycalc --ascii --all scene tests/scenes/mixed.scene o=0.5,0.25,-10 d=0,0,1
~ scene tests/scenes/mixed.scene: 11 primitives (11 in a bounding volume hierarchy of
~ line 4 (floor.square#2): triangle: tested: no intersection
~ line 5 (low): sphere: tested: 2 intersections
~ line 6 (body.left#3): triangle: tested: 1 intersection
~ tested 11, culled 0 of 11
? 0

# From z = 3.5 up: names.obj's 4th triangle (z = 4) at t = 0.5, its
# vertices those of the second mesh: A (0,0,4), B (1,0,4), C (0,1,4);
# (0.5, 0.25) = A + l2 (B - A) + l3 (C - A) is l2 = 0.5, l3 = 0.25,
# l1 = 0.25; AB x AC = (1,0,0) x (0,1,0) = (0,0,1).
test obj-8.4 interleaved: the nearest is a triangle of the second mesh, from its own vertices
$ raycalc --json scene tests/scenes/mixed.scene o=0.5,0.25,3.5 d=0,0,1
~ "nearest":{"line":6,"name":"body#4","primitive":"triangle","t":0.5,"point":[0.5,0.25,4],"normal":[0,0,1],"barycentric":[0.25,0.5,0.25]}
? 0

# The same OBJ twice: a.square#1 and b.square#1 are the same triangle,
# hit at the same t = 1 from (0.75, 0.25, 1) down; the tie goes to the
# earlier, a's, and --all lists both by their order in the scene.
test obj-8.5 one OBJ twice: equal t go to the earlier mesh
$ printf 'mesh file=tests/scenes/square.obj name=a\nmesh file=tests/scenes/square.obj name=b\n' | raycalc -q scene - o=0.75,0.25,1 d=0,0,-1; printf 'mesh file=tests/scenes/square.obj name=a\nmesh file=tests/scenes/square.obj name=b\n' | raycalc -q --all scene - o=0.75,0.25,1 d=0,0,-1
> 1 0.75 0.25 0 a.square#1
> 1 0.75 0.25 0 a.square#1
> 1 0.75 0.25 0 b.square#1
? 0

# --- 9. the word mesh ---------------------------------------------------------
# A mesh line misspelt is a near name, and outside a scene "mesh" says
# where it belongs.
test obj-9.1 a misspelt mesh line: did you mean mesh
$ printf 'mseh file=x.obj\n' | raycalc scene - o=0,0,0 d=0,0,1
! raycalc: (standard input):1: mseh: unknown primitive: did you mean mesh (mesh file=F.obj)?
? 2

test obj-9.2 an unknown scene line lists mesh too
$ printf 'blob r=1\n' | raycalc scene - o=0,0,0 d=0,0,1
! raycalc: (standard input):1: blob: unknown primitive (sphere, plane, triangle, box, cylinder, disk, quad; or mesh file=F.obj)
? 2

test obj-9.3 mesh is not an exercise
$ raycalc mesh file=x.obj
! raycalc: mesh: a line of a scene file (mesh file=F.obj), not an exercise: raycalc scene F.obj o=... d=...
? 2
