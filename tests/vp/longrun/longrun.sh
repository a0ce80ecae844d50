#!/usr/bin/env bash
# longrun.sh MODE VP NM READELF LONGRUN.elf DIR N [arborist-vp run options...]
#   run:    N queries back to back on one chip; passes when the firmware exits with 0 (every
#           repeated query equal to its configuration's first run, cycles included).
#   fresh:  N queries, then each configuration alone on a fresh chip (a new VP process, one
#           query): its line must equal the long run's, cycles included.
#   memory: N and 4N queries; the peak host memory (/usr/bin/time's max RSS, the median of three
#           runs each) of the 4N run must not exceed the N run's by more than 512 KiB.
set -u -o pipefail
mode="$1"; vp="$2"; nm="$3"; readelf="$4"; elf="$5"; dir="$6"; n="$7"; shift 7
args=$(dirname "$0")/longrun_args.sh
mkdir -p "$dir"
image() { "$args" "$nm" "$readelf" "$elf" "$dir/$1.elf" "${@:2}" || exit 1; }

case "$mode" in
  run)
    image long "$n"
    "$vp" run --firmware "$dir/long.elf" "$@" > "$dir/long.txt" 2>&1; rc=$?
    grep -E '^longrun: (query|first|now|[0-9]+ queries)' "$dir/long.txt"
    [ $rc -eq 0 ] || { echo "FAIL: exit code $rc"; exit 1; }
    grep -q "^longrun: $n queries, .* 0 errors, 0 mismatches" "$dir/long.txt" || { echo "FAIL: no summary of $n queries"; exit 1; }
    echo "ok: $n queries, each equal to its configuration's first run"
    ;;
  fresh)
    image long "$n"
    # Its own check (repeats equal to first runs) is the run mode's: here its first runs count.
    "$vp" run --firmware "$dir/long.elf" "$@" > "$dir/long.txt" 2>&1
    grep -q "^longrun: $n queries, .* 0 errors" "$dir/long.txt" || { cat "$dir/long.txt"; echo "FAIL: the long run"; exit 1; }
    grep '^longrun: configuration ' "$dir/long.txt" > "$dir/long.sig"
    [ -s "$dir/long.sig" ] || { echo "FAIL: no configuration lines"; exit 1; }
    fail=0
    while read -r _ _ c _; do
      c="${c%:}"
      image "fresh$c" 1 "$c"
      "$vp" run --firmware "$dir/fresh$c.elf" "$@" > "$dir/fresh$c.txt" 2>&1
      want=$(grep "^longrun: configuration $c:" "$dir/long.sig")
      have=$(grep "^longrun: configuration $c:" "$dir/fresh$c.txt")
      if [ "$want" != "$have" ]; then
        echo "FAIL: configuration $c: long run '$want', fresh chip '$have'"; fail=1
      fi
    done < "$dir/long.sig"
    [ $fail -eq 0 ] || exit 1
    echo "ok: $(wc -l < "$dir/long.sig") configurations, each the same on a fresh chip as after $n queries"
    ;;
  memory)
    rss() {
      for r in 1 2 3; do
        # The memory, not the repeats' check (the run mode's), is measured: exit code 1 is a run too.
        /usr/bin/time -f '%M' -o "$dir/rss" "$vp" run --firmware "$dir/$1.elf" --quiet "${@:2}" > "$dir/$1.txt" 2>&1
        grep -q '^longrun: [0-9]* queries, .* 0 errors' "$dir/$1.txt" ||
          { cat "$dir/$1.txt" >&2; echo "FAIL: the $1 run" >&2; exit 1; }
        tail -n 1 "$dir/rss"
      done | sort -n | sed -n 2p
    }
    image n "$n"
    image n4 $((4 * n))
    a=$(rss n "$@") || exit 1
    b=$(rss n4 "$@") || exit 1
    echo "max RSS (median of 3): $n queries $a KiB, $((4 * n)) queries $b KiB, difference $((b - a)) KiB"
    [ $((b - a)) -le 512 ] || { echo "FAIL: host memory grows with the queries"; exit 1; }
    echo "ok: no growth beyond 512 KiB"
    ;;
  *) echo "longrun.sh: unknown mode $mode" >&2; exit 2 ;;
esac
