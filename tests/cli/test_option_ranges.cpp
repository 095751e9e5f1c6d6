// Every ranged option of recommend, simulate, calibrate, sweep and fragility is accepted and
// refused alike by the spec (plinth/spec's key tables and parsers) and by the library's validate():
// both read the one Range stated beside the option (recommend_ranges in
// plinth/optimizer/recommend.hpp, and the others below). For each option, each end's value just
// inside passes both and the value just outside fails both. "Just" is one step of the value's
// kind: the next double (std::nextafter) for numbers, 1 for whole numbers; so the test fails for
// any end that disagrees by more than one unit in the last place.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "plinth/optimizer/calibrate.hpp"
#include "plinth/optimizer/orientation.hpp"
#include "plinth/optimizer/recommend.hpp"
#include "plinth/optimizer/sweep.hpp"
#include "plinth/spec/calibrate_spec.hpp"
#include "plinth/spec/fragility_spec.hpp"
#include "plinth/spec/recommend_spec.hpp"
#include "plinth/spec/spec.hpp"
#include "plinth/spec/spec_options.hpp"
#include "plinth/spec/sweep_spec.hpp"
#include "plinth/solver/simulation_ranges.hpp"

namespace plinth {
namespace {

using nlohmann::json;

const char* kSpec = R"({
  "object": {"shape": "block", "width": 0.2, "height": 0.5, "mass": 10},
  "clearance": 0.1,
  "motions": [{"type": "inline", "dt": 0.4, "accel": [0.3, 0.3], "units": "g", "name": "step"}],
  "options": {"sensitivity": false}
})";

struct RangedOption {
  std::vector<std::string> where;  // the JSON object that holds it, from the top
  std::string key;
  Range range;
  bool whole = false;  // a whole number (kInteger)
  std::function<void(RecommendProblem&, RecommendOptions&, double)> set;
};

std::vector<RangedOption> ranged_options() {
  using namespace recommend_ranges;
  const std::vector<std::string> options{"options"};
  return {
      {options, "scan_points", kScanPoints, true, [](auto&, auto& o, double x) { o.scan_points = static_cast<int>(x); }},
      {options, "mu_tol", kMuTol, false, [](auto&, auto& o, double x) { o.mu_tol = x; }},
      {options, "polish_max_evaluations", kPolishMaxEvaluations, true,
       [](auto&, auto& o, double x) { o.polish_max_evaluations = static_cast<int>(x); }},
      {options, "sensitivity_step", kSensitivityStep, false, [](auto&, auto& o, double x) { o.sensitivity_step = x; }},
      {options, "sensitivity_band", kSensitivityBand, false, [](auto&, auto& o, double x) { o.sensitivity_band = x; }},
      {options, "curve_points", kCurvePoints, true, [](auto&, auto& o, double x) { o.curve_points = static_cast<int>(x); }},
      {options, "base_plate_tol", kBasePlateTol, false, [](auto&, auto& o, double x) { o.base_plate_tol_m = x; }},
      {options, "base_plate_points", kBasePlatePoints, true,
       [](auto&, auto& o, double x) { o.base_plate_points = static_cast<int>(x); }},
      {options, "uncapped_lower_margin", kUncappedLowerMargin, false,
       [](auto&, auto& o, double x) { o.uncapped_lower_margin = x; }},
      {{"limits"}, "max_theta_over_alpha", kMaxThetaOverAlpha, false,
       [](auto& p, auto&, double x) { p.limits.max_theta_over_alpha = x; }},
      {{"pad"}, "scatter", kScatter, false, [](auto& p, auto&, double x) { p.pad.mu_s_scatter = x; }},
      {{"pad"}, "requirement", kRequiredFraction, false, [](auto& p, auto&, double x) { p.required_fraction = x; }},
      {{"criterion"}, "safety_factor", kSafetyFactor, false, [](auto& p, auto&, double x) { p.safeguard.safety_factor = x; }},
      {{"criterion", "footprint_loss"}, "fraction", kFootprintLossFraction, false,
       [](auto& p, auto&, double x) { p.safeguard.footprint_loss_fraction = x; }},
  };
}

// The value one step inside (inside = true) or outside an end of r.
double near_end(const Range& r, bool lower, bool inside, bool whole) {
  const double end = lower ? r.min : r.max;
  const bool exclusive = lower ? r.min_exclusive : r.max_exclusive;
  const double towards_inside = lower ? std::numeric_limits<double>::infinity() : -std::numeric_limits<double>::infinity();
  const double towards_outside = -towards_inside;
  const double step = lower ? 1.0 : -1.0;  // whole numbers: one unit towards the inside
  // Beyond 2^53 the next whole double is 2 away (2^53 + 1 rounds back to 2^53).
  const auto whole_outside = [&] { return end - step != end ? end - step : std::nextafter(end, towards_outside); };
  if (inside) return exclusive ? (whole ? end + step : std::nextafter(end, towards_inside)) : end;
  return exclusive ? end : (whole ? whole_outside() : std::nextafter(end, towards_outside));
}

std::string path_of(const RangedOption& o) {
  std::string p;
  for (const std::string& w : o.where) p += w + ".";
  return p + o.key;
}

// The spec with the option set to x (and nothing else changed).
json spec_with(const RangedOption& o, double x) {
  json j = json::parse(kSpec);
  json* at = &j;
  for (const std::string& w : o.where) at = &(*at)[w];
  (*at)[o.key] = o.whole ? json(static_cast<long long>(x)) : json(x);
  return j;
}

TEST(OptionRanges, SpecAndValidateAcceptAndRefuseTheSameValuesAtEveryEnd) {
  const cli::RecommendSpec base = cli::parse_recommend_spec(json::parse(kSpec), ".");
  ASSERT_NO_THROW(validate(base.problem, base.options));
  int ends = 0;
  for (const RangedOption& o : ranged_options()) {
    for (bool lower : {true, false}) {
      if (std::isinf(lower ? o.range.min : o.range.max)) continue;
      ++ends;
      for (bool inside : {true, false}) {
        const double x = near_end(o.range, lower, inside, o.whole);
        SCOPED_TRACE(path_of(o) + " = " + json_fields::num(x) + (inside ? " (inside " : " (outside ") + o.range.text() + ")");
        bool spec_accepts = true;
        try {
          cli::parse_recommend_spec(spec_with(o, x), ".");
        } catch (const SpecError& e) {
          spec_accepts = false;
          EXPECT_EQ(e.path(), path_of(o)) << e.what();
        }
        RecommendProblem problem = base.problem;
        RecommendOptions options = base.options;
        o.set(problem, options, x);
        bool validate_accepts = true;
        try {
          validate(problem, options);
        } catch (const std::invalid_argument& e) {
          validate_accepts = false;
          EXPECT_EQ(std::string(e.what()).rfind(path_of(o) + ":", 0), 0u) << e.what();
        }
        EXPECT_EQ(spec_accepts, inside);
        EXPECT_EQ(validate_accepts, inside);
      }
    }
  }
  EXPECT_EQ(ends, 28);  // 14 options, each bounded at both ends
}

// ---- simulate, calibrate, sweep and fragility ---------------------------------------------------
// The same check for the other commands' ranges (simulation_ranges in
// plinth/solver/simulation_ranges.hpp, orientation_ranges beside OrientationSweep, calibration_ranges beside CalibrationOptions,
// fragility_ranges and sweep_ranges in plinth/optimizer/sweep.hpp), each option given as the spec
// that sets it and the library call that receives it. A `sentinel` end is a default the library
// reads as "unset" (fd_relative_step 0: cbrt(rtol); lowpass_hz 0: no filter; bootstrap samples 0:
// no bootstrap): the spec refuses it as a typed value and the library accepts it; the value just
// inside that end still passes both.
struct Bounded {
  std::string path;  // the JSON path of the key, as the spec's message names it
  Range range;
  bool whole = false;
  std::function<void(double)> spec;     // parses a spec with the key set to x; throws SpecError
  std::function<void(double)> library;  // validate() or the library call; throws invalid_argument
  std::optional<double> sentinel{};
  // An end that is the library type's own (int's largest, an unsigned's 0): the library cannot
  // hold the value beyond it, so only the spec is asked about that value.
  bool library_type_max = false;
  bool library_type_min = false;
};

// Both ends of every option: the value just inside passes the spec and the library, the value just
// outside fails both (the spec naming the key's path, the library naming the key). Returns the
// number of finite ends checked.
int check_ends(const std::vector<Bounded>& options) {
  int ends = 0;
  for (const Bounded& o : options) {
    for (bool lower : {true, false}) {
      if (std::isinf(lower ? o.range.min : o.range.max)) continue;
      ++ends;
      for (bool inside : {true, false}) {
        const double x = near_end(o.range, lower, inside, o.whole);
        SCOPED_TRACE(o.path + " = " + json_fields::num(x) + (inside ? " (inside " : " (outside ") + o.range.text() + ")");
        bool spec_accepts = true;
        try {
          o.spec(x);
        } catch (const SpecError& e) {
          spec_accepts = false;
          EXPECT_EQ(e.path(), o.path) << e.what();
        }
        EXPECT_EQ(spec_accepts, inside);
        if (!inside && (lower ? o.library_type_min : o.library_type_max)) continue;
        bool library_accepts = true;
        try {
          o.library(x);
        } catch (const std::invalid_argument& e) {
          library_accepts = false;
          const std::string key = o.path.substr(o.path.rfind('.') + 1);
          EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
        }
        EXPECT_EQ(library_accepts, inside || (o.sentinel && x == *o.sentinel));
      }
    }
  }
  return ends;
}

// Sets `path` (dots between keys) of the spec text to x, a whole number when `whole`.
json with_value(const char* spec, const std::string& path, double x, bool whole) {
  json j = json::parse(spec);
  json* at = &j;
  std::size_t from = 0;
  for (std::size_t dot; (dot = path.find('.', from)) != std::string::npos; from = dot + 1) at = &(*at)[path.substr(from, dot - from)];
  (*at)[path.substr(from)] = whole ? json(static_cast<long long>(x)) : json(x);
  return j;
}

const char* kSimulateSpec = R"({
  "object": {"shape": "block", "width": 0.2, "height": 0.5, "mass": 10},
  "surface": {"mu_s": 0.5},
  "motion": {"type": "inline", "dt": 0.4, "accel": [0.1, 0.1], "units": "g", "name": "step"}
})";

TEST(OptionRanges, SimulateSpecAndValidateAgreeAtEveryEnd) {
  using namespace simulation_ranges;
  const SimulationOptions base = cli::parse_simulate_spec(json::parse(kSimulateSpec), ".").options;
  ASSERT_NO_THROW(validate(base));
  const auto option = [&](const std::string& path, const Range& r, bool whole, std::function<void(SimulationOptions&, double)> set,
                          bool type_max = false) {
    return Bounded{path, r, whole, [=](double x) { cli::parse_simulate_spec(with_value(kSimulateSpec, path, x, whole), "."); },
                   [=](double x) {
                     SimulationOptions o = base;
                     set(o, x);
                     validate(o);
                   },
                   std::nullopt, type_max};
  };
  const std::vector<Bounded> options{
      option("options.rtol", kRtol, false, [](auto& o, double x) { o.rtol = x; }),
      option("options.atol", kAtol, false, [](auto& o, double x) { o.atol = x; }),
      option("options.event_tol", kEventTol, false, [](auto& o, double x) { o.event_tol_s = x; }),
      option("options.max_events", kMaxEvents, true, [](auto& o, double x) { o.max_events = static_cast<int>(x); }, true),
      option("options.gravity", kGravity, false, [](auto& o, double x) { o.gravity_mps2 = x; }),
      option("options.overturn_angle", kOverturnAngle, false, [](auto& o, double x) { o.overturn_angle_rad = x; }),
      option("options.after_motion", kAfterMotion, false, [](auto& o, double x) { o.after_motion_s = x; }),
      option("options.zeno_tail", kZenoTail, false, [](auto& o, double x) { o.zeno_tail_s = x; }),
      option("options.history_dt", kHistoryDt, false, [](auto& o, double x) { o.history_dt_s = x; }),
      option("initial.theta_dot", kInitialThetaDot, false, [](auto& o, double x) { o.initial.theta_dot = x; }),
      option("initial.x", kInitialX, false, [](auto& o, double x) { o.initial.x = x; }),
      option("initial.x_dot", kInitialXDot, false, [](auto& o, double x) { o.initial.x_dot = x; }),
      // The placement (optimizer/orientation.hpp), read with the simulate spec.
      {"orientation", orientation_ranges::kOrientation, false,
       [](double x) { cli::parse_simulate_spec(with_value(kSimulateSpec, "orientation", x, false), "."); },
       [](double x) { orientation_angles(OrientationSweep{.fixed_deg = x}); }},
      {"orientations.step", orientation_ranges::kStep, false,
       [](double x) { cli::parse_simulate_spec(with_value(kSimulateSpec, "orientations.step", x, false), "."); },
       [](double x) { orientation_angles(OrientationSweep{.fixed_deg = std::nullopt, .step_deg = x}); }},
  };
  // 14 options: 11 bounded at both ends, atol and event_tol below only, after_motion, zeno_tail
  // and history_dt below only.
  EXPECT_EQ(check_ends(options), 2 * 14 - 5);
}

// initial.theta's range is |theta| < overturn_angle, whatever that is set to.
TEST(OptionRanges, SimulateSpecAndValidateAgreeOnTheStartTiltAgainstTheOverturnAngle) {
  for (double overturn : {std::numbers::pi / 2, 0.5}) {
    for (double sign : {1.0, -1.0}) {
      for (bool inside : {true, false}) {
        const double theta = sign * (inside ? std::nextafter(overturn, 0.0) : overturn);
        SCOPED_TRACE("initial.theta = " + json_fields::num(theta) + ", overturn_angle = " + json_fields::num(overturn));
        json j = with_value(kSimulateSpec, "initial.theta", theta, false);
        j["options"]["overturn_angle"] = overturn;
        bool spec_accepts = true;
        try {
          cli::parse_simulate_spec(j, ".");
        } catch (const SpecError& e) {
          spec_accepts = false;
          EXPECT_EQ(e.path(), "initial.theta");
        }
        SimulationOptions o;
        o.overturn_angle_rad = overturn;
        o.initial.theta = theta;
        bool library_accepts = true;
        try {
          validate(o);
        } catch (const std::invalid_argument& e) {
          library_accepts = false;
          EXPECT_EQ(std::string(e.what()).rfind("initial.theta ", 0), 0u) << e.what();
        }
        EXPECT_EQ(spec_accepts, inside);
        EXPECT_EQ(library_accepts, inside);
      }
    }
  }
}

const char* kCalibrateSpec = R"({
  "object": {"shape": "block", "width": 0.2, "height": 0.5, "mass": 10},
  "surface": {"mu_s": 0.5},
  "motion": {"type": "inline", "dt": 0.4, "accel": [0.1, 0.1], "units": "g", "name": "table"},
  "measured": [{"channel": "x", "units": "m", "time": [0, 0.2, 0.4], "values": [0, 0.001, 0.002]}],
  "free": {"mu_k": {"min": 0.1, "max": 0.4}}
})";

TEST(OptionRanges, CalibrateSpecAndValidateAgreeAtEveryEnd) {
  using namespace calibration_ranges;
  const cli::CalibrateSpec base = cli::parse_calibrate_spec(json::parse(kCalibrateSpec), ".");
  ASSERT_NO_THROW(validate(base.options));
  ASSERT_NO_THROW(validate(base.problem));
  const auto spec = [](const std::string& path, bool whole) {
    return [=](double x) { cli::parse_calibrate_spec(with_value(kCalibrateSpec, path, x, whole), "."); };
  };
  const auto option = [&](const std::string& key, const Range& r, bool whole, std::function<void(CalibrationOptions&, double)> set,
                          std::optional<double> sentinel = std::nullopt) {
    return Bounded{"options." + key, r, whole, spec("options." + key, whole),
                   [=](double x) {
                     CalibrationOptions o = base.options;
                     set(o, x);
                     validate(o);
                   },
                   sentinel};
  };
  const auto problem = [&](const std::string& path, const Range& r, std::function<void(CalibrationProblem&, double)> set,
                           std::optional<double> sentinel = std::nullopt) {
    return Bounded{path, r, false, spec(path, false),
                   [=](double x) {
                     CalibrationProblem p = base.problem;
                     set(p, x);
                     validate(p);
                   },
                   sentinel};
  };
  const std::vector<Bounded> options{
      option("multi_starts", kMultiStarts, true, [](auto& o, double x) { o.multi_starts = static_cast<int>(x); }),
      option("prescan_points", kPrescanPoints, true, [](auto& o, double x) { o.prescan_points = static_cast<int>(x); }),
      option("max_iterations", kMaxIterations, true, [](auto& o, double x) { o.max_iterations = static_cast<int>(x); }),
      option("tolerance", kTolerance, false, [](auto& o, double x) { o.tolerance = x; }),
      option("fd_relative_step", kFdRelativeStep, false, [](auto& o, double x) { o.fd_relative_step = x; }, 0.0),
      option("oversample", kOversample, true, [](auto& o, double x) { o.oversample = static_cast<int>(x); }),
      option("identifiability_tol", kIdentifiabilityTol, false, [](auto& o, double x) { o.identifiability_tol = x; }),
      // (a list entry: with_value cannot index, so the channel is set through its own spec)
      Bounded{"measured[0].weight", kChannelWeight, false,
              [](double x) {
                json j = json::parse(kCalibrateSpec);
                j["measured"][0]["weight"] = x;
                cli::parse_calibrate_spec(j, ".");
              },
              [&](double x) {
                CalibrationProblem p = base.problem;
                p.measured[0].weight = x;
                validate(p);
              }},
      problem("filter.lowpass_hz", kLowpassHz, [](auto& p, double x) { p.lowpass_hz = x; }, 0.0),
  };
  // 9: multi_starts, prescan_points, max_iterations, fd_relative_step, oversample at both ends;
  // tolerance, identifiability_tol, weight and lowpass_hz below only.
  EXPECT_EQ(check_ends(options), 2 * 9 - 4);
}

const char* kFragilitySpec = R"({
  "object": {"shape": "block", "width": 0.2, "height": 0.5, "mass": 10},
  "surface": {"mu_s": 0.5},
  "motions": [{"type": "inline", "dt": 0.4, "accel": [0.1, 0.1], "units": "g", "name": "step"}],
  "fragility": {"measure": "sa", "period": 0.5, "levels": [0.1, 0.2], "units": "g",
                "limit_states": [{"kind": "theta_over_alpha", "threshold": 0.5}],
                "bootstrap": {"samples": 10}}
})";

TEST(OptionRanges, FragilityAndSweepSpecsAndTheLibraryAgreeAtEveryEnd) {
  using namespace fragility_ranges;
  const cli::FragilitySpec base = cli::parse_fragility_spec(json::parse(kFragilitySpec), ".");
  ASSERT_NO_THROW(validate(base.options));
  const auto spec = [](std::function<void(json&, double)> set) {
    return [=](double x) {
      json j = json::parse(kFragilitySpec);
      set(j["fragility"], x);
      cli::parse_fragility_spec(j, ".");
    };
  };
  const auto option = [&](const std::string& path, const Range& r, bool whole, std::function<void(json&, double)> set_json,
                          std::function<void(FragilityOptions&, double)> set, std::optional<double> sentinel = std::nullopt) {
    return Bounded{path, r, whole, spec(set_json),
                   [=](double x) {
                     FragilityOptions o = base.options;
                     set(o, x);
                     validate(o);
                   },
                   sentinel};
  };
  // Levels in g are the run's g times the typed number: the library sees them in m/s^2.
  const double g = base.sim.options.gravity_mps2;
  const std::vector<Bounded> options{
      option("fragility.levels[1]", kLevel, false, [](json& f, double x) { f["levels"][1] = x; },
             [g](auto& o, double x) { o.levels[1] = x * g; }),
      option("fragility.period", kSaPeriod, false, [](json& f, double x) { f["period"] = x; },
             [](auto& o, double x) { o.measure.period_s = x; }),
      option("fragility.damping", kSaDamping, false, [](json& f, double x) { f["damping"] = x; },
             [](auto& o, double x) { o.measure.damping = x; }),
      option("fragility.confidence", kConfidence, false, [](json& f, double x) { f["confidence"] = x; },
             [](auto& o, double x) { o.fit.confidence = x; }),
      option("fragility.limit_states[0].threshold", kThreshold, false, [](json& f, double x) { f["limit_states"][0]["threshold"] = x; },
             [](auto& o, double x) { o.limit_states[0].threshold = x; }),
      option("fragility.limit_states[0].clearance", kClearance, false,
             [](json& f, double x) { f["limit_states"][0] = {{"kind", "slide"}, {"clearance", x}}; },
             [](auto& o, double x) { o.limit_states[0] = {"slide", LimitKind::Slide, x}; }),
      option("fragility.bootstrap.samples", kBootstrapSamples, true,
             [](json& f, double x) { f["bootstrap"]["samples"] = static_cast<long long>(x); },
             [](auto& o, double x) { o.bootstrap_samples = static_cast<int>(x); }, 0.0),
      [&] {
        Bounded seed = option("fragility.bootstrap.seed", kBootstrapSeed, true,
                              [](json& f, double x) { f["bootstrap"]["seed"] = static_cast<long long>(x); },
                              [](auto& o, double x) { o.bootstrap_seed = static_cast<std::uint64_t>(x); });
        seed.library_type_min = true;  // an unsigned seed
        return seed;
      }(),
      // A grid's or levels' {"from", "to", "steps"} (sweep_spec.hpp parse_range, grid_values).
      // Whole ends 0 to steps - 1: the spec's integer grid (no decimal rounding of 10^7 values).
      Bounded{"levels.steps", sweep_ranges::kGridSteps, true,
              [](double x) {
                const auto n = static_cast<long long>(x);
                cli::parse_range(json{{"from", 0}, {"to", std::max(n - 1, 1LL)}, {"steps", n}}, "levels");
              },
              [](double x) { grid_values(0, std::max(x - 1, 1.0), static_cast<int>(x)); }},
  };
  // 9 options: levels, period, threshold and clearance below only.
  EXPECT_EQ(check_ends(options), 2 * 9 - 4);
}

}  // namespace
}  // namespace plinth
