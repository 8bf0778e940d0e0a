include(GoogleTest)

# Where tests find the shipped data and the optional shared data set (../shared beside the repo).
set(ODOLAB_SHARED_DIR "${PROJECT_SOURCE_DIR}/../shared" CACHE PATH "the shared/ folder beside the repo")

# odolab_test(NAME LAYER_TARGET SOURCES...): a test program that links only the layer it tests
# (and what that layer builds on).
function(odolab_test name layer)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE ${layer} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    ODOLAB_TEST_WORLDS_DIR="${ODOLAB_WORLDS_DIR}"
    ODOLAB_TEST_SHARED_DIR="${ODOLAB_SHARED_DIR}"
    ODOLAB_TEST_BINARY="$<TARGET_FILE:odolab>")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

odolab_test(sim_tests odolab_sim
  sim/beacon_sensor_test.cc
  sim/contact_queries_test.cc
  sim/gyro_sensor_test.cc
  sim/friction_field_test.cc
  sim/non_systematic_test.cc
  sim/geometry_test.cc
  sim/ground_truth_raster_test.cc
  sim/lidar_test.cc
  sim/map_image_test.cc
  sim/ray_caster_test.cc
  sim/drive_dynamics_test.cc
  sim/rng_test.cc
  sim/sensors_test.cc
  sim/simulator_test.cc
  sim/robot_spec_test.cc
  sim/world_geometry_test.cc
  sim/world_spec_test.cc
)
odolab_test(base_tests odolab_base
  mapper/base/input_file_test.cc
  mapper/base/map_io_test.cc
  mapper/base/messages_test.cc
  mapper/base/pose2_test.cc
  mapper/base/yaml_reader_test.cc
)
odolab_test(mapper_tests odolab_mapper
  mapper/map_metrics_test.cc
  mapper/carmen_log_test.cc
  mapper/carmen_odometry_test.cc
  mapper/grid_plan_test.cc
  mapper/odometry_test.cc
  mapper/pose_ekf_test.cc
  mapper/zero_pages_test.cc
  mapper/occupancy_grid_test.cc
  mapper/relations_test.cc
  mapper/ray_trace_test.cc
  mapper/scan_inserter_test.cc
  mapper/scan_kernels_test.cc
  mapper/scan_matcher_test.cc
)
odolab_test(lab_tests odolab_lab
  tools/lab/calibration_test.cc
  tools/lab/controllers_test.cc
  tools/lab/experiment_registry_test.cc
  tools/lab/mapping_run_test.cc
  tools/lab/recorded_runs_test.cc
  tools/lab/run_setup_test.cc
  tools/lab/shipped_worlds_test.cc
)
odolab_test(render_tests odolab_render
  tools/render/figures_test.cc
  tools/render/perspective_test.cc
)
# The commands, through their functions and through the odolab binary itself.
odolab_test(cli_tests odolab_cli
  tools/cli/bad_input_table_test.cc
  tools/cli/calibration_acceptance_test.cc
  tools/cli/incidents_test.cc
  tools/cli/score_test.cc
  tools/cli/cli_test.cc
  tools/cli/drive_test.cc
  tools/cli/map_command_test.cc
  tools/cli/pose_sources_test.cc
  tools/cli/output_set_test.cc
  tools/cli/hardening_test.cc
  tools/cli/replay_test.cc
  tools/cli/sweep_test.cc
  tools/cli/sweep_emit_test.cc
)
# The ROS layer without a ROS graph (when the ROS 1 parts are built).
if(ODOLAB_HAVE_ROS)
  odolab_test(ros_tests odolab_ros tools/ros/live_robot_test.cc)
endif()
target_link_libraries(cli_tests PRIVATE opencv::imgcodecs opencv::videoio)
target_link_libraries(mapper_tests PRIVATE ZLIB::ZLIB)  # writes gzipped logs
add_dependencies(cli_tests odolab)

# Long runs (an hour of mapping, 10,000 trials): label "soak", which the sanitizer stage skips.
add_executable(soak_tests tools/cli/soak_test.cc)
target_link_libraries(soak_tests PRIVATE odolab_cli GTest::gtest GTest::gtest_main)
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
foreach(target ${ODOLAB_FUZZ_LAB_TARGETS} ${ODOLAB_FUZZ_CLI_TARGETS})
  add_executable(${target}_fuzz_replay fuzz/${target}_fuzzer.cc fuzz/replay_main.cc)
  if(target IN_LIST ODOLAB_FUZZ_CLI_TARGETS)
    target_link_libraries(${target}_fuzz_replay PRIVATE odolab_cli)
  else()
    target_link_libraries(${target}_fuzz_replay PRIVATE odolab_lab)
  endif()
  add_test(NAME fuzz_inputs.${target}
    COMMAND ${target}_fuzz_replay ${shipped_${target}}
            ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/corpus/${target}
            ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/regressions/${target})
endforeach()

# The Python module's tests (pytest, Debian's python3-pytest): each file one ctest test, with the
# module from build/python and the CLI it is compared with.
if(ODOLAB_PYTHON)
  foreach(file bindings examples bench bag replay_bag ros_play ros_live)
    add_test(NAME python.${file}
      COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider
              ${CMAKE_CURRENT_SOURCE_DIR}/python/test_${file}.py
      WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    set_tests_properties(python.${file} PROPERTIES
      ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;ODOLAB_BINARY=$<TARGET_FILE:odolab>;MPLBACKEND=Agg"
      TIMEOUT 900)
  endforeach()
endif()

# A sweep emitted for a real scheduler and run on it (README "Sweeps on a cluster"): a single-node
# Slurm started and stopped by the script, and GNU parallel; each merged result must be the
# unsharded sweep's byte for byte. Skipped (77) only when the scheduler is not installed.
foreach(scheduler slurm parallel)
  add_test(NAME sweep_${scheduler}
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tools/cli/sweep_scheduler_test.sh ${scheduler}
            $<TARGET_FILE:odolab>)
  set_tests_properties(sweep_${scheduler} PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600)
endforeach()

# The layers, checked on the sources (README "Layout").
add_executable(layers_tests layers/layers_test.cc)
target_link_libraries(layers_tests PRIVATE GTest::gtest GTest::gtest_main)
target_compile_definitions(layers_tests PRIVATE ODOLAB_TEST_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(layers_tests DISCOVERY_TIMEOUT 60)
