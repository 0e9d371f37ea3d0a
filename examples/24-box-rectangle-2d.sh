# Box in 2D: a ray against a rectangle
#
# Exercise.  In the plane, ray o = (-2, 4), d = (4, -2); rectangle
# min = (0, 0), max = (4, 2).  Where does the ray enter the rectangle?
#
# Solution (the same slabs, with lines instead of planes):
#   x: t_at_min = (0 + 2)/4 = 0.5    t_at_max = (4 + 2)/4 = 1.5    near 0.5, far 1.5
#   y: t_at_min = (0 - 4)/(-2) = 2   t_at_max = (2 - 4)/(-2) = 1   swapped: near 1, far 2
#   t_min = max(0.5, 1) = 1
#   t_max = min(1.5, 2) = 1.5
#   hit at t = 1: p = (-2 + 4, 4 - 2) = (2, 2)  (top side y = 2);
#   exit at t = 1.5, (4, 1).
#
# expect: 1 2 2
# status: 0
exec raycalc "$@" box o=-2,4 d=4,-2 min=0,0 max=4,2
