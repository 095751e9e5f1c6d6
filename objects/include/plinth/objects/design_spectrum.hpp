#pragma once
// Design (target) spectra of a site and the code formulas for the acceleration a component
// feels on a floor. Accelerations in m/s^2, periods in s. Sources: EN 1998-1:2004 §3.2.2.2
// (elastic spectrum, Tables 3.2 and 3.3) and §4.3.5.2 (nonstructural elements); ASCE 7-16
// §11.4.6 (design spectrum) and §13.3.1 (height factor); ASCE 7-22 §13.3.1.1 (H_f).
#include <array>
#include <string>
#include <utility>
#include <vector>

#include "plinth/objects/enum_names.hpp"

namespace plinth {

enum class DesignCode { EC8, ASCE7, Table };
// The spec's "code" names.
inline constexpr std::array<EnumName<DesignCode>, 3> kDesignCodeNames{
    {{DesignCode::EC8, "EC8"}, {DesignCode::ASCE7, "ASCE7"}, {DesignCode::Table, "table"}}};
constexpr const auto& enum_names(DesignCode) { return kDesignCodeNames; }
inline const char* to_string(DesignCode c) { return name_in(kDesignCodeNames, c); }

// EN 1998-1 elastic horizontal spectrum. Type 1 for high-seismicity (Ms > 5.5) regions, type 2
// for moderate ones. a_g = importance_factor * agR.
struct Ec8Spectrum {
  double agr_mps2 = 0.0;          // reference peak ground acceleration on ground type A
  char ground_type = 'A';         // 'A'...'E' (Table 3.2 / 3.3)
  int type = 1;                   // 1 or 2
  double importance_factor = 1.0;  // gamma_I (§4.2.5)
  double damping = 0.05;          // viscous damping ratio; eta = sqrt(10 / (5 + 100 zeta)) >= 0.55
  bool operator==(const Ec8Spectrum&) const = default;
};

// The soil factor and corner periods of Table 3.2 (type 1) or 3.3 (type 2).
struct Ec8Parameters {
  double S, T_B, T_C, T_D;
};
Ec8Parameters ec8_parameters(char ground_type, int type);
double ec8_damping_correction(double damping);  // eta (§3.2.2.2 (3)), at least 0.55

// ASCE 7-16 §11.4.6 design response spectrum (5 % damping), from S_DS and S_D1 (in g) and the
// long-period transition T_L (s).
struct Asce7Spectrum {
  double sds_g = 0.0;
  double sd1_g = 0.0;
  double tl_s = 8.0;
  bool operator==(const Asce7Spectrum&) const = default;
};

// A user table of (T, Sa) points, Sa in m/s^2, interpolated linearly in T between points and
// refused outside [T_first, T_last]. Periods strictly increasing, T_first may be 0.
struct TableSpectrum {
  std::vector<std::pair<double, double>> points;
  bool operator==(const TableSpectrum&) const = default;
};

// One target spectrum: exactly the member named by `code` is used.
struct TargetSpectrum {
  DesignCode code = DesignCode::EC8;
  Ec8Spectrum ec8;
  Asce7Spectrum asce7;
  TableSpectrum table;
  bool operator==(const TargetSpectrum&) const = default;
  std::string label() const;  // e.g. "EN 1998-1 type 1, ground C, a_g 0.25 g"
};

// Throws std::invalid_argument naming the field for an unphysical spectrum.
void validate(const TargetSpectrum& spectrum);

// Sa(T) in m/s^2 (pseudo-acceleration; T = 0 gives the zero-period value, i.e. the design PGA).
// EN 1998-1 is defined to T = 4 s and ASCE 7 has no upper limit; periods beyond a table's last
// point throw std::invalid_argument.
double target_sa(const TargetSpectrum& spectrum, double period_s);
std::vector<double> target_sa(const TargetSpectrum& spectrum, const std::vector<double>& periods_s);
// The design peak ground acceleration Sa(0): a_g S for EC8, 0.4 S_DS for ASCE 7.
double design_pga(const TargetSpectrum& spectrum);
// The damping ratio the spectrum is defined for (ASCE 7 and tables: 5 %).
double target_damping(const TargetSpectrum& spectrum);

// Code height factors for the peak acceleration at height z of a building of height H, as a
// multiple of the peak ground acceleration, for a rigid component (T_a = 0) unless stated.
// ASCE 7-16 (13.3-1): 1 + 2 z/h.
double asce7_16_height_factor(double z_over_h);
// ASCE 7-22 (13.3-4): H_f = 1 + a1 (z/h) + a2 (z/h)^10 with a1 = min(1/T_a, 2.5),
// a2 = max(1 - (0.4/T_a)^2, 0), T_a the building's approximate fundamental period; when it is
// not known (period_s <= 0), (13.3-5): H_f = 1 + 2.5 z/h.
double asce7_22_height_factor(double z_over_h, double building_period_s);
// EN 1998-1 (4.24): S_a / (alpha S) = 3 (1 + z/H) / (1 + (1 - T_a/T_1)^2) - 0.5, at least 1,
// T_a the component's period (0 = rigid), T_1 the building's.
double ec8_floor_factor(double z_over_h, double component_period_s, double building_period_s);

}  // namespace plinth
