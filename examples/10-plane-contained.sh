# Plane: a ray lying in the plane (contained: every t is a hit)
#
# Exercise.  Ray o = (1, 1, 2), d = (1, 0, 0); plane n = (0, 0, 1), D = 2.
# Compute the intersection.
#
# Solution:
#   numerator    = D - o.n = 2 - 2     = 0
#   denominator  = d.n     = 0
# t = 0/0 is not a number: d.n = 0 and o lies in the plane (o.n = D), so
# the whole ray lies in the plane.  Every t >= 0 is a hit; the nearest is
# t = 0, the origin itself: (1, 1, 2).
#
# expect: 0 1 1 2
# status: 0
exec raycalc "$@" plane o=1,1,2 d=1,0,0 n=0,0,1 D=2
