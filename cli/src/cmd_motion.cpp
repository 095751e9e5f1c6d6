#include "cmd_motion.hpp"

#include <fstream>
#include <iostream>
#include <sstream>

#include "plinth/spec/motion_json.hpp"
#include "plinth/spec/result_json.hpp"
#include "plinth/objects/intensity.hpp"
#include "plinth/objects/motion_pair.hpp"
#include "plinth/objects/number_text.hpp"
#include "plinth/spec/spec.hpp"
#include "plinth/objects/spectra.hpp"
#include "plinth/report/svg_plot.hpp"
#include "plinth/spec/provenance.hpp"
#include "plinth/spec/run_files.hpp"
#include "plinth/spec/spec_options.hpp"

namespace plinth::cli {

namespace {

// The motions of a spec (with its site and floor parts) or of one record file. `gravity_mps2`
// gets the run's g: a spec's options.gravity (its records in g are read with it and its pga_g
// is in it), standard g for a record file on its own.
MotionSet read_motions(const MotionInfoCommand& cmd, bool& from_spec_list, double& gravity_mps2) {
  from_spec_list = false;
  gravity_mps2 = kStandardGravity;
  if (cmd.input.extension() == ".json") {
    const nlohmann::json spec = read_json_file(cmd.input);
    json_fields::require_object(spec, "spec");
    // Any plinth spec (simulate, recommend, sweep, ...): only its motion part is read, and
    // checked key by key; a misspelt "motions" is still caught as missing.
    const auto base = cmd.input.parent_path().empty() ? std::filesystem::path(".") : cmd.input.parent_path();
    from_spec_list = spec.contains("motions");
    gravity_mps2 = parse_run_gravity(spec);
    check_motion_reading_memory(spec, base);
    return parse_motion_set(spec, base, gravity_mps2);
  }
  // A record file: reuse the spec layer so that errors read the same way.
  nlohmann::json record = {{"type", "record"}, {"path", std::filesystem::absolute(cmd.input).string()},
                           {"format", cmd.format}, {"scale", cmd.scale}};
  if (cmd.units) record["units"] = *cmd.units;
  if (cmd.component) record["component"] = *cmd.component;
  MotionSet set;
  set.motions = parse_motion(record, ".", "record");
  return set;
}

// The spectrum CSV's cells: 10 significant digits, as it has always printed them.
std::string number(double x) { return number_text(x, Significant{10}); }

void write_text(const std::filesystem::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  if (!out) throw std::runtime_error(path.string() + ": cannot be written");
}

}  // namespace

int run_motion_info(const MotionInfoCommand& cmd) {
  bool listed = false;
  double g = kStandardGravity;
  const MotionSet set = read_motions(cmd, listed, g);
  const auto info = [g](const GroundMotion& m) { return pair_info(m, intensity_json(m, intensity_measures(m), g), g); };
  nlohmann::ordered_json out;
  if (listed) {
    out["motions"] = nlohmann::ordered_json::array();
    for (const auto& m : set.motions) out["motions"].push_back(info(m));
    add_set_reports(set, out);
  } else {
    out = info(set.motions.front());
    if (!set.floors.empty()) out["floor"] = floor_json(set.floors.front());
  }
  std::cout << with_provenance(std::move(out)).dump(2) << "\n" << std::flush;
  return 0;
}

int run_motion_spectrum(const MotionSpectrumCommand& cmd) {
  bool listed = false;
  double g = kStandardGravity;  // Sa in the run's g, as its pga_g
  const MotionSet set = read_motions(cmd.source, listed, g);
  const double damping = cmd.damping.value_or(set.site ? target_damping(set.site->target) : 0.05);
  if (!(damping >= 0.0 && damping < 1.0)) throw SpecError("--damping", "must be a damping ratio in [0, 1)");
  const double t_min = cmd.t_min_s.value_or(set.site ? set.site->band.min_s : 0.02);
  const double t_max = cmd.t_max_s.value_or(set.site ? set.site->band.max_s : 4.0);
  if (!(t_min > 0.0 && t_max > t_min)) {
    throw SpecError("--t-min", "the periods need 0 < t-min < t-max, got " + number(t_min) + " and " + number(t_max));
  }
  if (cmd.points < 2 || cmd.points > 2000) throw SpecError("--points", "must be in [2, 2000]");
  const auto periods = log_spaced_periods(t_min, t_max, cmd.points);

  std::vector<std::vector<double>> sa;
  std::vector<double> mean(periods.size(), 0.0);
  for (const auto& m : set.motions) {
    // A pair: the RotD100 spectrum, the peak over every direction (docs/spec.md "pair").
    sa.push_back(m.is_pair() ? rotd100_spectrum(m, periods, damping) : response_spectrum(m, periods, damping));
    for (std::size_t j = 0; j < periods.size(); ++j) mean[j] += sa.back()[j] / static_cast<double>(set.motions.size());
  }
  // The target is the site's, at the ground: beside floor spectra it is a reference, not a check.
  std::vector<double> target;
  if (set.site) {
    for (double T : periods) {
      const bool inside = set.site->target.code != DesignCode::Table ||
                          (T >= set.site->target.table.points.front().first && T <= set.site->target.table.points.back().first);
      target.push_back(inside ? target_sa(set.site->target, T) : std::nan(""));
    }
  }

  std::ostringstream csv;
  csv << "period_s";
  for (const auto& m : set.motions) csv << "," << csv_field(m.name + (m.is_pair() ? "_rotd100_g" : "_g"));
  csv << ",mean_g";
  if (set.site) csv << ",target_g,target_90_g";
  csv << "\n";
  for (std::size_t j = 0; j < periods.size(); ++j) {
    csv << number(periods[j]);
    for (const auto& s : sa) csv << "," << number(s[j] / g);
    csv << "," << number(mean[j] / g);
    if (set.site) csv << "," << number(target[j] / g) << "," << number(0.9 * target[j] / g);
    csv << "\n";
  }
  if (!cmd.csv && !cmd.svg) {
    std::cout << csv.str() << std::flush;
    return 0;
  }
  if (cmd.csv) write_text(*cmd.csv, csv.str());
  if (cmd.svg) {
    plot::Figure fig;
    fig.axes.title = "Pseudo-acceleration spectra, " + number(100 * damping) + " % damping" +
                     (set.floors.empty() ? "" : " (at the floor)");
    fig.axes.x_label = "period T (s)";
    fig.axes.y_label = "Sa (g)";
    fig.axes.log_x = true;
    fig.axes.log_y = true;
    auto in_g = [&](const std::vector<double>& v) {
      std::vector<double> out;
      for (double x : v) out.push_back(x / g);
      return out;
    };
    // Individual motions in light grey so that the mean, target and band stand out.
    for (std::size_t i = 0; i < sa.size(); ++i) {
      fig.series.push_back({i == 0 ? "each motion" : "", periods, in_g(sa[i]), "#bbbbbb", true, false, {}, false});
    }
    fig.series.push_back({"mean of " + std::to_string(sa.size()), periods, in_g(mean), "#1f77b4", true, false, {}, false});
    if (set.site) {
      const std::string where = set.floors.empty() ? "" : " (at the ground)";
      fig.series.push_back({"target" + where + ": " + set.site->target.label(), periods, in_g(target), "#d62728", true, false, {}, false});
      std::vector<double> t90 = in_g(target);
      for (double& x : t90) x *= 0.9;
      fig.series.push_back({"90 % of the target", periods, t90, "#d62728", true, false, {}, true});
      fig.bands.push_back({set.site->band.min_s, set.site->band.max_s, "#2ca02c", "matching band", 0.08});
    }
    plot::write_svg(*cmd.svg, fig);
  }
  nlohmann::ordered_json out{{"motions", set.motions.size()}, {"damping", damping}, {"periods", periods.size()},
                             {"t_min", t_min}, {"t_max", t_max}};
  if (cmd.csv) out["csv"] = cmd.csv->string();
  if (cmd.svg) out["svg"] = cmd.svg->string();
  add_set_reports(set, out);
  std::cout << with_provenance(std::move(out)).dump(2) << "\n" << std::flush;
  return 0;
}

}  // namespace plinth::cli
