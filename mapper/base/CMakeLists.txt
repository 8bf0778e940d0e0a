# base: the vocabulary every layer shares (the ROS messages of odolab): poses and sensor
# messages, InputError, the strict YAML reader, map_server files and occupancy values. It
# depends on nothing of odolab; sim/ and the estimator in mapper/ both build on it.
add_library(odolab_base
  input_file.cc
  map_io.cc
  yaml_reader.cc
)
target_include_directories(odolab_base PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(odolab_base
  PUBLIC yaml-cpp Eigen3::Eigen
  PRIVATE opencv::core opencv::imgcodecs)
