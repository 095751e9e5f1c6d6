#pragma once
// The object's two footprint axes under a motion pair (docs/physics.md "Two horizontal
// components"): the orientations psi a placement runs, the planar motion each axis feels, and one
// simulation per (orientation, axis) with the worst reported. recommend() (recommend_orient.cpp),
// `plinth simulate`, `sweep` and `fragility` all build their planar cases here, so that a 3D model
// can later replace the case list in one place.

#include <optional>
#include <string>
#include <vector>

#include "plinth/objects/body.hpp"
#include "plinth/objects/ground_motion.hpp"
#include "plinth/objects/range.hpp"
#include "plinth/solver/simulate.hpp"

namespace plinth {

// How the motion pairs (GroundMotion::accel_h2_mps2) are turned relative to the object. psi is
// the angle from a pair's first component to the object's width axis; the depth axis is at
// psi + 90 degrees.
struct OrientationSweep {
  std::optional<double> fixed_deg;  // the placement when known; nullopt: psi swept over [0, 180)
  double step_deg = 5.0;            // the sweep's step (36 orientations)
  // recommend() only: orientations simulated per motion and axis (0 = every one that can leave
  // rest): the direction of the largest directional energy (sliding grows with it) first, then by
  // descending demand ratio D (uplift and the safeguard criterion grow with it); the largest-D one.
  int simulated_per_axis = 2;
  bool operator==(const OrientationSweep&) const = default;
};

// The accepted placement angles (degrees), stated once for orientation_angles() and the spec's
// "orientation" and "orientations" keys (plinth/spec, docs/spec.md).
namespace orientation_ranges {
inline constexpr Range kOrientation{-360, 360};
inline constexpr Range kStep{0.5, 90};  // at most 360 orientations
}  // namespace orientation_ranges

// The orientations psi (degrees) of a placement: {fixed_deg}, or k step for k step < 180.
// Throws std::invalid_argument for a fixed angle or a step outside orientation_ranges.
std::vector<double> orientation_angles(const OrientationSweep& sweep);

enum class FootprintAxis { Width, Depth };
inline constexpr std::array<EnumName<FootprintAxis>, 2> kFootprintAxisNames{
    {{FootprintAxis::Width, "width"}, {FootprintAxis::Depth, "depth"}}};
constexpr const auto& enum_names(FootprintAxis) { return kFootprintAxisNames; }
inline const char* to_string(FootprintAxis axis) { return name_in(kFootprintAxisNames, axis); }
// The name of one orientation case of a motion: "<motion>@<psi>deg_<axis>" (psi at 6 significant digits).
std::string case_name(const std::string& motion, double psi_deg, FootprintAxis axis);

// What the footprint axis `axis` of an object placed at psi feels: the pair projected on the
// direction psi (width) or psi + 90 degrees (depth), named "<motion>@<psi>deg_<axis>".
GroundMotion axis_motion(const GroundMotion& motion, double psi_deg, FootprintAxis axis);

// The worse of two planar outcomes for the object: a failed run (numerical failure, event cap)
// first, so that it is not hidden, then overturned, then the larger max |theta|/alpha, then the
// larger slide (max_abs_slide), then the larger peak acceleration. Ties: neither is worse.
bool more_severe(const SimulationResult& a, const SimulationResult& b);

// One motion under an object with a width profile and a depth profile (the same for a square or
// round footprint), at each orientation of `placement` and along both axes.
struct OrientedResult {
  double orientation_deg = 0.0;           // the governing orientation psi
  FootprintAxis axis = FootprintAxis::Width;  // the governing axis at it
  SimulationResult width, depth;          // both axes at the governing orientation
  int orientations = 0;                   // how many psi were run (each on both axes)
  const SimulationResult& governing() const { return axis == FootprintAxis::Width ? width : depth; }
};

// Simulates every (psi, axis) case with `options` and keeps the worst (more_severe; the first of
// equals in psi order, width before depth). Histories and events are taken off for the sweep
// and, when options asks for them, the governing case is run again with them, so that its result
// carries them. Throws std::invalid_argument as simulate() and orientation_angles() do.
OrientedResult simulate_oriented(const RigidBody& width, const RigidBody& depth, const Surface& surface,
                                 const GroundMotion& motion, const SimulationOptions& options,
                                 const OrientationSweep& placement);

}  // namespace plinth
