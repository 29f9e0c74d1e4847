// The Python module swingwrapper._swingwrapper: bindings over core's API (sww.h), no logic of
// its own. Meshes cross as NumPy arrays: vertices float64 (n, 3), faces uint32 (m, 3). Input
// arrays that are already C-contiguous float64 / uint32 are read in place (others are
// converted first) and copied once into the core's mesh; decoded meshes are handed over
// without a copy (the arrays own the decoder's buffers). Every core error is a ValueError with
// the core's message; encode, decode and measure run without the GIL.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <chrono>
#include <cstdint>
#include <cstring>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "sww.h"

namespace py = pybind11;

namespace sww::python {
namespace {

static_assert(sizeof(glm::dvec3) == 3 * sizeof(double), "positions must be packed doubles");
static_assert(sizeof(Triangle) == 3 * sizeof(uint32_t), "triangles must be packed indices");

[[noreturn]] void raise(const Status& status) {
  throw py::value_error(status.message());
}

template <typename T>
T value_or_raise(Result<T> result) {
  if (!result) raise(result.status());
  return std::move(result).value();
}

// A (rows, 3) array of T from `object`, converted only when it is not one already.
template <typename T>
using Rows = py::array_t<T, py::array::c_style | py::array::forcecast>;

template <typename T>
Rows<T> rows_of_three(const py::handle& object, const char* name) {
  auto array = Rows<T>::ensure(object);
  if (!array) throw py::value_error(std::string(name) + ": expected an array of shape (n, 3)");
  if (array.ndim() != 2 || array.shape(1) != 3) {
    throw py::value_error(std::string(name) + ": expected an array of shape (n, 3), got " +
                          std::string(py::str(array.attr("shape"))));
  }
  return array;
}

// Face indices: integers only, none negative (a cast to uint32 would wrap them).
Rows<uint32_t> face_array(const py::handle& object) {
  py::array any = py::array::ensure(object);
  if (!any) throw py::value_error("faces: expected an integer array of shape (m, 3)");
  const char kind = any.dtype().kind();
  if (kind != 'i' && kind != 'u') {
    throw py::value_error("faces: expected integer indices, got dtype " +
                          std::string(py::str(any.dtype())));
  }
  if (kind == 'i' && any.size() > 0 && py::cast<bool>(any.attr("min")().attr("__lt__")(0))) {
    throw py::value_error("faces: negative vertex index");
  }
  return rows_of_three<uint32_t>(any, "faces");
}

// The arrays as the core's mesh (one copy), unvalidated.
IndexedMesh mesh_of(const py::handle& vertices, const py::handle& faces) {
  auto v = rows_of_three<double>(vertices, "vertices");
  auto f = face_array(faces);
  IndexedMesh mesh;
  mesh.positions.resize(static_cast<size_t>(v.shape(0)));
  mesh.triangles.resize(static_cast<size_t>(f.shape(0)));
  if (!mesh.positions.empty()) {
    std::memcpy(mesh.positions.data(), v.data(), mesh.positions.size() * sizeof(glm::dvec3));
  }
  if (!mesh.triangles.empty()) {
    std::memcpy(mesh.triangles.data(), f.data(), mesh.triangles.size() * sizeof(Triangle));
  }
  return mesh;
}

// The loader's and the validation's warnings as Python warnings.
void warn(const MeshReport& report, const std::string& prefix) {
  for (const std::string& w : report.warnings) {
    PyErr_WarnEx(PyExc_UserWarning, (prefix + w).c_str(), 1);
  }
}

// Validates arrays as the readers validate a file's mesh (mesh_validate.h); `weld` joins
// vertices at one position, as load_mesh() does by default.
IndexedMesh validated(IndexedMesh mesh, bool repair, bool weld) {
  ValidateOptions options;
  options.repair = repair;
  options.weld = weld;
  MeshReport report;
  Result<IndexedMesh> r = [&] {
    py::gil_scoped_release release;
    return validate_mesh(std::move(mesh), options, &report);
  }();
  IndexedMesh out = value_or_raise(std::move(r));
  warn(report, "");
  return out;
}

// Hands the mesh's buffers to two arrays without copying them.
py::tuple arrays_of(IndexedMesh mesh) {
  auto owner = std::make_unique<IndexedMesh>(std::move(mesh));
  IndexedMesh* m = owner.get();
  py::capsule base(owner.release(), [](void* p) { delete static_cast<IndexedMesh*>(p); });
  const auto nv = static_cast<py::ssize_t>(m->positions.size());
  const auto nt = static_cast<py::ssize_t>(m->triangles.size());
  py::array_t<double> vertices({nv, py::ssize_t{3}}, reinterpret_cast<double*>(m->positions.data()),
                               base);
  py::array_t<uint32_t> faces({nt, py::ssize_t{3}},
                              reinterpret_cast<uint32_t*>(m->triangles.data()), base);
  return py::make_tuple(std::move(vertices), std::move(faces));
}

py::object json_to_python(const nlohmann::json& j) {
  return py::module_::import("json").attr("loads")(j.dump());
}

IndexedMesh load_checked(const std::string& path, bool repair, bool weld) {
  LoadOptions options;
  options.repair = repair;
  options.weld = weld;
  MeshReport report;
  Result<IndexedMesh> r = [&] {
    py::gil_scoped_release release;
    return load_mesh(path, options, &report);
  }();
  IndexedMesh mesh = value_or_raise(std::move(r));
  warn(report, path + ": ");
  return mesh;
}

py::tuple load(const std::string& path, bool repair, bool weld) {
  return arrays_of(load_checked(path, repair, weld));
}

// A mesh argument of measure(): a path, or a (vertices, faces) pair.
IndexedMesh mesh_argument(const py::handle& object, bool repair, bool weld) {
  if (py::isinstance<py::str>(object) || py::hasattr(object, "__fspath__")) {
    return load_checked(py::str(py::module_::import("os").attr("fspath")(object)), repair, weld);
  }
  py::sequence pair = py::reinterpret_borrow<py::sequence>(object);
  if (!py::isinstance<py::sequence>(object) || py::len(pair) != 2) {
    throw py::value_error("expected a path or a (vertices, faces) pair");
  }
  return validated(mesh_of(pair[0], pair[1]), repair, weld);
}

// The options of encode() past the named ones, as `swingwrapper encode` spells them with '_'
// for '-'.
void apply_option(const std::string& key, const py::handle& value, EncodeRequest* r, bool* repair,
                  bool* weld) {
  if (key == "qbits") {
    r->quantization_bits = py::cast<int>(value);
  } else if (key == "snap") {
    r->snap = py::cast<double>(value);
  } else if (key == "angle_bits") {
    r->angle_bits = value.is_none() ? 0 : py::cast<int>(value);
  } else if (key == "seed_vertex") {
    r->seed_vertex = value.is_none() ? -1 : py::cast<int64_t>(value);
  } else if (key == "corners") {
    r->close_corners = py::cast<bool>(value);
  } else if (key == "paper") {
    r->paper = py::cast<bool>(value);
  } else if (key == "threads") {
    r->threads = py::cast<int>(value);
  } else if (key == "lift" || key == "sharpen" || key == "denoise") {
    std::string text = py::str(value);
    if (key == "lift") r->lift = text;
    if (key == "sharpen") r->sharpen = text;
    if (key == "denoise") r->denoise = text;
  } else if (key == "adapt") {
    r->adapt.strength = py::cast<double>(value);
  } else if (key == "adapt_range") {
    r->adapt.range = py::cast<double>(value);
  } else if (key == "adapt_grading") {
    r->adapt.grading = py::cast<double>(value);
  } else if (key == "adapt_signal") {
    const std::string name = py::str(value);
    if (!sizing_signal_from_name(name, &r->adapt.signal)) {
      throw py::value_error("--adapt-signal: expected derived, codes or steps, got '" + name + "'");
    }
  } else if (key == "adapt_angles") {
    const std::string name = py::str(value);
    if (name != "fixed" && name != "matched") {
      throw py::value_error("--adapt-angles: expected fixed or matched, got '" + name + "'");
    }
    r->adapt.match_angle_step = name == "matched";
  } else if (key == "repair") {
    *repair = py::cast<bool>(value);
  } else if (key == "weld") {
    *weld = py::cast<bool>(value);
  } else {
    throw py::type_error("encode() got an unexpected keyword argument '" + key + "'");
  }
}

py::bytes encode(const py::handle& vertices, const py::handle& faces, const py::object& size,
                 const py::object& length, bool lossless, const std::string& mode,
                 const py::kwargs& options) {
  EncodeRequest request;
  bool repair = false, weld = false;
  if (!size.is_none()) {
    const auto bytes = py::cast<int64_t>(size);
    if (bytes <= 0) throw py::value_error("--size: expected a positive number of bytes");
    request.size_bytes = static_cast<size_t>(bytes);
  }
  if (!length.is_none()) {
    request.length = py::cast<double>(length);
    if (!(request.length > 0)) throw py::value_error("--length: expected a positive number");
  }
  request.lossless = lossless;
  request.mode = mode;
  for (const auto& [key, value] : options) {
    apply_option(py::str(key), value, &request, &repair, &weld);
  }
  Status checked = check_encode_request(request);
  if (!checked.is_ok()) raise(checked);
  IndexedMesh mesh = validated(mesh_of(vertices, faces), repair, weld);
  Result<std::vector<uint8_t>> file = [&] {
    py::gil_scoped_release release;
    return encode_request(mesh, request);
  }();
  const std::vector<uint8_t> bytes = value_or_raise(std::move(file));
  return py::bytes(reinterpret_cast<const char*>(bytes.data()), bytes.size());
}

py::tuple decode(const py::buffer& data, const std::string& sharpen) {
  DecodeOptions options;
  if (sharpen == "on") {
    options.sharpen = SharpenMode::kOn;
  } else if (sharpen == "off") {
    options.sharpen = SharpenMode::kOff;
  } else if (sharpen != "auto") {
    throw py::value_error("--sharpen: expected auto, on or off, got '" + sharpen + "'");
  }
  const py::buffer_info bytes = data.request();
  if (bytes.itemsize != 1 && bytes.size != 0) {
    throw py::value_error("decode: expected bytes (a buffer of single bytes)");
  }
  Result<IndexedMesh> mesh = [&] {
    py::gil_scoped_release release;
    return decode_swg(static_cast<const uint8_t*>(bytes.ptr), static_cast<size_t>(bytes.size),
                      options);
  }();
  return arrays_of(value_or_raise(std::move(mesh)));
}

py::object info(const py::buffer& data) {
  const py::buffer_info b = data.request();
  const auto* p = static_cast<const uint8_t*>(b.ptr);
  const std::vector<uint8_t> file(p, p + b.size * b.itemsize);
  return json_to_python(value_or_raise(file_info_json(file)));
}

py::object measure(const py::handle& a, const py::handle& b, uint64_t samples, uint64_t seed,
                   uint32_t threads, bool repair, bool weld) {
  const auto start = std::chrono::steady_clock::now();
  IndexedMesh ref = mesh_argument(a, repair, weld);
  IndexedMesh test = mesh_argument(b, repair, weld);
  const double load_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  MeasureOptions options;
  options.samples_per_direction = samples;
  options.seed = seed;
  options.num_threads = threads;
  Result<SurfaceDistance> d = [&] {
    py::gil_scoped_release release;
    return measure_surface_distance(ref, test, options);
  }();
  nlohmann::json j = distance_json(value_or_raise(std::move(d)));
  j["timings"]["load_seconds"] = load_seconds;
  return json_to_python(j);
}

}  // namespace
}  // namespace sww::python

PYBIND11_MODULE(_swingwrapper, m) {
  using namespace sww::python;
  m.doc() = "SwingWrapper mesh codec: load, encode, decode, info, measure";
  m.attr("__version__") = SWW_VERSION;
  m.def("load", &load, py::arg("path"), py::arg("repair") = false, py::arg("weld") = true,
        "Reads a mesh file (OBJ, PLY, OFF, STL, glTF) through the project's readers: (vertices "
        "float64 (n, 3), faces uint32 (m, 3)), vertices at one position joined unless "
        "weld=False (as `encode --lossless` loads). ValueError with the reader's message.");
  m.def("encode", &encode, py::arg("vertices"), py::arg("faces"), py::arg("size") = py::none(),
        py::arg("length") = py::none(), py::arg("lossless") = false, py::arg("mode") = "auto",
        "Encodes a mesh as `swingwrapper encode` does, to the same bytes: size=BYTES, "
        "length=L or lossless=True; options as the command's, with '_' for '-' (qbits, snap, "
        "angle_bits, seed_vertex, corners, lift, sharpen, denoise, paper, threads, adapt, "
        "adapt_range, adapt_grading, adapt_signal, adapt_angles, repair, and weld: join the "
        "arrays' vertices at one position, off by default).");
  m.def("decode", &decode, py::arg("data"), py::arg("sharpen") = "auto",
        "Decodes a .swg file's bytes: (vertices, faces), as `swingwrapper decode` does.");
  m.def("info", &info, py::arg("data"),
        "What `swingwrapper info --json` prints of a .swg file's bytes (without input and "
        "timings).");
  m.def("measure", &measure, py::arg("a"), py::arg("b"), py::arg("samples") = 0,
        py::arg("seed") = sww::kDefaultMeasureSeed, py::arg("threads") = 0,
        py::arg("repair") = false, py::arg("weld") = true,
        "The surface distance between two meshes (paths or (vertices, faces) pairs), as "
        "`swingwrapper measure --json` prints it.");
}
