rose_add_library(eval
  SOURCES
    src/benchmark_inputs.cpp
    src/benchmark_merge.cpp
    src/benchmark_run.cpp
    src/benchmark_suite.cpp
    src/column_sources.cpp
    src/evaluation_protocol.cpp
    src/kept_prediction.cpp
    src/directory_predictor.cpp
    src/disparity_colors.cpp
    src/disparity_scoring.cpp
    src/machine_description.cpp
    src/metrics.cpp
    src/predictor.cpp
    src/parameter_reader.cpp
    src/predictor_parameters.cpp
    src/measured_prediction.cpp
    src/process_memory.cpp
    src/published_results.cpp
    src/published_summary.cpp
    src/readable_settings.cpp
    src/recorded_options.cpp
    src/pair_metrics.cpp
    src/metrics_request.cpp
    src/report.cpp
    src/report_request.cpp
    src/report_html.cpp
    src/report_panels.cpp
    src/report_results.cpp
    src/report_text.cpp
    src/robustness_curves.cpp
    src/run_results.cpp
    src/sgbm_predictor.cpp
    src/summary_table.cpp
    src/svg_charts.cpp
  PUBLIC_DEPS
    rose::catalog
  PRIVATE_DEPS
    opencv_calib3d OpenImageIO::OpenImageIO yaml-cpp nlohmann_json::nlohmann_json
)

# The neural predictors (TorchScript files, and libmodel's networks): the only files of the library
# that include LibTorch, kept in their own target so that nothing else pays for LibTorch's headers.
if(ROSE_WITH_TORCH)
  rose_add_torch_library(eval_torch
    SOURCES
      src/torch/torchscript_predictor.cpp
      src/model/network_predictor_support.cpp
      src/model/raft_stereo_predictor.cpp
      src/model/rose_predictor.cpp
    INCLUDES
      ${CMAKE_CURRENT_SOURCE_DIR}/include ${CMAKE_CURRENT_SOURCE_DIR}/src
    DEPS
      rose::data rose::model rose::torchscript nlohmann_json::nlohmann_json)
  target_link_libraries(rose_eval_torch PUBLIC rose_eval)
endif()

# rose::predictors: every predictor by its spec (predictor_registry.h), above rose::eval and the
# LibTorch predictors, so that neither library needs the other's symbols.
rose_add_library(predictors
  SOURCES src/predictor_registry.cpp src/benchmark_request.cpp src/predict_request.cpp
  PUBLIC_DEPS rose::eval)
if(ROSE_WITH_TORCH)
  target_link_libraries(rose_predictors PRIVATE rose_eval_torch)
  target_compile_definitions(rose_predictors PRIVATE ROSE_WITH_TORCH)
endif()
