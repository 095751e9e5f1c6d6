#include "plinth/optimizer/memory.hpp"

#include <algorithm>

namespace plinth {
namespace {

// Per-row cost of a fragility run, measured (/usr/bin/time -v, max RSS) on 8 three-sample
// records with 2 limit states: 352 MB at 1.6e5 rows, 3.92 GB at 1.6e6 rows, i.e. 2.5 kB per row
// (its CSV text and slot, the table text, the parsed run, the rows' JSON). Records of real
// length add their samples (motion_bytes) on top.
constexpr double kBytesPerFragilityRow = 2400.0;
constexpr double kBytesPerLimitState = 60.0;  // a flag, its CSV cell and its share of the JSON
// A curve point of a recommendation: friction, theta/alpha, slide and the mode per motion.
constexpr double kBytesPerCurvePoint = 64.0;
// The sensitivity runs: 2 steps x 5 inputs.
constexpr double kSensitivityScenes = 10.0;

}  // namespace

double motion_bytes(const GroundMotion& m) {
  return 8.0 * static_cast<double>(m.time_s.size() + m.accel_h_mps2.size() + m.accel_v_mps2.size()) +
         static_cast<double>(m.name.size());
}

MemoryEstimate fragility_memory(const std::vector<GroundMotion>& records, std::size_t levels,
                                std::size_t limit_states, unsigned threads) {
  double all = 0.0, largest = 0.0;
  for (const GroundMotion& m : records) {
    all += motion_bytes(m);
    largest = std::max(largest, motion_bytes(m));
  }
  const double rows = static_cast<double>(records.size()) * static_cast<double>(levels);
  const double motions = all + static_cast<double>(std::max(1u, threads)) * largest;
  const double table = rows * (kBytesPerFragilityRow + kBytesPerLimitState * static_cast<double>(limit_states));
  MemoryEstimate e;
  e.bytes = motions + table;
  if (table >= motions) {
    e.field = "fragility.levels";
    e.change = "use fewer levels (or fewer records)";
  } else {
    e.field = "motions";
    e.change = "use fewer or shorter records, or a larger dt";
  }
  return e;
}

MemoryEstimate recommend_memory(const RecommendProblem& problem, const RecommendOptions& options, unsigned threads) {
  double all = 0.0;
  for (const GroundMotion& m : problem.motions) all += motion_bytes(m);
  const double scenes = options.sensitivity ? std::min(kSensitivityScenes, static_cast<double>(std::max(1u, threads))) : 0.0;
  const double motions = all * (2.0 + scenes);
  const double curves =
      static_cast<double>(options.curve_points) * static_cast<double>(problem.motions.size()) * kBytesPerCurvePoint;
  MemoryEstimate e;
  e.bytes = motions + curves;
  if (curves > motions) {
    e.field = "options.curve_points";
    e.change = "use fewer curve points";
  } else {
    e.field = "motions";
    e.change = options.sensitivity ? "use fewer or shorter records, a larger dt, or \"sensitivity\": false"
                                   : "use fewer or shorter records, or a larger dt";
  }
  return e;
}

}  // namespace plinth
