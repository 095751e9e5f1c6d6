// plinth sweep throughput: points per second at 1 and 2 threads for 10^4 cheap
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

#include "plinth/spec/sweep_run.hpp"
#include "plinth/spec/sweep_spec.hpp"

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
  double wall = 0.0, cpu = 0.0;
};

template <class F>
Timing timed(F&& f) {
  const double c0 = process_cpu_s();
  const auto t0 = Clock::now();
  f();
  return {seconds_since(t0), process_cpu_s() - c0};
}

double median(std::vector<double> x) {
  std::sort(x.begin(), x.end());
  const std::size_t n = x.size();
  return n % 2 ? x[n / 2] : 0.5 * (x[n / 2 - 1] + x[n / 2]);
}

// One sweep spec measured: bare simulate() calls on its parsed scenes against run_sweep (in
// memory and streaming the CSV) at 1 and 2 threads, and the end-to-end cost with the up-front
// validation and parsing of every point included. The machine may be shared and its speed
// drifts by 10-20 % over seconds, so each round times every variant back to back, a ratio is
// taken within a round, and the report gives the median over rounds.
nlohmann::ordered_json measure(const nlohmann::json& spec, const std::filesystem::path& out_dir, int rounds) {
  SweepSpec sweep;
  std::vector<double> parse_s;
  for (int i = 0; i < 3; ++i) parse_s.push_back(timed([&] { sweep = parse_sweep_spec(spec, "."); }).cpu);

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
  enum { kBare1, kOne, kOneCsv, kBare2, kTwo, kTwoCsv, kVariants };
  std::vector<std::vector<Timing>> t(kVariants);
  for (int i = 0; i < rounds; ++i) {
    t[kBare1].push_back(timed([&] { run_bare(1); }));
    t[kOne].push_back(timed([&] { run(1, false); }));
    t[kOneCsv].push_back(timed([&] { run(1, true); }));
    t[kBare2].push_back(timed([&] { run_bare(2); }));
    t[kTwo].push_back(timed([&] { run(2, false); }));
    t[kTwoCsv].push_back(timed([&] { run(2, true); }));
  }
  std::filesystem::remove(csv);

  auto med = [&](int v, double Timing::*field) {
    std::vector<double> x;
    for (const Timing& r : t[v]) x.push_back(r.*field);
    return median(x);
  };
  // Median over rounds of (sweep / bare - 1), wall and CPU.
  auto overhead = [&](int v, int bare_v) {
    std::vector<double> wall, cpu;
    for (int i = 0; i < rounds; ++i) {
      wall.push_back(t[v][i].wall / t[bare_v][i].wall - 1.0);
      cpu.push_back(t[v][i].cpu / t[bare_v][i].cpu - 1.0);
    }
    return nlohmann::ordered_json{{"wall", median(wall)}, {"cpu", median(cpu)}};
  };
  auto timing = [&](int v) { return nlohmann::ordered_json{{"wall_s", med(v, &Timing::wall)}, {"cpu_s", med(v, &Timing::cpu)}}; };
  const double n = static_cast<double>(sweep.rows);
  const double parse = median(parse_s);
  std::vector<double> end_to_end;
  for (int i = 0; i < rounds; ++i) end_to_end.push_back((parse + t[kOneCsv][i].cpu) / t[kBare1][i].cpu - 1.0);
  return {
      {"simulations", sweep.rows},
      {"rounds", rounds},
      {"bare_us_per_simulation", 1e6 * med(kBare1, &Timing::cpu) / n},
      {"validate_and_parse_s", parse},
      {"validate_and_parse_us_per_point", 1e6 * parse / static_cast<double>(sweep.points)},
      {"bare_1_thread", timing(kBare1)},
      {"sweep_1_thread", timing(kOne)},
      {"sweep_1_thread_streamed_csv", timing(kOneCsv)},
      {"bare_2_threads", timing(kBare2)},
      {"sweep_2_threads", timing(kTwo)},
      {"sweep_2_threads_streamed_csv", timing(kTwoCsv)},
      {"points_per_s_bare_1_thread", n / med(kBare1, &Timing::wall)},
      {"points_per_s_1_thread", n / med(kOneCsv, &Timing::wall)},
      {"points_per_s_2_threads", n / med(kTwoCsv, &Timing::wall)},
      // The target: the sweep machinery's cost over the bare simulations, < 5 %.
      {"overhead_1_thread", overhead(kOne, kBare1)},
      {"overhead_1_thread_streamed_csv", overhead(kOneCsv, kBare1)},
      {"overhead_2_threads", overhead(kTwo, kBare2)},
      {"overhead_2_threads_streamed_csv", overhead(kTwoCsv, kBare2)},
      // The whole command's machinery: validating and parsing every point up front (serial,
      // once per run) plus the streamed run, against the bare simulations (CPU).
      {"overhead_end_to_end_1_thread", median(end_to_end)},
      {"parse_over_bare_1_thread", parse / med(kBare1, &Timing::cpu)},
      {"speedup_2_threads", med(kOneCsv, &Timing::wall) / med(kTwoCsv, &Timing::wall)}};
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
  const nlohmann::ordered_json result = {{"cheap_table_motion", measure(cheap, out_dir, 9)},
                                         {"kanai_tajimi_record", measure(record, out_dir, 7)}};
  std::ofstream(out_dir / "bench_sweep.json") << result.dump(2) << "\n";
  std::printf("%s\n", result.dump(2).c_str());
  return 0;
}
