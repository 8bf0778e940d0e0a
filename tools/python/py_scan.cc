// odolab.LaserScan and odolab.scan.
#include <cmath>
#include <limits>

#include "tools/cli/scan_command.h"
#include "tools/python/py_common.h"

namespace odolab::python {
namespace {

// The ranges as float64, +inf (nothing within range) as NaN.
py::array_t<double> Ranges(const base::LaserScan& scan) {
  py::array_t<double> ranges(static_cast<py::ssize_t>(scan.ranges_m.size()));
  double* out = ranges.mutable_data();
  for (std::size_t i = 0; i < scan.ranges_m.size(); ++i) {
    const float r = scan.ranges_m[i];
    out[i] = std::isinf(r) && r > 0.0f ? std::numeric_limits<double>::quiet_NaN() : r;
  }
  return ranges;
}

py::object OptionalPose(const std::optional<base::Pose2>& pose) {
  return pose ? py::object(FromPose(*pose)) : py::object(py::none());
}

const char* const kLaserScanDoc =
    R"(One LiDAR revolution, laid out as sensor_msgs/LaserScan in the frame base_scan.

Beam i points at angle_min + i * angle_increment (rad, counter-clockwise in base_scan) and was
measured at stamp + i * time_increment (s). ranges (m, numpy float64) holds NaN where the beam
had no return (nothing within range_max); a range outside [range_min, range_max] is no reading.
For a simulated scan, true_lidar_pose is the true (x_m, y_m, yaw_rad) of base_scan in the world
when beam 0 fired, and true_base_pose that of base_link: the simulator's truth, which a robot
never has. A scan built in Python (LaserScan(ranges, ...)) has neither; there NaN is "no
reading" and +inf "nothing within range_max" (which the default mapper clears along).)";

}  // namespace

void BindScan(py::module_& m) {
  py::class_<PyLaserScan>(m, "LaserScan", kLaserScanDoc)
      .def(py::init([](const py::array_t<double, py::array::c_style | py::array::forcecast>& ranges,
                       double angle_min, double angle_increment, double range_min, double range_max,
                       double time_increment, double scan_time, double stamp) {
             if (ranges.ndim() != 1) {
               throw base::InputError("ranges", 0, "", "expected a 1-D array of ranges (m)");
             }
             PyLaserScan s;
             s.scan.ranges_m.assign(ranges.data(), ranges.data() + ranges.size());
             s.scan.angle_min_rad = angle_min;
             s.scan.angle_increment_rad = angle_increment;
             s.scan.range_min_m = range_min;
             s.scan.range_max_m = range_max;
             s.scan.time_increment_s = time_increment;
             s.scan.scan_time_s = scan_time;
             s.scan.stamp_s = stamp;
             return s;
           }),
           py::arg("ranges"), py::arg("angle_min") = 0.0,
           py::arg("angle_increment") = 2.0 * M_PI / 360.0, py::arg("range_min") = 0.12,
           py::arg("range_max") = 3.5, py::arg("time_increment") = 0.0, py::arg("scan_time") = 0.0,
           py::arg("stamp") = 0.0,
           "A scan from your own ranges (m), e.g. a real robot's; the defaults are the LDS-01's. "
           "Ranges are kept as float32, as sensor_msgs/LaserScan holds them.")
      .def_property_readonly(
          "ranges", [](const PyLaserScan& s) { return Ranges(s.scan); },
          "ranges (m), numpy float64; NaN for no return")
      .def_property_readonly(
          "angles",
          [](const PyLaserScan& s) {
            py::array_t<double> angles(static_cast<py::ssize_t>(s.scan.ranges_m.size()));
            double* out = angles.mutable_data();
            for (std::size_t i = 0; i < s.scan.ranges_m.size(); ++i) {
              out[i] = s.scan.angle_min_rad + static_cast<double>(i) * s.scan.angle_increment_rad;
            }
            return angles;
          },
          "each beam's angle in base_scan (rad), numpy float64")
      .def_property_readonly(
          "stamp", [](const PyLaserScan& s) { return s.scan.stamp_s; },
          "when beam 0 fired, simulated s")
      .def_property_readonly(
          "angle_min", [](const PyLaserScan& s) { return s.scan.angle_min_rad; }, "rad")
      .def_property_readonly(
          "angle_increment", [](const PyLaserScan& s) { return s.scan.angle_increment_rad; },
          "rad between beams")
      .def_property_readonly(
          "range_min", [](const PyLaserScan& s) { return s.scan.range_min_m; }, "m")
      .def_property_readonly(
          "range_max", [](const PyLaserScan& s) { return s.scan.range_max_m; }, "m")
      .def_property_readonly(
          "time_increment", [](const PyLaserScan& s) { return s.scan.time_increment_s; },
          "s between beams")
      .def_property_readonly(
          "scan_time", [](const PyLaserScan& s) { return s.scan.scan_time_s; }, "s between scans")
      .def_property_readonly(
          "frame_id", [](const PyLaserScan&) { return "base_scan"; }, "the sensor frame")
      .def_property_readonly(
          "true_lidar_pose", [](const PyLaserScan& s) { return OptionalPose(s.true_lidar_pose); },
          "(x_m, y_m, yaw_rad) of base_scan in the world when beam 0 fired (the truth), or None")
      .def_property_readonly(
          "true_base_pose", [](const PyLaserScan& s) { return OptionalPose(s.true_base_pose); },
          "(x_m, y_m, yaw_rad) of base_link in the world when beam 0 fired (the truth), or None")
      .def("__len__", [](const PyLaserScan& s) { return s.scan.ranges_m.size(); })
      .def("__repr__", [](const PyLaserScan& s) {
        int returns = 0;
        for (const float r : s.scan.ranges_m) returns += base::IsReturn(r, s.scan);
        return "<odolab.LaserScan " + std::to_string(s.scan.ranges_m.size()) + " beams, " +
               std::to_string(returns) + " returns, stamp " + std::to_string(s.scan.stamp_s) +
               " s>";
      });

  m.def(
      "scan",
      [](const std::string& world, const py::object& pose, const std::string& robot,
         std::uint64_t seed, bool noise, const py::dict& overrides,
         const std::optional<std::string>& no_return) {
        tools::ScanCommandOptions options;
        options.world = world;
        options.robot = robot;
        options.seed = seed;
        options.no_noise = !noise;
        options.set = ToSetTexts(overrides);
        if (no_return) {
          if (*no_return != "inf" && *no_return != "zero") {
            throw base::InputError("no_return", 0, "", "expected 'inf' or 'zero'");
          }
          options.no_return = *no_return;
        }
        const base::Pose2 base_pose = ToPose(pose, "pose");
        tools::ScanResult taken;
        {
          py::gil_scoped_release release;
          taken = tools::TakeScan(options, base_pose);
        }
        return PyLaserScan{std::move(taken.scan), taken.lidar_pose, base_pose};
      },
      py::arg("world"), py::arg("pose"), py::arg("robot") = "waffle_pi", py::arg("seed") = 1,
      py::arg("noise") = true, py::arg("overrides") = py::dict(), py::arg("no_return") = py::none(),
      R"(One LiDAR scan from a base_link pose, as `odolab scan --json` takes it.

world: a shipped world's name ("turtlebot3_world") or a .yaml path. pose: (x_m, y_m, yaw_rad) of
base_link in the world frame. robot: a preset name or path. seed: the noise seed. noise=False:
exact ranges. overrides: {key: value} as --set takes them ({"lidar.noise": "datasheet"}).
no_return: "inf" (default: NaN in ranges) or "zero" (0.0, as the real LDS-01 driver).
Returns a LaserScan. Raises InputError for bad input (a pose inside a solid, among others).)");
}

}  // namespace odolab::python
