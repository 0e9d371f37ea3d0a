# Cylinder (finite, open: caps=no): the ray enters through the open top
#
# Exercise.  29's ray o = (0, 0, 5), d = (1/4, 0, -1) and cylinder (r = 1
# around the z axis, from z = 0 to z = 2), but without its caps: a tube,
# as The Ray Tracer Challenge's truncated cylinders.  Where does the ray
# first hit it?
#
# Solution.  The side as in 29: t1,2 = -4, 4, with heights z = 9 (not in
# [0, 2]: no) and z = 1 (in: yes, at (1, 0, 1)).  The top plane z = 2 is
# still crossed at t = 3, within the radius (x = 3/4), but an open tube
# has no cap there: the ray passes through the opening.  The one hit is
# the side at t = 4, where the line leaves the infinite cylinder, so the
# ray meets the tube's inner, back face (n = (1, 0, 0), d.n = 1/4 > 0).
#
# expect: 4 1 0 1
# status: 0
exec raycalc "$@" cylinder o=0,0,5 d=1/4,0,-1 c=0,0,0 axis=0,0,1 h=2 r=1 caps=no
