// Throughput: simulations per second for rest-only, sliding, rocking (rtol 1e-8) and
// overturning scenes on a 40 s, 200 Hz record, each next to the floor: one plain pass over the
// same samples (max |a|). Google Benchmark times both; the ratio is printed from the same run.
// Usage: bench_throughput [results_dir] [--benchmark_* flags]   (writes throughput.csv)
#include <benchmark/benchmark.h>

#include <cstdio>
#include <map>

#include "bench_common.hpp"
#include "plinth/objects/generators.hpp"
#include "plinth/solver/simulate.hpp"

namespace plinth::bench {
namespace {

struct Scene {
  std::string name;
  RigidBody body;
  Surface surface;
  SimulationOptions options;
  double target_us = 0.0;     // absolute target (0 = none)
  double target_ratio = 0.0;  // target as a multiple of the floor (0 = none)
  bool record_set = false;    // under each of the 10 records of the set, timed per simulation
};

// Kanai-Tajimi firm soil, enveloped (rise 2 s, plateau to 10 s, decay 0.3/s), 40 s at 200 Hz.
GroundMotion record(double pga_g, unsigned seed = 7) {
  KanaiTajimiSpec spec;
  spec.duration_s = 40.0;
  spec.dt_s = 0.005;
  spec.seed = seed;
  spec.plateau_end_s = 20.0;
  spec.decay_per_s = 0.2;
  spec.target_pga_mps2 = pga_g * kStandardGravity;
  return make_kanai_tajimi(spec);
}

// The floor: one pass over the samples that any simulator must read.
double max_abs_accel(const GroundMotion& m) {
  double peak = 0.0;
  for (const double a : m.accel_h_mps2) peak = std::max(peak, std::abs(a));
  return peak;
}

class Capture : public benchmark::ConsoleReporter {
 public:
  std::map<std::string, double> best_us;  // fastest repetition per benchmark, microseconds
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& r : runs) {
      if (r.run_type != Run::RT_Iteration || r.error_occurred) continue;
      const std::string name = r.run_name.function_name;
      // CPU time of the benchmark thread: the machine is shared, and wall time counts the other
      // load too (single-threaded code: CPU time is what an idle core would take).
      const double us = r.GetAdjustedCPUTime();
      best_us[name] = best_us.count(name) ? std::min(best_us[name], us) : us;
    }
    ConsoleReporter::ReportRuns(runs);
  }
};

}  // namespace
}  // namespace plinth::bench

int main(int argc, char** argv) {
  using namespace plinth;
  using namespace plinth::bench;
  // argv[1] is the results folder unless it is a benchmark flag.
  const bool has_dir = argc > 1 && std::string(argv[1]).rfind("--", 0) != 0;
  const fs::path dir = results_dir(has_dir ? 2 : 1, argv);
  std::vector<char*> args = {argv[0]};
  for (int i = has_dir ? 2 : 1; i < argc; ++i) args.push_back(argv[i]);

  const GroundMotion motion = record(0.3);  // PGA 0.3 g
  const GroundMotion strong = scaled(motion, 2.0);
  SimulationOptions base;  // the defaults: rtol 1e-8, nonlinear, summary only
  const RigidBody squat = make_body({1.0, 1.0, 100.0});   // tan alpha = 1: never rocks here
  const RigidBody slender = make_body({0.3, 1.5, 100.0});  // tan alpha = 0.2
  std::vector<Scene> scenes = {
      {"rest", squat, Surface{0.6, std::nullopt, std::nullopt}, base, 0.0, 3.0},
      {"slide", squat, Surface{0.15, std::nullopt, std::nullopt}, base, 100.0, 0.0},
      // Its Zeno-heavy episodes are chaotic: round-off-level changes of the step sequence move
      // max theta/alpha between 0.11 and 0.59 and the cost with it (docs/physics.md section 8).
      {"rock", slender, Surface{0.8, std::nullopt, std::nullopt}, base, 1000.0, 0.0},
      // The same record, a block whose response is the same at every rtol from 1e-7 to 1e-11
      // (max theta/alpha 0.434, 20 s of rocking, ~1660 impacts).
      {"rock_robust", make_body({0.4, 2.0, 100.0}), Surface{0.8, std::nullopt, std::nullopt}, base, 1000.0, 0.0},
      // The rock block under 10 records (seeds 1-10, seed 7 being the one above): rocking cost
      // depends on the record's branch, and an average over a set does not flip with it.
      {"rock_set", slender, Surface{0.8, std::nullopt, std::nullopt}, base, 1000.0, 0.0, true},
      {"overturn", make_body({0.2, 1.6, 100.0}), Surface{0.8, std::nullopt, std::nullopt}, base, 0.0, 0.0},
  };
  std::printf("record: Kanai-Tajimi, %zu samples at %.0f Hz (%.0f s), PGA 0.3 g (0.6 g for overturn)\n",
              motion.size(), 1 / (motion.time_s[1] - motion.time_s[0]), motion.end_time());
  std::vector<GroundMotion> set;
  for (unsigned seed = 1; seed <= 10; ++seed) set.push_back(record(0.3, seed));
  for (const Scene& s : scenes) {
    if (s.record_set) {
      double rock_s = 0.0;
      int impacts = 0, overturned = 0;
      for (const GroundMotion& m : set) {
        const SimulationResult r = simulate(s.body, s.surface, m, s.options);
        rock_s += r.time_in_mode.rock + r.time_in_mode.slide_rock;
        impacts += r.impacts;
        overturned += r.overturned ? 1 : 0;
      }
      std::printf("  %-11s %zu records: mean rocking %.1f s and %d impacts a record, %d overturned\n", s.name.c_str(),
                  set.size(), rock_s / set.size(), impacts / static_cast<int>(set.size()), overturned);
      continue;
    }
    const GroundMotion& m = s.name == "overturn" ? strong : motion;
    const SimulationResult r = simulate(s.body, s.surface, m, s.options);
    std::printf("  %-11s time in rest %.2f s, slide %.2f s, rock %.2f s, slide-rock %.2f s; impacts %d, "
                "max theta/alpha %.3f, max slide %.3g m, %s at %.2f s; %d steps (%d rejected), %d RHS evaluations\n",
                s.name.c_str(), r.time_in_mode.rest, r.time_in_mode.slide, r.time_in_mode.rock,
                r.time_in_mode.slide_rock, r.impacts, r.max_theta_over_alpha, r.max_abs_slide,
                to_string(r.termination), r.end_time_s, r.tolerances.steps, r.tolerances.rejected_steps,
                r.tolerances.rhs_evaluations);
  }
  for (const Scene& s : scenes) {
    const GroundMotion* m = s.name == "overturn" ? &strong : &motion;
    benchmark::RegisterBenchmark(("floor/" + s.name).c_str(), [m](benchmark::State& st) {
      for (auto _ : st) benchmark::DoNotOptimize(max_abs_accel(*m));
    })->Unit(benchmark::kMicrosecond)->Repetitions(3)->MinTime(0.2);
    // A record set is timed as one run over all its records; the table divides by their number.
    const std::vector<GroundMotion> motions = s.record_set ? set : std::vector<GroundMotion>{*m};
    benchmark::RegisterBenchmark(("simulate/" + s.name).c_str(), [s, motions](benchmark::State& st) {
      for (auto _ : st) {
        for (const GroundMotion& mm : motions) benchmark::DoNotOptimize(simulate(s.body, s.surface, mm, s.options).max_abs_theta);
      }
    })->Unit(benchmark::kMicrosecond)->Repetitions(3)->MinTime(0.3);
  }
  int n = static_cast<int>(args.size());
  benchmark::Initialize(&n, args.data());
  Capture capture;
  benchmark::RunSpecifiedBenchmarks(&capture);
  benchmark::Shutdown();

  Csv csv(dir / "throughput.csv", "scene,simulate_us,floor_us,ratio_to_floor,simulations_per_s,target,met");
  std::printf("\n%-11s %12s %10s %9s %12s  %s\n", "scene", "simulate", "floor", "ratio", "sims/s", "target");
  for (const Scene& s : scenes) {
    const auto sim = capture.best_us.find("simulate/" + s.name), floor = capture.best_us.find("floor/" + s.name);
    if (sim == capture.best_us.end() || floor == capture.best_us.end()) continue;  // filtered out
    const double sim_us = sim->second / (s.record_set ? static_cast<double>(set.size()) : 1.0);
    const double ratio = sim_us / floor->second;
    std::string target = "-";
    bool met = true;
    if (s.target_ratio > 0) {
      target = "< " + std::to_string(static_cast<int>(s.target_ratio)) + "x floor";
      met = ratio < s.target_ratio;
    } else if (s.target_us > 0) {
      target = "< " + std::to_string(static_cast<int>(s.target_us)) + " us";
      met = sim_us < s.target_us;
    }
    std::printf("%-11s %9.2f us %7.2f us %8.1fx %12.0f  %s%s\n", s.name.c_str(), sim_us, floor->second, ratio,
                1e6 / sim_us, target.c_str(), target == "-" ? "" : (met ? " (met)" : " (MISSED)"));
    csv.row(s.name, sim_us, floor->second, ratio, 1e6 / sim_us, target, target == "-" ? "" : (met ? "yes" : "no"));
  }
  std::printf("wrote %s\n", csv.path().c_str());
}
