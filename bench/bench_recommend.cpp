// A recommendation over 50 records: 50 enveloped Kanai-Tajimi motions (firm soil, 20 s at
// 200 Hz, seeds 1-50, scaled to 0.35 g) under a slender statue (b/h = 0.3) with 10 cm of
// clearance. Prints the window, the number of simulations and the wall time, with and without
// the sensitivity table, on 1 thread and on all cores, then once more (all cores, no table) with
// the base plate as a design variable; writes recommend.csv to the results folder.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <thread>
#include <utility>

#include "bench_common.hpp"
#include "plinth/objects/generators.hpp"
#include "plinth/optimizer/recommend.hpp"

int main(int argc, char** argv) {
  using namespace plinth;
  const auto dir = bench::results_dir(argc, argv);
  RecommendProblem p;
  p.body = make_body({0.30, 1.00, 150.0});
  p.clearance_left_m = p.clearance_right_m = 0.10;
  for (std::uint64_t seed = 1; seed <= 50; ++seed) {
    KanaiTajimiSpec kt;
    kt.seed = seed;
    kt.duration_s = 20.0;
    kt.dt_s = 0.005;
    kt.target_pga_mps2 = 0.35 * kStandardGravity;
    GroundMotion m = make_kanai_tajimi(kt);
    m.name = "kt_" + std::to_string(seed);
    p.motions.push_back(std::move(m));
  }
  std::ofstream csv(dir / "recommend.csv");
  csv << "threads,sensitivity,base_plate,feasible,mu_lo,mu_hi,plate_half_width,simulations,wall_s\n";
  const int hw = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  auto timed = [&](int threads, bool sensitivity) {
    RecommendOptions o;
    o.threads = threads;
    o.sensitivity = sensitivity;
    const auto t0 = std::chrono::steady_clock::now();
    Recommendation r = recommend(p, o);
    return std::pair{std::move(r), std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count()};
  };
  for (int threads : {1, hw}) {
    for (bool sensitivity : {false, true}) {
      const auto [r, wall] = timed(threads, sensitivity);
      std::printf("threads %d, sensitivity %-3s: %s; window [%.4f, %.4f], %ld simulations, %.3f s (%.1f us/simulation)\n",
                  threads, sensitivity ? "yes" : "no", r.feasible ? "feasible" : "infeasible", r.mu_lo, r.mu_hi,
                  r.simulations, wall, 1e6 * wall * threads / static_cast<double>(r.simulations));
      csv << threads << "," << sensitivity << ",0," << r.feasible << "," << r.mu_lo << "," << r.mu_hi << ",,"
          << r.simulations << "," << wall << "\n";
    }
  }
  // The plate chosen with mu_s: half-width 0.15-0.45 m, the widest worth a margin of 0.5.
  p.base_plate = BasePlate{0.15, 0.45, 0.5};
  const auto [r, wall] = timed(hw, false);
  const double plate = r.base_plate ? r.base_plate->half_width_m : NAN;
  std::printf("threads %d, base plate: %s; plate half-width %.4f m (%d windows), window [%.4f, %.4f], %ld simulations, "
              "%.3f s\n",
              hw, r.feasible ? "feasible" : "infeasible", plate, r.base_plate ? r.base_plate->windows_evaluated : 0,
              r.mu_lo, r.mu_hi, r.simulations, wall);
  csv << hw << ",0,1," << r.feasible << "," << r.mu_lo << "," << r.mu_hi << "," << plate << "," << r.simulations << ","
      << wall << "\n";
  return 0;
}
