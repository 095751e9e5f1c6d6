// `plinth fragility`: spec parsing, outputs and the fragility-curve plot.
#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <set>

#include "output.hpp"
#include "plinth/optimizer/memory.hpp"
#include "run_files.hpp"
#include "plinth/objects/spec.hpp"
#include "plinth/report/svg_plot.hpp"
#include "sweep_commands.hpp"
#include "sweep_mpi.hpp"
#include "spec_tables.hpp"
#include "sweep_spec.hpp"
#include "provenance.hpp"

namespace plinth::cli {

using nlohmann::json;
using nlohmann::ordered_json;
using namespace plinth::json_fields;
using namespace plinth::spec_keys;

namespace spec_tables {

const Keys& fragility_keys() {
  static const Keys keys{
      {.name = "measure", .type = kString, .values = {"pga", "pgv", "sa", "ag"}, .about = "intensity measure; default pga"},
      {.name = "period", .type = kNumber, .min = 0, .min_exclusive = true, .unit = "s", .about = "for sa"},
      {.name = "damping", .type = kNumber, .min = 0, .max = 1, .max_exclusive = true, .about = "for sa; default 0.05"},
      {.name = "levels", .type = kArray | kObject, .required = true, .about = "intensity levels, a list or {\"from\", \"to\", \"steps\"}"},
      {.name = "units", .type = kString, .required = true, .values = {"g", "m/s2", "cm/s2", "m/s", "cm/s"}},
      {.name = "limit_states", .type = kArray},
      {.name = "confidence", .type = kNumber, .min = 0, .max = 1, .min_exclusive = true, .max_exclusive = true},
      {.name = "bootstrap", .type = kObject},
  };
  return keys;
}

const Keys& limit_state_keys() {
  static const Keys keys{
      {.name = "name", .type = kString},
      {.name = "kind", .type = kString, .required = true, .values = {"uplift", "theta_over_alpha", "overturn", "slide"}},
      {.name = "threshold", .type = kNumber, .min = 0, .min_exclusive = true, .about = "theta/alpha, for theta_over_alpha"},
      {.name = "clearance", .type = kNumber | kObject, .min = 0, .min_exclusive = true, .unit = "m", .about = "for slide; or {\"left\", \"right\"}"},
  };
  return keys;
}

const Keys& bootstrap_keys() {
  static const Keys keys{
      {.name = "samples", .type = kInteger, .required = true, .min = 1, .max = 1e6},
      {.name = "seed", .type = kInteger, .min = 0, .max = 9.007199254740992e15},
  };
  return keys;
}

}  // namespace spec_tables

namespace {

ordered_json num_or_null(double x) { return std::isfinite(x) ? ordered_json(x) : ordered_json(nullptr); }

std::string kind_name(LimitKind k) {
  switch (k) {
    case LimitKind::Uplift: return "uplift";
    case LimitKind::ThetaOverAlpha: return "theta_over_alpha";
    case LimitKind::Overturn: return "overturn";
    case LimitKind::Slide: return "slide";
  }
  return "unknown";
}

// The optimizer's message names SI levels; this one uses the spec's units.
std::string separated_message(const FragilitySpec& spec, const std::vector<int>& exceed) {
  const int n = static_cast<int>(spec.sim.motions.size());
  double below = -INFINITY, above = INFINITY;
  for (std::size_t l = 0; l < spec.levels.size(); ++l) {
    if (exceed[l] < n) below = std::max(below, spec.levels[l]);
    if (exceed[l] > 0) above = std::min(above, spec.levels[l]);
  }
  char buf[200];
  std::snprintf(buf, sizeof buf, "a clean step between %g and %g %s: no finite maximum-likelihood estimate (beta -> 0); "
                "add levels in between", below, above, spec.units.c_str());
  return buf;
}

}  // namespace

FragilitySpec parse_fragility_spec(const json& spec, const std::filesystem::path& base_dir) {
  if (!spec.is_object()) throw SpecError("", "a fragility spec must be a JSON object {...} at the top level");
  if (!spec.contains("fragility")) throw SpecError("fragility", "is required: {\"measure\", \"levels\", \"units\", ...}");
  json base = spec;
  base.erase("fragility");
  FragilitySpec out;
  out.hash = spec_hash(spec);
  out.sim = parse_simulate_spec(base, base_dir);
  const std::string path = "fragility";
  const json& f = require_object(spec.at("fragility"), path);
  reject_unknown_keys(f, path, spec_tables::fragility_keys());
  FragilityOptions& o = out.options;
  const std::string measure = f.contains("measure") ? get_string(f, "measure", path) : "pga";
  if (measure == "pga") o.measure.kind = IntensityKind::Pga;
  else if (measure == "pgv") o.measure.kind = IntensityKind::Pgv;
  else if (measure == "sa") o.measure.kind = IntensityKind::Sa;
  else if (measure == "ag") o.measure.kind = IntensityKind::SiteAg;
  else throw SpecError(join(path, "measure"), "unknown value \"" + measure + "\"; accepted: \"pga\", \"pgv\", \"sa\", \"ag\"");
  if (o.measure.kind == IntensityKind::SiteAg) {
    // The site's own a_g: every record of a site set (and its floor motion) is linear in it.
    const bool site = base.contains("motions") && base.at("motions").is_object() && base.at("motions").contains("site") &&
                      base.at("motions").at("site").is_object() && base.at("motions").at("site").contains("ag_g");
    if (!site) {
      throw SpecError(join(path, "measure"), "\"ag\" needs a site-defined set with an a_g: \"motions\": {\"site\": "
                                             "{\"code\": \"EC8\", \"ag_g\": ...}}");
    }
    o.measure.site_ag_mps2 = base.at("motions").at("site").at("ag_g").get<double>() * kStandardGravity;
  }
  if (o.measure.kind == IntensityKind::Sa) {
    o.measure.period_s = get_positive(f, "period", path);
    o.measure.damping = get_number_or(f, "damping", path, 0.05);
    if (!(o.measure.damping >= 0 && o.measure.damping < 1)) throw SpecError(join(path, "damping"), "must be in [0, 1)");
  } else if (f.contains("period") || f.contains("damping")) {
    throw SpecError(join(path, f.contains("period") ? "period" : "damping"), "only applies to \"measure\": \"sa\"");
  }
  if (!f.contains("levels")) throw SpecError(join(path, "levels"), "is required: a list or {\"from\", \"to\", \"steps\"}");
  for (std::size_t i = 0; const json& v : parse_range(f.at("levels"), join(path, "levels"))) {
    if (!v.is_number() || !(v.get<double>() > 0)) {
      throw SpecError(join(path, "levels") + "[" + std::to_string(i) + "]", "must be a positive number");
    }
    out.levels.push_back(v.get<double>());
    ++i;
  }
  out.units = get_string(f, "units", path);
  double factor = 0;
  if (o.measure.kind == IntensityKind::Pgv) {
    if (out.units == "m/s") factor = 1.0;
    else if (out.units == "cm/s") factor = 0.01;
    else throw SpecError(join(path, "units"), "unknown units \"" + out.units + "\" for pgv; accepted: \"m/s\", \"cm/s\"");
  } else {
    if (out.units == "g") factor = out.sim.options.gravity_mps2;  // the run's g, as for the motions
    else if (out.units == "m/s2") factor = 1.0;
    else if (out.units == "cm/s2") factor = 0.01;
    else throw SpecError(join(path, "units"), "unknown units \"" + out.units + "\"; accepted: \"g\", \"m/s2\", \"cm/s2\"");
  }
  for (double l : out.levels) o.levels.push_back(l * factor);

  if (f.contains("limit_states")) {
    const json& ls = f.at("limit_states");
    const std::string lp = join(path, "limit_states");
    if (!ls.is_array() || ls.empty()) throw SpecError(lp, "must be a non-empty list of {\"kind\", ...}");
    std::set<std::string> names;
    for (std::size_t i = 0; i < ls.size(); ++i) {
      const std::string p = lp + "[" + std::to_string(i) + "]";
      require_object(ls[i], p);
      reject_unknown_keys(ls[i], p, spec_tables::limit_state_keys());
      LimitState s;
      const std::string kind = get_string(ls[i], "kind", p);
      if (kind == "uplift") s.kind = LimitKind::Uplift;
      else if (kind == "overturn") s.kind = LimitKind::Overturn;
      else if (kind == "theta_over_alpha") {
        s.kind = LimitKind::ThetaOverAlpha;
        s.threshold = get_positive(ls[i], "threshold", p);
      } else if (kind == "slide") {
        s.kind = LimitKind::Slide;
        // As recommend's clearance: one value, or {"left", "right"} for the signed slide
        // (x > 0 to the right), the motions' polarity taken as given.
        const json* c = ls[i].contains("clearance") ? &ls[i].at("clearance") : nullptr;
        if (c && c->is_object()) {
          const std::string cp = join(p, "clearance");
          reject_unknown_keys(*c, cp, spec_tables::clearance_keys());
          s.threshold = get_positive(*c, "right", cp);
          s.threshold_left = get_positive(*c, "left", cp);
        } else {
          s.threshold = get_positive(ls[i], "clearance", p);
        }
      } else {
        throw SpecError(join(p, "kind"), "unknown value \"" + kind + "\"; accepted: \"uplift\", \"theta_over_alpha\", \"overturn\", \"slide\"");
      }
      if (s.kind != LimitKind::ThetaOverAlpha && ls[i].contains("threshold")) throw SpecError(join(p, "threshold"), "only applies to \"theta_over_alpha\"");
      if (s.kind != LimitKind::Slide && ls[i].contains("clearance")) throw SpecError(join(p, "clearance"), "only applies to \"slide\"");
      s.name = ls[i].contains("name") ? get_string(ls[i], "name", p) : kind;
      if (!names.insert(s.name).second) throw SpecError(join(p, "name"), "\"" + s.name + "\" is used twice; give each limit state a \"name\"");
      o.limit_states.push_back(s);
    }
  } else {
    o.limit_states = {{"uplift", LimitKind::Uplift, 0.0}, {"overturn", LimitKind::Overturn, 0.0}};
  }
  if (f.contains("confidence")) {
    o.fit.confidence = get_number(f, "confidence", path);
    if (!(o.fit.confidence > 0 && o.fit.confidence < 1)) throw SpecError(join(path, "confidence"), "must be in (0, 1), e.g. 0.95");
  }
  if (f.contains("bootstrap")) {
    const std::string bp = join(path, "bootstrap");
    const json& b = require_object(f.at("bootstrap"), bp);
    reject_unknown_keys(b, bp, spec_tables::bootstrap_keys());
    const double n = get_number(b, "samples", bp), seed = get_number_or(b, "seed", bp, 1);
    if (n != std::floor(n) || n < 1 || n > 1e6) throw SpecError(join(bp, "samples"), "must be a whole number in [1, 1e6]");
    if (seed != std::floor(seed) || seed < 0 || seed > 9.007199254740992e15) throw SpecError(join(bp, "seed"), "must be a whole number >= 0");
    o.bootstrap_samples = static_cast<int>(n);
    o.bootstrap_seed = static_cast<std::uint64_t>(seed);
  }
  // Refused before the first run when the runs' table and the records' copies cannot fit.
  check_memory_estimate(fragility_memory(out.sim.motions, out.levels.size(), o.limit_states.size(), hardware_threads()),
                        "the " + std::to_string(out.sim.motions.size()) + " records x " + std::to_string(out.levels.size()) +
                            " levels");
  return out;
}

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
    e["kind"] = kind_name(ls.kind);
    if (ls.kind == LimitKind::ThetaOverAlpha) e["threshold"] = ls.threshold;
    if (ls.kind == LimitKind::Slide && std::isnan(ls.threshold_left)) e["clearance"] = ls.threshold;
    if (ls.kind == LimitKind::Slide && !std::isnan(ls.threshold_left)) {
      e["clearance"] = {{"left", ls.threshold_left}, {"right", ls.threshold}};
    }
    e["exceed"] = r.exceed_count[s];
    std::vector<double> frac;
    for (int k : r.exceed_count[s]) frac.push_back(static_cast<double>(k) / static_cast<double>(spec.sim.motions.size()));
    e["fraction"] = frac;
    e["fit"] = {{"status", fit_status_name(fit.status)},
                {"median", num_or_null(fit.median / factor)},
                {"beta", num_or_null(fit.beta)},
                {"ln_median_se", num_or_null(fit.ln_median_se)},
                {"beta_se", num_or_null(fit.beta_se)},
                {"confidence", spec.options.fit.confidence},
                {"interval", fit.interval_method},
                {"median_ci", {num_or_null(fit.median_lo / factor), num_or_null(fit.median_hi / factor)}},
                {"beta_ci", {num_or_null(fit.beta_lo), num_or_null(fit.beta_hi)}},
                {"log_likelihood", num_or_null(fit.log_likelihood)},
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
                        {"max_theta_over_alpha", num_or_null(run.max_theta_over_alpha)},
                        {"max_abs_slide", num_or_null(run.max_abs_slide)},
                        {"max_slide_right", num_or_null(run.max_slide_right)},
                        {"max_slide_left", num_or_null(run.max_slide_left)},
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
  if (cmd.runs_csv) {
    outputs.push_back({"--runs-csv", *cmd.runs_csv});
    if (writes_sidecar(*cmd.runs_csv)) outputs.push_back({"--runs-csv", meta_path(*cmd.runs_csv)});
  }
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
