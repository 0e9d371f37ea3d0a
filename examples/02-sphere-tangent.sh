# Sphere: a ray that only touches the sphere (tangent, one hit)
#
# Exercise.  Ray o = (-4, 4, 3), d = (1, 0, 0); sphere c = (1, 2, 3),
# r = 2.  How many intersection points are there?  Give the nearest hit.
#
# Solution (quadratic a t^2 + b t + c = 0 from |o + t d - c|^2 = r^2):
#   o - c = (-5, 2, 0)
#   a     = d.d             = 1
#   b     = 2 d.(o - c)     = 2 (1*(-5) + 0 + 0) = -10
#   c     = |o - c|^2 - r^2 = 25 + 4 + 0 - 4    = 25
#   disc  = b^2 - 4 a c     = 100 - 100          = 0: one point (tangent)
#   t     = -b / (2a)       = 10/2               = 5
#   p     = o + 5 d         = (-4 + 5, 4, 3)     = (1, 4, 3)
#   check: |p - c|^2 = 0 + 4 + 0 = 4 = r^2, and (p - c).d = 0: the ray
#   is perpendicular to the radius there.
#
# expect: 5 1 4 3
# status: 0
exec raycalc "$@" sphere o=-4,4,3 d=1,0,0 c=1,2,3 r=2
