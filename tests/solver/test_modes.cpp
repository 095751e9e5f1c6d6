// Vertical ground motion, flight, body-point accelerations and convergence with tolerance.
#include <gtest/gtest.h>

#include <cmath>

#include "scenes.hpp"

namespace plinth {
namespace {

using testing::kG;

GroundMotion with_vertical(GroundMotion m, double a_v) {
  m.accel_v_mps2.assign(m.size(), a_v);
  return m;
}

TEST(VerticalMotion, ApparentGravityScalesTheSlipThresholdAndNewmarkSlide) {
  // g -> g + a_v in every mode: with a_v = -0.5 g the block slips at half the acceleration.
  const RigidBody body = testing::block(0.4, 0.2);
  const Surface s = testing::surface(0.3, 0.3);
  const GroundMotion push = testing::constant(0.2 * kG, 0.5);
  EXPECT_EQ(simulate(body, s, push).first_mode, Mode::Rest);
  SimulationOptions o;
  o.after_motion_s = 0.0;
  const SimulationResult r = simulate(body, s, with_vertical(push, -0.5 * kG), o);
  EXPECT_EQ(r.first_mode, Mode::Slide);
  // x'' = -(0.2 g - 0.3 * 0.5 g) during the 0.5 s of constant push: x = -0.05 g t^2 / 2.
  EXPECT_NEAR(r.residual_slide, -0.5 * 0.05 * kG * 0.25, 1e-12);
}

TEST(VerticalMotion, ApparentGravityScalesTheUpliftThreshold) {
  const RigidBody body = testing::block(0.1, 0.4);  // b/h = 0.25
  const Surface s = testing::surface(1.0, 1.0);
  SimulationOptions o;
  o.stop_at_first_uplift = true;
  const GroundMotion push = testing::constant(-0.2 * kG, 0.2);
  EXPECT_EQ(simulate(body, s, push, o).first_mode, Mode::Rest);
  EXPECT_EQ(simulate(body, s, with_vertical(push, -0.3 * kG), o).first_mode, Mode::Rock);  // 0.2 > 0.25 * 0.7
  EXPECT_EQ(simulate(body, s, with_vertical(push, -0.15 * kG), o).first_mode, Mode::Rest);  // 0.2 < 0.25 * 0.85
}

TEST(Flight, DownwardBaseAccelerationAboveGLaunchesTheBody) {
  // a_v = -1.5 g for td: the body rises relative to the base with 0.5 g, then falls back under g.
  const RigidBody body = testing::block(0.2, 0.2);
  const double td = 0.1;
  GroundMotion m{"drop", {0.0, td, td + 1e-9, 1.0}, {0.0, 0.0, 0.0, 0.0}, {-1.5 * kG, -1.5 * kG, 0.0, 0.0}};
  SimulationOptions o;
  o.record_events = true;
  o.rtol = 1e-10;
  o.after_motion_s = 0.0;
  const SimulationResult r = simulate(body, testing::surface(0.5, 0.5), m, o);
  // Rise: Y = 0.25 g td^2, v = 0.5 g td at td; then Y + v t - g t^2 / 2 = 0.
  const double Y = 0.25 * kG * td * td, v = 0.5 * kG * td;
  const double t_fall = (v + std::sqrt(v * v + 2 * kG * Y)) / kG;
  EXPECT_NEAR(r.time_in_mode.flight, td + t_fall, 1e-6);  // the 1e-9 s ramp and event_tol
  EXPECT_EQ(r.impacts, 1);
  EXPECT_EQ(r.final_mode, Mode::Rest);
  // The vertical kinetic energy at landing, m g (Y + v^2 / (2 g)), is lost in the impact.
  EXPECT_NEAR(r.energy.impact_j, body.mass_kg * (0.5 * v * v + kG * Y) + 0.5 * body.mass_kg * 0.0, 1e-6);
}

TEST(BodyPoints, TopFaceAccelerationAtRestAndWhileSliding) {
  const RigidBody body = testing::block(0.3, 0.2);
  SimulationOptions o;
  o.points = {{"top", 0.0, body.top_height_m}};
  o.histories = {{Channel::PointAcceleration, 0}, {Channel::GroundAcceleration}, {Channel::Mode}, {Channel::XDot}};
  o.history_dt_s = 0.01;
  o.after_motion_s = 0.0;
  const GroundMotion m = testing::sampled([](double t) { return 4.0 * std::sin(2 * M_PI * t); }, 2.0, 1e-3);
  const double mu_k = 0.25;
  const SimulationResult r = simulate(body, testing::surface(0.3, mu_k), m, o);
  const auto& c = r.history.columns;
  int rest = 0, slide = 0;
  for (std::size_t i = 0; i < c[0].size(); ++i) {
    if (c[3][i] == static_cast<double>(Mode::Rest)) {
      EXPECT_NEAR(c[1][i], c[2][i], 1e-12);  // rigidly attached: the base's acceleration
      ++rest;
    } else if (c[3][i] == static_cast<double>(Mode::Slide)) {
      // Translation with kinetic friction only: -sigma mu_k g (the seed's "jumps").
      EXPECT_NEAR(c[1][i], -(c[4][i] > 0 ? 1 : -1) * mu_k * kG, 1e-9);
      ++slide;
    }
  }
  EXPECT_GT(rest, 10);
  EXPECT_GT(slide, 10);
  EXPECT_NEAR(r.peak_point_acceleration_mps2[0], std::max(mu_k * kG, 0.3 * kG), 1e-2);
}

TEST(BodyPoints, RockingPointAccelerationMatchesDifferentiatedPosition) {
  // Free rocking about the right corner: the top centre's horizontal position is
  // x_P(theta) = b - b cos(theta) + 2h sin(theta) (pivot fixed); its second derivative along
  // the history must equal the reported absolute acceleration (a_h = 0).
  const RigidBody body = testing::block(0.1, 0.4);
  SimulationOptions o;
  o.initial.theta = 0.1;
  o.points = {{"top", 0.0, body.top_height_m}};
  o.histories = {{Channel::Theta}, {Channel::PointAcceleration, 0}};
  o.history_dt_s = 1e-4;
  o.rtol = 1e-12;
  o.atol = 1e-14;
  const SimulationResult r = simulate(body, testing::surface(1.0, 1.0, 0.9), testing::still(0.2), o);
  const auto& c = r.history.columns;
  const double b = 0.1, H = body.top_height_m, dt = 1e-4;
  auto xp = [&](double th) { return b - b * std::cos(th) + H * std::sin(th); };
  for (std::size_t i = 1; i + 1 < c[0].size(); i += 50) {
    if (c[1][i - 1] <= 0 || c[1][i + 1] <= 0) continue;  // stay within the first lobe
    const double fd = (xp(c[1][i + 1]) - 2 * xp(c[1][i]) + xp(c[1][i - 1])) / (dt * dt);
    EXPECT_NEAR(c[2][i], fd, 1e-5 * (1 + std::abs(fd))) << "t=" << c[0][i];  // O(dt^2) differencing
  }
}

TEST(Convergence, ImpactTimesConvergeWithTolerance) {
  // A coarsely sampled record (0.05 s) so that steps are limited by the tolerance, not by the
  // samples; error = max deviation of the impact times from an rtol 1e-12 run.
  const RigidBody body = testing::block(0.1, 0.35);
  const GroundMotion m = testing::sampled([](double t) { return 3.0 * std::sin(2 * M_PI * 1.5 * t) * std::min(1.0, t); },
                                          4.0, 0.05);
  auto impact_times = [&](double rtol) {
    SimulationOptions o;
    o.rtol = rtol;
    o.atol = rtol * 1e-2;
    o.record_events = true;
    o.after_motion_s = 0.0;
    std::vector<double> t;
    for (const Event& e : simulate(body, testing::surface(0.8, 0.7), m, o).events)
      if (e.kind == EventKind::Impact) t.push_back(e.time_s);
    return t;
  };
  const std::vector<double> ref = impact_times(1e-12);
  ASSERT_GE(ref.size(), 5u);
  double previous = INFINITY;
  for (double rtol : {1e-4, 1e-6, 1e-8, 1e-10}) {
    // The first five impacts: later ones (a rocking sequence is sensitive to its initial
    // conditions) may differ in number at loose tolerances.
    const std::vector<double> t = impact_times(rtol);
    ASSERT_GE(t.size(), 5u) << "rtol " << rtol;
    double err = 0.0;
    for (std::size_t i = 0; i < 5; ++i) err = std::max(err, std::abs(t[i] - ref[i]));
    // Monotone convergence down to the event tolerance (1e-10 s) and within 1e4 rtol seconds.
    EXPECT_LE(err, std::max(2e-10, previous)) << "rtol " << rtol;
    EXPECT_LT(err, 1e4 * rtol + 2e-10) << "rtol " << rtol;
    previous = err;
  }
}

}  // namespace
}  // namespace plinth
