#pragma once
// Shared helpers of the test suite.
#include <cstdlib>
#include <filesystem>
#include <optional>

namespace plinth::testing {

// The folder of real records (../shared/records next to the source tree, or
// $PLINTH_RECORDS_DIR, or /work/shared/records); nullopt when none exists, and tests that
// need records then GTEST_SKIP().
inline std::optional<std::filesystem::path> records_dir() {
  namespace fs = std::filesystem;
  std::optional<fs::path> found;
  for (const char* candidate : {static_cast<const char*>(std::getenv("PLINTH_RECORDS_DIR")), static_cast<const char*>(PLINTH_RECORDS_DIR),
                                "/work/shared/records"}) {
    if (candidate && fs::is_regular_file(fs::path(candidate) / "MANIFEST.csv")) return fs::path(candidate);
  }
  return found;
}

inline std::filesystem::path source_dir() { return PLINTH_SOURCE_DIR; }

}  // namespace plinth::testing
