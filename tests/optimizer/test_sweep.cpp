// The pure parts of sweeps and fragility: grid numbering, shards, the deterministic pool, the
// lognormal MLE, and a fragility analysis whose answer is known exactly (Housner's
// rectangular pulse).
#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <random>
#include <set>
#include <stdexcept>

#include "plinth/optimizer/sweep.hpp"

namespace plinth {
namespace {

constexpr double kG = kStandardGravity;

TEST(SweepGrid, ValuesHitTheEndsExactly) {
  const auto lin = grid_values(0.1, 0.6, 26);
  ASSERT_EQ(lin.size(), 26u);
  EXPECT_EQ(lin.front(), 0.1);
  EXPECT_EQ(lin.back(), 0.6);
  EXPECT_NEAR(lin[1] - lin[0], 0.02, 1e-15);
  const auto lg = grid_values(0.01, 10.0, 4, Spacing::Log);
  EXPECT_EQ(lg.front(), 0.01);
  EXPECT_EQ(lg.back(), 10.0);
  EXPECT_NEAR(lg[1], 0.1, 1e-15);
  EXPECT_NEAR(lg[2], 1.0, 1e-14);
  EXPECT_EQ(grid_values(3.0, 5.0, 1), std::vector<double>{3.0});
  EXPECT_THROW(grid_values(0.1, 0.6, 0), std::invalid_argument);
  EXPECT_THROW(grid_values(0.0, 1.0, 3, Spacing::Log), std::invalid_argument);
}

TEST(SweepGrid, PointNumberingIsRowMajorAndBijective) {
  const std::vector<std::size_t> sizes{3, 4, 2};
  ASSERT_EQ(grid_size(sizes), 24u);
  EXPECT_EQ(grid_point(0, sizes), (std::vector<std::size_t>{0, 0, 0}));
  EXPECT_EQ(grid_point(1, sizes), (std::vector<std::size_t>{0, 0, 1}));  // last axis fastest
  EXPECT_EQ(grid_point(23, sizes), (std::vector<std::size_t>{2, 3, 1}));
  std::set<std::vector<std::size_t>> seen;
  for (std::size_t i = 0; i < 24; ++i) seen.insert(grid_point(i, sizes));
  EXPECT_EQ(seen.size(), 24u);
  EXPECT_THROW(grid_size({3, 0}), std::invalid_argument);
  EXPECT_THROW(grid_size({std::size_t{1} << 30, std::size_t{1} << 30}), std::invalid_argument);
}

TEST(SweepShards, PartitionEveryPointExactlyOnce) {
  for (int n : {1, 2, 3, 7}) {
    std::vector<int> owners(50, 0);
    for (int i = 0; i < n; ++i)
      for (std::size_t p = 0; p < owners.size(); ++p) owners[p] += in_shard(p, Shard{i, n});
    EXPECT_TRUE(std::all_of(owners.begin(), owners.end(), [](int c) { return c == 1; })) << n;
  }
  EXPECT_THROW(validate(Shard{2, 2}), std::invalid_argument);
  EXPECT_THROW(validate(Shard{0, 0}), std::invalid_argument);
}

TEST(SweepPool, ResultsDoNotDependOnTheThreadCount) {
  auto run = [](int threads) {
    std::vector<double> out(1000);
    std::vector<std::size_t> order;
    parallel_for(out.size(), ParallelOptions{threads}, [&](std::size_t i) { out[i] = std::sin(double(i)) * i; },
                 [&](std::size_t i) { order.push_back(i); });
    std::sort(order.begin(), order.end());
    for (std::size_t i = 0; i < order.size(); ++i) EXPECT_EQ(order[i], i);  // done() once per task
    return out;
  };
  const auto one = run(1);
  EXPECT_EQ(one, run(2));
  EXPECT_EQ(one, run(4));
}

TEST(SweepPool, FirstExceptionStopsAndIsRethrown) {
  std::atomic<int> ran{0};
  // Each task takes 0.1 ms, so the 10000 would take 0.5 s per thread: once task 10 throws, the
  // pool must stop well before (trivial tasks let the other thread finish them all first, as
  // happened under ASan).
  EXPECT_THROW(parallel_for(10000, ParallelOptions{2},
                            [&](std::size_t i) {
                              ++ran;
                              if (i == 10) throw std::runtime_error("boom");
                              std::this_thread::sleep_for(std::chrono::microseconds(100));
                            }),
               std::runtime_error);
  EXPECT_LT(ran.load(), 5000);  // stopped handing out tasks
}

// ---- MLE ---------------------------------------------------------------------------------

TEST(FragilityFit, RecoversMedianAndBetaFromExpectedCounts) {
  // Counts equal to n Phi(ln(x/theta)/beta) rounded: with n = 1e6 the rounding moves the
  // estimate by O(1e-6 / sqrt(levels)); 1e-4 relative is far above that and far below any bug.
  const double theta = 0.35, beta = 0.45;
  std::vector<double> levels;
  std::vector<int> trials, exceed;
  for (double x = 0.1; x <= 1.2; x += 0.1) {
    levels.push_back(x);
    trials.push_back(1000000);
    exceed.push_back(static_cast<int>(std::lround(1e6 * lognormal_fragility(x, theta, beta))));
  }
  const FragilityFit f = fit_lognormal_fragility(levels, trials, exceed);
  ASSERT_EQ(f.status, FitStatus::Converged) << f.message;
  EXPECT_NEAR(f.median / theta, 1.0, 1e-4);
  EXPECT_NEAR(f.beta / beta, 1.0, 1e-4);
  EXPECT_LT(f.median_lo, f.median);
  EXPECT_GT(f.median_hi, f.median);
}

TEST(FragilityFit, SyntheticLognormalCapacitiesWithinTheirStandardError) {
  // 400 "records" with lognormal capacities (fixed seed), exceedance iff capacity <= level:
  // the MLE must land within 4 standard errors (from its own observed information) of the
  // truth, and the standard error must be near the asymptotic beta / sqrt(n)-type size.
  const double theta = 0.8, beta = 0.3;
  std::mt19937_64 rng(12345);
  std::normal_distribution<double> z(0.0, 1.0);
  std::vector<double> capacity(400);
  for (double& c : capacity) c = theta * std::exp(beta * z(rng));
  std::vector<double> levels;
  std::vector<int> trials, exceed;
  for (double x = 0.4; x <= 1.6; x += 0.1) {
    levels.push_back(x);
    trials.push_back(400);
    exceed.push_back(static_cast<int>(std::count_if(capacity.begin(), capacity.end(), [&](double c) { return c <= x; })));
  }
  const FragilityFit f = fit_lognormal_fragility(levels, trials, exceed);
  ASSERT_EQ(f.status, FitStatus::Converged) << f.message;
  EXPECT_LT(std::abs(std::log(f.median / theta)), 4 * f.ln_median_se);
  EXPECT_LT(std::abs(f.beta - beta), 4 * f.beta_se);
  EXPECT_GT(f.ln_median_se, 0.002);
  EXPECT_LT(f.ln_median_se, 0.05);
}

TEST(FragilityFit, NonIdentifiableDataAreReportedNotFitted) {
  const std::vector<double> x{0.1, 0.2, 0.3, 0.4};
  const std::vector<int> n{10, 10, 10, 10};
  EXPECT_EQ(fit_lognormal_fragility(x, n, {0, 0, 0, 0}).status, FitStatus::NoExceedance);
  EXPECT_EQ(fit_lognormal_fragility(x, n, {10, 10, 10, 10}).status, FitStatus::AllExceed);
  const FragilityFit step = fit_lognormal_fragility(x, n, {0, 0, 10, 10});
  EXPECT_EQ(step.status, FitStatus::Separated);
  EXPECT_NEAR(step.median, std::sqrt(0.2 * 0.3), 1e-12);  // geometric midpoint of the step
  EXPECT_EQ(fit_lognormal_fragility(x, n, {0, 4, 10, 10}).status, FitStatus::Separated);  // quasi-separation
  EXPECT_THROW(fit_lognormal_fragility(x, n, {0, 11, 0, 0}), std::invalid_argument);
  EXPECT_THROW(fit_lognormal_fragility({0.0}, {1}, {0}), std::invalid_argument);
}

TEST(FragilityFit, NormalQuantileInvertsTheCdf) {
  EXPECT_NEAR(standard_normal_quantile(0.975), 1.959963984540054, 1e-12);
  for (double p : {1e-10, 0.01, 0.3, 0.5, 0.9, 1 - 1e-10}) EXPECT_NEAR(standard_normal_cdf(standard_normal_quantile(p)), p, 1e-14 + 1e-9 * p);
}

// ---- fragility analysis ------------------------------------------------------------------

// Rectangular pulses of amplitude 1 m/s^2 and several durations td, each scaled to the PGA
// levels. Linearised rocking (Housner 1963): it overturns iff A >= g alpha / (1 - exp(-p td)),
// so the overturning fraction at each level is known exactly. tests/solver/test_pulses.cpp
// checks the threshold to 1e-5; the levels here keep >= 2 % from every threshold.
TEST(FragilityAnalysis, HousnerRectangularPulsesGiveTheExactExceedanceFractions) {
  const RigidBody body = make_body({0.2, 2.0, 1.0});  // b = 0.1, h = 1
  const double alpha = corner_alpha(body, Corner::Right), p = frequency_parameter(body, Corner::Right);
  const std::vector<double> ptd{0.4, 0.7, 1.0, 1.5, 2.0, 3.0};
  std::vector<GroundMotion> records;
  std::vector<double> thresholds;
  for (double x : ptd) {
    const double td = x / p;
    records.push_back(GroundMotion{"rect", {0.0, td, td + 1e-9, td + 1.0}, {1.0, 1.0, 0.0, 0.0}, {}});
    thresholds.push_back(kG * alpha / (1.0 - std::exp(-x)));
  }
  SimulationOptions sim;
  sim.rocking = RockingModel::Linearized;
  sim.after_motion_s = 10.0;
  FragilityOptions o;
  for (double beta : {0.95, 1.02, 1.1, 1.2, 1.4, 1.8, 2.5, 3.5}) o.levels.push_back(beta * kG * alpha);
  o.limit_states = {{"uplift", LimitKind::Uplift, 0.0}, {"overturn", LimitKind::Overturn, 0.0},
                    {"theta_half", LimitKind::ThetaOverAlpha, 0.5}};
  o.parallel.threads = 2;
  const FragilityResult r = fragility_analysis(body, Surface{2.0, 2.0, 0.9}, records, sim, o);
  ASSERT_EQ(r.exceed_count.size(), 3u);
  for (std::size_t l = 0; l < o.levels.size(); ++l) {
    const int expected = static_cast<int>(
        std::count_if(thresholds.begin(), thresholds.end(), [&](double t) { return t <= o.levels[l]; }));
    EXPECT_EQ(r.exceed_count[1][l], expected) << "level " << o.levels[l] / (kG * alpha) << " g alpha";
    // Uplift needs A > g tan(alpha) = 1.0033 g alpha: none at 0.95, all from 1.02.
    EXPECT_EQ(r.exceed_count[0][l], l == 0 ? 0 : 6) << l;
    EXPECT_GE(r.exceed_count[2][l], r.exceed_count[1][l]);  // overturning implies theta/alpha > 0.5
  }
  EXPECT_EQ(r.fits[1].status, FitStatus::Converged);
  EXPECT_GT(r.fits[1].median, thresholds.back());   // between the smallest and largest threshold
  EXPECT_LT(r.fits[1].median, thresholds.front());
  EXPECT_EQ(r.fits[0].status, FitStatus::Separated);  // uplift is a clean step between 0.95 and 1.02
  // Scale factors: the PGA of every record is 1 m/s^2.
  EXPECT_DOUBLE_EQ(r.runs[3][2].scale, o.levels[3]);
}

TEST(FragilityAnalysis, BootstrapIsReproducibleAndBracketsTheEstimate) {
  const RigidBody body = make_body({0.2, 2.0, 1.0});
  const double alpha = corner_alpha(body, Corner::Right), p = frequency_parameter(body, Corner::Right);
  std::vector<GroundMotion> records;
  for (double x : {0.4, 0.55, 0.7, 0.85, 1.0, 1.25, 1.5, 2.0, 2.5, 3.0}) {
    const double td = x / p;
    records.push_back(GroundMotion{"rect", {0.0, td, td + 1e-9, td + 1.0}, {1.0, 1.0, 0.0, 0.0}, {}});
  }
  SimulationOptions sim;
  sim.rocking = RockingModel::Linearized;
  sim.after_motion_s = 10.0;
  FragilityOptions o;
  for (double beta : {1.1, 1.3, 1.6, 2.0, 2.6, 3.5}) o.levels.push_back(beta * kG * alpha);
  o.limit_states = {{"overturn", LimitKind::Overturn, 0.0}};
  o.bootstrap_samples = 100;
  o.bootstrap_seed = 7;
  const FragilityResult a = fragility_analysis(body, Surface{2.0, 2.0, 0.9}, records, sim, o);
  o.parallel.threads = 1;
  const FragilityResult b = fragility_analysis(body, Surface{2.0, 2.0, 0.9}, records, sim, o);
  ASSERT_EQ(a.fits[0].status, FitStatus::Converged) << a.fits[0].message;
  EXPECT_EQ(a.fits[0].interval_method, "bootstrap");
  EXPECT_EQ(a.fits[0].median_lo, b.fits[0].median_lo);  // same seed, any thread count
  EXPECT_EQ(a.fits[0].beta_hi, b.fits[0].beta_hi);
  EXPECT_LT(a.fits[0].median_lo, a.fits[0].median);
  EXPECT_GT(a.fits[0].median_hi, a.fits[0].median);
}

TEST(FragilityAnalysis, RejectsRecordsThatCannotBeScaled) {
  const std::vector<GroundMotion> still{GroundMotion{"still", {0.0, 1.0}, {0.0, 0.0}, {}}};
  FragilityOptions o;
  o.levels = {1.0};
  o.limit_states = {{"overturn", LimitKind::Overturn, 0.0}};
  EXPECT_THROW(fragility_analysis(make_body({0.2, 0.6, 1.0}), Surface{0.5, std::nullopt, std::nullopt}, still, {}, o), std::invalid_argument);
}

TEST(FragilityAnalysis, IntensityMeasures) {
  const GroundMotion m{"tri", {0.0, 1.0, 2.0}, {0.0, -3.0, 0.0}, {}};
  EXPECT_DOUBLE_EQ(intensity_of(m, {IntensityKind::Pga}), 3.0);
  EXPECT_NEAR(intensity_of(m, {IntensityKind::Pgv}), 3.0, 1e-12);  // area of the triangle
  EXPECT_EQ(intensity_name({IntensityKind::Sa, 0.5, 0.05}), "sa(0.5s,5%)");
}

}  // namespace
}  // namespace plinth
