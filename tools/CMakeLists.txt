# tools: composes sim and mapper — rendering, the calibration harness, the scenario runner, and
# the odolab CLI (whose main only parses flags and calls library code).
add_library(odolab_tools
  atomic_file.cc
  bench.cc
  calibrate.cc
  calibration/experiments.cc
  calibration/statistics.cc
  calibration/umbmark.cc
  control/drive_straight.cc
  control/rotate_in_place.cc
  control/sequence.cc
  control/twist_schedule.cc
  control/waypoint_follower.cc
  demo.cc
  drive.cc
  drive_script.cc
  interrupt.cc
  map_command.cc
  mapping_run.cc
  metrics_json.cc
  scene.cc
  render/perspective.cc
  render/raster_image.cc
  render/top_down.cc
  replay.cc
  resolve.cc
  run_loop.cc
  run_setup.cc
  scan_json.cc
  scenario.cc
  sweep.cc
)
target_compile_definitions(odolab_tools PRIVATE ODOLAB_WORLDS_DIR="${ODOLAB_WORLDS_DIR}")
find_package(Threads REQUIRED)
target_link_libraries(odolab_tools
  PUBLIC odolab_sim odolab_mapper opencv::core nlohmann_json::nlohmann_json Threads::Threads
  PRIVATE opencv::imgproc opencv::imgcodecs opencv::videoio osmesa::osmesa)

# OctoMap is optional: with liboctomap-dev installed (`bash tools/setup.sh bench`), odolab bench
# measures its insertPointCloud on the mapper's scans as the baseline.
find_package(octomap QUIET)
if(octomap_FOUND)
  target_compile_definitions(odolab_tools PRIVATE ODOLAB_HAVE_OCTOMAP)
  target_include_directories(odolab_tools PRIVATE ${OCTOMAP_INCLUDE_DIRS})
  target_link_libraries(odolab_tools PRIVATE ${OCTOMAP_LIBRARIES})
endif()

add_executable(odolab odolab/main.cc)
target_link_libraries(odolab PRIVATE odolab_tools CLI11::CLI11)
set_target_properties(odolab PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
