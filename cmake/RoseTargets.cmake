# Helpers that give every target of the project the same warnings, include layout and naming.

set(ROSE_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Wconversion
    -Wno-sign-conversion)

# rose_add_library(data SOURCES ... PUBLIC_DEPS ... PRIVATE_DEPS ...)
# Creates target rose_<name> with alias rose::<name>; public headers live in include/.
function(rose_add_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC_DEPS;PRIVATE_DEPS" ${ARGN})
  add_library(rose_${name} STATIC ${ARG_SOURCES})
  add_library(rose::${name} ALIAS rose_${name})
  target_include_directories(rose_${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                          PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
  target_compile_options(rose_${name} PRIVATE ${ROSE_WARNINGS})
  target_link_libraries(rose_${name} PUBLIC ${ARG_PUBLIC_DEPS} PRIVATE ${ARG_PRIVATE_DEPS})
endfunction()

# rose_add_executable(rose-synth SOURCES ... DEPS ...)
function(rose_add_executable name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_compile_options(${name} PRIVATE ${ROSE_WARNINGS})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS})
endfunction()

# rose_add_test(data_disparity_io SOURCES ... DEPS ... [TIMEOUT seconds])
# One GoogleTest binary per subject; each test case is registered with ctest separately, with a
# limit of TIMEOUT seconds (300 unless the subject trains networks end to end).
function(rose_add_test name)
  cmake_parse_arguments(ARG "" "TIMEOUT" "SOURCES;DEPS" ${ARGN})
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 300)
  endif()
  add_executable(${name}_test ${ARG_SOURCES})
  target_compile_options(${name}_test PRIVATE ${ROSE_WARNINGS})
  target_link_libraries(${name}_test PRIVATE ${ARG_DEPS} rose_test_support GTest::gtest_main)
  gtest_discover_tests(${name}_test DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT ${ARG_TIMEOUT})
endfunction()

# rose_add_torch_library(eval_torch SOURCES ... INCLUDES ... DEPS ...)
# A static library of files that include LibTorch. LibTorch's headers are the slowest part of the
# build, so they are precompiled once, by rose_torchscript (<torch/script.h> and <torch/torch.h>),
# and every other LibTorch target reuses that header.
function(rose_add_torch_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;INCLUDES;DEPS" ${ARGN})
  add_library(rose_${name} STATIC ${ARG_SOURCES})
  target_include_directories(rose_${name} PRIVATE ${ARG_INCLUDES})
  target_compile_options(rose_${name} PRIVATE ${ROSE_WARNINGS})
  target_link_libraries(rose_${name} PUBLIC ${TORCH_LIBRARIES} ${ARG_DEPS})
  if(NOT name STREQUAL "torchscript")
    target_precompile_headers(rose_${name} REUSE_FROM rose_torchscript)
  endif()
endfunction()

# rose_add_torch_test(model SOURCES ... DEPS ... [REUSE_PRECOMPILED target])
# The LibTorch tests of one folder in one GoogleTest binary, <name>_test, compiled as one unity
# batch: each file that includes LibTorch costs about 20 s of compile time before its own first
# line, and a CI runner has 2 cores. The sources stay one file per subject. The binary reuses
# rose_torchscript's precompiled LibTorch headers.
function(rose_add_torch_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  rose_add_test(${name} SOURCES ${ARG_SOURCES} DEPS ${ARG_DEPS} ${TORCH_LIBRARIES})
  target_precompile_headers(${name}_test REUSE_FROM rose_torchscript)
  set_target_properties(${name}_test PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 0)
endfunction()
