# barycentric.t: lambda1..3 (for A, B, C) of a point p.  2D: AB = B-A,
# AC = C-A, AP = p-A, den = AC_x AB_y - AC_y AB_x, lambda2 = (AC_x AP_y -
# AC_y AP_x)/den, lambda3 = (AP_x AB_y - AP_y AB_x)/den, lambda1 = 1 -
# lambda2 - lambda3.  3D: lambda_A = (BC x BP).N/N.N etc., N = AB x AC.
# --brief prints "l1 l2 l3" always; status 0 inside (all >= 0), 1 outside.

# Man page: A=(1,1) B=(3,1) C=(1,5) p=(1.5,2): AB=(2,0) AC=(0,4)
# AP=(0.5,1), den = 0*0 - 4*2 = -8, lambda2 = (0*1 - 4*0.5)/-8 = 0.25,
# lambda3 = (0.5*0 - 1*2)/-8 = 0.25, lambda1 = 0.5.
test barycentric-1.1 2D inside
$ raycalc -q barycentric A=1,1 B=3,1 C=1,5 p=3/2,2
> 0.5 0.25 0.25
? 0

test barycentric-1.2 aliases vertexA vertexB vertexC point
$ raycalc -q barycentric vertexA=1,1 vertexB=3,1 vertexC=1,5 point=3/2,2
> 0.5 0.25 0.25
? 0

# Man page: p=(4,3): AP=(3,2), lambda2 = (0*2 - 4*3)/-8 = 1.5,
# lambda3 = (3*0 - 2*2)/-8 = 0.5, lambda1 = -1.  Printed though outside.
test barycentric-1.3 2D outside: printed, status 1
$ raycalc -q barycentric A=1,1 B=3,1 C=1,5 p=4,3
> -1 1.5 0.5
? 1

# Midpoint of AB: p=(2,1), AP=(1,0): lambda2 = (0 - 4)/-8 = 0.5,
# lambda3 = (0 - 0)/-8 = -0 -> printed 0, lambda1 = 0.5.  On an edge:
# inside.
test barycentric-1.4 2D on edge AB (lambda3 = -0 prints as 0)
$ raycalc -q barycentric A=1,1 B=3,1 C=1,5 p=2,1
> 0.5 0.5 0
? 0

# Vertex C: p=(1,5), AP=(0,4): lambda2 = (0 - 0)/-8 = -0, lambda3 =
# (0 - 8)/-8 = 1, lambda1 = 0.
test barycentric-1.5 2D on vertex C
$ raycalc -q barycentric A=1,1 B=3,1 C=1,5 p=1,5
> 0 0 1
? 0

test barycentric-1.6 2D on vertex A
$ raycalc -q barycentric A=1,1 B=3,1 C=1,5 p=1,1
> 1 0 0
? 0

# A=0 B=(4,0) C=(0,4) p=(3,3): den = -16, lambda2 = (0 - 12)/-16 = 0.75,
# lambda3 = (0 - 12)/-16 = 0.75, lambda1 = -0.5: beyond BC.
test barycentric-1.7 2D outside beyond BC
$ raycalc -q barycentric A=0,0 B=4,0 C=0,4 p=3,3
> -0.5 0.75 0.75
? 1

# On the hypotenuse BC: p=(2,2): lambdas 0, 0.5, 0.5.
test barycentric-1.8 2D on edge BC
$ raycalc -q barycentric A=0,0 B=4,0 C=0,4 p=2,2
> 0 0.5 0.5
? 0

# --- 2. 3D -----------------------------------------------------------
# A=0 B=(4,0,0) C=(0,4,0) p=(1,1,0): N=(0,0,16), N.N=256;
# BC=(-4,4,0) BP=(-3,1,0): (BC x BP)_z = -4+12 = 8, .N = 128 -> 0.5;
# CA=(0,-4,0) CP=(1,-3,0): z = 4 -> 0.25; AB x AP: z = 4 -> 0.25.
test barycentric-2.1 3D inside
$ raycalc -q barycentric A=0,0,0 B=4,0,0 C=0,4,0 p=1,1,0
> 0.5 0.25 0.25
? 0

# p=(1,1,3) off the plane: the lambdas of its projection (1,1,0).
# BP=(-3,1,3): BC x BP = (12,12,8), .N = 128: same.
test barycentric-2.2 3D point off the plane: projection
$ raycalc -q barycentric A=0,0,0 B=4,0,0 C=0,4,0 p=1,1,3
> 0.5 0.25 0.25
? 0

# Tilted: A=(1,0,0) B=(0,1,0) C=(0,0,1) p=(0.25,0.25,0.5): N=(1,1,1),
# N.N=3; dots (BC x BP).N = 0.75, (CA x CP).N = 0.75, (AB x AP).N = 1.5.
test barycentric-2.3 3D tilted triangle
$ raycalc -q barycentric A=1,0,0 B=0,1,0 C=0,0,1 p=0.25,0.25,0.5
> 0.25 0.25 0.5
? 0

# 3D outside: p=(3,3,0): BP=(-1,3,0), (BC x BP)_z = -12+4 = -8 -> -0.5.
test barycentric-2.4 3D outside
$ raycalc -q barycentric A=0,0,0 B=4,0,0 C=0,4,0 p=3,3,0
> -0.5 0.75 0.75
? 1

# 3D on edge AB: p=(2,0,0): AB x AP = 0 -> lambda3 = 0; 0.5, 0.5.
test barycentric-2.5 3D on an edge
$ raycalc -q barycentric A=0,0,0 B=4,0,0 C=0,4,0 p=2,0,0
> 0.5 0.5 0
? 0

# Vertical triangle in the xz plane (the 2D xy formulas would divide by
# 0 here): A=0 B=(2,0,0) C=(0,0,2), N = (0,-4,0), N.N = 16;
# p=(0.5,0,0.5): AB x AP = (0,-1,0), .N = 4 -> lambda3 = 0.25;
# CA=(0,0,-2) CP=(0.5,0,-1.5): CA x CP = (0,-1,0) -> lambda2 = 0.25;
# lambda1 = 0.5.
test barycentric-2.6 3D triangle in the xz plane
$ raycalc -q barycentric A=0,0,0 B=2,0,0 C=0,0,2 p=0.5,0,0.5
> 0.5 0.25 0.25
? 0

test barycentric-2.7 3D vertex B
$ raycalc -q barycentric A=0,0,0 B=4,0,0 C=0,4,0 p=4,0,0
> 0 1 0
? 0

# --- 3. derivation ---------------------------------------------------
test barycentric-3.1 derivation: the lambdas appear, status 0
$ raycalc --ascii barycentric A=1,1 B=3,1 C=1,5 p=3/2,2
~ 0.25
~ -8
? 0

test barycentric-3.2 derivation: outside, status 1
$ raycalc --ascii barycentric A=1,1 B=3,1 C=1,5 p=4,3
~ 1.5
~ outside
? 1
