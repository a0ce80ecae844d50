#!/bin/sh
# wave.sh ARBORIST_VP DIR BLOCK[,BLOCK...] [FLAGS]: `--rtl BLOCKS --wave DIR/w.fst` writes each RTL
# block's signals to an FST file (one block: w.fst; several: w.BLOCK.fst each) with a GTKWave
# save file beside it (.gtkw) that opens that file with the block's signals in a group. The FST
# file is checked without GTKWave: its header block (type 0, 329 bytes, big-endian) comes first,
# its end time is past its start, and the save file lists the signals read from its hierarchy;
# no dump was dropped for a time that went back. FLAGS (one word list) go to the run.
set -u
vp=$1; dir=$2; blocks=$3; flags=${4:-}
rm -rf "$dir" && mkdir -p "$dir" || exit 1
n=$(echo "$blocks" | tr ',' '\n' | wc -l)
out=$("$vp" run --workload 2d-maze --samples 3000 --seed 3 --planner arborist --preset asic-tigris+pqr+toolbox \
  --quiet $flags --rtl "$blocks" --wave "$dir/w.fst" 2>&1) ||
  { echo "$out"; echo "FAIL: the run with --wave failed"; exit 1; }
# Verilator drops (and reports) a dump at a time not past the last one: the trace's time must rise.
case "$out" in *"dump call ignored"*) echo "$out"; echo "FAIL: a block's trace time went back"; exit 1 ;; esac
u64() { od -A n -t u1 -j "$2" -N 8 "$1" | awk '{ v = 0; for (i = 1; i <= NF; i++) v = v * 256 + $i; print v }'; }
rc=0
for b in $(echo "$blocks" | tr ',' ' '); do
  if [ "$n" = 1 ]; then base="$dir/w"; else base="$dir/w.$b"; fi
  fst="$base.fst"; gtkw="$base.gtkw"
  [ -s "$fst" ] || { echo "FAIL: $fst missing or empty"; rc=1; continue; }
  [ "$(od -A n -t u1 -N 1 "$fst" | tr -d ' ')" = 0 ] || { echo "FAIL: $fst: no FST header block first"; rc=1; }
  [ "$(u64 "$fst" 1)" = 329 ] || { echo "FAIL: $fst: header block of $(u64 "$fst" 1) bytes, not 329"; rc=1; }
  start=$(u64 "$fst" 9); end=$(u64 "$fst" 17)
  [ "$end" -gt "$start" ] || { echo "FAIL: $fst: end time $end not past the start $start"; rc=1; }
  [ "$(wc -c < "$fst")" -gt 329 ] || { echo "FAIL: $fst: nothing after the header"; rc=1; }
  [ -s "$gtkw" ] || { echo "FAIL: $gtkw missing"; rc=1; continue; }
  grep -qx "\[dumpfile\] \"$(cd "$dir" && pwd)/${fst##*/}\"" "$gtkw" ||
    { echo "FAIL: $gtkw does not open $fst"; rc=1; }
  [ "$(grep -cx -- "-$b" "$gtkw")" = 2 ] || { echo "FAIL: $gtkw: no group $b"; rc=1; }
  for sig in clk rst; do
    grep -q "\.$sig\$" "$gtkw" || { echo "FAIL: $gtkw: no signal $sig"; rc=1; }
  done
  [ "$rc" = 0 ] &&
    echo "$b: $fst ($(wc -c < "$fst") bytes, times $start..$end), $gtkw ($(grep -c '^[^@[-]' "$gtkw") signals)"
done
for f in "$dir"/* "$dir"/.[!.]*; do
  case "$f" in "$dir/*" | "$dir/.[!.]*") ;; "$dir"/.*) echo "FAIL: left behind: $f"; rc=1 ;;
    *.fst | *.gtkw) ;; *) echo "FAIL: left behind: $f"; rc=1 ;; esac
done
exit $rc
