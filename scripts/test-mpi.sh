#!/usr/bin/env bash
# The optional MPI build: only the plinth binary, in build-mpi/, then a 2-rank sweep that must
# equal the serial result byte for byte (CSV and JSON). Needs libopenmpi-dev and openmpi-bin.
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir=${PLINTH_MPI_BUILD_DIR:-build-mpi}
cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=Release -DPLINTH_MPI=ON -DPLINTH_BUILD_TESTS=OFF \
  -DPLINTH_BUILD_BENCH=OFF >/dev/null
cmake --build "$build_dir" --target plinth -j "$(nproc)"

out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
mpi_flags=(--oversubscribe)
[ "$(id -u)" -ne 0 ] || mpi_flags+=(--allow-run-as-root)
spec=examples/sweep_mu_gamma.json
mpirun "${mpi_flags[@]}" -np 1 "$build_dir/cli/plinth" sweep "$spec" --threads 1 \
  --out-csv "$out/serial.csv" --out-json "$out/serial.json"
mpirun "${mpi_flags[@]}" -np 2 "$build_dir/cli/plinth" sweep "$spec" --threads 1 \
  --out-csv "$out/mpi.csv" --out-json "$out/mpi.json"
cmp "$out/serial.csv" "$out/mpi.csv"
cmp "$out/serial.json" "$out/mpi.json"
echo "test-mpi.sh: 2-rank sweep equals the serial one ($(($(wc -l < "$out/mpi.csv") - 2)) rows)"
