# Triangle: the ray hits exactly on an edge (counts as inside)
#
# Exercise.  Ray o = (1, 1, 2), d = (1, 1, -2); triangle A = (0, 0, 0),
# B = (4, 0, 0), C = (0, 4, 0).  Does the ray hit the triangle?
#
# Solution.
# Plane:
#   AB = (4, 0, 0)   AC = (0, 4, 0)   N = AB x AC = (0, 0, 16)   D = A.N = 0
#   d.N = -32
#   t = (D - o.N)/(d.N) = (0 - 32)/(-32) = 1
#   P = o + t d = (2, 2, 0)
# Inside-outside test:
#   1) edges   AB = (4, 0, 0)   BC = (-4, 4, 0)   CA = (0, -4, 0)
#   2) to P    AP = (2, 2, 0)   BP = (-2, 2, 0)   CP = (2, -2, 0)
#   3) cross0 = AB x AP = (0, 0, 8)     cross0.N = 128
#      cross1 = BC x BP = (0, 0, 0)     cross1.N = 0
#      cross2 = CA x CP = (0, 0, 8)     cross2.N = 128
#   4) all >= 0: inside.  cross1.N = 0 means P lies on edge BC.  (The notes
#      say "positive"; with > 0 instead of >= 0 an edge hit would be lost and
#      a ray could slip through the crack between two triangles.)
# Barycentric (over N.N = 256): lambda = (0, 1/2, 1/2).
#
# expect: 1 2 2 0
# status: 0
exec raycalc "$@" triangle o=1,1,2 d=1,1,-2 A=0,0,0 B=4,0,0 C=0,4,0
