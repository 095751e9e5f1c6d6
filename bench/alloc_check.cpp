// Allocation check (also the ctest test bench.alloc_check): simulate() with no histories and no
// events requested must allocate a small, constant number of times, whatever the record length:
// nothing in the per-sample or per-step loop. A counting global operator new sees every
// allocation in this binary.
// Usage: bench_alloc_check   (exit status 1 when the check fails)
#include <atomic>
#include <cstdio>
#include <cstddef>
#include <cstdlib>
#include <new>

#include "bench_common.hpp"
#include "plinth/objects/generators.hpp"
#include "plinth/solver/simulate.hpp"

namespace {
// The one global here: a replacement operator new can only count through one.
std::atomic<long> g_allocations{0};

void* counted(std::size_t size, std::size_t align = 0) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (size == 0) size = 1;
  void* p = align > alignof(std::max_align_t) ? std::aligned_alloc(align, (size + align - 1) / align * align)
                                              : std::malloc(size);
  if (!p) throw std::bad_alloc();
  return p;
}
}  // namespace

void* operator new(std::size_t size) { return counted(size); }
void* operator new[](std::size_t size) { return counted(size); }
void* operator new(std::size_t size, std::align_val_t a) { return counted(size, static_cast<std::size_t>(a)); }
void* operator new[](std::size_t size, std::align_val_t a) { return counted(size, static_cast<std::size_t>(a)); }
void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
  try {
    return counted(size);
  } catch (...) {
    return nullptr;
  }
}
void* operator new[](std::size_t size, const std::nothrow_t&) noexcept {
  try {
    return counted(size);
  } catch (...) {
    return nullptr;
  }
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }

namespace {

using namespace plinth;

// Stationary noise, so that a longer record has proportionally more slips, impacts and steps.
GroundMotion noise(std::size_t samples, double pga_g) {
  KanaiTajimiSpec spec = bench::stationary_noise(samples, 3);
  spec.target_pga_mps2 = pga_g * kStandardGravity;
  return make_kanai_tajimi(spec);
}

long allocations_of(const RigidBody& body, const Surface& surface, const GroundMotion& motion,
                    const SimulationOptions& options, SimulationResult& result) {
  const long before = g_allocations.load();
  result = simulate(body, surface, motion, options);
  return g_allocations.load() - before;
}

}  // namespace

int main() {
  // The result struct may own a message string and a few vectors: a handful of allocations.
  // Per sample or per step even one would show as hundreds here.
  constexpr long kMaxAllocations = 4;
  struct Case {
    const char* name;
    RigidBody body;
    Surface surface;
    double pga_g;
  };
  const Case cases[] = {
      {"rest", make_body({1.0, 1.0, 10.0}), Surface{0.8, std::nullopt, std::nullopt}, 0.3},
      {"slide", make_body({1.0, 1.0, 10.0}), Surface{0.1, std::nullopt, std::nullopt}, 0.3},
      {"rock", make_body({2.0, 10.0, 10.0}), Surface{0.8, std::nullopt, std::nullopt}, 0.3},
      {"slide_rock", make_body({2.0, 5.0, 10.0}), Surface{0.42, std::nullopt, std::nullopt}, 0.8},
  };
  const SimulationOptions options;  // summary only: no histories, no events
  // simulate() validates its options first; that must not allocate when they are valid.
  const long before = g_allocations.load();
  validate(options);
  const long n_validate = g_allocations.load() - before;
  bool ok = n_validate == 0;
  std::printf("allocations inside simulate() (no histories, no events); validate(options) alone: %ld%s\n",
              n_validate, ok ? "" : " (FAIL: must be 0)");
  for (const Case& c : cases) {
    SimulationResult a, b;
    const GroundMotion short_record = noise(1000, c.pga_g), long_record = noise(100000, c.pga_g);
    const long n_short = allocations_of(c.body, c.surface, short_record, options, a);
    const long n_long = allocations_of(c.body, c.surface, long_record, options, b);
    const bool pass = n_short == n_long && n_long <= kMaxAllocations;
    ok = ok && pass;
    std::printf("  %-10s 1e3 samples: %ld, 1e5 samples: %ld  (long run: %d impacts, %d steps, slid %.1f s, "
                "rocked %.1f s, slide-rocked %.1f s, %s)  %s\n",
                c.name, n_short, n_long, b.impacts, b.tolerances.steps, b.time_in_mode.slide, b.time_in_mode.rock,
                b.time_in_mode.slide_rock, to_string(b.termination), pass ? "ok" : "FAIL");
  }
  // Events requested: they go to the result's vector, the only growth allowed.
  SimulationOptions with_events;
  with_events.record_events = true;
  SimulationResult r;
  const long n_events = allocations_of(cases[2].body, cases[2].surface, noise(100000, 0.3), with_events, r);
  std::printf("  with record_events (rock, 1e5 samples): %ld allocations for %zu events (vector growth)\n",
              n_events, r.events.size());
  std::printf(ok ? "alloc_check: passed (validate 0, equal counts, <= %ld)\n"
                 : "alloc_check: FAILED (validate must not allocate; counts must be equal and <= %ld)\n",
              kMaxAllocations);
  return ok ? 0 : 1;
}
