# What the tests and the benchmarks share. Added from the top level when either is built.

if(ROSE_WITH_TORCH)
  # The weight pattern scripts/reference/*.py also write into the official networks (the model
  # tests' reference checks and bench/model_forward, bench/train_step run the same numbers).
  rose_add_torch_library(deterministic_weights
    SOURCES deterministic_weights.cpp
    DEPS rose::model)
  target_include_directories(rose_deterministic_weights PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
endif()

if(ROSE_BUILD_TESTS)
  add_library(rose_test_support STATIC test_support.cpp numpy_pickle_writer.cpp)
  target_include_directories(rose_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_options(rose_test_support PRIVATE ${ROSE_WARNINGS})
  target_link_libraries(rose_test_support PUBLIC rose::catalog GTest::gtest)
  if(ROSE_WITH_TORCH)
    # State dicts written by python3-torch itself, as users download them.
    rose_add_torch_library(torch_test_support
      SOURCES torch_save_with_python.cpp
      DEPS rose::model rose_test_support)
    target_include_directories(rose_torch_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  endif()
endif()
