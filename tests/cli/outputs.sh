#!/usr/bin/env bash
# outputs.sh DIR "FILES" RC REGEX cmd args...: empties DIR, runs cmd as expect.sh does, then
# passes only when DIR holds exactly FILES (space-separated names; "" for none: a refused run
# leaves no output and no temporary file behind).
dir="$1"; want="$2"; shift 2
rm -rf "$dir" && mkdir -p "$dir" || exit 1
"$(dirname "$0")/expect.sh" "$@" || exit 1
have="$(cd "$dir" && ls -A | sort | tr '\n' ' ' | sed 's/ $//')"
want="$(printf '%s\n' $want | sort | tr '\n' ' ' | sed 's/ $//')"
if [ "$have" != "$want" ]; then echo "FAIL: $dir holds '$have', expected '$want'"; exit 1; fi
echo "ok: $dir holds '$have'"
