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
# The scan inserter's walks are loops of a few instructions: aligned to 32 bytes they run at the
# same speed in every binary that links them (unaligned, odolab bench and mapper_bench differed
# by 13 % on the same code).
set_source_files_properties(scan_inserter.cc PROPERTIES COMPILE_OPTIONS "-falign-loops=32;-falign-functions=64")
