foreach(subject benchmark_store catalog catalog_selection dataset_indexer recording_pipeline
        rendition_store)
  rose_add_test(catalog_${subject} SOURCES ${subject}_test.cc DEPS rose::catalog SQLiteCpp)
  # White-box tests: they reach the catalog's connection (src/catalog_connection.h).
  target_include_directories(catalog_${subject}_test PRIVATE ${PROJECT_SOURCE_DIR}/libcatalog/src)
endforeach()
