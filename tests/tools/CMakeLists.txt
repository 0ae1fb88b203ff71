rose_add_test(tools_rose_synth SOURCES rose_synth_test.cc DEPS rose::data)
target_compile_definitions(tools_rose_synth_test PRIVATE
  ROSE_SYNTH_EXECUTABLE="$<TARGET_FILE:rose-synth>")
add_dependencies(tools_rose_synth_test rose-synth)

rose_add_test(tools_rose_synth_run SOURCES rose_synth_run_test.cc DEPS rose::catalog SQLiteCpp)
target_compile_definitions(tools_rose_synth_run_test PRIVATE
  ROSE_SYNTH_EXECUTABLE="$<TARGET_FILE:rose-synth>")
add_dependencies(tools_rose_synth_run_test rose-synth)

rose_add_test(tools_rose_bench SOURCES rose_bench_test.cc
  DEPS rose::data SQLiteCpp nlohmann_json::nlohmann_json)
target_compile_definitions(tools_rose_bench_test PRIVATE
  ROSE_BENCH_EXECUTABLE="$<TARGET_FILE:rose-bench>" ROSE_SYNTH_EXECUTABLE="$<TARGET_FILE:rose-synth>")
add_dependencies(tools_rose_bench_test rose-bench rose-synth)

rose_add_test(tools_rose_bench_generalization SOURCES rose_bench_generalization_test.cc
  DEPS rose::data SQLiteCpp nlohmann_json::nlohmann_json)
target_compile_definitions(tools_rose_bench_generalization_test PRIVATE
  ROSE_BENCH_EXECUTABLE="$<TARGET_FILE:rose-bench>" ROSE_SYNTH_EXECUTABLE="$<TARGET_FILE:rose-synth>")
add_dependencies(tools_rose_bench_generalization_test rose-bench rose-synth)

rose_add_test(tools_rose_synth_integrity SOURCES rose_synth_integrity_test.cc
  DEPS rose::catalog SQLiteCpp nlohmann_json::nlohmann_json)
target_compile_definitions(tools_rose_synth_integrity_test PRIVATE
  ROSE_SYNTH_EXECUTABLE="$<TARGET_FILE:rose-synth>")
add_dependencies(tools_rose_synth_integrity_test rose-synth)

rose_add_test(tools_rose_bench_integrity SOURCES rose_bench_integrity_test.cc
  DEPS rose::data SQLiteCpp nlohmann_json::nlohmann_json)
target_compile_definitions(tools_rose_bench_integrity_test PRIVATE
  ROSE_BENCH_EXECUTABLE="$<TARGET_FILE:rose-bench>" ROSE_SYNTH_EXECUTABLE="$<TARGET_FILE:rose-synth>")
add_dependencies(tools_rose_bench_integrity_test rose-bench rose-synth)

rose_add_test(tools_run_record SOURCES run_record_test.cc
  DEPS rose::data SQLiteCpp nlohmann_json::nlohmann_json)
target_compile_definitions(tools_run_record_test PRIVATE
  ROSE_BENCH_EXECUTABLE="$<TARGET_FILE:rose-bench>" ROSE_SYNTH_EXECUTABLE="$<TARGET_FILE:rose-synth>")
add_dependencies(tools_run_record_test rose-bench rose-synth)

rose_add_test(tools_option_flags SOURCES option_flags_test.cc DEPS rose_tool_support)

rose_add_test(tools_option_docs SOURCES option_docs_test.cc DEPS rose::translators rose::predictors)
target_compile_definitions(tools_option_docs_test PRIVATE ROSE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
if(ROSE_WITH_TORCH)
  target_link_libraries(tools_option_docs_test PRIVATE rose::model rose::train)
  target_compile_definitions(tools_option_docs_test PRIVATE ROSE_WITH_TORCH)
  # The training options' headers include LibTorch: its precompiled headers save ~40 s.
  target_precompile_headers(tools_option_docs_test REUSE_FROM rose_torchscript)
endif()

if(ROSE_WITH_TORCH)
  rose_add_test(tools_rose_train
    SOURCES rose_train_test.cc rose_train_weights_test.cc rose_train_kitti_test.cc
            rose_file_limits_test.cc
    DEPS rose::catalog rose::model rose_deterministic_weights rose_torch_test_support
         nlohmann_json::nlohmann_json SQLiteCpp opencv_imgcodecs ${TORCH_LIBRARIES}
    # Pre-training, then fine-tuning, as a user runs them: near 300 s on a busy 2-core machine.
    TIMEOUT 900)
  target_precompile_headers(tools_rose_train_test REUSE_FROM rose_torchscript)
  target_compile_definitions(tools_rose_train_test PRIVATE
    ROSE_TRAIN_EXECUTABLE="$<TARGET_FILE:rose-train>" ROSE_BENCH_EXECUTABLE="$<TARGET_FILE:rose-bench>"
    ROSE_SYNTH_EXECUTABLE="$<TARGET_FILE:rose-synth>"
    ROSE_MODEL_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/../model/data")
  add_dependencies(tools_rose_train_test rose-train rose-bench rose-synth)
endif()

rose_add_test(tools_rose_synth_rig SOURCES rose_synth_rig_test.cc DEPS rose::data SQLiteCpp)
target_compile_definitions(tools_rose_synth_rig_test PRIVATE
  ROSE_SYNTH_EXECUTABLE="$<TARGET_FILE:rose-synth>" ROSE_BENCH_EXECUTABLE="$<TARGET_FILE:rose-bench>")
add_dependencies(tools_rose_synth_rig_test rose-synth rose-bench)
