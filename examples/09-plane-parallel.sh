# Plane: a ray parallel to the plane (no hit)
#
# Exercise.  Ray o = (0, 0, 0), d = (1, 1, 0); plane n = (0, 0, 1), D = 2
# (the plane z = 2).  Compute the intersection.
#
# Solution:
#   numerator    = D - o.n = 2 - 0     = 2
#   denominator  = d.n     = 0         : d is perpendicular to n
# d.n = 0 has two cases; here the numerator is not 0, so o is not in the
# plane: the ray is parallel to it and never meets it.  No hit.
#
# status: 1
exec raycalc "$@" plane o=0,0,0 d=1,1,0 n=0,0,1 D=2
