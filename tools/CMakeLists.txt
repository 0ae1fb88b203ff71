add_library(rose_tool_support STATIC common/tool_support.cpp common/help_formatter.cpp
  common/option_flags.cpp)
target_include_directories(rose_tool_support PUBLIC common)
target_compile_options(rose_tool_support PRIVATE ${ROSE_WARNINGS})
target_link_libraries(rose_tool_support PUBLIC rose::catalog CLI11::CLI11)

rose_add_executable(rose-synth
  SOURCES
    rose-synth/main.cpp
    rose-synth/index_command.cpp
    rose-synth/list_command.cpp
    rose-synth/export_command.cpp
    rose-synth/merge_command.cpp
    rose-synth/preview_command.cpp
    rose-synth/run_command.cpp
    rose-synth/status_command.cpp
    rose-synth/verify_command.cpp
    rose-synth/sample_command.cpp
  DEPS rose_tool_support rose::translators rose::predictors)

rose_add_executable(rose-bench
  SOURCES
    rose-bench/main.cpp
    rose-bench/list_command.cpp
    rose-bench/merge_command.cpp
    rose-bench/metrics_command.cpp
    rose-bench/predict_command.cpp
    rose-bench/report_command.cpp
    rose-bench/run_command.cpp
  DEPS rose_tool_support rose::predictors)

if(ROSE_WITH_TORCH)
  rose_add_executable(rose-train
    SOURCES
      rose-train/main.cpp
      rose-train/run_command.cpp
      rose-train/status_command.cpp
      rose-train/export_command.cpp
      rose-train/upgrade_checkpoint_command.cpp
      rose-train/describe_command.cpp
    DEPS rose_tool_support rose::train)
  # Its commands include LibTorch (devices, recipes): the precompiled headers that the libraries
  # it links already build, rather than LibTorch's headers parsed once more (~1 min on 2 cores).
  target_precompile_headers(rose-train REUSE_FROM rose_torchscript)
endif()
