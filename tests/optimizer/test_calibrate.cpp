// calibrate(): synthetic shaking-table tests made by the simulator itself with known mu_k, e and
// recorder time shift, so the truth is known exactly. Noise is Gaussian from a fixed seed, so
// every run is the same; "within 3 standard errors" is then a deterministic check of the
// reported uncertainty, and "the error bar grows with the noise" a check of its scaling.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>

#include "plinth/objects/generators.hpp"
#include "plinth/optimizer/calibrate.hpp"

namespace plinth {
namespace {

constexpr double kG = kStandardGravity;

// The seed's prisms: 0.10 x 0.20 m (b/h = 0.5).
RigidBody prism() { return make_body({0.10, 0.20, 1.2}); }

// The seed's shaking table: 1.5 mm displacement amplitude. A short ramp keeps the start smooth.
GroundMotion table(double frequency_hz, double duration_s) {
  HarmonicSpec h;
  h.frequency_hz = frequency_hz;
  h.displacement_amplitude_m = 0.0015;
  h.duration_s = duration_s;
  h.ramp_s = 0.2;
  h.dt_s = 0.001;
  return make_harmonic(h);
}

struct Synthetic {
  Channel channel = Channel::PointAcceleration;
  double dt_s = 0.0025;           // recorder at 400 Hz
  double noise = 0.0;             // standard deviation, channel units
  double time_shift_s = 0.0;      // the response recorder's clock runs ahead by this
  std::uint64_t seed = 12345;
};

// "Measures" the test by simulating it at the true surface and recording it as the calibration
// models a recorder: accelerations as the mean over each sample interval (here from 64
// sub-samples, finer than the fit's 16, so model and data are not sampled alike), x and theta
// as point samples; then noise is added. The top-face centre {0, 2h} is where the seed's
// accelerometer sat.
MeasuredChannel measure(const RigidBody& body, const Surface& truth, const GroundMotion& motion, const Synthetic& s) {
  const bool average = s.channel == Channel::PointAcceleration;
  const int sub = average ? 64 : 1;
  SimulationOptions o;
  o.rtol = 1e-9;
  o.after_motion_s = 0.5;
  o.points = {{"top", 0.0, body.top_height_m}};
  o.histories = {{s.channel, average ? 0 : -1}};
  o.history_dt_s = s.dt_s / sub;
  const SimulationResult r = simulate(body, truth, motion, o);
  MeasuredChannel m;
  m.name = average ? "top_acceleration" : (s.channel == Channel::X ? "x" : "theta");
  m.channel = s.channel;
  m.point = o.points[0];
  std::mt19937_64 rng(s.seed);
  std::normal_distribution<double> gauss(0.0, 1.0);
  const auto& t = r.history.columns[0];
  const auto& v = r.history.columns[1];
  for (std::size_t i = sub; i + sub < t.size(); i += sub) {
    if (t[i] > motion.end_time()) break;
    double value = v[i];
    if (average) {  // trapezoid over [t_i - dt/2, t_i + dt/2]
      value = 0.0;
      for (std::size_t k = i - sub / 2; k < i + sub / 2; ++k) value += 0.5 * (v[k] + v[k + 1]);
      value /= sub;
    }
    m.time_s.push_back(t[i] + s.time_shift_s);
    m.values.push_back(value + s.noise * gauss(rng));
  }
  return m;
}

CalibrationProblem problem_for(const RigidBody& body, const Surface& known, const GroundMotion& motion,
                               std::vector<MeasuredChannel> measured, std::vector<FreeParameter> free) {
  CalibrationProblem p;
  p.body = body;
  p.surface = known;
  p.motion = motion;
  p.simulation.rtol = 1e-8;
  p.simulation.after_motion_s = 0.5;
  p.measured = std::move(measured);
  p.free = std::move(free);
  return p;
}

CalibrationOptions few_starts() {
  CalibrationOptions o;
  o.multi_starts = 2;
  return o;
}

const ParameterEstimate& param(const CalibrationResult& r, CalibrationParameter p) {
  for (const auto& e : r.parameters)
    if (e.parameter == p) return e;
  throw std::logic_error("parameter not in result");
}

// CP1 of Table 1: mu_s 0.30 measured on the tilting plane. Table 1 lists 6.3 Hz, but 1.5 mm at
// 6.3 Hz is a (2 pi 6.3)^2 1.5e-3 = 0.24 g peak, below mu_s: a rigid block would rest. Sliding
// needs f > sqrt(mu_s g / D) / (2 pi) = 7.05 Hz; 8 Hz (0.39 g) slides clearly.
constexpr double kCp1MuS = 0.30;
constexpr double kSlideHz = 8.0;

TEST(Calibrate, SeedCp1RecoversTheTwelvePercentReduction) {
  const Surface truth{kCp1MuS, 0.88 * kCp1MuS, std::nullopt};
  const GroundMotion motion = table(kSlideHz, 2.0);
  const auto m = measure(prism(), truth, motion, {});
  const auto p = problem_for(prism(), Surface{kCp1MuS, std::nullopt, std::nullopt}, motion, {m},
                             {{CalibrationParameter::MuK, 0.10, 0.30, 0.20}});
  const CalibrationResult r = calibrate(p, few_starts());
  ASSERT_EQ(r.termination, CalibrationTermination::Converged) << r.message;
  const auto& mu_k = param(r, CalibrationParameter::MuK);
  ASSERT_TRUE(mu_k.identifiable) << mu_k.note;
  // Noise-free data from the same model: the data average 64 sub-samples per interval and the
  // fit 16, so where a stick/slip jump falls inside an interval the two differ; that leaves
  // ~2e-4 of bias (measured 1.8e-4), hence 5e-4 (0.2 %).
  EXPECT_NEAR(*mu_k.estimate, 0.264, 5e-4);
  ASSERT_TRUE(r.mu_k_over_mu_s);
  EXPECT_NEAR(1.0 - *r.mu_k_over_mu_s, 0.12, 2e-3);  // the seed's "reduction of 12 %"
  EXPECT_LT(r.normalised_misfit, 1e-2);
}

TEST(Calibrate, NoisySlidingWithinThreeStandardErrorsAndErrorGrowsWithNoise) {
  const Surface truth{kCp1MuS, 0.264, std::nullopt};
  const GroundMotion motion = table(kSlideHz, 2.0);
  double previous_se = 0.0;
  for (double noise_g : {0.02, 0.08}) {
    Synthetic s;
    s.noise = noise_g * kG;
    const auto m = measure(prism(), truth, motion, s);
    const auto p = problem_for(prism(), Surface{kCp1MuS, std::nullopt, std::nullopt}, motion, {m},
                               {{CalibrationParameter::MuK, 0.10, 0.30, 0.20}});
    const CalibrationResult r = calibrate(p, few_starts());
    const auto& mu_k = param(r, CalibrationParameter::MuK);
    ASSERT_TRUE(mu_k.identifiable) << mu_k.note;
    SCOPED_TRACE("noise " + std::to_string(noise_g) + " g");
    EXPECT_GT(mu_k.standard_error, 0.0);
    EXPECT_LT(std::abs(*mu_k.estimate - 0.264), 3.0 * mu_k.standard_error);
    // White noise sigma: the residual RMS in channel units must come out near sigma.
    EXPECT_NEAR(r.channels[0].rms_residual, s.noise, 0.1 * s.noise);
    // Quadrupling sigma should roughly quadruple the error bar (sigma / sqrt(J^T J)).
    if (previous_se > 0) {
      EXPECT_NEAR(mu_k.standard_error / previous_se, 4.0, 1.0);
    }
    previous_se = mu_k.standard_error;
  }
}

TEST(Calibrate, TimeShiftBetweenRecordersIsRecovered) {
  const Surface truth{kCp1MuS, 0.264, std::nullopt};
  const GroundMotion motion = table(kSlideHz, 2.0);
  Synthetic s;
  s.time_shift_s = 0.013;
  s.noise = 0.02 * kG;
  const auto m = measure(prism(), truth, motion, s);
  const auto p = problem_for(prism(), Surface{kCp1MuS, std::nullopt, std::nullopt}, motion, {m},
                             {{CalibrationParameter::MuK, 0.10, 0.30, 0.20},
                              {CalibrationParameter::TimeShift, -0.03, 0.03, 0.0}});
  const CalibrationResult r = calibrate(p, few_starts());
  const auto& mu_k = param(r, CalibrationParameter::MuK);
  const auto& tau = param(r, CalibrationParameter::TimeShift);
  ASSERT_TRUE(mu_k.identifiable && tau.identifiable) << mu_k.note << tau.note;
  EXPECT_LT(std::abs(*mu_k.estimate - 0.264), 3.0 * mu_k.standard_error);
  EXPECT_LT(std::abs(*tau.estimate - 0.013), 3.0 * tau.standard_error);
  EXPECT_LT(tau.standard_error, 1e-3);  // a 400 Hz recorder pins the shift well below a sample
  ASSERT_EQ(r.correlation.size(), 2u);
  EXPECT_DOUBLE_EQ(r.correlation[0][0], 1.0);
  EXPECT_LE(std::abs(r.correlation[0][1]), 1.0);
  EXPECT_DOUBLE_EQ(r.correlation[0][1], r.correlation[1][0]);
}

TEST(Calibrate, RestitutionIsNotIdentifiableWhenTheBlockNeverRocks) {
  // mu_s 0.30 < b/h 0.5: the prism slides and never lifts off, so e never acts.
  const Surface truth{kCp1MuS, 0.264, 0.9};
  const GroundMotion motion = table(kSlideHz, 2.0);
  Synthetic s;
  s.noise = 0.02 * kG;
  const auto m = measure(prism(), truth, motion, s);
  const auto p = problem_for(prism(), Surface{kCp1MuS, std::nullopt, std::nullopt}, motion, {m},
                             {{CalibrationParameter::MuK, 0.10, 0.30, 0.20},
                              {CalibrationParameter::Restitution, 0.5, 1.0, 0.8}});
  const CalibrationResult r = calibrate(p, few_starts());
  const auto& e = param(r, CalibrationParameter::Restitution);
  EXPECT_FALSE(e.identifiable);
  EXPECT_FALSE(e.estimate.has_value());
  EXPECT_TRUE(std::isnan(e.standard_error));
  EXPECT_EQ(e.sensitivity, 0.0);  // identical simulations: the column is exactly zero
  EXPECT_NE(e.note.find("rocking"), std::string::npos) << e.note;
  const auto& mu_k = param(r, CalibrationParameter::MuK);
  ASSERT_TRUE(mu_k.identifiable);
  EXPECT_LT(std::abs(*mu_k.estimate - 0.264), 3.0 * mu_k.standard_error);
  EXPECT_TRUE(std::isnan(r.correlation[0][1]));
}

// Rocking: rigid theory allows pure rocking only when mu_s > b/h (Shenton 1996), so the BP-like
// prism (b/h = 0.5) stands on a high-friction pad, mu_s = 0.8; e = 0.925 is Table 1's BP1 value.
// The 1.5 mm table cannot rock it much (at 10 Hz, 0.60 g, it chatters at theta/alpha ~ 0.07 and
// the misfit's basin in e is about +-0.005 wide), so this test uses a one-sine pulse (0.7 g,
// 4 Hz): it rocks to theta/alpha ~ 0.75 and then decays over ~9 impacts, which is what pins e.
TEST(Calibrate, RockingTestRecoversRestitution) {
  const Surface truth{0.8, 0.7, 0.925};
  PulseSpec pulse;
  pulse.shape = PulseShape::OneSine;
  pulse.amplitude_mps2 = 0.7 * kG;
  pulse.frequency_hz = 4.0;
  pulse.total_s = 2.0;
  pulse.dt_s = 0.001;
  const GroundMotion motion = make_pulse(pulse);
  Synthetic s;
  s.noise = 0.05 * kG;
  const auto m = measure(prism(), truth, motion, s);
  const auto p = problem_for(prism(), Surface{0.8, 0.7, std::nullopt}, motion, {m},
                             {{CalibrationParameter::Restitution, 0.6, 1.0, 0.8}});
  const CalibrationResult r = calibrate(p, few_starts());
  const auto& e = param(r, CalibrationParameter::Restitution);
  ASSERT_TRUE(e.identifiable) << e.note;
  EXPECT_LT(std::abs(*e.estimate - 0.925), 3.0 * e.standard_error) << *e.estimate << " +- " << e.standard_error;
  EXPECT_LT(e.standard_error, 0.02);
}

TEST(Calibrate, LowPassFilteredAccelerometerStillRecoversMuK) {
  const Surface truth{kCp1MuS, 0.264, std::nullopt};
  const GroundMotion motion = table(kSlideHz, 2.0);
  Synthetic s;
  s.noise = 0.05 * kG;
  const auto m = measure(prism(), truth, motion, s);
  auto p = problem_for(prism(), Surface{kCp1MuS, std::nullopt, std::nullopt}, motion, {m},
                       {{CalibrationParameter::MuK, 0.10, 0.30, 0.20}});
  p.lowpass_hz = 40.0;
  p.window_start_s = 0.3;
  p.window_end_s = 1.9;
  const CalibrationResult r = calibrate(p, few_starts());
  const auto& mu_k = param(r, CalibrationParameter::MuK);
  ASSERT_TRUE(mu_k.identifiable);
  // Filtered residuals are correlated, so the J^T J error bar is optimistic (docs/calibrate.md):
  // check the estimate against a fixed 2 % instead.
  EXPECT_NEAR(*mu_k.estimate, 0.264, 0.02 * 0.264);
  const auto in_window = std::count_if(m.time_s.begin(), m.time_s.end(), [](double t) { return t >= 0.3 && t <= 1.9; });
  EXPECT_EQ(r.channels[0].samples, static_cast<std::size_t>(in_window));
}

TEST(Calibrate, SlideChannelAndAccelerationTogether) {
  const Surface truth{kCp1MuS, 0.264, std::nullopt};
  const GroundMotion motion = table(kSlideHz, 2.0);
  Synthetic sa;
  sa.noise = 0.05 * kG;
  Synthetic sx;
  sx.channel = Channel::X;
  sx.dt_s = 0.005;  // a slower displacement transducer: its own time base
  sx.noise = 2e-5;
  sx.seed = 99;
  const auto p = problem_for(prism(), Surface{kCp1MuS, std::nullopt, std::nullopt}, motion,
                             {measure(prism(), truth, motion, sa), measure(prism(), truth, motion, sx)},
                             {{CalibrationParameter::MuK, 0.10, 0.30, 0.20}});
  const CalibrationResult r = calibrate(p, few_starts());
  const auto& mu_k = param(r, CalibrationParameter::MuK);
  ASSERT_TRUE(mu_k.identifiable);
  EXPECT_LT(std::abs(*mu_k.estimate - 0.264), 3.0 * mu_k.standard_error);
  ASSERT_EQ(r.channels.size(), 2u);
  EXPECT_EQ(r.channels[1].channel, Channel::X);
  EXPECT_NEAR(r.channels[1].rms_residual, 2e-5, 0.2 * 2e-5);
}

// ---- bad input ---------------------------------------------------------------------------

CalibrationProblem small_valid() {
  const GroundMotion motion = table(kSlideHz, 0.5);
  MeasuredChannel m;
  m.name = "top";
  m.point = {"top", 0.0, 0.2};
  for (int i = 0; i <= 100; ++i) {
    m.time_s.push_back(0.005 * i);
    m.values.push_back(0.0);
  }
  return problem_for(prism(), Surface{kCp1MuS, std::nullopt, std::nullopt}, motion, {m},
                     {{CalibrationParameter::MuK, 0.10, 0.30, 0.20}});
}

void expect_invalid(const CalibrationProblem& p, const std::string& fragment) {
  try {
    validate(p);
    ADD_FAILURE() << "no error; expected one mentioning " << fragment;
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  }
}

TEST(CalibrateInput, ClearErrors) {
  EXPECT_NO_THROW(validate(small_valid()));
  auto p = small_valid();
  p.measured[0].values.pop_back();
  expect_invalid(p, "same length");
  p = small_valid();
  p.measured[0].values[7] = NAN;
  expect_invalid(p, "measured[0].values[7]");
  p = small_valid();
  p.free[0].start = 0.35;
  expect_invalid(p, "outside the bounds");
  p = small_valid();
  p.free.clear();
  expect_invalid(p, "no free parameter");
  p = small_valid();
  p.free[0].upper = 0.4;
  expect_invalid(p, "exceeds the known mu_s");
  p = small_valid();
  p.measured[0].time_s[3] = p.measured[0].time_s[2];
  expect_invalid(p, "strictly increasing");
  p = small_valid();
  for (double& t : p.measured[0].time_s) t += 100.0;  // a recorder on another clock entirely
  expect_invalid(p, "do not overlap");
  p = small_valid();
  p.measured[0].time_s[50] += 0.001;
  p.lowpass_hz = 20.0;
  expect_invalid(p, "uniformly spaced");
  p = small_valid();
  p.lowpass_hz = 150.0;  // Nyquist of a 200 Hz recorder is 100 Hz
  expect_invalid(p, "Nyquist");
  p = small_valid();
  p.free.push_back(p.free[0]);
  expect_invalid(p, "given twice");
  p = small_valid();
  p.free[0] = {CalibrationParameter::Restitution, 0.5, 1.2, 0.8};
  expect_invalid(p, "[0, 1]");
  p = small_valid();
  p.window_start_s = 1.0;
  p.window_end_s = 0.5;
  expect_invalid(p, "window");
}

// ---- the filter ---------------------------------------------------------------------------

TEST(ButterworthLowpass, ZeroPhaseHalfPowerSquaredAtCutoffAndUnitDcGain) {
  const double dt = 0.001, fc = 20.0;
  std::vector<double> c(2000, 3.0);
  for (double v : butterworth_lowpass(c, dt, fc)) EXPECT_NEAR(v, 3.0, 1e-12);
  // Forward-backward squares |H|: at the cutoff |H|^2 = 1/2, and the phase is zero.
  std::vector<double> s(4000);
  for (std::size_t i = 0; i < s.size(); ++i) s[i] = std::sin(2 * std::numbers::pi * fc * dt * static_cast<double>(i));
  const auto y = butterworth_lowpass(s, dt, fc);
  for (std::size_t i = 1500; i < 2500; ++i) EXPECT_NEAR(y[i], 0.5 * s[i], 2e-3);
  EXPECT_THROW(butterworth_lowpass(s, dt, 600.0), std::invalid_argument);
}

}  // namespace
}  // namespace plinth
