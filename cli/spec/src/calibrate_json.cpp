#include "plinth/spec/calibrate_json.hpp"

#include <cmath>

#include "plinth/spec/result_json.hpp"

namespace plinth::cli {

using nlohmann::ordered_json;

namespace {

std::string channel_kind(Channel c) {
  switch (c) {
    case Channel::PointAcceleration: return "point_acceleration";
    case Channel::X: return "x";
    case Channel::Theta: return "theta";
    default: return "other";
  }
}

}  // namespace

ordered_json calibration_json(const CalibrateSpec& spec, const CalibrationResult& r) {
  ordered_json j;
  j["termination"] = to_string(r.termination);
  j["message"] = r.message;
  ordered_json params = ordered_json::object();
  for (const ParameterEstimate& e : r.parameters) {
    ordered_json p;
    p["estimate"] = e.estimate ? ordered_json(*e.estimate) : ordered_json(nullptr);
    p["standard_error"] = number_or_null(e.standard_error);
    p["identifiable"] = e.identifiable;
    p["value_used"] = number_or_null(e.value_used);
    p["min"] = e.lower;
    p["max"] = e.upper;
    p["start"] = e.start;
    p["at_bound"] = e.at_bound;
    p["sensitivity"] = number_or_null(e.sensitivity);
    p["note"] = e.note;
    params[to_string(e.parameter)] = std::move(p);
  }
  j["parameters"] = std::move(params);
  ordered_json names = ordered_json::array();
  for (const ParameterEstimate& e : r.parameters) names.push_back(to_string(e.parameter));
  ordered_json matrix = ordered_json::array();
  for (const auto& row : r.correlation) {
    ordered_json jr = ordered_json::array();
    for (double v : row) jr.push_back(number_or_null(v));
    matrix.push_back(std::move(jr));
  }
  j["correlation"] = {{"parameters", names}, {"matrix", matrix}};
  j["mu_s"] = r.fitted_surface.mu_s;
  j["mu_k"] = kinetic_friction(r.fitted_surface);
  j["mu_k_over_mu_s"] = r.mu_k_over_mu_s ? ordered_json(*r.mu_k_over_mu_s) : ordered_json(nullptr);
  j["kinetic_reduction"] = r.mu_k_over_mu_s ? ordered_json(1.0 - *r.mu_k_over_mu_s) : ordered_json(nullptr);
  j["time_shift"] = r.time_shift_s;
  j["cost"] = number_or_null(r.cost);
  j["residual_rms"] = number_or_null(r.residual_rms);
  j["normalised_misfit"] = number_or_null(r.normalised_misfit);
  j["residual_variance"] = number_or_null(r.residual_variance);
  j["residuals"] = r.residuals;
  ordered_json channels = ordered_json::array();
  for (std::size_t c = 0; c < r.channels.size(); ++c) {
    const ChannelFit& f = r.channels[c];
    channels.push_back({{"name", f.name},
                        {"channel", channel_kind(f.channel)},
                        {"units", c < spec.units.size() ? spec.units[c] : ""},
                        {"samples", f.samples},
                        {"rms_residual", number_or_null(f.rms_residual)},
                        {"normalised_misfit", number_or_null(f.normalised_misfit)}});
  }
  j["channels"] = std::move(channels);
  ordered_json starts = ordered_json::array();
  for (const StartReport& s : r.starts) {
    ordered_json js = {{"start", s.start}, {"end", s.end}, {"cost", number_or_null(s.cost)}, {"iterations", s.iterations},
                       {"status", s.status}};
    starts.push_back(std::move(js));
  }
  j["starts"] = std::move(starts);
  j["fd_relative_step"] = r.fd_relative_step;
  j["simulations"] = r.simulations;
  j["rtol"] = spec.problem.simulation.rtol;
  return j;
}

}  // namespace plinth::cli
