// Site-hazard motion sets (objects/site.hpp): spectrum-compatible synthetic records against the
// EN 1998-1 §3.2.3.1.2 rules, their baseline correction and reproducibility, amplitude scaling of
// records to a target, and sets of two-component pairs with a stated correlation.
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

// The hazard default: 7 records for EN 1998-1 type 1, a_g 0.25 g, ground C. The set's mean
// spectrum is checked on a grid of 97 log-spaced periods over the band that shares only its
// ends with the 60 control periods of the matching: within +-10 % of the target everywhere and
// never below 90 % (the code's rule).
TEST(Site, SevenCompatibleRecordsMatchTheEc8SpectrumInTheBand) {
  CompatibleRecordsOptions o;
  o.target = ec8_c();
  const auto set = compatible_records(o);
  ASSERT_EQ(set.size(), 7u);
  PeriodBand check = o.band;
  check.points = 97;
  const SpectrumCompliance c = spectrum_compliance(set, o.target, check);
  EXPECT_GE(c.min_ratio, 0.9) << "at T = " << c.min_ratio_period_s;
  EXPECT_LE(c.max_ratio, 1.1) << "at T = " << c.max_ratio_period_s;
  EXPECT_TRUE(c.passes_90);
  for (std::size_t j = 0; j < c.periods_s.size(); ++j) {
    EXPECT_NEAR(c.mean_sa_mps2[j] / c.target_sa_mps2[j], 1.0, 0.10) << c.periods_s[j];
  }
  for (const auto& m : set) {
    // 20 s (2 s rise, 10 s strong, 8 s decay) at 10 ms, starting and ending at rest.
    EXPECT_NEAR(m.end_time(), 20.0, 1e-9);
    EXPECT_EQ(m.accel_h_mps2.front(), 0.0);
    EXPECT_EQ(m.accel_h_mps2.back(), 0.0);
    // Final velocity and displacement: zero up to the rounding of 2000-term sums of values of
    // ~1 m/s^2 x 10 ms (1e-12), so 1e-9 m/s and 1e-9 m.
    const EndState e = end_state(m);
    EXPECT_LT(std::abs(e.velocity_mps), 1e-9) << m.name;
    EXPECT_LT(std::abs(e.displacement_m), 1e-9) << m.name;
  }
  std::cout << "EC8 C 0.25 g, 7 records: mean/target in [" << c.min_ratio << " at " << c.min_ratio_period_s << " s, "
            << c.max_ratio << " at " << c.max_ratio_period_s << " s]; mean PGA " << c.mean_pga_mps2 / kStandardGravity
            << " g (design " << c.design_pga_mps2 / kStandardGravity << " g)\n";
}

TEST(Site, SameSeedSameRecordsOtherSeedOtherRecords) {
  CompatibleRecordsOptions o;
  o.target = ec8_c();
  o.count = 2;
  o.iterations = 3;  // reproducibility does not need convergence
  const auto a = compatible_records(o), b = compatible_records(o);
  EXPECT_EQ(a, b);
  o.seed = 2;
  const auto c = compatible_records(o);
  EXPECT_EQ(c[0].accel_h_mps2, a[1].accel_h_mps2);  // record i uses seed + i
  EXPECT_NE(c[1].accel_h_mps2, a[1].accel_h_mps2);
  EXPECT_EQ(c[0].name, "site_1");
}

// Every step of the matching is linear in the target's amplitude (initial amplitudes, the
// ratios target/Sa, the baseline correction), so the records for 3 a_g are 3 times those for
// a_g, to rounding (1e-12 of the peak): a sweep over a_g is a sweep over a scale factor.
TEST(Site, RecordsScaleWithTheDesignAcceleration) {
  CompatibleRecordsOptions o;
  o.target = ec8_c();
  o.count = 1;
  o.iterations = 4;
  const auto a = compatible_records(o);
  o.target.ec8.agr_mps2 *= 3.0;
  const auto b = compatible_records(o);
  double peak = 0;
  for (double x : a[0].accel_h_mps2) peak = std::max(peak, std::abs(x));
  for (std::size_t k = 0; k < a[0].size(); ++k) ASSERT_NEAR(b[0].accel_h_mps2[k], 3.0 * a[0].accel_h_mps2[k], 1e-12 * 3 * peak) << k;
}

TEST(Site, SaragoniHartEnvelopeAndAsce7Target) {
  Envelope e;
  e.shape = EnvelopeShape::SaragoniHart;
  e.duration_s = 15.0;
  // Boore (2003): peak 1 at eps t_eta, eta at t_eta.
  EXPECT_NEAR(envelope_value(e, 0.2 * 15.0), 1.0, 1e-12);
  EXPECT_NEAR(envelope_value(e, 15.0), 0.05, 1e-12);
  EXPECT_NEAR(envelope_length(e), 22.5, 1e-12);
  CompatibleRecordsOptions o;
  o.target.code = DesignCode::ASCE7;
  o.target.asce7 = {1.0, 0.6, 8.0};
  o.envelope = e;
  o.count = 3;
  o.band = {0.1, 3.0, 40};
  const auto set = compatible_records(o);
  const auto c = spectrum_compliance(set, o.target, o.band);
  EXPECT_GE(c.min_ratio, 0.9);
  EXPECT_LE(c.max_ratio, 1.1);
  for (const auto& m : set) EXPECT_LT(std::abs(end_state(m).velocity_mps), 1e-9);
}

TEST(Site, ScaleFactorsMinimiseTheLogMisfit) {
  CompatibleRecordsOptions o;
  o.target = ec8_c();
  o.count = 2;
  o.iterations = 2;
  const auto records = compatible_records(o);
  // A table made of 3x the first record's own spectrum at the band periods: its factor is 3 to
  // rounding; the second record's factor is exp(mean log ratio), checked from its spectrum.
  const auto periods = log_spaced_periods(o.band.min_s, o.band.max_s, o.band.points);
  const auto sa0 = response_spectrum(records[0], periods), sa1 = response_spectrum(records[1], periods);
  TargetSpectrum table;
  table.code = DesignCode::Table;
  for (std::size_t j = 0; j < periods.size(); ++j) table.table.points.push_back({periods[j], 3.0 * sa0[j]});
  const auto f = scale_factors_to_target(records, table, o.band);
  EXPECT_NEAR(f[0], 3.0, 1e-12);
  double sum = 0;
  for (std::size_t j = 0; j < periods.size(); ++j) sum += std::log(3.0 * sa0[j] / sa1[j]);
  EXPECT_NEAR(f[1], std::exp(sum / periods.size()), 1e-12);
  // The log misfit is smallest at f: 1 % either way is worse.
  auto misfit = [&](double k) {
    double s = 0;
    for (std::size_t j = 0; j < periods.size(); ++j) s += std::pow(std::log(k * sa1[j] / (3.0 * sa0[j])), 2);
    return s;
  };
  EXPECT_LT(misfit(f[1]), misfit(f[1] * 1.01));
  EXPECT_LT(misfit(f[1]), misfit(f[1] / 1.01));
}

TEST(Site, RejectsBadOptions) {
  CompatibleRecordsOptions o;
  o.target = ec8_c();
  o.count = 0;
  EXPECT_THROW(compatible_records(o), std::invalid_argument);
  o.count = 1;
  o.band.min_s = 0.02;  // < 4 dt
  EXPECT_THROW(compatible_records(o), std::invalid_argument);
  o.band = {};
  o.envelope.strong_s = 0.0;
  EXPECT_THROW(compatible_records(o), std::invalid_argument);
  o.envelope = {};
  o.count = 100;
  o.dt_s = 0.001;  // 100 records x 20001 samples x 11 passes x 60 periods > 1e9: refused, not run
  EXPECT_THROW(compatible_records(o), std::invalid_argument);
}

// ---- sets of pairs (CompatibleRecordsOptions::pair_correlation): each component of the 7 pairs
// is spectrum-compatible by the same rules as a one-component set, the pairs' sample correlation
// is the stated one, the first components are the one-component set's, and the output is the
// same on every run with the same seed.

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
