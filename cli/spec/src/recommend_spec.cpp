#include "plinth/spec/recommend_spec.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "plinth/objects/motion_pair.hpp"
#include "plinth/objects/default_set.hpp"
#include "plinth/spec/spec.hpp"
#include "plinth_pads_json.hpp"
#include "plinth/optimizer/memory.hpp"
#include "plinth/spec/input_checks.hpp"
#include "plinth/spec/spec_options.hpp"
#include "plinth/spec/spec_tables.hpp"
#include "plinth/spec/spec_version.hpp"

namespace plinth::cli {

using nlohmann::json;
using namespace plinth::json_fields;
using namespace plinth::spec_keys;
using namespace plinth::recommend_ranges;

namespace spec_tables {

const Keys& recommend_keys() {
  static const Keys keys{
      {.name = "description", .type = kString, .about = "free text, ignored"},
      {.name = "object", .type = kObject, .required = true, .about = "the body"},
      {.name = "clearance", .type = kNumber | kObject, .required = true, .min = 0, .min_exclusive = true, .unit = "m",
       .about = "how far the object may slide, or {\"left\", \"right\"}"},
      {.name = "limits", .type = kObject},
      {.name = "motion", .type = kObject, .about = "one ground motion; exactly one of motion and motions"},
      {.name = "motions", .type = kArray | kString | kObject, .about = "several motions, \"default\", or {\"site\" | \"list\", \"floor\"}"},
      {.name = "scale_to", .type = kObject, .about = "scale every motion to this PGA"},
      {.name = "pad", .type = kObject, .about = "the pad's uncertainty and the search range"},
      {.name = "catalogue", .type = kObject, .about = "replace or extend the built-in pad catalogue"},
      {.name = "base_plate", .type = kObject, .about = "search a wider base plate when no pad works"},
      {.name = "options", .type = kObject},
      {.name = "criterion", .type = kString | kObject, .values = {"safeguard", "rigid"}, .about = "uplift criterion (docs/recommend.md)"},
      {.name = "orientation", .type = kNumber, .min = -360, .max = 360, .unit = "degrees",
       .about = "the object's known angle to a motion pair's first component"},
      {.name = "orientations", .type = kObject, .about = "the sweep over [0, 180) degrees for motion pairs"},
      spec_meta_keys()[0], spec_meta_keys()[1],  // "$schema", "plinth_version"
  };
  return keys;
}

const Keys& recommend_options_keys() {
  static const Keys keys = [] {
    // The simulator's own keys are read by the simulate parser (same rules, same messages).
    Keys k;
    for (const char* name : {"rtol", "atol", "event_tol", "max_events", "after_motion", "gravity"}) {
      k.push_back(key(options_keys(), name));
    }
    k.insert(k.end(), {
        with_range({.name = "scan_points", .type = kInteger}, kScanPoints),
        with_range({.name = "mu_tol", .type = kNumber}, kMuTol),
        {.name = "polish", .type = kString, .values = {"nlopt_direct", "bisection"}},
        with_range({.name = "polish_max_evaluations", .type = kInteger}, kPolishMaxEvaluations),
        {.name = "sensitivity", .type = kBoolean},
        with_range({.name = "sensitivity_step", .type = kNumber}, kSensitivityStep),
        with_range({.name = "sensitivity_band", .type = kNumber}, kSensitivityBand),
        with_range({.name = "curve_points", .type = kInteger}, kCurvePoints),
        with_range({.name = "base_plate_tol", .type = kNumber, .unit = "m"}, kBasePlateTol),
        with_range({.name = "base_plate_points", .type = kInteger}, kBasePlatePoints),
        with_range({.name = "uncapped_lower_margin", .type = kNumber}, kUncappedLowerMargin),
    });
    return k;
  }();
  return keys;
}

const Keys& clearance_keys() {
  static const Keys keys{
      {.name = "left", .type = kNumber, .required = true, .min = 0, .min_exclusive = true, .unit = "m"},
      {.name = "right", .type = kNumber, .required = true, .min = 0, .min_exclusive = true, .unit = "m"},
  };
  return keys;
}

const Keys& limits_keys() {
  static const Keys keys{
      {.name = "rocking", .type = kString, .values = {"no_uplift", "theta_limit"}},
      with_range({.name = "max_theta_over_alpha", .type = kNumber}, kMaxThetaOverAlpha),
      {.name = "max_acceleration", .type = kNumber, .min = 0, .min_exclusive = true, .about = "in units"},
      {.name = "units", .type = kString, .values = {"g", "m/s2", "cm/s2"}},
      {.name = "enlarged_slide_rock", .type = kBoolean},
  };
  return keys;
}

const Keys& pad_keys() {
  static const Keys keys{
      {.name = "mu_s", .type = kObject, .about = "search range {\"min\", \"max\"} in (0, 5]"},
      with_range({.name = "scatter", .type = kNumber, .about = "+- fraction of mu_s"}, kScatter),
      {.name = "mu_k_ratio", .type = kObject, .about = "{\"min\", \"max\"} in (0, 1]"},
      {.name = "restitution", .type = kObject, .about = "{\"min\", \"max\"} in [0, 1]"},
      with_range({.name = "requirement", .type = kNumber | kString, .values = {"all"},
                  .about = "fraction of the motions that must pass"},
                 kRequiredFraction),
  };
  return keys;
}

const Keys& search_range_keys() {
  static const Keys keys{
      {.name = "min", .type = kNumber, .required = true},
      {.name = "max", .type = kNumber, .required = true},
  };
  return keys;
}

const Keys& base_plate_keys() {
  static const Keys keys{
      {.name = "min_half_width", .type = kNumber, .min = 0, .min_exclusive = true, .unit = "m"},
      {.name = "max_half_width", .type = kNumber, .required = true, .min = 0, .min_exclusive = true, .unit = "m"},
      {.name = "cost_weight", .type = kNumber, .min = 0},
  };
  return keys;
}

const Keys& criterion_keys() {
  static const Keys keys{
      {.name = "name", .type = kString, .values = {"safeguard", "rigid"}},
      with_range({.name = "safety_factor", .type = kNumber}, kSafetyFactor),
      {.name = "footprint_loss", .type = kNumber | kObject, .min = 0, .unit = "m", .about = "or {\"fraction\"}"},
  };
  return keys;
}

const Keys& footprint_loss_keys() {
  static const Keys keys{with_range({.name = "fraction", .type = kNumber}, kFootprintLossFraction)};
  return keys;
}

const Keys& scale_to_keys() {
  static const Keys keys{
      {.name = "pga", .type = kNumber, .required = true, .min = 0, .min_exclusive = true, .about = "in units"},
      {.name = "units", .type = kString, .required = true, .values = {"g", "m/s2", "cm/s2"}},
  };
  return keys;
}

const Keys& orientations_keys() {
  static const Keys keys{
      {.name = "step", .type = kNumber, .min = 0.5, .max = 90, .unit = "degrees"},
      {.name = "simulated_per_axis", .type = kInteger, .min = 0, .max = 360},
  };
  return keys;
}

const Keys& catalogue_keys() {
  static const Keys keys{
      {.name = "replace", .type = kArray, .about = "use only these pads"},
      {.name = "add", .type = kArray, .about = "extend the built-in list"},
  };
  return keys;
}

const Keys& pad_material_keys() {
  static const Keys keys{
      {.name = "name", .type = kString, .required = true},
      {.name = "mu_s_min", .type = kNumber, .required = true, .min = 0, .min_exclusive = true},
      {.name = "mu_s_max", .type = kNumber, .required = true, .min = 0, .min_exclusive = true},
      {.name = "source", .type = kString},
      {.name = "purchasable", .type = kBoolean, .about = "false: a test support, never recommended"},
  };
  return keys;
}

}  // namespace spec_tables

namespace {

double fraction_in(const json& j, const std::string& key, const std::string& path, double lo, double hi,
                   bool lo_open, double fallback) {
  if (!j.contains(key)) return fallback;
  const double x = get_number(j, key, path);
  if (x < lo || x > hi || (lo_open && x == lo)) {
    throw SpecError(join(path, key), "must be in " + std::string(lo_open ? "(" : "[") + num(lo) + ", " + num(hi) +
                                         "], got " + num(x));
  }
  return x;
}

// {"min": a, "max": b} with lo <= a <= b <= hi.
std::pair<double, double> range(const json& j, const std::string& path, double lo, double hi, bool lo_open) {
  require_object(j, path);
  reject_unknown_keys(j, path, spec_tables::search_range_keys());
  const double a = get_number(j, "min", path), b = get_number(j, "max", path);
  auto check = [&](double x, const std::string& key) {
    if (x < lo || x > hi || (lo_open && x == lo)) {
      throw SpecError(join(path, key), "must be in " + std::string(lo_open ? "(" : "[") + num(lo) + ", " + num(hi) +
                                           "], got " + num(x));
    }
  };
  check(a, "min");
  check(b, "max");
  if (a > b) throw SpecError(join(path, "min"), num(a) + " is larger than max " + num(b));
  return {a, b};
}

int whole_or(const json& j, const std::string& key, const std::string& path, int lo, int hi, int fallback) {
  if (!j.contains(key)) return fallback;
  const double x = get_number(j, key, path);
  if (x != std::floor(x) || x < lo || x > hi) {
    throw SpecError(join(path, key), "must be a whole number in [" + std::to_string(lo) + ", " + std::to_string(hi) +
                                         "], got " + num(x));
  }
  return static_cast<int>(x);
}

// The same, with the range of the key's table entry (spec_tables.hpp).
double fraction_in(const json& j, const Key& k, const std::string& path, double fallback) {
  return fraction_in(j, std::string(k.name), path, k.min, k.max, k.min_exclusive, fallback);
}
int whole_or(const json& j, const Key& k, const std::string& path, int fallback) {
  return whole_or(j, std::string(k.name), path, static_cast<int>(k.min), static_cast<int>(k.max), fallback);
}

void parse_clearance(const json& spec, RecommendProblem& p) {
  if (!spec.contains("clearance")) {
    throw SpecError("clearance", "is required: how far the object may slide (m), a number or {\"left\", \"right\"}");
  }
  const json& c = spec.at("clearance");
  if (c.is_number()) {
    const double x = get_number(spec, "clearance", "");
    if (!(x > 0)) throw SpecError("clearance", "must be positive, got " + num(x));
    p.clearance_left_m = p.clearance_right_m = x;
    return;
  }
  if (!c.is_object()) throw SpecError("clearance", "must be a number (m) or {\"left\": m, \"right\": m}");
  reject_unknown_keys(c, "clearance", spec_tables::clearance_keys());
  p.clearance_left_m = get_positive(c, "left", "clearance");
  p.clearance_right_m = get_positive(c, "right", "clearance");
}

void parse_limits(const json& j, double gravity_mps2, RecommendProblem& p) {
  const std::string path = "limits";
  require_object(j, path);
  reject_unknown_keys(j, path, spec_tables::limits_keys());
  if (j.contains("rocking")) {
    const std::string r = get_string(j, "rocking", path);
    if (r == "no_uplift") {
      if (j.contains("max_theta_over_alpha")) {
        throw SpecError(join(path, "max_theta_over_alpha"), "contradicts \"rocking\": \"no_uplift\"; give one of them");
      }
    } else if (r == "theta_limit") {
      if (!j.contains("max_theta_over_alpha")) {
        throw SpecError(join(path, "max_theta_over_alpha"), "is required with \"rocking\": \"theta_limit\"");
      }
    } else {
      throw SpecError(join(path, "rocking"), "unknown value \"" + r + "\"; accepted: \"no_uplift\", \"theta_limit\"");
    }
  }
  if (j.contains("max_theta_over_alpha")) {
    p.limits.max_theta_over_alpha = fraction_in(j, key(spec_tables::limits_keys(), "max_theta_over_alpha"), path, 0.0);
  }
  if (j.contains("max_acceleration")) {
    p.limits.max_abs_acceleration_mps2 = get_positive(j, "max_acceleration", path) *
                                           acceleration_units(j, path, "max_acceleration", gravity_mps2);
  } else if (j.contains("units")) {
    throw SpecError(join(path, "units"), "applies to \"max_acceleration\" only");
  }
  p.limits.enlarged_slide_rock = get_bool_or(j, "enlarged_slide_rock", path, false);
}

void parse_pad(const json& j, RecommendProblem& p) {
  const std::string path = "pad";
  require_object(j, path);
  reject_unknown_keys(j, path, spec_tables::pad_keys());
  if (j.contains("mu_s")) {
    const auto [a, b] = range(j.at("mu_s"), join(path, "mu_s"), 0.0, 5.0, true);
    if (a == b) throw SpecError(join(path, "mu_s.max"), "must be larger than min to give a search range");
    p.mu_s_min = a;
    p.mu_s_max = b;
  }
  p.pad.mu_s_scatter = fraction_in(j, key(spec_tables::pad_keys(), "scatter"), path, p.pad.mu_s_scatter);
  if (j.contains("mu_k_ratio")) {
    const auto [a, b] = range(j.at("mu_k_ratio"), join(path, "mu_k_ratio"), 0.0, 1.0, true);
    p.pad.mu_k_ratio_min = a;
    p.pad.mu_k_ratio_max = b;
  }
  if (j.contains("restitution")) {
    const auto [a, b] = range(j.at("restitution"), join(path, "restitution"), 0.0, 1.0, false);
    p.pad.restitution_min = a;
    p.pad.restitution_max = b;
  }
  if (j.contains("requirement")) {
    const json& r = j.at("requirement");
    const std::string rp = join(path, "requirement");
    if (r.is_string()) {
      if (r.get<std::string>() != "all") {
        throw SpecError(rp, "unknown value \"" + r.get<std::string>() + "\"; accepted: \"all\" or a fraction in (0, 1]");
      }
      p.required_fraction = 1.0;
    } else {
      p.required_fraction = fraction_in(j, key(spec_tables::pad_keys(), "requirement"), path, 1.0);
    }
  }
}

void parse_base_plate(const json& j, RecommendProblem& p) {
  const std::string path = "base_plate";
  require_object(j, path);
  reject_unknown_keys(j, path, spec_tables::base_plate_keys());
  BasePlate bp;
  const double b0 = std::max(p.body.half_width_left_m, p.body.half_width_right_m);
  bp.min_half_width_m = j.contains("min_half_width") ? get_positive(j, "min_half_width", path) : b0;
  bp.max_half_width_m = get_positive(j, "max_half_width", path);
  if (bp.max_half_width_m <= bp.min_half_width_m) {
    throw SpecError(join(path, "max_half_width"), num(bp.max_half_width_m) + " m must be larger than min_half_width " +
                                                      num(bp.min_half_width_m) + " m");
  }
  bp.cost_weight = get_number_or(j, "cost_weight", path, 0.0);
  if (bp.cost_weight < 0) throw SpecError(join(path, "cost_weight"), "must be >= 0, got " + num(bp.cost_weight));
  p.base_plate = bp;
}

// "criterion": "safeguard" (default) | "rigid" | {"name": "safeguard", "safety_factor": FS,
// "footprint_loss": m | {"fraction": f}} (docs/recommend.md "Criteria").
void parse_criterion(const json& j, RecommendProblem& p) {
  const std::string path = "criterion";
  auto named = [&](const std::string& v, const std::string& at) {
    if (const auto criterion = from_string<UpliftCriterion>(v)) return *criterion;
    throw SpecError(at, "unknown criterion \"" + v + "\"; accepted: \"" + to_string(UpliftCriterion::Safeguard) +
                            "\" (default), \"" + to_string(UpliftCriterion::Rigid) + "\"");
  };
  if (j.is_string()) {
    p.criterion = named(j.get<std::string>(), path);
    return;
  }
  if (!j.is_object()) {
    throw SpecError(path, "must be \"safeguard\", \"rigid\" or {\"name\", \"safety_factor\", \"footprint_loss\"}");
  }
  reject_unknown_keys(j, path, spec_tables::criterion_keys());
  p.criterion = j.contains("name") ? named(get_string(j, "name", path), join(path, "name")) : UpliftCriterion::Safeguard;
  if (p.criterion == UpliftCriterion::Rigid && (j.contains("safety_factor") || j.contains("footprint_loss"))) {
    throw SpecError(join(path, j.contains("safety_factor") ? "safety_factor" : "footprint_loss"),
                    "belongs to the safeguard criterion, not to \"rigid\"");
  }
  if (j.contains("safety_factor")) {
    const double fs = get_number(j, "safety_factor", path);
    if (!kSafetyFactor.contains(fs)) {
      throw SpecError(join(path, "safety_factor"), "must be in " + kSafetyFactor.text() + ", got " + num(fs));
    }
    p.safeguard.safety_factor = fs;
  }
  if (j.contains("footprint_loss")) {
    const json& l = j.at("footprint_loss");
    const std::string lp = join(path, "footprint_loss");
    if (l.is_object()) {
      reject_unknown_keys(l, lp, spec_tables::footprint_loss_keys());
      p.safeguard.footprint_loss_fraction = fraction_in(l, key(spec_tables::footprint_loss_keys(), "fraction"), lp, 0.0);
    } else {
      const double x = get_number(j, "footprint_loss", path);
      if (!(x >= 0)) throw SpecError(lp, "must be >= 0 (m), got " + num(x));
      p.safeguard.footprint_loss_m = x;
    }
  }
}

void parse_options(const json& j, RecommendSpec& s) {
  const std::string path = "options";
  require_object(j, path);
  const Keys& keys = spec_tables::recommend_options_keys();
  reject_unknown_keys(j, path, keys);
  // The simulator's own keys go through the simulate parser (same rules, same messages).
  json sim = json::object();
  for (const char* k : {"rtol", "atol", "event_tol", "max_events", "after_motion", "gravity"}) {
    if (j.contains(k)) sim[k] = j.at(k);
  }
  s.options.simulation = parse_simulation_options(sim, s.problem.body, path);
  RecommendOptions& o = s.options;
  o.scan_points = whole_or(j, key(keys, "scan_points"), path, o.scan_points);
  o.mu_tol = fraction_in(j, key(keys, "mu_tol"), path, o.mu_tol);
  if (j.contains("polish")) {
    const std::string v = get_string(j, "polish", path);
    if (v == "nlopt_direct") o.polish = BoundPolish::NloptDirect;
    else if (v == "bisection") o.polish = BoundPolish::Bisection;
    else throw SpecError(join(path, "polish"), "unknown value \"" + v + "\"; accepted: \"nlopt_direct\", \"bisection\"");
  }
  o.polish_max_evaluations = whole_or(j, key(keys, "polish_max_evaluations"), path, o.polish_max_evaluations);
  o.sensitivity = get_bool_or(j, "sensitivity", path, o.sensitivity);
  o.sensitivity_step = fraction_in(j, key(keys, "sensitivity_step"), path, o.sensitivity_step);
  o.sensitivity_band = fraction_in(j, key(keys, "sensitivity_band"), path, o.sensitivity_band);
  o.curve_points = whole_or(j, key(keys, "curve_points"), path, o.curve_points);
  o.base_plate_tol_m = fraction_in(j, key(keys, "base_plate_tol"), path, o.base_plate_tol_m);
  o.base_plate_points = whole_or(j, key(keys, "base_plate_points"), path, o.base_plate_points);
  o.uncapped_lower_margin = fraction_in(j, key(keys, "uncapped_lower_margin"), path, o.uncapped_lower_margin);
}

bool default_member_is_harmonic(const GroundMotion& m) { return m.name.rfind("harmonic_", 0) == 0; }

// Motions with a per-motion "harmonic" flag (eq. 3.2 applies to the harmonic generator and the
// default set's harmonic members). Repeated names get their list index, as in simulate.
void parse_recommend_motions(const json& spec, const std::filesystem::path& base_dir, double gravity_mps2,
                             RecommendProblem& p) {
  if (spec.contains("motion") && spec.contains("motions")) {
    throw SpecError("motion", "give either \"motion\" (one motion object) or \"motions\" (a list, or \"default\"), not both");
  }
  check_motion_reading_memory(spec, base_dir);  // before any is read (run_files.hpp)
  // Eq. 3.2 is for harmonic base motion: a harmonic filtered by a building ("floor") is not one
  // (the floor adds its own transient and modes), so it is checked as any other motion.
  auto is_harmonic_entry = [](const json& e) {
    return e.is_object() && e.contains("type") && e.at("type").is_string() && e.at("type").get<std::string>() == "harmonic" &&
           !e.contains("floor");
  };
  auto has_floor = [](const json& e) { return e.is_object() && e.contains("floor"); };
  if (spec.contains("motion")) {
    const json& m = spec.at("motion");
    if (m.is_array()) throw SpecError("motion", "must be one motion object; use \"motions\" for a list");
    for (auto& g : parse_motion(m, base_dir, "motion", nullptr, gravity_mps2)) {
      p.harmonic.push_back(is_harmonic_entry(m) || (!has_floor(m) && default_member_is_harmonic(g)));
      p.motions.push_back(std::move(g));
    }
    return;
  }
  if (!spec.contains("motions")) {
    throw SpecError("motions", "is required: a list of motion objects, or \"default\" for the built-in set");
  }
  const json& ms = spec.at("motions");
  if (ms.is_string() || ms.is_object()) {
    // "default" (and its error for other strings), or a site / floor set (docs/motions.md).
    p.motions = parse_motions(spec, base_dir, gravity_mps2);
    for (const auto& g : p.motions) p.harmonic.push_back(!has_floor(ms) && default_member_is_harmonic(g));
    return;
  }
  if (!ms.is_array()) throw SpecError("motions", "must be a list of motion objects or the string \"default\"");
  if (ms.empty()) throw SpecError("motions", "is an empty list; give at least one motion");
  std::vector<std::size_t> origin;
  for (std::size_t i = 0; i < ms.size(); ++i) {
    const bool default_set = ms[i].is_object() && ms[i].contains("type") && ms[i].at("type").is_string() &&
                             ms[i].at("type").get<std::string>() == "default_set";
    for (auto& g : parse_motion(ms[i], base_dir, index_path("motions", i), nullptr, gravity_mps2)) {
      p.harmonic.push_back(is_harmonic_entry(ms[i]) || (default_set && !has_floor(ms[i]) && default_member_is_harmonic(g)));
      p.motions.push_back(std::move(g));
      origin.push_back(i);
    }
  }
  std::vector<std::string> names;
  for (const auto& m : p.motions) names.push_back(m.name);
  for (std::size_t a = 0; a < p.motions.size(); ++a) {
    if (std::count(names.begin(), names.end(), names[a]) > 1) p.motions[a].name = names[a] + "_" + std::to_string(origin[a]);
  }
}

// "orientation": psi in degrees (the placement is known), or "orientations": {"step",
// "simulated_per_axis"} for the sweep over [0, 180) (docs/spec.md "Orientations" under recommend).
void parse_orientations(const json& spec, RecommendProblem& p) {
  parse_placement(spec, p.orientations, spec_tables::orientations_keys());
  if (spec.contains("orientations")) {
    p.orientations.simulated_per_axis =
        whole_or(spec.at("orientations"), "simulated_per_axis", "orientations", 0, 360, p.orientations.simulated_per_axis);
  }
}

void apply_scale_to(const json& j, double gravity_mps2, RecommendProblem& p) {
  const std::string path = "scale_to";
  require_object(j, path);
  reject_unknown_keys(j, path, spec_tables::scale_to_keys());
  const double target = get_positive(j, "pga", path) * acceleration_units(j, path, "pga", gravity_mps2);
  for (std::size_t i = 0; i < p.motions.size(); ++i) {
    // A pair's PGA is its peak over every direction (RotD100), both components scaled alike: the
    // same for any orientation of the pair; one component: max |a_h|.
    const double pga = rotd100_pga(p.motions[i]);
    if (!(pga > 0)) {
      throw SpecError(path, "motion \"" + p.motions[i].name + "\" has no horizontal acceleration to scale");
    }
    p.motions[i] = scaled(std::move(p.motions[i]), target / pga);
  }
}

}  // namespace

std::vector<PadMaterial> parse_pad_list(const json& j, const std::string& path) {
  if (!j.is_array()) throw SpecError(path, "must be a list of {\"name\", \"mu_s_min\", \"mu_s_max\", \"source\"}");
  std::vector<PadMaterial> out;
  for (std::size_t i = 0; i < j.size(); ++i) {
    const std::string p = index_path(path, i);
    require_object(j[i], p);
    reject_unknown_keys(j[i], p, spec_tables::pad_material_keys());
    PadMaterial m;
    m.name = get_string(j[i], "name", p);
    if (m.name.empty()) throw SpecError(join(p, "name"), "must not be empty");
    m.mu_s_min = get_positive(j[i], "mu_s_min", p);
    m.mu_s_max = get_positive(j[i], "mu_s_max", p);
    if (m.mu_s_min > m.mu_s_max) {
      throw SpecError(join(p, "mu_s_min"), num(m.mu_s_min) + " is larger than mu_s_max " + num(m.mu_s_max));
    }
    m.source = j[i].contains("source") ? get_string(j[i], "source", p) : std::string("user");
    if (j[i].contains("purchasable")) {
      if (!j[i]["purchasable"].is_boolean()) throw SpecError(join(p, "purchasable"), "must be true or false");
      m.purchasable = j[i]["purchasable"].get<bool>();
    }
    out.push_back(std::move(m));
  }
  return out;
}

std::vector<PadMaterial> builtin_pad_catalogue() {
  const json j = parse_json_text(kBuiltinPadsJson, "objects/data/pads.json");
  require_object(j, "pads.json");
  reject_unknown_keys(j, "pads.json", {"description", "pads"});
  return parse_pad_list(j.at("pads"), "pads.json.pads");
}

RecommendSpec parse_recommend_spec(const json& spec, const std::filesystem::path& base_dir) {
  if (!spec.is_object()) throw SpecError("", "a spec must be a JSON object {...} at the top level");
  reject_unknown_keys(spec, "", spec_tables::recommend_keys());
  check_plinth_version(spec);
  if (spec.contains("description") && !spec.at("description").is_string()) {
    throw SpecError("description", "must be a string (free text)");
  }
  if (!spec.contains("object")) throw SpecError("object", "is required: {\"shape\": \"block\" | \"body\", ...}");
  RecommendSpec s;
  RecommendProblem& p = s.problem;
  {
    BodyAxes axes = parse_body_axes(spec.at("object"), "object");
    p.body = axes.width;
    p.depth_body = axes.depth;
  }
  parse_orientations(spec, p);
  parse_clearance(spec, p);
  // One g per run: options.gravity converts every value in g, read before the motions.
  const double gravity = parse_run_gravity(spec);
  if (spec.contains("limits")) parse_limits(spec.at("limits"), gravity, p);
  if (spec.contains("criterion")) parse_criterion(spec.at("criterion"), p);
  parse_recommend_motions(spec, base_dir, gravity, p);
  if (spec.contains("scale_to")) apply_scale_to(spec.at("scale_to"), gravity, p);
  if (spec.contains("pad")) parse_pad(spec.at("pad"), p);
  p.catalogue = builtin_pad_catalogue();
  if (spec.contains("catalogue")) {
    const json& c = spec.at("catalogue");
    require_object(c, "catalogue");
    reject_unknown_keys(c, "catalogue", spec_tables::catalogue_keys());
    if (c.contains("replace") && c.contains("add")) {
      throw SpecError("catalogue", "give \"replace\" (use only these pads) or \"add\" (extend the built-in list), not both");
    }
    if (c.contains("replace")) p.catalogue = parse_pad_list(c.at("replace"), "catalogue.replace");
    if (c.contains("add")) {
      for (auto& m : parse_pad_list(c.at("add"), "catalogue.add")) p.catalogue.push_back(std::move(m));
    }
  }
  if (spec.contains("base_plate")) parse_base_plate(spec.at("base_plate"), p);
  if (spec.contains("options")) parse_options(spec.at("options"), s);
  try {
    validate(s.problem, s.options);
  } catch (const std::invalid_argument& e) {
    // validate() names the field first ("pad.mu_k_ratio: ..."), i.e. already a JSON path.
    throw SpecError("", e.what());
  }
  // Refused before the search when the motions' copies (scene, sensitivity scenes) cannot fit.
  const unsigned threads = s.options.threads > 0 ? static_cast<unsigned>(s.options.threads) : hardware_threads();
  check_memory_estimate(recommend_memory(s.problem, s.options, std::min(threads, hardware_threads())),
                        "the recommendation over " + std::to_string(s.problem.motions.size()) + " motions");
  return s;
}

RecommendSpec load_recommend_spec(const std::filesystem::path& path) {
  const json spec = read_json_file(path);
  return parse_recommend_spec(spec, path.parent_path().empty() ? std::filesystem::path(".") : path.parent_path());
}

}  // namespace plinth::cli
