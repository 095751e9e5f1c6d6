#pragma once
// Ground (base) motion: accelerations at sample times, interpolated piecewise linearly
// between samples and zero outside [time_s.front(), time_s.back()] (docs/motions.md).

#include <string>
#include <vector>

namespace plinth {

struct GroundMotion {
  std::string name;
  std::vector<double> time_s;          // strictly increasing, at least 2 samples
  std::vector<double> accel_h_mps2;    // horizontal base acceleration, m/s^2, same length
  std::vector<double> accel_v_mps2;    // vertical base acceleration (up positive), empty = none
  // Second horizontal component, orthogonal to the first (a motion pair, motion_pair.hpp), same
  // length; empty = one component. The planar solver reads accel_h_mps2 only: a pair is turned
  // onto an axis of the object with project() first.
  std::vector<double> accel_h2_mps2{};  // {}: aggregate initialisers that stop before it stay warning-free

  bool has_vertical() const { return !accel_v_mps2.empty(); }
  bool is_pair() const { return !accel_h2_mps2.empty(); }
  double start_time() const { return time_s.front(); }
  double end_time() const { return time_s.back(); }
  std::size_t size() const { return time_s.size(); }

  bool operator==(const GroundMotion&) const = default;
};

// Throws std::invalid_argument with a message naming sample indices: fewer than 2 samples,
// length mismatch, non-finite values, non-increasing or duplicate times.
void validate(const GroundMotion& motion);

// Builds a motion from uniformly spaced samples starting at t0.
GroundMotion make_uniform_motion(std::string name, double dt_s, std::vector<double> accel_h_mps2,
                                 std::vector<double> accel_v_mps2 = {}, double t0_s = 0.0);

// Piecewise-linear interpolation of the horizontal / vertical channel; zero outside the record.
double accel_h_at(const GroundMotion& motion, double t_s);
double accel_v_at(const GroundMotion& motion, double t_s);

// Multiplies every channel by factor (used by "scale" in specs and by scale_to).
GroundMotion scaled(GroundMotion motion, double factor);

}  // namespace plinth
