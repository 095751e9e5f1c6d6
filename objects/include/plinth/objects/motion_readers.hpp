#pragma once
// Readers for recorded ground motions. Every reader throws MotionReadError with the file,
// the line (when known) and what was wrong; none returns a partial record.

#include <array>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>

#include "plinth/objects/body.hpp"  // kStandardGravity
#include "plinth/objects/enum_names.hpp"
#include "plinth/objects/ground_motion.hpp"

namespace plinth {

class MotionReadError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The formats read, their spec names ("format"): at2, csmip_v2, geonet_v2a, itaca, two_column.
enum class RecordFormat { Auto, PeerAt2, TwoColumn, CsmipV2, GeonetV2a, Itaca };
inline constexpr std::array<EnumName<RecordFormat>, 6> kRecordFormatNames{{{RecordFormat::Auto, "auto"},
                                                                           {RecordFormat::PeerAt2, "at2"},
                                                                           {RecordFormat::TwoColumn, "two_column"},
                                                                           {RecordFormat::CsmipV2, "csmip_v2"},
                                                                           {RecordFormat::GeonetV2a, "geonet_v2a"},
                                                                           {RecordFormat::Itaca, "itaca"}}};
constexpr const auto& enum_names(RecordFormat) { return kRecordFormatNames; }
inline const char* to_string(RecordFormat format) { return name_in(kRecordFormatNames, format); }

enum class AccelUnits { G, MetresPerSecond2, CentimetresPerSecond2 };
// The spec's "units" of accelerations.
inline constexpr std::array<EnumName<AccelUnits>, 3> kAccelUnitsNames{
    {{AccelUnits::G, "g"}, {AccelUnits::MetresPerSecond2, "m/s2"}, {AccelUnits::CentimetresPerSecond2, "cm/s2"}}};
constexpr const auto& enum_names(AccelUnits) { return kAccelUnitsNames; }
inline const char* to_string(AccelUnits u) { return name_in(kAccelUnitsNames, u); }

struct RecordReadOptions {
  // Auto: recognised from the extension and the first lines (record_format_of); a file that is
  // none of the formats is refused as "unrecognised record format", never guessed.
  RecordFormat format = RecordFormat::Auto;
  // Units of the values in the file. AT2, CSMIP V2, GeoNet V2A and ITACA files state theirs
  // in the header; for them this is checked against the header when given explicitly. Two-
  // column files carry no units, so the caller must say; nullopt there is an error.
  std::optional<AccelUnits> units;
  double scale = 1.0;  // multiplies the accelerations after unit conversion
  // Two-column text only: which value column holds the acceleration, counting from 1 after the
  // time column ("t a1 a2 a3": 1, 2 or 3). nullopt: the file must have exactly two columns, so a
  // multi-component file is never read silently as its first component.
  std::optional<int> column;
  // CSMIP V2 and GeoNet V2A files hold several components (channels) one after the other:
  // which one, counting from 1 in file order. nullopt: the file must hold exactly one.
  std::optional<int> component;
  // The run's g (m/s^2) for values in g: one g per run, the same as the simulation's gravity.
  double gravity_mps2 = kStandardGravity;
};

// PEER NGA .AT2 (both "NPTS=  n, DT=  d SEC" and "n  d  NPTS, DT" header lines, and the older
// PEA header). Values are read until EOF; their count must equal NPTS.
GroundMotion read_peer_at2(const std::filesystem::path& path, const RecordReadOptions& options = {});
// Two columns "t a" separated by whitespace, commas or semicolons; '#' comments and a single
// non-numeric header row are allowed; extra columns are an error unless column is chosen.
GroundMotion read_two_column(const std::filesystem::path& path, const RecordReadOptions& options);
// CSMIP / CDMG Volume 2 (corrected accelerogram, e.g. from CESMD): per channel, the block after
// "n POINTS OF ACCEL DATA EQUALLY SPACED AT dt SEC. (UNITS: CM/SEC/SEC)", 8 values per line of
// 10 characters. Uncorrected Volume 1 files are refused.
GroundMotion read_csmip_v2(const std::filesystem::path& path, const RecordReadOptions& options = {});
// GeoNet (GNS Science) V2A corrected accelerogram: per component, 16 text lines (points,
// interval, component), 10 numeric header lines, then acceleration in mm/s/s (10 values per
// line of 8 characters), velocity and displacement.
GroundMotion read_geonet_v2a(const std::filesystem::path& path, const RecordReadOptions& options = {});
// ITACA corrected ASCII as distributed by GEM's smtk ("Time Increment (s) : 0.005", "Number of
// Data : n" header lines up to "Acceleration time series in m/s/s", then E-format values that
// may run together: "-1.37E-07-2.68E-07").
GroundMotion read_itaca(const std::filesystem::path& path, const RecordReadOptions& options = {});
// Dispatches on options.format (Auto: record_format_of the text).
GroundMotion read_record(const std::filesystem::path& path, const RecordReadOptions& options);

// The format of a record from its file name and text; throws MotionReadError "unrecognised
// record format" listing the formats read when it is none of them.
RecordFormat record_format_of(const std::string& text, const std::string& origin);

// Same as the file readers, from text already in memory (used by the fuzzer); `origin` names
// the source in error messages.
GroundMotion parse_peer_at2(const std::string& text, const std::string& origin,
                            const RecordReadOptions& options = {});
GroundMotion parse_two_column(const std::string& text, const std::string& origin,
                              const RecordReadOptions& options);
GroundMotion parse_csmip_v2(const std::string& text, const std::string& origin, const RecordReadOptions& options = {});
GroundMotion parse_geonet_v2a(const std::string& text, const std::string& origin,
                              const RecordReadOptions& options = {});
GroundMotion parse_itaca(const std::string& text, const std::string& origin, const RecordReadOptions& options = {});
// Dispatches on options.format on text in memory (Auto: record_format_of).
GroundMotion parse_record(const std::string& text, const std::string& origin, const RecordReadOptions& options);

// Conversion factor to m/s^2; values in g use gravity_mps2 (the run's g).
double to_mps2(AccelUnits units, double gravity_mps2 = kStandardGravity);

}  // namespace plinth
