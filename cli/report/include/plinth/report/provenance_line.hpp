#pragma once
// The footer line of every plot and report: which plinth made it, from which commit, on which
// day (plinth/spec/provenance.hpp), and from which spec.
#include <string>

namespace plinth::report {

// "plinth 0.1.0 (commit 2b8e181c2a9d), 2026-12-17" and, when given, "; spec NAME".
std::string provenance_line(const std::string& spec_file = "");

}  // namespace plinth::report
