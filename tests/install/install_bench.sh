#!/bin/sh
# The chip's package as a test-bench author uses it: install it (component dev), move the
# installed tree elsewhere (nothing may point back into the source or build tree), then
# configure, build and run a bench outside the tree against it with find_package(arborist_vp).
#
#   install_bench.sh <cmake> <build dir> <source dir> <work dir> <generator>
set -eu
CMAKE=$1 BUILD=$2 SRC=$3 WORK=$4 GEN=$5
fail() { echo "install_bench: $*" >&2; exit 1; }

rm -rf "$WORK"
mkdir -p "$WORK"
"$CMAKE" --install "$BUILD" --prefix "$WORK/stage" --component dev >"$WORK/install.log" || {
  cat "$WORK/install.log"; fail "cmake --install --component dev failed"; }
mv "$WORK/stage" "$WORK/pkg"
PKG=$WORK/pkg

for f in lib/cmake/arborist_vp/arborist_vpConfig.cmake lib/cmake/arborist_vp/arborist_vpConfigVersion.cmake \
         lib/cmake/arborist_vp/arborist_vpTargets.cmake lib/libarborist_vp_memory.a lib/libarborist_rtl.a \
         include/arborist/vp/memory/multibank_sram.hpp include/arborist/vp/toolbox/commit_arbiter_if.hpp \
         include/arborist/vp/kdtree/kd_if.hpp include/arborist/rtl/commit_arbiter_rtl.hpp \
         include/arborist/regmap/arborist_regs.hpp include/arborist/regmap/arborist_regs.def \
         share/arborist_vp/rtl/toolbox/commit_arbiter.sv share/arborist_vp/rtl/lib/arborist_regs_pkg.sv \
         share/arborist_vp/rtl/README.md; do
  [ -f "$PKG/$f" ] || fail "the installed package has no $f"
done
# Relocatable: no path into the source tree (its .deps/ with SystemC aside), the build tree or
# the install location.
if grep -rnF -e "$SRC/vp" -e "$SRC/rtl" -e "$SRC/workloads" -e "$SRC/host" -e "$BUILD/vp" -e "$BUILD/rtl" -e "$BUILD/workloads" -e "$WORK/stage" \
     "$PKG/lib/cmake" "$PKG/include"; then
  fail "the installed package names the source tree, the build tree or its install location (above)"
fi
if grep -rn '#include "\.\./' "$PKG/include"; then
  fail "the installed headers include files outside include/ (above)"
fi

cp -r "$SRC/tests/install/bench" "$WORK/bench"
"$CMAKE" -S "$WORK/bench" -B "$WORK/bench-build" -G "$GEN" -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_PREFIX_PATH="$PKG" >"$WORK/configure.log" 2>&1 || {
  cat "$WORK/configure.log"; fail "configuring the bench against the package failed"; }
"$CMAKE" --build "$WORK/bench-build" >"$WORK/build.log" 2>&1 || {
  cat "$WORK/build.log"; fail "building the bench against the package failed"; }
if grep -rnF -e "$SRC/vp" -e "$SRC/rtl" -e "$BUILD/vp" -e "$BUILD/rtl" "$WORK/bench-build/CMakeCache.txt" \
     "$WORK/bench-build/CMakeFiles/arbiter_bench.dir/flags.make" 2>/dev/null; then
  fail "the bench's build uses files of the source or build tree (above)"
fi
out=$("$WORK/bench-build/arbiter_bench" 2>&1) || { echo "$out"; fail "the bench failed"; }
echo "$out" | grep -q "TLM = RTL" || { echo "$out"; fail "the bench did not report TLM = RTL"; }
echo "$out"
