// odolab.drive and odolab.Recording.
#include <memory>
#include <sstream>

#include "mapper/base/input_error.h"
#include "tools/cli/drive.h"
#include "tools/cli/output_set.h"
#include "tools/python/py_common.h"

namespace odolab::python {
namespace {

struct PyRecording {
  std::shared_ptr<const tools::DriveRecord> record;
  py::object scans;  // the list of LaserScan, made on first use
};

// Rows of 'columns' per sample, as float64.
template <typename Sample, typename Fill>
py::array_t<double> Table(const std::vector<Sample>& samples, int columns, Fill fill) {
  py::array_t<double> table(
      {static_cast<py::ssize_t>(samples.size()), static_cast<py::ssize_t>(columns)});
  double* out = table.mutable_data();
  for (const Sample& sample : samples) {
    fill(sample, out);
    out += columns;
  }
  return table;
}

template <typename Sample>
py::array_t<double> PoseTable(const std::vector<Sample>& samples) {
  return Table(samples, 4, [](const Sample& s, double* row) {
    row[0] = s.stamp_s;
    row[1] = s.pose.x_m;
    row[2] = s.pose.y_m;
    row[3] = s.pose.yaw_rad;
  });
}

// The drive script of 'script': a path or name (str, os.PathLike), or a list of step dicts.
void SetScript(const py::handle& script, tools::DriveOptions& options) {
  if (py::isinstance<py::str>(script) || py::hasattr(script, "__fspath__")) {
    options.script = py::str(py::module_::import("os").attr("fspath")(script)).cast<std::string>();
    return;
  }
  if (!py::isinstance<py::list>(script) && !py::isinstance<py::tuple>(script)) {
    throw base::InputError("script", 0, "",
                           "expected a drive script's path or name, or a list of step dicts");
  }
  // JSON is YAML (flow style), one step per line so that a message's line is its step's
  // (line 2 is step 0).
  std::string text = "{\"steps\": [\n";
  int i = 0;
  for (const py::handle step : script) {
    text += (i > 0 ? ",\n" : "") + PythonToJson(step, "script[" + std::to_string(i) + "]").dump();
    ++i;
  }
  text += "\n]}\n";
  options.script_text = text;
}

const char* const kRecordingDoc = R"(What a drive recorded, as `odolab drive` writes it.

encoders: numpy (N, 3) float64, columns t_s, left_ticks, right_ticks (the int32 counters of
turtlebot3_msgs/SensorState at 30 Hz; they wrap around). gyro: (M, 3), t_s, yaw_rate_radps,
true_yaw_rate_radps (the IMU's gyro at 200 Hz, and the truth). truth: (N, 4), t_s, x_m, y_m, yaw_rad:
the true base_link pose in the world at each encoder sample. odometry: (N, 4), the same columns:
the robot software's wheel odometry (nominal radius and separation) in the world frame, starting
at the true start pose. scans: list of LaserScan. summary: summary.json as a dict; config: the
resolved configuration (its "config"). save(dir) writes the CLI's files, byte for byte.)";

}  // namespace

void BindDrive(py::module_& m) {
  py::class_<PyRecording>(m, "Recording", kRecordingDoc)
      .def_property_readonly(
          "encoders",
          [](const PyRecording& r) {
            return Table(r.record->encoders, 3, [](const base::EncoderSample& s, double* row) {
              row[0] = s.stamp_s;
              row[1] = s.left_ticks;
              row[2] = s.right_ticks;
            });
          },
          "(N, 3): t_s, left_ticks, right_ticks")
      .def_property_readonly(
          "gyro",
          [](const PyRecording& r) {
            return Table(r.record->gyro, 3, [](const sim::GyroReading& g, double* row) {
              row[0] = g.sample.stamp_s;
              row[1] = g.sample.yaw_rate_radps;
              row[2] = g.true_yaw_rate_radps;
            });
          },
          "(M, 3): t_s, yaw_rate_radps, true_yaw_rate_radps (the IMU's gyro at 200 Hz)")
      .def_property_readonly(
          "truth", [](const PyRecording& r) { return PoseTable(r.record->truth); },
          "(N, 4): t_s, x_m, y_m, yaw_rad of base_link, true")
      .def_property_readonly(
          "odometry", [](const PyRecording& r) { return PoseTable(r.record->odometry); },
          "(N, 4): t_s, x_m, y_m, yaw_rad of base_link by wheel odometry")
      .def_property_readonly(
          "scans",
          [](PyRecording& r) {
            if (!r.scans) {
              py::list scans;
              for (const tools::RecordedScan& s : r.record->scans) {
                scans.append(PyLaserScan{s.scan, s.true_lidar_pose, s.true_base_pose});
              }
              r.scans = std::move(scans);
            }
            return r.scans;
          },
          "list of LaserScan, in time order")
      .def_property_readonly(
          "summary",
          [](const PyRecording& r) { return JsonToPython(tools::DriveSummaryJson(*r.record)); },
          "summary.json as a dict")
      .def_property_readonly(
          "config",
          [](const PyRecording& r) {
            return JsonToPython(tools::DriveSummaryJson(*r.record)["config"]);
          },
          "the resolved configuration: world, robot (true and nominal), overrides, seed, dt_s")
      .def(
          "save",
          [](const PyRecording& r, const py::handle& dir) {
            const std::string path =
                py::str(py::module_::import("os").attr("fspath")(dir)).cast<std::string>();
            const std::shared_ptr<const tools::DriveRecord> record = r.record;
            py::gil_scoped_release release;
            tools::OutputSet files(path, tools::DriveFileNames(), nullptr, "dir");
            for (const auto& [name, contents] : tools::DriveFiles(*record)) {
              files.Write(name, contents);
            }
            files.Commit();
          },
          py::arg("dir"),
          "Writes encoders.csv, gyro.csv, truth.csv, odometry.csv, scans.jsonl, beacons.csv (a "
          "world with beacons) and summary.json into dir, as `odolab drive --out dir` does (all "
          "or none).")
      .def("__repr__", [](const PyRecording& r) {
        std::ostringstream text;
        text << "<odolab.Recording " << r.record->result.duration_s << " s, "
             << r.record->encoders.size() << " encoder samples, " << r.record->scans.size()
             << " scans>";
        return text.str();
      });

  m.def(
      "drive",
      [](const std::string& world, const py::object& script, const std::string& robot,
         std::uint64_t seed, const py::dict& overrides, double dt, double max_duration) {
        tools::DriveOptions options;
        options.world = world;
        options.robot = robot;
        options.seed = seed;
        options.overrides = ToOverrides(overrides);
        options.dt_s = dt;
        options.max_duration_s = max_duration;
        if (!(dt >= 1e-5 && dt <= 0.02)) {
          throw base::InputError("dt", 0, "", "must lie in [1e-05, 0.02] s");
        }
        if (!(max_duration > 0.0)) throw base::InputError("max_duration", 0, "", "must be > 0");
        SetScript(script, options);
        auto record = RunInterruptible([&](const tools::CancelToken* cancel) {
          tools::DriveOptions run = options;
          run.cancel = cancel;
          return std::make_shared<const tools::DriveRecord>(tools::RecordDrive(run));
        });
        return PyRecording{std::move(record), py::object()};
      },
      py::arg("world"), py::arg("script"), py::arg("robot") = "waffle_pi", py::arg("seed") = 1,
      py::arg("overrides") = py::dict(), py::arg("dt") = 0.005, py::arg("max_duration") = 3600.0,
      R"(Runs a drive script in a world, as `odolab drive`, and returns the Recording.

world: a shipped world's name or a .yaml path. script: a drive script's name ("lab_loop") or
path, or the list of its steps as dicts ([{"straight_m": 1.0, "speed_mps": 0.2},
{"rotate_turns": 1}]; README "Drive scripts"). robot: a preset name or path. seed: the run's seed. overrides:
{key: value} as --set takes them. dt: the physics step (s). max_duration: simulated s.
Releases the GIL; Ctrl-C stops it (KeyboardInterrupt). Raises InputError for bad input.
A robot that got stuck ends the record there (summary["incidents"]["stuck"]).)");
}

}  // namespace odolab::python
