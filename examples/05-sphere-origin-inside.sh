# Sphere: the ray starts inside the sphere (the exit point is the hit)
#
# Exercise.  Ray o = (3, 0, 0), d = (0, 2, 0); sphere c = (0, 0, 0), r = 5.
# Where does the ray leave the sphere?
#
# Solution:
#   o - c = (3, 0, 0)
#   a     = d.d             = 4
#   b     = 2 d.(o - c)     = 2 (0*3 + 2*0 + 0) = 0
#   c     = |o - c|^2 - r^2 = 9 - 25            = -16 < 0: o is inside
#   disc  = b^2 - 4 a c     = 0 + 256           = 256 > 0
#   t1    = (0 - 16)/8      = -2   (behind o)     p1 = (3, -4, 0)
#   t2    = (0 + 16)/8      = 2                   p2 = (3, 4, 0)
# With c < 0 the roots have opposite signs: t1 lies behind the origin and
# the only hit in front is the exit point t2 = 2, p = (3, 4, 0)
# (check: 9 + 16 = 25 = r^2).
#
# expect: 2 3 4 0
# status: 0
exec raycalc "$@" sphere o=3,0,0 d=0,2,0 c=0,0,0 r=5
