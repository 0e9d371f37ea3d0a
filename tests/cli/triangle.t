# triangle.t: ray-triangle (3D only).  N = AB x AC, D = A.N,
# t = (D - o.N)/(d.N), P = o + t*d, inside iff the three dots
# (AB x AP).N, (BC x BP).N, (CA x CP).N are all >= 0 (edges and vertices
# count), barycentric lambda_A = (BC x BP).N / N.N etc.
#
# Most tests use A=(0,0,0) B=(4,0,0) C=(0,4,0): AB=(4,0,0), AC=(0,4,0),
# N = (0,0,16), D = 0.  A ray o=(x,y,5) d=(0,0,-1) has d.N = -16,
# D - o.N = -80, t = 5, P = (x,y,0); lambda_B = x/4, lambda_C = y/4,
# lambda_A = 1 - (x+y)/4.  Inside iff x >= 0, y >= 0, x + y <= 4.

# Man page example: A=(1,0,0) B=(0,1,0) C=(0,0,1): AB=(-1,1,0),
# AC=(-1,0,1), N=(1,1,1), D=1; o=0 d=(1,1,2): d.N=4, t=1/4,
# P=(0.25,0.25,0.5) = lambdas (0.25,0.25,0.5): inside.
test triangle-1.1 man page example
$ raycalc -q triangle o=0,0,0 d=1,1,2 A=1,0,0 B=0,1,0 C=0,0,1
> 0.25 0.25 0.25 0.5
? 0

# Interior point (1,1): P=(1,1,0).
test triangle-1.2 interior point
$ raycalc -q triangle o=1,1,5 d=0,0,-1 A=0,0,0 B=4,0,0 C=0,4,0
> 5 1 1 0
? 0

# Long aliases vertexA vertexB vertexC origin direction.
test triangle-1.3 aliases vertexA vertexB vertexC
$ raycalc -q triangle origin=1,1,5 direction=0,0,-1 vertexA=0,0,0 vertexB=4,0,0 vertexC=0,4,0
> 5 1 1 0
? 0

# A triangle in the plane x=0: A=0 B=(0,2,0) C=(0,0,2): AB x AC =
# (2*2-0, 0, 0) = (4,0,0), D=0; o=(-3,0.5,0.5) d=(1,0,0): d.N=4,
# D-o.N=12, t=3, P=(0,0.5,0.5).
test triangle-1.4 triangle in the plane x = 0
$ raycalc -q triangle o=-3,0.5,0.5 d=1,0,0 A=0,0,0 B=0,2,0 C=0,0,2
> 3 0 0.5 0.5
? 0

# Oblique ray o=(0,0,4) d=(1,1,-2): d.N = -32, D-o.N = -64, t = 2,
# P = (2,2,0): on edge BC (x+y=4).
test triangle-1.5 oblique ray onto edge BC
$ raycalc -q triangle o=0,0,4 d=1,1,-2 A=0,0,0 B=4,0,0 C=0,4,0
> 2 2 2 0
? 0

# --- 2. edges and vertices count as inside ---------------------------
test triangle-2.1 point on edge AB
$ raycalc -q triangle o=2,0,5 d=0,0,-1 A=0,0,0 B=4,0,0 C=0,4,0
> 5 2 0 0
? 0

test triangle-2.2 point on edge BC
$ raycalc -q triangle o=2,2,5 d=0,0,-1 A=0,0,0 B=4,0,0 C=0,4,0
> 5 2 2 0
? 0

test triangle-2.3 point on edge CA
$ raycalc -q triangle o=0,1,5 d=0,0,-1 A=0,0,0 B=4,0,0 C=0,4,0
> 5 0 1 0
? 0

test triangle-2.4 point on vertex A
$ raycalc -q triangle o=0,0,5 d=0,0,-1 A=0,0,0 B=4,0,0 C=0,4,0
> 5 0 0 0
? 0

test triangle-2.5 point on vertex B
$ raycalc -q triangle o=4,0,5 d=0,0,-1 A=0,0,0 B=4,0,0 C=0,4,0
> 5 4 0 0
? 0

test triangle-2.6 point on vertex C
$ raycalc -q triangle o=0,4,5 d=0,0,-1 A=0,0,0 B=4,0,0 C=0,4,0
> 5 0 4 0
? 0

# --- 3. outside ------------------------------------------------------
# P=(3,3,0): x+y = 6 > 4, beyond BC.
test triangle-3.1 outside beyond edge BC
$ raycalc -q triangle o=3,3,5 d=0,0,-1 A=0,0,0 B=4,0,0 C=0,4,0
? 1

# P=(-1,1,0): beyond CA.
test triangle-3.2 outside beyond edge CA
$ raycalc -q triangle o=-1,1,5 d=0,0,-1 A=0,0,0 B=4,0,0 C=0,4,0
? 1

# P=(1,-1,0): beyond AB.
test triangle-3.3 outside beyond edge AB
$ raycalc -q triangle o=1,-1,5 d=0,0,-1 A=0,0,0 B=4,0,0 C=0,4,0
? 1

# P=(5,0,0): on the line of AB, past B.
test triangle-3.4 outside on the extension of an edge
$ raycalc -q triangle o=5,0,5 d=0,0,-1 A=0,0,0 B=4,0,0 C=0,4,0
? 1

# --- 4. behind, parallel ---------------------------------------------
# o=(1,1,-5) d=(0,0,-1): d.N = -16, D - o.N = 80, t = -5: P=(1,1,0) is
# inside but behind the origin.
test triangle-4.1 inside but behind the origin
$ raycalc -q triangle o=1,1,-5 d=0,0,-1 A=0,0,0 B=4,0,0 C=0,4,0
? 1

# d=(1,0,0): d.N = 0: parallel.
test triangle-4.2 parallel ray above the plane
$ raycalc -q triangle o=1,1,5 d=1,0,0 A=0,0,0 B=4,0,0 C=0,4,0
? 1

# A ray in the plane of the triangle, through it: d.N = 0, still the
# parallel case (no hit).
test triangle-4.3 ray in the plane of the triangle is parallel
$ raycalc -q triangle o=-1,1,0 d=1,0,0 A=0,0,0 B=4,0,0 C=0,4,0
? 1

# --- 5. winding ------------------------------------------------------
# A=0 B=(0,4,0) C=(4,0,0): N = (0,4,0)x(4,0,0) = (0,0,-16); o=(1,1,5)
# d=(0,0,-1): d.N = 16, D - o.N = 80, t = 5, P = (1,1,0), inside.
test triangle-5.1 reversed winding: both sides count
$ raycalc -q triangle o=1,1,5 d=0,0,-1 A=0,0,0 B=0,4,0 C=4,0,0
> 5 1 1 0
? 0

# From below: o=(1,1,-5) d=(0,0,1): d.N = 16, D - o.N = 80, t = 5.
test triangle-5.2 hit from the back side
$ raycalc -q triangle o=1,1,-5 d=0,0,1 A=0,0,0 B=4,0,0 C=0,4,0
> 5 1 1 0
? 0

# --- 6. methods ------------------------------------------------------
# Moller-Trumbore on 1.2: e1=(4,0,0) e2=(0,4,0), pvec = d x e2 = (4,0,0),
# det = 16, tvec = (1,1,5), u = 4/16, qvec = tvec x e1 = (0,20,-4),
# v = 4/16, t = e2.qvec/det = 80/16 = 5: exact.
test triangle-6.1 --method=mt
$ raycalc -q --method=mt triangle o=1,1,5 d=0,0,-1 A=0,0,0 B=4,0,0 C=0,4,0
> 5 1 1 0
? 0

test triangle-6.2 --method=textbook
$ raycalc -q --method=textbook triangle o=1,1,5 d=0,0,-1 A=0,0,0 B=4,0,0 C=0,4,0
> 5 1 1 0
? 0

test triangle-6.3 --method=mt outside
$ raycalc -q --method=mt triangle o=3,3,5 d=0,0,-1 A=0,0,0 B=4,0,0 C=0,4,0
? 1

# --- 7. derivation ---------------------------------------------------
test triangle-7.1 derivation: verdict of the man example
$ raycalc --ascii triangle o=0,0,0 d=1,1,2 A=1,0,0 B=0,1,0 C=0,0,1
~ hit: t = 0.25 at (0.25, 0.25, 0.5)
? 0

test triangle-7.2 derivation: outside is a miss
$ raycalc --ascii triangle o=3,3,5 d=0,0,-1 A=0,0,0 B=4,0,0 C=0,4,0
~ miss
? 1

test triangle-7.3 derivation: parallel, no inside-outside test
$ raycalc --ascii triangle o=1,1,5 d=1,0,0 A=0,0,0 B=4,0,0 C=0,4,0
~ parallel
~ miss
? 1
