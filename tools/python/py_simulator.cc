// odolab.Simulator: the robot for a student's own control loop.
#include <cmath>
#include <memory>
#include <sstream>

#include "mapper/base/input_error.h"
#include "sim/lidar_sensor.h"
#include "sim/simulator.h"
#include "sim/truth_sensor.h"
#include "tools/cli/drive.h"
#include "tools/cli/run_config.h"
#include "tools/lab/run_setup.h"
#include "tools/python/py_common.h"

namespace odolab::python {
namespace {

// Physics steps run between two looks at Ctrl-C (1 simulated s at the default step).
constexpr int kStepsPerCheck = 200;

struct StepOutput {
  std::vector<base::EncoderSample> encoders;
  std::vector<sim::TruthSample> truth;
  std::vector<PyLaserScan> scans;
};

class PySimulator {
 public:
  PySimulator(const std::string& world, const std::string& robot, std::uint64_t seed,
              const py::dict& overrides, double dt, bool lidar,
              const std::optional<base::Pose2>& start)
      : overrides_(ToOverrides(overrides)),
        setup_(tools::LoadRunSetup(world, robot, overrides_, seed)),
        options_(Options(setup_.robot, dt, lidar)),
        sim_(setup_.world, setup_.robot, options_, setup_.seed, start),
        target_s_(sim_.time_s()) {}

  void Command(double linear_mps, double angular_rps) {
    if (!std::isfinite(linear_mps) || !std::isfinite(angular_rps)) {
      throw base::InputError("command", 0, "", "speeds must be finite");
    }
    command_ = {linear_mps, angular_rps};
  }

  // Advances by whole physics steps until the time reaches the target, 'duration_s' on from the
  // last target (so 30 calls of 1/30 s make exactly 1 s even where 1/30 is no whole number of
  // steps).
  StepOutput Step(double duration_s) {
    if (!std::isfinite(duration_s) || duration_s < 0.0) {
      throw base::InputError("duration_s", 0, "", "must be >= 0 and finite");
    }
    target_s_ += duration_s;
    StepOutput out;
    const double half_step = 0.5 * options_.dt_s;
    while (sim_.time_s() + half_step <= target_s_) {
      {
        py::gil_scoped_release release;
        for (int i = 0; i < kStepsPerCheck && sim_.time_s() + half_step <= target_s_; ++i) {
          const sim::StepEvents& events = sim_.Step(command_);
          if (const auto* e = events.Get<base::EncoderSample>()) out.encoders.push_back(*e);
          if (const auto* t = events.Get<sim::TruthSample>()) out.truth.push_back(*t);
          if (const auto* r = events.Get<sim::LidarRevolution>()) {
            out.scans.push_back(
                {*r->scan, sim_.lidar().SensorPose(r->true_start_pose), r->true_start_pose});
          }
        }
      }
      // Ctrl-C between chunks: the simulation stays at a whole step, usable afterwards.
      if (PyErr_CheckSignals() != 0) {
        target_s_ = sim_.time_s();
        throw py::error_already_set();
      }
    }
    return out;
  }

  const sim::Simulator& sim() const { return sim_; }
  const tools::RunSetup& setup() const { return setup_; }
  nlohmann::json Config() const {
    return tools::RunConfigJson(setup_.world, setup_.robot, overrides_, setup_.seed, options_.dt_s);
  }

 private:
  static sim::SimOptions Options(const sim::RobotSpec& robot, double dt, bool lidar) {
    if (!(dt >= 1e-5 && dt <= 0.02)) {
      throw base::InputError("dt", 0, "", "must lie in [1e-05, 0.02] s");
    }
    sim::SimOptions options;
    options.dt_s = dt;
    options.lidar_enabled = lidar;
    tools::RequirePhysicsStep(robot, options, "dt");
    return options;
  }

  std::vector<tools::Override> overrides_;
  tools::RunSetup setup_;
  sim::SimOptions options_;
  sim::Simulator sim_;
  base::Twist command_;
  double target_s_;
};

const char* const kSimulatorDoc = R"(A simulated TurtleBot3 in a world, driven by your own loop.

Simulator(world, robot="waffle_pi", seed=1, overrides={}, dt=0.005, lidar=True, start=None):
world and robot are names or .yaml paths; overrides {key: value} as --set takes them; dt the
physics step (s); lidar=False skips the LiDAR (faster); start (x_m, y_m, yaw_rad) of base_link
instead of the world's spawn. Deterministic: one seed, one run.

command(linear_mps, angular_rps) latches a cmd_vel (base_link, m/s and rad/s), which the
firmware's 30 Hz motor control turns into wheel speeds with the NOMINAL radius and separation;
step(duration_s) advances the simulation and returns what the sensors produced meanwhile.
encoders are the int32 tick counters of turtlebot3_msgs/SensorState (4096 per turn); truth_pose
is where base_link really is (the world frame), which a robot never knows.)";

const char* const kStepDoc = R"(What the sensors produced during one Simulator.step.

encoders: numpy (K, 3) float64: t_s, left_ticks, right_ticks (30 Hz). truth: (K, 4): t_s,
x_m, y_m, yaw_rad of base_link at the same instants (the truth). scans: list of LaserScan
completed in the interval (5 Hz).)";

}  // namespace

void BindSimulator(py::module_& m) {
  py::class_<StepOutput>(m, "StepOutput", kStepDoc)
      .def_property_readonly("encoders",
                             [](const StepOutput& s) {
                               py::array_t<double> table(
                                   {static_cast<py::ssize_t>(s.encoders.size()), py::ssize_t{3}});
                               double* row = table.mutable_data();
                               for (const base::EncoderSample& e : s.encoders) {
                                 row[0] = e.stamp_s;
                                 row[1] = e.left_ticks;
                                 row[2] = e.right_ticks;
                                 row += 3;
                               }
                               return table;
                             })
      .def_property_readonly(
          "truth",
          [](const StepOutput& s) {
            py::array_t<double> table({static_cast<py::ssize_t>(s.truth.size()), py::ssize_t{4}});
            double* row = table.mutable_data();
            for (const sim::TruthSample& t : s.truth) {
              row[0] = t.stamp_s;
              row[1] = t.pose.x_m;
              row[2] = t.pose.y_m;
              row[3] = t.pose.yaw_rad;
              row += 4;
            }
            return table;
          })
      .def_property_readonly("scans", [](const StepOutput& s) {
        py::list scans;
        for (const PyLaserScan& scan : s.scans) scans.append(scan);
        return scans;
      });

  py::class_<PySimulator>(m, "Simulator", kSimulatorDoc)
      .def(py::init([](const std::string& world, const std::string& robot, std::uint64_t seed,
                       const py::dict& overrides, double dt, bool lidar, const py::object& start) {
             std::optional<base::Pose2> start_pose;
             if (!start.is_none()) start_pose = ToPose(start, "start");
             return std::make_unique<PySimulator>(world, robot, seed, overrides, dt, lidar,
                                                  start_pose);
           }),
           py::arg("world"), py::arg("robot") = "waffle_pi", py::arg("seed") = 1,
           py::arg("overrides") = py::dict(), py::arg("dt") = 0.005, py::arg("lidar") = true,
           py::arg("start") = py::none())
      .def("command", &PySimulator::Command, py::arg("linear_mps"), py::arg("angular_rps"),
           "Latches a cmd_vel: forward speed (m/s) and yaw rate (rad/s, counter-clockwise) in "
           "base_link.")
      .def("step", &PySimulator::Step, py::arg("duration_s"),
           "Advances by whole physics steps until the simulated time reaches duration_s (s) past "
           "the previous target; returns a StepOutput. Ctrl-C stops it at a whole step "
           "(KeyboardInterrupt); the simulator stays usable.")
      .def_property_readonly(
          "time", [](const PySimulator& s) { return s.sim().time_s(); }, "simulated s")
      .def_property_readonly(
          "truth_pose", [](const PySimulator& s) { return FromPose(s.sim().pose()); },
          "(x_m, y_m, yaw_rad) of base_link in the world: the truth")
      .def_property_readonly(
          "true_lidar_pose",
          [](const PySimulator& s) { return FromPose(s.sim().lidar().SensorPose(s.sim().pose())); },
          "(x_m, y_m, yaw_rad) of base_scan in the world now: the truth")
      .def_property_readonly(
          "encoders",
          [](const PySimulator& s) {
            const base::EncoderSample e = s.sim().encoders();
            return py::make_tuple(e.left_ticks, e.right_ticks);
          },
          "(left_ticks, right_ticks): the int32 counters now (they wrap around)")
      .def_property_readonly(
          "wheel_radius", [](const PySimulator& s) { return s.setup().robot.nominal.wheel_radius; },
          "the NOMINAL wheel radius (m), what the robot's software believes")
      .def_property_readonly(
          "wheel_separation",
          [](const PySimulator& s) { return s.setup().robot.nominal.wheel_separation; },
          "the NOMINAL wheel separation (m), centre to centre")
      .def_property_readonly(
          "ticks_per_revolution",
          [](const PySimulator& s) { return s.setup().robot.encoder.ticks_per_rev; },
          "encoder ticks per wheel turn")
      .def_property_readonly(
          "lidar_mount", [](const PySimulator& s) { return FromPose(s.setup().robot.lidar.mount); },
          "(x_m, y_m, yaw_rad) of base_scan in base_link")
      .def_property_readonly(
          "dt", [](const PySimulator& s) { return s.sim().options().dt_s; }, "physics step, s")
      .def_property_readonly(
          "seed", [](const PySimulator& s) { return s.setup().seed; }, "the run's seed")
      .def_property_readonly(
          "config", [](const PySimulator& s) { return JsonToPython(s.Config()); },
          "the resolved configuration, as a recording's summary holds it")
      .def("__repr__", [](const PySimulator& s) {
        std::ostringstream text;
        const base::Pose2 p = s.sim().pose();
        text << "<odolab.Simulator " << s.setup().world.name << ", " << s.setup().robot.name
             << ", t = " << s.sim().time_s() << " s, truth (" << p.x_m << ", " << p.y_m << ", "
             << p.yaw_rad << ")>";
        return text.str();
      });
}

}  // namespace odolab::python
