#include "plinth/spec/result_json.hpp"

#include <cmath>
#include <map>

namespace plinth::cli {

using nlohmann::json;
using nlohmann::ordered_json;

namespace {

// Histories print 17 significant digits (printf's "%.17g"), as they always have.
std::string format_value(double x) { return number_text(x, Significant{17}); }

void append_rows(std::string& out, const History& h, const std::string& prefix) {
  const std::size_t rows = h.columns.empty() ? 0 : h.columns.front().size();
  for (std::size_t r = 0; r < rows; ++r) {
    out += prefix;
    for (std::size_t c = 0; c < h.columns.size(); ++c) {
      if (c > 0) out += ',';
      out += r < h.columns[c].size() ? format_value(h.columns[c][r]) : std::string();
    }
    out += '\n';
  }
}

// A history channel's CSV column: its name with its unit, e.g. "t_s", "theta_rad",
// "x_dot_mps", "top_acceleration_mps2"; "mode" holds the mode's code (docs/spec.md).
std::string history_column(const std::string& name) {
  static const std::map<std::string, std::string> units{
      {"t", "_s"},      {"theta", "_rad"},   {"theta_dot", "_radps"}, {"x", "_m"},
      {"x_dot", "_mps"}, {"y", "_m"},        {"y_dot", "_mps"},       {"normal_force", "_n"},
      {"friction_force", "_n"}};
  if (const auto it = units.find(name); it != units.end()) return name + it->second;
  if (name.ends_with("_acceleration")) return name + "_mps2";  // cg, ground and every named point
  return name;
}

std::string header(const History& h) {
  std::string out;
  for (std::size_t c = 0; c < h.names.size(); ++c) {
    if (c > 0) out += ',';
    out += csv_field(history_column(h.names[c]));
  }
  return out;
}

}  // namespace

// RFC 4180 quoting, for motion names that contain separators.
std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

namespace {

template <class J>
std::string cell(const J& v) {
  if (v.is_null()) return "";
  if (v.is_boolean()) return v.template get<bool>() ? "true" : "false";
  if (v.is_number_float()) return number_cell(v.template get<double>());
  if (v.is_number()) return v.dump();
  if (v.is_string()) return csv_field(v.template get<std::string>());
  return csv_field(v.dump());
}

}  // namespace

std::string number_cell(double x) {
  std::string s;
  append_number(s, x);
  return s;
}

std::string value_cell(const json& value) { return cell(value); }
std::string value_cell(const ordered_json& value) { return cell(value); }

ordered_json summary_json(const SimulationResult& r, const std::vector<BodyPoint>& points, bool with_events) {
  ordered_json j;
  j["max_abs_theta"] = number_or_null(r.max_abs_theta);
  j["max_theta_over_alpha"] = number_or_null(r.max_theta_over_alpha);
  j["overturned"] = r.overturned;
  j["overturn_time"] = r.overturned ? number_or_null(r.overturn_time_s) : ordered_json(nullptr);
  j["max_abs_slide"] = number_or_null(r.max_abs_slide);
  j["max_slide_right"] = number_or_null(r.max_slide_right);
  j["max_slide_left"] = number_or_null(r.max_slide_left);
  j["residual_slide"] = number_or_null(r.residual_slide);
  j["slide_path"] = number_or_null(r.slide_path);
  j["impacts"] = r.impacts;
  j["time_in_mode"] = {{"rest", r.time_in_mode.rest},
                       {"slide", r.time_in_mode.slide},
                       {"rock", r.time_in_mode.rock},
                       {"slide_rock", r.time_in_mode.slide_rock},
                       {"flight", r.time_in_mode.flight}};
  j["first_mode"] = to_string(r.first_mode);
  j["first_slip_time"] = number_or_null(r.first_slip_time_s);
  j["first_uplift_time"] = number_or_null(r.first_uplift_time_s);
  j["peak_abs_acceleration"] = number_or_null(r.peak_abs_acceleration_mps2);
  ordered_json peaks = ordered_json::object();
  for (std::size_t i = 0; i < points.size(); ++i) {
    peaks[points[i].name] =
        i < r.peak_point_acceleration_mps2.size() ? number_or_null(r.peak_point_acceleration_mps2[i]) : ordered_json(nullptr);
  }
  j["peak_point_acceleration"] = peaks;
  j["energy"] = {{"input", number_or_null(r.energy.input_j)},
                 {"friction", number_or_null(r.energy.friction_j)},
                 {"impact", number_or_null(r.energy.impact_j)},
                 {"final", number_or_null(r.energy.final_j)},
                 {"initial", number_or_null(r.energy.initial_j)},
                 {"balance_error", number_or_null(r.energy.balance_error_j)}};
  j["tolerances"] = {{"rtol", r.tolerances.rtol},
                     {"atol", r.tolerances.atol},
                     {"event_tol", r.tolerances.event_tol_s},
                     {"zeno_tail", r.tolerances.zeno_tail_s},
                     {"rocking", to_string(r.tolerances.rocking)},
                     {"steps", r.tolerances.steps},
                     {"rejected_steps", r.tolerances.rejected_steps},
                     {"rhs_evaluations", r.tolerances.rhs_evaluations}};
  j["termination"] = to_string(r.termination);
  j["message"] = r.message;
  j["end_time"] = number_or_null(r.end_time_s);
  if (with_events) {
    ordered_json events = ordered_json::array();
    for (const Event& e : r.events) {
      events.push_back({{"time", number_or_null(e.time_s)},
                        {"kind", to_string(e.kind)},
                        {"mode_before", to_string(e.before)},
                        {"mode_after", to_string(e.after)},
                        {"pivot_before", to_string(e.pivot_before)},
                        {"pivot_after", to_string(e.pivot_after)},
                        {"state",
                         {{"x", e.state.x},
                          {"x_dot", e.state.x_dot},
                          {"theta", e.state.theta},
                          {"theta_dot", e.state.theta_dot},
                          {"y", e.state.y},
                          {"y_dot", e.state.y_dot}}}});
    }
    j["events"] = events;
  }
  return j;
}

std::string history_csv(const History& h) {
  std::string out = header(h) + "\n";
  append_rows(out, h, "");
  return out;
}

std::string histories_csv(const std::vector<std::string>& motion_names, const std::vector<History>& histories) {
  std::string out;
  for (std::size_t i = 0; i < histories.size(); ++i) {
    if (i == 0) out = "motion" + std::string(histories[i].names.empty() ? "" : ",") + header(histories[i]) + "\n";
    const std::string name = i < motion_names.size() ? motion_names[i] : std::to_string(i);
    append_rows(out, histories[i], csv_field(name) + (histories[i].names.empty() ? "" : ","));
  }
  return out;
}

ordered_json intensity_json(const GroundMotion& m, const IntensityMeasures& im, double gravity_mps2) {
  return {{"name", m.name},
          {"samples", m.size()},
          {"start_time", m.size() > 0 ? m.start_time() : 0.0},
          {"duration", im.duration_s},
          {"pga", im.pga_mps2},
          {"pga_g", im.pga_mps2 / gravity_mps2},
          {"pga_time", im.pga_time_s},
          {"pgv", im.pgv_mps},
          {"pgd", im.pgd_m},
          {"arias_intensity", im.arias_intensity_mps},
          {"significant_duration", im.significant_duration_s},
          {"has_vertical", m.has_vertical()},
          {"pga_vertical", im.pga_v_mps2}};
}

}  // namespace plinth::cli
