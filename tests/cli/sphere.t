# sphere.t: ray-sphere in 3D.  Every expected value is derived by hand:
# a = d.d, b = 2 d.(o - c), c' = |o - c|^2 - r^2, disc = b^2 - 4ac',
# t1,2 = (-b -+ sqrt(disc)) / 2a; the hit is the smallest t >= 0; the
# brief point is o + t*d (exact for these dyadic numbers).

# --- 1. two intersections, both in front -----------------------------

# o=(0,0,-5) d=(0,0,1), unit sphere at 0: a=1 b=-10 c'=24, disc=100-96=4,
# t=(10-+2)/2 = 4, 6; p1 = (0,0,-1).
test sphere-1.1 two hits, nearest is t1
$ raycalc --brief sphere o=0,0,-5 d=0,0,1
> 4 0 0 -1
? 0

# Same exercise with the long aliases and the defaults spelled out.
test sphere-1.2 long aliases origin direction center radius
$ raycalc --brief sphere origin=0,0,-5 direction=0,0,1 center=0,0,0 radius=1
> 4 0 0 -1
? 0

# -q is --brief.
test sphere-1.3 -q
$ raycalc -q sphere o=0,0,-5 d=0,0,1
> 4 0 0 -1
? 0

# Non-unit direction: d=(0,0,2): a=4 b=2*(2*-5)=-20 c'=24, disc=400-384=16,
# t=(20-+4)/8 = 2, 3; p = (0,0,-5)+2*(0,0,2) = (0,0,-1).
test sphere-1.4 non-unit direction
$ raycalc -q sphere o=0,0,-5 d=0,0,2
> 2 0 0 -1
? 0

# Offset centre: c=(1,2,3) r=2, o=(1,2,-10) d=(0,0,1): f=o-c=(0,0,-13),
# a=1 b=-26 c'=169-4=165, disc=676-660=16, t=(26-+4)/2 = 11, 15;
# p = (1,2,1).
test sphere-1.5 offset centre and radius 2
$ raycalc -q sphere o=1,2,-10 d=0,0,1 c=1,2,3 r=2
> 11 1 2 1
? 0

# Off-axis ray: r=5, o=(-10,3,0) d=(1,0,0): a=1 b=-20 c'=100+9-25=84,
# disc=400-336=64, t=(20-+8)/2 = 6, 14; p = (-4,3,0) (3-4-5 triangle).
test sphere-1.6 off-axis ray
$ raycalc -q sphere o=-10,3,0 d=1,0,0 r=5
> 6 -4 3 0
? 0

# Oblique direction d=(1,2,2) (|d|=3), c=(3,6,6) r=3, o=0: f=(-3,-6,-6),
# a=9 b=2*(-3-12-12)=-54 c'=81-9=72, disc=2916-2592=324=18^2,
# t=(54-+18)/18 = 2, 4; p = 2d = (2,4,4); |p-c| = |(-1,-2,-2)| = 3.
test sphere-1.7 oblique direction
$ raycalc -q sphere o=0,0,0 d=1,2,2 c=3,6,6 r=3
> 2 2 4 4
? 0

# Fractional radius r=0.5: a=1 b=-10 c'=25-0.25=24.75, disc=100-99=1,
# t=(10-+1)/2 = 4.5, 5.5; p = (0,0,-0.5).
test sphere-1.8 radius 0.5
$ raycalc -q sphere o=0,0,-5 d=0,0,1 r=0.5
> 4.5 0 0 -0.5
? 0

# --- 2. origin inside: the exit point is the hit ---------------------

# o=0 d=(0,0,2) r=3: a=4 b=0 c'=-9, disc=144, t=-+12/8 = -1.5, 1.5;
# p = 1.5*(0,0,2) = (0,0,3).
test sphere-2.1 origin at the centre
$ raycalc -q sphere o=0,0,0 d=0,0,2 r=3
> 1.5 0 0 3
? 0

# o=(0,0,0.5) d=(0,0,1): a=1 b=1 c'=0.25-1=-0.75, disc=1+3=4,
# t=(-1-+2)/2 = -1.5, 0.5; p = (0,0,1).
test sphere-2.2 origin inside off centre
$ raycalc -q sphere o=0,0,0.5 d=0,0,1
> 0.5 0 0 1
? 0

# --- 3. behind the origin --------------------------------------------

# o=(0,0,5) d=(0,0,1): a=1 b=10 c'=24, disc=4, t = -6, -4: both behind.
test sphere-3.1 both roots behind: nothing printed, status 1
$ raycalc -q sphere o=0,0,5 d=0,0,1
? 1

# --- 4. tangent ------------------------------------------------------

# o=(1,0,-5) d=(0,0,1): a=1 b=-10 c'=1+25-1=25, disc=100-100=0, t=5;
# p = (1,0,0).
test sphere-4.1 tangent ray touches at one point
$ raycalc -q sphere o=1,0,-5 d=0,0,1
> 5 1 0 0
? 0

# A tangent point behind the origin: o=(1,0,5) d=(0,0,1): b=10 c'=25,
# disc=0, t=-5 < 0: miss.
test sphere-4.2 tangent behind the origin
$ raycalc -q sphere o=1,0,5 d=0,0,1
? 1

# --- 5. miss ---------------------------------------------------------

# o=(2,0,-5) d=(0,0,1): c'=4+25-1=28, disc=100-112=-12 < 0.
test sphere-5.1 negative discriminant: miss
$ raycalc -q sphere o=2,0,-5 d=0,0,1
? 1

# --- 6. origin on the surface ----------------------------------------

# o=(0,0,-1) d=(0,0,1): a=1 b=-2 c'=0, disc=4, t = 0, 2: t=0 counts.
test sphere-6.1 origin on the surface, entering: t = 0
$ raycalc -q sphere o=0,0,-1 d=0,0,1
> 0 0 0 -1
? 0

# o=(0,0,1) d=(0,0,1): b=2 c'=0, t = -2, 0: the hit is t=0.
test sphere-6.2 origin on the surface, leaving: t = 0
$ raycalc -q sphere o=0,0,1 d=0,0,1
> 0 0 0 1
? 0

# --- 7. large numbers ------------------------------------------------

# r=1e21 (exact: 5^21 < 2^53), o=(0,0,-2e21): f=-2e21, a=1, b=-4e21,
# c'=4e42-1e42=3e42, disc=16e42-12e42=4e42, sqrt=2e21, t=(4e21-+2e21)/2 =
# 1e21, 3e21; p_z = -2e21+1e21 = -1e21.  Printed as 1e21 (exponent form
# from 1e21 up).
test sphere-7.1 radius 1e21
$ raycalc -q sphere o=0,0,-2e21 d=0,0,1 r=1e21
> 1e21 0 0 -1e21
? 0

# Tiny sphere, all powers of two: r=2^-30, o=(0,0,-2^-29) d=(0,0,1):
# roots -2^-29 -+ ... = 2^-29 - 2^-30 = 2^-30 and 3*2^-30;
# t1 = 2^-30 = 9.313225746154785e-10, p_z = -2^-29 + 2^-30 = -2^-30.
test sphere-7.2 radius 2^-30
$ raycalc -q sphere o=0,0,-1/536870912 d=0,0,1 r=1/1073741824
> 9.313225746154785e-10 0 0 -9.313225746154785e-10
? 0

# --- 8. methods (all exact on this exercise) -------------------------

# textbook: t=(10-+sqrt(4))/2 = 4, 6.
test sphere-8.1 --method=textbook
$ raycalc -q --method=textbook sphere o=0,0,-5 d=0,0,1
> 4 0 0 -1
? 0

# qroots: q = -(b + sign(b) sqrt(disc))/2 = -(-10-2)/2 = 6; t = c'/q = 4,
# q/a = 6.
test sphere-8.2 --method=qroots
$ raycalc -q --method=qroots sphere o=0,0,-5 d=0,0,1
> 4 0 0 -1
? 0

# haines: u = d/|d| = (0,0,1), f = (0,0,-5), f - (f.u)u = 0, disc/4a =
# r^2 - 0 = 1; roots 5 -+ 1 = 4, 6.
test sphere-8.3 --method=haines
$ raycalc -q --method=haines sphere o=0,0,-5 d=0,0,1
> 4 0 0 -1
? 0

test sphere-8.4 --method=stable is the default
$ raycalc -q --method=stable sphere o=0,0,-5 d=0,0,1
> 4 0 0 -1
? 0

# --- 9. the derivation (default output) ------------------------------

# Same exercise as 1.1: two points, the verdict line of raycalc(1).
test sphere-9.1 derivation: two intersection points, hit line
$ raycalc --ascii sphere o=0,0,-5 d=0,0,1
~ two intersection points
~ hit: t = 4 at (0, 0, -1)
? 0

test sphere-9.2 derivation: coefficients a, b, c are printed
$ raycalc --ascii sphere o=0,0,-5 d=0,0,1
~ = 1
~ = -10
~ = 24
? 0

# sphere-5.1: miss, status 1.
test sphere-9.3 derivation: miss
$ raycalc --ascii sphere o=2,0,-5 d=0,0,1
~ miss
? 1

# sphere-3.1: both roots behind: still a miss.
test sphere-9.4 derivation: behind is a miss
$ raycalc --ascii sphere o=0,0,5 d=0,0,1
~ miss
? 1

# sphere-2.1: exit point.
test sphere-9.5 derivation: origin inside, hit at t2
$ raycalc --ascii sphere o=0,0,0 d=0,0,2 r=3
~ hit: t = 1.5 at (0, 0, 3)
? 0
