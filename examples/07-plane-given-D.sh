# Plane given by its normal and D: one hit
#
# Exercise.  Ray o = (1, 1, -3), d = (0, 0, 1); plane p.n = D with
# n = (1, 2, 2) and D = 6.  Compute t and the intersection point.
#
# Solution (notes: insert r(t) into 0 = p.n - D, so t = (D - o.n)/(d.n)):
#   o.n          = 1*1 + 1*2 + (-3)*2  = -3
#   numerator    = D - o.n = 6 - (-3)  = 9
#   denominator  = d.n     = 0 + 0 + 2 = 2   (not 0: not parallel)
#   t            = 9/2                 = 4.5
#   p            = o + 4.5 d           = (1, 1, 1.5)
#   check: p.n = 1 + 2 + 3 = 6 = D.
#
# expect: 4.5 1 1 1.5
# status: 0
exec raycalc "$@" plane o=1,1,-3 d=0,0,1 n=1,2,2 D=6
