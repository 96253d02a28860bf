// Built-in sample shapes (alphadecomp::tools), made by code so that demos and tests need no data files.
#pragma once
#include <string>
#include <vector>

#include "alphadecomp/types.hpp"

namespace alphadecomp {

struct DemoShape {
  std::string name;
  std::string description;
  Polygon polygon;  // simple, outer CCW and holes CW; about 100 units across; not yet normalised
};

// All samples, in a fixed order: elbow, ring, holes, comb, star, animal,
// spiral, bottle, convex, plus, dumbbell. Same result on every call.
std::vector<DemoShape> demo_shapes();

// The sample called `name`; throws InputError listing the known names otherwise.
DemoShape demo_shape(const std::string& name);

std::vector<std::string> demo_shape_names();

// A self-contained HTML page showing every sample with its vertex, hole and
// reflex-vertex counts.
std::string demo_shapes_page();

}  // namespace alphadecomp
