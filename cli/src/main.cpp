// The plinth executable: CLI11 subcommands; each command lives in its own cmd_*.cpp with its
// own options struct, registered by its header's add_*_command (command_line.hpp says why
// there), and main only maps exceptions to the exit codes of docs/spec.md:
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
#include "cmd_schema.hpp"
#include "plinth/spec/run_files.hpp"
#include "sweep_commands.hpp"
#include "plinth/objects/motion_readers.hpp"
#include "plinth/spec/spec.hpp"

namespace {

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

  using namespace plinth::cli;
  SimulateCommand simulate;
  CLI::App* sim = add_simulate_command(app, simulate);
  CalibrateCommand calibrate;
  CLI::App* cal = add_calibrate_command(app, calibrate);
  RecommendCommand recommend;
  CLI::App* rec = add_recommend_command(app, recommend);
  SweepCommand sweep;
  CLI::App* swp = add_sweep_command(app, sweep);
  MergeCommand merge;
  CLI::App* mrg = add_merge_command(app, merge);
  FragilityCommand fragility;
  CLI::App* frg = add_fragility_command(app, fragility);
  SchemaCommand schema;
  CLI::App* sch = add_schema_command(app, schema);
  CLI::App* motion = app.add_subcommand("motion", "Inspect ground motions");
  motion->require_subcommand(1);
  MotionInfoCommand info;
  CLI::App* motion_info = add_motion_info_command(*motion, info);
  MotionSpectrumCommand spectrum;
  CLI::App* motion_spectrum = add_motion_spectrum_command(*motion, spectrum);

  remove_temporaries_on_signal();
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
    if (sim->parsed()) return run_simulate(simulate);
    if (motion_info->parsed()) return run_motion_info(info);
    if (motion_spectrum->parsed()) return run_motion_spectrum(spectrum);
#ifdef PLINTH_FRONT
    for (const CLI::App* in_full : {rec, cal, swp, mrg, frg, sch})
      if (in_full->parsed()) return exec_full(argv);
#else
    if (rec->parsed()) return run_recommend(recommend);
    if (cal->parsed()) return run_calibrate(calibrate);
    if (swp->parsed()) return run_sweep_command(sweep);
    if (mrg->parsed()) return run_merge_command(merge);
    if (frg->parsed()) return run_fragility_command(fragility);
    if (sch->parsed()) return run_schema(schema);
#endif
    return fail(2, "no command given (see plinth --help)");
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
