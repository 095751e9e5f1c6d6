#pragma once
// Helpers shared by the benchmark executables: results folder, timing, CSV, records.
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <time.h>

#include "plinth/objects/generators.hpp"

namespace plinth::bench {

namespace fs = std::filesystem;

// The results folder: argv[1], else bench/results next to the working directory's checkout.
inline fs::path results_dir(int argc, char** argv) {
  const fs::path dir = argc > 1 ? fs::path(argv[1]) : fs::path("bench/results");
  fs::create_directories(dir);
  return dir;
}

// The folder of real records (as tests/test_support.hpp): $PLINTH_RECORDS_DIR, the configured
// one, /work/shared/records; nullopt when none holds a MANIFEST.csv.
inline std::optional<fs::path> records_dir() {
  for (const char* c : {static_cast<const char*>(std::getenv("PLINTH_RECORDS_DIR")),
                        static_cast<const char*>(PLINTH_RECORDS_DIR), "/work/shared/records"}) {
    if (c && fs::is_regular_file(fs::path(c) / "MANIFEST.csv")) return fs::path(c);
  }
  return std::nullopt;
}

// Keeps the compiler from discarding a computed value (Google Benchmark's DoNotOptimize).
template <class T>
inline void keep(const T& value) {
  asm volatile("" : : "r,m"(value) : "memory");
}

// CPU time of the calling thread in seconds. The benchmarks measure CPU time, not wall time:
// the machine may be shared, and wall time would count the other load (the simulator is
// single-threaded, so its CPU time is what an idle core would take).
inline double thread_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

// Seconds per call of f: batches sized to last >= batch_s each, min_batches of them, the
// fastest batch (the least disturbed) divided by its size.
template <class F>
double seconds_per_call(F&& f, double batch_s = 0.02, int min_batches = 5) {
  long reps = 1;
  for (;;) {  // grow the batch until it lasts batch_s
    const double t0 = thread_cpu_seconds();
    for (long i = 0; i < reps; ++i) f();
    const double dt = thread_cpu_seconds() - t0;
    if (dt >= batch_s || reps >= (1L << 30)) break;
    reps = dt <= 0 ? reps * 10 : std::max(reps * 2, static_cast<long>(reps * 1.2 * batch_s / dt));
  }
  double best = 1e300;
  for (int b = 0; b < min_batches; ++b) {
    const double t0 = thread_cpu_seconds();
    for (long i = 0; i < reps; ++i) f();
    best = std::min(best, (thread_cpu_seconds() - t0) / reps);
  }
  return best;
}

// Max |a - b| over the common prefix of two event-time lists, +inf when one is empty and the
// other not (a missed or an invented event is an unbounded timing error).
inline double max_time_error(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.empty() != b.empty()) return INFINITY;
  double err = 0.0;
  for (std::size_t i = 0; i < std::min(a.size(), b.size()); ++i) err = std::max(err, std::abs(a[i] - b[i]));
  return err;
}

// Stationary Kanai-Tajimi noise of `samples` samples at 200 Hz, without an envelope: the same
// activity per second at any length.
inline KanaiTajimiSpec stationary_noise(std::size_t samples, std::uint64_t seed) {
  KanaiTajimiSpec spec;
  spec.enveloped = false;
  spec.dt_s = 0.005;
  spec.duration_s = (samples - 1) * spec.dt_s;
  spec.seed = seed;
  return spec;
}

class Csv {
 public:
  Csv(const fs::path& path, const std::string& header) : out_(path), path_(path) {
    if (!out_) throw std::runtime_error("cannot write " + path.string());
    out_ << header << '\n';
    out_.precision(10);
  }
  template <class... T>
  void row(const T&... values) {
    bool first = true;
    ((out_ << (first ? "" : ",") << values, first = false), ...);
    out_ << '\n';
  }
  const fs::path& path() const { return path_; }

 private:
  std::ofstream out_;
  fs::path path_;
};

}  // namespace plinth::bench
