// GroundMotion: validation messages and the piecewise-linear interpolation rule.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>
#include <string>

#include "plinth/objects/ground_motion.hpp"

namespace plinth {
namespace {

template <class F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "<no exception>";
}

GroundMotion irregular() {
  GroundMotion m;
  m.name = "irregular";
  m.time_s = {0.0, 0.1, 0.35, 0.4, 1.0};
  m.accel_h_mps2 = {0.0, 1.0, -2.0, 0.5, 3.0};
  m.accel_v_mps2 = {1.0, 2.0, 3.0, 4.0, 5.0};
  return m;
}

TEST(GroundMotion, InterpolatesLinearlyAndIsZeroOutside) {
  const GroundMotion m = irregular();
  EXPECT_NO_THROW(validate(m));
  // At samples the value is the sample (exact); between them the straight line.
  for (std::size_t k = 0; k < m.size(); ++k) EXPECT_DOUBLE_EQ(accel_h_at(m, m.time_s[k]), m.accel_h_mps2[k]);
  EXPECT_NEAR(accel_h_at(m, 0.05), 0.5, 1e-15);
  EXPECT_NEAR(accel_h_at(m, 0.225), -0.5, 1e-15);
  EXPECT_NEAR(accel_v_at(m, 0.7), 4.5, 1e-15);
  EXPECT_EQ(accel_h_at(m, -1e-9), 0.0);
  EXPECT_EQ(accel_h_at(m, 1.0 + 1e-9), 0.0);
  EXPECT_EQ(accel_h_at(m, std::nan("")), 0.0);
  GroundMotion h_only = m;
  h_only.accel_v_mps2.clear();
  EXPECT_FALSE(h_only.has_vertical());
  EXPECT_EQ(accel_v_at(h_only, 0.5), 0.0);
}

TEST(GroundMotion, BinarySearchAgreesWithLinearScan) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> step(1e-4, 0.05), value(-5.0, 5.0);
  GroundMotion m;
  double t = 0.3;
  for (int k = 0; k < 500; ++k) {
    m.time_s.push_back(t);
    m.accel_h_mps2.push_back(value(rng));
    t += step(rng);
  }
  validate(m);
  std::uniform_real_distribution<double> query(0.0, t + 0.1);
  for (int q = 0; q < 2000; ++q) {
    const double tq = query(rng);
    double expected = 0.0;
    for (std::size_t k = 0; k + 1 < m.size(); ++k) {
      if (tq >= m.time_s[k] && tq <= m.time_s[k + 1]) {
        const double w = (tq - m.time_s[k]) / (m.time_s[k + 1] - m.time_s[k]);
        expected = m.accel_h_mps2[k] + w * (m.accel_h_mps2[k + 1] - m.accel_h_mps2[k]);
        break;
      }
    }
    EXPECT_NEAR(accel_h_at(m, tq), expected, 1e-12) << tq;  // same formula, rounding only
  }
}

TEST(GroundMotion, UniformMotionAndScaling) {
  const GroundMotion m = make_uniform_motion("u", 0.01, {1.0, 2.0, 3.0}, {0.5, 0.5, 0.5}, 2.0);
  ASSERT_EQ(m.size(), 3u);
  EXPECT_DOUBLE_EQ(m.start_time(), 2.0);
  EXPECT_DOUBLE_EQ(m.end_time(), 2.02);
  const GroundMotion s = scaled(m, -2.0);
  EXPECT_EQ(s.accel_h_mps2, (std::vector<double>{-2.0, -4.0, -6.0}));
  EXPECT_EQ(s.accel_v_mps2, (std::vector<double>{-1.0, -1.0, -1.0}));
  EXPECT_EQ(s.time_s, m.time_s);
  EXPECT_NE(error_of([] { make_uniform_motion("u", 0.0, {1.0, 2.0}); }).find("dt_s"), std::string::npos);
  EXPECT_NE(error_of([] { make_uniform_motion("u", 0.01, {1.0}); }).find("at least 2"), std::string::npos);
}

TEST(GroundMotion, ValidationFindsABadSampleAnywhereInALongRecord) {
  // validate() first runs one vectorised pass and names the sample only when it fails; a bad
  // value at any position (vector lanes, the loop's remainder, the ends) must be caught.
  const std::size_t n = 1001;
  GroundMotion good{"long", {}, {}, {}};
  for (std::size_t i = 0; i < n; ++i) {
    good.time_s.push_back(0.01 * static_cast<double>(i));
    good.accel_h_mps2.push_back(std::sin(0.1 * static_cast<double>(i)));
    good.accel_v_mps2.push_back(0.5 * std::cos(0.1 * static_cast<double>(i)));
  }
  EXPECT_NO_THROW(validate(good));
  for (std::size_t i : {std::size_t{0}, std::size_t{1}, std::size_t{2}, std::size_t{3}, std::size_t{500},
                        std::size_t{501}, n - 2, n - 1}) {
    for (double bad : {std::nan(""), HUGE_VAL, -HUGE_VAL}) {
      for (int field = 0; field < 3; ++field) {
        GroundMotion m = good;
        std::vector<double>& v = field == 0 ? m.time_s : (field == 1 ? m.accel_h_mps2 : m.accel_v_mps2);
        v[i] = bad;
        const char* name = field == 0 ? "time_s[" : (field == 1 ? "accel_h_mps2[" : "accel_v_mps2[");
        const std::string message = error_of([&] { validate(m); });
        EXPECT_NE(message.find(name + std::to_string(i) + "]"), std::string::npos) << message;
      }
    }
    if (i == 0) continue;
    GroundMotion m = good;
    m.time_s[i] = m.time_s[i - 1];
    EXPECT_NE(error_of([&] { validate(m); }).find("duplicates"), std::string::npos) << "i = " << i;
  }
}

TEST(GroundMotion, ValidationNamesSampleIndices) {
  GroundMotion m = irregular();
  m.accel_h_mps2[3] = std::nan("");
  EXPECT_NE(error_of([&] { validate(m); }).find("accel_h_mps2[3]"), std::string::npos);
  m = irregular();
  m.accel_v_mps2[2] = INFINITY;
  EXPECT_NE(error_of([&] { validate(m); }).find("accel_v_mps2[2]"), std::string::npos);
  m = irregular();
  m.time_s[3] = m.time_s[2];
  const std::string dup = error_of([&] { validate(m); });
  EXPECT_NE(dup.find("time_s[3]"), std::string::npos) << dup;
  EXPECT_NE(dup.find("duplicates time_s[2]"), std::string::npos) << dup;
  m = irregular();
  m.time_s[4] = 0.2;
  EXPECT_NE(error_of([&] { validate(m); }).find("time_s[4] = 0.2 is before time_s[3]"), std::string::npos);
  m = irregular();
  m.accel_h_mps2.pop_back();
  EXPECT_NE(error_of([&] { validate(m); }).find("accel_h_mps2 has 4 samples but time_s has 5"), std::string::npos);
  m = irregular();
  m.accel_v_mps2.pop_back();
  EXPECT_NE(error_of([&] { validate(m); }).find("accel_v_mps2 has 4"), std::string::npos);
  m = GroundMotion{};
  EXPECT_NE(error_of([&] { validate(m); }).find("0 sample(s)"), std::string::npos);
}

}  // namespace
}  // namespace plinth
