# Cylinder (infinite, axis z): a ray parallel to the axis (no hit)
#
# Exercise.  Ray o = (1/2, 0, -3), d = (0, 0, 1); infinite cylinder around
# the z axis with r = 1.  Does the ray hit the cylinder?
#
# Solution:
#   a    = d_x^2 + d_y^2            = 0
#   b    = 2 (o_x d_x + o_y d_y)    = 0
#   c    = o_x^2 + o_y^2 - r^2      = 1/4 - 1        = -3/4
# a = 0: the ray is parallel to the axis and the quadratic degenerates to
# 0 t^2 + 0 t - 3/4 = 0, which has no solution (the Mitternachtsformel
# would divide by 2a = 0).  x^2 + y^2 stays 1/4 < r^2: the ray runs inside
# the infinite tube and never meets its wall.  No hit.
#
# status: 1
exec raycalc "$@" cylinder o=1/2,0,-3 d=0,0,1 r=1
