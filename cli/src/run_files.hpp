#pragma once
// The files a command reads and writes, checked before any run starts (an hour-long sweep must
// not end in "cannot write"), and temporaries that do not outlive a SIGINT or SIGTERM.

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace plinth {
struct MemoryEstimate;  // plinth/optimizer/memory.hpp
}  // namespace plinth

namespace plinth::cli {

// An output of a command, named by the option that gave it ("--out", "--histories").
struct OutputFile {
  std::string option;
  std::filesystem::path path;
};

// Refuses (SpecError, exit 2, message starting with the option): an output that is one of
// `inputs` (the same file, however named), an output given twice, an output that is a
// directory, and an output whose folder is missing or not writable. An existing device or
// FIFO is accepted: write_files_atomically writes it directly instead of replacing it.
void check_outputs(const std::vector<OutputFile>& outputs, const std::vector<std::filesystem::path>& inputs);

// The spec and the files it reads (every "path" of its motions and measurements, resolved
// against the spec's folder), for check_outputs: --out naming the record is refused too. A
// spec that cannot be read gives just itself (loading it reports the error).
std::vector<std::filesystem::path> spec_inputs(const std::filesystem::path& spec);
// The files a parsed spec reads (without the spec itself), resolved against `base_dir`.
std::vector<std::filesystem::path> spec_inputs(const nlohmann::json& spec, const std::filesystem::path& base_dir);

// A folder the command will create if needed (--plots): it must be a directory if it exists,
// and its nearest existing ancestor must be a writable directory.
void check_output_folder(const std::string& option, const std::filesystem::path& dir);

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

// Installs the SIGINT/SIGTERM handler that removes the temporaries of write_files_atomically
// and then ends the process with the signal's default action. Once, from main.
void remove_temporaries_on_signal();

// The registry the handler reads (one per process, since a signal handler can see nothing
// else); write_files_atomically registers each "<file>.tmp" while it exists.
class TemporaryFile {
 public:
  explicit TemporaryFile(std::filesystem::path path);
  ~TemporaryFile();  // removes the file unless released
  TemporaryFile(const TemporaryFile&) = delete;
  TemporaryFile& operator=(const TemporaryFile&) = delete;
  const std::filesystem::path& path() const { return path_; }
  void release();  // renamed into place: nothing left to remove

 private:
  std::filesystem::path path_;
  int slot_ = -1;
};

}  // namespace plinth::cli
