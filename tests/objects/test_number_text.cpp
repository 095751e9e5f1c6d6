// The one number formatter (number_text.hpp) and the enum name tables (enum_names.hpp).
#include <gtest/gtest.h>

#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "plinth/objects/body.hpp"
#include "plinth/objects/design_spectrum.hpp"
#include "plinth/objects/generators.hpp"
#include "plinth/objects/motion_readers.hpp"
#include "plinth/objects/number_text.hpp"
#include "plinth/objects/site.hpp"

namespace plinth {
namespace {

std::string printf_text(const char* format, int precision, double x) {
  std::vector<char> buf(512);
  std::snprintf(buf.data(), buf.size(), format, precision, x);
  return buf.data();
}

// Doubles of every magnitude and sign, both NaN signs, zeros, subnormals and the extremes:
// the inputs on which the forms must equal the printf / ostream text they replace.
std::vector<double> sample_doubles() {
  std::vector<double> xs{0.0, -0.0, 0.1, 0.1 + 0.2, 1.0 / 3.0, 2.5, 0.5, 1e-5, 9.9999e-5, 1e-4, 123456.5,
                         1234567.0, 1e15, 1e16, 1e17, 1e21, 1e22, 1e300, -1e300,
                         std::numeric_limits<double>::max(), std::numeric_limits<double>::min(),
                         std::numeric_limits<double>::denorm_min(), std::numeric_limits<double>::infinity(),
                         -std::numeric_limits<double>::infinity(), std::numeric_limits<double>::quiet_NaN(),
                         -std::numeric_limits<double>::quiet_NaN()};
  std::mt19937_64 rng(20261218);
  std::uniform_real_distribution<double> mantissa(-10.0, 10.0);
  std::uniform_int_distribution<int> exponent(-30, 30);
  for (int i = 0; i < 4000; ++i) xs.push_back(mantissa(rng) * std::pow(10.0, exponent(rng)));
  // Random bit patterns cover the whole range, subnormals included (NaNs and infinities skipped).
  for (int i = 0; i < 4000; ++i) {
    const double x = std::bit_cast<double>(rng());
    if (std::isfinite(x)) xs.push_back(x);
  }
  return xs;
}

TEST(NumberText, ShortestReadsBackToTheSameDouble) {
  for (const double x : sample_doubles()) {
    if (!std::isfinite(x)) continue;
    const std::string s = number_text(x);
    double back = 0.0;
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), back);
    ASSERT_TRUE(ec == std::errc() && end == s.data() + s.size()) << s;
    // Bit-exact, so -0 stays -0.
    EXPECT_EQ(std::bit_cast<std::uint64_t>(back), std::bit_cast<std::uint64_t>(x)) << s;
    // Never longer than "%.17g", which always round-trips.
    EXPECT_LE(s.size(), printf_text("%.*g", 17, x).size()) << s;
  }
}

TEST(NumberText, ShortestSpellsKnownValuesAndNonFinite) {
  EXPECT_EQ(number_text(0.1), "0.1");
  EXPECT_EQ(number_text(0.1 + 0.2), "0.30000000000000004");
  EXPECT_EQ(number_text(1e300), "1e+300");
  EXPECT_EQ(number_text(1.7e9), "1.7e+09");  // the shorter of fixed and scientific
  EXPECT_EQ(number_text(-0.0), "-0");
  EXPECT_EQ(number_text(std::numeric_limits<double>::infinity()), "inf");
  EXPECT_EQ(number_text(-std::numeric_limits<double>::infinity()), "-inf");
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(number_text(nan), "nan");
  EXPECT_EQ(number_text(-nan), "-nan");  // to_chars shows the sign bit
  EXPECT_EQ(number_text(-nan, NanSign::Hidden), "nan");
  EXPECT_EQ(number_text(-std::numeric_limits<double>::infinity(), NanSign::Hidden), "-inf");
  std::string cell = "x=";
  append_number_text(cell, 2.5);
  EXPECT_EQ(cell, "x=2.5");
}

// Significant{n} replaced printf("%.{n}g") and ostreams at precision(n): the same bytes, for
// every sample and every precision the callers use (and the rest up to 17).
TEST(NumberText, SignificantIsPrintfGAndOstreamPrecision) {
  const auto xs = sample_doubles();
  for (int digits = 0; digits <= 17; ++digits) {
    for (const double x : xs) {
      const std::string s = number_text(x, Significant{digits});
      ASSERT_EQ(s, printf_text("%.*g", digits, x)) << digits;
      std::ostringstream os;
      os.precision(digits);
      os << x;
      ASSERT_EQ(s, os.str()) << digits;
    }
  }
  EXPECT_EQ(number_text(1234.5678, Significant{3}), "1.23e+03");
  EXPECT_EQ(number_text(0.000123456, Significant{3}), "0.000123");
  EXPECT_EQ(number_text(2.0, Significant{10}), "2");
  // Beyond 64 characters the printf fallback writes it.
  EXPECT_EQ(number_text(0.1, Significant{60}), printf_text("%.*g", 60, 0.1));
}

TEST(NumberText, DecimalsIsPrintfF) {
  for (int places = 0; places <= 4; ++places) {
    for (const double x : sample_doubles()) ASSERT_EQ(number_text(x, Decimals{places}), printf_text("%.*f", places, x));
  }
  EXPECT_EQ(number_text(1.25e9 / 1e9, Decimals{1}), "1.2");  // round half to even of the binary value
  EXPECT_EQ(number_text(3.0, Decimals{0}), "3");
  // 1e300 has 301 digits before the point: the printf fallback.
  EXPECT_EQ(number_text(1e300, Decimals{2}), printf_text("%.*f", 2, 1e300));
  EXPECT_EQ(number_text(1e300, Decimals{2}).size(), 304u);
}

// One table drives both directions: every value's name reads back to it, and names are unique.
template <class E>
void expect_round_trip() {
  std::set<std::string> names;
  for (const auto& row : enum_names(E{})) {
    EXPECT_STREQ(to_string(row.value), row.name);
    EXPECT_EQ(from_string<E>(row.name), row.value) << row.name;
    EXPECT_TRUE(names.insert(row.name).second) << "duplicate name " << row.name;
  }
  EXPECT_EQ(from_string<E>("no such name"), std::nullopt);
  EXPECT_EQ(from_string<E>(""), std::nullopt);
}

TEST(EnumNames, ObjectsTablesRoundTrip) {
  expect_round_trip<Corner>();
  expect_round_trip<RecordFormat>();
  expect_round_trip<AccelUnits>();
  expect_round_trip<PulseShape>();
  expect_round_trip<DesignCode>();
  expect_round_trip<EnvelopeShape>();
}

TEST(EnumNames, NamesAreTheSpecVocabularyInTableOrder) {
  EXPECT_EQ(quoted_names<AccelUnits>(), "\"g\", \"m/s2\", \"cm/s2\"");
  EXPECT_EQ(quoted_names<RecordFormat>(), "\"auto\", \"at2\", \"two_column\", \"csmip_v2\", \"geonet_v2a\", \"itaca\"");
  EXPECT_EQ(quoted_names<Corner>(" | "), "\"left\" | \"right\"");
  EXPECT_STREQ(to_string(PulseShape::Ricker), "ricker");
  EXPECT_STREQ(to_string(DesignCode::EC8), "EC8");
  EXPECT_EQ(from_string<DesignCode>("ec8"), std::nullopt);  // case-sensitive, as the spec is
  EXPECT_STREQ(to_string(static_cast<Corner>(7)), "?");
}

}  // namespace
}  // namespace plinth
