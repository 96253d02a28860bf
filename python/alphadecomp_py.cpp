// Python bindings: `import alphadecomp`. Rings cross the boundary as N x 2
// numpy arrays of float64; everything else is plain Python data (tuples,
// lists, dicts) or small read-only result objects that keep the normalised
// shape they were computed on, so that their boundary and vertex indices
// stay meaningful.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <atomic>
#include <chrono>
#include <climits>
#include <cmath>
#include <condition_variable>
#include <cstdint>
#include <limits>
#include <mutex>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "alphadecomp/alphadecomp.hpp"
#include "alphadecomp/demo.hpp"
#include "alphadecomp/limits.hpp"
#include "alphadecomp/parts.hpp"
#include "alphadecomp/svg.hpp"
#include "alphadecomp/trace.hpp"
#include "alphadecomp/version.hpp"

namespace py = pybind11;
using namespace alphadecomp;

namespace {

// ---------------------------------------------------------------- errors

// Owned by the module for the life of the interpreter.
PyObject* g_error = nullptr;
PyObject* g_input_error = nullptr;
PyObject* g_geometry_error = nullptr;
PyObject* g_limit_error = nullptr;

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
  } catch (const LimitError& e) {
    // The keyword argument that raises the limit, as Python spells it.
    std::string keyword = e.limit();
    for (char& c : keyword)
      if (c == '-') c = '_';
    const std::string what = (e.file().empty() ? "" : e.file() + ": ") + e.message() + " (the limit is " +
                             std::to_string(e.bound()) + "; " + keyword + "= raises it)";
    py::dict a;
    a["file"] = e.file();
    a["limit"] = keyword;
    a["bound"] = e.bound();
    a["message"] = e.message();
    raise_with_attributes(g_limit_error, what.c_str(), a);
  } catch (const Error& e) {
    raise_with_attributes(g_error, e.what(), py::dict());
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

struct MaskPlacement;
std::optional<Shape> shape_from_memory(const py::object& outer, const py::object& holes, const MaskPlacement* placement);

// `outer` is either a Shape from normalize() (then holes must be empty) or
// the outer ring, normalised here; or a mask or a geometry (in-memory inputs).
Shape shape_from(const py::object& outer, const py::object& holes, const MaskPlacement* placement = nullptr) {
  if (std::optional<Shape> s = shape_from_memory(outer, holes, placement)) return std::move(*s);
  if (py::isinstance<Shape>(outer)) {
    if (!holes.is_none() && py::len(holes) != 0) throw InputError("holes: must be empty when outer is a Shape");
    return outer.cast<Shape>();
  }
  const Polygon p = polygon_from(outer, holes);
  py::gil_scoped_release unlocked;
  return normalize(p);
}

// ---------------------------------------------------------------- option values

// Every option arrives as a Python object and is checked here, so that a
// value of the wrong type or out of its range raises InputError naming the
// option, as the CLI's checks do, not pybind11's TypeError or RuntimeError.

std::string type_of(const py::handle& obj) { return py::str(py::type::of(obj).attr("__name__")).cast<std::string>(); }

std::string repr_of(const py::handle& obj) {
  std::string r = py::repr(obj).cast<std::string>();
  return r.size() > 40 ? r.substr(0, 40) + "..." : r;
}

long long integer_option(const py::handle& obj, const std::string& name, long long lo, long long hi) {
  const std::string wanted = "an integer from " + std::to_string(lo) + " to " + std::to_string(hi);
  // bool is an int to Python, but True steps is a mistake, not 1.
  if (py::isinstance<py::bool_>(obj) || !py::hasattr(obj, "__index__"))
    throw InputError(name + ": expected " + wanted + ", got " + type_of(obj) + " " + repr_of(obj));
  const py::object index = py::reinterpret_steal<py::object>(PyNumber_Index(obj.ptr()));
  if (!index) throw py::error_already_set();
  int overflow = 0;
  const long long v = PyLong_AsLongLongAndOverflow(index.ptr(), &overflow);
  if (overflow != 0 || v < lo || v > hi) throw InputError(name + ": must be " + wanted + ", got " + repr_of(obj));
  return v;
}

// A finite float from a Python or numpy number (not a bool, not a string).
double number_option(const py::handle& obj, const std::string& name) {
  if (py::isinstance<py::bool_>(obj) || py::isinstance<py::str>(obj) || py::isinstance<py::bytes>(obj) ||
      !(py::hasattr(obj, "__float__") || py::hasattr(obj, "__index__")))
    throw InputError(name + ": expected a number, got " + type_of(obj) + " " + repr_of(obj));
  const double v = PyFloat_AsDouble(obj.ptr());
  if (v == -1.0 && PyErr_Occurred()) {
    PyErr_Clear();
    throw InputError(name + ": expected a number, got " + repr_of(obj));
  }
  if (!std::isfinite(v)) throw InputError(name + ": must be a finite number, got " + repr_of(obj));
  return v;
}

double number_option(const py::handle& obj, const std::string& name, double lo, double hi) {
  const double v = number_option(obj, name);
  if (v < lo || v > hi) {
    std::ostringstream range;
    range << "from " << lo << " to " << hi;
    throw InputError(name + ": must be a number " + range.str() + ", got " + repr_of(obj));
  }
  return v;
}

std::string text_option(const py::handle& obj, const std::string& name) {
  if (!py::isinstance<py::str>(obj)) throw InputError(name + ": expected a string, got " + type_of(obj) + " " + repr_of(obj));
  return obj.cast<std::string>();
}

bool flag_option(const py::handle& obj, const std::string& name) {
  if (py::isinstance<py::bool_>(obj)) return obj.cast<bool>();
  // numpy.bool_ is not a Python bool.
  if (type_of(obj) == "bool_" || type_of(obj) == "bool") return PyObject_IsTrue(obj.ptr()) == 1;
  throw InputError(name + ": expected True or False, got " + type_of(obj) + " " + repr_of(obj));
}

double tau_option(const py::handle& obj) {
  const double tau = number_option(obj, "tau");
  if (tau < 0) throw InputError("tau: must be a number >= 0, got " + repr_of(obj));
  return tau;
}

// SVG widths are only written into the text, but must make a picture.
double width_option(const py::handle& obj) { return number_option(obj, "width", 1, 1e6); }

// ---------------------------------------------------------------- option names

Engine engine_from(const py::handle& obj) {
  const std::string name = text_option(obj, "engine");
  if (name == "medial") return Engine::Medial;
  if (name == "convolution") return Engine::Convolution;
  throw InputError("engine: '" + name + "' is not one of medial, convolution");
}

const char* engine_name(Engine e) { return e == Engine::Medial ? "medial" : "convolution"; }

Solver solver_from(const py::handle& obj) {
  const std::string name = text_option(obj, "solver");
  if (name == "dp") return Solver::DynamicProgram;
  if (name == "exact") return Solver::Exact;
  throw InputError("solver: '" + name + "' is not one of dp, exact");
}

Method method_from(const py::handle& obj) {
  const std::string name = text_option(obj, "method");
  if (name == "alpha") return Method::Alpha;
  if (name == "acd") return Method::Acd;
  throw InputError("method: '" + name + "' is not one of alpha, acd");
}

double alpha_option(const py::handle& obj, const std::string& name) {
  return number_option(obj, name, kMinAlpha, kMaxAlpha);
}

// alpha: one number (a single sample) or (min, max) sampled geometrically in
// `steps` samples (0: continuous). `alphas`, when given, lists the samples
// explicitly and overrides both. None leaves `base`'s value; a range or steps
// given replace base's explicit samples.
FeatureOptions feature_options(FeatureOptions o, const py::object& alpha, const py::object& steps,
                               const py::object& alphas, const py::object& engine) {
  if (!engine.is_none()) o.engine = engine_from(engine);
  if (!steps.is_none()) {
    o.alpha_steps = static_cast<int>(integer_option(steps, "steps", 0, kMaxAlphaSamples));
    o.alphas.clear();
  }
  if (!alphas.is_none()) {
    if (py::isinstance<py::str>(alphas) || !py::isinstance<py::iterable>(alphas))
      throw InputError("alphas: expected a list of numbers, got " + type_of(alphas));
    o.alphas.clear();
    // An endless iterator is read no further than the limit.
    for (const py::handle a : alphas) {
      if (o.alphas.size() == static_cast<std::size_t>(kMaxAlphaSamples))
        throw InputError("alphas: more than the " + std::to_string(kMaxAlphaSamples) + " samples supported");
      o.alphas.push_back(alpha_option(a, "alphas"));
    }
    if (o.alphas.empty()) throw InputError("alphas: expected at least one sample");
  } else if (alpha.is_none()) {
  } else if (!py::isinstance<py::str>(alpha) && !py::isinstance<py::sequence>(alpha)) {
    o.alphas = {alpha_option(alpha, "alpha")};
  } else {
    if (py::isinstance<py::str>(alpha) || py::len(alpha) != 2)
      throw InputError("alpha: expected a number or a (min, max) pair");
    const auto range = alpha.cast<py::sequence>();
    o.alpha_min = alpha_option(range[0], "alpha");
    o.alpha_max = alpha_option(range[1], "alpha");
    o.alphas.clear();
  }
  // Fails here, before any geometry, with the library's own message.
  alpha_samples(o);
  return o;
}

// ---------------------------------------------------------------- results

struct PyDecomposition {
  Shape shape;
  Options options;
  Result result;
  mutable std::optional<std::vector<Part>> parts;  // describe_parts(), when first asked for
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

// ---------------------------------------------------------------- in-memory inputs
// A numpy mask, traced like an image file; any object with __geo_interface__
// or a GeoJSON geometry dict, read by the library's GeoJSON reader (so its
// errors name the ring and vertex as for a file); or the rings as before.
// Everything that touches Python happens with the GIL held (read_memory_input);
// tracing and normalising (shape_of) need no Python and run without it.

struct MaskPlacement {
  py::object background = py::int_(0);
  Point origin{0, 0};
  Point pixel_size{1, 1};
  bool given = false;  // any of the three was passed: read the array as a mask whatever its shape
};

Point number_pair(const py::object& obj, const char* what, bool positive) {
  const std::string need = positive ? " > 0" : "";
  auto check = [&](double v) {
    if (!std::isfinite(v) || (positive && v <= 0)) throw InputError(std::string(what) + ": must be finite" + need);
    return v;
  };
  if (py::isinstance<py::sequence>(obj) && !py::isinstance<py::str>(obj)) {
    const auto seq = obj.cast<py::sequence>();
    if (py::len(seq) != 2) throw InputError(std::string(what) + ": expected a number or an (x, y) pair");
    return {check(number_option(seq[0], what)), check(number_option(seq[1], what))};
  }
  if (!positive) throw InputError(std::string(what) + ": expected an (x, y) pair");
  const double v = check(number_option(obj, what));
  return {v, v};
}

MaskPlacement mask_placement(const py::object& background, const py::object& origin, const py::object& pixel_size) {
  MaskPlacement p;
  p.given = !background.is_none() || !origin.is_none() || !pixel_size.is_none();
  if (!background.is_none()) {
    if (!py::isinstance<py::bool_>(background) && !py::isinstance<py::float_>(background) &&
        !py::hasattr(background, "__index__") && !py::hasattr(background, "__float__"))
      throw InputError("background: expected a number");  // NaN is allowed
    p.background = background;
  }
  if (!origin.is_none()) p.origin = number_pair(origin, "origin", false);
  if (!pixel_size.is_none()) p.pixel_size = number_pair(pixel_size, "pixel_size", true);
  return p;
}

// A 2-D numpy array of bool, integers or floats is a mask, except an N x 2
// array of numbers, which stays a ring (as it always was) unless a mask
// option says otherwise.
bool is_mask(const py::handle& obj, const MaskPlacement* placement) {
  if (!py::isinstance<py::array>(obj)) return false;
  const auto a = py::reinterpret_borrow<py::array>(obj);
  const char kind = a.dtype().kind();
  if (a.ndim() != 2 || (kind != 'b' && kind != 'i' && kind != 'u' && kind != 'f')) return placement && placement->given;
  return kind == 'b' || a.shape(1) != 2 || (placement && placement->given);
}

Image image_from_mask(const py::handle& obj, const MaskPlacement& placement) {
  const py::module_ np = py::module_::import("numpy");
  const py::array a = np.attr("asarray")(obj);
  const char kind = a.dtype().kind();
  if (a.ndim() != 2) throw InputError("mask: expected a 2-D array, got shape " + shape_text(a));
  if (kind != 'b' && kind != 'i' && kind != 'u' && kind != 'f') {
    throw InputError("mask: expected an array of bool, integers or floats, got dtype " +
                     py::str(a.dtype()).cast<std::string>());
  }
  if (a.shape(0) == 0 || a.shape(1) == 0) throw InputError("mask: empty, shape " + shape_text(a));
  const py::object& bg = placement.background;
  const bool nan_background = py::isinstance<py::float_>(bg) && std::isnan(bg.cast<double>());
  py::object foreground;
  if (kind == 'f') {
    const py::object nan = np.attr("isnan")(a);
    if (!nan_background && nan.attr("any")().cast<bool>()) {
      const py::tuple at = np.attr("argwhere")(nan).attr("__getitem__")(0).attr("tolist")().cast<py::tuple>();
      throw InputError("mask: NaN at row " + py::str(at[0]).cast<std::string>() + ", column " +
                       py::str(at[1]).cast<std::string>() + " (background=float('nan') reads NaN as background)");
    }
    foreground = nan_background ? np.attr("logical_not")(nan) : np.attr("not_equal")(a, bg);
  } else {
    foreground = np.attr("not_equal")(a, bg);
  }
  using Bytes = py::array_t<std::uint8_t, py::array::c_style | py::array::forcecast>;
  const auto bytes = py::cast<Bytes>(foreground);
  Image image;
  image.height = static_cast<int>(std::min<py::ssize_t>(a.shape(0), std::numeric_limits<int>::max()));
  image.width = static_cast<int>(std::min<py::ssize_t>(a.shape(1), std::numeric_limits<int>::max()));
  if (image.height != a.shape(0) || image.width != a.shape(1)) throw InputError("mask: too large, shape " + shape_text(a));
  image.foreground.assign(bytes.data(), bytes.data() + bytes.size());
  return image;
}

// Python data (dicts, lists, tuples, numbers, numpy arrays and scalars,
// nested __geo_interface__) as JSON, for the library's GeoJSON reader.
nlohmann::ordered_json json_from_python(const py::handle& obj, int depth) {
  constexpr int kMaxDepth = 64;
  if (depth > kMaxDepth) throw InputError("geometry: nested deeper than " + std::to_string(kMaxDepth) + " levels");
  if (obj.is_none()) return nullptr;
  if (py::isinstance<py::bool_>(obj)) return obj.cast<bool>();
  if (py::isinstance<py::int_>(obj)) {
    try {
      return obj.cast<std::int64_t>();
    } catch (const py::cast_error&) {
      return PyLong_AsDouble(obj.ptr());
    }
  }
  if (py::isinstance<py::float_>(obj)) return obj.cast<double>();
  if (py::isinstance<py::str>(obj)) return obj.cast<std::string>();
  if (py::isinstance<py::dict>(obj)) {
    nlohmann::ordered_json out = nlohmann::ordered_json::object();
    for (const auto& item : obj.cast<py::dict>()) {
      out[py::str(item.first).cast<std::string>()] = json_from_python(item.second, depth + 1);
    }
    return out;
  }
  if (py::hasattr(obj, "__geo_interface__")) return json_from_python(obj.attr("__geo_interface__"), depth + 1);
  if (py::isinstance<py::array>(obj) || py::hasattr(obj, "tolist")) return json_from_python(obj.attr("tolist")(), depth + 1);
  if (py::isinstance<py::list>(obj) || py::isinstance<py::tuple>(obj)) {
    nlohmann::ordered_json out = nlohmann::ordered_json::array();
    for (const py::handle item : obj) out.push_back(json_from_python(item, depth + 1));
    return out;
  }
  throw InputError("geometry: cannot read a value of type " + py::str(py::type::of(obj).attr("__name__")).cast<std::string>());
}

bool is_geometry(const py::handle& obj) {
  return py::isinstance<py::dict>(obj) || (!py::isinstance<py::array>(obj) && py::hasattr(obj, "__geo_interface__"));
}

// (outer, holes) passed as one object, as load() and demo_shape() give it.
bool is_ring_pair(const py::handle& obj) {
  if (!(py::isinstance<py::tuple>(obj) || py::isinstance<py::list>(obj)) || py::len(obj) != 2) return false;
  const py::object first = obj.cast<py::sequence>()[0];
  if (py::isinstance<py::array>(first)) return py::reinterpret_borrow<py::array>(first).ndim() == 2;
  try {
    return py::module_::import("numpy").attr("asarray")(first).attr("ndim").cast<int>() == 2;
  } catch (const py::error_already_set&) {
    return false;
  }
}

struct MemoryInput {
  enum class Kind { Ready, Rings, Geometry, Mask } kind = Kind::Rings;
  Shape shape;          // Ready
  Polygon polygon;      // Rings
  PolygonSet polygons;  // Geometry
  Image image;          // Mask
  MaskPlacement placement;
};

MemoryInput read_memory_input(const py::object& outer, const py::object& holes, const MaskPlacement& placement) {
  MemoryInput in;
  const bool no_holes = holes.is_none() || (py::isinstance<py::sequence>(holes) && py::len(holes) == 0);
  if (py::isinstance<Shape>(outer)) {
    if (!no_holes) throw InputError("holes: must be empty when outer is a Shape");
    in.kind = MemoryInput::Kind::Ready;
    in.shape = outer.cast<Shape>();
  } else if (is_mask(outer, &placement)) {
    if (!no_holes) throw InputError("holes: must be empty for a mask");
    in.kind = MemoryInput::Kind::Mask;
    in.image = image_from_mask(outer, placement);
    in.placement = placement;
  } else if (is_geometry(outer)) {
    if (!no_holes) throw InputError("holes: must be empty for a geometry");
    in.kind = MemoryInput::Kind::Geometry;
    std::istringstream text(json_from_python(outer, 0).dump());
    in.polygons = read_geojson(text, "");
  } else if (no_holes && is_ring_pair(outer)) {
    const auto pair = outer.cast<py::sequence>();
    in.polygon = polygon_from(pair[0], pair[1]);
  } else {
    in.polygon = polygon_from(outer, holes);
  }
  return in;
}

// The traced mask placed by origin and pixel size: x = origin.x + column edge * pixel_size.x,
// y likewise from the bottom row's lower edge (tracing puts y up, row 0 at the top).
Polygon placed(Polygon p, const MaskPlacement& placement) {
  if (placement.origin.x == 0 && placement.origin.y == 0 && placement.pixel_size.x == 1 && placement.pixel_size.y == 1)
    return p;
  for (std::size_t k = 0; k < p.boundary_count(); ++k) {
    for (Point& v : p.boundary(k)) {
      v = {placement.origin.x + v.x * placement.pixel_size.x, placement.origin.y + v.y * placement.pixel_size.y};
    }
  }
  return p;
}

// Needs no Python: runs without the GIL.
Shape shape_of(const MemoryInput& in) {
  switch (in.kind) {
    case MemoryInput::Kind::Ready: return in.shape;
    case MemoryInput::Kind::Rings: return normalize(in.polygon);
    case MemoryInput::Kind::Mask: return normalize(placed(trace(in.image), in.placement));
    case MemoryInput::Kind::Geometry: break;
  }
  if (in.polygons.size() == 1) return normalize(in.polygons.front());
  // Several polygons are decomposed only when normalisation makes them one shape.
  std::vector<Shape> pieces;
  for (const Polygon& p : in.polygons) {
    for (Shape& s : normalize_all(p)) pieces.push_back(std::move(s));
  }
  if (pieces.size() == 1) return std::move(pieces.front());
  throw InputError("the geometry holds " + std::to_string(in.polygons.size()) + " polygons, " +
                   std::to_string(pieces.size()) +
                   " pieces apart; decompose each on its own (decompose_many(list(geometry.geoms)))");
}

// nullopt for what shape_from() reads itself: a Shape, or rings.
std::optional<Shape> shape_from_memory(const py::object& outer, const py::object& holes, const MaskPlacement* placement) {
  const MaskPlacement none;
  if (!is_mask(outer, placement) && !is_geometry(outer) && !is_ring_pair(outer)) return std::nullopt;
  const MemoryInput in = read_memory_input(outer, holes, placement ? *placement : none);
  py::gil_scoped_release unlocked;
  return shape_of(in);
}

// ---------------------------------------------------------------- entry points

// The preset's options, then every argument that is not None over them.
Options decompose_options(const py::object& alpha, const py::object& tau, const py::object& method,
                          const py::object& steps, const py::object& solver, const py::object& engine,
                          const py::object& alphas, const py::object& max_cuts, const py::object& acd_measure,
                          const py::object& preset, const py::object& min_strength, const py::object& min_part_area) {
  Options o = preset_options(parse_preset(text_option(preset, "preset")));
  if (!method.is_none()) o.method = method_from(method);
  o.features = feature_options(o.features, alpha, steps, alphas, engine);
  if (!tau.is_none()) o.decompose.tau = o.acd.tau = tau_option(tau);
  if (!solver.is_none()) o.decompose.solver = solver_from(solver);
  if (!max_cuts.is_none()) o.decompose.max_cuts = static_cast<int>(integer_option(max_cuts, "max_cuts", -1, kMaxCuts));
  if (!acd_measure.is_none()) o.acd.measure = acd_measure_from_name(text_option(acd_measure, "acd_measure"));
  if (!min_strength.is_none()) {
    o.decompose.parts.min_strength = number_option(min_strength, "min_strength");
    if (o.decompose.parts.min_strength <= 0)
      throw InputError("min_strength: must be a number > 0, got " + repr_of(min_strength));
  }
  if (!min_part_area.is_none()) o.decompose.parts.min_part_area = number_option(min_part_area, "min_part_area", 0, 0.5);
  return o;
}

MaskPlacement mask_placement(const py::object& background, const py::object& origin, const py::object& pixel_size);

PyDecomposition run_decompose(const py::object& outer, const py::object& holes, const py::object& alpha,
                              const py::object& tau, const py::object& method, const py::object& steps,
                              const py::object& solver, const py::object& engine, const py::object& alphas,
                              const py::object& max_cuts, const py::object& acd_measure, const py::object& preset,
                              const py::object& background, const py::object& origin, const py::object& pixel_size,
                              const py::object& min_strength, const py::object& min_part_area) {
  PyDecomposition d;
  d.options = decompose_options(alpha, tau, method, steps, solver, engine, alphas, max_cuts, acd_measure, preset,
                                min_strength, min_part_area);
  const MaskPlacement placement = mask_placement(background, origin, pixel_size);
  d.shape = shape_from(outer, holes, &placement);
  py::gil_scoped_release unlocked;
  d.result = decompose(d.shape, d.options);
  return d;
}

PyFeatures run_features(const py::object& outer, const py::object& holes, const py::object& alpha,
                        const py::object& steps, const py::object& tau, const py::object& engine,
                        const py::object& alphas) {
  PyFeatures f;
  f.tau = tau_option(tau);
  f.options = feature_options(FeatureOptions{}, alpha, steps, alphas, engine);
  f.shape = shape_from(outer, holes);
  py::gil_scoped_release unlocked;
  f.features = features(f.shape, f.options);
  return f;
}

PyBridges run_bridges(const py::object& outer, const py::object& holes, const py::object& alpha,
                      const py::object& engine) {
  PyBridges b;
  b.engine = engine_from(engine);
  b.alpha = alpha_option(alpha, "alpha");
  b.shape = shape_from(outer, holes);
  py::gil_scoped_release unlocked;
  b.bridges = bridges(b.shape, b.alpha, b.engine);
  return b;
}

constexpr long long kHugeLimit = 1LL << 62;

py::list run_load(const py::object& path, const py::object& format, const py::object& invert,
                  const py::object& max_vertices, const py::object& max_input_bytes,
                  const py::object& max_image_pixels) {
  std::string file;
  try {
    file = py::module_::import("os").attr("fspath")(path).cast<std::string>();
  } catch (const py::error_already_set&) {
    throw InputError("path: expected a str or os.PathLike, got " + type_of(path));
  } catch (const py::cast_error&) {
    throw InputError("path: expected a str or os.PathLike, got " + type_of(path));
  }
  LoadOptions o;
  if (!format.is_none()) o.format = format_from_name(text_option(format, "format"));
  o.invert = flag_option(invert, "invert");
  o.max_vertices = static_cast<std::size_t>(integer_option(max_vertices, "max_vertices", 1, INT32_MAX));
  o.max_input_bytes = static_cast<std::uint64_t>(integer_option(max_input_bytes, "max_input_bytes", 1, kHugeLimit));
  o.max_image_pixels =
      static_cast<std::uint64_t>(integer_option(max_image_pixels, "max_image_pixels", 1, kHugeLimit));
  PolygonSet polygons;
  {
    py::gil_scoped_release unlocked;
    polygons = load(file, o);
  }
  return polygons_to(polygons);
}

ReportOptions report_options(const py::handle& indent, const py::handle& timing) {
  ReportOptions r;
  r.indent = static_cast<int>(integer_option(indent, "indent", -1, kMaxJsonIndent));
  r.timing = flag_option(timing, "timing");
  return r;
}

// ---------------------------------------------------------------- results as parts and GeoJSON
// The parts themselves (Part, Components) live in alphadecomp/_geo.py, as
// tuples that also speak __geo_interface__; the figures come from the library.

const std::vector<Part>& parts_of(const PyDecomposition& d) {
  if (!d.parts) d.parts = describe_parts(d.shape, d.result.decomposition);
  return *d.parts;
}

py::object components_to(const PyDecomposition& d) {
  const py::module_ geo = py::module_::import("alphadecomp._geo");
  const py::object part = geo.attr("Part");
  py::list parts;
  const std::vector<Part>& ps = parts_of(d);
  for (std::size_t i = 0; i < ps.size(); ++i) {
    parts.append(part(ring_to(ps[i].polygon.outer), holes_to(ps[i].polygon), i, ps[i].area, ps[i].concavity,
                      py::cast(ps[i].cuts), polygon_to(ps[i].simple)));
  }
  return geo.attr("Components")(parts);
}

// Python values as JSON text, for PartSource.
std::string json_text(const py::object& value) {
  if (value.is_none()) return "";
  return json_from_python(value, 0).dump(-1, ' ', false, nlohmann::ordered_json::error_handler_t::replace);
}

py::object to_geojson(const PyDecomposition& d, const py::object& properties, const py::object& id) {
  if (!properties.is_none() && !py::isinstance<py::dict>(properties)) throw InputError("properties: expected a dict");
  const std::string text = "{\"type\":\"FeatureCollection\",\"features\":[" +
                           part_features(parts_of(d), {json_text(id), json_text(properties)}) + "]}";
  return py::module_::import("json").attr("loads")(text);
}

py::dict shape_geo_interface(const Shape& s) {
  py::list rings;
  for (std::size_t k = 0; k < s.polygon.boundary_count(); ++k) {
    py::list ring;
    for (const Point& p : s.polygon.boundary(k)) ring.append(py::make_tuple(p.x, p.y));
    ring.append(ring[0]);
    rings.append(ring);
  }
  py::dict g;
  g["type"] = "Polygon";
  g["coordinates"] = rings;
  return g;
}

void bind_geo(py::module_& m) {
  auto decomposition = py::reinterpret_borrow<py::class_<PyDecomposition>>(m.attr("Decomposition"));
  decomposition
      .def("to_geojson", &to_geojson, py::arg("properties") = py::none(), py::arg("id") = py::none(),
           "A GeoJSON FeatureCollection (a dict), one Polygon feature per part, with properties 'part' (its index),\n"
           "'area', 'concavity' (its own, a fraction of D; None for a part with holes) and 'cuts' (ids into\n"
           "result.cuts on its boundary). properties (a dict) and id are given to every feature, as batch does\n"
           "with a source feature's; a property named like one of those four is kept as 'source_<name>'.")
      .def_property_readonly("__geo_interface__", [](const PyDecomposition& d) {
            return to_geojson(d, py::none(), py::none());
          }, "to_geojson(): geopandas.GeoDataFrame.from_features(result) takes it")
      .def("plot", [](const py::object& self, const py::object& ax) {
            return py::module_::import("alphadecomp._geo").attr("plot")(self, ax);
          }, py::arg("ax") = py::none(),
          "Draws the parts, cuts and pocket minima with matplotlib on `ax` (None: the current Axes); returns the Axes.");
  auto shape = py::reinterpret_borrow<py::class_<Shape>>(m.attr("Shape"));
  shape.def_property_readonly("__geo_interface__", &shape_geo_interface, "the normalised polygon as a GeoJSON Polygon");
}

// ---------------------------------------------------------------- many shapes at once
// Items are converted one after the other with the GIL held, then traced,
// normalised and decomposed on `jobs` threads without it. The calling thread
// waits, looking for Ctrl-C now and then.

// The Python exception that the module's translators make of `error`.
py::object python_error(const std::exception_ptr& error) {
  const py::cpp_function thrower([error] { std::rethrow_exception(error); });
  try {
    thrower();
  } catch (py::error_already_set& e) {
    return e.value();
  }
  return py::none();
}

// The item's index in the message, so that one error among thousands is found.
std::exception_ptr name_item(std::size_t i, std::exception_ptr error) {
  try {
    std::rethrow_exception(error);
  } catch (const InputError& e) {
    const std::string where = "items[" + std::to_string(i) + "]";
    return std::make_exception_ptr(InputError(where + ": " + e.message(), e.file(), e.line(), e.vertex()));
  } catch (...) {
    return error;
  }
}

py::list run_decompose_many(const py::iterable& items, int jobs, const std::string& on_error,
                            const py::object& alpha, const py::object& tau, const py::object& method,
                            const py::object& steps, const py::object& solver, const py::object& engine,
                            const py::object& alphas, const py::object& max_cuts, const py::object& acd_measure,
                            const py::object& preset, const py::object& background, const py::object& origin,
                            const py::object& pixel_size, const py::object& min_strength,
                            const py::object& min_part_area) {
  if (on_error != "raise" && on_error != "return") throw InputError("on_error: '" + on_error + "' is not one of raise, return");
  if (jobs < 0) throw InputError("jobs: must be >= 0 (0: all cores)");
  const Options options = decompose_options(alpha, tau, method, steps, solver, engine, alphas, max_cuts, acd_measure,
                                            preset, min_strength, min_part_area);
  const MaskPlacement placement = mask_placement(background, origin, pixel_size);
  const py::list no_holes;

  std::vector<MemoryInput> inputs;
  std::vector<std::exception_ptr> errors;
  for (const py::handle item : items) {
    errors.emplace_back();
    inputs.emplace_back();
    try {
      inputs.back() = read_memory_input(py::reinterpret_borrow<py::object>(item), no_holes, placement);
    } catch (const py::error_already_set&) {
      throw;
    } catch (...) {
      errors.back() = name_item(errors.size() - 1, std::current_exception());
    }
  }
  const std::size_t n = inputs.size();
  // With on_error='raise' nothing past the first failure is needed; items
  // start in order, so every item before it has run when it is found.
  std::atomic<std::size_t> limit{n};
  if (on_error == "raise") {
    for (std::size_t i = 0; i < n; ++i) {
      if (errors[i]) {
        limit = i;
        break;
      }
    }
  }
  std::vector<PyDecomposition> results(n);
  std::atomic<std::size_t> next{0};
  std::atomic<bool> interrupted{false};
  std::mutex m;
  std::condition_variable finished;
  int running = 0;
  auto work = [&] {
    for (std::size_t i; !interrupted && (i = next++) < limit;) {
      if (errors[i]) continue;  // could not be read
      try {
        results[i].shape = shape_of(inputs[i]);
        results[i].options = options;
        results[i].result = decompose(results[i].shape, options);
      } catch (...) {
        errors[i] = name_item(i, std::current_exception());
        if (on_error == "raise") {
          std::size_t l = limit;
          while (i < l && !limit.compare_exchange_weak(l, i)) {
          }
        }
      }
    }
    std::lock_guard lock(m);
    --running;
    finished.notify_all();
  };
  {
    py::gil_scoped_release unlocked;
    const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
    const std::size_t threads = std::min<std::size_t>(jobs == 0 ? cores : static_cast<unsigned>(jobs), std::max<std::size_t>(n, 1));
    std::vector<std::thread> pool;
    running = static_cast<int>(threads);
    for (std::size_t t = 0; t < threads; ++t) pool.emplace_back(work);
    std::unique_lock lock(m);
    while (!finished.wait_for(lock, std::chrono::milliseconds(100), [&] { return running == 0; })) {
      lock.unlock();
      {
        py::gil_scoped_acquire locked;
        if (PyErr_CheckSignals() != 0) interrupted = true;
      }
      lock.lock();
      if (interrupted) break;
    }
    lock.unlock();
    for (std::thread& t : pool) t.join();
  }
  if (interrupted) throw py::error_already_set();

  py::list out;
  for (std::size_t i = 0; i < n; ++i) {
    if (!errors[i]) {
      out.append(py::cast(std::move(results[i])));
    } else if (on_error == "raise") {
      std::rethrow_exception(errors[i]);
    } else {
      out.append(python_error(errors[i]));
    }
  }
  return out;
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
      .def("boundary", [](const Shape& s, const py::object& k) {
            const auto n = static_cast<long long>(s.polygon.boundary_count());
            const long long i = integer_option(k, "k", LLONG_MIN, LLONG_MAX);
            if (i < 0 || i >= n) throw py::index_error("boundary index out of range");
            return ring_to(s.polygon.boundary(static_cast<std::size_t>(i)));
          }, py::arg("k"))
      .def("svg", [](const Shape& s, const py::object& width) { return polygon_svg(s.polygon, width_option(width)); },
           py::arg("width") = 480.0)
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
      .def_property_readonly("components", &components_to,
                             "the parts: a Components list of Part, each (outer, holes) with outer an N x 2 array and\n"
                             "holes a list of such arrays, and __geo_interface__, to_shapely(), area, concavity, cuts")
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
      .def("json", [](const PyDecomposition& d, const py::object& input, const py::object& indent,
                      const py::object& timing) {
            return decomposition_json(text_option(input, "input"), d.shape, d.result.features, d.options, d.result.decomposition,
                                      d.result.timing, report_options(indent, timing));
          }, py::arg("input") = "", py::arg("indent") = 2, py::arg("timing") = true,
          "the CLI's decompose report; indent=-1 writes one line")
      .def("svg", [](const PyDecomposition& d, const py::object& width) {
            return decomposition_svg(d.shape, d.result.features, d.result.decomposition, method_tau(d.options),
                                     width_option(width));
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
      .def("json", [](const PyFeatures& f, const py::object& input, const py::object& indent) {
            return features_json(text_option(input, "input"), f.shape, f.features, f.options, f.tau,
                                 report_options(indent, py::bool_(true)));
          }, py::arg("input") = "", py::arg("indent") = 2)
      .def("svg", [](const PyFeatures& f, const py::object& width) {
            return features_svg(f.shape, f.features, f.tau, width_option(width));
          },
           py::arg("width") = 520.0)
      .def("persistence_svg", [](const PyFeatures& f, const py::object& width) {
            return persistence_svg(f.features, f.tau, width_option(width));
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
      .def("json", [](const PyBridges& b, const py::object& indent) {
            return bridges_json(b.shape, b.alpha, b.engine, b.bridges, report_options(indent, py::bool_(true)));
          }, py::arg("indent") = 2)
      .def("svg", [](const PyBridges& b, const py::object& width) {
            return bridges_svg(b.shape, b.alpha, b.bridges, width_option(width));
          },
           py::arg("width") = 520.0)
      .def("check", [](const PyBridges& b, const py::object& tol) {
            return check_bridges(b.shape, b.alpha, b.bridges, number_option(tol, "tol", 0, 1));
          },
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

  m.def("normalize_all",
        [](const py::object& outer, const py::object& holes) {
          const Polygon p = polygon_from(outer, holes);
          py::gil_scoped_release unlocked;
          return normalize_all(p);
        },
        py::arg("outer"), py::arg("holes") = no_holes,
        "Every disjoint piece of a polygon, normalised, largest first (a list of Shape). normalize() and the\n"
        "functions that take rings raise InputError for a polygon of several pieces; pass each Shape instead.");

  m.def("decompose", &run_decompose, py::arg("outer"), py::arg("holes") = no_holes, py::arg("alpha") = py::none(),
        py::arg("tau") = py::none(), py::arg("method") = py::none(), py::arg("steps") = py::none(),
        py::arg("solver") = py::none(), py::arg("engine") = py::none(), py::arg("alphas") = py::none(),
        py::arg("max_cuts") = py::none(), py::arg("acd_measure") = py::none(),
        py::arg("preset") = to_string(kDefaultPreset), py::kw_only(), py::arg("background") = py::none(),
        py::arg("origin") = py::none(), py::arg("pixel_size") = py::none(), py::arg("min_strength") = py::none(),
        py::arg("min_part_area") = py::none(),
        "The alpha-decomposition (method='alpha') or the ACD baseline (method='acd') of a polygon.\n\n"
        "outer: the shape. An N x 2 array of the outer ring (holes: a list of such arrays), or (outer, holes)\n"
        "in one; a Shape from normalize(); a 2-D numpy mask (bool, integers or floats; every value other than\n"
        "`background`, default 0, is shape), traced like an image file: row 0 at the top, y up, pixel (row r,\n"
        "column c) covering x in origin.x + [c, c+1] * pixel_size, y in origin.y + [H-r-1, H-r] * pixel_size\n"
        "(origin (0, 0) and pixel_size 1 by default; pixel_size may be an (x, y) pair); an N x 2 array of\n"
        "numbers is a ring unless background, origin or pixel_size is given. Or a geometry: any object with\n"
        "__geo_interface__ (shapely) or a GeoJSON dict (Polygon, MultiPolygon, Feature, ...), read like a\n"
        ".geojson file; several polygons that stay apart are refused (decompose each).\n\n"
        "preset: 'paper' (the paper's parameters) or 'natural' (cuts closer to people's); every other\n"
        "argument left at None takes the preset's value (paper: alpha (0.05, 1) in 8 steps, tau 0.05,\n"
        "solver 'dp', engine 'medial', max_cuts -1, acd_measure 'sl'; natural: the same, with part cuts,\n"
        "min_strength 0.3 and min_part_area 0.01, where tau, solver and max_cuts have no effect).\n"
        "alpha: (min, max) sampled geometrically in `steps` samples (0: continuous), or one number;\n"
        "alphas: explicit samples, overriding alpha. tau: concavity tolerance, a fraction of D.\n"
        "solver: 'dp' (Eqs. 4-5) or 'exact' (GLPK). engine: 'medial' or 'convolution'.\n"
        "max_cuts: knapsack capacity, -1 = automatic.\n"
        "min_strength: natural's part cuts: a cut is made while its strength (the concavities it resolves over\n"
        "its length, in units of D) is at least this. min_part_area: no part cut leaves a part below this\n"
        "fraction of the area (0 to 0.5).\n"
        "acd_measure: for method='acd', 'sl' (straight line to the bridge), 'sp' (shortest path inside\n"
        "the pocket) or 'hybrid'.");

  m.def("decompose_many", &run_decompose_many, py::arg("items"), py::arg("jobs") = 0, py::kw_only(),
        py::arg("on_error") = "raise", py::arg("alpha") = py::none(), py::arg("tau") = py::none(),
        py::arg("method") = py::none(), py::arg("steps") = py::none(), py::arg("solver") = py::none(),
        py::arg("engine") = py::none(), py::arg("alphas") = py::none(), py::arg("max_cuts") = py::none(),
        py::arg("acd_measure") = py::none(), py::arg("preset") = to_string(kDefaultPreset),
        py::arg("background") = py::none(), py::arg("origin") = py::none(), py::arg("pixel_size") = py::none(),
        py::arg("min_strength") = py::none(), py::arg("min_part_area") = py::none(),
        "decompose() of every item on `jobs` threads (0: all cores), the GIL released; a list of Decomposition\n"
        "in input order, whatever the number of threads. Each item is what decompose() takes as `outer`:\n"
        "(outer, holes), a ring, a Shape, a mask, a geometry. The options apply to every item.\n"
        "on_error='raise' raises the first failure in input order (its message starts with items[i]);\n"
        "'return' puts the exception in the failed item's place and goes on.");

  m.def("features", &run_features, py::arg("outer"), py::arg("holes") = no_holes,
        py::arg("alpha") = py::make_tuple(0.05, 1.0), py::arg("steps") = py::none(), py::arg("tau") = 0.05,
        py::arg("engine") = "medial", py::arg("alphas") = py::none(),
        "Pocket minima, their concavity and persistence across alpha (Sections 4.1, 4.3).");

  m.def("bridges", &run_bridges, py::arg("outer"), py::arg("holes") = no_holes, py::arg("alpha") = 0.1,
        py::arg("engine") = "medial", "The alpha-bridges at one alpha (a fraction of D), in canonical order.");

  m.def("load", &run_load, py::arg("path"), py::arg("format") = py::none(), py::arg("invert") = false,
        py::arg("max_vertices") = LoadOptions{}.max_vertices, py::arg("max_input_bytes") = LoadOptions{}.max_input_bytes,
        py::arg("max_image_pixels") = LoadOptions{}.max_image_pixels,
        "Every polygon in a .poly, .wkt, .geojson, .json (shape-structure) or image file, as written\n"
        "(not normalised): a list of (outer, holes). format: 'poly', 'wkt', 'geojson', 'json', 'image'\n"
        "when the extension does not tell.");

  m.def("demo_shape", [](const py::object& name) { return polygon_to(demo_shape(text_option(name, "name")).polygon); },
        py::arg("name"),
        "A built-in sample shape as (outer, holes).");
  m.def("demo_shape_names", &demo_shape_names);
}

}  // namespace

PYBIND11_MODULE(_core, m) {
  m.doc() = "alpha-decomposition of polygons into natural parts (Lu, Lien, Ghosh, Amato, C&G 36, 2012)";
  m.attr("__version__") = ALPHADECOMP_VERSION;

  g_error = PyErr_NewExceptionWithDoc("alphadecomp.Error", "What alphadecomp refuses: the base of its errors.",
                                      PyExc_ValueError, nullptr);
  g_input_error = PyErr_NewExceptionWithDoc(
      "alphadecomp.InputError", "Bad input: a malformed file, a polygon that cannot be used, a bad option value.",
      g_error, nullptr);
  g_geometry_error = PyErr_NewExceptionWithDoc("alphadecomp.GeometryError",
                                               "Geometry that violates a stage's precondition.", g_error, nullptr);
  g_limit_error = PyErr_NewExceptionWithDoc(
      "alphadecomp.LimitError",
      "An input over a resource limit; its `limit` names the keyword argument of load() that raises it.", g_error,
      nullptr);
  m.add_object("Error", py::handle(g_error));
  m.add_object("InputError", py::handle(g_input_error));
  m.add_object("GeometryError", py::handle(g_geometry_error));
  m.add_object("LimitError", py::handle(g_limit_error));
  py::register_exception_translator(&translate_errors);

  bind_shape(m);
  bind_parts(m);
  bind_results(m);
  bind_geo(m);
  bind_functions(m);
}
