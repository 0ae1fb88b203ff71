rose_add_library(data
  SOURCES
    src/adapters/adapter_support.cpp
    src/adapters/drivingstereo_adapter.cpp
    src/adapters/kitti2012_adapter.cpp
    src/adapters/kitti2015_adapter.cpp
    src/adapters/kitti_layout.cpp
    src/adapters/middlebury2014_adapter.cpp
    src/adapters/ms2_adapter.cpp
    src/adapters/sceneflow_adapter.cpp
    src/atomic_file.cpp
    src/calibration.cpp
    src/calibration_io.cpp
    src/catalog.cpp
    src/catalog_schema.cpp
    src/dataset_adapter.cpp
    src/dataset_indexer.cpp
    src/dataset_manifest.cpp
    src/dataset_registry.cpp
    src/disparity_interpolation.cpp
    src/disparity_io.cpp
    src/disparity_png.cpp
    src/error.cpp
    src/hashing.cpp
    src/image_io.cpp
    src/indexed_sample.cpp
    src/npy.cpp
    src/pfm.cpp
    src/pickled_arrays.cpp
    src/path_safety.cpp
    src/procedural_noise.cpp
    src/progress.cpp
    src/recording_pipeline.cpp
    src/sample_inspection.cpp
    src/sample_json.cpp
    src/stereo_sample.cpp
    src/street_scene.cpp
    src/street_scene_dataset.cpp
    src/yaml_file.cpp
    ${ROSE_VERSION_CPP}
  PUBLIC_DEPS
    opencv_core opencv_imgproc nlohmann_json::nlohmann_json yaml-cpp Threads::Threads
  PRIVATE_DEPS
    OpenImageIO::OpenImageIO SQLiteCpp TBB::tbb PkgConfig::XXHASH
)
add_dependencies(rose_data rose_version_stamp)
target_compile_definitions(rose_data PRIVATE
  ROSE_SOURCE_MANIFESTS="${PROJECT_SOURCE_DIR}/manifests")
