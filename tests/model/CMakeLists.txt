rose_add_test(model_raft_stereo SOURCES raft_stereo_test.cc DEPS rose::model)
target_precompile_headers(model_raft_stereo_test REUSE_FROM rose_model)

rose_add_test(model_raft_stereo_reference
  SOURCES raft_stereo_reference_test.cc deterministic_weights.cpp reference_fixture.cpp
  DEPS rose::model rose::data)
target_precompile_headers(model_raft_stereo_reference_test REUSE_FROM rose_model)
target_compile_definitions(model_raft_stereo_reference_test PRIVATE
  ROSE_MODEL_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")

rose_add_test(model_weights_file SOURCES weights_file_test.cc DEPS rose::model rose::data)
target_precompile_headers(model_weights_file_test REUSE_FROM rose_model)
target_compile_definitions(model_weights_file_test PRIVATE
  ROSE_MODEL_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")

rose_add_test(model_rose_network SOURCES rose_network_test.cc torch_save_with_python.cpp
              DEPS rose::model)
target_precompile_headers(model_rose_network_test REUSE_FROM rose_model)

rose_add_test(model_rose_network_reference
  SOURCES rose_network_reference_test.cc deterministic_weights.cpp reference_fixture.cpp
  DEPS rose::model rose::data)
target_precompile_headers(model_rose_network_reference_test REUSE_FROM rose_model)
target_compile_definitions(model_rose_network_reference_test PRIVATE
  ROSE_MODEL_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
