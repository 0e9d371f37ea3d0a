# Quad: the ray hits a tilted parallelogram (Ray Tracing: The Next Week)
#
# Exercise.  Ray o = (1, 2, 4), d = (0, 0, -1); the quad with corner
# Q = (0, 0, 0) and edges u = (4, 0, 0), v = (0, 4, 2), the points
# Q + alpha u + beta v, 0 <= alpha, beta <= 1.  Does the ray hit it?
# Where, and at which alpha, beta?
#
# Solution (the book: the plane, the point, then alpha and beta).
# Plane:
#   n = u x v = (0*2 - 0*4, 0*0 - 4*2, 4*4 - 0*0) = (0, -8, 16)
#   D = n.Q = 0
#   n.o = -16 + 64 = 48,   n.d = -16   (not 0: not parallel)
#   t = (D - n.o)/(n.d) = -48/-16 = 3
#   p = o + t d = (1, 2, 1)
# alpha, beta:
#   q = p - Q = (1, 2, 1)
#   n.n = 64 + 256 = 320,   w = n/(n.n) = (0, -1/40, 1/20)
#   q x v = (2*2 - 1*4, 1*0 - 1*2, 1*4 - 2*0) = (0, -2, 4)
#   alpha = w.(q x v) = 2/40 + 4/20 = 1/4
#   u x q = (0*1 - 0*2, 0*1 - 4*1, 4*2 - 0*1) = (0, -4, 8)
#   beta = w.(u x q) = 4/40 + 8/20 = 1/2
#   0 <= 1/4 <= 1 and 0 <= 1/2 <= 1: inside.
# Check: Q + u/4 + v/2 = (1, 2, 1) = p.
#
# expect: 3 1 2 1
# status: 0
exec raycalc "$@" quad o=1,2,4 d=0,0,-1 Q=0,0,0 u=4,0,0 v=0,4,2
