# Plane given by its normal and a point on it: one hit
#
# Exercise.  Ray o = (0, 0, 0), d = (1, 3, 1); the plane through
# p = (2, 0, 5) with normal n = (1, 1, 0).  Compute t and the point.
#
# Solution (first D from the point, then t = (D - o.n)/(d.n)):
#   D            = p.n = 2 + 0 + 0     = 2
#   numerator    = D - o.n = 2 - 0     = 2
#   denominator  = d.n = 1 + 3 + 0     = 4
#   t            = 2/4                 = 0.5
#   point        = o + 0.5 d           = (0.5, 1.5, 0.5)
#   check: point.n = 0.5 + 1.5 = 2 = D.
#
# expect: 0.5 0.5 1.5 0.5
# status: 0
exec raycalc "$@" plane o=0,0,0 d=1,3,1 n=1,1,0 p=2,0,5
