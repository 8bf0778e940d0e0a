#include "tools/cli/run_config.h"

#include <odolab_version.h>

#include "tools/cli/metrics_json.h"

namespace odolab::tools {
namespace {

nlohmann::json Points(const std::vector<sim::Vec2>& points) {
  nlohmann::json out = nlohmann::json::array();
  for (const sim::Vec2& p : points) out.push_back({p.x(), p.y()});
  return out;
}

const char* NoiseName(sim::RangeNoise noise) {
  switch (noise) {
    case sim::RangeNoise::kNone:
      return "none";
    case sim::RangeNoise::kGaussian:
      return "gaussian";
    case sim::RangeNoise::kDatasheet:
      return "datasheet";
  }
  return "?";
}

// The world's range beacons: null when it has none.
nlohmann::json BeaconsJson(const sim::BeaconSystem& beacons) {
  if (beacons.anchors.empty()) return nullptr;
  nlohmann::json anchors = nlohmann::json::array();
  for (const sim::Beacon& b : beacons.anchors) {
    anchors.push_back({{"id", b.id}, {"position", Points({b.position})[0]}});
  }
  const sim::BeaconModel& m = beacons.model;
  return {{"rate_hz", m.rate_hz},
          {"noise_stddev_m", m.noise_stddev_m},
          {"dropout", m.dropout},
          {"nlos_dropout", m.nlos_dropout},
          {"nlos_bias_m", m.nlos_bias_m},
          {"max_range_m", m.max_range_m},
          {"anchors", anchors}};
}

}  // namespace

std::string OdolabVersion() { return ODOLAB_VERSION; }

nlohmann::json RunConfigJson(const sim::WorldSpec& world, const sim::RobotSpec& robot,
                             const std::vector<Override>& overrides, std::uint64_t seed,
                             double dt_s) {
  nlohmann::json set = nlohmann::json::array();
  for (const Override& o : overrides) set.push_back({{"key", o.key}, {"value", o.value}});
  const sim::LidarSpec& lidar = robot.lidar;
  return {
      {"odolab_version", OdolabVersion()},
      {"world",
       {{"name", world.name},
        {"source", world.source},
        {"floor_mu", world.floor_mu},
        {"floor_rolling_resistance", world.floor_rolling_resistance},
        {"mu_trial_stddev", world.mu_trial_stddev},
        {"mu_spatial_stddev", world.mu_spatial_stddev},
        {"spawn", PoseJson(world.spawn)},
        {"beacons", BeaconsJson(world.beacons)}}},
      {"robot",
       {{"preset", robot.name},
        {"source", robot.source},
        {"true",
         {{"wheel_radius_left_m", robot.wheel_radius_left},
          {"wheel_radius_right_m", robot.wheel_radius_right},
          {"wheel_separation_m", robot.wheel_separation},
          {"wheel_width_m", robot.wheel_width},
          {"wheel_inertia_kgm2", robot.wheel_inertia},
          {"mass_kg", robot.mass},
          {"yaw_inertia_kgm2", robot.yaw_inertia},
          {"center_of_mass_m", Points({robot.center_of_mass})[0]},
          {"footprint_m", Points(robot.footprint)}}},
        {"nominal",
         {{"wheel_radius_m", robot.nominal.wheel_radius},
          {"wheel_radius_left_m", robot.nominal.wheel_radius_left},
          {"wheel_radius_right_m", robot.nominal.wheel_radius_right},
          {"wheel_separation_m", robot.nominal.wheel_separation}}},
        {"encoder",
         {{"ticks_per_rev", robot.encoder.ticks_per_rev},
          {"rate_hz", robot.encoder.rate_hz},
          {"random_phase", robot.encoder.random_phase}}},
        {"lidar",
         {{"frame_id", "base_scan"},
          {"mount", PoseJson(lidar.mount)},
          {"beams", lidar.beams},
          {"angle_min_rad", lidar.angle_min},
          {"range_min_m", lidar.range_min},
          {"range_max_m", lidar.range_max},
          {"rate_hz", lidar.rate_hz},
          {"noise", NoiseName(lidar.noise)},
          {"noise_stddev_m", lidar.noise_stddev},
          {"no_return", lidar.no_return == sim::NoReturn::kZero ? "zero" : "inf"}}},
        {"imu",
         {{"rate_hz", robot.imu.rate_hz},
          {"gyro_noise_density_radps_per_sqrt_hz", robot.imu.gyro_noise_density},
          {"gyro_bias_stddev_radps", robot.imu.gyro_bias_stddev}}},
        {"motor",
         {{"max_wheel_speed_radps", robot.motor.max_wheel_speed},
          {"max_torque_nm", robot.motor.max_torque},
          {"max_acceleration_radps2", robot.motor.max_acceleration},
          {"gain_nm_per_radps", robot.motor.gain},
          {"integral_gain_nm_per_rad", robot.motor.integral_gain},
          {"speed_noise", robot.motor.speed_noise},
          {"speed_noise_time_s", robot.motor.speed_noise_time}}},
        {"tyre",
         {{"longitudinal_stiffness", robot.tyre.longitudinal_stiffness},
          {"cornering_stiffness", robot.tyre.cornering_stiffness},
          {"rolling_resistance", robot.tyre.rolling_resistance},
          {"radial_stiffness_npm", robot.tyre.radial_stiffness},
          {"contact_wander_m", robot.tyre.contact_wander},
          {"contact_wander_length_m", robot.tyre.contact_wander_length}}},
        {"casters",
         {{"type", robot.caster_type == sim::CasterType::kBall ? "ball" : "sliding"},
          {"rolling_resistance", robot.caster_rolling_resistance},
          {"friction", robot.caster_friction},
          {"positions_m", Points(robot.casters)}}},
        {"stiction_speed_mps", robot.stiction_speed}}},
      {"overrides", set},
      {"seed", seed},
      {"dt_s", dt_s},
  };
}

}  // namespace odolab::tools
