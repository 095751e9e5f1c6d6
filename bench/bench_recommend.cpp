// A recommendation over 50 records: 50 enveloped Kanai-Tajimi motions (firm soil, 20 s at
// 200 Hz, seeds 1-50, scaled to 0.35 g) under a slender statue (b/h = 0.3) with 10 cm of
// clearance. Prints the window, the number of simulations and the wall time, with and without
// the sensitivity table, on 1 thread and on all cores, then once more (all cores, no table) with
// the base plate as a design variable; writes recommend.csv to the results folder.
// Then two horizontal components: 7 real AT2 pairs (first component scaled to
// 0.3 g, then each pair scaled to RotD100 PGA 0.2 g, which is feasible) under a 0.6 x 1.0 m block, swept over 36 orientations (square footprint, then with a
// 0.8 m depth), against the same 7 first components along one axis: simulations and wall
// time, with the default orientation screen and with every orientation simulated.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <thread>
#include <utility>

#include "bench_common.hpp"
#include "plinth/objects/generators.hpp"
#include "plinth/objects/motion_pair.hpp"
#include "plinth/objects/motion_readers.hpp"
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
                  threads, sensitivity ? "yes" : "no", r.feasible() ? "feasible" : "infeasible", r.mu_lo, r.mu_hi,
                  r.simulations, wall, 1e6 * wall * threads / static_cast<double>(r.simulations));
      csv << threads << "," << sensitivity << ",0," << r.feasible() << "," << r.mu_lo << "," << r.mu_hi << ",,"
          << r.simulations << "," << wall << "\n";
    }
  }
  // The plate chosen with mu_s: half-width 0.15-0.45 m, the widest worth a margin of 0.5.
  p.base_plate = BasePlate{0.15, 0.45, 0.5};
  const auto [r, wall] = timed(hw, false);
  const double plate = r.base_plate ? r.base_plate->half_width_m : NAN;
  std::printf("threads %d, base plate: %s; plate half-width %.4f m (%d windows), window [%.4f, %.4f], %ld simulations, "
              "%.3f s\n",
              hw, r.feasible() ? "feasible" : "infeasible", plate, r.base_plate ? r.base_plate->windows_evaluated : 0,
              r.mu_lo, r.mu_hi, r.simulations, wall);
  csv << hw << ",0,1," << r.feasible() << "," << r.mu_lo << "," << r.mu_hi << "," << plate << "," << r.simulations << ","
      << wall << "\n";

  // Two components: 7 pairs, 36 orientations, against one axis (the first components alone).
  const auto records = bench::records_dir();
  if (!records) {
    std::printf("pairs: skipped, no records folder (set PLINTH_RECORDS_DIR)\n");
    return 0;
  }
  const std::pair<const char*, const char*> files[] = {
      {"RSN763_LOMAP_GIL067", "RSN763_LOMAP_GIL337"}, {"RSN753_LOMAP_CLS000", "RSN753_LOMAP_CLS090"},
      {"RSN786_LOMAP_PAE055", "RSN786_LOMAP_PAE325"}, {"RSN808_LOMAP_TRI000", "RSN808_LOMAP_TRI090"},
      {"RSN813_LOMAP_YBI000", "RSN813_LOMAP_YBI090"}, {"RSN164_IMPVALL.H_H-CPE147", "RSN164_IMPVALL.H_H-CPE237"},
      {"RSN1616_DUZCE_362-E", "RSN1616_DUZCE_362-N"}};
  // Two scalings: the first components at 0.3 g (the RotD100 demand then exceeds the safeguard
  // limit: infeasible, the edge checks never run), and each pair at RotD100 PGA 0.2 g, which is
  // feasible, so that the screen's edge checks are part of the cost.
  for (const bool by_rotd100 : {false, true}) {
    RecommendProblem one_axis;
    one_axis.body = make_body({0.60, 1.00, 150.0});
    one_axis.clearance_left_m = one_axis.clearance_right_m = 0.10;
    RecommendProblem pairs = one_axis;
    for (const auto& [a, b] : files) {
      const GroundMotion x = read_peer_at2(*records / "at2" / (std::string(a) + ".AT2"));
      const GroundMotion y = read_peer_at2(*records / "at2" / (std::string(b) + ".AT2"));
      const GroundMotion xy = make_motion_pair(x, y);
      double pga = 0.0;
      for (double v : x.accel_h_mps2) pga = std::max(pga, std::abs(v));
      const double k = by_rotd100 ? 0.2 * kStandardGravity / rotd100_pga(xy) : 0.3 * kStandardGravity / pga;
      one_axis.motions.push_back(scaled(x, k));
      pairs.motions.push_back(scaled(xy, k));
      pairs.motions.back().name = a;
    }
    const char* scaling = by_rotd100 ? "RotD100 at 0.2 g" : "first components at 0.3 g";
    // The best of 3 wall times: the one-axis baseline takes ~10 ms, where a shared machine's
    // noise would otherwise decide the ratio.
    auto run = [&](const RecommendProblem& prob) {
      RecommendOptions o;
      o.threads = hw;
      Recommendation res;
      double best = INFINITY;
      for (int rep = 0; rep < 3; ++rep) {
        const auto t0 = std::chrono::steady_clock::now();
        res = recommend(prob, o);
        best = std::min(best, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
      }
      return std::pair{std::move(res), best};
    };
    const auto [base, base_wall] = run(one_axis);
    std::printf("%s, one axis, 7 records: %s window [%.4f, %.4f], %ld simulations, %.3f s\n", scaling,
                base.feasible() ? "feasible" : "infeasible", base.mu_lo, base.mu_hi, base.simulations, base_wall);
    csv << "\ncase,scaling,feasible,mu_lo,mu_hi,simulations,wall_s,simulations_ratio,wall_ratio\n";
    csv << "one_axis," << (by_rotd100 ? "rotd100_0.2g" : "first_0.3g") << "," << base.feasible() << "," << base.mu_lo
        << "," << base.mu_hi << "," << base.simulations << "," << base_wall << ",1,1\n";
    for (bool depth : {false, true}) {
      for (int per_axis : {2, 0}) {
        RecommendProblem prob = pairs;
        if (depth) prob.depth_body = make_body({0.80, 1.00, 150.0});
        prob.orientations.simulated_per_axis = per_axis;
        const auto [rp, wall_p] = run(prob);
        const double ratio = double(rp.simulations) / double(base.simulations);
        std::printf("%s, pairs, 36 orientations, %s, %s: %s window [%.4f, %.4f], %ld simulations (%.2fx), %.3f s "
                    "(%.2fx); %d cases, %d at rest, %d by rank, %d simulated, %d probed, %d added by probe\n",
                    scaling, depth ? "depth 0.8 m" : "square", per_axis ? "screened" : "all orientations",
                    rp.feasible() ? "feasible" : "infeasible", rp.mu_lo, rp.mu_hi, rp.simulations, ratio, wall_p,
                    wall_p / base_wall, rp.orientations->cases, rp.orientations->screened_at_rest,
                    rp.orientations->screened_by_rank, rp.orientations->simulated, rp.orientations->probed,
                    rp.orientations->added_by_probe);
        csv << (depth ? "pairs_depth" : "pairs_square") << (per_axis ? "_screened" : "_all") << ","
            << (by_rotd100 ? "rotd100_0.2g" : "first_0.3g") << "," << rp.feasible() << "," << rp.mu_lo << "," << rp.mu_hi
            << "," << rp.simulations << "," << wall_p << "," << ratio << "," << wall_p / base_wall << "\n";
      }
    }
  }
  return 0;
}
