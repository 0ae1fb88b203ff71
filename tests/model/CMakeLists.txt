# One binary for the networks' tests (see rose_add_torch_test).
rose_add_torch_test(model
  SOURCES
    raft_stereo_test.cc
    raft_stereo_reference_test.cc
    rose_network_test.cc
    rose_network_reference_test.cc
    training_record_test.cc
    weights_file_test.cc
    checkpoint_export_test.cc
    reference_fixture.cpp
  DEPS rose::model rose::data rose_deterministic_weights rose_torch_test_support)
target_compile_definitions(model_test PRIVATE ROSE_MODEL_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
