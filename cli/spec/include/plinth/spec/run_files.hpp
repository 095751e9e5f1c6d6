#pragma once
// The files a command reads and writes, checked before any run starts (an hour-long sweep must
// not end in "cannot write"), and temporaries that do not outlive a SIGINT or SIGTERM.

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

// The spec's own checks before a run (its input files, the memory its runs need).
#include "plinth/spec/input_checks.hpp"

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

// A folder the command will create if needed (--plots): it must be a directory if it exists,
// and its nearest existing ancestor must be a writable directory.
void check_output_folder(const std::string& option, const std::filesystem::path& dir);

// Writes all files or none: each goes to "<file>.tmp" first and is renamed only when every
// one was written (check_outputs, before the run, rules out the failures of a later rename).
// An existing device or FIFO is written in place, before the renames. The temporaries are removed on
// failure and on SIGINT/SIGTERM (run_files.hpp). Throws std::runtime_error naming the file
// and the reason on failure.
void write_files_atomically(const std::vector<std::pair<std::filesystem::path, std::string>>& files);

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
