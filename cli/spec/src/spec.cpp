#include "plinth/spec/spec.hpp"

#include <algorithm>
#include <charconv>
#include <cctype>
#include <cerrno>
#include <cstring>
#include <string_view>
#include <cmath>
#include <fstream>
#include <functional>
#include <limits>
#include <set>
#include <sstream>

#include "plinth/objects/default_set.hpp"
#include "plinth/objects/generators.hpp"
#include "plinth/objects/motion_pair.hpp"
#include "plinth/objects/motion_readers.hpp"
#include "plinth/objects/number_text.hpp"
#include "plinth/spec/spec_keys.hpp"

namespace plinth {

using nlohmann::json;

namespace json_fields {

std::string index_path(const std::string& path, std::size_t i) { return path + "[" + std::to_string(i) + "]"; }

// The shortest text that reads back to the same double: "0.30000000000000004" rather than
// a misleading "0.3", and "1e+300" rather than 301 digits.
std::string num(double x) { return number_text(x, NanSign::Hidden); }

std::string join(const std::string& path, const std::string& key) {
  return path.empty() ? key : path + "." + key;
}

namespace {

std::string type_name(const json& j) {
  switch (j.type()) {
    case json::value_t::null: return "null";
    case json::value_t::boolean: return "a boolean";
    case json::value_t::string: return "a string";
    case json::value_t::array: return "a list";
    case json::value_t::object: return "an object";
    case json::value_t::binary: return "binary data";
    case json::value_t::discarded: return "nothing";
    default: return "a number";
  }
}

std::string quoted_list(const std::vector<std::string>& items) {
  std::string out;
  for (const auto& item : items) out += (out.empty() ? "\"" : ", \"") + item + "\"";
  return out;
}

}  // namespace

void reject_unknown_keys(const json& j, const std::string& path, const std::vector<std::string>& allowed) {
  if (!j.is_object()) return;
  for (const auto& item : j.items()) {
    if (std::find(allowed.begin(), allowed.end(), item.key()) == allowed.end()) {
      throw SpecError(join(path, item.key()), "unknown key; accepted keys here: " + quoted_list(allowed));
    }
  }
}

const json& require_object(const json& j, const std::string& path) {
  if (!j.is_object()) throw SpecError(path, "must be an object {...}, got " + type_name(j));
  return j;
}

namespace {

double as_number(const json& v, const std::string& path) {
  if (!v.is_number()) throw SpecError(path, "must be a number, got " + type_name(v));
  const double x = v.get<double>();
  // JSON has no NaN/inf, but 1e400 parses to inf: reject it here rather than downstream.
  if (!std::isfinite(x)) throw SpecError(path, "must be a finite number");
  return x;
}

}  // namespace

double get_number(const json& j, const std::string& key, const std::string& path) {
  if (!j.contains(key)) throw SpecError(join(path, key), "is required (a number)");
  return as_number(j.at(key), join(path, key));
}

double get_number_or(const json& j, const std::string& key, const std::string& path, double fallback) {
  if (!j.contains(key)) return fallback;
  return as_number(j.at(key), join(path, key));
}

double get_positive(const json& j, const std::string& key, const std::string& path) {
  const double x = get_number(j, key, path);
  if (!(x > 0.0)) throw SpecError(join(path, key), "must be positive, got " + number_text(x, Significant{6}));
  return x;
}

bool get_bool_or(const json& j, const std::string& key, const std::string& path, bool fallback) {
  if (!j.contains(key)) return fallback;
  const json& v = j.at(key);
  if (!v.is_boolean()) throw SpecError(join(path, key), "must be true or false, got " + type_name(v));
  return v.get<bool>();
}

std::string get_string(const json& j, const std::string& key, const std::string& path) {
  if (!j.contains(key)) throw SpecError(join(path, key), "is required (a string)");
  const json& v = j.at(key);
  if (!v.is_string()) throw SpecError(join(path, key), "must be a string, got " + type_name(v));
  return v.get<std::string>();
}

double get_non_negative_or(const json& j, const std::string& key, const std::string& path, double fallback) {
  const double x = get_number_or(j, key, path, fallback);
  if (x < 0.0) throw SpecError(join(path, key), "must be zero or positive, got " + num(x));
  return x;
}

}  // namespace json_fields

namespace {

using namespace json_fields;

// Optional positive number: absent -> nullopt.
std::optional<double> opt_positive(const json& j, const std::string& key, const std::string& path) {
  if (!j.contains(key)) return std::nullopt;
  return get_positive(j, key, path);
}

// A message from the objects' own validation, in the spec's words: the library names its
// fields with units (inertia_cg_kgm2), the spec does not (inertia).
std::string in_spec_words(std::string what) {
  static const std::vector<std::pair<std::string, std::string>> names{
      {"half_width_left_m", "half_width_left"}, {"half_width_right_m", "half_width_right"},
      {"cg_height_m", "cg_height"}, {"top_height_m", "top_height"}, {"inertia_cg_kgm2", "inertia"},
      {"mass_kg", "mass"}, {"width_m", "width"}, {"height_m", "height"},
      {"accel_h_mps2", "accel (after units and scale)"}, {"accel_v_mps2", "accel_v (after units and scale)"},
      {"time_s", "time"}, {"dt_s", "dt"}, {"t0_s", "start"}, {"start_s", "start"}, {"target_pga_mps2", "pga"},
      {"s0_m2_s3", "s0"}, {"omega_g_rad_s", "omega_g"}, {"duration_s", "duration"}, {"ramp_s", "ramp"},
      {"rise_s", "rise"}, {"decay_per_s", "decay"}, {"total_s", "duration"}, {"frequency_hz", "frequency"},
      {"displacement_amplitude_m", "displacement_amplitude"},
      {"acceleration_amplitude_mps2", "acceleration_amplitude"}};
  for (const auto& [internal, key] : names) {
    for (std::size_t at = what.find(internal); at != std::string::npos; at = what.find(internal, at + key.size())) {
      const bool word_start = at == 0 || !(std::isalnum(static_cast<unsigned char>(what[at - 1])) || what[at - 1] == '_');
      const std::size_t end = at + internal.size();
      const bool word_end = end == what.size() || !(std::isalnum(static_cast<unsigned char>(what[end])) || what[end] == '_');
      if (word_start && word_end) what.replace(at, internal.size(), key);
    }
  }
  return what;
}

// --- JSON text ------------------------------------------------------------------------

struct Frame {
  bool is_array = false;
  std::size_t index = 0;
  std::string key;
  std::set<std::string> keys;
};

std::string frames_path(const std::vector<Frame>& frames) {
  std::string out;
  for (const auto& f : frames) {
    if (f.is_array) {  // appended piecewise: gcc 12 warns (-Wrestrict, falsely) on "[" + string
      out += '[';
      out += std::to_string(f.index);
      out += ']';
    }
    else if (!f.key.empty()) out = join(out, f.key);
  }
  return out;
}

// No list in a spec may hold more than 1e7 entries (docs/spec.md): checked while parsing,
// because a JSON tree costs about 35 bytes per number (5e7 inline samples took 1.7 GB and 32 s
// before the motion's own sample cap could refuse them). Longer records belong in a file.
constexpr std::size_t kMaxListEntries = 10'000'000;

void element_done(std::vector<Frame>& frames) {
  if (!frames.empty() && frames.back().is_array && ++frames.back().index > kMaxListEntries) {
    std::vector<Frame> outer(frames.begin(), frames.end() - 1);
    throw SpecError(frames_path(outer), "has more than " + std::to_string(kMaxListEntries) +
                                            " entries; no list in a spec may be longer (put a longer record in a file)");
  }
}

}  // namespace

json parse_json_text(const std::string& text, const std::string& origin) {
  // nlohmann keeps the last of duplicate keys silently; a duplicate is as much a typo as an
  // unknown key, so the parser callback tracks the keys of every open object.
  std::vector<Frame> frames;
  auto callback = [&](int /*depth*/, json::parse_event_t event, json& parsed) {
    switch (event) {
      case json::parse_event_t::object_start: frames.push_back(Frame{}); break;
      case json::parse_event_t::array_start: frames.push_back(Frame{true, 0, {}, {}}); break;
      case json::parse_event_t::key: {
        const std::string key = parsed.get<std::string>();
        if (!frames.back().keys.insert(key).second) {
          frames.back().key = key;
          throw SpecError(frames_path(frames), "duplicate key in " + origin + "; give each key once");
        }
        frames.back().key = key;
        break;
      }
      case json::parse_event_t::object_end:
      case json::parse_event_t::array_end:
        frames.pop_back();
        element_done(frames);
        break;
      case json::parse_event_t::value: element_done(frames); break;
    }
    return true;
  };
  try {
    return json::parse(text, callback);
  } catch (const json::parse_error& e) {
    // Byte offset -> line and column for the message (nlohmann counts from 1).
    const std::size_t at = std::min<std::size_t>(e.byte > 0 ? e.byte - 1 : 0, text.size());
    std::size_t line = 1, column = 1;
    for (std::size_t i = 0; i < at; ++i) {
      if (text[i] == '\n') { ++line; column = 1; } else { ++column; }
    }
    std::string what = e.what();
    // Keep nlohmann's description, drop its "[json.exception.parse_error.101] parse error at ...:" prefix.
    if (const auto colon = what.find(": "); colon != std::string::npos) what = what.substr(colon + 2);
    throw SpecError("", origin + ": invalid JSON at line " + std::to_string(line) + ", column " +
                            std::to_string(column) + ": " + what);
  } catch (const json::out_of_range& e) {
    // e.g. a number too large for a double ("1e400"): nlohmann reports it without a position.
    std::string what = e.what();
    if (const auto bracket = what.find("] "); bracket != std::string::npos) what = what.substr(bracket + 2);
    // The key being read is the last one the callback saw.
    throw SpecError(frames_path(frames), "invalid JSON in " + origin + ": " + what);
  }
}

std::string read_input_file(const std::filesystem::path& path, std::uintmax_t max_bytes) {
  namespace fs = std::filesystem;
  const std::string origin = path.string();
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (ec && ec != std::errc::no_such_file_or_directory) throw SpecError("", origin + ": " + ec.message());
  if (!fs::exists(st)) {
    const bool dangling = fs::is_symlink(fs::symlink_status(path, ec));
    throw SpecError("", origin + (dangling ? ": is a symbolic link to a missing file" : ": no such file"));
  }
  if (fs::is_directory(st)) throw SpecError("", origin + ": is a directory, expected a file");
  if (!fs::is_regular_file(st)) {
    throw SpecError("", origin + ": is not a regular file (a device, FIFO or socket); give a file");
  }
  const std::uintmax_t size = fs::file_size(path, ec);
  if (ec) throw SpecError("", origin + ": cannot read its size: " + ec.message());
  if (size > max_bytes) {
    throw SpecError("", origin + ": is " + std::to_string(size) + " bytes; input files larger than " +
                            std::to_string(max_bytes) + " bytes are refused");
  }
  errno = 0;
  std::ifstream in(path, std::ios::binary);
  if (!in) throw SpecError("", origin + ": cannot be opened for reading: " + std::strerror(errno));
  std::string text(static_cast<std::size_t>(size), '\0');
  in.read(text.data(), static_cast<std::streamsize>(size));
  if (in.bad()) throw SpecError("", origin + ": read error");
  text.resize(static_cast<std::size_t>(in.gcount()));
  return text;
}

json read_json_file(const std::filesystem::path& path) {
  const std::string text = read_input_file(path);
  // Say what the file is rather than where the JSON parser gave up on it.
  const auto starts = [&](std::string_view p) { return std::string_view(text).starts_with(p); };
  if (starts("\xFF\xFE") || starts("\xFE\xFF") || (text.size() >= 2 && (text[0] == '\0' || text[1] == '\0'))) {
    throw SpecError("", path.string() + ": is UTF-16 (or UTF-32) text; save it as UTF-8");
  }
  if (const auto nul = text.find('\0'); nul != std::string::npos) {
    throw SpecError("", path.string() + ": has a NUL byte at offset " + std::to_string(nul) +
                            ": a binary file, not a JSON text");
  }
  return parse_json_text(text, path.string());  // nlohmann skips a UTF-8 byte-order mark
}

// --- object ---------------------------------------------------------------------------

namespace {

// Physical ranges of the object (docs/spec.md "Ranges"): a statue's pedestal to a building, a
// figurine to a machine. Outside them the products the solver forms (m g h, I theta_dot^2)
// stop meaning anything long before they overflow: at mass 1e200 the energies were null
// and the impact count fell from 407 to 2, with exit code 0.
constexpr double kMinLength = 1e-3, kMaxLength = 1e3;  // m
constexpr double kMinMass = 1e-6, kMaxMass = 1e9;       // kg

}  // namespace

namespace spec_keys {

const Keys& block_keys() {
  static const Keys keys{
      {.name = "shape", .type = kString, .required = true, .values = {"block"}, .about = "a uniform rectangular block"},
      {.name = "width", .type = kNumber, .required = true, .min = kMinLength, .max = kMaxLength, .unit = "m", .about = "full width 2b"},
      {.name = "height", .type = kNumber, .required = true, .min = kMinLength, .max = kMaxLength, .unit = "m", .about = "full height 2h"},
      {.name = "mass", .type = kNumber, .required = true, .min = kMinMass, .max = kMaxMass, .unit = "kg", .about = "mass"},
  };
  return keys;
}

const Keys& body_keys() {
  static const Keys keys{
      {.name = "shape", .type = kString, .required = true, .values = {"body"}, .about = "a general planar rigid body"},
      {.name = "half_width_left", .type = kNumber, .required = true, .min = kMinLength, .max = kMaxLength, .unit = "m", .about = "CG to the left base corner"},
      {.name = "half_width_right", .type = kNumber, .required = true, .min = kMinLength, .max = kMaxLength, .unit = "m", .about = "CG to the right base corner"},
      {.name = "cg_height", .type = kNumber, .required = true, .min = kMinLength, .max = kMaxLength, .unit = "m", .about = "height of the CG above the base"},
      {.name = "mass", .type = kNumber, .required = true, .min = kMinMass, .max = kMaxMass, .unit = "kg", .about = "mass"},
      {.name = "inertia", .type = kNumber, .min = 0.0, .min_exclusive = true, .unit = "kg m^2", .about = "moment of inertia about the CG; exactly one of this and radius_of_gyration"},
      {.name = "radius_of_gyration", .type = kNumber, .min = kMinLength, .max = kMaxLength, .unit = "m", .about = "about the CG"},
      {.name = "top_height", .type = kNumber, .min = kMinLength, .max = 2 * kMaxLength, .unit = "m", .about = "height of the top face; default 2 cg_height"},
  };
  return keys;
}

const Keys& depth_profile_keys() {
  static const Keys keys = [] {
    Keys k;
    for (const char* name : {"half_width_left", "half_width_right", "inertia", "radius_of_gyration"}) {
      k.push_back(key(body_keys(), name));
    }
    k[0].required = k[1].required = true;
    return k;
  }();
  return keys;
}

const Keys& block_axes_keys() {
  static const Keys keys = [] {
    Keys k = block_keys();
    k.push_back({.name = "depth", .type = kNumber, .min = kMinLength, .max = kMaxLength, .unit = "m",
                 .about = "full depth: the block seen along its second footprint axis"});
    return k;
  }();
  return keys;
}

const Keys& body_axes_keys() {
  static const Keys keys = [] {
    Keys k = body_keys();
    k.push_back({.name = "depth_profile", .type = kObject, .about = "the body seen along its second footprint axis"});
    return k;
  }();
  return keys;
}

const Keys& surface_keys() {
  static const Keys keys{
      {.name = "mu_s", .type = kNumber, .required = true, .min = 0.0, .about = "static friction coefficient"},
      {.name = "mu_k", .type = kNumber, .min = 0.0, .about = "kinetic friction coefficient, <= mu_s; default 0.88 mu_s"},
      {.name = "restitution", .type = kNumber | kString, .min = 0.0, .max = 1.0, .values = {"housner"},
       .about = "angular-velocity ratio at impacts, or \"housner\" (the default)"},
  };
  return keys;
}

}  // namespace spec_keys

RigidBody parse_body(const json& j, const std::string& path) {
  require_object(j, path);
  const std::string shape = get_string(j, "shape", path);
  try {
    if (shape == "block") {
      const spec_keys::Keys& keys = spec_keys::block_keys();
      reject_unknown_keys(j, path, keys);
      BlockGeometry block;
      block.width_m = get_ranged(j, spec_keys::key(keys, "width"), path);
      block.height_m = get_ranged(j, spec_keys::key(keys, "height"), path);
      block.mass_kg = get_ranged(j, spec_keys::key(keys, "mass"), path);
      return make_body(block);
    }
    if (shape == "body") {
      const spec_keys::Keys& keys = spec_keys::body_keys();
      reject_unknown_keys(j, path, keys);
      RigidBody body;
      body.half_width_left_m = get_ranged(j, spec_keys::key(keys, "half_width_left"), path);
      body.half_width_right_m = get_ranged(j, spec_keys::key(keys, "half_width_right"), path);
      body.cg_height_m = get_ranged(j, spec_keys::key(keys, "cg_height"), path);
      body.mass_kg = get_ranged(j, spec_keys::key(keys, "mass"), path);
      const bool has_i = j.contains("inertia"), has_r = j.contains("radius_of_gyration");
      if (has_i == has_r) {
        throw SpecError(path, std::string(has_i ? "both" : "neither") +
                                  " of \"inertia\" (kg m^2 about the CG) and \"radius_of_gyration\" (m, about "
                                  "the CG) given; give exactly one");
      }
      if (has_i) {
        body.inertia_cg_kgm2 = get_ranged(j, spec_keys::key(keys, "inertia"), path);
        // The same range as radius_of_gyration, as sqrt(I / m).
        const double r = std::sqrt(body.inertia_cg_kgm2 / body.mass_kg);
        if (!(r >= kMinLength && r <= kMaxLength)) {
          throw SpecError(join(path, "inertia"), num(body.inertia_cg_kgm2) + " kg m^2 gives a radius of gyration " +
                                                     "sqrt(inertia / mass) of " + num(r) + " m, outside [" +
                                                     num(kMinLength) + ", " + num(kMaxLength) + "] m (docs/spec.md, Ranges)");
        }
      } else {
        const double r = get_ranged(j, spec_keys::key(keys, "radius_of_gyration"), path);
        body.inertia_cg_kgm2 = body.mass_kg * r * r;
      }
      body.top_height_m = get_ranged(j, spec_keys::key(keys, "top_height"), path, 2.0 * body.cg_height_m);
      if (body.top_height_m < body.cg_height_m) {
        throw SpecError(join(path, "top_height"), num(body.top_height_m) + " is below cg_height " +
                                                      num(body.cg_height_m) + "; the top must be above the CG");
      }
      validate(body);
      return body;
    }
  } catch (const std::invalid_argument& e) {
    throw SpecError(path, in_spec_words(e.what()));
  }
  throw SpecError(join(path, "shape"), "unknown shape \"" + shape + "\"; accepted: \"block\", \"body\"");
}

BodyAxes parse_body_axes(const json& j, const std::string& path) {
  require_object(j, path);
  json width = j;
  width.erase("depth");
  width.erase("depth_profile");
  BodyAxes axes;
  axes.width = parse_body(width, path);
  const std::string shape = get_string(j, "shape", path);
  if (j.contains("depth_profile") && shape != "body") {
    throw SpecError(join(path, "depth_profile"), "belongs to \"shape\": \"body\"; a block takes \"depth\" (m)");
  }
  if (j.contains("depth") && shape != "block") {
    throw SpecError(join(path, "depth"), "belongs to \"shape\": \"block\"; a body takes \"depth_profile\"");
  }
  try {
    if (j.contains("depth")) {
      // The block seen along its depth axis: full width `depth`, same height and mass.
      axes.depth = make_body(BlockGeometry{get_ranged(j, spec_keys::key(spec_keys::block_axes_keys(), "depth"), path),
                                          axes.width.cg_height_m * 2, axes.width.mass_kg});
    }
  } catch (const std::invalid_argument& e) {
    throw SpecError(join(path, "depth"), in_spec_words(e.what()));
  }
  if (j.contains("depth_profile")) {
    const std::string pp = join(path, "depth_profile");
    const json& d = j.at("depth_profile");
    require_object(d, pp);
    reject_unknown_keys(d, pp, spec_keys::depth_profile_keys());
    // The same CG height, mass and top; the half-widths and the inertia about the other axis.
    json profile = d;
    profile["shape"] = "body";
    profile["cg_height"] = axes.width.cg_height_m;
    profile["mass"] = axes.width.mass_kg;
    profile["top_height"] = axes.width.top_height_m;
    axes.depth = parse_body(profile, pp);
  }
  return axes;
}

// --- surface --------------------------------------------------------------------------

Surface parse_surface(const json& j, const std::string& path) {
  require_object(j, path);
  const spec_keys::Keys& keys = spec_keys::surface_keys();
  reject_unknown_keys(j, path, keys);
  Surface s;
  s.mu_s = get_ranged(j, spec_keys::key(keys, "mu_s"), path);
  if (j.contains("mu_k")) {
    const double mu_k = get_ranged(j, spec_keys::key(keys, "mu_k"), path);
    if (mu_k > s.mu_s) {
      throw SpecError(join(path, "mu_k"), num(mu_k) + " is larger than mu_s " + num(s.mu_s) +
                                              "; kinetic friction must not exceed static friction");
    }
    s.mu_k = mu_k;
  }
  if (j.contains("restitution")) {
    const json& r = j.at("restitution");
    const std::string rp = join(path, "restitution");
    if (r.is_string()) {
      if (r.get<std::string>() != "housner") {
        throw SpecError(rp, "unknown value \"" + r.get<std::string>() + "\"; accepted: a number in [0, 1] or \"housner\"");
      }
    } else if (r.is_number()) {
      const double e = get_number(j, "restitution", path);
      const spec_keys::Key& k = spec_keys::key(keys, "restitution");
      if (e < k.min || e > k.max) throw SpecError(rp, "must be in [0, 1] or \"housner\", got " + num(e));
      s.restitution = e;
    } else {
      throw SpecError(rp, "must be a number in [0, 1] or \"housner\", got " + type_name(r));
    }
  }
  try {
    validate(s);
  } catch (const std::invalid_argument& e) {
    throw SpecError(path, in_spec_words(e.what()));
  }
  return s;
}

// --- motions --------------------------------------------------------------------------

namespace {

// A generous guard: a typo like "dt": 1e-9 must give an error, not exhaust memory.
constexpr double kMaxSamples = 5.0e7;

AccelUnits parse_units_value(const json& j, const std::string& path) {
  const std::string u = get_string(j, "units", path);
  if (const auto units = from_string<AccelUnits>(u)) return *units;
  throw SpecError(join(path, "units"), "unknown units \"" + u + "\"; accepted: " + quoted_names<AccelUnits>());
}

// Units are never defaulted where the spec gives an acceleration: 0.3 in g and in m/s^2
// differ by a factor of ten, which is not a mistake to guess about.
// Values in g convert with the run's g (gravity_mps2), the same g the simulation uses.
double required_units_factor(const json& j, const std::string& path, const std::string& for_key,
                             double gravity_mps2) {
  if (!j.contains("units")) {
    throw SpecError(join(path, "units"),
                    "is required with \"" + for_key + "\"; accepted: \"g\", \"m/s2\", \"cm/s2\"");
  }
  return to_mps2(parse_units_value(j, path), gravity_mps2);
}

}  // namespace

double json_fields::acceleration_units(const json& j, const std::string& path, const std::string& for_key,
                                       double gravity_mps2) {
  return required_units_factor(j, path, for_key, gravity_mps2);
}

namespace {

void check_samples(double length_s, double dt_s, const std::string& path) {
  if (length_s / dt_s > kMaxSamples) {
    throw SpecError(path, "would need " + num(std::ceil(length_s / dt_s)) + " samples (length " + num(length_s) +
                              " s at dt " + num(dt_s) + " s); at most " + num(kMaxSamples) +
                              " are accepted: shorten the motion or increase dt");
  }
}

std::vector<double> number_list(const json& j, const std::string& key, const std::string& path) {
  const std::string p = join(path, key);
  if (!j.contains(key)) throw SpecError(p, "is required (a list of numbers)");
  const json& v = j.at(key);
  if (!v.is_array()) throw SpecError(p, "must be a list of numbers, got " + type_name(v));
  std::vector<double> out;
  out.reserve(v.size());
  for (std::size_t i = 0; i < v.size(); ++i) out.push_back(as_number(v[i], index_path(p, i)));
  return out;
}

double interpolate(const std::vector<double>& t, const std::vector<double>& a, double at) {
  if (t.empty() || at < t.front() || at > t.back()) return 0.0;  // zero outside the record
  const auto hi = std::upper_bound(t.begin(), t.end(), at);
  if (hi == t.end()) return a.back();
  const auto k = static_cast<std::size_t>(hi - t.begin());
  const double w = (at - t[k - 1]) / (t[k] - t[k - 1]);
  return a[k - 1] + w * (a[k] - a[k - 1]);
}

// Adds `vertical`'s horizontal channel as the vertical channel of `motion`. Both are piecewise
// linear, so on the union of their sample times (within the horizontal record) the merged
// motion reproduces both exactly.
GroundMotion with_vertical(GroundMotion motion, const GroundMotion& vertical) {
  if (motion.time_s == vertical.time_s) {
    motion.accel_v_mps2 = vertical.accel_h_mps2;
    return motion;
  }
  std::vector<double> times = motion.time_s;
  for (double t : vertical.time_s) {
    if (t > motion.start_time() && t < motion.end_time()) times.push_back(t);
  }
  std::sort(times.begin(), times.end());
  times.erase(std::unique(times.begin(), times.end()), times.end());
  GroundMotion merged;
  merged.name = motion.name;
  merged.time_s = times;
  merged.accel_h_mps2.reserve(times.size());
  merged.accel_v_mps2.reserve(times.size());
  for (double t : times) {
    merged.accel_h_mps2.push_back(interpolate(motion.time_s, motion.accel_h_mps2, t));
    merged.accel_v_mps2.push_back(interpolate(vertical.time_s, vertical.accel_h_mps2, t));
  }
  return merged;
}

void scale_in_place(GroundMotion& motion, double factor) {
  if (factor == 1.0) return;
  for (double& a : motion.accel_h_mps2) a *= factor;
  for (double& a : motion.accel_v_mps2) a *= factor;
  for (double& a : motion.accel_h2_mps2) a *= factor;
}

}  // namespace

namespace spec_keys {

namespace {

const Key kUnits{.name = "units", .type = kString, .values = {"g", "m/s2", "cm/s2"}, .about = "units of the accelerations"};
Key required(Key k) {
  k.required = true;
  return k;
}

// Each type's own keys; motion_keys() adds "type", "name", "scale" (and "vertical", "floor").
const Keys& own_keys(std::string_view type) {
  static const Keys record{
      {.name = "path", .type = kString, .required = true, .about = "record file, relative to the spec's folder"},
      {.name = "format", .type = kString, .values = {"auto", "at2", "two_column", "csmip_v2", "geonet_v2a", "itaca"}},
      kUnits,
      {.name = "column", .type = kInteger, .min = 1, .max = 1000, .about = "value column of a two-column file (1 = first after time)"},
      {.name = "component", .type = kInteger, .min = 1, .max = 1000, .about = "component of a CSMIP V2 or GeoNet V2A file"},
  };
  static const Keys inline_samples{
      {.name = "dt", .type = kNumber, .min = 0, .min_exclusive = true, .unit = "s", .about = "uniform step; exactly one of dt and time"},
      {.name = "time", .type = kArray, .about = "sample times, strictly increasing (s)"},
      {.name = "start", .type = kNumber, .unit = "s", .about = "time of the first sample with dt"},
      {.name = "accel", .type = kArray, .required = true, .about = "horizontal acceleration samples"},
      {.name = "accel_v", .type = kArray, .about = "vertical acceleration samples"},
      required(kUnits),
  };
  static const Keys harmonic{
      {.name = "frequency", .type = kNumber, .required = true, .min = 0, .min_exclusive = true, .unit = "Hz"},
      {.name = "displacement_amplitude", .type = kNumber, .min = 0, .min_exclusive = true, .unit = "m", .about = "table displacement amplitude"},
      {.name = "acceleration_amplitude", .type = kNumber, .min = 0, .min_exclusive = true, .about = "acceleration amplitude, in units"},
      kUnits,
      {.name = "duration", .type = kNumber, .required = true, .min = 0, .min_exclusive = true, .unit = "s"},
      {.name = "phase", .type = kNumber, .unit = "rad"},
      {.name = "ramp", .type = kNumber, .min = 0, .unit = "s", .about = "cosine ramp up and down"},
      {.name = "start", .type = kNumber, .min = 0, .unit = "s"},
      {.name = "dt", .type = kNumber, .min = 0, .min_exclusive = true, .unit = "s"},
  };
  // one_sine and one_cosine also take "phase" (the others have a fixed shape).
  static const Keys pulse{
      {.name = "amplitude", .type = kNumber, .required = true, .about = "peak acceleration, in units"},
      required(kUnits),
      {.name = "frequency", .type = kNumber, .min = 0, .min_exclusive = true, .unit = "Hz", .about = "exactly one of frequency and duration"},
      {.name = "duration", .type = kNumber, .min = 0, .min_exclusive = true, .unit = "s", .about = "the pulse length"},
      {.name = "start", .type = kNumber, .min = 0, .unit = "s"},
      {.name = "total", .type = kNumber, .min = 0, .min_exclusive = true, .unit = "s", .about = "record length"},
      {.name = "dt", .type = kNumber, .min = 0, .min_exclusive = true, .unit = "s"},
  };
  static const Keys pulse_with_phase = [] {
    Keys k = pulse;
    k.push_back({.name = "phase", .type = kNumber, .unit = "rad"});
    return k;
  }();
  static const Keys kanai_tajimi{
      {.name = "omega_g", .type = kNumber, .min = 0, .min_exclusive = true, .unit = "rad/s", .about = "ground filter frequency"},
      {.name = "zeta_g", .type = kNumber, .min = 0, .min_exclusive = true, .about = "ground filter damping ratio"},
      {.name = "s0", .type = kNumber, .min = 0, .min_exclusive = true, .unit = "m^2/s^3", .about = "white-noise intensity; exactly one of s0 and pga"},
      {.name = "pga", .type = kNumber, .min = 0, .min_exclusive = true, .about = "target peak ground acceleration, in units"},
      kUnits,
      {.name = "duration", .type = kNumber, .min = 0, .min_exclusive = true, .unit = "s"},
      {.name = "dt", .type = kNumber, .min = 0, .min_exclusive = true, .unit = "s"},
      {.name = "seed", .type = kInteger, .min = 0},
      {.name = "enveloped", .type = kBoolean},
      {.name = "rise", .type = kNumber, .min = 0, .unit = "s"},
      {.name = "plateau_end", .type = kNumber, .min = 0, .unit = "s"},
      {.name = "decay", .type = kNumber, .min = 0, .unit = "1/s"},
  };
  static const Keys default_set{
      {.name = "pga", .type = kNumber, .min = 0, .min_exclusive = true, .about = "peak ground acceleration of the set, in units; default 0.3 g"},
      kUnits,
  };
  if (type == "record") return record;
  if (type == "inline") return inline_samples;
  if (type == "harmonic") return harmonic;
  if (type == "one_sine" || type == "one_cosine") return pulse_with_phase;
  if (type == "half_sine" || type == "rectangular" || type == "ricker") return pulse;
  if (type == "kanai_tajimi") return kanai_tajimi;
  if (type == "default_set") return default_set;
  throw std::logic_error("motion_keys: no motion type \"" + std::string(type) + "\"");
}

}  // namespace

const std::vector<std::string_view>& motion_types() {
  static const std::vector<std::string_view> types{"record", "inline", "harmonic", "one_sine", "one_cosine", "half_sine",
                                                   "rectangular", "ricker", "kanai_tajimi", "pair", "default_set"};
  return types;
}

const Keys& motion_keys(std::string_view type, bool vertical) {
  // Built once per (type, vertical): the common keys first, as the error messages list them.
  static const auto tables = [] {
    std::vector<std::pair<std::pair<std::string_view, bool>, Keys>> out;
    for (std::string_view t : motion_types()) {
      for (bool v : {false, true}) {
        const Key scale{.name = "scale", .type = kNumber, .about = "multiplies the motion; negative flips it"};
        const Key floor{.name = "floor", .type = kObject, .about = "the building the motion is filtered through"};
        Keys k{{.name = "type", .type = kString, .required = true, .values = {t}}};
        if (t == "default_set") {  // a set: no name of its own, no vertical
          k.insert(k.end(), own_keys(t).begin(), own_keys(t).end());
          k.insert(k.end(), {scale, floor});
        } else if (t == "pair") {  // two horizontal components; the vertical goes with the first
          k.insert(k.end(), {{.name = "name", .type = kString, .about = "labels the result"}, scale,
                             {.name = "components", .type = kArray, .required = true,
                              .about = "the two horizontal components [first, second], each a motion object"},
                             {.name = "correlation", .type = kNumber, .min = -1, .max = 1,
                              .about = "the stated correlation between the components"},
                             floor});
        } else {
          k.insert(k.end(), {{.name = "name", .type = kString, .about = "labels the result"}, scale});
          k.insert(k.end(), own_keys(t).begin(), own_keys(t).end());
          if (!v) k.insert(k.end(), {{.name = "vertical", .type = kObject, .about = "the vertical component (a motion object)"}, floor});
        }
        out.push_back({{t, v}, std::move(k)});
      }
    }
    return out;
  }();
  for (const auto& [id, keys] : tables) {
    if (id.first == type && id.second == vertical) return keys;
  }
  throw std::logic_error("motion_keys: no motion type \"" + std::string(type) + "\"");
}

const Keys& motion_set_keys() {
  static const Keys keys{
      {.name = "site", .type = kObject, .about = "a set defined by the site hazard (docs/spec.md)"},
      {.name = "list", .type = kArray | kString, .values = {"default"}, .about = "motion objects, or \"default\""},
      {.name = "floor", .type = kObject, .about = "the building the whole set is filtered through"},
  };
  return keys;
}

}  // namespace spec_keys

namespace {

GroundMotion parse_record(const json& j, const std::filesystem::path& base_dir, const std::string& path,
                          bool allow_vertical, double gravity_mps2) {
  reject_unknown_keys(j, path, spec_keys::motion_keys("record", !allow_vertical));
  const std::string file = get_string(j, "path", path);
  const std::string pp = join(path, "path");
  if (file.empty()) throw SpecError(pp, "must not be empty");
  std::filesystem::path resolved(file);
  if (resolved.is_relative()) resolved = base_dir / resolved;  // relative to the spec's folder
  RecordReadOptions opts;
  opts.gravity_mps2 = gravity_mps2;
  if (j.contains("format")) {
    const std::string f = get_string(j, "format", path);
    const auto format = from_string<RecordFormat>(f);
    if (!format) throw SpecError(join(path, "format"), "unknown format \"" + f + "\"; accepted: " + quoted_names<RecordFormat>());
    opts.format = *format;
  }
  if (j.contains("units")) opts.units = parse_units_value(j, path);
  if (j.contains("column")) {
    const json& c = j.at("column");
    if (!c.is_number_integer() || c.get<std::int64_t>() < 1 || c.get<std::int64_t>() > 1000) {
      throw SpecError(join(path, "column"), "must be a whole number >= 1 (the value column after the time column)");
    }
    opts.column = static_cast<int>(c.get<std::int64_t>());
  }
  if (j.contains("component")) {
    const json& c = j.at("component");
    if (!c.is_number_integer() || c.get<std::int64_t>() < 1 || c.get<std::int64_t>() > 1000) {
      throw SpecError(join(path, "component"),
                      "must be a whole number >= 1 (the component of a CSMIP V2 or GeoNet V2A file, in file order)");
    }
    opts.component = static_cast<int>(c.get<std::int64_t>());
  }
  std::error_code ec;
  if (!std::filesystem::exists(resolved, ec)) {
    throw SpecError(pp, resolved.string() + ": no such file (relative paths resolve against the spec file's folder)");
  }
  if (std::filesystem::is_directory(resolved, ec)) {
    throw SpecError(pp, resolved.string() + ": is a directory, expected a record file");
  }
  GroundMotion m;
  try {
    m = read_record(resolved, opts);
  } catch (const MotionReadError& e) {
    throw SpecError(pp, e.what());
  } catch (const std::invalid_argument& e) {
    throw SpecError(pp, in_spec_words(e.what()));
  }
  if (m.name.empty()) m.name = resolved.stem().string();
  return m;
}

GroundMotion parse_inline(const json& j, const std::string& path, bool allow_vertical, double gravity_mps2) {
  reject_unknown_keys(j, path, spec_keys::motion_keys("inline", !allow_vertical));
  const double factor = required_units_factor(j, path, "accel", gravity_mps2);
  std::vector<double> accel = number_list(j, "accel", path);
  if (accel.size() < 2) {
    throw SpecError(join(path, "accel"), "needs at least 2 samples, got " + std::to_string(accel.size()));
  }
  for (double& a : accel) a *= factor;
  std::vector<double> accel_v;
  if (j.contains("accel_v")) {
    if (j.contains("vertical")) {
      throw SpecError(join(path, "accel_v"), "give either \"accel_v\" or \"vertical\", not both");
    }
    accel_v = number_list(j, "accel_v", path);
    if (accel_v.size() != accel.size()) {
      throw SpecError(join(path, "accel_v"), "has " + std::to_string(accel_v.size()) + " samples but accel has " +
                                                 std::to_string(accel.size()) + "; they must match");
    }
    for (double& a : accel_v) a *= factor;
  }
  const bool has_dt = j.contains("dt"), has_time = j.contains("time");
  if (has_dt == has_time) {
    throw SpecError(path, std::string(has_dt ? "both" : "neither") +
                              " of \"dt\" (uniform step, s) and \"time\" (list of sample times, s) given; give "
                              "exactly one");
  }
  GroundMotion m;
  if (has_dt) {
    const double dt = get_positive(j, "dt", path);
    const double t0 = get_number_or(j, "start", path, 0.0);
    m.time_s.resize(accel.size());
    // t0 + k dt rather than accumulating, so that long records do not drift.
    for (std::size_t k = 0; k < accel.size(); ++k) m.time_s[k] = t0 + static_cast<double>(k) * dt;
  } else {
    if (j.contains("start")) {
      throw SpecError(join(path, "start"), "only applies with \"dt\"; with \"time\" the times are given");
    }
    m.time_s = number_list(j, "time", path);
    if (m.time_s.size() != accel.size()) {
      throw SpecError(join(path, "time"), "has " + std::to_string(m.time_s.size()) + " samples but accel has " +
                                              std::to_string(accel.size()) + "; they must match");
    }
    for (std::size_t k = 1; k < m.time_s.size(); ++k) {
      if (!(m.time_s[k] > m.time_s[k - 1])) {
        throw SpecError(index_path(join(path, "time"), k),
                        num(m.time_s[k]) + " is not larger than the previous time " + num(m.time_s[k - 1]) +
                            "; times must be strictly increasing");
      }
    }
  }
  m.accel_h_mps2 = std::move(accel);
  m.accel_v_mps2 = std::move(accel_v);
  m.name = "inline";
  return m;
}

GroundMotion parse_harmonic(const json& j, const std::string& path, bool allow_vertical, double gravity_mps2) {
  reject_unknown_keys(j, path, spec_keys::motion_keys("harmonic", !allow_vertical));
  HarmonicSpec h;
  h.frequency_hz = get_positive(j, "frequency", path);
  const bool has_d = j.contains("displacement_amplitude"), has_a = j.contains("acceleration_amplitude");
  if (has_d == has_a) {
    throw SpecError(path, std::string(has_d ? "both" : "neither") +
                              " of \"displacement_amplitude\" (m) and \"acceleration_amplitude\" (with \"units\") "
                              "given; give exactly one");
  }
  if (has_d) {
    if (j.contains("units")) {
      throw SpecError(join(path, "units"),
                      "applies to \"acceleration_amplitude\" only; displacement_amplitude is in m");
    }
    h.displacement_amplitude_m = get_positive(j, "displacement_amplitude", path);
  } else {
    h.acceleration_amplitude_mps2 =
        get_positive(j, "acceleration_amplitude", path) * required_units_factor(j, path, "acceleration_amplitude", gravity_mps2);
  }
  h.duration_s = get_positive(j, "duration", path);
  h.phase_rad = get_number_or(j, "phase", path, 0.0);
  h.ramp_s = get_non_negative_or(j, "ramp", path, 0.0);
  if (2.0 * h.ramp_s > h.duration_s) {
    throw SpecError(join(path, "ramp"), num(h.ramp_s) + " s up and again down is longer than the duration " +
                                            num(h.duration_s) + " s; accepted: 0 <= ramp <= duration / 2");
  }
  h.start_s = get_non_negative_or(j, "start", path, 0.0);
  if (j.contains("dt")) h.dt_s = get_positive(j, "dt", path);
  check_samples(h.start_s + h.duration_s, h.dt_s > 0 ? h.dt_s : std::min(0.005, 1.0 / h.frequency_hz / 64.0), path);
  GroundMotion m = make_harmonic(h);
  if (m.name.empty()) m.name = "harmonic";
  return m;
}

GroundMotion parse_pulse(const json& j, const std::string& type, const std::string& path, bool allow_vertical,
                         double gravity_mps2) {
  PulseSpec p;
  const bool has_phase = type == "one_sine" || type == "one_cosine";  // the others have a fixed shape
  p.shape = from_string<PulseShape>(type).value_or(PulseShape::Ricker);  // the caller dispatched on a pulse type
  reject_unknown_keys(j, path, spec_keys::motion_keys(type, !allow_vertical));
  p.amplitude_mps2 = get_number(j, "amplitude", path) * required_units_factor(j, path, "amplitude", gravity_mps2);
  const bool has_f = j.contains("frequency"), has_d = j.contains("duration");
  if (has_f == has_d) {
    throw SpecError(path, std::string(has_f ? "both" : "neither") +
                              " of \"frequency\" (Hz) and \"duration\" (s, the pulse length) given; give exactly one");
  }
  p.frequency_hz = opt_positive(j, "frequency", path);
  p.duration_s = opt_positive(j, "duration", path);
  if (has_phase) p.phase_rad = get_number_or(j, "phase", path, 0.0);
  p.start_s = get_non_negative_or(j, "start", path, 0.0);
  p.total_s = opt_positive(j, "total", path);
  if (j.contains("dt")) p.dt_s = get_positive(j, "dt", path);
  // Rough length for the sample guard only (the generator decides the exact one).
  const double pulse_len = has_f ? (p.shape == PulseShape::Ricker ? 2.0 : 1.0) / *p.frequency_hz : *p.duration_s;
  const double total = std::max(p.total_s.value_or(0.0), p.start_s + pulse_len + 2.0);
  check_samples(total, p.dt_s > 0 ? p.dt_s : std::min(0.002, pulse_len / 200.0), path);
  GroundMotion m = make_pulse(p);
  if (m.name.empty()) m.name = type;
  return m;
}

GroundMotion parse_kanai_tajimi(const json& j, const std::string& path, bool allow_vertical, double gravity_mps2) {
  reject_unknown_keys(j, path, spec_keys::motion_keys("kanai_tajimi", !allow_vertical));
  KanaiTajimiSpec k;
  if (j.contains("omega_g")) k.omega_g_rad_s = get_positive(j, "omega_g", path);
  if (j.contains("zeta_g")) k.zeta_g = get_positive(j, "zeta_g", path);
  const bool has_s0 = j.contains("s0"), has_pga = j.contains("pga");
  if (has_s0 == has_pga) {
    throw SpecError(path, std::string(has_s0 ? "both" : "neither") +
                              " of \"s0\" (m^2/s^3, white-noise intensity) and \"pga\" (with \"units\") given; give "
                              "exactly one");
  }
  if (has_s0) {
    if (j.contains("units")) throw SpecError(join(path, "units"), "applies to \"pga\" only; s0 is in m^2/s^3");
    k.s0_m2_s3 = get_positive(j, "s0", path);
  } else {
    k.target_pga_mps2 = get_positive(j, "pga", path) * required_units_factor(j, path, "pga", gravity_mps2);
  }
  if (j.contains("duration")) k.duration_s = get_positive(j, "duration", path);
  if (j.contains("dt")) k.dt_s = get_positive(j, "dt", path);
  if (j.contains("seed")) {
    const json& s = j.at("seed");
    if (!s.is_number_integer() || s.get<std::int64_t>() < 0) {
      throw SpecError(join(path, "seed"),
                      "must be a non-negative integer, got " + (s.is_number() ? s.dump() : type_name(s)));
    }
    k.seed = s.get<std::uint64_t>();
  }
  k.enveloped = get_bool_or(j, "enveloped", path, k.enveloped);
  k.rise_s = get_non_negative_or(j, "rise", path, k.rise_s);
  k.plateau_end_s = get_non_negative_or(j, "plateau_end", path, k.plateau_end_s);
  if (k.enveloped && k.plateau_end_s < k.rise_s) {
    throw SpecError(join(path, "plateau_end"),
                    num(k.plateau_end_s) + " is before rise " + num(k.rise_s) + "; the plateau must end after the rise");
  }
  k.decay_per_s = get_non_negative_or(j, "decay", path, k.decay_per_s);
  check_samples(k.duration_s, k.dt_s, path);
  GroundMotion m = make_kanai_tajimi(k);
  if (m.name.empty()) m.name = "kanai_tajimi";
  return m;
}

std::string motion_types_text(bool with_default_set) {
  std::string out;
  for (std::string_view t : spec_keys::motion_types()) {
    if ((t == "default_set" || t == "pair") && !with_default_set) continue;
    out += (out.empty() ? "\"" : ", \"") + std::string(t) + "\"";
  }
  return out;
}

// One motion object; allow_vertical is false inside "vertical" (no nesting, no default_set).
GroundMotion parse_single(const json& j, const std::filesystem::path& base_dir, const std::string& path,
                          bool allow_vertical, double gravity_mps2) {
  require_object(j, path);
  const std::string type = get_string(j, "type", path);
  GroundMotion m;
  try {
    if (type == "record") m = parse_record(j, base_dir, path, allow_vertical, gravity_mps2);
    else if (type == "inline") m = parse_inline(j, path, allow_vertical, gravity_mps2);
    else if (type == "harmonic") m = parse_harmonic(j, path, allow_vertical, gravity_mps2);
    else if (type == "one_sine" || type == "one_cosine" || type == "half_sine" || type == "rectangular" ||
             type == "ricker")
      m = parse_pulse(j, type, path, allow_vertical, gravity_mps2);
    else if (type == "kanai_tajimi") m = parse_kanai_tajimi(j, path, allow_vertical, gravity_mps2);
    else if (type == "default_set")
      throw SpecError(join(path, "type"), "\"default_set\" is a set of horizontal motions and cannot be used here; "
                                          "accepted: " + motion_types_text(false));
    else
      throw SpecError(join(path, "type"),
                      "unknown motion type \"" + type + "\"; accepted: " + motion_types_text(allow_vertical));
  } catch (const std::invalid_argument& e) {
    throw SpecError(path, in_spec_words(e.what()));
  } catch (const MotionReadError& e) {
    throw SpecError(path, e.what());
  }
  if (j.contains("name")) m.name = get_string(j, "name", path);
  if (j.contains("vertical")) {
    const std::string vp = join(path, "vertical");
    if (m.has_vertical()) throw SpecError(vp, "this motion already has a vertical channel");
    const GroundMotion v = parse_single(j.at("vertical"), base_dir, vp, false, gravity_mps2);
    // The merged motion lives on the union of both sample grids: bound it like one channel.
    const auto inside = std::count_if(v.time_s.begin(), v.time_s.end(),
                                      [&](double t) { return t > m.start_time() && t < m.end_time(); });
    const double merged = static_cast<double>(m.size()) + static_cast<double>(inside);
    if (m.time_s != v.time_s && merged > kMaxSamples) {
      throw SpecError(vp, "merged with the horizontal motion on a different time grid it would need up to " +
                              num(merged) + " samples; at most " + num(kMaxSamples) +
                              " are accepted: use the same dt for both or shorten the motions");
    }
    m = with_vertical(std::move(m), v);
  }
  scale_in_place(m, get_number_or(j, "scale", path, 1.0));
  try {
    validate(m);
  } catch (const std::invalid_argument& e) {
    throw SpecError(path, in_spec_words(e.what()));
  }
  // Physical range (docs/spec.md, Ranges): 1000 g is beyond any earthquake or shaking table;
  // a larger value is a units or scale mistake.
  constexpr double kMaxAcceleration = 1e4;  // m/s^2
  for (const auto* channel : {&m.accel_h_mps2, &m.accel_v_mps2}) {
    for (std::size_t i = 0; i < channel->size(); ++i) {
      if (!(std::abs((*channel)[i]) <= kMaxAcceleration)) {
        throw SpecError(path, std::string(channel == &m.accel_h_mps2 ? "horizontal" : "vertical") +
                                  " acceleration sample " + std::to_string(i) + " is " + num((*channel)[i]) +
                                  " m/s^2 after units and scale, beyond the accepted " + num(kMaxAcceleration) +
                                  " m/s^2 (about 1000 g; docs/spec.md, Ranges); check units and scale");
      }
    }
  }
  return m;
}

// {"type": "pair", "components": [first, second], "correlation", "name", "scale"}: two horizontal
// components (motion_pair.hpp); each component is a motion object, the vertical on the first.
GroundMotion parse_pair(const json& j, const std::filesystem::path& base_dir, const std::string& path,
                        double gravity_mps2) {
  reject_unknown_keys(j, path, spec_keys::motion_keys("pair", false));
  const std::string cp = join(path, "components");
  if (!j.contains("components") || !j.at("components").is_array() || j.at("components").size() != 2) {
    throw SpecError(cp, "is required: a list of the two horizontal components [first, second], each a motion object "
                        "(two record files, two columns of one file, two generators)");
  }
  const GroundMotion first = parse_single(j.at("components")[0], base_dir, index_path(cp, 0), true, gravity_mps2);
  const GroundMotion second = parse_single(j.at("components")[1], base_dir, index_path(cp, 1), true, gravity_mps2);
  if (second.has_vertical()) {
    throw SpecError(index_path(cp, 1), "has a vertical channel; give the vertical with the first component");
  }
  std::optional<double> rho;
  if (j.contains("correlation")) {
    rho = get_number(j, "correlation", path);
    if (!(std::abs(*rho) <= 1.0)) throw SpecError(join(path, "correlation"), num(*rho) + " is outside [-1, 1]");
  }
  GroundMotion m;
  try {
    m = make_motion_pair(first, second, rho);
  } catch (const std::invalid_argument& e) {
    throw SpecError(path, in_spec_words(e.what()));
  }
  m.name = j.contains("name") ? get_string(j, "name", path) : first.name + "+" + second.name;
  scale_in_place(m, get_number_or(j, "scale", path, 1.0));
  return m;
}

std::vector<GroundMotion> default_set_or_error(double pga_g, const std::string& path, double gravity_mps2) {
  try {
    return default_seismic_set(pga_g, gravity_mps2);
  } catch (const std::invalid_argument& e) {
    throw SpecError(path, in_spec_words(e.what()));
  }
}

std::vector<GroundMotion> apply_floor(std::vector<GroundMotion> motions, const json& j, const std::string& path,
                                      std::vector<FloorCheck>* floors) {
  const FloorSpec floor = parse_floor(j, path);
  for (auto& m : motions) {
    GroundMotion f;
    try {
      // A pair: the building filters each component (it is linear); the check is the first's.
      GroundMotion first = m;
      first.accel_h2_mps2.clear();
      f = floor_motion(first, floor);
      if (m.is_pair()) {
        GroundMotion second = first;
        second.accel_h_mps2 = m.accel_h2_mps2;
        second.accel_v_mps2.clear();
        f = make_motion_pair(std::move(f), floor_motion(second, floor));
      }
    } catch (const std::invalid_argument& e) {
      throw SpecError(path, e.what());
    }
    if (floors) floors->push_back(floor_check(m, f, floor));
    m = std::move(f);
  }
  return motions;
}

}  // namespace

std::vector<GroundMotion> parse_motion(const json& j, const std::filesystem::path& base_dir, const std::string& path,
                                       std::vector<FloorCheck>* floors, double gravity_mps2) {
  require_object(j, path);
  if (j.contains("floor")) {
    // The motion as given, then the building: what the object feels is the floor's motion.
    json ground = j;
    ground.erase("floor");
    return apply_floor(parse_motion(ground, base_dir, path, nullptr, gravity_mps2), j.at("floor"), join(path, "floor"),
                       floors);
  }
  if (j.contains("type") && j.at("type").is_string() && j.at("type").get<std::string>() == "pair") {
    return {parse_pair(j, base_dir, path, gravity_mps2)};
  }
  if (j.contains("type") && j.at("type").is_string() && j.at("type").get<std::string>() == "default_set") {
    reject_unknown_keys(j, path, spec_keys::motion_keys("default_set", false));
    double pga_g = 0.3;
    if (j.contains("pga")) {
      pga_g = get_positive(j, "pga", path) * required_units_factor(j, path, "pga", gravity_mps2) / gravity_mps2;
    } else if (j.contains("units")) {
      throw SpecError(join(path, "units"), "applies to \"pga\" only (the default is 0.3 g)");
    }
    std::vector<GroundMotion> set = default_set_or_error(pga_g, path, gravity_mps2);
    const double scale = get_number_or(j, "scale", path, 1.0);
    for (auto& m : set) scale_in_place(m, scale);
    return set;
  }
  return {parse_single(j, base_dir, path, true, gravity_mps2)};
}

std::vector<GroundMotion> parse_motions(const json& spec, const std::filesystem::path& base_dir, double gravity_mps2) {
  return parse_motion_set(spec, base_dir, gravity_mps2).motions;
}

namespace {

// "motions" as a list or "default" (path names it in messages).
std::vector<GroundMotion> parse_motion_list(const json& ms, const std::filesystem::path& base_dir, const std::string& path,
                                            std::vector<FloorCheck>* floors, double gravity_mps2) {
  if (ms.is_string()) {
    if (ms.get<std::string>() != "default") {
      throw SpecError(path, "unknown value \"" + ms.get<std::string>() +
                                "\"; accepted: a list of motion objects or the string \"default\"");
    }
    return default_set_or_error(0.3, path, gravity_mps2);
  }
  if (!ms.is_array()) {
    throw SpecError(path, "must be a list of motion objects, the string \"default\" or an object with \"site\" or "
                          "\"list\" (and \"floor\"), got " + type_name(ms));
  }
  if (ms.empty()) throw SpecError(path, "is an empty list; give at least one motion");
  std::vector<GroundMotion> out;
  std::vector<std::size_t> origin;  // list index each motion came from
  for (std::size_t i = 0; i < ms.size(); ++i) {
    for (auto& m : parse_motion(ms[i], base_dir, index_path(path, i), floors, gravity_mps2)) {
      out.push_back(std::move(m));
      origin.push_back(i);
    }
  }
  // Names label the results (and history files); repeated names get their list index.
  std::vector<std::string> names;
  for (const auto& m : out) names.push_back(m.name);
  for (std::size_t a = 0; a < out.size(); ++a) {
    if (std::count(names.begin(), names.end(), names[a]) > 1) out[a].name = names[a] + "_" + std::to_string(origin[a]);
  }
  return out;
}

}  // namespace

MotionSet parse_motion_set(const json& spec, const std::filesystem::path& base_dir, double gravity_mps2) {
  require_object(spec, "spec");
  const bool has_one = spec.contains("motion"), has_many = spec.contains("motions");
  if (has_one && has_many) {
    throw SpecError("motion", "give either \"motion\" (one motion object) or \"motions\" (a list, or \"default\"), "
                              "not both");
  }
  if (!has_one && !has_many) {
    throw SpecError("motions", "is required: give \"motion\" (one motion object) or \"motions\" (a list of motion "
                               "objects, or \"default\" for the built-in set)");
  }
  MotionSet set;
  if (has_one) {
    const json& m = spec.at("motion");
    if (m.is_array()) throw SpecError("motion", "must be one motion object; use \"motions\" for a list");
    set.motions = parse_motion(m, base_dir, "motion", &set.floors, gravity_mps2);
    return set;
  }
  const json& ms = spec.at("motions");
  if (!ms.is_object()) {
    set.motions = parse_motion_list(ms, base_dir, "motions", &set.floors, gravity_mps2);
    return set;
  }
  // {"site": {...}} or {"list": [...] | "default"}, with an optional "floor" for the whole set.
  reject_unknown_keys(ms, "motions", spec_keys::motion_set_keys());
  const bool has_site = ms.contains("site"), has_list = ms.contains("list");
  if (has_site == has_list) {
    throw SpecError("motions", std::string(has_site ? "both" : "neither") +
                                   " of \"site\" (a hazard-defined set) and \"list\" (motion objects or \"default\") "
                                   "given; give exactly one");
  }
  if (has_site) {
    set = parse_site(ms.at("site"), base_dir, "motions.site", gravity_mps2);
  } else {
    set.motions = parse_motion_list(ms.at("list"), base_dir, "motions.list", &set.floors, gravity_mps2);
  }
  if (ms.contains("floor")) {
    if (!set.floors.empty()) {
      throw SpecError("motions.floor", "motion '" + set.floors.front().motion +
                                           "' already has its own \"floor\"; give the floor once, on the set or on each motion");
    }
    set.motions = apply_floor(std::move(set.motions), ms.at("floor"), "motions.floor", &set.floors);
  }
  return set;
}

}  // namespace plinth
