# Box: a negative direction component (the slab's two t are swapped)
#
# Exercise.  Ray o = (6, 1, 2), d = (-2, 1, 1/2); box min = (0, 0, 0),
# max = (4, 4, 4).  Where does the ray enter the box?
#
# Solution:
#   x: t_at_min = (0 - 6)/(-2) = 3   t_at_max = (4 - 6)/(-2) = 1
#      d_x < 0: the plane max_x is reached first: swapped, near 1, far 3
#   y: t_at_min = (0 - 1)/1 = -1     t_at_max = (4 - 1)/1 = 3      near -1, far 3
#   z: t_at_min = (0 - 2)/0.5 = -4   t_at_max = (4 - 2)/0.5 = 4    near -4, far 4
#   t_min = max(1, -1, -4) = 1
#   t_max = min(3, 3, 4)   = 3
#   hit at t = 1: p = (6 - 2, 1 + 1, 2 + 0.5) = (4, 2, 2.5)  (face x = max_x).
# Without the swap (taking t_at_min as t_min, as the notes' formulas read)
# t_min = max(3, -1, -4) = 3 > t_max = min(1, 3, 4) = 1 and the hit would
# wrongly be reported as a miss.
#
# expect: 1 4 2 2.5
# status: 0
exec raycalc "$@" box o=6,1,2 d=-2,1,1/2 min=0,0,0 max=4,4,4
