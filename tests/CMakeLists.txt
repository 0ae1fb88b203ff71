include(GoogleTest)

add_library(rose_test_support STATIC support/test_support.cpp support/numpy_pickle_writer.cpp)
target_include_directories(rose_test_support PUBLIC support)
target_link_libraries(rose_test_support PUBLIC rose::data GTest::gtest)

add_subdirectory(data)
add_subdirectory(translate)
add_subdirectory(eval)
if(ROSE_WITH_TORCH)
  add_subdirectory(model)
  add_subdirectory(train)
endif()
add_subdirectory(tools)
