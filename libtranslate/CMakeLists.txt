rose_add_library(translate
  SOURCES
    src/camera_model.cpp
    src/contact_sheet.cpp
    src/fog_translator.cpp
    src/lens_drops.cpp
    src/night_translator.cpp
    src/particle_weather.cpp
    src/photometry.cpp
    src/physics_translators.cpp
    src/rain_streaks.cpp
    src/rain_translator.cpp
    src/rendition_export.cpp
    src/rendition_report.cpp
    src/scene_geometry.cpp
    src/snow_translator.cpp
    src/stereo_consistency.cpp
    src/stereo_fuse.cpp
    src/synthesis_pipeline.cpp
    src/translator.cpp
    src/weather_spec.cpp
    src/wet_road.cpp
  PUBLIC_DEPS
    rose::data
  PRIVATE_DEPS
    SQLiteCpp yaml-cpp nlohmann_json::nlohmann_json
)

# The TorchScript translator: the only file of the library that includes LibTorch.
if(ROSE_WITH_TORCH)
  rose_add_torch_library(translate_torch
    SOURCES src/torch/torchscript_translator.cpp
    INCLUDES ${CMAKE_CURRENT_SOURCE_DIR}/include
    DEPS rose::data rose::torchscript opencv_imgproc)
  # The two call each other (the translator implements the library's interface): a static-library
  # cycle, which CMake links by repeating them.
  target_link_libraries(rose_translate PRIVATE rose_translate_torch)
  target_link_libraries(rose_translate_torch PUBLIC rose_translate)
else()
  target_sources(rose_translate PRIVATE src/torchscript_translator_unavailable.cpp)
endif()
