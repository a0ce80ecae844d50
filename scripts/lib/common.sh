# Shared steps of ./scripts/run and ./scripts/test: install what is missing, build SystemC
# once (cached by version and compiler), configure and build the project.
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
PRESET="${ARBORIST_PRESET:-release}"
BUILD_DIR="$ROOT/build/$PRESET"
SYSTEMC_VERSION=2.3.4
SYSTEMC_SHA256=83ef55e30cf18b02f9405c9252c86f3b34e0b96be051c0def9fc8e57a0653dfb
JOBS="$(nproc 2>/dev/null || echo 2)"

log() { printf '[arborist] %s\n' "$*" >&2; }
die() { printf '[arborist] error: %s\n' "$*" >&2; exit 1; }

as_root() { if [ "$(id -u)" = 0 ]; then "$@"; else sudo "$@"; fi; }

# Debian packages the build needs (the OMPL packages are test-only dependencies: ompl-demos has
# ompl_benchmark_statistics, which reads the planner benchmark's OMPL logs; clang and
# libclang-rt-14-dev, libFuzzer and the sanitizer runtimes, build the fuzz preset; python3 runs
# arborist-vp sweep, slurm-wlm and munge the local Slurm its Slurm backend is tested on).
PACKAGES=(cmake g++ make libeigen3-dev libboost-dev libgtest-dev verilator
          gcc-riscv64-unknown-elf picolibc-riscv64-unknown-elf liboctomap-dev
          libompl-dev ompl-demos gdb-multiarch dpkg-dev locales time clang libclang-rt-14-dev
          nlohmann-json3-dev libboost-program-options-dev python3 slurm-wlm munge
          python3-matplotlib python3-optuna yosys)

ensure_packages() {
  local missing=()
  for p in "${PACKAGES[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed' || missing+=("$p")
  done
  [ ${#missing[@]} -eq 0 ] && return 0
  log "installing Debian packages: ${missing[*]}"
  as_root apt-get update -q >/dev/null
  as_root env DEBIAN_FRONTEND=noninteractive apt-get install -y -q "${missing[@]}" >/dev/null \
    || die "apt-get could not install: ${missing[*]}"
}

# A deb-src entry for the configured Debian archive, derived from the machine's own
# sources (no host name is written here), so that apt-get source can fetch SystemC.
ensure_deb_src() {
  local out=/etc/apt/sources.list.d/arborist-deb-src.sources
  [ -f "$out" ] && return 0
  local src=/etc/apt/sources.list.d/debian.sources
  if [ -f "$src" ]; then
    sed -e 's/^Types: deb$/Types: deb-src/' "$src" | as_root tee "$out" >/dev/null
  elif [ -f /etc/apt/sources.list ]; then
    grep -E '^deb ' /etc/apt/sources.list | sed -e 's/^deb /deb-src /' \
      | as_root tee /etc/apt/sources.list.d/arborist-deb-src.list >/dev/null
    as_root touch "$out"
  else
    die "no apt sources found to derive a deb-src entry from"
  fi
  as_root apt-get update -q >/dev/null
}

compiler_key() {
  local cxx="${CXX:-c++}"
  { "$cxx" --version | head -n1; echo "std=17"; } | sha256sum | cut -c1-12
}

# Builds Accellera SystemC from Debian's copy of the upstream tarball into .deps/.
ensure_systemc() {
  local key; key="$(compiler_key)"
  local prefix="$ROOT/.deps/systemc-$SYSTEMC_VERSION-$key"
  if [ -f "$prefix/.complete" ]; then
    ln -sfn "$(basename "$prefix")" "$ROOT/.deps/systemc"  # relative: a worktree may share .deps/
    return 0
  fi
  log "building SystemC $SYSTEMC_VERSION from source (once; cached in ${prefix#$ROOT/})"
  ensure_deb_src
  local work="$ROOT/.deps/src"
  rm -rf "$work" && mkdir -p "$work"
  (cd "$work" && apt-get source --download-only "systemc=$SYSTEMC_VERSION*" >/dev/null 2>&1 \
     || apt-get source --download-only systemc >/dev/null 2>&1) \
    || die "apt-get source could not fetch the systemc source package"
  local tarball="$work/systemc_$SYSTEMC_VERSION.orig.tar.gz"
  [ -f "$tarball" ] || die "$tarball missing after apt-get source"
  echo "$SYSTEMC_SHA256  $tarball" | sha256sum -c --quiet - \
    || die "sha256 of $tarball does not match the Accellera $SYSTEMC_VERSION release"
  tar -xzf "$tarball" -C "$work"
  cmake -S "$work/systemc-$SYSTEMC_VERSION" -B "$work/build" -DCMAKE_BUILD_TYPE=Release \
        -DCMAKE_CXX_STANDARD=17 -DBUILD_SHARED_LIBS=ON -DENABLE_EXAMPLES=OFF \
        -DCMAKE_INSTALL_PREFIX="$prefix" >"$work/configure.log" 2>&1 \
    || die "SystemC configure failed: see $work/configure.log"
  cmake --build "$work/build" -j"$JOBS" >"$work/build.log" 2>&1 \
    || die "SystemC build failed: see $work/build.log"
  cmake --install "$work/build" >"$work/install.log" 2>&1 || die "SystemC install failed"
  touch "$prefix/.complete"
  ln -sfn "$(basename "$prefix")" "$ROOT/.deps/systemc"  # relative: a worktree may share .deps/
  rm -rf "$work"
}

# Switches the build to another preset (build/<preset>); build_project then builds that one.
use_preset() {
  PRESET="$1"
  BUILD_DIR="$ROOT/build/$PRESET"
}

build_project() {
  ensure_packages
  ensure_systemc
  if [ ! -f "$BUILD_DIR/CMakeCache.txt" ]; then
    log "configuring ($PRESET)"
    cmake --preset "$PRESET" -S "$ROOT" >"$ROOT/build/configure-$PRESET.log" 2>&1 \
      || { cat "$ROOT/build/configure-$PRESET.log" >&2; die "configure failed"; }
  fi
  log "building ($PRESET)"
  local blog="$ROOT/build/build-$PRESET.log"
  cmake --build "$BUILD_DIR" -j"$JOBS" >"$blog" 2>&1 || { tail -n 60 "$blog" >&2; die "build failed: see $blog"; }
  grep -E 'warning:' "$blog" >&2 || true
}
