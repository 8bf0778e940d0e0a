// What the Python module's bindings share: the InputError exception, conversions between Python
// values and odolab's (overrides, poses, JSON results as dicts), the LaserScan object, and
// running a long call with the GIL released so that Ctrl-C stops it (KeyboardInterrupt).
#ifndef ODOLAB_TOOLS_PYTHON_PY_COMMON_H_
#define ODOLAB_TOOLS_PYTHON_PY_COMMON_H_

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <chrono>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "mapper/base/messages.h"
#include "mapper/base/pose2.h"
#include "tools/lab/cancel.h"
#include "tools/lab/run_setup.h"

namespace odolab::python {

namespace py = pybind11;

// A LaserScan as Python sees it: the message and, for a simulated scan, the truth of when its
// first beam fired (which a robot never has).
struct PyLaserScan {
  base::LaserScan scan;
  std::optional<base::Pose2> true_lidar_pose;  // base_scan in the world
  std::optional<base::Pose2> true_base_pose;   // base_link in the world
};

// Registers odolab.InputError (a ValueError with file, line, key and message) and its
// translation from base::InputError; Cancelled becomes KeyboardInterrupt.
void RegisterErrors(py::module_& m);

// 'overrides' ({"robot.wheel_radius_left": 0.0325, "lidar.noise": "none"}) as --set takes them,
// in the dict's order. A value may be a str (YAML text, as after --set KEY=), a bool, a number or
// a list of them. Throws base::InputError naming 'overrides' and the key.
std::vector<tools::Override> ToOverrides(const py::dict& overrides);
// The same as "KEY=VALUE" texts.
std::vector<std::string> ToSetTexts(const py::dict& overrides);

// A pose from (x_m, y_m, yaw_rad); throws base::InputError naming 'what' otherwise.
base::Pose2 ToPose(const py::handle& pose, const std::string& what);
py::tuple FromPose(const base::Pose2& pose);

// JSON values to Python ones (objects to dicts, arrays to lists, null to None) and back.
py::object JsonToPython(const nlohmann::json& value);
nlohmann::json PythonToJson(const py::handle& value, const std::string& where);

// Runs 'work(token)' on a worker thread with the GIL released, checking for Ctrl-C every 50 ms:
// a signal cancels the token, and once the worker has stopped, the call raises
// KeyboardInterrupt. The worker must not touch Python objects.
template <typename Work>
auto RunInterruptible(Work&& work) -> decltype(work(nullptr)) {
  using Result = decltype(work(nullptr));
  tools::CancelToken token;
  std::optional<Result> result;
  std::exception_ptr error;
  std::mutex mutex;
  std::condition_variable finished;
  bool done = false;
  std::thread worker([&] {
    try {
      result.emplace(work(&token));
    } catch (...) {
      error = std::current_exception();
    }
    const std::lock_guard<std::mutex> lock(mutex);
    done = true;
    finished.notify_one();
  });
  bool interrupted = false;
  while (true) {
    {
      py::gil_scoped_release release;
      std::unique_lock<std::mutex> lock(mutex);
      if (finished.wait_for(lock, std::chrono::milliseconds(50), [&] { return done; })) break;
    }
    if (!interrupted && PyErr_CheckSignals() != 0) {
      interrupted = true;  // the KeyboardInterrupt (or the handler's own exception) is pending
      token.Cancel();
    }
  }
  worker.join();
  if (interrupted) throw py::error_already_set();
  if (error) std::rethrow_exception(error);
  return std::move(*result);
}

// The bindings, one file each.
void BindScan(py::module_& m);
void BindDrive(py::module_& m);
void BindSimulator(py::module_& m);
void BindMapper(py::module_& m);
void BindExperiments(py::module_& m);

}  // namespace odolab::python

#endif  // ODOLAB_TOOLS_PYTHON_PY_COMMON_H_
