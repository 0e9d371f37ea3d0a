# Barycentric coordinates in 3D: a point of a tilted triangle
#
# Exercise.  Triangle A = (0, 0, 2), B = (4, 0, 0), C = (0, 4, 0) and the
# point P = (1, 1, 1).  Compute lambda1, lambda2, lambda3.
#
# Solution.  The notes' formulas are 2D; in 3D use area ratios, each
# sub-triangle's cross product dotted with N = AB x AC over N.N:
#   AB = (4, 0, -2)   AC = (0, 4, -2)
#   N  = AB x AC = (0*(-2) - (-2)*4, (-2)*0 - 4*(-2), 4*4 - 0*0) = (8, 8, 16)
#   N.N = 64 + 64 + 256 = 384;  (P - A).N = 8 + 8 - 16 = 0: P is in the plane
#   lambda1 = (BC x BP).N / N.N = (4, 4, 8).N / 384 = 192/384 = 1/2
#   lambda2 = (CA x CP).N / N.N = (2, 2, 4).N / 384 =  96/384 = 1/4
#   lambda3 = (AB x AP).N / N.N = (2, 2, 4).N / 384 =  96/384 = 1/4
# Or drop the dominant axis of N (z) and use the 2D formulas on
#   A' = (0, 0), B' = (4, 0), C' = (0, 4), P' = (1, 1):
#   den = 0*0 - 4*4 = -16, lambda2 = (0*1 - 4*1)/(-16) = 1/4,
#   lambda3 = (1*0 - 1*4)/(-16) = 1/4, lambda1 = 1/2: the same.
#   check: 1/2 (0, 0, 2) + 1/4 (4, 0, 0) + 1/4 (0, 4, 0) = (1, 1, 1) = P.
# All >= 0: inside.
#
# expect: 0.5 0.25 0.25
# status: 0
exec raycalc "$@" barycentric A=0,0,2 B=4,0,0 C=0,4,0 p=1,1,1
