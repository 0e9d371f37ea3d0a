# bash completion for raycalc(1)                          -*- shell-script -*-
#
# Installed by "make install" as $(BASHCOMPDIR)/raycalc, where
# bash-completion loads it on demand; or source it from ~/.bashrc.
# Completes options (--method=M with the methods of the primitive typed,
# --digits=N; --any, --all and --explain only for a scene, also before
# either a primitive or a scene is typed; after "bench", bench's own),
# primitive names, and NAME= for the parameters of that primitive, under
# both names (o and origin), leaving out the parameters already given.
# The tables mirror cli/prim.c; tests/run.sh checks them against
# raycalc's own error messages and the options against raycalc --help.

# The parameters of a primitive, as NAME|ALIAS (or NAME when it has none).
_raycalc_params() {
	case $1 in
	sphere) echo "o|origin d|direction c|center r|radius tmin tmax" ;;
	plane) echo "o|origin d|direction n|normal D|dist p|point tmin tmax" ;;
	triangle) echo "o|origin d|direction A|vertexA B|vertexB C|vertexC tmin tmax" ;;
	box) echo "o|origin d|direction min max tmin tmax" ;;
	cylinder) echo "o|origin d|direction r|radius c|center axis h|height caps tmin tmax" ;;
	barycentric) echo "A|vertexA B|vertexB C|vertexC p|point" ;;
	disk) echo "o|origin d|direction c|center n|normal r|radius tmin tmax" ;;
	quad) echo "o|origin d|direction Q|corner u v tmin tmax" ;;
	# the ray of "raycalc scene FILE ..."
	scene) echo "o|origin d|direction tmin tmax" ;;
	esac
}

_raycalc_methods() {
	case $1 in
	sphere) echo "stable textbook qroots haines geometric" ;;
	plane) echo "stable textbook" ;;
	triangle) echo "stable textbook mt" ;;
	box) echo "stable textbook inverse" ;;
	cylinder) echo "stable textbook qroots" ;;
	barycentric) echo "stable" ;;
	disk) echo "stable textbook" ;;
	quad) echo "stable textbook" ;;
	*) echo "stable textbook qroots haines mt inverse geometric" ;;
	esac
}

# Both names of the parameter NAME or ALIAS $2 of primitive $1.
_raycalc_names() {
	local p
	for p in $(_raycalc_params "$1"); do
		case "|$p|" in
		*"|$2|"*) echo "${p/|/ }"; return ;;
		esac
	done
}

_raycalc() {
	local primitives="sphere plane triangle box cylinder barycentric disk quad"
	local options="--json --brief -q --method= --ascii --digits= --errors
		--exact --no-exact -u --unbuffered --help --version"
	local line=${COMP_LINE:0:COMP_POINT} cur prim= scene= bench= i w
	local -a reply=()

	# The word being completed, whole: bash splits "--method=st" at the
	# '=' (COMP_WORDBREAKS), so take it from the line itself.
	cur=${line##*[[:space:]]}
	for ((i = 1; i < COMP_CWORD; i++)); do
		w=${COMP_WORDS[i]}
		case $w in
		scene) [[ -z $prim$bench ]] && scene=1 ;;
		bench) [[ $i -eq 1 ]] && bench=1 ;;	# a sub-command first only
		sphere | plane | triangle | box | cylinder | barycentric | disk | quad)
			[[ -z $prim$scene$bench ]] && prim=$w ;;
		esac
	done
	if [[ $COMP_CWORD -eq 1 && bench == "$cur"* ]]; then
		reply+=(bench)
	fi

	case $bench$cur in
	1--primitive=*)
		for w in sphere plane triangle box cylinder disk quad; do
			reply+=("--primitive=$w")
		done
		;;
	1--svg=*)
		for w in $(compgen -f -- "${cur#--svg=}"); do
			reply+=("--svg=$w")
		done
		;;
	1-*)
		reply+=(--quick --json --svg= --primitive= --help)
		;;
	1*)
		;;	# bench takes options only
	--method=*)
		for w in $(_raycalc_methods "$prim"); do
			reply+=("--method=$w")
		done
		;;
	--digits=*)
		for w in 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17; do
			reply+=("--digits=$w")
		done
		;;
	-*)
		reply+=($options)
		# --batch is a primitive's and a scene's, --any, --all and
		# --explain a scene's, --svg= not a scene's
		reply+=(--batch)
		[[ -z $prim ]] && reply+=(--any --all --explain)
		[[ -z $scene ]] && reply+=(--svg=)
		;;
	caps=*)
		[[ $prim == cylinder ]] && reply+=(caps=yes caps=no)
		;;
	*=*)
		;;	# a value: nothing to offer
	*)
		if [[ -n $scene && ${COMP_WORDS[COMP_CWORD - 1]} == scene ]]; then
			compopt -o filenames 2>/dev/null
			COMPREPLY=($(compgen -f -- "$cur"))
			return
		fi
		# after "scene FILE": the ray's words
		[[ -z $prim && -n $scene ]] && prim=scene
		if [[ -z $prim ]]; then
			reply+=($primitives scene)
		else
			local given=" " a
			for ((i = 1; i < COMP_CWORD; i++)); do
				w=${COMP_WORDS[i]}
				[[ ${COMP_WORDS[i + 1]} == = ]] || [[ $w == *=* ]] ||
					continue
				given+="$(_raycalc_names "$prim" "${w%%=*}") "
			done
			for a in $(_raycalc_params "$prim"); do
				for w in ${a/|/ }; do
					[[ $given == *" $w "* ]] || reply+=("$w=")
				done
			done
		fi
		;;
	esac

	COMPREPLY=($(compgen -W "${reply[*]}" -- "$cur"))
	# What bash replaces is the part after the last '=' (or ':').
	if [[ $cur == *[=:]* && $COMP_WORDBREAKS == *=* ]]; then
		local pre=${cur%"${cur##*[=:]}"}
		for i in "${!COMPREPLY[@]}"; do
			COMPREPLY[i]=${COMPREPLY[i]#"$pre"}
		done
	fi
	# NAME= and --method= go on with the value: no space after them.
	for w in "${COMPREPLY[@]}"; do
		if [[ $w == *= ]]; then
			compopt -o nospace 2>/dev/null
			break
		fi
	done
}

complete -F _raycalc raycalc
