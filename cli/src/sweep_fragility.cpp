// `plinth fragility`: its rows, the curves fitted from them, and the outputs.
#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <set>

#include "plinth/spec/result_json.hpp"
#include "plinth/optimizer/memory.hpp"
#include "plinth/spec/run_files.hpp"
#include "plinth/spec/spec.hpp"
#include "plinth/report/provenance_line.hpp"
#include "plinth/report/sweep_plots.hpp"
#include "sweep_commands.hpp"
#include "sweep_mpi.hpp"
#include "plinth/spec/spec_tables.hpp"
#include "plinth/spec/sweep_spec.hpp"
#include "plinth/spec/provenance.hpp"

namespace plinth::cli {

using nlohmann::json;
using nlohmann::ordered_json;
using namespace plinth::json_fields;
using namespace plinth::spec_keys;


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
    plot::Figure fig = report::fragility_figure(spec, result);
    fig.footer = report::provenance_line(cmd.spec.string());
    files.emplace_back(*cmd.plots / "fragility.svg", plot::render_svg(fig));
  }
  write_files_atomically(files);
  // The same rule for every command: JSON on stdout only when no --out* file is given.
  if (!cmd.out_json && !cmd.out_csv) std::cout << text << std::flush;
  return 0;
}

}  // namespace plinth::cli
