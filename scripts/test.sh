#!/usr/bin/env bash
# Every test: set up and build (Release), run the suite; then the same suite under
# AddressSanitizer + UndefinedBehaviorSanitizer in build-asan/.
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=$(nproc)
# Headless Chromium renders the recommend report in tests/cli (they skip without it).
export PLINTH_EXTRA_PACKAGES="${PLINTH_EXTRA_PACKAGES:-} chromium"
# clang + compiler-rt give libFuzzer for scripts/fuzz.sh (the last step).
export PLINTH_EXTRA_PACKAGES="$PLINTH_EXTRA_PACKAGES clang libclang-rt-14-dev"
# OpenMPI for the optional MPI build of plinth sweep (scripts/test-mpi.sh).
export PLINTH_EXTRA_PACKAGES="$PLINTH_EXTRA_PACKAGES libopenmpi-dev openmpi-bin"
# The Python module (cli/python, pybind11) and the pytest suites: the module's, and the schema
# checked against the parsers by an independent validator (python3-jsonschema).
export PLINTH_EXTRA_PACKAGES="$PLINTH_EXTRA_PACKAGES pybind11-dev python3-dev python3-numpy python3-pytest python3-jsonschema"

# The date in JSON results comes from SOURCE_DATE_EPOCH when set: the commit's, so that runs
# compared byte for byte agree even across midnight.
export SOURCE_DATE_EPOCH="${SOURCE_DATE_EPOCH:-$(git log -1 --format=%ct 2>/dev/null || echo 0)}"

scripts/setup.sh
ctest --test-dir build --output-on-failure -j "$jobs"

# -O1 -g1 (line tables): symbolised sanitizer reports at about half the compile time of -O2 -g,
# the longest step of this script.
PLINTH_BUILD_DIR=build-asan scripts/setup.sh -DCMAKE_BUILD_TYPE=RelWithDebInfo -DPLINTH_SANITIZE=ON \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" -DPLINTH_BUILD_BENCH=OFF
ASAN_OPTIONS=detect_leaks=0:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  ctest --test-dir build-asan --output-on-failure -j "$jobs" -LE slow
scripts/fuzz.sh
scripts/test-mpi.sh
echo "test.sh: all tests passed (Release, ASan+UBSan, fuzzers, 2-rank MPI sweep)"
