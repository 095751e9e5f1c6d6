// The seed's Table 1 shaking-table specimens (prisms b/h = 0.5, cubes b/h = 1) under the
// 1.5 mm harmonic table motion: the rigid model's motion type at each listed frequency and its
// onset frequencies. docs/physics.md ("The seed's Table 1") lists the same numbers and says
// where and why they differ from the measured table.
#include <gtest/gtest.h>

#include <cmath>

#include "plinth/objects/generators.hpp"
#include "scenes.hpp"

namespace plinth {
namespace {

using testing::kG;
constexpr double kTableAmplitude = 0.0015;  // m, the seed's 1.5 mm span

struct Row {
  const char* name;
  double gamma;  // b/h
  double mu_s;
  double frequency_hz;
  Mode expected;  // the rigid model's first mode at that frequency (docs/physics.md table)
};

// Table 1 of the seed; "expected" is derived from A = (2 pi f)^2 D against mu_s and b/h.
const Row kRows[] = {
    {"BP1 rocking", 0.5, 0.31, 9.2, Mode::Slide},  {"BP2 rocking", 0.5, 0.29, 9.2, Mode::Slide},
    {"BP4 rocking", 0.5, 0.38, 14.3, Mode::Slide}, {"BP5 rocking", 0.5, 0.39, 14.2, Mode::Slide},
    {"CP1 sliding", 0.5, 0.30, 6.3, Mode::Rest},   {"CP2 sliding", 0.5, 0.29, 6.7, Mode::Rest},
    {"CP4 sliding", 0.5, 0.33, 7.2, Mode::Rest},   {"CP5 sliding", 0.5, 0.30, 7.2, Mode::Slide},
    {"BP1 sliding", 0.5, 0.31, 7.0, Mode::Rest},   {"BP2 sliding", 0.5, 0.29, 7.5, Mode::Slide},
    {"BP4 sliding", 0.5, 0.38, 8.3, Mode::Slide},  {"BP5 sliding", 0.5, 0.39, 7.5, Mode::Rest},
    {"CC1 sliding", 1.0, 0.33, 9.3, Mode::Slide},  {"CC3 sliding", 1.0, 0.45, 8.8, Mode::Slide},
    {"CC4 sliding", 1.0, 0.33, 11.0, Mode::Slide}, {"CC5 sliding", 1.0, 0.30, 8.3, Mode::Slide},
    {"BC1 sliding", 1.0, 0.31, 10.0, Mode::Slide}, {"BC2 sliding", 1.0, 0.29, 8.0, Mode::Slide},
    {"BC3 sliding", 1.0, 0.51, 9.0, Mode::Rest},   {"BC4 sliding", 1.0, 0.36, 8.7, Mode::Slide},
};

GroundMotion table_motion(double f) {
  HarmonicSpec h;
  h.frequency_hz = f;
  h.displacement_amplitude_m = kTableAmplitude;
  h.duration_s = 2.0;
  h.dt_s = 1.0 / (f * 400);  // the sampled peak is within 3e-5 of (2 pi f)^2 D
  return make_harmonic(h);
}

SimulationResult run(const Row& r, double f) {
  const RigidBody body = testing::block(0.1 * r.gamma, 0.1);  // 2h = 0.2 m; b/h sets the regime
  SimulationOptions o;
  o.stop_at_first_uplift = true;
  o.after_motion_s = 0.0;
  return simulate(body, testing::surface(r.mu_s, 0.88 * r.mu_s), table_motion(f), o);
}

TEST(SeedTable1, RigidModelMotionTypeAtTheListedFrequencies) {
  for (const Row& r : kRows) EXPECT_EQ(run(r, r.frequency_hz).first_mode, r.expected) << r.name;
}

TEST(SeedTable1, SlidingOnsetFrequencyIsSqrtOfMuGOverD) {
  // Sliding starts when (2 pi f)^2 D exceeds mu_s g: f = sqrt(mu_s g / D) / (2 pi). No prism or
  // cube of the table can rock in the rigid model (mu_s < b/h for all of them).
  for (const Row& r : kRows) {
    const double f_exact = std::sqrt(r.mu_s * kG / kTableAmplitude) / (2 * M_PI);
    double lo = 0.9 * f_exact, hi = 1.1 * f_exact;
    ASSERT_EQ(run(r, lo).first_mode, Mode::Rest) << r.name;
    ASSERT_EQ(run(r, hi).first_mode, Mode::Slide) << r.name;
    while (hi - lo > 1e-6 * hi) (run(r, 0.5 * (lo + hi)).first_mode == Mode::Slide ? hi : lo) = 0.5 * (lo + hi);
    // Sampling at 400 points a period lowers the peak by <= 3e-5, so f shifts by <= 1.5e-5.
    EXPECT_NEAR(hi, f_exact, 1e-4 * f_exact) << r.name;
    EXPECT_LT(r.mu_s, r.gamma) << r.name;
  }
}

}  // namespace
}  // namespace plinth
