// Memory taken while reading the motions: estimated from the spec's JSON and the
// record files' sizes before any motion is converted, and refused with exit 2 naming the field;
// and the history limits: streamed histories (simulate --histories) have no value limit but
// must fit on the disk, histories held in memory keep the 2e7-value limit.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <sys/statvfs.h>

#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "cli_helpers.hpp"
#include "plinth/optimizer/memory.hpp"
#include "plinth/spec/run_files.hpp"

namespace plinth {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using ::testing::HasSubstr;
using ::testing::StartsWith;
using namespace plinth::testing;

const char* kObject = R"("object": {"shape": "block", "width": 0.2, "height": 0.6, "mass": 12}, "surface": {"mu_s": 0.3})";

TEST(ParseMemory, EstimateCountsInlineListsGeneratorsAndRecordFiles) {
  TempDir dir;
  // Inline: the JSON tree (35 B a number) and the samples (32 B) of every entry.
  json spec = json::parse(std::string("{") + kObject + "}");
  spec["motions"] = json::array();
  for (int i = 0; i < 3; ++i) {
    spec["motions"].push_back({{"type", "inline"}, {"dt", 0.01}, {"units", "g"}, {"accel", json(std::vector<double>(1000, 0.1))}});
  }
  MemoryEstimate e = cli::motion_reading_memory(spec, dir.path);
  EXPECT_DOUBLE_EQ(e.bytes, 3 * 1000 * (35.0 + 32.0));
  EXPECT_EQ(e.field, "motions");  // no motion is more than half
  // One generator dominates: it is named.
  spec["motions"].push_back({{"type", "harmonic"}, {"frequency", 2}, {"acceleration_amplitude", 0.1}, {"units", "g"},
                             {"duration", 100.0}, {"dt", 1e-4}});
  e = cli::motion_reading_memory(spec, dir.path);
  EXPECT_DOUBLE_EQ(e.bytes, 3 * 1000 * 67.0 + 1e6 * 32.0);
  EXPECT_EQ(e.field, "motions[3].dt");
  // A record file: at most size / 8 samples, and its text while it is read; the path is
  // relative to the spec's folder.
  write_file(dir.path / "r.txt", std::string(8000, ' '));
  const json one = {{"motion", {{"type", "record"}, {"path", "r.txt"}, {"units", "g"}}}};
  e = cli::motion_reading_memory(one, dir.path);
  EXPECT_DOUBLE_EQ(e.bytes, 1000 * 32.0 + 8000);
  EXPECT_EQ(e.field, "motion.path");
  // A missing file costs nothing here (reading it reports it).
  EXPECT_DOUBLE_EQ(cli::motion_reading_memory({{"motion", {{"type", "record"}, {"path", "none.txt"}}}}, dir.path).bytes, 0.0);
}

// Under the 2 GiB address limit (budget 1.6 GB): eight 900 MB record files (sparse: no disk
// used, and never read) or forty 15-minute generated motions at 1e-4 s are refused in well
// under a second, before a byte of them is read or a sample generated, at exit 2 naming the field.
TEST(ParseMemory, MotionsTooLargeToReadAreRefusedBeforeTheyAreRead) {
  if (!kAddressLimit) GTEST_SKIP() << "no address-space limit under AddressSanitizer";
  TempDir dir;
  json records = json::array();
  for (int i = 0; i < 8; ++i) {
    const fs::path p = dir.path / (std::to_string(i) + "_record.txt");  // not "r" + ...: a false -Wrestrict in gcc 12
    write_file(p, "0 0\n");
    fs::resize_file(p, 900'000'000);
    records.push_back({{"type", "record"}, {"path", p.string()}, {"format", "two_column"}, {"units", "g"}});
  }
  const fs::path many = dir.write("many.json", std::string("{") + kObject + R"(, "motions": )" + records.dump() + "}");
  for (const std::string command : {"simulate", "motion info"}) {
    const RunResult r = run_limited(command + " " + quote(many.string()), 10);
    EXPECT_EQ(r.code, 2) << command << ": " << r.err;
    EXPECT_THAT(r.err, StartsWith("plinth: error: motions: reading the motions would need about ")) << command;
    EXPECT_THAT(r.err, HasSubstr("give fewer or shorter motions"));
  }
  // One such file: named by its path.
  const fs::path one = dir.write("one.json", std::string("{") + kObject + R"(, "motion": )" + records[0].dump() + "}");
  RunResult r = run_limited("simulate " + quote(one.string()), 10);
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_THAT(r.err, StartsWith("plinth: error: motion.path: reading the motions would need about "));

  json generated = json::array();
  for (int i = 0; i < 40; ++i) {
    generated.push_back({{"type", "harmonic"}, {"frequency", 2}, {"acceleration_amplitude", 0.2}, {"units", "g"},
                         {"duration", 900}, {"dt", 1e-4}});
  }
  const fs::path gen = dir.write("gen.json", R"({"object": {"shape": "block", "width": 0.3, "height": 0.6, "mass": 20},
    "clearance": 0.1, "motions": )" + generated.dump() + "}");
  r = run_limited("recommend " + quote(gen.string()), 10);
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_THAT(r.err, StartsWith("plinth: error: motions: reading the motions would need about 11.5 GB"));
  // A real record passes the check (its estimate is a few MB).
  const fs::path at2 = fs::path(PLINTH_RECORDS_DIR) / "at2" / "RSN1633_MANJIL_ABBAR--L.AT2";
  if (fs::exists(at2)) {
    const fs::path real = dir.write("real.json", std::string("{") + kObject + R"(, "motion": {"type": "record", "path": )" +
                                                     json(at2.string()).dump() + "}}");
    r = run_limited("motion info " + quote(real.string()));
    EXPECT_EQ(r.code, 0) << r.err;
  }
}

// 1.6e6 rows x 13 columns = 2.1e7 values: above the in-memory limit, so `simulate` without a
// file refuses it, while --histories streams it (to /dev/null here: 500 MB of text).
TEST(HistoryLimits, StreamedHistoriesHaveNoValueLimitHistoriesInMemoryDo) {
  TempDir dir;
  const fs::path spec = dir.write("s.json", std::string("{") + kObject + R"(,
    "motion": {"type": "harmonic", "frequency": 2, "acceleration_amplitude": 0.1, "units": "g", "duration": 16},
    "options": {"history_dt": 1e-5, "after_motion": 0,
                "histories": ["theta", "theta_dot", "x", "x_dot", "y", "y_dot", "mode", "normal_force",
                              "friction_force", "cg_acceleration", "ground_acceleration", "top_acceleration"]}})");
  RunResult r = run_limited("simulate " + quote(spec.string()));
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_THAT(r.err, StartsWith("plinth: error: options.history_dt: the histories would hold about 20800013 values"));
  EXPECT_THAT(r.err, HasSubstr("--histories FILE"));
  // 2e7 values formatted: 6 s alone in Release, 20 s under ctest -j2, minutes under ASan.
  if (!kAddressLimit) GTEST_SKIP() << "too slow under AddressSanitizer; covered by the Release run";
  r = run_limited("simulate " + quote(spec.string()) + " --histories /dev/null --out " + quote((dir.path / "s.out").string()), 60);
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(json::parse(read_file(dir.path / "s.out"))["termination"], "end_of_motion");
}

// A file of gigabytes is announced on stderr before the run starts (here 1e9 rows into
// /dev/null, which has no free space to check; the run is stopped after 3 s).
TEST(HistoryLimits, AHugeStreamedFileIsAnnouncedBeforeTheRun) {
  TempDir dir;
  const fs::path spec = dir.write("s.json", std::string("{") + kObject + R"(,
    "motion": {"type": "harmonic", "frequency": 2, "acceleration_amplitude": 0.1, "units": "g", "duration": 10},
    "options": {"histories": ["theta", "x"], "after_motion": 0, "history_dt": 1e-8}})");
  const RunResult r = run_shell("timeout -s KILL 3 " + quote(PLINTH_BINARY) + " simulate " + quote(spec.string()) +
                                " --histories /dev/null");
  EXPECT_THAT(r.err, StartsWith("plinth: note: --histories /dev/null gets about 1000000001 rows, up to 75.0 GB of CSV"));
}

// Streamed histories that cannot fit on the disk: refused before the run, naming history_dt,
// with the rows, the size and the free space; no file is left.
TEST(HistoryLimits, StreamedHistoriesLargerThanTheFreeDiskAreRefused) {
  TempDir dir;
  struct statvfs vfs {};
  ASSERT_EQ(::statvfs(dir.path.c_str(), &vfs), 0);
  const double free = static_cast<double>(vfs.f_bavail) * static_cast<double>(vfs.f_frsize);
  // 3 columns of at most 25 bytes: dt such that the rows need 10x the free space.
  const double rows = 10 * free / 75, dt = 10.0 / rows;
  const fs::path spec = dir.write("s.json", std::string("{") + kObject + R"(,
    "motion": {"type": "harmonic", "frequency": 2, "acceleration_amplitude": 0.1, "units": "g", "duration": 10},
    "options": {"histories": ["theta", "x"], "after_motion": 0, "history_dt": )" + json(dt).dump() + "}}");
  const RunResult r = run_limited("simulate " + quote(spec.string()) + " --histories " + quote((dir.path / "h.csv").string()));
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_THAT(r.err, StartsWith("plinth: error: options.history_dt: the histories would write about "));
  EXPECT_THAT(r.err, HasSubstr(" free: "));
  EXPECT_FALSE(fs::exists(dir.path / "h.csv"));
  EXPECT_FALSE(fs::exists(dir.path / "h.csv.tmp"));
}

}  // namespace
}  // namespace plinth
