# methods.t: each --method prints its own derivation (issue 11, item 3),
# text and JSON steps, case by case: hit, miss, tangent, parallel,
# inside and behind, where the primitive has them.  Every expected value
# is derived by hand in the comment above its test; the inputs are small
# integers, so every step is exact in double and prints as derived.

# === geometric (sphere) =============================================
# L = c - o, d^ = d/|d|, t_ca = L.d^, d^2 = L.L - t_ca^2,
# t_hc = sqrt(r^2 - d^2), t = (t_ca -+ t_hc)/|d|.  Early exits: origin
# outside (L.L > r^2) with t_ca < 0 (and tmin >= 0): "behind"; d^2 > r^2:
# "none".

# o=(0,0,-5) d=(0,0,1), unit sphere: L = (0,0,5), |d| = 1, d^ = (0,0,1),
# L.L = 25 > 1 = r^2: outside; t_ca = 5; d^2 = 25 - 25 = 0 <= 1;
# t_hc = sqrt(1 - 0) = 1; t = 5 -+ 1 = 4, 6; p = (0,0,-1), (0,0,1).
test methods-1.1 geometric: hit, the whole derivation
$ raycalc --ascii --method=geometric sphere o=0,0,-5 d=0,0,1
> ray-sphere   r(t) = o + t*d,  o = (0, 0, -5),  d = (0, 0, 1),  c = (0, 0, 0),  r = 1   (method: geometric)
> 1. L = c - o                  = (0, 0, 5)
> 2. unit direction  d^ = d / |d|,  |d| = 1:   d^ = (0, 0, 1)
> 3. L*L = 25,  r^2 = 1   -> the origin is outside the sphere
> 4. t_ca = L*d^                = 5
> 5. d^2 = L*L - t_ca^2 = 25 - 25 = 0 <= r^2 = 1
> 6. t_hc = sqrt(r^2 - d^2) = sqrt(1 - 0) = 1 > 0   -> two intersection points
> 7. t1,2 = (t_ca -+ t_hc) / |d|      t1 = 4   t2 = 6
> 8. points r(t)     p1 = (0, 0, -1)   p2 = (0, 0, 1)
> 9. unit normal  n^ = (p - c)/r  (outward)
>      n^1 = (0, 0, -1)   d*n^ < 0: front face, the ray enters
>      n^2 = (0, 0, 1)   d*n^ > 0: back face, the ray leaves
> hit: t = 4 at (0, 0, -1)
? 0

# The same in JSON, under the method's names.
test methods-1.2 geometric: hit, JSON steps
$ raycalc --json --method=geometric sphere o=0,0,-5 d=0,0,1
~ "method":"geometric"
~ "steps":{"L":[0,0,5],"d_length":1,"d_unit":[0,0,1],"LL":25,"r2":1,"outside":true,"t_ca":5,"d2":0,"t_hc":1,"t":[4,6],"case":"two",
~ "exact_agrees":true
? 0

# A non-unit direction d=(0,0,2): |d| = 2, d^ = (0,0,1); t_ca = 5 and
# t_hc = 1 are distances; t = (5 -+ 1)/2 = 2, 3, in units of d as with
# every method: p = (0,0,-5) + 2*(0,0,2) = (0,0,-1).
test methods-1.3 geometric: a non-unit direction keeps t in units of d
$ raycalc --json --method=geometric sphere o=0,0,-5 d=0,0,2
~ "hits":[{"t":2,
~ "L":[0,0,5],"d_length":2,"d_unit":[0,0,1],"LL":25,"r2":1,"outside":true,"t_ca":5,"d2":0,"t_hc":1,"t":[2,3],"case":"two"
~ "exact_agrees":true
? 0

test methods-1.4 geometric: a non-unit direction, the text divides by |d|
$ raycalc --ascii --method=geometric sphere o=0,0,-5 d=0,0,2
~ 2. unit direction  d^ = d / |d|,  |d| = 2:   d^ = (0, 0, 1)
~ 7. t1,2 = (t_ca -+ t_hc) / |d|      t1 = 2   t2 = 3
~ hit: t = 2 at (0, 0, -1)
? 0

# Tangent: o=(0,1,-5): L = (0,-1,5), L.L = 26, t_ca = 5, d^2 = 26 - 25 =
# 1 = r^2, t_hc = 0: one point, t = 5, p = (0,1,0).
test methods-1.5 geometric: tangent
$ raycalc --ascii --method=geometric sphere o=0,1,-5 d=0,0,1
~ 5. d^2 = L*L - t_ca^2 = 26 - 25 = 1 <= r^2 = 1
~ 6. t_hc = sqrt(r^2 - d^2) = sqrt(1 - 1) = 0   -> one intersection point (tangent)
~ 7. t = t_ca / |d| = 5
~ hit: t = 5 at (0, 1, 0)
? 0

test methods-1.6 geometric: tangent, JSON
$ raycalc --json --method=geometric sphere o=0,1,-5 d=0,0,1
~ "t_ca":5,"d2":1,"t_hc":0,"t":[5],"case":"one"
? 0

# Miss (the second exit): o=(0,2,-5): L = (0,-2,5), L.L = 29, t_ca = 5,
# d^2 = 29 - 25 = 4 > 1: no t_hc, no roots.
test methods-1.7 geometric: miss, d^2 > r^2
$ raycalc --ascii --method=geometric sphere o=0,2,-5 d=0,0,1
~ 5. d^2 = L*L - t_ca^2 = 29 - 25 = 4 > r^2 = 1   -> the line passes the sphere: no intersection
~ miss: the ray does not meet the sphere
? 1

test methods-1.8 geometric: miss, JSON
$ raycalc --json --method=geometric sphere o=0,2,-5 d=0,0,1
~ "hit":false,"hits":[]
~ "t_ca":5,"d2":4,"case":"none"
~ "exact_agrees":true
? 1

# Behind (the first exit): o=(0,0,5) d=(0,0,1): L = (0,0,-5), L.L = 25 >
# 1 (outside), t_ca = -5 < 0: the method stops; no d^2, no roots.  (The
# line's roots, -6 and -4, are both behind: the exact check agrees.)
test methods-1.9 geometric: behind, the early exit
$ raycalc --ascii --method=geometric sphere o=0,0,5 d=0,0,1
> ray-sphere   r(t) = o + t*d,  o = (0, 0, 5),  d = (0, 0, 1),  c = (0, 0, 0),  r = 1   (method: geometric)
> 1. L = c - o                  = (0, 0, -5)
> 2. unit direction  d^ = d / |d|,  |d| = 1:   d^ = (0, 0, 1)
> 3. L*L = 25,  r^2 = 1   -> the origin is outside the sphere
> 4. t_ca = L*d^                = -5
>      t_ca < 0 and the origin is outside: the centre lies behind the origin   -> no intersection in front
> miss: the sphere lies behind the origin
? 1

test methods-1.10 geometric: behind, JSON
$ raycalc --json --method=geometric sphere o=0,0,5 d=0,0,1
~ "hit":false,"hits":[]
~ "L":[0,0,-5],"d_length":1,"d_unit":[0,0,1],"LL":25,"r2":1,"outside":true,"t_ca":-5,"case":"behind"
~ "exact_agrees":true
? 1

# The first exit needs tmin >= 0: with tmin=-10 the roots behind count.
# t_ca = -5, d^2 = 25 - 25 = 0, t_hc = 1, t = -6, -4, both in [-10, inf):
# the hit is t = -6 at (0,0,-1).
test methods-1.11 geometric: t_ca < 0 but tmin < 0: no early exit
$ raycalc --ascii --method=geometric sphere o=0,0,5 d=0,0,1 tmin=-10
~      (t_ca < 0 with the origin outside, but the interval starts behind the origin, tmin < 0: no early exit)
~ 7. t1,2 = (t_ca -+ t_hc) / |d|      t1 = -6   t2 = -4
~ hit: t = -6 at (0, 0, -1)
? 0

# Inside with t_ca < 0 (where "t_ca < 0: miss" alone would be wrong):
# o=(0,0,0.5): L = (0,0,-0.5), L.L = 0.25 < 1, inside; t_ca = -0.5;
# d^2 = 0.25 - 0.25 = 0; t_hc = 1; t = -0.5 -+ 1 = -1.5, 0.5; the exit
# point t = 0.5 at (0,0,1).
test methods-1.12 geometric: inside, the centre behind: no early exit
$ raycalc --ascii --method=geometric sphere o=0,0,0.5 d=0,0,1
~ 3. L*L = 0.25,  r^2 = 1   -> the origin is inside the sphere
~ 4. t_ca = L*d^                = -0.5
~ 7. t1,2 = (t_ca -+ t_hc) / |d|      t1 = -1.5   t2 = 0.5
~ t1 < 0 <= t2: the origin is inside the sphere; the exit point t2 is the hit
~ hit: t = 0.5 at (0, 0, 1)
? 0

# Offset centre c=(1,2,3) r=2, o=(1,2,-10): L = (0,0,13), L.L = 169 > 4,
# t_ca = 13, d^2 = 0, t_hc = 2, t = 11, 15; p = (1,2,1).
test methods-1.13 geometric: offset centre, brief
$ raycalc -q --method=geometric sphere o=1,2,-10 d=0,0,1 c=1,2,3 r=2
> 11 1 2 1
? 0

# A circle (2D): o=(0,-5) d=(0,1): L = (0,5), t_ca = 5, d^2 = 0, t = 4, 6.
test methods-1.14 geometric: a circle
$ raycalc --json --method=geometric sphere o=0,-5 d=0,1
~ "L":[0,5],"d_length":1,"d_unit":[0,1],"LL":25,"r2":1,"outside":true,"t_ca":5,"d2":0,"t_hc":1,"t":[4,6],"case":"two"
? 0

test methods-1.14.1 geometric: a circle, the text names it
$ raycalc --ascii --method=geometric sphere o=0,-5 d=0,1
~ 3. L*L = 25,  r^2 = 1   -> the origin is outside the circle
~ hit: t = 4 at (0, -1)
? 0

# The origin on the sphere: o=(0,0,-1): L = (0,0,1), L.L = 1 = r^2 (not
# outside: no early exit whatever t_ca), t_ca = 1, d^2 = 1 - 1 = 0,
# t_hc = 1, t = 0, 2: the hit at t = 0, the origin itself.
test methods-1.14.2 geometric: the origin on the sphere
$ raycalc --ascii --method=geometric sphere o=0,0,-1 d=0,0,1
~ 3. L*L = 1,  r^2 = 1   -> the origin is on the sphere
~ 7. t1,2 = (t_ca -+ t_hc) / |d|      t1 = 0   t2 = 2
~ hit: t = 0 at (0, 0, -1)
? 0

# geometric is a sphere method only: the usual error, exit 2.
test methods-1.15 geometric for a triangle: not its method
$ raycalc --method=geometric triangle o=1,1,5 d=0,0,-1 A=0,0,0 B=4,0,0 C=0,4,0
! raycalc: --method=geometric: unknown method for triangle (stable, textbook, mt)
? 2

test methods-1.16 geometric for a box, --json: stdout stays empty
$ raycalc --json --method=geometric box o=-2,1,1 d=1,0,0 min=0,0,0 max=2,2,2
! raycalc: --method=geometric: unknown method for box (stable, textbook, inverse)
? 2

# === haines (sphere) ================================================
# f = o - c, a = d.d, b' = -f.d, c' = |f|^2 - r^2; l = f - ((f.d)/a) d,
# disc = 4 a (r^2 - |l|^2); q = -(b + sign(b) sqrt(disc))/2 with b = -2 b',
# roots q/a and c'/q.

# o=(0,0,-5) d=(0,0,1): f = (0,0,-5), a = 1, b' = 5 (b = -10), c' = 24;
# (f.d)/a = -5, l = (0,0,-5) + 5 (0,0,1) = (0,0,0), |l|^2 = 0,
# disc = 4*1*(1 - 0) = 4; q = -(-10 - 2)/2 = 6, q/a = 6, c'/q = 4.
test methods-2.1 haines: hit, the whole derivation
$ raycalc --ascii --method=haines sphere o=0,0,-5 d=0,0,1
> ray-sphere   r(t) = o + t*d,  o = (0, 0, -5),  d = (0, 0, 1),  c = (0, 0, 0),  r = 1   (method: haines)
> 1. Haines et al. (Ray Tracing Gems, ch. 7):  a*t^2 - 2*b'*t + c' = 0  with f = o - c
>      f = o - c                = (0, 0, -5)
>      a = d*d                  = 1
>      b' = -f*d                = 5   (the notes' b = -2*b' = -10)
>      c' = |f|^2 - r^2         = 24
> 2. discriminant from the centre's distance to the line (no b^2 - 4*a*c'):
>      (f*d)/a = -b'/a          = -5
>      l = f - ((f*d)/a)*d      = (0, 0, 0)
>      |l|^2                    = 0
>      disc = 4*a*(r^2 - |l|^2) = 4*1*(1 - 0) = 4 > 0   -> two intersection points
> 3. stable roots  q = -(b + sign(b)*sqrt(disc))/2 = 6,   t = q/a = 6 and c'/q = 4, in order:   t1 = 4   t2 = 6
> 4. points r(t)     p1 = (0, 0, -1)   p2 = (0, 0, 1)
> 5. unit normal  n^ = (p - c)/r  (outward)
>      n^1 = (0, 0, -1)   d*n^ < 0: front face, the ray enters
>      n^2 = (0, 0, 1)   d*n^ > 0: back face, the ray leaves
> hit: t = 4 at (0, 0, -1)
? 0

test methods-2.2 haines: hit, JSON
$ raycalc --json --method=haines sphere o=0,0,-5 d=0,0,1
~ "a":1,"b":-10,"c":24,"discriminant":4,"discriminant_err":0,"case":"two","f":[0,0,-5],"b_prime":5,"fd_over_a":-5,"l":[0,0,0],"l2":0,"q":6,"q_over_a":6,"c_over_q":4,
~ "exact_agrees":true
? 0

# d=(0,0,2): a = 4, b = 2*(2*-5) = -20, b' = 10, c' = 24; (f.d)/a =
# -10/4 = -2.5, l = (0,0,-5) + 2.5 (0,0,2) = (0,0,0), disc = 4*4*1 = 16;
# q = -(-20 - 4)/2 = 12, q/a = 3, c'/q = 2.
test methods-2.3 haines: a non-unit direction
$ raycalc --json --method=haines sphere o=0,0,-5 d=0,0,2
~ "a":4,"b":-20,"c":24,"discriminant":16,
~ "b_prime":10,"fd_over_a":-2.5,"l":[0,0,0],"l2":0,"q":12,"q_over_a":3,"c_over_q":2
? 0

# Tangent o=(0,1,-5): f = (0,1,-5), c' = 25, (f.d)/a = -5, l = (0,1,0),
# |l|^2 = 1, disc = 4*1*(1 - 1) = 0: t = -b/2a = 10/2 = 5.
test methods-2.4 haines: tangent
$ raycalc --ascii --method=haines sphere o=0,1,-5 d=0,0,1
~      l = f - ((f*d)/a)*d      = (0, 1, 0)
~      disc = 4*a*(r^2 - |l|^2) = 4*1*(1 - 1) = 0   -> one intersection point (tangent)
~ 3. t = -b / (2*a)      t = 5
~ hit: t = 5 at (0, 1, 0)
? 0

# Miss o=(0,2,-5): l = (0,2,0), |l|^2 = 4, disc = 4*1*(1 - 4) = -12.
test methods-2.5 haines: miss
$ raycalc --ascii --method=haines sphere o=0,2,-5 d=0,0,1
~      |l|^2                    = 4
~      disc = 4*a*(r^2 - |l|^2) = 4*1*(1 - 4) = -12 < 0   -> no intersection
~ miss: the ray does not meet the sphere
? 1

# Inside o=(0,0,0): f = 0, b = 0, c' = -1, l = 0, disc = 4; b >= 0:
# q = -(0 + 2)/2 = -1, q/a = -1, c'/q = 1: t = -1, 1, the hit at 1.
test methods-2.6 haines: inside
$ raycalc --json --method=haines sphere o=0,0,0 d=0,0,1
~ "hit":true
~ "l":[0,0,0],"l2":0,"q":-1,"q_over_a":-1,"c_over_q":1
? 0

# Behind o=(0,0,5): f = (0,0,5), b = 10, c' = 24, (f.d)/a = 5, l = 0,
# disc = 4; q = -(10 + 2)/2 = -6, q/a = -6, c'/q = -4: both behind.
test methods-2.7 haines: behind
$ raycalc --ascii --method=haines sphere o=0,0,5 d=0,0,1
~ 3. stable roots  q = -(b + sign(b)*sqrt(disc))/2 = -6,   t = q/a = -6 and c'/q = -4, in order:   t1 = -6   t2 = -4
~ 6. t1, t2 < 0: both intersections lie behind the origin
? 1

# === qroots (sphere, cylinder) ======================================
# The textbook coefficients, then q = -(b + sign(b) sqrt(disc))/2,
# roots q/a and c'/q (ascending); a tangent's root is -b/2a.

# o=(0,0,-5) d=(0,0,1): a = 1, b = -10, c' = 24, disc = 100 - 96 = 4;
# q = -(-10 - 2)/2 = 6, q/a = 6, c'/q = 4.
test methods-3.1 qroots: hit, the whole derivation
$ raycalc --ascii --method=qroots sphere o=0,0,-5 d=0,0,1
> ray-sphere   r(t) = o + t*d,  o = (0, 0, -5),  d = (0, 0, 1),  c = (0, 0, 0),  r = 1   (method: qroots)
> 1. insert the ray into |p - c|^2 = r^2:  a*t^2 + b*t + c' = 0
>      a = d*d              = 1
>      b = 2*d*(o - c)      = -10
>      c' = |o - c|^2 - r^2 = 24
> 2. discriminant  disc = b^2 - 4*a*c' = 100 - 96 = 4 > 0   -> two intersection points
> 3. stable roots  q = -(b + sign(b)*sqrt(disc))/2 = 6,   t = q/a = 6 and c'/q = 4, in order:   t1 = 4   t2 = 6
> 4. points r(t)     p1 = (0, 0, -1)   p2 = (0, 0, 1)
> 5. unit normal  n^ = (p - c)/r  (outward)
>      n^1 = (0, 0, -1)   d*n^ < 0: front face, the ray enters
>      n^2 = (0, 0, 1)   d*n^ > 0: back face, the ray leaves
> hit: t = 4 at (0, 0, -1)
? 0

test methods-3.2 qroots: hit, JSON
$ raycalc --json --method=qroots sphere o=0,0,-5 d=0,0,1
~ "a":1,"b":-10,"c":24,"discriminant":4,"discriminant_err":0,"case":"two","q":6,"q_over_a":6,"c_over_q":4,
? 0

# Tangent o=(0,1,-5): c' = 25, disc = 100 - 100 = 0: t = 10/2 = 5.
test methods-3.3 qroots: tangent
$ raycalc --ascii --method=qroots sphere o=0,1,-5 d=0,0,1
~ 2. discriminant  disc = b^2 - 4*a*c' = 100 - 100 = 0   -> one intersection point (tangent)
~ 3. t = -b / (2*a)      t = 5
? 0

# Miss o=(0,2,-5): c' = 28, disc = 100 - 112 = -12.
test methods-3.4 qroots: miss
$ raycalc --ascii --method=qroots sphere o=0,2,-5 d=0,0,1
~ 2. discriminant  disc = b^2 - 4*a*c' = 100 - 112 = -12 < 0   -> no intersection
? 1

# Inside o=0: a = 1, b = 0, c' = -1, disc = 4; q = -(0 + 2)/2 = -1,
# q/a = -1, c'/q = 1: t = -1, 1, the exit point at 1.
test methods-3.5 qroots: inside
$ raycalc --ascii --method=qroots sphere o=0,0,0 d=0,0,1
~ 3. stable roots  q = -(b + sign(b)*sqrt(disc))/2 = -1,   t = q/a = -1 and c'/q = 1, in order:   t1 = -1   t2 = 1
~ hit: t = 1 at (0, 0, 1)
? 0

# Behind o=(0,0,5): b = 10, c' = 24, disc = 4; q = -(10 + 2)/2 = -6,
# q/a = -6, c'/q = -4.
test methods-3.6 qroots: behind
$ raycalc --json --method=qroots sphere o=0,0,5 d=0,0,1
~ "hit":false
~ "case":"two","q":-6,"q_over_a":-6,"c_over_q":-4
? 1

# Cylinder (radius 1 about z): o=(0,-3,7) d=(0,2,0): (o - c)_perp =
# (0,-3,0), d_perp = (0,2,0); a = 4, b = 2*(2*-3) = -12, c' = 9 - 1 = 8,
# disc = 144 - 128 = 16; q = -(-12 - 4)/2 = 8, q/a = 2, c'/q = 1.
test methods-3.7 qroots cylinder: hit
$ raycalc --ascii --method=qroots cylinder o=0,-3,7 d=0,2,0
~ 2. discriminant  disc = b^2 - 4*a*c' = 144 - 128 = 16 > 0   -> two intersection points
~ 3. stable roots  q = -(b + sign(b)*sqrt(disc))/2 = 8,   t = q/a = 2 and c'/q = 1, in order:   t1 = 1   t2 = 2
~ hit: t = 1 at (0, -1, 7)
? 0

test methods-3.8 qroots cylinder: hit, JSON
$ raycalc --json --method=qroots cylinder o=0,-3,7 d=0,2,0
~ "steps":{"case":"two","a":4,"b":-12,"c":8,"discriminant":16,"discriminant_err":0,"q":8,"q_over_a":2,"c_over_q":1,"axis_unit":[0,0,1]
? 0

# Tangent o=(1,-3,0) d=(0,1,0): a = 1, b = -6, c' = 1 + 9 - 1 = 9,
# disc = 36 - 36 = 0: t = 6/2 = 3 at (1,0,0).
test methods-3.9 qroots cylinder: tangent
$ raycalc --ascii --method=qroots cylinder o=1,-3,0 d=0,1,0
~ 3. t = -b / (2*a)      t = 3
~ hit: t = 3 at (1, 0, 0)
? 0

# Miss o=(2,-3,0) d=(0,1,0): c' = 4 + 9 - 1 = 12, disc = 36 - 48 = -12.
test methods-3.10 qroots cylinder: miss
$ raycalc --ascii --method=qroots cylinder o=2,-3,0 d=0,1,0
~ disc = b^2 - 4*a*c' = 36 - 48 = -12 < 0   -> no intersection
? 1

# Parallel o=(0.5,0,0) d=(0,0,1): d_perp = 0, a = 0: no quadratic, no q;
# the ray runs inside (c' = 0.25 - 1 < 0) and never crosses the side.
test methods-3.11 qroots cylinder: parallel
$ raycalc --ascii --method=qroots cylinder o=0.5,0,0 d=0,0,1
~ a = 0: the ray is parallel to the axis (so b = 0 too) and the quadratic is just c' = 0, false for every t (c' < 0): the ray runs inside the cylinder and never meets it
? 1

# Inside o=0 d=(1,0,0): a = 1, b = 0, c' = -1, disc = 4; q = -1,
# q/a = -1, c'/q = 1: t = -1, 1; the hit at 1, (1,0,0).
test methods-3.12 qroots cylinder: inside
$ raycalc --ascii --method=qroots cylinder o=0,0,0 d=1,0,0
~ = -1,   t = q/a = -1 and c'/q = 1, in order:   t1 = -1   t2 = 1
~ hit: t = 1 at (1, 0, 0)
? 0

# === mt (triangle) ==================================================
# A = 0, B = (4,0,0), C = (0,4,0): E1 = (4,0,0), E2 = (0,4,0).
# P = d x E2, det = E1.P, inv_det = 1/det, T = o - A, u = (T.P) inv_det,
# Q = T x E1, v = (d.Q) inv_det, t = (E2.Q) inv_det.

# o=(1,1,5) d=(0,0,-1): P = (0*0 - (-1)*4, (-1)*0 - 0*0, 0*4 - 0*0) =
# (4,0,0); det = 16; inv_det = 1/16 = 0.0625; T = (1,1,5); u = 4/16 =
# 0.25; Q = (1*0 - 5*0, 5*4 - 1*0, 1*0 - 1*4) = (0,20,-4); v = (-1)(-4)/16
# = 0.25; u + v = 0.5; t = 4*20/16 = 5; lambda1 = 1 - 0.5 = 0.5;
# p = (1,1,0).
test methods-4.1 mt: hit, the whole derivation
$ raycalc --ascii --method=mt triangle o=1,1,5 d=0,0,-1 A=0,0,0 B=4,0,0 C=0,4,0
> ray-triangle   r(t) = o + t*d,  o = (1, 1, 5),  d = (0, 0, -1),  A = (0, 0, 0),  B = (4, 0, 0),  C = (0, 4, 0)   (method: mt)
> 1. edges  E1 = B - A = (4, 0, 0),   E2 = C - A = (0, 4, 0)
> 2. P = d x E2 = (4, 0, 0),   det = E1*P = 16
> 3. inv_det = 1/det = 0.0625,   T = o - A = (1, 1, 5)
> 4. u = (T*P)*inv_det = 0.25   0 <= u <= 1 ok
> 5. Q = T x E1 = (0, 20, -4),   v = (d*Q)*inv_det = 0.25   v >= 0 and u + v = 0.5 <= 1 ok   -> inside
> 6. t = (E2*Q)*inv_det = 5
>      u and v are l2 and l3 (the barycentric coordinates of B and C);  l1 = 1 - u - v = 0.5
> 7. point r(t)     p = (1, 1, 0)
> 8. unit normal  n^ = N/|N|,  N = E1 x E2 = AB x AC
>      n^ = (0, 0, 1)   d*n^ < 0: front face (the side n^ points to)
> hit: t = 5 at (1, 1, 0)
? 0

test methods-4.2 mt: hit, JSON
$ raycalc --json --method=mt triangle o=1,1,5 d=0,0,-1 A=0,0,0 B=4,0,0 C=0,4,0
~ "steps":{"e1":[4,0,0],"e2":[0,4,0],"P":[4,0,0],"det":16,"case":"inside","inv_det":0.0625,"T":[1,1,5],"u":0.25,"Q":[0,20,-4],"v":0.25,"t":5,"inside":true,"barycentric":[0.5,0.25,0.25],
~ "exact_agrees":true
? 0

# u < 0: o=(-1,1,5): T = (-1,1,5), u = -4/16 = -0.25: the first exit.
test methods-4.3 mt: miss, u < 0
$ raycalc --ascii --method=mt triangle o=-1,1,5 d=0,0,-1 A=0,0,0 B=4,0,0 C=0,4,0
~ 4. u = (T*P)*inv_det = -0.25   u < 0   -> outside the triangle
~ miss: the ray meets the plane outside the triangle
? 1

# u > 1: o=(5,1,5): u = 20/16 = 1.25.
test methods-4.4 mt: miss, u > 1
$ raycalc --ascii --method=mt triangle o=5,1,5 d=0,0,-1 A=0,0,0 B=4,0,0 C=0,4,0
~ 4. u = (T*P)*inv_det = 1.25   u > 1   -> outside the triangle
? 1

# v < 0: o=(1,-1,5): u = 0.25; Q = ((-1)*0 - 5*0, 5*4 - 1*0,
# 1*0 - (-1)*4) = (0,20,4); v = (-1)*4/16 = -0.25.
test methods-4.5 mt: miss, v < 0
$ raycalc --ascii --method=mt triangle o=1,-1,5 d=0,0,-1 A=0,0,0 B=4,0,0 C=0,4,0
~ 5. Q = T x E1 = (0, 20, 4),   v = (d*Q)*inv_det = -0.25   v < 0   -> outside the triangle
? 1

# u + v > 1: o=(3,3,5): u = 12/16 = 0.75; Q = (0, 20, -12), v = 12/16 =
# 0.75; u + v = 1.5.
test methods-4.6 mt: miss, u + v > 1
$ raycalc --json --method=mt triangle o=3,3,5 d=0,0,-1 A=0,0,0 B=4,0,0 C=0,4,0
~ "u":0.75,"Q":[0,20,-12],"v":0.75,"t":5,"inside":false
~ "case":"outside"
? 1

# Parallel: d=(1,0,0): P = (0*0 - 0*4, 0*0 - 1*0, 1*4 - 0*0) = (0,0,4),
# det = E1.P = 0: the method stops there.
test methods-4.7 mt: parallel
$ raycalc --ascii --method=mt triangle o=1,1,5 d=1,0,0 A=0,0,0 B=4,0,0 C=0,4,0
> ray-triangle   r(t) = o + t*d,  o = (1, 1, 5),  d = (1, 0, 0),  A = (0, 0, 0),  B = (4, 0, 0),  C = (0, 4, 0)   (method: mt)
> 1. edges  E1 = B - A = (4, 0, 0),   E2 = C - A = (0, 4, 0)
> 2. P = d x E2 = (0, 0, 4),   det = E1*P = 0   -> det = 0: the ray is parallel to the triangle's plane   -> no intersection
> miss: the ray never meets the triangle's plane
? 1

test methods-4.8 mt: parallel, JSON
$ raycalc --json --method=mt triangle o=1,1,5 d=1,0,0 A=0,0,0 B=4,0,0 C=0,4,0
~ "steps":{"e1":[4,0,0],"e2":[0,4,0],"P":[0,0,4],"det":0,"case":"parallel",
? 1

# MT's own det decides "parallel", not the notes' d.N: in double the two
# can disagree, and the case must be the method's.  Both exercises are
# parallel in decimal (d lies in the plane); the values below were
# computed with Python's doubles in the kernel's order of operations
# (cross: a1*b2 - a2*b1, ...; dot: a0*b0 + a1*b1 + a2*b2), no FMA.
# det = 0 while d.N != 0: B=(0.8,-0.3,0), C=(-0.3,0,0.9), d=(0.4,-0.1,-0.4):
# P = d x E2 = (-0.09000000000000001, -0.24000000000000005, -0.03),
# det = 0.8*P0 + (-0.3)*P1 + 0*P2 = 0 exactly in double, while
# N = (-0.27, -0.7200000000000001, -0.09) and d.N = -2^-57.  (This was
# "outside" in JSON while the text said parallel.)
test methods-4.12 mt: det = 0 with d.N != 0 is parallel, the method's case
$ raycalc --json --method=mt triangle o=0.1,0.1,1 d=0.4,-0.1,-0.4 A=0,0,0 B=0.8,-0.3,0 C=-0.3,0,0.9
~ "P":[-0.09000000000000001,-0.24000000000000005,-0.03],"det":0,"case":"parallel"
? 1

# det != 0 while d.N = 0: B=(0.6,0.9,-0.3), C=(0,-0.3,0.2), d=(0,-0.9,0.6),
# o=(0.1,0.2,0.3): N = (0.09000000000000002, -0.12, -0.18), d.N = 0 in
# double; P = (-2.7755575615628914e-17, 0, 0), det = 0.6*P0 =
# -1.6653345369377347e-17, inv_det = -60047995031606616; T = o,
# u = 0.1*P0*inv_det = 0.16666666666666669 in [0, 1]; Q = T x E1 =
# (-0.33, 0.21, -0.029999999999999985), v = (d.Q)*inv_det =
# 12429934971542568 > 1 - u: outside.  (This stopped at "d.N = 0" under
# a det that is not 0.)
test methods-4.13 mt: det != 0 with d.N = 0 goes on to u and v
$ raycalc --ascii --method=mt triangle o=0.1,0.2,0.3 d=0,-0.9,0.6 A=0,0,0 B=0.6,0.9,-0.3 C=0,-0.3,0.2
~ 2. P = d x E2 = (-2.7755575615628914e-17, 0, 0),   det = E1*P = -1.6653345369377347e-17
~ 3. inv_det = 1/det = -60047995031606616,   T = o - A = (0.1, 0.2, 0.3)
~ 4. u = (T*P)*inv_det = 0.16666666666666669   0 <= u <= 1 ok
~ 5. Q = T x E1 = (-0.33, 0.21, -0.029999999999999985),   v = (d*Q)*inv_det = 12429934971542568   u + v = 12429934971542568 > 1   -> outside the triangle
~ miss: the ray meets the plane outside the triangle
? 1

# Behind: o=(1,1,-5): T = (1,1,-5), u = 0.25; Q = (1*0 - (-5)*0,
# (-5)*4 - 1*0, 1*0 - 1*4) = (0,-20,-4), v = (-1)(-4)/16 = 0.25;
# t = 4*(-20)/16 = -5 < 0.
test methods-4.9 mt: behind
$ raycalc --ascii --method=mt triangle o=1,1,-5 d=0,0,-1 A=0,0,0 B=4,0,0 C=0,4,0
~ 6. t = (E2*Q)*inv_det = -5
~ 9. t < 0: the intersection lies behind the origin
~ miss: no intersection in front of the origin
? 1

# On the edge BC: o=(2,2,5): u = 8/16 = 0.5, Q = (0,20,-8), v = 0.5,
# u + v = 1 <= 1: inside (edges count); lambda1 = 0; t = 5.
test methods-4.10 mt: on an edge, inside
$ raycalc --ascii --method=mt triangle o=2,2,5 d=0,0,-1 A=0,0,0 B=4,0,0 C=0,4,0
~ v >= 0 and u + v = 1 <= 1 ok   -> inside
~ l1 = 1 - u - v = 0
~ hit: t = 5 at (2, 2, 0)
? 0

# At the vertex A with d=(0,0,-2): P = (0*0 - (-2)*4, 0, 0) = (8,0,0),
# det = 32, inv_det = 0.03125, T = (0,0,5), u = 0, Q = (0,20,0), v = 0,
# t = 80/32 = 2.5 (in units of d), p = (0,0,0).
test methods-4.11 mt: at a vertex, non-unit direction
$ raycalc --json --method=mt triangle o=0,0,5 d=0,0,-2 A=0,0,0 B=4,0,0 C=0,4,0
~ "P":[8,0,0],"det":32,"case":"inside","inv_det":0.03125,"T":[0,0,5],"u":0,"Q":[0,20,0],"v":0,"t":2.5,"inside":true,"barycentric":[1,0,0]
? 0

# === inverse (box) ==================================================
# inv = 1/d_i (an infinity for d_i = 0), t_at_min = (min - o) inv,
# t_at_max = (max - o) inv, swapped when inv < 0.  Box [0,2]^3.

# o=(3,0.5,1.5) d=(-4,0,0): x: inv = -0.25, (0-3)(-0.25) = 0.75,
# (2-3)(-0.25) = 0.25, swapped; y, z: inv = inf, (0-0.5) inf = -inf,
# (2-0.5) inf = inf, etc.: t_min = 0.25, t_max = 0.75: hit at (2,0.5,1.5).
test methods-5.1 inverse: hit, the text multiplies by 1/d
$ raycalc --ascii --method=inverse box o=3,0.5,1.5 d=-4,0,0 min=0,0,0 max=2,2,2
~ 1. slabs: t_at_min = (min - o)*(1/d), t_at_max = (max - o)*(1/d); t_near = the smaller, t_far = the larger
~      x:  t_at_min = (0 - 3)*(1/(-4)) = 3/4 = 0.75   t_at_max = (2 - 3)*(1/(-4)) = 1/4 = 0.25   t_near = 1/4 = 0.25  t_far = 3/4 = 0.75  (1/d_x < 0: swapped)
~      y:  t_at_min = (0 - 0.5)*(1/0) = -inf   t_at_max = (2 - 0.5)*(1/0) = inf   t_near = -inf  t_far = inf
~ hit: t = 0.25 at (2, 0.5, 1.5)
? 0

test methods-5.2 inverse: hit, JSON inv
$ raycalc --json --method=inverse box o=3,0.5,1.5 d=-4,0,0 min=0,0,0 max=2,2,2
~ "inv":[-0.25,"inf","inf"],"tmin":0.25,"tmax":0.75,"case":"hit"
? 0

# Miss o=(3,5,1) d=(-1,0,0): x: inv = -1, t_at_min = 3, t_at_max = 1:
# [1, 3]; y: (0-5) inf = -inf, (2-5) inf = -inf: [-inf, -inf]; z: [-inf,
# inf].  t_min = 1, t_max = -inf < t_min: miss.
test methods-5.3 inverse: miss
$ raycalc --json --method=inverse box o=3,5,1 d=-1,0,0 min=0,0,0 max=2,2,2
~ "inv":[-1,"inf","inf"],"tmin":1,"tmax":"-inf","case":"miss"
? 1

# Behind o=(5,1,1) d=(1,0,0): x: inv = 1, t_at_min = -5, t_at_max = -3;
# y, z: [-inf, inf]: t_min = -5, t_max = -3 < 0.
test methods-5.4 inverse: behind
$ raycalc --json --method=inverse box o=5,1,1 d=1,0,0 min=0,0,0 max=2,2,2
~ "inv":[1,"inf","inf"],"tmin":-5,"tmax":-3,"case":"behind"
? 1

# Inside o=(1,1,1) d=(1,0,0): x: t_at_min = -1, t_at_max = 1: t_min = -1,
# t_max = 1: the exit point t = 1 at (2,1,1).
test methods-5.5 inverse: inside
$ raycalc --json --method=inverse box o=1,1,1 d=1,0,0 min=0,0,0 max=2,2,2
~ "inv":[1,"inf","inf"],"tmin":-1,"tmax":1,"case":"hit"
? 0

# Parallel to a slab (the "parallel" case of the slab test): d_y = 0
# with the origin outside the y slab is box-5.x's miss; here o=(-1,1,5)
# d=(1,0,0): z: (0-5) inf = -inf, (2-5) inf = -inf: empty; a miss.
test methods-5.6 inverse: parallel to a slab, outside it
$ raycalc -q --method=inverse box o=-1,1,5 d=1,0,0 min=0,0,0 max=2,2,2
? 1

# === textbook =======================================================
# The notes' formulas, corrected (raycalc(1), PRIMITIVES), in double.

# Sphere, o=(0,0,-5) d=(0,0,1): a = 1, b = -10, c' = 24, disc = 4,
# t = (10 -+ 2)/2 = 4, 6: the notes' root formula, no stable form.
test methods-6.1 textbook sphere: hit, the whole derivation
$ raycalc --ascii --method=textbook sphere o=0,0,-5 d=0,0,1
> ray-sphere   r(t) = o + t*d,  o = (0, 0, -5),  d = (0, 0, 1),  c = (0, 0, 0),  r = 1   (method: textbook)
> 1. insert the ray into |p - c|^2 = r^2:  a*t^2 + b*t + c' = 0
>      a = d*d              = 1
>      b = 2*d*(o - c)      = -10
>      c' = |o - c|^2 - r^2 = 24
> 2. discriminant  disc = b^2 - 4*a*c' = 100 - 96 = 4 > 0   -> two intersection points
> 3. t1,2 = (-b -+ sqrt(disc)) / (2*a)        t1 = 4   t2 = 6
> 4. points r(t)     p1 = (0, 0, -1)   p2 = (0, 0, 1)
> 5. unit normal  n^ = (p - c)/r  (outward)
>      n^1 = (0, 0, -1)   d*n^ < 0: front face, the ray enters
>      n^2 = (0, 0, 1)   d*n^ > 0: back face, the ray leaves
> hit: t = 4 at (0, 0, -1)
? 0

# Tangent, miss, inside, behind: as for qroots above (the same
# coefficients), with t = (-b -+ sqrt(disc))/2a: inside o=0: t = (0 -+ 2)/2
# = -1, 1; behind o=(0,0,5): t = (-10 -+ 2)/2 = -6, -4.
test methods-6.2 textbook sphere: tangent
$ raycalc --ascii --method=textbook sphere o=0,1,-5 d=0,0,1
~ 3. t = -b / (2*a)      t = 5
? 0

test methods-6.3 textbook sphere: miss
$ raycalc --ascii --method=textbook sphere o=0,2,-5 d=0,0,1
~ disc = b^2 - 4*a*c' = 100 - 112 = -12 < 0   -> no intersection
? 1

test methods-6.4 textbook sphere: inside
$ raycalc --ascii --method=textbook sphere o=0,0,0 d=0,0,1
~ 3. t1,2 = (-b -+ sqrt(disc)) / (2*a)        t1 = -1   t2 = 1
~ hit: t = 1 at (0, 0, 1)
? 0

test methods-6.5 textbook sphere: behind
$ raycalc --ascii --method=textbook sphere o=0,0,5 d=0,0,1
~ 3. t1,2 = (-b -+ sqrt(disc)) / (2*a)        t1 = -6   t2 = -4
~ 6. t1, t2 < 0: both intersections lie behind the origin
? 1

# Triangle, o=(1,1,5) d=(0,0,-1): N = AB x AC = (0,0,16), D = A.N = 0,
# D - o.N = -80, d.N = -16, t = 5, P = (1,1,0); AB x AP = (4,0,0) x
# (1,1,0) = (0,0,4), .N = 64; BC x BP = (-4,4,0) x (-3,1,0) = (0,0,8),
# .N = 128; CA x CP = (0,-4,0) x (1,-3,0) = (0,0,4), .N = 64; all >= 0.
# lambda1 = 128/256 = 1/2, lambda2 = 64/256 = 1/4, lambda3 = 1/4 (the
# exact fractions are shown in front of their decimals).
test methods-6.6 textbook triangle: hit, the notes' steps
$ raycalc --ascii --method=textbook triangle o=1,1,5 d=0,0,-1 A=0,0,0 B=4,0,0 C=0,4,0
~ 1. normal  N = AB x AC = (0, 0, 16)
~ 3. t = (D - o*N) / (d*N):   D - o*N = -80,   d*N = -16
~ AB x AP = (0, 0, 4)   *N = 64
~ BC x BP = (0, 0, 8)   *N = 128
~ CA x CP = (0, 0, 4)   *N = 64
~ 6. barycentric  l1 = (BC x BP)*N / N*N = 1/2 = 0.5,  l2 = (CA x CP)*N / N*N = 1/4 = 0.25,  l3 = (AB x AP)*N / N*N = 1/4 = 0.25
~ hit: t = 5 at (1, 1, 0)
? 0

# Triangle parallel: d=(1,0,0): d.N = 0.
test methods-6.7 textbook triangle: parallel
$ raycalc --ascii --method=textbook triangle o=1,1,5 d=1,0,0 A=0,0,0 B=4,0,0 C=0,4,0
~ d*N = 0: the ray is parallel to the triangle's plane   -> no intersection
? 1

# Plane z = 4 (n=(0,0,1), D=4) from o=0 along d=(1,0,0): d.n = 0 and
# D - o.n = 4 != 0: parallel; with D = 0, D - o.n = 0: contained, t = 0.
test methods-6.8 textbook plane: parallel
$ raycalc --ascii --method=textbook plane o=0,0,0 d=1,0,0 n=0,0,1 D=4
~ 3. d*n = 0 and D - o*n != 0: the ray is parallel to the plane   -> no intersection
? 1

test methods-6.9 textbook plane: contained
$ raycalc --ascii --method=textbook plane o=0,0,0 d=1,0,0 n=0,0,1 D=0
~ the ray lies in the plane
~ hit: t = 0 at (0, 0, 0)
? 0

# Box [0,2]^3, o=(-2,1,1) d=(1,0,0): x: (0+2)/1 = 2, (2+2)/1 = 4; y, z:
# d = 0, no division, 0 <= 1 <= 2: all of t.  t_min = 2, t_max = 4: hit
# at (0,1,1).
test methods-6.10 textbook box: hit, no division for a zero component
$ raycalc --ascii --method=textbook box o=-2,1,1 d=1,0,0 min=0,0,0 max=2,2,2
~      y:  d_y = 0: no division; 0 <= 1 <= 2 is true   -> the slab is all of t: t_near = -inf, t_far = inf
~ 2. t_min = max(t_near) = 2 (x)     t_max = min(t_far) = 4 (x)
~ hit: t = 2 at (0, 1, 1)
? 0

# Cylinder, parallel to the axis outside it: o=(5,0,0) d=(0,0,1): a = 0,
# c' = 25 - 1 = 24 > 0.
test methods-6.11 textbook cylinder: parallel, outside
$ raycalc --ascii --method=textbook cylinder o=5,0,0 d=0,0,1
~ a = 0: the ray is parallel to the axis (so b = 0 too) and the quadratic is just c' = 0, false for every t (c' > 0): the ray runs outside the cylinder and never meets it
? 1
