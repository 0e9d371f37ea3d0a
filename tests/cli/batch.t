# batch.t: --batch, one exercise per stdin line (raycalc(1), BATCH MODE).
# Expected values derived by hand as in sphere.t: a = d.d, b = 2 d.(o-c),
# c' = |o-c|^2 - r^2, disc = b^2 - 4ac', t = (-b -+ sqrt(disc))/2a, the
# nearest t >= 0, point o + t*d.  The output is --brief unless --json.

# --- 1. lines over the command line ------------------------------------

# Line 1: o=(0,0,-5) d=(0,0,1) unit sphere: b=-10 c'=24 disc=4, t=4, (0,0,-1).
# Line 2 keeps the command line's o=(0,0,-10) d=(0,0,1) and sets r=2:
# b=-20 c'=100-4=96 disc=400-384=16, t=(20-4)/2=8, p=(0,0,-2).
test batch-1.1 a line overrides the command line for that line only
$ printf 'o=0,0,-5\nr=2\n\n' | raycalc --batch sphere o=0,0,-10 d=0,0,1
> 4 0 0 -1
> 8 0 0 -2
? 0

# The command line's r=2 is overridden by the line's r=1 (layer 1 over
# layer 0 is not a repetition): o=(0,0,-5): t=4 as in 1.1; the next line
# goes back to r=2: b=-10 c'=25-4=21 disc=100-84=16, t=(10-4)/2=3, p=(0,0,-2).
test batch-1.2 overriding a command-line parameter is not "given twice"
$ printf 'r=1\n\n# r back to 2\no=0,0,-5\n' | raycalc --batch sphere r=2 o=0,0,-5 d=0,0,1
> 4 0 0 -1
> 3 0 0 -2
? 0

# Aliases on the line: radius=2 is r.
test batch-1.3 long aliases on a line
$ printf 'origin=0,0,-5 direction=0,0,1 radius=2\n' | raycalc --batch sphere
> 3 0 0 -2
? 0

# --- 2. blank lines, comments, line ends -------------------------------

test batch-2.1 blank lines and comments give no output line
$ printf '# header\n\n   \t \n  # indented comment\no=0,0,-5 d=0,0,1  # trailing comment\n\n' | raycalc --batch sphere
> 4 0 0 -1
? 0

test batch-2.2 the last line may lack its newline
$ printf 'o=0,0,-5 d=0,0,1\no=0,0,-5 d=0,0,2' | raycalc --batch sphere
> 4 0 0 -1
> 2 0 0 -1
? 0

test batch-2.3 CRLF line ends
$ printf 'o=0,0,-5 d=0,0,1\r\no=0,0,-5 d=0,0,2\r\n' | raycalc --batch sphere
> 4 0 0 -1
> 2 0 0 -1
? 0

test batch-2.4 empty input: no output, status 0
$ raycalc --batch sphere o=0,0,-5 d=0,0,1 </dev/null
? 0

# A line of only the command line's words: no words at all is blank, so
# the exercise has to come from a word on the line.
test batch-2.5 a line of words that change nothing still counts
$ printf 'r=1\nr=1\n' | raycalc --batch sphere o=0,0,-5 d=0,0,1
> 4 0 0 -1
> 4 0 0 -1
? 0

# --- 3. misses, 2D, other primitives ------------------------------------

# o=(0,5,-5): f=o, |f|^2=50, c'=49, b=-10, disc=100-196 < 0: miss.
# A ray pointing away, o=(0,0,5) d=(0,0,1): b=10 c'=24 disc=4, t=-6,-4: miss.
test batch-3.1 misses print "miss" and are not errors
$ printf 'o=0,5,-5\no=0,0,5\no=0,0,-5\n' | raycalc --batch sphere d=0,0,1
> miss
> miss
> 4 0 0 -1
? 0

# Circle: o=(0,-5) d=(0,1): t=4, p=(0,-1); brief prints 2 coordinates.
test batch-3.2 2D lines
$ printf 'o=0,-5 d=0,1\no=3,-5 d=0,1 r=5\n' | raycalc --batch sphere
> 4 0 -1
> 1 3 -4
? 0

# Second line: r=5 circle, o=(3,-5): b=-10, c'=9+25-25=9, disc=100-36=64,
# t=(10-8)/2=1, p=(3,-4).  (Checked above.)
# Plane z = 2 (n=(0,0,1) D=2): t = (D - o.n)/(d.n) = (2+5)/1 = 7, p=(0,0,2);
# second line D=-1: t=4, p=(0,0,-1).
test batch-3.3 a plane and its D per line
$ printf 'D=2\nD=-1\n' | raycalc --batch plane o=0,0,-5 d=0,0,1 n=0,0,1
> 7 0 0 2
> 4 0 0 -1
? 0

# Barycentric: p=(1/4,1/4) in A=(0,0) B=(1,0) C=(0,1): l2=1/4 l3=1/4 l1=1/2.
# p=(1,1): l2=1 l3=1 l1=-1 (outside; brief still prints the lambdas).
test batch-3.4 barycentric lines print the lambdas
$ printf 'p=1/4,1/4\np=1,1\n' | raycalc --batch barycentric A=0,0 B=1,0 C=0,1
> 0.5 0.25 0.25
> -1 1 1
? 0

# Box [-1,1]^3 from (-5,0,0) along x: t_near = 4 on x, p=(-1,0,0).
test batch-3.5 box lines
$ printf 'o=-5,0,0 d=1,0,0\no=-5,3,0 d=1,0,0\n' | raycalc --batch box min=-1,-1,-1 max=1,1,1
> 4 -1 0 0
> miss
? 0

# --digits: o=(0,0,-5) d=(0,0,3): a=9 b=-30 c'=24 disc=900-864=36,
# t=(30-6)/18 = 4/3 -> 1.33 at 3 digits, p=(0,0,-1).
test batch-3.6 --digits applies to batch lines
$ printf 'o=0,0,-5 d=0,0,3\n' | raycalc --digits=3 --batch sphere
> 1.33 0 0 -1
? 0

test batch-3.7 --method applies to every line
$ printf 'o=0,0,-5 d=0,0,1\no=0,0,-5 d=0,0,2\n' | raycalc --method=textbook --batch sphere
> 4 0 0 -1
> 2 0 0 -1
? 0

test batch-3.8 --brief is the default and may be given
$ printf 'o=0,0,-5 d=0,0,1\n' | raycalc --brief --batch sphere
> 4 0 0 -1
? 0

# --- 4. bad lines --------------------------------------------------------

test batch-4.1 a bad line in the middle: error line, the run goes on, status 2
$ printf 'o=0,0,-5 d=0,0,1\nr=-1\n\no=0,0,-5 d=0,0,2\n' | raycalc --batch sphere o=0,0,-5 d=0,0,1
> 4 0 0 -1
> error
> 2 0 0 -1
! raycalc: line 2: r=-1: radius must be positive
? 2

test batch-4.2 a parameter repeated within one line is an error
$ printf 'r=1 r=2\no=0,0,-5\n' | raycalc --batch sphere d=0,0,1
> error
> 4 0 0 -1
! raycalc: line 1: r=2: r given twice (also as r=1)
? 2

# Line numbers count blank and comment lines too.
test batch-4.3 line numbers are physical lines
$ printf '# one\n\nx=1\nd=0,0,0\no=1\n' | raycalc --batch sphere o=0,0,-5 d=0,0,1
> error
> error
> error
! raycalc: line 3: x=1: unknown parameter for sphere (o, d, c, r, tmin, tmax)
! raycalc: line 4: d=0,0,0: direction must not be the zero vector
! raycalc: line 5: o=1: expected 2 or 3 components
? 2

test batch-4.4 a line mixing 2D and 3D vectors
$ printf 'o=0,-5 d=0,1\n' | raycalc --batch sphere c=0,0,0
> error
! raycalc: line 1: c=0,0,0: 3 components, but o=0,-5 has 2
? 2

test batch-4.5 a missing parameter is an error of that line
$ printf 'd=0,0,1\no=0,0,-5 d=0,0,1\n' | raycalc --batch sphere
> error
> 4 0 0 -1
! raycalc: line 1: sphere: missing parameter o (origin)
? 2

test batch-4.6 non-finite and malformed numbers
$ printf 'r=inf\nr=1e400\nr=abc\nr=1/0\n' | raycalc --batch sphere o=0,0,-5 d=0,0,1
> error
> error
> error
> error
! raycalc: line 1: r=inf: not a finite number
! raycalc: line 2: r=1e400: number out of range
! raycalc: line 3: r=abc: not a number
! raycalc: line 4: r=1/0: division by zero
? 2

test batch-4.7 a word that is not NAME=VALUE
$ printf 'sphere\n' | raycalc --batch sphere o=0,0,-5 d=0,0,1
> error
! raycalc: line 1: sphere: expected NAME=VALUE
? 2

# 70000 bytes: over the 64 KiB line limit; the next line still runs.
test batch-4.8 an over-long line is an error for that line only
$ awk 'BEGIN { s = "o=0,0,-5"; while (length(s) < 70000) s = s " "; print s " d=0,0,1"; print "o=0,0,-5 d=0,0,1" }' | raycalc --batch sphere
> error
> 4 0 0 -1
! raycalc: line 1: line longer than 65536 bytes (RAYCALC_MAX_LINE sets the limit)
? 2

# RAYCALC_MAX_LINE=20: "o=0,0,-5 d=0,0,1" is 16 bytes and runs (t = 4 at
# (0,0,-1), as everywhere); the 26-byte "o=0,0,-5 d=0,0,1 c=0,0,0" is
# over the limit.  The limit counts the bytes before the newline.
test batch-4.8.1 RAYCALC_MAX_LINE sets the limit
$ printf 'o=0,0,-5 d=0,0,1\no=0,0,-5 d=0,0,1 c=0,0,0\n' | RAYCALC_MAX_LINE=20 raycalc --batch sphere
> 4 0 0 -1
> error
! raycalc: line 2: line longer than 20 bytes (RAYCALC_MAX_LINE sets the limit)
? 2

# A stream without a newline: its error comes once the limit is passed,
# and the rest is read and dropped in fixed memory (200000 zero bytes).
test batch-4.8.2 no newline at all: one error, bounded memory
$ head -c 200000 /dev/zero | raycalc --batch sphere
> error
! raycalc: line 1: line longer than 65536 bytes (RAYCALC_MAX_LINE sets the limit)
? 2

test batch-4.8.3 a bad RAYCALC_MAX_LINE is refused before any line
$ printf 'o=0,0,-5 d=0,0,1\n' | RAYCALC_MAX_LINE=64k raycalc --batch sphere
! raycalc: RAYCALC_MAX_LINE=64k: expected an integer from 16 to 1073741824
? 2

test batch-4.9 every line bad
$ printf 'r=0\nr=-2\n' | raycalc --batch sphere o=0,0,-5 d=0,0,1
> error
> error
! raycalc: line 1: r=0: radius must be positive
! raycalc: line 2: r=-2: radius must be positive
? 2

test batch-4.10 a bad command-line word stops before any line is read
$ printf 'o=0,0,-5 d=0,0,1\n' | raycalc --batch sphere r=x
! raycalc: r=x: not a number
? 2

# --- 5. JSON Lines -------------------------------------------------------

# One object per line: the first keys are fixed by raycalc(1), JSON; t = 4 and
# the first hit's point (0,0,-1) as in 1.1; the miss has hit false and no
# hits; the bad line is {"line":N,"error":MESSAGE}.
test batch-5.1 --json: JSON Lines, one object per exercise line
$ printf 'o=0,0,-5 d=0,0,1\n# c\no=0,5,-5 d=0,0,1\nr=-1\n' | raycalc --json --batch sphere o=0,0,-5 d=0,0,1 | awk '{ h = index($0, "\"hit\":true") ? "hit" : index($0, "\"hit\":false") ? "nohit" : "other"; p = index($0, "\"primitive\":\"sphere\"") ? "sphere" : "-"; e = index($0, "\"hits\":[]") ? "nohits" : index($0, "\"hits\":[{\"t\":4,") ? "t4" : "-"; if (substr($0, 1, 1) == "{" && substr($0, length($0)) == "}") print p, h, e; else print "not an object: " $0 }'
> sphere hit t4
> sphere nohit nohits
> - other -
!~ raycalc: line 4: r=-1: radius must be positive
? 0

test batch-5.2 --json error lines are JSON objects
$ printf 'r=-1\n' | raycalc --json --batch sphere o=0,0,-5 d=0,0,1
> {"line":1,"error":"r=-1: radius must be positive"}
! raycalc: line 1: r=-1: radius must be positive
? 2

test batch-5.3 --json escapes quotes and backslashes in error messages
$ printf 'r="\\\n' | raycalc --json --batch sphere o=0,0,-5 d=0,0,1
> {"line":1,"error":"r=\"\\: not a number"}
! raycalc: line 1: r="\: not a number
? 2

# --- 6. many lines -------------------------------------------------------

test batch-6.1 1000 lines give 1000 answers
$ awk 'BEGIN { for (i = 0; i < 1000; i++) print "o=0,0,-5 d=0,0," (i % 2 + 1) }' | raycalc --batch sphere | awk '{ n[$0]++ } END { print n["4 0 0 -1"], n["2 0 0 -1"], NR }'
> 500 500 1000
? 0

test batch-4.11 a NUL byte makes the line bad, not shorter
$ printf 'o=0,0,-5 d=0,0,1\0 r=-1\no=0,0,-5 d=0,0,1\n' | raycalc --batch sphere
> error
> 4 0 0 -1
! raycalc: line 1: a NUL byte (not a text file?)
? 2
