# Barycentric coordinates in 2D: a point outside
#
# Exercise.  Triangle A = (1, 1), B = (5, 2), C = (2, 5) and the point
# P = (6, 6).  Compute the barycentric coordinates; is P inside?
#
# Solution:
#   AB = (4, 1)     AC = (1, 4)     AP = (5, 5)
#   denominator = AC_x AB_y - AC_y AB_x = 1 - 16             = -15
#   lambda2 = (AC_x AP_y - AC_y AP_x)/den = (5 - 20)/(-15)    = 1
#   lambda3 = (AP_x AB_y - AP_y AB_x)/den = (5 - 20)/(-15)    = 1
#   lambda1 = 1 - 1 - 1                                        = -1
#   check: -(1, 1) + (5, 2) + (2, 5) = (6, 6) = P.
# lambda1 < 0: P lies beyond the edge BC, outside the triangle.
#
# expect: -1 1 1
# status: 1
exec raycalc "$@" barycentric A=1,1 B=5,2 C=2,5 p=6,6
