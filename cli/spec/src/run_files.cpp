#include "plinth/spec/run_files.hpp"

#include <unistd.h>

#include <algorithm>
#include <cstdio>

#include <array>
#include <cerrno>
#include <atomic>
#include <csignal>
#include <cstring>
#include <system_error>
#include <memory>

#include "plinth/spec/spec.hpp"

namespace plinth::cli {

namespace fs = std::filesystem;

namespace {

// The one process-wide state of the CLI: a signal handler can reach nothing else. Fixed-size
// and lock-free so that the handler only reads plain memory and calls unlink(), both
// async-signal-safe. A command has a handful of outputs; more than kSlots at once are simply
// not cleaned up on a signal.
constexpr std::size_t kSlots = 64;
constexpr std::size_t kPathBytes = 4096;
struct Slot {
  std::atomic<int> state{0};  // 0 free, 1 being filled, 2 registered
  char path[kPathBytes] = {};
};
std::array<Slot, kSlots> g_temporaries;

extern "C" void remove_temporaries_and_reraise(int sig) {
  for (Slot& s : g_temporaries) {
    if (s.state.load() == 2) ::unlink(s.path);
  }
  std::signal(sig, SIG_DFL);
  std::raise(sig);
}

// A path, followed through symlinks, for comparing names that may not exist yet.
fs::path normal(const fs::path& p) {
  std::error_code ec;
  fs::path w = fs::weakly_canonical(fs::absolute(p, ec), ec);
  return ec ? fs::absolute(p).lexically_normal() : w;
}

bool same_file(const fs::path& a, const fs::path& b) {
  std::error_code ec;
  if (fs::exists(a, ec) && fs::exists(b, ec)) {
    const bool eq = fs::equivalent(a, b, ec);
    if (!ec) return eq;
  }
  return normal(a) == normal(b);
}

std::string quoted(const fs::path& p) {
  std::string s(1, '"');  // not "\"" + ...: gcc 12 warns falsely (-Wrestrict) on that
  s += p.string();
  s += '"';
  return s;
}

// The folder that will hold `p` must be a writable directory.
void check_writable_folder(const std::string& option, const fs::path& file, const fs::path& folder) {
  std::error_code ec;
  const fs::path dir = folder.empty() ? fs::path(".") : folder;
  const fs::file_status st = fs::status(dir, ec);
  const std::string head = option + " " + quoted(file) + ": ";
  if (!fs::exists(st)) {
    throw SpecError("", head + "its folder " + quoted(dir) + " does not exist" + (ec ? " (" + ec.message() + ")" : ""));
  }
  if (!fs::is_directory(st)) throw SpecError("", head + quoted(dir) + " is not a folder");
  if (::access(dir.c_str(), W_OK | X_OK) != 0) {
    throw SpecError("", head + "its folder " + quoted(dir) + " is not writable: " + std::strerror(errno));
  }
}

}  // namespace

void check_outputs(const std::vector<OutputFile>& outputs, const std::vector<fs::path>& inputs) {
  for (std::size_t i = 0; i < outputs.size(); ++i) {
    const auto& [option, path] = outputs[i];
    const std::string head = option + " " + quoted(path) + ": ";
    if (path.empty()) throw SpecError("", option + ": empty file name");
    for (const fs::path& in : inputs) {
      if (same_file(path, in)) {
        throw SpecError("", head + "is also an input (" + quoted(in) + "); refusing to overwrite it, name another file");
      }
    }
    for (std::size_t k = 0; k < i; ++k) {
      if (same_file(path, outputs[k].path)) {
        throw SpecError("", head + "is also given as " + outputs[k].option + "; give each output its own file");
      }
    }
    std::error_code ec;
    const fs::file_status st = fs::status(path, ec);
    if (ec && ec != std::errc::no_such_file_or_directory) throw SpecError("", head + ec.message());
    if (fs::is_directory(st)) throw SpecError("", head + "is a folder; give a file name");
    if (fs::exists(st) && !fs::is_regular_file(st)) {
      // A device or FIFO is written in place, so it only needs to be writable itself.
      if (::access(path.c_str(), W_OK) != 0) throw SpecError("", head + "is not writable: " + std::strerror(errno));
      continue;
    }
    // A new file (or one renamed over) needs a writable folder, not a writable file.
    check_writable_folder(option, path, path.parent_path());
  }
}

void check_output_folder(const std::string& option, const fs::path& dir) {
  std::error_code ec;
  if (fs::exists(dir, ec)) {
    if (!fs::is_directory(dir, ec)) throw SpecError("", option + " " + quoted(dir) + ": is not a folder");
    if (::access(dir.c_str(), W_OK | X_OK) != 0) {
      throw SpecError("", option + " " + quoted(dir) + ": is not writable: " + std::strerror(errno));
    }
    return;
  }
  fs::path ancestor = fs::absolute(dir, ec).parent_path();
  while (!ancestor.empty() && !fs::exists(ancestor, ec) && ancestor != ancestor.parent_path()) {
    ancestor = ancestor.parent_path();
  }
  check_writable_folder(option, dir, ancestor);
}

void remove_temporaries_on_signal() {
  struct sigaction action {};
  action.sa_handler = remove_temporaries_and_reraise;
  sigemptyset(&action.sa_mask);
  action.sa_flags = 0;
  for (int sig : {SIGINT, SIGTERM, SIGHUP}) {
    struct sigaction old {};
    // Keep a parent's "ignore" (nohup, a shell's background job): the user asked for it.
    if (::sigaction(sig, nullptr, &old) == 0 && old.sa_handler == SIG_IGN) continue;
    ::sigaction(sig, &action, nullptr);
  }
}

void write_files_atomically(const std::vector<std::pair<std::filesystem::path, std::string>>& files) {
  namespace fs = std::filesystem;
  // Regular files go to "<file>.tmp" and are renamed once every one is written; an existing
  // device or FIFO is written in place (renaming over /dev/null would replace the system's
  // /dev/null with a regular file) before the renames, so that its failure leaves none. So is a
  // symbolic link: renaming over /dev/stdout (-> /proc/self/fd/1) would replace the system's
  // link with a regular file and leave the file the shell redirected to empty.
  std::vector<std::unique_ptr<TemporaryFile>> temps(files.size());
  std::vector<std::size_t> in_place;
  auto write_to = [](const fs::path& target, const std::string& text) {
    errno = 0;
    std::FILE* f = std::fopen(target.c_str(), "wb");
    bool ok = f != nullptr;
    if (ok) ok = std::fwrite(text.data(), 1, text.size(), f) == text.size();
    if (f != nullptr && std::fclose(f) != 0) ok = false;
    return ok ? std::string() : std::string(errno != 0 ? std::strerror(errno) : "write error");
  };
  for (std::size_t i = 0; i < files.size(); ++i) {
    const auto& [path, text] = files[i];
    std::error_code ec;
    const fs::file_status st = fs::status(path, ec);
    if (fs::is_directory(st)) throw std::runtime_error(path.string() + ": is a folder; give a file name");
    if ((fs::exists(st) && !fs::is_regular_file(st)) || fs::is_symlink(fs::symlink_status(path, ec))) {
      in_place.push_back(i);
      continue;
    }
    fs::path tmp = path;
    tmp += ".tmp";
    temps[i] = std::make_unique<TemporaryFile>(tmp);
    if (const std::string why = write_to(tmp, text); !why.empty()) {
      throw std::runtime_error(path.string() + ": cannot write " + tmp.string() + ": " + why);
    }
  }
  for (std::size_t i : in_place) {
    if (const std::string why = write_to(files[i].first, files[i].second); !why.empty()) {
      throw std::runtime_error(files[i].first.string() + ": cannot write: " + why);
    }
  }
  for (std::size_t i = 0; i < files.size(); ++i) {
    if (!temps[i]) continue;
    std::error_code ec;
    fs::rename(temps[i]->path(), files[i].first, ec);
    if (ec) {
      throw std::runtime_error(files[i].first.string() + ": cannot rename from " + temps[i]->path().string() + ": " +
                               ec.message());
    }
    temps[i]->release();
  }
}

TemporaryFile::TemporaryFile(fs::path path) : path_(std::move(path)) {
  const std::string& s = path_.native();
  if (s.size() >= kPathBytes) return;
  for (std::size_t i = 0; i < kSlots; ++i) {
    int expected = 0;
    if (g_temporaries[i].state.compare_exchange_strong(expected, 1)) {
      std::memcpy(g_temporaries[i].path, s.c_str(), s.size() + 1);
      g_temporaries[i].state.store(2);
      slot_ = static_cast<int>(i);
      return;
    }
  }
}

TemporaryFile::~TemporaryFile() {
  if (!path_.empty()) {
    std::error_code ec;
    fs::remove(path_, ec);
  }
  release();
}

void TemporaryFile::release() {
  if (slot_ >= 0) g_temporaries[static_cast<std::size_t>(slot_)].state.store(0);
  slot_ = -1;
  path_.clear();
}

}  // namespace plinth::cli
