# Cylinder with a tilted axis: remove the axis component, then as for z
#
# Exercise.  Ray o = (-5, 2, -2), d = (1, 0, 0); infinite cylinder of
# radius r = 3 around the line through c = (0, 0, 0) with direction
# axis = (0, 1, 1).  Where does the ray first hit it?
#
# Solution.  For a general axis, x^2 + y^2 is replaced by the squared
# distance from the axis: with w = axis/|axis| = (0, 1, 1)/sqrt(2) take the
# parts of o - c and d across the axis, f = (o - c) - ((o - c).w) w and
# e = d - (d.w) w, and solve |f + t e|^2 = r^2.
#   (o - c).w = (2 - 2)/sqrt(2) = 0     f = (-5, 2, -2)
#   d.w       = 0                       e = (1, 0, 0)
#   a    = e.e                  = 1
#   b    = 2 e.f                = -10
#   c    = f.f - r^2            = 25 + 4 + 4 - 9  = 24
#   disc = b^2 - 4 a c          = 100 - 96        = 4 > 0: two points
#   t1   = (10 - 2)/2 = 4       p1 = (-1, 2, -2)
#   t2   = (10 + 2)/2 = 6       p2 = (1, 2, -2)
#   check: distance^2 of p1 from the axis = |p1|^2 - (p1.w)^2 = 9 - 0 = 9.
#
# expect: 4 -1 2 -2
# status: 0
exec raycalc "$@" cylinder o=-5,2,-2 d=1,0,0 c=0,0,0 axis=0,1,1 r=3
