// Python bindings: `import alphadecomp`. Rings cross the boundary as N x 2
// numpy arrays of float64; everything else is plain Python data (tuples,
// lists, dicts) or small read-only result objects that keep the normalised
// shape they were computed on, so that their boundary and vertex indices
// stay meaningful.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "alphadecomp/alphadecomp.hpp"
#include "alphadecomp/demo.hpp"
#include "alphadecomp/svg.hpp"

namespace py = pybind11;
using namespace alphadecomp;

namespace {

// ---------------------------------------------------------------- errors

// Owned by the module for the life of the interpreter.
PyObject* g_input_error = nullptr;
PyObject* g_geometry_error = nullptr;

// The exception carries what the CLI prints (e.what()) plus the structured
// place, so scripts need not parse the message.
void raise_with_attributes(PyObject* type, const char* what, const py::dict& attributes) {
  py::object instance = py::reinterpret_borrow<py::object>(type)(what);
  for (const auto& item : attributes) instance.attr(item.first) = item.second;
  PyErr_SetObject(type, instance.ptr());
}

void translate_errors(std::exception_ptr p) {
  try {
    if (p) std::rethrow_exception(p);
  } catch (const InputError& e) {
    py::dict a;
    a["file"] = e.file();
    a["line"] = e.line();
    a["vertex"] = e.vertex();
    a["message"] = e.message();
    raise_with_attributes(g_input_error, e.what(), a);
  } catch (const GeometryError& e) {
    py::dict a;
    a["boundary"] = e.boundary();
    a["vertex"] = e.vertex();
    raise_with_attributes(g_geometry_error, e.what(), a);
  }
}

// ---------------------------------------------------------------- conversions

using Coordinates = py::array_t<double, py::array::c_style | py::array::forcecast>;

std::string shape_text(const py::array& a) {
  std::string s = "(";
  for (py::ssize_t i = 0; i < a.ndim(); ++i) s += (i ? ", " : "") + std::to_string(a.shape(i));
  return s + (a.ndim() == 1 ? ",)" : ")");
}

Ring ring_from(const py::handle& obj, const std::string& what) {
  Coordinates a;
  try {
    a = py::cast<Coordinates>(obj);
  } catch (const py::cast_error&) {
    throw InputError(what + ": expected an N x 2 array of coordinates");
  } catch (const py::error_already_set&) {
    throw InputError(what + ": expected an N x 2 array of coordinates");
  }
  if (a.ndim() != 2 || a.shape(1) != 2) {
    throw InputError(what + ": expected an N x 2 array of coordinates, got shape " + shape_text(a));
  }
  Ring r(static_cast<std::size_t>(a.shape(0)));
  const auto v = a.unchecked<2>();
  for (py::ssize_t i = 0; i < a.shape(0); ++i) r[static_cast<std::size_t>(i)] = {v(i, 0), v(i, 1)};
  return r;
}

Polygon polygon_from(const py::handle& outer, const py::handle& holes) {
  Polygon p;
  p.outer = ring_from(outer, "outer");
  if (holes.is_none()) return p;
  if (py::isinstance<py::array>(holes) || !py::isinstance<py::iterable>(holes)) {
    throw InputError("holes: expected a list of N x 2 arrays");
  }
  int k = 0;
  for (const py::handle h : holes) p.holes.push_back(ring_from(h, "holes[" + std::to_string(k++) + "]"));
  return p;
}

py::array_t<double> ring_to(const Ring& r) {
  py::array_t<double> a({static_cast<py::ssize_t>(r.size()), py::ssize_t{2}});
  auto v = a.mutable_unchecked<2>();
  for (std::size_t i = 0; i < r.size(); ++i) {
    v(static_cast<py::ssize_t>(i), 0) = r[i].x;
    v(static_cast<py::ssize_t>(i), 1) = r[i].y;
  }
  return a;
}

py::list holes_to(const Polygon& p) {
  py::list holes;
  for (const Ring& h : p.holes) holes.append(ring_to(h));
  return holes;
}

py::tuple polygon_to(const Polygon& p) { return py::make_tuple(ring_to(p.outer), holes_to(p)); }

py::list polygons_to(const std::vector<Polygon>& ps) {
  py::list out;
  for (const Polygon& p : ps) out.append(polygon_to(p));
  return out;
}

py::tuple point_to(Point p) { return py::make_tuple(p.x, p.y); }
py::tuple vertex_to(VertexRef v) { return py::make_tuple(v.boundary, v.index); }

// `outer` is either a Shape from normalize() (then holes must be empty) or
// the outer ring, normalised here.
Shape shape_from(const py::object& outer, const py::object& holes) {
  if (py::isinstance<Shape>(outer)) {
    if (!holes.is_none() && py::len(holes) != 0) throw InputError("holes: must be empty when outer is a Shape");
    return outer.cast<Shape>();
  }
  const Polygon p = polygon_from(outer, holes);
  py::gil_scoped_release unlocked;
  return normalize(p);
}

// ---------------------------------------------------------------- option names

Engine engine_from(const std::string& name) {
  if (name == "medial") return Engine::Medial;
  if (name == "convolution") return Engine::Convolution;
  throw InputError("engine: '" + name + "' is not one of medial, convolution");
}

const char* engine_name(Engine e) { return e == Engine::Medial ? "medial" : "convolution"; }

Solver solver_from(const std::string& name) {
  if (name == "dp") return Solver::DynamicProgram;
  if (name == "exact") return Solver::Exact;
  throw InputError("solver: '" + name + "' is not one of dp, exact");
}

Method method_from(const std::string& name) {
  if (name == "alpha") return Method::Alpha;
  if (name == "acd") return Method::Acd;
  throw InputError("method: '" + name + "' is not one of alpha, acd");
}

double finite_number(const py::handle& obj, const std::string& what) {
  double v = 0;
  try {
    v = py::cast<double>(obj);
  } catch (const py::cast_error&) {
    throw InputError(what + ": expected a number");
  }
  return v;
}

// alpha: one number (a single sample) or (min, max) sampled geometrically in
// `steps` samples (0: continuous). `alphas`, when given, lists the samples
// explicitly and overrides both. None leaves `base`'s value; a range or steps
// given replace base's explicit samples.
FeatureOptions feature_options(FeatureOptions o, const py::object& alpha, const py::object& steps,
                               const py::object& alphas, const py::object& engine) {
  if (!engine.is_none()) o.engine = engine_from(engine.cast<std::string>());
  if (!steps.is_none()) {
    o.alpha_steps = py::cast<int>(steps);
    o.alphas.clear();
  }
  if (!alphas.is_none()) {
    o.alphas.clear();
    for (const py::handle a : alphas) o.alphas.push_back(finite_number(a, "alphas"));
    if (o.alphas.empty()) throw InputError("alphas: expected at least one sample");
  } else if (alpha.is_none()) {
  } else if (py::isinstance<py::float_>(alpha) || py::isinstance<py::int_>(alpha)) {
    o.alphas = {alpha.cast<double>()};
  } else {
    if (!py::isinstance<py::sequence>(alpha) || py::len(alpha) != 2) {
      throw InputError("alpha: expected a number or a (min, max) pair");
    }
    const auto range = alpha.cast<py::sequence>();
    o.alpha_min = finite_number(range[0], "alpha");
    o.alpha_max = finite_number(range[1], "alpha");
    o.alphas.clear();
  }
  // Fails here, before any geometry, with the library's own message.
  alpha_samples(o);
  return o;
}

void require_tau(double tau) {
  if (!std::isfinite(tau) || tau < 0) throw InputError("tau: must be a finite number >= 0");
}

// ---------------------------------------------------------------- results

struct PyDecomposition {
  Shape shape;
  Options options;
  Result result;
};

struct PyFeatures {
  Shape shape;
  FeatureOptions options;
  double tau = 0.05;
  FeatureSet features;
};

struct PyBridges {
  Shape shape;
  double alpha = 0;
  Engine engine = Engine::Medial;
  std::vector<AlphaBridge> bridges;
};

ReportOptions report_options(int indent, bool timing) {
  ReportOptions r;
  r.indent = indent;
  r.timing = timing;
  return r;
}

double method_tau(const Options& o) { return o.method == Method::Acd ? o.acd.tau : o.decompose.tau; }

py::dict timings_to(const Timings& t) {
  py::dict d;
  d["sources"] = t.sources;
  d["bridges_pockets"] = t.bridges_pockets;
  d["cuts"] = t.cuts;
  d["total"] = t.total;
  return d;
}

py::dict stats_to(const Decomposition& d) {
  const CutStats& s = d.stats;
  py::dict out;
  out["components"] = d.components.size();
  out["candidates"] = s.candidates;
  out["improper"] = s.improper;
  out["rejected"] = s.rejected;
  out["cut_sets"] = s.cut_sets;
  out["conflicts"] = s.conflicts;
  out["unresolved"] = s.unresolved;
  out["repaired"] = s.repaired;
  out["steiner"] = s.steiner;
  out["backups"] = s.backups;
  out["objective"] = s.objective;
  return out;
}

py::array_t<double> segments_to(const std::vector<Cut>& cuts) {
  py::array_t<double> a({static_cast<py::ssize_t>(cuts.size()), py::ssize_t{2}, py::ssize_t{2}});
  auto v = a.mutable_unchecked<3>();
  for (std::size_t i = 0; i < cuts.size(); ++i) {
    const auto k = static_cast<py::ssize_t>(i);
    v(k, 0, 0) = cuts[i].a.x;
    v(k, 0, 1) = cuts[i].a.y;
    v(k, 1, 0) = cuts[i].b.x;
    v(k, 1, 1) = cuts[i].b.y;
  }
  return a;
}

std::vector<Feature> intolerable(const FeatureSet& fs, double tau) {
  std::vector<Feature> out;
  for (const Feature& f : fs.features) {
    if (f.concavity > tau) out.push_back(f);
  }
  return out;
}

// ---------------------------------------------------------------- entry points

// The preset's options, then every argument that is not None over them.
PyDecomposition run_decompose(const py::object& outer, const py::object& holes, const py::object& alpha,
                              const py::object& tau, const py::object& method, const py::object& steps,
                              const py::object& solver, const py::object& engine, const py::object& alphas,
                              const py::object& max_cuts, const py::object& acd_measure, const std::string& preset) {
  PyDecomposition d;
  d.options = preset_options(parse_preset(preset));
  if (!method.is_none()) d.options.method = method_from(method.cast<std::string>());
  d.options.features = feature_options(d.options.features, alpha, steps, alphas, engine);
  if (!tau.is_none()) {
    const double t = finite_number(tau, "tau");
    require_tau(t);
    d.options.decompose.tau = d.options.acd.tau = t;
  }
  if (!solver.is_none()) d.options.decompose.solver = solver_from(solver.cast<std::string>());
  if (!max_cuts.is_none()) d.options.decompose.max_cuts = py::cast<int>(max_cuts);
  if (!acd_measure.is_none()) d.options.acd.measure = acd_measure_from_name(acd_measure.cast<std::string>());
  d.shape = shape_from(outer, holes);
  py::gil_scoped_release unlocked;
  d.result = decompose(d.shape, d.options);
  return d;
}

PyFeatures run_features(const py::object& outer, const py::object& holes, const py::object& alpha,
                        const py::object& steps, double tau, const std::string& engine, const py::object& alphas) {
  PyFeatures f;
  require_tau(tau);
  f.tau = tau;
  f.options = feature_options(FeatureOptions{}, alpha, steps, alphas, py::str(engine));
  f.shape = shape_from(outer, holes);
  py::gil_scoped_release unlocked;
  f.features = features(f.shape, f.options);
  return f;
}

PyBridges run_bridges(const py::object& outer, const py::object& holes, double alpha, const std::string& engine) {
  PyBridges b;
  b.engine = engine_from(engine);
  if (!std::isfinite(alpha) || alpha <= 0) throw InputError("alpha: must be a finite number > 0");
  b.alpha = alpha;
  b.shape = shape_from(outer, holes);
  py::gil_scoped_release unlocked;
  b.bridges = bridges(b.shape, alpha, b.engine);
  return b;
}

py::list run_load(const py::object& path, const py::object& format, bool invert, std::size_t max_vertices) {
  const auto file = py::module_::import("os").attr("fspath")(path).cast<std::string>();
  LoadOptions o;
  if (!format.is_none()) o.format = format_from_name(format.cast<std::string>());
  o.invert = invert;
  o.max_vertices = max_vertices;
  PolygonSet polygons;
  {
    py::gil_scoped_release unlocked;
    polygons = load(file, o);
  }
  return polygons_to(polygons);
}

// ---------------------------------------------------------------- bindings

void bind_shape(py::module_& m) {
  py::class_<Shape>(m, "Shape",
                    "A normalised polygon: outer CCW, holes CW, every vertex on the integer grid. "
                    "Boundary k is the outer ring for k == 0 and holes[k-1] otherwise.")
      .def_property_readonly("outer", [](const Shape& s) { return ring_to(s.polygon.outer); })
      .def_property_readonly("holes", [](const Shape& s) { return holes_to(s.polygon); })
      .def_property_readonly("polygon", [](const Shape& s) { return polygon_to(s.polygon); },
                             "(outer, holes)")
      .def_property_readonly("diameter", [](const Shape& s) { return s.diameter; },
                             "D, the diameter of the minimum enclosing circle: the unit of alpha and tau")
      .def_property_readonly("mec", [](const Shape& s) { return py::make_tuple(point_to(s.mec.center), s.mec.radius); },
                             "((x, y), radius) of the minimum enclosing circle")
      .def_property_readonly("vertex_count", [](const Shape& s) { return s.polygon.vertex_count(); })
      .def_property_readonly("area", [](const Shape& s) { return area(s.polygon); })
      .def_property_readonly("reflex_vertices", [](const Shape& s) { return reflex_vertex_count(s.polygon); })
      .def("boundary", [](const Shape& s, std::size_t k) {
            if (k >= s.polygon.boundary_count()) throw py::index_error("boundary index out of range");
            return ring_to(s.polygon.boundary(k));
          }, py::arg("k"))
      .def("svg", [](const Shape& s, double width) { return polygon_svg(s.polygon, width); }, py::arg("width") = 480.0)
      .def("__repr__", [](const Shape& s) {
        return "<alphadecomp.Shape vertices=" + std::to_string(s.polygon.vertex_count()) +
               " holes=" + std::to_string(s.polygon.holes.size()) + " diameter=" + py::repr(py::float_(s.diameter)).cast<std::string>() + ">";
      });
}

void bind_parts(py::module_& m) {
  py::class_<Cut>(m, "Cut", "A diagonal of P between two of its vertices.")
      .def_property_readonly("from_vertex", [](const Cut& c) { return vertex_to(c.from); }, "(boundary, index)")
      .def_property_readonly("to_vertex", [](const Cut& c) { return vertex_to(c.to); }, "(boundary, index)")
      .def_property_readonly("a", [](const Cut& c) { return point_to(c.a); })
      .def_property_readonly("b", [](const Cut& c) { return point_to(c.b); })
      .def_readonly("score", &Cut::score, "Eq. 3: summed concavity over length, in units of D")
      .def("__repr__", [](const Cut& c) {
        return "<alphadecomp.Cut " + py::repr(vertex_to(c.from)).cast<std::string>() + " -> " +
               py::repr(vertex_to(c.to)).cast<std::string>() + ">";
      });

  py::class_<Feature>(m, "PocketMinimum", "A pocket minimum tracked across the alpha samples.")
      .def_property_readonly("vertex", [](const Feature& f) { return vertex_to(f.vertex); }, "(boundary, index)")
      .def_property_readonly("point", [](const Feature& f) { return point_to(f.point); })
      .def_readonly("concavity", &Feature::concavity, "fraction of D")
      .def_readonly("alpha_birth", &Feature::alpha_birth)
      .def_readonly("alpha_death", &Feature::alpha_death, "inf for a survivor")
      .def_readonly("parent", &Feature::parent, "index of the feature that absorbed it, or -1")
      .def_property_readonly("survives", &Feature::survives)
      .def("__repr__", [](const Feature& f) {
        return "<alphadecomp.PocketMinimum " + py::repr(vertex_to(f.vertex)).cast<std::string>() +
               " concavity=" + py::repr(py::float_(f.concavity)).cast<std::string>() + ">";
      });

  py::class_<Source>(m, "Source", "One side of a bridge's source pair: a vertex or an edge of P.")
      .def_property_readonly("kind", [](const Source& s) { return s.kind == Source::Kind::Vertex ? "vertex" : "edge"; })
      .def_readonly("boundary", &Source::boundary)
      .def_readonly("index", &Source::index)
      .def("__repr__", [](const Source& s) {
        return std::string("<alphadecomp.Source ") + (s.kind == Source::Kind::Vertex ? "vertex " : "edge ") +
               std::to_string(s.boundary) + ":" + std::to_string(s.index) + ">";
      });

  py::class_<AlphaBridge>(m, "Bridge", "An alpha-bridge (Section 4.2) with its pocket.")
      .def_property_readonly("center", [](const AlphaBridge& b) { return point_to(b.center); })
      .def_property_readonly("a", [](const AlphaBridge& b) { return point_to(b.a); })
      .def_property_readonly("b", [](const AlphaBridge& b) { return point_to(b.b); })
      .def_readonly("source_a", &AlphaBridge::source_a)
      .def_readonly("source_b", &AlphaBridge::source_b)
      .def_property_readonly("pocket", [](const AlphaBridge& b) {
            return py::make_tuple(b.pocket.boundary, b.pocket.first, b.pocket.last);
          }, "(boundary, first, last): the pocket's vertices, wrapping around")
      .def("__repr__", [](const AlphaBridge& b) {
        return "<alphadecomp.Bridge pocket=(" + std::to_string(b.pocket.boundary) + ", " +
               std::to_string(b.pocket.first) + ", " + std::to_string(b.pocket.last) + ")>";
      });
}

void bind_results(py::module_& m) {
  py::class_<PyDecomposition>(m, "Decomposition", "What decompose() returns.")
      .def_readonly("shape", &PyDecomposition::shape, "the normalised input; indices refer to it")
      .def_property_readonly("components", [](const PyDecomposition& d) {
            return polygons_to(d.result.decomposition.components);
          }, "list of (outer, holes), outer an N x 2 array, holes a list of such arrays")
      .def_property_readonly("cuts", [](const PyDecomposition& d) { return d.result.decomposition.cuts; })
      .def_property_readonly("refined", [](const PyDecomposition& d) -> py::object {
            const Polygon& r = d.result.decomposition.refined;
            if (r.outer.empty()) return py::none();
            return polygon_to(r);
          }, "None, or P with the Steiner points of the cuts inserted: then the cuts' vertex indices refer to it")
      .def_property_readonly("cut_segments", [](const PyDecomposition& d) {
            return segments_to(d.result.decomposition.cuts);
          }, "the cuts as a K x 2 x 2 array")
      .def_property_readonly("pocket_minima", [](const PyDecomposition& d) { return d.result.features.features; },
                             "empty for method='acd'")
      .def_property_readonly("intolerable_minima", [](const PyDecomposition& d) {
            return intolerable(d.result.features, method_tau(d.options));
          }, "pocket minima with concavity > tau")
      .def_property_readonly("alphas", [](const PyDecomposition& d) { return d.result.features.alphas; })
      .def_property_readonly("timings", [](const PyDecomposition& d) { return timings_to(d.result.timing); },
                             "wall-clock ms of the stages of the paper's Table 1")
      .def_property_readonly("stats", [](const PyDecomposition& d) { return stats_to(d.result.decomposition); })
      .def_property_readonly("method", [](const PyDecomposition& d) {
        return d.options.method == Method::Acd ? "acd" : "alpha";
      })
      .def_property_readonly("tau", [](const PyDecomposition& d) { return method_tau(d.options); })
      .def_property_readonly("preset", [](const PyDecomposition& d) { return to_string(d.options.preset); },
                             "the preset the options started from: 'paper' or 'natural'")
      .def("json", [](const PyDecomposition& d, const std::string& input, int indent, bool timing) {
            return decomposition_json(input, d.shape, d.result.features, d.options, d.result.decomposition,
                                      d.result.timing, report_options(indent, timing));
          }, py::arg("input") = "", py::arg("indent") = 2, py::arg("timing") = true,
          "the CLI's decompose report; indent=-1 writes one line")
      .def("svg", [](const PyDecomposition& d, double width) {
            return decomposition_svg(d.shape, d.result.features, d.result.decomposition, method_tau(d.options), width);
          }, py::arg("width") = 520.0)
      .def("check", [](const PyDecomposition& d) {
            py::gil_scoped_release unlocked;
            return d.options.method == Method::Acd ? check_acd(d.shape, d.result.decomposition, d.options.acd)
                                                   : check(d.shape, d.result.features, d.result.decomposition,
                                                           d.options.decompose);
          }, "the invariant checker of --check: '' when the decomposition is valid, else the first problem")
      .def("__len__", [](const PyDecomposition& d) { return d.result.decomposition.components.size(); })
      .def("__repr__", [](const PyDecomposition& d) {
        return "<alphadecomp.Decomposition components=" + std::to_string(d.result.decomposition.components.size()) +
               " cuts=" + std::to_string(d.result.decomposition.cuts.size()) + ">";
      });

  py::class_<PyFeatures>(m, "Features", "What features() returns.")
      .def_readonly("shape", &PyFeatures::shape)
      .def_readonly("tau", &PyFeatures::tau)
      .def_property_readonly("pocket_minima", [](const PyFeatures& f) { return f.features.features; },
                             "by concavity, descending")
      .def_property_readonly("intolerable_minima", [](const PyFeatures& f) { return intolerable(f.features, f.tau); })
      .def_property_readonly("alphas", [](const PyFeatures& f) { return f.features.alphas; })
      .def("json", [](const PyFeatures& f, const std::string& input, int indent) {
            return features_json(input, f.shape, f.features, f.options, f.tau, report_options(indent, true));
          }, py::arg("input") = "", py::arg("indent") = 2)
      .def("svg", [](const PyFeatures& f, double width) { return features_svg(f.shape, f.features, f.tau, width); },
           py::arg("width") = 520.0)
      .def("persistence_svg", [](const PyFeatures& f, double width) {
            return persistence_svg(f.features, f.tau, width);
          }, py::arg("width") = 520.0)
      .def("__len__", [](const PyFeatures& f) { return f.features.features.size(); })
      .def("__getitem__", [](const PyFeatures& f, py::ssize_t i) {
        const auto n = static_cast<py::ssize_t>(f.features.features.size());
        if (i < 0) i += n;
        if (i < 0 || i >= n) throw py::index_error("pocket minimum index out of range");
        return f.features.features[static_cast<std::size_t>(i)];
      });

  py::class_<PyBridges>(m, "Bridges", "What bridges() returns: a sequence of Bridge.")
      .def_readonly("shape", &PyBridges::shape)
      .def_readonly("alpha", &PyBridges::alpha)
      .def_property_readonly("radius", [](const PyBridges& b) { return b.alpha * b.shape.diameter / 2; })
      .def_property_readonly("engine", [](const PyBridges& b) { return engine_name(b.engine); })
      .def_readonly("bridges", &PyBridges::bridges)
      .def("json", [](const PyBridges& b, int indent) {
            return bridges_json(b.shape, b.alpha, b.engine, b.bridges, report_options(indent, true));
          }, py::arg("indent") = 2)
      .def("svg", [](const PyBridges& b, double width) { return bridges_svg(b.shape, b.alpha, b.bridges, width); },
           py::arg("width") = 520.0)
      .def("check", [](const PyBridges& b, double tol) { return check_bridges(b.shape, b.alpha, b.bridges, tol); },
           py::arg("tol") = 1e-9, "'' when every bridge circle is empty and touches P at a and b")
      .def("__len__", [](const PyBridges& b) { return b.bridges.size(); })
      .def("__getitem__", [](const PyBridges& b, py::ssize_t i) {
        const auto n = static_cast<py::ssize_t>(b.bridges.size());
        if (i < 0) i += n;
        if (i < 0 || i >= n) throw py::index_error("bridge index out of range");
        return b.bridges[static_cast<std::size_t>(i)];
      });
}

void bind_functions(py::module_& m) {
  const py::list no_holes;
  m.def("normalize", [](const py::object& outer, const py::object& holes) { return shape_from(outer, holes); },
        py::arg("outer"), py::arg("holes") = no_holes,
        "Snap to the grid, repair, orient (outer CCW, holes CW) and put every ring in canonical order.");

  m.def("decompose", &run_decompose, py::arg("outer"), py::arg("holes") = no_holes, py::arg("alpha") = py::none(),
        py::arg("tau") = py::none(), py::arg("method") = py::none(), py::arg("steps") = py::none(),
        py::arg("solver") = py::none(), py::arg("engine") = py::none(), py::arg("alphas") = py::none(),
        py::arg("max_cuts") = py::none(), py::arg("acd_measure") = py::none(),
        py::arg("preset") = to_string(kDefaultPreset),
        "The alpha-decomposition (method='alpha') or the ACD baseline (method='acd') of a polygon.\n\n"
        "preset: 'paper' (the paper's parameters) or 'natural' (cuts closer to people's); every other\n"
        "argument left at None takes the preset's value (paper: alpha (0.05, 1) in 8 steps, tau 0.05,\n"
        "solver 'dp', engine 'medial', max_cuts -1, acd_measure 'sl').\n"
        "outer: N x 2 array (or a Shape from normalize()); holes: list of N x 2 arrays.\n"
        "alpha: (min, max) sampled geometrically in `steps` samples (0: continuous), or one number;\n"
        "alphas: explicit samples, overriding alpha. tau: concavity tolerance, a fraction of D.\n"
        "solver: 'dp' (Eqs. 4-5) or 'exact' (GLPK). engine: 'medial' or 'convolution'.\n"
        "max_cuts: knapsack capacity, -1 = automatic.\n"
        "acd_measure: for method='acd', 'sl' (straight line to the bridge), 'sp' (shortest path inside\n"
        "the pocket) or 'hybrid'.");

  m.def("features", &run_features, py::arg("outer"), py::arg("holes") = no_holes,
        py::arg("alpha") = py::make_tuple(0.05, 1.0), py::arg("steps") = py::none(), py::arg("tau") = 0.05,
        py::arg("engine") = "medial", py::arg("alphas") = py::none(),
        "Pocket minima, their concavity and persistence across alpha (Sections 4.1, 4.3).");

  m.def("bridges", &run_bridges, py::arg("outer"), py::arg("holes") = no_holes, py::arg("alpha") = 0.1,
        py::arg("engine") = "medial", "The alpha-bridges at one alpha (a fraction of D), in canonical order.");

  m.def("load", &run_load, py::arg("path"), py::arg("format") = py::none(), py::arg("invert") = false,
        py::arg("max_vertices") = LoadOptions{}.max_vertices,
        "Every polygon in a .poly, .wkt, .geojson, .json (shape-structure) or image file, as written\n"
        "(not normalised): a list of (outer, holes). format: 'poly', 'wkt', 'geojson', 'json', 'image'\n"
        "when the extension does not tell.");

  m.def("demo_shape", [](const std::string& name) { return polygon_to(demo_shape(name).polygon); }, py::arg("name"),
        "A built-in sample shape as (outer, holes).");
  m.def("demo_shape_names", &demo_shape_names);
}

}  // namespace

PYBIND11_MODULE(alphadecomp, m) {
  m.doc() = "alpha-decomposition of polygons into natural parts (Lu, Lien, Ghosh, Amato, C&G 36, 2012)";
  m.attr("__version__") = ALPHADECOMP_VERSION;

  g_input_error = PyErr_NewExceptionWithDoc("alphadecomp.InputError",
                                            "Bad input: a malformed file or a polygon that cannot be used.",
                                            PyExc_ValueError, nullptr);
  g_geometry_error = PyErr_NewExceptionWithDoc("alphadecomp.GeometryError",
                                               "Geometry that violates a stage's precondition.", PyExc_ValueError,
                                               nullptr);
  m.add_object("InputError", py::handle(g_input_error));
  m.add_object("GeometryError", py::handle(g_geometry_error));
  py::register_exception_translator(&translate_errors);

  bind_shape(m);
  bind_parts(m);
  bind_results(m);
  bind_functions(m);
}
