# exactdec.t: the decimals of exact values are those values correctly
# rounded (issue 12 item 3, issue 13 item 4), and the exercise as typed
# decides the derivation, --brief and the exit status when its exact run
# is complete (issue 13 item 3).  Every expected value is derived by hand
# in the comment before it; a decimal's correct rounding, where it is
# not evident, by python3 (fractions: float(Fraction) is correctly
# rounded; decimal at 60 digits for a surd).

# --- 1. the issue's sphere: b^2 = 64 exactly --------------------------

# o=(0,0,-5) d=(0,0.6,0.8), unit sphere at 0: a = 0.36 + 0.64 = 1,
# f = o - c = (0,0,-5), b = 2*(0.8*-5) = -8, c' = 25 - 1 = 24; b^2 = 64,
# 4ac' = 96, disc = -32 < 0: a miss, exit 1.  It printed "64.00000000000001
# - 96 = -32 ~ -31.999999999999996": the library's doubles.
test exactdec-1.1 b^2 = 64 and disc = -32, as typed
$ raycalc --ascii sphere o=0,0,-5 d=0,0.6,0.8 c=0,0,0 r=1
~      b = 2*d*(o - c)      = -8
~ 2. discriminant  disc = b^2 - 4*a*c' = 64 - 96 = -32 < 0   -> no intersection
~ miss: the ray does not meet the sphere
? 1

# --no-exact shows the doubles: b = 2*(-5)*double(0.8) =
# -8.000000000000000444 exactly, b^2 = 64 + 7.105427357601002e-15 +
# 1.97e-31, just above half an ulp of 64 (2^-47): it rounds up to
# 64 + 2^-46 = 64.00000000000001.  The verdict is the same.
test exactdec-1.2 --no-exact: the doubles' b^2
$ raycalc --ascii --no-exact sphere o=0,0,-5 d=0,0.6,0.8 c=0,0,0 r=1
~ 2. discriminant  disc = b^2 - 4*a*c' = 64.00000000000001 - 96 =
~ < 0   -> no intersection
? 1

# --- 2. the typed tangent ---------------------------------------------

# o=(0,0.3,-5) d=(0,0,1), c=(0,0.1,0) r=0.2: f = (0,0.2,-5), a = 1,
# b = 2*(-5) = -10, c' = 0.04 + 25 - 0.04 = 25, disc = 100 - 100 = 0: a
# tangent at t = 10/2 = 5, p = (0, 0.3, 0).  In doubles f_y = 0.3 - 0.1
# = 0.19999999999999998 < r = 0.2000000000000000111: two points, and the
# library's case is "two" (case 2, "two") against the typed one (case 1, "one").
test exactdec-2.1 the typed tangent is a tangent
$ raycalc --ascii sphere o=0,0.3,-5 d=0,0,1 c=0,0.1,0 r=0.2
~ note: the exercise as typed and the doubles the library computes with disagree (case: exact one, library two; the typed inputs were rounded to doubles, and the library computes with those); shown: the exercise as typed
~ 2. discriminant  disc = b^2 - 4*a*c' = 100 - 100 = 0   -> one intersection point (tangent)
~ 3. t = -b / (2*a)      t = 5
~ 4. point r(t)     p = (0, 3/10, 0) = (0, 0.3, 0)
~ hit: t = 5 at (0, 0.3, 0)
? 0

test exactdec-2.2 --brief: the tangent's t and point
$ raycalc -q sphere o=0,0.3,-5 d=0,0,1 c=0,0.1,0 r=0.2
> 5 0 0.3 0
? 0

# Under --no-exact the doubles decide: two points, the first at
# 5 - sqrt(r^2 - f_y^2) with r^2 - f_y^2 ~ 2*0.2*2.8e-17: t ~ 5 - 3.3e-9.
test exactdec-2.3 --no-exact: the doubles' two points
$ raycalc --ascii --no-exact sphere o=0,0.3,-5 d=0,0,1 c=0,0.1,0 r=0.2
~ > 0   -> two intersection points
~ hit: t = 4.99999999
? 0

test exactdec-2.4 --no-exact --brief: the doubles' nearest hit
$ raycalc -q --no-exact sphere o=0,0.3,-5 d=0,0,1 c=0,0.1,0 r=0.2
~ 4.99999999
? 0

# JSON keeps the library's answer (t_err bounds its t; "hit" is the exit
# status) and says, from the complete exact run, that the typed case
# differs and why.
test exactdec-2.5 JSON: the library's case, the typed one, the reason
$ raycalc --json sphere o=0,0.3,-5 d=0,0,1 c=0,0.1,0 r=0.2
~ "case":"two"
~ "exact":{"a":"1","b":"-10","c":"25","discriminant":"0","case":"one","t":["5"]}
~ "exact_agrees":false,"exact_disagreement":"case: exact one, library two; the typed inputs were rounded to doubles, and the library computes with those","exact_disagreement_reason":"inputs_rounded"}
? 0

# Batch lines are the doubles' answer (for speed) unless --exact asks for
# the exercise as typed.
test exactdec-2.6 --batch: the doubles; --batch --exact: as typed
$ printf 'o=0,0.3,-5 d=0,0,1\n' | raycalc --batch sphere c=0,0.1,0 r=0.2; printf 'o=0,0.3,-5 d=0,0,1\n' | raycalc --batch --exact sphere c=0,0.1,0 r=0.2
~ 4.99999999
~ 5 0 0.3 0
? 0

# A plane parallel as typed: d.n = 0.1 + 0.2 - 0.3 = 0, D - o.n = 1:
# no hit, exit 1.  In doubles 0.1 = 3602879701896397/2^55, 0.2 = twice
# that, 0.3 = 5404319552844595/2^54: d.n = (3 * 3602879701896397 -
# 2 * 5404319552844595)/2^55 = 1/2^55, so t = 2^55 = 36028797018963968
# (shortest 36028797018963970) at p = 2^55 d = (3602879701896397,
# 7205759403792794, 10808639105689190).
test exactdec-2.7 a plane parallel as typed
$ raycalc --ascii plane o=0,0,0 d=0.1,0.2,0.3 n=1,1,-1 D=1
~      denominator  d*n     = 0
~ 3. d*n = 0 and D - o*n != 0: the ray is parallel to the plane   -> no intersection
? 1

test exactdec-2.8 the same, --no-exact: the doubles' far hit
$ raycalc -q --no-exact plane o=0,0,0 d=0.1,0.2,0.3 n=1,1,-1 D=1
> 36028797018963970 3602879701896397 7205759403792794 10808639105689190
? 0

# A triangle hit on its edge as typed: N = (1,0,0) x (0,1,0) = (0,0,1),
# D = 0, t = (0 - 1)/(-1) = 1, P = (0.1, 0.9, 0) and BC x BP =
# (-1,1,0) x (-0.9,0.9,0) = (0, 0, -0.9 + 0.9) = 0: on edge BC, inside,
# lambda = (0, 0.1, 0.9).  In doubles 0.1 + 0.9 = 1 + 2.8e-17 (0.1 is
# 0.1000000000000000055511, 0.9 is 0.9000000000000000222045): just
# beyond BC, a miss (exit 1 under --no-exact).  The doubles' "within
# rounding of an edge" note is not the typed exercise's.
test exactdec-2.9 a triangle's edge as typed: on edge BC, a hit
$ raycalc --ascii triangle o=0.1,0.9,1 d=0,0,-1 A=0,0,0 B=1,0,0 C=0,1,0; raycalc -q --no-exact triangle o=0.1,0.9,1 d=0,0,-1 A=0,0,0 B=1,0,0 C=0,1,0; echo $?
~ (BC x BP)*N = 0 exactly   -> P is on edge BC (a point of an edge counts as inside)
~ l1 = (BC x BP)*N / N*N = 0,  l2 = (CA x CP)*N / N*N = 1/10 = 0.1,  l3 = (AB x AP)*N / N*N = 9/10 = 0.9
~ hit: t = 1 at (0.1, 0.9, 0)
~ 1
? 0

test exactdec-2.10 no doubles' note on a typed answer
$ raycalc --ascii triangle o=0.1,0.9,1 d=0,0,-1 A=0,0,0 B=1,0,0 C=0,1,0 | grep -c -e 'within rounding' -e 'rounding could not'
> 0
? 1

# --- 3. decimals of rationals -------------------------------------------

# The issue's plane: d.n = 1, t = 4/1 = 4, P = (4, 4*0.2, 4) = (4, 4/5, 4).
test exactdec-3.1 P = (4, 4/5, 4) = (4, 0.8, 4)
$ raycalc --ascii plane o=0,0,0 d=1,0.2,1 n=0,0,1 D=4; raycalc -q plane o=0,0,0 d=1,0.2,1 n=0,0,1 D=4
~ 4. point r(t)     p = (4, 4/5, 4) = (4, 0.8, 4)
~ hit: t = 4 at (4, 0.8, 4)
~ 4 4 0.8 4
? 0

# Box o=(-0.3,0.1,-0.3) d=(0.2,0.3,0.1): x (-1.1+0.3)/0.2 = -4, (2.3+0.3)/0.2
# = 13; y (-1.1-0.1)/0.3 = -4, (3.3-0.1)/0.3 = 32/3; z (0+0.3)/0.1 = 3,
# (3.3+0.3)/0.1 = 36.  t_min = 3 (z), t_max = 32/3 (y); the hit is t = 3
# at o + 3d = (0.3, 1, 0).  It printed "3 ~ 2.9999999999999996" and
# --brief "2.9999999999999996 0.29999999999999993 0.9999999999999999 0".
test exactdec-3.2 box: t = 3 at (0.3, 1, 0), not 2.9999999999999996
$ raycalc --ascii box o=-0.3,0.1,-0.3 d=0.2,0.3,0.1 min=-1.1,-1.1,0 max=2.3,3.3,3.3
~      x:  t_at_min = (-1.1 - (-0.3))/0.2 = -4   t_at_max = (2.3 - (-0.3))/0.2 = 13   t_near = -4  t_far = 13
~      z:  t_at_min = (0 - (-0.3))/0.1 = 3   t_at_max = (3.3 - (-0.3))/0.1 = 36   t_near = 3  t_far = 36
~ 2. t_min = max(t_near) = 3 (z)
~ p1 = (3/10, 1, 0) = (0.3, 1, 0)
~ hit: t = 3 at (0.3, 1, 0)
? 0

test exactdec-3.3 box --brief: 3 0.3 1 0
$ raycalc -q box o=-0.3,0.1,-0.3 d=0.2,0.3,0.1 min=-1.1,-1.1,0 max=2.3,3.3,3.3
> 3 0.3 1 0
? 0

# y: t_at_max = (3.3 - 2.4)/0.9 = 1 (it printed "1 ~ 0.9999999999999999");
# x: t_far = (1.1 - 0.9)/2.4 = 1/12, whose nearest double prints
# 0.08333333333333333 (python repr(1/12); the library's was ...37).  The
# hit at 1/12: (0.9 + 0.2, 2.4 + 0.075, 0.4 + 1.7/12) = (1.1, 2.475,
# 13/24), 13/24 ~ 0.5416666666666666 (repr(13/24)).
test exactdec-3.4 box: (3.3 - 2.4)/0.9 = 1, and 1/12 rounded once
$ raycalc --ascii box o=0.9,2.4,0.4 d=2.4,0.9,1.7 min=0.3,-1.1,0.3 max=1.1,3.3,1.1
~ t_at_max = (3.3 - 2.4)/0.9 = 1   t_near
~ t_far = 1/12 ~ 0.08333333333333333
~ hit: t = 0.08333333333333333 at (1.1, 2.475, 0.5416666666666666)
? 0

# y: (0.7 - 0.1)/3 = 1/5 (it printed "1/5 ~ 0.19999999999999998"); z:
# (0.3 - 0.4)/0.4 = -1/4, (0.7 - 0.4)/0.4 = 3/4; t_max = 1/5 (y), the
# hit at (0.1 + 0.2, 0.1 + 0.6, 0.4 + 0.08) = (0.3, 0.7, 0.48).
test exactdec-3.5 box: 1/5 = 0.2, -1/4 = -0.25
$ raycalc --ascii box o=0.1,0.1,0.4 d=1,3,0.4 min=0,-1.1,0.3 max=1.1,0.7,0.7; raycalc -q box o=0.1,0.1,0.4 d=1,3,0.4 min=0,-1.1,0.3 max=1.1,0.7,0.7
~ t_at_max = (0.7 - 0.1)/3 = 1/5 = 0.2
~ t_at_min = (0.3 - 0.4)/0.4 = -1/4 = -0.25   t_at_max = (0.7 - 0.4)/0.4 = 3/4 = 0.75
~ p2 = (3/10, 7/10, 12/25) = (0.3, 0.7, 0.48)
~ 0.2 0.3 0.7 0.48
? 0

# AB = (1,0), AC = (0,1), AP = (0.2,0.3); l2 = (0*0.3 - 1*0.2)/(0*0 - 1*1)
# = 1/5, l3 = (0.2*0 - 0.3*1)/(-1) = 3/10, l1 = 1/2.  It printed
# "(1/5, 3/10) ~ (0.19999999999999998, 0.30000000000000004)".
test exactdec-3.6 barycentric: 1/5 = 0.2, 3/10 = 0.3
$ raycalc --ascii barycentric A=0.1,0.1 B=1.1,0.1 C=0.1,1.1 p=0.3,0.4; raycalc -q barycentric A=0.1,0.1 B=1.1,0.1 C=0.1,1.1 p=0.3,0.4
~ AP = P - A = (1/5, 3/10) = (0.2, 0.3)
~ = -0.2 / (-1) = 1/5 = 0.2
~ inside: l = (0.5, 0.2, 0.3)
~ 0.5 0.2 0.3
? 0

# Sphere c=(0.1,0.2,0) r=0.3: b = -10, c' = 25 - 0.09 = 24.91, disc =
# 100 - 99.64 = 0.36, t = (10 -+ 0.6)/2 = 4.7, 5.3, p = (0.1, 0.2, -0.3)
# (it printed "-0.2999999999999998").
test exactdec-3.7 sphere: p = (0.1, 0.2, -0.3)
$ raycalc --ascii sphere o=0.1,0.2,-5 d=0,0,1 c=0.1,0.2,0 r=0.3
~ 2. discriminant  disc = b^2 - 4*a*c' = 100 - 99.64 = 9/25 = 0.36 > 0
~ t1 = 47/10 = 4.7   t2 = 53/10 = 5.3
~ p1 = (1/10, 1/5, -3/10) = (0.1, 0.2, -0.3)
~ hit: t = 4.7 at (0.1, 0.2, -0.3)
? 0

# Triangle N = AB x AC = (1.2,0,0) x (0,1.3,0) = (0,0,1.56); P = (0.2,0.2,
# 0.5); BC x BP = (-1.2,1.3,0) x (-1,0.2,0) = (0,0,-0.24+1.3) = (0,0,1.06),
# .N = 1.6536 = 2067/1250 (it printed "~ 1.6536000000000002"); l3 =
# 0.24*1.56/1.56^2 = 2/13, nearest double 0.15384615384615385 (repr(2/13);
# the library's was ...383).
test exactdec-3.8 triangle: .N = 2067/1250 = 1.6536, l3 = 2/13 rounded once
$ raycalc --ascii triangle o=0.2,0.2,5 d=0,0,-1 A=0,0,0.5 B=1.2,0,0.5 C=0,1.3,0.5
~ *N = 2067/1250 = 1.6536  >= 0
~ l3 = (AB x AP)*N / N*N = 2/13 ~ 0.15384615384615385
~ hit: t = 4.5 at (0.2, 0.2, 0.5)
? 0

# --- 4. surds correctly rounded -----------------------------------------

# o=(1,2,-19) d=(0,0,1.1) c=(-2,-2,0) r=8: f = (3,4,-19), a = 1.21,
# b = -41.8, c' = 9 + 16 + 361 - 64 = 322, disc = 1747.24 - 1558.48 =
# 4719/25 = 11^2*39/25; t = (41.8 -+ 11 sqrt(39)/5)/2.42 = (190 -+ 10
# sqrt(39))/11.  (190 - 10 sqrt(39))/11 = 11.59545636509236526741... is
# 3.9e-16 below 11.595456365092366 and 1.39e-15 above the library's
# 11.595456365092364 (python decimal): the text shows the former.  p_z =
# -19 + 1.1 t = -sqrt(39) = -6.244997998398398 (correctly rounded sqrt).
test exactdec-4.1 a surd root correctly rounded, not the library's
$ raycalc --ascii sphere o=1,2,-19 d=0,0,1.1 c=-2,-2,0 r=8
~ 2. discriminant  disc = b^2 - 4*a*c' = 1747.24 - 1558.48 = 4719/25 = 188.76 > 0
~ t1 = (190 - 10*sqrt(39))/11 ~ 11.595456365092366
~ p1 = (1, 2, -sqrt(39)) ~ (1, 2, -6.244997998398398)
~ hit: t = 11.595456365092366 at (1, 2, -6.244997998398398)
? 0

# The unit normals (p - c)/r: p1 - c = (1 + 2, 2 + 2, -sqrt(39)), over 8:
# (3/8, 1/2, -sqrt(39)/8), and sqrt(39)/8 = 0.78062474979979975... rounds
# to 0.7806247497997998 for both (the library printed ...7999 for one).
test exactdec-4.3 a sphere's normals exactly, rounded alike
$ raycalc --ascii sphere o=1,2,-19 d=0,0,1.1 c=-2,-2,0 r=8
~ n^1 = (3/8, 1/2, -sqrt(39)/8) ~ (0.375, 0.5, -0.7806247497997998)
~ n^2 = (3/8, 1/2, sqrt(39)/8) ~ (0.375, 0.5, 0.7806247497997998)
? 0

# The typed tangent's normal: (p - c)/r = (0, 0.3 - 0.1, 0)/0.2 = (0, 1, 0)
# (it printed 0.9999999999999999, the doubles' 0.19999999999999998/0.2).
test exactdec-4.4 the tangent's normal is (0, 1, 0)
$ raycalc --ascii sphere o=0,0.3,-5 d=0,0,1 c=0,0.1,0 r=0.2
~      n^ = (0, 1, 0)   d*n^ = 0: the ray touches the surface here (tangent)
? 0

test exactdec-4.2 the same in JSON: t is the library's, t_rounded the exact one's
$ raycalc --json sphere o=1,2,-19 d=0,0,1.1 c=-2,-2,0 r=8
~ {"t":11.595456365092364,
~ "t_exact":"(190-10*sqrt(39))/11","point_exact":["1","2","-sqrt(39)"],"t_rounded":11.595456365092366,"point_rounded":[1,2,-6.244997998398398]
? 0

# --- 5. --digits rounds the exact value ---------------------------------

# 5 - sqrt(6) = 2.5505102572168219...: to 3 digits 2.55, to 1 digit 3;
# -sqrt(6) = -2.449489742783178...: -2.45 and -2.
test exactdec-5.1 --digits=3 and 1 on a surd
$ raycalc --ascii --digits=3 sphere o=1,3,-5 d=0,0,1 r=4; raycalc -q --digits=1 sphere o=1,3,-5 d=0,0,1 r=4
~ t1 = 5 - sqrt(6) ~ 2.55
~ hit: t = 2.55 at (1, 3, -2.45)
~ 3 1 3 -2
? 0

# Plane o=0 d=(0,0,8) n=(0,0,1) D=1: t = 1/8 = 0.125 exactly, a tie at 2
# digits: half to even gives 0.12; at 1 digit 0.1.  d = 8: p = (0,0,1).
test exactdec-5.2 --digits: a tie goes to the even digit
$ raycalc -q --digits=2 plane o=0,0,0 d=0,0,8 n=0,0,1 D=1; raycalc -q --digits=1 plane o=0,0,0 d=0,0,8 n=0,0,1 D=1
> 0.12 0 0 1
> 0.1 0 0 1
? 0

# --digits=17 on a rational whose double differs in the 17th digit: t =
# 1/3 = 0.33333333333333333 (seventeen 3s), where the double 1/3 gives
# 0.33333333333333331; JSON's t_rounded the same, t the library's.
test exactdec-5.3 --digits=17 in JSON: t_rounded from the exact 1/3
$ raycalc --json --digits=17 plane o=0,0,0 d=0,0,3 n=0,0,1 D=1
~ "t":0.33333333333333331,
~ "t_rounded":0.33333333333333333,"point_rounded":[0,0,1]
? 0

# --- 6. r^2 as typed ------------------------------------------------------

# Cylinder r = 0.1: the caps' test is against r^2 = 1/100 = 0.01 (the
# double 0.1 squared is 0.010000000000000002).  o=(0.1,0,-5) d=(0,0.1,1):
# (o - c)_perp = (0.1,0,0), d_perp = (0,0.1,0), a = 0.01, b = 0, c' =
# 0.01 - 0.01 = 0: a tangent at t = 0, height s = -5, not in [0, 10]; the
# cap at c is met at t = 5, (0.1, 0.5, 0), distance^2 0.01 + 0.25 = 0.26.
test exactdec-6.1 cylinder caps: r^2 = 0.01
$ raycalc --ascii cylinder o=0.1,0,-5 d=0,0.1,1 r=0.1 h=10
~ kept when the distance^2 from the axis <= r^2 = 0.01
~ cap at c:  t = 5,  |(r(t) - c)_perp|^2 = 13/50 = 0.26  > r^2 no
? 1

# Another method shows the numbers it computes, beside the exact forms:
# Haines' 4 a (r^2 - |l|^2) with r = 0.1, l = 0 is, in its doubles,
# 0.1^2 = 0.010000000000000002 (0.1 is 0.1000000000000000055511; its
# square 0.0100000000000000011102 rounds up) and 4 times that,
# 0.04000000000000001, beside the exact 1/25.  The default method shows
# 1/25 = 0.04 (exactdec-6.3).
test exactdec-6.2 haines: the method's doubles beside the exact 1/25
$ raycalc --ascii --method=haines sphere o=0,0,-5 d=0,0,1 r=0.1
~ disc = 4*a*(r^2 - |l|^2) = 4*1*(0.010000000000000002 - 0) = 1/25 ~ 0.04000000000000001 > 0
? 0

# The default method: b = -10, c' = 25 - 0.01 = 24.99, disc = 100 - 99.96
# = 0.04 = 1/25.
test exactdec-6.3 stable: disc = 1/25 = 0.04
$ raycalc --ascii sphere o=0,0,-5 d=0,0,1 r=0.1
~ disc = b^2 - 4*a*c' = 100 - 99.96 = 1/25 = 0.04 > 0
? 0

# The textbook method on a sphere 1e8 away (README): its b^2 - 4ac'
# cancels to 0 in doubles, a tangent, where the exact discriminant is
# 4e-16 = 1/2500000000000000 (a = 1 + 1e-16, b = -2e8, c' = 1e16 - 1:
# 4e16 - 4(1e16 - 1e-16) = 4e-16).  The method's answer is shown, with
# the note; the default method shows the exercise as typed: t1 = (1e8 -
# 1e-8)/(1 + 1e-16) = 99999999.99999999, p = (t1*1e-8, 0, -1e8 + t1) =
# (0.9999999999999998, 0, -1.9999999999999997e-8) (python fractions).
test exactdec-6.4 textbook shows its own tangent; stable the typed answer
$ raycalc --ascii --method=textbook sphere o=0,0,-1e8 d=1e-8,0,1; raycalc -q sphere o=0,0,-1e8 d=1e-8,0,1
~ = 1/2500000000000000 ~ 0   -> one intersection point (tangent)
~ 99999999.99999999 0.9999999999999998 0 -1.9999999999999997e-8
? 0

# --- 7. agreement only from a complete exact run --------------------------

# exact-7.3's sphere: d_z = 1.(2999 zeros)1 makes a = d.d's denominator
# 10^6000 (19932 bits), past the 16384-bit limit: the exact run stops.
# JSON then gives the reason and claims no agreement (it printed
# "exact_agrees":true beside the fallback); the text says where it
# stopped and nothing about agreeing.
test exactdec-7.1 a fallback claims no agreement, in JSON and text
$ raycalc --json sphere o=0,0,-5 d=0,0,1.$(printf '%03000d' 1) | grep -o -e exact_fallback -e exact_agrees; raycalc sphere o=0,0,-5 d=0,0,1.$(printf '%03000d' 1) | grep -c -e 'stop here' -e disagree
> exact_fallback
> 1
? 0
