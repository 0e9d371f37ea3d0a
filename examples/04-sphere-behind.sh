# Sphere: both intersections lie behind the ray origin (no hit)
#
# Exercise.  Ray o = (0, 0, 5), d = (0, 0, 1); unit sphere at the origin.
# Does the ray hit the sphere?
#
# Solution:
#   o - c = (0, 0, 5)
#   a     = d.d             = 1
#   b     = 2 d.(o - c)     = 2*5               = 10
#   c     = |o - c|^2 - r^2 = 25 - 1            = 24
#   disc  = b^2 - 4 a c     = 100 - 96          = 4 > 0: two points of the line
#   t1    = (-10 - 2)/2     = -6                  p1 = (0, 0, -1)
#   t2    = (-10 + 2)/2     = -4                  p2 = (0, 0, 1)
# Both t are negative: the intersections are behind the origin (notes:
# "if the t's are negative ..."), so the ray itself has no hit.
#
# status: 1
exec raycalc "$@" sphere o=0,0,5 d=0,0,1
