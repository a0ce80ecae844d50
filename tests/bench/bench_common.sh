# Sourced by the chip benchmarks: their arguments [BUILD_DIR] [REPEAT] [N7], the two tools, a
# scratch folder removed on exit, and the helpers that read result JSONs and time runs.
set -u
build="${1:-$(dirname "$0")/../../build/release}"
repeat="${2:-3}"
n7="${3:-10000}"
vp="$build/vp/arborist-vp"
golden="$build/host/arborist"
json="$build/workloads/arborist-json"
[ -x "$vp" ] && [ -x "$golden" ] && [ -x "$json" ] || { echo "build first: $vp, $golden, $json" >&2; exit 2; }
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
now() { date +%s.%N; }
# A field of a result JSON read through the schema (docs/results.md: cycles, path_cost,
# counters.accel.manager.rounds, ...), empty when the file is not a valid result or has no such
# field; equal numbers print equal.
field() { "$json" get "$1" "$2" 2>/dev/null; }
path() { field "$1" path; }
median() { sort -g | awk '{a[NR]=$1} END {print (NR % 2) ? a[(NR+1)/2] : (a[NR/2] + a[NR/2+1]) / 2}'; }
