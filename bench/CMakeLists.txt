rose_add_executable(index_throughput SOURCES index_throughput.cpp DEPS rose::data)
