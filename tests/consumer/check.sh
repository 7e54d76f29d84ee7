#!/usr/bin/env bash
# The library as other projects take it in, each way built from scratch:
#   1. CMake add_subdirectory, host: build and run the consumer
#   2. CMake FetchContent (local source), host: build and run
#   3. make install PREFIX=tmp, then find_package(upright) and pkg-config, host
#   4. add_subdirectory for the Cortex-M4F (toolchain file), both variants
#   5. add_subdirectory for the Cortex-M0+ with UPRIGHT_VARIANT=fixed: the
#      archive must hold no float instruction or helper
#   6. negative control: a bad UPRIGHT_VARIANT must stop the configure, naming it
# usage: tests/consumer/check.sh BUILD_DIR
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
out=$(mkdir -p "$1" && cd "$1" && pwd)/consumer
rm -rf "$out"
mkdir -p "$out"
src="$root/tests/consumer"
q() { "$@" >"$out/last.log" 2>&1 || { cat "$out/last.log"; echo "consumer: FAILED: $*"; exit 1; }; }
# a build, which must also be free of warnings under the library's own flags
build() {
  q cmake --build "$1"
  if grep -q "warning:" "$out/last.log"; then cat "$out/last.log"; echo "consumer: warnings building $1"; exit 1; fi
}

for mode in subdirectory fetchcontent; do
  q cmake -S "$src" -B "$out/host-$mode" -DUPRIGHT_CONSUME=$mode
  build "$out/host-$mode"
  "$out/host-$mode/consumer"
  echo "consumer: host, $mode: built and ran"
done

make -C "$root" --no-print-directory install PREFIX="$out/prefix" BUILD="$out/install-build" >"$out/install.log" 2>&1 \
  || { cat "$out/install.log"; echo "consumer: make install failed"; exit 1; }
for f in include/upright/upright.h include/upright/upr_q.h lib/libupright.a lib/pkgconfig/upright.pc \
         lib/cmake/upright/uprightConfig.cmake; do
  test -f "$out/prefix/$f" || { echo "consumer: make install left no $f"; exit 1; }
done
q cmake -S "$src" -B "$out/host-package" -DUPRIGHT_CONSUME=package -DCMAKE_PREFIX_PATH="$out/prefix"
build "$out/host-package"
"$out/host-package/consumer"
echo "consumer: host, find_package from make install: built and ran"
(cd "$out" && PKG_CONFIG_PATH="$out/prefix/lib/pkgconfig" \
  cc -std=c99 -Wall -Werror "$src/main.c" $(PKG_CONFIG_PATH="$out/prefix/lib/pkgconfig" pkg-config --cflags --libs upright) \
  -o consumer_pc)
"$out/consumer_pc"
pcver=$(PKG_CONFIG_PATH="$out/prefix/lib/pkgconfig" pkg-config --modversion upright)
pyver=$(sed -n 's/^version = "\(.*\)"/\1/p' "$root/pyproject.toml")
[ "$pcver" = "$pyver" ] || { echo "consumer: lib/CMakeLists.txt says version $pcver, pyproject.toml $pyver"; exit 1; }
echo "consumer: host, pkg-config $pcver (the package's version too): built and ran"

q cmake -S "$src" -B "$out/m4" -DCMAKE_TOOLCHAIN_FILE="$src/arm-none-eabi-m4.cmake"
build "$out/m4"
arm-none-eabi-readelf -h "$out/m4/consumer_fw" | grep -q "Machine:.*ARM" || { echo "consumer: the M4 image is not ARM"; exit 1; }
echo "consumer: Cortex-M4F, add_subdirectory: linked ($(arm-none-eabi-size "$out/m4/consumer_fw" | awk 'NR==2{print $1+$2}') B flash)"

q cmake -S "$src" -B "$out/m0plus" -DCMAKE_TOOLCHAIN_FILE="$src/arm-none-eabi-m0plus.cmake" -DUPRIGHT_VARIANT=fixed
build "$out/m0plus"
"$root/tools/check_nofloat.sh" "$out/m0plus/upright/libupright.a" >/dev/null \
  || { "$root/tools/check_nofloat.sh" "$out/m0plus/upright/libupright.a"; echo "consumer: float in the M0+ fixed build"; exit 1; }
echo "consumer: Cortex-M0+, UPRIGHT_VARIANT=fixed: linked, no float instruction or helper"

if cmake -S "$src" -B "$out/bad" -DUPRIGHT_VARIANT=bogus >"$out/bad.log" 2>&1; then
  echo "consumer: UPRIGHT_VARIANT=bogus was accepted: the check is broken"; exit 1
fi
grep -q "UPRIGHT_VARIANT must be both, fixed or float, not 'bogus'" "$out/bad.log" \
  || { cat "$out/bad.log"; echo "consumer: the bad variant's error does not name it"; exit 1; }
echo "consumer: negative control: UPRIGHT_VARIANT=bogus refused, naming the key"
