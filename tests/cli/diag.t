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

# --- 2. a malformed vector: what was seen, and the accepted form --------
test diag-2.1 the shell split o=0, 0, -5 into three words: joined again
$ raycalc sphere o=0, 0, -5 d=0,0,1
! raycalc: o=0, 0, -5: a vector is written without spaces: o=0,0,-5
? 2

test diag-2.2 one quoted word with spaces after the commas
$ raycalc sphere "o=0, 0, -5" d=0,0,1
! raycalc: o=0, 0, -5: a vector is written without spaces: o=0,0,-5
? 2

test diag-2.3 spaces instead of commas, in parentheses
$ raycalc sphere "o=(0 0 -5)" d=0,0,1
! raycalc: o=(0 0 -5): a vector's numbers are separated by commas, not spaces: o=(0,0,-5)
? 2

test diag-2.4 spaces instead of commas, split by the shell
$ raycalc sphere o=0 0 -5 d=0,0,1
! raycalc: o=0 0 -5: a vector's numbers are separated by commas, not spaces: o=0,0,-5
? 2

test diag-2.5 spaces inside the parentheses
$ raycalc sphere "o=( 0, 0 ,-5 )" d=0,0,1
! raycalc: o=( 0, 0 ,-5 ): a vector is written without spaces: o=(0,0,-5)
? 2

test diag-2.6 a 2D vector split by the shell, before another word
$ raycalc sphere o=0,-5 d=0, 1
! raycalc: d=0, 1: a vector is written without spaces: d=0,1
? 2

test diag-2.7 square brackets
$ raycalc sphere o=[0,0,-5] d=0,0,1
! raycalc: o=[0,0,-5]: a vector is written without brackets: o=0,0,-5 (or in parentheses)
? 2

test diag-2.8 braces
$ raycalc sphere 'o={0,0,-5}' d=0,0,1
! raycalc: o={0,0,-5}: a vector is written without brackets: o=0,0,-5 (or in parentheses)
? 2

test diag-2.9 an empty component in the middle
$ raycalc sphere o=0,,-5 d=0,0,1
! raycalc: o=0,,-5: component 2 is empty (a vector is 2 or 3 numbers: o=X,Y,Z or o=X,Y)
? 2

test diag-2.10 a trailing comma is an empty last component
$ raycalc sphere o=0,0, d=0,0,1
! raycalc: o=0,0,: component 3 is empty (a vector is 2 or 3 numbers: o=X,Y,Z or o=X,Y)
? 2

test diag-2.11 empty parentheses
$ raycalc sphere 'o=()' d=0,0,1
! raycalc: o=(): component 1 is empty (a vector is 2 or 3 numbers: o=X,Y,Z or o=X,Y)
? 2

test diag-2.12 four components keep the documented message
$ raycalc sphere o=1,2,3,4 d=0,0,1
! raycalc: o=1,2,3,4: expected 2 or 3 components
? 2

test diag-2.13 a split vector in a batch line
$ printf 'o=0, 0, -5 d=0,0,1\n' | raycalc --batch sphere
> error
! raycalc: line 1: o=0, 0, -5: a vector is written without spaces: o=0,0,-5
? 2

test diag-2.14 spaces that do not make a vector keep the plain message
$ raycalc sphere "o=0 x" d=0,0,1
! raycalc: o=0 x: expected 2 or 3 components
? 2

# --- 3. the nearest name ------------------------------------------------
test diag-3.1 a misspelt parameter: its name and alias
$ raycalc sphere o=0,0,-5 d=0,0,1 raduis=2
! raycalc: raduis=2: unknown parameter for sphere: did you mean r (radius)?
? 2

test diag-3.2 a misspelt alias, in another case
$ raycalc sphere o=0,0,-5 Direction=0,0,1
! raycalc: Direction=0,0,1: unknown parameter for sphere: did you mean d (direction)?
? 2

test diag-3.3 a name not near any: the list
$ raycalc sphere o=0,0,-5 d=0,0,1 x=1
! raycalc: x=1: unknown parameter for sphere (o, d, c, r, tmin, tmax)
? 2

test diag-3.4 two letters swapped in a primitive
$ raycalc spehre o=0,0,-5 d=0,0,1
! raycalc: spehre: unknown primitive: did you mean sphere?
? 2

test diag-3.5 a capital letter
$ raycalc Sphere o=0,0,-5 d=0,0,1
! raycalc: Sphere: unknown primitive: did you mean sphere?
? 2

test diag-3.6 a 2D name of the notes
$ raycalc circle o=0,-5 d=0,1
! raycalc: circle: unknown primitive: did you mean sphere (with 2D vectors, a circle)?
? 2

test diag-3.7 a word near no primitive: the list
$ raycalc torus o=0,0,-5 d=0,0,1
! raycalc: torus: unknown primitive (sphere, plane, triangle, box, cylinder, barycentric, disk, quad)
? 2

test diag-3.8 a misspelt option
$ raycalc --jsno sphere o=0,0,-5 d=0,0,1
! raycalc: --jsno: unknown option: did you mean --json?
? 2

test diag-3.9 a misspelt option with a value keeps the value
$ raycalc --metod=mt triangle o=0,0,-5 d=0,0,1 A=0,0,0 B=1,0,0 C=0,1,0
! raycalc: --metod=mt: unknown option: did you mean --method=mt?
? 2

test diag-3.10 an option that needs a value, without one
$ raycalc --digits sphere o=0,0,-5 d=0,0,1
! raycalc: --digits: unknown option: did you mean --digits=N?
? 2

test diag-3.11 an option near none
$ raycalc --frobnicate sphere o=0,0,-5 d=0,0,1
! raycalc: --frobnicate: unknown option (try 'raycalc --help')
? 2

test diag-3.12 a misspelt option of a scene
$ raycalc scene tests/scenes/basic.scene --anny o=0,0,-10 d=0,0,1
! raycalc: --anny: unknown option: did you mean --any?
? 2

# --- 4. --any and --all are scene queries -------------------------------
test diag-4.1 --any without scene
$ raycalc --any sphere o=0,0,-5 d=0,0,1
! raycalc: --any: a query for scenes only (raycalc --any scene FILE o=... d=...)
? 2

test diag-4.2 --all without scene
$ raycalc sphere o=0,0,-5 d=0,0,1 --all
! raycalc: --all: a query for scenes only (raycalc --all scene FILE o=... d=...)
? 2

# --- 5. options that contradict each other ------------------------------
test diag-5.1 --exact --no-exact
$ raycalc --exact --no-exact sphere o=0,0,-5 d=0,0,1
! raycalc: --exact and --no-exact: choose one
? 2

test diag-5.2 --no-exact --exact, in the order typed
$ raycalc --no-exact sphere o=0,0,-5 d=0,0,1 --exact
! raycalc: --no-exact and --exact: choose one
? 2

test diag-5.3 the same option twice is no conflict
$ raycalc --exact --exact -q sphere o=0,0,-5 d=0,0,1
> 4 0 0 -1
? 0

test diag-5.4 --errors --brief: the brief line has no bounds
$ raycalc --errors --brief sphere o=0,0,-5 d=0,0,1
! raycalc: --errors and --brief: the brief answer has no error bounds (--json gives them as t_err)
? 2

test diag-5.5 -q --errors, either order
$ raycalc -q --errors sphere o=0,0,-5 d=0,0,1
! raycalc: --errors and --brief: the brief answer has no error bounds (--json gives them as t_err)
? 2

# The same object as --json alone (json-1.1 and json-1.1b pin its values:
# t = 4 and 6, each t_err a number below an ulp of t), so both bounds
# are there and numbers.
test diag-5.6 --errors --brief --json: JSON wins and carries the bounds
$ a=$(raycalc --json sphere o=0,0,-5 d=0,0,1); b=$(raycalc --errors --brief --json sphere o=0,0,-5 d=0,0,1); [ "$a" = "$b" ] && echo same; echo "$b" | grep -o '"t_err":[0-9][0-9.e+-]*,' | wc -l | tr -d ' '
> same
> 2
? 0

test diag-5.7 --errors --batch
$ printf 'o=0,0,-5 d=0,0,1\n' | raycalc --errors --batch sphere
! raycalc: --errors and --batch: a batch answer has no error bounds (--json gives them as t_err)
? 2

test diag-5.8 two different methods
$ raycalc --method=mt --method=stable triangle o=0,0,-5 d=0,0,1 A=0,0,0 B=1,0,0 C=0,1,0
! raycalc: --method=mt and --method=stable: choose one method
? 2

test diag-5.9 two different digit counts
$ raycalc --digits=3 --digits=4 sphere o=0,0,-5 d=0,0,1
! raycalc: --digits=3 and --digits=4: choose one
? 2

test diag-5.10 a scene refuses --exact --no-exact too
$ raycalc --exact --no-exact scene tests/scenes/basic.scene o=0,0,-10 d=0,0,1
! raycalc: --exact and --no-exact: choose one
? 2

# A scene's JSON has no t_err, unlike an exercise's, so the message
# cannot point to --json there; the one-ray derivation has the bounds.
test diag-5.11 a scene refuses --errors --brief
$ raycalc --errors --brief scene tests/scenes/basic.scene o=0,0,-10 d=0,0,1
! raycalc: --errors and --brief: a scene's brief answer has no error bounds (the derivation of one ray has them: raycalc --errors scene FILE o=... d=...)
? 2

test diag-5.12 a scene refuses --errors --json: its JSON has no t_err
$ raycalc --errors --json scene tests/scenes/basic.scene o=0,0,-10 d=0,0,1
! raycalc: --errors and --json: a scene's JSON answer has no error bounds (the derivation of one ray has them: raycalc --errors scene FILE o=... d=...)
? 2

# It once ignored --errors there (opts_check saw no batch flag).
test diag-5.13 a scene's batch refuses --errors
$ echo o=0,0,-10 d=0,0,1 | raycalc --errors --batch scene tests/scenes/basic.scene
! raycalc: --errors and --batch: a scene's batch answer has no error bounds (the derivation of one ray has them: raycalc --errors scene FILE o=... d=...)
? 2

# --explain is an option of scenes: outside one it was "unknown option".
test diag-5.14 --explain outside a scene
$ raycalc --explain sphere o=0,0,-5 d=0,0,1
! raycalc: --explain: the report of a scene query (raycalc --explain scene FILE o=... d=...)
? 2

# With --errors the derivation of the nearest hit has its bounds: the
# unit sphere 10 ahead is met at t = 9 and 11, each "± bound".
test diag-5.15 a scene's one-ray derivation takes --errors
$ raycalc --errors scene tests/scenes/basic.scene o=0,0,-10 d=0,0,1 | grep -c '^3\..* t₁ = 9 ± [0-9.e-]*   t₂ = 11 ± [0-9.e-]*$'
> 1
? 0

# --- 6. '#' starts a comment, also right after a word -------------------
test diag-6.1 a batch line with a comment glued to the last word
$ printf 'o=0,0,-5 d=0,0,1#x\n' | raycalc --batch sphere
> 4 0 0 -1
? 0

test diag-6.2 a comment glued to the first word leaves that word
$ printf 'o=0,0,-5#d=9,9,9\n' | raycalc --batch sphere d=0,0,1
> 4 0 0 -1
? 0

test diag-6.3 a scene line with a glued comment
$ printf 'sphere c=0,0,0 r=1 name=near#far\n' | raycalc --brief scene - o=0,0,-10 d=0,0,1
> 9 0 0 -1 near
? 0

# --- 7. untrusted bytes are shown escaped --------------------------------
# Each bad byte through argv, a batch line and a scene file: ESC (1b), CR
# (0d), LF (0a), ff (never UTF-8), e2 88 (U+2212 cut short), and c2 9b
# (the C1 control CSI).  In a message each is \xHH; in JSON \u00HH for a
# control character and \ufffd for a byte that is not UTF-8.  A batch or
# scene line ends at LF and is split at CR, so those two reach a message
# only through argv.
test diag-7.1 argv: ESC
$ raycalc sphere o=0,0,-5 d=0,0,1 "r=1$(printf '\033')[2J"
! raycalc: r=1\x1b[2J: not a number
? 2

test diag-7.2 argv: CR
$ raycalc sphere o=0,0,-5 d=0,0,1 "r=1$(printf '\r')x"
! raycalc: r=1\x0dx: not a number
? 2

test diag-7.3 argv: LF, and the message stays one line
$ raycalc sphere o=0,0,-5 d=0,0,1 "$(printf 'r=1\nx')"
! raycalc: r=1\x0ax: not a number
? 2

test diag-7.4 argv: a byte ff
$ raycalc sphere o=0,0,-5 d=0,0,1 "r=1$(printf '\377')"
! raycalc: r=1\xff: not a number
? 2

test diag-7.5 argv: a truncated UTF-8 sequence
$ raycalc sphere o=0,0,-5 d=0,0,1 "r=$(printf '\342\210')1"
! raycalc: r=\xe2\x881: not a number
? 2

test diag-7.6 argv: the C1 control CSI (c2 9b)
$ raycalc sphere o=0,0,-5 d=0,0,1 "r=1$(printf '\302\233')2J"
! raycalc: r=1\xc2\x9b2J: not a number
? 2

test diag-7.7 argv: valid UTF-8 stays as typed
$ raycalc sphere o=0,0,-5 d=0,0,1 r=λ
! raycalc: r=λ: not a number
? 2

test diag-7.8 argv: an unknown primitive with ESC
$ raycalc "$(printf 'sp\033here')" o=0,0,-5 d=0,0,1
!~ raycalc: sp\x1bhere: unknown primitive
? 2

test diag-7.9 argv: an unknown option with ESC
$ raycalc "$(printf -- '--js\033on')" sphere o=0,0,-5 d=0,0,1
!~ raycalc: --js\x1bon: unknown option
? 2

test diag-7.10 batch: ESC
$ printf 'o=0,0,-5 d=0,0,1 r=1\033[2J\n' | raycalc --batch sphere
> error
! raycalc: line 1: r=1\x1b[2J: not a number
? 2

test diag-7.11 batch: a byte ff
$ printf 'o=0,0,-5 d=0,0,1 r=1\377\n' | raycalc --batch sphere
> error
! raycalc: line 1: r=1\xff: not a number
? 2

test diag-7.12 batch: a truncated UTF-8 sequence
$ printf 'o=0,0,-5 d=0,0,1 r=\342\2101\n' | raycalc --batch sphere
> error
! raycalc: line 1: r=\xe2\x881: not a number
? 2

test diag-7.13 batch: CR is a blank, so CRLF lines work
$ printf 'o=0,0,-5 d=0,0,1\r\n' | raycalc --batch sphere
> 4 0 0 -1
? 0

test diag-7.14 batch: LF ends the line, each half is its own line
$ printf 'o=0,0,-5\nd=0,0,1\n' | raycalc --batch sphere
> error
> error
! raycalc: line 1: sphere: missing parameter d (direction)
! raycalc: line 2: sphere: missing parameter o (origin)
? 2

test diag-7.15 batch --json: ESC and C1 are \u escapes
$ printf 'r=1\033[2J\nr=1\302\2332J\n' | raycalc --json --batch sphere o=0,0,-5 d=0,0,1 2>/dev/null
> {"line":1,"error":"r=1\u001b[2J: not a number"}
> {"line":2,"error":"r=1\u009b2J: not a number"}
? 2

test diag-7.16 batch --json: a byte ff and a truncated sequence are U+FFFD
$ printf 'r=1\377\nr=\342\2101\n' | raycalc --json --batch sphere o=0,0,-5 d=0,0,1 2>/dev/null
> {"line":1,"error":"r=1\ufffd: not a number"}
> {"line":2,"error":"r=\ufffd\ufffd1: not a number"}
? 2

test diag-7.17 batch --json: valid UTF-8 stays
$ printf 'r=λ\n' | raycalc --json --batch sphere o=0,0,-5 d=0,0,1 2>/dev/null
> {"line":1,"error":"r=λ: not a number"}
? 2

test diag-7.18 scene: ESC
$ printf 'sphere r=1\033[2J\n' | raycalc scene - o=0,0,-10 d=0,0,1
! raycalc: (standard input):1: r=1\x1b[2J: not a number
? 2

test diag-7.19 scene: a byte ff
$ printf 'sphere r=1\377\n' | raycalc scene - o=0,0,-10 d=0,0,1
! raycalc: (standard input):1: r=1\xff: not a number
? 2

test diag-7.20 scene: a truncated UTF-8 sequence
$ printf 'sphere r=\342\2101\n' | raycalc scene - o=0,0,-10 d=0,0,1
! raycalc: (standard input):1: r=\xe2\x881: not a number
? 2

test diag-7.21 scene: an unknown primitive with ESC
$ printf 'sp\033here r=1\n' | raycalc scene - o=0,0,-10 d=0,0,1
!~ raycalc: (standard input):1: sp\x1bhere: unknown primitive
? 2

test diag-7.22 scene: a file name with ESC
$ raycalc scene "$(printf 'no\033such')" o=0,0,-10 d=0,0,1
!~ raycalc: no\x1bsuch: 
? 2

test diag-7.23 scene: CR is a blank, so CRLF files work
$ printf 'sphere c=0,0,0 r=1 name=near\r\n' | raycalc --brief scene - o=0,0,-10 d=0,0,1
> 9 0 0 -1 near
? 0

test diag-2.15 a split piece with U+2212 is joined too
$ raycalc sphere o=0, 0, −5 d=0,0,1
! raycalc: o=0, 0, −5: a vector is written without spaces: o=0,0,−5
? 2

test diag-2.16 a split vector at the end of the command line (fuzz_args)
$ raycalc sphere d=0,0,1 o=0, 1,0
! raycalc: o=0, 1,0: a vector is written without spaces: o=0,1,0
? 2

# --- 8. split vectors in scenes -----------------------------------------
test diag-8.1 a scene's ray, split by the shell
$ raycalc scene tests/scenes/basic.scene o=0, 0, -10 d=0,0,1
! raycalc: o=0, 0, -10: a vector is written without spaces: o=0,0,-10
? 2

test diag-8.2 a scene line with spaces in a vector
$ printf 'sphere c=0, 0, 1\n' | raycalc scene - o=0,0,-10 d=0,0,1
! raycalc: (standard input):1: c=0, 0, 1: a vector is written without spaces: c=0,0,1
? 2

# --- 9. --errors with a method that has no bounds -----------------------
# Only the stable method computes error bounds; the textbook method on
# the far sphere of README gets t wrong (a tangent for two hits), so
# "t = 100000000 +- 0" was a lie.
test diag-9.1 --errors --method=textbook is refused
$ raycalc --errors --method=textbook sphere o=0,0,-1e8 d=1e-8,0,1
! raycalc: --errors and --method=textbook: only the stable method has error bounds
? 2

test diag-9.2 --errors --method=mt, with --json too
$ raycalc --json --errors --method=mt triangle o=0.2,0.2,-1 d=0,0,1 A=0,0,0 B=1,0,0 C=0,1,0
! raycalc: --errors and --method=mt: only the stable method has error bounds
? 2

test diag-9.3 --errors --method=stable, said explicitly, is fine
$ raycalc --ascii --errors --method=stable sphere o=0,0,-5 d=0,0,1
~ +-
? 0

test diag-9.4 a scene refuses --errors with --method=textbook
$ raycalc --errors --method=textbook scene tests/scenes/basic.scene o=0,0,-10 d=0,0,1
! raycalc: --errors and --method=textbook: only the stable method has error bounds
? 2

# --- 10. the nearest name in a scene file --------------------------------
test diag-10.1 a misspelt primitive in a scene file
$ printf 'spehre r=1\n' | raycalc scene - o=0,0,-10 d=0,0,1
! raycalc: (standard input):1: spehre: unknown primitive: did you mean sphere?
? 2

test diag-10.2 a capital letter in a scene file
$ printf 'Box min=0,0,0 max=1,1,1\n' | raycalc scene - o=0,0,-10 d=0,0,1
! raycalc: (standard input):1: Box: unknown primitive: did you mean box?
? 2

test diag-10.3 a misspelt parameter in a scene file
$ printf 'sphere raduis=2\n' | raycalc scene - o=0,0,-10 d=0,0,1
! raycalc: (standard input):1: raduis=2: unknown parameter for sphere: did you mean r (radius)?
? 2

test diag-10.4 barycentric, which takes no ray, is never suggested in a scene
$ printf 'barycentrc A=0,0 B=1,0 C=0,1 p=0,0\n' | raycalc scene - o=0,0,-5 d=0,0,1
! raycalc: (standard input):1: barycentrc: unknown primitive (sphere, plane, triangle, box, cylinder, disk, quad; or mesh file=F.obj)
? 2
