# Plane: the plane lies behind the ray origin (no hit)
#
# Exercise.  Ray o = (0, 0, 1), d = (0, 0, 1); plane n = (0, 0, 1),
# D = -1 (the plane z = -1).  Does the ray hit the plane?
#
# Solution:
#   numerator    = D - o.n = -1 - 1    = -2
#   denominator  = d.n     = 1
#   t            = -2/1                = -2 < 0
# The line meets the plane at (0, 0, -1), but behind the origin: the ray
# (t >= 0) has no hit.
#
# status: 1
exec raycalc "$@" plane o=0,0,1 d=0,0,1 n=0,0,1 D=-1
