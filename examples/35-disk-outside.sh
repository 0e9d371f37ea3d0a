# Disk: the plane is hit, the disk is not
#
# Exercise.  Ray o = (0, 0, 0), d = (1, 1, 1); disk with centre
# c = (1, 2, 0), normal n = (1, 1, 1) and radius r = 1.  Does the ray
# hit the disk?
#
# Solution:
#   D           = c.n             = 1 + 2 + 0 = 3
#   numerator   = n.(c - o)       = 3
#   denominator = n.d             = 3
#   t           = 3 / 3           = 1
#   p           = o + 1 d         = (1, 1, 1)   (p.n = 3 = D: on the plane)
#   p - c       = (0, -1, 1),  |p - c|^2 = 2 > r^2 = 1: outside the rim.
# The ray meets the disk's plane outside the disk: a miss.
#
# status: 1
exec raycalc "$@" disk o=0,0,0 d=1,1,1 c=1,2,0 n=1,1,1 r=1
