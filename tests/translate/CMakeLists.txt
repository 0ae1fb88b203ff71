foreach(subject
    camera_model depth_cache fog_translator lens_drops night_translator photometry rain_streaks scene_geometry snow_translator stereo_consistency
    weather_labels
    rig_alignment_translators rig_camera_translators rig_delay_translator
    synthesis_pipeline weather_spec wet_road)
  rose_add_test(translate_${subject} SOURCES ${subject}_test.cc DEPS rose::translate SQLiteCpp)
endforeach()
rose_add_test(translate_translator_registry SOURCES translator_registry_test.cc
              DEPS rose::translators)

if(ROSE_WITH_TORCH)
  # export_translator_test runs scripts/export_cyclegan_turbo.py and loads what it writes.
  rose_add_test(translate_torchscript_translator
                SOURCES torchscript_translator_test.cc export_translator_test.cc
                DEPS rose_translate_torch rose::translators nlohmann_json::nlohmann_json ${TORCH_LIBRARIES})
  target_precompile_headers(translate_torchscript_translator_test REUSE_FROM rose_torchscript)
  target_compile_definitions(translate_torchscript_translator_test PRIVATE
    ROSE_SYNTH_EXECUTABLE="$<TARGET_FILE:rose-synth>" ROSE_BENCH_EXECUTABLE="$<TARGET_FILE:rose-bench>"
    ROSE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_dependencies(translate_torchscript_translator_test rose-synth rose-bench)
endif()
