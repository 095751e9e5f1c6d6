#!/usr/bin/env bash
# Builds the libFuzzer targets (tests/fuzz: the AT2 / two-column readers, the JSON spec
# loader, the resume/merge CSV readers) with clang, ASan and UBSan in build-fuzz/, then runs
# each for $PLINTH_FUZZ_SECONDS (default 30) over a temporary copy of its seed corpus (tests/fuzz/corpus/<target>/, plus
# examples/*.json for the spec loader). New corpus entries stay in the temporary copy, never in
# the repository. Fails on any crash, sanitizer report, leak or timeout; the reproducing input
# is kept in build-fuzz/fuzz-artifacts/ (rerun: build-fuzz/tests/fuzz/<target> <file>).
# Needs clang and libclang-rt-14-dev (scripts/test.sh installs them).
set -euo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)
seconds=${PLINTH_FUZZ_SECONDS:-30}
build_dir=${PLINTH_FUZZ_BUILD_DIR:-build-fuzz}

# Everything instrumented for coverage and sanitizers; libFuzzer's main only in the fuzz targets.
flags="-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer"
# Line tables only (-g1): symbolised stack traces at half the compile time of full debug info.
cmake -S . -B "$build_dir" -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O2 -g1 -DNDEBUG" \
  -DCMAKE_CXX_FLAGS="$flags" -DPLINTH_FUZZ=ON -DPLINTH_BUILD_BENCH=OFF >/dev/null
cmake --build "$build_dir" --target fuzz_records fuzz_spec fuzz_resume -j "$(nproc)"

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
artifacts="$root/$build_dir/fuzz-artifacts"
mkdir -p "$artifacts"
export ASAN_OPTIONS=abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1

targets=(fuzz_records fuzz_spec fuzz_resume)
for target in "${targets[@]}"; do
  corpus="$work/$target"
  cp -r "tests/fuzz/corpus/$target" "$corpus"
  if [ "$target" = fuzz_spec ]; then
    cp examples/*.json "$corpus/"
    # Its seven 20 s spectrum-matched records take ~50 s to build under the fuzzer's
    # instrumentation (0.7 s in Release); corpus/fuzz_spec/site_floor_small.json seeds the same keys.
    rm "$corpus/recommend_site_floor.json"
  fi
  echo "fuzz.sh: $target for ${seconds} s over $(ls "$corpus" | wc -l) seed inputs"
  # The spec loader may legitimately build a motion of up to 5e7 samples (400 MB a channel),
  # which takes ~40 s and ~2 GB here under ASan: only an input running 120 s counts as a hang.
  if ! "$root/$build_dir/tests/fuzz/$target" -max_total_time="$seconds" -timeout=120 -rss_limit_mb=4096 \
      -max_len=8192 -dict="tests/fuzz/$target.dict" -print_final_stats=1 -artifact_prefix="$artifacts/$target-" \
      "$corpus" \
      >"$work/$target.log" 2>&1; then
    tail -n 60 "$work/$target.log"
    echo "fuzz.sh: $target FAILED; reproducer(s) in $artifacts" >&2
    exit 1
  fi
  grep -E "^stat::number_of_executed_units|^stat::new_units_added|^stat::peak_rss_mb" "$work/$target.log" || true
done
echo "fuzz.sh: no crash in $((${#targets[@]} * seconds)) s of fuzzing"
