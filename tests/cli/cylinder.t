# cylinder.t: ray-cylinder (3D only), radius r around the axis through c
# along w (default z axis through 0, r = 1).  f = o - c, v_perp =
# v - (v.w)w/|w|^2; a = d_perp^2, b = 2 d_perp.f_perp, c' = f_perp^2 - r^2.
# With h: the finite cylinder from c to c + h w/|w|, side points count
# when 0 <= (p - c).w/|w| <= h; caps at t = -(f.w)/(d.w) (bottom) and
# (h|w| - f.w)/(d.w) (top), counting when within the radius.

# Man page: o=(0,-3,7) d=(0,2,0): a = 4, b = 2*(-3*2) = -12, c' = 9-1 = 8,
# disc = 144-128 = 16, t = (12-+4)/8 = 1, 2; p = (0,-1,7).
test cylinder-1.1 infinite cylinder, two hits
$ raycalc -q cylinder o=0,-3,7 d=0,2,0
> 1 0 -1 7
? 0

# Man page: c=(0,2,0) axis=(2,0,0) r=1/2, o=(3,2,-4) d=(0,0,1): f=(3,0,-4),
# f_perp = (0,0,-4), d_perp = d; a=1 b=-8 c'=16-0.25=15.75, disc=64-63=1,
# t = (8-+1)/2 = 3.5, 4.5; p = (3,2,-0.5).
test cylinder-1.2 axis along x through (0,2,0), non-unit axis
$ raycalc -q cylinder o=3,2,-4 d=0,0,1 c=0,2,0 axis=2,0,0 r=1/2
> 3.5 3 2 -0.5
? 0

# Aliases center radius.
test cylinder-1.3 aliases center and radius
$ raycalc -q cylinder origin=3,2,-4 direction=0,0,1 center=0,2,0 axis=2,0,0 radius=1/2
> 3.5 3 2 -0.5
? 0

# Oblique ray o=(-5,0,1) d=(1,0,0.5) r=2 infinite: a=1 b=-10 c'=25-4=21,
# disc=100-84=16, t = 3, 7; p = (-2,0,2.5).
test cylinder-1.4 oblique ray
$ raycalc -q cylinder o=-5,0,1 d=1,0,0.5 r=2
> 3 -2 0 2.5
? 0

# Origin inside: o=0 d=(1,0,0) r=2: a=1 b=0 c'=-4, t = -2, 2; (2,0,0).
test cylinder-2.1 origin inside: exit point
$ raycalc -q cylinder o=0,0,0 d=1,0,0 r=2
> 2 2 0 0
? 0

# Behind: o=(5,0,0) d=(1,0,0): b=10 c'=24, disc=4, t = -6, -4.
test cylinder-2.2 behind the origin
$ raycalc -q cylinder o=5,0,0 d=1,0,0
? 1

# Tangent: o=(1,-5,3) d=(0,1,0): a=1 b=-10 c'=1+25-1=25, disc=0, t=5;
# p = (1,0,3).
test cylinder-2.3 tangent
$ raycalc -q cylinder o=1,-5,3 d=0,1,0
> 5 1 0 3
? 0

# Miss: o=(2,-5,3): c' = 4+25-1 = 28, disc = 100-112 < 0.
test cylinder-2.4 miss
$ raycalc -q cylinder o=2,-5,3 d=0,1,0
? 1

# --- 3. parallel to the axis -----------------------------------------
# a = 0: infinite cylinder, parallel, outside the radius: no hit.
test cylinder-3.1 parallel outside the radius, infinite
$ raycalc -q cylinder o=5,0,0 d=0,0,1
? 1

# a = 0 inside the radius: the side is never crossed, no caps: no hit.
test cylinder-3.2 parallel inside the radius, infinite
$ raycalc -q cylinder o=0.5,0,0 d=0,0,1
? 1

# --- 4. finite, capped -----------------------------------------------
# Man page: r=2 h=4, o=(-5,0,1) d=(1,0,0.5): side t = 3 (height 2.5, in)
# and 7 (height 4.5, out); d.w = 0.5: bottom t = -1/0.5 = -2 at (-7,0,0)
# outside the disc, top t = (4-1)/0.5 = 6 at (1,0,4), rho^2 = 1 <= 4.
# Hits 3, 6: answer 3, (-2,0,2.5).
test cylinder-4.1 finite: enters the side, leaves through the top cap
$ raycalc -q cylinder o=-5,0,1 d=1,0,0.5 r=2 h=4
> 3 -2 0 2.5
? 0

# Man page: parallel, o=(1/2,0,10) d=(0,0,-2) r=2 h=4: f.w = 10,
# d.w = -2: top t = (4-10)/-2 = 3 at (0.5,0,4), bottom t = -10/-2 = 5;
# rho^2 = 0.25 <= 4.  Answer 3.
test cylinder-4.2 parallel inside the radius enters through the top cap
$ raycalc -q cylinder o=1/2,0,10 d=0,0,-2 r=2 h=4
> 3 0.5 0 4
? 0

# Parallel outside the radius: o=(3,0,10): rho^2 = 9 > 4 at both caps.
test cylinder-4.3 parallel outside the radius, finite: miss
$ raycalc -q cylinder o=3,0,10 d=0,0,-1 r=2 h=4
? 1

# Inside, across: o=(0,0,2) d=(1,0,0): side t = -2, 2 both at height 2;
# d.w = 0: no caps.  Exit at t = 2, (2,0,2).
test cylinder-4.4 origin inside the finite cylinder, exit through the side
$ raycalc -q cylinder o=0,0,2 d=1,0,0 r=2 h=4
> 2 2 0 2
? 0

# Inside, along the axis: parallel; bottom t = -2/1 = -2, top t =
# (4-2)/1 = 2: exit at (0,0,4).
test cylinder-4.5 origin inside, exit through the top cap
$ raycalc -q cylinder o=0,0,2 d=0,0,1 r=2 h=4
> 2 0 0 4
? 0

# Inside, oblique: o=(0,0,2) d=(1,0,2): side t = -+2 at heights -2 and 6,
# both out; d.w = 2: bottom t = -2/2 = -1 at (-1,0,0), top t = (4-2)/2 = 1
# at (1,0,4), rho^2 = 1: exit at t = 1.
test cylinder-4.6 origin inside, oblique exit through the top cap
$ raycalc -q cylinder o=0,0,2 d=1,0,2 r=2 h=4
> 1 1 0 4
? 0

# Passing above: o=(-5,0,5) d=(1,0,0): side t = 3, 7 at height 5 > 4;
# d.w = 0: no caps.
test cylinder-4.7 passing above the finite cylinder
$ raycalc -q cylinder o=-5,0,5 d=1,0,0 r=2 h=4
? 1

# Entering through the bottom cap from below: o=(1,0,-3) d=(0,0,1) r=2
# h=4: bottom t = 3 at (1,0,0), top t = 7.
test cylinder-4.8 parallel from below: bottom cap
$ raycalc -q cylinder o=1,0,-3 d=0,0,1 r=2 h=4
> 3 1 0 0
? 0

# Offset, non-unit axis, height alias: c=(1,1,1) axis=(0,0,2) h=2 r=1:
# from z=1 to z=3.  o=(1,1,10) d=(0,0,-1): f=(0,0,9), f.w=18, d.w=-2,
# |w|=2: top t = (2*2-18)/-2 = 7 at (1,1,3); bottom t = -18/-2 = 9.
test cylinder-4.9 finite, offset centre, non-unit axis, alias height
$ raycalc -q cylinder o=1,1,10 d=0,0,-1 center=1,1,1 axis=0,0,2 height=2 r=1
> 7 1 1 3
? 0

# --- 5. methods ------------------------------------------------------
# textbook: (12-+4)/8 = 1, 2.
test cylinder-5.1 --method=textbook
$ raycalc -q --method=textbook cylinder o=0,-3,7 d=0,2,0
> 1 0 -1 7
? 0

# qroots: q = -(-12-4)/2 = 8: c'/q = 1, q/a = 2.
test cylinder-5.2 --method=qroots
$ raycalc -q --method=qroots cylinder o=0,-3,7 d=0,2,0
> 1 0 -1 7
? 0

# --- 6. derivation ---------------------------------------------------
test cylinder-6.1 derivation: verdict
$ raycalc --ascii cylinder o=0,-3,7 d=0,2,0
~ two intersection points
~ hit: t = 1 at (0, -1, 7)
? 0

test cylinder-6.2 derivation: parallel to the axis
$ raycalc --ascii cylinder o=5,0,0 d=0,0,1
~ parallel
~ miss
? 1

# --- 7. derivation of the finite cylinder ------------------------------
# Tangent to the side of a finite cylinder: r=1 h=10 on the z axis,
# o=(-5,1,5) d=(1,0,0): (o-c)_perp = (-5,1,0), d.w = 0, a = 1,
# b = 2*(-5) = -10, c' = 25+1-1 = 25, disc = 100-100 = 0: t = 10/2 = 5,
# p = (0,1,5), height s = 5 in [0, 10]; d.w = 0: no cap.  One point, at
# t = 5 (the text once said "t = 50": a placeholder 0 printed after it).
test cylinder-7.1 finite tangent: one point, at t = 5
$ raycalc --ascii cylinder o=-5,1,5 d=1,0,0 h=10
> ray-cylinder   r(t) = o + t*d,  o = (-5, 1, 5),  d = (1, 0, 0),  axis through c = (0, 0, 0) along (0, 0, 1),  r = 1,  h = 10
> 1. insert the ray into |(p - c)_perp|^2 = r^2 (_perp: the part across the axis w^):  a*t^2 + b*t + c' = 0
>      (o - c)_perp = (-5, 1, 0),   d*w^ = 0
>      a = d_perp*d_perp           = 1
>      b = 2*d_perp*(o - c)_perp   = -10
>      c' = |(o - c)_perp|^2 - r^2 = 25
> 2. discriminant  disc = b^2 - 4*a*c' = 100 - 100 = 0   -> one intersection point (tangent)
> 3. t = -b / (2*a)      t = 5
> 4. height along the axis  s = (r(t) - c)*w^, kept when 0 <= s <= h = 10
>      t = 5:  s = 5  in [0, h] ok
> 5. caps: d*w^ = 0, the ray never meets the cap planes
>      the line enters and leaves the solid at t = 5
>      (a single point: the line touches the cylinder)
> 6. point r(t)     p = (0, 1, 5)
> 7. unit normal  n^ = (p - c)_perp/r on the side, -w^ on the cap at c, w^ on the cap at c + h*w^  (outward)
>      n^ = (0, 1, 0)   d*n^ = 0: the ray touches the surface here (tangent), neither entering nor leaving
> hit: t = 5 at (0, 1, 5)
? 0

# cylinder-4.1 in full: r=2 h=4, o=(-5,0,1) d=(1,0,1/2): (o-c)_perp =
# (-5,0,0), d.w = 1/2; a = 1, b = -10, c' = 25-4 = 21, disc = 100-84 =
# 16, t = (10-+4)/2 = 3, 7; heights 1 + t/2 = 5/2 (in) and 9/2 (out).
# Caps: t = -(f.w)/(d.w) = -1/(1/2) = -2 at (-7,0,0), rho^2 = 49 > 4;
# t = (4-1)/(1/2) = 6 at (1,0,4), rho^2 = 1 <= 4.  Enters at 3, leaves
# at 6: p1 = (-2,0,5/2), p2 = (1,0,4).
test cylinder-7.2 finite, side then top cap: enters at 3, leaves at 6
$ raycalc --ascii cylinder o=-5,0,1 d=1,0,1/2 r=2 h=4
> ray-cylinder   r(t) = o + t*d,  o = (-5, 0, 1),  d = (1, 0, 1/2),  axis through c = (0, 0, 0) along (0, 0, 1),  r = 2,  h = 4
> 1. insert the ray into |(p - c)_perp|^2 = r^2 (_perp: the part across the axis w^):  a*t^2 + b*t + c' = 0
>      (o - c)_perp = (-5, 0, 0),   d*w^ = 1/2 = 0.5
>      a = d_perp*d_perp           = 1
>      b = 2*d_perp*(o - c)_perp   = -10
>      c' = |(o - c)_perp|^2 - r^2 = 21
> 2. discriminant  disc = b^2 - 4*a*c' = 100 - 84 = 16 > 0   -> two intersection points
> 3. t1,2 = (-b -+ sqrt(disc)) / (2*a)        t1 = 3   t2 = 7
>      (computed stably: q = -(b + sign(b)*sqrt(disc))/2, t = q/a and c'/q)
> 4. height along the axis  s = (r(t) - c)*w^, kept when 0 <= s <= h = 4
>      t1 = 3:  s = 5/2 = 2.5  in [0, h] ok
>      t2 = 7:  s = 9/2 = 4.5  not in [0, h] no
> 5. caps: t where (r(t) - c)*w^ = 0 and = h, kept when the distance^2 from the axis <= r^2 = 4
>      cap at c:  t = -2,  |(r(t) - c)_perp|^2 = 49  > r^2 no
>      cap at c + h*w^:  t = 6,  |(r(t) - c)_perp|^2 = 1  <= r^2 ok
>      the line enters and leaves the solid at t = 3 and 6
> 6. points r(t)     p1 = (-2, 0, 5/2) = (-2, 0, 2.5)   p2 = (1, 0, 4)
> 7. unit normal  n^ = (p - c)_perp/r on the side, -w^ on the cap at c, w^ on the cap at c + h*w^  (outward)
>      n^1 = (-1, 0, 0)   d*n^ < 0: front face, the ray enters
>      n^2 = (0, 0, 1)   d*n^ > 0: back face, the ray leaves
> note: |d| = 1.118033988749895 != 1: t counts in units of |d|; the distance along the ray is |d|*t = 1.118033988749895*3 = 3.3541019662496847
> hit: t = 3 at (-2, 0, 2.5)
? 0

# Parallel to the axis, inside the radius: r=2 h=4, o=(1/2,0,10)
# d=(0,0,-2): a = 0; caps t = -(f.w)/(d.w) = -10/-2 = 5 at (1/2,0,0) and
# t = (4-10)/-2 = 3 at (1/2,0,4), rho^2 = 1/4 <= 4 at both.  Enters at 3
# through the top cap, leaves at 5 through the bottom one.
test cylinder-7.3 finite, parallel: enters at 3, leaves at 5
$ raycalc --ascii cylinder o=1/2,0,10 d=0,0,-2 r=2 h=4
~ 2. a = 0: the ray is parallel to the axis (so b = 0 too) and the quadratic is just c' = 0: the ray never crosses the side; only the caps can be met
~      cap at c:  t = 5,  |(r(t) - c)_perp|^2 = 1/4 = 0.25  <= r^2 ok
~      cap at c + h*w^:  t = 3,  |(r(t) - c)_perp|^2 = 1/4 = 0.25  <= r^2 ok
~      the line enters and leaves the solid at t = 3 and 5
~ hit: t = 3 at (0.5, 0, 4)
? 0

# --- 8. a ray in the side: its normal ---------------------------------
# The issue's ray: o=(1,0,0) d=(0,0,1), unit cylinder on the z axis:
# d_perp = 0, a = 0 (parallel); (o - c)_perp = (1,0,0), c' = 1 - 1 = 0:
# the line lies in the side, every t is a hit, the one reported is
# t = tmin = 0 at p = o = (1,0,0).  The outward normal there is
# (p - c)_perp / r = (1,0,0)/1 = (1,0,0); it was once printed as [0,0,0].
test cylinder-8.1 a ray in the side: normal (p - c)_perp / r = (1,0,0)
$ raycalc --json cylinder o=1,0,0 d=0,0,1 c=0,0,0 r=1
~ "hit":true,"hits":[{"t":0,"t_err":0,"t_exact":"0","point_exact":["1","0","0"],"t_rounded":0,"point_rounded":[1,0,0],"point":[1,0,0],"normal":[1,0,0],"front":true,"part":"side"}],"steps":{"case":"parallel","a":0,"b":0,"c":0,
~ "exact_agrees":true
? 0

# The same with the textbook formulas and with qroots (exact here: the
# axis is z, so d_perp = (0,0,0) and f_perp = (1,0,0) have no rounding).
test cylinder-8.2 a ray in the side, textbook and qroots: the same normal
$ raycalc --json --method=textbook cylinder o=1,0,0 d=0,0,1; raycalc --json --method=qroots cylinder o=1,0,0 d=0,0,1
~ "hits":[{"t":0,"t_exact":"0","point_exact":["1","0","0"],"t_rounded":0,"point_rounded":[1,0,0],"point":[1,0,0],"normal":[1,0,0],"front":true,"part":"side"}],"steps":{"case":"parallel"
? 0

# interval-5.1's ray with tmin = 3: the hit is at t = 3, p = (1,0,3);
# (p - c)_perp is still (1,0,0), and so is the normal.
test cylinder-8.3 a ray in the side, tmin=3: the normal does not depend on t
$ raycalc --json cylinder o=1,0,0 d=0,0,1 tmin=3
~ "point":[1,0,3],"normal":[1,0,0],"front":true,"part":"side"}]
? 0

# A tilted, non-unit axis w = (3,4,0) (|w| = 5, unit (3/5,4/5,0)),
# r = 25, o = (15,-5,20), d = (-6,-8,0) = -2 w: d_perp = 0, a = 0;
# d.w/|w| = (-18-32)/5 = -10; (o - c).w/|w| = (45-20)/5 = 5, so
# (o - c)_perp = (15,-5,20) - 5 (3/5,4/5,0) = (12,-9,20), whose square
# 144+81+400 = 625 = r^2: c' = 0, the ray lies in the side.  Hit at
# t = 0, p = o; normal (12,-9,20)/25 = (0.48,-0.36,0.8).
test cylinder-8.4 a ray in the side of a tilted cylinder: normal (0.48,-0.36,0.8)
$ raycalc --json cylinder o=15,-5,20 d=-6,-8,0 axis=3,4,0 r=25
~ "point":[15,-5,20],"normal":[0.48,-0.36,0.8],"front":true,"part":"side"}]
~ "case":"parallel"
~ "exact_agrees":true
? 0

# cylinder-8.4 far along the axis, tmin = 1e300: the hit is at t = 1e300,
# p = o + 1e300 d is about (-6e300,-8e300,20), and the normal is still
# (12,-9,20)/25: (p - c)_perp is (o - c)_perp for every t.  Taking it
# from p (p - c less its part along the axis, |p - c| ~ 1e301) loses it
# entirely: the textbook code once printed [0,0,1].  The textbook's f_perp
# comes from the rounded unit axis, within about 5e-16 of (0.48,-0.36,0.8)
# per component (tests/test_lib.c, cyl-1.16.x): with 12 digits, 0.48,
# -0.36 and 0.8 exactly.  Since issue 13 the exact values exist too:
# t = tmin = 10^300 as typed, p = o + t d = (15 - 6*10^300, -5 - 8*10^300,
# 20), the integers written out by python3 (str(15 - 6*10**300), ...).
test cylinder-8.5 a ray in the side, tmin=1e300: the normal stays (0.48,-0.36,0.8)
$ raycalc --json cylinder o=15,-5,20 d=-6,-8,0 axis=3,4,0 r=25 tmin=1e300
~ "hits":[{"t":1e300,"t_err":0,"t_exact":"1000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000","point_exact":[
~ ,20],"normal":[0.48,-0.36,0.8],"front":true,"part":"side"}]
~ "point_exact":["-5999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999985","-8000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000005","20"]
? 0

test cylinder-8.6 a ray in the side, tmin=1e300, textbook: the normal stays (0.48,-0.36,0.8)
$ raycalc --json --digits=12 --method=textbook cylinder o=15,-5,20 d=-6,-8,0 axis=3,4,0 r=25 tmin=1e300
~ "hits":[{"t":1e300,"t_exact":"1000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000","point_exact":[
~ ,20],"normal":[0.48,-0.36,0.8],"front":true,"part":"side"}]
? 0

# The scene's text prints the nearest hit's normal: cylinder-8.1's ray
# and cylinder in a scene, the hit at t = 0, (1,0,0), normal (1,0,0).
test cylinder-8.7 a ray in the side, in a scene: the text shows the normal (1,0,0)
$ printf 'cylinder r=1 name=tube\n' | raycalc --ascii scene - o=1,0,0 d=0,0,1
~ nearest hit: line 1 (tube) cylinder at t = 0, point (1, 0, 0), normal (1, 0, 0)
? 0

# A single exercise's text output has no normal (for no primitive); the
# surface ray's derivation ends at its hit, as in interval-5.1.
test cylinder-8.8 a ray in the side of a tilted cylinder: the derivation
$ raycalc --ascii cylinder o=15,-5,20 d=-6,-8,0 axis=3,4,0 r=25
> ray-cylinder   r(t) = o + t*d,  o = (15, -5, 20),  d = (-6, -8, 0),  axis through c = (0, 0, 0) along (3, 4, 0),  r = 25
> 1. insert the ray into |(p - c)_perp|^2 = r^2 (_perp: the part across the axis w^):  a*t^2 + b*t + c' = 0
>      (o - c)_perp = (12, -9, 20),   d*w^ = -10
>      a = d_perp*d_perp           = 0
>      b = 2*d_perp*(o - c)_perp   = 0
>      c' = |(o - c)_perp|^2 - r^2 = 0
> 2. a = 0: the ray is parallel to the axis (so b = 0 too) and the quadratic is just c' = 0, true for every t: the ray runs along the side and touches the cylinder at every point
>      convention (as for a ray in a plane): it is reported as one hit, the first point of the ray, t = 0
> 3. point r(t)     p = (15, -5, 20)
> 4. unit normal  n^ = (p - c)_perp/r  (outward)
>      n^ = (0.48, -0.36, 0.8)   d*n^ = 0: the ray runs along the surface
> note: |d| = 10 != 1: t counts in units of |d|; the distance along the ray is |d|*t = 10*0 = 0
> hit: t = 0 at (15, -5, 20)
? 0

# A ray parallel to the axis inside the cylinder: f = o - c = (1/2, 0, 0),
# its part across the axis (0, 0, 1) is f itself, so c' = |f_perp|^2 - r^2
# = 1/4 - 1 = -3/4 exactly, while a = |d_perp|^2 = 0 and b = 0.  The
# stable method's JSON once gave "c":0 there (the a = 0 branch of its
# steps left c' unset).
test cylinder-8.9 a ray along the axis inside: the stable steps' c' is -0.75
$ raycalc --json cylinder o=0.5,0,0 d=0,0,1
~ "case":"parallel","a":0,"b":0,"c":-0.75,
? 1

# --- 9. the open cylinder (caps=no) ------------------------------------
# The unit cylinder (axis z through 0, r = 1) with h = 2 and no caps: the
# tube alone.  Its hits are the side roots whose height s = (p - c).w
# lies in [0, 2], each on its own; a cap plane is no hit.

# o=(-5,0,1) d=(1,0,0): a = 1, b = -10, c' = 25 - 1 = 24, disc = 4,
# t = (10 -+ 2)/2 = 4, 6, both at height 1: the same two hits as the
# closed cylinder; the nearest p = (-1,0,1).
test cylinder-9.1 open: across the tube, both side points
$ raycalc -q cylinder o=-5,0,1 d=1,0,0 h=2 caps=no
> 4 -1 0 1
? 0

# o=(0,0,-1) d=(1/2,0,1): d_perp = (1/2,0,0), f_perp = 0: a = 1/4, b = 0,
# c' = -1, disc = 0 + 1 = 1, t = (0 -+ 1)/(1/2) = -2, 2; heights
# s = -1 + t = -3 (out) and 1 (in).  Closed, the bottom cap's plane
# z = 0 at t = 1 is within the radius (x = 1/2) and enters the solid;
# open, the ray goes in through the open end and the hit is the side
# at t = 2, p = (1,0,1).
test cylinder-9.2 closed: in through the bottom cap at t = 1
$ raycalc -q cylinder o=0,0,-1 d=0.5,0,1 h=2
> 1 0.5 0 0
? 0

test cylinder-9.3 open: in through the open end, out through the side at t = 2
$ raycalc -q cylinder o=0,0,-1 d=0.5,0,1 h=2 caps=no
> 2 1 0 1
? 0

test cylinder-9.4 open, textbook method: the same root kept
$ raycalc -q --method=textbook cylinder o=0,0,-1 d=0.5,0,1 h=2 caps=no
> 2 1 0 1
? 0

# 9.3's derivation: the numbers above, the rims' planes not listed
# (there are no caps), and the face: n^ = (1,0,0), d.n^ = 1/2 > 0, the
# back face, where the line leaves the infinite cylinder.  |d| =
# sqrt(5/4) = 1.118033988749895 (to 16 digits), |d|*2 = 2.23606797749979.
test cylinder-9.5 open: the derivation
$ raycalc --ascii cylinder o=0,0,-1 d=0.5,0,1 h=2 caps=no
> ray-cylinder   r(t) = o + t*d,  o = (0, 0, -1),  d = (0.5, 0, 1),  axis through c = (0, 0, 0) along (0, 0, 1),  r = 1,  h = 2,  open: no caps
> 1. insert the ray into |(p - c)_perp|^2 = r^2 (_perp: the part across the axis w^):  a*t^2 + b*t + c' = 0
>      (o - c)_perp = (0, 0, 0),   d*w^ = 1
>      a = d_perp*d_perp           = 1/4 = 0.25
>      b = 2*d_perp*(o - c)_perp   = 0
>      c' = |(o - c)_perp|^2 - r^2 = -1
> 2. discriminant  disc = b^2 - 4*a*c' = 0 - (-1) = 1 > 0   -> two intersection points
> 3. t1,2 = (-b -+ sqrt(disc)) / (2*a)        t1 = -2   t2 = 2
>      (computed stably: q = -(b + sign(b)*sqrt(disc))/2, t = q/a and c'/q)
> 4. height along the axis  s = (r(t) - c)*w^, kept when 0 <= s <= h = 2
>      t1 = -2:  s = -3  not in [0, h] no
>      t2 = 2:  s = 1  in [0, h] ok
> 5. caps: none (caps=no): the hits are the side's roots kept above
> 6. point r(t)     p = (1, 0, 1)
> 7. unit normal  n^ = (p - c)_perp/r  (outward; from inside the tube the ray meets its back face)
>      n^ = (1, 0, 0)   d*n^ > 0: back face, the ray leaves
> note: |d| = 1.118033988749895 != 1: t counts in units of |d|; the distance along the ray is |d|*t = 1.118033988749895*2 = 2.23606797749979
> hit: t = 2 at (1, 0, 1)
? 0

# JSON: "open" beside "h", the side roots with their heights (-3 out, 1
# in), and the rims' planes z = 0 and z = 2 at t = 1 and 3 (x = 1/2 and
# 3/2 there, rho2 = 1/4 and 9/4), neither a hit.
test cylinder-9.6 open: JSON
$ raycalc --json cylinder o=0,0,-1 d=0.5,0,1 h=2 caps=no
~ "finite":true,"h":2,"open":true,"side":[{"t":-2,"s":-3,"ok":false},{"t":2,"s":1,"ok":true}],"caps":[{"t":1,"rho2":0.25,"hit":false},{"t":3,"rho2":2.25,"hit":false}]
? 0

# Parallel inside, o=(1/2,0,-5) d=(0,0,1): a = 0, c' = 1/4 - 1 < 0.
# Closed, the caps at t = 5 and 7; open, nothing to hit.
test cylinder-9.7 open: parallel to the axis inside the tube: a miss
$ raycalc -q cylinder o=0.5,0,-5 d=0,0,1 h=2 caps=no
? 1

# In the wall, o=(1,0,-5) d=(0,0,1): a = 0, c' = 1 - 1 = 0: the ray runs
# in the tube's wall from the rim z = 0 (t = 5) to the rim z = 2 (t = 7).
test cylinder-9.8 open: a ray in the wall meets it from rim to rim
$ raycalc --json cylinder o=1,0,-5 d=0,0,1 h=2 caps=no
~ "hits":[{"t":5,
~ "part":"side"},{"t":7,
? 0

test cylinder-9.9 open, textbook method: the wall's first rim
$ raycalc -q --method=textbook cylinder o=1,0,-5 d=0,0,1 h=2 caps=no
> 5 1 0 0
? 0

# Above the tube, o=(-5,0,3) d=(1,0,0): the roots 4 and 6 are at height 3.
test cylinder-9.10 open: passing above the tube: a miss
$ raycalc -q cylinder o=-5,0,3 d=1,0,0 h=2 caps=no
? 1

test cylinder-9.11 caps=yes is the closed cylinder (9.2's ray)
$ raycalc -q cylinder o=0,0,-1 d=0.5,0,1 h=2 caps=yes
> 1 0.5 0 0
? 0

test cylinder-9.12 caps without h: an error
$ raycalc cylinder o=0,0,0 d=0,0,1 caps=no
! raycalc: caps=no: an infinite cylinder has no caps; give its height h
? 2

test cylinder-9.13 caps takes yes or no
$ raycalc cylinder o=0,0,0 d=1,0,0 h=1 caps=maybe
! raycalc: caps=maybe: expected caps=yes or caps=no
? 2

# Scenes and batch read the same words: 9.3's hit, and 9.7's miss.
test cylinder-9.14 open cylinder in a scene
$ printf 'cylinder h=2 caps=no name=tube\n' | raycalc -q scene - o=0,0,-1 d=0.5,0,1
> 2 1 0 1 tube
? 0

test cylinder-9.15 open cylinder in batch mode
$ printf 'o=0,0,-1 d=0.5,0,1\no=0.5,0,-5 d=0,0,1\n' | raycalc --batch -q cylinder h=2 caps=no
> 2 1 0 1
> miss
? 0
