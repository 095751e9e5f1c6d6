#include "plinth/objects/design_spectrum.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "plinth/objects/body.hpp"
#include "plinth/objects/number_text.hpp"

namespace plinth {

namespace {

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument(what);
}

}  // namespace

Ec8Parameters ec8_parameters(char ground_type, int type) {
  // EN 1998-1 Table 3.2 (type 1) and Table 3.3 (type 2): S, T_B, T_C, T_D.
  static constexpr Ec8Parameters kType1[] = {
      {1.00, 0.15, 0.4, 2.0}, {1.20, 0.15, 0.5, 2.0}, {1.15, 0.20, 0.6, 2.0}, {1.35, 0.20, 0.8, 2.0}, {1.40, 0.15, 0.5, 2.0}};
  static constexpr Ec8Parameters kType2[] = {
      {1.00, 0.05, 0.25, 1.2}, {1.35, 0.05, 0.25, 1.2}, {1.50, 0.10, 0.25, 1.2}, {1.80, 0.10, 0.30, 1.2}, {1.60, 0.05, 0.25, 1.2}};
  require(ground_type >= 'A' && ground_type <= 'E',
          std::string("ground_type \"") + ground_type + "\" is not an EN 1998-1 ground type; accepted: A, B, C, D, E");
  require(type == 1 || type == 2, "spectrum type " + std::to_string(type) + " is not accepted; EN 1998-1 has types 1 and 2");
  const auto i = static_cast<std::size_t>(ground_type - 'A');
  return type == 1 ? kType1[i] : kType2[i];
}

double ec8_damping_correction(double damping) {
  // §3.2.2.2 (3), eq. 3.6 with xi in percent.
  return std::max(std::sqrt(10.0 / (5.0 + 100.0 * damping)), 0.55);
}

std::string TargetSpectrum::label() const {
  switch (code) {
    case DesignCode::EC8:
      return "EN 1998-1 type " + std::to_string(ec8.type) + ", ground " + std::string(1, ec8.ground_type) + ", a_g " +
             number_text(ec8.importance_factor * ec8.agr_mps2 / kStandardGravity, Significant{6}) + " g";
    case DesignCode::ASCE7: return "ASCE 7, S_DS " + number_text(asce7.sds_g, Significant{6}) + " g, S_D1 " + number_text(asce7.sd1_g, Significant{6}) + " g";
    case DesignCode::Table: return "user table (" + std::to_string(table.points.size()) + " points)";
  }
  return "";
}

void validate(const TargetSpectrum& s) {
  switch (s.code) {
    case DesignCode::EC8:
      require(std::isfinite(s.ec8.agr_mps2) && s.ec8.agr_mps2 > 0.0, "ag_g must be positive");
      require(std::isfinite(s.ec8.importance_factor) && s.ec8.importance_factor > 0.0, "importance_factor must be positive");
      require(s.ec8.damping >= 0.0 && s.ec8.damping < 1.0, "damping must be in [0, 1)");
      ec8_parameters(s.ec8.ground_type, s.ec8.type);
      return;
    case DesignCode::ASCE7:
      require(std::isfinite(s.asce7.sds_g) && s.asce7.sds_g > 0.0, "S_DS must be positive (in g)");
      require(std::isfinite(s.asce7.sd1_g) && s.asce7.sd1_g > 0.0, "S_D1 must be positive (in g)");
      require(std::isfinite(s.asce7.tl_s) && s.asce7.tl_s > 0.0, "T_L must be positive (in s)");
      require(s.asce7.sd1_g / s.asce7.sds_g < s.asce7.tl_s,
              "T_S = S_D1/S_DS must be below T_L; S_D1 " + number_text(s.asce7.sd1_g, Significant{6}) + " g is too large for S_DS " + number_text(s.asce7.sds_g, Significant{6}) + " g");
      return;
    case DesignCode::Table: {
      const auto& p = s.table.points;
      require(p.size() >= 2, "a spectrum table needs at least 2 (T, Sa) points");
      for (std::size_t i = 0; i < p.size(); ++i) {
        require(std::isfinite(p[i].first) && p[i].first >= 0.0, "table[" + std::to_string(i) + "]: T must be >= 0");
        require(std::isfinite(p[i].second) && p[i].second > 0.0, "table[" + std::to_string(i) + "]: Sa must be positive");
        require(i == 0 || p[i].first > p[i - 1].first,
                "table[" + std::to_string(i) + "]: periods must be strictly increasing");
      }
      return;
    }
  }
}

double target_sa(const TargetSpectrum& s, double T) {
  require(std::isfinite(T) && T >= 0.0, "spectral period must be >= 0, got " + number_text(T, Significant{6}));
  switch (s.code) {
    case DesignCode::EC8: {
      // EN 1998-1 eqs. 3.2-3.5.
      const auto [S, TB, TC, TD] = ec8_parameters(s.ec8.ground_type, s.ec8.type);
      const double ag = s.ec8.importance_factor * s.ec8.agr_mps2, eta = ec8_damping_correction(s.ec8.damping);
      if (T <= TB) return ag * S * (1.0 + T / TB * (eta * 2.5 - 1.0));
      if (T <= TC) return ag * S * eta * 2.5;
      if (T <= TD) return ag * S * eta * 2.5 * TC / T;
      return ag * S * eta * 2.5 * TC * TD / (T * T);
    }
    case DesignCode::ASCE7: {
      // ASCE 7-16 eqs. 11.4-5 to 11.4-8.
      const double sds = s.asce7.sds_g * kStandardGravity, sd1 = s.asce7.sd1_g * kStandardGravity;
      const double TS = s.asce7.sd1_g / s.asce7.sds_g, T0 = 0.2 * TS, TL = s.asce7.tl_s;
      if (T < T0) return sds * (0.4 + 0.6 * T / T0);
      if (T <= TS) return sds;
      if (T <= TL) return sd1 / T;
      return sd1 * TL / (T * T);
    }
    case DesignCode::Table: {
      const auto& p = s.table.points;
      require(T >= p.front().first && T <= p.back().first,
              "period " + number_text(T, Significant{6}) + " s is outside the spectrum table [" + number_text(p.front().first, Significant{6}) + ", " + number_text(p.back().first, Significant{6}) + "] s");
      const auto hi = std::lower_bound(p.begin(), p.end(), T, [](const auto& q, double x) { return q.first < x; });
      if (hi->first == T) return hi->second;
      const auto lo = hi - 1;
      return lo->second + (T - lo->first) / (hi->first - lo->first) * (hi->second - lo->second);
    }
  }
  return 0.0;
}

std::vector<double> target_sa(const TargetSpectrum& s, const std::vector<double>& periods_s) {
  std::vector<double> out;
  out.reserve(periods_s.size());
  for (double T : periods_s) out.push_back(target_sa(s, T));
  return out;
}

double design_pga(const TargetSpectrum& s) {
  if (s.code == DesignCode::Table) return target_sa(s, s.table.points.front().first);
  return target_sa(s, 0.0);
}

double target_damping(const TargetSpectrum& s) { return s.code == DesignCode::EC8 ? s.ec8.damping : 0.05; }

double asce7_16_height_factor(double z_over_h) { return 1.0 + 2.0 * z_over_h; }

double asce7_22_height_factor(double z_over_h, double building_period_s) {
  if (!(building_period_s > 0.0)) return 1.0 + 2.5 * z_over_h;
  const double a1 = std::min(1.0 / building_period_s, 2.5);
  const double r = 0.4 / building_period_s;
  const double a2 = std::max(1.0 - r * r, 0.0);
  return 1.0 + a1 * z_over_h + a2 * std::pow(z_over_h, 10);
}

double ec8_floor_factor(double z_over_h, double component_period_s, double building_period_s) {
  const double r = 1.0 - component_period_s / building_period_s;
  return std::max(3.0 * (1.0 + z_over_h) / (1.0 + r * r) - 0.5, 1.0);
}

}  // namespace plinth
