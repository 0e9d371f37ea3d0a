# Box: a zero direction component, origin between the two planes (hit)
#
# Exercise.  Ray o = (-2, 1, 1), d = (2, 0, 1); box min = (0, 0, 0),
# max = (4, 4, 4).  Where does the ray enter the box?
#
# Solution:
#   x: t_at_min = (0 + 2)/2 = 1      t_at_max = (4 + 2)/2 = 3      near 1, far 3
#   y: d_y = 0: no division.  o_y = 1 lies between min_y = 0 and max_y = 4,
#      so the ray is inside this slab for every t: near -inf, far +inf
#   z: t_at_min = (0 - 1)/1 = -1     t_at_max = (4 - 1)/1 = 3      near -1, far 3
#   t_min = max(1, -inf, -1) = 1
#   t_max = min(3, +inf, 3)  = 3
#   hit at t = 1: p = (0, 1, 2)  (face x = 0).
#
# expect: 1 0 1 2
# status: 0
exec raycalc "$@" box o=-2,1,1 d=2,0,1 min=0,0,0 max=4,4,4
