#!/usr/bin/env bash
# Installs plinth from BUILD_DIR into a fresh prefix, then builds tests/consumer against it
# twice - with find_package(plinth) and with pkg-config - and runs both programs.
# Usage: tests/consumer/run.sh BUILD_DIR WORK_DIR   (ctest: test "consumer.install")
set -euo pipefail
build_dir=$(cd "$1" && pwd)
work_dir=$2
here=$(cd "$(dirname "$0")" && pwd)
rm -rf "$work_dir"
mkdir -p "$work_dir"
prefix=$work_dir/prefix

cmake --install "$build_dir" --prefix "$prefix" >/dev/null
test -x "$prefix/bin/plinth"
"$prefix/bin/plinth" --version
# The installed front hands the optimisation commands to the installed plinth-full: its own
# spec error (exit 2), not "cannot run plinth-full" (exit 1).
set +e
"$prefix/bin/plinth" calibrate "$work_dir/no-such-spec.json" 2>"$work_dir/calibrate.err"
code=$?
set -e
grep -q "no-such-spec.json" "$work_dir/calibrate.err" && [ "$code" -eq 2 ] ||
  { echo "installed plinth calibrate: exit $code, $(cat "$work_dir/calibrate.err")"; exit 1; }

# 1. CMake: find_package(plinth) from the prefix only.
cmake -S "$here" -B "$work_dir/cmake-build" -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH="$prefix" >/dev/null
cmake --build "$work_dir/cmake-build" >/dev/null
"$work_dir/cmake-build/consumer"

# 2. pkg-config: one compiler line, no CMake.
pc_file=$(find "$prefix" -name plinth.pc)
export PKG_CONFIG_PATH=$(dirname "$pc_file")
echo "pkg-config: plinth $(pkg-config --modversion plinth)"
# shellcheck disable=SC2046  # the flags are meant to be split
# (-rpath: a shared-library build in a non-system prefix, as any pkg-config user must say.)
c++ -std=c++20 -O2 "$here/main.cpp" -o "$work_dir/consumer-pc" $(pkg-config --cflags --libs plinth) \
  -Wl,-rpath,"$(pkg-config --variable=libdir plinth)"
"$work_dir/consumer-pc"
echo "consumer: find_package and pkg-config builds pass"
