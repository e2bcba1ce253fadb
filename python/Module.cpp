// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
// The Python module `beadpack`: scenes, runs, packing files and the analysis, through the
// code the command line runs (app/RunPipeline, app/ContainerArg, app/AnalyzeReport,
// app/StartPacking), so a seed gives the CLI's packing bit for bit and an analysis the CLI's
// report.json.
#include <omp.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <chrono>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <limits>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "analysis/PackingCheck.hpp"
#include "app/AnalyzeReport.hpp"
#include "app/ContainerArg.hpp"
#include "app/RunPipeline.hpp"
#include "app/StartPacking.hpp"
#include "core/Errors.hpp"
#include "core/Interrupt.hpp"
#include "core/Invariants.hpp"
#include "core/Packing.hpp"
#include "core/Progress.hpp"
#include "core/Version.hpp"
#include "io/PackingFile.hpp"
#include "packers/Packer.hpp"
#include "scene/SceneFile.hpp"
#include "scene/SceneJson.hpp"

namespace py = pybind11;

namespace beadpack::python {

namespace {

// positions is a view of Packing::x as an N×3 array: that needs the three doubles of a Vec3
// to be its whole storage.
static_assert(sizeof(Vec3) == 3 * sizeof(double), "Vec3 must be three packed doubles");

/// An error of a scene (reading it, a set, what the scene asks that no method can pack):
/// raised as beadpack.SceneError, a beadpack.InputError.
class ScenePyError : public InputError {
 public:
  using InputError::InputError;
};

// ---------------------------------------------------------------------------------------
// JSON to Python: report.json and run.json as dicts.

/// A JSON array of numbers (nulls, which are NaN in report.json, among them) as a numpy
/// array: int64 when every entry is an integer that fits, float64 otherwise; an array of
/// such arrays of one length as a 2-D array. Anything else: nothing (a list then).
std::optional<py::array> numeric_array(const nlohmann::json& j) {
  if (j.empty()) return std::nullopt;
  std::size_t columns = 0;
  bool nested = false;
  bool integers = true;
  bool any_number = false;
  auto scan = [&](const nlohmann::json& e) {
    if (e.is_null()) {
      integers = false;
      return true;
    }
    if (!e.is_number()) return false;  // booleans are no numbers to nlohmann
    any_number = true;
    if (e.is_number_float() ||
        (e.is_number_unsigned() &&
         e.get<std::uint64_t>() > std::uint64_t{std::numeric_limits<std::int64_t>::max()}))
      integers = false;
    return true;
  };
  if (j.front().is_array()) {
    nested = true;
    columns = j.front().size();
    if (columns == 0) return std::nullopt;
    for (const auto& row : j) {
      if (!row.is_array() || row.size() != columns) return std::nullopt;
      for (const auto& e : row)
        if (!scan(e)) return std::nullopt;
    }
  } else {
    for (const auto& e : j)
      if (!scan(e)) return std::nullopt;
  }
  if (!any_number) return std::nullopt;
  const auto rows = static_cast<py::ssize_t>(j.size());
  std::vector<py::ssize_t> shape{rows};
  if (nested) shape.push_back(static_cast<py::ssize_t>(columns));
  auto fill = [&](auto* out, auto value_of) {
    std::size_t k = 0;
    for (const auto& e : j) {
      if (nested) {
        for (const auto& v : e) out[k++] = value_of(v);
      } else {
        out[k++] = value_of(e);
      }
    }
  };
  if (integers) {
    py::array_t<std::int64_t> out(shape);
    fill(out.mutable_data(), [](const nlohmann::json& v) { return v.get<std::int64_t>(); });
    return out;
  }
  py::array_t<double> out(shape);
  fill(out.mutable_data(), [](const nlohmann::json& v) {
    return v.is_null() ? std::numeric_limits<double>::quiet_NaN() : v.get<double>();
  });
  return out;
}

/// `j` as Python objects; with `arrays`, numeric arrays as numpy arrays (numeric_array).
/// A non-finite float is None, as report.json writes it (null).
py::object to_python(const nlohmann::json& j, bool arrays) {
  using Type = nlohmann::json::value_t;
  switch (j.type()) {
    case Type::boolean:
      return py::bool_(j.get<bool>());
    case Type::number_integer:
      return py::int_(j.get<std::int64_t>());
    case Type::number_unsigned:
      return py::int_(j.get<std::uint64_t>());
    case Type::number_float: {
      const double v = j.get<double>();
      return std::isfinite(v) ? py::object(py::float_(v)) : py::object(py::none());
    }
    case Type::string:
      return py::str(j.get_ref<const std::string&>());
    case Type::array: {
      if (arrays) {
        if (auto a = numeric_array(j)) return std::move(*a);
      }
      py::list out;
      for (const auto& e : j) out.append(to_python(e, arrays));
      return out;
    }
    case Type::object: {
      py::dict out;
      for (const auto& [key, value] : j.items()) out[py::str(key)] = to_python(value, arrays);
      return out;
    }
    default:
      return py::none();
  }
}

// ---------------------------------------------------------------------------------------
// Scene: the TOML text and the --set overrides, re-read through the CLI's reader at each set.

struct PyScene {
  std::string origin;  ///< the file, as messages name it
  std::string text;
  std::vector<std::string> overrides;
  Scene scene;
};

template <class F>
auto as_scene_error(F&& f) -> decltype(f()) {
  try {
    return f();
  } catch (const ScenePyError&) {
    throw;
  } catch (const InputError& e) {
    throw ScenePyError(e.what());
  }
}

PyScene scene_from_toml(const std::string& path) {
  return as_scene_error([&] {
    PyScene s;
    s.scene = load_scene(path);  // the CLI's messages for a missing or bad file
    std::ifstream in(path, std::ios::binary);
    std::stringstream buffer;
    buffer << in.rdbuf();
    s.origin = path;
    s.text = buffer.str();
    return s;
  });
}

PyScene scene_from_string(const std::string& text, const std::string& origin) {
  return as_scene_error([&] {
    PyScene s;
    s.scene = parse_scene(text, origin);
    s.origin = origin;
    s.text = text;
    return s;
  });
}

/// A TOML string, for a str inside a list or table (a str on its own is passed as typed).
std::string toml_string(const std::string& text) {
  std::string out = "\"";
  for (const char c : text) {
    const auto u = static_cast<unsigned char>(c);
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (u < 0x20 || u == 0x7f) {
      char escaped[8];
      std::snprintf(escaped, sizeof escaped, "\\u%04x", u);
      out += escaped;
    } else {
      out += c;
    }
  }
  return out + "\"";
}

/// A Python value as the TOML text after `--set key=`: a str as it is (the CLI reads it as
/// TOML, a bare word as a string), a bool, int or float as TOML writes it (a float in its
/// shortest round-trip form), a list or tuple as an array, a dict as an inline table.
std::string toml_text(const py::handle& handle, bool nested) {
  const auto value = py::reinterpret_borrow<py::object>(handle);
  if (py::isinstance<py::str>(value)) {
    const auto text = value.cast<std::string>();
    return nested ? toml_string(text) : text;
  }
  if (py::isinstance<py::bool_>(value) ||
      py::type::of(value).attr("__name__").cast<std::string>() == "bool_")  // numpy's bool
    return value.cast<bool>() ? "true" : "false";
  if (PyIndex_Check(value.ptr())) return py::str(py::int_(value)).cast<std::string>();
  if (PyFloat_Check(value.ptr()) || py::hasattr(value, "__float__"))
    return py::repr(py::float_(value)).cast<std::string>();
  if (py::isinstance<py::list>(value) || py::isinstance<py::tuple>(value)) {
    std::string out = "[";
    for (const auto& item : value) out += (out.size() > 1 ? ", " : "") + toml_text(item, true);
    return out + "]";
  }
  if (py::isinstance<py::dict>(value)) {
    std::string out = "{";
    for (const auto& [k, v] : value.cast<py::dict>())
      out += (out.size() > 1 ? ", " : "") + toml_string(py::str(k).cast<std::string>()) + " = " +
             toml_text(v, true);
    return out + "}";
  }
  throw py::type_error("Scene.set: " + py::repr(value).cast<std::string>() +
                       " is no scene value; give a str, bool, int, float, list or dict");
}

void scene_set(PyScene& s, const std::string& key, const py::handle& value) {
  std::vector<std::string> overrides = s.overrides;
  overrides.push_back(key + "=" + toml_text(value, false));
  Scene scene = as_scene_error([&] { return parse_scene(s.text, s.origin, overrides); });
  s.overrides = std::move(overrides);
  s.scene = std::move(scene);
}

// ---------------------------------------------------------------------------------------
// Packing: one packing, whose arrays numpy views without a copy.

struct PyPacking {
  Packing packing;
  bool vessel_known = false;  ///< packing.container is its vessel (a run's, or given to read)
  bool dump_types = false;    ///< a dump read without a scene: species are its types "1", "2"
  std::string source;         ///< the file it was read from, else empty
};

/// A read-only numpy view of `data` that keeps `owner` (the Python Packing) alive.
template <class T>
py::array view(const T* data, std::vector<py::ssize_t> shape, std::vector<py::ssize_t> strides,
               const py::object& owner) {
  py::array_t<T> out(std::move(shape), std::move(strides), data, owner);
  out.attr("flags").attr("writeable") = false;
  return out;
}

py::object container_dict(const PyPacking& p) {
  if (!p.vessel_known) return py::none();
  const Container& c = p.packing.container;
  py::dict out;
  if (c.is_cylinder()) {
    out["shape"] = "cylinder";
    out["diameter"] = c.diameter;
    out["height"] = c.height;
  } else {
    out["shape"] = "box";
    out["size"] = py::make_tuple(c.size.x(), c.size.y(), c.size.z());
    out["periodic"] = py::make_tuple(c.periodic[0], c.periodic[1], c.periodic[2]);
  }
  return out;
}

/// A Packing from arrays (copied): positions N×3, radii N, species N (indices into
/// species_names, default all 0 and one species "1"), ids N (default 1..N).
std::shared_ptr<PyPacking> packing_from_arrays(
    const py::array_t<double, py::array::c_style | py::array::forcecast>& positions,
    const py::array_t<double, py::array::c_style | py::array::forcecast>& radii,
    const std::optional<py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>>&
        species,
    const std::optional<std::vector<std::string>>& species_names,
    const std::optional<py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>>&
        ids) {
  if (positions.ndim() != 2 || positions.shape(1) != 3)
    throw InputError("Packing: positions must be an N×3 array");
  const auto n = positions.shape(0);
  auto check_length = [&](const py::array& a, const char* name) {
    if (a.ndim() != 1 || a.shape(0) != n)
      throw InputError(std::string("Packing: ") + name + " must be a 1-D array of " +
                       std::to_string(n) + " entries, one per position");
  };
  check_length(radii, "radii");
  auto p = std::make_shared<PyPacking>();
  p->packing.species_names = species_names.value_or(std::vector<std::string>{"1"});
  const auto count = static_cast<std::size_t>(n);
  p->packing.reserve(count);
  const double* x = positions.data();
  const double* r = radii.data();
  for (std::size_t i = 0; i < count; ++i) {
    std::uint16_t s = 0;
    if (species) {
      if (i == 0) check_length(*species, "species");
      const std::int64_t v = species->data()[i];
      if (v < 0 || v >= static_cast<std::int64_t>(p->packing.species_names.size()))
        throw InputError("Packing: species[" + std::to_string(i) + "] = " + std::to_string(v) +
                         " indexes no name of species_names (" +
                         std::to_string(p->packing.species_names.size()) + " names)");
      s = static_cast<std::uint16_t>(v);
    }
    p->packing.add(Vec3(x[3 * i], x[3 * i + 1], x[3 * i + 2]), r[i], s);
  }
  if (ids) {
    check_length(*ids, "ids");
    p->packing.id.assign(ids->data(), ids->data() + n);
  }
  return p;
}

// ---------------------------------------------------------------------------------------
// Progress: a Python callable, called with the GIL taken again, at most once per interval.

class PyProgress final : public Progress {
 public:
  PyProgress(py::object callback, double interval_s)
      : m_callback(std::move(callback)), m_interval(interval_s) {}

  void update(const ProgressState& s) override {
    const auto now = std::chrono::steady_clock::now();
    py::gil_scoped_acquire gil;
    // Ctrl-C while the run holds no GIL: Python's handler has only set a flag, seen here; the
    // KeyboardInterrupt unwinds the packer (the packers call update outside their parallel
    // loops), and nothing has been written.
    if (PyErr_CheckSignals() != 0) throw py::error_already_set();
    if (m_callback.is_none()) return;
    if (m_called && std::chrono::duration<double>(now - m_last).count() < m_interval) return;
    m_called = true;
    m_last = now;
    py::dict state;
    state["phase"] = s.phase;
    state["done"] = s.done;
    state["total"] = s.total;
    state["unit"] = s.unit;
    state["simulated_time"] =
        s.simulated_time ? py::object(py::float_(*s.simulated_time)) : py::object(py::none());
    state["max_speed"] =
        s.max_speed ? py::object(py::float_(*s.max_speed)) : py::object(py::none());
    state["rate"] = s.rate;
    state["rate_unit"] = s.rate_unit;
    state["eta_s"] = s.eta_s ? py::object(py::float_(*s.eta_s)) : py::object(py::none());
    m_callback(state);
  }

 private:
  py::object m_callback;
  double m_interval;
  bool m_called = false;
  std::chrono::steady_clock::time_point m_last{};
};

/// The OpenMP thread count for one call, restored after it.
class ThreadCount {
 public:
  explicit ThreadCount(const std::optional<int>& threads) : m_before(omp_get_max_threads()) {
    if (threads) omp_set_num_threads(*threads);
  }
  ~ThreadCount() { omp_set_num_threads(m_before); }
  ThreadCount(const ThreadCount&) = delete;
  ThreadCount& operator=(const ThreadCount&) = delete;

 private:
  int m_before;
};

std::uint64_t checked_seed(const py::handle& seed) {
  const std::string allowed =
      " is not a seed; allowed: a whole number from 0 to 18446744073709551615";
  if (!PyIndex_Check(seed.ptr()) || py::isinstance<py::bool_>(seed))
    throw InputError("seed=" + py::repr(seed).cast<std::string>() + allowed);
  const py::int_ value(py::reinterpret_borrow<py::object>(seed));
  const unsigned long long v = PyLong_AsUnsignedLongLong(value.ptr());
  if (PyErr_Occurred()) {
    PyErr_Clear();
    throw InputError("seed=" + py::repr(seed).cast<std::string>() + allowed);
  }
  return v;
}

// run(start=...): a path (str or os.PathLike) is read as `beadpack run --from` reads it; a
// Packing is placed as --from places a CSV file's spheres, and one read from a periodic
// run's dump keeps its box.
Packing start_packing(const py::object& start, const PyScene& scene) {
  if (py::isinstance<PyPacking>(start)) {
    const auto& given = start.cast<const PyPacking&>();
    const std::string origin = "start=<beadpack.Packing of " +
                               std::to_string(given.packing.size()) + " spheres" +
                               (given.source.empty() ? "" : " from " + given.source) + ">";
    Packing placed =
        app::place_start_packing(given.packing, scene.scene, origin, given.vessel_known);
    app::check_start_count(placed, scene.scene, origin);
    return placed;
  }
  if (py::isinstance<py::str>(start) || py::hasattr(start, "__fspath__")) {
    const auto path = py::module_::import("os").attr("fspath")(start).cast<std::string>();
    Packing read = app::read_start_packing(path, scene.scene);
    app::check_start_count(read, scene.scene, "start=" + path);
    return read;
  }
  throw InputError("start=" + py::repr(start).cast<std::string>() +
                   ": allowed: None, a packing file's path or a beadpack.Packing");
}

py::tuple run(const PyScene& scene, const std::string& method_text, const py::handle& seed_value,
              std::optional<int> threads, py::object progress, double progress_interval,
              const py::object& start, const py::object& out) {
  const Method method = parse_method(method_text);
  const std::uint64_t seed = checked_seed(seed_value);
  if (threads && (*threads < 1 || *threads > 256))
    throw InputError("threads=" + std::to_string(*threads) +
                     ": allowed: 1 to 256 OpenMP threads, or None for all cores");
  RunOptions options;
  Packing first;
  if (!start.is_none()) {
    if (method != Method::Ls)
      throw InputError("start=: only method=\"ls\" starts from a packing, not \"" + method_text +
                       "\"");
    first = start_packing(start, scene);
    options.start = std::cref(first);
  }
  std::string out_dir;
  if (!out.is_none()) {
    if (!py::isinstance<py::str>(out) && !py::hasattr(out, "__fspath__"))
      throw InputError("out=" + py::repr(out).cast<std::string>() +
                       ": allowed: None or a folder's path");
    out_dir = py::module_::import("os").attr("fspath")(out).cast<std::string>();
    if (out_dir.empty()) throw InputError("out=\"\": give a folder's path, or None");
  }
  // As `beadpack run` does: what the scene asks that no method can pack is the scene's error.
  try {
    app::check_runnable(scene.scene, method, options);
  } catch (const InputError& e) {
    throw ScenePyError(scene.origin + ": " + e.what());
  }
  PyProgress observer(std::move(progress), progress_interval);
  auto packing = std::make_shared<PyPacking>();
  nlohmann::json record;
  {
    py::gil_scoped_release release;
    ThreadCount thread_count(threads);
    // With out=, the run's files as `beadpack run --out` writes them (and its analysis).
    app::RunOutcome outcome =
        out_dir.empty()
            ? app::run_checked(scene.scene, method, seed, observer, options)
            : app::run_and_analyze(scene.scene, method, seed, observer, out_dir, options);
    packing->packing = std::move(outcome.result.packing);
    record = std::move(outcome.run);
  }
  packing->vessel_known = true;
  return py::make_tuple(packing, to_python(record, false));
}

/// Dump types "1".."k" (a dump read without a scene) named as the scene's species 1..k, as
/// `beadpack analyze DUMP --scene` reads them.
void name_dump_types(Packing& packing, const PyScene& scene, const std::string& origin) {
  if (packing.species_names.size() > scene.scene.species.size()) {
    std::string listed;
    for (std::size_t s = 0; s < scene.scene.species.size(); ++s)
      listed += (s ? ", " : "") + std::to_string(s + 1) + " = " + scene.scene.species[s].name;
    throw InputError(origin + ": dump type " + std::to_string(packing.species_names.size()) +
                     " has no species in the scene " + scene.origin + " (dump type t is species " +
                     "t of the scene: " + listed + ")");
  }
  packing.species_names.resize(0);
  for (std::size_t s = 0; s < scene.scene.species.size(); ++s)
    packing.species_names.push_back(scene.scene.species[s].name);
}

py::dict analyze(const PyPacking& p, const PyScene* scene, const std::string& container,
                 std::optional<double> gap, const py::object& observables,
                 const py::handle& seed_value) {
  const std::uint64_t seed = checked_seed(seed_value);
  const std::string origin = p.source.empty() ? "packing" : p.source;
  app::PackingRead in;
  in.packing = p.packing;
  if (p.vessel_known) in.own_box = p.packing.container;
  if (!scene && container.empty() && !in.own_box) {
    throw InputError("beadpack.analyze " + origin +
                     ": give the vessel with scene=Scene or container=\"cylinder:D,H\" | "
                     "\"box:LX,LY,LZ\" | \"periodic:LX,LY,LZ\" (a run's packing, or one read "
                     "with scene= or container=, carries its own)");
  }
  if (scene && p.dump_types) name_dump_types(in.packing, *scene, origin);
  const Scene* scene_of = scene ? &scene->scene : nullptr;
  app::place_in_vessel(in, origin, scene_of, container);
  AnalysisSettings settings = scene ? scene->scene.analysis : AnalysisSettings{};
  if (gap) settings.gap = app::checked_gap(*gap);
  if (!observables.is_none()) {
    std::string text;
    if (py::isinstance<py::str>(observables)) {
      text = observables.cast<std::string>();
    } else {
      for (const auto& o : observables)
        text += (text.empty() ? "" : ",") + py::str(o).cast<std::string>();
    }
    settings.observables = app::parse_observables(text);
  }
  nlohmann::json report;
  {
    py::gil_scoped_release release;
    const OverlapStatistics overlaps = overlap_statistics(in.packing, origin);
    check_overlaps(in.packing, overlaps, origin);
    report = app::packing_report(in.packing, overlaps, settings, seed);
  }
  if (!p.source.empty()) report["input"] = p.source;
  if (scene) report["scene"] = scene->origin;
  return to_python(report, true);
}

std::shared_ptr<PyPacking> read(const std::string& path, const PyScene* scene,
                                const std::string& container) {
  const Scene* scene_of = scene ? &scene->scene : nullptr;
  app::PackingRead in =
      app::read_packing_of_scene(path, scene_of, scene ? scene->origin : std::string());
  auto p = std::make_shared<PyPacking>();
  p->source = path;
  p->dump_types = in.dump && !scene;
  if (scene || !container.empty() || in.own_box) {
    app::place_in_vessel(in, path, scene_of, container);
    p->vessel_known = true;
  }
  p->packing = std::move(in.packing);
  return p;
}

}  // namespace

}  // namespace beadpack::python

PYBIND11_MODULE(beadpack, m) {
  using namespace beadpack;
  using namespace beadpack::python;
  m.doc() =
      "beadpack: sphere packings (dem, deposition, ls) of one scene and their analysis, "
      "through the code of the beadpack command line.";
  m.attr("__version__") = std::string(version());
  m.attr("revision") = std::string(git_revision());
  py::list method_list;
  for (const auto& [method, name] : methods) method_list.append(std::string(name));
  m.attr("methods") = method_list;

  static py::exception<InputError> input_error(m, "InputError", PyExc_ValueError);
  static py::exception<ScenePyError> scene_error(m, "SceneError", input_error.ptr());
  static py::exception<RunError> run_error(m, "RunError", PyExc_RuntimeError);
  input_error.doc() = "Bad input (a scene key, a packing file, an argument): the CLI's message";
  scene_error.doc() = "A bad scene (a key, a value, a set, a bed no method can pack)";
  run_error.doc() = "A run that could not reach a physical result";
  py::register_exception_translator([](std::exception_ptr error) {
    try {
      if (error) std::rethrow_exception(error);
    } catch (const ScenePyError& e) {
      PyErr_SetString(scene_error.ptr(), e.what());
    } catch (const SceneError& e) {
      PyErr_SetString(scene_error.ptr(), e.what());
    } catch (const InputError& e) {
      PyErr_SetString(input_error.ptr(), e.what());
    } catch (const RunError& e) {
      PyErr_SetString(run_error.ptr(), e.what());
    } catch (const OutputError& e) {
      PyErr_SetString(PyExc_OSError, e.what());
    } catch (const Interrupted&) {
      PyErr_SetNone(PyExc_KeyboardInterrupt);
    }
  });

  py::class_<PyScene>(m, "Scene",
                      "A validated scene: a TOML file and the overrides set() gave, read by the "
                      "CLI's scene reader")
      .def_static("from_toml", &scene_from_toml, py::arg("path"),
                  "Reads and validates a scene file")
      .def_static("from_string", &scene_from_string, py::arg("text"),
                  py::arg("origin") = "<string>", "Reads and validates scene TOML text")
      .def("set", &scene_set, py::arg("key"), py::arg("value"),
           "Overrides one key as `beadpack run --set key=value` does, with the same validation "
           "and messages (SceneError); a str is read as the text after '=' is")
      .def("copy", [](const PyScene& s) { return s; })
      .def_property_readonly("name", [](const PyScene& s) { return s.scene.name; })
      .def_property_readonly("path", [](const PyScene& s) { return s.origin; })
      .def_property_readonly("overrides", [](const PyScene& s) { return s.overrides; })
      .def(
          "to_toml", [](const PyScene& s) { return scene_to_toml(s.scene); },
          "The scene with every default filled in, as TOML")
      .def(
          "to_dict", [](const PyScene& s) { return to_python(scene_to_json(s.scene), false); },
          "The scene with every default filled in, as run.json's \"scene\" holds it")
      .def("__repr__", [](const PyScene& s) {
        return "<beadpack.Scene '" + s.scene.name + "' from " + s.origin +
               (s.overrides.empty() ? "" : " with " + std::to_string(s.overrides.size()) + " set") +
               ">";
      });

  py::class_<PyPacking, std::shared_ptr<PyPacking>>(
      m, "Packing",
      "Spheres in a vessel. positions (N×3, m), radii (N, m), species (N, indices into "
      "species_names) and ids are read-only numpy views of the packing's own storage (no "
      "copy; np.array(...) for one to change)")
      .def(py::init(&packing_from_arrays), py::arg("positions"), py::arg("radii"),
           py::arg("species") = py::none(), py::arg("species_names") = py::none(),
           py::arg("ids") = py::none(),
           "A packing from arrays (copied); its vessel is given to analyze()")
      .def_property_readonly(
          "positions",
          [](py::object self) {
            const auto& p = self.cast<const PyPacking&>().packing;
            const auto n = static_cast<py::ssize_t>(p.size());
            return view<double>(
                p.x.empty() ? nullptr : p.x.front().data(), {n, 3},
                {static_cast<py::ssize_t>(sizeof(Vec3)), static_cast<py::ssize_t>(sizeof(double))},
                self);
          })
      .def_property_readonly("radii",
                             [](py::object self) {
                               const auto& p = self.cast<const PyPacking&>().packing;
                               return view<double>(p.r.data(), {static_cast<py::ssize_t>(p.size())},
                                                   {sizeof(double)}, self);
                             })
      .def_property_readonly("species",
                             [](py::object self) {
                               const auto& p = self.cast<const PyPacking&>().packing;
                               return view<std::uint16_t>(p.species.data(),
                                                          {static_cast<py::ssize_t>(p.size())},
                                                          {sizeof(std::uint16_t)}, self);
                             })
      .def_property_readonly("ids",
                             [](py::object self) {
                               const auto& p = self.cast<const PyPacking&>().packing;
                               return view<std::int64_t>(p.id.data(),
                                                         {static_cast<py::ssize_t>(p.size())},
                                                         {sizeof(std::int64_t)}, self);
                             })
      .def_property_readonly("species_names",
                             [](const PyPacking& p) { return p.packing.species_names; })
      .def_property_readonly("container", &container_dict,
                             "The vessel as a dict (shape, diameter and height, or size and "
                             "periodic), None when not known yet")
      .def_property_readonly("source", [](const PyPacking& p) { return p.source; })
      .def(
          "write",
          [](const PyPacking& p, const std::string& path) {
            if (!p.vessel_known && packing_format_for_path(path) != PackingFormat::Csv)
              throw InputError(path + ": a packing without a vessel can only be written as CSV");
            write_packing_file(path, p.packing);
          },
          py::arg("path"), "Writes CSV, LAMMPS dump or VTK by the extension, as run does")
      .def("__len__", [](const PyPacking& p) { return p.packing.size(); })
      .def("__repr__", [](const PyPacking& p) {
        return "<beadpack.Packing of " + std::to_string(p.packing.size()) + " spheres" +
               (p.source.empty() ? "" : " from " + p.source) + ">";
      });

  m.def("run", &run, py::arg("scene"), py::arg("method") = "dem", py::arg("seed") = 1,
        py::arg("threads") = py::none(), py::arg("progress") = py::none(),
        py::arg("progress_interval") = 1.0, py::kw_only(), py::arg("start") = py::none(),
        py::arg("out") = py::none(),
        "Packs `scene` with `method` (dem, deposition, ls) and `seed`, as `beadpack run` does; "
        "returns (Packing, run record: what run.json holds, as a dict). `threads`: OpenMP "
        "threads for this call (None: all cores). `progress(state: dict)` is called at most "
        "once per `progress_interval` seconds with the GIL held; the run itself releases it. "
        "`start` (ls only, as `--from`): a packing file's path or a Packing to grow from. "
        "`out`: a folder to write the run's files into, as `--out` (packing.csv, .vtk, .dump, "
        "run.json, report.json).");
  m.def(
      "analyze",
      [](const PyPacking& p, const PyScene* scene, const std::optional<std::string>& container,
         std::optional<double> gap, const py::object& observables, const py::handle& seed) {
        return analyze(p, scene, container.value_or(""), gap, observables, seed);
      },
      py::arg("packing"), py::kw_only(), py::arg("scene") = py::none(),
      py::arg("container") = py::none(), py::arg("gap") = py::none(),
      py::arg("observables") = py::none(), py::arg("seed") = 1,
      "The analysis `beadpack analyze` writes as report.json, as a dict with numpy arrays for "
      "its series (profiles, histograms). The vessel: `container` (\"cylinder:D,H\", "
      "\"box:LX,LY,LZ\", \"periodic:LX,LY,LZ\"), else the packing's own, else the scene's; "
      "`gap` (m) and `observables` (\"all\", \"windows,rdf\" or a list) override the scene's "
      "[analysis].");
  m.def(
      "read",
      [](const std::string& path, const PyScene* scene,
         const std::optional<std::string>& container) {
        return read(path, scene, container.value_or(""));
      },
      py::arg("path"), py::kw_only(), py::arg("scene") = py::none(),
      py::arg("container") = py::none(),
      "Reads a packing CSV or a LAMMPS/LIGGGHTS dump as `beadpack analyze` does: with `scene` "
      "dump type t is its species t and the vessel its container; `container` gives the "
      "vessel (a dump periodic along x, y and z carries its own)");
}
