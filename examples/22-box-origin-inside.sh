# Box: the ray starts inside the box (the exit point is the hit)
#
# Exercise.  Ray o = (1, 2, 3), d = (1, 1, -1); box min = (0, 0, 0),
# max = (4, 4, 4).  Where does the ray leave the box?
#
# Solution:
#   x: t_at_min = (0 - 1)/1 = -1     t_at_max = (4 - 1)/1 = 3      near -1, far 3
#   y: t_at_min = (0 - 2)/1 = -2     t_at_max = (4 - 2)/1 = 2      near -2, far 2
#   z: t_at_min = (0 - 3)/(-1) = 3   t_at_max = (4 - 3)/(-1) = -1
#      d_z < 0: swapped, near -1, far 3
#   t_min = max(-1, -2, -1) = -1
#   t_max = min(3, 2, 3)    = 2
#   t_min <= t_max, t_max >= 0: hit.  t_min < 0 <= t_max: the origin is
#   inside; the entry lies behind it, the hit is the exit at t_max = 2:
#   p = (3, 4, 1)  (face y = max_y).
#
# expect: 2 3 4 1
# status: 0
exec raycalc "$@" box o=1,2,3 d=1,1,-1 min=0,0,0 max=4,4,4
