#!/usr/bin/env bash
# locale_setup.sh DIR: compiles de_DE.UTF-8 with localedef into DIR (the tests use it through
# LOCPATH=DIR, so no system locale needs installing), and checks that it formats numbers with a
# decimal comma (else a test under it would test nothing).
set -u
dir="$1"
mkdir -p "$dir"
[ -d "$dir/de_DE.UTF-8" ] || localedef -i de_DE -f UTF-8 "$dir/de_DE.UTF-8" ||
  { echo "FAIL: localedef could not make de_DE.UTF-8 (Debian: the locales package)"; exit 1; }
got=$(LOCPATH="$dir" LC_ALL=de_DE.UTF-8 bash -c 'printf "%.1f" 0,5' 2>&1)
[ "$got" = "0,5" ] || { echo "FAIL: de_DE.UTF-8 formats 0,5 as '$got', not with a decimal comma"; exit 1; }
echo "ok: de_DE.UTF-8 in $dir formats 0,5 as $got"
