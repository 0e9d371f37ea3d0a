# Box: the box lies behind the ray origin (t_max < 0: no hit)
#
# Exercise.  Ray o = (4, 1, 1), d = (1, 0, 0); box min = (0, 0, 0),
# max = (2, 2, 2).  Does the ray hit the box?
#
# Solution:
#   x: t_at_min = (0 - 4)/1 = -4     t_at_max = (2 - 4)/1 = -2     near -4, far -2
#   y: d_y = 0, 0 <= o_y = 1 <= 2: every t, near -inf, far +inf
#   z: d_z = 0, 0 <= o_z = 1 <= 2: every t, near -inf, far +inf
#   t_min = max(-4, -inf, -inf) = -4
#   t_max = min(-2, +inf, +inf) = -2
#   t_min <= t_max, so the line meets the box, but t_max < 0: the whole
#   box is behind the origin.  (This is the second test; the notes'
#   "t_min > t_max or t_max < t_min" tests the first one twice.)  No hit.
#
# status: 1
exec raycalc "$@" box o=4,1,1 d=1,0,0 min=0,0,0 max=2,2,2
