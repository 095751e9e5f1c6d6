// Process start-up: `plinth --version` and `plinth simulate` on a small spec against /bin/true,
// interleaved round by round so that the machine's load falls on all of them alike. Prints the
// median wall and CPU time of each and its excess over /bin/true (the target: simulate within
// 3 ms of /bin/true), and writes startup.csv to the results folder.
//
//   bench_startup [RESULTS_DIR] [--plinth PATH] [--rounds N]
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include <fcntl.h>
#include <time.h>
#include <unistd.h>

extern char** environ;

namespace {

namespace fs = std::filesystem;

struct Sample {
  double wall_ms = 0;
  double cpu_ms = 0;  // user + system of the child
};

// One run with stdout and stderr to /dev/null.
Sample run(const std::vector<std::string>& argv) {
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
  timespec t0{}, t1{};
  clock_gettime(CLOCK_MONOTONIC, &t0);
  pid_t pid = 0;
  if (posix_spawn(&pid, args[0], &actions, nullptr, args.data(), environ) != 0) {
    throw std::runtime_error("cannot run " + argv[0] + ": " + std::strerror(errno));
  }
  int status = 0;
  rusage usage{};
  wait4(pid, &status, 0, &usage);
  clock_gettime(CLOCK_MONOTONIC, &t1);
  posix_spawn_file_actions_destroy(&actions);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) throw std::runtime_error(argv[0] + " " + argv.back() + " failed");
  auto ms = [](const timeval& t) { return t.tv_sec * 1e3 + t.tv_usec * 1e-3; };
  return {(t1.tv_sec - t0.tv_sec) * 1e3 + (t1.tv_nsec - t0.tv_nsec) * 1e-6, ms(usage.ru_utime) + ms(usage.ru_stime)};
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

}  // namespace

int main(int argc, char** argv) {
  fs::path results = "bench/results";
  fs::path plinth = fs::path(argv[0]).parent_path() / "../cli/plinth";
  int rounds = 200;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--plinth" && i + 1 < argc) plinth = argv[++i];
    else if (a == "--rounds" && i + 1 < argc) rounds = std::max(1, std::atoi(argv[++i]));
    else results = a;
  }
  fs::create_directories(results);
  // A small spec: a stocky block sliding under one sine (a few hundred steps of work).
  const fs::path spec = results / "startup_spec.json";
  std::ofstream(spec) << R"({"object": {"shape": "block", "width": 0.4, "height": 1.0, "mass": 50},
 "surface": {"mu_s": 0.2},
 "motion": {"type": "one_sine", "amplitude": 0.3, "units": "g", "frequency": 2.0, "total": 2.0}})";
  const std::string p = fs::weakly_canonical(plinth).string();
  const std::array<std::pair<const char*, std::vector<std::string>>, 3> commands{{
      {"/bin/true", {"/bin/true"}},
      {"plinth --version", {p, "--version"}},
      {"plinth simulate (small spec)", {p, "simulate", spec.string()}},
  }};
  std::array<std::vector<double>, 3> wall, cpu;
  for (int r = 0; r < rounds + 5; ++r) {
    for (std::size_t c = 0; c < commands.size(); ++c) {
      const Sample s = run(commands[c].second);
      if (r < 5) continue;  // warm the page cache first
      wall[c].push_back(s.wall_ms);
      cpu[c].push_back(s.cpu_ms);
    }
  }
  std::ofstream csv(results / "startup.csv");
  csv << "command,median_wall_ms,median_cpu_ms,wall_over_true_ms,cpu_over_true_ms\n";
  std::printf("start-up, median of %d interleaved rounds (%s)\n", rounds, p.c_str());
  std::printf("%-30s %10s %10s %14s %14s\n", "command", "wall ms", "cpu ms", "wall - true", "cpu - true");
  const double w0 = median(wall[0]), c0 = median(cpu[0]);
  for (std::size_t c = 0; c < commands.size(); ++c) {
    const double w = median(wall[c]), u = median(cpu[c]);
    std::printf("%-30s %10.2f %10.2f %14.2f %14.2f\n", commands[c].first, w, u, w - w0, u - c0);
    csv << commands[c].first << ',' << w << ',' << u << ',' << w - w0 << ',' << u - c0 << '\n';
  }
  const double excess = median(wall[2]) - w0;
  std::printf("simulate within 3 ms of /bin/true: %s (%.2f ms)\n", excess <= 3.0 ? "met" : "not met", excess);
  return 0;
}
