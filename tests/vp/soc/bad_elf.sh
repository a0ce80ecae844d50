#!/usr/bin/env bash
# bad_elf.sh OBJCOPY NM GOOD.elf OUT.elf KIND: writes a broken copy of GOOD.elf to OUT.elf.
# KIND: tohost_outside (tohost at 0x10000000, outside RAM), tohost_misaligned (tohost + 2),
# odd_entry (entry 0x80000001), entry_outside (entry 0x10000000), no_load (every PT_LOAD empty).
set -eu
objcopy="$1"; nm="$2"; good="$3"; out="$4"; kind="$5"
mkdir -p "$(dirname "$out")"
case "$kind" in
  tohost_outside) "$objcopy" --strip-symbol tohost --add-symbol tohost=0x10000000,global,object "$good" "$out" ;;
  tohost_misaligned)
    at=$("$nm" "$good" | awk '$3 == "tohost" { print $1 }')
    "$objcopy" --strip-symbol tohost --add-symbol "tohost=$(printf '0x%x' $((0x$at + 2))),global,object" "$good" "$out" ;;
  odd_entry) "$objcopy" --set-start 0x80000001 "$good" "$out" ;;
  entry_outside) "$objcopy" --set-start 0x10000000 "$good" "$out" ;;
  no_load) "$objcopy" --only-section=.comment "$good" "$out" 2>/dev/null ;;
  *) echo "bad_elf.sh: unknown kind $kind" >&2; exit 1 ;;
esac
