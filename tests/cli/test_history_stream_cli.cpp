// plinth simulate --histories streams the rows to the file as the simulations run (one part file
// per motion when they run on several threads, appended in motion order). The file must be,
// byte for byte, what the whole in-memory histories give (cli::histories_csv of simulate()'s
// History), at every thread count, and no temporary or part file may be left behind.
#include <gtest/gtest.h>

#include <sys/stat.h>

#include <sstream>

#include "cli_helpers.hpp"
#include "plinth/spec/result_json.hpp"
#include "plinth/spec/run_files.hpp"
#include "plinth/solver/simulate.hpp"
#include "plinth/spec/spec_options.hpp"

namespace plinth {
namespace {

namespace fs = std::filesystem;
using namespace plinth::testing;

// Five motions: a block that rests, slides and rocks under them (three channels, 2 ms grid).
constexpr const char* kSpec = R"({
  "object": {"shape": "block", "width": 0.2, "height": 0.6, "mass": 12},
  "surface": {"mu_s": 0.5},
  "motions": [
    {"type": "harmonic", "name": "weak", "frequency": 2, "acceleration_amplitude": 0.1, "units": "g", "duration": 2},
    {"type": "harmonic", "name": "rocks", "frequency": 2, "acceleration_amplitude": 0.5, "units": "g", "duration": 2},
    {"type": "harmonic", "name": "fast, rocks", "frequency": 5, "acceleration_amplitude": 0.6, "units": "g", "duration": 2},
    {"type": "harmonic", "name": "slow", "frequency": 1, "acceleration_amplitude": 0.4, "units": "g", "duration": 3},
    {"type": "harmonic", "name": "short", "frequency": 3, "acceleration_amplitude": 0.45, "units": "g", "duration": 1}],
  "options": {"histories": ["theta", "x", "mode"], "history_dt": 0.002, "after_motion": 1}})";

std::string in_memory_csv(const fs::path& spec_path) {
  const cli::SimulateSpec spec = cli::load_simulate_spec(spec_path);
  std::vector<std::string> names;
  std::vector<History> histories;
  for (const GroundMotion& m : spec.motions) {
    names.push_back(m.name);
    histories.push_back(simulate(spec.body, spec.surface, m, spec.options).history);
  }
  return cli::histories_csv(names, histories);
}

TEST(HistoryStreamCli, FileIsTheInMemoryHistoriesAtEveryThreadCount) {
  TempDir dir;
  const fs::path spec = dir.write("five.json", kSpec);
  const std::string expected = in_memory_csv(spec);
  ASSERT_GT(expected.size(), 50000u);  // 5 motions x ~1500 rows: streamed in several chunks
  for (int threads : {1, 2, 3}) {
    SCOPED_TRACE(threads);
    std::ostringstream name, args;
    name << "h" << threads << ".csv";
    const fs::path csv = dir.path / name.str();
    args << "simulate " << quote(spec.string()) << " --threads " << threads << " --out "
         << quote((dir.path / "out.json").string()) << " --histories " << quote(csv.string());
    const RunResult r = run_plinth(args.str());
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_TRUE(read_file(csv) == expected) << "the streamed file differs from the in-memory histories";
  }
  // Only the spec, the summary and the three CSV files: no "<file>.tmp" or "<file>.part<i>.tmp".
  int files = 0;
  for (const auto& entry : fs::directory_iterator(dir.path)) {
    ++files;
    EXPECT_EQ(entry.path().string().find(".tmp"), std::string::npos) << entry.path();
  }
  EXPECT_EQ(files, 5);
}

TEST(HistoryStreamCli, OneMotionToAFifo) {
  // A FIFO is written in place (as write_files_atomically writes one): no temporary beside it,
  // and the rows arrive at its reader as the in-memory History gives them.
  TempDir dir;
  const fs::path spec = dir.write("one.json", R"({
    "object": {"shape": "block", "width": 0.2, "height": 0.6, "mass": 12},
    "surface": {"mu_s": 0.5},
    "motion": {"type": "harmonic", "frequency": 2, "acceleration_amplitude": 0.5, "units": "g", "duration": 2},
    "options": {"histories": ["theta"], "history_dt": 0.01, "after_motion": 0}})");
  const cli::SimulateSpec s = cli::load_simulate_spec(spec);
  const std::string expected = cli::history_csv(simulate(s.body, s.surface, s.motions.front(), s.options).history);
  const fs::path fifo = dir.path / "rows.fifo", got = dir.path / "got.csv";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const RunResult r = run_shell("cat " + quote(fifo.string()) + " > " + quote(got.string()) + " & " +
                                quote(PLINTH_BINARY) + " simulate " + quote(spec.string()) + " --out " +
                                quote((dir.path / "out.json").string()) + " --histories " + quote(fifo.string()) +
                                "; status=$?; wait; exit $status");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(read_file(got) == expected);
  EXPECT_FALSE(fs::exists(fifo.string() + ".tmp"));
}

}  // namespace
}  // namespace plinth
