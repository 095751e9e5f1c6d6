#!/usr/bin/env bash
# The optional MPI build: only the plinth binary, in build-mpi/, then 2-rank runs that must
# equal the serial result byte for byte (CSV and JSON): a sweep, a sweep resumed under 2 ranks
# from an interrupted one (rows of both ranks stream to the CSV as they finish), and a
# fragility run. Needs libopenmpi-dev and openmpi-bin.
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir=${PLINTH_MPI_BUILD_DIR:-build-mpi}
cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=Release -DPLINTH_MPI=ON -DPLINTH_BUILD_TESTS=OFF \
  -DPLINTH_BUILD_BENCH=OFF >/dev/null
cmake --build "$build_dir" --target plinth -j 2 >/dev/null
plinth="$build_dir/cli/plinth"

out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
mpi_flags=(--oversubscribe)
[ "$(id -u)" -ne 0 ] || mpi_flags+=(--allow-run-as-root)
run() { mpirun "${mpi_flags[@]}" -np "$@"; }

spec=examples/sweep_mu_gamma.json
run 1 "$plinth" sweep "$spec" --threads 1 --out-csv "$out/serial.csv" --out-json "$out/serial.json"
run 2 "$plinth" sweep "$spec" --threads 1 --out-csv "$out/mpi.csv" --out-json "$out/mpi.json"
cmp "$out/serial.csv" "$out/mpi.csv"
cmp "$out/serial.json" "$out/mpi.json"
cmp "$out/serial.csv.meta.json" "$out/mpi.csv.meta.json"  # the sidecars: same identity and provenance
echo "test-mpi.sh: 2-rank sweep equals the serial one ($(($(wc -l < "$out/mpi.csv") - 1)) rows)"

# Interrupt a 2-rank sweep once rows have reached the CSV, check that both ranks' rows are there
# (rank 1 has the odd points), then resume it under 2 ranks.
# 600 points of a 40 s record: about 1.6 s serial here (300 points of 20 s took 0.65 s and
# finished before the kill), so that the kill lands mid-run and resume has rows of both ranks
# to keep and rows to compute.
big="$out/long_sweep.json"
cat > "$big" <<'JSON'
{"object": {"shape": "block", "width": 0.1, "height": 0.2, "mass": 5.0}, "surface": {"mu_s": 0.3},
 "motion": {"type": "harmonic", "displacement_amplitude": 0.0015, "frequency": 9.2, "duration": 40.0, "ramp": 0.2},
 "sweep": {"grid": {"surface.mu_s": {"from": 0.1, "to": 0.8, "steps": 200}, "object.width": {"values": [0.05, 0.1, 0.2]}}}}
JSON
t0=$(date +%s.%N)
run 1 "$plinth" sweep "$big" --threads 1 --out-csv "$out/big_serial.csv"
t1=$(date +%s.%N)
rows=$(($(wc -l < "$out/big_serial.csv") - 1))
run 2 "$plinth" sweep "$big" --threads 1 --out-csv "$out/big.csv" &
pid=$!
# Wait until rank 1's rows have reached the CSV (at most 0.1 s after each finishes, but a loaded
# machine may delay them), then interrupt; give up after 20 s or when the sweep ends by itself.
for _ in $(seq 1 2000); do
  kill -0 "$pid" 2>/dev/null || break
  if [ -f "$out/big.csv" ] && [ "$(awk -F, 'NR > 1 && $1 % 2 == 1' "$out/big.csv" | wc -l)" -gt 0 ]; then break; fi
  sleep 0.01
done
kill -TERM "$pid" 2>/dev/null || true
wait "$pid" 2>/dev/null || true
kept=$(($(wc -l < "$out/big.csv") - 1))
odd=$(awk -F, 'NR > 1 && $1 % 2 == 1' "$out/big.csv" | wc -l)
# The point of this part is the resume of an interrupted 2-rank run: a sweep that ended before
# the kill tests nothing, so it fails (make the sweep longer if a machine gets that fast).
if [ "$kept" -ge "$rows" ]; then
  echo "test-mpi.sh: FAIL: the 2-rank sweep finished ($kept of $rows rows) before the interruption" >&2
  exit 1
elif [ "$odd" -eq 0 ]; then
  echo "test-mpi.sh: FAIL: no row of rank 1 reached the CSV in 20 s of a 2-rank sweep" >&2
  exit 1
fi
t2=$(date +%s.%N)
run 2 "$plinth" sweep "$big" --threads 1 --resume --out-csv "$out/big.csv"
t3=$(date +%s.%N)
cmp "$out/big_serial.csv" "$out/big.csv"
echo "test-mpi.sh: interrupted 2-rank sweep kept $kept of $rows rows ($odd from rank 1); resumed under 2 ranks it equals the serial one"

# Throughput of the bench_sweep spec (10^4 simulations) at 1 and 2 ranks, 1 thread each. MPI
# start-up (~0.4 s here) is timed apart, on a one-point shard of the same spec, and taken off.
if [ -f "${PLINTH_BENCH_SPEC:-}" ]; then
  wall() { local s e; s=$(date +%s.%N); "$@"; e=$(date +%s.%N); echo "$e - $s" | bc; }
  for np in 1 2; do
    full=$(wall run "$np" "$plinth" sweep "$PLINTH_BENCH_SPEC" --threads 1 --out-csv "$out/bench_$np.csv")
    fixed=$(wall run "$np" "$plinth" sweep "$PLINTH_BENCH_SPEC" --threads 1 --shard 1/1000000 --out-csv "$out/bench_fixed.csv")
    rows=$(($(wc -l < "$out/bench_$np.csv") - 1))
    echo "test-mpi.sh: bench spec, $np rank(s): $full s wall, $fixed s of it start-up and parse;" \
         "$(echo "$rows / ($full - $fixed)" | bc) rows/s after start-up"
  done
  cmp "$out/bench_1.csv" "$out/bench_2.csv"
fi

frag=examples/fragility_default.json
run 1 "$plinth" fragility "$frag" --threads 1 --runs-csv "$out/f_serial.csv" --out-json "$out/f_serial.json"
run 2 "$plinth" fragility "$frag" --threads 1 --runs-csv "$out/f_mpi.csv" --out-json "$out/f_mpi.json"
cmp "$out/f_serial.csv" "$out/f_mpi.csv"
cmp "$out/f_serial.json" "$out/f_mpi.json"
echo "test-mpi.sh: 2-rank fragility equals the serial one (serial sweep $(echo "$t1 - $t0" | bc) s, resume $(echo "$t3 - $t2" | bc) s)"
