# tools: what composes sim/ and mapper/, in four layers (each its own target):
#   lab/     runs and experiments: controllers, the run loop, scenarios, calibration (no OpenCV,
#            no OSMesa, no JSON): what a script, a notebook or a test drives
#   render/  pictures: OpenCV (top-down, rasters) and OSMesa (3D)
#   bench/   the speed measurements behind `odolab bench` and the benchmark programs
#   cli/     the odolab commands: flags, files, JSON (the only layer that writes them)
find_package(Threads REQUIRED)

add_library(odolab_lab
  lab/calibration/experiment_registry.cc
  lab/calibration/experiments.cc
  lab/calibration/recorded_runs.cc
  lab/calibration/statistics.cc
  lab/calibration/umbmark.cc
  lab/calibration/variance_breakdown.cc
  lab/control/drive_straight.cc
  lab/control/rotate_in_place.cc
  lab/control/sequence.cc
  lab/control/twist_schedule.cc
  lab/control/waypoint_follower.cc
  lab/drive_record.cc
  lab/drive_script.cc
  lab/mapping_run.cc
  lab/matched_track.cc
  lab/pose_estimator.cc
  lab/recording_map.cc
  lab/run_maps.cc
  lab/resolve.cc
  lab/run_loop.cc
  lab/run_setup.cc
  lab/scenario.cc
  lab/sweep.cc
)
# Shipped worlds: the source tree's, else (an installed copy) PREFIX/share/odolab/worlds.
include(GNUInstallDirs)
target_compile_definitions(odolab_lab PRIVATE ODOLAB_WORLDS_DIR="${ODOLAB_WORLDS_DIR}"
  ODOLAB_INSTALLED_WORLDS_DIR="${CMAKE_INSTALL_FULL_DATADIR}/odolab/worlds")
target_link_libraries(odolab_lab PUBLIC odolab_sim odolab_mapper Threads::Threads)

add_library(odolab_render
  render/map_figures.cc
  render/perspective.cc
  render/raster_image.cc
  render/sweep_plot.cc
  render/map_video.cc
  render/top_down.cc
)
target_link_libraries(odolab_render
  PUBLIC odolab_lab opencv::core
  PRIVATE opencv::imgproc opencv::videoio osmesa::osmesa)

add_library(odolab_bench
  bench/bench.cc
  bench/match_scans.cc
  bench/sparse_run.cc
  bench/walk_limits.cc
)
target_link_libraries(odolab_bench PUBLIC odolab_lab nlohmann_json::nlohmann_json)
# OctoMap is optional: with liboctomap-dev installed (`bash tools/setup.sh bench`), odolab bench
# measures its insertPointCloud on the mapper's scans as the baseline.
find_package(octomap QUIET)
if(octomap_FOUND)
  target_compile_definitions(odolab_bench PRIVATE ODOLAB_HAVE_OCTOMAP)
  target_include_directories(odolab_bench PRIVATE ${OCTOMAP_INCLUDE_DIRS})
  target_link_libraries(odolab_bench PRIVATE ${OCTOMAP_LIBRARIES})
endif()

add_library(odolab_cli
  cli/output_set.cc
  cli/bag_command.cc
  cli/ros_command.cc
  cli/calibrate.cc
  cli/calibrate_bag.cc
  cli/cli_app.cc
  cli/demo.cc
  cli/drive.cc
  cli/flags.cc
  cli/map_command.cc
  cli/metrics_json.cc
  cli/render_command.cc
  cli/recording_files.cc
  cli/replay.cc
  cli/run_config.cc
  cli/scan_command.cc
  cli/score_command.cc
  cli/scan_json.cc
  cli/sweep.cc
  cli/sweep_emit.cc
)
target_link_libraries(odolab_cli
  PUBLIC odolab_lab odolab_render odolab_bench opencv::core nlohmann_json::nlohmann_json
  PRIVATE opencv::imgproc opencv::imgcodecs opencv::videoio CLI11::CLI11)
if(ODOLAB_HAVE_ROS)
  target_link_libraries(odolab_cli PRIVATE odolab_ros)
  target_compile_definitions(odolab_cli PRIVATE ODOLAB_HAVE_ROS)
endif()
# odolab's version (git describe) for every JSON output, regenerated at each build.
set(ODOLAB_VERSION_HEADER ${PROJECT_BINARY_DIR}/generated/odolab_version.h)
add_custom_target(odolab_version
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUT=${ODOLAB_VERSION_HEADER}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/version.cmake
  BYPRODUCTS ${ODOLAB_VERSION_HEADER}
  COMMENT "odolab version")
add_dependencies(odolab_cli odolab_version)
target_include_directories(odolab_cli PRIVATE ${PROJECT_BINARY_DIR}/generated)

# The signal handler and the process's cancel token: the launcher's only code of odolab's own.
add_library(odolab_interrupt STATIC cli/interrupt.cc)
target_include_directories(odolab_interrupt PUBLIC ${PROJECT_SOURCE_DIR})

# The program proper, a module the launcher loads once its signal handler is in place
# (tools/cli/main.cc says why).
add_library(odolab_app MODULE cli/app_entry.cc)
target_link_libraries(odolab_app PRIVATE odolab_cli)
set_target_properties(odolab_app PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

add_executable(odolab cli/main.cc)
target_link_libraries(odolab PRIVATE odolab_interrupt ${CMAKE_DL_LIBS})
add_dependencies(odolab odolab_app)
set_target_properties(odolab PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
