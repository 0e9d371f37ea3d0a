# Triangle: the ray meets the plane outside the triangle (no hit)
#
# Exercise.  Ray o = (0, 0, 0), d = (2, -1, 1); triangle A = (1, 0, 0),
# B = (0, 1, 0), C = (0, 0, 1).  Does the ray hit the triangle?
#
# Solution.
# Plane:
#   AB = (-1, 1, 0)   AC = (-1, 0, 1)   N = AB x AC = (1, 1, 1)   D = A.N = 1
#   d.N = 2 - 1 + 1 = 2
#   t = (D - o.N)/(d.N) = 1/2 = 0.5
#   P = o + t d = (1, -0.5, 0.5)        (check: P.N = 1 = D)
# Inside-outside test:
#   1) edges   AB = (-1, 1, 0)   BC = (0, -1, 1)   CA = (1, 0, -1)
#   2) to P    AP = (0, -1/2, 1/2)   BP = (1, -3/2, 1/2)   CP = (1, -1/2, -1/2)
#   3) cross0 = AB x AP = (1/2, 1/2, 1/2)       cross0.N = 3/2
#      cross1 = BC x BP = (1, 1, 1)             cross1.N = 3
#      cross2 = CA x CP = (-1/2, -1/2, -1/2)    cross2.N = -3/2 < 0
#   4) cross2.N is negative: P lies on the outer side of edge CA: outside.
# Barycentric: lambda = (3, -3/2, 3/2)/3 = (1, -0.5, 0.5); lambda_B < 0.
# The ray passes the plane at t = 0.5 but misses the triangle.
#
# status: 1
exec raycalc "$@" triangle o=0,0,0 d=2,-1,1 A=1,0,0 B=0,1,0 C=0,0,1
