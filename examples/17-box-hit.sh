# Box: a ray that enters through a face (hit)
#
# Exercise.  Ray o = (-2, 1, 1), d = (2, 1/2, 1/2); axis-aligned box with
# min = (0, 0, 0) and max = (4, 2, 3).  Where does the ray enter the box?
#
# Solution (notes: per axis t at the min and the max plane, t = (min - o)/d,
# ordered into t_near <= t_far; then t_min = max of t_near, t_max = min
# of t_far).
#   x: t_at_min = (0 + 2)/2   = 1    t_at_max = (4 + 2)/2   = 3   near 1, far 3
#   y: t_at_min = (0 - 1)/0.5 = -2   t_at_max = (2 - 1)/0.5 = 2   near -2, far 2
#   z: t_at_min = (0 - 1)/0.5 = -2   t_at_max = (3 - 1)/0.5 = 4   near -2, far 4
#   t_min = max(1, -2, -2) = 1   (x)
#   t_max = min(3, 2, 4)   = 2   (y)
#   t_min <= t_max and t_max >= 0: hit.  t_min >= 0, so the entry is the hit:
#   p = o + 1 d = (0, 1.5, 1.5)   (on the face x = 0); exit at t = 2, (2, 2, 2).
#
# expect: 1 0 1.5 1.5
# status: 0
exec raycalc "$@" box o=-2,1,1 d=2,1/2,1/2 min=0,0,0 max=4,2,3
