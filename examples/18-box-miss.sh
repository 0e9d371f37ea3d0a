# Box: a ray that passes the box (miss: t_min > t_max)
#
# Exercise.  Ray o = (0, 0, 0), d = (1, 1/2, 1/4); box min = (1, 1, 1),
# max = (3, 3, 3).  Does the ray hit the box?
#
# Solution:
#   x: t_at_min = (1 - 0)/1    = 1   t_at_max = (3 - 0)/1    = 3    near 1, far 3
#   y: t_at_min = (1 - 0)/0.5  = 2   t_at_max = (3 - 0)/0.5  = 6    near 2, far 6
#   z: t_at_min = (1 - 0)/0.25 = 4   t_at_max = (3 - 0)/0.25 = 12   near 4, far 12
#   t_min = max(1, 2, 4)  = 4
#   t_max = min(3, 6, 12) = 3
#   t_min > t_max: the ray leaves the x slab (t = 3) before it enters the
#   z slab (t = 4); it is never inside all three slabs at once.  Miss.
#
# status: 1
exec raycalc "$@" box o=0,0,0 d=1,1/2,1/4 min=1,1,1 max=3,3,3
