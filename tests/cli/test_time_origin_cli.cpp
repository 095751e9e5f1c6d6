// Property test over the time origin and the sample interval, through the binary:
// a record shifted to a late clock (data-logger Unix time, up to t0 = 1e9 s) or sampled at
// anything from 1e-4 s to 1 s gives the result it gives at t0 = 0, and no run hangs (each has
// a wall-clock limit; a hang is a failed test, not a stalled CI job).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include <nlohmann/json.hpp>

#include "cli_helpers.hpp"

namespace plinth::testing {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// `plinth simulate` of `spec` under a 60 s limit (SIGKILL: code -1).
RunResult simulate_limited(const json& spec) {
  TempDir dir;
  const fs::path file = dir.write("s.json", spec.dump());
  return run_shell("timeout -s KILL 60 " + quote(PLINTH_BINARY) + " simulate " + quote(file.string()));
}

// An inline record of `dt` samples from `t0`, in g: piecewise-linear noise (peak `pga_g`,
// seeded) at least 2 s and 20 samples long, or (noise = false) one sine cycle of period
// max(1 s, 20 dt) and amplitude pga_g, then rest for two periods.
json record_spec(double width, double height, double mu_s, double pga_g, double dt, double t0, unsigned seed, bool noise) {
  std::vector<double> a;
  if (noise) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(-1, 1);
    a.assign(static_cast<std::size_t>(std::max(20.0, std::ceil(2.0 / dt))), 0.0);
    for (std::size_t k = 1; k + 1 < a.size(); ++k) a[k] = pga_g * u(rng);  // starts and ends at rest
  } else {
    const double period = std::max(1.0, 20 * dt);
    const auto n = static_cast<std::size_t>(std::llround(3 * period / dt)) + 1;
    for (std::size_t k = 0; k < n; ++k) {
      const double t = static_cast<double>(k) * dt;
      a.push_back(t < period ? pga_g * std::sin(2 * std::numbers::pi * t / period) : 0.0);
    }
  }
  return {{"object", {{"shape", "block"}, {"width", width}, {"height", height}, {"mass", 10}}},
          {"surface", {{"mu_s", mu_s}}},
          {"motion", {{"type", "inline"}, {"dt", dt}, {"start", t0}, {"accel", a}, {"units", "g"}}},
          {"options", {{"after_motion", 3}}}};
}

double ulp(double t) { return std::nextafter(t, 2 * t + 1) - t; }

// The run at t0 = 0 against the run at t0, both must end (no hang) with exit 0; the peaks to
// `rel`, the counts and modes exactly, the first uplift / slip times (on the record's clock)
// to `time_tol` after subtracting t0.
void expect_same(const json& spec0, const json& spec1, double t0, double rel, double time_tol, const std::string& what) {
  const RunResult r0 = simulate_limited(spec0), r1 = simulate_limited(spec1);
  ASSERT_EQ(r0.code, 0) << what << ": " << r0.err;
  ASSERT_EQ(r1.code, 0) << what << " (a hang is code -1): " << r1.err;
  const json at0 = json::parse(r0.out), shifted = json::parse(r1.out);
  for (const char* key : {"max_theta_over_alpha", "max_abs_slide"}) {
    const double a = at0[key].get<double>(), b = shifted[key].get<double>();
    EXPECT_NEAR(b, a, rel * std::abs(a)) << key << " " << what;
  }
  const double slide = at0["max_abs_slide"].get<double>();
  EXPECT_NEAR(shifted["residual_slide"].get<double>(), at0["residual_slide"].get<double>(), rel * slide) << what;
  for (const char* key : {"impacts", "first_mode", "overturned", "termination"}) {
    EXPECT_EQ(shifted[key], at0[key]) << key << " " << what;
  }
  for (const char* key : {"first_uplift_time", "first_slip_time"}) {
    if (at0[key].is_null()) {
      EXPECT_TRUE(shifted[key].is_null()) << key << " " << what;
    } else {
      EXPECT_NEAR(shifted[key].get<double>() - t0, at0[key].get<double>(), time_tol) << key << " " << what;
    }
  }
}

// The solver runs a record from its own start (simulate() shifts a late clock to 0), so an
// exactly shifted record gives bit-identical peaks; only the reported times, put back on the
// record's clock, round at ulp(t0) (1.2e-7 s at 1e9). Before that shift the solver carried
// absolute time and the peaks moved: 1.5e-5 relative at t0 = 1e9, 2e-8 at 1e6, 7e-12 at 1e3.

TEST(TimeOrigin, ExactlyShiftedRecordsGiveTheSameResultAtAnyClockWithinItsRounding) {
  // dt = 2^-m (1 s .. 1.2e-4 s) and a whole-second t0 <= 1e9 < 2^30: every sample time
  // t0 + k dt needs at most 30 + 13 < 53 bits, so the shifted record is the same record
  // exactly; what remains is the solver's own arithmetic on the late clock.
  std::mt19937 rng(2020);
  std::uniform_int_distribution<int> power(0, 13);
  std::uniform_int_distribution<long> clock(1, 1'000'000'000);
  for (int draw = 0; draw < 8; ++draw) {
    const double dt = std::ldexp(1.0, -power(rng));
    const double t0 = draw == 0 ? 1e9 : draw == 1 ? 1e3 : draw == 2 ? 1e6 : static_cast<double>(clock(rng));
    const std::string at = " dt " + std::to_string(dt) + " t0 " + std::to_string(t0);
    const double rel = 0.0, time_tol = ulp(t0);
    // Rocking (64 impacts, no overturning) under a 0.36 g sine cycle on b/h = 1/3.
    expect_same(record_spec(0.2, 0.6, 0.8, 0.36, dt, 0, 0, false), record_spec(0.2, 0.6, 0.8, 0.36, dt, t0, 0, false), t0,
                rel, time_tol, "rocking pulse" + at);
    // Sliding only (b/h = 2, mu_s 0.2) under 0.4 g noise.
    expect_same(record_spec(0.6, 0.3, 0.2, 0.4, dt, 0, draw, true), record_spec(0.6, 0.3, 0.2, 0.4, dt, t0, draw, true), t0,
                rel, time_tol, "sliding noise" + at);
  }
}

TEST(TimeOrigin, AnySampleIntervalOnALateClockMovesTheSlideOnlyByTheClocksRounding) {
  // dt log-uniform in [1e-4, 1] s, t0 = 1e9 s (a data logger's Unix time). The sample times
  // t0 + k dt are now rounded, to ulp(1e9)/2 = 6e-8 s: the forcing moves by at most its
  // slope x 6e-8 s, a relative ulp(t0) / (2 dt) of the noise per sample. The slide is
  // Lipschitz in the forcing: 2 ulp(t0) / dt, plus 1e-9 for the integrator's rounding paths, is
  // stated. Rocking under noise is chaotic (the impacts amplify any change) and is left to the
  // exact-shift test's pulse.
  std::mt19937 rng(1633);
  std::uniform_real_distribution<double> decade(-4, 0);
  const double t0 = 1e9;
  for (int draw = 0; draw < 6; ++draw) {
    const double dt = std::pow(10.0, decade(rng));
    expect_same(record_spec(0.6, 0.3, 0.2, 0.4, dt, 0, draw, true), record_spec(0.6, 0.3, 0.2, 0.4, dt, t0, draw, true), t0,
                1e-9 + 2 * ulp(t0) / dt, 1e-6 + 8 * ulp(t0), "sliding noise dt " + std::to_string(dt));
  }
}

// Small rocking chatter under noise on a Unix-epoch clock: while the solver carried absolute
// time this ended in "step size underflow in mode rock at t = 1000000000.0004 s" (termination
// numerical_failure, exit 0), where the same record at t0 = 0 ends normally after ~3800 impacts.
TEST(TimeOrigin, RockingChatterUnderNoiseOnAUnixEpochClockEndsNormally) {
  for (double dt : {std::ldexp(1.0, -13), std::ldexp(1.0, -8)}) {
    const RunResult r = simulate_limited(record_spec(0.2, 0.6, 0.8, 0.45, dt, 1e9, 5, true));
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(json::parse(r.out)["termination"], "numerical_failure") << "dt " << dt;
  }
}

}  // namespace
}  // namespace plinth::testing
