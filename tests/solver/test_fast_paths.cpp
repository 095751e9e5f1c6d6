// The fast paths against the general path they replace (each must match the general path to
// its stated tolerance): the rest scan against the per-interval rest check, and the
// closed-form linearised rocking against Dormand-Prince on the same linearised equation.
#include <gtest/gtest.h>

#include <cmath>

#include "random_scenes.hpp"
#include "scenes.hpp"

namespace plinth {
namespace {

using testing::kanai_tajimi_motion;
using testing::kG;

// A history request turns the rest scan off (every output sample is then visited), so the
// same scene with and without one compares the scan with the per-interval path.
SimulationResult general_path(const RigidBody& body, const Surface& surface, const GroundMotion& m,
                              SimulationOptions o = {}) {
  o.histories = {{Channel::Theta}};
  return simulate(body, surface, m, o);
}

// Equal, or both NaN (an event that never happened).
::testing::AssertionResult same_time(double a, double b) {
  if (a == b || (std::isnan(a) && std::isnan(b))) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << a << " != " << b;
}

void expect_same_run(const SimulationResult& fast, const SimulationResult& general, const char* what) {
  // The departure from rest is found by the same linear root in the same interval: equal to
  // the bit. The rest time is one sum in the scan and a sum per interval in the general path,
  // so it differs by round-off only (1e-12 s over ~1e4 terms of 5e-3 s).
  EXPECT_EQ(fast.first_mode, general.first_mode) << what;
  EXPECT_TRUE(same_time(fast.first_slip_time_s, general.first_slip_time_s)) << what;
  EXPECT_TRUE(same_time(fast.first_uplift_time_s, general.first_uplift_time_s)) << what;
  EXPECT_EQ(fast.peak_abs_acceleration_mps2, general.peak_abs_acceleration_mps2) << what;
  EXPECT_NEAR(fast.time_in_mode.rest, general.time_in_mode.rest, 1e-12) << what;
  EXPECT_EQ(fast.impacts, general.impacts) << what;
  EXPECT_NEAR(fast.max_abs_slide, general.max_abs_slide, 1e-12) << what;
  EXPECT_NEAR(fast.max_abs_theta, general.max_abs_theta, 1e-12) << what;
}

TEST(RestFastPath, MatchesThePerIntervalPathOnRecords) {
  const RigidBody squat = testing::block(0.5, 0.5), slender = testing::block(0.1, 0.5);
  const GroundMotion m = kanai_tajimi_motion(15.0, 0.6, 0.25 * kG, 20.0, 0.005, 3);
  const GroundMotion mv = testing::with_vertical(m, scaled(kanai_tajimi_motion(25.0, 0.6, 0.2 * kG, 20.0, 0.005, 4), 1.0));
  for (const GroundMotion* motion : {&m, &mv}) {
    // Rests throughout; leaves rest by sliding; leaves rest by rocking (mu_s > b/h = 0.2).
    for (const auto& [body, mu] : {std::pair{squat, 0.9}, std::pair{squat, 0.15}, std::pair{slender, 0.8}}) {
      const Surface s = testing::surface(mu, 0.88 * mu);
      const std::string what = std::string(motion->has_vertical() ? "with" : "without") + " vertical, mu " +
                               std::to_string(mu);
      expect_same_run(simulate(body, s, *motion), general_path(body, s, *motion), what.c_str());
    }
  }
}

TEST(RestFastPath, LeavesRestAtTheRightSampleWhereverItFallsInAScanBlock) {
  // A still record with one ramp to 0.5 g at sample k: it slips on the interval before k at
  // the linear root of a = mu_s g, wherever k falls in the scan's blocks of 32 samples.
  const RigidBody body = testing::block(0.5, 0.5);
  const double mu = 0.3, dt = 0.01;
  for (int k = 1; k < 100; ++k) {
    GroundMotion m{"spike", {}, {}, {}};
    for (int i = 0; i < 120; ++i) {
      m.time_s.push_back(i * dt);
      m.accel_h_mps2.push_back(i >= k ? 0.5 * kG : 0.0);
    }
    const SimulationResult fast = simulate(body, testing::surface(mu, mu), m);
    const SimulationResult general = general_path(body, testing::surface(mu, mu), m);
    // Linear root inside [t_{k-1}, t_k]: a rises by 0.5 g over dt, so 0.6 dt after t_{k-1}.
    EXPECT_NEAR(fast.first_slip_time_s, (k - 1 + 0.6) * dt, 1e-12) << "k = " << k;
    expect_same_run(fast, general, ("k = " + std::to_string(k)).c_str());
  }
}

TEST(RestFastPath, ExactlyAtTheFrictionBoundStillRests) {
  // |a| = mu_s g at every sample is still rest (the bound is inclusive). The scan's shrunken
  // bounds send such samples to the exact test rather than letting them pass or fail early.
  const RigidBody body = testing::block(0.5, 0.5);
  const double mu = 0.25;
  const GroundMotion m = testing::sampled([&](double t) { return std::sin(40 * t) > 0 ? mu * kG : -mu * kG; }, 5.0, 0.005);
  const SimulationResult r = simulate(body, testing::surface(mu, mu), m);
  EXPECT_EQ(r.first_mode, Mode::Rest);
  EXPECT_EQ(r.max_abs_slide, 0.0);
  expect_same_run(r, general_path(body, testing::surface(mu, mu), m), "at the bound");
}

TEST(LinearisedRocking, ClosedFormMatchesDormandPrinceOnTheSameEquation) {
  // The closed form is used without vertical motion; an all-zero vertical channel sends the
  // same scene through Dormand-Prince instead. Both solve the linearised equation, so at tight
  // tolerances every rocking episode must start at the same uplift time (to 1e-9 s: both come
  // from the same rest scan and linear root) and reach the same max |theta| (1e-10 rad;
  // measured 4e-12). Within an episode the hundreds of impacts of its Zeno sequence amplify
  // step errors, and a sequence may end one impact apart when its remaining duration is within
  // round-off of the threshold, so impacts are compared by count (2 %) and the work input to
  // 1e-5 relative (measured 9e-7).
  const RigidBody body = testing::block(0.15, 0.75);
  const GroundMotion m = kanai_tajimi_motion(12.0, 0.6, 0.35 * kG, 20.0, 0.005, 11);
  GroundMotion zero_vertical = m;
  zero_vertical.accel_v_mps2.assign(m.size(), 0.0);
  auto run = [&](const GroundMotion& motion, double rtol) {
    SimulationOptions o;
    o.rocking = RockingModel::Linearized;
    o.rtol = rtol;
    // One atol for all runs: a Zeno sequence ends where its next lobe falls below atol, so the
    // impact counts compare only at the same atol.
    o.atol = 1e-14;
    o.event_tol_s = 1e-12;
    o.record_events = true;
    return simulate(body, testing::surface(0.8, 0.7, 0.9), motion, o);
  };
  auto uplifts = [](const SimulationResult& r) {
    std::vector<double> t;
    for (const Event& e : r.events)
      if (e.kind == EventKind::Uplift) t.push_back(e.time_s);
    return t;
  };
  const SimulationResult exact = run(m, 1e-12);
  ASSERT_GT(exact.impacts, 100) << "the scene must rock";
  const std::vector<double> exact_uplifts = uplifts(exact);
  ASSERT_GT(exact_uplifts.size(), 3u);
  for (double rtol : {1e-11, 1e-13}) {
    const SimulationResult dp5 = run(zero_vertical, rtol);
    const std::vector<double> dp5_uplifts = uplifts(dp5);
    ASSERT_EQ(exact_uplifts.size(), dp5_uplifts.size()) << "rtol " << rtol;
    for (std::size_t i = 0; i < exact_uplifts.size(); ++i)
      EXPECT_NEAR(exact_uplifts[i], dp5_uplifts[i], 1e-9) << "uplift " << i << ", rtol " << rtol;
    EXPECT_NEAR(exact.impacts, dp5.impacts, 0.02 * dp5.impacts) << "rtol " << rtol;
    EXPECT_NEAR(exact.max_abs_theta, dp5.max_abs_theta, 1e-10) << "rtol " << rtol;
    EXPECT_NEAR(exact.energy.input_j, dp5.energy.input_j, 1e-5 * std::abs(dp5.energy.input_j)) << "rtol " << rtol;
    // One closed-form step per sample interval while rocking, against several per interval.
    EXPECT_LT(exact.tolerances.rhs_evaluations, dp5.tolerances.rhs_evaluations / 5);
  }
}

}  // namespace
}  // namespace plinth
