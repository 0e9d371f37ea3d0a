# exact.t: exact answers (issue 6).  Every expected string is worked out
# by hand in the comment above it.  Canonical JSON strings (cli/exact.h):
# "p/q", "a+b*sqrt(k)" over one common denominator "(P+Q*sqrt(k))/D",
# "b*sqrt(k)/q" when the rational part is 0; k squarefree.
# Every exercise also checks "exact_agrees":true: the exact value,
# evaluated in long double, agrees with the library's doubles to rounding.

# --- 1. sphere: irrational roots ----------------------------------------

# o=(1,3,-5) d=(0,0,1) r=4: a=1 b=-10 c=1+9+25-16=19, disc=100-76=24
# = 4*6, sqrt(24) = 2 sqrt(6), t = (10 -+ 2 sqrt 6)/2 = 5 -+ sqrt(6);
# p = (1, 3, -5 + t) = (1, 3, -+sqrt(6)).
test exact-1.1 sphere: t = 5 - sqrt(6), square factor pulled out of 24
$ raycalc sphere o=1,3,-5 d=0,0,1 r=4
~ t₁ = 5 − √6 ≈ 2.55051025721682
~ t₂ = 5 + √6 ≈ 7.44948974278317
~ p₁ = (1, 3, -√6) ≈ (1, 3, -2.44948974278317
? 0

test exact-1.2 sphere --ascii writes sqrt(6)
$ raycalc --ascii sphere o=1,3,-5 d=0,0,1 r=4
~ t1 = 5 - sqrt(6) ~ 2.55051025721682
~ p1 = (1, 3, -sqrt(6)) ~
? 0

test exact-1.3 sphere JSON exact steps, t_exact, point_exact, agreement
$ raycalc --json sphere o=1,3,-5 d=0,0,1 r=4
~ "exact":{"a":"1","b":"-10","c":"19","discriminant":"24","case":"two","t":["5-sqrt(6)","5+sqrt(6)"]}
~ "t_exact":"5-sqrt(6)","point_exact":["1","3","-sqrt(6)"],"point":
~ "t_exact":"5+sqrt(6)","point_exact":["1","3","sqrt(6)"]
~ "exact_agrees":true
? 0

# Circle o=(0,0) d=(1,1) r=1: a=2 b=0 c=-1, disc=0+8=8, sqrt(8)=2 sqrt(2),
# t = -+2 sqrt(2)/4 = -+sqrt(2)/2; p = t*(1,1).
test exact-1.4 circle: disc 8 = 4*2, t = -+sqrt(2)/2 (2D)
$ raycalc --json sphere o=0,0 d=1,1
~ "discriminant":"8"
~ "t_exact":"-sqrt(2)/2","point_exact":["-sqrt(2)/2","-sqrt(2)/2"]
~ "t_exact":"sqrt(2)/2","point_exact":["sqrt(2)/2","sqrt(2)/2"]
~ "exact_agrees":true
? 0

# o=(-1,-1,0) d=(1,0,0) r=2: f=o, a=1 b=-2 c=2-4=-2, disc=4+8=12=4*3,
# t = (2 -+ 2 sqrt 3)/2 = 1 -+ sqrt(3); p = (t-1, -1, 0) = (-+sqrt 3, -1, 0).
test exact-1.5 sphere from inside: t = 1 - sqrt(3) < 0, 1 + sqrt(3)
$ raycalc --json sphere o=-1,-1,0 d=1,0,0 r=2
~ "t_exact":"1-sqrt(3)","point_exact":["-sqrt(3)","-1","0"]
~ "t_exact":"1+sqrt(3)","point_exact":["sqrt(3)","-1","0"]
~ "exact_agrees":true
? 0

# o=(0,0,-5) d=(1,1,7) r=2: a=51 b=-70 c=21, disc=4900-4284=616=4*154,
# 154=2*7*11 squarefree; t = (70 -+ 2 sqrt 154)/102 = (35 -+ sqrt 154)/51;
# z = -5 + 7t = (-255 + 245 -+ 7 sqrt 154)/51 = (-10 -+ 7 sqrt(154))/51.
test exact-1.6 sphere: (35 - sqrt(154))/51, one common denominator
$ raycalc --json sphere o=0,0,-5 d=1,1,7 r=2
~ "t_exact":"(35-sqrt(154))/51","point_exact":["(35-sqrt(154))/51","(35-sqrt(154))/51","(-10-7*sqrt(154))/51"]
~ "exact_agrees":true
? 0

# --- 2. sphere: rational roots, zero and negative discriminants ---------

# r=0.5 = 1/2: c = 25 - 1/4 = 99/4, disc = 100 - 99 = 1, t = (10 -+ 1)/2
# = 9/2, 11/2.
test exact-2.1 decimal radius: c = 99/4, perfect-square disc, t = 9/2
$ raycalc sphere o=0,0,-5 d=0,0,1 r=0.5
~ c′ = |o − c|² − r²   = 99/4 = 24.75
~ t₁ = 9/2 = 4.5   t₂ = 11/2 = 5.5
? 0

# o=(1,0,-5): c = 1 + 25 - 1 = 25, disc = 100 - 100 = 0: tangent, t = 5.
test exact-2.2 tangent decided exactly: disc 0, t = 5
$ raycalc --json sphere o=1,0,-5 d=0,0,1
~ "exact":{"a":"1","b":"-10","c":"25","discriminant":"0","case":"one","t":["5"]}
~ "t_exact":"5","point_exact":["1","0","0"]
~ "exact_agrees":true
? 0

# o=(2,0,-5): c = 4 + 25 - 1 = 28, disc = 100 - 112 = -12 < 0: none.
test exact-2.3 negative discriminant -12
$ raycalc --json sphere o=2,0,-5 d=0,0,1
~ "exact":{"a":"1","b":"-10","c":"28","discriminant":"-12","case":"none"}
~ "exact_agrees":true
? 1

# d = (0,0,1/3): a = 1/9, b = 2*(-5/3) = -10/3, c = 24, disc = 100/9 -
# 96/9 = 4/9, t = (10/3 -+ 2/3)/(2/9) = 12, 18.
test exact-2.4 fraction input 1/3: a = 1/9, disc = 4/9, t = 12
$ raycalc --json sphere o=0,0,-5 d=0,0,1/3
~ "exact":{"a":"1/9","b":"-10/3","c":"24","discriminant":"4/9","case":"two","t":["12","18"]}
~ "t_exact":"12","point_exact":["0","0","-1"]
~ "exact_agrees":true
? 0

# --- 3. plane -------------------------------------------------------------

# n=(0,0,1) D=3, o=0, d=(1,2,2): num=3, den=2, t=3/2, p=(3/2,3,3).
test exact-3.1 plane: t = 3/2 = 1.5
$ raycalc plane o=0,0,0 d=1,2,2 n=0,0,1 D=3
~ t = 3 / 2 = 3/2 = 1.5
~ p = (3/2, 3, 3) = (1.5, 3, 3)
? 0

# d = (0,0,1e-3): den = 1/1000, t = 1/(1/1000) = 1000.
test exact-3.2 1e-3 is 1/1000
$ raycalc --json plane o=0,0,0 d=0,0,1e-3 n=0,0,1 D=1
~ "denominator":"1/1000"
~ "t_exact":"1000","point_exact":["0","0","1"]
~ "exact_agrees":true
? 0

# 2D line n=(1,1) D=1/2, o=(0,0), d=(1,2): den 3, t = 1/6, p = (1/6, 1/3).
test exact-3.3 line (2D): t = 1/6
$ raycalc --json plane o=0,0 d=1,2 n=1,1 D=1/2
~ "t_exact":"1/6","point_exact":["1/6","1/3"]
~ "exact_agrees":true
? 0

# --- 4. triangle and barycentric -------------------------------------------

# A=0 B=(1,0,0) C=(0,1,0), o=(1/4,1/4,-1) d=(0,0,1): N=(0,0,1), D=0,
# num = 1, den = 1, t = 1, P = (1/4,1/4,0); lambda = (1/2, 1/4, 1/4).
test exact-4.1 triangle: lambda = (1/2, 1/4, 1/4)
$ raycalc --json triangle o=0.25,0.25,-1 d=0,0,1 A=0,0,0 B=1,0,0 C=0,1,0
~ "barycentric_exact":["1/2","1/4","1/4"]
~ "t_exact":"1","point_exact":["1/4","1/4","0"]
~ "exact_agrees":true
? 0

# A=(1,0,0) B=(0,1,0) C=(0,0,1), o=0 d=(1,1,2): N=(1,1,1), D=1, den=4,
# t=1/4, P=(1/4,1/4,1/2); dots: AB x AP = (1/2,1/2,1/2) -> 3/2, 3/4, 3/4;
# N.N = 3: lambda = (1/4, 1/4, 1/2).
test exact-4.2 triangle steps exact
$ raycalc triangle o=0,0,0 d=1,1,2 A=1,0,0 B=0,1,0 C=0,0,1
~ t = 1/4 = 0.25
~ ·N = 3/2 = 1.5  ≥ 0
~ λ₁ = (BC × BP)·N / N·N = 1/4 = 0.25
? 0

# P off the plane: A=0 B=(4,0,0) C=(0,4,1) P=(1,1,3): N = AB x AC =
# (0,-4,16), N.N = 272, AP.N = -4+48 = 44, distance 44/sqrt(272) =
# 44/(4 sqrt 17) = 11/sqrt(17) = 11 sqrt(17)/17; lambda2 = 68/272 = 1/4,
# lambda3 = 112/272 = 7/17, lambda1 = 1 - 1/4 - 7/17 = 23/68.
test exact-4.3 barycentric 3D: distance 11*sqrt(17)/17
$ raycalc --json barycentric A=0,0,0 B=4,0,0 C=0,4,1 p=1,1,3
~ "barycentric_exact":["23/68","1/4","7/17"]
~ "distance":"11*sqrt(17)/17"
~ "exact_agrees":true
? 0

# 2D: A=0 B=(4,0) C=(0,4) P=(1,2): lambda = (1/4, 1/4, 1/2).
test exact-4.4 barycentric 2D
$ raycalc --json barycentric A=0,0 B=4,0 C=0,4 p=1,2
~ "barycentric_exact":["1/4","1/4","1/2"]
~ "exact_agrees":true
? 0

# --- 5. box ---------------------------------------------------------------

# o=(3,1/2,3/2) d=(-3,0,0), box [0,2]^3: x: (0-3)/-3 = 1, (2-3)/-3 = 1/3,
# swapped: near 1/3, far 1; y, z all of t. t_min = 1/3, p = (2,1/2,3/2).
test exact-5.1 box: t_min = 1/3 exactly
$ raycalc --json box o=3,0.5,1.5 d=-3,0,0 min=0,0,0 max=2,2,2
~ "exact":{"slabs":[{"t_at_min":"1","t_at_max":"1/3","t_near":"1/3","t_far":"1"},{"t_near":"-inf","t_far":"inf"},
~ "t_exact":"1/3","point_exact":["2","1/2","3/2"]
~ "exact_agrees":true
? 0

test exact-5.2 box derivation shows 1/3
$ raycalc box o=3,0.5,1.5 d=-3,0,0 min=0,0,0 max=2,2,2
~ t_min = max(t_near) = 1/3 ≈ 0.3333333333333333 (x)
? 0

# Rectangle [0,1]^2, o=(-1,1/3) d=(3,1): x: 1/3, 2/3; y: -1/3, 2/3:
# t_min = 1/3, t_max = 2/3, p = (0, 2/3), (1, 1).
test exact-5.3 rectangle (2D)
$ raycalc --json box o=-1,1/3 d=3,1 min=0,0 max=1,1
~ "t_exact":"1/3","point_exact":["0","2/3"]
~ "t_exact":"2/3","point_exact":["1","1"]
~ "exact_agrees":true
? 0

# --- 6. cylinder ------------------------------------------------------------

# Axis (0,1,1), |w|^2 = 2, o=(-5,0,1) d=(1,0,0) r=2 h=1: f.w = 1,
# f_perp = (-5,-1/2,1/2), d_perp = d, a=1 b=-10 c=25+1/2-4=43/2,
# disc = 100-86 = 14, t = 5 -+ sqrt(14)/2 = (10 -+ sqrt 14)/2;
# heights s = f.w/|w| = 1/sqrt 2 = sqrt(2)/2 (d.w = 0).
test exact-6.1 cylinder with a non-unit axis: rational coefficients
$ raycalc --json cylinder o=-5,0,1 d=1,0,0 r=2 axis=0,1,1 h=1
~ "exact":{"a":"1","b":"-10","c":"43/2","discriminant":"14","case":"two","t":["(10-sqrt(14))/2","(10+sqrt(14))/2"],"perp":["-5","-1/2","1/2"],"dw":"0","fw":"sqrt(2)/2","s":["sqrt(2)/2","sqrt(2)/2"]}
~ "t_exact":"(10-sqrt(14))/2","point_exact":["-sqrt(14)/2","0","1"]
~ "exact_agrees":true
? 0

# z axis, o=(-5,0,1) d=(1,0,1/2) r=2 h=4: a=1 b=-10 c=21, disc=16, t=3,7;
# s = 1 + t/2 = 5/2, 9/2; caps t = -2 and 6; the hits 3 and 6.
test exact-6.2 finite cylinder, heights and caps exact
$ raycalc cylinder o=-5,0,1 d=1,0,0.5 r=2 h=4
~ t₁ = 3:  s = 5/2 = 2.5  ∈ [0, h] ✓
~ cap at c + h·ŵ:  t = 6,  |(r(t) − c)⊥|² = 1  ≤ r² ✓
~ p₁ = (-2, 0, 5/2) = (-2, 0, 2.5)
? 0

# Axis (0,1,1), d=(1,0,1), r=4, h=3: a = 3/2, b = -10, c = 9, disc =
# 100-54 = 46 irrational, and s = t (d.w)/|w| = t/sqrt(2) mixes sqrt(46)
# with sqrt(2): the heights fall back to floating point.
test exact-6.3 heights that need two radicals fall back, one note line
$ raycalc cylinder o=-5,0,0 d=1,0,1 r=4 axis=0,1,1 h=3
~ note: exact values stop here: the heights along the axis need sqrt(|axis|^2) beside sqrt(D)
~ a = d⊥·d⊥              = 3/2 = 1.5
? 0

test exact-6.4 --exact refuses the fallback
$ raycalc --exact cylinder o=-5,0,0 d=1,0,1 r=4 axis=0,1,1 h=3
!~ raycalc: --exact: the heights along the axis need
? 2

# --- 7. overflow, --exact, --no-exact ---------------------------------------

# d.n = (123456789123456789/987654321987654323)(987654321987654321/
# 123456789123456787): the numerator and denominator have no common
# factor to cancel and are ~1.2e35 > 2^63.
test exact-7.1 --exact: overflow is exit 2, nothing on stdout
$ raycalc --exact plane o=0,0,0 d=0,0,123456789123456789/987654321987654323 n=0,0,987654321987654321/123456789123456787 D=1
!~ raycalc: --exact: the numbers outgrow 64-bit integers
? 2

test exact-7.2 --exact --json: overflow is exit 2, nothing on stdout
$ raycalc --exact --json plane o=0,0,0 d=0,0,123456789123456789/987654321987654323 n=0,0,987654321987654321/123456789123456787 D=1
!~ raycalc: --exact:
? 2

test exact-7.3 automatic: one note line, the derivation goes on
$ raycalc plane o=0,0,0 d=0,0,123456789123456789/987654321987654323 n=0,0,987654321987654321/123456789123456787 D=1
~ note: exact values stop here: the numbers outgrow 64-bit integers; the derivation goes on in floating point
~ hit: t = 
? 0

test exact-7.4 automatic JSON: exact_fallback
$ raycalc --json plane o=0,0,0 d=0,0,123456789123456789/987654321987654323 n=0,0,987654321987654321/123456789123456787 D=1
~ "exact_fallback":"the numbers outgrow 64-bit integers"
? 0

test exact-7.5 an input too long for 64 bits
$ raycalc --exact sphere o=0,0,-5.00000000000000000000001 d=0,0,1
!~ raycalc: --exact: o=0,0,-5.00000000000000000000001: does not fit 64-bit integers
? 2

test exact-7.6 --exact succeeds when everything is exact
$ raycalc --exact sphere o=1,3,-5 d=0,0,1 r=4 | grep -c '5 − √6'
> 1
? 0

test exact-7.7 --no-exact: the plain derivation
$ raycalc --no-exact sphere o=1,3,-5 d=0,0,1 r=4 | grep -c '√6'
> 0
? 1

test exact-7.8 --no-exact JSON has no exact keys
$ raycalc --no-exact --json sphere o=1,3,-5 d=0,0,1 r=4 | grep -c 'exact'
> 0
? 1

# --- 8. agreement of the exact values with the doubles -----------------------

# A huge radicand: disc = b^2 - 4c with o=(0,0,-1000003), c = 10^12+... ;
# here d=(0,0,1), r=1000000: c = 1000003^2 - 10^12 = 6000009, b = -2000006,
# disc = 4*10^12, t = 1000003 -+ 1000000 = 3, 2000003.
test exact-8.1 large integers stay exact
$ raycalc --json sphere o=0,0,-1000003 d=0,0,1 r=1000000
~ "t_exact":"3"
~ "t_exact":"2000003"
~ "exact_agrees":true
? 0

test exact-8.2 textbook method agrees too on a tame exercise
$ raycalc --json --method=textbook sphere o=1,3,-5 d=0,0,1 r=4
~ "exact_agrees":true
? 0

test exact-8.3 --ascii output stays ASCII with exact forms
$ raycalc --ascii triangle o=0,0,0 d=1,1,2 A=1,0,0 B=0,1,0 C=0,0,1 | LC_ALL=C grep -c "$(printf '[\200-\377]')"
> 0
? 1
