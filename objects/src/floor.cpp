#include "plinth/objects/floor.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

#include "plinth/objects/body.hpp"
#include "plinth/objects/design_spectrum.hpp"
#include "plinth/objects/spectra.hpp"

namespace plinth {

namespace {

constexpr double kMaxFloorSamples = 5.0e7;  // the same guard as the spec layer's

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument(what);
}

double peak(const std::vector<double>& a) {
  double p = 0.0;
  for (double x : a) p = std::max(p, std::abs(x));
  return p;
}

// Samples of `values` (piecewise linear on `t`) on a grid refined so that no step exceeds
// max_step: each interval split into equal parts.
void refine(const std::vector<double>& t, const std::vector<double>& values, double max_step, std::vector<double>& t_out,
            std::vector<double>& v_out) {
  t_out.clear();
  v_out.clear();
  for (std::size_t i = 0; i + 1 < t.size(); ++i) {
    const double dt = t[i + 1] - t[i];
    const int n = std::max(1, static_cast<int>(std::ceil(dt / max_step * (1.0 - 1e-12))));
    for (int k = 0; k < n; ++k) {
      const double w = static_cast<double>(k) / n;
      t_out.push_back(t[i] + w * dt);
      v_out.push_back(values.empty() ? 0.0 : values[i] + w * (values[i + 1] - values[i]));
    }
  }
  t_out.push_back(t.back());
  v_out.push_back(values.empty() ? 0.0 : values.back());
}

}  // namespace

double shear_building_participation(int n, double z_over_h) {
  const double k = 2.0 * n - 1.0;
  return 4.0 / (k * std::numbers::pi) * std::sin(k * std::numbers::pi * z_over_h / 2.0);
}

std::vector<BuildingMode> shear_building_modes(double t1_s, double damping, int n) {
  std::vector<BuildingMode> modes;
  for (int i = 1; i <= n; ++i) modes.push_back({t1_s / (2.0 * i - 1.0), damping, std::nullopt});
  return modes;
}

void validate(const FloorSpec& f) {
  require(std::isfinite(f.z_over_h) && f.z_over_h >= 0.0 && f.z_over_h <= 1.0,
          "z_over_h must be in [0, 1] (the floor's height over the building's), got " + std::to_string(f.z_over_h));
  require(!f.modes.empty(), "a floor needs at least one building mode");
  for (std::size_t i = 0; i < f.modes.size(); ++i) {
    const auto& m = f.modes[i];
    const std::string at = "modes[" + std::to_string(i) + "]: ";
    require(std::isfinite(m.period_s) && m.period_s > 0.0, at + "period must be positive (s)");
    require(m.damping >= 0.0 && m.damping < 1.0, at + "damping must be in [0, 1)");
    require(!m.participation_times_shape || std::isfinite(*m.participation_times_shape), at + "participation must be finite");
  }
  if (f.support) {
    require(std::isfinite(f.support->period_s) && f.support->period_s > 0.0, "support period must be positive (s)");
    require(f.support->damping >= 0.0 && f.support->damping < 1.0, "support damping must be in [0, 1)");
  }
  require(!f.tail_s || (std::isfinite(*f.tail_s) && *f.tail_s >= 0.0), "tail must be zero or positive (s)");
}

GroundMotion floor_motion(const GroundMotion& ground, const FloorSpec& f) {
  validate(f);
  validate(ground);
  // The shortest period sets the grid; the slowest, least damped oscillator sets the tail.
  double t_min = f.modes.front().period_s, slowest_rate = std::numeric_limits<double>::infinity();
  auto consider = [&](double T, double zeta) {
    t_min = std::min(t_min, T);
    slowest_rate = std::min(slowest_rate, zeta * 2.0 * std::numbers::pi / T);
  };
  for (const auto& m : f.modes) consider(m.period_s, m.damping);
  if (f.support) consider(f.support->period_s, f.support->damping);
  const double tail = f.tail_s ? *f.tail_s : std::min(60.0, std::log(100.0) / slowest_rate);
  const double max_step = t_min / 40.0;

  GroundMotion out;
  out.name = ground.name + "@floor";
  std::vector<double> a;
  refine(ground.time_s, ground.accel_h_mps2, max_step, out.time_s, a);
  if (ground.has_vertical()) {
    std::vector<double> t_v;
    refine(ground.time_s, ground.accel_v_mps2, max_step, t_v, out.accel_v_mps2);
  }
  // The tail: zero ground after a one-step ramp down (the record's end is a sample).
  const double h_tail = std::min(max_step, ground.time_s.back() - ground.time_s[ground.size() - 2]);
  const auto n_tail = static_cast<std::size_t>(std::ceil(tail / h_tail));
  require(static_cast<double>(out.time_s.size() + n_tail) <= kMaxFloorSamples,
          "the floor motion would need " + std::to_string(out.time_s.size() + n_tail) +
              " samples (the shortest period " + std::to_string(t_min) + " s needs steps of T/40); at most 5e7 are accepted");
  const double oscillators = static_cast<double>(f.modes.size()) + (f.support ? 1.0 : 0.0);
  require(static_cast<double>(out.time_s.size() + n_tail) * oscillators <= 2e8,
          "the floor motion would need " + std::to_string(out.time_s.size() + n_tail) + " samples for each of " +
              std::to_string(static_cast<int>(oscillators)) + " oscillators; at most 2e8 steps are accepted: use fewer "
              "modes or a shorter motion");
  const double t_end = out.time_s.back();
  for (std::size_t k = 1; k <= n_tail; ++k) {
    out.time_s.push_back(t_end + static_cast<double>(k) * h_tail);
    a.push_back(0.0);
    if (ground.has_vertical()) out.accel_v_mps2.push_back(0.0);
  }

  std::vector<double> floor = a;
  if (f.z_over_h > 0.0) {
    for (std::size_t i = 0; i < f.modes.size(); ++i) {
      const auto& m = f.modes[i];
      const double gp = m.participation_times_shape.value_or(shear_building_participation(static_cast<int>(i) + 1, f.z_over_h));
      if (gp == 0.0) continue;
      const OscillatorResponse r = oscillator_response(out.time_s, a, m.period_s, m.damping);
      // u'' = absolute - ground.
      for (std::size_t k = 0; k < floor.size(); ++k) floor[k] += gp * (r.absolute_accel_mps2[k] - a[k]);
    }
  }
  if (f.support) {
    floor = oscillator_response(out.time_s, floor, f.support->period_s, f.support->damping).absolute_accel_mps2;
  }
  out.accel_h_mps2 = std::move(floor);
  validate(out);
  return out;
}

FloorCheck floor_check(const GroundMotion& ground, const GroundMotion& floor, const FloorSpec& f) {
  FloorCheck c;
  c.motion = ground.name;
  c.z_over_h = f.z_over_h;
  c.building_period_s = f.modes.front().period_s;
  c.component_period_s = f.support ? f.support->period_s : 0.0;
  c.ground_pga_mps2 = peak(ground.accel_h_mps2);
  c.floor_pfa_mps2 = peak(floor.accel_h_mps2);
  c.amplification = c.ground_pga_mps2 > 0.0 ? c.floor_pfa_mps2 / c.ground_pga_mps2 : 1.0;
  c.asce7_16_factor = asce7_16_height_factor(f.z_over_h);
  c.asce7_22_factor = asce7_22_height_factor(f.z_over_h, c.building_period_s);
  c.ec8_factor = ec8_floor_factor(f.z_over_h, c.component_period_s, c.building_period_s);
  const double pga_g = c.ground_pga_mps2 / kStandardGravity;
  c.demand_ratio = c.floor_pfa_mps2 / kStandardGravity;
  c.asce7_16_demand_ratio = c.asce7_16_factor * pga_g;
  c.asce7_22_demand_ratio = c.asce7_22_factor * pga_g;
  c.ec8_demand_ratio = c.ec8_factor * pga_g;
  return c;
}

}  // namespace plinth
