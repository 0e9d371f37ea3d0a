# Sphere: a ray that enters and leaves the sphere (two hits)
#
# Exercise.  A ray starts at o = (-9, 4, 1) and has direction d = (2, 0, 0).
# Where does it first hit the sphere with centre c = (1, 1, 1) and radius
# r = 5?  Give t and the point.
#
# Solution (notes: insert r(t) = o + t d into |p - c|^2 = r^2 and solve the
# quadratic a t^2 + b t + c = 0 with the Mitternachtsformel).
#   o - c = (-9 - 1, 4 - 1, 1 - 1)                = (-10, 3, 0)
#   a     = d.d          = 2*2 + 0 + 0             = 4
#   b     = 2 d.(o - c)  = 2 (2*(-10) + 0*3 + 0*0) = -40
#   c     = |o - c|^2 - r^2 = 100 + 9 + 0 - 25     = 84
#   disc  = b^2 - 4 a c  = 1600 - 1344             = 256 > 0: two points
#   t1    = (-b - sqrt(disc)) / (2a) = (40 - 16)/8 = 3
#   t2    = (-b + sqrt(disc)) / (2a) = (40 + 16)/8 = 7
#   p1    = o + 3 d = (-9 + 6, 4, 1)               = (-3, 4, 1)
#   p2    = o + 7 d = (-9 + 14, 4, 1)              = (5, 4, 1)
#   check: |p1 - c|^2 = 16 + 9 + 0 = 25 = r^2.
# Both t are >= 0; the nearer, t = 3, is the hit.
# (The notes' shortcut t = (-o +- 1)/d divides by a vector and only holds
# for a unit sphere at the origin with o parallel to d: do not use it.)
#
# Variant with an irrational answer: o = (0, 1/2, -5), d = (0, 0, 1),
# c = (0, 0, 0), r = 5/2 gives a = 1, b = -10, c = 25 + 1/4 - 25/4 = 19,
# disc = 100 - 76 = 24, t1 = 5 - sqrt(6) = 2.5505102572168219 (17 digits),
# p1 = (0, 0.5, -sqrt(6)) = (0, 0.5, -2.4494897427831781).
#
# expect: 3 -3 4 1
# status: 0
exec raycalc "$@" sphere o=-9,4,1 d=2,0,0 c=1,1,1 r=5
