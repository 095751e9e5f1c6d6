#include "plinth/spec/calibrate_spec.hpp"
#include "plinth/spec/input_checks.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "plinth/objects/motion_readers.hpp"
#include "plinth/spec/spec.hpp"
#include "plinth/spec/spec_options.hpp"
#include "plinth/spec/spec_tables.hpp"
#include "plinth/spec/spec_version.hpp"

namespace plinth::cli {

using nlohmann::json;
using namespace plinth::json_fields;
using namespace plinth::spec_keys;
namespace ranges = plinth::calibration_ranges;

namespace {

// The calibration's own options; the others go to the simulate parser.
const Keys& calibration_own_options() {
  static const Keys keys{
      with_range({.name = "multi_starts", .type = kInteger}, ranges::kMultiStarts),
      with_range({.name = "prescan_points", .type = kInteger}, ranges::kPrescanPoints),
      with_range({.name = "max_iterations", .type = kInteger}, ranges::kMaxIterations),
      with_range({.name = "tolerance", .type = kNumber, .about = "Ipopt's tol"}, ranges::kTolerance),
      with_range({.name = "fd_relative_step", .type = kNumber}, ranges::kFdRelativeStep),
      with_range({.name = "oversample", .type = kInteger}, ranges::kOversample),
      with_range({.name = "identifiability_tol", .type = kNumber}, ranges::kIdentifiabilityTol),
  };
  return keys;
}

// Simulation options the calibration sets itself from the measured channels.
bool set_by_calibration(std::string_view key) {
  return key == "histories" || key == "points" || key == "history_dt" || key == "events";
}

}  // namespace

namespace spec_tables {

const Keys& calibrate_keys() {
  static const Keys keys{
      {.name = "description", .type = kString, .about = "free text, ignored"},
      {.name = "object", .type = kObject, .required = true},
      {.name = "surface", .type = kObject, .required = true},
      {.name = "motion", .type = kObject, .required = true, .about = "the test's base motion"},
      {.name = "measured", .type = kArray, .required = true, .about = "the measured channels"},
      {.name = "free", .type = kObject, .required = true, .about = "the parameters to fit"},
      {.name = "window", .type = kObject},
      {.name = "filter", .type = kObject},
      {.name = "options", .type = kObject},
      spec_meta_keys()[0], spec_meta_keys()[1],  // "$schema", "plinth_version"
  };
  return keys;
}

const Keys& calibrate_options_keys() {
  static const Keys keys = [] {
    Keys k = calibration_own_options();
    for (const Key& sim : options_keys()) {
      if (!set_by_calibration(sim.name)) k.push_back(sim);
    }
    return k;
  }();
  return keys;
}

const Keys& measured_keys() {
  static const Keys keys{
      {.name = "channel", .type = kString, .required = true, .values = {"point_acceleration", "x", "theta"}},
      {.name = "name", .type = kString},
      {.name = "point", .type = kString | kObject, .values = {"top"}, .about = "{\"x\", \"y\"} in body coordinates (m) or \"top\""},
      {.name = "path", .type = kString, .about = "a CSV of t, value"},
      {.name = "column", .type = kInteger, .min = 1, .max = 1000},
      {.name = "time", .type = kArray},
      {.name = "values", .type = kArray},
      {.name = "units", .type = kString},
      with_range({.name = "weight", .type = kNumber}, ranges::kChannelWeight),
      {.name = "sampling", .type = kString, .values = {"average", "point"}},
  };
  return keys;
}

const Keys& measured_point_keys() {
  static const Keys keys{
      {.name = "x", .type = kNumber, .required = true, .unit = "m"},
      {.name = "y", .type = kNumber, .required = true, .unit = "m"},
  };
  return keys;
}

const Keys& free_keys() {
  static const Keys keys{
      {.name = "mu_k", .type = kObject}, {.name = "e", .type = kObject},
      {.name = "mu_s", .type = kObject}, {.name = "time_shift", .type = kObject},
  };
  return keys;
}

const Keys& free_parameter_keys() {
  static const Keys keys{
      {.name = "min", .type = kNumber, .required = true},
      {.name = "max", .type = kNumber, .required = true},
      {.name = "start", .type = kNumber, .about = "default: the middle"},
  };
  return keys;
}

const Keys& window_keys() {
  static const Keys keys{{.name = "start", .type = kNumber, .unit = "s"}, {.name = "end", .type = kNumber, .unit = "s"}};
  return keys;
}

const Keys& filter_keys() {
  static const Keys keys{with_range({.name = "lowpass_hz", .type = kNumber, .required = true, .unit = "Hz"}, ranges::kLowpassHz)};
  return keys;
}

}  // namespace spec_tables

namespace {

// A whole number in the closed range r (integers may be written 2e3).
int whole_or(const json& j, const std::string& key, const std::string& path, int fallback, const Range& r) {
  if (!j.contains(key)) return fallback;
  const double x = get_number(j, key, path);
  if (x != std::floor(x) || !r.contains(x)) {
    throw SpecError(join(path, key), "must be a whole number in [" + std::to_string(static_cast<int>(r.min)) + ", " +
                                         std::to_string(static_cast<int>(r.max)) + "], got " + num(x));
  }
  return static_cast<int>(x);
}

// Units of a measured channel: factor to SI, "g" being the run's g. Never guessed (docs/spec.md
// "Conventions").
double channel_units(const json& j, const std::string& path, Channel c, double gravity_mps2, std::string& si_name) {
  if (!j.contains("units")) {
    throw SpecError(join(path, "units"), std::string("is required: ") +
                                             (c == Channel::PointAcceleration ? "\"g\", \"m/s2\" or \"cm/s2\""
                                              : c == Channel::X               ? "\"m\", \"mm\" or \"cm\""
                                                                              : "\"rad\" or \"deg\""));
  }
  const std::string u = get_string(j, "units", path);
  if (c == Channel::PointAcceleration) {
    si_name = "m/s2";
    if (u == "g") return gravity_mps2;
    if (u == "m/s2") return 1.0;
    if (u == "cm/s2") return 0.01;
    throw SpecError(join(path, "units"), "unknown units \"" + u + "\" for an acceleration; accepted: \"g\", \"m/s2\", \"cm/s2\"");
  }
  if (c == Channel::X) {
    si_name = "m";
    if (u == "m") return 1.0;
    if (u == "mm") return 1e-3;
    if (u == "cm") return 1e-2;
    throw SpecError(join(path, "units"), "unknown units \"" + u + "\" for a displacement; accepted: \"m\", \"mm\", \"cm\"");
  }
  si_name = "rad";
  if (u == "rad") return 1.0;
  if (u == "deg") return std::numbers::pi / 180.0;
  throw SpecError(join(path, "units"), "unknown units \"" + u + "\" for a rotation; accepted: \"rad\", \"deg\"");
}

std::vector<double> number_list(const json& j, const std::string& key, const std::string& path) {
  const std::string p = join(path, key);
  if (!j.at(key).is_array()) throw SpecError(p, "must be a list of numbers");
  std::vector<double> out;
  for (std::size_t i = 0; i < j.at(key).size(); ++i) {
    const json& v = j.at(key)[i];
    if (!v.is_number()) throw SpecError(index_path(p, i), "must be a number (NaN, inf and null are not accepted)");
    out.push_back(v.get<double>());
    if (!std::isfinite(out.back())) throw SpecError(index_path(p, i), "must be finite");
  }
  return out;
}

MeasuredChannel parse_measured(const json& j, const std::string& path, const RigidBody& body,
                               const std::filesystem::path& base_dir, double gravity_mps2, std::string& si_units) {
  require_object(j, path);
  reject_unknown_keys(j, path, spec_tables::measured_keys());
  MeasuredChannel m;
  const std::string ch = get_string(j, "channel", path);
  if (ch == "point_acceleration") m.channel = Channel::PointAcceleration;
  else if (ch == "x") m.channel = Channel::X;
  else if (ch == "theta") m.channel = Channel::Theta;
  else throw SpecError(join(path, "channel"), "unknown channel \"" + ch + "\"; accepted: \"point_acceleration\", \"x\", \"theta\"");
  m.name = j.contains("name") ? get_string(j, "name", path) : (m.channel == Channel::PointAcceleration ? "acceleration" : ch);
  if (m.channel == Channel::PointAcceleration) {
    if (!j.contains("point")) throw SpecError(join(path, "point"), "is required for point_acceleration: {\"x\", \"y\"} in body coordinates or \"top\"");
    const json& pj = j.at("point");
    const std::string pp = join(path, "point");
    if (pj.is_string() && pj.get<std::string>() == "top") {
      m.point = {"top", 0.0, body.top_height_m};  // the seed's top-face accelerometer
    } else {
      if (!pj.is_object()) throw SpecError(pp, "must be {\"x\", \"y\"} (m, body coordinates) or \"top\"");
      reject_unknown_keys(pj, pp, spec_tables::measured_point_keys());
      m.point = {m.name, get_number(pj, "x", pp), get_number(pj, "y", pp)};
    }
  } else if (j.contains("point")) {
    throw SpecError(join(path, "point"), "only point_acceleration channels take a point");
  }
  const double factor = channel_units(j, path, m.channel, gravity_mps2, si_units);
  const bool from_file = j.contains("path");
  if (from_file == (j.contains("time") || j.contains("values"))) {
    throw SpecError(path, "give either \"path\" (a CSV of t, value) or inline \"time\" and \"values\"");
  }
  if (from_file) {
    const std::filesystem::path file = base_dir / get_string(j, "path", path);
    RecordReadOptions ro;
    ro.format = RecordFormat::TwoColumn;
    ro.units = AccelUnits::MetresPerSecond2;  // factor 1: the channel's own units apply below
    if (j.contains("column")) ro.column = whole_or(j, "column", path, 1, Range{1, 1000});
    try {
      const GroundMotion g = read_two_column(file, ro);
      m.time_s = g.time_s;
      m.values = g.accel_h_mps2;
    } catch (const MotionReadError& e) {
      throw SpecError(join(path, "path"), e.what());
    } catch (const std::invalid_argument& e) {
      throw SpecError(join(path, "path"), file.string() + ": " + e.what());
    }
  } else {
    if (!j.contains("time") || !j.contains("values")) throw SpecError(path, "inline data needs both \"time\" and \"values\"");
    m.time_s = number_list(j, "time", path);
    m.values = number_list(j, "values", path);
    if (m.time_s.size() != m.values.size()) {
      throw SpecError(join(path, "values"), std::to_string(m.values.size()) + " values but " + std::to_string(m.time_s.size()) +
                                                " times in " + join(path, "time") + "; they must have the same length");
    }
  }
  for (double& v : m.values) v *= factor;
  m.weight = j.contains("weight") ? get_positive(j, "weight", path) : 1.0;
  if (j.contains("sampling")) {
    const std::string s = get_string(j, "sampling", path);
    if (s == "average") m.interval_average = true;
    else if (s == "point") m.interval_average = false;
    else throw SpecError(join(path, "sampling"), "unknown value \"" + s + "\"; accepted: \"average\", \"point\"");
  }
  return m;
}

FreeParameter parse_free(const json& j, const std::string& path, CalibrationParameter p) {
  require_object(j, path);
  reject_unknown_keys(j, path, spec_tables::free_parameter_keys());
  FreeParameter f;
  f.parameter = p;
  f.lower = get_number(j, "min", path);
  f.upper = get_number(j, "max", path);
  if (!(f.lower < f.upper)) throw SpecError(path, "min " + num(f.lower) + " must be below max " + num(f.upper));
  f.start = get_number_or(j, "start", path, 0.5 * (f.lower + f.upper));
  if (f.start < f.lower || f.start > f.upper) {
    throw SpecError(join(path, "start"), num(f.start) + " is outside the bounds [" + num(f.lower) + ", " + num(f.upper) + "]");
  }
  return f;
}

// validate(CalibrationProblem) messages start with a JSON-like path ("measured[0].values[7]: ...").
[[noreturn]] void rethrow_as_spec_error(const std::invalid_argument& e) {
  const std::string what = e.what();
  const std::size_t colon = what.find(": ");
  if (colon != std::string::npos && what.find(' ') > colon) throw SpecError(what.substr(0, colon), what.substr(colon + 2));
  throw SpecError("", what);
}

}  // namespace

CalibrateSpec parse_calibrate_spec(const json& spec, const std::filesystem::path& base_dir) {
  if (!spec.is_object()) throw SpecError("", "a spec must be a JSON object {...} at the top level");
  reject_unknown_keys(spec, "", spec_tables::calibrate_keys());
  check_plinth_version(spec);
  if (spec.contains("description") && !spec.at("description").is_string()) throw SpecError("description", "must be a string");
  for (const char* key : {"object", "surface", "motion", "measured", "free"}) {
    if (!spec.contains(key)) throw SpecError(key, "is required");
  }
  CalibrateSpec out;
  CalibrationProblem& pr = out.problem;
  pr.body = parse_body(spec.at("object"), "object");
  pr.surface = parse_surface(spec.at("surface"), "surface");
  check_motion_reading_memory(spec, base_dir);  // before the motion is read (run_files.hpp)
  const std::vector<GroundMotion> motions = parse_motions(spec, base_dir, parse_run_gravity(spec));  // one g per run
  if (motions.size() != 1) throw SpecError("motion", "a calibration needs exactly one base motion (the test's), got " + std::to_string(motions.size()));
  // A shaking-table test drives one axis and measures the response along it: a pair's second
  // component has no measured counterpart to fit, so it is refused rather than projected.
  if (motions.front().is_pair()) {
    throw SpecError("motion", "a \"pair\" (two horizontal components) cannot be calibrated: a shaking-table test is "
                              "one axis; give the table's motion along the measured axis (one component)");
  }
  pr.motion = motions.front();

  if (spec.contains("options")) {
    const json& o = require_object(spec.at("options"), "options");
    const std::vector<std::string> own = names(calibration_own_options());
    json sim = json::object();
    for (const auto& [key, value] : o.items()) {
      if (std::find(own.begin(), own.end(), key) != own.end()) continue;
      if (set_by_calibration(key)) {
        throw SpecError(join("options", key), "is set by the calibration from the measured channels; remove it");
      }
      sim[key] = value;
    }
    try {
      pr.simulation = parse_simulation_options(sim, pr.body, "options");
    } catch (const SpecError& e) {
      // Name the calibration's own keys too when a key is unknown.
      const std::string what = e.what();
      if (what.find("unknown key") != std::string::npos) {
        std::string accepted;
        for (const auto& k : own) accepted += ", \"" + k + "\"";
        throw SpecError("", what + " (calibration options" + accepted + ")");
      }
      throw;
    }
    CalibrationOptions& co = out.options;
    co.multi_starts = whole_or(o, "multi_starts", "options", co.multi_starts, ranges::kMultiStarts);
    co.prescan_points = whole_or(o, "prescan_points", "options", co.prescan_points, ranges::kPrescanPoints);
    co.max_iterations = whole_or(o, "max_iterations", "options", co.max_iterations, ranges::kMaxIterations);
    co.oversample = whole_or(o, "oversample", "options", co.oversample, ranges::kOversample);
    // JSON has no infinity: "positive" is the whole of (0, inf) here.
    if (o.contains("tolerance")) co.tolerance = get_positive(o, "tolerance", "options");
    if (o.contains("fd_relative_step")) {
      co.fd_relative_step = get_positive(o, "fd_relative_step", "options");
      if (!ranges::kFdRelativeStep.contains(co.fd_relative_step)) {
        throw SpecError("options.fd_relative_step",
                        "must be in " + ranges::kFdRelativeStep.text() + ", got " + num(co.fd_relative_step));
      }
    }
    co.identifiability_tol = get_number_or(o, "identifiability_tol", "options", co.identifiability_tol);
    if (!ranges::kIdentifiabilityTol.contains(co.identifiability_tol)) {
      throw SpecError("options.identifiability_tol", "must be zero or positive, got " + num(co.identifiability_tol));
    }
  }

  const json& measured = spec.at("measured");
  if (!measured.is_array() || measured.empty()) throw SpecError("measured", "must be a non-empty list of channels");
  for (std::size_t i = 0; i < measured.size(); ++i) {
    std::string units;
    pr.measured.push_back(parse_measured(measured[i], index_path("measured", i), pr.body, base_dir,
                                         pr.simulation.gravity_mps2, units));
    out.units.push_back(units);
  }

  const json& free = require_object(spec.at("free"), "free");
  reject_unknown_keys(free, "free", spec_tables::free_keys());
  for (const auto& [kind, key] : kCalibrationParameterNames) {
    if (free.contains(key)) pr.free.push_back(parse_free(free.at(key), join("free", key), kind));
  }
  if (pr.free.empty()) throw SpecError("free", "no free parameter; give at least one of " + quoted_names<CalibrationParameter>());

  if (spec.contains("window")) {
    const json& w = require_object(spec.at("window"), "window");
    reject_unknown_keys(w, "window", spec_tables::window_keys());
    pr.window_start_s = get_number_or(w, "start", "window", pr.window_start_s);
    pr.window_end_s = get_number_or(w, "end", "window", pr.window_end_s);
    if (!(pr.window_start_s < pr.window_end_s)) throw SpecError("window", "end must be after start");
  }
  if (spec.contains("filter")) {
    const json& f = require_object(spec.at("filter"), "filter");
    reject_unknown_keys(f, "filter", spec_tables::filter_keys());
    pr.lowpass_hz = get_positive(f, "lowpass_hz", "filter");
  }
  try {
    validate(pr);
    validate(out.options);
  } catch (const std::invalid_argument& e) {
    rethrow_as_spec_error(e);
  }
  return out;
}

CalibrateSpec load_calibrate_spec(const std::filesystem::path& path) {
  const json spec = read_json_file(path);
  return parse_calibrate_spec(spec, path.parent_path().empty() ? std::filesystem::path(".") : path.parent_path());
}

}  // namespace plinth::cli
