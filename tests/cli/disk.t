# disk.t: ray-disk (3D only): the plane through c with normal n,
# D = c.n, t = n.(c - o)/(n.d) (n.d = 0: parallel, no hit), the point
# p = o + t d, then |p - c|^2 <= r^2 (the rim is inside).
# Every expected value below is derived by hand in the comment above it.

# --- 1. hit: the whole derivation ------------------------------------
# o=(1,1,5) d=(0,0,-1) c=(1,2,1) n=(0,0,1) r=2: D = c.n = 1;
# c - o = (0,1,-4), n.(c - o) = -4; n.d = -1; t = -4/-1 = 4;
# p = (1,1,5) + 4 (0,0,-1) = (1,1,1); p - c = (0,-1,0), |p - c|^2 = 1;
# r^2 = 4; 1 <= 4: inside.  n^ = (0,0,1), d.n^ = -1 < 0: front face.
test disk-1.1 hit: D, numerator, denominator, t, point, the rim test
$ raycalc --ascii disk o=1,1,5 d=0,0,-1 c=1,2,1 n=0,0,1 r=2
> ray-disk   r(t) = o + t*d,  o = (1, 1, 5),  d = (0, 0, -1),  c = (1, 2, 1),  n = (0, 0, 1),  r = 2
> 1. the disk's plane through c:  p*n = D,  D = c*n = 1
> 2. insert the ray:  (o + t*d)*n = D   =>   t = n*(c - o) / (n*d)
>      numerator    n*(c - o) = -4
>      denominator  n*d       = -1
> 3. t = -4 / (-1) = 4
> 4. point  p = o + t*d = (1, 1, 1)
> 5. inside the rim?  |p - c|^2 <= r^2
>      p - c     = (0, -1, 0)
>      |p - c|^2 = 1
>      r^2       = 4
>      1 <= 4   -> inside the disk
> 6. unit normal  n^ = n/|n|
>      n^ = (0, 0, 1)   d*n^ < 0: front face (the side n^ points to)
> hit: t = 4 at (1, 1, 1)
? 0

# The same with --brief: t x y z.
test disk-1.2 hit, --brief
$ raycalc -q disk o=1,1,5 d=0,0,-1 c=1,2,1 n=0,0,1 r=2
> 4 1 1 1
? 0

# Long aliases center= normal= radius=.
test disk-1.3 aliases center, normal, radius
$ raycalc -q disk origin=1,1,5 direction=0,0,-1 center=1,2,1 normal=0,0,1 radius=2
> 4 1 1 1
? 0

# A tilted disk: n=(1,1,1) through c=(1,1,1), r=1, o=0, d=(1,1,1):
# D = 3, n.(c - o) = 3, n.d = 3, t = 1, p = (1,1,1) = c: |p - c|^2 = 0.
test disk-1.4 tilted normal, hit at the centre
$ raycalc -q disk o=0,0,0 d=1,1,1 c=1,1,1 n=1,1,1 r=1
> 1 1 1 1
? 0

# --- 2. miss: beyond the rim -----------------------------------------
# o=(3,0,5) d=(0,0,-1) c=0 n=(0,0,1) r=2: D = 0; n.(c - o) = -5;
# n.d = -1; t = 5; p = (3,0,0); |p - c|^2 = 9 > 4 = r^2: outside.
test disk-2.1 miss outside the rim: the derivation stops at the test
$ raycalc --ascii disk o=3,0,5 d=0,0,-1 c=0,0,0 n=0,0,1 r=2
> ray-disk   r(t) = o + t*d,  o = (3, 0, 5),  d = (0, 0, -1),  c = (0, 0, 0),  n = (0, 0, 1),  r = 2
> 1. the disk's plane through c:  p*n = D,  D = c*n = 0
> 2. insert the ray:  (o + t*d)*n = D   =>   t = n*(c - o) / (n*d)
>      numerator    n*(c - o) = -5
>      denominator  n*d       = -1
> 3. t = -5 / (-1) = 5
> 4. point  p = o + t*d = (3, 0, 0)
> 5. inside the rim?  |p - c|^2 <= r^2
>      p - c     = (3, 0, 0)
>      |p - c|^2 = 9
>      r^2       = 4
>      9 > 4   -> outside the disk
> miss: the ray meets the plane outside the disk
? 1

test disk-2.2 miss outside the rim, --brief: nothing
$ raycalc -q disk o=3,0,5 d=0,0,-1 c=0,0,0 n=0,0,1 r=2
? 1

# Tilted: n=(0,1,1) c=0, o=(-1,0,-2) d=(1,1,0): n.(c - o) = 0+0+2 = 2,
# n.d = 1, t = 2, p = (1,2,-2) (on the plane: 2 - 2 = 0), |p|^2 = 9;
# r = 29/10: r^2 = 841/100 < 9: outside.
test disk-2.3 tilted, just beyond the rim
$ raycalc -q disk o=-1,0,-2 d=1,1,0 c=0,0,0 n=0,1,1 r=29/10
? 1

# --- 3. the rim (tangent/edge): it counts ------------------------------
# o=(3,4,-5) d=(0,0,1) c=0 n=(0,0,2) r=5: D = 0; n.(c - o) = 10 (n is
# not a unit vector); n.d = 2; t = 5; p = (3,4,0); |p|^2 = 9 + 16 = 25
# = r^2: on the rim, inside.  n^ = (0,0,1), d.n^ = 1 > 0: back face.
test disk-3.1 exactly on the rim: a hit
$ raycalc --ascii disk o=3,4,-5 d=0,0,1 c=0,0,0 n=0,0,2 r=5
> ray-disk   r(t) = o + t*d,  o = (3, 4, -5),  d = (0, 0, 1),  c = (0, 0, 0),  n = (0, 0, 2),  r = 5
> 1. the disk's plane through c:  p*n = D,  D = c*n = 0
> 2. insert the ray:  (o + t*d)*n = D   =>   t = n*(c - o) / (n*d)
>      numerator    n*(c - o) = 10
>      denominator  n*d       = 2
> 3. t = 10 / 2 = 5
> 4. point  p = o + t*d = (3, 4, 0)
> 5. inside the rim?  |p - c|^2 <= r^2
>      p - c     = (3, 4, 0)
>      |p - c|^2 = 25
>      r^2       = 25
>      25 = r^2: p lies on the rim, which counts   -> inside the disk
> 6. unit normal  n^ = n/|n|
>      n^ = (0, 0, 1)   d*n^ > 0: back face (the side n^ points away from)
> hit: t = 5 at (3, 4, 0)
? 0

# Tilted rim: as 2.3 with r = 3: |p|^2 = 9 = r^2.
test disk-3.2 tilted, on the rim
$ raycalc -q disk o=-1,0,-2 d=1,1,0 c=0,0,0 n=0,1,1 r=3
> 2 1 2 -2
? 0

# The rim as typed: o=(0.6,0.8,-5) d=(0,0,1) c=0 n=(0,0,1) r=1: t = 5,
# p = (3/5, 4/5, 0), |p|^2 = 9/25 + 16/25 = 1 = r^2: on the rim, a hit
# (the answer follows the exercise as typed).  The doubles 0.6 and 0.8
# are not 3/5 and 4/5: Python's fractions give
# F(0.6)**2 + F(0.8)**2 - 1 = +4.44e-17 > 0, so on the library's doubles
# (--no-exact) the point lies just outside: no hit; and the textbook
# method's rounded 0.36 + 0.64000000000000001 = 1.0 <= 1 calls it inside.
test disk-3.3 rim as typed: 3/5, 4/5 lies on it
$ raycalc -q disk o=0.6,0.8,-5 d=0,0,1 c=0,0,0 n=0,0,1 r=1
> 5 0.6 0.8 0
? 0

test disk-3.4 rim on the doubles (--no-exact): 0.6, 0.8 lie outside
$ raycalc --no-exact -q disk o=0.6,0.8,-5 d=0,0,1 c=0,0,0 n=0,0,1 r=1
? 1

test disk-3.5 textbook's rounding puts 0.6, 0.8 on the rim
$ raycalc --no-exact --method=textbook -q disk o=0.6,0.8,-5 d=0,0,1 c=0,0,0 n=0,0,1 r=1
> 5 0.6 0.8 0
? 0

# The derivation follows the exercise as typed and says that the doubles
# disagree; the hit the doubles do not have still gets its normal
# n/|n| = (0,0,1).
test disk-3.8 rim as typed: the note, and the normal of the typed hit
$ raycalc --ascii disk o=0.6,0.8,-5 d=0,0,1 c=0,0,0 n=0,0,1 r=1
~ (case: exact inside, library outside;
~      p - c     = (3/5, 4/5, 0) = (0.6, 0.8, 0)
~      1 = r^2: p lies on the rim, which counts   -> inside the disk
~      n^ = (0, 0, 1)   d*n^ > 0: back face
~ hit: t = 5 at (0.6, 0.8, 0)
? 0

test disk-3.9 rim as typed, JSON: the library's doubles, and the exact case
$ raycalc --json disk o=0.6,0.8,-5 d=0,0,1 c=0,0,0 n=0,0,1 r=1
~ "hit":false,"hits":[]
~ "exact":{"D":"0","numerator":"5","denominator":"1","case":"inside","t":"5","point":["3/5","4/5","0"],"distance2":"1","r2":"1","inside":true}
~ "exact_disagreement_reason":"inputs_rounded"
? 1

# 3,4,5 at 1e300 and at subnormal 1e-320: t = 1 (o_z = -1, d = z),
# p = (3s, 4s, 0), |p|^2 = 25 s^2 = r^2 as typed; on the doubles too
# (Python: F(3e300)**2 + F(4e300)**2 <= F(5e300)**2, and the same at
# 1e-320).
test disk-3.6 rim at 1e300
$ raycalc -q disk o=3e300,4e300,-1 d=0,0,1 c=0,0,0 n=0,0,1 r=5e300
> 1 3e300 4e300 0
? 0

test disk-3.7 rim at subnormal 1e-320, on the doubles
$ raycalc --no-exact -q disk o=3e-320,4e-320,-1 d=0,0,1 c=0,0,0 n=0,0,1 r=5e-320
> 1 3e-320 4e-320 0
? 0

# --- 4. parallel -------------------------------------------------------
# o=(0,0,1) d=(1,0,0) n=(0,0,1): n.d = 0, n.(c - o) = -1 != 0.
test disk-4.1 parallel: no intersection, no rim test
$ raycalc --ascii disk o=0,0,1 d=1,0,0 c=0,0,0 n=0,0,1 r=5
> ray-disk   r(t) = o + t*d,  o = (0, 0, 1),  d = (1, 0, 0),  c = (0, 0, 0),  n = (0, 0, 1),  r = 5
> 1. the disk's plane through c:  p*n = D,  D = c*n = 0
> 2. insert the ray:  (o + t*d)*n = D   =>   t = n*(c - o) / (n*d)
>      numerator    n*(c - o) = -1
>      denominator  n*d       = 0
> 3. n*d = 0: the ray is parallel to the disk's plane   -> no intersection
> miss: the ray never meets the disk's plane
? 1

# o = c, d=(1,0,0): n.d = 0 and n.(c - o) = 0: the ray lies in the
# plane and crosses the disk edge-on; no hit, as for a triangle.
test disk-4.2 the ray in the disk's plane: no hit
$ raycalc --ascii disk o=0,0,0 d=1,0,0 c=0,0,0 n=0,0,1 r=5
~ 3. n*d = 0: the ray is parallel to the disk's plane (it lies in it, and meets the disk edge-on: no hit, as for a triangle)   -> no intersection
~ miss: the ray never meets the disk's plane
? 1

test disk-4.3 parallel, JSON case
$ raycalc --json disk o=0,0,1 d=1,0,0 c=0,0,0 n=0,0,1 r=5
~ "hit":false,"hits":[]
~ "steps":{"D":0,"numerator":-1,"denominator":0,"case":"parallel","exact":{"D":"0","numerator":"-1","denominator":"0","case":"parallel"}}
? 1

# --- 5. behind and the interval ----------------------------------------
# o=(0,0,5) d=(0,0,1) c=0 n=(0,0,1) r=1: n.(c - o) = -5, n.d = 1,
# t = -5 < 0; p = (0,0,0) = c, inside: the line meets the disk behind.
test disk-5.1 behind the origin
$ raycalc --ascii disk o=0,0,5 d=0,0,1 c=0,0,0 n=0,0,1 r=1
> ray-disk   r(t) = o + t*d,  o = (0, 0, 5),  d = (0, 0, 1),  c = (0, 0, 0),  n = (0, 0, 1),  r = 1
> 1. the disk's plane through c:  p*n = D,  D = c*n = 0
> 2. insert the ray:  (o + t*d)*n = D   =>   t = n*(c - o) / (n*d)
>      numerator    n*(c - o) = -5
>      denominator  n*d       = 1
> 3. t = -5 / 1 = -5
> 4. point  p = o + t*d = (0, 0, 0)
> 5. inside the rim?  |p - c|^2 <= r^2
>      p - c     = (0, 0, 0)
>      |p - c|^2 = 0
>      r^2       = 1
>      0 <= 1   -> inside the disk
> 6. unit normal  n^ = n/|n|
>      n^ = (0, 0, 1)   d*n^ > 0: back face (the side n^ points away from)
> 7. t < 0: the intersection lies behind the origin
> miss: no intersection in front of the origin
? 1

test disk-5.2 behind: JSON lists the line's hit, not in front
$ raycalc --json disk o=0,0,5 d=0,0,1 c=0,0,0 n=0,0,1 r=1
~ "hit":false,"hits":[{"t":-5,
~ "front":false}]
~ "case":"inside"
? 1

# o=(0,0,-5) d=(0,0,1) r=1: t = 5; tmin=6 cuts it off, tmax=5 keeps it
# (the end counts), tmax=4.5 cuts it off.
test disk-5.3 tmin past the hit
$ raycalc --ascii disk o=0,0,-5 d=0,0,1 c=0,0,0 n=0,0,1 r=1 tmin=6
~ 7. in the ray's interval [6, inf) (tmin <= t <= tmax):   t = 5 no
~ miss: no intersection in [6, inf)
? 1

test disk-5.4 tmax exactly at the hit: it counts
$ raycalc -q disk o=0,0,-5 d=0,0,1 c=0,0,0 n=0,0,1 r=1 tmax=5
> 5 0 0 0
? 0

test disk-5.5 tmax before the hit
$ raycalc -q disk o=0,0,-5 d=0,0,1 c=0,0,0 n=0,0,1 r=1 tmax=4.5
? 1

# --- 6. JSON and exact values --------------------------------------------
# o=(1/2,0,-5) d=(0,0,1) c=0 n=(0,0,1) r=1: D = 0, numerator 5,
# denominator 1, t = 5, p = (1/2,0,0), |p - c|^2 = 1/4 <= 1.
test disk-6.1 JSON steps and their exact values
$ raycalc --json disk o=1/2,0,-5 d=0,0,1 c=0,0,0 n=0,0,1 r=1
~ {"primitive":"disk","dimension":3,"method":"stable","hit":true,
~ "point":[0.5,0,0],"normal":[0,0,1],"front":true}]
~ "steps":{"D":0,"numerator":5,"denominator":1,"case":"inside","t":5,"point":[0.5,0,0],"distance2":0.25,"r2":1,"inside":true,
~ "exact":{"D":"0","numerator":"5","denominator":"1","case":"inside","t":"5","point":["1/2","0","0"],"distance2":"1/4","r2":"1","inside":true}
~ "exact_agrees":true
? 0

# o=(1/3,0,-1) d=(1,0,3) c=0 n=(1,1,1) r=1: D = 0; c - o = (-1/3,0,1),
# n.(c - o) = 2/3; n.d = 4; t = (2/3)/4 = 1/6; p = (1/3 + 1/6, 0,
# -1 + 1/2) = (1/2, 0, -1/2); |p|^2 = 1/2 <= 1: inside.
test disk-6.2 --exact: t = 1/6 and the point (1/2, 0, -1/2)
$ raycalc --exact --json disk o=1/3,0,-1 d=1,0,3 c=0,0,0 n=1,1,1 r=1
~ "t_exact":"1/6","point_exact":["1/2","0","-1/2"]
~ "numerator":"2/3","denominator":"4","case":"inside","t":"1/6","point":["1/2","0","-1/2"],"distance2":"1/2","r2":"1","inside":true
? 0

test disk-6.3 --exact text: the fractions beside their decimals
$ raycalc --exact --ascii disk o=1/3,0,-1 d=1,0,3 c=0,0,0 n=1,1,1 r=1
~      numerator    n*(c - o) = 2/3 ~ 0.6666666666666666
~      |p - c|^2 = 1/2 = 0.5
~ hit: t = 0.16666666666666666 at (0.5, 0, -0.5)
? 0

test disk-6.4 --exact --brief: the exact values rounded
$ raycalc --exact -q disk o=1/3,0,-1 d=1,0,3 c=0,0,0 n=1,1,1 r=1
> 0.16666666666666666 0.5 0 -0.5
? 0

# --- 7. the textbook method ---------------------------------------------
# As 1.1: the same numbers in plain double, under the method's name.
test disk-7.1 textbook: its own derivation line
$ raycalc --ascii --method=textbook disk o=1,1,5 d=0,0,-1 c=1,2,1 n=0,0,1 r=2
~ ray-disk   r(t) = o + t*d,  o = (1, 1, 5),  d = (0, 0, -1),  c = (1, 2, 1),  n = (0, 0, 1),  r = 2   (method: textbook)
~ 3. t = -4 / (-1) = 4
~      1 <= 4   -> inside the disk
~ hit: t = 4 at (1, 1, 1)
? 0

test disk-7.2 textbook JSON names its method
$ raycalc --json --method=textbook disk o=3,0,5 d=0,0,-1 c=0,0,0 n=0,0,1 r=2
~ "method":"textbook","hit":false,"hits":[]
~ "distance2":9,"r2":4,"inside":false
? 1

test disk-7.3 no other method
$ raycalc --method=mt disk o=1,1,5 d=0,0,-1 c=1,2,1 n=0,0,1 r=2
! raycalc: --method=mt: unknown method for disk (stable, textbook)
? 2

# --- 8. batch and scenes -------------------------------------------------
# d=(0,0,1) c=0 n=(0,0,1) r=2 fixed: o=(0,0,-5): t = 5 at (0,0,0);
# o=(3,0,-5): |p|^2 = 9 > 4, miss; o=(0,0,5): t = -5, behind, miss;
# o=(2,0,-1): t = 1, |p|^2 = 4 = r^2, rim: hit.
test disk-8.1 batch: one answer a line
$ printf 'o=0,0,-5\no=3,0,-5\no=0,0,5\no=2,0,-1\n' | raycalc --batch disk d=0,0,1 c=0,0,0 n=0,0,1 r=2
> 5 0 0 0
> miss
> miss
> 1 2 0 0
? 0

test disk-8.2 batch: a bad line is an error line
$ printf 'o=0,0,-5\nr=-1 o=0,0,-5\n' | raycalc --batch disk d=0,0,1 c=0,0,0 n=0,0,1 r=2
> 5 0 0 0
> error
! raycalc: line 2: r=-1: radius must be positive
? 2

# tests/scenes/disk.scene (line 1 a comment): the floor disk z = 0 (c=0, r=2) and a sphere
# c=(0,0,5) r=1.  o=(1,1,-5) d=(0,0,1): the floor at t = 5, (1,1,0)
# (|p|^2 = 2 <= 4); the sphere's box is entered at t = 9, beyond it.
# o=(0,0,10) d=(0,0,-1): the sphere first, t = 10 - 6 = 4 at (0,0,6).
# o=(3,0,-5): beyond the rim (9 > 4) and x = 3 misses the sphere.
test disk-8.3 scene: the disk as the nearest hit
$ raycalc -q scene tests/scenes/disk.scene o=1,1,-5 d=0,0,1
> 5 1 1 0 floor
? 0

test disk-8.4 scene batch: a disk among other primitives
$ printf 'o=1,1,-5 d=0,0,1\no=0,0,10 d=0,0,-1\no=3,0,-5 d=0,0,1\n' | raycalc scene tests/scenes/disk.scene --batch
> 5 1 1 0 floor
> 4 0 0 6 ball
> miss
? 0

test disk-8.5 scene text: the disk's derivation
$ raycalc --ascii scene tests/scenes/disk.scene o=1,1,-5 d=0,0,1
~ == line 2 (floor): the nearest hit
~      2 <= 4   -> inside the disk
~ nearest hit: line 2 (floor) disk at t = 5, point (1, 1, 0), normal (0, 0, 1)
? 0

# --- 9. bad input ---------------------------------------------------------
test disk-9.1 2D vectors: a disk is 3D only
$ raycalc disk o=0,0 d=1,0 c=0,0 n=0,1 r=1
! raycalc: o=0,0: disk needs 3D vectors
? 2

test disk-9.2 zero normal
$ raycalc disk o=0,0,0 d=1,0,0 c=0,0,0 n=0,0,0 r=1
! raycalc: n=0,0,0: normal must not be the zero vector
? 2

test disk-9.3 radius zero
$ raycalc disk o=0,0,0 d=1,0,0 c=0,0,0 n=0,0,1 r=0
! raycalc: r=0: radius must be positive
? 2

test disk-9.4 negative radius, JSON: stdout stays empty
$ raycalc --json disk o=0,0,0 d=1,0,0 c=0,0,0 n=0,0,1 r=-2
! raycalc: r=-2: radius must be positive
? 2

test disk-9.5 missing radius
$ raycalc disk o=0,0,0 d=1,0,0 c=0,0,0 n=0,0,1
! raycalc: disk: missing parameter r (radius)
? 2

test disk-9.6 unknown parameter: the list
$ raycalc disk o=0,0,0 d=1,0,0 c=0,0,0 n=0,0,1 r=1 h=2
! raycalc: h=2: unknown parameter for disk (o, d, c, n, r, tmin, tmax)
? 2

test disk-9.7 non-finite number
$ raycalc disk o=0,0,0 d=1,0,0 c=0,0,0 n=0,0,1 r=1e400
!~ raycalc: r=1e400:
? 2

# --- 10. the picture (--svg) ------------------------------------------------
# As 1.1: the hit t = 4 at (1,1,1), drawn edge-on and in the disk's plane.
test disk-10.1 svg: the hit carries its t and point, in both views
$ raycalc --svg=- disk o=1,1,5 d=0,0,-1 c=1,2,1 n=0,0,1 r=2 | grep -c 'class="hit" data-t="4" data-x="1" data-y="1" data-z="1"'
> 2
? 0

# As 2.1: p = (3,0,0) beyond the rim (9 > 4): no hit, p crossed out.
test disk-10.2 svg: a point beyond the rim is crossed out, no hit drawn
$ raycalc --svg=- disk o=3,0,5 d=0,0,-1 c=0,0,0 n=0,0,1 r=2
~ class="p-outside"
~ |p - c|^2 = 9, r^2 = 4
? 1

# As 4.1: parallel, no point on the plane to draw.
test disk-10.3 svg: parallel, the disk alone
$ raycalc --svg=- disk o=0,0,1 d=1,0,0 c=0,0,0 n=0,0,1 r=5 | grep -c -e 'class="hit"' -e 'p-outside'
> 0
? 1

test disk-10.4 svg: the same bytes twice, no NaN
$ a=$(raycalc --svg=- disk o=1,1,5 d=0,-0.2,-1 c=1,2,1 n=0,0.3,1 r=2); b=$(raycalc --svg=- disk o=1,1,5 d=0,-0.2,-1 c=1,2,1 n=0,0.3,1 r=2); [ "$a" = "$b" ] && printf '%s\n' "$a" | grep -c -i nan
> 0
? 1
