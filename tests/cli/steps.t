# steps.t: the derivation as a student reads it (issue 12, items 4 and 7):
# the unit normal and the face at each hit, the λs of a triangle miss and
# the edge that failed, "on edge" / "at vertex", the input echoed as
# typed, the note on a direction that is not a unit vector, c′ for the
# constant term, the cylinder-surface convention and the "=" column
# under --ascii.  Every expected line is derived by hand in the comment
# above its test.  A pipeline's status is that of its last command (the
# exit statuses of misses are pinned in the per-primitive files).

# --- 1. the unit normal at each hit, and the face ---------------------

# The whole ASCII derivation of the notes' first exercise, o=(0,0,-5),
# d=(0,0,1), the unit sphere: a = d.d = 1, b = 2 d.(o-c) = -10,
# c' = |o-c|^2 - r^2 = 25 - 1 = 24 (c' is the constant term, c the
# centre), disc = 100 - 96 = 4, t = (10 -+ 2)/2 = 4, 6, p = (0,0,-1),
# (0,0,1).  The normals (p - c)/r are (0,0,-1) and (0,0,1); d.n = -1 < 0
# at t1 (the ray enters, front face), +1 > 0 at t2 (it leaves).  The
# labels of step 1 end at column 21 (as in UTF-8), so every "=" is in
# column 22: "c' = |o - c|^2 - r^2" is 20 characters.  |d| = 1: no note.
test steps-1.1 sphere: the whole ASCII derivation, with the normals
$ raycalc --ascii sphere o=0,0,-5 d=0,0,1
> ray-sphere   r(t) = o + t*d,  o = (0, 0, -5),  d = (0, 0, 1),  c = (0, 0, 0),  r = 1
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
> hit: t = 4 at (0, 0, -1)
? 0

# The same in UTF-8: c′, and the "=" of step 1 in the same column 22
# ("c′ = |o − c|² − r²" is 18 characters wide, then 3 blanks).
test steps-1.2 sphere: UTF-8, c′ and the = column
$ LC_ALL=C.UTF-8 raycalc sphere o=0,0,-5 d=0,0,1 | sed -n '2,5p;10,12p'
> 1. insert the ray into |p − c|² = r²:  a·t² + b·t + c′ = 0
>      a = d·d              = 1
>      b = 2·d·(o − c)      = -10
>      c′ = |o − c|² − r²   = 24
> 5. unit normal  n̂ = (p − c)/r  (outward)
>      n̂₁ = (0, 0, -1)   d·n̂ < 0: front face, the ray enters
>      n̂₂ = (0, 0, 1)   d·n̂ > 0: back face, the ray leaves
? 0

# Origin inside: o=0, d=(1,0,0), r=2: a=1 b=0 c'=-4, disc=16, t = -2, 2;
# p1 = (-2,0,0), p2 = (2,0,0); n = p/2 = (-1,0,0), (1,0,0).  The line
# enters at t1 (behind the origin) and leaves at t2, the hit.
test steps-1.3 sphere from inside: the hit is where the ray leaves
$ raycalc --ascii sphere o=0,0,0 d=1,0,0 r=2 | sed -n '/unit normal/,$p'
> 5. unit normal  n^ = (p - c)/r  (outward)
>      n^1 = (-1, 0, 0)   d*n^ < 0: front face, the ray enters
>      n^2 = (1, 0, 0)   d*n^ > 0: back face, the ray leaves
> 6. t1 < 0 <= t2: the origin is inside the sphere; the exit point t2 is the hit
> hit: t = 2 at (2, 0, 0)
? 0

# Tangent: o=(1,0,-5), d=(0,0,1): a=1, b=2*(-5)=-10, c'=1+25-1=25,
# disc = 100 - 100 = 0, t = 10/2 = 5, p = (1,0,0), n = (1,0,0) and
# d.n = 0: the ray touches the sphere.
test steps-1.4 sphere tangent: neither enters nor leaves
$ raycalc --ascii sphere o=1,0,-5 d=0,0,1 | sed -n '/unit normal/,$p'
> 5. unit normal  n^ = (p - c)/r  (outward)
>      n^ = (1, 0, 0)   d*n^ = 0: the ray touches the surface here (tangent), neither entering nor leaving
> hit: t = 5 at (1, 0, 0)
? 0

# Plane z = 0 written with n=(0,0,2), D=0, from above: d.n = -2 < 0, the
# front face (the side n points to); t = (0 - o.n)/(d.n) = -10/-2 = 5,
# p = (0,0,0); the unit normal n/|n| = (0,0,1).
test steps-1.5 plane: front face, unit normal of a long n
$ raycalc --ascii plane o=0,0,5 d=0,0,-1 n=0,0,2 D=0 | sed -n '/^3\./,$p'
> 3. t = -10 / (-2) = 5
> 4. point r(t)     p = (0, 0, 0)
> 5. unit normal  n^ = n/|n|
>      n^ = (0, 0, 1)   d*n^ < 0: front face (the side n^ points to)
> hit: t = 5 at (0, 0, 0)
? 0

# From below: d.n = 1 > 0, the back face; t = (0 - (-5))/1 = 5.
test steps-1.6 plane: back face
$ raycalc --ascii plane o=0,0,-5 d=0,0,1 n=0,0,1 D=0 | grep '^     n^ ='
>      n^ = (0, 0, 1)   d*n^ > 0: back face (the side n^ points away from)
? 0

# A ray in the plane z = 0: d.n = 0 and D - o.n = 0, one hit at t = 0 with
# the plane's normal; it meets neither face.
test steps-1.7 plane: a ray in the plane is on neither face
$ raycalc --ascii plane o=0,0,0 d=1,0,0 n=0,0,1 D=0 | sed -n '/^4\./,$p'
> 4. unit normal  n^ = n/|n|
>      n^ = (0, 0, 1)   d*n^ = 0: the ray lies in the surface, on neither face
> hit: t = 0 at (0, 0, 0)
? 0

# Triangle A=0 B=(1,0,0) C=(0,1,0), N = AB x AC = (0,0,1); from above,
# o=(1/4,1/4,1) d=(0,0,-1): d.N = -1 < 0, the front face; t = (0 - 1)/-1
# = 1, P = (1/4,1/4,0) inside; the unit normal N/|N| = (0,0,1).
test steps-1.8 triangle: the unit normal after the barycentric step
$ raycalc --ascii triangle o=0.25,0.25,1 d=0,0,-1 A=0,0,0 B=1,0,0 C=0,1,0 | sed -n '/^7\./,$p'
> 7. unit normal  n^ = N/|N|
>      n^ = (0, 0, 1)   d*n^ < 0: front face (the side n^ points to)
> hit: t = 1 at (0.25, 0.25, 0)
? 0

# Box [0,1]^3 from o=(-5,1/2,1/2), d=(1,0,0): x: t_at_min = 5, t_at_max = 6;
# y, z: d = 0 and the origin between: all of t; t_min = 5 (x), t_max = 6.
# The ray enters through the face x = 0, outward normal (-1,0,0), and
# leaves through x = 1, (1,0,0).
test steps-1.9 box: entry and exit faces
$ raycalc --ascii box o=-5,0.5,0.5 d=1,0,0 min=0,0,0 max=1,1,1 | sed -n '/^5\./,$p'
> 5. unit normal  n^ = +- the axis of the face crossed: the slab of t_min (entry) or of t_max (exit)
>      n^1 = (-1, 0, 0)   d*n^ < 0: front face, the ray enters
>      n^2 = (1, 0, 0)   d*n^ > 0: back face, the ray leaves
> hit: t = 5 at (0, 0.5, 0.5)
? 0

# The other way, o=(5,1/2,1/2), d=(-1,0,0): x: t_at_min = (0-5)/-1 = 5,
# t_at_max = (1-5)/-1 = 4, swapped: t_near = 4, t_far = 5.  The ray
# enters through x = 1, normal (1,0,0), at p = (1,1/2,1/2).
test steps-1.10 box: d < 0 enters through the max face
$ raycalc --ascii box o=5,0.5,0.5 d=-1,0,0 min=0,0,0 max=1,1,1 | grep 'n^[12] ='
>      n^1 = (1, 0, 0)   d*n^ < 0: front face, the ray enters
>      n^2 = (-1, 0, 0)   d*n^ > 0: back face, the ray leaves
? 0

# Infinite cylinder r=1 around z, o=(-5,0,0), d=(1,0,0): a = 1, b = -10,
# c' = 25 - 1 = 24, t = 4, 6, p = (-1,0,0), (1,0,0); the normals are
# (p - c)_perp/r = (-1,0,0) and (1,0,0).  The "=" of step 1 stand in
# column 29 under --ascii, after the longest label
# "c' = |(o - c)_perp|^2 - r^2" (27 characters) and a blank.
test steps-1.11 cylinder: normals, and the = column in ASCII
$ raycalc --ascii cylinder o=-5,0,0 d=1,0,0 | sed -n '3,6p;/unit normal/,$p'
>      (o - c)_perp = (-5, 0, 0),   d*w^ = 0
>      a = d_perp*d_perp           = 1
>      b = 2*d_perp*(o - c)_perp   = -10
>      c' = |(o - c)_perp|^2 - r^2 = 24
> 5. unit normal  n^ = (p - c)_perp/r  (outward)
>      n^1 = (-1, 0, 0)   d*n^ < 0: front face, the ray enters
>      n^2 = (1, 0, 0)   d*n^ > 0: back face, the ray leaves
> hit: t = 4 at (-1, 0, 0)
? 0

# Finite cylinder r=1, h=2 along z, a ray up the axis from o=(0,0,-5):
# a = 0 (parallel), caps at t = 5 (z = 0, normal -w = (0,0,-1), entering)
# and t = 7 (z = 2, normal w = (0,0,1), leaving).
test steps-1.12 finite cylinder: the cap normals
$ raycalc --ascii cylinder o=0,0,-5 d=0,0,1 r=1 h=2 | sed -n '/unit normal/,$p'
> 5. unit normal  n^ = (p - c)_perp/r on the side, -w^ on the cap at c, w^ on the cap at c + h*w^  (outward)
>      n^1 = (0, 0, -1)   d*n^ < 0: front face, the ray enters
>      n^2 = (0, 0, 1)   d*n^ > 0: back face, the ray leaves
> hit: t = 5 at (0, 0, 0)
? 0

# --- 2. the cylinder-surface convention ---------------------------------

# o=(1,0,-5) on the unit cylinder, d=(0,0,1) along its axis: d_perp = 0,
# so a = 0 and b = 0; c' = 1 - 1 = 0, and c' = 0 holds for every t: the
# ray runs in the side.  The convention: one hit, the ray's first point
# t = 0, p = o = (1,0,-5), normal (p - c)_perp/r = (1,0,0), d.n = 0.
test steps-2.1 a ray in the side of a cylinder: the convention, in words
$ raycalc --ascii cylinder o=1,0,-5 d=0,0,1
> ray-cylinder   r(t) = o + t*d,  o = (1, 0, -5),  d = (0, 0, 1),  axis through c = (0, 0, 0) along (0, 0, 1),  r = 1
> 1. insert the ray into |(p - c)_perp|^2 = r^2 (_perp: the part across the axis w^):  a*t^2 + b*t + c' = 0
>      (o - c)_perp = (1, 0, 0),   d*w^ = 1
>      a = d_perp*d_perp           = 0
>      b = 2*d_perp*(o - c)_perp   = 0
>      c' = |(o - c)_perp|^2 - r^2 = 0
> 2. a = 0: the ray is parallel to the axis (so b = 0 too) and the quadratic is just c' = 0, true for every t: the ray runs along the side and touches the cylinder at every point
>      convention (as for a ray in a plane): it is reported as one hit, the first point of the ray, t = 0
> 3. point r(t)     p = (1, 0, -5)
> 4. unit normal  n^ = (p - c)_perp/r  (outward)
>      n^ = (1, 0, 0)   d*n^ = 0: the ray runs along the surface
> hit: t = 0 at (1, 0, -5)
? 0

# Parallel inside, o=(1/2,0,0): c' = 1/4 - 1 = -3/4 < 0 for every t.
# (The stable kernel leaves its c' at 0 when a = 0; the side is told by
# the exact c', or by (o - c)_perp, not by that 0.)  With --no-exact the
# same, from (o - c)_perp = (1/2,0,0).
test steps-2.2 parallel inside an infinite cylinder: never met
$ raycalc --ascii cylinder o=0.5,0,0 d=0,0,1 | sed -n '/^2\./,$p'; raycalc --ascii --no-exact cylinder o=0.5,0,0 d=0,0,1 | grep '^2\.'
> 2. a = 0: the ray is parallel to the axis (so b = 0 too) and the quadratic is just c' = 0, false for every t (c' < 0): the ray runs inside the cylinder and never meets it
> miss: the ray does not meet the cylinder
> 2. a = 0: the ray is parallel to the axis (so b = 0 too) and the quadratic is just c' = 0, false for every t (c' < 0): the ray runs inside the cylinder and never meets it
? 0

# --- 3. a triangle miss: the λs, and the edge that failed ---------------

# Unit triangle, P = (2,2,0) (o=(2,2,-1), d=(0,0,1), t = 1):
# AB x AP = (1,0,0) x (2,2,0) = (0,0,2); BC x BP = (-1,1,0) x (1,2,0) =
# (0,0,-1*2 - 1*1) = (0,0,-3); CA x CP = (0,-1,0) x (2,1,0) =
# (0,0,0*1 - (-1)*2) = (0,0,2); N.N = 1.  Only edge BC fails, and
# l1 = -3, l2 = 2, l3 = 2 (sum 1).
test steps-3.1 triangle miss: the failing edge and the λs
$ raycalc --ascii triangle o=2,2,-1 d=0,0,1 A=0,0,0 B=1,0,0 C=0,1,0 | sed -n '/^     (BC/,$p'
>      (BC x BP)*N < 0   -> P lies beyond edge BC: outside the triangle
> 6. barycentric  l1 = (BC x BP)*N / N*N = -3,  l2 = (CA x CP)*N / N*N = 2,  l3 = (AB x AP)*N / N*N = 2
> miss: the ray meets the plane outside the triangle
? 0

# P = (-1,-1,0): AB x AP = (1,0,0) x (-1,-1,0) = (0,0,-1); BC x BP =
# (-1,1,0) x (-2,-1,0) = (0,0,1 + 2) = (0,0,3); CA x CP = (0,-1,0) x
# (-1,-2,0) = (0,0,0 - 1) = (0,0,-1).  Edges CA and AB fail:
# l1 = 3, l2 = -1, l3 = -1.
test steps-3.2 triangle miss beyond two edges
$ raycalc --ascii triangle o=-1,-1,-1 d=0,0,1 A=0,0,0 B=1,0,0 C=0,1,0 | sed -n '/^     (CA/,$p'
>      (CA x CP)*N and (AB x AP)*N < 0   -> P lies beyond edges CA and AB: outside the triangle
> 6. barycentric  l1 = (BC x BP)*N / N*N = 3,  l2 = (CA x CP)*N / N*N = -1,  l3 = (AB x AP)*N / N*N = -1
> miss: the ray meets the plane outside the triangle
? 0

# --- 4. on an edge, at a vertex -----------------------------------------

# P = (1/2,0,0) on AB: AB x AP = (1,0,0) x (1/2,0,0) = 0, so l3 = 0
# exactly; BC x BP = (-1,1,0) x (-1/2,0,0) = (0,0,1/2), CA x CP =
# (0,-1,0) x (1/2,-1,0) = (0,0,1/2): l1 = l2 = 1/2.
test steps-4.1 triangle: on edge AB
$ raycalc --ascii triangle o=0.5,0,-1 d=0,0,1 A=0,0,0 B=1,0,0 C=0,1,0 | grep -e 'all >=' -e '^hit'
>      all >= 0, and (AB x AP)*N = 0 exactly   -> P is on edge AB (a point of an edge counts as inside)
> hit: t = 1 at (0.5, 0, 0)
? 0

# P = C = (0,1,0) (o=(0,1,1), d=(0,0,-1)): BP = C - B = BC, so
# BC x BP = 0 (l1 = 0); CP = 0, so CA x CP = 0 (l2 = 0); l3 = 1.
test steps-4.2 triangle: at vertex C
$ raycalc --ascii triangle o=0,1,1 d=0,0,-1 A=0,0,0 B=1,0,0 C=0,1,0 | grep 'all >='
>      all >= 0, and (BC x BP)*N = (CA x CP)*N = 0 exactly   -> P is at vertex C (a vertex counts as inside)
? 0

# Close to AB but not on it: P = (1/2, 1/1000, 0), l3 = 1/1000 > 0.
test steps-4.3 triangle: near an edge is just inside
$ raycalc --ascii triangle o=0.5,0.001,-1 d=0,0,1 A=0,0,0 B=1,0,0 C=0,1,0 | grep 'all >='
>      all >= 0   -> P is inside the triangle (edges and vertices count)
? 0

# Without the exact engine the stable method's λs are the exact values
# rounded (a 0 is a 0): still "on edge AB".  The textbook method's are
# plain floating point: no claim.
test steps-4.4 triangle on an edge, --no-exact: the stable method decides
$ raycalc --ascii --no-exact triangle o=0.5,0,-1 d=0,0,1 A=0,0,0 B=1,0,0 C=0,1,0 | grep 'all >='; raycalc --ascii --no-exact --method=textbook triangle o=0.5,0,-1 d=0,0,1 A=0,0,0 B=1,0,0 C=0,1,0 | grep 'all >='
>      all >= 0, and (AB x AP)*N = 0 exactly   -> P is on edge AB (a point of an edge counts as inside)
>      all >= 0   -> P is inside the triangle (edges and vertices count)
? 0

# 2D barycentric, A=0 B=(1,0) C=(0,1), p=(1/2,0): den = 0*0 - 1*1 = -1,
# l2 = (0*0 - 1*1/2)/-1 = 1/2, l3 = (1/2*0 - 0*1)/-1 = 0, l1 = 1/2.
test steps-4.5 barycentric: on edge AB
$ raycalc --ascii barycentric A=0,0 B=1,0 C=0,1 p=0.5,0 | sed -n '/^5\./,$p'
> 5. all l >= 0, and l3 = 0 exactly   -> P is on edge AB (a point of an edge counts as inside)
> inside (on edge AB): l = (0.5, 0.5, 0)
? 0

# p = A: AP = 0, l2 = l3 = 0, l1 = 1.
test steps-4.6 barycentric: at vertex A
$ raycalc --ascii barycentric A=0,0 B=1,0 C=0,1 p=0,0 | sed -n '/^5\./,$p'
> 5. all l >= 0, and l2 = l3 = 0 exactly   -> P is at vertex A (a vertex counts as inside)
> inside (at vertex A): l = (1, 0, 0)
? 0

# 3D, p = (1/2,1/2,0) on BC: N = (0,0,1), l1 = (BC x BP).N / N.N with
# BC = (-1,1,0), BP = (-1/2,1/2,0) parallel: 0; l2 = l3 = 1/2.
test steps-4.7 barycentric 3D: on edge BC
$ raycalc --ascii barycentric A=0,0,0 B=1,0,0 C=0,1,0 p=0.5,0.5,0 | tail -1
> inside (on edge BC): l = (0, 0.5, 0.5)
? 0

# p = (2,-1): l2 = (0*(-1) - 1*2)/-1 = 2, l3 = (2*0 - (-1)*1)/-1 = -1,
# l1 = 1 - 2 + 1 = 0: only l3 < 0, beyond edge AB.
test steps-4.8 barycentric outside: the edge beyond which P lies
$ raycalc --ascii barycentric A=0,0 B=1,0 C=0,1 p=2,-1 | sed -n '/^5\./,$p'
> 5. l3 < 0   -> P is outside the triangle, beyond edge AB
> outside: l = (0, 2, -1)
? 0

# --- 5. the input echoed as typed -----------------------------------------

# d=(2/3,0,1) in parentheses, r=1/2, tmin=1/2 and the U+2212 minus: the
# header shows them as typed (the minus spelled "-" under --ascii), the
# default centre from its double.
test steps-5.1 header: the words as typed
$ raycalc --ascii sphere o=0,0,−5 'd=(2/3,0,1)' r=1/2 tmin=1/2 | head -1
> ray-sphere   r(t) = o + t*d,  t in [1/2, inf),  o = (0, 0, -5),  d = (2/3, 0, 1),  c = (0, 0, 0),  r = 1/2
? 0

# The long alias is shown under the short name; a decimal stays as typed.
test steps-5.2 header: aliases and decimals as typed
$ raycalc --ascii plane origin=0,0,0.50 direction=0,0,-1 normal=0,0,1 dist=1e-1 | head -1
> ray-plane   r(t) = o + t*d,  o = (0, 0, 0.50),  d = (0, 0, -1),  n = (0, 0, 1),  D = 1e-1
? 0

test steps-5.3 header: barycentric and cylinder as typed
$ raycalc --ascii barycentric A=0,0 B=1,0 C=0,1 p=1/3,1/3 | head -1; raycalc --ascii cylinder o=-5,1/2,0 d=1,0,0 axis=0,0,2 r=3/2 h=4 | head -1
> barycentric   P = l1*A + l2*B + l3*C with l1 + l2 + l3 = 1,  A = (0, 0),  B = (1, 0),  C = (0, 1),  P = (1/3, 1/3)
> ray-cylinder   r(t) = o + t*d,  o = (-5, 1/2, 0),  d = (1, 0, 0),  axis through c = (0, 0, 0) along (0, 0, 2),  r = 3/2,  h = 4
? 0

# --- 6. a direction that is not a unit vector ------------------------------

# d = (0,0,2): a = 4, b = 2*(2*-5) = -20, c' = 24, disc = 400 - 384 = 16,
# t = (20 -+ 4)/8 = 2, 3; the hit t = 2 is at p = (0,0,-1), which is
# |p - o| = 4 = |d|*t from the origin.
test steps-6.1 |d| = 2: t in units of |d|, the distance |d|*t
$ raycalc --ascii sphere o=0,0,-5 d=0,0,2 | tail -2
> note: |d| = 2 != 1: t counts in units of |d|; the distance along the ray is |d|*t = 2*2 = 4
> hit: t = 2 at (0, 0, -1)
? 0

# Plane z = 0 from o=(0,0,5) with d = (0,0,-2): t = -5/-2 = 2.5, distance
# 2*2.5 = 5 = |p - o|.
test steps-6.2 plane with |d| = 2
$ raycalc --ascii plane o=0,0,5 d=0,0,-2 n=0,0,1 D=0 | grep note
> note: |d| = 2 != 1: t counts in units of |d|; the distance along the ray is |d|*t = 2*2.5 = 5
? 0

# d = (0.6, 0.8, 0): 0.36 + 0.64 = 1, and in doubles the sum rounds to 1
# as well: a unit vector, no note.
test steps-6.3 a unit direction gets no note
$ raycalc --ascii sphere o=0,0,-5 d=0.6,0.8,0 r=10 | grep -c 'note: |d|'
> 0
? 1
