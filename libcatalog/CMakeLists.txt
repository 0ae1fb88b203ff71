# rose::catalog: the SQLite catalog (schema and migrations), its stores of renditions,
# benchmarks and training runs, dataset indexing, the recording pipeline every batch job shares,
# and loading a sample as the catalog indexed it. Above rose::data (formats, samples, adapters).
rose_add_library(catalog
  SOURCES
    src/benchmark_store.cpp
    src/catalog.cpp
    src/catalog_selection.cpp
    src/catalog_schema.cpp
    src/dataset_indexer.cpp
    src/index_request.cpp
    src/error_counts.cpp
    src/indexed_sample.cpp
    src/path_safety.cpp
    src/recorded_run.cpp
    src/recording_pipeline.cpp
    src/rendition_store.cpp
    src/sample_json.cpp
    src/sqlite_error.cpp
    src/training_log.cpp
  PUBLIC_DEPS
    rose::data nlohmann_json::nlohmann_json
  PRIVATE_DEPS
    SQLiteCpp TBB::tbb
)
