# Cylinder (finite, with caps): the ray enters through the top cap
#
# Exercise.  Ray o = (0, 0, 5), d = (1/4, 0, -1); closed cylinder of radius
# r = 1 around the z axis from z = 0 to z = h = 2 (c = (0, 0, 0),
# axis = (0, 0, 1), h = 2).  Where does the ray first hit it?
#
# Solution.  Side (the infinite cylinder, then keep 0 <= z <= h):
#   a    = d_x^2 + d_y^2            = 1/16
#   b    = 2 (o_x d_x + o_y d_y)    = 0
#   c    = o_x^2 + o_y^2 - r^2      = -1
#   disc = b^2 - 4 a c              = 0 + 1/4        = 1/4
#   t1,2 = (0 -+ 1/2)/(1/8)         = -4, 4
#   t = -4: z = 5 + 4 = 9, not in [0, 2]: no
#   t =  4: z = 5 - 4 = 1, in [0, 2]: side hit at (1, 0, 1)
# Caps (the planes z = 0 and z = 2, then keep x^2 + y^2 <= r^2):
#   z = 0: t = (0 - 5)/(-1) = 5, point (5/4, 0, 0), x^2 + y^2 = 25/16 > 1: no
#   z = 2: t = (2 - 5)/(-1) = 3, point (3/4, 0, 2), x^2 + y^2 = 9/16 <= 1: hit
# Nearest t >= 0: min(3, 4) = 3, on the top cap: (0.75, 0, 2).
#
# expect: 3 0.75 0 2
# status: 0
exec raycalc "$@" cylinder o=0,0,5 d=1/4,0,-1 c=0,0,0 axis=0,0,1 h=2 r=1
