# options.t: options and number syntax.

test options-1.1 --version
$ raycalc --version
> raycalc 0.2.0
? 0

# The usage line equals the SYNOPSIS.
test options-1.2 --help prints the usage on stdout, exit 0
$ raycalc --help
~ raycalc [OPTION]... PRIMITIVE NAME=VALUE...
? 0

# --help ends with two example commands (issue 12, item 9), and each of
# them works: a unit sphere 5 ahead is hit at t = 4, (0, 0, -1); the
# triangle in z = 0 is met 1 ahead at (0.2, 0.2, 0), inside since
# 0.2 + 0.2 <= 1.
test options-1.5 --help ends with two examples
$ raycalc --help | tail -3
> Examples:
>   raycalc sphere o=0,0,-5 d=0,0,1 c=0,0,0 r=1
>   raycalc --brief triangle o=0.2,0.2,-1 d=0,0,1 A=0,0,0 B=1,0,0 C=0,1,0
? 0

test options-1.6 the examples of --help run, with the answers derived above
$ raycalc --help | awk 'f { print } /^Examples:/ { f = 1 }' |
$ while read -r c; do sh -c "$c" | tail -1; done
> hit: t = 4 at (0, 0, -1)
> 1 0.2 0.2 0
? 0

# Options may come anywhere on the command line (man page).
test options-1.3 option after the parameters
$ raycalc sphere o=0,0,-5 d=0,0,1 --brief
> 4 0 0 -1
? 0

test options-1.4 option between the parameters
$ raycalc sphere o=0,0,-5 -q d=0,0,1
> 4 0 0 -1
? 0

# --- 2. --digits (display only) --------------------------------------
# o=0 d=(0,0,3) n=(0,0,1) D=1: t = 1/3 rounded = 6004799503160661/2^54,
# printed 0.3333333333333333; the point 3t + 0 = 1 - 2^-54 exactly,
# a tie between 1 - 2^-53 and 1, rounds to even: 1.
test options-2.1 shortest round trip of 1/3
$ raycalc -q plane o=0,0,0 d=0,0,3 n=0,0,1 D=1
> 0.3333333333333333 0 0 1
? 0

test options-2.2 --digits=3
$ raycalc -q --digits=3 plane o=0,0,0 d=0,0,3 n=0,0,1 D=1
> 0.333 0 0 1
? 0

# --digits rounds the exact value, t = 1/3, to 17 digits: 0.3...3 (17
# threes); the double nearest 1/3 would give 0.33333333333333331.
test options-2.3 --digits=17
$ raycalc -q --digits=17 plane o=0,0,0 d=0,0,3 n=0,0,1 D=1
> 0.33333333333333333 0 0 1
? 0

# Display only: the exit status stays (a hit) and so does the verdict.
test options-2.4 --digits=1 in the derivation
$ raycalc --ascii --digits=1 plane o=0,0,0 d=0,0,3 n=0,0,1 D=1
~ hit: t = 0.3
? 0

# --- 3. --ascii and the locale ---------------------------------------
# No byte >= 0x80 in the output: grep -c prints 0 and exits 1.
test options-3.1 --ascii output is pure ASCII
$ raycalc --ascii sphere o=0,0,-5 d=0,0,1 | LC_ALL=C grep -c "$(printf '[\200-\377]')"
> 0
? 1

test options-3.2 a non-UTF-8 locale gives ASCII by default
$ LC_ALL=C raycalc sphere o=0,0,-5 d=0,0,1 | LC_ALL=C grep -c "$(printf '[\200-\377]')"
> 0
? 1

test options-3.3 --ascii on every primitive: box
$ raycalc --ascii box o=3,0.5,1.5 d=-4,0,0 min=0,0,0 max=2,2,2 | LC_ALL=C grep -c "$(printf '[\200-\377]')"
> 0
? 1

test options-3.4 --ascii on every primitive: triangle
$ raycalc --ascii triangle o=0,0,0 d=1,1,2 A=1,0,0 B=0,1,0 C=0,0,1 | LC_ALL=C grep -c "$(printf '[\200-\377]')"
> 0
? 1

test options-3.5 --ascii on every primitive: cylinder
$ raycalc --ascii cylinder o=-5,0,1 d=1,0,0.5 r=2 h=4 | LC_ALL=C grep -c "$(printf '[\200-\377]')"
> 0
? 1

test options-3.6 --ascii on every primitive: barycentric
$ raycalc --ascii barycentric A=0,0,0 B=4,0,0 C=0,4,0 p=1,1,3 | LC_ALL=C grep -c "$(printf '[\200-\377]')"
> 0
? 1

test options-3.7 --ascii on every primitive: plane
$ raycalc --ascii plane o=0,3,3 d=0,-1,-3 n=0,1,1 p=0,0,1 | LC_ALL=C grep -c "$(printf '[\200-\377]')"
> 0
? 1

# The locale never changes how numbers are read: 0.5 in a comma locale
# (if installed; otherwise this is the C locale and trivially true).
# r=0.5: t = 4.5 (sphere-1.8).
test options-3.8 numbers are read the same in any locale
$ LC_ALL=de_DE.UTF-8 LC_NUMERIC=de_DE.UTF-8 raycalc -q sphere o=0,0,-5 d=0,0,1 r=0.5 2>/dev/null
> 4.5 0 0 -0.5
? 0

# --- 4. --errors -----------------------------------------------------
test options-4.1 --errors shows a +- bound in ASCII
$ raycalc --ascii --errors sphere o=0,0,-5 d=0,0,1
~ +-
~ hit: t = 4
? 0

test options-4.2 --errors with --brief is refused: no bound to show (diag-5.*)
$ raycalc -q --errors sphere o=0,0,-5 d=0,0,1
! raycalc: --errors and --brief: the brief answer has no error bounds (--json gives them as t_err)
? 2

# --- 5. numbers ------------------------------------------------------
test options-5.1 vectors in parentheses
$ raycalc -q sphere 'o=(0,0,-5)' 'd=(0,0,1)'
> 4 0 0 -1
? 0

# o_z = -10/2 = -5, d_z = 1/4: a = 1/16, b = 2*(1/4)(-5) = -2.5, c' = 24,
# disc = 6.25 - 6 = 0.25, t = (2.5 -+ 0.5)/(1/8) = 16, 24;
# p_z = -5 + 16/4 = -1.
test options-5.2 fractions
$ raycalc -q sphere o=0,0,-10/2 d=0,0,1/4
> 16 0 0 -1
? 0

test options-5.3 scientific notation
$ raycalc -q sphere o=0,0,-5e0 d=0,0,1E0 r=1e0
> 4 0 0 -1
? 0

# d_z = .5: a = 0.25, b = -5, c' = 24, disc = 1, t = (5 -+ 1)/0.5 = 8, 12.
test options-5.4 decimals, leading point
$ raycalc -q sphere o=0,0,-5.0 d=0,0,.5
> 8 0 0 -1
? 0

test options-5.5 negative fraction in a vector
$ raycalc -q sphere o=0,0,-5 d=0,0,-3/-3
> 4 0 0 -1
? 0

# Subnormal inputs are accepted: D = 5e-324 (the smallest subnormal),
# numerator D - o.n = 5e-324 - 0 exactly,
# t = D/1 = 5e-324, point z = t.
test options-5.6 subnormal number accepted
$ raycalc -q plane o=0,0,0 d=0,0,1 n=0,0,1 D=5e-324
> 5e-324 0 0 5e-324
? 0

# --- 6. number output forms ------------------------------------------
# t = D = 0.000001 (fixed from 1e-6 up), 1e-7 and 1.5e-7 (exponent form),
# 1e21 (exponent form from 1e21), 123e18 (fixed below 1e21).
test options-6.1 0.000001 prints in fixed notation
$ raycalc -q plane o=0,0,0 d=0,0,1 n=0,0,1 D=0.000001
> 0.000001 0 0 0.000001
? 0

test options-6.2 1e-7 prints in exponent notation
$ raycalc -q plane o=0,0,0 d=0,0,1 n=0,0,1 D=1e-7
> 1e-7 0 0 1e-7
? 0

test options-6.3 1.5e-7
$ raycalc -q plane o=0,0,0 d=0,0,1 n=0,0,1 D=1.5e-7
> 1.5e-7 0 0 1.5e-7
? 0

test options-6.4 1e21
$ raycalc -q plane o=0,0,0 d=0,0,1 n=0,0,1 D=1e21
> 1e21 0 0 1e21
? 0

test options-6.5 123e18 in fixed notation
$ raycalc -q plane o=0,0,0 d=0,0,1 n=0,0,1 D=123e18
> 123000000000000000000 0 0 123000000000000000000
? 0

# t = 1/10 correctly rounded = 0.1; point 10*0.1 = 1.0000000000000000555
# rounds to 1.
test options-6.6 0.1 not 0.10000000000000001
$ raycalc -q plane o=0,0,0 d=0,0,10 n=0,0,1 D=1
> 0.1 0 0 1
? 0
