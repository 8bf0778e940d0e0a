# sim: the world as it really is (truth). Box2D lives here and only here, behind box2d_world.cc.
add_library(odolab_sim
  beacon_sensor.cc
  gyro_sensor.cc
  box2d_world.cc
  contact_queries.cc
  drive_dynamics.cc
  encoder_sensor.cc
  error_sources.cc
  floor_profile.cc
  friction_field.cc
  geometry.cc
  ground_truth_raster.cc
  lidar.cc
  lidar_sensor.cc
  model.cc
  map_image.cc
  ray_caster.cc
  rng.cc
  robot_spec.cc
  sensors.cc
  simulator.cc
  truth_sensor.cc
  value_noise.cc
  world_geometry.cc
  world_spec.cc
)
target_link_libraries(odolab_sim
  PUBLIC odolab_base Eigen3::Eigen
  PRIVATE box2d::box2d)
