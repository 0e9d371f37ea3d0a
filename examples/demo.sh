# demo.sh: run every example exercise with the full derivation.
#
# Usage: sh examples/demo.sh [BUILDDIR]    (make demo runs it with "build")
#
# Puts BUILDDIR (default: build) first on PATH, then runs each
# examples/[0-9]*.sh in order, preceded by "== NN-name: <its title>" and
# followed by a blank line.  A miss (exit status 1) is a normal answer;
# the demo fails (exit 1) only when an example fails with status 2 or
# more (bad input, or raycalc could not be run).

bindir=${1:-build}
if [ ! -d "$bindir" ]; then
	echo "demo.sh: $bindir: no such directory" >&2
	exit 1
fi
bindir=$(CDPATH= cd -- "$bindir" && pwd) || exit 1
PATH=$bindir:$PATH
export PATH

here=$(dirname "$0")
failed=0
for f in "$here"/[0-9]*.sh; do
	[ -f "$f" ] || continue
	name=$(basename "$f" .sh)
	title=$(sed -n '/^#/{s/^#[[:space:]]*//;p;q;}' "$f")
	echo "== $name: $title"
	sh "$f"
	st=$?
	if [ "$st" -gt 1 ]; then
		echo "demo.sh: $name: exit status $st" >&2
		failed=1
	fi
	echo
done
exit $failed
