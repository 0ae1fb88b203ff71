# rose_stereo: the toolkit's libraries from Python (pybind11). The extension rose_stereo._native
# wraps the C++ libraries; the package's Python files sit beside it in the build tree, so
# PYTHONPATH=build/python imports it, and `cmake --install` puts both under ROSE_PYTHON_INSTALL_DIR.
# NO_EXTRAS: no link-time optimisation of the bindings (the libraries they wrap have none).
pybind11_add_module(rose_stereo_native MODULE NO_EXTRAS
  src/module.cpp
  src/catalog_bindings.cpp
  src/frame_bindings.cpp
  src/metrics_bindings.cpp
  src/predictor_bindings.cpp
  src/benchmark_bindings.cpp
  src/training_bindings.cpp
  src/json_objects.cpp
  src/numpy_arrays.cpp)
set_target_properties(rose_stereo_native PROPERTIES
  OUTPUT_NAME _native
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python/rose_stereo)
target_compile_options(rose_stereo_native PRIVATE ${ROSE_WARNINGS})
target_link_libraries(rose_stereo_native PRIVATE rose::predictors rose::eval rose::catalog rose::data
  nlohmann_json::nlohmann_json)

set(ROSE_PYTHON_FILES __init__.py dataset.py)
foreach(file ${ROSE_PYTHON_FILES})
  configure_file(rose_stereo/${file} ${CMAKE_BINARY_DIR}/python/rose_stereo/${file} COPYONLY)
endforeach()

# Under the default prefix (/usr/local), Debian's python3 finds it there without PYTHONPATH.
set(ROSE_PYTHON_INSTALL_DIR
  "lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages" CACHE PATH
  "Where cmake --install puts the rose_stereo package (relative to the prefix)")
install(TARGETS rose_stereo_native LIBRARY DESTINATION ${ROSE_PYTHON_INSTALL_DIR}/rose_stereo)
install(DIRECTORY ${CMAKE_BINARY_DIR}/python/rose_stereo/ DESTINATION
  ${ROSE_PYTHON_INSTALL_DIR}/rose_stereo FILES_MATCHING PATTERN "*.py")
