// plinth sweep throughput (issue 7): points per second at 1 and 2 threads for 10^4 cheap
// simulations (a block resting or sliding under a 5 s table motion, a 100 x 100 grid over
// mu_s x width), and the sweep machinery's overhead against bare simulate() calls on the same
// parsed scenes (target: under 5 %). 2 MPI ranks: scripts/test-mpi.sh builds the MPI binary;
// run `mpirun -np 2 build-mpi/cli/plinth sweep <spec>` on the spec this writes.
//
//   bench_sweep [results_dir]   (writes bench_sweep.json and bench_sweep_spec.json there)
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "sweep_run.hpp"
#include "sweep_spec.hpp"

using namespace plinth;
using namespace plinth::cli;
using Clock = std::chrono::steady_clock;

namespace {

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

template <class F>
double best_of(int repeats, F&& f) {
  double best = 1e300;
  for (int i = 0; i < repeats; ++i) {
    const auto t0 = Clock::now();
    f();
    best = std::min(best, seconds_since(t0));
  }
  return best;
}

}  // namespace

int main(int argc, char** argv) {
  const std::filesystem::path out_dir = argc > 1 ? argv[1] : ".";
  std::filesystem::create_directories(out_dir);
  const nlohmann::json spec = nlohmann::json::parse(R"({
    "object": {"shape": "block", "width": 0.2, "height": 0.6, "mass": 10.0},
    "surface": {"mu_s": 0.3},
    "motion": {"type": "harmonic", "acceleration_amplitude": 0.25, "units": "g", "frequency": 3.0, "duration": 5.0},
    "options": {"after_motion": 0.5},
    "sweep": {"grid": {"surface.mu_s": {"from": 0.1, "to": 0.6, "steps": 100},
                       "object.width": {"from": 0.3, "to": 0.6, "steps": 100}},
              "outputs": ["first_mode", "max_abs_slide", "residual_slide", "max_theta_over_alpha"]}})");
  std::ofstream(out_dir / "bench_sweep_spec.json") << spec.dump(2) << "\n";

  auto t0 = Clock::now();
  const SweepSpec sweep = parse_sweep_spec(spec, ".");
  const double parse_s = seconds_since(t0);

  // Bare: the same parsed scenes, one thread, results kept (as the sweep keeps rows).
  std::vector<SimulationResult> bare(sweep.points);
  const double bare_s = best_of(3, [&] {
    for (std::size_t p = 0; p < sweep.points; ++p) {
      const SimulateSpec& s = sweep.point_specs[p];
      bare[p] = simulate(s.body, s.surface, sweep.motions[0], s.options);
    }
  });
  SweepRunOptions o;
  o.progress = false;
  o.threads = 1;
  const double one_s = best_of(3, [&] { run_sweep(sweep, o); });
  o.threads = 2;
  const double two_s = best_of(3, [&] { run_sweep(sweep, o); });
  o.threads = 1;
  o.csv = out_dir / "bench_sweep_rows.csv";
  const double csv_s = best_of(3, [&] { run_sweep(sweep, o); });
  std::filesystem::remove(*o.csv);

  const double n = static_cast<double>(sweep.rows);
  const nlohmann::ordered_json result = {
      {"simulations", sweep.rows},
      {"validate_and_parse_s", parse_s},
      {"bare_simulate_s", bare_s},
      {"sweep_1_thread_s", one_s},
      {"sweep_2_threads_s", two_s},
      {"sweep_1_thread_streamed_csv_s", csv_s},
      {"points_per_s_bare", n / bare_s},
      {"points_per_s_1_thread", n / one_s},
      {"points_per_s_2_threads", n / two_s},
      {"overhead_1_thread", one_s / bare_s - 1.0},
      {"overhead_1_thread_streamed_csv", csv_s / bare_s - 1.0},
      {"speedup_2_threads", one_s / two_s}};
  std::ofstream(out_dir / "bench_sweep.json") << result.dump(2) << "\n";
  std::printf("%s\n", result.dump(2).c_str());
  return 0;
}
