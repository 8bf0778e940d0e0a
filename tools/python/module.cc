// The odolab Python module (pybind11): the simulator, its sensors, the mapper, the map scores and
// the calibration experiments, with numpy in and out. See README "Python".
#include <opencv2/core/utils/logger.hpp>

#include "tools/cli/run_config.h"
#include "tools/lab/resolve.h"
#include "tools/python/py_common.h"

PYBIND11_MODULE(odolab, m) {
  m.doc() =
      R"(odolab: a 2D TurtleBot3 simulator with a LiDAR mapper and a wheel-calibration harness.

The ROB521 Lab III in Python, headless and deterministic per seed:
  scan(world, pose, ...)          one LiDAR scan from a base_link pose -> LaserScan
  drive(world, script, ...)       a drive script's run -> Recording (encoders, truth, odometry,
                                  scans as numpy arrays and LaserScans)
  Simulator(world, ...)           the robot for your own loop: command(v, w), step(dt)
  Mapper(preset, resolution, ...) the log-odds occupancy grid: insert(scan, lidar_pose), values()
  score(map, world)               a map's scores against the world's ground truth (a dict)
  calibrate(experiment, ...)      the calibration experiments (the dict of `calibrate --json`)
  sweep(experiment, vary, out)    an experiment across a parameter grid (sweep.json)
  InputError                      bad input: a ValueError with file, line, key

Units are SI (m, s, rad); poses are (x_m, y_m, yaw_rad) tuples; frames as ROS: base_link (the
robot), base_scan (the LiDAR), the world (map) frame. Worlds and robots are shipped names
(worlds(), robots()) or .yaml paths. Long calls release the GIL and stop on Ctrl-C.)";
  // One message per bad input: odolab's, not OpenCV's own as well.
  cv::utils::logging::setLogLevel(cv::utils::logging::LOG_LEVEL_SILENT);
  odolab::python::RegisterErrors(m);
  odolab::python::BindScan(m);
  odolab::python::BindDrive(m);
  odolab::python::BindSimulator(m);
  odolab::python::BindMapper(m);
  odolab::python::BindExperiments(m);
  m.def(
      "worlds", [] { return odolab::tools::ShippedNames("."); }, "The shipped worlds' names.");
  m.def(
      "robots", [] { return odolab::tools::ShippedNames("robots"); },
      "The shipped robot presets' names.");
  m.def(
      "scripts", [] { return odolab::tools::ShippedNames("scripts"); },
      "The shipped drive scripts' names.");
  m.attr("__version__") = odolab::tools::OdolabVersion();
}
