// Impacts with friction (the impact maps of impact_maps.hpp and their use in the simulator),
// Zeno sequences on alternating pivots, the double threshold mu_s = b/h, and tolerances that
// follow rtol. The reference numbers are closed forms derived here from the impulse equations,
// or those of the nonsmooth peer engine (Moreau-Jean with an LCP friction contact) quoted where
// used.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "closed_forms.hpp"
#include "dynamics.hpp"
#include "impact_maps.hpp"
#include "random_scenes.hpp"
#include "scenes.hpp"

namespace plinth {
namespace {

using detail::Model;
using detail::Vec2;
using testing::block;
using testing::kG;
using testing::off_centre_body;
using testing::still;

Vec2 lever(const Model& m, Corner c) { return detail::rotate_derivative(detail::Angle{}, m.corner_vector(c)); }

double kinetic(const Model& m, Vec2 G, double w) { return 0.5 * m.m * dot(G, G) + 0.5 * m.inertia_cg * w * w; }

// The body's CG velocity and the impulse the base gave, from a rocking impact's result.
struct ImpactCheck {
  Vec2 G_after, impulse;
  double energy_before = 0.0, energy_after = 0.0;
};
ImpactCheck check(const Model& m, Corner old_pivot, double w0, const detail::RockingImpact& r) {
  const Vec2 t_old = lever(m, old_pivot), t_new = lever(m, detail::other(old_pivot));
  const Vec2 G0 = -w0 * t_old;
  const Vec2 G1 = Vec2{r.slip_velocity, 0.0} - r.theta_dot * t_new;  // new corner on the base
  return {G1, m.m * (G1 - G0), kinetic(m, G0, w0), kinetic(m, G1, r.theta_dot)};
}

TEST(RockingImpact, OffCentreOntoTheWideCornerSlipsAsThePeerEngineShows) {
  // Narrow (left) pivot onto the wide (right) corner, Housner's e = 0.8425: sticking would take
  // |P_x| / P_y = (1 - e) h / (e b_r + b_l) = 0.293 > mu = 0.28, so the new corner slips.
  SimulationOptions o;
  const Model m = detail::make_model(off_centre_body(), {0.28, 0.28, std::nullopt}, o);
  const double e = m.e_from[detail::index(Corner::Left)];
  EXPECT_NEAR((1 - e) * m.h / (e * m.b[1] + m.b[0]), 0.2934, 1e-4);
  const double w0 = 1.05;  // theta' > 0 returning from theta < 0 about the left corner
  const detail::RockingImpact r = detail::rocking_impact(m, Corner::Left, w0);
  // The peer engine: theta'+ / theta'- = 0.825 (not e = 0.8425) and the corner slips +0.014 m/s.
  EXPECT_NEAR(r.theta_dot / w0, 0.825, 1e-3 * 0.825);
  EXPECT_NEAR(r.slip_velocity, 0.014, 1e-3);
  // The same from the impulse equations in closed form (Routh, slip from zero tangential
  // velocity in direction sigma = +1): K = I/m + t t^T / I_G at t = (-h, -b_r),
  // P_y = -v_y / (k_yy - mu k_xy), v_y = -(b_l + b_r) w0.
  const double kxx = 1 + 0.25 / m.inertia_cg, kxy = 0.1 / m.inertia_cg, kyy = 1 + 0.04 / m.inertia_cg;
  const double Py = 0.3 * w0 / (kyy - 0.28 * kxy), Px = -0.28 * Py;
  EXPECT_NEAR(r.theta_dot, w0 + (-0.5 * Px - 0.2 * Py) / m.inertia_cg, 1e-12);
  EXPECT_NEAR(r.slip_velocity, kxx * Px + kxy * Py, 1e-12);
  // B3: the slip direction comes from the sticking impulse (its P_x < 0), not from v_x = 0.
  EXPECT_GT(r.slip_velocity, 0.0);
  const ImpactCheck c = check(m, Corner::Left, w0, r);
  EXPECT_NEAR(std::abs(c.impulse.x), 0.28 * c.impulse.y, 1e-12);
  EXPECT_LT(c.energy_after, c.energy_before);
}

TEST(RockingImpact, AtMuThreeTenthsTheSameImpactSticksWithHousnersRatio) {
  SimulationOptions o;
  const Model m = detail::make_model(off_centre_body(), {0.30, 0.30, std::nullopt}, o);
  const detail::RockingImpact r = detail::rocking_impact(m, Corner::Left, 1.0);
  EXPECT_EQ(r.slip_velocity, 0.0);
  EXPECT_EQ(r.theta_dot, m.e_from[detail::index(Corner::Left)]);  // bit for bit the sticking rule
}

TEST(RockingImpact, LowUserRestitutionSlipsInsideTheCone) {
  // A symmetric block, b/h = 0.3, user e = 0.6: sticking needs (1 - e) / ((1 + e) b/h) = 0.833.
  const RigidBody body = block(0.15, 0.5);
  SimulationOptions o;
  const Model m = detail::make_model(body, {0.5, 0.5, 0.6}, o);
  const double w0 = -2.0;  // returning from theta > 0 about the right corner
  const detail::RockingImpact r = detail::rocking_impact(m, Corner::Right, w0);
  EXPECT_NE(r.slip_velocity, 0.0);
  const ImpactCheck c = check(m, Corner::Right, w0, r);
  EXPECT_GT(c.impulse.y, 0.0);
  EXPECT_LE(std::abs(c.impulse.x), 0.5 * c.impulse.y * (1 + 1e-12));  // Coulomb on the impulse
  EXPECT_LT(c.energy_after, c.energy_before);
  // Below Housner's e the rotation keeps the user's ratio to Housner's: the corner impulse sticks
  // here (ratio (1 - e_H) / ((1 + e_H) b/h) = 0.22 < 0.5), so theta'+ = e theta'-.
  EXPECT_NEAR(r.theta_dot, 0.6 * w0, 1e-12);
  // The slip is along the sticking impulse's reversal: new pivot (left) moves in -x here.
  EXPECT_LT(r.slip_velocity, 0.0);
}

TEST(PlasticImpulse, SticksInsideTheConeAndSlipsConsistentlyOutside) {
  // K of a body point with strong coupling; the point arrives slipping at v = (0.05, -1).
  const detail::ImpactMatrix K{3.0, -1.5, -1.5, 1.4};
  const Vec2 v{0.05, -1.0};
  // mu 0.6: the stopping impulse -K^-1 v has |P_x| / P_y = 0.49 <= 0.6: it sticks.
  const Vec2 P = detail::plastic_impulse(K, v, 0.6, 0.6);
  const Vec2 v_after = v + K * P;
  EXPECT_NEAR(v_after.x, 0.0, 1e-15);
  EXPECT_NEAR(v_after.y, 0.0, 1e-15);
  // mu 0.3: it slips. Along +x (the arriving slip) friction and the coupling would drive it to -x
  // by the end (v_x+ = 0.05 + (K_xy - 0.3 K_xx) P_n = -1.25): inconsistent, so the slip has
  // reversed within the impulse and the consistent answer slips in -x with friction along +x.
  const Vec2 Q = detail::plastic_impulse(K, v, 0.3, 0.3);
  const Vec2 w_after = v + K * Q;
  EXPECT_NEAR(w_after.y, 0.0, 1e-15);
  EXPECT_LT(w_after.x, 0.0);
  EXPECT_NEAR(Q.x, 0.3 * Q.y, 1e-15);
  EXPECT_LT(dot(Q, v + w_after), 0.0);  // the work of a point impulse, P.(v- + v+)/2, is a loss
}

// No impact law adds kinetic energy: rocking impacts over random bodies (off-centre, squat and
// slender), e from 0 to its cap, and mu from 0 to 1.5; and plastic impulses on random K.
TEST(RockingImpact, NeverRaisesTheKineticEnergy) {
  testing::Dice d(0x696d7061);
  int slipped = 0;
  for (int i = 0; i < 20000; ++i) {
    RigidBody b;
    b.half_width_left_m = d.uniform(0.02, 1.0);
    b.half_width_right_m = d.uniform(0.02, 1.0);
    b.cg_height_m = d.uniform(0.05, 2.0);
    b.mass_kg = d.log_uniform(0.1, 1000.0);
    const double R = std::hypot(std::max(b.half_width_left_m, b.half_width_right_m), b.cg_height_m);
    b.inertia_cg_kgm2 = b.mass_kg * std::pow(d.uniform(0.05, 0.7) * R, 2);
    b.top_height_m = 2 * b.cg_height_m;
    const double mu_s = d.uniform(0.0, 1.5);
    Surface s{mu_s, mu_s * d.uniform(0.5, 1.0), std::nullopt};
    if (d.chance(0.7)) s.restitution = d.unit();
    SimulationOptions o;
    const Model m = detail::make_model(b, s, o);
    const Corner old_pivot = d.chance(0.5) ? Corner::Left : Corner::Right;
    const double w0 = -detail::side(old_pivot) * d.log_uniform(1e-3, 10.0);
    const detail::RockingImpact r = detail::rocking_impact(m, old_pivot, w0);
    const ImpactCheck c = check(m, old_pivot, w0, r);
    slipped += r.slip_velocity != 0.0;
    ASSERT_LE(c.energy_after, c.energy_before * (1 + 1e-12)) << "scene " << i;
    ASSERT_GE(c.impulse.y, -1e-12 * m.m * std::abs(w0)) << "scene " << i;
    if (r.theta_dot != 0.0) {  // rotating about the new corner: Coulomb holds for the impulse
      ASSERT_LE(std::abs(c.impulse.x), mu_s * c.impulse.y + 1e-12 * m.m * std::abs(w0)) << "scene " << i;
    }
  }
  EXPECT_GT(slipped, 2000);  // the slipping laws were exercised, not only the sticking one
}

TEST(PlasticImpulse, NeverRaisesTheKineticEnergy) {
  testing::Dice d(0x706c6173);
  for (int i = 0; i < 20000; ++i) {
    // K of a body point: I/m + t t^T / I_G with random m, I_G, t.
    const double inv_m = d.log_uniform(1e-3, 10.0), inv_I = d.log_uniform(1e-3, 100.0);
    const Vec2 t{d.uniform(-2, 2), d.uniform(-2, 2)};
    const detail::ImpactMatrix K{inv_m + inv_I * t.x * t.x, inv_I * t.x * t.y, inv_I * t.y * t.x,
                                 inv_m + inv_I * t.y * t.y};
    const Vec2 v{d.chance(0.3) ? 0.0 : d.uniform(-2, 2), -d.log_uniform(1e-3, 5.0)};
    const double mu_s = d.uniform(0.0, 1.5), mu_k = mu_s * d.uniform(0.5, 1.0);
    const Vec2 P = detail::plastic_impulse(K, v, mu_s, mu_k);
    const Vec2 v_after = v + K * P;
    // For a point impulse the work is P.(v_before + v_after) / 2.
    ASSERT_LE(dot(P, v + v_after), 1e-12 * dot(P, P) / inv_m) << "case " << i;
    // Round-off of v_y + (K P)_y: relative to the terms summed.
    ASSERT_NEAR(v_after.y, 0.0, 1e-13 * (std::abs(v.y) + std::abs(K.yx * P.x) + std::abs(K.yy * P.y))) << "case " << i;
    ASSERT_LE(std::abs(P.x), mu_s * P.y * (1 + 1e-12) + 1e-300) << "case " << i;
  }
}

// B1: free rocking of the off-centre body with mu between b_l/h and b_r/h alternates rock and
// slide-rock and must end at rest, with the energy report closed, at every rtol.
TEST(ZenoOnAlternatingPivots, EndsAtRestAtEveryRtol) {
  for (double rtol : {1e-6, 1e-8, 1e-10, 1e-12}) {
    SimulationOptions o;
    o.rtol = rtol;
    o.initial.theta = 0.01;
    o.after_motion_s = 10.0;
    const SimulationResult r = simulate(off_centre_body(), {0.28, 0.28, std::nullopt}, still(1.0), o);
    EXPECT_EQ(r.termination, Termination::EndOfMotion) << "rtol " << rtol << ": " << r.message;
    EXPECT_LT(r.impacts, 300) << "rtol " << rtol;
    // The energy scale is 0.02 J; 1e-8 J is the bar set for the impact laws (the peer engine's is coarser).
    EXPECT_LT(std::abs(r.energy.balance_error_j), 1e-8) << "rtol " << rtol;
    EXPECT_EQ(r.final_mode, Mode::Rest);
  }
}

TEST(ZenoOnAlternatingPivots, NoTiltOrFrictionHitsTheEventCap) {
  for (double theta0 : {-0.02, -0.01, -0.005, 0.005, 0.01, 0.02})
    for (double mu : {0.22, 0.25, 0.28, 0.31, 0.34}) {
      SimulationOptions o;
      o.initial.theta = theta0;
      o.max_events = 20000;
      const SimulationResult r = simulate(off_centre_body(), {mu, mu, std::nullopt}, still(1.0), o);
      EXPECT_EQ(r.termination, Termination::EndOfMotion) << theta0 << " " << mu << ": " << r.message;
      EXPECT_LT(r.impacts, 1000) << theta0 << " " << mu;
    }
}

// A flat landing at speed with mu_k > b/h (e = 0): kinetic friction tips the block again and
// again, each tilt smaller; the cascade ends when a tilt is below what atol resolves.
TEST(ZenoOnAlternatingPivots, FlatLandingCascadeWithTippingFrictionEnds) {
  SimulationOptions o;
  o.initial.theta = 0.2;
  o.after_motion_s = 3.0;
  const SimulationResult r = simulate(block(0.2, 0.4), {0.8, 0.7, 0.0}, still(0.5), o);
  EXPECT_EQ(r.termination, Termination::EndOfMotion) << r.message;
  EXPECT_EQ(r.final_mode, Mode::Rest);
  EXPECT_LT(std::abs(r.energy.balance_error_j), 1e-8 * r.energy.initial_j);
}

// B4: at mu_s = b/h slip and uplift are due at the same instant; the transition is decided
// once. Also 1 ulp either side, for kinetic friction below and equal to mu_s.
TEST(DoubleThreshold, MuEqualToBOverHRunsToTheEnd) {
  for (double b_over_h : {0.2, 0.4, 1.0})
    for (double k_ratio : {0.88, 1.0})
      for (int ulps : {-1, 0, 1}) {
        double mu = b_over_h;
        if (ulps < 0) mu = std::nextafter(mu, 0.0);
        if (ulps > 0) mu = std::nextafter(mu, 2.0);
        const RigidBody body = block(0.2 * b_over_h, 0.2);
        const GroundMotion motion = testing::harmonic_motion(2.0, 1.5 * b_over_h * kG, 2.0, 0.0, 0.0);
        const SimulationResult r = simulate(body, {mu, k_ratio * mu, std::nullopt}, motion);
        EXPECT_NE(r.termination, Termination::NumericalFailure)
            << "b/h " << b_over_h << " mu_k/mu_s " << k_ratio << " ulps " << ulps << ": " << r.message;
        EXPECT_NE(r.termination, Termination::EventCapReached) << "b/h " << b_over_h << " ulps " << ulps;
      }
}

// With stop_on_overturn false the overturn is reported once and the run goes on.
TEST(Overturn, GoingOnAfterOverturningIsNotAStall) {
  SimulationOptions o;
  o.stop_on_overturn = false;
  o.overturn_angle_rad = 0.5;
  o.record_events = true;
  const SimulationResult r =
      simulate(block(0.1, 0.4), {0.7, 0.6, std::nullopt}, testing::pulse_motion(0, 0.6 * kG, 1.0, 0.0), o);
  EXPECT_TRUE(r.overturned);
  EXPECT_EQ(r.termination, Termination::EndOfMotion) << r.message;
  int overturns = 0;
  for (const Event& e : r.events) overturns += e.kind == EventKind::Overturn;
  EXPECT_EQ(overturns, 1);
}

// Tolerances that follow rtol: with only rtol set, free-rocking impact times (exact quadrature)
// are within 10 rtol T1 of the exact ones (T1 the first swing), and the error falls with rtol.
TEST(DefaultTolerances, ImpactTimeErrorFallsWithRtol) {
  const RigidBody body = block(0.1, 0.3);
  const double alpha = corner_alpha(body, Corner::Right);
  const double p = frequency_parameter(body, Corner::Right);
  const double e = 0.9, theta0 = 0.6 * alpha;
  // Exact impact times: the lobes' amplitudes from the energy relation, each half cycle by
  // quadrature.
  std::vector<double> exact{testing::quarter_time(alpha, p, theta0)};
  double w = p * std::sqrt(2 * (std::cos(alpha - theta0) - std::cos(alpha)));
  for (int n = 1; n < 8; ++n) {
    w *= e;
    const double theta_max = alpha - std::acos(std::cos(alpha) + w * w / (2 * p * p));
    exact.push_back(exact.back() + 2 * testing::quarter_time(alpha, p, theta_max));
  }
  const double T1 = exact[0];
  double previous = std::numeric_limits<double>::infinity();
  for (double rtol : {1e-6, 1e-9, 1e-12}) {
    SimulationOptions o;
    o.rtol = rtol;
    o.initial.theta = theta0;
    o.record_events = true;
    o.after_motion_s = 0.0;
    const SimulationResult r = simulate(body, {0.8, 0.8, e}, still(3.0), o);
    std::vector<double> times;
    for (const Event& ev : r.events)
      if (ev.kind == EventKind::Impact) times.push_back(ev.time_s);
    ASSERT_GE(times.size(), exact.size());
    double error = 0.0;
    for (std::size_t n = 0; n < exact.size(); ++n) error = std::max(error, std::abs(times[n] - exact[n]));
    EXPECT_LT(error, 10 * rtol * T1) << "rtol " << rtol;
    EXPECT_LT(error, previous) << "rtol " << rtol;
    previous = error;
  }
}

// A data logger's Unix-epoch timestamps: the event tolerance is clamped to the spacing of
// doubles at t, so event location terminates (it used to spin forever).
TEST(EventLocation, EpochTimestampsDoNotHang) {
  GroundMotion m;
  m.name = "epoch";
  for (int i = 0; i <= 300; ++i) {
    m.time_s.push_back(1.7e9 + 0.01 * i);
    m.accel_h_mps2.push_back(0.5 * kG * std::sin(2 * std::numbers::pi * 2.0 * 0.01 * i));
  }
  testing::Scene s{block(0.1, 0.4), {0.7, 0.6, std::nullopt}, m, true, "epoch"};
  SimulationOptions o;
  o.event_tol_s = 1e-300;
  const auto r = testing::simulate_within(s, o, std::chrono::milliseconds(20000));
  ASSERT_TRUE(r.has_value()) << "still running after 20 s";
  EXPECT_NE(r->termination, Termination::NumericalFailure) << r->message;
  EXPECT_GT(r->impacts, 0);
}

}  // namespace
}  // namespace plinth
