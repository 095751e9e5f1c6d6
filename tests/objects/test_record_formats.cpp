// The header-described record formats (CSMIP V2, GeoNet V2A, ITACA corrected ASCII) on the
// real files of the shared record set against MANIFEST.csv, their error paths on small
// synthetic files, and format recognition: every file of the set is recognised, and anything
// else is refused as "unrecognised record format" with the formats listed.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "plinth/objects/body.hpp"
#include "plinth/objects/motion_readers.hpp"
#include "test_support.hpp"

namespace plinth {
namespace {

namespace fs = std::filesystem;
using Row = std::map<std::string, std::string>;

// MANIFEST.csv rows by column name (RFC 4180: station names hold quoted commas).
std::vector<Row> manifest(const fs::path& dir) {
  std::ifstream in(dir / "MANIFEST.csv");
  std::vector<std::vector<std::string>> table;
  for (std::string line; std::getline(in, line);) {
    if (line.empty()) continue;
    std::vector<std::string> cells(1);
    bool q = false;
    for (std::size_t i = 0; i < line.size(); ++i) {
      const char c = line[i];
      if (c == '"' && q && i + 1 < line.size() && line[i + 1] == '"') cells.back() += line[++i];
      else if (c == '"') q = !q;
      else if (c == ',' && !q) cells.emplace_back();
      else if (c != '\r') cells.back() += c;
    }
    table.push_back(cells);
  }
  std::vector<Row> rows;
  for (std::size_t r = 1; r < table.size(); ++r) {
    Row row;
    for (std::size_t c = 0; c < table[0].size() && c < table[r].size(); ++c) row[table[0][c]] = table[r][c];
    rows.push_back(row);
  }
  return rows;
}

std::vector<std::string> bars(const std::string& s) {  // "3251|3250|3250"
  std::vector<std::string> out;
  std::stringstream ss(s);
  for (std::string part; std::getline(ss, part, '|');) out.push_back(part);
  return out;
}

double peak_g(const GroundMotion& m) {
  double p = 0.0;
  for (double a : m.accel_h_mps2) p = std::max(p, std::abs(a));
  return p / kStandardGravity;
}

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const MotionReadError& e) {
    return e.what();
  }
  return "<no exception>";
}

#define EXPECT_HAS(haystack, needle)                                    \
  do {                                                                  \
    const std::string h_ = (haystack);                                  \
    EXPECT_NE(h_.find(needle), std::string::npos) << "message: " << h_; \
  } while (0)

// Each component of a MANIFEST row against its npts, dt, duration and PGA. The manifest's PGA
// is rounded to 4 decimals (tools/validate_records.py, g = 9.80665): 1e-3 relative covers
// that rounding for every PGA here (>= 0.069 g); the duration is (npts - 1) dt, given to 0.01 s.
void expect_matches_manifest(const Row& row, const fs::path& dir,
                             const std::function<GroundMotion(const fs::path&, const RecordReadOptions&)>& read) {
  const fs::path path = dir / row.at("file");
  const std::vector<std::string> npts = bars(row.at("npts")), pga = bars(row.at("pga_g")),
                                 duration = bars(row.at("duration_s"));
  const double dt = std::stod(row.at("dt_s"));
  for (std::size_t c = 0; c < npts.size(); ++c) {
    RecordReadOptions opt;
    if (npts.size() > 1) opt.component = static_cast<int>(c + 1);
    const std::string what = row.at("file") + " component " + std::to_string(c + 1);
    const GroundMotion m = read(path, opt);
    validate(m);
    ASSERT_EQ(m.size(), std::stoul(npts[c])) << what;
    EXPECT_NEAR(m.time_s[1] - m.time_s[0], dt, 1e-12) << what;
    EXPECT_NEAR(m.end_time(), std::stod(duration[c]), 0.0051) << what;
    EXPECT_NEAR(peak_g(m), std::stod(pga[c]), 1e-3 * std::stod(pga[c])) << what;
    EXPECT_EQ(read_record(path, opt), m) << what << ": Auto must recognise the format";
  }
  if (npts.size() > 1) {  // never read silently as its first component
    EXPECT_HAS(error_of([&] { read(path, {}); }), "holds " + std::to_string(npts.size()) + " components");
    RecordReadOptions past;
    past.component = static_cast<int>(npts.size() + 1);
    EXPECT_HAS(error_of([&] { read(path, past); }), "does not exist");
  }
}

int check_rows(const std::string& format_prefix,
               const std::function<GroundMotion(const fs::path&, const RecordReadOptions&)>& read) {
  const auto dir = plinth::testing::records_dir();
  int n = 0;
  for (const Row& row : manifest(*dir)) {
    if (row.at("format").rfind(format_prefix, 0) != 0) continue;
    expect_matches_manifest(row, *dir, read);
    ++n;
  }
  return n;
}

TEST(RealRecords, CsmipV2ChannelsMatchManifest) {
  if (!plinth::testing::records_dir()) GTEST_SKIP() << "no records folder";
  EXPECT_EQ(check_rows("CSMIP/CDMG V2", [](const fs::path& p, const RecordReadOptions& o) { return read_csmip_v2(p, o); }), 1);
  // Channel 2 of the Coalinga file is the vertical one ("UP"); its name says so.
  RecordReadOptions up;
  up.component = 2;
  EXPECT_EQ(read_csmip_v2(*plinth::testing::records_dir() / "csmip_v2/ce36456p_CE36456.V2", up).name, "ce36456p_CE36456_UP");
}

TEST(RealRecords, GeonetV2aComponentsMatchManifest) {
  if (!plinth::testing::records_dir()) GTEST_SKIP() << "no records folder";
  EXPECT_EQ(check_rows("GeoNet V2A", [](const fs::path& p, const RecordReadOptions& o) { return read_geonet_v2a(p, o); }), 1);
}

TEST(RealRecords, ItacaFilesMatchManifest) {
  if (!plinth::testing::records_dir()) GTEST_SKIP() << "no records folder";
  EXPECT_EQ(check_rows("SMTK/ITACA", [](const fs::path& p, const RecordReadOptions& o) { return read_itaca(p, o); }), 6);
}

// Every record file of the set is recognised as the format its folder holds; the folder's
// other files (metadata CSV, notes) are refused as unrecognised, naming the formats read.
TEST(RealRecords, EveryFileIsRecognisedOrRefusedAsUnrecognised) {
  const auto dir = plinth::testing::records_dir();
  if (!dir) GTEST_SKIP() << "no records folder";
  const std::map<std::string, RecordFormat> by_folder = {{"at2", RecordFormat::PeerAt2},
                                                         {"csmip_v2", RecordFormat::CsmipV2},
                                                         {"geonet_v2a", RecordFormat::GeonetV2a},
                                                         {"itaca_smtk", RecordFormat::Itaca},
                                                         {"two_column", RecordFormat::TwoColumn}};
  int recognised = 0, refused = 0;
  for (const auto& [folder, format] : by_folder) {
    for (const auto& e : fs::directory_iterator(*dir / folder)) {
      std::ifstream in(e.path(), std::ios::binary);
      const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
      if (e.path().extension() == ".metadata") {
        EXPECT_HAS(error_of([&] { record_format_of(text, e.path().string()); }), "unrecognised record format");
        ++refused;
        continue;
      }
      EXPECT_EQ(to_string(record_format_of(text, e.path().string())), std::string(to_string(format))) << e.path();
      // Recognised without the extension's help, too.
      EXPECT_EQ(to_string(record_format_of(text, "renamed")), std::string(to_string(format))) << e.path();
      ++recognised;
    }
  }
  EXPECT_GE(recognised, 23 + 1 + 1 + 6 + 20);
  EXPECT_EQ(refused, 4);  // itaca_smtk/<id>.metadata
}

// ---- synthetic files: layouts and error paths ----

// A CSMIP V2 channel: the data header line, values 8 to a line in 10-character fields.
std::string v2_channel(int chan, const std::string& orientation, const std::vector<std::string>& fields,
                       const std::string& units = "CM/SEC/SEC") {
  std::string s = "CORRECTED ACCELEROGRAM   00000-S0000-00000.00       CHAN  " + std::to_string(chan) + ": " +
                  orientation + "     FROM\nUNCORRECTED ACCELEROGRAM DATA\nCHAN  " + std::to_string(chan) + ": " +
                  orientation + "\n" + std::to_string(fields.size()) +
                  " POINTS OF ACCEL DATA EQUALLY SPACED AT  .010 SEC.  (UNITS: " + units + ")\n";
  for (std::size_t i = 0; i < fields.size(); ++i) s += fields[i] + ((i % 8 == 7 || i + 1 == fields.size()) ? "\n" : "");
  return s + std::to_string(fields.size()) + " POINTS OF VELOC DATA EQUALLY SPACED AT  .010 SEC.  (UNITS: CM/SEC)\n" +
         "/&  ----------  END OF DATA FOR CHANNEL  " + std::to_string(chan) + "  ----------\n";
}

TEST(CsmipV2, FixedWidthFieldsUnitsAndComponents) {
  // Ten values: a full line of 8 and a short one; two wide values touch ("-12345.678-1000.000").
  const std::vector<std::string> f = {"   100.000", "   -50.000", "     -.500", "     1.000", "     2.000",
                                      "     3.000", "     4.000", "     5.000", "-12345.678", "-1000.000 "};
  RecordReadOptions one;
  one.component = 1;
  const GroundMotion m = parse_csmip_v2(v2_channel(1, "90 DEG", f), "c.V2", {});
  ASSERT_EQ(m.size(), 10u);
  EXPECT_DOUBLE_EQ(m.accel_h_mps2[0], 1.0);  // 100 cm/s2
  EXPECT_DOUBLE_EQ(m.accel_h_mps2[2], -0.005);
  EXPECT_DOUBLE_EQ(m.accel_h_mps2[8], -123.45678);
  EXPECT_DOUBLE_EQ(m.time_s[9], 0.09);
  EXPECT_EQ(m.name, "c");
  // Two channels: a component is required, and each is its own motion.
  const std::string two = v2_channel(1, "90 DEG", f) + v2_channel(2, "UP", {"     1.000", "     2.000"});
  EXPECT_HAS(error_of([&] { parse_csmip_v2(two, "c.V2", {}); }), "c.V2: the file holds 2 components (1: 90 DEG, 2: UP)");
  RecordReadOptions second;
  second.component = 2;
  EXPECT_EQ(parse_csmip_v2(two, "c.V2", second).size(), 2u);
  EXPECT_EQ(parse_csmip_v2(two, "c.V2", second).name, "c_UP");
  // Units stated in the header win, and contradicting them is an error.
  RecordReadOptions g;
  g.units = AccelUnits::G;
  EXPECT_HAS(error_of([&] { parse_csmip_v2(v2_channel(1, "0 DEG", f), "c.V2", g); }),
             "the header says units of cm/s2 but units g were requested");
  EXPECT_DOUBLE_EQ(parse_csmip_v2(v2_channel(1, "0 DEG", {"     1.000", "     2.000"}, "G"), "c.V2", g).accel_h_mps2[1],
                   2.0 * kStandardGravity);
}

TEST(CsmipV2, ErrorsNameFileLineAndCause) {
  const std::vector<std::string> f = {"     1.000", "     2.000", "     3.000"};
  // Fixed-width lines must be full: a line of 2 values where 3 are due, and a file that ends
  // after the first line of 8 values of 10.
  std::string short_line = v2_channel(1, "90 DEG", f);
  short_line.replace(short_line.find("     3.000"), 10, "");
  EXPECT_HAS(error_of([&] { parse_csmip_v2(short_line, "c.V2", {}); }),
             "c.V2:5: field 3 ('') is not a number; expected 3 values of 10 characters");
  std::string cut = v2_channel(1, "90 DEG", std::vector<std::string>(10, "     1.000"));
  cut = cut.substr(0, cut.find("\n", cut.find("     1.000")) + 1);
  EXPECT_HAS(error_of([&] { parse_csmip_v2(cut, "c.V2", {}); }), "file ends after 8 of the 10 values");
  std::string bad = v2_channel(1, "90 DEG", f);
  bad.replace(bad.find("     2.000"), 10, "     2.0x0");
  EXPECT_HAS(error_of([&] { parse_csmip_v2(bad, "c.V2", {}); }), "c.V2:5: field 2 ('2.0x0') is not a number");
  std::string nan = v2_channel(1, "90 DEG", f);
  nan.replace(nan.find("     2.000"), 10, "       NaN");
  EXPECT_HAS(error_of([&] { parse_csmip_v2(nan, "c.V2", {}); }), "c.V2:5: value 'NaN' is not finite");
  EXPECT_HAS(error_of([&] { parse_csmip_v2(v2_channel(1, "90 DEG", {"     1.000"}), "c.V2", {}); }),
             "c.V2:4: number of points 1: a record needs at least 2");
  EXPECT_HAS(error_of([&] { parse_csmip_v2(v2_channel(1, "90 DEG", f, "FURLONGS"), "c.V2", {}); }),
             "unknown acceleration units 'FURLONGS'");
  EXPECT_HAS(error_of([&] { parse_csmip_v2("UNCORRECTED ACCELEROGRAM DATA\n", "c.V1", {}); }),
             "uncorrected (Volume 1)");
  EXPECT_HAS(error_of([&] { parse_csmip_v2("CORRECTED ACCELEROGRAM\nno data here\n", "c.V2", {}); }),
             "no line 'n POINTS OF ACCEL DATA");
  RecordReadOptions col;
  col.column = 2;
  EXPECT_HAS(error_of([&] { parse_csmip_v2(v2_channel(1, "90 DEG", f), "c.V2", col); }),
             "column applies to two-column text files only; choose a component");
  RecordReadOptions zero;
  zero.component = 0;
  EXPECT_HAS(error_of([&] { parse_csmip_v2(v2_channel(1, "90 DEG", f), "c.V2", zero); }),
             "component 0 does not exist; the file holds 1 (1: 90 DEG)");
}

// A GeoNet V2A component block: 16 text lines, 10 numeric header lines, then acceleration,
// velocity and displacement, 10 values to a line in 8-character fields.
std::string v2a_block(const std::string& component, const std::vector<std::string>& accel, int npts_stated = -1) {
  const int npts = npts_stated < 0 ? static_cast<int>(accel.size()) : npts_stated;
  std::string s = "Corrected accelerogram 20161113_110256_TEST_20 GNS Science\nSite TEST\nPlace\nInstrument\n"
                  "Resolution\nAccelerogram\nWhere\nWhen\nEpicentre\nNumber of points  " +
                  std::to_string(npts) + "    Duration 1.00 sec\nInstrument corrected data at 0.010 sec intervals\n"
                  "Band-pass filter\nComponent " + component + "  Longitudinal Accelerometer Axis\n"
                  "Acceleration:  peak  -9733.1 mm/s/s at  44.88 sec     rms    719.0 mm/s/s\nVelocity:\nDisplacement:\n";
  for (int i = 0; i < 10; ++i) s += "       0       0\n";
  for (int block = 0; block < 3; ++block)
    for (std::size_t i = 0; i < accel.size(); ++i) s += accel[i] + ((i % 10 == 9 || i + 1 == accel.size()) ? "\n" : "");
  return s;
}

TEST(GeonetV2a, BlocksFixedWidthAndUnits) {
  // 12 values: one line of 10, one of 2; two touching wide values ("-10000.0-20000.0").
  const std::vector<std::string> a = {"  1000.0", "    -0.5", "     2.0", "     3.0", "     4.0", "     5.0",
                                      "     6.0", "     7.0", "-10000.0", "-20000.0", "     1.0", "     2.0"};
  const std::string text = v2a_block("N28W", a) + v2a_block("S62W", {"     1.0", "     2.0"}) + v2a_block("UP", a);
  RecordReadOptions first;
  first.component = 1;
  const GroundMotion m = parse_geonet_v2a(text, "w.V2A", first);
  ASSERT_EQ(m.size(), 12u);
  EXPECT_DOUBLE_EQ(m.accel_h_mps2[0], 1.0);  // 1000 mm/s/s
  EXPECT_DOUBLE_EQ(m.accel_h_mps2[9], -20.0);
  EXPECT_DOUBLE_EQ(m.time_s[11], 0.11);
  EXPECT_EQ(m.name, "w_N28W");
  RecordReadOptions second;
  second.component = 2;
  EXPECT_EQ(parse_geonet_v2a(text, "w.V2A", second).size(), 2u);
  EXPECT_HAS(error_of([&] { parse_geonet_v2a(text, "w.V2A", {}); }), "holds 3 components (1: N28W, 2: S62W, 3: UP)");
  // mm/s/s has no spec name: any explicit units contradict the header.
  RecordReadOptions m2;
  m2.units = AccelUnits::MetresPerSecond2;
  m2.component = 1;
  EXPECT_HAS(error_of([&] { parse_geonet_v2a(text, "w.V2A", m2); }), "the header says units of mm/s2");
}

TEST(GeonetV2a, ErrorsNameFileLineAndCause) {
  const std::vector<std::string> a = {"     1.0", "     2.0", "     3.0"};
  // The header claims 4 points: the 4th acceleration value is read from the velocity block's
  // line... which holds 3 fields, so the 4th field is blank.
  EXPECT_HAS(error_of([&] { parse_geonet_v2a(v2a_block("N", a, 4), "w.V2A", {}); }),
             "w.V2A:27: field 4 ('') is not a number");
  std::string cut = v2a_block("N", a);
  cut = cut.substr(0, cut.find("Component"));
  EXPECT_HAS(error_of([&] { parse_geonet_v2a(cut, "w.V2A", {}); }), "file ends inside the 26 header lines of component 1");
  std::string no_dt = v2a_block("N", a);
  no_dt.replace(no_dt.find("data at"), 7, "data on");
  EXPECT_HAS(error_of([&] { parse_geonet_v2a(no_dt, "w.V2A", {}); }), "no 'data at dt sec intervals' in the text header");
  std::string short_tail = v2a_block("N", a);
  short_tail = short_tail.substr(0, short_tail.rfind("     1.0"));
  EXPECT_HAS(error_of([&] { parse_geonet_v2a(short_tail, "w.V2A", {}); }),
             "file ends inside the velocity and displacement data of component N");
  EXPECT_HAS(error_of([&] { parse_geonet_v2a(v2a_block("N", a) + "garbage\n", "w.V2A", {}); }),
             "w.V2A:30: expected a component block starting 'Corrected accelerogram'");
  EXPECT_HAS(error_of([&] { parse_geonet_v2a("Uncorrected accelerogram\n", "w.V1A", {}); }), "uncorrected (V1A)");
}

const std::string kItacaHeader =
    "Event Date & Time             : 2009-04-06 01:32:39\n"
    "Orientation                   : NS\n"
    "Time Increment (s)            : 0.005\n"
    "Number of Data                : 4\n"
    "Accelaration time series in m/s/s\n";

TEST(Itaca, TouchingValuesAndHeader) {
  const GroundMotion m = parse_itaca(kItacaHeader + "-1.5000000E-01 2.5000000E+00-3.0000000E-07\n+4.0E0\n", "x.cor.acc");
  ASSERT_EQ(m.size(), 4u);
  EXPECT_DOUBLE_EQ(m.accel_h_mps2[0], -0.15);
  EXPECT_DOUBLE_EQ(m.accel_h_mps2[1], 2.5);
  EXPECT_DOUBLE_EQ(m.accel_h_mps2[2], -3.0e-7);
  EXPECT_DOUBLE_EQ(m.accel_h_mps2[3], 4.0);
  EXPECT_DOUBLE_EQ(m.time_s[3], 0.015);
  EXPECT_EQ(m.name, "x.cor");
  RecordReadOptions scaled;
  scaled.scale = 2.0;
  scaled.units = AccelUnits::MetresPerSecond2;  // agrees with the header
  EXPECT_DOUBLE_EQ(parse_itaca(kItacaHeader + "1E0 2E0 3E0 4E0\n", "x", scaled).accel_h_mps2[3], 8.0);
}

TEST(Itaca, ErrorsNameFileLineAndCause) {
  EXPECT_HAS(error_of([&] { parse_itaca(kItacaHeader + "1E0 2E0 3E0\n", "x", {}); }),
             "x:6: 'Number of Data' (line 4) says 4 but the file holds 3 values");
  EXPECT_HAS(error_of([&] { parse_itaca(kItacaHeader + "1E0 2E0 3E0 4E0 5E0\n", "x", {}); }), "x:6: more values than the 4");
  EXPECT_HAS(error_of([&] { parse_itaca(kItacaHeader + "1E0 2E0 NaN 4E0\n", "x", {}); }), "x:6: value 'NaN' is not finite");
  EXPECT_HAS(error_of([&] { parse_itaca(kItacaHeader + "1E0 2E0 abc 4E0\n", "x", {}); }), "x:6: 'abc' is not a number");
  std::string no_n = kItacaHeader;
  no_n.replace(no_n.find("Number of Data"), 14, "Count");
  EXPECT_HAS(error_of([&] { parse_itaca(no_n + "1 2\n", "x", {}); }), "no 'Number of Data : n' line");
  std::string zero_dt = kItacaHeader;
  zero_dt.replace(zero_dt.find("0.005"), 5, "0.000");
  EXPECT_HAS(error_of([&] { parse_itaca(zero_dt + "1 2 3 4\n", "x", {}); }), "x:3: time step 0 s: must be > 0");
  std::string gal = kItacaHeader;
  gal.replace(gal.find("in m/s/s"), 8, "in furlongs");
  EXPECT_HAS(error_of([&] { parse_itaca(gal + "1 2 3 4\n", "x", {}); }), "x:5: no known units");
  RecordReadOptions g;
  g.units = AccelUnits::G;
  EXPECT_HAS(error_of([&] { parse_itaca(kItacaHeader + "1 2 3 4\n", "x", g); }), "the header says units of m/s2");
  RecordReadOptions comp;
  comp.component = 1;
  EXPECT_HAS(error_of([&] { parse_itaca(kItacaHeader + "1 2 3 4\n", "x", comp); }), "component applies to files with several");
}

TEST(RecordFormat, RecognitionAndUnrecognisedFiles) {
  EXPECT_EQ(record_format_of("0 1\n0.1 2\n", "a.txt"), RecordFormat::TwoColumn);
  EXPECT_EQ(record_format_of("# comment\n\ntime acc\n0 1\n", "a.txt"), RecordFormat::TwoColumn);
  EXPECT_EQ(record_format_of(kItacaHeader, "a"), RecordFormat::Itaca);
  EXPECT_EQ(record_format_of("anything", "a.v2"), RecordFormat::CsmipV2);
  EXPECT_EQ(record_format_of("anything", "a.V2A"), RecordFormat::GeonetV2a);
  for (const std::string& text : {std::string("<html><body>not a record</body></html>\n"),
                                  std::string("station,pga\nAQG,0.5\n"), std::string("MZ\x90\x00\x03", 5)}) {
    const std::string e = error_of([&] { record_format_of(text, "f.bin"); });
    EXPECT_HAS(e, "f.bin:1: unrecognised record format");
    for (const char* format : {"PEER NGA AT2", "CSMIP/CDMG V2", "GeoNet V2A", "ITACA", "two-column"}) EXPECT_HAS(e, format);
  }
  EXPECT_HAS(error_of([&] { record_format_of("UNCORRECTED ACCELEROGRAM DATA\n", "f"); }), "uncorrected");
  EXPECT_HAS(error_of([&] { record_format_of(" \n", "f"); }), "f: empty file");
  // parse_record dispatches on the recognised format; an explicit format is not second-guessed.
  RecordReadOptions units;
  units.units = AccelUnits::G;
  EXPECT_EQ(parse_record("0 1\n0.1 2\n", "a.txt", units).size(), 2u);
  RecordReadOptions forced;
  forced.format = RecordFormat::Itaca;
  EXPECT_HAS(error_of([&] { parse_record("0 1\n0.1 2\n", "a.txt", forced); }), "not an ITACA corrected ASCII file");
}

}  // namespace
}  // namespace plinth
