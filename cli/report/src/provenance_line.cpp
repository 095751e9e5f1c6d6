#include "plinth/report/provenance_line.hpp"

#include "plinth/spec/provenance.hpp"

namespace plinth::report {

std::string provenance_line(const std::string& spec_file) {
  const cli::Provenance p = cli::run_provenance();
  std::string line = "plinth " + p.plinth_version + " (commit " + p.plinth_commit + "), " + p.date;
  if (!spec_file.empty()) line += "; spec " + spec_file;
  return line;
}

}  // namespace plinth::report
