// Free rocking of a uniform block released from a tilt, no ground motion: closed forms of
// Housner (1963) for the nonlinear and the linearised model.
#include <gtest/gtest.h>

#include <cmath>

#include "closed_forms.hpp"
#include "scenes.hpp"

namespace plinth {
namespace {

using testing::block;
using testing::still;

using testing::quarter_time;

struct Impact {
  double t, omega_after;
};

std::vector<Impact> impacts_of(const SimulationResult& r) {
  std::vector<Impact> out;
  for (const Event& e : r.events)
    if (e.kind == EventKind::Impact) out.push_back({e.time_s, e.state.theta_dot});
  return out;
}

TEST(FreeRocking, ImpactTimesMatchExactQuadratureAndVelocityScalesByE) {
  const RigidBody body = block(0.1, 0.3);
  const double alpha = corner_alpha(body, Corner::Right);
  const double p = frequency_parameter(body, Corner::Right);
  const double e = 0.9;
  const double theta0 = 0.6 * alpha;
  SimulationOptions o;
  o.initial.theta = theta0;
  o.record_events = true;
  o.rtol = 1e-11;
  o.atol = 1e-13;
  o.after_motion_s = 0.0;
  const SimulationResult r = simulate(body, {0.8, 0.8, e}, still(3.0), o);
  const auto imp = impacts_of(r);
  ASSERT_GE(imp.size(), 6u);

  // First impact: a quarter cycle from rest at theta0.
  EXPECT_NEAR(imp[0].t, quarter_time(alpha, p, theta0), 1e-8);
  // Energy before the first impact: theta'^2 / 2 = p^2 (cos(alpha - theta0) - cos alpha).
  const double omega0 = p * std::sqrt(2 * (std::cos(alpha - theta0) - std::cos(alpha)));
  EXPECT_NEAR(std::abs(imp[0].omega_after), e * omega0, 1e-8 * omega0);
  for (std::size_t n = 1; n < 6; ++n) {
    // Between impacts energy is conserved, so each impact multiplies |theta'| by e, i.e. the
    // amplitudes follow cos(alpha - th_{n+1}) - cos(alpha) = e^2 (cos(alpha - th_n) - cos(alpha)).
    const double w = std::abs(imp[n - 1].omega_after);
    EXPECT_NEAR(std::abs(imp[n].omega_after), e * w, 1e-8 * w) << "impact " << n;
    EXPECT_LT(imp[n].omega_after * imp[n - 1].omega_after, 0.0) << "alternating corners";
    // Half cycle between impacts from the lobe amplitude of the energy relation.
    const double theta_max = alpha - std::acos(std::cos(alpha) + w * w / (2 * p * p));
    EXPECT_NEAR(imp[n].t - imp[n - 1].t, 2 * quarter_time(alpha, p, theta_max), 1e-8) << "impact " << n;
  }
  EXPECT_NEAR(r.max_abs_theta, theta0, 1e-15);
  // The energy report closes: impacts dissipate what the block had.
  EXPECT_NEAR(r.energy.balance_error_j, 0.0, 1e-8 * r.energy.initial_j);
}

TEST(FreeRocking, LobeAmplitudesFollowTheEnergyRelation) {
  const RigidBody body = block(0.15, 0.5);
  const double alpha = corner_alpha(body, Corner::Right);
  const double e = housner_restitution(body, Corner::Right);
  SimulationOptions o;
  o.initial.theta = -0.8 * alpha;
  o.rtol = 1e-11;
  o.atol = 1e-13;
  o.histories = {{Channel::Theta}};
  o.history_dt_s = 2e-5;
  o.after_motion_s = 0.0;
  const SimulationResult r = simulate(body, testing::surface(0.8, 0.8), still(6.0), o);
  const auto& t = r.history.columns[0];
  const auto& th = r.history.columns[1];
  // Lobe peaks: max |theta| between sign changes.
  std::vector<double> peaks;
  double peak = 0.0;
  for (std::size_t i = 1; i < th.size(); ++i) {
    if (th[i] * th[i - 1] < 0.0) {
      peaks.push_back(peak);
      peak = 0.0;
    }
    peak = std::max(peak, std::abs(th[i]));
  }
  ASSERT_GE(peaks.size(), 5u);
  (void)t;
  for (std::size_t n = 0; n + 1 < 5; ++n) {
    const double lhs = std::cos(alpha - peaks[n + 1]) - std::cos(alpha);
    const double rhs = e * e * (std::cos(alpha - peaks[n]) - std::cos(alpha));
    // The sampled peak misses the true one by theta'' (dt/2)^2 / 2 ~ 1e-9 rad at most.
    EXPECT_NEAR(lhs, rhs, 2e-9) << "lobe " << n;
  }
}

TEST(FreeRocking, LinearisedSolutionIsCosh) {
  const RigidBody body = block(0.05, 0.5);
  const double alpha = corner_alpha(body, Corner::Right);
  const double p = frequency_parameter(body, Corner::Right);
  const double theta0 = 0.5 * alpha;
  SimulationOptions o;
  o.rocking = RockingModel::Linearized;
  o.initial.theta = theta0;
  o.rtol = 1e-12;
  o.atol = 1e-14;
  o.histories = {{Channel::Theta}};
  o.history_dt_s = 1e-3;
  o.record_events = true;
  const SimulationResult r = simulate(body, {0.8, 0.8, 0.9}, still(2.0), o);
  const double t1 = std::acosh(alpha / (alpha - theta0)) / p;
  for (std::size_t i = 0; i < r.history.columns[0].size(); ++i) {
    const double t = r.history.columns[0][i];
    if (t >= t1) break;
    EXPECT_NEAR(r.history.columns[1][i], alpha - (alpha - theta0) * std::cosh(p * t), 1e-11) << "t=" << t;
  }
  ASSERT_FALSE(r.events.empty());
  const auto imp = impacts_of(r);
  ASSERT_FALSE(imp.empty());
  EXPECT_NEAR(imp[0].t, t1, 1e-9);
}

// Linearised free rocking ends at the accumulation point of its impact sequence:
// t_inf = t1 + sum_n (2/p) atanh(e^n w1 / (p alpha)), w1 = p sqrt(alpha^2 - (alpha - theta0)^2).
double accumulation_time(double alpha, double p, double e, double theta0) {
  const double t1 = std::acosh(alpha / (alpha - theta0)) / p;
  const double w1 = p * std::sqrt(alpha * alpha - (alpha - theta0) * (alpha - theta0));
  double sum = t1, w = w1;
  for (int n = 0; n < 1000000; ++n) {
    w *= e;
    const double dt = 2 / p * std::atanh(w / (p * alpha));
    sum += dt;
    if (dt < 1e-18) break;
  }
  return sum;
}

class ZenoTest : public ::testing::TestWithParam<double> {};

TEST_P(ZenoTest, RestsAtTheAccumulationTimeWithBoundedEvents) {
  const double e = GetParam();
  const RigidBody body = block(0.05, 0.4);
  const double alpha = corner_alpha(body, Corner::Right);
  const double p = frequency_parameter(body, Corner::Right);
  const double theta0 = 0.5 * alpha;
  const double t_inf = accumulation_time(alpha, p, e, theta0);
  SimulationOptions o;
  o.rocking = RockingModel::Linearized;
  o.initial.theta = theta0;
  o.rtol = 1e-10;
  o.atol = 1e-14;
  o.record_events = true;
  // mu_s 3: the sticking rule's impulse needs (1 - e) / ((1 + e) b/h) = 2.7 at e = 0.5; with less
  // friction the new pivot slips at each impact and the ratio of the lobes is no longer e.
  const SimulationResult r = simulate(body, {3.0, 3.0, e}, still(t_inf + 5.0), o);
  ASSERT_EQ(r.termination, Termination::EndOfMotion) << r.message;
  double t_rest = NAN;
  for (const Event& ev : r.events)
    if (ev.kind == EventKind::ZenoRest) t_rest = ev.time_s;
  ASSERT_FALSE(std::isnan(t_rest));
  // The analytic tail is below the Zeno threshold; the simulated part carries the error of
  // locating each impact to event_tol (it perturbs each lobe's velocity by theta'' event_tol),
  // which accumulates over the ~ln(...)/(1 - e) impacts: 1e-6 relative covers e = 0.999.
  EXPECT_NEAR(t_rest, t_inf, 1e-6 * std::max(1.0, t_inf)) << "e = " << e;
  // Impacts until the tail is shorter than the Zeno threshold (zeno_tail_s, or the resolvable
  // limit 20 event_tol / (1 - e)^2): e^n w1 = threshold p^2 alpha (1 - e) / 2.
  const double w1 = p * std::sqrt(alpha * alpha - (alpha - theta0) * (alpha - theta0));
  const double threshold = std::max(o.zeno_tail_s, 20 * effective_event_tol(o) / ((1 - e) * (1 - e)));
  const double n_bound = std::log(threshold * p * p * alpha * (1 - e) / (2 * w1)) / std::log(e) + 3;
  EXPECT_LE(r.impacts, 1.01 * n_bound);  // 1 %: the same perturbations shift the count slightly
  EXPECT_EQ(r.final_mode, Mode::Rest);
  EXPECT_EQ(r.final_state.theta, 0.0);
}

INSTANTIATE_TEST_SUITE_P(RestitutionRange, ZenoTest, ::testing::Values(0.5, 0.7, 0.9, 0.95, 0.99, 0.999));

}  // namespace
}  // namespace plinth
