#include "run_files.hpp"

#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <array>
#include <cerrno>
#include <atomic>
#include <csignal>
#include <cstring>
#include <system_error>
#include <thread>

#include <nlohmann/json.hpp>

#include "plinth/objects/spec.hpp"
#include "plinth/optimizer/memory.hpp"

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

std::vector<fs::path> spec_inputs(const fs::path& spec) {
  std::vector<fs::path> out{spec};
  nlohmann::json j;
  try {
    j = read_json_file(spec);
  } catch (const std::exception&) {
    return out;
  }
  for (auto& f : spec_inputs(j, spec.parent_path().empty() ? fs::path(".") : spec.parent_path())) out.push_back(std::move(f));
  return out;
}

std::vector<fs::path> spec_inputs(const nlohmann::json& j, const fs::path& base) {
  std::vector<fs::path> out;
  // Depth-first over everything but the sweep and fragility sections, whose "path" keys are
  // field paths, not files.
  std::vector<const nlohmann::json*> todo;
  if (j.is_object()) {
    for (const auto& [key, value] : j.items()) {
      if (key != "sweep" && key != "fragility") todo.push_back(&value);
    }
  }
  while (!todo.empty()) {
    const nlohmann::json* v = todo.back();
    todo.pop_back();
    if (v->is_object()) {
      if (v->contains("path") && v->at("path").is_string()) out.push_back(base / v->at("path").get<std::string>());
      for (const auto& [key, value] : v->items()) todo.push_back(&value);
    } else if (v->is_array()) {
      for (const auto& value : *v) todo.push_back(&value);
    }
  }
  return out;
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

std::uintmax_t memory_budget_bytes() {
  const long pages = ::sysconf(_SC_PHYS_PAGES), page = ::sysconf(_SC_PAGESIZE);
  std::uintmax_t budget = pages > 0 && page > 0 ? static_cast<std::uintmax_t>(pages) * static_cast<std::uintmax_t>(page)
                                                : std::uintmax_t{8} << 30;
  struct rlimit as {};
  if (::getrlimit(RLIMIT_AS, &as) == 0 && as.rlim_cur != RLIM_INFINITY) {
    budget = std::min<std::uintmax_t>(budget, as.rlim_cur);
  }
  return budget / 4 * 3;
}

std::string bytes_text(double bytes) {
  char buf[32];
  if (bytes >= 1e9) std::snprintf(buf, sizeof buf, "%.1f GB", bytes / 1e9);
  else std::snprintf(buf, sizeof buf, "%.0f MB", std::ceil(bytes / 1e6));
  return buf;
}

void check_memory_estimate(const MemoryEstimate& estimate, const std::string& what) {
  const double budget = static_cast<double>(memory_budget_bytes());
  if (estimate.bytes > budget) {
    throw SpecError(estimate.field, what + " would need about " + bytes_text(estimate.bytes) + " of memory, more than the " +
                                        bytes_text(budget) + " this process may use; " + estimate.change);
  }
}

namespace {

// What reading one motion costs, and where it is in the spec.
struct MotionCost {
  std::string path;    // JSON path of the field that sets it ("motions[2].accel")
  double bytes = 0.0;  // its samples, and the JSON tree of inline lists
  double text = 0.0;   // a record file's text, held while it is read
};

// A sample costs its time, horizontal and vertical values and the reader's own copy of a
// value (4 doubles); an inline number's JSON tree about 35 bytes (measured, objects/src/spec.cpp).
constexpr double kSampleBytes = 32.0, kJsonNumberBytes = 35.0, kRecordCharsPerSample = 8.0;

std::string child(const std::string& path, const std::string& key) { return path.empty() ? key : path + "." + key; }

void motion_costs(const nlohmann::json& j, const std::string& path, const fs::path& base_dir, std::vector<MotionCost>& out) {
  if (j.is_array()) {
    for (std::size_t i = 0; i < j.size(); ++i) motion_costs(j[i], path + "[" + std::to_string(i) + "]", base_dir, out);
    return;
  }
  if (!j.is_object()) return;
  if (const auto p = j.find("path"); p != j.end() && p->is_string()) {  // a record file (also a site's records)
    std::error_code ec;
    const fs::path file = fs::path(p->get<std::string>()).is_absolute() ? fs::path(p->get<std::string>())
                                                                         : base_dir / p->get<std::string>();
    const std::uintmax_t size = fs::is_regular_file(file, ec) ? fs::file_size(file, ec) : 0;
    if (!ec && size > 0) {
      const double chars = static_cast<double>(size);
      out.push_back({child(path, "path"), chars / kRecordCharsPerSample * kSampleBytes, chars});
    }
    return;
  }
  double entries = 0;
  std::string longest;
  for (const char* key : {"accel", "accel_v", "time"}) {
    if (const auto l = j.find(key); l != j.end() && l->is_array()) {
      entries += static_cast<double>(l->size());
      if (longest.empty()) longest = key;
    }
  }
  if (entries > 0) {
    out.push_back({child(path, longest), entries * (kJsonNumberBytes + kSampleBytes), 0.0});
    return;
  }
  const auto duration = j.find("duration"), dt = j.find("dt");
  if (duration != j.end() && dt != j.end() && duration->is_number() && dt->is_number() && dt->get<double>() > 0) {
    const double samples = duration->get<double>() / dt->get<double>();
    if (std::isfinite(samples) && samples > 0) out.push_back({child(path, "dt"), samples * kSampleBytes, 0.0});
    return;
  }
  for (const auto& [key, value] : j.items()) motion_costs(value, child(path, key), base_dir, out);
}

}  // namespace

MemoryEstimate motion_reading_memory(const nlohmann::json& spec, const fs::path& base_dir) {
  std::vector<MotionCost> costs;
  std::string list;
  for (const char* key : {"motion", "motions"}) {
    if (spec.is_object() && spec.contains(key)) {
      motion_costs(spec.at(key), key, base_dir, costs);
      list = key;
    }
  }
  MemoryEstimate e;
  e.field = list;
  double text = 0.0;
  const MotionCost* largest = nullptr;
  for (const MotionCost& c : costs) {
    e.bytes += c.bytes;
    text = std::max(text, c.text);  // records are read one after the other
    if (!largest || c.bytes > largest->bytes) largest = &c;
  }
  e.bytes += text;
  if (largest && largest->bytes > 0.5 * e.bytes) e.field = largest->path;
  e.change = costs.size() > 1 ? "give fewer or shorter motions (or a coarser dt)" : "give a shorter motion (or a coarser dt)";
  return e;
}

void check_motion_reading_memory(const nlohmann::json& spec, const fs::path& base_dir) {
  const MemoryEstimate e = motion_reading_memory(spec, base_dir);
  if (e.bytes > 0) check_memory_estimate(e, "reading the motions");
}

unsigned hardware_threads() { return std::max(1u, std::thread::hardware_concurrency()); }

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
