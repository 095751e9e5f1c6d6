#include "plinth/objects/ground_motion.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "plinth/objects/number_text.hpp"

namespace plinth {
namespace {

std::string prefix(const GroundMotion& m) { return m.name.empty() ? "ground motion: " : "ground motion '" + m.name + "': "; }

void check_finite(const GroundMotion& m, const std::vector<double>& v, const char* field) {
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (!std::isfinite(v[i]))
      throw std::invalid_argument(prefix(m) + field + "[" + std::to_string(i) + "] = " + number_text(v[i]) +
                                  " is not finite; every sample must be a finite number");
  }
}

// Every sample finite and the times strictly increasing, in one branch-free pass that
// vectorises: every simulate() validates its motion, and this keeps that well under the cost
// of the rest fast path. The detailed checks that name the bad sample run only when it fails.
bool samples_valid(const GroundMotion& m) {
  const std::size_t n = m.time_s.size();
  const double* t = m.time_s.data();
  const double* ah = m.accel_h_mps2.data();
  const double* av = m.accel_v_mps2.empty() ? ah : m.accel_v_mps2.data();
  // x - x is 0 for a finite x and NaN otherwise, so `probe` stays 0 only if all are finite.
  double min_step = std::numeric_limits<double>::infinity();
  double probe = (t[0] - t[0]) + (ah[0] - ah[0]) + (av[0] - av[0]);
#pragma omp simd reduction(min : min_step) reduction(+ : probe)
  for (std::size_t i = 1; i < n; ++i) {
    min_step = std::min(min_step, t[i] - t[i - 1]);
    probe += (t[i] - t[i]) + (ah[i] - ah[i]) + (av[i] - av[i]);
  }
  return min_step > 0.0 && probe == 0.0;
}

// Piecewise-linear interpolation on a validated grid; zero outside [t_0, t_n-1]. The negated
// comparison also maps NaN times to zero motion instead of an out-of-range index.
double interpolate(const std::vector<double>& t, const std::vector<double>& a, double t_s) {
  if (a.empty() || a.size() != t.size() || !(t_s >= t.front() && t_s <= t.back())) return 0.0;
  // First sample strictly after t_s; t_s == t.back() falls on the last segment's end.
  auto it = std::upper_bound(t.begin(), t.end(), t_s);
  if (it == t.end()) return a.back();
  const std::size_t k = static_cast<std::size_t>(it - t.begin());  // k >= 1 since t_s >= t[0]
  const double t0 = t[k - 1], t1 = t[k];
  const double w = (t_s - t0) / (t1 - t0);
  return a[k - 1] + w * (a[k] - a[k - 1]);
}

}  // namespace

void validate(const GroundMotion& m) {
  const std::size_t n = m.time_s.size();
  if (n < 2)
    throw std::invalid_argument(prefix(m) + "has " + std::to_string(n) +
                                " sample(s); at least 2 are needed to define a piecewise-linear motion");
  if (m.accel_h_mps2.size() != n)
    throw std::invalid_argument(prefix(m) + "accel_h_mps2 has " + std::to_string(m.accel_h_mps2.size()) +
                                " samples but time_s has " + std::to_string(n) + "; they must be equal");
  if (!m.accel_v_mps2.empty() && m.accel_v_mps2.size() != n)
    throw std::invalid_argument(prefix(m) + "accel_v_mps2 has " + std::to_string(m.accel_v_mps2.size()) +
                                " samples but time_s has " + std::to_string(n) +
                                "; give the same number, or none for no vertical motion");
  if (!m.accel_h2_mps2.empty() && m.accel_h2_mps2.size() != n)
    throw std::invalid_argument(prefix(m) + "accel_h2_mps2 has " + std::to_string(m.accel_h2_mps2.size()) +
                                " samples but time_s has " + std::to_string(n) +
                                "; the second horizontal component needs the same number");
  check_finite(m, m.accel_h2_mps2, "accel_h2_mps2");
  if (samples_valid(m)) return;
  check_finite(m, m.time_s, "time_s");
  check_finite(m, m.accel_h_mps2, "accel_h_mps2");
  check_finite(m, m.accel_v_mps2, "accel_v_mps2");
  for (std::size_t i = 1; i < n; ++i) {
    if (!(m.time_s[i] > m.time_s[i - 1]))
      throw std::invalid_argument(prefix(m) + "time_s[" + std::to_string(i) + "] = " + number_text(m.time_s[i]) +
                                  (m.time_s[i] == m.time_s[i - 1] ? " duplicates" : " is before") + " time_s[" +
                                  std::to_string(i - 1) + "] = " + number_text(m.time_s[i - 1]) +
                                  "; times must be strictly increasing");
  }
}

GroundMotion make_uniform_motion(std::string name, double dt_s, std::vector<double> accel_h_mps2,
                                 std::vector<double> accel_v_mps2, double t0_s) {
  if (!std::isfinite(dt_s) || dt_s <= 0.0)
    throw std::invalid_argument("dt_s " + number_text(dt_s) + " is not accepted: give a finite time step > 0 in s");
  if (!std::isfinite(t0_s))
    throw std::invalid_argument("t0_s " + number_text(t0_s) + " is not accepted: give a finite start time in s");
  GroundMotion m;
  m.name = std::move(name);
  m.time_s.resize(accel_h_mps2.size());
  // t0 + i dt, not a running sum, so the last time carries no accumulated rounding.
  for (std::size_t i = 0; i < m.time_s.size(); ++i) m.time_s[i] = t0_s + static_cast<double>(i) * dt_s;
  m.accel_h_mps2 = std::move(accel_h_mps2);
  m.accel_v_mps2 = std::move(accel_v_mps2);
  validate(m);
  return m;
}

double accel_h_at(const GroundMotion& motion, double t_s) { return interpolate(motion.time_s, motion.accel_h_mps2, t_s); }

double accel_v_at(const GroundMotion& motion, double t_s) { return interpolate(motion.time_s, motion.accel_v_mps2, t_s); }

GroundMotion scaled(GroundMotion motion, double factor) {
  for (double& a : motion.accel_h_mps2) a *= factor;
  for (double& a : motion.accel_v_mps2) a *= factor;
  for (double& a : motion.accel_h2_mps2) a *= factor;
  return motion;
}

}  // namespace plinth
