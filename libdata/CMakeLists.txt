# rose::data: image, disparity and tensor formats, calibration, dataset adapters and manifests,
# sample checks and identities, the built-in street scene. Above rose::core.
rose_add_library(data
  SOURCES
    src/adapters/adapter_support.cpp
    src/adapters/drivingstereo_adapter.cpp
    src/adapters/eth3d_adapter.cpp
    src/adapters/kitti2012_adapter.cpp
    src/adapters/kitti2015_adapter.cpp
    src/adapters/kitti_layout.cpp
    src/adapters/middlebury2014_adapter.cpp
    src/adapters/middlebury_scene.cpp
    src/adapters/ms2_adapter.cpp
    src/adapters/sceneflow_adapter.cpp
    src/adapters/vkitti2_adapter.cpp
    src/calibration.cpp
    src/calibration_io.cpp
    src/dataset_adapter.cpp
    src/dataset_layout.cpp
    src/dataset_manifest.cpp
    src/dataset_registry.cpp
    src/disparity_interpolation.cpp
    src/disparity_io.cpp
    src/disparity_png.cpp
    src/earlier_outputs.cpp
    src/image_io.cpp
    src/npy.cpp
    src/pfm.cpp
    src/pickled_arrays.cpp
    src/pickled_tensors.cpp
    src/png_decoder.cpp
    src/rendition_name.cpp
    src/sample_inspection.cpp
    src/stereo_sample.cpp
    src/sample_request.cpp
    src/street_scene.cpp
    src/street_scene_dataset.cpp
    src/tensor_container.cpp
    src/training_exposure.cpp
    src/weather_presets.cpp
    src/yaml_file.cpp
    ${ROSE_VERSION_CPP}
  PUBLIC_DEPS
    rose::core opencv_core opencv_imgproc nlohmann_json::nlohmann_json yaml-cpp
  PRIVATE_DEPS
    OpenImageIO::OpenImageIO PNG::PNG TBB::tbb
)
add_dependencies(rose_data rose_version_stamp)
target_compile_definitions(rose_data PRIVATE
  ROSE_SOURCE_MANIFESTS="${PROJECT_SOURCE_DIR}/manifests")
