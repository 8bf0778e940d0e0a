include(GoogleTest)

# Where tests find the shipped data and the optional shared data set (../shared beside the repo).
set(ODOLAB_SHARED_DIR "${PROJECT_SOURCE_DIR}/../shared" CACHE PATH "the shared/ folder beside the repo")

function(odolab_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE odolab_tools opencv::imgproc opencv::imgcodecs opencv::videoio
    GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    ODOLAB_TEST_WORLDS_DIR="${ODOLAB_WORLDS_DIR}"
    ODOLAB_TEST_SHARED_DIR="${ODOLAB_SHARED_DIR}"
    ODOLAB_TEST_BINARY="$<TARGET_FILE:odolab>")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

odolab_test(sim_tests
  sim/friction_field_test.cc
  sim/geometry_test.cc
  sim/ground_truth_raster_test.cc
  sim/lidar_test.cc
  sim/map_image_test.cc
  sim/ray_caster_test.cc
  sim/drive_dynamics_test.cc
  sim/rng_test.cc
  sim/simulator_test.cc
  sim/robot_spec_test.cc
  sim/world_spec_test.cc
)
odolab_test(mapper_tests
  mapper/map_io_test.cc
  mapper/map_metrics_test.cc
  mapper/carmen_log_test.cc
  mapper/odometry_test.cc
  mapper/ray_trace_test.cc
  mapper/scan_inserter_test.cc
  mapper/yaml_reader_test.cc
)
odolab_test(tools_tests
  tools/calibration_test.cc
  tools/cli_test.cc
  tools/controllers_test.cc
  tools/drive_test.cc
  tools/map_command_test.cc
  tools/mapping_run_test.cc
  tools/perspective_test.cc
  tools/replay_test.cc
  tools/run_setup_test.cc
  tools/shipped_worlds_test.cc
  tools/sweep_test.cc
)
add_dependencies(tools_tests odolab)

if(ODOLAB_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
