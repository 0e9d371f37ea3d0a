# interval.t: the ray's interval, tmin= and tmax= (raycalc(1), "Ray
# interval"): a hit counts when tmin <= t <= tmax, judged on the exact t;
# defaults 0 and inf; the exit status is 0 iff a hit lies in the interval.
# Every expected value is derived by hand in the comment above its test.
#
# The sphere of most tests is sphere-1.1's: o=(0,0,-5) d=(0,0,1), unit
# sphere at 0: a = 1, b = 2*(0,0,1).(0,0,-5) = -10, c' = 25 - 1 = 24,
# disc = 100 - 96 = 4, t = (10 -+ 2)/2 = 4 and 6, points (0,0,-1) and
# (0,0,1).

# --- 1. sphere ------------------------------------------------------------

# [4, inf): t = 4 is in (the interval is closed), and the nearer.
test interval-1.1 tmin=4: t = 4 counts (inclusive)
$ raycalc -q sphere o=0,0,-5 d=0,0,1 tmin=4
> 4 0 0 -1
? 0

# [4.5, inf): 4 < 4.5 is out, 6 is in.
test interval-1.2 tmin=4.5: the far root t = 6
$ raycalc -q sphere o=0,0,-5 d=0,0,1 tmin=4.5
> 6 0 0 1
? 0

# [7, inf): both 4 and 6 are below 7.
test interval-1.3 tmin=7: a miss
$ raycalc -q sphere o=0,0,-5 d=0,0,1 tmin=7
? 1

# [0, 3]: both 4 and 6 are above 3.
test interval-1.4 tmax=3: a miss
$ raycalc -q sphere o=0,0,-5 d=0,0,1 tmax=3
? 1

# [-10, inf): 4 and 6 both in, 4 the nearer (not -10: the answer is the
# smallest t of a hit, not the interval's end).
test interval-1.5 tmin=-10: the nearest hit in the interval is t = 4
$ raycalc -q sphere o=0,0,-5 d=0,0,1 tmin=-10
> 4 0 0 -1
? 0

# [0, 5]: 4 in, 6 out.
test interval-1.6 tmax=5: t = 4, the far root is out
$ raycalc -q sphere o=0,0,-5 d=0,0,1 tmax=5
> 4 0 0 -1
? 0

# [6, 6]: a one-point interval; t = 6 is in it.
test interval-1.7 tmin = tmax = 6: the one point counts
$ raycalc -q sphere o=0,0,-5 d=0,0,1 tmin=6 tmax=6
> 6 0 0 1
? 0

# tmax=inf is the default spelled out.
test interval-1.8 tmax=inf is the default
$ raycalc -q sphere o=0,0,-5 d=0,0,1 tmax=inf
> 4 0 0 -1
? 0

# Numbers as every other number: 9/2 = 4.5 gives t = 6 as in 1.2; 55e-1
# = 5.5 and tmax=6.0 too.
test interval-1.9 a fraction and decimals
$ raycalc -q sphere o=0,0,-5 d=0,0,1 tmin=9/2; raycalc -q sphere o=0,0,-5 d=0,0,1 tmin=55e-1 tmax=6.0
> 6 0 0 1
> 6 0 0 1
? 0

# Origin at the centre of r = 3, d = (0,0,2): a = 4, b = 0, c' = -9,
# disc = 144, t = -+12/8 = -1.5, 1.5.  By default the exit point 1.5;
# with tmin=-2 the hit behind, t = -1.5 at (0,0,-3), counts and is nearer.
test interval-1.10 tmin < 0: a hit behind the origin counts
$ raycalc -q sphere o=0,0,0 d=0,0,2 r=3 tmin=-2
> -1.5 0 0 -3
? 0

# The derivation: the interval in the header, each t against it (4 < 4.5
# out, 6 in), the verdict.
test interval-1.11 text: header, the interval step and the hit
$ raycalc --ascii sphere o=0,0,-5 d=0,0,1 tmin=4.5
> ray-sphere   r(t) = o + t*d,  t in [4.5, inf),  o = (0, 0, -5),  d = (0, 0, 1),  c = (0, 0, 0),  r = 1
> 1. insert the ray into |p - c|^2 = r^2:  a*t^2 + b*t + c' = 0
>      a = d*d              = 1
>      b = 2*d*(o - c)      = -10
>      c' = |o - c|^2 - r^2 = 24
> 2. discriminant  disc = b^2 - 4*a*c' = 100 - 96 = 4 > 0   -> two intersection points
> 3. t1,2 = (-b -+ sqrt(disc)) / (2*a)        t1 = 4   t2 = 6
>      (computed stably: q = -(b + sign(b)*sqrt(disc))/2, t = q/a and c'/q)
> 4. points r(t)     p1 = (0, 0, -1)   p2 = (0, 0, 1)
> 5. unit normal  n^ = (p - c)/r  (outward)
>      n^1 = (0, 0, -1)   d*n^ < 0: front face, the ray enters
>      n^2 = (0, 0, 1)   d*n^ > 0: back face, the ray leaves
> 6. in the ray's interval [4.5, inf) (tmin <= t <= tmax):   t1 = 4 no   t2 = 6 ok
> hit: t = 6 at (0, 0, 1)
? 0

test interval-1.12 text: a miss names the interval
$ raycalc --ascii sphere o=0,0,-5 d=0,0,1 tmin=7
~ r(t) = o + t*d,  t in [7, inf),  o = (0, 0, -5)
~ 6. in the ray's interval [7, inf) (tmin <= t <= tmax):   t1 = 4 no   t2 = 6 no
~ miss: no intersection in [7, inf)
? 1

# A finite tmax closes the bracket: [0, 3].
test interval-1.13 text: a finite tmax
$ raycalc --ascii sphere o=0,0,-5 d=0,0,1 tmax=3
~ t in [0, 3],
~ miss: no intersection in [0, 3]
? 1

# The default interval, spelled out, is no interval: the text is the one
# without the words (golden tests of the other files rely on it).
test interval-1.14 tmin=0 tmax=inf: the default text, unchanged
$ a=$(raycalc sphere o=0,0,-5 d=0,0,1); b=$(raycalc sphere o=0,0,-5 d=0,0,1 tmin=0 tmax=inf); [ "$a" = "$b" ] && echo same; raycalc --ascii sphere o=0,0,5 d=0,0,1 tmin=0 | grep -e behind -e miss
> same
> 6. t1, t2 < 0: both intersections lie behind the origin
> miss: no intersection in front of the origin
? 0

# --json: "tmin" and "tmax" at the top level (inf as the string "inf"),
# and each hit's "front" is "in the interval": t = 4 not, t = 6 yes.
test interval-1.15 JSON: tmin, tmax and front
$ raycalc --json sphere o=0,0,-5 d=0,0,1 tmin=4.5
~ {"primitive":"sphere","dimension":3,"method":"stable","tmin":4.5,"tmax":"inf","hit":true,
~ {"t":4,
~ "point":[0,0,-1],"normal":[0,0,-1],"front":false}
~ {"t":6,
~ "point":[0,0,1],"normal":[0,0,1],"front":true}
~ "exact_agrees":true
? 0

test interval-1.16 JSON: a miss in [0, 3]
$ raycalc --json sphere o=0,0,-5 d=0,0,1 tmax=3
~ "tmin":0,"tmax":3,"hit":false,
~ "front":false}
~ "case":"two"
~ "exact_agrees":true
? 1

# Without an interval (or with the default one) there are no such keys.
test interval-1.17 JSON: no tmin/tmax keys for the default interval
$ raycalc --json sphere o=0,0,-5 d=0,0,1 | grep -c tmin; raycalc --json sphere o=0,0,-5 d=0,0,1 tmax=inf | grep -c tmax
> 0
> 0
? 1

# --json --brief is the JSON (json-8.x), with the interval.
test interval-1.18 --json --brief: the whole JSON with the interval
$ raycalc --json --brief sphere o=0,0,-5 d=0,0,1 tmin=4.5
~ "tmin":4.5,"tmax":"inf","hit":true,
~ "steps":{"a":1,"b":-10,"c":24,"discriminant":4,
~ "exact_agrees":true
? 0

# A circle: o=(0,-5) d=(0,1) unit circle: t = 4, 6 as in 3D; tmin=5
# leaves t = 6 at (0,1).
test interval-1.19 2D: a circle with tmin
$ raycalc -q sphere o=0,-5 d=0,1 tmin=5
> 6 0 1
? 0

# --- 2. plane -------------------------------------------------------------

# Contained: o=0 d=(1,0,0) in the plane z = 0 (n = (0,0,1), D = 0):
# D - o.n = 0 and d.n = 0, every t is a hit; the one reported is tmin = 2,
# at o + 2d = (2,0,0).
test interval-2.1 contained ray: the hit is at t = tmin
$ raycalc -q plane o=0,0,0 d=1,0,0 n=0,0,1 D=0 tmin=2
> 2 2 0 0
? 0

test interval-2.2 contained ray, text and JSON
$ raycalc --ascii plane o=0,0,0 d=1,0,0 n=0,0,1 D=0 tmin=2; raycalc --json plane o=0,0,0 d=1,0,0 n=0,0,1 D=0 tmin=2 tmax=3
~ 3. d*n = 0 and D - o*n = 0: the ray lies in the plane   -> every t is a hit (reported: t = tmin = 2)
~ hit: t = 2 at (2, 0, 0)
~ "tmin":2,"tmax":3,"hit":true,"hits":[{"t":2,
~ "point":[2,0,0],"normal":[0,0,1],"front":true}]
~ "case":"contained"
~ "exact_agrees":true
? 0

# The default contained text keeps t = 0.
test interval-2.3 contained ray without an interval: t = 0
$ raycalc --ascii plane o=0,0,0 d=1,0,0 n=0,0,1 D=0
~ every t is a hit (reported: t = 0)
~ hit: t = 0 at (0, 0, 0)
? 0

# Plane z = 5, o = 0, d = (0,0,1): t = (5 - 0)/1 = 5.  tmax=4: out;
# tmin=5: in (inclusive).
test interval-2.4 plane: tmax below t, tmin at t
$ raycalc -q plane o=0,0,0 d=0,0,1 n=0,0,1 D=5 tmax=4; echo $?; raycalc -q plane o=0,0,0 d=0,0,1 n=0,0,1 D=5 tmin=5
> 1
> 5 0 0 5
? 0

# The exercise as typed decides (issue 13 item 3): o = 0, d = (10,0,0),
# n = (1,0,0), D = 1 give t = 1/10 exactly.  Typed, tmin=0.1 is 1/10 too:
# t = tmin, an end of the interval, which counts, so it is a hit (exit
# 0) with p = (1,0,0).  The library sees tmin as the double nearest 0.1,
# 0.1000000000000000055511151231257827 > 1/10, and its exact t lies just
# below: no hit for the doubles, which the note says in one line.  (Until
# the typed reading decided, this was the doubles' miss, exit 1.)  Under
# --no-exact the doubles decide: the miss, "exactly, just outside".
test interval-2.5 the exercise as typed: tmin=0.1 holds t = 1/10
$ raycalc --ascii plane o=0,0,0 d=10,0,0 n=1,0,0 D=1 tmin=0.1
~ 3. t = 1 / 10 = 1/10 = 0.1
~ 6. in the ray's interval [0.1, inf) (tmin <= t <= tmax):   t = 0.1 ok
~ note: the exercise as typed and the doubles the library computes with disagree (front: exact yes, library no; the typed inputs were rounded to doubles, and the library computes with those); shown: the exercise as typed
~ note: t = 0.1 is exactly tmin = 0.1, an end of the interval, which counts (tmin <= t <= tmax)
~ hit: t = 0.1 at (1, 0, 0)
? 0

test interval-2.5b --no-exact: the doubles exclude t = 1/10 from tmin=0.1
$ raycalc --ascii --no-exact plane o=0,0,0 d=10,0,0 n=1,0,0 D=1 tmin=0.1
~ 6. in the ray's interval [0.1, inf) (tmin <= t <= tmax):   t = 0.1 no (exactly, just outside)
~ miss: no intersection in [0.1, inf)
? 1

test interval-2.6 judged on the exact t: tmax=0.1 includes t = 1/10
$ raycalc -q plane o=0,0,0 d=10,0,0 n=1,0,0 D=1 tmax=0.1
> 0.1 1 0 0
? 0

# --- 3. triangle ----------------------------------------------------------

# triangle-1.1's: A = 0, B = (4,0,0), C = (0,4,0), o = (1,1,2),
# d = (0,0,-1): N = (0,0,16), D = 0, D - o.N = -32, d.N = -16, t = 2,
# P = (1,1,0) inside.  [0, 1]: out; [2, inf): in.
test interval-3.1 triangle: tmax=1 misses, tmin=2 hits
$ raycalc -q triangle o=1,1,2 d=0,0,-1 A=0,0,0 B=4,0,0 C=0,4,0 tmax=1; echo $?; raycalc -q triangle o=1,1,2 d=0,0,-1 A=0,0,0 B=4,0,0 C=0,4,0 tmin=2
> 1
> 2 1 1 0
? 0

# From below, o = (1,1,-2): D - o.N = 32, d.N = -16, t = -2 (behind);
# P = (1,1,-2) - 2*(0,0,-1) = (1,1,0).  tmin=-5 makes it count.
test interval-3.2 triangle behind the origin, counted by tmin=-5
$ raycalc -q triangle o=1,1,-2 d=0,0,-1 A=0,0,0 B=4,0,0 C=0,4,0; echo $?; raycalc -q triangle o=1,1,-2 d=0,0,-1 A=0,0,0 B=4,0,0 C=0,4,0 tmin=-5
> 1
> -2 1 1 0
? 0

test interval-3.3 triangle text: the interval step
$ raycalc --ascii triangle o=1,1,2 d=0,0,-1 A=0,0,0 B=4,0,0 C=0,4,0 tmax=1
~ 8. in the ray's interval [0, 1] (tmin <= t <= tmax):   t = 2 no
~ miss: no intersection in [0, 1]
? 1

# --- 4. box ---------------------------------------------------------------

# o = (-5,1,1), d = (1,0,0), box [0,4]^3: x: t_at_min = 5, t_at_max = 9;
# y and z: d = 0 and 0 <= 1 <= 4, all of t.  t_min = 5, t_max = 9,
# points (0,1,1) and (4,1,1).  [6, inf): 5 out, 9 in: the exit.
test interval-4.1 box: tmin between t_min and t_max gives the exit
$ raycalc -q box o=-5,1,1 d=1,0,0 min=0,0,0 max=4,4,4 tmin=6
> 9 4 1 1
? 0

test interval-4.2 box text: which of t_min, t_max is in the interval
$ raycalc --ascii box o=-5,1,1 d=1,0,0 min=0,0,0 max=4,4,4 tmin=6
~ 2. t_min = max(t_near) = 5 (x)     t_max = min(t_far) = 9 (x)
~ 3. t_min <= t_max, and t_min or t_max lies in the ray's interval [6, inf)   -> hit
~ 6. in the ray's interval [6, inf) (tmin <= t <= tmax):   t_min = 5 no   t_max = 9 ok
~ hit: t = 9 at (4, 1, 1)
? 0

# [10, inf): 5 and 9 both out: the line meets the box outside the
# interval, the case "behind".
test interval-4.3 box met outside the interval: "behind"
$ raycalc --ascii box o=-5,1,1 d=1,0,0 min=0,0,0 max=4,4,4 tmin=10; raycalc --json box o=-5,1,1 d=1,0,0 min=0,0,0 max=4,4,4 tmin=10
~ 3. t_min <= t_max, but neither lies in the ray's interval [10, inf)   -> the box is met outside the interval
~ miss: no intersection in [10, inf)
~ "tmin":10,"tmax":"inf","hit":false,
~ "tmin":5,"tmax":9,"case":"behind"
~ "exact_agrees":true
? 1

# Origin inside, o = (2,2,2): t_min = -2, t_max = 2.  [0, 1] lies inside
# the box: neither face is in it, no hit ("behind", in steps and in the
# exact steps alike).
test interval-4.4 box: the whole interval inside the box is no hit
$ raycalc -q box o=2,2,2 d=1,0,0 min=0,0,0 max=4,4,4 tmax=1; echo $?; raycalc --json box o=2,2,2 d=1,0,0 min=0,0,0 max=4,4,4 tmax=1 | grep -o -e '"case":"[a-z]*"' -e '"exact_agrees":[a-z]*'
> 1
> "case":"behind"
> "case":"behind"
> "exact_agrees":true
? 0

# [-3, inf) holds both -2 and 2: the entry t = -2 at (0,2,2).
test interval-4.5 box: tmin=-3 counts the entry behind the origin
$ raycalc -q box o=2,2,2 d=1,0,0 min=0,0,0 max=4,4,4 tmin=-3
> -2 0 2 2
? 0

# The default "behind" wording is unchanged: o = (5,1,1) has t = -5, -1.
test interval-4.6 box behind the origin, default interval
$ raycalc --ascii box o=5,1,1 d=1,0,0 min=0,0,0 max=4,4,4
~ 3. t_min <= t_max but t_max < 0   -> the box is behind the origin
~ miss: no intersection in front of the origin
? 1

# --- 5. cylinder ----------------------------------------------------------

# o = (1,0,0), d = (0,0,1), unit cylinder on the z axis: d_perp = 0,
# a = 0 (parallel), (o - c)_perp = (1,0,0), c' = 1 - 1 = 0: the ray lies
# in the surface; its one hit is at tmin: t = 3 at (1,0,3).
test interval-5.1 a ray in the cylinder's surface: the hit is at tmin
$ raycalc -q cylinder o=1,0,0 d=0,0,1 tmin=3; raycalc --ascii cylinder o=1,0,0 d=0,0,1 tmin=3 | grep reported
> 3 1 0 3
>      convention (as for a ray in a plane): it is reported as one hit, the first point of the ray, t = tmin = 3
? 0

# The exact check puts the surface ray's hit at tmin too (t = 3, the
# point (1,0,3)), and judges front by the interval: it agrees.
test interval-5.1b a ray in the cylinder's surface: JSON, exact agreement
$ raycalc --json cylinder o=1,0,0 d=0,0,1 tmin=3
~ "tmin":3,"tmax":"inf","hit":true,"hits":[{"t":3,
~ "t_exact":"3","point_exact":["1","0","3"],"t_rounded":3,"point_rounded":[1,0,3],"point":[1,0,3],
~ "front":true,"part":"side"}]
~ "case":"parallel"
~ "exact_agrees":true
? 0

# cylinder-4.1's finite cylinder: hits 3 (side) and 6 (top cap at
# (1,0,4)).  [4, inf): 6.  [0, 2]: none.
test interval-5.2 finite cylinder: tmin=4 gives the cap, tmax=2 a miss
$ raycalc -q cylinder o=-5,0,1 d=1,0,0.5 r=2 h=4 tmin=4; raycalc -q cylinder o=-5,0,1 d=1,0,0.5 r=2 h=4 tmax=2; echo $?
> 6 1 0 4
> 1
? 0

# --- 6. bad intervals: one line on stderr, nothing on stdout, status 2 ---
# in every mode (text, --json, --brief).

test interval-6.1 tmin > tmax
$ raycalc sphere o=0,0,-5 d=0,0,1 tmin=5 tmax=4
! raycalc: tmin=5: tmin must not exceed tmax (tmax=4)
? 2

test interval-6.2 tmin > tmax (--json)
$ raycalc --json sphere o=0,0,-5 d=0,0,1 tmax=4 tmin=5
! raycalc: tmin=5: tmin must not exceed tmax (tmax=4)
? 2

test interval-6.3 tmin > tmax (--brief)
$ raycalc -q box o=0,0,0 d=1,0,0 min=1,1,1 max=2,2,2 tmin=5 tmax=4
! raycalc: tmin=5: tmin must not exceed tmax (tmax=4)
? 2

# tmax below the default tmin 0.
test interval-6.4 tmax < 0 without tmin
$ raycalc plane o=0,0,0 d=0,0,1 n=0,0,1 D=5 tmax=-1
! raycalc: tmax=-1: tmax must not be less than tmin (0 when not given)
? 2

test interval-6.5 an infinite tmin
$ raycalc sphere o=0,0,-5 d=0,0,1 tmin=inf
! raycalc: tmin=inf: tmin must be a finite number
? 2

test interval-6.6 tmin=-inf (--json)
$ raycalc --json sphere o=0,0,-5 d=0,0,1 tmin=-inf
! raycalc: tmin=-inf: tmin must be a finite number
? 2

test interval-6.7 a NaN tmax
$ raycalc triangle o=1,1,2 d=0,0,-1 A=0,0,0 B=4,0,0 C=0,4,0 tmax=nan
! raycalc: tmax=nan: expected a number or inf
? 2

test interval-6.8 a NaN tmin (--brief)
$ raycalc -q cylinder o=0,-3,7 d=0,2,0 tmin=nan
! raycalc: tmin=nan: tmin must be a finite number
? 2

# Only "inf" itself: not -inf, not Inf.
test interval-6.9 tmax=-inf and tmax=Inf
$ raycalc sphere o=0,0,-5 d=0,0,1 tmax=-inf; raycalc sphere o=0,0,-5 d=0,0,1 tmax=Inf
! raycalc: tmax=-inf: expected a number or inf
! raycalc: tmax=Inf: expected a number or inf
? 2

test interval-6.10 an overflowing tmax points to inf
$ raycalc sphere o=0,0,-5 d=0,0,1 tmax=1e400
! raycalc: tmax=1e400: number out of range (tmax=inf for no upper bound)
? 2

test interval-6.11 a vector, a repeat, a zero denominator
$ raycalc sphere o=0,0,-5 d=0,0,1 tmin=1,2; raycalc sphere o=0,0,-5 d=0,0,1 tmin=1 tmin=2; raycalc sphere o=0,0,-5 d=0,0,1 tmax=1/0
! raycalc: tmin=1,2: expected a number, not a vector
! raycalc: tmin=2: tmin given twice (also as tmin=1)
! raycalc: tmax=1/0: division by zero
? 2

test interval-6.12 barycentric has no ray, so no interval
$ raycalc barycentric A=1,1 B=3,1 C=1,5 p=2,2 tmin=1
! raycalc: tmin=1: unknown parameter for barycentric (A, B, C, p)
? 2

# --- 7. batch mode: a line overrides tmin and tmax like any word --------------

# The sphere of section 1 on the command line; per line: [4.5, inf) -> 6;
# [7, inf) -> miss; tmin=5 over tmax=4 -> error; [0, 3] -> miss; a blank
# line (skipped, but counted); [-10, inf) -> 4.
test interval-7.1 batch lines with tmin and tmax
$ printf 'tmin=4.5\ntmin=7\ntmin=5 tmax=4\ntmax=3\n\ntmin=-10\n' | raycalc --batch sphere o=0,0,-5 d=0,0,1
> 6 0 0 1
> miss
> error
> miss
> 4 0 0 -1
! raycalc: line 3: tmin=5: tmin must not exceed tmax (tmax=4)
? 2

# Command line [4.5, 5]: no root in it (4 < 4.5, 6 > 5): miss; a line
# tmax=7 makes it [4.5, 7]: 6; a line tmin=6 over tmax=5: error; a line
# tmin=4 makes it [4, 5]: 4.
test interval-7.2 batch lines override the command line's interval
$ printf 'o=0,0,-5\ntmax=7\ntmin=6\ntmin=4\n' | raycalc --batch sphere d=0,0,1 o=0,0,-5 tmin=4.5 tmax=5
> miss
> 6 0 0 1
> error
> 4 0 0 -1
! raycalc: line 3: tmin=6: tmin must not exceed tmax (tmax=5)
? 2

test interval-7.3 batch --json: the interval keys and the error object
$ printf 'tmin=4.5\ntmin=5 tmax=4\n' | raycalc --json --batch sphere o=0,0,-5 d=0,0,1
~ "tmin":4.5,"tmax":"inf","hit":true,
~ {"line":2,"error":"tmin=5: tmin must not exceed tmax (tmax=4)"}
! raycalc: line 2: tmin=5: tmin must not exceed tmax (tmax=4)
? 2

test interval-7.4 a batch line may not repeat tmin
$ printf 'tmin=1 tmin=2\n' | raycalc --batch sphere o=0,0,-5 d=0,0,1 tmin=3
> error
! raycalc: line 1: tmin=2: tmin given twice (also as tmin=1)
? 2

# --- 8. scenes --------------------------------------------------------------
# basic.scene (scene.t's derivation): along o=(0,0,-5) d=(0,0,1) the hits
# are near 4, 6; the triangle (line 6) 8; far 9, 11; box2 14, 15; wall 25.

test interval-8.1 scene: tmin=4.5 gives near's exit, t = 6
$ raycalc -q scene tests/scenes/basic.scene o=0,0,-5 d=0,0,1 tmin=4.5
> 6 0 0 1 near
? 0

test interval-8.2 scene: tmin=6.5 gives the triangle, t = 8
$ raycalc -q scene tests/scenes/basic.scene o=0,0,-5 d=0,0,1 tmin=6.5
> 8 0 0 3 6
? 0

test interval-8.3 scene: tmax=3 hits nothing
$ raycalc -q scene tests/scenes/basic.scene o=0,0,-5 d=0,0,1 tmax=3
? 1

# A shadow ray from a point of the unit sphere "ball": o = (0,0,1) on its
# top, d = (0,0,1) away from it.  ball: f = o, a = 1, b = 2, c' = 0,
# disc = 4, t = (-2 -+ 2)/2 = -2 and 0: t = 0 is the start itself.  lid,
# the box [-1,1]x[-1,1]x[3,4]: z slab t = 2..3, x and y slabs all of t.
# Without tmin the start hits ball (status 0 either way).  With
# tmin=1/1000 ball's t = -2, 0 do not count and its bounding box, met for
# t in [-2, 0] (plus a padding far below 1/1000), is missed; lid is hit:
# the first and only hit.  Once --any has its hit, what it did not test
# is reported as not needed ("any"), not by a box test made afterwards.  With tmax=1 as well lid's box (t in [2, 3]) is
# missed too: no hit.  (--explain: each culled primitive and its reason,
# besides the counts.)
test interval-8.4 --any with tmin: the shadow ray leaves its own surface
$ printf 'sphere c=0,0,0 r=1 name=ball\nbox min=-1,-1,3 max=1,1,4 name=lid\n' | raycalc --any --json --explain scene - o=0,0,1 d=0,0,1 tmin=1/1000
> {"query":"any","tmin":0.001,"tmax":"inf","hit":true,"nearest":null,"first":{"line":2,"name":"lid","primitive":"box"},"hits":[],"tested":1,"culled":1,"culled_by":{"missed":0,"beyond":0,"any":1},"skipped":[{"line":1,"reason":"any"}]}
? 0

test interval-8.5 --any without tmin: the start point hits ball
$ printf 'sphere c=0,0,0 r=1 name=ball\n' | raycalc --any -q scene - o=0,0,1 d=0,0,1
? 0

test interval-8.6 --any with tmin and tmax: nothing in [0.001, 1]
$ printf 'sphere c=0,0,0 r=1 name=ball\nbox min=-1,-1,3 max=1,1,4 name=lid\n' | raycalc --any --ascii scene - o=0,0,1 d=0,0,1 tmin=1/1000 tmax=1
> scene (standard input): 2 primitives (2 in a bounding volume hierarchy of 1 node, 0 unbounded)
> ray r(t) = o + t*d,  t in [0.001, 1],  o = (0, 0, 1),  d = (0, 0, 1);  query: any
> 
> line 1 (ball): sphere: the ray misses its bounding box in [0.001, 1]
> line 2 (lid): box: the ray misses its bounding box in [0.001, 1]
> 
> no hit in [0.001, 1]
> tested 0, culled 2 of 2
? 1

# Culling must follow tmin below 0: "back", the box [-1,1]x[-1,1]x[-4,-3]
# behind o = 0 (d = (0,0,1)), is met at t = -4 and -3; "ahead", the unit
# sphere at (0,0,10): f = (0,0,-10), b = -20, c' = 99, disc = 4, t = 9,
# 11.  By default the nearest is ahead at 9; with tmin=-10 it is back's
# entry t = -4 at (0,0,-4), a box that culling on [0, inf) would skip.
test interval-8.7 nearest with tmin < 0: a box behind the origin is not culled
$ s='box min=-1,-1,-4 max=1,1,-3 name=back\nsphere c=0,0,10 r=1 name=ahead\n'; printf "$s" | raycalc -q scene - o=0,0,0 d=0,0,1; printf "$s" | raycalc -q scene - o=0,0,0 d=0,0,1 tmin=-10
> 9 0 0 9 ahead
> -4 0 0 -4 back
? 0

test interval-8.8 nearest with tmin < 0, text: why ahead needed no work
$ printf 'box min=-1,-1,-4 max=1,1,-3 name=back\nsphere c=0,0,10 r=1 name=ahead\n' | raycalc --ascii scene - o=0,0,0 d=0,0,1 tmin=-10
~ ray r(t) = o + t*d,  t in [-10, inf),  o = (0, 0, 0),  d = (0, 0, 1);  query: nearest
~ == line 1 (back): the nearest hit
~ 6. in the ray's interval [-10, inf) (tmin <= t <= tmax):   t_min = -4 ok   t_max = -3 ok
~ line 2 (ahead): sphere: bounding box entered at t = 9 beyond the nearest hit t = -4
~ nearest hit: line 1 (back) box at t = -4, point (0, 0, -4), normal (0, 0, -1)
? 0

# --all lists every intersection of the line; "front" is the interval
# [5, 10]: 6, 8, 9 in; 4, 11, 14, 15, 25 out.  The nearest in it is 6.
test interval-8.9 --all: front means in the interval
$ raycalc --all --json scene tests/scenes/basic.scene o=0,0,-5 d=0,0,1 tmin=5 tmax=10
~ {"query":"all","tmin":5,"tmax":10,"hit":true,"nearest":{"line":2,"name":"near","primitive":"sphere","t":6,
~ "t":4,"point":[0,0,-1],"front":false}
~ "t":6,"point":[0,0,1],"front":true}
~ "t":8,"point":[0,0,3],"front":true}
~ "t":9,"point":[0,0,4],"front":true}
~ "t":11,"point":[0,0,6],"front":false}
~ "t":25,"point":[0,0,20],"front":false}
? 0

test interval-8.10 --all text marks what lies outside the interval
$ raycalc --ascii --all scene tests/scenes/basic.scene o=0,0,-5 d=0,0,1 tmin=5 tmax=10
~   t = 4  at (0, 0, -1)  line 2 (near) sphere  (outside [5, 10])
~   t = 6  at (0, 0, 1)  line 2 (near) sphere
~   t = 25  at (0, 0, 20)  line 8 (wall) plane  (outside [5, 10])
? 0

test interval-8.11 scene: a bad interval
$ raycalc scene tests/scenes/basic.scene o=0,0,-5 d=0,0,1 tmin=5 tmax=4
! raycalc: tmin=5: tmin must not exceed tmax (tmax=4)
? 2

test interval-8.12 scene: the interval belongs to the ray, not to a line
$ printf 'sphere tmin=1\n' | raycalc scene - o=0,0,-5 d=0,0,1
! raycalc: (standard input):1: tmin=1: the ray is given on the command line, not in the scene
? 2

# The derivation of a scene's nearest hit is built from doubles, without
# the typed words: its exact values come from the doubles themselves
# (4.5 = 9/2), not "(null): the exact value does not match".  near with
# o = (0,1/2,-9/2): f = o, b = 2*(-9/2) = -9, c' = 1/4 + 81/4 - 1 = 39/2,
# disc = 81 - 78 = 3, t = (9 -+ sqrt(3))/2.
test interval-8.13 a scene's derivation keeps its exact values
$ raycalc --ascii scene tests/scenes/basic.scene o=0,0.5,-4.5 d=0,0,1 tmin=1/2
~ ray-sphere   r(t) = o + t*d,  t in [0.5, inf),  o = (0, 0.5, -4.5),  d = (0, 0, 1),  c = (0, 0, 0),  r = 1
~      c' = |o - c|^2 - r^2 = 39/2 = 19.5
~ t1 = (9 - sqrt(3))/2 ~ 3.633974596215561   t2 = (9 + sqrt(3))/2 ~ 5.366025403784438
~ 6. in the ray's interval [0.5, inf) (tmin <= t <= tmax):   t1 = 3.633974596215561 ok   t2 = 5.366025403784438 ok
? 0

test interval-8.14 a scene's derivation: no exact-value note
$ raycalc --ascii scene tests/scenes/basic.scene o=0,0.5,-4.5 d=0,0,1 tmin=1/2 | grep -c note
> 0
? 1

# --- 9. a t exactly on an end of the interval (issue 12, item 7) --------
# The filter cannot certify t - tmin = 0 from its error bound, so exact
# arithmetic decides; but when the numbers are exact, rounding was never
# in doubt and the note says what was found: the end, which counts.
# Unit sphere, o = (0,0,-1) on it, d = (0,0,1): a = 1, b = -2, c' = 0,
# disc = 4, t = (2 -+ 2)/2 = 0 and 2.
test interval-9.1 origin on the sphere: t1 = 0 is exactly tmin = 0
$ raycalc sphere o=0,0,-1 d=0,0,1 | grep -e note -e hit
> note: t₁ = 0 is exactly tmin = 0, an end of the interval, which counts (tmin ≤ t ≤ tmax)
> hit: t = 0 at (0, 0, -1)
? 0

# o = (0,0,-5): t = 4 and 6 (b = -10, c' = 24, disc = 4).
test interval-9.2 tmin=4: t1 = 4 is exactly tmin
$ raycalc sphere o=0,0,-5 d=0,0,1 tmin=4 | grep -e note -e hit
> note: t₁ = 4 is exactly tmin = 4, an end of the interval, which counts (tmin ≤ t ≤ tmax)
> hit: t = 4 at (0, 0, -1)
? 0

test interval-9.3 tmin=4 tmax=6: each t on an end, each said
$ raycalc sphere o=0,0,-5 d=0,0,1 tmin=4 tmax=6 | grep -e note -e hit
> note: t₁ = 4 is exactly tmin = 4, an end of the interval, which counts (tmin ≤ t ≤ tmax)
> note: t₂ = 6 is exactly tmax = 6, an end of the interval, which counts (tmin ≤ t ≤ tmax)
> hit: t = 4 at (0, 0, -1)
? 0

# tmax=4.0000000000000001 reads as the double 4, but its exact value is
# not 4: only the rounding of the input made t and tmax equal, and the
# note says so.
test interval-9.4 a tmax that rounds onto t keeps the rounding note
$ raycalc sphere o=0,0,-5 d=0,0,1 tmax=4.0000000000000001 | grep -e note: -e hit
> note: rounding could not tell where a t lies (against an end of the interval, or another t): exact arithmetic decided it
> hit: t = 4 at (0, 0, -1)
? 0

test interval-9.5 the issue's tangent, 100 − 100 = 0, has no rounding note
$ raycalc sphere o=1,0,-5 d=0,0,1 | grep -c -e note -e rounding
> 0
? 1
