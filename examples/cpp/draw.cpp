// Draws the decomposition of the built-in elbow as SVG on stdout: the
// pictures and demo shapes of alphadecomp::tools, on top of the pipeline.
#include <alphadecomp/alphadecomp.hpp>
#include <alphadecomp/demo.hpp>
#include <alphadecomp/draw.hpp>

#include <iostream>

int main() {
  const alphadecomp::Options options;
  const alphadecomp::Shape shape = alphadecomp::normalize(alphadecomp::demo_shape("elbow").polygon);
  const alphadecomp::Result r = alphadecomp::decompose(shape, options);
  std::cout << alphadecomp::decomposition_svg(shape, r.features, r.decomposition, options.decompose.tau) << "\n";
  return 0;
}
