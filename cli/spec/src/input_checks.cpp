#include "plinth/spec/input_checks.hpp"

#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <system_error>
#include <thread>

#include "plinth/objects/number_text.hpp"
#include "plinth/optimizer/memory.hpp"
#include "plinth/spec/spec.hpp"

namespace plinth::cli {

namespace fs = std::filesystem;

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
  if (bytes >= 1e9) return number_text(bytes / 1e9, Decimals{1}) + " GB";
  return number_text(std::ceil(bytes / 1e6), Decimals{0}) + " MB";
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

}  // namespace plinth::cli
