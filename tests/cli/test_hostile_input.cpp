// Hostile and careless input, through the binary: outputs that are inputs, devices,
// FIFOs, missing or unwritable folders, signals during a write, inputs that never end or are
// huge, and the messages and exit codes of each. Every run has a time limit and (except under
// AddressSanitizer, which reserves terabytes of address space) an address-space limit, so that
// a hang or an unbounded allocation fails the test instead of the CI job.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <random>

#include <nlohmann/json.hpp>

#include "cli_helpers.hpp"
#include "test_support.hpp"
#include "plinth/spec/run_files.hpp"

namespace plinth::testing {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using ::testing::HasSubstr;
using ::testing::StartsWith;

const char* kSmallSpec = R"({
  "object": {"shape": "block", "width": 0.2, "height": 0.6, "mass": 12},
  "surface": {"mu_s": 0.3},
  "motion": {"type": "harmonic", "frequency": 2, "acceleration_amplitude": 0.1, "units": "g", "duration": 0.5},
  "options": {"histories": ["theta", "x"], "after_motion": 0}})";

// ---- files destroyed or half-written -----------------------------------------------------------

TEST(HostileFiles, AnOutputThatIsTheSpecIsRefusedAndTheSpecKept) {
  TempDir dir;
  const fs::path spec = dir.write("s.json", kSmallSpec);
  for (const std::string& via : {spec.string(), (dir.path / "." / "s.json").string()}) {
    const RunResult r = run_limited("simulate " + quote(spec.string()) + " --out " + quote(via));
    EXPECT_EQ(r.code, 2) << r.err;
    EXPECT_THAT(r.err, HasSubstr("--out"));
    EXPECT_THAT(r.err, HasSubstr("is also an input"));
    EXPECT_EQ(read_file(spec), kSmallSpec);
  }
  const fs::path link = dir.path / "link.json";
  fs::create_symlink(spec, link);
  const RunResult r = run_limited("simulate " + quote(spec.string()) + " --histories " + quote(link.string()));
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_EQ(read_file(spec), kSmallSpec);
}

TEST(HostileFiles, AnOutputThatIsARecordTheSpecReadsIsRefused) {
  TempDir dir;
  const std::string record = "0 0\n0.01 0.1\n0.02 0\n";
  dir.write("rec.txt", record);
  json spec = json::parse(kSmallSpec);
  spec["motion"] = {{"type", "record"}, {"path", "rec.txt"}, {"units", "g"}};
  const fs::path file = dir.write("s.json", spec.dump());
  const RunResult r = run_limited("simulate " + quote(file.string()) + " --histories " + quote((dir.path / "rec.txt").string()));
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_THAT(r.err, HasSubstr("is also an input"));
  EXPECT_EQ(read_file(dir.path / "rec.txt"), record);
}

TEST(HostileFiles, SweepAndMergeRefuseToOverwriteTheirInputs) {
  TempDir dir;
  const fs::path spec = kSource / "examples" / "sweep_mu_gamma.json";
  const fs::path copy = dir.path / "sweep.json";
  fs::copy_file(spec, copy);
  const std::string before = read_file(copy);
  RunResult r = run_limited("sweep " + quote(copy.string()) + " --out-csv " + quote(copy.string()));
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_THAT(r.err, HasSubstr("--out-csv"));
  EXPECT_EQ(read_file(copy), before);

  const fs::path shard = dir.write("shard.csv", "# plinth sweep points=1 rows=1 spec=x\npoint,motion_index\n");
  r = run_limited("merge " + quote(shard.string()) + " --out " + quote(shard.string()));
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_THAT(r.err, StartsWith("plinth: error: --out"));
}

TEST(HostileFiles, AFailingOutputLeavesNoneOfTheOthers) {
  // Every output is checked before the run: a folder given as --out must not leave h.csv.
  TempDir dir;
  const fs::path spec = dir.write("s.json", kSmallSpec);
  const fs::path h = dir.path / "h.csv";
  fs::create_directory(dir.path / "folder");
  RunResult r = run_limited("simulate " + quote(spec.string()) + " --histories " + quote(h.string()) + " --out " +
                            quote((dir.path / "folder").string()));
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_THAT(r.err, HasSubstr("--out"));
  EXPECT_FALSE(fs::exists(h));
  EXPECT_FALSE(fs::exists(h.string() + ".tmp"));

  // The same file twice: one would silently replace the other.
  r = run_limited("simulate " + quote(spec.string()) + " --histories " + quote(h.string()) + " --out " +
                  quote(h.string()));
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_THAT(r.err, HasSubstr("also given as"));
  EXPECT_FALSE(fs::exists(h));

  // merge: --out-json a folder, --out must not appear.
  const fs::path m = dir.path / "m.csv";
  const fs::path shard = dir.write("shard.csv", "# plinth sweep points=1 rows=1 spec=x\npoint,motion_index\n");
  r = run_limited("merge " + quote(shard.string()) + " --out " + quote(m.string()) + " --out-json " +
                  quote((dir.path / "folder").string()));
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_FALSE(fs::exists(m));
}

TEST(HostileFiles, AMissingOrUnwritableFolderIsRefusedBeforeTheRunWithTheReason) {
  TempDir dir;
  const fs::path spec = dir.write("s.json", kSmallSpec);
  RunResult r = run_limited("simulate " + quote(spec.string()) + " --out " + quote((dir.path / "no" / "x.json").string()));
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_THAT(r.err, HasSubstr("does not exist"));
  r = run_limited("sweep " + quote((kSource / "examples" / "sweep_mu_gamma.json").string()) + " --out-json " +
                  quote((dir.path / "no" / "x.json").string()));
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_THAT(r.err, StartsWith("plinth: error: --out-json"));
  if (::geteuid() == 0) GTEST_SKIP() << "root may write into a read-only folder";
  const fs::path locked = dir.path / "locked";
  fs::create_directory(locked);
  fs::permissions(locked, fs::perms::owner_read | fs::perms::owner_exec);
  r = run_limited("simulate " + quote(spec.string()) + " --out " + quote((locked / "x.json").string()));
  fs::permissions(locked, fs::perms::owner_all);
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_THAT(r.err, HasSubstr("not writable"));
}

TEST(HostileFiles, AFifoOutputIsWrittenThroughNotReplaced) {
  TempDir dir;
  const fs::path spec = dir.write("s.json", kSmallSpec);
  const fs::path fifo = dir.path / "pipe";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const fs::path got = dir.path / "got.json";
  // The reader in the background; the write blocks until it opens the FIFO.
  const RunResult r = run_shell("(timeout -s KILL 30 cat " + quote(fifo.string()) + " > " + quote(got.string()) +
                                " &); timeout -s KILL 30 " + quote(PLINTH_BINARY) + " simulate " +
                                quote(spec.string()) + " --out " + quote(fifo.string()) + "; rc=$?; wait; exit $rc");
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(fs::is_fifo(fifo));
  for (int i = 0; i < 100 && read_file(got).empty(); ++i) ::usleep(50000);  // cat may still be finishing
  const std::string text = read_file(got);
  ASSERT_FALSE(text.empty());
  EXPECT_TRUE(json::parse(text).contains("max_theta_over_alpha"));
  // /dev/null as an output: written to, and still a character device afterwards.
  const RunResult n = run_limited("simulate " + quote(spec.string()) + " --out /dev/null");
  EXPECT_EQ(n.code, 0) << n.err;
  EXPECT_TRUE(fs::is_character_file("/dev/null"));
}

TEST(HostileFiles, ASymbolicLinkOutputIsWrittenThroughNotReplaced) {
  TempDir dir;
  const fs::path spec = dir.write("s.json", kSmallSpec);
  const fs::path real = dir.write("real.json", "old");
  const fs::path link = dir.path / "link.json";
  fs::create_symlink(real, link);
  const RunResult r = run_limited("simulate " + quote(spec.string()) + " --out " + quote(link.string()));
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(fs::is_symlink(link));
  EXPECT_TRUE(json::parse(read_file(real)).contains("max_theta_over_alpha"));
  // /dev/stdout redirected to a file: the output lands in that file and /dev/stdout stays a link.
  const fs::path redirected = dir.path / "stdout.json";
  const bool stdout_was_a_link = fs::is_symlink("/dev/stdout");
  const RunResult s = run_shell("(timeout -s KILL 30 " + quote(PLINTH_BINARY) + " simulate " + quote(spec.string()) +
                                " --out /dev/stdout > " + quote(redirected.string()) + ")");
  EXPECT_EQ(s.code, 0) << s.err;
  EXPECT_EQ(fs::is_symlink("/dev/stdout"), stdout_was_a_link);
  EXPECT_TRUE(json::parse(read_file(redirected)).contains("max_theta_over_alpha"));
}

TEST(HostileFiles, TemporariesAreRemovedOnSigtermAndTheSignalStillEndsTheProcess) {
  // In a child: register a temporary as write_files_atomically does, then receive SIGTERM.
  TempDir dir;
  const fs::path tmp = dir.path / "out.json.tmp";
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    cli::remove_temporaries_on_signal();
    cli::TemporaryFile t(tmp);
    write_file(tmp, "half");
    ::raise(SIGTERM);
    ::_exit(0);  // not reached: the handler re-raises with the default action
  }
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  EXPECT_TRUE(WIFSIGNALED(status));
  if (WIFSIGNALED(status)) {
    EXPECT_EQ(WTERMSIG(status), SIGTERM);
  }
  EXPECT_FALSE(fs::exists(tmp));
}

// ---- crashes and unbounded memory -------------------------------------------------------------

// The spec with `options` merged into its options section.
std::string small_spec_with(const std::string& options) {
  json j = json::parse(kSmallSpec);
  j["options"].update(json::parse(options));
  return j.dump();
}

TEST(HostileMemory, InputsThatNeverEndOrAreHugeAreRefusedBeforeReading) {
  TempDir dir;
  const fs::path fifo = dir.path / "pipe.json";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  // A FIFO without a writer would block the open forever; /dev/zero would never end.
  for (const std::string& input : {std::string("/dev/zero"), fifo.string()}) {
    RunResult r = run_limited("simulate " + quote(input));
    EXPECT_EQ(r.code, 2) << input << ": " << r.err;
    EXPECT_THAT(r.err, HasSubstr("is not a regular file"));
    r = run_limited("merge " + quote(input) + " --out " + quote((dir.path / "m.csv").string()));
    EXPECT_EQ(r.code, 2) << input << ": " << r.err;
    EXPECT_THAT(r.err, HasSubstr("is not a regular file"));
  }
  // A sparse 2 GiB file: refused by its size, without reading it.
  const fs::path huge = dir.path / "huge.json";
  write_file(huge, "{");
  fs::resize_file(huge, std::uintmax_t{2} << 30);
  const RunResult r = run_limited("simulate " + quote(huge.string()), 10);
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_THAT(r.err, HasSubstr("bytes; input files larger than"));
}

TEST(HostileMemory, AnInlineListAboveTheCapIsRefusedWhileParsing) {
  // 1e7 + 1 samples (20 MB of text): refused at the list's path within the time and 2 GiB
  // limits; without the cap the JSON tree alone grows to ~35 bytes per sample. 7 s alone in
  // Release (24 s under ctest -j2); the sanitizer build, which cannot have the address limit
  // anyway, would take minutes, so it leaves this one to the Release run.
  if (!kAddressLimit) GTEST_SKIP() << "too slow under AddressSanitizer; covered by the Release run";
  TempDir dir;
  std::string text = R"({"object": {"shape": "block", "width": 0.2, "height": 0.6, "mass": 12}, "surface": {"mu_s": 0.3},
    "motion": {"type": "inline", "dt": 0.01, "units": "g", "accel": [)";
  text.reserve(text.size() + 20'000'010);
  for (int i = 0; i < 10'000'000; ++i) text += "0,";
  text += "0]}}";
  const fs::path spec = dir.write("inline.json", text);
  const RunResult r = run_limited("simulate " + quote(spec.string()), 60);
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_THAT(r.err, StartsWith("plinth: error: motion.accel: has more than 10000000 entries"));
}

// Held in memory (no --histories file), the 5e8 rows of history_dt 1e-9 are refused; streamed
// to a file they are bounded by the disk instead (test_parse_memory_cli.cpp, HistoryLimits).
TEST(HostileMemory, HistoriesTooLargeForMemoryAreRefusedNamingHistoryDt) {
  TempDir dir;
  const fs::path spec = dir.write("s.json", small_spec_with(R"({"history_dt": 1e-9})"));
  const RunResult r = run_limited("simulate " + quote(spec.string()) + " --out " + quote((dir.path / "s.out").string()));
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_THAT(r.err, StartsWith("plinth: error: options.history_dt: "));
  EXPECT_FALSE(fs::exists(dir.path / "s.out"));
}

TEST(HostileMemory, AGridTooLargeForMemoryIsRefusedBeforeItIsBuilt) {
  TempDir dir;
  const fs::path spec = dir.write("g.json", R"({
    "object": {"shape": "block", "width": 0.1, "height": 0.2, "mass": 5.0},
    "surface": {"mu_s": 0.3},
    "motion": {"type": "harmonic", "displacement_amplitude": 0.0015, "frequency": 9.2, "duration": 0.1},
    "sweep": {"grid": {"surface.mu_s": {"from": 0.1, "to": 0.8, "steps": 1000000},
                       "object.width": {"from": 0.05, "to": 0.2, "steps": 1000}},
              "outputs": ["max_theta_over_alpha"]}})");
  RunResult r = run_limited("sweep " + quote(spec.string()));
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_THAT(r.err, StartsWith("plinth: error: sweep.grid: has 1000000000 points"));
  // A list index beyond size_t in a sweep path: the list has no such entry (not "stoul").
  const fs::path index = dir.write("i.json", R"({
    "object": {"shape": "block", "width": 0.1, "height": 0.2, "mass": 5.0}, "surface": {"mu_s": 0.3},
    "motions": [{"type": "harmonic", "displacement_amplitude": 0.0015, "frequency": 9.2, "duration": 0.1}],
    "sweep": {"grid": {"motions[99999999999999999999999].scale": {"values": [1, 2]}}, "outputs": ["max_theta_over_alpha"]}})");
  r = run_limited("sweep " + quote(index.string()));
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_THAT(r.err, HasSubstr("does not exist"));
}

TEST(HostileMemory, FragilityAndRecommendRunsTooLargeForMemoryAreRefusedBeforeTheyStart) {
  // The budget is 3/4 of the 2 GiB address limit (1.6 GB); under AddressSanitizer there is no
  // limit and the budget is the machine's, so the refusals are checked in the Release run.
  if (!kAddressLimit) GTEST_SKIP() << "no address-space limit under AddressSanitizer";
  TempDir dir;
  // 8 records x 1e6 levels: 8e6 rows of the runs table, about 20 GB.
  const fs::path frag = dir.write("f.json", R"({
    "object": {"shape": "block", "width": 0.2, "height": 0.6, "mass": 12}, "surface": {"mu_s": 0.5},
    "motions": "default",
    "fragility": {"measure": "pga", "units": "g", "levels": {"from": 0.05, "to": 2, "steps": 1000000}}})");
  RunResult r = run_limited("fragility " + quote(frag.string()) + " --runs-csv " + quote((dir.path / "runs.csv").string()));
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_THAT(r.err, StartsWith("plinth: error: fragility.levels: the 8 records x 1000000 levels would need about "));
  EXPECT_THAT(r.err, HasSubstr("use fewer levels"));
  EXPECT_FALSE(fs::exists(dir.path / "runs.csv"));
  // Under a 1 GiB limit (budget 0.8 GB) two 9e6-sample motions (290 MB) parse, but with the
  // search scene's copy and at least one sensitivity scene's they would not fit: refused at
  // "motions" before the search (6 s, most of it generating the samples).
  const fs::path rec = dir.write("r.json", R"({
    "object": {"shape": "block", "width": 0.3, "height": 0.6, "mass": 20}, "clearance": 0.1,
    "motions": {"list": [{"type": "harmonic", "frequency": 2, "acceleration_amplitude": 0.2, "units": "g", "duration": 900, "dt": 1e-4},
                         {"type": "harmonic", "frequency": 3, "acceleration_amplitude": 0.2, "units": "g", "duration": 900, "dt": 1e-4}]}})");
  r = run_shell("timeout -s KILL 60 sh -c " +
                quote("ulimit -v 1048576; exec " + quote(PLINTH_BINARY) + " recommend " + quote(rec.string())));
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_THAT(r.err, StartsWith("plinth: error: motions: the recommendation over 2 motions would need about "));
}

TEST(HostileMemory, ThreadCountsAreWholeNumbersAndCappedAtTheCores) {
  TempDir dir;
  const fs::path spec = dir.write("s.json", kSmallSpec);
  RunResult r = run_limited("simulate " + quote(spec.string()) + " --threads -1");
  EXPECT_EQ(r.code, 2);
  EXPECT_THAT(r.err, HasSubstr("must be a whole number >= 0"));
  EXPECT_LT(r.err.size(), 200u) << r.err;  // not DBL_MAX in 309 digits
  // 100000 threads over a 24-row sweep: runs (capped), same rows as one thread.
  const std::string sweep = quote((kSource / "examples" / "sweep_mu_gamma.json").string());
  r = run_limited("sweep " + sweep + " --threads 100000");
  ASSERT_EQ(r.code, 0) << r.err;
  const RunResult one = run_limited("sweep " + sweep + " --threads 1");
  ASSERT_EQ(one.code, 0) << one.err;
  EXPECT_EQ(r.out, one.out);
}

// ---- messages that say what is wrong -----------------------------------------------------------

TEST(HostileMessages, UnreadableSpecsSayWhatTheFileIs) {
  TempDir dir;
  const fs::path loop = dir.path / "loop.json";
  fs::create_symlink(loop, loop);
  const fs::path utf16 = dir.write("u16.json", std::string("\xFF\xFE{\0}\0", 6));
  const fs::path binary = dir.write("bin.json", std::string("\x7F" "ELF\x02\x01\x01\0\0\0", 10));
  const std::vector<std::pair<fs::path, std::string>> cases{
      {loop, "symbolic links"}, {utf16, "UTF-16"}, {binary, "NUL byte at offset 7"}};
  for (const auto& [file, says] : cases) {
    const RunResult r = run_limited("simulate " + quote(file.string()));
    EXPECT_EQ(r.code, 2) << r.err;
    EXPECT_THAT(r.err, HasSubstr(says)) << file;
  }
}

TEST(HostileMessages, OptionRangesNameTheKeyAndPrintShortNumbers) {
  TempDir dir;
  const std::vector<std::pair<std::string, std::string>> cases{
      {R"({"rtol": 1e300})", "options.rtol: must be in (0, 1), got 1e+300"},
      {R"({"rtol": 1})", "options.rtol: must be in (0, 1), got 1"},
      {R"({"overturn_angle": 2})", "options.overturn_angle: must be in (0, pi/2] rad, got 2"},
      {R"({"event_tol": 0.30000000000000004, "max_events": 0.5})", "options.max_events: "},
  };
  for (const auto& [options, says] : cases) {
    const fs::path spec = dir.write("s.json", small_spec_with(options));
    const RunResult r = run_limited("simulate " + quote(spec.string()));
    EXPECT_EQ(r.code, 2) << r.err;
    EXPECT_THAT(r.err, StartsWith("plinth: error: " + says)) << options;
  }
  const fs::path spec = dir.write("m.json", std::string(kSmallSpec).replace(std::string(kSmallSpec).find("12"), 2, "1e400"));
  const RunResult r = run_limited("simulate " + quote(spec.string()));
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_THAT(r.err, StartsWith("plinth: error: object.mass: "));
}

TEST(HostileMessages, ADecimalCommaRecordIsNamedAsSuch) {
  TempDir dir;
  const fs::path at2 = dir.write("comma.AT2",
                                 "PEER STRONG MOTION DATABASE RECORD\nX\nACCELERATION TIME SERIES IN UNITS OF G\n"
                                 "NPTS=    4, DT=   .0100 SEC\n 0,001 0,002 0,003 0,004\n");
  RunResult r = run_limited("motion info " + quote(at2.string()));
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_THAT(r.err, HasSubstr("decimal commas"));
  const fs::path txt = dir.write("comma.txt", "0,00 0,001\n0,01 0,002\n0,02 0,003\n");
  r = run_limited("motion info " + quote(txt.string()) + " --units g");
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_THAT(r.err, HasSubstr("decimal commas"));
}

// ---- --resume: damaged rows refused, harmless formatting accepted ----------------------------

struct ResumeCase {
  TempDir dir;
  std::string sweep = quote((kSource / "examples" / "sweep_mu_gamma.json").string());
  fs::path csv = dir.path / "s.csv";
  std::string full;  // the serial run's CSV
  std::vector<std::string> lines;
  ResumeCase() {
    const RunResult r = run_limited("sweep " + sweep + " --threads 1 --out-csv " + quote(csv.string()));
    EXPECT_EQ(r.code, 0) << r.err;
    full = read_file(csv);
    std::istringstream in(full);
    for (std::string l; std::getline(in, l);) lines.push_back(l);
  }
  std::string joined(const std::vector<std::string>& ls, const std::string& eol = "\n") const {
    std::string out;
    for (const auto& l : ls) out += l + eol;
    return out;
  }
  RunResult resume(const std::string& text) {
    write_file(csv, text);
    return run_limited("sweep " + sweep + " --resume --out-csv " + quote(csv.string()));
  }
};

TEST(HostileResume, BlankLinesAndCrlfAreAcceptedAndGiveTheSerialResult) {
  ResumeCase c;
  ASSERT_GT(c.lines.size(), 12u);
  std::vector<std::string> half(c.lines.begin(), c.lines.begin() + 12);
  RunResult r = c.resume(c.joined(half, "\r\n") + "\r\n\n");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(read_file(c.csv), c.full);
  r = c.resume(c.joined(half) + "\n\n\n");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(read_file(c.csv), c.full);
}

TEST(HostileResume, ConflictingRowsAreRefusedWithBothLineNumbers) {
  ResumeCase c;
  std::vector<std::string> ls(c.lines.begin(), c.lines.begin() + 6);
  // Line 7 repeats point 0 (line 2, under the header) with another max_abs_slide.
  std::string other = c.lines[1];
  other.replace(other.find(",0.00"), 5, ",0.01");
  ls.push_back(other);
  RunResult r = c.resume(c.joined(ls));
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_THAT(r.err, HasSubstr("line 7: point 0 motion 0 differs from line 2"));
  // The same row twice is harmless.
  ls.back() = c.lines[1];
  r = c.resume(c.joined(ls));
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(read_file(c.csv), c.full);
}

TEST(HostileResume, CellsPlinthCannotHaveWrittenAreRefusedWithTheColumn) {
  ResumeCase c;
  const std::vector<std::pair<std::string, std::string>> damage{
      {"0.0019088655747202185", "NOTANUMBER"}, {"0.0019088655747202185", "nan"}, {"0.0019088655747202185", "1e999"},
      {"slide", "sliding"}};
  for (const auto& [from, to] : damage) {
    std::vector<std::string> ls(c.lines.begin(), c.lines.begin() + 6);
    const auto at = ls[1].find(from);
    ASSERT_NE(at, std::string::npos) << ls[1];
    ls[1].replace(at, from.size(), to);
    const RunResult r = c.resume(c.joined(ls));
    EXPECT_EQ(r.code, 2) << to << ": " << r.err;
    EXPECT_THAT(r.err, HasSubstr("line 2: ")) << r.err;  // the CSV file's own line numbers
    EXPECT_THAT(r.err, HasSubstr(to)) << r.err;
  }
  // A point index out of range, a negative or huge one, a missing column.
  for (const std::string& bad : {std::string("99"), std::string("-1"), std::string("99999999999999999999999")}) {
    std::vector<std::string> ls(c.lines.begin(), c.lines.begin() + 4);
    ls[3] = bad + ls[3].substr(ls[3].find(','));
    const RunResult r = c.resume(c.joined(ls));
    EXPECT_EQ(r.code, 2) << bad << ": " << r.err;
    EXPECT_THAT(r.err, HasSubstr("line 4: "));
  }
  std::vector<std::string> ls(c.lines.begin(), c.lines.begin() + 4);
  ls[3] = ls[3].substr(0, ls[3].rfind(','));
  const RunResult r = c.resume(c.joined(ls));
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_THAT(r.err, HasSubstr("line 4: has 11 fields, the header 12"));
}

TEST(HostileResume, MergeInputErrorsExitTwoAndHostileMetadataAllocatesNothing) {
  TempDir dir;
  const std::string out = " --out " + quote((dir.path / "m.csv").string());
  fs::create_directory(dir.path / "folder");
  for (const fs::path& input : {dir.path / "missing.csv", dir.path / "folder"}) {
    const RunResult r = run_limited("merge " + quote(input.string()) + out);
    EXPECT_EQ(r.code, 2) << r.err;
    EXPECT_THAT(r.err, StartsWith("plinth: error: " + input.string() + ": "));
  }
  const fs::path a = dir.write("a.csv", "# plinth sweep points=2 rows=2 spec=aaaa shard=0/2\npoint,x,motion_index,motion,impacts\n0,1,0,m,3\n");
  const fs::path b = dir.write("b.csv", "# plinth sweep points=2 rows=2 spec=bbbb shard=1/2\npoint,x,motion_index,motion,impacts\n1,2,0,m,3\n");
  RunResult r = run_limited("merge " + quote(a.string()) + " " + quote(b.string()) + out);
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_THAT(r.err, HasSubstr("comes from another sweep spec"));
  // 1e18 points claimed by the metadata: "rows are missing", not bad_alloc.
  const fs::path huge = dir.write("h.csv", "# plinth sweep points=1000000000000000000 rows=1000000000000000000 spec=aaaa\n"
                                           "point,x,motion_index,motion,impacts\n0,1,0,m,3\n");
  r = run_limited("merge " + quote(huge.string()) + out);
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_THAT(r.err, HasSubstr("rows are missing (points 1, 2, 3"));
  EXPECT_FALSE(fs::exists(dir.path / "m.csv"));
}

// ---- a history row that lied --------------------------------------------------------------------

TEST(HostileHistory, GroundAccelerationAtTheRecordsLastSampleIsThatSample) {
  // RSN1633 L ends on -0.2599064E-03 g; before the fix its row read 0 (the zero motion after
  // the record), so integrating the history gave the wrong final ground velocity.
  const auto records = records_dir();
  if (!records) GTEST_SKIP() << "shared records folder not found";
  TempDir dir;
  const fs::path at2 = *records / "at2/RSN1633_MANJIL_ABBAR--L.AT2";
  json spec = json::parse(kSmallSpec);
  spec["motion"] = {{"type", "record"}, {"path", at2.string()}};
  spec["options"] = {{"histories", {"ground_acceleration"}}, {"after_motion", 0}};
  const fs::path file = dir.write("s.json", spec.dump());
  const fs::path csv = dir.path / "h.csv";
  const RunResult r = run_limited("simulate " + quote(file.string()) + " --histories " + quote(csv.string()));
  ASSERT_EQ(r.code, 0) << r.err;
  std::istringstream in(read_file(csv));
  std::string line;
  std::getline(in, line);
  ASSERT_EQ(line, "t_s,ground_acceleration_mps2");
  std::vector<double> t, a;
  while (std::getline(in, line)) {
    t.push_back(std::stod(line.substr(0, line.find(','))));
    a.push_back(std::stod(line.substr(line.find(',') + 1)));
  }
  ASSERT_EQ(t.size(), 2676u);  // NPTS: one row per sample (history_dt 0 = the record's step)
  EXPECT_DOUBLE_EQ(t.back(), 2675 * 0.02);
  // The file's value in g times standard gravity, to the 17 digits the CSV carries.
  EXPECT_NEAR(a.back(), -0.2599064e-3 * 9.80665, 1e-17);
  // Trapezoidal final velocity from the rows equals the record's, to rounding (the last
  // interval alone would be off by half of a.back() * dt = 2.5e-5 m/s).
  double v_rows = 0, v_record = 0;
  for (std::size_t i = 1; i < t.size(); ++i) v_rows += 0.5 * (a[i] + a[i - 1]) * (t[i] - t[i - 1]);
  const std::string text = read_file(at2);
  std::istringstream rec(text.substr(text.find("SEC") + 3));
  std::vector<double> g;
  for (std::string w; rec >> w;) g.push_back(std::stod(w) * 9.80665);
  ASSERT_EQ(g.size(), t.size());
  for (std::size_t i = 1; i < g.size(); ++i) v_record += 0.5 * (g[i] + g[i - 1]) * 0.02;
  EXPECT_NEAR(v_rows, v_record, 1e-12);
}

// ---- extreme magnitudes: invariant under the physics' scaling, or refused ------------------------

// One run of a block (width, height, mass) under a harmonic base motion whose times are all
// multiplied by `time_scale` (frequency, duration, sampling, settling time, event tolerance).
json scaled_run(double width, double height, double mass, double mu_s, double time_scale, int* code, std::string* err) {
  TempDir dir;
  const json spec = {
      {"object", {{"shape", "block"}, {"width", width}, {"height", height}, {"mass", mass}}},
      {"surface", {{"mu_s", mu_s}}},
      {"motion", {{"type", "harmonic"}, {"frequency", 2 / time_scale}, {"acceleration_amplitude", 0.4}, {"units", "g"},
                  {"duration", 2 * time_scale}, {"dt", 0.005 * time_scale}}},
      {"options", {{"after_motion", 2 * time_scale}, {"event_tol", 1e-10 * time_scale}}}};
  const fs::path file = dir.write("s.json", spec.dump());
  const RunResult r = run_limited("simulate " + quote(file.string()));
  *code = r.code;
  *err = r.err;
  return r.code == 0 ? json::parse(r.out) : json();
}

TEST(HostileMagnitudes, ResultsAreInvariantUnderMassAndFroudeScalingOrTheInputIsRefused) {
  // Mass cancels from the equations of motion; scaling every length by L and every time by
  // sqrt(L) at the same accelerations (Froude similarity) leaves theta, the impacts and the
  // modes unchanged and scales the slide by L. Measured differences are below 1e-13 relative;
  // 1e-9 leaves room for other rounding paths and still catches an unscaled tolerance (which
  // showed as 1e-3) or the mass-1e200 collapse. Draws span 24 decades of mass and 8 of size,
  // well past the accepted ranges on both sides, so both branches are exercised.
  std::mt19937 rng(20);
  std::uniform_real_distribution<double> decades(-1, 1);
  int refused = 0, compared = 0;
  for (double mu_s : {0.8, 0.25}) {  // rocking only; sliding only
    int code = 0;
    std::string err;
    const json ref = scaled_run(0.2, 0.6, 12, mu_s, 1, &code, &err);
    ASSERT_EQ(code, 0) << err;
    // Each case must exercise its mode: impacts when rocking, a slide when sliding.
    if (mu_s > 0.5) {
      ASSERT_GT(ref["impacts"].get<int>(), 0);
    } else {
      ASSERT_GT(ref["max_abs_slide"].get<double>(), 0);
    }
    // The scaled run against the reference: rotations and counts equal, the slide / L equal.
    const auto expect_same = [&](const json& run, double L, const std::string& what) {
      EXPECT_NEAR(run["max_theta_over_alpha"].get<double>(), ref["max_theta_over_alpha"].get<double>(),
                  1e-9 * ref["max_theta_over_alpha"].get<double>()) << what;
      EXPECT_EQ(run["impacts"], ref["impacts"]) << what;
      EXPECT_EQ(run["first_mode"], ref["first_mode"]) << what;
      EXPECT_NEAR(run["max_abs_slide"].get<double>() / L, ref["max_abs_slide"].get<double>(),
                  1e-9 * ref["max_abs_slide"].get<double>()) << what;
    };
    for (int draw = 0; draw < 6; ++draw) {
      const double mass = 12 * std::pow(10.0, 12 * decades(rng));
      const json m = scaled_run(0.2, 0.6, mass, mu_s, 1, &code, &err);
      if (mass < 1e-6 || mass > 1e9) {
        EXPECT_EQ(code, 2) << "mass " << mass;
        EXPECT_THAT(err, HasSubstr("object.mass: ")) << err;
        ++refused;
        continue;
      }
      ++compared;
      ASSERT_EQ(code, 0) << "mass " << mass << ": " << err;
      expect_same(m, 1, "mass " + std::to_string(mass));
    }
    for (int draw = 0; draw < 6; ++draw) {
      const double L = std::pow(10.0, 4 * decades(rng));
      const json s = scaled_run(0.2 * L, 0.6 * L, 12, mu_s, std::sqrt(L), &code, &err);
      if (0.2 * L < 1e-3 || 0.6 * L > 1e3) {
        EXPECT_EQ(code, 2) << "L " << L;
        EXPECT_THAT(err, HasSubstr("object.")) << err;
        ++refused;
        continue;
      }
      ++compared;
      ASSERT_EQ(code, 0) << "L " << L << ": " << err;
      expect_same(s, L, "L " + std::to_string(L));
    }
  }
  EXPECT_GT(refused, 0);
  EXPECT_GT(compared, 0);
  // Initial rates beyond the physical range are refused, not integrated into 1e286.
  TempDir dir;
  json spec = json::parse(kSmallSpec);
  spec["initial"] = {{"theta_dot", 1e300}};
  const RunResult r = run_limited("simulate " + quote(dir.write("t.json", spec.dump()).string()));
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_THAT(r.err, StartsWith("plinth: error: initial.theta_dot: "));
}

}  // namespace
}  // namespace plinth::testing
