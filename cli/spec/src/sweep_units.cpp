#include "plinth/spec/sweep_units.hpp"

#include <algorithm>
#include <array>
#include <map>

namespace plinth::cli {

namespace {

bool starts_with(const std::string& s, const char* prefix) { return s.rfind(prefix, 0) == 0; }

}  // namespace

std::string output_unit_suffix(const std::string& key) {
  // The summary keys of output.cpp's summary_json with a unit (docs/spec.md "Output"), and
  // the motion measures of a sweep.
  static const std::map<std::string, std::string> units{
      {"max_abs_theta", "_rad"},        {"overturn_time", "_s"},       {"max_abs_slide", "_m"},
      {"max_slide_right", "_m"},        {"max_slide_left", "_m"},      {"residual_slide", "_m"},
      {"slide_path", "_m"},             {"first_slip_time", "_s"},     {"first_uplift_time", "_s"},
      {"peak_abs_acceleration", "_mps2"}, {"end_time", "_s"},          {"tolerances.event_tol", "_s"},
      {"tolerances.zeno_tail", "_s"},   {"motion.pga", "_mps2"},       {"motion.pgv", "_mps"},
      {"motion.duration", "_s"},
  };
  if (const auto it = units.find(key); it != units.end()) return it->second;
  if (starts_with(key, "time_in_mode.")) return "_s";
  if (starts_with(key, "energy.")) return "_j";
  if (starts_with(key, "peak_point_acceleration.")) return "_mps2";
  return "";
}

std::string output_column(const std::string& key) { return key + output_unit_suffix(key); }

std::string output_key(const std::string& name) {
  static constexpr std::array<const char*, 6> kSuffixes{"_mps2", "_mps", "_rad", "_m", "_s", "_j"};
  for (const char* s : kSuffixes) {
    const std::string suffix = s;
    if (name.size() <= suffix.size() || name.compare(name.size() - suffix.size(), suffix.size(), suffix) != 0) continue;
    const std::string key = name.substr(0, name.size() - suffix.size());
    if (output_unit_suffix(key) == suffix) return key;
  }
  return name;
}

std::vector<std::string> with_unit_columns(std::vector<std::string> header) {
  // The outputs follow "motion_index,motion" (parameter columns are spec paths, left as they are).
  auto it = std::find(header.begin(), header.end(), "motion_index");
  if (it == header.end() || it + 1 == header.end() || it[1] != "motion") return header;
  for (it += 2; it != header.end(); ++it) {
    *it = output_column(output_key(*it));
  }
  return header;
}

}  // namespace plinth::cli
