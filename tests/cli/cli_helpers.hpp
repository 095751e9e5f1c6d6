#pragma once
// Helpers shared by the CLI end-to-end tests: running the built plinth binary (PLINTH_BINARY,
// a compile definition of the test target) with its exit code and both streams captured,
// a per-test temporary folder, and reading and writing whole files.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <system_error>

namespace plinth::testing {

// The source tree, for examples/.
inline const std::filesystem::path kSource = PLINTH_SOURCE_DIR;

// The whole content of a file ("" when it cannot be opened).
inline std::string read_file(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

inline void write_file(const std::filesystem::path& p, const std::string& text) {
  std::ofstream(p, std::ios::binary) << text;
}

// `s` in single quotes for the shell.
inline std::string quote(const std::string& s) { return "'" + s + "'"; }

// A fresh folder under the temporary directory named after the running test (suite, name and
// process id), removed with everything in it when the object goes.
struct TempDir {
  std::filesystem::path path;
  TempDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path = std::filesystem::temp_directory_path() / (std::string("plinth_") + info->test_suite_name() + "_" +
                                                     info->name() + "_" + std::to_string(::getpid()));
    std::filesystem::remove_all(path);
    std::filesystem::create_directories(path);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  // Writes `text` to the file `name` in the folder and returns its path.
  std::filesystem::path write(const std::string& name, const std::string& text) const {
    write_file(path / name, text);
    return path / name;
  }
};

// What a command did: its exit code (-1 when it did not exit normally) and both streams.
struct RunResult {
  int code = -1;
  std::string out, err;
};

namespace detail {
inline RunResult run_capturing(const std::string& command, const std::filesystem::path& out_file,
                               const std::filesystem::path& err_file) {
  const std::string cmd = command + " > " + quote(out_file.string()) + " 2> " + quote(err_file.string());
  const int status = std::system(cmd.c_str());
  RunResult r;
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = read_file(out_file);
  r.err = read_file(err_file);
  return r;
}
}  // namespace detail

// Runs `command` (already shell-quoted where needed) through the shell; its streams go to the
// files `dir`/stdout and `dir`/stderr, which are left there.
inline RunResult run_shell(const std::string& command, const std::filesystem::path& dir) {
  return detail::run_capturing(command, dir / "stdout", dir / "stderr");
}

// The same with the streams captured in temporary files that are removed afterwards.
inline RunResult run_shell(const std::string& command) {
  static int counter = 0;
  const std::string base = (std::filesystem::temp_directory_path() /
                            ("plinth_cli_run_" + std::to_string(::getpid()) + "_" + std::to_string(counter++)))
                               .string();
  RunResult r = detail::run_capturing(command, base + ".out", base + ".err");
  std::filesystem::remove(base + ".out");
  std::filesystem::remove(base + ".err");
  return r;
}

// Runs the built binary with `args` (already shell-quoted where needed).
inline RunResult run_plinth(const std::string& args) { return run_shell(quote(PLINTH_BINARY) + " " + args); }

// The same with the streams captured in `dir` (see run_shell).
inline RunResult run_plinth(const std::string& args, const std::filesystem::path& dir) {
  return run_shell(quote(PLINTH_BINARY) + " " + args, dir);
}

// Whether run_limited sets an address-space limit: not under AddressSanitizer, whose shadow
// memory needs terabytes of address space.
#if defined(__SANITIZE_ADDRESS__)
constexpr bool kAddressLimit = false;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
constexpr bool kAddressLimit = false;
#else
constexpr bool kAddressLimit = true;
#endif
#else
constexpr bool kAddressLimit = true;
#endif

// The binary with `args` under a wall-clock limit (SIGKILL after `seconds`, 4x under ASan:
// code -1) and a 2 GiB address-space limit (the runs here need well under 200 MB; an unguarded allocation of
// gigabytes becomes bad_alloc, which must not reach main unexplained).
inline RunResult run_limited(const std::string& args, int seconds = 30) {
  const std::string limit = kAddressLimit ? "ulimit -v 2097152; " : "";
  if (!kAddressLimit) seconds *= 4;  // sanitizer builds run several times slower
  return run_shell("timeout -s KILL " + std::to_string(seconds) + " sh -c " +
                   quote(limit + "exec " + quote(PLINTH_BINARY) + " " + args));
}

}  // namespace plinth::testing
