// simulate() with a HistorySink: the rows it streams are the in-memory History's, bit for bit,
// in every mode (rest, slide, rock, slide-rock, flight) and for every channel, and the rest of
// the result is unchanged by streaming.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numbers>
#include <vector>

#include "plinth/solver/simulate.hpp"
#include "scenes.hpp"

namespace plinth {
namespace {

using namespace testing;

class Recorder final : public HistorySink {
 public:
  std::vector<std::string> names;
  std::vector<std::vector<double>> rows;
  int column_calls = 0;
  void columns(const std::vector<std::string>& n) override {
    names = n;
    ++column_calls;
  }
  void row(std::span<const double> values) override { rows.emplace_back(values.begin(), values.end()); }
};

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

SimulationOptions every_channel() {
  SimulationOptions o;
  o.points = {{"top", 0.0, 1.0}};
  o.histories = {{Channel::Theta},        {Channel::ThetaDot},       {Channel::X},
                 {Channel::XDot},         {Channel::Y},              {Channel::YDot},
                 {Channel::Mode},         {Channel::NormalForce},    {Channel::FrictionForce},
                 {Channel::CgAcceleration}, {Channel::PointAcceleration, 0}, {Channel::GroundAcceleration}};
  o.history_dt_s = 0.002;
  o.after_motion_s = 1.0;
  return o;
}

SimulationResult expect_streamed_equals_collected(const RigidBody& body, const Surface& s, const GroundMotion& m,
                                      const SimulationOptions& o) {
  const SimulationResult whole = simulate(body, s, m, o);
  Recorder sink;
  const SimulationResult streamed = simulate(body, s, m, o, sink);
  EXPECT_EQ(sink.column_calls, 1);
  EXPECT_EQ(sink.names, whole.history.names);
  EXPECT_TRUE(streamed.history.names.empty());  // the sink took them
  EXPECT_FALSE(whole.history.columns.empty());
  EXPECT_EQ(sink.rows.size(), whole.history.columns.front().size());
  for (std::size_t r = 0; r < sink.rows.size(); ++r) {
    EXPECT_EQ(sink.rows[r].size(), whole.history.columns.size());
    for (std::size_t c = 0; c < sink.rows[r].size() && c < whole.history.columns.size(); ++c)
      EXPECT_TRUE(same_bits(sink.rows[r][c], whole.history.columns[c][r])) << "row " << r << " column " << c;
  }
  EXPECT_TRUE(same_bits(streamed.max_abs_theta, whole.max_abs_theta));
  EXPECT_TRUE(same_bits(streamed.energy.balance_error_j, whole.energy.balance_error_j));
  EXPECT_EQ(streamed.impacts, whole.impacts);
  EXPECT_EQ(streamed.tolerances.steps, whole.tolerances.steps);
  return whole;
}

TEST(HistorySink, RowsAreTheInMemoryHistoryBitForBit) {
  // 2 Hz harmonics: a squat block that slides, a slender one that rocks, one that slide-rocks
  // (mu_k > b/h) and a vertical pulse that throws the block into flight.
  const SimulationOptions o = every_channel();
  auto harmonic = [](double a_g) {
    return sampled([a_g](double t) { return a_g * kG * std::sin(2 * std::numbers::pi * 2.0 * t); }, 2.0, 0.01);
  };
  const SimulationResult slide = expect_streamed_equals_collected(block(0.5, 0.5), surface(0.2, 0.2), harmonic(0.4), o);
  EXPECT_GT(slide.time_in_mode.slide, 0.0);
  const SimulationResult rock = expect_streamed_equals_collected(block(0.1, 0.5), surface(0.8, 0.8), harmonic(0.4), o);
  EXPECT_GT(rock.time_in_mode.rock, 0.0);
  // mu_s 0.35 > b/h = 0.33 under 0.6 g with a ramp: slide-rock with impacts (test_regressions).
  const GroundMotion ramped = sampled(
      [](double t) { return 0.6 * kG * std::sin(2 * std::numbers::pi * 2 * t) * std::min(1.0, t / 2); }, 4.0, 0.005);
  const SimulationResult slide_rock =
      expect_streamed_equals_collected(block(0.1, 0.3, 10), surface(0.35, 0.308), ramped, o);
  EXPECT_GT(slide_rock.time_in_mode.slide_rock, 0.0);
  const SimulationResult rest = expect_streamed_equals_collected(block(0.5, 0.5), surface(0.6, 0.6), harmonic(0.1), o);
  EXPECT_GT(rest.time_in_mode.rest, 0.0);
  // Apparent gravity below zero for 0.05 s: flight.
  GroundMotion up = sampled([](double) { return 0.0; }, 1.0, 0.01);
  up.accel_v_mps2.assign(up.time_s.size(), 0.0);
  for (std::size_t i = 10; i < 15; ++i) up.accel_v_mps2[i] = -1.5 * kG;
  const SimulationResult flight = expect_streamed_equals_collected(block(0.2, 0.5), surface(0.6, 0.6), up, o);
  EXPECT_GT(flight.time_in_mode.flight, 0.0);
}

// A record on a late clock (t0 = 2^30 s, so that t0 + k dt is exact for dt = 2^-7) runs from
// its own start: the same result bit for bit as at t0 = 0, with every reported time (history
// rows streamed and in memory, events, first slip and uplift, end) on the record's clock, i.e.
// the t0 = 0 time plus t0 as one rounded addition.
TEST(HistorySink, ALateClockGivesTheSameRunWithTimesOnTheRecordsClock) {
  const double t0 = std::ldexp(1.0, 30), dt = std::ldexp(1.0, -7);
  const GroundMotion at0 =
      sampled([](double t) { return 0.4 * kG * std::sin(2 * std::numbers::pi * 2.0 * t); }, 2.0, dt);
  GroundMotion late = at0;
  for (double& t : late.time_s) t += t0;
  SimulationOptions o = every_channel();
  o.record_events = true;
  const RigidBody body = block(0.1, 0.5);
  const Surface s = surface(0.8, 0.8);
  const SimulationResult a = simulate(body, s, at0, o), b = simulate(body, s, late, o);
  ASSERT_GT(a.impacts, 0);
  EXPECT_TRUE(same_bits(b.max_abs_theta, a.max_abs_theta));
  EXPECT_TRUE(same_bits(b.energy.balance_error_j, a.energy.balance_error_j));
  EXPECT_EQ(b.impacts, a.impacts);
  EXPECT_TRUE(same_bits(b.first_uplift_time_s, a.first_uplift_time_s + t0));
  EXPECT_TRUE(same_bits(b.end_time_s, a.end_time_s + t0));
  ASSERT_EQ(b.events.size(), a.events.size());
  for (std::size_t i = 0; i < a.events.size(); ++i) EXPECT_TRUE(same_bits(b.events[i].time_s, a.events[i].time_s + t0)) << i;
  ASSERT_EQ(b.history.columns.size(), a.history.columns.size());
  for (std::size_t k = 0; k < a.history.columns[0].size(); ++k) {
    EXPECT_TRUE(same_bits(b.history.columns[0][k], a.history.columns[0][k] + t0)) << k;
    for (std::size_t c = 1; c < a.history.columns.size(); ++c)
      EXPECT_TRUE(same_bits(b.history.columns[c][k], a.history.columns[c][k])) << "row " << k << " column " << c;
  }
  expect_streamed_equals_collected(body, s, late, o);  // the sink gets the same times
}

TEST(HistorySink, NothingRequestedNothingSent) {
  Recorder sink;
  const SimulationResult r = simulate(block(0.1, 0.5), surface(0.8, 0.8), still(1.0), {}, sink);
  EXPECT_EQ(sink.column_calls, 0);
  EXPECT_TRUE(sink.rows.empty());
  EXPECT_EQ(r.termination, Termination::EndOfMotion);
}

}  // namespace
}  // namespace plinth
