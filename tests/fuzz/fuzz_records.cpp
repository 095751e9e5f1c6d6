// libFuzzer target: the PEER AT2 and two-column readers on arbitrary text (scripts/fuzz.sh).
// The contract under test: a reader either returns a record that passes validate(GroundMotion)
// or throws MotionReadError; anything else (another exception, a crash, a sanitizer report, a
// hang) is a finding. Every input goes through both readers, with and without explicit units
// and a value column, so one corpus serves both formats.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>

#include "plinth/objects/ground_motion.hpp"
#include "plinth/objects/motion_readers.hpp"

namespace {

void read_with(const std::string& text, bool at2, const plinth::RecordReadOptions& options) {
  try {
    const plinth::GroundMotion m = at2 ? plinth::parse_peer_at2(text, "fuzz.AT2", options)
                                       : plinth::parse_two_column(text, "fuzz.txt", options);
    plinth::validate(m);  // throws std::invalid_argument (uncaught: a finding) for a bad record
  } catch (const plinth::MotionReadError&) {
    // The documented rejection.
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  using plinth::AccelUnits;
  plinth::RecordReadOptions o;
  read_with(text, true, o);  // units from the header
  o.units = AccelUnits::G;
  read_with(text, true, o);  // explicit units, checked against the header
  o.units = AccelUnits::MetresPerSecond2;
  read_with(text, false, o);
  o.units = AccelUnits::CentimetresPerSecond2;
  o.column = 2;
  o.scale = -3.5;
  read_with(text, false, o);
  return 0;
}
