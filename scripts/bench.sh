#!/usr/bin/env bash
# Builds plinth in Release (build-bench/) and runs every benchmark in bench/, writing CSV files,
# SVG plots and the console output of each into a results folder (see bench/README.md).
# Usage: scripts/bench.sh [results_dir]      default: bench/results/ (gitignored)
# Takes about 3-4 minutes on 2 cores. Real records are read from ../shared/records (or
# $PLINTH_RECORDS_DIR); without them the slide-rock work-precision scene is skipped.
set -euo pipefail
out=${1:-bench/results}
mkdir -p "$out"
out=$(cd "$out" && pwd)  # resolve before leaving the caller's directory
cd "$(dirname "$0")/.."
build=${PLINTH_BENCH_BUILD_DIR:-build-bench}
jobs=$(nproc)

cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release -DPLINTH_BUILD_BENCH=ON -DPLINTH_BUILD_TESTS=OFF >/dev/null
targets=(bench_work_precision bench_scaling bench_alloc_check bench_recommend bench_sweep bench_startup plinth)
if grep -q '^benchmark_DIR:PATH=/' "$build/CMakeCache.txt"; then
  targets+=(bench_throughput)
else
  echo "bench.sh: Google Benchmark not found (apt-get install libbenchmark-dev): no throughput benchmark" >&2
fi
cmake --build "$build" -j "$jobs" --target "${targets[@]}"

{
  echo "date: $(date -u +%Y-%m-%dT%H:%M:%SZ)"
  echo "commit: $(git rev-parse --short HEAD 2>/dev/null || echo unknown)"
  lscpu | grep -E '^(Model name|CPU\(s\)|Thread|Core|Socket|L[123])' || true
  echo "load average: $(cut -d' ' -f1-3 /proc/loadavg)"
  echo "compiler: $(c++ --version | head -1)"
} > "$out/machine.txt"
cat "$out/machine.txt"

run() {  # run <target> [args...]: console output to the terminal and to <results>/<target>.txt
  local target=$1
  shift
  echo "== $target"
  "$build/bench/$target" "$@" 2>&1 | tee "$out/$target.txt"
}
run bench_alloc_check
run bench_work_precision "$out"
[[ -x "$build/bench/bench_throughput" ]] && run bench_throughput "$out" --benchmark_color=false
run bench_scaling "$out"
run bench_recommend "$out"
run bench_sweep "$out"
run bench_startup "$out"
echo "bench.sh: results in $out"
