// odolab.calibrate and odolab.sweep: the CLI's experiments with the CLI's own flags, so that a
// result equals `odolab calibrate ... --json` (or sweep.json) for the same options.
#include <sstream>

#include "mapper/base/input_error.h"
#include "tools/cli/cli_app.h"
#include "tools/python/py_common.h"

namespace odolab::python {
namespace {

// A Python value as one flag's text: str(value), a bool's flag given alone.
std::string FlagText(const py::handle& value, const std::string& name) {
  if (py::isinstance<py::str>(value)) return value.cast<std::string>();
  if (value.is_none()) throw base::InputError(name, 0, "", "has no value (None)");
  const nlohmann::json json = PythonToJson(value, name);
  if (!json.is_number()) throw base::InputError(name, 0, "", "expected a number or a string");
  return json.dump();
}

// Appends 'options' (python_name=value) as the CLI's flags (--python-name VALUE; True: the
// flag alone; False: nothing).
void AppendOptions(const py::dict& options, std::vector<std::string>& args) {
  for (const auto& [key, value] : options) {
    std::string name = py::str(key).cast<std::string>();
    std::string flag = "--" + name;
    for (char& c : flag) c = c == '_' ? '-' : c;
    if (py::isinstance<py::bool_>(value)) {
      if (value.cast<bool>()) args.push_back(flag);
      continue;
    }
    args.push_back(flag);
    args.push_back(FlagText(value, name));
  }
}

void AppendCommon(std::vector<std::string>& args, int trials, std::uint64_t seed,
                  const py::dict& overrides, const py::object& world, const py::object& robot,
                  int jobs) {
  args.insert(args.end(), {"--trials", std::to_string(trials), "--seed", std::to_string(seed),
                           "--jobs", std::to_string(jobs)});
  if (!world.is_none()) args.insert(args.end(), {"--world", py::str(world).cast<std::string>()});
  if (!robot.is_none()) args.insert(args.end(), {"--robot", py::str(robot).cast<std::string>()});
  for (const std::string& set : ToSetTexts(overrides)) args.insert(args.end(), {"--set", set});
}

py::object Run(const std::vector<std::string>& args) {
  return JsonToPython(RunInterruptible([&](const tools::CancelToken* cancel) {
    std::ostringstream log;
    return tools::RunCommandForResult(args, log, cancel);
  }));
}

}  // namespace

void BindExperiments(py::module_& m) {
  m.def(
      "calibrate",
      [](const std::string& experiment, int trials, std::uint64_t seed, const py::dict& overrides,
         const py::object& world, const py::object& robot, int jobs, const py::kwargs& options) {
        std::vector<std::string> args = {"calibrate", experiment};
        AppendCommon(args, trials, seed, overrides, world, robot, jobs);
        AppendOptions(options, args);
        return Run(args);
      },
      py::arg("experiment"), py::arg("trials") = 5, py::arg("seed") = 1,
      py::arg("overrides") = py::dict(), py::arg("world") = py::none(),
      py::arg("robot") = py::none(), py::arg("jobs") = 0,
      R"(Runs a calibration experiment; returns the dict `odolab calibrate EXPERIMENT --json` prints.

experiment: "radius" (drive straight, r = 2 x / sum(dphi_r + dphi_l)), "separation" (in-place
turns) or "umbmark" (Borenstein's square). trials, seed, overrides ({key: value}, as --set),
world (default calibration_hall), robot (default waffle_pi), jobs (threads; 0: all cores).
**options: the command's other flags, named with _ for - (distance=10.0, speed=0.2,
stop_by="truth", tape_noise=0.0, turns=10, yaw_rate=0.5, pointer_noise=0.0, start_jitter=0.05,
side=4.0, iterations=1, breakdown=True, radius_from_estimate=True, integration="exact_arc");
units as `odolab calibrate --help` states them. Releases the GIL; Ctrl-C stops it
(KeyboardInterrupt). Raises InputError for a bad option or input.)");

  m.def(
      "sweep",
      [](const std::string& experiment, const py::dict& vary, const py::object& out, int trials,
         std::uint64_t seed, const py::dict& overrides, const py::object& world,
         const py::object& robot, int jobs, const py::object& shard) {
        std::vector<std::string> args = {"sweep", "--experiment", experiment};
        for (const auto& [key, values] : vary) {
          const std::string name = py::str(key).cast<std::string>();
          std::string text;
          if (py::isinstance<py::str>(values)) {
            text = values.cast<std::string>();
          } else if (py::isinstance<py::sequence>(values)) {
            for (const py::handle v : values) {
              if (!text.empty()) text.append(",");
              text.append(FlagText(v, name));
            }
          } else {
            throw base::InputError("vary", 0, name, "expected a list of values");
          }
          // Appended a piece at a time (g++ 12 warns falsely about a chained operator+ here).
          std::string axis = name;
          axis.append("=").append(text);
          args.push_back("--vary");
          args.push_back(std::move(axis));
        }
        AppendCommon(args, trials, seed, overrides, world, robot, jobs);
        if (!shard.is_none())
          args.insert(args.end(), {"--shard", py::str(shard).cast<std::string>()});
        args.insert(
            args.end(),
            {"--out", py::str(py::module_::import("os").attr("fspath")(out)).cast<std::string>()});
        return Run(args);
      },
      py::arg("experiment"), py::arg("vary"), py::arg("out"), py::arg("trials") = 5,
      py::arg("seed") = 1, py::arg("overrides") = py::dict(), py::arg("world") = py::none(),
      py::arg("robot") = py::none(), py::arg("jobs") = 0, py::arg("shard") = py::none(),
      R"(An experiment's bias across a grid of parameters, as `odolab sweep`; returns sweep.json as a dict.

vary: {key: [values]} (one axis per key: a grid), e.g. {"robot.wheel_radius_left": [0.0325,
0.033]}. out: the folder for trials.csv, sweep.csv, sweep.md, sweep.png and sweep.json.
shard: "K/N" runs one slice (join with sweep_merge). The rest as calibrate. Its "rows" hold one
dict per grid point: mean_m, std_m, ci95_lo_m, ci95_hi_m, truth_m, bias_m, relative_bias, ...)");

  m.def(
      "sweep_merge",
      [](const std::vector<std::string>& parts, const py::object& out) {
        std::vector<std::string> args = {
            "sweep", "merge", "--out",
            py::str(py::module_::import("os").attr("fspath")(out)).cast<std::string>()};
        args.insert(args.end(), parts.begin(), parts.end());
        return Run(args);
      },
      py::arg("parts"), py::arg("out"),
      "Joins the shards' folders of one sweep into out, as `odolab sweep merge`; returns "
      "sweep.json as a dict.");
}

}  // namespace odolab::python
