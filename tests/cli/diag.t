# diag.t: errors that teach (raycalc(1), DIAGNOSTICS and NUMBERS): input
# that a student types by mistake gets a message saying what was seen and
# the accepted form; U+2212 is a minus sign; untrusted bytes are shown
# escaped.  Expected lines are written from the man page, not pasted.

# --- 1. U+2212 (UTF-8 e2 88 92), the minus sign raycalc prints ---------
test diag-1.1 U+2212 in a vector component is a minus sign
$ raycalc -q sphere o=0,0,−5 d=0,0,1
> 4 0 0 -1
? 0

test diag-1.2 U+2212 in both parts of a fraction: (-1)/(-2) = 1/2
$ raycalc -q sphere o=0,0,−5 d=0,0,1 r=−1/−2
> 4.5 0 0 -0.5
? 0

test diag-1.3 U+2212 in an exponent: 1e−1 = 0.1, inside the unit sphere
$ raycalc -q sphere o=0,0,1e−1 d=0,0,1
> 0.9 0 0 1
? 0

test diag-1.4 the exact engine reads U+2212 too: t = 9/2
$ raycalc --exact --json sphere o=0,0,−5 d=0,0,1 r=1/2
~ "t_exact":"9/2"
? 0

test diag-1.5 two minus signs are still not a number
$ raycalc sphere o=0,0,−−5 d=0,0,1
! raycalc: o=0,0,−−5: not a number
? 2
