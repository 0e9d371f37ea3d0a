# circle.t: the sphere primitive in 2D (a circle); brief prints "t x y".
# a = d.d, b = 2 d.(o - c), c' = |o - c|^2 - r^2, t = (-b -+ sqrt(disc))/2a.

# Man page example: o=(-6,4) d=(2,0) c=(1,1) r=5: f=(-7,3), a=4,
# b=2*(2*-7)=-28, c'=49+9-25=33, disc=784-528=256, t=(28-+16)/8 = 1.5, 5.5;
# p = (-6+3, 4) = (-3,4); |(-4,3)| = 5.
test circle-1.1 two hits
$ raycalc -q sphere o=-6,4 d=2,0 c=1,1 r=5
> 1.5 -3 4
? 0

# Default centre (0,0) and r=1 in 2D: o=(-2,0) d=(1,0): a=1 b=-4 c'=3,
# disc=4, t = 1, 3; p = (-1,0).
test circle-1.2 default centre and radius in 2D
$ raycalc -q sphere o=-2,0 d=1,0
> 1 -1 0
? 0

# Vectors in parentheses: same as 1.2.
test circle-1.3 vectors in parentheses
$ raycalc -q sphere 'o=(-2,0)' 'd=(1,0)' 'c=(0,0)'
> 1 -1 0
? 0

# Inside: o=0 d=(0,1) r=2: a=1 b=0 c'=-4, disc=16, t = -2, 2; p = (0,2).
test circle-2.1 origin inside: exit point
$ raycalc -q sphere o=0,0 d=0,1 r=2
> 2 0 2
? 0

# Behind: o=(3,0) d=(1,0): b=6 c'=8, disc=4, t = -4, -2.
test circle-3.1 behind the origin
$ raycalc -q sphere o=3,0 d=1,0
? 1

# Tangent: o=(-3,1) d=(1,0): a=1 b=-6 c'=9+1-1=9, disc=0, t=3; p = (0,1).
test circle-4.1 tangent
$ raycalc -q sphere o=-3,1 d=1,0
> 3 0 1
? 0

# Miss: o=(-3,2) d=(1,0): c'=9+4-1=12, disc=36-48=-12.
test circle-5.1 miss
$ raycalc -q sphere o=-3,2 d=1,0
? 1

# JSON of 1.2: dimension 2, 2D points and normals (p - c)/r = (-1,0) and
# (1,0) at t = 1 and 3.
test circle-6.1 json: dimension 2 and 2D vectors
$ raycalc --json sphere o=-2,0 d=1,0
~ "primitive":"sphere"
~ "dimension":2
~ "hit":true
~ "point":[-1,0]
~ "normal":[-1,0]
~ "point":[1,0]
~ "normal":[1,0]
~ "a":1
~ "b":-4
~ "c":3
~ "discriminant":4
~ "case":"two"
? 0

# Derivation of the man example: verdict with a 2D point.
test circle-7.1 derivation: hit line with a 2D point
$ raycalc --ascii sphere o=-6,4 d=2,0 c=1,1 r=5
~ hit: t = 1.5 at (-3, 4)
? 0
