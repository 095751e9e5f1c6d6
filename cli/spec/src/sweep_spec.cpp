#include "plinth/spec/sweep_spec.hpp"

#include <algorithm>
#include <charconv>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <map>
#include <numbers>
#include <set>
#include <stdexcept>

#include "plinth/spec/result_json.hpp"
#include "plinth/spec/input_checks.hpp"
#include "plinth/objects/body.hpp"
#include "plinth/objects/number_text.hpp"
#include "plinth/spec/spec.hpp"
#include "plinth/optimizer/sweep.hpp"
#include "plinth/spec/spec_tables.hpp"
#include "plinth/spec/sweep_units.hpp"

namespace plinth::cli {

using nlohmann::json;
using namespace plinth::json_fields;
using namespace plinth::spec_keys;

namespace spec_tables {

const Keys& sweep_keys() {
  static const Keys keys{
      {.name = "grid", .type = kObject | kArray, .required = true, .about = "{\"<field path>\": range} or a list of {\"path\", range...}"},
      {.name = "outputs", .type = kArray, .about = "summary keys, one CSV column each"},
      {.name = "map", .type = kString, .values = {"shenton"}},
      {.name = "plots", .type = kArray},
  };
  return keys;
}

const Keys& sweep_plot_keys() {
  static const Keys keys{
      {.name = "name", .type = kString}, {.name = "x", .type = kString, .required = true},
      {.name = "y", .type = kString, .required = true}, {.name = "series", .type = kString},
      {.name = "log_x", .type = kBoolean}, {.name = "log_y", .type = kBoolean},
  };
  return keys;
}

const Keys& value_list_keys() {
  static const Keys keys{{.name = "values", .type = kArray, .required = true}};
  return keys;
}

const Keys& value_steps_keys() {
  static const Keys keys{
      {.name = "from", .type = kNumber, .required = true},
      {.name = "to", .type = kNumber, .required = true},
      with_range({.name = "steps", .type = kInteger, .required = true, .about = "number of values, ends included"},
                 sweep_ranges::kGridSteps),
      {.name = "spacing", .type = kString, .values = {"linear", "log"}},
  };
  return keys;
}

}  // namespace spec_tables

namespace {

std::string value_text(const json& v) {
  if (v.is_number_float()) return number_text(v.get<double>(), Significant{17});
  return v.is_string() ? v.get<std::string>() : v.dump();
}

// A grid value as the decimal a user would type: 0.1 + 2 x 0.1 is 0.30000000000000004 in
// binary. Rounded to 15 significant digits (above the ~1e-16 relative error of the
// interpolation) it reads "0.3": when that is a short decimal (at most 12 digits), the value
// is that decimal's double, which nlohmann prints as "0.3". A value that needs all its digits
// (1/3, a log grid) stays exactly as computed.
double decimal_as_typed(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.14e", v);  // d.dddddddddddddde+XX: 15 significant digits
  std::string mantissa(buf, std::strchr(buf, 'e'));
  while (!mantissa.empty() && mantissa.back() == '0') mantissa.pop_back();
  const auto digits = std::count_if(mantissa.begin(), mantissa.end(), [](char c) { return c >= '0' && c <= '9'; });
  return digits > 12 ? v : std::strtod(buf, nullptr);
}

// "motions[1].scale" -> {"motions", "1", "scale"}; the tokens of a JSON pointer.
std::vector<std::string> path_tokens(const std::string& path, const std::string& where) {
  auto bad = [&](const std::string& why) {
    throw SpecError(where, "\"" + path + "\" is not a field path (" + why +
                               "); write keys separated by dots and list entries as [i], e.g. "
                               "\"surface.mu_s\" or \"motions[1].scale\"");
  };
  std::vector<std::string> tokens;
  std::size_t i = 0;
  if (path.empty()) bad("empty");
  while (i < path.size()) {
    std::size_t j = i;
    while (j < path.size() && path[j] != '.' && path[j] != '[') ++j;
    if (j == i) bad("empty key at character " + std::to_string(i + 1));
    tokens.push_back(path.substr(i, j - i));
    while (j < path.size() && path[j] == '[') {
      const std::size_t close = path.find(']', j);
      if (close == std::string::npos || close == j + 1) bad("unclosed or empty [ ]");
      const std::string index = path.substr(j + 1, close - j - 1);
      if (!std::all_of(index.begin(), index.end(), [](unsigned char c) { return std::isdigit(c); })) {
        bad("list index \"" + index + "\" is not a whole number");
      }
      tokens.push_back(index);
      j = close + 1;
    }
    if (j < path.size()) {
      if (path[j] != '.') bad("unexpected character after ]");
      if (j + 1 == path.size()) bad("ends with a dot");
      ++j;
    }
    i = j;
  }
  return tokens;
}

json::json_pointer to_pointer(const std::vector<std::string>& tokens) {
  json::json_pointer p;
  for (const auto& t : tokens) p /= t;
  return p;
}

bool is_index(const std::string& t) {
  return !t.empty() && std::all_of(t.begin(), t.end(), [](unsigned char c) { return std::isdigit(c); });
}

// The list index of an is_index token; one too large for size_t is past every list's end.
std::size_t index_of(const std::string& t) {
  std::size_t k = 0;
  const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), k);
  return ec == std::errc() && end == t.data() + t.size() ? k : std::numeric_limits<std::size_t>::max();
}

// Checks that `tokens` can be set in `spec`: lists must have the entry, scalars have no fields;
// missing object keys are fine (the field takes its default in the base and is set here).
void check_settable(const json& spec, const std::vector<std::string>& tokens, const std::string& path,
                    const std::string& where) {
  const json* cur = &spec;
  std::string walked;
  for (std::size_t i = 0; i < tokens.size(); ++i) {
    const std::string& t = tokens[i];
    const bool last = i + 1 == tokens.size();
    if (cur->is_array()) {
      if (!is_index(t)) throw SpecError(where, "\"" + path + "\": " + walked + " is a list; index it as [i]");
      const std::size_t k = index_of(t);
      if (k >= cur->size()) {
        throw SpecError(where, "\"" + path + "\": " + walked + "[" + t + "] does not exist (the list has " +
                                   std::to_string(cur->size()) + " entries)");
      }
      cur = &(*cur)[k];
      walked += "[" + t + "]";
    } else if (cur->is_object()) {
      if (is_index(t) && !cur->contains(t)) {
        throw SpecError(where, "\"" + path + "\": " + (walked.empty() ? "the spec" : walked) +
                                   " is an object, not a list; [" + t + "] does not exist");
      }
      walked = walked.empty() ? t : walked + "." + t;
      if (!cur->contains(t)) {
        if (!last && is_index(tokens[i + 1])) {
          throw SpecError(where, "\"" + path + "\": " + walked + " does not exist in the spec, so it has no entry [" +
                                     tokens[i + 1] + "]");
        }
        return;  // created on set
      }
      cur = &cur->at(t);
    } else {
      throw SpecError(where, "\"" + path + "\": " + walked + " is " + (cur->is_string() ? "a string" : "a value") +
                                 ", not an object or list, so it has no field \"" + t + "\"");
    }
  }
}

void set_path(json& spec, const std::vector<std::string>& tokens, const json& value) {
  json* cur = &spec;
  for (const auto& t : tokens) {
    if (cur->is_array()) cur = &(*cur)[index_of(t)];
    else cur = &(*cur)[t];  // objects: creates a missing key (check_settable allowed it)
  }
  *cur = value;
}

std::string fnv1a(const std::string& s) {
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : s) {
    h ^= c;
    h *= 1099511628211ull;
  }
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}


std::vector<std::string> string_list(const json& j, const std::string& path) {
  if (!j.is_array()) throw SpecError(path, "must be a list of strings");
  std::vector<std::string> out;
  for (std::size_t i = 0; i < j.size(); ++i) {
    if (!j[i].is_string()) throw SpecError(path + "[" + std::to_string(i) + "]", "must be a string");
    out.push_back(j[i].get<std::string>());
  }
  return out;
}

// Sets the plain (non-ratio) axes at the grid indices `index` in `j`, the spec or one of its
// sections: a field under `section` only when one is named, its path then taken below it.
void set_plain_axes(json& j, const SweepSpec& sweep, const std::vector<std::size_t>& index,
                    const std::string& section = "") {
  for (std::size_t k = 0; k < sweep.axes.size(); ++k) {
    if (sweep.axes[k].ratio != SweepAxis::Ratio::None) continue;
    for (const auto& tokens : sweep.axes[k].field_tokens) {
      if (section.empty()) set_path(j, tokens, sweep.axes[k].values[index[k]]);
      else if (tokens.front() == section) set_path(j, {tokens.begin() + 1, tokens.end()}, sweep.axes[k].values[index[k]]);
    }
  }
}

// Sets every axis of `point` in the whole spec `j`.
void set_point_values(json& j, const SweepSpec& sweep, std::size_t point) {
  std::vector<std::size_t> sizes;
  for (const auto& a : sweep.axes) sizes.push_back(a.values.size());
  const std::vector<std::size_t> index = grid_point(point, sizes);
  set_plain_axes(j, sweep, index);
  // Ratios last: they depend on the body, which other axes may set.
  bool ratios = false;
  for (std::size_t k = 0; k < sweep.axes.size(); ++k) {
    const SweepAxis& a = sweep.axes[k];
    if (a.ratio == SweepAxis::Ratio::None) continue;
    if (!a.values[index[k]].is_number()) throw SpecError("sweep.grid." + a.path, "must be a number");
    ratios = true;
  }
  if (!ratios) return;
  const RigidBody body = parse_body(j.contains("object") ? j.at("object") : json::object());
  const Corner c = corner_alpha(body, Corner::Right) <= corner_alpha(body, Corner::Left) ? Corner::Right : Corner::Left;
  for (std::size_t k = 0; k < sweep.axes.size(); ++k) {
    const SweepAxis& a = sweep.axes[k];
    if (a.ratio == SweepAxis::Ratio::None) continue;
    const double ratio = a.values[index[k]].get<double>();
    json& m = j.at(to_pointer(a.motion_tokens));
    const bool harmonic = m.contains("type") && m.at("type") == "harmonic";
    if (a.ratio == SweepAxis::Ratio::Frequency) {
      m.erase("duration");  // pulses take a frequency or a duration
      m["frequency"] = ratio * frequency_parameter(body, c) / (2.0 * std::numbers::pi);
    } else {
      for (const char* key : {"amplitude", "acceleration_amplitude", "displacement_amplitude"}) m.erase(key);
      m[harmonic ? "acceleration_amplitude" : "amplitude"] = ratio * std::tan(corner_alpha(body, c));
      m["units"] = "g";
    }
  }
}

}  // namespace

const nlohmann::ordered_json* find_key(const nlohmann::ordered_json& j, const std::string& key) {
  const nlohmann::ordered_json* cur = &j;
  std::size_t i = 0;
  while (i <= key.size()) {
    const std::size_t dot = std::min(key.find('.', i), key.size());
    const std::string part = key.substr(i, dot - i);
    if (!cur->is_object() || !cur->contains(part)) return nullptr;
    cur = &cur->at(part);
    i = dot + 1;
  }
  return cur;
}

std::string spec_hash(const json& spec) { return fnv1a(spec.dump()); }

const std::vector<std::string>& default_sweep_outputs() {
  static const std::vector<std::string> keys{"first_mode", "max_theta_over_alpha", "overturned", "max_abs_slide",
                                             "residual_slide", "termination"};
  return keys;
}

const std::vector<std::string>& orientation_output_keys() {
  static const std::vector<std::string> keys{"orientation_deg", "axis"};
  return keys;
}

const std::vector<std::string>& motion_output_keys() {
  static const std::vector<std::string> keys{"motion.pga", "motion.pga_g", "motion.pgv", "motion.duration"};
  return keys;
}

std::vector<json> parse_range(const json& j, const std::string& path) {
  std::vector<json> values;
  if (j.is_array()) {
    values.assign(j.begin(), j.end());
  } else if (j.is_object() && j.contains("values")) {
    reject_unknown_keys(j, path, spec_tables::value_list_keys());
    if (!j.at("values").is_array()) throw SpecError(join(path, "values"), "must be a list");
    values.assign(j.at("values").begin(), j.at("values").end());
  } else if (j.is_object()) {
    reject_unknown_keys(j, path, spec_tables::value_steps_keys());
    const double from = get_number(j, "from", path), to = get_number(j, "to", path);
    const double steps = get_number(j, "steps", path);
    if (steps != std::floor(steps) || !sweep_ranges::kGridSteps.contains(steps)) {
      throw SpecError(join(path, "steps"), "must be a whole number >= 1 (the number of values, ends included), got " +
                                               value_text(j.at("steps")) + "; the range would be empty");
    }
    Spacing spacing = Spacing::Linear;
    if (j.contains("spacing")) {
      const std::string s = get_string(j, "spacing", path);
      const auto named = from_string<Spacing>(s);
      if (!named) throw SpecError(join(path, "spacing"), "unknown value \"" + s + "\"; accepted: " + quoted_names<Spacing>());
      spacing = *named;
    }
    if (spacing == Spacing::Log && (from <= 0 || to <= 0)) {
      throw SpecError(path, "log spacing needs from > 0 and to > 0");
    }
    if (steps > 1 && from == to) throw SpecError(path, "from equals to but steps > 1: every value would repeat");
    const auto n = static_cast<long long>(steps);
    const json& jf = j.at("from");
    const json& jt = j.at("to");
    if (spacing == Spacing::Linear && jf.is_number_integer() && jt.is_number_integer() &&
        (n == 1 || (jt.get<long long>() - jf.get<long long>()) % (n - 1) == 0)) {
      // Whole ends and a whole step: an integer grid (motion.seed from 1 to 100), so that integer
      // fields accept its values and they print as typed.
      const long long a = jf.get<long long>(), step = n == 1 ? 0 : (jt.get<long long>() - a) / (n - 1);
      for (long long i = 0; i < n; ++i) values.emplace_back(a + i * step);
    } else {
      for (double v : grid_values(from, to, static_cast<int>(steps), spacing)) {
        values.emplace_back(spacing == Spacing::Linear ? decimal_as_typed(v) : v);
      }
    }
  } else {
    throw SpecError(path, "must be a list of values, {\"values\": [...]} or {\"from\", \"to\", \"steps\"[, \"spacing\"]}");
  }
  if (values.empty()) throw SpecError(path, "is an empty range; give at least one value");
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (values[i].is_object() || values[i].is_array() || values[i].is_null()) {
      throw SpecError(path + "[" + std::to_string(i) + "]", "must be a number, string or boolean");
    }
  }
  return values;
}

SweepSpec parse_sweep_spec(const json& spec, const std::filesystem::path& base_dir) {
  if (!spec.is_object()) throw SpecError("", "a sweep spec must be a JSON object {...} at the top level");
  if (!spec.contains("sweep")) throw SpecError("sweep", "is required: {\"grid\": {\"surface.mu_s\": {...}}, ...}");
  SweepSpec out;
  out.base = spec;
  out.base.erase("sweep");
  out.base_dir = base_dir;
  out.hash = spec_hash(spec);
  const json& s = require_object(spec.at("sweep"), "sweep");
  reject_unknown_keys(s, "sweep", spec_tables::sweep_keys());
  if (!s.contains("grid")) throw SpecError("sweep.grid", "is required: {\"<field path>\": {\"from\", \"to\", \"steps\"}}");

  // The base must be a valid spec on its own (it gives the shared motions).
  SimulateSpec base = parse_simulate_spec(out.base, base_dir);

  const json& grid = s.at("grid");
  struct Entry {
    std::vector<std::string> paths;
    const json* range;
    std::string where;  // the JSON path of the range, for messages
  };
  std::vector<Entry> entries;
  if (grid.is_object()) {
    for (const auto& item : grid.items()) entries.push_back({{item.key()}, &item.value(), "sweep.grid." + item.key()});
  } else if (grid.is_array()) {
    for (std::size_t i = 0; i < grid.size(); ++i) {
      const std::string p = "sweep.grid[" + std::to_string(i) + "]";
      require_object(grid[i], p);
      const json* path = grid[i].contains("path") ? &grid[i].at("path") : nullptr;
      if (path && path->is_string()) {
        entries.push_back({{path->get<std::string>()}, &grid[i], p});
      } else if (path && path->is_array() && !path->empty()) {
        entries.push_back({string_list(*path, join(p, "path")), &grid[i], p});
      } else {
        throw SpecError(join(p, "path"), "is required: a field path string, or a list of paths that take the same value");
      }
    }
  } else {
    throw SpecError("sweep.grid", "must be an object {\"<field path>\": range} or a list of {\"path\", range...}");
  }
  if (entries.empty()) throw SpecError("sweep.grid", "is empty; give at least one field to vary");

  std::vector<std::size_t> sizes;
  std::vector<json::json_pointer> all_pointers;
  std::vector<std::string> all_paths;
  for (const auto& entry : entries) {
    const std::string& where = entry.where;
    SweepAxis axis;
    axis.path = entry.paths.front();
    for (std::size_t n = 0; n < entry.paths.size(); ++n) {
      const std::string& path = entry.paths[n];
      const auto toks = path_tokens(path, where);
      const std::string& top = toks.front();
      if (top == "sweep" || top == "description") throw SpecError(where, "\"" + top + "\" cannot be swept");
      const std::string& last = toks.back();
      if (last == "frequency_ratio" || last == "amplitude_ratio") {
        const std::vector<std::string> parent(toks.begin(), toks.end() - 1);
        const bool is_motion = (parent.size() == 1 && parent[0] == "motion") ||
                               (parent.size() == 2 && parent[0] == "motions" && is_index(parent[1]));
        if (!is_motion || entry.paths.size() > 1) {
          throw SpecError(where, "\"" + path + "\": " + last + " is a ratio of a motion: write \"motion." + last +
                                     "\" or \"motions[i]." + last + "\", on an axis of its own");
        }
        check_settable(out.base, parent, path, where);
        const json::json_pointer mp = to_pointer(parent);
        if (!out.base.contains(mp) || !out.base.at(mp).is_object()) {
          throw SpecError(where, "\"" + path + "\": the spec's " + (parent.size() == 1 ? parent[0] : parent[0] + "[" + parent[1] + "]") +
                                     " must be a motion object {\"type\": ...}");
        }
        axis.ratio = last == "frequency_ratio" ? SweepAxis::Ratio::Frequency : SweepAxis::Ratio::Amplitude;
        axis.motion_tokens = parent;
      } else {
        check_settable(out.base, toks, path, where);
      }
      const json::json_pointer ptr = to_pointer(toks);
      // The run's g converts the motions' values in g, so a gravity axis re-reads them too.
      axis.motion = axis.motion || top == "motion" || top == "motions" || path == "options.gravity";
      for (std::size_t o = 0; o < all_pointers.size(); ++o) {
        const std::string a = all_pointers[o].to_string(), b = ptr.to_string();
        if (a == b || b.starts_with(a + "/") || a.starts_with(b + "/")) {
          throw SpecError(where, "\"" + path + "\" overlaps \"" + all_paths[o] + "\"; each field may vary on one axis only");
        }
      }
      all_pointers.push_back(ptr);
      all_paths.push_back(path);
      axis.field_tokens.push_back(toks);
      if (n > 0) axis.linked_paths.push_back(path);
    }
    json r = *entry.range;
    if (grid.is_array()) r.erase("path");
    axis.values = parse_range(r, where);
    for (const json& v : axis.values) axis.cells.push_back(value_cell(v));
    sizes.push_back(axis.values.size());
    out.motions_vary = out.motions_vary || axis.motion;
    out.axes.push_back(std::move(axis));
  }
  for (const SweepAxis& r : out.axes) {
    if (r.ratio == SweepAxis::Ratio::None) continue;
    const std::string base_ptr = to_pointer(r.motion_tokens).to_string();
    const std::vector<std::string> fields = r.ratio == SweepAxis::Ratio::Frequency
                                                ? std::vector<std::string>{"frequency", "duration"}
                                                : std::vector<std::string>{"amplitude", "acceleration_amplitude", "displacement_amplitude", "units"};
    for (std::size_t o = 0; o < all_pointers.size(); ++o) {
      for (const std::string& f : fields) {
        if (all_pointers[o].to_string() == base_ptr + "/" + f) {
          throw SpecError("sweep.grid." + r.path, "\"" + r.path + "\" sets the motion's " + f + "; \"" + all_paths[o] +
                                                    "\" cannot vary it as well");
        }
      }
    }
  }
  try {
    out.points = grid_size(sizes);
  } catch (const std::invalid_argument& e) {
    throw SpecError("sweep.grid", e.what());
  }

  // Outputs: summary keys resolved against a default summary, so that the list follows
  // output.hpp and a typo fails here.
  out.outputs = s.contains("outputs") ? string_list(s.at("outputs"), "sweep.outputs") : default_sweep_outputs();
  // A CSV column's name with its unit ("max_abs_slide_m") names the same output.
  for (std::string& k : out.outputs) k = output_key(k);
  if (s.contains("map")) {
    if (!s.at("map").is_string() || s.at("map").get<std::string>() != "shenton") {
      throw SpecError("sweep.map", "unknown map; accepted: \"shenton\" (mu_s against PGA/g, coloured by first_mode)");
    }
    out.shenton_map = true;
    if (std::none_of(out.axes.begin(), out.axes.end(), [](const SweepAxis& a) { return a.path == "surface.mu_s"; })) {
      throw SpecError("sweep.map", "\"shenton\" needs an axis \"surface.mu_s\"");
    }
    for (const char* k : {"first_mode", "motion.pga_g"}) {
      if (std::find(out.outputs.begin(), out.outputs.end(), k) == out.outputs.end()) out.outputs.push_back(k);
    }
  }
  if (out.outputs.empty()) throw SpecError("sweep.outputs", "is empty; name at least one summary key");
  const nlohmann::ordered_json probe = summary_json(SimulationResult{}, base.options.points);
  std::set<std::string> seen;
  for (std::size_t i = 0; i < out.outputs.size(); ++i) {
    const std::string& k = out.outputs[i];
    const std::string p = "sweep.outputs[" + std::to_string(i) + "]";
    if (!seen.insert(k).second) throw SpecError(p, "\"" + k + "\" is listed twice");
    const auto& mk = motion_output_keys();
    if (std::find(mk.begin(), mk.end(), k) != mk.end()) continue;
    const auto& ok = orientation_output_keys();
    if (std::find(ok.begin(), ok.end(), k) != ok.end()) continue;  // oriented sweeps only (checked below)
    const auto* v = find_key(probe, k);
    if (!v) {
      std::string accepted;
      for (const auto& item : probe.items()) accepted += (accepted.empty() ? "\"" : ", \"") + item.key() + "\"";
      for (const auto& m : mk) accepted += ", \"" + m + "\"";
      throw SpecError(p, "\"" + k + "\" is not a summary key; accepted: " + accepted +
                             " (nested keys with a dot, e.g. \"time_in_mode.rock\")");
    }
    if (v->is_object() || v->is_array()) {
      throw SpecError(p, "\"" + k + "\" is a group; name one of its entries, e.g. \"" + k + "." +
                             (v->is_object() && !v->empty() ? v->begin().key() : std::string("...")) + "\"");
    }
  }

  if (s.contains("plots")) {
    const json& pl = s.at("plots");
    if (!pl.is_array()) throw SpecError("sweep.plots", "must be a list of {\"x\", \"y\", \"series\"}");
    for (std::size_t i = 0; i < pl.size(); ++i) {
      const std::string p = "sweep.plots[" + std::to_string(i) + "]";
      require_object(pl[i], p);
      reject_unknown_keys(pl[i], p, spec_tables::sweep_plot_keys());
      SweepPlot plot;
      plot.x = output_key(get_string(pl[i], "x", p));
      plot.y = output_key(get_string(pl[i], "y", p));
      plot.series = pl[i].contains("series") ? get_string(pl[i], "series", p) : "";
      plot.name = pl[i].contains("name") ? get_string(pl[i], "name", p) : "plot_" + std::to_string(i);
      plot.log_x = get_bool_or(pl[i], "log_x", p, false);
      plot.log_y = get_bool_or(pl[i], "log_y", p, false);
      auto is_axis = [&](const std::string& k) {
        return std::any_of(out.axes.begin(), out.axes.end(), [&](const SweepAxis& a) { return a.path == k; });
      };
      auto is_output = [&](const std::string& k) { return std::find(out.outputs.begin(), out.outputs.end(), k) != out.outputs.end(); };
      if (!is_axis(plot.x) && !is_output(plot.x)) throw SpecError(join(p, "x"), "\"" + plot.x + "\" is neither a grid axis nor an output");
      if (!is_output(plot.y)) throw SpecError(join(p, "y"), "\"" + plot.y + "\" is not among sweep.outputs");
      if (!plot.series.empty() && !is_axis(plot.series)) throw SpecError(join(p, "series"), "\"" + plot.series + "\" is not a grid axis");
      out.plots.push_back(plot);
    }
  }

  // Every point is parsed now, so that a bad combination fails before any simulation. Without
  // motion axes a point re-reads only the sections whose axes changed since the previous point
  // (the options also when the body did: they depend on it) into that point's parsed spec.
  if (!out.motions_vary) out.motions = base.motions;
  out.oriented = is_oriented(base);
  json sections = json::object();           // the base's sections that some axis sets
  std::map<std::string, std::vector<std::size_t>> section_axes;  // the axes that set each
  if (!out.motions_vary) {
    for (std::size_t k = 0; k < out.axes.size(); ++k) {
      for (const auto& tokens : out.axes[k].field_tokens) {
        sections[tokens.front()] = out.base.value(tokens.front(), json::object());
        section_axes[tokens.front()].push_back(k);
      }
    }
    if (sections.contains("object") && out.base.contains("options")) {
      sections["options"] = out.base.at("options");
      for (std::size_t k : section_axes["object"]) section_axes["options"].push_back(k);
    }
  }
  // The table lives in memory (a spec per point, a CSV line per row): refuse a grid that
  // cannot fit before building it. Bytes per point and row measured on the examples: 1e6
  // points of a 1-motion sweep took 2.3 GB.
  {
    const double rows = static_cast<double>(out.points) * static_cast<double>(out.motions_vary ? 1 : std::max<std::size_t>(1, out.motions.size()));
    const double need = static_cast<double>(out.points) * (static_cast<double>(sizeof(SimulateSpec)) + 1800.0) + rows * 300.0;
    const double budget = static_cast<double>(memory_budget_bytes());
    if (need > budget) {
      throw SpecError("sweep.grid", "has " + std::to_string(out.points) + " points (" + num(rows) + " rows), which need about " +
                                        bytes_text(need) + " of memory, more than the " + bytes_text(budget) +
                                        " this process may use; use fewer steps or values, or sweep parts of the range in "
                                        "separate specs");
    }
  }
  SimulateSpec current = std::move(base);
  current.motions.clear();
  current.motions.shrink_to_fit();
  std::vector<std::size_t> previous;
  out.point_specs.reserve(out.points);
  out.row_offset.reserve(out.points + 1);
  for (std::size_t p = 0; p < out.points; ++p) {
    const std::vector<std::size_t> index = grid_point(p, sizes);
    SimulateSpec ps;
    try {
      if (out.motions_vary) {
        ps = parse_simulate_spec(point_json(out, p), base_dir);
      } else {
        json changed = json::object();
        for (const auto& [section, axes] : section_axes) {
          if (p > 0 && std::all_of(axes.begin(), axes.end(), [&](std::size_t k) { return index[k] == previous[k]; })) continue;
          set_plain_axes(changed[section] = sections.at(section), out, index, section);
        }
        reparse_sections(current, changed);
        ps = current;
      }
    } catch (const SpecError& e) {
      throw SpecError("sweep.grid", "point " + std::to_string(p) + " (" + describe_point(out, p) + "): " + e.what());
    } catch (const std::invalid_argument& e) {
      throw SpecError("sweep.grid", "point " + std::to_string(p) + " (" + describe_point(out, p) + "): " + e.what());
    }
    previous = index;
    out.oriented = out.oriented || is_oriented(ps);
    ps.motion_list = current.motion_list;
    out.row_offset.push_back(out.rows);
    out.rows += out.motions_vary ? ps.motions.size() : out.motions.size();
    ps.motions.clear();
    ps.motions.shrink_to_fit();
    out.point_specs.push_back(std::move(ps));
  }
  out.row_offset.push_back(out.rows);
  for (const std::string& k : orientation_output_keys()) {
    const bool listed = std::find(out.outputs.begin(), out.outputs.end(), k) != out.outputs.end();
    if (listed && !out.oriented) {
      throw SpecError("sweep.outputs", "\"" + k + "\" needs an oriented run: a \"pair\" motion, an object \"depth\" / "
                                       "\"depth_profile\" or an \"orientation\"");
    }
    if (!listed && out.oriented) out.outputs.push_back(k);
  }
  return out;
}

SweepSpec load_sweep_spec(const std::filesystem::path& path) {
  const json spec = read_json_file(path);
  return parse_sweep_spec(spec, path.parent_path().empty() ? std::filesystem::path(".") : path.parent_path());
}

std::vector<json> point_values(const SweepSpec& sweep, std::size_t point) {
  std::vector<std::size_t> sizes;
  for (const auto& a : sweep.axes) sizes.push_back(a.values.size());
  const auto idx = grid_point(point, sizes);
  std::vector<json> out;
  for (std::size_t k = 0; k < sweep.axes.size(); ++k) out.push_back(sweep.axes[k].values[idx[k]]);
  return out;
}

json point_json(const SweepSpec& sweep, std::size_t point) {
  json j = sweep.base;
  set_point_values(j, sweep, point);
  return j;
}

std::string describe_point(const SweepSpec& sweep, std::size_t point) {
  const auto values = point_values(sweep, point);
  std::string out;
  for (std::size_t k = 0; k < sweep.axes.size(); ++k) {
    out += (k ? ", " : "") + sweep.axes[k].path + "=" + value_text(values[k]);
  }
  return out;
}

}  // namespace plinth::cli
