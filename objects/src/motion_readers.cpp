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
#include "plinth/objects/number_text.hpp"

namespace plinth {
namespace {

namespace fs = std::filesystem;

// Larger files are not ground-motion records; refusing them keeps a mistaken path (a disk
// image, a log) from exhausting memory.
constexpr std::uintmax_t kMaxFileBytes = std::uintmax_t{1} << 30;

[[noreturn]] void fail(const std::string& origin, std::size_t line, const std::string& what) {
  throw MotionReadError(line == 0 ? origin + ": " + what : origin + ":" + std::to_string(line) + ": " + what);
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

// One acceleration value of a record, times factor (units and scale): NaN, infinities, garbage
// and values that overflow in the conversion are errors on that line.
double sample_value(std::string_view field, double factor, const std::string& origin, std::size_t line) {
  double v = 0.0;
  const NumberParse r = parse_number(field, v);
  if (r == NumberParse::NonFinite)
    fail(origin, line, "value " + quoted(field) + " is not finite; NaN or infinite samples are not accepted");
  if (r != NumberParse::Ok) fail(origin, line, quoted(field) + " is not a number");
  const double a = v * factor;
  if (!std::isfinite(a)) fail(origin, line, "value " + quoted(field) + " overflows after unit conversion");
  return a;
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


// ---- helpers of the header-described formats (CSMIP V2, GeoNet V2A, ITACA) ----

std::vector<std::string_view> split_lines(std::string_view text) {
  std::vector<std::string_view> out;
  LineReader lines(text);
  std::string_view line;
  while (lines.next(line)) out.push_back(line);
  return out;
}

bool starts_with(std::string_view s, std::string_view prefix) { return s.substr(0, prefix.size()) == prefix; }

// Units as a header states them; `units` is nullopt for those a spec cannot name (mm/s/s).
struct StatedUnits {
  double to_mps2 = 1.0;
  std::optional<AccelUnits> units;
  std::string name;
};

std::optional<StatedUnits> stated_units(std::string_view word) {
  const std::string w = upper(trim(word));
  if (w == "G") return StatedUnits{kStandardGravity, AccelUnits::G, "g"};
  for (const char* cm : {"CM/SEC/SEC", "CM/S/S", "CM/S2", "CM/SEC2", "CM/S^2", "CM/S**2", "GAL"})
    if (w == cm) return StatedUnits{0.01, AccelUnits::CentimetresPerSecond2, "cm/s2"};
  for (const char* m : {"M/SEC/SEC", "M/S/S", "M/S2", "M/SEC2", "M/S^2", "M/S**2"})
    if (w == m) return StatedUnits{1.0, AccelUnits::MetresPerSecond2, "m/s2"};
  for (const char* mm : {"MM/SEC/SEC", "MM/S/S", "MM/S2", "MM/SEC2", "MM/S^2", "MM/S**2"})
    if (w == mm) return StatedUnits{0.001, std::nullopt, "mm/s2"};
  return std::nullopt;
}

// The header's units, checked against units given explicitly.
double checked_units(const StatedUnits& stated, const RecordReadOptions& options, const std::string& origin,
                     std::size_t line) {
  if (options.units && stated.units != options.units)
    fail(origin, line, "the header says units of " + stated.name + " but units " + to_string(*options.units) +
                           " were requested; leave units unset for this format");
  return stated.units == AccelUnits::G ? options.gravity_mps2 : stated.to_mps2;
}

void check_common_options(const RecordReadOptions& options, const std::string& origin, bool multi_component) {
  if (!std::isfinite(options.scale)) fail(origin, 0, "scale " + number_text(options.scale, NanSign::Hidden) + " must be a finite number");
  if (options.column)
    fail(origin, 0, "column applies to two-column text files only" +
                        std::string(multi_component ? "; choose a component of this file with component" : ""));
  if (options.component && !multi_component)
    fail(origin, 0, "component applies to files with several components (CSMIP V2, GeoNet V2A) only");
}

// A sample count or a step from a header, bounded before any cast.
std::size_t checked_npts(double npts, const std::string& origin, std::size_t line) {
  if (!(npts >= 0.0 && npts <= 1e9) || npts != std::floor(npts))
    fail(origin, line, "number of points " + number_text(npts, NanSign::Hidden) + " is not a sample count");
  if (npts < 2) fail(origin, line, "number of points " + number_text(npts, NanSign::Hidden) + ": a record needs at least 2 samples");
  return static_cast<std::size_t>(npts);
}

void check_dt(double dt, const std::string& origin, std::size_t line) {
  if (!(dt > 0.0) || !std::isfinite(dt)) fail(origin, line, "time step " + number_text(dt, NanSign::Hidden) + " s: must be > 0");
}

// A finite step can still overflow the times it generates (DT = 1e308 with 8 points).
void check_duration(std::size_t npts, double dt, const std::string& origin, std::size_t line) {
  const double duration = static_cast<double>(npts - 1) * dt;
  if (!std::isfinite(duration))
    fail(origin, line, "time step " + number_text(dt, NanSign::Hidden) + " s over " + std::to_string(npts) + " points: the duration is not a finite number");
}

// The first number in s (after optional text such as "AT"), or false.
bool first_number(std::string_view s, double& out) {
  std::vector<std::string_view> fields;
  split_fields(s, fields);
  for (std::string_view f : fields) {
    if (parse_number(f, out) == NumberParse::Ok) return true;
  }
  return false;
}

// One component (channel) of a multi-component file, in the file's units.
struct Component {
  std::string name;  // orientation as the file states it: "90 DEG", "N28W"
  double dt_s = 0.0;
  double to_mps2 = 1.0;
  std::vector<double> accel;
};

// `count` values in fixed-width fields, `per_line` to a line (the last line may hold fewer),
// starting at lines[first]: the Fortran layouts of V2 (8F10.3) and V2A (10F8.1), where a wide
// negative value can touch its neighbour. Returns the index of the line after the values.
std::size_t read_fixed_width(const std::vector<std::string_view>& lines, std::size_t first, std::size_t count,
                             std::size_t width, std::size_t per_line, const std::string& origin,
                             std::vector<double>& out) {
  out.clear();
  // Bounded by what the remaining lines can hold, whatever the header claims.
  out.reserve(std::min(count, (lines.size() - std::min(first, lines.size())) * per_line));
  std::size_t i = first;
  while (out.size() < count) {
    if (i >= lines.size())
      fail(origin, lines.size(), "file ends after " + std::to_string(out.size()) + " of the " + std::to_string(count) +
                                     " values the header announces");
    const std::string_view line = lines[i];
    const std::size_t want = std::min(per_line, count - out.size());
    for (std::size_t k = 0; k < want; ++k) {
      const std::string_view field = k * width < line.size() ? trim(line.substr(k * width, width)) : std::string_view{};
      double v = 0.0;
      const NumberParse r = parse_number(field, v);
      if (r == NumberParse::NonFinite)
        fail(origin, i + 1, "value " + quoted(field) + " is not finite; NaN or infinite samples are not accepted");
      if (r != NumberParse::Ok)
        fail(origin, i + 1, "field " + std::to_string(k + 1) + " (" + quoted(field) + ") is not a number; expected " +
                                std::to_string(want) + " values of " + std::to_string(width) + " characters");
      out.push_back(v);
    }
    if (line.size() > want * width && !trim(line.substr(want * width)).empty())
      fail(origin, i + 1, "more than the " + std::to_string(want) + " values expected on this line");
    ++i;
  }
  return i;
}

std::string component_list(const std::vector<Component>& components) {
  std::string out;
  for (std::size_t k = 0; k < components.size(); ++k)
    out += (k ? ", " : "") + std::to_string(k + 1) + ": " + components[k].name;
  return out;
}

GroundMotion motion_of_component(const std::vector<Component>& components, const RecordReadOptions& options,
                                 const std::string& origin, const char* fallback_name) {
  const std::size_t n = components.size();
  std::size_t index = 0;
  if (options.component) {
    if (*options.component < 1 || static_cast<std::size_t>(*options.component) > n)
      fail(origin, 0, "component " + std::to_string(*options.component) + " does not exist; the file holds " +
                          std::to_string(n) + " (" + component_list(components) + ")");
    index = static_cast<std::size_t>(*options.component - 1);
  } else if (n != 1) {
    fail(origin, 0, "the file holds " + std::to_string(n) + " components (" + component_list(components) +
                        "); choose one with component (1-" + std::to_string(n) + ")");
  }
  const Component& c = components[index];
  GroundMotion m;
  m.name = record_name(origin, fallback_name);
  if (n > 1) {  // the name says which component: "ce36456p_CE36456_90DEG"
    m.name += '_';
    for (char ch : c.name)
      if (std::isalnum(static_cast<unsigned char>(ch))) m.name += ch;
  }
  const double factor = c.to_mps2 * options.scale;
  m.time_s.resize(c.accel.size());
  m.accel_h_mps2.resize(c.accel.size());
  for (std::size_t i = 0; i < c.accel.size(); ++i) {
    m.time_s[i] = static_cast<double>(i) * c.dt_s;
    m.accel_h_mps2[i] = c.accel[i] * factor;
    if (!std::isfinite(m.accel_h_mps2[i]))
      fail(origin, 0, "sample " + std::to_string(i) + " of component " + c.name + " overflows after unit conversion");
  }
  return m;
}

// Numbers in a line of E-format values that may run together ("-1.37E-07-2.68E-07"): a sign
// starts a new number unless it follows an exponent letter.
void split_touching_numbers(std::string_view line, std::vector<std::string_view>& out) {
  out.clear();
  std::vector<std::string_view> fields;
  split_fields(line, fields);
  for (std::string_view f : fields) {
    std::size_t start = 0;
    for (std::size_t i = 1; i < f.size(); ++i) {
      const char prev = f[i - 1];
      if ((f[i] == '-' || f[i] == '+') && prev != 'E' && prev != 'e' && prev != 'D' && prev != 'd') {
        out.push_back(f.substr(start, i - start));
        start = i;
      }
    }
    out.push_back(f.substr(start));
  }
}

constexpr const char* kFormatsRead =
    "plinth reads PEER NGA AT2 (.AT2), CSMIP/CDMG V2 corrected accelerograms (.V2), GeoNet V2A (.V2A), "
    "ITACA corrected ASCII (smtk .cor.acc) and two-column text 'time acceleration' (give its units)";

bool is_itaca_series_line(std::string_view line) {
  const std::string up = upper(trim(line));
  return starts_with(up, "ACCELARATION TIME SERIES") || starts_with(up, "ACCELERATION TIME SERIES");
}

// A line that is all numbers (a data row of a two-column file), ignoring '#' comments.
bool is_numeric_row(std::string_view line) {
  const std::size_t hash = line.find('#');
  if (hash != std::string_view::npos) line = line.substr(0, hash);
  std::vector<std::string_view> fields;
  split_fields(line, fields);
  if (fields.empty()) return false;
  for (std::string_view f : fields) {
    double v = 0.0;
    if (parse_number(f, v) == NumberParse::NotANumber) return false;
  }
  return true;
}

bool is_blank_or_comment(std::string_view line) {
  const std::size_t hash = line.find('#');
  return trim(hash == std::string_view::npos ? line : line.substr(0, hash)).empty();
}
}  // namespace

double to_mps2(AccelUnits units, double gravity_mps2) {
  switch (units) {
    case AccelUnits::G: return gravity_mps2;
    case AccelUnits::MetresPerSecond2: return 1.0;
    case AccelUnits::CentimetresPerSecond2: return 0.01;
  }
  throw std::invalid_argument("to_mps2: unknown AccelUnits value");
}

GroundMotion parse_peer_at2(const std::string& text, const std::string& origin, const RecordReadOptions& options) {
  if (options.component)
    fail(origin, 0, "component applies to files with several components (CSMIP V2, GeoNet V2A) only");
  if (!std::isfinite(options.scale)) fail(origin, 0, "scale " + number_text(options.scale, NanSign::Hidden) + " must be a finite number");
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
    fail(origin, 3, "the header says units of " + std::string(to_string(*header_units)) + " but units " +
                        to_string(*options.units) + " were requested; leave units unset for AT2 files");
  if (!header_units && !options.units)
    fail(origin, 3, "no known units after 'UNITS OF' in " + quoted(trim(header[2])) + "; give the units explicitly");
  const AccelUnits units = header_units ? *header_units : *options.units;

  double npts_d = 0.0, dt = 0.0;
  parse_at2_counts(origin, header[3], npts_d, dt);
  // Bounded before the cast so a lying header cannot overflow the conversion.
  if (!(npts_d >= 0.0 && npts_d <= 1e9) || npts_d != std::floor(npts_d))
    fail(origin, 4, "NPTS = " + number_text(npts_d, NanSign::Hidden) + " is not a sample count");
  const auto npts = static_cast<std::size_t>(npts_d);
  if (npts < 2) fail(origin, 4, "NPTS = " + std::to_string(npts) + ": a record needs at least 2 samples");
  if (!(dt > 0.0) || !std::isfinite(dt)) fail(origin, 4, "DT = " + number_text(dt, NanSign::Hidden) + " s: the time step must be > 0");
  check_duration(npts, dt, origin, 4);

  const double factor = to_mps2(units, options.gravity_mps2) * options.scale;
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
      const double a = sample_value(f, factor, origin, lines.number());
      if (m.accel_h_mps2.size() == npts)
        fail(origin, lines.number(), "more values than NPTS = " + std::to_string(npts) + " stated on line 4" +
                                         decimal_comma_hint(line));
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
  if (options.component)
    fail(origin, 0, "component applies to files with several components (CSMIP V2, GeoNet V2A) only; a two-column "
                    "file chooses its value column with column");
  if (!options.units)
    fail(origin, 0, "two-column files carry no units: set units to g, m/s2 or cm/s2");
  if (!std::isfinite(options.scale)) fail(origin, 0, "scale " + number_text(options.scale, NanSign::Hidden) + " must be a finite number");
  if (options.column && *options.column < 1)
    fail(origin, 0, "column " + std::to_string(*options.column) + " is not accepted: 1 is the first value column after time");
  if (trim(text).empty()) fail(origin, 0, "empty file: expected rows 'time acceleration'");
  const double factor = to_mps2(*options.units, options.gravity_mps2) * options.scale;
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
      fail(origin, lines.number(), "time " + number_text(t, NanSign::Hidden) + " is not after the previous time " + number_text(m.time_s.back(), NanSign::Hidden) +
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
  return parse_record(read_text_file(path), path.string(), options);
}

GroundMotion parse_csmip_v2(const std::string& text, const std::string& origin, const RecordReadOptions& options) {
  check_common_options(options, origin, true);
  if (trim(text).empty()) fail(origin, 0, "empty file: expected a CSMIP V2 corrected accelerogram");
  const std::vector<std::string_view> lines = split_lines(text);
  if (starts_with(upper(trim(lines.front())), "UNCORRECTED"))
    fail(origin, 1, "this is an uncorrected (Volume 1) accelerogram; plinth reads the corrected Volume 2 (.V2) file");
  std::vector<Component> components;
  std::string channel;
  std::size_t i = 0;
  while (i < lines.size()) {
    const std::string up = upper(trim(lines[i]));
    if (starts_with(up, "CHAN")) {  // "CHAN  1:  90 DEG": the latest names the next data block
      const std::size_t colon = up.find(':');
      channel = std::string(trim(std::string_view(up).substr(colon == std::string::npos ? 4 : colon + 1)));
    }
    // "3251 POINTS OF ACCEL DATA EQUALLY SPACED AT  .020 SEC.  (UNITS: CM/SEC/SEC)"
    const std::size_t pos = up.find(" POINTS OF ACCEL DATA");
    if (pos == std::string::npos) {
      ++i;
      continue;
    }
    const std::size_t line_no = i + 1;
    double npts_d = 0.0, dt = 0.0;
    const std::size_t at = up.find(" AT ", pos);
    const std::size_t units_pos = up.find("UNITS:", pos);
    if (parse_number(trim(std::string_view(up).substr(0, pos)), npts_d) != NumberParse::Ok ||
        at == std::string::npos || !first_number(std::string_view(up).substr(at + 4), dt) ||
        units_pos == std::string::npos)
      fail(origin, line_no, "expected 'n POINTS OF ACCEL DATA EQUALLY SPACED AT dt SEC. (UNITS: ...)', found " +
                                quoted(trim(lines[i])));
    const std::size_t close = up.find(')', units_pos);
    const std::string_view units_word =
        std::string_view(up).substr(units_pos + 6, close == std::string::npos ? std::string::npos : close - units_pos - 6);
    const std::optional<StatedUnits> units = stated_units(units_word);
    if (!units) fail(origin, line_no, "unknown acceleration units " + quoted(trim(units_word)));
    Component c;
    c.name = channel.empty() ? "channel " + std::to_string(components.size() + 1) : channel;
    c.dt_s = dt;
    check_dt(dt, origin, line_no);
    const std::size_t npts = checked_npts(npts_d, origin, line_no);
    check_duration(npts, dt, origin, line_no);
    c.to_mps2 = checked_units(*units, options, origin, line_no);
    i = read_fixed_width(lines, i + 1, npts, 10, 8, origin, c.accel);
    components.push_back(std::move(c));
  }
  if (components.empty())
    fail(origin, 0, "no line 'n POINTS OF ACCEL DATA EQUALLY SPACED AT dt SEC.': not a CSMIP V2 corrected accelerogram");
  return motion_of_component(components, options, origin, "csmip_v2");
}

GroundMotion parse_geonet_v2a(const std::string& text, const std::string& origin, const RecordReadOptions& options) {
  check_common_options(options, origin, true);
  if (trim(text).empty()) fail(origin, 0, "empty file: expected a GeoNet V2A corrected accelerogram");
  const std::vector<std::string_view> lines = split_lines(text);
  // Per component: 16 text lines, 4 integer and 6 real header lines, then acceleration,
  // velocity and displacement, each npts values 10 to a line.
  constexpr std::size_t kTextLines = 16, kHeaderLines = 26, kPerLine = 10;
  std::vector<Component> components;
  std::size_t i = 0;
  while (true) {
    while (i < lines.size() && trim(lines[i]).empty()) ++i;
    if (i >= lines.size()) break;
    const std::string first = upper(trim(lines[i]));
    if (starts_with(first, "UNCORRECTED"))
      fail(origin, i + 1, "this is an uncorrected (V1A) accelerogram; plinth reads the corrected V2A file");
    if (!starts_with(first, "CORRECTED ACCELEROGRAM"))
      fail(origin, i + 1, "expected a component block starting 'Corrected accelerogram', found " + quoted(trim(lines[i])));
    if (i + kHeaderLines > lines.size())
      fail(origin, lines.size(), "file ends inside the " + std::to_string(kHeaderLines) + " header lines of component " +
                                     std::to_string(components.size() + 1));
    Component c;
    std::optional<double> npts_d, dt;
    std::optional<StatedUnits> units;
    std::size_t units_line = i + 1;
    for (std::size_t k = i; k < i + kTextLines; ++k) {
      const std::string up = upper(trim(lines[k]));
      double v = 0.0;
      if (starts_with(up, "NUMBER OF POINTS") && first_number(std::string_view(up).substr(16), v)) npts_d = v;
      // "Instrument corrected data at 0.020 sec intervals"
      const std::size_t at = up.find("DATA AT");
      if (at != std::string::npos && up.find("INTERVALS") != std::string::npos &&
          first_number(std::string_view(up).substr(at + 7), v))
        dt = v;
      if (starts_with(up, "COMPONENT")) {
        std::vector<std::string_view> f;
        split_fields(lines[k], f);
        if (f.size() >= 2) c.name = std::string(f[1]);
      }
      if (starts_with(up, "ACCELERATION:")) {  // "Acceleration:  peak  -9733.1 mm/s/s at ..."
        std::vector<std::string_view> f;
        split_fields(lines[k], f);
        for (std::string_view w : f)
          if (!units) units = stated_units(w);
        units_line = k + 1;
      }
    }
    const std::string which = " in the text header of component " + std::to_string(components.size() + 1) +
                              " (lines " + std::to_string(i + 1) + "-" + std::to_string(i + kTextLines) + ")";
    if (!npts_d) fail(origin, i + 1, "no 'Number of points n'" + which);
    if (!dt) fail(origin, i + 1, "no 'data at dt sec intervals'" + which);
    if (!units) fail(origin, i + 1, "no acceleration units ('Acceleration: peak ... mm/s/s')" + which);
    if (c.name.empty()) c.name = "component " + std::to_string(components.size() + 1);
    const std::size_t npts = checked_npts(*npts_d, origin, i + 10);
    check_dt(*dt, origin, i + 11);
    check_duration(npts, *dt, origin, i + 11);
    c.dt_s = *dt;
    c.to_mps2 = checked_units(*units, options, origin, units_line);
    const std::size_t rows = (npts + kPerLine - 1) / kPerLine;
    const std::size_t data = i + kHeaderLines;
    read_fixed_width(lines, data, npts, 8, kPerLine, origin, c.accel);
    if (data + 3 * rows > lines.size())
      fail(origin, lines.size(), "file ends inside the velocity and displacement data of component " + c.name);
    i = data + 3 * rows;
    components.push_back(std::move(c));
  }
  return motion_of_component(components, options, origin, "geonet_v2a");
}

GroundMotion parse_itaca(const std::string& text, const std::string& origin, const RecordReadOptions& options) {
  check_common_options(options, origin, false);
  if (trim(text).empty()) fail(origin, 0, "empty file: expected an ITACA corrected ASCII record");
  const std::vector<std::string_view> lines = split_lines(text);
  std::optional<double> npts_d, dt;
  std::size_t npts_line = 0, dt_line = 0, series = lines.size();
  for (std::size_t i = 0; i < lines.size(); ++i) {
    if (is_itaca_series_line(lines[i])) {
      series = i;
      break;
    }
    const std::size_t colon = lines[i].find(':');
    if (colon == std::string_view::npos) continue;
    const std::string key = upper(trim(lines[i].substr(0, colon)));
    double v = 0.0;
    const bool number = parse_number(trim(lines[i].substr(colon + 1)), v) == NumberParse::Ok;
    if (key == "NUMBER OF DATA" && number) {
      npts_d = v;
      npts_line = i + 1;
    }
    if (key == "TIME INCREMENT (S)" && number) {
      dt = v;
      dt_line = i + 1;
    }
  }
  if (series == lines.size())
    fail(origin, 0, "no line 'Acceleration time series in <units>' ends the header: not an ITACA corrected ASCII file");
  if (!npts_d) fail(origin, series + 1, "no 'Number of Data : n' line in the header");
  if (!dt) fail(origin, series + 1, "no 'Time Increment (s) : dt' line in the header");
  const std::size_t npts = checked_npts(*npts_d, origin, npts_line);
  check_dt(*dt, origin, dt_line);
  check_duration(npts, *dt, origin, dt_line);
  // "Accelaration time series in m/s/s" (sic in the smtk files)
  const std::string up = upper(trim(lines[series]));
  const std::size_t in = up.rfind(" IN ");
  const std::optional<StatedUnits> units =
      in == std::string::npos ? std::nullopt : stated_units(std::string_view(up).substr(in + 4));
  if (!units) fail(origin, series + 1, "no known units after 'in' in " + quoted(trim(lines[series])));
  const double factor = checked_units(*units, options, origin, series + 1) * options.scale;

  GroundMotion m;
  m.name = record_name(origin, "itaca");
  m.accel_h_mps2.reserve(std::min(npts, text.size() / 2 + 1));
  std::vector<std::string_view> fields;
  for (std::size_t i = series + 1; i < lines.size(); ++i) {
    split_touching_numbers(lines[i], fields);
    for (std::string_view f : fields) {
      const double a = sample_value(f, factor, origin, i + 1);
      if (m.accel_h_mps2.size() == npts)
        fail(origin, i + 1, "more values than the " + std::to_string(npts) + " of 'Number of Data' (line " +
                                std::to_string(npts_line) + ")");
      m.accel_h_mps2.push_back(a);
    }
  }
  if (m.accel_h_mps2.size() != npts)
    fail(origin, lines.size(), "'Number of Data' (line " + std::to_string(npts_line) + ") says " +
                                   std::to_string(npts) + " but the file holds " +
                                   std::to_string(m.accel_h_mps2.size()) + " values");
  m.time_s.resize(npts);
  for (std::size_t i = 0; i < npts; ++i) m.time_s[i] = static_cast<double>(i) * *dt;
  return m;
}

RecordFormat record_format_of(const std::string& text, const std::string& origin) {
  const std::string ext = upper(fs::path(origin).extension().string());
  if (ext == ".AT2") return RecordFormat::PeerAt2;
  if (ext == ".V2") return RecordFormat::CsmipV2;
  if (ext == ".V2A") return RecordFormat::GeonetV2a;
  if (trim(text).empty()) fail(origin, 0, "empty file: no record in it");
  const std::vector<std::string_view> lines = split_lines(text);
  std::size_t first = 0;
  while (first < lines.size() && trim(lines[first]).empty()) ++first;
  const std::string_view line = trim(lines[first]);
  const std::string up = upper(line);
  if (up.find("STRONG MOTION") != std::string::npos || up.find("STRONG-MOTION") != std::string::npos)
    return RecordFormat::PeerAt2;
  // GeoNet writes "Corrected accelerogram ... GNS Science"; CSMIP "CORRECTED ACCELEROGRAM ... CHAN".
  if (starts_with(line, "Corrected accelerogram") || up.find("GNS SCIENCE") != std::string::npos)
    return RecordFormat::GeonetV2a;
  if (starts_with(up, "CORRECTED ACCELEROGRAM")) return RecordFormat::CsmipV2;
  if (starts_with(up, "UNCORRECTED ACCELEROGRAM"))
    fail(origin, first + 1, "an uncorrected (Volume 1 / V1A) accelerogram is not read; use the corrected V2 / V2A file");
  for (std::size_t i = first; i < lines.size() && i < first + 60; ++i)
    if (is_itaca_series_line(lines[i])) return RecordFormat::Itaca;
  // Two-column text: the first content row is numbers, or the second after one header row.
  int rows = 0;
  for (std::size_t i = first; i < lines.size() && rows < 2; ++i) {
    if (is_blank_or_comment(lines[i])) continue;
    if (is_numeric_row(lines[i])) return RecordFormat::TwoColumn;
    ++rows;
  }
  fail(origin, first + 1, "unrecognised record format (the file starts " + quoted(line) + "); " + kFormatsRead);
}

GroundMotion parse_record(const std::string& text, const std::string& origin, const RecordReadOptions& options) {
  const RecordFormat format = options.format == RecordFormat::Auto ? record_format_of(text, origin) : options.format;
  switch (format) {
    case RecordFormat::PeerAt2: return parse_peer_at2(text, origin, options);
    case RecordFormat::TwoColumn: return parse_two_column(text, origin, options);
    case RecordFormat::CsmipV2: return parse_csmip_v2(text, origin, options);
    case RecordFormat::GeonetV2a: return parse_geonet_v2a(text, origin, options);
    case RecordFormat::Itaca: return parse_itaca(text, origin, options);
    case RecordFormat::Auto: break;
  }
  throw std::invalid_argument("parse_record: unknown RecordFormat value");
}

GroundMotion read_csmip_v2(const fs::path& path, const RecordReadOptions& options) {
  return parse_csmip_v2(read_text_file(path), path.string(), options);
}

GroundMotion read_geonet_v2a(const fs::path& path, const RecordReadOptions& options) {
  return parse_geonet_v2a(read_text_file(path), path.string(), options);
}

GroundMotion read_itaca(const fs::path& path, const RecordReadOptions& options) {
  return parse_itaca(read_text_file(path), path.string(), options);
}

}  // namespace plinth
