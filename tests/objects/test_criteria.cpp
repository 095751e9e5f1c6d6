// The closed-form criteria (plinth/objects/criteria.hpp) against the values their derivations give
// (docs/physics.md "Leaving rest", docs/recommend.md "Criteria").
#include <gtest/gtest.h>

#include <cmath>

#include "plinth/objects/criteria.hpp"

namespace plinth {
namespace {

TEST(Criteria, ShentonBoundaryMeetsTheUpliftLineAtMuEqualsGamma) {
  // A_sr(gamma, gamma) = gamma (1 + gamma^2) / (1 + gamma^2), to round-off: the numerator
  // gamma (4 + gamma^2) - 3 gamma cancels about two bits (6e-16 relative seen at 0.275).
  for (double gamma : {0.1, 0.275, 0.5, 1.0, 1.5}) {
    EXPECT_NEAR(shenton_slide_rock_boundary(gamma, gamma), gamma, 4e-15 * gamma) << gamma;
  }
}

TEST(Criteria, ShentonBoundaryInTheCorrectedForm) {
  // gamma = 0.5, mu = 1: (4.25 - 1.5) / (1 + 1 - 1.5) = 5.5 (the transcribed eq. 3.1 gives 0.18;
  // docs/physics.md). Exact in binary: every operand is a short dyadic fraction.
  EXPECT_EQ(shenton_slide_rock_boundary(0.5, 1.0), 5.5);
  // Denominator 1 + 4 - 6 < 0 (gamma = 1, mu = 2): rock at any A, never slide-rock.
  EXPECT_EQ(shenton_slide_rock_boundary(1.0, 2.0), INFINITY);
}

TEST(Criteria, EnlargedRegionIsUpliftAboveGammaWhateverTheFriction) {
  // Eq. 3.2: for mu < gamma, A_sr < gamma, so uplift iff A > gamma; its edge is max(gamma, A_sr).
  for (double mu = 0.05; mu < 1.5; mu += 0.05) {
    EXPECT_TRUE(enlarged_criterion_uplift(0.5, mu, 0.5001)) << mu;
    EXPECT_FALSE(enlarged_criterion_uplift(0.5, mu, 0.4999)) << mu;
    const double edge = seed_enlarged_slide_rock_edge(0.5, mu);
    EXPECT_EQ(edge, mu <= 0.5 ? 0.5 : shenton_slide_rock_boundary(0.5, mu)) << mu;
  }
}

TEST(Criteria, RestSlipAndUpliftThresholds) {
  EXPECT_TRUE(stays_at_rest(0.3, 0.5, 0.3));   // on the uplift line: still at rest
  EXPECT_FALSE(stays_at_rest(0.3, 0.5, 0.31));
  EXPECT_FALSE(stays_at_rest(0.5, 0.3, 0.31));  // slips first
  EXPECT_TRUE(uplift_demanded(0.3, 0.31));
  EXPECT_FALSE(uplift_demanded(0.3, 0.3));
  EXPECT_TRUE(slip_demanded(0.3, 0.31));
  EXPECT_FALSE(slip_demanded(0.3, 0.3));
}

TEST(Criteria, DemandRatioUnderTheApparentGravity) {
  const double g = kStandardGravity;
  // |a_h| / (g + a_v) per sample: 0.1 / 1, 0.3 / 0.5 = 0.6, 0.2 / 1.5: the second governs.
  const GroundMotion m = make_uniform_motion("m", 0.01, {0.1 * g, -0.3 * g, 0.2 * g}, {0.0, -0.5 * g, 0.5 * g});
  EXPECT_NEAR(peak_demand_ratio(m), 0.6, 1e-15);
  // Without a vertical channel D = PGA / g.
  const GroundMotion h = make_uniform_motion("h", 0.01, {0.1 * g, -0.3 * g, 0.2 * g});
  EXPECT_NEAR(peak_demand_ratio(h), 0.3, 1e-15);
  // The base falls at g at one sample: nothing holds the body down.
  const GroundMotion f = make_uniform_motion("f", 0.01, {0.0, 0.0}, {0.0, -g});
  EXPECT_EQ(peak_demand_ratio(f), INFINITY);
}

}  // namespace
}  // namespace plinth
