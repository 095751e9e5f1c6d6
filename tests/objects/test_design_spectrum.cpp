// Design spectra and the floor formulas (objects/design_spectrum.hpp) against the code text:
// EN 1998-1 §3.2.2.2 eqs. 3.2-3.5 with Tables 3.2/3.3, ASCE 7-16 §11.4.6, ASCE 7-16 §13.3.1,
// ASCE 7-22 §13.3.1.1, EN 1998-1 §4.3.5.2. The expected values are written from the code
// formulas at the corner periods, so the tolerance is rounding (1e-12 relative).
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "plinth/objects/body.hpp"
#include "plinth/objects/design_spectrum.hpp"

namespace plinth {
namespace {

constexpr double kRel = 1e-12;

struct Ec8Row {
  char ground;
  double S, TB, TC, TD;
};
// EN 1998-1 Table 3.2 (type 1) and Table 3.3 (type 2), copied from the code.
constexpr Ec8Row kType1[] = {{'A', 1.0, 0.15, 0.4, 2.0}, {'B', 1.2, 0.15, 0.5, 2.0}, {'C', 1.15, 0.20, 0.6, 2.0},
                             {'D', 1.35, 0.20, 0.8, 2.0}, {'E', 1.4, 0.15, 0.5, 2.0}};
constexpr Ec8Row kType2[] = {{'A', 1.0, 0.05, 0.25, 1.2}, {'B', 1.35, 0.05, 0.25, 1.2}, {'C', 1.5, 0.10, 0.25, 1.2},
                             {'D', 1.8, 0.10, 0.30, 1.2}, {'E', 1.6, 0.05, 0.25, 1.2}};

TargetSpectrum ec8(char ground, int type, double ag_g, double damping = 0.05, double gamma = 1.0) {
  TargetSpectrum s;
  s.code = DesignCode::EC8;
  s.ec8 = {ag_g * kStandardGravity, ground, type, gamma, damping};
  return s;
}

TEST(DesignSpectrum, Ec8AtZeroAndTheCornerPeriodsForEveryGroundType) {
  for (int type : {1, 2}) {
    for (const auto& row : type == 1 ? kType1 : kType2) {
      for (double damping : {0.05, 0.10}) {
        const double ag = 0.25 * kStandardGravity * 1.2;  // gamma_I = 1.2 (importance class III)
        const auto s = ec8(row.ground, type, 0.25, damping, 1.2);
        const double eta = std::sqrt(10.0 / (5.0 + 100.0 * damping));
        const double plateau = ag * row.S * eta * 2.5;
        const std::string at = std::string("type ") + std::to_string(type) + " ground " + row.ground;
        EXPECT_NEAR(target_sa(s, 0.0), ag * row.S, kRel * plateau) << at;  // eq. 3.2 at T = 0
        EXPECT_NEAR(target_sa(s, row.TB), plateau, kRel * plateau) << at;
        EXPECT_NEAR(target_sa(s, 0.5 * row.TB), ag * row.S * (1 + 0.5 * (eta * 2.5 - 1)), kRel * plateau) << at;
        EXPECT_NEAR(target_sa(s, row.TC), plateau, kRel * plateau) << at;
        EXPECT_NEAR(target_sa(s, row.TD), plateau * row.TC / row.TD, kRel * plateau) << at;  // eq. 3.4 at T_D
        EXPECT_NEAR(target_sa(s, 4.0), plateau * row.TC * row.TD / 16.0, kRel * plateau) << at;  // eq. 3.5
        // Continuous at every corner.
        for (double Tc : {row.TB, row.TC, row.TD}) {
          EXPECT_NEAR(target_sa(s, Tc * (1 - 1e-9)), target_sa(s, Tc * (1 + 1e-9)), 1e-8 * plateau) << at;
        }
        EXPECT_NEAR(design_pga(s), ag * row.S, kRel * plateau);
      }
    }
  }
  EXPECT_DOUBLE_EQ(ec8_damping_correction(0.05), 1.0);
  EXPECT_DOUBLE_EQ(ec8_damping_correction(0.5), 0.55);  // the code's lower bound
  EXPECT_EQ(ec8('C', 1, 0.25).label(), "EN 1998-1 type 1, ground C, a_g 0.25 g");
}

TEST(DesignSpectrum, Asce7AtZeroAndTheCornerPeriods) {
  TargetSpectrum s;
  s.code = DesignCode::ASCE7;
  s.asce7 = {1.0, 0.6, 8.0};  // T_0 = 0.12 s, T_S = 0.6 s
  const double g = kStandardGravity;
  EXPECT_NEAR(target_sa(s, 0.0), 0.4 * g, kRel * g);  // eq. 11.4-5 at T = 0
  EXPECT_NEAR(target_sa(s, 0.06), (0.4 + 0.6 * 0.5) * g, kRel * g);
  EXPECT_NEAR(target_sa(s, 0.12), 1.0 * g, kRel * g);
  EXPECT_NEAR(target_sa(s, 0.6), 1.0 * g, kRel * g);
  EXPECT_NEAR(target_sa(s, 1.0), 0.6 * g, kRel * g);  // eq. 11.4-6: S_D1 / T
  EXPECT_NEAR(target_sa(s, 8.0), 0.6 / 8.0 * g, kRel * g);
  EXPECT_NEAR(target_sa(s, 10.0), 0.6 * 8.0 / 100.0 * g, kRel * g);  // eq. 11.4-7
  EXPECT_NEAR(design_pga(s), 0.4 * g, kRel * g);
  s.asce7 = {0.5, 5.0, 8.0};  // T_S = 10 s > T_L
  EXPECT_THROW(validate(s), std::invalid_argument);
}

TEST(DesignSpectrum, UserTableInterpolatesLinearlyAndRefusesOutside) {
  TargetSpectrum s;
  s.code = DesignCode::Table;
  s.table.points = {{0.0, 2.0}, {0.2, 5.0}, {1.0, 3.0}};
  validate(s);
  EXPECT_DOUBLE_EQ(target_sa(s, 0.0), 2.0);
  EXPECT_DOUBLE_EQ(target_sa(s, 0.1), 3.5);
  EXPECT_DOUBLE_EQ(target_sa(s, 0.2), 5.0);
  EXPECT_DOUBLE_EQ(target_sa(s, 0.6), 4.0);
  EXPECT_THROW(target_sa(s, 1.5), std::invalid_argument);
  s.table.points = {{0.5, 2.0}, {0.2, 5.0}};
  EXPECT_THROW(validate(s), std::invalid_argument);
}

TEST(DesignSpectrum, ComponentAmplificationFormulas) {
  // ASCE 7-16 (13.3-1): 1 + 2 z/h.
  EXPECT_DOUBLE_EQ(asce7_16_height_factor(0.0), 1.0);
  EXPECT_DOUBLE_EQ(asce7_16_height_factor(0.5), 2.0);
  EXPECT_DOUBLE_EQ(asce7_16_height_factor(1.0), 3.0);
  // ASCE 7-22 (13.3-4): T_a = 0.5 s gives a1 = 2, a2 = 1 - 0.64 = 0.36.
  EXPECT_NEAR(asce7_22_height_factor(1.0, 0.5), 3.36, 1e-14);
  EXPECT_NEAR(asce7_22_height_factor(0.5, 0.5), 2.0 + 0.36 / 1024.0, 1e-14);
  EXPECT_NEAR(asce7_22_height_factor(1.0, 0.2), 3.5, 1e-14);   // a1 capped at 2.5, a2 = max(1 - 4, 0) = 0
  EXPECT_NEAR(asce7_22_height_factor(1.0, 2.0), 1.0 + 0.5 + 0.96, 1e-14);
  EXPECT_NEAR(asce7_22_height_factor(0.4, 0.0), 2.0, 1e-14);   // (13.3-5), period unknown: 1 + 2.5 z/h
  // EN 1998-1 (4.24), S_a / (alpha S): rigid at the roof 3 * 2 / 2 - 0.5 = 2.5; at the base 1;
  // a component tuned to the building at the roof 3 * 2 - 0.5 = 5.5; never below 1.
  EXPECT_NEAR(ec8_floor_factor(1.0, 0.0, 0.8), 2.5, 1e-14);
  EXPECT_NEAR(ec8_floor_factor(0.0, 0.0, 0.8), 1.0, 1e-14);
  EXPECT_NEAR(ec8_floor_factor(1.0, 0.8, 0.8), 5.5, 1e-14);
  EXPECT_NEAR(ec8_floor_factor(0.5, 0.4, 0.8), 3 * 1.5 / 1.25 - 0.5, 1e-14);
  EXPECT_DOUBLE_EQ(ec8_floor_factor(0.0, 3.2, 0.8), 1.0);  // 3 / 10 - 0.5 < 1
}

TEST(DesignSpectrum, RejectsUnphysicalInput) {
  EXPECT_THROW(validate(ec8('F', 1, 0.25)), std::invalid_argument);
  EXPECT_THROW(validate(ec8('C', 3, 0.25)), std::invalid_argument);
  EXPECT_THROW(validate(ec8('C', 1, 0.0)), std::invalid_argument);
  EXPECT_THROW(target_sa(ec8('C', 1, 0.25), -1.0), std::invalid_argument);
}

}  // namespace
}  // namespace plinth
