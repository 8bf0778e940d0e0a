# mapper: what the robot's software knows. Never includes a sim/ header and never links Box2D.

# The sensor messages sim produces and mapper consumes (header only, like ROS messages).
add_library(odolab_types INTERFACE)
target_include_directories(odolab_types INTERFACE ${PROJECT_SOURCE_DIR})

add_library(odolab_mapper
  carmen_log.cc
  distance_transform.cc
  map_io.cc
  map_metrics.cc
  occupancy_grid.cc
  odometry.cc
  ray_trace.cc
  scan_inserter.cc
  yaml_reader.cc
)
target_link_libraries(odolab_mapper
  PUBLIC odolab_types yaml-cpp Eigen3::Eigen
  PRIVATE opencv::core opencv::imgcodecs)
