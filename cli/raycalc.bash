# bash completion for raycalc(1)                          -*- shell-script -*-
#
# Installed by "make install" as $(BASHCOMPDIR)/raycalc, where
# bash-completion loads it on demand; or source it from ~/.bashrc.
# Completes options (--method=M with the methods of the primitive typed,
# --digits=N; --any, --all and --explain only for a scene, also before
# either a primitive or a scene is typed; after "bench", bench's own),
# primitive names, and NAME= for the parameters of that primitive, under
# both names (o and origin), leaving out the parameters already given.
# The primitives, parameters and methods are raycalc's own, from
# "raycalc --list"; tests/run.sh checks them against raycalc's error
# messages and the options against raycalc --help.

# The table, from raycalc itself ("raycalc --list": one primitive a line,
# "NAME params=P|ALIAS,... [yesno=P,...] methods=M,... [bench]"), asked
# of the command being completed once per completion.
_raycalc_table=
_raycalc_list() {
	[[ -n $_raycalc_table ]] ||
		_raycalc_table=$(command "${COMP_WORDS[0]:-raycalc}" --list \
		    2>/dev/null </dev/null)
	printf '%s\n' "$_raycalc_table"
}

# Field $2 (params, yesno, methods) of primitive $1, the commas as spaces.
_raycalc_field() {
	local name f
	while read -r name f; do
		[[ $name == "$1" ]] || continue
		for f in $f; do
			[[ $f == "$2="* ]] && echo "${f#*=}" | tr ',' ' '
		done
	done < <(_raycalc_list)
}

# The parameters of a primitive, as NAME|ALIAS (or NAME when it has none).
_raycalc_params() {
	if [[ $1 == scene ]]; then	# the ray of "raycalc scene FILE ..."
		echo "o|origin d|direction tmin tmax"
	else
		_raycalc_field "$1" params
	fi
}

# The methods of a primitive (all of them for none).
_raycalc_methods() {
	local name f m all=
	if [[ -n $1 ]]; then
		_raycalc_field "$1" methods
		return
	fi
	while read -r name f; do
		for m in $(_raycalc_field "$name" methods); do
			[[ " $all " == *" $m "* ]] || all+="${all:+ }$m"
		done
	done < <(_raycalc_list)
	echo "$all"
}

# The primitives; with bench, those raycalc bench times.
_raycalc_prims() {
	local name f
	while read -r name f; do
		[[ -z $1 || " $f " == *" bench "* ]] && echo "$name"
	done < <(_raycalc_list)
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
	local primitives options="--json --brief -q --method= --ascii --digits=
		--errors --exact --no-exact -u --unbuffered --help --version"
	local line=${COMP_LINE:0:COMP_POINT} cur prim= scene= bench= i w
	local -a reply=()

	_raycalc_table=
	primitives=$(_raycalc_prims | tr '\n' ' ')

	# The word being completed, whole: bash splits "--method=st" at the
	# '=' (COMP_WORDBREAKS), so take it from the line itself.
	cur=${line##*[[:space:]]}
	for ((i = 1; i < COMP_CWORD; i++)); do
		w=${COMP_WORDS[i]}
		case $w in
		scene) [[ -z $prim$bench ]] && scene=1 ;;
		bench) [[ $i -eq 1 ]] && bench=1 ;;	# a sub-command first only
		*)
			[[ -z $prim$scene$bench && " $primitives " == *" $w "* ]] &&
				prim=$w ;;
		esac
	done
	if [[ $COMP_CWORD -eq 1 && bench == "$cur"* ]]; then
		reply+=(bench)
	fi

	case $bench$cur in
	1--primitive=*)
		for w in $(_raycalc_prims bench); do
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
		# --explain a scene's, --svg=, --latex, --standalone and --list
		# not a scene's
		reply+=(--batch)
		[[ -z $prim ]] && reply+=(--any --all --explain)
		[[ -z $scene ]] && reply+=(--svg= --latex --standalone --list)
		;;
	*=*)
		# a parameter that takes yes or no, else a value: nothing to offer
		for w in $(_raycalc_field "$prim" yesno); do
			[[ $cur == "$w="* ]] && reply+=("$w=yes" "$w=no")
		done
		;;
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
