# Triangle: the ray hits inside the triangle
#
# Exercise.  Ray o = (0, 0, 0), d = (1, 1, 2); triangle A = (1, 0, 0),
# B = (0, 1, 0), C = (0, 0, 1).  Does the ray hit the triangle?  Where?
#
# Solution (notes: first the plane of the triangle, then inside-outside).
# Plane:
#   AB = B - A = (-1, 1, 0)      AC = C - A = (-1, 0, 1)
#   normal N = AB x AC = (1*1 - 0*0, 0*(-1) - (-1)*1, (-1)*0 - 1*(-1))
#                      = (1, 1, 1)
#   D = A.N = 1
#   d.N = 1 + 1 + 2 = 4   (not 0: not parallel)
#   t = (D - o.N)/(d.N) = (1 - 0)/4 = 1/4 = 0.25
#   P = o + t d = (0.25, 0.25, 0.5)
# Inside-outside test:
#   1) edges   AB = (-1, 1, 0)   BC = C - B = (0, -1, 1)   CA = A - C = (1, 0, -1)
#   2) to P    AP = (-3/4, 1/4, 1/2)  BP = (1/4, -3/4, 1/2)  CP = (1/4, 1/4, -1/2)
#   3) cross0 = AB x AP = (1/2, 1/2, 1/2)     cross0.N = 3/2
#      cross1 = BC x BP = (1/4, 1/4, 1/4)     cross1.N = 3/4
#      cross2 = CA x CP = (1/4, 1/4, 1/4)     cross2.N = 3/4
#   4) all three >= 0: P is inside.
# Barycentric (each cross.N over N.N = 3): lambda_A = (cross1.N)/3 = 1/4,
# lambda_B = (cross2.N)/3 = 1/4, lambda_C = (cross0.N)/3 = 1/2;
# check: 1/4 A + 1/4 B + 1/2 C = (1/4, 1/4, 1/2) = P.
#
# expect: 0.25 0.25 0.25 0.5
# status: 0
exec raycalc "$@" triangle o=0,0,0 d=1,1,2 A=1,0,0 B=0,1,0 C=0,0,1
