rose_add_executable(index_throughput SOURCES index_throughput.cpp DEPS rose::data)
rose_add_executable(synthesis_throughput SOURCES synthesis_throughput.cpp DEPS rose::translate)
rose_add_executable(evaluation_throughput SOURCES evaluation_throughput.cpp DEPS rose::eval)
