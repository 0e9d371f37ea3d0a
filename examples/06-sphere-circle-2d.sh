# Sphere in 2D: a ray against a circle
#
# Exercise.  In the plane, a ray starts at o = (-6, 4) with direction
# d = (1, 0).  Where does it first meet the circle with centre c = (2, 1)
# and radius r = 5?
#
# Solution (the same quadratic, with 2-component vectors):
#   o - c = (-8, 3)
#   a     = d.d             = 1
#   b     = 2 d.(o - c)     = 2 (-8)            = -16
#   c     = |o - c|^2 - r^2 = 64 + 9 - 25       = 48
#   disc  = b^2 - 4 a c     = 256 - 192         = 64 > 0: two points
#   t1    = (16 - 8)/2      = 4                   p1 = (-2, 4)
#   t2    = (16 + 8)/2      = 12                  p2 = (6, 4)
#   check: |p1 - c|^2 = 16 + 9 = 25 = r^2.
#
# expect: 4 -2 4
# status: 0
exec raycalc "$@" sphere o=-6,4 d=1,0 c=2,1 r=5
