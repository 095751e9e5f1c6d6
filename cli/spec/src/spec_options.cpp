#include "plinth/spec/spec_options.hpp"

#include <sys/statvfs.h>

#include <algorithm>
#include <cmath>
#include <cctype>
#include <limits>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "plinth/spec/result_json.hpp"
#include "plinth/spec/spec.hpp"
#include "plinth/spec/spec_tables.hpp"
#include "plinth/spec/spec_version.hpp"
#include "plinth/spec/input_checks.hpp"
#include "plinth/solver/simulation_ranges.hpp"

namespace plinth::cli {

using nlohmann::json;
using namespace plinth::json_fields;
using namespace plinth::spec_keys;
namespace ranges = plinth::simulation_ranges;

namespace spec_tables {

const Keys& simulate_keys() {
  static const Keys keys{
      {.name = "description", .type = kString, .about = "free text, ignored"},
      {.name = "object", .type = kObject, .required = true, .about = "the body"},
      {.name = "surface", .type = kObject, .required = true, .about = "the pad / base surface"},
      {.name = "motion", .type = kObject, .about = "one ground motion; exactly one of motion and motions"},
      {.name = "motions", .type = kArray | kString | kObject, .about = "several motions, \"default\", or {\"site\" | \"list\", \"floor\"}"},
      {.name = "options", .type = kObject, .about = "simulation options"},
      {.name = "initial", .type = kObject, .about = "initial state"},
      with_range({.name = "orientation", .type = kNumber, .unit = "degrees",
                  .about = "the object's known angle to a motion pair's first component"},
                 orientation_ranges::kOrientation),
      {.name = "orientations", .type = kObject, .about = "the sweep over [0, 180) degrees: both footprint axes at each"},
      spec_meta_keys()[0], spec_meta_keys()[1],  // "$schema", "plinth_version"
  };
  return keys;
}

const Keys& simulate_orientations_keys() {
  static const Keys keys{
      with_range({.name = "step", .type = kNumber, .unit = "degrees"}, orientation_ranges::kStep),
  };
  return keys;
}

const Keys& options_keys() {
  static const Keys keys{
      with_range({.name = "rtol", .type = kNumber, .about = "integrator relative tolerance"}, ranges::kRtol),
      with_range({.name = "atol", .type = kNumber, .about = "absolute tolerance (rad, m and their rates)"}, ranges::kAtol),
      with_range({.name = "event_tol", .type = kNumber, .unit = "s", .about = "event times located to within this"}, ranges::kEventTol),
      with_range({.name = "max_events", .type = kInteger, .about = "the run stops with event_cap_reached after this many events"},
                 ranges::kMaxEvents),
      {.name = "rocking", .type = kString, .values = {"nonlinear", "linearized"}, .about = "rocking equations"},
      with_range({.name = "gravity", .type = kNumber, .unit = "m/s^2", .about = "g for the whole run (every value given in g)"},
                 ranges::kGravity),
      with_range({.name = "overturn_angle", .type = kNumber, .unit = "rad", .about = "|theta| at which the body counts as overturned"},
                 ranges::kOverturnAngle),
      {.name = "stop_on_overturn", .type = kBoolean},
      {.name = "stop_at_first_uplift", .type = kBoolean},
      with_range({.name = "after_motion", .type = kNumber, .unit = "s", .about = "zero base motion after the record until rest, at most this long"},
                 ranges::kAfterMotion),
      with_range({.name = "zeno_tail", .type = kNumber, .unit = "s"}, ranges::kZenoTail),
      {.name = "events", .type = kBoolean, .about = "report the events list"},
      {.name = "points", .type = kArray, .about = "body points {\"name\", \"x\", \"y\"} whose acceleration is tracked"},
      {.name = "histories", .type = kArray, .about = "time-history channel names"},
      with_range({.name = "history_dt", .type = kNumber, .unit = "s", .about = "output grid step; 0 = the motion's first sample step"},
                 ranges::kHistoryDt),
  };
  return keys;
}

// Physical ranges (docs/spec.md, Ranges), simulation_ranges beside SimulationOptions.
const Keys& initial_keys() {
  static const Keys keys{
      {.name = "theta", .type = kNumber, .unit = "rad", .about = "|theta| below overturn_angle"},
      with_range({.name = "theta_dot", .type = kNumber, .unit = "rad/s"}, ranges::kInitialThetaDot),
      with_range({.name = "x", .type = kNumber, .unit = "m"}, ranges::kInitialX),
      with_range({.name = "x_dot", .type = kNumber, .unit = "m/s", .about = "relative to the base"}, ranges::kInitialXDot),
  };
  return keys;
}

const Keys& point_keys() {
  static const Keys keys{
      {.name = "name", .type = kString, .required = true, .about = "unique; not cg or ground"},
      {.name = "x", .type = kNumber, .required = true, .unit = "m", .about = "body frame, from the base below the CG"},
      {.name = "y", .type = kNumber, .required = true, .unit = "m"},
  };
  return keys;
}

}  // namespace spec_tables

namespace {

// A number in [0, inf) (range); JSON has no infinity, so only the lower end can be crossed.
double non_negative_or(const json& j, const std::string& key, const std::string& path, double fallback, const Range& range) {
  const double x = get_number_or(j, key, path, fallback);
  if (!range.contains(x)) throw SpecError(join(path, key), "must be zero or positive, got " + num(x));
  return x;
}

double positive_or(const json& j, const std::string& key, const std::string& path, double fallback) {
  return j.contains(key) ? get_positive(j, key, path) : fallback;
}

double gravity_or(const json& j, const std::string& path, double fallback) {
  if (!j.contains("gravity")) return fallback;
  const double g = get_positive(j, "gravity", path);
  const Range& r = ranges::kGravity;
  if (!r.contains(g)) {
    throw SpecError(join(path, "gravity"), num(g) + " m/s^2 is outside the accepted range [" + num(r.min) + ", " +
                                               num(r.max) + "] m/s^2 (docs/spec.md, Ranges); it is g in m/s^2, "
                                               "not in g");
  }
  return g;
}

// Integers may be written 200000 or 2e5; anything with a fraction is an error.
int positive_int_or(const json& j, const std::string& key, const std::string& path, int fallback, const Range& range) {
  if (!j.contains(key)) return fallback;
  const double x = get_number(j, key, path);
  if (x != std::floor(x) || !range.contains(x)) {
    throw SpecError(join(path, key), "must be a positive whole number, got " + num(x));
  }
  return static_cast<int>(x);
}

std::vector<BodyPoint> parse_points(const json& j, const std::string& path) {
  if (!j.is_array()) throw SpecError(path, "must be a list of {\"name\", \"x\", \"y\"} objects");
  std::vector<BodyPoint> points;
  for (std::size_t i = 0; i < j.size(); ++i) {
    const std::string p = path + "[" + std::to_string(i) + "]";
    require_object(j[i], p);
    reject_unknown_keys(j[i], p, spec_tables::point_keys());
    BodyPoint bp;
    bp.name = get_string(j[i], "name", p);
    if (bp.name.empty()) throw SpecError(join(p, "name"), "must not be empty");
    // "cg" and "ground" would make "<name>_acceleration" ambiguous with the built-in channels.
    if (bp.name == "cg" || bp.name == "ground") {
      throw SpecError(join(p, "name"), "\"" + bp.name + "\" is reserved (cg_acceleration / ground_acceleration are "
                                       "built-in channels); choose another name");
    }
    if (std::any_of(points.begin(), points.end(), [&](const BodyPoint& q) { return q.name == bp.name; })) {
      throw SpecError(join(p, "name"), "\"" + bp.name + "\" is used by an earlier point; names must be unique");
    }
    bp.x_m = get_number(j[i], "x", p);
    bp.y_m = get_number(j[i], "y", p);
    points.push_back(bp);
  }
  return points;
}

// Held in memory, the histories may have at most this many values (rows x columns, over all
// motions): 160 MB of doubles and about 0.5 GB of CSV text. A mistyped history_dt (1e-9)
// would otherwise grow gigabytes. Streamed to a file (simulate --histories) they take a few MB
// of memory whatever their length, and check_history_disk_space bounds them instead.
constexpr double kMaxHistoryValues = 2e7;

void check_history_size(const SimulateSpec& spec, HistoryStorage storage) {
  const SimulationOptions& o = spec.options;
  if (o.histories.empty() || storage == HistoryStorage::Streamed) return;
  const double values = history_size(spec).values;
  if (values > kMaxHistoryValues) {
    throw SpecError(o.history_dt_s > 0 ? "options.history_dt" : "options.histories",
                    "the histories would hold about " + num(std::round(values)) + " values (rows x columns" +
                        (spec.motions.size() > 1 ? ", over " + std::to_string(spec.motions.size()) + " motions" : "") +
                        "); at most " + num(kMaxHistoryValues) + " are kept in memory: increase history_dt, request fewer "
                        "channels or shorten after_motion (`plinth simulate --histories FILE` streams them to the file "
                        "and has no such limit)");
  }
}

// The checks that no single section can make.
void check_across_sections(const SimulateSpec& spec, HistoryStorage storage) {
  check_history_size(spec, storage);
  // A start tilt beyond the point of no return is a spec mistake, not a result.
  if (std::abs(spec.options.initial.theta) >= spec.options.overturn_angle_rad) {
    throw SpecError("initial.theta", num(spec.options.initial.theta) + " rad is at or beyond overturn_angle " +
                                         num(spec.options.overturn_angle_rad) + " rad");
  }
  try {
    validate(spec.options);
  } catch (const std::invalid_argument& e) {
    // The solver says "<key> must ...": put the spec's JSON path in front instead.
    const std::string what = e.what();
    const auto space = what.find(' ');
    const std::string key = what.substr(0, space);
    if (key.starts_with("initial.")) throw SpecError(key, what.substr(space + 1));
    if (space != std::string::npos && std::all_of(key.begin(), key.end(), [](char c) { return std::islower(c) || c == '_'; })) {
      throw SpecError("options." + key, what.substr(space + 1));
    }
    throw SpecError("options", what);
  }
}

}  // namespace

SimulationOptions parse_simulation_options(const json& j, const RigidBody& body, const std::string& path) {
  require_object(j, path);
  reject_unknown_keys(j, path, spec_tables::options_keys());
  SimulationOptions o;
  o.rtol = positive_or(j, "rtol", path, o.rtol);
  // The ranges of docs/spec.md, checked here so that the message names the key.
  if (!ranges::kRtol.contains(o.rtol)) throw SpecError(join(path, "rtol"), "must be in (0, 1), got " + num(o.rtol));
  if (j.contains("atol")) o.atol = positive_or(j, "atol", path, 0.0);
  if (j.contains("event_tol")) o.event_tol_s = positive_or(j, "event_tol", path, 0.0);
  o.max_events = positive_int_or(j, "max_events", path, o.max_events, ranges::kMaxEvents);
  if (j.contains("rocking")) {
    const std::string r = get_string(j, "rocking", path);
    const auto rocking = from_string<RockingModel>(r);
    if (!rocking) throw SpecError(join(path, "rocking"), "unknown value \"" + r + "\"; accepted: " + quoted_names<RockingModel>());
    o.rocking = *rocking;
  }
  o.gravity_mps2 = gravity_or(j, path, o.gravity_mps2);
  o.overturn_angle_rad = positive_or(j, "overturn_angle", path, o.overturn_angle_rad);
  if (!ranges::kOverturnAngle.contains(o.overturn_angle_rad)) {
    throw SpecError(join(path, "overturn_angle"), "must be in (0, pi/2] rad, got " + num(o.overturn_angle_rad));
  }
  o.stop_on_overturn = get_bool_or(j, "stop_on_overturn", path, o.stop_on_overturn);
  o.stop_at_first_uplift = get_bool_or(j, "stop_at_first_uplift", path, o.stop_at_first_uplift);
  o.after_motion_s = non_negative_or(j, "after_motion", path, o.after_motion_s, ranges::kAfterMotion);
  o.zeno_tail_s = non_negative_or(j, "zeno_tail", path, o.zeno_tail_s, ranges::kZenoTail);
  o.record_events = get_bool_or(j, "events", path, o.record_events);
  if (j.contains("points")) o.points = parse_points(j.at("points"), join(path, "points"));
  o.history_dt_s = non_negative_or(j, "history_dt", path, o.history_dt_s, ranges::kHistoryDt);

  if (j.contains("histories")) {
    const std::string hp = join(path, "histories");
    const json& h = j.at("histories");
    if (!h.is_array()) throw SpecError(hp, "must be a list of channel names");
    std::vector<std::string> seen;
    for (std::size_t i = 0; i < h.size(); ++i) {
      const std::string p = hp + "[" + std::to_string(i) + "]";
      if (!h[i].is_string()) throw SpecError(p, "must be a channel name (a string)");
      const std::string name = h[i].get<std::string>();
      if (std::find(seen.begin(), seen.end(), name) != seen.end()) {
        throw SpecError(p, "\"" + name + "\" is requested twice");
      }
      seen.push_back(name);
      if (const auto builtin = from_string<Channel>(name)) {
        o.histories.push_back({*builtin, -1});
        continue;
      }
      const std::string suffix = "_acceleration";
      if (name.size() > suffix.size() && name.ends_with(suffix)) {
        const std::string point = name.substr(0, name.size() - suffix.size());
        auto it = std::find_if(o.points.begin(), o.points.end(), [&](const BodyPoint& q) { return q.name == point; });
        if (it == o.points.end() && point == "top") {
          // The top-face centre, where the seed's accelerometer sat (seed eq. 2.7-2.9).
          o.points.push_back({"top", 0.0, body.top_height_m});
          it = o.points.end() - 1;
        }
        if (it != o.points.end()) {
          o.histories.push_back({Channel::PointAcceleration, static_cast<int>(it - o.points.begin())});
          continue;
        }
      }
      std::string accepted = quoted_names<Channel>() + ", \"top_acceleration\"";
      for (const auto& q : o.points) {
        if (q.name != "top") accepted += ", \"" + q.name + "_acceleration\"";
      }
      throw SpecError(p, "unknown channel \"" + name + "\"; accepted: " + accepted);
    }
  }
  return o;
}

double parse_run_gravity(const json& spec) {
  if (!spec.is_object() || !spec.contains("options") || !spec.at("options").is_object()) return kStandardGravity;
  return gravity_or(spec.at("options"), "options", kStandardGravity);
}

InitialState parse_initial_state(const json& j, const std::string& path) {
  require_object(j, path);
  const Keys& keys = spec_tables::initial_keys();
  reject_unknown_keys(j, path, keys);
  const auto bounded = [&](const char* name) {
    const Key& k = key(keys, name);
    const double x = get_number_or(j, name, path, 0.0);
    if (!(x >= k.min && x <= k.max)) {
      const std::string unit(k.unit);
      throw SpecError(join(path, name), num(x) + " " + unit + " is outside the accepted range [" + num(k.min) + ", " +
                                            num(k.max) + "] " + unit + " (docs/spec.md, Ranges)");
    }
    return x;
  };
  InitialState s;
  s.theta = get_number_or(j, "theta", path, 0.0);  // bounded by overturn_angle (check_across_sections)
  s.theta_dot = bounded("theta_dot");
  s.x = bounded("x");
  s.x_dot = bounded("x_dot");
  return s;
}

const std::vector<std::string>& simulate_spec_keys() {
  static const std::vector<std::string> keys = names(spec_tables::simulate_keys());
  return keys;
}

bool parse_placement(const json& spec, OrientationSweep& sweep, const spec_keys::Keys& orientations_keys) {
  if (spec.contains("orientation") && spec.contains("orientations")) {
    throw SpecError("orientation", "give \"orientation\" (the known angle) or \"orientations\" (the sweep), not both");
  }
  if (spec.contains("orientation")) {
    const double psi = get_number(spec, "orientation", "");
    if (!orientation_ranges::kOrientation.contains(psi)) throw SpecError("orientation", num(psi) + " is outside [-360, 360] degrees");
    sweep.fixed_deg = psi;
  }
  if (spec.contains("orientations")) {
    const std::string path = "orientations";
    const json& j = spec.at(path);
    require_object(j, path);
    reject_unknown_keys(j, path, orientations_keys);
    const double step = get_number_or(j, "step", path, sweep.step_deg);
    if (!orientation_ranges::kStep.contains(step)) throw SpecError(join(path, "step"), num(step) + " is outside [0.5, 90] degrees");
    sweep.step_deg = step;
  }
  return spec.contains("orientation") || spec.contains("orientations");
}

bool is_oriented(const SimulateSpec& spec) {
  if (spec.depth_body || spec.placement_given) return true;
  return std::any_of(spec.motions.begin(), spec.motions.end(), [](const GroundMotion& m) { return m.is_pair(); });
}

SimulateSpec parse_simulate_spec(const json& spec, const std::filesystem::path& base_dir, HistoryStorage storage) {
  if (!spec.is_object()) throw SpecError("", "a spec must be a JSON object {...} at the top level");
  reject_unknown_keys(spec, "", simulate_spec_keys());
  check_plinth_version(spec);
  if (spec.contains("description") && !spec.at("description").is_string()) {
    throw SpecError("description", "must be a string (free text)");
  }
  if (!spec.contains("object")) throw SpecError("object", "is required: {\"shape\": \"block\" | \"body\", ...}");
  if (!spec.contains("surface")) throw SpecError("surface", "is required: {\"mu_s\": ..., ...}");
  SimulateSpec out;
  BodyAxes axes = parse_body_axes(spec.at("object"), "object");
  out.body = axes.width;
  out.depth_body = axes.depth;
  out.placement_given = parse_placement(spec, out.placement, spec_tables::simulate_orientations_keys());
  out.surface = parse_surface(spec.at("surface"), "surface");
  check_motion_reading_memory(spec, base_dir);  // before any motion is read
  out.motions = parse_motions(spec, base_dir, parse_run_gravity(spec));
  out.motion_list = spec.contains("motions");
  if (spec.contains("options")) out.options = parse_simulation_options(spec.at("options"), out.body, "options");
  if (spec.contains("initial")) out.options.initial = parse_initial_state(spec.at("initial"), "initial");
  check_across_sections(out, storage);
  return out;
}

void reparse_sections(SimulateSpec& spec, const json& sections) {
  reject_unknown_keys(sections, "", simulate_spec_keys());
  // Keys come in alphabetical order (initial, object, options, surface): the body is read
  // before the options that depend on it, and a re-read of the options keeps the start state.
  for (const auto& [key, value] : sections.items()) {
    if (key == "object") {
      BodyAxes axes = parse_body_axes(value, "object");
      spec.body = axes.width;
      spec.depth_body = axes.depth;
    } else if (key == "surface") {
      spec.surface = parse_surface(value, "surface");
    } else if (key == "options") {
      const InitialState initial = spec.options.initial;
      spec.options = parse_simulation_options(value, spec.body, "options");
      spec.options.initial = initial;
    } else if (key == "initial") {
      spec.options.initial = parse_initial_state(value, "initial");
    } else if (key == "orientation" || key == "orientations") {  // a sweep over the placement
      spec.placement = OrientationSweep{};
      spec.placement_given = parse_placement(json{{key, value}}, spec.placement, spec_tables::simulate_orientations_keys());
    } else {
      throw std::logic_error("reparse_sections: \"" + key + "\" is not a section it re-reads");
    }
  }
  check_across_sections(spec, HistoryStorage::InMemory);  // a sweep's rows keep theirs in memory
}

SimulateSpec load_simulate_spec(const std::filesystem::path& path, HistoryStorage storage) {
  const json spec = read_json_file(path);
  return parse_simulate_spec(spec, path.parent_path().empty() ? std::filesystem::path(".") : path.parent_path(), storage);
}

HistorySize history_size(const SimulateSpec& spec) {
  const SimulationOptions& o = spec.options;
  HistorySize size;
  if (o.histories.empty()) return size;
  for (const GroundMotion& m : spec.motions) {
    if (m.size() < 2) continue;
    const double dt = o.history_dt_s > 0 ? o.history_dt_s : m.time_s[1] - m.time_s[0];
    const double span = m.time_s.back() - m.time_s.front() + o.after_motion_s;
    const double rows = span / dt + 1;
    size.rows += rows;
    size.values += rows * static_cast<double>(o.histories.size() + 1);
    // %.17g of a negative double with a three-digit exponent is 24 characters, and a separator.
    size.csv_bytes += rows * (25.0 * static_cast<double>(o.histories.size() + 1) +
                              (spec.motion_list ? static_cast<double>(csv_field(m.name).size()) + 1 : 0.0));
  }
  return size;
}

HistorySize check_history_disk_space(const SimulateSpec& spec, const std::filesystem::path& file) {
  namespace fs = std::filesystem;
  const HistorySize size = history_size(spec);
  if (size.rows == 0) return size;
  std::error_code ec;
  // A device or FIFO (a pipe into a compressor, /dev/null) takes the rows as they come.
  const fs::file_status st = fs::status(file, ec);
  if (fs::exists(st) && !fs::is_regular_file(st)) return size;
  fs::path folder = fs::absolute(file, ec).parent_path();
  struct statvfs vfs {};
  if (::statvfs(folder.c_str(), &vfs) != 0) return size;  // check_outputs has reported a missing folder
  const double free = static_cast<double>(vfs.f_bavail) * static_cast<double>(vfs.f_frsize);
  // Several threads stream motions to part files beside it that are appended as they finish:
  // at worst the file and its largest part at once.
  double largest = 0;
  for (const GroundMotion& m : spec.motions) {
    SimulateSpec one = spec;
    one.motions = {m};
    largest = std::max(largest, history_size(one).csv_bytes);
  }
  const double need = size.csv_bytes + (spec.motions.size() > 1 ? largest : 0.0);
  if (need > free) {
    throw SpecError(spec.options.history_dt_s > 0 ? "options.history_dt" : "options.histories",
                    "the histories would write about " + num(std::round(size.rows)) + " rows, up to " + bytes_text(need) +
                        " of CSV, and " + folder.string() + " has " + bytes_text(free) +
                        " free: increase history_dt, request fewer channels, or give --histories a pipe (e.g. "
                        "--histories >(gzip > h.csv.gz))");
  }
  return size;
}

}  // namespace plinth::cli
