# plane.t: ray-plane p.n = D (a line in 2D).  D = p.n when p is given,
# numerator D - o.n, denominator d.n, t = num/den, point o + t*d.

# Man page example: o=(0,3,3) d=(0,-1,-3) n=(0,1,1) p=(0,0,1): D = 1,
# o.n = 6, num = 1-6 = -5, den = -1-3 = -4, t = 1.25;
# point = (0, 3-1.25, 3-3.75) = (0, 1.75, -0.75); y+z = 1.
test plane-1.1 plane through a point
$ raycalc -q plane o=0,3,3 d=0,-1,-3 n=0,1,1 p=0,0,1
> 1.25 0 1.75 -0.75
? 0

# D form: n=(0,0,1) D=4: num = 4, den = 1, t = 4; point (0,0,4).
test plane-1.2 plane given by D
$ raycalc -q plane o=0,0,0 d=0,0,1 n=0,0,1 D=4
> 4 0 0 4
? 0

# n=(0,0,2) D=4 is the plane z=2 (D is not a distance): num = 4,
# den = 2, t = 2, point (0,0,2).  Long aliases normal= dist=.
test plane-1.3 non-unit normal, aliases normal and dist
$ raycalc -q plane origin=0,0,0 direction=0,0,1 normal=0,0,2 dist=4
> 2 0 0 2
? 0

# From the back side: o=(0,0,5) d=(0,0,-1) n=(0,0,1) D=1: num = 1-5 = -4,
# den = -1, t = 4, point (0,0,1).  Both sides count.
test plane-1.4 hit from the back side
$ raycalc -q plane o=0,0,5 d=0,0,-1 n=0,0,1 D=1
> 4 0 0 1
? 0

# Oblique: o=(1,2,3) d=(1,1,1) n=(1,2,2) D=21: o.n = 1+4+6 = 11, num = 10,
# den = 5, t = 2, point (3,4,5); 3+8+10 = 21.
test plane-1.5 oblique normal
$ raycalc -q plane o=1,2,3 d=1,1,1 n=1,2,2 D=21
> 2 3 4 5
? 0

# point= alias: p=(0,0,1) as in 1.1.
test plane-1.6 alias point
$ raycalc -q plane o=0,3,3 d=0,-1,-3 n=0,1,1 point=0,0,1
> 1.25 0 1.75 -0.75
? 0

# --- 2. behind -------------------------------------------------------
# o=(0,0,5) d=(0,0,1) n=(0,0,1) D=1: num = -4, den = 1, t = -4 < 0.
test plane-2.1 plane behind the origin
$ raycalc -q plane o=0,0,5 d=0,0,1 n=0,0,1 D=1
? 1

# Origin on the plane, not parallel: o=(0,0,1) d=(0,0,1) D=1: num = 0,
# den = 1, t = 0: a hit.
test plane-2.2 origin on the plane: t = 0
$ raycalc -q plane o=0,0,1 d=0,0,1 n=0,0,1 D=1
> 0 0 0 1
? 0

# --- 3. parallel and contained ---------------------------------------
# o=(0,0,5) d=(1,0,0) n=(0,0,1) D=1: den = 0, num = -4 != 0: parallel.
test plane-3.1 parallel: no hit
$ raycalc -q plane o=0,0,5 d=1,0,0 n=0,0,1 D=1
? 1

# o=(0,0,1) d=(1,2,0) n=(0,0,1) D=1: den = 0, num = 0: contained, one hit
# at t = 0, the origin.
test plane-3.2 contained: hit at t = 0
$ raycalc -q plane o=0,0,1 d=1,2,0 n=0,0,1 D=1
> 0 0 0 1
? 0

# Contained, plane by a point: n=(1,1,0) p=(2,0,5): D = 2, o=(1,1,1):
# o.n = 2, num = 0; d=(1,-1,0): den = 0.
test plane-3.3 contained, plane through a point
$ raycalc -q plane o=1,1,1 d=1,-1,0 n=1,1,0 p=2,0,5
> 0 1 1 1
? 0

# --- 4. 2D: a line ---------------------------------------------------
# Man page: o=0 d=(1,2) n=(0,1) D=3 (y = 3): num = 3, den = 2, t = 1.5,
# point (1.5, 3).
test plane-4.1 2D line y = 3
$ raycalc -q plane o=0,0 d=1,2 n=0,1 D=3
> 1.5 1.5 3
? 0

# 2D parallel: d=(1,0) along the line y=3's direction: den = 0, num = 3.
test plane-4.2 2D parallel
$ raycalc -q plane o=0,0 d=1,0 n=0,1 D=3
? 1

# 2D by a point: n=(1,0) p=(2,7): D = 2, num = 2, den = 1, t = 2, (2,2).
test plane-4.3 2D line through a point
$ raycalc -q plane o=0,0 d=1,1 n=1,0 p=2,7
> 2 2 2
? 0

# --- 5. methods ------------------------------------------------------
test plane-5.1 --method=textbook
$ raycalc -q --method=textbook plane o=0,3,3 d=0,-1,-3 n=0,1,1 p=0,0,1
> 1.25 0 1.75 -0.75
? 0

# --- 6. derivation ---------------------------------------------------
test plane-6.1 derivation: D, numerator, denominator and verdict
$ raycalc --ascii plane o=0,3,3 d=0,-1,-3 n=0,1,1 p=0,0,1
~ -5
~ -4
~ hit: t = 1.25 at (0, 1.75, -0.75)
? 0

test plane-6.2 derivation: parallel says parallel
$ raycalc --ascii plane o=0,0,5 d=1,0,0 n=0,0,1 D=1
~ parallel
~ miss
? 1

test plane-6.3 derivation: contained says the ray lies in the plane
$ raycalc --ascii plane o=0,0,1 d=1,2,0 n=0,0,1 D=1
~ lies in the plane
~ hit: t = 0
? 0
