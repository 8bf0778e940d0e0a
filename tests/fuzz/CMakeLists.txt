# libFuzzer targets (clang only: configure with CXX=clang++ -DODOLAB_FUZZ=ON; see
# `bash tools/setup.sh fuzz`). Every target links the libraries built with
# -fsanitize=fuzzer-no-link,address,undefined; its seed corpus is corpus/<target>/.
foreach(target world robot scenario drive_script carmen map_server set)
  add_executable(${target}_fuzzer ${target}_fuzzer.cc)
  target_link_libraries(${target}_fuzzer PRIVATE odolab_lab)
  target_link_options(${target}_fuzzer PRIVATE -fsanitize=fuzzer)
  set_target_properties(${target}_fuzzer PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/fuzz)
endforeach()
