# Box: a zero direction component, origin outside the two planes (miss)
#
# Exercise.  Ray o = (-2, 5, 1), d = (2, 0, 1); box min = (0, 0, 0),
# max = (4, 4, 4).  Does the ray hit the box?
#
# Solution:
#   x: t_at_min = (0 + 2)/2 = 1      t_at_max = (4 + 2)/2 = 3      near 1, far 3
#   y: d_y = 0: no division.  o_y = 5 > max_y = 4 and y never changes, so
#      the ray is never inside this slab: empty, near +inf, far -inf
#   z: t_at_min = (0 - 1)/1 = -1     t_at_max = (4 - 1)/1 = 3      near -1, far 3
#   t_min = max(1, +inf, -1) = +inf
#   t_max = min(3, -inf, 3)  = -inf
#   t_min > t_max: miss (the ray runs above the box, at y = 5).
#
# status: 1
exec raycalc "$@" box o=-2,5,1 d=2,0,1 min=0,0,0 max=4,4,4
