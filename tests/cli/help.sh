#!/usr/bin/env bash
# help.sh "CMD..." CODES DEFAULT OPTION...: `CMD --help` exits 0 and prints the subcommand's
# table: exactly the long options OPTION... (one a line, in any order; no other), the default
# DEFAULT (an extended regular expression, e.g. "--seed N \(=1\)"; "" for none), and an exit-codes
# section that lists each code of CODES (space-separated). The help and the parser are one table:
# every option the help lists is known to the parser, and nothing runs: a value option given
# without its value (`CMD --opt`) is refused as such, a switch given twice as a repetition,
# never as an unknown option.
set -u
read -r -a cmd <<< "$1"; codes="$2"; default="$3"; shift 3
fail() { echo "FAIL: $*"; exit 1; }
out="$("${cmd[@]}" --help 2>&1)"; rc=$?
printf '%s\n' "$out"
[ "$rc" = 0 ] || fail "${cmd[*]} --help: exit $rc"
listed="$(printf '%s\n' "$out" | grep -oE '^  (-[a-zA-Z] \[ )?--[a-z0-9-]+' | sed 's/.*--//' | sort)"
want="$(printf '%s\n' "$@" | sort)"
[ "$listed" = "$want" ] || fail "options listed: $(echo $listed); expected: $(echo $want)"
if [ -n "$default" ]; then printf '%s\n' "$out" | grep -Eq -- "$default" || fail "no default /$default/"; fi
section="$(printf '%s\n' "$out" | sed -n '/^exit codes:$/,$p')"
[ -n "$section" ] || fail "no exit-codes section"
for c in $codes; do
  printf '%s\n' "$section" | grep -Eq "^  $c  [^ ]" || fail "exit code $c is not listed"
done
value_re='^ [^] ]'  # "--opt VALUE ..." (not "--opt  text" nor "-h [ --help ]")
for o in "$@"; do
  [ "$o" = help ] && continue
  line="$(printf '%s\n' "$out" | grep -E -m1 -- "^  (-[a-zA-Z] \[ )?--$o( |$)")"
  after="${line#*--$o}"
  if [[ "$after" =~ $value_re ]]; then args=("--$o"); problem="needs a value"
  else args=("--$o" "--$o"); problem="given more than once"; fi
  msg="$("${cmd[@]}" "${args[@]}" 2>&1)"; rc=$?
  [ "$rc" = 2 ] || fail "${cmd[*]} ${args[*]}: exit $rc: $msg"
  printf '%s\n' "$msg" | grep -Eq -- "error: --$o: $problem" || fail "${cmd[*]} ${args[*]}: $msg"
done
echo "ok: ${cmd[*]} --help lists the $# options of its table, a default and the exit codes $codes"
