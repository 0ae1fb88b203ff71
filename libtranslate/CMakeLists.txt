rose_add_library(translate
  SOURCES
    src/camera_model.cpp
    src/contact_sheet.cpp
    src/depth_cache.cpp
    src/fog_translator.cpp
    src/independent_views.cpp
    src/lens_drops.cpp
    src/night_translator.cpp
    src/particle_weather.cpp
    src/photometry.cpp
    src/physics_translators.cpp
    src/rain_streaks.cpp
    src/rain_translator.cpp
    src/rendition_export.cpp
    src/rendition_report.cpp
    src/rig_alignment_translators.cpp
    src/rig_camera_translators.cpp
    src/rig_corruption.cpp
    src/rig_delay_translator.cpp
    src/scene_geometry.cpp
    src/snow_translator.cpp
    src/stereo_consistency.cpp
    src/stereo_fuse.cpp
    src/synthesis_pipeline.cpp
    src/translator.cpp
    src/weather_spec.cpp
    src/wet_road.cpp
  PUBLIC_DEPS
    rose::catalog
  PRIVATE_DEPS
    yaml-cpp nlohmann_json::nlohmann_json
)

# The TorchScript translator: the only file of the library that includes LibTorch.
if(ROSE_WITH_TORCH)
  rose_add_torch_library(translate_torch
    SOURCES src/torch/torchscript_translator.cpp
    INCLUDES ${CMAKE_CURRENT_SOURCE_DIR}/include
    DEPS rose::translate rose::torchscript opencv_imgproc)
endif()

# rose::translators: every translator by its spec (translator_registry.h), above rose::translate
# and the TorchScript translator, so that neither library needs the other's symbols.
rose_add_library(translators
  SOURCES src/translator_registry.cpp src/synthesis_request.cpp
  PUBLIC_DEPS rose::translate)
if(ROSE_WITH_TORCH)
  target_link_libraries(rose_translators PRIVATE rose_translate_torch)
else()
  target_sources(rose_translators PRIVATE src/torchscript_translator_unavailable.cpp)
endif()
