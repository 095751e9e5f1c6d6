#pragma once
// What a spec is refused for before any run starts, besides its fields: the files it reads
// (so that an output never overwrites one) and the memory that reading its motions and running
// it would need, against what this process may use (SpecError, exit 2).

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace plinth {
struct MemoryEstimate;  // plinth/optimizer/memory.hpp
}  // namespace plinth

namespace plinth::cli {

// The spec and the files it reads (every "path" of its motions and measurements, resolved
// against the spec's folder), for check_outputs: --out naming the record is refused too. A
// spec that cannot be read gives just itself (loading it reports the error).
std::vector<std::filesystem::path> spec_inputs(const std::filesystem::path& spec);
// The files a parsed spec reads (without the spec itself), resolved against `base_dir`.
std::vector<std::filesystem::path> spec_inputs(const nlohmann::json& spec, const std::filesystem::path& base_dir);

// The memory a run may plan to use: the smaller of the physical memory and the address-space
// limit (ulimit -v), less a quarter for everything not estimated.
std::uintmax_t memory_budget_bytes();
// "1.2 GB" for messages.
std::string bytes_text(double bytes);
// Refuses a run whose estimate exceeds memory_budget_bytes(): SpecError (exit 2) at the
// estimate's field, "<what> would need about 12.3 GB of memory, more than ...; <change>".
void check_memory_estimate(const MemoryEstimate& estimate, const std::string& what);
// The memory that reading a spec's motions takes, estimated from its JSON before any motion
// is converted: inline lists by their length (their JSON tree is already built and
// stays until the conversion ends), generators by duration / dt, record files by their size
// (a sample takes at least 8 characters of text, and the file's text is held while it is
// read). `field` names the motion that costs most when it is more than half, else the list.
MemoryEstimate motion_reading_memory(const nlohmann::json& spec, const std::filesystem::path& base_dir);
// Refuses (SpecError naming the estimate's field, exit 2) motions that could not all be read
// within memory_budget_bytes(). Record paths are relative to `base_dir`.
void check_motion_reading_memory(const nlohmann::json& spec, const std::filesystem::path& base_dir);
// The threads a run may use at most: the hardware's (at least 1).
unsigned hardware_threads();

}  // namespace plinth::cli
