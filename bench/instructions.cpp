// Instruction-count driver: one simulate() of a throughput scene (bench/throughput.cpp's
// bodies, surfaces and record), for a cache/instruction profiler rather than a timer:
//   valgrind --tool=callgrind --toggle-collect='plinth::simulate*' bench_instructions rock_robust
// counts the simulation alone (the record's generation is outside simulate()). The scenes are
// the throughput ones so that a count here and a time there describe the same run.
// Usage: bench_instructions rest|slide|rock|rock_robust
#include <cstdio>
#include <string>
#include <tuple>

#include "plinth/objects/generators.hpp"
#include "plinth/solver/simulate.hpp"

int main(int argc, char** argv) {
  using namespace plinth;
  const std::string scene = argc > 1 ? argv[1] : "rock_robust";
  // As bench/throughput.cpp: Kanai-Tajimi firm soil, 40 s at 200 Hz, PGA 0.3 g, seed 7.
  KanaiTajimiSpec spec;
  std::tie(spec.duration_s, spec.dt_s, spec.plateau_end_s, spec.decay_per_s) = std::tuple(40.0, 0.005, 20.0, 0.2);
  spec.seed = 7;
  spec.target_pga_mps2 = 0.3 * kStandardGravity;
  const GroundMotion motion = make_kanai_tajimi(spec);
  const RigidBody squat = make_body({1.0, 1.0, 100.0});
  const RigidBody slender = make_body({0.3, 1.5, 100.0});
  RigidBody body = squat;
  double mu = 0.6;
  if (scene == "slide") {
    mu = 0.15;
  } else if (scene == "rock") {
    body = slender;
    mu = 0.8;
  } else if (scene == "rock_robust") {
    body = make_body({0.4, 2.0, 100.0});
    mu = 0.8;
  } else if (scene != "rest") {
    std::fprintf(stderr, "unknown scene '%s' (rest, slide, rock, rock_robust)\n", scene.c_str());
    return 2;
  }
  const SimulationResult r = simulate(body, Surface{mu, std::nullopt, std::nullopt}, motion, {});
  std::printf("%s: %d impacts, %d steps, %d RHS evaluations, max theta/alpha %.17g, end %s\n", scene.c_str(),
              r.impacts, r.tolerances.steps, r.tolerances.rhs_evaluations, r.max_theta_over_alpha,
              to_string(r.termination));
}
