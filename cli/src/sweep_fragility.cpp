// `plinth fragility`: spec parsing, outputs and the fragility-curve plot.
#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <set>

#include "plinth/spec/result_json.hpp"
#include "plinth/optimizer/memory.hpp"
#include "run_files.hpp"
#include "plinth/spec/spec.hpp"
#include "plinth/report/svg_plot.hpp"
#include "sweep_commands.hpp"
#include "sweep_mpi.hpp"
#include "plinth/spec/spec_tables.hpp"
#include "plinth/spec/sweep_spec.hpp"
#include "provenance.hpp"

namespace plinth::cli {

using nlohmann::json;
using nlohmann::ordered_json;
using namespace plinth::json_fields;
using namespace plinth::spec_keys;


namespace {

plot::Figure fragility_figure(const FragilitySpec& spec, const FragilityResult& r) {
  plot::Figure fig;
  fig.axes.title = "Fragility: P(exceed) vs " + intensity_name(spec.options.measure);
  fig.axes.x_label = intensity_name(spec.options.measure) + " (" + spec.units + ")";
  fig.axes.y_label = "probability of exceedance";
  fig.axes.y_min = 0.0;
  fig.axes.y_max = 1.0;
  const double factor = spec.options.levels.front() / spec.levels.front();
  const double n = static_cast<double>(spec.sim.motions.size());
  const std::vector<std::string> palette{"#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b"};
  double lo = spec.levels.front(), hi = spec.levels.front();
  for (double l : spec.levels) {
    lo = std::min(lo, l);
    hi = std::max(hi, l);
  }
  for (std::size_t s = 0; s < spec.options.limit_states.size(); ++s) {
    const std::string color = palette[s % palette.size()];
    plot::Series obs;
    // The observed fraction at each level is k of n records: n says how much a point weighs.
    obs.label = spec.options.limit_states[s].name + " (observed, " + std::to_string(spec.sim.motions.size()) +
                " records per level)";
    obs.color = color;
    obs.line = false;
    obs.markers = true;
    for (std::size_t l = 0; l < spec.levels.size(); ++l) {
      obs.x.push_back(spec.levels[l]);
      obs.y.push_back(r.exceed_count[s][l] / n);
    }
    fig.series.push_back(obs);
    const FragilityFit& fit = r.fits[s];
    const std::string& name = spec.options.limit_states[s].name;
    char label[160];
    if (fit.status == FitStatus::Converged) {
      plot::Series curve;
      std::snprintf(label, sizeof label, "%s: median %.3g %s, beta %.2f", name.c_str(), fit.median / factor,
                    spec.units.c_str(), fit.beta);
      curve.label = label;
      curve.color = color;
      for (int i = 0; i <= 200; ++i) {
        const double x = lo + (hi - lo) * i / 200.0;
        curve.x.push_back(x);
        curve.y.push_back(lognormal_fragility(x, fit.median / factor, fit.beta));
      }
      fig.series.push_back(curve);
      // Where a bootstrap gave the median's interval, shade it.
      if (fit.interval_method == "bootstrap" && std::isfinite(fit.median_lo) && std::isfinite(fit.median_hi)) {
        std::snprintf(label, sizeof label, "%s: median, %.0f %% bootstrap interval", name.c_str(),
                      100 * spec.options.fit.confidence);
        fig.bands.push_back(plot::Band{fit.median_lo / factor, fit.median_hi / factor, color, label, 0.12});
      }
    } else if (fit.status == FitStatus::Separated) {
      // No level has both outcomes: the data fix no beta, so this is a step at the separating
      // level, not a fit (a lognormal with beta 0 would look like a measured curve).
      plot::Series step;
      std::snprintf(label, sizeof label, "%s: separated at %.3g %s (a step, not a fit)", name.c_str(),
                    fit.median / factor, spec.units.c_str());
      step.label = label;
      step.color = color;
      step.dashed = true;
      step.x = {lo, fit.median / factor, fit.median / factor, hi};
      step.y = {0.0, 0.0, 1.0, 1.0};
      fig.series.push_back(step);
    }
  }
  return fig;
}

}  // namespace

RowJob fragility_job(const FragilitySpec& spec, const std::vector<double>& record_intensity) {
  const std::size_t L = spec.levels.size(), R = spec.sim.motions.size();
  RowJob job;
  job.kind = "fragility";
  job.hash = spec.hash;
  job.points = L;
  for (std::size_t l = 0; l <= L; ++l) job.row_offset.push_back(l * R);
  // Old runs CSVs (slides without "_m") resume and merge too: sweep_units.hpp.
  job.header = "point,level,motion_index,motion,scale,max_theta_over_alpha,max_abs_slide_m,max_slide_right_m,"
               "max_slide_left_m,uplift,overturned";
  // A pair, two profiles or a placement: each run is the worst orientation and axis, named.
  const bool oriented = is_oriented(spec.sim);
  if (oriented) job.header += ",orientation_deg,axis";
  job.parameter_columns = 1;
  job.split_by_motion = true;  // records are the many: shards and ranks split them
  job.row = [&spec, &record_intensity, oriented](std::size_t l, std::size_t r, std::string& out) {
    const double scale = spec.options.levels[l] / record_intensity[r];
    const SimulateSpec& s = spec.sim;
    const FragilityRun run =
        oriented ? fragility_run(s.body, s.depth_body ? *s.depth_body : s.body, s.surface, s.motions[r], scale, s.options,
                                 s.placement, {})
                 : fragility_run(s.body, s.surface, s.motions[r], scale, s.options, {});
    out += std::to_string(l);
    out += ',';
    out += number_cell(spec.levels[l]);
    out += ',';
    out += std::to_string(r);
    out += ',';
    out += csv_field(spec.sim.motions[r].name);
    for (double x : {run.scale, run.max_theta_over_alpha, run.max_abs_slide, run.max_slide_right, run.max_slide_left}) {
      out += ',';
      out += number_cell(x);
    }
    out += run.uplift ? ",true" : ",false";
    out += run.overturned ? ",true" : ",false";
    if (oriented) {
      out += ',';
      out += number_cell(run.orientation_deg);
      out += ',';
      out += run.axis;
    }
  };
  return job;
}

FragilityResult fragility_from_table(const FragilitySpec& spec, const std::vector<double>& record_intensity,
                                     const SweepTable& table) {
  const std::size_t L = spec.levels.size(), R = spec.sim.motions.size();
  std::vector<std::vector<FragilityRun>> runs(L, std::vector<FragilityRun>(R));
  auto number = [](const std::string& cell) { return cell.empty() ? NAN : std::strtod(cell.c_str(), nullptr); };
  for (std::size_t l = 0; l < L; ++l) {
    for (std::size_t r = 0; r < R; ++r) {
      const std::string& line = table.rows.at(l * R + r);
      if (line.empty()) throw std::runtime_error("fragility: level " + std::to_string(l) + " record " + std::to_string(r) + " has no run");
      // The cells read back to the simulated doubles exactly (shortest round-trip text).
      const auto f = split_csv_line(line);
      FragilityRun& run = runs[l][r];
      run.scale = number(f[4]);
      run.max_theta_over_alpha = number(f[5]);
      run.max_abs_slide = number(f[6]);
      run.max_slide_right = number(f[7]);
      run.max_slide_left = number(f[8]);
      run.uplift = f[9] == "true";
      run.overturned = f[10] == "true";
      for (const LimitState& ls : spec.options.limit_states) run.exceeded.push_back(exceeds(run, ls) ? 1 : 0);
    }
  }
  return fragility_from_runs(spec.options, record_intensity, std::move(runs));
}

int run_fragility_command(const FragilityCommand& cmd) {
  MpiContext mpi;
  std::vector<OutputFile> outputs;
  if (cmd.runs_csv) add_resumable_csv(outputs, "--runs-csv", *cmd.runs_csv);
  if (cmd.out_csv) outputs.push_back({"--out-csv", *cmd.out_csv});
  if (cmd.out_json) outputs.push_back({"--out-json", *cmd.out_json});
  check_outputs(outputs, spec_inputs(cmd.spec));
  if (cmd.plots) check_output_folder("--plots", *cmd.plots);
  const FragilitySpec spec =
      parse_fragility_spec(read_json_file(cmd.spec), cmd.spec.parent_path().empty() ? "." : cmd.spec.parent_path());
  SweepRunOptions run = table_run_options(cmd.threads, cmd.shard, cmd.runs_csv, cmd.resume, mpi);
  run.progress_always = cmd.progress;
  if (run.shard.count > 1 && (!cmd.runs_csv || cmd.out_csv || cmd.out_json || cmd.plots)) {
    throw std::invalid_argument("--shard: a shard writes only its runs (--runs-csv FILE); merge the shards' runs with "
                                "`plinth merge`, then `plinth fragility SPEC --runs-csv merged.csv --resume` fits the curves");
  }
  const std::vector<double> intensity = record_intensities(spec.sim.motions, spec.options.measure);
  const SweepTable table = run_table_on_ranks(fragility_job(spec, intensity), run);
  if (mpi.rank() != 0 || run.shard.count > 1) return 0;
  const FragilityResult result = fragility_from_table(spec, intensity, table);
  const std::string text = with_provenance(fragility_json(spec, result)).dump(2) + "\n";
  std::vector<std::pair<std::filesystem::path, std::string>> files;
  if (cmd.out_csv) files.emplace_back(*cmd.out_csv, fragility_csv(spec, result));
  if (cmd.out_json) files.emplace_back(*cmd.out_json, text);
  if (cmd.plots) {
    std::filesystem::create_directories(*cmd.plots);
    plot::Figure fig = fragility_figure(spec, result);
    fig.footer = provenance_line(cmd.spec.string());
    files.emplace_back(*cmd.plots / "fragility.svg", plot::render_svg(fig));
  }
  write_files_atomically(files);
  // The same rule for every command: JSON on stdout only when no --out* file is given.
  if (!cmd.out_json && !cmd.out_csv) std::cout << text << std::flush;
  return 0;
}

}  // namespace plinth::cli
