# Sphere: a ray that passes beside the sphere (no hit)
#
# Exercise.  Ray o = (0, 2, -5), d = (0, 0, 1); unit sphere at the origin
# (c = (0, 0, 0), r = 1).  Does the ray hit the sphere?
#
# Solution:
#   o - c = (0, 2, -5)
#   a     = d.d             = 1
#   b     = 2 d.(o - c)     = 2 (-5)            = -10
#   c     = |o - c|^2 - r^2 = 0 + 4 + 25 - 1    = 28
#   disc  = b^2 - 4 a c     = 100 - 112         = -12 < 0
# The quadratic has no real solution: no intersection (the ray passes at
# distance 2 from the centre, more than r = 1).
#
# status: 1
exec raycalc "$@" sphere o=0,2,-5 d=0,0,1 c=0,0,0 r=1
