// Record readers: every AT2 and two-column acceleration file of the shared record set
// against MANIFEST.csv, and every error path on small synthetic inputs.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <optional>
#include <map>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "plinth/objects/body.hpp"
#include "plinth/objects/motion_readers.hpp"

namespace plinth {
namespace {

namespace fs = std::filesystem;

// Same search as records_dir() in tests/test_support.hpp, which does not
// compile with g++ 12 as committed (its braced list mixes char* from std::getenv with
// const char*, so the initializer_list type cannot be deduced). Switch back to
// `#include "test_support.hpp"` and records_dir() once that is fixed.
std::optional<fs::path> records_dir() {
  const char* candidates[] = {std::getenv("PLINTH_RECORDS_DIR"), PLINTH_RECORDS_DIR, "/work/shared/records"};
  for (const char* candidate : candidates) {
    if (candidate && fs::is_regular_file(fs::path(candidate) / "MANIFEST.csv")) return fs::path(candidate);
  }
  return std::nullopt;
}

// ---- MANIFEST.csv (RFC 4180 quoting: some station names hold commas) ----

std::vector<std::string> split_csv_row(const std::string& line) {
  std::vector<std::string> out(1);
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        out.back() += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        out.back() += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      out.emplace_back();
    } else if (c != '\r') {
      out.back() += c;
    }
  }
  return out;
}

std::vector<std::string> split_bar(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  for (std::string part; std::getline(ss, part, '|');) out.push_back(part);
  return out;
}

using Row = std::map<std::string, std::string>;

std::vector<Row> read_manifest(const fs::path& dir) {
  std::ifstream in(dir / "MANIFEST.csv");
  std::string line;
  std::getline(in, line);
  const std::vector<std::string> header = split_csv_row(line);
  std::vector<Row> rows;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    const std::vector<std::string> cells = split_csv_row(line);
    Row row;
    for (std::size_t i = 0; i < header.size() && i < cells.size(); ++i) row[header[i]] = cells[i];
    rows.push_back(row);
  }
  return rows;
}

double peak_g(const GroundMotion& m) {
  double p = 0.0;
  for (double a : m.accel_h_mps2) p = std::max(p, std::abs(a));
  return p / kStandardGravity;
}

// MANIFEST pga_g is rounded to 4 decimals (validate_records.py recomputes it the same way,
// g = 9.80665): 1e-3 relative covers the rounding for PGA >= 0.05 g, and 5e-5 g absolute
// (half the last digit) for the low-PGA records (0.0283 g).
void expect_pga(double computed_g, double manifest_g, const std::string& what) {
  EXPECT_NEAR(computed_g, manifest_g, std::max(1e-3 * manifest_g, 5e-5)) << what;
}

// npts x dt: the manifest duration is (npts - 1) dt rounded to the digits given (<= 0.01 s).
void expect_grid(const GroundMotion& m, std::size_t npts, double dt, double duration, const std::string& what) {
  ASSERT_EQ(m.size(), npts) << what;
  EXPECT_NEAR(m.time_s[1] - m.time_s[0], dt, 1e-9) << what;
  EXPECT_NEAR(m.end_time() - m.start_time(), static_cast<double>(npts - 1) * dt, 1e-6 * duration) << what;
  EXPECT_NEAR(m.end_time() - m.start_time(), duration, 0.0051) << what;
}

AccelUnits units_of(const std::string& s) {
  if (s == "g") return AccelUnits::G;
  if (s == "cm/s2") return AccelUnits::CentimetresPerSecond2;
  if (s == "m/s2") return AccelUnits::MetresPerSecond2;
  ADD_FAILURE() << "unknown units " << s;
  return AccelUnits::MetresPerSecond2;
}

TEST(RealRecords, EveryAt2FileParsesAndMatchesManifest) {
  const auto dir = records_dir();
  if (!dir) GTEST_SKIP() << "no records folder";
  int checked = 0;
  for (const Row& row : read_manifest(*dir)) {
    if (row.at("format").rfind("PEER AT2", 0) != 0) continue;
    const fs::path path = *dir / row.at("file");
    const GroundMotion m = read_peer_at2(path);
    validate(m);
    expect_grid(m, std::stoul(row.at("npts")), std::stod(row.at("dt_s")), std::stod(row.at("duration_s")), row.at("file"));
    expect_pga(peak_g(m), std::stod(row.at("pga_g")), row.at("file"));
    EXPECT_EQ(read_record(path, {}), m) << "Auto must sniff AT2";
    ++checked;
  }
  EXPECT_EQ(checked, 23);
  // And every .AT2 in the folder is in the manifest (so none is skipped silently).
  int files = 0;
  for (const auto& e : fs::directory_iterator(*dir / "at2"))
    if (e.path().extension() == ".AT2") ++files;
  EXPECT_EQ(files, checked);
}

TEST(RealRecords, TwoColumnAccelerationFilesParseWithManifestUnits) {
  const auto dir = records_dir();
  if (!dir) GTEST_SKIP() << "no records folder";
  int checked = 0;
  for (const Row& row : read_manifest(*dir)) {
    const std::string& fmt = row.at("format");
    if (fmt.find("-column t[s] acc") == std::string::npos) continue;
    const fs::path path = *dir / row.at("file");
    RecordReadOptions opt;
    opt.units = units_of(row.at("units"));
    const std::vector<std::string> npts = split_bar(row.at("npts")), pga = split_bar(row.at("pga_g")),
                                   dur = split_bar(row.at("duration_s"));
    if (npts.size() == 1) {
      const GroundMotion m = read_two_column(path, opt);
      validate(m);
      expect_grid(m, std::stoul(npts[0]), std::stod(row.at("dt_s")), std::stod(dur[0]), row.at("file"));
      expect_pga(peak_g(m), std::stod(pga[0]), row.at("file"));
      EXPECT_EQ(read_record(path, opt), m) << "Auto must fall back to two-column";
    } else {
      // Multi-component (sct190985.txt, t a1 a2 a3): refused without a column, each read with one.
      EXPECT_THROW(read_two_column(path, opt), MotionReadError);
      for (std::size_t c = 0; c < npts.size(); ++c) {
        opt.column = static_cast<int>(c + 1);
        const GroundMotion m = read_two_column(path, opt);
        expect_grid(m, std::stoul(npts[c]), std::stod(row.at("dt_s")), std::stod(dur[c]), row.at("file"));
        expect_pga(peak_g(m), std::stod(pga[c]), row.at("file") + " column " + std::to_string(c + 1));
      }
    }
    ++checked;
  }
  EXPECT_EQ(checked, 21);  // 20 two-column files and sct190985.txt
}

TEST(RealRecords, At2UnitsAreCheckedAgainstTheHeader) {
  const auto dir = records_dir();
  if (!dir) GTEST_SKIP() << "no records folder";
  const fs::path path = *dir / "at2/RSN763_LOMAP_GIL067.AT2";
  RecordReadOptions opt;
  opt.units = AccelUnits::G;
  EXPECT_NO_THROW(read_peer_at2(path, opt));
  opt.units = AccelUnits::CentimetresPerSecond2;
  EXPECT_THROW(read_peer_at2(path, opt), MotionReadError);
  opt = {};
  opt.scale = 2.0;
  EXPECT_NEAR(peak_g(read_peer_at2(path, opt)), 2.0 * 0.3585, 1e-3);
}

// ---- synthetic inputs: every format variant and every error path ----

const std::string kAt2Header =
    "PEER NGA STRONG MOTION DATABASE RECORD\n"
    "Test, 1/1/2000, Station, 90\n"
    "ACCELERATION TIME SERIES IN UNITS OF G\n";

std::string error_of_at2(const std::string& text, const RecordReadOptions& opt = {}) {
  try {
    parse_peer_at2(text, "t.AT2", opt);
  } catch (const MotionReadError& e) {
    return e.what();
  }
  return "<no exception>";
}

std::string error_of_two(const std::string& text, RecordReadOptions opt = {}) {
  if (!opt.units) opt.units = AccelUnits::MetresPerSecond2;
  try {
    parse_two_column(text, "t.txt", opt);
  } catch (const MotionReadError& e) {
    return e.what();
  }
  return "<no exception>";
}

#define EXPECT_HAS(haystack, needle)                                  \
  do {                                                                \
    const std::string h_ = (haystack);                                \
    EXPECT_NE(h_.find(needle), std::string::npos) << "message: " << h_; \
  } while (0)

TEST(PeerAt2, BothHeaderStylesAndValuesWithoutLeadingZero) {
  const std::string values = "  -.5000000E-01   .1000000E+00\n   .2E0  \n";
  const GroundMotion a = parse_peer_at2(kAt2Header + "NPTS=   3, DT=   .0100 SEC,\n" + values, "a.AT2");
  ASSERT_EQ(a.size(), 3u);
  EXPECT_DOUBLE_EQ(a.accel_h_mps2[0], -0.05 * kStandardGravity);
  EXPECT_DOUBLE_EQ(a.accel_h_mps2[2], 0.2 * kStandardGravity);
  EXPECT_DOUBLE_EQ(a.time_s[2], 0.02);
  EXPECT_EQ(a.name, "a");
  // NGA-West2 style "nnnn .dddd NPTS, DT" and CRLF line ends.
  std::string crlf = kAt2Header + "   3   .0100   NPTS, DT\n" + values;
  for (std::size_t p = 0; (p = crlf.find('\n', p)) != std::string::npos; p += 2) crlf.replace(p, 1, "\r\n");
  const GroundMotion b = parse_peer_at2(crlf, "a.AT2");
  EXPECT_EQ(a.accel_h_mps2, b.accel_h_mps2);
  EXPECT_EQ(a.time_s, b.time_s);
  // Older PEA header with filter info on line 4.
  const std::string pea =
      "PACIFIC ENGINEERING AND ANALYSIS STRONG-MOTION DATA\n"
      "IMPERIAL VALLEY 10/15/79 2316, El Centro Array #4, 140\n"
      "ACCELERATION TIME HISTORY IN UNITS OF G,  PGA=   .20000 G, PGV=   39.6246 CM/SEC\n"
      "NPTS=      3, DT=   .0100 SEC,   0 POLE @    40.00000 HZ,  -5 POLE @      .05000 HZ, ACAUSAL\n";
  const GroundMotion c = parse_peer_at2(pea + values, "a.AT2");
  EXPECT_EQ(a.accel_h_mps2, c.accel_h_mps2);
}

TEST(PeerAt2, ErrorsNameFileLineAndCause) {
  EXPECT_HAS(error_of_at2(""), "t.AT2: empty file");
  EXPECT_HAS(error_of_at2(" \n \n"), "empty file");
  EXPECT_HAS(error_of_at2(kAt2Header), "t.AT2:3: file ends inside the 4-line PEER AT2 header");
  EXPECT_HAS(error_of_at2(kAt2Header + "3 values follow\n1 2 3\n"), "t.AT2:4: expected 'NPTS=");
  // One-sample record and NPTS = 0.
  EXPECT_HAS(error_of_at2(kAt2Header + "NPTS= 1, DT= .01 SEC\n .1\n"), "t.AT2:4: NPTS = 1: a record needs at least 2");
  EXPECT_HAS(error_of_at2(kAt2Header + "NPTS= 0, DT= .01 SEC\n"), "NPTS = 0");
  EXPECT_HAS(error_of_at2(kAt2Header + "NPTS= 2.5, DT= .01 SEC\n .1 .2\n"), "not a sample count");
  EXPECT_HAS(error_of_at2(kAt2Header + "NPTS= 2, DT= 0 SEC\n .1 .2\n"), "DT = 0");
  // A finite DT whose times overflow (found by fuzz_records: 8 points at DT = 1e308).
  EXPECT_HAS(error_of_at2(kAt2Header + "NPTS= 3, DT= 1E308 SEC\n .1 .2 .3\n"), "t.AT2:4: time step 1e+308 s over 3 points");
  // Lying headers, both ways.
  EXPECT_HAS(error_of_at2(kAt2Header + "NPTS= 4, DT= .01 SEC\n .1 .2\n .3\n"),
             "t.AT2:6: line 4 says NPTS = 4 but the file holds 3 values");
  EXPECT_HAS(error_of_at2(kAt2Header + "NPTS= 2, DT= .01 SEC\n .1 .2\n .3\n"), "t.AT2:6: more values than NPTS = 2");
  // A huge claimed NPTS must fail on the count, not on an allocation.
  EXPECT_HAS(error_of_at2(kAt2Header + "NPTS= 999999999, DT= .01 SEC\n .1 .2\n"), "holds 2 values");
  EXPECT_HAS(error_of_at2(kAt2Header + "NPTS= 1e300, DT= .01 SEC\n .1 .2\n"), "not a sample count");
  // NaN / inf / overflow / garbage values.
  EXPECT_HAS(error_of_at2(kAt2Header + "NPTS= 3, DT= .01 SEC\n .1 NaN .2\n"), "t.AT2:5: value 'NaN' is not finite");
  EXPECT_HAS(error_of_at2(kAt2Header + "NPTS= 3, DT= .01 SEC\n .1 .2\n -inf\n"), "t.AT2:6: value '-inf' is not finite");
  EXPECT_HAS(error_of_at2(kAt2Header + "NPTS= 2, DT= .01 SEC\n .1 1E999\n"), "not finite");
  EXPECT_HAS(error_of_at2(kAt2Header + "NPTS= 2, DT= .01 SEC\n .1 1.7E308\n"), "overflows");
  EXPECT_HAS(error_of_at2(kAt2Header + "NPTS= 2, DT= .01 SEC\n .1 -1.0E-03-2.0E-03\n"), "is not a number");
  // Not an acceleration file, or unknown units.
  EXPECT_HAS(error_of_at2("PEER NGA STRONG MOTION DATABASE RECORD\nx\nVELOCITY TIME SERIES IN UNITS OF CM/S\nNPTS= 2, DT= .01\n1 2\n"),
             "t.AT2:3: this is a velocity or displacement record");
  const std::string no_units = "PEER NGA STRONG MOTION DATABASE RECORD\nx\nACCELERATION TIME SERIES\nNPTS= 2, DT= .01\n1 2\n";
  EXPECT_HAS(error_of_at2(no_units), "t.AT2:3: no known units");
  RecordReadOptions opt;
  opt.units = AccelUnits::CentimetresPerSecond2;
  EXPECT_NEAR(parse_peer_at2(no_units, "t.AT2", opt).accel_h_mps2[1], 0.02, 1e-15);
  EXPECT_HAS(error_of_at2(kAt2Header + "NPTS= 2, DT= .01\n1 2\n", opt), "header says units of g but units cm/s2");
}

TEST(TwoColumn, SeparatorsCommentsHeaderAndIrregularTimes) {
  RecordReadOptions opt;
  opt.units = AccelUnits::CentimetresPerSecond2;
  const GroundMotion m = parse_two_column(
      "# comment\n"
      "time acceleration\n"
      "\n"
      "0.0, 1.0   # inline comment\n"
      "0.01;2.0\n"
      "0.03\t-3.0\n"
      "  0.1  , 4e0\n",
      "dir/rec.csv", opt);
  EXPECT_EQ(m.name, "rec");
  EXPECT_EQ(m.time_s, (std::vector<double>{0.0, 0.01, 0.03, 0.1}));
  EXPECT_EQ(m.accel_h_mps2, (std::vector<double>{0.01, 0.02, -0.03, 0.04}));
  validate(m);
  opt.units = AccelUnits::G;
  opt.scale = -1.0;
  EXPECT_DOUBLE_EQ(parse_two_column("1 1\n2 2\n", "x", opt).accel_h_mps2[1], -2.0 * kStandardGravity);
  // Times need not start at zero.
  opt.scale = 1.0;
  EXPECT_DOUBLE_EQ(parse_two_column("5 1\n6 2\n", "x", opt).start_time(), 5.0);
}

TEST(TwoColumn, ErrorsNameFileLineAndCause) {
  {
    RecordReadOptions no_units;
    try {
      parse_two_column("0 1\n1 2\n", "t.txt", no_units);
      ADD_FAILURE() << "no units accepted";
    } catch (const MotionReadError& e) {
      EXPECT_HAS(e.what(), "t.txt: two-column files carry no units");
    }
  }
  EXPECT_HAS(error_of_two(""), "t.txt: empty file");
  EXPECT_HAS(error_of_two("# only a comment\n\n"), "no data rows");
  EXPECT_HAS(error_of_two("0 1\n"), "t.txt:1: only one sample");
  EXPECT_HAS(error_of_two("t a\nsecond header\n0 1\n1 2\n"), "t.txt:2: 'second' is not a number (only one header row");
  EXPECT_HAS(error_of_two("0 1\n1 x\n"), "t.txt:2: 'x' is not a number");
  EXPECT_HAS(error_of_two("0 1\n1 2\n1 3\n"), "t.txt:3: time 1 is not after the previous time 1 (line 2)");
  EXPECT_HAS(error_of_two("0 1\n2 2\n1 3\n"), "t.txt:3: time 1 is not after the previous time 2");
  EXPECT_HAS(error_of_two("0 1\n1 nan\n"), "t.txt:2: value 'nan' is not finite");
  EXPECT_HAS(error_of_two("0 1\ninf 1\n"), "not finite");
  EXPECT_HAS(error_of_two("0 1 2 3\n1 2 3 4\n"), "t.txt:1: row has 4 columns");
  EXPECT_HAS(error_of_two("0 1 2 3\n1 2 3 4\n"), "column option");
  EXPECT_HAS(error_of_two("0 1\n1 2 3\n"), "t.txt:2: row has 3 columns but the first data row (line 1) has 2");
  RecordReadOptions col;
  col.column = 3;
  EXPECT_HAS(error_of_two("0 1 2\n1 2 3\n", col), "value column 3 does not exist");
  col.column = 0;
  EXPECT_HAS(error_of_two("0 1 2\n1 2 3\n", col), "column 0 is not accepted");
  col.column = 2;
  col.units = AccelUnits::MetresPerSecond2;
  EXPECT_EQ(parse_two_column("0 1 2\n1 2 3\n", "x", col).accel_h_mps2, (std::vector<double>{2.0, 3.0}));
  EXPECT_HAS(error_of_two("0 1 2\n1 2 nan\n", [] { RecordReadOptions o; o.column = 1; return o; }()), "not finite");
}

class TempDir : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("plinth_test_readers_" + std::to_string(std::random_device{}()));
    fs::create_directories(dir_);
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  fs::path write(const std::string& name, const std::string& text) {
    const fs::path p = dir_ / name;
    std::ofstream(p, std::ios::binary) << text;
    return p;
  }
  fs::path dir_;
};

template <class F>
std::string read_error(F&& f) {
  try {
    f();
  } catch (const MotionReadError& e) {
    return e.what();
  }
  return "<no exception>";
}

TEST_F(TempDir, FileErrorsAndDispatch) {
  RecordReadOptions opt;
  opt.units = AccelUnits::MetresPerSecond2;
  const fs::path missing = dir_ / "missing.AT2";
  EXPECT_HAS(read_error([&] { read_peer_at2(missing); }), missing.string() + ": file not found");
  EXPECT_HAS(read_error([&] { read_record(missing, opt); }), "file not found");
  EXPECT_HAS(read_error([&] { read_two_column(dir_, opt); }), dir_.string() + ": is a directory");
  const fs::path empty = write("empty.AT2", "");
  EXPECT_HAS(read_error([&] { read_record(empty, opt); }), empty.string() + ": empty file");
  const fs::path one = write("one.txt", "0 1\n");
  EXPECT_HAS(read_error([&] { read_record(one, opt); }), one.string() + ":1: only one sample");
  const fs::path lie = write("lie.AT2", kAt2Header + "NPTS= 5, DT= .01 SEC\n .1 .2\n");
  EXPECT_HAS(read_error([&] { read_record(lie, RecordReadOptions{}); }), lie.string() + ":5: line 4 says NPTS = 5");

  // Auto: the header sniffs AT2 whatever the extension; otherwise two-column.
  const std::string at2 = kAt2Header + "NPTS= 2, DT= .01 SEC\n .1 .2\n";
  const fs::path sniffed = write("record.dat", at2);
  RecordReadOptions autod;
  EXPECT_EQ(read_record(sniffed, autod).size(), 2u);
  const fs::path two = write("two.dat", "0 1\n0.5 2\n");
  EXPECT_EQ(read_record(two, opt).end_time(), 0.5);
  EXPECT_THROW(read_record(two, autod), MotionReadError);  // no units for two-column
  RecordReadOptions forced = opt;
  forced.format = RecordFormat::TwoColumn;
  EXPECT_THROW(read_record(sniffed, forced), MotionReadError);  // AT2 text read as columns
  forced.format = RecordFormat::PeerAt2;
  EXPECT_THROW(read_record(two, forced), MotionReadError);
}

// A cheap in-process fuzz: random bytes and mutations of valid inputs. The parsers must
// return a valid motion or throw MotionReadError, nothing else (sanitizer builds also catch
// out-of-bounds reads here).
TEST(ReaderFuzz, ArbitraryBytesNeverCrash) {
  std::mt19937_64 rng(42);
  const std::string seeds[] = {kAt2Header + "NPTS= 4, DT= .01 SEC\n .1 -.2 .3E-1\n 4\n", "t a\n0 1\n0.1, 2\n0.2;3 # c\n"};
  RecordReadOptions opt;
  opt.units = AccelUnits::G;
  const char alphabet[] = "0123456789.-+eEdD,; \t\r\n#NPTSDT=naifx\x00\xff";
  int accepted = 0;
  for (int iter = 0; iter < 4000; ++iter) {
    std::string text = seeds[iter % 2];
    if (iter % 4 == 3) text.clear();
    const int edits = 1 + static_cast<int>(rng() % 8);
    for (int e = 0; e < edits; ++e) {
      const std::size_t pos = text.empty() ? 0 : rng() % (text.size() + 1);
      const char c = alphabet[rng() % (sizeof(alphabet) - 1)];
      switch (rng() % 3) {
        case 0: text.insert(pos, 1, c); break;
        case 1: if (pos < text.size()) text[pos] = c; break;
        default: if (pos < text.size()) text.erase(pos, 1); break;
      }
    }
    for (int which = 0; which < 2; ++which) {
      try {
        const GroundMotion m = which == 0 ? parse_peer_at2(text, "fuzz", opt) : parse_two_column(text, "fuzz", opt);
        EXPECT_NO_THROW(validate(m));
        ++accepted;
      } catch (const MotionReadError&) {
      }
    }
  }
  EXPECT_GT(accepted, 0);
}

}  // namespace
}  // namespace plinth
