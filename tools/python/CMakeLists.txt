# The odolab Python module (pybind11, numpy): build/python/odolab*.so, importable by Debian's
# python3 with PYTHONPATH=build/python; `cmake --install` puts it in the Python's dist-packages.
find_package(Python3 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.6 REQUIRED CONFIG)

pybind11_add_module(odolab_python MODULE NO_EXTRAS
  module.cc
  py_common.cc
  py_drive.cc
  py_experiments.cc
  py_mapper.cc
  py_scan.cc
  py_simulator.cc
)
target_link_libraries(odolab_python PRIVATE odolab_cli)
set_target_properties(odolab_python PROPERTIES
  OUTPUT_NAME odolab
  LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python)
# pybind11 hides the module's symbols; our own warnings stay errors.
target_compile_options(odolab_python PRIVATE -Wno-missing-field-initializers)

# Debian's python3 reads PREFIX/lib/python3.X/dist-packages for /usr/local (the default prefix).
set(ODOLAB_PYTHON_INSTALL_DIR
    "lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages"
    CACHE STRING "where `cmake --install` puts the Python module, under the prefix")
install(TARGETS odolab_python LIBRARY DESTINATION ${ODOLAB_PYTHON_INSTALL_DIR})
