# mapper: what the robot's software knows (estimates). It builds on the base layer (mapper/base)
# only: it never includes a sim/ header and never links Box2D.

add_library(odolab_mapper
  carmen_log.cc
  carmen_odometry.cc
  distance_transform.cc
  map_alignment.cc
  map_metrics.cc
  grid_plan.cc
  occupancy_grid.cc
  odometry.cc
  pose_ekf.cc
  relations.cc
  ray_trace.cc
  scan_inserter.cc
  scan_matcher.cc
  zero_pages.cc
)
target_link_libraries(odolab_mapper
  PUBLIC odolab_base Eigen3::Eigen
  PRIVATE ZLIB::ZLIB)
# The scan inserter's walks are loops of a few instructions: aligned to 32 bytes they run at the
# same speed in every binary that links them (unaligned, odolab bench and mapper_bench differed
# by 13 % on the same code).
set_source_files_properties(scan_inserter.cc PROPERTIES COMPILE_OPTIONS "-falign-loops=32;-falign-functions=64")
