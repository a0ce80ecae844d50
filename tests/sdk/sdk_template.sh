#!/bin/sh
# The firmware SDK as a developer uses it: install it (component sdk), move the installed tree
# elsewhere (nothing may point back into the source or build tree), copy the template out of
# it, configure and build that with the SDK's toolchain file, and run the image on the VP.
#
#   sdk_template.sh <cmake> <build dir> <source dir> <arborist-vp> <work dir> <generator>
set -eu
CMAKE=$1 BUILD=$2 SRC=$3 VP=$4 WORK=$5 GEN=$6
fail() { echo "sdk_template: $*" >&2; exit 1; }

rm -rf "$WORK"
mkdir -p "$WORK"
"$CMAKE" --install "$BUILD" --prefix "$WORK/stage" --component sdk >"$WORK/install.log" || {
  cat "$WORK/install.log"; fail "cmake --install --component sdk failed"; }
mv "$WORK/stage" "$WORK/sdk"
SDK=$WORK/sdk

for f in include/arborist/hal/hal.hpp include/arborist/hal/accel.hpp include/arborist/regmap/arborist_regs.hpp \
         include/arborist/regmap/platform.hpp include/arborist/regmap/plan_params.hpp \
         include/arborist/regmap/arborist_regs.def include/arborist/regmap/platform.def \
         share/arborist-sdk/common/start.S share/arborist-sdk/common/link.ld share/arborist-sdk/toolchain.cmake \
         share/arborist-sdk/riscv32-picolibc.cmake share/arborist-sdk/template/CMakeLists.txt \
         share/arborist-sdk/template/main.cpp share/arborist-sdk/template/README.md \
         lib/cmake/ArboristSDK/ArboristSDKConfig.cmake lib/cmake/ArboristSDK/ArboristSDKConfigVersion.cmake; do
  [ -f "$SDK/$f" ] || fail "the installed SDK has no $f"
done
# Self-contained: no path into the source tree or the install location, no #include "../".
if grep -rnF -e "$SRC/firmware" -e "$SRC/vp" -e "$WORK/stage" "$SDK"; then
  fail "the installed SDK names the source tree or its install location (above)"
fi
if grep -rn '#include "\.\./' "$SDK/include"; then
  fail "the installed headers include files outside include/ (above)"
fi

# The developer's repository: a copy of the template, nothing else.
cp -r "$SDK/share/arborist-sdk/template" "$WORK/app"
"$CMAKE" -S "$WORK/app" -B "$WORK/app-build" -G "$GEN" \
  -DCMAKE_TOOLCHAIN_FILE="$SDK/share/arborist-sdk/toolchain.cmake" >"$WORK/configure.log" 2>&1 || {
  cat "$WORK/configure.log"; fail "configuring the template failed"; }
"$CMAKE" --build "$WORK/app-build" >"$WORK/build.log" 2>&1 || {
  cat "$WORK/build.log"; fail "building the template failed"; }
grep -q "firmware image check: 1 image(s) OK" "$WORK/build.log" || {
  cat "$WORK/build.log"; fail "no image check in the build"; }
[ -f "$WORK/app-build/app.elf" ] && [ -f "$WORK/app-build/app.dis" ] && [ -f "$WORK/app-build/app.map" ] ||
  fail "the build left no app.elf, app.dis and app.map"
if grep -rnF -e "$SRC/firmware" -e "$SRC/vp" "$WORK/app-build/CMakeCache.txt" \
     "$WORK/app-build/CMakeFiles/app.dir"; then
  fail "the template's build uses files of the source tree (above)"
fi

rc=0
"$VP" run --firmware "$WORK/app-build/app.elf" >"$WORK/run.log" 2>&1 || rc=$?
cat "$WORK/run.log"
[ "$rc" -eq 0 ] || fail "arborist-vp run exited with $rc"
grep -q "app.elf, firmware exit code 0, exit code 0" "$WORK/run.log" || fail "no firmware exit code 0 in the summary"
grep -Eq '^app: path of [0-9]+ points, cost [0-9]+\.[0-9]{3}, [0-9]+ cycles: \(1\.50, 1\.50\) .*\(14\.50, 1\.50\)$' \
  "$WORK/run.log" || fail "the UART output has no path from (1.50, 1.50) to (14.50, 1.50)"
echo "sdk_template: installed, built out of tree and ran on the VP"
