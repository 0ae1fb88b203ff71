foreach(subject benchmark_run disparity_scoring metrics predictor report)
  rose_add_test(eval_${subject} SOURCES ${subject}_test.cc
                DEPS rose::eval rose::translate nlohmann_json::nlohmann_json)
endforeach()

if(ROSE_WITH_TORCH)
  rose_add_test(eval_torchscript_predictor SOURCES torchscript_predictor_test.cc
                DEPS rose::eval ${TORCH_LIBRARIES})
  target_precompile_headers(eval_torchscript_predictor_test REUSE_FROM rose_torchscript)
  rose_add_test(eval_raft_stereo_predictor
                SOURCES raft_stereo_predictor_test.cc ${PROJECT_SOURCE_DIR}/tests/model/torch_save_with_python.cpp predictor_test_support.cpp
                DEPS rose::eval rose::model SQLiteCpp)
  target_precompile_headers(eval_raft_stereo_predictor_test REUSE_FROM rose_model)
  target_include_directories(eval_raft_stereo_predictor_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/model)
  target_compile_definitions(eval_raft_stereo_predictor_test PRIVATE
    ROSE_BENCH_EXECUTABLE="$<TARGET_FILE:rose-bench>" ROSE_SYNTH_EXECUTABLE="$<TARGET_FILE:rose-synth>")
  add_dependencies(eval_raft_stereo_predictor_test rose-bench rose-synth)

  rose_add_test(eval_rose_predictor
                SOURCES rose_predictor_test.cc ${PROJECT_SOURCE_DIR}/tests/model/torch_save_with_python.cpp predictor_test_support.cpp
                DEPS rose::eval rose::model SQLiteCpp)
  target_precompile_headers(eval_rose_predictor_test REUSE_FROM rose_model)
  target_include_directories(eval_rose_predictor_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/model)
  target_compile_definitions(eval_rose_predictor_test PRIVATE
    ROSE_BENCH_EXECUTABLE="$<TARGET_FILE:rose-bench>" ROSE_SYNTH_EXECUTABLE="$<TARGET_FILE:rose-synth>")
  add_dependencies(eval_rose_predictor_test rose-bench rose-synth)
endif()
