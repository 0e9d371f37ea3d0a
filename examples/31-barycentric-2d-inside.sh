# Barycentric coordinates in 2D: a point inside, with fractions
#
# Exercise.  Triangle A = (1, 1), B = (5, 2), C = (2, 5) and the point
# P = (3, 27/8).  Compute lambda1, lambda2, lambda3 (for A, B, C) and
# decide whether P lies inside the triangle.
#
# Solution (the notes' formulas):
#   AB = B - A = (4, 1)     AC = C - A = (1, 4)     AP = P - A = (2, 19/8)
#   denominator = AC_x AB_y - AC_y AB_x = 1*1 - 4*4           = -15
#   lambda2 = (AC_x AP_y - AC_y AP_x)/den = (19/8 - 8)/(-15)
#           = (-45/8)/(-15)                                    = 3/8
#   lambda3 = (AP_x AB_y - AP_y AB_x)/den = (2 - 19/2)/(-15)
#           = (-15/2)/(-15)                                    = 1/2
#   lambda1 = 1 - lambda2 - lambda3 = 1 - 3/8 - 1/2            = 1/8
#   check: 1/8 (1, 1) + 3/8 (5, 2) + 1/2 (2, 5) = (3, 27/8) = P.
# All three lambda >= 0: P is inside.
#
# expect: 0.125 0.375 0.5
# status: 0
exec raycalc "$@" barycentric A=1,1 B=5,2 C=2,5 p=3,27/8
