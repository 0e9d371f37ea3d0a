# Triangle: the ray runs parallel to the triangle's plane (no hit)
#
# Exercise.  Ray o = (0, 0, 1), d = (1, 1, 0); triangle A = (0, 0, 0),
# B = (4, 0, 0), C = (0, 4, 0).  Does the ray hit the triangle?
#
# Solution.
#   AB = (4, 0, 0)   AC = (0, 4, 0)   N = AB x AC = (0, 0, 16)   D = A.N = 0
#   d.N = 0: the direction is perpendicular to the normal, the ray is
#   parallel to the plane (and o.N = 16 is not D: it is not in the plane).
# No intersection with the plane, so no inside-outside test is needed.
#
# status: 1
exec raycalc "$@" triangle o=0,0,1 d=1,1,0 A=0,0,0 B=4,0,0 C=0,4,0
