#!/bin/sh
# same_result.sh A.json B.json...: every file equals A byte for byte once the provenance line is
# left out (it records the parameters, which these runs set differently on purpose:
# docs/results.md, Provenance); each has the line.
a="$1"; shift
for f in "$a" "$@"; do
  grep -q '^  "provenance": {' "$f" || { echo "FAIL: $f has no provenance line"; exit 1; }
done
for b in "$@"; do
  grep -v '^  "provenance": {' "$a" >"$a.noprov"
  grep -v '^  "provenance": {' "$b" >"$b.noprov"
  cmp "$a.noprov" "$b.noprov" || exit 1
done
