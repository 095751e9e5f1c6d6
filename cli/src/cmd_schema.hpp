#pragma once
// `plinth schema [KIND]`: the JSON Schema of a spec kind (plinth/spec/schema.hpp) on stdout.
#include <string>

#include "command_line.hpp"
#include "plinth/spec/schema.hpp"

namespace plinth::cli {

struct SchemaCommand {
  std::string kind = "simulate";
};

// `plinth schema` and its argument, filling cmd when parsed.
inline CLI::App* add_schema_command(CLI::App& app, SchemaCommand& cmd) {
  CLI::App* c = app.add_subcommand("schema", "Print the JSON Schema (draft 2020-12) of a spec kind, for editors");
  c->add_option("kind", cmd.kind, "Spec kind (default simulate)")->check(CLI::IsMember(schema_kinds()));
  return c;
}

// Prints the schema on stdout (redirect it to a file for an editor).
int run_schema(const SchemaCommand& cmd);

}  // namespace plinth::cli
