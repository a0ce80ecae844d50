#!/usr/bin/env bash
# longrun_args.sh NM READELF IN.elf OUT.elf QUERIES [ONLY [VERBOSE]]: writes a copy of the
# longrun image with its g_longrun_args (magic, queries, only configuration, verbose) set:
# the words are patched at the symbol's file offset (its address in the PT_LOAD segment that
# holds it), so the image is otherwise byte for byte the built one.
set -eu
nm="$1"; readelf="$2"; in="$3"; out="$4"; queries="$5"; only="${6:-4294967295}"; verbose="${7:-0}"
addr=$("$nm" "$in" | awk '$3 == "g_longrun_args" { print $1 }')
[ -n "$addr" ] || { echo "longrun_args.sh: $in has no g_longrun_args" >&2; exit 1; }
addr=$((0x$addr))
off=""
while read -r type o v _ f _; do
  [ "$type" = LOAD ] || continue
  if [ $addr -ge $((v)) ] && [ $((addr + 16)) -le $((v + f)) ]; then off=$((o + addr - v)); break; fi
done < <("$readelf" -lW "$in")
[ -n "$off" ] || { echo "longrun_args.sh: g_longrun_args is not in a loaded segment with file data" >&2; exit 1; }
mkdir -p "$(dirname "$out")"
cp "$in" "$out.tmp"
le32() { printf '\\x%02x\\x%02x\\x%02x\\x%02x' $(($1 & 255)) $(($1 >> 8 & 255)) $(($1 >> 16 & 255)) $(($1 >> 24 & 255)); }
printf "$(le32 0x4C4F4E47)$(le32 "$queries")$(le32 "$only")$(le32 "$verbose")" |
  dd of="$out.tmp" bs=1 seek="$off" conv=notrunc status=none
mv "$out.tmp" "$out"
