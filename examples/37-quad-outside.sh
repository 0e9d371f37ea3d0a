# Quad: the ray meets the plane beyond an edge
#
# Exercise.  Ray o = (5, 1, 3), d = (0, 0, -1); the quad Q = (0, 0, 0),
# u = (4, 0, 0), v = (0, 2, 0) (the rectangle 0 <= x <= 4, 0 <= y <= 2
# of the plane z = 0).  Does the ray hit it?
#
# Solution.
#   n = u x v = (0, 0, 8),   D = n.Q = 0
#   n.o = 24,   n.d = -8,   t = (0 - 24)/(-8) = 3
#   p = (5, 1, 0),   q = p - Q = (5, 1, 0),   w = n/(n.n) = (0, 0, 1/8)
#   q x v = (0, 0, 10):   alpha = 10/8 = 5/4
#   u x q = (0, 0, 4):    beta = 4/8 = 1/2
#   alpha > 1: p lies beyond the edge alpha = 1 (from Q + u to Q + u + v,
#   the line x = 4): a miss, though the plane is hit at t = 3.
#
# status: 1
exec raycalc "$@" quad o=5,1,3 d=0,0,-1 Q=0,0,0 u=4,0,0 v=0,2,0
