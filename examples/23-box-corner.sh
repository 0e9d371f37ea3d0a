# Box: a ray that just touches a corner (t_min = t_max: still a hit)
#
# Exercise.  Ray o = (3, 1, 3), d = (-1, 1, -1); box min = (0, 0, 0),
# max = (2, 2, 2).  Does the ray hit the box?
#
# Solution:
#   x: t_at_min = (0 - 3)/(-1) = 3   t_at_max = (2 - 3)/(-1) = 1   swapped: near 1, far 3
#   y: t_at_min = (0 - 1)/1 = -1     t_at_max = (2 - 1)/1 = 1      near -1, far 1
#   z: t_at_min = (0 - 3)/(-1) = 3   t_at_max = (2 - 3)/(-1) = 1   swapped: near 1, far 3
#   t_min = max(1, -1, 1) = 1
#   t_max = min(3, 1, 3)  = 1
#   t_min = t_max = 1: the ray is in all three slabs only at t = 1, at the
#   corner p = (2, 2, 2).  Faces, edges and corners belong to the box
#   (the test is t_min > t_max for a miss, not >=): a hit.
#
# expect: 1 2 2 2
# status: 0
exec raycalc "$@" box o=3,1,3 d=-1,1,-1 min=0,0,0 max=2,2,2
