rose_add_executable(index_throughput SOURCES index_throughput.cpp DEPS rose::catalog)
rose_add_executable(synthesis_throughput SOURCES synthesis_throughput.cpp DEPS rose::translate)
rose_add_executable(evaluation_throughput SOURCES evaluation_throughput.cpp DEPS rose::predictors TBB::tbb)
rose_add_executable(weather_calibration SOURCES weather_calibration.cpp DEPS rose::predictors rose::translate)
if(ROSE_WITH_TORCH)
  rose_add_executable(translator_throughput SOURCES translator_throughput.cpp
                      DEPS rose::torchscript ${TORCH_LIBRARIES})
  target_precompile_headers(translator_throughput REUSE_FROM rose_torchscript)
endif()
if(ROSE_WITH_TORCH)
  # The same weights as the official code is given: the tests' deterministic pattern.
  rose_add_executable(model_forward
    SOURCES model_forward.cpp network_timing.cpp
    DEPS rose::model rose_deterministic_weights opencv_imgcodecs)
  target_precompile_headers(model_forward REUSE_FROM rose_torchscript)
  target_compile_definitions(model_forward PRIVATE ROSE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  rose_add_executable(train_step
    SOURCES train_step.cpp network_timing.cpp
    DEPS rose::train rose::model rose_deterministic_weights opencv_imgcodecs)
  target_precompile_headers(train_step REUSE_FROM rose_torchscript)
  target_compile_definitions(train_step PRIVATE ROSE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  # What each step-1 term pulls the network towards (docs/training.md, "Why step 1 trails").
  rose_add_executable(step_one_anatomy SOURCES step_one_anatomy.cpp DEPS rose::train rose::model)
  target_precompile_headers(step_one_anatomy REUSE_FROM rose_torchscript)
endif()
