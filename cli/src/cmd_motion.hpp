#pragma once
// `plinth motion info FILE|SPEC [--units g|m/s2|cm/s2] [--format auto|at2|two_column] [--scale S]`
#include <filesystem>
#include <optional>
#include <string>

namespace plinth::cli {

struct MotionInfoCommand {
  std::filesystem::path input;  // a record file, or a spec (".json") whose motion(s) are measured
  std::optional<std::string> units;  // units of a record file's values: "g", "m/s2", "cm/s2"
  std::string format = "auto";       // record file format: "auto", "at2", "two_column"
  double scale = 1.0;                // record file scale factor
};

// Prints the intensity measures as JSON to stdout; returns the exit code. Bad input throws
// SpecError (main maps it to exit code 2).
int run_motion_info(const MotionInfoCommand& cmd);

}  // namespace plinth::cli
