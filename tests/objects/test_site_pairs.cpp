// Site-hazard sets of motion pairs (CompatibleRecordsOptions::pair_correlation): each component
// of the 7 pairs is spectrum-compatible by the same rules as a one-component set, the pairs'
// sample correlation is the stated one, the first components are the one-component set's, and
// the output is the same on every run with the same seed.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "plinth/objects/body.hpp"
#include "plinth/objects/motion_pair.hpp"
#include "plinth/objects/site.hpp"
#include "plinth/objects/spectra.hpp"

namespace plinth {
namespace {

TargetSpectrum ec8_c() {
  TargetSpectrum s;
  s.code = DesignCode::EC8;
  s.ec8 = {0.25 * kStandardGravity, 'C', 1, 1.0, 0.05};
  return s;
}

// Pearson correlation of the two components over the samples.
double sample_correlation(const GroundMotion& m) {
  const std::size_t n = m.accel_h_mps2.size();
  double s1 = 0, s2 = 0, s11 = 0, s22 = 0, s12 = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double a = m.accel_h_mps2[i], b = m.accel_h2_mps2[i];
    s1 += a;
    s2 += b;
    s11 += a * a;
    s22 += b * b;
    s12 += a * b;
  }
  const double N = static_cast<double>(n);
  return (s12 - s1 * s2 / N) / std::sqrt((s11 - s1 * s1 / N) * (s22 - s2 * s2 / N));
}

std::vector<GroundMotion> seconds(const std::vector<GroundMotion>& set) {
  std::vector<GroundMotion> out;
  for (const auto& m : set) out.push_back(second_component(m));
  return out;
}

// Both components' sets against the target as in Site.SevenCompatibleRecordsMatchTheEc8Spectrum
// InTheBand: on 97 log-spaced check periods within +-10 % of the target and never below 90 %.
void expect_compatible(const std::vector<GroundMotion>& set, const CompatibleRecordsOptions& o, const char* which) {
  PeriodBand check = o.band;
  check.points = 97;
  const SpectrumCompliance c = spectrum_compliance(set, o.target, check);
  EXPECT_GE(c.min_ratio, 0.9) << which << " at T = " << c.min_ratio_period_s;
  EXPECT_LE(c.max_ratio, 1.1) << which << " at T = " << c.max_ratio_period_s;
  EXPECT_TRUE(c.passes_90) << which;
  std::cout << which << ": mean/target in [" << c.min_ratio << ", " << c.max_ratio << "]\n";
}

// The stationary parts correlate by rho (the phases differ by +-acos rho at every frequency);
// the envelope, the baseline correction and each component's own amplitude correction shrink the
// sample correlation (~8 %), which the generator's second pass corrects: within 0.05 for each
// pair and 0.02 for the mean over the 7 (measured below: the mean within 0.007).
TEST(SitePairs, SevenPairsWithAStatedCorrelationAreCompatibleInBothComponents) {
  for (double rho : {0.3, -0.6}) {
    CompatibleRecordsOptions o;
    o.target = ec8_c();
    o.pair_correlation = rho;
    const auto set = compatible_records(o);
    ASSERT_EQ(set.size(), 7u);
    double mean = 0, worst = 0;
    for (const auto& m : set) {
      ASSERT_TRUE(m.is_pair());
      const double r = sample_correlation(m);
      EXPECT_NEAR(r, rho, 0.05) << m.name;
      mean += r / 7.0;
      worst = std::max(worst, std::abs(r - rho));
      for (const GroundMotion& c : {m, second_component(m)}) {
        // Both components start and end at rest (1e-9, as the one-component test).
        const EndState e = end_state(c);
        EXPECT_LT(std::abs(e.velocity_mps), 1e-9) << m.name;
        EXPECT_LT(std::abs(e.displacement_m), 1e-9) << m.name;
      }
    }
    EXPECT_NEAR(mean, rho, 0.02);
    std::cout << "rho " << rho << ": mean sample correlation " << mean << ", worst pair off by " << worst << "\n";
    expect_compatible(set, o, "first components");
    expect_compatible(seconds(set), o, "second components");
  }
}

TEST(SitePairs, FirstComponentsAreTheOneComponentSetAndTheSeedReproducesThePairs) {
  CompatibleRecordsOptions o;
  o.target = ec8_c();
  o.count = 2;
  const auto single = compatible_records(o);
  o.pair_correlation = 0.0;
  const auto a = compatible_records(o), b = compatible_records(o);
  ASSERT_EQ(a.size(), 2u);
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].accel_h_mps2, single[i].accel_h_mps2);  // draw for draw
    EXPECT_EQ(a[i].accel_h_mps2, b[i].accel_h_mps2);
    EXPECT_EQ(a[i].accel_h2_mps2, b[i].accel_h2_mps2);
    EXPECT_EQ(a[i].name, single[i].name);
  }
  EXPECT_NEAR(sample_correlation(a[0]), 0.0, 0.1);
  o.pair_correlation = 1.5;
  EXPECT_THROW(compatible_records(o), std::invalid_argument);
}

}  // namespace
}  // namespace plinth
