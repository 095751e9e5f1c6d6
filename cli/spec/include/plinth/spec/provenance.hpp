#pragma once
// Provenance of every JSON result: which plinth made it, from which commit, on
// which day, so that a result file can be traced back to the code that produced it; and the
// files a run read, each with its SHA-256, so that a conservation file can prove which records
// an answer rests on.
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

namespace plinth::cli {

// Which plinth made a result: the commit is the source tree's at configure time ("unknown"
// outside git); the date is the run's UTC day, or that of $SOURCE_DATE_EPOCH (seconds) when
// set, so that two runs of a test compare byte for byte even across midnight
// (reproducible-builds convention).
struct Provenance {
  std::string plinth_version;  // "0.1.0"
  std::string plinth_commit;   // "2b8e181c2a9d"
  std::string date;            // "2026-12-17"
};
Provenance run_provenance();

// {"plinth_version": "0.1.0", "plinth_commit": "2b8e181c2a9d", "date": "2026-12-17"}: run_provenance().
nlohmann::ordered_json provenance();

// The result with the provenance keys appended (an object stays an object).
nlohmann::ordered_json with_provenance(nlohmann::ordered_json result);

// SHA-256 (FIPS 180-4) of bytes, as 64 lowercase hex digits.
std::string sha256_hex(std::string_view bytes);

// A file a run read, as named (resolved against the spec's folder), with its size and hash.
struct InputFileRecord {
  std::string path;
  std::uintmax_t bytes = 0;
  std::string sha256;
};

// The spec and every record file it reads (run_files.hpp spec_inputs), hashed; the spec first.
// A file that cannot be read throws (SpecError naming it).
std::vector<InputFileRecord> hash_spec_inputs(const std::filesystem::path& spec);
// The same for a spec given as JSON (the Python module): the record files it reads, no spec file.
std::vector<InputFileRecord> hash_spec_inputs(const nlohmann::json& spec, const std::filesystem::path& base_dir);

// [{"path", "bytes", "sha256"}, ...].
nlohmann::ordered_json input_files_json(const std::vector<InputFileRecord>& files);

}  // namespace plinth::cli
