// The one call behind both engines. Kept apart from the medial engine so that
// linking the medial engine alone does not pull in the convolution engine.
#include "alphadecomp/bridges.hpp"
#include "alphadecomp/limits.hpp"
#include "medial/proxy.hpp"

namespace alphadecomp {

std::vector<AlphaBridge> bridges(const Shape& shape, double alpha, Engine engine) {
  check_alpha_value(alpha, "alpha");
  if (engine == Engine::Convolution) return convolution_bridges(shape, alpha);
  return bridges(*medial_axis(shape), alpha);
}

std::vector<std::vector<AlphaBridge>> medial_bridges(const Shape& shape, const std::vector<double>& alphas) {
  if (auto reduced = medial::proxy_bridges(shape, alphas)) return std::move(*reduced);
  const MedialAxisPtr axis = medial_axis(shape);
  std::vector<std::vector<AlphaBridge>> out;
  out.reserve(alphas.size());
  std::uint64_t kept = 0;
  for (double a : alphas) {
    out.push_back(bridges(*axis, a));
    kept += out.back().size();
    check_bridge_count(kept, alphas.size());
  }
  return out;
}

}  // namespace alphadecomp
