#pragma once
// What the commands' option registrations share. Each cmd_*.hpp registers its own command and
// options (add_*_command) inline in the header: the static `plinth` front parses every command
// but must not link the optimisation commands' code (cli/CMakeLists.txt), so the registrations
// cannot live in their cmd_*.cpp.
#include <CLI/CLI.hpp>

#include <exception>
#include <filesystem>
#include <string>

namespace plinth::cli {

// --threads: a whole number >= 0 (CLI11's NonNegativeNumber prints DBL_MAX in full).
inline CLI::Validator threads_validator() {
  return CLI::Validator(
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
}

inline void add_threads_option(CLI::App& command, int& threads, const std::string& about) {
  command.add_option("--threads", threads, about + " (0 = all cores; at most the core count)")->check(threads_validator());
}

// The positional SPEC of every command that runs one.
inline void add_spec_argument(CLI::App& command, std::filesystem::path& spec, const std::string& about) {
  command.add_option("spec", spec, about)->required();
}

inline void add_progress_flag(CLI::App& command, bool& progress) {
  command.add_flag("--progress", progress, "Progress on stderr even when it is not a terminal");
}

}  // namespace plinth::cli
