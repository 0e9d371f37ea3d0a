# demo.sh: run every example exercise with the full derivation.
#
# Usage: sh examples/demo.sh [BUILDDIR] [OPTION...]
#
# Puts BUILDDIR first on PATH (without one: ./build, unless raycalc is
# already on PATH), then runs each examples/[0-9]*.sh in order, preceded
# by "== NN-name: <its title>" and followed by a blank line; OPTIONs (e.g. --ascii, --json) are passed
# to raycalc.  A miss (exit status 1) is a normal answer: the demo fails
# (exit 1) only when an example fails with status 2 or more (bad input, or
# raycalc could not be run).  `make demo` runs `sh examples/demo.sh build`.
#
# With --brief (or -q) the demo is quiet: it runs every example with
# --brief and prints only those whose answer differs from the example's
# "# expect:" and "# status:" lines; exit 1 if any does.  (So the test
# runner, which runs every examples/*.sh with --brief, checks them all
# once more through this script.)
#
# status: 0

bindir=
case ${1-} in
'' | -*) command -v raycalc >/dev/null 2>&1 || { [ -d build ] && bindir=build; } ;;
*)	bindir=$1
	shift
	if [ ! -d "$bindir" ]; then
		echo "demo.sh: $bindir: no such directory" >&2
		exit 1
	fi ;;
esac
if [ -n "$bindir" ]; then
	bindir=$(CDPATH= cd -- "$bindir" && pwd) || exit 1
	PATH=$bindir:$PATH
	export PATH
fi

quiet=0
for a do
	case $a in
	--brief | -q) quiet=1 ;;
	esac
done

here=$(dirname "$0")
failed=0

if [ "$quiet" = 1 ]; then
	tmp=${TMPDIR:-/tmp}/raycalc-demo.$$
	trap 'rm -f "$tmp.exp" "$tmp.got"' EXIT
	trap 'exit 2' HUP INT TERM
	for f in "$here"/[0-9]*.sh; do
		[ -f "$f" ] || continue
		name=$(basename "$f" .sh)
		sed -n 's/^# expect: //p' "$f" >"$tmp.exp"
		want=$(sed -n 's/^# status: *\([0-9][0-9]*\) *$/\1/p' "$f" | sed -n 1p)
		[ -n "$want" ] || want=0
		sh "$f" --brief >"$tmp.got" </dev/null
		st=$?
		if ! cmp -s "$tmp.exp" "$tmp.got" || [ "$st" -ne "$want" ]; then
			echo "$name: expected status $want: $(tr '\n' '|' <"$tmp.exp")"
			echo "$name: got      status $st: $(tr '\n' '|' <"$tmp.got")"
			failed=1
		fi
	done
	exit $failed
fi

for f in "$here"/[0-9]*.sh; do
	[ -f "$f" ] || continue
	name=$(basename "$f" .sh)
	title=$(sed -n '/^#/{s/^#[[:space:]]*//;p;q;}' "$f")
	echo "== $name: $title"
	sh "$f" "$@"
	st=$?
	if [ "$st" -gt 1 ]; then
		echo "demo.sh: $name: exit status $st" >&2
		failed=1
	fi
	echo
done
exit $failed
