# Sourced by the explore tests: their arguments VP SPEC DIR, DIR made empty, fail(), and $py, a
# Python with optuna (the one on PATH, else the system's).
set -u
vp="$1"; spec="$2"; dir="$3"
fail() { echo "FAIL: $*"; exit 1; }
rm -rf "$dir"; mkdir -p "$dir"
py="${ARBORIST_PYTHON:-python3}"
"$py" -c 'import optuna' 2>/dev/null || py=/usr/bin/python3
