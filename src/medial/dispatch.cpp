// The one call behind both engines. Kept apart from the medial engine so that
// linking the medial engine alone does not pull in the convolution engine.
#include "alphadecomp/bridges.hpp"
#include "alphadecomp/limits.hpp"

namespace alphadecomp {

std::vector<AlphaBridge> bridges(const Shape& shape, double alpha, Engine engine) {
  check_alpha_value(alpha, "alpha");
  if (engine == Engine::Convolution) return convolution_bridges(shape, alpha);
  return bridges(*medial_axis(shape), alpha);
}

}  // namespace alphadecomp
