#pragma once
// Readers for recorded ground motions. Every reader throws MotionReadError with the file,
// the line (when known) and what was wrong; none returns a partial record.

#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>

#include "plinth/objects/ground_motion.hpp"

namespace plinth {

class MotionReadError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

enum class RecordFormat { Auto, PeerAt2, TwoColumn };
enum class AccelUnits { G, MetresPerSecond2, CentimetresPerSecond2 };

struct RecordReadOptions {
  RecordFormat format = RecordFormat::Auto;  // Auto: .AT2 extension or PEER header -> AT2
  // Units of the values in the file. PEER AT2 files state g in their header; for them this
  // is checked against the header when given explicitly. Two-column files carry no units, so
  // the caller must say; nullopt there is an error.
  std::optional<AccelUnits> units;
  double scale = 1.0;  // multiplies the accelerations after unit conversion
  // Two-column text only: which value column holds the acceleration, counting from 1 after the
  // time column ("t a1 a2 a3": 1, 2 or 3). nullopt: the file must have exactly two columns, so a
  // multi-component file is never read silently as its first component.
  std::optional<int> column;
};

// PEER NGA .AT2 (both "NPTS=  n, DT=  d SEC" and "n  d  NPTS, DT" header lines, and the older
// PEA header). Values are read until EOF; their count must equal NPTS.
GroundMotion read_peer_at2(const std::filesystem::path& path, const RecordReadOptions& options = {});
// Two columns "t a" separated by whitespace, commas or semicolons; '#' comments and a single
// non-numeric header row are allowed; extra columns are an error unless column is chosen.
GroundMotion read_two_column(const std::filesystem::path& path, const RecordReadOptions& options);
// Dispatches on options.format (Auto: sniffs the header / extension).
GroundMotion read_record(const std::filesystem::path& path, const RecordReadOptions& options);

// Same as the file readers, from text already in memory (used by the fuzzer); `origin` names
// the source in error messages.
GroundMotion parse_peer_at2(const std::string& text, const std::string& origin,
                            const RecordReadOptions& options = {});
GroundMotion parse_two_column(const std::string& text, const std::string& origin,
                              const RecordReadOptions& options);

double to_mps2(AccelUnits units);  // conversion factor to m/s^2

}  // namespace plinth
