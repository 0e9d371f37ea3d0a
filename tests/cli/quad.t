# quad.t: ray-quad, the parallelogram Q + alpha u + beta v with
# 0 <= alpha, beta <= 1 (3D only), as in Ray Tracing: The Next Week:
# n = u x v, D = n.Q, t = (D - n.o)/(n.d), p = o + t*d, q = p - Q,
# w = n/(n.n), alpha = w.(q x v), beta = w.(u x q); inside iff both are
# in [0, 1] (edges and corners count).
#
# Most tests use Q=(0,0,0) u=(4,0,0) v=(0,2,0): n = u x v =
# (0*0 - 0*2, 0*0 - 4*0, 4*2 - 0*0) = (0,0,8), D = 0, n.n = 64,
# w = (0,0,1/8).  A ray o=(x,y,5) d=(0,0,-1) has n.o = 40,
# D - n.o = -40, n.d = -8, t = 5, p = q = (x,y,0);
# q x v = (x,y,0) x (0,2,0) = (0,0,2x), alpha = 2x/8 = x/4;
# u x q = (4,0,0) x (x,y,0) = (0,0,4y), beta = 4y/8 = y/2.
# So inside iff 0 <= x <= 4 and 0 <= y <= 2.

# --- 1. hits -----------------------------------------------------------

# (x,y) = (1,1): alpha = 1/4, beta = 1/2, inside; the whole derivation.
# d.n^ = -1 < 0 with n^ = n/|n| = (0,0,1): the front face.  |d| = 1.
test quad-1.1 the whole ASCII derivation of a hit
$ raycalc --ascii quad o=1,1,5 d=0,0,-1 Q=0,0,0 u=4,0,0 v=0,2,0
> ray-quad   r(t) = o + t*d,  o = (1, 1, 5),  d = (0, 0, -1),  Q = (0, 0, 0),  u = (4, 0, 0),  v = (0, 2, 0)
> 1. plane  n = u x v = (0, 0, 8),   D = n*Q = 0
> 2. t = (D - n*o) / (n*d):   D - n*o = -40,   n*d = -8
>      t = 5
> 3. point  p = r(t) = (1, 1, 0)
> 4. in the plane  q = p - Q = (1, 1, 0),   w = n / (n*n) = (0, 0, 1/8) = (0, 0, 0.125)
> 5. alpha = w*(q x v),  q x v = (0, 0, 2)   alpha = 1/4 = 0.25
>    beta = w*(u x q),  u x q = (0, 0, 4)   beta = 1/2 = 0.5
>      0 <= alpha <= 1 and 0 <= beta <= 1 ok   -> p is inside the quad (edges and corners count)
> 6. unit normal  n^ = n/|n|
>      n^ = (0, 0, 1)   d*n^ < 0: front face (the side n^ points to)
> hit: t = 5 at (1, 1, 0)
? 0

test quad-1.2 --brief: t and the point
$ raycalc -q quad o=1,1,5 d=0,0,-1 Q=0,0,0 u=4,0,0 v=0,2,0
> 5 1 1 0
? 0

test quad-1.3 long aliases origin, direction, corner
$ raycalc -q quad origin=1,1,5 direction=0,0,-1 corner=0,0,0 u=4,0,0 v=0,2,0
> 5 1 1 0
? 0

# A quad in the plane x = 1: Q=(1,0,0) u=(0,2,0) v=(0,0,2):
# n = (2*2 - 0*0, 0*0 - 0*2, 0*0 - 2*0) = (4,0,0), D = n.Q = 4.
# o=(-1,0,0) d=(1,1,1): n.o = -4, D - n.o = 8, n.d = 4, t = 2,
# p = (1,2,2), q = (0,2,2), w = (4,0,0)/16 = (1/4,0,0);
# q x v = (2*2 - 2*0, 2*0 - 0*2, 0*0 - 2*0) = (4,0,0): alpha = 1;
# u x q = (2*2 - 0*2, 0*0 - 0*2, 0*2 - 2*0) = (4,0,0): beta = 1.
# The corner Q + u + v = (1,2,2), exactly.  d.n^ = 1 > 0: the back face.
test quad-1.4 oblique ray at the far corner, from the back
$ raycalc --ascii quad o=-1,0,0 d=1,1,1 Q=1,0,0 u=0,2,0 v=0,0,2
~ 1. plane  n = u x v = (4, 0, 0),   D = n*Q = 4
~ 2. t = (D - n*o) / (n*d):   D - n*o = 8,   n*d = 4
~ 4. in the plane  q = p - Q = (0, 2, 2),   w = n / (n*n) = (1/4, 0, 0) = (0.25, 0, 0)
~ q x v = (4, 0, 0)   alpha = 1
~ u x q = (4, 0, 0)   beta = 1
~ exactly alpha = 1 and beta = 1   -> p is the corner Q + u + v, which counts as inside
~ d*n^ > 0: back face
~ hit: t = 2 at (1, 2, 2)
? 0

# --- 2. misses beyond an edge -------------------------------------------

# (x,y) = (5,1): alpha = 5/4 > 1: beyond the edge alpha = 1.
test quad-2.1 beyond the edge alpha = 1
$ raycalc --ascii quad o=5,1,5 d=0,0,-1 Q=0,0,0 u=4,0,0 v=0,2,0
~ alpha = 5/4 = 1.25
~      alpha > 1   -> p lies beyond the edge alpha = 1 (Q + u to Q + u + v): outside the quad
~ miss: the ray meets the plane outside the quad
? 1

# (x,y) = (1,-1): beta = -1/2 < 0: beyond the edge beta = 0.
test quad-2.2 beyond the edge beta = 0
$ raycalc --ascii quad o=1,-1,5 d=0,0,-1 Q=0,0,0 u=4,0,0 v=0,2,0
~ beta = -1/2 = -0.5
~      beta < 0   -> p lies beyond the edge beta = 0 (Q to Q + u): outside the quad
? 1

# (x,y) = (-1,3): alpha = -1/4 < 0 and beta = 3/2 > 1: beyond two edges.
test quad-2.3 beyond two edges
$ raycalc --ascii quad o=-1,3,5 d=0,0,-1 Q=0,0,0 u=4,0,0 v=0,2,0
~      alpha < 0 and beta > 1   -> p lies beyond the edges alpha = 0 (Q to Q + v) and beta = 1 (Q + v to Q + u + v): outside the quad
? 1

test quad-2.4 --brief: a miss prints nothing
$ raycalc -q quad o=5,1,5 d=0,0,-1 Q=0,0,0 u=4,0,0 v=0,2,0
? 1

# --- 3. exactly on an edge or a corner: inside ---------------------------

# (x,y) = (4,1): alpha = 1 exactly, beta = 1/2: the edge alpha = 1.
test quad-3.1 on the edge alpha = 1
$ raycalc --ascii quad o=4,1,5 d=0,0,-1 Q=0,0,0 u=4,0,0 v=0,2,0
~ 0 <= alpha <= 1 and 0 <= beta <= 1 ok, and exactly alpha = 1   -> p is on the edge alpha = 1 (Q + u to Q + u + v), which counts as inside
~ hit: t = 5 at (4, 1, 0)
? 0

# (x,y) = (0,0): alpha = beta = 0, the corner Q itself.
test quad-3.2 at the corner Q
$ raycalc --ascii quad o=0,0,5 d=0,0,-1 Q=0,0,0 u=4,0,0 v=0,2,0
~ exactly alpha = 0 and beta = 0   -> p is the corner Q, which counts as inside
? 0

# (x,y) = (4,0): alpha = 1, beta = 0: the corner Q + u.
test quad-3.3 at the corner Q + u, brief
$ raycalc -q quad o=4,0,5 d=0,0,-1 Q=0,0,0 u=4,0,0 v=0,2,0
> 5 4 0 0
? 0

# (x,y) = (0,2): alpha = 0, beta = 1: the corner Q + v.
test quad-3.4 at the corner Q + v
$ raycalc --ascii quad o=0,2,5 d=0,0,-1 Q=0,0,0 u=4,0,0 v=0,2,0
~ -> p is the corner Q + v, which counts as inside
? 0

# --- 4. parallel ------------------------------------------------------

# d=(1,0,0): n.d = 0, D - n.o = -40: parallel, no intersection.
test quad-4.1 parallel to the plane
$ raycalc --ascii quad o=1,1,5 d=1,0,0 Q=0,0,0 u=4,0,0 v=0,2,0
> ray-quad   r(t) = o + t*d,  o = (1, 1, 5),  d = (1, 0, 0),  Q = (0, 0, 0),  u = (4, 0, 0),  v = (0, 2, 0)
> 1. plane  n = u x v = (0, 0, 8),   D = n*Q = 0
> 2. t = (D - n*o) / (n*d):   D - n*o = -40,   n*d = 0
>      n*d = 0: the ray is parallel to the quad's plane   -> no intersection
> miss: the ray never meets the quad's plane
? 1

# o=(1,1,0) in the plane, d=(1,0,0): n.d = 0 and D - n.o = 0; as in the
# book (and the triangle) a ray in the plane is parallel: no hit.
test quad-4.2 a ray in the quad's plane is parallel
$ raycalc --ascii quad o=1,1,0 d=1,0,0 Q=0,0,0 u=4,0,0 v=0,2,0
~ D - n*o = 0,   n*d = 0
~ miss: the ray never meets the quad's plane
? 1

# --- 5. behind -----------------------------------------------------------

# o=(1,1,-5) d=(0,0,-1): n.o = -40, D - n.o = 40, n.d = -8, t = -5 < 0;
# p = (1,1,0) is inside (alpha 1/4, beta 1/2) but behind the origin.
test quad-5.1 inside, but behind the origin
$ raycalc --ascii quad o=1,1,-5 d=0,0,-1 Q=0,0,0 u=4,0,0 v=0,2,0
~ D - n*o = 40,   n*d = -8
~      t = -5
~ 7. t < 0: the intersection lies behind the origin
~ miss: no intersection in front of the origin
? 1

# --- 6. the interval [tmin, tmax] --------------------------------------

# t = 5 as in 1.1.  tmax=4: 5 > 4, cut off.
test quad-6.1 tmax cuts the hit off
$ raycalc --ascii quad o=1,1,5 d=0,0,-1 Q=0,0,0 u=4,0,0 v=0,2,0 tmax=4
~ 7. in the ray's interval [0, 4] (tmin <= t <= tmax):   t = 5 no
~ miss: no intersection in [0, 4]
? 1

# tmin=5: t = 5 is the end of the interval, which counts.
test quad-6.2 t exactly at tmin counts
$ raycalc --ascii quad o=1,1,5 d=0,0,-1 Q=0,0,0 u=4,0,0 v=0,2,0 tmin=5
~ 7. in the ray's interval [5, inf) (tmin <= t <= tmax):   t = 5 ok
~ note: t = 5 is exactly tmin = 5
~ hit: t = 5 at (1, 1, 0)
? 0

test quad-6.3 tmin past the hit, brief
$ raycalc -q quad o=1,1,5 d=0,0,-1 Q=0,0,0 u=4,0,0 v=0,2,0 tmin=6
? 1

# --- 7. textbook -------------------------------------------------------

# The same small integers in double: every step exact, the same answer.
test quad-7.1 --method=textbook derivation
$ raycalc --ascii --method=textbook quad o=1,1,5 d=0,0,-1 Q=0,0,0 u=4,0,0 v=0,2,0
~ (method: textbook)
~ alpha = w*(q x v),  q x v = (0, 0, 2)   alpha = 1/4 = 0.25
~ beta = w*(u x q),  u x q = (0, 0, 4)   beta = 1/2 = 0.5
~ hit: t = 5 at (1, 1, 0)
? 0

test quad-7.2 --method=textbook brief, outside
$ raycalc -q --method=textbook quad o=5,1,5 d=0,0,-1 Q=0,0,0 u=4,0,0 v=0,2,0
? 1

test quad-7.3 --method=textbook parallel
$ raycalc --ascii --method=textbook quad o=1,1,5 d=1,0,0 Q=0,0,0 u=4,0,0 v=0,2,0
~ n*d = 0: the ray is parallel
? 1

test quad-7.4 no other method
$ raycalc --method=mt quad o=1,1,5 d=0,0,-1 Q=0,0,0 u=4,0,0 v=0,2,0
!~ raycalc:
? 2

# --- 8. JSON -----------------------------------------------------------

# 1.1's numbers under their keys; exact strings of the same.
test quad-8.1 JSON steps and exact steps
$ raycalc --json quad o=1,1,5 d=0,0,-1 Q=0,0,0 u=4,0,0 v=0,2,0
~ "primitive":"quad","dimension":3,"method":"stable","hit":true
~ "point":[1,1,0],"normal":[0,0,1],"front":true
~ "steps":{"n":[0,0,8],"D":0,"numerator":-40,"denominator":-8,"case":"inside","t":5,"point":[1,1,0],"q":[1,1,0],"nn":64,"w":[0,0,0.125],"q_cross_v":[0,0,2],"u_cross_q":[0,0,4],"alpha":0.25,"beta":0.5,"inside":true
~ "exact":{"n":["0","0","8"],"D":"0","numerator":"-40","denominator":"-8","case":"inside","t":"5","point":["1","1","0"],"alpha":"1/4","beta":"1/2"
~ "exact_agrees":true
? 0

test quad-8.2 JSON of a parallel ray: the steps stop at the case
$ raycalc --json --no-exact quad o=1,1,5 d=1,0,0 Q=0,0,0 u=4,0,0 v=0,2,0
> {"primitive":"quad","dimension":3,"method":"stable","hit":false,"hits":[],"steps":{"n":[0,0,8],"D":0,"numerator":-40,"denominator":0,"case":"parallel"}}
? 1

# (x,y) = (5,1): outside, no hits; alpha 5/4, beta 1/2.
test quad-8.3 JSON of a miss beyond an edge
$ raycalc --json --no-exact quad o=5,1,5 d=0,0,-1 Q=0,0,0 u=4,0,0 v=0,2,0
~ "hit":false,"hits":[]
~ "case":"outside"
~ "alpha":1.25,"beta":0.5,"inside":false
? 1

# --- 9. exact values ------------------------------------------------------

# o=(0,0,3) d=(1,1,-9): n.o = 24, D - n.o = -24, n.d = -72, t = 1/3,
# p = (1/3,1/3,0), q x v = (0,0,2/3): alpha = (2/3)/8 = 1/12;
# u x q = (0,0,4/3): beta = (4/3)/8 = 1/6.
test quad-9.1 --exact: t, p, alpha, beta as fractions
$ raycalc --exact quad o=0,0,3 d=1,1,-9 Q=0,0,0 u=4,0,0 v=0,2,0
~ D − n·o = -24,   n·d = -72
~      t = 1/3 ≈ 0.3333333333333333
~ p = r(t) = (1/3, 1/3, 0)
~ α = 1/12 ≈ 0.08333333333333333
~ β = 1/6 ≈ 0.16666666666666666
? 0

test quad-9.2 --exact --json: the exact strings
$ raycalc --exact --json quad o=0,0,3 d=1,1,-9 Q=0,0,0 u=4,0,0 v=0,2,0
~ "t_exact":"1/3","point_exact":["1/3","1/3","0"]
~ "t":"1/3","point":["1/3","1/3","0"],"alpha":"1/12","beta":"1/6"
? 0

# Typed decimals: o = (0.5, 0.25, 5) with the base quad: alpha = 0.5/4 =
# 1/8, beta = 0.25/2 = 1/8, t = 5.
test quad-9.3 --exact --brief with decimals
$ raycalc --exact -q quad o=0.5,0.25,5 d=0,0,-1 Q=0,0,0 u=4,0,0 v=0,2,0
> 5 0.5 0.25 0
? 0

# --- 10. batch and scenes -----------------------------------------------

# The lines set o over the command line's d and quad: (1,1) inside,
# (5,1) outside (a miss line), (4,2) the corner Q + u + v.
test quad-10.1 batch: one answer per line
$ printf 'o=1,1,5\no=5,1,5\no=4,2,5\n' | raycalc --batch quad d=0,0,-1 Q=0,0,0 u=4,0,0 v=0,2,0
> 5 1 1 0
> miss
> 5 4 2 0
? 0

test quad-10.2 batch JSON
$ printf 'o=1,1,5\n' | raycalc --batch --json --no-exact quad d=0,0,-1 Q=0,0,0 u=4,0,0 v=0,2,0
~ "primitive":"quad"
~ "alpha":0.25,"beta":0.5,"inside":true
? 0

# A scene: the base quad (t = 5 from o=(1,1,5) down) and a sphere
# behind the ray's origin (centre (0,0,10), above it): the quad is the
# nearest hit.
test quad-10.3 a scene with a quad
$ printf 'quad name=q1 Q=0,0,0 u=4,0,0 v=0,2,0\nsphere c=0,0,10 r=1 name=s\n' | raycalc -q scene - o=1,1,5 d=0,0,-1
> 5 1 1 0 q1
? 0

# Two quads sharing the edge x = 4 (Q2 = Q + u = (4,0,0), u2 = (2,0,0),
# the same v): a ray down through (4,1) meets both at t = 5 (--all).
test quad-10.4 a scene: a ray through a shared edge meets both quads
$ printf 'quad name=a Q=0,0,0 u=4,0,0 v=0,2,0\nquad name=b Q=4,0,0 u=2,0,0 v=0,2,0\n' | raycalc -q --all scene - o=4,1,5 d=0,0,-1
~ 5 4 1 0 a
~ 5 4 1 0 b
? 0

# --- 11. bad input ---------------------------------------------------------

test quad-11.1 2D vectors are refused
$ raycalc quad o=1,1 d=0,-1 Q=0,0 u=4,0 v=0,2
! raycalc: o=1,1: quad needs 3D vectors
? 2

# u=(4,0,0), v=(2,0,0): u x v = 0.
test quad-11.2 parallel edges: degenerate, named at v
$ raycalc quad o=1,1,5 d=0,0,-1 Q=0,0,0 u=4,0,0 v=2,0,0
! raycalc: v=2,0,0: quad is degenerate (u and v are parallel, or one is zero: u x v = 0)
? 2

test quad-11.3 a zero edge is degenerate
$ raycalc quad o=1,1,5 d=0,0,-1 Q=0,0,0 u=0,0,0 v=0,2,0
!~ quad is degenerate
? 2

test quad-11.4 a missing edge
$ raycalc quad o=1,1,5 d=0,0,-1 Q=0,0,0 u=4,0,0
!~ raycalc:
!~ v
? 2

test quad-11.5 a zero direction
$ raycalc quad o=1,1,5 d=0,0,0 Q=0,0,0 u=4,0,0 v=0,2,0
!~ raycalc:
? 2

# --- 12. the picture -------------------------------------------------------

# 1.1's hit, t = 5 at (1,1,0), drawn in both views (edge-on with the ray,
# and the quad's plane), with the alpha and beta strips.
test quad-12.1 --svg: both views, the hit and the strips
$ raycalc --svg=- quad o=1,1,5 d=0,0,-1 Q=0,0,0 u=4,0,0 v=0,2,0 | grep -o 'class="hit" data-t="5" data-x="1" data-y="1" data-z="0"\|class="alpha-strip"\|class="beta-strip"\|edge-on: the ray meets the plane\|the quad.s plane' | sort | uniq -c | sed 's/^ *//'
> 1 class="alpha-strip"
> 1 class="beta-strip"
> 2 class="hit" data-t="5" data-x="1" data-y="1" data-z="0"
> 1 edge-on: the ray meets the plane
> 1 the quad's plane
? 0

# (5,1): alpha = 5/4, p outside: crossed out.
test quad-12.2 --svg: a point outside is crossed out
$ raycalc --svg=- quad o=5,1,5 d=0,0,-1 Q=0,0,0 u=4,0,0 v=0,2,0 | grep -c 'p-outside'
> 1
? 0
