rose_add_library(translate
  SOURCES
    src/fog_translator.cpp
    src/night_translator.cpp
    src/photometry.cpp
    src/physics_translators.cpp
    src/rain_streaks.cpp
    src/rain_translator.cpp
    src/rendition_store.cpp
    src/scene_geometry.cpp
    src/stereo_consistency.cpp
    src/synthesis_pipeline.cpp
    src/weather_spec.cpp
  PUBLIC_DEPS
    rose::data
  PRIVATE_DEPS
    opencv_ximgproc SQLiteCpp TBB::tbb yaml-cpp nlohmann_json::nlohmann_json
)
