# libFuzzer targets (clang only: configure with CXX=clang++ -DODOLAB_FUZZ=ON; see
# `bash tools/setup.sh fuzz`). Every target links the libraries built with
# -fsanitize=fuzzer-no-link,address,undefined; its seed corpus is corpus/<target>/.
# The lab layer's inputs, then the CLI's own (flags, sweep parts, the replay past parsing, the
# JSON writers), which link the CLI library. The lists are tests/CMakeLists.txt's too.
foreach(target ${ODOLAB_FUZZ_LAB_TARGETS} ${ODOLAB_FUZZ_CLI_TARGETS})
  add_executable(${target}_fuzzer ${target}_fuzzer.cc)
  if(target IN_LIST ODOLAB_FUZZ_CLI_TARGETS)
    target_link_libraries(${target}_fuzzer PRIVATE odolab_cli)
  else()
    target_link_libraries(${target}_fuzzer PRIVATE odolab_lab)
  endif()
  target_link_options(${target}_fuzzer PRIVATE -fsanitize=fuzzer)
  set_target_properties(${target}_fuzzer PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/fuzz)
endforeach()
