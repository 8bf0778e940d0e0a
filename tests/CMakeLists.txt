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
odolab_test(base_tests
  mapper/base/map_io_test.cc
  mapper/base/messages_test.cc
  mapper/base/pose2_test.cc
  mapper/base/yaml_reader_test.cc
)
odolab_test(mapper_tests
  mapper/map_metrics_test.cc
  mapper/carmen_log_test.cc
  mapper/odometry_test.cc
  mapper/ray_trace_test.cc
  mapper/scan_inserter_test.cc
)
odolab_test(tools_tests
  tools/calibration_test.cc
  tools/bad_input_table_test.cc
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

# Long runs (an hour of mapping, 10,000 trials): label "soak", which the sanitizer stage skips.
add_executable(soak_tests tools/soak_test.cc)
target_link_libraries(soak_tests PRIVATE odolab_tools GTest::gtest GTest::gtest_main)
target_compile_definitions(soak_tests PRIVATE ODOLAB_TEST_WORLDS_DIR="${ODOLAB_WORLDS_DIR}")
gtest_discover_tests(soak_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS soak TIMEOUT 1200)

if(ODOLAB_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()

# The fuzz targets' inputs replayed without libFuzzer, in every build: the seed corpus and the
# inputs that once crashed a target (fuzz/regressions/<target>/). The fuzzing itself is
# `bash tools/setup.sh fuzz` (clang).
# Each target's seeds also include the shipped files of its kind.
set(shipped_world ${ODOLAB_WORLDS_DIR})
set(shipped_robot ${ODOLAB_WORLDS_DIR}/robots)
set(shipped_scenario ${ODOLAB_WORLDS_DIR}/scenarios)
set(shipped_drive_script ${ODOLAB_WORLDS_DIR}/scripts)
foreach(target world robot scenario drive_script carmen map_server set)
  add_executable(${target}_fuzz_replay fuzz/${target}_fuzzer.cc fuzz/replay_main.cc)
  target_link_libraries(${target}_fuzz_replay PRIVATE odolab_tools)
  add_test(NAME fuzz_inputs.${target}
    COMMAND ${target}_fuzz_replay ${shipped_${target}}
            ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/corpus/${target}
            ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/regressions/${target})
endforeach()
