// plinth sweep throughput (issue 7): points per second at 1 and 2 threads for 10^4 cheap
// simulations (a block resting or sliding under a 5 s table motion, a 100 x 100 grid over
// mu_s x width), and the sweep machinery's overhead against bare simulate() calls on the same
// parsed scenes (target: under 5 %). 2 MPI ranks: scripts/test-mpi.sh builds the MPI binary;
// run `mpirun -np 2 build-mpi/cli/plinth sweep <spec>` on the spec this writes.
//
//   bench_sweep [results_dir]   (writes bench_sweep.json and bench_sweep_spec.json there)
#include <algorithm>
#include <atomic>
#include <chrono>
#include <ctime>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "sweep_run.hpp"
#include "sweep_spec.hpp"

using namespace plinth;
using namespace plinth::cli;
using Clock = std::chrono::steady_clock;

namespace {

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

double process_cpu_s() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

// Wall and CPU time of one call (CPU: all threads of the process, so that on a shared machine
// the work done is measured apart from the waiting for a core).
struct Timing {
  double wall = 1e300, cpu = 1e300;
  template <class F>
  void best(F&& f) {
    const double c0 = process_cpu_s();
    const auto t0 = Clock::now();
    f();
    wall = std::min(wall, seconds_since(t0));
    cpu = std::min(cpu, process_cpu_s() - c0);
  }
};

// One sweep spec measured: bare simulate() calls on its parsed scenes against run_sweep (in
// memory and streaming the CSV) at 1 and 2 threads, and the end-to-end cost with the up-front
// validation and parsing of every point included.
nlohmann::ordered_json measure(const nlohmann::json& spec, const std::filesystem::path& out_dir, int repeats) {
  auto t0 = Clock::now();
  const SweepSpec sweep = parse_sweep_spec(spec, ".");
  const double parse_s = seconds_since(t0);

  // Bare: the same parsed scenes, results kept (as the sweep keeps rows), on `threads` threads
  // taking points from a shared counter like the sweep's pool.
  std::vector<SimulationResult> bare(sweep.points);
  auto run_bare = [&](int threads) {
    std::atomic<std::size_t> next{0};
    auto worker = [&] {
      for (std::size_t p = next++; p < sweep.points; p = next++) {
        const SimulateSpec& s = sweep.point_specs[p];
        bare[p] = simulate(s.body, s.surface, sweep.motions[0], s.options);
      }
    };
    std::vector<std::jthread> pool;
    for (int k = 1; k < threads; ++k) pool.emplace_back(worker);
    worker();
  };
  const std::filesystem::path csv = out_dir / "bench_sweep_rows.csv";
  auto run = [&](int threads, bool streamed) {
    SweepRunOptions o;
    o.progress = false;
    o.threads = threads;
    if (streamed) o.csv = csv;
    run_sweep(sweep, o);
  };
  // The machine may be shared: the variants alternate, and each keeps its best of `repeats`,
  // so that a burst of other load does not land on one variant only.
  Timing bare1, bare2, one, two, one_csv, two_csv;
  for (int i = 0; i < repeats; ++i) {
    bare1.best([&] { run_bare(1); });
    one.best([&] { run(1, false); });
    one_csv.best([&] { run(1, true); });
    bare2.best([&] { run_bare(2); });
    two.best([&] { run(2, false); });
    two_csv.best([&] { run(2, true); });
  }
  std::filesystem::remove(csv);

  const double n = static_cast<double>(sweep.rows);
  auto timing = [](const Timing& t) { return nlohmann::ordered_json{{"wall_s", t.wall}, {"cpu_s", t.cpu}}; };
  auto ratio = [](const Timing& sweep_t, const Timing& bare_t) {
    return nlohmann::ordered_json{{"wall", sweep_t.wall / bare_t.wall - 1.0}, {"cpu", sweep_t.cpu / bare_t.cpu - 1.0}};
  };
  return {
      {"simulations", sweep.rows},
      {"repeats", repeats},
      {"bare_us_per_simulation", 1e6 * bare1.cpu / n},
      {"validate_and_parse_s", parse_s},
      {"bare_1_thread", timing(bare1)},
      {"sweep_1_thread", timing(one)},
      {"sweep_1_thread_streamed_csv", timing(one_csv)},
      {"bare_2_threads", timing(bare2)},
      {"sweep_2_threads", timing(two)},
      {"sweep_2_threads_streamed_csv", timing(two_csv)},
      {"points_per_s_bare_1_thread", n / bare1.wall},
      {"points_per_s_1_thread", n / one_csv.wall},
      {"points_per_s_2_threads", n / two_csv.wall},
      // The target of issue 7: the sweep machinery's cost over the bare simulations, < 5 %.
      {"overhead_1_thread", ratio(one, bare1)},
      {"overhead_1_thread_streamed_csv", ratio(one_csv, bare1)},
      {"overhead_2_threads", ratio(two, bare2)},
      {"overhead_2_threads_streamed_csv", ratio(two_csv, bare2)},
      // The whole command's machinery: validating and parsing every point up front (serial,
      // once per run) plus the streamed run, against the bare simulations (CPU).
      {"overhead_end_to_end_1_thread", (parse_s + one_csv.cpu) / bare1.cpu - 1.0},
      {"parse_over_bare_1_thread", parse_s / bare1.cpu},
      {"speedup_2_threads", one_csv.wall / two_csv.wall}};
}

}  // namespace

int main(int argc, char** argv) {
  const std::filesystem::path out_dir = argc > 1 ? argv[1] : ".";
  std::filesystem::create_directories(out_dir);
  // (a) 10^4 cheap simulations (~10 us: a block resting or sliding under a 5 s table motion):
  // the machinery at its most visible.
  const nlohmann::json cheap = nlohmann::json::parse(R"({
    "object": {"shape": "block", "width": 0.2, "height": 0.6, "mass": 10.0},
    "surface": {"mu_s": 0.3},
    "motion": {"type": "harmonic", "acceleration_amplitude": 0.25, "units": "g", "frequency": 3.0, "duration": 5.0},
    "options": {"after_motion": 0.5},
    "sweep": {"grid": {"surface.mu_s": {"from": 0.1, "to": 0.6, "steps": 100},
                       "object.width": {"from": 0.3, "to": 0.6, "steps": 100}},
              "outputs": ["first_mode", "max_abs_slide", "residual_slide", "max_theta_over_alpha"]}})");
  // (b) 10^4 simulations of what a sweep is for: blocks that rest, slide, rock and slide-rock
  // under a 20 s Kanai-Tajimi record at 100 Hz.
  const nlohmann::json record = nlohmann::json::parse(R"({
    "object": {"shape": "block", "width": 0.3, "height": 1.2, "mass": 50.0},
    "surface": {"mu_s": 0.3},
    "motion": {"type": "kanai_tajimi", "duration": 20.0, "dt": 0.01, "seed": 3, "pga": 0.3, "units": "g"},
    "options": {"after_motion": 2.0},
    "sweep": {"grid": {"surface.mu_s": {"from": 0.1, "to": 0.6, "steps": 100},
                       "object.width": {"from": 0.2, "to": 0.8, "steps": 100}},
              "outputs": ["first_mode", "max_abs_slide", "residual_slide", "max_theta_over_alpha"]}})");
  std::ofstream(out_dir / "bench_sweep_spec.json") << cheap.dump(2) << "\n";
  std::ofstream(out_dir / "bench_sweep_record_spec.json") << record.dump(2) << "\n";
  const nlohmann::ordered_json result = {{"cheap_table_motion", measure(cheap, out_dir, 7)},
                                         {"kanai_tajimi_record", measure(record, out_dir, 3)}};
  std::ofstream(out_dir / "bench_sweep.json") << result.dump(2) << "\n";
  std::printf("%s\n", result.dump(2).c_str());
  return 0;
}
