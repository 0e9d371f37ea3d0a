# errors.t: every bad-input class of raycalc(1), DIAGNOSTICS.  Exit status 2, nothing
# on stdout (also with --json and --brief), one stderr line
# "raycalc: NAME=VALUE: problem" naming the word at fault.  Each class is
# checked in default (N.1), --json (N.2) and --brief (N.3) modes.

# The documented messages (man page DIAGNOSTICS), exact.
test errors-1.1 radius -1: documented message
$ raycalc sphere o=0,0,-5 d=0,0,1 r=-1
! raycalc: r=-1: radius must be positive
? 2

test errors-1.2 radius -1 with --json: stdout empty
$ raycalc --json sphere o=0,0,-5 d=0,0,1 r=-1
! raycalc: r=-1: radius must be positive
? 2

test errors-1.3 radius -1 with --brief
$ raycalc --brief sphere o=0,0,-5 d=0,0,1 r=-1
! raycalc: r=-1: radius must be positive
? 2

test errors-1.4 four components: documented message
$ raycalc sphere o=1,2,3,4 d=0,0,1
! raycalc: o=1,2,3,4: expected 2 or 3 components
? 2

test errors-1.5 division by zero: documented message
$ raycalc sphere o=0,0,-5 d=1/0,0,1
! raycalc: d=1/0,0,1: division by zero
? 2

# Exactly one stderr line, starting "raycalc: " (counted by awk).
test errors-1.6 exactly one stderr line starting with raycalc:
$ raycalc --json sphere o=0,0,-5 d=0,0,1 r=-1 2>&1 >/dev/null | awk '/^raycalc: /{n++} END{print NR, n+0}'
> 1 1
? 0

test errors-1.7 exactly one stderr line for an unknown primitive
$ raycalc spheer o=0,0,-5 d=0,0,1 2>&1 >/dev/null | awk '/^raycalc: /{n++} END{print NR, n+0}'
> 1 1
? 0

test errors-1.8 exactly one stderr line for a missing parameter
$ raycalc --brief sphere d=0,0,1 2>&1 >/dev/null | awk '/^raycalc: /{n++} END{print NR, n+0}'
> 1 1
? 0

# --- unknown primitive or name ---

test errors-2.1 unknown primitive (default)
$ raycalc spheer o=0,0,-5 d=0,0,1
!~ raycalc: 
!~ spheer
? 2

test errors-2.2 unknown primitive (--json)
$ raycalc --json spheer o=0,0,-5 d=0,0,1
!~ raycalc: 
!~ spheer
? 2

test errors-2.3 unknown primitive (--brief)
$ raycalc --brief spheer o=0,0,-5 d=0,0,1
!~ raycalc: 
!~ spheer
? 2

test errors-3.1 unknown parameter name (default)
$ raycalc sphere o=0,0,-5 d=0,0,1 q=1
!~ raycalc: 
!~ q=1
? 2

test errors-3.2 unknown parameter name (--json)
$ raycalc --json sphere o=0,0,-5 d=0,0,1 q=1
!~ raycalc: 
!~ q=1
? 2

test errors-3.3 unknown parameter name (--brief)
$ raycalc --brief sphere o=0,0,-5 d=0,0,1 q=1
!~ raycalc: 
!~ q=1
? 2

# Names are case-sensitive: O is not o.

test errors-4.1 names are case-sensitive (default)
$ raycalc sphere O=0,0,-5 d=0,0,1
!~ raycalc: 
!~ O=0,0,-5
? 2

test errors-4.2 names are case-sensitive (--json)
$ raycalc --json sphere O=0,0,-5 d=0,0,1
!~ raycalc: 
!~ O=0,0,-5
? 2

test errors-4.3 names are case-sensitive (--brief)
$ raycalc --brief sphere O=0,0,-5 d=0,0,1
!~ raycalc: 
!~ O=0,0,-5
? 2

# barycentric takes no ray.

test errors-5.1 ray parameter for barycentric (default)
$ raycalc barycentric A=1,1 B=3,1 C=1,5 p=2,2 o=0,0
!~ raycalc: 
!~ o=0,0
? 2

test errors-5.2 ray parameter for barycentric (--json)
$ raycalc --json barycentric A=1,1 B=3,1 C=1,5 p=2,2 o=0,0
!~ raycalc: 
!~ o=0,0
? 2

test errors-5.3 ray parameter for barycentric (--brief)
$ raycalc --brief barycentric A=1,1 B=3,1 C=1,5 p=2,2 o=0,0
!~ raycalc: 
!~ o=0,0
? 2

# --- missing parameters ---

test errors-6.1 missing origin (default)
$ raycalc sphere d=0,0,1
!~ raycalc: 
? 2

test errors-6.2 missing origin (--json)
$ raycalc --json sphere d=0,0,1
!~ raycalc: 
? 2

test errors-6.3 missing origin (--brief)
$ raycalc --brief sphere d=0,0,1
!~ raycalc: 
? 2

test errors-7.1 missing direction (default)
$ raycalc box o=0,0,0 min=0,0,0 max=1,1,1
!~ raycalc: 
? 2

test errors-7.2 missing direction (--json)
$ raycalc --json box o=0,0,0 min=0,0,0 max=1,1,1
!~ raycalc: 
? 2

test errors-7.3 missing direction (--brief)
$ raycalc --brief box o=0,0,0 min=0,0,0 max=1,1,1
!~ raycalc: 
? 2

test errors-8.1 plane without normal (default)
$ raycalc plane o=0,0,0 d=0,0,1 D=1
!~ raycalc: 
? 2

test errors-8.2 plane without normal (--json)
$ raycalc --json plane o=0,0,0 d=0,0,1 D=1
!~ raycalc: 
? 2

test errors-8.3 plane without normal (--brief)
$ raycalc --brief plane o=0,0,0 d=0,0,1 D=1
!~ raycalc: 
? 2
# Neither D nor p.

test errors-9.1 plane without D or p (default)
$ raycalc plane o=0,0,0 d=0,0,1 n=0,0,1
!~ raycalc: 
? 2

test errors-9.2 plane without D or p (--json)
$ raycalc --json plane o=0,0,0 d=0,0,1 n=0,0,1
!~ raycalc: 
? 2

test errors-9.3 plane without D or p (--brief)
$ raycalc --brief plane o=0,0,0 d=0,0,1 n=0,0,1
!~ raycalc: 
? 2

test errors-10.1 triangle without C (default)
$ raycalc triangle o=0,0,0 d=0,0,1 A=1,0,0 B=0,1,0
!~ raycalc: 
? 2

test errors-10.2 triangle without C (--json)
$ raycalc --json triangle o=0,0,0 d=0,0,1 A=1,0,0 B=0,1,0
!~ raycalc: 
? 2

test errors-10.3 triangle without C (--brief)
$ raycalc --brief triangle o=0,0,0 d=0,0,1 A=1,0,0 B=0,1,0
!~ raycalc: 
? 2

test errors-11.1 box without max (default)
$ raycalc box o=0,0,0 d=1,0,0 min=0,0,0
!~ raycalc: 
? 2

test errors-11.2 box without max (--json)
$ raycalc --json box o=0,0,0 d=1,0,0 min=0,0,0
!~ raycalc: 
? 2

test errors-11.3 box without max (--brief)
$ raycalc --brief box o=0,0,0 d=1,0,0 min=0,0,0
!~ raycalc: 
? 2

test errors-12.1 barycentric without p (default)
$ raycalc barycentric A=1,1 B=3,1 C=1,5
!~ raycalc: 
? 2

test errors-12.2 barycentric without p (--json)
$ raycalc --json barycentric A=1,1 B=3,1 C=1,5
!~ raycalc: 
? 2

test errors-12.3 barycentric without p (--brief)
$ raycalc --brief barycentric A=1,1 B=3,1 C=1,5
!~ raycalc: 
? 2

# --- repeated parameters (a name and its alias are one parameter) ---

test errors-13.1 repeated parameter (default)
$ raycalc sphere o=0,0,-5 d=0,0,1 r=1 r=2
!~ raycalc: 
!~ r=
? 2

test errors-13.2 repeated parameter (--json)
$ raycalc --json sphere o=0,0,-5 d=0,0,1 r=1 r=2
!~ raycalc: 
!~ r=
? 2

test errors-13.3 repeated parameter (--brief)
$ raycalc --brief sphere o=0,0,-5 d=0,0,1 r=1 r=2
!~ raycalc: 
!~ r=
? 2

test errors-14.1 name and its alias both given (default)
$ raycalc sphere o=0,0,-5 origin=0,0,-4 d=0,0,1
!~ raycalc: 
!~ o
? 2

test errors-14.2 name and its alias both given (--json)
$ raycalc --json sphere o=0,0,-5 origin=0,0,-4 d=0,0,1
!~ raycalc: 
!~ o
? 2

test errors-14.3 name and its alias both given (--brief)
$ raycalc --brief sphere o=0,0,-5 origin=0,0,-4 d=0,0,1
!~ raycalc: 
!~ o
? 2

# --- malformed or non-finite numbers ---

test errors-15.1 not a number (default)
$ raycalc sphere o=0,0,-5 d=0,0,1 r=abc
!~ raycalc: 
!~ r=abc
? 2

test errors-15.2 not a number (--json)
$ raycalc --json sphere o=0,0,-5 d=0,0,1 r=abc
!~ raycalc: 
!~ r=abc
? 2

test errors-15.3 not a number (--brief)
$ raycalc --brief sphere o=0,0,-5 d=0,0,1 r=abc
!~ raycalc: 
!~ r=abc
? 2

test errors-16.1 two decimal points (default)
$ raycalc sphere o=0,0,-5 d=0,0,1 r=1.2.3
!~ raycalc: 
!~ r=1.2.3
? 2

test errors-16.2 two decimal points (--json)
$ raycalc --json sphere o=0,0,-5 d=0,0,1 r=1.2.3
!~ raycalc: 
!~ r=1.2.3
? 2

test errors-16.3 two decimal points (--brief)
$ raycalc --brief sphere o=0,0,-5 d=0,0,1 r=1.2.3
!~ raycalc: 
!~ r=1.2.3
? 2

test errors-17.1 fraction of fractions (default)
$ raycalc sphere o=0,0,-5 d=0,0,1 r=1/2/3
!~ raycalc: 
!~ r=1/2/3
? 2

test errors-17.2 fraction of fractions (--json)
$ raycalc --json sphere o=0,0,-5 d=0,0,1 r=1/2/3
!~ raycalc: 
!~ r=1/2/3
? 2

test errors-17.3 fraction of fractions (--brief)
$ raycalc --brief sphere o=0,0,-5 d=0,0,1 r=1/2/3
!~ raycalc: 
!~ r=1/2/3
? 2

test errors-18.1 hexadecimal (default)
$ raycalc sphere o=0,0,-5 d=0,0,1 r=0x10
!~ raycalc: 
!~ r=0x10
? 2

test errors-18.2 hexadecimal (--json)
$ raycalc --json sphere o=0,0,-5 d=0,0,1 r=0x10
!~ raycalc: 
!~ r=0x10
? 2

test errors-18.3 hexadecimal (--brief)
$ raycalc --brief sphere o=0,0,-5 d=0,0,1 r=0x10
!~ raycalc: 
!~ r=0x10
? 2

test errors-19.1 empty value (default)
$ raycalc sphere o=0,0,-5 d=0,0,1 r=
!~ raycalc: 
!~ r=
? 2

test errors-19.2 empty value (--json)
$ raycalc --json sphere o=0,0,-5 d=0,0,1 r=
!~ raycalc: 
!~ r=
? 2

test errors-19.3 empty value (--brief)
$ raycalc --brief sphere o=0,0,-5 d=0,0,1 r=
!~ raycalc: 
!~ r=
? 2

test errors-20.1 nan (default)
$ raycalc sphere o=0,0,-5 d=0,0,1 r=nan
!~ raycalc: 
!~ r=nan
? 2

test errors-20.2 nan (--json)
$ raycalc --json sphere o=0,0,-5 d=0,0,1 r=nan
!~ raycalc: 
!~ r=nan
? 2

test errors-20.3 nan (--brief)
$ raycalc --brief sphere o=0,0,-5 d=0,0,1 r=nan
!~ raycalc: 
!~ r=nan
? 2

test errors-21.1 inf (default)
$ raycalc sphere o=0,0,-5 d=0,0,1 r=inf
!~ raycalc: 
!~ r=inf
? 2

test errors-21.2 inf (--json)
$ raycalc --json sphere o=0,0,-5 d=0,0,1 r=inf
!~ raycalc: 
!~ r=inf
? 2

test errors-21.3 inf (--brief)
$ raycalc --brief sphere o=0,0,-5 d=0,0,1 r=inf
!~ raycalc: 
!~ r=inf
? 2

test errors-22.1 1e400 overflows (default)
$ raycalc sphere o=0,0,-5 d=0,0,1 r=1e400
!~ raycalc: 
!~ r=1e400
? 2

test errors-22.2 1e400 overflows (--json)
$ raycalc --json sphere o=0,0,-5 d=0,0,1 r=1e400
!~ raycalc: 
!~ r=1e400
? 2

test errors-22.3 1e400 overflows (--brief)
$ raycalc --brief sphere o=0,0,-5 d=0,0,1 r=1e400
!~ raycalc: 
!~ r=1e400
? 2

test errors-23.1 1e-400 underflows to zero (default)
$ raycalc sphere o=0,0,-5 d=0,0,1 r=1e-400
!~ raycalc: 
!~ r=1e-400
? 2

test errors-23.2 1e-400 underflows to zero (--json)
$ raycalc --json sphere o=0,0,-5 d=0,0,1 r=1e-400
!~ raycalc: 
!~ r=1e-400
? 2

test errors-23.3 1e-400 underflows to zero (--brief)
$ raycalc --brief sphere o=0,0,-5 d=0,0,1 r=1e-400
!~ raycalc: 
!~ r=1e-400
? 2

test errors-24.1 nan inside a vector (default)
$ raycalc sphere o=0,nan,-5 d=0,0,1
!~ raycalc: 
!~ o=0,nan,-5
? 2

test errors-24.2 nan inside a vector (--json)
$ raycalc --json sphere o=0,nan,-5 d=0,0,1
!~ raycalc: 
!~ o=0,nan,-5
? 2

test errors-24.3 nan inside a vector (--brief)
$ raycalc --brief sphere o=0,nan,-5 d=0,0,1
!~ raycalc: 
!~ o=0,nan,-5
? 2

test errors-25.1 empty component (default)
$ raycalc sphere o=1,,2 d=0,0,1
!~ raycalc: 
!~ o=1,,2
? 2

test errors-25.2 empty component (--json)
$ raycalc --json sphere o=1,,2 d=0,0,1
!~ raycalc: 
!~ o=1,,2
? 2

test errors-25.3 empty component (--brief)
$ raycalc --brief sphere o=1,,2 d=0,0,1
!~ raycalc: 
!~ o=1,,2
? 2

test errors-26.1 unbalanced parenthesis (default)
$ raycalc sphere 'o=(0,0,-5' d=0,0,1
!~ raycalc: 
!~ o=(0,0,-5
? 2

test errors-26.2 unbalanced parenthesis (--json)
$ raycalc --json sphere 'o=(0,0,-5' d=0,0,1
!~ raycalc: 
!~ o=(0,0,-5
? 2

test errors-26.3 unbalanced parenthesis (--brief)
$ raycalc --brief sphere 'o=(0,0,-5' d=0,0,1
!~ raycalc: 
!~ o=(0,0,-5
? 2

test errors-27.1 space inside a vector (default)
$ raycalc sphere 'o=0, 0, -5' d=0,0,1
!~ raycalc: 
!~ o=0, 0, -5
? 2

test errors-27.2 space inside a vector (--json)
$ raycalc --json sphere 'o=0, 0, -5' d=0,0,1
!~ raycalc: 
!~ o=0, 0, -5
? 2

test errors-27.3 space inside a vector (--brief)
$ raycalc --brief sphere 'o=0, 0, -5' d=0,0,1
!~ raycalc: 
!~ o=0, 0, -5
? 2

test errors-28.1 one component (default)
$ raycalc sphere o=5 d=0,0,1
!~ raycalc: 
!~ o=5
? 2

test errors-28.2 one component (--json)
$ raycalc --json sphere o=5 d=0,0,1
!~ raycalc: 
!~ o=5
? 2

test errors-28.3 one component (--brief)
$ raycalc --brief sphere o=5 d=0,0,1
!~ raycalc: 
!~ o=5
? 2

test errors-29.1 vector where a number is expected (default)
$ raycalc sphere o=0,0,-5 d=0,0,1 r=1,5
!~ raycalc: 
!~ r=1,5
? 2

test errors-29.2 vector where a number is expected (--json)
$ raycalc --json sphere o=0,0,-5 d=0,0,1 r=1,5
!~ raycalc: 
!~ r=1,5
? 2

test errors-29.3 vector where a number is expected (--brief)
$ raycalc --brief sphere o=0,0,-5 d=0,0,1 r=1,5
!~ raycalc: 
!~ r=1,5
? 2

test errors-30.1 -inf in a direction (default)
$ raycalc plane o=0,0,0 d=0,0,-inf n=0,0,1 D=1
!~ raycalc: 
!~ d=0,0,-inf
? 2

test errors-30.2 -inf in a direction (--json)
$ raycalc --json plane o=0,0,0 d=0,0,-inf n=0,0,1 D=1
!~ raycalc: 
!~ d=0,0,-inf
? 2

test errors-30.3 -inf in a direction (--brief)
$ raycalc --brief plane o=0,0,0 d=0,0,-inf n=0,0,1 D=1
!~ raycalc: 
!~ d=0,0,-inf
? 2

# --- dimensions ---

test errors-31.1 2D origin with 3D direction (default)
$ raycalc sphere o=0,0 d=0,0,1
!~ raycalc: 
? 2

test errors-31.2 2D origin with 3D direction (--json)
$ raycalc --json sphere o=0,0 d=0,0,1
!~ raycalc: 
? 2

test errors-31.3 2D origin with 3D direction (--brief)
$ raycalc --brief sphere o=0,0 d=0,0,1
!~ raycalc: 
? 2

test errors-32.1 2D triangle (default)
$ raycalc triangle o=0,0 d=1,0 A=1,0 B=0,1 C=1,1
!~ raycalc: 
? 2

test errors-32.2 2D triangle (--json)
$ raycalc --json triangle o=0,0 d=1,0 A=1,0 B=0,1 C=1,1
!~ raycalc: 
? 2

test errors-32.3 2D triangle (--brief)
$ raycalc --brief triangle o=0,0 d=1,0 A=1,0 B=0,1 C=1,1
!~ raycalc: 
? 2

test errors-33.1 2D cylinder (default)
$ raycalc cylinder o=0,0 d=1,0
!~ raycalc: 
? 2

test errors-33.2 2D cylinder (--json)
$ raycalc --json cylinder o=0,0 d=1,0
!~ raycalc: 
? 2

test errors-33.3 2D cylinder (--brief)
$ raycalc --brief cylinder o=0,0 d=1,0
!~ raycalc: 
? 2

test errors-34.1 barycentric with mixed dimensions (default)
$ raycalc barycentric A=1,1 B=3,1 C=1,5,0 p=2,2
!~ raycalc: 
? 2

test errors-34.2 barycentric with mixed dimensions (--json)
$ raycalc --json barycentric A=1,1 B=3,1 C=1,5,0 p=2,2
!~ raycalc: 
? 2

test errors-34.3 barycentric with mixed dimensions (--brief)
$ raycalc --brief barycentric A=1,1 B=3,1 C=1,5,0 p=2,2
!~ raycalc: 
? 2

# --- zero vectors ---

test errors-35.1 zero direction (sphere) (default)
$ raycalc sphere o=0,0,-5 d=0,0,0
!~ raycalc: 
!~ d=0,0,0
? 2

test errors-35.2 zero direction (sphere) (--json)
$ raycalc --json sphere o=0,0,-5 d=0,0,0
!~ raycalc: 
!~ d=0,0,0
? 2

test errors-35.3 zero direction (sphere) (--brief)
$ raycalc --brief sphere o=0,0,-5 d=0,0,0
!~ raycalc: 
!~ d=0,0,0
? 2

test errors-36.1 zero direction (box) (default)
$ raycalc box o=0,0,0 d=0,0,0 min=0,0,0 max=1,1,1
!~ raycalc: 
!~ d=0,0,0
? 2

test errors-36.2 zero direction (box) (--json)
$ raycalc --json box o=0,0,0 d=0,0,0 min=0,0,0 max=1,1,1
!~ raycalc: 
!~ d=0,0,0
? 2

test errors-36.3 zero direction (box) (--brief)
$ raycalc --brief box o=0,0,0 d=0,0,0 min=0,0,0 max=1,1,1
!~ raycalc: 
!~ d=0,0,0
? 2

test errors-37.1 zero direction (triangle) (default)
$ raycalc triangle o=0,0,0 d=0,0,0 A=1,0,0 B=0,1,0 C=0,0,1
!~ raycalc: 
!~ d=0,0,0
? 2

test errors-37.2 zero direction (triangle) (--json)
$ raycalc --json triangle o=0,0,0 d=0,0,0 A=1,0,0 B=0,1,0 C=0,0,1
!~ raycalc: 
!~ d=0,0,0
? 2

test errors-37.3 zero direction (triangle) (--brief)
$ raycalc --brief triangle o=0,0,0 d=0,0,0 A=1,0,0 B=0,1,0 C=0,0,1
!~ raycalc: 
!~ d=0,0,0
? 2

test errors-38.1 zero normal (default)
$ raycalc plane o=0,0,0 d=0,0,1 n=0,0,0 D=1
!~ raycalc: 
!~ n=0,0,0
? 2

test errors-38.2 zero normal (--json)
$ raycalc --json plane o=0,0,0 d=0,0,1 n=0,0,0 D=1
!~ raycalc: 
!~ n=0,0,0
? 2

test errors-38.3 zero normal (--brief)
$ raycalc --brief plane o=0,0,0 d=0,0,1 n=0,0,0 D=1
!~ raycalc: 
!~ n=0,0,0
? 2

test errors-39.1 zero cylinder axis (default)
$ raycalc cylinder o=0,0,0 d=1,0,0 axis=0,0,0
!~ raycalc: 
!~ axis=0,0,0
? 2

test errors-39.2 zero cylinder axis (--json)
$ raycalc --json cylinder o=0,0,0 d=1,0,0 axis=0,0,0
!~ raycalc: 
!~ axis=0,0,0
? 2

test errors-39.3 zero cylinder axis (--brief)
$ raycalc --brief cylinder o=0,0,0 d=1,0,0 axis=0,0,0
!~ raycalc: 
!~ axis=0,0,0
? 2

test errors-40.1 zero 2D direction (default)
$ raycalc sphere o=0,0 d=0,0
!~ raycalc: 
!~ d=0,0
? 2

test errors-40.2 zero 2D direction (--json)
$ raycalc --json sphere o=0,0 d=0,0
!~ raycalc: 
!~ d=0,0
? 2

test errors-40.3 zero 2D direction (--brief)
$ raycalc --brief sphere o=0,0 d=0,0
!~ raycalc: 
!~ d=0,0
? 2

# --- radius and height ---

test errors-41.1 zero radius (default)
$ raycalc sphere o=0,0,-5 d=0,0,1 r=0
!~ raycalc: 
!~ r=0
!~ radius must be positive
? 2

test errors-41.2 zero radius (--json)
$ raycalc --json sphere o=0,0,-5 d=0,0,1 r=0
!~ raycalc: 
!~ r=0
!~ radius must be positive
? 2

test errors-41.3 zero radius (--brief)
$ raycalc --brief sphere o=0,0,-5 d=0,0,1 r=0
!~ raycalc: 
!~ r=0
!~ radius must be positive
? 2

test errors-42.1 negative cylinder radius (default)
$ raycalc cylinder o=0,0,-5 d=1,0,0 r=-3/4
!~ raycalc: 
!~ r=-3/4
!~ radius must be positive
? 2

test errors-42.2 negative cylinder radius (--json)
$ raycalc --json cylinder o=0,0,-5 d=1,0,0 r=-3/4
!~ raycalc: 
!~ r=-3/4
!~ radius must be positive
? 2

test errors-42.3 negative cylinder radius (--brief)
$ raycalc --brief cylinder o=0,0,-5 d=1,0,0 r=-3/4
!~ raycalc: 
!~ r=-3/4
!~ radius must be positive
? 2

test errors-43.1 zero height (default)
$ raycalc cylinder o=5,0,0 d=-1,0,0 h=0
!~ raycalc: 
!~ h=0
? 2

test errors-43.2 zero height (--json)
$ raycalc --json cylinder o=5,0,0 d=-1,0,0 h=0
!~ raycalc: 
!~ h=0
? 2

test errors-43.3 zero height (--brief)
$ raycalc --brief cylinder o=5,0,0 d=-1,0,0 h=0
!~ raycalc: 
!~ h=0
? 2

test errors-44.1 negative height (default)
$ raycalc cylinder o=5,0,0 d=-1,0,0 h=-2
!~ raycalc: 
!~ h=-2
? 2

test errors-44.2 negative height (--json)
$ raycalc --json cylinder o=5,0,0 d=-1,0,0 h=-2
!~ raycalc: 
!~ h=-2
? 2

test errors-44.3 negative height (--brief)
$ raycalc --brief cylinder o=5,0,0 d=-1,0,0 h=-2
!~ raycalc: 
!~ h=-2
? 2

# --- box, triangle, plane ---

test errors-45.1 box with min > max on y (default)
$ raycalc box o=0,0,0 d=1,0,0 min=0,3,0 max=2,2,2
!~ raycalc: 
? 2

test errors-45.2 box with min > max on y (--json)
$ raycalc --json box o=0,0,0 d=1,0,0 min=0,3,0 max=2,2,2
!~ raycalc: 
? 2

test errors-45.3 box with min > max on y (--brief)
$ raycalc --brief box o=0,0,0 d=1,0,0 min=0,3,0 max=2,2,2
!~ raycalc: 
? 2

test errors-46.1 collinear triangle (default)
$ raycalc triangle o=0,0,5 d=0,0,-1 A=0,0,0 B=1,1,1 C=2,2,2
!~ raycalc: 
? 2

test errors-46.2 collinear triangle (--json)
$ raycalc --json triangle o=0,0,5 d=0,0,-1 A=0,0,0 B=1,1,1 C=2,2,2
!~ raycalc: 
? 2

test errors-46.3 collinear triangle (--brief)
$ raycalc --brief triangle o=0,0,5 d=0,0,-1 A=0,0,0 B=1,1,1 C=2,2,2
!~ raycalc: 
? 2

test errors-47.1 coincident vertices (default)
$ raycalc triangle o=0,0,5 d=0,0,-1 A=0,0,0 B=0,0,0 C=0,4,0
!~ raycalc: 
? 2

test errors-47.2 coincident vertices (--json)
$ raycalc --json triangle o=0,0,5 d=0,0,-1 A=0,0,0 B=0,0,0 C=0,4,0
!~ raycalc: 
? 2

test errors-47.3 coincident vertices (--brief)
$ raycalc --brief triangle o=0,0,5 d=0,0,-1 A=0,0,0 B=0,0,0 C=0,4,0
!~ raycalc: 
? 2

test errors-48.1 degenerate barycentric triangle (default)
$ raycalc barycentric A=0,0 B=1,1 C=2,2 p=1,0
!~ raycalc: 
? 2

test errors-48.2 degenerate barycentric triangle (--json)
$ raycalc --json barycentric A=0,0 B=1,1 C=2,2 p=1,0
!~ raycalc: 
? 2

test errors-48.3 degenerate barycentric triangle (--brief)
$ raycalc --brief barycentric A=0,0 B=1,1 C=2,2 p=1,0
!~ raycalc: 
? 2

test errors-49.1 plane with both D and p (default)
$ raycalc plane o=0,0,0 d=0,0,1 n=0,0,1 D=1 p=0,0,1
!~ raycalc: 
? 2

test errors-49.2 plane with both D and p (--json)
$ raycalc --json plane o=0,0,0 d=0,0,1 n=0,0,1 D=1 p=0,0,1
!~ raycalc: 
? 2

test errors-49.3 plane with both D and p (--brief)
$ raycalc --brief plane o=0,0,0 d=0,0,1 n=0,0,1 D=1 p=0,0,1
!~ raycalc: 
? 2

# --- usage ---

test errors-50.1 no primitive (default)
$ raycalc o=0,0,-5 d=0,0,1
!~ raycalc: 
? 2

test errors-50.2 no primitive (--json)
$ raycalc --json o=0,0,-5 d=0,0,1
!~ raycalc: 
? 2

test errors-50.3 no primitive (--brief)
$ raycalc --brief o=0,0,-5 d=0,0,1
!~ raycalc: 
? 2

test errors-51.1 unknown option (default)
$ raycalc --frobnicate sphere o=0,0,-5 d=0,0,1
!~ raycalc: 
!~ --frobnicate
? 2

test errors-51.2 unknown option (--json)
$ raycalc --json --frobnicate sphere o=0,0,-5 d=0,0,1
!~ raycalc: 
!~ --frobnicate
? 2

test errors-51.3 unknown option (--brief)
$ raycalc --brief --frobnicate sphere o=0,0,-5 d=0,0,1
!~ raycalc: 
!~ --frobnicate
? 2

test errors-52.1 unknown method (default)
$ raycalc --method=bogus sphere o=0,0,-5 d=0,0,1
!~ raycalc: 
!~ bogus
? 2

test errors-52.2 unknown method (--json)
$ raycalc --json --method=bogus sphere o=0,0,-5 d=0,0,1
!~ raycalc: 
!~ bogus
? 2

test errors-52.3 unknown method (--brief)
$ raycalc --brief --method=bogus sphere o=0,0,-5 d=0,0,1
!~ raycalc: 
!~ bogus
? 2

test errors-53.1 method of another primitive: haines for a triangle (default)
$ raycalc --method=haines triangle o=1,1,5 d=0,0,-1 A=0,0,0 B=4,0,0 C=0,4,0
!~ raycalc: 
!~ haines
? 2

test errors-53.2 method of another primitive: haines for a triangle (--json)
$ raycalc --json --method=haines triangle o=1,1,5 d=0,0,-1 A=0,0,0 B=4,0,0 C=0,4,0
!~ raycalc: 
!~ haines
? 2

test errors-53.3 method of another primitive: haines for a triangle (--brief)
$ raycalc --brief --method=haines triangle o=1,1,5 d=0,0,-1 A=0,0,0 B=4,0,0 C=0,4,0
!~ raycalc: 
!~ haines
? 2

test errors-54.1 method of another primitive: inverse for a sphere (default)
$ raycalc --method=inverse sphere o=0,0,-5 d=0,0,1
!~ raycalc: 
!~ inverse
? 2

test errors-54.2 method of another primitive: inverse for a sphere (--json)
$ raycalc --json --method=inverse sphere o=0,0,-5 d=0,0,1
!~ raycalc: 
!~ inverse
? 2

test errors-54.3 method of another primitive: inverse for a sphere (--brief)
$ raycalc --brief --method=inverse sphere o=0,0,-5 d=0,0,1
!~ raycalc: 
!~ inverse
? 2

test errors-55.1 method of another primitive: mt for a box (default)
$ raycalc --method=mt box o=-2,1,1 d=1,0,0 min=0,0,0 max=2,2,2
!~ raycalc: 
!~ mt
? 2

test errors-55.2 method of another primitive: mt for a box (--json)
$ raycalc --json --method=mt box o=-2,1,1 d=1,0,0 min=0,0,0 max=2,2,2
!~ raycalc: 
!~ mt
? 2

test errors-55.3 method of another primitive: mt for a box (--brief)
$ raycalc --brief --method=mt box o=-2,1,1 d=1,0,0 min=0,0,0 max=2,2,2
!~ raycalc: 
!~ mt
? 2

test errors-56.1 method of another primitive: qroots for a plane (default)
$ raycalc --method=qroots plane o=0,0,0 d=0,0,1 n=0,0,1 D=4
!~ raycalc: 
!~ qroots
? 2

test errors-56.2 method of another primitive: qroots for a plane (--json)
$ raycalc --json --method=qroots plane o=0,0,0 d=0,0,1 n=0,0,1 D=4
!~ raycalc: 
!~ qroots
? 2

test errors-56.3 method of another primitive: qroots for a plane (--brief)
$ raycalc --brief --method=qroots plane o=0,0,0 d=0,0,1 n=0,0,1 D=4
!~ raycalc: 
!~ qroots
? 2

test errors-57.1 method of another primitive: haines for a cylinder (default)
$ raycalc --method=haines cylinder o=0,-3,7 d=0,2,0
!~ raycalc: 
!~ haines
? 2

test errors-57.2 method of another primitive: haines for a cylinder (--json)
$ raycalc --json --method=haines cylinder o=0,-3,7 d=0,2,0
!~ raycalc: 
!~ haines
? 2

test errors-57.3 method of another primitive: haines for a cylinder (--brief)
$ raycalc --brief --method=haines cylinder o=0,-3,7 d=0,2,0
!~ raycalc: 
!~ haines
? 2

test errors-58.1 --digits=0 out of range (default)
$ raycalc --digits=0 sphere o=0,0,-5 d=0,0,1
!~ raycalc: 
!~ --digits=0
? 2

test errors-58.2 --digits=0 out of range (--json)
$ raycalc --json --digits=0 sphere o=0,0,-5 d=0,0,1
!~ raycalc: 
!~ --digits=0
? 2

test errors-58.3 --digits=0 out of range (--brief)
$ raycalc --brief --digits=0 sphere o=0,0,-5 d=0,0,1
!~ raycalc: 
!~ --digits=0
? 2

test errors-59.1 --digits=18 out of range (default)
$ raycalc --digits=18 sphere o=0,0,-5 d=0,0,1
!~ raycalc: 
!~ --digits=18
? 2

test errors-59.2 --digits=18 out of range (--json)
$ raycalc --json --digits=18 sphere o=0,0,-5 d=0,0,1
!~ raycalc: 
!~ --digits=18
? 2

test errors-59.3 --digits=18 out of range (--brief)
$ raycalc --brief --digits=18 sphere o=0,0,-5 d=0,0,1
!~ raycalc: 
!~ --digits=18
? 2

test errors-60.1 word without = (default)
$ raycalc sphere o=0,0,-5 d=0,0,1 r
!~ raycalc: 
!~ r
? 2

test errors-60.2 word without = (--json)
$ raycalc --json sphere o=0,0,-5 d=0,0,1 r
!~ raycalc: 
!~ r
? 2

test errors-60.3 word without = (--brief)
$ raycalc --brief sphere o=0,0,-5 d=0,0,1 r
!~ raycalc: 
!~ r
? 2
