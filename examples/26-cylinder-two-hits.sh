# Cylinder (infinite, axis z): a ray with two hits
#
# Exercise.  Ray o = (-8, 3, 1), d = (2, 0, 1); infinite cylinder
# x^2 + y^2 = r^2 around the z axis with r = 5.  Where does the ray first
# hit the cylinder?
#
# Solution (notes: insert the ray into x^2 + y^2 = r^2; the z components
# do not appear):
#   a    = d_x^2 + d_y^2            = 4 + 0          = 4
#   b    = 2 (o_x d_x + o_y d_y)    = 2 (-16 + 0)    = -32
#   c    = o_x^2 + o_y^2 - r^2      = 64 + 9 - 25    = 48
#   disc = b^2 - 4 a c              = 1024 - 768     = 256 > 0: two points
#   t1   = (32 - 16)/8 = 2     p1 = (-8 + 4, 3, 1 + 2) = (-4, 3, 3)
#   t2   = (32 + 16)/8 = 6     p2 = (-8 + 12, 3, 1 + 6) = (4, 3, 7)
#   check: 16 + 9 = 25 = r^2.  The nearest t >= 0 is t1 = 2.
# (The notes' b = 2 (d_x + d_y) = 4 is a slip: it would give
# disc = 16 - 768 < 0, a wrong miss.)
#
# expect: 2 -4 3 3
# status: 0
exec raycalc "$@" cylinder o=-8,3,1 d=2,0,1 r=5
