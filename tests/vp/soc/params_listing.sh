#!/bin/sh
# params_listing.sh ARBORIST_VP NAME [arborist-vp params options...]
# The whole `arborist-vp params` listing (every parameter's name, value, default, unit, range and
# description, in declaration order) must equal tests/vp/soc/params_listing/NAME.txt byte for
# byte. The blocks declare their own parameters (declare_params beside each Config) and the
# accelerator composes them; this shows when a move or a new block changes a name, a default or
# the order by accident. When meant (a new parameter, a new default), regenerate with
#   ARBORIST_UPDATE_GOLDEN=1 ctest -R vp.params_listing
# and commit the new files with the change that explains them.
set -u
vp=$1; name=$2; shift 2
want="$(dirname "$0")/params_listing/$name.txt"
got=$(mktemp) || exit 1
trap 'rm -f "$got"' EXIT
"$vp" params "$@" >"$got" 2>&1 || { echo "arborist-vp params $* failed:"; cat "$got"; exit 1; }
if [ "${ARBORIST_UPDATE_GOLDEN:-0}" = 1 ]; then
  cp "$got" "$want" && echo "updated $want" && exit 0
fi
[ -f "$want" ] || { echo "no expected listing $want (ARBORIST_UPDATE_GOLDEN=1 writes it)"; exit 1; }
if ! cmp -s "$want" "$got"; then
  echo "the listing differs from $want (ARBORIST_UPDATE_GOLDEN=1 if meant):"
  diff "$want" "$got" | head -40
  exit 1
fi
echo "same as $want: $(wc -l <"$got") parameters"
