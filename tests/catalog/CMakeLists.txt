foreach(subject benchmark_store catalog dataset_indexer recording_pipeline rendition_store)
  rose_add_test(catalog_${subject} SOURCES ${subject}_test.cc DEPS rose::catalog SQLiteCpp)
endforeach()
