foreach(subject benchmark_merge benchmark_run benchmark_suite disparity_scoring kept_prediction metrics
        predictor report)
  rose_add_test(eval_${subject} SOURCES ${subject}_test.cc
                DEPS rose::predictors rose::translate nlohmann_json::nlohmann_json SQLiteCpp)
endforeach()

if(ROSE_WITH_TORCH)
  # The predictors that run networks, in one binary (see rose_add_torch_test).
  rose_add_torch_test(eval_networks
    SOURCES
      raft_stereo_predictor_test.cc
      rose_predictor_test.cc
      torchscript_predictor_test.cc
      predictor_test_support.cpp
    DEPS rose::predictors rose::model rose_torch_test_support SQLiteCpp)
  target_compile_definitions(eval_networks_test PRIVATE
    ROSE_BENCH_EXECUTABLE="$<TARGET_FILE:rose-bench>" ROSE_SYNTH_EXECUTABLE="$<TARGET_FILE:rose-synth>")
  add_dependencies(eval_networks_test rose-bench rose-synth)
endif()
