// The plinth executable: CLI11 subcommands; each command lives in its own cmd_*.cpp with its
// own options struct, and main only maps exceptions to the exit codes of docs/spec.md:
// 0 success, 2 bad spec or input (SpecError, MotionReadError, usage), 1 any other failure.
#include <CLI/CLI.hpp>

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <new>
#include <stdexcept>
#include <thread>

#include "cmd_motion.hpp"
#include "cmd_calibrate.hpp"
#include "cmd_recommend.hpp"
#include "cmd_simulate.hpp"
#include "run_files.hpp"
#include "plinth/spec/schema.hpp"
#include "sweep_commands.hpp"
#include "plinth/objects/motion_readers.hpp"
#include "plinth/spec/spec.hpp"

namespace {

// --threads: a whole number >= 0 (CLI11's NonNegativeNumber prints DBL_MAX in full).
const CLI::Validator kThreads(
    [](std::string& text) {
      std::size_t used = 0;
      long long n = -1;
      try {
        n = std::stoll(text, &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (used != text.size() || n < 0) return "must be a whole number >= 0 (0 = all cores), got " + text;
      return std::string();
    },
    "INT>=0");

// More threads than cores only add switching (and --threads 100000 would start a thread per row).
void cap_threads(int& threads) {
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  if (threads > cores) threads = cores;
}

int fail(int code, const std::string& message) {
  std::cerr << "plinth: error: " << message << std::endl;
  return code;
}

#ifdef PLINTH_FRONT
// This `plinth` is the front (cli/CMakeLists.txt): it parses every command, runs simulate and
// motion info itself, and hands the optimisation commands to plinth-full next to it, with the
// same arguments, so that a simulation never loads Ipopt, NLopt and their BLAS/MUMPS stack.
int exec_full(char** argv) {
  std::error_code ec;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", ec);
  const std::filesystem::path full = (ec ? std::filesystem::path(argv[0]) : self).parent_path() / "plinth-full";
  ::execv(full.c_str(), argv);
  return fail(1, "cannot run " + full.string() + " (the optimisation commands live there): " + std::strerror(errno));
}
#endif

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"plinth: a rigid body (statue, vase, cabinet) on a shaking base"};
  app.set_version_flag("--version", std::string("plinth ") + PLINTH_VERSION);
  app.require_subcommand(1);

  plinth::cli::SimulateCommand simulate;
  CLI::App* sim = app.add_subcommand("simulate", "Simulate the object of SPEC under its motion(s); JSON summary");
  sim->add_option("spec", simulate.spec, "JSON spec (docs/spec.md)")->required();
  sim->add_option("--out", simulate.out, "Write the JSON summary here instead of stdout");
  sim->add_option("--histories", simulate.histories, "Write the requested time histories as CSV here");
  sim->add_option("--threads", simulate.threads, "Threads over motions (0 = all cores; at most the core count)")->check(kThreads);

  plinth::cli::CalibrateCommand calibrate;
  CLI::App* cal = app.add_subcommand("calibrate", "Fit mu_k, e, mu_s and a time shift to SPEC's measured test (Ipopt)");
  cal->add_option("spec", calibrate.spec, "JSON spec (docs/spec.md, \"plinth calibrate\"; docs/calibrate.md)")->required();
  cal->add_option("--out", calibrate.out, "Write the JSON result here instead of stdout");
  cal->add_option("--report", calibrate.report, "Write a self-contained HTML report (measured vs fitted plots) here");
  cal->add_flag("--progress", calibrate.progress, "Progress on stderr even when it is not a terminal");

  plinth::cli::RecommendCommand recommend;
  CLI::App* rec = app.add_subcommand("recommend", "Recommend the pad friction that keeps SPEC's object out of rocking");
  rec->add_option("spec", recommend.spec, "JSON spec (docs/spec.md, \"plinth recommend\")")->required();
  rec->add_option("--out", recommend.out, "Write the JSON result here instead of stdout");
  rec->add_option("--out-csv", recommend.out_csv, "Write the per-motion table as CSV here (no JSON on stdout then)");
  rec->add_option("--report", recommend.report, "Write a self-contained HTML report here");
  rec->add_option("--threads", recommend.threads, "Threads over motions (0 = all cores; at most the core count)")->check(kThreads);
  rec->add_flag("--progress", recommend.progress, "Progress on stderr even when it is not a terminal");
  rec->add_flag("--strict", recommend.strict, "Exit with code 2 when the result has any warning");

  plinth::cli::SweepCommand sweep;
  CLI::App* swp = app.add_subcommand("sweep", "Grid over any spec field x the motion set: one CSV row per point x motion");
  swp->add_option("spec", sweep.spec, "JSON spec with a \"sweep\" section (docs/sweep.md)")->required();
  swp->add_option("--out-csv", sweep.out_csv, "CSV of the rows, flushed as they finish (resumable)");
  swp->add_option("--out-json", sweep.out_json, "JSON of the rows (stdout when neither output is given)");
  swp->add_option("--plots", sweep.plots, "Folder for the spec's SVG maps and plots");
  swp->add_flag("--resume", sweep.resume, "Keep the rows already in --out-csv and run only the missing ones");
  swp->add_flag("--progress", sweep.progress, "Progress on stderr even when it is not a terminal");
  swp->add_option("--threads", sweep.threads, "Threads (0 = all cores; at most the core count)")->check(kThreads);
  swp->add_option("--shard", sweep.shard, "Run shard i of N (points with index % N == i), e.g. 0/4");

  plinth::cli::MergeCommand merge;
  CLI::App* mrg = app.add_subcommand("merge", "Merge the CSVs of sweep (or fragility --runs-csv) shards into the serial CSV");
  mrg->add_option("inputs", merge.inputs, "Shard CSVs")->required();
  mrg->add_option("--out", merge.out, "Merged CSV")->required();
  mrg->add_option("--out-json", merge.out_json, "Also write the merged JSON");

  plinth::cli::FragilityCommand fragility;
  CLI::App* frg = app.add_subcommand("fragility", "Fragility curves: records scaled to intensity levels, lognormal MLE fits");
  frg->add_option("spec", fragility.spec, "JSON spec with a \"fragility\" section (docs/sweep.md)")->required();
  frg->add_option("--out-csv", fragility.out_csv, "CSV: exceedance count and fraction per level and limit state");
  frg->add_option("--out-json", fragility.out_json, "JSON result (stdout when absent)");
  frg->add_option("--plots", fragility.plots, "Folder for fragility.svg");
  frg->add_option("--threads", fragility.threads, "Threads (0 = all cores; at most the core count)")->check(kThreads);
  frg->add_option("--runs-csv", fragility.runs_csv, "CSV of every record x level run, flushed as they finish (resumable)");
  frg->add_flag("--resume", fragility.resume, "Keep the runs already in --runs-csv and simulate only the missing ones");
  frg->add_flag("--progress", fragility.progress, "Progress on stderr even when it is not a terminal");
  frg->add_option("--shard", fragility.shard, "Run shard i of N (records with index % N == i), e.g. 0/4; needs --runs-csv");

  plinth::cli::SchemaCommand schema;
  CLI::App* sch = app.add_subcommand("schema", "Print the JSON Schema (draft 2020-12) of a spec kind, for editors");
  sch->add_option("kind", schema.kind, "Spec kind (default simulate)")->check(CLI::IsMember(plinth::cli::schema_kinds()));

  plinth::cli::MotionInfoCommand info;
  CLI::App* motion = app.add_subcommand("motion", "Inspect ground motions");
  motion->require_subcommand(1);
  CLI::App* motion_info = motion->add_subcommand("info", "Intensity measures (JSON) of a record file or a spec's motions");
  motion_info->add_option("input", info.input, "Record file (.AT2, .V2, .V2A, ITACA .cor.acc, two-column text) or spec (.json)")->required();
  motion_info->add_option("--units", info.units, "Units of the record's values")
      ->check(CLI::IsMember({"g", "m/s2", "cm/s2"}));
  motion_info->add_option("--format", info.format, "Record format")
      ->check(CLI::IsMember({"auto", "at2", "two_column", "csmip_v2", "geonet_v2a", "itaca"}));
  motion_info->add_option("--component", info.component, "Component of a multi-component file (CSMIP V2, GeoNet V2A), from 1")
      ->check(CLI::PositiveNumber);
  motion_info->add_option("--scale", info.scale, "Scale factor applied to the record");

  plinth::cli::MotionSpectrumCommand spectrum;
  CLI::App* motion_spectrum = motion->add_subcommand(
      "spectrum", "Pseudo-acceleration spectra (CSV, SVG) of a record or a spec's motions, with the site's target");
  motion_spectrum->add_option("input", spectrum.source.input, "Record file (.AT2, two-column text) or spec (.json)")->required();
  motion_spectrum->add_option("--units", spectrum.source.units, "Units of the record's values")
      ->check(CLI::IsMember({"g", "m/s2", "cm/s2"}));
  motion_spectrum->add_option("--format", spectrum.source.format, "Record format")
      ->check(CLI::IsMember({"auto", "at2", "two_column"}));
  motion_spectrum->add_option("--scale", spectrum.source.scale, "Scale factor applied to the record");
  motion_spectrum->add_option("--csv", spectrum.csv, "Write the table (period_s, Sa in g per motion, mean, target) here");
  motion_spectrum->add_option("--svg", spectrum.svg, "Write the log-log plot here");
  motion_spectrum->add_option("--damping", spectrum.damping, "Damping ratio (default: the site target's, else 0.05)");
  motion_spectrum->add_option("--t-min", spectrum.t_min_s, "Shortest period, s (default: the site band's, else 0.02)");
  motion_spectrum->add_option("--t-max", spectrum.t_max_s, "Longest period, s (default: the site band's, else 4)");
  motion_spectrum->add_option("--points", spectrum.points, "Log-spaced periods, ends included (default 100)");

  plinth::cli::remove_temporaries_on_signal();
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    return fail(2, std::string(e.what()) + " (see plinth --help)");
  }

  for (int* threads : {&simulate.threads, &recommend.threads, &sweep.threads, &fragility.threads}) cap_threads(*threads);
  try {
    if (sim->parsed()) return plinth::cli::run_simulate(simulate);
    if (motion_info->parsed()) return plinth::cli::run_motion_info(info);
    if (motion_spectrum->parsed()) return plinth::cli::run_motion_spectrum(spectrum);
#ifdef PLINTH_FRONT
    return exec_full(argv);
#else
    if (rec->parsed()) return plinth::cli::run_recommend(recommend);
    if (cal->parsed()) return plinth::cli::run_calibrate(calibrate);
    if (swp->parsed()) return plinth::cli::run_sweep_command(sweep);
    if (mrg->parsed()) return plinth::cli::run_merge_command(merge);
    if (frg->parsed()) return plinth::cli::run_fragility_command(fragility);
    if (sch->parsed()) return plinth::cli::run_schema(schema);
    return fail(2, "no command given (see plinth --help)");
#endif
  } catch (const plinth::SpecError& e) {
    return fail(2, e.what());
  } catch (const plinth::MotionReadError& e) {
    return fail(2, e.what());
  } catch (const std::invalid_argument& e) {
    // Validation below the spec layer (a body or motion the spec checks let through).
    return fail(2, e.what());
  } catch (const std::bad_alloc&) {
    // The size guards (samples, grid points, history rows) should refuse such runs up front.
    return fail(1, "out of memory: this run needs more memory than the process may use; use fewer or shorter "
                   "motions, a coarser grid or history_dt, or fewer threads");
  } catch (const std::exception& e) {
    return fail(1, e.what());
  } catch (...) {
    return fail(1, "unexpected internal error (not a std::exception)");
  }
}
