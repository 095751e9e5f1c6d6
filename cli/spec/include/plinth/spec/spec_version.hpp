#pragma once
// The optional top-level "plinth_version" of a spec and "$schema" (an editor's hint).
#include <string_view>

#include <nlohmann/json.hpp>

#include "plinth/spec/spec_keys.hpp"

namespace plinth::cli {

// The two keys every spec kind accepts at its top level besides its own; both are
// documentation for the reader and the editor, and plinth_version is checked.
const spec_keys::Keys& spec_meta_keys();

// "plinth_version": "MAJOR.MINOR[.PATCH]", the plinth the spec was written for. A spec for a
// newer major or minor version than this binary is an error (exit 2): a newer format may
// mean something else by the same keys, and a silently different answer is worse than none;
// the patch level never changes the format. Older and equal versions are accepted (0.1 is
// the first format; CHANGELOG.md lists format changes). SpecError("plinth_version", ...) for
// a malformed value or a newer version; nothing when the key is absent.
void check_plinth_version(const nlohmann::json& spec);
// The same against a given binary version (tests).
void check_plinth_version(const nlohmann::json& spec, std::string_view binary_version);

}  // namespace plinth::cli
