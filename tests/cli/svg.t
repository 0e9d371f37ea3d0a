# svg.t: --svg=FILE, the picture of an exercise.  The checks are on the
# elements that carry numbers (data-t, data-x, data-y, data-z of each
# drawn hit, class="closest" of a miss), derived by hand, and on the
# contract: XML declaration first, no script, the same bytes twice, the
# refusals with exit status 2.  No SVG tool is needed.

# --- 1. what is drawn -------------------------------------------------

# Unit sphere, o=(0,0,-5) d=(0,0,1): a=1 b=-10 c'=24, disc=4, t=4, 6;
# the points (0,0,-1) and (0,0,1).  --svg=- puts the picture on stdout.
test svg-1.1 sphere: both hits carry their t and point
$ raycalc --svg=- sphere o=0,0,-5 d=0,0,1
~ class="hit" data-t="4" data-x="0" data-y="0" data-z="-1"
~ class="hit" data-t="6" data-x="0" data-y="0" data-z="1"
? 0

test svg-1.2 the output starts with the XML declaration, then <svg
$ raycalc --svg=- sphere o=0,0,-5 d=0,0,1 | head -n 2 | cut -c 1-39
> <?xml version="1.0" encoding="UTF-8"?>
> <svg xmlns="http://www.w3.org/2000/svg"
? 0

# grep -c prints 0 and exits 1 when nothing matches
test svg-1.3 no script, no external reference, no NaN
$ raycalc --svg=- sphere o=0,0,-5 d=0,0,1 | grep -c -i -e '<script' -e 'href' -e 'nan'
> 0
? 1

# A miss, o=(0,2,-5) d=(0,0,1): the line passes the centre at distance
# 2 > r = 1; closest approach at t = (c - o).d / d.d = 5.
test svg-1.4 a miss has no hit element
$ raycalc --svg=- sphere o=0,2,-5 d=0,0,1 | grep -c 'class="hit"'
> 0
? 1

test svg-1.5 a miss shows the closest approach
$ raycalc --svg=- sphere o=0,2,-5 d=0,0,1
~ class="closest" data-t="5"
~ distance 2 &gt; r = 1
? 1

# Circle (2D), o=(-5,0) d=(1,0) r=3: (t-5)^2 = 9, t = 2, 8; no data-z.
test svg-1.6 circle: 2D hits without data-z
$ raycalc --svg=- sphere o=-5,0 d=1,0 r=3
~ class="hit" data-t="2" data-x="-3" data-y="0" cx=
~ class="hit" data-t="8" data-x="3" data-y="0" cx=
? 0

# Box, o=(6,1,2) d=(-2,1,1/2), [0,4]^3: x slab t in [1, 3], y in [-1, 3],
# z in [-4, 4]; t_min = 1, t_max = 3.  Three views: each hit three times.
test svg-1.7 box: the hits in each of the three views
$ raycalc --svg=- box o=6,1,2 d=-2,1,1/2 min=0,0,0 max=4,4,4 | grep -c 'class="hit" data-t="1" data-x="4" data-y="2" data-z="2.5"'
> 3
? 0

test svg-1.8 box: each axis' slab interval is marked on the ray
$ raycalc --svg=- box o=6,1,2 d=-2,1,1/2 min=0,0,0 max=4,4,4 | grep -c 'class="slab"'
> 6
? 0

# Triangle, o=(1,1,2) d=(1,1,-2), the plane z=0: t = 2/2 = 1 at (2,2,0),
# drawn edge-on and in the triangle's own plane.
test svg-1.9 triangle: the hit in both views
$ raycalc --svg=- triangle o=1,1,2 d=1,1,-2 A=0,0,0 B=4,0,0 C=0,4,0 | grep -c 'class="hit" data-t="1" data-x="2" data-y="2" data-z="0"'
> 2
? 0

# Plane n=(1,1,0) through p=(2,0,5): D = 2, o.n = 0, d.n = 4, t = 1/2.
test svg-1.10 plane: the hit edge-on
$ raycalc --svg=- plane o=0,0,0 d=1,3,1 n=1,1,0 p=2,0,5
~ class="hit" data-t="0.5" data-x="0.5" data-y="1.5" data-z="0.5"
? 0

# The same plane in its own view too: the hit in both panels (2), and
# one foot of o: k = n.p = 2, |n|^2 = 2, so the foot is (2/2) n = (1,1,0),
# whose dot carries the class "foot" (drawn once, in the plane's view).
test svg-1.17 plane: the hit edge-on and in the plane, with the foot of o
$ raycalc --svg=- plane o=0,0,0 d=1,3,1 n=1,1,0 p=2,0,5 | grep -c -e 'class="hit" data-t="0.5" data-x="0.5" data-y="1.5" data-z="0.5"' -e 'class="foot"'
> 3
? 0

# Cylinder r=1, h=2, o=(0,0,5) d=(1/4,0,-1): the cap z=2 at t=3 (x=3/4,
# inside), the side x=t/4=1 at t=4 (z=1 in [0,2]).
test svg-1.11 cylinder: cap and side hits
$ raycalc --svg=- cylinder o=0,0,5 d=1/4,0,-1 h=2
~ class="hit" data-t="3" data-x="0.75" data-y="0" data-z="2"
~ class="hit" data-t="4" data-x="1" data-y="0" data-z="1"
? 0

# The miss of an infinite cylinder, o=(3,0,0) d=(0,1,0): nearest to the
# axis at t=0, distance 3 > 1.
test svg-1.12 cylinder miss: the closest approach to the axis
$ raycalc --svg=- cylinder o=3,0,0 d=0,1,0
~ class="closest" data-t="0"
? 1

# Barycentric, the lambdas of raycalc -q: 0.125 0.375 0.5.
test svg-1.13 barycentric: the point with its lambdas
$ raycalc --svg=- barycentric A=1,1 B=5,2 C=2,5 p=3,27/8
~ class="point" data-x="3" data-y="3.375" data-l1="0.125" data-l2="0.375" data-l3="0.5"
? 0

test svg-1.14 the legend shows the exercise as typed
$ raycalc --svg=- sphere o=0,0,-5 d=0,0,1 r=1
~ >raycalc sphere o=0,0,-5 d=0,0,1 r=1</text>
~ >hit: t = 4 at (0, 0, -1)</text>
? 0

test svg-1.15 --ascii labels: t1, not a subscript
$ raycalc --ascii --svg=- sphere o=0,0,-5 d=0,0,1 | grep -c -e 't1 = 4' -e 't2 = 6'
> 2
? 0

test svg-1.16 extreme scale: a note that the scale is broken, an inset
$ raycalc --svg=- sphere o=0,0,0 d=1,0,0 c=1e8,0,0 r=1
~ note: scale broken
~ inset: 1 px =
? 0

# --- 2. files and determinism ----------------------------------------

test svg-2.1 the same input gives the same bytes
$ f=${TMPDIR:-/tmp}/raycalc-svg.$$; raycalc --svg="$f.1" box o=6,1,2 d=-2,1,1/2 min=0,0,0 max=4,4,4 >/dev/null; raycalc --svg="$f.2" box o=6,1,2 d=-2,1,1/2 min=0,0,0 max=4,4,4 >/dev/null; cmp "$f.1" "$f.2" && echo same; rm -f "$f.1" "$f.2"
> same
? 0

test svg-2.2 with a file, the normal output is printed as usual
$ f=${TMPDIR:-/tmp}/raycalc-svg.$$; raycalc --brief --svg="$f" sphere o=0,0,-5 d=0,0,1; st=$?; grep -c 'class="hit"' "$f"; rm -f "$f"; exit $st
> 4 0 0 -1
> 2
? 0

test svg-2.3 with --json and a file, the JSON on stdout
$ f=${TMPDIR:-/tmp}/raycalc-svg.$$; raycalc --json --svg="$f" sphere o=0,0,-5 d=0,0,1 | cut -c 1-24; rm -f "$f"
> {"primitive":"sphere","d
? 0

test svg-2.4 bad input: exit 2 and no file written
$ f=${TMPDIR:-/tmp}/raycalc-svg.$$; raycalc --svg="$f" sphere o=0,0,0 d=1,0,0 r=-1; st=$?; test -e "$f" || echo none; exit $st
> none
! raycalc: r=-1: radius must be positive
? 2

test svg-2.5 a file that cannot be created
$ raycalc --svg=/nonexistent-dir/x.svg sphere o=0,0,-5 d=0,0,1
! raycalc: --svg=/nonexistent-dir/x.svg: cannot create: No such file or directory
? 2

# --- 3. refusals --------------------------------------------------------

test svg-3.1 not in batch mode
$ raycalc --batch --svg=x.svg sphere
! raycalc: --svg and --batch: a picture is of one exercise, not of a batch
? 2

test svg-3.2 not in scene mode
$ raycalc scene nofile.scene --svg=x.svg o=0,0,0 d=1,0,0
!~ not in scene mode
? 2

test svg-3.3 --svg=- and --json both want stdout
$ raycalc --svg=- --json sphere o=0,0,-5 d=0,0,1
! raycalc: --svg=- and --json: both would write stdout (give --svg a file)
? 2

test svg-3.4 --svg without a file
$ raycalc --svg sphere o=0,0,-5 d=0,0,1
! raycalc: --svg: give the picture's file, --svg=FILE (--svg=- for stdout)
? 2

# The legend's answer is the derivation's, not a label's 6 digits: the
# unit sphere 1e8 ahead is met at t = 1e8 - 1 = 99999999 exactly (which
# 6 digits once printed as 100000000), at (0, 0, -1).
test svg-4.1 the legend's hit line has every digit
$ raycalc --svg=- sphere o=0,0,-1e8 d=0,0,1 | grep '>hit: '
> <text x="8" y="40">hit: t = 99999999 at (0, 0, -1)</text>
? 0

# With --digits=3 it is rounded as the derivation is: 1.00e8.
test svg-4.2 the legend follows --digits
$ raycalc --svg=- --digits=3 sphere o=0,0,-1e8 d=0,0,1 | grep -c '>hit: t = 100000000 at (0, 0, -1)<'
> 1
? 0

# The three lambda regions are shaded, each in its own colour, and the
# one of a negative lambda in red: p = (3, 2) in the triangle (0,0),
# (4,0), (0,4) has lambda2 = 3/4 and lambda3 = 2/4 (x/4 and y/4), so
# lambda1 = 1 - 3/4 - 2/4 = -1/4 < 0: the region opposite A.
test svg-5.1 the lambda regions, one negative
$ raycalc --svg=- barycentric A=0,0 B=4,0 C=0,4 p=3,2 | grep -o 'class="lambda[a-z -]*" data-vertex="[ABC]"'
> class="lambda lambda-negative" data-vertex="A"
> class="lambda" data-vertex="B"
> class="lambda" data-vertex="C"
? 0

# Inside, at p = (1, 1): lambda = (1/2, 1/4, 1/4), none negative.
test svg-5.2 the lambda regions of a point inside
$ raycalc --svg=- barycentric A=0,0 B=4,0 C=0,4 p=1,1 | grep -c 'class="lambda"'
> 3
? 0
