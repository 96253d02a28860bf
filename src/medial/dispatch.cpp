// The one call behind both engines. Kept apart from the medial engine so that
// linking the medial engine alone does not pull in the convolution engine.
#include "alphadecomp/bridges.hpp"
#include "medial/proxy.hpp"

namespace alphadecomp {

std::vector<AlphaBridge> bridges(const Shape& shape, double alpha, Engine engine) {
  if (engine == Engine::Convolution) return convolution_bridges(shape, alpha);
  return bridges(*medial_axis(shape), alpha);
}

std::vector<std::vector<AlphaBridge>> medial_bridges(const Shape& shape, const std::vector<double>& alphas) {
  if (auto reduced = medial::proxy_bridges(shape, alphas)) return std::move(*reduced);
  const MedialAxisPtr axis = medial_axis(shape);
  std::vector<std::vector<AlphaBridge>> out;
  out.reserve(alphas.size());
  for (double a : alphas) out.push_back(bridges(*axis, a));
  return out;
}

}  // namespace alphadecomp
