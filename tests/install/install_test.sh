#!/usr/bin/env bash
# The installed library as a user's project sees it (ctest -L install, registered by tests/CMakeLists.txt):
# installs BUILD into a fresh prefix, builds CONSUMER (tests/install/consumer) against it twice, with
# find_package(rotorlab) and with `pkg-config --cflags --libs rotorlab`, and runs each on the installed
# default scene (main.cc checks the flight). The prefix is a new temporary folder, removed on exit: ctest -j
# runs this beside other tests, and other build folders run it at the same time.
#   install_test.sh BUILD CONSUMER
# Environment (tests/CMakeLists.txt sets it): CMAKE_COMMAND, CXX, BUILD_TYPE, LIBDIR and DATADIR (relative to
# the prefix), VERSION, and EXTRA_FLAGS, the compile and link flags every target of BUILD has (the sanitizers).
set -euo pipefail
build=$1
consumer=$2
cmake=${CMAKE_COMMAND:-cmake}
cxx=${CXX:-g++}
libdir=${LIBDIR:-lib}
datadir=${DATADIR:-share}
read -r -a extra <<< "${EXTRA_FLAGS:-}"

work=$(mktemp -d "${TMPDIR:-/tmp}/rotorlab_install_test.XXXXXX")
trap 'rm -rf "$work"' EXIT
prefix=$work/prefix
scene=$prefix/$datadir/rotorlab/scenes/default.yaml

# Every step bounded (600 s in all, under the test's TIMEOUT), so a hung compiler or program fails here and the
# trap still removes the prefix.
bounded() {
  local seconds=$1
  shift
  timeout --kill-after=10 "$seconds" "$@"
}
fail() {
  echo "install test: $*" >&2
  exit 1
}

echo "== cmake --install $build --prefix $prefix"
bounded 60 "$cmake" --install "$build" --prefix "$prefix" > "$work/install.log" 2>&1 ||
  { cat "$work/install.log"; fail "cmake --install failed"; }
for f in "$libdir/cmake/rotorlab/rotorlabConfig.cmake" "$libdir/cmake/rotorlab/rotorlabConfigVersion.cmake" \
         "$libdir/pkgconfig/rotorlab.pc" include/rotorlab/sim/run/simulator.h \
         include/rotorlab/sim/loader/load_scene.h "$datadir/rotorlab/scenes/default.yaml"; do
  [ -f "$prefix/$f" ] || fail "not installed: $f"
done

echo "== find_package(rotorlab) with CMAKE_PREFIX_PATH=$prefix"
# Only this prefix: no package registry, so another install or build folder cannot answer find_package.
bounded 60 "$cmake" -S "$consumer" -B "$work/cmake-build" -DCMAKE_PREFIX_PATH="$prefix" \
  -DCMAKE_BUILD_TYPE="${BUILD_TYPE:-Release}" -DCMAKE_CXX_COMPILER="$cxx" -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF \
  "-DCMAKE_CXX_FLAGS=${EXTRA_FLAGS:-}" "-DCMAKE_EXE_LINKER_FLAGS=${EXTRA_FLAGS:-}" > "$work/configure.log" 2>&1 ||
  { cat "$work/configure.log"; fail "the consumer does not configure"; }
found=$(sed -n 's/^rotorlab_DIR:PATH=//p' "$work/cmake-build/CMakeCache.txt")
[ "$found" = "$prefix/$libdir/cmake/rotorlab" ] || fail "find_package found rotorlab in '$found', not in the prefix"
bounded 180 "$cmake" --build "$work/cmake-build" > "$work/build.log" 2>&1 ||
  { cat "$work/build.log"; fail "the consumer does not build with find_package(rotorlab)"; }
bounded 60 "$work/cmake-build/consumer" "$scene" || fail "the find_package consumer's flight check failed"

echo "== pkg-config --cflags --libs rotorlab with PKG_CONFIG_PATH=$prefix/$libdir/pkgconfig"
export PKG_CONFIG_PATH=$prefix/$libdir/pkgconfig
version=$(pkg-config --modversion rotorlab) || fail "pkg-config does not find rotorlab.pc"
[ -z "${VERSION:-}" ] || [ "$version" = "$VERSION" ] || fail "rotorlab.pc says version $version, the project $VERSION"
read -r -a flags <<< "$(pkg-config --cflags --libs rotorlab)"
echo "${flags[*]}"
bounded 180 "$cxx" -std=c++17 -O2 "${extra[@]}" "$consumer/main.cc" -o "$work/consumer-pc" "${flags[@]}" ||
  fail "the consumer does not compile and link with pkg-config's flags"
bounded 60 "$work/consumer-pc" "$scene" || fail "the pkg-config consumer's flight check failed"
echo "install test: both consumers built against $prefix and flew the installed scene"
