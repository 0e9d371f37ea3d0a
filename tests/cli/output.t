# output.t: a failed write to stdout is an error (issue 7, sbase's rule:
# write errors on stdout are checked at exit).  /dev/full takes the bytes
# and fails the flush with ENOSPC; a closed stdout fails with EBADF.
# Either way: stdout (as captured) empty, one stderr line that starts
# "raycalc: " and says it is a write error, exit status 2, whatever the
# output mode, and also for --help and --version.  A run that writes
# nothing (--brief on a miss) has no write to fail: exit status 1.

test output-1.1 derivation to /dev/full: message, exit 2
$ raycalc sphere o=0,0,-5 d=0,0,1 > /dev/full
!~ raycalc: write error
? 2

test output-1.2 --json to /dev/full: message, exit 2
$ raycalc --json sphere o=0,0,-5 d=0,0,1 > /dev/full
!~ raycalc: write error
? 2

test output-1.3 --brief hit to /dev/full: message, exit 2
$ raycalc --brief sphere o=0,0,-5 d=0,0,1 > /dev/full
!~ raycalc: write error
? 2

test output-1.4 -q hit to /dev/full: message, exit 2
$ raycalc -q plane o=0,0,0 d=1,3,1 n=1,1,0 p=2,0,5 > /dev/full
!~ raycalc: write error
? 2

test output-1.5 --help to /dev/full: message, exit 2
$ raycalc --help > /dev/full
!~ raycalc: write error
? 2

test output-1.6 -h to /dev/full: message, exit 2
$ raycalc -h > /dev/full
!~ raycalc: write error
? 2

test output-1.7 --version to /dev/full: message, exit 2
$ raycalc --version > /dev/full
!~ raycalc: write error
? 2

test output-1.8 --ascii derivation of a miss to /dev/full: message, exit 2
$ raycalc --ascii box o=-2,5,1 d=2,0,1 min=0,0,0 max=4,4,4 > /dev/full
!~ raycalc: write error
? 2

test output-1.9 barycentric --json to /dev/full: message, exit 2
$ raycalc --json barycentric A=1,1 B=5,2 C=2,5 p=6,6 > /dev/full
!~ raycalc: write error
? 2

test output-1.10 --errors --digits=3 triangle to /dev/full: message, exit 2
$ raycalc --errors --digits=3 triangle o=0,0,0 d=1,1,2 A=1,0,0 B=0,1,0 C=0,0,1 > /dev/full
!~ raycalc: write error
? 2

test output-1.11 cylinder --method=textbook to /dev/full: message, exit 2
$ raycalc --method=textbook cylinder o=-8,3,1 d=2,0,1 r=5 > /dev/full
!~ raycalc: write error
? 2

test output-1.12 exactly one stderr line on a write error
$ raycalc sphere o=0,0,-5 d=0,0,1 2>&1 >/dev/full | awk '/^raycalc: .*write error/{n++} END{print NR, n+0}'
> 1 1
? 0

# Nothing to write: no write error.
test output-2.1 --brief miss to /dev/full: nothing written, exit 1
$ raycalc --brief sphere o=0,2,-5 d=0,0,1 > /dev/full
? 1

# Bad input is reported as such, not as a write error.
test output-2.2 bad input to /dev/full: the input message, exit 2
$ raycalc sphere o=0,0,-5 d=0,0,1 r=-1 > /dev/full
! raycalc: r=-1: radius must be positive
? 2

# A closed stdout (EBADF).
test output-3.1 derivation to a closed stdout: message, exit 2
$ raycalc sphere o=0,0,-5 d=0,0,1 >&-
!~ raycalc: write error
? 2

test output-3.2 --version to a closed stdout: message, exit 2
$ raycalc --version >&-
!~ raycalc: write error
? 2

# Batch mode: the answers of every line are output too.
test output-4.1 --batch to /dev/full: message, exit 2
$ printf 'o=0,0,-5 d=0,0,1\no=0,2,-5 d=0,0,1\n' | raycalc --batch sphere > /dev/full
!~ raycalc: write error
? 2

test output-4.2 --batch --json to /dev/full: message, exit 2
$ printf 'o=0,0,-5 d=0,0,1\n' | raycalc --batch --json sphere > /dev/full
!~ raycalc: write error
? 2

# The same runs into a file work (the redirection is not the problem).
test output-5.1 --brief into a file
$ f=${TMPDIR:-/tmp}/raycalc-output.$$; raycalc --brief sphere o=0,0,-5 d=0,0,1 > "$f"; st=$?; cat "$f"; rm -f "$f"; exit $st
> 4 0 0 -1
? 0

test output-5.2 --version is "raycalc VERSION"
$ raycalc --version | sed 's/[0-9][0-9]*\.[0-9][0-9]*\.[0-9][0-9]*$/VERSION/'
> raycalc VERSION
? 0
