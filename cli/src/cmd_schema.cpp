#include "cmd_schema.hpp"

#include <iostream>

namespace plinth::cli {

int run_schema(const SchemaCommand& cmd) {
  std::cout << spec_schema(cmd.kind).dump(2) << "\n" << std::flush;
  return 0;
}

}  // namespace plinth::cli
