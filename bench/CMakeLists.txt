rose_add_executable(index_throughput SOURCES index_throughput.cpp DEPS rose::data)
rose_add_executable(synthesis_throughput SOURCES synthesis_throughput.cpp DEPS rose::translate)
rose_add_executable(evaluation_throughput SOURCES evaluation_throughput.cpp DEPS rose::eval)
if(ROSE_WITH_TORCH)
  rose_add_executable(translator_throughput SOURCES translator_throughput.cpp
                      DEPS rose::torchscript ${TORCH_LIBRARIES})
  target_precompile_headers(translator_throughput REUSE_FROM rose_torchscript)
endif()
