# json.t: --json, one compact object on one line.  Values from the hand
# derivations in the other files (same exercises).

# sphere-1.1: a=1 b=-10 c=24 disc=4, hits t=4 at (0,0,-1) normal (0,0,-1)
# and t=6 at (0,0,1) normal (0,0,1).
test json-1.1 sphere: keys and values
$ raycalc --json sphere o=0,0,-5 d=0,0,1
~ {"primitive":"sphere",
~ "dimension":3
~ "hit":true
~ "hits":[{"t":4,
~ "point":[0,0,-1],"normal":[0,0,-1],"front":true}
~ {"t":6,
~ "point":[0,0,1],"normal":[0,0,1],"front":true}
~ "a":1
~ "b":-10
~ "c":24
~ "discriminant":4
~ "case":"two"
~ "exact":{"a":"1","b":"-10","c":"24","discriminant":"4","case":"two","t":["4","6"]}
~ "exact_agrees":true
? 0

# t_err bounds |t - exact t|.  The roots are the integers 4 and 6, exact
# in double, so the bound must be below an ulp of each (ulp(4) = 2^-50,
# ulp(6) = 2^-50): a t_err that is absent, null, negative or at least an
# ulp fails.  Its value itself is the error analysis's, not hand-derived.
test json-1.1b sphere: t_err is a number below an ulp of t
$ raycalc --json sphere o=0,0,-5 d=0,0,1 | sed 's/{"t":/\n&/g' | sed -n 's/^{"t":\([46]\),"t_err":\([^,]*\),"t_exact":"\([^"]*\)".*/\1 \2 \3/p' | awk '{ u = 2 ^ -50; print $1, ($2 ~ /^[0-9.e+-]+$/ && $2 + 0 >= 0 && $2 + 0 < u) ? "bounded" : "t_err=" $2, "exact", $3 }'
> 4 bounded exact 4
> 6 bounded exact 6
? 0

test json-1.2 one line
$ raycalc --json sphere o=0,0,-5 d=0,0,1 | awk 'END { print NR }'
> 1
? 0

test json-1.3 compact: no spaces
$ raycalc --json sphere o=0,0,-5 d=0,0,1 | grep -c ' '
> 0
? 1

test json-1.4 the method is named
$ raycalc --json --method=textbook sphere o=0,0,-5 d=0,0,1
~ "method":"textbook"
? 0

test json-1.5 the default method is stable
$ raycalc --json sphere o=0,0,-5 d=0,0,1
~ "method":"stable"
? 0

# sphere-2.1: t = -1.5 behind (front false) and 1.5.
test json-1.6 sphere, origin inside: a hit behind the origin is listed
$ raycalc --json sphere o=0,0,0 d=0,0,2 r=3
~ {"t":-1.5,
~ "point":[0,0,-3]
~ "front":false
~ {"t":1.5,
~ "front":true
~ "hit":true
~ "b":0
~ "c":-9
~ "discriminant":144
? 0

# sphere-3.1: roots -6, -4: hit false, both hits listed.
test json-1.7 sphere behind: hit false
$ raycalc --json sphere o=0,0,5 d=0,0,1
~ "hit":false
~ {"t":-6,
~ {"t":-4,
~ "case":"two"
? 1

test json-1.8 sphere tangent: case one
$ raycalc --json sphere o=1,0,-5 d=0,0,1
~ "case":"one"
~ "discriminant":0
~ {"t":5,
~ "point":[1,0,0]
~ "normal":[1,0,0]
? 0

test json-1.9 sphere miss: case none, no hits
$ raycalc --json sphere o=2,0,-5 d=0,0,1
~ "hit":false
~ "hits":[]
~ "case":"none"
? 1

# sphere-1.5: normal (p - c)/r = ((1,2,1)-(1,2,3))/2 = (0,0,-1).
test json-1.10 sphere normal is unit and outward
$ raycalc --json sphere o=1,2,-10 d=0,0,1 c=1,2,3 r=2
~ "point":[1,2,1],"normal":[0,0,-1]
~ "point":[1,2,5],"normal":[0,0,1]
~ "c":165
? 0

# --- 2. plane --------------------------------------------------------
# plane-1.1: D=1 numerator -5 denominator -4 t 1.25.
test json-2.1 plane keys
$ raycalc --json plane o=0,3,3 d=0,-1,-3 n=0,1,1 p=0,0,1
~ "primitive":"plane"
~ "D":1
~ "numerator":-5
~ "denominator":-4
~ "case":"one"
~ {"t":1.25,
~ "point":[0,1.75,-0.75]
? 0

# plane-1.3: the hit normal is n/|n| = (0,0,1).
test json-2.2 plane normal is unit
$ raycalc --json plane o=0,0,0 d=0,0,1 n=0,0,2 D=4
~ "normal":[0,0,1]
~ "numerator":4
~ "denominator":2
? 0

test json-2.3 plane parallel
$ raycalc --json plane o=0,0,5 d=1,0,0 n=0,0,1 D=1
~ "case":"parallel"
~ "hit":false
~ "hits":[]
~ "numerator":-4
~ "denominator":0
? 1

test json-2.4 plane contained: hit true, one hit at t = 0
$ raycalc --json plane o=0,0,1 d=1,2,0 n=0,0,1 D=1
~ "case":"contained"
~ "hit":true
~ "hits":[{"t":0,
~ "point":[0,0,1]
? 0

test json-2.5 plane behind
$ raycalc --json plane o=0,0,5 d=0,0,1 n=0,0,1 D=1
~ "hit":false
~ {"t":-4,
~ "front":false
~ "case":"one"
? 1

# 0.1, 1e21, 1.5e-7 in JSON (options-6.x).
test json-2.6 numbers: 0.1
$ raycalc --json plane o=0,0,0 d=0,0,10 n=0,0,1 D=1
~ {"t":0.1,
? 0

test json-2.7 numbers: 1e21
$ raycalc --json plane o=0,0,0 d=0,0,1 n=0,0,1 D=1e21
~ {"t":1e21,
~ "point":[0,0,1e21]
? 0

test json-2.8 numbers: 1.5e-7
$ raycalc --json plane o=0,0,0 d=0,0,1 n=0,0,1 D=1.5e-7
~ {"t":1.5e-7,
? 0

# --- 3. triangle -----------------------------------------------------
# triangle-1.1: N=(1,1,1), d.N=4, t=0.25, P=(0.25,0.25,0.5); crosses
# AB x AP = (0.5,0.5,0.5), BC x BP = CA x CP = (0.25,0.25,0.25); dots
# 1.5, 0.75, 0.75; lambdas 0.25, 0.25, 0.5.
test json-3.1 triangle keys
$ raycalc --json triangle o=0,0,0 d=1,1,2 A=1,0,0 B=0,1,0 C=0,0,1
~ "primitive":"triangle"
~ "normal":[1,1,1]
~ "denominator":4
~ "case":"inside"
~ "t":0.25
~ "point":[0.25,0.25,0.5]
~ "cross":[[0.5,0.5,0.5],[0.25,0.25,0.25],[0.25,0.25,0.25]]
~ "dots":[1.5,0.75,0.75]
~ "inside":true
~ "barycentric":[0.25,0.25,0.5]
? 0

# triangle-1.2: unit N = (0,0,1) for the hit.
test json-3.2 triangle hit normal is the unit AB x AC
$ raycalc --json triangle o=1,1,5 d=0,0,-1 A=0,0,0 B=4,0,0 C=0,4,0
~ "normal":[0,0,16]
~ "normal":[0,0,1]
~ "barycentric":[0.5,0.25,0.25]
~ "denominator":-16
? 0

# triangle-5.1: N = (0,0,-16), unit (0,0,-1).
test json-3.3 triangle reversed winding normal
$ raycalc --json triangle o=1,1,5 d=0,0,-1 A=0,0,0 B=0,4,0 C=4,0,0
~ "normal":[0,0,-1]
~ "inside":true
? 0

# triangle-3.1: P=(3,3,0): lambdas -0.5, 0.75, 0.75; dots
# (AB x AP).N = 12*16 = 192, (BC x BP).N = -8*16 = -128,
# (CA x CP).N: CA=(0,-4,0), CP=(3,-1,0): z = 0*(-1) - (-4)(3) = 12 -> 192.
test json-3.4 triangle outside
$ raycalc --json triangle o=3,3,5 d=0,0,-1 A=0,0,0 B=4,0,0 C=0,4,0
~ "case":"outside"
~ "inside":false
~ "hit":false
~ "dots":[192,-128,192]
~ "barycentric":[-0.5,0.75,0.75]
? 1

test json-3.5 triangle parallel
$ raycalc --json triangle o=1,1,5 d=1,0,0 A=0,0,0 B=4,0,0 C=0,4,0
~ "case":"parallel"
~ "denominator":0
~ "hit":false
? 1

test json-3.6 triangle inside but behind
$ raycalc --json triangle o=1,1,-5 d=0,0,-1 A=0,0,0 B=4,0,0 C=0,4,0
~ "case":"inside"
~ "hit":false
~ "t":-5
? 1

# --- 4. box ----------------------------------------------------------
# box-1.1: x slab 2..4, y and z between; tmin 2 tmax 4; hits at 2 (face
# x=min, normal (-1,0,0)) and 4 (face x=max).
test json-4.1 box keys, zero slab between
$ raycalc --json box o=-2,1,1 d=1,0,0 min=0,0,0 max=2,2,2
~ "primitive":"box"
~ {"axis":"x","t_at_min":2,"t_at_max":4,"t_near":2,"t_far":4
~ "axis":"y"
~ "axis":"z"
~ "t_near":"-inf","t_far":"inf"
~ "tmin":2
~ "tmax":4
~ "case":"hit"
~ {"t":2,
~ "point":[0,1,1],"normal":[-1,0,0]
~ "point":[2,1,1],"normal":[1,0,0]
? 0

# box-1.2: swapped x slab.
test json-4.2 box swapped slab
$ raycalc --json box o=3,0.5,1.5 d=-4,0,0 min=0,0,0 max=2,2,2
~ "t_at_min":0.75,"t_at_max":0.25,"t_near":0.25,"t_far":0.75
~ "tmin":0.25
~ "tmax":0.75
? 0

# box-4.1: y slab empty: t_near "inf", t_far "-inf"; tmin = max(1, inf,
# -inf) = inf, tmax = min(3, -inf, inf) = -inf: miss.
test json-4.3 box zero slab outside: empty interval, infinities as strings
$ raycalc --json box o=-1,3,1 d=1,0,0 min=0,0,0 max=2,2,2
~ "t_near":"inf","t_far":"-inf"
~ "tmin":"inf"
~ "tmax":"-inf"
~ "case":"miss"
~ "hit":false
? 1

test json-4.4 box behind
$ raycalc --json box o=1,1,5 d=0,0,1 min=0,0,0 max=2,2,2
~ "case":"behind"
~ "tmin":-5
~ "tmax":-3
~ "hit":false
? 1

test json-4.5 box miss with finite slabs
$ raycalc --json box o=-3,0,1 d=1,1,0 min=0,0,0 max=2,2,2
~ "case":"miss"
~ "tmin":3
~ "tmax":2
? 1

# box-4.5: t_at_min = (0-0)/-1 = -0 must print as 0.
test json-4.6 box: -0 prints as 0
$ raycalc --json box o=0,1,1 d=-1,0,0 min=0,0,0 max=2,2,2
~ {"axis":"x","t_at_min":0,"t_at_max":-2,"t_near":-2,"t_far":0
~ "tmax":0
~ "case":"hit"
? 0

# box-5.4: rectangle, two slabs, 2D points.
test json-4.7 rectangle
$ raycalc --json box o=5,1 d=-1,0 min=0,0 max=4,2
~ "dimension":2
~ "t_at_min":5,"t_at_max":1,"t_near":1,"t_far":5
~ "point":[4,1]
? 0

# --- 5. cylinder -----------------------------------------------------
# cylinder-1.1: a=4 b=-12 c=8 disc=16, hits 1 at (0,-1,7) normal
# (0,-1,0) and 2 at (0,1,7) normal (0,1,0).
test json-5.1 cylinder keys
$ raycalc --json cylinder o=0,-3,7 d=0,2,0
~ "primitive":"cylinder"
~ "a":4
~ "b":-12
~ "c":8
~ "discriminant":16
~ "case":"two"
~ "point":[0,-1,7],"normal":[0,-1,0]
~ "point":[0,1,7],"normal":[0,1,0]
? 0

test json-5.2 cylinder parallel
$ raycalc --json cylinder o=5,0,0 d=0,0,1
~ "case":"parallel"
~ "a":0
~ "hit":false
? 1

# cylinder-4.2: caps at t = 3 (top, normal (0,0,1)) and 5 (bottom,
# normal (0,0,-1)).  The caps list is bottom (w = 0) then top (w = h):
# o.w = 10, d.w = -2, so t = (0 - 10)/-2 = 5 and (4 - 10)/-2 = 3; the
# offset from the axis is (1/2, 0), rho2 = 1/4 <= r^2 = 4 on both: hit.
test json-5.3 finite cylinder hit through the caps
$ raycalc --json cylinder o=1/2,0,10 d=0,0,-2 r=2 h=4
~ "case":"parallel"
~ "hit":true
~ {"t":3,
~ "point":[0.5,0,4],"normal":[0,0,1]
~ {"t":5,
~ "point":[0.5,0,0],"normal":[0,0,-1]
~ "caps":[{"t":5,"rho2":0.25,"hit":true},{"t":3,"rho2":0.25,"hit":true}]
? 0

# cylinder-4.1: side at 3, top cap at 6 (point (1,0,4)).
test json-5.4 finite cylinder: side then cap
$ raycalc --json cylinder o=-5,0,1 d=1,0,0.5 r=2 h=4
~ {"t":3,
~ "point":[-2,0,2.5],"normal":[-1,0,0]
~ {"t":6,
~ "point":[1,0,4],"normal":[0,0,1]
? 0

# --- 6. barycentric --------------------------------------------------
test json-6.1 barycentric inside
$ raycalc --json barycentric A=1,1 B=3,1 C=1,5 p=3/2,2
~ "primitive":"barycentric"
~ "dimension":2
~ "barycentric":[0.5,0.25,0.25]
~ "inside":true
? 0

test json-6.2 barycentric outside
$ raycalc --json barycentric A=1,1 B=3,1 C=1,5 p=4,3
~ "barycentric":[-1,1.5,0.5]
~ "inside":false
? 1

# barycentric-1.4: lambda3 = -0 prints as 0.
test json-6.3 barycentric on an edge, -0 as 0
$ raycalc --json barycentric A=1,1 B=3,1 C=1,5 p=2,1
~ "barycentric":[0.5,0.5,0]
~ "inside":true
? 0

test json-6.4 barycentric 3D
$ raycalc --json barycentric A=0,0,0 B=2,0,0 C=0,0,2 p=0.5,0,0.5
~ "dimension":3
~ "barycentric":[0.5,0.25,0.25]
? 0

# options-5.6 in JSON: D - o.n = 5e-324 - 0 is exact, so the numerator
# and t are 5e-324, and t_err must bound |t - 5e-324|.
test json-7.1 subnormal D: numerator and t keep it
$ raycalc --json plane o=0,0,0 d=0,0,1 n=0,0,1 D=5e-324
~ "D":5e-324
~ "numerator":5e-324
~ {"t":5e-324,
? 0

# box min > max on y: exit 2, stdout empty.
test json-7.2 bad input with --json prints nothing on stdout
$ raycalc --json box o=0,0,0 d=1,0,0 min=0,3,0 max=2,2,2
!~ raycalc: 
? 2

# --- 8. --json with --brief ------------------------------------------
# --json wins over --brief (-q): the object is the whole derivation, as
# without -q.  sphere-1.1's values: a=1 b=-10 c=24 disc=4, hits t=4 at
# (0,0,-1) with the outward normal (p-c)/r = (0,0,-1), and t=6 at (0,0,1)
# with normal (0,0,1); every step and hit agrees with exact arithmetic.
# (Before, -q made the kernel skip all but t and the point: "a":0,
# "normal":[0,0,0], "exact_agrees":false.)
test json-8.1 --json -q: the whole derivation, not the brief need
$ raycalc --json -q sphere o=0,0,-5 d=0,0,1
~ "hits":[{"t":4,
~ "point":[0,0,-1],"normal":[0,0,-1],"front":true}
~ {"t":6,
~ "point":[0,0,1],"normal":[0,0,1],"front":true}
~ "steps":{"a":1,"b":-10,"c":24,"discriminant":4,
~ "case":"two"
~ "exact_agrees":true
? 0

# The same JSON with -q as without it, whatever the order of the options.
test json-8.2 --json --brief prints what --json alone prints
$ a=$(raycalc --json sphere o=0,0,-5 d=0,0,1); b=$(raycalc --brief --json sphere o=0,0,-5 d=0,0,1); [ "$a" = "$b" ] && echo same
> same
? 0

# Triangle (json-3.x's exercise, as hand-derived in triangle.t): A=0
# B=(4,0,0) C=(0,4,0), o=(1,1,2) d=(0,0,-1): N = AB x AC = (0,0,16),
# D = 0, D - o.N = -32, d.N = -16, t = 2, P = (1,1,0); AB x AP =
# (4,0,0)x(1,1,0) = (0,0,4), dot 64; BC x BP = (-4,4,0)x(-3,1,0) =
# (0,0,8), dot 128; CA x CP = (0,-4,0)x(1,-3,0) = (0,0,4), dot 64:
# inside, lambda = (128, 64, 64)/256 = (1/2, 1/4, 1/4); the unit normal
# of the hit is (0,0,1).
test json-8.3 --json --brief triangle: steps, inside and normal filled
$ raycalc --json --brief triangle o=1,1,2 d=0,0,-1 A=0,0,0 B=4,0,0 C=0,4,0
~ "normal":[0,0,1],"front":true
~ "steps":{"normal":[0,0,16],"D":0,"numerator":-32,"denominator":-16,"case":"inside","t":2,"point":[1,1,0]
~ "dots":[64,128,64],"inside":true,"barycentric":[0.5,0.25,0.25]
~ "exact_agrees":true
? 0

# Batch mode already did this: --json --brief is JSON Lines.
test json-8.4 --json --brief --batch: JSON Lines
$ printf 'o=0,0,-5 d=0,0,1\n' | raycalc --json --brief --batch sphere
~ "steps":{"a":1,"b":-10,"c":24,"discriminant":4,
~ "exact_agrees":true
? 0
