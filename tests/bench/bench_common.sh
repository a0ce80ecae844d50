# Sourced by the chip benchmarks: their arguments [BUILD_DIR] [REPEAT] [N7], the two tools, a
# scratch folder removed on exit, and the helpers that read result JSONs and time runs.
set -u
build="${1:-$(dirname "$0")/../../build/release}"
repeat="${2:-3}"
n7="${3:-10000}"
vp="$build/vp/arborist-vp"
golden="$build/host/arborist"
[ -x "$vp" ] && [ -x "$golden" ] || { echo "build first: $vp, $golden" >&2; exit 2; }
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
now() { date +%s.%N; }
# A number from a result JSON ("name": value), the first occurrence.
field() { grep -o "\"$2\": [0-9.e+-]*" "$1" | head -1 | sed -E 's/.*: //'; }
path() { grep -o '"path": \[[^]]*\]' "$1"; }
median() { sort -g | awk '{a[NR]=$1} END {print (NR % 2) ? a[(NR+1)/2] : (a[NR/2] + a[NR/2+1]) / 2}'; }
