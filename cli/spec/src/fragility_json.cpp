#include "plinth/spec/fragility_json.hpp"

#include <algorithm>
#include <cmath>

#include "plinth/objects/number_text.hpp"
#include "plinth/spec/result_json.hpp"

namespace plinth::cli {

using nlohmann::ordered_json;

namespace {

// The optimizer's message names SI levels; this one uses the spec's units.
std::string separated_message(const FragilitySpec& spec, const std::vector<int>& exceed) {
  const int n = static_cast<int>(spec.sim.motions.size());
  double below = -INFINITY, above = INFINITY;
  for (std::size_t l = 0; l < spec.levels.size(); ++l) {
    if (exceed[l] < n) below = std::max(below, spec.levels[l]);
    if (exceed[l] > 0) above = std::min(above, spec.levels[l]);
  }
  return "a clean step between " + number_text(below, Significant{6}) + " and " + number_text(above, Significant{6}) +
         " " + spec.units + ": no finite maximum-likelihood estimate (beta -> 0); add levels in between";
}

}  // namespace

ordered_json fragility_json(const FragilitySpec& spec, const FragilityResult& r) {
  const double factor = spec.options.levels.front() / spec.levels.front();
  ordered_json j;
  j["measure"] = intensity_name(spec.options.measure);
  j["units"] = spec.units;
  j["levels"] = spec.levels;
  ordered_json records = ordered_json::array();
  for (std::size_t i = 0; i < spec.sim.motions.size(); ++i) {
    records.push_back({{"name", spec.sim.motions[i].name}, {"intensity", r.record_intensity[i] / factor}});
  }
  j["records"] = records;
  ordered_json states = ordered_json::array();
  for (std::size_t s = 0; s < spec.options.limit_states.size(); ++s) {
    const LimitState& ls = spec.options.limit_states[s];
    const FragilityFit& fit = r.fits[s];
    ordered_json e;
    e["name"] = ls.name;
    e["kind"] = to_string(ls.kind);
    if (ls.kind == LimitKind::ThetaOverAlpha) e["threshold"] = ls.threshold;
    if (ls.kind == LimitKind::Slide && std::isnan(ls.threshold_left)) e["clearance"] = ls.threshold;
    if (ls.kind == LimitKind::Slide && !std::isnan(ls.threshold_left)) {
      e["clearance"] = {{"left", ls.threshold_left}, {"right", ls.threshold}};
    }
    e["exceed"] = r.exceed_count[s];
    std::vector<double> frac;
    for (int k : r.exceed_count[s]) frac.push_back(static_cast<double>(k) / static_cast<double>(spec.sim.motions.size()));
    e["fraction"] = frac;
    e["fit"] = {{"status", to_string(fit.status)},
                {"median", number_or_null(fit.median / factor)},
                {"beta", number_or_null(fit.beta)},
                {"ln_median_se", number_or_null(fit.ln_median_se)},
                {"beta_se", number_or_null(fit.beta_se)},
                {"confidence", spec.options.fit.confidence},
                {"interval", fit.interval_method},
                {"median_ci", {number_or_null(fit.median_lo / factor), number_or_null(fit.median_hi / factor)}},
                {"beta_ci", {number_or_null(fit.beta_lo), number_or_null(fit.beta_hi)}},
                {"log_likelihood", number_or_null(fit.log_likelihood)},
                {"iterations", fit.iterations},
                {"message", fit.status == FitStatus::Separated ? separated_message(spec, r.exceed_count[s]) : fit.message}};
    states.push_back(std::move(e));
  }
  j["limit_states"] = states;
  ordered_json runs = ordered_json::array();
  for (std::size_t l = 0; l < r.runs.size(); ++l) {
    for (std::size_t i = 0; i < r.runs[l].size(); ++i) {
      const FragilityRun& run = r.runs[l][i];
      ordered_json x = {{"level", spec.levels[l]},
                        {"record", spec.sim.motions[i].name},
                        {"scale", run.scale},
                        {"max_theta_over_alpha", number_or_null(run.max_theta_over_alpha)},
                        {"max_abs_slide", number_or_null(run.max_abs_slide)},
                        {"max_slide_right", number_or_null(run.max_slide_right)},
                        {"max_slide_left", number_or_null(run.max_slide_left)},
                        {"uplift", run.uplift},
                        {"overturned", run.overturned}};
      ordered_json ex = ordered_json::object();
      for (std::size_t s = 0; s < spec.options.limit_states.size(); ++s) ex[spec.options.limit_states[s].name] = run.exceeded[s] != 0;
      x["exceeded"] = ex;
      runs.push_back(std::move(x));
    }
  }
  j["runs"] = runs;
  return j;
}

// The level column's unit in the header (units in every CSV header): "level_g",
// "level_mps2", "level_cmps2", "level_mps", "level_cmps", from fragility.units.
std::string level_column(const std::string& units) {
  std::string tag;
  for (char c : units) tag += c == '/' ? "p" : std::string(1, c);
  return "level_" + tag;
}

std::string fragility_csv(const FragilitySpec& spec, const FragilityResult& r) {
  std::string s = level_column(spec.units) + ",records";
  for (const auto& ls : spec.options.limit_states) {
    s += ',';
    s += ls.name;
    s += "_exceed,";
    s += ls.name;
    s += "_fraction";
  }
  s += "\n";
  const double n = static_cast<double>(spec.sim.motions.size());
  for (std::size_t l = 0; l < spec.levels.size(); ++l) {
    s += number_cell(spec.levels[l]);  // as typed: the grid's decimals (parse_range)
    s += ',';
    s += std::to_string(spec.sim.motions.size());
    for (std::size_t k = 0; k < spec.options.limit_states.size(); ++k) {
      s += ',';
      s += std::to_string(r.exceed_count[k][l]);
      s += ',';
      s += number_cell(r.exceed_count[k][l] / n);
    }
    s += "\n";
  }
  return s;
}

}  // namespace plinth::cli
