# Disk: a hit inside the rim
#
# Exercise.  Ray o = (2, 1, 6), d = (0, 0, -2); disk with centre
# c = (1, 1, 2), normal n = (0, 0, 1) and radius r = 2.  Where does the
# ray meet the disk?
#
# Solution (the plane through c, then the distance from the centre):
#   D           = c.n             = 2
#   numerator   = n.(c - o)       = (0, 0, 1).(-1, 0, -4) = -4
#   denominator = n.d             = -2   (not 0: not parallel)
#   t           = -4 / -2         = 2
#   p           = o + 2 d         = (2, 1, 2)
#   p - c       = (1, 0, 0),  |p - c|^2 = 1 <= r^2 = 4: inside.
#
# expect: 2 2 1 2
# status: 0
exec raycalc "$@" disk o=2,1,6 d=0,0,-2 c=1,1,2 n=0,0,1 r=2
