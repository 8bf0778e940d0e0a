#include "tools/lab/drive_script.h"

#include <cmath>
#include <numbers>

#include "tools/lab/control/drive_straight.h"
#include "tools/lab/control/rotate_in_place.h"
#include "tools/lab/control/sequence.h"
#include "tools/lab/control/twist_schedule.h"
#include "tools/lab/control/waypoint_follower.h"

namespace odolab::tools {
namespace {

using base::YamlValue;

StopBy ReadStopBy(const YamlValue& step, StopBy fallback) {
  if (!step.Has("stop_by")) return fallback;
  const std::string text = step["stop_by"].String();
  if (text == "time") return StopBy::kTime;
  if (text == "odometry") return StopBy::kOdometry;
  if (text == "truth") return StopBy::kTruth;
  step["stop_by"].Fail("must be time, odometry or truth, got '" + text + "'");
}

PoseSource ReadSteerBy(const YamlValue& step) {
  if (!step.Has("steer_by")) return PoseSource::kOdometry;
  const std::string text = step["steer_by"].String();
  if (text == "odometry") return PoseSource::kOdometry;
  if (text == "truth") return PoseSource::kTruth;
  step["steer_by"].Fail("must be odometry or truth, got '" + text + "'");
}

std::unique_ptr<Controller> ReadStep(const YamlValue& step) {
  if (!step.IsMap()) step.Fail("expected a mapping such as {straight_m: 1.0, speed_mps: 0.2}");
  const char* actions[] = {"twist",     "straight_m", "rotate_turns",
                           "waypoints", "square_m",   "wait_s"};
  int found = 0;
  for (const char* action : actions) found += step.Has(action);
  if (found != 1) {
    step.Fail(
        "each step needs exactly one of twist, straight_m, rotate_turns, waypoints, "
        "square_m, wait_s");
  }
  if (step.Has("twist")) {
    step.RequireMap({"twist", "duration_s"});
    const auto twist = step["twist"].Numbers<2>();
    return std::make_unique<TwistSchedule>(
        std::vector<TwistSegment>{{{twist[0], twist[1]}, step["duration_s"].NonNegative()}});
  }
  if (step.Has("wait_s")) {
    step.RequireMap({"wait_s"});
    return std::make_unique<TwistSchedule>(
        std::vector<TwistSegment>{{{0.0, 0.0}, step["wait_s"].NonNegative()}});
  }
  if (step.Has("straight_m")) {
    step.RequireMap({"straight_m", "speed_mps", "accel_mps2", "stop_by"});
    DriveStraightOptions options;
    options.distance_m = step["straight_m"].Double();
    if (step.Has("speed_mps")) options.speed_mps = step["speed_mps"].Positive();
    if (step.Has("accel_mps2")) options.acceleration_mps2 = step["accel_mps2"].Positive();
    options.stop_by = ReadStopBy(step, StopBy::kOdometry);
    return std::make_unique<DriveStraight>(options);
  }
  if (step.Has("rotate_turns")) {
    step.RequireMap({"rotate_turns", "yaw_rate_rps", "accel_rps2", "stop_by", "tolerance_deg"});
    RotateInPlaceOptions options;
    options.turns = step["rotate_turns"].Double();
    if (step.Has("yaw_rate_rps")) options.yaw_rate_radps = step["yaw_rate_rps"].Positive();
    if (step.Has("accel_rps2")) options.angular_acceleration_radps2 = step["accel_rps2"].Positive();
    options.stop_by = ReadStopBy(step, StopBy::kTruth);
    if (step.Has("tolerance_deg")) {
      options.tolerance_rad = step["tolerance_deg"].Positive() * std::numbers::pi / 180.0;
    }
    return std::make_unique<RotateInPlace>(options);
  }
  if (step.Has("waypoints")) {
    step.RequireMap({"waypoints", "speed_mps", "yaw_rate_rps", "steer_by"});
    WaypointFollowerOptions options;
    for (const YamlValue& point : step["waypoints"].Elements()) {
      options.waypoints.push_back(point.Point2());
    }
    if (options.waypoints.empty()) step["waypoints"].Fail("needs at least one point");
    if (step.Has("speed_mps")) options.speed_mps = step["speed_mps"].Positive();
    if (step.Has("yaw_rate_rps")) options.yaw_rate_radps = step["yaw_rate_rps"].Positive();
    options.steer_by = ReadSteerBy(step);
    return std::make_unique<WaypointFollower>(options);
  }
  step.RequireMap({"square_m", "direction", "speed_mps", "yaw_rate_rps", "stop_by"});
  SquarePathOptions options;
  options.side_m = step["square_m"].Positive();
  if (step.Has("direction")) {
    const std::string direction = step["direction"].String();
    if (direction == "cw") {
      options.direction = Direction::kClockwise;
    } else if (direction == "ccw") {
      options.direction = Direction::kCounterClockwise;
    } else {
      step["direction"].Fail("must be cw or ccw, got '" + direction + "'");
    }
  }
  if (step.Has("speed_mps")) options.speed_mps = step["speed_mps"].Positive();
  if (step.Has("yaw_rate_rps")) options.yaw_rate_radps = step["yaw_rate_rps"].Positive();
  options.stop_by = ReadStopBy(step, StopBy::kOdometry);
  return MakeSquarePath(options);
}

}  // namespace

std::unique_ptr<Controller> DriveScriptFromYaml(const YamlValue& root) {
  root.RequireMap({"steps"});
  std::vector<std::unique_ptr<Controller>> steps;
  for (const YamlValue& step : root["steps"].Elements()) steps.push_back(ReadStep(step));
  if (steps.empty()) root["steps"].Fail("needs at least one step");
  return std::make_unique<Sequence>(std::move(steps));
}

std::unique_ptr<Controller> LoadDriveScript(const std::string& path) {
  return DriveScriptFromYaml(YamlValue::LoadFile(path));
}

}  // namespace odolab::tools
