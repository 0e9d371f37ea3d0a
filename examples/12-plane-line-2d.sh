# Plane in 2D: a ray against a line
#
# Exercise.  In the plane, ray o = (-2, 1), d = (1, 0); the line p.n = D
# with n = (3, 4), D = 10 (3x + 4y = 10).  Compute t and the point.
#
# Solution (the same formula with 2-component vectors):
#   o.n          = -6 + 4              = -2
#   numerator    = D - o.n = 10 + 2    = 12
#   denominator  = d.n     = 3
#   t            = 12/3                = 4
#   point        = o + 4 d             = (2, 1)
#   check: 3*2 + 4*1 = 10 = D.
#
# expect: 4 2 1
# status: 0
exec raycalc "$@" plane o=-2,1 d=1,0 n=3,4 D=10
