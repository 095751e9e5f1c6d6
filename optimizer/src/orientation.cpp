// Orientations and footprint axes of a motion pair (plinth/optimizer/orientation.hpp).
#include "plinth/optimizer/orientation.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "plinth/objects/motion_pair.hpp"
#include "plinth/objects/number_text.hpp"

namespace plinth {

std::vector<double> orientation_angles(const OrientationSweep& sweep) {
  if (sweep.fixed_deg) {
    if (!orientation_ranges::kOrientation.contains(*sweep.fixed_deg)) {
      throw std::invalid_argument("orientation: must be in " + orientation_ranges::kOrientation.text() + " degrees");
    }
    return {*sweep.fixed_deg};
  }
  if (!orientation_ranges::kStep.contains(sweep.step_deg)) {
    throw std::invalid_argument("orientations.step: must be in " + orientation_ranges::kStep.text() + " degrees");
  }
  std::vector<double> psi;
  for (int k = 0; k * sweep.step_deg < 180.0 - 1e-9; ++k) psi.push_back(k * sweep.step_deg);
  return psi;
}

std::string case_name(const std::string& motion, double psi_deg, FootprintAxis axis) {
  return motion + "@" + number_text(psi_deg, Significant{6}) + "deg_" + to_string(axis);
}

GroundMotion axis_motion(const GroundMotion& motion, double psi_deg, FootprintAxis axis) {
  const double dir_deg = psi_deg + (axis == FootprintAxis::Depth ? 90.0 : 0.0);
  GroundMotion planar = project(motion, dir_deg * std::numbers::pi / 180.0);
  planar.name = case_name(motion.name, psi_deg, axis);
  return planar;
}

bool more_severe(const SimulationResult& a, const SimulationResult& b) {
  auto failed = [](const SimulationResult& r) {
    return r.termination == Termination::NumericalFailure || r.termination == Termination::EventCapReached;
  };
  if (failed(a) != failed(b)) return failed(a);
  if (a.overturned != b.overturned) return a.overturned;
  if (a.max_theta_over_alpha != b.max_theta_over_alpha) return a.max_theta_over_alpha > b.max_theta_over_alpha;
  if (a.max_abs_slide != b.max_abs_slide) return a.max_abs_slide > b.max_abs_slide;
  return a.peak_abs_acceleration_mps2 > b.peak_abs_acceleration_mps2;
}

OrientedResult simulate_oriented(const RigidBody& width, const RigidBody& depth, const Surface& surface,
                                 const GroundMotion& motion, const SimulationOptions& options,
                                 const OrientationSweep& placement) {
  const std::vector<double> angles = orientation_angles(placement);
  SimulationOptions quiet = options;
  quiet.histories.clear();
  quiet.record_events = false;
  OrientedResult out;
  out.orientations = static_cast<int>(angles.size());
  bool first = true;
  for (double psi : angles) {
    SimulationResult w = simulate(width, surface, axis_motion(motion, psi, FootprintAxis::Width), quiet);
    SimulationResult d = simulate(depth, surface, axis_motion(motion, psi, FootprintAxis::Depth), quiet);
    const bool depth_worse = more_severe(d, w);
    const SimulationResult& worst = depth_worse ? d : w;
    if (first || more_severe(worst, out.governing())) {
      out.orientation_deg = psi;
      out.axis = depth_worse ? FootprintAxis::Depth : FootprintAxis::Width;
      out.width = std::move(w);
      out.depth = std::move(d);
      first = false;
    }
  }
  if (!options.histories.empty() || options.record_events) {
    const bool on_width = out.axis == FootprintAxis::Width;
    SimulationResult again = simulate(on_width ? width : depth, surface,
                                      axis_motion(motion, out.orientation_deg, out.axis), options);
    (on_width ? out.width : out.depth) = std::move(again);
  }
  return out;
}

}  // namespace plinth
