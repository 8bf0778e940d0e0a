#include "sim/robot_spec.h"

#include <algorithm>
#include <numbers>
#include <stdexcept>

#include "mapper/base/input_error.h"
#include "mapper/base/yaml_reader.h"
#include "sim/drive_dynamics.h"

namespace odolab::sim {
namespace {

using base::YamlValue;

LidarSpec ReadLidar(const YamlValue& value) {
  value.RequireMap({"mount", "beams", "angle_min", "range_min", "range_max", "rate_hz", "noise",
                    "noise_stddev", "no_return"});
  LidarSpec lidar;
  if (value.Has("mount")) {
    const auto mount = value["mount"].Numbers<3>();
    lidar.mount = {mount[0], mount[1], base::WrapAngle(mount[2])};
  }
  if (value.Has("beams")) {
    const std::int64_t beams = value["beams"].Int();
    if (beams < 1 || beams > 100000) value["beams"].Fail("must lie in [1, 100000]");
    lidar.beams = static_cast<int>(beams);
  }
  lidar.angle_min = value.DoubleOr("angle_min", lidar.angle_min);
  if (value.Has("range_min")) lidar.range_min = value["range_min"].NonNegative();
  if (value.Has("range_max")) lidar.range_max = value["range_max"].Positive();
  if (!(lidar.range_max > lidar.range_min)) value["range_max"].Fail("must be > range_min");
  if (value.Has("rate_hz")) {
    // At most 100 revolutions a second (the step is 5 ms); at least one a minute.
    lidar.rate_hz = value["rate_hz"].Positive();
    if (!(lidar.rate_hz >= 1.0 / 60 && lidar.rate_hz <= 100.0)) {
      value["rate_hz"].Fail("must lie in [1/60, 100] Hz, got " + value["rate_hz"].String());
    }
  }
  if (value.Has("noise")) {
    const std::string noise = value["noise"].String();
    if (noise == "none") {
      lidar.noise = RangeNoise::kNone;
    } else if (noise == "gaussian") {
      lidar.noise = RangeNoise::kGaussian;
    } else if (noise == "datasheet") {
      lidar.noise = RangeNoise::kDatasheet;
    } else {
      value["noise"].Fail("must be none, gaussian or datasheet, got '" + noise + "'");
    }
  }
  if (value.Has("noise_stddev")) lidar.noise_stddev = value["noise_stddev"].NonNegative();
  if (value.Has("no_return")) {
    const std::string no_return = value["no_return"].String();
    if (no_return == "inf") {
      lidar.no_return = NoReturn::kInfinity;
    } else if (no_return == "zero") {
      lidar.no_return = NoReturn::kZero;
    } else {
      value["no_return"].Fail("must be inf or zero, got '" + no_return + "'");
    }
  }
  return lidar;
}

TyreSpec ReadTyre(const YamlValue& value) {
  value.RequireMap({"longitudinal_stiffness", "cornering_stiffness", "rolling_resistance",
                    "radial_stiffness", "contact_wander", "contact_wander_length"});
  TyreSpec tyre;
  if (value.Has("longitudinal_stiffness")) {
    tyre.longitudinal_stiffness = value["longitudinal_stiffness"].Positive();
  }
  if (value.Has("cornering_stiffness")) {
    tyre.cornering_stiffness = value["cornering_stiffness"].Positive();
  }
  if (value.Has("rolling_resistance")) {
    tyre.rolling_resistance = value["rolling_resistance"].NonNegative();
    if (tyre.rolling_resistance > 0.5) value["rolling_resistance"].Fail("must be at most 0.5");
  }
  if (value.Has("radial_stiffness")) tyre.radial_stiffness = value["radial_stiffness"].Positive();
  if (value.Has("contact_wander")) tyre.contact_wander = value["contact_wander"].NonNegative();
  if (value.Has("contact_wander_length")) {
    tyre.contact_wander_length = value["contact_wander_length"].Positive();
  }
  return tyre;
}

}  // namespace

double LidarSpec::angle_increment() const { return 2.0 * std::numbers::pi / beams; }

double LidarSpec::time_increment() const { return 1.0 / (rate_hz * beams); }

RobotSpec RobotSpecFromYaml(const YamlValue& root) {
  root.RequireMap({"name",
                   "wheel_radius_left",
                   "wheel_radius_right",
                   "wheel_separation",
                   "wheel_width",
                   "wheel_inertia",
                   "tyre",
                   "caster_type",
                   "caster_rolling_resistance",
                   "caster_friction",
                   "stiction_speed",
                   "nominal",
                   "mass",
                   "yaw_inertia",
                   "center_of_mass",
                   "footprint",
                   "casters",
                   "motor",
                   "encoder",
                   "lidar",
                   "imu"});
  RobotSpec robot;
  robot.source = root.file();
  robot.name = root["name"].String();
  robot.wheel_radius_left = root["wheel_radius_left"].Positive();
  robot.wheel_radius_right = root["wheel_radius_right"].Positive();
  robot.wheel_separation = root["wheel_separation"].Positive();
  if (root.Has("wheel_width")) robot.wheel_width = root["wheel_width"].Positive();
  if (root.Has("wheel_inertia")) robot.wheel_inertia = root["wheel_inertia"].Positive();
  if (root.Has("tyre")) robot.tyre = ReadTyre(root["tyre"]);
  if (root.Has("caster_type")) {
    const std::string type = root["caster_type"].String();
    if (type == "ball") {
      robot.caster_type = CasterType::kBall;
    } else if (type == "sliding") {
      robot.caster_type = CasterType::kSliding;
    } else {
      root["caster_type"].Fail("must be ball or sliding, got '" + type + "'");
    }
  }
  if (root.Has("caster_rolling_resistance")) {
    robot.caster_rolling_resistance = root["caster_rolling_resistance"].NonNegative();
  }
  if (root.Has("caster_friction")) robot.caster_friction = root["caster_friction"].NonNegative();
  if (root.Has("stiction_speed")) robot.stiction_speed = root["stiction_speed"].Positive();

  const YamlValue nominal = root["nominal"];
  nominal.RequireMap(
      {"wheel_radius", "wheel_separation", "wheel_radius_left", "wheel_radius_right"});
  robot.nominal.wheel_radius = nominal["wheel_radius"].Positive();
  robot.nominal.wheel_separation = nominal["wheel_separation"].Positive();
  robot.nominal.wheel_radius_left = nominal.Has("wheel_radius_left")
                                        ? nominal["wheel_radius_left"].Positive()
                                        : robot.nominal.wheel_radius;
  robot.nominal.wheel_radius_right = nominal.Has("wheel_radius_right")
                                         ? nominal["wheel_radius_right"].Positive()
                                         : robot.nominal.wheel_radius;

  robot.mass = root["mass"].Positive();
  robot.yaw_inertia = root["yaw_inertia"].Positive();
  if (root.Has("center_of_mass")) robot.center_of_mass = root["center_of_mass"].Point2();

  const YamlValue footprint = root["footprint"];
  for (const YamlValue& point : footprint.Elements()) robot.footprint.push_back(point.Point2());
  if (robot.footprint.size() < 3) footprint.Fail("a footprint needs at least 3 points");
  if (FindSelfIntersection(robot.footprint)) footprint.Fail("the footprint intersects itself");
  if (root.Has("casters")) {
    for (const YamlValue& point : root["casters"].Elements()) {
      robot.casters.push_back(point.Point2());
    }
  }

  if (root.Has("motor")) {
    const YamlValue motor = root["motor"];
    motor.RequireMap({"max_wheel_speed", "max_torque", "max_acceleration", "gain", "integral_gain",
                      "speed_noise", "speed_noise_time"});
    if (motor.Has("gain")) robot.motor.gain = motor["gain"].Positive();
    if (motor.Has("integral_gain"))
      robot.motor.integral_gain = motor["integral_gain"].NonNegative();
    if (motor.Has("max_wheel_speed"))
      robot.motor.max_wheel_speed = motor["max_wheel_speed"].Positive();
    if (motor.Has("max_torque")) robot.motor.max_torque = motor["max_torque"].Positive();
    if (motor.Has("max_acceleration")) {
      robot.motor.max_acceleration = motor["max_acceleration"].Positive();
    }
    if (motor.Has("speed_noise")) {
      robot.motor.speed_noise = motor["speed_noise"].NonNegative();
      if (robot.motor.speed_noise > 0.5) motor["speed_noise"].Fail("must be at most 0.5");
    }
    if (motor.Has("speed_noise_time")) {
      robot.motor.speed_noise_time = motor["speed_noise_time"].Positive();
    }
  }
  if (root.Has("encoder")) {
    const YamlValue encoder = root["encoder"];
    encoder.RequireMap({"ticks_per_rev", "rate_hz", "random_phase"});
    if (encoder.Has("random_phase")) robot.encoder.random_phase = encoder["random_phase"].Bool();
    if (encoder.Has("ticks_per_rev")) {
      const std::int64_t ticks = encoder["ticks_per_rev"].Int();
      if (ticks < 1 || ticks > (1 << 24)) encoder["ticks_per_rev"].Fail("must lie in [1, 2^24]");
      robot.encoder.ticks_per_rev = static_cast<int>(ticks);
    }
    if (encoder.Has("rate_hz")) {
      // At most one sample per physics step (5 ms by default); at least one a second.
      robot.encoder.rate_hz = encoder["rate_hz"].Positive();
      if (!(robot.encoder.rate_hz >= 1.0 && robot.encoder.rate_hz <= 200.0)) {
        encoder["rate_hz"].Fail(
            "must lie in [1, 200] Hz (one sample per 5 ms physics step at "
            "most), got " +
            encoder["rate_hz"].String());
      }
    }
  }
  if (root.Has("lidar")) robot.lidar = ReadLidar(root["lidar"]);
  if (root.Has("imu")) {
    const YamlValue imu = root["imu"];
    imu.RequireMap({"rate_hz", "gyro_noise_density", "gyro_bias_stddev"});
    if (imu.Has("rate_hz")) {
      robot.imu.rate_hz = imu["rate_hz"].Positive();
      if (!(robot.imu.rate_hz >= 1.0 && robot.imu.rate_hz <= 200.0)) {
        imu["rate_hz"].Fail(
            "must lie in [1, 200] Hz (one sample per 5 ms physics step at most), got " +
            imu["rate_hz"].String());
      }
    }
    if (imu.Has("gyro_noise_density")) {
      robot.imu.gyro_noise_density = imu["gyro_noise_density"].NonNegative();
    }
    if (imu.Has("gyro_bias_stddev")) {
      robot.imu.gyro_bias_stddev = imu["gyro_bias_stddev"].NonNegative();
    }
  }
  if (robot.footprint.size() > 8) footprint.Fail("at most 8 points (a Box2D polygon)");
  // The key to blame: the tyre's own where the preset gives it, else what made it fail.
  const auto tyre_key = [&](const char* key, const char* otherwise) {
    return root.Has("tyre") && root["tyre"].Has(key) ? root["tyre"][key] : root[otherwise];
  };
  if (robot.mass * 9.81 / robot.tyre.radial_stiffness >
      0.1 * std::min(robot.wheel_radius_left, robot.wheel_radius_right)) {
    tyre_key("radial_stiffness", "mass")
        .Fail(
            "the tyres are too soft for the mass: its weight would flatten one by more than a "
            "tenth of its radius");
  }
  if (robot.tyre.contact_wander > 0.5 * robot.wheel_width) {
    tyre_key("contact_wander", "wheel_width")
        .Fail("the tyres' contact wander must be at most half the wheel width");
  }
  try {
    MakeDriveModel(robot);  // checks that every wheel and caster carries a load
  } catch (const std::invalid_argument& e) {
    root["center_of_mass"].Fail(e.what());
  }
  return robot;
}

RobotSpec ParseRobotSpec(const std::string& text, const std::string& file_label) {
  return RobotSpecFromYaml(YamlValue::LoadString(text, file_label));
}

RobotSpec LoadRobotSpec(const std::string& path) {
  return RobotSpecFromYaml(YamlValue::LoadFile(path));
}

}  // namespace odolab::sim
