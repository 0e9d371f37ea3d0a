# Cylinder (infinite, axis z): a ray that passes beside it (miss)
#
# Exercise.  Ray o = (-5, 2, 0), d = (1, 0, 0); infinite cylinder around
# the z axis with r = 1.  Does the ray hit the cylinder?
#
# Solution:
#   a    = d_x^2 + d_y^2            = 1
#   b    = 2 (o_x d_x + o_y d_y)    = 2 (-5 + 0)     = -10
#   c    = o_x^2 + o_y^2 - r^2      = 25 + 4 - 1     = 28
#   disc = b^2 - 4 a c              = 100 - 112      = -12 < 0
# No real solution: the ray passes at distance 2 from the axis.  Miss.
#
# status: 1
exec raycalc "$@" cylinder o=-5,2,0 d=1,0,0 r=1
