cmake_minimum_required(VERSION 3.22)
project(rose VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(ROSE_BUILD_TESTS "Build the GoogleTest suite" ON)
option(ROSE_BUILD_BENCHMARKS "Build the benchmarks under bench/" ON)
option(ROSE_WITH_TORCH "Build the LibTorch parts (TorchScript predictors and translators)" ON)
option(ROSE_FUZZ "Build the libFuzzer targets under fuzz/ (clang only; see scripts/fuzz)" OFF)
# The Python package rose_stereo (python/, docs/python.md), where Debian's python3-dev and
# pybind11-dev are installed. Debian's own python3 is the one with python3-torch and numpy, so it
# is the one found unless -DPython3_EXECUTABLE names another.
option(ROSE_WITH_PYTHON "Build the Python package rose_stereo (pybind11)" ON)
# Each file that includes LibTorch, CLI11 or OpenCV spends most of its compile time in those
# headers' templates, so compiling a target's files in batches of 16 (a unity build) more than
# halves the build on 2 cores. -DROSE_UNITY_BUILD=OFF compiles file by file.
option(ROSE_UNITY_BUILD "Compile each target's sources in batches (unity build)" ON)
if(ROSE_UNITY_BUILD)
  set(CMAKE_UNITY_BUILD ON)
  set(CMAKE_UNITY_BUILD_BATCH_SIZE 16)
endif()

# Line tables only (-g1) in RelWithDebInfo, the default build: backtraces, sanitizer reports and
# profiles still name every function and line, and the build takes less time (much of it is
# debug information for LibTorch's templates). -DROSE_FULL_DEBUG_INFO=ON keeps CMake's -g.
option(ROSE_FULL_DEBUG_INFO "Full debug information (-g) in RelWithDebInfo builds" OFF)
if(NOT ROSE_FULL_DEBUG_INFO)
  add_compile_options($<$<CONFIG:RelWithDebInfo>:-g1>)
endif()

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
endif()

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(RoseTargets)
include(RoseVersion)

find_package(Threads REQUIRED)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs calib3d)
find_package(OpenImageIO REQUIRED)
find_package(PNG REQUIRED)
find_package(SQLiteCpp REQUIRED)
find_package(TBB REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
find_package(OpenSSL REQUIRED COMPONENTS Crypto)
find_package(PkgConfig REQUIRED)
pkg_check_modules(XXHASH REQUIRED IMPORTED_TARGET libxxhash)
if(ROSE_WITH_TORCH)
  # Debian's libtorch-dev (1.13, CPU). -DROSE_WITH_TORCH=OFF builds everything else without it.
  find_package(Torch REQUIRED)
endif()

if(ROSE_WITH_PYTHON)
  if(NOT Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python3_EXECUTABLE /usr/bin/python3)
  endif()
  find_package(Python3 COMPONENTS Interpreter Development.Module)
  find_package(pybind11 CONFIG)
  if(Python3_FOUND AND pybind11_FOUND)
    # The extension links the toolkit's static libraries into a shared object, so every file is
    # compiled position-independent: one flag for all, so that the precompiled LibTorch headers
    # (rose_torchscript's) stay valid for every target that reuses them.
    string(APPEND CMAKE_CXX_FLAGS " -fPIC")
  else()
    message(STATUS "rose_stereo (Python) not built: install python3-dev and pybind11-dev")
    set(ROSE_WITH_PYTHON OFF)
  endif()
endif()

add_subdirectory(libcore)
add_subdirectory(libdata)
add_subdirectory(libcatalog)
if(ROSE_WITH_TORCH)
  add_subdirectory(libtorchscript)
  add_subdirectory(libmodel)
  add_subdirectory(libtrain)
endif()
add_subdirectory(libtranslate)
add_subdirectory(libeval)
add_subdirectory(tools)
if(ROSE_WITH_PYTHON)
  add_subdirectory(python)
endif()

if(ROSE_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
endif()
if(ROSE_BUILD_TESTS OR ROSE_BUILD_BENCHMARKS)
  add_subdirectory(tests/support)
endif()
if(ROSE_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(ROSE_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
if(ROSE_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "ROSE_FUZZ needs clang (libFuzzer); configure with CXX=clang++")
  endif()
  add_subdirectory(fuzz)
endif()
