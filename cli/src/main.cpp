// The plinth executable: CLI11 subcommands; each command lives in its own cmd_*.cpp with its
// own options struct, and main only maps exceptions to the exit codes of docs/spec.md:
// 0 success, 2 bad spec or input (SpecError, MotionReadError, usage), 1 any other failure.
#include <CLI/CLI.hpp>

#include <iostream>
#include <stdexcept>

#include "cmd_motion.hpp"
#include "cmd_simulate.hpp"
#include "plinth/objects/motion_readers.hpp"
#include "plinth/objects/spec.hpp"

namespace {

int fail(int code, const std::string& message) {
  std::cerr << "plinth: error: " << message << std::endl;
  return code;
}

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
  sim->add_option("--threads", simulate.threads, "Threads over motions (0 = all cores)")->check(CLI::NonNegativeNumber);

  plinth::cli::MotionInfoCommand info;
  CLI::App* motion = app.add_subcommand("motion", "Inspect ground motions");
  motion->require_subcommand(1);
  CLI::App* motion_info = motion->add_subcommand("info", "Intensity measures (JSON) of a record file or a spec's motions");
  motion_info->add_option("input", info.input, "Record file (.AT2, two-column text) or spec (.json)")->required();
  motion_info->add_option("--units", info.units, "Units of the record's values")
      ->check(CLI::IsMember({"g", "m/s2", "cm/s2"}));
  motion_info->add_option("--format", info.format, "Record format")
      ->check(CLI::IsMember({"auto", "at2", "two_column"}));
  motion_info->add_option("--scale", info.scale, "Scale factor applied to the record");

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

  try {
    if (sim->parsed()) return plinth::cli::run_simulate(simulate);
    if (motion_info->parsed()) return plinth::cli::run_motion_info(info);
    return fail(2, "no command given (see plinth --help)");
  } catch (const plinth::SpecError& e) {
    return fail(2, e.what());
  } catch (const plinth::MotionReadError& e) {
    return fail(2, e.what());
  } catch (const std::invalid_argument& e) {
    // Validation below the spec layer (a body or motion the spec checks let through).
    return fail(2, e.what());
  } catch (const std::exception& e) {
    return fail(1, e.what());
  }
}
