// Every ranged recommend option is accepted and refused alike by the spec (plinth/spec's key
// tables) and by the library's validate(): both read the one Range stated beside the option
// (plinth/optimizer/recommend.hpp, recommend_ranges). For each option, each end's value just
// inside passes both and the value just outside fails both. "Just" is one step of the value's
// kind: the next double (std::nextafter) for numbers, 1 for whole numbers; so the test fails for
// any end that disagrees by more than one unit in the last place.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "plinth/optimizer/recommend.hpp"
#include "plinth/spec/recommend_spec.hpp"
#include "plinth/spec/spec.hpp"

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
  if (inside) return exclusive ? (whole ? end + step : std::nextafter(end, towards_inside)) : end;
  return exclusive ? end : (whole ? end - step : std::nextafter(end, towards_outside));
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

}  // namespace
}  // namespace plinth
