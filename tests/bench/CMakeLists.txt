find_package(benchmark REQUIRED)
add_executable(lidar_bench lidar_bench.cc)
target_link_libraries(lidar_bench PRIVATE odolab_bench odolab_render benchmark::benchmark benchmark::benchmark_main)
target_compile_definitions(lidar_bench PRIVATE ODOLAB_TEST_WORLDS_DIR="${ODOLAB_WORLDS_DIR}")
set_target_properties(lidar_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

add_executable(sim_bench sim_bench.cc)
target_link_libraries(sim_bench PRIVATE odolab_bench odolab_render benchmark::benchmark benchmark::benchmark_main)
set_target_properties(sim_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

add_executable(mapper_bench mapper_bench.cc)
target_link_libraries(mapper_bench PRIVATE odolab_bench odolab_render benchmark::benchmark benchmark::benchmark_main)
set_target_properties(mapper_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

add_executable(calibration_bench calibration_bench.cc)
target_link_libraries(calibration_bench PRIVATE odolab_bench odolab_render benchmark::benchmark benchmark::benchmark_main)
set_target_properties(calibration_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
