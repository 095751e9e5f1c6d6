#include "plinth/runs/transport.hpp"

#include <cstdlib>

namespace plinth {

void LocalTransport::abort(int code) const { std::exit(code); }

}  // namespace plinth
