// Grid numbering (plinth/optimizer/sweep.hpp).
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "plinth/optimizer/sweep.hpp"

namespace plinth {

std::vector<double> grid_values(double from, double to, int steps, Spacing spacing) {
  if (!sweep_ranges::kGridSteps.contains(steps)) {
    throw std::invalid_argument("steps must be in " + sweep_ranges::kGridSteps.text() + ", got " + std::to_string(steps));
  }
  if (!std::isfinite(from) || !std::isfinite(to)) throw std::invalid_argument("from and to must be finite");
  if (spacing == Spacing::Log && (from <= 0.0 || to <= 0.0)) {
    throw std::invalid_argument("log spacing needs from > 0 and to > 0");
  }
  std::vector<double> v(static_cast<std::size_t>(steps));
  for (int i = 0; i < steps; ++i) {
    const double f = steps == 1 ? 0.0 : static_cast<double>(i) / (steps - 1);
    v[i] = spacing == Spacing::Log ? std::exp(std::log(from) + f * (std::log(to) - std::log(from)))
                                   : from + f * (to - from);
  }
  v.front() = from;  // exact ends, whatever the rounding of the interpolation
  if (steps > 1) v.back() = to;
  return v;
}

std::size_t grid_size(const std::vector<std::size_t>& axis_sizes) {
  constexpr std::size_t kMax = std::size_t{1} << 53;
  std::size_t n = 1;
  for (std::size_t s : axis_sizes) {
    if (s == 0) throw std::invalid_argument("a grid axis has no values");
    if (n > kMax / s) throw std::invalid_argument("the grid has more than 2^53 points");
    n *= s;
  }
  return n;
}

std::vector<std::size_t> grid_point(std::size_t index, const std::vector<std::size_t>& axis_sizes) {
  std::vector<std::size_t> out(axis_sizes.size());
  for (std::size_t k = axis_sizes.size(); k-- > 0;) {
    out[k] = index % axis_sizes[k];
    index /= axis_sizes[k];
  }
  return out;
}

}  // namespace plinth
