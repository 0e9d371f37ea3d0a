# box.t: ray-box by slabs (a rectangle in 2D).  Per axis with d_i != 0:
# t_at_min = (min_i - o_i)/d_i, t_at_max = (max_i - o_i)/d_i, t_near =
# min, t_far = max (swapped when d_i < 0); d_i = 0: all of t when
# min_i <= o_i <= max_i, else empty.  t_min = max t_near, t_max = min
# t_far; miss if t_min > t_max, behind if t_max < 0, hit at t_min if
# t_min >= 0, else at t_max (origin inside).  Box [0,2]^3 unless noted.

# x: (0+2)/1 = 2, (2+2)/1 = 4; y, z: d = 0, o = 1 between: all of t.
# t_min = 2, t_max = 4: hit at 2, (0,1,1).
test box-1.1 hit through the x faces
$ raycalc -q box o=-2,1,1 d=1,0,0 min=0,0,0 max=2,2,2
> 2 0 1 1
? 0

# Man page: o=(3,0.5,1.5) d=(-4,0,0): x: t_at_min = (0-3)/-4 = 0.75,
# t_at_max = (2-3)/-4 = 0.25, swapped: near 0.25 far 0.75; y, z between.
# Hit at 0.25: (3-1, 0.5, 1.5).
test box-1.2 negative direction: per-axis swap
$ raycalc -q box o=3,0.5,1.5 d=-4,0,0 min=0,0,0 max=2,2,2
> 0.25 2 0.5 1.5
? 0

# All axes: o=(-1,-2,-3) d=(1,2,4): x 1..3, y (0+2)/2=1..(2+2)/2=2,
# z (0+3)/4=0.75..(2+3)/4=1.25: t_min = 1, t_max = 1.25; point (0,0,1)
# lies on the edge x=0, y=0.
test box-1.3 entering through an edge
$ raycalc -q box o=-1,-2,-3 d=1,2,4 min=0,0,0 max=2,2,2
> 1 0 0 1
? 0

# Through a corner: o=(-1,-1,-1) d=(1,1,1): every slab 1..3, hit at (0,0,0).
test box-1.4 entering through a corner
$ raycalc -q box o=-1,-1,-1 d=1,1,1 min=0,0,0 max=2,2,2
> 1 0 0 0
? 0

# Touching one edge only: o=(-2,0,1) d=(1,1,0): x 2..4, y 0..2, z between:
# t_min = t_max = 2: the single point (0,2,1) on the edge x=0, y=2 counts.
test box-1.5 grazing an edge: one point, inclusive
$ raycalc -q box o=-2,0,1 d=1,1,0 min=0,0,0 max=2,2,2
> 2 0 2 1
? 0

# Past the edge: o=(-3,0,1) d=(1,1,0): x 3..5, y 0..2: t_min 3 > t_max 2.
test box-1.6 missing past an edge
$ raycalc -q box o=-3,0,1 d=1,1,0 min=0,0,0 max=2,2,2
? 1

# Swap on y with the origin on the face plane z=0: o=(-1,3,0) d=(1,-1,0):
# x 1..3; y: t_at_min = (0-3)/-1 = 3, t_at_max = (2-3)/-1 = 1 -> 1..3;
# z: d=0, o_z = 0 = min_z: between.  Hit at 1: (0,2,0).
test box-1.7 swap on y, origin on a face plane
$ raycalc -q box o=-1,3,0 d=1,-1,0 min=0,0,0 max=2,2,2
> 1 0 2 0
? 0

# Non-cube box: min=(1,2,3) max=(5,6,7), o=(0,4,5) d=(2,0,0): x 0.5..2.5,
# hit at 0.5: (1,4,5).
test box-1.8 box away from the origin
$ raycalc -q box o=0,4,5 d=2,0,0 min=1,2,3 max=5,6,7
> 0.5 1 4 5
? 0

# --- 2. origin inside ------------------------------------------------
# o=(1,1,1) d=(0,0,1): z -1..1: t_min = -1, t_max = 1: hit at 1, (1,1,2).
test box-2.1 origin inside: exit at t_max
$ raycalc -q box o=1,1,1 d=0,0,1 min=0,0,0 max=2,2,2
> 1 1 1 2
? 0

# d=(0,0,-2): z: t_at_min = (0-1)/-2 = 0.5, t_at_max = (2-1)/-2 = -0.5,
# swapped -0.5..0.5: hit at 0.5, (1,1,0).
test box-2.2 origin inside, negative direction
$ raycalc -q box o=1,1,1 d=0,0,-2 min=0,0,0 max=2,2,2
> 0.5 1 1 0
? 0

# --- 3. behind -------------------------------------------------------
# o=(1,1,5) d=(0,0,1): z -5..-3: t_max = -3 < 0.
test box-3.1 box behind the origin
$ raycalc -q box o=1,1,5 d=0,0,1 min=0,0,0 max=2,2,2
? 1

# --- 4. zero direction components, origin on faces -------------------
# y: d_y = 0, o_y = 3 > max_y: empty slab (inf, -inf): miss.
test box-4.1 zero component, origin outside the slab
$ raycalc -q box o=-1,3,1 d=1,0,0 min=0,0,0 max=2,2,2
? 1

# y: d_y = 0, o_y = 2 = max_y: between (inclusive); x 1..3: hit (0,2,1).
test box-4.2 zero component, origin on the max face plane
$ raycalc -q box o=-1,2,1 d=1,0,0 min=0,0,0 max=2,2,2
> 1 0 2 1
? 0

# y, z zero with o_y = o_z = 0 = min: between; hit at (0,0,0).
test box-4.3 zero components, origin on two min face planes
$ raycalc -q box o=-1,0,0 d=1,0,0 min=0,0,0 max=2,2,2
> 1 0 0 0
? 0

# Origin on the face x=0, going in: x: 0..2: t_min = 0: hit at the origin.
test box-4.4 origin on a face going in: t = 0
$ raycalc -q box o=0,1,1 d=1,0,0 min=0,0,0 max=2,2,2
> 0 0 1 1
? 0

# Origin on the face x=0, going out: x: t_at_min = (0-0)/-1 = -0,
# t_at_max = (2-0)/-1 = -2: -2..-0; t_max = -0, not < 0: hit at t = 0
# (the exit point is the origin), printed as 0 (never -0).
test box-4.5 origin on a face going out: t = 0, not -0
$ raycalc -q box o=0,1,1 d=-1,0,0 min=0,0,0 max=2,2,2
> 0 0 1 1
? 0

# Zero-thickness box (a square in z=0): z: t_at_min = t_at_max = 5.
test box-4.6 zero-thickness box
$ raycalc -q box o=1,1,5 d=0,0,-1 min=0,0,0 max=2,2,0
> 5 1 1 0
? 0

# --- 5. rectangle (2D) -----------------------------------------------
# Man page: o=(1,1) d=(1,0) [0,4]x[0,2]: x -1..3, y between: inside,
# hit at 3: (4,1).
test box-5.1 rectangle, origin inside
$ raycalc -q box o=1,1 d=1,0 min=0,0 max=4,2
> 3 4 1
? 0

# o=(-2,-1) d=(2,1): x (0+2)/2 = 1..(4+2)/2 = 3, y 1..3: hit at (0,0).
test box-5.2 rectangle entered at a corner
$ raycalc -q box o=-2,-1 d=2,1 min=0,0 max=4,2
> 1 0 0
? 0

# o=(-2,3): y zero, outside: miss.
test box-5.3 rectangle miss
$ raycalc -q box o=-2,3 d=1,0 min=0,0 max=4,2
? 1

# o=(5,1) d=(-1,0): x: t_at_min = 5, t_at_max = 1: swapped 1..5; (4,1).
test box-5.4 rectangle with a swapped slab
$ raycalc -q box o=5,1 d=-1,0 min=0,0 max=4,2
> 1 4 1
? 0

# --- 6. methods ------------------------------------------------------
test box-6.1 --method=textbook
$ raycalc -q --method=textbook box o=3,0.5,1.5 d=-4,0,0 min=0,0,0 max=2,2,2
> 0.25 2 0.5 1.5
? 0

# inverse: 1/d_x = -0.25: (0-3)*-0.25 = 0.75, (2-3)*-0.25 = 0.25; y, z:
# 1/0 = inf, (0-0.5)*inf = -inf, (2-0.5)*inf = inf: all of t.
test box-6.2 --method=inverse
$ raycalc -q --method=inverse box o=3,0.5,1.5 d=-4,0,0 min=0,0,0 max=2,2,2
> 0.25 2 0.5 1.5
? 0

# box-6.2 in JSON.  Its slabs are those of the exact derivation: x
# 0.75, 0.25 swapped to [0.25, 0.75] (exact 3/4, 1/4); y and z (d = 0):
# (-inf, inf), the exact "all of t" (0 <= 0.5 <= 2, 0 <= 1.5 <= 2).  So
# the exact check agrees (it once compared the "between" flag, which the
# inverse method never sets, and said "slab between: exact 1, library 0").
test box-6.3 --method=inverse, --json: the exact check agrees
$ raycalc --json --method=inverse box o=3,0.5,1.5 d=-4,0,0 min=0,0,0 max=2,2,2
~ {"axis":"y","t_at_min":"-inf","t_at_max":"inf","t_near":"-inf","t_far":"inf","swapped":false,"zero":false}
~ "tmin":0.25,"tmax":0.75,"case":"hit",
~ "exact_agrees":true}
? 0

# The ray o=(0,0) d=(1,0) along the edge y = 0 of [1,2]x[0,1].  Inverse:
# x: 1/1 = 1, t_at_min = (1-0)*1 = 1, t_at_max = (2-0)*1 = 2; y: 1/0 = inf,
# t_at_min = (0-0)*inf = NaN (JSON null), t_at_max = (1-0)*inf = inf,
# t_near = NaN, t_far = inf.  NaN > 1 and inf < 2 are false: t_min = 1,
# t_max = 2 from x: hits at t = 1, (1,0), normal (-1,0), and t = 2, (2,0),
# normal (1,0), flagged nonfinite.  Exactly: d_y = 0 and 0 <= 0 <= 1 (the
# faces count), so the y slab is all of t, (-inf, inf): the same t_min,
# t_max and hits.  The answer is right; the y slab is NaN where the exact
# one has t_near = -inf, and the exact check says so, not that the
# library found the origin outside the slab ("slab between: exact 1,
# library 0", as it once did).  Every input is a double, so the reason
# is the computation (the method's NaN), not rounded inputs.  The exact
# ts and points are integers: rounded, they are 1, (1,0) and 2, (2,0).
test box-6.4 --method=inverse, origin on a plane of a d = 0 slab: NaN, right answer
$ raycalc --json box o=0,0 d=1,0 min=1,0 max=2,1 --method=inverse
~ "hit":true,"hits":[{"t":1,"t_exact":"1","point_exact":["1","0"],"t_rounded":1,"point_rounded":[1,0],"point":[1,0],"normal":[-1,0],"front":true},{"t":2,"t_exact":"2","point_exact":["2","0"],"t_rounded":2,"point_rounded":[2,0],"point":[2,0],"normal":[1,0],"front":true}]
~ {"axis":"y","t_at_min":null,"t_at_max":"inf","t_near":null,"t_far":"inf","swapped":false,"zero":false}
~ "tmin":1,"tmax":2,"case":"hit","nonfinite":true,
~ {"t_near":"-inf","t_far":"inf"}],"tmin":"1","tmax":"2","case":"hit"}
~ "exact_agrees":false,"exact_disagreement":"slab y t_near: exact -inf, library nan, 0*inf: d_y = 0 and the origin lies on a plane of the slab","exact_disagreement_reason":"computation"}
? 0

# The same in text: the method's own formula (min - o)*(1/d), the NaN
# explained, the note on the exact check, the hit at 1.
test box-6.5 --method=inverse, origin on a plane of a d = 0 slab: the derivation
$ raycalc --ascii box o=0,0 d=1,0 min=1,0 max=2,1 --method=inverse
> ray-rectangle   r(t) = o + t*d,  o = (0, 0),  d = (1, 0),  min = (1, 0),  max = (2, 1)   (method: inverse)
> note: the exact values disagree with the floating-point ones (slab y t_near: exact -inf, library nan, 0*inf: d_y = 0 and the origin lies on a plane of the slab)
> 1. slabs: t_at_min = (min - o)*(1/d), t_at_max = (max - o)*(1/d); t_near = the smaller, t_far = the larger
>      x:  t_at_min = (1 - 0)*(1/1) = 1   t_at_max = (2 - 0)*(1/1) = 2   t_near = 1  t_far = 2
>      y:  t_at_min = (0 - 0)*(1/0) = nan   t_at_max = (1 - 0)*(1/0) = inf   t_near = nan  t_far = inf
>         (d_y = 0 and the origin lies on a plane of the slab: 0*inf = NaN, which every comparison below passes over)
> 2. t_min = max(t_near) = 1 (x)     t_max = min(t_far) = 2 (x)
> 3. t_min <= t_max and t_max >= 0   -> hit
> 4. points r(t)     p1 = (1, 0)   p2 = (2, 0)
> 5. unit normal  n^ = +- the axis of the face crossed: the slab of t_min (entry) or of t_max (exit)
>      n^1 = (-1, 0)   d*n^ < 0: front face, the ray enters
>      n^2 = (1, 0)   d*n^ > 0: back face, the ray leaves
> note: this method produced a non-finite value (NaN or inf); such values are not answers
> hit: t = 1 at (1, 0)
? 0

# Inverse, the origin off a d = 0 slab: o=(0,5): y: (0-5)*inf = -inf,
# (1-5)*inf = -inf, t_near = t_far = -inf: t_max = min(2, -inf) = -inf <
# t_min = 1: a miss.  Exactly: 5 > 1, the slab is empty, (inf, -inf): a
# miss.  No NaN; an empty slab either way: the exact check agrees.
test box-6.6 --method=inverse, origin off a d = 0 slab: miss, agreed
$ raycalc --json --method=inverse box o=0,5 d=1,0 min=1,0 max=2,1
~ "hit":false,"hits":[]
~ {"axis":"y","t_at_min":"-inf","t_at_max":"-inf","t_near":"-inf","t_far":"-inf","swapped":false,"zero":false}
~ "case":"miss"
~ "exact_agrees":true}
? 1

# The stable method on the ray of box-6.4: d_y = 0, no division, the
# origin between (inclusive): all of t; the exact check compares that.
test box-6.7 stable, origin on a plane of a d = 0 slab: between, agreed
$ raycalc --json box o=0,0 d=1,0 min=1,0 max=2,1
~ {"axis":"y","t_near":"-inf","t_far":"inf","swapped":false,"zero":true}
~ "exact_agrees":true}
? 0

# --- 7. derivation ---------------------------------------------------
test box-7.1 derivation: a swap is reported
$ raycalc --ascii box o=3,0.5,1.5 d=-4,0,0 min=0,0,0 max=2,2,2
~ swap
~ hit: t = 0.25 at (2, 0.5, 1.5)
? 0

test box-7.2 derivation: behind
$ raycalc --ascii box o=1,1,5 d=0,0,1 min=0,0,0 max=2,2,2
~ behind
? 1
