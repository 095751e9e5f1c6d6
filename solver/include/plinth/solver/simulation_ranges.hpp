#pragma once
// The accepted ranges of SimulationOptions' numeric fields (plinth/solver/simulate.hpp), stated
// once: validate(SimulationOptions) checks them and the simulate spec's key tables (plinth/spec,
// docs/spec.md "Ranges") are written from them, so that a value the spec accepts is one the
// library accepts and the reverse. An open infinite end ("[0, inf)") refuses infinity too.
// initial.theta has no range of its own: |theta| < overturn_angle.

#include <limits>
#include <numbers>

#include "plinth/objects/range.hpp"

namespace plinth::simulation_ranges {

inline constexpr double kInf = std::numeric_limits<double>::infinity();
inline constexpr Range kRtol{0, 1, true, true};
inline constexpr Range kAtol{0, kInf, true, true};
inline constexpr Range kEventTol{0, kInf, true, true};  // s
inline constexpr Range kMaxEvents{1, std::numeric_limits<int>::max()};
// From a small moon's g to well beyond Jupiter's (24.8): a value outside is g typed in g.
inline constexpr Range kGravity{0.1, 100};                                    // m/s^2
inline constexpr Range kOverturnAngle{0, std::numbers::pi / 2, true, false};  // rad
inline constexpr Range kAfterMotion{0, kInf, false, true};                    // s
inline constexpr Range kZenoTail{0, kInf, false, true};                       // s
inline constexpr Range kHistoryDt{0, kInf, false, true};                      // s
// Physical bounds on the start state: theta_dot 1e300 reported theta/alpha = 4e286.
inline constexpr Range kInitialThetaDot{-1e3, 1e3};  // rad/s
inline constexpr Range kInitialX{-1e3, 1e3};         // m
inline constexpr Range kInitialXDot{-1e2, 1e2};      // m/s

}  // namespace plinth::simulation_ranges
