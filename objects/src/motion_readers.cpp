#include "plinth/objects/motion_readers.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string_view>
#include <system_error>
#include <vector>

#include "plinth/objects/body.hpp"  // kStandardGravity

namespace plinth {
namespace {

namespace fs = std::filesystem;

// Larger files are not ground-motion records; refusing them keeps a mistaken path (a disk
// image, a log) from exhausting memory.
constexpr std::uintmax_t kMaxFileBytes = std::uintmax_t{1} << 30;

[[noreturn]] void fail(const std::string& origin, std::size_t line, const std::string& what) {
  throw MotionReadError(line == 0 ? origin + ": " + what : origin + ":" + std::to_string(line) + ": " + what);
}

// Shortest round-trip text, as everywhere in plinth's messages.
std::string num(double v) {
  if (!std::isfinite(v)) return std::isnan(v) ? "nan" : (v > 0 ? "inf" : "-inf");
  char buf[32];
  const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v);
  return ec == std::errc() ? std::string(buf, end) : std::string("?");
}


// Shown in messages: bounded, and with control bytes replaced, whatever the input holds.
std::string quoted(std::string_view s) {
  constexpr std::size_t kMax = 60;
  std::string out = "'";
  for (std::size_t i = 0; i < s.size() && i < kMax; ++i) {
    const auto c = static_cast<unsigned char>(s[i]);
    out += (c < 0x20 || c >= 0x7f) ? '?' : static_cast<char>(c);
  }
  if (s.size() > kMax) out += "...";
  return out + "'";
}

std::string upper(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return out;
}

std::string_view trim(std::string_view s) {
  const auto is_space = [](char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f' || c == '\v'; };
  while (!s.empty() && is_space(s.front())) s.remove_prefix(1);
  while (!s.empty() && is_space(s.back())) s.remove_suffix(1);
  return s;
}

// A hint when a line looks written with decimal commas ("0,0123" with no space after the
// comma), which plinth reads as two fields: the count errors that follow would mislead.
std::string decimal_comma_hint(std::string_view line) {
  for (std::size_t i = 1; i + 1 < line.size(); ++i) {
    const auto digit = [](char c) { return c >= '0' && c <= '9'; };
    if (line[i] == ',' && digit(line[i - 1]) && digit(line[i + 1]) && line.find('.') == std::string_view::npos) {
      return " (the line " + quoted(trim(line)) + " looks written with decimal commas; plinth reads ',' as a "
             "separator and '.' as the decimal point: convert the file)";
    }
  }
  return "";
}

// Splits text into lines for "\n", "\r\n" and lone "\r" endings (several AT2 files are CRLF).
class LineReader {
 public:
  explicit LineReader(std::string_view text) : text_(text) {}
  bool next(std::string_view& line) {
    if (pos_ >= text_.size()) return false;
    std::size_t end = pos_;
    while (end < text_.size() && text_[end] != '\n' && text_[end] != '\r') ++end;
    line = text_.substr(pos_, end - pos_);
    if (end < text_.size() && text_[end] == '\r' && end + 1 < text_.size() && text_[end + 1] == '\n') ++end;
    pos_ = end + 1;
    ++number_;
    return true;
  }
  std::size_t number() const { return number_; }

 private:
  std::string_view text_;
  std::size_t pos_ = 0;
  std::size_t number_ = 0;
};

bool is_separator(char c) { return c == ' ' || c == '\t' || c == ',' || c == ';' || c == '\f' || c == '\v'; }

// Fields separated by runs of whitespace, commas or semicolons.
void split_fields(std::string_view line, std::vector<std::string_view>& out) {
  out.clear();
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && is_separator(line[i])) ++i;
    const std::size_t start = i;
    while (i < line.size() && !is_separator(line[i])) ++i;
    if (i > start) out.push_back(line.substr(start, i - start));
  }
}

enum class NumberParse { Ok, NotANumber, NonFinite };

// One whole field as a double: strtod syntax without locale ("-.8075668E-03" is fine), an
// optional '+', and Fortran 'D' exponents. NaN and infinities are recognised so that the
// caller can reject them with their own message.
NumberParse parse_number(std::string_view field, double& out) {
  if (!field.empty() && field.front() == '+') field.remove_prefix(1);
  if (field.empty() || field.size() > 64) return NumberParse::NotANumber;
  char buf[65];
  std::size_t n = 0;
  for (char c : field) buf[n++] = (c == 'D' || c == 'd') ? 'E' : c;
  const auto [ptr, ec] = std::from_chars(buf, buf + n, out, std::chars_format::general);
  if (ptr != buf + n) return NumberParse::NotANumber;
  if (ec == std::errc::result_out_of_range) return NumberParse::NonFinite;
  if (ec != std::errc{}) return NumberParse::NotANumber;
  return std::isfinite(out) ? NumberParse::Ok : NumberParse::NonFinite;
}

std::string record_name(const std::string& origin, const char* fallback) {
  std::string stem = fs::path(origin).stem().string();
  return stem.empty() ? fallback : stem;
}

std::string read_text_file(const fs::path& path) {
  const std::string origin = path.string();
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (ec || !fs::exists(st)) fail(origin, 0, "file not found");
  if (fs::is_directory(st)) fail(origin, 0, "is a directory, not a record file");
  if (!fs::is_regular_file(st)) fail(origin, 0, "is not a regular file");
  const std::uintmax_t size = fs::file_size(path, ec);
  if (ec) fail(origin, 0, "cannot read its size: " + ec.message());
  if (size > kMaxFileBytes) fail(origin, 0, "is " + std::to_string(size) + " bytes; records larger than 1 GiB are refused");
  std::ifstream in(path, std::ios::binary);
  if (!in) fail(origin, 0, "cannot be opened for reading (permissions?)");
  std::string text(static_cast<std::size_t>(size), '\0');
  in.read(text.data(), static_cast<std::streamsize>(size));
  text.resize(static_cast<std::size_t>(in.gcount()));
  if (in.bad()) fail(origin, 0, "read error");
  return text;
}

std::string units_name(AccelUnits u) {
  switch (u) {
    case AccelUnits::G: return "g";
    case AccelUnits::MetresPerSecond2: return "m/s2";
    case AccelUnits::CentimetresPerSecond2: return "cm/s2";
  }
  return "?";
}

// Units named after "UNITS OF" on AT2 line 3; nullopt when the line names none we know.
std::optional<AccelUnits> at2_header_units(const std::string& up) {
  const std::size_t pos = up.find("UNITS OF");
  if (pos == std::string::npos) return std::nullopt;
  std::string_view rest = trim(std::string_view(up).substr(pos + 8));
  const std::size_t end = rest.find_first_of(" ,\t");
  const std::string_view word = rest.substr(0, end);
  if (word == "G") return AccelUnits::G;
  if (word == "CM/S/S" || word == "CM/SEC/SEC" || word == "CM/S2" || word == "CM/SEC2" || word == "CM/S^2" ||
      word == "GAL")
    return AccelUnits::CentimetresPerSecond2;
  if (word == "M/S/S" || word == "M/SEC/SEC" || word == "M/S2" || word == "M/SEC2" || word == "M/S^2")
    return AccelUnits::MetresPerSecond2;
  return std::nullopt;
}

// The number right after "<key>" and an '=' (spaces allowed around it), as in "NPTS=  7999,".
bool number_after_equals(const std::string& up, std::size_t key_end, double& out) {
  std::size_t i = key_end;
  while (i < up.size() && up[i] == ' ') ++i;
  if (i >= up.size() || up[i] != '=') return false;
  ++i;
  while (i < up.size() && up[i] == ' ') ++i;
  std::size_t j = i;
  while (j < up.size() && !is_separator(up[j])) ++j;
  return parse_number(std::string_view(up).substr(i, j - i), out) == NumberParse::Ok;
}

// AT2 line 4: "NPTS=  7999, DT=   .0050 SEC, ..." or the NGA-West2 "7999   .0050   NPTS, DT".
void parse_at2_counts(const std::string& origin, std::string_view line, double& npts, double& dt) {
  const std::string up = upper(line);
  const std::string expected = "expected 'NPTS=  n, DT=  d SEC' or 'n  d  NPTS, DT' on line 4, found " + quoted(trim(line));
  const std::size_t pos_n = up.find("NPTS");
  if (pos_n == std::string::npos) fail(origin, 4, expected);
  if (number_after_equals(up, pos_n + 4, npts)) {
    const std::size_t pos_dt = up.find("DT", pos_n + 4);
    if (pos_dt == std::string::npos || !number_after_equals(up, pos_dt + 2, dt)) fail(origin, 4, expected);
    return;
  }
  std::vector<std::string_view> fields;
  split_fields(std::string_view(up).substr(0, pos_n), fields);
  if (fields.size() != 2 || up.find("DT", pos_n) == std::string::npos ||
      parse_number(fields[0], npts) != NumberParse::Ok || parse_number(fields[1], dt) != NumberParse::Ok)
    fail(origin, 4, expected);
}

}  // namespace

double to_mps2(AccelUnits units) {
  switch (units) {
    case AccelUnits::G: return kStandardGravity;
    case AccelUnits::MetresPerSecond2: return 1.0;
    case AccelUnits::CentimetresPerSecond2: return 0.01;
  }
  throw std::invalid_argument("to_mps2: unknown AccelUnits value");
}

GroundMotion parse_peer_at2(const std::string& text, const std::string& origin, const RecordReadOptions& options) {
  if (!std::isfinite(options.scale)) fail(origin, 0, "scale " + num(options.scale) + " must be a finite number");
  if (trim(text).empty()) fail(origin, 0, "empty file: expected a PEER AT2 record (4 header lines, then values)");
  LineReader lines(text);
  std::string_view header[4];
  for (int i = 0; i < 4; ++i) {
    if (!lines.next(header[i]))
      fail(origin, lines.number(),
           "file ends inside the 4-line PEER AT2 header (line " + std::to_string(i + 1) + " is missing)");
  }

  const std::string line3 = upper(header[2]);
  if (trim(line3).rfind("VELOCITY", 0) == 0 || trim(line3).rfind("DISPLACEMENT", 0) == 0)
    fail(origin, 3, "this is a velocity or displacement record (" + quoted(trim(header[2])) +
                        "); plinth needs the acceleration file (.AT2)");
  const std::optional<AccelUnits> header_units = at2_header_units(line3);
  if (header_units && options.units && *header_units != *options.units)
    fail(origin, 3, "the header says units of " + units_name(*header_units) + " but units " +
                        units_name(*options.units) + " were requested; leave units unset for AT2 files");
  if (!header_units && !options.units)
    fail(origin, 3, "no known units after 'UNITS OF' in " + quoted(trim(header[2])) + "; give the units explicitly");
  const AccelUnits units = header_units ? *header_units : *options.units;

  double npts_d = 0.0, dt = 0.0;
  parse_at2_counts(origin, header[3], npts_d, dt);
  // Bounded before the cast so a lying header cannot overflow the conversion.
  if (!(npts_d >= 0.0 && npts_d <= 1e9) || npts_d != std::floor(npts_d))
    fail(origin, 4, "NPTS = " + num(npts_d) + " is not a sample count");
  const auto npts = static_cast<std::size_t>(npts_d);
  if (npts < 2) fail(origin, 4, "NPTS = " + std::to_string(npts) + ": a record needs at least 2 samples");
  if (!(dt > 0.0) || !std::isfinite(dt)) fail(origin, 4, "DT = " + num(dt) + " s: the time step must be > 0");

  const double factor = to_mps2(units) * options.scale;
  GroundMotion m;
  m.name = record_name(origin, "at2");
  // Every value takes at least two bytes (digit + separator), so the text bounds the honest
  // count; a header claiming more cannot make us reserve more than the file could hold.
  m.accel_h_mps2.reserve(std::min(npts, text.size() / 2 + 1));
  std::string_view line;
  std::vector<std::string_view> fields;
  while (lines.next(line)) {
    split_fields(line, fields);
    for (std::string_view f : fields) {
      double v = 0.0;
      const NumberParse r = parse_number(f, v);
      if (r == NumberParse::NonFinite)
        fail(origin, lines.number(), "value " + quoted(f) + " is not finite; NaN or infinite samples are not accepted");
      if (r != NumberParse::Ok) fail(origin, lines.number(), quoted(f) + " is not a number");
      if (m.accel_h_mps2.size() == npts)
        fail(origin, lines.number(), "more values than NPTS = " + std::to_string(npts) + " stated on line 4" +
                                         decimal_comma_hint(line));
      const double a = v * factor;
      if (!std::isfinite(a)) fail(origin, lines.number(), "value " + quoted(f) + " overflows after unit conversion");
      m.accel_h_mps2.push_back(a);
    }
  }
  if (m.accel_h_mps2.size() != npts)
    fail(origin, lines.number(), "line 4 says NPTS = " + std::to_string(npts) + " but the file holds " +
                                     std::to_string(m.accel_h_mps2.size()) + " values");
  m.time_s.resize(npts);
  for (std::size_t i = 0; i < npts; ++i) m.time_s[i] = static_cast<double>(i) * dt;
  return m;
}

GroundMotion parse_two_column(const std::string& text, const std::string& origin, const RecordReadOptions& options) {
  if (!options.units)
    fail(origin, 0, "two-column files carry no units: set units to g, m/s2 or cm/s2");
  if (!std::isfinite(options.scale)) fail(origin, 0, "scale " + num(options.scale) + " must be a finite number");
  if (options.column && *options.column < 1)
    fail(origin, 0, "column " + std::to_string(*options.column) + " is not accepted: 1 is the first value column after time");
  if (trim(text).empty()) fail(origin, 0, "empty file: expected rows 'time acceleration'");
  const double factor = to_mps2(*options.units) * options.scale;
  const std::size_t value_index = options.column ? static_cast<std::size_t>(*options.column) : 1;

  GroundMotion m;
  m.name = record_name(origin, "two_column");
  LineReader lines(text);
  std::string_view line;
  std::vector<std::string_view> fields;
  std::size_t ncols = 0, first_data_line = 0, prev_line = 0;
  bool header_seen = false;
  while (lines.next(line)) {
    const std::size_t hash = line.find('#');
    if (hash != std::string_view::npos) line = line.substr(0, hash);
    split_fields(line, fields);
    if (fields.empty()) continue;

    // A row is data when every field is a number (NaN/inf count as numbers, to be rejected).
    std::size_t bad = fields.size();
    for (std::size_t i = 0; i < fields.size() && bad == fields.size(); ++i) {
      double v = 0.0;
      if (parse_number(fields[i], v) == NumberParse::NotANumber) bad = i;
    }
    if (bad != fields.size()) {
      if (ncols == 0 && !header_seen) {  // one header row is allowed before the data
        header_seen = true;
        continue;
      }
      fail(origin, lines.number(), quoted(fields[bad]) + " is not a number" +
                                       (ncols == 0 ? " (only one header row is allowed)" : ""));
    }
    if (ncols == 0) {
      ncols = fields.size();
      first_data_line = lines.number();
      if (!options.column && ncols != 2) {
        const std::string comma = decimal_comma_hint(line);
        fail(origin, lines.number(),
             "row has " + std::to_string(ncols) + " columns" +
                 (comma.empty() ? "; a two-column record is 'time acceleration'. For a file with several "
                                  "acceleration columns (e.g. 't a1 a2 a3'), choose one with the column option (1 = "
                                  "first column after time)"
                                : comma));
      }
      if (ncols < value_index + 1)
        fail(origin, lines.number(), "row has " + std::to_string(ncols) + " columns, so value column " +
                                         std::to_string(value_index) + " does not exist");
    } else if (fields.size() != ncols) {
      fail(origin, lines.number(), "row has " + std::to_string(fields.size()) + " columns but the first data row (line " +
                                       std::to_string(first_data_line) + ") has " + std::to_string(ncols));
    }
    double t = 0.0, a = 0.0;
    for (std::size_t i = 0; i < ncols; ++i) {  // every field, so a NaN in an unused column is also caught
      double v = 0.0;
      if (parse_number(fields[i], v) != NumberParse::Ok)
        fail(origin, lines.number(), "value " + quoted(fields[i]) + " is not finite; NaN or infinite samples are not accepted");
      if (i == 0) t = v;
      if (i == value_index) a = v;
    }
    if (!m.time_s.empty() && !(t > m.time_s.back()))
      fail(origin, lines.number(), "time " + num(t) + " is not after the previous time " + num(m.time_s.back()) +
                                       " (line " + std::to_string(prev_line) + "); times must be strictly increasing");
    const double scaled_a = a * factor;
    if (!std::isfinite(scaled_a)) fail(origin, lines.number(), "value overflows after unit conversion");
    m.time_s.push_back(t);
    m.accel_h_mps2.push_back(scaled_a);
    prev_line = lines.number();
  }
  if (m.time_s.empty()) fail(origin, lines.number(), "no data rows: expected rows 'time acceleration'");
  if (m.time_s.size() == 1) fail(origin, prev_line, "only one sample; a record needs at least 2");
  return m;
}

GroundMotion read_peer_at2(const fs::path& path, const RecordReadOptions& options) {
  return parse_peer_at2(read_text_file(path), path.string(), options);
}

GroundMotion read_two_column(const fs::path& path, const RecordReadOptions& options) {
  return parse_two_column(read_text_file(path), path.string(), options);
}

GroundMotion read_record(const fs::path& path, const RecordReadOptions& options) {
  switch (options.format) {
    case RecordFormat::PeerAt2: return read_peer_at2(path, options);
    case RecordFormat::TwoColumn: return read_two_column(path, options);
    case RecordFormat::Auto: break;
  }
  const std::string text = read_text_file(path);
  bool at2 = upper(path.extension().string()) == ".AT2";
  if (!at2) {
    LineReader lines(text);
    std::string_view first;
    if (lines.next(first)) {
      const std::string up = upper(first);
      at2 = up.find("STRONG MOTION") != std::string::npos || up.find("STRONG-MOTION") != std::string::npos;
    }
  }
  return at2 ? parse_peer_at2(text, path.string(), options) : parse_two_column(text, path.string(), options);
}

}  // namespace plinth
