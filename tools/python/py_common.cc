#include "tools/python/py_common.h"

#include <cmath>

#include "mapper/base/input_error.h"

namespace odolab::python {
namespace {

// The odolab.InputError type, made once at import.
PyObject* g_input_error = nullptr;

const char* const kInputErrorDoc =
    "Bad input: a world, robot, script or map file, an override, an option.\n\n"
    "A ValueError whose str() is the CLI's message (\"FILE:LINE: KEY: what is wrong\"), with\n"
    "the parts as attributes: file (the file, or the option, e.g. 'overrides' or 'pose'),\n"
    "line (1-based; 0 when there is none), key (the key within it; '' when there is none) and\n"
    "message (what is wrong).";

}  // namespace

void RegisterErrors(py::module_& m) {
  g_input_error =
      PyErr_NewExceptionWithDoc("odolab.InputError", kInputErrorDoc, PyExc_ValueError, nullptr);
  if (g_input_error == nullptr) throw py::error_already_set();
  m.add_object("InputError", py::handle(g_input_error));
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const base::InputError& e) {
      py::object error = py::reinterpret_borrow<py::object>(g_input_error)(e.what());
      error.attr("file") = e.file();
      error.attr("line") = e.line();
      error.attr("key") = e.key();
      error.attr("message") = e.message();
      PyErr_SetObject(g_input_error, error.ptr());
    } catch (const tools::Cancelled& e) {
      PyErr_SetString(PyExc_KeyboardInterrupt, e.what());
    }
  });
}

namespace {

// One override value as the YAML text --set takes.
std::string OverrideText(const py::handle& value, const std::string& key) {
  if (py::isinstance<py::str>(value)) return value.cast<std::string>();
  if (value.is_none()) throw base::InputError("overrides", 0, key, "has no value (None)");
  return PythonToJson(value, key).dump();  // JSON is YAML: true, 0.0325, [1, 2]
}

}  // namespace

std::vector<tools::Override> ToOverrides(const py::dict& overrides) {
  std::vector<tools::Override> result;
  for (const auto& [key, value] : overrides) {
    if (!py::isinstance<py::str>(key)) {
      throw base::InputError("overrides", 0, py::str(key).cast<std::string>(),
                             "keys are strings such as 'robot.wheel_radius_left'");
    }
    const std::string name = key.cast<std::string>();
    if (name == "seed") {
      throw base::InputError("overrides", 0, "seed", "give the seed as seed=, not an override");
    }
    result.push_back({name, OverrideText(value, name)});
  }
  return result;
}

std::vector<std::string> ToSetTexts(const py::dict& overrides) {
  std::vector<std::string> texts;
  for (const tools::Override& o : ToOverrides(overrides)) texts.push_back(o.key + "=" + o.value);
  return texts;
}

base::Pose2 ToPose(const py::handle& pose, const std::string& what) {
  if (!py::isinstance<py::sequence>(pose) || py::isinstance<py::str>(pose) || py::len(pose) != 3) {
    throw base::InputError(what, 0, "", "expected (x_m, y_m, yaw_rad)");
  }
  base::Pose2 result;
  double* parts[] = {&result.x_m, &result.y_m, &result.yaw_rad};
  const py::sequence sequence = py::reinterpret_borrow<py::sequence>(pose);
  for (int i = 0; i < 3; ++i) {
    try {
      *parts[i] = sequence[i].cast<double>();
    } catch (const py::cast_error&) {
      throw base::InputError(what, 0, "", "expected (x_m, y_m, yaw_rad) as numbers");
    }
    if (!std::isfinite(*parts[i])) throw base::InputError(what, 0, "", "must be finite");
  }
  return result;
}

py::tuple FromPose(const base::Pose2& pose) {
  return py::make_tuple(pose.x_m, pose.y_m, pose.yaw_rad);
}

py::object JsonToPython(const nlohmann::json& value) {
  switch (value.type()) {
    case nlohmann::json::value_t::null:
      return py::none();
    case nlohmann::json::value_t::boolean:
      return py::bool_(value.get<bool>());
    case nlohmann::json::value_t::number_integer:
      return py::int_(value.get<std::int64_t>());
    case nlohmann::json::value_t::number_unsigned:
      return py::int_(value.get<std::uint64_t>());
    case nlohmann::json::value_t::number_float:
      return py::float_(value.get<double>());
    case nlohmann::json::value_t::string:
      return py::str(value.get<std::string>());
    case nlohmann::json::value_t::array: {
      py::list list;
      for (const nlohmann::json& item : value) list.append(JsonToPython(item));
      return list;
    }
    case nlohmann::json::value_t::object: {
      py::dict dict;
      for (const auto& [key, item] : value.items()) dict[py::str(key)] = JsonToPython(item);
      return dict;
    }
    default:
      return py::none();  // binary and discarded values: none in odolab's results
  }
}

nlohmann::json PythonToJson(const py::handle& value, const std::string& where) {
  if (value.is_none()) return nullptr;
  if (py::isinstance<py::bool_>(value)) return value.cast<bool>();
  if (py::isinstance<py::int_>(value)) {
    try {
      return value.cast<std::int64_t>();
    } catch (const py::cast_error&) {
      return value.cast<std::uint64_t>();
    }
  }
  if (py::isinstance<py::float_>(value)) return value.cast<double>();
  if (py::isinstance<py::str>(value)) return value.cast<std::string>();
  if (py::isinstance<py::dict>(value)) {
    nlohmann::json object = nlohmann::json::object();
    for (const auto& [key, item] : py::reinterpret_borrow<py::dict>(value)) {
      const std::string name = py::str(key).cast<std::string>();
      object[name] = PythonToJson(item, where + "." + name);
    }
    return object;
  }
  if (py::isinstance<py::list>(value) || py::isinstance<py::tuple>(value)) {
    nlohmann::json array = nlohmann::json::array();
    int i = 0;
    for (const py::handle item : value) {
      array.push_back(PythonToJson(item, where + "[" + std::to_string(i++) + "]"));
    }
    return array;
  }
  // numpy scalars and anything else with a float value.
  if (py::hasattr(value, "__float__")) return value.cast<double>();
  throw base::InputError(where, 0, "",
                         "cannot take a " +
                             py::str(value.get_type().attr("__name__")).cast<std::string>() +
                             " (expected a number, a string, a bool, a list or a dict)");
}

}  // namespace odolab::python
