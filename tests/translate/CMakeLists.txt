foreach(subject
    fog_translator night_translator rain_streaks scene_geometry stereo_consistency
    synthesis_pipeline weather_spec)
  rose_add_test(translate_${subject} SOURCES ${subject}_test.cc DEPS rose::translate SQLiteCpp)
endforeach()
